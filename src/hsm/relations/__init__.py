"""Spatial relations: one vocabulary, one frame convention, one geometric definition of each.

The planner's plans, the motif programs, the layout solver and the evaluator all name and
judge relations through this package, so "left of the bed" means the same thing everywhere:
the bed's local −X side, as seen by someone facing the bed's front (SceneEval's definition;
see :mod:`.sides` and ``docs/conventions.md``).

* :mod:`.names` — :class:`Rel` (canonical names) and the phrases that name them
  (``knowledge/data/relations.yaml``): :func:`vocabulary`, :func:`find_phrases`,
  :func:`match_at`, :func:`parse_name`, :func:`info`.
* :mod:`.sides` — :class:`Side` and the direction of each side in an object's frame.
* :mod:`.geometry` — vectorised oriented boxes (:class:`Boxes`).
* :mod:`.score` — :func:`score` / :func:`holds` of every object–object relation (SceneEval's
  definitions and thresholds, :mod:`.thresholds`), :func:`between_score`, :func:`surround_score`.
* :mod:`.room` — object–room relations on a :class:`RoomFrame`.

Depends only on :mod:`hsm.conventions`, numpy, shapely, pydantic and PyYAML.
"""

from __future__ import annotations

from . import thresholds
from .geometry import Boxes, footprint_gap, surface_distance
from .names import (
    Phrase,
    PhraseMatch,
    Rel,
    RelationInfo,
    find_phrases,
    info,
    match_at,
    normalize,
    parse_name,
    phrase_entries,
    phrases,
    room_relations,
    room_variant,
    side_relations,
    vocabulary,
)
from .room import RoomFrame, element_score, room_holds, room_score
from .score import between_score, face_score, holds, score, surround_score
from .sides import (
    HORIZONTAL,
    Side,
    opposite,
    side_axis,
    side_facing_yaw,
    side_vector,
    side_vector_xz,
    world_side_vector,
)

__all__ = [
    "HORIZONTAL",
    "Boxes",
    "Phrase",
    "PhraseMatch",
    "Rel",
    "RelationInfo",
    "RoomFrame",
    "Side",
    "between_score",
    "element_score",
    "face_score",
    "find_phrases",
    "footprint_gap",
    "holds",
    "info",
    "match_at",
    "normalize",
    "opposite",
    "parse_name",
    "phrase_entries",
    "phrases",
    "room_holds",
    "room_relations",
    "room_variant",
    "room_score",
    "score",
    "side_axis",
    "side_facing_yaw",
    "side_relations",
    "side_vector",
    "side_vector_xz",
    "surface_distance",
    "surround_score",
    "thresholds",
    "vocabulary",
    "world_side_vector",
]

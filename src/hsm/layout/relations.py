"""Soft relations between motifs, scored for arrays of candidate poses at once.

A pose is ``(cx, cz, yaw_deg, hw, hd)``: centre, yaw and half extents (metres) of a footprint
rectangle, optionally followed by its world-box half extents ``(ex, ez)`` (unused here). Either
side may hold ``N`` candidates; the other broadcasts.

The definitions are :func:`hsm.relations.score` on footprints — the very code the evaluator
judges the finished scene with — so a relation the solver satisfies (score above 0.5, see
:func:`relation_holds`) is one the evaluator counts, heights aside. For speed over thousands of
candidates the solver measures a box turned by other than a multiple of 90° relative to its
reference by its bounding rectangle (``exact=False``) and casts one face_to ray, from the centre.
"""

from __future__ import annotations

import numpy as np

from .. import relations as rel
from ..relations import Boxes, Rel

Pose = tuple[np.ndarray, ...]


def _boxes(p: Pose) -> Boxes:
    return Boxes.of(p[0], p[1], p[2], p[3], p[4])


def relation_score(
    kind: Rel | str, subj: Pose, targ: Pose, distance_range: tuple[float, float, float] | None = None
) -> np.ndarray:
    """Score in ``[0, 1]`` of ``subject <kind> target`` for broadcast poses (footprints)."""
    return rel.score(
        rel.parse_name(str(kind)),
        _boxes(subj),
        _boxes(targ),
        distance_range=distance_range,
        face_samples=1,
        exact=False,
    )


def footprint_gap(a: Pose, b: Pose) -> np.ndarray:
    """Distance (m) between two footprints (exact for any yaws)."""
    return rel.footprint_gap(_boxes(a), _boxes(b))


def relation_holds(score: float) -> bool:
    return bool(score > rel.thresholds.HOLDS_ABOVE)


def as_pose(cx, cz, yaw, hw, hd) -> Pose:
    return tuple(np.atleast_1d(np.asarray(a, dtype=float)) for a in (cx, cz, yaw, hw, hd))

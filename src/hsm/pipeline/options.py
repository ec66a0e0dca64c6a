"""Options of one generation run."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass

ProgressFn = Callable[[str], None]


@dataclass
class GenerateOptions:
    """Options of one run; part of the scene's identity (same options + seed = same scene).

    The ``use_*`` switches mirror the paper's ablations.
    """

    backend: str = "rules"
    """Planner: ``rules`` (offline default) or ``vlm`` / ``openai`` (any OpenAI-compatible endpoint)."""
    assets_catalog: str | None = None
    """Asset-pack catalogue to retrieve from before falling back to procedural assets."""
    assets_only: bool = False
    """Use nothing but the asset pack: a category it lacks is reported as not placed, never built procedurally."""
    use_motifs: bool = True
    """Group objects into scene motifs (off: every object is placed on its own)."""
    use_solver: bool = True
    """Refine initial placements with the DFS solver (off: keep the planner's initial placements)."""
    use_optimizer: bool = True
    """Run the scene-level spatial optimiser after each level."""
    wall_and_ceiling: bool = True
    extra_objects: bool = True
    """Occupancy-driven extra objects (paper: t_occ 0.3 / t_iter 2 on the floor, 0.5 / 1 elsewhere)."""
    small_objects: bool = True
    suggested_small: bool = True
    """Also place small objects the planner suggests for furniture (beyond the ones the text names)."""
    knowledge: tuple[str, ...] = ()
    """Knowledge folders merged over the built-in knowledge base, in order (``--knowledge DIR``)."""
    every_door_walkway: bool = False
    """Keep the 0.8 m walkway from *every* door to the furniture, the doors' walkways joined (a room of a
    building, whose doors all lead on); off: from any one door, as in a one-room scene."""

    def as_dict(self) -> dict:
        """The options as written in ``scene.json``; a field added later is left out at its default, so that a
        scene made without it keeps its bytes."""
        d = asdict(self)
        for k in LATER_FIELDS:
            if d[k] == getattr(GenerateOptions, k):
                del d[k]
        return d


LATER_FIELDS = ("every_door_walkway",)
"""Fields of :class:`GenerateOptions` written to ``scene.json`` only when set (see :meth:`GenerateOptions.as_dict`)."""

"""Typed inputs and outputs of the layout solvers (the layout seam).

A motif to place is an oriented rectangle with a front (+Z of its own
frame); a placement is its footprint centre and yaw in the region's 2D frame.
All lengths are metres, all angles degrees (see :mod:`hsm.conventions`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from shapely.geometry import MultiPolygon, Polygon

from ..conventions import footprint_corners
from ..errors import LayoutError
from ..relations import Rel, parse_name
from .walkways import AccessNeed, WalkwaySpec

SOLVER_RELATIONS: frozenset[Rel] = frozenset({
    Rel.NEXT_TO, Rel.NEAR, Rel.FAR, Rel.ACROSS_FROM, Rel.LEFT_OF, Rel.RIGHT_OF, Rel.IN_FRONT_OF, Rel.BEHIND,
    Rel.SIDE_OF, Rel.ON_EACH_SIDE, Rel.FACE_TO, Rel.FACE_SAME_AS, Rel.CENTER_ALIGNED, Rel.MIDDLE_OF, Rel.SURROUND,
})
"""Relations between two footprints the solver scores (:func:`hsm.relations.score`); the rest need
heights (above, on_top, ...) or the room, and are realised elsewhere."""


@dataclass
class LayoutItem:
    id: str
    width: float
    """Extent along the item's own X (metres)."""
    depth: float
    """Extent along the item's own Z, its front direction (metres)."""
    against_wall: bool = False
    wall_id: int | None = None
    """When set (with ``against_wall``), the wall (index into ``LayoutProblem.walls``) it must stand against."""
    corner: bool = False
    """With ``against_wall``: stand in a corner of the region (against a wall, by the end of it), when one is
    free; else anywhere along a wall."""
    ignore_collision: bool = False
    """Rugs and the like: may overlap other motifs (still inside the region and clear of fixed obstacles)."""
    initial: tuple[float, float] | None = None
    """Preferred centre (metres, region frame), e.g. from the VLM; ``None``: the region centroid."""
    initial_yaw: float | None = None
    """Preferred yaw (degrees); tried besides the four axis orientations."""
    required: bool = True
    """Explicitly asked for by the text (reported when it cannot be placed)."""
    tall_parts: tuple[tuple[float, float, float, float, float], ...] = ()
    """Footprints of the item's tall members (over 1 m), ``(cx, cz, yaw, half width, half depth)`` in the
    item's frame (metres, degrees): they may not overlap :attr:`LayoutProblem.tall_obstacles`."""
    access: tuple[AccessNeed, ...] = ()
    """Members that must stay reachable (seats, bed sides, desk and appliance fronts), access points in
    the item's frame: checked against :attr:`LayoutProblem.walkway`."""
    solid_parts: tuple[tuple[float, float, float, float, float], ...] = ()
    """The members' own footprints, ``(cx, cz, yaw, half width, half depth)`` in the item's frame: what blocks a
    walkway (the floor between them stays walkable); empty: the item's whole rectangle."""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.width) and math.isfinite(self.depth) and self.width > 0 and self.depth > 0):
            raise LayoutError(f"item {self.id!r}: width and depth must be finite and positive, "
                             f"got {self.width} × {self.depth}")

    @property
    def area(self) -> float:
        return self.width * self.depth


@dataclass(frozen=True)
class Relation:
    """A soft relation between two motifs: ``subject`` <kind> ``target``.

    ``kind`` is a relation of :mod:`hsm.relations` (a name or alias: ``"around"`` is ``surround``),
    scored on the two footprints by :func:`hsm.relations.score`, the definition the evaluator
    judges with: ``left_of`` is the target's local −X side as seen facing its front, ``next_to``
    a gap up to 0.5 m, ``face_to`` the subject's front rays hitting the target, and so on.
    ``distance_range`` ``(lo, hi, sigma)`` replaces the range of a distance relation (Holodeck's
    "near" is a gap below 1.5 m).
    """

    subject: str
    kind: Rel
    target: str
    weight: float = 1.0
    distance_range: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        try:
            kind = parse_name(str(self.kind))
        except KeyError:
            kind = None
        if kind not in SOLVER_RELATIONS:
            raise LayoutError(f"unknown relation {self.kind!r} for the layout solver "
                             f"(known: {', '.join(sorted(SOLVER_RELATIONS))})")
        object.__setattr__(self, "kind", kind)
        if self.subject == self.target:
            raise LayoutError(f"relation {self.kind!r} of {self.subject!r} with itself")


@dataclass(frozen=True)
class WallSpec:
    """A straight wall segment of a region: back-against-wall candidates are generated along it."""

    index: int
    start: tuple[float, float]
    end: tuple[float, float]
    inward: tuple[float, float]
    """Unit normal pointing into the region."""

    @property
    def length(self) -> float:
        return float(math.dist(self.start, self.end))

    @property
    def facing_yaw(self) -> float:
        from ..conventions import yaw_from_front

        return yaw_from_front(float(self.inward[0]), float(self.inward[1]))


@dataclass
class LayoutProblem:
    """One support region to fill: its free polygon (with holes), fixed obstacles, walls and motifs."""

    region: Polygon | MultiPolygon
    """The support region in its own 2D frame (metres), holes allowed."""
    items: list[LayoutItem]
    walls: list[WallSpec] = field(default_factory=list)
    obstacles: list[Polygon] = field(default_factory=list)
    """Fixed footprints nothing may overlap (door clearance boxes, window clearance, placed furniture)."""
    relations: list[Relation] = field(default_factory=list)
    kind: Literal["floor", "wall", "ceiling", "surface"] = "floor"
    orientations: tuple[float, ...] | None = None
    """Yaw choices (deg); ``None``: 0, 90, 180, -90 (plus each item's initial yaw)."""
    tall_obstacles: list[Polygon] = field(default_factory=list)
    """Zones only the :attr:`LayoutItem.tall_parts` may not overlap (the fronts of windows)."""
    walkway: WalkwaySpec | None = None
    """Keep a path from the door to every :attr:`LayoutItem.access` need (floor problems); ``None``: no check."""

    def __post_init__(self) -> None:
        if self.region.is_empty or self.region.area <= 0:
            raise LayoutError("layout region is empty")
        ids = [it.id for it in self.items]
        if len(ids) != len(set(ids)):
            raise LayoutError(f"duplicate layout item ids: {sorted({i for i in ids if ids.count(i) > 1})}")
        known = set(ids)
        for r in self.relations:
            if r.subject not in known or r.target not in known:
                raise LayoutError(f"relation {r.subject!r} {r.kind} {r.target!r} names an unknown item")
        for it in self.items:
            if it.wall_id is not None and not any(w.index == it.wall_id for w in self.walls):
                raise LayoutError(f"item {it.id!r} asks for wall {it.wall_id}, which the region does not have")


@dataclass
class SolverConfig:
    """Parameters of the DFS solver (defaults from the HSM paper, supplement Sec. DFS solver)."""

    grid: float | None = None
    """Grid step (m); ``None``: 0.1 m for floor/wall/ceiling, 0.01 m for furniture surfaces."""
    top_k: int = 10
    """Candidates explored per level (real backtracking over them)."""
    max_nodes: int = 1000
    """Node budget of the backtracking search (candidate placements tried). Every budget of the solver
    is counted in nodes, never in seconds, so a layout does not depend on the machine's load."""
    improve_nodes: int = 0
    """After the first complete layout, explore up to this many more DFS nodes for a better-scoring
    one (0: stop at the first complete layout, as in the paper)."""
    stop: Callable[[], bool] | None = None
    """Optional external stop test, called before each node; the search ends when it returns true.
    For benchmarks only (``hsm layout-bench --time-limit`` passes a wall-clock cap): a stop test that
    reads the clock makes the result depend on the machine. Generation never sets one."""
    alpha: float = 5.0
    beta: float = 2.5
    d_init: float = 5.0
    d_wall: float = 0.5
    centroid_weight: float = 2.0
    """Replaces ``alpha`` for motifs without an initial position: a weak pull to the region centroid."""
    relation_weight: float = 2.0
    """Score of one fully satisfied soft relation (times the relation's own weight)."""
    corner_reach: float = 0.4
    """A ``corner`` item's side stays at most this far (m) from the end of its wall."""
    wall_gap: float = 0.01
    """Gap (m) left between a wall-aligned motif's back and its wall."""
    relax_wall_alignment: bool = True
    """When a wall-aligned motif fits along no wall, place it freely and say so (key ``<id>#wall``)."""
    yaw_weight: float = 0.0
    """Score for keeping an item's ``initial_yaw`` (breaks ties between orientations that score the same,
    e.g. a fork beside its plate turned either way; 0: no preference)."""
    seed: int = 0
    """Only breaks exact score ties (deterministic for a given seed)."""

    def grid_for(self, kind: str) -> float:
        return self.grid if self.grid is not None else (0.01 if kind == "surface" else 0.1)


@dataclass
class Placement:
    id: str
    x: float
    z: float
    yaw_deg: float
    wall_id: int | None = None

    def footprint(self, item: LayoutItem) -> Polygon:
        return Polygon(footprint_corners((self.x, self.z), item.width, item.depth, self.yaw_deg))


@dataclass
class SolverStats:
    nodes: int = 0
    """Candidate placements tried (DFS nodes)."""
    backtracks: int = 0
    nodes_limit: float = float("inf")
    complete: bool = False
    """Every placeable item was placed (wall-aligned ones may have been relaxed: see ``<id>#wall``)."""
    strict: bool = False
    """The backtracking search itself completed the layout (no relaxed or skipped motif)."""
    walk_rejected: int = 0
    """Candidates rejected because they would cut a walkway."""
    stopped: bool = False
    """The caller's :attr:`SolverConfig.stop` test ended the search."""
    node_budget_hit: bool = False
    time_to_first_complete_s: float | None = None
    time_s: float = 0.0


@dataclass
class LayoutResult:
    placements: dict[str, Placement] = field(default_factory=dict)
    unplaced: dict[str, str] = field(default_factory=dict)
    """Item id -> reason it could not be placed (``<id>#wall``: placed, but not against a wall)."""
    score: float = 0.0
    relation_scores: dict[str, float] = field(default_factory=dict)
    """``"subject kind target"`` -> achieved score in [0, 1] (0 when either side is unplaced)."""
    walkways_cut: dict[str, list[str]] = field(default_factory=dict)
    """Item id (``""``: furniture that was already standing) -> labels of its needs no path reaches in
    the final layout (empty when every walkway is kept)."""
    walkways_inside: dict[str, list[str]] = field(default_factory=dict)
    """Item id -> labels of its needs that its own members close off (no placement reaches them)."""
    stats: SolverStats = field(default_factory=SolverStats)

    def __post_init__(self) -> None:
        if not np.isfinite(self.score):
            raise ValueError("layout score must be finite")

"""Openings and walkways of a placed scene (extra metrics, not in HSM's table).

WIN — window occlusion
    For each window, the zone in front of it on the room side, :data:`WINDOW_DEPTH` deep and as
    wide as the window (SceneEval's opening-clearance box for windows). An object *occludes* it
    when it is taller than :data:`TALL` (its own box) and its footprint (oriented box) enters
    the zone; the blocked share of the window is the union of those footprints' extents
    along the window, divided by its width. Scene figure: blocked width over all window width
    (``WIN_width``) and the share of windows with any blocked width (``WIN_sides``).
WALK — walkway access
    Every floor object with a role people use (seat, bed, table or desk, appliance) should be
    reachable from a door by a walker :data:`WALK_WIDTH` wide: every object whose bottom is below
    2 m (floor coverings excepted) blocks the floor with its oriented box (exact distances); the
    walker's centre keeps half its width from them and from the room's outline, and starts in a
    door's clearance box. An object is reachable when some cell of one of its access strips
    (SceneEval's ACC strips, :func:`hsm.evaluate.plausibility.side_strip`) is free and within half
    a walker width of a reachable centre. ``WALK`` is the reachable share (1 when no object needs a
    walkway).

Both are deterministic and judged on the placed objects' oriented boxes, in this project's Y-up frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from shapely.geometry import Polygon

from .. import categories as cats
from .. import knowledge
from ..layout.problems import door_swing_boxes
from ..layout.walkways import WalkwayRaster, WalkwaySpec
from .geometry import EvalScene
from .judges import functional_sides

TALL = 1.0
WINDOW_DEPTH = 0.5
WALK_WIDTH = 0.8
WALK_ROLES = ("seat", "bed", "table_like", "appliance")
HEIGHT_LIMIT = 2.0


@dataclass
class OpeningsResult:
    window_blocked: dict[str, float] = field(default_factory=dict)
    """Window id -> blocked share of its width, in [0, 1]."""
    window_width: dict[str, float] = field(default_factory=dict)
    walk_reachable: dict[str, bool] = field(default_factory=dict)
    """Object id -> reachable by the walkway (objects that need one)."""

    @property
    def win_width(self) -> float:
        total = sum(self.window_width.values())
        return sum(self.window_blocked[k] * self.window_width[k] for k in self.window_blocked) / total if total else 0.0

    @property
    def win_sides(self) -> float:
        n = len(self.window_blocked)
        return sum(v > 1e-6 for v in self.window_blocked.values()) / n if n else 0.0

    @property
    def walk(self) -> float:
        n = len(self.walk_reachable)
        return sum(self.walk_reachable.values()) / n if n else 1.0

    def summary(self) -> dict:
        return {
            "WIN_width": self.win_width,
            "WIN_sides": self.win_sides,
            "n_windows": len(self.window_blocked),
            "WALK": self.walk,
            "n_walk": len(self.walk_reachable),
            "walk_cut": sorted(k for k, v in self.walk_reachable.items() if not v),
        }


def window_occlusion(es: EvalScene) -> tuple[dict[str, float], dict[str, float]]:
    """(window id -> blocked share of its width, window id -> width m)."""
    room = es.room
    walls = room.walls()
    blocked, widths = {}, {}
    tall = [o for o in es.objects if o.extents[1] > TALL]
    for k, win in enumerate(room.windows):
        key = win.id or f"window_{k}"
        w = walls[win.wall]
        c, t, n = w.point_at(win.position), w.direction, w.inward
        half = win.width / 2
        zone = Polygon(
            [
                tuple(c - t * half),
                tuple(c + t * half),
                tuple(c + t * half + n * WINDOW_DEPTH),
                tuple(c - t * half + n * WINDOW_DEPTH),
            ]
        )
        spans = []
        for o in tall:
            part = o.footprint.intersection(zone)
            if part.is_empty or part.area <= 1e-6:
                continue
            u = (
                np.asarray(
                    part.exterior.coords
                    if part.geom_type == "Polygon"
                    else np.vstack([np.asarray(g.exterior.coords) for g in part.geoms])
                )
                - c
            ) @ t
            spans.append((max(-half, float(u.min())), min(half, float(u.max()))))
        covered, end = 0.0, -np.inf
        for a, b in sorted(spans):
            a = max(a, end)
            if b > a:
                covered += b - a
                end = b
        blocked[key] = float(min(1.0, covered / win.width)) if win.width > 0 else 0.0
        widths[key] = float(win.width)
    return blocked, widths


def walkway_access(es: EvalScene, width: float = WALK_WIDTH) -> dict[str, bool]:
    """Object id -> a walkway ``width`` wide reaches one of its access strips (objects that need one)."""
    from .plausibility import side_strip

    kb = knowledge.current()
    room = es.room
    needing = [
        o
        for o in es.objects
        if o.obj.level == "floor" and o.category in kb and any(kb.has_role(o.category, r) for r in WALK_ROLES)
    ]
    if not needing or not room.doors:
        return {}
    boxes = [
        (*o.center[[0, 2]], o.yaw_deg, o.extents[0] / 2, o.extents[2] / 2)
        for o in es.objects
        if o.bottom - es.floor_y < HEIGHT_LIMIT and not cats.is_floor_covering(o.category)
    ]
    r = WalkwayRaster(es.floor_polygon, WalkwaySpec(starts=door_swing_boxes(room), width=width))
    reach = r.reach(np.array(boxes, dtype=float) if boxes else None)
    out = {}
    for o in needing:
        ok = False
        for side in functional_sides(o.category, "floor") or ("front",):
            c, size = side_strip(o, side)
            pts = _strip_points(c, size, o.yaw_deg)
            if r.met(reach, pts):
                ok = True
                break
        out[o.id] = ok
    return out


def _strip_points(centre: np.ndarray, size: tuple[float, float], yaw: float, step: float = 0.05) -> np.ndarray:
    """Points covering a strip (world centre, sizes along the object's local x and z, object yaw)."""
    t = np.radians(yaw)
    c, s = np.cos(t), np.sin(t)
    u = np.arange(-size[0] / 2 + step / 2, size[0] / 2, step) if size[0] > step else np.zeros(1)
    v = np.arange(-size[1] / 2 + step / 2, size[1] / 2, step) if size[1] > step else np.zeros(1)
    U, V = np.meshgrid(u, v, indexing="ij")
    lx, lz = U.ravel(), V.ravel()
    return np.stack([c * lx + s * lz + centre[0], -s * lx + c * lz + centre[1]], axis=1)


def evaluate_openings(es: EvalScene) -> OpeningsResult:
    res = OpeningsResult()
    res.window_blocked, res.window_width = window_occlusion(es)
    res.walk_reachable = walkway_access(es)
    return res


__all__ = ["OpeningsResult", "evaluate_openings", "walkway_access", "window_occlusion"]

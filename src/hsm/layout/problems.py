"""Build :class:`LayoutProblem` s for the room's floor, each wall plane and the ceiling.

* Floor: the room polygon in world XZ, its walls and a keep-clear box inside each door that
  holds its swing (as wide and as deep as the door, at least 1 m); tall members (over
  :data:`TALL`) of a motif stay out of a :data:`WINDOW_FRONT` deep zone in front of each
  window; optionally (``walkway=True``) a path from the door to every access need stays free
  (:mod:`hsm.layout.walkways`), and optionally nothing stands in front of a window.
* Wall ``i``: the wall plane in ``(u, v)`` (u metres along the wall from its start vertex,
  v metres above the floor). Doors, windows and furniture standing within 1.5 m of the
  wall are projected onto it as blocked spans. Motifs keep yaw 0 in this frame: their
  ``width`` runs along u and their ``depth`` is their height along v.
* Ceiling: the room polygon in world XZ (four orientations).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from shapely.geometry import Polygon, box

from ..errors import LayoutError
from ..room import Room
from .types import LayoutItem, LayoutProblem, Relation, WallSpec
from .walkways import WALK_WIDTH, AccessNeed, WalkwaySpec, door_needs

WALL_FURNITURE_REACH = 1.5
"""Floor furniture closer than this (m) to a wall blocks the wall span behind it."""


def room_walls(room: Room) -> list[WallSpec]:
    return [WallSpec(w.index, (float(w.start[0]), float(w.start[1])), (float(w.end[0]), float(w.end[1])),
                     (float(w.inward[0]), float(w.inward[1]))) for w in room.walls()]


WALK_MARGIN = 0.05
"""The solver's walkway keeps this much (m) more than half its width from furniture on each side."""
TALL = 1.0
"""Furniture taller than this (m) never stands in front of a window."""
WINDOW_FRONT = 0.5
"""Depth (m) of the zone in front of a window kept free of tall furniture (SceneEval's opening clearance)."""
WINDOW_MARGIN = 0.02
"""The window zone reaches this far (m) past each side of the window (the optimiser's nudges stay out)."""


def window_clearance_boxes(room: Room, depth: float = WINDOW_FRONT, margin: float = 0.0) -> list[Polygon]:
    """Keep-clear zones (m) in front of each window, ``depth`` deep and as wide as the window (plus ``margin``
    on each side)."""
    out = []
    for o in room.windows:
        w = room.walls()[o.wall]
        c, t, n = w.point_at(o.position), w.direction, w.inward
        half = o.width / 2 + margin
        pts = [c - t * half, c + t * half, c + t * half + n * depth, c - t * half + n * depth]
        out.append(Polygon([tuple(p) for p in pts]))
    return out


def door_swing_boxes(room: Room) -> list[Polygon]:
    """The keep-clear box inside each door: as wide as the door and as deep as it is wide (its swing),
    at least 1 m × 1 m."""
    out = []
    for d in room.doors:
        w = room.walls()[d.wall]
        wid = max(1.0, d.width)
        c, t, n = w.point_at(d.position), w.direction, w.inward
        pts = [c - t * wid / 2, c + t * wid / 2, c + t * wid / 2 + n * wid, c - t * wid / 2 + n * wid]
        out.append(Polygon([tuple(p) for p in pts]))
    return out


def floor_problem(room: Room, items: list[LayoutItem], relations: Iterable[Relation] = (),
                  obstacles: Iterable[Polygon] = (), window_clearance: bool = False, walkway: bool = False,
                  fixed_needs: Iterable[AccessNeed] = (), walk_width: float = WALK_WIDTH,
                  every_door: bool = False) -> LayoutProblem:
    """The floor of ``room``: door swing boxes (and window boxes when asked) are keep-clear obstacles,
    ``obstacles`` the furniture already standing; window fronts are closed to tall members; with
    ``walkway``, a ``walk_width`` path from a door to every item's (and every ``fixed_needs``) access
    need is kept; with ``every_door`` too, from every door (and the doors' paths join:
    :attr:`~hsm.layout.walkways.WalkwaySpec.every_door`)."""
    doors = door_swing_boxes(room)
    solid = list(obstacles)
    obs = [*doors, *solid]
    if window_clearance:
        obs.extend(window_clearance_boxes(room))
    fixed = [*fixed_needs, *door_needs(doors)] if every_door else list(fixed_needs)
    spec = (WalkwaySpec(starts=doors, solid=solid, fixed=fixed, width=walk_width, margin=WALK_MARGIN,
                        every_door=every_door) if walkway else None)
    return LayoutProblem(region=room.polygon(), items=items, walls=room_walls(room), obstacles=obs,
                         relations=list(relations), kind="floor",
                         tall_obstacles=window_clearance_boxes(room, margin=WINDOW_MARGIN), walkway=spec)


def ceiling_problem(room: Room, items: list[LayoutItem], relations: Iterable[Relation] = ()) -> LayoutProblem:
    return LayoutProblem(region=room.polygon(), items=items, walls=[], relations=list(relations), kind="ceiling")


def wall_blocked_spans(room: Room, wall_index: int, footprints: Iterable[tuple[np.ndarray, float]] = (),
                       margin: float = 0.05, reach: float = WALL_FURNITURE_REACH) -> list[tuple[float, float, float, float]]:
    """Blocked ``(u0, u1, v0, v1)`` boxes on a wall: its openings and furniture closer than ``reach`` (m).

    ``footprints`` are ``(corners (4, 2) world XZ, top height m)`` of floor furniture.
    """
    w = room.walls()[wall_index]
    boxes = []
    for o in room.openings():
        if o.wall == wall_index:
            boxes.append((o.position - o.width / 2 - margin, o.position + o.width / 2 + margin,
                          max(0.0, o.sill - margin), o.sill + o.height + margin))
    for corners, top in footprints:
        rel = np.asarray(corners, dtype=float) - w.start
        u, n = rel @ w.direction, rel @ w.inward
        if n.min() < reach and u.max() > 0 and u.min() < w.length:
            boxes.append((max(0.0, float(u.min())), min(w.length, float(u.max())), 0.0, float(top) + margin))
    return boxes


def wall_problem(room: Room, wall_index: int, items: list[LayoutItem],
                 footprints: Iterable[tuple[np.ndarray, float]] = (), relations: Iterable[Relation] = (),
                 protrusion: float = 0.0) -> LayoutProblem:
    """The plane of wall ``wall_index`` with openings and nearby furniture as blocked spans; furniture counts as
    near within :data:`WALL_FURNITURE_REACH`, or within what the items stand out of the wall
    (``protrusion``, m) when that is more."""
    if not 0 <= wall_index < len(room.walls()):
        raise LayoutError(f"wall {wall_index} does not exist (room has walls 0..{len(room.walls()) - 1})")
    length = room.walls()[wall_index].length
    region = box(0.0, 0.0, length, room.height)
    reach = max(WALL_FURNITURE_REACH, protrusion + 0.05)
    obstacles = [box(u0, v0, u1, v1) for (u0, u1, v0, v1) in wall_blocked_spans(room, wall_index, footprints,
                                                                                 reach=reach)
                 if u1 > u0 and v1 > v0]
    return LayoutProblem(region=region, items=items, walls=[], obstacles=obstacles, relations=list(relations),
                         kind="wall", orientations=(0.0,))

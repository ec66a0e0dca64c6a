"""Build :class:`LayoutProblem` s for the room's floor, each wall plane and the ceiling.

* Floor: the room polygon in world XZ, its walls, a 1 m × 1 m clearance box in front of
  each door and, optionally, a clearance box in front of each window.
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

from ..room import Room
from .types import LayoutItem, LayoutProblem, Relation, WallSpec

WALL_FURNITURE_REACH = 1.5
"""Floor furniture closer than this (m) to a wall blocks the wall span behind it."""


def room_walls(room: Room) -> list[WallSpec]:
    return [WallSpec(w.index, (float(w.start[0]), float(w.start[1])), (float(w.end[0]), float(w.end[1])),
                     (float(w.inward[0]), float(w.inward[1]))) for w in room.walls()]


def window_clearance_boxes(room: Room, depth: float = 0.5) -> list[Polygon]:
    """Keep-clear zones (m) in front of each window, ``depth`` deep and as wide as the window."""
    out = []
    for o in room.windows:
        w = room.walls()[o.wall]
        c, t, n = w.point_at(o.position), w.direction, w.inward
        pts = [c - t * o.width / 2, c + t * o.width / 2, c + t * o.width / 2 + n * depth, c - t * o.width / 2 + n * depth]
        out.append(Polygon([tuple(p) for p in pts]))
    return out


def floor_problem(room: Room, items: list[LayoutItem], relations: Iterable[Relation] = (),
                  obstacles: Iterable[Polygon] = (), window_clearance: bool = False) -> LayoutProblem:
    """The floor of ``room``: door clearance boxes (and window boxes when asked) are fixed obstacles."""
    obs = [*room.door_clearance_boxes(), *obstacles]
    if window_clearance:
        obs.extend(window_clearance_boxes(room))
    return LayoutProblem(region=room.polygon(), items=items, walls=room_walls(room), obstacles=obs,
                         relations=list(relations), kind="floor")


def ceiling_problem(room: Room, items: list[LayoutItem], relations: Iterable[Relation] = ()) -> LayoutProblem:
    return LayoutProblem(region=room.polygon(), items=items, walls=[], relations=list(relations), kind="ceiling")


def wall_blocked_spans(room: Room, wall_index: int, footprints: Iterable[tuple[np.ndarray, float]] = (),
                       margin: float = 0.05) -> list[tuple[float, float, float, float]]:
    """Blocked ``(u0, u1, v0, v1)`` boxes on a wall: its openings and nearby furniture.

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
        if n.min() < WALL_FURNITURE_REACH and u.max() > 0 and u.min() < w.length:
            boxes.append((max(0.0, float(u.min())), min(w.length, float(u.max())), 0.0, float(top) + margin))
    return boxes


def wall_problem(room: Room, wall_index: int, items: list[LayoutItem],
                 footprints: Iterable[tuple[np.ndarray, float]] = (), relations: Iterable[Relation] = ()) -> LayoutProblem:
    """The plane of wall ``wall_index`` with openings and nearby furniture as blocked spans."""
    if not 0 <= wall_index < len(room.walls()):
        raise ValueError(f"wall {wall_index} does not exist (room has walls 0..{len(room.walls()) - 1})")
    length = room.walls()[wall_index].length
    region = box(0.0, 0.0, length, room.height)
    obstacles = [box(u0, v0, u1, v1) for (u0, u1, v0, v1) in wall_blocked_spans(room, wall_index, footprints)
                 if u1 > u0 and v1 > v0]
    return LayoutProblem(region=region, items=items, walls=[], obstacles=obstacles, relations=list(relations),
                         kind="wall", orientations=(0.0,))

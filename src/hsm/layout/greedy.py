"""First-version floor layout: greedy grid placement with wall alignment.

Places items largest first. Wall-aligned items are tried along every wall
(back against it, front into the room); the others on a 0.1 m grid in four
orientations. Every candidate must be inside the region, clear of obstacles
(door clearance boxes) and of items already placed. Items that fit nowhere
are returned in ``unplaced`` with the reason; nothing is dropped silently.
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Point, Polygon
from shapely.prepared import prep

from ..room import Wall
from .types import LayoutItem, LayoutResult, Placement

GRID = 0.1
WALL_GAP = 0.01
"""Gap (m) left between a wall-aligned item's back and the wall."""


def _candidates_along_wall(item: LayoutItem, wall: Wall, step: float) -> list[tuple[float, float, float]]:
    usable = wall.length - item.width
    if usable < 0:
        return []
    n = int(math.floor(usable / step)) + 1
    offsets = np.linspace(item.width / 2, wall.length - item.width / 2, max(n, 1))
    # prefer the middle of the wall, then outwards
    order = np.argsort(np.abs(offsets - wall.length / 2), kind="stable")
    out = []
    for u in offsets[order]:
        c = wall.point_at(float(u)) + wall.inward * (item.depth / 2 + WALL_GAP)
        out.append((float(c[0]), float(c[1]), wall.facing_yaw))
    return out


def _grid_candidates(region: Polygon, item: LayoutItem, step: float) -> list[tuple[float, float, float]]:
    minx, minz, maxx, maxz = region.bounds
    xs = np.arange(minx + step / 2, maxx, step)
    zs = np.arange(minz + step / 2, maxz, step)
    cx, cz = region.centroid.x, region.centroid.y
    target = item.initial or (cx, cz)
    pts = [(float(x), float(z)) for x in xs for z in zs]
    pts.sort(key=lambda p: (round((p[0] - target[0]) ** 2 + (p[1] - target[1]) ** 2, 9), p))
    yaws = [item.initial_yaw] if item.initial_yaw is not None else []
    yaws += [y for y in (0.0, 90.0, 180.0, -90.0) if y not in yaws]
    return [(x, z, y) for (x, z) in pts for y in yaws]


def place_greedy(region: Polygon, walls: list[Wall], items: list[LayoutItem], obstacles: list[Polygon],
                 step: float = GRID) -> LayoutResult:
    """Place ``items`` in ``region`` avoiding ``obstacles`` and each other."""
    inside = prep(region.buffer(1e-6))
    result = LayoutResult()
    occupied: list[Polygon] = list(obstacles)
    for item in sorted(items, key=lambda it: (-it.area, it.id)):
        placed = None
        if item.against_wall:
            wall_order = sorted(walls, key=lambda w: -w.length) if item.wall_id is None else \
                [w for w in walls if w.index == item.wall_id]
            for wall in wall_order:
                for (x, z, yaw) in _candidates_along_wall(item, wall, step):
                    p = Placement(item.id, x, z, yaw, wall.index)
                    if _fits(p.footprint(item), inside, occupied, item):
                        placed = p
                        break
                if placed:
                    break
        if placed is None:
            for (x, z, yaw) in _grid_candidates(region, item, step):
                if not inside.contains(Point(x, z)):
                    continue
                p = Placement(item.id, x, z, yaw)
                if _fits(p.footprint(item), inside, occupied, item):
                    placed = p
                    break
            if placed is not None and item.against_wall:
                result.unplaced[item.id + "#wall"] = "no free wall span; placed away from the walls"
        if placed is None:
            result.unplaced[item.id] = (f"no free spot of {item.width:.2f} × {item.depth:.2f} m left in the region "
                                        f"(room too small or too full)")
            continue
        result.placements[item.id] = placed
        if not item.ignore_collision:
            occupied.append(placed.footprint(item))
    result.score = float(len(result.placements))
    return result


def _fits(fp: Polygon, inside, occupied: list[Polygon], item: LayoutItem) -> bool:
    if not inside.contains(fp):
        return False
    if item.ignore_collision:
        return True
    return not any(fp.intersection(o).area > 1e-6 for o in occupied if fp.intersects(o))

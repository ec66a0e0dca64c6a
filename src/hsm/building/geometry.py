"""Geometry shared by the floor-plan solver, the ``--house`` reader, the furnishing step and the checks.

A building room becomes a single-room :class:`~hsm.room.Room`: its polygon (clockwise seen from above), and
the doors and windows that lie on its walls, each placed by the distance along its wall.
"""

from __future__ import annotations

import math

from ..errors import RoomError
from ..room import Opening, Room
from .models import Building, BuildingDoor, BuildingRoom, BuildingWindow, Vec2

ON_WALL = 0.02
"""How far (m) beyond half the wall thickness an opening's centre may be from a room's wall."""


def clockwise(vertices: list[Vec2]) -> list[Vec2]:
    """The polygon clockwise seen from above (positive shoelace area in (x, z), as the planner's rooms)."""
    n = len(vertices)
    area = 0.5 * sum(
        vertices[i][0] * vertices[(i + 1) % n][1] - vertices[(i + 1) % n][0] * vertices[i][1] for i in range(n)
    )
    return list(vertices) if area > 0 else list(reversed(vertices))


def wall_hit(vertices: list[Vec2], p: Vec2, reach: float) -> tuple[int, float, float] | None:
    """The wall of a polygon nearest ``p`` within ``reach``: ``(wall index, distance along it, distance)``."""
    best: tuple[int, float, float] | None = None
    n = len(vertices)
    for i in range(n):
        (ax, az), (bx, bz) = vertices[i], vertices[(i + 1) % n]
        dx, dz = bx - ax, bz - az
        length = math.hypot(dx, dz)
        if length < 1e-9:
            continue
        u = ((p[0] - ax) * dx + (p[1] - az) * dz) / length
        uc = min(max(u, 0.0), length)
        d = math.hypot(ax + dx * uc / length - p[0], az + dz * uc / length - p[1])
        if d <= reach and (best is None or d < best[2] - 1e-9):
            best = (i, uc, d)
    return best


def opening_fits(vertices: list[Vec2], wall: int, position: float, width: float) -> bool:
    (ax, az), (bx, bz) = vertices[wall], vertices[(wall + 1) % len(vertices)]
    return position - width / 2 >= -1e-6 and position + width / 2 <= math.hypot(bx - ax, bz - az) + 1e-6


def door_opening(room: BuildingRoom, door: BuildingDoor, reach: float) -> Opening:
    verts = clockwise(room.vertices)
    hit = wall_hit(verts, door.position, reach)
    if hit is None or not opening_fits(verts, hit[0], hit[1], door.width):
        raise RoomError(
            f"door {door.id} ({door.position[0]:.2f}, {door.position[1]:.2f}) is not on a wall of room {room.id}"
        )
    return Opening(
        id=door.id,
        kind="door",
        wall=hit[0],
        position=round(hit[1], 4),
        width=door.width,
        height=min(door.height, room.height - 0.05),
    )


def window_opening(room: BuildingRoom, window: BuildingWindow, reach: float) -> Opening:
    verts = clockwise(room.vertices)
    hit = wall_hit(verts, window.position, reach)
    if hit is None or not opening_fits(verts, hit[0], hit[1], window.width):
        raise RoomError(f"window {window.id} is not on a wall of room {room.id}")
    return Opening(
        id=window.id,
        kind="window",
        wall=hit[0],
        position=round(hit[1], 4),
        width=window.width,
        height=window.height,
        sill=window.sill,
    )


def single_room(building: Building, room_id: str, reach: float) -> Room:
    """The building's room ``room_id`` as a one-room :class:`Room` with its doors and windows."""
    r = building.room(room_id)
    doors = [door_opening(r, d, reach) for d in building.doors if room_id in d.connects]
    windows = [window_opening(r, w, reach) for w in building.windows if w.room_id == room_id]
    return Room(vertices=clockwise(r.vertices), height=r.height, doors=doors, windows=windows, room_type=r.room_type)


def door_reach(building: Building) -> float:
    """How far a door's centre may be from a room's wall: half the wall thickness of the knowledge base, or
    of the plan's thickest wall at a door."""
    from ..knowledge import current

    reach = current().buildings.wall_thickness / 2 + ON_WALL
    ids = {r.id for r in building.rooms}
    for d in building.doors:
        for rid in d.connects:
            if rid in ids:
                hit = wall_hit(clockwise(building.room(rid).vertices), d.position, 1.0)
                if hit is not None:
                    reach = max(reach, hit[2] + ON_WALL)
    return reach

"""Room-level support regions: the floor, each wall plane and the ceiling."""

from __future__ import annotations

from ..room import Room
from ..scene import SupportRegion


def floor_region(room: Room) -> SupportRegion:
    """The floor: the room polygon in world XZ, clearance up to the ceiling."""
    poly = room.polygon()
    return SupportRegion(
        id="floor",
        kind="floor",
        height=0.0,
        polygon=[(float(p[0]), float(p[1])) for p in room.vertices],
        clearance=room.height,
        is_top=False,
        area=float(poly.area),
    )


def ceiling_region(room: Room) -> SupportRegion:
    """The ceiling, as the room polygon at the room height (objects hang down from it)."""
    poly = room.polygon()
    return SupportRegion(
        id="ceiling",
        kind="ceiling",
        height=room.height,
        polygon=[(float(p[0]), float(p[1])) for p in room.vertices],
        clearance=room.height,
        area=float(poly.area),
    )


def wall_regions(room: Room) -> list[SupportRegion]:
    """One region per wall in its (u, v) plane, with doors and windows as holes."""
    out = []
    for w in room.walls():
        holes = []
        for o in room.openings():
            if o.wall == w.index:
                u0, u1 = o.position - o.width / 2, o.position + o.width / 2
                holes.append([(u0, o.sill), (u1, o.sill), (u1, o.sill + o.height), (u0, o.sill + o.height)])
        poly = [(0.0, 0.0), (w.length, 0.0), (w.length, room.height), (0.0, room.height)]
        area = w.length * room.height - sum((h[1][0] - h[0][0]) * (h[2][1] - h[0][1]) for h in holes)
        out.append(
            SupportRegion(
                id=f"wall_{w.index}",
                kind="wall",
                wall_index=w.index,
                polygon=poly,
                holes=holes,
                clearance=0.5,
                area=float(area),
            )
        )
    return out

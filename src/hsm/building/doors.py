"""Moving a door that a room's furniture blocks along its shared wall, and furnishing its two rooms again.

The floor plan places every door before any room is furnished, so a door can land where the room's furniture
must block it (at the end of a narrow room, close to another door). After furnishing, a room that still fails
its doors (:func:`hsm.building.checks.room_passable`, after the furnishing's own tries) gets each of its
interior doors tried at the other places on the same shared wall (its two ends, by the corner clearance, and
its middle), its keep-clear zone clear of the other doors' in both rooms; the two rooms the door joins are
furnished again, and the first place where both rooms pass is kept. Deterministic: the places are tried in a
fixed order, each furnishing is a pure job.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable

from ..errors import RoomError
from ..scene import Scene
from .geometry import clockwise, single_room, wall_hit
from .models import OUTSIDE, Building, BuildingDoor

log = logging.getLogger("hsm.building")

Furnish = Callable[[Building, list[str]], list[tuple[Scene, str]]]
"""Furnishes the rooms ``ids`` of a building: their scenes and logs, in that order."""


def door_places(building: Building, door: BuildingDoor, reach: float, clearance: float) -> list[tuple[float, float]]:
    """Other centres for ``door`` on the wall it shares with its two rooms: the shared stretch's two ends (the
    door ``clearance`` from them) and its middle, without the door's own place."""
    from shapely.geometry import LineString, Polygon

    a, b = door.connects
    va = clockwise(building.room(a).vertices)
    hit = wall_hit(va, door.position, reach)
    if hit is None:
        return []
    (ax, az), (bx, bz) = va[hit[0]], va[(hit[0] + 1) % len(va)]
    length = math.hypot(bx - ax, bz - az)
    tx, tz = (bx - ax) / length, (bz - az) / length
    # the door's centre sits off room a's wall (in the wall): keep that offset
    ox, oz = door.position[0] - (ax + tx * hit[1]), door.position[1] - (az + tz * hit[1])
    other = Polygon(building.room(b).vertices).buffer(2 * math.hypot(ox, oz) + 0.05, join_style="mitre")
    shared = LineString([(ax, az), (bx, bz)]).intersection(other)
    if shared.is_empty or shared.length < door.width:
        return []
    us = sorted(tx * (x - ax) + tz * (z - az) for x, z in shared.coords)
    lo, hi = us[0] + clearance + door.width / 2, us[-1] - clearance - door.width / 2
    if hi < lo:
        return []
    out: list[tuple[float, float, float]] = []
    for u in (lo, hi, (lo + hi) / 2):
        if abs(u - hit[1]) > door.width / 2 and all(abs(u - v) > 1e-3 for v in [p[2] for p in out]):
            out.append((round(ax + tx * u + ox, 4), round(az + tz * u + oz, 4), u))
    return [(x, z) for x, z, _ in out]


def _zones_clear(building: Building, door_id: str, reach: float) -> bool:
    """The door's keep-clear box overlaps no other door's in either of its rooms."""
    from ..layout.problems import door_swing_boxes

    door = next(d for d in building.doors if d.id == door_id)
    for rid in door.connects:
        if rid == OUTSIDE:
            continue
        try:
            room = single_room(building, rid, reach)
        except RoomError:
            return False
        boxes = door_swing_boxes(room)
        k = [d.id for d in room.doors].index(door_id)
        if any(j != k and boxes[k].intersection(o).area > 1e-4 for j, o in enumerate(boxes)):
            return False
    return True


def _moved(building: Building, door_id: str, position: tuple[float, float]) -> Building:
    doors = [d.model_copy(update={"position": position}) if d.id == door_id else d for d in building.doors]
    return building.model_copy(update={"doors": doors})


def move_blocked_doors(
    building: Building,
    results: list[tuple[Scene, str]],
    reach: float,
    clearance: float,
    furnish: Furnish,
) -> tuple[Building, list[tuple[Scene, str]]]:
    """The building and its rooms' scenes with the doors of rooms that fail them moved where both rooms pass
    (unchanged where no place helps)."""
    from .checks import room_passable

    index = {r.id: k for k, r in enumerate(building.rooms)}
    results = list(results)

    def why(b: Building, rid: str, scene: Scene) -> str | None:
        return room_passable(single_room(b, rid, reach), scene.objects)

    for r in building.rooms:
        reason = why(building, r.id, results[index[r.id]][0])
        if reason is None:
            continue
        doors = [d for d in building.doors if r.id in d.connects and OUTSIDE not in d.connects]
        doors.sort(key=lambda d: (d.id not in reason, d.id))  # the door the check names first
        fixed = False
        for d in doors:
            for place in door_places(building, d, reach, clearance):
                trial = _moved(building, d.id, place)
                if not _zones_clear(trial, d.id, reach):
                    continue
                ids = list(d.connects)
                got = furnish(trial, ids)
                if all(why(trial, rid, s) is None for rid, (s, _) in zip(ids, got, strict=True)):
                    log.info("building: %s moved to (%.2f, %.2f): %s passes its doors", d.id, *place, r.id)
                    for rid, (s, lg) in zip(ids, got, strict=True):
                        note = f"building: {d.id} moved to ({place[0]:.2f}, {place[1]:.2f}) on its wall ({reason})\n"
                        results[index[rid]] = (s, note + lg)
                    building = trial
                    fixed = True
                    break
            if fixed:
                break
    return building, results

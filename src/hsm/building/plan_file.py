"""``--house plan.json``: a user's floor plan, validated.

::

    {"text": "optional description of the house",
     "rooms": [{"id": "living", "room_type": "living room", "text": "A living room with a sofa.",
                "vertices": [[0, 0], [0, 4], [5, 4], [5, 0]], "height": 2.7}, ...],
     "doors": [{"id": "entrance", "connects": ["outside", "living"], "position": [0, 2], "width": 1.0},
               {"connects": ["living", "kitchen"], "position": [5, 2]}],
     "windows": [{"room": "living", "position": [2.5, 0], "width": 1.2}]}

A room needs ``vertices`` and a ``room_type`` or a ``text``. A door's ``position`` is its centre on the wall
(in the middle of the wall between two rooms); it must lie on a wall of each room it connects (within half
of a wall of at most 0.3 m). Rooms must not overlap. Windows, when none are given, go on the rooms' outside
walls. Every problem is one :class:`~hsm.errors.RoomError` line.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from ..errors import RoomError
from ..knowledge import current
from .models import OUTSIDE, Building, BuildingDoor, BuildingRoom, BuildingWindow

MAX_WALL = 0.3
"""The thickest wall a plan may have (m): a door's centre is at most half of it (+2 cm) from each room."""


def _pair(p: Any, what: str) -> tuple[float, float]:
    try:
        x, z = float(p[0]), float(p[1])
    except (TypeError, ValueError, IndexError, KeyError):
        raise RoomError(f"{what} must be [x, z], got {p!r}") from None
    if not (math.isfinite(x) and math.isfinite(z)):
        raise RoomError(f"{what} must be finite numbers")
    return (x, z)


def _rooms(data: dict[str, Any]) -> list[BuildingRoom]:
    from ..planner.parse import room_type_of
    from ..room import room_from_dict

    raw = data.get("rooms")
    if not isinstance(raw, list) or len(raw) < 1:
        raise RoomError("the house plan needs a list of 'rooms'")
    kb = current()
    out: list[BuildingRoom] = []
    for k, r in enumerate(raw):
        if not isinstance(r, dict):
            raise RoomError(f"rooms[{k}] must be an object")
        rid = str(r.get("id", f"room_{k}"))
        if any(o.id == rid for o in out):
            raise RoomError(f"two rooms have the id {rid!r}")
        text = r.get("text")
        rtype = r.get("room_type")
        if rtype is None and not text:
            raise RoomError(f"room {rid} needs a 'room_type' or a 'text'")
        if rtype is None:
            rtype = room_type_of(str(text), kb)
        if rtype not in kb.rooms:
            raise RoomError(f"room {rid}: unknown room type {rtype!r}")
        room = room_from_dict({"vertices": r.get("vertices"), "height": r.get("height", 2.7)})
        text = str(text) if text else f"{'An' if rtype[0] in 'aeiou' else 'A'} {rtype}."
        out.append(BuildingRoom(id=rid, room_type=rtype, text=text, vertices=list(room.vertices), height=room.height))
    return out


def _check_overlap(rooms: list[BuildingRoom]) -> None:
    from shapely.geometry import Polygon

    polys = [(r.id, Polygon(r.vertices)) for r in rooms]
    for i, (a, pa) in enumerate(polys):
        for b, pb in polys[i + 1 :]:
            area = pa.intersection(pb).area
            if area > 1e-4:
                raise RoomError(f"rooms {a} and {b} overlap by {area:.2f} m²")


def _doors(data: dict[str, Any], rooms: list[BuildingRoom]) -> list[BuildingDoor]:
    from .geometry import clockwise, opening_fits, wall_hit

    ids = {r.id for r in rooms}
    raw = data.get("doors", [])
    if not isinstance(raw, list):
        raise RoomError("the house plan's 'doors' must be a list")
    out: list[BuildingDoor] = []
    reach = MAX_WALL / 2 + 0.02
    for k, d in enumerate(raw):
        if not isinstance(d, dict):
            raise RoomError(f"doors[{k}] must be an object")
        did = str(d.get("id", f"door_{k}"))
        con = d.get("connects")
        if not isinstance(con, list) or len(con) != 2 or not all(isinstance(c, str) for c in con):
            raise RoomError(f"door {did}: 'connects' must be [room id or \"outside\", room id]")
        for c in con:
            if c != OUTSIDE and c not in ids:
                raise RoomError(f"door {did} connects an unknown room {c!r}")
        if con[0] == con[1] or con[1] == OUTSIDE and con[0] == OUTSIDE:
            raise RoomError(f"door {did} must connect two different rooms, or outside and a room")
        if con[1] == OUTSIDE:
            con = [con[1], con[0]]
        pos = _pair(d.get("position", d.get("center")), f"door {did} position")
        width = float(d.get("width", 0.9))
        if not 0.5 <= width <= 3.0:
            raise RoomError(f"door {did}: width must be 0.5..3 m, got {width:g}")
        for c in con:
            if c == OUTSIDE:
                continue
            verts = clockwise(next(r for r in rooms if r.id == c).vertices)
            hit = wall_hit(verts, pos, reach)
            if hit is None or not opening_fits(verts, hit[0], hit[1], width):
                other = [x for x in con if x != c][0]
                where = "an outside wall" if other == OUTSIDE else f"the wall {c} shares with {other}"
                raise RoomError(f"door {did} at ({pos[0]:.2f}, {pos[1]:.2f}) is not on {where} (room {c})")
        out.append(
            BuildingDoor(
                id=did, connects=(con[0], con[1]), position=pos, width=width, height=float(d.get("height", 2.1))
            )
        )
    if not any(OUTSIDE in d.connects for d in out):
        raise RoomError('the house plan needs an entrance: a door that connects "outside" and a room')
    return out


def _windows(data: dict[str, Any], rooms: list[BuildingRoom], doors: list[BuildingDoor]) -> list[BuildingWindow]:
    from .geometry import clockwise, opening_fits, wall_hit

    raw = data.get("windows")
    rules = current().buildings
    out: list[BuildingWindow] = []
    if raw is None:
        return _outside_windows(rooms, doors)
    if not isinstance(raw, list):
        raise RoomError("the house plan's 'windows' must be a list")
    for k, w in enumerate(raw):
        if not isinstance(w, dict) or w.get("room") not in {r.id for r in rooms}:
            raise RoomError(f"windows[{k}] needs the 'room' it belongs to")
        pos = _pair(w.get("position", w.get("center")), f"window {k} position")
        width = float(w.get("width", rules.window_width))
        verts = clockwise(next(r for r in rooms if r.id == w["room"]).vertices)
        hit = wall_hit(verts, pos, MAX_WALL / 2 + 0.02)
        if hit is None or not opening_fits(verts, hit[0], hit[1], width):
            raise RoomError(f"window {k} is not on a wall of room {w['room']}")
        out.append(
            BuildingWindow(
                id=str(w.get("id", f"window_{k}")),
                room_id=w["room"],
                position=pos,
                width=width,
                height=float(w.get("height", rules.window_height)),
                sill=float(w.get("sill", rules.window_sill)),
            )
        )
    return out


def _outside_windows(rooms: list[BuildingRoom], doors: list[BuildingDoor]) -> list[BuildingWindow]:
    """A window in the middle of each room's longest outside wall (one no other room is near), where the
    room type needs one and no door is in the way."""
    from shapely.geometry import LineString, Point, Polygon

    rules = current().buildings
    out: list[BuildingWindow] = []
    for r in rooms:
        if not rules.rule(r.room_type).needs_window:
            continue
        others = [Polygon(o.vertices) for o in rooms if o.id != r.id]
        n = len(r.vertices)
        best = None
        for i in range(n):
            a, b = r.vertices[i], r.vertices[(i + 1) % n]
            seg = LineString([a, b])
            mid = seg.interpolate(0.5, normalized=True)
            if any(o.distance(mid) < MAX_WALL + 0.05 for o in others):
                continue
            if any(Point(d.position).distance(seg) < MAX_WALL and Point(d.position).distance(mid) < 1.2 for d in doors):
                continue
            if seg.length >= 1.2 and (best is None or seg.length > best[0]):
                best = (seg.length, (mid.x, mid.y))
        if best is not None:
            w = round(min(rules.window_width, best[0] - 0.6), 3)
            out.append(
                BuildingWindow(
                    id=f"window_{len(out)}",
                    room_id=r.id,
                    position=best[1],
                    width=w,
                    height=rules.window_height,
                    sill=rules.window_sill,
                )
            )
    return out


def read_plan(data: Any) -> Building:
    if not isinstance(data, dict):
        raise RoomError("the house plan must be a JSON object with 'rooms' and 'doors'")
    rooms = _rooms(data)
    _check_overlap(rooms)
    doors = _doors(data, rooms)
    windows = _windows(data, rooms, doors)
    kind = str(data.get("kind", "building"))
    return Building(kind=kind, rooms=rooms, doors=doors, windows=windows)


def load_plan(path: str | Path) -> tuple[Building, str]:
    """The floor plan of a ``--house`` file and its description (its ``text``, else empty)."""
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RoomError(f"house plan not found: {p}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise RoomError(f"cannot read house plan {p}: {e.__class__.__name__}") from None
    except json.JSONDecodeError as e:
        raise RoomError(f"house plan {p} is not valid JSON: {e.msg} at line {e.lineno}") from None
    return read_plan(data), str(data.get("text", "") if isinstance(data, dict) else "")

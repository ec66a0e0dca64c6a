"""Room boundary, walls, doors and windows, with validation.

The room is a simple polygon in the XZ plane (metres) extruded to
``height``. Wall ``i`` runs from vertex ``i`` to vertex ``i+1`` (wrapping).
An opening (door or window) sits on one wall: ``position`` is the distance in
metres along the wall from its start vertex to the opening's centre.

A room JSON file (``hsm generate --room room.json``) looks like::

    {"vertices": [[0, 0], [4, 0], [4, 3.5], [0, 3.5]], "height": 2.7,
     "doors":   [{"wall": 0, "position": 1.0, "width": 0.9, "height": 2.1}],
     "windows": [{"wall": 2, "position": 2.0, "width": 1.2, "height": 1.2, "sill": 0.9}]}

An opening may instead give ``"center": [x, z]``, a point on a wall; the wall
and position are then computed (and the point must lie on a wall).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from .errors import RoomError

if TYPE_CHECKING:
    from shapely.geometry import Polygon

ON_WALL_TOL = 0.02
"""How far (m) an opening's ``center`` may be from a wall and still count as on it."""


class Opening(BaseModel):
    """A door or window on a wall."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    id: str = ""
    kind: Literal["door", "window"] = "door"
    wall: int
    """Index of the wall (edge from vertex ``wall`` to ``wall + 1``)."""
    position: float
    """Distance (m) along the wall from its start vertex to the opening centre."""
    width: float = 0.9
    height: float = 2.1
    sill: float = 0.0
    """Height (m) of the opening's bottom above the floor (0 for doors)."""


@dataclass(frozen=True)
class Wall:
    """One straight wall of a room, derived from the boundary polygon."""

    index: int
    start: np.ndarray
    end: np.ndarray
    inward: np.ndarray
    """Unit XZ normal pointing into the room."""

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.end - self.start))

    @property
    def direction(self) -> np.ndarray:
        return (self.end - self.start) / self.length

    def point_at(self, u: float) -> np.ndarray:
        """XZ point ``u`` metres along the wall from its start."""
        return self.start + self.direction * u

    @property
    def facing_yaw(self) -> float:
        """Yaw (deg) of an object whose back is against this wall, facing into the room."""
        from .conventions import yaw_from_front

        return yaw_from_front(float(self.inward[0]), float(self.inward[1]))


class Room(BaseModel):
    """A room: boundary polygon in XZ, height, doors and windows."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    vertices: list[tuple[float, float]]
    height: float = 2.7
    doors: list[Opening] = Field(default_factory=list)
    windows: list[Opening] = Field(default_factory=list)
    room_type: str = "room"

    @model_validator(mode="after")
    def _validate(self) -> Room:
        validate_room(self)
        return self

    # --- derived geometry -------------------------------------------------
    def polygon(self) -> Polygon:
        from shapely.geometry import Polygon

        return Polygon(self.vertices)

    def signed_area(self) -> float:
        """Shoelace area in (x, z); positive means clockwise seen from above."""
        v = np.asarray(self.vertices, dtype=float)
        x, z = v[:, 0], v[:, 1]
        return 0.5 * float(np.sum(x * np.roll(z, -1) - np.roll(x, -1) * z))

    def walls(self) -> list[Wall]:
        v = np.asarray(self.vertices, dtype=float)
        sign = 1.0 if self.signed_area() > 0 else -1.0
        out = []
        for i in range(len(v)):
            a, b = v[i], v[(i + 1) % len(v)]
            d = (b - a) / np.linalg.norm(b - a)
            inward = sign * np.array([-d[1], d[0]])
            out.append(Wall(i, a, b, inward))
        return out

    def openings(self) -> list[Opening]:
        return [*self.doors, *self.windows]

    def opening_segment(self, o: Opening) -> tuple[np.ndarray, np.ndarray]:
        """XZ end points of an opening on its wall."""
        w = self.walls()[o.wall]
        return w.point_at(o.position - o.width / 2), w.point_at(o.position + o.width / 2)

    def door_clearance_boxes(self, depth: float = 1.0, width: float | None = None) -> list[Polygon]:
        """The keep-clear zone in front of each door (default 1 m × max(1 m, door width))."""
        from shapely.geometry import Polygon

        boxes = []
        for d in self.doors:
            w = self.walls()[d.wall]
            wid = max(width or 1.0, d.width)
            c = w.point_at(d.position)
            t, n = w.direction, w.inward
            pts = [c - t * wid / 2, c + t * wid / 2, c + t * wid / 2 + n * depth, c - t * wid / 2 + n * depth]
            boxes.append(Polygon([tuple(p) for p in pts]))
        return boxes

    def bounds(self) -> tuple[float, float, float, float]:
        """``(min_x, min_z, max_x, max_z)``."""
        return tuple(self.polygon().bounds)  # type: ignore[return-value]


def grow_room(room: Room, factor: float) -> Room:
    """The room scaled by ``factor`` in plan about the origin (doors and windows keep their widths and
    their place along each wall, relative to its length)."""
    if not (factor > 0):
        raise ValueError(f"grow factor must be positive, got {factor}")
    verts = [(round(x * factor, 4), round(z * factor, 4)) for x, z in room.vertices]

    def scaled(o: Opening) -> Opening:
        return o.model_copy(update={"position": round(o.position * factor, 4)})

    return room.model_copy(update={"vertices": verts, "doors": [scaled(d) for d in room.doors],
                                   "windows": [scaled(w) for w in room.windows]})


def validate_room(room: Room) -> None:
    """Raise :class:`RoomError` (one line) when the room is geometrically invalid."""
    v = room.vertices
    if len(v) < 3:
        raise RoomError(f"room needs at least 3 vertices, got {len(v)}")
    arr = np.asarray(v, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise RoomError("room vertices must be finite numbers")
    if not (math.isfinite(room.height) and room.height > 0):
        raise RoomError(f"room height must be positive, got {room.height}")
    for i in range(len(arr)):
        if np.linalg.norm(arr[(i + 1) % len(arr)] - arr[i]) < 1e-6:
            raise RoomError(f"room vertices {i} and {(i + 1) % len(arr)} coincide (zero-length wall)")
    from shapely.geometry import Polygon
    from shapely.validation import explain_validity

    poly = Polygon(v)
    if not poly.is_valid:
        raise RoomError(f"room polygon is invalid: {explain_validity(poly)} (self-intersecting?)")
    if poly.area < 0.25:
        raise RoomError(f"room polygon is degenerate: area {poly.area:.3f} m² (< 0.25 m²)")
    walls = room.walls()
    for kind, items in (("door", room.doors), ("window", room.windows)):
        for k, o in enumerate(items):
            label = o.id or f"{kind} {k}"
            if not 0 <= o.wall < len(walls):
                raise RoomError(f"{label} is on wall {o.wall}, but the room has walls 0..{len(walls) - 1}")
            if not (o.width > 0 and o.height > 0 and o.sill >= 0):
                raise RoomError(f"{label} needs positive width and height and a non-negative sill")
            length = walls[o.wall].length
            if o.position - o.width / 2 < -1e-6 or o.position + o.width / 2 > length + 1e-6:
                raise RoomError(f"{label} (centre {o.position:.2f} m, width {o.width:.2f} m) does not fit "
                                f"on wall {o.wall} of length {length:.2f} m")
            if o.sill + o.height > room.height + 1e-6:
                raise RoomError(f"{label} top {o.sill + o.height:.2f} m is above the room height {room.height:.2f} m")


def _resolve_center(vertices: list[tuple[float, float]], raw: dict[str, Any], label: str) -> dict[str, Any]:
    """Turn ``{"center": [x, z]}`` into ``{"wall": i, "position": u}``."""
    raw = dict(raw)
    c = raw.pop("center")
    try:
        x, z = float(c[0]), float(c[1])
    except (TypeError, ValueError, IndexError, KeyError):
        raise RoomError(f"{label} center must be [x, z], got {c!r}") from None
    if not (math.isfinite(x) and math.isfinite(z)):
        raise RoomError(f"{label} center must be finite numbers, got {c!r}")
    from shapely.geometry import LineString, Point

    p = Point(x, z)
    n = len(vertices)
    best = None
    for i in range(n):
        seg = LineString([vertices[i], vertices[(i + 1) % n]])
        d = seg.distance(p)
        if best is None or d < best[0]:
            best = (d, i, seg.project(p))
    assert best is not None
    if best[0] > ON_WALL_TOL:
        raise RoomError(f"{label} at ({p.x:.2f}, {p.y:.2f}) is not on a wall (nearest wall {best[1]} "
                        f"is {best[0]:.2f} m away)")
    raw["wall"], raw["position"] = best[1], best[2]
    return raw


def room_from_dict(data: Any) -> Room:
    """Build and validate a :class:`Room` from parsed JSON; raise :class:`RoomError` on any problem."""
    if not isinstance(data, dict):
        raise RoomError("room JSON must be an object with 'vertices', 'height', 'doors', 'windows'")
    data = dict(data)
    verts = data.get("vertices")
    if not isinstance(verts, list) or not all(isinstance(p, (list, tuple)) and len(p) == 2 for p in verts):
        raise RoomError("room 'vertices' must be a list of [x, z] pairs (metres)")
    if len(verts) < 3:
        raise RoomError(f"room needs at least 3 vertices, got {len(verts)}")
    try:
        points = [(float(p[0]), float(p[1])) for p in verts]
    except (TypeError, ValueError):
        raise RoomError("room 'vertices' must be [x, z] pairs of numbers (metres)") from None
    if not all(math.isfinite(x) and math.isfinite(z) for x, z in points):
        raise RoomError("room vertices must be finite numbers")
    for kind in ("doors", "windows"):
        items = data.get(kind, [])
        if not isinstance(items, list):
            raise RoomError(f"room '{kind}' must be a list")
        fixed = []
        for k, o in enumerate(items):
            if not isinstance(o, dict):
                raise RoomError(f"{kind}[{k}] must be an object")
            o = dict(o)
            o.setdefault("kind", kind[:-1])
            o.setdefault("id", f"{kind[:-1]}_{k}")
            if "center" in o:
                o = _resolve_center(points, o, f"{kind[:-1]} {k}")
            fixed.append(o)
        data[kind] = fixed
    try:
        return Room.model_validate(data)
    except RoomError:
        raise
    except ValidationError as e:
        err = e.errors()[0]
        loc = ".".join(str(x) for x in err["loc"]) or "room"
        msg = err["msg"]
        ctx = err.get("ctx") or {}
        if isinstance(ctx.get("error"), RoomError):
            msg = str(ctx["error"])
        elif msg.startswith("Value error, "):
            msg = msg[len("Value error, "):]
        raise RoomError(f"invalid room: {loc}: {msg}") from None


def load_room(path: str | Path) -> Room:
    """Read a room JSON file; every failure becomes a one-line :class:`RoomError`."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise RoomError(f"room file not found: {p}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise RoomError(f"cannot read room file {p}: {e.__class__.__name__}") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise RoomError(f"room file {p} is not valid JSON: {e.msg} at line {e.lineno}") from None
    return room_from_dict(data)


def rectangle_room(width: float, depth: float, height: float = 2.7, room_type: str = "room",
                   door_wall: int = 0, windows: int = 1) -> Room:
    """Axis-aligned ``width × depth`` room with corner (0, 0), a door and ``windows`` windows.

    Vertices go (0,0) → (0,depth) → (width,depth) → (width,0): clockwise seen from above.
    """
    verts = [(0.0, 0.0), (0.0, depth), (width, depth), (width, 0.0)]
    lengths = [depth, width, depth, width]
    dw = door_wall % 4
    door_pos = min(0.9, lengths[dw] / 2)
    doors = [Opening(id="door_0", kind="door", wall=dw, position=door_pos, width=0.9, height=min(2.1, height - 0.05))]
    wins = []
    candidates = [w for w in (2, 1, 3, 0) if w != dw]
    for k in range(windows):
        w = candidates[k % len(candidates)]
        wwidth = min(1.2, lengths[w] * 0.5)
        wins.append(Opening(id=f"window_{k}", kind="window", wall=w, position=lengths[w] / 2, width=wwidth,
                            height=min(1.2, height * 0.45), sill=min(0.9, height * 0.33)))
    return Room(vertices=verts, height=height, doors=doors, windows=wins, room_type=room_type)

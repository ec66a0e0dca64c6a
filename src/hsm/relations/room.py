"""Object–room relations (SceneEval's ``spatial/arch_relation.py``), on oriented boxes.

The room is a :class:`RoomFrame`: the floor polygon, each wall as a 1 mm thick box whose
front (+Z) points into the room, doors and windows as 1 mm boxes in their walls, and the
ceiling at the room height. As in SceneEval the floor height is the lowest object's bottom.

=====================  ==========================================================================
``against_wall``       best wall: (share of the object in front of the wall, within its length and
                       height) × distance score on [0, 0.3] m, σ 0.1
``on_wall``            the same on [0, 0.01] m, σ 0.01
``corner_of_room``     inside the room; two walls whose directions from the object are nearly
                       perpendicular (|cos| < 0.15), product of their distance scores on [0, 0.8]
                       m (σ 0.25)
``middle_of_room``     Gaussian of the distance to the centre of the floor's bounding box, with
                       σ = 0.5 · object size + (1 − object size / room size)
``hang_from_ceiling``  distance score of the top to the ceiling on [0, 0.01] m, σ 0.03
``next_to_window``     distance score to the nearest window (door) on [0, 0.5] m, σ 0.25
``next_to_door``
``inside_room``        share of the footprint over the floor polygon
=====================  ==========================================================================

:func:`element_score` scores ``next_to``/``near``/``across_from``/``far`` against any element
(``wall``, ``door``, ``window``) as SceneEval's architecture predicates do.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from . import thresholds as T
from .geometry import Boxes, box_gap, side_share
from .names import Rel, info
from .score import DISTANCE_RANGES, range_scores
from .sides import Side

if TYPE_CHECKING:
    from shapely.geometry import Polygon

WALL_THICKNESS = 0.001


@dataclass(frozen=True)
class WallFrame:
    start: tuple[float, float]
    end: tuple[float, float]
    inward: tuple[float, float]
    box: Boxes
    """The wall as a 1 mm box, its front (+Z) facing into the room."""

    def closest(self, x: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        a, b = np.asarray(self.start), np.asarray(self.end)
        d = b - a
        t = np.clip(((x - a[0]) * d[0] + (z - a[1]) * d[1]) / max(float(d @ d), 1e-12), 0.0, 1.0)
        return a[0] + t * d[0], a[1] + t * d[1]


@dataclass(frozen=True)
class RoomFrame:
    floor: Polygon
    walls: list[WallFrame]
    ceiling_y: float
    floor_y: float = 0.0
    openings: dict[str, list[Boxes]] = field(default_factory=dict)
    """``"door"`` / ``"window"`` -> their boxes."""

    @classmethod
    def of(cls, room: Any, floor_y: float = 0.0) -> RoomFrame:
        """From an :class:`hsm.room.Room` (anything with ``walls()``, ``polygon()``, ``height``, ``doors``,
        ``windows`` and ``opening_segment``)."""
        walls = []
        for w in room.walls():
            a, b = np.asarray(w.start, dtype=float), np.asarray(w.end, dtype=float)
            n = np.asarray(w.inward, dtype=float)
            yaw = float(np.degrees(np.arctan2(n[0], n[1])))
            m = (a + b) / 2.0
            box = Boxes.of(
                m[0],
                m[1],
                yaw,
                float(np.linalg.norm(b - a)) / 2.0,
                WALL_THICKNESS / 2.0,
                room.height / 2.0,
                room.height / 2.0,
            )
            walls.append(WallFrame(tuple(a), tuple(b), tuple(n), box))
        openings: dict[str, list[Boxes]] = {"door": [], "window": []}
        for kind, items in (("door", room.doors), ("window", room.windows)):
            for o in items:
                p, q = (np.asarray(v, dtype=float) for v in room.opening_segment(o))
                d = q - p
                n = np.array([-d[1], d[0]]) / max(float(np.linalg.norm(d)), 1e-12)
                c = (p + q) / 2.0
                openings[kind].append(
                    Boxes.of(
                        c[0],
                        c[1],
                        float(np.degrees(np.arctan2(n[0], n[1]))),
                        float(np.linalg.norm(d)) / 2.0,
                        WALL_THICKNESS / 2.0,
                        floor_y + o.sill + o.height / 2.0,
                        o.height / 2.0,
                    )
                )
        return cls(room.polygon(), walls, floor_y + room.height, floor_y, openings)


def _one(b: Boxes) -> Boxes:
    if b.cx.size != 1:
        raise ValueError("room relations take one box at a time")
    return b


def _wall_score(b: Boxes, room: RoomFrame, lo: float, hi: float, sigma: float) -> float:
    best = 0.0
    for w in room.walls:
        at = float(side_share(b, w.box, Side.FRONT, T.ON_TOP_MARGIN)[0])
        if at <= 0:
            continue
        d = box_gap(b, w.box)
        best = max(best, at * float(range_scores(d, lo, hi, sigma)[0]))
    return best


def inside_room_score(b: Boxes, room: RoomFrame) -> float:
    from shapely.geometry import Point, Polygon

    x, z = b.corners_xz()
    fp = Polygon(np.stack([x.ravel(), z.ravel()], axis=1))
    return (
        float(fp.intersection(room.floor).area / fp.area)
        if fp.area > 0
        else float(room.floor.covers(Point(float(b.cx[0]), float(b.cz[0]))))
    )


def _corner_score(b: Boxes, room: RoomFrame) -> float:
    if inside_room_score(b, room) < T.HOLDS_ABOVE:
        return 0.0
    from shapely.geometry import Point

    walls = [
        w
        for w in room.walls
        if room.floor.covers(Point(float(w.box.cx[0] + 0.05 * w.inward[0]), float(w.box.cz[0] + 0.05 * w.inward[1])))
    ]
    if len(walls) < 2:
        return 0.0
    g = (np.arange(4) + 0.5) / 4 * 2 - 1
    gu, gv = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
    t = np.radians(float(b.yaw[0]))
    px = b.cx[0] + np.cos(t) * b.hx[0] * gu + np.sin(t) * b.hz[0] * gv
    pz = b.cz[0] - np.sin(t) * b.hx[0] * gu + np.cos(t) * b.hz[0] * gv
    dirs, scores = [], []
    for w in walls:
        cx, cz = w.closest(px, pz)
        v = np.array([float(np.mean(cx - px)), float(np.mean(cz - pz))])
        dirs.append(v / max(float(np.linalg.norm(v)), 1e-12))
        scores.append(float(range_scores(box_gap(b, w.box), 0.0, T.CORNER_DISTANCE, T.CORNER_SIGMA)[0]))
    best = 0.0
    for i in range(len(walls)):
        for j in range(i + 1, len(walls)):
            if abs(float(dirs[i] @ dirs[j])) < T.CORNER_PERPENDICULAR:
                best = max(best, scores[i] * scores[j])
    return best


def _middle_score(b: Boxes, room: RoomFrame) -> float:
    x0, z0, x1, z1 = room.floor.bounds
    d = float(np.hypot(b.cx[0] - (x0 + x1) / 2.0, b.cz[0] - (z0 + z1) / 2.0))
    room_size = ((x1 - x0) + (z1 - z0)) / 2.0
    obj_size = float(2.0 * max(b.hx[0], b.hz[0]))
    sd = T.MIDDLE_OF_ROOM_BASE_STD * (
        T.MIDDLE_OF_ROOM_SIZE_WEIGHT * obj_size + T.MIDDLE_OF_ROOM_RATIO_WEIGHT * (1.0 - obj_size / room_size)
    )
    return float(np.exp(-(d**2) / (2.0 * sd**2))) if abs(sd) > 1e-12 else float(d < 1e-9)


def _ceiling_score(b: Boxes, room: RoomFrame) -> float:
    from shapely.geometry import Polygon

    x, z = b.corners_xz()
    fp = Polygon(np.stack([x.ravel(), z.ravel()], axis=1))
    horizontal = float(fp.distance(room.floor))
    vertical = max(0.0, room.ceiling_y - float(b.top[0]))
    d = float(np.hypot(horizontal, vertical))
    return float(range_scores(np.array([d]), *T.CEILING, T.CEILING_SIGMA)[0])


def element_score(rel: Rel | str, b: Boxes, room: RoomFrame, element: str) -> float:
    """``next_to`` / ``near`` / ``across_from`` / ``far`` to the nearest ``wall``, ``door`` or ``window``."""
    rel = Rel(rel)
    if rel not in DISTANCE_RANGES:
        raise ValueError(f"{rel} is not a distance relation")
    lo, hi = DISTANCE_RANGES[rel]
    boxes = [w.box for w in room.walls] if element == "wall" else room.openings.get(element, [])
    return max((float(range_scores(box_gap(b, e), lo, hi, T.ARCH_SIGMA)[0]) for e in boxes), default=0.0)


def room_score(rel: Rel | str, b: Boxes, room: RoomFrame) -> float:
    """Score in ``[0, 1]`` of ``object <rel> room`` for one box with heights (holds above 0.5)."""
    rel = Rel(rel)
    b = _one(b)
    if rel == Rel.AGAINST_WALL:
        return _wall_score(b, room, *T.AGAINST_WALL, T.AGAINST_WALL_SIGMA)
    if rel == Rel.ON_WALL:
        return _wall_score(b, room, *T.ON_WALL, T.ON_WALL_SIGMA)
    if rel == Rel.CORNER_OF_ROOM:
        return _corner_score(b, room)
    if rel == Rel.MIDDLE_OF_ROOM:
        return _middle_score(b, room)
    if rel == Rel.HANG_FROM_CEILING:
        return _ceiling_score(b, room)
    if rel == Rel.INSIDE_ROOM:
        return inside_room_score(b, room)
    if rel in (Rel.NEXT_TO_WINDOW, Rel.NEXT_TO_DOOR):
        return element_score(Rel.NEXT_TO, b, room, str(info(rel).element))
    raise ValueError(f"{rel} is not a relation to the room")


def room_holds(rel: Rel | str, b: Boxes, room: RoomFrame) -> bool:
    return room_score(rel, b, room) > T.HOLDS_ABOVE

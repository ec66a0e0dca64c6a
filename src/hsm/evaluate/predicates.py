"""Geometric spatial predicates for OOR and OAR, after SceneEval's ``spatial/`` ranges.

All distances in metres, on the objects' oriented boxes (:class:`.geometry.EvalObject`);
"footprint distance" is the shortest XZ distance between two footprints (0 when they
overlap). SceneEval scores predicates in [0, 1] and counts a score above 0.5; here
each predicate is the boolean of that threshold.

Object–object (``pred(a, b)``: subject ``a``, reference ``b``):

=================  ==========================================================================
``next_to``        footprint distance ≤ 0.5 and the height ranges overlap
``near``           0.5 < footprint distance ≤ 1.5
``across_from``    1.5 ≤ centre distance ≤ 4
``far``            centre distance > 4
``on_top``         ``a``'s centre lies over ``b``'s footprint (2 cm tolerance) and ``a``'s
                   bottom is between ``b``'s bottom + 2 cm and ``b``'s top + 2 cm (shelves count)
``inside_of``      ``a``'s box centre is inside ``b``'s box
``above``          ``a``'s bottom ≥ ``b``'s top − 2 cm and the footprints, grown by 0.1 m, meet
``under``          the footprints meet and ``a``'s top ≤ ``b``'s bottom + 5 cm
``face_to``        ``a``'s front is within 30° of the direction to ``b``'s centre, or the ray
                   from ``a``'s centre along its front crosses ``b``'s footprint within 5 m
``in_front_of``    ``a``'s centre is ahead of ``b``'s front face by at most 1.5 m and within
                   ``b``'s width + 0.2 m either side (``behind``: the same at the back)
``side_of``        footprint distance ≤ 0.6 and ``a``'s centre is outside ``b``'s footprint
``left_of``        within 0.5 m of ``b``, its centre beyond (or within 2 cm of) ``b``'s left
                   edge as seen facing ``b``'s front (local −X), and not further ahead or
                   behind than ``b``'s half depth + 0.3 m (``right_of``: local +X)
``middle_of``      (two references ``b``, ``c``) the distance from ``a``'s centre to the midpoint
                   of ``b`` and ``c`` is below 0.294 · |bc| (SceneEval's Gaussian, σ = 0.25,
                   above 0.5)
``surround``       (subjects as a set) handled in :mod:`.fidelity`: the subjects next to the
                   reference, at least 3, with no angular gap above 200° around it
=================  ==========================================================================

Object–architecture (``pred(a, scene, ref)``):

=====================  ====================================================================
``against_wall``       footprint distance to some wall ≤ 0.3
``on_wall``            footprint distance to some wall ≤ 2 cm and bottom ≥ floor + 5 cm
``corner_of_room``     two walls at least 60° apart each within 0.8 m of the footprint
``middle_of_room``     centre within 0.25 · (shorter room side) of the floor polygon's centroid
``hang_from_ceiling``  top within 2 cm of the ceiling (floor + room height)
``next_to``/``near``   footprint distance to the referenced door/window/wall ≤ 0.5 / ≤ 1.5
``across_from``        centre distance to the referenced opening in [1.5, 4]
``inside_room``        footprint inside the floor polygon (1 cm tolerance)
=====================  ====================================================================
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import LineString, Point

from .geometry import EvalObject, EvalScene

NEXT_TO = 0.5
NEAR = 1.5
ACROSS = (1.5, 4.0)
FACE_DEG = 30.0
FACE_RAY = 5.0
MIDDLE = 0.25 * math.sqrt(2 * math.log(2))
AGAINST = 0.3
ON_WALL = 0.02
CORNER = 0.8


def footprint_distance(a: EvalObject, b: EvalObject) -> float:
    return float(a.footprint.distance(b.footprint))


def _centre_xz(o: EvalObject) -> np.ndarray:
    return o.center[[0, 2]]


def _heights_overlap(a: EvalObject, b: EvalObject) -> bool:
    return a.bottom <= b.top + 1e-6 and b.bottom <= a.top + 1e-6


def next_to(a, b):
    return footprint_distance(a, b) <= NEXT_TO and _heights_overlap(a, b)


def near(a, b):
    return NEXT_TO < footprint_distance(a, b) <= NEAR


def across_from(a, b):
    d = float(np.linalg.norm(_centre_xz(a) - _centre_xz(b)))
    return ACROSS[0] <= d <= ACROSS[1]


def far(a, b):
    return float(np.linalg.norm(_centre_xz(a) - _centre_xz(b))) > ACROSS[1]


def on_top(a, b):
    over = b.footprint.buffer(0.02).covers(Point(*_centre_xz(a)))
    return bool(over and b.bottom + 0.02 <= a.bottom <= b.top + 0.02)


def inside_of(a, b):
    c = a.center
    return bool(b.footprint.covers(Point(c[0], c[2])) and b.bottom <= c[1] <= b.top)


def above(a, b):
    return bool(a.bottom >= b.top - 0.02 and a.footprint.buffer(0.1).intersects(b.footprint.buffer(0.1)))


def under(a, b):
    return bool(a.footprint.intersects(b.footprint) and a.top <= b.bottom + 0.05)


def face_to(a, b):
    f = a.front()
    d = _centre_xz(b) - _centre_xz(a)
    n = float(np.linalg.norm(d))
    if n < 1e-9:
        return False
    ang = math.degrees(math.acos(max(-1.0, min(1.0, float(f @ d) / n))))
    if ang <= FACE_DEG:
        return True
    start = _centre_xz(a)
    ray = LineString([tuple(start), tuple(start + f * FACE_RAY)])
    return bool(ray.intersects(b.footprint.buffer(0.05)) and not a.footprint.covers(Point(*_centre_xz(b))))


def _local(a: EvalObject, b: EvalObject) -> np.ndarray:
    return b.to_local(_centre_xz(a)[None, :])[0]


def in_front_of(a, b, back: bool = False):
    x, z = _local(a, b)
    (x0, _, z0), (x1, _, z1) = b.local_bounds
    ahead = (z0 - z) if back else (z - z1)
    return bool(0.0 < ahead <= 1.5 and x0 - 0.2 <= x <= x1 + 0.2)


def behind(a, b):
    return in_front_of(a, b, back=True)


def side_of(a, b):
    return bool(footprint_distance(a, b) <= 0.6 and not b.footprint.covers(Point(*_centre_xz(a))))


def _left_right(a, b, sign: float) -> bool:
    x, z = _local(a, b)
    (x0, _, z0), (x1, _, z1) = b.local_bounds
    beyond = (x0 - x) if sign < 0 else (x - x1)
    return bool(beyond >= -0.02 and abs(z - (z0 + z1) / 2) <= (z1 - z0) / 2 + 0.3
                and footprint_distance(a, b) <= NEXT_TO)


def left_of(a, b):
    return _left_right(a, b, -1.0)


def right_of(a, b):
    return _left_right(a, b, 1.0)


def middle_of(a, b, c):
    mid = (_centre_xz(b) + _centre_xz(c)) / 2
    span = float(np.linalg.norm(_centre_xz(b) - _centre_xz(c)))
    if span < 1e-9:
        return False
    return float(np.linalg.norm(_centre_xz(a) - mid)) / span < MIDDLE


OBJECT_PREDICATES = {
    "next_to": next_to, "beside": next_to, "adjacent_to": next_to, "near": near, "across_from": across_from,
    "far": far, "far_from": far, "on_top": on_top, "on": on_top, "on_top_of": on_top, "inside_of": inside_of,
    "inside": inside_of, "in": inside_of, "above": above, "under": under, "below": under, "beneath": under,
    "face_to": face_to, "facing": face_to, "faces": face_to, "in_front_of": in_front_of, "behind": behind,
    "side_of": side_of, "left_of": left_of, "right_of": right_of,
}
TERNARY_PREDICATES = {"middle_of": middle_of, "between": middle_of}


# --- object-architecture ----------------------------------------------------------------

def _wall_lines(es: EvalScene) -> list[LineString]:
    return [LineString([tuple(w.start), tuple(w.end)]) for w in es.walls]


def _wall_distances(a: EvalObject, es: EvalScene) -> np.ndarray:
    return np.array([a.footprint.distance(line) for line in _wall_lines(es)])


def against_wall(a, es, ref=None):
    return bool(np.min(_wall_distances(a, es)) <= AGAINST)


def on_wall(a, es, ref=None):
    return bool(np.min(_wall_distances(a, es)) <= ON_WALL and a.bottom >= es.floor_y + 0.05)


def corner_of_room(a, es, ref=None):
    d = _wall_distances(a, es)
    close = [w for w, dist in zip(es.walls, d) if dist <= CORNER]
    for i in range(len(close)):
        for j in range(i + 1, len(close)):
            if abs(float(close[i].direction @ close[j].direction)) <= math.cos(math.radians(60)):
                return True
    return False


def middle_of_room(a, es, ref=None):
    poly = es.floor_polygon
    x0, z0, x1, z1 = poly.bounds
    c = poly.centroid
    return float(np.linalg.norm(_centre_xz(a) - [c.x, c.y])) <= 0.25 * min(x1 - x0, z1 - z0)


def hang_from_ceiling(a, es, ref=None):
    return a.top >= es.floor_y + es.room.height - 0.02


def inside_room(a, es, ref=None):
    return bool(es.floor_polygon.buffer(0.01).covers(a.footprint))


def _openings(es: EvalScene, ref: str | None) -> list[LineString]:
    room = es.room
    kind = (ref or "").lower()
    if kind.startswith("wall"):
        return _wall_lines(es)
    items = room.doors if kind.startswith("door") else room.windows if kind.startswith("window") else \
        room.openings()
    out = []
    for o in items:
        p, q = room.opening_segment(o)
        out.append(LineString([tuple(p), tuple(q)]))
    return out


def _arch_dist(a, es, ref, lo, hi):
    segs = _openings(es, ref)
    return any(lo < a.footprint.distance(s) <= hi or (lo == 0 and a.footprint.distance(s) == 0) for s in segs)


def arch_next_to(a, es, ref=None):
    return _arch_dist(a, es, ref, 0.0, NEXT_TO)


def arch_near(a, es, ref=None):
    return _arch_dist(a, es, ref, 0.0, NEAR)


def arch_across_from(a, es, ref=None):
    segs = _openings(es, ref)
    c = Point(*_centre_xz(a))
    return any(ACROSS[0] <= c.distance(s.interpolate(0.5, normalized=True)) <= ACROSS[1] for s in segs)


ARCH_PREDICATES = {
    "against_wall": against_wall, "against": against_wall, "on_wall": on_wall, "mounted_on_wall": on_wall,
    "corner_of_room": corner_of_room, "in_corner": corner_of_room, "corner": corner_of_room,
    "middle_of_room": middle_of_room, "center_of_room": middle_of_room, "centre_of_room": middle_of_room,
    "hang_from_ceiling": hang_from_ceiling, "on_ceiling": hang_from_ceiling, "inside_room": inside_room,
    "next_to": arch_next_to, "near": arch_near, "across_from": arch_across_from,
}

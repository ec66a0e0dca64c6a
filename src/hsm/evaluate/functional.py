"""FUN: the designer check. One named rule per expectation a person furnishing the room would have.

Written apart from the placement code (``hsm.pipeline.groups``) so that the two can disagree: it reads only
the placed scene (boxes, yaws, supports) and the knowledge base's names and roles, and has its own
thresholds, from published clearances (docs/knowledge.md#functional-groups):

* ``seat_at_table`` / ``seat_at_desk`` — a dining or desk seat (a chair, bench or stool whose most specific
  group is dining or work) stands within :data:`SEAT_GAP` of a table or desk and faces it (within
  :data:`SEAT_ANGLE`); 0.6 m of edge per diner and a chair tucked to within a hand of the edge (Neufert).
  Rows of seats without a table (a lecture hall's, a waiting room's) are audience seating and not judged.
* ``nightstand_at_bed_head`` — beside a bed (within :data:`NIGHTSTAND_GAP`), at its head end.
* ``nothing_hard_on_bed`` — only textiles and toys lie on a bed (a bedside lamp on the mattress fails).
* ``bed_head_to_wall`` — the headboard within :data:`WALL_GAP` of a wall, the bed square to it.
* ``backs_to_wall`` — tall casework (a type that stands against a wall, :data:`TALL` m or taller) with its back
  within :data:`WALL_GAP` of a wall, facing into the room.
* ``sofa_faces_tv`` — a TV with a sofa in the room: some sofa faces it within :data:`TV_ANGLE` at
  :data:`TV_DISTANCE` (THX / SMPTE viewing distances).
* ``tv_on_stand`` — a TV with a TV stand in the room stands on it or hangs above it.
* ``coffee_table_before_sofa`` — in front of a sofa, :data:`COFFEE_GAP` from it (14-18 in).
* ``armchair_faces_group`` — an armchair in a room with a coffee table faces it from within
  :data:`CONVERSATION_REACH` (an 8 ft conversation circle).
* ``rug_under_group`` — a rug lies under part of a seat, bed or table.

A rule applies only where its objects are present (no TV: no ``sofa_faces_tv`` check). Per scene the result
holds every check with its verdict and the reason of each failure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from shapely.geometry import LineString, Point, Polygon

from .. import knowledge
from ..scene import Scene, SceneObject

SEAT_GAP = 0.45
"""Largest gap (m) between a seat's box and its table's or desk's box: a chair pulled out to sit down."""
ROW_SEATS = 3
"""Seats in one row or grid (with no table among them) from which on they are audience seating, not table seats
(a dining chair is always a table seat)."""
TABLE_EDGE = 0.6
"""Metres of table edge one diner takes (Neufert): a room's tables seat their perimeter over this."""
GUEST_GAP = 1.6
"""Largest gap (m) between a guest chair and the desk it faces (0.6-1.2 m recommended)."""
SEAT_ANGLE = 35.0
"""Largest angle (deg) between a seat's front and the direction to the nearest point of its table."""
NIGHTSTAND_GAP = 0.3
"""Largest gap (m) between a nightstand and the side of its bed (within arm's reach of the pillow)."""
HEAD_REACH = 0.75
"""A nightstand's centre lies at most this far (m) from the bed's head end, along the bed."""
WALL_GAP = 0.15
"""Largest gap (m) between a back and the wall it stands against."""
WALL_ANGLE = 12.0
"""Largest angle (deg) between an object's front and the wall's inward normal."""
TALL = 1.2
"""Casework this tall (m) or taller stands against a wall (anti-tip anchoring, ASTM F2057)."""
TV_DISTANCE = (1.5, 4.0)
"""Seat-to-screen distance (m): 1.5-2.5 screen diagonals for 40-65 in screens."""
TV_ANGLE = 30.0
"""Largest angle (deg) between the sofa's front and the direction to the TV."""
COFFEE_GAP = (0.25, 0.6)
"""Gap (m) between sofa and coffee table: 0.35-0.45 m recommended, a hand's tolerance either way."""
CONVERSATION_REACH = 2.5
"""Largest distance (m) from an armchair's box to the coffee table's box (an 8 ft conversation area)."""
ARMCHAIR_ANGLE = 50.0
"""Largest angle (deg) between an armchair's front and the direction to the coffee table's centre."""
RUG_SHARE = 0.1
"""Share of a piece's footprint a rug must cover for the piece to stand on it."""
SOFT_ON_BED = ("textile", "toy")
"""Roles of the small things that may lie on a bed."""

RULES = (
    "seat_at_table",
    "seat_at_desk",
    "nightstand_at_bed_head",
    "nothing_hard_on_bed",
    "bed_head_to_wall",
    "backs_to_wall",
    "sofa_faces_tv",
    "tv_on_stand",
    "coffee_table_before_sofa",
    "armchair_faces_group",
    "rug_under_group",
)


@dataclass(frozen=True)
class Check:
    rule: str
    object_id: str
    passed: bool
    why: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "passed", bool(self.passed))  # numpy comparisons give numpy booleans


@dataclass
class FunctionalResult:
    checks: list[Check] = field(default_factory=list)

    def per_rule(self) -> dict[str, tuple[int, int]]:
        """Rule -> (passed, checked), for the rules that applied."""
        out: dict[str, tuple[int, int]] = {}
        for c in self.checks:
            p, n = out.get(c.rule, (0, 0))
            out[c.rule] = (p + c.passed, n + 1)
        return out

    @property
    def fun(self) -> float:
        """Share of checks passed (1 when nothing applied)."""
        return sum(c.passed for c in self.checks) / len(self.checks) if self.checks else 1.0

    @property
    def failures(self) -> list[Check]:
        return [c for c in self.checks if not c.passed]

    def summary(self) -> dict:
        return {
            "FUN": self.fun,
            "FUN_checks": len(self.checks),
            "FUN_failed": len(self.failures),
            "FUN_rules": {k: list(v) for k, v in self.per_rule().items()},
        }

    def details(self) -> list[dict]:
        return [{"rule": c.rule, "object": c.object_id, "why": c.why} for c in self.failures]


# --- geometry of placed boxes (floor plane) -----------------------------------------------------------------


def _front(o: SceneObject) -> np.ndarray:
    a = math.radians(o.transform.yaw_deg)
    return np.array([math.sin(a), math.cos(a)])


def _centre(o: SceneObject) -> np.ndarray:
    p = o.transform.position
    return np.array([p[0], p[2]])


def _to_local(o: SceneObject, p: np.ndarray) -> np.ndarray:
    """A floor point in ``o``'s frame: (x along its -X..+X, z along its back..front)."""
    f = _front(o)
    r = np.array([f[1], -f[0]])  # the object's +X in the floor plane
    d = p - _centre(o)
    return np.array([float(d @ r), float(d @ f)])


def _footprint(o: SceneObject) -> Polygon:
    w, _, d = o.dimensions
    f = _front(o)
    r = np.array([f[1], -f[0]])
    c = _centre(o)
    pts = [c + sx * w / 2 * r + sz * d / 2 * f for sx, sz in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    return Polygon([tuple(p) for p in pts])


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    na, nb = float(np.linalg.norm(a)), float(np.linalg.norm(b))
    if na < 1e-9 or nb < 1e-9:
        return 0.0
    return math.degrees(math.acos(max(-1.0, min(1.0, float(a @ b) / (na * nb)))))


def _facing_angle(o: SceneObject, target: SceneObject) -> float:
    """Angle (deg) between ``o``'s front and the direction from its centre to the nearest point of ``target``."""
    c = _centre(o)
    tp = _footprint(target)
    if tp.contains(Point(*c)):
        return 0.0
    near = tp.exterior.interpolate(tp.exterior.project(Point(*c)))
    return _angle(_front(o), np.array([near.x, near.y]) - c)


def _gap(a: SceneObject, b: SceneObject) -> float:
    return float(_footprint(a).distance(_footprint(b)))


def _back_to_wall(scene: Scene, o: SceneObject) -> tuple[bool, str]:
    """Whether ``o``'s back edge is within :data:`WALL_GAP` of a wall it is square to, facing into the room."""
    w, _, d = o.dimensions
    f = _front(o)
    back_mid = _centre(o) - f * d / 2
    best = (math.inf, 180.0)
    for wall in scene.room.walls():
        seg = LineString([tuple(wall.start), tuple(wall.end)])
        dist = float(seg.distance(Point(*back_mid)))
        ang = _angle(f, np.asarray(wall.inward, dtype=float))
        if dist < best[0]:
            best = (dist, ang)
    dist, ang = best
    if dist > WALL_GAP:
        return False, f"back {dist:.2f} m from the nearest wall (at most {WALL_GAP})"
    if ang > WALL_ANGLE:
        return False, f"turned {ang:.0f} deg from the wall's normal (at most {WALL_ANGLE:.0f})"
    return True, ""


# --- classification by the knowledge base -------------------------------------------------------------------


def _is(kb: knowledge.KnowledgeBase, o: SceneObject, name: str) -> bool:
    return o.category in kb and kb.is_a(o.category, name)


def _role(kb: knowledge.KnowledgeBase, o: SceneObject, role: str) -> bool:
    return o.category in kb and kb.has_role(o.category, role)


def _first_group(kb: knowledge.KnowledgeBase, o: SceneObject, present: frozenset[str] = frozenset()) -> str | None:
    """The most specific group of ``o``'s type whose anchor is in the room (``present``), else the most specific."""
    gs = kb.groups_with_member(o.category) if o.category in kb else []
    g = next((g for g in gs if any(kb.anchors(g, c) for c in present)), gs[0] if gs else None)
    return g.name if g else None


def _counter_seat(kb: knowledge.KnowledgeBase, counter: SceneObject, seat: SceneObject) -> bool:
    """Whether ``seat`` is the kind of seat ``counter``'s type is used with (a kind of one of its knowledge-base
    companions, or the companion's own parent type: bar stools, or stools, at a bar counter), so that a stool at
    the bar is a seat at its table, not a dining seat astray. A plain chair is not a bar stool's parent."""
    if counter.category not in kb or seat.category not in kb or not _role(kb, counter, "table_like"):
        return False
    return any(
        kb.is_a(seat.category, c.category) or (c.category in kb and kb.object(c.category).parent == seat.category)
        for c in kb.object(counter.category).companions
    )


def _anchors_of(kb: knowledge.KnowledgeBase, objs: list[SceneObject], group: str) -> list[SceneObject]:
    g = kb.groups.get(group)
    return [o for o in objs if g is not None and kb.anchors(g, o.category)]


# --- the rules ------------------------------------------------------------------------------------------------


def _rows_of_seats(kb, scene: Scene) -> set[str]:
    """Seats in rows or grids of :data:`ROW_SEATS` or more with no table among them (audience seating in a
    lecture hall, waiting-room chairs along a wall): they are not at a table, and are not judged as if."""
    out: set[str] = set()
    by_id = {o.id: o for o in scene.objects}

    def walk(n) -> None:
        objs = [by_id[i] for i in n.object_ids if i in by_id]
        seats = [o for o in objs if _role(kb, o, "seat")]
        if n.type in ("row", "grid") and len(seats) >= ROW_SEATS and not any(_role(kb, o, "table_like") for o in objs):
            out.update(o.id for o in seats if not _is(kb, o, "dining_chair"))
        for c in n.children:
            walk(c)

    for m in scene.motifs:
        walk(m)
    if out:
        # seats the room's tables could take are table seats, in a row or not (six chairs lined up along a wall
        # beside a dining table are not an audience)
        floor = [o for o in scene.objects if o.level == "floor"]
        seats = [o for o in floor if _role(kb, o, "seat") and not _is(kb, o, "sofa")]
        capacity = sum(
            int(2 * (t.dimensions[0] + t.dimensions[2]) / TABLE_EDGE) for t in _anchors_of(kb, floor, "dining")
        )
        if len(seats) <= capacity:
            return set()
    return out


def _seats(kb, floor: list[SceneObject], audience: frozenset[str] | set[str] = frozenset()) -> list[Check]:
    out = []
    present = frozenset(o.category for o in floor)
    for rule, group in (("seat_at_table", "dining"), ("seat_at_desk", "work")):
        tables = _anchors_of(kb, floor, group)
        if not tables:
            continue
        for s in floor:
            if (
                s.id in audience
                or not _role(kb, s, "seat")
                or _first_group(kb, s, present) != group
                or _is(kb, s, "sofa")
            ):
                continue
            hosts = [*tables, *(c for c in floor if _counter_seat(kb, c, s))]
            near = min(hosts, key=lambda t: _gap(s, t))
            gap = _gap(s, near)
            most = GUEST_GAP if _is(kb, s, "guest_chair") else SEAT_GAP
            if gap > most:
                out.append(
                    Check(rule, s.id, False, f"{gap:.2f} m from the nearest {near.category} {near.id} (at most {most})")
                )
                continue
            front = kb.object(s.category).front if s.category in kb else "+z"
            ang = 0.0 if front == "none" or _is(kb, s, "bench") else _facing_angle(s, near)
            out.append(
                Check(
                    rule,
                    s.id,
                    ang <= SEAT_ANGLE,
                    "" if ang <= SEAT_ANGLE else f"turned {ang:.0f} deg away from {near.id}",
                )
            )
    return out


def _nightstands(kb, floor: list[SceneObject]) -> list[Check]:
    beds = [o for o in floor if _role(kb, o, "bed")]
    if not beds:
        return []
    out = []
    for n in (o for o in floor if _is(kb, o, "nightstand")):
        bed = min(beds, key=lambda b: _gap(n, b))
        gap = _gap(n, bed)
        x, z = _to_local(bed, _centre(n))
        w, _, d = bed.dimensions
        if gap > NIGHTSTAND_GAP:
            out.append(Check("nightstand_at_bed_head", n.id, False, f"{gap:.2f} m from {bed.id}"))
        elif abs(x) < w / 2:
            out.append(Check("nightstand_at_bed_head", n.id, False, f"at the head or foot of {bed.id}, not beside it"))
        elif z + d / 2 > HEAD_REACH:
            out.append(
                Check(
                    "nightstand_at_bed_head",
                    n.id,
                    False,
                    f"{z + d / 2:.2f} m from the head end of {bed.id} (at most {HEAD_REACH})",
                )
            )
        else:
            out.append(Check("nightstand_at_bed_head", n.id, True))
    return out


def _on_bed(kb, scene: Scene) -> list[Check]:
    beds = {o.id for o in scene.objects if _role(kb, o, "bed")}
    out = []
    for o in scene.objects:
        parent = o.support.parent_id if o.support else None
        if parent in beds:
            soft = any(_role(kb, o, r) for r in SOFT_ON_BED)
            out.append(Check("nothing_hard_on_bed", o.id, soft, "" if soft else f"a {o.category} on {parent}"))
    return out


def _walls(kb, scene: Scene, floor: list[SceneObject]) -> list[Check]:
    out = []
    for o in floor:
        if _role(kb, o, "bed") and not _is(kb, o, "crib"):
            ok, why = _back_to_wall(scene, o)
            out.append(Check("bed_head_to_wall", o.id, ok, why))
        elif (
            o.category in kb
            and kb.object(o.category).against_wall
            and o.dimensions[1] >= TALL
            and (_role(kb, o, "storage") or _role(kb, o, "appliance"))
        ):
            ok, why = _back_to_wall(scene, o)
            out.append(Check("backs_to_wall", o.id, ok, why))
    return out


def _media(kb, scene: Scene, floor: list[SceneObject]) -> list[Check]:
    tvs = [o for o in scene.objects if _is(kb, o, "tv")]
    sofas = [o for o in floor if _is(kb, o, "sofa")]
    stands = [o for o in floor if _is(kb, o, "tv_stand")]
    out = []
    for tv in tvs:
        if sofas:
            best = None
            for s in sofas:
                v = _centre(tv) - _centre(s)
                dist, ang = float(np.linalg.norm(v)), _angle(_front(s), v)
                ok = TV_DISTANCE[0] <= dist <= TV_DISTANCE[1] and ang <= TV_ANGLE
                if best is None or ok or ang < best[2]:
                    best = (ok, dist, ang, s.id)
                if ok:
                    break
            assert best is not None
            out.append(
                Check(
                    "sofa_faces_tv",
                    tv.id,
                    best[0],
                    ""
                    if best[0]
                    else f"{best[3]} at {best[1]:.1f} m, turned {best[2]:.0f} deg from it "
                    f"(wanted {TV_DISTANCE[0]}-{TV_DISTANCE[1]} m within {TV_ANGLE:.0f} deg)",
                )
            )
        if stands:
            parent = tv.support.parent_id if tv.support else None
            above = any(
                _footprint(st).buffer(0.3).contains(Point(*_centre(tv)))
                and tv.transform.position[1] >= st.dimensions[1] - 0.05
                for st in stands
            )
            ok = parent in {s.id for s in stands} or above
            out.append(Check("tv_on_stand", tv.id, ok, "" if ok else "neither on nor above a TV stand"))
    return out


def _conversation(kb, floor: list[SceneObject]) -> list[Check]:
    sofas = [o for o in floor if _is(kb, o, "sofa")]
    tables = [o for o in floor if _is(kb, o, "coffee_table")]
    out = []
    if sofas:
        for t in tables:
            best = None
            for s in sofas:
                x, z = _to_local(s, _centre(t))
                gap = _gap(s, t)
                ok = z > 0 and abs(x) < s.dimensions[0] / 2 and COFFEE_GAP[0] <= gap <= COFFEE_GAP[1]
                why = (
                    ""
                    if ok
                    else (
                        f"{gap:.2f} m from {s.id}"
                        + ("" if z > 0 and abs(x) < s.dimensions[0] / 2 else ", not in front of it")
                    )
                )
                if best is None or ok or gap < best[1]:
                    best = (ok, gap, why)
                if ok:
                    break
            assert best is not None
            out.append(Check("coffee_table_before_sofa", t.id, best[0], best[2]))
    if tables:
        present = frozenset(o.category for o in floor)
        for a in (
            o
            for o in floor
            if _first_group(kb, o, present) == "conversation" and _role(kb, o, "seat") and not _is(kb, o, "sofa")
        ):
            t = min(tables, key=lambda t: _gap(a, t))
            gap = _gap(a, t)
            ang = _angle(_front(a), _centre(t) - _centre(a))
            ok = gap <= CONVERSATION_REACH and ang <= ARMCHAIR_ANGLE
            out.append(
                Check(
                    "armchair_faces_group",
                    a.id,
                    ok,
                    "" if ok else f"{gap:.2f} m from {t.id}, turned {ang:.0f} deg from it",
                )
            )
    return out


def _rugs(kb, floor: list[SceneObject]) -> list[Check]:
    out = []
    pieces = [
        o
        for o in floor
        if not _role(kb, o, "floor_covering")
        and (_role(kb, o, "seat") or _role(kb, o, "bed") or _role(kb, o, "table_like"))
    ]
    for r in (o for o in floor if _role(kb, o, "floor_covering") and _is(kb, o, "rug")):
        rp = _footprint(r)
        ok = any(rp.intersection(fp := _footprint(p)).area >= RUG_SHARE * fp.area for p in pieces)
        out.append(Check("rug_under_group", r.id, ok, "" if ok else "no seat, bed or table stands on it"))
    return out


def evaluate_functional(scene: Scene) -> FunctionalResult:
    """Every rule's checks on ``scene``."""
    kb = knowledge.current()
    floor = [o for o in scene.objects if o.level == "floor"]
    checks = [
        *_seats(kb, floor, _rows_of_seats(kb, scene)),
        *_nightstands(kb, floor),
        *_on_bed(kb, scene),
        *_walls(kb, scene, floor),
        *_media(kb, scene, floor),
        *_conversation(kb, floor),
        *_rugs(kb, floor),
    ]
    return FunctionalResult(checks=checks)

"""Functional groups on the placed floor: every member in its place by its anchor (``groups.yaml``).

After the floor level is laid out, each group of the knowledge base is applied wherever its anchor stands:
its members (named by the text or added by the room type) are assigned to the nearest anchor of the group
their type belongs to most specifically, and a member that is not where its rule puts it (a side of its
reference, a distance band, a facing) moves to the first free slot of that rule: inside the room, clear of
every other piece and of the doors' keep-clear zones. Rugs are laid under their reference.

What the text says wins: a requested member with a relation of its own to anything but its anchor (or to
the room: "by the window") stays where the layout put it. A member the text did not ask for (an essential
or an extra of the room type) that finds no slot by its anchor is left out and named in the report (never
parked along a wall), and so is one whose group has no anchor in the room (a nightstand without a bed).
"""

from __future__ import annotations

import logging
import math

import numpy as np
from shapely.geometry import Polygon

from .. import categories as cats
from .. import knowledge
from ..conventions import normalize_yaw
from ..knowledge import Group, GroupMember, KnowledgeBase
from ..planner.schema import RequirementPlan
from ..relations import Rel
from ..scene import MotifNode, SceneObject
from .state import SceneState

log = logging.getLogger("hsm.pipeline.groups")

WALKER = 0.2
"""Width (m) of the walker whose free floor a move must keep connected (SceneEval's navigability robot)."""
MARGIN = 0.03
"""Clearance (m) a moved member keeps from every other piece."""

_NORMAL = {"front": (0.0, 1.0), "back": (0.0, -1.0), "left": (-1.0, 0.0), "right": (1.0, 0.0)}


def _front(yaw_deg: float) -> np.ndarray:
    a = math.radians(yaw_deg)
    return np.array([math.sin(a), math.cos(a)])


def _world(ref: SceneObject, local: tuple[float, float]) -> np.ndarray:
    f = _front(ref.transform.yaw_deg)
    r = np.array([f[1], -f[0]])
    p = ref.transform.position
    return np.array([p[0], p[2]]) + local[0] * r + local[1] * f


def _local(ref: SceneObject, o: SceneObject) -> np.ndarray:
    f = _front(ref.transform.yaw_deg)
    r = np.array([f[1], -f[0]])
    d = np.array(
        [o.transform.position[0] - ref.transform.position[0], o.transform.position[2] - ref.transform.position[2]]
    )
    return np.array([float(d @ r), float(d @ f)])


def _yaw_of(v: np.ndarray) -> float:
    return normalize_yaw(math.degrees(math.atan2(float(v[0]), float(v[1]))))


def _member_yaw(ref: SceneObject, rule: GroupMember, n: tuple[float, float], keep: float) -> float:
    f = _front(ref.transform.yaw_deg)
    r = np.array([f[1], -f[0]])
    out = n[0] * r + n[1] * f  # the side's outward normal in the world
    if rule.facing == "anchor":
        return _yaw_of(-out)
    if rule.facing == "away":
        return _yaw_of(out)
    if rule.facing == "same":
        return normalize_yaw(ref.transform.yaw_deg)
    return keep


def slots(
    ref: SceneObject, member: SceneObject, rule: GroupMember, walls: Polygon | None = None
) -> list[tuple[float, float, float]]:
    """Candidate poses ``(x, z, yaw)`` of ``member`` by ``ref`` under ``rule``, in order of preference."""
    rw, _, rd = ref.dimensions
    mw, _, md = member.dimensions
    gap = min(rule.gap.max, rule.gap.min + 0.05) if rule.gap.max > rule.gap.min else rule.gap.min
    out = []
    for side in rule.sides:
        n = _NORMAL[side]
        yaw = _member_yaw(ref, rule, n, member.transform.yaw_deg)
        turned = abs(math.sin(math.radians(yaw - ref.transform.yaw_deg))) > 0.5
        ext_n = (mw if turned else md) if n[1] != 0 else (md if turned else mw)  # member's extent along the normal
        ext_t = (md if turned else mw) if n[1] != 0 else (mw if turned else md)  # and along the side
        half_n = rd / 2 if n[1] != 0 else rw / 2
        half_t = rw / 2 if n[1] != 0 else rd / 2
        dist = half_n + gap + ext_n / 2
        # along the side: for a left/right side, "head" is the reference's back end (-Z)
        room_t = max(0.0, half_t - ext_t / 2)
        ts = [t for t in (0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75) if abs(t) <= room_t + 1e-9]
        if rule.along == "head":
            ts = [-(half_t - ext_t / 2)] if n[1] == 0 else [0.0]
        elif rule.along == "foot":
            ts = [half_t - ext_t / 2] if n[1] == 0 else [0.0]
        elif rule.along == "spread":
            k = max(1, int(2 * half_t // max(rule.per_length or ext_t, ext_t)))
            ts = [(-half_t + (i + 0.5) * 2 * half_t / k) for i in range(k)]
        if rule.to_wall and walls is not None:
            hit = _wall_ahead(ref, n, walls)
            if hit is not None and rule.gap.min <= hit - half_n - ext_n <= rule.gap.max:
                dist = hit - ext_n / 2 - 0.01
            else:
                continue
        gaps = [dist] if rule.to_wall else [dist + k * 0.1 for k in range(int((rule.gap.max - gap) / 0.1) + 1)]
        for dd in gaps[:4]:
            for t in ts:
                local = (n[0] * dd + (t if n[1] != 0 else 0.0), n[1] * dd + (t if n[1] == 0 else 0.0))
                p = _world(ref, local)
                out.append((float(p[0]), float(p[1]), yaw))
    return out


def _wall_ahead(ref: SceneObject, n: tuple[float, float], walls: Polygon) -> float | None:
    """Distance (m) from ``ref``'s centre to the room's boundary along its side's normal ``n``."""
    from shapely.geometry import LineString

    c = _world(ref, (0.0, 0.0))
    tip = _world(ref, (n[0] * 50.0, n[1] * 50.0))
    hit = LineString([tuple(c), tuple(tip)]).intersection(walls.exterior)
    if hit.is_empty:
        return None
    pts = [np.array(g.coords[0]) for g in getattr(hit, "geoms", [hit])]
    return float(min(np.linalg.norm(p - c) for p in pts))


def _footprint(x: float, z: float, yaw: float, w: float, d: float) -> Polygon:
    f = _front(yaw)
    r = np.array([f[1], -f[0]])
    c = np.array([x, z])
    return Polygon([tuple(c + sx * w / 2 * r + sz * d / 2 * f) for sx, sz in ((-1, -1), (1, -1), (1, 1), (-1, 1))])


def _satisfied(ref: SceneObject, o: SceneObject, rule: GroupMember) -> bool:
    """Whether ``o`` already stands where ``rule`` puts it by ``ref`` (side, gap band, facing)."""
    gap = float(Polygon(ref.footprint()).distance(Polygon(o.footprint())))
    if not rule.gap.min - 0.05 <= gap <= rule.gap.max + 0.05:
        return False
    x, z = _local(ref, o)
    rw, _, rd = ref.dimensions
    side = (
        "front"
        if z > rd / 2 and abs(x) < rw / 2
        else "back"
        if z < -rd / 2 and abs(x) < rw / 2
        else "left"
        if x < -rw / 2
        else "right"
        if x > rw / 2
        else None
    )
    if side not in rule.sides:
        return False
    if rule.along == "head" and side in ("left", "right") and z > -rd / 2 + 0.75:
        return False
    want = _member_yaw(ref, rule, _NORMAL[side], o.transform.yaw_deg)
    return abs((o.transform.yaw_deg - want + 180.0) % 360.0 - 180.0) <= 30.0


def _explicit(plan: RequirementPlan, o: SceneObject, anchor: SceneObject) -> bool:
    """The text relates this requested member to something other than its anchor (or to the room)."""
    if o.requirement_id is None:
        return False
    shared = {r.relation for r in plan.relations if r.subject == anchor.requirement_id and r.target is None}
    for r in plan.relations:
        if r.subject != o.requirement_id or r.target in (anchor.requirement_id, o.requirement_id):
            continue
        if r.target is None and r.relation in shared:
            continue  # "a desk and chair under the window": the anchor is there, and the member goes with it
        return True
    return False


def _drop(st: SceneState, ids: set[str]) -> None:
    def prune(n: MotifNode) -> MotifNode | None:
        kids = [c for c in (prune(c) for c in n.children) if c is not None]
        left = [i for i in n.object_ids if i not in ids]
        if not kids and not left:
            return None
        return n.model_copy(update={"children": kids, "object_ids": left})

    st.objects = [o for o in st.objects if o.id not in ids]
    for i in ids:
        st.meshes.pop(i, None)
    st.motifs = [m for m in (prune(m) for m in st.motifs) if m is not None]


class _Floor:
    """The floor's free space: the room, the doors' keep-clear zones and the pieces' footprints."""

    def __init__(self, st: SceneState) -> None:
        self.room = st.room.polygon().buffer(1e-6)
        self.doors = st.room.door_clearance_boxes()
        self._nav: float | None = None
        self.fps = {
            o.id: Polygon(o.footprint())
            for o in st.objects
            if o.level == "floor" and not cats.is_floor_covering(o.category)
        }

    def nav(self, oid: str | None = None, fp: Polygon | None = None) -> float:
        """Share of the free floor (for a :data:`WALKER` m walker) in its largest connected part, with ``oid``'s
        footprint replaced by ``fp``: SceneEval's navigability, so that no move cuts the floor in two."""
        from shapely.ops import unary_union

        fps = [p for k, p in self.fps.items() if k != oid] + ([fp] if fp is not None else [])
        floor = self.room.buffer(-WALKER / 2)
        free = floor.difference(unary_union(fps).buffer(WALKER / 2)) if fps else floor
        parts = list(getattr(free, "geoms", [free]))
        total = sum(g.area for g in parts)
        return max((g.area for g in parts), default=0.0) / total if total > 0 else 1.0

    def keeps_nav(self, oid: str, fp: Polygon) -> bool:
        """Whether moving ``oid`` to ``fp`` keeps the floor as walkable as it is."""
        if self._nav is None:
            self._nav = self.nav()
        return self.nav(oid, fp) >= self._nav - 1e-3

    def moved(self, oid: str, fp: Polygon) -> None:
        self.fps[oid] = fp
        self._nav = None

    def free(self, oid: str, fp: Polygon) -> bool:
        if not self.room.contains(fp) or any(fp.intersects(d) for d in self.doors):
            return False
        grown = fp.buffer(MARGIN)
        return not any(grown.intersects(p) for k, p in self.fps.items() if k != oid)


def _move(st: SceneState, o: SceneObject, x: float, z: float, yaw: float) -> SceneObject:
    new = o.model_copy(
        update={
            "transform": o.transform.model_copy(
                update={"position": (round(x, 9), 0.0, round(z, 9)), "yaw_deg": normalize_yaw(round(yaw, 9))}
            )
        }
    )
    st.objects = [new if k.id == o.id else k for k in st.objects]
    return new


def home_group(kb: KnowledgeBase, category: str, present: list[str]) -> tuple[Group, GroupMember] | None:
    """The group a piece of type ``category`` belongs to, with its rule: the most specific group whose anchor
    stands in the room (``present``: the categories there), else the most specific one."""
    gs = kb.groups_with_member(category) if category in kb else []
    if not gs:
        return None
    g = next((g for g in gs if any(kb.anchors(g, c) for c in present)), gs[0])
    rule = kb.member_rule(g, category)
    return (g, rule) if rule is not None else None


def arrange_groups(st: SceneState, plan: RequirementPlan) -> None:
    """Move every floor member of a functional group to its place by its anchor; leave out the room type's
    pieces that have none (said in the report)."""
    kb = knowledge.current()
    floor = _Floor(st)
    drop: set[str] = set()
    present = sorted({o.category for o in st.objects if o.level == "floor"})
    homes = {c: home_group(kb, c, present) for c in present}

    def _home(_kb: KnowledgeBase, o: SceneObject) -> tuple[Group, GroupMember] | None:
        return homes.get(o.category)

    for g in kb.groups.values():
        objs = {o.id: o for o in st.objects if o.level == "floor"}
        anchors = [o for o in objs.values() if kb.anchors(g, o.category) and o.dimensions[1] >= g.min_height]
        if g.anchor_to_wall:
            anchors = [_to_wall(st, plan, floor, a) for a in anchors]
            objs.update({a.id: a for a in anchors})
        for rule in g.members:
            if rule.on_top:
                continue  # the small-object level puts it on its reference
            members = [
                o
                for o in objs.values()
                if (h := _home(kb, o)) is not None and h[0] is g and h[1] is rule and o.id not in drop
            ]
            if not members:
                continue
            refs = (
                anchors
                if rule.ref is None
                else [
                    o
                    for o in objs.values()
                    if (h := _home(kb, o)) is not None and h[0] is g and h[1].category == rule.ref and o.id not in drop
                ]
            )
            if not refs and rule.under:
                refs = anchors  # no coffee table: the rug goes under the sofa's front
            if not refs:
                if not anchors:
                    for o in members:
                        if (
                            o.requirement_id is None
                            and rule.needs_anchor
                            and _exact(kb, rule, o.category)
                            and not _has_place(kb, o, present)
                        ):
                            drop.add(o.id)
                            st.report.warn(
                                f"{o.category.replace('_', ' ')} left out: a {g.name} piece needs "
                                f"a {g.anchor[0] if g.anchor else g.exact[0]} to stand by, and there is none"
                            )
                continue
            load: dict[str, int] = {}
            for o in sorted(members, key=lambda m: (m.requirement_id is None, m.id)):
                ref = min(
                    refs,
                    key=lambda r: (
                        load.get(r.id, 0) >= rule.max,
                        float(Polygon(r.footprint()).distance(Polygon(o.footprint()))),
                    ),
                )
                if load.get(ref.id, 0) >= rule.max:
                    if o.requirement_id is None and _exact(kb, rule, o.category):
                        drop.add(o.id)
                        st.report.warn(
                            f"{o.category.replace('_', ' ')} left out: every {ref.category.replace('_', ' ')}"
                            f" already has its {rule.category.replace('_', ' ')}s"
                        )
                    continue
                load[ref.id] = load.get(ref.id, 0) + 1
                anchor = (
                    ref
                    if rule.ref is None
                    else min(
                        anchors or [ref], key=lambda a: float(Polygon(a.footprint()).distance(Polygon(ref.footprint())))
                    )
                )
                if _explicit(plan, o, anchor):
                    continue
                if rule.under:
                    _lay_under(st, ref, o, rule)
                    continue
                if _satisfied(ref, o, rule):
                    continue
                placed = False
                for x, z, yaw in slots(ref, o, rule, st.room.polygon()):
                    fp = _footprint(x, z, yaw, o.dimensions[0], o.dimensions[2])
                    if floor.free(o.id, fp) and floor.keeps_nav(o.id, fp):
                        o = _move(st, o, x, z, yaw)
                        floor.moved(o.id, fp)
                        objs[o.id] = o
                        placed = True
                        log.info("group %s: %s moved to its place by %s", g.name, o.id, ref.id)
                        break
                if not placed and o.requirement_id is None and _exact(kb, rule, o.category):
                    drop.add(o.id)
                    floor.fps.pop(o.id, None)
                    st.report.warn(
                        f"{o.category.replace('_', ' ')} left out: no free place by the "
                        f"{ref.category.replace('_', ' ')} ({g.name})"
                    )
    if drop:
        _drop(st, drop)
    _rest_on_rugs_again(st)


WALL_STEP = 0.25
"""Step (m) along a wall between the spots tried for an anchor that belongs against one."""


def _to_wall(st: SceneState, plan: RequirementPlan, floor: _Floor, o: SceneObject) -> SceneObject:
    """``o`` with its back to a wall (a bed's headboard) when it stands away from every wall, the text says
    nothing of where it stands, and a free spot along a wall takes it (the nearest one); else ``o`` as it is."""
    if o.requirement_id is not None and any(
        r.subject == o.requirement_id and r.relation != Rel.AGAINST_WALL for r in plan.relations
    ):
        return o  # the text places it (by the window, in the middle): only "against the wall" agrees
    w, _, d = o.dimensions
    f = _front(o.transform.yaw_deg)
    c = np.array([o.transform.position[0], o.transform.position[2]])
    back = c - f * d / 2
    walls = st.room.walls()
    if any(_near_wall(back, wall, f) for wall in walls):
        return o
    best: tuple[float, float, float, float] | None = None
    for wall in walls:
        for k in range(int((wall.length - w) / WALL_STEP) + 1):
            u = w / 2 + k * WALL_STEP
            p = wall.point_at(u) + wall.inward * (d / 2 + 0.01)
            yaw = wall.facing_yaw
            fp = _footprint(float(p[0]), float(p[1]), yaw, w, d)
            dist = float(np.linalg.norm(p - c))
            if (best is None or dist < best[0]) and floor.free(o.id, fp):
                best = (dist, float(p[0]), float(p[1]), yaw)
    if best is None or not floor.keeps_nav(o.id, _footprint(best[1], best[2], best[3], w, d)):
        return o
    moved = _move(st, o, best[1], best[2], best[3])
    floor.moved(o.id, Polygon(moved.footprint()))
    log.info("group: %s moved with its back to a wall", o.id)
    return moved


def _near_wall(back: np.ndarray, wall, front: np.ndarray) -> bool:
    rel = back - wall.start
    u = float(rel @ wall.direction)
    n = float(rel @ wall.inward)
    return -0.05 <= u <= wall.length + 0.05 and abs(n) <= 0.15 and float(front @ wall.inward) > 0.97


def _has_place(kb: KnowledgeBase, o: SceneObject, present: list[str]) -> bool:
    """Whether ``o`` anchors a group itself (an armchair: a reading corner) or belongs to another group whose
    anchor is in the room: then it is not left out for want of this group's anchor."""
    if any(kb.anchors(g, o.category) for g in kb.groups.values()):
        return True
    return any(any(kb.anchors(g, c) for c in present) for g in kb.groups_with_member(o.category))


def _exact(kb: KnowledgeBase, rule: GroupMember, name: str) -> bool:
    """Whether ``name`` is a kind of the rule's own category (a nightstand), not only of an ``also`` type (any
    chair): only such pieces are left out for want of a place."""
    return kb.is_a(name, rule.category)


def _lay_under(st: SceneState, ref: SceneObject, rug: SceneObject, rule: GroupMember) -> None:
    """Centre a rug under its reference (a bed's lower part for ``along: foot``), turned with it."""
    if (
        float(Polygon(rug.footprint()).intersection(Polygon(ref.footprint())).area)
        >= 0.25 * Polygon(ref.footprint()).area
    ):
        return
    rd = ref.dimensions[2]
    shift = rd / 2 - min(rd / 2, rug.dimensions[2] / 2) if rule.along == "foot" else 0.0
    p = _world(ref, (0.0, shift))
    fp = _footprint(float(p[0]), float(p[1]), ref.transform.yaw_deg, rug.dimensions[0], rug.dimensions[2])
    if st.room.polygon().buffer(1e-6).contains(fp):
        _move(st, rug, float(p[0]), float(p[1]), ref.transform.yaw_deg)


def _rest_on_rugs_again(st: SceneState) -> None:
    """Furniture stands on the rugs under it (and on the floor where a rug moved away)."""
    from .floor import RUG_HEIGHT

    rugs = [Polygon(o.footprint()) for o in st.objects if o.level == "floor" and cats.is_floor_covering(o.category)]
    out = []
    for o in st.objects:
        if o.level == "floor" and not cats.is_floor_covering(o.category) and o.transform.position[1] < 0.05:
            fp = Polygon(o.footprint())
            y = RUG_HEIGHT if any(fp.intersection(r).area > 1e-4 for r in rugs) else 0.0
            if abs(y - o.transform.position[1]) > 1e-9:
                x, _, z = o.transform.position
                o = o.model_copy(update={"transform": o.transform.model_copy(update={"position": (x, y, z)})})
        out.append(o)
    st.objects = out

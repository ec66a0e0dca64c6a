"""Complete a plan from its room type: the objects a room of that type holds and how they are arranged.

A text that names a room type and nothing else ("a pharmacy", "a classroom for 24 pupils") gets the
room type's essential objects as its requirements, counted per person or per square metre of floor
and arranged by the room type's templates (:mod:`hsm.knowledge`). A text that names objects keeps
them; the essentials it does not name are added later as extras, after everything it asked for.

Counts: ``per_person`` uses the people the text names ("for 24 pupils"), else the room type's
typical number; ``per_area`` uses the floor area of the given room, else the room type's typical area.
"""

from __future__ import annotations

from ..knowledge import KnowledgeBase, RoomType
from ..planner.schema import ArrangementSpec, ObjectRequirement, Relation, RequirementPlan
from ..relations import Rel

_ROOM_RELATION = {
    "along_walls": Rel.AGAINST_WALL,
    "front_wall": Rel.AGAINST_WALL,
    "center": Rel.MIDDLE_OF_ROOM,
    "reception_by_door": Rel.NEXT_TO_DOOR,
    "corner": Rel.CORNER_OF_ROOM,
}
"""Templates that put their objects in one place of the room."""


SEAT_WIDTH = 0.6
"""Table edge (m) one seat takes, for the seats a table comes with."""


def _seats_for(motif: str, table: ObjectRequirement) -> int:
    """How many seats a table of this size comes with: one in front of a desk or an island; along a bar
    counter one per :data:`SEAT_WIDTH`; round a table one per :data:`SEAT_WIDTH` of each long side and one at
    each short side 0.8 m or wider (a 1.6 x 0.9 m dining table seats 6)."""
    w, _, d = table.dimensions
    long, short = max(w, d), min(w, d)
    if motif == "in_front_of":
        return 1
    if motif == "row":
        return max(1, int(long / SEAT_WIDTH))
    return max(2, 2 * int(long / SEAT_WIDTH) + (2 if short >= 0.8 else 0))


def with_seats(kb: KnowledgeBase, plan: RequirementPlan) -> RequirementPlan:
    """The plan with the seats a table, desk or counter it names usually comes with (its knowledge-base
    companion seat with a motif: chairs round a conference table, a chair at a desk, stools at a bar), when
    the text names no seat of that kind; round a table only where the room type seats people so (a dining
    room's chairs, not a kitchen's); said in the plan's notes."""
    objs = list(plan.objects)
    notes = list(plan.notes)
    next_id = max((o.id for o in objs), default=-1) + 1
    rt = kb.rooms.get(plan.room_type)
    for o in plan.objects:
        if o.kind != "floor" or o.amount != 1 or not kb.ancestors(o.name):  # known, or known by its head
            continue
        comp = next(
            (
                c
                for a in kb.ancestors(o.name)
                for c in kb.object(a).companions
                if c.motif is not None and c.category in kb and kb.has_role(c.category, "seat")
            ),
            None,
        )
        if comp is None:
            continue
        if any(kb.same_kind(x.name, comp.category) for x in objs):
            continue  # the text names such seats ("a chair", "four dining chairs"; a bean bag is no desk chair)
        if _seated(kb, o.name, objs):
            continue  # seats the text gives take the table's places (benches on its long sides, armchairs at its ends)
        if (
            comp.motif != "in_front_of"
            and rt is not None
            and not any(
                ro.category in kb and kb.is_a(ro.category, comp.category) for ro in (*rt.essential, *rt.optional)
            )
        ):
            continue  # a table in a room whose type seats nobody round it (a kitchen's work table)
        n = _seats_for(comp.motif or "", o)
        seat = kb.object(comp.category)
        objs.append(
            ObjectRequirement(
                id=next_id,
                name=seat.name,
                kind=seat.kind,
                amount=n,
                dimensions=seat.size.typical,
                description=seat.name.replace("_", " "),
                exact=True,
            )
        )
        notes.append(
            f"{n} {seat.name.replace('_', ' ')} added at the {o.description or o.name}: the text names no seat for it"
        )
        next_id += 1
    if len(objs) == len(plan.objects):
        return plan
    return plan.model_copy(update={"objects": objs, "notes": notes})


def _seated(kb: KnowledgeBase, table: str, objs: list[ObjectRequirement]) -> bool:
    """Whether the text names floor seats that are members of a functional group ``table`` anchors and that
    the text does not give to a group of their own (a bench, an armchair without a sofa): they take its seats."""
    for g in kb.groups.values():
        if not kb.anchors(g, table):
            continue
        for x in objs:
            if (
                x.kind != "floor"
                or x.name not in kb
                or not kb.has_role(x.name, "seat")
                or kb.member_rule(g, x.name) is None
            ):
                continue
            home = next(
                (h for h in kb.groups_with_member(x.name) if any(kb.anchors(h, y.name) for y in objs if y.name in kb)),
                None,
            )
            if home is g:
                return True
    return False


def essential_seats_taken(kb: KnowledgeBase, plan: RequirementPlan, category: str) -> bool:
    """Whether an essential seat ``category`` (a dining room's dining chairs) is not needed: the plan's tables
    are seated by the seats the text names."""
    if category not in kb or not kb.has_role(category, "seat"):
        return False
    tables = [o for o in plan.objects if o.kind == "floor" and o.name in kb and kb.has_role(o.name, "table_like")]
    return bool(tables) and all(_seated(kb, t.name, list(plan.objects)) for t in tables)


def room_type(kb: KnowledgeBase, plan: RequirementPlan) -> RoomType | None:
    return kb.rooms.get(plan.room_type)


def _requested(kb: KnowledgeBase, plan: RequirementPlan, name: str) -> bool:
    for o in plan.objects:
        if kb.same_kind(o.name, name):
            return True
    return False


def essentials(
    kb: KnowledgeBase, rt: RoomType, area: float, people: int | None, plan: RequirementPlan, start_id: int
) -> RequirementPlan:
    """The room type's essential objects the plan does not already ask for, as requirements with the
    room type's arrangements; ids from ``start_id`` on."""
    people = people or rt.people
    objs: list[ObjectRequirement] = []
    rels: list[Relation] = []
    by_name: dict[str, int] = {}
    for ro in rt.essential:
        if ro.category not in kb or any(_requested(kb, plan, c) for c in (ro.category, *ro.alternatives)):
            continue
        if essential_seats_taken(kb, plan, ro.category):
            continue
        n = ro.amount(area, people)
        if n <= 0:
            continue
        o = kb.object(ro.category)
        rid = start_id + len(objs)
        by_name[o.name] = rid
        objs.append(
            ObjectRequirement(
                id=rid,
                name=o.name,
                kind=o.kind,
                amount=min(n, 200),
                dimensions=o.size.typical,
                description=o.name.replace("_", " "),
                attributes=list(ro.attributes),
                exact=True,
            )
        )
    for t in rt.templates:
        present = [by_name[c] for c in t.objects if c in by_name]
        if not present:
            continue
        if t.arrangement in _ROOM_RELATION:
            for rid in present:
                rels.append(Relation(subject=rid, relation=_ROOM_RELATION[t.arrangement].value))  # type: ignore[arg-type]
            continue
        anchor = by_name.get(t.objects[0])
        rest = [by_name[c] for c in t.objects[1:] if c in by_name]
        if t.arrangement in ("rows_facing_front", "grid", "islands"):
            rows = t.params.get("rows")
            targets = rest if t.arrangement == "rows_facing_front" else [by_name[c] for c in t.objects if c in by_name]
            for rid in targets:
                _arrange(
                    objs, rid, ArrangementSpec(kind="grid", rows=rows if isinstance(rows, int) else None, cols=None)
                )
                if t.arrangement == "rows_facing_front" and anchor is not None:
                    rels.append(Relation(subject=rid, relation=Rel.FACE_TO.value, target=anchor))  # type: ignore[arg-type]
            if t.arrangement == "rows_facing_front" and anchor is not None:
                rels.append(Relation(subject=anchor, relation=Rel.AGAINST_WALL.value))  # type: ignore[arg-type]
        elif t.arrangement in ("tables_with_chairs", "circle", "u_shape") and anchor is not None:
            for rid in rest:
                rels.append(Relation(subject=rid, relation=Rel.SURROUND.value, target=anchor))  # type: ignore[arg-type]
    return RequirementPlan(room_type=rt.name, objects=objs, relations=rels)


def _arrange(objs: list[ObjectRequirement], rid: int, spec: ArrangementSpec) -> None:
    for k, o in enumerate(objs):
        if o.id == rid and o.amount > 1:
            objs[k] = o.model_copy(update={"arrangement": spec})


def complete(kb: KnowledgeBase, plan: RequirementPlan, area: float | None, people: int | None) -> RequirementPlan:
    """``plan`` itself, or, when it names no object, the room type's essentials as its requirements."""
    rt = room_type(kb, plan)
    if plan.objects or rt is None:
        return plan
    extra = essentials(kb, rt, area if area is not None else rt.area.typical, people, plan, 0)
    note = (
        f"the text names no objects: a complete {rt.name} from the knowledge base "
        f"({', '.join(f'{o.amount} {o.name}' for o in extra.objects)})"
    )
    return plan.model_copy(
        update={
            "objects": extra.objects,
            "relations": extra.relations,
            "notes": [*[n for n in plan.notes if not n.startswith("no objects")], note],
        }
    )

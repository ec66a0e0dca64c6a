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


def room_type(kb: KnowledgeBase, plan: RequirementPlan) -> RoomType | None:
    return kb.rooms.get(plan.room_type)


def _requested(kb: KnowledgeBase, plan: RequirementPlan, name: str) -> bool:
    for o in plan.objects:
        if o.name == name or (o.name in kb and name in kb and (kb.is_a(o.name, name) or kb.is_a(name, o.name))):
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

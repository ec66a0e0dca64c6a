"""The evaluator's spatial predicates for OOR and OAR: :mod:`hsm.relations` on the objects' boxes.

Every verdict is :func:`hsm.relations.holds` (object–object) or :func:`hsm.relations.room_holds`
(object–room) on the oriented bounding box of each object (its default-pose box, as SceneEval
uses), with SceneEval's definitions and thresholds; the table of definitions is in
:mod:`hsm.relations.score` and :mod:`hsm.relations.room`, and ``docs/conventions.md``.
Relation names in annotations are read by :func:`hsm.relations.parse_name`, so the
annotation's ``next_to``, ``beside`` or ``adjacent_to`` are the same predicate.

Where hsm differs from SceneEval: distances and face_to rays are measured to the reference's
*box*, not its mesh; shares are integrated exactly instead of sampled; ``between`` (and a
``middle_of`` with two references) is hsm's own definition, SceneEval having none.
"""

from __future__ import annotations

from .. import relations as R
from ..relations import Boxes, Rel, RoomFrame
from ..relations.score import LAYOUT_ONLY
from .geometry import EvalObject, EvalScene


def box_of(o: EvalObject) -> Boxes:
    """The object's oriented box (world), with heights."""
    return Boxes.from_bounds(o.obj.transform.position, o.yaw_deg, o.local_bounds[0], o.local_bounds[1])


def room_of(es: EvalScene) -> RoomFrame:
    """The scene's room as :mod:`hsm.relations.room` sees it (floor at the lowest object, as in SceneEval)."""
    cached = es.__dict__.get("_room_frame")
    if cached is None:
        cached = RoomFrame.of(es.room, floor_y=es.floor_y)
        es.__dict__["_room_frame"] = cached
    return cached


def footprint_distance(a: EvalObject, b: EvalObject) -> float:
    return float(a.footprint.distance(b.footprint))


def holds(rel: Rel | str, a: EvalObject, b: EvalObject) -> bool:
    """``a <rel> b`` on the two boxes."""
    return bool(R.holds(Rel(rel), box_of(a), box_of(b))[0])


def between(a: EvalObject, b: EvalObject, c: EvalObject) -> bool:
    return bool(R.between_score(box_of(a), box_of(b), box_of(c))[0] > R.thresholds.HOLDS_ABOVE)


def surround_count(subjects: list[EvalObject], refs: list[EvalObject]) -> int:
    """Subjects around one reference: the subjects next to it, when SceneEval's surround score of that
    ring is above 0.5 (0 otherwise; the best reference counts)."""
    best = 0
    for b in refs:
        ring = [a for a in subjects if a is not b and holds(Rel.NEXT_TO, a, b)]
        if R.surround_score([_centre(a) for a in ring], _centre(b)) > R.thresholds.HOLDS_ABOVE:
            best = max(best, len(ring))
    return best


def _centre(o: EvalObject) -> tuple[float, float, float]:
    bx = box_of(o)
    assert bx.cy is not None
    return float(bx.cx[0]), float(bx.cy[0]), float(bx.cz[0])


def on_each_side_count(subjects: list[EvalObject], refs: list[EvalObject]) -> int:
    """Subjects on two opposite sides of one reference (left and right, or front and back), when both sides
    have one (else 0)."""
    best = 0
    for b in refs:
        for one, other in ((Rel.LEFT_OF, Rel.RIGHT_OF), (Rel.IN_FRONT_OF, Rel.BEHIND)):
            first = [a for a in subjects if a is not b and holds(one, a, b)]
            second = [a for a in subjects if a is not b and holds(other, a, b)]
            if first and second:
                best = max(best, len(first) + len(second))
    return best


def room_holds(rel: Rel | str, a: EvalObject, es: EvalScene, element: str | None = None) -> bool:
    """``a <rel> room``; distance relations (``next_to``, ``near``, ...) to the given ``element``
    (``wall``, ``door``, ``window``; a wall when none is given)."""
    rel = Rel(rel)
    if R.info(rel).is_room:
        return R.room_holds(rel, box_of(a), room_of(es))
    kind = (element or "wall").lower()
    kind = "door" if kind.startswith("door") else "window" if kind.startswith("window") else "wall"
    return R.element_score(rel, box_of(a), room_of(es), kind) > R.thresholds.HOLDS_ABOVE


ROOM_DISTANCE = frozenset({Rel.NEXT_TO, Rel.NEAR, Rel.ACROSS_FROM, Rel.FAR})
"""Object relations that also apply to a wall, door or window (SceneEval's architecture predicates)."""


def read_relation(name: str, room: bool = False) -> Rel | None:
    """The relation an annotation names, or ``None`` when hsm has no geometric definition for it."""
    try:
        rel = R.parse_name(name, room=room)
    except KeyError:
        return None
    if room and not (R.info(rel).is_room or rel in ROOM_DISTANCE):
        return None
    if rel in LAYOUT_ONLY:
        return None
    return rel


# --- named predicates (the relations above, by name; ``pred(a, b)`` / ``pred(a, scene, ref)``) --------------


def _object_predicate(rel: Rel):
    def pred(a: EvalObject, b: EvalObject) -> bool:
        return holds(rel, a, b)

    pred.__name__ = rel.value
    pred.__doc__ = R.info(rel).summary
    return pred


def _room_predicate(rel: Rel):
    def pred(a: EvalObject, es: EvalScene, ref: str | None = None) -> bool:
        return room_holds(rel, a, es, ref)

    pred.__name__ = rel.value
    pred.__doc__ = R.info(rel).summary
    return pred


next_to = _object_predicate(Rel.NEXT_TO)
near = _object_predicate(Rel.NEAR)
far = _object_predicate(Rel.FAR)
across_from = _object_predicate(Rel.ACROSS_FROM)
left_of = _object_predicate(Rel.LEFT_OF)
right_of = _object_predicate(Rel.RIGHT_OF)
in_front_of = _object_predicate(Rel.IN_FRONT_OF)
behind = _object_predicate(Rel.BEHIND)
side_of = _object_predicate(Rel.SIDE_OF)
on_top = _object_predicate(Rel.ON_TOP)
inside_of = _object_predicate(Rel.INSIDE_OF)
above = _object_predicate(Rel.ABOVE)
under = _object_predicate(Rel.UNDER)
face_to = _object_predicate(Rel.FACE_TO)
middle_of_object = _object_predicate(Rel.MIDDLE_OF)


def middle_of(a: EvalObject, b: EvalObject, c: EvalObject | None = None) -> bool:
    """``a`` in the middle of ``b`` (centres within 0.294 m); with a second reference, between ``b`` and ``c``."""
    return between(a, b, c) if c is not None else holds(Rel.MIDDLE_OF, a, b)


against_wall = _room_predicate(Rel.AGAINST_WALL)
on_wall = _room_predicate(Rel.ON_WALL)
corner_of_room = _room_predicate(Rel.CORNER_OF_ROOM)
middle_of_room = _room_predicate(Rel.MIDDLE_OF_ROOM)
hang_from_ceiling = _room_predicate(Rel.HANG_FROM_CEILING)
inside_room = _room_predicate(Rel.INSIDE_ROOM)


def arch_next_to(a: EvalObject, es: EvalScene, ref: str | None = None) -> bool:
    return room_holds(Rel.NEXT_TO, a, es, ref)


def arch_near(a: EvalObject, es: EvalScene, ref: str | None = None) -> bool:
    return room_holds(Rel.NEAR, a, es, ref)


def arch_across_from(a: EvalObject, es: EvalScene, ref: str | None = None) -> bool:
    return room_holds(Rel.ACROSS_FROM, a, es, ref)


__all__ = [
    "ROOM_DISTANCE",
    "box_of",
    "between",
    "holds",
    "on_each_side_count",
    "read_relation",
    "room_holds",
    "room_of",
    "surround_count",
    "footprint_distance",
]

"""Each relation of the plan, judged on the finished scene with the evaluator's definitions.

The scene report lists every relation of the plan (``Report.relations``): the placed subject
objects, how many satisfy it, and whether subject and reference lie in different motifs — a
relation inside one motif is realised by the motif program, one across motifs by the layout
solver's soft relations, and both are judged here by :mod:`hsm.relations` on the objects'
boxes, as ``hsm eval`` judges them.
"""

from __future__ import annotations

from typing import Any

from .. import relations as R
from ..planner.schema import Relation, RequirementPlan
from ..relations import Boxes, Rel, RoomFrame
from ..scene import MotifNode, RelationCheck, SceneObject

HOLDS = R.thresholds.HOLDS_ABOVE


def object_box(o: SceneObject) -> Boxes:
    """The object's box from its pose and dimensions (origin at the bottom centre, :mod:`hsm.conventions`)."""
    w, h, d = o.dimensions
    return Boxes.from_bounds(o.transform.position, o.transform.yaw_deg, (-w / 2, 0.0, -d / 2), (w / 2, h, d / 2))


def _holds(rel: Rel, a: SceneObject, b: SceneObject) -> bool:
    return bool(R.score(rel, object_box(a), object_box(b))[0] > HOLDS)


def _centre(o: SceneObject) -> tuple[float, float, float]:
    b = object_box(o)
    assert b.cy is not None
    return float(b.cx[0]), float(b.cy[0]), float(b.cz[0])


def _label(plan: RequirementPlan, rid: int | None) -> str | None:
    if rid is None:
        return None
    try:
        return f"{plan.by_id(rid).name} #{rid}"
    except KeyError:
        return f"#{rid}"


def check_relation(
    r: Relation, plan: RequirementPlan, objects: list[SceneObject], room: Any, root_of: dict[str, str] | None = None
) -> RelationCheck:
    """One relation judged on the placed objects; ``root_of`` maps object ids to their top-level motif."""
    root_of = root_of or {}
    subj = [o for o in objects if o.requirement_id == r.subject]
    refs = [o for o in objects if r.target is not None and o.requirement_id == r.target]
    extra = [o for o in objects if r.extra_target is not None and o.requirement_id == r.extra_target]
    rel = Rel(r.relation)
    out = RelationCheck(
        subject=_label(plan, r.subject) or "",
        relation=rel.value,
        target=_label(plan, r.target),
        extra_target=_label(plan, r.extra_target),
        objects=[o.id for o in subj],
    )
    if not subj:
        return out.model_copy(update={"note": "the subject was not placed"})
    if r.target is not None and not refs:
        return out.model_copy(update={"note": "the reference was not placed"})
    motifs = {root_of.get(o.id, o.motif_id) for o in subj}
    out.across_motifs = bool(refs) and not motifs & {root_of.get(o.id, o.motif_id) for o in refs}
    if R.info(rel).is_room:
        floor_y = min((o.bottom() for o in objects), default=0.0)
        frame = RoomFrame.of(room, floor_y=floor_y)
        n = sum(R.room_holds(rel, object_box(a), frame) for a in subj)
    elif rel == Rel.SURROUND:
        best = 0
        for b in refs:
            ring = [a for a in subj if _holds(Rel.NEXT_TO, a, b)]
            if len(ring) == len(subj) and R.surround_score([_centre(a) for a in ring], _centre(b)) > HOLDS:
                best = len(ring)
        n = best
    elif rel == Rel.ON_EACH_SIDE:
        n = 0
        for b in refs:
            for one, other in ((Rel.LEFT_OF, Rel.RIGHT_OF), (Rel.IN_FRONT_OF, Rel.BEHIND)):
                first = [a for a in subj if _holds(one, a, b)]
                second = [a for a in subj if _holds(other, a, b)]
                if first and second:
                    n = max(n, len(first) + len(second))
    elif rel == Rel.BETWEEN or (rel == Rel.MIDDLE_OF and r.extra_target is not None):
        pool = extra if r.extra_target is not None and r.extra_target != r.target else refs
        n = sum(
            any(
                R.between_score(object_box(a), object_box(b), object_box(c))[0] > HOLDS
                for b in refs
                for c in pool
                if c is not b
            )
            for a in subj
        )
    else:
        n = sum(any(_holds(rel, a, b) for b in refs if b is not a) for a in subj)
    out.satisfied = int(n)
    out.holds = int(n) == len(subj)
    return out


def check_relations(
    plan: RequirementPlan, objects: list[SceneObject], room: Any, motifs: list[MotifNode] | None = None
) -> list[RelationCheck]:
    """Every relation of ``plan`` judged on the placed ``objects`` (see the module doc); ``motifs``: the
    scene's motif trees, to tell relations inside one motif from relations across motifs."""
    root_of = {oid: m.id for m in motifs or [] for oid in m.all_object_ids()}
    return [check_relation(r, plan, objects, room, root_of) for r in plan.relations]


__all__ = ["check_relation", "check_relations", "object_box"]

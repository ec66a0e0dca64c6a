"""Scorer for planner decompositions against annotated prompts (``dev_scenes.jsonl``).

Each annotated scene lists ``counts`` ``[op, n, category]``, ``attributes`` ``[op, n, category, attr]``,
``object_relations`` ``[op, n, relation, subject, target(, target2)]`` and ``arch_relations``
``[op, n, relation, subject(, window|door)]`` with ``op`` in ``eq``/``ge``. A category is matched
by exact name first, then by shared category (synonym) through :func:`hsm.categories.lookup`, and
only when neither finds anything by a narrower category whose parent chain reaches it ("swivel
chair" is an office chair is a chair). Relation names are read by :func:`hsm.relations.parse_name`;
a more specific planned relation satisfies a broader annotated one (:data:`SATISFIED_BY`);
symmetric relations (``next_to``) match either way, and the two targets of ``middle_of`` are unordered.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from .. import categories as cats
from ..relations import Rel, info, parse_name, room_variant
from .schema import Relation, RequirementPlan

SATISFIED_BY: dict[Rel, frozenset[Rel]] = {
    Rel.SIDE_OF: frozenset({Rel.SIDE_OF, Rel.ON_EACH_SIDE, Rel.LEFT_OF, Rel.RIGHT_OF}),
    Rel.MIDDLE_OF: frozenset({Rel.MIDDLE_OF, Rel.BETWEEN}),
    Rel.BETWEEN: frozenset({Rel.MIDDLE_OF, Rel.BETWEEN}),
    Rel.ACROSS_FROM: frozenset({Rel.ACROSS_FROM, Rel.FACE_TO}),
    Rel.INSIDE_OF: frozenset({Rel.INSIDE_OF, Rel.ON_TOP}),
    Rel.ON_TOP: frozenset({Rel.ON_TOP, Rel.INSIDE_OF}),
}
"""Annotated relations a more specific planned one states: "on each side of" is a side_of, "between" a
middle_of, "across from (and facing)" an across_from; an object on a shelf is on_top and inside_of."""


def _norm(s: str) -> str:
    return cats.normalize(s).replace(" ", "").replace("-", "")


def _chain(name: str) -> set[str]:
    c, _ = cats.lookup(name)
    out: set[str] = set()
    while c is not None and c.name not in out:
        out.add(c.name)
        c = cats.find(c.parent) if c.parent else None
    return out


def match_objects(plan: RequirementPlan, category: str) -> list[int]:
    """Ids of plan objects that are ``category`` (exact name, then synonym, then narrower category)."""
    exact = [o.id for o in plan.objects if _norm(o.name) == _norm(category)]
    if exact:
        return exact
    want, _ = cats.lookup(category)
    if want is not None:
        same = [o.id for o in plan.objects if (cats.lookup(o.name)[0] or object()) == want]
        if same:
            return same
        return [o.id for o in plan.objects if want.name in _chain(o.name)]
    return []


def _ok(op: str, got: int, n: int) -> bool:
    return got == n if op == "eq" else got >= n


@dataclass
class SceneScore:
    id: str
    counts: list[tuple[str, bool]] = field(default_factory=list)
    relations: list[tuple[str, bool]] = field(default_factory=list)
    attributes: list[tuple[str, bool]] = field(default_factory=list)
    room_type: bool = False
    planned: list[tuple[str, bool]] = field(default_factory=list)
    """Each planned relation and whether some annotated relation is this one (for precision)."""


def score_scene(plan: RequirementPlan, ann: dict) -> SceneScore:
    s = SceneScore(id=ann.get("id", "?"), room_type=plan.room_type == ann.get("room_type"))
    amounts = {o.id: o.amount for o in plan.objects}
    for op, n, cat in ann.get("counts", []):
        got = sum(amounts[i] for i in match_objects(plan, cat))
        s.counts.append((f"{cat} {op} {n} (got {got})", _ok(op, got, int(n))))
    for op, n, cat, attr in ann.get("attributes", []):
        ids = match_objects(plan, cat)
        have = {_norm(a) for i in ids for a in plan.by_id(i).attributes}
        s.attributes.append((f"{cat} {attr}", _norm(attr) in have or _norm(attr).rstrip("d") in have
                             or _norm(attr) + "d" in have))
    for rel in ann.get("object_relations", []) + ann.get("arch_relations", []):
        s.relations.append((" ".join(map(str, rel[2:])), relation_present(plan, rel)))
    annotated = ann.get("object_relations", []) + ann.get("arch_relations", [])
    for r in plan.relations:
        judged = _judged(plan, r, annotated)
        if judged is None:
            continue
        names = [plan.by_id(i).name if i is not None else "" for i in (r.subject, r.target, r.extra_target)]
        desc = f"{names[0]} {r.relation} {' '.join(n for n in names[1:] if n)}".strip()
        s.planned.append((desc, judged))
    return s


PLACEMENT = frozenset({Rel.ON_TOP, Rel.INSIDE_OF, Rel.ON_WALL, Rel.AGAINST_WALL, Rel.HANG_FROM_CEILING})
"""Relations that say only where an object stands; annotators list them for some objects, not all."""

SAME_MEANING: dict[Rel, frozenset[Rel]] = {
    Rel.IN_FRONT_OF: frozenset({Rel.FACE_TO}),
    Rel.FACE_TO: frozenset({Rel.IN_FRONT_OF, Rel.ACROSS_FROM}),
    Rel.NEXT_TO: frozenset({Rel.SIDE_OF}),
    Rel.ACROSS_FROM: frozenset({Rel.FACE_TO}),
}
"""Planned relations that state an annotated one in other words: a chair "in front of" a desk faces it."""


def _judged(plan: RequirementPlan, r: Relation, annotated: list[list]) -> bool | None:
    """Whether planned relation ``r`` is one the annotation states (``None``: the annotation is silent).

    A relation is judged when the annotation relates the same two categories, or when it is not a
    placement relation and the annotation relates its subject at all; a placement relation of an object
    the annotation places nowhere is not judged (annotations list some placements, not all).
    """
    alone = plan.model_copy(update={"relations": [r]})
    if any(relation_present(alone, rel) for rel in annotated):
        return True
    for alt in SAME_MEANING.get(r.relation, frozenset()):
        other = plan.model_copy(update={"relations": [r.model_copy(update={"relation": alt})]})
        if any(relation_present(other, rel) for rel in annotated):
            return True
    about_subject = [rel for rel in annotated if r.subject in match_objects(plan, rel[3])]
    if r.target is not None and any(
        len(rel) > 4 and r.target in match_objects(plan, rel[4]) for rel in about_subject
    ):
        return False
    if Rel(r.relation) in PLACEMENT or info(r.relation).is_room:
        return None
    return False if about_subject else None


def relation_present(plan: RequirementPlan, rel: list) -> bool:
    subj, targets = rel[3], list(rel[4:])
    try:
        name = parse_name(rel[2])
    except KeyError:
        return False
    if targets and targets[0] in ("window", "door") and name in (Rel.NEXT_TO, Rel.FACE_TO):
        name, targets = room_variant(Rel.NEXT_TO, targets[0]) or name, []
    accepted = SATISFIED_BY.get(name, frozenset({name}))
    subs = set(match_objects(plan, subj))
    tsets = [set(match_objects(plan, t)) for t in targets]
    for r in plan.relations:
        if r.relation not in accepted:
            continue
        if not targets:
            if r.subject in subs:
                return True
            continue
        got = [x for x in (r.target, r.extra_target) if x is not None]
        pairs = [(r.subject, got)]
        if info(name).symmetric and r.target is not None:
            pairs.append((r.target, [r.subject]))
        for s_, g in pairs:
            if s_ not in subs or len(g) < len(tsets):
                continue
            if len(tsets) == 1 and g[0] in tsets[0]:
                return True
            if len(tsets) == 2 and ((g[0] in tsets[0] and g[1] in tsets[1]) or (g[1] in tsets[0] and g[0] in tsets[1])):
                return True
    return False


def load_annotations(path: str | Path) -> list[dict]:
    return [json.loads(line) for line in Path(path).read_text(encoding="utf-8").splitlines() if line.strip()]


def summarize(scores: list[SceneScore]) -> dict[str, float]:
    def frac(key: str) -> float:
        items = [ok for s in scores for (_, ok) in getattr(s, key)]
        return sum(items) / len(items) if items else 1.0

    return {"counts": frac("counts"), "relations": frac("relations"), "attributes": frac("attributes"),
            "relation_precision": frac("planned"),
            "room_type": sum(s.room_type for s in scores) / max(1, len(scores))}

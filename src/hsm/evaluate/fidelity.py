"""Fidelity metrics after SceneEval (``sceneeval_format.md`` §3.2): CNT, ATR, OOR, OAR — judged on the scene.

Every object is first matched to at most one annotated target category by what was placed
(:func:`.judges.match_category`: the placed asset's category, never the name that was asked
for; the targets are the categories of the ``counts`` specs plus any other category a spec
names). Then, per spec:

CNT ``[q, n, cat]``
    the number of objects matched to ``cat`` satisfies ``q n``.
ATR ``[q, n, cat, attr...]``
    the number of ``cat`` objects for which every attribute word holds
    (:func:`.attributes.judge`, from the object's box, mesh and materials) satisfies ``q n``; no
    ``cat`` object → fails. A spec with a word that can only be read from metadata (the planner's
    description, asset parameters) is not an ATR spec: it is reported apart, as ``ATR_meta``,
    and never counted in ATR.
OOR ``[q, n, relation, subject, ref...]``
    fails when the subject or any reference category has no matched object; otherwise the
    number of subject objects for which some choice of distinct reference objects satisfies the
    relation (:mod:`.predicates`, i.e. :mod:`hsm.relations` with SceneEval's definitions)
    satisfies ``q n``. ``surround`` counts the subjects next to one reference when SceneEval's
    surround score of that ring is above 0.5; ``on_each_side`` the subjects beside one reference
    with at least one on each side; ``middle_of`` with two references is ``between``. A relation
    with no geometric definition is *not* counted as satisfied (SceneEval counts an unmapped
    relation as satisfied); it fails and is listed under ``unjudged``.
OAR ``[q, n, relation, subject, (arch_ref)]``
    the number of subject objects satisfying the object–room relation (to the named wall, door
    or window for next_to / near / across_from / far) satisfies ``q n``; no subject object → fails.

Each metric is the share of satisfied specs: ``micro`` pools the specs of all
scenes, ``macro`` averages the per-scene shares over scenes that have such
specs. A scene without specs of a kind has no value for it (``None``), never NaN.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np

from .annotations import Annotation, Spec
from .attributes import judge
from .geometry import EvalObject, EvalScene
from .judges import match_category
from ..relations import Rel, info
from .attributes import METADATA, word_kind
from .predicates import between, holds, on_each_side_count, read_relation, room_holds, surround_count

MAX_GROUPS = 20_000
"""Cap on reference combinations tried per subject (between over many candidates)."""


@dataclass
class SpecResult:
    spec: str
    satisfied: bool
    count: int
    note: str = ""

    def as_dict(self) -> dict:
        return {"spec": self.spec, "satisfied": self.satisfied, "count": self.count, "note": self.note}


@dataclass
class FidelityResult:
    annotation_id: str
    matching: dict[str, str | None] = field(default_factory=dict)
    cnt: list[SpecResult] = field(default_factory=list)
    atr: list[SpecResult] = field(default_factory=list)
    atr_metadata: list[SpecResult] = field(default_factory=list)
    """Attribute specs with a word that only metadata can answer: reported, never counted in ATR."""
    oor: list[SpecResult] = field(default_factory=list)
    oar: list[SpecResult] = field(default_factory=list)
    unjudged: list[str] = field(default_factory=list)

    @staticmethod
    def _share(items: list[SpecResult]) -> float | None:
        return sum(r.satisfied for r in items) / len(items) if items else None

    def summary(self) -> dict:
        return {"CNT": self._share(self.cnt), "ATR": self._share(self.atr), "OOR": self._share(self.oor),
                "OAR": self._share(self.oar), "ATR_meta": self._share(self.atr_metadata),
                "n_specs": {"CNT": len(self.cnt), "ATR": len(self.atr), "OOR": len(self.oor), "OAR": len(self.oar),
                            "ATR_meta": len(self.atr_metadata)}}

    def details(self) -> dict:
        return {"annotation_id": self.annotation_id, "matching": self.matching,
                **{k: [r.as_dict() for r in getattr(self, k)] for k in ("cnt", "atr", "atr_metadata", "oor", "oar")},
                "unjudged": self.unjudged}


def _targets(ann: Annotation) -> list[str]:
    out: list[str] = []

    def add(name: str) -> None:
        if name and name not in out:
            out.append(name)

    for s in ann.counts:
        add(s.fields[-1])
    for s in ann.attributes:
        add(s.fields[0])
    for s in ann.object_relations:
        for name in s.fields[1:]:
            add(name.split(":")[0])
    for s in ann.arch_relations:
        add(s.fields[1])
    return out


def match_objects(es: EvalScene, ann: Annotation) -> dict[str, str | None]:
    targets = _targets(ann)
    return {o.id: match_category(o.obj, targets) for o in es.objects}


def _group(es: EvalScene, matching: dict[str, str | None]) -> dict[str, list[EvalObject]]:
    out: dict[str, list[EvalObject]] = {}
    for o in es.objects:
        t = matching.get(o.id)
        if t is not None:
            out.setdefault(t, []).append(o)
    return out


def _oor(spec: Spec, groups: dict[str, list[EvalObject]]) -> SpecResult:
    name, subj, *refs = spec.fields
    refs = [r.split(":")[0] for r in refs]
    label = spec.label()
    rel = read_relation(name)
    if rel is None or info(rel).is_room:
        return SpecResult(label, False, 0, f"unjudged relation {name!r}")
    missing = [c for c in (subj, *refs) if not groups.get(c)]
    if missing:
        return SpecResult(label, False, 0, f"no matched object for {', '.join(sorted(set(missing)))}")
    subjects = groups[subj]
    if rel == Rel.SURROUND:
        n = surround_count(subjects, groups[refs[0]])
        return SpecResult(label, spec.holds(n), n)
    if rel == Rel.ON_EACH_SIDE:
        n = on_each_side_count(subjects, groups[refs[0]])
        return SpecResult(label, spec.holds(n), n)
    ternary = rel == Rel.BETWEEN or (rel == Rel.MIDDLE_OF and len(refs) >= 2)
    if ternary and len(refs) < 2:
        return SpecResult(label, False, 0, f"{name!r} needs two references")
    count = 0
    for a in subjects:
        pools = [[b for b in groups[r] if b is not a] for r in refs]
        ok = False
        for k, combo in enumerate(itertools.product(*pools)):
            if k >= MAX_GROUPS:
                break
            if len({id(x) for x in combo}) < len(combo):
                continue
            ok = between(a, combo[0], combo[1]) if ternary else all(holds(rel, a, b) for b in combo)
            if ok:
                break
        count += ok
    return SpecResult(label, spec.holds(count), count)


def _oar(spec: Spec, groups: dict[str, list[EvalObject]], es: EvalScene) -> SpecResult:
    name, subj, *rest = spec.fields
    label = spec.label()
    rel = read_relation(name, room=True)
    if rel is None:
        return SpecResult(label, False, 0, f"unjudged relation {name!r}")
    subjects = groups.get(subj, [])
    if not subjects:
        return SpecResult(label, False, 0, f"no matched object for {subj}")
    ref = rest[0] if rest else None
    n = sum(room_holds(rel, a, es, ref) for a in subjects)
    return SpecResult(label, spec.holds(n), n)


def _atr(spec: Spec, groups: dict[str, list[EvalObject]], es: EvalScene) -> SpecResult:
    cat, *words = spec.fields
    objs = groups.get(cat, [])
    label = spec.label()
    if not objs:
        return SpecResult(label, False, 0, f"no matched object for {cat}")
    notes, n = [], 0
    for o in objs:
        verdicts = [judge(o, w, es) for w in words]
        n += all(v for v, _ in verdicts)
        notes.append(f"{o.id}: " + ", ".join(f"{w}={'y' if v else 'n'}({how})" for w, (v, how) in zip(words, verdicts)))
    return SpecResult(label, spec.holds(n), n, "; ".join(notes))


def _metadata_only(spec: Spec) -> bool:
    """A spec with a word no rule judges from the scene."""
    _, *words = spec.fields
    return any(word_kind(w) == METADATA for w in words)


def evaluate_fidelity(es: EvalScene, ann: Annotation) -> FidelityResult:
    matching = match_objects(es, ann)
    groups = _group(es, matching)
    res = FidelityResult(annotation_id=ann.id, matching=matching)
    for s in ann.counts:
        n = len(groups.get(s.fields[-1], []))
        res.cnt.append(SpecResult(s.label(), s.holds(n), n))
    for s in ann.attributes:
        (res.atr_metadata if _metadata_only(s) else res.atr).append(_atr(s, groups, es))
    res.oor = [_oor(s, groups) for s in ann.object_relations]
    res.oar = [_oar(s, groups, es) for s in ann.arch_relations]
    res.unjudged = [r.spec for r in res.oor + res.oar if r.note.startswith("unjudged")]
    return res

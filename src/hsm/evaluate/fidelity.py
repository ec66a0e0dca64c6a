"""Fidelity metrics after SceneEval (``sceneeval_format.md`` §3.2): CNT, ATR, OOR, OAR.

Every object is first matched to at most one annotated target category
(:func:`.judges.match_category`; the targets are the categories of the
``counts`` specs plus any other category a spec names). Then, per spec:

CNT ``[q, n, cat]``
    the number of objects matched to ``cat`` satisfies ``q n``.
ATR ``[q, n, cat, attr...]``
    the number of ``cat`` objects for which every attribute word holds
    (:func:`.attributes.judge`) satisfies ``q n``; no ``cat`` object → fails.
OOR ``[q, n, relation, subject, ref...]``
    fails when the subject or any reference category has no matched object;
    otherwise the number of subject objects for which some choice of distinct
    reference objects satisfies the predicate (:mod:`.predicates`) satisfies
    ``q n``. ``surround`` counts the subjects next to one reference object when
    they are at least 3 and leave no angular gap above 200° around it
    (else 0). A relation with no geometric predicate is *not* counted as
    satisfied (SceneEval counts an unmapped relation as satisfied); it fails
    and is listed under ``unjudged``.
OAR ``[q, n, relation, subject, (arch_ref)]``
    the number of subject objects satisfying the object–architecture predicate
    satisfies ``q n``; no subject object → fails.

Each metric is the share of satisfied specs: ``micro`` pools the specs of all
scenes, ``macro`` averages the per-scene shares over scenes that have such
specs. A scene without specs of a kind has no value for it (``None``), never NaN.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from .annotations import Annotation, Spec
from .attributes import judge
from .geometry import EvalObject, EvalScene
from .judges import match_category
from .predicates import ARCH_PREDICATES, OBJECT_PREDICATES, TERNARY_PREDICATES, next_to

MAX_GROUPS = 20_000
SURROUND_GAP = math.radians(200.0)
"""Largest angular gap (radians) left by surrounding objects (two facing rows pass, one row fails)."""
"""Cap on reference combinations tried per subject (middle_of over many candidates)."""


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
    oor: list[SpecResult] = field(default_factory=list)
    oar: list[SpecResult] = field(default_factory=list)
    unjudged: list[str] = field(default_factory=list)

    @staticmethod
    def _share(items: list[SpecResult]) -> float | None:
        return sum(r.satisfied for r in items) / len(items) if items else None

    def summary(self) -> dict:
        return {"CNT": self._share(self.cnt), "ATR": self._share(self.atr), "OOR": self._share(self.oor),
                "OAR": self._share(self.oar),
                "n_specs": {"CNT": len(self.cnt), "ATR": len(self.atr), "OOR": len(self.oor), "OAR": len(self.oar)}}

    def details(self) -> dict:
        return {"annotation_id": self.annotation_id, "matching": self.matching,
                **{k: [r.as_dict() for r in getattr(self, k)] for k in ("cnt", "atr", "oor", "oar")},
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


def _rel_key(rel: str) -> str:
    return rel.strip().lower().replace(" ", "_").replace("-", "_")


def _surround_count(subjects: list[EvalObject], refs: list[EvalObject]) -> int:
    best = 0
    for b in refs:
        around = [a for a in subjects if a is not b and next_to(a, b)]
        if len(around) < 3:
            continue
        c = b.center[[0, 2]]
        ang = np.sort([math.atan2(a.center[2] - c[1], a.center[0] - c[0]) for a in around])
        gaps = np.diff(np.append(ang, ang[0] + 2 * math.pi))
        if gaps.max() <= SURROUND_GAP:
            best = max(best, len(around))
    return best


def _oor(spec: Spec, groups: dict[str, list[EvalObject]]) -> SpecResult:
    rel, subj, *refs = spec.fields
    refs = [r.split(":")[0] for r in refs]
    key = _rel_key(rel)
    label = spec.label()
    missing = [c for c in (subj, *refs) if not groups.get(c)]
    known = key in OBJECT_PREDICATES or key in TERNARY_PREDICATES or key in ("surround", "surrounding")
    if not known:
        return SpecResult(label, False, 0, f"unjudged relation {rel!r}")
    if missing:
        return SpecResult(label, False, 0, f"no matched object for {', '.join(sorted(set(missing)))}")
    subjects = groups[subj]
    if key in ("surround", "surrounding"):
        n = _surround_count(subjects, groups[refs[0]])
        return SpecResult(label, spec.holds(n), n)
    count = 0
    for a in subjects:
        pools = [[b for b in groups[r] if b is not a] for r in refs]
        ok = False
        for k, combo in enumerate(itertools.product(*pools)):
            if k >= MAX_GROUPS:
                break
            if len({id(x) for x in combo}) < len(combo):
                continue
            if key in TERNARY_PREDICATES:
                if len(combo) >= 2 and TERNARY_PREDICATES[key](a, combo[0], combo[1]):
                    ok = True
            elif all(OBJECT_PREDICATES[key](a, b) for b in combo):
                ok = True
            if ok:
                break
        count += ok
    return SpecResult(label, spec.holds(count), count)


def _oar(spec: Spec, groups: dict[str, list[EvalObject]], es: EvalScene) -> SpecResult:
    rel, subj, *rest = spec.fields
    key = _rel_key(rel)
    label = spec.label()
    if key not in ARCH_PREDICATES:
        return SpecResult(label, False, 0, f"unjudged relation {rel!r}")
    subjects = groups.get(subj, [])
    if not subjects:
        return SpecResult(label, False, 0, f"no matched object for {subj}")
    ref = rest[0] if rest else None
    n = sum(bool(ARCH_PREDICATES[key](a, es, ref)) for a in subjects)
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


def evaluate_fidelity(es: EvalScene, ann: Annotation) -> FidelityResult:
    matching = match_objects(es, ann)
    groups = _group(es, matching)
    res = FidelityResult(annotation_id=ann.id, matching=matching)
    for s in ann.counts:
        n = len(groups.get(s.fields[-1], []))
        res.cnt.append(SpecResult(s.label(), s.holds(n), n))
    res.atr = [_atr(s, groups, es) for s in ann.attributes]
    res.oor = [_oor(s, groups) for s in ann.object_relations]
    res.oar = [_oar(s, groups, es) for s in ann.arch_relations]
    res.unjudged = [r.spec for r in res.oor + res.oar if r.note.startswith("unjudged")]
    return res

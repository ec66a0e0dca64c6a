"""Evaluate scene folders: per-scene results, aggregation over scenes, a table and JSON.

Aggregates (percentages unless noted; every value is defined for empty inputs, never NaN):

* ``COL_ob``, ``SUP``, ``OOB`` — pooled over all objects of all scenes (micro); the
  per-scene mean is under ``macro``. No objects at all: COL_ob 0, SUP 100, OOB 0.
* ``COL_sc`` — share of scenes with at least one collision (0 without scenes).
* ``NAV`` — mean over scenes, in [0, 1] (1 without scenes).
* ``ACC`` — pooled over objects that have functional sides, in [0, 1] (1 when none have).
* ``CNT``, ``ATR``, ``OOR``, ``OAR`` — pooled share of satisfied specs over the annotated
  scenes (``None`` where no scene has a spec of that kind); macro = mean of per-scene shares.
  All four are judged on the scene (placed categories, geometry, meshes).
* ``ATR_meta`` — attribute specs with a word only metadata can answer (the planner's description,
  asset parameters): reported in their own column, never part of ATR.
* ``objects_per_scene`` — mean object count.
* ``WIN_width``, ``WIN_sides`` — window width blocked by furniture over 1 m tall within 0.5 m,
  pooled over all windows, and the share of windows with any of it blocked (percentages);
  ``WALK`` — share of seats, beds, tables, desks and appliances a 0.8 m walkway from a door
  reaches (pooled, in [0, 1]); ``doors_blocked`` — doors whose clearance box is over half covered
  (see :mod:`.openings` and :func:`.plausibility.door_occlusion`). Not in HSM's table.
* ``furnished_surfaces`` — share of furniture with a usable surface (a category with
  ``has_surface``, on the floor or a wall) that carries at least one object
  (``support.parent_id``); 0 when there is no such furniture. Not a SceneEval metric.
* ``FUN`` — the designer check (:mod:`.functional`): share of its checks passed, pooled over scenes
  (100 without checks); ``FUN_sc`` — share of scenes that pass every check; ``FUN_rules`` — per rule
  (passed, checked). Not a SceneEval metric.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..assets import AssetLibrary
from ..errors import InputError
from ..io import atomic_write_text
from ..scene import Scene
from .annotations import Annotation, find_annotation, load_annotations
from .fidelity import FidelityResult, evaluate_fidelity
from .functional import RULES, FunctionalResult, evaluate_functional
from .geometry import build_eval_scene
from .openings import OpeningsResult, evaluate_openings
from .plausibility import OOB_RATIO, PlausibilityResult, evaluate_plausibility

EVAL_FILE = "eval.json"
LABEL = "SceneEval-geometry + local judge"


def furnished_surfaces(scene: Scene) -> tuple[int, int]:
    """(furniture with a usable surface carrying ≥ 1 object, all furniture with a usable surface)."""
    from .. import categories as cats

    parents = {o.support.parent_id for o in scene.objects if o.support and o.support.parent_id}
    have = total = 0
    for o in scene.objects:
        try:
            surf = cats.get(o.category).has_surface
        except KeyError:
            surf = False
        if surf and o.level in ("floor", "wall"):
            total += 1
            have += o.id in parents
    return have, total


@dataclass
class SceneEvaluation:
    name: str
    plausibility: PlausibilityResult
    fidelity: FidelityResult | None = None
    note: str = ""
    surfaces: tuple[int, int] = (0, 0)
    """(furniture with a usable surface that carries objects, all such furniture)."""
    openings: OpeningsResult = field(default_factory=OpeningsResult)
    functional: FunctionalResult = field(default_factory=FunctionalResult)

    def as_dict(self) -> dict:
        d = {"scene": self.name, "method": LABEL,
             "summary": {**self.plausibility.summary(), **self.openings.summary(),
                         "furnished_surfaces": list(self.surfaces), **self.functional.summary()},
             "details": self.plausibility.details(), "functional": self.functional.details(), "note": self.note}
        if self.fidelity is not None:
            d["fidelity"] = {"summary": self.fidelity.summary(), "details": self.fidelity.details()}
        return d


@dataclass
class EvalReport:
    scenes: list[SceneEvaluation] = field(default_factory=list)

    def aggregate(self) -> dict:
        ps = [s.plausibility for s in self.scenes]
        n_obj = sum(p.n_objects for p in ps)
        col = sum(len(p.collisions) for p in ps)
        sup = sum(sum(p.supported.values()) for p in ps)
        oob = sum(sum(r < OOB_RATIO for r in p.oob.values()) for p in ps)
        acc = [v for p in ps for v in p.access.values() if v >= 0]
        out = {
            "scenes": len(ps), "objects": n_obj,
            "objects_per_scene": n_obj / len(ps) if ps else 0.0,
            "COL_ob": 100.0 * col / n_obj if n_obj else 0.0,
            "COL_sc": 100.0 * sum(p.scene_in_collision for p in ps) / len(ps) if ps else 0.0,
            "SUP": 100.0 * sup / n_obj if n_obj else 100.0,
            "NAV": float(np.mean([p.nav for p in ps])) if ps else 1.0,
            "ACC": float(np.mean(acc)) if acc else 1.0,
            "OOB": 100.0 * oob / n_obj if n_obj else 0.0,
            "furnished_surfaces": _pct(sum(s.surfaces[0] for s in self.scenes), sum(s.surfaces[1] for s in self.scenes)),
            **_openings([s.openings for s in self.scenes], ps),
            **_functional([s.functional for s in self.scenes]),
            "macro": {
                "COL_ob": _mean([100.0 * p.col_objects for p in ps], 0.0),
                "SUP": _mean([100.0 * p.sup for p in ps], 100.0),
                "ACC": _mean([p.acc for p in ps], 1.0),
                "OOB": _mean([100.0 * p.oob_objects for p in ps], 0.0),
            },
        }
        fs = [s.fidelity for s in self.scenes if s.fidelity is not None]
        out["annotated_scenes"] = len(fs)
        for key, attr in (("CNT", "cnt"), ("ATR", "atr"), ("OOR", "oor"), ("OAR", "oar"), ("ATR_meta", "atr_metadata")):
            items = [r for f in fs for r in getattr(f, attr)]
            out[key] = 100.0 * sum(r.satisfied for r in items) / len(items) if items else None
            per = [100.0 * sum(r.satisfied for r in getattr(f, attr)) / len(getattr(f, attr))
                   for f in fs if getattr(f, attr)]
            out["macro"][key] = float(np.mean(per)) if per else None
            out.setdefault("n_specs", {})[key] = len(items)
        return out

    def as_dict(self) -> dict:
        return {"method": LABEL, "aggregate": self.aggregate(),
                "scenes": [{"scene": s.name, **s.plausibility.summary(),
                            **({"fidelity": s.fidelity.summary()} if s.fidelity else {}),
                            "FUN": s.functional.fun, "FUN_failed": s.functional.details(), "note": s.note}
                           for s in self.scenes]}


def _openings(res: list[OpeningsResult], ps: list[PlausibilityResult]) -> dict:
    width = sum(sum(r.window_width.values()) for r in res)
    blocked = sum(sum(r.window_blocked[k] * r.window_width[k] for k in r.window_blocked) for r in res)
    n_win = sum(len(r.window_blocked) for r in res)
    walk = [v for r in res for v in r.walk_reachable.values()]
    return {"WIN_width": 100.0 * blocked / width if width else 0.0,
            "WIN_sides": 100.0 * sum(v > 1e-6 for r in res for v in r.window_blocked.values()) / n_win if n_win else 0.0,
            "windows": n_win, "WALK": sum(walk) / len(walk) if walk else 1.0, "n_walk": len(walk),
            "doors_blocked": sum(len(p.summary()["doors_blocked"]) for p in ps),
            "doors": sum(len(p.door_occlusion) for p in ps)}


def _functional(res: list[FunctionalResult]) -> dict:
    rules: dict[str, list[int]] = {}
    for r in res:
        for k, (p, n) in r.per_rule().items():
            acc = rules.setdefault(k, [0, 0])
            acc[0] += p
            acc[1] += n
    passed = sum(p for p, _ in rules.values())
    total = sum(n for _, n in rules.values())
    return {"FUN": 100.0 * passed / total if total else 100.0,
            "FUN_sc": 100.0 * sum(not r.failures for r in res) / len(res) if res else 100.0,
            "FUN_rules": {k: rules[k] for k in RULES if k in rules}}


def _pct(part: int, whole: int) -> float:
    return 100.0 * part / whole if whole else 0.0


def _mean(values: list[float], empty: float) -> float:
    return float(np.mean(values)) if values else empty


def evaluate_scene(scene: Scene, annotation: Annotation | None = None, assets: AssetLibrary | None = None,
                   name: str = "scene") -> SceneEvaluation:
    """All metrics of one scene (fidelity only with an annotation)."""
    es = build_eval_scene(scene, assets)
    fid = evaluate_fidelity(es, annotation) if annotation is not None else None
    return SceneEvaluation(name=name, plausibility=evaluate_plausibility(es), fidelity=fid,
                           surfaces=furnished_surfaces(scene), openings=evaluate_openings(es),
                           functional=evaluate_functional(scene))


def evaluate_dirs(scene_dirs: list[Path], annotations: str | Path | None = None, write: bool = True,
                  assets: AssetLibrary | None = None) -> EvalReport:
    """Evaluate each ``SCENE_DIR/scene.json``; write ``SCENE_DIR/eval.json`` when ``write``."""
    from ..export.sceneeval import load_scene_dir

    anns = load_annotations(annotations) if annotations is not None else None
    scenes = [(Path(d), load_scene_dir(d)) for d in scene_dirs]  # read all first: fail before any work
    assets = assets or AssetLibrary()
    report = EvalReport()
    for d, scene in scenes:
        ann, note = None, ""
        if anns is not None:
            ann = find_annotation(anns, d if d.is_dir() else d.parent, scene.text)
            if ann is None:
                note = "no annotation matches this scene (by folder name or text); fidelity not evaluated"
        ev = evaluate_scene(scene, ann, assets, name=str(d))
        ev.note = note
        if write:
            folder = d if d.is_dir() else d.parent
            atomic_write_text(folder / EVAL_FILE, json.dumps(ev.as_dict(), indent=1, allow_nan=False) + "\n")
        report.scenes.append(ev)
    return report


def _fmt(v, pct: bool = True) -> str:
    if v is None:
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "no"
    return f"{v:.1f}" if pct else f"{v:.3f}"


def format_table(report: EvalReport) -> str:
    """A plain-text table: one row per scene and the aggregate."""
    cols = ["scene", "#obj", "COL_ob", "COL_sc", "SUP", "NAV", "ACC", "OOB", "CNT", "ATR", "OOR", "OAR",
            "| ATR_meta", "FUN"]
    rows = []
    for s in report.scenes:
        p = s.plausibility.summary()
        f = s.fidelity.summary() if s.fidelity else {}
        rows.append([Path(s.name).name or s.name, str(p["n_objects"]), _fmt(100 * p["COL_ob"]), _fmt(p["COL_sc"]),
                     _fmt(100 * p["SUP"]), _fmt(p["NAV"], False), _fmt(p["ACC"], False), _fmt(100 * p["OOB"]),
                     *[_fmt(None if f.get(k) is None else 100 * f[k])
                       for k in ("CNT", "ATR", "OOR", "OAR", "ATR_meta")],
                     _fmt(100 * s.functional.fun)])
    a = report.aggregate()
    rows.append(["ALL", f"{a['objects_per_scene']:.1f}", _fmt(a["COL_ob"]), _fmt(a["COL_sc"]), _fmt(a["SUP"]),
                 _fmt(a["NAV"], False), _fmt(a["ACC"], False), _fmt(a["OOB"]),
                 *[_fmt(a[k]) for k in ("CNT", "ATR", "OOR", "OAR", "ATR_meta")], _fmt(a["FUN"])])
    widths = [max(len(c), *(len(r[i]) for r in rows)) for i, c in enumerate(cols)]
    line = lambda r: "  ".join(x.rjust(w) if i else x.ljust(w) for i, (x, w) in enumerate(zip(r, widths)))  # noqa: E731
    out = [f"# {LABEL}; percentages except NAV/ACC (0-1); ALL = pooled over objects/specs, #obj = mean",
           "# CNT/ATR/OOR/OAR judged on the scene; ATR_meta: attribute specs only metadata can answer (not in ATR)",
           line(cols), line(["-" * w for w in widths])]
    out += [line(r) for r in rows[:-1]]
    out += [line(["-" * w for w in widths]), line(rows[-1])]
    out.append("# FUN (designer check) per rule: " + ", ".join(f"{k} {p}/{n}" for k, (p, n) in a["FUN_rules"].items()))
    for s in report.scenes:
        for c in s.functional.failures:
            out.append(f"#   {Path(s.name).name or s.name}: {c.rule} {c.object_id}: {c.why}")
    return "\n".join(out)


def check_scene_dirs(paths: list[Path]) -> None:
    if not paths:
        raise InputError("give at least one scene folder")

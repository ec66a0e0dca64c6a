"""How well the rule planner reads room descriptions written in many voices (``benchmarks/data/understanding``).

For each part (``dev``, ``heldout``) it prints:

* **plan counts**: expected ``[op, n, kind]`` counts the plan meets (matched as in :mod:`hsm.planner.score`);
* **lost modifiers**: words the text puts on an object that are in no object's name or attributes;
* **parts as objects**: parts of furniture ("a bed with a padded backboard") planned as objects of their own;
* **sizes read right**: room sizes the text states that the planner's room proposal keeps (sides within
  6 cm, an area within 12 %: the proposal rounds sides to 0.25 m);
* **unplaced words**: descriptions with at least one word the planner reports it could not place.

With ``--scenes N`` it also generates every N-th description of each part and reports the expected kinds
present in the scene (slow: about 3 s a scene on this machine).

    PYTHONPATH=src python benchmarks/bench_understanding.py [--part dev|heldout|both] [--misses] [--scenes N]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any

from hsm.knowledge.words import fold, singular
from hsm.planner import get_planner
from hsm.planner.roomfit import fit_rectangle
from hsm.planner.schema import RequirementPlan
from hsm.planner.score import _ok, match_objects

DATA = Path(__file__).resolve().parent / "data" / "understanding"


@dataclass
class Result:
    id: str
    counts: list[tuple[str, bool]] = field(default_factory=list)
    modifiers: list[tuple[str, bool]] = field(default_factory=list)
    parts: list[tuple[str, bool]] = field(default_factory=list)
    size: tuple[str, bool] | None = None
    unplaced: list[str] = field(default_factory=list)
    present: list[tuple[str, bool]] = field(default_factory=list)


def _words(plan: RequirementPlan) -> set[str]:
    out: set[str] = set()
    for o in plan.objects:
        out.update(o.name.split("_"))
        for a in o.attributes:
            out.add(a)
            out.update(a.replace("-", " ").split())
            out.update(a.split())
    return {fold(w).replace("-", "") for w in out} | {fold(w) for w in out}


def _size_ok(size: dict[str, Any], got: tuple[float, float, float]) -> tuple[str, bool]:
    w, d = max(got[0], got[1]), min(got[0], got[1])
    if "dims" in size:
        a, b = size["dims"]
        return f"{a} x {b} m (got {w} x {d})", abs(w - a) <= 0.06 and abs(d - b) <= 0.06
    if "area" in size:
        a = size["area"]
        return f"{a} m2 (got {w} x {d} = {w * d:.1f})", abs(w * d - a) <= 0.12 * a
    a = size["width"]
    return f"{a} m wide (got {w} x {d})", abs(d - a) <= 0.06 or abs(w - a) <= 0.06


def score(plan: RequirementPlan, ann: dict[str, Any], text: str) -> Result:
    r = Result(ann["id"])
    amounts = {o.id: o.amount for o in plan.objects}
    for op, n, kind in ann["counts"]:
        got = sum(amounts[i] for i in match_objects(plan, kind))
        r.counts.append((f"{kind} {op} {n} (got {got})", _ok(op, got, int(n))))
    words = _words(plan)
    for m in ann["modifiers"]:
        w = fold(m)
        r.modifiers.append((m, w in words or w.replace("-", "") in words))
    for part in ann["parts"]:
        p = singular(part)
        as_object = [o.name for o in plan.objects if singular(o.name.split("_")[-1]) == p]
        r.parts.append((f"{part} ({', '.join(as_object)})" if as_object else part, not as_object))
    if "size" in ann:
        r.size = _size_ok(ann["size"], fit_rectangle(text, plan))
    r.unplaced = [n for n in plan.notes if n.startswith("not placed:") or "not in the knowledge base" in n]
    return r


def present(scene: Any, ann: dict[str, Any]) -> list[tuple[str, bool]]:
    objs = [SimpleNamespace(id=i, name=o.category, amount=1) for i, o in enumerate(scene.objects)]
    fake = SimpleNamespace(objects=objs)
    return [(kind, bool(match_objects(fake, kind))) for _, _, kind in ann["counts"]]  # type: ignore[arg-type]


def _frac(items: list[bool]) -> str:
    return f"{sum(items)}/{len(items)} = {sum(items) / len(items):.3f}" if items else "-"


def run_part(name: str, anns: list[dict[str, Any]], misses: bool, scenes: int) -> dict[str, Any]:
    planner = get_planner("rules")
    results: list[Result] = []
    t0 = time.process_time()
    for a in anns:
        plan = planner.decompose(a["text"])
        r = score(plan, a, a["text"])
        if scenes and (len(results) % scenes == 0):
            import hsm

            r.present = present(hsm.generate(a["text"], seed=0), a)
        results.append(r)
        if misses:
            bad = [d for d, ok in r.counts + r.modifiers + r.parts + ([r.size] if r.size else []) if not ok]
            bad += [f"present: {k}" for k, ok in r.present if not ok]
            if bad:
                print(f"  {a['id']}: {a['text'][:90]}\n      " + "\n      ".join(bad))
    cpu = time.process_time() - t0
    counts = [ok for r in results for _, ok in r.counts]
    rooms = [all(ok for _, ok in r.counts) for r in results]
    mods = [ok for r in results for _, ok in r.modifiers]
    parts = [ok for r in results for _, ok in r.parts]
    sizes = [r.size[1] for r in results if r.size]
    pres = [ok for r in results for _, ok in r.present]
    out = {
        "part": name,
        "descriptions": len(anns),
        "plan counts": _frac(counts),
        "rooms all counts right": _frac(rooms),
        "modifiers kept": _frac(mods),
        "lost modifiers": len(mods) - sum(mods),
        "parts as objects": len(parts) - sum(parts),
        "sizes read right": _frac(sizes),
        "with unplaced words reported": sum(bool(r.unplaced) for r in results),
        "kinds present in scene": _frac(pres) if scenes else "(--scenes)",
        "cpu s per plan": f"{cpu / max(1, len(anns)):.3f}" if not scenes else "-",
    }
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", choices=("dev", "heldout", "both"), default="dev")
    ap.add_argument("--misses", action="store_true", help="list every expectation a plan misses")
    ap.add_argument("--scenes", type=int, default=0, metavar="N", help="generate every N-th description too")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    parts = ("dev", "heldout") if args.part == "both" else (args.part,)
    rows = []
    for part in parts:
        path = DATA / f"{part}.jsonl"
        if not path.exists():
            print(f"no corpus at {path}", file=sys.stderr)
            return 2
        anns = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
        if args.misses:
            print(f"--- {part}")
        rows.append(run_part(part, anns, args.misses, args.scenes))
    if args.json:
        print(json.dumps(rows, indent=1))
        return 0
    keys = list(rows[0])
    width = max(len(k) for k in keys)
    for k in keys:
        print(f"{k:<{width}}  " + "  ".join(f"{str(r[k]):<24}" for r in rows))
    print("targets (held-out part): plan counts >= 0.92, no lost modifier, no part as an object, sizes >= 0.97")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

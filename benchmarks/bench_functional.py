"""Rooms a designer would sign off on: the FUN designer check on 66 room descriptions of our own.

    .venv/bin/python benchmarks/bench_functional.py [--held-out | --all] [--only bed-01,liv-02] [--out DIR]
                                                    [--no-plausibility]

The descriptions, their room types and the functional groups each should hold are
``benchmarks/data/functional_prompts.jsonl`` (33 room types, half phrased the way people write); they were
written and committed before this benchmark was first run. Every third one (ids at positions 2, 5, 8, ...)
is held out: run only with ``--held-out`` (or ``--all``), at the end.

It prints, per rule of :mod:`hsm.evaluate.functional`, how many checks pass; FUN (all checks pooled), the
share of seats at their table or desk, the share of expected groups whose anchor stands in the scene; COL,
SUP, OOB and NAV of ``hsm eval`` over the same scenes; and the worst scenes with their failed checks.
Targets (issue 21): FUN >= 97 %, seats at their table or desk >= 98 %.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "src"))

from hsm import generate, knowledge  # noqa: E402
from hsm.evaluate.functional import RULES, evaluate_functional  # noqa: E402
from hsm.evaluate.plausibility import OOB_RATIO  # noqa: E402

PROMPTS = HERE / "data" / "functional_prompts.jsonl"


def load(which: str, only: set[str] | None) -> list[dict]:
    rows = [json.loads(line) for line in PROMPTS.read_text().splitlines() if line.strip()]
    out = []
    for k, r in enumerate(rows):
        held = k % 3 == 2
        if only is not None:
            if r["id"] in only:
                out.append(r)
        elif which == "all" or (which == "held" and held) or (which == "dev" and not held):
            out.append(r)
    return out


def main() -> int:
    ap = argparse.ArgumentParser()
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--held-out", action="store_true")
    g.add_argument("--all", action="store_true")
    ap.add_argument("--only", default=None)
    ap.add_argument("--out", default=None, help="write each scene.json under OUT/<id>/")
    ap.add_argument("--no-plausibility", action="store_true", help="skip COL/SUP/OOB/NAV (faster)")
    a = ap.parse_args()
    which = "all" if a.all else "held" if a.held_out else "dev"
    rows = load(which, set(a.only.split(",")) if a.only else None)
    kb = knowledge.current()
    per_rule: dict[str, list[int]] = {r: [0, 0] for r in RULES}
    scenes = []
    plaus = {"COL": [0, 0], "SUP": [0, 0], "OOB": [0, 0], "NAV": []}  # type: dict
    groups_ok = groups_n = 0
    for r in rows:
        scene = generate(r["text"], seed=0)
        if a.out:
            d = Path(a.out) / r["id"]
            d.mkdir(parents=True, exist_ok=True)
            scene.save(str(d / "scene.json"))
        res = evaluate_functional(scene)
        for k, (p, n) in res.per_rule().items():
            per_rule[k][0] += p
            per_rule[k][1] += n
        cats = {o.category for o in scene.objects}
        for gname in r["groups"]:
            grp = kb.groups[gname]
            groups_n += 1
            groups_ok += any(kb.anchors(grp, c) for c in cats)
        if not a.no_plausibility:
            from hsm.evaluate.runner import evaluate_scene

            ev = evaluate_scene(scene, name=r["id"]).plausibility
            n_obj = ev.n_objects
            plaus["COL"][0] += len(ev.collisions)
            plaus["SUP"][0] += sum(ev.supported.values())
            plaus["OOB"][0] += sum(v < OOB_RATIO for v in ev.oob.values())
            for k in ("COL", "SUP", "OOB"):
                plaus[k][1] += n_obj
            plaus["NAV"].append(ev.nav)
        scenes.append((r["id"], res, len(scene.objects), len(scene.report.unplaced)))
        print(
            f"{r['id']:8s} FUN {100 * res.fun:5.1f} %  {len(res.checks):3d} checks  {len(scene.objects):3d} objects"
            f"  {len(scene.report.unplaced)} not placed",
            flush=True,
        )
    print()
    print(f"# {len(rows)} scenes ({which}); rule: passed/checked")
    for k, (p, n) in per_rule.items():
        if n:
            print(f"{k:26s} {p:4d}/{n:<4d} {100 * p / n:6.1f} %")
    passed = sum(p for p, _ in per_rule.values())
    total = sum(n for _, n in per_rule.values())
    seats = [per_rule[k] for k in ("seat_at_table", "seat_at_desk")]
    sp, sn = sum(x[0] for x in seats), sum(x[1] for x in seats)
    print(
        f"FUN {100 * passed / max(1, total):.1f} % ({passed}/{total}); scenes passing every check "
        f"{sum(not s[1].failures for s in scenes)}/{len(scenes)}; seats at their table or desk "
        f"{100 * sp / max(1, sn):.1f} % ({sp}/{sn}); expected groups anchored {groups_ok}/{groups_n}"
    )
    if not a.no_plausibility and plaus["NAV"]:
        print(
            f"COL_ob {100 * plaus['COL'][0] / max(1, plaus['COL'][1]):.2f} %  SUP "
            f"{100 * plaus['SUP'][0] / max(1, plaus['SUP'][1]):.1f} %  OOB "
            f"{100 * plaus['OOB'][0] / max(1, plaus['OOB'][1]):.2f} %  NAV "
            f"{sum(plaus['NAV']) / len(plaus['NAV']):.3f}"
        )
    print("# worst scenes")
    for sid, res, _, _ in sorted(scenes, key=lambda s: (s[1].fun, s[0]))[:8]:
        if not res.failures:
            break
        print(f"{sid}: FUN {100 * res.fun:.0f} %")
        for c in res.failures[:6]:
            print(f"    {c.rule} {c.object_id}: {c.why}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Score a planner backend on annotated prompts (default ../shared/prompts/dev_scenes.jsonl).

Prints one row per scene and the totals: the fraction of annotated object counts reproduced
exactly, of annotated relations present, and of annotated attributes present (see
:mod:`hsm.planner.score` for the matching rules), plus the room-type match rate and the time per plan.

    PYTHONPATH=src python benchmarks/bench_planner.py [--data FILE] [--backend rules|vlm] [--misses]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from hsm.planner import get_planner
from hsm.planner.score import load_annotations, score_scene, summarize

DEFAULT = Path(__file__).resolve().parents[1] / ".." / "shared" / "prompts" / "dev_scenes.jsonl"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=DEFAULT)
    ap.add_argument("--backend", default="rules")
    ap.add_argument("--misses", action="store_true", help="list every annotation the plan misses")
    args = ap.parse_args(argv)
    if not args.data.exists():
        print(f"no annotations at {args.data}", file=sys.stderr)
        return 2
    planner = get_planner(args.backend)
    anns = load_annotations(args.data)
    scores, times = [], []
    head = ("scene", "diff", "counts", "relations", "rel.prec", "attributes", "room", "ms")
    print(f"{head[0]:<10} {head[1]:<7} " + " ".join(f"{h:>{w}}" for h, w in zip(head[2:], (8, 10, 9, 11, 5, 7))))
    for a in anns:
        t0 = time.perf_counter()
        plan = planner.decompose(a["text"])
        times.append((time.perf_counter() - t0) * 1000)
        s = score_scene(plan, a)
        scores.append(s)

        def frac(items):
            return f"{sum(ok for _, ok in items)}/{len(items)}"

        print(
            f"{s.id:<10} {a.get('difficulty', ''):<7} {frac(s.counts):>8} {frac(s.relations):>10} {frac(s.planned):>9} "
            f"{frac(s.attributes):>11} {'yes' if s.room_type else 'no':>5} {times[-1]:>7.1f}"
        )
        if args.misses:
            for key in ("counts", "relations", "attributes", "planned"):
                for desc, ok in getattr(s, key):
                    if not ok:
                        print(f"    miss {key}: {desc}")
    tot = summarize(scores)
    print(
        f"\n{'total':<10} {'':<7} {tot['counts']:>8.1%} {tot['relations']:>10.1%} {tot['relation_precision']:>9.1%} "
        f"{tot['attributes']:>11.1%} "
        f"{tot['room_type']:>5.0%} {sum(times) / len(times):>7.1f}"
    )
    print(
        "relations: recall of annotated relations; "
        "rel.prec: planned relations the annotation states, of those it judges"
    )
    print(
        "targets (offline planner): counts >= 95%, relations and rel.prec >= 90%, attributes >= 75% — "
        f"backend {args.backend}, "
        f"{len(anns)} scenes from {args.data.name}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Layout benchmark: the DFS solver on Holodeck's own floor problems (shared/bench/layout/).

Prints one table: objects placed, constraints met (Holodeck's predicates), median and minimum
wall time to the first complete layout over several runs (solver only), median CPU time of a
whole run (load, solve, judge), and Holodeck's numbers measured on this
machine (shared/notes/peer_systems.md §1.4) with the speed-up of the median.

    PYTHONPATH=src python benchmarks/bench_layout.py [--runs 7]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

from hsm.layout.holodeck import layout_is_valid, load_problem, run_bench

BENCH = Path(__file__).resolve().parents[1] / ".." / "shared" / "bench" / "layout"
# Holodeck's solver on this machine: placed, first complete layout (s), constraints met (medians, 3 seeds)
HOLODECK = {"problem_rect_5": ("5/5", 0.63, "15/17"), "problem_rect_10": ("10/10", 1.16, "28/29"),
            "problem_rect_20": ("19-20/20", 1.96, "46-52/56"), "problem_L_10": ("10/10", 0.72, "26-27/29")}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=7)
    args = ap.parse_args()
    files = sorted(BENCH.glob("*.json"))
    if not files:
        print(f"no problems in {BENCH}", file=sys.stderr)
        return 1
    run_bench(files[0])  # warm imports and caches
    head = (f"{'problem':<18} {'placed':>7} {'sat':>7} {'valid':>5} {'first ms med':>12} {'min':>6} "
            f"{'cpu ms med':>10} {'| Holodeck placed':>17} {'sat':>9} {'first s':>8} {'x (med)':>8} {'x (min)':>8}")
    print(head)
    print("-" * len(head))
    for f in files:
        hp = load_problem(f)
        walls, cpus, rec = [], [], None
        for _ in range(args.runs):
            c0 = time.process_time()
            rec = run_bench(f)
            cpus.append(time.process_time() - c0)
            walls.append(rec["time_to_first_complete_s"])
        errs = layout_is_valid(hp, rec)
        med = statistics.median(walls)
        h = HOLODECK.get(f.stem, ("?", float("nan"), "?"))
        print(f"{f.stem:<18} {rec['placed']:>3}/{rec['total']:<3} {rec['constraints_satisfied']:>3}/"
              f"{rec['constraints_total']:<3} {'yes' if not errs else 'NO':>5} {med * 1000:>12.1f} "
              f"{min(walls) * 1000:>6.1f} {statistics.median(cpus) * 1000:>10.1f} | {h[0]:>15} {h[2]:>9} "
              f"{h[1]:>8.2f} {h[1] / med:>7.0f}x {h[1] / min(walls):>7.0f}x")
        for e in errs:
            print(f"    invalid: {e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

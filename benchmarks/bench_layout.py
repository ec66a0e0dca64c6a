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
    bench_scaling()
    bench_optimizer()
    return 0


def bench_scaling() -> None:
    """Synthetic rooms with many motifs (40 % of them against a wall): solver time and objects placed."""
    import numpy as np
    from shapely.geometry import box

    from hsm.layout import LayoutItem, LayoutProblem, SolverConfig, WallSpec, solve_layout

    print()
    head = f"{'room':<12} {'motifs':>6} {'placed':>6} {'complete':>8} {'strict':>6} {'not at wall':>11} {'nodes':>6} {'ms':>8}"
    print(head)
    print("-" * len(head))
    for (w, d, n) in ((6.0, 6.0, 20), (8.0, 8.0, 40), (12.0, 10.0, 80)):
        rng = np.random.default_rng(n)
        items = [LayoutItem(id=f"m{k}", width=float(rng.uniform(0.4, 1.6)), depth=float(rng.uniform(0.4, 1.0)),
                            against_wall=bool(rng.random() < 0.4)) for k in range(n)]
        c = [(0.0, 0.0), (w, 0.0), (w, d), (0.0, d)]
        walls = [WallSpec(i, c[i], c[(i + 1) % 4], n_) for i, n_ in
                 enumerate([(0.0, 1.0), (-1.0, 0.0), (0.0, -1.0), (1.0, 0.0)])]
        problem = LayoutProblem(region=box(0, 0, w, d), items=items, walls=walls, obstacles=[box(1, 0, 2, 1)])
        t = time.perf_counter()
        r = solve_layout(problem, SolverConfig())
        ms = (time.perf_counter() - t) * 1000
        relaxed = sum(1 for key in r.unplaced if key.endswith("#wall"))
        print(f"{f'{w:g} x {d:g} m':<12} {n:>6} {len(r.placements):>6} {str(r.stats.complete):>8} "
              f"{str(r.stats.strict):>6} {relaxed:>11} {r.stats.nodes:>6} {ms:>8.1f}")


PROMPTS = ["a living room with a sofa, a coffee table, two armchairs, a tv stand and a bookshelf",
           "a bedroom with a bed, two nightstands, a wardrobe, a desk and a chair",
           "an office with two desks, two chairs, a filing cabinet and a bookshelf"]


def bench_optimizer(seeds: int = 3) -> None:
    """Generated scenes with two floor motifs shoved up to 0.4 m: penetration before/after the optimiser."""
    import numpy as np

    import hsm
    from hsm.layout.optimizer import max_penetration, optimize_scene, scene_meshes
    from hsm.pipeline import GenerateOptions
    from hsm.scene import Transform

    print()
    head = f"{'scene':<10} {'seed':>4} {'pen before cm':>13} {'pen after cm':>12} {'moved':>5} {'unresolved':>10} {'ms':>7}"
    print(head)
    print("-" * len(head))
    for k, text in enumerate(PROMPTS):
        for seed in range(seeds):
            scene = hsm.generate(text, seed=seed, options=GenerateOptions(small_objects=False, wall_and_ceiling=False))
            meshes = scene_meshes(scene)
            rng = np.random.default_rng(seed)
            floor = [o for o in scene.objects if o.level == "floor"]
            for o in rng.choice(floor, size=min(2, len(floor)), replace=False):
                p = scene.object(o.id).transform.position
                scene.object(o.id).transform = Transform(
                    position=(p[0] + float(rng.uniform(-0.4, 0.4)), p[1], p[2] + float(rng.uniform(-0.4, 0.4))),
                    yaw_deg=o.transform.yaw_deg)
            before = max_penetration(scene, meshes)[0]
            t = time.perf_counter()
            rep = optimize_scene(scene, meshes, "floor")
            ms = (time.perf_counter() - t) * 1000
            after = max_penetration(rep.scene, meshes)[0]
            print(f"{'prompt ' + str(k):<10} {seed:>4} {before * 100:>13.1f} {after * 100:>12.1f} {len(rep.moved):>5} "
                  f"{len(rep.unresolved):>10} {ms:>7.1f}")


if __name__ == "__main__":
    sys.exit(main())

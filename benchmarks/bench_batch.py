"""Batch throughput: scenes per minute of ``hsm batch`` on Dask with 1 and 2 local workers (or any cluster).

    .venv/bin/python benchmarks/bench_batch.py [--jobs N] [--workers 1 2] [--scheduler tcp://HOST:8786]

Each run is the real CLI (``hsm batch JOBS -o OUT --dask local:N``) in a subprocess with a fresh output
folder, on N jobs made from the dev prompts (``../shared/prompts/dev_scenes.jsonl``, built-in prompts when
absent) with full options. ``scenes/min`` is the batch's own figure from ``batch.json`` (first submission
to last result); ``wall`` is the whole command, cluster start-up included. With ``--scheduler`` the same
jobs run once on that cluster (start it as in the README, "Batch on a Dask cluster").
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DEV = REPO / ".." / "shared" / "prompts" / "dev_scenes.jsonl"
BUILT_IN = [
    "A bedroom with a double bed, two nightstands with a lamp on each and a wardrobe.",
    "A living room with a sofa, a coffee table, a tv stand and a bookshelf.",
    "A dining room with a table and six chairs and a sideboard.",
    "An office with a desk, an office chair, a bookshelf and a plant.",
]


def prompts() -> list[str]:
    if DEV.exists():
        return [json.loads(x)["text"] for x in DEV.read_text(encoding="utf-8").splitlines() if x.strip()]
    return BUILT_IN


def run(jobs: Path, dask: str, out: Path) -> tuple[dict, float]:
    hsm = Path(sys.executable).parent / "hsm"
    cmd = [
        str(hsm) if hsm.exists() else sys.executable,
        *([] if hsm.exists() else ["-m", "hsm.cli"]),
        "batch",
        str(jobs),
        "-o",
        str(out),
        "--dask",
        dask,
        "-q",
    ]
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(REPO / "src")})
    wall = time.perf_counter() - t0
    if r.returncode not in (0, 1):
        raise SystemExit(f"hsm batch failed ({r.returncode}): {r.stderr.strip()[-500:]}")
    return json.loads((out / "batch.json").read_text()), wall


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=8, help="scenes per run (default 8)")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="LocalCluster sizes (default 1 2)")
    ap.add_argument("--scheduler", help="also (only) run on this Dask scheduler, e.g. tcp://head:8786")
    args = ap.parse_args(argv)
    texts = prompts()
    with tempfile.TemporaryDirectory(prefix="hsm-bench-batch-") as tmp:
        jobs = Path(tmp) / "jobs.jsonl"
        jobs.write_text(
            "".join(
                json.dumps({"id": f"j{k:03d}", "text": texts[k % len(texts)], "seed": k}) + "\n"
                for k in range(args.jobs)
            )
        )
        targets = [args.scheduler] if args.scheduler else [f"local:{n}" for n in args.workers]
        print(f"{args.jobs} scenes (full options), {os.cpu_count()} CPUs on this machine")
        print(
            f"{'cluster':<28} {'workers':>7} {'done':>5} {'failed':>6} {'batch s':>8} {'wall s':>7} "
            f"{'scenes/min':>11} {'s/scene':>8}"
        )
        for k, target in enumerate(targets):
            s, wall = run(jobs, target, Path(tmp) / f"out{k}")
            per = s["seconds"] / s["done"] if s["done"] else float("nan")
            print(
                f"{target:<28} {s['workers']:>7} {s['done']:>5} {s['failed']:>6} {s['seconds']:>8.1f} "
                f"{wall:>7.1f} {s['scenes_per_minute']:>11.1f} {per:>8.2f}",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

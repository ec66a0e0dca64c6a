"""Benchmark the motif library on SceneMotifCoder's dev descriptions: time, counts, penetration, resting.

Run: .venv/bin/python benchmarks/bench_motifs.py [path/to/motifs_dev.jsonl]
Prints a table per motif type (no asserts: speed and quality numbers only).
"""

from __future__ import annotations

import json
import sys
import time
from collections import defaultdict
from pathlib import Path

from hsm.motifs.generate import generate_motif
from hsm.motifs.grammar import parse_description


def main() -> None:
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / ".." / "shared" / \
        "prompts" / "motifs_dev.jsonl"
    texts = [json.loads(line)["text"] for line in path.read_text().splitlines() if line.strip()]
    rows: dict[str, list] = defaultdict(list)
    for t in texts:
        t0 = time.perf_counter()
        r = generate_motif(t)
        dt = time.perf_counter() - t0
        want = sum(parse_description(t).objects().values())
        rows[r.record.hierarchy.type].append((dt, len(r.record.objects) == want, r.record.max_penetration_m,
                                              r.record.visual_validation.passed))
    print(f"{'motif':24s} {'n':>3s} {'ms/motif':>9s} {'count ok':>9s} {'max pen mm':>11s} {'vis ok':>7s}")
    allr = []
    for k in sorted(rows):
        v = rows[k]
        allr += v
        print(f"{k:24s} {len(v):3d} {1000 * sum(x[0] for x in v) / len(v):9.1f} {sum(x[1] for x in v):9d} "
              f"{1000 * max(x[2] for x in v):11.3f} {sum(x[3] for x in v):7d}")
    print(f"{'all':24s} {len(allr):3d} {1000 * sum(x[0] for x in allr) / len(allr):9.1f} {sum(x[1] for x in allr):9d} "
          f"{1000 * max(x[2] for x in allr):11.3f} {sum(x[3] for x in allr):7d}")


if __name__ == "__main__":
    main()

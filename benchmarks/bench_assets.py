"""Asset-library benchmark: procedural generation time per category, pack index time, query latency.

Run:  PYTHONPATH=src python benchmarks/bench_assets.py [--repeats 5] [--pack ../shared/assets_external]

Prints Markdown tables. Times are wall-clock on this machine (they vary with load).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from hsm import categories as cats  # noqa: E402
from hsm.assets import AssetLibrary  # noqa: E402
from hsm.assets.catalog import load_catalog, load_mesh  # noqa: E402
from hsm.assets.embedding import get_embedder  # noqa: E402
from hsm.assets.indexer import index_folder  # noqa: E402
from hsm.assets.procedural import generate, procedural_categories  # noqa: E402
from hsm.assets.retrieval import retrieve, search  # noqa: E402


def _ms(seconds: float) -> str:
    return f"{seconds * 1000:.1f}"


def bench_generation(repeats: int) -> None:
    rows = []
    for n in procedural_categories():
        dims = cats.get(n).dims
        ts = []
        for k in range(repeats):
            t = time.perf_counter()
            a = generate(n, dims, seed=k)
            ts.append(time.perf_counter() - t)
        rows.append((n, statistics.median(ts), len(a.mesh.faces), len(a.mesh.metadata["parts"]), len(a.regions)))
    print(f"## Procedural generation ({len(rows)} categories, median of {repeats})\n")
    print("| category | median ms | faces | parts | regions |")
    print("|---|---:|---:|---:|---:|")
    for r in sorted(rows, key=lambda r: -r[1]):
        print(f"| {r[0]} | {_ms(r[1])} | {r[2]} | {r[3]} | {r[4]} |")
    meds = [r[1] for r in rows]
    print(f"\nall categories: median {_ms(statistics.median(meds))} ms, max {_ms(max(meds))} ms, "
          f"total {sum(meds):.2f} s\n")


def bench_pack(pack: Path, repeats: int) -> None:
    print(f"## Asset pack {pack}\n")
    print("| step | embedder | time | notes |")
    print("|---|---|---:|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for emb in ("lexical", "auto"):
            t = time.perf_counter()
            cat = index_folder(pack, embedder=emb)
            dt = time.perf_counter() - t
            out = Path(tmp) / f"{emb}.json"
            cat.save(out)
            print(f"| index | {cat.embedder} | {dt:.2f} s | {len(cat.entries)} models, {len(cat.warnings)} warnings |")
        t = time.perf_counter()
        cat = load_catalog(out)
        print(f"| load catalogue | {cat.embedder} | {_ms(time.perf_counter() - t)} ms | "
              f"{out.stat().st_size / 1e6:.1f} MB JSON |")
        get_embedder("auto").embed(["warm up"])
        queries = [("tall wooden bookcase", (0.9, 1.9, 0.35)), ("modern grey sofa", (2.0, 0.85, 0.9)),
                   ("round dining table", (1.2, 0.75, 1.2)), ("office chair", (0.6, 1.1, 0.6)),
                   ("refrigerator", (0.8, 1.8, 0.7)), ("table lamp", (0.3, 0.5, 0.3))]
        ts = []
        for _ in range(repeats):
            for q, d in queries:
                t = time.perf_counter()
                search(cat, q, d)
                ts.append(time.perf_counter() - t)
        print(f"| search (text + dims) | {cat.embedder} | {_ms(statistics.median(ts))} ms median, "
              f"{_ms(max(ts))} ms max | {len(queries)} queries × {repeats} |")
        ts = []
        for _ in range(repeats):
            for q, d in queries:
                c, _ = cats.lookup(q)
                t = time.perf_counter()
                retrieve(cat, c.name, q, d)
                ts.append(time.perf_counter() - t)
        print(f"| retrieve (category + text + dims) | {cat.embedder} | {_ms(statistics.median(ts))} ms median | |")
        ts = []
        for e in cat.entries[:: max(1, len(cat.entries) // 30)]:
            t = time.perf_counter()
            load_mesh(cat, e)
            ts.append(time.perf_counter() - t)
        print(f"| load + normalise one mesh | - | {_ms(statistics.median(ts))} ms median, {_ms(max(ts))} ms max | "
              f"{len(ts)} meshes |")
        lib = AssetLibrary(catalog=cat)
        t = time.perf_counter()
        for q, d in queries:
            lib.resolve(q, d)
        print(f"| AssetLibrary.resolve (cold cache) | {cat.embedder} | "
              f"{_ms((time.perf_counter() - t) / len(queries))} ms per object | includes mesh load |")
    print()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--pack", type=Path, default=ROOT / ".." / "shared" / "assets_external")
    ap.add_argument("--skip-generation", action="store_true")
    args = ap.parse_args()
    if not args.skip_generation:
        bench_generation(args.repeats)
    if args.pack.is_dir():
        bench_pack(args.pack, args.repeats)
    else:
        print(f"(pack {args.pack} not found: index/query benchmark skipped)")


if __name__ == "__main__":
    main()

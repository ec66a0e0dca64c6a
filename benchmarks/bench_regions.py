"""Benchmark of support-region extraction: accuracy (paper metric), speed, and scenes.

Run from the repository root:

    PYTHONPATH=src python benchmarks/bench_regions.py [--seeds 3] [--speed-reps 7]
        [--only accuracy|speed|scenes] [--scenes N]

(a) procedural library: every category of ``hsm.categories.names()`` with
    several seeds (size jittered ±15 % per seed) against the generators'
    analytic regions (derived exactly from the parts) passed through the same
    usability rule (``hsm.regions.rule.apply_rule``: 15 cm width, 2 cm gap
    merging, low steps, fragments; regions behind closed doors left out);
(b) hand-annotated external assets (``tests/data/regions/annotations.json``,
    meshes from ``../shared/assets_external``; skipped when absent), all and the
    part annotated before the extractor was first run on it;
(c) with ``--scenes N`` (slow, minutes): N scenes generated with the real asset
    pack (catalogue indexed from ``../shared/assets_external``), every small
    object checked geometrically (``tests/support_check.py``: the surface
    under its centre is an upward face of its host, wider than its footprint).

Both sets are also scored for the paper's top-surface-only baseline (one
region on the bounding-box top, as Holodeck places objects), for the top
surfaces of our own extraction, and for our extraction without the usability
rule (5 cm width, 5 mm seams, no low-step / fragment / object tests: the
extractor before the rule). Speed: median time per mesh on meshes of about
10k faces (the machine is shared, so read it as indicative).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
import warnings
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import trimesh  # noqa: E402

from hsm import categories as cats  # noqa: E402
from hsm.assets.procedural import generate  # noqa: E402
from hsm.regions.config import RegionConfig  # noqa: E402
from hsm.regions.extract import (
    extract_support_regions,  # noqa: E402
    open_gaps,  # noqa: E402
)
from hsm.regions.loading import (
    load_mesh_file,  # noqa: E402
    prepare_mesh,  # noqa: E402
)
from hsm.regions.metrics import aggregate, score_object, top_only  # noqa: E402
from hsm.regions.rule import apply_rule  # noqa: E402

RULE = RegionConfig()
NO_RULE = RegionConfig(min_width=0.05, gap_merge=0.005, fragment_area=0.0, low_step=0.0, object_max_area=0.0)
"""The extractor without the usability rule: the old 5 cm size filter and 5 mm seams only."""


def open_test(mesh: trimesh.Trimesh):
    """The rule's gap test on a procedural mesh: nothing rises through a gap (hsm.regions.extract.open_gaps)."""
    m = prepare_mesh(mesh)
    return lambda gaps, y: open_gaps(m, gaps, y, RULE)


REPO = Path(__file__).resolve().parents[1]
SHARED = REPO / ".." / "shared"
ANNOTATIONS = REPO / "tests" / "data" / "regions" / "annotations.json"


class _R:
    def __init__(self, height, polygon, clearance, is_top, holes=()):
        self.height, self.polygon, self.clearance, self.is_top, self.holes = (
            height,
            polygon,
            clearance,
            is_top,
            list(holes),
        )


def bbox_top(mesh: trimesh.Trimesh) -> list[_R]:
    (x0, y0, z0), (x1, y1, z1) = mesh.bounds
    return [_R(float(y1), [(x0, z0), (x1, z0), (x1, z1), (x0, z1)], 0.5, True)]


def procedural_cases(seeds: int):
    for name in cats.names():
        c = cats.get(name)
        for s in range(seeds):
            jit = np.random.default_rng(1000 + s).uniform(0.85, 1.15, 3) if s else np.ones(3)
            dims = tuple(float(v) for v in np.asarray(c.dims) * jit)
            a = generate(name, dims, seed=s)
            usable, _ = apply_rule([r for r in a.regions if not r.enclosed], a.mesh.bounds, RULE, open_test(a.mesh))
            yield f"{name}#{s}", a.mesh, [_R(r.height, r.polygon, r.clearance, r.is_top, r.holes) for r in usable]


def external_cases(heldout: bool | None = None):
    if not ANNOTATIONS.is_file() or not SHARED.is_dir():
        return
    data = json.loads(ANNOTATIONS.read_text())
    for obj in data["objects"]:
        if heldout is not None and bool(obj.get("heldout")) != heldout:
            continue
        path = SHARED / "assets_external" / obj["file"]
        if not path.is_file():
            continue
        gt = [_R(r["height"], r["polygon"], r["clearance"], r["is_top"], r.get("holes", ())) for r in obj["regions"]]
        yield obj["file"], load_mesh_file(path), gt


def score(cases, verbose: bool, ablation: bool = True):
    rows = {"ours": [], "ours, top surfaces only": [], "baseline: bbox top only": []}
    if ablation:
        rows["ours without the usability rule"] = []
    per_cat: dict[str, list] = {}
    for name, mesh, gt in cases:
        pred = extract_support_regions(mesh)
        s = score_object(pred, gt)
        rows["ours"].append(s)
        rows["ours, top surfaces only"].append(score_object(top_only(pred), gt))
        rows["baseline: bbox top only"].append(score_object(bbox_top(mesh), gt))
        if ablation:
            rows["ours without the usability rule"].append(score_object(extract_support_regions(mesh, NO_RULE), gt))
        per_cat.setdefault(name.split("#")[0], []).append(s)
        if verbose and (s.iou < 0.85 or s.hits < max(s.n_pred, s.n_true)):
            print(f"  {name:55s} iou={s.iou:.2f} hits={s.hits} pred={s.n_pred} true={s.n_true}")
    return rows, per_cat


def print_table(title: str, rows) -> None:
    print(f"\n### {title}\n")
    print("| method | objects | true regions | predicted | mean IoU | precision | recall | F1 |")
    print("|---|---|---|---|---|---|---|---|")
    for k, v in rows.items():
        a = aggregate(v)
        print(
            f"| {k} | {a.n_objects} | {a.n_true} | {a.n_pred} | {a.mean_iou:.3f} | {a.precision:.3f} | "
            f"{a.recall:.3f} | {a.f1:.3f} |"
        )


def speed(reps: int) -> None:
    meshes = []
    for rel in (
        "robotlocomotion_models/tutorials_polyhaven/wooden_bookshelf_worn_1k.gltf",
        "quaternius_furniture/models/2019/Bookcase_Books.glb",
        "robotlocomotion_models/tutorials_polyhaven/sofa_03_1k.gltf",
        "robotlocomotion_models/dishes/evo_bowl.gltf",
    ):
        p = SHARED / "assets_external" / rel
        if p.is_file():
            meshes.append((rel.split("/")[-1], load_mesh_file(p)))
    for cat in ("bookshelf", "tv_stand", "table", "bed"):
        m = generate(cat, cats.get(cat).dims, seed=0).mesh
        while len(m.faces) < 10_000:
            m = m.subdivide()
        meshes.append((f"procedural {cat} (subdivided)", m))
    print(f"\n### speed (ms per mesh, median of {reps} runs; CPU = process time of all threads)\n")
    print("| mesh | faces | median wall ms | min wall ms | median CPU ms |")
    print("|---|---|---|---|---|")
    meds, cpus, mins = [], [], []
    for name, m in meshes:
        extract_support_regions(m)  # warm caches / imports
        ts, cs = [], []
        for _ in range(reps):
            t, c = time.perf_counter(), time.process_time()
            extract_support_regions(m)
            ts.append((time.perf_counter() - t) * 1000)
            cs.append((time.process_time() - c) * 1000)
        meds.append(statistics.median(ts) * 10_000 / len(m.faces))
        cpus.append(statistics.median(cs) * 10_000 / len(m.faces))
        mins.append(min(ts) * 10_000 / len(m.faces))
        print(
            f"| {name} | {len(m.faces)} | {statistics.median(ts):.1f} | {min(ts):.1f} | {statistics.median(cs):.1f} |"
        )
    if meds:
        print(
            f"\nmedian over meshes, normalised to 10k faces: wall {statistics.median(meds):.1f} ms, "
            f"CPU {statistics.median(cpus):.1f} ms, best-of-runs wall {statistics.median(mins):.1f} ms "
            f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)"
        )


SCENES = [
    (
        "a living room with a sofa, a coffee table with a cup, a vase and a remote, a bookshelf with books and a "
        "plant, and a tv stand with a speaker",
        0,
    ),
    ("a dining room with a long wooden table with plates, glasses and a vase, a bench, chairs and a bookcase", 1),
    (
        "a bedroom with a double bed, two nightstands with lamps, a desk with a laptop and a mug, and a bookcase "
        "full of books",
        2,
    ),
    (
        "a study with a desk with a monitor and a lamp, an office chair, a bookshelf with books and a side table "
        "with a plant",
        3,
    ),
    ("a kitchen with a kitchen island with a fruit bowl and a kettle, bar stools and a cabinet with jars", 4),
]


def scenes(n: int) -> None:
    """(c): generate ``n`` scenes with the real asset pack and check where every small object stands."""
    import tempfile

    sys.path.insert(0, str(REPO / "tests"))
    from hsm.assets import AssetLibrary
    from hsm.assets.indexer import index_folder
    from hsm.pipeline import GenerateOptions, generate
    from support_check import check_scene

    pack = SHARED / "assets_external"
    if not pack.is_dir():
        print("\n(c) skipped: ../shared/assets_external not found")
        return
    with tempfile.TemporaryDirectory() as tmp:
        catalog = Path(tmp) / "catalog.json"
        index_folder(pack).save(catalog)
        lib = AssetLibrary(catalog=catalog)
        print(f"\n### (c) {n} scenes with the real asset pack: where small objects stand\n")
        print("| scene | small objects on furniture | on a real surface | moved by the optimiser | failures |")
        print("|---|---|---|---|---|")
        for text, seed in SCENES[:n]:
            sc = generate(text, seed=seed, options=GenerateOptions(assets_catalog=str(catalog)), assets=lib)
            moved = {
                t.strip()
                for line in sc.report.moved
                for t in line.split("(", 1)[-1].split(")")[0].split(",")
                if "moved (+0.000, +0.000, +0.000)" not in line
            }
            rows = check_scene(sc, lib)
            ok = [r for r in rows if r.ok]
            bad = [f"{r.object_id} on {r.host_id}" for r in rows if not r.ok and r.object_id not in moved]
            print(
                f"| {text[:60]}... (seed {seed}) | {len(rows)} | {len(ok)} | "
                f"{sum(r.object_id in moved for r in rows)} | {', '.join(bad) or 'none'} |"
            )


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--speed-reps", type=int, default=7)
    ap.add_argument("--only", choices=["accuracy", "speed", "scenes"])
    ap.add_argument("--scenes", type=int, default=0, help="(c): generate this many scenes with the real pack")
    ap.add_argument("-v", "--verbose", action="store_true")
    a = ap.parse_args()
    warnings.simplefilter("ignore")
    if a.only not in ("speed", "scenes"):
        rows, per_cat = score(procedural_cases(a.seeds), a.verbose)
        print_table(f"(a) procedural library, {len(per_cat)} categories × {a.seeds} seeds", rows)
        with_gt = {k: v for k, v in per_cat.items() if any(s.n_true for s in v)}
        sub = {"ours": [s for v in with_gt.values() for s in v]}
        print_table(f"(a') procedural, only the {len(with_gt)} categories with at least one analytic region", sub)
        surf = [k for k in per_cat if cats.get(k).has_surface]
        print_table(
            f"(a'') procedural, the {len(surf)} categories marked has_surface in hsm.categories",
            {"ours": [s for k in surf for s in per_cat[k]]},
        )
        empty = sorted(k for k in surf if not any(s.n_true for s in per_cat[k]))
        print(
            f"\nhas_surface categories without an analytic region (no flat surface meets the rule): "
            f"{', '.join(empty) or 'none'}"
        )
        rows_b, _ = score(external_cases(), a.verbose)
        if rows_b["ours"]:
            print_table("(b) hand-annotated external assets (all)", rows_b)
            print_table(
                "(b1) held-out part: annotated before the extractor was run on them",
                score(external_cases(heldout=True), a.verbose)[0],
            )
            print(
                "\n(the extractor before the usability rule, commit 4cb7457, scored 0.773 / 0.600 / 0.939 / 0.732 "
                "on (a) "
                "and 0.716 / 0.483 / 0.988 / 0.649 on (b): mean IoU / precision / recall / F1; docs/support_regions.md)"
            )
        else:
            print("\n(b) skipped: annotations or ../shared/assets_external not found")
    if a.only in (None, "speed"):
        speed(a.speed_reps)
    if a.only == "scenes" or a.scenes:
        scenes(a.scenes or 3)
    return 0


if __name__ == "__main__":
    sys.exit(main())

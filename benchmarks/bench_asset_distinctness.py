"""How distinct do the procedural categories look? Silhouette IoU and image distance, within and across families.

Run:  PYTHONPATH=src python benchmarks/bench_asset_distinctness.py [--size 64] [--docs docs/assets]

Every category is built at its typical size and rendered by the contact-sheet renderer (same view, each
image filled by its own asset). For each pair of categories it measures

* the silhouette IoU of the two images (1 = the same outline, as seen on a contact sheet), and
* the mean absolute RGB difference of the two images (0-255; colour and shading included).

It prints, per shape family, the number of categories, the mean and the largest within-family IoU, the
near-duplicate pairs (IoU > 0.9 *and* RGB difference < 12: they would look the same on a sheet), then the
within-family and across-family means over all families. ``--docs DIR`` also writes one contact sheet per
shape family (``DIR/family_<name>.png``; the single-category builders of the original home set are grouped by
their module as ``family_home_<module>.png``).
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from itertools import combinations
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from hsm import categories as cats  # noqa: E402
from hsm.assets.base import GENERATORS  # noqa: E402
from hsm.assets.procedural import generate, generator_for, procedural_categories  # noqa: E402
from hsm.assets.sheet import BACKGROUND, contact_sheet, render  # noqa: E402

DUP_IOU, DUP_RGB = 0.9, 12.0


def sheet_group(family: str) -> str:
    """The docs sheet a family's categories go on: the family itself, or ``home_<module>`` for the builders
    written for one category each (the original home set)."""
    mod = GENERATORS[family].__module__.rsplit(".", 1)[-1]
    legacy = mod in ("gen_seating", "gen_storage", "gen_tables", "gen_fixtures", "gen_small")
    return f"home_{mod.removeprefix('gen_')}" if legacy else family


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=64, help="render size in pixels")
    ap.add_argument("--docs", type=Path, default=None, help="write one contact sheet per family here")
    ap.add_argument("--tile", type=int, default=128, help="tile size of the docs sheets")
    args = ap.parse_args()

    names = procedural_categories()
    fam = {n: generator_for(n)[0] for n in names}
    meshes = {n: generate(n, cats.get(n).dims, seed=0).mesh for n in names}
    imgs = {n: np.asarray(render(meshes[n], args.size), dtype=np.float32) for n in names}
    masks = {n: np.any(np.abs(imgs[n] - np.asarray(BACKGROUND, np.float32)) > 3, axis=2) for n in names}
    flat = np.stack([masks[n].ravel() for n in names])
    rgb = np.stack([imgs[n].reshape(-1, 3) for n in names])
    idx = {n: i for i, n in enumerate(names)}

    def iou(a: str, b: str) -> float:
        x, y = flat[idx[a]], flat[idx[b]]
        return float((x & y).sum() / max(1, (x | y).sum()))

    def diff(a: str, b: str) -> float:
        return float(np.abs(rgb[idx[a]] - rgb[idx[b]]).mean())

    by_family: dict[str, list[str]] = defaultdict(list)
    for n in names:
        by_family[fam[n]].append(n)
    rows, within_all, dups = [], [], []
    for f, members in sorted(by_family.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        pairs = list(combinations(sorted(members), 2))
        ious = [iou(a, b) for a, b in pairs]
        within_all += ious
        near = [(a, b, iou(a, b), diff(a, b)) for a, b in pairs if iou(a, b) > DUP_IOU and diff(a, b) < DUP_RGB]
        dups += near
        rows.append(
            (f, len(members), np.mean(ious) if ious else float("nan"), max(ious) if ious else float("nan"), len(near))
        )
    rng = np.random.default_rng(0)
    across = []
    fams = [f for f in by_family]
    for _ in range(4000):
        fa, fb = rng.choice(len(fams), 2, replace=False)
        a = by_family[fams[fa]][rng.integers(len(by_family[fams[fa]]))]
        b = by_family[fams[fb]][rng.integers(len(by_family[fams[fb]]))]
        across.append(iou(a, b))
    # how often the closest other category (by outline) is one of the same family
    best_same = 0
    sims = flat.astype(np.float32) @ flat.T.astype(np.float32)
    area = flat.sum(1).astype(np.float32)
    union = area[:, None] + area[None, :] - sims
    iou_all = sims / np.maximum(union, 1)
    np.fill_diagonal(iou_all, -1)
    for n in names:
        j = int(np.argmax(iou_all[idx[n]]))
        best_same += fam[names[j]] == fam[n]

    print(f"{len(names)} categories, {len(by_family)} shape families (renders {args.size} px)\n")
    print("| family | categories | mean IoU within | max IoU within | near-duplicates |")
    print("|---|---:|---:|---:|---:|")
    for f, k, m, mx, nd in rows:
        if k > 1:
            print(f"| {f} | {k} | {m:.2f} | {mx:.2f} | {nd} |")
    singles = sum(1 for r in rows if r[1] == 1)
    print(f"\n{singles} families have one category each (the original home builders).")
    print(
        f"\nsilhouette IoU: within a family mean {np.mean(within_all):.3f} (median {np.median(within_all):.3f}, "
        f"{len(within_all)} pairs); across families mean {np.mean(across):.3f} ({len(across)} sampled pairs)"
    )
    print(f"nearest outline is in the same family for {best_same}/{len(names)} categories")
    print(f"near-duplicate pairs (IoU > {DUP_IOU} and RGB difference < {DUP_RGB}): {len(dups)}")
    for a, b, i, dd in sorted(dups, key=lambda t: -t[2])[:20]:
        print(f"  {a} ~ {b}: IoU {i:.2f}, RGB difference {dd:.1f}")

    if args.docs is not None:
        args.docs.mkdir(parents=True, exist_ok=True)
        groups: dict[str, list[str]] = defaultdict(list)
        for n in names:
            groups[sheet_group(fam[n])].append(n)
        for g, members in sorted(groups.items()):
            cols = min(6, len(members))
            img = contact_sheet(
                [(n, meshes[n]) for n in members],
                columns=cols,
                tile=args.tile,
                title=f"shape family {g}: {len(members)} categories",
            )
            out = args.docs / f"family_{g}.png"
            img.quantize(colors=192, method=2).save(out, optimize=True)
        print(f"\nwrote {len(groups)} contact sheets to {args.docs}")


if __name__ == "__main__":
    main()

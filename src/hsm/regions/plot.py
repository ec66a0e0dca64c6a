"""Picture of extracted regions for a person to check: one panel per height level.

Each panel shows the mesh footprint (grey, top-down, +X right, +Z down as in
:mod:`hsm.conventions`) and the regions of that level as coloured polygons
labelled with id, height and clearance.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import trimesh

from ..io import atomic_write_bytes
from .extract import DroppedRegion, ExtractedRegion


def _levels(regions: Sequence[ExtractedRegion], tol: float = 0.02) -> list[list[ExtractedRegion]]:
    out: list[list[ExtractedRegion]] = []
    for r in sorted(regions, key=lambda r: r.height):
        if out and r.height - out[-1][-1].height <= tol:
            out[-1].append(r)
        else:
            out.append([r])
    return out


def plot_regions(mesh: trimesh.Trimesh, regions: Sequence[ExtractedRegion], path: str | Path,
                 dropped: Sequence[DroppedRegion] = (), title: str = "") -> Path:
    """Write a PNG with one top-down panel per region level (atomically)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MPath

    levels = _levels(regions) or [[]]
    n = len(levels)
    cols = min(n, 4)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.4 * rows + 0.4), squeeze=False)
    tri = mesh.triangles[:, :, [0, 2]]
    (x0, _, z0), (x1, y1, z1) = mesh.bounds
    pad = 0.05 * max(x1 - x0, z1 - z0, 1e-3)
    colors = plt.get_cmap("tab10")
    for k, ax in enumerate(axes.ravel()):
        ax.set_axis_off()
        if k >= n:
            continue
        lv = levels[k]
        h = lv[0].height if lv else y1
        ax.set_axis_on()
        ax.add_collection(matplotlib.collections.PolyCollection(tri, facecolors="0.85", edgecolors="none"))
        for j, r in enumerate(lv):
            verts = [np.asarray(r.polygon + r.polygon[:1])] + [np.asarray(hh + hh[:1]) for hh in r.holes]
            codes = []
            for v in verts:
                codes += [MPath.MOVETO] + [MPath.LINETO] * (len(v) - 2) + [MPath.CLOSEPOLY]
            p = MPath(np.concatenate(verts), codes)
            ax.add_patch(PathPatch(p, facecolor=colors(j % 10), alpha=0.55, edgecolor="k", lw=0.8))
            c = np.mean(np.asarray(r.polygon), axis=0)
            ax.text(c[0], c[1], f"{r.id}\nc={r.clearance:.2f}{' top' if r.is_top else ''}", ha="center",
                    va="center", fontsize=7)
        ax.set_xlim(x0 - pad, x1 + pad)
        ax.set_ylim(z1 + pad, z0 - pad)  # +Z points down the page
        ax.set_aspect("equal")
        ax.set_title(f"y = {h:.3f} m ({len(lv)} region{'s' if len(lv) != 1 else ''})", fontsize=9)
        ax.tick_params(labelsize=6)
    sub = title or "support regions"
    if dropped:
        sub += f"  ·  {len(dropped)} candidate(s) dropped"
    fig.suptitle(sub, fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return atomic_write_bytes(Path(path), buf.getvalue())

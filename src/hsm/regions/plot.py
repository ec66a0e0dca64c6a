"""Picture of extracted regions for a person to check: one panel per height level.

Each panel shows the mesh footprint (light grey, top-down, +X right, +Z down as in
:mod:`hsm.conventions`), the regions of that level as coloured polygons labelled
with id and clearance, and the rejected candidates of that level in darker grey,
hatched and labelled with their reason code.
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

LEVEL_TOL = 0.02
"""Regions and candidates within this height (metres) share a panel."""
MAX_PANELS = 16
SHOWN_AREA = 0.002
"""Rejected candidates smaller than this (m², 20 cm²) are not drawn."""
LABELLED_AREA = 0.005
"""Rejected candidates at least this large (m², 50 cm²) are labelled with their reason."""


def _levels(heights: Sequence[float], tol: float = LEVEL_TOL) -> list[float]:
    """Representative heights of groups of ``heights`` no more than ``tol`` apart (ascending)."""
    out: list[float] = []
    for h in sorted(heights):
        if not out or h - out[-1] > tol:  # measured from the group's first height: no chaining
            out.append(h)
    return out


def _panel_of(h: float, levels: list[float]) -> int:
    return int(np.argmin([abs(h - lv) if h >= lv - 1e-9 else np.inf for lv in levels]))


def _patch(polygon: Sequence[tuple[float, float]], holes: Sequence[Sequence[tuple[float, float]]], **kw):
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MPath

    verts = [np.asarray(list(polygon) + [polygon[0]])] + [np.asarray(list(h) + [h[0]]) for h in holes]
    codes: list[int] = []
    for v in verts:
        codes += [int(MPath.MOVETO)] + [int(MPath.LINETO)] * (len(v) - 2) + [int(MPath.CLOSEPOLY)]
    return PathPatch(MPath(np.concatenate(verts), codes), **kw)


def plot_regions(
    mesh: trimesh.Trimesh,
    regions: Sequence[ExtractedRegion],
    path: str | Path,
    dropped: Sequence[DroppedRegion] = (),
    title: str = "",
) -> Path:
    """Write a PNG with one top-down panel per level of regions or rejected candidates (atomically).

    Levels are the regions' heights plus those of rejected candidates of at least ``SHOWN_AREA``;
    at most ``MAX_PANELS`` panels (the levels with the largest rejected area are kept).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    shown = [d for d in dropped if d.area >= SHOWN_AREA and len(d.polygon) >= 3]
    region_levels = _levels([r.height for r in regions])
    levels = _levels([r.height for r in regions] + [d.height for d in shown])
    if len(levels) > MAX_PANELS:  # keep every region level, then the levels with most rejected area
        weight = {lv: 0.0 for lv in levels}
        for d in shown:
            weight[levels[_panel_of(d.height, levels)]] += d.area
        extra = sorted((lv for lv in levels if lv not in region_levels), key=lambda lv: -weight[lv])
        keep = set(region_levels) | set(extra[: max(0, MAX_PANELS - len(region_levels))])
        levels = sorted(keep)
    levels = levels or [float(mesh.bounds[1][1])]
    n = len(levels)
    cols = min(n, 4)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.4 * rows + 0.4), squeeze=False)
    tri = mesh.triangles[:, :, [0, 2]]
    (x0, _, z0), (x1, _, z1) = mesh.bounds
    pad = 0.05 * max(x1 - x0, z1 - z0, 1e-3)
    colors = plt.get_cmap("tab10")
    by_panel: dict[int, tuple[list[ExtractedRegion], list[DroppedRegion]]] = {k: ([], []) for k in range(n)}
    for r in regions:
        by_panel[_panel_of(r.height, levels)][0].append(r)
    for d in shown:
        k = _panel_of(d.height, levels)
        if d.height - levels[k] <= LEVEL_TOL + 1e-9:  # not on a panel dropped by MAX_PANELS
            by_panel[k][1].append(d)
    for k, ax in enumerate(axes.ravel()):
        ax.set_axis_off()
        if k >= n:
            continue
        regs, drops = by_panel[k]
        ax.set_axis_on()
        ax.add_collection(matplotlib.collections.PolyCollection(tri, facecolors="0.92", edgecolors="none"))
        for d in drops:
            ax.add_patch(_patch(d.polygon, d.holes, facecolor="0.55", alpha=0.6, edgecolor="0.3", lw=0.5, hatch="///"))
            if d.area >= LABELLED_AREA:
                ax.text(d.centroid[0], d.centroid[1], d.reason, ha="center", va="center", fontsize=5, color="0.15")
        for j, r in enumerate(regs):
            ax.add_patch(_patch(r.polygon, r.holes, facecolor=colors(j % 10), alpha=0.55, edgecolor="k", lw=0.8))
            c = r.shape().representative_point()
            ax.text(
                c.x,
                c.y,
                f"{r.id}\nc={r.clearance:.2f}{' top' if r.is_top else ''}",
                ha="center",
                va="center",
                fontsize=7,
            )
        ax.set_xlim(x0 - pad, x1 + pad)
        ax.set_ylim(z1 + pad, z0 - pad)  # +Z points down the page
        ax.set_aspect("equal")
        ax.set_title(
            f"y = {levels[k]:.3f} m: {len(regs)} region{'s' if len(regs) != 1 else ''}, {len(drops)} rejected",
            fontsize=8,
        )
        ax.tick_params(labelsize=6)
    sub = title or "support regions"
    if dropped:
        sub += f"  ·  {len(dropped)} candidate(s) rejected (grey)"
    fig.suptitle(sub, fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return atomic_write_bytes(Path(path), buf.getvalue())

"""Draw ``docs/relations.png``: the side regions of a reference object, seen from above.

Run ``.venv/bin/python docs/relations_figure.py``. The regions are the ones
:func:`hsm.relations.score` uses (SceneEval's side_of: beyond a face, within 1.25x the half size
along the face), drawn in the project's top view (+X to the right, +Z down the page).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import FancyArrow, Polygon  # noqa: E402

from hsm.relations import Side, thresholds, world_side_vector  # noqa: E402

HW, HD = 0.8, 0.5
M = 1.0 + thresholds.SIDE_MARGIN
COLOURS = {Side.LEFT: "#4c9be8", Side.RIGHT: "#e8964c", Side.FRONT: "#5cb85c", Side.BACK: "#b07cc6"}
NAMES = {Side.LEFT: "left_of", Side.RIGHT: "right_of", Side.FRONT: "in_front_of", Side.BACK: "behind"}
REACH = 1.4


def _world(points: np.ndarray, yaw: float) -> np.ndarray:
    t = np.radians(yaw)
    c, s = np.cos(t), np.sin(t)
    return np.stack([c * points[:, 0] + s * points[:, 1], -s * points[:, 0] + c * points[:, 1]], axis=1)


def _region(side: Side) -> np.ndarray:
    """The side's region in the reference's local (x, z) frame, cut at REACH."""
    if side == Side.LEFT:
        return np.array([[-HW - REACH, -M * HD], [-HW, -M * HD], [-HW, M * HD], [-HW - REACH, M * HD]])
    if side == Side.RIGHT:
        return np.array([[HW, -M * HD], [HW + REACH, -M * HD], [HW + REACH, M * HD], [HW, M * HD]])
    if side == Side.FRONT:
        return np.array([[-M * HW, HD], [M * HW, HD], [M * HW, HD + REACH], [-M * HW, HD + REACH]])
    return np.array([[-M * HW, -HD - REACH], [M * HW, -HD - REACH], [M * HW, -HD], [-M * HW, -HD]])


def panel(ax, yaw: float) -> None:
    for side in (Side.LEFT, Side.RIGHT, Side.FRONT, Side.BACK):
        poly = _world(_region(side), yaw)
        ax.add_patch(Polygon(poly, closed=True, color=COLOURS[side], alpha=0.35, lw=0))
        c = poly.mean(axis=0)
        ax.text(c[0], c[1], NAMES[side], ha="center", va="center", fontsize=9)
    box = _world(np.array([[-HW, -HD], [HW, -HD], [HW, HD], [-HW, HD]]), yaw)
    ax.add_patch(Polygon(box, closed=True, fc="#dddddd", ec="black", lw=1.5))
    f = world_side_vector(Side.FRONT, yaw)[[0, 2]]
    ax.add_patch(FancyArrow(0, 0, *(f * (HD - 0.05)), width=0.05, color="black", length_includes_head=True))
    ax.text(
        0,
        0,
        "X",
        ha="center",
        va="center",
        fontsize=14,
        weight="bold",
        color="white",
        bbox={"boxstyle": "circle", "fc": "black"},
    )
    # the viewer stands in front of X, facing it; X's left is on the viewer's left
    v = f * (HD + REACH + 0.35)
    ax.plot(*v, marker="o", ms=12, color="black")
    ax.add_patch(FancyArrow(*v, *(-f * 0.3), width=0.03, color="black"))
    lv = world_side_vector(Side.LEFT, yaw)[[0, 2]]
    ax.annotate(
        "viewer's left", xy=v + lv * 0.45, xytext=v + lv * 0.9, fontsize=8, ha="center", arrowprops={"arrowstyle": "<-"}
    )
    ax.set_title(f"X at yaw {yaw:g}° (front: arrow)", fontsize=10)
    ax.set_xlim(-3.2, 3.2)
    ax.set_ylim(3.2, -3.2)  # +Z down the page, as hsm's top-down images
    ax.set_aspect("equal")
    ax.set_xlabel("+X →")
    ax.set_ylabel("+Z (down the page)")
    ax.grid(alpha=0.2)


def main() -> None:
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.6))
    panel(axes[0], 0.0)
    panel(axes[1], 90.0)
    fig.suptitle(
        "Sides of X, seen from above: left of X = X's local −X, as seen by someone facing X's front\n"
        "(regions: beyond the face, within 1.25× X's half size along it; most of the subject must lie "
        "inside)",
        fontsize=10,
    )
    fig.tight_layout()
    out = Path(__file__).with_name("relations.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

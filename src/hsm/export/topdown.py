"""Orthographic top-down image of a scene: walls, doors, windows and labelled objects.

Seen from above (looking down -Y) with +X to the right and +Z down the
page, as :mod:`hsm.conventions` prescribes. Each object is drawn as its
footprint with a tick on its front edge; ceiling fixtures and floor coverings are drawn see-through.
"""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon as MplPolygon  # noqa: E402

from .. import categories as cats  # noqa: E402
from ..conventions import front_vector  # noqa: E402
from ..scene import Scene  # noqa: E402

LEVEL_COLORS = {"floor": "#c9a66b", "wall": "#6b8fc9", "ceiling": "#b36bc9", "small": "#5aa05a"}


def render_top_down(scene: Scene, size_px: int = 1000, labels: bool = True) -> bytes:
    """PNG bytes of the top-down plan."""
    room = scene.room
    minx, minz, maxx, maxz = room.bounds()
    span = max(maxx - minx, maxz - minz, 1.0)
    fig, ax = plt.subplots(figsize=(size_px / 100, size_px / 100), dpi=100)
    verts = np.asarray(room.vertices + [room.vertices[0]])
    ax.fill(verts[:, 0], verts[:, 1], color="#f4f1ea", zorder=0)
    ax.plot(verts[:, 0], verts[:, 1], color="#333333", lw=4, zorder=1, solid_capstyle="round")
    for o in room.openings():
        a, b = room.opening_segment(o)
        color = "#d0442c" if o.kind == "door" else "#2c8fd0"
        ax.plot([a[0], b[0]], [a[1], b[1]], color=color, lw=7, zorder=2, solid_capstyle="butt")
        mid = (a + b) / 2 + room.walls()[o.wall].inward * 0.18
        ax.text(mid[0], mid[1], o.kind, color=color, fontsize=7, ha="center", va="center", zorder=6)
    for box in room.door_clearance_boxes():
        xy = np.asarray(box.exterior.coords)
        ax.add_patch(MplPolygon(xy, closed=True, fill=False, ls="--", ec="#d0442c", lw=0.8, zorder=1))
    order = {"floor": 0, "wall": 1, "small": 2, "ceiling": 3}
    for obj in sorted(scene.objects, key=lambda o: (order[o.level], o.bottom(), o.id)):
        fp = obj.footprint()
        color = LEVEL_COLORS[obj.level]
        z = 3 + order[obj.level]
        # ceiling fixtures and floor coverings (rugs, mats: the knowledge base says which) are see-through
        alpha = 0.35 if obj.level == "ceiling" or cats.is_floor_covering(obj.category) else 0.8
        ax.add_patch(MplPolygon(fp, closed=True, fc=color, ec="#222222", lw=0.6, alpha=alpha, zorder=z))
        c = fp.mean(axis=0)
        f = front_vector(obj.transform.yaw_deg)
        half = obj.dimensions[2] / 2
        ax.plot([c[0] + f[0] * half * 0.5, c[0] + f[0] * half], [c[1] + f[2] * half * 0.5, c[1] + f[2] * half],
                color="#222222", lw=1.0, zorder=z)
        if labels and obj.level != "small":
            ax.text(c[0], c[1], obj.id, fontsize=6.5 if obj.level != "ceiling" else 5.5, ha="center",
                    va="center", zorder=8, bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.7))
    pad = 0.05 * span + 0.2
    ax.set_xlim(minx - pad, maxx + pad)
    ax.set_ylim(maxz + pad, minz - pad)  # +Z points down the page
    ax.set_aspect("equal")
    ax.set_xlabel("x (m) →")
    ax.set_ylabel("z (m) ↓")
    n_small = sum(o.level == "small" for o in scene.objects)
    ax.set_title(f"{room.room_type}: {len(scene.objects)} objects ({n_small} small) — top view, +Y up",
                 fontsize=9)
    ax.grid(True, lw=0.3, alpha=0.4)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()

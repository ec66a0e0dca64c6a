"""What a floor motif asks of the layout beyond its rectangle: tall members and access needs.

* Tall members (top over :data:`~hsm.layout.problems.TALL` above the floor) may not stand in front
  of a window: their footprints go to :attr:`LayoutItem.tall_parts`.
* Members that people use — seats, beds, tables and desks, appliances (roles of the knowledge
  base) — must stay reachable from the door by a walkway: one :class:`AccessNeed` per member,
  whose access points lie just outside the motif's rectangle in front of the member's functional
  sides (:func:`hsm.evaluate.judges.functional_sides`, the sides SceneEval's accessibility
  scores). A point counts only when the way from the side out of the motif is not covered by
  another member (a chair pushed under a desk leaves the desk front reachable beside it).

Everything is in the motif's own frame (metres, front +Z, origin at the footprint centre).
"""

from __future__ import annotations

import math

import numpy as np

from .. import knowledge
from ..evaluate.judges import functional_sides
from ..layout.problems import TALL
from ..layout.walkways import AccessNeed
from ..motifs.arrangement import Arrangement
from ..relations import side_vector_xz

ACCESS_ROLES = ("seat", "bed", "table_like", "appliance")
"""Roles of the members that must stay reachable."""
SAMPLE_STEP = 0.1
"""Spacing (m) of the access points along a side."""
OUTSIDE = 0.1
"""Access points lie this far (m) outside the motif's rectangle."""

Rect = tuple[float, float, float, float, float]


def _leaf_rects(arr: Arrangement) -> list[tuple[str, str, Rect, float]]:
    """``(label, category, (cx, cz, yaw, hw, hd), top)`` of every leaf in the motif frame."""
    out = []
    for leaf, mat in arr.world_leaves():
        yaw = math.degrees(math.atan2(mat[0, 2], mat[2, 2]))
        w, h, d = leaf.dims
        out.append(
            (leaf.label, leaf.category, (float(mat[0, 3]), float(mat[2, 3]), yaw, w / 2, d / 2), float(mat[1, 3]) + h)
        )
    return out


def tall_parts(arr: Arrangement) -> tuple[Rect, ...]:
    """Footprints of the members whose top is over :data:`TALL` above the floor."""
    return tuple(r for _, _, r, top in _leaf_rects(arr) if top > TALL)


def needs_access(category: str) -> bool:
    kb = knowledge.current()
    return category in kb and any(kb.has_role(category, role) for role in ACCESS_ROLES)


def _to_motif(rect: Rect, local: np.ndarray) -> np.ndarray:
    cx, cz, yaw, _, _ = rect
    t = math.radians(yaw)
    c, s = math.cos(t), math.sin(t)
    return np.stack([c * local[:, 0] + s * local[:, 1] + cx, -s * local[:, 0] + c * local[:, 1] + cz], axis=1)


def _inside(rect: Rect, pts: np.ndarray, shrink: float = 0.01) -> np.ndarray:
    cx, cz, yaw, hw, hd = rect
    t = math.radians(yaw)
    c, s = math.cos(t), math.sin(t)
    dx, dz = pts[..., 0] - cx, pts[..., 1] - cz
    lx, lz = c * dx - s * dz, s * dx + c * dz
    return (np.abs(lx) < hw - shrink) & (np.abs(lz) < hd - shrink)


def access_needs(arr: Arrangement, name: str = "") -> tuple[AccessNeed, ...]:
    """One need per member that must stay reachable; ``name`` prefixes the labels (the motif's id)."""
    rects = _leaf_rects(arr)
    w, _, d = arr.dims
    hw, hd = w / 2, d / 2
    out = []
    for k, (label, cat, rect, _) in enumerate(rects):
        if not needs_access(cat):
            continue
        sides = functional_sides(cat, "floor") or ("front",)
        points: list[tuple[float, float]] = []
        for side in sides:
            sx, sz = side_vector_xz(side)
            extent = 2 * (rect[3] if sz else rect[4])
            n = max(2, int(math.ceil(extent / SAMPLE_STEP)) + 1)
            u = np.linspace(-extent / 2 + 0.05, extent / 2 - 0.05, n) if extent > 0.1 else np.zeros(1)
            local = (
                np.stack([u, np.full_like(u, rect[4] * sz)], axis=1)
                if sz
                else np.stack([np.full_like(u, rect[3] * sx), u], axis=1)
            )
            start = _to_motif(rect, local)
            t = math.radians(rect[2])
            normal = np.array([math.cos(t) * sx + math.sin(t) * sz, -math.sin(t) * sx + math.cos(t) * sz])
            for p in start:
                with np.errstate(divide="ignore"):
                    tx = (np.sign(normal[0]) * hw - p[0]) / normal[0] if abs(normal[0]) > 1e-9 else np.inf
                    tz = (np.sign(normal[1]) * hd - p[1]) / normal[1] if abs(normal[1]) > 1e-9 else np.inf
                t_exit = max(0.0, min(tx, tz))
                steps = p + normal * np.arange(0.02, t_exit + 0.03, 0.05)[:, None]
                if any(_inside(r, steps).any() for j, (_, _, r, _) in enumerate(rects) if j != k):
                    continue
                q = p + normal * (t_exit + OUTSIDE)
                points.append((round(float(q[0]), 4), round(float(q[1]), 4)))
        if points:
            who = f"{name}: " if name else ""
            out.append(AccessNeed(f"{who}{label.replace('_', ' ')} ({', '.join(sides)})", tuple(points)))
    return tuple(out)


__all__ = ["ACCESS_ROLES", "access_needs", "needs_access", "tall_parts"]

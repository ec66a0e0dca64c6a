"""What a floor motif asks of the layout beyond its rectangle: tall members, solid parts and access needs.

* Tall members (over :data:`~hsm.layout.problems.TALL` high) may not stand in front of a window:
  their footprints go to :attr:`LayoutItem.tall_parts`.
* The members' own footprints (:attr:`LayoutItem.solid_parts`) are what blocks a walkway; the floor
  between them (beside a nightstand, under a pulled-out chair) stays walkable.
* Members that people use — seats, beds, tables and desks, appliances, shop fixtures (roles of the
  knowledge base) — must stay reachable from the door: one :class:`AccessNeed` per member, whose access
  points lie on the middle line of each functional side's access strip
  (:func:`hsm.evaluate.judges.functional_sides` and the strips SceneEval's accessibility scores:
  0.2 m deep, 0.05 m off the side), those inside another member left out.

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

ACCESS_ROLES = ("seat", "bed", "table_like", "appliance", "retail_fixture", "exercise")
"""Roles of the members that must stay reachable (shop fixtures too: shelving, counters, displays; exercise
machines)."""
SAMPLE_STEP = 0.1
"""Spacing (m) of the access points along a side."""
STRIP_OFFSET, STRIP_DEPTH = 0.05, 0.2
"""The access strip in front of a side: this far off it (m), this deep (m) (SceneEval's accessibility)."""
ONE_SIDE_SHARE = 0.5
"""A member used from one side only (an appliance, a shelf, a desk) needs this share of that side's access
points reached (SceneEval scores the free share of the strip); a seat, or one used from several sides, needs
one point (an armchair is sat down on from beside it)."""

Rect = tuple[float, float, float, float, float]


def _leaf_rects(arr: Arrangement) -> list[tuple[str, str, Rect, float]]:
    """``(label, category, (cx, cz, yaw, hw, hd), height)`` of every leaf in the motif frame."""
    out = []
    for leaf, mat in arr.world_leaves():
        yaw = math.degrees(math.atan2(mat[0, 2], mat[2, 2]))
        w, h, d = leaf.dims
        out.append(
            (leaf.label, leaf.category, (float(mat[0, 3]), float(mat[2, 3]), yaw, w / 2, d / 2), float(mat[1, 3]) + h)
        )
    return out


def tall_parts(arr: Arrangement) -> tuple[Rect, ...]:
    """Footprints of the members taller than :data:`TALL`."""
    return tuple(r for _, _, r, height in _leaf_rects(arr) if height > TALL)


def solid_parts(arr: Arrangement) -> tuple[Rect, ...]:
    """Footprints of every member (what blocks walking)."""
    return tuple(r for _, _, r, _ in _leaf_rects(arr))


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
    out = []
    for k, (label, cat, rect, _) in enumerate(rects):
        if not needs_access(cat):
            continue
        sides = functional_sides(cat, "floor") or ("front",)
        points: list[tuple[float, float]] = []
        for side in sides:
            sx, sz = side_vector_xz(side)
            along = 2 * (rect[3] if sz else rect[4])
            n = max(1, int(math.ceil(along / SAMPLE_STEP)))
            u = (np.arange(n) + 0.5) / n * along - along / 2
            off = STRIP_OFFSET + STRIP_DEPTH / 2
            if sz:
                local = np.stack([u, np.full_like(u, sz * (rect[4] + off))], axis=1)
            else:
                local = np.stack([np.full_like(u, sx * (rect[3] + off)), u], axis=1)
            pts = _to_motif(rect, local)
            blocked = np.zeros(len(pts), dtype=bool)
            for j, (_, _, other, _) in enumerate(rects):
                if j != k:
                    blocked |= _inside(other, pts)
            points += [(round(float(p[0]), 4), round(float(p[1]), 4)) for p in pts[~blocked]]
        if points:
            who = f"{name}: " if name else ""
            share = ONE_SIDE_SHARE if len(sides) == 1 and not knowledge.current().has_role(cat, "seat") else 0.0
            out.append(AccessNeed(f"{who}{label.replace('_', ' ')} ({', '.join(sides)})", tuple(points), share))
    return tuple(out)


__all__ = ["ACCESS_ROLES", "access_needs", "needs_access", "solid_parts", "tall_parts"]

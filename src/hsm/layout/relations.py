"""Soft relations between motifs, scored for arrays of candidate poses at once.

A pose is ``(cx, cz, yaw_deg, hw, hd)``: centre, yaw and half extents (metres) of a
footprint rectangle, optionally followed by its world-box half extents ``(ex, ez)``. Either side may hold ``N`` candidates; the other broadcasts.
Scores lie in ``[0, 1]``; a relation counts as satisfied at score ``>= 0.5``
(see :func:`relation_holds`). Semantics are documented on :class:`~hsm.layout.types.Relation`.
"""

from __future__ import annotations

import numpy as np

from .geometry import EPS, rect_half_aabb

Pose = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _local(subj: Pose, targ: Pose) -> tuple[np.ndarray, np.ndarray]:
    """Subject centre in the target's frame: ``u`` along its own X, ``v`` along its front (+Z)."""
    t = np.radians(targ[2])
    dx, dz = subj[0] - targ[0], subj[1] - targ[1]
    return np.cos(t) * dx - np.sin(t) * dz, np.sin(t) * dx + np.cos(t) * dz


def footprint_gap(a: Pose, b: Pose) -> np.ndarray:
    """Distance (m) between two footprints, from their world-axis boxes (exact for axis-aligned yaws)."""
    ax, az = (a[5], a[6]) if len(a) > 5 else rect_half_aabb(a[2], a[3], a[4])
    bx, bz = (b[5], b[6]) if len(b) > 5 else rect_half_aabb(b[2], b[3], b[4])
    gx = np.maximum(np.abs(a[0] - b[0]) - ax - bx, 0.0)
    gz = np.maximum(np.abs(a[1] - b[1]) - az - bz, 0.0)
    return np.hypot(gx, gz)


def ray_hits(subj: Pose, targ: Pose) -> np.ndarray:
    """True where the subject's front ray from its centre hits the target footprint."""
    u, v = _local(subj, targ)
    rel = np.radians(subj[2] - targ[2])
    du, dv = np.sin(rel), np.cos(rel)
    t0 = np.zeros(np.broadcast(u, du).shape)
    t1 = np.full_like(t0, np.inf)
    ok = np.ones_like(t0, dtype=bool)
    for o, d, h in ((u, du, targ[3]), (v, dv, targ[4])):
        par = np.abs(d) < 1e-12
        ok &= ~(par & (np.abs(o) > h + EPS))
        with np.errstate(divide="ignore", invalid="ignore"):
            ta = np.where(par, -np.inf, (-h - o) / np.where(par, 1.0, d))
            tb = np.where(par, np.inf, (h - o) / np.where(par, 1.0, d))
        t0 = np.maximum(t0, np.minimum(ta, tb))
        t1 = np.minimum(t1, np.maximum(ta, tb))
    return ok & (t1 >= t0)


def relation_score(kind: str, subj: Pose, targ: Pose, near_distance: float = 1.5,
                   align_tol: float = 0.05) -> np.ndarray:
    """Score in ``[0, 1]`` of ``subject <kind> target`` for broadcast poses."""
    if kind in ("near", "far"):
        gap = footprint_gap(subj, targ)
        if kind == "near":
            return (0.5 + 0.5 * np.clip(1.0 - gap / near_distance, 0.0, 1.0)) * (gap < near_distance)
        return np.where(gap >= near_distance, 1.0, 0.5 * gap / near_distance)
    if kind == "around":
        return 0.5 * relation_score("near", subj, targ, near_distance) + 0.5 * ray_hits(subj, targ)
    if kind == "face_to":
        return ray_hits(subj, targ).astype(float)
    if kind == "face_same_as":
        d = np.mod(np.asarray(subj[2]) - np.asarray(targ[2]) + 180.0, 360.0) - 180.0
        return (np.abs(d) < 1.0).astype(float)
    u, v = _local(subj, targ)
    hw, hd = targ[3], targ[4]
    if kind == "center_aligned":
        return ((np.abs(u) < align_tol) | (np.abs(v) < align_tol)).astype(float)
    if kind == "in_front_of":
        ok = (v > hd - EPS) & (np.abs(u) < hw)
        return ok * (1.0 - 0.5 * np.abs(u) / hw)
    if kind == "behind":
        ok = (v < -hd + EPS) & (np.abs(u) < hw)
        return ok * (1.0 - 0.5 * np.abs(u) / hw)
    band = np.abs(v) <= hd + EPS
    if kind == "left_of":
        return (band & (u >= hw - EPS)).astype(float)
    if kind == "right_of":
        return (band & (u <= -hw + EPS)).astype(float)
    if kind == "side_of":
        return (band & (np.abs(u) >= hw - EPS)).astype(float)
    raise ValueError(f"unknown relation {kind!r}")


def relation_holds(score: float) -> bool:
    return bool(score >= 0.5)


def as_pose(cx, cz, yaw, hw, hd) -> Pose:
    return tuple(np.atleast_1d(np.asarray(a, dtype=float)) for a in (cx, cz, yaw, hw, hd))  # type: ignore[return-value]

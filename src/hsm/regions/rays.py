"""First hits of axis-aligned rays on a triangle mesh, vectorised (no ray-tracing scene to build).

Region extraction casts rays along the coordinate axes only (upward for clearances and gaps,
sideways for closed cabinets). A ray along axis ``a`` from ``o`` hits a triangle where the point
``(o_p, o_q)`` of the other two axes lies inside the triangle's projection on them, at the
coordinate along ``a`` of the triangle's plane there. Per triangle and axis both are linear
functions of ``(p, q)`` (three barycentric weights and the plane); candidate (triangle, ray)
pairs come from a uniform grid over the rays' projected points. The cost is about the number of
triangles near the rays plus the number of pairs, with no acceleration structure to build: an
embree scene of 10k triangles takes longer to build (through ``trimesh.ray``) than all the rays
of a region extraction take here. Triangles seen edge-on (no projected area) are not hit.
Lengths are metres, float64.
"""

from __future__ import annotations

import numpy as np

INSIDE_TOL = 1e-12
"""A ray on a triangle's edge (a barycentric weight down to ``-INSIDE_TOL``) hits it."""


class AxisRays:
    """Axis-aligned ray casts on fixed triangles ``(n, 3, 3)`` (metres); their boxes are kept."""

    def __init__(self, triangles: np.ndarray, boxes: tuple[np.ndarray, np.ndarray] | None = None) -> None:
        """``boxes``: the triangles' ``(lo, hi)`` corners, ``(n, 3)`` each, when known already."""
        self.triangles = np.asarray(triangles, dtype=float).reshape(-1, 3, 3)
        if boxes is None:
            a, b, c = self.triangles[:, 0], self.triangles[:, 1], self.triangles[:, 2]
            boxes = (np.minimum(np.minimum(a, b), c), np.maximum(np.maximum(a, b), c))
        self.lo, self.hi = boxes

    def _coefficients(self, faces: np.ndarray, axis: int) -> tuple[np.ndarray, np.ndarray]:
        """The ``faces`` with a projected area across ``axis`` and, per such face, 12 coefficients:
        barycentric weights ``w_i = c[3i] p + c[3i+1] q + c[3i+2]`` (``i`` = 0, 1, 2) and the plane
        ``a = c[9] p + c[10] q + c[11]``."""
        p, q = [i for i in range(3) if i != axis]
        t = np.take(self.triangles, faces, axis=0)
        for _ in range(2):  # once more without the faces seen edge-on, if there are any
            ap, aq, bp, bq, cp, cq = t[:, 0, p], t[:, 0, q], t[:, 1, p], t[:, 1, q], t[:, 2, p], t[:, 2, q]
            d2 = (bp - ap) * (cq - aq) - (bq - aq) * (cp - ap)  # twice the signed projected area
            flat = d2 == 0
            if not flat.any():
                break
            faces, t = np.compress(~flat, faces), np.compress(~flat, t, axis=0)
        inv = 1.0 / d2
        c = np.empty((len(faces), 12))
        for i, (u, v, s, r) in enumerate(((bp, bq, cp, cq), (cp, cq, ap, aq), (ap, aq, bp, bq))):
            # weight of corner i: the edge function of the opposite edge (u, v) -> (s, r), over d2
            c[:, 3 * i] = (v - r) * inv
            c[:, 3 * i + 1] = (s - u) * inv
            c[:, 3 * i + 2] = ((r - v) * u - (s - u) * v) * inv
        ya, yb, yc = t[:, 0, axis], t[:, 1, axis], t[:, 2, axis]
        c[:, 9] = c[:, 0] * ya + c[:, 3] * yb + c[:, 6] * yc
        c[:, 10] = c[:, 1] * ya + c[:, 4] * yb + c[:, 7] * yc
        c[:, 11] = c[:, 2] * ya + c[:, 5] * yb + c[:, 8] * yc
        return faces, c

    def first_hits(self, origins: np.ndarray, axis: int, sign: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
        """Distance along each ray to the first triangle hit (``inf`` when none) and that triangle
        (``-1`` when none), for rays from ``origins`` ``(k, 3)`` along ``sign`` × axis ``axis``.

        Only hits at a positive distance count; ties go to the lowest triangle index.
        """
        origins = np.asarray(origins, dtype=float).reshape(-1, 3)
        k = len(origins)
        dist = np.full(k, np.inf)
        face = np.full(k, -1, dtype=np.int64)
        if k == 0 or len(self.triangles) == 0:
            return dist, face
        up = sign > 0
        p, q = [i for i in range(3) if i != axis]
        rp, rq, ra = origins[:, p], origins[:, q], origins[:, axis]
        x0, x1, z0, z1 = rp.min(), rp.max(), rq.min(), rq.max()
        lo, hi = self.lo, self.hi
        ahead = hi[:, axis] > ra.min() if up else lo[:, axis] < ra.max()
        sel = np.flatnonzero(ahead & (hi[:, p] >= x0) & (lo[:, p] <= x1) & (hi[:, q] >= z0) & (lo[:, q] <= z1))
        if len(sel) == 0:
            return dist, face
        sel, coef = self._coefficients(sel, axis)
        lo, hi = np.take(lo, sel, axis=0), np.take(hi, sel, axis=0)
        # a grid of about one ray per cell over the rays' bounding box (at most about 3k cells)
        w, h = x1 - x0, z1 - z0
        step = max(float(np.sqrt(w * h / k)), max(w, h) / k, 1e-9)
        nx, nz = int(w // step) + 1, int(h // step) + 1
        ray_cell = np.minimum((rp - x0) // step, nx - 1).astype(np.int64) * nz
        ray_cell += np.minimum((rq - z0) // step, nz - 1).astype(np.int64)
        ray_order = np.argsort(ray_cell, kind="stable")
        cell_start = np.searchsorted(np.take(ray_cell, ray_order), np.arange(nx * nz + 1))
        # the nearest ray origin of each cell: a triangle wholly behind it can hit no ray there
        near = np.full(nx * nz, np.inf if up else -np.inf)
        (np.minimum if up else np.maximum).at(near, ray_cell, ra)
        i0 = np.clip((lo[:, p] - x0) // step, 0, nx - 1).astype(np.int64)
        i1 = np.clip((hi[:, p] - x0) // step, 0, nx - 1).astype(np.int64)
        j0 = np.clip((lo[:, q] - z0) // step, 0, nz - 1).astype(np.int64)
        j1 = np.clip((hi[:, q] - z0) // step, 0, nz - 1).astype(np.int64)
        nj = j1 - j0 + 1
        n_cells = (i1 - i0 + 1) * nj
        if (n_cells == 1).all():
            t_of, cell = np.arange(len(sel)), i0 * nz + j0
        else:  # (triangle, cell) pairs
            t_of = np.repeat(np.arange(len(sel)), n_cells)
            r = np.arange(len(t_of)) - np.repeat(np.cumsum(n_cells) - n_cells, n_cells)
            nj_t = np.take(nj, t_of)
            cell = (np.take(i0, t_of) + r // nj_t) * nz + np.take(j0, t_of) + r % nj_t
        start = np.take(cell_start, cell)
        count = np.take(cell_start, cell + 1) - start
        reach = np.take(hi[:, axis] if up else lo[:, axis], t_of)
        busy = (count > 0) & (reach > np.take(near, cell) if up else reach < np.take(near, cell))
        t_of, start, count = np.compress(busy, t_of), np.compress(busy, start), np.compress(busy, count)
        if len(t_of) == 0:
            return dist, face
        t_pair = np.repeat(t_of, count)  # (triangle, ray) pairs
        ray = np.take(ray_order, np.arange(len(t_pair)) + np.repeat(start - (np.cumsum(count) - count), count))
        c = np.take(coef, t_pair, axis=0)
        px, pz = np.take(rp, ray), np.take(rq, ray)
        t = c[:, 9] * px + c[:, 10] * pz + c[:, 11] - np.take(ra, ray)
        if not up:
            t = -t
        hit = (t > 0) & (c[:, 0] * px + c[:, 1] * pz + c[:, 2] >= -INSIDE_TOL)
        hit &= c[:, 3] * px + c[:, 4] * pz + c[:, 5] >= -INSIDE_TOL
        hit &= c[:, 6] * px + c[:, 7] * pz + c[:, 8] >= -INSIDE_TOL
        if not hit.any():
            return dist, face
        f = np.take(sel, np.compress(hit, t_pair))
        ray, t = np.compress(hit, ray), np.compress(hit, t)
        np.minimum.at(dist, ray, t)
        best = t == np.take(dist, ray)
        face[:] = len(self.triangles)
        np.minimum.at(face, np.compress(best, ray), np.compress(best, f))  # ties: the lowest triangle index
        face[face == len(self.triangles)] = -1
        return dist, face


def first_hits(
    triangles: np.ndarray, origins: np.ndarray, axis: int, sign: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """:meth:`AxisRays.first_hits` on ``triangles`` ``(n, 3, 3)`` (one-off; keep an :class:`AxisRays`
    to cast more rays on the same triangles)."""
    return AxisRays(triangles).first_hits(origins, axis, sign)

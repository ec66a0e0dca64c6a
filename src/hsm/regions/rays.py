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
"""A ray within this barycentric weight of a triangle's edge is on the edge (see :class:`AxisRays`)."""
PEEL = 0.25
"""Triangles starting within this share of the rays' reach beyond a ray's origin are tried on it
first; the others only if it hits nothing that near."""
KEY_MARGIN = 1e-9
"""Slack of the sorted ray keys (a cell's keys span 0.5 over the rays' spread of origins): a ray
within it of a triangle's reach is paired with it anyway."""


class AxisRays:
    """Axis-aligned ray casts on fixed triangles ``(n, 3, 3)`` (metres); their boxes are kept.

    A ray exactly on a triangle's edge (in projection along the ray) hits it, unless ``neighbors``
    are given: then an edge shared with a triangle facing the same way along the ray is claimed by
    exactly one of the two (a top-left rule: a ray through a surface's inner edge or vertex hits it
    once), and a ray on the outline of a surface as seen along the ray (an edge with no such
    neighbour) grazes it and misses. Sample grids often line up with the edges of low-poly models,
    so the rule decides whole rows of rays along a rail or a board's edge.
    """

    def __init__(
        self,
        triangles: np.ndarray,
        boxes: tuple[np.ndarray, np.ndarray] | None = None,
        neighbors: np.ndarray | None = None,
    ) -> None:
        """``boxes``: the triangles' ``(lo, hi)`` corners, ``(n, 3)`` each, when known already;
        ``neighbors``: ``(n, 3)`` the triangle across the edge opposite each corner (-1: none)."""
        self.triangles = np.asarray(triangles, dtype=float).reshape(-1, 3, 3)
        if boxes is None:
            a, b, c = self.triangles[:, 0], self.triangles[:, 1], self.triangles[:, 2]
            boxes = (np.minimum(np.minimum(a, b), c), np.maximum(np.maximum(a, b), c))
        self.lo, self.hi = boxes
        self.neighbors = neighbors
        self._area: dict[int, np.ndarray] = {}

    def _signed_area(self, axis: int) -> np.ndarray:
        """Twice the signed projected area of every triangle across ``axis`` (cached)."""
        if axis not in self._area:
            p, q = [i for i in range(3) if i != axis]
            t = self.triangles
            ap, aq, bp, bq, cp, cq = t[:, 0, p], t[:, 0, q], t[:, 1, p], t[:, 1, q], t[:, 2, p], t[:, 2, q]
            self._area[axis] = (bp - ap) * (cq - aq) - (bq - aq) * (cp - ap)
        return self._area[axis]

    def _coefficients(self, faces: np.ndarray, axis: int) -> np.ndarray:
        """Per face of ``faces`` (each with a projected area across ``axis``), 15 coefficients:
        barycentric weights ``w_i = c[3i] p + c[3i+1] q + c[3i+2]`` (``i`` = 0, 1, 2), the plane
        ``a = c[9] p + c[10] q + c[11]`` and the least weight ``c[12 + i]`` that is inside."""
        p, q = [i for i in range(3) if i != axis]
        t = np.take(self.triangles, faces, axis=0)
        ap, aq, bp, bq, cp, cq = t[:, 0, p], t[:, 0, q], t[:, 1, p], t[:, 1, q], t[:, 2, p], t[:, 2, q]
        d2 = np.take(self._signed_area(axis), faces)  # twice the signed projected area
        inv = 1.0 / d2
        c = np.empty((len(faces), 15))
        for i, (u, v, s, r) in enumerate(((bp, bq, cp, cq), (cp, cq, ap, aq), (ap, aq, bp, bq))):
            # weight of corner i: the edge function of the opposite edge (u, v) -> (s, r), over d2
            c[:, 3 * i] = (v - r) * inv
            c[:, 3 * i + 1] = (s - u) * inv
            c[:, 3 * i + 2] = ((r - v) * u - (s - u) * v) * inv
        ya, yb, yc = t[:, 0, axis], t[:, 1, axis], t[:, 2, axis]
        c[:, 9] = c[:, 0] * ya + c[:, 3] * yb + c[:, 6] * yc
        c[:, 10] = c[:, 1] * ya + c[:, 4] * yb + c[:, 7] * yc
        c[:, 11] = c[:, 2] * ya + c[:, 5] * yb + c[:, 8] * yc
        c[:, 12:] = -INSIDE_TOL
        if self.neighbors is not None:
            # edge i runs from corner i + 1 to corner i + 2; counter-clockwise in (p, q) once flipped with d2
            nb = np.take(self.neighbors, faces, axis=0)
            area = self._signed_area(axis)
            s = np.sign(d2)
            same = (nb >= 0) & (np.sign(np.take(area, np.maximum(nb, 0))) == s[:, None])
            corners = ((bp, bq, cp, cq), (cp, cq, ap, aq), (ap, aq, bp, bq))
            for i, (up_, uq, vp, vq) in enumerate(corners):
                ep, eq = (vp - up_) * s, (vq - uq) * s
                claims = (ep > 0) | ((ep == 0) & (eq > 0))  # of the two triangles on an inner edge, one
                c[:, 12 + i] = np.where(same[:, i] & claims, -INSIDE_TOL, INSIDE_TOL)
        return c

    def first_hits(
        self, origins: np.ndarray, axis: int, sign: float = 1.0, faces: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Distance along each ray to the first triangle hit (``inf`` when none) and that triangle
        (``-1`` when none), for rays from ``origins`` ``(k, 3)`` along ``sign`` × axis ``axis``.

        Only hits at a positive distance count; ties go to the lowest triangle index. ``faces``
        (indices) limits the triangles looked at, when the caller knows the others cannot be hit.
        """
        origins = np.asarray(origins, dtype=float).reshape(-1, 3)
        dist = np.full(len(origins), np.inf)
        face = np.full(len(origins), len(self.triangles), dtype=np.int64)  # none yet
        if len(origins) and len(self.triangles):
            self._cast(origins, axis, sign > 0, dist, face, faces)
        face[face == len(self.triangles)] = -1
        return dist, face

    def _cast(
        self,
        origins: np.ndarray,
        axis: int,
        up: bool,
        dist: np.ndarray,
        face: np.ndarray,
        faces: np.ndarray | None,
    ) -> None:
        """:meth:`first_hits` into ``dist`` and ``face`` (in place)."""
        k = len(origins)
        p, q = [i for i in range(3) if i != axis]
        rp, rq = origins[:, p], origins[:, q]
        ra = origins[:, axis] if up else -origins[:, axis]  # along the ray: all as if it ran towards +axis
        x0, x1, z0, z1 = rp.min(), rp.max(), rq.min(), rq.max()
        lo, hi = self.lo, self.hi
        if faces is not None:
            lo, hi = np.take(lo, faces, axis=0), np.take(hi, faces, axis=0)
        far_end = hi[:, axis] if up else -lo[:, axis]
        area = self._signed_area(axis) if faces is None else np.take(self._signed_area(axis), faces)
        sel = np.flatnonzero(
            (far_end > ra.min())
            & (hi[:, p] >= x0)
            & (lo[:, p] <= x1)
            & (hi[:, q] >= z0)
            & (lo[:, q] <= z1)
            & (area != 0)  # seen edge-on: no hit
        )
        if faces is not None:
            sel = np.take(faces, sel)
        if len(sel) == 0:
            return
        lo, hi = np.take(self.lo, sel, axis=0), np.take(self.hi, sel, axis=0)
        t_lo, t_hi = (lo[:, axis], hi[:, axis]) if up else (-hi[:, axis], -lo[:, axis])  # near, far end
        # a grid of about one ray per cell over the rays' bounding box (at most about 3k cells); the rays
        # sorted by cell, then by where they start along the axis, under keys cell + [0, 0.5)
        w, h = x1 - x0, z1 - z0
        step = max(float(np.sqrt(w * h / k)), max(w, h) / k, 1e-9)
        nx, nz = int(w // step) + 1, int(h // step) + 1
        ray_cell = np.minimum((rp - x0) // step, nx - 1).astype(np.int64) * nz
        ray_cell += np.minimum((rq - z0) // step, nz - 1).astype(np.int64)
        ra0 = float(ra.min())
        scale = 0.5 / max(float(ra.max()) - ra0, 1e-12)
        key = ray_cell + (ra - ra0) * scale
        ray_order = np.argsort(key, kind="stable")
        keys = np.take(key, ray_order)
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

        # only cells with rays, and of those only where some ray starts before the triangle's far end
        cell_start = np.searchsorted(keys, np.arange(nx * nz + 1) - 0.25)
        first_ra = np.take(np.r_[ra, np.inf], np.take(np.r_[ray_order, k], np.minimum(cell_start[:-1], k)))
        first_ra[cell_start[:-1] == cell_start[1:]] = np.inf
        busy = np.take(first_ra, cell) < np.take(t_hi, t_of)
        t_of, cell = np.compress(busy, t_of), np.compress(busy, cell)

        def at(t: np.ndarray) -> np.ndarray:
            """Keys of the triangles' cells at ``t`` along the axis (clipped inside the cell's key range)."""
            return cell + np.clip((t - ra0) * scale, -0.25, 0.75)

        # a triangle can only hit the rays of its cell that start before its far end; near triangles first:
        # those starting less than `depth` beyond a ray's origin (most rays stop there), and the others only
        # on the rays that hit nothing that near (the others' hits on them are further than `depth`)
        depth = PEEL * float(t_hi.max() - ra0)
        end = np.searchsorted(keys, at(np.take(t_hi, t_of)) + KEY_MARGIN, side="right")
        mid = np.minimum(np.searchsorted(keys, at(np.take(t_lo, t_of) - depth) - KEY_MARGIN, side="left"), end)
        beg = np.minimum(np.take(cell_start, cell), mid)

        # the plane and edge coefficients, only for the triangles still paired with rays
        used = np.flatnonzero(np.bincount(t_of, minlength=len(sel)))
        coef = self._coefficients(np.take(sel, used), axis)
        row = np.zeros(len(sel), dtype=np.int64)
        row[used] = np.arange(len(used))

        def hits(t_of: np.ndarray, start: np.ndarray, stop: np.ndarray, todo: np.ndarray | None = None) -> None:
            """Lower ``dist`` and ``face`` by the hits of triangles ``sel[t_of]`` on the sorted rays
            ``ray_order[start:stop]`` of each (only those with ``todo``)."""
            count = stop - start
            t_pair = np.repeat(t_of, count)  # (triangle, ray) pairs
            ray = np.take(ray_order, np.arange(len(t_pair)) + np.repeat(start - (np.cumsum(count) - count), count))
            if todo is not None:
                keep = np.take(todo, ray)
                t_pair, ray = np.compress(keep, t_pair), np.compress(keep, ray)
            if len(ray) == 0:
                return
            c = np.take(coef, np.take(row, t_pair), axis=0)
            px, pz = np.take(rp, ray), np.take(rq, ray)
            t = c[:, 9] * px + c[:, 10] * pz + c[:, 11]
            t = (t if up else -t) - np.take(ra, ray)
            hit = (t > 0) & (c[:, 0] * px + c[:, 1] * pz + c[:, 2] >= c[:, 12])
            hit &= c[:, 3] * px + c[:, 4] * pz + c[:, 5] >= c[:, 13]
            hit &= c[:, 6] * px + c[:, 7] * pz + c[:, 8] >= c[:, 14]
            if not hit.any():
                return
            f = np.take(sel, np.compress(hit, t_pair))
            ray, t = np.compress(hit, ray), np.compress(hit, t)
            np.minimum.at(dist, ray, t)
            best = t == np.take(dist, ray)
            np.minimum.at(face, np.compress(best, ray), np.compress(best, f))  # ties: the lowest triangle index

        near = end > mid
        hits(np.compress(near, t_of), np.compress(near, mid), np.compress(near, end))
        far = mid > beg
        if far.any():
            hits(np.compress(far, t_of), np.compress(far, beg), np.compress(far, mid), dist > depth)


def first_hits(
    triangles: np.ndarray, origins: np.ndarray, axis: int, sign: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """:meth:`AxisRays.first_hits` on ``triangles`` ``(n, 3, 3)`` (one-off; keep an :class:`AxisRays`
    to cast more rays on the same triangles)."""
    return AxisRays(triangles).first_hits(origins, axis, sign)

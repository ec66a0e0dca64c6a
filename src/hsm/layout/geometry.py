"""Vectorised geometry for the layout solver: free-space raster with a summed-area table,
exact rectangle-in-region tests and oriented-rectangle overlap, all over arrays of candidates.

Rectangles are given as centre ``(cx, cz)``, yaw (deg) and half extents ``(hw, hd)``
along their own X and Z (metres). Everything is numpy over ``N`` candidates at once.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon
from shapely.ops import unary_union

EPS = 1e-6
"""Geometric tolerance (m): touching is allowed, overlap deeper than this is not."""


def rect_corners(cx: np.ndarray, cz: np.ndarray, yaw: np.ndarray, hw: np.ndarray, hd: np.ndarray) -> np.ndarray:
    """Corners ``(N, 4, 2)`` of rectangles (same rotation as :func:`hsm.conventions.rotate_xz`)."""
    t = np.radians(yaw)
    c, s = np.cos(t), np.sin(t)
    lx = np.stack([-hw, hw, hw, -hw], axis=-1)
    lz = np.stack([-hd, -hd, hd, hd], axis=-1)
    x = c[..., None] * lx + s[..., None] * lz + cx[..., None]
    z = -s[..., None] * lx + c[..., None] * lz + cz[..., None]
    return np.stack([x, z], axis=-1)


def rect_half_aabb(yaw: np.ndarray, hw: np.ndarray, hd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Half extents along world X and Z of the axis-aligned box around rotated rectangles."""
    t = np.radians(yaw)
    c, s = np.abs(np.cos(t)), np.abs(np.sin(t))
    return c * hw + s * hd, s * hw + c * hd


def is_axis_yaw(yaw: np.ndarray, tol: float = 1e-6) -> np.ndarray:
    """True where the yaw is a multiple of 90 degrees."""
    r = np.mod(np.asarray(yaw, dtype=float), 90.0)
    return (r < tol) | (r > 90.0 - tol)


def boundary_segments(geom: Polygon | MultiPolygon) -> np.ndarray:
    """All boundary segments ``(E, 2, 2)`` (exteriors and holes) of a polygonal set."""
    segs = []
    polys = list(geom.geoms) if isinstance(geom, MultiPolygon) else [geom]
    for p in polys:
        for ring in [p.exterior, *p.interiors]:
            c = np.asarray(ring.coords, dtype=float)
            segs.append(np.stack([c[:-1], c[1:]], axis=1))
    return np.concatenate(segs, axis=0) if segs else np.zeros((0, 2, 2))


class FreeSpace:
    """The free part of a region (region minus fixed obstacles), answering containment queries in bulk.

    Axis-aligned queries go through a boolean raster and its summed-area table (O(1) per
    rectangle); :meth:`contains_exact` is the exact test used to confirm candidates.
    """

    def __init__(self, region: Polygon | MultiPolygon, obstacles: list[Polygon], res: float) -> None:
        free = region
        if obstacles:
            free = region.difference(unary_union([o.buffer(0) for o in obstacles]))
        if free.geom_type == "GeometryCollection":
            free = unary_union([g for g in free.geoms if g.geom_type in ("Polygon", "MultiPolygon")])
        self.free = free
        self._closed = None
        self.segments = boundary_segments(free) if not free.is_empty else np.zeros((0, 2, 2))
        minx, minz, maxx, maxz = region.bounds
        self.origin = np.array([minx, minz])
        self.res = self._coarsest_exact_res(float(res))
        self.nx = max(1, int(math.ceil((maxx - minx) / self.res - 1e-9)))
        self.nz = max(1, int(math.ceil((maxz - minz) / self.res - 1e-9)))
        self.raster_exact = self._raster_is_exact()
        """Every boundary segment is axis-aligned on raster lines: the raster test is then exact."""
        self.sat = self._build_sat()

    @property
    def closed(self):
        """The free set grown by :data:`EPS` (boundary contact counts as inside), prepared."""
        if self._closed is None:
            self._closed = self.free.buffer(EPS, join_style="mitre")
            shapely.prepare(self._closed)
        return self._closed

    def _coarsest_exact_res(self, res: float) -> float:
        """For a rectilinear free set, the coarsest cell size (>= ``res``) whose lines pass through every
        vertex: the raster is then exact and small. Otherwise ``res``."""
        if not len(self.segments):
            return res
        d = self.segments[:, 1] - self.segments[:, 0]
        if not ((np.abs(d[:, 0]) < 1e-9) | (np.abs(d[:, 1]) < 1e-9)).all():
            return res
        f = self.segments.reshape(-1, 2) - self.origin
        for r in (1.0, 0.5, 0.25, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005):
            if r < res - 1e-12:
                break
            q = f / r
            if (np.abs(q - np.round(q)) < 1e-6).all():
                return r
        return res

    def _raster_is_exact(self) -> bool:
        if not len(self.segments):
            return True
        d = self.segments[:, 1] - self.segments[:, 0]
        axis = (np.abs(d[:, 0]) < 1e-9) | (np.abs(d[:, 1]) < 1e-9)
        f = (self.segments.reshape(-1, 2) - self.origin) / self.res
        on_lines = np.abs(f - np.round(f)) < 1e-6
        return bool(axis.all() and on_lines.all())

    def contains(self, cx, cz, yaw, hw, hd) -> np.ndarray:
        """Exact containment: through the raster when that is exact (axis-aligned yaws, rectilinear
        region on raster lines), else :meth:`contains_exact`."""
        cx, cz, yaw, hw, hd = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (cx, cz, yaw, hw, hd)))
        if not self.raster_exact:
            return self.contains_exact(cx, cz, yaw, hw, hd)
        ax = is_axis_yaw(yaw)
        out = np.zeros(cx.shape[0], dtype=bool)
        if ax.any():
            ex, ez = rect_half_aabb(yaw[ax], hw[ax], hd[ax])
            out[ax] = self.aabb_free(cx[ax] - ex, cz[ax] - ez, cx[ax] + ex, cz[ax] + ez)
        if (~ax).any():
            out[~ax] = self.contains_exact(cx[~ax], cz[~ax], yaw[~ax], hw[~ax], hd[~ax])
        return out

    def _build_sat(self) -> np.ndarray:
        """Summed-area table ``(nx+1, nz+1)`` of *blocked* cells."""
        r = self.res
        gx = self.origin[0] + np.arange(self.nx + 1) * r
        gz = self.origin[1] + np.arange(self.nz + 1) * r
        cx = (gx[:-1] + gx[1:]) / 2
        cz = (gz[:-1] + gz[1:]) / 2
        CX, CZ = np.meshgrid(cx, cz, indexing="ij")
        if self.raster_exact:
            # every cell lies wholly inside or wholly outside: its centre decides
            free = shapely.contains_xy(self.free, CX, CZ) if not self.free.is_empty else np.zeros(CX.shape, bool)
        else:
            X, Z = np.meshgrid(gx, gz, indexing="ij")
            corner_in = shapely.contains_xy(self.closed, X, Z)
            centre_in = shapely.contains_xy(self.closed, CX, CZ)
            free = centre_in & corner_in[:-1, :-1] & corner_in[1:, :-1] & corner_in[:-1, 1:] & corner_in[1:, 1:]
        if len(self.segments) and not self.raster_exact:
            # a boundary vertex strictly inside a cell blocks it
            v = self.segments[:, 0, :]
            f = (v - self.origin) / r
            i, j = np.floor(f[:, 0]).astype(int), np.floor(f[:, 1]).astype(int)
            strict = (f[:, 0] - i > 1e-6) & (f[:, 1] - j > 1e-6)
            ok = strict & (i >= 0) & (i < self.nx) & (j >= 0) & (j < self.nz)
            free[i[ok], j[ok]] = False
        blocked = (~free).astype(np.int32)
        sat = np.zeros((self.nx + 1, self.nz + 1), dtype=np.int32)
        sat[1:, 1:] = blocked.cumsum(0).cumsum(1)
        return sat

    def aabb_free(self, x0: np.ndarray, z0: np.ndarray, x1: np.ndarray, z1: np.ndarray) -> np.ndarray:
        """Raster test: every cell the box ``[x0,x1]×[z0,z1]`` touches is free (conservative)."""
        r = self.res
        i0 = np.floor((x0 - self.origin[0]) / r + 1e-6).astype(np.int64)
        j0 = np.floor((z0 - self.origin[1]) / r + 1e-6).astype(np.int64)
        i1 = np.ceil((x1 - self.origin[0]) / r - 1e-6).astype(np.int64)
        j1 = np.ceil((z1 - self.origin[1]) / r - 1e-6).astype(np.int64)
        inside = (i0 >= 0) & (j0 >= 0) & (i1 <= self.nx) & (j1 <= self.nz) & (i1 > i0) & (j1 > j0)
        a, b = np.clip(i0, 0, self.nx), np.clip(j0, 0, self.nz)
        c, d = np.clip(i1, 0, self.nx), np.clip(j1, 0, self.nz)
        s = self.sat[c, d] - self.sat[a, d] - self.sat[c, b] + self.sat[a, b]
        return inside & (s == 0)

    def grid_free(self, xs: np.ndarray, zs: np.ndarray, ex: float, ez: float) -> np.ndarray:
        """:meth:`aabb_free` for boxes of half size ``(ex, ez)`` centred on every grid point ``(nx, nz)``.

        The box test is separable, so index bounds are computed per axis and only the
        four summed-area lookups are done on the full grid.
        """
        r = self.res
        i0 = np.floor((xs - ex - self.origin[0]) / r + 1e-6).astype(np.int64)
        i1 = np.ceil((xs + ex - self.origin[0]) / r - 1e-6).astype(np.int64)
        j0 = np.floor((zs - ez - self.origin[1]) / r + 1e-6).astype(np.int64)
        j1 = np.ceil((zs + ez - self.origin[1]) / r - 1e-6).astype(np.int64)
        okx = (i0 >= 0) & (i1 <= self.nx) & (i1 > i0)
        okz = (j0 >= 0) & (j1 <= self.nz) & (j1 > j0)
        a, c = np.clip(i0, 0, self.nx)[:, None], np.clip(i1, 0, self.nx)[:, None]
        b, d = np.clip(j0, 0, self.nz)[None, :], np.clip(j1, 0, self.nz)[None, :]
        s = self.sat[c, d] - self.sat[a, d] - self.sat[c, b] + self.sat[a, b]
        return okx[:, None] & okz[None, :] & (s == 0)

    def contains_exact(self, cx, cz, yaw, hw, hd) -> np.ndarray:
        """Exact test: each rectangle lies in the free set (boundary contact allowed)."""
        cx, cz, yaw, hw, hd = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (cx, cz, yaw, hw, hd)))
        n = cx.shape[0]
        if n == 0 or self.free.is_empty:
            return np.zeros(n, dtype=bool)
        corners = rect_corners(cx, cz, yaw, hw, hd)
        ok = shapely.contains_xy(self.closed, corners[..., 0], corners[..., 1]).all(axis=1)
        if len(self.segments) == 0 or not ok.any():
            return ok
        idx = np.nonzero(ok)[0]
        ok[idx] = ~_segments_cross_rects(self.segments, cx[idx], cz[idx], yaw[idx], hw[idx], hd[idx])
        return ok


def _segments_cross_rects(segs: np.ndarray, cx, cz, yaw, hw, hd, chunk: int = 4096) -> np.ndarray:
    """True where any segment meets the open interior of a rectangle (Liang-Barsky clip in its frame)."""
    out = np.zeros(cx.shape[0], dtype=bool)
    for s0 in range(0, cx.shape[0], chunk):
        sl = slice(s0, s0 + chunk)
        t = np.radians(yaw[sl])
        c, s = np.cos(t)[:, None], np.sin(t)[:, None]
        px = segs[None, :, :, 0] - cx[sl, None, None]
        pz = segs[None, :, :, 1] - cz[sl, None, None]
        # inverse rotation: local = R(-yaw) · p
        lx = c[..., None] * px - s[..., None] * pz
        lz = s[..., None] * px + c[..., None] * pz
        ax, az = lx[..., 0], lz[..., 0]
        dx, dz = lx[..., 1] - ax, lz[..., 1] - az
        bx = (hw[sl] - EPS)[:, None]
        bz = (hd[sl] - EPS)[:, None]
        t0 = np.zeros_like(ax)
        t1 = np.ones_like(ax)
        valid = np.ones_like(ax, dtype=bool)
        for p, q in ((-dx, ax + bx), (dx, bx - ax), (-dz, az + bz), (dz, bz - az)):
            par = np.abs(p) < 1e-12
            valid &= ~(par & (q <= 0))
            with np.errstate(divide="ignore", invalid="ignore"):
                r = np.where(par, 0.0, q / np.where(par, 1.0, p))
            t0 = np.where(~par & (p < 0), np.maximum(t0, r), t0)
            t1 = np.where(~par & (p > 0), np.minimum(t1, r), t1)
        hit = valid & (t1 - t0 > 1e-9)
        out[sl] = hit.any(axis=1)
    return out


def rects_overlap(a: tuple, b: tuple) -> np.ndarray:
    """Pairwise interior overlap ``(N, M)`` of rectangles ``a`` (N) and ``b`` (M).

    Each of ``a``/``b`` is ``(cx, cz, yaw, hw, hd)`` arrays. Touching is not overlap. World-axis
    boxes decide pairs of axis-aligned rectangles; other pairs whose boxes meet go through
    the separating-axis test.
    """
    a = tuple(np.asarray(v, dtype=float) for v in a)
    b = tuple(np.asarray(v, dtype=float) for v in b)
    aex, aez = rect_half_aabb(a[2], a[3], a[4])
    bex, bez = rect_half_aabb(b[2], b[3], b[4])
    box_hit = ((np.abs(a[0][:, None] - b[0][None, :]) < aex[:, None] + bex[None, :] - EPS)
               & (np.abs(a[1][:, None] - b[1][None, :]) < aez[:, None] + bez[None, :] - EPS))
    exact = box_hit & ~(is_axis_yaw(a[2])[:, None] & is_axis_yaw(b[2])[None, :])
    if exact.any():
        ia, ib = np.nonzero(exact)
        box_hit[ia, ib] = _sat_overlap(tuple(v[ia] for v in a), tuple(v[ib] for v in b))
    return box_hit


def _sat_overlap(a: tuple, b: tuple) -> np.ndarray:
    """Element-wise separating-axis overlap test of rectangle pairs ``a[i]``, ``b[i]``."""
    ca, cb = rect_corners(*a), rect_corners(*b)          # (K,4,2)
    sep = np.zeros(ca.shape[0], dtype=bool)
    for yaw in (a[2], b[2]):
        for ang in (0.0, 90.0):
            t = np.radians(yaw + ang)
            ax = np.stack([np.cos(t), -np.sin(t)], axis=-1)[:, None, :]
            pa, pb = (ca * ax).sum(-1), (cb * ax).sum(-1)
            sep |= (pa.max(-1) <= pb.min(-1) + EPS) | (pb.max(-1) <= pa.min(-1) + EPS)
    return ~sep


def rects_overlap_any(a: tuple, a_half: tuple, b: tuple, b_half: tuple) -> np.ndarray:
    """``rects_overlap(a, b).any(axis=1)`` with precomputed world-box half extents ``(ex, ez, is_axis)``."""
    aex, aez, aax = a_half
    bex, bez, bax = b_half
    box_hit = ((np.abs(a[0][:, None] - b[0][None, :]) < aex[:, None] + bex[None, :] - EPS)
               & (np.abs(a[1][:, None] - b[1][None, :]) < aez[:, None] + bez[None, :] - EPS))
    exact = box_hit & ~(aax[:, None] & bax[None, :])
    if exact.any():
        ia, ib = np.nonzero(exact)
        box_hit[ia, ib] = _sat_overlap(tuple(v[ia] for v in a), tuple(v[ib] for v in b))
    return box_hit.any(axis=1)

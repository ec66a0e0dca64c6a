"""Vectorised geometry of oriented boxes, the ground the relation definitions stand on.

A :class:`Boxes` holds oriented boxes that turn about +Y only (every object of a scene, and
every candidate pose of the layout solver): centre, yaw (degrees, counter-clockwise from
above, :mod:`hsm.conventions`) and half extents along the box's own X (width), Y (height)
and Z (depth, +Z its front). Fields are numpy arrays that broadcast against each other, so
one call scores thousands of candidate poses against a placed reference. A box without
heights (``cy``/``hy`` ``None``) is a footprint: height bands are then ignored.

Everything is exact (no random sampling): the share of a box inside a region is its
footprint area clipped to the region (convex clipping, vectorised) times the share of its
height interval inside the region's height band.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .sides import Side, side_axis
from .thresholds import EPSILON

Array = np.ndarray


def _arr(v) -> Array:
    return np.atleast_1d(np.asarray(v, dtype=float))


@dataclass(frozen=True)
class Boxes:
    """Oriented boxes (arrays that broadcast), metres and degrees; ``cy`` is the box's centre height."""

    cx: Array
    cz: Array
    yaw: Array
    hx: Array
    hz: Array
    cy: Array | None = None
    hy: Array | None = None

    @classmethod
    def of(cls, cx, cz, yaw, hx, hz, cy=None, hy=None) -> Boxes:
        """Boxes from scalars or arrays (``cy``/``hy`` both given or both ``None``)."""
        if (cy is None) != (hy is None):
            raise ValueError("give both cy and hy, or neither")
        return cls(
            _arr(cx),
            _arr(cz),
            _arr(yaw),
            _arr(hx),
            _arr(hz),
            None if cy is None else _arr(cy),
            None if hy is None else _arr(hy),
        )

    @classmethod
    def from_bounds(cls, position, yaw_deg: float, lo, hi) -> Boxes:
        """One box from an object pose ``T(position)·Ry(yaw)`` and its local bounds ``lo``, ``hi`` (3-vectors)."""
        lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        c = (lo + hi) / 2.0
        t = np.radians(yaw_deg)
        wx = position[0] + np.cos(t) * c[0] + np.sin(t) * c[2]
        wz = position[2] - np.sin(t) * c[0] + np.cos(t) * c[2]
        h = (hi - lo) / 2.0
        return cls.of(wx, wz, yaw_deg, h[0], h[2], position[1] + c[1], h[1])

    @property
    def flat(self) -> bool:
        return self.cy is None or self.hy is None

    def footprint_only(self) -> Boxes:
        return replace(self, cy=None, hy=None)

    @property
    def bottom(self) -> Array:
        assert self.cy is not None and self.hy is not None
        return self.cy - self.hy

    @property
    def top(self) -> Array:
        assert self.cy is not None and self.hy is not None
        return self.cy + self.hy

    @property
    def volume(self) -> Array:
        h = self.hy if self.hy is not None else np.ones_like(self.hx)
        return 8.0 * self.hx * h * self.hz

    def corners_xz(self) -> tuple[Array, Array]:
        """World corners of each footprint, ``(..., 4)`` x and z arrays, counter-clockwise from above."""
        lu = np.array([-1.0, 1.0, 1.0, -1.0])
        lv = np.array([-1.0, -1.0, 1.0, 1.0])
        u = self.hx[..., None] * lu
        v = self.hz[..., None] * lv
        t = np.radians(self.yaw)[..., None]
        c, s = np.cos(t), np.sin(t)
        return self.cx[..., None] + c * u + s * v, self.cz[..., None] - s * u + c * v


def _map(x: Boxes, f) -> Boxes:
    """``x`` with ``f`` applied to every field (heights only when present)."""
    return Boxes(
        f(x.cx),
        f(x.cz),
        f(x.yaw),
        f(x.hx),
        f(x.hz),
        None if x.cy is None else f(x.cy),
        None if x.hy is None else f(x.hy),
    )


def _broadcast(a: Boxes, b: Boxes) -> tuple[Boxes, Boxes]:
    """Both boxes' fields broadcast to one shape (to take the same subset of each)."""
    shape = np.broadcast_shapes(a.cx.shape, b.cx.shape)
    return _map(a, lambda v: np.broadcast_to(v, shape)), _map(b, lambda v: np.broadcast_to(v, shape))


def _take(x: Boxes, mask: Array) -> Boxes:
    return _map(x, lambda v: v[mask])


def to_local(ref: Boxes, x, z) -> tuple[Array, Array]:
    """World XZ points in ``ref``'s frame: ``u`` along its X (its right, seen facing it), ``v`` along its front."""
    t = np.radians(ref.yaw)
    dx, dz = np.asarray(x) - ref.cx, np.asarray(z) - ref.cz
    return np.cos(t) * dx - np.sin(t) * dz, np.sin(t) * dx + np.cos(t) * dz


def corners_in(subj: Boxes, ref: Boxes) -> tuple[Array, Array]:
    """The corners of ``subj``'s footprint in ``ref``'s local frame, ``(..., 4)`` arrays ``u``, ``v``."""
    x, z = subj.corners_xz()
    t = np.radians(ref.yaw)[..., None]
    dx, dz = x - ref.cx[..., None], z - ref.cz[..., None]
    return np.cos(t) * dx - np.sin(t) * dz, np.sin(t) * dx + np.cos(t) * dz


def polygon_area(x: Array, z: Array) -> Array:
    """Unsigned area of polygons given as ``(..., M)`` vertex arrays (shoelace)."""
    return 0.5 * np.abs(np.sum(x * np.roll(z, -1, axis=-1) - np.roll(x, -1, axis=-1) * z, axis=-1))


def _clip(x: Array, z: Array, bound: Array, axis: int, keep_above: bool) -> tuple[Array, Array]:
    """Clip polygons ``(..., M)`` to one axis-aligned half-plane; returns ``(..., 2M)`` vertices.

    Vertices outside are moved onto the boundary line and a crossing point is inserted on
    every edge that crosses it. The moved vertices all lie on that line, so they add no area:
    the area of the result is exactly that of the clipped polygon (some vertices repeat).
    """
    a, o = (x, z) if axis == 0 else (z, x)
    b = np.broadcast_to(bound[..., None], a.shape)
    finite = np.isfinite(b)
    a_cl = np.where(finite, np.maximum(a, b) if keep_above else np.minimum(a, b), a)
    an, on = np.roll(a, -1, axis=-1), np.roll(o, -1, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        cross = finite & ((a - b) * (an - b) < 0)
        t = np.where(cross, (b - a) / np.where(cross, an - a, 1.0), 0.0)
    o_x = np.where(cross, o + t * (on - o), o)
    a_x = np.where(cross, b, a_cl)
    a_out = np.stack([a_cl, a_x], axis=-1).reshape(*a.shape[:-1], -1)
    o_out = np.stack([o, o_x], axis=-1).reshape(*a.shape[:-1], -1)
    return (a_out, o_out) if axis == 0 else (o_out, a_out)


def clipped_area(x: Array, z: Array, u0, u1, v0, v1) -> Array:
    """Area of polygons ``(..., M)`` inside the axis-aligned box ``[u0, u1] x [v0, v1]`` (bounds may be ±inf)."""
    shape = np.broadcast_shapes(x.shape[:-1], np.shape(u0), np.shape(u1), np.shape(v0), np.shape(v1))
    x = np.broadcast_to(x, (*shape, x.shape[-1]))
    z = np.broadcast_to(z, (*shape, z.shape[-1]))
    for bound, axis, above in ((u0, 0, True), (u1, 0, False), (v0, 1, True), (v1, 1, False)):
        x, z = _clip(x, z, np.broadcast_to(np.asarray(bound, dtype=float), shape), axis, above)
    return polygon_area(x, z)


def _interval_share(lo: Array, hi: Array, a: Array, b: Array) -> Array:
    """Share of ``[lo, hi]`` inside ``[a, b]`` (a point interval counts 1 when inside)."""
    length = hi - lo
    inter = np.clip(np.minimum(hi, b) - np.maximum(lo, a), 0.0, None)
    point = (lo >= a) & (lo <= b)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(length > 1e-12, inter / np.where(length > 1e-12, length, 1.0), point.astype(float))


def _aligned_local(subj: Boxes, ref: Boxes) -> tuple[Array, tuple[Array, Array, Array, Array]]:
    """Where ``subj`` turns by a multiple of 90° relative to ``ref``, and its centre and half extents in
    ``ref``'s frame (exact there: the footprint is then an axis-aligned rectangle in that frame)."""
    rel = np.mod(subj.yaw - ref.yaw, 90.0)
    aligned = (rel < 1e-7) | (rel > 90.0 - 1e-7)
    quarter = np.mod(np.round((subj.yaw - ref.yaw) / 90.0), 2.0) == 1.0
    lu, lv = to_local(ref, subj.cx, subj.cz)
    ex = np.where(quarter, subj.hz, subj.hx)
    ez = np.where(quarter, subj.hx, subj.hz)
    return np.broadcast_to(aligned, np.broadcast_shapes(aligned.shape, lu.shape)), (lu, lv, ex, ez)


def region_share(subj: Boxes, ref: Boxes, u: tuple, v: tuple, y: tuple | None = None, exact: bool = True) -> Array:
    """Share of ``subj``'s volume in the region ``u0 <= u <= u1, v0 <= v <= v1`` of ``ref``'s local frame
    and, when both have heights and ``y`` is given, ``y0 <= y <= y1`` (world heights).

    ``exact=False`` (the layout solver's many candidates) takes a turned box's bounding rectangle in
    ``ref``'s frame; boxes turned by multiples of 90° relative to ``ref`` are exact either way."""
    aligned, (lu, lv, ex, ez) = _aligned_local(subj, ref)
    total = 4.0 * subj.hx * subj.hz
    ou = np.clip(np.minimum(lu + ex, u[1]) - np.maximum(lu - ex, u[0]), 0.0, None)
    ov = np.clip(np.minimum(lv + ez, v[1]) - np.maximum(lv - ez, v[0]), 0.0, None)
    area = ou * ov
    if not exact and not aligned.all():
        t = np.radians(subj.yaw - ref.yaw)
        c, s_ = np.abs(np.cos(t)), np.abs(np.sin(t))
        bx, bz = c * subj.hx + s_ * subj.hz, s_ * subj.hx + c * subj.hz
        ou = np.clip(np.minimum(lu + bx, u[1]) - np.maximum(lu - bx, u[0]), 0.0, None)
        ov = np.clip(np.minimum(lv + bz, v[1]) - np.maximum(lv - bz, v[0]), 0.0, None)
        area = np.where(aligned, area, ou * ov * total / np.maximum(4.0 * bx * bz, 1e-12))
    elif not aligned.all():
        # turned boxes: exact from the bounding box where it lies wholly inside or outside the region,
        # clipped where it straddles the region's edge
        t = np.radians(subj.yaw - ref.yaw)
        c, s_ = np.abs(np.cos(t)), np.abs(np.sin(t))
        bx, bz = c * subj.hx + s_ * subj.hz, s_ * subj.hx + c * subj.hz
        u0, u1, v0, v1 = (np.broadcast_to(np.asarray(q, dtype=float), area.shape) for q in (*u, *v))
        outside = (lu + bx <= u0) | (lu - bx >= u1) | (lv + bz <= v0) | (lv - bz >= v1)
        inside = (lu - bx >= u0) & (lu + bx <= u1) & (lv - bz >= v0) & (lv + bz <= v1)
        area = np.where(
            aligned, area, np.where(outside, 0.0, np.where(inside, np.broadcast_to(total, area.shape), area))
        )
        cut = ~aligned & ~outside & ~inside
        if cut.any():
            sb, rb = _broadcast(subj, ref)
            cu, cv = corners_in(_take(sb, cut), _take(rb, cut))
            area = np.array(area, dtype=float)
            area[cut] = clipped_area(cu, cv, u0[cut], u1[cut], v0[cut], v1[cut])
    with np.errstate(invalid="ignore", divide="ignore"):
        share = np.where(total > 1e-12, area / np.where(total > 1e-12, total, 1.0), 0.0)
    if y is not None and not subj.flat and not ref.flat:
        assert subj.cy is not None and subj.hy is not None
        share = share * _interval_share(subj.cy - subj.hy, subj.cy + subj.hy, np.asarray(y[0]), np.asarray(y[1]))
    return np.clip(share, 0.0, 1.0)


def side_share(
    subj: Boxes, ref: Boxes, side: Side | str, margin: float, no_contain: bool = True, exact: bool = True
) -> Array:
    """Share of ``subj`` at ``side`` of ``ref`` (SceneEval ``at_side``): beyond that face (``no_contain``;
    else beyond the centre plane), and within ``1 + margin`` times ``ref``'s half size along the other
    two axes (``margin < 0``: no such limit)."""
    axis, sign = side_axis(side)
    inf = np.inf
    half = {0: ref.hx, 2: ref.hz}
    lim = (lambda h: (-h * (1.0 + margin), h * (1.0 + margin))) if margin >= 0 else (lambda h: (-inf, inf))
    u, v = lim(ref.hx), lim(ref.hz)
    ybounds: tuple | None = None
    if not ref.flat:
        assert ref.cy is not None and ref.hy is not None
        ly = lim(ref.hy)
        ybounds = (ref.cy + ly[0], ref.cy + ly[1])
    if axis in (0, 2):
        face = half[axis] if no_contain else 0.0 * half[axis]
        band = (face - EPSILON, inf) if sign > 0 else (-inf, -face + EPSILON)
        if axis == 0:
            u = band
        else:
            v = band
        return region_share(subj, ref, u, v, ybounds, exact)
    if ref.flat or subj.flat:
        raise ValueError(f"side {side} needs heights")
    assert ref.cy is not None and ref.hy is not None
    face_y = ref.hy if no_contain else 0.0 * ref.hy
    ybounds = (ref.cy + face_y - EPSILON, inf) if sign > 0 else (-inf, ref.cy - face_y + EPSILON)
    return region_share(subj, ref, u, v, ybounds, exact)


def inside_share(subj: Boxes, ref: Boxes, exact: bool = True) -> Array:
    """Share of ``subj``'s volume inside ``ref``'s box (SceneEval ``overlaps``)."""
    e = EPSILON
    y = None if ref.flat else (ref.bottom - e, ref.top + e)
    return region_share(subj, ref, (-ref.hx - e, ref.hx + e), (-ref.hz - e, ref.hz + e), y, exact)


def _point_segment(px: Array, pz: Array, ax: Array, az: Array, bx: Array, bz: Array) -> Array:
    dx, dz = bx - ax, bz - az
    ll = dx * dx + dz * dz
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.clip(((px - ax) * dx + (pz - az) * dz) / np.where(ll > 0, ll, 1.0), 0.0, 1.0)
    return np.hypot(px - (ax + t * dx), pz - (az + t * dz))


def _separated(a: Boxes, b: Boxes) -> Array:
    """True where the two footprints do not overlap (separating-axis test on the four edge normals)."""
    sep = np.zeros(np.broadcast_shapes(a.cx.shape, b.cx.shape), dtype=bool)
    dx, dz = b.cx - a.cx, b.cz - a.cz
    for box in (a, b):
        t = np.radians(box.yaw)
        for nx, nz in ((np.cos(t), -np.sin(t)), (np.sin(t), np.cos(t))):
            ra = _radius(a, nx, nz)
            rb = _radius(b, nx, nz)
            sep |= np.abs(dx * nx + dz * nz) > ra + rb + 1e-12
    return sep


def _radius(box: Boxes, nx: Array, nz: Array) -> Array:
    t = np.radians(box.yaw)
    return box.hx * np.abs(np.cos(t) * nx - np.sin(t) * nz) + box.hz * np.abs(np.sin(t) * nx + np.cos(t) * nz)


def footprint_gap(a: Boxes, b: Boxes, exact: bool = True) -> Array:
    """Shortest distance (m) between two footprints, 0 where they overlap (exact for any yaws up to
    :data:`FAR_EXACT`)."""
    aligned, (lu, lv, ex, ez) = _aligned_local(a, b)
    fast = np.hypot(np.maximum(np.abs(lu) - ex - b.hx, 0.0), np.maximum(np.abs(lv) - ez - b.hz, 0.0))
    if aligned.all():
        return fast
    t = np.radians(a.yaw - b.yaw)
    c, s_ = np.abs(np.cos(t)), np.abs(np.sin(t))
    bound = np.hypot(
        np.maximum(np.abs(lu) - (c * a.hx + s_ * a.hz) - b.hx, 0.0),
        np.maximum(np.abs(lv) - (s_ * a.hx + c * a.hz) - b.hz, 0.0),
    )
    # beyond FAR_EXACT the bounding-box gap (a lower bound) stands in: every distance score has settled there
    todo = ~aligned & (bound <= FAR_EXACT) & exact
    out = np.where(aligned, fast, bound)
    if not todo.any():
        return out
    out = np.array(out, dtype=float)
    sa, sb = _broadcast(a, b)
    out[todo] = _polygon_gap(_take(sa, todo), _take(sb, todo))
    return out


FAR_EXACT = 6.0
"""Footprint gaps (m) are exact up to here (every distance score has settled beyond it)."""


def _polygon_gap(a: Boxes, b: Boxes) -> Array:
    ax, az = a.corners_xz()
    bx, bz = b.corners_xz()
    ax, bx = np.broadcast_arrays(ax, bx)
    az, bz = np.broadcast_arrays(az, bz)
    best = np.full(ax.shape[:-1], np.inf)
    for (px, pz), (qx, qz) in (((ax, az), (bx, bz)), ((bx, bz), (ax, az))):
        qx2, qz2 = np.roll(qx, -1, axis=-1), np.roll(qz, -1, axis=-1)
        d = _point_segment(
            px[..., :, None], pz[..., :, None], qx[..., None, :], qz[..., None, :], qx2[..., None, :], qz2[..., None, :]
        )
        best = np.minimum(best, d.min(axis=(-2, -1)))
    return np.where(_separated(a, b), best, 0.0)


def vertical_gap(a: Boxes, b: Boxes) -> Array:
    if a.flat or b.flat:
        return np.zeros(np.broadcast_shapes(a.cx.shape, b.cx.shape))
    return np.maximum(0.0, np.maximum(a.bottom - b.top, b.bottom - a.top))


def box_gap(a: Boxes, b: Boxes, exact: bool = True) -> Array:
    """Shortest distance (m) between two boxes (prisms: footprint gap and height gap combine exactly)."""
    return np.hypot(footprint_gap(a, b, exact), vertical_gap(a, b))


def _inner_distance(inner: Boxes, outer: Boxes) -> Array:
    """For ``inner`` inside ``outer``: the least distance from a point of ``inner`` to ``outer``'s surface
    (attained at a corner, since the distance to a box's surface is concave inside it)."""
    cu, cv = corners_in(inner, outer)
    d = np.minimum(outer.hx[..., None] - np.abs(cu), outer.hz[..., None] - np.abs(cv)).min(axis=-1)
    if not inner.flat and not outer.flat:
        d = np.minimum(d, np.minimum(inner.bottom - outer.bottom, outer.top - inner.top))
    return np.maximum(d, 0.0)


def surface_distance(a: Boxes, b: Boxes, exact: bool = True) -> Array:
    """SceneEval's object distance: from the points of the smaller box to the surface of the other.

    Disjoint boxes: their gap; one box inside the other: how far the inner one stays from the
    outer one's faces; partly overlapping boxes: 0 (the surface passes through the smaller one).
    SceneEval measures to the other object's *mesh*; here both are boxes.
    """
    gap = box_gap(a, b, exact)
    touching = gap <= 0
    if not touching.any():
        return gap
    sa, sb = _broadcast(a, b)
    a, b = _take(sa, touching), _take(sb, touching)
    a_small = a.volume <= b.volume
    inside_ab = inside_share(a, b, exact) >= 1.0 - 1e-9
    inside_ba = inside_share(b, a, exact) >= 1.0 - 1e-9
    inner = np.where(
        a_small & inside_ab, _inner_distance(a, b), np.where(~a_small & inside_ba, _inner_distance(b, a), 0.0)
    )
    contained = (a_small & inside_ab) | (~a_small & inside_ba)
    out = np.array(gap, dtype=float)
    out[touching] = np.where(contained, inner, 0.0)
    return out


def centre_distance_xz(a: Boxes, b: Boxes) -> Array:
    return np.hypot(a.cx - b.cx, a.cz - b.cz)


def front_xz(b: Boxes) -> tuple[Array, Array]:
    """World XZ unit vector each box faces (its local +Z)."""
    t = np.radians(b.yaw)
    return np.sin(t), np.cos(t)


def _grid(n: int) -> Array:
    return (np.arange(n) + 0.5) / n * 2.0 - 1.0


def face_deviation(subj: Boxes, ref: Boxes, samples: int = 4) -> Array:
    """SceneEval's face_to geometry: rays from points inside ``subj`` along its front, first hit on ``ref``'s
    box; the angle (degrees) in the floor plane between the front and the direction from ``subj``'s centre
    to the mean hit point. ``inf`` where no ray hits.

    The points are a regular ``samples × samples`` grid of the footprint; rays are horizontal, so with
    heights they hit only where the two boxes' height ranges overlap (at all, however little).
    """
    g = _grid(samples)
    gu, gv = np.meshgrid(g, g, indexing="ij")
    gu, gv = gu.ravel(), gv.ravel()
    t = np.radians(subj.yaw)[..., None]
    c, s = np.cos(t), np.sin(t)
    lu, lv = subj.hx[..., None] * gu, subj.hz[..., None] * gv
    ox = subj.cx[..., None] + c * lu + s * lv
    oz = subj.cz[..., None] - s * lu + c * lv
    fx, fz = np.sin(t), np.cos(t)
    # the rays in the reference's frame
    tr = np.radians(ref.yaw)[..., None]
    cr, sr = np.cos(tr), np.sin(tr)
    pu = cr * (ox - ref.cx[..., None]) - sr * (oz - ref.cz[..., None])
    pv = sr * (ox - ref.cx[..., None]) + cr * (oz - ref.cz[..., None])
    du, dv = cr * fx - sr * fz, sr * fx + cr * fz
    t0 = np.zeros(np.broadcast_shapes(pu.shape, du.shape))
    t1 = np.full_like(t0, np.inf)
    ok = np.ones_like(t0, dtype=bool)
    for p, d, h in ((pu, du, ref.hx[..., None]), (pv, dv, ref.hz[..., None])):
        par = np.abs(d) < 1e-12
        ok &= ~(par & (np.abs(p) > h))
        with np.errstate(divide="ignore", invalid="ignore"):
            ta = np.where(par, -np.inf, (-h - p) / np.where(par, 1.0, d))
            tb = np.where(par, np.inf, (h - p) / np.where(par, 1.0, d))
        t0 = np.maximum(t0, np.minimum(ta, tb))
        t1 = np.minimum(t1, np.maximum(ta, tb))
    hit = ok & (t1 >= t0)
    inside = (np.abs(pu) <= ref.hx[..., None]) & (np.abs(pv) <= ref.hz[..., None])
    # from inside the reference box the first surface hit is the exit point
    th = np.where(inside, t1, t0)
    w = hit.astype(float)
    if not subj.flat and not ref.flat:
        # rays are horizontal: only the heights the two boxes share can hit, and every such height hits
        # where its ray does, so the mean hit point does not depend on how much they share
        shared = np.minimum(subj.top, ref.top) - np.maximum(subj.bottom, ref.bottom)
        w = w * (shared >= 0)[..., None]
    th = np.where(hit, th, 0.0)
    hx_, hz_ = ox + fx * th, oz + fz * th
    n = w.sum(axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        mx = np.where(n > 0, (w * hx_).sum(axis=-1) / np.where(n > 0, n, 1.0), 0.0)
        mz = np.where(n > 0, (w * hz_).sum(axis=-1) / np.where(n > 0, n, 1.0), 0.0)
    dx, dz = mx - subj.cx, mz - subj.cz
    norm = np.hypot(dx, dz)
    fx0, fz0 = fx[..., 0], fz[..., 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        cosang = np.clip((dx * fx0 + dz * fz0) / np.where(norm > 1e-12, norm, 1.0), -1.0, 1.0)
    dev = np.degrees(np.arccos(cosang))
    return np.where((n > 0) & (norm > 1e-12), dev, np.where(n > 0, 0.0, np.inf))

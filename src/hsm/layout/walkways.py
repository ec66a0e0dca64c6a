"""Walkways: a path of a given width from a door to every object that must be reachable.

The floor is rasterised (cells of ``res`` metres): the room minus solid furniture is free
floor. A walker is a disc of diameter ``width`` (0.8 m by default); its centre may stand on
a free cell whose distance to the nearest blocked cell (or the room's outline) is at least
half the width. Walker centres 8-connected to a door threshold (the door's clearance box)
are *reachable*. An :class:`AccessNeed` (one seat, bed, desk or appliance) is met when one of
its access points (just outside a functional side) lies within half a walker width of a
reachable centre: someone walking the path can stand there.

With :attr:`WalkwaySpec.every_door` (a room of a building, whose doors all lead somewhere) a centre is
reachable only when a walker gets to it from *every* door, so the doors' walkways join and each reaches
every need; :func:`door_needs` adds one need per door, so a door cut off from the others fails too.

Adding furniture only removes free floor, so a need that fails for a partial layout fails for
every completion: the DFS solver uses :meth:`WalkwayChecker.ok` to prune, exactly.
All lengths are metres in the floor's XZ frame.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import shapely
from scipy import ndimage
from shapely.geometry import MultiPolygon, Polygon

from .geometry import rect_half_aabb

Rect = tuple[float, float, float, float, float]
"""A rectangle ``(cx, cz, yaw, half width, half depth)`` (metres, degrees)."""

WALK_WIDTH = 0.8
"""Width (m) of the path kept free from the door to every functional side."""
RES = 0.05
"""Raster cell (m) of the walkway check."""
MAX_CELLS = 320
"""At most this many cells along a side of the raster (a coarser cell in large rooms)."""


@dataclass(frozen=True)
class AccessNeed:
    """One object that must be reachable: at least one of ``points`` (metres: in its motif's frame when
    attached to a :class:`~hsm.layout.types.LayoutItem`, in the floor frame in
    :attr:`WalkwaySpec.fixed`)."""

    label: str
    """Names the object in the report, e.g. ``"the bed's side"``."""
    points: tuple[tuple[float, float], ...]
    share: float = 0.0
    """Least share of ``points`` a walker must reach (0: any one of them). An object used from one side only
    (a stove, a shelf) asks for half its front: a corner of it is not enough to use it."""

    def least(self, n: int | None = None) -> int:
        """How many of its ``n`` points (default: all of them) must be reached."""
        n = len(self.points) if n is None else n
        return max(1, math.ceil(self.share * n - 1e-9))


@dataclass
class WalkwaySpec:
    """What the solver keeps walkable on a floor problem."""

    starts: list[Polygon]
    """Door thresholds (the clearance box inside each door): a path starts in any of them."""
    solid: list[Polygon] = field(default_factory=list)
    """Furniture already standing (blocks walking; door and window keep-clear zones do not)."""
    fixed: list[AccessNeed] = field(default_factory=list)
    """Needs of the furniture already standing, floor frame: a new motif may not cut them off."""
    width: float = WALK_WIDTH
    res: float = RES
    margin: float = 0.0
    """Extra clearance (m) the walker keeps from furniture, on each side (the solver keeps a little, so that
    the optimiser's nudges and the evaluator's rounding never close a path it kept)."""
    every_door: bool = False
    """Reachable means reachable from every door in :attr:`starts` (off: from any one of them). Doors whose
    threshold holds no walker even on the empty floor are left out; when the doors do not join even there, any
    door will do (nothing placed could help)."""


def local_to_world(points: np.ndarray, x: float, z: float, yaw: float) -> np.ndarray:
    """``(N, 2)`` item-frame points to the floor frame for an item at ``(x, z)`` turned by ``yaw`` degrees
    (the rotation of :func:`hsm.conventions.rotate_xz`)."""
    t = math.radians(yaw)
    c, s = math.cos(t), math.sin(t)
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    return np.stack([c * p[:, 0] + s * p[:, 1] + x, -s * p[:, 0] + c * p[:, 1] + z], axis=1)


@dataclass
class Reach:
    """Where a walker gets to in one layout: ``centres`` (reachable walker centres) and ``free`` floor cells."""

    centres: np.ndarray
    free: np.ndarray
    reach: float
    """How far (m) from a reachable centre a point still counts as reached."""
    res: float
    _touch: np.ndarray | None = None

    @property
    def touch(self) -> np.ndarray:
        """Free cells within :attr:`reach` of a reachable centre (one distance transform, computed on first use)."""
        if self._touch is None:
            self._touch = self.free & (ndimage.distance_transform_edt(~self.centres) * self.res <= self.reach + 1e-9)
        return self._touch


class WalkwayRaster:
    """The floor of one region as cells, with the static part (room, solid furniture, doors) precomputed.

    Furniture the solver places is added per query as rectangles: the cells whose centre lies within
    half a walker width of a rectangle can hold no walker centre, the cells whose centre lies inside it
    are not free floor (exact distances, no second distance transform).
    """

    def __init__(self, region: Polygon | MultiPolygon, spec: WalkwaySpec) -> None:
        self.spec = spec
        minx, minz, maxx, maxz = region.bounds
        self.res = max(spec.res, max(maxx - minx, maxz - minz) / MAX_CELLS)
        pad = 1
        self.origin = np.array([minx - pad * self.res, minz - pad * self.res])
        self.nx = int(math.ceil((maxx - minx) / self.res)) + 2 * pad
        self.nz = int(math.ceil((maxz - minz) / self.res)) + 2 * pad
        self._cx = self.origin[0] + (np.arange(self.nx) + 0.5) * self.res
        self._cz = self.origin[1] + (np.arange(self.nz) + 0.5) * self.res
        X, Z = np.meshgrid(self._cx, self._cz, indexing="ij")
        floor = shapely.contains_xy(region, X, Z)
        for poly in spec.solid:
            floor &= ~self.fill(poly)
        self.floor = floor
        self.half = spec.width / 2
        # a blocked cell's centre is at most half a cell from what blocks it
        clear = ndimage.distance_transform_edt(floor) * self.res
        self.keep = self.half + spec.margin
        """How far (m) a walker centre stays from furniture."""
        self.valid = floor & (clear >= self.keep + self.res / 2 - 1e-9)
        start = np.zeros_like(floor)
        each = []
        for poly in spec.starts:
            cells = shapely.contains_xy(poly, X, Z) & self.valid
            start |= cells
            if cells.any():
                each.append(cells)
        self.start = start & self.valid
        self.each: list[np.ndarray] = each if spec.every_door and len(each) > 1 else []
        """Per door, its threshold's walker cells, when every door must reach (else empty: any door will do)."""
        if self.each and not self._reach(self.valid, self.floor).centres.any():
            self.each = []
        r = int(math.ceil((self.half + self.res) / self.res))
        di, dj = np.meshgrid(np.arange(-r, r + 1), np.arange(-r, r + 1), indexing="ij")
        disc = (di * self.res) ** 2 + (dj * self.res) ** 2 <= (self.half + self.res) ** 2 + 1e-12
        self._disc = (di[disc], dj[disc])

    def fill(self, poly: Polygon) -> np.ndarray:
        """Cells a polygon touches (it is grown by half a cell, so a cell it only grazes counts)."""
        out = np.zeros((self.nx, self.nz), dtype=bool)
        g = poly.buffer(self.res / 2, join_style="mitre")
        x0, z0, x1, z1 = g.bounds
        i0, i1 = np.searchsorted(self._cx, [x0, x1])
        j0, j1 = np.searchsorted(self._cz, [z0, z1])
        if i1 <= i0 or j1 <= j0:
            return out
        X, Z = np.meshgrid(self._cx[i0:i1], self._cz[j0:j1], indexing="ij")
        out[i0:i1, j0:j1] = shapely.contains_xy(g, X, Z)
        return out

    def reach(self, rects: np.ndarray | None = None) -> Reach:
        """The walker's reach with rectangles ``(M, 5)`` = ``(cx, cz, yaw, hw, hd)`` standing on the static floor."""
        return self._reach(*self.cells(rects))

    def _reach(self, valid: np.ndarray, free: np.ndarray) -> Reach:
        """The walker's reach over the walker-centre cells ``valid`` (and the free floor ``free``) from the doors."""
        labels, n = ndimage.label(valid, structure=np.ones((3, 3), dtype=int))
        reach = self.half + self.res
        if n == 0:
            return Reach(np.zeros_like(valid), free, reach, self.res)
        lut = np.zeros(n + 1, dtype=bool)
        if self.each:  # the components every door's threshold touches
            lut[:] = True
            for cells in self.each:
                one = np.zeros(n + 1, dtype=bool)
                one[labels[cells & valid]] = True
                lut &= one
        else:
            lut[labels[self.start & valid]] = True
        lut[0] = False
        return Reach(lut[labels], free, reach, self.res)

    def cells(self, rects: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(valid, free)`` with rectangles ``(M, 5)`` standing: the cells that can hold a walker centre, and
        the free floor cells."""
        valid, free = self.valid, self.floor
        if rects is not None and len(rects):
            valid, free = valid.copy(), free.copy()
            for cx, cz, yaw, hw, hd in rects:
                ex, ez = rect_half_aabb(np.array([yaw]), np.array([hw]), np.array([hd]))
                m = self.keep
                i0, i1 = np.searchsorted(self._cx, [cx - ex[0] - m, cx + ex[0] + m])
                j0, j1 = np.searchsorted(self._cz, [cz - ez[0] - m, cz + ez[0] + m])
                if i1 <= i0 or j1 <= j0:
                    continue
                t = math.radians(yaw)
                c, s = math.cos(t), math.sin(t)
                dx, dz = self._cx[i0:i1, None] - cx, self._cz[None, j0:j1] - cz
                lx, lz = c * dx - s * dz, s * dx + c * dz
                gx, gz = np.maximum(np.abs(lx) - hw, 0.0), np.maximum(np.abs(lz) - hd, 0.0)
                d2 = gx * gx + gz * gz
                valid[i0:i1, j0:j1] &= d2 >= (self.keep - 1e-9) ** 2
                free[i0:i1, j0:j1] &= (np.abs(lx) >= hw - 1e-9) | (np.abs(lz) >= hd - 1e-9)
        return valid, free

    def met_any(self, reach: Reach, points: np.ndarray) -> np.ndarray:
        """For points ``(..., P, 2)``: does one of each row's ``P`` points lie on free floor within half a walker
        width (plus a cell) of a reachable walker centre? Shape ``(...)``."""
        pts = np.asarray(points, dtype=float)
        if pts.shape[-2] == 0:
            return np.zeros(pts.shape[:-2], dtype=bool)
        return np.asarray(self.met_points(reach, pts).any(axis=-1))

    def met_points(self, reach: Reach, points: np.ndarray) -> np.ndarray:
        """Per point ``(..., 2)``: on free floor within half a walker width (plus a cell) of a reachable centre."""
        pts = np.asarray(points, dtype=float)
        i = np.floor((pts[..., 0] - self.origin[0]) / self.res).astype(int)
        j = np.floor((pts[..., 1] - self.origin[1]) / self.res).astype(int)
        inside = (i >= 0) & (i < self.nx) & (j >= 0) & (j < self.nz)
        i, j = np.clip(i, 0, self.nx - 1), np.clip(j, 0, self.nz - 1)
        if pts[..., 0].size > 64:  # many points: one distance transform beats a disc of lookups per point
            return inside & reach.touch[i, j]
        ok = inside & reach.free[i, j]
        if ok.any():
            ii = np.clip(i[ok][:, None] + self._disc[0][None, :], 0, self.nx - 1)
            jj = np.clip(j[ok][:, None] + self._disc[1][None, :], 0, self.nz - 1)
            ok[ok] = reach.centres[ii, jj].any(axis=1)
        return ok

    def met(self, reach: Reach, points: np.ndarray) -> bool:
        return bool(self.met_any(reach, np.asarray(points, dtype=float).reshape(-1, 2)))

    def need_met(self, reach: Reach, need: AccessNeed) -> bool:
        """Whether the walker reaches at least :meth:`AccessNeed.least` of the need's points (floor frame)."""
        pts = np.asarray(need.points, dtype=float).reshape(-1, 2)
        if not len(pts):
            return False
        return int(self.met_points(reach, pts).sum()) >= need.least()


class WalkwayChecker:
    """The walkway test of partial layouts for the DFS solver.

    ``items`` are, per solver item index, ``(solid parts, ignore_collision, needs, back)``: the parts
    (rectangles ``(cx, cz, yaw, hw, hd)``) that block walking and the needs' points, both in the item's
    frame; ``back`` is the item's half depth when it stands with its back against a wall, else ``None``.
    Needs no placement can meet are left out of the test: those of fixed furniture that no path reaches
    with nothing placed, and those of an item that no path reaches even with the item alone in open floor
    (before its wall, if it has one): its own members close them off (:attr:`inside`).
    """

    def __init__(
        self,
        region: Polygon | MultiPolygon,
        spec: WalkwaySpec,
        items: Sequence[tuple[tuple[Rect, ...], bool, tuple[AccessNeed, ...], float | None]],
    ) -> None:
        self.raster = WalkwayRaster(region, spec)
        self.items = list(items)
        base = self.raster.reach()
        # a need counts the points a walker can reach at best: of furniture already standing, those reached
        # with nothing new placed (a new motif may not make it worse); of an item, those reached with the
        # item alone in open floor
        self.fixed = [t for n in spec.fixed if (t := _reachable_part(self.raster, base, n)) is not None]
        self._fixed_pts = [np.asarray(n.points, dtype=float).reshape(-1, 2) for n in self.fixed]
        self._parts = [np.asarray(it[0], dtype=float).reshape(-1, 5) for it in self.items]
        self.inside: dict[int, list[str]] = {}
        """Item index -> labels of its needs that its own members close off."""
        for k, (parts, ignore, needs, back) in enumerate(self.items):
            if not needs:
                continue
            kept, shut = _alone(self._parts[k], needs, spec, back)
            if shut:
                self.inside[k] = [n.label for n in shut]
            self.items[k] = (parts, ignore, tuple(kept), back)
        self._pts = [[np.asarray(n.points, dtype=float).reshape(-1, 2) for n in it[2]] for it in self.items]
        self.checks = 0

    def field(self, placed: Sequence[tuple[int, float, float, float]]) -> Reach:
        """The walker's reach in the layout ``placed`` (``(index, x, z, yaw)``)."""
        rects = []
        for k, x, z, y in placed:
            if self.items[k][1]:
                continue
            p = self._parts[k]
            centre = local_to_world(p[:, :2], x, z, y)
            rects.append(np.column_stack([centre, p[:, 2] + y, p[:, 3], p[:, 4]]))
        return self.raster.reach(np.concatenate(rects) if rects else None)

    def failures(self, placed: Sequence[tuple[int, float, float, float]]) -> list[tuple[int, str]]:
        """``(item index, or -1 for furniture already standing, label)`` of every need the layout ``placed``
        (``(index, x, z, yaw)``) cuts off."""
        self.checks += 1
        reach = self.field(placed)
        who: list[tuple[int, str]] = [(-1, n.label) for n in self.fixed]
        pts = list(self._fixed_pts)
        least = [n.least() for n in self.fixed]
        for k, x, z, y in placed:
            for need, p in zip(self.items[k][2], self._pts[k], strict=True):
                who.append((k, need.label))
                pts.append(local_to_world(p, x, z, y))
                least.append(need.least())
        if not who:
            return []
        sizes = np.array([len(p) for p in pts])
        hit = self.raster.met_points(reach, np.concatenate(pts)) if sizes.sum() else np.zeros(0, dtype=bool)
        met = np.zeros(len(pts), dtype=bool)
        nz = sizes > 0
        if nz.any():
            starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])[nz]
            met[nz] = np.add.reduceat(hit.astype(np.int64), starts) >= np.asarray(least)[nz]
        return [w for w, m in zip(who, met, strict=True) if not m]

    def ok(self, placed: Sequence[tuple[int, float, float, float]]) -> bool:
        return not self.failures(placed)

    def own_needs_met(self, reach: Reach, k: int, x: np.ndarray, z: np.ndarray, yaw: np.ndarray) -> np.ndarray:
        """For poses of item ``k``: every need of its own has a point the walkway ``reach`` (computed without
        the item) gets to. Necessary for :meth:`ok` (the item itself only takes floor away), and vectorised:
        the solver drops the poses that fail it before ranking."""
        ok = np.ones(len(x), dtype=bool)
        t = np.radians(yaw)[:, None]
        c, s = np.cos(t), np.sin(t)
        for p in self._pts[k]:
            wx = c * p[None, :, 0] + s * p[None, :, 1] + x[:, None]
            wz = -s * p[None, :, 0] + c * p[None, :, 1] + z[:, None]
            ok &= self.raster.met_any(reach, np.stack([wx, wz], axis=-1))
        return ok


def _reachable_part(raster: WalkwayRaster, reach: Reach, need: AccessNeed) -> AccessNeed | None:
    """The need with only its points that ``reach`` gets to (``None`` when it gets to none)."""
    pts = np.asarray(need.points, dtype=float).reshape(-1, 2)
    hit = raster.met_points(reach, pts) if len(pts) else np.zeros(0, dtype=bool)
    if not hit.any():
        return None
    return AccessNeed(need.label, tuple((float(a), float(b)) for a, b in pts[hit]), need.share)


def _alone(
    parts: np.ndarray, needs: Sequence[AccessNeed], spec: WalkwaySpec, back: float | None = None
) -> tuple[list[AccessNeed], list[AccessNeed]]:
    """``(kept, shut)``: each need cut to the points a walkway reaches with the item alone in open floor (with
    a wall at its back, when ``back`` is its half depth), entered from all around; the needs it reaches none
    of are ``shut``."""
    reach, raster = _alone_reach(parts, spec, back)
    kept: list[AccessNeed] = []
    shut: list[AccessNeed] = []
    for n in needs:
        t = _reachable_part(raster, reach, n)
        (kept if t is not None else shut).append(t if t is not None else n)
    return kept, shut


def _alone_reach(parts: np.ndarray, spec: WalkwaySpec, back: float | None) -> tuple[Reach, WalkwayRaster]:
    """The walker's reach round the item alone in open floor, and the raster it is on (item frame)."""
    ext = np.abs(parts[:, :2]).max() + np.hypot(parts[:, 3], parts[:, 4]).max()
    r = ext + spec.width + 1.0
    z0 = -r if back is None else -back - 0.01
    region = Polygon([(-r, z0), (r, z0), (r, r), (-r, r)])
    ring = region.difference(
        Polygon([(-ext - 0.5, -ext - 0.5), (ext + 0.5, -ext - 0.5), (ext + 0.5, ext + 0.5), (-ext - 0.5, ext + 0.5)])
    )
    raster = WalkwayRaster(region, WalkwaySpec(starts=[ring], width=spec.width, res=spec.res, margin=spec.margin))
    return raster.reach(parts), raster


def door_needs(starts: Sequence[Polygon]) -> list[AccessNeed]:
    """One need per door threshold (its centre, floor frame), for :attr:`WalkwaySpec.every_door`: with several
    doors, each must join the walkway of the others."""
    if len(starts) < 2:
        return []
    out = []
    for k, poly in enumerate(starts):
        c = poly.centroid
        out.append(AccessNeed(f"door {k}", ((round(float(c.x), 4), round(float(c.y), 4)),)))
    return out


OPEN_WIDTH = 0.2
"""Width (m) of the walker for :func:`open_share` (SceneEval's navigability robot)."""


def open_raster(region: Polygon | MultiPolygon, spec: WalkwaySpec) -> WalkwayRaster:
    """The floor of ``region`` for a :data:`OPEN_WIDTH` walker from the doors of ``spec``, its ``solid``
    standing (for :func:`open_share`; built once, queried per layout)."""
    return WalkwayRaster(region, WalkwaySpec(starts=spec.starts, solid=spec.solid, width=OPEN_WIDTH, res=spec.res))


def open_share(raster: WalkwayRaster, rects: np.ndarray | None = None) -> float:
    """Share of the walker-centre cells of :func:`open_raster`'s ``raster`` its walker reaches from the doors,
    with the rectangles ``rects`` ``(M, 5)`` = ``(cx, cz, yaw, hw, hd)`` standing: below 1 when furniture
    closes off a pocket of floor."""
    valid, free = raster.cells(rects)
    total = int(valid.sum())
    return float(raster._reach(valid, free).centres.sum() / total) if total else 1.0


def unmet(
    region: Polygon | MultiPolygon, spec: WalkwaySpec, needs: Sequence[AccessNeed], footprints: Sequence[Polygon] = ()
) -> list[str]:
    """Labels of the needs (floor frame) no path of ``spec.width`` reaches, with ``footprints`` standing
    besides ``spec.solid``."""
    r = WalkwayRaster(
        region, WalkwaySpec(starts=spec.starts, solid=[*spec.solid, *footprints], width=spec.width, res=spec.res)
    )
    reach = r.reach()
    return [n.label for n in needs if not r.need_met(reach, n)]


__all__ = [
    "AccessNeed",
    "MAX_CELLS",
    "RES",
    "WALK_WIDTH",
    "Reach",
    "WalkwayChecker",
    "WalkwayRaster",
    "WalkwaySpec",
    "door_needs",
    "local_to_world",
    "open_raster",
    "open_share",
    "unmet",
]

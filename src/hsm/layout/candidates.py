"""Candidate placements of one motif at one DFS level, all grid cells × orientations at once.

Containment in the free region comes from a summed-area table (:class:`~hsm.layout.geometry.FreeSpace`),
precomputed once per motif size; collisions with placed motifs are Minkowski box fills on the
candidate grid (exact for axis-aligned yaws) or vectorised rectangle overlap tests; scores are the
paper's σ plus soft relations. :meth:`CandidateGenerator.candidates` returns the verified top ``k``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .geometry import FreeSpace, is_axis_yaw, rect_half_aabb, rects_overlap_any
from ..relations import Rel
from .relations import relation_score
from .types import LayoutItem, LayoutProblem, SolverConfig, WallSpec

AXIS_YAWS = (0.0, 90.0, 180.0, -90.0)
ALIGNING = frozenset({Rel.CENTER_ALIGNED})
"""Relations whose optimum lies on a line through the other motif's centre, off the grid (extra candidates
there); the band-shaped ones (in front of, side of, ...) are met on the grid itself."""



@dataclass
class Cands:
    """Candidate poses of one motif at one level (arrays of equal length)."""

    x: np.ndarray
    z: np.ndarray
    yaw: np.ndarray
    wall: np.ndarray
    """Wall index for wall-aligned candidates, -1 otherwise."""
    _half: tuple | None = None

    def __len__(self) -> int:
        return int(self.x.shape[0])

    @staticmethod
    def concat(parts: list[Cands]) -> Cands:
        parts = [p for p in parts if len(p)]
        if not parts:
            e = np.zeros(0)
            return Cands(e, e, e, np.zeros(0, dtype=int))
        return Cands(*(np.concatenate([getattr(p, f) for p in parts]) for f in ("x", "z", "yaw", "wall")))

    def take(self, idx: np.ndarray) -> Cands:
        out = Cands(self.x[idx], self.z[idx], self.yaw[idx], self.wall[idx])
        if self._half is not None:
            out._half = tuple(h[idx] for h in self._half)
        return out

    def half(self, rec: Item) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World-box half extents and axis flags of the candidates (computed once)."""
        if self._half is None:
            ex, ez = rect_half_aabb(self.yaw, rec.hw, rec.hd)
            self._half = (ex, ez, is_axis_yaw(self.yaw))
        return self._half


@dataclass
class Item:
    item: LayoutItem
    hw: float
    hd: float
    yaws: tuple[float, ...]
    p0: tuple[float, float]
    grid_stack: np.ndarray | None = None
    """``(n_yaws, nx, nz)`` masks of grid points whose footprint lies in the free region (lazy)."""
    wall_static: Cands | None = None
    wall_mode: bool = False
    relaxed: bool = False
    wall_other: Cands | None = None
    """Back-against-wall poses along the walls other than the item's ``wall_id`` (lazy): tried when none on that
    wall is free, before the item leaves the walls."""


@dataclass
class Placed:
    idx: int
    x: float
    z: float
    yaw: float
    wall: int
    score: float


class CandidateGenerator:
    """Candidate generation and scoring for one :class:`LayoutProblem` (used by :func:`~hsm.layout.dfs.solve_layout`)."""

    def __init__(self, problem: LayoutProblem, config: SolverConfig) -> None:
        self.p, self.cfg = problem, config
        self.step = config.grid_for(problem.kind)
        res = self.step / 2.0
        minx, minz, maxx, maxz = problem.region.bounds
        res = max(res, max(maxx - minx, maxz - minz) / 600.0)   # cap the raster at ~600 cells a side
        self.space = FreeSpace(problem.region, problem.obstacles, res)
        tall = bool(problem.tall_obstacles) and any(it.tall_parts for it in problem.items)
        self.space_tall = FreeSpace(problem.region, [*problem.obstacles, *problem.tall_obstacles], res) if tall else None
        """The free space of tall members: also clear of the windows' fronts."""
        self._tall_boxes = (np.array([o.bounds for o in problem.tall_obstacles], dtype=float).reshape(-1, 4)
                            if tall else np.zeros((0, 4)))
        """World boxes ``(minx, minz, maxx, maxz)`` of the zones tall members keep out of."""
        self.xs = np.arange(minx, maxx + 1e-9, self.step)
        self.zs = np.arange(minz, maxz + 1e-9, self.step)
        c = problem.region.centroid
        if not problem.region.contains(c):
            c = problem.region.representative_point()
        self.centroid = (float(c.x), float(c.y))
        self.rng = np.random.default_rng(config.seed)
        self.pack = False
        self._block_arrays: tuple | None = None
        self.items: list[Item] = []
        self.unplaced: dict[str, str] = {}
        self.rel_by_item: dict[int, list[tuple[int, int, Rel, float, tuple[float, float, float] | None]]] = {}
        self._XZ = np.meshgrid(self.xs, self.zs, indexing="ij")
        self._static_cache: dict[tuple[float, float], np.ndarray] = {}
        self._flush_cache: dict[tuple, Cands] = {}
        self._seg_samples = self._sample_segments()
        self._facing = {w.index: w.facing_yaw for w in problem.walls}
        nw = max((w.index for w in problem.walls), default=-1) + 1
        self._wall_start, self._wall_dir = np.zeros((nw, 2)), np.zeros((nw, 2))
        self._wall_in, self._wall_yaw = np.zeros((nw, 2)), np.zeros(nw)
        self._wall_len: dict[int, float] = {}
        for w in problem.walls:
            a, b = np.asarray(w.start, dtype=float), np.asarray(w.end, dtype=float)
            self._wall_len[w.index] = float(np.hypot(*(b - a)))
            self._wall_start[w.index], self._wall_dir[w.index] = a, (b - a) / self._wall_len[w.index]
            self._wall_in[w.index], self._wall_yaw[w.index] = w.inward, w.facing_yaw
        self._prepare()

    # --- setup --------------------------------------------------------------------
    def _prepare(self) -> None:
        base = self.p.orientations if self.p.orientations is not None else AXIS_YAWS
        for it in self.p.items:
            yaws = list(base)
            if it.initial_yaw is not None and not any(abs(wrap_yaw(it.initial_yaw - y)) < 1e-6 for y in yaws):
                yaws.insert(0, float(it.initial_yaw))
            p0 = it.initial if it.initial is not None else self.centroid
            rec = Item(it, it.width / 2, it.depth / 2, tuple(yaws), (float(p0[0]), float(p0[1])))
            if it.against_wall:
                rec.wall_static = self._wall_candidates(rec)
                if it.corner:
                    corner = self._in_corners(rec.wall_static, rec)
                    rec.wall_static = corner if len(corner) else rec.wall_static
                rec.wall_mode = len(rec.wall_static) > 0
                rec.relaxed = not rec.wall_mode
            self.items.append(rec)
        index = {it.item.id: k for k, it in enumerate(self.items)}
        for r in self.p.relations:
            s, t = index[r.subject], index[r.target]
            self.rel_by_item.setdefault(s, []).append((s, t, r.kind, r.weight, r.distance_range))
            self.rel_by_item.setdefault(t, []).append((s, t, r.kind, r.weight, r.distance_range))

    def _grid_stack(self, rec: Item) -> np.ndarray:
        """Static masks of ``rec`` (computed on first use), stacked ``(n_yaws, nx, nz)``."""
        if rec.grid_stack is None:
            rec.grid_stack = np.stack([self._with_tall(self._grid_static(rec, y), rec, y) for y in rec.yaws])
        return rec.grid_stack

    def _with_tall(self, mask: np.ndarray, rec: Item, yaw: float) -> np.ndarray:
        """``mask`` (grid points) less the points where a tall member of ``rec`` would stand in front of a window."""
        if self.space_tall is None or not rec.item.tall_parts or not mask.any():
            return mask
        X, Z = self._XZ
        ii, jj = np.nonzero(mask)
        out = np.zeros_like(mask)
        out[ii, jj] = self._tall_ok(X[ii, jj], Z[ii, jj], np.full(ii.shape, float(yaw)), rec)
        return out

    def _tall_ok(self, x: np.ndarray, z: np.ndarray, yaw: np.ndarray, rec: Item) -> np.ndarray:
        """Poses whose tall members (:attr:`LayoutItem.tall_parts`) all stay out of the tall-free zones.

        Every caller also requires the whole motif in :attr:`space`, so a member whose box keeps clear of every
        zone's box passes without the exact test (most poses: the zones are the strips before the windows)."""
        ok = np.ones(len(x), dtype=bool)
        if self.space_tall is None or not rec.item.tall_parts or not len(x):
            return ok
        t = np.radians(yaw)
        c, s = np.cos(t), np.sin(t)
        zb = self._tall_boxes
        yaw = np.broadcast_to(np.asarray(yaw, dtype=float), np.shape(x))
        for (px, pz, pyaw, phw, phd) in rec.item.tall_parts:
            wx, wz = c * px + s * pz + x, -s * px + c * pz + z
            ex, ez = rect_half_aabb(yaw + pyaw, np.full(len(x), phw), np.full(len(x), phd))
            near = ((wx - ex)[:, None] < zb[None, :, 2] + 1e-6) & ((wx + ex)[:, None] > zb[None, :, 0] - 1e-6)
            near &= ((wz - ez)[:, None] < zb[None, :, 3] + 1e-6) & ((wz + ez)[:, None] > zb[None, :, 1] - 1e-6)
            idx = np.nonzero(near.any(axis=1) & ok)[0]
            if len(idx):
                ok[idx] = self.space_tall.contains(wx[idx], wz[idx], yaw[idx] + pyaw, phw, phd)
        return ok

    def _grid_static(self, rec: Item, yaw: float) -> np.ndarray:
        X, Z = self._XZ
        if is_axis_yaw(np.array([yaw]))[0]:
            ex, ez = half_aabb(yaw, rec.hw, rec.hd)
            key = (round(ex, 9), round(ez, 9))
            if key not in self._static_cache:
                self._static_cache[key] = self.space.grid_free(self.xs, self.zs, ex, ez)
            return self._static_cache[key]
        flat = self.space.contains_exact(X.ravel(), Z.ravel(), yaw, rec.hw, rec.hd)
        return flat.reshape(X.shape)

    def _sample_segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Grid-step samples along every free-region boundary segment: start, direction, length, u (per sample)."""
        a_l, d_l, len_l, u_l = [], [], [], []
        for a, b in self.space.segments:
            length = float(np.hypot(*(b - a)))
            if length < 1e-9:
                continue
            us = np.arange(0.0, length + 1e-9, self.step)
            a_l.append(np.repeat(a[None], len(us), 0))
            d_l.append(np.repeat(((b - a) / length)[None], len(us), 0))
            len_l.append(np.full(len(us), length))
            u_l.append(us)
        if not a_l:
            z = np.zeros((0, 2))
            return z, z, np.zeros(0), np.zeros(0)
        return np.concatenate(a_l), np.concatenate(d_l), np.concatenate(len_l), np.concatenate(u_l)

    def _flush(self, rec: Item) -> Cands:
        """Statically valid poses flush against the free region's boundary segments (cached per size).

        Grid points rarely put a motif exactly against a wall or obstacle; these poses do, in
        every orientation, at grid steps along each segment.
        """
        key = (round(rec.hw, 9), round(rec.hd, 9), rec.yaws, rec.item.tall_parts if self.space_tall is not None else ())
        if key in self._flush_cache:
            return self._flush_cache[key]
        a, d, length, u = self._seg_samples
        n_l = np.stack([-d[:, 1], d[:, 0]], axis=1)
        parts = []
        for y in rec.yaws:
            t = math.radians(y)
            ax_x, ax_z = np.array([math.cos(t), -math.sin(t)]), np.array([math.sin(t), math.cos(t)])
            along = np.abs(rec.hw * _dot(d, ax_x)) + np.abs(rec.hd * _dot(d, ax_z))
            uu = np.clip(u, np.minimum(along, length / 2), np.maximum(length - along, length / 2))
            for n in (n_l, -n_l):
                off = np.abs(rec.hw * _dot(n, ax_x)) + np.abs(rec.hd * _dot(n, ax_z))
                px = a[:, 0] + d[:, 0] * uu + n[:, 0] * off
                pz = a[:, 1] + d[:, 1] * uu + n[:, 1] * off
                parts.append(Cands(px, pz, np.full(px.shape, y), np.full(px.shape, -1, dtype=int)))
        c = Cands.concat(parts)
        c = c.take(np.nonzero(self._static_ok(c, rec))[0]) if len(c) else c
        self._flush_cache[key] = c
        return c

    def _walls_for(self, rec: Item, others: bool = False) -> list[WallSpec]:
        """The walls the item may stand against: its ``wall_id`` (with ``others``, every other wall), or all."""
        if rec.item.wall_id is not None:
            return [w for w in self.p.walls if (w.index != rec.item.wall_id) == others]
        return list(self.p.walls)

    def _wall_candidates(self, rec: Item, extra_u: dict[int, list[float]] | None = None, others: bool = False
                         ) -> Cands:
        """Back-against-wall poses along each allowed wall (front into the region), statically valid."""
        idx, us = [], []
        for w in self._walls_for(rec, others):
            length = self._wall_len[w.index]
            if length < rec.item.width:
                continue
            if extra_u is None:
                u = np.arange(rec.hw, length - rec.hw + 1e-9, self.step)
            else:
                u = np.array([v for v in extra_u.get(w.index, []) if rec.hw - 1e-9 <= v <= length - rec.hw + 1e-9])
            if u.size:
                idx.append(np.full(u.shape, w.index, dtype=int))
                us.append(u)
        if not idx:
            return Cands.concat([])
        wi, u = np.concatenate(idx), np.concatenate(us)
        a, d, n = self._wall_start[wi], self._wall_dir[wi], self._wall_in[wi]
        off = rec.hd + self.cfg.wall_gap
        c = Cands(a[:, 0] + d[:, 0] * u + n[:, 0] * off, a[:, 1] + d[:, 1] * u + n[:, 1] * off,
                   self._wall_yaw[wi], wi)
        return c.take(np.nonzero(self._static_ok(c, rec))[0])

    def _in_corners(self, c: Cands, rec: Item) -> Cands:
        """The wall poses whose side is within ``corner_reach`` of an end of their wall."""
        if not len(c):
            return c
        a, d = self._wall_start[c.wall], self._wall_dir[c.wall]
        u = (c.x - a[:, 0]) * d[:, 0] + (c.z - a[:, 1]) * d[:, 1]
        length = np.array([self._wall_len[int(w)] for w in c.wall])
        reach = self.cfg.corner_reach + 1e-9
        return c.take(np.nonzero((u - rec.hw <= reach) | (length - u - rec.hw <= reach))[0])

    def _static_ok(self, c: Cands, rec: Item) -> np.ndarray:
        ok = np.zeros(len(c), dtype=bool)
        ex, ez, ax = c.half(rec)
        if ax.any():
            ok[ax] = self.space.aabb_free(c.x[ax] - ex[ax], c.z[ax] - ez[ax], c.x[ax] + ex[ax], c.z[ax] + ez[ax])
        if (~ax).any():
            ok[~ax] = self.space.contains_exact(c.x[~ax], c.z[~ax], c.yaw[~ax], rec.hw, rec.hd)
        if ok.any() and self.space_tall is not None and rec.item.tall_parts:
            idx = np.nonzero(ok)[0]
            ok[idx] = self._tall_ok(c.x[idx], c.z[idx], c.yaw[idx], rec)
        return ok

    # --- candidates at one level ------------------------------------------------------
    def _blockers(self, placed: list[Placed], rec: Item) -> list[Placed]:
        if rec.item.ignore_collision:
            return []
        return [q for q in placed if not self.items[q.idx].item.ignore_collision]

    def _grid_free(self, rec: Item, blockers: list[Placed]) -> Cands:
        """Grid poses clear of every placed motif: each blocker, grown by the candidate's half extents
        (Minkowski sum of world boxes), clears a box of grid indices per orientation."""
        mask = self._grid_stack(rec).copy()
        if blockers:
            b = np.array([(q.x, q.z, *half_aabb(q.yaw, self.items[q.idx].hw, self.items[q.idx].hd))
                          for q in blockers])                                  # (M, 4)
            a = np.array([half_aabb(y, rec.hw, rec.hd) for y in rec.yaws])      # (Y, 2)
            gx = b[None, :, 2] + a[:, None, 0]                                  # (Y, M)
            gz = b[None, :, 3] + a[:, None, 1]
            x0, z0, st = self.xs[0], self.zs[0], self.step
            # grid points strictly inside the open grown box (touching is allowed)
            i0 = np.floor((b[None, :, 0] - gx + 1e-6 - x0) / st + 1e-9).astype(int) + 1
            i1 = np.ceil((b[None, :, 0] + gx - 1e-6 - x0) / st - 1e-9).astype(int)
            j0 = np.floor((b[None, :, 1] - gz + 1e-6 - z0) / st + 1e-9).astype(int) + 1
            j1 = np.ceil((b[None, :, 1] + gz - 1e-6 - z0) / st - 1e-9).astype(int)
            i0, i1 = np.clip(i0, 0, len(self.xs)), np.clip(i1, 0, len(self.xs))
            j0, j1 = np.clip(j0, 0, len(self.zs)), np.clip(j1, 0, len(self.zs))
            for o, m in zip(*np.nonzero((i1 > i0) & (j1 > j0))):
                mask[o, i0[o, m]:i1[o, m], j0[o, m]:j1[o, m]] = False
        oo, ii, jj = np.nonzero(mask)
        return Cands(self.xs[ii], self.zs[jj], np.asarray(rec.yaws, dtype=float)[oo], np.full(ii.shape, -1, dtype=int))

    def _extra(self, rec: Item, k: int, placed: list[Placed], blockers: list[Placed]) -> Cands:
        """Poses off the grid: the initial pose and lines aligned with related motifs' centres."""
        parts = []
        related = [q for q in placed if any(q.idx in (s, t) and kind in ALIGNING
                                            for (s, t, kind, *_) in self.rel_by_item.get(k, []))]
        if rec.wall_mode:
            if related:
                extra_u: dict[int, list[float]] = {}
                for w in self._walls_for(rec):
                    a, d = self._wall_start[w.index], self._wall_dir[w.index]
                    extra_u[w.index] = [float((q.x - a[0]) * d[0] + (q.z - a[1]) * d[1]) for q in related]
                parts.append(self._wall_candidates(rec, extra_u))
        else:
            if rec.item.initial is not None:
                parts.append(Cands(np.array([rec.p0[0]] * len(rec.yaws)), np.array([rec.p0[1]] * len(rec.yaws)),
                                    np.array(rec.yaws), np.full(len(rec.yaws), -1, dtype=int)))
            for q in related:
                for y in rec.yaws:
                    n1, n2 = len(self.zs), len(self.xs)
                    parts.append(Cands(np.full(n1, q.x), self.zs.copy(), np.full(n1, y), np.full(n1, -1, dtype=int)))
                    parts.append(Cands(self.xs.copy(), np.full(n2, q.z), np.full(n2, y), np.full(n2, -1, dtype=int)))
            c = Cands.concat(parts)
            parts = [c.take(np.nonzero(self._static_ok(c, rec))[0])] if len(c) else []
        c = Cands.concat(parts)
        if len(c) and blockers:
            c = c.take(np.nonzero(~self._collides(c, rec, blockers))[0])
        return c

    def _collides(self, c: Cands, rec: Item, blockers: list[Placed]) -> np.ndarray:
        if not blockers or not len(c):
            return np.zeros(len(c), dtype=bool)
        cached = self._block_arrays
        if cached is None or cached[0] is not blockers:
            items = [self.items[q.idx] for q in blockers]
            b = (np.array([q.x for q in blockers]), np.array([q.z for q in blockers]),
                 np.array([q.yaw for q in blockers]), np.array([r.hw for r in items]),
                 np.array([r.hd for r in items]))
            ex, ez = rect_half_aabb(b[2], b[3], b[4])
            cached = (blockers, b, (ex, ez, is_axis_yaw(b[2])))
            self._block_arrays = cached
        n = len(c)
        a = (c.x, c.z, c.yaw, np.full(n, rec.hw), np.full(n, rec.hd))
        return rects_overlap_any(a, c.half(rec), cached[1], cached[2])

    def _score(self, c: Cands, rec: Item, k: int, placed: list[Placed], wall_aligned: bool) -> np.ndarray:
        cfg = self.cfg
        if self.pack:
            # bottom-left packing: used when the normal pass leaves motifs out
            minx, minz = self.xs[0], self.zs[0]
            s = -((c.z - minz) + 0.05 * (c.x - minx))
        else:
            d = np.hypot(c.x - rec.p0[0], c.z - rec.p0[1])
            alpha = cfg.alpha if rec.item.initial is not None else cfg.centroid_weight
            s = alpha * np.clip(1.0 - d / cfg.d_init, 0.0, None)
        if wall_aligned:
            s = s + cfg.beta * max(0.0, 1.0 - cfg.wall_gap / cfg.d_wall)
        if cfg.yaw_weight and rec.item.initial_yaw is not None:
            s = s + cfg.yaw_weight * (np.abs(np.mod(c.yaw - rec.item.initial_yaw + 180.0, 360.0) - 180.0) < 1e-6)
        s = s + self._relation_terms(c, rec, k, placed)
        return s

    def _relation_terms(self, c: Cands, rec: Item, k: int, placed: list[Placed]) -> np.ndarray:
        out = np.zeros(len(c))
        by_idx = {q.idx: q for q in placed}
        n = len(c)
        ex, ez, _ = c.half(rec)
        mine = (c.x, c.z, c.yaw, np.full(n, rec.hw), np.full(n, rec.hd), ex, ez)
        for (s, t, kind, w, rng) in self.rel_by_item.get(k, []):
            other = t if s == k else s
            q = by_idx.get(other)
            if q is None:
                continue
            qr = self.items[other]
            theirs = tuple(np.array([v]) for v in (q.x, q.z, q.yaw, qr.hw, qr.hd, *half_aabb(q.yaw, qr.hw, qr.hd)))
            sc = relation_score(kind, mine, theirs, rng) if s == k else relation_score(kind, theirs, mine, rng)
            out += self.cfg.relation_weight * w * np.broadcast_to(sc, out.shape)
        return out

    def candidates(self, k: int, placed: list[Placed], relax: bool, keep: Callable[[Cands], np.ndarray] | None = None,
                   limit: int | None = None) -> list[tuple[float, float, float, int, float]]:
        """Top verified candidates ``(x, z, yaw, wall, score)`` of item ``k``, best first: ``limit`` of them
        (default ``top_k``), only those ``keep`` accepts when given (a necessary test, before ranking)."""
        rec = self.items[k]
        blockers = self._blockers(placed, rec)
        wall_aligned = rec.wall_mode
        if rec.wall_mode:
            base = rec.wall_static
            if blockers and len(base):
                base = base.take(np.nonzero(~self._collides(base, rec, blockers))[0])
            c = Cands.concat([base, self._extra(rec, k, placed, blockers)])
            if not len(c) and rec.item.wall_id is not None:
                # the proposed wall is full: another wall before the middle of the room
                if rec.wall_other is None:
                    rec.wall_other = self._wall_candidates(rec, others=True)
                c = rec.wall_other
                if blockers and len(c):
                    c = c.take(np.nonzero(~self._collides(c, rec, blockers))[0])
            if not len(c) and relax and self.cfg.relax_wall_alignment:
                wall_aligned = False
                c = self._free_candidates(rec, k, placed, blockers, force=True)
        else:
            c = self._free_candidates(rec, k, placed, blockers)
        if keep is not None and len(c):
            c = c.take(np.nonzero(keep(c))[0])
        if not len(c):
            return []
        top_k = limit if limit is not None else self.cfg.top_k
        score = self._score(c, rec, k, placed, wall_aligned)
        # ties broken by a seeded permutation, then a stable sort: deterministic
        perm = self.rng.permutation(len(c)) if self.cfg.seed else np.arange(len(c))
        chunk = max(4 * top_k, 32)
        order, full = ranked(score, perm, 2 * chunk)
        out: list[tuple[float, float, float, int, float]] = []
        seen: set[tuple[int, int, int]] = set()
        pos = 0
        while len(out) < top_k and (pos < len(order) or not full):
            if pos >= len(order):
                order, full = ranked(score, perm, None)
                continue
            idx = order[pos:pos + chunk]
            pos += chunk
            sub = c.take(idx)
            ok = (self.space.contains(sub.x, sub.z, sub.yaw, rec.hw, rec.hd) & ~self._collides(sub, rec, blockers)
                  & self._tall_ok(sub.x, sub.z, sub.yaw, rec))
            for j in np.nonzero(ok)[0]:
                key = (round(sub.x[j] * 1000), round(sub.z[j] * 1000), round(wrap_yaw(sub.yaw[j]) * 10))
                if key in seen:
                    continue
                seen.add(key)
                out.append((float(sub.x[j]), float(sub.z[j]), float(sub.yaw[j]),
                            int(sub.wall[j]) if wall_aligned else -1, float(score[idx[j]])))
                if len(out) >= top_k:
                    break
        return out

    def _free_candidates(self, rec: Item, k: int, placed: list[Placed], blockers: list[Placed],
                         force: bool = False) -> Cands:
        saved = rec.wall_mode
        rec.wall_mode = False
        try:
            flush = self._flush(rec)
            if blockers and len(flush):
                flush = flush.take(np.nonzero(~self._collides(flush, rec, blockers))[0])
            return Cands.concat([self._grid_free(rec, blockers), flush, self._extra(rec, k, placed, blockers)])
        finally:
            rec.wall_mode = saved

    def statically_impossible(self, k: int) -> bool:
        rec = self.items[k]
        if rec.wall_mode:
            return False
        return not self._grid_stack(rec).any() and not len(self._flush(rec)) and rec.item.initial is None



def ranked(score: np.ndarray, perm: np.ndarray, m: int | None) -> tuple[np.ndarray, bool]:
    """Candidate indices by decreasing score (ties in ``perm`` order) and whether the list is complete.

    With ``m``, only the candidates scoring at least the ``m``-th best are ranked (a
    partition instead of a full sort); they are exactly the head of the full ranking.
    """
    s = score[perm]
    n = len(s)
    if m is not None and n > 4 * m:
        thr = np.partition(s, n - m)[n - m]
        top = np.nonzero(s >= thr)[0]
        if len(top) <= 4 * m:
            return perm[top[np.argsort(-s[top], kind="stable")]], False
    return perm[np.argsort(-s, kind="stable")], True


def half_aabb(yaw: float, hw: float, hd: float) -> tuple[float, float]:
    """Scalar :func:`rect_half_aabb`."""
    t = math.radians(yaw)
    c, s = abs(math.cos(t)), abs(math.sin(t))
    return c * hw + s * hd, s * hw + c * hd


def _dot(v: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Row-wise dot of ``(N, 2)`` with a 2-vector (no BLAS call: these arrays are small)."""
    return v[:, 0] * w[0] + v[:, 1] * w[1]


def wrap_yaw(y: float) -> float:
    return (float(y) + 180.0) % 360.0 - 180.0

"""Planar face clustering (paper Algorithm 1) and per-cluster plane fits.

Algorithm 1 seeds a cluster with the largest unclustered face ``f0`` and grows
it over shared edges: a neighbour ``f`` of an accepted face ``f'`` is queued if
``n_f · n_f' >= t_adj`` and accepted if ``n_f · n_f0 >= t_norm``. Rejected faces
are never expanded, so the cluster is exactly the set of unclustered faces
reachable from ``f0`` through ``t_adj`` edges whose every face passes the
``t_norm`` test; the traversal order (by area) does not change that set. We use
this to vectorise: components of the ``t_adj`` edge graph are found at once with
scipy, and a component whose faces all pass ``t_norm`` against its largest face
is one cluster. Only the other (curved) components run the seed loop.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import shapely
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from .config import RegionConfig

Orientation = Literal["up", "down", "vertical", "other"]
MAX_ROUNDS = 8
"""Vectorised seed rounds of Algorithm 1 on curved parts before the rest goes face by face ..."""
ROUND_SHARE = 0.25
"""... while a round clusters at least this share of the faces left (on one big smooth part a
round takes one cap of it, and the face-by-face loop is cheaper; many small parts go in one round)."""


def planar_clusters(
    normals: np.ndarray, areas: np.ndarray, adjacency: np.ndarray, t_norm: float, t_adj: float
) -> np.ndarray:
    """Cluster label per face (``(n,)`` int, labels ``0..k-1`` in seed order by area).

    ``normals`` ``(n, 3)`` unit face normals, ``areas`` ``(n,)`` m², ``adjacency``
    ``(m, 2)`` pairs of faces sharing an edge (``trimesh.Trimesh.face_adjacency``).
    """
    n = len(normals)
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    adjacency = np.asarray(adjacency, dtype=np.int64).reshape(-1, 2)
    a, b = np.take(normals, adjacency[:, 0], axis=0), np.take(normals, adjacency[:, 1], axis=0)
    edges = adjacency[np.einsum("ij,ij->i", a, b) >= t_adj]
    comp = _components(n, edges)
    seed_of_comp = _largest(np.arange(n), comp, areas, int(comp.max()) + 1)
    dots = np.einsum("ij,ij->i", normals, np.take(normals, np.take(seed_of_comp, comp), axis=0))
    bad = np.zeros(len(seed_of_comp), dtype=bool)
    bad[comp[dots < t_norm]] = True
    labels = np.where(bad[comp], -1, comp)
    if bad.any():
        _split_curved(labels, np.flatnonzero(bad[comp]), comp, normals, areas, edges, t_norm, comp.max() + 1)
    return _relabel_by_seed_area(labels, areas)


def _largest(faces: np.ndarray, group: np.ndarray, areas: np.ndarray, k: int) -> np.ndarray:
    """Per group ``0..k-1``, the face of ``faces`` (ascending; ``group`` and ``areas`` per face) with
    the largest area, ties to the lowest index: Algorithm 1's seed (the int64 maximum for a group
    without faces). Two unbuffered reductions instead of a sort."""
    best = np.full(k, -np.inf)
    np.maximum.at(best, group, areas)
    top = np.flatnonzero(areas == np.take(best, group))
    out = np.full(k, np.iinfo(np.int64).max, dtype=np.int64)
    np.minimum.at(out, np.take(group, top), np.take(faces, top))
    return out


def _components(n: int, edges: np.ndarray) -> np.ndarray:
    g = coo_matrix((np.ones(len(edges), dtype=np.int8), (edges[:, 0], edges[:, 1])), shape=(n, n))
    return connected_components(g, directed=False)[1]


def _split_curved(
    labels: np.ndarray,
    faces: np.ndarray,
    comp: np.ndarray,
    normals: np.ndarray,
    areas: np.ndarray,
    edges: np.ndarray,
    t_norm: float,
    next_label: int,
) -> None:
    """Run the seed loop of Algorithm 1 on the faces of non-planar components (in place).

    All such components advance together: each round seeds every component
    with its largest unclustered face and takes the faces reachable from it
    through faces that pass ``t_norm`` against that seed. ``faces`` (ascending)
    are those components' faces, ``comp`` the component of every face and
    ``edges`` the ``t_adj`` edges; the rounds run on the subgraph of ``faces``
    (local indices keep the faces' order, so ties break as on the whole mesh).
    """
    m = len(faces)
    local = np.full(len(labels), -1, dtype=np.int64)
    local[faces] = np.arange(m)
    le = np.take(local, edges)
    le = le[(le >= 0).all(axis=1)]  # a t_adj edge never leaves its component: both ends are local
    comp_l, nrm, area = np.take(comp, faces), np.take(normals, faces, axis=0), np.take(areas, faces)
    out = np.full(m, -1, dtype=np.int64)
    todo = np.ones(m, dtype=bool)
    pos = np.full(m, -1, dtype=np.int64)
    rounds, took_share = 0, 1.0
    while todo.any():
        rounds += 1
        if rounds > MAX_ROUNDS or took_share < ROUND_SHARE:
            # a long tail of seeds in a few big curved parts: finish face by face
            _seed_loop(out, todo, nrm, area, le, t_norm, next_label)
            break
        idx = np.flatnonzero(todo)
        seed_of = _largest(idx, comp_l[idx], area[idx], int(comp_l.max()) + 1)
        seeds = seed_of[seed_of < m]  # ascending by component
        ok = idx[np.einsum("ij,ij->i", nrm[idx], nrm[seed_of[comp_l[idx]]]) >= t_norm]  # seeds pass
        # the faces reachable from their seed through faces that pass: components of the graph on `ok`
        pos[ok] = np.arange(len(ok))
        pe = np.take(pos, le)
        pe = pe[(pe >= 0).all(axis=1)]
        reach = _components(len(ok), pe) if len(pe) else np.arange(len(ok))
        pos[ok] = -1
        seed_part = np.full(len(ok), -1, dtype=np.int64)
        seed_part[reach[np.searchsorted(ok, seeds)]] = seeds
        took = seed_part[reach]
        grab = took >= 0
        new = np.full(m, -1, dtype=np.int64)
        new[seeds] = next_label + np.arange(len(seeds))
        out[ok[grab]] = new[took[grab]]
        next_label += len(seeds)
        todo[ok[grab]] = False
        took_share = float(grab.sum()) / len(idx)
        le = le[todo[le[:, 0]] & todo[le[:, 1]]]
    labels[faces] = out


def _seed_loop(
    labels: np.ndarray,
    todo: np.ndarray,
    normals: np.ndarray,
    areas: np.ndarray,
    edges: np.ndarray,
    t_norm: float,
    next_label: int,
) -> None:
    """Algorithm 1's seed loop, one seed at a time, on the faces still ``todo`` (in place; on the
    subgraph of those faces, in local indices that keep their order)."""
    from scipy.sparse import csr_matrix

    idx = np.flatnonzero(todo)
    m = len(idx)
    local = np.full(len(labels), -1, dtype=np.int64)
    local[idx] = np.arange(m)
    e = np.take(local, edges)
    e = e[(e >= 0).all(axis=1)]
    g = csr_matrix(
        (np.ones(2 * len(e), dtype=np.int8), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])), shape=(m, m)
    )
    indptr, indices = g.indptr.tolist(), g.indices.tolist()
    free = [True] * m
    nrm = np.take(normals, idx, axis=0)
    nxs, nys, nzs = nrm[:, 0].tolist(), nrm[:, 1].tolist(), nrm[:, 2].tolist()  # 1D lists: far cheaper to make
    lab = [-1] * m
    for seed in np.lexsort((idx, -areas[idx])).tolist():
        if not free[seed]:
            continue
        sx, sy, sz = nxs[seed], nys[seed], nzs[seed]
        free[seed] = False
        lab[seed] = next_label
        stack = [seed]
        while stack:
            f = stack.pop()
            for h in indices[indptr[f] : indptr[f + 1]]:
                if free[h] and nxs[h] * sx + nys[h] * sy + nzs[h] * sz >= t_norm:
                    free[h] = False
                    lab[h] = next_label
                    stack.append(h)
        next_label += 1
    labels[idx] = lab


def _relabel_by_seed_area(labels: np.ndarray, areas: np.ndarray) -> np.ndarray:
    """Renumber labels ``0..k-1`` by decreasing cluster area (ties: lowest face index)."""
    present = np.bincount(labels) > 0  # as np.unique(labels, return_inverse=True), without the sort
    uniq = np.flatnonzero(present)
    inv = np.take(np.cumsum(present) - 1, labels)
    tot = np.bincount(inv, weights=areas, minlength=len(uniq))
    first_face = np.full(len(uniq), len(labels))
    np.minimum.at(first_face, inv, np.arange(len(labels)))
    rank = np.empty(len(uniq), dtype=np.int64)
    rank[np.lexsort((first_face, -tot))] = np.arange(len(uniq))
    return rank[inv]


ORIENTATIONS: tuple[Orientation, ...] = ("other", "up", "down", "vertical")


@dataclass
class Cluster:
    """One face cluster with its fitted plane (a view into a :class:`ClusterSet`).

    ``normal`` is the unit plane normal signed like the faces' mean normal;
    ``dims`` the fitted OBB sides sorted ascending (metres); ``y_range`` its
    vertical extent and ``height`` the area-weighted mean height of its face
    centroids (metres).
    """

    index: int
    faces: np.ndarray
    area: float
    normal: np.ndarray
    dims: np.ndarray
    planar: bool
    orientation: Orientation
    y_range: tuple[float, float]
    height: float


@dataclass
class ClusterSet:
    """All clusters of a mesh as arrays (``k`` clusters); :meth:`of` lists one orientation."""

    order: np.ndarray  # faces sorted by cluster
    bounds: np.ndarray  # (k+1,) slices of ``order``
    area: np.ndarray  # (k,) m²
    normal: np.ndarray  # (k, 3)
    dims: np.ndarray  # (k, 3) sorted OBB sides, metres
    planar: np.ndarray  # (k,) bool
    code: np.ndarray  # (k,) index into ORIENTATIONS
    ymin: np.ndarray
    ymax: np.ndarray
    height: np.ndarray

    def __len__(self) -> int:
        return len(self.area)

    def faces(self, c: int) -> np.ndarray:
        return self.order[self.bounds[c] : self.bounds[c + 1]]

    def get(self, c: int) -> Cluster:
        return Cluster(
            int(c),
            self.faces(c),
            float(self.area[c]),
            self.normal[c],
            self.dims[c],
            bool(self.planar[c]),
            ORIENTATIONS[self.code[c]],
            (float(self.ymin[c]), float(self.ymax[c])),
            float(self.height[c]),
        )

    def of(self, orientation: Orientation) -> list[Cluster]:
        return [self.get(int(c)) for c in np.flatnonzero(self.code == ORIENTATIONS.index(orientation))]


def fit_clusters(mesh: trimesh.Trimesh, labels: np.ndarray, config: RegionConfig) -> ClusterSet:
    """Fit a plane to every cluster and classify it as up / down / vertical / other.

    Every cluster gets a batched fit: its upright box (principal axes of the XZ
    projection × the Y extent) against its principal-axes box, with the paper's
    ``obb_tol`` rule. Clusters of at least ``exact_fit_area`` whose mean normal
    is near horizontal or vertical are refitted exactly: minimum-area rectangle
    (upright OBB) against trimesh's minimum-volume OBB. Single triangles are exact.
    """
    areas, normals, tri = mesh.area_faces, mesh.face_normals, mesh.triangles
    k = int(labels.max()) + 1 if len(labels) else 0
    order = np.argsort(labels, kind="stable")
    bounds = np.searchsorted(labels[order], np.arange(k + 1))
    count = np.diff(bounds)
    tot_area = np.bincount(labels, weights=areas, minlength=k)
    mean_n = np.stack([np.bincount(labels, weights=areas * normals[:, j], minlength=k) for j in range(3)], axis=1)
    mean_n = mean_n / np.maximum(np.linalg.norm(mean_n, axis=1, keepdims=True), 1e-300)
    cy = (tri[:, 0, 1] + tri[:, 1, 1] + tri[:, 2, 1]) / 3.0
    height = np.bincount(labels, weights=areas * cy, minlength=k) / np.maximum(tot_area, 1e-300)
    starts = bounds[:-1]
    fy = tri[:, :, 1]
    fy_lo = np.take(np.minimum(np.minimum(fy[:, 0], fy[:, 1]), fy[:, 2]), order)
    fy_hi = np.take(np.maximum(np.maximum(fy[:, 0], fy[:, 1]), fy[:, 2]), order)
    ymin = np.minimum.reduceat(fy_lo, starts) if k else np.zeros(0)
    ymax = np.maximum.reduceat(fy_hi, starts) if k else np.zeros(0)
    single = count == 1
    normal, dims, agree = np.zeros((k, 3)), np.zeros((k, 3)), np.ones(k, dtype=bool)
    multi = np.flatnonzero(~single)
    if len(multi):  # batched fit of the clusters with several faces only
        sel = order[~single[labels[order]]]
        sub_starts = np.r_[0, np.cumsum(count[multi])[:-1]]
        normal[multi], dims[multi], agree[multi] = _batched_fit(
            np.take(tri, sel, axis=0).reshape(-1, 3), 3 * sub_starts, count[multi], mean_n[multi], config
        )
    if single.any():  # a triangle is its own plane
        f = order[bounds[:-1][single]]
        normal[single] = normals[f]
        dims[single] = _triangle_dims(tri[f])
    exact = (
        (~single)
        & (tot_area >= config.exact_fit_area)
        & ((np.abs(mean_n[:, 1]) >= 0.8) | (np.abs(mean_n[:, 1]) <= 0.3))
        & ~agree
    )
    for c in np.flatnonzero(exact):
        faces = order[bounds[c] : bounds[c + 1]]
        normal[c], dims[c] = _fit_plane(mesh.vertices[np.unique(mesh.faces[faces])], mean_n[c], config)
    normal *= np.where(np.einsum("ij,ij->i", normal, mean_n) < 0, -1.0, 1.0)[:, None]
    planar = dims[:, 0] <= config.r_plane * dims[:, 1] + 1e-12
    ny = normal[:, 1]
    code = np.where(
        ~planar,
        0,
        np.where(ny >= config.t_hzn, 1, np.where(ny <= -config.t_hzn, 2, np.where(np.abs(ny) < config.t_vert, 3, 0))),
    )
    return ClusterSet(order, bounds, tot_area, normal, dims, planar, code, ymin, ymax, height)


def _ptp_by(values: np.ndarray, starts: np.ndarray) -> np.ndarray:
    """Per-group range of ``values`` (grouped rows starting at ``starts``)."""
    return np.maximum.reduceat(values, starts, axis=0) - np.minimum.reduceat(values, starts, axis=0)


def _batched_fit(
    pts: np.ndarray, starts: np.ndarray, count: np.ndarray, mean_n: np.ndarray, config: RegionConfig
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vectorised plane fit of all clusters: upright vs principal-axes box.

    ``pts`` are the face corners grouped by cluster (group ``c`` starts at
    ``starts[c]`` and has ``3 * count[c]`` rows). Returns ``(k, 3)`` normals,
    ``(k, 3)`` sorted sides and whether both boxes give the same class (then
    the exact minimum-volume box cannot change it).
    """
    k = len(starts)
    if k == 0:
        return np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0, dtype=bool)
    lab = np.repeat(np.arange(k), 3 * count)
    mean = np.add.reduceat(pts, starts, axis=0) / (3 * count)[:, None]
    d = pts - np.take(mean, lab, axis=0)
    prod = np.empty((len(d), 6))  # the six distinct entries of d dᵀ
    for j, (a, b) in enumerate(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))):
        np.multiply(d[:, a], d[:, b], out=prod[:, j])
    cov = np.add.reduceat(prod, starts, axis=0)[:, [0, 1, 2, 1, 3, 4, 2, 4, 5]].reshape(k, 3, 3)
    _, vec = np.linalg.eigh(cov)  # columns: axes, ascending variance
    axes = np.transpose(vec, (0, 2, 1))  # rows
    ext = _ptp_by(_project(d, vec, lab), starts)
    p_vol = ext.prod(axis=1)
    i = np.argsort(ext, axis=1)
    p_dims = np.take_along_axis(ext, i, axis=1)
    p_normal = axes[np.arange(k), i[:, 0]]
    # upright: principal axes of the XZ projection, times the Y extent
    _, v2 = np.linalg.eigh(cov[:, [0, 2]][:, :, [0, 2]])
    ax2 = np.transpose(v2, (0, 2, 1))
    ext2 = _ptp_by(_project(d[:, [0, 2]], v2, lab), starts)
    u_ext = np.column_stack([_ptp_by(d[:, 1], starts), ext2])
    u_vol = u_ext.prod(axis=1)
    ui = np.argsort(u_ext, axis=1)
    u_dims = np.take_along_axis(u_ext, ui, axis=1)
    cand = np.zeros((k, 3, 3))
    cand[:, 0] = [0.0, 1.0, 0.0]
    # the side along XZ axis j has its normal along the other XZ axis
    cand[:, 1, [0, 2]] = ax2[:, 1]
    cand[:, 2, [0, 2]] = ax2[:, 0]
    u_normal = cand[np.arange(k), ui[:, 0]]
    use_up = (u_vol <= config.upright_eps) | (u_vol <= (1.0 + config.obb_tol) * p_vol)
    normal = np.where(use_up[:, None], u_normal, p_normal)
    dims = np.where(use_up[:, None], u_dims, p_dims)
    return normal, dims, _class_code(u_normal, u_dims, config) == _class_code(p_normal, p_dims, config)


def _project(d: np.ndarray, vec: np.ndarray, lab: np.ndarray) -> np.ndarray:
    """Coordinates of points ``d`` ``(m, n)`` along the axes (columns of ``vec[lab]``, ``(k, n, n)``) of
    their group: ``d[i] @ vec[lab[i]]``, summed left to right (as ``np.einsum("ij,ikj->ik", d,
    transposed axes)`` does), per column of ``vec`` gathered with ``np.take``."""
    n = d.shape[1]
    cols = vec.reshape(len(vec), n * n)
    out = np.empty((len(d), n))
    for a in range(n):
        acc = d[:, 0] * np.take(cols[:, a], lab)
        for j in range(1, n):
            acc += d[:, j] * np.take(cols[:, j * n + a], lab)
        out[:, a] = acc
    return out


def _class_code(normal: np.ndarray, dims: np.ndarray, config: RegionConfig) -> np.ndarray:
    """0 other (not planar, or tilted), 1 horizontal, 2 vertical (sign of the normal ignored)."""
    planar = dims[:, 0] <= config.r_plane * dims[:, 1] + 1e-12
    ny = np.abs(normal[:, 1])
    return np.where(~planar, 0, np.where(ny >= config.t_hzn, 1, np.where(ny < config.t_vert, 2, 0)))


def _triangle_dims(t: np.ndarray) -> np.ndarray:
    """OBB sides ``(m, 3)`` of triangles ``(m, 3, 3)``: zero thickness, height over the longest edge, longest edge."""
    e = np.linalg.norm(t - np.roll(t, 1, axis=1), axis=2)
    longest = e.max(axis=1)
    area = 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)
    return np.column_stack([np.zeros(len(t)), np.minimum(longest, 2 * area / np.maximum(longest, 1e-300)), longest])


def _fit_plane(
    pts: np.ndarray, mean_normal: np.ndarray, config: RegionConfig
) -> tuple[np.ndarray, tuple[float, float, float]]:
    """Plane normal and sorted OBB sides from the upright-vs-unconstrained OBB rule."""
    up_vol, up_dims, up_normal = _upright_obb(pts)
    if up_vol <= config.upright_eps:
        return up_normal, up_dims
    u_vol, u_dims, u_normal = _free_obb(pts, mean_normal)
    if up_vol <= (1.0 + config.obb_tol) * u_vol:
        return up_normal, up_dims
    return u_normal, u_dims


def _upright_obb(pts: np.ndarray) -> tuple[float, tuple[float, float, float], np.ndarray]:
    """Minimum-area rectangle in XZ × the Y extent; normal along its thinnest side."""
    hy = float(np.ptp(pts[:, 1]))
    rect = min_rectangle(pts[:, [0, 2]])
    if isinstance(rect, shapely.Polygon):
        c = np.asarray(rect.exterior.coords)[:4]
        e1, e2 = c[1] - c[0], c[2] - c[1]
        a, b = float(np.linalg.norm(e1)), float(np.linalg.norm(e2))
    elif isinstance(rect, shapely.LineString):
        c = np.asarray(rect.coords)
        e1 = c[-1] - c[0]
        a, b = float(np.linalg.norm(e1)), 0.0
        e2 = np.array([-e1[1], e1[0]])
    else:
        e1, e2, a, b = np.array([1.0, 0.0]), np.array([0.0, 1.0]), 0.0, 0.0
    sides = [(hy, np.array([0.0, 1.0, 0.0]))]
    sides.append((a, _xz_unit(e2)))  # side along e1 has its normal along e2
    sides.append((b, _xz_unit(e1)))
    sides.sort(key=lambda s: s[0])
    dims = (sides[0][0], sides[1][0], sides[2][0])
    return dims[0] * dims[1] * dims[2], dims, sides[0][1]


def min_rectangle(pts: np.ndarray) -> shapely.Geometry:
    """The minimum-area rectangle of 2D points ``(n, 2)``, ``n >= 2`` (GEOS works on their convex
    hull, so a line through them gives the same rectangle as a multipoint, and is far cheaper to build)."""
    return shapely.minimum_rotated_rectangle(shapely.linestrings(np.ascontiguousarray(pts)))


def _xz_unit(v: np.ndarray) -> np.ndarray:
    n = float(np.hypot(v[0], v[1]))
    return np.array([v[0] / n, 0.0, v[1] / n]) if n > 0 else np.array([1.0, 0.0, 0.0])


def _free_obb(pts: np.ndarray, mean_normal: np.ndarray) -> tuple[float, tuple[float, float, float], np.ndarray]:
    """Unconstrained OBB of a surface cluster: sorted sides (metres), volume and normal.

    The minimum-volume box of a plane-like point set has its thin side along
    (nearly) the plane normal. We try the principal (least-variance) axis and
    the area-weighted mean normal as that side, take the minimum-area rectangle
    of the points projected on the plane across it, and keep the smaller box.
    This is an upper bound of the exact minimum-volume box that is within a few
    per cent of it on surfaces, at a fraction of the cost of the exhaustive
    hull search (``trimesh.bounds.oriented_bounds``).
    """
    c = pts - pts.mean(axis=0)
    _, _, vh = np.linalg.svd(c, full_matrices=False)
    best: tuple[float, tuple[float, float, float], np.ndarray] | None = None
    bases = [(vh[2], vh[0], vh[1])] if len(vh) == 3 else []
    bases.append(_basis(mean_normal / max(np.linalg.norm(mean_normal), 1e-300)))
    for n, a, b in bases:
        thick = float(np.ptp(c @ n))
        r = min_rectangle(np.column_stack([c @ a, c @ b]))
        if isinstance(r, shapely.Polygon):
            q = np.asarray(r.exterior.coords)
            s1, s2 = float(np.linalg.norm(q[1] - q[0])), float(np.linalg.norm(q[2] - q[1]))
        else:
            s1, s2 = float(r.length), 0.0
        vol = thick * s1 * s2
        if best is None or vol < best[0]:
            t0, t1, t2 = sorted((thick, s1, s2))
            best = (vol, (t0, t1, t2), n)
    assert best is not None
    vol, dims, n = best
    if dims[0] != float(np.ptp(c @ n)) and len(vh) == 3:  # a strip: the plane normal is not the thin side
        n = vh[-1]
    return vol, dims, n


def _basis(n: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``n`` and two unit vectors completing an orthonormal basis."""
    h = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    a = h - (h @ n) * n
    a /= np.linalg.norm(a)
    b = np.array([n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]])
    return n, a, b

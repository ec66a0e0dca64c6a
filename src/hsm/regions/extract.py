"""Support regions of any furniture mesh (paper Sec. 3.3, Algorithm 1).

Steps, all in the mesh's own frame (metres, +Y up):

1. :func:`~hsm.regions.loading.prepare_mesh`: merge, drop degenerate faces,
   fix the winding.
2. Planar clustering (Algorithm 1) and an upright-vs-unconstrained OBB plane
   fit per cluster; clusters are classified up / down / vertical / other.
3. Upward clusters at one height (``level_tol``) are unioned in XZ and split
   into connected surfaces. Footprints of downward faces resting on a cluster
   (``contact_tol``) are cut out of that cluster (a mattress on a bed frame, a
   divider on a shelf, but not a 1 mm cushion's own top), and so is the
   footprint of any face reaching into the ``t_clear`` layer just above the
   level (pillows on a mattress, a duvet sunk into it), reported as dropped.
4. Vertical surfaces standing on a surface and spanning ``t_seg`` of its
   extent along their own direction cut it into compartments (both axes, any yaw).
5. Clearance per region from the geometry above it: upward rays on a grid
   over the region; a region mostly open to the sky is a top surface and gets
   ``top_clearance``; a mostly covered one gets a low quantile of the free
   heights; a half-covered one (a counter under a hutch) is split in two.
6. Surfaces too small (narrower than ``min_extent`` anywhere, or under
   ``min_area``), too low, or boxed in on every side (inside closed cabinets
   and drawers) are dropped, each with its reason (slivers under 1 cm² are
   not listed).

Deviation from the paper, for speed: the unconstrained OBB of a cluster is
the better of two minimum-area-rectangle boxes (principal axis, mean normal),
and is only fitted for clusters of at least ``exact_fit_area`` where a batched
upright-versus-principal-axes fit could change the class (see
:mod:`hsm.regions.clustering`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import shapely
import trimesh
from pydantic import BaseModel, ConfigDict

from ..scene import SupportRegion
from .clustering import Cluster, ClusterSet, fit_clusters, planar_clusters
from .config import RegionConfig
from .loading import prepare_mesh

Vec2 = tuple[float, float]
RAY_EPS = 1e-3
"""Rays start this far (metres) above a surface so they do not hit it."""


class ExtractedRegion(BaseModel):
    """One support surface of a mesh, in the mesh's own frame."""

    model_config = ConfigDict(frozen=True)

    id: str
    """Stable id ``s<k>``: regions sorted by height, then z, then x of their centroid."""
    height: float
    """Height of the surface (metres, +Y)."""
    polygon: list[Vec2]
    """Outer boundary in the mesh's XZ plane (metres), counter-clockwise in (x, z), not closed."""
    holes: list[list[Vec2]] = []
    area: float
    """Area of the polygon minus its holes (m²)."""
    clearance: float
    """Free height above the surface (metres); ``top_clearance`` for top surfaces."""
    is_top: bool
    """Nothing (or only a little, ``top_cover_max``) is above this surface."""

    def shape(self) -> shapely.Polygon:
        return shapely.Polygon(self.polygon, self.holes)

    def to_support_region(self, owner_id: str) -> SupportRegion:
        """This region as a scene :class:`~hsm.scene.SupportRegion` (``kind="surface"``, asset frame)."""
        return SupportRegion(id=f"{owner_id}/{self.id}", kind="surface", owner_id=owner_id, height=self.height,
                             polygon=self.polygon, holes=self.holes, clearance=self.clearance, is_top=self.is_top,
                             area=self.area)


class DroppedRegion(BaseModel):
    """A candidate surface that is not a region, with the reason."""

    height: float
    area: float
    centroid: Vec2
    reason: str


@dataclass
class RegionExtraction:
    """Everything :func:`extract_regions_report` found: regions, drops, and counts."""

    regions: list[ExtractedRegion]
    dropped: list[DroppedRegion] = field(default_factory=list)
    n_faces: int = 0
    n_clusters: int = 0


@dataclass
class _Candidate:
    height: float
    shape: shapely.Polygon
    top_y: float


def extract_support_regions(mesh: trimesh.Trimesh | trimesh.Scene,
                            config: RegionConfig = RegionConfig()) -> list[ExtractedRegion]:
    """Support regions of a furniture mesh (see :func:`extract_regions_report` for drops)."""
    return extract_regions_report(mesh, config).regions


def extract_regions_report(mesh: trimesh.Trimesh | trimesh.Scene,
                           config: RegionConfig = RegionConfig()) -> RegionExtraction:
    """Regions plus every dropped candidate with its reason. Raises ``InputError`` on unusable meshes."""
    m = prepare_mesh(mesh)
    labels = planar_clusters(m.face_normals, m.area_faces, m.face_adjacency, config.t_norm, config.t_adj)
    clusters = fit_clusters(m, labels, config)
    dropped: list[DroppedRegion] = []
    candidates = _surfaces(m, clusters, config, dropped)
    candidates = _cut_dividers(m, candidates, clusters.of("vertical"), config, dropped)
    regions = _clearances(m, candidates, config, dropped)
    regions.sort(key=lambda r: (round(r[0].height, 4), round(r[0].shape.centroid.y, 4), round(r[0].shape.centroid.x, 4)))
    out = [_region(f"s{k}", c, clr, top) for k, (c, clr, top) in enumerate(regions)]
    dropped.sort(key=lambda d: (round(d.height, 4), d.centroid[1], d.centroid[0], d.reason))
    return RegionExtraction(out, dropped, n_faces=len(m.faces), n_clusters=len(clusters))


# --- surfaces ---------------------------------------------------------------

def _tri_shapes(m: trimesh.Trimesh, faces: np.ndarray, coverage: bool = True) -> shapely.Geometry:
    """Union of the XZ projections of ``faces``.

    A planar cluster's triangles form a coverage, whose union is cheap; if the
    result does not keep the summed area (overlaps), the general union is used.
    """
    xz = m.triangles[faces][:, :, [0, 2]]
    e1, e2 = xz[:, 1] - xz[:, 0], xz[:, 2] - xz[:, 0]
    a2 = np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    xz = xz[a2 > 1e-14]
    if len(xz) == 0:
        return shapely.Polygon()
    polys = shapely.polygons(xz)
    if len(polys) == 1:
        return polys[0]
    total = float(a2[a2 > 1e-14].sum()) / 2
    if not coverage:
        return shapely.make_valid(shapely.union_all(polys))
    try:
        u = shapely.coverage_union_all(polys)
        if u.is_valid and abs(u.area - total) <= 1e-9 + 1e-6 * total:
            return u
    except shapely.errors.GEOSException:
        pass
    return shapely.make_valid(shapely.union_all(polys))


def _surfaces(m: trimesh.Trimesh, clusters: ClusterSet, config: RegionConfig,
              dropped: list[DroppedRegion]) -> list[_Candidate]:
    """Connected upward surfaces per height level, minus what rests on them."""
    ups = sorted(clusters.of("up"), key=lambda c: (c.height, c.index))
    downs = clusters.of("down")
    face_label = np.empty(len(m.faces), dtype=np.int64)
    face_label[clusters.order] = np.repeat(np.arange(len(clusters)), np.diff(clusters.bounds))
    levels: list[list[Cluster]] = []
    for c in ups:
        if levels and c.height - levels[-1][0].height <= config.level_tol:  # no chaining of small steps
            levels[-1].append(c)
        else:
            levels.append([c])
    out = []
    for lv in levels:
        area = sum(c.area for c in lv)
        h = sum(c.height * c.area for c in lv) / area
        top_y = max(c.y_range[1] for c in lv)
        if area < config.min_area:  # cannot hold a region: skip the polygon work
            if area >= 1e-4:
                dropped.append(DroppedRegion(height=h, area=area, centroid=_centroid(m, lv),
                                             reason=f"too small ({area * 1e4:.0f} cm², minimum "
                                                    f"{config.min_area * 1e4:.0f} cm²)"))
            continue
        shape = _level_shape(m, lv, downs, top_y, config)
        shape = _cut_low_cover(m, shape, h, top_y, config, dropped, face_label)
        for poly in _parts(shape):
            _keep_or_drop(poly, h, top_y, config, dropped, out)
    return out


def _centroid(m: trimesh.Trimesh, lv: list[Cluster]) -> Vec2:
    f = np.concatenate([c.faces for c in lv])
    c = m.triangles[f][:, :, [0, 2]].mean(axis=(0, 1))
    return (float(c[0]), float(c[1]))


def _parts(g: shapely.Geometry) -> list[shapely.Polygon]:
    if g.is_empty:
        return []
    parts = [p for p in getattr(g, "geoms", [g]) if isinstance(p, shapely.Polygon)]
    for p in getattr(g, "geoms", []):
        if isinstance(p, (shapely.MultiPolygon, shapely.GeometryCollection)):
            parts += _parts(p)
    return [p for p in parts if not p.is_empty and p.area > 0]


def _level_shape(m: trimesh.Trimesh, lv: list[Cluster], downs: list[Cluster], top_y: float,
                 config: RegionConfig) -> shapely.Geometry:
    """Union of a level's clusters in XZ minus what rests on them; seams closed when several clusters meet.

    Undersides from 0.5 mm below a cluster (coplanar contact; not the board's own
    underside) to ``contact_tol`` above the level's top rest on it: their
    footprint is cut out of that cluster only, so a thin cushion on a seat or
    a basin on a tub floor keeps its own top while the walls standing on the
    floor are cut out.
    """
    lo = min(c.height for c in lv)
    resting = [d for d in downs if lo - 1e-3 <= d.height <= top_y + config.contact_tol]
    if not resting:
        if len(lv) == 1:
            return _tri_shapes(m, lv[0].faces)
        return _close(_union_clusters(m, lv), config.seam_gap)
    groups: dict[int, list[Cluster]] = {}
    for c in lv:  # clusters cut by the same undersides share one cut
        key = sum(1 << k for k, d in enumerate(resting) if d.height >= c.height - 5e-4)
        groups.setdefault(key, []).append(c)
    cut_cache: dict[int, shapely.Geometry] = {}
    pieces = []
    for key, cs in groups.items():
        u = _tri_shapes(m, cs[0].faces) if len(cs) == 1 else _union_clusters(m, cs)
        ds = [d for k, d in enumerate(resting) if key >> k & 1]
        if ds:
            if key not in cut_cache:
                cut_cache[key] = shapely.union_all([_tri_shapes(m, d.faces) for d in ds])
            u = u.difference(cut_cache[key])
        pieces.append(u)
    u = pieces[0] if len(pieces) == 1 else shapely.union_all(pieces)
    return u if len(lv) == 1 else _close(u, config.seam_gap)


def _union_clusters(m: trimesh.Trimesh, lv: list[Cluster]) -> shapely.Geometry:
    faces = [c.faces for c in lv]
    if sum(len(f) for f in faces) <= 64:  # few triangles: one plain union is cheapest
        return _tri_shapes(m, np.concatenate(faces), coverage=False)
    return shapely.union_all([_tri_shapes(m, f) for f in faces])


def _union_by_cluster(polys: np.ndarray, labels: np.ndarray) -> shapely.Geometry:
    """Union of triangles ``polys``: per planar cluster ``labels`` first (a cheap coverage union, checked
    by area), then of the pieces."""
    if len(polys) <= 8:
        return shapely.make_valid(shapely.union_all(polys))
    order = np.argsort(labels, kind="stable")
    polys, labels = polys[order], labels[order]
    cuts = np.flatnonzero(np.diff(labels)) + 1
    pieces = []
    for group in np.split(polys, cuts):
        if len(group) == 1:
            pieces.append(group[0])
            continue
        total = float(shapely.area(group).sum())
        try:
            u = shapely.coverage_union_all(group)
            if u.is_valid and abs(u.area - total) <= 1e-9 + 1e-6 * total:
                pieces.append(u)
                continue
        except shapely.errors.GEOSException:
            pass
        pieces.append(shapely.make_valid(shapely.union_all(group)))
    return pieces[0] if len(pieces) == 1 else shapely.union_all(pieces)


def _face_boxes(m: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    """Per-face axis-aligned bounds ``(lo, hi)``, each ``(n, 3)`` metres (cached on the mesh)."""
    key = "_hsm_face_boxes"
    if key not in m._cache.cache:
        a, b, c = m.triangles[:, 0], m.triangles[:, 1], m.triangles[:, 2]
        m._cache.cache[key] = (np.minimum(np.minimum(a, b), c), np.maximum(np.maximum(a, b), c))
    return m._cache.cache[key]


def _cut_low_cover(m: trimesh.Trimesh, shape: shapely.Geometry, h: float, top_y: float, config: RegionConfig,
                   dropped: list[DroppedRegion], face_label: np.ndarray) -> shapely.Geometry:
    """``shape`` minus the XZ footprint of faces reaching into the ``t_clear`` layer just above it.

    Whatever lies less than ``t_clear`` above a surface (a pillow on a
    mattress, a duvet sunk into it) leaves no room there; vertical faces have
    no footprint, and faces that only touch the layer's bottom are left out.
    """
    if shape.is_empty or config.t_clear <= 0:
        return shape
    lo, hi = _face_boxes(m)
    x0, z0, x1, z1 = shape.bounds
    sel = np.flatnonzero((hi[:, 1] > top_y + RAY_EPS) & (lo[:, 1] < top_y + config.t_clear)
                         & (hi[:, 0] > x0) & (lo[:, 0] < x1) & (hi[:, 2] > z0) & (lo[:, 2] < z1))
    if len(sel) == 0:
        return shape
    sel = sel[np.abs(m.face_normals[sel, 1]) > 1e-3]
    if len(sel) == 0:
        return shape
    xz = m.triangles[sel][:, :, [0, 2]]
    e1, e2 = xz[:, 1] - xz[:, 0], xz[:, 2] - xz[:, 0]
    ok = np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) > 1e-14
    polys = shapely.polygons(xz[ok])
    sel = sel[ok]
    shapely.prepare(shape)
    hit = shapely.intersects(shape, polys)
    if not hit.any():
        return shape
    out = shape.difference(_union_by_cluster(polys[hit], face_label[sel[hit]]))
    for gone in _parts(shape.difference(out)):
        _note(dropped, gone, h, f"clearance below {config.t_clear * 100:.0f} cm (geometry less than "
                                f"{config.t_clear * 100:.0f} cm above it)")
    return out


def _close(g: shapely.Geometry, gap: float) -> shapely.Geometry:
    """Morphological closing: fill gaps, slits and notches narrower than ``gap`` (metres).

    A single polygon without holes has no gap between pieces to close; its
    notches are left (they are real, or removed later by the size opening).
    """
    if gap <= 0 or g.is_empty or (isinstance(g, shapely.Polygon) and not g.interiors):
        return g
    return g.buffer(gap / 2, join_style="mitre").buffer(-gap / 2, join_style="mitre")


def _keep_or_drop(poly: shapely.Polygon, h: float, top_y: float, config: RegionConfig,
                  dropped: list[DroppedRegion], out: list[_Candidate]) -> None:
    """Keep the parts of ``poly`` that can hold a ``min_extent`` square; report the rest.

    An opening by ``min_extent`` removes strips too narrow to hold anything
    (board edges, rims, a bed frame around its mattress) while keeping
    rectangles exact (mitred joins).
    """
    r = config.min_extent / 2
    rect = poly.minimum_rotated_rectangle
    if len(poly.interiors) == 0 and poly.area >= (1 - 1e-9) * rect.area:  # a rectangle: opening is a no-op
        parts = [poly] if _extents(poly)[0] >= config.min_extent else []
    else:
        opened = poly.buffer(-r, join_style="mitre").buffer(r, join_style="mitre") if r > 0 else poly
        opened = opened.intersection(poly) if not opened.is_empty else opened
        parts = _parts(opened)
    kept = 0.0
    for part in parts:
        part = part.simplify(1e-5)
        if part.area < config.min_area:
            _note(dropped, part, h, f"too small ({part.area * 1e4:.0f} cm², minimum {config.min_area * 1e4:.0f} cm²)")
            continue
        kept += part.area
        out.append(_Candidate(h, part if part.is_valid else shapely.make_valid(part), top_y))
    if not parts:
        _note(dropped, poly, h, f"narrower than {config.min_extent * 100:.0f} cm everywhere")


def _note(dropped: list[DroppedRegion], poly: shapely.Geometry, h: float, reason: str) -> None:
    if poly.area >= 1e-4:  # report anything a person would call a surface
        c = poly.representative_point()
        dropped.append(DroppedRegion(height=h, area=poly.area, centroid=(c.x, c.y), reason=reason))


def _extents(poly: shapely.Geometry) -> tuple[float, float]:
    """Sides of the minimum rotated rectangle, ascending (metres)."""
    r = poly.minimum_rotated_rectangle
    if not isinstance(r, shapely.Polygon):
        return (0.0, float(r.length))
    c = np.asarray(r.exterior.coords)
    a, b = float(np.linalg.norm(c[1] - c[0])), float(np.linalg.norm(c[2] - c[1]))
    return (min(a, b), max(a, b))


# --- dividers ---------------------------------------------------------------

@dataclass
class _Dividers:
    """Vertical planar surfaces as arrays (``k`` of them), in XZ."""

    u: np.ndarray       # (k, 2) unit in-plane horizontal direction
    n: np.ndarray       # (k, 2) unit plane normal
    offset: np.ndarray  # (k,) plane position along n, metres
    s0: np.ndarray      # (k,) extent along u, metres
    s1: np.ndarray
    y0: np.ndarray      # (k,) vertical extent, metres
    y1: np.ndarray


def _dividers(m: trimesh.Trimesh, verticals: list[Cluster]) -> _Dividers:
    k = len(verticals)
    if k == 0:
        z = np.zeros(0)
        return _Dividers(np.zeros((0, 2)), np.zeros((0, 2)), z, z, z, z, z)
    n = np.array([[c.normal[0], c.normal[2]] for c in verticals])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    u = np.column_stack([-n[:, 1], n[:, 0]])
    faces = np.concatenate([c.faces for c in verticals])
    lab = np.repeat(np.repeat(np.arange(k), [len(c.faces) for c in verticals]), 3)
    pts = m.triangles[faces].reshape(-1, 3)[:, [0, 2]]
    su = np.einsum("ij,ij->i", pts, u[lab])
    s0 = np.full(k, np.inf)
    s1 = np.full(k, -np.inf)
    np.minimum.at(s0, lab, su)
    np.maximum.at(s1, lab, su)
    off = np.bincount(lab, weights=np.einsum("ij,ij->i", pts, n[lab]), minlength=k) / np.bincount(lab, minlength=k)
    return _Dividers(u, n, off, s0, s1, np.array([c.y_range[0] for c in verticals]),
                     np.array([c.y_range[1] for c in verticals]))


def _cut_dividers(m: trimesh.Trimesh, cands: list[_Candidate], verticals: list[Cluster], config: RegionConfig,
                  dropped: list[DroppedRegion]) -> list[_Candidate]:
    """Split surfaces along vertical surfaces that stand on them and span ``t_seg`` of their extent."""
    d = _dividers(m, verticals)
    out: list[_Candidate] = []
    todo = [(c, 0) for c in cands]
    while todo:  # a piece is checked again: a divider may span 80 % of a piece but not of the whole
        cand, depth = todo.pop(0)
        cuts = _cut_lines(cand, d, config) if depth < 4 else []
        if not cuts:
            out.append(cand)
            continue
        pieces: list[_Candidate] = []
        for poly in _parts(cand.shape.difference(shapely.union_all(cuts))):
            _keep_or_drop(poly, cand.height, cand.top_y, config, dropped, pieces)
        todo += [(p, depth + 1) for p in pieces]
    return out


def _cut_lines(cand: _Candidate, d: _Dividers, config: RegionConfig) -> list[shapely.Geometry]:
    """Thin cut strips of the dividers that stand on ``cand`` and span ``t_seg`` of it along themselves."""
    h = cand.top_y
    sel = np.flatnonzero((d.y0 <= h + config.divider_band) & (d.y1 >= h + config.t_clear))
    if len(sel) == 0:
        return []
    coords = np.asarray(cand.shape.exterior.coords)
    su = coords @ d.u[sel].T  # (p, k)
    sn = coords @ d.n[sel].T
    lo, hi = su.min(axis=0), su.max(axis=0)
    inside = (sn.min(axis=0) + 1e-3 < d.offset[sel]) & (d.offset[sel] < sn.max(axis=0) - 1e-3) & (hi - lo > 0)
    cover = np.clip(np.minimum(hi, d.s1[sel]) - np.maximum(lo, d.s0[sel]), 0, None) / np.maximum(hi - lo, 1e-300)
    out = []
    for j in np.flatnonzero(inside & (cover >= config.t_seg)):
        i = sel[j]
        a = d.n[i] * d.offset[i] + d.u[i] * (lo[j] - 1.0)
        b = d.n[i] * d.offset[i] + d.u[i] * (hi[j] + 1.0)
        line = shapely.LineString([a, b]).buffer(5e-4, cap_style="flat")
        if line.intersects(cand.shape):
            out.append(line)
    return out


# --- clearance --------------------------------------------------------------

def _samples(poly: shapely.Polygon, config: RegionConfig) -> tuple[np.ndarray, float]:
    """Grid points (x, z) inside ``poly``, at most about ``max_samples``, and the grid step (metres)."""
    x0, z0, x1, z1 = poly.bounds
    step = max(config.sample_spacing, float(np.sqrt(poly.area / config.max_samples)))
    xs = np.arange(x0 + step / 2, x1, step)
    zs = np.arange(z0 + step / 2, z1, step)
    gx, gz = np.meshgrid(xs, zs)
    pts = np.stack([gx.ravel(), gz.ravel()], axis=1)
    pts = pts[shapely.contains_xy(poly, pts[:, 0], pts[:, 1])] if len(pts) else pts
    if len(pts) < 4:
        p = poly.representative_point()
        pts = np.vstack([pts.reshape(-1, 2), [[p.x, p.y]]])
    return pts, step


def _above(m: trimesh.Trimesh, y: float) -> trimesh.Trimesh:
    """The faces of ``m`` reaching above height ``y`` (metres): all that rays starting at or above ``y``
    can hit, and a smaller ray scene is quicker to build (table legs, bed frames)."""
    lo, hi = _face_boxes(m)
    keep = hi[:, 1] > y
    if keep.all():
        return m
    return trimesh.Trimesh(vertices=m.vertices, faces=m.faces[keep], process=False, validate=False)


def _first_hits(m: trimesh.Trimesh, origins: np.ndarray, dirs: np.ndarray) -> np.ndarray:
    """Distance along each ray to the first hit (``inf`` when it escapes)."""
    dist = np.full(len(origins), np.inf)
    if len(origins) == 0:
        return dist
    loc, idx, _ = m.ray.intersects_location(origins, dirs, multiple_hits=False)
    if len(idx):
        dist[idx] = np.einsum("ij,ij->i", loc - origins[idx], dirs[idx])
    return dist


def _clearances(m: trimesh.Trimesh, cands: list[_Candidate], config: RegionConfig,
                dropped: list[DroppedRegion]) -> list[tuple[_Candidate, float, bool]]:
    """Per-region clearance from upward rays; split half-covered surfaces; drop low and enclosed ones.

    A surface whose area is covered from above by at most ``top_cover_max`` is
    a top surface. One covered by at least ``1 - top_cover_max`` gets the
    ``clearance_quantile`` of its free heights. In between (a desk or counter
    with a hutch over part of it) it is split along the raster of covered rays
    into a covered part and an open top part, each kept if big enough.
    """
    if not cands:
        return []
    grids = [_samples(c.shape, config) for c in cands]
    origins = np.concatenate([np.column_stack([p[:, 0], np.full(len(p), c.top_y + RAY_EPS), p[:, 1]])
                              for (p, _), c in zip(grids, cands)])
    rm = _above(m, min(c.top_y for c in cands))  # every ray below starts at or above its lowest surface
    dist = _first_hits(rm, origins, np.tile([0.0, 1.0, 0.0], (len(origins), 1)))
    splits = np.cumsum([len(p) for p, _ in grids])[:-1]
    out: list[tuple[_Candidate, float, bool]] = []
    pending: list[tuple[_Candidate, np.ndarray, float]] = []
    for c, (p, step), d in zip(cands, grids, np.split(dist, splits)):
        covered = np.isfinite(d)
        share = covered.mean()
        if share <= config.top_cover_max:
            out.append((c, config.top_clearance, True))
        elif share >= 1.0 - config.top_cover_max:
            _covered(c, p, d, config, dropped, pending)
        else:
            under, open_ = _split_by_cover(c, p[covered], step, config, dropped)
            for part in under:
                inside = shapely.contains_xy(part.shape, p[:, 0], p[:, 1]) & covered
                if inside.sum() == 0:
                    continue
                _covered(part, p[inside], d[inside], config, dropped, pending)
            out += [(part, config.top_clearance, True) for part in open_]
    if config.drop_enclosed and pending:
        for (c, _, clr), ok in zip(pending, _open_sides(rm, pending, config)):
            if ok:
                out.append((c, clr, False))
            else:
                _drop(dropped, c, "enclosed on every side (inside a closed cabinet or drawer)")
    else:
        out += [(c, clr, False) for c, _, clr in pending]
    return out


def _covered(c: _Candidate, p: np.ndarray, d: np.ndarray, config: RegionConfig, dropped: list[DroppedRegion],
             pending: list[tuple[_Candidate, np.ndarray, float]]) -> None:
    """Clearance of a covered surface from its free heights ``d`` (metres); drop it when too low."""
    clr = float(np.quantile(d[np.isfinite(d)], config.clearance_quantile)) + RAY_EPS + (c.top_y - c.height)
    if clr < config.t_clear:
        _drop(dropped, c, f"clearance {clr * 100:.1f} cm below {config.t_clear * 100:.0f} cm")
    else:
        pending.append((c, p, clr))


def _split_by_cover(c: _Candidate, covered_pts: np.ndarray, step: float, config: RegionConfig,
                    dropped: list[DroppedRegion]) -> tuple[list[_Candidate], list[_Candidate]]:
    """Covered and open parts of a surface from the grid cells of its covered rays."""
    h = step / 2
    cells = shapely.box(covered_pts[:, 0] - h, covered_pts[:, 1] - h, covered_pts[:, 0] + h, covered_pts[:, 1] + h)
    cover = shapely.coverage_union_all(cells)
    under: list[_Candidate] = []
    open_: list[_Candidate] = []
    for g in _parts(c.shape.intersection(cover)):
        _keep_or_drop(g, c.height, c.top_y, config, dropped, under)
    for g in _parts(c.shape.difference(cover)):
        _keep_or_drop(g, c.height, c.top_y, config, dropped, open_)
    return under, open_


def _open_sides(m: trimesh.Trimesh, pending: list[tuple[_Candidate, np.ndarray, float]],
                config: RegionConfig) -> list[bool]:
    """Whether each surface can be reached sideways: ±X or ±Z rays from above it mostly escape."""
    dirs4 = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 0, 1.0], [0, 0, -1.0]])
    origins, dirs, owner = [], [], []
    for k, (c, p, clr) in enumerate(pending):
        sel = p[::max(1, len(p) // 48)]
        y = c.top_y + min(clr / 2, 0.1)
        o = np.column_stack([sel[:, 0], np.full(len(sel), y), sel[:, 1]])
        for j in range(4):
            origins.append(o)
            dirs.append(np.tile(dirs4[j], (len(o), 1)))
            owner.append(np.full(len(o), 4 * k + j))
    d = _first_hits(m, np.concatenate(origins), np.concatenate(dirs))
    owner = np.concatenate(owner)
    esc = np.bincount(owner, weights=np.isinf(d), minlength=4 * len(pending))
    tot = np.bincount(owner, minlength=4 * len(pending))
    share = (esc / np.maximum(tot, 1)).reshape(-1, 4)
    return list((share >= config.open_share).any(axis=1))


def _drop(dropped: list[DroppedRegion], c: _Candidate, reason: str) -> None:
    p = c.shape.representative_point()
    dropped.append(DroppedRegion(height=c.height, area=c.shape.area, centroid=(p.x, p.y), reason=reason))


def _region(rid: str, c: _Candidate, clearance: float, is_top: bool) -> ExtractedRegion:
    poly = shapely.geometry.polygon.orient(c.shape, 1.0)
    ext = [(float(x), float(z)) for x, z in np.asarray(poly.exterior.coords)[:-1]]
    holes = [[(float(x), float(z)) for x, z in np.asarray(r.coords)[:-1]] for r in poly.interiors]
    return ExtractedRegion(id=rid, height=float(c.height), polygon=ext, holes=holes, area=float(poly.area),
                           clearance=float(clearance), is_top=bool(is_top))

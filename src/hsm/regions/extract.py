"""Support regions of any furniture mesh (paper Sec. 3.3, Algorithm 1), usable ones only.

Steps, all in the mesh's own frame (metres, +Y up):

1. :func:`~hsm.regions.loading.prepare_mesh`: merge, drop degenerate faces,
   fix the winding.
2. Planar clustering (Algorithm 1) and an upright-vs-unconstrained OBB plane
   fit per cluster; clusters are classified up / down / vertical / other.
3. Separable parts (connected components) that rest on an upward surface of
   another part, cover less than ``object_share`` of it and are free-standing
   are objects on that surface (books on a shelf): their tops are no regions
   (``object_on_surface``) and their footprints are cut out of the surface.
4. Upward clusters at one height (``level_tol``) are unioned in XZ; gaps of
   at most ``gap_merge`` with nothing rising through them are closed (planks,
   slats, seams). Footprints of downward faces resting on a cluster
   (``contact_tol``) are cut out of that cluster (a mattress on a bed frame, a
   divider on a shelf, but not a 1 mm cushion's own top), and so is the
   footprint of any face reaching into the ``t_clear`` layer just above the
   level (pillows on a mattress, the planks over a table's frame); what is
   left visible only through the planks' gaps is ``seen_through_gap``.
5. Each connected surface keeps the parts that hold a ``min_width`` square
   (an opening); a part covered by actual upward faces on less than
   ``min_face_cover`` falls back to its faces alone (see :mod:`hsm.regions.rule`).
6. Vertical surfaces standing on a surface and spanning ``t_seg`` of its
   extent along their own direction cut it into compartments (both axes, any yaw).
7. Clearance per region from the geometry above it: upward rays on a grid
   over the region; a region mostly open to the sky is a top surface and gets
   ``top_clearance``; a mostly covered one gets a low quantile of the free
   heights; a half-covered one (a counter under a hutch) is split in two.
   Surfaces too low or boxed in on every side (inside closed cabinets and
   drawers) are ``covered``.
8. Surfaces near the object's bottom that are not a bottom shelf are
   ``low_step`` s (pedestal and trestle feet).

Every candidate that is not a region is reported with one reason code of
:data:`hsm.regions.rule.REASONS` and a sentence (slivers under 1 cm² are not
listed).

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
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from ..scene import SupportRegion
from .clustering import ORIENTATIONS, Cluster, ClusterSet, fit_clusters, min_rectangle, planar_clusters
from .config import RegionConfig
from .loading import parts, prepare_mesh
from .rays import AxisRays
from .rule import Reason, close, gap_fill, low_step_flags, polygons, rectangle_sides, usable_parts

Vec2 = tuple[float, float]
RAY_EPS = 1e-3
"""Rays start this far (metres) above a surface so they do not hit it."""
LISTED_AREA = 5e-4
"""Rejected candidates at least this large (m², 5 cm²) are listed; smaller slivers are not."""
DEFAULT_CONFIG = RegionConfig()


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
        return SupportRegion(
            id=f"{owner_id}/{self.id}",
            kind="surface",
            owner_id=owner_id,
            height=self.height,
            polygon=self.polygon,
            holes=self.holes,
            clearance=self.clearance,
            is_top=self.is_top,
            area=self.area,
        )


class DroppedRegion(BaseModel):
    """A candidate surface that is not a region: where it is, why (a code of
    :data:`hsm.regions.rule.REASONS`) and a sentence for people."""

    model_config = ConfigDict(frozen=True)

    height: float
    """Metres, +Y."""
    area: float
    """m²."""
    centroid: Vec2
    """A point inside the candidate (x, z), metres."""
    reason: Reason
    detail: str
    polygon: list[Vec2] = []
    """Outline in XZ (metres), counter-clockwise, not closed."""
    holes: list[list[Vec2]] = []

    def shape(self) -> shapely.Polygon:
        return shapely.Polygon(self.polygon, self.holes)


@dataclass
class RegionExtraction:
    """Everything :func:`extract_regions_report` found: regions, rejected candidates, and counts."""

    regions: list[ExtractedRegion]
    dropped: list[DroppedRegion] = field(default_factory=list)
    n_faces: int = 0
    n_clusters: int = 0


@dataclass
class _Candidate:
    height: float
    shape: shapely.Polygon
    top_y: float
    faces: shapely.Geometry | None = None
    """The level's actual upward faces, when gaps were merged (for the face-cover rule)."""


def extract_support_regions(
    mesh: trimesh.Trimesh | trimesh.Scene, config: RegionConfig = DEFAULT_CONFIG
) -> list[ExtractedRegion]:
    """Support regions of a furniture mesh (see :func:`extract_regions_report` for the rejected ones).

    The same regions as :func:`extract_regions_report`, without the work that only describes the
    rejected candidates."""
    return _extract(mesh, config, None).regions


def extract_regions_report(
    mesh: trimesh.Trimesh | trimesh.Scene, config: RegionConfig = DEFAULT_CONFIG
) -> RegionExtraction:
    """Regions plus every rejected candidate with its reason. Raises ``InputError`` on unusable meshes."""
    return _extract(mesh, config, [])


def _extract(
    mesh: trimesh.Trimesh | trimesh.Scene, config: RegionConfig, dropped: list[_Drop] | None
) -> RegionExtraction:
    """Regions, and the rejected candidates when ``dropped`` is a list (``None``: regions only; every
    decision is the same, only the records of what is rejected are not made)."""
    m = prepare_mesh(mesh)
    labels = planar_clusters(_arr(m, "face_normals"), m.area_faces, m.face_adjacency, config.t_norm, config.t_adj)
    clusters = fit_clusters(m, labels, config)
    objects = _objects_on_surfaces(m, clusters, config)
    candidates = _surfaces(m, clusters, objects, config, dropped)
    candidates = _cut_dividers(m, candidates, clusters, config, dropped)
    regions = _clearances(m, candidates, config, dropped)
    regions = _drop_low_steps(m, regions, objects, config, dropped)
    regions.sort(
        key=lambda r: (round(r[0].height, 4), round(r[0].shape.centroid.y, 4), round(r[0].shape.centroid.x, 4))
    )
    out = [_region(f"s{k}", c, clr, top) for k, (c, clr, top) in enumerate(regions)]
    drops = [] if dropped is None else _finish(dropped, config)
    return RegionExtraction(out, drops, n_faces=len(m.faces), n_clusters=len(clusters))


# --- rejected candidates -------------------------------------------------------


@dataclass
class _Drop:
    """A rejected candidate while extracting; made a :class:`DroppedRegion` at the end (cheaply, once)."""

    height: float
    poly: shapely.Polygon
    reason: Reason
    detail: str | None
    """``None``: the standard sentence for the reason (the widest part of a narrow one is measured last)."""


def _ring(r: shapely.LinearRing) -> list[Vec2]:
    xz = shapely.get_coordinates(r)[:-1]
    return list(zip(xz[:, 0].tolist(), xz[:, 1].tolist(), strict=True))


def _note(dropped: list[_Drop] | None, g: shapely.Geometry, h: float, reason: Reason, detail: str | None) -> None:
    """List every polygon of ``g`` a person would call a surface (at least ``LISTED_AREA``); callers
    skip the work of making ``g`` when ``dropped`` is ``None`` (no report)."""
    if dropped is None:
        return
    for p in polygons(g):
        if p.area >= LISTED_AREA:
            dropped.append(_Drop(float(h), p, reason, detail))


def _why(reason: Reason, poly: shapely.Geometry, config: RegionConfig) -> str | None:
    if reason == "fragment":
        return f"a fragment of {poly.area * 1e4:.0f} cm² (under {config.fragment_area * 1e4:.0f} cm²)"
    return None if reason == "narrow" else reason


def _finish(drops: list[_Drop], config: RegionConfig) -> list[DroppedRegion]:
    """The rejected candidates as :class:`DroppedRegion` s, sorted by height, then z, then x."""
    out = []
    for d in drops:
        p = shapely.geometry.polygon.orient(d.poly, 1.0)
        c = p.representative_point()
        detail = d.detail
        if detail is None:  # narrow
            detail = f"no {config.min_width * 100:.0f} cm square fits"
            if p.area >= 0.005:  # how wide it is, for the ones a person would look at (50 cm² and up)
                r = shapely.maximum_inscribed_circle(p, 2e-3).length
                detail += f" (widest about {2 * r * 100:.1f} cm)"
        out.append(
            DroppedRegion.model_construct(
                height=d.height,
                area=float(p.area),
                centroid=(float(c.x), float(c.y)),
                reason=d.reason,
                detail=detail,
                polygon=_ring(p.exterior),
                holes=[_ring(r) for r in p.interiors],
            )
        )
    out.sort(key=lambda d: (round(d.height, 4), round(d.centroid[1], 4), round(d.centroid[0], 4), d.reason))
    return out


# --- separable objects resting on surfaces -----------------------------------------


@dataclass
class _Objects:
    """Connected components of the mesh that are objects resting on a surface of another part."""

    comp: np.ndarray
    """Component label per face."""
    is_object: np.ndarray
    """Per component."""
    feet: list[tuple[float, shapely.Geometry]] = field(default_factory=list)
    """(height of the surface it rests on, XZ footprint) of each object."""
    lo: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    """Per component box, metres."""
    hi: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    _foot: dict[int, shapely.Geometry] = field(default_factory=dict)

    def owns(self, c: Cluster) -> bool:
        return bool(self.is_object[self.comp[c.faces[0]]])

    def resting_on(
        self, m: trimesh.Trimesh, lv: list[Cluster], top_y: float, area: float, config: RegionConfig
    ) -> list[shapely.Geometry]:
        """Footprints of the parts resting on a level (objects, and any other part whose bottom is
        within ``rest_tol`` of it and whose footprint is under ``object_share`` of the level's
        ``area``: a pillow on a mattress, with its bulge), other than the level's own parts."""
        out = [g for y, g in self.feet if lv[0].height - config.rest_tol <= y <= top_y + config.rest_tol]
        if len(self.lo) < 2:
            return out
        own = {int(self.comp[c.faces[0]]) for c in lv}
        f = np.concatenate([c.faces for c in lv])
        x0, z0 = _arr(m, "triangles")[f][:, :, [0, 2]].reshape(-1, 2).min(axis=0)
        x1, z1 = _arr(m, "triangles")[f][:, :, [0, 2]].reshape(-1, 2).max(axis=0)
        lo, hi = self.lo, self.hi
        near = np.flatnonzero(
            (np.abs(lo[:, 1] - top_y) <= config.rest_tol)
            & (hi[:, 1] > top_y + RAY_EPS)
            & (hi[:, 0] > x0)
            & (lo[:, 0] < x1)
            & (hi[:, 2] > z0)
            & (lo[:, 2] < z1)
            & ~self.is_object
        )
        near_parts = [c for c in near.tolist() if c not in own]
        missing = [c for c in near_parts if c not in self._foot]
        self._foot.update(zip(missing, _footprints(m, self.comp, missing), strict=True))
        out += [self._foot[c] for c in near_parts if self._foot[c].area < config.object_share * area]
        return out


def _components(m: trimesh.Trimesh) -> np.ndarray:
    """Connected part per face (the labels :func:`~hsm.regions.loading.prepare_mesh` found, when it has)."""
    p = parts(m)
    if p is not None:
        return p
    n = len(m.faces)
    adj = m.face_adjacency
    g = coo_matrix((np.ones(len(adj), dtype=np.int8), (adj[:, 0], adj[:, 1])), shape=(n, n))
    return connected_components(g, directed=False)[1]


def _objects_on_surfaces(m: trimesh.Trimesh, clusters: ClusterSet, config: RegionConfig) -> _Objects:
    """Which separable parts are objects on a surface of another part (see the module docstring).

    A part is a candidate if it has an upward cluster, is at least ``rest_tol`` and at most
    ``top_clearance`` tall, and does not stand on the object's bottom. It rests on the upward
    clusters of other parts whose height is within ``rest_tol`` of its bottom and whose XZ box
    overlaps half of its own. A candidate resting on the furniture is an object if it is
    free-standing (:func:`_free_standing`), its footprint is under ``object_max_area`` and under
    ``object_share`` of the largest cluster it rests on, and all candidates resting on that cluster
    together cover less than ``object_cover_max`` of it (seat cushions filling a sofa's deck, or a
    mattress, are the surface, not objects on it).
    A candidate resting on an object is an object (a stack of books); one resting on another
    candidate that is no object is tested like one resting on the furniture (a pillow on a cushion).
    Last, an object that carries a part which is no object is structure (a divider under a shelf).
    """
    comp = _components(m)
    k = int(comp.max()) + 1 if len(comp) else 0
    lo, hi = _face_boxes(m)
    clo, chi = np.zeros((0, 3)), np.zeros((0, 3))
    if k:
        by_part, first = _part_faces(m, comp)
        clo = np.minimum.reduceat(np.take(lo, by_part, axis=0), first[:-1], axis=0)
        chi = np.maximum.reduceat(np.take(hi, by_part, axis=0), first[:-1], axis=0)
    out = _Objects(comp, np.zeros(k, dtype=bool), lo=clo, hi=chi)
    ups = np.flatnonzero(clusters.code == 1)
    if k < 2 or len(ups) < 2:
        return out
    starts = clusters.bounds[:-1]
    ulo = np.minimum.reduceat(np.take(lo, clusters.order, axis=0), starts, axis=0)[ups]
    uhi = np.maximum.reduceat(np.take(hi, clusters.order, axis=0), starts, axis=0)[ups]
    ucomp = comp[clusters.order[starts[ups]]]
    uh = clusters.height[ups]
    uarea = clusters.area[ups]
    bottom = float(lo[:, 1].min())  # the mesh's bottom (every vertex is a face's corner)
    tall = chi[:, 1] - clo[:, 1]
    cand = np.zeros(k, dtype=bool)
    cand[ucomp] = True
    cand &= (tall >= config.rest_tol) & (tall <= config.top_clearance) & (clo[:, 1] > bottom + config.rest_tol)
    idx = np.flatnonzero(cand)
    if len(idx) == 0:
        return out
    order: list[int] = idx[np.argsort(clo[idx, 1], kind="stable")].tolist()
    allowed = set(order)
    rests: dict[int, np.ndarray] = {}  # candidate -> indices (into ups) of the clusters it rests on
    small: dict[int, bool] = {}  # free-standing and under object_share of its main support
    box: dict[int, float] = {}
    for c in order:
        sx0, sz0, sx1, sz1 = clo[c, 0], clo[c, 2], chi[c, 0], chi[c, 2]
        own = max((sx1 - sx0) * (sz1 - sz0), 1e-12)
        ox = np.clip(np.minimum(uhi[:, 0], sx1) - np.maximum(ulo[:, 0], sx0), 0, None)
        oz = np.clip(np.minimum(uhi[:, 2], sz1) - np.maximum(ulo[:, 2], sz0), 0, None)
        sup = np.flatnonzero((ucomp != c) & (np.abs(uh - clo[c, 1]) <= config.rest_tol) & (ox * oz >= 0.5 * own))
        if len(sup) == 0:
            continue
        rests[c] = sup
        a = own  # the part's box in XZ: an upper bound of its footprint (books lie square to their shelf)
        box[c] = a
        small[c] = (
            a < config.object_max_area
            and a < config.object_share * float(uarea[sup].max())
            and _free_standing(m, comp, c, clo[c], chi[c], allowed | set(ucomp[sup].tolist()), config)
        )
    on_furniture = [c for c in rests if not cand[ucomp[rests[c]]].any()]
    covered: dict[int, float] = {}
    for c in on_furniture:
        main = int(rests[c][np.argmax(uarea[rests[c]])])
        covered[main] = covered.get(main, 0.0) + box[c]
    for c in on_furniture:
        if small[c]:
            main = int(rests[c][np.argmax(uarea[rests[c]])])
            out.is_object[c] = covered[main] < config.object_cover_max * float(uarea[main])
    for c in order:  # the rest bottom up: stacks, and parts resting on candidates
        if c not in rests or c in on_furniture:
            continue
        out.is_object[c] = bool(out.is_object[ucomp[rests[c]]].any()) or small[c]
    changed = True
    while changed:  # an object carrying something that is no object is structure (a divider under a shelf)
        changed = False
        for c in np.flatnonzero(out.is_object).tolist():
            on_top = (
                (np.abs(clo[:, 1] - chi[c, 1]) <= config.rest_tol)
                & (np.minimum(chi[:, 0], chi[c, 0]) > np.maximum(clo[:, 0], clo[c, 0]))
                & (np.minimum(chi[:, 2], chi[c, 2]) > np.maximum(clo[:, 2], clo[c, 2]))
                & ~out.is_object
            )
            on_top[c] = False
            if on_top.any():
                out.is_object[c] = False
                changed = True
    objs = [c for c in order if out.is_object[c]]
    out.feet = [(float(clo[c, 1]), g) for c, g in zip(objs, _footprints(m, comp, objs), strict=True)]
    return out


def _free_standing(
    m: trimesh.Trimesh,
    comp: np.ndarray,
    c: int,
    lo: np.ndarray,
    hi: np.ndarray,
    allowed: set[int],
    config: RegionConfig,
) -> bool:
    """Whether part ``c`` (box ``lo..hi``) touches no other part above its bottom band, except the
    ``allowed`` ones (what it rests on, other objects): no vertex of another part lies within 2 mm
    of its box above ``lo_y + rest_tol`` (a backrest held by a chair's posts is not free-standing)."""
    key = "_hsm_vertex_comp"
    if key not in m._cache.cache:
        verts = np.asarray(m.vertices).view(np.ndarray)
        vc = np.full(len(verts), -1, dtype=np.int64)
        vc[np.asarray(m.faces).ravel()] = np.repeat(comp, 3)
        order = np.argsort(verts[:, 0], kind="stable")  # vertices by x, to look at a box's slab only
        by_x = np.take(verts, order, axis=0)
        m._cache.cache[key] = (np.take(vc, order), by_x, np.ascontiguousarray(by_x[:, 0]))
    vcomp, v_by_x, xs = m._cache.cache[key]
    pad = 2e-3
    i0, i1 = np.searchsorted(xs, [lo[0] - pad, hi[0] + pad])
    v = v_by_x[i0:i1]
    y0, z0 = lo[1] + config.rest_tol, lo[2] - pad
    inside = (v[:, 0] > lo[0] - pad) & (v[:, 0] < hi[0] + pad) & (v[:, 1] > y0) & (v[:, 1] < hi[1] + pad)
    inside &= (v[:, 2] > z0) & (v[:, 2] < hi[2] + pad)
    others = set(np.unique(vcomp[i0:i1][inside]).tolist()) - {c, -1} - allowed
    return not others


def _footprints(m: trimesh.Trimesh, comp: np.ndarray, cs: list[int]) -> list[shapely.Geometry]:
    """The XZ footprints of parts ``cs`` (``comp``: part per face): the convex hull of each part's
    projection (exact for the boxes, books, cushions and pillows that rest on surfaces; much cheaper
    than the union of its triangles), in one vectorised GEOS call."""
    if not cs:
        return []
    order, bounds = _part_faces(m, comp)
    c = np.asarray(cs, dtype=np.int64)
    count = bounds[c + 1] - bounds[c]
    at = np.arange(int(count.sum())) + np.repeat(bounds[c] - (np.cumsum(count) - count), count)
    faces = np.take(order, at)
    # each part's distinct vertices (a hull of the corners with their repeats is the same, and slower)
    nv = len(m.vertices)
    key = np.unique(np.repeat(np.arange(len(c)), 3 * count) * nv + np.take(np.asarray(m.faces), faces, axis=0).ravel())
    pts = np.take(np.asarray(m.vertices).view(np.ndarray), key % nv, axis=0)[:, [0, 2]]
    offsets = np.r_[0, np.cumsum(np.bincount(key // nv, minlength=len(c)))]
    # the hull of a line through the points is theirs, and a line is far cheaper to build than a multipoint
    lines = shapely.from_ragged_array(shapely.GeometryType.LINESTRING, np.ascontiguousarray(pts), (offsets,))
    return list(shapely.convex_hull(lines))


def _part_faces(m: trimesh.Trimesh, comp: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Faces sorted by part (``comp``: part per face, every label ``0..k-1`` used) and the ``k + 1``
    bounds of each part's slice (cached on the mesh)."""
    key = "_hsm_part_faces"
    if key not in m._cache.cache:
        order = np.argsort(comp, kind="stable")
        m._cache.cache[key] = (order, np.searchsorted(comp[order], np.arange(int(comp.max()) + 2)))
    order, bounds = m._cache.cache[key]
    return order, bounds


# --- surfaces ---------------------------------------------------------------


def _triangle_polygons(xz: np.ndarray) -> np.ndarray:
    """Triangles ``(n, 3, 2)`` (metres) as shapely polygons, as ``shapely.polygons(xz)`` makes them
    (rings closed on their first corner), built from one ragged array (about twice as fast)."""
    n = len(xz)
    rings = np.ascontiguousarray(np.concatenate([xz, xz[:, :1]], axis=1)).reshape(-1, 2)
    return np.asarray(
        shapely.from_ragged_array(shapely.GeometryType.POLYGON, rings, (np.arange(0, 4 * n + 1, 4), np.arange(n + 1)))
    )


def _tri_shapes(m: trimesh.Trimesh, faces: np.ndarray, coverage: bool = True) -> shapely.Geometry:
    """Union of the XZ projections of ``faces``.

    A planar cluster's triangles form a coverage, whose union is cheap; if the
    result does not keep the summed area (overlaps), the general union is used.
    """
    xz = np.take(_arr(m, "triangles"), faces, axis=0)[:, :, [0, 2]]
    e1, e2 = xz[:, 1] - xz[:, 0], xz[:, 2] - xz[:, 0]
    a2 = np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    big = a2 > 1e-14
    if not big.all():
        xz, a2 = np.compress(big, xz, axis=0), np.compress(big, a2)
    if len(xz) == 0:
        return shapely.Polygon()
    polys = _triangle_polygons(xz)
    if len(polys) == 1:
        return polys[0]
    total = float(a2.sum()) / 2
    if not coverage:
        return shapely.make_valid(shapely.union_all(polys))
    try:
        u = shapely.coverage_union_all(polys)
        if u.is_valid and abs(u.area - total) <= 1e-9 + 1e-6 * total:
            return u
    except shapely.errors.GEOSException:
        pass
    return shapely.make_valid(shapely.union_all(polys))


def _surfaces(
    m: trimesh.Trimesh, clusters: ClusterSet, objects: _Objects, config: RegionConfig, dropped: list[_Drop] | None
) -> list[_Candidate]:
    """Connected upward surfaces per height level, minus what rests on them."""
    all_ups = clusters.of("up")
    for c in all_ups if dropped is not None else ():
        if objects.owns(c) and c.area >= LISTED_AREA:
            _note(
                dropped,
                _tri_shapes(m, c.faces),
                c.height,
                "object_on_surface",
                "the top of a separate part resting on a surface (an object on it, not the furniture)",
            )
    ups = sorted((c for c in all_ups if not objects.owns(c)), key=lambda c: (c.height, c.index))
    downs = clusters.of("down")
    face_label = np.empty(len(m.faces), dtype=np.int64)
    face_label[clusters.order] = np.repeat(np.arange(len(clusters)), np.diff(clusters.bounds))
    levels: list[list[Cluster]] = []
    for c in ups:
        if levels and c.height - levels[-1][0].height <= config.level_tol:  # no chaining of small steps
            levels[-1].append(c)
        else:
            levels.append([c])
    out: list[_Candidate] = []
    smallest = max(config.min_area, config.min_width**2 * (1 - 1e-9), config.fragment_area)
    for lv in levels:
        area = sum(c.area for c in lv)
        h = max(c.height for c in lv)  # what stands on it rests on its highest part (burners on a cooktop)
        top_y = max(c.y_range[1] for c in lv)
        if area < smallest:  # cannot hold a region: skip the polygon work
            if area >= LISTED_AREA and dropped is not None:
                g = _tri_shapes(m, lv[0].faces) if len(lv) == 1 else _union_clusters(m, lv)
                for p in polygons(g):
                    why: Reason = "fragment" if p.area < config.fragment_area else "narrow"
                    _note(dropped, p, h, why, _why(why, p, config))
            continue
        if dropped is None and _too_narrow(m, lv, config.min_width):
            continue
        faces, shape, merged = _level_shape(m, lv, downs, top_y, objects, config, dropped)
        shape = _cut_low_cover(m, shape, h, top_y, config, dropped, face_label)
        for poly in polygons(shape):
            _keep_or_drop(poly, h, top_y, faces if merged else None, config, dropped, out)
    return out


def _too_narrow(m: trimesh.Trimesh, lv: list[Cluster], width: float) -> bool:
    """Whether no ``width`` square (metres) fits in the convex hull of the level's faces in XZ: its
    minimum rectangle is narrower. Every surface made of the level (gaps closed, parts cut out) lies
    in that hull, so it can hold no region; only the list of rejected candidates needs its work."""
    f = np.concatenate([c.faces for c in lv]) if len(lv) > 1 else lv[0].faces
    if len(f) == 0:
        return True
    rect = min_rectangle(np.take(_arr(m, "triangles"), f, axis=0)[:, :, [0, 2]].reshape(-1, 2))
    return rectangle_sides(rect)[0] < width - 1e-6


def _level_shape(
    m: trimesh.Trimesh,
    lv: list[Cluster],
    downs: list[Cluster],
    top_y: float,
    objects: _Objects,
    config: RegionConfig,
    dropped: list[_Drop] | None,
) -> tuple[shapely.Geometry, shapely.Geometry, bool]:
    """The level's upward faces in XZ, and its surface: minus what rests on it, gaps closed.

    Returns ``(faces, surface, merged)``; ``merged`` tells whether gaps were filled. Undersides from
    0.5 mm below a cluster (coplanar contact; not the board's own underside) to ``contact_tol``
    above the level's top rest on it: their footprint is cut out of that cluster only, so a thin
    cushion on a seat or a basin on a tub floor keeps its own top while the walls standing on the
    floor are cut out. Parts resting on the level (:meth:`_Objects.resting_on`) are cut out too.
    Then gaps of at most ``gap_merge`` are filled where nothing rises through them (:func:`_gap_fill`).
    """
    lo = min(c.height for c in lv)
    faces = _tri_shapes(m, lv[0].faces) if len(lv) == 1 else _union_clusters(m, lv)
    resting = [d for d in downs if lo - 1e-3 <= d.height <= top_y + config.contact_tol]
    feet = objects.resting_on(m, lv, top_y, faces.area, config)
    shape = faces
    if resting:
        groups: dict[int, list[Cluster]] = {}
        for c in lv:  # clusters cut by the same undersides share one cut
            key = sum(1 << k for k, d in enumerate(resting) if d.height >= c.height - 5e-4)
            groups.setdefault(key, []).append(c)
        if len(groups) == 1:
            ds = [d for k, d in enumerate(resting) if next(iter(groups)) >> k & 1]
            if ds:
                shape = faces.difference(shapely.union_all([_tri_shapes(m, d.faces) for d in ds]))
        else:
            pieces = []
            for key, cs in groups.items():
                u = _tri_shapes(m, cs[0].faces) if len(cs) == 1 else _union_clusters(m, cs)
                ds = [d for k, d in enumerate(resting) if key >> k & 1]
                if ds:
                    u = u.difference(shapely.union_all([_tri_shapes(m, d.faces) for d in ds]))
                pieces.append(u)
            shape = shapely.union_all(pieces)
    if feet:
        kept = shape.difference(shapely.union_all(feet))
        if dropped is not None:
            _note(dropped, shape.difference(kept), lv[0].height, "covered", "a separate part rests on it")
        shape = kept
    fill = _gap_fill(m, shape, faces, top_y, config)
    if not fill.is_empty:
        shape = shapely.union_all([shape, fill])
    return faces, shape, not fill.is_empty


def _gap_fill(
    m: trimesh.Trimesh, shape: shapely.Geometry, faces: shapely.Geometry, top_y: float, config: RegionConfig
) -> shapely.Geometry:
    """The gaps of at most ``gap_merge`` in ``shape`` outside ``faces`` that are open air
    (:func:`hsm.regions.rule.gap_fill` with :func:`open_gaps`)."""
    return gap_fill(shape, config.gap_merge, lambda gaps: open_gaps(m, gaps, top_y, config), faces)


def open_gaps(
    m: trimesh.Trimesh, gaps: list[shapely.Polygon], y: float, config: RegionConfig
) -> list[shapely.Geometry]:
    """The part of each gap (XZ polygon) above height ``y`` (metres) through which nothing of ``m`` rises
    in the ``t_clear`` above it: a vertical ray from inside it meets nothing within ``t_clear`` and does
    not start inside a part, and it keeps ``gap_merge`` away from every face crossing the height
    ``y + t_clear / 2`` (a board standing in the gap, a cushion at its end; the pieces left are tested
    by a ray again). Gaps under 1 cm² (seams, corners) are open without a test."""
    out: list[shapely.Geometry] = [g if g.area < 1e-4 else shapely.Polygon() for g in gaps]
    todo = [k for k, g in enumerate(gaps) if g.area >= 1e-4]
    if not todo:
        return out
    ok = _open_rays(m, [gaps[k] for k in todo], y, config)
    todo = [k for k, good in zip(todo, ok, strict=True) if good]
    if not todo:
        return out
    plane = y + config.t_clear / 2
    lo, hi = _face_boxes(m)
    x0, z0, x1, z1 = shapely.union_all([gaps[k] for k in todo]).buffer(config.gap_merge + 1e-3).bounds
    sel = np.flatnonzero(
        (lo[:, 1] < plane) & (hi[:, 1] > plane) & (hi[:, 0] > x0) & (lo[:, 0] < x1) & (hi[:, 2] > z0) & (lo[:, 2] < z1)
    )
    segs = np.zeros((0, 2, 3))
    if len(sel):
        segs = _section(m, plane, sel)
    if len(segs) == 0:
        for k in todo:
            out[k] = gaps[k]
        return out
    lines = shapely.linestrings(segs[:, :, [0, 2]])
    tree = shapely.STRtree(lines)
    recheck: list[tuple[int, shapely.Polygon]] = []
    for k in todo:
        near = tree.query(gaps[k], predicate="dwithin", distance=config.gap_merge)
        if not len(near):
            out[k] = gaps[k]
            continue
        zone = shapely.union_all(shapely.buffer(lines[near], config.gap_merge, quad_segs=2))
        recheck += [(k, p) for p in polygons(gaps[k].difference(zone)) if p.area > 1e-8]
    if recheck:
        good = _open_rays(m, [p for _, p in recheck], y, config)
        for (k, p), g in zip(recheck, good, strict=True):
            if g:
                out[k] = p if out[k].is_empty else shapely.union_all([out[k], p])
    return out


def _open_rays(m: trimesh.Trimesh, pieces: list[shapely.Polygon], y: float, config: RegionConfig) -> np.ndarray:
    """Whether a vertical ray from inside each piece, just above ``y``, meets nothing within ``t_clear``
    and does not start inside a part (its first hit is no face seen from behind)."""
    pts = np.array([[q.x, q.y] for q in (p.representative_point() for p in pieces)])
    origins = np.column_stack([pts[:, 0], np.full(len(pts), y + RAY_EPS), pts[:, 1]])
    d, f = _first_hits(m, origins, 1)
    return np.asarray((d >= config.t_clear) & ~((f >= 0) & (_arr(m, "face_normals")[np.maximum(f, 0), 1] > 0)))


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


@dataclass
class _PlainMesh:
    """What :func:`trimesh.intersections.mesh_plane` reads of a mesh, as plain arrays (a
    :class:`trimesh.Trimesh` checks its cache on every access)."""

    vertices: np.ndarray
    faces: np.ndarray


def _section(m: trimesh.Trimesh, y: float, faces: np.ndarray) -> np.ndarray:
    """Segments ``(k, 2, 3)`` where the horizontal plane at height ``y`` (metres) cuts ``faces``:
    :func:`trimesh.intersections.mesh_plane` on the plain arrays, with the vertices' heights above
    the plane given (the same numbers it computes)."""
    key = "_hsm_plain"
    if key not in m._cache.cache:
        m._cache.cache[key] = _PlainMesh(np.asarray(m.vertices).view(np.ndarray), np.asarray(m.faces).view(np.ndarray))
    plain: _PlainMesh = m._cache.cache[key]
    dots = plain.vertices[:, 1] - y
    return np.asarray(
        trimesh.intersections.mesh_plane(plain, [0.0, 1.0, 0.0], [0.0, y, 0.0], local_faces=faces, cached_dots=dots)
    )


def _arr(m: trimesh.Trimesh, name: str) -> np.ndarray:
    """``m.triangles`` or ``m.face_normals`` as a plain array, looked up once (trimesh checks its cache
    on every access, which adds up over hundreds of calls); kept in the mesh's cache, so any change to
    the mesh drops it."""
    key = "_hsm_" + name
    if key not in m._cache.cache:
        m._cache.cache[key] = np.asarray(getattr(m, name))
    return m._cache.cache[key]


def _face_boxes(m: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    """Per-face axis-aligned bounds ``(lo, hi)``, each ``(n, 3)`` metres (cached on the mesh)."""
    key = "_hsm_face_boxes"
    if key not in m._cache.cache:
        t = _arr(m, "triangles")
        a, b, c = t[:, 0], t[:, 1], t[:, 2]
        m._cache.cache[key] = (np.minimum(np.minimum(a, b), c), np.maximum(np.maximum(a, b), c))
    return m._cache.cache[key]


def _cut_low_cover(
    m: trimesh.Trimesh,
    shape: shapely.Geometry,
    h: float,
    top_y: float,
    config: RegionConfig,
    dropped: list[_Drop] | None,
    face_label: np.ndarray,
) -> shapely.Geometry:
    """``shape`` minus the XZ footprint of faces reaching into the ``t_clear`` layer just above it.

    Whatever lies less than ``t_clear`` above a surface (a pillow on a mattress, a duvet sunk into
    it, the planks over a table's frame) leaves no room there (``covered``); vertical faces have no
    footprint, and faces that only touch the layer's bottom are left out. What is left inside the
    gaps (at most ``gap_merge``) between upward faces in that layer is ``seen_through_gap``.
    """
    if shape.is_empty or config.t_clear <= 0:
        return shape
    # only where a region could be (a piece that holds a min_width square): the section is not cheap
    alive = [p for p in polygons(shape) if p.area >= config.min_area and _holds_square(p, config.min_width)]
    solid = _rising_solids(m, shapely.union_all(alive), top_y) if alive else shapely.Polygon()
    if not solid.is_empty:
        cut = shape.difference(solid)
        if dropped is not None:
            _note(dropped, shape.difference(cut), h, "covered", "a solid part rises through it")
        shape = cut
        if shape.is_empty:
            return shape
    lo, hi = _face_boxes(m)
    x0, z0, x1, z1 = shape.bounds
    sel = np.flatnonzero(
        (hi[:, 1] > top_y + RAY_EPS)
        & (lo[:, 1] < top_y + config.t_clear)
        & (hi[:, 0] > x0)
        & (lo[:, 0] < x1)
        & (hi[:, 2] > z0)
        & (lo[:, 2] < z1)
    )
    if len(sel) == 0:
        return shape
    sel = sel[np.abs(np.take(_arr(m, "face_normals")[:, 1], sel)) > 1e-3]
    if len(sel) == 0:
        return shape
    xz = np.take(_arr(m, "triangles"), sel, axis=0)[:, :, [0, 2]]
    e1, e2 = xz[:, 1] - xz[:, 0], xz[:, 2] - xz[:, 0]
    ok = np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) > 1e-14
    xz, sel = np.compress(ok, xz, axis=0), np.compress(ok, sel)
    shapely.prepare(shape)
    # a corner strictly inside the shape is a hit; all three strictly inside one convex hole of it (the
    # footprint of what rests there), a miss; only the others need the exact test
    hit = shapely.contains_xy(shape, xz[:, :, 0].ravel(), xz[:, :, 1].ravel()).reshape(-1, 3).any(axis=1)
    rest_idx = np.flatnonzero(~hit)
    for hole in _convex_holes(shape) if len(rest_idx) else ():
        rx = np.take(xz, rest_idx, axis=0)
        inside = shapely.contains_xy(hole, rx[:, :, 0].ravel(), rx[:, :, 1].ravel()).reshape(-1, 3).all(axis=1)
        rest_idx = rest_idx[~inside]
    if len(rest_idx):
        hit[rest_idx] = shapely.intersects(shape, _triangle_polygons(np.take(xz, rest_idx, axis=0)))
    if not hit.any():
        return shape
    polys = _triangle_polygons(np.compress(hit, xz, axis=0))
    hit_idx = np.flatnonzero(hit)
    out = shape.difference(_union_by_cluster(polys, face_label[sel[hit_idx]]))
    if dropped is not None:
        _note(
            dropped, shape.difference(out), h, "covered", f"geometry less than {config.t_clear * 100:.0f} cm above it"
        )
    up = _arr(m, "face_normals")[sel[hit_idx], 1] >= config.t_hzn  # among the hits
    if not up.any() or config.gap_merge <= 0:
        return out
    planks = _union_by_cluster(polys[up], face_label[sel[hit_idx[up]]])
    closed = close(planks, config.gap_merge, force=True)
    keep = []
    for p in polygons(out):
        if p.difference(closed).area <= 0.1 * p.area:
            if dropped is None:
                continue
            dy = float(np.median(_arr(m, "triangles")[sel[hit_idx[up]]][:, :, 1])) - h
            _note(
                dropped,
                p,
                h,
                "seen_through_gap",
                f"seen only through gaps of at most {config.gap_merge * 100:.0f} cm in the surface "
                f"{dy * 100:.1f} cm above it",
            )
        else:
            keep.append(p)
    return shapely.union_all(keep) if keep else shapely.Polygon()


def _convex_holes(shape: shapely.Geometry) -> list[shapely.Polygon]:
    """The holes of ``shape`` that are convex and hold no other piece of it (a triangle with its
    corners strictly inside one lies in it, off the shape), prepared for point tests."""
    pieces = polygons(shape)
    inner = None
    out = []
    for p in pieces:
        for ring in p.interiors:
            hole = shapely.Polygon(ring)
            if hole.area <= 0 or not shapely.equals(hole, hole.convex_hull):
                continue
            if len(pieces) > 1:
                if inner is None:  # a point inside each piece: a piece within a hole has its point there
                    inner = shapely.get_coordinates(shapely.point_on_surface(np.asarray(pieces, dtype=object)))
                if shapely.contains_xy(hole, inner[:, 0], inner[:, 1]).any():
                    continue
            shapely.prepare(hole)
            out.append(hole)
    return out


def _has_loop(segs: np.ndarray) -> bool:
    """Whether segments ``(k, 2, 2)`` (snapped to 7 decimals) close a loop: a graph with a cycle has
    more edges than nodes minus components (a wall's straight section never does). Sections are
    small: a union-find over the edges stops at the first one inside a component."""
    if len(segs) < 3:
        return False
    q = np.rint(segs.reshape(-1, 2) * 1e7).astype(np.int64) + (1 << 31)  # the snapped values, exactly
    if len(segs) > 4096 or q.min() < 0 or q.max() >= 1 << 32:
        nodes, inv = np.unique(segs.reshape(-1, 2), axis=0, return_inverse=True)
        e = inv.reshape(-1, 2)
        g = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(len(nodes), len(nodes)))
        return len(e) > len(nodes) - connected_components(g, directed=False)[0]
    inv = np.unique((q[:, 0] << 32) | q[:, 1], return_inverse=True)[1]
    parent = list(range(int(inv.max()) + 1))

    def root(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in inv.reshape(-1, 2).tolist():
        ra, rb = root(a), root(b)
        if ra == rb:  # an edge within a component (a repeated edge too): a cycle
            return True
        parent[ra] = rb
    return False


def _holds_square(p: shapely.Polygon, width: float) -> bool:
    """Whether a ``width`` square fits somewhere in ``p`` (an erosion by half of it, mitred)."""
    with np.errstate(divide="ignore", invalid="ignore"):  # GEOS on slivers: harmless float flags
        return width <= 0 or not p.buffer(-width / 2, join_style="mitre").is_empty


def _rising_solids(m: trimesh.Trimesh, shape: shapely.Geometry, top_y: float) -> shapely.Geometry:
    """XZ cross-section, 2 mm above a surface, of the solid parts that rise through its inside (a
    stool's post through its foot plate; vertical faces have no footprint).

    The section of the faces near the surface (within 5 cm of its box) is cut into cells, and a cell
    wholly inside the surface counts if it lies inside an odd number of the section's loops
    (even-odd, in the plane). Walls along or across the surface's edge are left to the other cuts.
    Only sections reaching inside with at least 4 cm of outline (not the bumps of a worn top) are
    looked at. Open or single-sided parts give no closed cell and are not cut.
    """
    y = top_y + 2 * RAY_EPS
    lo, hi = _face_boxes(m)
    x0, z0, x1, z1 = shape.bounds
    pad = 0.05
    sel = np.flatnonzero(
        (lo[:, 1] < y)
        & (hi[:, 1] > y)
        & (hi[:, 0] > x0 - pad)
        & (lo[:, 0] < x1 + pad)
        & (hi[:, 2] > z0 - pad)
        & (lo[:, 2] < z1 + pad)
    )
    if len(sel) < 3:
        return shapely.Polygon()
    segs = _section(m, y, sel)
    if len(segs) < 3:
        return shapely.Polygon()
    inner = shape.buffer(-1e-3)
    if inner.is_empty:
        return shapely.Polygon()
    shapely.prepare(inner)
    xz = np.round(segs[:, :, [0, 2]], 7)  # snapped, so the pieces of a section meet
    ends = xz.reshape(-1, 2)
    inside = shapely.contains_xy(inner, ends[:, 0], ends[:, 1]).reshape(-1, 2).all(axis=1)
    if np.linalg.norm(xz[inside, 1] - xz[inside, 0], axis=1).sum() < 0.04 or not _has_loop(xz[inside]):
        return shapely.Polygon()
    noded = shapely.union_all(shapely.linestrings(xz))
    cells = [c for c in polygons(shapely.polygonize(list(getattr(noded, "geoms", [noded])))) if c.area > 1e-8]
    cells = [c for c in cells if inner.contains(c)]  # wholly inside: a post, not a wall at the edge
    if not cells:
        return shapely.Polygon()
    pts = np.array([[q.x, q.y] for q in (c.representative_point() for c in cells)])
    a, b = xz[:, 0], xz[:, 1]  # even-odd in the plane: a ray towards +x crosses the section's loops
    crosses = (a[None, :, 1] > pts[:, None, 1]) != (b[None, :, 1] > pts[:, None, 1])
    dz = np.where(np.abs(b[:, 1] - a[:, 1]) > 1e-15, b[:, 1] - a[:, 1], 1e-15)
    x_at = a[None, :, 0] + (pts[:, None, 1] - a[None, :, 1]) * ((b[:, 0] - a[:, 0]) / dz)[None, :]
    odd = ((crosses & (x_at > pts[:, None, 0])).sum(axis=1) % 2) == 1
    solid = [c for c, ok in zip(cells, odd, strict=True) if ok]
    return shapely.union_all(solid) if solid else shapely.Polygon()


def _keep_or_drop(
    poly: shapely.Polygon,
    h: float,
    top_y: float,
    faces: shapely.Geometry | None,
    config: RegionConfig,
    dropped: list[_Drop] | None,
    out: list[_Candidate],
) -> None:
    """Keep the usable parts of ``poly`` (:func:`hsm.regions.rule.usable_parts`); report it when it has none."""
    parts, why = usable_parts(poly, config, faces)
    if why is not None:
        if dropped is None:
            return
        if faces is not None and why == "narrow":  # a merge across gaps that was undone: report the pieces
            for piece in polygons(poly.intersection(faces)):
                _note(
                    dropped,
                    piece,
                    h,
                    "fragment" if piece.area < config.fragment_area else "narrow",
                    _why("fragment" if piece.area < config.fragment_area else "narrow", piece, config),
                )
        else:
            _note(dropped, poly, h, why, _why(why, poly, config))
        return
    for part in parts:
        part = part.simplify(1e-5)
        out.append(_Candidate(h, part if part.is_valid else shapely.make_valid(part), top_y, faces))


# --- dividers ---------------------------------------------------------------


@dataclass
class _Dividers:
    """Vertical planar surfaces as arrays (``k`` of them), in XZ."""

    u: np.ndarray  # (k, 2) unit in-plane horizontal direction
    n: np.ndarray  # (k, 2) unit plane normal
    offset: np.ndarray  # (k,) plane position along n, metres
    s0: np.ndarray  # (k,) extent along u, metres
    s1: np.ndarray
    y0: np.ndarray  # (k,) vertical extent, metres
    y1: np.ndarray


def _dividers(m: trimesh.Trimesh, clusters: ClusterSet) -> _Dividers:
    """The vertical clusters as :class:`_Dividers` (in cluster order), from the cluster arrays."""
    idx = np.flatnonzero(clusters.code == ORIENTATIONS.index("vertical"))
    k = len(idx)
    if k == 0:
        z = np.zeros(0)
        return _Dividers(np.zeros((0, 2)), np.zeros((0, 2)), z, z, z, z, z)
    n = clusters.normal[idx][:, [0, 2]]
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    u = np.column_stack([-n[:, 1], n[:, 0]])
    count = clusters.bounds[idx + 1] - clusters.bounds[idx]
    at = np.arange(int(count.sum())) + np.repeat(clusters.bounds[idx] - (np.cumsum(count) - count), count)
    faces = np.take(clusters.order, at)
    lab = np.repeat(np.repeat(np.arange(k), count), 3)
    pts = np.take(_arr(m, "triangles"), faces, axis=0).reshape(-1, 3)[:, [0, 2]]
    su = np.einsum("ij,ij->i", pts, np.take(u, lab, axis=0))
    starts = 3 * (np.cumsum(count) - count)
    s0, s1 = np.minimum.reduceat(su, starts), np.maximum.reduceat(su, starts)
    w = np.einsum("ij,ij->i", pts, np.take(n, lab, axis=0))
    off = np.bincount(lab, weights=w, minlength=k) / np.bincount(lab, minlength=k)
    return _Dividers(u, n, off, s0, s1, clusters.ymin[idx].astype(float), clusters.ymax[idx].astype(float))


def _cut_dividers(
    m: trimesh.Trimesh,
    cands: list[_Candidate],
    clusters: ClusterSet,
    config: RegionConfig,
    dropped: list[_Drop] | None,
) -> list[_Candidate]:
    """Split surfaces along vertical surfaces that stand on them and span ``t_seg`` of their extent."""
    if not cands:
        return []
    d = _dividers(m, clusters)
    out: list[_Candidate] = []
    todo = [(c, 0) for c in cands]
    while todo:  # a piece is checked again: a divider may span 80 % of a piece but not of the whole
        cand, depth = todo.pop(0)
        cuts = _cut_lines(cand, d, config) if depth < 4 else []
        if not cuts:
            out.append(cand)
            continue
        pieces: list[_Candidate] = []
        for poly in polygons(cand.shape.difference(shapely.union_all(cuts))):
            _keep_or_drop(poly, cand.height, cand.top_y, cand.faces, config, dropped, pieces)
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


def _first_hits(
    m: trimesh.Trimesh, origins: np.ndarray, axis: int, sign: float = 1.0, faces: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Distance along each ray from ``origins`` along ``sign`` × axis ``axis`` to its first hit
    (``inf`` when it escapes) and the face hit (-1 when none) (:mod:`hsm.regions.rays`; kept on the mesh)."""
    key = "_hsm_axis_rays"
    if key not in m._cache.cache:
        m._cache.cache[key] = AxisRays(_arr(m, "triangles"), _face_boxes(m), _edge_neighbors(m))
    caster: AxisRays = m._cache.cache[key]
    return caster.first_hits(origins, axis, sign, faces)


def _edge_neighbors(m: trimesh.Trimesh) -> np.ndarray:
    """``(n, 3)``: the face across the edge opposite each corner of each face (-1 for an edge that is
    not shared by exactly two faces), from the face adjacency."""
    f = np.asarray(m.faces)
    out = np.full((len(f), 3), -1, dtype=np.int64)
    adj, edges = np.asarray(m.face_adjacency), np.asarray(m.face_adjacency_edges)
    if len(adj):
        u, v = edges[:, 0], edges[:, 1]
        for j in (0, 1):
            fj = np.take(f, adj[:, j], axis=0)
            off0 = (fj[:, 0] != u) & (fj[:, 0] != v)
            off1 = (fj[:, 1] != u) & (fj[:, 1] != v)
            corner = np.where(off0, 0, np.where(off1, 1, 2))  # the corner off the shared edge
            out[adj[:, j], corner] = adj[:, 1 - j]
    return out


def _clearances(
    m: trimesh.Trimesh, cands: list[_Candidate], config: RegionConfig, dropped: list[_Drop] | None
) -> list[tuple[_Candidate, float, bool]]:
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
    origins = np.concatenate(
        [
            np.column_stack([p[:, 0], np.full(len(p), c.top_y + RAY_EPS), p[:, 1]])
            for (p, _), c in zip(grids, cands, strict=True)
        ]
    )
    dist = _first_hits(m, origins, 1)[0]
    splits = np.cumsum([len(p) for p, _ in grids])[:-1]
    out: list[tuple[_Candidate, float, bool]] = []
    pending: list[tuple[_Candidate, np.ndarray, float]] = []
    for c, (p, step), d in zip(cands, grids, np.split(dist, splits), strict=True):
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
        for (c, _, clr), ok in zip(pending, _open_sides(m, pending, config), strict=True):
            if ok:
                out.append((c, clr, False))
            else:
                _note(
                    dropped,
                    c.shape,
                    c.height,
                    "covered",
                    "enclosed on every side (inside a closed cabinet or drawer)",
                )
    else:
        out += [(c, clr, False) for c, _, clr in pending]
    return out


def _covered(
    c: _Candidate,
    p: np.ndarray,
    d: np.ndarray,
    config: RegionConfig,
    dropped: list[_Drop] | None,
    pending: list[tuple[_Candidate, np.ndarray, float]],
) -> None:
    """Clearance of a covered surface from its free heights ``d`` (metres); drop it when too low."""
    clr = float(np.quantile(d[np.isfinite(d)], config.clearance_quantile)) + RAY_EPS + (c.top_y - c.height)
    if clr < config.t_clear:
        _note(
            dropped,
            c.shape,
            c.height,
            "covered",
            f"clearance {clr * 100:.1f} cm below {config.t_clear * 100:.0f} cm",
        )
    else:
        pending.append((c, p, clr))


def _split_by_cover(
    c: _Candidate, covered_pts: np.ndarray, step: float, config: RegionConfig, dropped: list[_Drop] | None
) -> tuple[list[_Candidate], list[_Candidate]]:
    """Covered and open parts of a surface from the grid cells of its covered rays."""
    h = step / 2
    cells = shapely.box(covered_pts[:, 0] - h, covered_pts[:, 1] - h, covered_pts[:, 0] + h, covered_pts[:, 1] + h)
    cover = shapely.coverage_union_all(cells)
    under: list[_Candidate] = []
    open_: list[_Candidate] = []
    for g in polygons(c.shape.intersection(cover)):
        _keep_or_drop(g, c.height, c.top_y, c.faces, config, dropped, under)
    for g in polygons(c.shape.difference(cover)):
        _keep_or_drop(g, c.height, c.top_y, c.faces, config, dropped, open_)
    return under, open_


def _open_sides(
    m: trimesh.Trimesh, pending: list[tuple[_Candidate, np.ndarray, float]], config: RegionConfig
) -> list[bool]:
    """Whether each surface can be reached sideways: ±X or ±Z rays from above it mostly escape (each
    surface's rays start at one height: only faces spanning one of those heights can stop any)."""
    origins, owner = [], []
    for k, (c, p, clr) in enumerate(pending):
        sel = p[:: max(1, len(p) // 48)]
        y = c.top_y + min(clr / 2, 0.1)
        origins.append(np.column_stack([sel[:, 0], np.full(len(sel), y), sel[:, 1]]))
        owner.append(np.full(len(sel), k))
    o, who = np.concatenate(origins), np.concatenate(owner)
    lo, hi = _face_boxes(m)
    ys = np.unique(o[:, 1])
    faces = np.flatnonzero(np.searchsorted(ys, lo[:, 1], side="left") < np.searchsorted(ys, hi[:, 1], side="right"))
    tot = np.bincount(who, minlength=len(pending))
    share = np.zeros((len(pending), 4))
    for j, (axis, sign) in enumerate(((0, 1.0), (0, -1.0), (2, 1.0), (2, -1.0))):
        esc = np.isinf(_first_hits(m, o, axis, sign, faces)[0])
        share[:, j] = np.bincount(who, weights=esc, minlength=len(pending)) / np.maximum(tot, 1)
    ok = np.asarray(share >= config.open_share).any(axis=1)
    return [bool(v) for v in np.atleast_1d(ok).tolist()]


def _drop_low_steps(
    m: trimesh.Trimesh,
    regions: list[tuple[_Candidate, float, bool]],
    objects: _Objects,
    config: RegionConfig,
    dropped: list[_Drop] | None,
) -> list[tuple[_Candidate, float, bool]]:
    """Drop the ``low_step`` s among the regions (:func:`hsm.regions.rule.low_step_flags`). The
    object's footprint box, per region, is that of the parts whose boxes meet the region's (so
    stray bits elsewhere in the file do not count)."""
    lo_all, hi_all = _face_boxes(m)
    y0, y1 = lo_all[:, 1].min(), hi_all[:, 1].max()  # the mesh's bounds (every vertex is a face's corner)
    feet = []
    for c, _, _ in regions:
        x0, z0, x1, z1 = c.shape.bounds
        lo, hi = objects.lo, objects.hi
        near = (hi[:, 0] >= x0) & (lo[:, 0] <= x1) & (hi[:, 2] >= z0) & (lo[:, 2] <= z1)
        if not near.any():
            near[:] = True
        a, b = lo[near].min(axis=0), hi[near].max(axis=0)
        feet.append(float((b[0] - a[0]) * (b[2] - a[2])))
    flags = low_step_flags(
        [c.height for c, _, _ in regions],
        [c.shape.area for c, _, _ in regions],
        [top for _, _, top in regions],
        float(y0),
        float(y1),
        feet,
        config,
    )
    out = []
    for r, low in zip(regions, flags, strict=True):
        if low:
            c = r[0]
            _note(
                dropped,
                c.shape,
                c.height,
                "low_step",
                f"{(c.height - y0) * 100:.0f} cm above the object's bottom (under "
                f"{config.low_step * 100:.0f} cm) and not a bottom shelf",
            )
        else:
            out.append(r)
    return out


def _region(rid: str, c: _Candidate, clearance: float, is_top: bool) -> ExtractedRegion:
    poly = shapely.geometry.polygon.orient(c.shape, 1.0)
    ext = _ring(poly.exterior)
    holes = [_ring(r) for r in poly.interiors]
    return ExtractedRegion(
        id=rid,
        height=float(c.height),
        polygon=ext,
        holes=holes,
        area=float(poly.area),
        clearance=float(clearance),
        is_top=bool(is_top),
    )

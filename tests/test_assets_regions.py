"""Every category's analytic support regions, checked against its mesh by ray casts.

Independent of :func:`hsm.assets.base.surface_regions` and of the extractor:
vertical rays through the built mesh check that (1) each region's surface
is really there, (2) the space above it is free up to its clearance (and at
least 5 cm everywhere), (3) top regions are open to the sky and covered
regions covered (the 30 % / 70 % rule), (4) regions follow the size rule,
and (5) no usable flat surface of the mesh is missing from the regions.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
import shapely

from hsm import categories as cats
from hsm.assets.base import SURFACE_RULE
from hsm.assets.procedural import generate

sys.path.insert(0, str(Path(__file__).resolve().parent))
from asset_sample import category_params  # noqa: E402

EPS = 1e-3
"""Rays start this far above (metres) the surface they test."""
LEVEL = SURFACE_RULE.level_tol + 1e-3
"""A region's faces may lie this far below its height (a 1 mm cushion on its seat is one level)."""
SEAM = SURFACE_RULE.seam / 2
"""Seams narrower than ``SURFACE_RULE.seam`` inside a region are part of it (metres)."""
KNOWN = {
    "piano": "black keys 1.2 cm wide fall between the 2.5 cm grid points of this check",
    "exercise_bike": "thin tubes fall between the 2.5 cm grid points of this check",
}
"""Categories where this check and the analytic regions disagree, with the reason (strict xfail)."""
_GRID = "separators or stock thinner than this check's 2.5 cm grid: free points on both sides look like a 5 cm patch"
_ORGANIC = "foliage and bent tubes: points between curved parts look free to this check's 2.5 cm grid"
_THIN_COVER = ("a low part covers only an edge strip of the region, so the region's clearance (the lowest cover) "
               "is below every point this check samples")
KNOWN_MISSING = {n: _GRID for n in (
    "library_shelf", "grand_piano", "digital_piano", "weight_bench", "dumbbell_rack", "wine_rack", "vending_machine",
    "commercial_range", "desk_fan", "wine_fridge", "umbrella_stand", "chess_set", "lathe", "letter_tray",
    "shoe_display", "plate_rack", "claw_machine", "stair_climber")}
KNOWN_MISSING.update({n: _ORGANIC for n in ("indoor_tree", "palm", "bonsai")})
KNOWN_REAL = {n: _THIN_COVER for n in (
    "harp", "china_cabinet", "buffet_counter", "salad_bar", "dentist_chair", "dollhouse", "bonsai", "loom",
    "drill_press", "elliptical", "stair_climber", "claw_machine", "gondola_shelving", "wall_shelving", "display_table",
    "deli_counter", "coffee_maker")}
KNOWN_REAL["play_tent"] = "the tent panels slope up from the floor: one clearance, their lowest, under them"
KNOWN_REAL["record_player"] = "the tonearm, a thin tilted rod, passes within 5 cm of the platter between the samples"


def _params(test: str):
    if test == "real":
        return category_params(KNOWN_REAL)
    return category_params({**{n: KNOWN[n] for n in ("piano", "exercise_bike")}, **KNOWN_MISSING})


def _hits(mesh, origins: np.ndarray, direction) -> tuple[np.ndarray, np.ndarray]:
    """First-hit distance (``inf`` when the ray escapes) and hit face (-1) of each ray."""
    dirs = np.tile(np.asarray(direction, dtype=float), (len(origins), 1))
    dist = np.full(len(origins), np.inf)
    face = np.full(len(origins), -1)
    loc, ray, tri = mesh.ray.intersects_location(origins, dirs, multiple_hits=False)
    dist[ray] = np.einsum("ij,ij->i", loc - origins[ray], dirs[ray])
    face[ray] = tri
    return dist, face


def _samples(poly: shapely.Polygon, n: int = 12) -> np.ndarray:
    """About ``n × n`` grid points inside ``poly`` shrunk by 2 mm, plus one interior point (x, z)."""
    inner = poly.buffer(-2e-3)
    if inner.is_empty:
        inner = poly
    x0, z0, x1, z1 = inner.bounds
    gx, gz = np.meshgrid(np.linspace(x0, x1, n + 2)[1:-1], np.linspace(z0, z1, n + 2)[1:-1])
    pts = np.column_stack([gx.ravel(), gz.ravel()])
    pts = pts[shapely.contains_xy(inner, pts[:, 0], pts[:, 1])]
    p = inner.representative_point()
    return np.vstack([pts, [[p.x, p.y]]])


def _asset(name: str):
    return generate(name, cats.get(name).dims, seed=0)


@pytest.mark.parametrize("name", _params("real"))
def test_regions_are_real_free_surfaces(name):
    a = _asset(name)
    m = a.mesh
    for r in a.regions:
        poly = shapely.Polygon(r.polygon, r.holes)
        assert poly.is_valid and poly.area >= SURFACE_RULE.min_area - 1e-9, (name, r.height)
        # size rule: a 5 cm square fits (the polygon survives an inward offset of 2.5 cm, less a hair)
        assert not poly.buffer(-SURFACE_RULE.min_extent / 2 + 1e-4, join_style="mitre").is_empty, (name, r.height)
        xz = _samples(poly)
        o = np.column_stack([xz[:, 0], np.full(len(xz), r.height + EPS), xz[:, 1]])
        # (1) an upward, horizontal face lies at (or within a level's tolerance below) the region's height,
        # under the point or within half a closed seam of it (the key rows of a keyboard are one surface)
        there = np.zeros(len(o), dtype=bool)
        for dx, dz in ((0, 0), (SEAM, 0), (-SEAM, 0), (0, SEAM), (0, -SEAM)):
            down, face = _hits(m, o + [dx, 0.0, dz], (0, -1, 0))
            there |= (down <= EPS + LEVEL) & (m.face_normals[face, 1] > 0.999) & (face >= 0)
        assert there.all(), (name, r.height, int((~there).sum()), len(o))
        up, _ = _hits(m, o, (0, 1, 0))
        free = up + EPS
        # (2) nothing within 5 cm above any point of a region
        assert free.min() >= SURFACE_RULE.min_clearance - 1e-6, (name, r.height, float(free.min()))
        covered = np.isfinite(up).mean()
        if r.is_top:
            assert r.clearance == SURFACE_RULE.top_clearance
            assert covered <= SURFACE_RULE.top_cover_max + 0.1, (name, r.height, covered)  # sampling slack
        else:
            # (3) covered: free up to its clearance, which is where the geometry above starts
            assert covered >= 1 - SURFACE_RULE.top_cover_max - 0.1, (name, r.height, covered)
            assert free.min() >= r.clearance - 1e-6, (name, r.height, float(free.min()), r.clearance)
            assert free[np.isfinite(free)].min() <= r.clearance + LEVEL + 0.02 or covered < 1, (name, r.height)


def _free_levels(mesh, x: np.ndarray, z: np.ndarray, k: int = 8) -> np.ndarray:
    """``(len(x), k)`` heights (``nan``-padded) of the upward horizontal faces crossed by the vertical
    line through each (x, z) that are free: 1 mm above them is outside every part and the next geometry
    is at least 5 cm higher."""
    top = mesh.bounds[1][1] + 1.0
    o = np.column_stack([x, np.full(len(x), top), z])
    loc, ray, tri = mesh.ray.intersects_location(o, np.tile([0.0, -1.0, 0.0], (len(o), 1)), multiple_hits=True)
    up = mesh.face_normals[tri, 1] >= 0.999
    loc, ray = loc[up], ray[up]
    q = loc + [0.0, EPS, 0.0]
    first, _ = _hits(mesh, q, (0, 1, 0))
    free = first + EPS >= SURFACE_RULE.min_clearance
    fp = np.asarray(mesh.metadata["face_part"])
    for i in range(int(fp.max()) + 1):  # 1 mm above the face must be outside every (watertight) part
        part = mesh.submesh([np.flatnonzero(fp == i)], append=True, repair=False)
        lo, hi = part.bounds
        box = free & np.all((q > lo) & (q < hi), axis=1)
        if box.any():
            free[np.flatnonzero(box)[part.contains(q[box])]] = False
    y, ray = loc[free, 1], ray[free]
    order = np.lexsort((-y, ray))
    y, ray = y[order], ray[order]
    rank = np.arange(len(ray)) - np.searchsorted(ray, ray)  # position among the line's free levels
    out = np.full((len(x), k), np.nan)
    keep = rank < k
    out[ray[keep], rank[keep]] = y[keep]
    return out


@pytest.mark.parametrize("name", _params("missing"))
def test_no_usable_surface_is_missing(name):
    """Grid points whose whole 5 cm × 5 cm neighbourhood is free surface at one height lie in a region."""
    a = _asset(name)
    m = a.mesh
    (x0, _, z0), (x1, _, z1) = m.bounds
    s = 0.025
    xs, zs = np.arange(x0 + s / 2, x1, s), np.arange(z0 + s / 2, z1, s)
    if len(xs) < 3 or len(zs) < 3:
        return
    gx, gz = np.meshgrid(xs, zs, indexing="ij")
    lv = _free_levels(m, gx.ravel(), gz.ravel()).reshape(*gx.shape, -1)
    core = lv[1:-1, 1:-1]  # (nx-2, nz-2, k)
    wide = np.isfinite(core)
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            nb = lv[1 + di:lv.shape[0] - 1 + di, 1 + dj:lv.shape[1] - 1 + dj]
            near = np.abs(core[..., :, None] - nb[..., None, :]) <= LEVEL
            wide &= near.any(axis=-1)
    px, pz = gx[1:-1, 1:-1], gz[1:-1, 1:-1]
    found = np.zeros_like(wide)
    for r in a.regions:
        g = shapely.Polygon(r.polygon, r.holes).buffer(3e-3)
        inside = shapely.contains_xy(g, px, pz)
        found |= inside[..., None] & (np.abs(core - r.height) <= LEVEL)
    missed = int((wide & ~found).sum())
    # pieces under the area rule (a 9 cm post top) may hold a few such points; a missing surface holds many
    assert missed * s * s < SURFACE_RULE.min_area, (name, missed)


def _declared_and_derived(name: str):
    """The builder's hand-written regions and the derived ones, for the same parts (builder frame)."""
    from hsm.assets.base import Style, surface_regions
    from hsm.assets.procedural import generator_for, style_seed

    _, builder = generator_for(name)
    w, h, d = cats.get(name).dims
    style = Style(rng=np.random.default_rng(style_seed(name, 0)), category=name, values={})
    parts, declared = builder.__wrapped__(w, h, d, style)
    return declared, surface_regions(parts, declared)


@pytest.mark.parametrize("name", category_params())
def test_hand_declared_regions_are_among_the_derived_ones(name):
    """Where a builder states regions by hand, the derivation from its parts finds each of them."""
    from hsm.assets.procedural import generator_for

    if not hasattr(generator_for(name)[1], "__wrapped__"):
        pytest.skip("no part-based builder")
    declared, derived = _declared_and_derived(name)
    for r in declared:
        if r.enclosed:
            continue
        p = shapely.Polygon(r.polygon)
        best = max((shapely.Polygon(q.polygon, q.holes).intersection(p).area
                    / shapely.Polygon(q.polygon, q.holes).union(p).area
                    for q in derived if abs(q.height - r.height) <= LEVEL and q.is_top == r.is_top
                    and (r.is_top or abs(q.clearance - r.clearance) <= LEVEL)), default=0.0)
        assert best >= 0.9, (name, r.height, r.is_top, best)

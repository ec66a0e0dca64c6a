"""Procedural asset library: coverage, clean meshes, exact analytic support regions."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
from shapely.geometry import MultiPoint, Point

from hsm import categories as cats
from hsm.assets import AssetLibrary
from hsm.assets.base import TOP_CLEARANCE
from hsm.assets.procedural import generate, generator_for, procedural_categories

sys.path.insert(0, str(Path(__file__).resolve().parent))
from asset_sample import category_params  # noqa: E402

ISSUE_NAMES = [
    "bed", "bunk bed", "crib", "nightstand", "dresser", "wardrobe", "desk", "L-shaped desk", "office chair",
    "dining chair", "armchair", "recliner", "sofa", "loveseat", "sectional sofa", "bench", "stool", "bar stool",
    "coffee table", "side table", "dining table", "kitchen island", "counter", "cabinet", "sideboard", "tv stand",
    "bookshelf", "shelving unit", "filing cabinet", "bathtub", "toilet", "sink", "refrigerator", "stove", "rug",
    "floor lamp", "plant", "painting", "poster", "mirror", "tv", "clock", "whiteboard", "sconce", "wall shelf",
    "pendant light", "chandelier", "ceiling fan", "ceiling lamp", "book", "plate", "bowl", "cup", "mug", "glass",
    "bottle", "fork", "knife", "spoon", "vase", "candle", "table lamp", "desk lamp", "laptop", "monitor",
    "keyboard", "mouse", "phone", "remote", "picture frame", "potted plant", "tray", "towel", "pillow", "box", "toy",
    "fruit bowl",
]


LEANING = ("towel_ladder",)
"""Categories that lean against a wall by design (they do not stand on their own)."""


def test_library_covers_at_least_60_part_based_categories():
    names = procedural_categories()
    assert len(names) >= 60
    for n in ISSUE_NAMES:
        c, _ = cats.lookup(n)
        assert c is not None, n
        gen, _ = generator_for(c.name)
        assert gen != "plain_box", f"{n} has no part-based generator"


@pytest.mark.parametrize("name", category_params())
def test_every_category_builds_a_clean_mesh_of_exact_size(name):
    dims = cats.get(name).dims
    a = generate(name, dims, seed=3)
    m = a.mesh
    lo, hi = m.bounds
    assert np.allclose(hi - lo, dims, atol=1e-9)
    assert abs(lo[1]) < 1e-9 and abs(lo[0] + hi[0]) < 1e-9 and abs(lo[2] + hi[2]) < 1e-9  # bottom centre
    assert len(m.visual.face_colors) == len(m.faces)
    assert (m.area_faces > 1e-14).all(), "degenerate faces"
    assert np.isfinite(m.vertices).all()
    fp = m.metadata["face_part"]
    assert len(fp) == len(m.faces) and fp.max() + 1 == len(m.metadata["parts"])
    # every part is a closed, consistently wound solid with outward normals
    for i in range(len(m.metadata["parts"])):
        part = m.submesh([np.flatnonzero(fp == i)], append=True, repair=False)
        assert part.is_watertight, (name, m.metadata["parts"][i])
        assert part.is_winding_consistent, (name, m.metadata["parts"][i])
        assert part.volume > 0, (name, m.metadata["parts"][i])
    assert a.description and a.category == name
    if cats.get(name).kind == "floor" and not cats.get(name).ignore_collision and name not in (
            "bean_bag", "trash_can", "laundry_basket"):
        assert len(m.metadata["parts"]) >= 3, f"{name} looks like a box"
    if cats.get(name).kind in ("floor", "small") and name not in LEANING:
        # it stands: its centroid lies over what it stands on (the vertices within SceneEval's 1 cm support band)
        low = m.vertices[m.vertices[:, 1] < 0.01][:, [0, 2]]
        base = MultiPoint([tuple(p) for p in low]).convex_hull
        assert base.distance(Point(m.centroid[0], m.centroid[2])) < 0.005, f"{name} would topple"


def test_generation_is_deterministic_and_seed_changes_style():
    a = generate("bookshelf", (0.9, 1.8, 0.32), seed=1)
    b = generate("bookshelf", (0.9, 1.8, 0.32), seed=1)
    assert np.array_equal(a.mesh.vertices, b.mesh.vertices)
    assert np.array_equal(a.mesh.visual.face_colors, b.mesh.visual.face_colors)
    colours = {tuple(generate("sofa", (2, 0.9, 0.9), seed=s).mesh.visual.face_colors[0]) for s in range(8)}
    assert len(colours) > 1


@pytest.mark.parametrize("dims", [(0, 1, 1), (1, -1, 1), (1, float("nan"), 1), (1, 1)])
def test_bad_dimensions_are_rejected(dims):
    with pytest.raises(ValueError):
        generate("table", dims)


def _ray_first(mesh, origins, direction):
    origins = np.atleast_2d(np.asarray(origins, float))
    dirs = np.tile(np.asarray(direction, float), (len(origins), 1))
    locs, ray_idx, _ = mesh.ray.intersects_location(origins, dirs, multiple_hits=True)
    out = np.full(len(origins), np.inf)
    for k in range(len(origins)):
        hits = locs[ray_idx == k]
        if len(hits):
            out[k] = np.linalg.norm(hits - origins[k], axis=1).min()
    return out


def _check_region_exact(mesh: trimesh.Trimesh, r, check_walls: bool = True):
    """The region's board top is at ``height``; the space above is clear up to ``height + clearance``
    (where the next board's underside is); its x-extent is bounded by solid walls."""
    poly = np.asarray(r.polygon)
    x0, z0 = poly.min(0)
    x1, z1 = poly.max(0)
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    pts = [(cx, cz), (x0 + 0.3 * (x1 - x0), z0 + 0.3 * (z1 - z0)), (x1 - 0.2 * (x1 - x0), z1 - 0.2 * (z1 - z0))]
    eps = 1e-4
    # downward ray from just below the clearance ceiling hits the board top at `height`
    top_y = r.height + (r.clearance if not r.is_top else TOP_CLEARANCE) - eps
    origins = [(x, top_y, z) for x, z in pts]
    d = _ray_first(mesh, origins, (0, -1, 0))
    assert np.allclose(top_y - d, r.height, atol=1e-6), (r, top_y - d)
    if not r.is_top:
        # upward ray from the surface hits the underside of the board above exactly at the clearance
        up = _ray_first(mesh, [(x, r.height + eps, z) for x, z in pts], (0, 1, 0))
        assert np.allclose(up + eps, r.clearance, atol=1e-6), (r, up + eps)
        if check_walls:
            y = r.height + r.clearance / 2
            left = _ray_first(mesh, [(cx, y, cz)], (-1, 0, 0))[0]
            right = _ray_first(mesh, [(cx, y, cz)], (1, 0, 0))[0]
            assert math.isclose(cx - left, x0, abs_tol=1e-6) and math.isclose(cx + right, x1, abs_tol=1e-6)


@pytest.mark.parametrize("levels,back", [(2, True), (4, True), (5, False), (7, True)])
def test_bookshelf_shelf_regions_are_exact(levels, back):
    w, h, d = 0.9, 1.9, 0.34
    a = generate("bookshelf", (w, h, d), seed=2, levels=levels, back=back)
    shelves = [r for r in a.regions if not r.is_top]
    tops = [r for r in a.regions if r.is_top]
    assert len(shelves) == levels and len(tops) == 1
    assert tops[0].height == pytest.approx(h) and tops[0].clearance == TOP_CLEARANCE
    assert ("back" in a.mesh.metadata["parts"]) == back
    heights = [r.height for r in shelves]
    assert heights == sorted(heights)
    for r in a.regions:
        _check_region_exact(a.mesh, r)
    # depth: from the back panel's front face (or the rear edge) to the front edge
    z0 = min(p[1] for p in shelves[1].polygon)
    if back:
        hit = _ray_first(a.mesh, [(0, shelves[1].height + 0.05, 0)], (0, 0, -1))[0]
        assert math.isclose(-hit, z0, abs_tol=1e-6)
    else:
        assert math.isclose(z0, -d / 2, abs_tol=1e-9)


def test_shelving_unit_cubbies_are_separate_exact_regions():
    a = generate("shelving_unit", (1.2, 1.2, 0.4), levels=3, columns=3)
    cells = [r for r in a.regions if not r.is_top]
    assert len(cells) == 9
    for r in cells:
        _check_region_exact(a.mesh, r)
    widths = {round(max(p[0] for p in r.polygon) - min(p[0] for p in r.polygon), 9) for r in cells}
    assert len(widths) == 1


@pytest.mark.parametrize("name,style", [("tv_stand", {}), ("nightstand", {"shelf": True}), ("shoe_rack", {}),
                                        ("coffee_table", {"shelf": True}), ("wall_shelf", {"levels": 3}),
                                        ("bunk_bed", {}), ("side_table", {"shelf": True})])
def test_other_multi_level_regions_are_exact(name, style):
    a = generate(name, cats.get(name).dims if name != "wall_shelf" else (0.8, 0.9, 0.25), seed=5, **style)
    inner = [r for r in a.regions if not r.is_top]
    assert inner, name
    for r in a.regions:
        _check_region_exact(a.mesh, r, check_walls=name not in ("coffee_table", "side_table", "bunk_bed"))


def test_bookshelf_doors_mark_lower_levels_enclosed():
    a = generate("bookshelf", (0.8, 1.8, 0.35), levels=4, doors=True)
    shelves = [r for r in a.regions if not r.is_top]
    assert [r.enclosed for r in shelves] == [True, True, False, False]
    assert a.mesh.metadata["parts"].count("door") == 2
    for r in shelves:
        _check_region_exact(a.mesh, r)


@pytest.mark.parametrize("shape", ["round", "oval", "square", "rect"])
def test_table_shapes_and_top_region(shape):
    dims = (1.2, 0.75, 1.2 if shape in ("round", "square") else 0.8)
    a = generate("dining_table", dims, shape=shape)
    (top,) = [r for r in a.regions if r.is_top]
    poly = np.asarray(top.polygon)
    area = 0.5 * abs(np.dot(poly[:, 0], np.roll(poly[:, 1], 1)) - np.dot(poly[:, 1], np.roll(poly[:, 0], 1)))
    expected = math.pi * dims[0] * dims[2] / 4 if shape in ("round", "oval") else dims[0] * dims[2]
    assert area == pytest.approx(expected, rel=0.01)
    assert top.height == pytest.approx(0.75)
    _check_region_exact(a.mesh, top)


def test_sofa_seat_count_and_sectional_shape():
    for seats in (2, 3, 4):
        m = generate("sofa", (0.7 * seats + 0.4, 0.85, 0.9), seats=seats).mesh
        assert m.metadata["parts"].count("seat_cushion") == seats
    assert "loveseat" in cats.names() and generate("loveseat", (1.5, 0.85, 0.85)).mesh.metadata["parts"].count(
        "seat_cushion") == 2
    sec = generate("sectional_sofa", (2.6, 0.85, 1.8)).mesh
    # an L: the front-left corner is empty
    hit = _ray_first(sec, [(-1.1, 2.0, 0.8)], (0, -1, 0))[0]
    assert hit == np.inf


def test_library_resolve_reads_style_from_attributes_and_records_substitutions():
    lib = AssetLibrary()
    r = lib.resolve("round oak dining table", (1.1, 0.75, 1.1), seed=0, attributes=["wooden"])
    assert r.category == "dining_table" and r.ref.params.get("shape") == "round"
    assert r.ref.params.get("color") == "oak"
    assert lib.mesh_for(r.ref, r.dimensions).vertices.shape == r.mesh.vertices.shape
    b = lib.resolve("bookcase", (0.8, 1.8, 0.3), attributes=["5 shelves", "open"])
    assert len([x for x in b.regions if not x.is_top]) == 5
    u = lib.resolve("flux capacitor", (0.3, 0.3, 0.3))  # unknown: an approximate shape under its own name
    assert u.substitution is None and u.ref.source == "procedural" and u.category == "flux_capacitor"
    assert u.approximate is not None and np.allclose(u.mesh.extents, (0.3, 0.3, 0.3))


def test_unknown_name_is_never_another_category():
    from hsm.assets.embedding import minilm_dir

    if minilm_dir() is None:
        pytest.skip("needs the MiniLM package")
    lib = AssetLibrary()
    r = lib.resolve("hookah", (0.3, 0.7, 0.3))
    assert r.category == "hookah" and r.substitution is None and r.approximate in cats.names()

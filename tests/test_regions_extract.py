"""Support-region extraction from furniture meshes (paper Sec. 3.3, Algorithm 1)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import shapely
import trimesh

from hsm.errors import InputError
from hsm.regions import RegionConfig, extract_regions_report, extract_support_regions, load_mesh_file
from hsm.regions.clustering import fit_clusters, planar_clusters
from hsm.regions.loading import prepare_mesh


def box(size, center) -> trimesh.Trimesh:
    m = trimesh.creation.box(extents=size)
    m.apply_translation(center)
    return m


def shelf_unit(w=0.8, h=1.2, d=0.4, t=0.02, levels=3, divider_x=None, divider_z=None,
               back=True) -> trimesh.Trimesh:
    """Open shelf: two sides, a back, ``levels + 1`` boards; optional full-height dividers."""
    parts = [box((t, h, d), (-w / 2 + t / 2, h / 2, 0)), box((t, h, d), (w / 2 - t / 2, h / 2, 0))]
    if back:
        parts.append(box((w, h, t), (0, h / 2, -d / 2 + t / 2)))
    gap = (h - t) / levels
    for k in range(levels + 1):
        parts.append(box((w - 2 * t, t, d - t), (0, k * gap + t / 2, t / 2)))
    if divider_x is not None:  # a vertical board at x = divider_x, normal ±X, between every pair of boards
        for k in range(levels):
            parts.append(box((t, gap - t, d - t), (divider_x, k * gap + t + (gap - t) / 2, t / 2)))
    if divider_z is not None:  # a board at z = divider_z spanning the width, normal ±Z
        for k in range(levels):
            parts.append(box((w - 2 * t, gap - t, t), (0, k * gap + t + (gap - t) / 2, divider_z)))
    return trimesh.util.concatenate(parts)


def _sig(regions) -> list[tuple]:
    return [(round(r.height, 3), round(r.area, 3), round(r.clearance, 3), r.is_top) for r in regions]


# --- config -------------------------------------------------------------------

def test_config_defaults_are_the_papers():
    c = RegionConfig()
    assert (c.t_norm, c.t_adj, c.obb_tol, c.r_plane, c.t_hzn, c.t_vert) == (0.9, 0.95, 0.01, 0.1, 0.95, 0.05)
    assert (c.t_clear, c.top_clearance, c.t_seg) == (0.05, 0.5, 0.8)
    # ours (docs/support_regions.md): what a usable surface is
    assert (c.min_width, c.fragment_area, c.gap_merge, c.min_face_cover, c.low_step) == (0.15, 0.004, 0.02, 0.9, 0.15)
    with pytest.raises(Exception):
        RegionConfig(t_norm=1.5)


# --- Algorithm 1 --------------------------------------------------------------

def reference_algorithm_1(normals, areas, adjacency, t_norm, t_adj) -> list[set[int]]:
    """Line-by-line Algorithm 1 of the supplement (queue based), for comparison."""
    nbrs = [[] for _ in range(len(normals))]
    for a, b in adjacency:
        nbrs[a].append(b)
        nbrs[b].append(a)
    unclustered = set(range(len(normals)))
    clusters, queue = [], []
    f0 = None
    while unclustered:
        if not queue:
            f0 = max(unclustered, key=lambda f: (areas[f], -f))
            unclustered.discard(f0)
            c = {f0}
            clusters.append(c)
            queue = [f for f in sorted(nbrs[f0], key=lambda f: -areas[f]) if normals[f] @ normals[f0] >= t_adj]
        else:
            fp = queue.pop(0)
            if fp in unclustered and normals[fp] @ normals[f0] >= t_norm:
                c.add(fp)
                unclustered.discard(fp)
                queue += [f for f in sorted(nbrs[fp], key=lambda f: -areas[f]) if normals[f] @ normals[fp] >= t_adj]
    return clusters


@pytest.mark.parametrize("make", [
    lambda: trimesh.creation.icosphere(subdivisions=2),
    lambda: trimesh.creation.cylinder(radius=0.3, height=0.5, sections=40),
    lambda: trimesh.creation.capsule(height=0.4, radius=0.2, count=[12, 12]),
    lambda: shelf_unit(),
])
def test_clustering_equals_reference_algorithm_1(make):
    m = make()
    labels = planar_clusters(m.face_normals, m.area_faces, m.face_adjacency, 0.9, 0.95)
    ours = {frozenset(np.flatnonzero(labels == k).tolist()) for k in range(labels.max() + 1)}
    ref = {frozenset(c) for c in reference_algorithm_1(m.face_normals, m.area_faces, m.face_adjacency, 0.9, 0.95)}
    assert ours == ref


def test_cube_has_six_planar_clusters_classified():
    m = prepare_mesh(box((1.0, 0.5, 0.8), (0, 0.25, 0)))
    labels = planar_clusters(m.face_normals, m.area_faces, m.face_adjacency, 0.9, 0.95)
    cs = fit_clusters(m, labels, RegionConfig())
    assert len(cs) == 6
    kinds = sorted(cs.get(c).orientation for c in range(6))
    assert kinds == ["down", "up", "vertical", "vertical", "vertical", "vertical"]
    up = cs.of("up")[0]
    assert up.height == pytest.approx(0.5)
    assert np.allclose(up.normal, [0, 1, 0])


def test_tilted_board_is_not_horizontal():
    b = box((0.8, 0.02, 0.5), (0, 0, 0))
    b.apply_transform(trimesh.transformations.rotation_matrix(np.radians(30), [1, 0, 0]))
    b.apply_translation([0, 0.5, 0])
    assert extract_support_regions(b) == []
    b2 = box((0.8, 0.02, 0.5), (0, 0, 0))
    b2.apply_transform(trimesh.transformations.rotation_matrix(np.radians(10), [1, 0, 0]))  # cos 10° > 0.95
    b2.apply_translation([0, 0.5, 0])
    assert len(extract_support_regions(b2)) == 1


# --- regions ------------------------------------------------------------------

def test_shelf_levels_heights_and_clearances():
    w, h, d, t, n = 0.8, 1.2, 0.4, 0.02, 3
    regs = extract_support_regions(shelf_unit(w, h, d, t, n))
    gap = (h - t) / n
    assert len(regs) == n + 1
    for k, r in enumerate(regs[:-1]):
        assert r.height == pytest.approx(k * gap + t, abs=1e-6)
        assert r.clearance == pytest.approx(gap - t, abs=2e-3)
        assert not r.is_top
        assert r.area == pytest.approx((w - 2 * t) * (d - t), rel=1e-6)
    top = regs[-1]
    assert top.is_top and top.clearance == 0.5 and top.height == pytest.approx(h)
    assert [r.id for r in regs] == [f"s{k}" for k in range(n + 1)]


def test_region_polygon_is_in_file_frame_without_recentring():
    m = shelf_unit()
    m.apply_translation([2.0, 1.0, -3.0])
    regs = extract_support_regions(m)
    x0, z0, x1, z1 = regs[0].shape().bounds
    assert (x0, x1) == (pytest.approx(2.0 - 0.38), pytest.approx(2.0 + 0.38))
    assert (z0, z1) == (pytest.approx(-3.0 - 0.18), pytest.approx(-3.0 + 0.2))
    assert regs[0].height == pytest.approx(1.02)


def test_dividers_split_along_both_axes():
    regs = extract_support_regions(shelf_unit(levels=2, divider_x=0.1, divider_z=0.0, back=False))
    inner = [r for r in regs if not r.is_top]
    # open at the front and the back: on each level the x and z dividers make four compartments
    assert len(inner) == 8
    for r in inner:
        x0, z0, x1, z1 = r.shape().bounds
        assert x1 <= 0.1 - 0.01 + 1e-6 or x0 >= 0.1 + 0.01 - 1e-6
        assert z1 <= 0.0 - 0.01 + 1e-6 or z0 >= 0.0 + 0.01 - 1e-6
    assert sum(r.area for r in inner) == pytest.approx(2 * (0.76 * 0.38 - 0.02 * 0.38 - 0.74 * 0.02), rel=1e-3)


def test_short_divider_does_not_split():
    """A vertical board spanning under t_seg = 80 % of the depth leaves the shelf whole."""
    base = shelf_unit(levels=1, d=0.6)  # 18 and 20 cm of shelf behind and in front of the stub: wide enough
    stub = box((0.02, 0.3, 0.2), (0.0, 0.02 + 0.15, 0.0))  # 0.2 of 0.38 m depth
    regs = extract_support_regions(trimesh.util.concatenate([base, stub]))
    assert len([r for r in regs if not r.is_top]) == 1
    assert len(regs[0].holes) == 1  # its footprint is a hole in the shelf


def test_clearance_is_per_region_not_per_layer():
    left = box((0.5, 0.02, 0.4), (-0.4, 0.49, 0))
    right = box((0.5, 0.02, 0.4), (0.4, 0.49, 0))
    above_left = box((0.5, 0.02, 0.4), (-0.4, 0.81, 0))
    post = box((0.04, 0.48, 0.04), (0.4, 0.24, 0))  # stands on the floor: the boards are no low steps
    regs = extract_support_regions(trimesh.util.concatenate([left, right, above_left, post]))
    low = sorted((r for r in regs if r.height < 0.6), key=lambda r: r.shape().centroid.x)
    assert len(low) == 2
    assert not low[0].is_top and low[0].clearance == pytest.approx(0.30, abs=2e-3)
    assert low[1].is_top and low[1].clearance == 0.5


def test_low_clearance_and_tiny_regions_dropped_with_reasons():
    board = box((0.6, 0.02, 0.4), (0, 0.5, 0))
    lid = box((0.6, 0.02, 0.4), (0, 0.54, 0))  # 2 cm above the board
    strip = box((0.04, 0.02, 0.5), (1.0, 0.3, 0))  # 4 cm wide
    res = extract_regions_report(trimesh.util.concatenate([board, lid, strip]))
    assert [r.height for r in res.regions] == [pytest.approx(0.55)]
    by_height = {round(d.height, 2): d for d in res.dropped if d.area > 0.01}
    assert by_height[0.51].reason == "covered" and "less than 5 cm above" in by_height[0.51].detail
    assert by_height[0.31].reason == "narrow" and "widest about 4.0 cm" in by_height[0.31].detail


def test_holes_are_kept():
    ring = shapely.Polygon([(-0.4, -0.3), (0.4, -0.3), (0.4, 0.3), (-0.4, 0.3)],
                           [[(-0.1, -0.1), (0.1, -0.1), (0.1, 0.1), (-0.1, 0.1)]])
    # extrude_polygon builds along +Z from the XY plane: turn it so the slab is horizontal in XZ
    slab = trimesh.creation.extrude_polygon(ring, 0.03)
    slab.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    slab.apply_translation([0, 0.7, 0])
    regs = extract_support_regions(slab)
    assert len(regs) == 1
    r = regs[0]
    assert len(r.holes) == 1
    assert r.area == pytest.approx(0.8 * 0.6 - 0.2 * 0.2, rel=1e-6)
    assert shapely.Polygon(r.holes[0]).area == pytest.approx(0.04, rel=1e-6)


def test_tray_inside_and_enclosed_cabinet():
    """The floor of an open tray is a region; the shelf inside a closed box is dropped as enclosed."""
    tray = trimesh.util.concatenate([box((0.5, 0.01, 0.3), (0, 0.005, 0)),
                                     box((0.5, 0.06, 0.01), (0, 0.03, -0.145)), box((0.5, 0.06, 0.01), (0, 0.03, 0.145)),
                                     box((0.01, 0.06, 0.28), (-0.245, 0.03, 0)), box((0.01, 0.06, 0.28), (0.245, 0.03, 0))])
    regs = extract_support_regions(tray)
    assert any(r.height == pytest.approx(0.01) and r.is_top for r in regs)
    closed = trimesh.util.concatenate([shelf_unit(levels=2), box((0.8, 1.2, 0.02), (0, 0.6, 0.21))])  # doors
    res = extract_regions_report(closed)
    assert all(r.is_top for r in res.regions)
    assert sum(d.reason == "covered" and "enclosed" in d.detail for d in res.dropped) == 2
    kept = extract_support_regions(closed, RegionConfig(drop_enclosed=False))
    assert len(kept) == 3


def test_resting_object_is_cut_out():
    """A mattress on a frame covers it: the frame keeps no region; the mattress top does."""
    frame = box((1.6, 0.3, 2.0), (0, 0.15, 0))
    mattress = box((1.5, 0.2, 1.9), (0, 0.4, 0))
    regs = extract_support_regions(trimesh.util.concatenate([frame, mattress]))
    assert _sig(regs) == [(0.5, round(1.5 * 1.9, 3), 0.5, True)]


# --- robustness ---------------------------------------------------------------

def _reference():
    return _sig(extract_support_regions(shelf_unit(divider_x=0.0)))


def test_flipped_and_mixed_normals():
    ref = _reference()
    m = shelf_unit(divider_x=0.0)
    m.invert()
    assert _sig(extract_support_regions(m)) == ref
    m = shelf_unit(divider_x=0.0)
    f = m.faces.copy()
    flip = np.random.default_rng(0).random(len(f)) < 0.4
    f[flip] = f[flip][:, ::-1]
    assert _sig(extract_support_regions(trimesh.Trimesh(m.vertices, f, process=False))) == ref


def test_duplicate_vertices_and_degenerate_faces():
    ref = _reference()
    m = shelf_unit(divider_x=0.0)
    soup = trimesh.Trimesh(m.triangles.reshape(-1, 3), np.arange(len(m.faces) * 3).reshape(-1, 3), process=False)
    v = np.vstack([soup.vertices, [[0, 0, 0], [1, 1, 1]]])
    n = len(soup.vertices)
    f = np.vstack([soup.faces, [[0, 0, 1], [n, n + 1, n + 1], [n, n, n]], [[0, 1, 2]] * 3])  # degenerate + repeated
    assert _sig(extract_support_regions(trimesh.Trimesh(v, f, process=False))) == ref


def test_open_boundaries_and_many_parts():
    m = shelf_unit(levels=2)
    keep = ~(m.face_normals[:, 1] < -0.99)  # delete every downward face: open boxes
    opened = trimesh.Trimesh(m.vertices, m.faces[keep], process=False)
    a, b = extract_support_regions(opened), extract_support_regions(m)
    assert [(r.height, r.area, r.is_top) for r in a] == [(r.height, r.area, r.is_top) for r in b]
    # without undersides the rays stop at the board's top instead: one board thickness more
    assert all(0 <= ra.clearance - rb.clearance <= 0.021 for ra, rb in zip(a, b))
    rng = np.random.default_rng(1)
    bits = [box((0.01, 0.01, 0.01), (x, y, z)) for x, y, z in rng.uniform([-3, 0, -3], [3, 2, -2], (300, 3))]
    many = trimesh.util.concatenate([m] + bits)
    assert _sig(extract_support_regions(many)) == _sig(extract_support_regions(m))


def test_scene_with_node_transforms_is_flattened():
    sc = trimesh.Scene()
    board = box((0.6, 0.02, 0.4), (0, 0, 0))
    for k, y in enumerate((0.3, 0.7)):
        sc.add_geometry(board, node_name=f"b{k}", geom_name="board",
                        transform=trimesh.transformations.translation_matrix([0.5, y, 0]))
    regs = extract_support_regions(sc)
    assert [round(r.height, 3) for r in regs] == [0.31, 0.71]
    assert regs[0].shape().centroid.x == pytest.approx(0.5)
    assert regs[0].clearance == pytest.approx(0.38, abs=2e-3)


def test_z_up_file_is_detected_and_turned(tmp_path):
    m = trimesh.util.concatenate([box((0.8, 0.05, 0.4), (0, 0.725, 0))] +
                                 [box((0.04, 0.7, 0.04), (x, 0.35, z)) for x in (-0.35, 0.35) for z in (-0.15, 0.15)])
    zup = m.copy()
    zup.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))  # y -> z
    p = tmp_path / "table_zup.stl"
    zup.export(p)
    regs = extract_support_regions(load_mesh_file(p))
    assert _sig(regs) == _sig(extract_support_regions(m))
    assert _sig(extract_support_regions(load_mesh_file(p, up="z"))) == _sig(regs)


def test_glb_round_trip(tmp_path):
    p = tmp_path / "shelf.glb"
    trimesh.Scene(shelf_unit()).export(p)
    assert _sig(extract_support_regions(load_mesh_file(p))) == _sig(extract_support_regions(shelf_unit()))


@pytest.mark.parametrize("content,suffix,msg", [
    (b"", ".obj", "no triangle geometry"),
    (b"not a mesh at all \x00\x01", ".glb", "cannot read"),
    (b"solid x\nendsolid x\n", ".stl", ""),
    (b"v 0 0 0\n", ".txt", "unsupported"),
])
def test_bad_files_give_one_line_errors(tmp_path, content, suffix, msg):
    p = tmp_path / f"bad{suffix}"
    p.write_bytes(content)
    with pytest.raises(InputError) as e:
        load_mesh_file(p)
    assert "\n" not in str(e.value) and msg in str(e.value)


def test_empty_and_degenerate_meshes_raise():
    with pytest.raises(InputError):
        extract_support_regions(trimesh.Trimesh(np.zeros((3, 3)), [[0, 1, 2]], process=False))
    with pytest.raises(InputError):
        extract_support_regions(trimesh.Trimesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=int), process=False))
    nan = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [np.nan, 0, 1]], [[0, 1, 2]], process=False)
    with pytest.raises(InputError):
        extract_support_regions(nan)


def test_deterministic():
    m = shelf_unit(divider_x=0.1)
    a = [r.model_dump() for r in extract_support_regions(m)]
    b = [r.model_dump() for r in extract_support_regions(m.copy())]
    assert json.dumps(a) == json.dumps(b)


def test_procedural_library_shelves_match_analytic_regions():
    from hsm.assets.procedural import generate
    from hsm.regions.metrics import score_object

    for cat, dims in (("bookshelf", (0.9, 1.8, 0.32)), ("tv_stand", (1.6, 0.5, 0.45)), ("table", (1.2, 0.75, 0.8))):
        a = generate(cat, dims, seed=2)
        s = score_object(extract_support_regions(a.mesh), a.regions)
        assert s.hits == s.n_true == s.n_pred
        assert s.iou > 0.9


def test_orient_outward_fixes_random_flips_per_part():
    from hsm.regions.loading import orient_outward

    a = trimesh.creation.icosphere(subdivisions=2)
    b = trimesh.creation.icosphere(subdivisions=1)
    b.apply_translation([3, 0, 0])
    m = trimesh.util.concatenate([a, b])
    f = m.faces.copy()
    flip = np.random.default_rng(4).random(len(f)) < 0.5
    f[flip] = f[flip][:, ::-1]
    bad = trimesh.Trimesh(m.vertices, f, process=False)
    bad.invert()
    orient_outward(bad)
    centres = np.where(bad.triangles_center[:, :1] > 1.5, [3, 0, 0], [0, 0, 0])
    assert (np.einsum("ij,ij->i", bad.face_normals, bad.triangles_center - centres) > 0).all()


def test_to_support_region_fits_the_scene_model():
    r = extract_support_regions(shelf_unit(levels=1))[0]
    s = r.to_support_region("bookshelf_0")
    assert s.kind == "surface" and s.owner_id == "bookshelf_0" and s.id == "bookshelf_0/s0"
    assert (s.height, s.clearance, s.is_top, s.area) == (r.height, r.clearance, r.is_top, r.area)


def _table():
    return trimesh.util.concatenate([box((0.8, 0.05, 0.4), (0, 0.725, 0))] +
                                    [box((0.04, 0.7, 0.04), (x, 0.35, z)) for x in (-0.35, 0.35) for z in (-0.15, 0.15)])


@pytest.mark.parametrize("suffix", [".obj", ".ply"])
def test_y_up_files_are_not_turned(tmp_path, suffix):
    p = tmp_path / f"table{suffix}"
    _table().export(p)
    assert _sig(extract_support_regions(load_mesh_file(p))) == _sig(extract_support_regions(_table()))


def test_scene_with_many_geometries():
    sc = trimesh.Scene()
    for k in range(60):  # 60 small boards in a grid, each its own geometry and node
        b = box((0.2, 0.02, 0.2), (0, 0, 0))
        sc.add_geometry(b, node_name=f"n{k}", geom_name=f"g{k}",
                        transform=trimesh.transformations.translation_matrix([0.3 * (k % 10), 0.5 + 0.3 * (k // 10), 0]))
    regs = extract_support_regions(sc)
    assert len(regs) == 60
    assert sorted({round(r.height, 3) for r in regs}) == [round(0.51 + 0.3 * i, 3) for i in range(6)]


def test_thin_glass_shelf_keeps_its_top():
    glass = box((0.6, 0.003, 0.3), (0, 0.5, 0))  # 3 mm thick: its own underside is not "resting" on it
    regs = extract_support_regions(glass)
    assert len(regs) == 1 and regs[0].area == pytest.approx(0.18)


def test_single_sided_board_facing_down_is_turned_up():
    quad = trimesh.Trimesh([[-0.3, 0.6, -0.2], [0.3, 0.6, -0.2], [0.3, 0.6, 0.2], [-0.3, 0.6, 0.2]],
                           [[0, 1, 2], [0, 2, 3]], process=False)  # normals +Y
    quad.invert()  # now facing down, as some exporters leave single-sided planes
    regs = extract_support_regions(quad)
    assert [(round(r.height, 3), round(r.area, 3), r.is_top) for r in regs] == [(0.6, 0.24, True)]


def test_thin_cushion_keeps_its_top_and_walls_are_cut_from_the_floor_only():
    """A 1 mm cushion on a seat is one surface with the seat, at the cushion's top (what stands on it rests on
    its highest part); posts standing on the seat are cut out."""
    seat = box((0.5, 0.03, 0.5), (0, 0.435, 0))
    cushion = box((0.4, 0.001, 0.4), (0, 0.4505, 0))
    posts = [box((0.04, 0.4, 0.04), (sx * 0.23, 0.65, -0.23)) for sx in (-1, 1)]
    legs = [box((0.04, 0.42, 0.04), (sx * 0.23, 0.21, sz * 0.23)) for sx in (-1, 1) for sz in (-1, 1)]
    (r,) = extract_support_regions(trimesh.util.concatenate([seat, cushion, *posts, *legs]))
    assert r.height == pytest.approx(0.451, abs=1e-4) and r.is_top
    assert r.area == pytest.approx(0.25 - 2 * 0.04 * 0.04, rel=1e-6)


def test_what_lies_within_5cm_above_is_cut_out_and_reported():
    """Pillows resting on a mattress: the region is the mattress minus their footprints."""
    mattress = box((1.6, 0.2, 2.0), (0, 0.4, 0))
    pillow = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    pillow.apply_scale([0.3, 0.06, 0.15])
    pillow.apply_translation([0, 0.56, -0.7])
    res = extract_regions_report(trimesh.util.concatenate([mattress, pillow]))
    (r,) = [x for x in res.regions if abs(x.height - 0.5) < 1e-6]
    ellipse = np.pi * 0.3 * 0.15
    assert r.area == pytest.approx(1.6 * 2.0 - ellipse, rel=0.01)
    assert not r.shape().contains(shapely.Point(0, -0.7))
    assert any(d.reason == "covered" and abs(d.height - 0.5) < 1e-6 and d.area > 0.1 for d in res.dropped)


def test_prepare_mesh_matches_trimesh_cleaning_steps():
    """The array steps of prepare_mesh give trimesh's own merge / degenerate / unique / unreferenced
    cleaning (same vertices, same faces up to winding) and trimesh's face adjacency."""
    rng = np.random.default_rng(7)
    parts = [trimesh.creation.icosphere(subdivisions=2), box((1.0, 0.2, 0.5), (2, 0, 0))]
    m = trimesh.util.concatenate(parts)
    v, f = m.vertices[m.faces].reshape(-1, 3), np.arange(3 * len(m.faces)).reshape(-1, 3)  # unmerged
    f = np.vstack([f, f[:5], f[7:9, ::-1], [[0, 0, 1], [3, 4, 3]]])  # repeated, reversed, degenerate
    v = np.vstack([v, [[9.0, 9.0, 9.0]]])  # unreferenced
    flip = rng.random(len(f)) < 0.3
    f[flip] = f[flip][:, ::-1]
    ref = trimesh.Trimesh(vertices=v, faces=f, process=False)
    ref.merge_vertices(merge_tex=True, merge_norm=True)
    ref.update_faces(ref.nondegenerate_faces(height=1e-9))
    ref.update_faces(ref.unique_faces())
    ref.remove_unreferenced_vertices()
    got = prepare_mesh(trimesh.Trimesh(vertices=v, faces=f, process=False))
    assert np.array_equal(got.vertices, ref.vertices)
    assert np.array_equal(np.sort(got.faces, axis=1), np.sort(ref.faces, axis=1))
    adj, edges = trimesh.graph.face_adjacency(got.faces, return_edges=True)
    assert np.array_equal(got.face_adjacency, adj) and np.array_equal(got.face_adjacency_edges, edges)
    fresh = trimesh.Trimesh(vertices=np.array(got.vertices), faces=np.array(got.faces), process=False)
    for name in ("triangles", "triangles_cross", "face_normals", "area_faces"):  # cached by prepare_mesh
        assert np.array_equal(getattr(got, name), getattr(fresh, name)), name


@pytest.mark.parametrize("n", [4, 5000])  # the union-find, and the sparse-graph count for big sections
def test_has_loop_on_sections(n):
    from hsm.regions.extract import _has_loop

    t = np.linspace(0, 2 * np.pi, n + 1)
    ring = np.round(np.column_stack([np.cos(t), np.sin(t)]), 7)
    ring[-1] = ring[0]
    closed = np.stack([ring[:-1], ring[1:]], axis=1)
    assert _has_loop(closed)
    assert not _has_loop(closed[:-1])  # one segment short: an open polyline
    assert _has_loop(np.concatenate([closed[:-1], closed[:1]]))  # a repeated segment counts as a loop

"""Scene-level spatial optimiser: interpenetration and support on generated scenes."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

import hsm
from hsm.assets import AssetLibrary
from hsm.layout.optimizer import OptimizerConfig, max_penetration, optimize_scene, pieces_depth, convex_pieces
from hsm.scene import Transform


def _meshes(scene):
    lib = AssetLibrary()
    return {o.id: lib.mesh_for(o.asset, o.dimensions) for o in scene.objects}


def _max_penetration(scene, meshes):
    return max_penetration(scene, meshes)[0]


def _shift(scene, oid, dx=0.0, dy=0.0, dz=0.0):
    """Move object ``oid`` and the rest of its motif (motifs are rigid units)."""
    s = scene.model_copy(deep=True)
    motif = s.object(oid).motif_id
    for o in s.objects:
        if o.id == oid or (motif is not None and o.motif_id == motif):
            p = o.transform.position
            o.transform = Transform(position=(p[0] + dx, p[1] + dy, p[2] + dz), yaw_deg=o.transform.yaw_deg)
    return s


@pytest.fixture(scope="module")
def bedroom():
    scene = hsm.generate("a bedroom with a bed, two nightstands, a wardrobe, a desk and a chair", seed=0,
                         options=hsm.pipeline.GenerateOptions(small_objects=False, wall_and_ceiling=False))
    return scene, _meshes(scene)


def test_valid_scene_is_left_alone(bedroom):
    scene, meshes = bedroom
    assert _max_penetration(scene, meshes) <= OptimizerConfig().pen_tol
    rep = optimize_scene(scene, meshes, "floor")
    assert rep.moved == [] and rep.unresolved == {}
    assert [o.transform for o in rep.scene.objects] == [o.transform for o in scene.objects]
    assert len(rep.checked) == len({o.motif_id for o in scene.objects if o.level == "floor"})


def test_pushed_together_objects_are_separated(bedroom):
    scene, meshes = bedroom
    floor = [o for o in scene.objects if o.level == "floor"]
    a = floor[0]
    b = next(o for o in floor if o.motif_id != a.motif_id)
    # move b half way onto a
    d = np.array(a.transform.position) - np.array(b.transform.position)
    bad = _shift(scene, b.id, dx=0.6 * d[0], dz=0.6 * d[2])
    assert _max_penetration(bad, meshes) > 0.01
    rep = optimize_scene(bad, meshes, "floor")
    assert rep.unresolved == {}
    assert _max_penetration(rep.scene, meshes) <= 0.01
    assert rep.moved and rep.scene.report.moved
    moved_ids = {i for m in rep.moved for i in m.object_ids}
    # only colliding motifs move; floor objects stay on the floor
    for o in rep.scene.objects:
        if o.level == "floor":
            assert o.transform.position[1] == pytest.approx(0.0, abs=1e-9)
        if o.id not in moved_ids:
            assert o.transform == bad.object(o.id).transform
    poly = rep.scene.room.polygon().buffer(1e-6)
    from shapely.geometry import Polygon
    for oid in moved_ids:
        assert poly.contains(Polygon(rep.scene.object(oid).footprint()))
    assert rep.scene is not bad and bad.object(b.id).transform != rep.scene.object(b.id).transform or \
        bad.object(a.id).transform != rep.scene.object(a.id).transform


def test_floating_object_is_dropped_to_the_floor(bedroom):
    scene, meshes = bedroom
    oid = next(o.id for o in scene.objects if o.level == "floor")
    bad = _shift(scene, oid, dy=0.2)
    rep = optimize_scene(bad, meshes, "floor")
    assert rep.scene.object(oid).transform.position[1] == pytest.approx(0.0, abs=0.011)
    assert any(m.reason == "support" for m in rep.moved)


def test_small_object_sunk_into_its_support_is_lifted():
    scene = hsm.generate("a living room with a coffee table and a vase on the coffee table", seed=1,
                         options=hsm.pipeline.GenerateOptions(wall_and_ceiling=False))
    meshes = _meshes(scene)
    small = [o for o in scene.objects if o.level == "small"]
    assert small, "the planner placed no small object: this test needs one (a regression, not a skip)"
    oid = small[0].id
    bad = _shift(scene, oid, dy=-0.02)
    rep = optimize_scene(bad, meshes, "small")
    new_y = rep.scene.object(oid).transform.position[1]
    assert new_y > bad.object(oid).transform.position[1]
    assert _max_penetration(rep.scene, meshes) <= 0.01


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_generated_scenes_end_without_deep_interpenetration(seed):
    scene = hsm.generate("a living room with a sofa, a coffee table, two armchairs, a tv stand and a bookshelf",
                         seed=seed, options=hsm.pipeline.GenerateOptions(small_objects=False, wall_and_ceiling=False))
    meshes = _meshes(scene)
    rng = np.random.default_rng(seed)
    floor = [o for o in scene.objects if o.level == "floor"]
    bad = scene
    for o in rng.choice(floor, size=min(2, len(floor)), replace=False):
        bad = _shift(bad, o.id, dx=float(rng.uniform(-0.3, 0.3)), dz=float(rng.uniform(-0.3, 0.3)))
    rep = optimize_scene(bad, meshes, "floor")
    assert _max_penetration(rep.scene, meshes) <= 0.01
    assert rep.unresolved == {}


def test_missing_mesh_is_an_error(bedroom):
    scene, meshes = bedroom
    with pytest.raises(ValueError, match="no mesh"):
        optimize_scene(scene, {}, "floor")


def test_penetration_depth_of_boxes():
    a = trimesh.creation.box((1.0, 1.0, 1.0))
    pa = convex_pieces(a)
    assert pieces_depth(pa, np.zeros(3), pa, np.array([0.8, 0.0, 0.0])) == pytest.approx(0.2)
    assert pieces_depth(pa, np.zeros(3), pa, np.array([1.0, 0.0, 0.0])) == pytest.approx(0.0, abs=1e-9)
    assert pieces_depth(pa, np.zeros(3), pa, np.array([1.5, 0.3, 0.0])) == 0.0
    assert pieces_depth(pa, np.zeros(3), pa, np.array([0.9, 0.95, 0.0])) == pytest.approx(0.05)


def test_wall_objects_slide_along_their_wall():
    scene = hsm.generate("a living room with a sofa, a tv on the wall and a mirror on the wall", seed=0,
                         options=hsm.pipeline.GenerateOptions(small_objects=False))
    meshes = _meshes(scene)
    wall = [o for o in scene.objects if o.level == "wall"]
    assert len(wall) >= 2, "the planner placed fewer than two wall objects (a regression, not a skip)"
    a, b = wall[0], wall[1]
    # hang b onto a (same wall, same height, same pose): a deep overlap
    s = scene.model_copy(deep=True)
    s.object(b.id).transform = Transform(position=a.transform.position, yaw_deg=a.transform.yaw_deg)
    s.object(b.id).support = a.support
    assert _max_penetration(s, meshes) > 0.01
    rep = optimize_scene(s, meshes, "wall")
    assert rep.unresolved == {}
    assert _max_penetration(rep.scene, meshes) <= 0.01
    w = scene.room.walls()[int(a.support.region_id.split("_")[1])]
    for o in (rep.scene.object(a.id), rep.scene.object(b.id)):
        p = np.array([o.transform.position[0], o.transform.position[2]])
        # still on the wall: back within 1 cm of the wall plane, inside the wall span
        assert abs(float(((o.footprint() - w.start) @ w.inward).min())) <= 0.01
        assert 0.0 <= float((p - w.start) @ w.direction) <= w.length
        assert o.top() <= scene.room.height + 1e-6


def test_optimize_levels_on_a_full_generated_scene_leaves_no_deep_penetration():
    from hsm.layout import optimize_levels

    scene = hsm.generate("a bedroom with a bed, a nightstand with a lamp on it, a tv on the wall and a ceiling light",
                         seed=3)
    out, reports = optimize_levels(scene)
    assert [r.checked is not None for r in reports] == [True] * 4
    assert max_penetration(out, _meshes(out))[0] <= 0.01
    assert {o.id for o in out.objects} == {o.id for o in scene.objects}


def test_motif_moves_as_one_rigid_unit(bedroom):
    scene, meshes = bedroom
    s = scene.model_copy(deep=True)
    floor = [o for o in s.objects if o.level == "floor"]
    desk = next(o for o in floor if o.category == "desk")
    chair = next(o for o in floor if o.category == "chair")
    chair.motif_id = desk.motif_id            # desk + chair form one motif
    wardrobe = next(o for o in floor if o.category == "wardrobe")
    # push the wardrobe into the desk
    d = np.array(desk.transform.position) - np.array(wardrobe.transform.position)
    bad = _shift(s, wardrobe.id, dx=0.5 * d[0], dz=0.5 * d[2])
    before = {o.id: np.array(o.transform.position) for o in bad.objects}
    rep = optimize_scene(bad, meshes, "floor")
    assert rep.unresolved == {}
    after = {o.id: np.array(o.transform.position) for o in rep.scene.objects}
    assert np.allclose(after[desk.id] - before[desk.id], after[chair.id] - before[chair.id])
    for m in rep.moved:
        if desk.id in m.object_ids:
            assert chair.id in m.object_ids
    assert _max_penetration(rep.scene, meshes) <= 0.01


def test_wall_and_ceiling_objects_stay_attached():
    scene = hsm.generate("a living room with a sofa, a tv on the wall and a ceiling light", seed=0,
                         options=hsm.pipeline.GenerateOptions(small_objects=False))
    meshes = _meshes(scene)
    tv = next((o for o in scene.objects if o.level == "wall"), None)
    lamp = next((o for o in scene.objects if o.level == "ceiling"), None)
    assert tv is not None and lamp is not None, "the planner placed no wall or no ceiling object (a regression)"
    w = scene.room.walls()[int(tv.support.region_id.split("_")[1])]
    away = _shift(scene, tv.id, dx=0.2 * float(w.inward[0]), dz=0.2 * float(w.inward[1]))
    rep = optimize_scene(away, meshes, "wall")
    back = float(((rep.scene.object(tv.id).footprint() - w.start) @ w.inward).min())
    assert abs(back) <= 0.01
    low = _shift(scene, lamp.id, dy=-0.3)
    rep = optimize_scene(low, meshes, "ceiling")
    assert rep.scene.object(lamp.id).top() == pytest.approx(scene.room.height, abs=0.01)
    # the optimiser's output is a fixed point: running it again moves nothing
    for level in ("wall", "ceiling"):
        once = optimize_scene(scene, meshes, level).scene
        assert optimize_scene(once, meshes, level).moved == []

"""The SceneEval exporter: Z-up transforms, one-mesh GLBs, modelId rules, walls with holes."""

from __future__ import annotations

import io
import json
import math

import numpy as np
import pytest
import trimesh
from typer.testing import CliRunner

from hsm.cli import app
from hsm.conventions import yup_to_zup
from hsm.errors import InputError
from hsm.evaluate.fixtures import box_object, box_room, box_scene
from hsm.export.sceneeval import (MAX_NAME, MODEL_PREFIX, asset_id_for, column_major, scene_to_sceneeval,
                                  sceneeval_matrix, write_sceneeval)
from hsm.room import Opening, Room
from hsm.scene import Scene


def _rz(deg):
    t = math.radians(deg)
    m = np.eye(4)
    m[:2, :2] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
    return m


def _rx90():
    return np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])


def test_transform_is_t_rz_rx90_s():
    obj = box_object("a", "chair", (1.0, 0.2, 3.0), (0.5, 0.9, 0.5), yaw=30.0)
    obj = obj.model_copy(update={"transform": obj.transform.model_copy(update={"scale": (1.0, 2.0, 0.5)})})
    t = np.eye(4)
    t[:3, 3] = (1.0, -3.0, 0.2)
    expected = t @ _rz(30.0) @ _rx90() @ np.diag([1.0, 2.0, 0.5, 1.0])
    assert np.allclose(sceneeval_matrix(obj), expected)
    assert np.allclose(sceneeval_matrix(obj), yup_to_zup() @ obj.transform.matrix())


def test_yaw_zero_front_faces_minus_y_and_up_is_z():
    m = sceneeval_matrix(box_object("a", "chair", (0, 0, 0), (1, 1, 1)))
    assert np.allclose(m @ [0, 0, 1, 0], [0, -1, 0, 0])   # asset front +Z -> SceneEval front -Y
    assert np.allclose(m @ [0, 1, 0, 0], [0, 0, 1, 0])    # asset up +Y -> world up +Z


def test_column_major_roundtrip_like_sceneeval_reads_it():
    m = np.arange(16, dtype=float).reshape(4, 4)
    assert np.array_equal(np.asarray(column_major(m)).reshape(4, 4).T, m)


def _two_object_scene():
    room = box_room(4.0, 3.0, doors=[Opening(id="door_0", kind="door", wall=3, position=1.0, width=0.9, height=2.1)],
                    windows=[Opening(id="window_0", kind="window", wall=1, position=2.0, width=1.2, height=1.0,
                                     sill=0.9)])
    return box_scene([box_object("table_0", "table", (1.0, 0, 1.0), (1.2, 0.75, 0.8), yaw=90.0),
                      box_object("table_1", "table", (3.0, 0, 2.0), (1.2, 0.75, 0.8)),
                      box_object("lamp_0", "lamp", (3.0, 0.75, 2.0), (0.3, 0.5, 0.3), level="small")], room=room)


def test_exported_meshes_land_where_the_scene_has_them():
    scene = _two_object_scene()
    ex = scene_to_sceneeval(scene)
    objs = ex.scene_state["scene"]["object"]
    assert [o["index"] for o in objs] == [0, 1, 2]
    for o, so in zip(objs, scene.objects):
        aid = o["modelId"].split(".", 1)[1]
        loaded = trimesh.load(io.BytesIO(ex.assets[aid].glb), file_type="glb")
        assert len(loaded.geometry) == 1 and len(loaded.graph.nodes_geometry) == 1   # one mesh per asset
        mesh = trimesh.load(io.BytesIO(ex.assets[aid].glb), file_type="glb", force="mesh")
        mesh.apply_transform(np.asarray(o["transform"]["data"]).reshape(4, 4).T)
        x, y, z = so.transform.position
        w, h, d = so.dimensions
        if so.transform.yaw_deg == 90.0:
            w, d = d, w
        # Z-up world: x stays, y = -z_ours, z = height
        assert np.allclose(mesh.bounds, [[x - w / 2, -z - d / 2, y], [x + w / 2, -z + d / 2, y + h]], atol=1e-6)


def test_identical_meshes_share_one_asset_and_data_json():
    ex = scene_to_sceneeval(_two_object_scene())
    ids = [o["modelId"] for o in ex.scene_state["scene"]["object"]]
    assert ids[0] == ids[1] and ids[2] != ids[0]
    assert len(ex.assets) == 2
    for a in ex.assets.values():
        assert set(a.data["annotations"]) == {"category", "description", "materials"}


def test_model_id_rules_hold_for_long_names_and_many_objects():
    obj = box_object("x", "a_very_long_category_name_that_goes_on_and_on_forever_and_ever", (1, 0, 1), (1, 1, 1))
    for max_index in (0, 9, 999, 99_999):
        aid = asset_id_for(obj, max_index)
        assert "." not in aid
        assert len(f"idx{max_index}_{MODEL_PREFIX}.{aid}") <= MAX_NAME
    ex = scene_to_sceneeval(_two_object_scene())
    for o in ex.scene_state["scene"]["object"]:
        assert o["modelId"].startswith(f"{MODEL_PREFIX}.")
        assert "." not in o["modelId"].split(".", 1)[1]
        assert len(f"idx{o['index']}_{o['modelId']}") <= MAX_NAME


def test_walls_floor_and_holes():
    ex = scene_to_sceneeval(_two_object_scene())
    els = ex.scene_state["scene"]["arch"]["elements"]
    assert {e["type"] for e in els} == {"Wall", "Floor"}
    walls = [e for e in els if e["type"] == "Wall"]
    assert len(walls) == 4
    for w in walls:
        (x0, y0, z0), (x1, y1, z1) = w["points"]
        assert z0 == z1 == 0.0 and (x0 == x1 or y0 == y1)       # 2 points, axis-aligned, on the floor
        assert w["height"] == 2.7
    floor = next(e for e in els if e["type"] == "Floor")
    assert floor["points"] == [[0.0, 0.0, 0.0], [0.0, -3.0, 0.0], [4.0, -3.0, 0.0], [4.0, 0.0, 0.0]]
    door = walls[3]["holes"]
    assert door == [{"type": "Door", "box": {"min": [pytest.approx(0.55), 0.0], "max": [pytest.approx(1.45), 2.1]}}]
    window = walls[1]["holes"]
    assert window[0]["type"] == "Window"
    assert window[0]["box"]["min"] == [pytest.approx(1.4), pytest.approx(0.9)]
    assert window[0]["box"]["max"] == [pytest.approx(2.6), pytest.approx(1.9)]
    # u runs from points[0]: wall 3 goes (4, 0) -> (0, 0) in our XZ, i.e. starts at x = 4
    assert walls[3]["points"][0] == [4.0, 0.0, 0.0]


def test_non_axis_aligned_walls_are_refused():
    room = Room(vertices=[(0.0, 0.0), (1.0, 3.0), (4.0, 3.0), (4.0, 0.0)])
    with pytest.raises(InputError, match="axis-aligned"):
        scene_to_sceneeval(Scene(text="t", room=room))


def test_write_and_cli(tmp_path):
    scene = _two_object_scene()
    paths = write_sceneeval(scene, tmp_path / "out", scene_id=7)
    state = json.loads((tmp_path / "out" / "input" / "HSM" / "scene_7.json").read_text())
    assert state["format"] == "sceneState"
    assert sum(p.endswith("data.json") for p in paths) == 2
    sd = tmp_path / "scene"
    sd.mkdir()
    scene.save(sd / "scene.json")
    r = CliRunner().invoke(app, ["export-sceneeval", str(sd), "-o", str(tmp_path / "cli"), "--scene-id", "3"])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "cli" / "input" / "HSM" / "scene_3.json").is_file()
    r = CliRunner().invoke(app, ["export-sceneeval", str(tmp_path / "missing"), "-o", str(tmp_path / "x")])
    assert r.exit_code == 2 and r.output.strip().count("\n") == 0 and "no scene.json" in r.output


def test_reloaded_export_gives_the_same_collisions_and_bounds(tmp_path):
    """What SceneEval would load is the evaluator's own geometry, turned Z-up."""
    from hsm.evaluate import build_eval_scene
    from hsm.evaluate.plausibility import collisions
    from hsm.export.sceneeval import read_sceneeval_objects

    scene = _two_object_scene()
    scene = scene.model_copy(update={"objects": [*scene.objects,
                                                 box_object("crate", "box", (1.2, 0, 1.4), (0.5, 0.5, 0.5))]})
    write_sceneeval(scene, tmp_path)
    loaded = read_sceneeval_objects(tmp_path)
    es = build_eval_scene(scene)
    names = list(loaded)
    for name, eo in zip(names, es.objects):
        zup = eo.mesh.copy()
        zup.apply_transform(yup_to_zup())
        assert np.allclose(loaded[name].bounds, zup.bounds, atol=1e-6)
    cm = trimesh.collision.CollisionManager()
    for name in names:
        cm.add_object(name, loaded[name])
    _, pairs = cm.in_collision_internal(return_names=True)
    ids = {name: o.id for name, o in zip(names, es.objects)}
    hit = {frozenset((ids[a], ids[b])) for a, b in pairs}
    ours = {frozenset((a, b)) for a, bs in collisions(es).items() for b in bs}
    assert hit == ours == {frozenset(("table_0", "crate"))}


def test_export_is_deterministic():
    a = scene_to_sceneeval(_two_object_scene()).files()
    b = scene_to_sceneeval(_two_object_scene()).files()
    assert a.keys() == b.keys()
    assert all(a[k] == b[k] for k in a)


def test_same_asset_different_sizes_get_their_own_meshes():
    # AssetLibrary.mesh_for caches by reference only; the exporter must not reuse the wrong size
    small = box_object("a", "table", (1.0, 0, 1.0), (0.6, 0.7, 0.6))
    big = box_object("b", "table", (3.0, 0, 2.0), (1.6, 0.7, 0.9))
    ex = scene_to_sceneeval(box_scene([small, big]))
    sizes = []
    for o in ex.scene_state["scene"]["object"]:
        aid = o["modelId"].split(".", 1)[1]
        sizes.append(tuple(np.round(trimesh.load(io.BytesIO(ex.assets[aid].glb), file_type="glb",
                                                 force="mesh").extents, 6)))
    assert sizes == [(0.6, 0.7, 0.6), (1.6, 0.7, 0.9)]

"""Simulation-ready scenes: MJCF loads in MuJoCo, articulated parts open under a pull, scenes stand still."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from hsm import knowledge
from hsm.assets import AssetLibrary
from hsm.assets.articulation import with_articulation
from hsm.export.mjcf import build_mjcf, write_mjcf
from hsm.room import Room
from hsm.scene import Level, Scene, SceneObject, Transform
from hsm.simulate import simulate

mujoco = pytest.importorskip("mujoco")

ARTICULATED = [
    "wardrobe",
    "dresser",
    "cabinet",
    "nightstand",
    "refrigerator",
    "oven",
    "dishwasher",
    "microwave",
    "washing_machine",
    "toy_chest",
    "chest_freezer",
    "filing_cabinet",
    "desk",
    "vanity",
    "toilet",
    "sideboard",
    "kitchen_island",
]
PULL_N = 15.0
"""Newtons, plus the weight of a lid or a fold-down door it must lift."""


def single(category: str, level: Level = "floor", lib: AssetLibrary | None = None) -> Scene:
    """A 6 x 6 m room with ``category`` standing in its middle."""
    lib = lib or AssetLibrary()
    dims = knowledge.current().objects[category].size.typical
    r = lib.resolve(category, dims, 0)
    assert not isinstance(r, str), r
    obj = SceneObject(
        id=f"{category}_0",
        category=category,
        level=level,
        asset=r.ref,
        transform=Transform(position=(3.0, 0.0, 3.0), yaw_deg=30.0),
        dimensions=r.dimensions,
    )
    scene = Scene(
        text=category,
        room=Room(vertices=[(0, 0), (0, 6), (6, 6), (6, 0)], height=3.0),
        objects=[obj],
    )
    return with_articulation(scene, lib)


def _pull_open(model, which: int, joints, obj_id: str, seconds: float = 2.0) -> tuple[float, float]:
    """Pull the handle of ``joints[which]`` along its opening direction from a fresh start until it is open: the
    share of its range the joint reached and the body's tilt in degrees. A part that gravity holds shut (a lid) is
    pulled harder by what lifting it takes."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    root = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, obj_id)
    q0 = data.xquat[root].copy()
    j = joints[which]
    jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"{obj_id}/{j.name}")
    bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{obj_id}/{j.child}")
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"{obj_id}/{j.child}/handle")
    for _ in range(int(seconds / model.opt.timestep)):
        data.qfrc_applied[:] = 0
        axis, anchor, handle = data.xaxis[jid], data.xanchor[jid], data.site_xpos[sid]
        force = PULL_N
        if j.type == "prismatic":
            direction = axis.copy()
        else:
            direction = np.cross(axis, handle - anchor)
            weight = float(model.body_mass[bid]) * model.opt.gravity
            closing = float(np.cross(data.xipos[bid] - anchor, weight) @ axis)
            if closing < 0:
                force += 1.2 * -closing / max(float(np.linalg.norm(handle - anchor)), 1e-3)
        direction /= max(np.linalg.norm(direction), 1e-9)
        q = float(data.qpos[model.jnt_qposadr[jid]])
        if (math.degrees(q) if j.type == "revolute" else q) >= 0.95 * j.limits[1]:
            force = 0.0  # open: the hand lets go instead of pushing against the stop
        mujoco.mj_applyFT(model, data, force * direction, np.zeros(3), handle, bid, data.qfrc_applied)
        mujoco.mj_step(model, data)
    q = float(data.qpos[model.jnt_qposadr[jid]])
    reached = (math.degrees(q) if j.type == "revolute" else q) / (j.limits[1] - j.limits[0])
    up0, up1 = np.zeros(3), np.zeros(3)
    mujoco.mju_rotVecQuat(up0, np.array([0.0, 0.0, 1.0]), q0)
    mujoco.mju_rotVecQuat(up1, np.array([0.0, 0.0, 1.0]), data.xquat[root])
    return reached, math.degrees(math.acos(float(np.clip(up0 @ up1, -1, 1))))


@pytest.mark.parametrize("category", ARTICULATED)
def test_every_articulated_category_opens_under_a_pull_without_tipping(category: str) -> None:
    lib = AssetLibrary()
    scene = single(category, lib=lib)
    obj = scene.objects[0]
    assert obj.articulation
    mj = build_mjcf(scene, lib, visual=False)
    model = mujoco.MjModel.from_xml_string(mj.xml, assets=mj.meshes)
    for k, j in enumerate(obj.articulation):  # one part at a time, as a hand opens them
        reached, tilt = _pull_open(model, k, obj.articulation, obj.id)
        assert 0.8 <= reached <= 1.02, (category, j.name, reached)
        assert tilt < 5.0, (category, j.name, tilt)


def test_closed_parts_stay_closed_and_the_object_stands_still() -> None:
    lib = AssetLibrary()
    scene = single("wardrobe", lib=lib)
    report = simulate(scene, lib, seconds=1.0).report
    assert report.free_bodies == 1 and report.joints == len(scene.objects[0].articulation)
    assert report.objects[0].verdict == "stable"


def test_mjcf_file_loads_with_meshes_beside_it(tmp_path: Path) -> None:
    lib = AssetLibrary()
    scene = single("dresser", lib=lib)
    out = tmp_path / "x" / "scene.xml"
    model = write_mjcf(scene, out, lib)
    text = out.read_text()
    assert "Up axis: +Z" in text and "metres" in text
    m = mujoco.MjModel.from_xml_path(str(out))
    assert m.njnt == 1 + len(scene.objects[0].articulation)  # the free joint and the drawers
    assert m.nbody == 2 + len(scene.objects[0].articulation)
    for rel in model.meshes:
        assert (out.parent / rel).is_file()
    # the object's yaw became a turn about +Z, its position (x, y, z) -> (x, -z, y)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "dresser_0")
    assert np.allclose(d.xpos[bid], (3.0, -3.0, 0.0), atol=1e-6)
    assert np.allclose(d.xquat[bid], (math.cos(math.radians(15)), 0, 0, math.sin(math.radians(15))), atol=1e-6)


def test_a_floating_cup_is_caught(bedroom_scene) -> None:
    lib = AssetLibrary()
    objs = []
    cup = None
    for o in bedroom_scene.objects:
        if cup is None and o.level == "small":
            cup = o.id
            p = o.transform.position
            o = o.model_copy(
                update={"transform": o.transform.model_copy(update={"position": (p[0], p[1] + 0.4, p[2])})}
            )
        objs.append(o)
    assert cup is not None
    floating = with_articulation(bedroom_scene.model_copy(update={"objects": objs}), lib)
    report = simulate(floating, lib, seconds=1.5).report
    verdicts = {o.id: o.verdict for o in report.objects}
    assert verdicts[cup] == "fell"
    assert report.stable == report.free_bodies - 1


def test_a_generated_bedroom_stands_still(bedroom_scene) -> None:
    lib = AssetLibrary()
    report = simulate(bedroom_scene, lib, seconds=3.0).report
    assert report.free_bodies >= 8 and report.joints >= 3
    assert not report.exploded
    assert report.stable == report.free_bodies, report.unstable()


def test_a_generated_kitchen_stands_still() -> None:
    import hsm

    scene = hsm.generate(
        "A kitchen with a refrigerator, an oven, a dishwasher, counters along the walls, a kitchen "
        "island with three stools, a microwave on the counter, a kettle, plates and cups.",
        seed=1,
    )
    report = simulate(scene, AssetLibrary(), seconds=3.0).report
    assert report.joints >= 4 and not report.exploded
    assert report.stable == report.free_bodies, report.unstable()


def test_an_exploding_scene_is_reported_as_such() -> None:
    lib = AssetLibrary()
    scene = single("mug", level="small", lib=lib)
    mug = scene.objects[0]
    # 30 cm inside the floor: the contact shoots it out of the room, which is never 'stable'
    buried = mug.model_copy(update={"transform": mug.transform.model_copy(update={"position": (3.0, -0.3, 3.0)})})
    report = simulate(scene.model_copy(update={"objects": [buried]}), lib, seconds=1.0).report
    assert report.exploded and report.stable == 0
    assert report.objects[0].verdict == "exploded"


def test_a_cup_on_an_inner_shelf_stays_on_it() -> None:
    lib = AssetLibrary()
    shelf_scene = single("bookshelf", lib=lib)
    shelf = shelf_scene.objects[0]
    dims = knowledge.current().objects["bookshelf"].size.typical
    inner = [r for r in lib.resolve("bookshelf", dims, 0).regions if not r.is_top]
    assert inner
    region = min(inner, key=lambda r: r.height)
    xs, zs = zip(*region.polygon, strict=True)
    cx, cz = (min(xs) + max(xs)) / 2, (min(zs) + max(zs)) / 2
    r = lib.resolve("mug", knowledge.current().objects["mug"].size.typical, 0)
    # the shelf stands at (3, 0, 3) turned 30°: the cup's world position on its lowest inner shelf
    yaw = math.radians(shelf.transform.yaw_deg)
    wx = 3.0 + cx * math.cos(yaw) + cz * math.sin(yaw)
    wz = 3.0 - cx * math.sin(yaw) + cz * math.cos(yaw)
    cup = SceneObject(
        id="mug_0",
        category="mug",
        level="small",
        asset=r.ref,
        dimensions=r.dimensions,
        transform=Transform(position=(wx, region.height, wz), yaw_deg=shelf.transform.yaw_deg),
    )
    scene = shelf_scene.model_copy(update={"objects": [shelf, cup]})
    report = simulate(scene, lib, seconds=2.0).report
    verdicts = {o.id: o.verdict for o in report.objects}
    assert verdicts == {"bookshelf_0": "stable", "mug_0": "stable"}, report.objects


def _pack(folder: Path) -> Path:
    """An asset pack of two cabinets: one whose manifest declares its door's hinge, one without joints."""
    import trimesh

    folder.mkdir()
    for name in ("hinged", "plain"):
        s = trimesh.Scene()
        carcass = trimesh.creation.box((0.6, 0.8, 0.38), trimesh.transformations.translation_matrix((0, 0.4, -0.01)))
        door = trimesh.creation.box((0.58, 0.76, 0.02), trimesh.transformations.translation_matrix((0, 0.4, 0.19)))
        s.add_geometry(carcass, node_name="carcass", geom_name="carcass")
        s.add_geometry(door, node_name="door", geom_name="door")
        s.export(folder / f"{name}.glb")
    hinge = {
        "child": "door_0",
        "type": "revolute",
        "axis": [0, -1, 0],
        "origin": [-0.29, 0.4, 0.2],
        "limits": [0, 100],
        "handle": [0.25, 0.4, 0.2],
        "parts": ["door"],
    }
    manifest = {
        "entries": [
            {"file": "hinged.glb", "category": "cabinet", "joints": [hinge]},
            {"file": "plain.glb", "category": "nightstand"},
        ]
    }
    (folder / "manifest.json").write_text(json.dumps(manifest))
    return folder


def test_an_asset_pack_declares_joints_in_its_manifest(tmp_path: Path) -> None:
    from hsm.assets.indexer import index_folder

    catalog = index_folder(_pack(tmp_path / "pack"), embedder="lexical")
    assert not catalog.warnings, catalog.warnings
    path = catalog.save(tmp_path / "catalog.json")
    assert json.loads(path.read_text())["entries"][1].get("joints") is None  # no empty field
    lib = AssetLibrary(catalog=path, assets_only=True)
    scene = single("cabinet", lib=lib)
    obj = scene.objects[0]
    assert obj.asset.source == "catalog" and [j.name for j in obj.articulation] == ["door_0"]
    mj = build_mjcf(scene, lib, visual=False)
    model = mujoco.MjModel.from_xml_string(mj.xml, assets=mj.meshes)
    reached, tilt = _pull_open(model, 0, obj.articulation, obj.id)
    assert reached >= 0.8 and tilt < 5.0
    assert not any("rigid" in n for n in mj.notes)
    rigid = single("nightstand", lib=lib)
    assert rigid.objects[0].asset.source == "catalog" and not rigid.objects[0].articulation
    assert any("rigid (its asset pack declares no joints)" in n for n in build_mjcf(rigid, lib, visual=False).notes)

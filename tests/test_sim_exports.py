"""URDF and USD physics exports, and the simulation commands' handling of bad input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hsm.cli import app
from hsm.scene import Scene

runner = CliRunner()


def test_urdf_files_parse_and_carry_the_joints(bedroom_dir: Path, tmp_path: Path) -> None:
    yourdfpy = pytest.importorskip("yourdfpy")
    out = tmp_path / "urdf"
    r = runner.invoke(app, ["export-urdf", str(bedroom_dir), "-o", str(out)])
    assert r.exit_code == 0, r.output
    scene = Scene.load(bedroom_dir / "scene.json")
    poses = json.loads((out / "scene.json").read_text())
    assert poses["up_axis"] == "+Z" and "radians" in poses["units"]
    assert [p["id"] for p in poses["objects"]] == [o.id for o in scene.objects]
    for obj, pose in zip(scene.objects, poses["objects"], strict=True):
        robot = yourdfpy.URDF.load(str(out / pose["urdf"]), load_meshes=False, build_scene_graph=False)
        assert robot.validate(), obj.id
        assert len(robot.robot.joints) == len(obj.articulation)
        x, y, z = obj.transform.position
        assert np.allclose(pose["position"], (x, -z, y), atol=1e-5)
        for j, spec in zip(robot.robot.joints, obj.articulation, strict=True):
            assert j.type == spec.type
            if spec.type == "revolute":
                assert j.limit.upper == pytest.approx(np.radians(spec.limits[1]), abs=1e-5)
        assert all(link.inertial.mass > 0 for link in robot.robot.links)
    wardrobe = yourdfpy.URDF.load(str(out / "wardrobe_0.urdf"), mesh_dir=str(out))
    assert len(wardrobe.actuated_joint_names) == len(scene.object("wardrobe_0").articulation)
    # exporting again into the same folder replaces the files, and leaves what else is there alone
    (out / "notes.txt").write_text("mine")
    before = (out / "wardrobe_0.urdf").read_bytes()
    r = runner.invoke(app, ["export-urdf", str(bedroom_dir), "-o", str(out)])
    assert r.exit_code == 0, r.output
    assert (out / "wardrobe_0.urdf").read_bytes() == before and (out / "notes.txt").read_text() == "mine"


def test_usd_has_joints_with_limits_mass_properties_and_articulation_roots(bedroom_dir: Path, tmp_path: Path) -> None:
    pytest.importorskip("pxr")
    from pxr import Usd, UsdPhysics

    out = tmp_path / "scene.usda"
    r = runner.invoke(app, ["export-usd", str(bedroom_dir), "-o", str(out)])
    assert r.exit_code == 0, r.output
    scene = Scene.load(bedroom_dir / "scene.json")
    stage = Usd.Stage.Open(str(out))
    joints = [p for p in stage.Traverse() if p.IsA(UsdPhysics.RevoluteJoint) or p.IsA(UsdPhysics.PrismaticJoint)]
    assert len(joints) == sum(len(o.articulation) for o in scene.objects) > 0
    for p in joints:
        j = UsdPhysics.RevoluteJoint(p) if p.IsA(UsdPhysics.RevoluteJoint) else UsdPhysics.PrismaticJoint(p)
        lo, hi = j.GetLowerLimitAttr().Get(), j.GetUpperLimitAttr().Get()
        assert hi - lo > (80.0 if p.IsA(UsdPhysics.RevoluteJoint) else 0.1)  # degrees, metres
        assert lo == 0.0 or hi == 0.0  # closed at one end
        body1 = stage.GetPrimAtPath(j.GetBody1Rel().GetTargets()[0])
        assert body1.HasAPI(UsdPhysics.RigidBodyAPI) and body1.HasAPI(UsdPhysics.MassAPI)
    for o in scene.objects:
        prim = stage.GetPrimAtPath(f"/World/Objects/{o.id}")
        assert prim.HasAPI(UsdPhysics.ArticulationRootAPI) == bool(o.articulation)
        mass = UsdPhysics.MassAPI(prim)
        assert mass.GetDiagonalInertiaAttr().Get() is not None and mass.GetCenterOfMassAttr().Get() is not None


@pytest.mark.parametrize("command", ["simulate", "export-mjcf", "export-urdf"])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(command: str, tmp_path: Path, bedroom_dir: Path) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    old = tmp_path / "old"
    old.mkdir()
    data = json.loads((bedroom_dir / "scene.json").read_text())
    data["schema_version"] = "0.1"
    (old / "scene.json").write_text(json.dumps(data))
    for scene_dir in (empty, old, tmp_path / "missing"):
        out = tmp_path / "out" / ("scene.xml" if command == "export-mjcf" else "o")
        args = [command, str(scene_dir)] + ([] if command == "simulate" else ["-o", str(out)])
        r = runner.invoke(app, args)
        assert r.exit_code == 2, r.output
        assert r.output.startswith("error: ") and len(r.output.strip().splitlines()) == 1, r.output
        assert not (tmp_path / "out").exists()
    assert sorted(p.name for p in empty.iterdir()) == [] and sorted(p.name for p in old.iterdir()) == ["scene.json"]


def test_simulate_command_prints_and_writes_the_report(bedroom_dir: Path, tmp_path: Path) -> None:
    pytest.importorskip("mujoco")
    out = tmp_path / "sim.json"
    r = runner.invoke(app, ["simulate", str(bedroom_dir), "--seconds", "1", "-o", str(out)])
    assert r.exit_code == 0, r.output
    report = json.loads(out.read_text())
    assert report["free_bodies"] == len(report["objects"]) > 0
    assert "free bodies stable" in r.output.splitlines()[-1]
    r = runner.invoke(app, ["simulate", str(bedroom_dir), "--seconds", "-1", "-o", str(tmp_path / "x.json")])
    assert r.exit_code == 2 and not (tmp_path / "x.json").exists()


def test_real_meshes_are_decomposed_by_coacd_and_cached(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    pytest.importorskip("coacd")
    import trimesh

    from hsm.export.physics import convex_pieces, object_physics

    monkeypatch.setenv("HSM_CACHE", str(tmp_path / "cache"))
    # a U-shaped bracket without part names (an asset-pack mesh): far from convex
    boxes = [
        trimesh.creation.box((0.6, 0.05, 0.3)),
        trimesh.creation.box((0.05, 0.4, 0.3), trimesh.transformations.translation_matrix((-0.275, 0.225, 0))),
        trimesh.creation.box((0.05, 0.4, 0.3), trimesh.transformations.translation_matrix((0.275, 0.225, 0))),
    ]
    bracket = trimesh.boolean.union(boxes, engine="manifold")
    assert bracket.is_watertight
    pieces = convex_pieces(bracket)
    assert len(pieces) >= 3
    cached = list((tmp_path / "cache" / "coacd").glob("*.npz"))
    assert len(cached) == 1
    again = convex_pieces(bracket)
    assert [len(p.vertices) for p in again] == [len(p.vertices) for p in pieces]
    # the open side stays open: no piece fills the space between the arms
    assert not any(p.contains([[0.0, 0.25, 0.0]])[0] for p in pieces)
    open_mesh = bracket.copy()
    open_mesh.update_faces(np.arange(len(open_mesh.faces)) != 0)  # one face missing: not watertight
    phys = object_physics(open_mesh, "box")
    assert phys.notes and "convex hull" in phys.notes[0]


def test_generate_settle_keeps_rested_small_objects_and_says_so(tmp_path: Path) -> None:
    pytest.importorskip("mujoco")
    text = "A study with a desk, an office chair and a bookshelf, a lamp and a mug on the desk."
    plain, settled = tmp_path / "plain", tmp_path / "settled"
    for out, extra in ((plain, []), (settled, ["--settle"])):
        r = runner.invoke(app, ["generate", text, "-o", str(out), "--no-views", "-q", *extra])
        assert r.exit_code == 0, r.output
    a, b = Scene.load(plain / "scene.json"), Scene.load(settled / "scene.json")
    assert a.report.settle is None and "settle" not in (plain / "scene.json").read_text()
    assert b.report.settle is not None and b.report.settle.seconds == 3.0
    assert len(a.objects) == len(b.objects)
    for oa, ob in zip(a.objects, b.objects, strict=True):
        if oa.level != "small":
            assert oa == ob
        else:
            assert np.linalg.norm(np.subtract(oa.transform.position, ob.transform.position)) < 0.02
    assert a.report.warnings == b.report.warnings

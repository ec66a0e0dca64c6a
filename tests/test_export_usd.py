"""USD export: prims per object, metadata, scale and axis, colliders on everything, masses, rigid bodies."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import trimesh
from typer.testing import CliRunner

from hsm.assets import AssetLibrary
from hsm.cli import app
from hsm.export.physics import convex_pieces, density_for, hull_volume, object_physics
from hsm.export.usd import Y_TO_Z, prim_name
from hsm.scene import Scene

pxr = pytest.importorskip("pxr")
from pxr import Usd, UsdGeom, UsdPhysics, UsdShade  # noqa: E402

runner = CliRunner()


def _export(scene_dir, out, *args):
    r = runner.invoke(app, ["export-usd", str(scene_dir), "-o", str(out), *args])
    assert r.exit_code == 0, r.output
    return Usd.Stage.Open(str(out))


def _glb_world_bounds(scene_dir, object_id):
    ts: Any = trimesh.load(scene_dir / "scene.glb", force="scene")
    matrix, geom = ts.graph[object_id]
    return ts.geometry[geom].copy().apply_transform(matrix).bounds


def _object_prims(stage):
    return [p for p in stage.GetPrimAtPath("/World/Objects").GetChildren() if p.IsA(UsdGeom.Xform)]


def _has_collider(prim):
    return any(d.HasAPI(UsdPhysics.CollisionAPI) for d in Usd.PrimRange(prim))


def test_export_usd_z_up(bedroom_dir, tmp_path):
    scene = Scene.load(bedroom_dir / "scene.json")
    stage = _export(bedroom_dir, tmp_path / "scene.usda")
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert UsdPhysics.GetStageKilogramsPerUnit(stage) == 1.0
    assert stage.GetDefaultPrim().GetPath() == "/World"
    phys = UsdPhysics.Scene(stage.GetPrimAtPath("/World/PhysicsScene"))
    assert tuple(phys.GetGravityDirectionAttr().Get()) == (0.0, 0.0, -1.0)

    prims = _object_prims(stage)
    assert len(prims) == len(scene.objects)
    by_id = {p.GetAttribute("hsm:id").Get(): p for p in prims}
    assert set(by_id) == {o.id for o in scene.objects}
    for o in scene.objects:
        p = by_id[o.id]
        assert p.GetName() == o.id
        assert p.GetAttribute("hsm:category").Get() == o.category
        assert p.GetAttribute("hsm:description").Get() == o.description
        parent = o.support.parent_id if o.support else None
        assert p.GetAttribute("hsm:supportParent").Get() == (parent or "")
        assert _has_collider(p), f"{o.id} has no collider"
        mass = UsdPhysics.MassAPI(p).GetMassAttr().Get()
        assert 0.02 <= mass <= 400
        assert p.HasAPI(UsdPhysics.RigidBodyAPI) == (o.level == "small")  # furniture static, small dynamic
        visual = UsdGeom.Mesh(stage.GetPrimAtPath(p.GetPath().AppendChild("visual")))
        assert visual and len(visual.GetFaceVertexCountsAttr().Get()) > 0
        bound = UsdShade.MaterialBindingAPI(visual.GetPrim()).GetDirectBindingRel().GetTargets()
        subsets = UsdShade.MaterialBindingAPI(visual.GetPrim()).GetMaterialBindSubsets()
        assert bound or subsets  # materials survive
    for piece in stage.GetPrimAtPath("/World/Room").GetChildren():
        assert piece.HasAPI(UsdPhysics.CollisionAPI)

    # world bounds of the render meshes (colliders are "guide" purpose) equal the GLB's, turned Z-up
    cache = UsdGeom.BBoxCache(Usd.TimeCode.Default(), [UsdGeom.Tokens.default_])
    for oid in ("bed_0", "wardrobe_0", "painting_0"):
        rng = cache.ComputeWorldBound(by_id[oid]).ComputeAlignedRange()
        lo, hi = _glb_world_bounds(bedroom_dir, oid)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        z_up = corners @ Y_TO_Z.T
        np.testing.assert_allclose(np.array(rng.GetMin()), z_up.min(axis=0), atol=1e-4)
        np.testing.assert_allclose(np.array(rng.GetMax()), z_up.max(axis=0), atol=1e-4)
    bed = cache.ComputeWorldBound(by_id["bed_0"]).ComputeAlignedRange()
    assert abs(bed.GetMin()[2] - scene.object("bed_0").bottom()) < 1e-4  # its height is along +Z now


def test_export_usd_y_up_binary_all_static(bedroom_dir, tmp_path):
    stage = _export(bedroom_dir, tmp_path / "scene.usdc", "--up-axis", "Y", "--dynamic", "none")
    assert stage.GetRootLayer().GetFileFormat().formatId == "usdc"
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y
    prims = _object_prims(stage)
    assert not any(p.HasAPI(UsdPhysics.RigidBodyAPI) for p in prims)
    cache = UsdGeom.BBoxCache(Usd.TimeCode.Default(), [UsdGeom.Tokens.default_])
    rng = cache.ComputeWorldBound(stage.GetPrimAtPath("/World/Objects/bed_0")).ComputeAlignedRange()
    lo, hi = _glb_world_bounds(bedroom_dir, "bed_0")
    np.testing.assert_allclose(np.array(rng.GetMin()), lo, atol=1e-4)
    np.testing.assert_allclose(np.array(rng.GetMax()), hi, atol=1e-4)
    stage = _export(bedroom_dir, tmp_path / "all.usda", "--dynamic", "all")
    assert all(p.HasAPI(UsdPhysics.RigidBodyAPI) for p in _object_prims(stage))


def test_export_usd_bad_inputs(bedroom_dir, tmp_path):
    for args in (
        ["-o", str(tmp_path / "s.obj")],
        ["-o", str(tmp_path / "s.usda"), "--up-axis", "X"],
        ["-o", str(tmp_path / "s.usda"), "--dynamic", "some"],
    ):
        r = runner.invoke(app, ["export-usd", str(bedroom_dir), *args])
        assert r.exit_code == 2 and r.output.startswith("error: ") and len(r.output.strip().splitlines()) == 1
    r = runner.invoke(app, ["export-usd", str(tmp_path / "none"), "-o", str(tmp_path / "s.usda")])
    assert r.exit_code == 2 and "no scene.json" in r.output
    assert not list(tmp_path.glob("s.*")) and not list(tmp_path.glob(".s.*"))


def test_convex_pieces_cover_the_mesh_and_masses_are_plausible():
    lib = AssetLibrary()
    shelf = lib.resolve("bookshelf", (0.9, 1.8, 0.35)).mesh
    pieces = convex_pieces(shelf)
    assert len(pieces) > 3  # boards, not one hull that would fill the shelves
    for h in pieces:
        assert h.is_watertight and h.is_winding_consistent and hull_volume(h) > 0
        assert abs(hull_volume(h) - h.volume) < 1e-9
    lo = np.min([h.bounds[0] for h in pieces], axis=0)
    hi = np.max([h.bounds[1] for h in pieces], axis=0)
    np.testing.assert_allclose(lo, shelf.bounds[0], atol=1e-6)
    np.testing.assert_allclose(hi, shelf.bounds[1], atol=1e-6)
    sofa = object_physics(lib.resolve("sofa", (2.0, 0.85, 0.9)).mesh, "sofa")
    chair = object_physics(lib.resolve("chair", (0.45, 0.9, 0.5)).mesh, "chair")
    cup = object_physics(lib.resolve("mug", (0.09, 0.1, 0.09)).mesh, "mug")
    assert 20 < sofa.mass < 250 and 2 < chair.mass < 20 and 0.02 <= cup.mass < 1.0
    assert density_for("sofa") < density_for("bookshelf") < density_for("mug")
    # a mesh without part information: split into pieces, one hull each
    two: Any = trimesh.util.concatenate(
        [trimesh.creation.box((1, 1, 1)), trimesh.creation.box((1, 1, 1)).apply_translation((3, 0, 0))]
    )
    assert len(convex_pieces(two)) == 2


def test_prim_names_are_valid_and_unique():
    taken: set[str] = set()
    assert prim_name("bed_0", taken) == "bed_0"
    assert prim_name("bed_0", taken) == "bed_0_1"
    assert prim_name("3 books/left", taken) == "_3_books_left"

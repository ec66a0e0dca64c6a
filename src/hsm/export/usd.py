"""USD export (``usd-core``): a stage Isaac Sim / Omniverse open as it is.

Layout of the stage (``/World`` is the default prim)::

    /World/PhysicsScene            UsdPhysics.Scene, gravity 9.81 m/s² down the up axis
    /World/Looks/<colour>          one UsdPreviewSurface material per distinct face colour
    /World/Room/floor, wall_<i>_<k> the room shell: static colliders
    /World/Objects/<id>            one Xform per object (translate, orient, scale), with
        hsm:id, hsm:category, hsm:description, hsm:level, hsm:supportParent, hsm:supportRegion,
        MassAPI (mass from a density prior), RigidBodyAPI when dynamic, a physics material
        (friction, restitution), ArticulationRootAPI when it has doors, drawers or lids
      visual                       Mesh: points, flat normals, displayColor, GeomSubsets per material
      collision/hull_<k>           convex Meshes with CollisionAPI + MeshCollisionAPI(convexHull),
                                   purpose "guide" (not rendered)
      <link>                       a door, drawer or lid: Xform at its joint's origin, RigidBodyAPI,
                                   MassAPI (mass, centre of mass, principal inertia), visual, collision
      joints/<name>                PhysicsRevoluteJoint (limits in degrees) or PhysicsPrismaticJoint
                                   (metres), body0 the object, body1 the link

Units are metres (``metersPerUnit = 1``, ``kilogramsPerUnit = 1``). With ``up_axis="Z"``
(Isaac Sim's default) the project's +Y-up frame is turned by +90° about X:
``(x, y, z) -> (x, -z, y)``, so yaw about +Y becomes a rotation about +Z and an object's
local frame is Z-up too. ``dynamic`` picks the rigid bodies: ``small`` (default: objects
on furniture), ``none`` or ``all``; everything else is a static collider.
"""

from __future__ import annotations

import math
import os
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import trimesh

from ..assets import AssetLibrary
from ..errors import InputError
from ..render.geometry import face_colors
from ..scene import Joint, Scene, SceneObject
from .glb import room_meshes
from .physics import LinkPhysics, object_physics

UpAxis = Literal["Y", "Z"]
Dynamic = Literal["small", "none", "all"]

Y_TO_Z = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
"""Rotation taking the project's +Y-up coordinates to +Z-up ones (+90° about X)."""
GRAVITY = 9.81


@dataclass
class UsdSummary:
    path: Path
    objects: int
    colliders: int
    dynamic: int
    materials: int
    joints: int = 0


def _frame(up_axis: UpAxis) -> np.ndarray:
    return Y_TO_Z if up_axis == "Z" else np.eye(3)


def prim_name(object_id: str, taken: set[str]) -> str:
    """A valid, unique USD prim name for an object id (``bed_0`` stays ``bed_0``)."""
    name = re.sub(r"[^A-Za-z0-9_]", "_", object_id) or "object"
    if name[0].isdigit():
        name = "_" + name
    base, k = name, 1
    while name in taken:
        name, k = f"{base}_{k}", k + 1
    taken.add(name)
    return name


def _rgb(c: np.ndarray) -> tuple[int, int, int]:
    return int(c[0]), int(c[1]), int(c[2])


def _linear(srgb: np.ndarray) -> np.ndarray:
    """sRGB 0..1 to linear (UsdPreviewSurface colours are linear)."""
    c = np.asarray(srgb, dtype=float)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


class _Writer:
    def __init__(self, up_axis: UpAxis) -> None:
        from pxr import Sdf, Usd, UsdGeom, UsdPhysics

        self.C = _frame(up_axis)
        self.stage = Usd.Stage.CreateInMemory()
        UsdGeom.SetStageUpAxis(self.stage, UsdGeom.Tokens.z if up_axis == "Z" else UsdGeom.Tokens.y)
        UsdGeom.SetStageMetersPerUnit(self.stage, 1.0)
        UsdPhysics.SetStageKilogramsPerUnit(self.stage, 1.0)
        world = UsdGeom.Xform.Define(self.stage, "/World")
        self.stage.SetDefaultPrim(world.GetPrim())
        scene = UsdPhysics.Scene.Define(self.stage, "/World/PhysicsScene")
        down = -self.C @ np.array([0.0, 1.0, 0.0])
        scene.CreateGravityDirectionAttr().Set(tuple(float(x) for x in down))
        scene.CreateGravityMagnitudeAttr().Set(GRAVITY)
        UsdGeom.Scope.Define(self.stage, "/World/Looks")
        self.materials: dict[tuple[int, int, int], Sdf.Path] = {}

    def material(self, rgb: tuple[int, int, int]) -> Any:
        from pxr import Gf, Sdf, UsdShade

        if rgb not in self.materials:
            path = Sdf.Path(f"/World/Looks/C_{rgb[0]:02x}{rgb[1]:02x}{rgb[2]:02x}")
            mat = UsdShade.Material.Define(self.stage, path)
            shader = UsdShade.Shader.Define(self.stage, path.AppendChild("PreviewSurface"))
            shader.CreateIdAttr("UsdPreviewSurface")
            lin = _linear(np.asarray(rgb) / 255.0)
            shader.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f).Set(Gf.Vec3f(*map(float, lin)))
            shader.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(0.6)
            shader.CreateInput("metallic", Sdf.ValueTypeNames.Float).Set(0.0)
            mat.CreateSurfaceOutput().ConnectToSource(shader.ConnectableAPI(), "surface")
            self.materials[rgb] = path
        return UsdShade.Material.Get(self.stage, self.materials[rgb])

    def mesh(self, path: str, mesh: trimesh.Trimesh, with_materials: bool) -> Any:
        """A flat-shaded Mesh prim of ``mesh`` (already in the stage frame) with its face colours."""
        from pxr import UsdGeom, UsdShade, Vt

        m = UsdGeom.Mesh.Define(self.stage, path)
        v = np.asarray(mesh.vertices, dtype=float)
        f = np.asarray(mesh.faces, dtype=np.int64)
        m.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(v.astype(np.float32)))
        m.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(len(f), 3, dtype=np.int32)))
        m.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(f.ravel().astype(np.int32)))
        m.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
        lo, hi = v.min(axis=0), v.max(axis=0)
        m.CreateExtentAttr(Vt.Vec3fArray.FromNumpy(np.stack([lo, hi]).astype(np.float32)))
        if not with_materials:
            return m
        tri = v[f]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        m.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(np.repeat(n, 3, axis=0).astype(np.float32)))
        m.SetNormalsInterpolation(UsdGeom.Tokens.faceVarying)
        colors = face_colors(mesh)
        dc = m.CreateDisplayColorPrimvar(UsdGeom.Tokens.uniform)
        dc.Set(Vt.Vec3fArray.FromNumpy(_linear(colors / 255.0).astype(np.float32)))
        unique, inverse = np.unique(colors, axis=0, return_inverse=True)
        inverse = inverse.ravel()
        binding = UsdShade.MaterialBindingAPI.Apply(m.GetPrim())
        if len(unique) == 1:
            binding.Bind(self.material(_rgb(unique[0])))
            return m
        for k, rgb in enumerate(unique):
            subset = binding.CreateMaterialBindSubset(
                f"mat_{k}", Vt.IntArray.FromNumpy(np.nonzero(inverse == k)[0].astype(np.int32)), UsdGeom.Tokens.face
            )
            UsdShade.MaterialBindingAPI.Apply(subset.GetPrim()).Bind(self.material(_rgb(rgb)))
        binding.SetMaterialBindSubsetsFamilyType(UsdGeom.Tokens.partition)
        return m

    def collider(self, path: str, mesh: trimesh.Trimesh, approximation: str) -> None:
        from pxr import UsdGeom, UsdPhysics

        m = self.mesh(path, mesh, with_materials=False)
        m.CreatePurposeAttr(UsdGeom.Tokens.guide)
        UsdPhysics.CollisionAPI.Apply(m.GetPrim())
        UsdPhysics.MeshCollisionAPI.Apply(m.GetPrim()).CreateApproximationAttr(approximation)

    def to_stage(self, mesh: trimesh.Trimesh) -> trimesh.Trimesh:
        out = mesh.copy()
        out.vertices = np.asarray(mesh.vertices, dtype=float) @ self.C.T
        return out


def _mass(prim: Any, link: LinkPhysics | None, mass: float, C: np.ndarray, offset: np.ndarray | None = None) -> None:
    """MassAPI: the mass, and with a link its centre of mass and principal inertia (stage frame)."""
    from pxr import Gf, UsdPhysics

    api = UsdPhysics.MassAPI.Apply(prim)
    api.CreateMassAttr(float(mass))
    if link is None:
        return
    com = C @ link.com - (offset if offset is not None else 0.0)
    api.CreateCenterOfMassAttr(Gf.Vec3f(*map(float, com)))
    inertia = C @ link.inertia @ C.T
    moments, axes = np.linalg.eigh(0.5 * (inertia + inertia.T))
    if np.linalg.det(axes) < 0:
        axes[:, 0] = -axes[:, 0]
    from scipy.spatial.transform import Rotation

    x, y, z, qw = Rotation.from_matrix(axes).as_quat()  # principal frame -> local frame
    api.CreateDiagonalInertiaAttr(Gf.Vec3f(*map(float, np.maximum(moments, 1e-9))))
    api.CreatePrincipalAxesAttr(Gf.Quatf(float(qw), float(x), float(y), float(z)))


def _material(stage: Any, w: _Writer, prim: Any, friction: float, restitution: float) -> None:
    """A physics material (friction, restitution) bound to the object's colliders."""
    from pxr import Sdf, UsdPhysics, UsdShade

    key = f"/World/Looks/Physics_f{int(round(friction * 100)):03d}_r{int(round(restitution * 100)):03d}"
    if not stage.GetPrimAtPath(key):
        mat = UsdShade.Material.Define(stage, Sdf.Path(key))
        api = UsdPhysics.MaterialAPI.Apply(mat.GetPrim())
        api.CreateStaticFrictionAttr(float(friction))
        api.CreateDynamicFrictionAttr(float(friction))
        api.CreateRestitutionAttr(float(restitution))
    UsdShade.MaterialBindingAPI.Apply(prim).Bind(
        UsdShade.Material.Get(stage, Sdf.Path(key)), UsdShade.Tokens.weakerThanDescendants, "physics"
    )


_AXIS = {0: "X", 1: "Y", 2: "Z"}


def _joint(stage: Any, path: str, body0: Any, body1: Any, origin: np.ndarray, j: Joint, C: np.ndarray) -> None:
    """A revolute or prismatic UsdPhysics joint at the link's origin; a negative axis flips the limits."""
    from pxr import Gf, UsdPhysics

    axis = C @ np.asarray(j.axis, dtype=float)
    k = int(np.argmax(np.abs(axis)))
    sign = float(np.sign(axis[k]))
    lo, hi = (j.limits[0], j.limits[1]) if sign > 0 else (-j.limits[1], -j.limits[0])
    joint = (UsdPhysics.RevoluteJoint if j.type == "revolute" else UsdPhysics.PrismaticJoint).Define(stage, path)
    joint.CreateAxisAttr(_AXIS[k])
    joint.CreateBody0Rel().SetTargets([body0])
    joint.CreateBody1Rel().SetTargets([body1])
    joint.CreateLocalPos0Attr(Gf.Vec3f(*map(float, origin)))
    joint.CreateLocalRot0Attr(Gf.Quatf(1.0, 0.0, 0.0, 0.0))
    joint.CreateLocalPos1Attr(Gf.Vec3f(0.0, 0.0, 0.0))
    joint.CreateLocalRot1Attr(Gf.Quatf(1.0, 0.0, 0.0, 0.0))
    joint.CreateLowerLimitAttr(float(lo))
    joint.CreateUpperLimitAttr(float(hi))


def _is_dynamic(obj: SceneObject, dynamic: Dynamic) -> bool:
    return dynamic == "all" or (dynamic == "small" and obj.level == "small")


def build_stage(
    scene: Scene, assets: AssetLibrary | None = None, up_axis: UpAxis = "Z", dynamic: Dynamic = "small"
) -> tuple[Any, UsdSummary]:
    """The in-memory ``Usd.Stage`` of ``scene`` and counts of what it holds."""
    from pxr import Gf, Sdf, UsdGeom, UsdPhysics

    if up_axis not in ("Y", "Z"):
        raise InputError(f"--up-axis must be Y or Z, got {up_axis!r}")
    if dynamic not in ("small", "none", "all"):
        raise InputError(f"--dynamic must be small, none or all, got {dynamic!r}")
    assets = assets or AssetLibrary()
    w = _Writer(up_axis)
    stage = w.stage
    stage.SetMetadataByDictKey("customLayerData", "hsm:text", scene.text)
    stage.SetMetadataByDictKey("customLayerData", "hsm:seed", scene.seed)
    UsdGeom.Xform.Define(stage, "/World/Room")
    n_colliders = 0
    for name, mesh in room_meshes(scene).items():
        if name.startswith("room/"):
            prim_path = "/World/Room/" + name.split("/", 1)[1]
        else:  # a building's room: <room id>/room/<piece> -> /World/Room/<room id>/<piece>
            rid, _, piece = name.split("/", 2)
            prim_path = f"/World/Room/{re.sub(r'[^A-Za-z0-9_]', '_', rid)}/{piece}"
            UsdGeom.Xform.Define(stage, prim_path.rsplit("/", 1)[0])
        m = w.mesh(prim_path, w.to_stage(mesh), with_materials=True)
        UsdPhysics.CollisionAPI.Apply(m.GetPrim())
        # the floor polygon may be concave: a static triangle-mesh collider; wall pieces are boxes
        approx = "none" if name.endswith("room/floor") else "convexHull"
        UsdPhysics.MeshCollisionAPI.Apply(m.GetPrim()).CreateApproximationAttr(approx)
        n_colliders += 1
    UsdGeom.Xform.Define(stage, "/World/Objects")
    taken: set[str] = set()
    n_dynamic = n_joints = 0
    for obj in scene.objects:
        path = f"/World/Objects/{prim_name(obj.id, taken)}"
        x = UsdGeom.Xform.Define(stage, path)
        t = w.C @ np.asarray(obj.transform.position, dtype=float)
        sx, sy, sz = obj.transform.scale
        half = math.radians(obj.transform.yaw_deg) / 2
        axis = w.C @ np.array([0.0, 1.0, 0.0])
        x.AddTranslateOp().Set(Gf.Vec3d(*map(float, t)))
        x.AddOrientOp().Set(Gf.Quatf(math.cos(half), *map(float, axis * math.sin(half))))
        scale = np.abs(w.C @ np.array([sx, sy, sz]))
        x.AddScaleOp().Set(Gf.Vec3f(*map(float, scale)))
        prim = x.GetPrim()
        attrs = {
            "hsm:id": obj.id,
            "hsm:category": obj.category,
            "hsm:description": obj.description,
            "hsm:level": obj.level,
            "hsm:supportParent": (obj.support.parent_id or "") if obj.support else "",
            "hsm:supportRegion": obj.support.region_id if obj.support else "",
            "hsm:motif": obj.motif_id or "",
        }
        for key, value in attrs.items():
            prim.CreateAttribute(key, Sdf.ValueTypeNames.String, custom=True).Set(value)
        mesh = assets.mesh_for(obj.asset, obj.dimensions)
        joints = list(obj.articulation)
        phys = object_physics(mesh, obj.category, joints, obj.asset.params.get("material"))
        links = {lk.name: lk for lk in phys.links}
        body = links.get("body") or phys.links[0]
        w.mesh(f"{path}/visual", w.to_stage(body.mesh), with_materials=True)
        UsdGeom.Scope.Define(stage, f"{path}/collision")
        for k, hull in enumerate(body.hulls):
            w.collider(f"{path}/collision/hull_{k}", w.to_stage(hull), "convexHull")
        n_colliders += len(body.hulls)
        _mass(prim, body, body.mass if joints else phys.mass, w.C)
        prim.CreateAttribute("hsm:density", Sdf.ValueTypeNames.Float, custom=True).Set(phys.density)
        prim.CreateAttribute("hsm:material", Sdf.ValueTypeNames.String, custom=True).Set(phys.material)
        _material(stage, w, prim, phys.friction, phys.restitution)
        if _is_dynamic(obj, dynamic):
            UsdPhysics.RigidBodyAPI.Apply(prim)
            n_dynamic += 1
        if joints:
            UsdPhysics.ArticulationRootAPI.Apply(prim)
            UsdGeom.Scope.Define(stage, f"{path}/joints")
        for j in joints:
            lk = links.get(j.child)
            if lk is None:
                continue
            origin = w.C @ np.asarray(j.origin, dtype=float)
            lpath = f"{path}/{prim_name(j.child, set())}"
            lx = UsdGeom.Xform.Define(stage, lpath)
            lx.AddTranslateOp().Set(Gf.Vec3d(*map(float, origin)))
            shifted = w.to_stage(lk.mesh)
            shifted.vertices = np.asarray(shifted.vertices) - origin
            w.mesh(f"{lpath}/visual", shifted, with_materials=True)
            UsdGeom.Scope.Define(stage, f"{lpath}/collision")
            for k, hull in enumerate(lk.hulls):
                h = w.to_stage(hull)
                h.vertices = np.asarray(h.vertices) - origin
                w.collider(f"{lpath}/collision/hull_{k}", h, "convexHull")
            n_colliders += len(lk.hulls)
            lprim = lx.GetPrim()
            UsdPhysics.RigidBodyAPI.Apply(lprim)
            _mass(lprim, lk, lk.mass, w.C, offset=origin)
            _joint(stage, f"{path}/joints/{prim_name(j.name, set())}", prim.GetPath(), lprim.GetPath(), origin, j, w.C)
            n_joints += 1
    return stage, UsdSummary(
        path=Path(),
        objects=len(scene.objects),
        colliders=n_colliders,
        dynamic=n_dynamic,
        materials=len(w.materials),
        joints=n_joints,
    )


def write_usd(
    scene: Scene,
    path: str | Path,
    assets: AssetLibrary | None = None,
    up_axis: UpAxis = "Z",
    dynamic: Dynamic = "small",
) -> UsdSummary:
    """Write ``scene`` as ``.usda`` (text) or ``.usdc`` (binary), atomically."""
    p = Path(path)
    if p.suffix.lower() not in (".usda", ".usdc", ".usd"):
        raise InputError(f"the USD file must end in .usda, .usdc or .usd, not {p.name!r}")
    if p.exists() and p.is_dir():
        raise InputError(f"output {p} is a folder; give a file name such as {p / 'scene.usda'}")
    stage, summary = build_stage(scene, assets, up_axis, dynamic)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.stem}.", suffix=p.suffix, dir=p.parent)
    os.close(fd)
    try:
        if not stage.GetRootLayer().Export(tmp):
            raise InputError(f"USD could not write {p}")
        os.replace(tmp, p)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    summary.path = p
    return summary

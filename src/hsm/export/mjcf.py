"""MuJoCo (MJCF) export: a scene MuJoCo loads with ``mujoco.MjModel.from_xml_path``.

Conventions of the file (stated in its header comment too): metres, kilograms, seconds, angles in
degrees (``<compiler angle="degree">``), **+Z up**. The project's +Y-up frame is turned by +90° about
X, ``(x, y, z) -> (x, -z, y)``, so an object's yaw about +Y becomes a turn about +Z and its front
(+Z) faces -Y at yaw 0. Gravity is 9.81 m/s² down -Z; the floor is the plane ``z = 0``.

Bodies: every object is a body named by its id. Floor objects and small objects are free bodies
(``<freejoint>``), except floor coverings (rugs), which are static and do not collide (furniture
stands through them on the floor); wall and ceiling objects are fixed to the world, as are the room's
walls. An articulated object's doors, drawers and lids are child bodies (``<id>/<link>``) with a
limited, damped hinge or slide joint named ``<id>/<joint>``; the links of one object do not collide
with each other. Collision geometry: a procedural part that is a box is a box geom, any other part a
convex mesh (``meshes/``, STL, already in the body's frame); visual meshes (group 2) do not collide.
Each body carries its mass, centre of mass and full inertia (:mod:`hsm.export.physics`); friction
comes from the object's material (``materials.yaml``), its restitution is kept as a custom numeric.
"""

from __future__ import annotations

import io
import math
import os
import shutil
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh

from ..assets import AssetLibrary
from ..errors import InputError
from ..knowledge import current as current_knowledge
from ..scene import Joint, Scene, SceneObject
from .glb import room_meshes
from .physics import LinkPhysics, ObjectPhysics, object_physics

Y_TO_Z = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
"""The project's +Y-up frame to MuJoCo's +Z-up one (+90° about X)."""
TIMESTEP = 0.002
JOINT_DAMPING = {"revolute": 0.5, "prismatic": 5.0}
"""Least damping, N·m·s/rad and N·s/m: doors and drawers come to rest instead of swinging."""
DAMPING_TIME = 0.5
"""Seconds; a heavier part is damped by its inertia about the joint (mass for a slide) over this."""
ARMATURE = 0.01
BOX_FIT = 1e-3
"""A convex piece whose volume is its bounding box's within this fraction is written as a box geom."""
MESH_DIR = "meshes"


@dataclass
class BodyInfo:
    """What the export made of one object."""

    object_id: str
    body: str
    free: bool
    links: list[str] = field(default_factory=list)
    """Child bodies (doors, drawers, lids)."""
    joints: list[str] = field(default_factory=list)
    mass: float = 0.0


@dataclass
class MjcfModel:
    xml: str
    meshes: dict[str, bytes]
    """``meshes/<name>.stl`` -> STL bytes."""
    bodies: dict[str, BodyInfo]
    notes: list[str] = field(default_factory=list)

    @property
    def n_free(self) -> int:
        return sum(b.free for b in self.bodies.values())

    @property
    def n_joints(self) -> int:
        return sum(len(b.joints) for b in self.bodies.values())


def _f(x: float) -> str:
    return f"{float(x):.6g}"


def _v(a: np.ndarray | tuple[float, ...]) -> str:
    return " ".join(_f(x) for x in np.asarray(a, dtype=float).ravel())


def _stl(mesh: trimesh.Trimesh) -> bytes:
    buf = io.BytesIO()
    mesh.export(buf, file_type="stl")
    return buf.getvalue()


def is_free(obj: SceneObject) -> bool:
    """Small objects and floor furniture move under gravity; rugs, wall and ceiling objects are fixed."""
    if obj.level == "small":
        return True
    return obj.level == "floor" and not _is_floor_covering(obj)


def _is_floor_covering(obj: SceneObject) -> bool:
    kb = current_knowledge()
    return obj.category in kb.objects and kb.objects[obj.category].floor_covering


class _Builder:
    def __init__(self, scene: Scene, assets: AssetLibrary, visual: bool) -> None:
        self.scene, self.assets, self.visual = scene, assets, visual
        self.meshes: dict[str, bytes] = {}
        self.bodies: dict[str, BodyInfo] = {}
        self.notes: list[str] = []
        self.root = ET.Element("mujoco", model=_safe(scene.text[:60]) or "hsm")
        ET.SubElement(
            self.root,
            "compiler",
            angle="degree",
            inertiafromgeom="false",
            balanceinertia="true",
            boundmass="0.001",
            boundinertia="1e-7",
            autolimits="true",
        )
        ET.SubElement(
            self.root,
            "option",
            timestep=_f(TIMESTEP),
            gravity="0 0 -9.81",
            integrator="implicitfast",
            cone="elliptic",
            impratio="10",
        )
        default = ET.SubElement(self.root, "default")
        ET.SubElement(default, "geom", condim="4", solref="0.005 1", solimp="0.95 0.99 0.001", margin="0")
        vis = ET.SubElement(default, "default", attrib={"class": "visual"})
        ET.SubElement(vis, "geom", contype="0", conaffinity="0", group="2", mass="0")
        self.asset_el = ET.SubElement(self.root, "asset")
        self.world = ET.SubElement(self.root, "worldbody")
        self.contact = ET.SubElement(self.root, "contact")
        self.custom = ET.SubElement(self.root, "custom")

    def mesh_asset(self, name: str, mesh: trimesh.Trimesh) -> str:
        self.meshes[f"{MESH_DIR}/{name}.stl"] = _stl(mesh)
        ET.SubElement(self.asset_el, "mesh", name=name, file=f"{MESH_DIR}/{name}.stl")
        return name

    def room(self) -> None:
        ET.SubElement(
            self.world, "light", pos=f"0 0 {_f(self.scene.room.height + 1)}", dir="0 0 -1", directional="true"
        )
        ET.SubElement(
            self.world,
            "geom",
            name="floor",
            type="plane",
            size="0 0 0.05",
            rgba="0.8 0.8 0.78 1",
            friction="0.6 0.005 0.0001",
        )
        for name, mesh in room_meshes(self.scene).items():
            if name == "room/floor":
                continue
            m = mesh.copy()
            m.vertices = np.asarray(mesh.vertices) @ Y_TO_Z.T
            lo, hi = m.bounds
            key = name.replace("/", "_")
            if _box_like(m):
                ET.SubElement(
                    self.world,
                    "geom",
                    name=key,
                    type="box",
                    pos=_v((lo + hi) / 2),
                    size=_v((hi - lo) / 2),
                    rgba="0.9 0.9 0.88 1",
                )
            else:
                ET.SubElement(
                    self.world, "geom", name=key, type="mesh", mesh=self.mesh_asset(key, m), rgba="0.9 0.9 0.88 1"
                )

    def add(self, obj: SceneObject) -> None:
        mesh = self.assets.mesh_for(obj.asset, obj.dimensions)
        joints = list(obj.articulation)
        phys = object_physics(mesh, obj.category, joints, obj.asset.params.get("material"))
        self.notes.extend(f"{obj.id}: {n}" for n in phys.notes)
        free = is_free(obj)
        collide = not _is_floor_covering(obj)
        if _is_floor_covering(obj):
            self.notes.append(f"{obj.id}: a floor covering: static, without collision (furniture stands on the floor)")
        name = _safe(obj.id)
        # asset frame -> body frame: scale, then +Y-up to +Z-up
        S = np.diag(np.asarray(obj.transform.scale, dtype=float))
        R = Y_TO_Z @ S
        pos = Y_TO_Z @ np.asarray(obj.transform.position, dtype=float)
        half = math.radians(obj.transform.yaw_deg) / 2
        body = ET.SubElement(
            self.world, "body", name=name, pos=_v(pos), quat=_v((math.cos(half), 0.0, 0.0, math.sin(half)))
        )
        if free:
            ET.SubElement(body, "freejoint", name=f"{name}/free")
        info = BodyInfo(object_id=obj.id, body=name, free=free, mass=phys.mass)
        links = {lk.name: lk for lk in phys.links}
        base = links.get("body")
        if base is not None:
            self._link(body, name, base, R, np.zeros(3), phys, collide)
        link_names = [name]
        for j in joints:
            lk = links.get(j.child)
            if lk is None:
                continue
            origin = R @ np.asarray(j.origin, dtype=float)
            child = ET.SubElement(body, "body", name=f"{name}/{_safe(j.child)}", pos=_v(origin))
            self._joint(child, name, j, R, joint_damping(j, lk))
            self._link(child, f"{name}/{_safe(j.child)}", lk, R, origin, phys, collide)
            info.links.append(f"{name}/{_safe(j.child)}")
            info.joints.append(f"{name}/{_safe(j.name)}")
            link_names.append(f"{name}/{_safe(j.child)}")
        for a in range(len(link_names)):
            for b in range(a + 1, len(link_names)):
                ET.SubElement(self.contact, "exclude", body1=link_names[a], body2=link_names[b])
        ET.SubElement(self.custom, "numeric", name=f"{name}/restitution", data=_f(phys.restitution))
        if obj.asset.source == "catalog" and not joints:
            self.notes.append(f"{obj.id}: rigid (its asset pack declares no joints)")
        self.bodies[obj.id] = info

    def _joint(self, child: ET.Element, name: str, j: Joint, R: np.ndarray, damping: float) -> None:
        axis = R @ np.asarray(j.axis, dtype=float)
        axis = axis / np.linalg.norm(axis)
        kind = "hinge" if j.type == "revolute" else "slide"
        ET.SubElement(
            child,
            "joint",
            name=f"{name}/{_safe(j.name)}",
            type=kind,
            axis=_v(axis),
            pos="0 0 0",
            range=f"{_f(j.limits[0])} {_f(j.limits[1])}",
            limited="true",
            damping=_f(damping),
            armature=_f(ARMATURE),
        )
        if j.handle is not None:
            handle = R @ np.asarray(j.handle, dtype=float) - R @ np.asarray(j.origin, dtype=float)
            ET.SubElement(child, "site", name=f"{name}/{_safe(j.child)}/handle", pos=_v(handle), size="0.01")

    def _link(
        self,
        el: ET.Element,
        name: str,
        lk: LinkPhysics,
        R: np.ndarray,
        origin: np.ndarray,
        phys: ObjectPhysics,
        collide: bool,
    ) -> None:
        com = R @ lk.com - origin
        inertia = R @ lk.inertia @ R.T
        ET.SubElement(
            el,
            "inertial",
            pos=_v(com),
            mass=_f(max(lk.mass, 1e-4)),
            fullinertia=_v((inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2])),
        )
        friction = f"{_f(phys.friction)} 0.005 0.0001"
        for k, hull in enumerate(lk.hulls):
            v = np.asarray(hull.vertices) @ R.T - origin
            attrs = {"friction": friction, "group": "3"}
            if not collide:
                attrs.update(contype="0", conaffinity="0")
            m = trimesh.Trimesh(vertices=v, faces=hull.faces, process=False)
            if _box_like(m):
                lo, hi = m.bounds
                ET.SubElement(el, "geom", type="box", pos=_v((lo + hi) / 2), size=_v((hi - lo) / 2), attrib=attrs)
            else:
                mesh_name = self.mesh_asset(f"{name.replace('/', '__')}_c{k}", m)
                ET.SubElement(el, "geom", type="mesh", mesh=mesh_name, attrib=attrs)
        if self.visual and len(lk.mesh.faces):
            v = np.asarray(lk.mesh.vertices) @ R.T - origin
            vm = trimesh.Trimesh(vertices=v, faces=lk.mesh.faces, process=False)
            colors = getattr(lk.mesh.visual, "face_colors", None)
            rgba = (np.asarray(colors, dtype=float)[:, :4].mean(axis=0) / 255.0) if colors is not None else (0.7,) * 4
            ET.SubElement(
                el,
                "geom",
                attrib={"class": "visual"},
                type="mesh",
                mesh=self.mesh_asset(f"{name.replace('/', '__')}_visual", vm),
                rgba=_v((*rgba[:3], 1.0)),
            )

    def xml(self) -> str:
        for section in (self.contact, self.custom, self.asset_el):
            if len(section) == 0:
                self.root.remove(section)
        ET.indent(self.root, space=" ")
        header = (
            "<!-- hsm scene for MuJoCo. Units: metres, kilograms, seconds; angles in degrees. Up axis: +Z "
            "(hsm's +Y-up frame turned +90 deg about X: (x, y, z) -> (x, -z, y)); gravity -Z; floor z = 0. "
            "An object's front faces -Y at yaw 0. Bodies are named by object id; doors, drawers and lids are "
            "child bodies '<id>/<link>' with joints '<id>/<joint>' (hinge ranges in degrees, slides in metres). "
            "-->\n"
        )
        return header + ET.tostring(self.root, encoding="unicode") + "\n"


def joint_damping(j: Joint, lk: LinkPhysics) -> float:
    """Damping of a joint: the link's inertia about the hinge (its mass for a slide) over ``DAMPING_TIME``, at least
    ``JOINT_DAMPING``; a heavy lid then opens and settles without slamming its stop."""
    if j.type == "prismatic":
        return max(JOINT_DAMPING["prismatic"], lk.mass / DAMPING_TIME)
    axis = np.asarray(j.axis, dtype=float)
    r = lk.com - np.asarray(j.origin, dtype=float)
    r_perp = r - (r @ axis) * axis
    inertia = float(axis @ lk.inertia @ axis) + lk.mass * float(r_perp @ r_perp)
    return max(JOINT_DAMPING["revolute"], inertia / DAMPING_TIME)


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "_-./" else "_" for c in name)


def _box_like(m: trimesh.Trimesh) -> bool:
    """An axis-aligned box: at most 8 corners, and its volume fills its bounding box."""
    if len(m.vertices) > 8 or len(m.vertices) < 8:
        return False
    lo, hi = m.bounds
    box = float(np.prod(hi - lo))
    from .physics import hull_volume

    return box > 0 and abs(abs(hull_volume(m)) - box) <= BOX_FIT * box


def build_mjcf(scene: Scene, assets: AssetLibrary | None = None, visual: bool = True) -> MjcfModel:
    """The MJCF text of ``scene`` and the mesh files it names (relative paths under ``meshes/``)."""
    b = _Builder(scene, assets or AssetLibrary(), visual)
    b.room()
    for obj in scene.objects:
        b.add(obj)
    return MjcfModel(xml=b.xml(), meshes=b.meshes, bodies=b.bodies, notes=b.notes)


def write_mjcf(scene: Scene, path: str | Path, assets: AssetLibrary | None = None) -> MjcfModel:
    """Write ``path`` (an ``.xml`` file) with its meshes in ``meshes/`` beside it. Everything is built first; each
    file is then replaced whole (a failure while building writes nothing), the model last."""
    p = Path(path)
    if p.suffix.lower() != ".xml":
        raise InputError(f"the MJCF file must end in .xml, not {p.name!r}")
    if p.exists() and p.is_dir():
        raise InputError(f"output {p} is a folder; give a file name such as {p / 'scene.xml'}")
    model = build_mjcf(scene, assets)
    p.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{p.stem}.", dir=p.parent))
    try:
        for rel, data in model.meshes.items():
            f = stage / rel
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_bytes(data)
        (stage / p.name).write_text(model.xml, encoding="utf-8")
        for rel in model.meshes:  # each file replaced whole; other files in meshes/ are left alone
            (p.parent / rel).parent.mkdir(parents=True, exist_ok=True)
            os.replace(stage / rel, p.parent / rel)
        os.replace(stage / p.name, p)  # last: the model names only meshes already in place
    finally:
        shutil.rmtree(stage, ignore_errors=True)
    return model

"""URDF export: one robot file per object and a scene file of poses.

Layout of the output folder::

    <id>.urdf            links ``body`` (+ ``door_0``, ``drawer_0``, ...), revolute / prismatic joints
    meshes/<id>/...      STL: a visual mesh per link, a convex mesh per non-box collision piece
    scene.json           {"units", "up_axis", "objects": [{"id", "urdf", "position", "quaternion_wxyz",
                          "rpy", "fixed"}]}

Conventions (ROS REP 103): metres, kilograms, **radians**, **+Z up**. The project's +Y-up frame is
turned +90° about X, ``(x, y, z) -> (x, -z, y)``, so an object's front (+Z in hsm) faces -Y in its
URDF frame and its yaw is a turn about +Z. Each link's inertial is its mass, centre of mass and
inertia tensor from :mod:`hsm.export.physics`; joints are limited and damped like the MJCF ones.
"""

from __future__ import annotations

import io
import json
import math
import os
import shutil
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from ..assets import AssetLibrary
from ..scene import Scene
from .mjcf import Y_TO_Z, _box_like, _safe, is_free, joint_damping
from .physics import object_physics


@dataclass
class UrdfSummary:
    path: Path
    objects: int
    joints: int
    meshes: int


def _v(a: np.ndarray | tuple[float, ...]) -> str:
    return " ".join(f"{float(x):.6g}" for x in np.asarray(a, dtype=float).ravel())


def _stl(mesh: trimesh.Trimesh) -> bytes:
    buf = io.BytesIO()
    mesh.export(buf, file_type="stl")
    return buf.getvalue()


def object_urdf(scene: Scene, index: int, assets: AssetLibrary) -> tuple[str, dict[str, bytes], int]:
    """URDF text of ``scene.objects[index]``, its mesh files (relative paths) and its number of joints."""
    obj = scene.objects[index]
    name = _safe(obj.id).replace("/", "_")
    mesh = assets.mesh_for(obj.asset, obj.dimensions)
    joints = list(obj.articulation)
    phys = object_physics(mesh, obj.category, joints, obj.asset.params.get("material"))
    R = Y_TO_Z @ np.diag(np.asarray(obj.transform.scale, dtype=float))
    robot = ET.Element("robot", name=name)
    files: dict[str, bytes] = {}
    links = {lk.name: lk for lk in phys.links}
    origins = {"body": np.zeros(3), **{j.child: R @ np.asarray(j.origin, dtype=float) for j in joints}}
    for lname, lk in links.items():
        origin = origins[lname]
        link = ET.SubElement(robot, "link", name=lname)
        inertial = ET.SubElement(link, "inertial")
        ET.SubElement(inertial, "origin", xyz=_v(R @ lk.com - origin), rpy="0 0 0")
        ET.SubElement(inertial, "mass", value=f"{max(lk.mass, 1e-4):.6g}")
        inertia = R @ lk.inertia @ R.T
        ET.SubElement(
            inertial,
            "inertia",
            ixx=f"{inertia[0, 0]:.6g}",
            ixy=f"{inertia[0, 1]:.6g}",
            ixz=f"{inertia[0, 2]:.6g}",
            iyy=f"{inertia[1, 1]:.6g}",
            iyz=f"{inertia[1, 2]:.6g}",
            izz=f"{inertia[2, 2]:.6g}",
        )
        if len(lk.mesh.faces):
            rel = f"meshes/{name}/{lname}.stl"
            files[rel] = _stl(
                trimesh.Trimesh(
                    vertices=np.asarray(lk.mesh.vertices) @ R.T - origin, faces=lk.mesh.faces, process=False
                )
            )
            visual = ET.SubElement(link, "visual")
            ET.SubElement(visual, "origin", xyz="0 0 0", rpy="0 0 0")
            ET.SubElement(ET.SubElement(visual, "geometry"), "mesh", filename=rel)
        for k, hull in enumerate(lk.hulls):
            m = trimesh.Trimesh(vertices=np.asarray(hull.vertices) @ R.T - origin, faces=hull.faces, process=False)
            col = ET.SubElement(link, "collision", name=f"{lname}_c{k}")
            geom = ET.Element("geometry")
            if _box_like(m):
                lo, hi = m.bounds
                ET.SubElement(col, "origin", xyz=_v((lo + hi) / 2), rpy="0 0 0")
                ET.SubElement(geom, "box", size=_v(hi - lo))
            else:
                rel = f"meshes/{name}/{lname}_c{k}.stl"
                files[rel] = _stl(m)
                ET.SubElement(col, "origin", xyz="0 0 0", rpy="0 0 0")
                ET.SubElement(geom, "mesh", filename=rel)
            col.append(geom)
    n = 0
    for j in joints:
        if j.child not in links:
            continue
        joint = ET.SubElement(robot, "joint", name=j.name, type=j.type)
        ET.SubElement(joint, "parent", link=j.parent)
        ET.SubElement(joint, "child", link=j.child)
        ET.SubElement(joint, "origin", xyz=_v(origins[j.child] - origins[j.parent]), rpy="0 0 0")
        axis = R @ np.asarray(j.axis, dtype=float)
        ET.SubElement(joint, "axis", xyz=_v(axis / np.linalg.norm(axis)))
        lo, hi = (math.radians(x) for x in j.limits) if j.type == "revolute" else j.limits
        ET.SubElement(joint, "limit", lower=f"{lo:.6g}", upper=f"{hi:.6g}", effort="50", velocity="2")
        ET.SubElement(joint, "dynamics", damping=f"{joint_damping(j, links[j.child]):.4g}", friction="0")
        n += 1
    ET.indent(robot, space=" ")
    header = (
        f'<?xml version="1.0"?>\n<!-- hsm object {obj.id} ({obj.category}). Units: metres, kilograms, '
        "radians. Up axis: +Z (hsm's +Y-up frame turned +90 deg about X); the object's front faces -Y. -->\n"
    )
    return header + ET.tostring(robot, encoding="unicode") + "\n", files, n


def scene_poses(scene: Scene) -> dict:
    """Where each URDF goes in the Z-up world."""
    out = []
    for obj in scene.objects:
        name = _safe(obj.id).replace("/", "_")
        yaw = math.radians(obj.transform.yaw_deg)
        out.append(
            {
                "id": obj.id,
                "category": obj.category,
                "urdf": f"{name}.urdf",
                "position": [round(float(x), 6) for x in Y_TO_Z @ np.asarray(obj.transform.position, dtype=float)],
                "quaternion_wxyz": [round(math.cos(yaw / 2), 8), 0.0, 0.0, round(math.sin(yaw / 2), 8)],
                "rpy": [0.0, 0.0, round(yaw, 8)],
                "fixed": not is_free(obj),
            }
        )
    return {"units": "metres, kilograms, radians", "up_axis": "+Z", "objects": out}


def write_urdf(scene: Scene, out_dir: str | Path, assets: AssetLibrary | None = None) -> UrdfSummary:
    """Write the folder (created; files of the same names are replaced), all files at once at the end."""
    out = Path(out_dir)
    assets = assets or AssetLibrary()
    blobs: dict[str, bytes] = {}
    joints = 0
    for i, obj in enumerate(scene.objects):
        text, files, n = object_urdf(scene, i, assets)
        blobs[f"{_safe(obj.id).replace('/', '_')}.urdf"] = text.encode("utf-8")
        blobs.update(files)
        joints += n
    blobs["scene.json"] = (json.dumps(scene_poses(scene), indent=1) + "\n").encode("utf-8")
    out.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        for rel, data in blobs.items():
            f = stage / rel
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_bytes(data)
        if not out.exists():
            os.replace(stage, out)
        else:  # each file replaced whole, the URDFs and the poses after their meshes
            for rel in sorted(blobs, key=lambda r: (not r.endswith(".stl"), r == "scene.json", r)):
                (out / rel).parent.mkdir(parents=True, exist_ok=True)
                os.replace(stage / rel, out / rel)
    finally:
        shutil.rmtree(stage, ignore_errors=True)
    n_meshes = sum(1 for k in blobs if k.endswith(".stl"))
    return UrdfSummary(path=out, objects=len(scene.objects), joints=joints, meshes=n_meshes)

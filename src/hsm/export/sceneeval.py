"""Export a scene to SceneEval's input format (an SSTK ``sceneState`` plus one GLB per asset).

Layout written under ``OUT`` (see ``shared/notes/sceneeval_format.md`` §1 and §3.5)::

    OUT/input/<Method>/scene_<ID>.json                 # the sceneState
    OUT/assets/<assetId>/<assetId>.glb                 # ONE mesh, asset frame: metres, +Y up, front +Z
    OUT/assets/<assetId>/data.json                     # {"annotations": {category, description, materials}}

Point SceneEval's built-in ``layoutvlm_objathor`` dataset at ``OUT/assets``.

Conventions (SceneEval's, hard-coded there):

* the world is **Z-up**, metres; our Y-up world maps to it by
  :func:`hsm.conventions.yup_to_zup` (``(x, y, z) -> (x, -z, y)``);
* every object's ``transform.data`` is the column-major 4×4
  ``T(x, -z, y) · Rz(yaw) · Rx(+90°) · S``; with yaw 0 an asset's +Z front
  faces world −Y, SceneEval's canonical front. This is exactly
  ``yup_to_zup() @ obj.transform.matrix()``, which the exporter also checks;
* ``modelId = "layoutvlm-objaverse.<assetId>"``; ``assetId`` has no ``.`` and
  ``len(f"idx{index}_{modelId}") <= 63`` (Blender's name limit);
* walls are axis-aligned, 2 points each, with door/window holes
  ``{min: [u, v], max: [u, v]}`` (u along the wall from ``points[0]``, v above
  the floor); a room with a non-axis-aligned wall is refused with a one-line
  error rather than exported wrongly;
* objects sharing one mesh (same asset reference and dimensions) share one asset folder.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import trimesh

from ..assets import AssetLibrary
from ..conventions import yup_to_zup
from ..errors import InputError
from ..evaluate.geometry import object_mesh
from ..io import atomic_write_bytes, check_output_dir
from ..scene import Scene, SceneObject

MODEL_PREFIX = "layoutvlm-objaverse"
"""Asset-id prefix of SceneEval's built-in ``layoutvlm_objathor`` dataset class."""
MAX_NAME = 63
"""Blender's object-name limit; SceneEval names objects ``idx{index}_{modelId}``."""
AXIS_TOL_DEG = 0.5
"""Largest deviation (degrees) from the X or Z axis for a wall to count as axis-aligned."""
DIGEST_LEN = 10


@dataclass
class SceneEvalAsset:
    """One exported asset: its GLB bytes and its ``data.json`` content."""

    asset_id: str
    glb: bytes
    data: dict[str, Any]


@dataclass
class SceneEvalExport:
    """Everything :func:`write_sceneeval` writes, built in memory first."""

    scene_state: dict[str, Any]
    assets: dict[str, SceneEvalAsset] = field(default_factory=dict)
    method: str = "HSM"
    scene_id: int = 0

    def files(self) -> dict[str, bytes]:
        """Relative path -> bytes of every output file."""
        out = {f"input/{self.method}/scene_{self.scene_id}.json":
               (json.dumps(self.scene_state, indent=1, allow_nan=False) + "\n").encode("utf-8")}
        for a in self.assets.values():
            out[f"assets/{a.asset_id}/{a.asset_id}.glb"] = a.glb
            out[f"assets/{a.asset_id}/data.json"] = (json.dumps(a.data, indent=1) + "\n").encode("utf-8")
        return out


# --- transforms ------------------------------------------------------------------

def sceneeval_matrix(obj: SceneObject) -> np.ndarray:
    """Z-up world-from-asset 4×4 ``T(x, -z, y) · Rz(yaw) · Rx(+90°) · S`` of an object."""
    x, y, z = obj.transform.position
    t = math.radians(obj.transform.yaw_deg)
    c, s = math.cos(t), math.sin(t)
    rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    rx90 = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    m = np.eye(4)
    m[:3, :3] = rz @ rx90 @ np.diag(np.asarray(obj.transform.scale, dtype=float))
    m[:3, 3] = (x, -z, y)
    return m


def column_major(m: np.ndarray) -> list[float]:
    """The 16 entries of a 4×4 matrix in column-major order (SceneEval reads ``reshape(4,4).T``)."""
    return [float(v) + 0.0 for v in np.asarray(m, dtype=float).T.reshape(-1)]


def _zup_point(x: float, z: float, y: float = 0.0) -> list[float]:
    p = yup_to_zup() @ np.array([x, y, z, 1.0])
    return [float(p[0]) + 0.0, float(p[1]) + 0.0, float(p[2]) + 0.0]


# --- architecture ------------------------------------------------------------------

def arch_elements(scene: Scene) -> list[dict[str, Any]]:
    """SceneEval ``arch.elements``: one ``Floor`` polygon and one ``Wall`` per room edge (Z-up)."""
    room = scene.room
    rid = _safe(room.room_type) or "room"
    out: list[dict[str, Any]] = []
    for w in room.walls():
        d = w.end - w.start
        ang = math.degrees(math.atan2(abs(d[1]), abs(d[0])))
        if min(ang, 90.0 - ang) > AXIS_TOL_DEG:
            raise InputError(f"SceneEval needs axis-aligned walls, but wall {w.index} is {ang:.1f}° off the x axis")
        holes = []
        for o in sorted(room.openings(), key=lambda o: (o.position, o.id)):
            if o.wall != w.index:
                continue
            holes.append({"type": "Door" if o.kind == "door" else "Window",
                          "box": {"min": [o.position - o.width / 2, o.sill],
                                  "max": [o.position + o.width / 2, o.sill + o.height]}})
        out.append({"id": f"wall|{rid}|{w.index}", "roomId": rid, "type": "Wall", "height": room.height,
                    "points": [_zup_point(*w.start), _zup_point(*w.end)], "holes": holes})
    out.append({"id": f"{rid}|floor", "roomId": rid, "type": "Floor",
                "points": [_zup_point(x, z) for x, z in room.vertices]})
    return out


# --- assets -------------------------------------------------------------------------

def _safe(text: str) -> str:
    return re.sub(r"[^a-z0-9_]+", "_", text.lower()).strip("_")


def mesh_key(obj: SceneObject) -> str:
    """Identity of an object's mesh: its asset reference and dimensions (not its pose or scale)."""
    return json.dumps({"ref": obj.asset.model_dump(mode="json"), "dims": [round(v, 6) for v in obj.dimensions]},
                      sort_keys=True)


def asset_id_for(obj: SceneObject, max_index: int) -> str:
    """A ``.``-free asset id that keeps ``idx{max_index}_{MODEL_PREFIX}.{id}`` within 63 characters."""
    digest = hashlib.sha1(mesh_key(obj).encode("utf-8")).hexdigest()[:DIGEST_LEN]
    budget = MAX_NAME - len(f"idx{max_index}_{MODEL_PREFIX}.") - len(digest) - 1
    stem = _safe(obj.category)[:max(budget, 0)].rstrip("_")
    aid = f"{stem}_{digest}" if stem else digest
    if len(f"idx{max_index}_{MODEL_PREFIX}.{aid}") > MAX_NAME:
        raise InputError(f"scene has too many objects ({max_index + 1}) for SceneEval's 63-character names")
    return aid


def _materials(obj: SceneObject, mesh: trimesh.Trimesh) -> str:
    words = [str(obj.asset.params[k]) for k in ("material", "color") if k in obj.asset.params]
    parts = mesh.metadata.get("parts") if isinstance(mesh.metadata, dict) else None
    if parts:
        words.extend(sorted(set(parts)))
    return ", ".join(words)


def _asset(obj: SceneObject, asset_id: str, mesh: trimesh.Trimesh) -> SceneEvalAsset:
    single = trimesh.Trimesh(vertices=mesh.vertices.copy(), faces=mesh.faces.copy(),
                             visual=mesh.visual.copy(), process=False)
    glb = trimesh.Scene({asset_id: single}).export(file_type="glb")
    w, h, d = obj.dimensions
    desc = obj.description or obj.category.replace("_", " ")
    attrs = f"; {', '.join(obj.attributes)}" if obj.attributes else ""
    data = {"annotations": {"category": obj.category.replace("_", " "),
                            "description": f"{desc}{attrs} ({w:.2f} x {h:.2f} x {d:.2f} m, w x h x d)",
                            "materials": _materials(obj, mesh)}}
    return SceneEvalAsset(asset_id=asset_id, glb=glb, data=data)


# --- the export ------------------------------------------------------------------------

def scene_to_sceneeval(scene: Scene, assets: AssetLibrary | None = None, method: str = "HSM",
                       scene_id: int = 0) -> SceneEvalExport:
    """Build the SceneEval scene state and asset files of ``scene`` in memory."""
    if not re.fullmatch(r"[A-Za-z0-9_-]+", method):
        raise InputError(f"method name must be letters, digits, '_' or '-', got {method!r}")
    if scene_id < 0:
        raise InputError(f"scene id must be >= 0, got {scene_id}")
    assets = assets or AssetLibrary()
    max_index = max(len(scene.objects) - 1, 0)
    exported: dict[str, SceneEvalAsset] = {}
    objects = []
    for i, obj in enumerate(scene.objects):
        aid = asset_id_for(obj, max_index)
        if aid not in exported:
            exported[aid] = _asset(obj, aid, object_mesh(assets, obj))
        m = sceneeval_matrix(obj)
        assert np.allclose(m, yup_to_zup() @ obj.transform.matrix(), atol=1e-9)
        objects.append({"id": obj.id, "index": i, "modelId": f"{MODEL_PREFIX}.{aid}",
                        "transform": {"rows": 4, "cols": 4, "data": column_major(m)}})
    state = {"format": "sceneState",
             "scene": {"version": "scene@1.0.2", "up": [0, 0, 1], "front": [0, -1, 0],
                       "unit": 1, "assetSource": [MODEL_PREFIX],
                       "arch": {"version": "arch@1.0.2", "up": [0, 0, 1], "front": [0, -1, 0],
                                "elements": arch_elements(scene)},
                       "object": objects},
             "hsm": {"text": scene.text, "seed": scene.seed, "room_type": scene.room.room_type,
                     "object_ids": [o.id for o in scene.objects]}}
    return SceneEvalExport(scene_state=state, assets=exported, method=method, scene_id=scene_id)


def write_sceneeval(scene: Scene, out_dir: str | Path, assets: AssetLibrary | None = None, method: str = "HSM",
                    scene_id: int = 0) -> dict[str, Path]:
    """Write the SceneEval export of ``scene`` under ``out_dir`` (atomically, file by file)."""
    out = check_output_dir(out_dir)
    files = scene_to_sceneeval(scene, assets, method=method, scene_id=scene_id).files()
    return {rel: atomic_write_bytes(out / rel, data) for rel, data in files.items()}


def load_scene_dir(scene_dir: str | Path) -> Scene:
    """Read ``SCENE_DIR/scene.json`` (or a scene.json path) with a one-line error on failure."""
    p = Path(scene_dir)
    path = p / "scene.json" if p.is_dir() else p
    if not path.is_file():
        raise InputError(f"no scene.json in {p}")
    try:
        return Scene.load(path)
    except (ValueError, OSError) as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else e.__class__.__name__
        raise InputError(f"cannot read scene {path}: {first}") from None


def read_sceneeval_objects(out_dir: str | Path, method: str = "HSM", scene_id: int = 0) -> dict[str, trimesh.Trimesh]:
    """Reload an export the way SceneEval's Trimesh scene does (for checks): Z-up world meshes by name.

    Each asset GLB is read with ``trimesh.load(force="mesh")``, transformed by
    ``reshape(4, 4).T`` of its ``transform.data`` and keyed ``idx{index}_{modelId}``.
    """
    out = Path(out_dir)
    state = json.loads((out / "input" / method / f"scene_{scene_id}.json").read_text(encoding="utf-8"))
    meshes = {}
    for o in state["scene"]["object"]:
        aid = o["modelId"].split(".", 1)[1]
        mesh = trimesh.load(out / "assets" / aid / f"{aid}.glb", force="mesh")
        mesh.apply_transform(np.asarray(o["transform"]["data"], dtype=float).reshape(4, 4).T)
        meshes[f"idx{o['index']}_{o['modelId']}"] = mesh
    return meshes

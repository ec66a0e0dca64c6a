"""Reading one model file of an asset pack safely: GLB, glTF (+ .bin, textures) and OBJ (+ .mtl).

Before trimesh opens a file, every external reference it would follow (glTF
``buffers``/``images`` URIs, OBJ ``mtllib`` and texture maps) is checked to
resolve inside the pack root, so a pack can never make the indexer read
elsewhere. The result is one :class:`trimesh.Trimesh` with per-face colours,
checked for finite, non-empty, non-zero-size geometry.
"""

from __future__ import annotations

import json
import logging
import struct
from pathlib import Path
from urllib.parse import unquote

import numpy as np
import trimesh

from ..errors import InputError

log = logging.getLogger("hsm.assets")

MODEL_SUFFIXES = (".glb", ".gltf", ".obj")
MAX_FILE_BYTES = 512 * 1024 * 1024
GREY = np.array([170, 170, 170, 255], dtype=np.uint8)


def _inside(root: Path, target: Path) -> bool:
    try:
        target.resolve().relative_to(root.resolve())
        return True
    except (ValueError, OSError):
        return False


def _gltf_json(path: Path) -> dict:
    data = path.read_bytes()
    if path.suffix.lower() == ".glb":
        if len(data) < 20 or data[:4] != b"glTF":
            raise InputError("not a GLB file (bad header)")
        (length,) = struct.unpack_from("<I", data, 12)
        chunk = data[20:20 + length]
        try:
            return json.loads(chunk.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):
            raise InputError("GLB JSON chunk is corrupt") from None
    try:
        return json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError):
        raise InputError("glTF JSON is corrupt") from None


def external_refs(path: Path) -> list[str]:
    """Relative file references a model would make trimesh open (data URIs excluded)."""
    suffix = path.suffix.lower()
    refs: list[str] = []
    if suffix in (".glb", ".gltf"):
        doc = _gltf_json(path)
        for key in ("buffers", "images"):
            for item in doc.get(key, []) or []:
                uri = item.get("uri") if isinstance(item, dict) else None
                if isinstance(uri, str) and not uri.startswith("data:"):
                    refs.append(unquote(uri))
    elif suffix == ".obj":
        with path.open("r", encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.startswith("mtllib"):
                    refs += line.split()[1:]
        for mtl in list(refs):
            m = path.parent / mtl
            if m.is_file() and _inside(path.parent, m):
                for line in m.read_text(encoding="utf-8", errors="replace").splitlines():
                    parts = line.split()
                    if parts and parts[0].lower().startswith("map_") and len(parts) > 1:
                        refs.append(parts[-1])
    return refs


def check_refs(path: Path, root: Path) -> None:
    """Raise :class:`InputError` when ``path`` or a file it references lies outside ``root``."""
    if not _inside(root, path):
        raise InputError("path escapes the pack folder")
    for ref in external_refs(path):
        if "://" in ref:
            raise InputError(f"references a URL ({ref}); only local files inside the pack are read")
        if not _inside(root, path.parent / ref):
            raise InputError(f"references {ref}, which is outside the pack folder")


def linear_to_srgb(rgba: np.ndarray) -> np.ndarray:
    """uint8 RGBA in linear light -> uint8 RGBA in sRGB (alpha unchanged)."""
    c = np.asarray(rgba, dtype=float).copy()
    x = c[..., :3] / 255.0
    c[..., :3] = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055) * 255.0
    return np.clip(np.round(c), 0, 255).astype(np.uint8)


def _to_face_colors(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """Per-face RGBA colours from whatever visual the file had (texture -> sampled colours)."""
    n = len(mesh.faces)
    colors = None
    try:
        vis = mesh.visual
        if vis.kind == "texture":
            mat = getattr(vis, "material", None)
            factor = getattr(mat, "baseColorFactor", None)
            has_tex = getattr(mat, "baseColorTexture", None) is not None or getattr(mat, "image", None) is not None
            if factor is not None and not has_tex:
                # glTF colour factors are linear; show them in sRGB like a glTF viewer does
                colors = np.tile(linear_to_srgb(np.asarray(factor)), (n, 1))
                return trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, face_colors=colors, process=False)
            try:
                colors = vis.to_color().face_colors
            except Exception as e:  # missing/unreadable texture image: fall back to the material colour
                log.warning("texture of a mesh could not be sampled (%s: %s): its material colour is used",
                            type(e).__name__, str(e)[:120])
                main = getattr(mat, "main_color", None)
                colors = np.tile(np.asarray(main if main is not None else GREY, dtype=np.uint8), (n, 1))
        elif vis.kind in ("face", "vertex"):
            colors = vis.face_colors
    except Exception as e:  # trimesh raises many types for odd materials
        log.warning("material of a mesh could not be read (%s: %s): it is drawn grey", type(e).__name__, str(e)[:120])
        colors = None
    if colors is None or len(colors) != n:
        colors = np.tile(GREY, (n, 1))
    out = trimesh.Trimesh(vertices=mesh.vertices, faces=mesh.faces, face_colors=colors, process=False)
    return out


def read_model(path: Path, root: Path) -> trimesh.Trimesh:
    """One mesh (file frame, per-face colours) from a GLB/glTF/OBJ file inside ``root``.

    Raises :class:`~hsm.errors.InputError` with a short reason for a missing,
    unsupported, corrupt, empty, non-finite or zero-size model.
    """
    path = Path(path)
    if path.suffix.lower() not in MODEL_SUFFIXES:
        raise InputError(f"unsupported model format {path.suffix!r} (GLB, glTF or OBJ)")
    if not path.is_file():
        raise InputError("file does not exist")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise InputError(f"file is larger than {MAX_FILE_BYTES // 2**20} MiB")
    check_refs(path, root)
    try:
        scene = trimesh.load(str(path), force="scene")
    except Exception as e:  # trimesh raises many types for corrupt files
        raise InputError(f"cannot be read ({type(e).__name__}: {str(e).splitlines()[0][:120] if str(e) else ''})") from None
    meshes = []
    nodes: list[str] = []
    try:
        for node in scene.graph.nodes_geometry:
            transform, geom_name = scene.graph[node]
            g = scene.geometry.get(geom_name)
            if not isinstance(g, trimesh.Trimesh) or len(g.faces) == 0:
                continue
            m = _to_face_colors(g)
            m.apply_transform(transform)
            meshes.append(m)
            nodes.append(str(node))
    except Exception as e:
        raise InputError(f"cannot be read ({type(e).__name__})") from None
    if not meshes:
        raise InputError("contains no triangles")
    colors = np.concatenate([m.visual.face_colors for m in meshes])
    verts = np.concatenate([m.vertices for m in meshes])
    offs = np.cumsum([0] + [len(m.vertices) for m in meshes[:-1]])
    faces = np.concatenate([m.faces + o for m, o in zip(meshes, offs)])
    if not np.isfinite(verts).all():
        raise InputError("has NaN or infinite vertex coordinates")
    ext = verts.max(0) - verts.min(0)
    if not (ext > 1e-6).all():
        raise InputError(f"has zero size along an axis (extent {np.round(ext, 6).tolist()})")
    out = trimesh.Trimesh(vertices=verts, faces=faces, face_colors=colors, process=False)
    # which node each face came from: a manifest's joints name the nodes that move (hsm.assets.articulation)
    out.metadata["nodes"] = nodes
    out.metadata["face_node"] = np.concatenate([np.full(len(m.faces), k) for k, m in enumerate(meshes)])
    return out

"""Top-down and front orthographic views of a scene motif (the images the paper sends to the VLM).

A small deterministic ray-cast renderer (trimesh + embree, no GL): one ray
per pixel, face colour times a Lambert term. Top view: looking down -Y, +X to
the right, +Z down the image (as :mod:`hsm.conventions` draws plans). Front
view: looking from +Z towards -Z (at the motif's front), +X to the right, +Y up.
"""

from __future__ import annotations

import io

import numpy as np
import trimesh
from PIL import Image, ImageDraw

from .arrangement import Arrangement

BACKGROUND = (255, 255, 255)


def scene_mesh(arr: Arrangement) -> trimesh.Trimesh:
    """All leaves of ``arr`` in its frame as one mesh with per-face colours."""
    parts = []
    for leaf, mat in arr.world_leaves():
        m = leaf.mesh.copy()
        m.apply_transform(mat)
        parts.append(m)
    return trimesh.util.concatenate(parts)


def _render(mesh: trimesh.Trimesh, axes: tuple[int, int], view_dir: np.ndarray, flip_rows: bool,
            lo: np.ndarray, scale: float, shape: tuple[int, int], light: np.ndarray) -> np.ndarray:
    h, w = shape
    a, b = axes
    cols, rows = np.meshgrid(np.arange(w), np.arange(h))
    u = lo[a] + (cols + 0.5) * scale
    v = (lo[b] + (rows + 0.5) * scale) if not flip_rows else (lo[b] + (h - rows - 0.5) * scale)
    origins = np.zeros((h * w, 3))
    origins[:, a] = u.ravel()
    origins[:, b] = v.ravel()
    depth_axis = 3 - a - b
    far = mesh.bounds[1, depth_axis] + 1.0 if view_dir[depth_axis] < 0 else mesh.bounds[0, depth_axis] - 1.0
    origins[:, depth_axis] = far
    dirs = np.tile(view_dir, (h * w, 1))
    img = np.tile(np.array(BACKGROUND, dtype=float), (h * w, 1))
    tri, ray = mesh.ray.intersects_id(origins, dirs, multiple_hits=False)
    if len(tri):
        colors = np.asarray(mesh.visual.face_colors)[tri, :3].astype(float)
        shade = 0.35 + 0.65 * np.abs(mesh.face_normals[tri] @ light)
        img[ray] = colors * shade[:, None]
    return img.reshape(h, w, 3).clip(0, 255).astype(np.uint8)


def render_views(arr: Arrangement, size: int = 320) -> Image.Image:
    """Side-by-side top and front views, ``size`` pixels per view edge (plus a caption strip)."""
    mesh = scene_mesh(arr)
    lo, hi = mesh.bounds
    span = hi - lo
    margin = 0.08 * float(span.max()) + 1e-3
    lo, hi = lo - margin, hi + margin
    scale = float((hi - lo).max()) / size
    light = np.array([0.3, 0.8, 0.5])
    light /= np.linalg.norm(light)
    top = _render(mesh, (0, 2), np.array([0.0, -1.0, 0.0]), False, _centred(lo, hi, (0, 2), scale, size), scale,
                  (size, size), light)
    front = _render(mesh, (0, 1), np.array([0.0, 0.0, -1.0]), True, _centred(lo, hi, (0, 1), scale, size), scale,
                    (size, size), light)
    canvas = Image.new("RGB", (2 * size + 10, size + 18), BACKGROUND)
    canvas.paste(Image.fromarray(top), (0, 18))
    canvas.paste(Image.fromarray(front), (size + 10, 18))
    d = ImageDraw.Draw(canvas)
    d.text((4, 3), "top (+X right, +Z down)", fill=(0, 0, 0))
    d.text((size + 14, 3), "front (seen from +Z, +Y up)", fill=(0, 0, 0))
    d.line([(size + 5, 0), (size + 5, size + 18)], fill=(180, 180, 180))
    return canvas


def _centred(lo: np.ndarray, hi: np.ndarray, axes: tuple[int, int], scale: float, size: int) -> np.ndarray:
    """Lower corner that centres the content of ``axes`` in a ``size``-pixel panel at ``scale`` metres/pixel."""
    out = lo.copy()
    for a in axes:
        out[a] = (lo[a] + hi[a]) / 2 - size * scale / 2
    return out


def views_png(arr: Arrangement, size: int = 320) -> bytes:
    buf = io.BytesIO()
    render_views(arr, size).save(buf, format="PNG", optimize=False)
    return buf.getvalue()

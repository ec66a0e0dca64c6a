"""Contact sheets: every procedural category (or every catalogue asset) rendered on one PNG.

Rendering is a deterministic orthographic ray cast (trimesh + embreex when
available): one ray per pixel, face colour × Lambert shading, seen from the
front-right and above so the asset's +Z front is visible.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import numpy as np
import trimesh
from PIL import Image, ImageDraw, ImageFont

from ..io import atomic_write_bytes

BACKGROUND = (236, 238, 242)
VIEW_DIR = np.array([-0.55, -0.45, -1.0])
"""Direction the camera looks along (from +X+Y+Z towards the origin), in the asset frame."""
LIGHT_DIR = np.array([0.4, 0.8, 0.6])
COPLANAR = 2e-4
"""Hits closer than this along a ray (metres) are one surface: the part drawn last (a decal) shows."""


def _camera_basis(view: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    f = view / np.linalg.norm(view)
    right = np.cross(f, [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, f)
    return f, right, up


def render(mesh: trimesh.Trimesh, size: int = 192, view: np.ndarray = VIEW_DIR) -> Image.Image:
    """Orthographic shaded view of ``mesh`` (per-face colours) filling a ``size``² image."""
    f, right, up = _camera_basis(np.asarray(view, dtype=float))
    v = mesh.vertices
    center = (v.min(0) + v.max(0)) / 2
    # extent of the mesh on the image plane
    px, py = (v - center) @ right, (v - center) @ up
    half = max(np.abs(px).max(), np.abs(py).max(), 1e-6) * 1.08
    ii, jj = np.meshgrid(np.arange(size), np.arange(size), indexing="ij")  # row, column
    u = ((jj.ravel() + 0.5) / size * 2 - 1) * half
    w = (1 - (ii.ravel() + 0.5) / size * 2) * half
    radius = float(np.linalg.norm(v - center, axis=1).max()) + 1.0
    origins = center + np.outer(u, right) + np.outer(w, up) - f * radius
    dirs = np.tile(f, (len(origins), 1))
    img = np.empty((size * size, 3), dtype=float)
    img[:] = BACKGROUND
    img = _composite(mesh, origins, dirs, f, img)
    return Image.fromarray(np.clip(img, 0, 255).astype(np.uint8).reshape(size, size, 3))


def _shade(mesh: trimesh.Trimesh, faces: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Lambert-shaded RGB of ``faces`` seen along ``f``."""
    normals = mesh.face_normals[faces]
    normals = np.where((normals @ f)[:, None] > 0, -normals, normals)  # shade back faces like front faces
    lam = np.clip(normals @ (LIGHT_DIR / np.linalg.norm(LIGHT_DIR)), 0, 1)
    colors = mesh.visual.face_colors[faces, :3].astype(float)
    return colors * (0.45 + 0.55 * lam)[:, None]


def _composite(mesh: trimesh.Trimesh, origins: np.ndarray, dirs: np.ndarray, f: np.ndarray,
               background: np.ndarray) -> np.ndarray:
    """Front-to-back blending of every hit along each ray (parts with alpha < 255 are see-through: glass).

    Part faces come in drawing order (:func:`hsm.assets.parts.assemble`), so among coplanar hits the one with
    the highest face index is the later part."""
    locs, ray, tri = mesh.ray.intersects_location(origins, dirs, multiple_hits=True)
    out = background.copy()
    if len(ray) == 0:
        return out
    dist = np.einsum("ij,ij->i", locs - origins[ray], dirs[ray])
    # coplanar hits (a label on a panel): the later part wins, the others are the same surface and dropped
    bucket = np.round(dist / COPLANAR).astype(np.int64)
    order = np.lexsort((-tri, bucket, ray))
    ray, tri, bucket = ray[order], tri[order], bucket[order]
    keep = np.r_[True, (ray[1:] != ray[:-1]) | (bucket[1:] != bucket[:-1])]
    ray, tri = ray[keep], tri[keep]
    alpha = mesh.visual.face_colors[tri, 3].astype(float) / 255.0
    col = _shade(mesh, tri, f)
    # transmittance before each hit, per ray: exp(cumsum(log(1 - a))) restarted at every ray's first hit
    log_t = np.log(np.clip(1.0 - alpha, 1e-9, 1.0))
    csum = np.cumsum(log_t)
    first = np.r_[True, ray[1:] != ray[:-1]]
    start = np.maximum.accumulate(np.where(first, np.arange(len(ray)), 0))
    before = csum - log_t - (csum[start] - log_t[start])
    trans = np.exp(before)
    weight = trans * alpha
    acc = np.zeros((len(origins), 3))
    np.add.at(acc, ray, col * weight[:, None])
    rest = np.ones(len(origins))
    np.multiply.at(rest, ray, 1.0 - alpha)
    return acc + background * rest[:, None]


def contact_sheet(items: Iterable[tuple[str, trimesh.Trimesh]], columns: int = 10, tile: int = 160,
                  title: str | None = None) -> Image.Image:
    """Grid of rendered tiles, each labelled below with its name."""
    items = list(items)
    if not items:
        raise ValueError("nothing to draw on the contact sheet")
    label_h = 16
    rows = (len(items) + columns - 1) // columns
    top = 28 if title else 0
    sheet = Image.new("RGB", (columns * tile, top + rows * (tile + label_h)), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    font = ImageFont.load_default()
    if title:
        draw.text((8, 8), title, fill=(20, 20, 20), font=font)
    for k, (name, mesh) in enumerate(items):
        r, c = divmod(k, columns)
        x, y = c * tile, top + r * (tile + label_h)
        sheet.paste(render(mesh, tile - 4), (x + 2, y + 2))
        text = name if len(name) <= tile // 6 else name[: tile // 6 - 1] + "…"
        draw.text((x + 4, y + tile), text, fill=(30, 30, 30), font=font)
    return sheet


def save_png(image: Image.Image, path: str | Path) -> Path:
    """Write ``image`` as PNG atomically."""
    import io

    buf = io.BytesIO()
    image.save(buf, format="PNG")
    p = Path(path)
    atomic_write_bytes(p, buf.getvalue())
    return p

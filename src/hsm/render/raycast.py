"""Ray-cast renderer (trimesh + embree), the fallback when no OpenGL context can be made.

Same cameras, light rig and outputs as :mod:`hsm.render.gl`: one primary ray per
pixel, then shadow rays towards every other sky direction and the key light.
Deterministic; needs no GL at all.
"""

from __future__ import annotations

import numpy as np
import trimesh

from . import lights
from .cameras import Camera
from .geometry import ViewGeometry

SKY_STRIDE = 2
"""Use every ``SKY_STRIDE``-th sky direction (shadow rays are the cost here)."""
NORMAL_OFFSET = 0.012


def describe() -> str:
    return f"embree ray cast (trimesh {trimesh.__version__}, embree: {trimesh.ray.has_embree})"


def _mesh(geom: ViewGeometry) -> trimesh.Trimesh:
    v = geom.positions.reshape(-1, 3).astype(np.float64)
    return trimesh.Trimesh(vertices=v, faces=np.arange(len(v)).reshape(-1, 3), process=False)


def _visible(mesh: trimesh.Trimesh | None, origins: np.ndarray, direction: np.ndarray) -> np.ndarray:
    if mesh is None or not len(origins):
        return np.ones(len(origins))
    hit = mesh.ray.intersects_any(origins, np.tile(direction, (len(origins), 1)))
    return (~np.asarray(hit, dtype=bool)).astype(float)


class Session:
    """Ray-cast counterpart of :class:`hsm.render.gl.Session`."""

    name = "raycast"

    def __init__(self, sky_casters: ViewGeometry, center: np.ndarray, radius: float) -> None:
        self.casters = _mesh(sky_casters) if len(sky_casters.positions) else None
        self.sky_dirs = lights.SKY_DIRECTIONS[::SKY_STRIDE]

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def render(
        self, geom: ViewGeometry, key_casters: ViewGeometry, cam: Camera, key_dir: np.ndarray, width: int, height: int
    ) -> tuple[np.ndarray, np.ndarray]:
        rgb = np.zeros((height * width, 3), dtype=np.uint8)
        ids = np.full(height * width, -1, dtype=np.int32)
        if not len(geom.positions):
            return rgb.reshape(height, width, 3), ids.reshape(height, width)
        mesh = _mesh(geom)
        origins, dirs = cam.rays(width, height)
        tri, ray, loc = mesh.ray.intersects_id(origins, dirs, multiple_hits=False, return_locations=True)
        if not len(tri):
            return rgb.reshape(height, width, 3), ids.reshape(height, width)
        n = geom.normals[tri].astype(float)
        flip = np.einsum("ij,ij->i", n, dirs[ray]) > 0
        n[flip] *= -1
        p = loc + n * NORMAL_OFFSET
        sky, total = np.zeros(len(tri)), np.zeros(len(tri))
        for d in self.sky_dirs:
            c = n @ d
            lit = c > 0
            if lit.any():
                total[lit] += c[lit]
                sky[lit] += c[lit] * _visible(self.casters, p[lit], d)
        sky = np.divide(sky, total, out=np.zeros_like(sky), where=total > 0)
        key = np.clip(n @ key_dir, 0.0, None)
        lit = key > 0
        key[lit] *= _visible(_mesh(key_casters) if len(key_casters.positions) else None, p[lit], key_dir)
        fill = 0.5 + 0.5 * n[:, 1]
        albedo = (geom.colors[tri].astype(float) / 255.0) ** 2.2
        light = lights.SKY_WEIGHT * sky + lights.KEY_WEIGHT * key + lights.FILL_WEIGHT * fill
        lin = np.clip(albedo * light[:, None], 0.0, 1.0)
        rgb[ray] = np.rint(lin ** (1 / 2.2) * 255).astype(np.uint8)
        ids[ray] = geom.item[tri]
        return rgb.reshape(height, width, 3), ids.reshape(height, width)

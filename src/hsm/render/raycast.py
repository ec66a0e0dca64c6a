"""Ray-cast renderer (trimesh + embree), the fallback when no OpenGL context can be made.

Same cameras, light rig and outputs as :mod:`hsm.render.gl`: one primary ray per
pixel, then shadow rays towards every third sky direction and the key light.
Deterministic; needs no GL at all. embreex (installed with trimesh) is called
directly; without it trimesh's own ray engine does the same, slowly.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import trimesh

from . import lights
from .cameras import Camera
from .geometry import ViewGeometry
from .post import finish

SKY_STRIDE = 3
"""Use every ``SKY_STRIDE``-th sky direction (shadow rays are the cost here)."""
NORMAL_OFFSET = 0.012


def describe() -> str:
    engine = "embreex" if _embree() is not None else "trimesh's numpy ray engine"
    return f"embree ray cast ({engine}, trimesh {trimesh.__version__})"


def _embree() -> Any:
    try:
        from embreex import mesh_construction, rtcore_scene
    except ImportError:
        return None
    return mesh_construction, rtcore_scene


class _Tracer:
    """Closest-hit and occlusion queries against a triangle soup (embreex directly, else trimesh)."""

    def __init__(self, geom: ViewGeometry) -> None:
        self.empty = not len(geom.positions)
        lib = _embree()
        self.scene: Any = None
        self.mesh: trimesh.Trimesh | None = None
        if self.empty:
            return
        if lib is not None:
            mesh_construction, rtcore_scene = lib
            self.scene = rtcore_scene.EmbreeScene()
            mesh_construction.TriangleMesh(scene=self.scene, vertices=geom.positions.astype(np.float32))
        else:
            v = geom.positions.reshape(-1, 3).astype(np.float64)
            self.mesh = trimesh.Trimesh(vertices=v, faces=np.arange(len(v)).reshape(-1, 3), process=False)

    def first_hit(self, origins: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Triangle index (-1: none) and distance along the unit ``dirs`` of each ray's first hit."""
        tri = np.full(len(origins), -1, dtype=np.int64)
        dist = np.zeros(len(origins))
        if self.empty:
            return tri, dist
        if self.scene is not None:
            res = self.scene.run(origins.astype(np.float32), dirs.astype(np.float32), output=1)
            tri[:] = res["primID"]
            dist[:] = res["tfar"]
            return tri, dist
        assert self.mesh is not None
        hit, ray, loc = self.mesh.ray.intersects_id(origins, dirs, multiple_hits=False, return_locations=True)
        tri[ray] = hit
        dist[ray] = np.einsum("ij,ij->i", loc - origins[ray], dirs[ray])
        return tri, dist

    def visible(self, origins: np.ndarray, direction: np.ndarray) -> np.ndarray:
        """1.0 where a ray from ``origins`` towards ``direction`` escapes, else 0.0."""
        if self.empty or not len(origins):
            return np.ones(len(origins))
        dirs = np.broadcast_to(np.asarray(direction, dtype=np.float32), (len(origins), 3))
        if self.scene is not None:
            return (
                self.scene.run(origins.astype(np.float32), np.ascontiguousarray(dirs), query="OCCLUDED") < 0
            ).astype(float)
        assert self.mesh is not None
        return (~np.asarray(self.mesh.ray.intersects_any(origins, np.asarray(dirs, dtype=float)))).astype(float)


class Session:
    """Ray-cast counterpart of :class:`hsm.render.gl.Session`."""

    name = "raycast"

    def __init__(self, sky_casters: ViewGeometry, center: np.ndarray, radius: float) -> None:
        self.casters = _Tracer(sky_casters)
        self.sky_dirs = lights.SKY_DIRECTIONS[::SKY_STRIDE]

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def render(
        self,
        geom: ViewGeometry,
        key_casters: ViewGeometry,
        cam: Camera,
        key_dir: np.ndarray,
        width: int,
        height: int,
        keys: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Finished colour ``(height, width, 3)`` uint8 and item index ``(height, width)`` int32 (-1: background);
        ``keys`` are the outline keys by item index (:func:`hsm.render.post.outline_keys`).

        The sky casters stand in for the view's ``key_casters`` (they differ only by the objects on
        cut-away walls), which saves building an acceleration structure per view.
        """
        rgb = np.zeros((height * width, 3), dtype=np.uint8)
        ids = np.full(height * width, -1, dtype=np.int32)
        origins, dirs = cam.rays(width, height)
        tri, dist = _Tracer(geom).first_hit(origins, dirs)
        ray = np.nonzero(tri >= 0)[0]
        tri = tri[ray]
        if not len(tri):
            return finish(rgb.reshape(height, width, 3), ids.reshape(height, width), keys)
        loc = origins[ray] + dirs[ray] * dist[ray, None]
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
                sky[lit] += c[lit] * self.casters.visible(p[lit], d)
        sky = np.divide(sky, total, out=np.zeros_like(sky), where=total > 0)
        key = np.clip(n @ key_dir, 0.0, None)
        lit = key > 0
        key[lit] *= self.casters.visible(p[lit], key_dir)
        fill = 0.5 + 0.5 * n[:, 1]
        albedo = (geom.colors[tri].astype(float) / 255.0) ** 2.2
        light = lights.SKY_WEIGHT * sky + lights.KEY_WEIGHT * key + lights.FILL_WEIGHT * fill
        lin = np.clip(albedo * light[:, None], 0.0, 1.0)
        rgb[ray] = np.rint(lin ** (1 / 2.2) * 255).astype(np.uint8)
        ids[ray] = geom.item[tri]
        return finish(rgb.reshape(height, width, 3), ids.reshape(height, width), keys)

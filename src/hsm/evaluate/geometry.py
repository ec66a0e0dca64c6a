"""The evaluator's view of a scene: world meshes, oriented boxes and room geometry.

Everything stays in this project's frame (metres, +Y up, floor XZ, see
:mod:`hsm.conventions`). SceneEval works Z-up; its ``(x, y)`` plane is our
``(x, -z)`` plane and its ``z`` is our ``y`` (:func:`hsm.conventions.yup_to_zup`),
so every SceneEval definition carries over with "up" = +Y.

As in SceneEval, the floor height used by floor-based tests is the lowest
point over all objects (0 for an empty scene), not the room's own y = 0.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import trimesh
from shapely.geometry import Polygon

from .. import categories as cats
from ..assets import AssetLibrary
from ..room import Wall
from ..scene import Scene, SceneObject


@dataclass
class EvalObject:
    """One object as the metrics see it."""

    obj: SceneObject
    mesh: trimesh.Trimesh
    """World-frame mesh (asset mesh with ``obj.transform.matrix()`` applied)."""
    local_bounds: np.ndarray
    """``(2, 3)`` bounds of the asset mesh in its own frame, after the transform's scale, metres."""

    @property
    def id(self) -> str:
        return self.obj.id

    @property
    def category(self) -> str:
        return self.obj.category

    @property
    def yaw_deg(self) -> float:
        return self.obj.transform.yaw_deg

    @cached_property
    def rotation(self) -> np.ndarray:
        """World-from-local 4×4 without scale (scale is already in :attr:`local_bounds`)."""
        from ..conventions import pose_matrix

        return pose_matrix(self.obj.transform.position, self.yaw_deg)

    @cached_property
    def center(self) -> np.ndarray:
        """World centre of the oriented bounding box (the default-pose box), metres."""
        c = self.local_bounds.mean(axis=0)
        return (self.rotation @ np.append(c, 1.0))[:3]

    @cached_property
    def extents(self) -> np.ndarray:
        """Default-pose extents ``(width x, height y, depth z)``, metres."""
        return self.local_bounds[1] - self.local_bounds[0]

    @cached_property
    def footprint(self) -> Polygon:
        """World XZ footprint of the oriented box."""
        (x0, _, z0), (x1, _, z1) = self.local_bounds
        local = np.array([[x0, 0, z0, 1], [x1, 0, z0, 1], [x1, 0, z1, 1], [x0, 0, z1, 1]], dtype=float)
        w = (self.rotation @ local.T).T
        return Polygon(w[:, [0, 2]])

    @property
    def bottom(self) -> float:
        return float(self.mesh.bounds[0][1])

    @property
    def top(self) -> float:
        return float(self.mesh.bounds[1][1])

    def to_local(self, points_xz: np.ndarray) -> np.ndarray:
        """World XZ points ``(n, 2)`` in this object's local XZ frame (x right-of-viewer, z front)."""
        inv = np.linalg.inv(self.rotation)
        p = np.asarray(points_xz, dtype=float).reshape(-1, 2)
        h = np.stack([p[:, 0], np.zeros(len(p)), p[:, 1], np.ones(len(p))], axis=1)
        return (inv @ h.T).T[:, [0, 2]]

    def front(self) -> np.ndarray:
        """World XZ unit vector the object faces."""
        from ..conventions import front_vector

        f = front_vector(self.yaw_deg)
        return np.array([f[0], f[2]])


@dataclass
class EvalScene:
    scene: Scene
    objects: list[EvalObject] = field(default_factory=list)

    @property
    def room(self):
        return self.scene.room

    @cached_property
    def floor_polygon(self) -> Polygon:
        return self.scene.room.polygon()

    @cached_property
    def walls(self) -> list[Wall]:
        return self.scene.room.walls()

    @cached_property
    def floor_y(self) -> float:
        """Lowest point over all objects (SceneEval's floor height), 0 for an empty scene."""
        if not self.objects:
            return 0.0
        return float(min(o.bottom for o in self.objects))

    def by_id(self, object_id: str) -> EvalObject:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)


def object_kind(category: str, level: str) -> str:
    """Where a category lives (``floor | wall | ceiling | small``), falling back to the object's level."""
    try:
        return cats.get(category).kind
    except KeyError:
        cat, _ = cats.lookup(category)
        return cat.kind if cat is not None else level


def object_mesh(assets: AssetLibrary, obj: SceneObject) -> trimesh.Trimesh:
    """The asset mesh of ``obj`` in its own frame, with extent ``obj.dimensions``.

    ``AssetLibrary.mesh_for`` caches by asset reference only, so two objects with
    the same reference but different sizes would share the first one's mesh; a
    mesh whose extent disagrees with the object's dimensions is rebuilt with an
    empty library.
    """
    mesh = assets.mesh_for(obj.asset, obj.dimensions)
    if not np.allclose(mesh.extents, obj.dimensions, atol=1e-4):
        fresh = type(assets)().mesh_for(obj.asset, obj.dimensions)
        if np.allclose(fresh.extents, obj.dimensions, atol=1e-4):
            return fresh
    return mesh


def build_eval_scene(scene: Scene, assets: AssetLibrary | None = None) -> EvalScene:
    """World meshes for every object of ``scene`` (rebuilt from the asset library)."""
    assets = assets or AssetLibrary()
    out = []
    for obj in scene.objects:
        local = object_mesh(assets, obj)
        world = local.copy()
        world.apply_transform(obj.transform.matrix())
        lb = np.asarray(local.bounds, dtype=float) * np.asarray(obj.transform.scale, dtype=float)
        out.append(EvalObject(obj=obj, mesh=world, local_bounds=np.sort(lb, axis=0)))
    return EvalScene(scene=scene, objects=out)

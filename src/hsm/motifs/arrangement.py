"""Scene-motif arrangements: rigid frames of object leaves and nested arrangements.

A :class:`Leaf` is one object (label, category, extent, mesh). An
:class:`Arrangement` is the result of one motif program: its members
(leaves or child arrangements) each carry a :class:`Pose` in the
arrangement's own frame. Both behave like an asset (see
:mod:`hsm.conventions`): metres, +Y up, front +Z, origin at the centre of the
bottom of the bounding box, which is also the *pivot* (footprint centre) an
arrangement is moved and rotated about. A child arrangement is therefore a
rigid unit: moving or rotating it keeps every internal relation.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import trimesh
from shapely.geometry import MultiPoint, Polygon

from ..conventions import normalize_yaw, pose_matrix
from ..scene import AssetRef, MotifNode, SceneObject, Transform

Vec3 = tuple[float, float, float]


@dataclass
class Pose:
    """Pose of a member in its parent arrangement's frame: position of its origin (metres) and yaw (degrees)."""

    position: Vec3 = (0.0, 0.0, 0.0)
    yaw_deg: float = 0.0

    def matrix(self) -> np.ndarray:
        """4×4 parent-from-member matrix."""
        return pose_matrix(self.position, self.yaw_deg)


@dataclass
class Leaf:
    """One object of a scene motif."""

    label: str
    """Object label as used in the motif call, e.g. ``"book"``."""
    category: str
    dims: Vec3
    """Extent ``(width x, height y, depth z)`` in the object's own frame, metres."""
    mesh: trimesh.Trimesh
    """Mesh in the object frame (bottom-centre origin, front +Z)."""
    ref: AssetRef
    pose: Pose = field(default_factory=Pose)
    level: str = "small"
    description: str = ""
    resolver: Callable[[Vec3], Leaf] | None = field(default=None, repr=False, compare=False)
    """Re-resolves the same label at another extent (used to lay objects flat)."""
    object_id: str | None = None

    @property
    def local_mesh(self) -> trimesh.Trimesh:
        return self.mesh

    def copy(self) -> Leaf:
        c = copy.copy(self)
        c.pose = Pose(self.pose.position, self.pose.yaw_deg)
        return c

    def lying(self) -> Leaf:
        """The same object laid on its largest face when it stands upright (height > width and depth)."""
        w, h, d = self.dims
        if self.resolver is None or h <= max(w, d):
            return self.copy()
        if w >= d:
            return self.resolver((w, min(d, h), max(d, h)))
        return self.resolver((max(w, h), min(w, h), d))

    def leaves(self) -> Iterator[Leaf]:
        yield self


@dataclass
class Arrangement:
    """The result of one motif program: members posed in a shared frame (see module doc)."""

    motif: str
    members: list[Unit]
    args: dict[str, Any] = field(default_factory=dict)
    """JSON-able arguments of the call (object arguments as labels or nested call text)."""
    pose: Pose = field(default_factory=Pose)
    description: str = ""
    touching: bool = False
    """The motif says its members touch (stack, pile, pyramid, on_top): optimisation pulls them together."""
    wall: bool = False
    """A wall motif: members hang in the XY plane; no gravity."""
    node_id: str | None = None

    def __post_init__(self) -> None:
        self.recentre()

    # -- geometry -------------------------------------------------------------
    def member_mesh(self, i: int) -> trimesh.Trimesh:
        """Mesh of member ``i`` in this arrangement's frame."""
        m = self.members[i]
        mesh = m.mesh.copy() if isinstance(m, Leaf) else m.combined_mesh()
        mesh.apply_transform(m.pose.matrix())
        return mesh

    def combined_mesh(self) -> trimesh.Trimesh:
        """All leaf meshes in this arrangement's own frame (ignoring its pose)."""
        return trimesh.util.concatenate([self.member_mesh(i) for i in range(len(self.members))])

    @property
    def mesh(self) -> trimesh.Trimesh:
        return self.combined_mesh()

    @property
    def dims(self) -> Vec3:
        """Extent of the arrangement's bounding box in its own frame, metres."""
        lo, hi = self.bounds()
        e = hi - lo
        return (float(e[0]), float(e[1]), float(e[2]))

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Axis-aligned ``(min, max)`` corners in the arrangement frame."""
        pts = np.vstack([_box_corners(m) for m in self.members])
        return pts.min(axis=0), pts.max(axis=0)

    def footprint(self) -> Polygon:
        """Convex XZ footprint (shapely polygon of ``(x, z)``) in the arrangement frame."""
        pts = np.vstack([_box_corners(m)[:, [0, 2]] for m in self.members])
        hull = MultiPoint([tuple(p) for p in pts]).convex_hull
        return hull if isinstance(hull, Polygon) else hull.buffer(1e-4)

    def recentre(self) -> None:
        """Shift members so the bounding-box bottom centre (the pivot) is the frame origin."""
        if not self.members:
            return
        lo, hi = self.bounds()
        c = np.array([(lo[0] + hi[0]) / 2, lo[1], (lo[2] + hi[2]) / 2])
        if np.allclose(c, 0.0, atol=1e-12):
            return
        for m in self.members:
            m.pose = Pose(tuple(float(v) for v in np.asarray(m.pose.position) - c), m.pose.yaw_deg)

    # -- rigid motion -----------------------------------------------------------
    def moved(self, dx: float, dy: float, dz: float) -> Arrangement:
        """A copy translated by ``(dx, dy, dz)`` metres in the parent frame."""
        c = self.copy()
        c.pose = Pose(tuple(float(a + b) for a, b in zip(self.pose.position, (dx, dy, dz))), self.pose.yaw_deg)
        return c

    def rotated(self, yaw_deg: float) -> Arrangement:
        """A copy rotated about its pivot (footprint centre) by ``yaw_deg`` degrees, CCW from above."""
        c = self.copy()
        c.pose = Pose(self.pose.position, normalize_yaw(self.pose.yaw_deg + yaw_deg))
        return c

    def copy(self) -> Arrangement:
        c = copy.copy(self)
        c.members = [m.copy() for m in self.members]
        c.pose = Pose(self.pose.position, self.pose.yaw_deg)
        c.args = dict(self.args)
        return c

    # -- traversal --------------------------------------------------------------
    def leaves(self) -> Iterator[Leaf]:
        for m in self.members:
            yield from m.leaves()

    def world_leaves(self, parent: np.ndarray | None = None) -> list[tuple[Leaf, np.ndarray]]:
        """Every leaf with its 4×4 matrix in the root frame (the root's own pose is ignored)."""
        base = np.eye(4) if parent is None else parent
        out: list[tuple[Leaf, np.ndarray]] = []
        for m in self.members:
            mat = base @ m.pose.matrix()
            if isinstance(m, Leaf):
                out.append((m, mat))
            else:
                out.extend(m.world_leaves(mat))
        return out

    def count(self) -> int:
        return sum(1 for _ in self.leaves())

    def assign_ids(self, prefix: str = "motif") -> None:
        """Give every node and leaf a stable id (``motif_0``, ``book_0``, ...) in depth-first order."""
        counters: dict[str, int] = {}
        nodes = [0]

        def walk(a: Arrangement) -> None:
            a.node_id = f"{prefix}_{nodes[0]}"
            nodes[0] += 1
            for m in a.members:
                if isinstance(m, Leaf):
                    k = counters.get(m.category, 0)
                    counters[m.category] = k + 1
                    m.object_id = f"{m.category}_{k}"
                else:
                    walk(m)

        walk(self)

    def to_motif_node(self) -> MotifNode:
        """The scene-level record of this tree (ids assigned on first use)."""
        if self.node_id is None:
            self.assign_ids()
        return MotifNode(id=self.node_id, type=self.motif, args=self.args,
                         children=[m.to_motif_node() for m in self.members if isinstance(m, Arrangement)],
                         object_ids=[m.object_id for m in self.members if isinstance(m, Leaf)],
                         description=self.description)

    def to_tree(self) -> dict[str, Any]:
        """JSON-able tree: every node and leaf with its local pose in its parent's frame, plus this node's
        bounding box and XZ footprint in its own frame."""
        if self.node_id is None:
            self.assign_ids()
        lo, hi = self.bounds()
        members = []
        for m in self.members:
            pose = {"position": list(m.pose.position), "yaw_deg": m.pose.yaw_deg}
            if isinstance(m, Leaf):
                members.append({"object_id": m.object_id, "label": m.label, "category": m.category,
                                "dimensions": list(m.dims), "local": pose})
            else:
                members.append({**m.to_tree(), "local": pose})
        return {"id": self.node_id, "motif": self.motif, "args": self.args,
                "bbox_min": [float(v) for v in lo], "bbox_max": [float(v) for v in hi],
                "footprint": [[float(x), float(z)] for x, z in list(self.footprint().exterior.coords)[:-1]],
                "members": members}

    def to_scene_objects(self, origin: np.ndarray | None = None) -> list[SceneObject]:
        """One :class:`SceneObject` per leaf, placed by ``origin`` (4×4, default identity) ∘ its motif transform."""
        if self.node_id is None:
            self.assign_ids()
        owners: dict[int, str] = {}

        def walk(a: Arrangement) -> None:
            for m in a.members:
                if isinstance(m, Leaf):
                    owners[id(m)] = a.node_id
                else:
                    walk(m)

        walk(self)
        out = []
        for leaf, mat in self.world_leaves(origin):
            yaw = float(np.degrees(np.arctan2(mat[0, 2], mat[2, 2])))
            out.append(SceneObject(id=leaf.object_id, category=leaf.category, description=leaf.description or leaf.label,
                                   level=leaf.level, asset=leaf.ref,
                                   transform=Transform(position=tuple(float(v) for v in mat[:3, 3]),
                                                       yaw_deg=normalize_yaw(round(yaw, 9))),
                                   dimensions=leaf.dims, motif_id=owners[id(leaf)]))
        return out


Unit = Leaf | Arrangement
"""Anything a motif argument can take: an object or a nested arrangement."""


def _box_corners(m: Unit) -> np.ndarray:
    """The 8 corners ``(8, 3)`` of a member's bounding box, in its parent's frame."""
    w, h, d = m.dims
    x = np.array([-w / 2, w / 2])
    z = np.array([-d / 2, d / 2])
    y = np.array([0.0, h])
    local = np.array(np.meshgrid(x, y, z, indexing="ij")).reshape(3, -1).T
    mat = m.pose.matrix()
    return local @ mat[:3, :3].T + mat[:3, 3]


def place(unit: Unit, position: Vec3, yaw_deg: float = 0.0) -> Unit:
    """A copy of ``unit`` with its origin at ``position`` (metres) and yaw ``yaw_deg`` in the parent frame."""
    c = unit.copy()
    c.pose = Pose(tuple(float(v) for v in position), normalize_yaw(float(yaw_deg)))
    return c


def half_extent_along(unit: Unit, yaw_deg: float, axis: int) -> float:
    """Half extent (metres) of ``unit``'s footprint along the parent X (``axis=0``) or Z (``axis=2``) when yawed."""
    w, _, d = unit.dims
    t = np.radians(yaw_deg)
    c, s = abs(np.cos(t)), abs(np.sin(t))
    return float((w * c + d * s) / 2 if axis == 0 else (w * s + d * c) / 2)

"""The triangles a renderer draws: every object and the room shell as one flat triangle soup.

Each triangle keeps its world position (metres, +Y up), face normal, sRGB colour
and the index of the :class:`Item` it belongs to, so a view can drop items
(near walls cut away, ceiling objects hidden from above) by a boolean mask and
read object ids back from an id buffer.
"""

from __future__ import annotations

import re
from collections.abc import Collection
from dataclasses import dataclass
from typing import Any

import numpy as np
import trimesh

from ..assets import AssetLibrary
from ..export.glb import room_meshes
from ..scene import Scene

STUB_HEIGHT = 0.06
"""Height (m) a cut-away wall keeps, so the room's outline stays visible."""
STUB_COLOR = (120, 118, 112)
"""Colour of a cut-away wall stub: a darker grey reads as a section through the wall."""

_WALL_NAME = re.compile(r"^room/wall_(\d+)_\d+$")


@dataclass(frozen=True)
class Item:
    """One drawable thing: a scene object or a piece of the room shell."""

    name: str
    """Object id, or ``room/floor`` / ``room/wall_<i>_<k>`` for the shell."""
    kind: str
    """``object``, ``floor`` or ``wall``."""
    level: str | None = None
    """The object's level (``floor``, ``wall``, ``ceiling``, ``small``); ``None`` for the shell."""
    wall: int | None = None
    """Wall index of a wall piece or of an object hanging on that wall."""
    category: str = ""


@dataclass
class RenderMesh:
    """Triangle soup of a scene, world frame, one row per triangle."""

    positions: np.ndarray
    """``(T, 3, 3)`` float32 corner positions, metres."""
    normals: np.ndarray
    """``(T, 3)`` float32 unit face normals."""
    colors: np.ndarray
    """``(T, 3)`` uint8 sRGB face colours."""
    item: np.ndarray
    """``(T,)`` int32 index into :attr:`items` of each triangle."""
    items: list[Item]
    stub_positions: np.ndarray
    """``(S, 3, 3)`` triangles of the low wall stubs drawn where a wall is cut away."""
    stub_normals: np.ndarray
    stub_item: np.ndarray
    """``(S,)`` index into :attr:`items` of the wall piece each stub triangle replaces."""

    @property
    def bounds(self) -> np.ndarray:
        """``(2, 3)`` lower and upper corner of everything, metres."""
        p = self.positions.reshape(-1, 3)
        return np.stack([p.min(axis=0), p.max(axis=0)])


def face_colors(mesh: trimesh.Trimesh) -> np.ndarray:
    """``(F, 3)`` uint8 sRGB colour of every face (textures sampled to colours, grey when there are none)."""
    vis: Any = mesh.visual
    if vis is not None and vis.kind == "texture":
        vis = vis.to_color()
    if vis is None or vis.kind is None:
        return np.full((len(mesh.faces), 3), 170, dtype=np.uint8)
    return np.asarray(vis.face_colors, dtype=np.uint8)[:, :3]


def _wall_of(scene: Scene) -> dict[str, int]:
    """Wall index of every object that hangs on a wall (through its support region)."""
    region_wall = {r.id: r.wall_index for r in scene.regions if r.kind == "wall" and r.wall_index is not None}
    out: dict[str, int] = {}
    for o in scene.objects:
        if o.support is not None and o.support.region_id in region_wall:
            out[o.id] = int(region_wall[o.support.region_id])
    return out


def build_render_mesh(scene: Scene, assets: AssetLibrary | None = None) -> RenderMesh:
    """Flatten the room shell and every object of ``scene`` into one :class:`RenderMesh`."""
    assets = assets or AssetLibrary()
    walls = _wall_of(scene)
    items: list[Item] = []
    pos, nrm, col, idx = [], [], [], []
    stub_pos, stub_nrm, stub_idx = [], [], []

    def add(mesh: trimesh.Trimesh, matrix: np.ndarray | None, item: Item) -> int:
        k = len(items)
        items.append(item)
        v = np.asarray(mesh.vertices, dtype=np.float64)
        if matrix is not None:
            v = v @ matrix[:3, :3].T + matrix[:3, 3]
        tris = v[np.asarray(mesh.faces)]
        n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
        length = np.linalg.norm(n, axis=1)
        keep = length > 1e-12
        pos.append(tris[keep])
        nrm.append(n[keep] / length[keep, None])
        col.append(face_colors(mesh)[keep])
        idx.append(np.full(int(keep.sum()), k, dtype=np.int32))
        return k

    for name, mesh in room_meshes(scene).items():
        m = _WALL_NAME.match(name)
        if m is None:
            add(mesh, None, Item(name=name, kind="floor"))
            continue
        k = add(mesh, None, Item(name=name, kind="wall", wall=int(m.group(1))))
        v = np.asarray(mesh.vertices, dtype=np.float64)
        if v[:, 1].min() < STUB_HEIGHT:  # only pieces that start at the floor leave a stub
            v = v.copy()
            v[:, 1] = np.minimum(v[:, 1], STUB_HEIGHT)
            tris = v[np.asarray(mesh.faces)]
            n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
            length = np.linalg.norm(n, axis=1)
            keep = length > 1e-12
            stub_pos.append(tris[keep])
            stub_nrm.append(n[keep] / length[keep, None])
            stub_idx.append(np.full(int(keep.sum()), k, dtype=np.int32))
    for obj in scene.objects:
        mesh = assets.mesh_for(obj.asset, obj.dimensions)
        add(
            mesh,
            obj.transform.matrix(),
            Item(name=obj.id, kind="object", level=obj.level, wall=walls.get(obj.id), category=obj.category),
        )

    def cat(parts: list[np.ndarray], shape: tuple[int, ...], dtype: type) -> np.ndarray:
        return np.concatenate(parts).astype(dtype) if parts else np.zeros(shape, dtype=dtype)

    return RenderMesh(
        positions=cat(pos, (0, 3, 3), np.float32),
        normals=cat(nrm, (0, 3), np.float32),
        colors=cat(col, (0, 3), np.uint8),
        item=cat(idx, (0,), np.int32),
        items=items,
        stub_positions=cat(stub_pos, (0, 3, 3), np.float32),
        stub_normals=cat(stub_nrm, (0, 3), np.float32),
        stub_item=cat(stub_idx, (0,), np.int32),
    )


@dataclass
class ViewGeometry:
    """The triangles one view draws (a selection of a :class:`RenderMesh` plus stubs)."""

    positions: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    item: np.ndarray
    """Item index per triangle; stubs carry the index of the wall piece they replace."""


def select(
    rm: RenderMesh, cut_walls: set[int], hide_levels: Collection[str] = (), stubs: bool = True, shell: bool = True
) -> ViewGeometry:
    """Triangles of ``rm`` for one view.

    Walls in ``cut_walls`` are left out (lowered to stubs when ``stubs``), with the objects hanging
    on them; objects of ``hide_levels`` are left out; ``shell=False`` leaves out the whole room shell
    (floor, walls and stubs), as shadow casters do.
    """
    drop = np.array(
        [
            (it.kind != "object" and not shell)
            or (it.kind == "wall" and it.wall in cut_walls)
            or (it.kind == "object" and (it.level in hide_levels or (it.level == "wall" and it.wall in cut_walls)))
            for it in rm.items
        ],
        dtype=bool,
    )
    keep = ~drop[rm.item] if len(rm.items) else np.zeros(0, dtype=bool)
    stub_keep = np.array([shell and stubs and rm.items[i].wall in cut_walls for i in rm.stub_item], dtype=bool)
    stub_col = np.tile(np.asarray(STUB_COLOR, dtype=np.uint8), (int(stub_keep.sum()), 1))
    return ViewGeometry(
        positions=np.concatenate([rm.positions[keep], rm.stub_positions[stub_keep]]),
        normals=np.concatenate([rm.normals[keep], rm.stub_normals[stub_keep]]),
        colors=np.concatenate([rm.colors[keep], stub_col]),
        item=np.concatenate([rm.item[keep], rm.stub_item[stub_keep]]),
    )

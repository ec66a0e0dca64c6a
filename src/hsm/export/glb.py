"""GLB export: one node per object, named by its id, with category and description in the node's extras.

glTF is Y-up, metres, front +Z: exactly this project's convention, so no
axis conversion happens here. The room shell (floor, walls with door and
window holes cut as gaps) is added as nodes named ``room/...``.
"""

from __future__ import annotations

import numpy as np
import trimesh

from ..assets import AssetLibrary
from ..room import Room
from ..scene import Scene

FLOOR_COLOR = (200, 195, 185, 255)
WALL_COLOR = (235, 235, 230, 255)
WALL_T = 0.1


def room_meshes(scene: Scene) -> dict[str, trimesh.Trimesh]:
    """Floor slab and wall pieces (walls split around doors and windows), world frame; a building's scene has
    every room's shell, named ``<room id>/room/...``."""
    if scene.rooms is None:
        return shell_meshes(scene.room)
    from ..building.geometry import door_reach, single_room
    from ..building.merge import building_of

    building = building_of(scene)
    reach = door_reach(building)
    out: dict[str, trimesh.Trimesh] = {}
    for r in scene.rooms:
        out.update(shell_meshes(single_room(building, r.id, reach), prefix=f"{r.id}/room"))
    return out


def shell_meshes(room: Room, prefix: str = "room") -> dict[str, trimesh.Trimesh]:
    """One room's floor slab and wall pieces, named ``<prefix>/floor`` and ``<prefix>/wall_<i>_<k>``."""
    out: dict[str, trimesh.Trimesh] = {}
    poly = room.polygon()
    floor = trimesh.creation.extrude_polygon(poly, 0.02)
    # extrude_polygon works in XY and extrudes along +Z: map (a, b, c) -> (a, c - 0.02, b).
    # That swap is a reflection, so the winding is inverted back afterwards.
    floor.apply_transform(np.array([[1, 0, 0, 0], [0, 0, 1, -0.02], [0, 1, 0, 0], [0, 0, 0, 1.0]]))
    floor.invert()
    floor.visual.face_colors = FLOOR_COLOR
    out[f"{prefix}/floor"] = floor
    for w in room.walls():
        cuts = sorted((o.position - o.width / 2, o.position + o.width / 2, o.sill, o.sill + o.height)
                      for o in room.openings() if o.wall == w.index)
        pieces = _wall_pieces(w.length, room.height, cuts)
        for k, (u0, u1, v0, v1) in enumerate(pieces):
            length, hgt = u1 - u0, v1 - v0
            if length <= 1e-4 or hgt <= 1e-4:
                continue
            m = trimesh.creation.box(extents=(length, hgt, WALL_T))
            c = w.point_at((u0 + u1) / 2) - w.inward * (WALL_T / 2)
            yaw = np.arctan2(-w.direction[1], w.direction[0])  # turns local +X onto the wall direction
            rot = trimesh.transformations.rotation_matrix(yaw, [0, 1, 0])
            m.apply_transform(rot)
            m.apply_translation([c[0], (v0 + v1) / 2, c[1]])
            m.visual.face_colors = WALL_COLOR
            out[f"{prefix}/wall_{w.index}_{k}"] = m
    return out


def _wall_pieces(length: float, height: float, cuts: list[tuple[float, float, float, float]]):
    """Split a wall ``[0, length] × [0, height]`` into boxes around rectangular holes."""
    pieces = []
    u = 0.0
    for (u0, u1, v0, v1) in cuts:
        if u0 > u:
            pieces.append((u, u0, 0.0, height))
        pieces.append((u0, u1, 0.0, v0))
        pieces.append((u0, u1, v1, height))
        u = max(u, u1)
    if u < length:
        pieces.append((u, length, 0.0, height))
    return pieces


def scene_to_trimesh(scene: Scene, assets: AssetLibrary | None = None, with_room: bool = True) -> trimesh.Scene:
    """A :class:`trimesh.Scene` with one node per object (world transforms applied by the node)."""
    assets = assets or AssetLibrary()
    ts = trimesh.Scene()
    if with_room:
        for name, m in room_meshes(scene).items():
            ts.add_geometry(m, node_name=name, geom_name=name, metadata={"category": "room"})
    for obj in scene.objects:
        mesh = assets.mesh_for(obj.asset, obj.dimensions)
        ts.add_geometry(mesh.copy(), node_name=obj.id, geom_name=f"{obj.id}_mesh",
                        transform=obj.transform.matrix(),
                        metadata={"category": obj.category, "description": obj.description, "level": obj.level})
    return ts


def scene_to_glb(scene: Scene, assets: AssetLibrary | None = None) -> bytes:
    return scene_to_trimesh(scene, assets).export(file_type="glb")

"""Geometric check that every small object of a scene stands on a real surface of its host.

Used by ``tests/test_regions_scenes.py`` (slow) and ``benchmarks/bench_regions.py --scenes``.
For each small object (``level == "small"``) whose support names a host:

* **support**: a ray straight down from just above the object's bottom centre hits a face of
  the host's mesh (placed in the world by the host's transform) within 1.5 cm, that face faces up
  (``n_y >= 0.95``), and it is not the top of a loose part of the host lying on another of its
  surfaces (a connected part under 0.2 m² whose bottom is within 1 cm of an upward face of another
  part: a book on a shelf). Objects standing on another small object of the same host (a stack)
  are followed down to the one that stands on the host;
* **width**: the host's upward faces at that height (coplanar within 3 mm, gaps of at most 2 cm
  closed) cover at least 90 % of the object's footprint, and the connected surface under the
  centre is wider than the footprint's shorter side (its largest inscribed circle).

A stretcher rail, a backrest cap, a foot step or a fragment fails the width test for any object
at least as wide as it; the top of a book fails the support test (it is no face of the host).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
import trimesh

from hsm.conventions import footprint_corners
from hsm.scene import Scene


@dataclass
class Support:
    object_id: str
    host_id: str
    category: str
    on_host: bool
    """The surface under the object's centre is a face of the host (possibly under a stack)."""
    covered: float
    """Share of the object's footprint on the host's upward faces at that height."""
    width: float
    """Largest inscribed circle diameter of the host's surface under the centre (metres)."""
    need: float
    """The footprint's shorter side (metres)."""
    height: float

    @property
    def ok(self) -> bool:
        return self.on_host and self.covered >= 0.9 and self.width >= self.need + 0.002  # strictly wider


def _world_mesh(library, obj) -> trimesh.Trimesh:
    m = library.mesh_for(obj.asset, tuple(obj.dimensions)).copy()
    m.apply_transform(obj.transform.matrix())
    return m


def check_scene(scene: Scene, library) -> list[Support]:
    """One :class:`Support` per small object placed on a host (``library``: an ``hsm.assets.AssetLibrary``
    with the scene's catalogue)."""
    by_id = {o.id: o for o in scene.objects}
    hosts: dict[str, trimesh.Trimesh] = {}
    out = []
    small = [o for o in scene.objects if o.level == "small" and o.support.parent_id in by_id]
    for o in small:
        host = by_id[o.support.parent_id]
        if host.id not in hosts:
            hosts[host.id] = _world_mesh(library, host)
        hm = hosts[host.id]
        x, y, z = o.transform.position
        base = o
        for _ in range(8):  # follow a stack down to the object standing on the host
            below = [
                s
                for s in small
                if s is not base
                and s.support.parent_id == host.id
                and abs(s.transform.position[1] + s.dimensions[1] - base.transform.position[1]) <= 0.01
                and shapely.Polygon(_foot(s)).contains(shapely.Point(x, z))
            ]
            if not below or _hits_host(hm, x, base.transform.position[1], z) is not None:
                break
            base = below[0]
        hit = _hits_host(hm, x, base.transform.position[1], z)
        foot = shapely.Polygon(_foot(o))
        need = float(min(o.dimensions[0], o.dimensions[2]))
        if hit is None:
            out.append(Support(o.id, host.id, o.category, False, 0.0, 0.0, need, float(y)))
            continue
        surface = _surface_at(hm, hit, (x, z))
        cov = float(foot.intersection(surface).area / foot.area) if foot.area > 0 else 0.0
        under = next(
            (p for p in getattr(surface, "geoms", [surface]) if p.buffer(1e-6).contains(shapely.Point(x, z))), None
        )
        width = 2 * shapely.maximum_inscribed_circle(under, 1e-3).length if under is not None else 0.0
        out.append(Support(o.id, host.id, o.category, True, cov, float(width), need, float(hit)))
    return out


def _foot(o) -> np.ndarray:
    x, _, z = o.transform.position
    return footprint_corners((x, z), o.dimensions[0], o.dimensions[2], o.transform.yaw_deg)


def _hits_host(hm: trimesh.Trimesh, x: float, y: float, z: float) -> float | None:
    """Height of the host face straight under ``(x, z)`` within 1.5 cm below ``y``, if it faces up and
    is no loose part's top."""
    loc, _, tri = hm.ray.intersects_location([[x, y + 0.005, z]], [[0.0, -1.0, 0.0]], multiple_hits=False)
    if len(tri) == 0 or loc[0][1] < y - 0.015 or hm.face_normals[tri[0], 1] < 0.95:
        return None
    return None if _loose(hm, int(tri[0])) else float(loc[0][1])


def _loose(hm: trimesh.Trimesh, face: int) -> bool:
    """Whether ``face`` belongs to a small connected part lying on an upward face of another part."""
    if "_parts" not in hm.metadata:
        from scipy.sparse import coo_matrix
        from scipy.sparse.csgraph import connected_components

        merged = trimesh.Trimesh(hm.vertices.copy(), hm.faces.copy(), process=False)
        merged.merge_vertices()  # same faces, shared vertices: parts are connected by their edges
        n, adj = len(merged.faces), merged.face_adjacency
        hm.metadata["_parts"] = connected_components(
            coo_matrix((np.ones(len(adj)), (adj[:, 0], adj[:, 1])), shape=(n, n)), directed=False
        )[1]
    part = hm.metadata["_parts"]
    mine = part == part[face]
    v = hm.triangles[mine].reshape(-1, 3)
    lo, hi = v.min(axis=0), v.max(axis=0)
    if (hi[0] - lo[0]) * (hi[2] - lo[2]) >= 0.2 or mine.all():
        return False
    c = hm.triangles_center
    others = np.flatnonzero(
        ~mine
        & (hm.face_normals[:, 1] >= 0.95)
        & (np.abs(c[:, 1] - lo[1]) <= 0.01)
        & (c[:, 0] > lo[0] - 0.05)
        & (c[:, 0] < hi[0] + 0.05)
        & (c[:, 2] > lo[2] - 0.05)
        & (c[:, 2] < hi[2] + 0.05)
    )
    return len(others) > 0


def _surface_at(hm: trimesh.Trimesh, y: float, near: tuple[float, float]) -> shapely.Geometry:
    """The host's upward faces within 3 mm of height ``y`` in XZ, gaps of at most 2 cm closed."""
    c = hm.triangles_center
    sel = np.flatnonzero((hm.face_normals[:, 1] >= 0.95) & (np.abs(c[:, 1] - y) <= 0.003))
    faces = shapely.union_all(shapely.polygons(hm.triangles[sel][:, :, [0, 2]]))
    return faces.buffer(0.01).buffer(-0.01).union(faces)

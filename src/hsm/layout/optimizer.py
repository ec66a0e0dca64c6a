"""Scene-level spatial optimiser (HSM supplement, "Scene Spatial Optimization"), run after each level.

Motifs are rigid units: all objects with the same ``motif_id`` move together. For the
motifs of one level it

1. detects mesh interpenetration between units (python-fcl through
   :class:`trimesh.collision.CollisionManager`, contact depth in metres);
2. resolves a collision by a small lift first (only where the unit may leave its plane
   upwards: small objects, wall objects), then by horizontal moves away from the colliders
   with a step adapted to the penetration depth; floor units stay on the floor and in the
   room, wall units slide along their wall, ceiling units stay on the ceiling;
3. validates support by downward rays (embree through trimesh) from the centre and
   corners of each floor/small unit's base, 1 cm tolerance, and drops an unsupported unit
   onto the nearest support below.

Units that are already valid do not move. The report lists every move and every problem
it could not fix; the input scene is not modified.

Meshes are given per object id in the object's own asset frame (origin at the bottom centre,
front +Z); the object's :class:`~hsm.scene.Transform` places them.
"""

from __future__ import annotations

import hashlib
import math
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np
import trimesh
from scipy.spatial import QhullError
from shapely.geometry import Polygon

from ..scene import Scene, SceneObject, Transform

PEN_TOL = 0.003
"""Penetration (m) below which two meshes count as touching, not colliding."""
SUPPORT_TOL = 0.01
"""A base point is supported when a surface lies within this distance (m) below it."""


@dataclass
class OptimizerConfig:
    max_iterations: int = 50
    rounds: int = 3
    """Passes over the still-colliding motifs of the level."""
    pen_tol: float = PEN_TOL
    support_tol: float = SUPPORT_TOL
    max_lift: float = 0.05
    """Largest vertical lift (m) tried first for small and wall units."""
    min_step: float = 0.005
    max_step: float = 0.30
    """Largest single horizontal move (m) before the step is doubled for a stuck motif."""


@dataclass
class MotifMove:
    motif_id: str
    object_ids: list[str]
    delta: tuple[float, float, float]
    """Translation applied (m, world)."""
    reason: str


@dataclass
class OptimizeReport:
    scene: Scene
    """The optimised copy of the input scene."""
    moved: list[MotifMove] = field(default_factory=list)
    unresolved: dict[str, str] = field(default_factory=dict)
    """Motif id -> what could not be fixed."""
    checked: list[str] = field(default_factory=list)
    """Motif ids of the level that were examined."""
    max_penetration_before: float = 0.0
    max_penetration_after: float = 0.0


@dataclass
class _Unit:
    id: str
    objects: list[SceneObject]
    level: str
    mesh: trimesh.Trimesh
    """Combined world mesh at the unit's original pose."""
    parts: list[tuple[np.ndarray, np.ndarray]] = field(default_factory=list)
    """Convex pieces ``(vertices (k, 3), unit face normals (m, 3))`` in world at the original pose."""
    offset: np.ndarray = field(default_factory=lambda: np.zeros(3))
    movable: bool = False

    def transform(self) -> np.ndarray:
        m = np.eye(4)
        m[:3, 3] = self.offset
        return m

    def bounds(self) -> np.ndarray:
        return self.mesh.bounds + self.offset


def optimize_scene(scene: Scene, meshes_by_object_id: dict[str, trimesh.Trimesh], level: str,
                   config: OptimizerConfig | None = None) -> OptimizeReport:
    """Fix interpenetration and support of the motifs of ``level`` in ``scene`` (see module doc)."""
    cfg = config or OptimizerConfig()
    missing = [o.id for o in scene.objects if o.id not in meshes_by_object_id]
    if missing:
        raise ValueError(f"no mesh for objects {missing[:5]}{' ...' if len(missing) > 5 else ''}")
    units = _units(scene, meshes_by_object_id, level)
    report = OptimizeReport(scene=scene, checked=[u.id for u in units.values() if u.movable])
    if not report.checked:
        report.scene = scene.model_copy(deep=True)
        return report
    manager = _Manager()
    for u in units.values():
        manager.add_object(u.id, u.mesh, transform=u.transform())
    pairs = _penetrations(manager, units)
    report.max_penetration_before = max((d for (a, b), d in pairs.items() if _involves_movable(units, a, b)),
                                        default=0.0)
    room_poly = scene.room.polygon().buffer(1e-6)
    # smallest first: of two colliding motifs the smaller one moves, the larger stays put
    order = sorted((u.id for u in units.values() if u.movable), key=lambda i: (_area(units[i]), i))
    # rounds: a move can push a motif into a neighbour that was fine before, or free a stuck one
    for _ in range(cfg.rounds):
        todo = [uid for uid in order if _depth_of(units[uid], manager, units, cfg.pen_tol)[1]]
        if not todo:
            break
        for uid in todo:
            why = _resolve_collisions(units[uid], units, manager, room_poly, scene, cfg)
            if why:
                report.unresolved[uid] = why
            else:
                report.unresolved.pop(uid, None)
    # a unit that could not move itself may have been freed by a neighbour's later move
    for uid in [u for u in report.unresolved if not _depth_of(units[u], manager, units, cfg.pen_tol)[1]]:
        del report.unresolved[uid]
    _validate_support(units, manager, cfg, report)
    _validate_attachment(units, manager, scene, cfg, report)
    pairs = _penetrations(manager, units)
    report.max_penetration_after = max((d for (a, b), d in pairs.items() if _involves_movable(units, a, b)),
                                       default=0.0)
    for (a, b), d in sorted(pairs.items()):
        if d > cfg.pen_tol and _involves_movable(units, a, b):
            for uid in (a, b):
                if units[uid].movable and uid not in report.unresolved:
                    report.unresolved[uid] = f"still penetrates {b if uid == a else a} by {d * 100:.1f} cm"
    report.scene = _apply(scene, units, report)
    return report


# --- units -------------------------------------------------------------------------------

def _units(scene: Scene, meshes: dict[str, trimesh.Trimesh], level: str) -> dict[str, _Unit]:
    groups: dict[str, list[SceneObject]] = {}
    for o in scene.objects:
        groups.setdefault(o.motif_id or o.id, []).append(o)
    units = {}
    for uid, objs in groups.items():
        parts = [_bare(meshes[o.id]).apply_transform(o.transform.matrix()) for o in objs]
        mesh = trimesh.util.concatenate(parts) if len(parts) > 1 else parts[0]
        lvl = objs[0].level
        pieces = []
        for o in objs:
            m = o.transform.matrix()
            for v, n in convex_pieces(meshes[o.id]):
                pieces.append((v @ m[:3, :3].T + m[:3, 3], _unit_rows(n @ m[:3, :3].T)))
        units[uid] = _Unit(uid, objs, lvl, mesh, parts=pieces, movable=all(o.level == level for o in objs))
    return units


PIECES_CACHE_SIZE = 1024
"""Meshes whose convex pieces are remembered (by content, least recently used dropped first)."""
_PIECES: OrderedDict[bytes, list[tuple[np.ndarray, np.ndarray]]] = OrderedDict()


def _mesh_key(mesh: trimesh.Trimesh) -> bytes:
    """A digest of a mesh's vertices and faces: equal meshes (an asset placed many times) share one entry."""
    v, f = np.ascontiguousarray(mesh.vertices), np.ascontiguousarray(mesh.faces)
    h = hashlib.blake2b(digest_size=20)
    for arr in (v, f):
        h.update(f"{arr.dtype.str}{arr.shape}".encode())
        h.update(arr.tobytes())
    return h.digest()


def convex_pieces(mesh: trimesh.Trimesh) -> list[tuple[np.ndarray, np.ndarray]]:
    """Connected components of a mesh as convex hulls: ``(vertices, unique face normals)``.

    Cached by the mesh's content (:data:`PIECES_CACHE_SIZE` meshes at most, none kept alive); callers must not
    modify the arrays.
    """
    key = _mesh_key(mesh)
    hit = _PIECES.get(key)
    if hit is not None:
        _PIECES.move_to_end(key)
        return hit
    out = []
    for c in _components(mesh):
        piece = _hull_piece(c.vertices.view(np.ndarray))
        if piece is None:
            try:
                h = trimesh.convex.convex_hull(c.vertices)  # what ``c.convex_hull`` computes, without its cache
            except (QhullError, ValueError):  # degenerate (flat or collinear) piece: its bounding box stands in
                h = c.bounding_box
            piece = np.asarray(h.vertices, dtype=float), _axes(np.asarray(h.face_normals))
        out.append(piece)
    _PIECES[key] = out
    while len(_PIECES) > PIECES_CACHE_SIZE:
        _PIECES.popitem(last=False)
    return out


def _axes(normals: np.ndarray) -> np.ndarray:
    """Face normals as separating axes: rounded to 6 decimals, sign made canonical, unique (sorted)."""
    n = np.round(normals, 6)
    n = n * np.where((n[:, :1] < 0) | ((n[:, :1] == 0) & (n[:, 1:2] < 0)) |
                     ((n[:, :1] == 0) & (n[:, 1:2] == 0) & (n[:, 2:3] < 0)), -1.0, 1.0)
    return np.unique(n, axis=0)


def _hull_piece(points: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """The convex piece of ``points`` as ``trimesh.convex.convex_hull`` gives it, straight from qhull.

    The same qhull call, the same referenced vertices and the same per-face cross products as trimesh (the
    axes are sign-free, so face winding does not matter; the piece's users read its vertices as a set, through
    projections' minima and maxima), without building and repairing a ``Trimesh``. ``None`` where trimesh's own
    path may differ (qhull needs joggling or fails, a face has no area, too few vertices): the caller uses it.
    """
    from scipy.spatial import ConvexHull

    if len(points) < 4:
        return None
    try:
        hull = ConvexHull(points)
    except QhullError:
        return None
    vid = np.sort(hull.vertices)
    if len(vid) < 4:
        return None
    mask = np.zeros(len(hull.points), dtype=np.int64)
    mask[vid] = np.arange(len(vid))
    vertices = hull.points[vid].copy()
    normals, valid = trimesh.util.unitize(trimesh.triangles.cross(vertices[mask[hull.simplices]]), check_valid=True)
    if not np.all(valid):
        return None
    return np.asarray(vertices, dtype=float), _axes(normals)


def _components(mesh: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """The face-connected components of ``mesh`` with their vertices in the order ``mesh.split()`` gives them
    (geometry only: no colours, no metadata, no hole filling, which changes no vertex); ``[mesh]`` for none."""
    if not len(mesh.faces):
        return [mesh]
    faces, verts = mesh.faces.view(np.ndarray), mesh.vertices.view(np.ndarray)
    comps = trimesh.graph.connected_components(edges=mesh.face_adjacency, nodes=np.arange(len(faces)), min_len=1)
    out = []
    for index in comps:
        current = faces[np.asanyarray(index)]
        if not len(current):
            continue
        unique, inverse = np.unique(current.reshape(-1), return_inverse=True)
        out.append(trimesh.Trimesh(vertices=verts[unique], faces=inverse.reshape(-1, 3), process=False))
    return out or [mesh]


def _bare(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """A copy of ``mesh``'s vertices and faces only: what collisions and rays read (``copy()`` would also deep-copy
    the colours and the per-face part names)."""
    return trimesh.Trimesh(vertices=np.array(mesh.vertices), faces=np.array(mesh.faces), process=False)


GEOMETRY_CACHE_SIZE = 512
"""fcl geometries (BVH or convex) remembered across calls by their mesh's content: a unit that has not moved
since the last level has the same world mesh, so the same geometry."""
_GEOMS: OrderedDict[bytes, object] = OrderedDict()


class _Manager(trimesh.collision.CollisionManager):
    """trimesh's collision manager with each mesh's fcl geometry (BVH or convex) built once, not per query.

    The optimiser removes, queries and re-adds a unit for every trial move; the unit's mesh never changes (only
    its transform does), so its geometry is the same each time and the answers are those of the plain manager.
    Equal meshes share a geometry across managers, never within one (the manager names contacts by geometry).
    """

    def __init__(self) -> None:
        super().__init__()
        self._geoms: dict[int, tuple[trimesh.Trimesh, object]] = {}
        self._handed: set[int] = set()

    def _get_fcl_obj(self, mesh: trimesh.Trimesh) -> object:
        hit = self._geoms.get(id(mesh))
        if hit is None or hit[0] is not mesh:
            key = _mesh_key(mesh)
            geom = _GEOMS.get(key)
            if geom is None or id(geom) in self._handed:
                geom = super()._get_fcl_obj(mesh)
                _GEOMS[key] = geom
                while len(_GEOMS) > GEOMETRY_CACHE_SIZE:
                    _GEOMS.popitem(last=False)
            else:
                _GEOMS.move_to_end(key)
            self._handed.add(id(geom))
            hit = (mesh, geom)  # the mesh is held, so its id stays its own
            self._geoms[id(mesh)] = hit
        return hit[1]


def _unit_rows(n: np.ndarray) -> np.ndarray:
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)


def _piece_pairs(pa: list[tuple[np.ndarray, np.ndarray]], oa: np.ndarray,
                 pb: list[tuple[np.ndarray, np.ndarray]], ob: np.ndarray, strict: bool) -> list[tuple[int, int]]:
    """Index pairs of pieces whose bounding boxes overlap (one broadcast test over all pairs)."""
    if not pa or not pb:
        return []
    la = np.array([v.min(0) for v, _ in pa]) + oa
    ha = np.array([v.max(0) for v, _ in pa]) + oa
    lb = np.array([v.min(0) for v, _ in pb]) + ob
    hb = np.array([v.max(0) for v, _ in pb]) + ob
    tol = -1e-9 if strict else 1e-9
    hit = ((la[:, None, :] < hb[None, :, :] + tol) & (lb[None, :, :] < ha[:, None, :] + tol)).all(-1)
    return list(zip(*np.nonzero(hit)))


def pieces_depth(pa: list[tuple[np.ndarray, np.ndarray]], oa: np.ndarray,
                 pb: list[tuple[np.ndarray, np.ndarray]], ob: np.ndarray) -> float:
    """Penetration depth (m) between two sets of convex pieces shifted by ``oa`` / ``ob``.

    Per piece pair: the smallest overlap of their projections over both pieces' face normals
    (separating-axis test; 0 when touching or apart). The result is the deepest pair.
    """
    best = 0.0
    for i, j in _piece_pairs(pa, oa, pb, ob, strict=False):
        (va, na), (vb, nb) = pa[i], pb[j]
        axes = np.concatenate([na, nb])
        a, b = (va + oa) @ axes.T, (vb + ob) @ axes.T
        d = float(np.minimum(a.max(0) - b.min(0), b.max(0) - a.min(0)).min())
        best = max(best, d)
    return best


def horizontal_mtd(pa: list[tuple[np.ndarray, np.ndarray]], oa: np.ndarray,
                   pb: list[tuple[np.ndarray, np.ndarray]], ob: np.ndarray,
                   only: np.ndarray | None = None) -> tuple[float, np.ndarray]:
    """Horizontal separation of ``a`` from ``b``: distance (m) and unit XZ direction to move ``a``.

    Over horizontal separating axes only (piece face normals in the XZ plane, plus world X and Z;
    or just the axis ``only``), for the deepest interpenetrating piece pair; ``(0, 0-vector)`` when
    nothing overlaps.
    """
    best, best_dir = 0.0, np.zeros(3)
    world = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    for i, j in _piece_pairs(pa, oa, pb, ob, strict=True):
        (va, na), (vb, nb) = pa[i], pb[j]
        va, vb = va + oa, vb + ob
        if only is not None:
            axes = only.reshape(1, 3)
        else:
            axes = np.concatenate([na, nb, world])
            axes = axes[np.abs(axes[:, 1]) < 0.5]
            axes[:, 1] = 0.0
            axes = _unit_rows(axes)
        a, b = va @ axes.T, vb @ axes.T
        neg = a.max(0) - b.min(0)     # move a along -axis by this much
        pos = b.max(0) - a.min(0)     # move a along +axis by this much
        k_n, k_p = int(np.argmin(neg)), int(np.argmin(pos))
        d, v = (neg[k_n], -axes[k_n]) if neg[k_n] <= pos[k_p] else (pos[k_p], axes[k_p])
        if d > best:
            best, best_dir = float(d), v
    return best, best_dir


def unit_depth(a: _Unit, b: _Unit) -> float:
    return pieces_depth(a.parts, a.offset, b.parts, b.offset)


def _area(u: _Unit) -> float:
    b = u.mesh.bounds
    return float((b[1][0] - b[0][0]) * (b[1][2] - b[0][2]))


def _involves_movable(units: dict[str, _Unit], a: str, b: str) -> bool:
    return units[a].movable or units[b].movable


def _penetrations(manager: trimesh.collision.CollisionManager, units: dict[str, _Unit]) -> dict[tuple[str, str], float]:
    """Penetration depth (m) per pair of unit ids that fcl finds in contact (sorted pair).

    fcl finds the pairs; the depth comes from :func:`unit_depth`, because fcl's mesh-mesh
    contact depth is unreliable for coplanar touching faces (it reports tens of cm for
    furniture placed flush against each other).
    """
    hit, names = manager.in_collision_internal(return_names=True)
    out: dict[tuple[str, str], float] = {}
    if not hit:
        return out
    for pair in names:
        a, b = sorted(pair)
        out[(a, b)] = unit_depth(units[a], units[b])
    return out


def _depth_of(u: _Unit, manager: trimesh.collision.CollisionManager,
              units: dict[str, _Unit], tol: float) -> tuple[float, list[str]]:
    """Deepest penetration of ``u`` with any other unit, and the ids it penetrates beyond ``tol``."""
    manager.remove_object(u.id)
    hit, names = manager.in_collision_single(u.mesh, transform=u.transform(), return_names=True)
    manager.add_object(u.id, u.mesh, transform=u.transform())
    if not hit:
        return 0.0, []
    per = {n: unit_depth(u, units[n]) for n in names if n in units and n != u.id}
    deep = max(per.values(), default=0.0)
    return deep, sorted(k for k, v in per.items() if v > tol)


# --- collisions --------------------------------------------------------------------------

def _plane_dirs(u: _Unit, away: np.ndarray) -> list[np.ndarray]:
    """Allowed horizontal move directions for a unit: away from the colliders, then sideways, then back."""
    if u.level == "wall":
        yaw = math.radians(u.objects[0].transform.yaw_deg)
        t = np.array([math.cos(yaw), 0.0, -math.sin(yaw)])   # along the wall
        s = 1.0 if float(away @ t) >= 0 else -1.0
        return [s * t, -s * t]
    a = np.array([away[0], 0.0, away[2]])
    n = np.linalg.norm(a)
    a = a / n if n > 1e-9 else np.array([1.0, 0.0, 0.0])
    perp = np.array([-a[2], 0.0, a[0]])
    return [a, perp, -perp, -a]


def _outside_area(u: _Unit, room_poly: Polygon) -> float:
    """Footprint area (m²) of a floor/ceiling unit outside the room (0 for other levels)."""
    if u.level not in ("floor", "ceiling"):
        return 0.0
    total = 0.0
    for o in u.objects:
        fp = Polygon(o.footprint() + u.offset[[0, 2]])
        if not room_poly.contains(fp):
            total += fp.difference(room_poly).area
    return total


def _resolve_collisions(u: _Unit, units: dict[str, _Unit], manager, room_poly: Polygon, scene: Scene,
                        cfg: OptimizerConfig) -> str | None:
    depth, others = _depth_of(u, manager, units, cfg.pen_tol)
    if depth <= cfg.pen_tol or not others:
        return None
    # 1. a small lift, where leaving the plane upwards keeps the unit valid
    if u.level in ("small", "wall"):
        lift = min(cfg.max_lift, depth + 0.002)
        u.offset = u.offset + np.array([0.0, lift, 0.0])
        manager.set_transform(u.id, u.transform())
        d2, o2 = _depth_of(u, manager, units, cfg.pen_tol)
        if u.bounds()[1][1] > scene.room.height + 1e-6:   # never up through the ceiling
            d2, o2 = depth, others
        elif d2 <= cfg.pen_tol or not o2:
            return None
        if d2 >= depth:
            u.offset = u.offset - np.array([0.0, lift, 0.0])
            manager.set_transform(u.id, u.transform())
        else:
            depth, others = d2, o2
    # 2. horizontal moves away from the colliders, step adapted to the depth; a move may not
    #    take the unit (further) out of the room or off its wall
    step_scale = 1.0
    cur = _progress(u, units, others, depth, cfg)
    for _ in range(cfg.max_iterations):
        centre = (u.bounds()[0] + u.bounds()[1]) / 2
        col = np.mean([(units[o].bounds()[0] + units[o].bounds()[1]) / 2 for o in others], axis=0)
        only = _wall_tangent(u) if u.level == "wall" else None
        hd, hdir = max((horizontal_mtd(u.parts, u.offset, units[o].parts, units[o].offset, only) for o in others),
                       key=lambda t: t[0])
        step = float(np.clip((max(hd, depth) + 0.002) * step_scale, cfg.min_step, cfg.max_step * step_scale))
        out_now = _outside_area(u, room_poly)
        best = None
        dirs = _plane_dirs(u, centre - col)
        if hd > 0:
            dirs = [hdir, *dirs]
        for d in dirs:
            saved = u.offset
            u.offset = saved + d * step
            manager.set_transform(u.id, u.transform())
            ok = _outside_area(u, room_poly) <= out_now + 1e-9 and _within_wall(u, scene)
            if ok:
                dd, oo = _depth_of(u, manager, units, cfg.pen_tol)
                prog = _progress(u, units, oo, dd, cfg)
            trial = u.offset
            u.offset = saved
            manager.set_transform(u.id, u.transform())
            if ok and (best is None or prog < best[0] - 1e-9):
                best = (prog, dd, oo, trial)
            if ok and prog == 0.0:
                break
        if best is None or best[0] >= cur - 1e-9:
            if step_scale >= 8.0:
                return ("boxed in: every allowed move leaves the room or its wall" if best is None else
                        f"still penetrates {', '.join(others)} by {depth * 100:.1f} cm (no move reduces it)")
            step_scale *= 2.0
            continue
        u.offset = best[3]
        manager.set_transform(u.id, u.transform())
        cur, depth, others = best[0], best[1], best[2]
        if cur == 0.0:
            return None
    return f"still penetrates {', '.join(others)} by {depth * 100:.1f} cm after {cfg.max_iterations} moves"


def _progress(u: _Unit, units: dict[str, _Unit], others: list[str], depth: float, cfg: OptimizerConfig) -> float:
    """0 when ``u`` is free; else how far (m) it still has to go: its horizontal separation distance
    summed over the colliders (plus the depth itself, so a purely vertical overlap still counts)."""
    if depth <= cfg.pen_tol or not others:
        return 0.0
    only = _wall_tangent(u) if u.level == "wall" else None
    return depth + sum(horizontal_mtd(u.parts, u.offset, units[o].parts, units[o].offset, only)[0] for o in others)


def _wall_tangent(u: _Unit) -> np.ndarray:
    yaw = math.radians(u.objects[0].transform.yaw_deg)
    return np.array([math.cos(yaw), 0.0, -math.sin(yaw)])


def _within_wall(u: _Unit, scene: Scene) -> bool:
    """Wall units stay on their wall span (u in [0, length]) and under the ceiling."""
    if u.level != "wall":
        return True
    b = u.bounds()
    if b[0][1] < -1e-6 or b[1][1] > scene.room.height + 1e-6:
        return False
    for o in u.objects:
        if o.support is None or not o.support.region_id.startswith("wall_"):
            continue
        w = scene.room.walls()[int(o.support.region_id.split("_")[1])]
        fp = o.footprint() + u.offset[[0, 2]]
        s = (fp - w.start) @ w.direction
        if s.min() < -1e-6 or s.max() > w.length + 1e-6:
            return False
    return True


# --- support -------------------------------------------------------------------------------

def _validate_support(units: dict[str, _Unit], manager, cfg: OptimizerConfig, report: OptimizeReport) -> None:
    movable = [u for u in units.values() if u.movable and u.level in ("floor", "small")]
    if not movable:
        return
    targets: dict[tuple, trimesh.Trimesh] = {}  # the meshes below a base, by who they are and where
    for u in sorted(movable, key=lambda v: v.id):
        b = u.bounds()
        base = b[0][1]
        if u.level == "floor" and base < -cfg.support_tol:
            u.offset = u.offset + np.array([0.0, -base, 0.0])
            manager.set_transform(u.id, u.transform())
            continue
        drop = _support_gap(u, units, cfg, targets)
        if drop is None:
            if u.id not in report.unresolved:
                report.unresolved[u.id] = "nothing below it to stand on"
            continue
        if drop > cfg.support_tol:
            u.offset = u.offset - np.array([0.0, drop, 0.0])
            manager.set_transform(u.id, u.transform())


def _validate_attachment(units: dict[str, _Unit], manager, scene: Scene, cfg: OptimizerConfig,
                         report: OptimizeReport) -> None:
    """Wall units keep their back on their wall, ceiling units their top at the ceiling (1 cm tolerance)."""
    for u in sorted((v for v in units.values() if v.movable and v.level in ("wall", "ceiling")), key=lambda v: v.id):
        if u.level == "ceiling":
            gap = scene.room.height - float(u.bounds()[1][1])
            if abs(gap) > cfg.support_tol:
                u.offset = u.offset + np.array([0.0, gap, 0.0])
                manager.set_transform(u.id, u.transform())
            continue
        o = u.objects[0]
        if o.support is None or not o.support.region_id.startswith("wall_"):
            report.unresolved.setdefault(u.id, "wall object without a wall support region")
            continue
        w = scene.room.walls()[int(o.support.region_id.split("_")[1])]
        fp = o.footprint() + u.offset[[0, 2]]
        gap = float(((fp - w.start) @ w.inward).min())     # back of the object to the wall plane
        if abs(gap) > cfg.support_tol:
            shift = -gap * w.inward
            u.offset = u.offset + np.array([shift[0], 0.0, shift[1]])
            manager.set_transform(u.id, u.transform())


def _support_gap(u: _Unit, units: dict[str, _Unit], cfg: OptimizerConfig,
                 targets: dict[tuple, trimesh.Trimesh] | None = None) -> float | None:
    """Smallest distance (m) from the unit's base sample points down to a surface (floor or another unit).

    ``targets`` keeps the combined mesh (and so its ray intersector) of each set of units under a base at their
    offsets: the small objects on one shelf all cast onto the same one."""
    b = u.bounds()
    (x0, y0, z0), (x1, _, z1) = b
    inset = 0.01
    xs = [(x0 + x1) / 2, x0 + inset, x1 - inset, x0 + inset, x1 - inset]
    zs = [(z0 + z1) / 2, z0 + inset, z0 + inset, z1 - inset, z1 - inset]
    lift = 0.005
    origins = np.array([[x, y0 + lift, z] for x, z in zip(xs, zs)])
    dirs = np.tile([0.0, -1.0, 0.0], (len(origins), 1))
    best = y0 if y0 >= -cfg.support_tol else None   # the floor plane y = 0
    # only what lies under the base can be hit by rays straight down from it
    others = []
    for v in units.values():
        vb = v.bounds()
        if v.id != u.id and vb[0][0] <= x1 and vb[1][0] >= x0 and vb[0][2] <= z1 and vb[1][2] >= z0 \
                and vb[0][1] <= y0 + lift:
            others.append(v)
    if others:
        key = tuple((v.id, v.offset.tobytes()) for v in others)
        target = None if targets is None else targets.get(key)
        if target is None:
            target = trimesh.util.concatenate([v.mesh.copy().apply_translation(v.offset) for v in others])
            if targets is not None:
                targets[key] = target
        locs, ray_idx, _ = target.ray.intersects_location(origins, dirs, multiple_hits=True)
        if len(locs):
            dist = origins[ray_idx, 1] - locs[:, 1] - lift
            dist = dist[dist >= -lift - 1e-9]
            if dist.size:
                d = float(max(dist.min(), 0.0))
                best = d if best is None else min(best, d)
    return best


# --- output --------------------------------------------------------------------------------

def _apply(scene: Scene, units: dict[str, _Unit], report: OptimizeReport) -> Scene:
    out = scene.model_copy(deep=True)
    by_id = {o.id: o for o in out.objects}
    moved_lines = list(out.report.moved)
    for uid in sorted(units):
        u = units[uid]
        if not u.movable or np.linalg.norm(u.offset) < 1e-9:
            continue
        delta = tuple(float(v) for v in u.offset)
        ids = [o.id for o in u.objects]
        for oid in ids:
            o = by_id[oid]
            p = o.transform.position
            o.transform = Transform(position=(p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]),
                                    yaw_deg=o.transform.yaw_deg, scale=o.transform.scale)
        reason = "collision" if abs(delta[0]) + abs(delta[2]) > 0 or delta[1] > 0 else "support"
        report.moved.append(MotifMove(uid, ids, delta, reason))
        moved_lines.append(f"{uid} ({', '.join(ids)}) moved by ({delta[0]:.3f}, {delta[1]:.3f}, {delta[2]:.3f}) m "
                           f"[{reason}]")
    out.report.moved = moved_lines
    warnings = list(out.report.warnings)
    for uid, why in sorted(report.unresolved.items()):
        warnings.append(f"spatial optimiser could not fix {uid}: {why}")
    out.report.warnings = warnings
    return out


def max_penetration(scene: Scene, meshes_by_object_id: dict[str, trimesh.Trimesh]) -> tuple[float, tuple[str, str] | None]:
    """Deepest interpenetration (m) between any two motifs of ``scene``, and that pair."""
    units = _units(scene, meshes_by_object_id, level="")
    manager = _Manager()
    for u in units.values():
        manager.add_object(u.id, u.mesh)
    pairs = _penetrations(manager, units)
    if not pairs:
        return 0.0, None
    pair = max(pairs, key=lambda k: (pairs[k], k))
    return pairs[pair], pair


def scene_meshes(scene: Scene, assets=None) -> dict[str, trimesh.Trimesh]:
    """Asset-frame meshes of every object of ``scene`` from the asset library (procedural by default)."""
    from ..assets import AssetLibrary

    lib = assets or AssetLibrary()
    return {o.id: lib.mesh_for(o.asset, o.dimensions) for o in scene.objects}


def optimize_levels(scene: Scene, assets=None, levels: tuple[str, ...] = ("floor", "wall", "ceiling", "small"),
                    config: OptimizerConfig | None = None) -> tuple[Scene, list[OptimizeReport]]:
    """Run :func:`optimize_scene` level after level (the pipeline's order) on a finished scene."""
    meshes = scene_meshes(scene, assets)
    reports = []
    for level in levels:
        rep = optimize_scene(scene, meshes, level, config)
        scene = rep.scene
        reports.append(rep)
    return scene, reports

"""Plausibility metrics after SceneEval (``shared/notes/sceneeval_format.md`` §3.1), per scene.

All in our Y-up frame (SceneEval's +Z up is our +Y). Definitions:

COL — collision
    Every object pair is tested with python-fcl (``trimesh.collision``) on the
    full world meshes; walls and floor are not tested. A pair that hits is
    re-tested after moving the second object 5 mm from the mean contact point
    towards its centroid; it collides only if it still hits, so touching
    surfaces pass. ``COL_ob`` = share of objects in a collision; a scene is in
    collision (``COL_sc``) when any object is. Empty scene: 0 objects, not in collision.
OOB — out of bounds
    ``max(5000 · OBB volume, 1000)`` points are sampled on each object's
    surface (OBB = the mesh's oriented bounding box, m³) and dropped straight down onto the
    floor; a point misses when its XZ lies outside the floor polygon (a 1 mm
    tolerance keeps objects flush with a wall inside). An object is OOB when
    fewer than 99 % of its points hit. Reported as the share of objects.
NAV — navigability
    A 256-px top-down image (see :mod:`.raster`): the floor polygon, eroded by
    a square kernel as wide as the robot (0.2 m); every object whose box centre
    is at most 2 m above the floor is drawn as its filled box plus a contour
    as thick as the robot. Score = largest 8-connected free area ÷ all free
    area; 0 when no free floor is left (an empty room scores 1).
ACC — accessibility
    The same image, floor and filled boxes without erosion or contour. For each
    functional side (:func:`.judges.functional_sides`) a strip 0.2 m deep and
    as wide as that face, 0.05 m off it, is rasterised; its score is the share
    of its pixels that are free floor. An object scores its best side; objects
    without functional sides score −1 and are left out of the mean. A scene
    with no scored object has ACC 1 (nothing is blocked) and says so in ``n``.
SUP — support
    Support type from :func:`.judges.support_type`. Gravity is −Y for ground and
    object, +Y for ceiling and the object's back (−front) for wall. The object
    is lifted 5 mm against gravity; ray origins are its vertices within 1 cm of
    its extreme gravity-side coordinate plus, on every face there whose normal
    is within ``|cos| > 0.9`` of gravity, ``max(32, 256/m² × largest such face
    area)`` samples (at most 1e5 in all). Rays go along gravity onto each other
    object separately, the floor (1 mm slab at the lowest object point), the walls
    (1 mm boxes on the wall lines, holes open) and a ceiling (the floor raised by
    the room height); a first hit on a target closer than 1 cm is a contact. Wall and ceiling objects need one contact; ground
    and object types need ≥ 4 contacts (≥ 3 distinct) whose convex hull contains
    the projection of the object's centroid. Reported as the share of objects.
DOOR — opening clearance (extra; SceneEval's Opening Clearance, not in HSM's table)
    A box in front of each door on the room side, as deep and as wide as the
    door; its occlusion is the share of its area covered by the footprints of
    objects whose bottom is below the door top. A door is blocked above 50 %.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import shapely
import trimesh
from scipy import ndimage
from shapely.geometry import Point, Polygon

from ..relations import side_vector_xz
from .geometry import EvalObject, EvalScene
from .judges import functional_sides, support_type
from .raster import floor_mask, raster_for

COL_MOVE = 0.005
OOB_DENSITY = 5000.0
OOB_MIN_POINTS = 1000
OOB_RATIO = 0.99
OOB_TOL = 0.001
ROBOT_WIDTH = 0.2
HEIGHT_THRESHOLD = 2.0
ACC_WIDTH = 0.2
ACC_OFFSET = 0.05
SUP_LIFT = 0.005
SUP_BAND = 0.01
SUP_CONTACT = 0.01
SUP_COS = 0.9
SUP_MIN_PER_FACE = 32
SUP_DENSITY = 256.0
SUP_MAX_SAMPLES = 100_000
ARCH_T = 0.001
SEED = 42
DOOR_BLOCKED = 0.5


@dataclass
class PlausibilityResult:
    n_objects: int
    collisions: dict[str, list[str]] = field(default_factory=dict)
    """Object id -> ids it collides with (only objects in collision)."""
    oob: dict[str, float] = field(default_factory=dict)
    """Object id -> in-bound ratio, for every object."""
    supported: dict[str, bool] = field(default_factory=dict)
    support_types: dict[str, str] = field(default_factory=dict)
    nav: float = 1.0
    nav_components: int = 0
    access: dict[str, float] = field(default_factory=dict)
    """Object id -> best-side accessibility in [0, 1], or −1 without functional sides."""
    door_occlusion: dict[str, float] = field(default_factory=dict)
    """Door id -> covered share of its clearance box, in [0, 1]."""

    @property
    def col_objects(self) -> float:
        return len(self.collisions) / self.n_objects if self.n_objects else 0.0

    @property
    def scene_in_collision(self) -> bool:
        return bool(self.collisions)

    @property
    def oob_objects(self) -> float:
        return sum(r < OOB_RATIO for r in self.oob.values()) / self.n_objects if self.n_objects else 0.0

    @property
    def sup(self) -> float:
        return sum(self.supported.values()) / self.n_objects if self.n_objects else 1.0

    @property
    def acc(self) -> float:
        scored = [v for v in self.access.values() if v >= 0]
        return float(np.mean(scored)) if scored else 1.0

    def summary(self) -> dict:
        return {"n_objects": self.n_objects, "COL_ob": self.col_objects, "COL_sc": self.scene_in_collision,
                "SUP": self.sup, "NAV": self.nav, "ACC": self.acc, "OOB": self.oob_objects,
                "n_acc_scored": sum(v >= 0 for v in self.access.values()),
                "doors_blocked": sorted(k for k, v in self.door_occlusion.items() if v > DOOR_BLOCKED)}

    def details(self) -> dict:
        return {"collisions": self.collisions, "in_bound_ratio": self.oob, "supported": self.supported,
                "support_type": self.support_types, "nav_components": self.nav_components,
                "accessibility": self.access, "door_occlusion": self.door_occlusion}


# --- COL ---------------------------------------------------------------------------

def collisions(es: EvalScene, move: float = COL_MOVE) -> dict[str, list[str]]:
    """Object id -> sorted ids of the objects it collides with (SceneEval's two-step test)."""
    objs = es.objects
    out: dict[str, set[str]] = {}
    bounds = np.array([o.mesh.bounds for o in objs]) if objs else np.zeros((0, 2, 3))
    for i, a in enumerate(objs):
        js = [j for j in range(i + 1, len(objs))
              if np.all(bounds[j, 0] <= bounds[i, 1] + 1e-9) and np.all(bounds[i, 0] <= bounds[j, 1] + 1e-9)]
        if not js:
            continue
        cm = trimesh.collision.CollisionManager()
        cm.add_object(a.id, a.mesh)
        for j in js:
            b = objs[j]
            hit, contacts = cm.in_collision_single(b.mesh, return_data=True)
            if not hit:
                continue
            pts = np.asarray([c.point for c in contacts], dtype=float).reshape(-1, 3)
            d = b.mesh.centroid - pts.mean(axis=0) if len(pts) else np.zeros(3)
            n = float(np.linalg.norm(d))
            d = d / n if n > 1e-12 else np.array([0.0, 1.0, 0.0])
            t = np.eye(4)
            t[:3, 3] = d * move
            if cm.in_collision_single(b.mesh, transform=t):
                out.setdefault(a.id, set()).add(b.id)
                out.setdefault(b.id, set()).add(a.id)
    return {k: sorted(v) for k, v in sorted(out.items())}


# --- OOB ---------------------------------------------------------------------------

def in_bound_ratios(es: EvalScene, seed: int = SEED) -> dict[str, float]:
    floor = es.floor_polygon.buffer(OOB_TOL, join_style="mitre")
    out = {}
    for k, o in enumerate(es.objects):
        n = int(max(OOB_DENSITY * float(o.mesh.bounding_box_oriented.volume), OOB_MIN_POINTS))
        pts, _ = trimesh.sample.sample_surface(o.mesh, n, seed=seed + k)
        inside = shapely.intersects_xy(floor, pts[:, 0], pts[:, 2])
        out[o.id] = float(np.mean(inside)) if len(pts) else 1.0
    return out


# --- NAV and ACC ------------------------------------------------------------------------

def _low_objects(es: EvalScene) -> list[EvalObject]:
    return [o for o in es.objects if o.center[1] - es.floor_y <= HEIGHT_THRESHOLD]


def navigability(es: EvalScene, robot_width: float = ROBOT_WIDTH) -> tuple[float, int]:
    """(largest free component ÷ all free floor, number of free components)."""
    r = raster_for(es.floor_polygon)
    k = max(r.px(robot_width), 1)
    floor = ndimage.binary_erosion(floor_mask(r, es.floor_polygon), structure=np.ones((k, k), dtype=bool),
                                   border_value=1)
    blocked = np.zeros_like(floor)
    for o in _low_objects(es):
        poly = r.box_px(o.center[[0, 2]], (o.extents[0], o.extents[2]), o.yaw_deg)
        blocked |= r.fill(poly, buffer_px=k / 2 + 0.5)  # ~ cv2.drawContours(thickness=k), checked
    free = floor & ~blocked
    labels, n = ndimage.label(free, structure=np.ones((3, 3), dtype=int))
    if n == 0:
        return 0.0, 0
    sizes = np.bincount(labels.ravel())[1:]
    return float(sizes.max() / free.sum()), int(n)


def side_strip(o: EvalObject, side: str, width: float = ACC_WIDTH, offset: float = ACC_OFFSET):
    """(world XZ centre, (size along local x, size along local z)) of one side's access strip (sides as
    :mod:`hsm.relations.sides` names them: left is the object's local -X, as seen facing its front)."""
    dx, dz = side_vector_xz(side)
    (x0, _, z0), (x1, _, z1) = o.local_bounds
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    if dz:
        dist, size = (z1 - z0) / 2, (x1 - x0, width)
    else:
        dist, size = (x1 - x0) / 2, (width, z1 - z0)
    reach = dist + width / 2 + offset
    local = np.array([cx + dx * reach, 0.0, cz + dz * reach, 1.0])
    world = (o.rotation @ local)[:3]
    return np.array([world[0], world[2]]), size


def accessibility(es: EvalScene) -> dict[str, float]:
    r = raster_for(es.floor_polygon)
    free = floor_mask(r, es.floor_polygon)
    for o in _low_objects(es):
        free &= ~r.fill(r.box_px(o.center[[0, 2]], (o.extents[0], o.extents[2]), o.yaw_deg))
    out = {}
    for o in es.objects:
        sides = functional_sides(o.category, o.obj.level)
        if not sides:
            out[o.id] = -1.0
            continue
        best = 0.0
        for side in sides:
            c, size = side_strip(o, side)
            poly = r.box_px(c, size, o.yaw_deg)
            total = r.count_unclipped(poly)
            if total == 0:
                continue
            best = max(best, float((free & r.fill(poly)).sum() / total))
        out[o.id] = best
    return out


# --- SUP ------------------------------------------------------------------------------

def _gravity(o: EvalObject, kind: str) -> np.ndarray:
    if kind == "ceiling":
        return np.array([0.0, 1.0, 0.0])
    if kind == "wall":
        f = o.front()
        return -np.array([f[0], 0.0, f[1]])
    return np.array([0.0, -1.0, 0.0])


def _ray_origins(mesh: trimesh.Trimesh, g: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Vertices within 1 cm of the extreme gravity-side coordinate, plus samples on the faces there."""
    proj = mesh.vertices @ g
    near = proj >= proj.max() - SUP_BAND
    faces = np.nonzero(np.all(near[mesh.faces], axis=1) & (np.abs(mesh.face_normals @ g) > SUP_COS))[0]
    samples = [mesh.vertices[near]]
    if len(faces):
        per_face = max(SUP_MIN_PER_FACE, int(mesh.area_faces[faces].max() * SUP_DENSITY))
        per_face = max(1, min(per_face, SUP_MAX_SAMPLES // len(faces)))
        tri = np.repeat(mesh.triangles[faces], per_face, axis=0)
        u, v = rng.random((2, len(tri)))
        flip = u + v > 1
        u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
        samples.append(tri[:, 0] + u[:, None] * (tri[:, 1] - tri[:, 0]) + v[:, None] * (tri[:, 2] - tri[:, 0]))
    return np.concatenate(samples, axis=0)


def _slab(poly: Polygon, center_y: float) -> trimesh.Trimesh:
    """The floor polygon as a slab ``ARCH_T`` thick centred on ``center_y`` (SceneEval's floor/ceiling)."""
    slab = trimesh.creation.extrude_polygon(poly, ARCH_T)
    # extrude works in XY along +Z; (a, b, c) -> (a, c + y0, b) puts it in XZ at height y0
    slab.apply_transform(np.array([[1, 0, 0, 0], [0, 0, 1, center_y - ARCH_T / 2], [0, 1, 0, 0], [0, 0, 0, 1.0]]))
    slab.invert()
    return slab


def _wall_boxes(es: EvalScene) -> list[trimesh.Trimesh]:
    """Walls as SceneEval builds them: boxes ``ARCH_T`` thick centred on the wall line, holes left open."""
    room = es.room
    out = []
    for w in es.walls:
        cuts = sorted((o.position - o.width / 2, o.position + o.width / 2, o.sill, o.sill + o.height)
                      for o in room.openings() if o.wall == w.index)
        pieces, u = [], 0.0
        for u0, u1, v0, v1 in cuts:
            if u0 > u:
                pieces.append((u, u0, 0.0, room.height))
            pieces += [(u0, u1, 0.0, v0), (u0, u1, v1, room.height)]
            u = max(u, u1)
        if u < w.length:
            pieces.append((u, w.length, 0.0, room.height))
        yaw = np.arctan2(-w.direction[1], w.direction[0])
        for u0, u1, v0, v1 in pieces:
            if u1 - u0 <= 1e-6 or v1 - v0 <= 1e-6:
                continue
            m = trimesh.creation.box(extents=(u1 - u0, v1 - v0, ARCH_T))
            m.apply_transform(trimesh.transformations.rotation_matrix(yaw, [0, 1, 0]))
            c = w.point_at((u0 + u1) / 2)
            m.apply_translation([c[0], es.floor_y + (v0 + v1) / 2, c[1]])
            out.append(m)
    return out


def _architecture(es: EvalScene) -> list[trimesh.Trimesh]:
    """Floor at the lowest object point, a ceiling one room height above it, and the walls."""
    return [_slab(es.floor_polygon, es.floor_y), _slab(es.floor_polygon, es.floor_y + es.room.height),
            *_wall_boxes(es)]


def support(es: EvalScene, seed: int = SEED) -> tuple[dict[str, bool], dict[str, str]]:
    rng = np.random.default_rng(seed)
    arch = _architecture(es)
    bounds = np.array([o.mesh.bounds for o in es.objects]) if es.objects else np.zeros((0, 2, 3))
    reach = SUP_LIFT + SUP_CONTACT + 0.005
    supported, types = {}, {}
    for i, o in enumerate(es.objects):
        kind = support_type(o.category, o.obj.level)
        types[o.id] = kind
        g = _gravity(o, kind)
        origins = _ray_origins(o.mesh, g, rng) - g * SUP_LIFT
        # only meshes whose box comes within reach of this object's box can hold a contact
        lo, hi = bounds[i, 0] - reach, bounds[i, 1] + reach
        near = [es.objects[j].mesh for j in range(len(es.objects))
                if j != i and np.all(bounds[j, 0] <= hi) and np.all(lo <= bounds[j, 1])]
        contact = np.concatenate([_contacts(t, origins, g) for t in near + arch], axis=0)
        if kind in ("wall", "ceiling"):
            supported[o.id] = len(contact) > 0
        else:
            supported[o.id] = _stable(contact, o.mesh.centroid, g)
    return supported, types


def _contacts(target: trimesh.Trimesh, origins: np.ndarray, g: np.ndarray) -> np.ndarray:
    """First hits on ``target`` along ``g`` closer than :data:`SUP_CONTACT` to their origin."""
    dirs = np.tile(g, (len(origins), 1))
    locs, ray, _ = target.ray.intersects_location(origins, dirs, multiple_hits=False)
    if not len(ray):
        return np.zeros((0, 3))
    return locs[np.linalg.norm(locs - origins[ray], axis=1) < SUP_CONTACT]


def _stable(contacts: np.ndarray, centroid: np.ndarray, g: np.ndarray) -> bool:
    if len(contacts) < 4:
        return False
    if len(np.unique(contacts, axis=0)) < 3:
        return False
    # project onto the plane orthogonal to gravity (g is -Y here: keep X and Z)
    p2 = np.unique(np.round(contacts[:, [0, 2]], 9), axis=0)
    hull = shapely.multipoints(p2).convex_hull
    return bool(hull.buffer(1e-6).covers(Point(centroid[0], centroid[2])))


def door_occlusion(es: EvalScene) -> dict[str, float]:
    """Door id -> share of its clearance box (door width × door width, room side) covered by objects."""
    from shapely.ops import unary_union

    room = es.room
    out = {}
    for k, door in enumerate(room.doors):
        w = room.walls()[door.wall]
        a, b = room.opening_segment(door)
        n = w.inward * door.width
        clear = Polygon([tuple(a), tuple(b), tuple(b + n), tuple(a + n)])
        blockers = [o.footprint for o in es.objects if o.bottom < es.floor_y + door.sill + door.height]
        covered = unary_union(blockers).intersection(clear).area if blockers else 0.0
        out[door.id or f"door_{k}"] = float(covered / clear.area) if clear.area > 0 else 0.0
    return out


def evaluate_plausibility(es: EvalScene, seed: int = SEED) -> PlausibilityResult:
    res = PlausibilityResult(n_objects=len(es.objects))
    res.collisions = collisions(es)
    res.oob = in_bound_ratios(es, seed)
    res.supported, res.support_types = support(es, seed)
    res.nav, res.nav_components = navigability(es)
    res.access = accessibility(es)
    res.door_occlusion = door_occlusion(es)
    return res


__all__ = ["PlausibilityResult", "evaluate_plausibility", "collisions", "in_bound_ratios", "navigability",
           "accessibility", "support", "side_strip", "door_occlusion"]

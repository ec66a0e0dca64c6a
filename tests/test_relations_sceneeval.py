"""``hsm eval`` agrees with SceneEval's definitions: same input, same verdict.

SceneEval's predicates are restated here independently, the way its code states them: in its own
Z-up frame (front −Y, left −X), on each object's default-pose oriented box with random points
sampled inside it (5000 per m³, at least 64, seed 42), on trimesh box meshes for distances and rays.
Objects get there through the exporter's transform ``T(x, −z, y) · Rz(yaw) · Rx(+90°)``. Each
hand-built box scene below has a known answer; hsm's verdict (:mod:`hsm.evaluate.predicates`,
exact shares on boxes in the Y-up frame) and the restated SceneEval verdict must both give it.
The same is done for COL, SUP and OOB on the SceneEval export of box scenes.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
import trimesh

from hsm.evaluate import build_eval_scene, evaluate_plausibility
from hsm.evaluate import predicates as P
from hsm.evaluate.fixtures import box_object, box_room, box_scene
from hsm.room import Opening

RNG = np.random.default_rng(42)
SIDE = {"left": (0, -1), "right": (0, 1), "front": (1, -1), "back": (1, 1), "top": (2, 1), "bottom": (2, -1)}


# --- SceneEval's predicates, restated in its frame ------------------------------------------------------------

class SEBox:
    """A default-pose oriented box in SceneEval's Z-up frame."""

    def __init__(self, centroid, half, axes):
        self.c, self.h, self.r = np.asarray(centroid, float), np.asarray(half, float), np.asarray(axes, float)
        n = max(int(np.prod(2 * self.h) * 5000), 64)
        self.points = self.c + (RNG.uniform(-1, 1, (n, 3)) * self.h) @ self.r.T

    @classmethod
    def of(cls, o):
        """From an hsm object: through the exporter's transform (asset box: bottom centre at the origin)."""
        x, y, z = o.transform.position
        w, h, d = o.dimensions
        t = math.radians(o.transform.yaw_deg)
        rz = np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1.0]])
        return cls((x, -z, y + h / 2), (w / 2, d / 2, h / 2), rz)

    def local(self, pts):
        return (np.asarray(pts) - self.c) @ self.r

    def mesh(self):
        m = trimesh.creation.box(extents=2 * self.h)
        tf = np.eye(4)
        tf[:3, :3], tf[:3, 3] = self.r, self.c
        m.apply_transform(tf)
        return m

    @property
    def volume(self):
        return float(np.prod(2 * self.h))

    def at_side(self, pts, side, no_contain, margin):
        p = self.local(pts)
        axis, sign = SIDE[side]
        ref = self.h[axis] if no_contain else 0.0
        ok = p[:, axis] >= ref - 1e-6 if sign > 0 else p[:, axis] <= -ref + 1e-6
        for other in {0, 1, 2} - {axis}:
            ok &= np.abs(p[:, other]) <= self.h[other] * (1 + margin)
        return ok

    def contains(self, pts):
        return np.all(np.abs(self.local(pts)) <= self.h + 1e-6, axis=1)


def se_side_of(t, r, side):
    return r.at_side(t.points, side, True, 0.25).mean() > 0.5


def se_on_top(t, r):
    return r.at_side(t.points, "top", True, 1e-9).mean() > 0.5


def se_inside(t, r):
    return r.contains(t.points).mean() > 0.5


def _range_score(d, lo, hi, sigma):
    if lo < d < hi:
        return 1.0
    gap = min(abs(d - lo), abs(d - hi))
    return math.exp(-gap ** 2 / (2 * sigma ** 2))


def se_distance(t, r, lo, hi, sigma=0.25):
    small, other = (t, r) if t.volume < r.volume else (r, t)
    _, dist, _ = other.mesh().nearest.on_surface(small.points)
    return _range_score(float(np.min(dist)), lo, hi, sigma) > 0.5


def se_face_to(t, r):
    front = t.r @ np.array([0.0, -1.0, 0.0])
    hits, _, _ = r.mesh().ray.intersects_location(t.points, np.tile(front, (len(t.points), 1)), multiple_hits=False)
    if len(hits) == 0:
        return False
    d = hits.mean(axis=0) - t.c
    f2, d2 = front[:2] / np.linalg.norm(front[:2]), d[:2] / np.linalg.norm(d[:2])
    dev = math.degrees(math.acos(float(np.clip(f2 @ d2, -1, 1))))
    return 1 - dev / 30.0 > 0.5


def se_middle_of(t, r):
    return math.exp(-float(np.sum((t.c[:2] - r.c[:2]) ** 2)) / (2 * 0.25 ** 2)) > 0.5


def se_surround(ring, centre):
    n = len(ring)
    if n < 3:
        return False
    d = np.array([b.c for b in ring]) - centre.c
    dist = np.linalg.norm(d, axis=1)
    u = d / dist[:, None]
    ideal_d, ideal_a, total = np.median(dist), 2 * math.pi / n, 0.0
    for i in range(n):
        angles = []
        for j in range(n):
            if i != j:
                a = math.acos(float(np.clip(u[i] @ u[j], -1, 1)))
                angles.append(-a if np.cross(u[i], u[j])[2] < 0 else a)
        pos, neg = [a for a in angles if a > 0], [a for a in angles if a < 0]
        ang = min(pos) if pos else max(neg)
        rd, ra = min(abs(dist[i] - ideal_d) / ideal_d, 1), min(abs(ang - ideal_a) / ideal_a, 1)
        total += (0.5 * (1 - rd) ** 2 + 0.5 * (1 - ra) ** 2) / n
    return total > 0.5


# --- object-object fixtures ------------------------------------------------------------------------------------

def _pair_scene(yaw):
    """A bed (1.6 x 2.0 m) turned by ``yaw`` at (3, 3), and objects placed in its own frame."""
    t = math.radians(yaw)
    rot = np.array([[math.cos(t), math.sin(t)], [-math.sin(t), math.cos(t)]])  # our yaw: local (x, z) -> world

    def at(oid, cat, u, v, dims, y=0.0, turn=0.0):
        x, z = rot @ np.array([u, v]) + 3.0
        return box_object(oid, cat, (float(x), y, float(z)), dims, yaw=yaw + turn)

    objs = [box_object("bed", "bed", (3.0, 0, 3.0), (1.6, 0.6, 2.0), yaw=yaw),
            at("left", "nightstand", -1.15, -0.7, (0.5, 0.55, 0.45)),      # beyond the bed's local -X face
            at("right", "nightstand", 1.15, -0.7, (0.5, 0.55, 0.45)),
            at("front", "bench", 0.0, 1.4, (1.2, 0.45, 0.4)),
            at("back", "plant", 0.0, -1.35, (0.4, 0.5, 0.4)),
            at("top", "pillow", 0.3, -0.6, (0.5, 0.15, 0.35), y=0.6),
            at("far", "chair", 0.0, 6.5, (0.5, 0.9, 0.5), turn=180.0),         # 5.2 m ahead, facing the bed
            at("mid", "rug", 0.1, 0.05, (1.2, 0.01, 0.8))]
    return build_eval_scene(box_scene(objs, room=box_room(12.0, 12.0)))


PAIRS = [  # (subject, predicate, known answer)
    ("left", "left_of", True), ("left", "right_of", False), ("right", "right_of", True), ("right", "left_of", False),
    ("front", "in_front_of", True), ("front", "behind", False), ("back", "behind", True),
    ("back", "in_front_of", False),
    ("top", "on_top", True), ("left", "on_top", False), ("top", "above", True), ("front", "above", False),
    ("left", "next_to", True), ("front", "next_to", True), ("far", "next_to", False), ("far", "far", True),
    ("left", "far", False), ("far", "face_to", True), ("front", "face_to", False), ("mid", "middle_of", True),
    ("left", "middle_of", False), ("mid", "inside_of", True), ("top", "inside_of", False),
    ("left", "inside_of", False),
]


@pytest.mark.parametrize("yaw", [0.0, 90.0, 180.0, -90.0, 37.0])
def test_object_relations_agree(yaw):
    es = _pair_scene(yaw)
    o = {x.id: x for x in es.objects}
    se = {x.id: SEBox.of(x.obj) for x in es.objects}
    ref = se["bed"]
    restated = {
        "left_of": lambda t: se_side_of(t, ref, "left"), "right_of": lambda t: se_side_of(t, ref, "right"),
        "in_front_of": lambda t: se_side_of(t, ref, "front"), "behind": lambda t: se_side_of(t, ref, "back"),
        "above": lambda t: se_side_of(t, ref, "top"), "on_top": lambda t: se_on_top(t, ref),
        "inside_of": lambda t: se_inside(t, ref), "next_to": lambda t: se_distance(t, ref, 0.0, 0.5),
        "far": lambda t: se_distance(t, ref, 4.0, math.inf), "face_to": lambda t: se_face_to(t, ref),
        "middle_of": lambda t: se_middle_of(t, ref),
    }
    for subject, pred, known in PAIRS:
        ours = P.holds(pred, o[subject], o["bed"])
        theirs = restated[pred](se[subject])
        assert ours == theirs == known, (yaw, subject, pred, ours, theirs)


@pytest.mark.parametrize("gap, expected", [(0.3, {"next_to", "near"}), (1.0, {"near"}), (2.5, {"across_from"}),
                                           (6.0, {"far"})])
def test_distance_bands_agree(gap, expected):
    a = box_object("a", "box", (1.0, 0, 1.0), (1.0, 0.8, 1.0))
    b = box_object("b", "box", (2.0 + gap, 0, 1.0), (1.0, 0.8, 1.0))
    es = build_eval_scene(box_scene([a, b], room=box_room(12.0, 4.0)))
    sa, sb = SEBox.of(a), SEBox.of(b)
    ranges = {"next_to": (0.0, 0.5), "near": (0.5, 1.5), "across_from": (1.5, 4.0), "far": (4.0, math.inf)}
    for name, (lo, hi) in ranges.items():
        assert P.holds(name, es.objects[1], es.objects[0]) == se_distance(sb, sa, lo, hi) == (name in expected)


def test_surround_agrees():
    table = box_object("t", "dining_table", (3.0, 0, 3.0), (1.0, 0.75, 1.0))
    ring = [box_object(f"c{k}", "chair", (3.0 + 0.8 * math.cos(a), 0, 3.0 + 0.8 * math.sin(a)), (0.45, 0.9, 0.45))
            for k, a in enumerate(np.linspace(0, 2 * math.pi, 4, endpoint=False))]
    row = [box_object(f"r{k}", "chair", (2.2 + 0.55 * k, 0, 3.8), (0.45, 0.9, 0.45)) for k in range(4)]
    for chairs, known in ((ring, True), (row, False)):
        es = build_eval_scene(box_scene([table, *chairs], room=box_room(6.0, 6.0)))
        subjects = [x for x in es.objects if x.id != "t"]
        ours = P.surround_count(subjects, [es.objects[0]]) == 4
        assert ours == se_surround([SEBox.of(c) for c in chairs], SEBox.of(table)) == known


# --- object-room fixtures --------------------------------------------------------------------------------------

def _walls_se(room):
    """Each wall as SceneEval builds it: a 1 mm box on the wall line, its front (-y) facing into the room."""
    out = []
    for w in room.walls():
        a, b = np.asarray(w.start), np.asarray(w.end)
        m, n = (a + b) / 2, np.asarray(w.inward)
        # our (x, z) -> SceneEval (x, -z); the box's -y axis must point along the inward normal
        ny = np.array([n[0], -n[1], 0.0])
        ex = np.array([ny[1], -ny[0], 0.0])
        axes = np.stack([ex, -ny, [0, 0, 1.0]], axis=1)
        out.append(SEBox((m[0], -m[1], room.height / 2), (np.linalg.norm(b - a) / 2, 0.0005, room.height / 2), axes))
    return out


def se_wall_relation(obj, walls, lo, hi, sigma):
    best = 0.0
    for w in walls:
        at = w.at_side(obj.points, "front", True, 1e-9).mean()
        _, dist, _ = w.mesh().nearest.on_surface(obj.points)
        best = max(best, at * _range_score(float(dist.min()), lo, hi, sigma))
    return best > 0.5


def se_ceiling(obj, room):
    slab = trimesh.creation.extrude_polygon(shapely.Polygon([(x, -z) for x, z in room.vertices]), 0.001)
    slab.apply_translation([0, 0, room.height - 0.0005])
    _, dist, _ = slab.nearest.on_surface(obj.points)
    return _range_score(float(dist.min()), 0.0, 0.01, 0.03) > 0.5


def test_room_relations_agree():
    room = box_room(5.0, 4.0, 2.7, windows=[Opening(id="w", kind="window", wall=2, position=2.0, width=1.0,
                                                    height=1.0, sill=0.9)])
    objs = [box_object("sofa", "sofa", (2.5, 0, 0.5), (2.0, 0.8, 0.9)),                       # against wall z = 0
            box_object("table", "table", (2.5, 0, 2.0), (1.0, 0.75, 0.6)),
            box_object("mirror", "mirror", (0.015, 1.2, 2.0), (0.6, 0.9, 0.03), yaw=90.0, level="wall"),
            box_object("frame", "painting", (0.06, 1.2, 3.0), (0.6, 0.4, 0.03), yaw=90.0, level="wall"),
            box_object("lamp", "pendant_light", (2.5, 2.199, 2.0), (0.4, 0.5, 0.4), level="ceiling"),
            box_object("low", "pendant_light", (1.0, 1.9, 2.0), (0.4, 0.5, 0.4), level="ceiling"),
            box_object("desk", "desk", (4.6, 0, 2.0), (1.2, 0.75, 0.6), yaw=-90.0)]
    es = build_eval_scene(box_scene(objs, room=room))
    o = {x.id: x for x in es.objects}
    se = {x.id: SEBox.of(x.obj) for x in es.objects}
    walls = _walls_se(room)
    cases = [("sofa", "against_wall", True), ("table", "against_wall", False), ("desk", "against_wall", True),
             ("mirror", "on_wall", True), ("frame", "on_wall", False), ("table", "on_wall", False),
             ("lamp", "hang_from_ceiling", True), ("low", "hang_from_ceiling", False)]
    for oid, rel, known in cases:
        ours = P.room_holds(rel, o[oid], es)
        theirs = (se_wall_relation(se[oid], walls, 0.0, 0.3, 0.1) if rel == "against_wall" else
                  se_wall_relation(se[oid], walls, 0.0, 0.01, 0.01) if rel == "on_wall" else se_ceiling(se[oid], room))
        assert ours == theirs == known, (oid, rel, ours, theirs)


# --- COL, SUP and OOB on the SceneEval export -----------------------------------------------------------------

def _se_meshes(scene, tmp_path):
    from hsm.export.sceneeval import read_sceneeval_objects, write_sceneeval

    write_sceneeval(scene, tmp_path)
    return list(read_sceneeval_objects(tmp_path).values())


def se_collisions(meshes):
    hit = set()
    for i, a in enumerate(meshes):
        cm = trimesh.collision.CollisionManager()
        cm.add_object("a", a)
        for j in range(i + 1, len(meshes)):
            touching, data = cm.in_collision_single(meshes[j], return_data=True)
            if touching:
                v = meshes[j].centroid - np.array([c.point for c in data]).mean(axis=0)
                tf = np.eye(4)
                tf[:3, 3] = v / max(np.linalg.norm(v), 1e-12) * 0.005
                if cm.in_collision_single(meshes[j], transform=tf):
                    hit |= {i, j}
    return hit


def se_out_of_bounds(meshes, room):
    floor_z = min(m.bounds[0][2] for m in meshes)
    slab = trimesh.creation.extrude_polygon(shapely.Polygon([(x, -z) for x, z in room.vertices]), 0.001)
    slab.apply_translation([0, 0, floor_z - 0.0005])
    out = set()
    for k, m in enumerate(meshes):
        n = int(max(m.bounding_box_oriented.volume * 5000, 1000))
        pts, _ = trimesh.sample.sample_surface(m, n, seed=k)
        hits, _, _ = slab.ray.intersects_location(pts, np.tile([0, 0, -1.0], (n, 1)), multiple_hits=False)
        if len(hits) / n < 0.99:
            out.add(k)
    return out


def se_supported(meshes, room, k, kind, yaw=0.0):
    """SceneEval's support test for a ground/object (gravity -Z) or wall (gravity: minus its front) object."""
    m = meshes[k]
    floor_z = min(x.bounds[0][2] for x in meshes)
    slab = trimesh.creation.extrude_polygon(shapely.Polygon([(x, -z) for x, z in room.vertices]), 0.001)
    slab.apply_translation([0, 0, floor_z - 0.001])
    targets = [x for j, x in enumerate(meshes) if j != k] + [slab]
    if kind == "wall":
        targets += [w.mesh() for w in _walls_se(room)]
        t = math.radians(yaw)  # the front, Rz(yaw) (0, -1, 0), turned around
        g = -np.array([math.sin(t), -math.cos(t), 0.0])
    else:
        g = np.array([0, 0, -1.0])
    proj = m.vertices @ g
    origins = [m.vertices[proj >= proj.max() - 0.01]]
    for f in np.nonzero(m.face_normals @ g > 0.9)[0]:  # and samples on the faces turned to gravity
        n = max(32, int(256 * m.area_faces[f]))
        a, b = RNG.uniform(size=(2, n))
        flip = a + b > 1
        a[flip], b[flip] = 1 - a[flip], 1 - b[flip]
        v0, v1, v2 = m.vertices[m.faces[f]]
        origins.append(v0 + a[:, None] * (v1 - v0) + b[:, None] * (v2 - v0))
    origins = np.concatenate(origins) - g * 0.005
    scene = trimesh.util.concatenate(targets)
    locs, idx, _ = scene.ray.intersects_location(origins, np.tile(g, (len(origins), 1)), multiple_hits=False)
    near = np.linalg.norm(locs - origins[idx], axis=1) < 0.01
    contacts = locs[near]
    if kind == "wall":
        return len(contacts) > 0
    if len(np.unique(np.round(contacts, 6), axis=0)) < 3 or len(contacts) < 4:
        return False
    hull = shapely.MultiPoint([tuple(p[:2]) for p in contacts]).convex_hull
    return bool(hull.buffer(1e-6).covers(shapely.Point(*m.centroid[:2])))


def test_col_sup_oob_agree_on_the_export(tmp_path):
    room = box_room(4.0, 4.0, 2.7)
    objs = [box_object("a", "box", (1.0, 0, 1.0), (1, 1, 1)), box_object("b", "box", (1.5, 0, 1.0), (1, 1, 1)),
            box_object("c", "box", (3.0, 0, 1.0), (0.5, 0.5, 0.5)),
            box_object("d", "box", (3.5, 0, 1.0), (0.5, 0.5, 0.5)),
            box_object("table", "table", (2.0, 0, 3.0), (1.0, 0.7, 1.0)),
            box_object("cup", "cup", (2.0, 0.7, 3.0), (0.1, 0.1, 0.1), level="small"),
            box_object("over", "box", (2.7, 0.7, 2.8), (0.6, 0.1, 0.2), level="small"),
            box_object("float", "box", (0.6, 0.5, 3.3), (0.3, 0.3, 0.3)),
            box_object("out", "box", (3.9, 0, 2.2), (0.6, 0.4, 0.4)),
            box_object("mirror", "mirror", (0.015, 1.2, 2.0), (0.6, 0.9, 0.03), yaw=90.0, level="wall")]
    scene = box_scene(objs, room=room)
    res = evaluate_plausibility(build_eval_scene(scene))
    meshes = _se_meshes(scene, tmp_path)
    ids = [o.id for o in objs]
    assert set(res.collisions) == {ids[k] for k in se_collisions(meshes)} == {"a", "b"}   # c and d only touch
    assert {k for k, r in res.oob.items() if r < 0.99} == {ids[k] for k in se_out_of_bounds(meshes, room)} == {"out"}
    for k, oid in enumerate(ids):
        kind = "wall" if oid == "mirror" else "ground"
        known = oid not in ("over", "float")
        assert res.supported[oid] == se_supported(meshes, room, k, kind, objs[k].transform.yaw_deg) == known, oid

"""Motif-level spatial optimisation on mesh geometry (SceneMotifCoder's optimiser, deterministic).

For one :class:`Arrangement` whose children are already optimised (they are
rigid units here):

1. *Interpenetration*: members that intersect (python-fcl through
   :class:`trimesh.collision.CollisionManager`) are pushed apart, the later
   member moving away from the earlier one along the line between their
   centres (XZ for floor motifs, XY for wall motifs), by the smallest distance
   found by bisection, plus :data:`EPS`.
2. *Touching motifs* (stack, pile, pyramid, on_top): members are taken
   bottom-up; each is lifted clear of the members already settled and then
   dropped under gravity until it rests on the highest surface below it or on
   the base plane ``y = 0``. Drop distances come from embree ray casts (from
   the mover's surface samples down onto the settled meshes and from theirs up
   onto the mover), so members rest on the real geometry within :data:`EPS`.
3. *Gravity* for other floor motifs: members hanging in the air drop onto the
   member below or the base plane. Wall motifs have no gravity.
"""

from __future__ import annotations

import numpy as np
import trimesh
from trimesh.collision import CollisionManager

from .arrangement import Arrangement, Pose

EPS = 5e-4
"""Clearance left between settled or separated members, metres."""
TOUCH_TOL = 1e-4
"""Contacts shallower than this (metres) count as touching, not interpenetrating."""
N_SAMPLES = 256


def _translate(arr: Arrangement, i: int, v: np.ndarray) -> None:
    m = arr.members[i]
    m.pose = Pose(tuple(float(a) for a in np.asarray(m.pose.position) + v), m.pose.yaw_deg)


def penetration(a: trimesh.Trimesh, b: trimesh.Trimesh) -> float:
    """Deepest contact depth between two meshes in metres (0 when they do not touch), from python-fcl.

    Bounded by the thickness of the overlap of the two bounding boxes, so
    face-to-face contact (boxes that only touch) counts as 0.
    """
    overlap = float((np.minimum(a.bounds[1], b.bounds[1]) - np.maximum(a.bounds[0], b.bounds[0])).min())
    if overlap <= TOUCH_TOL:
        return 0.0
    mgr = CollisionManager()
    mgr.add_object("a", a)
    mgr.add_object("b", b)
    hit, data = mgr.in_collision_internal(return_data=True)
    if not hit:
        return 0.0
    return min(overlap, max([float(d.depth) for d in data] + [TOUCH_TOL * 1.01]))


def collides(a: trimesh.Trimesh, b: trimesh.Trimesh) -> bool:
    return penetration(a, b) > TOUCH_TOL


def optimize_arrangement(arr: Arrangement) -> list[str]:
    """Optimise the members of ``arr`` in place (see module doc). Returns one line per member that moved."""
    start = [np.asarray(m.pose.position, dtype=float) for m in arr.members]
    if arr.touching:
        _settle_touching(arr)
    else:
        _separate(arr, plane=(0, 1) if arr.wall else (0, 2))
        if not arr.wall:
            _gravity(arr)
    out = []
    for i, m in enumerate(arr.members):
        d = np.asarray(m.pose.position) - start[i]
        if np.linalg.norm(d) > 5e-3:
            name = m.label if hasattr(m, "label") else m.motif
            out.append(f"member {i} ({name}) moved by ({d[0]:+.3f}, {d[1]:+.3f}, {d[2]:+.3f}) m")
    return out


# --- 1. interpenetration --------------------------------------------------------

def _separate(arr: Arrangement, plane: tuple[int, int], passes: int = 8) -> None:
    n = len(arr.members)
    for _ in range(passes):
        meshes = [arr.member_mesh(i) for i in range(n)]
        changed = False
        for j in range(1, n):
            for i in range(j):
                if not collides(meshes[i], meshes[j]):
                    continue
                d = _direction(meshes[i], meshes[j], plane)
                t = _separation(meshes[i], meshes[j], d)
                _translate(arr, j, d * t)
                meshes[j] = arr.member_mesh(j)
                changed = True
        if not changed:
            return


def _direction(a: trimesh.Trimesh, b: trimesh.Trimesh, plane: tuple[int, int]) -> np.ndarray:
    ca, cb = a.bounds.mean(axis=0), b.bounds.mean(axis=0)
    d = np.zeros(3)
    d[list(plane)] = (cb - ca)[list(plane)]
    if np.linalg.norm(d) < 1e-9:
        d[plane[1] if plane[1] == 2 else plane[0]] = 1.0
    return d / np.linalg.norm(d)


def _separation(fixed: trimesh.Trimesh, mover: trimesh.Trimesh, d: np.ndarray) -> float:
    """Smallest distance (metres, + EPS) to move ``mover`` along ``d`` so it no longer intersects ``fixed``."""
    mgr = CollisionManager()
    mgr.add_object("fixed", fixed)
    mgr.add_object("mover", mover)

    def hit(t: float) -> bool:
        lo_b, hi_b = mover.bounds[0] + d * t, mover.bounds[1] + d * t
        if float((np.minimum(fixed.bounds[1], hi_b) - np.maximum(fixed.bounds[0], lo_b)).min()) <= TOUCH_TOL:
            return False
        m = np.eye(4)
        m[:3, 3] = d * t
        mgr.set_transform("mover", m)
        return bool(mgr.in_collision_internal())

    lo, hi = 0.0, 0.005
    while hit(hi):
        lo, hi = hi, hi * 2
        if hi > 50:
            break
    for _ in range(12):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if hit(mid) else (lo, mid)
    return hi + EPS


# --- 2. touching members: lift, then drop under gravity ----------------------------------

def _settle_touching(arr: Arrangement) -> None:
    n = len(arr.members)
    order = sorted(range(n), key=lambda i: (round(arr.member_mesh(i).bounds[0, 1], 6), i))
    settled: list[int] = []
    for i in order:
        mesh = arr.member_mesh(i)
        if settled:
            below = [arr.member_mesh(k) for k in settled]
            overlapping = [m for m in below if _xz_overlap(m.bounds, mesh.bounds)]
            if overlapping:
                top = max(m.bounds[1, 1] for m in overlapping)
                lift = top + 2 * EPS - mesh.bounds[0, 1]
                if lift > 0:
                    _translate(arr, i, np.array([0.0, lift, 0.0]))
        _drop(arr, i, settled)
        settled.append(i)


def _xz_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Bounding boxes overlap in X and Z by more than :data:`TOUCH_TOL` (side contact does not count)."""
    return bool(min(a[1, 0], b[1, 0]) - max(a[0, 0], b[0, 0]) > TOUCH_TOL and
                min(a[1, 2], b[1, 2]) - max(a[0, 2], b[0, 2]) > TOUCH_TOL)


def drop_distance(mover: trimesh.Trimesh, below: list[trimesh.Trimesh]) -> float:
    """How far (metres) ``mover`` can fall along -Y before touching ``below`` or the plane ``y = 0``."""
    best = float(mover.bounds[0, 1])
    if below:
        base = trimesh.util.concatenate(below)
        down = _ray_hits(base, _samples(mover), np.array([0.0, -1.0, 0.0]))
        up = _ray_hits(mover, _samples(base), np.array([0.0, 1.0, 0.0]))
        best = min([best, *down, *up])
    return max(best, 0.0)


def _drop(arr: Arrangement, i: int, settled: list[int]) -> None:
    mesh = arr.member_mesh(i)
    below = [m for m in (arr.member_mesh(k) for k in settled) if _xz_overlap(m.bounds, mesh.bounds)]
    d = drop_distance(mesh, below)
    step = d - EPS if below or d > EPS else d
    if mesh.bounds[0, 1] - step < 0:
        step = float(mesh.bounds[0, 1])
    if abs(step) < 1e-9:
        return
    _translate(arr, i, np.array([0.0, -step, 0.0]))
    # edge-edge contacts the rays can miss: back off until clear (bisection on the drop)
    moved = arr.member_mesh(i)
    if below and any(collides(moved, b) for b in below):
        lo, hi = 0.0, step
        for _ in range(14):
            mid = (lo + hi) / 2
            test = mesh.copy()
            test.apply_translation([0.0, -mid, 0.0])
            lo, hi = (mid, hi) if not any(collides(test, b) for b in below) else (lo, mid)
        _translate(arr, i, np.array([0.0, step - lo, 0.0]))


def _samples(mesh: trimesh.Trimesh) -> np.ndarray:
    pts, _ = trimesh.sample.sample_surface(mesh, N_SAMPLES, seed=0)
    return np.vstack([mesh.vertices, mesh.triangles_center, pts])


def _ray_hits(target: trimesh.Trimesh, origins: np.ndarray, direction: np.ndarray) -> list[float]:
    """Distances along ``direction`` from each origin to its first hit on ``target`` (misses omitted)."""
    dirs = np.tile(direction, (len(origins), 1))
    locs, idx, _ = target.ray.intersects_location(origins, dirs, multiple_hits=False)
    if len(idx) == 0:
        return []
    return list(((locs - origins[idx]) @ direction).tolist())


# --- 3. gravity for non-touching floor motifs ---------------------------------------------------

def _gravity(arr: Arrangement) -> None:
    n = len(arr.members)
    order = sorted(range(n), key=lambda i: (round(arr.member_mesh(i).bounds[0, 1], 6), i))
    done: list[int] = []
    for i in order:
        mesh = arr.member_mesh(i)
        if mesh.bounds[0, 1] > 1e-6:
            below = [arr.member_mesh(k) for k in done if _xz_overlap(arr.member_mesh(k).bounds, mesh.bounds)]
            d = drop_distance(mesh, below)
            step = d - EPS if below else d
            if step > 1e-9:
                _translate(arr, i, np.array([0.0, -step, 0.0]))
        done.append(i)

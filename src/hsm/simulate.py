"""``hsm simulate``: switch gravity on in MuJoCo and see what moves.

The scene is exported by :mod:`hsm.export.mjcf` (collision geometry only) and stepped for
``seconds``. For every free body (floor furniture and small objects) it reports how far it moved and
turned, and a verdict: ``stable`` (moved < ``STABLE_MOVE`` and turned < ``STABLE_TURN_DEG``),
``slid``, ``turned``, ``tipped`` (its up axis leaned more than ``TIP_DEG``), ``fell`` (dropped more than
``FALL_DROP``), ``sank`` (went below the floor) or ``exploded`` (a non-finite pose, or one far outside the
room). ``shake`` tilts gravity back and forth for the first half of the run, then lets things settle.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from .assets import AssetLibrary
from .scene import Scene, SettleRecord, Transform

STABLE_MOVE = 0.02
"""Metres."""
STABLE_TURN_DEG = 5.0
TIP_DEG = 30.0
FALL_DROP = 0.1
"""Metres of height lost."""
FAR = 2.0
"""Metres outside the room's box (or above its ceiling) that count as an explosion."""
SHAKE_ACCEL = 1.5
"""m/s² of horizontal gravity while shaking."""
SHAKE_HZ = 2.0

Verdict = Literal["stable", "slid", "turned", "tipped", "fell", "sank", "exploded"]


class ObjectMotion(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    category: str
    moved_m: float | None
    """Distance between start and end positions of the object's origin (``None``: not finite)."""
    turned_deg: float | None
    tilt_deg: float | None
    """How far its up axis leaned."""
    verdict: Verdict


class SimReport(BaseModel):
    """What ``hsm simulate`` found (``simulation.json``)."""

    model_config = ConfigDict(extra="forbid")

    seconds: float
    shake: bool
    timestep: float
    free_bodies: int
    joints: int
    stable: int
    stable_share: float
    exploded: bool
    objects: list[ObjectMotion] = Field(default_factory=list)
    notes: list[str] = Field(default_factory=list)

    def unstable(self) -> list[ObjectMotion]:
        return [o for o in self.objects if o.verdict != "stable"]


@dataclass
class SimResult:
    report: SimReport
    final: dict[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)
    """Object id -> (position, quaternion w x y z) of its body at the end, MuJoCo's Z-up world."""
    export_seconds: float = 0.0
    """CPU seconds of the MJCF export and the model compile (for benchmarks; never in a scene)."""
    sim_seconds: float = 0.0
    """CPU seconds of the stepping."""


def _angle(q0: np.ndarray, q1: np.ndarray) -> float:
    d = abs(float(np.dot(q0, q1)) / max(float(np.linalg.norm(q0) * np.linalg.norm(q1)), 1e-12))
    return math.degrees(2 * math.acos(min(1.0, d)))


def _tilt(q: np.ndarray, q0: np.ndarray) -> float:
    import mujoco

    up0, up1 = np.zeros(3), np.zeros(3)
    mujoco.mju_rotVecQuat(up0, np.array([0.0, 0.0, 1.0]), q0)
    mujoco.mju_rotVecQuat(up1, np.array([0.0, 0.0, 1.0]), q)
    return math.degrees(math.acos(float(np.clip(np.dot(up0, up1), -1.0, 1.0))))


def simulate(scene: Scene, assets: AssetLibrary | None = None, seconds: float = 3.0, shake: bool = False) -> SimResult:
    """Step the scene for ``seconds`` of simulated time and judge every free body."""
    import mujoco

    from .export.mjcf import TIMESTEP, build_mjcf

    t0 = time.process_time()
    mj = build_mjcf(scene, assets, visual=False)
    model = mujoco.MjModel.from_xml_string(mj.xml, assets=mj.meshes)
    t1 = time.process_time()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    free = {oid: b for oid, b in mj.bodies.items() if b.free}
    ids = {oid: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, b.body) for oid, b in free.items()}
    start = {oid: (data.xpos[i].copy(), data.xquat[i].copy()) for oid, i in ids.items()}
    steps = int(round(seconds / TIMESTEP))
    g = np.array([0.0, 0.0, -9.81])
    for k in range(steps):
        if shake:
            t = k * TIMESTEP
            a = SHAKE_ACCEL * math.sin(2 * math.pi * SHAKE_HZ * t) if t < seconds / 2 else 0.0
            model.opt.gravity[:] = g + np.array([a, 0.6 * a, 0.0])
        mujoco.mj_step(model, data)
        if k % 100 == 0 and not np.all(np.isfinite(data.qpos)):
            break
    t2 = time.process_time()
    bounds = _room_box(scene)
    cats = {o.id: o.category for o in scene.objects}
    motions: list[ObjectMotion] = []
    final: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for oid, i in ids.items():
        p0, q0 = start[oid]
        p1, q1 = data.xpos[i].copy(), data.xquat[i].copy()
        final[oid] = (p1, q1)
        motions.append(_judge(oid, cats[oid], p0, q0, p1, q1, bounds))
    exploded = any(m.verdict == "exploded" for m in motions)
    n_stable = sum(m.verdict == "stable" for m in motions)
    report = SimReport(
        seconds=seconds,
        shake=shake,
        timestep=TIMESTEP,
        free_bodies=len(free),
        joints=mj.n_joints,
        stable=n_stable,
        stable_share=round(n_stable / len(free), 4) if free else 1.0,
        exploded=exploded,
        objects=motions,
        notes=mj.notes,
    )
    return SimResult(report=report, final=final, export_seconds=t1 - t0, sim_seconds=t2 - t1)


def _room_box(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """Z-up box of the room, grown by ``FAR``."""
    v = np.asarray(scene.room.vertices, dtype=float)
    lo = np.array([v[:, 0].min(), -v[:, 1].max(), 0.0]) - FAR
    hi = np.array([v[:, 0].max(), -v[:, 1].min(), scene.room.height]) + FAR
    return lo, hi


def _judge(
    oid: str,
    category: str,
    p0: np.ndarray,
    q0: np.ndarray,
    p1: np.ndarray,
    q1: np.ndarray,
    bounds: tuple[np.ndarray, np.ndarray],
) -> ObjectMotion:
    if not (np.all(np.isfinite(p1)) and np.all(np.isfinite(q1))):
        return ObjectMotion(id=oid, category=category, moved_m=None, turned_deg=None, tilt_deg=None, verdict="exploded")
    moved = float(np.linalg.norm(p1 - p0))
    turned = _angle(q0, q1)
    tilt = _tilt(q1, q0)
    verdict: Verdict
    if np.any(p1 < bounds[0]) or np.any(p1 > bounds[1]):
        verdict = "exploded"
    elif p1[2] < -0.05:
        verdict = "sank"
    elif p0[2] - p1[2] > FALL_DROP:
        verdict = "fell"
    elif tilt > TIP_DEG:
        verdict = "tipped"
    elif moved >= STABLE_MOVE:
        verdict = "slid"
    elif turned >= STABLE_TURN_DEG:
        verdict = "turned"
    else:
        verdict = "stable"
    return ObjectMotion(
        id=oid,
        category=category,
        moved_m=round(moved, 4),
        turned_deg=round(turned, 2),
        tilt_deg=round(tilt, 2),
        verdict=verdict,
    )


SETTLE_MAX_TILT = 2.0
"""Degrees; a small object that leans more keeps its placed pose (the scene stores upright poses only)."""


def settle(scene: Scene, assets: AssetLibrary | None = None, seconds: float = 3.0) -> tuple[Scene, SimReport]:
    """``hsm generate --settle``: the scene with the rested poses of its small objects (position and yaw) and a
    record of it in ``report.settle``; small objects that fell, tipped or exploded keep their poses."""
    result = simulate(scene, assets, seconds)
    by_id = {m.id: m for m in result.report.objects}
    objects, settled, kept = [], [], []
    for obj in scene.objects:
        m = by_id.get(obj.id)
        if obj.level != "small" or m is None:
            objects.append(obj)
            continue
        if m.verdict in ("fell", "sank", "exploded", "tipped") or (m.tilt_deg or 0.0) > SETTLE_MAX_TILT:
            kept.append(f"{obj.id}: {m.verdict}")
            objects.append(obj)
            continue
        p, q = result.final[obj.id]
        x, y, z = float(p[0]), float(p[2]), float(-p[1])  # Z-up back to Y-up
        yaw = math.degrees(2 * math.atan2(float(q[3]), float(q[0])))
        yaw = (yaw + 180.0) % 360.0 - 180.0
        moved = math.dist((x, y, z), obj.transform.position)
        turn = abs((yaw - obj.transform.yaw_deg + 180.0) % 360.0 - 180.0)
        if moved < 1e-4 and turn < 0.01:
            objects.append(obj)
            continue
        t = Transform(
            position=(round(x, 5), round(y, 5), round(z, 5)), yaw_deg=round(yaw, 3), scale=obj.transform.scale
        )
        objects.append(obj.model_copy(update={"transform": t}))
        settled.append(f"{obj.id}: moved {moved * 100:.1f} cm, turned {turn:.1f}°")
    report = scene.report.model_copy(update={"settle": SettleRecord(seconds=seconds, settled=settled, kept=kept)})
    return scene.model_copy(update={"objects": objects, "report": report}), result.report

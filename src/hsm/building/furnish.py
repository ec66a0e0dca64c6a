"""Furnishing every room of a building with the single-room pipeline, on any executor.

Each room is one job: its own text, its polygon, doors and windows (:func:`room_job`). Jobs are independent
and pure (same job, same scene), so the house is the same whichever executor runs them: this process,
``-j N`` local processes or a Dask cluster (the executors ``hsm batch`` uses).
"""

from __future__ import annotations

from concurrent.futures import Executor
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from ..scene import Scene
from .geometry import single_room
from .models import Building


class RoomJob(BaseModel):
    """One room to furnish (pickled to a worker)."""

    model_config = ConfigDict(extra="forbid")

    room_id: str
    text: str
    room: dict[str, Any]
    seed: int = 0
    options: dict[str, Any] = Field(default_factory=dict)


class RoomResult(BaseModel):
    model_config = ConfigDict(extra="forbid")

    room_id: str
    scene: str
    """The room's ``scene.json`` text."""
    log: str = ""


def room_jobs(building: Building, seed: int, options: dict[str, Any], reach: float) -> list[RoomJob]:
    out = []
    for r in building.rooms:
        room = single_room(building, r.id, reach)
        out.append(RoomJob(room_id=r.id, text=r.text or f"A {r.room_type}.", room=room.model_dump(mode="json"),
                           seed=seed, options=options))
    return out


def furnish_room(job: RoomJob) -> RoomResult:
    """Furnish one room (top level and free of state: any executor can pickle and run it)."""
    from ..logs import capture_log
    from ..pipeline import GenerateOptions, generate
    from ..room import room_from_dict

    with capture_log() as log:
        scene = generate(job.text, room=room_from_dict(job.room), seed=job.seed,
                         options=GenerateOptions(**job.options))
    return RoomResult(room_id=job.room_id, scene=scene.to_json(), log=log.getvalue())


def furnish(jobs: list[RoomJob], executor: Executor | None = None) -> list[tuple[Scene, str]]:
    """Every job's scene and log, in the jobs' order (in this process without an executor)."""
    if executor is None:
        results = [furnish_room(j) for j in jobs]
    else:
        futures = [executor.submit(furnish_room, j) for j in jobs]
        results = [f.result() for f in futures]
    return [(Scene.from_json(r.scene), r.log) for r in results]

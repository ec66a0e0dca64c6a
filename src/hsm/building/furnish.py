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
    tries: int = 1
    """Furnishings tried: a room whose floor objects cut the walkways from its doors is furnished again without
    the occupancy-driven extra objects, then also with the next seed (the last try is kept, and the house's
    checks say so)."""


TRIES = 3


def room_jobs(building: Building, seed: int, options: dict[str, Any], reach: float) -> list[RoomJob]:
    """One job per room, keeping the walkways from every one of its doors
    (:attr:`~hsm.pipeline.GenerateOptions.every_door_walkway`); a passage (a hallway) is furnished without
    extra objects, so that it stays walkable."""
    from ..knowledge import current

    rules = current().buildings
    out = []
    for r in building.rooms:
        room = single_room(building, r.id, reach)
        # every door of a room leads on: each keeps its walkway into the room and to the furniture
        opts = dict(options, every_door_walkway=True)
        if rules.rule(r.room_type).passage:
            opts["extra_objects"] = False
        out.append(
            RoomJob(
                room_id=r.id,
                text=r.text or f"A {r.room_type}.",
                room=room.model_dump(mode="json"),
                seed=seed,
                options=opts,
            )
        )
    return out


def furnish_room(job: RoomJob) -> RoomResult:
    """Furnish one room (top level and free of state: any executor can pickle and run it)."""
    from ..logs import capture_log
    from ..pipeline import GenerateOptions, generate
    from ..room import room_from_dict
    from .checks import room_passable

    room = room_from_dict(job.room)
    logs = []
    tries = [
        (job.seed, job.options),
        (job.seed, dict(job.options, extra_objects=False)),
        (job.seed + 1, dict(job.options, extra_objects=False)),
    ]
    for k, (seed, options) in enumerate(tries[:TRIES]):
        with capture_log() as log:
            scene = generate(job.text, room=room, seed=seed, options=GenerateOptions(**options))
        logs.append(log.getvalue())
        why = room_passable(room, scene.objects)
        if why is None:
            break
        if k + 1 < TRIES:
            logs.append(
                f"building: {job.room_id} (seed {seed}, extra objects {options.get('extra_objects', True)}):"
                f" {why}; furnished again without extra objects{' and the next seed' if k else ''}\n"
            )
    return RoomResult(room_id=job.room_id, scene=scene.to_json(), log="".join(logs), tries=k + 1)


def furnish(jobs: list[RoomJob], executor: Executor | None = None) -> list[tuple[Scene, str]]:
    """Every job's scene and log, in the jobs' order (in this process without an executor)."""
    if executor is None:
        results = [furnish_room(j) for j in jobs]
    else:
        futures = [executor.submit(furnish_room, j) for j in jobs]
        results = [f.result() for f in futures]
    return [(Scene.from_json(r.scene), r.log) for r in results]

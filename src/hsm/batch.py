"""Many scenes at once, on any :class:`concurrent.futures.Executor`.

A job is ``(id, text, room, seed, options)``; :func:`run_jobs` maps
:func:`run_job` over them on the executor you pass: a local
``ProcessPoolExecutor`` (the CLI default), ``dask.distributed.Client(...)
.get_executor()`` or a Ray-backed executor for a cluster. No scheduler of our
own. Because the pipeline is a pure function of its inputs, each job has a
content key; a job whose output folder already holds a scene with the same
key is skipped, so a re-run only does the missing work.

Jobs file (``hsm batch JOBS.jsonl``): one JSON object per line with ``text``
and optionally ``id``, ``seed``, ``room`` (a room object as in ``--room``).
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Iterable, Iterator
from concurrent.futures import Executor, as_completed
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from .errors import HSMError, InputError

KEY_FILE = "job_key.txt"


class Job(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    text: str
    seed: int = 0
    room: dict[str, Any] | None = None
    options: dict[str, Any] = Field(default_factory=dict)

    def key(self) -> str:
        """Content address of the job: same key, same scene."""
        from . import __version__

        blob = json.dumps({"v": __version__, **self.model_dump(mode="json")}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()


class JobResult(BaseModel):
    id: str
    status: str
    """``done``, ``cached`` or ``failed``."""
    objects: int = 0
    unplaced: int = 0
    seconds: float = 0.0
    error: str | None = None


def read_jobs(path: str | Path) -> list[Job]:
    """Parse a JSONL jobs file; any bad line is a one-line :class:`InputError`."""
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"cannot read jobs file {p}: {e.__class__.__name__}") from None
    jobs, seen = [], set()
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            data = json.loads(line)
            if not isinstance(data, dict):
                raise ValueError("not an object")
            data.setdefault("id", f"scene_{n:05d}")
            job = Job.model_validate(data)
        except (ValueError, TypeError) as e:
            msg = str(e).splitlines()[0]
            raise InputError(f"{p}:{n}: invalid job ({msg})") from None
        if job.id in seen:
            raise InputError(f"{p}:{n}: duplicate job id {job.id!r}")
        if not job.id.replace("-", "").replace("_", "").replace(".", "").isalnum():
            raise InputError(f"{p}:{n}: job id {job.id!r} must be letters, digits, '-', '_' or '.'")
        seen.add(job.id)
        jobs.append(job)
    if not jobs:
        raise InputError(f"jobs file {p} holds no jobs")
    return jobs


def run_job(job: Job, out_root: str) -> JobResult:
    """Generate one job's scene into ``out_root/<id>/`` (top-level so executors can pickle it)."""
    from .export import write_outputs
    from .io import atomic_write_text
    from .pipeline import GenerateOptions, generate
    from .room import room_from_dict

    out = Path(out_root) / job.id
    key = job.key()
    if (out / KEY_FILE).is_file() and (out / KEY_FILE).read_text().strip() == key and (out / "scene.json").is_file():
        return JobResult(id=job.id, status="cached")
    t0 = time.perf_counter()
    try:
        room = room_from_dict(job.room) if job.room is not None else None
        scene = generate(job.text, room=room, seed=job.seed, options=GenerateOptions(**job.options))
        write_outputs(scene, out)
        atomic_write_text(out / KEY_FILE, key + "\n")
    except (HSMError, TypeError) as e:
        return JobResult(id=job.id, status="failed", error=str(e).splitlines()[0],
                         seconds=time.perf_counter() - t0)
    return JobResult(id=job.id, status="done", objects=len(scene.objects),
                     unplaced=sum(u.requested - u.placed for u in scene.report.unplaced),
                     seconds=time.perf_counter() - t0)


def run_jobs(jobs: Iterable[Job], out_root: str | Path, executor: Executor | None = None) -> Iterator[JobResult]:
    """Run jobs (in completion order) on ``executor``, or one after another in this process."""
    root = str(out_root)
    jobs = list(jobs)
    if executor is None:
        for job in jobs:
            yield run_job(job, root)
        return
    futures = [executor.submit(run_job, job, root) for job in jobs]
    for f in as_completed(futures):
        yield f.result()

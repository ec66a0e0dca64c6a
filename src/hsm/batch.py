"""Many scenes at once: content-keyed, resumable, fault-tolerant, on any executor (Dask included).

A job is ``(id, text, room, seed, options)``. Workers *compute*: :func:`run_job` generates the
scene and returns its output files as bytes (or the error). The client *writes*: each finished
scene goes into a temporary folder under the output root, which is then renamed to
``OUT/<id>/`` (:func:`commit`), so a scene folder is complete or absent, never half-written,
whatever is killed when. Workers need no shared file system.

* Content keys (:meth:`Job.key`): a job whose folder holds the same key is skipped on a re-run,
  so an interrupted batch (SIGINT, SIGKILL of the client) is finished by running it again and
  every finished scene is kept as it was.
* Failures are isolated: a job that fails is recorded with its error and the others go on.
* Executors: in this process (``None``), a ``ProcessPoolExecutor``, or a ``dask.distributed``
  cluster (:func:`dask_executor`: a ``LocalCluster`` of worker processes, or any running
  scheduler). Dask re-runs the job of a worker that dies mid-job on another worker.
* ``OUT/batch.json`` (:class:`BatchSummary`): per job key, status, time, object count, output
  path and error; per batch the throughput in scenes per minute.

Jobs file (``hsm batch JOBS.jsonl``): one JSON object per line with ``text`` and optionally
``id``, ``room`` (a room object as in ``--room``), ``seed`` (an int) or ``seeds`` (a list of
ints, or a count ``n`` for seeds ``0..n-1``; one job per seed, ids ``<id>-s<seed>``) and
``options`` (fields of :class:`hsm.pipeline.GenerateOptions`, e.g. ``{"extra_objects": false}``).
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import hashlib
import json
import os
import re
import shutil
import socket
import tempfile
import time
import uuid
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Executor, Future, as_completed
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from .errors import HSMError, InputError

KEY_FILE = "job_key.txt"
SUMMARY_FILE = "batch.json"
LOCK_FILE = ".batch.lock"
TMP_PREFIX = ".tmp-"
TRASH_PREFIX = ".old-"
_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


def _version() -> str:
    from . import __version__

    return __version__


class Job(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    text: str
    seed: int = 0
    room: dict[str, Any] | None = None
    options: dict[str, Any] = Field(default_factory=dict)

    def key(self) -> str:
        """Content address of the job (package version included): same key, same scene."""
        blob = json.dumps({"v": _version(), **self.model_dump(mode="json")}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()


class _JobLine(BaseModel):
    """One line of a jobs file, before ``seeds`` is expanded."""

    model_config = ConfigDict(extra="forbid")

    id: str
    text: str
    seed: int | None = None
    seeds: list[int] | int | None = None
    room: dict[str, Any] | None = None
    options: dict[str, Any] = Field(default_factory=dict)


def _option_names() -> set[str]:
    from .pipeline import GenerateOptions

    return {f.name for f in dataclasses.fields(GenerateOptions)}


def read_jobs(path: str | Path) -> list[Job]:
    """Parse a JSONL jobs file; any bad line is a one-line :class:`InputError` naming the line."""
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"cannot read jobs file {p}: {e.__class__.__name__}") from None
    options = _option_names()
    jobs: list[Job] = []
    seen: set[str] = set()
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            data = json.loads(line)
            if not isinstance(data, dict):
                raise ValueError("not a JSON object")
            data.setdefault("id", f"scene_{n:05d}")
            spec = _JobLine.model_validate(data)
        except ValueError as e:  # json and pydantic errors are both ValueErrors
            msg = str(e).splitlines()[0] if not hasattr(e, "errors") else _first_error(e)
            raise InputError(f"{p}:{n}: invalid job ({msg})") from None
        if not _ID.match(spec.id):
            raise InputError(
                f"{p}:{n}: job id {spec.id!r} must start with a letter or digit and hold only "
                "letters, digits, '-', '_' or '.'"
            )
        bad = sorted(set(spec.options) - options)
        if bad:
            raise InputError(f"{p}:{n}: unknown option {bad[0]!r} (known: {', '.join(sorted(options))})")
        if spec.seed is not None and spec.seeds is not None:
            raise InputError(f"{p}:{n}: give 'seed' or 'seeds', not both")
        if isinstance(spec.seeds, int):
            if not 1 <= spec.seeds <= 100_000:
                raise InputError(f"{p}:{n}: 'seeds' as a count must be 1..100000, got {spec.seeds}")
            seeds = list(range(spec.seeds))
        elif spec.seeds is not None:
            if not spec.seeds or len(set(spec.seeds)) != len(spec.seeds):
                raise InputError(f"{p}:{n}: 'seeds' must be a non-empty list of distinct ints")
            seeds = spec.seeds
        else:
            seeds = []
        expanded = [(f"{spec.id}-s{s}", s) for s in seeds] if seeds else [(spec.id, spec.seed or 0)]
        for job_id, seed in expanded:
            if job_id in seen:
                raise InputError(f"{p}:{n}: duplicate job id {job_id!r}")
            seen.add(job_id)
            jobs.append(Job(id=job_id, text=spec.text, seed=seed, room=spec.room, options=spec.options))
    if not jobs:
        raise InputError(f"jobs file {p} holds no jobs")
    return jobs


def _first_error(e: Exception) -> str:
    err = e.errors()[0]  # type: ignore[attr-defined]
    loc = ".".join(str(x) for x in err["loc"])
    return f"{loc}: {err['msg']}" if loc else str(err["msg"])


# --- the worker side ----------------------------------------------------------------------------


class JobOutput(BaseModel):
    """What a worker sends back: the scene's files, or the error."""

    id: str
    key: str
    status: Literal["done", "failed"]
    seconds: float = 0.0
    objects: int = 0
    unplaced: int = 0
    error: str | None = None
    files: dict[str, bytes] = Field(default_factory=dict)
    worker: str = ""
    version: str = ""


def run_job(job: Job) -> JobOutput:
    """Generate one job's scene in memory; returns its files (``scene.json``, ``scene.glb``, ``top.png``,
    ``hsm.log``). A deliberate error (:class:`~hsm.errors.HSMError`) is a failed job; a bug raises.

    Top-level and free of state, so any executor can pickle and re-run it.
    """
    from .export import write_outputs
    from .logs import capture_log
    from .pipeline import GenerateOptions, generate
    from .room import room_from_dict

    key = job.key()
    worker = f"{socket.gethostname()}:{os.getpid()}"
    t0 = time.perf_counter()
    try:
        with capture_log() as log:
            room = room_from_dict(job.room) if job.room is not None else None
            scene = generate(job.text, room=room, seed=job.seed, options=GenerateOptions(**job.options))
        with tempfile.TemporaryDirectory(prefix="hsm-job-") as tmp:
            write_outputs(scene, tmp, extra_files={"hsm.log": log.getvalue().encode("utf-8")})
            files = {p.name: p.read_bytes() for p in sorted(Path(tmp).iterdir()) if p.is_file()}
    except HSMError as e:
        return JobOutput(
            id=job.id,
            key=key,
            status="failed",
            error=str(e).splitlines()[0] if str(e) else type(e).__name__,
            seconds=time.perf_counter() - t0,
            worker=worker,
            version=_version(),
        )
    files[KEY_FILE] = (key + "\n").encode()
    return JobOutput(
        id=job.id,
        key=key,
        status="done",
        objects=len(scene.objects),
        unplaced=sum(u.requested - u.placed for u in scene.report.unplaced),
        seconds=time.perf_counter() - t0,
        files=files,
        worker=worker,
        version=_version(),
    )


# --- the client side: atomic scene folders ------------------------------------------------------


def done_key(folder: Path) -> str | None:
    """The key of the finished scene in ``folder``, or ``None`` when there is none."""
    try:
        key = (folder / KEY_FILE).read_text(encoding="utf-8").strip()
    except (OSError, UnicodeDecodeError):
        return None
    return key if (folder / "scene.json").is_file() else None


def commit(out_root: Path, job_id: str, files: dict[str, bytes]) -> Path:
    """Write ``files`` as the folder ``out_root/job_id`` atomically: a temporary folder, then a rename.

    An existing folder (an older version of the job) is moved aside first and removed after; at every
    moment ``out_root/job_id`` is absent, the old complete scene or the new complete scene.
    """
    final = out_root / job_id
    tmp = out_root / f"{TMP_PREFIX}{job_id}-{uuid.uuid4().hex[:8]}"
    tmp.mkdir()
    try:
        for name, data in files.items():
            with open(tmp / name, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
        old = None
        if final.exists():
            old = out_root / f"{TRASH_PREFIX}{job_id}-{uuid.uuid4().hex[:8]}"
            os.replace(final, old)
        os.replace(tmp, final)
        _fsync_dir(out_root)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
    return final


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def clean_partial(out_root: Path) -> list[str]:
    """Remove temporary and moved-aside folders left by an interrupted run; their names."""
    gone = []
    for p in sorted(out_root.iterdir()) if out_root.is_dir() else []:
        if p.is_dir() and p.name.startswith((TMP_PREFIX, TRASH_PREFIX)):
            shutil.rmtree(p, ignore_errors=True)
            gone.append(p.name)
    return gone


@contextlib.contextmanager
def output_lock(out_root: Path) -> Iterator[None]:
    """One batch at a time per output folder (an advisory lock, released even on SIGKILL)."""
    out_root.mkdir(parents=True, exist_ok=True)
    fd = os.open(out_root / LOCK_FILE, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InputError(f"another hsm batch is writing into {out_root}") from None
        yield
    finally:
        os.close(fd)


# --- the batch ----------------------------------------------------------------------------------


class JobRecord(BaseModel):
    id: str
    key: str
    status: Literal["done", "skipped", "failed", "pending"]
    """``done`` (made by this run), ``skipped`` (done before, unchanged), ``failed``, ``pending`` (interrupted)."""
    seconds: float = 0.0
    objects: int | None = None
    unplaced: int | None = None
    output: str | None = None
    error: str | None = None
    worker: str | None = None


class BatchSummary(BaseModel):
    """``batch.json``."""

    jobs: int
    done: int
    skipped: int
    failed: int
    pending: int
    executor: str
    workers: int
    started: str
    seconds: float
    """From the first submission to the last result."""
    scenes_per_minute: float
    """Scenes made by this run per minute of ``seconds`` (skipped jobs do not count)."""
    interrupted: bool = False
    records: list[JobRecord]


RecordFn = Callable[[JobRecord, int, int], None]
"""``on_record(record, finished_so_far, total)``, called as each job finishes or is skipped."""


def _future_error(f: Future) -> str | None:
    """A one-line description of a job that raised on the worker (a bug, a killed worker ...)."""
    e = f.exception()
    if e is None:
        return None
    msg = " ".join(str(e).split())[:300]
    return f"{type(e).__name__}: {msg}" if msg else type(e).__name__


def _previous_records(out: Path) -> dict[str, JobRecord]:
    """The records of the last ``batch.json`` in ``out`` (to keep the facts of skipped jobs), if readable."""
    try:
        prev = BatchSummary.model_validate_json((out / SUMMARY_FILE).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return {r.id: r for r in prev.records}


def run_batch(
    jobs: Iterable[Job],
    out_root: str | Path,
    executor: Executor | None = None,
    on_record: RecordFn | None = None,
    executor_name: str = "in-process",
    workers: int = 1,
    summary_every_s: float = 2.0,
) -> BatchSummary:
    """Run ``jobs`` into ``out_root/<id>/`` and write ``out_root/batch.json``; the summary.

    Jobs whose folder already holds their key are skipped. Results are committed as they arrive;
    ``batch.json`` is rewritten every ``summary_every_s`` seconds and at the end (also when
    interrupted by ``KeyboardInterrupt``, which is re-raised after the summary is written).
    """
    from .io import atomic_write_text

    out = Path(out_root)
    jobs = list(jobs)
    started = time.strftime("%Y-%m-%dT%H:%M:%S%z")
    with output_lock(out):
        clean_partial(out)
        before = _previous_records(out)
        records: dict[str, JobRecord] = {}
        todo: list[Job] = []
        for job in jobs:
            key = job.key()
            if done_key(out / job.id) == key:
                old = before.get(job.id)
                facts = (
                    {k: getattr(old, k) for k in ("seconds", "objects", "unplaced", "worker")}
                    if old is not None and old.key == key and old.status in ("done", "skipped")
                    else {}
                )
                records[job.id] = JobRecord(id=job.id, key=key, status="skipped", output=str(out / job.id), **facts)
            else:
                records[job.id] = JobRecord(id=job.id, key=key, status="pending")
                todo.append(job)
        finished = 0
        for r in records.values():
            if r.status == "skipped":
                finished += 1
                if on_record is not None:
                    on_record(r, finished, len(jobs))
        t0 = time.perf_counter()
        last_write = [t0]
        interrupted = False

        def summary() -> BatchSummary:
            vals = list(records.values())
            span = time.perf_counter() - t0
            n_done = sum(r.status == "done" for r in vals)
            s = BatchSummary(
                jobs=len(vals),
                done=n_done,
                skipped=sum(r.status == "skipped" for r in vals),
                failed=sum(r.status == "failed" for r in vals),
                pending=sum(r.status == "pending" for r in vals),
                executor=executor_name,
                workers=workers,
                started=started,
                seconds=round(span, 3),
                scenes_per_minute=round(60.0 * n_done / span, 2) if n_done and span > 0 else 0.0,
                interrupted=interrupted,
                records=vals,
            )
            atomic_write_text(out / SUMMARY_FILE, s.model_dump_json(indent=1) + "\n")
            last_write[0] = time.perf_counter()
            return s

        def take(result: JobOutput | None, job: Job, error: str | None) -> None:
            nonlocal finished
            rec = records[job.id]
            if result is not None and result.status == "done" and result.version != _version():
                error = (
                    f"worker {result.worker} runs hsm {result.version}, this client {_version()}; "
                    "install the same version everywhere"
                )
                result = None
            if result is not None and result.status == "done":
                commit(out, job.id, result.files)
                rec = rec.model_copy(
                    update={
                        "status": "done",
                        "seconds": round(result.seconds, 3),
                        "objects": result.objects,
                        "unplaced": result.unplaced,
                        "output": str(out / job.id),
                        "worker": result.worker,
                    }
                )
            else:
                err = result.error if result is not None else error
                rec = rec.model_copy(
                    update={
                        "status": "failed",
                        "error": err,
                        "seconds": round(result.seconds, 3) if result else 0.0,
                        "worker": result.worker if result else None,
                    }
                )
            records[job.id] = rec
            finished += 1
            if on_record is not None:
                on_record(rec, finished, len(jobs))
            if time.perf_counter() - last_write[0] >= summary_every_s:
                summary()

        try:
            if executor is None:
                for job in todo:
                    take(run_job(job), job, None)
            else:
                futures = {executor.submit(run_job, job): job for job in todo}
                try:
                    for f in as_completed(futures):
                        err = _future_error(f)
                        take(None if err else f.result(), futures[f], err)
                except BaseException:
                    for f in futures:
                        f.cancel()
                    raise
        except KeyboardInterrupt:
            interrupted = True
            summary()
            raise
        return summary()


# --- executors ----------------------------------------------------------------------------------


@contextlib.contextmanager
def dask_executor(spec: str, workers: int | None = None) -> Iterator[tuple[Executor, str, int]]:
    """A ``dask.distributed`` executor: ``local`` / ``local:N`` (a ``LocalCluster`` of N single-threaded
    worker processes; N defaults to ``workers``, else the CPU count) or a scheduler address
    (``tcp://HOST:PORT``). Yields ``(executor, description, worker count)``.
    """
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - a dependency of the package
        raise InputError("--dask needs dask.distributed: pip install 'dask[distributed]'") from None
    import logging

    cluster = None
    if spec == "local" or spec.startswith("local:"):
        n_text = spec.partition(":")[2]
        try:
            n = int(n_text) if n_text else (workers or os.cpu_count() or 1)
        except ValueError:
            raise InputError(f"--dask local:N needs a worker count, got {spec!r}") from None
        if not 1 <= n <= 512:
            raise InputError(f"--dask local:N needs 1..512 workers, got {n}")
        cluster = LocalCluster(
            n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=logging.ERROR
        )
        client = Client(cluster)
        desc = f"dask LocalCluster, {n} worker processes"
    elif "://" in spec:
        try:
            client = Client(spec, timeout="10s")
        except (OSError, TimeoutError) as e:
            raise InputError(
                f"cannot reach the Dask scheduler at {spec} ({type(e).__name__}: {' '.join(str(e).split())[:200]})"
            ) from None
        desc = f"dask scheduler {spec}"
    else:
        raise InputError(f"--dask takes local, local:N or a scheduler address such as tcp://HOST:8786, got {spec!r}")
    try:
        versions = set(client.run(_version).values())
        if versions - {_version()}:
            raise InputError(f"the Dask workers run hsm {', '.join(sorted(versions))}, this client {_version()}")
        n_workers = len(client.scheduler_info().get("workers", {}))
        yield client.get_executor(pure=False), desc, n_workers
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

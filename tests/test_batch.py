"""``hsm batch``: content keys, isolation, resumption, atomic scene folders, and Dask fault tolerance."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hsm.batch import KEY_FILE, Job, commit, read_jobs, run_batch
from hsm.cli import app
from hsm.errors import InputError
from hsm.scene import Scene

runner = CliRunner()
LIGHT = {"extra_objects": False, "small_objects": False, "wall_and_ceiling": False}
SCENE_FILES = {"scene.json", "scene.glb", "top.png", "views.png", "hsm.log", KEY_FILE}


def _write_jobs(path: Path, lines: list[dict]) -> Path:
    path.write_text("".join(json.dumps(x) + "\n" for x in lines))
    return path


def _small_jobs(tmp_path: Path) -> Path:
    return _write_jobs(
        tmp_path / "jobs.jsonl",
        [
            {"id": "bed", "text": "a bedroom with a bed", "seed": 1, "options": LIGHT},
            {
                "id": "kitchen",
                "text": "a kitchen with a table and two chairs",
                "seeds": [0, 1],
                "room": {"vertices": [[0, 0], [0, 3], [3, 3], [3, 0]], "height": 2.6},
                "options": LIGHT,
            },
            {"id": "bad", "text": "a bed", "room": {"vertices": [[0, 0], [1, 0]], "height": 2.6}},
            {"id": "office", "text": "an office with a desk and an office chair", "options": LIGHT},
        ],
    )


def _summary(out: Path) -> dict:
    return json.loads((out / "batch.json").read_text())


def _check_folders(out: Path, ids: set[str]) -> None:
    """Every scene folder is complete and holds its job's key; nothing partial is left behind."""
    names = {p.name for p in out.iterdir() if p.is_dir()}
    assert names == ids  # no .tmp-* / .old-* folders
    for i in ids:
        assert {p.name for p in (out / i).iterdir()} == SCENE_FILES
        Scene.load(out / i / "scene.json")


def test_dask_local_cluster_runs_isolates_failures_and_skips_on_rerun(tmp_path):
    jobs, out = _small_jobs(tmp_path), tmp_path / "out"
    r = runner.invoke(app, ["batch", str(jobs), "-o", str(out), "--dask", "local:2"])
    assert r.exit_code == 1, r.output  # one job failed, the others went on
    s = _summary(out)
    by_id = {x["id"]: x for x in s["records"]}
    assert set(by_id) == {"bed", "kitchen-s0", "kitchen-s1", "bad", "office"}
    assert {i: x["status"] for i, x in by_id.items()} == {
        "bed": "done",
        "kitchen-s0": "done",
        "kitchen-s1": "done",
        "bad": "failed",
        "office": "done",
    }
    assert "at least 3 vertices" in by_id["bad"]["error"] and by_id["bad"]["output"] is None
    assert (s["jobs"], s["done"], s["failed"], s["skipped"], s["workers"]) == (5, 4, 1, 0, 2)
    assert s["scenes_per_minute"] > 0 and "LocalCluster" in s["executor"]
    assert len({x["worker"] for x in s["records"] if x["status"] == "done"}) >= 1
    _check_folders(out, {"bed", "kitchen-s0", "kitchen-s1", "office"})
    for i, x in by_id.items():
        if x["status"] == "done":
            scene = Scene.load(out / i / "scene.json")
            assert x["objects"] == len(scene.objects) and x["output"] == str(out / i)
            assert (out / i / KEY_FILE).read_text().strip() == x["key"]
    assert Scene.load(out / "bed" / "scene.json").seed == 1
    assert Scene.load(out / "kitchen-s1" / "scene.json").seed == 1
    assert Scene.load(out / "kitchen-s0" / "scene.json").room.height == 2.6

    # a re-run skips the finished jobs (files untouched) and re-tries only the failed one
    mtimes = {p: p.stat().st_mtime_ns for p in out.rglob("scene.json")}
    r2 = runner.invoke(app, ["batch", str(jobs), "-o", str(out), "-q"])  # skipping is the client's work
    assert r2.exit_code == 1
    s2 = _summary(out)
    assert {x["id"]: x["status"] for x in s2["records"]} == {
        "bed": "skipped",
        "kitchen-s0": "skipped",
        "kitchen-s1": "skipped",
        "bad": "failed",
        "office": "skipped",
    }
    assert {p: p.stat().st_mtime_ns for p in out.rglob("scene.json")} == mtimes
    # a skipped job keeps its facts from the run that made it
    assert {x["id"]: x["objects"] for x in s2["records"]} == {i: x["objects"] for i, x in by_id.items()}

    # a changed job is re-made (its folder replaced whole), the others stay skipped
    lines = [json.loads(x) for x in jobs.read_text().splitlines()]
    lines[0]["seed"] = 2
    del lines[2]
    _write_jobs(jobs, lines)
    r3 = runner.invoke(app, ["batch", str(jobs), "-o", str(out), "-q"])
    assert r3.exit_code == 0, r3.output
    assert {x["id"]: x["status"] for x in _summary(out)["records"]}["bed"] == "done"
    assert Scene.load(out / "bed" / "scene.json").seed == 2
    _check_folders(out, {"bed", "kitchen-s0", "kitchen-s1", "office"})


def test_a_worker_killed_mid_job_is_survived(tmp_path):
    from dask.distributed import Client, LocalCluster

    texts = [
        "a living room with a sofa, a coffee table and a tv stand",
        "a bedroom with a bed and two nightstands",
        "a dining room with a table and four chairs",
        "an office with a desk, an office chair and a bookshelf",
    ]
    lines = [{"id": f"j{k}", "text": t, "seed": k, "options": LIGHT} for k, t in enumerate(texts)]
    lines.append({"id": "bad", "text": "a bed", "room": {"vertices": [[0, 0], [1, 0]], "height": 2.6}})
    jobs = _write_jobs(tmp_path / "jobs.jsonl", lines)
    out = tmp_path / "out"
    killed: dict = {}
    with (
        LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None, silence_logs=50) as cluster,
        Client(cluster) as client,
    ):
        pids = client.run(os.getpid)

        def kill_one_mid_job() -> None:
            t0 = time.time()
            while time.time() - t0 < 60:
                busy = {w: ks for w, ks in client.processing().items() if ks}
                if busy:
                    time.sleep(0.4)  # inside the job (the first one of a worker takes seconds)
                    worker, keys = next(iter(busy.items()))
                    killed.update(worker=worker, pid=pids[worker], keys=list(keys))
                    os.kill(pids[worker], signal.SIGKILL)
                    return
                time.sleep(0.02)

        watcher = threading.Thread(target=kill_one_mid_job, daemon=True)
        watcher.start()
        # the CLI on an existing scheduler (the multi-machine path)
        r = runner.invoke(app, ["batch", str(jobs), "-o", str(out), "--dask", cluster.scheduler_address, "-q"])
        watcher.join()
    assert killed and killed["keys"], "the worker was not killed while running a job"
    assert r.exit_code == 1, r.output  # the bad job only
    s = _summary(out)
    assert {x["id"]: x["status"] for x in s["records"]} == {**{f"j{k}": "done" for k in range(4)}, "bad": "failed"}
    assert s["executor"] == f"dask scheduler {cluster.scheduler_address}"
    _check_folders(out, {f"j{k}" for k in range(4)})
    assert not os.path.exists(f"/proc/{killed['pid']}")


def test_sigkill_of_the_client_loses_nothing_and_a_rerun_completes(tmp_path):
    jobs = _write_jobs(
        tmp_path / "jobs.jsonl",
        [
            {"id": f"s{k}", "text": "a bedroom with a bed and a nightstand", "seed": k, "options": LIGHT}
            for k in range(3)
        ],
    )
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "hsm.cli", "batch", str(jobs), "-o", str(out), "-q"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        t0 = time.time()
        while not (out / "s0" / "scene.json").exists() and time.time() - t0 < 120:
            time.sleep(0.01)
    finally:
        os.kill(p.pid, signal.SIGKILL)
        p.wait()
    done_before = {
        d.name: (d / "scene.json").read_bytes() for d in out.iterdir() if d.is_dir() and not d.name.startswith(".")
    }
    assert "s0" in done_before
    r = runner.invoke(app, cmd[3:])  # the re-run (in this process: cheaper than a second interpreter)
    assert r.exit_code == 0, r.output
    s = _summary(out)
    assert s["done"] + s["skipped"] == 3 and s["skipped"] >= len(done_before)
    _check_folders(out, {f"s{k}" for k in range(3)})
    for name, data in done_before.items():
        assert (out / name / "scene.json").read_bytes() == data


def test_commit_replaces_a_folder_whole(tmp_path):
    commit(tmp_path, "x", {"scene.json": b"old", "extra.txt": b"1"})
    commit(tmp_path, "x", {"scene.json": b"new"})
    assert {p.name for p in tmp_path.iterdir()} == {"x"}
    assert [p.name for p in (tmp_path / "x").iterdir()] == ["scene.json"]
    assert (tmp_path / "x" / "scene.json").read_bytes() == b"new"


def test_job_key_changes_with_any_input():
    base = Job(id="x", text="a bed")
    assert base.key() == Job(id="x", text="a bed").key()
    assert (
        len(
            {
                base.key(),
                Job(id="x", text="a bed", seed=1).key(),
                Job(id="x", text="two beds").key(),
                Job(id="x", text="a bed", options={"use_solver": False}).key(),
            }
        )
        == 4
    )


def test_seeds_expand_into_one_job_per_seed(tmp_path):
    f = _write_jobs(tmp_path / "j.jsonl", [{"id": "a", "text": "x", "seeds": 3}, {"text": "y", "seeds": [5, 7]}])
    assert [(j.id, j.seed) for j in read_jobs(f)] == [
        ("a-s0", 0),
        ("a-s1", 1),
        ("a-s2", 2),
        ("scene_00002-s5", 5),
        ("scene_00002-s7", 7),
    ]


def test_bad_jobs_files(tmp_path):
    cases = {
        "empty.jsonl": "\n",
        "notjson.jsonl": "{nope\n",
        "dup.jsonl": '{"id":"a","text":"x"}\n{"id":"a","text":"y"}\n',
        "badid.jsonl": '{"id":"../up","text":"x"}\n',
        "extra.jsonl": '{"text":"x","colour":1}\n',
        "option.jsonl": '{"text":"x","options":{"use_magic":true}}\n',
        "both.jsonl": '{"text":"x","seed":1,"seeds":[1]}\n',
        "dupseed.jsonl": '{"text":"x","seeds":[1,1]}\n',
    }
    for name, content in cases.items():
        f = tmp_path / name
        f.write_text(content)
        with pytest.raises(InputError, match=r"^(jobs file|.*:\d+: )"):
            read_jobs(f)


def test_bad_dask_address_is_a_clean_input_error(tmp_path):
    jobs = _small_jobs(tmp_path)
    r = runner.invoke(app, ["batch", str(jobs), "-o", str(tmp_path / "o"), "--dask", "nonsense"])
    assert r.exit_code == 2 and "error: --dask takes local" in r.output
    assert not (tmp_path / "o").exists()


def test_process_pool_gives_the_same_scenes_as_in_process(tmp_path):
    from concurrent.futures import ProcessPoolExecutor

    jobs = [
        Job(id=f"j{k}", text="a living room with a sofa and a coffee table", seed=k, options=LIGHT) for k in range(2)
    ]
    with ProcessPoolExecutor(max_workers=2) as ex:
        pooled = run_batch(jobs, tmp_path / "pool", ex)
    local = run_batch(jobs, tmp_path / "local")
    assert pooled.done == local.done == 2
    for k in range(2):
        assert (tmp_path / "pool" / f"j{k}" / "scene.json").read_text() == (
            tmp_path / "local" / f"j{k}" / "scene.json"
        ).read_text()

from __future__ import annotations

import json

from typer.testing import CliRunner

from hsm.batch import Job, read_jobs
from hsm.cli import app
from hsm.scene import Scene

runner = CliRunner()


def test_batch_runs_caches_and_reports_failures(tmp_path):
    jobs = tmp_path / "jobs.jsonl"
    jobs.write_text("\n".join([
        json.dumps({"id": "a", "text": "a bedroom with a bed", "seed": 1}),
        json.dumps({"id": "b", "text": "a kitchen with a refrigerator",
                    "room": {"vertices": [[0, 0], [0, 3], [3, 3], [3, 0]], "height": 2.6}}),
        json.dumps({"id": "bad", "text": "a bed", "room": {"vertices": [[0, 0], [1, 0]], "height": 2.6}}),
    ]) + "\n")
    out = tmp_path / "out"
    r = runner.invoke(app, ["batch", str(jobs), "-o", str(out)])
    assert r.exit_code == 1  # one job failed
    summary = [json.loads(x) for x in (out / "batch_summary.jsonl").read_text().splitlines()]
    assert [(s["id"], s["status"]) for s in summary] == [("a", "done"), ("b", "done"), ("bad", "failed")]
    assert "at least 3 vertices" in summary[2]["error"]
    assert not (out / "bad").exists()
    assert Scene.load(out / "a" / "scene.json").seed == 1
    assert Scene.load(out / "b" / "scene.json").room.height == 2.6
    before = (out / "a" / "scene.json").stat().st_mtime_ns
    r2 = runner.invoke(app, ["batch", str(jobs), "-o", str(out)])
    statuses = {json.loads(x)["id"]: json.loads(x)["status"]
                for x in (out / "batch_summary.jsonl").read_text().splitlines()}
    assert statuses == {"a": "cached", "b": "cached", "bad": "failed"}
    assert (out / "a" / "scene.json").stat().st_mtime_ns == before
    assert r2.exit_code == 1


def test_job_key_changes_with_any_input():
    base = Job(id="x", text="a bed")
    assert base.key() == Job(id="x", text="a bed").key()
    assert len({base.key(), Job(id="x", text="a bed", seed=1).key(), Job(id="x", text="two beds").key(),
                Job(id="x", text="a bed", options={"use_solver": False}).key()}) == 4


def test_bad_jobs_files(tmp_path):
    import pytest

    from hsm.errors import InputError

    cases = {"empty.jsonl": "\n", "notjson.jsonl": "{nope\n", "dup.jsonl": '{"id":"a","text":"x"}\n{"id":"a","text":"y"}\n',
             "badid.jsonl": '{"id":"../up","text":"x"}\n', "extra.jsonl": '{"text":"x","colour":1}\n'}
    for name, content in cases.items():
        f = tmp_path / name
        f.write_text(content)
        with pytest.raises(InputError):
            read_jobs(f)


def test_process_pool_gives_the_same_scenes_as_in_process(tmp_path):
    from concurrent.futures import ProcessPoolExecutor

    from hsm.batch import run_jobs

    jobs = [Job(id=f"j{k}", text="a living room with a sofa and a coffee table", seed=k) for k in range(2)]
    with ProcessPoolExecutor(max_workers=2) as ex:
        pooled = sorted(run_jobs(jobs, tmp_path / "pool", ex), key=lambda r: r.id)
    local = list(run_jobs(jobs, tmp_path / "local"))
    assert [r.status for r in pooled] == ["done", "done"] and [r.status for r in local] == ["done", "done"]
    for k in range(2):
        assert (tmp_path / "pool" / f"j{k}" / "scene.json").read_text() == \
            (tmp_path / "local" / f"j{k}" / "scene.json").read_text()

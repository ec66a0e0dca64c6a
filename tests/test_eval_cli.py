"""`hsm eval` end to end: table, JSON, eval.json per scene, one-line errors."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hsm.cli import app
from hsm.evaluate.fixtures import box_object, box_scene

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared"


def _write(tmp_path: Path, name: str, objects) -> Path:
    d = tmp_path / name
    d.mkdir()
    box_scene(objects, text=f"scene {name}").save(d / "scene.json")
    return d


def _no_nan(x) -> bool:
    if isinstance(x, float):
        return not math.isnan(x)
    if isinstance(x, dict):
        return all(_no_nan(v) for v in x.values())
    if isinstance(x, list):
        return all(_no_nan(v) for v in x)
    return True


def test_eval_table_json_and_files(tmp_path):
    a = _write(tmp_path, "a", [box_object("x", "box", (1.0, 0, 1.0), (1, 1, 1)),
                               box_object("y", "box", (1.5, 0, 1.0), (1, 1, 1))])
    b = _write(tmp_path, "b", [])
    anns = tmp_path / "ann.jsonl"
    anns.write_text(json.dumps({"id": "a", "text": "", "counts": [["eq", "2", "box"]]}) + "\n")
    r = CliRunner().invoke(app, ["eval", str(a), str(b), "--annotations", str(anns), "--json",
                                 "-o", str(tmp_path / "sum.json")])
    assert r.exit_code == 0, r.output
    data = json.loads(r.output)
    agg = data["aggregate"]
    assert agg["scenes"] == 2 and agg["COL_ob"] == 100.0 and agg["COL_sc"] == 50.0 and agg["CNT"] == 100.0
    assert agg["annotated_scenes"] == 1
    assert _no_nan(data)
    assert json.loads((tmp_path / "sum.json").read_text()) == data
    per = json.loads((a / "eval.json").read_text())
    assert per["details"]["collisions"] == {"x": ["y"], "y": ["x"]}
    assert "no annotation" in json.loads((b / "eval.json").read_text())["note"]
    r = CliRunner().invoke(app, ["eval", str(a)])
    assert r.exit_code == 0 and "COL_ob" in r.output and "ALL" in r.output


@pytest.mark.parametrize("args, msg", [
    (["eval", "NOPE"], "no scene.json"),
    (["eval", "SCENE", "--annotations", "MISSING.jsonl"], "annotation file not found"),
])
def test_eval_errors_are_one_line(tmp_path, args, msg):
    d = _write(tmp_path, "s", [])
    args = [str(tmp_path / "nope") if x == "NOPE" else str(d) if x == "SCENE" else
            str(tmp_path / x) if x.endswith(".jsonl") else x for x in args]
    r = CliRunner().invoke(app, args)
    assert r.exit_code == 2
    assert msg in r.output and r.output.strip().count("\n") == 0


def test_generated_dev_scene_exports_and_evaluates(tmp_path):
    dev = SHARED / "prompts" / "dev_scenes.jsonl"
    if not dev.is_file():
        pytest.skip("shared dev prompts are not available")
    import hsm
    from hsm.export import write_outputs

    first = json.loads(dev.read_text().splitlines()[0])
    d = tmp_path / first["id"]
    write_outputs(hsm.generate(first["text"], seed=0), d)
    r = CliRunner().invoke(app, ["eval", str(d), "--annotations", str(dev), "--json"])
    assert r.exit_code == 0, r.output
    agg = json.loads(r.output)["aggregate"]
    assert agg["annotated_scenes"] == 1 and agg["n_specs"]["CNT"] == len(first["counts"])
    r = CliRunner().invoke(app, ["export-sceneeval", str(d), "-o", str(tmp_path / "se")])
    assert r.exit_code == 0, r.output
    state = json.loads((tmp_path / "se" / "input" / "HSM" / "scene_0.json").read_text())
    assert len(state["scene"]["object"]) == agg["objects"]


def test_unwritable_scene_folder_is_a_one_line_error(tmp_path):
    import os

    d = _write(tmp_path, "ro", [])
    os.chmod(d, 0o500)
    try:
        if os.access(d, os.W_OK):
            pytest.skip("running with permissions that ignore read-only folders")
        r = CliRunner().invoke(app, ["eval", str(d)])
        assert r.exit_code == 2 and "cannot write" in r.output and r.output.strip().count("\n") == 0
    finally:
        os.chmod(d, 0o700)

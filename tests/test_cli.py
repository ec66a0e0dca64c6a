"""CLI: happy path and every bad input of the foundation issue."""

from __future__ import annotations

import io
import json
import struct
import subprocess
import sys

import pytest
import trimesh
from PIL import Image
from typer.testing import CliRunner

from hsm.cli import app
from hsm.scene import Scene

runner = CliRunner()
TEXT = "A living room with a sofa against the wall, a coffee table, a TV stand and a floor lamp."


def _glb_json(data: bytes) -> dict:
    (length,) = struct.unpack("<I", data[12:16])
    return json.loads(data[20:20 + length])


def test_generate_happy_path_subprocess(tmp_path):
    out = tmp_path / "scene"
    proc = subprocess.run([sys.executable, "-m", "hsm.cli", "generate", TEXT, "-o", str(out), "--seed", "2"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in out.iterdir()) == ["hsm.log", "scene.glb", "scene.json", "top.png", "views.png"]
    log = (out / "hsm.log").read_text()
    assert "plan: room type living room" in log
    assert "hsm.render: rendered corner,corner2,top" in log  # the renderer used is named in the log
    scene = Scene.load(out / "scene.json")
    cats = {o.category for o in scene.objects}
    assert {"sofa", "coffee_table", "tv_stand", "floor_lamp"} <= cats
    glb = (out / "scene.glb").read_bytes()
    nodes = {n["name"]: n for n in _glb_json(glb)["nodes"] if "name" in n}
    for o in scene.objects:
        assert nodes[o.id]["extras"]["category"] == o.category
        assert nodes[o.id]["extras"]["description"] == o.description
    loaded = trimesh.load(io.BytesIO(glb), file_type="glb", force="scene")
    assert all(o.id in loaded.graph.nodes for o in scene.objects)
    img = Image.open(out / "top.png")
    assert img.size[0] > 300 and img.size[1] > 300
    assert not list(out.glob(".*tmp"))  # no temporary files left behind


def test_generate_with_room_file(tmp_path):
    room = tmp_path / "room.json"
    room.write_text(json.dumps({"vertices": [[0, 0], [0, 5], [3, 5], [3, 2.5], [6, 2.5], [6, 0]], "height": 2.8,
                                "doors": [{"wall": 0, "position": 1.0, "width": 0.9, "height": 2.0}],
                                "windows": [{"wall": 4, "position": 1.2, "width": 1.0, "height": 1.2,
                                             "sill": 0.9}]}))
    out = tmp_path / "o"
    r = runner.invoke(app, ["generate", "a bedroom with a bed and a wardrobe", "-o", str(out), "--room", str(room)])
    assert r.exit_code == 0, r.output
    scene = Scene.load(out / "scene.json")
    assert scene.room.height == 2.8 and len(scene.room.vertices) == 6


BAD_ROOMS = {
    "not_json.json": "{vertices: nope",
    "two_vertices.json": json.dumps({"vertices": [[0, 0], [1, 0]], "height": 2.5}),
    "bowtie.json": json.dumps({"vertices": [[0, 0], [4, 0], [0, 3], [4, 3]], "height": 2.5}),
    "degenerate.json": json.dumps({"vertices": [[0, 0], [2, 0], [4, 0]], "height": 2.5}),
    "door_off_wall.json": json.dumps({"vertices": [[0, 0], [4, 0], [4, 3], [0, 3]], "height": 2.5,
                                      "doors": [{"center": [2, 1.5]}]}),
    "zero_height.json": json.dumps({"vertices": [[0, 0], [4, 0], [4, 3], [0, 3]], "height": 0}),
    "binary.json": b"\xff\xfe\x00garbage",
}


@pytest.mark.parametrize("name", sorted(BAD_ROOMS))
def test_bad_room_files_fail_cleanly(tmp_path, name):
    room = tmp_path / name
    content = BAD_ROOMS[name]
    room.write_bytes(content if isinstance(content, bytes) else content.encode())
    out = tmp_path / "out"
    r = runner.invoke(app, ["generate", "a bed", "-o", str(out), "--room", str(room)])
    assert r.exit_code == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ")
    assert not out.exists()


@pytest.mark.parametrize("text", ["", "   ", "\n\t "])
def test_empty_text_fails_cleanly(tmp_path, text):
    out = tmp_path / "out"
    r = runner.invoke(app, ["generate", text, "-o", str(out)])
    assert r.exit_code == 2
    assert r.stderr.strip() == "error: the scene description is empty"
    assert not out.exists()


def test_missing_room_file(tmp_path):
    out = tmp_path / "out"
    r = runner.invoke(app, ["generate", "a bed", "-o", str(out), "--room", str(tmp_path / "nope.json")])
    assert r.exit_code == 2 and "room file not found" in r.stderr and not out.exists()


def test_output_path_is_an_existing_file(tmp_path):
    f = tmp_path / "taken"
    f.write_text("keep me")
    r = runner.invoke(app, ["generate", "a bed", "-o", str(f)])
    assert r.exit_code == 2 and "exists and is not a directory" in r.stderr
    assert f.read_text() == "keep me"


def test_bad_input_subprocess_exit_status(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "hsm.cli", "generate", " ", "-o", str(tmp_path / "x")],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["error: the scene description is empty"]
    assert proc.stdout == ""


def test_plan_json_shape():
    r = runner.invoke(app, ["plan", "a bedroom with two nightstands and a bed", "--json"])
    assert r.exit_code == 0
    data = json.loads(r.stdout)
    assert set(data) == {"room_type", "objects", "relations"}
    names = {o["name"]: o for o in data["objects"]}
    assert names["nightstand"]["amount"] == 2 and names["bed"]["kind"] == "floor"

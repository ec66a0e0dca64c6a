"""`hsm view`: the server's routes, the vendored three.js, and the page itself in headless Chromium."""

from __future__ import annotations

import io
import json
import re
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from hsm.cli import app
from hsm.errors import InputError
from hsm.viewer import THREE_VERSION, ViewerServer, find_scenes
from hsm.viewer.server import _static_root

runner = CliRunner()


def _get(url: str) -> tuple[int, bytes, str]:
    try:
        with urllib.request.urlopen(url, timeout=10) as r:
            return r.status, r.read(), r.headers.get("Content-Type", "")
    except urllib.error.HTTPError as e:
        return e.code, b"", ""


@pytest.fixture()
def batch_dir(bedroom_dir, tmp_path) -> Path:
    root = tmp_path / "batch"
    for name in ("b_second", "a_first"):
        shutil.copytree(bedroom_dir, root / name)
    (root / "not_a_scene").mkdir()
    return root


def test_server_routes_and_confinement(bedroom_dir):
    with ViewerServer(bedroom_dir, 0).start() as srv:
        assert srv.url.startswith("http://127.0.0.1:")
        status, body, ctype = _get(srv.url)
        assert status == 200 and ctype.startswith("text/html")
        assert b"/static/vendor/three/build/three.module.js" in body
        status, body, ctype = _get(srv.url + "static/vendor/three/build/three.core.js")
        assert status == 200 and ctype.startswith("text/javascript")
        assert f"REVISION = '{THREE_VERSION.split('.')[1]}'".encode() in body
        listing = json.loads(_get(srv.url + "api/scenes")[1])
        assert listing["mode"] == "scene" and listing["three"] == THREE_VERSION
        (s,) = listing["scenes"]
        assert s["objects"] == len(json.loads((bedroom_dir / "scene.json").read_text())["objects"])
        assert s["thumbnail"] == f"/scene/{s['name']}/views.png"
        status, glb, ctype = _get(srv.url + f"scene/{s['name']}/scene.glb")
        assert status == 200 and glb[:4] == b"glTF" and ctype == "model/gltf-binary"
        for bad in (
            "static/../../cli.py",
            "static/%2e%2e/%2e%2e/cli.py",
            f"scene/{s['name']}/hsm.log",
            f"scene/{s['name']}/../scene.json",
            "scene/nope/scene.json",
            "api/other",
            "etc/passwd",
        ):
            assert _get(srv.url + bad)[0] == 404, bad


def test_batch_folder_lists_scenes_with_thumbnails(batch_dir):
    assert list(find_scenes(batch_dir)) == ["a_first", "b_second"]
    with ViewerServer(batch_dir, 0).start() as srv:
        listing = json.loads(_get(srv.url + "api/scenes")[1])
        assert listing["mode"] == "batch"
        assert [s["name"] for s in listing["scenes"]] == ["a_first", "b_second"]
        for s in listing["scenes"]:
            status, png, _ = _get(srv.url + s["thumbnail"].lstrip("/"))
            assert status == 200 and png[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_folders(tmp_path):
    with pytest.raises(InputError, match="not a folder"):
        find_scenes(tmp_path / "missing")
    with pytest.raises(InputError, match="no scene.json"):
        find_scenes(tmp_path)
    r = runner.invoke(app, ["view", str(tmp_path), "--no-browser"])
    assert r.exit_code == 2 and r.output.startswith("error: no scene.json")
    r = runner.invoke(app, ["view", str(tmp_path), "--port", "70000", "--no-browser"])
    assert r.exit_code == 2 and "--port" in r.output


def test_vendored_three_is_complete_and_licensed():
    root = _static_root() / "vendor" / "three"
    assert "MIT License" in (root / "LICENSE").read_text()
    assert THREE_VERSION in (root / "VERSION.md").read_text()
    files = sorted(p.relative_to(root).as_posix() for p in root.rglob("*.js"))
    assert files == [
        "build/three.core.js",
        "build/three.module.js",
        "examples/jsm/controls/OrbitControls.js",
        "examples/jsm/loaders/GLTFLoader.js",
        "examples/jsm/utils/BufferGeometryUtils.js",
        "examples/jsm/utils/SkeletonUtils.js",
    ]
    for f in files:  # every module import resolves to a vendored file or to the import map's bare "three"
        for spec in re.findall(r"^\s*(?:import|export)\s[^;]*?from\s+'([^']+)'", (root / f).read_text(), re.M):
            assert spec == "three" or (root / f).parent.joinpath(spec).resolve().is_file(), (f, spec)
    page = (_static_root() / "index.html").read_text()
    assert not re.search(r"(src|href)=\"(https?:)?//", page)  # nothing fetched from elsewhere


# --- the page in a real browser ----------------------------------------------------------------


def _chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_viewer_in_headless_chromium(bedroom_dir, batch_dir):
    browser_path = _chromium()
    if browser_path is None:
        pytest.skip("no chromium browser installed (Debian: apt-get install chromium; .ci/run installs it)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed (pip install -e .[dev])")
    port = _free_port()
    proc = subprocess.Popen(
        [sys.executable, "-m", "hsm.cli", "view", str(bedroom_dir), "--port", str(port), "--no-browser"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    batch = ViewerServer(batch_dir, 0).start()
    try:
        line = proc.stdout.readline() if proc.stdout else ""
        failed = proc.stderr.read() if proc.stderr and proc.poll() is not None else ""
        assert f"http://127.0.0.1:{port}/" in line, (line, failed)
        with sync_api.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=browser_path, args=["--no-sandbox"])
            page = browser.new_page(viewport={"width": 1000, "height": 700})
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(f"http://127.0.0.1:{port}/")
            page.wait_for_function(
                "window.hsmViewer && (window.hsmViewer.ready || window.hsmViewer.error)", timeout=90_000
            )
            assert page.evaluate("window.hsmViewer.error") is None and not errors, errors
            page.wait_for_timeout(300)  # a few frames
            shot = np.asarray(Image.open(io.BytesIO(page.locator("#view").screenshot())).convert("RGB"))
            colours = len(np.unique(shot.reshape(-1, 3), axis=0))
            background = np.all(np.abs(shot.astype(int) - [244, 244, 241]) <= 2, axis=2).mean()
            assert colours > 200 and background < 0.9, (colours, background)  # the scene is drawn, not blank

            scene = json.loads((bedroom_dir / "scene.json").read_text())
            objects = page.evaluate("window.hsmViewer.objects()")
            assert sorted(o["id"] for o in objects) == sorted(o["id"] for o in scene["objects"])
            # from above, with small objects and ceiling lamps hidden, the bed's centre is the bed
            page.evaluate(
                "hsmViewer.setLevel('small', false); hsmViewer.setLevel('ceiling', false);hsmViewer.setView('top')"
            )
            bed = next(o for o in page.evaluate("window.hsmViewer.objects()") if o["id"] == "bed_0")
            assert bed["onScreen"] and bed["visible"]
            picked = page.evaluate("([x, y]) => window.hsmViewer.pick(x, y)", bed["screen"])
            assert picked["id"] == "bed_0" and picked["category"] == "bed"
            assert picked["support"] == {"region": "floor", "parent": None}
            # a real click on an object's centre selects it and fills the info panel
            page.evaluate("hsmViewer.select(null)")
            box = page.locator("#view").bounding_box()
            page.mouse.click(box["x"] + bed["screen"][0], box["y"] + bed["screen"][1])
            assert page.evaluate("window.hsmViewer.selected") == "bed_0"
            assert "bed_0" in page.locator("#info").inner_text()
            assert page.evaluate("hsmViewer.pick(2, 2)") is None  # background
            # first-person walk: eye height, W moves forward
            page.evaluate("hsmViewer.startWalk()")
            before = page.evaluate("hsmViewer.camera()")
            assert before["walking"] and abs(before["position"][1] - 1.6) < 1e-6
            page.keyboard.down("w")
            page.wait_for_function(  # held down until it has walked 10 cm (frame rate varies in CI)
                "([x, z]) => Math.hypot(hsmViewer.camera().position[0] - x, hsmViewer.camera().position[2] - z) > 0.1",
                arg=[before["position"][0], before["position"][2]],
                timeout=30_000,
            )
            page.keyboard.up("w")
            after = page.evaluate("hsmViewer.camera()")
            step = np.subtract(after["position"], before["position"])
            assert abs(step[1]) < 1e-9 and float(np.dot(step, before["direction"])) > 0.05  # forward, at eye height
            page.keyboard.press("Escape")
            assert not page.evaluate("hsmViewer.camera()")["walking"]
            page.evaluate("hsmViewer.setShell(false)")
            assert page.evaluate("hsmViewer.levels") == {"floor": True, "wall": True, "ceiling": False, "small": False}

            page.goto(batch.url)
            page.wait_for_function("window.hsmViewer && window.hsmViewer.ready", timeout=90_000)
            assert page.evaluate("hsmViewer.scene") == "a_first"
            assert page.locator("#scene-list li").count() == 2
            page.wait_for_function("[...document.querySelectorAll('#scene-list img')].every(i => i.naturalWidth > 0)")
            page.locator("#scene-list li").nth(1).click()
            page.wait_for_function("window.hsmViewer.ready && window.hsmViewer.scene === 'b_second'")
            browser.close()
    finally:
        batch.close()
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        time.sleep(0)

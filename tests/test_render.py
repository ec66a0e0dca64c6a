"""Shaded renders: views.png, `hsm render`, the cut-away walls, the GL renderer and its ray-cast fallback."""

from __future__ import annotations

import io
import logging

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from hsm.cli import app
from hsm.errors import InputError
from hsm.render import gl, parse_size, parse_views, render_scene
from hsm.render.cameras import cut_walls, view_direction
from hsm.render.geometry import STUB_HEIGHT, build_render_mesh, select
from hsm.render.sheet import CAPTION_H, GAP, render_views

runner = CliRunner()


def _gl_or_skip() -> None:
    try:
        gl.context()
    except gl.GLUnavailable as e:
        pytest.skip(f"no OpenGL context here ({e}); the ray-cast fallback is tested on its own")


def test_views_png_is_written_and_deterministic(bedroom_scene, bedroom_dir):
    img = Image.open(bedroom_dir / "views.png")
    assert img.size == (800 + GAP + 800 + GAP + 600, 600 + CAPTION_H)  # two corner views and a square top view
    again = render_scene(bedroom_scene).png()
    assert again == (bedroom_dir / "views.png").read_bytes()  # same scene, same bytes
    px = np.asarray(img.convert("RGB"))[CAPTION_H:, :800]
    assert len(np.unique(px.reshape(-1, 3), axis=0)) > 500  # shaded, not flat or blank


def test_near_walls_are_cut_and_every_piece_of_furniture_is_seen(bedroom_scene):
    rm = build_render_mesh(bedroom_scene)
    views, items, _name = render_views(bedroom_scene, views=("corner", "corner2", "top"), size=(320, 240), mesh=rm)
    room = bedroom_scene.room
    seen: set[str] = set()
    for v in views:
        cut = cut_walls(room, view_direction(v.name, room))
        assert (v.name == "top") == (not cut)
        if v.name != "top":
            assert len(cut) == 2 and len(cut) < len(room.walls())  # the two walls nearest the camera
            geom = select(rm, cut)
            cut_tris = np.array([items[i].kind == "wall" and items[i].wall in cut for i in geom.item])
            assert cut_tris.any() and geom.positions[cut_tris][:, :, 1].max() <= STUB_HEIGHT + 1e-6
            # nothing hangs on a wall that is cut away
            shown = {items[i].name for i in np.unique(v.item[v.item >= 0])}
            assert not any(
                items[k].level == "wall" and items[k].wall in cut and items[k].name in shown for k in range(len(items))
            )
        ids, counts = np.unique(v.item[v.item >= 0], return_counts=True)
        seen |= {items[i].name for i, c in zip(ids, counts, strict=True) if c >= 20}
        if v.name == "top":
            assert not any(items[i].level == "ceiling" for i in ids)  # the top view looks under the lamps
    big = {o.id for o in bedroom_scene.objects if o.level in ("floor", "wall") and o.category != "rug"}
    assert big <= seen, f"hidden in every view: {sorted(big - seen)}"


def test_ray_cast_fallback_draws_what_gl_draws(bedroom_scene):
    _gl_or_skip()
    rm = build_render_mesh(bedroom_scene)
    a, _items, name_gl = render_views(bedroom_scene, views=("corner",), size=(200, 150), renderer="gl", mesh=rm)
    b, _items, name_rc = render_views(bedroom_scene, views=("corner",), size=(200, 150), renderer="raycast", mesh=rm)
    assert name_gl.startswith("moderngl") and name_rc.startswith("embree")
    agree = float(np.mean(a[0].item == b[0].item))
    assert agree > 0.95, agree  # same cameras, same geometry: the id buffers match up to edge pixels
    diff = np.abs(a[0].rgb.astype(int) - b[0].rgb.astype(int))[a[0].item == b[0].item]
    assert float(np.median(diff)) < 12  # and the shading is the same light rig


def test_falls_back_to_ray_cast_without_gl(bedroom_scene, monkeypatch, caplog):
    monkeypatch.setattr(gl, "_STATE", {"error": "no EGL context (simulated)"})
    monkeypatch.delenv("HSM_RENDERER", raising=False)
    with caplog.at_level(logging.INFO, logger="hsm.render"):
        res = render_scene(bedroom_scene, views=("top",), size=(160, 120))
    assert res.renderer.startswith("embree ray cast")
    assert "OpenGL renderer not available (no EGL context (simulated))" in caplog.text
    assert "with embree ray cast" in caplog.text
    with pytest.raises(InputError, match="OpenGL renderer is not available"):
        render_scene(bedroom_scene, views=("top",), size=(160, 120), renderer="gl")


def test_view_and_size_parsing():
    assert parse_views("corner, top") == ("corner", "top")
    assert parse_size("1600x1200") == (1600, 1200)
    for bad in ("", "side", "corner,,x"):
        with pytest.raises(InputError):
            parse_views(bad)
    for bad in ("1600", "10x10", "axb", "1600x99999"):
        with pytest.raises(InputError):
            parse_size(bad)


def test_render_cli(bedroom_dir, tmp_path):
    out = tmp_path / "r.png"
    r = runner.invoke(
        app, ["render", str(bedroom_dir), "-o", str(out), "--views", "corner,front", "--size", "320x240", "--labels"]
    )
    assert r.exit_code == 0, r.output
    assert "wrote" in r.output and "px" in r.output
    assert Image.open(io.BytesIO(out.read_bytes())).size == (320 + GAP + 320, 240 + CAPTION_H)
    one = tmp_path / "one.png"
    r = runner.invoke(
        app,
        ["render", str(bedroom_dir), "-o", str(one), "--views", "corner", "--size", "400x300", "--renderer", "raycast"],
    )
    assert r.exit_code == 0, r.output
    assert "embree" in r.output and Image.open(one).size == (400, 300)  # one view: no caption strip
    for args in (["--views", "side"], ["--size", "big"], ["-o", str(tmp_path / "r.jpg")], ["--renderer", "vulkan"]):
        target = ["-o", str(tmp_path / "bad.png")] if "-o" not in args else []
        r = runner.invoke(app, ["render", str(bedroom_dir), *target, *args])
        assert r.exit_code == 2 and r.output.startswith("error: ") and len(r.output.strip().splitlines()) == 1
    r = runner.invoke(app, ["render", str(tmp_path / "nope"), "-o", str(tmp_path / "bad.png")])
    assert r.exit_code == 2 and "no scene.json" in r.output
    assert not (tmp_path / "bad.png").exists() and not (tmp_path / "r.jpg").exists()


def test_generate_no_views(tmp_path):
    room = tmp_path / "room.json"
    room.write_text('{"vertices": [[0, 0], [0, 3], [3, 3], [3, 0]], "height": 2.5}')
    out = tmp_path / "o"
    r = runner.invoke(
        app, ["generate", "a bedroom with a bed", "-o", str(out), "--room", str(room), "--no-views", "--no-extra", "-q"]
    )
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in out.iterdir()) == ["hsm.log", "scene.glb", "scene.json", "top.png"]


def test_forked_child_of_a_gl_process_ray_casts(bedroom_scene):
    """A process pool forked after this process drew with GL must not hang on the inherited context."""
    import multiprocessing

    _gl_or_skip()
    render_scene(bedroom_scene, views=("top",), size=(64, 48))  # this process now holds a context
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(1) as pool:
        name = pool.apply_async(_child_renderer, (bedroom_scene.to_json(),)).get(timeout=120)
    assert name.startswith("embree ray cast")


def _child_renderer(scene_json: str) -> str:
    from hsm.scene import Scene

    return render_scene(Scene.from_json(scene_json), views=("top",), size=(64, 48)).renderer

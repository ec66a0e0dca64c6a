"""Render and USD-export timings on a scene of about a hundred objects (this machine, CPU only).

    .venv/bin/python benchmarks/bench_render.py [--repeats N]

Prints the median wall time of: rebuilding the meshes, ``views.png`` (two corner views and a
top view, 800x600 each) with the OpenGL renderer (moderngl on EGL; llvmpipe without a GPU) and
with the embree ray-cast fallback, one 1600x1200 corner view, and the USD export. The target is
under 5 s per render for a 100-object scene.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

import hsm
from hsm.assets import AssetLibrary
from hsm.export.usd import write_usd
from hsm.render import render_scene
from hsm.render.geometry import build_render_mesh
from hsm.room import rectangle_room

TEXT = (
    "A living room with a large sofa, two armchairs, a coffee table with books and a vase, a bookshelf full "
    "of books, a TV stand with a TV, a dining table with four chairs, plates and cups on the table, a floor "
    "lamp, a rug, two plants, a painting and a ceiling lamp."
)


def _median(fn, repeats: int) -> tuple[tuple[float, float], object]:
    """Median wall and process CPU seconds (all threads, llvmpipe's included) of ``repeats`` calls."""
    wall, cpu, out = [], [], None
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return (statistics.median(wall), statistics.median(cpu)), out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    scene = hsm.generate(TEXT, room=rectangle_room(7.0, 6.0, room_type="living room"), seed=0)
    n, small = len(scene.objects), sum(o.level == "small" for o in scene.objects)
    rows = []
    t, _ = _median(lambda: build_render_mesh(scene, AssetLibrary()), 1)
    rows.append(("meshes rebuilt (cold asset library)", t, ""))
    lib = AssetLibrary()
    rm = build_render_mesh(scene, lib)
    tris = len(rm.positions)
    t, res = _median(lambda: render_scene(scene, lib, renderer="gl"), args.repeats)
    rows.append(("views.png, OpenGL", t, res.renderer))  # type: ignore[attr-defined]
    t, res = _median(lambda: render_scene(scene, lib, renderer="raycast"), max(1, args.repeats // 2))
    rows.append(("views.png, embree ray cast", t, res.renderer))  # type: ignore[attr-defined]
    t, res = _median(
        lambda: render_scene(scene, lib, views=("corner",), size=(1600, 1200), renderer="gl"), args.repeats
    )
    rows.append(("corner 1600x1200, OpenGL", t, res.renderer))  # type: ignore[attr-defined]
    with tempfile.TemporaryDirectory() as d:
        t, _ = _median(lambda: write_usd(scene, Path(d) / "scene.usdc", lib), max(1, args.repeats // 2))
    rows.append(("USD export (.usdc, colliders, masses)", t, ""))
    print(
        f"scene: {n} objects ({small} small), {tris} triangles; load average {os.getloadavg()[0]:.1f} "
        f"on {os.cpu_count()} CPUs; median of {args.repeats} (ray cast and USD: {max(1, args.repeats // 2)})"
    )
    print("(CPU s: process CPU time over all threads; on a shared machine the wall time follows the load)")
    print(f"| {'step':40s} | {'wall s':>7s} | {'CPU s':>6s} | renderer")
    print(f"|{'-' * 42}|{'-' * 9}|{'-' * 8}|{'-' * 40}")
    for name, (wall, cpu), who in rows:
        print(f"| {name:40s} | {wall:7.2f} | {cpu:6.2f} | {who}")


if __name__ == "__main__":
    main()

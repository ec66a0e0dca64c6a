"""Shaded views of a scene side by side on one image (``views.png``, ``hsm render``).

Each view is drawn by the OpenGL renderer when a headless context can be made
(:mod:`hsm.render.gl`), else by the embree ray cast (:mod:`hsm.render.raycast`);
the renderer used is logged on the ``hsm.render`` logger. GL views are drawn at
twice the size and averaged down (anti-aliasing); objects get a thin darker
outline from the item buffer so neighbours stay apart.
"""

from __future__ import annotations

import io
import logging
import os
import time
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ..assets import AssetLibrary
from ..errors import InputError
from ..scene import Scene
from . import gl, lights, raycast
from .cameras import CAPTIONS, VIEW_NAMES, Camera, cut_walls, fit_camera, view_direction
from .geometry import Item, RenderMesh, ViewGeometry, build_render_mesh, select
from .post import outline_keys

log = logging.getLogger("hsm.render")

Renderer = Literal["auto", "gl", "raycast"]
DEFAULT_VIEWS = ("corner", "corner2", "top")
DEFAULT_SIZE = (800, 600)
MAX_SIZE = 4096
CAPTION_H = 22
GAP = 8


@dataclass
class ViewImage:
    """One rendered view: pixels, the item under each pixel and the camera."""

    name: str
    rgb: np.ndarray
    """``(H, W, 3)`` uint8."""
    item: np.ndarray
    """``(H, W)`` int32 index into :attr:`RenderResult.items`; -1 for background."""
    camera: Camera


@dataclass
class RenderResult:
    image: Image.Image
    renderer: str
    """What drew it, e.g. ``moderngl 5.13.0, EGL, llvmpipe (...)``."""
    seconds: float
    views: list[ViewImage] = field(default_factory=list)
    items: list[Item] = field(default_factory=list)

    def png(self) -> bytes:
        buf = io.BytesIO()
        self.image.save(buf, format="PNG", optimize=False)
        return buf.getvalue()


def parse_views(text: str) -> tuple[str, ...]:
    """``"corner,top"`` -> ``("corner", "top")``; unknown names are an :class:`InputError`."""
    names = tuple(v.strip() for v in text.split(",") if v.strip())
    bad = [v for v in names if v not in VIEW_NAMES]
    if not names or bad:
        raise InputError(f"--views must be a comma-separated list of {', '.join(VIEW_NAMES)}, got {text!r}")
    return names


def parse_size(text: str) -> tuple[int, int]:
    """``"1600x1200"`` -> ``(1600, 1200)`` (each 64..4096 pixels)."""
    parts = text.lower().split("x")
    try:
        w, h = (int(p) for p in parts) if len(parts) == 2 else (0, 0)
    except ValueError:
        w, h = 0, 0
    if not (64 <= w <= MAX_SIZE and 64 <= h <= MAX_SIZE):
        raise InputError(f"--size must be WIDTHxHEIGHT with each 64..{MAX_SIZE} pixels, got {text!r}")
    return w, h


def _session(
    renderer: Renderer, casters: ViewGeometry, center: np.ndarray, radius: float
) -> gl.Session | raycast.Session:
    if renderer == "raycast":
        return raycast.Session(casters, center, radius)
    try:
        return gl.Session(casters, center, radius)
    except gl.GLUnavailable as e:
        if renderer == "gl":
            raise InputError(f"the OpenGL renderer is not available here: {e}") from None
        log.info("OpenGL renderer not available (%s); using the embree ray cast", e)
        return raycast.Session(casters, center, radius)


def render_views(
    scene: Scene,
    assets: AssetLibrary | None = None,
    views: tuple[str, ...] = DEFAULT_VIEWS,
    size: tuple[int, int] = DEFAULT_SIZE,
    renderer: Renderer | None = None,
    mesh: RenderMesh | None = None,
) -> tuple[list[ViewImage], list[Item], str]:
    """Render each named view at ``size`` (the top view is square, ``size[1]`` pixels).

    ``renderer`` defaults to ``$HSM_RENDERER`` or ``auto`` (OpenGL, else the ray cast).
    Returns the views, the items their id buffers index, and the renderer's name.
    """
    chosen = renderer or os.environ.get("HSM_RENDERER", "auto")
    if chosen not in ("auto", "gl", "raycast"):
        raise InputError(f"renderer must be auto, gl or raycast, got {chosen!r}")
    rm = mesh or build_render_mesh(scene, assets)
    casters = select(rm, cut_walls=set(), hide_levels={"ceiling"}, shell=False)
    b = rm.bounds
    center, radius = (b[0] + b[1]) / 2, float(np.linalg.norm(b[1] - b[0])) / 2 + 0.05
    keys = outline_keys(rm.items)
    out = []
    with _session(chosen, casters, center, radius) as session:  # type: ignore[arg-type]
        name_of = gl.describe() if session.name == "gl" else raycast.describe()
        for name in views:
            direction = view_direction(name, scene.room)
            cut, hide = cut_walls(scene.room, direction), {"ceiling"} if name == "top" else set()
            geom = select(rm, cut, hide)
            key_casters = select(rm, cut, hide | {"ceiling"}, shell=False)
            w, h = (size[1], size[1]) if name == "top" else size
            cam = fit_camera(name, scene.room, geom.positions if len(geom.positions) else b, w / h)
            rgb, item = session.render(geom, key_casters, cam, lights.key_direction(direction), w, h, keys)
            out.append(ViewImage(name=name, rgb=rgb, item=item, camera=cam))
    return out, rm.items, name_of


def _font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    return ImageFont.load_default(size=size)


def _labels(img: Image.Image, view: ViewImage, items: list[Item]) -> None:
    """Write each visible floor, wall or ceiling object's id at a visible pixel near its centre."""
    draw = ImageDraw.Draw(img)
    font = _font(12)
    counts = np.bincount(view.item[view.item >= 0].ravel(), minlength=len(items))
    order = sorted(
        (k for k, it in enumerate(items) if it.kind == "object" and it.level != "small" and counts[k] > 30),
        key=lambda k: (-counts[k], items[k].name),
    )
    taken: list[tuple[float, float, float, float]] = []
    for k in order:
        ys, xs = np.nonzero(view.item == k)
        cy, cx = ys.mean(), xs.mean()
        j = int(np.argmin((ys - cy) ** 2 + (xs - cx) ** 2))
        x, y = float(xs[j]), float(ys[j])
        box = draw.textbbox((x, y), items[k].name, font=font, anchor="mm")
        box = (box[0] - 3, box[1] - 2, box[2] + 3, box[3] + 2)
        if any(box[0] < t[2] and t[0] < box[2] and box[1] < t[3] and t[1] < box[3] for t in taken):
            continue
        taken.append(box)
        draw.rounded_rectangle(box, radius=3, fill=(255, 255, 255), outline=(90, 90, 90))
        draw.text((x, y), items[k].name, fill=(20, 20, 20), font=font, anchor="mm")


def compose(views: list[ViewImage], items: list[Item], labels: bool = False) -> Image.Image:
    """Views left to right, each with a caption above it when there is more than one."""
    caption = CAPTION_H if len(views) > 1 else 0
    width = sum(v.rgb.shape[1] for v in views) + GAP * (len(views) - 1)
    height = max(v.rgb.shape[0] for v in views) + caption
    sheet = Image.new("RGB", (width, height), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    font = _font(14)
    x = 0
    for v in views:
        tile = Image.fromarray(v.rgb)
        if labels:
            _labels(tile, v, items)
        sheet.paste(tile, (x, caption))
        if caption:
            draw.text((x + 6, 4), CAPTIONS[v.name], fill=(60, 60, 60), font=font)
        x += v.rgb.shape[1] + GAP
    return sheet


def render_scene(
    scene: Scene,
    assets: AssetLibrary | None = None,
    views: tuple[str, ...] = DEFAULT_VIEWS,
    size: tuple[int, int] = DEFAULT_SIZE,
    labels: bool = False,
    renderer: Renderer | None = None,
) -> RenderResult:
    """The image sheet of ``views`` (see :func:`render_views`), logged with the renderer used."""
    t0 = time.perf_counter()
    rendered, items, name = render_views(scene, assets, views, size, renderer)
    image = compose(rendered, items, labels)
    seconds = time.perf_counter() - t0
    log.info("rendered %s (%dx%d px) with %s in %.2f s", ",".join(views), image.width, image.height, name, seconds)
    return RenderResult(image=image, renderer=name, seconds=seconds, views=rendered, items=items)


def views_png(scene: Scene, assets: AssetLibrary | None = None) -> bytes:
    """``views.png`` of ``hsm generate``: two corner views and a top view."""
    return render_scene(scene, assets).png()

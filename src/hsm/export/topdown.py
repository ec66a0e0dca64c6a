"""Orthographic top-down image of a scene: walls, doors, windows and labelled objects.

Seen from above (looking down -Y) with +X to the right and +Z down the
page, as :mod:`hsm.conventions` prescribes. Each object is drawn as its
footprint with a tick on its front edge; ceiling fixtures and floor coverings are drawn see-through.
Door keep-clear zones are dashed; axes are in metres with a light grid.

Drawn with Pillow (at twice the size, then reduced: smooth edges) so that writing a scene does not
import matplotlib.
"""

from __future__ import annotations

import importlib.util
import io
import math
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from .. import categories as cats
from ..conventions import front_vector
from ..scene import Scene

LEVEL_COLORS = {"floor": "#c9a66b", "wall": "#6b8fc9", "ceiling": "#b36bc9", "small": "#5aa05a"}
_SS = 2  # supersampling factor
_MARGIN = (70, 40, 24, 56)  # left, top, right, bottom, output pixels
Font = ImageFont.FreeTypeFont | ImageFont.ImageFont


def _rgba(hex_color: str, alpha: float = 1.0) -> tuple[int, int, int, int]:
    h = hex_color.lstrip("#")
    return int(h[0:2], 16), int(h[2:4], 16), int(h[4:6], 16), int(round(alpha * 255))


@lru_cache(maxsize=1)
def _font_file() -> str | None:
    """DejaVu Sans as matplotlib ships it (found without importing matplotlib), else None."""
    spec = importlib.util.find_spec("matplotlib")
    for root in (spec.submodule_search_locations or []) if spec else []:
        path = Path(root) / "mpl-data" / "fonts" / "ttf" / "DejaVuSans.ttf"
        if path.is_file():
            return str(path)
    return None


@lru_cache(maxsize=16)
def _font(px: int) -> Font:
    """DejaVu Sans (arrows and dashes included), else Pillow's bundled scalable font."""
    path = _font_file()
    return ImageFont.truetype(path, size=px) if path else ImageFont.load_default(size=px)


def _tick_step(span: float) -> float:
    for step in (0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0):
        if span / step <= 10:
            return step
    return 100.0


class _Canvas:
    """World XZ (metres) to supersampled pixels; +Z down the page."""

    def __init__(self, x0: float, z0: float, x1: float, z1: float, plot_px: int) -> None:
        self.x0, self.z0, self.x1, self.z1 = x0, z0, x1, z1
        self.s = plot_px / max(x1 - x0, z1 - z0) * _SS
        left, top, right, bottom = (m * _SS for m in _MARGIN)
        self.left, self.top = left, top
        self.w = int(math.ceil((x1 - x0) * self.s))
        self.h = int(math.ceil((z1 - z0) * self.s))
        self.size = (left + self.w + right, top + self.h + bottom)

    def px(self, x: float, z: float) -> tuple[float, float]:
        return self.left + (x - self.x0) * self.s, self.top + (z - self.z0) * self.s

    def pts(self, xz: np.ndarray | Sequence[Sequence[float]]) -> list[tuple[float, float]]:
        return [self.px(float(p[0]), float(p[1])) for p in xz]


def _dashed(
    draw: ImageDraw.ImageDraw, pts: list[tuple[float, float]], color: tuple[int, int, int, int], width: int, dash: float
) -> None:
    for (ax, ay), (bx, by) in zip(pts, pts[1:] + pts[:1], strict=True):
        length = math.hypot(bx - ax, by - ay)
        n = max(int(length // (2 * dash)), 1)
        for i in range(n):
            t0, t1 = (2 * i) * dash / length, min((2 * i + 1) * dash / length, 1.0)
            draw.line(
                [(ax + (bx - ax) * t0, ay + (by - ay) * t0), (ax + (bx - ax) * t1, ay + (by - ay) * t1)],
                fill=color,
                width=width,
            )


def _label(
    draw: ImageDraw.ImageDraw,
    xy: tuple[float, float],
    text: str,
    font: Font,
    color: tuple[int, int, int, int],
    box: bool,
) -> None:
    x0, y0, x1, y1 = draw.textbbox(xy, text, font=font, anchor="mm")
    if box:
        pad = 2 * _SS
        draw.rounded_rectangle((x0 - pad, y0 - pad, x1 + pad, y1 + pad), radius=pad, fill=(255, 255, 255, 178))
    draw.text(xy, text, font=font, fill=color, anchor="mm")


def _axes(draw: ImageDraw.ImageDraw, cv: _Canvas, title: str) -> None:
    ink = (34, 34, 34, 255)
    font = _font(11 * _SS)
    step = _tick_step(max(cv.x1 - cv.x0, cv.z1 - cv.z0))
    x_ticks = np.arange(math.ceil(cv.x0 / step) * step, cv.x1 + 1e-9, step)
    z_ticks = np.arange(math.ceil(cv.z0 / step) * step, cv.z1 + 1e-9, step)
    left, t = cv.left, cv.top
    r, b = cv.left + cv.w, cv.top + cv.h
    for x in x_ticks:
        px, _ = cv.px(float(x), 0.0)
        draw.line([(px, t), (px, b)], fill=(176, 176, 176, 102), width=_SS // 2 or 1)
        draw.line([(px, b), (px, b + 4 * _SS)], fill=ink, width=_SS)
        draw.text((px, b + 6 * _SS), f"{x:g}", font=font, fill=ink, anchor="mt")
    for z in z_ticks:
        _, pz = cv.px(0.0, float(z))
        draw.line([(left, pz), (r, pz)], fill=(176, 176, 176, 102), width=_SS // 2 or 1)
        draw.line([(left - 4 * _SS, pz), (left, pz)], fill=ink, width=_SS)
        draw.text((left - 6 * _SS, pz), f"{z:g}", font=font, fill=ink, anchor="rm")
    draw.rectangle((left, t, r, b), outline=ink, width=_SS)
    draw.text(((left + r) / 2, b + 24 * _SS), "x (m) →", font=_font(12 * _SS), fill=ink, anchor="mt")
    draw.text(((left + r) / 2, t - 10 * _SS), title, font=_font(12 * _SS), fill=ink, anchor="mb")


def _z_label(img: Image.Image, cv: _Canvas) -> None:
    font = _font(12 * _SS)
    text = "z (m) ↓"
    _, _, r, b = font.getbbox(text)
    tile = Image.new("RGBA", (int(r) + 2, int(b) + 2), (0, 0, 0, 0))
    ImageDraw.Draw(tile).text((0, 0), text, font=font, fill=(34, 34, 34, 255))
    tile = tile.rotate(90, expand=True)
    x = 8 * _SS
    y = int(cv.top + cv.h / 2 - tile.height / 2)
    img.paste(tile, (x, y), tile)


def render_top_down(scene: Scene, size_px: int = 1000, labels: bool = True) -> bytes:
    """PNG bytes of the top-down plan (about ``size_px`` pixels on its longer side)."""
    room = scene.room
    minx, minz, maxx, maxz = room.bounds()
    span = max(maxx - minx, maxz - minz, 1.0)
    pad = 0.05 * span + 0.2
    plot_px = size_px - _MARGIN[0] - _MARGIN[2]
    cv = _Canvas(minx - pad, minz - pad, maxx + pad, maxz + pad, plot_px)
    img = Image.new("RGB", cv.size, "white")
    draw = ImageDraw.Draw(img, "RGBA")
    n_small = sum(o.level == "small" for o in scene.objects)
    _axes(draw, cv, f"{room.room_type}: {len(scene.objects)} objects ({n_small} small) — top view, +Y up")
    walls = cv.pts(room.vertices)
    draw.polygon(walls, fill=_rgba("#f4f1ea"))
    for box in room.door_clearance_boxes():
        _dashed(draw, cv.pts(list(box.exterior.coords)[:-1]), _rgba("#d0442c"), _SS, 4.0 * _SS)
    draw.line(walls + walls[:1], fill=_rgba("#333333"), width=5 * _SS, joint="curve")
    order = {"floor": 0, "wall": 1, "small": 2, "ceiling": 3}
    texts: list[tuple[tuple[float, float], str, Font, tuple[int, int, int, int], bool]] = []
    openings = []
    for o in room.openings():
        a, b = room.opening_segment(o)
        color = _rgba("#d0442c" if o.kind == "door" else "#2c8fd0")
        openings.append((cv.pts(np.stack([a, b])), color))
        mid = (a + b) / 2 + room.walls()[o.wall].inward * 0.18
        texts.append((cv.px(float(mid[0]), float(mid[1])), o.kind, _font(10 * _SS), color, False))
    for pts, color in openings:
        draw.line(pts, fill=color, width=9 * _SS)
    outline = _rgba("#222222")
    for obj in sorted(scene.objects, key=lambda o: (order[o.level], o.bottom(), o.id)):
        fp = obj.footprint()
        # ceiling fixtures and floor coverings (rugs, mats: the knowledge base says which) are see-through
        alpha = 0.35 if obj.level == "ceiling" or cats.is_floor_covering(obj.category) else 0.8
        draw.polygon(cv.pts(fp), fill=_rgba(LEVEL_COLORS[obj.level], alpha), outline=_rgba("#222222", alpha), width=_SS)
        c = fp.mean(axis=0)
        f = front_vector(obj.transform.yaw_deg)
        half = obj.dimensions[2] / 2
        tick = [(c[0] + f[0] * half * 0.5, c[1] + f[2] * half * 0.5), (c[0] + f[0] * half, c[1] + f[2] * half)]
        draw.line(cv.pts(tick), fill=outline, width=_SS)
        if labels and obj.level != "small":
            size = 8 if obj.level != "ceiling" else 7
            texts.append((cv.px(float(c[0]), float(c[1])), obj.id, _font(size * _SS), outline, True))
    for xy, text, font, color, box in texts:
        _label(draw, xy, text, font, color, box)
    _z_label(img, cv)
    out = img.reduce(_SS)
    buf = io.BytesIO()
    out.save(buf, format="PNG", optimize=False)
    return buf.getvalue()

"""Shape family ``casework``: cabinet bodies with rows of doors, drawers, glass doors, louvred doors or open niches.

One builder covers china cabinets, lockers, tool chests, safes, vanities, changing tables, medical carts,
card catalogues and chemical cabinets: the parameters say what the front looks like.

Parameters (all optional):

``rows``
    The fronts from the bottom up, one string per row: ``"KIND[:COLUMNS][*WEIGHT]"``. ``KIND`` is
    ``drawer``, ``door``, ``glass`` (a glazed door with muntins), ``vent`` (a louvred locker door),
    ``panel`` (a blank front), ``safe`` (a thick door with a dial and a handle wheel) or ``open`` (an
    open niche with a shelf board, a support region). ``WEIGHT`` is the row's share of the height.
``base``
    ``plinth`` (default), ``legs``, ``casters`` or ``none``; ``base_h`` its height in metres.
``handle``
    ``bar``, ``knob``, ``recess`` or ``none``.
``top``
    ``flat`` (default), ``stone`` (a contrasting worktop), ``crown`` (a cornice), ``clock`` (a hood with a
    clock dial, a longcase clock), ``basin`` (a worktop with a
    vessel basin and a tap: a bathroom vanity), ``pad`` (a changing pad with a guard rail), ``gallery`` (a
    rail round the top, as on a medical cart).
``sign``
    ``cross`` (a red cross), ``hazard`` (a warning triangle), ``none``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import trimesh

from .base import DARK, METAL, AnalyticRegion, Style, generator, rect
from .parts import box_span, cylinder, cylinder_z, ellipsoid, lathe, rod
from .shapes import BRIGHT, CLEAR, GOLD, RED, YELLOW, casters, cross, grille, text_lines

FRONT = 0.018
HANDLE = 0.022
_ROW = re.compile(r"^\s*(drawer|door|glass|vent|panel|safe|open)\s*(?::\s*(\d+))?\s*(?:\*\s*([0-9.]+))?\s*$")


@dataclass
class Row:
    kind: str
    columns: int
    weight: float


def parse_rows(spec, default: list[str]) -> list[Row]:
    """Rows from a list of ``"KIND[:COLUMNS][*WEIGHT]"`` strings (bad entries fall back to ``default``)."""
    items = spec if isinstance(spec, (list, tuple)) and spec else default
    out = []
    for it in items:
        m = _ROW.match(str(it).lower())
        if m is None:
            return parse_rows(default, default) if items is not default else [Row("door", 2, 1.0)]
        out.append(Row(m.group(1), max(1, min(12, int(m.group(2) or 1))), max(0.05, float(m.group(3) or 1.0))))
    return out


def _handle(kind: str, style: str, x0, x1, y0, y1, zf, zmax, color) -> list[trimesh.Trimesh]:
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    if style == "none":
        return []
    if style == "recess":
        return [
            box_span(
                (cx - min(0.05, (x1 - x0) * 0.3), y1 - 0.03, zf),
                (cx + min(0.05, (x1 - x0) * 0.3), y1 - 0.015, zf + 0.002),
                DARK,
                "recess",
            )
        ]
    if style == "knob":
        x = cx if kind == "drawer" else (x1 - 0.04 if kind == "door_l" else x0 + 0.04)
        return [cylinder_z(min(0.015, (y1 - y0) * 0.2), zf, zmax, (x, cy), color, "knob", 12)]
    if kind == "drawer":
        hw = min(0.12, (x1 - x0) * 0.3)
        hh = min(0.008, (y1 - y0) * 0.12)
        return [box_span((cx - hw, cy - hh, zf), (cx + hw, cy + hh, zmax), color, "handle")]
    hx = x1 - 0.035 if kind == "door_l" else x0 + 0.035
    hh = min(0.12, (y1 - y0) * 0.3)
    return [box_span((hx - 0.007, cy - hh, zf), (hx + 0.007, cy + hh, zmax), color, "handle")]


def _front(kind: str, x0, x1, y0, y1, zc, zf, zmax, body, handle_style, s: Style) -> list[trimesh.Trimesh]:
    """One front (door or drawer) of the cell ``[x0, x1] × [y0, y1]`` between depths ``zc`` and ``zf``."""
    g = 0.003
    parts: list[trimesh.Trimesh] = []
    hk = "drawer" if kind == "drawer" else kind
    if kind in ("glass", "glass_l", "glass_r"):
        bar = min(0.045, (x1 - x0) * 0.15, (y1 - y0) * 0.15)
        parts += [
            box_span((x0 + g, y0 + g, zc), (x1 - g, y0 + g + bar, zf), body, "stile"),
            box_span((x0 + g, y1 - g - bar, zc), (x1 - g, y1 - g, zf), body, "stile"),
            box_span((x0 + g, y0 + g + bar, zc), (x0 + g + bar, y1 - g - bar, zf), body, "stile"),
            box_span((x1 - g - bar, y0 + g + bar, zc), (x1 - g, y1 - g - bar, zf), body, "stile"),
            box_span((x0 + g + bar, y0 + g + bar, zc), (x1 - g - bar, y1 - g - bar, zc + 0.004), CLEAR, "glass"),
        ]
        n = max(1, round((y1 - y0) / 0.32))
        for k in range(1, n):
            y = y0 + (y1 - y0) * k / n
            parts.append(
                box_span((x0 + g + bar, y - 0.006, zc + 0.004), (x1 - g - bar, y + 0.006, zf - 0.004), body, "muntin")
            )
        hk = "door_l" if kind == "glass_l" else "door_r"
    elif kind in ("vent", "vent_l", "vent_r"):
        parts.append(box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "door"))
        vy1 = y1 - min(0.25, (y1 - y0) * 0.12)
        parts += grille(
            x0 + (x1 - x0) * 0.25,
            x1 - (x1 - x0) * 0.25,
            vy1 - min(0.12, (y1 - y0) * 0.1),
            vy1,
            zf,
            zf + 0.003,
            4,
            DARK,
            name="louvre",
        )
        parts += grille(
            x0 + (x1 - x0) * 0.25,
            x1 - (x1 - x0) * 0.25,
            y0 + 0.04,
            y0 + 0.04 + min(0.12, (y1 - y0) * 0.1),
            zf,
            zf + 0.003,
            4,
            DARK,
            name="louvre",
        )
        hk = "door_r"
    elif kind == "safe":
        parts.append(box_span((x0 + 0.02, y0 + 0.02, zc), (x1 - 0.02, y1 - 0.02, zf), body, "door"))
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        r = min(x1 - x0, y1 - y0) * 0.12
        parts += [
            cylinder_z(r, zf, zmax, (cx - (x1 - x0) * 0.12, cy + r * 1.4), METAL, "dial", 24),
            cylinder_z(r * 0.5, zf, zmax, (cx + (x1 - x0) * 0.18, cy - r * 0.6), METAL, "hub", 16),
        ]
        for k in range(3):
            a = 2 * np.pi * k / 3 + 0.3
            x, y = cx + (x1 - x0) * 0.18, cy - r * 0.6
            parts.append(
                rod(
                    (x, y, zf + (zmax - zf) * 0.5),
                    (x + r * 1.4 * np.cos(a), y + r * 1.4 * np.sin(a), zf + (zmax - zf) * 0.5),
                    0.006,
                    METAL,
                    "spoke",
                    6,
                )
            )
        for yh in (y0 + (y1 - y0) * 0.2, y0 + (y1 - y0) * 0.8):
            parts.append(box_span((x0 + 0.005, yh - 0.03, zf - 0.005), (x0 + 0.02, yh + 0.03, zmax), DARK, "hinge"))
        return parts
    elif kind == "panel":
        parts.append(box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "panel"))
        return parts
    else:
        parts.append(box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, kind))
    parts += _handle(hk, handle_style, x0, x1, y0, y1, zf, zmax, METAL)
    return parts


def _display(
    kind: str, x0: float, x1: float, y: float, z0: float, z1: float, clear: float, s: Style
) -> list[trimesh.Trimesh]:
    """What stands behind a glass door: plates leaning at the back, glasses, bottles or jars."""
    out: list[trimesh.Trimesh] = []
    if kind == "none" or clear < 0.06:
        return out
    if kind == "pendulum":
        cx = (x0 + x1) / 2
        r = min(0.08, (x1 - x0) * 0.3)
        out += [
            box_span(
                (cx - 0.006, y + clear * 0.3, z0 + 0.01),
                (cx + 0.006, y + clear - 0.01, z0 + 0.02),
                GOLD,
                "pendulum_rod",
            ),
            cylinder_z(r, z0 + 0.01, z0 + 0.025, (cx, y + clear * 0.3), GOLD, "bob", 24),
        ]
        for k in range(2):
            out.append(
                cylinder(
                    0.025,
                    clear * 0.35,
                    (cx + (k - 0.5) * (x1 - x0) * 0.5, y + clear * 0.5, (z0 + z1) / 2),
                    GOLD,
                    "weight",
                    12,
                )
            )
        return out
    if kind == "plates":
        r = min(0.11, clear * 0.42, (x1 - x0) / 6)
        n = max(1, int((x1 - x0) / (2.4 * r)))
        for k in range(n):
            x = x0 + (x1 - x0) * (k + 0.5) / n
            out.append(cylinder_z(r, z0 + 0.004, z0 + 0.016, (x, y + r + 0.003), (245, 245, 240, 255), "plate", 20))
            if (z1 - z0) > 0.12:
                out.append(
                    lathe(
                        [(0, 0), (0.025, 0), (0.03, 0.09), (0.026, 0.09), (0.021, 0.006), (0, 0.006)],
                        (x, y, (z0 + z1) / 2 + 0.04),
                        (220, 235, 240, 255),
                        "glass",
                        12,
                    )
                )
        return out
    n = max(1, int((x1 - x0) / 0.09))
    for k in range(n):
        x = x0 + (x1 - x0) * (k + 0.5) / n
        hh = min(clear - 0.02, 0.2 if kind == "bottles" else 0.12)
        r = 0.03
        col = BRIGHT[k % len(BRIGHT)] if kind in ("products", "jars") else (60, 110, 60, 255)
        out.append(
            lathe(
                [(0, 0), (r, 0), (r, hh * 0.65), (r * 0.4, hh * 0.8), (r * 0.35, hh), (0, hh)],
                (x, y, (z0 + z1) / 2),
                col,
                "item",
                12,
            )
        )
    return out


@generator("casework", keys=("rows", "base", "base_h", "handle", "top", "sign", "items"))
def casework(w, h, d, s: Style):
    """Cabinet body with rows of fronts: drawers, doors, glass doors, louvred doors, a safe door or open niches."""
    body = s.color("wood")
    rows = parse_rows(s.get("rows"), ["drawer:2", "door:2*3"])
    base = str(s.get("base", "plinth"))
    top_kind = str(s.get("top", "flat"))
    handle_style = str(s.get("handle", "bar"))
    t = float(min(0.025, max(0.012, min(w, d) * 0.04)))
    base_h = float(s.get("base_h", {"plinth": 0.08, "legs": 0.15, "casters": 0.12, "none": 0.0}.get(base, 0.08)))
    base_h = min(base_h, h * 0.3)
    top_t = 0.03 if top_kind not in ("crown", "pad", "gallery", "basin") else 0.03
    extra_top = {"crown": 0.06, "pad": 0.12, "gallery": 0.05, "basin": 0.0, "clock": min(w * 1.1, h * 0.25)}.get(
        top_kind, 0.0
    )
    extra_top = min(extra_top, h * (0.3 if top_kind == "clock" else 0.2))
    if top_kind == "basin":
        extra_top = min(0.2, h * 0.22)
    zmax = d / 2
    zf = zmax - HANDLE if handle_style not in ("none", "recess") else zmax
    zc = zf - FRONT
    y_top = h - extra_top  # the worktop's upper face
    y1 = y_top - top_t  # the carcass's top
    parts: list[trimesh.Trimesh] = []
    # --- base
    if base == "casters":
        for p in casters(w, zc + d / 2, base_h, inset=0.06):
            p.apply_translation([0, 0, (zc - d / 2) / 2])
            parts.append(p)
        parts.append(box_span((-w / 2, base_h - 0.02, -d / 2), (w / 2, base_h, zc), DARK, "base_frame"))
    elif base == "legs":
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (w / 2 - 0.04), (-d / 2 + 0.04) if sz < 0 else zc - 0.04
                parts.append(box_span((x - 0.02, 0, z - 0.02), (x + 0.02, base_h, z + 0.02), DARK, "leg"))
    elif base == "plinth" and base_h > 0:
        parts.append(box_span((-w / 2 + 0.02, 0, -d / 2 + 0.02), (w / 2 - 0.02, base_h, zc - 0.03), DARK, "plinth"))
    y0 = base_h
    # --- carcass: sides, back, bottom board, top board
    parts += [
        box_span((-w / 2, y0, -d / 2), (-w / 2 + t, y1, zc), body, "side"),
        box_span((w / 2 - t, y0, -d / 2), (w / 2, y1, zc), body, "side"),
        box_span((-w / 2 + t, y0, -d / 2), (w / 2 - t, y1, -d / 2 + t), body, "back"),
    ]
    top_color = s.accent("stone") if top_kind in ("stone", "basin") else body
    parts.append(
        box_span((-w / 2, y1, -d / 2), (w / 2, y_top, zmax if top_kind in ("stone", "basin") else zc), top_color, "top")
    )
    # --- rows
    declared: list[AnalyticRegion] = []
    total = sum(r.weight for r in rows)
    inner0, inner1 = -w / 2 + t, w / 2 - t
    y = y0
    for k, row in enumerate(rows):
        ry1 = y + (y1 - y0) * row.weight / total if k < len(rows) - 1 else y1
        if row.kind == "open":
            parts.append(box_span((inner0, y, -d / 2 + t), (inner1, y + t, zc), body, "shelf"))
            for c in range(1, row.columns):
                x = inner0 + (inner1 - inner0) * c / row.columns
                parts.append(box_span((x - t / 2, y + t, -d / 2 + t), (x + t / 2, ry1, zc), body, "divider"))
        else:
            if row.kind == "glass":  # a glazed cabinet is hollow: shelves and what stands on them show
                parts.append(box_span((inner0, y, -d / 2 + t), (inner1, y + t, zc - 0.001), body, "shelf"))
                n = max(1, round((ry1 - y) / 0.32))
                for j in range(n):
                    ys = y + t + (ry1 - y - t) * j / n
                    if j > 0:
                        parts.append(box_span((inner0, ys - t, -d / 2 + t), (inner1, ys, zc - 0.001), body, "shelf"))
                    ys_next = y + t + (ry1 - y - t) * (j + 1) / n - (t if j < n - 1 else 0.0)
                    declared.append(
                        AnalyticRegion(
                            ys, rect(inner0, inner1, -d / 2 + t, zc - 0.001), ys_next - ys, False, enclosed=True
                        )
                    )
                    parts += _display(
                        str(s.get("items", "plates")), inner0, inner1, ys, -d / 2 + t, zc - 0.01, ys_next - ys, s
                    )
                parts.append(box_span((inner0, ry1 - t, -d / 2 + t), (inner1, ry1, zc - 0.001), body, "shelf"))
            else:
                parts.append(box_span((inner0, y, -d / 2 + t), (inner1, ry1, zc - 0.001), body, "compartment"))
            cw = (w) / row.columns
            for c in range(row.columns):
                x0, x1 = -w / 2 + c * cw, -w / 2 + (c + 1) * cw
                kind = row.kind
                if kind in ("door", "glass", "vent"):
                    kind += "_l" if (row.columns > 1 and c % 2 == 0) else "_r"
                parts += _front(kind, x0, x1, y, ry1, zc, zf, zmax, body, handle_style, s)
        y = ry1
    # --- top extras
    if top_kind == "crown":
        parts += [
            box_span((-w / 2, y_top, -d / 2), (w / 2, y_top + extra_top * 0.4, zmax), body, "crown"),
            box_span((-w / 2 + 0.01, y_top + extra_top * 0.4, -d / 2), (w / 2 - 0.01, h, zmax - 0.01), body, "cornice"),
        ]
    elif top_kind == "clock":
        r = min(w * 0.38, extra_top * 0.4)
        cy = y_top + extra_top * 0.45
        parts += [
            box_span((-w / 2 + 0.02, y_top, -d / 2), (w / 2 - 0.02, h - extra_top * 0.12, zc), body, "hood"),
            box_span((-w / 2, h - extra_top * 0.12, -d / 2), (w / 2, h, zc + 0.005), body, "bonnet"),
            cylinder_z(r, zc, zc + 0.008, (0, cy), (245, 240, 225, 255), "dial", 32),
            box_span((-0.003, cy, zc + 0.008), (0.003, cy + r * 0.75, zc + 0.011), DARK, "minute_hand"),
            box_span((0.0, cy - 0.003, zc + 0.011), (r * 0.5, cy + 0.003, zc + 0.014), DARK, "hour_hand"),
        ]
    elif top_kind == "pad":
        pad = s.accent("fabric")
        g = 0.02
        parts += [
            box_span((-w / 2 + g, y_top, -d / 2 + g), (w / 2 - g, y_top + extra_top * 0.45, zc - g), pad, "pad"),
            box_span((-w / 2, y_top, -d / 2), (w / 2, h, -d / 2 + 0.02), body, "rail"),
            box_span((-w / 2, y_top, -d / 2 + 0.02), (-w / 2 + 0.02, h, zc), body, "rail"),
            box_span((w / 2 - 0.02, y_top, -d / 2 + 0.02), (w / 2, h, zc), body, "rail"),
        ]
    elif top_kind == "gallery":
        for sx in (-1, 1):
            parts.append(
                box_span(
                    (sx * w / 2 - (0.015 if sx > 0 else 0), y_top, -d / 2),
                    (sx * w / 2 + (0.015 if sx < 0 else 0), h, zc),
                    METAL,
                    "rail",
                )
            )
        parts.append(box_span((-w / 2 + 0.015, y_top, -d / 2), (w / 2 - 0.015, h, -d / 2 + 0.015), METAL, "rail"))
    elif top_kind == "basin":
        r = min(w * 0.3, d * 0.3, 0.22)
        bh = extra_top * 0.55
        parts.append(
            lathe(
                [(0, 0), (r * 0.6, 0), (r, bh), (r - 0.008, bh), (r * 0.6 - 0.008, 0.01), (0, 0.01)],
                (0, y_top, (zc - d / 2) / 2 + 0.02),
                (245, 245, 245, 255),
                "basin",
                32,
            )
        )
        tz = -d / 2 + 0.04
        parts += [
            cylinder(0.014, extra_top * 0.85, (0, y_top, tz), METAL, "tap"),
            rod(
                (0, y_top + extra_top * 0.8, tz),
                (0, y_top + extra_top * 0.8, tz + min(0.12, d * 0.25)),
                0.011,
                METAL,
                "spout",
            ),
            ellipsoid((0.02, 0.012, 0.02), (0, h - 0.012, tz), METAL, "tap_head", 1),
        ]
    # --- signs
    sign = str(s.get("sign", "none"))
    if sign == "cross":
        a = min(0.07, w * 0.1)
        zs = zf + 0.001
        yc = y1 - min(0.12, (y1 - y0) * 0.12)
        xc = -w / 2 + a * 1.6
        parts.append(box_span((xc - a, yc - a, zf), (xc + a, yc + a, zs), (245, 245, 245, 255), "label"))
        parts += cross(xc, yc, zs, a * 1.5, 0.001, RED)
    elif sign == "hazard":
        yc = y0 + (y1 - y0) * 0.72
        a = min(0.16, w * 0.2)
        zs = zf + 0.001
        parts.append(box_span((-a, yc - a * 0.6, zf), (a, yc + a * 0.6, zs), YELLOW, "label"))
        parts += text_lines(-a * 0.8, a * 0.8, yc - a * 0.45, yc + a * 0.45, zs, 3, RED, s.rng, 0.001)
    return parts, declared

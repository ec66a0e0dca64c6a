"""Shape families ``rack`` (open shelving, optionally stocked) and ``rail_frame`` (tube frames).

``rack`` parameters: ``levels`` (boards, the bottom deck included), ``columns``, ``frame`` (``panel`` side
panels, ``posts`` corner posts, ``wire`` chrome posts and wire decks, ``lattice`` a grid of cells),
``back`` (``none``, ``panel``, ``pegboard``, ``mirror``), ``double`` (shelves on both sides of a central
back, as on a gondola), ``base`` (``none``, ``kick`` a deep bottom deck on a plinth, ``casters``),
``handle`` (a push handle at one end), ``header`` (a sign board on top) and ``items`` (what stocks the
shelves: ``books``, ``bottles``, ``wine``, ``boxes``, ``products``, ``shoes``, ``dumbbells``, ``trays``,
``bread``, ``magazines``, ``towels``, ``plates``, ``pots``; ``none`` by default). Shelf surfaces are
exact support regions; stock on them takes its footprint out of them.

``rail_frame`` parameters: ``form`` (``garment`` a clothes rail with hanging clothes, ``barre``,
``parallel_bars``, ``luggage`` a folding luggage stand, ``airer`` a clothes drying rack, ``sawhorse``,
``stepladder``, ``ladder`` a ladder leaning on the wall, ``queue`` two stanchions with a belt,
``luggage_cart`` a hotel bellman's cart, ``folding_screen``, ``cheval`` a standing mirror, ``cat_tree``) and
``items``.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, METAL, Style, generator
from .parts import box_span, cylinder, ellipsoid, frustum, lathe, rod
from .shapes import (
    BRIGHT,
    CHROME,
    MIRROR,
    PAPER,
    RUBBER,
    STEEL,
    bottle,
    bottle_lying,
    casters,
    hanger_with_garment,
    pick,
    tube_loop,
    wheel_x,
    wheel_z,
)

T_BOARD = 0.02


def _stock(
    kind: str, x0: float, x1: float, y: float, z0: float, z1: float, clear: float, s: Style
) -> list[trimesh.Trimesh]:
    """Items standing on a shelf cell ``[x0, x1] × [z0, z1]`` at height ``y`` with ``clear`` free height."""
    rng = s.rng
    out: list[trimesh.Trimesh] = []
    depth = z1 - z0
    if kind == "none" or clear < 0.04 or x1 - x0 < 0.05:
        return out
    x = x0 + 0.01
    if kind in ("books", "magazines"):
        while x < x1 - 0.03:
            bw = float(rng.uniform(0.018, 0.045)) if kind == "books" else 0.012
            bh = min(clear - 0.02, float(rng.uniform(0.6, 0.92)) * min(clear, 0.34))
            if bh < 0.05:
                break
            bd = min(depth * 0.85, 0.24)
            out.append(
                box_span(
                    (x, y, z0 + 0.005),
                    (min(x + bw, x1 - 0.005), y + bh, z0 + 0.005 + bd),
                    pick(rng, BRIGHT[:6]) if kind == "books" else pick(rng, BRIGHT),
                    "book",
                )
            )
            x += bw + (0.002 if rng.uniform() > 0.12 else float(rng.uniform(0.03, 0.08)))
        return out
    if kind in ("bottles", "products", "boxes", "bread", "towels", "plates", "pots", "shoes", "dumbbells"):
        while x < x1 - 0.04:
            choice = kind
            if kind == "products":
                choice = "bottles" if rng.uniform() < 0.35 else "boxes"
            if choice == "bottles":
                r = min(0.04, depth * 0.2, clear * 0.12)
                bh = min(clear - 0.02, float(rng.uniform(0.18, 0.32)))
                if bh < 0.06 or x + 2 * r > x1:
                    break
                out += bottle(
                    r,
                    bh,
                    (x + r, y, (z0 + z1) / 2),
                    pick(rng, BRIGHT)
                    if kind == "products"
                    else pick(rng, ((40, 90, 50, 255), (110, 60, 30, 255), (190, 210, 220, 255), (150, 30, 40, 255))),
                )
                x += 2 * r + 0.01
            elif choice == "boxes":
                bw = float(rng.uniform(0.08, 0.22))
                bh = min(clear - 0.02, float(rng.uniform(0.1, 0.3)))
                if bh < 0.04:
                    break
                out.append(
                    box_span(
                        (x, y, z0 + 0.01),
                        (min(x + bw, x1 - 0.005), y + bh, z1 - 0.01),
                        pick(rng, BRIGHT)
                        if kind == "products"
                        else pick(rng, ((190, 150, 100, 255), (170, 130, 85, 255), (220, 220, 215, 255))),
                        "box",
                    )
                )
                x += bw + 0.015
            elif choice == "bread":
                lw = float(rng.uniform(0.18, 0.3))
                lh = min(clear * 0.6, 0.1)
                out.append(
                    ellipsoid(
                        (lw / 2, lh / 2, min(0.07, depth * 0.3)),
                        (x + lw / 2, y + lh / 2, (z0 + z1) / 2),
                        pick(rng, ((200, 140, 70, 255), (170, 110, 50, 255), (225, 180, 110, 255))),
                        "loaf",
                        1,
                    )
                )
                x += lw + 0.02
            elif choice == "towels":
                tw = 0.28
                th = min(clear - 0.02, 0.18)
                if x + tw > x1 or th < 0.04:
                    break
                out.append(
                    box_span(
                        (x, y, z0 + 0.01),
                        (x + tw, y + th, z1 - 0.02),
                        pick(rng, ((245, 245, 245, 255), (200, 215, 230, 255))),
                        "towels",
                    )
                )
                x += tw + 0.03
            elif choice == "plates":
                r = min(0.13, depth * 0.45)
                if x + 2 * r > x1:
                    break
                out.append(
                    cylinder(r, min(clear * 0.5, 0.12), (x + r, y, (z0 + z1) / 2), (245, 245, 240, 255), "plates", 20)
                )
                x += 2 * r + 0.02
            elif choice == "pots":
                r = min(0.13, depth * 0.45, clear * 0.6)
                if x + 2 * r > x1:
                    break
                out.append(
                    lathe(
                        [(0, 0), (r, 0), (r, r * 1.1), (r - 0.005, r * 1.1), (r - 0.005, 0.006), (0, 0.006)],
                        (x + r, y, (z0 + z1) / 2),
                        STEEL,
                        "pot",
                        20,
                    )
                )
                x += 2 * r + 0.02
            elif choice == "shoes":
                sw = 0.09
                sd = min(0.27, depth * 0.9)
                sh = min(clear * 0.6, 0.1)
                if x + 2 * sw + 0.02 > x1 or sh < 0.03:
                    break
                c = pick(rng, ((40, 40, 45, 255), (120, 80, 50, 255), (200, 200, 205, 255), (170, 40, 40, 255)))
                for k in range(2):
                    xa = x + k * (sw + 0.01)
                    out += [
                        box_span((xa, y, z0 + 0.01), (xa + sw, y + sh * 0.35, z0 + 0.01 + sd), RUBBER, "sole"),
                        box_span(
                            (xa + 0.005, y + sh * 0.35, z0 + 0.01), (xa + sw - 0.005, y + sh, z0 + sd * 0.45), c, "heel"
                        ),
                        ellipsoid(
                            ((sw - 0.01) / 2, sh * 0.35, sd * 0.3),
                            (xa + sw / 2, y + sh * 0.35, z0 + 0.01 + sd * 0.65),
                            c,
                            "toe",
                            1,
                        ),
                    ]
                x += 2 * sw + 0.05
            elif choice == "dumbbells":
                r = min(0.075, clear * 0.45, depth * 0.35)
                length = min(0.36, (x1 - x0) * 0.9)
                if x + length > x1 or r < 0.02:
                    break
                cz = (z0 + z1) / 2
                cy = y + r
                plate_w = length * 0.22
                out += [
                    rod((x, cy, cz), (x + length, cy, cz), r * 0.25, CHROME, "handle", 8),
                    rod((x, cy, cz), (x + plate_w, cy, cz), r, RUBBER, "weight", 6),
                    rod((x + length - plate_w, cy, cz), (x + length, cy, cz), r, RUBBER, "weight", 6),
                ]
                x += length + 0.04
        return out
    if kind == "trays":
        g = 0.01
        out.append(box_span((x0 + g, y, z0 + g), (x1 - g, y + 0.02, z1 - g), STEEL, "tray"))
        if rng.uniform() < 0.6:
            n = max(1, int((x1 - x0) / 0.12))
            for k in range(n):
                cx = x0 + (x1 - x0) * (k + 0.5) / n
                out.append(
                    ellipsoid(
                        (0.04, min(0.03, clear * 0.25), 0.04),
                        (cx, y + 0.02 + min(0.03, clear * 0.25), (z0 + z1) / 2),
                        (205, 150, 80, 255),
                        "bun",
                        1,
                    )
                )
        return out
    return out


@generator("rack", keys=("levels", "columns", "frame", "back", "double", "base", "handle", "header", "items"))
def rack(w, h, d, s: Style):
    """Open shelving (panels, posts or wire), one- or two-sided, on a plinth or casters, stocked or empty."""
    frame = str(s.get("frame", "posts"))
    wood = s.color("metal" if frame in ("wire", "posts") else "wood")
    items = str(s.get("items", "none"))
    base = str(s.get("base", "none"))
    double = s.flag("double", False)
    back = str(s.get("back", "none"))
    header = s.flag("header", False)
    handle = s.flag("handle", False)
    columns = s.int("columns", 1, 1, 12)
    t = T_BOARD if frame != "wire" else 0.012
    post = 0.03 if frame in ("posts", "wire") else t
    parts: list[trimesh.Trimesh] = []
    y_base = 0.0
    if base == "casters":
        y_base = min(0.14, h * 0.15)
        parts += casters(w, d, y_base, inset=0.05)
    elif base == "kick":
        y_base = min(0.12, h * 0.1)
        parts.append(box_span((-w / 2 + 0.01, 0, -d / 2 + 0.01), (w / 2 - 0.01, y_base, d / 2 - 0.03), DARK, "plinth"))
    y_shelf_top = h
    if header:
        y_shelf_top = h - min(0.25, h * 0.12)
    if handle:
        y_shelf_top = h - min(0.22, h * 0.25)
    levels = s.int("levels", max(2, round((y_shelf_top - y_base) / 0.35) + 1), 1, 20)
    # --- frame
    if frame == "panel":
        parts += [
            box_span((-w / 2, y_base, -d / 2), (-w / 2 + t, y_shelf_top, d / 2), wood, "side"),
            box_span((w / 2 - t, y_base, -d / 2), (w / 2, y_shelf_top, d / 2), wood, "side"),
        ]
        x0, x1 = -w / 2 + t, w / 2 - t
    else:
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (w / 2 - post / 2), sz * (d / 2 - post / 2)
                if frame == "wire":
                    parts.append(rod((x, y_base, z), (x, y_shelf_top, z), post / 2, wood, "post", 10))
                else:
                    parts.append(
                        box_span(
                            (x - post / 2, y_base, z - post / 2),
                            (x + post / 2, y_shelf_top, z + post / 2),
                            wood,
                            "post",
                        )
                    )
        x0, x1 = -w / 2, w / 2
    bt = 0.008 if back != "none" else 0.0
    zb_front0 = (bt / 2) if double else -d / 2 + bt
    if back in ("panel", "pegboard", "mirror"):
        col = {"panel": wood, "pegboard": (210, 190, 150, 255), "mirror": MIRROR}[back]
        zc = 0.0 if double else -d / 2 + bt / 2
        parts.append(
            box_span((x0, y_base, zc - bt / 2), (x1, y_shelf_top if not header else h, zc + bt / 2), col, "back")
        )
        if back == "pegboard":
            n_x, n_y = max(2, int((x1 - x0) / 0.1)), max(2, int((y_shelf_top - y_base) / 0.1))
            for i in range(n_x):
                for j in range(n_y):
                    if (i + j) % 2:
                        continue
                    px = x0 + (x1 - x0) * (i + 0.5) / n_x
                    py = y_base + (y_shelf_top - y_base) * (j + 0.5) / n_y
                    parts.append(
                        box_span(
                            (px - 0.004, py - 0.004, zc + bt / 2),
                            (px + 0.004, py + 0.004, zc + bt / 2 + 0.001),
                            DARK,
                            "hole",
                        )
                    )
    if header:
        parts.append(
            box_span(
                (x0, y_shelf_top + 0.02, -0.02 if double else -d / 2 + bt),
                (x1, h, 0.02 if double else -d / 2 + bt + 0.03),
                s.accent("plastic"),
                "header",
            )
        )
    # --- shelves
    gap = (y_shelf_top - y_base - t) / max(1, levels - 1) if levels > 1 else 0.0
    deck_d = d
    cols_w = (x1 - x0 - (columns - 1) * t) / columns
    for k in range(levels):
        y = y_base + k * gap if levels > 1 else y_base
        shelf_col = CHROME if frame == "wire" else wood
        parts.append(box_span((x0, y, -d / 2), (x1, y + t, -d / 2 + deck_d), shelf_col, "shelf"))
        if frame == "wire":
            parts.append(box_span((x0, y - 0.02, d / 2 - 0.006), (x1, y, d / 2), CHROME, "lip"))
            parts.append(box_span((x0, y - 0.02, -d / 2), (x1, y, -d / 2 + 0.006), CHROME, "lip"))
        if k == levels - 1:
            continue
        y_next = y + gap
        for c in range(columns):
            cx0 = x0 + c * (cols_w + t)
            cx1 = cx0 + cols_w
            if c < columns - 1:
                parts.append(box_span((cx1, y + t, -d / 2), (cx1 + t, y_next, d / 2), wood, "divider"))
            if double:
                parts += _stock(items, cx0, cx1, y + t, zb_front0, d / 2 - 0.005, y_next - y - t, s)
                parts += _stock(items, cx0, cx1, y + t, -d / 2 + 0.005, -bt / 2, y_next - y - t, s)
            else:
                parts += _stock(items, cx0, cx1, y + t, zb_front0, d / 2 - 0.005, y_next - y - t, s)
    if handle:
        hx = w / 2 - post / 2
        parts += [
            rod((hx, y_shelf_top, -d / 2 + 0.03), (hx, h - 0.02, -d / 2 + 0.03), 0.012, METAL, "handle_post", 8),
            rod((hx, y_shelf_top, d / 2 - 0.03), (hx, h - 0.02, d / 2 - 0.03), 0.012, METAL, "handle_post", 8),
            rod((hx, h - 0.015, -d / 2 + 0.03), (hx, h - 0.015, d / 2 - 0.03), 0.015, METAL, "handle", 8),
        ]
    return parts, []


@generator("lattice_rack", keys=("levels", "columns", "items"))
def lattice_rack(w, h, d, s: Style):
    """A grid of square cells (a wine rack, pigeonholes), each holding one item lying in it."""
    wood = s.color("wood")
    t = 0.015
    rows = s.int("levels", max(2, round(h / 0.13)), 1, 30)
    cols = s.int("columns", max(2, round(w / 0.13)), 1, 30)
    items = str(s.get("items", "wine"))
    parts = [
        box_span((-w / 2, 0, -d / 2), (-w / 2 + t, h, d / 2), wood, "side"),
        box_span((w / 2 - t, 0, -d / 2), (w / 2, h, d / 2), wood, "side"),
        box_span((-w / 2 + t, h - t, -d / 2), (w / 2 - t, h, d / 2), wood, "top"),
        box_span((-w / 2 + t, 0, -d / 2), (w / 2 - t, t, d / 2), wood, "bottom"),
    ]
    cw = (w - 2 * t) / cols
    rh = (h - 2 * t) / rows
    for c in range(1, cols):
        x = -w / 2 + t + c * cw
        parts.append(box_span((x - t / 3, t, -d / 2), (x + t / 3, h - t, d / 2), wood, "divider"))
    for r in range(1, rows):
        y = t + r * rh
        parts.append(box_span((-w / 2 + t, y - t / 3, -d / 2), (w / 2 - t, y + t / 3, d / 2), wood, "board"))
    for r in range(rows):
        for c in range(cols):
            if s.rng.uniform() > 0.75:
                continue
            cx = -w / 2 + t + (c + 0.5) * cw
            cy = t + r * rh + rh / 2
            rad = min(cw, rh) * 0.33
            if items == "wine":
                parts += bottle_lying(
                    rad,
                    d * 0.95,
                    (cx, cy - rh / 2 + t / 3 + rad, 0.0),
                    pick(s.rng, ((40, 90, 50, 255), (90, 25, 35, 255), (60, 40, 30, 255))),
                )
            elif items in ("mail", "papers"):
                parts.append(
                    box_span(
                        (cx - cw * 0.35, cy - rh / 2 + t / 3, -d / 2 + 0.02),
                        (cx + cw * 0.35, cy - rh / 2 + t / 3 + rh * 0.25, d / 2 - 0.05),
                        PAPER,
                        "papers",
                    )
                )
    return parts, []


def _garment(w, h, d, s: Style):
    c = s.color("metal")
    parts = []
    rail_y = h - 0.03
    foot = min(0.5, d)
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.025)
        parts += [
            rod((x, 0.06, 0), (x, h, 0), 0.016, c, "upright", 10),
            box_span((x - 0.02, 0.04, -foot / 2), (x + 0.02, 0.07, foot / 2), c, "foot"),
        ]
        for sz in (-1, 1):
            parts.append(wheel_x(0.03, 0.025, (x, 0.03, sz * (foot / 2 - 0.04)), RUBBER, "caster"))
    parts.append(rod((-w / 2 + 0.01, rail_y, 0), (w / 2 - 0.01, rail_y, 0), 0.014, c, "rail", 10))
    n = max(3, int((w - 0.2) / 0.07))
    length_max = min(1.05, rail_y - 0.15)
    for k in range(n):
        if s.rng.uniform() < 0.15:
            continue
        x = -w / 2 + 0.1 + (w - 0.2) * (k + 0.5) / n
        length = length_max * float(s.rng.uniform(0.55, 1.0))
        parts += hanger_with_garment(x, rail_y, length, min(d * 0.9, 0.46), 0.03, pick(s.rng, BRIGHT))
    return parts


def _barre(w, h, d, s: Style, parallel: bool):
    c = s.color("wood")
    m = METAL
    parts = []
    if parallel:
        parts.append(box_span((-w / 2, 0, -d / 2), (w / 2, 0.05, d / 2), s.accent("wood"), "platform"))
        for sz in (-1, 1):
            z = sz * (d / 2 - 0.08)
            for x in (-w / 2 + 0.15, 0.0, w / 2 - 0.15):
                parts.append(rod((x, 0.05, z), (x, h - 0.03, z), 0.02, m, "post", 10))
            parts.append(rod((-w / 2 + 0.05, h - 0.025, z), (w / 2 - 0.05, h - 0.025, z), 0.025, c, "rail", 12))
        return parts
    zp = -d / 2 + 0.06
    for x in (-w / 2 + 0.08, w / 2 - 0.08):
        parts += [
            box_span((x - 0.1, 0, -d / 2), (x + 0.1, 0.02, d / 2), m, "foot_plate"),
            rod((x, 0.02, zp), (x, h - 0.02, zp), 0.02, m, "post", 10),
            rod((x, h - 0.06, zp), (x, h - 0.06, d / 2 - 0.03), 0.012, m, "bracket", 8),
            rod((x, h * 0.75, zp), (x, h * 0.75, d / 2 - 0.03), 0.012, m, "bracket", 8),
        ]
    for y in (h - 0.03, h * 0.75 + 0.0):
        parts.append(rod((-w / 2 + 0.02, y, d / 2 - 0.03), (w / 2 - 0.02, y, d / 2 - 0.03), 0.025, c, "rail", 12))
    return parts


def _luggage(w, h, d, s: Style):
    c = s.color("wood")
    parts = []
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.03)
        parts += [
            rod((x, 0, -d / 2 + 0.03), (x, h - 0.03, d / 2 - 0.03), 0.016, c, "leg", 8),
            rod((x, 0, d / 2 - 0.03), (x, h - 0.03, -d / 2 + 0.03), 0.016, c, "leg", 8),
            rod((x, h - 0.025, -d / 2 + 0.02), (x, h - 0.025, d / 2 - 0.02), 0.02, c, "top_rail", 8),
        ]
    strap = s.accent("fabric")
    for k in range(3):
        z = -d / 2 + 0.07 + (d - 0.14) * k / 2
        parts.append(box_span((-w / 2 + 0.01, h - 0.012, z - 0.03), (w / 2 - 0.01, h, z + 0.03), strap, "strap"))
    parts.append(rod((-w / 2 + 0.03, h * 0.5, 0), (w / 2 - 0.03, h * 0.5, 0), 0.01, c, "pivot", 8))
    return parts


def _airer(w, h, d, s: Style):
    c = s.color("metal") if s.get("color") else (235, 235, 235, 255)
    parts = []
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.015)
        parts += [
            rod((x, 0, -d / 2 + 0.015), (x, h - 0.015, 0), 0.012, c, "leg", 8),
            rod((x, 0, d / 2 - 0.015), (x, h - 0.015, 0), 0.012, c, "leg", 8),
        ]
    n = 5
    for k in range(n + 1):
        f = k / n
        for sz in (-1, 1):
            z = sz * (d / 2 - 0.015) * (1 - f)
            y = (h - 0.015) * f
            if k == 0:
                continue
            parts.append(rod((-w / 2 + 0.015, y, z), (w / 2 - 0.015, y, z), 0.005, c, "rail", 6))
    for k, col in ((2, BRIGHT[1]), (3, BRIGHT[2])):
        f = k / n
        z = (d / 2 - 0.015) * (1 - f)
        parts.append(
            box_span(
                (-w * 0.3, (h - 0.015) * f - 0.28, z - 0.004), (w * 0.05, (h - 0.015) * f, z + 0.004), col, "cloth"
            )
        )
    return parts


def _sawhorse(w, h, d, s: Style):
    c = s.color("wood")
    parts = [box_span((-w / 2, h - 0.09, -0.045), (w / 2, h, 0.045), c, "beam")]
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.1)
        for sz in (-1, 1):
            parts.append(rod((x + sx * 0.05, 0, sz * (d / 2 - 0.025)), (x, h - 0.09, sz * 0.03), 0.022, c, "leg", 4))
        parts.append(box_span((x - 0.01, h * 0.35, -d * 0.3), (x + 0.01, h * 0.45, d * 0.3), c, "brace"))
    return parts


def _stepladder(w, h, d, s: Style):
    c = s.color("metal")
    parts = []
    zf0, zf1 = d / 2 - 0.03, -d * 0.05
    zr0, zr1 = -d / 2 + 0.02, -d * 0.1
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.02)
        parts += [
            box_span((x - 0.02, 0, zf0 - 0.03), (x + 0.02, 0.03, zf0 + 0.03), RUBBER, "foot"),
            rod((x, 0.02, zf0), (x * 0.85, h - 0.05, zf1), 0.018, c, "rail", 6),
            rod((x, 0.0, zr0), (x * 0.85, h - 0.05, zr1), 0.015, c, "rear_leg", 6),
        ]
    n = max(2, int(h / 0.28))
    for k in range(1, n + 1):
        f = k / (n + 1)
        y = 0.02 + (h - 0.07) * f
        z = zf0 + (zf1 - zf0) * f
        xw = (w / 2 - 0.02) * (1 - 0.15 * f)
        parts.append(box_span((-xw, y - 0.015, z - 0.06), (xw, y + 0.01, z + 0.04), c, "step"))
    parts.append(
        box_span((-w / 2 * 0.85, h - 0.05, -d * 0.2), (w / 2 * 0.85, h, d * 0.05), s.accent("plastic"), "top_cap")
    )
    return parts


def _ladder(w, h, d, s: Style, items: str):
    c = s.color("wood")
    parts = []
    z_bot, z_top = d / 2 - 0.03, -d / 2 + 0.02
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.025)
        parts.append(rod((x, 0, z_bot), (x, h - 0.02, z_top), 0.022, c, "rail", 6))
    n = max(3, int(h / 0.3))
    for k in range(1, n + 1):
        f = k / (n + 1)
        y = (h - 0.02) * f
        z = z_bot + (z_top - z_bot) * f
        parts.append(rod((-w / 2 + 0.025, y, z), (w / 2 - 0.025, y, z), 0.014, c, "rung", 8))
        if items == "towels" and k % 2 == 1:
            parts.append(
                box_span(
                    (-w / 2 + 0.06, y - 0.25, z + 0.015),
                    (w / 2 - 0.06, y + 0.015, z + 0.03),
                    pick(s.rng, BRIGHT),
                    "towel",
                )
            )
    # a board across the top of the rails (a ladder shelf): folded towels or blankets lie on it
    parts.append(box_span((-w / 2, h - 0.02, -d / 2), (w / 2, h, -d / 2 + min(d, 0.32)), c, "shelf"))
    return parts


def _queue(w, h, d, s: Style):
    c = s.color("metal") if s.get("color") else CHROME
    belt = s.accent("fabric")
    parts = []
    r = min(d / 2, 0.16)
    for x in (-w / 2 + r, w / 2 - r):
        parts += [
            frustum(r, r * 0.8, 0.03, (x, 0, 0), c, "base", 24),
            cylinder(0.03, h - 0.06, (x, 0.03, 0), c, "post", 12),
            cylinder(0.035, 0.03, (x, h - 0.03, 0), c, "cap", 12),
        ]
    parts.append(box_span((-w / 2 + r, h - 0.1, -0.003), (w / 2 - r, h - 0.05, 0.003), belt, "belt"))
    return parts


def _luggage_cart(w, h, d, s: Style):
    c = s.color("metal") if s.get("color") else (200, 165, 70, 255)
    carpet = (150, 30, 40, 255)
    deck_y = 0.2
    parts = [box_span((-w / 2, deck_y - 0.04, -d / 2), (w / 2, deck_y, d / 2), carpet, "deck")]
    for sx in (-1, 1):
        for sz in (-1, 1):
            x, z = sx * (w / 2 - 0.1), sz * (d / 2 - 0.08)
            parts.append(wheel_z(0.08, 0.04, (x, 0.08, z)))
        x = sx * (w / 2 - 0.03)
        parts.append(rod((x, deck_y, 0), (x, h - 0.2, 0), 0.018, c, "upright", 10))
    pts = [(-w / 2 + 0.03, h - 0.2, 0)]
    for k in range(1, 8):
        a = np.pi * k / 8
        pts.append((-(w / 2 - 0.03) * np.cos(a), h - 0.2 + 0.18 * np.sin(a), 0))
    pts.append((w / 2 - 0.03, h - 0.2, 0))
    parts += tube_loop(pts, 0.018, c, "arch")
    parts.append(rod((-w / 2 + 0.03, h * 0.65, 0), (w / 2 - 0.03, h * 0.65, 0), 0.012, c, "hanging_bar", 8))
    return parts


def _folding_screen(w, h, d, s: Style):
    """Three or four hinged panels in a zigzag, each a frame round a fabric or paper panel."""
    wood = s.color("wood")
    cloth = s.accent("fabric")
    n = 4 if w > 1.4 else 3
    pw = w / n
    parts = []
    for k in range(n):
        x0 = -w / 2 + k * pw
        z = (d / 2 - 0.02) if k % 2 else (-d / 2 + 0.02)
        z_next = (-d / 2 + 0.02) if k % 2 else (d / 2 - 0.02)
        a = np.array([x0, 0.0, z])
        b = np.array([x0 + pw, 0.0, z_next])
        for p_ in (a, b):
            parts.append(rod((p_[0], 0, p_[2]), (p_[0], h, p_[2]), 0.018, wood, "stile", 8))
        mid = (a + b) / 2
        length = float(np.hypot(b[0] - a[0], b[2] - a[2]))
        ang = float(np.degrees(np.arctan2(b[2] - a[2], b[0] - a[0])))
        for y, hh, col, nm in (
            (h * 0.5, h * 0.86, cloth, "panel"),
            (h - 0.02, 0.04, wood, "rail"),
            (0.06, 0.04, wood, "rail"),
        ):
            m = box_span((-length / 2 + 0.02, -hh / 2, -0.006), (length / 2 - 0.02, hh / 2, 0.006), col, nm)
            m.apply_transform(trimesh.transformations.rotation_matrix(-np.radians(ang), [0, 1, 0]))
            m.apply_translation([mid[0], y, mid[2]])
            parts.append(m)
    return parts


def _cheval(w, h, d, s: Style):
    """A standing mirror swung between two posts on feet."""
    wood = s.color("wood")
    parts = []
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.02)
        parts += [
            box_span((x - 0.02, 0, -d / 2), (x + 0.02, 0.04, d / 2), wood, "foot"),
            box_span((x - 0.02, 0.04, -0.02), (x + 0.02, h * 0.75, 0.02), wood, "post"),
        ]
    frame_w = w - 0.1
    mirror = box_span((-frame_w / 2, -h * 0.46, -0.015), (frame_w / 2, h * 0.46, 0.015), wood, "mirror_frame")
    glass = box_span(
        (-frame_w / 2 + 0.03, -h * 0.46 + 0.03, 0.015), (frame_w / 2 - 0.03, h * 0.46 - 0.03, 0.02), MIRROR, "mirror"
    )
    for m in (mirror, glass):
        m.apply_transform(trimesh.transformations.rotation_matrix(np.radians(-6), [1, 0, 0]))
        m.apply_translation([0, h * 0.52, 0])
        parts.append(m)
    return parts


def _cat_tree(w, h, d, s: Style):
    """Sisal posts carrying carpeted platforms and a box den."""
    carpet = s.color("fabric") if s.get("color") else (200, 185, 160, 255)
    sisal = (200, 170, 120, 255)
    parts = [
        box_span((-w / 2, 0, -d / 2), (w / 2, 0.03, d / 2), carpet, "base"),
        box_span((-w / 2 + 0.02, 0.03, -d / 2 + 0.02), (w * 0.1, 0.33, d / 2 - 0.02), carpet, "den"),
        box_span((-w * 0.3, 0.08, d / 2 - 0.021), (-w * 0.05, 0.25, d / 2 - 0.019), (60, 50, 40, 255), "den_hole"),
    ]
    levels = (
        (w * 0.25, 0.03, h * 0.5, (-w * 0.05, w / 2, -d / 2 + 0.05, d * 0.2)),
        (-w * 0.25, 0.33, h * 0.75, (-w / 2, w * 0.05, -d * 0.1, d / 2)),
        (w * 0.1, h * 0.5, h - 0.03, (-w * 0.25, w * 0.4, -d / 2, d * 0.25)),
    )
    for x, y0, y1, (a0, a1, b0, b1) in levels:
        parts += [
            cylinder(0.045, y1 - y0, (x, y0, 0.0), sisal, "post", 12),
            box_span((a0, y1, b0), (a1, y1 + 0.03, b1), carpet, "platform"),
        ]
    parts.append(ellipsoid((0.03, 0.03, 0.03), (w * 0.3, h * 0.5 - 0.06, d * 0.22), (240, 80, 80, 255), "toy", 1))
    return parts


@generator("rail_frame", keys=("form", "items"))
def rail_frame(w, h, d, s: Style):
    """Tube frames: clothes rails, barres, parallel bars, luggage stands, airers, sawhorses, ladders, stanchions."""
    form = str(s.get("form", "garment"))
    items = str(s.get("items", "none"))
    if form == "barre":
        parts = _barre(w, h, d, s, False)
    elif form == "parallel_bars":
        parts = _barre(w, h, d, s, True)
    elif form == "luggage":
        parts = _luggage(w, h, d, s)
    elif form == "airer":
        parts = _airer(w, h, d, s)
    elif form == "sawhorse":
        parts = _sawhorse(w, h, d, s)
    elif form == "stepladder":
        parts = _stepladder(w, h, d, s)
    elif form == "ladder":
        parts = _ladder(w, h, d, s, items)
    elif form == "queue":
        parts = _queue(w, h, d, s)
    elif form == "luggage_cart":
        parts = _luggage_cart(w, h, d, s)
    elif form == "folding_screen":
        parts = _folding_screen(w, h, d, s)
    elif form == "cheval":
        parts = _cheval(w, h, d, s)
    elif form == "cat_tree":
        parts = _cat_tree(w, h, d, s)
    else:
        parts = _garment(w, h, d, s)
    return parts, []

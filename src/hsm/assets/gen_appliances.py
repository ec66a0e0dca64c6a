"""Shape families of appliances with panels: ``appliance`` (box appliances: fridges, coolers, freezers, ovens,
ranges, fryers, dryers, vending machines, ice machines, copiers, server racks, water coolers),
``cabinet_machine`` (arcade cabinets, pinball machines, jukeboxes, claw machines, popcorn carts) and
``kiosk`` (cash machines, ordering kiosks, post boxes, security gates, turnstiles).

``appliance`` parameters: ``rows`` (fronts from the bottom up, ``"KIND[:COLUMNS][*WEIGHT]"``; kinds
``door``, ``glass`` a glazed door showing stocked shelves, ``window`` a round porthole, ``oven`` a door with
a dark window and a bar handle, ``drawer``, ``controls`` a strip of knobs and a display, ``vent``,
``slot`` a pick-up flap, ``units`` rack-mounted server units, ``taps`` a water cooler's tap panel,
``panel``), ``top`` (``flat``, ``burners``, ``griddle``, ``fryer`` two oil wells with baskets, ``lid`` a
chest freezer's lid, ``glass_lid``, ``bottle`` a water cooler's bottle, ``copier`` a scanner lid and a
control panel), ``side`` (``keypad`` a vending machine's selection column), ``items`` (behind glass:
``bottles``, ``cans``, ``snacks``, ``wine``, ``ice_cream``), ``header`` (a lit sign on top), ``base``
(``plinth``, ``feet``, ``legs``, ``casters``).
"""

from __future__ import annotations

import re

import numpy as np
import trimesh

from .base import DARK, Style, generator
from .gen_casework import Row
from .parts import box_span, cylinder, cylinder_z, ellipsoid, lathe, rod
from .shapes import (
    BLACK,
    BRIGHT,
    CHROME,
    CLEAR,
    LIT,
    SCREEN,
    STEEL,
    bottle,
    bottle_lying,
    casters,
    feet,
    grille,
    knobs,
    pick,
    screen,
    text_lines,
    tilted_box,
    upper_half,
    wheel_x,
)

__all__ = ["appliance", "cabinet_machine", "kiosk"]


def _interior(kind: str, x0, x1, y0, y1, z0, z1, s: Style) -> list[trimesh.Trimesh]:
    """Stocked shelves seen through a glass door: shelves between ``y0`` and ``y1`` and what is on them."""
    out: list[trimesh.Trimesh] = []
    back = (230, 232, 235, 255)
    out.append(box_span((x0, y0, z0), (x1, y1, z0 + 0.01), back, "liner"))
    n = max(2, round((y1 - y0) / (0.3 if kind != "snacks" else 0.2)))
    for k in range(n):
        ys = y0 + (y1 - y0) * k / n
        out.append(box_span((x0, ys, z0 + 0.01), (x1, ys + 0.012, z1), (200, 205, 210, 255), "rack_shelf"))
        clear = (y1 - y0) / n - 0.02
        if kind == "snacks":
            cols = max(2, int((x1 - x0) / 0.1))
            for c in range(cols):
                cx = x0 + (x1 - x0) * (c + 0.5) / cols
                out.append(
                    box_span(
                        (cx - 0.035, ys + 0.012, z1 - 0.12),
                        (cx + 0.035, ys + min(clear, 0.14), z1 - 0.02),
                        pick(s.rng, BRIGHT),
                        "snack",
                    )
                )
                out.append(rod((cx, ys + 0.03, z0 + 0.05), (cx, ys + 0.03, z1 - 0.12), 0.02, CHROME, "spiral", 6))
        elif kind == "wine":
            cols = max(2, int((x1 - x0) / 0.09))
            for c in range(cols):
                cx = x0 + (x1 - x0) * (c + 0.5) / cols
                out += bottle_lying(
                    min(0.035, clear * 0.4),
                    (z1 - z0) * 0.8,
                    (cx, ys + 0.012 + 0.035, (z0 + z1) / 2),
                    pick(s.rng, ((40, 90, 50, 255), (90, 25, 35, 255))),
                )
        elif kind == "ice_cream":
            cols = max(2, int((x1 - x0) / 0.2))
            for c in range(cols):
                cx = x0 + (x1 - x0) * (c + 0.5) / cols
                out.append(
                    box_span(
                        (cx - 0.08, ys, z0 + 0.05),
                        (cx + 0.08, ys + 0.02, z1 - 0.05),
                        pick(
                            s.rng,
                            ((240, 200, 210, 255), (250, 240, 200, 255), (120, 70, 40, 255), (180, 220, 170, 255)),
                        ),
                        "tub",
                    )
                )
        else:
            cols = max(2, int((x1 - x0) / (0.08 if kind == "bottles" else 0.07)))
            for c in range(cols):
                cx = x0 + (x1 - x0) * (c + 0.5) / cols
                col = pick(s.rng, BRIGHT)
                if kind == "cans":
                    out.append(cylinder(0.032, min(clear * 0.7, 0.12), (cx, ys + 0.012, z1 - 0.08), col, "can", 12))
                else:
                    out += bottle(0.03, min(clear * 0.85, 0.26), (cx, ys + 0.012, z1 - 0.08), col)
    return out


def _row(kind: str, x0, x1, y0, y1, zc, zf, zmax, body, s: Style, items: str) -> list[trimesh.Trimesh]:
    g = 0.004
    out: list[trimesh.Trimesh] = []
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    if kind == "glass":
        bar = min(0.05, (x1 - x0) * 0.1)
        out += [
            box_span((x0 + g, y0 + g, zc), (x0 + g + bar, y1 - g, zf), body, "door_frame"),
            box_span((x1 - g - bar, y0 + g, zc), (x1 - g, y1 - g, zf), body, "door_frame"),
            box_span((x0 + g + bar, y0 + g, zc), (x1 - g - bar, y0 + g + bar, zf), body, "door_frame"),
            box_span((x0 + g + bar, y1 - g - bar, zc), (x1 - g - bar, y1 - g, zf), body, "door_frame"),
            box_span(
                (x0 + g + bar, y0 + g + bar, zf - 0.006), (x1 - g - bar, y1 - g - bar, zf - 0.002), CLEAR, "glass"
            ),
            box_span((x1 - g - bar * 0.8, cy - 0.25, zf), (x1 - g - bar * 0.2, cy + 0.25, zmax), CHROME, "handle"),
        ]
        return out
    if kind == "window":
        r = min(x1 - x0, y1 - y0) * 0.36
        out += [
            box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "front"),
            cylinder_z(r, zf, zf + 0.015, (cx, cy), CHROME, "door_ring", 32),
            cylinder_z(r * 0.75, zf + 0.015, zf + 0.02, (cx, cy), (70, 80, 95, 255), "porthole", 32),
        ]
        return out
    if kind == "oven":
        out += [
            box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "oven_door"),
            box_span(
                (x0 + (x1 - x0) * 0.15, y0 + (y1 - y0) * 0.2, zf),
                (x1 - (x1 - x0) * 0.15, y1 - (y1 - y0) * 0.3, zf + 0.002),
                (30, 30, 35, 255),
                "oven_window",
            ),
            rod(
                (x0 + 0.06, y1 - (y1 - y0) * 0.12, zmax - 0.012),
                (x1 - 0.06, y1 - (y1 - y0) * 0.12, zmax - 0.012),
                0.011,
                CHROME,
                "handle",
            ),
        ]
        return out
    if kind == "controls":
        out.append(box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), (50, 50, 55, 255), "control_panel"))
        n = max(2, int((x1 - x0) / 0.12))
        out += knobs(
            x0 + 0.04, x1 - (x1 - x0) * 0.3, cy, zf, n, min(0.02, (y1 - y0) * 0.3), CHROME, depth=min(0.02, zmax - zf)
        )
        out.append(
            box_span(
                (x1 - (x1 - x0) * 0.25, cy - (y1 - y0) * 0.2, zf),
                (x1 - 0.04, cy + (y1 - y0) * 0.2, zf + 0.002),
                LIT,
                "display",
            )
        )
        return out
    if kind == "vent":
        out.append(box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "front"))
        out += grille(x0 + 0.04, x1 - 0.04, y0 + 0.03, y1 - 0.03, zf, zf + 0.003, max(3, int((y1 - y0) / 0.03)), DARK)
        return out
    if kind == "slot":
        out += [
            box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), (40, 40, 45, 255), "front"),
            box_span(
                (x0 + (x1 - x0) * 0.15, y0 + (y1 - y0) * 0.3, zf),
                (x1 - (x1 - x0) * 0.15, y1 - (y1 - y0) * 0.25, zf + 0.004),
                (20, 20, 22, 255),
                "flap",
            ),
        ]
        return out
    if kind == "units":
        n = max(4, int((y1 - y0) / 0.09))
        out.append(box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zc + 0.005), BLACK, "rack_frame"))
        for k in range(n):
            ya = y0 + (y1 - y0) * k / n
            if s.rng.uniform() < 0.2:
                continue
            yb = ya + (y1 - y0) / n * 0.85
            out.append(box_span((x0 + 0.03, ya, zc), (x1 - 0.03, yb, zf - 0.01), (55, 55, 60, 255), "server"))
            for j in range(4):
                led = (80, 220, 90, 255) if (j + k) % 3 else (240, 170, 40, 255)
                lx = x0 + 0.05 + 0.02 * j
                out.append(
                    box_span(
                        (lx, (ya + yb) / 2 - 0.004, zf - 0.01),
                        (lx + 0.008, (ya + yb) / 2 + 0.004, zf - 0.008),
                        led,
                        "led",
                    )
                )
            out += grille(
                x1 - (x1 - x0) * 0.45,
                x1 - 0.05,
                ya + 0.01,
                yb - 0.01,
                zf - 0.01,
                zf - 0.008,
                3,
                (35, 35, 38, 255),
                vertical=True,
                name="vent",
            )
        out += [
            box_span((x0 + g, y0 + g, zf), (x0 + 0.025, y1 - g, zmax), BLACK, "door_post"),
            box_span((x1 - 0.025, y0 + g, zf), (x1 - g, y1 - g, zmax), BLACK, "door_post"),
        ]
        return out
    if kind == "taps":
        out += [
            box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "front"),
            box_span(
                (x0 + (x1 - x0) * 0.15, y0 + 0.02, zf - 0.06),
                (x1 - (x1 - x0) * 0.15, y0 + (y1 - y0) * 0.35, zf),
                (40, 40, 45, 255),
                "recess",
            ),
        ]
        for k, col in enumerate(((60, 110, 200, 255), (200, 50, 50, 255))):
            x = cx + (k - 0.5) * (x1 - x0) * 0.35
            out.append(
                box_span((x - 0.015, y0 + (y1 - y0) * 0.55, zf), (x + 0.015, y0 + (y1 - y0) * 0.7, zmax), col, "tap")
            )
        return out
    if kind == "drawer":
        out += [
            box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "drawer"),
            box_span((cx - (x1 - x0) * 0.3, y1 - 0.05, zf), (cx + (x1 - x0) * 0.3, y1 - 0.035, zmax), CHROME, "handle"),
        ]
        return out
    if kind == "panel":
        out.append(box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "panel"))
        return out
    # door
    out += [
        box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, "door"),
        box_span(
            (x1 - 0.06, cy - min(0.3, (y1 - y0) * 0.35), zf),
            (x1 - 0.04, cy + min(0.3, (y1 - y0) * 0.35), zmax),
            CHROME,
            "handle",
        ),
    ]
    return out


@generator("appliance", keys=("rows", "top", "side", "items", "header", "base"))
def appliance(w, h, d, s: Style):
    """A box appliance with panel fronts (doors, glass doors, portholes, oven doors, controls) and a working top."""
    body = s.color("light") if not s.get("material") else s.color("metal")
    rows = parse_rows_appliance(s.get("rows"))
    top = str(s.get("top", "flat"))
    side = str(s.get("side", "none"))
    items = str(s.get("items", "bottles"))
    base = str(s.get("base", "plinth"))
    header = s.flag("header", False)
    parts: list[trimesh.Trimesh] = []
    zmax = d / 2
    zf = zmax - 0.03
    zc = zf - 0.03
    yb = {"plinth": 0.06, "feet": 0.04, "legs": 0.15, "casters": 0.12}.get(base, 0.06)
    yb = min(yb, h * 0.15)
    if base == "legs":
        parts += feet(w, d, yb, STEEL, 0.05)
    elif base == "casters":
        parts += casters(w, d, yb, inset=0.06)
    elif base == "feet":
        parts += feet(w, d, yb, DARK, 0.04)
    else:
        parts.append(box_span((-w / 2 + 0.02, 0, -d / 2 + 0.02), (w / 2 - 0.02, yb, zc - 0.03), DARK, "plinth"))
    # what sits on top takes height from the body
    top_h = {
        "bottle": min(0.45, h * 0.4),
        "copier": 0.12,
        "lid": 0.06,
        "glass_lid": 0.08,
        "burners": 0.1,
        "griddle": 0.08,
        "fryer": 0.12,
    }.get(top, 0.0)
    hdr = min(0.18, h * 0.1) if header else 0.0
    y1 = h - top_h - hdr
    x_side = w / 2 - (min(0.28, w * 0.28) if side == "keypad" else 0.0)
    parts.append(box_span((-w / 2, yb, -d / 2), (w / 2, y1, zc), body, "body"))
    total = sum(r.weight for r in rows)
    y = yb
    for k, row in enumerate(rows):
        ry1 = y + (y1 - yb) * row.weight / total if k < len(rows) - 1 else y1
        cw = (x_side + w / 2) / row.columns
        for c in range(row.columns):
            xa, xb = -w / 2 + c * cw, -w / 2 + (c + 1) * cw
            if row.kind == "glass":
                parts += _interior(items, xa + 0.05, xb - 0.05, y + 0.05, ry1 - 0.05, -d / 2 + 0.05, zc, s)
            parts += _row(row.kind, xa, xb, y, ry1, zc, zf, zmax, body, s, items)
        y = ry1
    if any(r.kind == "glass" for r in rows):
        # a glazed cabinet is hollow: cut the body back to a shell behind the glass rows
        parts[parts.index(next(p for p in parts if p.metadata.get("part") == "body"))] = box_span(
            (-w / 2, yb, -d / 2), (w / 2, y1, -d / 2 + 0.04), body, "back_wall"
        )
        parts += [
            box_span((-w / 2, yb, -d / 2 + 0.04), (-w / 2 + 0.04, y1, zc), body, "side"),
            box_span((x_side - 0.04, yb, -d / 2 + 0.04), (w / 2, y1, zc), body, "side"),
            box_span((-w / 2 + 0.04, y1 - 0.04, -d / 2 + 0.04), (x_side - 0.04, y1, zc), body, "ceiling"),
        ]
    if side == "keypad":
        sx0 = x_side
        parts += [
            box_span((sx0, yb, zc), (w / 2, y1, zf), (50, 50, 55, 255), "selection_panel"),
            box_span((sx0 + 0.03, y1 - 0.35, zf), (w / 2 - 0.03, y1 - 0.22, zf + 0.003), LIT, "display"),
        ]
        for r in range(4):
            for c in range(3):
                bx = sx0 + 0.04 + (w / 2 - sx0 - 0.08) * (c + 0.5) / 3
                by = y1 - 0.45 - r * 0.05
                parts.append(
                    box_span((bx - 0.015, by - 0.015, zf), (bx + 0.015, by + 0.015, zf + 0.008), CHROME, "key")
                )
        parts += [
            box_span((sx0 + 0.06, y1 - 0.75, zf), (w / 2 - 0.06, y1 - 0.7, zf + 0.005), BLACK, "coin_slot"),
            box_span((sx0 + 0.05, yb + 0.1, zf), (w / 2 - 0.05, yb + 0.2, zf + 0.005), BLACK, "change_cup"),
        ]
    if header:
        parts += [
            box_span((-w / 2, y1, -d / 2), (w / 2, y1 + hdr, zmax), body, "header"),
            box_span(
                (-w / 2 + 0.04, y1 + 0.03, zmax - 0.002),
                (w / 2 - 0.04, y1 + hdr - 0.03, zmax),
                s.accent("plastic"),
                "sign",
            ),
        ]
    yt = y1 + hdr
    if top == "burners":
        parts.append(box_span((-w / 2, yt, -d / 2), (w / 2, yt + 0.02, zmax), (45, 45, 48, 255), "cooktop"))
        nx = max(2, round(w / 0.3))
        for i in range(nx):
            for j in range(2):
                x = -w / 2 + w * (i + 0.5) / nx
                z = -d / 2 + d * (j + 0.5) / 2
                r = min(w / nx, d / 2) * 0.32
                parts += [
                    cylinder(r, 0.02, (x, yt + 0.02, z), (25, 25, 25, 255), "burner", 20),
                    box_span((x - r, yt + 0.04, z - 0.01), (x + r, yt + 0.055, z + 0.01), (30, 30, 30, 255), "grate"),
                    box_span((x - 0.01, yt + 0.04, z - r), (x + 0.01, yt + 0.055, z + r), (30, 30, 30, 255), "grate"),
                ]
        parts.append(box_span((-w / 2, yt + 0.02, -d / 2), (w / 2, h, -d / 2 + 0.04), STEEL, "backguard"))
    elif top == "griddle":
        parts += [
            box_span((-w / 2, yt, -d / 2), (w / 2, yt + 0.03, zmax), (40, 40, 42, 255), "plate"),
            box_span((-w / 2, yt + 0.03, -d / 2), (w / 2, h, -d / 2 + 0.03), STEEL, "splash"),
            box_span((-w / 2, yt + 0.03, -d / 2 + 0.03), (-w / 2 + 0.02, h, zmax - 0.05), STEEL, "splash"),
            box_span((w / 2 - 0.02, yt + 0.03, -d / 2 + 0.03), (w / 2, h, zmax - 0.05), STEEL, "splash"),
        ]
    elif top == "fryer":
        parts.append(box_span((-w / 2, yt, -d / 2), (w / 2, yt + 0.02, zmax), STEEL, "deck"))
        for sx in (-1, 1):
            cx = sx * w / 4
            parts += [
                box_span(
                    (cx - w * 0.2, yt + 0.02, -d * 0.3),
                    (cx + w * 0.2, yt + 0.025, d * 0.25),
                    (190, 150, 60, 255),
                    "oil",
                ),
                box_span((cx - w * 0.18, yt + 0.025, -d * 0.25), (cx + w * 0.18, h - 0.04, d * 0.05), CHROME, "basket"),
                rod((cx, h - 0.04, d * 0.05), (cx, h - 0.02, d * 0.35), 0.012, BLACK, "basket_handle"),
            ]
        parts.append(box_span((-w / 2, yt + 0.02, -d / 2), (w / 2, h, -d / 2 + 0.04), STEEL, "flue"))
    elif top in ("lid", "glass_lid"):
        col = body if top == "lid" else CLEAR
        if top == "glass_lid":
            parts += _interior("ice_cream", -w / 2 + 0.05, w / 2 - 0.05, y1 - 0.2, y1, -d / 2 + 0.05, d / 2 - 0.05, s)[
                1:
            ]
            parts[parts.index(next(p for p in parts if p.metadata.get("part") == "body"))] = box_span(
                (-w / 2, yb, -d / 2), (w / 2, y1 - 0.2, zc), body, "body"
            )
            for sx in (-1, 1):
                parts.append(
                    box_span(
                        (sx * w / 2 - (0.04 if sx > 0 else 0), y1 - 0.2, -d / 2),
                        (sx * w / 2 + (0.04 if sx < 0 else 0), y1, zc),
                        body,
                        "wall",
                    )
                )
            for sz in (-1, 1):
                parts.append(
                    box_span(
                        (-w / 2, y1 - 0.2, sz * (zc if sz > 0 else d / 2) - (0.04 if sz > 0 else 0)),
                        (w / 2, y1, sz * (zc if sz > 0 else d / 2) + (0.04 if sz < 0 else 0)),
                        body,
                        "wall",
                    )
                )
        parts += [
            box_span((-w / 2, y1, -d / 2), (w / 2, h - 0.01, zc + 0.01), col, "lid"),
            box_span((-w * 0.2, h - 0.03, zc - 0.02), (w * 0.2, h, zc + 0.02), CHROME, "lid_handle"),
        ]
    elif top == "bottle":
        r = min(w, d) * 0.42
        parts += [
            cylinder(r * 0.35, 0.05, (0, y1, 0), (200, 200, 205, 255), "collar", 16),
            lathe(
                [
                    (0, 0),
                    (r * 0.3, 0),
                    (r * 0.35, top_h * 0.12),
                    (r, top_h * 0.3),
                    (r, top_h * 0.92),
                    (r * 0.9, top_h),
                    (0, top_h),
                ],
                (0, y1 + 0.02, 0),
                (120, 180, 230, 200),
                "bottle",
                28,
            ),
        ]
    elif top == "copier":
        parts += [
            box_span((-w / 2, y1, -d / 2), (w / 2, y1 + 0.05, zc), (235, 235, 235, 255), "scanner"),
            box_span(
                (-w / 2 + 0.02, y1 + 0.05, -d / 2 + 0.02),
                (w / 2 - 0.02, h - 0.02, zc - 0.1),
                (210, 210, 212, 255),
                "lid",
            ),
            tilted_box(
                (w * 0.4, 0.02, 0.15),
                (w * 0.2, y1 + 0.07, zf - 0.05),
                -15,
                (1, 0, 0),
                (60, 60, 65, 255),
                "control_panel",
            ),
            box_span((w * 0.1, y1 + 0.075, zf - 0.1), (w * 0.25, y1 + 0.085, zf - 0.02), LIT, "display"),
            box_span((-w / 2 - 0.0, y1 - 0.25, -d * 0.1), (-w / 2 + 0.001, y1 - 0.2, d * 0.3), DARK, "slot"),
        ]
        parts.append(box_span((-w / 2, y1 - 0.35, -d * 0.15), (-w / 2 + 0.02, y1 - 0.34, d * 0.25), DARK, "paper_tray"))
    return parts, []


def parse_rows_appliance(spec):
    """The ``rows`` spec of :func:`appliance` (same syntax as casework rows, more kinds)."""
    items = spec if isinstance(spec, (list, tuple)) and spec else ["door"]
    rx = re.compile(
        r"^\s*(door|glass|window|oven|drawer|controls|vent|slot|units|taps|panel)\s*(?::\s*(\d+))?\s*"
        r"(?:\*\s*([0-9.]+))?\s*$"
    )
    out = []
    for it in items:
        m = rx.match(str(it).lower())
        if m is None:
            return [Row("door", 1, 1.0)]
        out.append(Row(m.group(1), max(1, min(8, int(m.group(2) or 1))), max(0.05, float(m.group(3) or 1.0))))
    return out


@generator("cabinet_machine", keys=("form",))
def cabinet_machine(w, h, d, s: Style):
    """Amusement cabinets: an arcade machine, a pinball table, a jukebox, a claw machine, a popcorn cart."""
    form = str(s.get("form", "arcade"))
    body = s.color("plastic")
    parts: list[trimesh.Trimesh] = []
    if form == "arcade":
        deck_y = h * 0.5
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, deck_y, d / 2 - 0.15), body, "base"),
            box_span((-w / 2, deck_y, -d / 2), (w / 2, h, -d / 2 + d * 0.35), body, "tower"),
            tilted_box((w, 0.05, 0.3), (0, deck_y + 0.02, d / 2 - 0.16), -12, (1, 0, 0), BLACK, "control_deck"),
            tilted_box(
                (w * 0.86, h * 0.3, 0.02), (0, deck_y + h * 0.22, -d / 2 + d * 0.42), -18, (1, 0, 0), SCREEN, "screen"
            ),
            box_span((-w / 2, h * 0.85, -d / 2 + d * 0.35), (w / 2, h * 0.95, -d / 2 + d * 0.6), body, "hood"),
            box_span(
                (-w / 2 + 0.03, h * 0.85, -d / 2 + d * 0.6 - 0.005),
                (w / 2 - 0.03, h * 0.94, -d / 2 + d * 0.6),
                LIT,
                "marquee",
            ),
            box_span(
                (-w * 0.15, deck_y * 0.4, d / 2 - 0.16), (w * 0.15, deck_y * 0.6, d / 2 - 0.15), DARK, "coin_door"
            ),
        ]
        for sx in (-1, 1):
            x = sx * w * 0.22
            parts += [
                rod((x, deck_y + 0.05, d / 2 - 0.12), (x, deck_y + 0.12, d / 2 - 0.12), 0.006, DARK, "stick"),
                ellipsoid((0.018, 0.018, 0.018), (x, deck_y + 0.13, d / 2 - 0.12), BRIGHT[0], "ball_top", 1),
            ]
            for k in range(3):
                parts.append(
                    cylinder(
                        0.012,
                        0.015,
                        (x + sx * (0.05 + 0.035 * k) * -1 + 0.0, deck_y + 0.05, d / 2 - 0.2),
                        BRIGHT[1 + k],
                        "button",
                        10,
                    )
                )
        return parts, []
    if form == "pinball":
        leg_h = 0.75
        parts += [
            tilted_box((w, 0.2, d * 0.75), (0, leg_h + 0.1, d / 2 - d * 0.375), -6, (1, 0, 0), body, "cabinet"),
            tilted_box(
                (w - 0.06, 0.01, d * 0.72), (0, leg_h + 0.205, d / 2 - d * 0.375), -6, (1, 0, 0), CLEAR, "glass"
            ),
            box_span((-w / 2, leg_h + 0.15, -d / 2), (w / 2, h, -d / 2 + 0.2), body, "backbox"),
            box_span(
                (-w / 2 + 0.04, leg_h + 0.3, -d / 2 + 0.2), (w / 2 - 0.04, h - 0.05, -d / 2 + 0.202), LIT, "backglass"
            ),
        ]
        for k in range(5):
            a = 2 * np.pi * k / 5
            parts.append(
                cylinder(
                    0.03,
                    0.05,
                    (w * 0.2 * np.cos(a), leg_h + 0.16 + 0.02 * k, d * 0.05 + 0.12 * np.sin(a)),
                    BRIGHT[k],
                    "bumper",
                    12,
                )
            )
        for sx in (-1, 1):
            for z in (d / 2 - 0.05, -d / 2 + 0.25):
                parts.append(
                    box_span(
                        (sx * (w / 2 - 0.04) - 0.02, 0, z - 0.02),
                        (sx * (w / 2 - 0.04) + 0.02, leg_h + 0.03, z + 0.02),
                        CHROME,
                        "leg",
                    )
                )
        return parts, []
    if form == "jukebox":
        r = w / 2
        arch_y = h - r * 0.9
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, arch_y, d / 2), (120, 40, 30, 255), "body"),
            box_span(
                (-w / 2 + 0.06, h * 0.4, d / 2 - 0.004),
                (w / 2 - 0.06, arch_y, d / 2 - 0.002),
                (250, 205, 120, 255),
                "window",
            ),
            box_span(
                (-w / 2 + 0.12, h * 0.45, d / 2 - 0.002),
                (w / 2 - 0.12, arch_y - 0.04, d / 2),
                (40, 40, 45, 255),
                "record_bay",
            ),
            box_span(
                (-w / 2 + 0.06, h * 0.08, d / 2 - 0.005), (w / 2 - 0.06, h * 0.3, d / 2), (200, 170, 80, 255), "grille"
            ),
        ]
        arch = cylinder_z(r, -d / 2, d / 2, (0, arch_y), (120, 40, 30, 255), "arch", 32, (1.0, 0.9))
        parts.append(upper_half(arch, arch_y, (120, 40, 30, 255), "arch"))
        for k in range(5):
            parts.append(
                box_span(
                    (-w / 2 + 0.02, h * 0.08 + k * 0.1, d / 2 - 0.01),
                    (-w / 2 + 0.04, h * 0.12 + k * 0.1, d / 2),
                    BRIGHT[k],
                    "light",
                )
            )
        return parts, []
    if form == "claw":
        base_h = h * 0.4
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, base_h, d / 2), body, "base"),
            box_span((-w / 2, h - 0.15, -d / 2), (w / 2, h, d / 2), body, "top_box"),
            box_span((-w / 2 + 0.03, h - 0.12, d / 2 - 0.002), (w / 2 - 0.03, h - 0.03, d / 2), LIT, "marquee"),
        ]
        for x in (-w / 2, w / 2 - 0.03):
            for z in (-d / 2, d / 2 - 0.03):
                parts.append(box_span((x, base_h, z), (x + 0.03, h - 0.15, z + 0.03), CHROME, "post"))
        parts += [
            box_span((-w / 2 + 0.03, base_h, d / 2 - 0.02), (w / 2 - 0.03, h - 0.15, d / 2 - 0.012), CLEAR, "glass"),
            box_span((-w / 2 + 0.03, base_h, -d / 2 + 0.012), (w / 2 - 0.03, h - 0.15, -d / 2 + 0.02), CLEAR, "glass"),
            box_span((-w / 2 + 0.012, base_h, -d / 2 + 0.03), (-w / 2 + 0.02, h - 0.15, d / 2 - 0.03), CLEAR, "glass"),
            box_span((w / 2 - 0.02, base_h, -d / 2 + 0.03), (w / 2 - 0.012, h - 0.15, d / 2 - 0.03), CLEAR, "glass"),
            rod((0.05, h - 0.15, 0), (0.05, base_h + 0.4, 0), 0.004, CHROME, "cable"),
        ]
        for k in range(3):
            a = 2 * np.pi * k / 3
            parts.append(
                rod(
                    (0.05, base_h + 0.4, 0),
                    (0.05 + 0.05 * np.cos(a), base_h + 0.32, 0.05 * np.sin(a)),
                    0.006,
                    CHROME,
                    "claw",
                )
            )
        for _ in range(12):
            px = -w / 2 + 0.12 + (w - 0.24) * s.rng.uniform()
            pz = -d / 2 + 0.12 + (d - 0.24) * s.rng.uniform()
            parts.append(ellipsoid((0.06, 0.06, 0.06), (px, base_h + 0.06, pz), pick(s.rng, BRIGHT), "prize", 1))
        parts.append(
            tilted_box((w - 0.1, 0.03, 0.12), (0, base_h - 0.02, d / 2 - 0.06), -10, (1, 0, 0), DARK, "controls")
        )
        return parts, []
    # popcorn cart: a red cart on wheels with a glass kettle cabinet on top
    cart_h = h * 0.55
    red = (190, 35, 35, 255)
    parts += [
        box_span((-w / 2 + 0.02, 0.15, -d / 2 + 0.02), (w / 2 - 0.02, cart_h, d / 2 - 0.02), red, "cart"),
        wheel_x(0.15, 0.04, (-w / 2 + 0.02, 0.15, 0), BLACK, "wheel", 24),
        wheel_x(0.15, 0.04, (w / 2 - 0.02, 0.15, 0), BLACK, "wheel", 24),
        box_span((-0.03, 0, d / 2 - 0.12), (0.03, 0.15, d / 2 - 0.06), DARK, "foot"),
        box_span((-w / 2 + 0.02, cart_h, -d / 2 + 0.02), (w / 2 - 0.02, cart_h + 0.03, d / 2 - 0.02), red, "deck"),
        box_span(
            (-w / 2 + 0.05, cart_h + 0.03, -d / 2 + 0.05),
            (w / 2 - 0.05, cart_h + 0.15, d / 2 - 0.05),
            (245, 220, 130, 255),
            "popcorn",
        ),
        box_span((-w / 2 + 0.02, h - 0.1, -d / 2 + 0.02), (w / 2 - 0.02, h, d / 2 - 0.02), red, "roof"),
    ]
    for x in (-w / 2 + 0.02, w / 2 - 0.05):
        for z in (-d / 2 + 0.02, d / 2 - 0.05):
            parts.append(box_span((x, cart_h + 0.03, z), (x + 0.03, h - 0.1, z + 0.03), red, "post"))
    parts += [
        box_span((-w / 2 + 0.05, cart_h + 0.03, d / 2 - 0.04), (w / 2 - 0.05, h - 0.1, d / 2 - 0.035), CLEAR, "glass"),
        rod((0, h - 0.1, 0), (0, h * 0.8, 0), 0.01, CHROME, "kettle_rod"),
        lathe([(0, 0), (0.1, 0), (0.12, 0.12), (0, 0.12)], (0, h * 0.8 - 0.12, 0), CHROME, "kettle", 20),
    ]
    return parts, []


@generator("kiosk", keys=("form",))
def kiosk(w, h, d, s: Style):
    """Self-service and street furniture: cash machine, ordering kiosk, post box, security gate, turnstile."""
    form = str(s.get("form", "atm"))
    body = s.color("metal") if not s.get("color") else s.color("metal")
    parts: list[trimesh.Trimesh] = []
    if form == "atm":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.75, d / 2 - 0.1), body, "body"),
            box_span((-w / 2, h * 0.75, -d / 2), (w / 2, h, d / 2 - 0.25), body, "head"),
            box_span((-w / 2, h * 0.75, d / 2 - 0.25), (w / 2, h * 0.92, d / 2 - 0.24), (40, 40, 45, 255), "hood_back"),
            tilted_box((w - 0.1, 0.02, 0.25), (0, h * 0.72, d / 2 - 0.12), -15, (1, 0, 0), (60, 60, 65, 255), "shelf"),
        ]
        parts += screen(-w * 0.3, w * 0.3, h * 0.78, h * 0.9, d / 2 - 0.24, LIT)
        for r in range(4):
            for c in range(3):
                bx = -0.06 + 0.04 * c
                parts.append(
                    box_span(
                        (bx - 0.015, h * 0.735 + 0.0, d / 2 - 0.2 + 0.035 * r),
                        (bx + 0.015, h * 0.735 + 0.012, d / 2 - 0.17 + 0.035 * r),
                        CHROME,
                        "key",
                    )
                )
        parts += [
            box_span((w * 0.15, h * 0.6, d / 2 - 0.1), (w * 0.4, h * 0.63, d / 2 - 0.095), BLACK, "cash_slot"),
            box_span(
                (-w * 0.4, h * 0.62, d / 2 - 0.1), (-w * 0.25, h * 0.64, d / 2 - 0.095), (60, 200, 90, 255), "card_slot"
            ),
            box_span(
                (-w / 2 + 0.03, h * 0.95, d / 2 - 0.25),
                (w / 2 - 0.03, h * 0.99, d / 2 - 0.249),
                s.accent("plastic"),
                "sign",
            ),
        ]
        return parts, []
    if form == "order":
        parts += [
            box_span((-w * 0.35, 0, -d / 2), (w * 0.35, 0.04, d / 2), DARK, "foot"),
            box_span((-w * 0.12, 0.04, -d * 0.2), (w * 0.12, h * 0.45, d * 0.2), body, "pillar"),
            box_span((-w / 2, h * 0.45, -d * 0.25), (w / 2, h, d * 0.1), body, "head"),
        ]
        parts += screen(-w / 2 + 0.03, w / 2 - 0.03, h * 0.5, h - 0.04, d * 0.1, LIT)
        parts += [
            box_span((-w * 0.3, h * 0.4, d * 0.1), (w * 0.3, h * 0.45, d * 0.25), (60, 60, 65, 255), "card_shelf"),
            box_span((-w * 0.08, h * 0.45, d * 0.12), (w * 0.08, h * 0.47, d * 0.22), BLACK, "card_reader"),
        ]
        return parts, []
    if form == "postbox":
        col = s.color("plastic") if s.get("color") else (40, 70, 150, 255)
        body_h = h * 0.82
        parts += feet(w, d, h - body_h, DARK, 0.05)
        parts += [box_span((-w / 2, h - body_h, -d / 2), (w / 2, h - w / 2, d / 2), col, "body")]
        dome = cylinder_z(w / 2, -d / 2, d / 2, (0, h - w / 2), col, "dome", 24)
        parts += [
            upper_half(dome, h - w / 2, col, "dome"),
            box_span((-w * 0.35, h * 0.7, d / 2 - 0.002), (w * 0.35, h * 0.76, d / 2), DARK, "slot"),
        ]
        parts += text_lines(-w * 0.3, w * 0.3, h * 0.4, h * 0.6, d / 2 - 0.001, 2, (240, 240, 240, 255), s.rng, 0.001)
        return parts, []
    if form == "gate":
        for x in (-w / 2 + 0.06, w / 2 - 0.06):
            parts += [
                box_span((x - 0.06, 0, -d / 2), (x + 0.06, 0.03, d / 2), DARK, "foot"),
                box_span((x - 0.02, 0.03, -d / 2 + 0.02), (x + 0.02, h, d / 2 - 0.02), CLEAR, "panel"),
                box_span((x - 0.025, 0.03, -d / 2), (x + 0.025, h, -d / 2 + 0.03), (220, 220, 225, 255), "post"),
                box_span((x - 0.025, 0.03, d / 2 - 0.03), (x + 0.025, h, d / 2), (220, 220, 225, 255), "post"),
                box_span(
                    (x - 0.025, h - 0.08, -d / 2 + 0.03), (x + 0.025, h, d / 2 - 0.03), (220, 220, 225, 255), "cap"
                ),
            ]
        return parts, []
    # turnstile: a waist-high cabinet with a three-arm tripod barrier
    parts += [
        box_span((-w / 2, 0, -d / 2), (-w / 2 + 0.25, h, d / 2), STEEL, "cabinet"),
        box_span((-w / 2, h - 0.02, -d / 2), (-w / 2 + 0.25, h, d / 2), (60, 60, 65, 255), "top"),
        box_span(
            (-w / 2 + 0.06, h - 0.025, d / 2 - 0.2),
            (-w / 2 + 0.19, h - 0.02, d / 2 - 0.08),
            (80, 200, 100, 255),
            "reader",
        ),
    ]
    hub = (-w / 2 + 0.25, h * 0.85, 0.0)
    parts.append(cylinder_z(0.05, -0.04, 0.04, (hub[0] + 0.03, hub[1]), CHROME, "hub", 16))
    for k in range(3):
        a = np.pi / 2 + 2 * np.pi * k / 3
        end = (
            min(w / 2 - 0.02, hub[0] + 0.03 + (w - 0.32) * (0.5 + 0.5 * np.cos(a))),
            hub[1] - 0.25 * (1 - np.sin(a)),
            0.2 * np.cos(a),
        )
        parts.append(rod((hub[0] + 0.03, hub[1], 0.0), end, 0.018, CHROME, "arm"))
    return parts, []

"""Shape family ``container``: buckets, barrels, crates, planters, bins, baskets, cages, tanks, carts and cases.

Parameters: ``form`` (``bucket``, ``mop_bucket``, ``barrel``, ``crate``, ``planter``, ``tote`` a lidded
storage bin, ``basket``, ``cylinder`` a lidded round bin or stand, ``litter_box``, ``cage`` a bird cage,
``wire_crate`` a dog crate, ``tank`` an aquarium or terrarium, ``cart`` a shopping cart, ``laundry_cart``,
``toolbox``, ``suitcase``, ``tiered`` a stepped display of crates, ``shopping_basket``, ``sharps``, ``hot_tub``);
``contents`` (``none``, ``flowers``, ``plants``, ``umbrellas``, ``water``, ``fruit``, ``soil``, ``ice``,
``laundry``); ``lid``; ``handle``.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, METAL, Style, generator
from .parts import box_span, cylinder, ellipsoid, frustum, lathe, rod
from .shapes import (
    BLACK,
    BRIGHT,
    CHROME,
    CLEAR,
    RED,
    WATER,
    WOOD_DARK,
    YELLOW,
    blob,
    casters,
    pick,
    tube_loop,
    wheel_x,
)

__all__ = ["container"]

GOLD_BAR = (205, 175, 90, 255)

_FLOWER = ((220, 60, 90, 255), (245, 200, 60, 255), (240, 240, 240, 255), (200, 90, 200, 255), (240, 120, 60, 255))
_LEAF = ((60, 130, 60, 255), (45, 110, 55, 255), (85, 150, 70, 255))


def _contents(
    kind: str, r: float, y: float, top: float, cx: float, cz: float, s: Style, sx: float = 1.0, sz: float = 1.0
) -> list[trimesh.Trimesh]:
    """What fills an open container of radius ``r`` (scaled ``sx``, ``sz``) whose rim is at ``y``; up to ``top``."""
    rng = s.rng
    out: list[trimesh.Trimesh] = []
    if kind == "flowers":
        n = 9
        for k in range(n):
            a = 2 * np.pi * k / n + float(rng.uniform(0, 0.4))
            rr = r * 0.55 * float(rng.uniform(0.2, 1.0))
            px, pz = cx + rr * np.cos(a) * sx, cz + rr * np.sin(a) * sz
            fy = y + (top - y) * float(rng.uniform(0.55, 0.85))
            out += [
                rod((cx + (px - cx) * 0.3, y - 0.05, cz + (pz - cz) * 0.3), (px, fy, pz), 0.004, _LEAF[1], "stem", 5),
                blob((0.035, 0.03, 0.035), (px, min(top - 0.03, fy + 0.02), pz), pick(rng, _FLOWER), "bloom"),
            ]
        out.append(
            blob((r * 0.7 * sx, (top - y) * 0.18, r * 0.7 * sz), (cx, y + (top - y) * 0.15, cz), _LEAF[0], "foliage")
        )
        return out
    if kind == "plants":
        for k in range(5):
            a = 2 * np.pi * k / 5
            out.append(
                blob(
                    (r * 0.45 * sx, (top - y) * 0.35, r * 0.45 * sz),
                    (cx + r * 0.35 * np.cos(a) * sx, y + (top - y) * 0.4, cz + r * 0.35 * np.sin(a) * sz),
                    pick(rng, _LEAF),
                    "foliage",
                )
            )
        out.append(
            blob((r * 0.5 * sx, (top - y) * 0.45, r * 0.5 * sz), (cx, top - (top - y) * 0.45, cz), _LEAF[2], "foliage")
        )
        return out
    if kind == "umbrellas":
        for k in range(4):
            a = 2 * np.pi * k / 4 + 0.4
            px, pz = cx + r * 0.4 * np.cos(a), cz + r * 0.4 * np.sin(a)
            col = pick(rng, BRIGHT[:6])
            out += [
                rod(
                    (px, y * 0.3, pz), (px + 0.02 * np.cos(a), top - 0.08, pz + 0.02 * np.sin(a)), 0.006, DARK, "shaft"
                ),
                frustum(0.035, 0.015, top - y - 0.1, (px, y - 0.05, pz), col, "canopy", 8),
                ellipsoid((0.015, 0.03, 0.015), (px, top - 0.04, pz), WOOD_DARK, "grip", 1),
            ]
        return out
    if kind == "fruit":
        n = 7
        col = pick(rng, ((200, 40, 40, 255), (240, 170, 40, 255), (120, 170, 50, 255), (240, 220, 80, 255)))
        fr = min(r * 0.3, (top - y) * 0.5)
        for k in range(n):
            a = 2 * np.pi * k / n
            out.append(
                ellipsoid(
                    (fr, fr, fr),
                    (cx + r * 0.45 * np.cos(a) * sx, y - fr * 0.2, cz + r * 0.45 * np.sin(a) * sz),
                    col,
                    "fruit",
                    1,
                )
            )
        out.append(ellipsoid((fr, fr, fr), (cx, y + fr * 0.5, cz), col, "fruit", 1))
        return out
    if kind == "laundry":
        out.append(
            blob((r * 0.8 * sx, (top - y) * 0.6 + 0.03, r * 0.8 * sz), (cx, y, cz), pick(rng, BRIGHT), "laundry")
        )
        return out
    if kind in ("water", "soil", "ice"):
        col = {"water": WATER, "soil": (80, 55, 35, 255), "ice": (230, 240, 250, 255)}[kind]
        out.append(cylinder(r * 0.95, 0.01, (cx, y - 0.03, cz), col, kind, 24, (sx, sz)))
    return out


@generator("container", keys=("form", "contents", "lid", "handle"))
def container(w, h, d, s: Style):
    """Open or lidded containers: buckets, barrels, crates, planters, totes, baskets, cages, tanks, carts, cases."""
    form = str(s.get("form", "bucket"))
    contents = str(s.get("contents", "none"))
    c = s.color("plastic")
    r = min(w, d) / 2
    sx, sz = w / (2 * r), d / (2 * r)
    parts: list[trimesh.Trimesh] = []
    rng = s.rng
    if form in ("bucket", "mop_bucket", "cylinder", "planter_round", "sharps"):
        body_h = h if contents == "none" else h * (0.45 if contents in ("flowers", "plants", "umbrellas") else 0.95)
        if form == "bucket" and contents == "none" and s.flag("handle", True):
            body_h = h - 0.6 * r - 0.002  # room for the bail above the rim
        if form == "mop_bucket":
            body_h = h * 0.55
            parts += casters(w * 0.85, d * 0.85, 0.06, inset=0.03)
            parts.append(box_span((-w / 2, 0.06, -d / 2), (w / 2, body_h, d / 2), YELLOW, "bucket"))
            parts += [
                box_span(
                    (-w * 0.35, body_h, -d * 0.4), (w * 0.05, body_h + h * 0.2, d * 0.1), (60, 60, 65, 255), "wringer"
                ),
                rod((-w * 0.15, body_h + h * 0.2, 0), (-w * 0.15, h, -d * 0.2), 0.012, DARK, "wringer_handle"),
                rod(
                    (w * 0.25, 0.06, -d * 0.2),
                    (w * 0.3, h * 0.98, -d * 0.35),
                    0.012,
                    (200, 200, 205, 255),
                    "mop_handle",
                ),
                blob((0.08, 0.06, 0.08), (w * 0.25, body_h - 0.05, -d * 0.15), (230, 225, 210, 255), "mop_head"),
            ]
            return parts, []
        t = 0.006 if form != "cylinder" else 0.01
        taper = 0.85 if form in ("bucket", "planter_round") else 0.98
        prof = [(0, 0), (r * taper, 0), (r, body_h - 0.01), (r, body_h), (r - t, body_h), (r * taper - t, t), (0, t)]
        parts.append(lathe(prof, (0, 0, 0), c if form != "planter_round" else s.color("ceramic"), "body", 32, (sx, sz)))
        if form == "bucket" and s.flag("handle", True):
            pts = (
                [(-r * sx * 0.98, body_h * 0.9, 0)]
                + [(-r * sx * np.cos(a), body_h + r * 0.6 * np.sin(a), 0) for a in np.linspace(0.3, np.pi - 0.3, 6)]
                + [(r * sx * 0.98, body_h * 0.9, 0)]
            )
            if body_h + r * 0.6 <= h:
                parts += tube_loop(pts, 0.004, METAL, "handle")
        if form == "sharps":
            parts.append(cylinder(r, 0.03, (0, body_h - 0.03, 0), (235, 235, 235, 255), "lid", 24, (sx, sz)))
        elif s.flag("lid", form == "cylinder"):
            parts += [
                cylinder(r, 0.02, (0, body_h - 0.02, 0), s.accent("plastic"), "lid", 32, (sx, sz)),
                box_span((-0.04, body_h, -0.01), (0.04, min(h, body_h + 0.015), 0.01), DARK, "lid_grip"),
            ]
        parts += _contents(contents, r, body_h, h, 0.0, 0.0, s, sx, sz)
        return parts, []
    if form == "hot_tub":
        clad = s.color("wood") if s.get("material") else (120, 90, 65, 255)
        shell = (235, 235, 238, 255)
        t = min(0.18, w * 0.1)
        rim = h - 0.06
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.1, d / 2), clad, "base"),
            box_span((-w / 2, 0.1, -d / 2), (w / 2, rim, -d / 2 + t), clad, "cabinet"),
            box_span((-w / 2, 0.1, d / 2 - t), (w / 2, rim, d / 2 - 0.003), clad, "cabinet"),
            box_span((-w / 2, 0.1, -d / 2 + t), (-w / 2 + t, rim, d / 2 - t), clad, "cabinet"),
            box_span((w / 2 - t, 0.1, -d / 2 + t), (w / 2, rim, d / 2 - t), clad, "cabinet"),
            box_span((-w / 2, rim, -d / 2), (w / 2, h, -d / 2 + t), shell, "rim"),
            box_span((-w / 2, rim, d / 2 - t), (w / 2, h, d / 2), shell, "rim"),
            box_span((-w / 2, rim, -d / 2 + t), (-w / 2 + t, h, d / 2 - t), shell, "rim"),
            box_span((w / 2 - t, rim, -d / 2 + t), (w / 2, h, d / 2 - t), shell, "rim"),
            box_span((-w / 2 + t, 0.1, -d / 2 + t), (w / 2 - t, h - 0.2, d / 2 - t), WATER, "water"),
            box_span((-w / 2 + t, h - 0.2, -d / 2 + t), (-w / 2 + t + 0.35, h - 0.45 + 0.2, d / 2 - t), shell, "seat"),
        ]
        for k in range(6):
            a = 2 * np.pi * k / 6
            parts.append(
                cylinder(
                    0.03,
                    0.01,
                    ((w / 2 - t - 0.25) * np.cos(a) * 0.8, h - 0.2, (d / 2 - t - 0.25) * np.sin(a) * 0.8),
                    CHROME,
                    "jet",
                    10,
                )
            )
        for k in range(1, 4):
            parts.append(
                box_span(
                    (-w / 2 + 0.01, rim * k / 4 - 0.005, d / 2 - 0.003),
                    (w / 2 - 0.01, rim * k / 4 + 0.005, d / 2),
                    WOOD_DARK,
                    "board_line",
                )
            )
        return parts, []
    if form == "barrel":
        prof = [(0, 0), (r * 0.85, 0), (r, h * 0.5), (r * 0.85, h), (0, h)]
        wood = s.color("wood")
        parts.append(lathe(prof, (0, 0, 0), wood, "staves", 32, (sx, sz)))
        for f in (0.12, 0.3, 0.7, 0.88):
            rr = r * (0.85 + 0.15 * (1 - abs(f - 0.5) * 2)) * 1.005
            parts.append(cylinder(rr, 0.025, (0, h * f - 0.0125, 0), DARK, "hoop", 32, (sx, sz)))
        return parts, []
    if form in ("crate", "tote", "planter", "litter_box", "toolbox", "laundry_cart", "shopping_basket"):
        wall = 0.012 if form != "planter" else 0.03
        col = {
            "crate": s.color("wood"),
            "planter": s.color("wood"),
            "litter_box": s.color("plastic"),
            "toolbox": RED if not s.get("color") else c,
            "laundry_cart": (120, 120, 125, 255),
        }.get(form, c)
        y0 = 0.0
        body_h = h
        if form == "laundry_cart":
            y0 = 0.12
            parts += casters(w, d, y0, inset=0.05)
        if form in ("planter",) and contents != "none":
            body_h = h * 0.45
        if form == "toolbox":
            body_h = h * 0.7
        if form == "litter_box":
            body_h = h * 0.35
        if form == "shopping_basket":
            body_h = h * 0.6
        parts += [
            box_span((-w / 2, y0, -d / 2), (w / 2, y0 + wall, d / 2), col, "floor"),
            box_span((-w / 2, y0 + wall, -d / 2), (w / 2, y0 + body_h, -d / 2 + wall), col, "wall"),
            box_span((-w / 2, y0 + wall, d / 2 - wall), (w / 2, y0 + body_h, d / 2), col, "wall"),
            box_span((-w / 2, y0 + wall, -d / 2 + wall), (-w / 2 + wall, y0 + body_h, d / 2 - wall), col, "wall"),
            box_span((w / 2 - wall, y0 + wall, -d / 2 + wall), (w / 2, y0 + body_h, d / 2 - wall), col, "wall"),
        ]
        if form == "crate":
            for k in range(1, 3):
                y = body_h * k / 3
                parts += [
                    box_span((-w / 2 - 0.0, y - 0.01, d / 2 - wall), (w / 2, y + 0.01, d / 2), DARK, "gap"),
                    box_span((-w / 2, y - 0.01, -d / 2), (w / 2, y + 0.01, -d / 2 + wall), DARK, "gap"),
                ]
        if form == "tote" or (form == "litter_box" and s.flag("lid", True)):
            lid_y = body_h if form == "tote" else h * 0.35
            if form == "tote":
                parts.append(box_span((-w / 2, h - 0.025, -d / 2), (w / 2, h, d / 2), s.accent("plastic"), "lid"))
            else:
                parts += [
                    box_span((-w / 2, lid_y, -d / 2), (w / 2, h - 0.03, -d / 2 + wall), col, "hood_wall"),
                    box_span((-w / 2, lid_y, -d / 2 + wall), (-w / 2 + wall, h - 0.03, d / 2), col, "hood_wall"),
                    box_span((w / 2 - wall, lid_y, -d / 2 + wall), (w / 2, h - 0.03, d / 2), col, "hood_wall"),
                    box_span((-w / 2, lid_y, d / 2 - wall), (-w * 0.2, h - 0.03, d / 2), col, "hood_wall"),
                    box_span((w * 0.2, lid_y, d / 2 - wall), (w / 2, h - 0.03, d / 2), col, "hood_wall"),
                    box_span((-w * 0.2, h * 0.8, d / 2 - wall), (w * 0.2, h - 0.03, d / 2), col, "hood_wall"),
                    box_span((-w / 2, h - 0.03, -d / 2), (w / 2, h, d / 2), col, "hood_top"),
                    box_span(
                        (-w / 2 + wall, wall, -d / 2 + wall),
                        (w / 2 - wall, wall + 0.02, d / 2 - wall),
                        (200, 190, 160, 255),
                        "litter",
                    ),
                ]
        if form == "toolbox":
            parts += [
                box_span((-w / 2, body_h, -d / 2), (w / 2, body_h + 0.02, d / 2), col, "lid"),
                box_span((-w * 0.3, body_h + 0.02, -0.012), (-w * 0.27, h, 0.012), BLACK, "handle_post"),
                box_span((w * 0.27, body_h + 0.02, -0.012), (w * 0.3, h, 0.012), BLACK, "handle_post"),
                box_span((-w * 0.3, h - 0.02, -0.015), (w * 0.3, h, 0.015), BLACK, "handle"),
                box_span((-w * 0.08, body_h - 0.05, d / 2 - 0.002), (w * 0.08, body_h - 0.02, d / 2), CHROME, "latch"),
            ]
        if form == "shopping_basket":
            for sx_ in (-1, 1):
                pts = (
                    [(sx_ * w * 0.15, body_h, -d / 2 + 0.01)]
                    + [
                        (sx_ * w * 0.15, body_h + (h - body_h) * np.sin(a), -(d / 2 - 0.01) * np.cos(a))
                        for a in np.linspace(0.2, np.pi - 0.2, 6)
                    ]
                    + [(sx_ * w * 0.15, body_h, d / 2 - 0.01)]
                )
                parts += tube_loop(pts, 0.006, BLACK, "handle")
        if form == "laundry_cart":
            parts += [
                box_span((-w / 2, y0 + body_h - 0.02, -d / 2), (w / 2, y0 + body_h, -d / 2 + 0.03), CHROME, "rim")
            ]
            contents = "laundry" if contents == "none" else contents
            body_h = h - y0
            parts += _contents(
                contents, min(w, d) / 2 - 0.03, y0 + body_h * 0.85, h, 0.0, 0.0, s, w / min(w, d), d / min(w, d)
            )
            return parts, []
        if form == "planter" and contents != "none":
            parts.append(
                box_span(
                    (-w / 2 + wall, body_h - 0.05, -d / 2 + wall),
                    (w / 2 - wall, body_h - 0.02, d / 2 - wall),
                    (80, 55, 35, 255),
                    "soil",
                )
            )
            parts += _contents(contents, min(w, d) / 2, body_h, h, 0.0, 0.0, s, w / min(w, d), d / min(w, d))
        if form == "crate" and contents != "none":
            parts += _contents(contents, min(w, d) / 2 - wall, h, h + 0.001, 0.0, 0.0, s, w / min(w, d), d / min(w, d))
        return parts, []
    if form == "basket":
        wick = s.color("wood") if s.get("color") else (190, 150, 95, 255)
        body_h = h * (0.7 if s.flag("handle", False) else 1.0)
        prof = [(0, 0), (r * 0.8, 0), (r, body_h), (r - 0.01, body_h), (r * 0.8 - 0.01, 0.01), (0, 0.01)]
        parts.append(lathe(prof, (0, 0, 0), wick, "basket", 24, (sx, sz)))
        for f in (0.3, 0.6, 0.9):
            parts.append(
                cylinder(
                    r * (0.8 + 0.2 * f) + 0.002, 0.012, (0, body_h * f - 0.006, 0), WOOD_DARK, "weave", 24, (sx, sz)
                )
            )
        if s.flag("handle", False):
            pts = (
                [(-r * sx * 0.95, body_h, 0)]
                + [
                    (-r * sx * np.cos(a), body_h + (h - body_h) * np.sin(a), 0)
                    for a in np.linspace(0.25, np.pi - 0.25, 6)
                ]
                + [(r * sx * 0.95, body_h, 0)]
            )
            parts += tube_loop(pts, 0.008, wick, "handle")
        parts += _contents(contents, r, body_h, h, 0.0, 0.0, s, sx, sz)
        return parts, []
    if form == "cage":
        base_h = min(0.08, h * 0.1)
        parts += [cylinder(r, base_h, (0, 0, 0), s.color("metal"), "tray", 24, (sx, sz))]
        n = 16
        top_y = h * 0.78
        for k in range(n):
            a = 2 * np.pi * k / n
            x, z = r * 0.95 * sx * np.cos(a), r * 0.95 * sz * np.sin(a)
            parts += tube_loop([(x, base_h, z), (x, top_y, z), (x * 0.2, h - 0.03, z * 0.2)], 0.003, GOLD_BAR, "bar")
        for y in (base_h + 0.02, top_y * 0.5, top_y):
            pts = [
                (r * 0.95 * sx * np.cos(a), y, r * 0.95 * sz * np.sin(a)) for a in np.linspace(0, 2 * np.pi, 17)[:-1]
            ]
            parts += tube_loop(pts, 0.003, GOLD_BAR, "ring", closed=True)
        parts += [
            rod((-r * 0.7, top_y * 0.45, 0), (r * 0.7, top_y * 0.45, 0), 0.006, WOOD_DARK, "perch"),
            blob((0.04, 0.04, 0.06), (0.0, top_y * 0.45 + 0.05, 0.0), (80, 170, 220, 255), "bird"),
            tube_loop(
                [(0, h - 0.05, 0), (0, h - 0.005, -0.03), (0, h - 0.005, 0.03), (0, h - 0.05, 0)],
                0.005,
                GOLD_BAR,
                "hanger",
            )[0],
        ]
        return parts, []
    if form == "wire_crate":
        m = BLACK
        for x in (-w / 2 + 0.005, w / 2 - 0.005):
            for z in (-d / 2 + 0.005, d / 2 - 0.005):
                parts.append(rod((x, 0, z), (x, h, z), 0.005, m, "post", 6))
        parts.append(box_span((-w / 2, 0, -d / 2), (w / 2, 0.02, d / 2), (80, 80, 85, 255), "pan"))
        for y in np.linspace(0.02, h - 0.005, 7):
            pts = [
                (-w / 2 + 0.005, y, -d / 2 + 0.005),
                (w / 2 - 0.005, y, -d / 2 + 0.005),
                (w / 2 - 0.005, y, d / 2 - 0.005),
                (-w / 2 + 0.005, y, d / 2 - 0.005),
            ]
            parts += [rod(a, b, 0.003, m, "wire", 5) for a, b in zip(pts, pts[1:] + pts[:1], strict=True)]
        for x in np.linspace(-w / 2 + 0.05, w / 2 - 0.05, max(3, int(w / 0.06))):
            parts += [
                rod((x, 0.02, d / 2 - 0.005), (x, h, d / 2 - 0.005), 0.003, m, "wire", 5),
                rod((x, 0.02, -d / 2 + 0.005), (x, h, -d / 2 + 0.005), 0.003, m, "wire", 5),
                rod((x, h - 0.003, -d / 2 + 0.005), (x, h - 0.003, d / 2 - 0.005), 0.003, m, "wire", 5),
            ]
        return parts, []
    if form == "tank":
        frame = BLACK if not s.get("color") else s.color("metal")
        t = 0.012
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.03, d / 2), frame, "base_frame"),
            box_span((-w / 2, h - 0.03, -d / 2), (w / 2, h, d / 2), frame, "lid"),
            box_span(
                (-w / 2 + t, 0.03, -d / 2 + t),
                (w / 2 - t, 0.06, d / 2 - t),
                (210, 190, 150, 255) if contents != "plants" else (90, 65, 40, 255),
                "gravel",
            ),
        ]
        for x in (-w / 2, w / 2 - t):
            for z in (-d / 2, d / 2 - t):
                parts.append(box_span((x, 0.03, z), (x + t, h - 0.03, z + t), frame, "edge"))
        if contents == "plants":
            for k in range(4):
                parts.append(
                    blob(
                        (w * 0.1, h * 0.15, d * 0.15),
                        (-w * 0.3 + w * 0.2 * k, 0.06 + h * 0.12, 0),
                        pick(rng, _LEAF),
                        "plant",
                    )
                )
        else:
            parts.append(
                box_span((-w / 2 + t, 0.06, -d / 2 + t), (w / 2 - t, h * 0.85, d / 2 - t), (110, 170, 210, 70), "water")
            )
            for k in range(3):
                fx, fy = -w * 0.25 + w * 0.22 * k, h * (0.35 + 0.12 * k)
                parts.append(
                    ellipsoid(
                        (0.03, 0.018, 0.008),
                        (fx, fy, 0.02 * k),
                        pick(rng, ((240, 130, 30, 255), (240, 220, 60, 255), (60, 120, 220, 255))),
                        "fish",
                        1,
                    )
                )
            parts.append(blob((w * 0.06, h * 0.25, d * 0.1), (w * 0.3, 0.06 + h * 0.2, -d * 0.15), _LEAF[1], "weed"))
        for x in (-w / 2 + t, w / 2 - 2 * t):
            parts.append(box_span((x, 0.03, -d / 2 + t), (x + t, h - 0.03, d / 2 - t), CLEAR, "glass"))
        for z in (-d / 2 + t, d / 2 - 2 * t):
            parts.append(box_span((-w / 2 + 2 * t, 0.03, z), (w / 2 - 2 * t, h - 0.03, z + t), CLEAR, "glass"))
        return parts, []
    if form == "cart":
        basket_y0 = h * 0.45
        parts += casters(w * 0.7, d * 0.9, 0.1, inset=0.04)
        parts += [
            box_span((-w * 0.3, 0.12, -d / 2 + 0.05), (w * 0.3, 0.14, d / 2 - 0.05), CHROME, "bottom_rack"),
            rod((-w * 0.3, 0.1, d / 2 - 0.06), (-w * 0.45, basket_y0, d / 2 - 0.1), 0.012, CHROME, "frame"),
            rod((w * 0.3, 0.1, d / 2 - 0.06), (w * 0.45, basket_y0, d / 2 - 0.1), 0.012, CHROME, "frame"),
            rod((-w * 0.3, 0.1, -d / 2 + 0.06), (-w * 0.45, basket_y0, -d / 2 + 0.15), 0.012, CHROME, "frame"),
            rod((w * 0.3, 0.1, -d / 2 + 0.06), (w * 0.45, basket_y0, -d / 2 + 0.15), 0.012, CHROME, "frame"),
        ]
        # a wire basket, wider at the back (-Z, where the handle is)
        b0, b1 = basket_y0, h * 0.85
        corners = [(-w / 2, -d / 2 + 0.1), (w / 2, -d / 2 + 0.1), (w * 0.4, d / 2 - 0.02), (-w * 0.4, d / 2 - 0.02)]
        for y in np.linspace(b0, b1, 5):
            pts = [(x, y, z) for x, z in corners]
            parts += [rod(a, b, 0.004, CHROME, "wire", 5) for a, b in zip(pts, pts[1:] + pts[:1], strict=True)]
        for f in np.linspace(0, 1, 8):
            for (xa, za), (xb, zb) in ((corners[0], corners[3]), (corners[1], corners[2])):
                x, z = xa + (xb - xa) * f, za + (zb - za) * f
                parts.append(rod((x, b0, z), (x, b1, z), 0.003, CHROME, "wire", 4))
            x = -w * 0.4 + w * 0.8 * f
            parts.append(rod((x, b0, d / 2 - 0.02), (x, b1, d / 2 - 0.02), 0.003, CHROME, "wire", 4))
        parts.append(
            box_span((-w / 2 + 0.02, b0, -d / 2 + 0.1), (w / 2 - 0.02, b0 + 0.01, d / 2 - 0.03), CHROME, "basket_floor")
        )
        parts += [
            rod(
                (-w / 2 + 0.02, b1, -d / 2 + 0.1), (-w / 2 + 0.02, h - 0.02, -d / 2 + 0.02), 0.01, CHROME, "handle_arm"
            ),
            rod((w / 2 - 0.02, b1, -d / 2 + 0.1), (w / 2 - 0.02, h - 0.02, -d / 2 + 0.02), 0.01, CHROME, "handle_arm"),
            rod(
                (-w / 2 + 0.02, h - 0.02, -d / 2 + 0.02), (w / 2 - 0.02, h - 0.02, -d / 2 + 0.02), 0.018, RED, "handle"
            ),
        ]
        return parts, []
    if form == "suitcase":
        body = s.color("plastic")
        case_h = h * 0.8
        parts += [
            box_span((-w / 2, 0.05, -d / 2), (w / 2, case_h, d / 2), body, "shell"),
            box_span((-w / 2 - 0.0, case_h * 0.5, -d / 2), (w / 2, case_h * 0.52, d / 2), DARK, "zip"),
            wheel_x(0.025, 0.02, (-w / 2 + 0.04, 0.025, -d / 2 + 0.04)),
            wheel_x(0.025, 0.02, (w / 2 - 0.04, 0.025, -d / 2 + 0.04)),
            # feet at the front: it stands upright on wheels and feet
            box_span((-w / 2 + 0.02, 0, d / 2 - 0.05), (-w / 2 + 0.06, 0.05, d / 2 - 0.01), DARK, "foot"),
            box_span((w / 2 - 0.06, 0, d / 2 - 0.05), (w / 2 - 0.02, 0.05, d / 2 - 0.01), DARK, "foot"),
            rod((-w * 0.3, case_h, -d / 2 + 0.03), (-w * 0.3, h - 0.02, -d / 2 + 0.03), 0.008, CHROME, "telescope"),
            rod((w * 0.3, case_h, -d / 2 + 0.03), (w * 0.3, h - 0.02, -d / 2 + 0.03), 0.008, CHROME, "telescope"),
            box_span((-w * 0.32, h - 0.03, -d / 2 + 0.015), (w * 0.32, h, -d / 2 + 0.045), BLACK, "pull_handle"),
        ]
        return parts, []
    if form == "tiered":
        tiers = 3
        for k in range(tiers):
            y = h * k / tiers * 0.8
            z0 = -d / 2 + d * k / tiers * 0.7
            parts += [
                box_span((-w / 2, 0, z0), (w / 2, y + 0.03, z0 + 0.04), s.color("wood"), "riser"),
                box_span((-w / 2, y, z0), (w / 2, y + 0.03, d / 2), s.color("wood"), "step"),
            ]
            nb = max(1, int(w / 0.4))
            for b in range(nb):
                bx = -w / 2 + w * (b + 0.5) / nb
                bw = w / nb - 0.04
                cz = z0 + d * 0.7 / tiers * 0.5 + 0.02 if k < tiers - 1 else (z0 + d / 2) / 2
                parts += [
                    box_span(
                        (bx - bw / 2, y + 0.03, cz - 0.15),
                        (bx + bw / 2, y + 0.15, cz + 0.15),
                        (170, 130, 85, 255),
                        "crate",
                    )
                ]
                if contents == "flowers":
                    parts += _contents("flowers", min(bw, 0.3) / 2, y + 0.15, min(h, y + 0.15 + h * 0.35), bx, cz, s)
                else:
                    parts += _contents("fruit", min(bw, 0.3) / 2, y + 0.17, y + 0.25, bx, cz, s, bw / 0.3, 1.0)
        return parts, []
    return parts, []

"""Shape families ``soft_goods`` (folded textiles, rolled and flat mats, cushions, poufs, foam mats) and ``orb``
(globes, mirror balls, exercise and toy balls) and ``plant_form`` (trees, palms, cacti, orchids, bonsai,
bouquets, succulents, hanging plants).

``soft_goods`` parameters: ``form`` (``folded``, ``napkin``, ``mat`` a flat mat with a rolled end, ``cushion``,
``round_cushion``, ``pouf``, ``foam`` folded foam panels, ``block`` a foam brick, ``sleeping_bag``).
``orb`` parameters: ``form`` (``globe``, ``mirror_ball``, ``ball``, ``exercise_ball``).
``plant_form`` parameters: ``form`` (``tree``, ``palm``, ``cactus``, ``orchid``, ``bonsai``, ``bouquet``,
``succulent``, ``hanging``, ``flowers``).
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, Style, generator
from .parts import box_span, cylinder, cylinder_z, ellipsoid, frustum, lathe, rod, rotated
from .shapes import BRIGHT, CHROME, GOLD, TERRACOTTA, WOOD_DARK, blob, pick, tube_loop

__all__ = ["soft_goods", "orb", "plant_form"]

_LEAF = ((60, 130, 60, 255), (45, 110, 55, 255), (85, 150, 70, 255), (70, 140, 90, 255))
_FLOWER = ((220, 60, 90, 255), (245, 200, 60, 255), (245, 245, 245, 255), (200, 90, 200, 255), (240, 120, 60, 255))


@generator("soft_goods", keys=("form",))
def soft_goods(w, h, d, s: Style):
    """Textiles and soft furnishings: folded blankets and napkins, mats, cushions, poufs, foam and sleeping mats."""
    form = str(s.get("form", "folded"))
    c = s.color("fabric")
    parts: list[trimesh.Trimesh] = []
    if form in ("folded", "napkin"):
        n = 3 if form == "folded" else 1
        lh = h / n
        for k in range(n):
            parts.append(box_span((-w / 2, k * lh, -d / 2), (w / 2, (k + 1) * lh - 0.0005, d / 2 - lh / 2), c, "layer"))
            fold = cylinder_z(lh / 2 - 0.0003, -w / 2, w / 2, (0, 0), c, "fold", 12)
            rotated(fold, 90, (0, 1, 0), (0, 0, 0))
            fold.apply_translation([0, k * lh + lh / 2, d / 2 - lh / 2])
            parts.append(fold)
        if form == "folded":
            parts.append(
                box_span(
                    (-w / 2 + 0.01, h * 0.98, -d / 2 + 0.02),
                    (w / 2 - 0.01, h, -d / 2 + 0.04),
                    s.accent("fabric"),
                    "stripe",
                )
            )
        return parts, []
    if form == "mat":
        roll_r = min(h, 0.06)
        t = min(0.006, h * 0.2)
        if h > 0.03:  # a rolled mat standing in a corner would be taller; lying: a rolled end
            parts += [
                box_span((-w / 2, 0, -d / 2 + 2 * roll_r), (w / 2, t, d / 2), c, "mat"),
                rod((-w / 2, roll_r, -d / 2 + roll_r), (w / 2, roll_r, -d / 2 + roll_r), roll_r, c, "roll", 16),
            ]
        else:
            parts += [
                box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2), c, "mat"),
                box_span(
                    (-w / 2 + 0.03, h * 0.99, -d / 2 + 0.03),
                    (w / 2 - 0.03, h, -d / 2 + 0.05),
                    s.accent("fabric"),
                    "edge_band",
                ),
            ]
        return parts, []
    if form in ("cushion", "round_cushion"):
        if form == "round_cushion":
            r = min(w, d) / 2
            parts += [
                lathe(
                    [(0, 0), (r * 0.95, 0), (r, h * 0.5), (r * 0.95, h), (0, h)],
                    (0, 0, 0),
                    c,
                    "cushion",
                    28,
                    (w / (2 * r), d / (2 * r)),
                ),
                cylinder(r * 0.08, 0.004, (0, h - 0.002, 0), s.accent("fabric"), "button", 10),
                cylinder(
                    r * 1.0, h * 0.1, (0, h * 0.45, 0), s.accent("fabric"), "piping", 28, (w / (2 * r), d / (2 * r))
                ),
            ]
            return parts, []
        parts += [
            box_span((-w / 2 + 0.02, 0, -d / 2 + 0.02), (w / 2 - 0.02, h, d / 2 - 0.02), c, "core"),
            ellipsoid((w / 2, h * 0.4, d / 2), (0, h * 0.5, 0), c, "puff", 2),
            cylinder(min(w, d) * 0.03, 0.004, (0, h - 0.002, 0), s.accent("fabric"), "button", 10),
        ]
        return parts, []
    if form == "pouf":
        r = min(w, d) / 2
        parts += [
            lathe(
                [(0, 0), (r * 0.9, 0), (r, h * 0.3), (r, h * 0.7), (r * 0.9, h), (0, h)],
                (0, 0, 0),
                c,
                "pouf",
                32,
                (w / (2 * r), d / (2 * r)),
            )
        ]
        for f in (0.3, 0.7):
            parts.append(
                cylinder(
                    r * 1.0,
                    0.01,
                    (0, h * f - 0.005, 0),
                    s.accent("fabric"),
                    "piping",
                    32,
                    (w / (2 * r) * 1.002, d / (2 * r) * 1.002),
                )
            )
        return parts, []
    if form == "block":
        b = min(w, h, d) * 0.12
        parts += [
            box_span((-w / 2 + b, 0, -d / 2), (w / 2 - b, h, d / 2), c, "block"),
            box_span((-w / 2, b, -d / 2 + b), (w / 2, h - b, d / 2 - b), c, "block_round"),
            box_span((-w / 2 + b, b, -d / 2 + b), (w / 2 - b, h - b, d / 2 - b), c, "core"),
        ]
        return parts, []
    if form == "foam":
        n = 3
        lh = h / n
        for k in range(n):
            col = c if k % 2 == 0 else s.accent("fabric")
            parts.append(box_span((-w / 2, k * lh, -d / 2), (w / 2, (k + 1) * lh - 0.002, d / 2), col, "panel"))
        return parts, []
    # sleeping bag: a long padded bag with a hood end
    parts += [
        box_span((-w / 2, 0, -d / 2 + 0.2), (w / 2, h * 0.7, d / 2), c, "bag"),
        ellipsoid((w / 2, h / 2, 0.2), (0, h / 2, -d / 2 + 0.2), c, "hood", 2),
    ]
    for k in range(1, 6):
        z = -d / 2 + 0.2 + (d - 0.2) * k / 6
        parts.append(box_span((-w / 2, 0, z - 0.01), (w / 2, h * 0.72, z + 0.01), s.accent("fabric"), "quilting"))
    return parts, []


@generator("orb", keys=("form",))
def orb(w, h, d, s: Style):
    """A sphere and its mount: a desk globe on a meridian, a mirror ball on a chain, a toy or exercise ball."""
    form = str(s.get("form", "globe"))
    parts: list[trimesh.Trimesh] = []
    r = min(w, d, h) / 2
    if form == "globe":
        base_h = h * 0.08
        gr = min(w, d) / 2 * 0.8
        cy = h - gr - 0.02
        parts += [
            frustum(gr * 0.55, gr * 0.35, base_h, (0, 0, 0), WOOD_DARK, "base", 24),
            cylinder(0.01, cy - gr - base_h + 0.01, (0, base_h, 0), GOLD, "stem", 8),
            ellipsoid((gr, gr, gr), (0, cy, 0), (70, 120, 190, 255), "sphere", 3),
        ]
        rng = s.rng
        for _ in range(6):
            a, b = float(rng.uniform(0, 2 * np.pi)), float(rng.uniform(-0.9, 0.9))
            p = np.array([np.cos(a) * np.cos(b), np.sin(b), np.sin(a) * np.cos(b)]) * gr * 0.93
            parts.append(
                ellipsoid(
                    (gr * 0.35, gr * 0.25, gr * 0.35),
                    (p[0], cy + p[1], p[2]),
                    pick(rng, ((90, 150, 70, 255), (170, 150, 90, 255), (110, 160, 80, 255))),
                    "land",
                    1,
                )
            )
        n = 20
        pts = [
            (0.0, cy + (gr + 0.012) * np.cos(t), (gr + 0.012) * np.sin(t)) for t in np.linspace(-0.2, np.pi + 0.2, n)
        ]
        parts += tube_loop(pts, 0.006, GOLD, "meridian")
        return parts, []
    if form == "mirror_ball":
        cy = r
        parts += [
            ellipsoid((r, r, r), (0, cy, 0), CHROME, "ball", 1),
            rod((0, 2 * r - 0.01, 0), (0, h, 0), 0.006, (150, 150, 155, 255), "chain", 6),
            cylinder(0.04, 0.02, (0, h - 0.02, 0), DARK, "motor", 12),
        ]
        return parts, []
    col = s.color("plastic")
    parts.append(ellipsoid((w / 2, h / 2, d / 2), (0, h / 2, 0), col, "ball", 3))
    if form == "exercise_ball":
        parts += [
            cylinder(min(w, d) / 2 * 1.0, h * 0.04, (0, h / 2 - h * 0.02, 0), s.accent("plastic"), "band", 32),
            cylinder(0.015, 0.01, (0, h - 0.008, 0), DARK, "valve", 8),
        ]
    else:
        parts.append(
            cylinder(min(w, d) / 2 * 1.0, h * 0.06, (0, h / 2 - h * 0.03, 0), pick(s.rng, BRIGHT), "stripe", 32)
        )
    return parts, []


def _pot(r: float, ph: float, color, soil=True) -> list[trimesh.Trimesh]:
    out = [
        lathe(
            [(0, 0), (r * 0.72, 0), (r, ph * 0.92), (r * 1.0, ph), (r * 0.9, ph), (r * 0.66, 0.02), (0, 0.02)],
            (0, 0, 0),
            color,
            "pot",
            24,
        )
    ]
    if soil:
        out.append(cylinder(r * 0.88, 0.01, (0, ph - 0.03, 0), (80, 55, 35, 255), "soil", 20))
    return out


@generator("plant_form", keys=("form",))
def plant_form(w, h, d, s: Style):
    """Plants by habit: an indoor tree, a palm, a cactus, an orchid, a bonsai, a bouquet, a succulent, a hanger."""
    form = str(s.get("form", "tree"))
    rng = s.rng
    r = min(w, d) / 2
    pot_col = s.color("ceramic")
    parts: list[trimesh.Trimesh] = []
    if form == "hanging":
        pot_r = r * 0.45
        pot_h = min(0.2, h * 0.25)
        py = h * 0.35
        parts += [rod((0, py + pot_h, 0), (0, h, 0), 0.004, DARK, "hanger", 5)]
        for k in range(3):
            a = 2 * np.pi * k / 3
            parts.append(
                rod(
                    (pot_r * np.cos(a), py + pot_h, pot_r * np.sin(a)),
                    (0, h - 0.05, 0),
                    0.003,
                    (200, 180, 140, 255),
                    "cord",
                    4,
                )
            )
        pot = lathe([(0, 0), (pot_r * 0.6, 0), (pot_r, pot_h), (0, pot_h)], (0, py, 0), TERRACOTTA, "pot", 20)
        parts.append(pot)
        for k in range(7):
            a = 2 * np.pi * k / 7
            x, z = pot_r * 0.9 * np.cos(a), pot_r * 0.9 * np.sin(a)
            length = py * float(rng.uniform(0.6, 1.0))
            parts += tube_loop(
                [(x, py + pot_h, z), (x * 1.6, py + pot_h * 0.6, z * 1.6), (x * 1.8, py + pot_h - length, z * 1.8)],
                0.004,
                _LEAF[1],
                "vine",
            )
            parts.append(blob((0.03, 0.02, 0.03), (x * 1.8, py + pot_h - length, z * 1.8), pick(rng, _LEAF), "leaf"))
        parts.append(blob((pot_r * 1.1, pot_h * 0.5, pot_r * 1.1), (0, py + pot_h, 0), _LEAF[0], "foliage"))
        return parts, []
    if form == "bouquet":
        parts += [frustum(r * 0.25, r * 0.6, h * 0.45, (0, 0, 0), (235, 225, 200, 255), "wrap", 16)]
        for k in range(9):
            a = 2 * np.pi * k / 9
            rr = r * float(rng.uniform(0.2, 0.65))
            parts += [
                rod((0, h * 0.3, 0), (rr * np.cos(a), h * 0.8, rr * np.sin(a)), 0.003, _LEAF[1], "stem", 4),
                blob(
                    (r * 0.22, r * 0.2, r * 0.22),
                    (rr * np.cos(a), h - r * 0.22, rr * np.sin(a)),
                    pick(rng, _FLOWER),
                    "bloom",
                ),
            ]
        parts.append(
            box_span((-r * 0.3, h * 0.3, -r * 0.3), (r * 0.3, h * 0.34, r * 0.3), (200, 40, 60, 255), "ribbon")
        )
        return parts, []
    pot_h = min(0.4, h * (0.25 if form in ("tree", "palm") else 0.35))
    pot_r = r * (0.55 if form in ("tree", "palm") else 0.8)
    if form == "bonsai":
        pot_h = h * 0.2
        parts += [
            box_span((-w / 2, 0, -d * 0.3), (w / 2, pot_h, d * 0.3), (110, 70, 50, 255), "tray"),
            box_span(
                (-w / 2 + 0.01, pot_h - 0.005, -d * 0.3 + 0.01),
                (w / 2 - 0.01, pot_h, d * 0.3 - 0.01),
                (90, 120, 60, 255),
                "moss",
            ),
        ]
        parts += tube_loop(
            [
                (0, pot_h, 0),
                (-w * 0.15, pot_h + h * 0.25, 0.0),
                (w * 0.1, pot_h + h * 0.45, 0.0),
                (-w * 0.05, h * 0.8, 0),
            ],
            0.012,
            WOOD_DARK,
            "trunk",
        )
        for x, y in ((-w * 0.25, h * 0.6), (w * 0.2, h * 0.72), (-w * 0.05, h * 0.88)):
            parts.append(blob((w * 0.2, h * 0.08, d * 0.25), (x, y, 0), pick(rng, _LEAF), "pad"))
        return parts, []
    parts += _pot(pot_r, pot_h, pot_col if form != "cactus" else TERRACOTTA)
    top = h
    if form == "tree":
        trunk_top = pot_h + (top - pot_h) * 0.55
        parts.append(cylinder(0.025, trunk_top - pot_h + 0.02, (0, pot_h - 0.02, 0), WOOD_DARK, "trunk", 8))
        for k in range(7):
            a = 2 * np.pi * k / 7 + float(rng.uniform(0, 0.5))
            cy = trunk_top + (top - trunk_top) * float(rng.uniform(0.2, 0.6))
            ry = min((top - trunk_top) * 0.35, top - cy)
            parts.append(
                blob(
                    (r * 0.45, ry, r * 0.45),
                    (r * 0.45 * np.cos(a), cy, r * 0.45 * np.sin(a)),
                    pick(rng, _LEAF),
                    "canopy",
                )
            )
        parts.append(
            blob((r * 0.5, (top - trunk_top) * 0.3, r * 0.5), (0, top - (top - trunk_top) * 0.3, 0), _LEAF[2], "canopy")
        )
    elif form == "palm":
        trunk_top = top * 0.7
        parts.append(frustum(0.04, 0.025, trunk_top - pot_h, (0, pot_h - 0.02, 0), (140, 110, 70, 255), "trunk", 10))
        for k in range(8):
            a = 2 * np.pi * k / 8
            tip = (r * 0.95 * np.cos(a), trunk_top + (top - trunk_top) * (0.2 if k % 2 else 0.6), r * 0.95 * np.sin(a))
            mid = (r * 0.5 * np.cos(a), top - 0.02, r * 0.5 * np.sin(a))
            parts += tube_loop([(0, trunk_top, 0), mid, tip], 0.006, _LEAF[1], "rib")
            parts.append(
                ellipsoid(
                    (r * 0.25, 0.015, r * 0.25),
                    ((mid[0] + tip[0]) / 2, (mid[1] + tip[1]) / 2, (mid[2] + tip[2]) / 2),
                    _LEAF[0],
                    "frond",
                    1,
                )
            )
    elif form == "cactus":
        cr = pot_r * 0.45
        parts += [
            lathe(
                [(0, 0), (cr, 0), (cr, (top - pot_h) * 0.85), (cr * 0.6, top - pot_h - 0.01), (0, top - pot_h)],
                (0, pot_h - 0.02, 0),
                (70, 140, 80, 255),
                "stem",
                16,
            )
        ]
        for sx, f in ((-1, 0.35), (1, 0.55)):
            if top - pot_h < 0.15:
                break
            ay = pot_h + (top - pot_h) * f
            parts += tube_loop(
                [(0, ay, 0), (sx * cr * 2.0, ay, 0), (sx * cr * 2.0, min(top - 0.05, ay + (top - pot_h) * 0.3), 0)],
                cr * 0.55,
                (70, 140, 80, 255),
                "arm",
            )
    elif form == "orchid":
        parts += [
            rod((0, pot_h - 0.02, 0), (0.01, top - 0.02, 0.02), 0.003, _LEAF[1], "spike", 4),
            rod((0.01, top - 0.05, 0.02), (r * 0.6, top - 0.1, 0.05), 0.003, _LEAF[1], "spike", 4),
        ]
        for k in range(3):
            a = 2 * np.pi * k / 3
            parts.append(
                ellipsoid(
                    (r * 0.55, 0.01, r * 0.2),
                    (r * 0.3 * np.cos(a), pot_h + 0.02, r * 0.3 * np.sin(a)),
                    _LEAF[0],
                    "leaf",
                    1,
                )
            )
        for k in range(5):
            f = k / 4
            parts.append(
                blob(
                    (0.03, 0.025, 0.012),
                    (r * 0.6 * f, top - 0.05 - 0.05 * f + 0.03, 0.02 + 0.03 * f),
                    (235, 200, 235, 255),
                    "bloom",
                )
            )
    elif form == "succulent":
        for k in range(10):
            a = 2 * np.pi * k / 10
            rr = pot_r * (0.45 if k % 2 else 0.75)
            leaf = ellipsoid(
                (pot_r * 0.28, (top - pot_h) * 0.4, pot_r * 0.12),
                (rr * 0.6 * np.cos(a), pot_h + (top - pot_h) * 0.4, rr * 0.6 * np.sin(a)),
                (120, 170, 130, 255),
                "leaf",
                1,
            )
            parts.append(leaf)
    else:  # flowers in a pot
        parts.append(
            blob(
                (pot_r * 0.9, (top - pot_h) * 0.3, pot_r * 0.9),
                (0, pot_h + (top - pot_h) * 0.25, 0),
                _LEAF[0],
                "foliage",
            )
        )
        for k in range(8):
            a = 2 * np.pi * k / 8
            parts.append(
                blob(
                    (0.03, 0.03, 0.03),
                    (pot_r * 0.6 * np.cos(a), top - 0.03, pot_r * 0.6 * np.sin(a)),
                    pick(rng, _FLOWER),
                    "bloom",
                )
            )
    return parts, []

"""Shape families of small objects that stand on furniture: ``kitchenware``, ``countertop_appliance``,
``labware``, ``desk_item``, ``device`` (electronics), ``toy``, ``accessory`` and ``decor_piece``; and the
``hearth`` family (fireplaces and stoves).

Every family takes a ``form`` parameter naming the object it draws (see each builder's docstring). Hollow
things are closed solids of revolution with an inner wall, so every part stays watertight.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import BULB, DARK, Style, generator
from .parts import box_span, cylinder, cylinder_z, ellipsoid, frustum, lathe, rod, rotated
from .shapes import (
    BLACK,
    BRIGHT,
    CHROME,
    CLEAR,
    GOLD,
    LIT,
    PAPER,
    RED,
    RUBBER,
    SCREEN,
    STEEL,
    WOOD_DARK,
    feet,
    grille,
    hull,
    knobs,
    pick,
    screen,
    tilted_box,
    tube_loop,
    upper_half,
)

ORANGE_KEY = (230, 130, 40, 255)

__all__ = [
    "kitchenware",
    "countertop_appliance",
    "labware",
    "desk_item",
    "device",
    "toy",
    "accessory",
    "decor_piece",
    "hearth",
]


def _vessel(
    r: float,
    h: float,
    color,
    foot=0.7,
    belly=1.0,
    mouth=0.9,
    wall=0.004,
    base=(0.0, 0.0, 0.0),
    sx: float = 1.0,
    sz: float = 1.0,
    name="vessel",
) -> trimesh.Trimesh:
    """A hollow vessel of radius ``r`` (belly) and height ``h`` standing on ``base``."""
    prof = [
        (0, 0),
        (r * foot, 0),
        (r * belly, h * 0.55),
        (r * mouth, h),
        (r * mouth - wall, h),
        (r * belly - wall, h * 0.55),
        (max(r * foot - wall, 0.002), 0.006),
        (0, 0.006),
    ]
    return lathe(prof, base, color, name, 28, (sx, sz))


@generator("kitchenware", keys=("form",))
def kitchenware(w, h, d, s: Style):
    """Kitchen and table things: pans, teapots, knife blocks, cake stands, chafing dishes, pitchers, shakers,
    ice buckets, bread boxes, cakes, loaves, pizzas, dish racks, coasters, towel holders, mortars, holders."""
    form = str(s.get("form", "frying_pan"))
    c = s.color("ceramic")
    r = min(w, d) / 2
    parts: list[trimesh.Trimesh] = []
    if form == "frying_pan":
        pr = min(d / 2, w * 0.3)
        px = -w / 2 + pr
        parts += [
            lathe(
                [(0, 0), (pr * 0.85, 0), (pr, h), (pr - 0.004, h), (pr * 0.85 - 0.004, 0.005), (0, 0.005)],
                (px, 0, 0),
                (45, 45, 48, 255),
                "pan",
                28,
            ),
            rod((px + pr * 0.95, h * 0.8, 0), (w / 2, h, 0), min(0.012, h * 0.3), BLACK, "handle", 8),
        ]
        return parts, []
    if form == "teapot":
        br = min(d / 2, w * 0.33)
        parts += [
            lathe(
                [(0, 0), (br * 0.6, 0), (br, h * 0.4), (br * 0.7, h * 0.8), (br * 0.35, h * 0.85), (0, h * 0.85)],
                (0, 0, 0),
                c,
                "body",
                28,
            ),
            ellipsoid((br * 0.3, h * 0.1, br * 0.3), (0, h * 0.88, 0), c, "lid", 1),
            rod((br * 0.8, h * 0.35, 0), (w / 2, h * 0.75, 0), 0.01, c, "spout", 8),
        ]
        parts += tube_loop(
            [
                (-br * 0.85, h * 0.65, 0),
                (-w / 2 + 0.01, h * 0.6, 0),
                (-w / 2 + 0.01, h * 0.3, 0),
                (-br * 0.9, h * 0.25, 0),
            ],
            0.008,
            c,
            "handle",
        )
        return parts, []
    if form == "knife_block":
        wood = s.color("wood")
        # a slanted block on a flat foot (it stands on the foot, not on one edge)
        parts.append(box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.08, d / 2), wood, "foot"))
        parts.append(tilted_box((w, h * 0.8, d * 0.8), (0, h * 0.4 + h * 0.06, 0.0), -15, (1, 0, 0), wood, "block"))
        for k in range(5):
            x = -w * 0.35 + w * 0.7 * k / 4
            parts.append(tilted_box((0.018, h * 0.3, 0.025), (x, h * 0.85, -d * 0.08), -15, (1, 0, 0), BLACK, "handle"))
        return parts, []
    if form == "cake_stand":
        parts += [
            frustum(r * 0.4, r * 0.15, h * 0.35, (0, 0, 0), c, "foot", 24),
            cylinder(r, 0.01, (0, h * 0.35, 0), c, "plate", 32),
        ]
        if s.flag("cake", True):
            parts += [
                cylinder(r * 0.75, h * 0.45, (0, h * 0.36, 0), (240, 225, 205, 255), "cake", 28),
                cylinder(r * 0.77, h * 0.06, (0, h * 0.94, 0), pick(s.rng, BRIGHT[:5]), "icing", 28),
            ]
        return parts, []
    if form == "cake":
        parts += [
            cylinder(r, h * 0.75, (0, 0, 0), (240, 225, 205, 255), "sponge", 28),
            cylinder(r * 1.0, h * 0.12, (0, h * 0.75, 0), (250, 245, 240, 255), "icing", 28),
        ]
        for k in range(6):
            a = 2 * np.pi * k / 6
            parts.append(
                ellipsoid(
                    (r * 0.1, h * 0.12, r * 0.1),
                    (r * 0.7 * np.cos(a), h * 0.87, r * 0.7 * np.sin(a)),
                    (200, 30, 50, 255),
                    "berry",
                    1,
                )
            )
        return parts, []
    if form == "chafing_dish":
        parts += [box_span((-w / 2, 0, -d / 2), (w / 2, 0.02, d / 2), CHROME, "base")]
        for x in (-w / 2 + 0.03, w / 2 - 0.03):
            for z in (-d / 2 + 0.03, d / 2 - 0.03):
                parts.append(rod((x, 0.02, z), (x, h * 0.5, z), 0.006, CHROME, "leg", 6))
        cover_h = h * 0.4
        parts += [
            box_span((-w / 2 + 0.02, h * 0.35, -d / 2 + 0.02), (w / 2 - 0.02, h * 0.55, d / 2 - 0.02), CHROME, "pan"),
            lathe(
                [(0, 0), (0.5, 0), (0.45, cover_h * 0.8), (0.0, cover_h)],
                (0, h * 0.55, 0),
                CHROME,
                "cover",
                24,
                (w - 0.04, d - 0.04),
            ),
            cylinder(0.03, 0.05, (0, 0.02, 0), (60, 60, 70, 255), "burner", 12),
            cylinder(0.02, h - (h * 0.55 + cover_h) + 0.005, (0, h * 0.55 + cover_h - 0.005, 0), BLACK, "knob", 10),
        ]
        return parts, []
    if form == "pitcher":
        pr = min(d / 2, w * 0.38)
        parts.append(
            _vessel(pr, h * 0.95, CLEAR if s.get("glass", True) else c, 0.8, 1.0, 0.95, base=(-w / 2 + pr, 0, 0))
        )
        parts += tube_loop(
            [
                (-w / 2 + pr * 1.9, h * 0.85, 0),
                (w / 2, h * 0.75, 0),
                (w / 2, h * 0.3, 0),
                (-w / 2 + pr * 1.9, h * 0.25, 0),
            ],
            0.008,
            CLEAR,
            "handle",
        )
        parts.append(cylinder(pr * 0.95, h * 0.6, (-w / 2 + pr, 0.006, 0), (235, 200, 80, 180), "juice", 20))
        return parts, []
    if form == "shakers":
        for sx, col in ((-1, (245, 245, 245, 255)), (1, (60, 60, 60, 255))):
            cx = sx * w / 4
            parts += [
                lathe([(0, 0), (w / 4 * 0.9, 0), (w / 4 * 0.8, h * 0.8), (0, h * 0.85)], (cx, 0, 0), CLEAR, "jar", 16),
                lathe(
                    [(0, 0), (w / 4 * 0.8, 0), (w / 4 * 0.5, h * 0.15), (0, h * 0.15)],
                    (cx, h * 0.85, 0),
                    CHROME,
                    "cap",
                    16,
                ),
                cylinder(w / 4 * 0.7, h * 0.5, (cx, 0.005, 0), col, "salt" if sx < 0 else "pepper", 12),
            ]
        return parts, []
    if form == "ice_bucket":
        parts += [
            _vessel(r, h * 0.8, CHROME, 0.8, 1.0, 1.0, 0.004),
            cylinder(r * 0.95, h * 0.1, (0, h * 0.6, 0), (230, 240, 250, 255), "ice", 20),
            rod((0.02, h * 0.4, 0.01), (0.04, h, -0.02), r * 0.3, (40, 90, 50, 255), "bottle", 12),
        ]
        return parts, []
    if form == "bread_box":
        wood = s.color("wood")
        roll = rod((-w / 2, h * 0.6, 0), (w / 2, h * 0.6, 0), 0.5, wood, "roll_top", 24)
        roll.apply_translation([0, -h * 0.6, 0])
        roll.apply_scale([1.0, h * 0.8, d])
        roll.apply_translation([0, h * 0.6, 0])
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.6, d / 2), wood, "box"),
            upper_half(roll, h * 0.6, wood, "roll_top"),
            box_span((-w * 0.15, h * 0.55, d / 2 - 0.001), (w * 0.15, h * 0.6, d / 2), DARK, "handle"),
        ]
        return parts, []
    if form == "bread":
        # a loaf stands on a flat bottom: an ellipsoid resting on a facet beside its pole rocks on a shelf
        loaf = ellipsoid((w / 2, h * 0.55, d / 2), (0, h * 0.45, 0), (200, 140, 70, 255), "loaf", 2)
        loaf.vertices[:, 1] = np.maximum(loaf.vertices[:, 1], 0.0)
        parts.append(loaf)
        for k in range(3):
            x = -w * 0.25 + w * 0.25 * k
            parts.append(
                box_span((x - 0.005, h * 0.8, -d * 0.3), (x + 0.005, h * 0.98, d * 0.3), (230, 200, 150, 255), "score")
            )
        return parts, []
    if form == "pizza":
        parts += [
            cylinder(r, h * 0.4, (0, 0, 0), (120, 80, 50, 255), "board", 28),
            cylinder(r * 0.9, h * 0.3, (0, h * 0.4, 0), (225, 180, 110, 255), "crust", 28),
            cylinder(r * 0.82, h * 0.3, (0, h * 0.7, 0), (200, 60, 40, 255), "sauce", 28),
        ]
        for k in range(7):
            a = 2 * np.pi * k / 7 + 0.3
            parts.append(
                cylinder(
                    r * 0.1,
                    h * 0.05,
                    (r * 0.5 * np.cos(a), h * 0.95, r * 0.5 * np.sin(a)),
                    (150, 40, 40, 255),
                    "topping",
                    10,
                )
            )
        return parts, []
    if form == "dish_rack":
        parts += [box_span((-w / 2, 0, -d / 2), (w / 2, 0.02, d / 2), (220, 220, 222, 255), "tray")]
        for x in np.linspace(-w / 2 + 0.02, w / 2 - 0.02, 8):
            parts.append(rod((x, 0.02, -d / 2 + 0.02), (x, h * 0.7, -d / 2 + 0.02), 0.003, CHROME, "tine", 4))
        parts += [
            rod(
                (-w / 2 + 0.01, h * 0.7, -d / 2 + 0.02),
                (w / 2 - 0.01, h * 0.7, -d / 2 + 0.02),
                0.004,
                CHROME,
                "rail",
                6,
            )
        ]
        pr = min(h * 0.48, d * 0.45)
        for k in range(5):
            x = -w / 2 + 0.05 + (w - 0.1) * k / 4
            parts.append(cylinder_z(pr, -0.005, 0.005, (0, 0.02 + pr), (245, 245, 240, 255), "plate", 24))
            rotated(parts[-1], 90, (0, 1, 0), (0, 0, 0))
            parts[-1].apply_translation([x, 0, 0])
        return parts, []
    if form == "coaster":
        parts += [
            cylinder(r, h * 0.6, (0, 0, 0), (150, 110, 70, 255), "coaster", 24),
            cylinder(r * 0.85, h * 0.4, (0, h * 0.6, 0), (200, 170, 120, 255), "inlay", 24),
        ]
        return parts, []
    if form == "paper_towel_holder":
        parts += [
            cylinder(r, 0.02, (0, 0, 0), CHROME, "base", 20),
            cylinder(0.008, h - 0.02, (0, 0.02, 0), CHROME, "rod", 8),
        ]
        parts.append(cylinder(r * 0.9, h * 0.9, (0, 0.025, 0), PAPER, "roll", 24))
        return parts, []
    if form == "mortar":
        parts += [
            lathe(
                [(0, 0), (r * 0.7, 0), (r, h * 0.55), (r * 0.9, h * 0.6), (r * 0.75, h * 0.2), (0, h * 0.2)],
                (0, 0, 0),
                (200, 200, 195, 255),
                "mortar",
                24,
            ),
            rod((0, h * 0.25, 0), (r * 0.5, h, r * 0.2), r * 0.15, (190, 190, 185, 255), "pestle", 10),
        ]
        return parts, []
    # holder: a pot of utensils / brushes
    parts.append(_vessel(r, h * 0.6, c, 1.0, 1.0, 1.0))
    for k in range(5):
        a = 2 * np.pi * k / 5
        parts.append(
            rod(
                (r * 0.4 * np.cos(a), h * 0.1, r * 0.4 * np.sin(a)),
                (r * 0.7 * np.cos(a), h, r * 0.7 * np.sin(a)),
                0.006,
                pick(s.rng, (WOOD_DARK, CHROME, BLACK)),
                "utensil",
                6,
            )
        )
    return parts, []


@generator("countertop_appliance", keys=("form",))
def countertop_appliance(w, h, d, s: Style):
    """Counter machines: blender, stand mixer, rice cooker, espresso machine, grinder, slicer, scale, soda fountain,
    drink dispenser, coffee urn, beer tap, cash register, card terminal, sewing machine, typewriter, printer."""
    form = str(s.get("form", "blender"))
    c = s.color("plastic")
    parts: list[trimesh.Trimesh] = []
    r = min(w, d) / 2
    if form == "blender":
        parts += [
            box_span((-w * 0.4, 0, -d * 0.4), (w * 0.4, h * 0.25, d * 0.4), c, "base"),
            knobs(-w * 0.2, w * 0.2, h * 0.12, d * 0.4, 1, 0.015, CHROME, 0.01)[0],
            lathe(
                [(0, 0), (r * 0.5, 0), (r * 0.8, h * 0.6), (r * 0.7, h * 0.62), (r * 0.45, 0.01), (0, 0.01)],
                (0, h * 0.25, 0),
                CLEAR,
                "jar",
                20,
            ),
            cylinder(r * 0.82, h * 0.08, (0, h * 0.87, 0), BLACK, "lid", 20),
            cylinder(r * 0.4, h * 0.3, (0, h * 0.27, 0), (220, 120, 60, 200), "smoothie", 16),
        ]
        parts += tube_loop(
            [
                (r * 0.7, h * 0.75, 0),
                (w / 2 - 0.005, h * 0.7, 0),
                (w / 2 - 0.005, h * 0.35, 0),
                (r * 0.55, h * 0.32, 0),
            ],
            0.01,
            BLACK,
            "handle",
        )
        return parts, []
    if form == "stand_mixer":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.08, d / 2), c, "base"),
            box_span((-w * 0.2, h * 0.08, -d / 2), (w * 0.2, h * 0.75, -d / 2 + d * 0.3), c, "column"),
            ellipsoid((w * 0.28, h * 0.17, d * 0.48), (0, h * 0.8, d * 0.02), c, "head", 2),
            _vessel(r * 0.7, h * 0.38, CHROME, 0.6, 1.0, 1.0, base=(0, h * 0.08, d * 0.12)),
            rod((0, h * 0.68, d * 0.12), (0, h * 0.35, d * 0.12), 0.008, CHROME, "beater", 6),
        ]
        return parts, []
    if form == "rice_cooker":
        parts += [
            lathe([(0, 0), (r * 0.9, 0), (r, h * 0.6), (r * 0.95, h * 0.7), (0, h * 0.7)], (0, 0, 0), c, "body", 28),
            lathe([(0, 0), (r * 0.95, 0), (r * 0.7, h * 0.25), (0, h * 0.3)], (0, h * 0.7, 0), c, "lid", 28),
            box_span((-r * 0.3, h * 0.25, r * 0.9), (r * 0.3, h * 0.45, r * 1.0), BLACK, "panel"),
            box_span((-r * 0.25, h * 0.97, -0.02), (r * 0.25, h, 0.02), BLACK, "handle"),
        ]
        return parts, []
    if form == "espresso":
        body = s.color("metal") if s.get("color") else STEEL
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.9, d / 2 - 0.12), body, "body"),
            box_span((-w / 2, h * 0.9, -d / 2), (w / 2, h, d / 2 - 0.12), body, "cup_tray_top"),
            box_span((-w / 2 + 0.02, 0.0, d / 2 - 0.12), (w / 2 - 0.02, 0.04, d / 2), BLACK, "drip_tray"),
        ]
        n = 2 if w > 0.5 else 1
        for k in range(n):
            x = -w / 2 + w * (k + 0.5) / n
            parts += [
                cylinder(0.045, 0.05, (x, h * 0.55, d / 2 - 0.1), CHROME, "group_head", 16),
                rod((x, h * 0.52, d / 2 - 0.08), (x, h * 0.52, d / 2), 0.012, BLACK, "portafilter"),
                _vessel(0.03, 0.07, (245, 245, 240, 255), 0.8, 1.0, 1.0, base=(x, 0.04, d / 2 - 0.07)),
            ]
        parts += [
            rod(
                (w / 2 - 0.05, h * 0.6, d / 2 - 0.12),
                (w / 2 - 0.03, h * 0.3, d / 2 - 0.02),
                0.006,
                CHROME,
                "steam_wand",
            ),
            box_span((-w * 0.2, h * 0.7, d / 2 - 0.121), (w * 0.2, h * 0.82, d / 2 - 0.12), LIT, "display"),
        ]
        for k in range(3):
            parts.append(
                _vessel(
                    0.03,
                    min(0.06, h * 0.1 - 0.002),
                    (245, 245, 240, 255),
                    0.8,
                    1.0,
                    1.0,
                    base=(-w / 2 + 0.06 + 0.08 * k, h * 0.9 + 0.001, -d * 0.1),
                )
            )
        return parts, []
    if form == "grinder":
        parts += [
            box_span((-w * 0.4, 0, -d * 0.4), (w * 0.4, h * 0.55, d * 0.4), c, "body"),
            frustum(r * 0.3, r, h * 0.4, (0, h * 0.55, 0), CLEAR, "hopper", 20),
            cylinder(r * 0.75, h * 0.25, (0, h * 0.56, 0), (90, 55, 30, 255), "beans", 16),
            cylinder(r, h * 0.05, (0, h * 0.95, 0), BLACK, "lid", 20),
            box_span((-w * 0.15, h * 0.1, d * 0.4), (w * 0.15, h * 0.3, d / 2), BLACK, "spout"),
        ]
        return parts, []
    if form == "slicer":
        br = min(h * 0.45, d * 0.35)
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.15, d / 2), STEEL, "base"),
            box_span((-w / 2, h * 0.15, -d / 2), (-w / 2 + 0.1, h * 0.8, d * 0.1), STEEL, "motor_arm"),
            cylinder_z(br, -0.004, 0.004, (0, 0), CHROME, "blade", 32),
            tilted_box((w * 0.45, 0.02, d * 0.5), (w * 0.2, h * 0.3, d * 0.05), 0, (1, 0, 0), STEEL, "carriage"),
            ellipsoid(
                (w * 0.12, h * 0.12, d * 0.15), (w * 0.25, h * 0.3 + h * 0.12, d * 0.05), (200, 110, 100, 255), "ham", 1
            ),
        ]
        rotated(parts[2], 90, (0, 1, 0), (0, 0, 0))
        parts[2].apply_translation([-w / 2 + 0.12, h * 0.15 + br, 0])
        return parts, []
    if form == "scale":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.3, d / 2), (235, 235, 235, 255), "base"),
            box_span((-w / 2 + 0.01, h * 0.3, -d / 2 + 0.01), (w / 2 - 0.01, h * 0.35, d * 0.25), STEEL, "platform"),
            tilted_box(
                (w * 0.6, h * 0.5, 0.03), (0, h * 0.7, d / 2 - 0.04), -20, (1, 0, 0), (60, 60, 65, 255), "display_pod"
            ),
        ]
        parts += screen(-w * 0.25, w * 0.25, h * 0.55, h * 0.8, d / 2 - 0.02, LIT)
        return parts, []
    if form in ("soda_fountain", "drink_dispenser", "coffee_urn"):
        if form == "coffee_urn":
            parts += [
                frustum(r * 0.8, r * 0.7, h * 0.08, (0, 0, 0), CHROME, "base", 24),
                cylinder(r * 0.9, h * 0.8, (0, h * 0.08, 0), CHROME, "urn", 24),
                lathe([(0, 0), (r * 0.9, 0), (r * 0.3, h * 0.1), (0, h * 0.12)], (0, h * 0.88, 0), BLACK, "lid", 24),
                box_span((-0.02, h * 0.15, r * 0.85), (0.02, h * 0.22, r), BLACK, "tap"),
                box_span((-0.01, h * 0.3, r * 0.88), (0.01, h * 0.8, r * 0.92), CLEAR, "gauge"),
            ]
            parts += [
                box_span((r * 0.85, h * 0.6, -0.015), (r, h * 0.7, 0.015), BLACK, "handle"),
                box_span((-r, h * 0.6, -0.015), (-r * 0.85, h * 0.7, 0.015), BLACK, "handle"),
            ]
            return parts, []
        if form == "drink_dispenser":
            n = 2 if w > 0.4 else 1
            parts.append(box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.25, d / 2), BLACK, "base"))
            for k in range(n):
                x = -w / 2 + w * (k + 0.5) / n
                tr = min(w / n, d) / 2 * 0.9
                parts += [
                    cylinder(tr, h * 0.7, (x, h * 0.25, 0), CLEAR, "tank", 20),
                    cylinder(
                        tr * 0.95,
                        h * 0.5,
                        (x, h * 0.26, 0),
                        pick(s.rng, ((240, 160, 40, 200), (200, 60, 60, 200), (140, 200, 80, 200))),
                        "juice",
                        20,
                    ),
                    cylinder(tr, h * 0.05, (x, h * 0.95, 0), BLACK, "lid", 20),
                    box_span((x - 0.015, h * 0.12, d / 2 - 0.03), (x + 0.015, h * 0.2, d / 2), CHROME, "tap"),
                ]
            return parts, []
        # soda fountain: a tall box with a row of nozzles over a drip tray and a lit panel
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2 - 0.1), c if s.get("color") else STEEL, "tower"),
            box_span((-w / 2, 0, d / 2 - 0.1), (w / 2, 0.03, d / 2), BLACK, "drip_tray"),
            box_span((-w / 2 + 0.02, h * 0.7, d / 2 - 0.1), (w / 2 - 0.02, h - 0.03, d / 2 - 0.098), LIT, "panel"),
        ]
        n = max(3, int(w / 0.08))
        for k in range(n):
            x = -w / 2 + w * (k + 0.5) / n
            parts += [
                box_span(
                    (x - 0.025, h * 0.45, d / 2 - 0.1), (x + 0.025, h * 0.6, d / 2 - 0.06), BRIGHT[k % 8], "valve"
                ),
                cylinder(0.01, 0.04, (x, h * 0.41, d / 2 - 0.08), CHROME, "nozzle", 8),
            ]
        return parts, []
    if form == "beer_tap":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.02, d / 2), CHROME, "drip_tray"),
            cylinder(min(0.05, w * 0.12), h * 0.7, (0, 0.02, -d * 0.2), CHROME, "column", 16),
            rod((-w / 2 + 0.03, h * 0.72, -d * 0.2), (w / 2 - 0.03, h * 0.72, -d * 0.2), 0.035, CHROME, "tower", 16),
        ]
        n = max(2, int(w / 0.12))
        for k in range(n):
            x = -w / 2 + 0.06 + (w - 0.12) * k / max(1, n - 1)
            parts += [
                rod((x, h * 0.72, -d * 0.2), (x, h * 0.66, d * 0.15), 0.008, CHROME, "faucet", 8),
                rod((x, h * 0.75, -d * 0.15), (x, h, -d * 0.1), 0.015, pick(s.rng, BRIGHT), "tap_handle", 8),
            ]
        return parts, []
    if form == "register":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.3, d / 2), (50, 50, 55, 255), "cash_drawer"),
            box_span((-w * 0.1, h * 0.12, d / 2 - 0.002), (w * 0.1, h * 0.16, d / 2), CHROME, "drawer_handle"),
            hull(
                [
                    (-w / 2, h * 0.3, -d / 2),
                    (w / 2, h * 0.3, -d / 2),
                    (-w / 2, h * 0.3, d / 2 - 0.02),
                    (w / 2, h * 0.3, d / 2 - 0.02),
                    (-w / 2, h * 0.5, -d / 2),
                    (w / 2, h * 0.5, -d / 2),
                ],
                (60, 60, 65, 255),
                "keyboard_body",
            ),
            rod((w * 0.25, h * 0.5, -d / 2 + 0.05), (w * 0.25, h * 0.75, -d / 2 + 0.05), 0.015, DARK, "display_pole"),
            tilted_box(
                (w * 0.4, h * 0.22, 0.03), (w * 0.25, h * 0.86, -d / 2 + 0.05), -10, (1, 0, 0), BLACK, "display"
            ),
        ]
        for i in range(5):
            for j in range(4):
                x = -w * 0.4 + w * 0.16 * i
                f = (j + 0.5) / 4
                z = d / 2 - 0.04 - (d - 0.06) * f * 0.9
                y = h * 0.3 + h * 0.2 * f * 0.9 + 0.008
                parts.append(
                    box_span(
                        (x - 0.015, y - 0.006, z - 0.015),
                        (x + 0.015, y + 0.006, z + 0.015),
                        (210, 210, 210, 255) if i < 4 else RED,
                        "key",
                    )
                )
        parts.append(
            box_span((w * 0.13, h * 0.75, -d / 2 + 0.066), (w * 0.37, h * 0.93, -d / 2 + 0.068), LIT, "screen")
        )
        return parts, []
    if form == "card_terminal":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.3, d / 2), BLACK, "cradle"),
            tilted_box((w * 0.8, h * 0.25, d * 0.85), (0, h * 0.5, 0), -25, (1, 0, 0), (45, 45, 50, 255), "handset"),
        ]
        parts += [tilted_box((w * 0.6, 0.005, d * 0.3), (0, h * 0.68, -d * 0.18), -25, (1, 0, 0), LIT, "screen")]
        return parts, []
    if form == "sewing_machine":
        body = s.color("light") if not s.get("color") else c
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.2, d / 2), body, "bed"),
            box_span((w / 2 - w * 0.25, h * 0.2, -d * 0.35), (w / 2, h * 0.95, d * 0.3), body, "pillar"),
            box_span((-w / 2 + w * 0.05, h * 0.7, -d * 0.35), (w / 2, h, d * 0.3), body, "arm"),
            box_span((-w / 2 + w * 0.05, h * 0.3, -d * 0.2), (-w / 2 + w * 0.2, h * 0.7, d * 0.2), body, "head"),
            rod((-w / 2 + w * 0.12, h * 0.3, 0.0), (-w / 2 + w * 0.12, h * 0.2, 0.0), 0.003, CHROME, "needle", 4),
            box_span((-w / 2 + w * 0.07, h * 0.2, -0.04), (-w / 2 + w * 0.18, h * 0.22, 0.04), CHROME, "presser_foot"),
            cylinder_z(
                min(h * 0.2, d * 0.3),
                -d * 0.35 - 0.03,
                -d * 0.35,
                (w / 2 - w * 0.12, h * 0.75),
                (220, 220, 225, 255),
                "handwheel",
                24,
            ),
            cylinder(
                0.015, min(0.06, h * 0.1), (w * 0.1, h - min(0.06, h * 0.1), -d * 0.1), (200, 60, 60, 255), "spool", 10
            ),
        ]
        parts += [box_span((-w * 0.1, h * 0.75, d * 0.3), (w * 0.2, h * 0.9, d * 0.31), LIT, "panel")]
        return parts, []
    if form == "typewriter":
        body = c if s.get("color") else (40, 40, 45, 255)
        parts += [
            hull(
                [
                    (-w / 2, 0, -d / 2),
                    (w / 2, 0, -d / 2),
                    (-w / 2, 0, d / 2),
                    (w / 2, 0, d / 2),
                    (-w / 2, h * 0.6, -d / 2),
                    (w / 2, h * 0.6, -d / 2),
                    (-w / 2, h * 0.25, d / 2),
                    (w / 2, h * 0.25, d / 2),
                ],
                body,
                "body",
            ),
            rod((-w / 2, h * 0.75, -d * 0.25), (w / 2, h * 0.75, -d * 0.25), h * 0.13, BLACK, "platen", 16),
            tilted_box((w * 0.6, h * 0.5, 0.003), (0, h * 0.95, -d * 0.3), -10, (1, 0, 0), PAPER, "paper"),
        ]
        for j in range(4):
            f = (j + 0.5) / 4
            z = d / 2 - 0.04 - (d * 0.55) * f
            y = h * 0.25 + (h * 0.35) * (d / 2 - z) / d + 0.01
            for i in range(10 - j % 2):
                x = -w * 0.38 + w * 0.76 * i / 9
                parts.append(cylinder(0.008, 0.01, (x, y, z), (230, 230, 225, 255), "key", 8))
        parts.append(
            rod(
                (-w / 2 + 0.01, h * 0.75, -d * 0.25),
                (-w / 2 + 0.01, h * 0.85, -d * 0.05),
                0.006,
                CHROME,
                "return_lever",
            )
        )
        return parts, []
    # printer
    body = c if s.get("color") else (235, 235, 235, 255)
    parts += [
        box_span((-w / 2, 0, -d / 2 + 0.06), (w / 2, h * 0.75, d / 2), body, "body"),
        tilted_box(
            (w * 0.7, 0.005, d * 0.35),
            (0, h * 0.85, -d / 2 + d * 0.12),
            55,
            (1, 0, 0),
            (220, 220, 222, 255),
            "input_tray",
        ),
        box_span((-w * 0.35, h * 0.25, d / 2 - 0.002), (w * 0.35, h * 0.3, d / 2), DARK, "output_slot"),
        box_span((-w * 0.3, h * 0.2, d / 2 - 0.05), (w * 0.3, h * 0.22, d / 2), (220, 220, 222, 255), "output_tray"),
        box_span((w * 0.2, h * 0.75, d * 0.2), (w * 0.4, h * 0.76, d * 0.4), LIT, "panel"),
        tilted_box((w * 0.6, 0.002, d * 0.3), (0, h * 0.88, -d / 2 + d * 0.12), 55, (1, 0, 0), PAPER, "paper"),
    ]
    return parts, []


@generator("labware", keys=("form",))
def labware(w, h, d, s: Style):
    """Laboratory and pharmacy things: beaker, flask, test-tube rack, Bunsen burner, Petri dish, microscope,
    centrifuge, precision balance, pill bottle."""
    form = str(s.get("form", "beaker"))
    r = min(w, d) / 2
    parts: list[trimesh.Trimesh] = []
    liquid = pick(s.rng, ((90, 170, 230, 200), (120, 200, 120, 200), (230, 120, 160, 200), (240, 200, 80, 200)))
    if form == "beaker":
        parts += [
            _vessel(r, h, CLEAR, 1.0, 1.0, 1.0, 0.003),
            cylinder(r * 0.95, h * 0.5, (0, 0.006, 0), liquid, "liquid", 20),
        ]
        for k in range(3):
            parts.append(
                box_span(
                    (r * 0.98 - 0.001, h * (0.3 + 0.15 * k), -0.004),
                    (r + 0.0005, h * (0.3 + 0.15 * k) + 0.002, 0.004),
                    (255, 255, 255, 255),
                    "mark",
                )
            )
        return parts, []
    if form == "flask":
        prof = [
            (0, 0),
            (r, 0),
            (r * 0.3, h * 0.7),
            (r * 0.25, h),
            (r * 0.22, h),
            (r * 0.27, h * 0.7),
            (r - 0.003, 0.004),
            (0, 0.004),
        ]
        parts += [
            lathe(prof, (0, 0, 0), CLEAR, "flask", 24),
            lathe([(0, 0), (r * 0.97, 0), (r * 0.6, h * 0.3), (0, h * 0.3)], (0, 0.004, 0), liquid, "liquid", 24),
        ]
        return parts, []
    if form == "tube_rack":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.01, d / 2), (240, 240, 240, 255), "base"),
            box_span((-w / 2, h * 0.5, -d / 2), (w / 2, h * 0.55, d / 2), (240, 240, 240, 255), "deck"),
        ]
        for x in (-w / 2 + 0.005, w / 2 - 0.005):
            parts.append(box_span((x - 0.005, 0.01, -d / 2), (x + 0.005, h * 0.5, d / 2), (240, 240, 240, 255), "end"))
        n = max(3, int(w / 0.025))
        for k in range(n):
            x = -w / 2 + 0.015 + (w - 0.03) * k / (n - 1)
            col = pick(s.rng, ((90, 170, 230, 220), (120, 200, 120, 220), (230, 120, 160, 220)))
            parts += [
                cylinder(0.007, h * 0.95, (x, 0.01, 0), CLEAR, "tube", 10),
                cylinder(0.006, h * 0.4, (x, 0.012, 0), col, "sample", 10),
            ]
        return parts, []
    if form == "bunsen":
        parts += [
            cylinder(r, h * 0.06, (0, 0, 0), (60, 60, 65, 255), "base", 20),
            cylinder(min(0.012, r * 0.3), h * 0.84, (0, h * 0.06, 0), CHROME, "barrel", 12),
            rod((0, h * 0.1, 0), (r, h * 0.08, 0), 0.006, CHROME, "inlet", 8),
            frustum(0.01, 0.004, h * 0.1, (0, h * 0.9, 0), (80, 140, 255, 200), "flame", 10),
        ]
        return parts, []
    if form == "petri_dish":
        parts += [
            cylinder(r, h * 0.6, (0, 0, 0), CLEAR, "dish", 24),
            cylinder(r * 0.9, h * 0.4, (0, 0.001, 0), (230, 220, 160, 220), "agar", 24),
            cylinder(r * 1.0, h * 0.4, (0, h * 0.6, 0), CLEAR, "lid", 24),
        ]
        return parts, []
    if form == "microscope":
        body = (235, 235, 238, 255)
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.06, d / 2), body, "base"),
            box_span((-w * 0.15, h * 0.06, -d / 2 + 0.02), (w * 0.15, h * 0.75, -d / 2 + 0.08), body, "arm"),
            box_span((-w * 0.4, h * 0.35, -d * 0.2), (w * 0.4, h * 0.38, d * 0.35), BLACK, "stage"),
            rod((0, h * 0.75, -d / 2 + 0.06), (0, h * 0.55, d * 0.05), 0.022, body, "body_tube"),
            rod((0, h * 0.75, -d / 2 + 0.06), (0, h, -d * 0.3), 0.013, BLACK, "eyepiece"),
            cylinder(0.03, 0.03, (0, h * 0.5, d * 0.05), BLACK, "turret", 12),
            cylinder(0.008, h * 0.08, (0, h * 0.42, d * 0.05), CHROME, "objective", 8),
            cylinder_z(0.03, -d / 2 + 0.08, -d / 2 + 0.1, (w * 0.15, h * 0.3), BLACK, "focus_knob", 16),
            cylinder(0.02, h * 0.05, (0, h * 0.06, d * 0.05), BULB, "lamp", 12),
        ]
        return parts, []
    if form == "centrifuge":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.7, d / 2), (235, 235, 238, 255), "body"),
            lathe(
                [(0, 0), (r * 0.9, 0), (r * 0.85, h * 0.2), (0, h * 0.3)],
                (0, h * 0.7, -d * 0.05),
                (200, 205, 215, 255),
                "lid",
                28,
            ),
            tilted_box(
                (w * 0.7, h * 0.3, 0.02), (0, h * 0.4, d / 2 - 0.02), -15, (1, 0, 0), (60, 60, 65, 255), "panel"
            ),
            box_span((-w * 0.2, h * 0.45, d / 2 - 0.005), (w * 0.05, h * 0.55, d / 2), LIT, "display"),
        ]
        return parts, []
    if form == "balance":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.18, d / 2), (235, 235, 238, 255), "base"),
            box_span((-w * 0.3, h * 0.18, -d / 2 + 0.01), (w * 0.3, h, -d / 2 + 0.03), (235, 235, 238, 255), "back"),
            box_span((-w * 0.4, h * 0.18, -d / 2 + 0.03), (w * 0.4, h, d * 0.3), (210, 230, 240, 70), "draft_shield"),
            cylinder(min(w, d) * 0.15, 0.005, (0, h * 0.2, -d * 0.1), CHROME, "pan", 20),
            box_span((-w * 0.3, h * 0.03, d / 2 - 0.002), (w * 0.3, h * 0.15, d / 2), LIT, "display"),
        ]
        return parts, []
    # pill bottle
    parts += [
        cylinder(r, h * 0.78, (0, 0, 0), (220, 130, 40, 210), "bottle", 20),
        cylinder(r * 1.05, h * 0.22, (0, h * 0.78, 0), (245, 245, 245, 255), "cap", 20),
        cylinder(r * 1.01, h * 0.35, (0, h * 0.2, 0), PAPER, "label", 20),
    ]
    return parts, []


@generator("desk_item", keys=("form",))
def desk_item(w, h, d, s: Style):
    """Desk and office things: stapler, calculator, letter tray, binder, notebook, organizer, clipboard, tissue
    box, magazine, bookends, tape dispenser, file box, desk calendar, hole punch."""
    form = str(s.get("form", "stapler"))
    c = s.color("plastic")
    parts: list[trimesh.Trimesh] = []
    if form == "stapler":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.3, d / 2), BLACK, "base"),
            tilted_box((w * 0.9, h * 0.45, d * 0.95), (0, h * 0.65, 0.0), 3, (1, 0, 0), c, "arm"),
            cylinder_z(w * 0.35, -d / 2, -d / 2 + 0.02, (0, h * 0.5), CHROME, "hinge", 12),
        ]
        return parts, []
    if form == "calculator":
        parts += [
            tilted_box((w, h * 0.5, d), (0, h * 0.5, 0), -4, (1, 0, 0), (45, 45, 50, 255), "body"),
            box_span((-w * 0.4, h * 0.85, -d * 0.45), (w * 0.4, h * 0.95, -d * 0.2), LIT, "display"),
        ]
        for i in range(4):
            for j in range(5):
                x = -w * 0.36 + w * 0.24 * i
                z = -d * 0.1 + d * 0.12 * j
                parts.append(
                    box_span(
                        (x - w * 0.08, h * 0.72, z - d * 0.04),
                        (x + w * 0.08, h * 0.78 + 0.01 * (1 - j / 5), z + d * 0.04),
                        (200, 200, 205, 255) if i < 3 else ORANGE_KEY,
                        "key",
                    )
                )
        return parts, []
    if form == "letter_tray":
        for k in range(3):
            y = h * k / 3
            parts += [
                box_span((-w / 2, y, -d / 2), (w / 2, y + 0.005, d / 2), c, "tray_floor"),
                box_span((-w / 2, y, -d / 2), (-w / 2 + 0.005, y + h / 3 * 0.6, d / 2), c, "tray_side"),
                box_span((w / 2 - 0.005, y, -d / 2), (w / 2, y + h / 3 * 0.6, d / 2), c, "tray_side"),
                box_span((-w / 2, y, -d / 2), (w / 2, y + h / 3 * 0.6, -d / 2 + 0.005), c, "tray_back"),
                box_span(
                    (-w / 2 + 0.02, y + 0.005, -d / 2 + 0.02), (w / 2 - 0.02, y + 0.02, d / 2 - 0.04), PAPER, "papers"
                ),
            ]
            if k > 0:
                for x in (-w / 2 + 0.01, w / 2 - 0.01):
                    parts.append(
                        box_span(
                            (x - 0.004, y - h / 3 * 0.4, d / 2 - 0.02), (x + 0.004, y, d / 2 - 0.01), CHROME, "post"
                        )
                    )
        return parts, []
    if form == "binder":
        parts += [
            box_span((-w / 2, 0, -d / 2), (-w / 2 + 0.004, h, d / 2), c, "cover"),
            box_span((w / 2 - 0.004, 0, -d / 2), (w / 2, h, d / 2), c, "cover"),
            box_span((-w / 2, 0, -d / 2), (w / 2, h, -d / 2 + 0.006), c, "spine"),
            box_span(
                (-w / 2 + 0.006, 0.005, -d / 2 + 0.006), (w / 2 - 0.006, h - 0.005, d / 2 - 0.005), PAPER, "pages"
            ),
            box_span((-w * 0.3, h * 0.7, -d / 2), (w * 0.3, h * 0.85, -d / 2 + 0.0065), PAPER, "label"),
        ]
        return parts, []
    if form == "notebook":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.15, d / 2), c, "cover"),
            box_span(
                (-w / 2 + 0.005, h * 0.15, -d / 2 + 0.002), (w / 2 - 0.002, h * 0.85, d / 2 - 0.002), PAPER, "pages"
            ),
            box_span((-w / 2, h * 0.85, -d / 2), (w / 2, h, d / 2), c, "cover"),
            box_span((-w / 2, 0, -d / 2), (-w / 2 + 0.006, h, d / 2), BLACK, "binding"),
        ]
        return parts, []
    if form == "organizer":
        wood = s.color("wood")
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.01, d / 2), wood, "base"),
            box_span((-w / 2, 0.01, -d / 2), (w / 2, h, -d / 2 + 0.008), wood, "back"),
            box_span((-w / 2, 0.01, d * 0.1), (w / 2, h * 0.4, d * 0.1 + 0.008), wood, "divider"),
        ]
        for x in (-w / 2, w / 2 - 0.008):
            parts.append(box_span((x, 0.01, -d / 2), (x + 0.008, h, d / 2), wood, "side"))
        for k in range(3):
            parts.append(
                rod(
                    (-w * 0.3 + 0.03 * k, 0.01, d * 0.3),
                    (-w * 0.3 + 0.03 * k + 0.01, h * 0.9, d * 0.3),
                    0.004,
                    BRIGHT[k],
                    "pen",
                    6,
                )
            )
        parts.append(box_span((0.0, 0.01, -d / 2 + 0.01), (w * 0.4, h * 0.8, -d / 2 + 0.04), PAPER, "files"))
        return parts, []
    if form == "clipboard":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.3, d / 2), (160, 120, 80, 255), "board"),
            box_span((-w / 2 + 0.01, h * 0.3, -d / 2 + 0.01), (w / 2 - 0.01, h * 0.5, d / 2 - 0.05), PAPER, "paper"),
            box_span((-w * 0.25, h * 0.3, d / 2 - 0.05), (w * 0.25, h, d / 2 - 0.01), CHROME, "clip"),
        ]
        return parts, []
    if form == "tissue_box":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.8, d / 2), c, "box"),
            box_span((-w * 0.3, h * 0.8, -d * 0.2), (w * 0.3, h * 0.801, d * 0.2), DARK, "slot"),
            ellipsoid((w * 0.15, h * 0.2, d * 0.15), (0, h * 0.8, 0), PAPER, "tissue", 1),
        ]
        return parts, []
    if form == "magazine":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2), PAPER, "pages"),
            box_span((-w / 2, h * 0.9, -d / 2), (w / 2, h, d / 2), s.accent("paper"), "cover"),
            box_span((-w * 0.4, h * 0.95, -d * 0.4), (w * 0.1, h, -d * 0.25), PAPER, "title"),
        ]
        return parts, []
    if form == "bookends":
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.01)
            parts += [
                box_span((x - 0.01, 0, -d / 2), (x + 0.01, h, d / 2), s.color("metal"), "end"),
                box_span(
                    (x - 0.05 * sx - 0.04, 0, -d / 2), (x - 0.05 * sx + 0.04, 0.005, d / 2), s.color("metal"), "foot"
                ),
            ]
        for k in range(5):
            x = -w / 2 + 0.04 + (w - 0.08) * (k + 0.5) / 5
            parts.append(
                box_span(
                    (x - 0.015, 0.005, -d * 0.4),
                    (x + 0.015, h * float(s.rng.uniform(0.75, 0.95)), d * 0.4),
                    pick(s.rng, BRIGHT[:6]),
                    "book",
                )
            )
        return parts, []
    if form == "tape_dispenser":
        parts += [
            hull(
                [
                    (-w / 2, 0, -d / 2),
                    (w / 2, 0, -d / 2),
                    (-w / 2, 0, d / 2),
                    (w / 2, 0, d / 2),
                    (-w / 2, h * 0.5, -d / 2),
                    (w / 2, h * 0.5, -d / 2),
                    (-w / 2, h * 0.3, d / 2),
                    (w / 2, h * 0.3, d / 2),
                ],
                BLACK,
                "base",
            ),
            rod(
                (-w * 0.3, h * 0.6, -d * 0.1),
                (w * 0.3, h * 0.6, -d * 0.1),
                h * 0.38,
                (220, 230, 240, 200),
                "tape_roll",
                20,
            ),
        ]
        return parts, []
    if form == "file_box":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.9, d / 2), c, "box"),
            box_span((-w / 2, h * 0.9, -d / 2), (w / 2, h, d / 2), s.accent("plastic"), "lid"),
            box_span((-w * 0.15, h * 0.6, d / 2 - 0.001), (w * 0.15, h * 0.7, d / 2), DARK, "hand_hole"),
        ]
        return parts, []
    if form == "desk_calendar":
        parts += [
            hull(
                [
                    (-w / 2, 0, -d / 2),
                    (w / 2, 0, -d / 2),
                    (-w / 2, 0, d / 2),
                    (w / 2, 0, d / 2),
                    (-w / 2, h, -d * 0.1),
                    (w / 2, h, -d * 0.1),
                    (-w / 2, h, d * 0.1),
                    (w / 2, h, d * 0.1),
                ],
                PAPER,
                "pages",
            ),
            box_span((-w / 2, h * 0.97, -d * 0.12), (w / 2, h, d * 0.12), BLACK, "ring"),
        ]
        return parts, []
    # hole punch
    parts += [
        box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.35, d / 2), (60, 60, 65, 255), "base"),
        tilted_box((w * 0.95, h * 0.3, d * 0.8), (0, h * 0.7, d * 0.05), 5, (1, 0, 0), c, "lever"),
    ]
    return parts, []


@generator("device", keys=("form",))
def device(w, h, d, s: Style):
    """Electronics: tablet, headphones, desk and conference phones, router, radio, record player, soundbar,
    smart speaker, computer tower, desk fan, humidifier, air purifier, space heater, shredder, e-reader."""
    form = str(s.get("form", "tablet"))
    c = s.color("plastic")
    r = min(w, d) / 2
    parts: list[trimesh.Trimesh] = []
    if form in ("tablet", "e_reader"):
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.7, d / 2), (40, 40, 45, 255), "body"),
            box_span(
                (-w / 2 + 0.01, h * 0.7, -d / 2 + 0.012),
                (w / 2 - 0.01, h, d / 2 - 0.012),
                SCREEN if form == "tablet" else (220, 220, 210, 255),
                "screen",
            ),
        ]
        return parts, []
    if form == "headphones":
        cup_r = min(w * 0.22, h * 0.3)
        cy = cup_r
        pts = (
            [(-(w / 2 - 0.02), cy + cup_r * 0.5, 0)]
            + [
                (-(w / 2 - 0.02) * np.cos(a), cy + (h - cy - 0.01) * np.sin(a), 0)
                for a in np.linspace(0.15, np.pi - 0.15, 9)
            ]
            + [((w / 2 - 0.02), cy + cup_r * 0.5, 0)]
        )
        parts += tube_loop(pts, 0.008, BLACK, "headband")
        for sx in (-1, 1):
            parts += [
                rod(
                    (sx * (w / 2 - 0.04), cy, 0),
                    (sx * (w / 2), cy, 0),
                    cup_r,
                    c if s.get("color") else BLACK,
                    "ear_cup",
                    20,
                ),
                rod(
                    (sx * (w / 2 - 0.05), cy, 0),
                    (sx * (w / 2 - 0.04), cy, 0),
                    cup_r * 0.85,
                    (70, 70, 75, 255),
                    "cushion",
                    20,
                ),
            ]
        return parts, []
    if form == "desk_phone":
        parts += [
            hull(
                [
                    (-w / 2, 0, -d / 2),
                    (w / 2, 0, -d / 2),
                    (-w / 2, 0, d / 2),
                    (w / 2, 0, d / 2),
                    (-w / 2, h * 0.6, -d / 2),
                    (w / 2, h * 0.6, -d / 2),
                    (-w / 2, h * 0.25, d / 2),
                    (w / 2, h * 0.25, d / 2),
                ],
                (45, 45, 50, 255),
                "base",
            ),
            box_span((-w / 2 + 0.01, h * 0.6, -d / 2 + 0.01), (-w * 0.05, h, d / 2 - 0.05), BLACK, "handset"),
        ]
        for i in range(3):
            for j in range(4):
                x = w * 0.1 + w * 0.12 * i
                z = -d * 0.2 + d * 0.13 * j
                y = h * 0.6 - (h * 0.35) * (z + d / 2) / d + 0.004
                parts.append(
                    box_span(
                        (x - 0.008, y - 0.004, z - 0.008),
                        (x + 0.008, y + 0.004, z + 0.008),
                        (200, 200, 205, 255),
                        "key",
                    )
                )
        parts.append(box_span((w * 0.08, h * 0.55, -d / 2 + 0.01), (w * 0.42, h * 0.6, -d * 0.25), LIT, "display"))
        return parts, []
    if form == "conference_phone":
        tri = [(0.0, -d / 2), (w / 2, d / 2), (-w / 2, d / 2)]
        parts += [
            hull([(x, 0, z) for x, z in tri] + [(x * 0.85, h, z * 0.85) for x, z in tri], (45, 45, 50, 255), "body"),
            cylinder(min(w, d) * 0.15, 0.002, (0, h - 0.002, d * 0.1), LIT, "display", 16),
        ]
        return parts, []
    if form == "router":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.25, d / 2), c if s.get("color") else (30, 30, 35, 255), "body")
        ]
        for k in range(3):
            x = -w / 2 + 0.03 + (w - 0.06) * k / 2
            parts.append(rod((x, h * 0.2, -d / 2 + 0.01), (x * 1.1, h, -d / 2 + 0.005), 0.005, BLACK, "antenna", 6))
        for k in range(5):
            parts.append(
                box_span(
                    (-w * 0.3 + 0.03 * k, h * 0.1, d / 2 - 0.001),
                    (-w * 0.3 + 0.03 * k + 0.01, h * 0.14, d / 2),
                    (80, 220, 90, 255),
                    "led",
                )
            )
        return parts, []
    if form == "radio":
        wood = s.color("wood")
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.85, d / 2 - 0.005), wood, "cabinet"),
            box_span(
                (-w / 2 + 0.02, h * 0.08, d / 2 - 0.005),
                (w * 0.1, h * 0.75, d / 2),
                (200, 180, 140, 255),
                "speaker_cloth",
            ),
            box_span((w * 0.15, h * 0.45, d / 2 - 0.005), (w / 2 - 0.02, h * 0.7, d / 2), (240, 220, 160, 255), "dial"),
            rod((w * 0.3, h * 0.85, -d * 0.2), (-w * 0.2, h, -d * 0.3), 0.003, CHROME, "antenna", 4),
        ]
        parts += knobs(
            w * 0.15, w / 2 - 0.02, h * 0.25, d / 2 - 0.005, 2, min(0.015, h * 0.1), (80, 60, 40, 255), 0.005
        )
        return parts, []
    if form == "record_player":
        wood = s.color("wood")
        pr = min(w * 0.38, d * 0.45)
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.55, d / 2), wood, "plinth"),
            cylinder(pr, h * 0.06, (-w * 0.08, h * 0.55, 0), (40, 40, 42, 255), "platter", 32),
            cylinder(pr * 0.95, h * 0.02, (-w * 0.08, h * 0.61, 0), BLACK, "record", 32),
            cylinder(pr * 0.3, h * 0.005, (-w * 0.08, h * 0.63, 0), s.accent("paper"), "label", 20),
            rod((w * 0.38, h * 0.62, -d * 0.3), (w * 0.05, h * 0.65, d * 0.15), 0.005, CHROME, "tonearm", 6),
            cylinder(0.02, h * 0.08, (w * 0.38, h * 0.55, -d * 0.3), CHROME, "pivot", 12),
            # the open dust cover stands up from the plinth's back edge (it does not reach below the plinth)
            tilted_box(
                (w, h * 0.02, d * 0.95),
                (0, h * 0.55 + d * 0.475 * 0.966, -d / 2 + d * 0.475 * 0.259),
                75,
                (1, 0, 0),
                (215, 225, 235, 80),
                "dust_cover",
            ),
        ]
        return parts, []
    if form == "soundbar":
        parts += [box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2 - 0.004), BLACK, "body")]
        parts += grille(-w / 2 + 0.02, w / 2 - 0.02, h * 0.15, h * 0.85, d / 2 - 0.004, d / 2, 4, (55, 55, 60, 255))
        return parts, []
    if form == "smart_speaker":
        parts += [
            lathe(
                [(0, 0), (r * 0.95, 0), (r, h * 0.9), (r * 0.95, h), (0, h)],
                (0, 0, 0),
                c if s.get("color") else (200, 200, 205, 255),
                "body",
                28,
            ),
            cylinder(r * 0.9, 0.003, (0, h - 0.003, 0), (40, 160, 240, 255), "light_ring", 28),
        ]
        return parts, []
    if form == "pc_tower":
        parts += [
            box_span((-w / 2, 0.02, -d / 2), (w / 2, h, d / 2 - 0.01), (30, 30, 35, 255), "case"),
            box_span(
                (-w / 2 + 0.01, 0.05, d / 2 - 0.01), (w / 2 - 0.01, h - 0.02, d / 2), (45, 45, 50, 255), "front_panel"
            ),
            cylinder_z(0.01, d / 2 - 0.012, d / 2, (0, h - 0.06), (80, 180, 255, 255), "power_button", 12),
        ]
        parts += feet(w, d, 0.02, RUBBER, 0.03)
        return parts, []
    if form == "desk_fan":
        fr = min(w, h * 0.7) / 2 * 0.95
        cy = h - fr
        parts += [
            cylinder(r * 0.8, 0.03, (0, 0, 0), c, "base", 20),
            rod((0, 0.03, 0), (0, cy, -0.03), 0.012, c, "neck", 8),
            cylinder_z(fr * 0.3, -0.08, -0.02, (0, cy), c, "motor", 16),
            cylinder_z(fr, -0.02, 0.03, (0, cy), (220, 220, 225, 120), "cage", 28),
        ]
        for k in range(3):
            a = 2 * np.pi * k / 3
            parts.append(
                tilted_box(
                    (fr * 0.75, fr * 0.35, 0.006),
                    (fr * 0.45 * np.cos(a), cy + fr * 0.45 * np.sin(a), 0.005),
                    np.degrees(a),
                    (0, 0, 1),
                    (120, 170, 220, 255),
                    "blade",
                )
            )
        return parts, []
    if form in ("humidifier", "air_purifier", "space_heater"):
        body = c if s.get("color") else (240, 240, 240, 255)
        if form == "humidifier":
            parts += [
                lathe([(0, 0), (r, 0), (r * 0.95, h * 0.4), (0, h * 0.4)], (0, 0, 0), body, "base", 24),
                lathe(
                    [(0, 0), (r * 0.9, 0), (r * 0.7, h * 0.5), (r * 0.3, h * 0.58), (0, h * 0.58)],
                    (0, h * 0.4, 0),
                    (170, 210, 235, 160),
                    "tank",
                    24,
                ),
                cylinder(0.02, h * 0.02, (0, h * 0.98, 0), DARK, "nozzle", 10),
            ]
            return parts, []
        if form == "air_purifier":
            parts += [
                box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.95, d / 2 - 0.004), body, "body"),
                box_span(
                    (-w / 2 + 0.02, h * 0.95, -d / 2 + 0.02),
                    (w / 2 - 0.02, h, d / 2 - 0.02),
                    (90, 90, 95, 255),
                    "outlet",
                ),
                box_span((-w * 0.15, h * 0.8, d / 2 - 0.004), (w * 0.15, h * 0.88, d / 2), LIT, "display"),
            ]
            parts += grille(-w / 2 + 0.03, w / 2 - 0.03, 0.05, h * 0.7, d / 2 - 0.004, d / 2, 10, (200, 200, 205, 255))
            return parts, []
        parts += [
            box_span((-w / 2, 0.03, -d / 2), (w / 2, h, d / 2 - 0.01), (60, 60, 65, 255), "body"),
            box_span(
                (-w / 2 + 0.03, h * 0.15, d / 2 - 0.01),
                (w / 2 - 0.03, h * 0.8, d / 2 - 0.008),
                (240, 120, 40, 255),
                "element",
            ),
            box_span((-w / 2, 0, -d / 2 - 0.0), (w / 2, 0.03, d / 2), DARK, "foot"),
        ]
        parts += grille(-w / 2 + 0.03, w / 2 - 0.03, h * 0.15, h * 0.8, d / 2 - 0.008, d / 2, 8, CHROME, vertical=True)
        return parts, []
    if form == "shredder":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.8, d / 2), (40, 40, 45, 255), "bin"),
            box_span(
                (-w / 2 + 0.02, 0.05, d / 2 - 0.001), (w / 2 - 0.02, h * 0.7, d / 2), (220, 220, 225, 100), "window"
            ),
            box_span((-w / 2, h * 0.8, -d / 2), (w / 2, h, d / 2), (30, 30, 32, 255), "head"),
            box_span((-w * 0.4, h - 0.002, -0.005), (w * 0.4, h - 0.001, 0.005), BLACK, "slot"),
        ]
        return parts, []
    return parts, []


@generator("toy", keys=("form",))
def toy(w, h, d, s: Style):
    """Toys and games: building blocks, toy car, doll, chess set, board game, dollhouse, abacus, toy train."""
    form = str(s.get("form", "blocks"))
    rng = s.rng
    parts: list[trimesh.Trimesh] = []
    if form == "blocks":
        b = min(w, d) / 3
        for i in range(3):
            for j in range(3):
                if (i + j) % 2 and rng.uniform() < 0.5:
                    continue
                x, z = -w / 2 + b * (i + 0.5), -d / 2 + b * (j + 0.5)
                n = 1 + int(rng.integers(0, max(1, int(h / b))))
                for k in range(min(n, max(1, int(h / b)))):
                    parts.append(
                        box_span(
                            (x - b * 0.48, k * b, z - b * 0.48),
                            (x + b * 0.48, (k + 1) * b - 0.001, z + b * 0.48),
                            pick(rng, BRIGHT[:6]),
                            "block",
                        )
                    )
        parts.append(box_span((-w / 2, 0, -d / 2), (-w / 2 + b * 0.96, h, -d / 2 + b * 0.96), BRIGHT[0], "block"))
        return parts, []
    if form == "car":
        col = s.color("plastic")
        wr = min(h * 0.3, d * 0.18)
        parts += [
            box_span((-w / 2, wr * 0.8, -d / 2), (w / 2, h * 0.55, d / 2), col, "body"),
            box_span((-w * 0.4, h * 0.55, -d * 0.25), (w * 0.4, h, d * 0.15), col, "cabin"),
            box_span(
                (-w * 0.38, h * 0.6, d * 0.15 - 0.001),
                (w * 0.38, h * 0.95, d * 0.15),
                (150, 200, 230, 255),
                "windscreen",
            ),
        ]
        for sx in (-1, 1):
            for z in (-d / 2 + wr * 1.3, d / 2 - wr * 1.3):
                parts.append(
                    rod((sx * (w / 2 - 0.004), wr, z), (sx * (w / 2 - w * 0.18), wr, z), wr, BLACK, "wheel", 14)
                )
        return parts, []
    if form == "doll":
        skin = (240, 210, 185, 255)
        dress = s.color("fabric")
        parts += [
            frustum(min(w, d) * 0.45, min(w, d) * 0.15, h * 0.5, (0, 0, 0), dress, "dress", 20),
            cylinder(min(w, d) * 0.13, h * 0.15, (0, h * 0.5, 0), dress, "bodice", 12),
            ellipsoid((w * 0.2, h * 0.12, d * 0.25), (0, h * 0.78, 0), skin, "head", 2),
            ellipsoid((w * 0.24, h * 0.1, d * 0.3), (0, h * 0.86, -d * 0.04), (120, 70, 30, 255), "hair", 2),
        ]
        for sx in (-1, 1):
            parts.append(
                rod((sx * w * 0.12, h * 0.62, 0), (sx * w * 0.4, h * 0.4, d * 0.05), min(w, d) * 0.05, skin, "arm")
            )
        return parts, []
    if form == "chess_set":
        parts.append(box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.15, d / 2), WOOD_DARK, "board"))
        cw, cd = w / 8, d / 8
        for i in range(8):
            for j in range(8):
                if (i + j) % 2 == 0:
                    parts.append(
                        box_span(
                            (-w / 2 + i * cw, h * 0.15, -d / 2 + j * cd),
                            (-w / 2 + (i + 1) * cw, h * 0.16, -d / 2 + (j + 1) * cd),
                            (235, 215, 180, 255),
                            "square",
                        )
                    )
        ph = h * 0.84
        for i in range(8):
            for j, col in (
                (0, (240, 235, 220, 255)),
                (1, (240, 235, 220, 255)),
                (6, (35, 30, 30, 255)),
                (7, (35, 30, 30, 255)),
            ):
                x, z = -w / 2 + (i + 0.5) * cw, -d / 2 + (j + 0.5) * cd
                tall = ph if j in (0, 7) else ph * 0.6
                parts.append(
                    lathe(
                        [(0, 0), (cw * 0.32, 0), (cw * 0.12, tall * 0.6), (cw * 0.2, tall * 0.85), (0, tall)],
                        (x, h * 0.16, z),
                        col,
                        "piece",
                        10,
                    )
                )
        return parts, []
    if form == "board_game":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2), s.color("paper"), "box"),
            box_span((-w * 0.4, h * 0.99, -d * 0.35), (w * 0.4, h, d * 0.1), (245, 240, 225, 255), "lid_art"),
        ]
        for k in range(3):
            parts.append(
                box_span(
                    (-w * 0.35 + w * 0.25 * k, h * 0.99, d * 0.2),
                    (-w * 0.2 + w * 0.25 * k, h, d * 0.35),
                    BRIGHT[k + 2],
                    "title_block",
                )
            )
        return parts, []
    if form == "dollhouse":
        wood = (240, 230, 215, 255)
        roof = s.color("paper")
        wall_h = h * 0.65
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.02, d / 2), wood, "floor"),
            box_span((-w / 2, 0.02, -d / 2), (w / 2, wall_h, -d / 2 + 0.015), wood, "back"),
            box_span((-w / 2, 0.02, -d / 2), (-w / 2 + 0.015, wall_h, d / 2), wood, "side"),
            box_span((w / 2 - 0.015, 0.02, -d / 2), (w / 2, wall_h, d / 2), wood, "side"),
            box_span(
                (-w / 2 + 0.015, wall_h * 0.5, -d / 2 + 0.015),
                (w / 2 - 0.015, wall_h * 0.5 + 0.015, d / 2),
                wood,
                "upper_floor",
            ),
            box_span((-w / 2 + 0.015, 0.02, -0.005), (-w * 0.0, wall_h * 0.5, 0.005), wood, "partition"),
            hull(
                [
                    (-w / 2, wall_h, -d / 2),
                    (w / 2, wall_h, -d / 2),
                    (-w / 2, wall_h, d / 2),
                    (w / 2, wall_h, d / 2),
                    (-w / 2, h, -0.001),
                    (w / 2, h, -0.001),
                    (-w / 2, h, 0.001),
                    (w / 2, h, 0.001),
                ],
                roof,
                "roof",
            ),
        ]
        for x, y in ((-w * 0.25, wall_h * 0.65), (w * 0.25, wall_h * 0.65), (w * 0.25, wall_h * 0.15)):
            parts.append(
                box_span(
                    (x - 0.04, y, -d / 2 + 0.015), (x + 0.04, y + 0.08, -d / 2 + 0.017), (150, 200, 230, 255), "window"
                )
            )
        parts.append(box_span((-w * 0.3, 0.02, -d / 2 + 0.1), (-w * 0.15, 0.1, -d / 2 + 0.2), BRIGHT[0], "furniture"))
        return parts, []
    if form == "abacus":
        wood = s.color("wood")
        parts += [box_span((-w / 2, 0, -d / 2), (w / 2, 0.02, d / 2), wood, "base")]
        for x in (-w / 2 + 0.01, w / 2 - 0.01):
            parts.append(box_span((x - 0.01, 0.02, -d * 0.1), (x + 0.01, h, d * 0.1), wood, "upright"))
        n = max(4, int((h - 0.05) / 0.03))
        for k in range(n):
            y = 0.05 + (h - 0.08) * k / (n - 1)
            parts.append(rod((-w / 2 + 0.02, y, 0), (w / 2 - 0.02, y, 0), 0.002, CHROME, "wire", 4))
            for b in range(6):
                x = -w / 2 + 0.04 + 0.025 * b + (w * 0.3 if b > 3 else 0)
                parts.append(ellipsoid((0.011, 0.012, 0.012), (x, y, 0), BRIGHT[k % 6], "bead", 1))
        return parts, []
    # toy train on a loop of track
    parts.append(box_span((-w / 2, 0, -d / 2), (w / 2, 0.01, d / 2), (120, 80, 50, 255), "track_bed"))
    for k in range(3):
        x = -w / 2 + 0.05 + (w - 0.1) * k / 3
        col = BRIGHT[k]
        parts += [
            box_span((x, 0.03, -d * 0.3), (x + (w - 0.1) / 3 - 0.02, h * 0.6, d * 0.3), col, "wagon"),
            rod((x + 0.03, 0.03, -d * 0.32), (x + 0.03, 0.03, d * 0.32), 0.02, BLACK, "axle", 10),
        ]
    parts.append(cylinder(min(w, d) * 0.08, h * 0.4, (-w / 2 + 0.08, h * 0.6, 0), BLACK, "chimney", 10))
    return parts, []


@generator("accessory", keys=("form",))
def accessory(w, h, d, s: Style):
    """Things people carry and wear: handbag, a pair of shoes, folded clothes, shopping bag, gift box, jewelry box,
    backpack, hair dryer, hat."""
    form = str(s.get("form", "handbag"))
    c = s.color("fabric")
    parts: list[trimesh.Trimesh] = []
    if form == "handbag":
        body_h = h * 0.6
        parts += [
            hull(
                [
                    (-w / 2, 0, -d / 2),
                    (w / 2, 0, -d / 2),
                    (-w / 2, 0, d / 2),
                    (w / 2, 0, d / 2),
                    (-w * 0.4, body_h, -d * 0.3),
                    (w * 0.4, body_h, -d * 0.3),
                    (-w * 0.4, body_h, d * 0.3),
                    (w * 0.4, body_h, d * 0.3),
                ],
                c,
                "bag",
            ),
            box_span((-w * 0.1, body_h * 0.7, d * 0.3), (w * 0.1, body_h * 0.8, d * 0.42), GOLD, "clasp"),
        ]
        parts += tube_loop(
            [(-w * 0.25, body_h, 0), (-w * 0.22, h - 0.01, 0), (w * 0.22, h - 0.01, 0), (w * 0.25, body_h, 0)],
            0.008,
            c,
            "handle",
        )
        return parts, []
    if form == "shoes":
        col = c
        for k in range(2):
            x0 = -w / 2 + k * w / 2 + 0.005
            x1 = x0 + w / 2 - 0.01
            parts += [
                box_span((x0, 0, -d / 2), (x1, h * 0.2, d / 2), RUBBER, "sole"),
                box_span((x0 + 0.003, h * 0.2, -d / 2), (x1 - 0.003, h, -d / 2 + d * 0.35), col, "heel_counter"),
                ellipsoid(((x1 - x0) / 2, h * 0.45, d * 0.35), ((x0 + x1) / 2, h * 0.2, d * 0.12), col, "toe", 2),
                box_span(
                    (x0 + 0.01, h * 0.6, -d * 0.15), (x1 - 0.01, h * 0.62, d * 0.05), (240, 240, 240, 255), "laces"
                ),
            ]
        return parts, []
    if form == "folded_clothes":
        n = max(2, int(h / 0.03))
        lh = h / n
        for k in range(n):
            col = pick(s.rng, BRIGHT)
            parts += [
                box_span((-w / 2, k * lh, -d / 2), (w / 2, (k + 1) * lh - 0.001, d / 2), col, "garment"),
                box_span(
                    (-w * 0.15, (k + 1) * lh - 0.002, d / 2 - 0.05),
                    (w * 0.15, (k + 1) * lh - 0.001, d / 2),
                    (240, 240, 240, 255),
                    "collar",
                ),
            ]
        return parts, []
    if form == "shopping_bag":
        body_h = h * 0.72
        parts += [
            box_span(
                (-w / 2, 0, -d / 2),
                (w / 2, body_h, d / 2),
                s.color("paper") if s.get("color") else (200, 160, 110, 255),
                "bag",
            ),
            box_span(
                (-w * 0.3, body_h * 0.4, d / 2 - 0.001), (w * 0.3, body_h * 0.7, d / 2), (245, 245, 240, 255), "logo"
            ),
        ]
        for z in (-d / 2 + 0.01, d / 2 - 0.01):
            parts += tube_loop(
                [(-w * 0.2, body_h, z), (-w * 0.15, h - 0.005, z), (w * 0.15, h - 0.005, z), (w * 0.2, body_h, z)],
                0.004,
                DARK,
                "handle",
            )
        parts.append(
            box_span(
                (-w / 2 + 0.01, body_h - 0.001, -d / 2 + 0.01),
                (w / 2 - 0.01, body_h, d / 2 - 0.01),
                (240, 240, 235, 255),
                "tissue",
            )
        )
        return parts, []
    if form == "gift_box":
        col = s.color("paper")
        rib = pick(s.rng, ((235, 200, 60, 255), (240, 240, 240, 255), (200, 40, 40, 255)))
        bh = h * 0.8
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, bh * 0.85, d / 2), col, "box"),
            box_span((-w / 2 - 0.0, bh * 0.8, -d / 2), (w / 2, bh, d / 2), col, "lid"),
            box_span((-w * 0.06, 0.001, -d / 2 - 0.0), (w * 0.06, bh + 0.001, d / 2), rib, "ribbon"),
            box_span((-w / 2, 0.001, -d * 0.06), (w / 2, bh + 0.001, d * 0.06), rib, "ribbon"),
            ellipsoid((w * 0.18, h - bh, d * 0.08), (-w * 0.1, bh, 0), rib, "bow", 1),
            ellipsoid((w * 0.18, h - bh, d * 0.08), (w * 0.1, bh, 0), rib, "bow", 1),
        ]
        return parts, []
    if form == "jewelry_box":
        wood = s.color("wood")
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.6, d / 2), wood, "box"),
            box_span(
                (-w / 2 + 0.01, h * 0.55, -d / 2 + 0.01),
                (w / 2 - 0.01, h * 0.6, d / 2 - 0.01),
                (120, 30, 50, 255),
                "velvet",
            ),
            tilted_box((w, h * 0.4, 0.015), (0, h * 0.6 + h * 0.2, -d / 2 + 0.01), -10, (1, 0, 0), wood, "lid"),
            box_span(
                (-w * 0.3, h * 0.65, -d / 2 + 0.018), (w * 0.3, h * 0.95, -d / 2 + 0.02), (200, 215, 225, 255), "mirror"
            ),
            ellipsoid((0.012, 0.008, 0.012), (w * 0.1, h * 0.61, d * 0.1), GOLD, "ring", 1),
        ]
        return parts, []
    if form == "backpack":
        pack = lathe([(0, 0), (0.5, 0), (0.5, 0.8), (0.3, 0.97), (0, 1.0)], (0, 0, 0), c, "pack", 20)
        pack.apply_scale([w, h, d * 0.8])
        pack.apply_translation([0, 0, -d * 0.1])
        parts += [
            pack,
            box_span((-w * 0.35, h * 0.1, d * 0.25), (w * 0.35, h * 0.5, d / 2), c, "front_pocket"),
            box_span((-w * 0.3, h * 0.45, d / 2 - 0.002), (w * 0.3, h * 0.47, d / 2), DARK, "zip"),
        ]
        for sx in (-1, 1):
            parts.append(
                box_span(
                    (sx * w * 0.25 - 0.025, h * 0.15, -d / 2),
                    (sx * w * 0.25 + 0.025, h * 0.85, -d / 2 + 0.03),
                    DARK,
                    "strap",
                )
            )
        return parts, []
    if form == "hair_dryer":
        body_r = min(h * 0.3, d * 0.45)
        parts += [
            rod(
                (-w / 2 + 0.02, h - body_r, 0),
                (w / 2, h - body_r, 0),
                body_r,
                c if s.get("color") else BLACK,
                "barrel",
                16,
            ),
            rod((w / 2 - 0.005, h - body_r, 0), (w / 2, h - body_r, 0), body_r * 0.8, DARK, "nozzle", 16),
            tilted_box(
                (0.04, h - body_r, 0.035),
                (-w * 0.1, (h - body_r) / 2, 0),
                -12,
                (0, 0, 1),
                c if s.get("color") else BLACK,
                "grip",
            ),
            # a flat heel under the grip that reaches under the barrel: it stands without toppling
            box_span((-w * 0.1 - 0.05, 0, -d * 0.4), (w * 0.2, 0.012, d * 0.4), DARK, "base"),
        ]
        return parts, []
    # hat
    parts += [
        cylinder(min(w, d) / 2, h * 0.06, (0, 0, 0), c, "brim", 28, (1.0, d / w if w > 0 else 1.0)),
        lathe(
            [(0, 0), (min(w, d) * 0.3, 0), (min(w, d) * 0.28, h * 0.9), (0, h * 0.94)], (0, h * 0.06, 0), c, "crown", 24
        ),
        cylinder(min(w, d) * 0.305, h * 0.12, (0, h * 0.08, 0), DARK, "band", 24),
    ]
    return parts, []


@generator("decor_piece", keys=("form",))
def decor_piece(w, h, d, s: Style):
    """Decorative things: trophy, hourglass, candelabra, lantern, figurine, service bell, piggy bank, snow globe,
    music box, wind chime."""
    form = str(s.get("form", "trophy"))
    r = min(w, d) / 2
    parts: list[trimesh.Trimesh] = []
    if form == "trophy":
        metal = s.color("metal") if s.get("color") else GOLD
        plinth = h * 0.2
        parts += [
            box_span((-w * 0.4, 0, -d * 0.4), (w * 0.4, plinth, d * 0.4), WOOD_DARK, "plinth"),
            box_span((-w * 0.25, plinth * 0.3, d * 0.4 - 0.001), (w * 0.25, plinth * 0.7, d * 0.4), metal, "plaque"),
            lathe(
                [
                    (0, 0),
                    (r * 0.4, 0),
                    (r * 0.12, h * 0.15),
                    (r * 0.1, h * 0.35),
                    (r * 0.55, h * 0.45),
                    (r * 0.6, h - plinth),
                    (r * 0.55, h - plinth),
                    (0.005, h * 0.5),
                    (0, h * 0.5),
                ],
                (0, plinth, 0),
                metal,
                "cup",
                24,
            ),
        ]
        for sx in (-1, 1):
            parts += tube_loop(
                [
                    (sx * r * 0.55, plinth + h * 0.68, 0),
                    (sx * r * 0.97, plinth + h * 0.62, 0),
                    (sx * r * 0.4, plinth + h * 0.4, 0),
                ],
                0.006,
                metal,
                "handle",
            )
        return parts, []
    if form == "hourglass":
        wood = s.color("wood")
        parts += [
            cylinder(r, h * 0.06, (0, 0, 0), wood, "base", 20),
            cylinder(r, h * 0.06, (0, h * 0.94, 0), wood, "top", 20),
            lathe(
                [
                    (0, 0),
                    (r * 0.75, 0),
                    (r * 0.7, h * 0.3),
                    (r * 0.06, h * 0.44),
                    (r * 0.7, h * 0.58),
                    (r * 0.75, h * 0.88),
                    (0, h * 0.88),
                ],
                (0, h * 0.06, 0),
                CLEAR,
                "glass",
                20,
            ),
            frustum(r * 0.6, 0.002, h * 0.25, (0, h * 0.06, 0), (220, 190, 130, 255), "sand", 16),
        ]
        for k in range(3):
            a = 2 * np.pi * k / 3
            parts.append(
                rod(
                    (r * 0.85 * np.cos(a), h * 0.06, r * 0.85 * np.sin(a)),
                    (r * 0.85 * np.cos(a), h * 0.94, r * 0.85 * np.sin(a)),
                    0.006,
                    wood,
                    "post",
                    6,
                )
            )
        return parts, []
    if form == "candelabra":
        metal = s.color("metal") if s.get("color") else (200, 170, 90, 255)
        arm_y = h * 0.55
        parts += [
            lathe(
                [(0, 0), (r * 0.5, 0), (r * 0.2, h * 0.08), (r * 0.08, h * 0.5), (0, h * 0.55)],
                (0, 0, 0),
                metal,
                "stem",
                20,
            )
        ]
        for x in (-w / 2 + 0.03, 0.0, w / 2 - 0.03):
            top = arm_y + (0.08 if x == 0 else 0.0)
            if x != 0:
                parts += tube_loop(
                    [(0, arm_y - 0.06, 0), (x * 0.6, arm_y - 0.08, 0), (x, arm_y - 0.02, 0)], 0.006, metal, "arm"
                )
            parts += [
                cylinder(0.02, 0.02, (x, top, 0), metal, "cup", 12),
                cylinder(0.011, h - top - 0.05, (x, top + 0.02, 0), (245, 240, 225, 255), "candle", 10),
                ellipsoid((0.006, 0.015, 0.006), (x, h - 0.015, 0), (255, 190, 60, 255), "flame", 1),
            ]
        return parts, []
    if form == "lantern":
        metal = s.color("metal") if s.get("color") else BLACK
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.06, d / 2), metal, "base"),
            hull(
                [
                    (-w / 2, h * 0.75, -d / 2),
                    (w / 2, h * 0.75, -d / 2),
                    (-w / 2, h * 0.75, d / 2),
                    (w / 2, h * 0.75, d / 2),
                    (0, h * 0.9, 0),
                ],
                metal,
                "roof",
            ),
            box_span(
                (-w / 2 + 0.01, h * 0.06, -d / 2 + 0.01),
                (w / 2 - 0.01, h * 0.75, d / 2 - 0.01),
                (230, 230, 225, 60),
                "glass",
            ),
            cylinder(r * 0.3, h * 0.3, (0, h * 0.06, 0), (245, 240, 225, 255), "candle", 12),
            ellipsoid((0.01, 0.02, 0.01), (0, h * 0.4, 0), (255, 190, 60, 255), "flame", 1),
        ]
        for x in (-w / 2, w / 2 - 0.012):
            for z in (-d / 2, d / 2 - 0.012):
                parts.append(box_span((x, h * 0.06, z), (x + 0.012, h * 0.75, z + 0.012), metal, "post"))
        parts += tube_loop([(-w * 0.2, h * 0.9, 0), (0, h - 0.006, 0), (w * 0.2, h * 0.9, 0)], 0.005, metal, "ring")
        return parts, []
    if form == "bell":
        parts += [
            cylinder(r, h * 0.12, (0, 0, 0), WOOD_DARK, "base", 24),
            lathe(
                [(0, 0), (r * 0.85, 0), (r * 0.8, h * 0.2), (r * 0.4, h * 0.6), (0, h * 0.68)],
                (0, h * 0.12, 0),
                GOLD,
                "dome",
                24,
            ),
            cylinder(r * 0.1, h * 0.2, (0, h * 0.8, 0), GOLD, "plunger", 10),
        ]
        return parts, []
    if form == "piggy_bank":
        pink = s.color("ceramic") if s.get("color") else (240, 170, 185, 255)
        parts += [
            ellipsoid((w * 0.35, h * 0.38, d * 0.5), (0, h * 0.5, 0), pink, "body", 2),
            cylinder_z(min(w, h) * 0.12, d * 0.45, d / 2, (0, h * 0.5), pink, "snout", 16),
            box_span((-w * 0.08, h * 0.87, -0.003), (w * 0.08, h * 0.89, 0.003), DARK, "slot"),
        ]
        for sx in (-1, 1):
            for sz in (-1, 1):
                parts.append(cylinder(min(w, d) * 0.08, h * 0.15, (sx * w * 0.2, 0, sz * d * 0.25), pink, "leg", 10))
            parts.append(ellipsoid((w * 0.07, h * 0.1, d * 0.05), (sx * w * 0.18, h * 0.88, d * 0.25), pink, "ear", 1))
        return parts, []
    if form == "snow_globe":
        parts += [
            frustum(r, r * 0.8, h * 0.25, (0, 0, 0), WOOD_DARK, "base", 24),
            ellipsoid(
                (r * 0.85, (h * 0.75) / 2, r * 0.85), (0, h * 0.25 + h * 0.75 / 2, 0), (220, 235, 245, 70), "globe", 3
            ),
            hull(
                [
                    (-r * 0.3, h * 0.27, -r * 0.2),
                    (r * 0.3, h * 0.27, -r * 0.2),
                    (-r * 0.3, h * 0.27, r * 0.2),
                    (r * 0.3, h * 0.27, r * 0.2),
                    (0, h * 0.6, 0),
                ],
                (60, 130, 70, 255),
                "tree",
            ),
        ]
        return parts, []
    if form == "music_box":
        wood = s.color("wood")
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.6, d / 2), wood, "box"),
            tilted_box((w, h * 0.4, 0.012), (0, h * 0.8, -d / 2 + 0.01), -8, (1, 0, 0), wood, "lid"),
            cylinder(r * 0.1, h * 0.15, (0, h * 0.6, 0), GOLD, "spindle", 10),
            ellipsoid((r * 0.1, h * 0.12, r * 0.1), (0, h * 0.85, 0), (245, 200, 210, 255), "dancer", 1),
        ]
        return parts, []
    # figurine
    c = s.color("ceramic")
    parts += [
        cylinder(r, h * 0.08, (0, 0, 0), c, "base", 20),
        frustum(r * 0.6, r * 0.25, h * 0.55, (0, h * 0.08, 0), c, "body", 20),
        ellipsoid((r * 0.25, h * 0.12, r * 0.25), (0, h * 0.82, 0), c, "head", 2),
    ]
    return parts, []


@generator("hearth", keys=("form",))
def hearth(w, h, d, s: Style):
    """A fireplace (a mantel surround, a firebox with logs and flames, a hearth slab), a wood stove with a flue, or
    a domed brick pizza oven (``form``: ``fireplace``, ``stove``, ``pizza_oven``)."""
    form = str(s.get("form", "fireplace"))
    parts: list[trimesh.Trimesh] = []
    if form == "pizza_oven":
        brick = s.color("stone") if s.get("material") else (175, 85, 55, 255)
        base_h = h * 0.45
        r = min(w, d) / 2
        dome_h = h - base_h - min(0.35, h * 0.2)
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, base_h, d / 2), (150, 150, 145, 255), "base"),
            box_span((-w / 2, base_h - 0.08, -d / 2), (w / 2, base_h, d / 2), (200, 200, 195, 255), "hearth_slab"),
            upper_half(
                ellipsoid((w / 2 * 0.98, dome_h, d / 2 * 0.98), (0, base_h, 0), brick, "dome", 3), base_h, brick, "dome"
            ),
            cylinder(
                min(0.1, r * 0.2), h - base_h - dome_h * 0.8, (0, base_h + dome_h * 0.8, -d * 0.1), DARK, "flue", 16
            ),
        ]
        arch_r = min(w * 0.22, dome_h * 0.5)
        mouth = cylinder_z(arch_r, d / 2 * 0.7, d / 2, (0, base_h), (25, 20, 20, 255), "mouth", 24)
        parts.append(upper_half(mouth, base_h, (25, 20, 20, 255), "mouth"))
        for k in range(3):
            parts.append(
                frustum(
                    0.05,
                    0.004,
                    arch_r * 0.7,
                    (-0.08 + 0.08 * k, base_h, d * 0.2),
                    pick(s.rng, ((250, 150, 40, 255), (250, 200, 60, 255))),
                    "flame",
                    10,
                )
            )
        return parts, []
    if form == "stove":
        iron = (40, 40, 42, 255)
        body_h = min(0.8, h * 0.5)
        parts += [
            box_span((-w / 2, 0.12, -d / 2), (w / 2, body_h, d / 2 - 0.02), iron, "body"),
            box_span((-w / 2 + 0.06, 0.18, d / 2 - 0.02), (w / 2 - 0.06, body_h - 0.08, d / 2 - 0.004), iron, "door"),
            box_span(
                (-w / 2 + 0.1, 0.25, d / 2 - 0.004),
                (w / 2 - 0.1, body_h - 0.15, d / 2 - 0.001),
                (240, 120, 40, 255),
                "fire_glass",
            ),
            cylinder(0.08, h - body_h, (0, body_h, -d * 0.15), iron, "flue", 16),
        ]
        for sx in (-1, 1):
            for sz in (-1, 1):
                parts.append(
                    box_span(
                        (sx * (w / 2 - 0.05) - 0.025, 0, sz * (d / 2 - 0.06) - 0.025),
                        (sx * (w / 2 - 0.05) + 0.025, 0.12, sz * (d / 2 - 0.06) + 0.025),
                        iron,
                        "leg",
                    )
                )
        parts.append(
            rod(
                (w / 2 - 0.08, body_h - 0.12, d / 2 - 0.004),
                (w / 2 - 0.08, body_h - 0.25, d / 2 - 0.004),
                0.008,
                CHROME,
                "handle",
            )
        )
        return parts, []
    stone = s.color("stone") if s.get("material") else (225, 220, 210, 255)
    wood = s.accent("wood")
    hearth_h = 0.05
    mantel_y = h - 0.07
    fb_w, fb_h = w * 0.5, min(h * 0.55, 0.7)
    parts += [
        box_span((-w / 2, 0, -d / 2), (w / 2, hearth_h, d / 2), (90, 90, 95, 255), "hearth"),
        box_span((-w / 2 + 0.05, hearth_h, -d / 2), (-fb_w / 2, mantel_y, d / 2 - 0.1), stone, "jamb"),
        box_span((fb_w / 2, hearth_h, -d / 2), (w / 2 - 0.05, mantel_y, d / 2 - 0.1), stone, "jamb"),
        box_span((-fb_w / 2, hearth_h + fb_h, -d / 2), (fb_w / 2, mantel_y, d / 2 - 0.1), stone, "lintel"),
        box_span(
            (-fb_w / 2, hearth_h, -d / 2), (fb_w / 2, hearth_h + fb_h, -d / 2 + 0.05), (35, 30, 30, 255), "firebox_back"
        ),
        box_span((-w / 2, mantel_y, -d / 2), (w / 2, h, d / 2), wood, "mantel_shelf"),
    ]
    for k in range(3):
        x = -fb_w * 0.25 + fb_w * 0.25 * k
        parts.append(
            rod(
                (x - 0.08, hearth_h + 0.04, -d * 0.1),
                (x + 0.08, hearth_h + 0.05, d * 0.05),
                0.035,
                (110, 75, 45, 255),
                "log",
                10,
            )
        )
    for k in range(4):
        x = -fb_w * 0.3 + fb_w * 0.2 * k
        parts.append(
            frustum(
                0.05,
                0.004,
                fb_h * float(s.rng.uniform(0.3, 0.55)),
                (x, hearth_h + 0.06, -d * 0.05),
                pick(s.rng, ((250, 150, 40, 255), (250, 200, 60, 255), (240, 90, 30, 255))),
                "flame",
                10,
            )
        )
    return parts, []

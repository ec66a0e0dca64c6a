"""Shape families of machines on stands: ``machine`` (workshop and household machines on the floor),
``fitness`` (exercise machines and weights) and ``pole_stand`` (things on a pole and a base).

``machine`` parameters: ``form`` (``table_saw``, ``band_saw``, ``drill_press``, ``lathe``, ``pottery_wheel``,
``kiln``, ``compressor``, ``shop_vac``, ``lawn_mower``, ``vacuum``, ``loom``, ``printer_3d``).

``fitness`` parameters: ``form`` (``rower``, ``elliptical``, ``cable``, ``power_rack``, ``weight_bench``,
``plyo_box``, ``kettlebell``, ``dumbbell``, ``step``, ``stepper``).

``pole_stand`` parameters: ``base`` (``tripod``, ``disc``, ``star`` five casters, ``cross``), ``head``
(``iv`` hooks and a drip bag, ``mic`` a boom and a microphone, ``desk`` a music desk, ``ring`` a ring light,
``fan`` a caged fan, ``monitor`` a patient monitor, ``lamp`` an examination lamp, ``telescope``, ``camera``,
``scale`` a physician's beam scale, ``sign`` a sign board, ``speaker``, ``sanitizer`` a dispenser).
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, Style, generator
from .parts import box_span, cylinder, cylinder_z, ellipsoid, frustum, lathe, rod
from .shapes import (
    BLACK,
    BRIGHT,
    CHROME,
    LIT,
    RUBBER,
    SCREEN,
    STEEL,
    TERRACOTTA,
    casters,
    grille,
    screen,
    tilted_box,
    tube_loop,
    wheel_x,
    wheel_z,
)

__all__ = ["machine", "fitness", "pole_stand"]


@generator("machine", keys=("form",))
def machine(w, h, d, s: Style):
    """Floor machines: saws, a drill press, a lathe, a potter's wheel, a kiln, a compressor, vacuums, a loom."""
    form = str(s.get("form", "table_saw"))
    body = s.color("metal")
    parts: list[trimesh.Trimesh] = []
    if form == "table_saw":
        th = h - 0.02
        parts += [
            box_span((-w * 0.3, 0, -d * 0.3), (w * 0.3, th - 0.05, d * 0.3), body, "cabinet"),
            box_span((-w / 2, th - 0.05, -d / 2), (w / 2, th, d / 2), (190, 190, 195, 255), "table"),
            cylinder_z(0.12, -0.003, 0.003, (0.0, th - 0.04), (200, 200, 205, 255), "blade", 28),
            box_span((-0.06, th, -0.18), (0.06, h, 0.05), (230, 120, 30, 255), "guard"),
            box_span((w * 0.2, th, -d / 2), (w * 0.24, th + 0.06, d / 2), (230, 120, 30, 255), "fence"),
            cylinder_z(0.05, d * 0.3, d * 0.3 + 0.04, (0.0, th * 0.55), DARK, "handwheel", 16),
        ]
        parts[2].apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0, 1, 0], (0, 0, 0)))
        return parts, []
    if form == "band_saw":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.08, d / 2), DARK, "base"),
            box_span((-w * 0.3, 0.08, -d * 0.3), (w * 0.3, h * 0.45, d * 0.2), body, "stand"),
            box_span((-w / 2, h * 0.5, -d / 2), (w / 2, h * 0.53, d / 2), (190, 190, 195, 255), "table"),
            box_span((-w * 0.1, h * 0.45, -d * 0.45), (w * 0.1, h, -d * 0.2), body, "spine"),
            cylinder_z(d * 0.3, -d * 0.2, -d * 0.05, (0, h * 0.82), body, "upper_wheel_cover", 24),
            cylinder_z(d * 0.3, -d * 0.2, -d * 0.05, (0, h * 0.3), body, "lower_wheel_cover", 24),
            box_span((-0.01, h * 0.53, 0.05), (0.01, h * 0.72, 0.06), (210, 210, 215, 255), "blade"),
            box_span((-0.04, h * 0.72, -d * 0.05), (0.04, h * 0.78, 0.08), body, "guide"),
        ]
        return parts, []
    if form == "drill_press":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.06, d / 2), DARK, "base"),
            cylinder(0.04, h - 0.25, (0, 0.06, -d / 2 + 0.1), CHROME, "column", 16),
            box_span((-w * 0.35, h * 0.45, -d / 2 + 0.05), (w * 0.35, h * 0.48, d * 0.15), body, "table"),
            box_span((-w * 0.3, h - 0.3, -d / 2 + 0.02), (w * 0.3, h - 0.08, d * 0.25), body, "head"),
            box_span((-w * 0.25, h - 0.08, -d / 2 + 0.05), (w * 0.25, h, -d / 2 + 0.25), body, "motor"),
            cylinder(0.012, 0.15, (0, h - 0.45, d * 0.12), CHROME, "chuck", 10),
        ]
        for k in range(3):
            a = 2 * np.pi * k / 3
            parts.append(
                rod(
                    (w * 0.3, h - 0.2, 0),
                    (w * 0.3 + 0.02, h - 0.2 + 0.1 * np.sin(a), 0.1 * np.cos(a)),
                    0.008,
                    DARK,
                    "feed_handle",
                )
            )
        return parts, []
    if form == "lathe":
        bed_y = h * 0.85
        for x in (-w / 2 + 0.1, w / 2 - 0.1):
            parts.append(box_span((x - 0.08, 0, -d * 0.3), (x + 0.08, bed_y - 0.06, d * 0.3), body, "leg"))
        parts += [
            box_span((-w / 2, bed_y - 0.06, -d * 0.2), (w / 2, bed_y, d * 0.2), body, "bed"),
            box_span((-w / 2, bed_y, -d * 0.25), (-w / 2 + 0.3, h, d * 0.25), body, "headstock"),
            box_span((w / 2 - 0.15, bed_y, -d * 0.12), (w / 2, h * 0.95, d * 0.12), body, "tailstock"),
            rod(
                (-w / 2 + 0.3, bed_y + (h - bed_y) * 0.55, 0),
                (w / 2 - 0.15, bed_y + (h - bed_y) * 0.55, 0),
                0.03,
                (190, 150, 100, 255),
                "workpiece",
            ),
            box_span((-0.05, bed_y, -d * 0.2), (0.05, bed_y + 0.08, d * 0.2), DARK, "tool_rest"),
        ]
        return parts, []
    if form == "pottery_wheel":
        r = min(w, d) * 0.42
        head_y = h * 0.9
        parts += [
            box_span((-w * 0.3, 0, -d * 0.3), (w * 0.3, head_y - 0.15, d * 0.3), (235, 235, 235, 255), "body"),
            lathe(
                [(0, 0), (r, 0), (r, 0.1), (r * 0.95, 0.1), (r * 0.95, 0.01), (0, 0.01)],
                (0, head_y - 0.12, 0),
                (240, 240, 240, 255),
                "splash_pan",
                36,
            ),
            cylinder(r * 0.7, 0.03, (0, head_y - 0.08, 0), (150, 150, 155, 255), "wheel_head", 36),
            lathe(
                [
                    (0, 0),
                    (r * 0.28, 0),
                    (r * 0.32, h * 0.06),
                    (r * 0.2, (h - head_y) + 0.03),
                    (r * 0.25, h - head_y + 0.08),
                    (r * 0.2, h - head_y + 0.08),
                    (r * 0.15, 0.03),
                    (0, 0.03),
                ],
                (0, head_y - 0.05, 0),
                TERRACOTTA,
                "clay",
                24,
            ),
            box_span((w * 0.15, 0, d * 0.3), (w * 0.35, 0.05, d / 2), DARK, "pedal"),
        ]
        for sx in (-1, 1):
            for sz in (-1, 1):
                parts.append(
                    box_span(
                        (sx * w * 0.3 - 0.02, 0, sz * d * 0.3 - 0.02),
                        (sx * w * 0.3 + 0.02, 0.02, sz * d * 0.3 + 0.02),
                        DARK,
                        "foot",
                    )
                )
        return parts, []
    if form == "kiln":
        r = min(w, d) / 2
        stand_h = h * 0.2
        parts += [
            box_span((-r * 0.8, 0, -r * 0.8), (r * 0.8, stand_h, r * 0.8), DARK, "stand"),
            cylinder(r, h - stand_h - 0.08, (0, stand_h, 0), STEEL, "body", 8),
            cylinder(r * 1.0, 0.06, (0, h - 0.08, 0), (170, 170, 175, 255), "lid", 8),
            box_span((-0.05, h - 0.02, -r * 0.2), (0.05, h, r * 0.2), DARK, "lid_handle"),
            box_span((-r * 0.3, stand_h + 0.1, r * 0.88), (r * 0.3, stand_h + 0.35, r * 0.98), DARK, "control_box"),
            box_span((-r * 0.2, stand_h + 0.22, r * 0.98), (r * 0.2, stand_h + 0.3, r * 0.99), LIT, "display"),
        ]
        for k in range(3):
            y = stand_h + (h - stand_h) * (0.3 + 0.25 * k)
            parts.append(cylinder(r * 1.0, 0.015, (0, y, 0), (120, 120, 125, 255), "band", 8))
        return parts, []
    if form == "compressor":
        r = min(h * 0.35, d * 0.45)
        parts += [
            rod((-w / 2 + 0.05, r + 0.08, 0), (w / 2 - 0.1, r + 0.08, 0), r, (200, 40, 35, 255), "tank", 20),
            box_span((-w * 0.25, 2 * r + 0.05, -d * 0.3), (w * 0.15, h, d * 0.3), DARK, "motor"),
            cylinder_z(0.06, d * 0.3, d * 0.3 + 0.03, (w * 0.1, h - 0.1), CHROME, "gauge", 16),
            wheel_z(0.08, 0.05, (w / 2 - 0.12, 0.08, d / 2 - 0.03)),
            wheel_z(0.08, 0.05, (w / 2 - 0.12, 0.08, -d / 2 + 0.03)),
            box_span((-w / 2 + 0.05, 0, -0.03), (-w / 2 + 0.1, 0.08, 0.03), RUBBER, "foot"),
            rod((-w / 2 + 0.02, 2 * r + 0.05, 0), (-w / 2 + 0.02, h - 0.02, 0), 0.012, DARK, "handle"),
        ]
        return parts, []
    if form == "shop_vac":
        r = min(w, d) / 2 * 0.95
        parts += casters(w * 0.8, d * 0.8, 0.06, inset=0.03)
        parts += [
            lathe(
                [(0, 0), (r * 0.9, 0), (r, h * 0.65), (0, h * 0.65)], (0, 0.06, 0), s.color("plastic"), "canister", 24
            ),
            lathe(
                [(0, 0), (r, 0), (r * 0.9, h * 0.2), (0, h - 0.06 - h * 0.65)],
                (0, 0.06 + h * 0.65 - 0.001, 0),
                BLACK,
                "head",
                24,
            ),
            rod((r * 0.7, h * 0.5, 0), (w / 2, h * 0.35, 0), 0.03, BLACK, "hose_port"),
        ]
        return parts, []
    if form == "lawn_mower":
        deck_h = 0.25
        parts += [
            box_span((-w / 2 + 0.05, 0.06, -d * 0.1), (w / 2 - 0.05, deck_h, d / 2 - 0.05), (60, 140, 60, 255), "deck"),
            box_span((-w * 0.2, deck_h, d * 0.05), (w * 0.2, deck_h + 0.15, d * 0.35), BLACK, "engine"),
            box_span((-w * 0.3, 0.12, -d / 2 + 0.05), (w * 0.3, 0.35, -d * 0.1), BLACK, "grass_bag"),
        ]
        for sx in (-1, 1):
            for z in (-d * 0.05, d / 2 - 0.12):
                parts.append(wheel_x(0.1, 0.04, (sx * (w / 2 - 0.03), 0.1, z)))
            parts.append(
                rod(
                    (sx * w * 0.3, deck_h, -d * 0.1), (sx * w * 0.3, h - 0.03, -d / 2 + 0.02), 0.015, DARK, "handle_bar"
                )
            )
        parts.append(
            rod((-w * 0.3, h - 0.03, -d / 2 + 0.02), (w * 0.3, h - 0.03, -d / 2 + 0.02), 0.018, DARK, "handle")
        )
        return parts, []
    if form == "vacuum":
        parts += [
            box_span((-w / 2, 0, d / 2 - 0.1), (w / 2, 0.07, d / 2), s.color("plastic"), "nozzle"),
            box_span((-w * 0.3, 0.02, -d / 2), (w * 0.3, h * 0.45, d / 2 - 0.1), s.color("plastic"), "body"),
            box_span((-w * 0.22, h * 0.1, d / 2 - 0.1), (w * 0.22, h * 0.4, d / 2 - 0.09), (150, 150, 160, 255), "bin"),
            rod((0, h * 0.45, -d / 2 + 0.05), (0, h - 0.05, -d / 2 + 0.05), 0.015, DARK, "handle_tube"),
            box_span((-0.06, h - 0.05, -d / 2), (0.06, h, -d / 2 + 0.1), DARK, "grip"),
            wheel_x(0.04, 0.03, (-w / 2 + 0.02, 0.04, -d / 2 + 0.05)),
            wheel_x(0.04, 0.03, (w / 2 - 0.02, 0.04, -d / 2 + 0.05)),
        ]
        return parts, []
    if form == "loom":
        wood = s.color("wood")
        for x in (-w / 2 + 0.03, w / 2 - 0.03):
            for z in (-d / 2 + 0.03, d / 2 - 0.03):
                parts.append(box_span((x - 0.03, 0, z - 0.03), (x + 0.03, h, z + 0.03), wood, "post"))
            parts.append(box_span((x - 0.03, h - 0.06, -d / 2), (x + 0.03, h, d / 2), wood, "top_rail"))
        parts += [
            box_span((-w / 2, h * 0.75, -0.04), (w / 2, h * 0.8, 0.04), wood, "beater"),
            rod(
                (-w / 2 + 0.06, h * 0.7, -d / 2 + 0.08), (w / 2 - 0.06, h * 0.7, -d / 2 + 0.08), 0.05, wood, "warp_beam"
            ),
            rod(
                (-w / 2 + 0.06, h * 0.7, d / 2 - 0.08),
                (w / 2 - 0.06, h * 0.7, d / 2 - 0.08),
                0.05,
                s.accent("fabric"),
                "cloth_beam",
            ),
            box_span(
                (-w / 2 + 0.08, h * 0.7, -d / 2 + 0.08),
                (w / 2 - 0.08, h * 0.705, d / 2 - 0.08),
                s.accent("fabric"),
                "warp",
            ),
            box_span((-w / 2 + 0.05, 0.1, -d / 2 + 0.1), (w / 2 - 0.05, 0.13, -d / 2 + 0.4), wood, "treadles"),
        ]
        return parts, []
    # 3D printer: an open cubic frame with a bed, a gantry and a spool
    parts += [box_span((-w / 2, 0, -d / 2), (w / 2, 0.08, d / 2), BLACK, "base")]
    for x in (-w / 2 + 0.02, w / 2 - 0.02):
        parts.append(box_span((x - 0.02, 0.08, -0.02), (x + 0.02, h, 0.02), BLACK, "upright"))
    parts += [
        box_span((-w / 2, h - 0.04, -0.02), (w / 2, h, 0.02), BLACK, "top_bar"),
        box_span((-w * 0.4, 0.12, -d * 0.4), (w * 0.4, 0.14, d * 0.4), (40, 40, 45, 255), "bed"),
        box_span((-w / 2 + 0.02, h * 0.55, -0.02), (w / 2 - 0.02, h * 0.58, 0.02), CHROME, "gantry"),
        box_span((-0.04, h * 0.48, -0.04), (0.04, h * 0.6, 0.04), DARK, "print_head"),
        cylinder(0.05, 0.08, (0, 0.14, 0), BRIGHT[1], "print"),
        cylinder_z(0.1, -d / 2, -d / 2 + 0.06, (0, h - 0.15), BRIGHT[4], "spool", 20),
        box_span((w / 2 - 0.15, 0.02, d / 2 - 0.002), (w / 2 - 0.03, 0.07, d / 2), LIT, "display"),
    ]
    return parts, []


@generator("fitness", keys=("form",))
def fitness(w, h, d, s: Style):
    """Exercise equipment: rower, elliptical, cable station, power rack, weight bench, plyo box, weights, steps."""
    form = str(s.get("form", "rower"))
    frame = s.color("metal") if s.get("color") else (45, 45, 50, 255)
    pad = s.accent("fabric") if s.get("material") else BLACK
    parts: list[trimesh.Trimesh] = []
    if form == "rower":
        rail_y = 0.35
        parts += [
            box_span((-0.05, rail_y - 0.05, -d / 2 + 0.1), (0.05, rail_y, d / 2 - 0.45), CHROME, "rail"),
            box_span((-w / 2, 0, -d / 2 + 0.05), (w / 2, 0.05, -d / 2 + 0.15), frame, "rear_foot"),
            box_span((-0.04, 0.05, -d / 2 + 0.07), (0.04, rail_y - 0.05, -d / 2 + 0.13), frame, "rear_post"),
            box_span((-0.17, rail_y, -d * 0.15), (0.17, rail_y + 0.06, d * 0.05), pad, "seat"),
            cylinder_z(0.25, d / 2 - 0.45, d / 2 - 0.15, (0, 0.35), frame, "flywheel_housing", 28),
            box_span((-w / 2, 0, d / 2 - 0.3), (w / 2, 0.05, d / 2 - 0.2), frame, "front_foot"),
            tilted_box((0.3, 0.03, 0.2), (0, 0.25, d / 2 - 0.55), 40, (1, 0, 0), DARK, "footrests"),
            rod((0, 0.62, d / 2 - 0.3), (0, h - 0.04, d / 2 - 0.35), 0.015, frame, "monitor_arm"),
            box_span((-0.1, h - 0.12, d / 2 - 0.4), (0.1, h, d / 2 - 0.33), DARK, "monitor"),
            rod((-0.25, 0.45, d / 2 - 0.5), (0.25, 0.45, d / 2 - 0.5), 0.015, DARK, "handle"),
        ]
        return parts, []
    if form == "elliptical":
        parts += [
            box_span((-0.06, 0, -d / 2), (0.06, 0.1, d / 2), frame, "spine"),
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.06, -d / 2 + 0.1), frame, "rear_foot"),
            box_span((-w / 2, 0, d / 2 - 0.15), (w / 2, 0.06, d / 2 - 0.05), frame, "front_foot"),
            cylinder_z(0.22, d / 2 - 0.35, d / 2 - 0.15, (0, 0.3), frame, "drive_housing", 28),
            rod((0, 0.1, d / 2 - 0.2), (0, h * 0.8, d / 2 - 0.12), 0.035, frame, "mast"),
            box_span((-0.15, h * 0.78, d / 2 - 0.2), (0.15, h * 0.88, d / 2 - 0.05), DARK, "console"),
        ]
        for sx in (-1, 1):
            x = sx * 0.15
            parts += [
                box_span((x - 0.07, 0.25, -d * 0.35), (x + 0.07, 0.29, -d * 0.05), DARK, "pedal"),
                rod((x, 0.27, -d * 0.05), (x, 0.35, d / 2 - 0.3), 0.02, frame, "pedal_arm"),
                rod((sx * 0.22, 0.4, d / 2 - 0.15), (sx * 0.25, h - 0.02, -d * 0.1), 0.018, frame, "arm"),
            ]
        return parts, []
    if form == "cable":
        for x in (-w / 2 + 0.05, w / 2 - 0.05):
            parts += [
                box_span((x - 0.05, 0, -d / 2), (x + 0.05, 0.06, d / 2), frame, "foot"),
                box_span((x - 0.04, 0.06, -0.04), (x + 0.04, h, 0.04), frame, "upright"),
                box_span(
                    (x - 0.1 * np.sign(x) - 0.07, 0.1, -0.1),
                    (x - 0.1 * np.sign(x) + 0.07, 1.0, 0.0),
                    (150, 150, 155, 255),
                    "weight_stack",
                ),
                box_span((x - 0.06, 1.0, -0.1), (x + 0.06, 1.05, 0.0), DARK, "stack_top"),
                cylinder_z(0.05, 0.04, 0.08, (x, h - 0.1), CHROME, "pulley", 16),
                rod((x, h - 0.15, 0.08), (x - 0.05 * np.sign(x), 1.2, d / 2 - 0.05), 0.004, DARK, "cable"),
            ]
        parts += [
            box_span((-w / 2, h - 0.08, -0.04), (w / 2, h, 0.04), frame, "top_bar"),
            rod((-w * 0.25, h - 0.12, 0.02), (w * 0.25, h - 0.12, 0.02), 0.015, CHROME, "pull_up_bar"),
        ]
        return parts, []
    if form == "power_rack":
        for x in (-w / 2 + 0.04, w / 2 - 0.04):
            for z in (-d / 2 + 0.04, d / 2 - 0.04):
                parts.append(box_span((x - 0.04, 0, z - 0.04), (x + 0.04, h, z + 0.04), frame, "upright"))
            parts.append(box_span((x - 0.04, h - 0.08, -d / 2 + 0.08), (x + 0.04, h, d / 2 - 0.08), frame, "top_bar"))
            parts.append(box_span((x - 0.04, 0, -d / 2 + 0.08), (x + 0.04, 0.08, d / 2 - 0.08), frame, "base_bar"))
            parts.append(box_span((x - 0.03, 0.45, -d / 2 + 0.08), (x + 0.03, 0.5, d / 2 - 0.08), CHROME, "safety_arm"))
        parts += [
            box_span((-w / 2 + 0.08, h - 0.08, -d / 2), (w / 2 - 0.08, h, -d / 2 + 0.08), frame, "top_bar"),
            rod((-w / 2 + 0.02, 1.35, d / 2 - 0.04), (w / 2 - 0.02, 1.35, d / 2 - 0.04), 0.014, CHROME, "barbell"),
        ]
        for sx in (-1, 1):
            parts.append(wheel_x(0.22, 0.05, (sx * (w / 2 - 0.13), 1.35, d / 2 - 0.04), BLACK, "plate", 24))
        return parts, []
    if form == "weight_bench":
        bh = 0.45
        parts += [
            box_span((-0.15, bh - 0.08, -d / 2 + 0.35), (0.15, bh, d / 2 - 0.05), pad, "pad"),
            box_span((-0.05, 0.05, -d / 2 + 0.4), (0.05, bh - 0.08, -d / 2 + 0.5), frame, "post"),
            box_span((-0.05, 0.05, d / 2 - 0.15), (0.05, bh - 0.08, d / 2 - 0.05), frame, "post"),
            box_span((-0.2, 0, d / 2 - 0.12), (0.2, 0.05, d / 2 - 0.05), frame, "foot"),
            box_span((-0.05, 0, -d / 2 + 0.35), (0.05, 0.05, d / 2 - 0.12), frame, "spine"),
        ]
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.25)
            parts += [
                box_span((x - 0.03, 0, -d / 2 + 0.1), (x + 0.03, h * 0.92, -d / 2 + 0.16), frame, "upright"),
                box_span((x - 0.15, 0, -d / 2 + 0.1), (x + 0.15, 0.05, -d / 2 + 0.16), frame, "upright_foot"),
                box_span((x - 0.03, h * 0.85, -d / 2 + 0.16), (x + 0.03, h * 0.92, -d / 2 + 0.24), frame, "hook"),
            ]
        parts.append(
            rod(
                (-w / 2 + 0.02, h * 0.93, -d / 2 + 0.2),
                (w / 2 - 0.02, h * 0.93, -d / 2 + 0.2),
                0.014,
                CHROME,
                "barbell",
            )
        )
        for sx in (-1, 1):
            parts.append(
                wheel_x(
                    0.07 if h < 1.2 else 0.2, 0.04, (sx * (w / 2 - 0.1), h * 0.93, -d / 2 + 0.2), BLACK, "plate", 24
                )
            )
        return parts, []
    if form == "plyo_box":
        c = s.color("wood")
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h - 0.02, d / 2), c, "box"),
            box_span((-w / 2 + 0.005, h - 0.02, -d / 2 + 0.005), (w / 2 - 0.005, h, d / 2 - 0.005), RUBBER, "top"),
            box_span((-w * 0.2, h * 0.7, d / 2 - 0.001), (w * 0.2, h * 0.8, d / 2), DARK, "hand_hole"),
        ]
        return parts, []
    if form == "kettlebell":
        r = min(w, d) / 2
        bh = h * 0.7
        parts += [
            ellipsoid((r, bh / 2, r), (0, bh / 2, 0), s.color("metal") if s.get("color") else BLACK, "bell", 2),
            cylinder(r * 0.5, 0.01, (0, 0, 0), DARK, "base"),
        ]
        parts += tube_loop(
            [(-r * 0.55, bh * 0.85, 0), (-r * 0.5, h - 0.03, 0), (r * 0.5, h - 0.03, 0), (r * 0.55, bh * 0.85, 0)],
            0.02,
            BLACK,
            "handle",
        )
        return parts, []
    if form == "dumbbell":
        r = min(h, d) / 2
        pw = w * 0.25
        parts += [
            rod((-w / 2 + pw, r, 0), (w / 2 - pw, r, 0), r * 0.3, CHROME, "handle", 10),
            rod((-w / 2, r, 0), (-w / 2 + pw, r, 0), r, BLACK, "weight", 6),
            rod((w / 2 - pw, r, 0), (w / 2, r, 0), r, BLACK, "weight", 6),
        ]
        return parts, []
    if form == "stepper":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.1, d / 2), frame, "base"),
            box_span((-w / 2 + 0.05, 0.1, -d / 2 + 0.05), (-0.02, 0.22, d * 0.2), DARK, "step"),
            box_span((0.02, 0.1, -d / 2 + 0.05), (w / 2 - 0.05, 0.3, d * 0.2), DARK, "step"),
            rod((0, 0.1, d / 2 - 0.1), (0, h - 0.05, d / 2 - 0.15), 0.03, frame, "mast"),
            box_span((-w / 2 + 0.05, h - 0.1, d / 2 - 0.25), (w / 2 - 0.05, h, d / 2 - 0.05), DARK, "console"),
        ]
        return parts, []
    # aerobic step
    parts += [
        box_span(
            (-w / 2 + 0.03, h * 0.6, -d / 2 + 0.02), (w / 2 - 0.03, h, d / 2 - 0.02), s.color("plastic"), "platform"
        ),
        box_span((-w / 2 + 0.035, h * 0.98, -d / 2 + 0.025), (w / 2 - 0.035, h, d / 2 - 0.025), BLACK, "tread"),
        box_span((-w / 2, 0, -d / 2), (-w / 2 + 0.15, h * 0.6, d / 2), (60, 60, 65, 255), "riser"),
        box_span((w / 2 - 0.15, 0, -d / 2), (w / 2, h * 0.6, d / 2), (60, 60, 65, 255), "riser"),
    ]
    return parts, []


@generator("pole_stand", keys=("base", "head"))
def pole_stand(w, h, d, s: Style):
    """A pole on a base with a head: drip stand, microphone, music desk, ring light, fan, monitor, lamp, scale..."""
    base = str(s.get("base", "tripod"))
    head = str(s.get("head", "iv"))
    metal = s.color("metal") if s.get("color") else (CHROME if head in ("iv", "monitor", "lamp", "scale") else BLACK)
    parts: list[trimesh.Trimesh] = []
    r = min(w, d) / 2
    y0 = 0.0
    if head == "scale":  # a platform base instead of a leg base
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.08, d / 2), (230, 230, 232, 255), "platform"),
            box_span((-w / 2 + 0.03, 0.08, -d / 2 + 0.03), (w / 2 - 0.03, 0.085, d / 2 - 0.12), RUBBER, "mat"),
            box_span((-0.03, 0.08, -d / 2 + 0.02), (0.03, h - 0.25, -d / 2 + 0.07), (230, 230, 232, 255), "column"),
            box_span(
                (-w * 0.4, h - 0.25, -d / 2 + 0.02), (w * 0.4, h - 0.2, -d / 2 + 0.08), (230, 230, 232, 255), "beam"
            ),
            box_span((-w * 0.3, h - 0.28, -d / 2 + 0.08), (-w * 0.25, h - 0.17, -d / 2 + 0.1), DARK, "poise"),
            box_span((-0.015, h - 0.2, -d / 2 + 0.03), (0.015, h, -d / 2 + 0.06), CHROME, "height_rod"),
        ]
        return parts, []
    if base == "tripod":
        for k in range(3):
            a = 2 * np.pi * k / 3 + np.pi / 2
            parts.append(
                rod(
                    (0, 0.35 * min(h, 1.2) * 0.5, 0),
                    (r * 0.95 * np.cos(a), 0.0, r * 0.95 * np.sin(a)),
                    0.01,
                    metal,
                    "leg",
                )
            )
        y0 = 0.17
    elif base == "star":
        for k in range(5):
            a = 2 * np.pi * k / 5 + np.pi / 2
            tip = (r * 0.9 * np.cos(a), 0.05, r * 0.9 * np.sin(a))
            parts += [
                rod((0, 0.07, 0), tip, 0.015, metal, "star_arm"),
                cylinder(0.025, 0.05, (tip[0], 0, tip[2]), RUBBER, "caster", 10),
            ]
        y0 = 0.06
    elif base == "cross":
        parts += [
            box_span((-r, 0, -0.03), (r, 0.04, 0.03), metal, "foot"),
            box_span((-0.03, 0, -r), (0.03, 0.04, r), metal, "foot"),
        ]
        y0 = 0.04
    else:
        parts.append(frustum(r * 0.8, r * 0.7, 0.04, (0, 0, 0), metal, "base", 28))
        y0 = 0.04
    if head == "iv":
        parts.append(cylinder(0.012, h - y0 - 0.05, (0, y0, 0), metal, "pole", 10))
        for k in range(4):
            a = np.pi / 4 + k * np.pi / 2
            parts.append(rod((0, h - 0.06, 0), (0.12 * np.cos(a), h - 0.01, 0.12 * np.sin(a)), 0.005, metal, "hook"))
        parts += [
            box_span((0.06, h - 0.35, -0.03), (0.16, h - 0.12, 0.0), (215, 230, 240, 200), "drip_bag"),
            rod((0.11, h - 0.35, -0.015), (0.02, h * 0.5, 0.0), 0.003, (230, 230, 235, 255), "tube"),
            box_span((0.02, h * 0.55, -0.04), (0.12, h * 0.65, 0.04), (220, 220, 225, 255), "pump"),
        ]
        return parts, []
    if head == "mic":
        parts.append(cylinder(0.01, h * 0.75 - y0, (0, y0, 0), metal, "pole", 10))
        end = (w / 2 - 0.05, h - 0.03, d * 0.3)
        parts += [
            rod((-w * 0.2, h * 0.7, -d * 0.1), end, 0.008, metal, "boom"),
            ellipsoid((0.02, 0.02, 0.02), (-w * 0.2, h * 0.7, -d * 0.1), metal, "counterweight", 1),
            rod(end, (end[0], end[1] - 0.02, end[2] + 0.0), 0.02, DARK, "microphone"),
        ]
        return parts, []
    if head == "desk":
        parts.append(cylinder(0.01, h * 0.7 - y0, (0, y0, 0), metal, "pole", 10))
        parts += [
            tilted_box((w * 0.95, h * 0.3, 0.01), (0, h * 0.83, 0.0), -20, (1, 0, 0), metal, "desk"),
            box_span((-w * 0.47, h * 0.68, 0.02), (w * 0.47, h * 0.7, 0.08), metal, "lip"),
            tilted_box(
                (w * 0.6, h * 0.24, 0.004), (0, h * 0.84, 0.015), -20, (1, 0, 0), (245, 245, 240, 255), "sheet_music"
            ),
        ]
        return parts, []
    if head == "ring":
        rr = min(w * 0.45, h * 0.15)
        parts.append(cylinder(0.012, h - 2 * rr - y0, (0, y0, 0), metal, "pole", 10))
        n = 24
        pts = [(rr * np.cos(2 * np.pi * k / n), h - rr + rr * np.sin(2 * np.pi * k / n), 0) for k in range(n)]
        parts += tube_loop(pts, 0.02, (250, 250, 245, 255), "ring", closed=True)
        parts.append(box_span((-0.04, h - rr - 0.08, 0.01), (0.04, h - rr + 0.08, 0.02), DARK, "phone_holder"))
        return parts, []
    if head == "fan":
        fr = min(w, d, h * 0.3) / 2 * 0.95
        cy = h - fr
        parts += [
            cylinder(0.015, cy - y0 - 0.05, (0, y0, 0), metal, "pole", 10),
            box_span((-0.06, cy - 0.08, -fr * 0.6), (0.06, cy + 0.08, -fr * 0.2), metal, "motor"),
            cylinder_z(fr, -fr * 0.2, fr * 0.1, (0, cy), (210, 210, 215, 255), "cage_back", 28),
            cylinder_z(fr * 0.25, fr * 0.1, fr * 0.2, (0, cy), metal, "hub", 16),
        ]
        for k in range(3):
            a = 2 * np.pi * k / 3
            parts.append(
                tilted_box(
                    (fr * 0.75, fr * 0.35, 0.01),
                    (fr * 0.45 * np.cos(a), cy + fr * 0.45 * np.sin(a), fr * 0.13),
                    np.degrees(a),
                    (0, 0, 1),
                    (120, 170, 220, 255),
                    "blade",
                )
            )
        return parts, []
    if head == "monitor":
        parts += [
            cylinder(0.015, h - 0.35 - y0, (0, y0, 0), metal, "pole", 10),
            box_span((-w * 0.35, h - 0.35, -0.08), (w * 0.35, h, 0.06), (225, 225, 228, 255), "monitor"),
        ]
        parts += screen(-w * 0.3, w * 0.3, h - 0.32, h - 0.05, 0.06, SCREEN)
        for k, col in enumerate(((80, 220, 90, 255), (240, 200, 40, 255), (80, 180, 240, 255))):
            parts.append(
                box_span((-w * 0.25, h - 0.28 + 0.07 * k, 0.066), (w * 0.1, h - 0.27 + 0.07 * k, 0.068), col, "trace")
            )
        parts.append(box_span((-0.05, h * 0.45, -0.05), (0.05, h * 0.55, 0.05), DARK, "basket"))
        return parts, []
    if head == "lamp":
        parts.append(cylinder(0.012, h * 0.6 - y0, (0, y0, 0), metal, "pole", 10))
        parts += tube_loop([(0, h * 0.6, 0), (0, h * 0.85, -d * 0.1), (0, h - 0.08, d * 0.2)], 0.01, metal, "gooseneck")
        parts.append(frustum(0.04, 0.08, 0.08, (0, h - 0.08, d * 0.25), (235, 235, 235, 255), "lamp_head", 20))
        return parts, []
    if head == "telescope":
        y_mid = (h * 0.55 + h - 0.06) / 2
        parts.append(cylinder(0.02, y_mid - 0.04 - y0, (0, y0, 0), metal, "mount", 10))
        tube = rod((0, h * 0.55, -d * 0.45), (0, h - 0.06, d * 0.45), 0.06, (235, 235, 238, 255), "tube", 20)
        parts += [
            tube,
            rod((0, h * 0.6, -d * 0.35), (0, h * 0.6 + 0.08, -d * 0.38), 0.015, DARK, "eyepiece"),
            cylinder(0.045, 0.05, (0, y_mid - 0.05, 0), DARK, "head", 12),
        ]
        return parts, []
    if head == "camera":
        parts.append(cylinder(0.012, h - 0.15 - y0, (0, y0, 0), metal, "column", 10))
        parts += [
            box_span((-0.07, h - 0.15, -0.05), (0.07, h - 0.05, 0.04), BLACK, "camera"),
            cylinder_z(0.035, 0.04, 0.12, (0, h - 0.1), DARK, "lens", 16),
            box_span((-0.03, h - 0.05, -0.03), (0.03, h, 0.02), BLACK, "flash"),
        ]
        return parts, []
    if head == "sign":
        parts += [
            cylinder(0.015, h * 0.6 - y0, (0, y0, 0), metal, "pole", 10),
            box_span((-w / 2 + 0.02, h * 0.6, -0.01), (w / 2 - 0.02, h, 0.01), (250, 250, 245, 255), "sign"),
        ]
        return parts, []
    if head == "sanitizer":
        parts += [
            cylinder(0.02, h - 0.3 - y0, (0, y0, 0), metal, "pole", 10),
            box_span((-0.08, h - 0.3, -0.05), (0.08, h, 0.07), (240, 240, 240, 255), "dispenser"),
            box_span((-0.05, h - 0.25, 0.07), (0.05, h - 0.22, 0.09), DARK, "nozzle"),
            box_span((-0.1, h * 0.5, -0.05), (0.1, h * 0.5 + 0.02, 0.08), DARK, "drip_tray"),
        ]
        return parts, []
    # speaker on a stand
    parts += [
        cylinder(0.018, h - 0.5 - y0, (0, y0, 0), metal, "pole", 10),
        box_span((-w * 0.35, h - 0.5, -d * 0.3), (w * 0.35, h, d * 0.3), BLACK, "speaker"),
    ]
    parts += grille(-w * 0.3, w * 0.3, h - 0.45, h - 0.05, d * 0.3, d * 0.3 + 0.003, 8, (60, 60, 65, 255))
    return parts, []

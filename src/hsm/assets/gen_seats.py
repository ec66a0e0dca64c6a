"""Shape families of seats: ``seat`` (one chair), ``row_seating`` (linked seats, pews, booths, bleachers),
``treatment_chair`` (dentist, pedicure and massage chairs) and ``mobility`` (wheelchair, walker).

``seat`` parameters: ``base`` (``legs``, ``sled``, ``swivel``, ``pedestal``, ``rockers``, ``folding``, ``tall``,
``x``), ``back`` (``none``, ``slats``, ``panel``, ``upholstered``, ``shell``, ``spindles``, ``high``, ``canvas``),
``arms`` (``none``, ``wood``, ``padded``, ``tablet``), ``seat_h`` (metres), ``upholstered``, ``footrest``
(``none``, ``bar``, ``plate``), ``headrest``, ``tray`` (a high chair's tray) and ``hood`` (a salon hood
dryer on a post behind the seat).

``row_seating``: ``form`` (``beam``, ``pew``, ``booth``, ``theater``, ``bleachers``), ``seats``, ``tiers``.
``treatment_chair``: ``form`` (``dentist``, ``pedicure``, ``massage``, ``shampoo`` a salon backwash).
``mobility``: ``form`` (``wheelchair``, ``walker``, ``bicycle``).
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, METAL, Style, generator
from .parts import box_span, cylinder, frustum, lathe, rod
from .shapes import BLACK, CHROME, RUBBER, tilted_box, tube_loop, wheel_x

__all__ = ["seat", "row_seating", "treatment_chair", "mobility"]


def _swivel_base(r: float, top: float, color=DARK) -> list[trimesh.Trimesh]:
    parts = []
    for k in range(5):
        a = 2 * np.pi * k / 5 + np.pi / 2
        tip = (0.92 * r * np.cos(a), 0.06, 0.92 * r * np.sin(a))
        parts += [
            rod((0, 0.07, 0), tip, 0.018, color, "star_arm", 8),
            cylinder(0.025, 0.05, (tip[0], 0, tip[2]), color, "caster", 10),
        ]
    parts += [
        cylinder(0.05, 0.04, (0, 0.05, 0), color, "hub", 16),
        cylinder(0.028, top - 0.09, (0, 0.09, 0), METAL, "column", 12),
    ]
    return parts


def _pedestal_base(r: float, top: float, color=CHROME) -> list[trimesh.Trimesh]:
    return [
        frustum(r, r * 0.85, 0.04, (0, 0, 0), color, "base", 32),
        cylinder(r * 0.22, top * 0.55, (0, 0.04, 0), color, "pump", 20),
        cylinder(r * 0.13, top * 0.45 - 0.04, (0, 0.04 + top * 0.55, 0), color, "column", 16),
        box_span((r * 0.5, 0.04, -0.02), (r * 0.95, 0.07, 0.02), DARK, "pedal"),
    ]


@generator("seat", keys=("base", "back", "arms", "seat_h", "upholstered", "footrest", "headrest", "tray", "hood"))
def seat(w, h, d, s: Style):
    """A chair from parts: base (legs, sled, swivel, pedestal, rockers, folding, tall), seat, back, arms, extras."""
    base = str(s.get("base", "legs"))
    back = str(s.get("back", "panel"))
    arms = str(s.get("arms", "none"))
    hood = s.flag("hood", False)
    uph = s.flag("upholstered", back in ("upholstered", "high"))
    frame = s.color("metal" if base in ("sled", "swivel", "pedestal", "folding", "x") else "wood")
    fabric = s.accent("fabric") if not s.get("color") else s.color("fabric")
    if back == "shell":
        fabric = s.color("plastic")
    seat_h = float(s.get("seat_h", min(0.46, h * 0.5)))
    seat_h = min(seat_h, h * 0.85)
    seat_t = 0.07 if uph else 0.03
    dz = d
    if hood:
        dz = d * 0.62  # the seat sits in front, the dryer post behind
    zb = d / 2 - dz  # rear edge of the chair
    foot = str(s.get("footrest", "none"))
    zfront = d / 2 - (0.12 if foot == "plate" else 0.0)
    arm_w = 0.06 if arms in ("wood", "padded") else 0.0
    tablet = arms == "tablet"
    x0, x1 = -w / 2 + arm_w, w / 2 - arm_w - (0.0 if not tablet else 0.0)
    back_t = 0.06 if uph else 0.025
    parts: list[trimesh.Trimesh] = []
    sy0 = seat_h - seat_t
    seat_col = fabric if uph or back == "shell" else frame
    parts.append(box_span((x0, sy0, zb + back_t * 0.5), (x1, seat_h, zfront), seat_col, "seat"))
    cz = (zb + zfront) / 2
    sd = zfront - zb
    sw = x1 - x0
    # --- base
    if base == "swivel":
        parts += _swivel_base(min(sw, sd) / 2 + 0.04, sy0)
    elif base == "pedestal":
        for p in _pedestal_base(min(sw, sd) * 0.45, sy0):
            p.apply_translation([0, 0, cz])
            parts.append(p)
    elif base == "sled":
        for sx in (-1, 1):
            x = sx * (sw / 2 - 0.03)
            parts += tube_loop(
                [(x, sy0, zfront - 0.04), (x, 0.015, zfront - 0.02), (x, 0.015, zb + 0.05), (x, sy0, zb + 0.07)],
                0.012,
                frame,
                "sled",
            )
    elif base in ("rockers", "legs", "tall"):
        inset = 0.03
        lx = sw / 2 - inset
        foot_y = 0.05 if base == "rockers" else 0.0
        splay = 0.05 if base == "tall" else 0.0
        for sx in (-1, 1):
            for sz in (zb + 0.06, zfront - 0.04):
                top_pt = (sx * lx, sy0, sz)
                bot_pt = (sx * (lx + splay), foot_y, sz + (splay if sz > cz else -splay))
                bot_pt = (
                    min(max(bot_pt[0], -w / 2 + 0.02), w / 2 - 0.02),
                    bot_pt[1],
                    min(max(bot_pt[2], -d / 2 + 0.02), d / 2 - 0.02),
                )
                parts.append(rod(bot_pt, top_pt, 0.018, frame, "leg", 8))
        if base == "rockers":
            for sx in (-1, 1):
                pts = []
                for k in range(9):
                    a = -0.6 + 1.2 * k / 8
                    z = cz + (d / 2 - 0.03) * np.sin(a) / np.sin(0.6)
                    y = 0.02 + (d * 0.35) * (1 - np.cos(a)) * 0.35
                    pts.append((sx * lx, y, z))
                parts += tube_loop(pts, 0.02, frame, "rocker")
        if base == "tall":
            parts.append(
                box_span(
                    (-lx - splay * 0.6, seat_h * 0.35, zfront - 0.02),
                    (lx + splay * 0.6, seat_h * 0.35 + 0.02, zfront + 0.02),
                    frame,
                    "footrest",
                )
            )
    elif base in ("folding", "x"):
        for sx in (-1, 1):
            x = sx * (sw / 2 - 0.02)
            parts += [
                rod((x, 0, zfront - 0.02), (x, sy0, zb + 0.08), 0.012, frame, "leg", 8),
                rod((x, 0, zb + 0.06), (x, sy0, zfront - 0.04), 0.012, frame, "leg", 8),
            ]
    # --- back
    back_top = h if not hood else min(h, seat_h + 0.55)
    if s.flag("headrest", False) or back == "high":
        back_top = h if not hood else back_top
    if back != "none":
        if back in ("panel", "upholstered", "high", "shell", "canvas"):
            col = fabric if back != "panel" else frame
            if back == "shell":
                parts.append(
                    tilted_box(
                        (sw * 0.96, back_top - seat_h, 0.025),
                        (0, (seat_h + back_top) / 2, zb + 0.03),
                        -8,
                        (1, 0, 0),
                        col,
                        "back",
                    )
                )
            elif back == "canvas":
                for sx in (-1, 1):
                    parts.append(
                        rod(
                            (sx * (sw / 2 - 0.02), sy0, zb + 0.02),
                            (sx * (sw / 2 - 0.02), back_top, zb + 0.02),
                            0.013,
                            frame,
                            "back_post",
                            8,
                        )
                    )
                parts.append(
                    box_span(
                        (-sw / 2 + 0.02, seat_h + (back_top - seat_h) * 0.45, zb + 0.01),
                        (sw / 2 - 0.02, back_top - 0.03, zb + 0.03),
                        fabric,
                        "back",
                    )
                )
            else:
                bw = sw * (0.9 if back != "high" else 0.8)
                parts.append(box_span((-bw / 2, sy0 + 0.02, zb), (bw / 2, back_top, zb + back_t), col, "back"))
                if back == "high" and s.flag("headrest", False):
                    parts.append(
                        box_span(
                            (-bw * 0.32, back_top - 0.2, zb + back_t),
                            (bw * 0.32, back_top - 0.05, zb + back_t + 0.05),
                            BLACK,
                            "headrest",
                        )
                    )
            if base not in ("swivel", "pedestal") and back == "panel":
                for sx in (-1, 1):
                    parts.append(
                        box_span(
                            (sx * sw / 2 - (0.03 if sx > 0 else 0), sy0, zb),
                            (sx * sw / 2 + (0.03 if sx < 0 else 0), back_top, zb + 0.03),
                            frame,
                            "back_post",
                        )
                    )
        else:  # slats, spindles
            for sx in (-1, 1):
                parts.append(
                    box_span(
                        (sx * sw / 2 - (0.035 if sx > 0 else 0), sy0, zb),
                        (sx * sw / 2 + (0.035 if sx < 0 else 0), back_top, zb + 0.035),
                        frame,
                        "back_post",
                    )
                )
            parts.append(
                box_span(
                    (-sw / 2 + 0.035, back_top - 0.08, zb + 0.005),
                    (sw / 2 - 0.035, back_top, zb + 0.03),
                    frame,
                    "top_rail",
                )
            )
            n = 3 if back == "slats" else 6
            for k in range(n):
                x = -sw / 2 + 0.035 + (sw - 0.07) * (k + 0.5) / n
                if back == "slats":
                    parts.append(
                        box_span(
                            (x - 0.02, seat_h + 0.03, zb + 0.008),
                            (x + 0.02, back_top - 0.08, zb + 0.027),
                            frame,
                            "slat",
                        )
                    )
                else:
                    parts.append(
                        rod((x, seat_h, zb + 0.018), (x, back_top - 0.08, zb + 0.018), 0.008, frame, "spindle", 6)
                    )
    if s.flag("headrest", False) and back != "high":
        parts += [
            rod((0, back_top - 0.02, zb + back_t / 2), (0, h - 0.1, zb + back_t / 2), 0.01, CHROME, "headrest_post"),
            box_span((-0.13, h - 0.12, zb), (0.13, h, zb + 0.08), fabric, "headrest"),
        ]
    # --- arms
    if arms in ("wood", "padded"):
        ay = seat_h + min(0.22, (h - seat_h) * 0.45)
        for sx in (-1, 1):
            x_a, x_b = (w / 2 - arm_w, w / 2) if sx > 0 else (-w / 2, -w / 2 + arm_w)
            col = fabric if arms == "padded" else frame
            parts += [
                box_span((x_a, ay - 0.04, zb + 0.02), (x_b, ay, zfront - 0.02), col, "armrest"),
                box_span(
                    ((x_a + x_b) / 2 - 0.015, sy0, zfront - 0.08),
                    ((x_a + x_b) / 2 + 0.015, ay - 0.04, zfront - 0.05),
                    CHROME if base in ("pedestal", "swivel") else frame,
                    "arm_post",
                ),
            ]
            if arms == "padded" and base not in ("swivel",):
                parts.append(box_span((x_a, sy0 - 0.05, zb + 0.02), (x_b, ay - 0.04, zb + 0.12), col, "arm_side"))
    elif tablet:
        ay = seat_h + 0.22
        parts += [
            rod((w / 2 - 0.03, sy0, zb + 0.05), (w / 2 - 0.03, ay - 0.015, zb + 0.05), 0.012, frame, "arm_post"),
            box_span((w / 2 - 0.05, ay - 0.03, zb + 0.04), (w / 2 - 0.01, ay - 0.015, zfront - 0.08), frame, "arm"),
            box_span((0.0, ay - 0.015, cz - 0.05), (w / 2, ay, zfront), (200, 170, 120, 255), "tablet"),
        ]
    # --- extras
    if foot == "plate":
        parts += [
            box_span((-sw * 0.35, 0.12, d / 2 - 0.14), (sw * 0.35, 0.14, d / 2), CHROME, "footrest"),
            rod((0, sy0, zfront - 0.03), (0, 0.14, d / 2 - 0.08), 0.015, CHROME, "footrest_arm", 8),
        ]
    elif foot == "bar":
        parts += [
            rod(
                (-sw * 0.35, seat_h * 0.4, d / 2 - 0.03),
                (sw * 0.35, seat_h * 0.4, d / 2 - 0.03),
                0.014,
                CHROME,
                "footrest",
                8,
            ),
            rod((-sw * 0.3, sy0, zfront - 0.05), (-sw * 0.3, seat_h * 0.4, d / 2 - 0.03), 0.012, CHROME, "strut"),
            rod((sw * 0.3, sy0, zfront - 0.05), (sw * 0.3, seat_h * 0.4, d / 2 - 0.03), 0.012, CHROME, "strut"),
        ]
    if s.flag("tray", False):
        ty = seat_h + 0.2
        parts.append(
            box_span((-w / 2 + 0.02, ty, zfront - 0.1), (w / 2 - 0.02, ty + 0.03, d / 2), s.accent("plastic"), "tray")
        )
        for sx in (-1, 1):
            parts.append(
                box_span(
                    (sx * (w / 2 - 0.05) - 0.015, seat_h, zfront - 0.1),
                    (sx * (w / 2 - 0.05) + 0.015, ty, zfront - 0.07),
                    frame,
                    "tray_arm",
                )
            )
    if hood:
        pz = -d / 2 + 0.05
        r = min(w * 0.36, 0.22)
        parts += [
            frustum(0.2, 0.17, 0.03, (0, 0, pz + 0.15), DARK, "hood_base", 20),
            rod((0, 0.03, pz + 0.15), (0, h - 0.1, pz), 0.02, CHROME, "hood_post", 10),
            rod((0, h - 0.1, pz), (0, h - 0.12, zb + 0.12), 0.02, CHROME, "hood_arm", 10),
            lathe(
                [(0, 0), (r, 0), (r * 0.97, r * 0.6), (r * 0.7, r * 1.05), (0, r * 1.15)],
                (0, h - r * 1.15, zb + 0.12 + r * 0.55),
                (235, 235, 240, 255),
                "hood",
                28,
            ),
        ]
    return parts, []


@generator("row_seating", keys=("form", "seats", "tiers"))
def row_seating(w, h, d, s: Style):
    """Seats in a row: beam seating, a pew, a restaurant booth, theatre seats or tiers of bleachers."""
    form = str(s.get("form", "beam"))
    fabric = s.color("fabric")
    wood = s.accent("wood")
    parts: list[trimesh.Trimesh] = []
    if form == "bleachers":
        tiers = s.int("tiers", max(2, round(h / 0.4)), 1, 12)
        th = h / tiers
        td = d / tiers
        for k in range(tiers):
            z1 = d / 2 - k * td
            y = (k + 1) * th
            parts += [
                box_span((-w / 2, y - 0.04, z1 - td), (w / 2, y, z1 - td * 0.25), wood, "seat_board"),
                box_span(
                    (-w / 2, y - th * 0.55, z1 - td * 0.25 - 0.02), (w / 2, y - th * 0.45, z1), wood, "foot_board"
                ),
                box_span((-w / 2, 0, z1 - 0.05), (-w / 2 + 0.05, y, z1), METAL, "stringer"),
                box_span((w / 2 - 0.05, 0, z1 - 0.05), (w / 2, y, z1), METAL, "stringer"),
            ]
        return parts, []
    n = s.int("seats", max(1, round(w / (0.55 if form != "booth" else 0.6))), 1, 12)
    if form in ("pew", "booth"):
        seat_h = 0.45
        base_col = wood if form == "pew" else fabric
        parts += [
            box_span(
                (-w / 2 + 0.04, seat_h - 0.05, -d / 2 + 0.05),
                (w / 2 - 0.04, seat_h, d / 2 - 0.02),
                fabric if form == "booth" else wood,
                "seat",
            )
        ]
        if form == "pew":
            parts += [
                box_span((-w / 2, 0, -d / 2), (-w / 2 + 0.04, h * 0.85, d / 2), wood, "end_panel"),
                box_span((w / 2 - 0.04, 0, -d / 2), (w / 2, h * 0.85, d / 2), wood, "end_panel"),
                tilted_box(
                    (w - 0.08, h - seat_h, 0.03), (0, (seat_h + h) / 2, -d / 2 + 0.06), -8, (1, 0, 0), wood, "back"
                ),
                box_span((-w / 2 + 0.04, h * 0.6, -d / 2), (w / 2 - 0.04, h * 0.64, -d / 2 + 0.05), wood, "book_rest"),
                box_span((-w / 2 + 0.04, 0.05, -d / 2 + 0.1), (w / 2 - 0.04, 0.1, d / 2 - 0.1), wood, "stretcher"),
            ]
        else:
            parts += [
                box_span((-w / 2, 0, -d / 2 + 0.05), (w / 2, seat_h - 0.05, d / 2 - 0.05), DARK, "base"),
                box_span((-w / 2, seat_h - 0.1, -d / 2), (w / 2, h, -d / 2 + 0.14), base_col, "back"),
            ]
            for k in range(n):
                x0 = -w / 2 + 0.02 + (w - 0.04) * k / n
                x1 = -w / 2 + 0.02 + (w - 0.04) * (k + 1) / n
                parts.append(
                    box_span(
                        (x0 + 0.01, seat_h, -d / 2 + 0.14), (x1 - 0.01, h - 0.08, -d / 2 + 0.2), fabric, "back_cushion"
                    )
                )
        return parts, []
    if form == "theater":
        seat_h = 0.45
        cw = w / n
        for k in range(n + 1):
            x = -w / 2 + k * cw
            x = min(max(x, -w / 2 + 0.04), w / 2 - 0.04)
            parts += [
                box_span((x - 0.04, 0, -d / 2 + 0.05), (x + 0.04, 0.65, d / 2 - 0.05), DARK, "standard"),
                box_span((x - 0.04, 0.62, -d / 2 + 0.05), (x + 0.04, 0.67, d / 2), (90, 60, 40, 255), "armrest"),
            ]
        for k in range(n):
            xa, xb = -w / 2 + k * cw + 0.04, -w / 2 + (k + 1) * cw - 0.04
            parts += [
                box_span((xa, seat_h - 0.08, -d / 2 + 0.15), (xb, seat_h, d / 2 - 0.05), fabric, "seat"),
                tilted_box(
                    (xb - xa, h - seat_h + 0.05, 0.1),
                    ((xa + xb) / 2, (h + seat_h) / 2 - 0.03, -d / 2 + 0.1),
                    -10,
                    (1, 0, 0),
                    fabric,
                    "back",
                ),
            ]
        return parts, []
    # beam seating
    seat_h = 0.45
    parts.append(box_span((-w / 2 + 0.05, 0.33, -0.03), (w / 2 - 0.05, 0.38, 0.03), DARK, "beam"))
    for x in (-w / 2 + 0.12, w / 2 - 0.12):
        parts += [
            box_span((x - 0.03, 0, -0.03), (x + 0.03, 0.33, 0.03), DARK, "leg"),
            box_span((x - 0.03, 0, -d / 2 + 0.05), (x + 0.03, 0.03, d / 2 - 0.05), DARK, "foot"),
        ]
    cw = w / n
    for k in range(n):
        xa, xb = -w / 2 + k * cw + 0.02, -w / 2 + (k + 1) * cw - 0.02
        parts += [
            box_span((xa, 0.38, -d / 2 + 0.08), (xb, seat_h, d / 2 - 0.02), fabric, "seat"),
            tilted_box(
                (xb - xa, h - seat_h - 0.02, 0.04),
                ((xa + xb) / 2, (h + seat_h) / 2, -d / 2 + 0.06),
                -10,
                (1, 0, 0),
                fabric,
                "back",
            ),
        ]
        if k < n - 1:
            x = xb + 0.02
            parts.append(
                box_span((x - 0.02, seat_h, -d / 2 + 0.15), (x + 0.02, seat_h + 0.2, d / 2 - 0.1), DARK, "armrest")
            )
    return parts, []


@generator("treatment_chair", keys=("form",))
def treatment_chair(w, h, d, s: Style):
    """Reclining treatment chairs: a dentist's chair with its lamp and tray, a pedicure throne, a massage chair."""
    form = str(s.get("form", "dentist"))
    pad = s.color("fabric")
    parts: list[trimesh.Trimesh] = []
    if form == "dentist":
        base_z = -d * 0.1
        parts += [
            box_span((-0.25, 0, base_z - 0.35), (0.25, 0.06, base_z + 0.35), (230, 230, 232, 255), "base"),
            box_span((-0.12, 0.06, base_z - 0.15), (0.12, 0.45, base_z + 0.15), (230, 230, 232, 255), "lift"),
            box_span((-0.27, 0.45, base_z - 0.35), (0.27, 0.55, base_z + 0.3), pad, "seat"),
            tilted_box((0.5, 0.08, 0.8), (0, 0.8, base_z - 0.65), 55, (1, 0, 0), pad, "backrest"),
            tilted_box((0.5, 0.08, 0.55), (0, 0.42, base_z + 0.55), 25, (1, 0, 0), pad, "legrest"),
            box_span((-0.1, 1.1, -d / 2), (0.1, 1.2, -d / 2 + 0.12), pad, "headrest"),
        ]
        lamp_x = w / 2 - 0.1
        parts += [
            rod((-w / 2 + 0.1, 0.05, base_z), (-w / 2 + 0.1, h - 0.1, base_z), 0.025, (230, 230, 232, 255), "post"),
            rod(
                (-w / 2 + 0.1, h - 0.1, base_z),
                (lamp_x * 0.2, h - 0.05, base_z + 0.1),
                0.02,
                (230, 230, 232, 255),
                "lamp_arm",
            ),
            box_span(
                (lamp_x * 0.2 - 0.15, h - 0.12, base_z),
                (lamp_x * 0.2 + 0.15, h, base_z + 0.14),
                (230, 230, 232, 255),
                "lamp",
            ),
            box_span(
                (lamp_x * 0.2 - 0.12, h - 0.125, base_z + 0.02),
                (lamp_x * 0.2 + 0.12, h - 0.118, base_z + 0.12),
                (255, 245, 200, 255),
                "lamp_lens",
            ),
            rod(
                (w / 2 - 0.05, 0.55, base_z - 0.1),
                (w / 2 - 0.05, 0.85, base_z + 0.1),
                0.02,
                (230, 230, 232, 255),
                "tray_arm",
            ),
            box_span(
                (w / 2 - 0.3, 0.85, base_z + 0.05),
                (w / 2, 0.88, base_z + 0.35),
                (230, 230, 232, 255),
                "instrument_tray",
            ),
            cylinder(0.12, 0.1, (-w / 2 + 0.16, 0.75, base_z + 0.25), (230, 230, 232, 255), "cuspidor_base"),
            lathe(
                [(0, 0), (0.1, 0), (0.12, 0.05), (0.11, 0.05), (0.09, 0.01), (0, 0.01)],
                (-w / 2 + 0.16, 0.85, base_z + 0.25),
                (200, 225, 235, 255),
                "cuspidor",
                20,
            ),
        ]
        return parts, []
    if form == "shampoo":
        # a reclining chair facing +Z with a basin on a column behind the head (-Z)
        seat_y = 0.45
        parts += [
            box_span((-w / 2 + 0.05, 0, -d * 0.05), (w / 2 - 0.05, 0.08, d / 2 - 0.1), DARK, "base"),
            box_span((-w / 2 + 0.05, 0.08, 0.0), (w / 2 - 0.05, seat_y, d / 2 - 0.15), DARK, "seat_base"),
            box_span((-w / 2 + 0.05, seat_y, -d * 0.05), (w / 2 - 0.05, seat_y + 0.1, d / 2 - 0.1), pad, "seat"),
            tilted_box((w - 0.1, 0.1, d * 0.35), (0, seat_y + 0.25, -d * 0.18), 40, (1, 0, 0), pad, "backrest"),
            box_span((-w / 2, seat_y, -d * 0.05), (-w / 2 + 0.05, seat_y + 0.25, d / 2 - 0.1), pad, "arm"),
            box_span((w / 2 - 0.05, seat_y, -d * 0.05), (w / 2, seat_y + 0.25, d / 2 - 0.1), pad, "arm"),
            box_span((-0.15, 0, -d / 2), (0.15, h - 0.2, -d / 2 + 0.25), DARK, "column"),
            lathe(
                [(0, 0), (0.18, 0), (0.24, 0.16), (0.22, 0.16), (0.16, 0.02), (0, 0.02)],
                (0, h - 0.2, -d / 2 + 0.22),
                (245, 245, 245, 255),
                "basin",
                28,
            ),
            rod((0.12, h - 0.04, -d / 2 + 0.05), (0.05, h - 0.04, -d / 2 + 0.2), 0.01, CHROME, "tap"),
        ]
        return parts, []
    if form == "pedicure":
        base_h = min(0.45, h * 0.35)
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, base_h, d * 0.1), (95, 65, 45, 255), "base"),
            box_span((-w / 2 + 0.08, base_h, -d / 2 + 0.15), (w / 2 - 0.08, base_h + 0.12, d * 0.1), pad, "seat"),
            box_span((-w / 2 + 0.08, base_h, -d / 2), (w / 2 - 0.08, h, -d / 2 + 0.15), pad, "back"),
            box_span((-w / 2, base_h, -d / 2), (-w / 2 + 0.08, base_h + 0.3, d * 0.1), pad, "arm"),
            box_span((w / 2 - 0.08, base_h, -d / 2), (w / 2, base_h + 0.3, d * 0.1), pad, "arm"),
            box_span((-w * 0.35, 0, d * 0.15), (w * 0.35, 0.22, d / 2), (95, 65, 45, 255), "basin_stand"),
            lathe(
                [(0, 0), (w * 0.3, 0), (w * 0.33, 0.12), (w * 0.31, 0.12), (w * 0.28, 0.01), (0, 0.01)],
                (0, 0.22, d * 0.32),
                (240, 240, 240, 255),
                "foot_basin",
                28,
            ),
        ]
        return parts, []
    # massage chair: a bulky recliner with a leg rest
    parts += [
        box_span((-w / 2, 0, -d / 2), (w / 2, 0.15, d * 0.25), DARK, "base"),
        box_span((-w / 2 + 0.1, 0.15, -d / 2 + 0.25), (w / 2 - 0.1, 0.5, d * 0.2), pad, "seat"),
        tilted_box((w - 0.25, h * 0.75, 0.25), (0, h * 0.55, -d / 2 + 0.22), 18, (1, 0, 0), pad, "back"),
        tilted_box((w - 0.35, 0.45, 0.12), (0, 0.3, d / 2 - 0.12), -25, (1, 0, 0), pad, "legrest"),
        box_span((-w / 2, 0.15, -d / 2 + 0.1), (-w / 2 + 0.15, 0.7, d * 0.22), BLACK, "arm"),
        box_span((w / 2 - 0.15, 0.15, -d / 2 + 0.1), (w / 2, 0.7, d * 0.22), BLACK, "arm"),
    ]
    return parts, []


@generator("mobility", keys=("form",))
def mobility(w, h, d, s: Style):
    """A wheelchair (two large wheels, casters, sling seat, push handles) or a rollator walker."""
    form = str(s.get("form", "wheelchair"))
    frame = s.color("metal") if s.get("color") else CHROME
    sling = s.accent("fabric") if s.get("material") else BLACK
    parts: list[trimesh.Trimesh] = []
    if form == "bicycle":
        r = min(0.34, h * 0.36, d * 0.2)
        zf, zr = d / 2 - r, -d / 2 + r
        yb = r
        seat = (0.0, h - 0.08, zr + d * 0.2)
        bb = (0.0, r * 0.9, (zf + zr) / 2 - d * 0.05)
        head = (0.0, h * 0.85, zf - d * 0.12)
        col = s.color("metal") if s.get("color") else (40, 110, 180, 255)
        parts += [
            wheel_x(r, 0.03, (0, yb, zf), RUBBER, "front_wheel", 28),
            wheel_x(r * 0.85, 0.034, (0, yb, zf), (190, 190, 195, 255), "front_rim", 28),
            wheel_x(r, 0.03, (0, yb, zr), RUBBER, "rear_wheel", 28),
            wheel_x(r * 0.85, 0.034, (0, yb, zr), (190, 190, 195, 255), "rear_rim", 28),
            rod(bb, (0, seat[1] - 0.1, seat[2]), 0.018, col, "seat_tube"),
            rod(bb, head, 0.02, col, "down_tube"),
            rod((0, seat[1] - 0.12, seat[2]), head, 0.018, col, "top_tube"),
            rod(bb, (0.0, yb, zr), 0.012, col, "chain_stay"),
            rod((0, seat[1] - 0.12, seat[2]), (0.0, yb, zr), 0.012, col, "seat_stay"),
            rod(head, (0.0, yb, zf), 0.015, col, "fork"),
            rod(head, (0.0, h - 0.03, head[2] - 0.02), 0.014, CHROME, "stem"),
            rod(
                (-w / 2 + 0.02, h - 0.03, head[2] - 0.04),
                (w / 2 - 0.02, h - 0.03, head[2] - 0.04),
                0.013,
                BLACK,
                "handlebar",
            ),
            box_span((-0.07, seat[1] - 0.02, seat[2] - 0.1), (0.07, seat[1] + 0.06, seat[2] + 0.12), BLACK, "saddle"),
            wheel_x(0.09, 0.02, bb, (60, 60, 65, 255), "chainring", 20),
        ]
        return parts, []
    if form == "walker":
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.04)
            parts += [
                rod((x, 0.08, d / 2 - 0.08), (x, h - 0.1, -d / 2 + 0.15), 0.013, frame, "frame"),
                rod((x, 0.08, -d / 2 + 0.08), (x, h * 0.55, -d / 2 + 0.1), 0.013, frame, "frame"),
                rod((x, h - 0.1, -d / 2 + 0.15), (x, h - 0.04, -d / 2 + 0.02), 0.013, frame, "handle_post"),
                rod((x, h - 0.04, -d / 2 + 0.02), (x, h - 0.04, -d / 2 + 0.15), 0.02, BLACK, "grip"),
                wheel_x(0.08, 0.04, (x, 0.08, d / 2 - 0.08), RUBBER),
                wheel_x(0.08, 0.04, (x, 0.08, -d / 2 + 0.08), RUBBER),
            ]
        parts += [
            box_span((-w / 2 + 0.05, h * 0.55, -d / 2 + 0.1), (w / 2 - 0.05, h * 0.58, d * 0.1), BLACK, "seat"),
            box_span((-w / 2 + 0.1, h * 0.3, d * 0.0), (w / 2 - 0.1, h * 0.45, d * 0.25), (60, 60, 70, 255), "basket"),
        ]
        return parts, []
    r_big = min(0.3, h * 0.33)
    zw = -d / 2 + r_big + 0.02
    seat_h = 0.5
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.02)
        xi = sx * (w / 2 - 0.08)
        parts += [
            wheel_x(r_big, 0.03, (x, r_big, zw), RUBBER, "wheel", 28),
            wheel_x(r_big * 0.78, 0.034, (x, r_big, zw), (170, 170, 175, 255), "rim", 28),
            wheel_x(0.07, 0.03, (xi, 0.07, d / 2 - 0.12), RUBBER, "caster"),
            rod((xi, 0.14, d / 2 - 0.12), (xi, seat_h, d / 2 - 0.15), 0.012, frame, "front_post"),
            rod((xi, r_big, zw), (xi, seat_h, zw + 0.05), 0.012, frame, "axle_post"),
            rod((xi, seat_h, zw - 0.05), (xi, h - 0.02, -d / 2 + 0.02), 0.012, frame, "back_post"),
            rod((xi, h - 0.02, -d / 2 + 0.02), (xi, h - 0.02, -d / 2 + 0.01), 0.018, BLACK, "push_handle"),
            rod((xi, seat_h, d / 2 - 0.15), (xi, 0.12, d / 2 - 0.04), 0.01, frame, "hanger"),
            box_span(
                (xi - 0.06 * sx - 0.05, 0.1, d / 2 - 0.14), (xi - 0.06 * sx + 0.05, 0.12, d / 2), BLACK, "footplate"
            ),
            rod((xi, seat_h + 0.22, zw - 0.02), (xi, seat_h + 0.22, d / 2 - 0.18), 0.02, BLACK, "armrest"),
        ]
    parts += [
        box_span((-w / 2 + 0.09, seat_h - 0.02, zw - 0.08), (w / 2 - 0.09, seat_h, d / 2 - 0.15), sling, "seat"),
        box_span((-w / 2 + 0.09, seat_h + 0.05, -d / 2 + 0.03), (w / 2 - 0.09, h - 0.06, -d / 2 + 0.05), sling, "back"),
    ]
    return parts, []

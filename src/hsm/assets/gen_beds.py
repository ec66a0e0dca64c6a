"""Shape families ``padded_table`` (examination and treatment tables, stretchers) and ``bed_frame`` (beds
beyond the plain bed: hospital beds, daybeds, futons, loft beds, toddler beds, bassinets, canopy beds,
mattresses, pet beds).

``padded_table`` parameters: ``base`` (``cabinet`` with drawers and a step, ``legs``, ``pedestal``,
``wheels`` a wheeled frame), ``backrest`` (degrees the head section is raised), ``face_hole`` (a massage
table's face cradle), ``paper`` (a paper roll), ``rails`` (side rails), ``steel`` (a bare steel top, a vet's
table).

``bed_frame`` parameters: ``form`` (``hospital``, ``daybed``, ``futon``, ``loft``, ``toddler``, ``bassinet``,
``canopy``, ``mattress``, ``pet``).
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, METAL, Style, circle, generator
from .parts import box_span, ellipsoid, lathe, rod, slab
from .shapes import CHROME, PAPER, STEEL, casters, tilted_box

__all__ = ["padded_table", "bed_frame"]


def _raised_section(x0, x1, y, z0, length, angle, t, color, name):
    """A pad of ``length`` hinged at ``(y, z0)`` rising towards -Z by ``angle`` degrees."""
    a = np.radians(angle)
    cz = z0 - np.cos(a) * length / 2
    cy = y + np.sin(a) * length / 2 + t / 2
    return tilted_box((x1 - x0, t, length), ((x0 + x1) / 2, cy, cz), angle, (1, 0, 0), color, name)


@generator("padded_table", keys=("base", "backrest", "face_hole", "paper", "rails", "steel"))
def padded_table(w, h, d, s: Style):
    """An examination or treatment table: a padded top (a raised backrest, a face cradle) on its base."""
    base = str(s.get("base", "legs"))
    steel = s.flag("steel", False)
    pad = STEEL if steel else s.color("fabric")
    frame = s.accent("light") if base == "cabinet" else (CHROME if base in ("wheels", "pedestal") else s.accent("wood"))
    back = float(s.get("backrest", 0.0))
    parts: list[trimesh.Trimesh] = []
    pad_t = 0.06 if not steel else 0.025
    top_y = h - pad_t
    if back > 0:
        top_y = min(top_y, h - pad_t - np.sin(np.radians(back)) * d * 0.35)
    face = s.flag("face_hole", False)
    # length runs along Z (a person lies head towards -Z) when the table is deeper than wide
    head_len = d * 0.35 if back > 0 else 0.0
    z_head = -d / 2 + head_len
    if base == "cabinet":
        parts += [
            box_span((-w / 2 + 0.02, 0, -d / 2 + 0.05), (w / 2 - 0.02, top_y - 0.02, d / 2 - 0.05), frame, "cabinet"),
            box_span((-w / 2, top_y - 0.02, -d / 2), (w / 2, top_y, d / 2), frame, "frame"),
        ]
        for k in range(2):
            y0 = top_y * (0.2 + 0.38 * k)
            parts += [
                box_span(
                    (-w / 2 + 0.04, y0, d / 2 - 0.05), (w / 2 - 0.04, y0 + top_y * 0.33, d / 2 - 0.03), frame, "drawer"
                ),
                box_span(
                    (-0.08, y0 + top_y * 0.25, d / 2 - 0.03), (0.08, y0 + top_y * 0.28, d / 2 - 0.01), METAL, "handle"
                ),
            ]
        parts.append(box_span((-w * 0.35, 0.18, d / 2 - 0.05), (w * 0.35, 0.22, d / 2), DARK, "step"))
    elif base == "pedestal":
        parts += [
            box_span((-w * 0.35, 0, -d * 0.3), (w * 0.35, 0.08, d * 0.3), frame, "base"),
            box_span((-w * 0.15, 0.08, -d * 0.12), (w * 0.15, top_y - 0.05, d * 0.12), frame, "column"),
            box_span((-w / 2 + 0.03, top_y - 0.05, -d / 2 + 0.05), (w / 2 - 0.03, top_y, d / 2 - 0.05), frame, "frame"),
        ]
    elif base == "wheels":
        parts += casters(w, d, 0.18, inset=0.08, radius=0.07)
        parts += [
            box_span((-w / 2 + 0.05, 0.18, -d / 2 + 0.05), (w / 2 - 0.05, 0.22, d / 2 - 0.05), frame, "chassis"),
            box_span((-0.05, 0.22, -d * 0.3), (0.05, top_y - 0.04, -d * 0.2), frame, "lift"),
            box_span((-0.05, 0.22, d * 0.2), (0.05, top_y - 0.04, d * 0.3), frame, "lift"),
            box_span((-w / 2 + 0.02, top_y - 0.04, -d / 2), (w / 2 - 0.02, top_y, d / 2), frame, "frame"),
        ]
    else:
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (w / 2 - 0.05), sz * (d / 2 - 0.08)
                parts.append(box_span((x - 0.025, 0, z - 0.025), (x + 0.025, top_y - 0.03, z + 0.025), frame, "leg"))
        parts += [
            box_span((-w / 2 + 0.03, top_y - 0.03, -d / 2 + 0.05), (w / 2 - 0.03, top_y, d / 2 - 0.05), frame, "apron"),
            box_span((-w / 2 + 0.05, 0.15, -d / 2 + 0.1), (w / 2 - 0.05, 0.17, d / 2 - 0.1), frame, "stretcher"),
        ]
    # the pad
    zp0 = z_head if back > 0 else -d / 2 + (0.28 if face else 0.0)
    parts.append(box_span((-w / 2, top_y, zp0), (w / 2, top_y + pad_t, d / 2), pad, "pad"))
    if back > 0:
        parts.append(_raised_section(-w / 2, w / 2, top_y, z_head, head_len, back, pad_t, pad, "backrest"))
    if face:
        r = 0.13
        cz = -d / 2 + 0.15
        parts += [
            rod((-0.08, top_y - 0.02, -d / 2 + 0.27), (-0.08, top_y, cz), 0.012, frame, "cradle_arm"),
            rod((0.08, top_y - 0.02, -d / 2 + 0.27), (0.08, top_y, cz), 0.012, frame, "cradle_arm"),
            lathe(
                [(0, 0), (r, 0), (r, 0.05), (r * 0.55, 0.05), (r * 0.55, 0.03), (0, 0.03)],
                (0, top_y - 0.01, cz),
                pad,
                "face_cradle",
                24,
            ),
        ]
    if s.flag("paper", False):
        parts.append(
            box_span(
                (-w / 2 + 0.06, top_y + pad_t, zp0 + 0.02),
                (w / 2 - 0.06, top_y + pad_t + 0.002, d / 2 - 0.02),
                PAPER,
                "paper",
            )
        )
        parts.append(
            rod(
                (-w / 2 + 0.04, top_y - 0.05, d / 2 - 0.05),
                (w / 2 - 0.04, top_y - 0.05, d / 2 - 0.05),
                0.04,
                PAPER,
                "paper_roll",
                16,
            )
        )
    if s.flag("rails", False):
        ry = min(h - 0.01, top_y + pad_t + 0.2)
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.015)
            parts += [
                rod((x, ry, -d * 0.3), (x, ry, d * 0.3), 0.012, CHROME, "rail"),
                rod((x, top_y, -d * 0.25), (x, ry, -d * 0.25), 0.01, CHROME, "rail_post"),
                rod((x, top_y, d * 0.25), (x, ry, d * 0.25), 0.01, CHROME, "rail_post"),
            ]
    return parts, []


def _hospital(w, h, d, s: Style):
    frame = (225, 225, 228, 255)
    mat = s.color("fabric") if s.get("color") else (150, 185, 210, 255)
    deck = 0.55
    parts = casters(w, d, 0.15, inset=0.1, radius=0.06)
    parts += [
        box_span((-w / 2 + 0.06, 0.15, -d / 2 + 0.1), (w / 2 - 0.06, 0.2, d / 2 - 0.1), DARK, "chassis"),
        box_span((-0.1, 0.2, -0.3), (0.1, deck - 0.05, 0.3), (200, 200, 205, 255), "lift"),
        box_span((-w / 2 + 0.04, deck - 0.05, -d / 2 + 0.06), (w / 2 - 0.04, deck, d / 2 - 0.06), frame, "deck"),
    ]
    head = d * 0.32
    zh = -d / 2 + 0.06 + head
    parts += [
        box_span((-w / 2 + 0.05, deck, zh), (w / 2 - 0.05, deck + 0.14, d / 2 - 0.08), mat, "mattress"),
        _raised_section(-w / 2 + 0.05, w / 2 - 0.05, deck, zh, head, 35, 0.14, mat, "mattress_head"),
        box_span((-w / 2 + 0.02, 0.2, -d / 2), (w / 2 - 0.02, h, -d / 2 + 0.05), frame, "headboard"),
        box_span((-w / 2 + 0.02, 0.2, d / 2 - 0.05), (w / 2 - 0.02, deck + 0.3, d / 2), frame, "footboard"),
        box_span((-0.12, deck + 0.1, d / 2 - 0.01), (0.12, deck + 0.22, d / 2), DARK, "chart"),
    ]
    for sx in (-1, 1):
        x = sx * (w / 2 - 0.02)
        for z0, z1 in ((-d / 2 + 0.12, -0.05), (0.05, d / 2 - 0.15)):
            parts += [box_span((x - 0.015, deck + 0.2, z0), (x + 0.015, deck + 0.4, z1), frame, "side_rail")]
            parts.append(
                box_span(
                    (x - 0.02, deck, (z0 + z1) / 2 - 0.02),
                    (x + 0.02, deck + 0.2, (z0 + z1) / 2 + 0.02),
                    frame,
                    "rail_post",
                )
            )
    parts.append(
        box_span((w / 2 - 0.04, deck + 0.25, -d * 0.2), (w / 2 - 0.01, deck + 0.35, -d * 0.12), DARK, "controls")
    )
    return parts


@generator("bed_frame", keys=("form",))
def bed_frame(w, h, d, s: Style):
    """Beds beyond the plain bed: hospital, day, futon, loft, toddler, bassinet, canopy, mattress, pet bed."""
    form = str(s.get("form", "daybed"))
    wood = s.color("wood")
    fabric = s.accent("fabric")
    linen = (240, 238, 232, 255)
    parts: list[trimesh.Trimesh] = []
    if form == "hospital":
        return _hospital(w, h, d, s), []
    if form == "mattress":
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.5, d / 2), (235, 235, 240, 255), "mattress"),
            box_span(
                (-w / 2 + 0.01, h * 0.5, -d / 2 + 0.01),
                (w / 2 - 0.01, h, d / 2 - 0.01),
                (235, 235, 240, 255),
                "quilted_top",
            ),
            box_span((-w / 2, h * 0.48, -d / 2), (w / 2, h * 0.52, d / 2), (120, 140, 170, 255), "piping"),
        ]
        return parts, []
    if form == "pet":
        r = min(w, d) / 2
        sx, sz = w / (2 * r), d / (2 * r)
        parts += [
            lathe(
                [
                    (0, 0),
                    (r, 0),
                    (r, h * 0.8),
                    (r * 0.92, h),
                    (r * 0.72, h * 0.95),
                    (r * 0.68, h * 0.35),
                    (0, h * 0.35),
                ],
                (0, 0, 0),
                fabric,
                "bolster",
                32,
                (sx, sz),
            ),
            slab(circle(r * 0.66, 32, sx=sx, sz=sz), h * 0.35, h * 0.42, (235, 225, 210, 255), "cushion"),
            slab(circle(r * 0.98, 32, sx=sx, sz=sz), 0.0, 0.015, DARK, "non_slip_base"),
        ]
        return parts, []
    if form == "bassinet":
        leg_h = h * 0.5
        r = min(w, d) / 2
        parts += [
            lathe(
                [(0, 0), (r * 0.85, 0), (r, h - leg_h), (r * 0.96, h - leg_h), (r * 0.8, 0.02), (0, 0.02)],
                (0, leg_h, 0),
                (240, 236, 228, 255),
                "basket",
                32,
                (w / (2 * r), d / (2 * r)),
            ),
            slab(circle(r * 0.8, 32, sx=w / (2 * r), sz=d / (2 * r)), leg_h + 0.02, leg_h + 0.06, linen, "mattress"),
        ]
        for sz in (-1, 1):
            z = sz * (d / 2 - 0.1)
            parts += [
                rod((-w * 0.3, 0, z), (w * 0.2, leg_h, z * 0.5), 0.015, wood, "leg"),
                rod((w * 0.3, 0, z), (-w * 0.2, leg_h, z * 0.5), 0.015, wood, "leg"),
            ]
        hr = (h - leg_h) * 0.5
        parts.append(ellipsoid((w * 0.4, hr, d * 0.2), (0, h - hr, -d / 2 + d * 0.24), fabric, "hood", 2))
        return parts, []
    deck_y = {"futon": 0.12, "toddler": 0.15, "loft": h - 0.4, "daybed": 0.3, "canopy": 0.35}.get(form, 0.3)
    mat_t = 0.18 if form != "futon" else 0.15
    # frame and mattress
    if form == "loft":
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (w / 2 - 0.03), sz * (d / 2 - 0.03)
                parts.append(box_span((x - 0.03, 0, z - 0.03), (x + 0.03, h, z + 0.03), wood, "post"))
        parts += [
            box_span((-w / 2, deck_y - 0.1, -d / 2), (w / 2, deck_y, d / 2), wood, "deck"),
            box_span(
                (-w / 2 + 0.03, deck_y, -d / 2 + 0.03), (w / 2 - 0.03, deck_y + mat_t, d / 2 - 0.03), linen, "mattress"
            ),
            box_span((-w / 2, deck_y + 0.05, d / 2 - 0.03), (w / 2, h, d / 2), wood, "guard"),
            box_span((-w / 2, deck_y + 0.05, -d / 2), (w / 2, h, -d / 2 + 0.03), wood, "guard"),
            box_span(
                (-w / 2 + 0.05, 0.72, -d / 2 + 0.05), (w / 2 - 0.05, 0.75, d / 2 - 0.4), s.accent("light"), "desk"
            ),
        ]
        # ladder at the front end
        lx = w / 2 - 0.03
        for z in (d / 2 - 0.45, d / 2 - 0.08):
            parts.append(box_span((lx - 0.03, 0, z - 0.02), (lx + 0.03, deck_y + 0.05, z + 0.02), wood, "ladder_rail"))
        for k in range(1, 5):
            parts.append(
                rod((lx, deck_y * k / 5, d / 2 - 0.45), (lx, deck_y * k / 5, d / 2 - 0.08), 0.015, wood, "rung")
            )
        return parts, []
    parts += [
        box_span((-w / 2, deck_y - 0.12, -d / 2), (w / 2, deck_y, d / 2), wood, "frame"),
        box_span(
            (-w / 2 + 0.02, deck_y, -d / 2 + 0.02),
            (w / 2 - 0.02, deck_y + mat_t, d / 2 - 0.02),
            fabric if form == "futon" else linen,
            "mattress",
        ),
    ]
    for sx in (-1, 1):
        for sz in (-1, 1):
            x, z = sx * (w / 2 - 0.04), sz * (d / 2 - 0.04)
            parts.append(box_span((x - 0.035, 0, z - 0.035), (x + 0.035, deck_y - 0.12, z + 0.035), wood, "leg"))
    if form == "futon":
        parts.append(
            tilted_box(
                (w - 0.04, mat_t, h - deck_y - 0.05),
                (0, (h + deck_y) / 2, -d / 2 + 0.12),
                -75,
                (1, 0, 0),
                fabric,
                "back_cushion",
            )
        )
        for sx in (-1, 1):
            parts.append(
                box_span(
                    (sx * w / 2 - (0.04 if sx > 0 else 0), 0, -d / 2),
                    (sx * w / 2 + (0.04 if sx < 0 else 0), deck_y + 0.3, d / 2),
                    wood,
                    "arm",
                )
            )
    elif form == "daybed":
        parts += [
            box_span((-w / 2, deck_y, -d / 2), (w / 2, h, -d / 2 + 0.05), wood, "back"),
            box_span((-w / 2, deck_y, -d / 2 + 0.05), (-w / 2 + 0.05, h * 0.8, d / 2), wood, "end"),
            box_span((w / 2 - 0.05, deck_y, -d / 2 + 0.05), (w / 2, h * 0.8, d / 2), wood, "end"),
        ]
        for k in range(3):
            x = -w / 2 + 0.3 + (w - 0.6) * k / 2
            parts.append(ellipsoid((0.22, 0.15, 0.07), (x, deck_y + mat_t + 0.15, -d / 2 + 0.14), fabric, "cushion", 2))
    elif form == "toddler":
        parts += [
            box_span((-w / 2, deck_y, -d / 2), (w / 2, h, -d / 2 + 0.04), wood, "headboard"),
            box_span((-w / 2, deck_y, d / 2 - 0.04), (w / 2, h * 0.75, d / 2), wood, "footboard"),
        ]
        for sx in (-1, 1):
            parts.append(
                box_span(
                    (sx * w / 2 - (0.03 if sx > 0 else 0), deck_y + mat_t, -d / 2 + 0.04),
                    (sx * w / 2 + (0.03 if sx < 0 else 0), deck_y + mat_t + 0.15, -d / 2 + d * 0.45),
                    wood,
                    "guard_rail",
                )
            )
    elif form == "canopy":
        parts += [
            box_span((-w / 2 + 0.05, deck_y, -d / 2), (w / 2 - 0.05, deck_y + 0.7, -d / 2 + 0.05), wood, "headboard"),
            box_span(
                (-w / 2 + 0.05, deck_y + mat_t, -d / 2 + 0.08),
                (w / 2 - 0.05, deck_y + mat_t + 0.12, -d / 2 + 0.5),
                linen,
                "pillows",
            ),
        ]
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (w / 2 - 0.03), sz * (d / 2 - 0.03)
                parts.append(box_span((x - 0.03, 0, z - 0.03), (x + 0.03, h, z + 0.03), wood, "post"))
            parts.append(
                box_span(
                    (sx * (w / 2 - 0.03) - 0.025, h - 0.06, -d / 2),
                    (sx * (w / 2 - 0.03) + 0.025, h, d / 2),
                    wood,
                    "canopy_rail",
                )
            )
        for sz in (-1, 1):
            parts.append(
                box_span(
                    (-w / 2, h - 0.06, sz * (d / 2 - 0.03) - 0.025),
                    (w / 2, h, sz * (d / 2 - 0.03) + 0.025),
                    wood,
                    "canopy_rail",
                )
            )
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.09)
            parts.append(
                box_span((x - 0.04, deck_y + 0.1, -d / 2 + 0.07), (x + 0.04, h - 0.06, -d / 2 + 0.35), fabric, "drape")
            )
    return parts, []

"""Shape families ``counter_unit`` (service counters and display cases) and ``podium`` (lecterns, host stands).

``counter_unit`` parameters: ``front`` (``panel``, ``cabinets``, ``slats``, ``legs`` an open steel frame),
``top`` (``stone``, ``wood``, ``steel``, ``laminate``), ``glass`` (``none``; ``box`` a glazed display case on
the counter; ``tower`` a tall glazed showcase; ``curved`` the bent glass of a deli or bakery case; ``sneeze``
a sneeze guard over a row of food pans; ``hood`` a fume hood with a sash; ``screen`` a teller's screen),
``items`` (what is on show: ``pans``, ``salad``, ``pastries``, ``cakes``, ``meats``, ``jewelry``,
``products``, ``phones``, ``none``), ``ledge`` (a raised transaction ledge on the customer side, +Z),
``conveyor`` (a checkout belt), ``footrail`` (a bar's brass rail), ``sink`` (a basin with a gooseneck
tap), ``shelf_top`` (a reagent shelf on uprights), ``counter_h`` (metres).

``podium`` parameters: ``form`` (``lectern`` a slanted reading desk on a column, ``host`` a host stand with a
shelf, ``pulpit`` a closed box lectern).
"""

from __future__ import annotations

import trimesh

from .base import DARK, METAL, Style, generator
from .parts import box_span, cylinder, ellipsoid, lathe, rod
from .shapes import BRIGHT, CHROME, CLEAR, GOLD, RUBBER, STEEL, pick, text_lines, tilted_box

__all__ = ["counter_unit", "podium"]


def _food(kind: str, x0: float, x1: float, y: float, z0: float, z1: float, s: Style) -> list[trimesh.Trimesh]:
    """What is on show in a case or a food well, on the floor ``[x0, x1] × [z0, z1]`` at height ``y``."""
    rng = s.rng
    out: list[trimesh.Trimesh] = []
    if kind in ("pans", "salad"):
        n = max(1, int((x1 - x0) / 0.34))
        pw = (x1 - x0) / n
        foods = (
            ((180, 120, 60, 255), (220, 190, 90, 255), (120, 160, 60, 255), (190, 70, 40, 255), (240, 235, 220, 255))
            if kind == "pans"
            else (
                (70, 150, 60, 255),
                (200, 50, 40, 255),
                (235, 140, 40, 255),
                (240, 220, 110, 255),
                (120, 60, 120, 255),
            )
        )
        rows = 2 if (z1 - z0) > 0.45 else 1
        pd = (z1 - z0) / rows
        for row in range(rows):
            for k in range(n):
                xa, za = x0 + k * pw, z0 + row * pd
                out += [
                    box_span((xa + 0.01, y, za + 0.01), (xa + pw - 0.01, y + 0.03, za + pd - 0.01), STEEL, "pan"),
                    box_span(
                        (xa + 0.025, y + 0.03, za + 0.025),
                        (xa + pw - 0.025, y + 0.04, za + pd - 0.025),
                        pick(rng, foods),
                        "food",
                    ),
                ]
        return out
    if kind in ("pastries", "cakes", "meats", "jewelry", "products", "phones"):
        x = x0 + 0.03
        while x < x1 - 0.08:
            if kind == "pastries":
                r = 0.035
                for zz in (z0 + 0.08, (z0 + z1) / 2, z1 - 0.08):
                    out.append(
                        ellipsoid(
                            (r * 1.3, r * 0.7, r),
                            (x + r, y + r * 0.7, zz),
                            pick(rng, ((205, 150, 80, 255), (175, 110, 55, 255), (230, 190, 120, 255))),
                            "pastry",
                            1,
                        )
                    )
                x += 2.6 * r + 0.03
            elif kind == "cakes":
                r = min(0.11, (z1 - z0) * 0.35)
                out += [
                    cylinder(r, 0.09, (x + r, y, (z0 + z1) / 2), (240, 225, 205, 255), "cake", 20),
                    cylinder(r * 1.02, 0.02, (x + r, y + 0.09, (z0 + z1) / 2), pick(rng, BRIGHT[:5]), "icing", 20),
                ]
                x += 2 * r + 0.05
            elif kind == "meats":
                tw = 0.3
                out += [
                    box_span((x, y, z0 + 0.05), (x + tw, y + 0.02, z1 - 0.05), STEEL, "tray"),
                    ellipsoid(
                        (tw * 0.4, 0.03, (z1 - z0) * 0.3),
                        (x + tw / 2, y + 0.04, (z0 + z1) / 2),
                        pick(rng, ((175, 60, 55, 255), (215, 130, 120, 255), (235, 200, 150, 255))),
                        "meat",
                        1,
                    ),
                ]
                x += tw + 0.04
            elif kind == "jewelry":
                out += [
                    box_span((x, y, z0 + 0.04), (x + 0.14, y + 0.04, z1 - 0.04), (40, 30, 60, 255), "pad"),
                    ellipsoid((0.02, 0.01, 0.02), (x + 0.05, y + 0.05, (z0 + z1) / 2), GOLD, "ring", 1),
                    ellipsoid(
                        (0.02, 0.01, 0.02), (x + 0.1, y + 0.05, (z0 + z1) / 2 + 0.03), (210, 210, 220, 255), "ring", 1
                    ),
                ]
                x += 0.2
            elif kind == "phones":
                out += [
                    box_span((x, y, (z0 + z1) / 2 - 0.04), (x + 0.08, y + 0.02, (z0 + z1) / 2 + 0.04), DARK, "stand"),
                    tilted_box(
                        (0.075, 0.15, 0.008),
                        (x + 0.04, y + 0.09, (z0 + z1) / 2),
                        -15,
                        (1, 0, 0),
                        (30, 40, 70, 255),
                        "phone",
                    ),
                ]
                x += 0.14
            else:
                bw = float(rng.uniform(0.08, 0.16))
                out.append(
                    box_span(
                        (x, y, z0 + 0.05),
                        (x + bw, y + float(rng.uniform(0.06, 0.15)), z1 - 0.05),
                        pick(rng, BRIGHT),
                        "product",
                    )
                )
                x += bw + 0.04
        return out
    return out


def _glass_box(x0, x1, y0, y1, z0, z1, frame, bar=0.015) -> list[trimesh.Trimesh]:
    """A glazed box: edge bars and see-through panes (the top pane included)."""
    out = []
    for x in (x0, x1 - bar):
        for z in (z0, z1 - bar):
            out.append(box_span((x, y0, z), (x + bar, y1, z + bar), frame, "post"))
    out += [
        box_span((x0, y1 - bar, z0), (x1, y1, z0 + bar), frame, "rail"),
        box_span((x0, y1 - bar, z1 - bar), (x1, y1, z1), frame, "rail"),
        box_span((x0 + bar, y1 - 0.008, z0 + bar), (x1 - bar, y1 - 0.002, z1 - bar), CLEAR, "glass_top"),
        box_span((x0 + bar, y0, z1 - bar * 0.6), (x1 - bar, y1 - bar, z1 - bar * 0.2), CLEAR, "glass_front"),
        box_span((x0 + bar, y0, z0 + bar * 0.2), (x1 - bar, y1 - bar, z0 + bar * 0.6), CLEAR, "glass_back"),
        box_span((x0 + bar * 0.2, y0, z0 + bar), (x0 + bar * 0.6, y1 - bar, z1 - bar), CLEAR, "glass_side"),
        box_span((x1 - bar * 0.6, y0, z0 + bar), (x1 - bar * 0.2, y1 - bar, z1 - bar), CLEAR, "glass_side"),
    ]
    return out


@generator(
    "counter_unit",
    keys=("front", "top", "glass", "items", "ledge", "conveyor", "footrail", "sink", "shelf_top", "counter_h"),
)
def counter_unit(w, h, d, s: Style):
    """A service counter or display case: a base, a worktop and its fittings (glass, pans, belt, rail, sink)."""
    body = s.color("wood")
    front = str(s.get("front", "panel"))
    glass = str(s.get("glass", "none"))
    items = str(s.get("items", "none"))
    top_kind = str(s.get("top", "stone"))
    top_col = {"stone": s.accent("stone"), "steel": STEEL, "laminate": s.accent("light")}.get(
        top_kind, s.accent("wood")
    )
    ledge = s.flag("ledge", False)
    parts: list[trimesh.Trimesh] = []
    # how high the counter body is: the glass or fittings above it fill the rest of h
    ch = float(
        s.get(
            "counter_h",
            {"box": 0.4, "tower": 0.3, "curved": 0.75, "sneeze": 0.85, "hood": 0.9, "screen": 0.95}.get(
                glass, h if not (s.flag("shelf_top", False)) else 0.9
            ),
        )
    )
    if s.flag("conveyor", False) and s.get("counter_h") is None:
        ch = 0.9
    ch = min(ch, h)
    if ledge:
        ch = min(h, 0.76)
    if s.flag("footrail", False):
        ch = h
    top_t = 0.04
    kick = 0.1
    zb = -d / 2
    zf = d / 2
    # --- base
    if front == "legs":
        for x in (-w / 2 + 0.03, w / 2 - 0.03):
            for z in (zb + 0.03, zf - 0.03):
                parts.append(box_span((x - 0.02, 0, z - 0.02), (x + 0.02, ch - top_t, z + 0.02), STEEL, "leg"))
        parts.append(box_span((-w / 2 + 0.03, 0.15, zb + 0.03), (w / 2 - 0.03, 0.17, zf - 0.03), STEEL, "undershelf"))
    else:
        parts.append(box_span((-w / 2 + 0.02, 0, zb + 0.02), (w / 2 - 0.02, kick, zf - 0.06), DARK, "kick"))
        body_z1 = zf - (0.2 if s.flag("footrail", False) else 0.0) - (0.02 if front == "cabinets" else 0.0)
        parts.append(box_span((-w / 2, kick, zb), (w / 2, ch - top_t, body_z1), body, "body"))
        if front == "cabinets":
            n = max(1, round(w / 0.6))
            for k in range(n):
                x0, x1 = -w / 2 + w * k / n, -w / 2 + w * (k + 1) / n
                parts += [
                    box_span(
                        (x0 + 0.004, kick + 0.004, body_z1), (x1 - 0.004, ch - top_t - 0.004, zf - 0.015), body, "door"
                    ),
                    box_span(
                        (x0 + 0.04, ch - top_t - 0.12, zf - 0.015), (x0 + 0.055, ch - top_t - 0.04, zf), METAL, "handle"
                    ),
                ]
        elif front == "slats":
            n = max(4, int(w / 0.12))
            for k in range(n):
                x = -w / 2 + w * (k + 0.5) / n
                parts.append(
                    box_span(
                        (x - 0.03, kick, body_z1), (x + 0.03, ch - top_t, body_z1 + 0.015), s.accent("wood"), "slat"
                    )
                )
        elif front == "panel":
            parts.append(
                box_span(
                    (-w / 2 + 0.05, kick + 0.05, body_z1),
                    (w / 2 - 0.05, ch - top_t - 0.05, body_z1 + 0.008),
                    s.accent("wood"),
                    "front_panel",
                )
            )
    # --- worktop (with a sink cut-out when asked)
    if s.flag("sink", False):
        sw, sd = min(0.45, w * 0.3), min(0.35, d * 0.55)
        sx0, sx1 = w / 2 - 0.1 - sw, w / 2 - 0.1
        sz0, sz1 = -sd / 2, sd / 2
        yt0 = ch - top_t
        parts += [
            box_span((-w / 2, yt0, zb), (sx0, ch, zf), top_col, "top"),
            box_span((sx1, yt0, zb), (w / 2, ch, zf), top_col, "top"),
            box_span((sx0, yt0, zb), (sx1, ch, sz0), top_col, "top"),
            box_span((sx0, yt0, sz1), (sx1, ch, zf), top_col, "top"),
            box_span((sx0, yt0 - 0.2, sz0), (sx1, yt0 - 0.18, sz1), STEEL, "basin_floor"),
            box_span((sx0, yt0 - 0.18, sz0), (sx1, yt0, sz0 + 0.01), STEEL, "basin_wall"),
            box_span((sx0, yt0 - 0.18, sz1 - 0.01), (sx1, yt0, sz1), STEEL, "basin_wall"),
            box_span((sx0, yt0 - 0.18, sz0 + 0.01), (sx0 + 0.01, yt0, sz1 - 0.01), STEEL, "basin_wall"),
            box_span((sx1 - 0.01, yt0 - 0.18, sz0 + 0.01), (sx1, yt0, sz1 - 0.01), STEEL, "basin_wall"),
        ]
        tx = (sx0 + sx1) / 2
        tz = zb + 0.06
        th = min(0.35, h - ch - 0.01) if h - ch > 0.1 else 0.0
        if th > 0:
            parts += [
                cylinder(0.012, th, (tx, ch, tz), CHROME, "tap"),
                rod((tx, ch + th, tz), (tx, ch + th, tz + min(0.15, sd * 0.5)), 0.01, CHROME, "gooseneck"),
            ]
    elif glass != "curved" and glass != "sneeze":
        parts.append(box_span((-w / 2, ch - top_t, zb), (w / 2, ch, zf), top_col, "top"))
    # --- fittings
    if glass == "box" or glass == "tower":
        parts += _glass_box(-w / 2, w / 2, ch, h, zb, zf, CHROME if glass == "box" else (200, 200, 205, 255))
        n = 1 if glass == "box" else 3
        for k in range(n):
            y = ch + (h - ch) * k / (n + 0.4)
            if k > 0:
                parts.append(
                    box_span((-w / 2 + 0.02, y - 0.006, zb + 0.02), (w / 2 - 0.02, y, zf - 0.02), CLEAR, "glass_shelf")
                )
            parts += _food(items, -w / 2 + 0.03, w / 2 - 0.03, y, zb + 0.03, zf - 0.03, s)
    elif glass == "curved":
        # refrigerated base, display floor, bent glass over the front, a flat glass top at the back
        well_y = ch
        parts.append(box_span((-w / 2, well_y - 0.03, zb), (w / 2, well_y, zf), STEEL, "display_floor"))
        parts += _food(items, -w / 2 + 0.05, w / 2 - 0.05, well_y, zb + 0.25, zf - 0.08, s)
        gh = h - well_y
        for x in (-w / 2, w / 2 - 0.04):
            parts.append(box_span((x, well_y, zb), (x + 0.04, h, zf), body, "end_panel"))
        parts += [
            tilted_box(
                (w - 0.08, gh * 0.6, 0.01), (0, well_y + gh * 0.3, zf - 0.05), -12, (1, 0, 0), CLEAR, "glass_front"
            ),
            tilted_box(
                (w - 0.08, d * 0.42, 0.01),
                (0, well_y + gh * 0.78, zf - 0.06 - d * 0.2),
                -62,
                (1, 0, 0),
                CLEAR,
                "glass_bend",
            ),
            box_span((-w / 2 + 0.04, h - 0.015, zb), (w / 2 - 0.04, h, zb + d * 0.3), CLEAR, "glass_top"),
            box_span(
                (-w / 2 + 0.04, well_y, zb), (w / 2 - 0.04, h - 0.015, zb + 0.01), (200, 200, 205, 255), "rear_door"
            ),
        ]
    elif glass == "sneeze":
        parts.append(box_span((-w / 2, ch - top_t, zb), (w / 2, ch, zf), top_col, "top"))
        parts += _food(items if items != "none" else "pans", -w / 2 + 0.05, w / 2 - 0.05, ch, zb + 0.08, zf - 0.18, s)
        parts.append(box_span((-w / 2, ch - 0.06, zf - 0.12), (w / 2, ch - 0.03, zf), STEEL, "tray_slide"))
        gy = min(h, ch + 0.45)
        for x in (-w / 2 + 0.03, 0.0, w / 2 - 0.03):
            parts.append(rod((x, ch, zb + 0.05), (x, gy, zb + 0.05), 0.012, CHROME, "post"))
        parts += [
            tilted_box((w - 0.04, 0.45, 0.01), (0, ch + 0.32, zf - 0.3), 35, (1, 0, 0), CLEAR, "guard"),
            box_span((-w / 2 + 0.02, gy - 0.012, zb + 0.02), (w / 2 - 0.02, gy, zb + 0.3), CLEAR, "glass_shelf"),
            box_span((-w / 2 + 0.02, gy - 0.02, zb + 0.02), (w / 2 - 0.02, gy - 0.012, zb + 0.06), CHROME, "lamp_bar"),
        ]
    elif glass == "hood":
        g = (230, 230, 228, 255)
        t = 0.04
        # an airfoil sill along the front edge of the work surface, under the sash
        parts.append(box_span((-w / 2 + t, ch, zf - 0.06), (w / 2 - t, ch + 0.02, zf), DARK, "airfoil_sill"))
        parts += [
            box_span((-w / 2, ch, zb), (-w / 2 + t, h, zf), g, "hood_side"),
            box_span((w / 2 - t, ch, zb), (w / 2, h, zf), g, "hood_side"),
            box_span((-w / 2 + t, ch, zb), (w / 2 - t, h, zb + t), g, "hood_back"),
            box_span((-w / 2 + t, h - 0.18, zb + t), (w / 2 - t, h, zf), g, "hood_top"),
            box_span((-w / 2 + t, ch + 0.45, zf - 0.04), (w / 2 - t, ch + 0.48, zf), DARK, "sash_handle"),
            box_span((-w / 2 + t, ch + 0.48, zf - 0.035), (w / 2 - t, h - 0.2, zf - 0.025), CLEAR, "sash"),
            box_span((-w / 2 + t, h - 0.2, zf - 0.045), (w / 2 - t, h - 0.18, zf - 0.02), DARK, "sash_frame"),
        ]
        parts.append(
            box_span(
                (w / 2 - t - 0.12, ch + 0.6, zf - 0.02),
                (w / 2 - t - 0.02, ch + 0.75, zf),
                (60, 160, 80, 255),
                "airflow_panel",
            )
        )
    elif glass == "screen":
        parts += [
            box_span((-w / 2 + 0.02, ch, zf - 0.12), (w / 2 - 0.02, h, zf - 0.1), CLEAR, "screen_glass"),
            box_span((-w / 2 + 0.02, h - 0.02, zf - 0.13), (w / 2 - 0.02, h, zf - 0.09), CHROME, "screen_rail"),
        ]
        for x in (-w / 2 + 0.02, w / 2 - 0.04):
            parts.append(box_span((x, ch, zf - 0.13), (x + 0.02, h, zf - 0.09), CHROME, "screen_post"))
    if ledge:
        # a high front panel with a transaction ledge; the staff worktop is the lower top behind it
        lt = 0.035
        parts += [
            box_span((-w / 2, ch, zf - 0.08), (w / 2, h - lt, zf - 0.02), body, "front_raise"),
            box_span((-w / 2, h - lt, zf - 0.3), (w / 2, h, zf), top_col, "ledge"),
        ]
        for sx in (-1, 1):
            parts.append(
                box_span(
                    (sx * w / 2 - (0.03 if sx > 0 else 0), ch, zb),
                    (sx * w / 2 + (0.03 if sx < 0 else 0), h - lt, zf - 0.08),
                    body,
                    "side_raise",
                )
            )
        if w > 1.0:
            parts += text_lines(
                -w * 0.25, w * 0.25, ch + 0.05, h - lt - 0.1, zf - 0.02, 1, s.accent("metal"), s.rng, 0.004, "sign"
            )
    if s.flag("conveyor", False):
        bx0, bx1 = -w / 2 + w * 0.35, w / 2 - 0.05
        parts += [
            box_span((bx0, ch, zb + 0.1), (bx1, ch + 0.03, zf - 0.08), RUBBER, "belt"),
            rod((bx0, ch + 0.015, zb + 0.1), (bx0, ch + 0.015, zf - 0.08), 0.02, CHROME, "roller"),
            rod((bx1, ch + 0.015, zb + 0.1), (bx1, ch + 0.015, zf - 0.08), 0.02, CHROME, "roller"),
            box_span((bx0, ch, zf - 0.08), (bx1, ch + 0.06, zf - 0.05), CHROME, "belt_rail"),
            box_span((-w / 2 + 0.05, ch, zb + 0.05), (bx0 - 0.1, ch + 0.1, zb + 0.08), CHROME, "bag_rail"),
            box_span((bx0 - 0.05, ch, zb + 0.15), (bx0 + 0.05, ch + 0.02, zb + 0.3), DARK, "scanner"),
            box_span(
                (bx0 - 0.04, ch + 0.02, zb + 0.16),
                (bx0 + 0.04, ch + 0.021, zb + 0.29),
                (200, 60, 60, 255),
                "scanner_glass",
            ),
        ]
        py = min(h, ch + 0.6)
        if h > ch + 0.3:
            parts += [
                rod((-w / 2 + 0.08, ch, zb + 0.06), (-w / 2 + 0.08, py - 0.1, zb + 0.06), 0.015, CHROME, "pole"),
                box_span(
                    (-w / 2 + 0.03, py - 0.12, zb + 0.02),
                    (-w / 2 + 0.13, py, zb + 0.1),
                    (235, 235, 235, 255),
                    "lane_light",
                ),
            ]
    if s.flag("footrail", False):
        rz = zf - 0.06
        parts += [rod((-w / 2 + 0.02, 0.22, rz), (w / 2 - 0.02, 0.22, rz), 0.025, GOLD, "foot_rail")]
        for x in (-w / 2 + 0.1, 0.0, w / 2 - 0.1):
            parts.append(rod((x, 0.22, zf - 0.2), (x, 0.22, rz), 0.012, GOLD, "rail_bracket"))
        parts.append(box_span((-w / 2, ch - top_t, zf - 0.2), (w / 2, ch, zf), top_col, "overhang"))
    if s.flag("shelf_top", False) and h - ch > 0.3:
        sy = h - 0.02
        for x in (-w / 2 + 0.04, w / 2 - 0.04):
            parts.append(box_span((x - 0.02, ch, zb), (x + 0.02, h, zb + 0.04), METAL, "upright"))
        parts.append(box_span((-w / 2 + 0.02, sy, zb), (w / 2 - 0.02, h, zb + 0.25), (230, 230, 228, 255), "shelf"))
        parts.append(
            box_span(
                (-w / 2 + 0.02, ch + (h - ch) * 0.5, zb),
                (w / 2 - 0.02, ch + (h - ch) * 0.5 + 0.02, zb + 0.25),
                (230, 230, 228, 255),
                "shelf",
            )
        )
        n = max(2, int(w / 0.15))
        for k in range(n):
            x = -w / 2 + 0.1 + (w - 0.2) * k / max(1, n - 1)
            parts.append(
                lathe(
                    [(0, 0), (0.035, 0), (0.035, 0.12), (0.012, 0.16), (0, 0.16)],
                    (x, ch + (h - ch) * 0.5 + 0.02, zb + 0.12),
                    pick(s.rng, ((150, 90, 40, 255), (220, 220, 230, 255), (60, 110, 60, 255))),
                    "reagent",
                    12,
                )
            )
    return parts, []


@generator("podium", keys=("form",))
def podium(w, h, d, s: Style):
    """A lectern (a slanted reading desk on a column or a panelled box) or a restaurant host stand."""
    form = str(s.get("form", "lectern"))
    wood = s.color("wood")
    parts: list[trimesh.Trimesh] = []
    slope_h = 0.12
    if form == "lectern":
        parts += [
            box_span((-w * 0.4, 0, -d * 0.4), (w * 0.4, 0.05, d * 0.4), wood, "base"),
            box_span((-w * 0.12, 0.05, -d * 0.15), (w * 0.12, h - slope_h, d * 0.15), wood, "column"),
        ]
    else:
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.06, d / 2), DARK, "plinth"),
            box_span((-w / 2 + 0.01, 0.06, -d / 2 + 0.01), (w / 2 - 0.01, h - slope_h, d / 2 - 0.01), wood, "box"),
        ]
        if form == "host":
            parts.append(
                box_span((-w / 2 + 0.03, h * 0.35, d / 2 - 0.012), (w / 2 - 0.03, h * 0.37, d / 2), DARK, "shelf_edge")
            )
            parts += text_lines(-w * 0.3, w * 0.3, h * 0.5, h * 0.7, d / 2 - 0.01, 1, GOLD, s.rng, 0.01, "plaque")
    # the slanted desk: high at the back (-Z), low at the front where the reader stands... a reader faces -Z
    desk = tilted_box((w, 0.03, d * 0.95), (0, h - slope_h / 2, 0), -12, (1, 0, 0), wood, "desk")
    parts.append(desk)
    parts.append(
        box_span(
            (-w / 2 + 0.02, h - slope_h - 0.01, d * 0.42), (w / 2 - 0.02, h - slope_h + 0.04, d / 2), wood, "book_ledge"
        )
    )
    if form == "lectern":
        parts.append(rod((w * 0.3, h - 0.04, -d * 0.35), (w * 0.3, h - 0.02, -d * 0.2), 0.006, DARK, "mic_neck"))
    return parts, []

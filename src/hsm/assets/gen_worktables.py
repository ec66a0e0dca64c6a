"""Shape family ``worktable``: tables and desks built from a top, a base and options.

Parameters: ``base`` (``legs``, ``frame`` thin metal legs with rails, ``pedestal``, ``double_pedestal``,
``trestle``, ``panel``, ``tstand`` a sit-stand frame, ``cframe`` an over-bed table's C-frame on casters,
``xlegs`` an ironing board's crossed legs), ``top`` (``wood``, ``steel``, ``laminate``, ``felt``),
``shape`` (``rect``, ``round``, ``oval``, ``taper``), ``top_t`` (metres), ``shelf`` (a lower shelf),
``skirt`` (a tablecloth to the floor), ``bookbox`` (a pupil's book box under the top), ``drawer``,
``pegboard`` (a tool board at the back), ``vise``, ``splash`` (a back splash), ``carrel`` (side and
back screens), ``mirror`` (a dressing table's mirror), ``tilt`` (degrees, a drafting top), ``game``
(``poker``, ``foosball``, ``air_hockey``), ``console`` (a mixing desk's fader field), ``casters``.
The top is an exact support region unless tilted.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, METAL, Style, circle, generator
from .parts import box_span, cylinder, frustum, rod, slab
from .shapes import BRIGHT, CHROME, MIRROR, RUBBER, STEEL, casters, grille, pick, tilted_box

__all__ = ["worktable"]


def _top_polygon(w: float, d: float, shape: str) -> list[tuple[float, float]]:
    if shape in ("round", "oval"):
        return circle(0.5, 48, sx=w, sz=d)
    if shape == "taper":  # an ironing board: a point at +X
        return [(-w / 2, -d / 2), (w * 0.22, -d / 2), (w / 2, 0.0), (w * 0.22, d / 2), (-w / 2, d / 2)]
    return [(-w / 2, -d / 2), (w / 2, -d / 2), (w / 2, d / 2), (-w / 2, d / 2)]


@generator(
    "worktable",
    keys=(
        "base",
        "top",
        "shape",
        "top_t",
        "shelf",
        "skirt",
        "bookbox",
        "drawer",
        "pegboard",
        "vise",
        "splash",
        "carrel",
        "mirror",
        "tilt",
        "game",
        "console",
        "casters",
    ),
)
def worktable(w, h, d, s: Style):
    """A table or desk: a top on legs, a frame, pedestals, trestles or panels, with work or game fittings."""
    base = str(s.get("base", "legs"))
    top_kind = str(s.get("top", "wood"))
    shape = str(s.get("shape", "rect"))
    game = str(s.get("game", "none"))
    wood = s.color("wood")
    frame = DARK if base in ("frame", "tstand", "cframe", "xlegs") else wood
    if s.get("frame_color"):
        frame = CHROME
    top_col = {"steel": STEEL, "laminate": s.accent("light"), "felt": (35, 110, 60, 255)}.get(top_kind, wood)
    parts: list[trimesh.Trimesh] = []
    # fittings that stand on the top shorten the table part
    y_top = h
    back_d = 0.0
    if s.flag("pegboard", False):
        y_top = min(h, max(0.75, h - 0.9))
        back_d = 0.03
    if s.flag("mirror", False):
        y_top = min(h, max(0.72, h * 0.55))
    if s.flag("carrel", False):
        y_top = min(h, 0.75)
    if s.flag("splash", False):
        y_top = h - 0.12
        back_d = 0.02
    if game == "foosball":
        y_top = h
    top_t = float(s.get("top_t", 0.03 if top_kind != "steel" else 0.035))
    top_t = min(top_t, y_top * 0.2)
    zt0 = -d / 2 + back_d
    tilt = float(s.get("tilt", 0.0))
    console = s.flag("console", False)
    poly = _top_polygon(w, d - back_d, shape)
    poly = [(x, z + back_d / 2) for x, z in poly]
    y_leg_top = y_top - top_t
    if game in ("poker", "air_hockey", "foosball"):
        y_leg_top = y_top - (0.12 if game != "foosball" else 0.25)
    # --- base
    leg = max(0.035, min(w, d) * 0.05)
    if base == "xlegs":
        y_leg_top = y_top - top_t
        for sz in (-1, 1):
            parts.append(rod((-w * 0.3, 0, sz * (d / 2 - 0.02)), (w * 0.15, y_leg_top, sz * 0.03), 0.012, frame, "leg"))
            parts.append(rod((w * 0.15, 0, sz * (d / 2 - 0.02)), (-w * 0.3, y_leg_top, sz * 0.03), 0.012, frame, "leg"))
            parts.append(
                box_span(
                    (-w * 0.32, 0, sz * (d / 2 - 0.02) - 0.015),
                    (-w * 0.28, 0.015, sz * (d / 2 - 0.02) + 0.015),
                    RUBBER,
                    "foot",
                )
            )
    elif base in ("pedestal", "double_pedestal"):
        xs = [0.0] if base == "pedestal" else [-w * 0.28, w * 0.28]
        br = min(w if base == "pedestal" else w * 0.4, d) * 0.3
        for x in xs:
            parts += [
                cylinder(max(0.05, br * 0.3), y_leg_top - 0.03, (x, 0.03, zt0 / 2 + back_d / 2), frame, "column", 16),
                frustum(br, br * 0.7, 0.03, (x, 0, zt0 / 2 + back_d / 2), frame, "foot", 32),
            ]
    elif base == "trestle":
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.15)
            parts += [
                box_span(
                    (x - 0.04, 0.06, -0.05 + back_d / 2), (x + 0.04, y_leg_top, 0.05 + back_d / 2), frame, "upright"
                ),
                box_span((x - 0.05, 0, -d / 2 + 0.05 + back_d), (x + 0.05, 0.06, d / 2 - 0.05), frame, "foot"),
                box_span(
                    (x - 0.04, y_leg_top - 0.05, -d / 2 + 0.08 + back_d),
                    (x + 0.04, y_leg_top, d / 2 - 0.08),
                    frame,
                    "cleat",
                ),
            ]
        parts.append(
            box_span(
                (-w / 2 + 0.15, y_leg_top * 0.35, -0.03 + back_d / 2),
                (w / 2 - 0.15, y_leg_top * 0.35 + 0.08, 0.03 + back_d / 2),
                frame,
                "stretcher",
            )
        )
    elif base == "panel":
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.06)
            parts.append(box_span((x - 0.025, 0, zt0 + 0.05), (x + 0.025, y_leg_top, d / 2 - 0.05), frame, "panel_leg"))
        parts.append(
            box_span(
                (-w / 2 + 0.085, y_leg_top * 0.45, zt0 + 0.08),
                (w / 2 - 0.085, y_leg_top - 0.02, zt0 + 0.1),
                frame,
                "modesty_panel",
            )
        )
    elif base == "tstand":
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.12)
            parts += [
                box_span((x - 0.04, 0, -d / 2 + 0.03 + back_d), (x + 0.04, 0.04, d / 2 - 0.03), frame, "foot"),
                box_span(
                    (x - 0.035, 0.04, -0.04 + back_d / 2),
                    (x + 0.035, y_leg_top * 0.55, 0.04 + back_d / 2),
                    frame,
                    "column",
                ),
                box_span(
                    (x - 0.028, y_leg_top * 0.55, -0.032 + back_d / 2),
                    (x + 0.028, y_leg_top - 0.02, 0.032 + back_d / 2),
                    CHROME,
                    "column_inner",
                ),
            ]
        parts.append(
            box_span(
                (-w / 2 + 0.12, y_leg_top - 0.06, -0.03 + back_d / 2),
                (w / 2 - 0.12, y_leg_top - 0.02, 0.03 + back_d / 2),
                frame,
                "beam",
            )
        )
        parts.append(
            box_span(
                (w / 2 - 0.3, y_leg_top - 0.02, d / 2 - 0.06),
                (w / 2 - 0.2, y_leg_top - 0.005, d / 2 - 0.01),
                (200, 200, 205, 255),
                "control",
            )
        )
    elif base == "cframe":
        y_leg_top = y_top - top_t
        xb1 = w * 0.15
        for sz in (-1, 1):
            z = sz * (d / 2 - 0.03)
            parts.append(box_span((-w / 2, 0.06, z - 0.025), (xb1, 0.09, z + 0.025), frame, "base_bar"))
            for x in (-w / 2 + 0.03, xb1 - 0.03):
                parts += [
                    cylinder(0.03, 0.03, (x, 0, z), RUBBER, "caster", 12),
                    box_span((x - 0.01, 0.03, z - 0.01), (x + 0.01, 0.06, z + 0.01), METAL, "caster_fork"),
                ]
        parts += [
            box_span((-w / 2, 0.06, -d / 2 + 0.055), (-w / 2 + 0.05, 0.09, d / 2 - 0.055), frame, "base_bar"),
            box_span((-w / 2 + 0.01, 0.09, -0.03), (-w / 2 + 0.05, y_leg_top, 0.03), frame, "column"),
        ]
    else:  # legs or frame
        inset = 0.02 if base == "frame" else min(0.05, min(w, d) * 0.06)
        lt = 0.03 if base == "frame" else leg
        zl0 = zt0 + inset
        if shape in ("round", "oval"):
            r = 0.5 / np.sqrt(2)
            xl, zl = w * r - lt, (d - back_d) * r - lt
            pts = [(sx * xl, sz * zl) for sx in (-1, 1) for sz in (-1, 1)]
        else:
            xl = w / 2 - inset - lt / 2
            pts = [(sx * xl, z) for sx in (-1, 1) for z in (zl0 + lt / 2, d / 2 - inset - lt / 2)]
        for x, z in pts:
            parts.append(box_span((x - lt / 2, 0, z - lt / 2), (x + lt / 2, y_leg_top, z + lt / 2), frame, "leg"))
        if base == "frame":
            for z in (zl0 + lt / 2, d / 2 - inset - lt / 2):
                parts.append(box_span((-xl, y_leg_top - 0.04, z - 0.012), (xl, y_leg_top, z + 0.012), frame, "rail"))
            parts.append(box_span((-xl, 0.12, -0.012 + back_d / 2), (xl, 0.15, 0.012 + back_d / 2), frame, "stretcher"))
    if s.flag("casters", False) and base not in ("cframe",):
        for p in casters(w, d, 0.02, inset=0.06):
            parts.append(p)
    # --- top
    if tilt > 0 and game == "none":
        tb = tilted_box(
            (w, top_t, d * 0.95),
            (0, y_top - top_t / 2 - np.sin(np.radians(tilt)) * d * 0.47, 0),
            tilt,
            (1, 0, 0),
            top_col,
            "top",
        )
        parts.append(tb)
        parts.append(
            box_span(
                (-w / 2, y_top - np.sin(np.radians(tilt)) * d * 0.95 - 0.02, d * 0.44),
                (w / 2, y_top - np.sin(np.radians(tilt)) * d * 0.95 + 0.01, d * 0.48),
                wood,
                "ledge",
            )
        )
    elif game == "none":
        cloth = s.accent("light")
        skirt = s.flag("skirt", False)
        parts.append(slab(poly, y_top - top_t, y_top, cloth if skirt else top_col, "top"))
        if skirt:
            g = 0.012
            yk = min(0.02, y_top * 0.05)
            parts += [
                box_span((-w / 2, yk, d / 2 - g), (w / 2, y_top - top_t, d / 2), cloth, "skirt"),
                box_span((-w / 2, yk, -d / 2), (w / 2, y_top - top_t, -d / 2 + g), cloth, "skirt"),
                box_span((-w / 2, yk, -d / 2 + g), (-w / 2 + g, y_top - top_t, d / 2 - g), cloth, "skirt"),
                box_span((w / 2 - g, yk, -d / 2 + g), (w / 2, y_top - top_t, d / 2 - g), cloth, "skirt"),
            ]
            for k in range(1, max(2, int(w / 0.25))):
                x = -w / 2 + w * k / max(2, int(w / 0.25))
                parts.append(
                    box_span((x - 0.01, yk, d / 2 - g - 0.006), (x + 0.01, y_top - top_t, d / 2 - g), cloth, "pleat")
                )
    # --- game tables
    if game == "poker":
        rail = 0.1
        parts += [
            slab(_top_polygon(w, d, "oval"), y_leg_top, y_top - 0.03, (70, 40, 25, 255), "rail"),
            slab(
                _top_polygon(w - 2 * rail, d - 2 * rail, "oval"),
                y_top - 0.03,
                y_top - 0.025,
                (35, 110, 60, 255),
                "felt",
            ),
        ]
        # the padded rail: a raised ring, drawn as segments around the felt
        n = 24
        for k in range(n):
            a0, a1 = 2 * np.pi * k / n, 2 * np.pi * (k + 1) / n
            p0 = ((w / 2 - rail / 2) * np.cos(a0), y_top - 0.02, (d / 2 - rail / 2) * np.sin(a0))
            p1 = ((w / 2 - rail / 2) * np.cos(a1), y_top - 0.02, (d / 2 - rail / 2) * np.sin(a1))
            parts.append(rod(p0, p1, 0.02, (30, 30, 32, 255), "cushion", 8))
    elif game == "air_hockey":
        parts += [
            box_span((-w / 2, y_leg_top, -d / 2), (w / 2, y_top - 0.04, d / 2), (40, 40, 120, 255), "body"),
            box_span(
                (-w / 2 + 0.05, y_top - 0.04, -d / 2 + 0.05),
                (w / 2 - 0.05, y_top - 0.035, d / 2 - 0.05),
                (240, 240, 245, 255),
                "playfield",
            ),
            box_span(
                (-0.004, y_top - 0.035, -d / 2 + 0.05), (0.004, y_top - 0.034, d / 2 - 0.05), BRIGHT[0], "centre_line"
            ),
        ]
        for sx in (-1, 1):
            parts += [
                box_span(
                    (sx * w / 2 - (0.05 if sx > 0 else 0), y_top - 0.04, -d / 2),
                    (sx * w / 2 + (0.05 if sx < 0 else 0), y_top, d / 2),
                    (40, 40, 120, 255),
                    "rail",
                ),
                cylinder(0.05, 0.06, (sx * (w / 2 - 0.2), y_top - 0.035, 0), BRIGHT[0 if sx < 0 else 1], "mallet", 16),
            ]
        for sz in (-1, 1):
            parts.append(
                box_span(
                    (-w / 2 + 0.05, y_top - 0.04, sz * d / 2 - (0.05 if sz > 0 else 0)),
                    (w / 2 - 0.05, y_top, sz * d / 2 + (0.05 if sz < 0 else 0)),
                    (40, 40, 120, 255),
                    "rail",
                )
            )
        parts.append(cylinder(0.04, 0.01, (0.1, y_top - 0.035, 0.1), DARK, "puck", 16))
    elif game == "foosball":
        yb0, yb1 = y_leg_top, y_top - 0.1
        parts += [
            box_span(
                (-w / 2 + 0.06, yb0, -d / 2 + 0.08),
                (w / 2 - 0.06, yb0 + 0.02, d / 2 - 0.08),
                (40, 140, 60, 255),
                "pitch",
            ),
            box_span((-w / 2 + 0.06, yb0, -d / 2 + 0.05), (w / 2 - 0.06, yb1, -d / 2 + 0.08), wood, "side"),
            box_span((-w / 2 + 0.06, yb0, d / 2 - 0.08), (w / 2 - 0.06, yb1, d / 2 - 0.05), wood, "side"),
            box_span((-w / 2 + 0.06, yb0, -d / 2 + 0.08), (-w / 2 + 0.09, yb1, d / 2 - 0.08), wood, "end"),
            box_span((w / 2 - 0.09, yb0, -d / 2 + 0.08), (w / 2 - 0.06, yb1, d / 2 - 0.08), wood, "end"),
        ]
        n_rods = 8
        for k in range(n_rods):
            x = -w / 2 + 0.15 + (w - 0.3) * k / (n_rods - 1)
            ry = yb1 - 0.05
            col = BRIGHT[0] if k % 2 == 0 else BRIGHT[1]
            parts += [
                rod((x, ry, -d / 2), (x, ry, d / 2), 0.008, CHROME, "rod", 8),
                rod((x, ry, d / 2 - 0.04), (x, ry, d / 2), 0.018, DARK, "grip", 8),
            ]
            nm = (1, 2, 3, 5, 5, 3, 2, 1)[k]
            for m in range(nm):
                z = -d / 2 + 0.08 + (d - 0.16) * (m + 0.5) / nm
                parts.append(
                    box_span((x - 0.012, yb0 + 0.03, z - 0.015), (x + 0.012, ry + 0.03, z + 0.015), col, "player")
                )
        for sx in (-1, 1):
            for sz in (-1, 1):
                x, z = sx * (w / 2 - 0.06), sz * (d / 2 - 0.05)
                parts.append(box_span((x - 0.04, 0, z - 0.04), (x + 0.04, yb0, z + 0.04), wood, "leg"))
    # --- desk fittings
    ty0 = y_top - top_t
    if s.flag("bookbox", False):
        parts.append(
            box_span(
                (-w / 2 + 0.05, ty0 - 0.12, zt0 + 0.05),
                (w / 2 - 0.05, ty0, d / 2 - 0.08),
                (120, 120, 125, 255),
                "book_box",
            )
        )
    if s.flag("drawer", False):
        dw = min(0.5, w * 0.4)
        parts += [
            box_span((-dw / 2, ty0 - 0.1, zt0 + 0.05), (dw / 2, ty0, d / 2 - 0.015), wood, "drawer"),
            box_span((-0.06, ty0 - 0.06, d / 2 - 0.015), (0.06, ty0 - 0.045, d / 2), METAL, "handle"),
        ]
    if s.flag("shelf", False) and base not in ("pedestal", "double_pedestal", "xlegs"):
        ix = w / 2 - 0.06
        parts.append(
            box_span(
                (-ix, 0.15, zt0 + 0.06), (ix, 0.17, d / 2 - 0.06), top_col if top_kind == "steel" else wood, "shelf"
            )
        )
    if s.flag("pegboard", False):
        pb = (205, 180, 140, 255)
        parts += [
            box_span((-w / 2, y_top, -d / 2), (w / 2, h, -d / 2 + 0.02), pb, "pegboard"),
            box_span((-w / 2, y_top - top_t, -d / 2), (w / 2, y_top, -d / 2 + back_d), wood, "rail"),
        ]
        zt = -d / 2 + 0.02
        for k in range(6):
            x = -w / 2 + 0.12 + (w - 0.24) * k / 5
            y = y_top + (h - y_top) * (0.35 + 0.3 * (k % 2))
            col = pick(s.rng, (RUBBER, BRIGHT[0], BRIGHT[4], CHROME))
            parts += [
                rod((x, y + 0.1, zt), (x, y + 0.1, zt + 0.04), 0.004, METAL, "peg"),
                box_span((x - 0.015, y - 0.12, zt + 0.01), (x + 0.015, y + 0.08, zt + 0.03), col, "tool"),
            ]
    if s.flag("vise", False):
        vx = w / 2 - 0.18
        parts += [
            box_span(
                (vx - 0.08, ty0 + top_t, d / 2 - 0.15),
                (vx + 0.08, y_top + 0.0 + 0.001, d / 2 - 0.02),
                (50, 90, 160, 255),
                "vise_base",
            )
        ]
        parts += [
            box_span(
                (vx - 0.08, y_top - 0.12, d / 2 - 0.03),
                (vx + 0.08, y_top - 0.01, d / 2),
                (50, 90, 160, 255),
                "vise_jaw",
            ),
            rod((vx, y_top - 0.07, d / 2 - 0.03), (vx, y_top - 0.07, d / 2 - 0.005), 0.008, CHROME, "vise_screw"),
        ]
    if s.flag("splash", False):
        parts.append(box_span((-w / 2, y_top, -d / 2), (w / 2, h, -d / 2 + back_d), top_col, "backsplash"))
    if s.flag("carrel", False):
        pc = s.accent("fabric")
        parts += [
            box_span((-w / 2, y_top, -d / 2), (-w / 2 + 0.025, h, d / 2 - 0.1), pc, "screen"),
            box_span((w / 2 - 0.025, y_top, -d / 2), (w / 2, h, d / 2 - 0.1), pc, "screen"),
            box_span((-w / 2 + 0.025, y_top, -d / 2), (w / 2 - 0.025, h, -d / 2 + 0.025), pc, "screen"),
            box_span(
                (-w / 2 + 0.025, h - 0.35, -d / 2 + 0.025), (w / 2 - 0.025, h - 0.33, -d / 2 + 0.3), wood, "shelf"
            ),
        ]
    if s.flag("mirror", False):
        parts += [
            box_span((-w * 0.3, y_top, -d / 2), (w * 0.3, h, -d / 2 + 0.03), wood, "mirror_frame"),
            box_span(
                (-w * 0.3 + 0.03, y_top + 0.03, -d / 2 + 0.03),
                (w * 0.3 - 0.03, h - 0.03, -d / 2 + 0.035),
                MIRROR,
                "mirror",
            ),
        ]
    if console:
        # a sloped fader field along the front part of the top, a meter bridge at the back
        fy = y_top
        parts.append(
            box_span((-w / 2 + 0.05, fy, -d / 2 + 0.05), (w / 2 - 0.05, fy + 0.12, -d / 2 + 0.2), DARK, "meter_bridge")
        )
        parts += grille(
            -w / 2 + 0.1,
            w / 2 - 0.1,
            fy + 0.03,
            fy + 0.1,
            -d / 2 + 0.2,
            -d / 2 + 0.205,
            1,
            (120, 200, 120, 255),
            name="meters",
        )
        n = max(8, int((w - 0.2) / 0.05))
        for k in range(n):
            x = -w / 2 + 0.1 + (w - 0.2) * (k + 0.5) / n
            parts += [
                box_span(
                    (x - 0.004, fy, -d / 2 + 0.4),
                    (x + 0.004, fy + 0.004, d / 2 - 0.08),
                    (20, 20, 20, 255),
                    "fader_slot",
                ),
                box_span(
                    (x - 0.012, fy, 0.1 + 0.08 * np.sin(k)),
                    (x + 0.012, fy + 0.025, 0.13 + 0.08 * np.sin(k)),
                    (230, 230, 230, 255),
                    "fader",
                ),
            ]
        for k in range(n):
            x = -w / 2 + 0.1 + (w - 0.2) * (k + 0.5) / n
            for j in range(3):
                parts.append(
                    cylinder(0.008, 0.015, (x, fy, -d / 2 + 0.24 + 0.05 * j), (200, 60 + 60 * j, 60, 255), "knob", 8)
                )
    return parts, []

"""Shape families of wall objects (back on the wall at -Z, facing +Z): ``wall_board`` (boards and frames)
and ``wall_device`` (things mounted on a wall).

``wall_board`` parameters: ``surface`` (``chalk``, ``cork``, ``smart``, ``pegboard``, ``menu``, ``map``,
``calendar``, ``eye_chart``, ``acoustic``, ``lightbox``, ``roller`` a projection screen, ``tapestry``,
``neon``, ``exit``, ``dartboard``, ``barber_pole``), ``frame`` (``wood``, ``metal``, ``none``).

``wall_device`` parameters: ``form`` (``extinguisher``, ``first_aid``, ``dispenser``, ``towel_dispenser``,
``hand_dryer``, ``thermostat``, ``range_hood``, ``split_ac``, ``towel_warmer``, ``spice_rack``,
``medicine_cabinet``, ``electrical_panel``, ``alarm``, ``key_box``).
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, METAL, Style, generator
from .parts import box_span, cylinder, cylinder_z, ellipsoid, frame_bars, lathe, rod
from .shapes import (
    BLACK,
    BRIGHT,
    CHROME,
    CLEAR,
    CORK,
    GREEN,
    LIT,
    MIRROR,
    PAPER,
    RED,
    SCREEN,
    STEEL,
    WHITE_C,
    cross,
    grille,
    hull,
    knobs,
    pick,
    text_lines,
    tilted_box,
    tube_loop,
)

__all__ = ["wall_board", "wall_device"]


@generator("wall_board", keys=("surface", "frame"))
def wall_board(w, h, d, s: Style):
    """A board on the wall: chalkboard, cork board, interactive display, pegboard, menu, map, chart, screen..."""
    surface = str(s.get("surface", "chalk"))
    frame_kind = str(s.get("frame", "wood"))
    frame = s.color("wood") if frame_kind == "wood" else (CHROME if frame_kind == "metal" else DARK)
    rng = s.rng
    z0, z1 = -d / 2, d / 2
    parts: list[trimesh.Trimesh] = []
    if surface == "dartboard":
        r = min(w, h) / 2
        cy = h / 2
        parts.append(cylinder_z(r, z0, z0 + d * 0.6, (0, cy), BLACK, "board", 40))
        rings = (
            (0.8, (230, 220, 190, 255)),
            (0.62, (30, 30, 30, 255)),
            (0.42, (230, 220, 190, 255)),
            (0.22, (40, 130, 60, 255)),
            (0.12, (200, 40, 40, 255)),
            (0.05, (40, 130, 60, 255)),
        )
        for k, (f, col) in enumerate(rings):
            parts.append(
                cylinder_z(
                    r * f, z0 + d * 0.6 + k * 0.001, z0 + d * 0.6 + (k + 1) * 0.001 + 0.001, (0, cy), col, "ring", 40
                )
            )
        for k in range(10):
            a = np.pi * k / 10
            parts.append(
                tilted_box((r * 1.6, 0.004, 0.002), (0, cy, z1 - 0.002), np.degrees(a), (0, 0, 1), CHROME, "wire")
            )
        for k in range(2):
            parts.append(rod((0.03 * k, cy + 0.05, z1 - 0.02), (0.03 * k, cy + 0.05, z1), 0.003, RED, "dart"))
        return parts, []
    if surface == "barber_pole":
        r = min(w, d) / 2 * 0.8
        parts += [
            cylinder(r * 1.1, 0.05, (0, 0, 0), CHROME, "base_cap", 20),
            cylinder(r, h - 0.14, (0, 0.05, 0), (245, 245, 245, 255), "pole", 24),
            lathe(
                [(0, 0), (r * 1.1, 0), (r * 1.0, 0.05), (r * 0.6, 0.08), (0, 0.09)],
                (0, h - 0.09, 0),
                CHROME,
                "top_cap",
                20,
            ),
            box_span((-0.03, h * 0.45, -d / 2), (0.03, h * 0.55, -r), CHROME, "bracket"),
        ]
        n = 36
        for k in range(n):
            t0, t1 = k / n, (k + 1) / n
            for j, col in enumerate((RED, (40, 70, 170, 255))):
                a0 = 2 * np.pi * (t0 * 3 + j * 0.5)
                a1 = 2 * np.pi * (t1 * 3 + j * 0.5)
                y0, y1 = 0.07 + (h - 0.18) * t0, 0.07 + (h - 0.18) * t1
                parts.append(
                    rod(
                        (r * np.cos(a0), y0, r * np.sin(a0)),
                        (r * np.cos(a1), y1, r * np.sin(a1)),
                        0.012,
                        col,
                        "stripe",
                        6,
                    )
                )
        return parts, []
    bar = min(0.04, min(w, h) * 0.06) if frame_kind != "none" else 0.0
    if bar:
        parts += frame_bars(w, h, z0, z1, bar, frame)
    x0, x1, y0, y1 = -w / 2 + bar, w / 2 - bar, bar, h - bar
    zs = z1 - min(0.008, d * 0.3)  # the face of the board
    back_col = {
        "chalk": (40, 75, 55, 255),
        "cork": CORK,
        "smart": BLACK,
        "pegboard": (210, 185, 145, 255),
        "menu": (25, 25, 28, 255),
        "map": (150, 195, 225, 255),
        "calendar": PAPER,
        "eye_chart": PAPER,
        "acoustic": (60, 60, 70, 255),
        "lightbox": (245, 248, 255, 255),
        "roller": PAPER,
        "tapestry": s.color("fabric"),
        "neon": (30, 30, 35, 255),
        "exit": GREEN,
    }.get(surface, PAPER)
    if surface not in ("roller", "tapestry", "neon", "acoustic"):
        parts.append(box_span((x0, y0, z0), (x1, y1, zs), back_col, "surface"))
    if surface == "chalk":
        parts += text_lines(
            x0 + 0.08,
            x1 - w * 0.3,
            y0 + (y1 - y0) * 0.35,
            y1 - 0.08,
            zs,
            4,
            (235, 235, 230, 255),
            rng,
            0.001,
            "chalk_writing",
        )
        parts.append(box_span((x0, 0.0, z0), (x1, bar * 0.5, z1), frame, "tray"))
        for k in range(3):
            parts.append(
                box_span(
                    (x0 + 0.2 + 0.06 * k, bar * 0.5, z1 - 0.02),
                    (x0 + 0.25 + 0.06 * k, bar * 0.5 + 0.01, z1 - 0.01),
                    (245, 245, 240, 255),
                    "chalk",
                )
            )
    elif surface == "cork":
        for k in range(7):
            pw, ph = float(rng.uniform(0.1, 0.22)), float(rng.uniform(0.1, 0.25))
            px = float(rng.uniform(x0 + 0.02, x1 - pw - 0.02))
            py = float(rng.uniform(y0 + 0.02, y1 - ph - 0.02))
            parts.append(
                tilted_box(
                    (pw, ph, 0.002),
                    (px + pw / 2, py + ph / 2, zs + 0.001 + 0.0005 * k),
                    float(rng.uniform(-6, 6)),
                    (0, 0, 1),
                    pick(rng, (PAPER, (250, 240, 140, 255), (250, 200, 200, 255), (200, 230, 250, 255))),
                    "note",
                )
            )
            parts.append(
                cylinder_z(
                    0.006, zs + 0.002, zs + 0.012, (px + pw / 2, py + ph - 0.02), pick(rng, BRIGHT[:6]), "pin", 8
                )
            )
    elif surface == "smart":
        parts += [
            box_span((x0 + 0.03, y0 + 0.03, zs), (x1 - 0.03, y1 - 0.03, zs + 0.002), SCREEN, "display"),
            box_span((x0 + 0.1, y0 + 0.1, zs + 0.002), (x0 + (x1 - x0) * 0.45, y1 - 0.15, zs + 0.003), LIT, "content"),
            box_span((x0, -0.0, z0), (x1, min(0.06, bar + 0.04), z1), DARK, "pen_tray"),
        ]
        parts += text_lines(
            x0 + (x1 - x0) * 0.52, x1 - 0.1, y0 + 0.15, y1 - 0.15, zs + 0.002, 5, (230, 230, 235, 255), rng, 0.001
        )
    elif surface == "pegboard":
        nx, ny = max(4, int((x1 - x0) / 0.05)), max(4, int((y1 - y0) / 0.05))
        for i in range(0, nx, 2):
            for j in range(0, ny, 2):
                px = x0 + (x1 - x0) * (i + 0.5) / nx
                py = y0 + (y1 - y0) * (j + 0.5) / ny
                parts.append(
                    box_span((px - 0.003, py - 0.003, zs), (px + 0.003, py + 0.003, zs + 0.0005), DARK, "hole")
                )
        for k in range(7):
            tx = x0 + (x1 - x0) * (k + 0.5) / 7
            ty = y0 + (y1 - y0) * float(rng.uniform(0.35, 0.75))
            col = pick(rng, (RED, (230, 120, 30, 255), BLACK, CHROME, (40, 90, 170, 255)))
            parts += [
                rod((tx, ty + 0.1, zs), (tx, ty + 0.1, min(z1 + 0.0, zs + 0.04)), 0.003, METAL, "peg"),
                box_span((tx - 0.015, ty - 0.15, zs + 0.01), (tx + 0.015, ty + 0.08, zs + 0.03), col, "tool"),
            ]
    elif surface == "menu":
        cols = 2 if w > 0.9 else 1
        cw = (x1 - x0) / cols
        parts.append(
            box_span((x0 + 0.04, y1 - 0.12, zs), (x1 - 0.04, y1 - 0.04, zs + 0.002), s.accent("plastic"), "header")
        )
        for c in range(cols):
            parts += text_lines(
                x0 + c * cw + 0.05,
                x0 + (c + 1) * cw - 0.05,
                y0 + 0.05,
                y1 - 0.16,
                zs,
                8,
                (240, 240, 235, 255),
                rng,
                0.002,
            )
    elif surface == "map":
        for _ in range(6):
            bw, bh = (x1 - x0) * float(rng.uniform(0.12, 0.25)), (y1 - y0) * float(rng.uniform(0.15, 0.35))
            bx = float(rng.uniform(x0 + bw / 2, x1 - bw / 2))
            by = float(rng.uniform(y0 + bh / 2, y1 - bh / 2))
            parts.append(
                ellipsoid(
                    (bw / 2, bh / 2, 0.002),
                    (bx, by, zs + 0.001),
                    pick(rng, ((120, 170, 90, 255), (200, 180, 120, 255), (150, 190, 100, 255))),
                    "land",
                    1,
                )
            )
        for k in range(1, 4):
            parts.append(
                box_span(
                    (x0, y0 + (y1 - y0) * k / 4 - 0.001, zs + 0.003),
                    (x1, y0 + (y1 - y0) * k / 4 + 0.001, zs + 0.004),
                    (90, 120, 150, 255),
                    "grid",
                )
            )
    elif surface == "calendar":
        parts.append(box_span((x0, y1 - (y1 - y0) * 0.4, zs), (x1, y1, zs + 0.001), s.accent("paper"), "picture"))
        for i in range(8):
            x = x0 + (x1 - x0) * i / 7
            parts.append(
                box_span((x - 0.001, y0 + 0.02, zs), (x + 0.001, y1 - (y1 - y0) * 0.42, zs + 0.001), DARK, "grid")
            )
        for j in range(6):
            y = y0 + 0.02 + (y1 - (y1 - y0) * 0.42 - y0 - 0.02) * j / 5
            parts.append(box_span((x0, y - 0.001, zs), (x1, y + 0.001, zs + 0.001), DARK, "grid"))
    elif surface == "eye_chart":
        rows = 8
        for r in range(rows):
            size = (y1 - y0) * 0.09 * (1 - r / (rows + 2))
            n = r + 1
            yr = y1 - 0.05 - (y1 - y0 - 0.1) * (r + 0.5) / rows
            for k in range(n):
                xr = (k - (n - 1) / 2) * size * 1.6
                if abs(xr) + size / 2 > (x1 - x0) / 2:
                    continue
                parts.append(
                    box_span(
                        (xr - size / 2, yr - size / 2, zs), (xr + size / 2, yr + size / 2, zs + 0.001), BLACK, "letter"
                    )
                )
    elif surface == "acoustic":
        nx, ny = max(1, round(w / 0.6)), max(1, round(h / 0.6))
        for i in range(nx):
            for j in range(ny):
                ax0, ax1 = -w / 2 + w * i / nx + 0.005, -w / 2 + w * (i + 1) / nx - 0.005
                ay0, ay1 = h * j / ny + 0.005, h * (j + 1) / ny - 0.005
                col = s.accent("fabric") if (i + j) % 2 else s.color("fabric")
                parts += [
                    box_span((ax0, ay0, z0), (ax1, ay1, z1 - 0.01), col, "panel"),
                    box_span((ax0 + 0.02, ay0 + 0.02, z1 - 0.01), (ax1 - 0.02, ay1 - 0.02, z1), col, "face"),
                ]
    elif surface == "lightbox":
        for k in range(2):
            fx0 = x0 + 0.04 + (x1 - x0) * k / 2
            fx1 = fx0 + (x1 - x0) / 2 - 0.08
            parts += [
                box_span((fx0, y0 + 0.05, zs), (fx1, y1 - 0.05, zs + 0.001), (40, 45, 55, 255), "film"),
                box_span(
                    ((fx0 + fx1) / 2 - 0.02, y0 + 0.1, zs + 0.001),
                    ((fx0 + fx1) / 2 + 0.02, y1 - 0.1, zs + 0.002),
                    (210, 215, 220, 255),
                    "bone",
                ),
            ]
    elif surface == "roller":
        case_h = 0.1
        parts += [
            rod(
                (-w / 2, h - case_h / 2, 0),
                (w / 2, h - case_h / 2, 0),
                min(case_h, d) / 2,
                (230, 230, 232, 255),
                "case",
                16,
            ),
            box_span((-w / 2 + 0.05, 0.05, -0.005), (w / 2 - 0.05, h - case_h, 0.003), PAPER, "screen"),
            box_span(
                (-w / 2 + 0.05, 0.05, -0.003),
                (w / 2 - 0.05, h - case_h - 0.04, 0.004),
                (245, 245, 248, 255),
                "viewing_area",
            ),
            box_span((-w / 2 + 0.05, 0.02, -0.012), (w / 2 - 0.05, 0.05, 0.012), BLACK, "bottom_bar"),
            rod((0.0, 0.02, 0.0), (0.0, 0.0, 0.0), 0.004, BLACK, "pull_cord"),
        ]
        for x in (-w / 2 + 0.05, w / 2 - 0.05):
            parts.append(box_span((x - 0.002, 0.05, -0.0055), (x + 0.002, h - case_h, 0.0035), BLACK, "border"))
    elif surface == "tapestry":
        parts += [
            rod((-w / 2, h - 0.02, 0), (w / 2, h - 0.02, 0), min(0.02, d / 2), s.accent("wood"), "rod", 10),
            box_span((-w / 2 + 0.04, 0.06, -0.006), (w / 2 - 0.04, h - 0.04, 0.006), back_col, "fabric"),
        ]
        for k in range(5):
            y = 0.1 + (h - 0.2) * k / 5
            parts.append(
                box_span(
                    (-w / 2 + 0.06, y, 0.006),
                    (w / 2 - 0.06, y + (h - 0.2) / 12, 0.008),
                    pick(rng, BRIGHT[:6]),
                    "pattern",
                )
            )
        n = max(6, int(w / 0.04))
        for k in range(n):
            x = -w / 2 + 0.05 + (w - 0.1) * (k + 0.5) / n
            parts.append(box_span((x - 0.005, 0.0, -0.003), (x + 0.005, 0.06, 0.003), back_col, "fringe"))
    elif surface == "neon":
        parts.append(box_span((x0, y0, z0), (x1, y1, z0 + 0.01), (200, 210, 220, 60), "backing"))
        col = pick(rng, ((255, 60, 160, 255), (60, 220, 255, 255), (255, 200, 60, 255), (120, 255, 120, 255)))
        n_letters = max(2, int((x1 - x0) / 0.25))
        lw = (x1 - x0 - 0.1) / n_letters
        for k in range(n_letters):
            lx = x0 + 0.05 + k * lw
            pts = [
                (lx + lw * 0.1, y0 + (y1 - y0) * 0.2, z1 - 0.02),
                (lx + lw * 0.3, y1 - (y1 - y0) * 0.2, z1 - 0.02),
                (lx + lw * 0.55, y0 + (y1 - y0) * (0.3 + 0.3 * (k % 2)), z1 - 0.02),
                (lx + lw * 0.8, y1 - (y1 - y0) * 0.25, z1 - 0.02),
            ]
            parts += tube_loop(pts, 0.012, col, "neon_tube")
    elif surface == "exit":
        parts.append(box_span((x0, y0, z0), (x1, y1, zs), GREEN, "surface"))
        m = (x1 - x0) * 0.15
        cx, cy = x0 + (x1 - x0) * 0.28, (y0 + y1) / 2
        parts += [
            ellipsoid((m * 0.25, m * 0.25, 0.002), (cx, cy + m * 0.9, zs + 0.001), WHITE_C, "head", 1),
            tilted_box((m * 0.3, m * 1.1, 0.002), (cx, cy + 0.1 * m, zs + 0.001), -20, (0, 0, 1), WHITE_C, "body"),
            tilted_box(
                (m * 0.25, m * 0.9, 0.002), (cx - m * 0.3, cy - m * 0.7, zs + 0.001), -35, (0, 0, 1), WHITE_C, "leg"
            ),
            tilted_box(
                (m * 0.25, m * 0.9, 0.002), (cx + m * 0.35, cy - m * 0.6, zs + 0.001), 40, (0, 0, 1), WHITE_C, "leg"
            ),
            box_span((x0 + (x1 - x0) * 0.5, cy - 0.01, zs), (x1 - 0.05, cy + 0.01, zs + 0.002), WHITE_C, "arrow"),
        ]
        parts.append(
            tilted_box((0.05, 0.02, 0.002), (x1 - 0.06, cy + 0.012, zs + 0.001), -40, (0, 0, 1), WHITE_C, "arrow_head")
        )
        parts.append(
            tilted_box((0.05, 0.02, 0.002), (x1 - 0.06, cy - 0.012, zs + 0.001), 40, (0, 0, 1), WHITE_C, "arrow_head")
        )
    return parts, []


@generator("wall_device", keys=("form",))
def wall_device(w, h, d, s: Style):
    """A device mounted on the wall: extinguisher, first-aid box, dispensers, hand dryer, cooker hood, split AC..."""
    form = str(s.get("form", "extinguisher"))
    z0, z1 = -d / 2, d / 2
    parts: list[trimesh.Trimesh] = []
    if form == "extinguisher":
        r = min(w, d) / 2 * 0.8
        parts += [
            box_span((-0.04, h * 0.55, z0), (0.04, h * 0.75, z0 + 0.02), DARK, "bracket"),
            lathe(
                [(0, 0), (r, 0), (r, h * 0.72), (r * 0.6, h * 0.8), (0, h * 0.8)],
                (0, 0, z0 + 0.02 + r),
                RED,
                "cylinder",
                24,
            ),
            cylinder(r * 0.3, h * 0.08, (0, h * 0.8, z0 + 0.02 + r), (40, 40, 40, 255), "valve", 12),
            box_span(
                (-r * 0.8, h * 0.88, z0 + 0.02 + r - 0.015), (r * 0.4, h * 0.92, z0 + 0.02 + r + 0.015), BLACK, "lever"
            ),
            box_span((-r * 0.7, h * 0.3, z1 - 0.004), (r * 0.7, h * 0.5, z1 - 0.001), PAPER, "label"),
        ]
        parts += tube_loop(
            [(r * 0.3, h * 0.85, z0 + 0.02 + r), (r + 0.01, h * 0.7, z1 - 0.015), (r + 0.01, h * 0.2, z1 - 0.015)],
            0.008,
            BLACK,
            "hose",
        )
        return parts, []
    if form == "first_aid":
        parts += [
            box_span((-w / 2, 0, z0), (w / 2, h, z1 - 0.01), (245, 245, 245, 255), "box"),
            box_span(
                (-w / 2 + 0.005, 0.005, z1 - 0.01), (w / 2 - 0.005, h - 0.005, z1 - 0.004), (240, 240, 240, 255), "door"
            ),
        ]
        parts += cross(0, h / 2, z1 - 0.004, min(w, h) * 0.5, 0.004, GREEN if s.get("cross") == "green" else RED)
        return parts, []
    if form in ("dispenser", "towel_dispenser"):
        col = (240, 240, 240, 255) if not s.get("color") else s.color("plastic")
        parts += [
            box_span((-w / 2, h * 0.15, z0), (w / 2, h, z1 - 0.003), col, "body"),
            box_span(
                (-w / 2 + 0.01, h * 0.6, z1 - 0.003),
                (w / 2 - 0.01, h * 0.9, z1 - 0.001),
                (180, 200, 220, 255),
                "window",
            ),
        ]
        if form == "dispenser":
            parts += [
                box_span((-w * 0.3, h * 0.15, z1 - 0.03), (w * 0.3, h * 0.3, z1), DARK, "push"),
                box_span((-0.01, 0.0, 0.0), (0.01, h * 0.15, 0.02), DARK, "nozzle"),
            ]
        else:
            parts += [
                box_span((-w / 2 + 0.03, h * 0.12, z0 + 0.02), (w / 2 - 0.03, h * 0.17, z1 - 0.02), DARK, "slot"),
                box_span((-w * 0.3, 0.0, z1 - 0.03), (w * 0.3, h * 0.15, z1 - 0.028), PAPER, "towel"),
            ]
        return parts, []
    if form == "hand_dryer":
        parts += [
            box_span((-w / 2, h * 0.3, z0), (w / 2, h, z0 + d * 0.6), (230, 230, 232, 255), "body"),
            lathe(
                [(0, 0), (w / 2, 0), (w / 2, h * 0.5), (0, h * 0.5)],
                (0, h * 0.3, z0 + d * 0.45),
                (230, 230, 232, 255),
                "bulge",
                24,
                (1.0, (d * 0.55) / w),
            ),
            rod((0, h * 0.35, z1 - d * 0.3), (0, 0.02, z1 - 0.02), min(w, d) * 0.15, CHROME, "nozzle"),
        ]
        return parts, []
    if form == "thermostat":
        parts += [
            box_span((-w / 2, 0, z0), (w / 2, h, z1 - 0.005), (240, 240, 238, 255), "body"),
            box_span((-w * 0.35, h * 0.45, z1 - 0.005), (w * 0.35, h * 0.8, z1), LIT, "display"),
            cylinder_z(min(w, h) * 0.12, z1 - 0.005, z1, (0, h * 0.25), (200, 200, 200, 255), "button"),
        ]
        return parts, []
    if form == "range_hood":
        c = STEEL if not s.get("color") else s.color("metal")
        hood_h = h * 0.35
        cw, cd = w * 0.36, d * 0.45
        parts.append(
            hull(
                [
                    (-w / 2, 0.03, z0),
                    (w / 2, 0.03, z0),
                    (-w / 2, 0.03, z1),
                    (w / 2, 0.03, z1),
                    (-cw / 2, hood_h, z0),
                    (cw / 2, hood_h, z0),
                    (-cw / 2, hood_h, z0 + cd),
                    (cw / 2, hood_h, z0 + cd),
                ],
                c,
                "canopy",
            )
        )
        parts += [
            box_span((-w * 0.18, hood_h, z0), (w * 0.18, h, z0 + d * 0.45), c, "chimney"),
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.03, d / 2), c, "rim"),
            box_span((-w * 0.4, 0.002, -d * 0.4), (w * 0.4, 0.004, d * 0.4), (90, 90, 95, 255), "filter"),
        ]
        parts += knobs(-w * 0.3, w * 0.3, 0.015, z1, 4, 0.008, DARK, 0.004)
        return parts, []
    if form == "split_ac":
        c = (245, 245, 243, 255)
        parts += [
            box_span((-w / 2, h * 0.25, z0), (w / 2, h, z1), c, "body"),
            tilted_box((w, h * 0.3, d * 0.5), (0, h * 0.2, z0 + d * 0.35), 30, (1, 0, 0), c, "lower_lip"),
            box_span(
                (-w / 2 + 0.02, h * 0.15, z1 - d * 0.3),
                (w / 2 - 0.02, h * 0.25, z1 - d * 0.25),
                (90, 90, 95, 255),
                "louvre",
            ),
            box_span((w * 0.3, h * 0.55, z1 - 0.002), (w * 0.4, h * 0.65, z1), (60, 200, 240, 255), "led"),
        ]
        parts += grille(-w / 2 + 0.03, w / 2 - 0.03, h * 0.98, h, z0 + 0.02, z1 - 0.02, 1, c)
        return parts, []
    if form == "towel_warmer":
        c = CHROME if not s.get("color") else s.color("metal")
        for x in (-w / 2 + 0.02, w / 2 - 0.02):
            parts += [
                cylinder(0.02, h, (x, 0, 0), c, "rail_upright", 12),
                box_span((x - 0.015, h * 0.2, z0), (x + 0.015, h * 0.24, -0.01), c, "wall_mount"),
                box_span((x - 0.015, h * 0.8, z0), (x + 0.015, h * 0.84, -0.01), c, "wall_mount"),
            ]
        n = max(4, int(h / 0.08))
        for k in range(n):
            y = 0.05 + (h - 0.1) * k / (n - 1)
            parts.append(rod((-w / 2 + 0.02, y, 0), (w / 2 - 0.02, y, 0), 0.011, c, "bar", 10))
        parts.append(box_span((-w * 0.35, h * 0.45, 0.015), (w * 0.35, h * 0.75, 0.025), s.accent("fabric"), "towel"))
        return parts, []
    if form == "spice_rack":
        wood = s.color("wood")
        parts += [
            box_span((-w / 2, 0, z0), (w / 2, h, z0 + 0.01), wood, "back"),
            box_span((-w / 2, 0, z0), (-w / 2 + 0.015, h, z1), wood, "side"),
            box_span((w / 2 - 0.015, 0, z0), (w / 2, h, z1), wood, "side"),
        ]
        levels = max(1, round(h / 0.15))
        for k in range(levels):
            y = h * k / levels
            parts += [
                box_span((-w / 2 + 0.015, y, z0 + 0.01), (w / 2 - 0.015, y + 0.012, z1), wood, "shelf"),
                box_span((-w / 2 + 0.015, y + 0.04, z1 - 0.008), (w / 2 - 0.015, y + 0.05, z1), wood, "rail"),
            ]
            n = max(2, int((w - 0.05) / 0.05))
            for j in range(n):
                x = -w / 2 + 0.03 + (w - 0.06) * (j + 0.5) / n
                parts += [
                    cylinder(
                        0.018, min(0.09, h / levels - 0.03), (x, y + 0.012, (z0 + z1) / 2 + 0.003), CLEAR, "jar", 10
                    ),
                    cylinder(
                        0.019,
                        0.015,
                        (x, y + 0.012 + min(0.09, h / levels - 0.03) - 0.001, (z0 + z1) / 2 + 0.003),
                        pick(s.rng, BRIGHT),
                        "lid",
                        10,
                    ),
                ]
        return parts, []
    if form == "medicine_cabinet":
        parts += [
            box_span((-w / 2, 0, z0), (w / 2, h, z1 - 0.02), (240, 240, 240, 255), "body"),
            box_span(
                (-w / 2 + 0.005, 0.005, z1 - 0.02), (w / 2 - 0.005, h - 0.005, z1 - 0.005), (235, 235, 235, 255), "door"
            ),
            box_span((-w / 2 + 0.03, 0.03, z1 - 0.005), (w / 2 - 0.03, h - 0.03, z1), MIRROR, "mirror"),
            box_span((w / 2 - 0.02, h * 0.4, z1 - 0.005), (w / 2 - 0.01, h * 0.6, z1), CHROME, "pull"),
        ]
        return parts, []
    if form == "electrical_panel":
        parts += [
            box_span((-w / 2, 0, z0), (w / 2, h, z1 - 0.01), (200, 200, 205, 255), "box"),
            box_span(
                (-w / 2 + 0.01, 0.01, z1 - 0.01), (w / 2 - 0.01, h - 0.01, z1 - 0.005), (215, 215, 218, 255), "door"
            ),
            box_span((w / 2 - 0.04, h * 0.45, z1 - 0.005), (w / 2 - 0.025, h * 0.55, z1), DARK, "latch"),
            box_span((-w * 0.15, h * 0.8, z1 - 0.005), (w * 0.15, h * 0.9, z1 - 0.004), (250, 220, 40, 255), "warning"),
        ]
        return parts, []
    if form == "alarm":
        parts += [
            box_span((-w / 2, 0, z0), (w / 2, h, z1 - 0.01), RED, "box"),
            box_span((-w * 0.3, h * 0.3, z1 - 0.01), (w * 0.3, h * 0.7, z1), PAPER, "glass"),
            box_span((-w * 0.35, h * 0.78, z1 - 0.01), (w * 0.35, h * 0.9, z1 - 0.008), PAPER, "label"),
        ]
        return parts, []
    # key box
    parts += [
        box_span((-w / 2, 0, z0), (w / 2, h, z1 - 0.015), s.color("wood"), "box"),
        box_span((-w / 2 + 0.01, 0.01, z1 - 0.015), (w / 2 - 0.01, h - 0.01, z1 - 0.008), CLEAR, "door"),
    ]
    for k in range(6):
        x = -w / 2 + 0.04 + (w - 0.08) * (k % 3) / 2
        y = h * (0.7 if k < 3 else 0.35)
        parts += [
            rod((x, y, z0 + 0.005), (x, y, z0 + 0.03), 0.003, METAL, "hook"),
            box_span((x - 0.008, y - 0.06, z0 + 0.02), (x + 0.008, y - 0.005, z0 + 0.025), pick(s.rng, BRIGHT), "key"),
        ]
    return parts, []

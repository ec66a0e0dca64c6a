"""Shape family ``ceiling_fixture``: things fixed to the ceiling (their top at ``h`` touches it).

Parameters: ``form`` (``panel`` a recessed LED panel, ``track`` a track with spotlights, ``smoke_detector``,
``dome_camera``, ``surgical`` an operating light on an arm, ``pot_rack`` a hanging rack with pans,
``mobile`` a baby's mobile, ``projector`` a ceiling-mounted projector, ``lantern`` a paper lantern,
``bag`` a punching bag on a chain, ``sign`` a hanging sign, ``speaker`` a ceiling speaker, ``sprinkler``).
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import BULB, DARK, METAL, Style, generator
from .parts import box_span, cylinder, cylinder_z, ellipsoid, frustum, lathe, rod
from .shapes import BLACK, CHROME, PAPER, STEEL, blob, grille, pick, text_lines

__all__ = ["ceiling_fixture"]


@generator("ceiling_fixture", keys=("form",))
def ceiling_fixture(w, h, d, s: Style):
    """Ceiling fixtures: LED panels, track lights, detectors, cameras, surgical lights, pot racks, mobiles..."""
    form = str(s.get("form", "panel"))
    rng = s.rng
    parts: list[trimesh.Trimesh] = []
    if form == "panel":
        parts += [
            box_span((-w / 2, 0.002, -d / 2), (w / 2, h, d / 2), (235, 235, 235, 255), "frame"),
            box_span(
                (-w / 2 + 0.02, 0.0, -d / 2 + 0.02),
                (w / 2 - 0.02, 0.002, d / 2 - 0.02),
                (255, 252, 235, 255),
                "diffuser",
            ),
        ]
        return parts, []
    if form == "track":
        parts.append(box_span((-w / 2, h - 0.03, -0.02), (w / 2, h, 0.02), BLACK, "track"))
        n = max(2, int(w / 0.35))
        for k in range(n):
            x = -w / 2 + w * (k + 0.5) / n
            a = (-1) ** k * 0.35
            parts += [rod((x, h - 0.03, 0), (x, h - 0.08, 0), 0.008, BLACK, "stem", 6)]
            head = frustum(0.035, 0.045, 0.12, (0, 0, 0), BLACK, "spot", 16)
            head.apply_transform(trimesh.transformations.rotation_matrix(np.pi + a, [1, 0, 0]))
            head.apply_translation([x, h - 0.08, 0])
            parts.append(head)
        return parts, []
    if form == "smoke_detector":
        r = min(w, d) / 2
        parts += [
            lathe(
                [(0, 0.004), (r * 0.8, 0.004), (r, h * 0.6), (r, h), (0, h)],
                (0, 0, 0),
                (245, 245, 243, 255),
                "body",
                28,
            ),
            cylinder(r * 0.05, 0.004, (r * 0.5, 0.0, 0), (200, 40, 40, 255), "led", 8),
        ]
        return parts, []
    if form == "dome_camera":
        r = min(w, d) / 2
        parts += [
            cylinder(r, h * 0.25, (0, h * 0.75, 0), (240, 240, 240, 255), "base", 24),
            lathe(
                [(0, 0), (r * 0.5, 0.01), (r * 0.85, h * 0.4), (r * 0.9, h * 0.75), (0, h * 0.75)],
                (0, 0, 0),
                (40, 40, 45, 200),
                "dome",
                24,
            ),
            ellipsoid((r * 0.25, r * 0.25, r * 0.25), (0, h * 0.35, r * 0.2), BLACK, "lens", 1),
        ]
        return parts, []
    if form == "surgical":
        parts += [
            cylinder(0.1, 0.05, (0, h - 0.05, 0), (230, 230, 232, 255), "mount", 20),
            rod((0, h - 0.05, 0), (0, h * 0.6, 0), 0.025, (230, 230, 232, 255), "drop_tube"),
            rod((0, h * 0.6, 0), (w * 0.3, h * 0.45, 0), 0.02, (230, 230, 232, 255), "arm"),
            rod((0, h * 0.6, 0), (-w * 0.3, h * 0.4, d * 0.1), 0.02, (230, 230, 232, 255), "arm"),
        ]
        for cx, cy, cz, rr in (
            (w * 0.3, h * 0.2, 0.0, min(w * 0.2, d * 0.45)),
            (-w * 0.3, h * 0.18, d * 0.1, min(w * 0.17, d * 0.38)),
        ):
            parts += [
                lathe(
                    [(0, 0), (rr, 0.02), (rr * 0.95, 0.1), (rr * 0.3, 0.15), (0, 0.16)],
                    (cx, cy, cz),
                    (235, 235, 238, 255),
                    "light_head",
                    28,
                ),
                cylinder(rr * 0.85, 0.02, (cx, cy - 0.001, cz), BULB, "lens", 28),
                rod(
                    (cx, cy + 0.16, cz),
                    (cx * 0.7, h * 0.45 if cx > 0 else h * 0.4, cz),
                    0.015,
                    (230, 230, 232, 255),
                    "yoke",
                ),
            ]
        return parts, []
    if form == "pot_rack":
        rack_y = h * 0.45
        parts += [
            box_span((-w / 2, rack_y - 0.02, -d / 2), (w / 2, rack_y, -d / 2 + 0.02), METAL, "rail"),
            box_span((-w / 2, rack_y - 0.02, d / 2 - 0.02), (w / 2, rack_y, d / 2), METAL, "rail"),
            box_span((-w / 2, rack_y - 0.02, -d / 2), (-w / 2 + 0.02, rack_y, d / 2), METAL, "rail"),
            box_span((w / 2 - 0.02, rack_y - 0.02, -d / 2), (w / 2, rack_y, d / 2), METAL, "rail"),
        ]
        for x in (-w / 2 + 0.01, w / 2 - 0.01):
            parts.append(rod((x, rack_y, 0), (x * 0.6, h, 0), 0.004, METAL, "chain", 5))
        n = max(3, int(w / 0.2))
        for k in range(n):
            x = -w / 2 + w * (k + 0.5) / n
            pr = 0.1 + 0.03 * (k % 2)
            z = (d / 2 - 0.01) * (1 if k % 2 else -1)
            py = rack_y - 0.06 - pr * 2
            za, zb = (z - 0.02, z) if z > 0 else (z, z + 0.02)
            parts += [
                rod((x, rack_y - 0.02, z), (x, py + pr * 2, z), 0.003, METAL, "hook", 5),
                cylinder_z(
                    pr, za, zb, (x, py + pr), pick(rng, ((60, 60, 62, 255), (180, 100, 60, 255), STEEL)), "pan", 20
                ),
            ]
        return parts, []
    if form == "mobile":
        parts += [
            rod((0, h - 0.02, 0), (0, h * 0.55, 0), 0.003, (200, 200, 200, 255), "string", 4),
            cylinder(0.02, 0.02, (0, h - 0.02, 0), PAPER, "hook", 10),
        ]
        arm_y = h * 0.55
        for k in range(2):
            a = np.pi * k / 2
            x, z = (w / 2 - 0.03) * np.cos(a), (d / 2 - 0.03) * np.sin(a)
            parts.append(rod((-x, arm_y, -z), (x, arm_y, z), 0.004, (230, 200, 150, 255), "arm", 6))
        for k in range(4):
            a = np.pi * k / 2
            x, z = (w / 2 - 0.04) * np.cos(a), (d / 2 - 0.04) * np.sin(a)
            fy = h * float(rng.uniform(0.1, 0.3))
            col = pick(rng, ((250, 200, 210, 255), (190, 220, 250, 255), (250, 240, 170, 255), (200, 240, 200, 255)))
            parts += [
                rod((x, arm_y, z), (x, fy + 0.05, z), 0.002, (220, 220, 220, 255), "string", 4),
                blob((0.045, 0.045, 0.045), (x, fy, z), col, "toy"),
            ]
        parts.append(ellipsoid((0.05, 0.03, 0.05), (0, arm_y - 0.05, 0), (250, 230, 120, 255), "star", 1))
        return parts, []
    if form == "projector":
        body_h = min(0.15, h * 0.45)
        parts += [
            cylinder(0.06, 0.02, (0, h - 0.02, 0), (230, 230, 232, 255), "ceiling_plate", 16),
            rod((0, body_h, 0), (0, h - 0.02, 0), 0.02, (230, 230, 232, 255), "pole"),
            box_span((-w / 2, 0, -d / 2), (w / 2, body_h, d / 2 - 0.03), (240, 240, 242, 255), "body"),
            cylinder_z(min(0.045, body_h * 0.35), d / 2 - 0.03, d / 2, (w * 0.22, body_h / 2), BLACK, "lens", 20),
        ]
        parts += grille(-w / 2 + 0.03, 0.0, 0.02, body_h - 0.02, d / 2 - 0.03, d / 2 - 0.028, 4, (120, 120, 125, 255))
        return parts, []
    if form == "lantern":
        r = min(w, d) / 2
        parts += [
            rod((0, h * 0.9, 0), (0, h, 0), 0.003, BLACK, "cord", 4),
            ellipsoid((r, h * 0.45, r), (0, h * 0.45, 0), (250, 245, 230, 255), "shade", 3),
        ]
        for f in (0.25, 0.45, 0.65):
            parts.append(
                cylinder(
                    r * np.sqrt(max(0.0, 1 - ((f * h - h * 0.45) / (h * 0.45)) ** 2)) * 1.01 + 0.001,
                    0.004,
                    (0, f * h, 0),
                    (230, 225, 210, 255),
                    "rib",
                    24,
                )
            )
        return parts, []
    if form == "bag":
        bag_h = h * 0.72
        r = min(w, d) / 2
        parts += [
            cylinder(0.05, 0.02, (0, h - 0.02, 0), DARK, "mount", 12),
            rod((0, bag_h + 0.08, 0), (0, h - 0.02, 0), 0.006, METAL, "chain", 6),
            lathe(
                [(0, 0), (r * 0.9, 0), (r, 0.05), (r, bag_h - 0.05), (r * 0.9, bag_h), (0, bag_h)],
                (0, 0, 0),
                s.color("fabric") if s.get("color") else (170, 30, 35, 255),
                "bag",
                24,
            ),
            cylinder(r * 1.01, 0.03, (0, bag_h * 0.85, 0), BLACK, "band", 24),
        ]
        for k in range(3):
            a = 2 * np.pi * k / 3
            parts.append(
                rod((r * 0.7 * np.cos(a), bag_h, r * 0.7 * np.sin(a)), (0, bag_h + 0.08, 0), 0.004, METAL, "strap", 5)
            )
        return parts, []
    if form == "sign":
        parts += [
            rod((-w * 0.4, h * 0.6, 0), (-w * 0.4, h, 0), 0.003, METAL, "wire", 4),
            rod((w * 0.4, h * 0.6, 0), (w * 0.4, h, 0), 0.003, METAL, "wire", 4),
            box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.6, d / 2), s.accent("plastic"), "sign"),
        ]
        parts += text_lines(-w * 0.4, w * 0.4, h * 0.1, h * 0.5, d / 2, 2, (250, 250, 250, 255), rng, 0.001)
        return parts, []
    if form == "sprinkler":
        parts += [
            cylinder(min(w, d) / 2, 0.01, (0, h - 0.01, 0), CHROME, "escutcheon", 16),
            rod((0, h * 0.3, 0), (0, h - 0.01, 0), 0.006, CHROME, "body", 8),
            cylinder(min(w, d) / 2 * 0.7, 0.004, (0, 0, 0), CHROME, "deflector", 12),
            ellipsoid((0.004, 0.008, 0.004), (0, h * 0.45, 0), (200, 40, 40, 255), "bulb", 1),
        ]
        return parts, []
    # ceiling speaker
    r = min(w, d) / 2
    parts += [
        cylinder(r, h - 0.003, (0, 0.003, 0), (245, 245, 243, 255), "trim", 28),
        cylinder(r * 0.85, 0.003, (0, 0.0, 0), (220, 220, 222, 255), "grille", 28),
    ]
    return parts, []

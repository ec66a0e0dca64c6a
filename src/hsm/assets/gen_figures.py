"""Shape families ``figure`` (mannequins, dress forms, anatomical skeletons, statues, rocking horses) and
``instrument`` (guitars, violins, cellos, harps, drum kits, xylophones, grand and digital pianos, amplifiers).

``figure`` parameters: ``form`` (``mannequin``, ``dress_form``, ``skeleton``, ``statue``, ``rocking_horse``).
``instrument`` parameters: ``form`` (``guitar``, ``violin``, ``cello``, ``harp``, ``drum_kit``, ``xylophone``,
``grand_piano``, ``digital_piano``, ``amplifier``).
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, Style, generator
from .parts import box_span, cylinder, cylinder_z, ellipsoid, lathe, rod, slab
from .shapes import BLACK, BRIGHT, CHROME, CREAM, GOLD, WOOD_DARK, grille, knobs, pick, tilted_box, tube_loop

__all__ = ["figure", "instrument"]


def _human(h: float, color, cloth=None, base_h: float = 0.0, arms_down: bool = True) -> list[trimesh.Trimesh]:
    """A standing figure of height ``h`` (metres) above ``base_h``, facing +Z."""
    top = base_h + h
    s = h / 1.8
    cloth = cloth or color
    hip = base_h + 0.95 * s
    sh = base_h + 1.45 * s
    parts = [
        rod((-0.09 * s, base_h + 0.05 * s, 0), (-0.1 * s, hip, 0), 0.065 * s, cloth, "leg", 10),
        rod((0.09 * s, base_h + 0.05 * s, 0), (0.1 * s, hip, 0), 0.065 * s, cloth, "leg", 10),
        ellipsoid((0.07 * s, 0.03 * s, 0.12 * s), (-0.09 * s, base_h + 0.03 * s, 0.04 * s), color, "foot", 1),
        ellipsoid((0.07 * s, 0.03 * s, 0.12 * s), (0.09 * s, base_h + 0.03 * s, 0.04 * s), color, "foot", 1),
        lathe(
            [(0, 0), (0.17 * s, 0), (0.15 * s, 0.2 * s), (0.2 * s, 0.45 * s), (0.12 * s, 0.55 * s), (0, 0.56 * s)],
            (0, hip - 0.05 * s, 0),
            cloth,
            "torso",
            24,
            (1.0, 0.6),
        ),
        cylinder(0.045 * s, 0.1 * s, (0, sh + 0.02 * s, 0), color, "neck", 12),
        ellipsoid((0.1 * s, 0.125 * s, 0.11 * s), (0, top - 0.125 * s, 0.005 * s), color, "head", 2),
    ]
    for sx in (-1, 1):
        if arms_down:
            parts.append(
                rod(
                    (sx * 0.2 * s, sh - 0.02 * s, 0),
                    (sx * 0.27 * s, hip - 0.05 * s, 0.03 * s),
                    0.045 * s,
                    cloth,
                    "arm",
                    10,
                )
            )
        else:
            parts.append(
                rod(
                    (sx * 0.2 * s, sh - 0.02 * s, 0),
                    (sx * 0.35 * s, sh - 0.3 * s, 0.15 * s),
                    0.045 * s,
                    cloth,
                    "arm",
                    10,
                )
            )
    return parts


@generator("figure", keys=("form",))
def figure(w, h, d, s: Style):
    """Figures: a shop mannequin, a dress form, an anatomical skeleton, a statue, a rocking horse."""
    form = str(s.get("form", "mannequin"))
    parts: list[trimesh.Trimesh] = []
    if form == "mannequin":
        base_h = 0.03
        parts += [
            cylinder(min(w, d) * 0.4, base_h, (0, 0, 0), CHROME, "base", 24),
            rod((0, base_h, -0.08), (0, 0.9 * h / 1.85, -0.08), 0.012, CHROME, "support"),
        ]
        parts += _human(h - base_h, (240, 240, 238, 255), s.accent("fabric"), base_h)
        return parts, []
    if form == "dress_form":
        r = min(w, d) / 2
        for k in range(3):
            a = 2 * np.pi * k / 3 + np.pi / 2
            parts.append(rod((0, 0.25, 0), (r * 0.9 * np.cos(a), 0.0, r * 0.9 * np.sin(a)), 0.012, WOOD_DARK, "leg"))
        torso_h = h * 0.45
        t0 = h - torso_h - 0.04
        parts += [
            cylinder(0.012, t0 - 0.22, (0, 0.22, 0), WOOD_DARK, "pole", 10),
            lathe(
                [
                    (0, 0),
                    (0.17, 0),
                    (0.19, torso_h * 0.15),
                    (0.13, torso_h * 0.45),
                    (0.18, torso_h * 0.75),
                    (0.09, torso_h * 0.97),
                    (0.05, torso_h),
                    (0, torso_h),
                ],
                (0, t0, 0),
                s.color("fabric"),
                "torso",
                24,
                (1.0, 0.65),
            ),
            cylinder(0.03, 0.04, (0, h - 0.04, 0), WOOD_DARK, "cap", 12),
        ]
        return parts, []
    if form == "skeleton":
        bone = CREAM
        stand = 0.05
        parts += [
            box_span((-w * 0.4, 0, -d * 0.4), (w * 0.4, stand, d * 0.4), DARK, "base"),
            rod((0, stand, -d * 0.3), (0, h, -d * 0.3), 0.012, CHROME, "pole"),
            rod((0, h - 0.02, -d * 0.3), (0, h - 0.02, -0.05), 0.01, CHROME, "hook"),
        ]
        sc = (h - stand) / 1.75
        y = lambda f: stand + f * sc  # noqa: E731
        parts += [
            ellipsoid((0.09 * sc, 0.11 * sc, 0.1 * sc), (0, y(1.62), 0), bone, "skull", 2),
            rod((0, y(0.95), -0.03), (0, y(1.5), -0.03), 0.015 * sc, bone, "spine", 8),
            ellipsoid((0.15 * sc, 0.08 * sc, 0.08 * sc), (0, y(0.95), 0), bone, "pelvis", 1),
        ]
        for k in range(6):
            yy = y(1.2) + k * 0.045 * sc
            rx = 0.13 * sc * (1 - abs(k - 2) * 0.08)
            pts = [(rx * np.cos(a), yy, 0.08 * sc * np.sin(a) - 0.01) for a in np.linspace(0, 2 * np.pi, 10)[:-1]]
            parts += tube_loop(pts, 0.008 * sc, bone, "rib", closed=True)
        for sx in (-1, 1):
            parts += [
                rod((sx * 0.09 * sc, y(0.92), 0), (sx * 0.1 * sc, y(0.5), 0.01), 0.018 * sc, bone, "femur", 6),
                rod((sx * 0.1 * sc, y(0.5), 0.01), (sx * 0.1 * sc, y(0.06), 0), 0.015 * sc, bone, "tibia", 6),
                ellipsoid((0.04 * sc, 0.02 * sc, 0.08 * sc), (sx * 0.1 * sc, y(0.03), 0.04 * sc), bone, "foot", 1),
                rod((sx * 0.17 * sc, y(1.45), 0), (sx * 0.22 * sc, y(1.12), 0.02), 0.014 * sc, bone, "humerus", 6),
                rod((sx * 0.22 * sc, y(1.12), 0.02), (sx * 0.25 * sc, y(0.85), 0.04), 0.012 * sc, bone, "radius", 6),
                rod((0, y(1.46), 0), (sx * 0.17 * sc, y(1.45), 0), 0.01 * sc, bone, "clavicle", 6),
            ]
        return parts, []
    if form == "statue":
        c = s.color("stone")
        plinth = h * 0.25
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, plinth * 0.15, d / 2), c, "plinth_base"),
            box_span((-w / 2 + 0.03, plinth * 0.15, -d / 2 + 0.03), (w / 2 - 0.03, plinth, d / 2 - 0.03), c, "plinth"),
        ]
        parts += _human(h - plinth, c, c, plinth, arms_down=False)
        return parts, []
    # rocking horse
    wood = s.color("wood")
    body_y = h * 0.55
    for sx in (-1, 1):
        pts = [
            (sx * (w / 2 - 0.03), 0.02 + 0.1 * (1 - np.cos(a)) * 0.6, (d / 2 - 0.05) * np.sin(a) / np.sin(0.8))
            for a in np.linspace(-0.8, 0.8, 9)
        ]
        parts += tube_loop(pts, 0.025, wood, "rocker")
        for sz in (-1, 1):
            parts.append(
                rod((sx * (w / 2 - 0.03), 0.05, sz * d * 0.3), (sx * 0.08, body_y, sz * d * 0.22), 0.025, wood, "leg")
            )
    parts += [
        ellipsoid((0.15, h * 0.12, d * 0.3), (0, body_y, -0.02), wood, "body", 2),
        tilted_box((0.12, h * 0.35, 0.14), (0, h * 0.78, d * 0.28), -25, (1, 0, 0), wood, "neck"),
        ellipsoid((0.07, 0.08, 0.14), (0, h - 0.08, d / 2 - 0.14), wood, "head", 2),
        box_span((-0.16, body_y + h * 0.08, -0.12), (0.16, body_y + h * 0.13, 0.08), (180, 40, 40, 255), "saddle"),
        tilted_box((0.03, h * 0.3, 0.06), (0, h * 0.82, d * 0.2), -25, (1, 0, 0), WOOD_DARK, "mane"),
        rod((0, body_y, -d * 0.28), (0, body_y - h * 0.2, -d * 0.4), 0.03, WOOD_DARK, "tail"),
        rod((-0.12, h * 0.85, d * 0.3), (0.12, h * 0.85, d * 0.3), 0.01, DARK, "handle"),
    ]
    return parts, []


def _lobe_body(
    w: float, h_body: float, t: float, y0: float, z: float, color, waist: float = 0.75
) -> list[trimesh.Trimesh]:
    """A figure-of-eight instrument body standing upright (a guitar's or a cello's), ``t`` thick along Z."""
    lower = h_body * 0.55
    upper = h_body * 0.45
    return [
        cylinder_z(0.5, z - t / 2, z + t / 2, (0, y0 + lower / 2), color, "lower_bout", 28, (w, lower)),
        cylinder_z(
            0.5,
            z - t / 2,
            z + t / 2,
            (0, y0 + lower + upper / 2 - h_body * 0.08),
            color,
            "upper_bout",
            28,
            (w * waist, upper),
        ),
    ]


@generator("instrument", keys=("form",))
def instrument(w, h, d, s: Style):
    """Musical instruments: guitar on a stand, violin, cello, harp, drum kit, xylophone, grand or digital piano, amp."""
    form = str(s.get("form", "guitar"))
    parts: list[trimesh.Trimesh] = []
    if form in ("guitar", "cello"):
        wood = s.color("wood") if form == "guitar" else (150, 70, 30, 255)
        body_h = h * (0.45 if form == "guitar" else 0.55)
        y0 = h * (0.08 if form == "guitar" else 0.06)
        t = min(d * 0.6, 0.1 if form == "guitar" else 0.2)
        zc = 0.0
        parts += _lobe_body(w * 0.98, body_h, t, y0, zc, wood, 0.78 if form == "guitar" else 0.85)
        parts += [
            box_span((-0.025, y0 + body_h * 0.9, zc - 0.015), (0.025, h - h * 0.1, zc + 0.015), WOOD_DARK, "neck"),
            box_span((-0.04, h - h * 0.1, zc - 0.018), (0.04, h, zc + 0.018), WOOD_DARK, "headstock"),
        ]
        if form == "guitar":
            parts += [
                cylinder_z(w * 0.14, zc + t / 2, zc + t / 2 + 0.002, (0, y0 + body_h * 0.62), BLACK, "sound_hole", 20),
                box_span(
                    (-w * 0.15, y0 + body_h * 0.22, zc + t / 2),
                    (w * 0.15, y0 + body_h * 0.28, zc + t / 2 + 0.008),
                    WOOD_DARK,
                    "bridge",
                ),
            ]
            for k in range(3):
                a = 2 * np.pi * k / 3 + np.pi / 2
                parts.append(
                    rod(
                        (0, y0 + 0.05, -d * 0.2),
                        (w * 0.45 * np.cos(a), 0, d * 0.45 * np.sin(a) - d * 0.05),
                        0.008,
                        BLACK,
                        "stand_leg",
                    )
                )
            parts.append(
                rod(
                    (-w * 0.3, y0 + 0.02, zc + t / 2 + 0.01),
                    (w * 0.3, y0 + 0.02, zc + t / 2 + 0.01),
                    0.01,
                    BLACK,
                    "stand_cradle",
                )
            )
        else:
            parts += [
                rod((0, 0, zc), (0, y0 + 0.01, zc), 0.008, CHROME, "endpin"),
                box_span(
                    (-0.01, y0 + body_h * 0.35, zc + t / 2),
                    (0.01, y0 + body_h * 0.7, zc + t / 2 + 0.004),
                    BLACK,
                    "f_hole",
                ),
                box_span(
                    (-w * 0.12, y0 + body_h * 0.2, zc + t / 2),
                    (w * 0.12, y0 + body_h * 0.25, zc + t / 2 + 0.03),
                    (230, 210, 170, 255),
                    "bridge",
                ),
            ]
        for k in range(4 if form == "cello" else 6):
            x = -0.015 + 0.03 * k / (3 if form == "cello" else 5)
            parts.append(
                box_span(
                    (x - 0.0015, y0 + body_h * 0.22, zc + t / 2 + 0.008 + 0.003),
                    (x + 0.0015, h - h * 0.1, zc + t / 2 + 0.011 + 0.003),
                    (220, 220, 210, 255),
                    "string",
                )
            )
        return parts, []
    if form == "violin":
        # lying on its back: built upright in (w, d, h) and laid down
        wood = (160, 80, 35, 255)
        body_l = d * 0.6
        t = min(h * 0.5, 0.05)
        pieces = _lobe_body(w, body_l, t, 0.0, 0.0, wood, 0.85)
        pieces += [
            box_span((-0.014, body_l * 0.85, -0.012), (0.014, d * 0.92, t / 2 + 0.01), BLACK, "neck"),
            box_span(
                (-w * 0.2, body_l * 0.2, t / 2), (w * 0.2, body_l * 0.24, t / 2 + 0.02), (230, 210, 170, 255), "bridge"
            ),
            box_span((-0.03, 0.0, t / 2), (0.03, body_l * 0.12, t / 2 + 0.01), BLACK, "tailpiece"),
            lathe([(0, 0), (0.018, 0), (0.012, d * 0.08), (0, d * 0.08)], (0, d * 0.92, 0), WOOD_DARK, "scroll", 12),
            box_span((-0.002, body_l * 0.3, t / 2), (0.002, body_l * 0.55, t / 2 + 0.002), BLACK, "f_hole"),
        ]
        for m in pieces:
            m.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))  # front up, scroll -Z
            m.apply_translation([0, t / 2 + 0.012, d / 2])
        return pieces, []
    if form == "harp":
        wood = s.color("wood") if s.get("color") else GOLD
        parts += [
            box_span((-w / 2, 0, -d / 2), (w / 2, 0.08, d / 2), wood, "base"),
            rod((0, 0.08, d / 2 - 0.05), (0, h - 0.1, d / 2 - 0.05), 0.035, wood, "pillar", 12),
            tilted_box((w * 0.7, h * 0.85, 0.1), (0, h * 0.47, -d * 0.05), 18, (1, 0, 0), wood, "soundbox"),
        ]
        pts = [
            (0, h - 0.1, d / 2 - 0.05),
            (0, h - 0.02, d * 0.2),
            (0, h - 0.15, -d * 0.1),
            (0, h * 0.88, -d / 2 + 0.08),
        ]
        parts += tube_loop(pts, 0.03, wood, "neck")
        for k in range(10):
            f = (k + 0.5) / 10
            z = d / 2 - 0.08 - (d - 0.2) * f
            y_low = h * 0.1 + (h * 0.75) * f * 0.0 + 0.1 + (d / 2 - 0.08 - z) * 0.3
            parts.append(rod((0, y_low, z), (0, h - 0.12, z), 0.002, (230, 220, 200, 255), "string", 4))
        return parts, []
    if form == "drum_kit":
        shell = (
            s.color("plastic")
            if s.get("color")
            else pick(s.rng, ((170, 30, 40, 255), (30, 60, 140, 255), (30, 30, 32, 255)))
        )
        head = (240, 240, 235, 255)
        r_bass = min(0.28, h * 0.3, w * 0.18)
        bz = d / 2 - 0.25
        parts += [
            cylinder_z(r_bass, bz - 0.22, bz + 0.22, (0, r_bass), shell, "bass_drum", 32),
            cylinder_z(r_bass * 0.95, bz + 0.22, bz + 0.23, (0, r_bass), head, "bass_head", 32),
        ]
        throne_z = -d / 2 + 0.2
        parts += [
            cylinder(0.17, 0.08, (0, 0.5, throne_z), BLACK, "throne_seat", 24),
            cylinder(0.02, 0.45, (0, 0.05, throne_z), CHROME, "throne_post", 10),
            cylinder(0.2, 0.05, (0, 0, throne_z), CHROME, "throne_base", 10),
        ]
        # snare, floor tom, rack toms
        for x, z, y, r, dh, name in (
            (-w * 0.22, bz - 0.35, 0.62, 0.17, 0.14, "snare"),
            (w * 0.27, bz - 0.3, 0.45, 0.21, 0.4, "floor_tom"),
            (-0.13, bz - 0.05, 2 * r_bass + 0.08, 0.14, 0.2, "tom"),
            (0.13, bz - 0.05, 2 * r_bass + 0.08, 0.15, 0.22, "tom"),
        ):
            parts += [
                cylinder(r, dh, (x, y, z), shell, name, 24),
                cylinder(r * 0.97, 0.004, (x, y + dh, z), head, name + "_head", 24),
            ]
            if name == "snare":
                parts.append(rod((x, 0, z), (x, y, z), 0.012, CHROME, "stand"))
            if name == "floor_tom":
                for k in range(3):
                    a = 2 * np.pi * k / 3
                    parts.append(
                        rod(
                            (x + r * np.cos(a), 0, z + r * np.sin(a)),
                            (x + r * np.cos(a), y, z + r * np.sin(a)),
                            0.008,
                            CHROME,
                            "tom_leg",
                        )
                    )
        # hi-hat and cymbals
        for x, z, y, r, name in (
            (-w / 2 + 0.2, bz - 0.35, 0.95, 0.18, "hi_hat"),
            (-w * 0.3, bz + 0.05, h - 0.05, 0.22, "crash"),
            (w / 2 - 0.25, bz - 0.05, h - 0.15, 0.25, "ride"),
        ):
            parts += [
                rod((x, 0, z), (x, y, z), 0.01, CHROME, name + "_stand"),
                lathe([(0, 0), (r, 0), (r * 0.3, 0.03), (0, 0.04)], (x, y, z), GOLD, name, 28),
            ]
            if name == "hi_hat":
                parts.append(
                    lathe([(0, 0), (r, 0), (r * 0.3, 0.03), (0, 0.04)], (x, y - 0.04, z), GOLD, "hi_hat_low", 28)
                )
        return parts, []
    if form == "xylophone":
        frame_y = h * 0.8
        for sx in (-1, 1):
            for sz in (-1, 1):
                parts.append(
                    rod(
                        (sx * (w / 2 - 0.05), 0, sz * (d / 2 - 0.05)),
                        (sx * (w / 2 - 0.1), frame_y, sz * d * 0.25),
                        0.015,
                        DARK,
                        "leg",
                    )
                )
        parts += [
            box_span((-w / 2, frame_y, -d * 0.3), (w / 2, frame_y + 0.03, -d * 0.25), DARK, "rail"),
            box_span((-w / 2, frame_y, d * 0.25), (w / 2, frame_y + 0.03, d * 0.3), DARK, "rail"),
        ]
        n = max(8, int(w / 0.045))
        for k in range(n):
            x = -w / 2 + 0.03 + (w - 0.06) * (k + 0.5) / n
            length = d * 0.75 * (1 - 0.45 * k / n)
            col = BRIGHT[k % 6] if s.get("colorful") else (200, 140, 80, 255)
            parts.append(box_span((x - 0.018, frame_y + 0.03, -length / 2), (x + 0.018, h, length / 2), col, "bar"))
        return parts, []
    if form == "grand_piano":
        body = s.color("black") if s.get("color") else (20, 18, 18, 255)
        leg_h = h * 0.55
        case_top = h * 0.72
        kb_d = 0.25
        zk = d / 2 - kb_d
        # the case outline: straight on the left (-X), curved on the right towards the tail (-Z)
        outline: list[tuple[float, float]] = [(-w / 2, zk), (w / 2, zk)]
        for a in np.linspace(0, np.pi / 2, 8):
            outline.append((w / 2 - (w * 0.45) * (1 - np.cos(a)), zk - (d - kb_d) * 0.55 * np.sin(a)))
        outline += [(w * 0.05, -d / 2 + 0.02), (-w / 2 + w * 0.2, -d / 2), (-w / 2, -d / 2 + d * 0.15)]
        parts += [slab(outline, leg_h, case_top, body, "case")]
        parts.append(box_span((-w / 2, leg_h, zk), (w / 2, leg_h + 0.1, d / 2), body, "keybed"))
        parts.append(
            box_span(
                (-w / 2 + 0.05, leg_h + 0.1, zk + 0.02),
                (w / 2 - 0.05, leg_h + 0.12, d / 2 - 0.02),
                (245, 245, 240, 255),
                "keys",
            )
        )
        nk = int((w - 0.1) / 0.025)
        for k in range(0, nk, 2):
            if k % 7 in (2, 6):
                continue
            x = -w / 2 + 0.05 + (k + 1) * 0.025
            parts.append(
                box_span((x - 0.006, leg_h + 0.12, zk + 0.02), (x + 0.006, leg_h + 0.135, zk + 0.14), DARK, "black_key")
            )
        for lx, lz in ((-w / 2 + 0.1, zk - 0.05), (w / 2 - 0.1, zk - 0.05), (-w / 2 + 0.2, -d / 2 + 0.15)):
            parts.append(box_span((lx - 0.04, 0, lz - 0.04), (lx + 0.04, leg_h, lz + 0.04), body, "leg"))
        parts += [
            box_span((-0.08, 0.05, zk - 0.03), (0.08, 0.1, zk + 0.02), GOLD, "pedals"),
            rod((0, 0.05, zk), (0, leg_h, zk - 0.05), 0.02, body, "lyre"),
            tilted_box(
                (w * 0.8, 0.015, d * 0.75),
                (-w * 0.05, case_top + (h - case_top) * 0.5, -d * 0.08),
                -14,
                (0, 0, 1),
                body,
                "lid",
            ),
            rod((w * 0.3, case_top, -d * 0.1), (w * 0.3, h - 0.08, -d * 0.1), 0.008, body, "prop"),
            tilted_box((w * 0.5, 0.2, 0.015), (0, leg_h + 0.22, zk + 0.02), -15, (1, 0, 0), body, "music_desk"),
        ]
        return parts, []
    if form == "digital_piano":
        body = s.color("wood") if s.get("material") else (30, 30, 32, 255)
        kb_y = h * 0.75
        for sx in (-1, 1):
            parts.append(
                box_span(
                    (sx * (w / 2 - 0.03) - 0.025, 0, -d / 2 + 0.02),
                    (sx * (w / 2 - 0.03) + 0.025, kb_y, d / 2 - 0.05),
                    body,
                    "side_panel",
                )
            )
        parts += [
            box_span((-w / 2, kb_y, -d / 2), (w / 2, kb_y + 0.1, d / 2), body, "keyboard_body"),
            box_span(
                (-w / 2 + 0.05, kb_y + 0.1, d / 2 - 0.2),
                (w / 2 - 0.05, kb_y + 0.12, d / 2 - 0.02),
                (245, 245, 240, 255),
                "keys",
            ),
            box_span(
                (-w / 2 + 0.05, kb_y * 0.2, -d / 2 + 0.02),
                (w / 2 - 0.05, kb_y * 0.9, -d / 2 + 0.04),
                body,
                "back_panel",
            ),
            tilted_box(
                (w * 0.6, h - kb_y - 0.1, 0.02),
                (0, (h + kb_y + 0.12) / 2, -d / 2 + 0.12),
                -12,
                (1, 0, 0),
                body,
                "music_rest",
            ),
            box_span((-0.1, 0.02, 0.0), (0.1, 0.06, d / 2 - 0.1), GOLD, "pedals"),
        ]
        nk = int((w - 0.1) / 0.025)
        for k in range(0, nk, 2):
            if k % 7 in (2, 6):
                continue
            x = -w / 2 + 0.05 + (k + 1) * 0.025
            parts.append(
                box_span(
                    (x - 0.006, kb_y + 0.12, d / 2 - 0.2), (x + 0.006, kb_y + 0.135, d / 2 - 0.1), DARK, "black_key"
                )
            )
        return parts, []
    # amplifier
    zf = d / 2 - 0.015
    parts += [
        box_span((-w / 2, 0, -d / 2), (w / 2, h, zf), (30, 30, 32, 255), "cabinet"),
        box_span((-w / 2 + 0.02, 0.02, zf), (w / 2 - 0.02, h * 0.75, zf + 0.005), (60, 55, 50, 255), "grille"),
        box_span((-w / 2 + 0.02, h * 0.8, zf), (w / 2 - 0.02, h - 0.02, zf + 0.005), GOLD, "control_panel"),
        box_span((-w * 0.2, h - 0.03, -0.02), (w * 0.2, h, 0.02), BLACK, "handle"),
    ]
    parts += knobs(-w / 2 + 0.05, w / 2 - 0.05, h * 0.89, zf + 0.005, 6, min(0.012, h * 0.03), BLACK, 0.01)
    parts += grille(-w / 2 + 0.04, w / 2 - 0.04, 0.05, h * 0.72, zf + 0.005, zf + 0.007, 10, (45, 42, 40, 255))
    return parts, []

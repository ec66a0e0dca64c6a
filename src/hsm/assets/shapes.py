"""Composite pieces shared by the shape families: casters, wheels, knobs, grilles, screens, hangers.

Every helper returns a list of watertight parts (see :mod:`hsm.assets.parts`) in the asset
frame (metres, +Y up, front +Z) and keeps them inside the box it is given.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import trimesh

from .parts import RGBA, box, box_span, cylinder, cylinder_z, ellipsoid, lathe, rod, rotated

SCREEN: RGBA = (25, 35, 60, 255)
"""A dark screen with a blue tint."""
LIT: RGBA = (120, 190, 240, 255)
"""A lit display."""
STEEL: RGBA = (205, 207, 212, 255)
"""Stainless steel."""
CHROME: RGBA = (215, 215, 222, 255)
BLACK: RGBA = (28, 28, 30, 255)
RUBBER: RGBA = (35, 35, 38, 255)
RED: RGBA = (190, 40, 35, 255)
GREEN: RGBA = (40, 140, 70, 255)
YELLOW: RGBA = (235, 190, 40, 255)
BLUE: RGBA = (45, 90, 170, 255)
ORANGE: RGBA = (225, 120, 35, 255)
CREAM: RGBA = (242, 236, 220, 255)
WHITE_C: RGBA = (246, 246, 244, 255)
"""A clean white for signs and pictograms."""
PAPER: RGBA = (248, 248, 244, 255)
CORK: RGBA = (190, 145, 95, 255)
CLEAR: RGBA = (205, 228, 238, 80)
"""Glass: see-through (alpha 80) in contact sheets; viewers without transparency show it pale."""
MIRROR: RGBA = (190, 210, 222, 255)
"""A mirror: opaque, pale blue-grey."""
WATER: RGBA = (110, 170, 210, 255)
SKIN: RGBA = (228, 205, 180, 255)
GOLD: RGBA = (205, 170, 70, 255)
WOOD_DARK: RGBA = (95, 62, 40, 255)
TERRACOTTA: RGBA = (185, 95, 60, 255)
BRIGHT: tuple[RGBA, ...] = (
    (200, 45, 45, 255),
    (45, 95, 190, 255),
    (235, 185, 40, 255),
    (55, 150, 75, 255),
    (235, 120, 35, 255),
    (130, 70, 160, 255),
    (40, 160, 170, 255),
    (230, 230, 228, 255),
)
"""Product and toy colours."""


def pick(rng: np.random.Generator, options: Sequence[RGBA]) -> RGBA:
    return options[int(rng.integers(len(options)))]


def turned(
    m: trimesh.Trimesh, angle_deg: float, axis: Sequence[float], point: Sequence[float] = (0, 0, 0)
) -> trimesh.Trimesh:
    """Alias of :func:`~hsm.assets.parts.rotated` that reads better in builders."""
    return rotated(m, angle_deg, axis, point)


def tilted_box(
    size: Sequence[float],
    center: Sequence[float],
    angle_deg: float,
    axis: Sequence[float],
    color: RGBA,
    name: str = "part",
) -> trimesh.Trimesh:
    """A box of ``size`` turned by ``angle_deg`` about ``axis`` through its own centre."""
    m = box(size, (0, 0, 0), color, name)
    rotated(m, angle_deg, axis, (0, 0, 0))
    m.apply_translation(center)
    return m


def wheel_x(
    radius: float, width: float, center: Sequence[float], color: RGBA = RUBBER, name: str = "wheel", sections: int = 20
) -> trimesh.Trimesh:
    """A wheel turning about the X axis (seen round from the side), ``width`` along X."""
    cx, cy, cz = center
    return rod((cx - width / 2, cy, cz), (cx + width / 2, cy, cz), radius, color, name, sections)


def wheel_z(
    radius: float, width: float, center: Sequence[float], color: RGBA = RUBBER, name: str = "wheel", sections: int = 20
) -> trimesh.Trimesh:
    """A wheel turning about the Z axis (seen round from the front)."""
    cx, cy, cz = center
    return cylinder_z(radius, cz - width / 2, cz + width / 2, (cx, cy), color, name, sections)


def casters(
    w: float, d: float, height: float, color: RGBA = RUBBER, inset: float = 0.05, radius: float | None = None
) -> list[trimesh.Trimesh]:
    """Four swivel casters under a ``w × d`` base, wheels resting on the floor, their forks up to ``height``."""
    r = radius if radius is not None else min(0.05, height * 0.38)
    out = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            x, z = sx * (w / 2 - inset), sz * (d / 2 - inset)
            out.append(wheel_x(r, min(0.03, r * 0.8), (x, r, z), color, "caster"))
            out.append(
                box_span(
                    (x - 0.012, 1.6 * r, z - 0.012), (x + 0.012, height, z + 0.012), (150, 150, 155, 255), "caster_fork"
                )
            )
    return out


def feet(
    w: float, d: float, height: float, color: RGBA, size: float = 0.04, inset: float = 0.03
) -> list[trimesh.Trimesh]:
    """Four square feet of ``height`` under a ``w × d`` body."""
    out = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            x, z = sx * (w / 2 - inset - size / 2), sz * (d / 2 - inset - size / 2)
            out.append(box_span((x - size / 2, 0, z - size / 2), (x + size / 2, height, z + size / 2), color, "foot"))
    return out


def knobs(
    x0: float,
    x1: float,
    y: float,
    z_face: float,
    n: int,
    radius: float,
    color: RGBA,
    depth: float = 0.02,
    name: str = "knob",
) -> list[trimesh.Trimesh]:
    """``n`` round knobs evenly spaced between ``x0`` and ``x1`` on a front face at depth ``z_face``."""
    return [
        cylinder_z(radius, z_face, z_face + depth, (x0 + (x1 - x0) * (k + 0.5) / n, y), color, name, 12)
        for k in range(n)
    ]


def grille(
    x0: float,
    x1: float,
    y0: float,
    y1: float,
    z0: float,
    z1: float,
    n: int,
    color: RGBA,
    vertical: bool = False,
    fill: float = 0.55,
    name: str = "slat",
) -> list[trimesh.Trimesh]:
    """``n`` horizontal (or vertical) slats filling ``fill`` of the rectangle, between depths ``z0`` and ``z1``."""
    out = []
    if vertical:
        step = (x1 - x0) / n
        for k in range(n):
            xa = x0 + k * step + step * (1 - fill) / 2
            out.append(box_span((xa, y0, z0), (xa + step * fill, y1, z1), color, name))
    else:
        step = (y1 - y0) / n
        for k in range(n):
            ya = y0 + k * step + step * (1 - fill) / 2
            out.append(box_span((x0, ya, z0), (x1, ya + step * fill, z1), color, name))
    return out


def screen(
    x0: float,
    x1: float,
    y0: float,
    y1: float,
    z: float,
    color: RGBA = SCREEN,
    bezel: RGBA = BLACK,
    t: float = 0.006,
    name: str = "screen",
) -> list[trimesh.Trimesh]:
    """A screen in a bezel on a front face at depth ``z`` (the glass ``t`` in front of it)."""
    b = min(0.015, (x1 - x0) * 0.06, (y1 - y0) * 0.06)
    return [
        box_span((x0, y0, z), (x1, y1, z + t * 0.5), bezel, "bezel"),
        box_span((x0 + b, y0 + b, z + t * 0.5), (x1 - b, y1 - b, z + t), color, name),
    ]


def text_lines(
    x0: float,
    x1: float,
    y0: float,
    y1: float,
    z: float,
    n: int,
    color: RGBA,
    rng: np.random.Generator,
    t: float = 0.002,
    name: str = "text",
) -> list[trimesh.Trimesh]:
    """``n`` printed lines of varying length (a menu, a notice), left aligned."""
    out = []
    step = (y1 - y0) / n
    for k in range(n):
        length = (x1 - x0) * float(rng.uniform(0.45, 1.0))
        ya = y1 - (k + 1) * step + step * 0.3
        out.append(box_span((x0, ya, z), (x0 + length, ya + step * 0.4, z + t), color, name))
    return out


def hanger_with_garment(
    x: float, y_rail: float, length: float, width: float, depth: float, color: RGBA, hook: RGBA = (150, 150, 155, 255)
) -> list[trimesh.Trimesh]:
    """A hook and a garment hanging from a rail at height ``y_rail``: the garment faces ±X (seen edge-on from the
    front, as on a clothes rail), ``width`` along Z, ``length`` down from the shoulders."""
    top = y_rail - 0.05
    t = min(0.03, depth)
    return [
        rod((x, y_rail + 0.005, 0), (x, top, 0), 0.004, hook, "hook", 6),
        box_span((x - t / 2, top - 0.02, -width / 2), (x + t / 2, top, width / 2), hook, "hanger"),
        box_span((x - t / 2, top - length, -width * 0.45), (x + t / 2, top - 0.02, width * 0.45), color, "garment"),
    ]


def bottle(
    r: float, h: float, base: Sequence[float], color: RGBA, cap: RGBA = (200, 170, 60, 255), name: str = "bottle"
) -> list[trimesh.Trimesh]:
    """An upright bottle of radius ``r`` and height ``h`` standing on ``base``."""
    bx, by, bz = base
    prof = [(0, 0), (r, 0), (r, h * 0.6), (r * 0.35, h * 0.78), (r * 0.3, h * 0.92), (0, h * 0.92)]
    return [
        lathe(prof, (bx, by, bz), color, name, 12),
        cylinder(r * 0.33, h * 0.08, (bx, by + h * 0.92, bz), cap, "cap", 8),
    ]


def bottle_lying(
    r: float, length: float, center: Sequence[float], color: RGBA, name: str = "bottle"
) -> list[trimesh.Trimesh]:
    """A bottle lying along Z with its neck towards +Z (in a wine rack)."""
    cx, cy, cz = center
    body = rod((cx, cy, cz - length / 2), (cx, cy, cz + length * 0.2), r, color, name, 10)
    neck = rod((cx, cy, cz + length * 0.2), (cx, cy, cz + length / 2), r * 0.35, color, "neck", 8)
    return [body, neck]


def disc_y(
    radius: float, y0: float, y1: float, center_xz: Sequence[float], color: RGBA, name: str = "disc", sections: int = 24
) -> trimesh.Trimesh:
    """A flat upright-axis disc (a cylinder standing on the floor plane) from ``y0`` to ``y1``."""
    return cylinder(radius, y1 - y0, (center_xz[0], y0, center_xz[1]), color, name, sections)


def blob(radii: Sequence[float], center: Sequence[float], color: RGBA, name: str = "blob") -> trimesh.Trimesh:
    """A low-poly ellipsoid (foliage, food, fabric folds)."""
    return ellipsoid(radii, center, color, name, 1)


def cross(
    x: float, y: float, z: float, size: float, t: float, color: RGBA, name: str = "cross"
) -> list[trimesh.Trimesh]:
    """A flat plus sign (a first-aid or pharmacy cross) on a front face at depth ``z``."""
    a = size / 2
    b = size / 6
    return [
        box_span((x - a, y - b, z), (x + a, y + b, z + t), color, name),
        box_span((x - b, y - a, z), (x + b, y - b, z + t), color, name),
        box_span((x - b, y + b, z), (x + b, y + a, z + t), color, name),
    ]


def tube_loop(
    points: Sequence[Sequence[float]], radius: float, color: RGBA, name: str = "tube", closed: bool = False
) -> list[trimesh.Trimesh]:
    """A bent tube through ``points`` (one rod per segment, a ball at every joint)."""
    pts = [tuple(float(v) for v in p) for p in points]
    if closed:
        pts = [*pts, pts[0]]
    out = [
        rod(a, b, radius, color, name, 8)
        for a, b in zip(pts, pts[1:], strict=False)
        if float(np.linalg.norm(np.subtract(b, a))) > 1e-6
    ]
    for p in pts[1:-1] if not closed else pts[:-1]:
        out.append(ellipsoid((radius, radius, radius), p, color, name + "_joint", 1))
    return out


def upper_half(m: trimesh.Trimesh, y: float, color: RGBA, name: str) -> trimesh.Trimesh:
    """The part of ``m`` above the plane ``Y = y``, capped (an arch from a disc, a dome from a drum)."""
    cut = trimesh.intersections.slice_mesh_plane(m, [0, 1, 0], [0, y, 0], cap=True)
    cut.visual.face_colors = np.tile(np.asarray(color, dtype=np.uint8), (len(cut.faces), 1))
    cut.metadata["part"] = name
    return cut


def hull(points: Sequence[Sequence[float]], color: RGBA, name: str = "part") -> trimesh.Trimesh:
    """The convex hull of ``points`` (a wedge, a frustum of a pyramid, a hood), as one watertight part."""
    m = trimesh.convex.convex_hull(np.asarray(points, dtype=float))
    m.visual.face_colors = np.tile(np.asarray(color, dtype=np.uint8), (len(m.faces), 1))
    m.metadata["part"] = name
    return m

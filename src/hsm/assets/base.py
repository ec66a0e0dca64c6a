"""Shared types of the procedural generators: regions, the registry, styles, palettes.

A *builder* takes the target extent ``(w, h, d)`` in metres, a seeded
:class:`numpy.random.Generator` and a :class:`Style`, and returns its parts
(see :mod:`hsm.assets.parts`) and the analytic support regions it built.
Builders keep every part inside ``[-w/2, w/2] × [0, h] × [-d/2, d/2]`` so the
regions they report are exact.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import trimesh

from .parts import RGBA

TOP_CLEARANCE = 0.5
"""Clearance (metres) reported for an open top surface."""


@dataclass
class AnalyticRegion:
    """A support surface as built: top at ``height``, ``polygon`` in asset XZ.

    ``clearance`` is the free height above the surface (up to the underside of
    the board above; :data:`TOP_CLEARANCE` for an open top, ``is_top=True``).
    """

    height: float
    polygon: list[tuple[float, float]]
    clearance: float
    is_top: bool
    enclosed: bool = False
    """Behind closed doors: a real board, but not reachable from the front."""


def rect(x0: float, x1: float, z0: float, z1: float) -> list[tuple[float, float]]:
    """Counter-clockwise (seen from above, +Z down the page) rectangle ``[x0,x1] × [z0,z1]``."""
    return [(x0, z0), (x1, z0), (x1, z1), (x0, z1)]


def centered_rect(w: float, d: float, cx: float = 0.0, cz: float = 0.0) -> list[tuple[float, float]]:
    return rect(cx - w / 2, cx + w / 2, cz - d / 2, cz + d / 2)


def circle(r: float, n: int = 24, cx: float = 0.0, cz: float = 0.0, sx: float = 1.0,
           sz: float = 1.0) -> list[tuple[float, float]]:
    """Polygon with ``n`` vertices of an (elliptic) disc, as the lathe builds it."""
    t = np.arange(n) * 2 * np.pi / n
    return [(float(cx + r * sx * np.cos(a)), float(cz + r * sz * np.sin(a))) for a in t]


def top(h: float, polygon: list[tuple[float, float]]) -> AnalyticRegion:
    return AnalyticRegion(h, polygon, TOP_CLEARANCE, True)


# --- colours ------------------------------------------------------------------------

PALETTES: dict[str, tuple[RGBA, ...]] = {
    "wood": ((150, 111, 51, 255), (120, 84, 48, 255), (186, 140, 99, 255), (92, 64, 51, 255),
             (205, 170, 125, 255)),
    "fabric": ((70, 90, 120, 255), (140, 140, 135, 255), (160, 70, 60, 255), (90, 120, 80, 255),
               (190, 175, 150, 255), (60, 60, 70, 255)),
    "light": ((235, 230, 220, 255), (220, 220, 225, 255), (245, 245, 240, 255)),
    "metal": ((160, 160, 165, 255), (120, 120, 128, 255), (190, 190, 195, 255)),
    "plastic": ((230, 230, 230, 255), (40, 40, 45, 255), (200, 60, 50, 255), (60, 110, 180, 255)),
    "ceramic": ((240, 240, 235, 255), (200, 215, 225, 255), (220, 200, 170, 255), (110, 140, 160, 255)),
    "glass": ((200, 225, 235, 255),),
    "stone": ((200, 200, 195, 255), (90, 90, 95, 255), (230, 225, 215, 255)),
    "paper": ((180, 50, 50, 255), (50, 90, 150, 255), (60, 120, 70, 255), (200, 170, 60, 255),
              (120, 70, 130, 255), (40, 40, 40, 255)),
    "leaf": ((60, 130, 60, 255), (45, 110, 55, 255), (85, 150, 70, 255)),
}

NAMED_COLORS: dict[str, RGBA] = {
    "white": (240, 240, 238, 255), "black": (30, 30, 32, 255), "grey": (128, 128, 130, 255),
    "gray": (128, 128, 130, 255), "red": (180, 45, 40, 255), "blue": (50, 80, 160, 255),
    "navy": (30, 40, 80, 255), "green": (60, 130, 70, 255), "yellow": (225, 195, 60, 255),
    "orange": (220, 120, 40, 255), "pink": (225, 150, 170, 255), "purple": (120, 70, 140, 255),
    "brown": (120, 80, 50, 255), "beige": (215, 200, 170, 255), "cream": (240, 230, 205, 255),
    "teal": (40, 130, 130, 255), "oak": (186, 140, 99, 255), "walnut": (92, 64, 51, 255),
    "pine": (215, 180, 130, 255), "cherry": (140, 60, 40, 255), "mahogany": (100, 40, 30, 255),
    "silver": (190, 190, 195, 255), "gold": (200, 165, 70, 255), "brass": (180, 150, 80, 255),
    "chrome": (200, 200, 205, 255),
}

MATERIAL_WORDS: dict[str, str] = {
    "wooden": "wood", "wood": "wood", "oak": "wood", "walnut": "wood", "pine": "wood",
    "metal": "metal", "metallic": "metal", "steel": "metal", "iron": "metal", "chrome": "metal",
    "fabric": "fabric", "upholstered": "fabric", "velvet": "fabric", "linen": "fabric", "leather": "fabric",
    "plastic": "plastic", "ceramic": "ceramic", "porcelain": "ceramic", "glass": "glass",
    "marble": "stone", "stone": "stone", "concrete": "stone",
}


def parse_color(value: Any) -> RGBA | None:
    """RGBA from a colour name, ``#rrggbb`` or an RGB(A) sequence; ``None`` if unknown."""
    if value is None:
        return None
    if isinstance(value, str):
        v = value.strip().lower()
        if v in NAMED_COLORS:
            return NAMED_COLORS[v]
        if v.startswith("#") and len(v) == 7:
            try:
                return (int(v[1:3], 16), int(v[3:5], 16), int(v[5:7], 16), 255)
            except ValueError:
                return None
        return None
    try:
        c = [int(x) for x in value]
    except (TypeError, ValueError):
        return None
    if len(c) == 3:
        c.append(255)
    return tuple(int(np.clip(x, 0, 255)) for x in c[:4]) if len(c) == 4 else None  # type: ignore[return-value]


@dataclass
class Style:
    """Style parameters of one build; unknown keys are kept in ``extra``.

    ``color`` overrides the main material colour; ``material`` picks its
    palette. Generators read the structural keys they understand
    (``levels``, ``back``, ``doors``, ``drawers``, ``shape``, ``seats``,
    ``columns``, ``rows``, ``shelf``) with :meth:`get`.
    """

    rng: np.random.Generator
    category: str
    values: dict[str, Any] = field(default_factory=dict)

    def get(self, key: str, default: Any = None) -> Any:
        v = self.values.get(key)
        return default if v is None else v

    def int(self, key: str, default: int, lo: int = 0, hi: int = 50) -> int:
        try:
            return int(np.clip(int(self.get(key, default)), lo, hi))
        except (TypeError, ValueError):
            return default

    def flag(self, key: str, default: bool) -> bool:
        v = self.get(key, default)
        if isinstance(v, str):
            return v.strip().lower() in ("1", "true", "yes", "on")
        return bool(v)

    def pick(self, options):
        return options[int(self.rng.integers(len(options)))]

    def color(self, material: str = "wood") -> RGBA:
        """The main colour: the ``color`` style, else one of the ``material`` (or given) palette."""
        c = parse_color(self.get("color"))
        if c is not None:
            return c
        mat = self.get("material", material)
        return self.pick(PALETTES.get(mat, PALETTES[material]))

    def accent(self, material: str) -> RGBA:
        """A secondary colour from ``material``'s palette (not overridden by ``color``)."""
        return self.pick(PALETTES[material])


Builder = Callable[[float, float, float, Style], tuple[list[trimesh.Trimesh], list[AnalyticRegion]]]
GENERATORS: dict[str, Builder] = {}
STYLE_KEYS: dict[str, tuple[str, ...]] = {}
"""Generator name -> the structural style keys it understands."""


def generator(*names: str, keys: tuple[str, ...] = ()) -> Callable[[Builder], Builder]:
    """Register a builder for one or more category names."""

    def deco(fn: Builder) -> Builder:
        for n in names:
            GENERATORS[n] = fn
            STYLE_KEYS[n] = ("color", "material", *keys)
        return fn

    return deco


METAL: RGBA = (160, 160, 165, 255)
DARK: RGBA = (40, 40, 45, 255)
WHITE: RGBA = (240, 240, 238, 255)
GLASS: RGBA = (190, 215, 230, 255)
BULB: RGBA = (255, 240, 200, 255)

"""Procedural, part-based asset generators.

``generate(category, dims, seed, **style)`` returns a :class:`ProceduralAsset`:
a clean mesh (per-part colours, origin at the bottom centre, front +Z, metres)
plus the analytic support regions it was built with.

Generators are registered with :func:`generator`; a category without its own
generator uses the one of its closest registered ancestor (see
:mod:`hsm.categories`), and finally a plain coloured box.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import trimesh

from .. import categories as cats
from .parts import RGBA, assemble, box, cylinder, legs

WOODS: tuple[RGBA, ...] = ((150, 111, 51, 255), (120, 84, 48, 255), (186, 140, 99, 255), (92, 64, 51, 255))
FABRICS: tuple[RGBA, ...] = ((70, 90, 120, 255), (140, 140, 135, 255), (160, 70, 60, 255), (90, 120, 80, 255))
LIGHT: tuple[RGBA, ...] = ((235, 230, 220, 255), (220, 220, 225, 255))
METAL: RGBA = (160, 160, 165, 255)
DARK: RGBA = (40, 40, 45, 255)


@dataclass
class AnalyticRegion:
    """A support surface as built: top at ``height``, ``polygon`` in asset XZ."""

    height: float
    polygon: list[tuple[float, float]]
    clearance: float
    is_top: bool


@dataclass
class ProceduralAsset:
    category: str
    mesh: trimesh.Trimesh
    dimensions: tuple[float, float, float]
    regions: list[AnalyticRegion] = field(default_factory=list)
    params: dict[str, Any] = field(default_factory=dict)
    description: str = ""


Builder = Callable[[float, float, float, np.random.Generator, dict], tuple[list[trimesh.Trimesh], list[AnalyticRegion]]]
_GENERATORS: dict[str, Builder] = {}

TOP_CLEARANCE = 0.5


def generator(*names: str) -> Callable[[Builder], Builder]:
    """Register a builder for one or more category names."""

    def deco(fn: Builder) -> Builder:
        for n in names:
            _GENERATORS[n] = fn
        return fn

    return deco


def _rect(w: float, d: float, cx: float = 0.0, cz: float = 0.0) -> list[tuple[float, float]]:
    return [(cx - w / 2, cz - d / 2), (cx + w / 2, cz - d / 2), (cx + w / 2, cz + d / 2), (cx - w / 2, cz + d / 2)]


def _pick(rng: np.random.Generator, options):
    return options[int(rng.integers(len(options)))]


# --- generators ---------------------------------------------------------------

@generator("table", "coffee_table", "side_table", "dining_table", "console_table", "nightstand_open")
def _table(w, h, d, rng, style):
    wood = style.get("color") or _pick(rng, WOODS)
    top_t = min(0.04, h * 0.1)
    leg_t = max(0.03, min(w, d) * 0.06)
    parts = [box((w, top_t, d), (0, h - top_t / 2, 0), wood, "top")]
    parts += legs(w, d, h - top_t, leg_t, min(0.03, min(w, d) * 0.05), wood)
    return parts, [AnalyticRegion(h, _rect(w, d), TOP_CLEARANCE, True)]


@generator("desk", "l_shaped_desk")
def _desk(w, h, d, rng, style):
    wood = style.get("color") or _pick(rng, WOODS)
    top_t = 0.035
    side_t = 0.03
    parts = [box((w, top_t, d), (0, h - top_t / 2, 0), wood, "top"),
             box((side_t, h - top_t, d), (-w / 2 + side_t / 2, (h - top_t) / 2, 0), wood, "side"),
             box((side_t, h - top_t, d), (w / 2 - side_t / 2, (h - top_t) / 2, 0), wood, "side"),
             box((w - 2 * side_t, 0.4 * h, 0.02), (0, h - top_t - 0.2 * h, -d / 2 + 0.01), wood, "back")]
    return parts, [AnalyticRegion(h, _rect(w, d), TOP_CLEARANCE, True)]


@generator("cabinet", "nightstand", "dresser", "sideboard", "filing_cabinet", "counter", "kitchen_island",
           "sink", "stove", "toy_chest", "dishwasher", "washing_machine")
def _cabinet(w, h, d, rng, style):
    body = style.get("color") or _pick(rng, WOODS + LIGHT)
    plinth = min(0.08, h * 0.1)
    top_t = 0.03
    parts = [box((w * 0.96, plinth, d * 0.9), (0, plinth / 2, -d * 0.03), DARK, "plinth"),
             box((w, h - plinth - top_t, d), (0, plinth + (h - plinth - top_t) / 2, 0), body, "carcass"),
             box((w, top_t, d), (0, h - top_t / 2, 0), _pick(rng, WOODS), "top")]
    n_drawers = int(style.get("drawers", max(1, round((h - plinth) / 0.25))))
    fh = (h - plinth - top_t) / n_drawers
    for k in range(n_drawers):
        y = plinth + fh * (k + 0.5)
        parts.append(box((w * 0.94, fh * 0.9, 0.015), (0, y, d / 2 + 0.0075), body, "drawer"))
        parts.append(box((w * 0.2, 0.02, 0.02), (0, y, d / 2 + 0.025), METAL, "handle"))
    return parts, [AnalyticRegion(h, _rect(w, d), TOP_CLEARANCE, True)]


@generator("bookshelf", "shelving_unit", "tv_stand", "shoe_rack", "wardrobe")
def _shelf(w, h, d, rng, style):
    wood = style.get("color") or _pick(rng, WOODS)
    t = 0.02
    levels = int(style.get("levels", max(2, round(h / 0.35))))
    parts = [box((t, h, d), (-w / 2 + t / 2, h / 2, 0), wood, "side"),
             box((t, h, d), (w / 2 - t / 2, h / 2, 0), wood, "side"),
             box((w, h, 0.01), (0, h / 2, -d / 2 + 0.005), wood, "back")]
    regions = []
    inner_w, inner_d = w - 2 * t, d - 0.01
    gap = (h - t) / levels
    for k in range(levels + 1):
        y = k * gap
        parts.append(box((inner_w, t, inner_d), (0, y + t / 2, 0.005), wood, "shelf"))
        if k < levels:
            regions.append(AnalyticRegion(y + t, _rect(inner_w, inner_d, 0, 0.005), gap - t, False))
    # the top board covers the full width
    parts.append(box((w, t, d), (0, h - t / 2, 0), wood, "top"))
    regions.append(AnalyticRegion(h, _rect(w, d), TOP_CLEARANCE, True))
    return parts, regions


@generator("bed", "bunk_bed", "crib")
def _bed(w, h, d, rng, style):
    wood = style.get("color") or _pick(rng, WOODS)
    sheet = _pick(rng, LIGHT)
    frame_h = 0.3
    mat_h = 0.22
    head_h = max(h, frame_h + mat_h + 0.3)
    parts = [box((w, frame_h, d - 0.05), (0, frame_h / 2, 0.025), wood, "frame"),
             box((w - 0.04, mat_h, d - 0.1), (0, frame_h + mat_h / 2, 0.04), sheet, "mattress"),
             box((w, head_h, 0.05), (0, head_h / 2, -d / 2 + 0.025), wood, "headboard"),
             box((w * 0.35, 0.12, 0.3), (-w * 0.22, frame_h + mat_h + 0.06, -d / 2 + 0.25), LIGHT[1], "pillow"),
             box((w * 0.35, 0.12, 0.3), (w * 0.22, frame_h + mat_h + 0.06, -d / 2 + 0.25), LIGHT[1], "pillow")]
    top = frame_h + mat_h
    return parts, [AnalyticRegion(top, _rect(w - 0.04, d - 0.1, 0, 0.04), TOP_CLEARANCE, True)]


@generator("chair", "dining_chair", "office_chair", "bar_stool", "stool")
def _chair(w, h, d, rng, style):
    wood = style.get("color") or _pick(rng, WOODS)
    seat_h = min(0.46, h * 0.5) if h > 0.6 else h
    seat_t = 0.04
    parts = [box((w, seat_t, d), (0, seat_h - seat_t / 2, 0), wood, "seat")]
    parts += legs(w, d, seat_h - seat_t, 0.035, 0.01, wood)
    if h > seat_h + 0.1:
        parts.append(box((w, h - seat_h, 0.04), (0, seat_h + (h - seat_h) / 2, -d / 2 + 0.02), wood, "back"))
    return parts, []


@generator("sofa", "loveseat", "sectional_sofa", "armchair", "recliner", "bench", "bean_bag")
def _sofa(w, h, d, rng, style):
    fabric = style.get("color") or _pick(rng, FABRICS)
    base_h = min(0.42, h * 0.5)
    arm_w = min(0.18, w * 0.12)
    back_d = min(0.2, d * 0.25)
    parts = [box((w, 0.08, d), (0, 0.04, 0), DARK, "base"),
             box((w - 2 * arm_w, base_h - 0.08, d - back_d), (0, 0.08 + (base_h - 0.08) / 2, back_d / 2), fabric,
                 "cushion"),
             box((w, h, back_d), (0, h / 2, -d / 2 + back_d / 2), fabric, "back"),
             box((arm_w, h * 0.7, d), (-w / 2 + arm_w / 2, h * 0.35, 0), fabric, "arm"),
             box((arm_w, h * 0.7, d), (w / 2 - arm_w / 2, h * 0.35, 0), fabric, "arm")]
    return parts, []


@generator("floor_lamp", "table_lamp", "desk_lamp", "lamp")
def _lamp(w, h, d, rng, style):
    r = min(w, d) / 2
    parts = [cylinder(r * 0.6, 0.03, (0, 0, 0), DARK, "base"),
             cylinder(0.012, h * 0.75, (0, 0.03, 0), METAL, "pole"),
             cylinder(r, h * 0.25, (0, h * 0.75, 0), LIGHT[0], "shade")]
    return parts, []


@generator("plant", "potted_plant")
def _plant(w, h, d, rng, style):
    r = min(w, d) / 2
    pot_h = h * 0.3
    parts = [cylinder(r * 0.7, pot_h, (0, 0, 0), (170, 90, 60, 255), "pot")]
    foliage = trimesh.creation.icosphere(subdivisions=1, radius=1.0)
    foliage.apply_scale([r, (h - pot_h) / 2, r])
    foliage.apply_translation([0, pot_h + (h - pot_h) / 2, 0])
    from .parts import _paint

    parts.append(_paint(foliage, (60, 130, 60, 255), "foliage"))
    return parts, []


@generator("rug", "play_mat")
def _rug(w, h, d, rng, style):
    return [box((w, h, d), (0, h / 2, 0), style.get("color") or _pick(rng, FABRICS), "rug")], []


@generator("painting", "poster", "mirror", "tv", "whiteboard", "clock", "picture_frame")
def _flat(w, h, d, rng, style):
    frame = DARK if style.get("category") in ("tv",) else _pick(rng, WOODS)
    face = {"mirror": (200, 220, 230, 255), "tv": (15, 15, 20, 255), "whiteboard": (245, 245, 245, 255)}.get(
        style.get("category", ""), _pick(rng, FABRICS))
    parts = [box((w, h, d * 0.6), (0, h / 2, d * 0.3), frame, "frame"),
             box((w * 0.92, h * 0.9, d * 0.4), (0, h / 2, d * 0.8), face, "face")]
    return parts, []


def _fallback(w, h, d, rng, style):
    return [box((w, h, d), (0, h / 2, 0), style.get("color") or _pick(rng, WOODS + FABRICS), "body")], []


def generator_for(category: str) -> tuple[str, Builder]:
    """Builder for a category, walking up its ancestors; a box when none is registered."""
    name: str | None = category
    seen = set()
    while name and name not in seen:
        seen.add(name)
        if name in _GENERATORS:
            return name, _GENERATORS[name]
        try:
            name = cats.get(name).parent
        except KeyError:
            break
    return "box", _fallback


def style_seed(category: str, seed: int) -> int:
    """Deterministic per-category style seed (stable across runs and machines)."""
    h = hashlib.sha256(f"{category}:{seed}".encode()).digest()
    return int.from_bytes(h[:4], "little")


def generate(category: str, dims: tuple[float, float, float], seed: int = 0, **style: Any) -> ProceduralAsset:
    """Build the mesh of ``category`` with extent ``dims = (w, h, d)`` metres.

    The mesh's origin is the bottom centre, its front faces +Z, and its bounding
    box is exactly ``dims``.
    """
    w, h, d = (float(x) for x in dims)
    if not (w > 0 and h > 0 and d > 0):
        raise ValueError(f"dimensions must be positive, got {dims}")
    gen_name, builder = generator_for(category)
    rng = np.random.default_rng(style_seed(category, seed))
    parts, regions = builder(w, h, d, rng, {**style, "category": category})
    mesh = assemble(parts)
    mesh, shift, scale = _fit_to_dims(mesh, (w, h, d))
    regions = [AnalyticRegion((r.height + shift[1]) * scale[1],
                              [((x + shift[0]) * scale[0], (z + shift[2]) * scale[2]) for x, z in r.polygon],
                              r.clearance if r.is_top else r.clearance * scale[1], r.is_top) for r in regions]
    return ProceduralAsset(category=category, mesh=mesh, dimensions=(w, h, d), regions=regions,
                           params={"seed": seed, "generator": gen_name, **style},
                           description=f"procedural {category.replace('_', ' ')}")


def _fit_to_dims(mesh: trimesh.Trimesh, dims: tuple[float, float, float]) -> tuple[trimesh.Trimesh, np.ndarray, np.ndarray]:
    """Re-centre to bottom-centre origin and scale so the bounds equal ``dims`` exactly.

    Builders are written to fit already; this removes rounding and protruding
    handles so a scene's dimensions are the mesh's true extent. Returns the mesh
    the translation applied first and the per-axis scale applied after it.
    """
    lo, hi = mesh.bounds
    ext = hi - lo
    s = np.asarray(dims, dtype=float) / np.maximum(ext, 1e-9)
    shift = np.array([-(lo[0] + hi[0]) / 2, -lo[1], -(lo[2] + hi[2]) / 2])
    mesh.apply_translation(shift)
    if not np.allclose(s, 1.0):
        mesh.apply_transform(np.diag([*s, 1.0]))
    return mesh, shift, s

"""Shared types of the procedural generators: regions, the registry, styles, palettes.

A *builder* takes the target extent ``(w, h, d)`` in metres, a seeded
:class:`numpy.random.Generator` and a :class:`Style`, and returns its parts
(see :mod:`hsm.assets.parts`) and the analytic support regions it built.
Builders keep every part inside ``[-w/2, w/2] × [0, h] × [-d/2, d/2]`` so the
regions they report are exact.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import shapely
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
    holes: list[list[tuple[float, float]]] = field(default_factory=list)
    """Rings cut out of ``polygon`` (a post or a column through the surface), asset XZ."""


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
    """Register a builder for one or more category names.

    The registered builder reports the regions :func:`surface_regions` derives
    from its parts (every usable flat surface, by :data:`SURFACE_RULE`); the
    regions the builder declares by hand only contribute their ``enclosed``
    flags. The hand-written builder stays reachable as ``__wrapped__``.
    """

    def deco(fn: Builder) -> Builder:
        @functools.wraps(fn)
        def derived(w: float, h: float, d: float, s: Style):
            parts, declared = fn(w, h, d, s)
            return parts, surface_regions(parts, declared)

        for n in names:
            GENERATORS[n] = derived
            STYLE_KEYS[n] = ("color", "material", *keys)
        return derived

    return deco


# --- analytic support surfaces of a part list ----------------------------------------

@dataclass(frozen=True)
class SurfaceRule:
    """Which flat surfaces count as support regions (the same rule as the hand annotations).

    A region is an upward face that is horizontal within ``normal_tol``, holds
    a ``min_extent`` square (no narrower anywhere), has at least ``min_area``
    and ``min_clearance`` of free height above it. Lengths metres, areas m².
    """

    min_extent: float = 0.05
    min_area: float = 0.01
    min_clearance: float = 0.05
    seam: float = 0.009
    """Gaps narrower than this between coplanar pieces (1 cm exclusive) are closed."""
    level_tol: float = 0.005
    """Faces within this height of a level's lowest face join it (a 1 mm cushion on a seat is one
    surface); the level's height is its highest face."""
    normal_tol: float = 1e-6
    """A face is horizontal if its normal's +Y component is at least ``1 - normal_tol``."""
    top_cover_max: float = 0.3
    """Covered on at most this share: one top surface; at least ``1 -`` this: one covered surface;
    in between: a covered part and an open top part."""
    top_clearance: float = TOP_CLEARANCE


SURFACE_RULE = SurfaceRule()


@dataclass
class _Part:
    mesh: trimesh.Trimesh
    lo: np.ndarray
    hi: np.ndarray

    @functools.cached_property
    def footprint(self) -> shapely.Geometry:
        """Exact XZ projection of the (closed) part: the union of its upward-facing triangles' projections.

        Computed when a level first needs it (most parts never stand on or over a usable level)."""
        return _projection(_upward(self.mesh.triangles, self.mesh.face_normals)[:, :, [0, 2]])


def _upward(tris: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """The triangles facing up: over a closed surface they project onto exactly the solid's footprint."""
    return tris[normals[:, 1] > 1e-9]


def _projection(tris_xz: np.ndarray) -> shapely.Geometry:
    """Union of triangles ``(n, 3, 2)`` in XZ, zero-area ones left out."""
    e1, e2 = tris_xz[:, 1] - tris_xz[:, 0], tris_xz[:, 2] - tris_xz[:, 0]
    keep = np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) > 1e-14
    if not keep.any():
        return shapely.Polygon()
    return shapely.make_valid(shapely.union_all(shapely.polygons(tris_xz[keep])))


def _up_faces(m: trimesh.Trimesh, rule: SurfaceRule) -> list[tuple[float, shapely.Geometry]]:
    """``(height, XZ polygon)`` of each exactly horizontal, upward face group of one part."""
    up = np.flatnonzero(m.face_normals[:, 1] >= 1.0 - rule.normal_tol)
    if len(up) == 0:
        return []
    tris = m.triangles[up]
    ys = tris[:, :, 1].mean(axis=1)
    out = []
    for y in np.unique(np.round(ys, 6)):
        sel = np.abs(ys - y) < 1e-6
        out.append((float(y), _projection(tris[sel][:, :, [0, 2]])))
    return out


def _polys(g: shapely.Geometry) -> list[shapely.Polygon]:
    if g.is_empty:
        return []
    if isinstance(g, shapely.Polygon):
        return [g] if g.area > 0 else []
    return [p for sub in getattr(g, "geoms", []) for p in _polys(sub)]


def _usable(g: shapely.Geometry, rule: SurfaceRule) -> list[shapely.Polygon]:
    """Parts of ``g`` that hold a ``min_extent`` square and have ``min_area`` (an opening, mitred joins)."""
    r = rule.min_extent / 2
    polys = _polys(g)  # a difference may leave lines and points beside the polygons: keep the polygons
    if not polys:
        return []
    g = polys[0] if len(polys) == 1 else shapely.union_all(polys)
    opened = g.buffer(-r, join_style="mitre").buffer(r, join_style="mitre").intersection(g)
    return [p for p in _polys(opened) if p.area >= rule.min_area]


def surface_regions(parts: Sequence[trimesh.Trimesh], declared: Sequence[AnalyticRegion] = (),
                    rule: SurfaceRule = SURFACE_RULE) -> list[AnalyticRegion]:
    """Every usable flat surface of a part-based asset, from the parts' exact geometry.

    For each part, its horizontal upward faces; coplanar pieces of several
    parts at one height are one level (seams under ``rule.seam`` closed). A
    level loses the footprint of every part that rises through it or stands
    on it (a post, a pillow on a mattress, a duvet sunk into it). Parts wholly
    above it cover it with a clearance = their bottom minus its height; the
    covered share decides top / covered / split (``rule.top_cover_max``).
    Covered parts get the smallest clearance of what covers them; those under
    ``min_clearance`` are not regions. ``declared`` regions marked
    ``enclosed`` (behind closed doors) mark the derived regions they overlap.
    """
    info = [_Part(p, p.bounds[0], p.bounds[1]) for p in parts]
    faces = sorted(((y, i, g) for i, p in enumerate(parts) for y, g in _up_faces(p, rule)), key=lambda t: t[0])
    levels: list[list[tuple[float, int, shapely.Geometry]]] = []
    for f in faces:
        if levels and f[0] - levels[-1][0][0] <= rule.level_tol:
            levels[-1].append(f)
        else:
            levels.append([f])
    out: list[AnalyticRegion] = []
    for lv in levels:
        y = max(f[0] for f in lv)
        # a level too small to hold a region (a bottle cap, a knob) cannot become one: skip the costly part tests
        lo = np.min([f[2].bounds[:2] for f in lv if not f[2].is_empty] or [(0.0, 0.0)], axis=0)
        hi = np.max([f[2].bounds[2:] for f in lv if not f[2].is_empty] or [(0.0, 0.0)], axis=0)
        if (hi - lo).min() < rule.min_extent or sum(f[2].area for f in lv) < rule.min_area:
            continue
        shape = shapely.union_all([f[2] for f in lv])
        if rule.seam > 0:
            shape = shape.buffer(rule.seam / 2, join_style="mitre").buffer(-rule.seam / 2, join_style="mitre")
        blocked, covers = [], []
        x0, z0, x1, z1 = shape.bounds if not shape.is_empty else (0, 0, 0, 0)
        for j, q in enumerate(info):
            if q.hi[1] <= y + 1e-6 or q.hi[0] <= x0 or q.lo[0] >= x1 or q.hi[2] <= z0 or q.lo[2] >= z1:
                continue  # below the level or beside it
            for gap, foot in _above(parts[j], q, y, rule.min_clearance):
                if foot.is_empty:
                    continue
                (blocked.append(foot) if gap < rule.min_clearance else covers.append((gap, foot)))
        if blocked:
            shape = shape.difference(shapely.union_all(blocked))
        for poly in _usable(shape, rule):
            out += _classify(y, poly, covers, rule)
    for r in out:
        r.enclosed = any(e.enclosed and abs(e.height - r.height) <= 2e-3
                         and shapely.Polygon(e.polygon).intersection(shapely.Polygon(r.polygon)).area
                         >= 0.5 * shapely.Polygon(r.polygon).area for e in declared)
    return out


def _above(part: trimesh.Trimesh, q: _Part, y: float, min_clearance: float
           ) -> list[tuple[float, shapely.Geometry]]:
    """``(gap, XZ footprint)`` pieces of a part over a level at ``y``: the gap (metres, may be negative) from
    the level to the piece's underside.

    A part wholly above is one piece. A part that reaches below ``y`` (a leg through a shelf, a backrest
    raised from a bed deck) is sliced: what lies within ``min_clearance`` above the level blocks it, what
    lies higher covers it with its own gap, so the space under a slanted part is not lost.
    """
    flat = q.hi[1] - q.lo[1] < 1e-6 or _is_box(part)
    if q.lo[1] >= y and (q.lo[1] >= y + min_clearance or flat):
        return [(float(q.lo[1] - y), q.footprint)]
    if q.lo[1] >= y:
        rough = [(float(q.lo[1] - y), q.footprint)]
    else:
        tris = part.triangles
        sel = tris[:, :, 1].max(axis=1) > y + 1e-6
        rough = [(float(tris[sel][:, :, 1].min() - y),
                  _projection(_upward(tris[sel], part.face_normals[sel])[:, :, [0, 2]]))]
    if q.hi[1] <= y + min_clearance or (flat and q.lo[1] < y):
        return rough
    try:
        upper = part if q.lo[1] >= y else trimesh.intersections.slice_mesh_plane(part, [0, 1, 0], [0, y, 0], cap=True)
        cut = y + min_clearance
        near = trimesh.intersections.slice_mesh_plane(upper, [0, -1, 0], [0, cut, 0], cap=True)
        far = trimesh.intersections.slice_mesh_plane(upper, [0, 1, 0], [0, cut, 0], cap=True)
    except (ValueError, IndexError):  # a slice trimesh cannot cap: keep the conservative answer
        return rough
    out = []
    for piece, gap in ((near, -1.0), (far, None)):
        if piece is None or len(piece.faces) == 0:
            continue
        g = max(float(piece.bounds[0][1] - y), min_clearance) if gap is None else gap  # far: at least the cut
        out.append((g, _projection(_upward(piece.triangles, piece.face_normals)[:, :, [0, 2]])))
    return out or rough


def _is_box(m: trimesh.Trimesh) -> bool:
    """An axis-aligned box (12 triangles, every normal along an axis): slicing it changes nothing."""
    return len(m.faces) == 12 and bool(np.all(np.abs(m.face_normals).max(axis=1) > 1 - 1e-9))


def _classify(y: float, poly: shapely.Polygon, covers: list[tuple[float, shapely.Geometry]],
              rule: SurfaceRule) -> list[AnalyticRegion]:
    """Top, covered, or a covered and an open part, by the share of ``poly`` under ``covers``."""
    over = [(c, poly.intersection(f)) for c, f in covers]
    over = [(c, g) for c, g in over if g.area > 1e-9]
    if not over:
        return [_make(y, poly, rule.top_clearance, True)]
    cover = shapely.union_all([g for _, g in over])
    share = cover.area / poly.area
    if share <= rule.top_cover_max:
        return [_make(y, poly, rule.top_clearance, True)]
    if share >= 1 - rule.top_cover_max:
        clr = min(c for c, _ in over)
        return [_make(y, poly, clr, False)] if clr >= rule.min_clearance else []
    res = [_make(y, p, rule.top_clearance, True) for p in _usable(poly.difference(cover), rule)]
    for p in _usable(poly.intersection(cover), rule):
        clr = min(c for c, g in over if g.intersection(p).area > 1e-9)
        if clr >= rule.min_clearance:
            res.append(_make(y, p, clr, False))
    return res


def _make(y: float, poly: shapely.Polygon, clearance: float, is_top: bool) -> AnalyticRegion:
    poly = shapely.geometry.polygon.orient(poly.simplify(1e-7), 1.0)

    def ring(r) -> list[tuple[float, float]]:
        return [(float(x), float(z)) for x, z in np.asarray(r.coords)[:-1]]

    return AnalyticRegion(float(y), ring(poly.exterior), float(clearance), bool(is_top),
                          holes=[ring(r) for r in poly.interiors])


METAL: RGBA = (160, 160, 165, 255)
DARK: RGBA = (40, 40, 45, 255)
WHITE: RGBA = (240, 240, 238, 255)
GLASS: RGBA = (190, 215, 230, 255)
BULB: RGBA = (255, 240, 200, 255)

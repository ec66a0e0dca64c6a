"""What makes a horizontal surface a usable support region: the rule shared by the extractor,
the hand annotations and the procedural library's ground truth.

Every candidate surface that is not a region gets one reason code (:data:`REASONS`):

* ``fragment``: under ``fragment_area`` (handles, knobs, edge bevels);
* ``narrow``: holds no ``min_width`` square anywhere (rails, rungs, caps, trims, backrest tops);
* ``low_step``: less than ``low_step`` above the object's bottom on an object that rises higher,
  and not a bottom shelf (pedestal and trestle feet, plinths);
* ``seen_through_gap``: visible only through the gaps of a merged surface above it (the frame
  under a plank table top);
* ``covered``: no free room above it (less than ``t_clear``), or boxed in on every side;
* ``object_on_surface``: the top of a separable part resting on a surface (books on a shelf).

The geometric parts of the rule live here as small functions on polygons (XZ, metres), so that
the ground truth of the procedural library (exact polygons from the parts) can be filtered by
exactly the same code as the extractor's candidates.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np
import shapely

from .config import RegionConfig

Reason = Literal["narrow", "low_step", "fragment", "seen_through_gap", "covered", "object_on_surface"]
REASONS: tuple[Reason, ...] = ("narrow", "low_step", "fragment", "seen_through_gap", "covered", "object_on_surface")


def polygons(g: shapely.Geometry) -> list[shapely.Polygon]:
    """The non-empty polygons of any geometry (collections flattened)."""
    if g is None or g.is_empty:
        return []
    if isinstance(g, shapely.Polygon):
        return [g] if g.area > 0 else []
    return [p for sub in getattr(g, "geoms", []) for p in polygons(sub)]


def is_rectangle(poly: shapely.Polygon) -> bool:
    """A polygon without holes that fills its minimum rotated rectangle."""
    return len(poly.interiors) == 0 and poly.area >= (1 - 1e-9) * poly.minimum_rotated_rectangle.area


def rectangle_sides(poly: shapely.Geometry) -> tuple[float, float]:
    """Sides of the minimum rotated rectangle, ascending (metres)."""
    r = poly.minimum_rotated_rectangle
    if not isinstance(r, shapely.Polygon):
        return (0.0, float(r.length))
    c = np.asarray(r.exterior.coords)
    a, b = float(np.linalg.norm(c[1] - c[0])), float(np.linalg.norm(c[2] - c[1]))
    return (min(a, b), max(a, b))


def opening(poly: shapely.Polygon, width: float) -> list[shapely.Polygon]:
    """The parts of ``poly`` that a ``width`` square can reach: a morphological opening by
    ``width / 2`` with mitred joins (rectangles stay exact), clipped to ``poly``."""
    if width <= 0:
        return [poly]
    if is_rectangle(poly):  # the opening of a rectangle is itself or nothing
        return [poly] if rectangle_sides(poly)[0] >= width - 1e-9 else []
    r = width / 2
    with np.errstate(divide="ignore", invalid="ignore"):  # GEOS on slivers: harmless float flags
        inner = poly.buffer(-r, join_style="mitre")
        if inner.is_empty:
            return []
        return polygons(inner.buffer(r, join_style="mitre").intersection(poly))


def close(g: shapely.Geometry, gap: float, force: bool = False) -> shapely.Geometry:
    """Morphological closing by a disk: fill gaps, slits and notches narrower than ``gap`` (metres).

    A single polygon without holes has no gap between pieces to close; it is returned as is (its
    notches are real, or removed later by the opening) unless ``force``. Round joins: mitred ones
    leave hairline slits in jagged gaps. Only what the closing adds is used (the gaps), so the faces
    themselves stay exact.
    """
    if gap <= 0 or g.is_empty or (not force and isinstance(g, shapely.Polygon) and not g.interiors):
        return g
    return g.buffer(gap / 2, quad_segs=4).buffer(-gap / 2, quad_segs=4)


def gap_fill(
    shape: shapely.Geometry,
    gap: float,
    open_parts: Callable[[list[shapely.Polygon]], list[shapely.Geometry]],
    faces: shapely.Geometry | None = None,
) -> shapely.Geometry:
    """The gaps of at most ``gap`` in ``shape`` (XZ) through which nothing rises:
    ``open_parts(gap polygons)`` returns the open part of each (a post or a board standing in a gap
    between two shelf boards keeps them apart). Where ``faces`` (the surface before what rests on
    it was cut out) are, the gap is a footprint, not a gap, and is not looked at."""
    closed = close(shape, gap)
    if closed is shape:
        return shapely.Polygon()
    rest = closed.difference(shape if faces is None else shapely.union_all([shape, faces]))
    # a gap lies between pieces (or fills a slit or a hole): almost all its outline is the shape's; what the
    # closing adds in a concave corner (a fillet) touches it along only about half of its outline
    cand = [g for g in polygons(rest) if g.area > 1e-8]
    gaps = [g for g, share in zip(cand, _outline_on(cand, polygons(shape)), strict=True) if share >= 0.75]
    if not gaps:
        return shapely.Polygon()
    kept = [g for g in open_parts(gaps) if not g.is_empty]
    return shapely.union_all(kept) if kept else shapely.Polygon()


def _outline_on(gaps: list[shapely.Polygon], pieces: list[shapely.Polygon], tol: float = 1e-6) -> np.ndarray:
    """Share of each gap's outline (all rings) within ``tol`` (metres) of the outlines of ``pieces``.

    The gaps come from an overlay with the pieces, so each edge of a gap's outline runs either along
    a piece's outline or away from it: an edge counts by its midpoint."""
    if not gaps:
        return np.zeros(0)
    rings, owner = shapely.get_rings(np.asarray(gaps, dtype=object), return_index=True)
    xy, ring = shapely.get_coordinates(rings, return_index=True)
    same = ring[1:] == ring[:-1]  # consecutive points of one ring: an edge
    a, b = xy[:-1][same], xy[1:][same]
    gap = owner[ring[:-1][same]]
    length = np.hypot(*(b - a).T)
    edge = shapely.MultiLineString([r for p in pieces for r in shapely.get_rings(p)])
    shapely.prepare(edge)
    mid = (a + b) / 2
    on = shapely.dwithin(edge, shapely.points(mid), tol)
    total = np.bincount(gap, weights=length, minlength=len(gaps))
    along = np.bincount(gap, weights=length * on, minlength=len(gaps))
    return np.asarray(along / np.maximum(total, 1e-300))


def face_cover(poly: shapely.Geometry, faces: shapely.Geometry | None) -> float:
    """Share of ``poly`` covered by ``faces`` (the actual upward faces; 1 when not given)."""
    if faces is None or poly.area <= 0:
        return 1.0
    return float(poly.intersection(faces).area / poly.area)


def usable_parts(
    poly: shapely.Polygon, config: RegionConfig, faces: shapely.Geometry | None = None
) -> tuple[list[shapely.Polygon], Reason | None]:
    """The usable parts of one candidate polygon, or why it has none.

    ``faces`` are the actual upward faces under ``poly`` when ``poly`` merges pieces across gaps:
    a part covered by them on less than ``min_face_cover`` is replaced by the usable parts of its
    faces alone (so a frame or a row of rails is never filled in). Parts smaller than ``min_area``
    are left out. Returns ``([], reason)`` when nothing is usable.
    """
    if poly.area < config.fragment_area:
        return [], "fragment"
    out: list[shapely.Polygon] = []
    for part in opening(poly, config.min_width):
        if face_cover(part, faces) < config.min_face_cover:
            assert faces is not None
            out += [q for piece in polygons(part.intersection(faces)) for q in opening(piece, config.min_width)]
        else:
            out.append(part)
    out = [p for p in out if p.area >= config.min_area]
    if out:
        return out, None
    return [], "narrow"


def low_step_flags(
    heights: Sequence[float],
    areas: Sequence[float],
    tops: Sequence[bool],
    bottom: float,
    top: float,
    footprints: Sequence[float] | float,
    config: RegionConfig,
) -> list[bool]:
    """Which regions (their heights in metres, areas in m², top-surface flags) are low steps of an
    object spanning heights ``bottom..top`` (metres).

    A surface less than ``low_step`` above the object's bottom, on an object that rises above that
    band, is a step (a foot, a plinth, a trestle bar) unless it is a bottom shelf: covered by the
    object (not a top surface) and, together with the covered regions within ``2 × level_tol`` of
    its height, spanning at least ``shelf_share`` of the object's footprint box (``footprints``, m²,
    one for all regions or one per region).
    """
    n = len(heights)
    foot = [float(footprints)] * n if isinstance(footprints, (int, float)) else [float(f) for f in footprints]
    if top - bottom <= config.low_step:
        return [False] * n
    low = [h - bottom < config.low_step for h in heights]
    out = []
    for h, is_low, is_top, f in zip(heights, low, tops, foot, strict=True):
        if not is_low or is_top:
            out.append(is_low)
            continue
        level = sum(
            a
            for q, a, lw, t in zip(heights, areas, low, tops, strict=True)
            if lw and not t and abs(q - h) <= 2 * config.level_tol + 1e-9
        )
        out.append(level < config.shelf_share * f)
    return out


class _Region(Protocol):
    @property
    def height(self) -> float: ...
    @property
    def polygon(self) -> Sequence[tuple[float, float]]: ...
    @property
    def clearance(self) -> float: ...
    @property
    def is_top(self) -> bool: ...


@dataclass(frozen=True)
class RuledRegion:
    """A region that passed :func:`apply_rule` (XZ metres, like the input)."""

    height: float
    polygon: list[tuple[float, float]]
    holes: list[list[tuple[float, float]]]
    clearance: float
    is_top: bool


def apply_rule(
    regions: Sequence[_Region],
    bounds: np.ndarray,
    config: RegionConfig,
    open_parts: Callable[..., list[shapely.Geometry]] | None = None,
) -> tuple[list[RuledRegion], list[tuple[_Region | RuledRegion, Reason]]]:
    """The usable parts of exact regions (a procedural asset's analytic ones), by the rule above.

    ``bounds`` is the object's ``[[x0, y0, z0], [x1, y1, z1]]`` (metres). Regions at one height (and
    of one kind: top, or covered with the same clearance) are one surface; with ``open_parts(gaps,
    y=height)`` (see :func:`gap_fill`; :func:`hsm.regions.extract.open_above` on the object's mesh)
    their gaps of at most ``gap_merge`` are merged. Each surface is opened (:func:`usable_parts`),
    then low steps are dropped. Returns the kept parts and each rejected region with its reason.
    """
    kept: list[RuledRegion] = []
    rejected: list[tuple[_Region | RuledRegion, Reason]] = []
    groups: list[list[_Region]] = []
    for r in sorted(regions, key=lambda r: (r.height, not r.is_top, r.clearance)):
        g = groups[-1] if groups else None
        if (
            g
            and r.height - g[0].height <= config.level_tol
            and r.is_top == g[0].is_top
            and (r.is_top or abs(r.clearance - g[0].clearance) <= 0.01)
        ):
            g.append(r)
        else:
            groups.append([r])
    for g in groups:
        r0 = g[0]
        shapes = [shapely.Polygon(r.polygon, list(getattr(r, "holes", None) or [])) for r in g]
        faces = shapely.union_all([q if q.is_valid else shapely.make_valid(q) for q in shapes])
        fill = shapely.Polygon()
        if open_parts is not None:
            fill = gap_fill(faces, config.gap_merge, functools.partial(open_parts, y=max(r.height for r in g)))
        merged = faces if fill.is_empty else shapely.union_all([faces, fill])
        for piece in polygons(merged):
            parts, why = usable_parts(piece, config, None if fill.is_empty else faces)
            if not parts:
                rejected.append((r0, why or "fragment"))
            for q in parts:
                q = shapely.geometry.polygon.orient(q, 1.0)
                kept.append(
                    RuledRegion(
                        float(r0.height),
                        _coords(q.exterior),
                        [_coords(h) for h in q.interiors],
                        float(min(r.clearance for r in g)),
                        bool(r0.is_top),
                    )
                )
    (x0, y0, z0), (x1, y1, z1) = np.asarray(bounds, dtype=float)
    flags = low_step_flags(
        [r.height for r in kept],
        [shapely.Polygon(r.polygon, r.holes).area for r in kept],
        [r.is_top for r in kept],
        float(y0),
        float(y1),
        float((x1 - x0) * (z1 - z0)),
        config,
    )
    out: list[RuledRegion] = []
    for q, low in zip(kept, flags, strict=True):
        if low:
            rejected.append((q, "low_step"))
        else:
            out.append(q)
    return out, rejected


def _coords(ring: shapely.LinearRing) -> list[tuple[float, float]]:
    return [(float(x), float(z)) for x, z in np.asarray(ring.coords)[:-1]]

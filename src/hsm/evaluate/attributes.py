"""ATR's local judge: does an object have an attribute word? From its dimensions, mesh and asset metadata.

SceneEval asks GPT-4o with a front render and a size reference; offline, each
word is judged by the first rule that knows it (``how`` in the result):

``size`` (geometry; ``D`` = the category's default size from :mod:`hsm.categories`)
    * large / big / huge / oversized: the product of the two largest extents ≥ 1.2 × D's
    * small / little / compact / mini: that product ≤ 0.85 × D's
    * tall / high: height ≥ 1.1 × D's height or ≥ 1.8 m; short / low: height ≤ 0.9 × D's
    * long / wide: width ≥ 1.2 × D's width or ≥ 2.4 m; narrow: width ≤ 0.85 × D's
    * bed sizes by width: single / twin ≤ 1.1 m; double / full 1.3–1.55; queen 1.5–1.75; king ≥ 1.75
    * ``N-seat`` / ``N-seater``: ``round((width − 0.3) / 0.6) == N``
    * ``N-level`` / ``N-tier`` / ``N-shelf``: the asset's ``levels`` parameter, else ``round(height / 0.35)``
``shape`` (geometry + category)
    * round / circular / oval: the asset's ``shape`` parameter, else the top-view convex hull covers
      ≤ 85 % of the footprint box (a disc covers 78.5 %)
    * rectangular / square: hull ≥ 90 % of the box (square: sides within 10 %)
    * L-shaped: an L category (``l_shaped_desk``, ``sectional_sofa``) or ``shape`` parameter ``l``
``colour`` (mesh)
    * a colour name matches the asset's ``color`` parameter, or the named colour nearest to the
      face colour covering the largest area of the mesh
``material`` (metadata + colour)
    * wooden / wood: a ``material`` parameter with "wood", else the dominant colour is brown
``freestanding`` (geometry): more than 5 cm from every wall.

Any other word holds only if the object's metadata says it (attributes, asset
parameters, category, description); ``how = "metadata"``.
"""

from __future__ import annotations

import re

import numpy as np
import trimesh

from .. import categories as cats
from .geometry import EvalObject, EvalScene

COLOURS = {
    "white": (240, 240, 240), "black": (25, 25, 25), "grey": (128, 128, 128), "gray": (128, 128, 128),
    "brown": (130, 90, 50), "beige": (220, 200, 165), "red": (190, 40, 40), "blue": (50, 80, 180),
    "green": (60, 140, 60), "yellow": (230, 210, 50), "orange": (230, 130, 40), "pink": (240, 160, 190),
    "purple": (130, 60, 150), "navy": (30, 40, 90), "cream": (240, 230, 205), "silver": (190, 190, 195),
    "gold": (200, 165, 60),
}
_L_CATEGORIES = {"l_shaped_desk", "sectional_sofa"}
_NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
            "single": 1, "double": 2, "triple": 3}


def _default_dims(category: str) -> np.ndarray | None:
    cat, _ = cats.lookup(category.replace("_", " "))
    return np.asarray(cat.dims, dtype=float) if cat is not None else None


def _area2(dims: np.ndarray) -> float:
    s = np.sort(np.asarray(dims, dtype=float))
    return float(s[1] * s[2])


def dominant_colour(mesh: trimesh.Trimesh) -> tuple[int, int, int] | None:
    """The face colour covering the largest area of the mesh (RGB), if the mesh has face colours."""
    try:
        fc = np.asarray(mesh.visual.face_colors)[:, :3]
    except Exception:  # noqa: BLE001 - meshes without colour visuals
        return None
    if not len(fc):
        return None
    keys, inv = np.unique(fc, axis=0, return_inverse=True)
    area = np.bincount(inv.ravel(), weights=mesh.area_faces, minlength=len(keys))
    return tuple(int(v) for v in keys[int(np.argmax(area))])


def colour_name(rgb: tuple[int, int, int]) -> str:
    names = list(COLOURS)
    ref = np.array([COLOURS[n] for n in names], dtype=float)
    return names[int(np.argmin(np.linalg.norm(ref - np.asarray(rgb, dtype=float), axis=1)))]


def _hull_ratio(o: EvalObject) -> float:
    pts = o.mesh.vertices[:, [0, 2]]
    from shapely.geometry import MultiPoint

    hull = MultiPoint([tuple(p) for p in np.unique(np.round(pts, 5), axis=0)]).convex_hull
    box = o.footprint.area
    return float(hull.area / box) if box > 0 else 1.0


def _metadata_words(o: EvalObject) -> str:
    obj = o.obj
    bits = [obj.category, obj.description, *obj.attributes, obj.asset.id, obj.asset.substituted_from or ""]
    bits += [str(v) for k, v in obj.asset.params.items() if k not in ("seed",)]
    return " " + re.sub(r"[^a-z0-9]+", " ", " ".join(bits).lower()) + " "


def _norm(word: str) -> str:
    return re.sub(r"[\s_]+", "-", word.strip().lower())


def judge(o: EvalObject, word: str, es: EvalScene | None = None) -> tuple[bool, str]:
    """``(holds, how)`` for one attribute word on one object."""
    w = _norm(word)
    dims = np.asarray(o.extents, dtype=float)  # (w, h, d)
    default = _default_dims(o.category)
    params = o.obj.asset.params
    if w in ("large", "big", "huge", "oversized", "small", "little", "compact", "mini", "tiny") and default is not None:
        ratio = _area2(dims) / _area2(default)
        return (ratio >= 1.2, "size") if w in ("large", "big", "huge", "oversized") else (ratio <= 0.85, "size")
    if w in ("tall", "high") and default is not None:
        return bool(dims[1] >= 1.1 * default[1] or dims[1] >= 1.8), "size"
    if w in ("short", "low") and default is not None:
        return bool(dims[1] <= 0.9 * default[1]), "size"
    if w in ("long", "wide") and default is not None:
        return bool(dims[0] >= 1.2 * default[0] or dims[0] >= 2.4), "size"
    if w == "narrow" and default is not None:
        return bool(dims[0] <= 0.85 * default[0]), "size"
    bed = {"single": (0, 1.1), "twin": (0, 1.1), "double": (1.3, 1.55), "full": (1.3, 1.55),
           "queen": (1.5, 1.75), "queen-size": (1.5, 1.75), "king": (1.75, 9), "king-size": (1.75, 9)}
    if w in bed and "bed" in o.category:
        lo, hi = bed[w]
        return bool(lo <= dims[0] <= hi), "size"
    m = re.fullmatch(r"(\w+)-(seat|seater|level|tier|shelf|shelves|drawer)s?", w)
    if m:
        n = _NUMBERS.get(m.group(1)) or (int(m.group(1)) if m.group(1).isdigit() else None)
        if n is not None:
            if m.group(2) in ("seat", "seater"):
                return round((dims[0] - 0.3) / 0.6) == n, "size"
            if m.group(2) == "drawer":
                return int(params.get("drawers", -1)) == n, "metadata"
            levels = int(params["levels"]) if "levels" in params else round(dims[1] / 0.35)
            return levels == n, "size"
    shape = str(params.get("shape", "")).lower()
    if w in ("round", "circular", "oval"):
        return (shape in ("round", "circular", "oval") if shape else _hull_ratio(o) <= 0.85), "shape"
    if w in ("rectangular", "square"):
        if shape:
            return shape in (w, "rectangle", "rectangular", "square"), "shape"
        ok = _hull_ratio(o) >= 0.9
        if w == "square":
            ok = ok and abs(dims[0] - dims[2]) <= 0.1 * max(dims[0], dims[2])
        return bool(ok), "shape"
    if w in ("l-shaped", "l-shape", "l"):
        return (o.category in _L_CATEGORIES or shape in ("l", "l-shaped")), "shape"
    if w in COLOURS:
        given = str(params.get("color", "")).lower()
        if given and not given.startswith("("):
            return w in given, "colour"
        rgb = dominant_colour(o.mesh)
        return (rgb is not None and colour_name(rgb) in ({w, "grey", "gray"} if w in ("grey", "gray") else {w})), \
            "colour"
    if w in ("wooden", "wood"):
        mat = str(params.get("material", "")).lower()
        if mat:
            return "wood" in mat, "material"
        rgb = dominant_colour(o.mesh)
        return (rgb is not None and colour_name(rgb) in ("brown", "beige")), "material"
    if w in ("freestanding", "free-standing") and es is not None:
        from shapely.geometry import LineString

        d = min(o.footprint.distance(LineString([tuple(x.start), tuple(x.end)])) for x in es.walls)
        return d > 0.05, "geometry"
    text = _metadata_words(o)
    plain = " " + re.sub(r"[^a-z0-9]+", " ", w) + " "
    return plain in text, "metadata"

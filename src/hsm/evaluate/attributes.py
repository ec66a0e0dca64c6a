"""ATR's local judge: does an object have an attribute word? Judged from the scene, not from the plan.

SceneEval asks GPT-4o with a front render and a size reference; offline each word is judged by
the first rule that knows it, from what the placed object *is* — its box, its mesh and its
mesh's materials — never from the planner's description, attributes or generator parameters.
The rule's kind is ``how`` in the result:

``size`` (the object's box against its category's size prior, :func:`size_prior`)
    * large / big / huge / oversized: footprint area (the two largest extents) above the prior's
      typical one; small / little / compact / mini / tiny: below it
    * tall / high: height above the typical height; short / low: below it
    * long / wide: width above the typical width; narrow: below it
    * bed sizes by width: single / twin ≤ 1.1 m; double / full 1.3–1.55; queen 1.5–1.75; king ≥ 1.75
    * ``N-seat`` / ``N-seater``: ``round((width − 0.3) / 0.6) == N``
``shape`` (the mesh's top view)
    * ``N-level`` / ``N-tier`` / ``N-shelf``: the number of upward surfaces (shelves) below the mesh's top
    * round / circular / oval: the convex hull of the top view covers ≤ 85 % of the footprint box
      (a disc covers 78.5 %), its corners are empty and its centre full; rectangular / square: the hull
      covers ≥ 90 % (square: sides within 10 %)
    * L-shaped: the top-view silhouette leaves one corner quadrant of the footprint box mostly empty
``colour`` (the mesh's materials)
    * a colour name is the named colour nearest to the face colour covering the largest area
``material`` (the mesh's materials)
    * wooden / wood: a material named like wood, else a wood-coloured (brown, beige) dominant colour
``geometry``: freestanding — more than 5 cm from every wall.

Any other word can only be read from the object's metadata (its category, description,
attributes, asset id and parameters): ``how = "metadata"``. Such verdicts are reported in a
separate column and never counted in ATR (see :mod:`.fidelity`).
"""

from __future__ import annotations

import re

import numpy as np
import trimesh

from .. import knowledge
from .geometry import EvalObject, EvalScene

COLOURS = {
    "white": (240, 240, 240),
    "black": (25, 25, 25),
    "grey": (128, 128, 128),
    "gray": (128, 128, 128),
    "brown": (130, 90, 50),
    "beige": (220, 200, 165),
    "red": (190, 40, 40),
    "blue": (50, 80, 180),
    "green": (60, 140, 60),
    "yellow": (230, 210, 50),
    "orange": (230, 130, 40),
    "pink": (240, 160, 190),
    "purple": (130, 60, 150),
    "navy": (30, 40, 90),
    "cream": (240, 230, 205),
    "silver": (190, 190, 195),
    "gold": (200, 165, 60),
}
WOOD_COLOURS = ("brown", "beige")


def _number_word(w: str) -> int | None:
    """A number word of the knowledge base's lexicon ("three"), or digits."""
    if w.isdigit():
        return int(w)
    return knowledge.current().lexicon.number_words.get(w)


METADATA = "metadata"


def size_prior(category: str) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """``(min, typical, max)`` extents ``(w, h, d)`` in metres of a category, ``None`` when unknown.

    The one place the size prior comes from: the knowledge base's size prior of the category
    (:mod:`hsm.knowledge`), never the sizes the planner happened to choose.
    """
    kb = knowledge.current()
    name = category if category in kb else kb.lookup(category.replace("_", " "))
    if name is None:
        return None
    size = kb.object(name).size
    return (np.asarray(size.min, dtype=float), np.asarray(size.typical, dtype=float), np.asarray(size.max, dtype=float))


def _area2(dims: np.ndarray) -> float:
    s = np.sort(np.asarray(dims, dtype=float))
    return float(s[1] * s[2])


def dominant_colour(mesh: trimesh.Trimesh) -> tuple[int, int, int] | None:
    """The face colour covering the largest area of the mesh (RGB), if the mesh has colours (a textured
    mesh's material colour)."""
    visual = mesh.visual
    if visual is None:
        return None
    if isinstance(visual, trimesh.visual.TextureVisuals):
        visual = visual.to_color()
    fc = np.asarray(visual.face_colors)[:, :3]
    if not len(fc):
        return None
    keys, inv = np.unique(fc, axis=0, return_inverse=True)
    area = np.bincount(inv.ravel(), weights=mesh.area_faces, minlength=len(keys))
    r, g, b = (int(v) for v in keys[int(np.argmax(area))])
    return r, g, b


def colour_name(rgb: tuple[int, int, int]) -> str:
    names = list(COLOURS)
    ref = np.array([COLOURS[n] for n in names], dtype=float)
    return names[int(np.argmin(np.linalg.norm(ref - np.asarray(rgb, dtype=float), axis=1)))]


def _local_mesh(o: EvalObject) -> trimesh.Trimesh:
    """The world mesh brought back to the object's own frame (origin at its pose, unrotated)."""
    m = o.mesh.copy()
    m.apply_transform(np.linalg.inv(o.rotation))
    return m


def _hull_ratio(o: EvalObject) -> float:
    from shapely.geometry import MultiPoint

    pts = o.mesh.vertices[:, [0, 2]]
    hull = MultiPoint([tuple(p) for p in np.unique(np.round(pts, 5), axis=0)]).convex_hull
    box = o.footprint.area
    return float(hull.area / box) if box > 0 else 1.0


def silhouette(o: EvalObject, n: int = 64) -> np.ndarray:
    """Top view of the mesh in its own frame: an ``n × n`` occupancy mask over its footprint box."""
    from PIL import Image, ImageDraw

    m = _local_mesh(o)
    lo, hi = m.bounds[0][[0, 2]], m.bounds[1][[0, 2]]
    span = np.maximum(hi - lo, 1e-9)
    img = Image.new("1", (n, n), 0)
    draw = ImageDraw.Draw(img)
    tri = (m.vertices[m.faces][:, :, [0, 2]] - lo) / span * (n - 1)
    for t in tri:
        draw.polygon([tuple(p) for p in t], fill=1)
    return np.asarray(img, dtype=bool)


def is_round(o: EvalObject) -> bool:
    """The top view is a disc or an ellipse: its convex hull covers at most 85 % of the footprint box (a disc
    78.5 %) and every corner of the box is empty while its centre is full."""
    if _hull_ratio(o) > 0.85:
        return False
    mask = silhouette(o)
    k = max(1, mask.shape[0] // 8)
    corners = [mask[:k, :k], mask[:k, -k:], mask[-k:, :k], mask[-k:, -k:]]
    c = mask.shape[0] // 2
    return all(q.mean() < 0.2 for q in corners) and bool(mask[c - k : c + k, c - k : c + k].mean() > 0.8)


def is_l_shaped(o: EvalObject) -> bool:
    """One corner quadrant of the footprint box is less than a quarter full while the other three are at least
    60 % full."""
    mask = silhouette(o)
    h = mask.shape[0] // 2
    quads = [mask[:h, :h].mean(), mask[:h, h:].mean(), mask[h:, :h].mean(), mask[h:, h:].mean()]
    empty = [q < 0.25 for q in quads]
    return sum(empty) == 1 and all(q >= 0.6 for q, e in zip(quads, empty, strict=True) if not e)


def shelf_levels(o: EvalObject, min_share: float = 0.3) -> int:
    """Upward-facing surfaces of the mesh at distinct heights (2 cm apart), each covering at least
    ``min_share`` of the footprint, below its top: the shelves of a bookcase, the tiers of a stand."""
    m = _local_mesh(o)
    up = m.face_normals[:, 1] > 0.99
    if not up.any():
        return 0
    heights = m.triangles_center[up, 1]
    areas = m.area_faces[up]
    bins = np.round(heights / 0.02).astype(int)
    total = float(np.prod(o.extents[[0, 2]]))
    levels = [b for b in np.unique(bins) if areas[bins == b].sum() >= min_share * total]
    base, top = o.local_bounds[0][1], o.local_bounds[1][1]
    return sum(1 for b in levels if base + 0.02 < b * 0.02 < top - 0.02)


def _material_names(o: EvalObject) -> str:
    mat = getattr(o.mesh.visual, "material", None)
    names = [str(getattr(mat, "name", "") or "")] if mat is not None else []
    return " ".join(names).lower()


def _metadata_words(o: EvalObject) -> str:
    obj = o.obj
    bits = [obj.category, obj.description, *obj.attributes, obj.asset.id, obj.asset.substituted_from or ""]
    bits += [str(v) for k, v in obj.asset.params.items() if k not in ("seed",)]
    return " " + re.sub(r"[^a-z0-9]+", " ", " ".join(bits).lower()) + " "


def _norm(word: str) -> str:
    return re.sub(r"[\s_]+", "-", word.strip().lower())


_BIGGER = ("large", "big", "huge", "oversized")
_SMALLER = ("small", "little", "compact", "mini", "tiny")
_BEDS = {
    "single": (0, 1.1),
    "twin": (0, 1.1),
    "double": (1.3, 1.55),
    "full": (1.3, 1.55),
    "queen": (1.5, 1.75),
    "queen-size": (1.5, 1.75),
    "king": (1.75, 9),
    "king-size": (1.75, 9),
}


_LEVEL_WORD = re.compile(r"(\w+)-(seat|seater|level|tier|shelf|shelves|drawer)s?")


def word_kind(word: str) -> str:
    """How a word is judged: ``size``, ``shape``, ``colour``, ``material``, ``geometry`` or ``metadata``
    (the same for every object)."""
    w = _norm(word)
    if w in _BIGGER or w in _SMALLER or w in ("tall", "high", "short", "low", "long", "wide", "narrow") or w in _BEDS:
        return "size"
    m = _LEVEL_WORD.fullmatch(w)
    if m and (_number_word(m.group(1)) is not None):
        return "size" if m.group(2) in ("seat", "seater") else METADATA if m.group(2) == "drawer" else "shape"
    if w in ("round", "circular", "oval", "rectangular", "square", "l-shaped", "l-shape", "l"):
        return "shape"
    if w in COLOURS:
        return "colour"
    if w in ("wooden", "wood"):
        return "material"
    if w in ("freestanding", "free-standing"):
        return "geometry"
    return METADATA


def judge(o: EvalObject, word: str, es: EvalScene | None = None) -> tuple[bool, str]:
    """``(holds, how)`` for one attribute word on one object (``how`` is :func:`word_kind`); ``"metadata"``:
    not judged from the scene."""
    w = _norm(word)
    how = word_kind(w)
    dims = np.asarray(o.extents, dtype=float)  # (w, h, d)
    if how == "size":
        if w in _BEDS:
            lo, hi = _BEDS[w]
            return bool("bed" in o.category and lo <= dims[0] <= hi), how
        m = _LEVEL_WORD.fullmatch(w)
        if m:
            n = _number_word(m.group(1)) or 0
            return round((dims[0] - 0.3) / 0.6) == n, how
        prior = size_prior(o.category)
        if prior is None:
            return False, how
        typical = prior[1]
        if w in _BIGGER:
            return _area2(dims) > _area2(typical) + 1e-9, how
        if w in _SMALLER:
            return _area2(dims) < _area2(typical) - 1e-9, how
        if w in ("tall", "high"):
            return bool(dims[1] > typical[1] + 1e-9), how
        if w in ("short", "low"):
            return bool(dims[1] < typical[1] - 1e-9), how
        if w == "narrow":
            return bool(dims[0] < typical[0] - 1e-9), how
        return bool(dims[0] > typical[0] + 1e-9), how  # long, wide
    if how == "shape":
        m = _LEVEL_WORD.fullmatch(w)
        if m:
            return shelf_levels(o) == (_number_word(m.group(1)) or 0), how
        if w in ("round", "circular", "oval"):
            return is_round(o), how
        if w in ("rectangular", "square"):
            ok = _hull_ratio(o) >= 0.9
            if w == "square":
                ok = ok and abs(dims[0] - dims[2]) <= 0.1 * max(dims[0], dims[2])
            return bool(ok), how
        return is_l_shaped(o), how
    if how == "colour":
        rgb = dominant_colour(o.mesh)
        return (rgb is not None and colour_name(rgb) in ({w, "grey", "gray"} if w in ("grey", "gray") else {w})), how
    if how == "material":
        if "wood" in _material_names(o):
            return True, how
        rgb = dominant_colour(o.mesh)
        return (rgb is not None and colour_name(rgb) in WOOD_COLOURS), how
    if how == "geometry" and es is not None:
        from shapely.geometry import LineString

        d = min(o.footprint.distance(LineString([tuple(x.start), tuple(x.end)])) for x in es.walls)
        return d > 0.05, how
    m = _LEVEL_WORD.fullmatch(w)
    if m and m.group(2) == "drawer":
        n = _number_word(m.group(1)) or 0
        return int(o.obj.asset.params.get("drawers", -1)) == n, METADATA
    text = _metadata_words(o)
    plain = " " + re.sub(r"[^a-z0-9]+", " ", w) + " "
    return plain in text, METADATA

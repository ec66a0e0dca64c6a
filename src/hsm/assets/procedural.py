"""Procedural, part-based asset generators.

``generate(category, dims, seed, **style)`` returns a :class:`ProceduralAsset`:
a clean mesh (per-part colours, origin at the bottom centre, front +Z,
metres, bounding box exactly ``dims``), its metadata (category, synonyms, a
text description) and the analytic support regions it was built with, which
are exact ground truth for support-region extraction.

Builders live in ``gen_*.py`` and register with :func:`hsm.assets.base.generator`;
a category without its own builder uses the one of its closest registered
ancestor (see :mod:`hsm.categories`), and finally a plain coloured box.

Style keys (all optional): ``color`` (a name such as ``"oak"``/``"red"`` or
``"#rrggbb"``), ``material`` (``wood``, ``metal``, ``fabric``, ``plastic``,
``ceramic``, ``glass``, ``stone``) and per builder: ``levels``, ``back``,
``doors``, ``drawers``, ``shape`` (``rect``/``square``/``round``/``oval``),
``seats``, ``columns``, ``shelf``, ``open``, ``side``; see :data:`STYLE_KEYS`.
"""

from __future__ import annotations

import copy
import hashlib
import math
from collections import OrderedDict
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import trimesh

from .. import categories as cats
from .. import knowledge
from . import (  # noqa: F401  (register the builders)
    gen_appliances,
    gen_beds,
    gen_casework,
    gen_ceiling,
    gen_containers,
    gen_counters,
    gen_figures,
    gen_fixtures,
    gen_machines,
    gen_racks,
    gen_seating,
    gen_seats,
    gen_small,
    gen_smallware,
    gen_soft,
    gen_storage,
    gen_tables,
    gen_wall,
    gen_worktables,
)
from .base import GENERATORS, STYLE_KEYS, TOP_CLEARANCE, AnalyticRegion, Builder, Style
from .parts import assemble, box

__all__ = ["AnalyticRegion", "ProceduralAsset", "generate", "generator_for", "style_seed", "procedural_categories",
           "TOP_CLEARANCE", "STYLE_KEYS"]


@dataclass
class ProceduralAsset:
    category: str
    mesh: trimesh.Trimesh
    dimensions: tuple[float, float, float]
    regions: list[AnalyticRegion] = field(default_factory=list)
    params: dict[str, Any] = field(default_factory=dict)
    description: str = ""
    synonyms: tuple[str, ...] = ()
    generator: str = "box"


def _fallback(w, h, d, s: Style):
    return [box((w, h, d), (0, h / 2, 0), s.color("wood"), "body")], []


def generator_for(category: str, family: str | None = None) -> tuple[str, Builder]:
    """Builder for a category: ``family`` when given, else its knowledge-base shape family, else its nearest
    ancestor's; a box last."""
    if family is not None and family in GENERATORS:
        return family, GENERATORS[family]
    if category == "plain_box":  # the box itself, never the type its head noun names (a storage box)
        return "plain_box", _fallback
    kb = knowledge.current()
    for name in kb.ancestors(category) or [category]:
        fam = kb.objects[name].shape.family if name in kb.objects else name
        for key in (fam, name):
            if key in GENERATORS:
                return key, GENERATORS[key]
    return "plain_box", _fallback


def shape_params(category: str) -> dict[str, Any]:
    """The knowledge base's shape parameters of ``category`` (those of the ancestor whose family builds it)."""
    kb = knowledge.current()
    for name in kb.ancestors(category):
        spec = kb.objects[name].shape
        if spec.family in GENERATORS or name in GENERATORS:
            return dict(spec.params)
    return {}


def procedural_categories() -> list[str]:
    """Every vocabulary category that has its own (or an ancestor's) part-based builder."""
    return [n for n in cats.names() if generator_for(n)[0] != "plain_box"]


def style_seed(category: str, seed: int) -> int:
    """Deterministic per-category style seed (stable across runs and machines)."""
    h = hashlib.sha256(f"{category}:{seed}".encode()).digest()
    return int.from_bytes(h[:4], "little")


def _check_dims(dims) -> tuple[float, float, float]:
    try:
        w, h, d = (float(x) for x in dims)
    except (TypeError, ValueError):
        raise ValueError(f"dimensions must be three numbers (w, h, d) in metres, got {dims!r}") from None
    if not all(math.isfinite(x) and x > 0 for x in (w, h, d)):
        raise ValueError(f"dimensions must be positive and finite, got {dims}")
    return w, h, d


GENERATED_CACHE_SIZE = 256
"""Built assets remembered per process (least recently used dropped first); each call gets its own copy."""
_GENERATED: OrderedDict[tuple, ProceduralAsset] = OrderedDict()


def generate(category: str, dims: tuple[float, float, float], seed: int = 0, family: str | None = None,
             params: dict[str, Any] | None = None, **style: Any) -> ProceduralAsset:
    """:func:`build`, remembered: the same arguments under the same knowledge base give a copy of the same
    asset (a scene's six chairs are built once)."""
    key = (knowledge.current(), category, repr(tuple(dims)), seed, family, repr(params), repr(sorted(style.items())))
    hit = _GENERATED.get(key)
    if hit is None:
        hit = _GENERATED[key] = build(category, dims, seed, family, params, **style)
        while len(_GENERATED) > GENERATED_CACHE_SIZE:
            _GENERATED.popitem(last=False)
    else:
        _GENERATED.move_to_end(key)
    return replace(hit, mesh=hit.mesh.copy(), regions=copy.deepcopy(hit.regions), params=copy.deepcopy(hit.params))


def build(category: str, dims: tuple[float, float, float], seed: int = 0, family: str | None = None,
          params: dict[str, Any] | None = None, **style: Any) -> ProceduralAsset:
    """Build the mesh of ``category`` with extent ``dims = (w, h, d)`` metres.

    The builder is the category's knowledge-base shape family, fed with its shape
    parameters; ``family`` and ``params`` name another family and its parameters
    instead (a category outside the knowledge base, see :mod:`hsm.assets.approximate`).
    ``style`` (colour, material, structural keys) overrides the parameters.
    The mesh's origin is the bottom centre, its front faces +Z, and its bounding
    box is exactly ``dims``. Same ``(category, dims, seed, family, params, style)``
    gives the same mesh.
    """
    w, h, d = _check_dims(dims)
    if family is not None and family not in GENERATORS:
        raise ValueError(f"unknown shape family {family!r}")
    gen_name, builder = generator_for(category, family)
    rng = np.random.default_rng(style_seed(category, seed))
    clean = {k: v for k, v in style.items() if v is not None}
    base = dict(params) if params is not None else ({} if family is not None else shape_params(category))
    parts, regions = builder(w, h, d, Style(rng=rng, category=category, values={**base, **clean}))
    mesh = assemble(parts)
    mesh, shift, scale = _fit_to_dims(mesh, (w, h, d))
    def fit(ring):
        return [((x + shift[0]) * scale[0], (z + shift[2]) * scale[2]) for x, z in ring]

    regions = [AnalyticRegion((r.height + shift[1]) * scale[1], fit(r.polygon),
                              r.clearance if r.is_top else r.clearance * scale[1], r.is_top, r.enclosed,
                              [fit(h) for h in r.holes])
               for r in regions]
    try:
        synonyms = cats.get(category).synonyms
    except KeyError:
        synonyms = ()
    mesh.metadata.update({"category": category, "generator": gen_name})
    return ProceduralAsset(category=category, mesh=mesh, dimensions=(w, h, d), regions=regions,
                           params={"seed": seed, "generator": gen_name, **clean},
                           description=describe(category, gen_name, clean, regions, builder),
                           synonyms=synonyms, generator=gen_name)


def describe(category: str, gen_name: str, style: dict, regions: list[AnalyticRegion], builder: Builder) -> str:
    """One-line text description of a built asset (used for retrieval and reports)."""
    words = []
    if style.get("color"):
        words.append(str(style["color"]))
    if style.get("material"):
        words.append(str(style["material"]))
    if style.get("shape") and style["shape"] != "rect":
        words.append(str(style["shape"]))
    head = " ".join([*words, category.replace("_", " ")])
    bits = []
    shelves = [r for r in regions if not r.is_top]
    if shelves:
        bits.append(f"{len(shelves)} shelf surfaces")
    if "back" in style:
        bits.append("with a back panel" if style["back"] else "open back")
    if style.get("doors"):
        bits.append("with doors")
    if style.get("seats"):
        bits.append(f"{style['seats']} seats")
    doc = (builder.__doc__ or "").strip().splitlines()[0].rstrip(".").replace("``", "") if builder.__doc__ else ""
    out = f"procedural {head}"
    if bits:
        out += " (" + ", ".join(bits) + ")"
    if doc and gen_name != "plain_box":
        out += f"; {doc[0].lower() + doc[1:]}"
    return out


def _fit_to_dims(mesh: trimesh.Trimesh, dims: tuple[float, float, float]) -> tuple[trimesh.Trimesh, np.ndarray, np.ndarray]:
    """Re-centre to bottom-centre origin and scale so the bounds equal ``dims`` exactly.

    Builders are written to fit already; this removes rounding and any
    protruding detail so a scene's dimensions are the mesh's true extent.
    Returns the mesh, the translation applied first and the per-axis scale
    applied after it.
    """
    lo, hi = mesh.bounds
    ext = hi - lo
    s = np.asarray(dims, dtype=float) / np.maximum(ext, 1e-9)
    shift = np.array([-(lo[0] + hi[0]) / 2, -lo[1], -(lo[2] + hi[2]) / 2])
    mesh.apply_translation(shift)
    if not np.allclose(s, 1.0, rtol=0, atol=1e-12):
        mesh.apply_transform(np.diag([*s, 1.0]))
    return mesh, shift, s

"""The asset library seen by the pipeline: name + size + style -> mesh and metadata.

The embedded default is procedural (:mod:`hsm.assets.procedural`). With a
catalogue (``AssetLibrary(catalog=path)``) a real asset of the wanted category
is retrieved first (:mod:`hsm.assets.retrieval`) and the procedural library
fills in what the pack lacks; every such fallback is recorded as a
:class:`~hsm.scene.Substitution`. A mesh is always rebuilt from its
:class:`~hsm.scene.AssetRef`, so a scene file plus the library reproduces
every mesh.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import trimesh

from .. import categories as cats
from ..errors import HSMError, InputError
from ..scene import AssetRef, Substitution
from .base import NAMED_COLORS, AnalyticRegion, centered_rect
from .catalog import Catalog, load_catalog, load_mesh
from .approximate import approximate_type
from .procedural import STYLE_KEYS, generate
from .retrieval import MAX_REL_ERROR, MAX_SCALE, allowed_categories, retrieve


@dataclass
class ResolvedAsset:
    ref: AssetRef
    category: str
    dimensions: tuple[float, float, float]
    mesh: trimesh.Trimesh
    regions: list[AnalyticRegion] = field(default_factory=list)
    description: str = ""
    substitution: Substitution | None = None
    approximate: str | None = None
    """For a noun the knowledge base does not know: the known type whose shape it was built like (the object is
    still labelled with the noun; the report says "approximate shape")."""


class AssetUnavailable(HSMError):
    """``--assets-only``: the asset pack has nothing for this category (the pipeline reports it as not placed)."""


PLAIN_BOX = "plain_box"
"""Generator name of the plain coloured box used for names no category matches."""

_NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8}


def style_from_text(category: str, words: list[str]) -> dict:
    """Style parameters read from a name and its attributes (``"round"``, ``"oak"``, ``"5 shelves"``, ...).

    Only keys the category's generator understands are returned.
    """
    text = " ".join(words).lower()
    style: dict = {}
    for c in NAMED_COLORS:
        if re.search(rf"\b{c}\b", text):
            style["color"] = c
            break
    from .base import MATERIAL_WORDS

    for wd, mat in MATERIAL_WORDS.items():
        if re.search(rf"\b{wd}\b", text):
            style["material"] = mat
            break
    for shape in ("round", "oval", "square", "circular"):
        if re.search(rf"\b{shape}\b", text):
            style["shape"] = "round" if shape == "circular" else shape
            break
    if re.search(r"\b(rectangular|rectangle)\b", text):
        style["shape"] = "rect"
    m = re.search(r"\b(\d+|" + "|".join(_NUMBER_WORDS) + r")[\s-]*(shelf|shelves|level|levels|tier|tiers)\b", text)
    if m:
        style["levels"] = int(_NUMBER_WORDS.get(m.group(1), m.group(1)))
    m = re.search(r"\b(\d+|" + "|".join(_NUMBER_WORDS) + r")[\s-]*(seat|seater|seats)\b", text)
    if m:
        style["seats"] = int(_NUMBER_WORDS.get(m.group(1), m.group(1)))
    if re.search(r"\bwith (glass )?doors\b|\bclosed\b", text):
        style["doors"] = True
    if re.search(r"\b(open[\s-]back|backless|open)\b", text):
        style["back"] = False
    m = re.search(r"\b(\d+|" + "|".join(_NUMBER_WORDS) + r")[\s-]*drawers?\b", text)
    if m:
        style["drawers"] = int(_NUMBER_WORDS.get(m.group(1), m.group(1)))
    from .procedural import generator_for

    keys = STYLE_KEYS.get(generator_for(category)[0], ("color", "material"))
    return {k: v for k, v in style.items() if k in keys}


class AssetLibrary:
    """Procedural asset library (offline default), optionally backed by an indexed asset pack."""

    def __init__(self, catalog: str | Path | Catalog | None = None, max_scale: float = MAX_SCALE,
                 assets_only: bool = False) -> None:
        self._cache: dict[str, trimesh.Trimesh] = {}
        self._catalog_meshes: dict[str, trimesh.Trimesh] = {}
        self.max_scale = max_scale
        self.catalog: Catalog | None = (load_catalog(catalog) if isinstance(catalog, (str, Path))
                                        else catalog)
        if assets_only and self.catalog is None:
            raise InputError("--assets-only needs an asset catalogue (--assets CATALOG)")
        self.assets_only = assets_only
        """Use nothing but the pack: a category it lacks is not placed (never a procedural stand-in)."""
        self.log: list[str] = []
        """Retrieval decisions and problems, one line each (for reports and ``--verbose``)."""

    def missing(self, name: str) -> str | None:
        """Why ``name`` cannot be placed with ``assets_only`` (the pack has no asset of its category), else ``None``."""
        if not self.assets_only or self.catalog is None:
            return None
        cat, _ = cats.lookup(name)
        category = cat.name if cat is not None else normalize_name(name)
        allowed = allowed_categories(self.catalog, category)
        if any(e.category in allowed for e in self.catalog.entries):
            return None
        return f"the asset pack has no {category.replace('_', ' ')} and --assets-only allows nothing else"

    # -- resolving ---------------------------------------------------------------------

    def resolve(self, name: str, dims: tuple[float, float, float], seed: int = 0,
                attributes: list[str] | None = None) -> ResolvedAsset:
        """An asset for ``name`` with extent ``dims = (w, h, d)`` metres (the catalogue first, if any)."""
        cat, how = cats.lookup(name)
        substitution = None
        words = [*(attributes or []), name]
        if cat is None:
            return self._approximate(name, words, dims, seed)
        category = cat.name
        if self.catalog is not None:
            got = self._from_catalog(name, category, words, dims, substitution)
            if isinstance(got, ResolvedAsset):
                return got
            if self.assets_only:
                raise AssetUnavailable(f"{name}: {got} (--assets-only)")
            substitution = Substitution(requested=name, used=f"procedural {category}",
                                        reason=f"{got}; a procedural asset is used")
        style = style_from_text(category, words)
        asset = generate(category, dims, seed=seed, **style)
        ref = AssetRef(source="procedural", id=category, params=_json_params(asset.params),
                       substituted_from=substitution.requested if substitution else None)
        self._cache[_cache_key(ref, asset.dimensions)] = asset.mesh
        # regions behind closed doors are real boards but not usable for placing objects
        usable = [r for r in asset.regions if not r.enclosed]
        return ResolvedAsset(ref=ref, category=category, dimensions=asset.dimensions, mesh=asset.mesh,
                             regions=usable, description=asset.description, substitution=substitution)

    def _approximate(self, name: str, words: list[str], dims, seed: int) -> ResolvedAsset:
        """A noun the knowledge base does not know: built like the closest known type, labelled with the noun."""
        if self.catalog is not None:
            got = self._from_catalog(name, normalize_name(name), words, dims, None)
            if isinstance(got, ResolvedAsset):
                return got
            if self.assets_only:
                raise AssetUnavailable(f"{name}: {got} (--assets-only)")
        try:
            approx = approximate_type(name)
        except ValueError:
            asset = generate(PLAIN_BOX, dims, seed=seed)
            ref = AssetRef(source="box", id="box", params=_json_params(asset.params), substituted_from=name)
            self._cache[_cache_key(ref, asset.dimensions)] = asset.mesh
            return ResolvedAsset(ref=ref, category="box", dimensions=asset.dimensions, mesh=asset.mesh,
                                 description=asset.description,
                                 substitution=Substitution(requested=name, used="box", reason="not a noun"))
        style = style_from_text(approx.template, words)
        asset = generate(approx.category, dims, seed=seed, family=approx.shape.family, params=dict(approx.shape.params),
                         **style)
        params = {**_json_params(asset.params), "like": approx.template}
        ref = AssetRef(source="procedural", id=approx.category, params=params)
        self._cache[_cache_key(ref, asset.dimensions)] = asset.mesh
        self.log.append(f"{name}: not in the knowledge base; approximate shape built like {approx.template} "
                        f"(similarity {approx.similarity:.2f}, {approx.embedder})")
        usable = [r for r in asset.regions if not r.enclosed]
        return ResolvedAsset(ref=ref, category=approx.category, dimensions=asset.dimensions, mesh=asset.mesh,
                             regions=usable, description=f"{approx.noun} (approximate shape, built like "
                             f"{approx.template.replace('_', ' ')})", approximate=approx.template)

    def _from_catalog(self, name: str, category: str, words: list[str], dims, substitution) -> ResolvedAsset | str:
        assert self.catalog is not None
        # with --assets-only a pack asset off the wanted size is still better than nothing
        max_rel = float("inf") if self.assets_only else MAX_REL_ERROR
        match, why = retrieve(self.catalog, category, " ".join(words), tuple(dims), max_scale=self.max_scale,
                              max_rel_error=max_rel)
        if match is None:
            self.log.append(f"{name}: {why}; procedural fallback")
            return why
        e = match.entry
        try:
            mesh = self._catalog_mesh(e.id, match.scale)
        except InputError as err:
            self.log.append(f"{name}: {e.id} could not be loaded ({err}); procedural fallback")
            return f"catalogue asset {e.id} could not be loaded ({err})"
        ref = AssetRef(source="catalog", id=e.id, path=e.path, scale=round(match.scale, 6),
                       params={"similarity": round(match.similarity, 4), "category": e.category},
                       substituted_from=substitution.requested if substitution else None)
        dimensions = tuple(float(x) for x in mesh.extents)
        self._cache[_cache_key(ref, dimensions)] = mesh
        self.log.append(f"{name}: retrieved {e.id} (similarity {match.similarity:.2f}, scale {match.scale:.3f})")
        return ResolvedAsset(ref=ref, category=category, dimensions=dimensions, mesh=mesh,
                             regions=_bbox_top_region(category, dimensions), description=e.description,
                             substitution=substitution)

    def _catalog_mesh(self, entry_id: str, scale: float) -> trimesh.Trimesh:
        assert self.catalog is not None
        if entry_id not in self._catalog_meshes:
            e = self.catalog.entry(entry_id)
            if e is None:
                raise InputError(f"no entry {entry_id!r} in the catalogue")
            self._catalog_meshes[entry_id] = load_mesh(self.catalog, e)
        m = self._catalog_meshes[entry_id].copy()
        if scale != 1.0:
            m.apply_scale(scale)
        return m

    # -- rebuilding --------------------------------------------------------------------

    def mesh_for(self, ref: AssetRef, dimensions: tuple[float, float, float]) -> trimesh.Trimesh:
        """The mesh of an asset reference in its own frame (cached by reference and extent)."""
        key = _cache_key(ref, dimensions)
        if key not in self._cache:
            if ref.source == "box":
                self._cache[key] = generate(PLAIN_BOX, dimensions, seed=int(ref.params.get("seed", 0))).mesh
            elif ref.source == "procedural":
                style = {k: v for k, v in ref.params.items() if k not in ("seed", "generator", "like")}
                like = ref.params.get("like")
                if isinstance(like, str) and like in cats.names():  # an approximate shape: build it like ``like``
                    from .procedural import shape_params

                    self._cache[key] = generate(ref.id, dimensions, seed=int(ref.params.get("seed", 0)),
                                                family=str(ref.params.get("generator")), params=shape_params(like),
                                                **style).mesh
                else:
                    self._cache[key] = generate(ref.id, dimensions, seed=int(ref.params.get("seed", 0)),
                                                **style).mesh
            elif ref.source == "catalog" and self.catalog is not None and self.catalog.entry(ref.id) is not None:
                try:
                    self._cache[key] = self._catalog_mesh(ref.id, ref.scale)
                except InputError as err:
                    self.log.append(f"{ref.id}: could not be loaded ({err}); drawn as a box")
                    self._cache[key] = generate(PLAIN_BOX, dimensions).mesh
            else:
                self.log.append(f"{ref.id}: not in the loaded catalogue; drawn as a box")
                self._cache[key] = generate(PLAIN_BOX, dimensions).mesh
        return self._cache[key]


def _cache_key(ref: AssetRef, dimensions: tuple[float, float, float]) -> str:
    """Procedural meshes depend on the extent as well as the reference: two beds of one style, two sizes."""
    return ref.model_dump_json() + "|" + ",".join(f"{float(d):.6f}" for d in dimensions)


def _bbox_top_region(category: str, dims: tuple[float, float, float]) -> list[AnalyticRegion]:
    """A retrieved mesh has no built regions; for surface categories its bounding-box top stands in
    (approximate: support-region extraction from the mesh refines it)."""
    try:
        has_surface = cats.get(category).has_surface
    except KeyError:
        has_surface = False
    if not has_surface:
        return []
    w, h, d = dims
    return [AnalyticRegion(h, centered_rect(w * 0.9, d * 0.9), 0.5, True)]


def normalize_name(name: str) -> str:
    return cats.normalize(name).replace(" ", "_")


def _json_params(params: dict) -> dict:
    return {k: v for k, v in params.items() if isinstance(v, (str, int, float, bool)) or v is None}



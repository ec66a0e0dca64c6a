"""The asset library seen by the pipeline: name + size + style -> mesh and metadata.

The embedded default is procedural (:mod:`hsm.assets.procedural`). A mesh
is always rebuilt from its :class:`~hsm.scene.AssetRef`, so a scene file plus
the library reproduces every mesh.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import trimesh

from .. import categories as cats
from ..scene import AssetRef, Substitution
from .procedural import AnalyticRegion, generate


@dataclass
class ResolvedAsset:
    ref: AssetRef
    category: str
    dimensions: tuple[float, float, float]
    mesh: trimesh.Trimesh
    regions: list[AnalyticRegion] = field(default_factory=list)
    description: str = ""
    substitution: Substitution | None = None


class AssetLibrary:
    """Procedural asset library (offline default)."""

    def __init__(self) -> None:
        self._cache: dict[str, trimesh.Trimesh] = {}

    def resolve(self, name: str, dims: tuple[float, float, float], seed: int = 0,
                attributes: list[str] | None = None) -> ResolvedAsset:
        """An asset for ``name`` with extent ``dims = (w, h, d)`` metres."""
        cat, how = cats.lookup(name)
        substitution = None
        if cat is None:
            category = "box"
            substitution = Substitution(requested=name, used="box",
                                        reason="no category matches; a plain box of the requested size is used")
        else:
            category = cat.name
            if normalize_name(name) != category and how != "exact":
                substitution = Substitution(requested=name, used=category, reason=f"closest category ({how} match)")
        asset = generate(category, dims, seed=seed)
        ref = AssetRef(source="procedural", id=category, params=_json_params(asset.params),
                       substituted_from=substitution.requested if substitution else None)
        key = ref.model_dump_json()
        self._cache[key] = asset.mesh
        return ResolvedAsset(ref=ref, category=category, dimensions=asset.dimensions, mesh=asset.mesh,
                             regions=asset.regions, description=asset.description, substitution=substitution)

    def mesh_for(self, ref: AssetRef, dimensions: tuple[float, float, float]) -> trimesh.Trimesh:
        """The mesh of an asset reference in its own frame (cached)."""
        key = ref.model_dump_json()
        if key not in self._cache:
            if ref.source == "procedural":
                style = {k: v for k, v in ref.params.items() if k not in ("seed", "generator")}
                self._cache[key] = generate(ref.id, dimensions, seed=int(ref.params.get("seed", 0)), **style).mesh
            else:
                self._cache[key] = generate("box", dimensions).mesh
        return self._cache[key]


def normalize_name(name: str) -> str:
    return cats.normalize(name).replace(" ", "_")


def _json_params(params: dict) -> dict:
    return {k: v for k, v in params.items() if isinstance(v, (str, int, float, bool)) or v is None}

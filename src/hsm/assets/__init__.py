"""Asset library: procedural part-based meshes (embedded default) and, later, indexed asset packs."""

from .library import AssetLibrary, ResolvedAsset
from .procedural import ProceduralAsset, generate

__all__ = ["AssetLibrary", "ResolvedAsset", "ProceduralAsset", "generate"]

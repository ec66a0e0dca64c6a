"""Asset library: procedural part-based meshes (embedded default) and indexed real asset packs.

* :func:`generate` builds a procedural asset (mesh + exact support regions + metadata).
* :func:`index_folder` / :func:`load_catalog` turn a folder of GLB/glTF/OBJ models into a catalogue.
* :class:`AssetLibrary` (optionally ``AssetLibrary(catalog=path)``) is what the pipeline uses.
"""

from .base import AnalyticRegion
from .catalog import Catalog, CatalogEntry, load_catalog, load_mesh
from .indexer import index_folder
from .library import AssetLibrary, ResolvedAsset
from .procedural import ProceduralAsset, generate, procedural_categories
from .retrieval import Match, retrieve, search

__all__ = ["AssetLibrary", "ResolvedAsset", "ProceduralAsset", "AnalyticRegion", "generate", "procedural_categories",
           "Catalog", "CatalogEntry", "load_catalog", "load_mesh", "index_folder", "Match", "retrieve", "search"]

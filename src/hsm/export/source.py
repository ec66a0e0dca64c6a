"""A scene folder read back for an exporter: its ``scene.json`` and the asset library it was made with."""

from __future__ import annotations

from pathlib import Path

from ..assets import AssetLibrary
from ..scene import Scene
from .sceneeval import load_scene_dir

__all__ = ["load_scene_dir", "library_for"]


def library_for(scene: Scene, catalog: str | Path | None = None) -> tuple[AssetLibrary, list[str]]:
    """The asset library that rebuilds ``scene``'s meshes, and warnings.

    ``catalog`` (else the catalogue recorded in the scene's options) is used when the file exists;
    objects of a missing catalogue are drawn as boxes of their size, with a warning.
    """
    path = catalog or scene.options.get("assets_catalog")
    uses_catalog = any(o.asset.source == "catalog" for o in scene.objects)
    if path and Path(path).is_file():
        return AssetLibrary(catalog=path), []
    warnings = []
    if uses_catalog:
        warnings.append(f"asset catalogue {path or '(none recorded)'} not found; its objects are drawn as boxes")
    return AssetLibrary(), warnings

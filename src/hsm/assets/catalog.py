"""The catalogue of an indexed asset pack: typed entries, embeddings, load/save, mesh loading.

A catalogue is one JSON file. Each :class:`CatalogEntry` names a model file
(relative to the pack root) and the 4×4 transform that takes the file's own
frame to the project's asset frame (metres, +Y up, front +Z, origin at the
bottom centre). Loading a mesh re-reads the file and applies the transform;
it never reads outside the pack root.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import trimesh
from pydantic import BaseModel, ConfigDict, Field, model_serializer

from ..errors import InputError
from ..io import atomic_write_text
from ..scene import Joint

CATALOG_VERSION = 1


class CatalogEntry(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    """Stable id: ``<pack>/<file path without extension>``."""
    path: str
    """Model file, relative to the catalogue's pack root (POSIX separators)."""
    name: str
    category: str
    """Canonical vocabulary category, or the normalised raw label when none matches (``known=False``)."""
    known: bool = True
    category_raw: str = ""
    synonyms: list[str] = Field(default_factory=list)
    description: str = ""
    dimensions: tuple[float, float, float]
    """Extent after normalisation ``(w, h, d)``, metres."""
    transform: list[list[float]]
    """4×4 row-major matrix: file frame -> asset frame."""
    triangles: int = 0
    source: str = "manifest"
    """``manifest``, ``hssd`` or ``folder`` (category guessed from the file name)."""
    license: str | None = None
    joints: list[Joint] = Field(default_factory=list)
    """Movable parts the manifest declares, in the asset frame (metres, +Y up, front +Z, origin at the bottom
    centre, the file's own size); ``parts`` names the file's nodes that move with each child link. Left out of the
    catalogue file when empty."""

    @model_serializer(mode="wrap")
    def _omit_no_joints(self, handler: Any) -> dict[str, Any]:
        out: dict[str, Any] = handler(self)
        if not self.joints:
            out.pop("joints", None)
        return out


class Catalog(BaseModel):
    model_config = ConfigDict(extra="forbid")

    version: int = CATALOG_VERSION
    root: str
    """Pack root: relative to the catalogue file's folder when possible, else absolute."""
    embedder: str = "lexical"
    embedder_spec: str | None = None
    """How to rebuild the embedder for queries (``clip:ARCH@PATH``); ``None`` for the built-in ones."""
    entries: list[CatalogEntry] = Field(default_factory=list)
    embeddings: list[list[float]] = Field(default_factory=list)
    """One unit vector per entry (same order), from ``embedder``."""
    warnings: list[str] = Field(default_factory=list)
    """What the indexer skipped or assumed, one line per item."""

    _base: Path | None = None
    _by_id: dict[str, CatalogEntry] | None = None

    def root_path(self) -> Path:
        r = Path(self.root)
        if not r.is_absolute() and self._base is not None:
            r = self._base / r
        return r.resolve()

    def entry(self, entry_id: str) -> CatalogEntry | None:
        if self._by_id is None or len(self._by_id) != len(self.entries):
            self._by_id = {e.id: e for e in self.entries}
        return self._by_id.get(entry_id)

    def embedding_matrix(self) -> np.ndarray:
        if not self.embeddings:
            return np.zeros((len(self.entries), 0), dtype=np.float32)
        return np.asarray(self.embeddings, dtype=np.float32)

    def save(self, path: str | Path) -> Path:
        """Write the catalogue atomically; the pack root is stored relative to it when possible."""
        p = Path(path)
        root = self.root_path() if self._base is not None or Path(self.root).is_absolute() else Path(self.root)
        try:
            rel = os.path.relpath(root, p.resolve().parent)
        except ValueError:  # other drive
            rel = str(root)
        data = self.model_dump(mode="json")
        data["root"] = rel
        return atomic_write_text(p, json.dumps(data, indent=1))


def load_catalog(path: str | Path) -> Catalog:
    """Read a catalogue file; a clear :class:`~hsm.errors.InputError` when it is missing or invalid."""
    p = Path(path)
    if p.is_dir() and (p / "catalog.json").is_file():
        p = p / "catalog.json"
    if not p.is_file():
        raise InputError(f"catalogue {p} does not exist (build one with `hsm assets index DIR -o {p}`)")
    try:
        cat = Catalog.model_validate_json(p.read_text(encoding="utf-8"))
    except (ValueError, OSError) as e:
        first = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise InputError(f"catalogue {p} is not a valid hsm catalogue: {first}") from None
    cat._base = p.resolve().parent
    return cat


def inside(root: Path, target: Path) -> bool:
    """Whether ``target`` (after resolving links and ``..``) lies inside ``root``."""
    try:
        target.resolve().relative_to(root.resolve())
        return True
    except (ValueError, OSError):
        return False


def load_mesh(catalog: Catalog, entry: CatalogEntry) -> trimesh.Trimesh:
    """The entry's mesh in the asset frame (per-face colours), read from inside the pack root."""
    from .meshio import read_model

    root = catalog.root_path()
    f = root / entry.path
    if not inside(root, f):
        raise InputError(f"catalogue entry {entry.id}: {entry.path} is outside the pack folder")
    mesh = read_model(f, root)
    mesh.apply_transform(np.asarray(entry.transform, dtype=float))
    return mesh

"""Indexing a folder of real models into a searchable :class:`~hsm.assets.catalog.Catalog`.

Three layouts are understood, and may be mixed in sub-folders:

* **manifest**: a ``manifest.json`` in a folder covers that folder's subtree.
  It is a list of entries, or an object with an ``entries`` list (plus any
  top-level notes). Per entry: ``file`` (or ``path``), and optionally
  ``name``, ``category`` / ``category_guess`` / ``wnsynset``, ``up`` and
  ``front`` (the file's up and front axes, default ``+Y`` / ``+Z``),
  ``unit`` (metres per file unit, default 1), ``description``, ``synonyms``,
  ``license``, ``joints`` (movable parts: :class:`hsm.scene.Joint` fields plus
  ``parts``, the file's node names; see docs/simulation.md). Informational fields written by common tools (bounding boxes,
  levels, notes) are accepted; any other field is reported and ignored.
* **HSSD-style metadata**: a ``*.csv`` with an ``id`` column and ``category``
  or ``wnsynset``/``wnsynsetkey`` (plus optional ``name``, ``up``, ``front``
  as ``"x,y,z"``); each id's model is found by file stem below that folder.
* **plain folder**: other GLB/glTF/OBJ files; the category is guessed from
  the file name.

Every model is read once (safely, see :mod:`hsm.assets.meshio`) to compute the
transform to the asset frame (metres, +Y up, front +Z, bottom-centre origin)
and its extent. Bad input (missing or corrupt file, NaN or zero-size geometry,
unknown manifest fields, a path escaping the pack) is skipped with a warning
naming the file; indexing never crashes on one model.
"""

from __future__ import annotations

import csv
import json
import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import categories as cats
from .. import knowledge
from ..errors import InputError
from ..scene import Joint
from .catalog import Catalog, CatalogEntry, inside
from .meshio import MODEL_SUFFIXES, read_model

KNOWN_ENTRY_FIELDS = frozenset({
    "file", "path", "id", "name", "category", "category_guess", "wnsynset", "wnsynsetkey", "main_category",
    "up", "front", "unit", "scale", "description", "synonyms", "license", "joints",
    # informational fields of common manifests, accepted and not used
    "bbox_min_m", "bbox_max_m", "extents_m", "triangles", "bytes", "heuristic_horizontal_levels",
    "multi_level_guess", "normals_look_inverted", "support_notes", "source_file", "pack", "origin",
})
LARGE_EXTENT_M = 30.0
"""A model larger than this (in file units, unit not given) is assumed to be in centimetres."""


@dataclass
class _Item:
    file: Path
    name: str
    category_raw: str
    up: np.ndarray
    front: np.ndarray
    unit: float | None
    description: str = ""
    synonyms: list[str] = field(default_factory=list)
    license: str | None = None
    source: str = "manifest"
    joints: list[Joint] = field(default_factory=list)


# --- category and text helpers ---------------------------------------------------------------


def split_name(name: str) -> str:
    """``"bookcaseClosedWide_1"`` -> ``"bookcase closed wide"``."""
    s = re.sub(r"([a-z])([A-Z])", r"\1 \2", name)
    s = re.sub(r"[_\-.]+", " ", s)
    s = re.sub(r"\b\d+\w*\b", " ", s)
    return re.sub(r"\s+", " ", s).strip().lower()


def clean_label(raw: str) -> str:
    """A raw category label without synset suffixes or notes: ``"bed.n.01"`` -> ``"bed"``."""
    s = raw.split("(")[0]
    s = re.sub(r"\.n\.\d+$", "", s.strip())
    return cats.normalize(s)


def map_category(raw: str, name: str) -> tuple[str, bool]:
    """Canonical category for a label (falling back to the file name), and whether it is known."""
    for text in (clean_label(raw), split_name(name)):
        if not text:
            continue
        c, _ = cats.lookup(text)
        if c is not None:
            return c.name, True
        inside = knowledge.current().contained_lookup(text)
        if inside is not None:
            return inside, True
    label = clean_label(raw) or split_name(name) or "object"
    return label.replace(" ", "_"), False


def describe(name: str, category: str, known: bool, extra: str = "") -> str:
    words = split_name(name)
    syn = ", ".join(cats.get(category).synonyms[:4]) if known else ""
    out = f"{words}: {category.replace('_', ' ')}"
    if syn:
        out += f" ({syn})"
    return f"{out}. {extra}".strip() if extra else out


# --- geometry ---------------------------------------------------------------------------


def _axis(value, default: tuple[float, float, float]) -> np.ndarray:
    if value is None or value == "":
        return np.asarray(default, dtype=float)
    if isinstance(value, str):
        v = value.strip().strip("[]()")
        axes = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0), "+z": (0, 0, 1),
                "-z": (0, 0, -1), "x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}
        if v.lower() in axes:
            return np.asarray(axes[v.lower()], dtype=float)
        value = [float(x) for x in re.split(r"[,\s]+", v) if x]
    a = np.asarray(value, dtype=float).reshape(-1)
    if a.shape != (3,) or not np.isfinite(a).all() or np.linalg.norm(a) < 1e-9:
        raise ValueError(f"not a 3-vector: {value!r}")
    return a / np.linalg.norm(a)


def frame_rotation(up: np.ndarray, front: np.ndarray) -> np.ndarray:
    """3×3 rotation taking the file's ``up`` to +Y and ``front`` to +Z (right-handed)."""
    u = up / np.linalg.norm(up)
    f = front - (front @ u) * u
    if np.linalg.norm(f) < 1e-6:
        raise ValueError("up and front axes are parallel")
    f /= np.linalg.norm(f)
    x = np.cross(u, f)
    return np.stack([x, u, f])


def normalising_transform(vertices: np.ndarray, up: np.ndarray, front: np.ndarray, unit: float) -> np.ndarray:
    """4×4: rotate to +Y up / +Z front, scale to metres, put the bbox bottom centre at the origin."""
    r = frame_rotation(up, front) * unit
    v = vertices @ r.T
    lo, hi = v.min(0), v.max(0)
    t = np.eye(4)
    t[:3, :3] = r
    t[:3, 3] = [-(lo[0] + hi[0]) / 2, -lo[1], -(lo[2] + hi[2]) / 2]
    return t


# --- discovery ------------------------------------------------------------------------------


def _parse_manifest(path: Path, warn: Callable[[str], None]) -> list[_Item]:
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        warn(f"{path}: manifest is not valid JSON ({type(e).__name__}); folder skipped")
        return []
    entries = doc.get("entries") if isinstance(doc, dict) else doc
    if not isinstance(entries, list):
        warn(f"{path}: manifest has no 'entries' list; folder skipped")
        return []
    defaults = doc if isinstance(doc, dict) else {}
    items = []
    for k, e in enumerate(entries):
        if not isinstance(e, dict):
            warn(f"{path}: entry {k} is not an object; skipped")
            continue
        f = e.get("file", e.get("path"))
        label = f"{path}: entry {k}" + (f" ({f})" if f else "")
        unknown = sorted(set(e) - KNOWN_ENTRY_FIELDS)
        if unknown:
            warn(f"{label}: unknown field(s) {', '.join(unknown)} ignored")
        if not isinstance(f, str) or not f:
            warn(f"{label}: no 'file'; skipped")
            continue
        try:
            up = _axis(e.get("up", defaults.get("up")), (0, 1, 0))
            front = _axis(e.get("front", defaults.get("front")), (0, 0, 1))
            unit = e.get("unit", e.get("scale", defaults.get("unit")))
            unit = None if unit is None else float(unit)
            if unit is not None and not (np.isfinite(unit) and unit > 0):
                raise ValueError(f"unit must be positive, got {unit}")
        except (TypeError, ValueError) as err:
            warn(f"{label}: {err}; skipped")
            continue
        raw = e.get("category") or e.get("wnsynset") or e.get("wnsynsetkey") or e.get("category_guess") or ""
        syn = e.get("synonyms") or []
        items.append(_Item(path.parent / f, str(e.get("name") or Path(f).stem), str(raw), up, front, unit,
                           str(e.get("description") or ""), [str(s) for s in syn] if isinstance(syn, list) else [],
                           e.get("license") if isinstance(e.get("license"), str) else defaults.get("license")
                           if isinstance(defaults.get("license"), str) else None, "manifest",
                           _manifest_joints(e.get("joints"), label, warn)))
    return items


def _manifest_joints(spec: object, label: str, warn: Callable[[str], None]) -> list[Joint]:
    """The joints a manifest entry declares (``parent`` defaults to ``body``); one bad joint makes the model rigid,
    with a warning."""
    if spec is None:
        return []
    if not isinstance(spec, list):
        warn(f"{label}: 'joints' must be a list; the model is rigid")
        return []
    out = []
    for k, j in enumerate(spec):
        try:
            if not isinstance(j, dict) or not j.get("parts"):
                raise ValueError("a joint needs 'parts': the names of the file's nodes that move")
            out.append(Joint.model_validate({"parent": "body", "name": j.get("child"), **j}))
        except (ValueError, TypeError) as err:
            first = str(err).strip().splitlines()[0][:160]
            warn(f"{label}: joint {k}: {first}; the model is rigid")
            return []
    return out


def _model_files(folder: Path) -> list[Path]:
    out = []
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
        out += [Path(dirpath) / n for n in sorted(filenames) if Path(n).suffix.lower() in MODEL_SUFFIXES]
    return out


def _is_hssd_csv(path: Path) -> bool:
    try:
        with path.open(newline="", encoding="utf-8") as f:
            header = [h.strip().lower() for h in next(csv.reader(f), [])]
    except (OSError, UnicodeDecodeError):
        return False
    return "id" in header and any(h in header for h in ("category", "wnsynset", "wnsynsetkey", "main_category"))


def _parse_hssd(path: Path, warn: Callable[[str], None]) -> list[_Item]:
    by_stem: dict[str, Path] = {}
    for f in _model_files(path.parent):
        by_stem.setdefault(f.stem, f)
    items = []
    with path.open(newline="", encoding="utf-8") as fh:
        for k, row in enumerate(csv.DictReader(fh)):
            row = {(a or "").strip().lower(): (b or "").strip() for a, b in row.items()}
            mid = row.get("id", "")
            if not mid:
                warn(f"{path}: row {k + 2} has no id; skipped")
                continue
            f = by_stem.get(mid)
            if f is None:
                warn(f"{path}: row {k + 2}: no model file for id {mid!r}; skipped")
                continue
            try:
                up = _axis(row.get("up"), (0, 1, 0))
                front = _axis(row.get("front"), (0, 0, 1))
            except ValueError as err:
                warn(f"{path}: row {k + 2} ({mid}): {err}; skipped")
                continue
            raw = row.get("category") or row.get("wnsynsetkey") or row.get("wnsynset") or row.get("main_category", "")
            items.append(_Item(f, row.get("name") or mid, raw, up, front, 1.0, source="hssd"))
    return items


def discover(root: Path, warn: Callable[[str], None]) -> list[_Item]:
    """Every model to index under ``root``, from manifests, HSSD metadata or plain files."""
    items: list[_Item] = []
    covered: list[Path] = []
    for dirpath, dirnames, filenames in os.walk(root):
        d = Path(dirpath)
        dirnames[:] = sorted(n for n in dirnames if not n.startswith("."))
        if any(d == c or c in d.parents for c in covered):
            continue
        if "manifest.json" in filenames:
            items += _parse_manifest(d / "manifest.json", warn)
            covered.append(d)
            continue
        csvs = [d / n for n in sorted(filenames) if n.lower().endswith(".csv") and _is_hssd_csv(d / n)]
        if csvs:
            for c in csvs:
                items += _parse_hssd(c, warn)
            covered.append(d)
            continue
        for n in sorted(filenames):
            if Path(n).suffix.lower() in MODEL_SUFFIXES:
                items.append(_Item(d / n, Path(n).stem, "", np.array([0.0, 1, 0]), np.array([0.0, 0, 1]), None,
                                   source="folder"))
    return items


# --- indexing --------------------------------------------------------------------------------


def index_item(item: _Item, root: Path, warn: Callable[[str], None]) -> CatalogEntry | None:
    """One catalogue entry, or ``None`` (with a warning naming the file) when the model is unusable."""
    try:
        rel = item.file.resolve().relative_to(root) if inside(root, item.file) else None
    except (OSError, ValueError):
        rel = None
    shown = item.file if rel is None else rel
    if rel is None:
        warn(f"skipped {shown}: path escapes the pack folder {root}")
        return None
    try:
        mesh = read_model(item.file, root)
    except InputError as e:
        warn(f"skipped {shown}: {e}")
        return None
    unit = item.unit
    if unit is None:
        ext = mesh.vertices.max(0) - mesh.vertices.min(0)
        unit = 1.0
        if ext.max() > LARGE_EXTENT_M:
            unit = 0.01
            warn(f"{shown}: {ext.max():.1f} units across and no unit given; assumed centimetres")
    try:
        t = normalising_transform(mesh.vertices, item.up, item.front, unit)
    except ValueError as e:
        warn(f"skipped {shown}: {e}")
        return None
    v = mesh.vertices @ t[:3, :3].T + t[:3, 3]
    dims = tuple(float(x) for x in np.round(v.max(0) - v.min(0), 6))
    category, known = map_category(item.category_raw, item.name)
    rel_posix = rel.as_posix()
    return CatalogEntry(id=str(Path(rel_posix).with_suffix("").as_posix()), path=rel_posix, name=item.name,
                        category=category, known=known, category_raw=item.category_raw,
                        synonyms=item.synonyms or (list(cats.get(category).synonyms) if known else []),
                        description=item.description or describe(item.name, category, known),
                        dimensions=dims, transform=np.round(t, 9).tolist(), triangles=int(len(mesh.faces)),
                        source=item.source, license=item.license, joints=item.joints)


def index_folder(folder: str | Path, embedder: str = "auto",
                 warn: Callable[[str], None] | None = None) -> Catalog:
    """Index every model under ``folder``; warnings are collected in ``Catalog.warnings`` (and passed to ``warn``)."""
    from .embedding import get_embedder

    root = Path(folder)
    if not root.is_dir():
        raise InputError(f"asset folder {root} does not exist or is not a folder")
    root = root.resolve()
    warnings: list[str] = []

    def _warn(msg: str) -> None:
        warnings.append(msg)
        if warn is not None:
            warn(msg)

    entries: list[CatalogEntry] = []
    seen: set[str] = set()
    for item in discover(root, _warn):
        e = index_item(item, root, _warn)
        if e is None:
            continue
        if e.id in seen:
            e.id = e.path
        if e.id in seen:
            _warn(f"skipped {e.path}: listed twice")
            continue
        seen.add(e.id)
        entries.append(e)
    entries.sort(key=lambda e: e.id)
    emb = get_embedder(embedder)
    if hasattr(emb, "embed_images") and entries:  # CLIP: match text against what the assets look like
        from .catalog import load_mesh
        from .sheet import render

        probe = Catalog(root=str(root), entries=entries)
        vectors = emb.embed_images([render(load_mesh(probe, e), 224) for e in entries])
    else:
        vectors = emb.embed([e.description for e in entries]) if entries else np.zeros((0, emb.dim))
    return Catalog(root=str(root), embedder=emb.name, entries=entries,
                   embedder_spec=embedder if embedder.startswith("clip:") else None,
                   embeddings=np.round(vectors, 6).tolist(), warnings=warnings)

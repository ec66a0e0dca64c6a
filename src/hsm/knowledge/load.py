"""Load the knowledge base from YAML: the built-in files, then user folders merged over them.

A knowledge folder holds any of::

    objects/*.yaml   (or objects.yaml)   {"objects": [ObjectType, ...]}
    rooms/*.yaml     (or rooms.yaml)     {"rooms": [RoomType, ...]}
    lexicon.yaml                         fields of Lexicon

Merging (``--knowledge DIR``, later folders win): an object or room type whose ``name``
already exists is updated field by field with the keys the new entry gives; a new name is
added. In the lexicon, mappings are updated, lists extended, other values replaced.
Every record is validated by pydantic, then references are checked
(:meth:`KnowledgeBase.check`). Errors name the file and the record.
"""

from __future__ import annotations

import contextlib
import contextvars
from collections.abc import Iterator, Sequence
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from .base import KnowledgeBase, KnowledgeError
from .models import Lexicon, ObjectType, RoomType

try:  # the C loader is ~10x faster; PyYAML wheels ship it
    _Loader: Any = yaml.CSafeLoader
except AttributeError:  # pragma: no cover
    _Loader = yaml.SafeLoader

BUILTIN = "builtin"


def _builtin_dir() -> Path:
    return Path(str(resources.files("hsm.knowledge") / "data"))


def _read(path: Path) -> Any:
    try:
        with path.open(encoding="utf-8") as f:
            return yaml.load(f, Loader=_Loader)
    except (OSError, yaml.YAMLError) as e:
        raise KnowledgeError(f"cannot read knowledge file {path}: {' '.join(str(e).split())}") from None


def _files(folder: Path, section: str) -> list[Path]:
    out = sorted((folder / section).glob("*.yaml")) if (folder / section).is_dir() else []
    single = folder / f"{section}.yaml"
    return ([single] if single.is_file() else []) + out


def _records(folder: Path, section: str) -> Iterator[tuple[Path, dict[str, Any]]]:
    for path in _files(folder, section):
        doc = _read(path)
        if doc is None:
            continue
        items = doc.get(section) if isinstance(doc, dict) else None
        if not isinstance(items, list):
            raise KnowledgeError(f"{path}: expected a mapping with a list under {section!r}")
        for rec in items:
            if not isinstance(rec, dict) or not isinstance(rec.get("name"), str):
                raise KnowledgeError(f"{path}: every entry under {section!r} needs a 'name', got {rec!r:.80}")
            yield path, rec


def _merge_lexicon(base: dict[str, Any], new: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for k, v in new.items():
        old = out.get(k)
        if isinstance(old, dict) and isinstance(v, dict):
            merged = dict(old)
            for kk, vv in v.items():
                if isinstance(merged.get(kk), list) and isinstance(vv, list):
                    merged[kk] = [*merged[kk], *(x for x in vv if x not in merged[kk])]
                else:
                    merged[kk] = vv
            out[k] = merged
        elif isinstance(old, list) and isinstance(v, list):
            out[k] = [*old, *(x for x in v if x not in old)]
        else:
            out[k] = v
    return out


def _validate(model: type[ObjectType] | type[RoomType], rec: dict[str, Any], where: Path) -> Any:
    try:
        return model.model_validate(rec)
    except ValidationError as e:
        first = e.errors()[0]
        loc = ".".join(str(x) for x in first["loc"])
        raise KnowledgeError(f"{where}: {model.__name__} {rec.get('name')!r}: {loc}: {first['msg']}") from None


@lru_cache(maxsize=8)
def load(extra: tuple[str, ...] = ()) -> KnowledgeBase:
    """The built-in knowledge base with the folders ``extra`` merged over it, in order."""
    folders = [_builtin_dir(), *(Path(p) for p in extra)]
    for f in folders[1:]:
        if not f.is_dir():
            raise KnowledgeError(f"knowledge folder {f} does not exist")
    raw: dict[str, dict[str, tuple[Path, dict[str, Any]]]] = {"objects": {}, "rooms": {}}
    lexicon: dict[str, Any] = {}
    for folder in folders:
        for section in ("objects", "rooms"):
            for path, rec in _records(folder, section):
                old = raw[section].get(rec["name"])
                raw[section][rec["name"]] = (path, {**old[1], **rec} if old else rec)
        lex_path = folder / "lexicon.yaml"
        if lex_path.is_file():
            doc = _read(lex_path) or {}
            if not isinstance(doc, dict):
                raise KnowledgeError(f"{lex_path}: expected a mapping")
            lexicon = _merge_lexicon(lexicon, doc)
    objects = {n: _validate(ObjectType, r, p) for n, (p, r) in raw["objects"].items()}
    rooms = {n: _validate(RoomType, r, p) for n, (p, r) in raw["rooms"].items()}
    try:
        lex = Lexicon.model_validate(lexicon)
    except ValidationError as e:
        first = e.errors()[0]
        raise KnowledgeError(f"lexicon: {'.'.join(str(x) for x in first['loc'])}: {first['msg']}") from None
    kb = KnowledgeBase(
        objects=objects, rooms=rooms, lexicon=lex, sources=(BUILTIN, *(str(Path(p).resolve()) for p in extra))
    )
    kb.check()
    return kb


_ACTIVE: contextvars.ContextVar[tuple[str, ...]] = contextvars.ContextVar("hsm_knowledge", default=())


def current() -> KnowledgeBase:
    """The knowledge base in use: the built-in one, or with the folders of :func:`using` merged over it."""
    return load(_ACTIVE.get())


def active_folders() -> tuple[str, ...]:
    """The user folders merged over the built-in knowledge in this context (for workers and caches)."""
    return _ACTIVE.get()


@contextlib.contextmanager
def using(folders: Sequence[str | Path]) -> Iterator[KnowledgeBase]:
    """Use the built-in knowledge with ``folders`` merged over it inside the ``with`` block."""
    key = tuple(str(Path(f).resolve()) for f in folders)
    kb = load(key)
    token = _ACTIVE.set(key)
    try:
        yield kb
    finally:
        _ACTIVE.reset(token)

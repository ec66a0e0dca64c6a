"""Load the knowledge base from YAML: the built-in files, then user folders merged over them.

A knowledge folder holds any of::

    objects/*.yaml   (or objects.yaml)   {"objects": [ObjectType, ...]}
    rooms/*.yaml     (or rooms.yaml)     {"rooms": [RoomType, ...]}
    groups/*.yaml    (or groups.yaml)    {"groups": [Group, ...]}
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
import gc
from collections.abc import Iterator, Sequence
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import pydantic
import yaml
from pydantic import ValidationError

from ..cache import content_key, load_pickle, store_pickle
from .base import KnowledgeBase, KnowledgeError
from .models import BuildingRules, Group, Lexicon, MaterialTable, ObjectType, RoomType

try:  # the C loader is ~10x faster; PyYAML wheels ship it
    _Loader: Any = yaml.CSafeLoader
except AttributeError:  # pragma: no cover
    _Loader = yaml.SafeLoader

BUILTIN = "builtin"


def _builtin_dir() -> Path:
    return Path(str(resources.files("hsm.knowledge") / "data"))


_STR, _INT, _FLOAT = "tag:yaml.org,2002:str", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float"
_BOOL, _NULL = "tag:yaml.org,2002:bool", "tag:yaml.org,2002:null"
_SEQ, _MAP = "tag:yaml.org,2002:seq", "tag:yaml.org,2002:map"


class _Unusual(Exception):
    """A node the fast constructor leaves to PyYAML's (a timestamp, ``.inf``, a merge key, ...)."""


def _construct(node: Any) -> Any:
    """Python data of a composed YAML node: the safe constructor's result for the plain types the knowledge
    files use, without its per-node bookkeeping (it is most of the load time)."""
    tag = node.tag
    if isinstance(node, yaml.ScalarNode):
        v = node.value
        if tag == _STR:
            return v
        try:
            if tag == _INT:
                return int(v)
            if tag == _FLOAT:
                return float(v)
        except ValueError:
            raise _Unusual from None
        if tag == _BOOL:
            return v.lower() in ("true", "yes", "on", "y")
        if tag == _NULL:
            return None
        raise _Unusual
    if isinstance(node, yaml.SequenceNode) and tag == _SEQ:
        return [_construct(c) for c in node.value]
    if isinstance(node, yaml.MappingNode) and tag == _MAP:
        out = {}
        for k, v in node.value:
            key = _construct(k)
            if key == "<<" or isinstance(key, (list, dict)):
                raise _Unusual
            out[key] = _construct(v)
        return out
    raise _Unusual


def _read(path: Path) -> Any:
    try:
        text = path.read_text(encoding="utf-8")
        loader = _Loader(text)
        try:
            node = loader.get_single_node()
        finally:
            loader.dispose()
        if node is None:
            return None
        try:
            return _construct(node)
        except _Unusual:
            return yaml.load(text, Loader=_Loader)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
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


def _validate(model: type[ObjectType] | type[RoomType] | type[Group], rec: dict[str, Any], where: Path) -> Any:
    try:
        return model.model_validate(rec)
    except ValidationError as e:
        first = e.errors()[0]
        loc = ".".join(str(x) for x in first["loc"])
        raise KnowledgeError(f"{where}: {model.__name__} {rec.get('name')!r}: {loc}: {first['msg']}") from None


@lru_cache(maxsize=8)
def load(extra: tuple[str, ...] = ()) -> KnowledgeBase:
    """The built-in knowledge base with the folders ``extra`` merged over it, in order.

    Validated once: the result is kept in the user cache (:mod:`hsm.cache`) under a key of every file it was
    read from and of the code that reads it, and a later process loads it from there (10x faster).
    """
    folders = [_builtin_dir(), *(Path(p) for p in extra)]
    for f in folders[1:]:
        if not f.is_dir():
            raise KnowledgeError(f"knowledge folder {f} does not exist")
    key = _source_key(folders)
    # tens of thousands of small objects are made and kept: the cyclic collector would scan them again and again
    enabled = gc.isenabled()
    gc.disable()
    try:
        kb = load_pickle("knowledge", key)
        if isinstance(kb, KnowledgeBase):
            return kb
        kb = _load(folders, extra)
    finally:
        if enabled:
            gc.enable()
    store_pickle("knowledge", key, kb)
    return kb


def _source_key(folders: list[Path]) -> str:
    """A content key of the knowledge files in ``folders`` (in order), the code that loads them and pydantic."""
    parts: list[bytes | str] = [pydantic.VERSION]
    for py in sorted(Path(__file__).parent.glob("*.py")):
        parts += [py.name, py.read_bytes()]
    for folder in folders:
        parts.append(str(folder.resolve()))
        for f in sorted(folder.rglob("*.yaml")):
            parts += [f.relative_to(folder).as_posix(), f.read_bytes()]
    return content_key(parts)


def _load(folders: list[Path], extra: tuple[str, ...]) -> KnowledgeBase:
    raw: dict[str, dict[str, tuple[Path, dict[str, Any]]]] = {"objects": {}, "rooms": {}, "groups": {}}
    lexicon: dict[str, Any] = {}
    buildings: dict[str, Any] = {}
    for folder in folders:
        buildings = _merge_buildings(buildings, folder / "buildings.yaml")
        for section in ("objects", "rooms", "groups"):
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
    groups = {n: _validate(Group, r, p) for n, (p, r) in raw["groups"].items()}
    try:
        lex = Lexicon.model_validate(lexicon)
    except ValidationError as e:
        first = e.errors()[0]
        raise KnowledgeError(f"lexicon: {'.'.join(str(x) for x in first['loc'])}: {first['msg']}") from None
    try:
        rules = BuildingRules.model_validate(buildings)
    except ValidationError as e:
        first = e.errors()[0]
        raise KnowledgeError(f"buildings: {'.'.join(str(x) for x in first['loc'])}: {first['msg']}") from None
    kb = KnowledgeBase(
        objects=objects,
        rooms=rooms,
        lexicon=lex,
        groups=groups,
        sources=(BUILTIN, *(str(Path(p).resolve()) for p in extra)),
        buildings=rules,
    )
    kb.check()
    return kb


def _merge_buildings(base: dict[str, Any], path: Path) -> dict[str, Any]:
    """``buildings.yaml`` of one folder merged over what came before: room rules and kinds by name (field by
    field), adjacency rules added, other values replaced."""
    if not path.is_file():
        return base
    doc = _read(path) or {}
    if not isinstance(doc, dict):
        raise KnowledgeError(f"{path}: expected a mapping")
    out = dict(base)
    for k, v in doc.items():
        if k in ("rooms", "kinds") and isinstance(v, list):
            by_name = {r["name"]: r for r in out.get(k, []) if isinstance(r, dict) and "name" in r}
            for rec in v:
                if not isinstance(rec, dict) or not isinstance(rec.get("name"), str):
                    raise KnowledgeError(f"{path}: every entry under {k!r} needs a 'name', got {rec!r:.80}")
                by_name[rec["name"]] = {**by_name.get(rec["name"], {}), **rec}
            out[k] = list(by_name.values())
        elif k == "adjacency" and isinstance(v, list):
            out[k] = [*out.get(k, []), *v]
        else:
            out[k] = v
    return out


_ACTIVE: contextvars.ContextVar[tuple[str, ...]] = contextvars.ContextVar("hsm_knowledge", default=())


def current() -> KnowledgeBase:
    """The knowledge base in use: the built-in one, or with the folders of :func:`using` merged over it."""
    return load(_ACTIVE.get())


@lru_cache(maxsize=8)
def load_materials(extra: tuple[str, ...] = ()) -> MaterialTable:
    """The built-in ``materials.yaml`` with those of the folders ``extra`` merged over it (mappings updated)."""
    merged: dict[str, Any] = {}
    for folder in [_builtin_dir(), *(Path(p) for p in extra)]:
        path = folder / "materials.yaml"
        if not path.is_file():
            continue
        doc = _read(path) or {}
        if not isinstance(doc, dict):
            raise KnowledgeError(f"{path}: expected a mapping")
        for key, value in doc.items():
            merged[key] = {**merged[key], **value} if isinstance(value, dict) and key in merged else value
    try:
        return MaterialTable.model_validate(merged)
    except ValidationError as e:
        first = e.errors()[0]
        raise KnowledgeError(f"materials: {'.'.join(str(x) for x in first['loc'])}: {first['msg']}") from None


def materials() -> MaterialTable:
    """The material table in use (the built-in one, or with the folders of :func:`using` merged over it)."""
    return load_materials(_ACTIVE.get())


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

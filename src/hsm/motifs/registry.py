"""The motif library registry: typed motif programs, their signatures and their docs.

A motif program is a plain Python function registered with :func:`motif`.
Its parameters are either *object arguments* (annotated :data:`Item` or
``Item | None``: an object label or a nested motif call) or *value
arguments* with a pydantic-checkable annotation (``Annotated[int, Field(ge=1,
le=50)]``, ``Literal[...]``, ``bool``). The docstring is exactly what a model
is shown (:func:`describe_library`). Adding a motif = adding one module under
:mod:`hsm.motifs.library` that decorates its function with :func:`motif`.
"""

from __future__ import annotations

import inspect
import math
import typing
from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, Any

from pydantic import Field, TypeAdapter, ValidationError

from .arrangement import Arrangement, Leaf

MAX_COUNT = 50
"""Largest count a single motif call may ask for."""
MAX_DISTANCE = 5.0
"""Largest gap, spacing or offset in metres a motif call may ask for."""
MAX_OBJECTS = 500
"""Largest number of objects one scene-motif call tree may create (a requirement may ask for 200 copies, and a
motif may hold two such with their anchor: 200 chairs in rows before a lectern)."""

Item = Leaf | Arrangement
"""An object argument: an object (label) or a nested arrangement (motif call)."""

Count = Annotated[int, Field(ge=1, le=MAX_COUNT)]
Gap = Annotated[float, Field(ge=0.0, le=MAX_DISTANCE)]
Offset = Annotated[float, Field(ge=-MAX_DISTANCE, le=MAX_DISTANCE)]
Angle = Annotated[float, Field(ge=-360.0, le=360.0)]
Seed = Annotated[int, Field(ge=0, le=2**31 - 1)]


@dataclass(frozen=True)
class Param:
    name: str
    kind: str
    """``item`` (object label or nested call), ``optional_item`` or ``value``."""
    annotation: Any
    default: Any
    required: bool

    @property
    def adapter(self) -> TypeAdapter:
        return TypeAdapter(self.annotation)


@dataclass(frozen=True)
class MotifProgram:
    name: str
    func: Callable[..., Arrangement]
    params: tuple[Param, ...]
    doc: str
    unique_types: tuple[int, int]
    touching: bool
    wall: bool

    def param(self, name: str) -> Param | None:
        return next((p for p in self.params if p.name == name), None)

    def signature_text(self) -> str:
        parts = []
        for p in self.params:
            t = "object" if p.kind == "item" else ("object | None" if p.kind == "optional_item" else _type_text(p))
            parts.append(f"{p.name}: {t}" + ("" if p.required else f" = {p.default!r}"))
        return f"{self.name}({', '.join(parts)})"

    def validate_value(self, name: str, value: Any) -> Any:
        """Check one value argument; raises ``ValueError`` with a model-readable message."""
        p = self.param(name)
        if isinstance(value, float) and not math.isfinite(value):
            raise ValueError(f"{self.name}(): argument {name!r} must be a finite number (got {value!r}); "
                             f"expected {_type_text(p)}")
        try:
            return p.adapter.validate_python(value, strict=True)
        except ValidationError as e:
            err = e.errors()[0]
            raise ValueError(f"{self.name}(): argument {name!r} {_describe_error(err)} (got {value!r}); "
                             f"expected {_type_text(p)}") from None


_REGISTRY: dict[str, MotifProgram] = {}


def motif(unique_types: tuple[int, int] = (1, 1), touching: bool = False, wall: bool = False):
    """Register a motif program (decorator). ``unique_types`` is the (min, max) number of distinct object types."""

    def deco(func: Callable[..., Arrangement]) -> Callable[..., Arrangement]:
        hints = typing.get_type_hints(func, include_extras=True)
        params = []
        for name, p in inspect.signature(func).parameters.items():
            ann = hints[name]
            kind = "value"
            if ann == Item or ann is Item:
                kind = "item"
            elif typing.get_origin(ann) in (typing.Union, getattr(__import__("types"), "UnionType")) and \
                    set(typing.get_args(ann)) == {Leaf, Arrangement, type(None)}:
                kind = "optional_item"
            required = p.default is inspect.Parameter.empty
            params.append(Param(name, kind, ann, None if required else p.default, required))
        name = func.__name__
        if name in _REGISTRY:
            raise ValueError(f"motif {name!r} registered twice")
        _REGISTRY[name] = MotifProgram(name, func, tuple(params), inspect.cleandoc(func.__doc__ or ""),
                                       unique_types, touching, wall)
        return func

    return deco


def _load() -> None:
    from . import library  # noqa: F401  (imports every module, which registers its motif)


def get(name: str) -> MotifProgram:
    _load()
    return _REGISTRY[name]


def names() -> list[str]:
    _load()
    return sorted(_REGISTRY)


def describe_library() -> str:
    """The text a model is shown: every motif's signature and docstring."""
    return "\n\n".join(f"{get(n).signature_text()}\n{get(n).doc}" for n in names())


def motif_definitions() -> str:
    """The motif catalogue for the decomposition prompt (the paper's ``motifs`` block): grouped by the number of
    unique object types, each with its description, example and constraints."""
    groups: dict[tuple[int, int], list[str]] = {}
    for n in names():
        p = get(n)
        lines = p.doc.splitlines()
        example = next((ln.split("Example:", 1)[1].split("->")[0].strip() for ln in lines if "Example:" in ln), "")
        lo, hi = p.unique_types
        types = f"{lo} unique object type{'s' if hi > 1 else ''}" if lo == hi else f"{lo} to {hi} unique object types"
        extra = " Requires wall placement." if p.wall else ""
        groups.setdefault(p.unique_types, []).append(
            f"  `{n}`:\n    Description: {lines[0]}\n    Example: {example}\n    Constraints: {types}.{extra}")
    out = []
    for key in sorted(groups):
        out.append(f"### Motifs for {key[0]}" + (f"-{key[1]}" if key[1] != key[0] else "") + " unique object type(s)")
        out.extend(groups[key])
    return "\n".join(out)


def _type_text(p: Param) -> str:
    ann = p.annotation
    base = typing.get_args(ann)[0] if typing.get_origin(ann) is Annotated else ann
    meta = typing.get_args(ann)[1:] if typing.get_origin(ann) is Annotated else ()
    if typing.get_origin(base) is typing.Literal:
        return " | ".join(repr(a) for a in typing.get_args(base))
    text = getattr(base, "__name__", str(base)).replace("typing.", "")
    bounds = []
    for m in meta:
        for c in getattr(m, "metadata", []):
            for attr, sym in (("ge", ">="), ("gt", ">"), ("le", "<="), ("lt", "<")):
                if hasattr(c, attr):
                    bounds.append(f"{sym} {getattr(c, attr)}")
    return text + (f" ({', '.join(bounds)})" if bounds else "")


def _describe_error(err: dict) -> str:
    msg = err.get("msg", "is invalid")
    return msg[0].lower() + msg[1:] if msg else "is invalid"

"""Category view of the knowledge base, for code that needs an object type's basic facts.

Each :class:`Category` is a read-only summary of one :class:`hsm.knowledge.ObjectType` of the
knowledge base in use (:func:`hsm.knowledge.current`): where it lives (floor, wall, ceiling or
on other furniture), its typical size and the names a text may use for it. The knowledge base
is the one source; this module holds no table of its own.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from . import knowledge
from .knowledge import Kind, KnowledgeBase
from .knowledge.words import normalize, singular

__all__ = ["Category", "Kind", "get", "names", "normalize", "singular", "lookup", "is_floor_covering", "find"]


@dataclass(frozen=True)
class Category:
    name: str
    kind: Kind
    dims: tuple[float, float, float]
    """Typical ``(width, height, depth)`` in metres (the size prior's ``typical``)."""
    synonyms: tuple[str, ...] = ()
    against_wall: bool = False
    """Usually stands with its back to a wall."""
    parent: str | None = None
    """Broader category used when nothing closer exists."""
    ignore_collision: bool = False
    """Flat floor covering others may stand on (rugs)."""
    has_surface: bool = False
    """Has a usable surface for small objects."""
    tags: tuple[str, ...] = ()
    """The object type's roles."""


@lru_cache(maxsize=8)
def _view(kb: KnowledgeBase) -> dict[str, Category]:
    return {
        o.name: Category(
            o.name,
            o.kind,
            o.size.typical,
            tuple(o.synonyms),
            o.against_wall,
            o.parent,
            o.floor_covering,
            o.has_surface,
            tuple(o.roles),
        )
        for o in kb
    }


def _kb() -> KnowledgeBase:
    return knowledge.current()


def get(name: str) -> Category:
    """The category with this exact canonical name (``KeyError`` otherwise)."""
    return _view(_kb())[name]


def find(name: str | None) -> Category | None:
    """The category with this exact canonical name, or ``None``."""
    return _view(_kb()).get(name) if name else None


def names() -> list[str]:
    return list(_view(_kb()))


def is_floor_covering(name: str) -> bool:
    """A flat floor covering (rug, mat) that other furniture may stand on."""
    cat, _ = lookup(name)
    return bool(cat and cat.ignore_collision)


def lookup(text: str) -> tuple[Category | None, str]:
    """Closest category for a free-form name, and how it was matched.

    Tries, in order: the exact name, a synonym or a plural (``exact``); the longest known
    name ending the phrase, i.e. its head noun with modifiers (``head``). A phrase whose head
    noun is unknown gives ``(None, "unknown")``: a different object is never guessed.
    """
    kb = _kb()
    view = _view(kb)
    exact = kb.lookup(text)
    if exact is not None:
        return view[exact], "exact"
    t = normalize(text)
    head, _ = kb.head_lookup(t)
    if head is not None:
        return view[head], "head"
    # a closed compound whose last part is known ("cookbooks": book)
    words = t.split()
    if words:
        tail, _ = kb.compound_lookup(words[-1])
        if tail is not None:
            return view[tail], "head"
    return None, "unknown"

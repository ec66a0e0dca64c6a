"""The relation vocabulary: canonical names (:class:`Rel`) and the English phrases that name them.

The data lives in ``hsm/knowledge/data/relations.yaml`` and is validated here by pydantic
when first used: every :class:`Rel` has exactly one entry, every phrase and alias names one
relation only, sides and inverses are consistent.

Phrase lookup for parsers (text is matched lower case, on word boundaries, with runs of
white space as one space)::

    >>> from hsm import relations
    >>> relations.vocabulary()["to the left of"]
    <Rel.LEFT_OF: 'left_of'>
    >>> [(m.phrase, m.rel.value) for m in relations.find_phrases("a lamp to the left of the bed")]
    [('to the left of', 'left_of')]

:func:`find_phrases` prefers the longest phrase at each position ("next to the window" over
"next to"), then scans on after it. A phrase whose entry is *reversed* ("flanked by",
"surrounded by") has the reference as its grammatical subject: in "a bed flanked by two
nightstands" the nightstands are ``on_each_side`` of the bed.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from enum import StrEnum
from functools import cache
from importlib import resources
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from .sides import Side


class Rel(StrEnum):
    """Canonical relation names (the values are what ``scene.json``, plans and annotations store)."""

    NEXT_TO = "next_to"
    NEAR = "near"
    FAR = "far"
    ACROSS_FROM = "across_from"
    LEFT_OF = "left_of"
    RIGHT_OF = "right_of"
    IN_FRONT_OF = "in_front_of"
    BEHIND = "behind"
    SIDE_OF = "side_of"
    ON_EACH_SIDE = "on_each_side"
    ON_TOP = "on_top"
    INSIDE_OF = "inside_of"
    ABOVE = "above"
    UNDER = "under"
    FACE_TO = "face_to"
    FACE_SAME_AS = "face_same_as"
    CENTER_ALIGNED = "center_aligned"
    MIDDLE_OF = "middle_of"
    BETWEEN = "between"
    SURROUND = "surround"
    AGAINST_WALL = "against_wall"
    ON_WALL = "on_wall"
    CORNER_OF_ROOM = "corner_of_room"
    MIDDLE_OF_ROOM = "middle_of_room"
    NEXT_TO_WINDOW = "next_to_window"
    NEXT_TO_DOOR = "next_to_door"
    HANG_FROM_CEILING = "hang_from_ceiling"
    INSIDE_ROOM = "inside_room"


Kind = Literal["object", "ternary", "room"]
Element = Literal["wall", "door", "window", "floor", "ceiling"]

DATA_FILE = ("knowledge", "data", "relations.yaml")
"""Path of the vocabulary inside the ``hsm`` package."""


class RelationInfo(BaseModel):
    """One relation of the vocabulary file (validated)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: Rel
    kind: Kind
    side: Side | None = None
    inverse: Rel | None = None
    element: Element | None = None
    base: Rel | None = None
    """Room relations to one element: the object relation it is (``next_to_window``: ``next_to`` a window)."""
    symmetric: bool = False
    aliases: tuple[str, ...] = ()
    phrases: tuple[str, ...] = ()
    """Expanded phrases that take the reference after them, lower case; a leading ``~`` marks a reversed one."""
    bare: tuple[str, ...] = ()
    """Expanded phrases whose reference is implied ("to the left", "on each side", "nearby")."""
    summary: str = Field(min_length=1)

    @field_validator("aliases")
    @classmethod
    def _aliases(cls, v: tuple[str, ...]) -> tuple[str, ...]:
        bad = [a for a in v if not re.fullmatch(r"[a-z][a-z0-9_]*", a)]
        if bad:
            raise ValueError(f"aliases must be lower-case identifiers, got {bad}")
        return v

    @field_validator("phrases", "bare", mode="before")
    @classmethod
    def _expand(cls, v: list[str]) -> tuple[str, ...]:
        out: list[str] = []
        for p in v:
            if not isinstance(p, str) or not p.strip():
                raise ValueError(f"a phrase must be a non-empty string, got {p!r}")
            for e in _expand(p):
                if e not in out:
                    out.append(e)
        return tuple(out)

    @model_validator(mode="after")
    def _consistent(self) -> RelationInfo:
        if (self.kind == "room") != (self.element is not None):
            raise ValueError(f"{self.name}: room relations (and only they) name an element")
        both = set(self.phrases) & set(self.bare)
        if both:
            raise ValueError(f"{self.name}: {sorted(both)} listed both as phrases and bare")
        return self

    @property
    def is_room(self) -> bool:
        return self.kind == "room"


class _File(BaseModel):
    model_config = ConfigDict(extra="forbid")

    relations: dict[Rel, dict]


def _expand(phrase: str) -> list[str]:
    """``"against (the|a) wall"`` -> ``["against the wall", "against a wall"]`` (normalised)."""
    rev = phrase.startswith("~")
    body = phrase[1:] if rev else phrase
    parts = re.split(r"\(([^()]*)\)", body)
    choices = [[p] if k % 2 == 0 else p.split("|") for k, p in enumerate(parts)]
    out = []
    for combo in itertools.product(*choices):
        text = normalize("".join(combo))
        if not text:
            raise ValueError(f"phrase {phrase!r} expands to an empty phrase")
        out.append(("~" if rev else "") + text)
    return out


def normalize(text: str) -> str:
    """Lower case, runs of white space as one space, trimmed (how phrases and texts are compared)."""
    return re.sub(r"\s+", " ", text.lower()).strip()


class VocabularyError(ValueError):
    """The vocabulary file is invalid (a bug of the shipped data, raised when it is first loaded)."""


@dataclass(frozen=True)
class Phrase:
    """One phrase of the vocabulary."""

    text: str
    rel: Rel
    reversed: bool = False
    """The phrase's grammatical subject is the reference ("flanked by", "surrounded by")."""
    bare: bool = False
    """The reference is implied, not named after the phrase ("to the left", "on each side")."""


@dataclass(frozen=True)
class PhraseMatch:
    """A phrase found in a text: ``text[start:end] == phrase`` (on the normalised text)."""

    start: int
    end: int
    phrase: str
    rel: Rel
    reversed: bool = False
    bare: bool = False


@dataclass(frozen=True)
class _Vocabulary:
    infos: dict[Rel, RelationInfo]
    phrases: tuple[Phrase, ...]
    """Longest first."""
    by_text: dict[str, Phrase]
    names: dict[str, Rel]
    room_names: dict[str, Rel]


def _read_file() -> dict:
    path = resources.files("hsm").joinpath(*DATA_FILE)
    return yaml.safe_load(path.read_text(encoding="utf-8"))


@cache
def _load() -> _Vocabulary:
    raw = _read_file()
    try:
        parsed = _File.model_validate(raw)
        infos = {rel: RelationInfo.model_validate({"name": rel, **body}) for rel, body in parsed.relations.items()}
    except ValidationError as e:
        raise VocabularyError(f"invalid relation vocabulary {'/'.join(DATA_FILE)}: {e}") from None
    missing = [r.value for r in Rel if r not in infos]
    if missing:
        raise VocabularyError(f"relation vocabulary lacks {missing}")
    by_text: dict[str, Phrase] = {}
    names: dict[str, Rel] = {}
    room_names: dict[str, Rel] = {}
    for rel, inf in infos.items():
        if inf.inverse is not None and infos[inf.inverse].inverse != rel:
            raise VocabularyError(f"{rel}: inverse {inf.inverse} does not name {rel} back")
        if inf.side is not None and inf.kind != "object":
            raise VocabularyError(f"{rel}: only object relations have a side")
        for p, bare in [(p, False) for p in inf.phrases] + [(p, True) for p in inf.bare]:
            ph = Phrase(p.lstrip("~"), rel, p.startswith("~"), bare)
            if ph.text in by_text and by_text[ph.text].rel != rel:
                raise VocabularyError(f"phrase {ph.text!r} names both {by_text[ph.text].rel} and {rel}")
            by_text[ph.text] = ph
        table = room_names if inf.is_room else names
        for a in (rel.value, *inf.aliases):
            if a in table and table[a] != rel:
                raise VocabularyError(f"alias {a!r} names both {table[a]} and {rel}")
            table[a] = rel
    ordered = tuple(sorted(by_text.values(), key=lambda p: (-len(p.text), p.text)))
    return _Vocabulary(infos, ordered, by_text, names, room_names)


def info(rel: Rel | str) -> RelationInfo:
    """The vocabulary entry of a relation (kind, side, inverse, element, phrases, summary)."""
    return _load().infos[Rel(rel)]


def vocabulary() -> dict[str, Rel]:
    """Every phrase (lower case) -> the relation it names, longest phrase first."""
    return {p.text: p.rel for p in _load().phrases}


def phrase_entries() -> tuple[Phrase, ...]:
    """Every phrase with its relation and direction, longest first (for parsers)."""
    return _load().phrases


def phrases(rel: Rel | str, bare: bool = False, reversed: bool = False) -> tuple[str, ...]:
    """The phrases naming ``rel`` that take a reference after them, in file order; ``bare=True``: the ones
    whose reference is implied instead. Reversed phrases ("flanked by") only with ``reversed=True``."""
    inf = info(rel)
    return tuple(p.lstrip("~") for p in (inf.bare if bare else inf.phrases) if reversed or not p.startswith("~"))


def find_phrases(text: str) -> list[PhraseMatch]:
    """Relation phrases in ``text``, left to right, longest first at each position, not overlapping.

    Offsets refer to :func:`normalize` ``(text)``.
    """
    t = normalize(text)
    out: list[PhraseMatch] = []
    pos = 0
    while pos < len(t):
        m = match_at(t, pos)
        if m is not None:
            out.append(m)
            pos = m.end
            continue
        nxt = t.find(" ", pos)
        if nxt < 0:
            break
        pos = nxt + 1
    return out


def match_at(text: str, pos: int = 0) -> PhraseMatch | None:
    """The longest phrase starting at ``pos`` of an already :func:`normalize`-d ``text`` (word boundaries)."""
    if pos > 0 and text[pos - 1].isalnum():
        return None
    for p in _load().phrases:
        end = pos + len(p.text)
        if text.startswith(p.text, pos) and (end == len(text) or not text[end].isalnum()):
            return PhraseMatch(pos, end, p.text, p.rel, p.reversed, p.bare)
    return None


def parse_name(name: str, room: bool = False) -> Rel:
    """A relation from its name or an alias (``"left of"``, ``"Left-Of"``, ``"facing"``, ``"on"``).

    ``room=True`` reads names of object–room relations first (``"on"`` -> ``on_wall``,
    ``"against"`` -> ``against_wall``), as in an annotation's architecture column.
    Raises ``KeyError`` for an unknown name.
    """
    key = re.sub(r"[\s\-]+", "_", name.strip().lower())
    v = _load()
    tables = (v.room_names, v.names) if room else (v.names, v.room_names)
    for table in tables:
        if key in table:
            return table[key]
    raise KeyError(f"unknown relation {name!r}")


def room_relations() -> frozenset[Rel]:
    """Relations whose reference is the room (a wall, the floor, the ceiling, a door or a window)."""
    return frozenset(r for r, i in _load().infos.items() if i.is_room)


def room_variant(rel: Rel | str, element: str) -> Rel | None:
    """The room relation that is ``rel`` to an ``element`` (``next_to`` + ``window`` -> ``next_to_window``)."""
    r = Rel(rel)
    for name, inf in _load().infos.items():
        if inf.base == r and inf.element == element:
            return name
    return None


def side_relations() -> dict[Rel, Side]:
    """Relations defined by one side of the reference's frame, with that side."""
    return {r: i.side for r, i in _load().infos.items() if i.side is not None}

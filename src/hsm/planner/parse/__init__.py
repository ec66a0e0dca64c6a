"""The rule planner's language understanding: English text -> :class:`RequirementPlan`, with spaCy.

>>> from hsm.planner.parse import parse
>>> plan = parse("A bedroom with two nightstands beside the bed.")
>>> sorted((o.name, o.amount) for o in plan.objects)
[('bed', 1), ('nightstand', 2)]

The passes are in :mod:`.parser`; object nouns in :mod:`.mentions`; the spaCy pipeline in
:mod:`.nlp`. The result is deterministic for a given text and knowledge base.
"""

from __future__ import annotations

import re

from ...errors import InputError
from ...knowledge import KnowledgeBase, current
from ..schema import RequirementPlan
from .nlp import analyse, model_words, prepare
from .parser import (
    Parse,
    build_plan,
    choose_variants,
    find_mentions,
    people_count,
    read_arrangements,
    read_attributes,
    read_quantities,
    read_relations,
    room_spans,
    unknown_kinds,
)
from .typos import correct
from .unread import unread_words

__all__ = ["parse", "room_type_of", "people_of", "NotUnderstood", "check_english"]


class NotUnderstood(InputError):
    """The text names no object and no room type, or is not English."""


_WORD = re.compile(r"[a-z]+")
_OTHER_LANGUAGE = frozenset(
    {
        "le",
        "la",
        "les",
        "un",
        "une",
        "des",
        "avec",
        "et",
        "du",
        "de",
        "dans",
        "sur",
        "der",
        "die",
        "das",
        "und",
        "mit",
        "ein",
        "eine",
        "einem",
        "einer",
        "el",
        "los",
        "las",
        "con",
        "una",
        "y",
        "il",
        "lo",
        "gli",
        "uno",
        "di",
        "het",
        "een",
        "met",
        "en",
        "och",
        "med",
        "ett",
        "z",
        "i",
        "na",
        "w",
        "com",
        "um",
        "uma",
        "e",
        "em",
        "para",
        "zu",
        "im",
        "ist",
        "sind",
        "est",
        "sont",
        "es",
        "son",
        "per",
        "del",
        "della",
        "og",
        "af",
    }
)


def check_english(text: str) -> None:
    """Raise :class:`NotUnderstood` when ``text`` is clearly not English."""
    from spacy.lang.en.stop_words import STOP_WORDS

    words = _WORD.findall(prepare(text))
    if len(words) < 3:
        if not words and text.strip():
            raise NotUnderstood("only English is understood; the text has no English words")
        return
    english = sum(w in STOP_WORDS for w in words)
    foreign = sum(w in _OTHER_LANGUAGE and w not in ("a", "i", "in", "on", "per", "es") for w in words)
    if english / len(words) < 0.12 and foreign >= 1 or foreign > max(2, english):
        raise NotUnderstood("only English is understood; this text looks like another language")


def _room_type(kb: KnowledgeBase, text: str) -> str | None:
    found = kb.find_room(text)
    if found is not None:
        return found[0]
    t = " " + re.sub(r"[^a-z' ]+", " ", prepare(text)) + " "
    other = re.search(r" ([a-z]+(?:'s)?) (room|studio|workshop|shop|store|hall|lab|office)s? ", t)
    if (
        other
        and other.group(1) not in ("a", "an", "the", "this", "my", "our", "your", "their", "one", "same")
        and other.group(1) not in kb.attribute_words
        and other.group(1) not in kb.non_objects
    ):
        return f"{other.group(1)} {other.group(2)}"
    return None


def room_type_of(text: str, kb: KnowledgeBase | None = None) -> str:
    """The room type the text names (earliest, longest), else the knowledge base's default."""
    kb = kb or current()
    return _room_type(kb, text) or kb.lexicon.default_room_type


def _parse(text: str, kb: KnowledgeBase) -> Parse:
    doc = analyse(text)
    p = Parse(text=text, doc=doc, kb=kb)
    p.room_tokens = room_spans(kb, doc)
    find_mentions(p)
    read_quantities(p)
    read_arrangements(p)
    read_attributes(p)
    read_relations(p)
    unknown_kinds(p)
    return p


def people_of(text: str, kb: KnowledgeBase | None = None) -> int | None:
    """How many people the text says the room is for, if it says."""
    kb = kb or current()
    return people_count(_parse(text, kb))


def parse(text: str, room_type: str | None = None, kb: KnowledgeBase | None = None) -> RequirementPlan:
    """Decompose a scene description into the objects it asks for and their relations.

    Raises :class:`NotUnderstood` for text that is not English, or that names no object and no
    room type ("hello").
    """
    kb = kb or current()
    check_english(text)
    text, typos = correct(prepare(text), kb, model_words())
    p = _parse(text, kb)
    p.notes[:0] = typos
    choose_variants(p)
    named_room = _room_type(kb, text)
    p.notes.extend(unread_words(p))
    plan = build_plan(p, room_type or named_room or kb.lexicon.default_room_type)
    if not plan.objects and named_room is None and room_type is None:
        raise NotUnderstood(
            'the text names no object and no room type; describe a room, e.g. "a bedroom with a bed and a desk"'
        )
    return plan

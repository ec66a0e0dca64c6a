"""Container nouns: "a DJ setup", "a reading corner", "a plant collection", "an aquarium stand".

A container noun (the lexicon's ``container_nouns``) with a modifier stands for what it holds:

1. the lexicon's ``contents`` for the modifier ("dj": a DJ table with two decks, a mixer and two speakers): the
   mention becomes the first object, the others are added with it (:attr:`Mention.contents`);
2. else a modifier the knowledge base knows is the content: "a beanbag area" is bean bags, "a plant collection"
   plants; small things on display or on a stand stand on the noun's ``container_hosts`` furniture ("a hat
   display": a display table named ``hat_display`` with hats on it; "an aquarium stand": a stand with an
   aquarium on it);
3. else the phrase is an approximate object of its own ("a charging station"), reported.

A known phrase wins ("a chess set", "a shampoo station"); a container the text fills itself ("a reading corner
with an armchair and a lamp", "a seating area of two sofas") adds nothing. What could not be read is noted in
:attr:`Mention.unread`.
"""

from __future__ import annotations

import re
from typing import Any

from ...knowledge import KnowledgeBase
from ...knowledge.words import singular
from .mentions import Mention

_FILLED = frozenset({"with", "of", "featuring", "including", "containing"})
_SOFT = frozenset({"corner", "area", "nook", "zone"})
"""Containers that are places in the room: one the knowledge base cannot fill is no object."""
_MANY = frozenset({"collection", "display", "area", "corner", "nook", "zone"})


def _modifiers(kb: KnowledgeBase, doc: Any, tok: Any, stop: set[int]) -> list[Any]:
    """The compound run before a container noun ("dj", "video conferencing", "children's play")."""
    run: list[Any] = []
    k = tok.i - 1
    inside = {tok.i}
    while k >= 0 and k not in stop:
        t = doc[k]
        if t.head.i not in inside or t.dep_ not in ("compound", "amod", "nmod", "poss") or t.is_punct:
            break
        if t.lower_ in kb.attribute_words or t.like_num or t.pos_ in ("DET", "NUM"):
            break
        run.insert(0, t)
        inside.add(k)
        k -= 1
    return [t for t in run if re.fullmatch(r"[a-z][a-z0-9-]*", t.lower_)]


def _filled(tok: Any) -> bool:
    """The text says itself what the container holds ("a reading corner *with* an armchair")."""
    return any(c.dep_ == "prep" and c.lower_ in _FILLED for c in tok.children)


def _contents(kb: KnowledgeBase, words: list[str]) -> list[tuple[int, str]] | None:
    """The lexicon's contents for the longest tail of the modifier words ("children's play" -> "play")."""
    for i in range(len(words)):
        phrase = " ".join(words[i:])
        got = kb.contents(phrase) or kb.contents(singular(phrase))
        if got:
            return got
    return None


def resolve_containers(
    kb: KnowledgeBase, doc: Any, mentions: list[Mention], sent_of: list[int], blocked: set[int]
) -> tuple[list[Mention], list[str]]:
    """``mentions`` with every container noun read as what it holds (see the module's doc), and what could not
    be read."""
    lex = kb.lexicon
    nouns = set(lex.container_nouns)
    unread: list[str] = []
    if not nouns:
        return mentions, unread
    at = {i: m for m in mentions for i in range(m.start, m.end)}
    out = list(mentions)
    for tok in doc:
        c = singular(tok.lower_)
        if c not in nouns or tok.pos_ not in ("NOUN", "PROPN") or tok.i in blocked:
            continue
        here = at.get(tok.i)
        if here is not None and here.head != tok.i:
            continue  # a modifier of a longer name
        if here is not None and here.known and not here.label and len(here.words) > 1:
            continue  # a known phrase wins ("a chess set", "a shampoo station")
        mods = _modifiers(kb, doc, tok, blocked)
        if not mods:
            continue
        words = [t.lower_.removesuffix("'s").removesuffix("'") for t in mods]
        start, end = mods[0].i, tok.i + 1
        if _filled(tok):
            if here is not None:
                out.remove(here)  # "a seating area with two sofas": the sofas are the objects
            continue
        phrase = " ".join([*words, tok.lower_])
        m = Mention(start, end, "", True, [t.lower_ for t in doc[start:end]], sent_of[tok.i])
        m.container = c
        m.plural = tok.tag_ in ("NNS", "NNPS")
        items = _contents(kb, words)
        known = kb.lookup(" ".join(words)) or kb.lookup(singular(" ".join(words)))
        others = [x for x in out if x is not here and (x.end <= start or x.start >= end) and x.known]
        if (
            items
            and c in _SOFT
            and any(kb.same_kind(x.name, items[0][1]) or kb.same_kind(items[0][1], x.name) for x in others)
        ):
            if here is not None:  # "a kitchen and dining area: ... a dining table with six chairs"
                out.remove(here)
            continue
        if items:
            m.name = items[0][1]
            m.contents = items[1:]
            m.container_count = items[0][0]
        elif known is not None:
            o = kb.object(known)
            host = lex.container_hosts.get(c)
            if c == "stand" and host is not None:  # "an aquarium stand", "a plant stand": a stand, what on it
                m.name, m.label = host, "_".join([*words, c]).replace("-", "_")
                m.contents = [(1, known)] if o.kind == "small" else []
            elif o.kind == "small" and host is not None:
                m.name, m.label = host, "_".join([*words, c]).replace("-", "_")
                m.contents = [(3 if c in _MANY else 1, known)]
            else:
                m.name = known
                if c in _MANY:
                    m.container_count = 3 if o.kind == "small" else 2
        elif c in _SOFT:
            unread.append(f"not understood: '{phrase}' (a place in the room whose contents are unknown)")
            if here is not None:
                out.remove(here)
            continue
        else:
            host = lex.container_hosts.get(c)
            m.known = host is not None
            m.name = host if host is not None else re.sub(r"[^a-z0-9_]", "", "_".join([*words, c]).replace("-", "_"))
            if host is not None:
                m.label = "_".join([*words, c]).replace("-", "_")
            m.unread = f"approximate: '{phrase}': the knowledge base does not say what it holds"
        if here is not None:
            out.remove(here)
        for other in [x for x in out if x.start < end and x.end > start]:
            out.remove(other)
        out.append(m)
    return sorted(out, key=lambda x: x.start), unread

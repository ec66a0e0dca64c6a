"""No silent guesses: the words of a text the planner could not place, for the plan's notes and the scene report.

After parsing, every content word that is in no object's name, no attribute, no part, no room name, no
relation or arrangement phrase and no count is listed: an adjective it ignored ("ignored: 'colourful' (says
how the room is)"), a noun it did not read as an object ("not understood: 'waterbed'"). Nouns that are never
objects by the lexicon ("a cosy *vibe*") are listed as ignored too. Approximate objects, container contents
and typo corrections are noted where they are made (:mod:`.parser`, :mod:`.containers`, :mod:`.typos`).
"""

from __future__ import annotations

from typing import Any

from ...knowledge.words import singular
from .mentions import UNITS
from .vocabulary import KEEP_IN_PATH, ROOM_NOUNS, STRUCTURE_NOUNS

_QUIET = frozenset(
    {
        "lot",
        "lots",
        "plenty",
        "kind",
        "sort",
        "type",
        "way",
        "bit",
        "pair",
        "set",
        "number",
        "couple",
        "dozen",
        "half",
        "left",
        "right",
        "other",
        "opposite",
        "near",
        "far",
        "top",
        "bottom",
        "least",
        "most",
        "more",
        "less",
        "small",
        "large",
        "big",
    }
)
"""Words of counts and relation phrases the passes read without leaving a trace on an object."""


def unread_words(p: Any) -> list[str]:
    """One note per content word of ``p`` (a :class:`~.parser.Parse`) that the planner did not place."""
    kb = p.kb
    lex = kb.lexicon
    used: set[str] = set()
    for m in p.mentions:
        for a in m.attrs:
            used.update(a.replace("-", " ").split())
            used.add(a)
        used.update(m.words)
        used.update(m.desc.split())
    skip = (
        set(lex.collectives)
        | set(lex.group_nouns)
        | set(lex.number_words)
        | set(lex.people_nouns)
        | set(lex.feature_nouns)
        | set(lex.part_nouns)
        | set(lex.room_head_nouns)
        | set(lex.container_nouns)
        | STRUCTURE_NOUNS
        | set(ROOM_NOUNS)
        | KEEP_IN_PATH
        | UNITS
        | _QUIET
        | used
    )
    for phrase in lex.arrangement_phrases:
        skip.update(phrase.split())
    notes: list[str] = []
    seen: set[str] = set()
    for tok in p.doc:
        w = tok.lower_
        if (
            not tok.is_alpha
            or tok.is_stop
            or len(w) < 3
            or tok.i in p.at
            or tok.i in p.room_tokens
            or tok.i in p.part_tokens
            or w in skip
            or singular(w) in skip
            or tok.like_num
            or w in seen
        ):
            continue
        if tok.pos_ in ("NOUN", "PROPN"):
            seen.add(w)
            if w in kb.non_objects or singular(w) in kb.non_objects or w in kb.attribute_words:
                notes.append(f"ignored: '{w}' (not an object)")
            else:
                notes.append(f"not understood: '{w}' (a noun that names no object the planner knows)")
        elif tok.dep_ in ("pobj", "dobj", "conj", "appos", "attr") and tok.pos_ in ("ADJ", "VERB", "X"):
            seen.add(w)  # a noun the tagger missed ("a *waterbed*")
            notes.append(f"not understood: '{w}' (a word where an object was expected)")
        elif tok.pos_ == "ADJ" or tok.pos_ == "VERB" and tok.dep_ == "amod":
            seen.add(w)
            room = tok.head.i in p.room_tokens
            notes.append(f"ignored: '{w}'" + (" (says how the room is)" if room else " (an attribute of no object)"))
    return notes

"""Typos in object and room names: "four chiars", "a bedrrom", "a coffe table".

A word of five letters or more that spaCy's English vocabulary does not hold and that is one edit (a letter
added, dropped, changed, or two swapped) from exactly one word of the knowledge base's object and room names
is read as that word. Every correction is reported ("read 'chiars' as 'chairs'"); real words ("places",
"filling") and words no name is one edit from are left as they are.
"""

from __future__ import annotations

import re
from collections.abc import Container
from functools import lru_cache

from ...knowledge import KnowledgeBase

_WORD = re.compile(r"(?<![\w'-])[a-z]{5,}(?![\w'-])")


def _one_edit(a: str, b: str) -> bool:
    """``a`` and ``b`` differ by one insertion, deletion, substitution or swap of neighbours."""
    if a == b or abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        return len(diff) == 1 or (
            len(diff) == 2 and diff[1] == diff[0] + 1 and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]]
        )
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    i = 0
    while i < len(short) and short[i] == long_[i]:
        i += 1
    return short[i:] == long_[i + 1 :]


@lru_cache(maxsize=4)
def _vocabulary(kb: KnowledgeBase) -> frozenset[str]:
    words: set[str] = set()
    for alias in (*kb.aliases, *kb.room_aliases):
        for w in alias.split():
            if w.isalpha():
                words.update((w, w + "es" if w.endswith(("s", "x", "z", "ch", "sh")) else w + "s"))
    return frozenset(words)


@lru_cache(maxsize=4)
def _lexicon_words(kb: KnowledgeBase) -> frozenset[str]:
    """The lexicon's own words (parts, containers, people, attributes, non-objects): never misspelt names."""
    lex = kb.lexicon
    words = {*kb.attribute_words, *kb.non_objects, *lex.part_nouns, *lex.feature_nouns, *lex.container_nouns}
    words |= {*lex.room_head_nouns, *lex.people_nouns, *lex.collectives, *lex.number_words}
    return frozenset(words | {w + "s" for w in words})


def correct(text: str, kb: KnowledgeBase, known: Container[str]) -> tuple[str, list[str]]:
    """``text`` with its typos in names corrected, and one note per correction. ``known``: the words of the
    language model's vocabulary (never corrected)."""
    vocab = _vocabulary(kb)
    notes: list[str] = []
    out: list[str] = []
    last = 0
    for m in _WORD.finditer(text):
        w = m.group(0)
        if w in vocab or w in known or w in _lexicon_words(kb) or w.endswith("ly"):
            continue  # a known word or an adverb: not a misspelt name
        found = sorted(v for v in vocab if v[0] == w[0] and _one_edit(w, v))
        if len(found) != 1:
            continue
        out.append(text[last : m.start()] + found[0])
        last = m.end()
        notes.append(f"typo: read '{w}' as '{found[0]}'")
    out.append(text[last:])
    return "".join(out), notes

"""Parts of furniture named in the text: attributes of their host, never objects.

"A bed with a padded backboard", "a lamp with a linen shade", "the bed has brass legs", "a bed whose
headboard is upholstered in green velvet": the part (the lexicon's ``part_nouns`` and ``feature_nouns``)
and its modifiers become one attribute of the host ("padded backboard"). A part noun that also names an
object ("cushion") is a part only when it has no place of its own ("a stool with a cushion *on it*" is a
cushion) and its host is a seat. A counted feature ("a bookshelf with five shelves") stays the host's
``five-shelf`` attribute (:func:`hsm.planner.parse.parser.read_attributes`).
"""

from __future__ import annotations

from typing import Any

from ...knowledge import KnowledgeBase
from ...knowledge.words import singular
from .mentions import Mention

_ATTACH = frozenset({"with", "has", "have", "having", "featuring", "features", "feature", "boasting", "and"})


def _is_part_word(kb: KnowledgeBase, tok: Any) -> bool:
    lex = kb.lexicon
    w = singular(tok.lower_)
    return tok.pos_ in ("NOUN", "PROPN") and (
        w in lex.part_nouns or w in lex.feature_nouns or tok.lower_ in lex.part_nouns
    )


def _owner_token(doc: Any, tok: Any) -> Any | None:
    """The noun a part is attached to: "X with a P", "X has a P", "X whose P ...", "X with P1 and P2"."""
    t = tok
    while t.dep_ == "conj" and t.head.i < t.i:
        t = t.head
    if any(c.lower_ == "whose" for c in t.children):
        verb = t.head
        return verb.head if verb.dep_ == "relcl" else None
    if t.dep_ in ("pobj", "dobj") and t.head.lower_ in _ATTACH:
        prep = t.head
        owner = prep if prep.pos_ in ("VERB", "AUX") else prep.head
        if owner.pos_ in ("VERB", "AUX"):  # "the bed has brass legs", "the bed sits ... with a rattan headboard"
            subj = [c for c in owner.children if c.dep_ in ("nsubj", "nsubjpass")]
            if subj:
                return subj[0]
            return owner.head if owner.dep_ in ("relcl", "acl") else None
        return owner
    if t.dep_ in ("nsubj", "nsubjpass") and t.head.lemma_ in ("have",):
        return None
    return None


def _placed(tok: Any) -> bool:
    """The noun has a place of its own ("a cushion *on it*")."""
    return any(c.dep_ == "prep" and c.lower_ in ("on", "in", "inside", "atop", "under") for c in tok.children)


def _part_text(doc: Any, tok: Any, kb: KnowledgeBase) -> str:
    """The part with its modifiers ("tall tufted headboard"), and for "whose P is upholstered in green velvet"
    the attribute words after it."""
    words = [
        t.lower_
        for t in doc[tok.left_edge.i : tok.i + 1]
        if t.dep_ not in ("det", "poss", "nummod", "cc") and t.lower_ not in ("whose", "a", "an", "the", "its", "their")
    ]
    if any(c.lower_ == "whose" for c in tok.children):
        after = [t.lower_ for t in tok.head.subtree if t.i > tok.i and t.lower_ in kb.attribute_words]
        words += after
    return " ".join(words)


def read_parts(kb: KnowledgeBase, doc: Any, mentions: list[Mention]) -> set[int]:
    """Give each part the text names to its host mention (``Mention.parts``); the part tokens, which name no
    object."""
    at = {i: m for m in mentions for i in range(m.start, m.end)}
    taken: set[int] = set()
    for tok in doc:
        if not _is_part_word(kb, tok):
            continue
        here = at.get(tok.i)
        if here is not None and here.head != tok.i:
            continue  # a modifier of a longer name ("drawer unit")
        owner = _owner_token(doc, tok)
        host = at.get(owner.i) if owner is not None else None
        if host is None and owner is not None and tok.head.lower_ in _ATTACH and tok.head.i > 0:
            # the parse gave the phrase to the room ("a bedroom with a bed with a linen headboard"): the object
            # named right before it owns it
            host = at.get(tok.head.i - 1)
        if host is None or host is here or not host.known and not host.label:
            continue
        if here is not None and here.known and (_placed(tok) or not kb.has_role(host.name, "seat")):
            continue  # "a bench with a cushion on it": a cushion of its own
        if any(c.dep_ == "nummod" for c in tok.children):
            continue  # "five shelves": the host's five-shelf attribute
        host.parts.append(_part_text(doc, tok, kb))
        taken.update(range(tok.left_edge.i, tok.i + 1) if here is None else range(here.start, here.end))
    return taken

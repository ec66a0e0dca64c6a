"""Object mentions: the noun phrases of a parsed text that name things to place.

A mention is found in two ways:

* **known**: the longest run of words ending in a noun that the knowledge base names (a name,
  synonym or plural: "coffee tables", "chest of drawers"). A known noun used as the modifier of a
  later noun ("*picture* books", "*bookshelf* speakers") is not an object: the head noun decides.
* **unknown**: a head noun the knowledge base does not know ("a sewing machine", "a harp"). It
  keeps the text's words as its name, with its compound modifiers. Nouns that are never objects
  (the room's structure, people, quantities, abstractions such as "a cohesive design") and words
  that are not nouns ("a playful ...") are skipped.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from ...knowledge import KnowledgeBase
from ...knowledge.words import normalize, singular

_STRUCTURE = frozenset(
    {
        "wall",
        "corner",
        "window",
        "door",
        "ceiling",
        "floor",
        "room",
        "side",
        "middle",
        "center",
        "centre",
        "front",
        "back",
        "top",
        "end",
        "area",
        "space",
        "zone",
    }
)

UNITS = frozenset(
    {
        "m",
        "cm",
        "mm",
        "meter",
        "meters",
        "metre",
        "metres",
        "centimeter",
        "centimeters",
        "centimetre",
        "centimetres",
        "foot",
        "feet",
        "ft",
        "inch",
        "inches",
        "sqm",
        "m2",
        "x",
        "by",
        "square",
        "degree",
        "degrees",
        "percent",
        "%",
        "kg",
        "hour",
        "hours",
        "minute",
        "minutes",
    }
)


@dataclass
class Mention:
    """One noun phrase that names an object (or a group noun such as "each seat")."""

    start: int
    """First token of the name (token index into the document)."""
    end: int
    """One past its last token; ``end - 1`` is the head noun."""
    name: str
    """Canonical category, or the text's own noun (snake case) for an unknown one."""
    known: bool
    words: list[str]
    sentence: int
    group: str = ""
    """A group noun governing an "each" list ("seat", "setting"); ``name`` is then empty of meaning."""
    amount: int = 1
    requested: int = 1
    explicit: bool = False
    """The text gave a number or a collective ("two", "a pair of")."""
    exact: bool = True
    """The count is exact (not "at least", "several", "lots of", a bare plural)."""
    plural: bool = False
    definite: bool = False
    indefinite: bool = False
    each: bool = False
    negated: bool = False
    multiplier: int = 1
    attrs: list[str] = field(default_factory=list)
    desc: str = ""
    dims: tuple[float, float, float] | None = None
    measured: dict[int, float] = field(default_factory=dict)
    """Sizes the text states, metres by axis (0 width, 1 height, 2 depth): "a desk 1.8 m wide"."""
    kind: str = "floor"
    arrangement: dict[str, Any] | None = None
    """How the text arranges the copies ("in 8 rows"): ``{"kind", "rows", "cols"}``."""
    motif_hint: str = ""
    """A collective's arrangement ("a stack of", "a row of")."""
    gov: int | None = None
    """Index of the mention this one belongs to ("a desk with a lamp": the lamp's governor is the desk)."""
    obj: int | None = None
    """Requirement id once built."""

    head_at: int | None = None
    """The head noun's token when it is not the last one ("*chest* of drawers")."""
    label: str = ""
    """The text's whole phrase as the object's own name when the knowledge base knows only its head ("a
    *puzzle table*": a ``table`` named ``puzzle_table``); ``name`` stays the known type that shapes it."""
    parts: list[str] = field(default_factory=list)
    """Parts of this object the text describes ("a padded backboard"): attributes, never objects."""
    container: str = ""
    """The container noun this mention was read from ("a DJ *setup*"), when it stands for what it holds."""
    contents: list[tuple[int, str]] = field(default_factory=list)
    """What comes with it as the container's contents: ``(count per instance, object type)``."""
    container_count: int = 1
    """Instances of the mention's own type one container stands for ("a plant collection": 3 plants)."""
    unread: str = ""
    """What the planner could not read of this mention, for the report."""

    @property
    def head(self) -> int:
        return self.head_at if self.head_at is not None else self.end - 1


def _alias_candidates(kb: KnowledgeBase, toks: list[Any], i: int, n: int) -> str | None:
    words = [t.lower_ for t in toks[i : i + n]]
    if any(not re.fullmatch(r"[a-z0-9][a-z0-9'-]*", w) for w in words):
        return None
    name = kb.lookup(" ".join(words))
    if name is None:
        lemma = toks[i + n - 1].lemma_.lower()
        if lemma != words[-1]:
            name = kb.lookup(" ".join([*words[:-1], lemma]))
    return name


def _is_modifier(tok: Any) -> bool:
    """A noun that modifies a later noun ("picture" in "picture books")."""
    if tok.dep_ in ("compound", "amod", "nmod") and tok.head.i > tok.i and tok.head.pos_ in ("NOUN", "PROPN"):
        return True
    nxt = tok.nbor(1) if tok.i + 1 < len(tok.doc) else None
    return bool(
        nxt is not None
        and not tok.whitespace_ == ""
        and nxt.pos_ == "NOUN"
        and nxt.dep_ != "compound"
        and tok.dep_ == "compound"
    )


def _nounlike(tok: Any) -> bool:
    if tok.pos_ in ("NOUN", "PROPN"):
        return True
    # taggers miss nouns after a determiner or number ("a sink", "two lamps")
    left = [c for c in tok.lefts if c.dep_ in ("det", "nummod", "amod", "poss")]
    return tok.pos_ in ("VERB", "ADJ", "ADV", "X", "NUM") and bool(left) and tok.dep_ not in ("amod", "advmod")


def find_known(kb: KnowledgeBase, doc: Any, sent_of: list[int]) -> list[Mention]:
    """Known mentions, longest phrase first, left to right."""
    toks = list(doc)
    taken = [False] * len(toks)
    found: list[Mention] = []
    maxn = min(kb.max_alias_words, 5)
    for i in range(len(toks)):
        if taken[i] or toks[i].is_punct:
            continue
        for n in range(min(maxn, len(toks) - i), 0, -1):
            if (
                any(taken[i : i + n])
                or any(t.is_punct for t in toks[i : i + n])
                or any(sent_of[k] != sent_of[i] for k in range(i, i + n))
            ):
                continue
            name = _alias_candidates(kb, toks, i, n)
            if name is None and n == 1 and toks[i].pos_ == "NOUN" and toks[i].lower_ not in kb.non_objects:
                name, _ = kb.compound_lookup(toks[i].lower_)  # "cookbooks": books
            if name is None:
                continue
            last = toks[i + n - 1]
            if n == 1 and not _nounlike(last):
                continue
            if (
                _is_modifier(last)
                and i + n < len(toks)
                and toks[i + n].pos_ in ("NOUN", "PROPN")
                and toks[i + n].lower_ not in kb.non_objects
            ):
                continue  # "picture books": the head noun decides
            words = [t.lower_ for t in toks[i : i + n]]
            m = Mention(i, i + n, name, True, words, sent_of[i])
            run = _name_modifiers(kb, toks, i, i + n, taken, sent_of)
            if run:
                # "a puzzle table": a table that keeps its whole name
                head_words = [*words[:-1], singular(words[-1])]
                m.start = run[0]
                m.words = [toks[k].lower_ for k in run] + words
                m.label = "_".join(re.sub(r"[^a-z0-9]", "", w) for w in [*(toks[k].lower_ for k in run), *head_words])
            if "of" in words[1:-1]:
                m.head_at = i + words.index("of") - 1
                last = toks[m.head_at]
            m.plural = last.tag_ in ("NNS", "NNPS") or (
                singular(last.lower_) != last.lower_ and last.lower_ not in ("glass", "canvas", "series")
            )
            found.append(m)
            for k in range(m.start, i + n):
                taken[k] = True
            break
    return found


def _name_modifier_blocked(kb: KnowledgeBase, tok: Any) -> bool:
    """A modifier that stays an attribute rather than part of the name: an attribute word, a room or structure
    word, people, a number or unit ("a *kitchen* table", "a *corner* sofa", "a *guest* chair")."""
    w = tok.lower_
    lex = kb.lexicon
    return (
        w in kb.attribute_words
        or w in kb.non_objects
        or w in kb.room_aliases
        or singular(w) in _STRUCTURE
        or w in UNITS
        or w in lex.people_nouns
        or singular(w) in lex.people_nouns
        or w in lex.number_words
        or w in lex.collectives
        or w in lex.group_nouns
        or tok.like_num
        or not re.fullmatch(r"[a-z][a-z0-9']*", w)
        or len(w) < 2
    )


def _name_modifiers(
    kb: KnowledgeBase, toks: list[Any], start: int, end: int, taken: list[bool], sent_of: list[int]
) -> list[int]:
    """Tokens right before a known phrase that modify it as a compound ("*puzzle* table", "*racing car* bed"):
    nouns, names and gerunds the knowledge base does not fold into the phrase; attribute words end the run."""
    run: list[int] = []
    k = start - 1
    inside = set(range(start, end))
    while k >= 0 and not taken[k] and sent_of[k] == sent_of[start]:
        t = toks[k]
        compound = t.dep_ in ("compound", "nmod") or (t.dep_ == "amod" and t.tag_ == "VBG")
        if not compound or t.head.i not in inside or t.pos_ not in ("NOUN", "PROPN", "VERB") or t.whitespace_ == "":
            break
        if t.pos_ == "VERB" and not t.lower_.endswith("ing"):
            break
        if _name_modifier_blocked(kb, t):
            break
        run.insert(0, k)
        inside.add(k)
        k -= 1
    return run


def _abstract(kb: KnowledgeBase, word: str) -> bool:
    """A noun with an abstract ending ("functionality"; the lexicon's ``abstract_suffixes``) that is neither one
    of the lexicon's ``concrete_words`` nor a name the knowledge base knows."""
    lex = kb.lexicon
    return (
        len(word) > 5
        and word.endswith(tuple(lex.abstract_suffixes))
        and word not in lex.concrete_words
        and kb.lookup(word) is None
    )


def find_unknown(
    kb: KnowledgeBase, doc: Any, sent_of: list[int], known: list[Mention], room_tokens: set[int]
) -> list[Mention]:
    """Head nouns no one knows that still name physical objects."""
    covered = set(room_tokens)
    for m in known:
        covered.update(range(m.start, m.end))
    lex = kb.lexicon
    skip = (
        kb.non_objects
        | set(lex.feature_nouns)
        | set(lex.people_nouns)
        | set(lex.collectives)
        | set(lex.group_nouns)
        | set(kb.attribute_words)
        | UNITS
    )
    room_words = {w for alias in kb.room_aliases for w in alias.split()}
    out: list[Mention] = []
    for tok in doc:
        if tok.i in covered or tok.pos_ not in ("NOUN", "PROPN") or tok.is_stop and tok.lower_ not in ("front",):
            continue
        if tok.dep_ in ("compound",) and tok.head.i > tok.i and tok.head.pos_ in ("NOUN", "PROPN"):
            continue  # a modifier: its head decides
        word = tok.lower_
        lemma = tok.lemma_.lower()
        if not re.fullmatch(r"[a-z][a-z'-]*[a-z]", word) or len(word) < 3:
            continue
        if singular(word) in lex.room_head_nouns and not any(c.dep_ == "nummod" for c in tok.lefts):
            continue  # "a jewellery shop": the room
        if "-" in word and word.rsplit("-", 1)[-1] in ("in", "up", "out", "on", "off", "over", "down"):
            continue  # "lived-in", "built-in": a description, not a thing
        compound = [
            c
            for c in tok.lefts
            if c.dep_ == "compound" and c.pos_ == "NOUN" and c.i not in covered and c.lower_ not in skip
        ]
        structural = (
            word in room_words
            or lemma in room_words
            or singular(word)
            in set(lex.feature_nouns) | set(lex.people_nouns) | UNITS | set(lex.collectives) | set(lex.group_nouns)
        )
        if (word in skip or lemma in skip or singular(word) in skip) and (
            structural or not compound or singular(word) in _STRUCTURE
        ):
            continue
        if (
            _abstract(kb, lemma)
            or _abstract(kb, word)
            or word.endswith(("ing", "ed", "ly"))
            and tok.tag_ not in ("NNS",)
        ):
            continue
        if (
            tok.dep_ == "pobj"
            and tok.head.lower_ in ("for", "of")
            and not any(c.dep_ in ("det", "nummod") for c in tok.lefts)
            and tok.head.head.pos_ != "NOUN"
        ):
            continue  # "for relaxation", "made of ..."
        if tok.pos_ == "PROPN" and not any(c.dep_ in ("det", "nummod") for c in tok.lefts):
            continue  # a name ("IKEA"), not a thing
        if (
            tok.dep_ in ("npadvmod", "nsubj")
            and tok.head.pos_ in ("VERB", "AUX")
            and not any(c.dep_ in ("det", "nummod") for c in tok.lefts)
        ):
            continue
        # the name: compound modifiers directly before the head, then the head's singular
        start = tok.i
        while (
            start - 1 >= 0
            and (doc[start - 1].dep_ == "compound" or doc[start - 1].dep_ == "amod" and doc[start - 1].tag_ == "VBG")
            and doc[start - 1].head.i == tok.i
            and doc[start - 1].i not in covered
            and doc[start - 1].lower_ not in kb.attribute_words
        ):
            start -= 1
        words = [t.lower_ for t in doc[start : tok.i + 1]]
        name = "_".join([*words[:-1], lemma if lemma.isalpha() else singular(word)])
        name = re.sub(r"[^a-z0-9_]", "", name.replace("-", "_"))
        if not name:
            continue
        m = Mention(start, tok.i + 1, name, False, words, sent_of[tok.i])
        m.plural = tok.tag_ in ("NNS", "NNPS")
        out.append(m)
        covered.update(range(start, tok.i + 1))
    return out


def find_group_nouns(kb: KnowledgeBase, doc: Any, sent_of: list[int], taken: set[int]) -> list[Mention]:
    """Group nouns that govern an "each ..." list without being objects ("each seat", "place settings")."""
    out = []
    groups = kb.lexicon.group_nouns
    toks = list(doc)
    for i, tok in enumerate(toks):
        if i in taken:
            continue
        two = normalize(f"{tok.lower_} {singular(toks[i + 1].lower_)}") if i + 1 < len(toks) else ""
        if two in groups:
            out.append(Mention(i, i + 2, "", False, [tok.lower_, toks[i + 1].lower_], sent_of[i], group=groups[two]))
            taken.update((i, i + 1))
            continue
        one = singular(tok.lower_)
        if (
            one in groups
            and tok.pos_ == "NOUN"
            and (one == "setting" or (i > 0 and toks[i - 1].lower_ in ("each", "every", "per")))
        ):
            out.append(Mention(i, i + 1, "", False, [tok.lower_], sent_of[i], group=groups[one]))
            taken.add(i)
    return out

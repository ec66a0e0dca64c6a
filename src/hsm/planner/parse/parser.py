"""Text -> :class:`~hsm.planner.schema.RequirementPlan` with spaCy: a pipeline of small passes.

Each pass reads and writes one :class:`Parse` (the spaCy ``Doc`` plus the mentions and
relations found so far), in this order:

1. :func:`find_mentions` — known and unknown object nouns, group nouns ("each seat");
2. :func:`read_quantities` — numerals, determiners, collectives ("a pair of"), negation,
   "each", "on each side", "N per table", "filled with";
3. :func:`read_attributes` — adjectives, compound modifiers, "in grey linen", "with four shelves",
   measurements;
4. :func:`read_relations` — prepositional attachment along the dependency tree ("in front of",
   "to the left of", "against the wall"), participles ("surrounded by", "holding"), verbs
   ("faces", "line the walls"), inverted sentences ("Across from the bed is a dresser"),
   pronouns ("above it", "between them", "each other") and companion lists ("a desk with a lamp");
5. :func:`choose_variants` — a lamp on the floor is a floor lamp, a shelf on the wall a wall shelf;
6. :func:`build_plan` — coreference ("the bed" is the bed named before), counts times
   multipliers, hosts of small objects, and the definitional relations of each level.

Relation phrases come from :mod:`hsm.relations` (the one vocabulary); object and room names,
number words and attribute words from :mod:`hsm.knowledge`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

from ... import relations as R
from ...knowledge import KnowledgeBase
from ...knowledge.words import singular
from ...relations import Rel
from ..schema import MAX_AMOUNT, ArrangementSpec, ObjectRequirement, Relation, RequirementPlan
from .containers import resolve_containers
from .mentions import Mention, find_group_nouns, find_known, find_unknown
from .parts import read_parts
from .vocabulary import KEEP_IN_PATH, ROOM_NOUNS, STRUCTURE_NOUNS

PRONOUNS = frozenset({"it", "them", "they", "both", "which", "that", "one", "each", "these", "those", "either"})
DEFINITE = frozenset({"the", "this", "that", "these", "those", "its", "their", "his", "her", "my", "our", "your"})
NEGATING = frozenset({"no", "without", "not", "never", "nor", "except", "excluding", "minus"})
_PLACEMENT_VERBS = frozenset(
    {
        "be",
        "sit",
        "stand",
        "rest",
        "lie",
        "place",
        "put",
        "set",
        "position",
        "locate",
        "tuck",
        "arrange",
        "mount",
        "hang",
        "install",
        "keep",
        "store",
        "display",
        "line",
        "push",
        "center",
        "centre",
        "nestle",
        "lean",
        "perch",
        "situate",
        "find",
        "have",
        "add",
        "include",
        "feature",
        "flank",
        Rel.SURROUND,
        "accompany",
        "pair",
        "equip",
        "float",
        "run",
        "stretch",
        "go",
        "stack",
        "pile",
        "group",
        "cluster",
        "scatter",
        "spread",
        "border",
        "fill",
    }
)
_HOLDING_VERBS = {
    "hold": Rel.ON_TOP,
    "carry": Rel.ON_TOP,
    "support": Rel.ON_TOP,
    "display": Rel.ON_TOP,
    "contain": Rel.ON_TOP,
}
_WITH_VERBS = frozenset(
    {
        "have",
        "feature",
        "include",
        "offer",
        "boast",
        "come",
        "equip",
        "furnish",
        "contain",
        "hold",
        "carry",
        "display",
        "support",
        "fill",
        "stock",
        "decorate",
        "top",
        "line",
        "load",
        "cover",
        "dress",
    }
)
_FILL_WORDS = frozenset({"fill", "full", "line", "stock", "cover", "pack", "load", "cram", "stuff"})


_BESIDE = frozenset(
    {Rel.SIDE_OF, Rel.NEXT_TO, Rel.BEHIND, Rel.IN_FRONT_OF, Rel.LEFT_OF, Rel.RIGHT_OF, Rel.ON_EACH_SIDE, Rel.NEAR}
)
"""Relations that put an object beside another on the same level (not on it)."""


@dataclass
class Link:
    subject: int
    relation: str
    target: int | None = None
    extra: int | None = None


@dataclass
class Parse:
    text: str
    doc: Any
    kb: KnowledgeBase
    mentions: list[Mention] = field(default_factory=list)
    rels: list[Link] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    room_tokens: set[int] = field(default_factory=set)
    part_tokens: set[int] = field(default_factory=set)
    """Tokens of parts of furniture ("padded backboard"): attributes of their host."""
    sent_of: list[int] = field(default_factory=list)
    at: dict[int, int] = field(default_factory=dict)
    """Token index -> mention index, for every token inside a mention's name."""
    distributive: dict[int, int] = field(default_factory=dict)
    """Mention -> the mention whose every instance gets one ("each with", "on each", "per table")."""
    each_of: dict[int, int] = field(default_factory=dict)
    """Token index of a pronoun "each" ("each holding a lamp", "a lamp on each") -> the mention it ranges over."""

    def mention_at(self, tok: Any) -> int | None:
        return self.at.get(tok.i)

    def add(self, subject: int | None, relation: str, target: int | None = None, extra: int | None = None) -> None:
        if subject is None or (target is not None and target == subject and relation != Rel.FACE_TO):
            return
        r = Link(subject, relation, target, extra)
        if r not in self.rels:
            self.rels.append(r)


# --- 1. mentions --------------------------------------------------------------------------------


def find_mentions(p: Parse) -> None:
    doc = p.doc
    p.sent_of = [0] * len(doc)
    for k, s in enumerate(doc.sents):
        for t in s:
            p.sent_of[t.i] = k
    known = find_known(p.kb, doc, p.sent_of)
    known = [
        m
        for m in known
        if not set(range(m.start, m.end)) & p.room_tokens and not _feature(p, m, known) and not _possessor(p, m)
    ]
    unknown = [m for m in find_unknown(p.kb, doc, p.sent_of, known, p.room_tokens) if not _possessor(p, m)]
    # parts of furniture ("a bed with a padded backboard") are the host's attributes, never objects
    part_tokens = read_parts(p.kb, doc, [*known, *unknown])
    known = [m for m in known if m.head not in part_tokens]
    unknown = [m for m in unknown if m.head not in part_tokens]
    p.part_tokens = part_tokens
    # container nouns ("a DJ setup", "a plant collection") stand for what they hold
    # the first room name is the room; a later one that is a container ("a kindergarten with a reading corner")
    # may stand for what it holds
    first_room: set[int] = set()
    for i in sorted(p.room_tokens):
        if first_room and i != max(first_room) + 1:
            break
        first_room.add(i)
    found, unread = resolve_containers(p.kb, doc, [*known, *unknown], p.sent_of, part_tokens | first_room)
    p.notes.extend(unread)
    for m in found:
        if m.container:
            p.room_tokens -= set(range(m.start, m.end))
    taken = set(p.room_tokens) | part_tokens
    for m in found:
        taken.update(range(m.start, m.end))
    groups = find_group_nouns(p.kb, doc, p.sent_of, taken)
    p.mentions = sorted([*found, *groups], key=lambda m: m.start)
    for k, m in enumerate(p.mentions):
        for t in range(m.start, m.end):
            p.at[t] = k
        if m.known:
            o = p.kb.object(m.name)
            m.kind = o.kind
            m.dims = o.size.typical


def _possessor(p: Parse, m: Mention) -> bool:
    """The owner named in a possessive ("a librarian's desk", "the children's table"): says whose the object
    is, it is no object of its own."""
    head = p.doc[m.head]
    return head.dep_ == "poss" and head.head.i > head.i and head.head.pos_ in ("NOUN", "PROPN")


def _feature(p: Parse, m: Mention, known: list[Mention]) -> bool:
    """A part named as a feature of the object before it ("a bookshelf with four *shelves*")."""
    head = p.doc[m.head]
    if singular(head.lower_) not in p.kb.lexicon.feature_nouns:
        return False
    prep = head.head if head.dep_ in ("pobj", "dobj") else None
    if prep is None or prep.lower_ not in ("with", "of", "has", "have", "having", "featuring"):
        return False
    owner = prep.head
    if (
        owner.i < head.i
        and owner.pos_ in ("NOUN", "PROPN")
        and owner.i not in p.room_tokens
        and (p.kb.lookup(owner.lower_) is not None or p.kb.compound_lookup(owner.lower_)[0] is not None)
    ):
        return True
    # the parse attached the phrase to the room: the object named right before it owns it
    before = [x for x in known if x.end <= prep.i and x.sentence == m.sentence]
    return bool(before) and before[-1].end == prep.i


def room_spans(kb: KnowledgeBase, doc: Any) -> set[int]:
    """Tokens that spell a room type ("living room", "classroom"): never objects."""
    spans: list[tuple[range, bool]] = []
    toks = [t.lower_ for t in doc]
    aliases = kb.room_aliases
    ambiguous = kb.ambiguous_room_aliases
    longest = max((len(a.split()) for a in aliases), default=1)
    i = 0
    while i < len(toks):
        for n in range(min(longest, len(toks) - i), 0, -1):
            phrase = " ".join(toks[i : i + n])
            if phrase not in aliases:
                phrase = " ".join([*toks[i : i + n - 1], singular(toks[i + n - 1])])
            if phrase in aliases:
                # "a kids bedroom", "the dining room table": only the room's own words
                if n == 1 and doc[i].dep_ == "compound" and doc[i].head.i > i and p_is_object_head(kb, doc[i].head):
                    break
                if n == 1 and kb.in_object_name(toks, i):  # "a bar cart", "a salad bar"
                    break
                spans.append((range(i, i + n), phrase in ambiguous))
                i += n - 1
                break
        i += 1
    # "a dining room with a buffet": a name that is also an object's is the room only when no
    # other room is named, and only where it first occurs
    if any(not amb for _, amb in spans):
        spans = [s for s in spans if not s[1]]
    else:
        spans = spans[:1]
    return {i for r, _ in spans for i in r}


def p_is_object_head(kb: KnowledgeBase, tok: Any) -> bool:
    return kb.lookup(tok.lower_) is not None


# --- 2. quantities ------------------------------------------------------------------------------


def _number(kb: KnowledgeBase, tok: Any) -> int | None:
    w = tok.lower_.replace(",", "")
    if re.fullmatch(r"\d+", w):
        return int(w)
    words = kb.lexicon.number_words
    if "-" in w:  # "twenty-four"
        tens, _, unit = w.partition("-")
        t, u = words.get(tens), words.get(unit)
        if t is not None and u is not None and t % 10 == 0 and 20 <= t <= 90 and 1 <= u <= 9:
            return t + u
    return words.get(w)


def read_quantities(p: Parse) -> None:
    kb, doc = p.kb, p.doc
    lex = kb.lexicon
    for k, m in enumerate(p.mentions):
        head = doc[m.head]
        count: int | None = None
        lefts = list(doc[m.start].lefts) + [c for c in head.lefts if c.i < m.start]
        lefts = sorted({c.i: c for c in lefts}.values(), key=lambda c: c.i)
        # the words of the noun phrase before the name
        pre = [doc[i] for i in range(_phrase_start(doc, m), m.start)]
        for t in pre:
            w = t.lower_
            n = _number(kb, t)
            if w in NEGATING:
                m.negated = True
            elif w in ("each", "every"):
                m.each = True
            elif w in DEFINITE or t.dep_ == "poss":
                m.definite = True
            elif w in ("a", "an", "another", "single") and count is None:
                count, m.indefinite = 1, True
            elif w == "hundred" and count is not None and m.explicit:
                count *= 100  # "one hundred and twenty"
            elif n is not None and count is not None and m.explicit and count % 100 == 0 and n < 100:
                count += n
            elif n is not None and w not in ("a", "an", "another", "single"):
                count, m.explicit = n, True
                if w in ("several", "few", "many", "some", "multiple", "numerous"):
                    m.exact = False
        if count is None and not pre:
            # a number the parse attached elsewhere ("four/nsubj dining chairs"): the words right before
            j = m.start - 1
            while j >= 0 and j >= m.start - 4 and not doc[j].is_punct:
                n = _number(kb, doc[j])
                if n is not None and doc[j].lower_ not in ("a", "an", "another", "single"):
                    count, m.explicit = n, True
                    break
                if doc[j].pos_ not in ("ADJ", "NOUN", "ADV") or p.at.get(doc[j].i) is not None:
                    break
                j -= 1
        if any(t.lower_ == "dozen" for t in pre):
            half = any(t.lower_ == "half" for t in pre)
            mult = next((_number(kb, t) for t in pre if _number(kb, t) not in (None, 1, 12)), None)
            count, m.explicit = (6 if half else 12 * (mult or 1)), True
        # "at least three", "lots of", "plenty of"
        before = " ".join(t.lower_ for t in doc[max(0, m.start - 4) : m.start])
        if re.search(
            r"\b(?:at least|more than|over|no fewer than|a lot of|lots of|plenty of|loads of|tons of)\b", before
        ):
            m.exact = False
        # collectives: "a pair of armchairs", "a stack of five plates", "two pairs of"
        par = head.head if head.dep_ == "pobj" else None
        coll = par.head if par is not None and par.lower_ == "of" else None
        if coll is not None and singular(coll.lower_) in lex.collectives and coll.i < m.start:
            cw = singular(coll.lower_)
            inner = next((_number(kb, c) for c in head.lefts if c.dep_ == "nummod" and _number(kb, c)), None)
            outer = next(
                (_number(kb, c) for c in coll.lefts if _number(kb, c) not in (None,) and c.lower_ not in ("a", "an")),
                None,
            )
            base = inner if inner and inner > 1 else lex.collectives[cw]
            if cw in ("pair", "couple", "dozen", "trio") and outer and outer > 1:
                base = lex.collectives[cw] * outer
            elif cw in ("row", "line") and (outer and outer > 1 or coll.lower_ != cw):
                # "three rows of recliners", "rows of server racks", "two rows of five desks": a grid
                n_rows = outer if outer and outer > 1 else 2
                base = n_rows * (inner if inner and inner > 1 else lex.collectives[cw])
                m.arrangement = {"kind": "grid", "rows": n_rows, "cols": None}
                if not inner:
                    m.exact = False
            elif outer and outer > 1 and not inner:
                base = outer
            count, m.explicit = base, True
            m.motif_hint = lex.collective_motifs.get(cw, "")
            if cw in ("lot", "lots", "variety", "assortment", "selection", "collection", "bunch", "handful"):
                m.exact = False
            m.desc = " ".join(t.lower_ for t in doc[coll.i : m.end])
            for c in coll.lefts:
                if c.lower_ in NEGATING:
                    m.negated = True
        # "without a TV", "a room with no rug": the preposition or a negated verb
        if head.dep_ in ("pobj",) and head.head.lower_ in ("without", "except", "excluding"):
            m.negated = True
        if head.dep_ == "conj":
            first = head
            while first.dep_ == "conj":
                first = first.head
            if first.dep_ == "pobj" and first.head.lower_ in ("without", "except", "excluding"):
                m.negated = True
        if head.dep_ in ("dobj", "attr") and any(c.dep_ == "neg" for c in head.head.children):
            m.negated = True
        if count is None:
            if m.plural:
                filled = re.search(
                    r"\b(?:filled|full|lined|covered|stocked|packed|loaded|crammed)\s+(?:with|of)\s+"
                    r"(?:\w+\s+){0,2}$",
                    before + " ",
                )
                count = lex.filled_count if filled else (3 if m.kind == "small" else 2)
                m.exact = False
                if filled:
                    m.attrs.append("filled")
            else:
                count = 1
        m.requested = int(count)
        m.amount = max(1, min(int(count), MAX_AMOUNT))
        _each_side(p, k)
        _per(p, k)


def _phrase_start(doc: Any, m: Mention) -> int:
    """First token of the noun phrase whose name is ``m`` (determiners, numbers, adjectives)."""
    start = m.start
    lefts = [c for i in range(m.start, m.end) for c in doc[i].lefts]
    for c in sorted(lefts, key=lambda c: c.i):
        if c.i < start and c.dep_ in (
            "det",
            "nummod",
            "amod",
            "compound",
            "quantmod",
            "poss",
            "nmod",
            "advmod",
            "predet",
            "neg",
        ):
            start = min(start, c.left_edge.i)
    while start > 0 and doc[start - 1].dep_ in ("quantmod", "predet", "advmod") and doc[start - 1].head.i >= start:
        start -= 1
    return start


_SIDES = r"(?:on|at|along) (?:each|either|both) (?:(long|short|longer|shorter|narrow|wide) )?(side|sides|end|ends)\b"


def _each_side(p: Parse, k: int) -> None:
    """ "nightstands on each side of the bed": two; "three chairs on each long side": six; "two chairs on
    each long side and one on each short side": six."""
    m = p.mentions[k]
    doc = p.doc
    after = " ".join(t.lower_ for t in doc[m.end : m.end + 16])
    first = re.match(r"^(?:(?:placed|arranged|set|sitting|standing|one)\s+)?" + _SIDES, after)
    if first is None:
        return
    # a count per long or short side, or per end, is per side; "two nightstands on each side": one a side
    per_side = first.group(1) is not None or first.group(2).startswith("end")
    if not m.explicit:
        m.amount = m.requested = 2
        m.exact = True
    elif m.amount != 2 or per_side:
        m.amount = min(MAX_AMOUNT, m.amount * 2)
        m.requested = m.amount
    # "... and one on each short side": more of the same, on the other sides
    rest = after[first.end() :].lstrip(" ,")
    more = re.match(r"^(?:of (?:the|it|its) \w+ )?(?:, )?and (\w+) (?:more )?" + _SIDES, rest)
    if more is not None:
        n = _word_number(p.kb, more.group(1))
        if n is not None and (more.group(2) is not None or more.group(3).startswith("end")):
            m.amount = min(MAX_AMOUNT, m.amount + 2 * n)
            m.requested = m.amount


def _per(p: Parse, k: int) -> None:
    """ "four chairs per table", "two lamps for each desk": the count is per instance of the other object."""
    m = p.mentions[k]
    doc = p.doc
    if m.end < len(doc) and doc[m.end].lower_ == "each" and p.at.get(m.end) is None and m.amount >= 1:
        # "six tables with four chairs each": four for every table, the plural the phrase hangs on
        hosts = [
            j
            for j, o in enumerate(p.mentions[:k])
            if o.sentence == m.sentence and (o.amount >= 2 or o.group) and not o.negated
        ]
        if hosts:
            p.distributive[k] = hosts[-1]
            return
    for t in doc[m.end : min(len(doc), m.end + 3)]:
        if (
            t.lower_ == "per"
            and t.dep_ == "prep"
            or t.lower_ == "for"
            and any(c.lower_ in ("each", "every") for c in doc[t.i + 1 : t.i + 2])
        ):
            j = t.i + 1
            while j < len(doc) and doc[j].lower_ in ("each", "every", "the", "one"):
                j += 1
            other = p.at.get(j)
            if other is not None and other != k:
                p.distributive[k] = other
            return


# --- 2b. arrangements ----------------------------------------------------------------------------

_ROWS = re.compile(r"^in (\w+) (?:long |neat |straight |parallel )?rows?(?: of (\w+))?\b")
_GRID = re.compile(r"^in an? (\w+) ?(?:x|by) ?(\w+) grid\b|^in a grid of (\w+) ?(?:x|by) ?(\w+)\b")


def read_arrangements(p: Parse) -> None:
    """ "200 chairs in 10 rows", "desks in a 4 by 6 grid", "chairs in a circle", "sofas back to back"."""
    kb = p.kb
    phrases = sorted(kb.lexicon.arrangement_phrases.items(), key=lambda kv: -len(kv[0]))
    for k, m in enumerate(p.mentions):
        if m.group:
            continue
        nxt = next((x.start for x in p.mentions[k + 1 :] if x.sentence == m.sentence), len(p.doc))
        words = [t.lower_ for t in p.doc[m.end : nxt] if not t.is_punct][:10]
        # "arranged", "placed", "set out" may come first
        while words and words[0] in ("arranged", "placed", "set", "out", "laid", "standing", "which", "are"):
            words = words[1:]
        text = " ".join(words)
        rows = cols = None
        kind = None
        g = _GRID.match(text)
        if g:
            a, b = (g.group(1), g.group(2)) if g.group(1) else (g.group(3), g.group(4))
            rows, cols = _word_number(kb, a), _word_number(kb, b)
            kind = "grid"
        r = _ROWS.match(text) if kind is None else None
        if r and _word_number(kb, r.group(1)):
            kind, rows = "grid", _word_number(kb, r.group(1))
            if r.group(2) and _word_number(kb, r.group(2)):
                cols = _word_number(kb, r.group(2))
        if kind is None:
            for phrase, arr in phrases:
                if text == phrase or text.startswith(phrase + " "):
                    kind = arr
                    break
        if kind is None:
            continue
        if kind == "grid" and rows and rows > m.amount:
            rows = None
        m.arrangement = {
            "kind": kind,
            "rows": rows if rows and rows <= 50 else None,
            "cols": cols if cols and cols <= 50 else None,
        }
        if kind == "along_walls":
            p.add(k, Rel.AGAINST_WALL if m.kind != "wall" else Rel.ON_WALL)


def _word_number(kb: KnowledgeBase, w: str) -> int | None:
    if w.isdigit():
        return int(w)
    return kb.lexicon.number_words.get(w)


# --- 3. attributes --------------------------------------------------------------------------------

_NOT_ATTRIBUTES = frozenset(
    {
        "few",
        "other",
        "many",
        "several",
        "more",
        "most",
        "same",
        "each",
        "such",
        "own",
        "next",
        "last",
        "first",
        "only",
        "additional",
        "extra",
    }
)
"""Adjectives that quantify or order, never an object's attribute."""

_AXES = {"wide": 0, "long": 0, "width": 0, "length": 0, "tall": 1, "high": 1, "height": 1, "deep": 2, "depth": 2}


def read_attributes(p: Parse) -> None:
    kb, doc = p.kb, p.doc
    words = kb.attribute_words
    suffixes = tuple(kb.lexicon.compound_suffixes)
    for m in p.mentions:
        head = doc[m.head]
        start = _phrase_start(doc, m)
        mods = [doc[i] for i in range(start, m.start)] + [doc[i] for i in range(m.start, m.end - 1)]
        attrs = [*m.attrs, *m.parts]
        for t in mods:
            w = t.lower_
            if m.label and m.start <= t.i < m.end:
                continue  # in the object's own name ("a puzzle table")
            if t.pos_ == "VERB" and any(doc[x].pos_ == "DET" for x in range(t.i + 1, m.start)):
                continue  # "a sofa *facing* the TV": a verb, not the TV's attribute
            if (
                w in words
                or ("-" in w and w.rsplit("-", 1)[-1] in suffixes)
                or (
                    (t.pos_ == "ADJ" or t.pos_ == "VERB" and t.tag_ in ("VBN", "VBD", "VBG") and t.dep_ == "amod")
                    and t.dep_ in ("amod", "compound", "nmod")
                    and w.replace("-", "").isalpha()
                    and len(w) > 2
                    and w not in _NOT_ATTRIBUTES
                )
            ):
                attrs.append(w)
            elif t.i < m.start and t.pos_ in ("NOUN", "PROPN") and t.dep_ in ("compound", "nmod") and t.is_alpha:
                attrs.append(w)  # "a *back* counter", "a *slouchy* linen sofa": never dropped
        # words right before the name the parse gave elsewhere ("a *leather* reading chair"): never dropped
        j = min(start, m.start) - 1
        opened = doc[min(start, m.start)].pos_ in ("DET", "NUM", "PRON") or doc[min(start, m.start)].like_num
        while not opened and j >= 0 and j not in p.at and j not in p.room_tokens and doc[j].is_alpha:
            t = doc[j]
            if t.pos_ not in ("ADJ", "NOUN", "PROPN", "VERB") or t.pos_ == "VERB" and t.tag_ not in ("VBG", "VBN"):
                break
            if t.lower_ in _NOT_ATTRIBUTES or t.lower_ in kb.lexicon.number_words or t.lower_ in kb.non_objects:
                break
            attrs.insert(0, t.lower_)
            j -= 1
        # "a sofa in grey linen", "made of oak"
        later = next((_phrase_start(doc, x) for x in p.mentions if x.start > m.head), len(doc))
        for c in head.rights:
            if c.dep_ == "prep" and c.lower_ in ("in", "of", "from") or (c.lower_ == "made"):
                for t in c.subtree:
                    if t.i < later and t.lower_ in words and words[t.lower_] in ("material", "colour"):
                        attrs.append(t.lower_)
        # "a bookshelf with five shelves": a feature, not objects; "a desk 1.8 m wide": its size
        nxt = next((x.start for x in p.mentions if x.start >= m.end), len(doc))
        after = [t for t in doc[m.end : min(nxt + 1, m.end + 9)]]
        low = [t.lower_ for t in after]
        for j in range(len(after) - 1):
            if low[j] in ("with", "has", "having", "of", "featuring") and j + 2 < len(after) + 1:
                n = _number(kb, after[j + 1]) if j + 1 < len(after) else None
                feat = next((singular(x) for x in low[j + 2 : j + 4] if singular(x) in kb.lexicon.feature_nouns), None)
                if n and n > 1 and feat:
                    attrs.append(f"{low[j + 1]}-{feat}")
        if m.dims is not None:
            text = " ".join(low[:8])
            for val, unit, axis in re.findall(
                r"(\d+(?:\.\d+)?)\s*(cm|mm|m|meters?|metres?)\s+(wide|long|tall|high|"
                r"deep|in diameter|across)",
                text,
            ):
                v = float(val) / {"cm": 100.0, "mm": 1000.0}.get(unit, 1.0)
                if 0 < v <= 20:
                    for ax in (0, 2) if axis in ("in diameter", "across") else (_AXES[axis],):
                        m.measured[ax] = v
        m.attrs = list(dict.fromkeys(attrs))
        if not m.desc:
            m.desc = " ".join(
                doc[i].lower_ for i in range(start, m.end) if doc[i].lower_ not in ("a", "an", "the", "another")
            )


# --- 4. relations -------------------------------------------------------------------------------


def _path(p: Parse, prep: Any) -> tuple[list[str], Any | None]:
    """Words of a preposition phrase down to the noun it governs, and that noun.

    ``in front of the desk`` -> (["in", "front", "of"], desk); ``on each long side of the table`` ->
    (["on", "each", "long", "side", "of"], table); ``against the wall`` -> (["against"], wall).
    """
    words = [prep.lower_]
    cur = prep
    for _ in range(4):
        objs = [c for c in cur.children if c.dep_ in ("pobj", "dobj", "pcomp", "attr")]
        nxt_prep = [c for c in cur.children if c.dep_ == "prep"]
        if not objs:
            if nxt_prep and cur.dep_ in ("advmod", "amod", "prep", "acomp") and cur.pos_ in ("ADV", "ADJ", "ADP"):
                cur = nxt_prep[0]  # "next to", "close to", "adjacent to", "in between"
                words.append(cur.lower_)
                continue
            return words, None
        obj = objs[0]
        if obj.lower_ in STRUCTURE_NOUNS and p.at.get(obj.i) is None:
            mods = [
                c.lower_
                for c in sorted(obj.lefts, key=lambda c: c.i)
                if c.dep_ in ("det", "amod", "nummod", "poss", "compound") or c.lower_ in KEEP_IN_PATH
            ]
            words += [*mods, obj.lower_]
            of = [c for c in obj.children if c.dep_ == "prep"]
            if not of:
                return words, obj
            cur = of[0]
            words.append(cur.lower_)
            continue
        return words, obj
    return words, None


def _match(words: list[str], tail: str = "") -> R.PhraseMatch | None:
    text = R.normalize(" ".join([*words, tail]).strip())
    m = R.match_at(text)
    if m is not None and m.end == len(text):
        return m
    return None


def _room_phrase(words: list[str], noun: Any) -> str:
    if words and words[-1] == noun.lower_:
        return " ".join(words)
    dets = [c.lower_ for c in sorted(noun.lefts, key=lambda c: c.i) if c.dep_ in ("det", "amod", "nummod")]
    return " ".join([*words, *dets, noun.lower_])


def _subject_of(p: Parse, tok: Any, before: int) -> int | None:
    """The mention a preposition or participle attached to ``tok`` describes."""
    seen = 0
    cur = tok
    while cur is not None and seen < 6:
        seen += 1
        k = p.at.get(cur.i)
        if k is not None:
            return _nearest_coordinated(p, k, before)
        if cur.i in p.each_of:
            return p.each_of[cur.i]
        if cur.pos_ in ("VERB", "AUX"):
            deps = ("nsubj", "nsubjpass", "attr", "expl") + (
                ("dobj",) if cur.lemma_ in ("sit", "stand", "lie", "rest", "hang", "be", "perch") else ()
            )
            subj = [c for c in cur.children if c.dep_ in deps and p.at.get(c.i) is not None]
            subj = [c for c in subj if c.i != before]
            if subj:
                # "there is a rug": the attribute; "a chair is placed": the subject
                pref = [c for c in subj if c.dep_ in ("nsubj", "nsubjpass")] or subj
                return _nearest_coordinated(p, p.at[pref[0].i], before)
            for c in cur.children:
                if c.dep_ in ("nsubj", "nsubjpass") and c.i in p.each_of:
                    return p.each_of[c.i]
                if c.dep_ in ("nsubj", "nsubjpass") and c.lower_ in ("all", "both", "they", "each"):
                    k2 = _previous_mention(p, c.i)
                    if k2 is not None:
                        return k2
            if cur.dep_ in ("acl", "relcl", "advcl") or cur.dep_ == "ROOT":
                if cur.dep_ == "ROOT":
                    return _previous_mention(p, tok.i) if tok.i > 0 else None
                cur = cur.head
                continue
        if cur.dep_ == "ROOT" or cur.head is cur:
            break
        cur = cur.head
    return _previous_mention(p, before)


def _previous_mention(p: Parse, i: int) -> int | None:
    best = None
    for k, m in enumerate(p.mentions):
        if m.end <= i and p.sent_of[m.start] == p.sent_of[min(i, len(p.doc) - 1)]:
            best = k
    return best


def _nearest_coordinated(p: Parse, k: int, before: int) -> int:
    """``k`` or a later mention coordinated with it that stands right before the phrase at ``before``.

    Parsers attach "a fork on the left and a knife *on the right*" to the fork; the knife, named
    in between, is the one the phrase follows.
    """
    best = k
    for j in range(k + 1, len(p.mentions)):
        m = p.mentions[j]
        if m.end > before:
            break
        h = p.doc[m.head]
        chain = h
        linked = False
        for _ in range(4):
            if chain.dep_ in ("conj", "appos") and p.at.get(chain.head.i) in (k, best):
                linked = True
                break
            chain = chain.head
        if linked:
            best = j
        elif m.end == before and m.kind == p.mentions[k].kind and j == k + 1 and h.dep_ in ("conj", "appos"):
            best = j  # the phrase follows it directly: "a fork on the left and a knife on the right"
    return best


def _resolve_pronoun(p: Parse, tok: Any, subject: int | None) -> list[int]:
    """Antecedents of a pronoun target: "it" (one), "them" (two, or a plural), "each other" (itself)."""
    w = tok.lower_
    if subject is None:
        return []
    sm = p.mentions[subject]
    if w in ("which", "that") and tok.head.dep_ in ("relcl",) or tok.head.head.dep_ == "relcl":
        verb = tok.head if tok.head.pos_ in ("VERB", "AUX") else tok.head.head
        host = p.at.get(verb.head.i)
        return [host] if host is not None else []
    if w in ("each", "other") or (w == "one" and any(c.lower_ == "another" for c in tok.lefts)):
        return [subject]
    if sm.gov is not None and w in ("it", "one"):
        return [sm.gov]
    prev = [k for k in range(subject) if p.mentions[k].group == "" and not p.mentions[k].negated]
    if w in ("them", "both", "these", "those", "they"):
        if sm.gov is not None and p.mentions[sm.gov].amount >= 2:
            return [sm.gov]
        cands = [k for k in prev if p.mentions[k].kind != "small" or sm.kind == "small"]
        if not cands:
            return []
        last = cands[-1]
        if p.mentions[last].amount >= 2:
            return [last]
        return cands[-2:] if len(cands) >= 2 else [last]
    cands = [k for k in prev if p.mentions[k].kind != "small" or sm.kind == "small"]
    # in the same sentence first, else the previous sentence's main object
    same = [k for k in cands if p.mentions[k].sentence == sm.sentence]
    if same:
        return [same[-1]]
    return [cands[-1]] if cands else []


def _each_pronouns(p: Parse) -> None:
    """A bare "each" ranges over the nearest plural object before it ("two nightstands each holding a lamp",
    "a lamp on each", "on each one", "four place settings, each with a plate")."""
    for tok in p.doc:
        if tok.lower_ not in ("each", "every") or p.at.get(tok.i) is not None:
            continue
        if tok.dep_ == "det" and p.at.get(tok.head.i) is not None and tok.head.lower_ not in ("one",):
            continue  # "each desk": a mention of its own
        if tok.i + 1 < len(p.doc) and p.doc[tok.i + 1].lower_ == "other":
            continue
        cands = [
            k
            for k, m in enumerate(p.mentions)
            if m.end <= tok.i and not m.negated and (m.amount >= 2 or m.group) and m.sentence == p.sent_of[tok.i]
        ]
        if cands:
            p.each_of[tok.i] = cands[-1]
            if tok.dep_ == "det" and tok.head.lower_ == "one":
                p.each_of[tok.head.i] = cands[-1]


def read_relations(p: Parse) -> None:
    doc = p.doc
    _each_pronouns(p)
    for tok in doc:
        if tok.dep_ in ("prep", "agent") or (
            tok.dep_ in ("advmod", "amod", "acomp") and tok.lower_ in ("next", "close", "adjacent", "right")
        ):
            if tok.dep_ in ("advmod", "amod", "acomp") and not any(c.dep_ == "prep" for c in tok.children):
                continue
            if (
                tok.dep_ == "prep"
                and tok.head.dep_ in ("advmod", "amod", "acomp")
                and tok.head.lower_ in ("next", "close", "adjacent", "right")
            ):
                continue  # read from the adverb
            _prep_relation(p, tok)
        elif tok.pos_ in ("VERB", "AUX") and tok.lemma_ in ("have", "feature", "include", "boast", "offer"):
            _companion_verb(p, tok)
        elif tok.pos_ == "VERB" and tok.lemma_ in (
            "face",
            "overlook",
            "line",
            "flank",
            Rel.SURROUND,
            "hold",
            "fill",
            "occupy",
            "take",
            "encircle",
            "ring",
            "border",
            "frame",
            "top",
            "carry",
            "support",
            "display",
        ):
            _verb_relation(p, tok)
    _bare_relations(p)
    _room_phrases_in_text(p)
    _side_by_side(p)
    _share_support(p)


def _room_phrases_in_text(p: Parse) -> None:
    """Room phrases right after a mention that the dependency parse did not attach to it
    ("a shelf on the wall holding books" parsed with "books" as the object of "on")."""
    doc = p.doc
    for k, m in enumerate(p.mentions):
        if m.group or any(r.subject == k and r.target is None for r in p.rels):
            continue
        nxt = next((x.start for x in p.mentions[k + 1 :] if x.sentence == m.sentence), None)
        end = nxt if nxt is not None else len(doc)
        words = []
        for t in doc[m.end : end]:
            if t.is_punct:
                break
            words.append(t.lower_)
        seg = R.normalize(" ".join(words))
        bm = R.match_at(seg)
        if (
            bm is not None
            and bm.bare
            and not R.info(bm.rel).is_room
            and (bm.end == len(seg) or seg[bm.end :].startswith((" and", " with", " on ", " next", " facing")))
        ):
            if not any(r.subject == k and r.target is not None for r in p.rels):
                ant = _bare_antecedent(p, k)
                if ant is not None and ant != k:
                    p.add(k, bm.rel.value, ant)
        if any(r.subject == k and r.target is None for r in p.rels):
            continue
        for pm in R.find_phrases(seg):
            if pm.start == 0 and R.info(pm.rel).is_room and not pm.bare:
                rel = pm.rel.value
                if rel == Rel.AGAINST_WALL and m.kind == "wall":
                    rel = Rel.ON_WALL
                if rel == Rel.MIDDLE_OF_ROOM and (
                    m.kind == "small" or any(r.subject == k and r.relation == Rel.BETWEEN for r in p.rels)
                ):
                    continue
                p.add(k, rel)


def _prep_relation(p: Parse, prep: Any) -> None:
    words, obj = _path(p, prep)
    if obj is None:
        return
    gov = prep.head
    if p.at.get(obj.i) is None and singular(obj.lower_) in p.kb.lexicon.collectives:
        # "with a stack of diapers": the phrase governs the collective's contents
        inner = next(
            (
                g
                for c in obj.children
                if c.dep_ == "prep" and c.lower_ == "of"
                for g in c.children
                if g.dep_ == "pobj" and p.at.get(g.i) is not None
            ),
            None,
        )
        if inner is not None:
            obj = inner
    # participles and relative clauses: "surrounded by", "filled with", "on which sits"
    part = gov if gov.pos_ == "VERB" and gov.dep_ in ("acl", "relcl", "advcl", "ROOT", "conj") else None
    reversed_words = [gov.lower_, *words] if part is not None else None
    target_k = p.at.get(obj.i)
    subj = _subject_of(p, gov, prep.i)
    # a reversed participle: the list after it relates to the noun before
    if part is not None and reversed_words is not None and target_k is not None:
        rev = _match(reversed_words)
        if rev is not None and rev.reversed:
            host = p.at.get(part.head.i) if part.dep_ in ("acl", "relcl") else subj
            if host is None:
                host = _previous_mention(p, part.i)
            if host is not None and rev.rel.value in (Rel.ON_TOP, Rel.INSIDE_OF):
                host = _surface_host(p, host)
            for k in _list_from(p, target_k, same_kind=True):
                p.mentions[k].gov = host
                _reverse(p, k, rev.rel.value, host)
            return
        if (
            gov.lemma_ in _WITH_VERBS
            and prep.lower_ in ("with", "of")
            and (gov.lemma_ in _FILL_WORDS or gov.lemma_ in ("top", "decorate", "cover", "load", "dress"))
        ):
            host = p.at.get(part.head.i) if part.dep_ in ("acl", "relcl") else subj
            if host is not None:
                host = _surface_host(p, host)
                for k in _list_from(p, target_k):
                    p.mentions[k].gov = host
                    p.add(k, Rel.ON_TOP, host)
            return
    if obj.lower_ in ("which",) and subj is not None:
        verb = gov if gov.pos_ in ("VERB", "AUX") else gov.head
        host = p.at.get(verb.head.i)
        objs = [c for c in verb.children if c.dep_ in ("nsubj", "dobj", "attr") and p.at.get(c.i) is not None]
        fw = _match(words)
        if host is not None and objs and fw is not None:
            for c in objs:
                for k in _list_from(p, p.at[c.i]):
                    p.mentions[k].gov = host
                    p.add(k, fw.rel.value, host)
        return
    if subj is None:
        return
    sm = p.mentions[subj]
    # the room: walls, corners, windows, doors, the ceiling, the middle
    if target_k is None and obj.lower_ in ROOM_NOUNS:
        _room_relation(p, subj, words, obj)
        return
    if target_k is None and obj.lower_ in ("middle", "center", "centre"):
        _room_relation(p, subj, words, obj)
        return
    if target_k is None and obj.i in p.each_of:
        fw = _match(words)
        ant = p.each_of[obj.i]
        if fw is not None and ant != subj:
            p.add(subj, fw.rel.value, ant)
            p.distributive[subj] = ant
        return
    if target_k is None and obj.lower_ in PRONOUNS | {"other"}:
        fw = _match(words)
        if fw is None:
            if words[-1] == "with":
                return
            return
        ants = _resolve_pronoun(p, obj, subj)
        if not ants:
            return
        rel = fw.rel.value
        if obj.lower_ in ("each", "other") or (obj.lower_ == "one" and "another" in [c.lower_ for c in obj.lefts]):
            if rel in (Rel.FACE_TO,) and sm.amount >= 2:
                p.add(subj, Rel.FACE_TO, subj)
            return
        if obj.lower_ == "each":
            p.distributive[subj] = ants[0]
        if rel in (Rel.BETWEEN, Rel.MIDDLE_OF) and len(ants) == 2:
            p.add(subj, Rel.BETWEEN, ants[0], ants[1])
        elif rel in (Rel.BETWEEN, Rel.MIDDLE_OF) and len(ants) == 1 and p.mentions[ants[0]].amount >= 2:
            p.add(subj, Rel.BETWEEN, ants[0], ants[0])
        else:
            p.add(subj, rel, ants[0])
        return
    if target_k is None:
        return
    if words[-1] == "with" or words == ["having"]:
        # a companion list: "a desk with a lamp and a chair"
        host = subj
        if prep.head.i in p.each_of:
            host = p.each_of[prep.head.i]
            for k in _list_from(p, target_k):
                p.distributive[k] = host
        if host is None or host > target_k:
            return  # a companion comes after the object it belongs to
        items = _list_from(p, target_k)
        owner = next(
            (
                r.subject
                for r in p.rels
                if r.target == host and r.subject < host and p.mentions[r.subject].sentence == p.mentions[host].sentence
            ),
            None,
        )
        if (
            owner is not None
            and _has_surface(p, owner)
            and all(p.mentions[k].kind == "small" or not p.mentions[k].known for k in items)
        ):
            host = owner  # "a coffee table in front of the sofa with a vase on it": the vase is the table's
        for k in _list_from(p, target_k):
            if p.mentions[k].gov is None and k != host:
                p.mentions[k].gov = host
        return
    if words[-1] == "of" and len(words) == 1:
        # "a tray of candles", "a shelf of books": the contents sit on the container
        tm = p.mentions[target_k]
        if (
            tm.kind == "small"
            and sm.known
            and (p.kb.object(sm.name).has_surface or p.kb.has_role(sm.name, "container"))
        ):
            tm.gov = subj
            p.add(target_k, Rel.ON_TOP, subj)
        return
    fw = _match(words)
    if fw is None:
        return
    if fw.reversed:
        for k in _list_from(p, target_k, same_kind=True):
            p.mentions[k].gov = subj
            _reverse(p, k, fw.rel.value, subj)
        return
    rel = fw.rel.value
    if rel in (Rel.BETWEEN, Rel.MIDDLE_OF):
        second = _second_target(p, target_k)
        if second is not None:
            p.add(subj, Rel.BETWEEN, target_k, second)
            return
        if p.mentions[target_k].amount >= 2:
            p.add(subj, Rel.BETWEEN, target_k, target_k)
            return
        if rel == Rel.BETWEEN:
            return
    if any(w in ("each", "every") for w in words) or any(c.lower_ in ("each", "every") for c in obj.lefts):
        if not (sm.explicit and sm.amount > 1) and rel not in (Rel.ON_EACH_SIDE, Rel.SIDE_OF):
            p.distributive[subj] = target_k
    p.add(subj, rel, target_k)
    # coordinated subjects share a room-free object relation only when the verb is shared: skipped


def _surface_host(p: Parse, host: int) -> int:
    """``host``, or, when it has no surface, the nearest object before it in its sentence that has one
    ("a bookshelf beside the loveseat filled with books": what is filled is the bookshelf)."""
    if _has_surface(p, host) or not p.mentions[host].known:
        return host
    near = [j for j in range(host) if _has_surface(p, j) and p.mentions[j].sentence == p.mentions[host].sentence]
    return near[-1] if near else host


def _has_surface(p: Parse, k: int) -> bool:
    m = p.mentions[k]
    return m.known and not m.group and p.kb.object(m.name).has_surface


def unknown_kinds(p: Parse) -> None:
    """Where an unknown noun goes follows from what the text says of it ("on the desk": on furniture)."""
    for k, m in enumerate(p.mentions):
        if m.known or m.group:
            continue
        rels = {r.relation for r in p.rels if r.subject == k}
        if rels & {Rel.ON_TOP, Rel.INSIDE_OF} or (
            m.gov is not None
            and _has_surface(p, m.gov)
            and not rels
            & {Rel.NEXT_TO, Rel.IN_FRONT_OF, Rel.BEHIND, Rel.LEFT_OF, Rel.RIGHT_OF, Rel.ON_EACH_SIDE, Rel.SIDE_OF}
        ):
            m.kind = "small"
        elif Rel.ON_WALL in rels or Rel.ABOVE in rels and not rels & {Rel.ON_TOP}:
            m.kind = "wall"
        elif Rel.HANG_FROM_CEILING in rels:
            m.kind = "ceiling"
        m.dims = UNKNOWN_DIMS[m.kind]
        if m.kind == "wall":
            p.rels = [
                Link(
                    r.subject,
                    Rel.ON_WALL if r.subject == k and r.relation == Rel.AGAINST_WALL else r.relation,
                    r.target,
                    r.extra,
                )
                for r in p.rels
            ]


UNKNOWN_DIMS = {
    "floor": (0.6, 0.8, 0.6),
    "small": (0.15, 0.15, 0.15),
    "wall": (0.6, 0.5, 0.05),
    "ceiling": (0.4, 0.3, 0.4),
}


def _second_target(p: Parse, k: int) -> int | None:
    h = p.doc[p.mentions[k].head]
    for c in h.children:
        if c.dep_ == "conj" and p.at.get(c.i) is not None:
            return p.at[c.i]
    return None


def _list_from(p: Parse, k: int, same_kind: bool = False) -> list[int]:
    """A mention and the ones coordinated with it ("a plate, a glass, a fork on the left and a knife").

    The list ends with the item after "and"/"or". With ``same_kind`` it holds objects of one kind
    only ("separated by a nightstand, a lamp and a book": the lamp and the book are not a divider).
    """
    out = [k]
    first = p.mentions[k]
    doc = p.doc
    cur = k
    small = first.kind == "small"
    for j in range(k + 1, len(p.mentions)):
        m = p.mentions[j]
        if m.sentence != first.sentence or m.group:
            break
        h = doc[m.head]
        linked = h.dep_ in ("conj", "appos") and _chain_reaches(p, h, out)
        between = _list_words(
            [t.lower_ for t in doc[p.mentions[cur].end : _phrase_start(doc, m)] if t.lower_ not in ("a", "an")]
        )
        if between is None and not linked:
            break
        if same_kind and (m.kind == "small") != small:
            break
        last = bool(between and ("and" in between or "or" in between))
        if _own_room_phrase(p, j) and not _own_room_phrase(p, k):
            # "surrounded by four chairs and a sideboard against the wall": the sideboard starts a new item
            break
        out.append(j)
        cur = j
        if last:
            break
    return out


def _own_room_phrase(p: Parse, k: int) -> bool:
    """Whether a room phrase ("against the wall", "in the corner") follows mention ``k`` directly."""
    m = p.mentions[k]
    words = []
    for t in p.doc[m.end : m.end + 8]:
        if t.is_punct or p.at.get(t.i) is not None:
            break
        words.append(t.lower_)
    seg = R.normalize(" ".join(words))
    return any(pm.start == 0 and R.info(pm.rel).is_room and not pm.bare for pm in R.find_phrases(seg))


def _list_words(words: list[str]) -> list[str] | None:
    """The separators between two list items ("," "and"), allowing a bare relation phrase of the first
    item ("on the left and"); ``None`` when other words stand between them."""
    rest = [w for w in words if w != ","]
    while rest and rest[-1] in ("and", "or", "plus"):
        rest = rest[:-1]
    if rest:
        text = R.normalize(" ".join(rest))
        bm = R.match_at(text)
        if bm is None or bm.end != len(text) or not bm.bare:
            return None
    seps = [w for w in words if w in (",", "and", "or", "plus")]
    return seps if (seps or not words) else None


def _chain_reaches(p: Parse, tok: Any, targets: list[int]) -> bool:
    cur = tok
    for _ in range(6):
        if cur.dep_ not in ("conj", "appos"):
            return False
        cur = cur.head
        if p.at.get(cur.i) in targets:
            return True
    return False


def _reverse(p: Parse, k: int, rel: str, host: int | None) -> None:
    if host is None:
        return
    if rel in (Rel.BETWEEN, Rel.MIDDLE_OF):
        if p.mentions[host].amount >= 2:
            p.add(k, Rel.BETWEEN, host, host)
        return
    p.add(k, rel, host)


def _room_relation(p: Parse, subj: int, words: list[str], noun: Any) -> None:
    sm = p.mentions[subj]
    phrase = _room_phrase(words, noun)
    m = _match([phrase])
    rel = m.rel.value if m is not None else None
    if rel is None:
        base = ROOM_NOUNS.get(noun.lower_, noun.lower_)
        simple = " ".join([*words, "the", base])
        m = _match([simple])
        rel = m.rel.value if m is not None else None
        if (
            rel is None
            and base == "wall"
            and words[-1] in ("against", "along", "on", "lining", "flush", "to", "onto", "across")
        ):
            rel = Rel.AGAINST_WALL
        if rel is None and base == "window" and words[-1] in ("overlooking", "facing", "towards", "toward"):
            rel = Rel.NEXT_TO_WINDOW
    if rel is None:
        return
    if rel == Rel.MIDDLE_OF_ROOM and sm.kind == "small":
        return
    if rel == Rel.MIDDLE_OF_ROOM and sm.gov is not None and p.mentions[sm.gov].amount >= 2 and "room" not in phrase:
        p.add(subj, Rel.BETWEEN, sm.gov, sm.gov)  # "two sofas ... with a coffee table in the middle"
        return
    if rel == Rel.AGAINST_WALL and sm.kind == "wall":
        rel = Rel.ON_WALL
    subject = subj
    if sm.kind == "small" and sm.gov is not None and rel not in (Rel.ON_WALL,):
        subject = sm.gov
    p.add(subject, rel)
    # "a fridge, an oven and a dishwasher, all lined up along one wall": every one of the list
    if rel in (Rel.AGAINST_WALL, Rel.CORNER_OF_ROOM, Rel.MIDDLE_OF_ROOM, Rel.NEXT_TO_WINDOW) and subject == subj:
        for k in _list_from(p, _first_of_list(p, subj)):
            if (
                k != subj
                and p.mentions[k].kind == sm.kind
                and not any(r.subject == k and r.target is None for r in p.rels)
            ):
                if _shares_predicate(p, k, subj):
                    p.add(k, rel)


def _first_of_list(p: Parse, k: int) -> int:
    """The first item of the list a mention ends ("a fridge, an oven and a dishwasher": the fridge)."""
    h = p.doc[p.mentions[k].head]
    while h.dep_ in ("conj", "appos") and p.at.get(h.head.i) is not None:
        h = h.head
    first = p.at.get(h.i, k)
    # parsers sometimes break a list ("a treadmill and a rowing machine side by side"): walk back over
    # items separated by list words only
    while first > 0:
        prev = p.mentions[first - 1]
        cur = p.mentions[first]
        if prev.sentence != cur.sentence or prev.group:
            break
        words = [t.lower_ for t in p.doc[prev.end : _phrase_start(p.doc, cur)] if t.pos_ != "DET"]
        if not words or any(w not in (",", "and", "or") for w in words):
            break
        first -= 1
    return first


def _shares_predicate(p: Parse, k: int, subj: int) -> bool:
    """A coordinated mention shares the relation when it has no phrase of its own and the list is
    the verb's subject ("X, Y and Z line the wall", "X and Y, all against one wall")."""
    h = p.doc[p.mentions[k].head]
    own = [c for c in h.children if c.dep_ == "prep" and c.lower_ not in ("of",)]
    if own:
        return False
    first = p.doc[p.mentions[_first_of_list(p, subj)].head]
    after = " ".join(t.lower_ for t in p.doc[p.mentions[subj].end : p.mentions[subj].end + 5])
    return (
        first.dep_ in ("nsubj", "nsubjpass")
        or any(t.lower_ in ("all", "both") for t in first.head.children)
        or bool(
            re.match(
                r"^(?:,\s*)?(?:(?:all|both|are|is|placed|set|standing|lined up|arranged)\s+)*"
                r"(?:side by side|together|next to each other|in a row)\b",
                after,
            )
        )
    )


def _companion_verb(p: Parse, verb: Any) -> None:
    """ "Each seat has a plate", "the desk features a lamp": the objects belong to the subject."""
    subj = next((p.at[c.i] for c in verb.children if c.dep_ in ("nsubj", "nsubjpass") and c.i in p.at), None)
    if subj is None:
        subj = next((p.each_of[c.i] for c in verb.children if c.dep_ in ("nsubj",) and c.i in p.each_of), None)
    if subj is None:
        return
    for c in verb.children:
        k = p.at.get(c.i)
        if c.dep_ in ("dobj", "attr") and k is not None and k > subj:
            for t in _list_from(p, k):
                if p.mentions[t].gov is None:
                    p.mentions[t].gov = subj


def _verb_relation(p: Parse, verb: Any) -> None:
    """ "two sofas face each other", "bookshelves line the walls", "a bed flanked by", "holding a lamp"."""
    subj = None
    for c in verb.children:
        if c.dep_ in ("nsubj", "nsubjpass") and p.at.get(c.i) is not None:
            subj = p.at[c.i]
        elif c.dep_ in ("nsubj", "nsubjpass") and c.i in p.each_of:
            subj = p.each_of[c.i]  # "two nightstands each holding a lamp"
    if subj is None and verb.dep_ in ("acl", "relcl") and p.at.get(verb.head.i) is not None:
        subj = p.at[verb.head.i]
    if subj is None:
        subj = _subject_of(p, verb, verb.i)
    if subj is None:
        return
    lemma = verb.lemma_
    for c in verb.children:
        if c.dep_ not in ("dobj", "attr", "oprd"):
            continue
        k = p.at.get(c.i)
        if lemma == "face":
            if c.lower_ in ("other", "each") or k == subj:
                if p.mentions[subj].amount >= 2:
                    p.add(subj, Rel.FACE_TO, subj)
                continue
            if k is not None:
                subjects = _list_from(p, subj) if _clause_dep(p, subj) in ("nsubj",) else [subj]
                # "seats facing a lectern and a projection screen": both are faced (not "facing a TV stand, and
                # a coffee table between them": a new clause)
                faced = [k]
                for j in _list_from(p, k)[1:]:
                    gap = [t.lower_ for t in p.doc[p.mentions[faced[-1]].end : _phrase_start(p.doc, p.mentions[j])]]
                    if j == subj or gap not in (["and"], ["or"]):
                        break
                    faced.append(j)
                for t_ in faced:
                    for s_ in subjects:
                        p.add(s_, Rel.FACE_TO, t_)
            elif c.lower_ in ROOM_NOUNS and ROOM_NOUNS[c.lower_] == "window":
                p.add(subj, Rel.NEXT_TO_WINDOW)
            elif c.lower_ in PRONOUNS:
                ants = _resolve_pronoun(p, c, subj)
                if ants:
                    p.add(subj, Rel.FACE_TO, ants[0])
        elif lemma in ("fill", "occupy", "take") and c.lower_ in ("corner", "corners"):
            p.add(subj, Rel.CORNER_OF_ROOM)
        elif lemma == "overlook" and c.lower_ in ROOM_NOUNS and ROOM_NOUNS[c.lower_] == "window":
            p.add(subj, Rel.NEXT_TO_WINDOW)
        elif lemma in ("line", "border") and c.lower_ in ROOM_NOUNS and ROOM_NOUNS[c.lower_] == "wall":
            for s in _list_from(p, subj):
                p.add(s, Rel.AGAINST_WALL)
        elif lemma in ("flank", "frame") and k is not None:
            p.add(subj, Rel.ON_EACH_SIDE, k)
        elif lemma in (Rel.SURROUND, "encircle", "ring") and k is not None:
            p.add(subj, Rel.SURROUND, k)
        elif lemma in _HOLDING_VERBS and k is not None and p.mentions[k].kind == "small":
            host = _surface_host(p, subj)
            each = any(c.dep_ in ("nsubj", "nsubjpass") and c.i in p.each_of for c in verb.children)
            for t in _list_from(p, k, same_kind=True):
                p.mentions[t].gov = host
                p.add(t, Rel.ON_TOP, host)
                if each:
                    p.distributive[t] = host
        elif lemma == "top" and k is not None:
            p.add(subj, Rel.ON_TOP, k)


def _clause_dep(p: Parse, k: int) -> str:
    """The dependency of the list a mention belongs to (its first item's)."""
    h = p.doc[p.mentions[k].head]
    while h.dep_ in ("conj", "appos"):
        h = h.head
    return str(h.dep_)


def _share_support(p: Parse) -> None:
    """ "a toaster and a kettle on the counter": coordinated small objects share the support the last one names."""
    for k, m in enumerate(p.mentions):
        if m.group or m.kind != "small":
            continue
        sup = next(
            (
                r.target
                for r in p.rels
                if r.subject == k and r.relation in (Rel.ON_TOP, Rel.INSIDE_OF) and r.target is not None
            ),
            None,
        )
        if sup is None:
            continue
        items = _list_from(p, _first_of_list(p, k))
        if k not in items:
            continue
        for j in items:
            if (
                j != k
                and p.mentions[j].kind == "small"
                and not any(r.subject == j and r.relation in (Rel.ON_TOP, Rel.INSIDE_OF) for r in p.rels)
            ):
                p.add(j, Rel.ON_TOP, sup)


def _bare_relations(p: Parse) -> None:
    """Phrases whose reference is implied: "with a fork on the left", "nightstands on each side", "nearby"."""
    doc = p.doc
    for k, m in enumerate(p.mentions):
        if m.group:
            continue
        head = doc[m.head]
        for c in head.children:
            if c.dep_ not in ("prep", "advmod") or c.i < m.end:
                continue
            if any(m.end <= x.start < c.i for x in p.mentions if x.sentence == m.sentence):
                # "a fork on the left and a knife on the right": the phrase after the knife is the knife's
                continue
            words, obj = _path(p, c)
            if obj is not None and (p.at.get(obj.i) is not None or obj.lower_ in ROOM_NOUNS or obj.lower_ in PRONOUNS):
                continue
            text = R.normalize(" ".join(words))
            bm = R.match_at(text)
            if bm is None or bm.end != len(text) or not bm.bare:
                continue
            rel = bm.rel.value
            if R.info(rel).is_room:
                if (
                    rel == Rel.MIDDLE_OF_ROOM
                    and m.gov is not None
                    and p.mentions[m.gov].amount >= 2
                    and m.kind != "small"
                ):
                    p.add(k, Rel.BETWEEN, m.gov, m.gov)
                elif rel == Rel.MIDDLE_OF_ROOM and m.kind != "small":
                    p.add(k, rel)
                continue
            ant = _bare_antecedent(p, k)
            if ant is None:
                continue
            if rel == Rel.ON_TOP:
                p.add(k, Rel.ON_TOP, ant)
                if "each" in text:
                    p.distributive[k] = ant
            else:
                p.add(k, rel, ant)


def _bare_antecedent(p: Parse, k: int) -> int | None:
    """What an implied reference points to: the list's first item for small objects ("a plate with a
    fork on the left": the plate), else the mention this one belongs to, else the previous object."""
    m = p.mentions[k]
    if m.gov is not None:
        sibs = [j for j in range(k) if p.mentions[j].gov == m.gov and p.mentions[j].kind == "small" and j != k]
        if m.kind == "small" and sibs and p.mentions[m.gov].kind != "small":
            return sibs[0]
        return m.gov
    prev = [j for j in range(k) if not p.mentions[j].group and not p.mentions[j].negated]
    return prev[-1] if prev else None


def _side_by_side(p: Parse) -> None:
    doc = p.doc
    for k, m in enumerate(p.mentions):
        after = " ".join(t.lower_ for t in doc[m.end : m.end + 4])
        if re.match(r"^(?:\w+ )?(?:side by side|next to each other|beside each other)", after):
            for j in _list_from(p, _first_of_list(p, k)):
                if j != k and j < k:
                    p.add(j, Rel.NEXT_TO, k)


# --- 5. variants ----------------------------------------------------------------------------------


def choose_variants(p: Parse) -> None:
    kb = p.kb
    lex = kb.lexicon
    has_host = any(
        m.known and m.kind != "small" and kb.object(m.name).has_surface and not m.negated for m in p.mentions
    )
    for k, m in enumerate(p.mentions):
        if not m.known or m.group:
            continue
        if m.name in lex.host_variants and m.gov is not None:
            host = p.mentions[m.gov]
            if host.known and host.kind == "floor" and kb.object(host.name).has_surface:
                # "a vanity with two sinks": sinks that stand on the vanity
                _become(p, k, lex.host_variants[m.name])
                if not any(r.subject == k and r.relation in (Rel.ON_TOP, Rel.INSIDE_OF) for r in p.rels):
                    p.add(k, Rel.ON_TOP, m.gov)
                continue
        if m.name in lex.wall_variants and m.kind != "wall" and len(m.words) == 1:
            on_wall = any(r.subject == k and r.relation in (Rel.ON_WALL, Rel.ABOVE) for r in p.rels)
            if on_wall and kb.object(lex.wall_variants[m.name]).kind == "wall":
                _become(p, k, lex.wall_variants[m.name])
                for r in p.rels:
                    if r.subject == k and r.relation == Rel.AGAINST_WALL:
                        r.relation = Rel.ON_WALL
                continue
        if m.kind == "small" and m.name in lex.standing_variants and not set(m.words) & set(lex.on_furniture_words):
            beside = [
                r
                for r in p.rels
                if r.subject == k
                and r.target is not None
                and r.relation
                in (
                    Rel.SIDE_OF,
                    Rel.NEXT_TO,
                    Rel.BEHIND,
                    Rel.IN_FRONT_OF,
                    Rel.LEFT_OF,
                    Rel.RIGHT_OF,
                    Rel.ON_EACH_SIDE,
                    Rel.NEAR,
                )
            ]

            def floor_side(r: Link) -> bool:
                t = p.mentions[r.target] if r.target is not None else None
                if t is None or not t.known or t.kind != "floor":
                    return False  # beside a cup: on the same surface
                return not kb.object(t.name).has_surface

            on_floor_furniture = bool(beside) and all(floor_side(r) for r in beside)
            supported = any(r.subject == k and r.relation in (Rel.ON_TOP, Rel.INSIDE_OF) for r in p.rels) or (
                m.gov is not None
                and p.mentions[m.gov].known
                and kb.object(p.mentions[m.gov].name).has_surface
                and not beside
            )
            room_rel = any(r.subject == k and r.target is None for r in p.rels)
            if on_floor_furniture or (not has_host and not supported) or (room_rel and not supported):
                _become(p, k, lex.standing_variants[m.name])
                m.gov = None
                p.rels = [r for r in p.rels if not (r.subject == k and r.relation in (Rel.ON_TOP, Rel.INSIDE_OF))]


def _become(p: Parse, k: int, name: str) -> None:
    m = p.mentions[k]
    o = p.kb.object(name)
    m.name, m.kind, m.dims = name, o.kind, o.size.typical


# --- 6. the plan ---------------------------------------------------------------------------------


def _refers_to(p: Parse, k: int, objs: list[ObjectRequirement]) -> int | None:
    """An earlier object a definite mention names by its category, a broader one or its head noun."""
    m = p.mentions[k]
    head = singular(m.words[-1])
    candidates = [o for o in objs if not (o.kind == "small" and m.kind != "small")]
    # the same type first; else the latest one it names ("a coffee table ..., a dining table ..., plates on
    # the table": the dining table)
    for o in reversed(candidates):
        if o.name == m.name:
            return o.id
    for o in reversed(candidates):
        chain = set(p.kb.ancestors(o.name)) if o.name in p.kb else {o.name}
        words = o.description.split()
        if m.name in chain or (words and singular(words[-1]) == head):
            return o.id
    return None


def _size_scaled(p: Parse, m: Mention) -> tuple[float, float, float]:
    w, h, d = m.dims or (0.5, 0.5, 0.5)
    scales = p.kb.lexicon.size_scales
    if m.known:
        o = p.kb.object(m.name)
        for a in m.attrs:
            v = o.variants.get(a)
            if v is not None:
                w, h, d = (x if x is not None else y for x, y in zip(v, (w, h, d), strict=True))
    for a in m.attrs:
        if a in scales:
            sw, sh, sd = scales[a]
            w, h, d = w * sw, h * sh, d * sd
    if ("round" in m.attrs or "circular" in m.attrs or "square" in m.attrs) and m.kind != "wall":
        w = d = max(w, d)
    dims = [w, h, d]
    for ax, length in m.measured.items():
        dims[ax] = length
    w, h, d = dims
    return (round(min(w, 20.0), 3), round(min(h, 20.0), 3), round(min(d, 20.0), 3))


def _total(p: Parse, k: int, seen: frozenset[int] = frozenset()) -> int:
    """How many instances a mention stands for, multipliers included."""
    m = p.mentions[k]
    if k in seen:
        return m.amount
    seen = seen | {k}
    if m.group:
        return _group_total(p, k, seen)
    mult = 1
    d = p.distributive.get(k)
    if d is not None and d != k:
        mult = _total(p, _referent(p, d), seen)
    elif m.gov is not None and m.gov != k:
        g = p.mentions[m.gov]
        if g.group:
            mult = _total(p, m.gov, seen)
        elif g.each and not g.explicit:
            mult = _total(p, _referent(p, m.gov), seen)
        else:
            mult = _mult(p, m.gov, seen)
    return m.amount * mult


def _referent(p: Parse, k: int) -> int:
    """The earlier mention a definite or "each" mention refers to ("two desks, each desk ..."), else itself."""
    m = p.mentions[k]
    # only a plain, new mention can be referred to: not a group, a reference itself or a negation
    earlier = [(j, x) for j, x in enumerate(p.mentions[:k]) if not (x.group or x.definite or x.each or x.negated)]
    for j, x in earlier:
        if x.name == m.name or (x.known and m.known and p.kb.is_a(x.name, m.name)):
            return j
    # "six lab benches ... a microscope on each bench": the earlier mention its head word names
    head = singular(m.words[-1]) if m.words else ""
    for j, x in earlier:
        if x.words and singular(x.words[-1]) == head:
            return j
    return k


def _mult(p: Parse, k: int, seen: frozenset[int]) -> int:
    """The multiplier a mention passes on to its companions (its own distributive factor)."""
    m = p.mentions[k]
    d = p.distributive.get(k)
    if d is not None and d != k and d not in seen:
        return _total(p, d, seen | {k})
    if m.gov is not None and m.gov not in seen:
        g = p.mentions[m.gov]
        if g.group:
            return _group_total(p, m.gov, seen | {k})
        return _mult(p, m.gov, seen | {k})
    return 1


def _group_total(p: Parse, k: int, seen: frozenset[int]) -> int:
    m = p.mentions[k]
    if m.group == "seat":
        seats = [
            j
            for j, x in enumerate(p.mentions)
            if x.known and not x.definite and not x.negated and p.kb.has_role(x.name, "seat") and x.kind == "floor"
        ]
        return max(1, sum(_total(p, j, seen | {k}) for j in seats)) if seats else max(1, m.amount)
    if m.group == "setting":
        return max(1, m.amount)
    return max(1, m.amount)


def _room_prefers(kb: KnowledgeBase, room_type: str, name: str, words: list[str]) -> str:
    """The room type's more specific type for a generic one the text names by its own word ("a table" in a
    dining room is a ``dining_table``; the room type's ``prefer``), else ``name``."""
    rt = kb.rooms.get(room_type)
    specific = rt.prefer.get(name) if rt is not None else None
    # "a table", "a screen", "a lamp": the bare word, not a compound that names a type ("a computer monitor",
    # "a floor lamp")
    if specific is not None and len(words) == 1:
        return specific
    return name


HOLD_MARGIN = 1.4
"""A host's top is at least this many times as wide and deep as an object the text puts on it (a round seat
holds a square towel only when it is well wider than the towel)."""


def _hosts_hold_their_objects(kb: KnowledgeBase, objs: list[ObjectRequirement]) -> None:
    """Grow a piece of furniture, within its size prior, until what the text puts on it fits on it
    ("a small stool with a stack of folded towels")."""
    for o in objs:
        if o.kind != "small" or o.parent is None:
            continue
        host = objs[o.parent]
        name = kb.lookup(host.name)
        if name is None or host.kind != "floor":
            continue
        w, h, d = host.dimensions
        side = HOLD_MARGIN * max(o.dimensions[0], o.dimensions[2])  # the object may turn on it
        mw, _, md = kb.object(name).size.max
        nw, nd = min(max(w, side), mw), min(max(d, side), md)
        if (nw, nd) != (w, d):
            objs[o.parent] = host.model_copy(update={"dimensions": (round(nw, 3), h, round(nd, 3))})


def build_plan(p: Parse, room_type: str) -> RequirementPlan:
    objs: list[ObjectRequirement] = []
    by_name: dict[str, int] = {}
    labels: dict[int, str] = {}
    """Object id -> its own name, for objects the knowledge base knows only by their head ("puzzle_table")."""
    for k, m in enumerate(p.mentions):
        if m.group:
            continue
        if m.negated:
            p.notes.append(f"left out as the text asks: no {m.desc or m.name.replace('_', ' ')}")
            continue
        existing = by_name.get(m.label or m.name)
        if existing is not None and m.definite and m.attrs:
            same = [o.id for o in objs if o.name == objs[existing].name and set(m.attrs) <= set(o.attributes)]
            existing = same[-1] if same else existing
        after_per = m.start > 0 and p.doc[m.start - 1].lower_ in ("per", "each", "every")
        refer = (
            m.definite
            or m.each
            or after_per
            or (not m.indefinite and not m.explicit and any(r.target == k for r in p.rels))
        )
        if existing is None and refer and not m.explicit and not m.label:
            existing = _refers_to(p, k, objs)
        if existing is not None and refer and not m.explicit:
            m.obj = existing
            continue
        total = _total(p, k)
        if total > MAX_AMOUNT:
            p.notes.append(f"{m.desc or m.name}: {total} requested, capped at {MAX_AMOUNT}")
        elif m.requested > MAX_AMOUNT:
            p.notes.append(f"{m.desc or m.name}: {m.requested} requested, capped at {MAX_AMOUNT}")
        if m.container_count > 1 and not m.explicit:
            total *= m.container_count  # "a plant collection": several plants
            m.exact = False
        amount = max(1, min(MAX_AMOUNT, total))
        # what the text puts on a piece of furniture stays what it is ("a lamp on the desk" is no ceiling light)
        hosted = any(
            r.subject == k and r.relation in (Rel.ON_TOP, Rel.INSIDE_OF) and r.target is not None for r in p.rels
        )
        if m.contents and hosted and m.kind != "small":
            # "a podcast setup on a round table": the table is the text's, the setup its small things
            smalls = [(n, t) for n, t in m.contents if p.kb.object(t).kind == "small"]
            if smalls:
                _become(p, k, smalls[0][1])
                m.contents, m.label = smalls[1:], ""
                if not m.explicit:
                    amount = max(1, min(MAX_AMOUNT, amount * smalls[0][0]))
        name = m.name if hosted or m.label else _room_prefers(p.kb, room_type, m.name, m.words)
        if name != m.name:
            _become(p, k, name)
        if not m.known:
            p.notes.append(
                f"'{m.desc or name.replace('_', ' ')}' is not in the knowledge base: placed as an approximate shape"
            )
        rid = len(objs)
        if m.unread:
            p.notes.append(m.unread)
        if m.label:
            labels[rid] = m.label
            p.notes.append(
                f"approximate: '{m.label.replace('_', ' ')}' is not in the knowledge base: planned as a "
                f"{name.replace('_', ' ')} named {m.label}"
            )
        arrangement = ArrangementSpec.model_validate(m.arrangement) if m.arrangement else None
        objs.append(
            ObjectRequirement(
                id=rid,
                name=name,
                kind=m.kind,  # type: ignore[arg-type]
                amount=amount,
                dimensions=_size_scaled(p, m),
                description=m.desc,
                attributes=m.attrs,
                exact=m.exact,
                arrangement=arrangement,
            )
        )
        m.obj = rid
        by_name.setdefault(m.label or m.name, rid)
        if not m.label:
            by_name.setdefault(name, rid)
    _parents(p, objs)
    _hosts_hold_their_objects(p.kb, objs)
    rels = _relations(p, objs)
    _add_contents(p, objs, rels)
    objs = [o.model_copy(update={"name": labels[o.id]}) if o.id in labels else o for o in objs]
    if not objs:
        p.notes.append("no objects recognised in the description")
    return RequirementPlan(room_type=room_type, objects=objs, relations=rels, notes=p.notes)


def _add_contents(p: Parse, objs: list[ObjectRequirement], rels: list[Relation]) -> None:
    """The contents of each container mention ("a DJ setup": the decks, the mixer and the speakers with the DJ
    table), as many per container as the knowledge base says; small ones on the container's furniture."""
    kb = p.kb
    for m in p.mentions:
        if not m.contents or m.obj is None or m.negated:
            continue
        host = objs[m.obj]
        surface = host.kind == "floor" and host.name in kb and kb.object(host.name).has_surface
        added = []
        for n, t in m.contents:
            o = kb.object(t)
            parent = (host.id if surface else host.parent) if o.kind == "small" else None
            if any(x.name == t and (x.parent == host.id or x.parent is None and parent is None) for x in objs):
                continue  # the text names it itself ("an aquarium stand holding a fish tank")
            if any(x.parent == host.id and kb.same_kind(x.name, t) for x in objs):
                continue
            rid = len(objs)
            objs.append(
                ObjectRequirement(
                    id=rid,
                    name=t,
                    kind=o.kind,
                    amount=max(1, min(MAX_AMOUNT, n * host.amount)),
                    parent=parent,
                    dimensions=o.size.typical,
                    description=f"{t.replace('_', ' ')} of the {m.desc or m.name}",
                )
            )
            if parent is not None:
                rels.append(Relation(subject=rid, relation=Rel.ON_TOP, target=parent))
            added.append(f"{n * host.amount} {t.replace('_', ' ')}" if n * host.amount > 1 else t.replace("_", " "))
        if added:
            p.notes.append(
                f"contents: '{m.desc or m.name}' is a {host.name.replace('_', ' ')} with "
                + ", ".join(added)
                + " (the knowledge base's contents)"
            )


def _host_of(p: Parse, k: int, objs: list[ObjectRequirement], seen: frozenset[int] = frozenset()) -> int | None:
    """Mention index of the furniture a small mention stands on."""
    if k in seen:
        return None
    seen = seen | {k}
    ms = p.mentions
    kb = p.kb

    def surface(j: int) -> bool:
        x = ms[j]
        return not x.group and (
            x.kind != "small"
            and (not x.known or kb.object(x.name).has_surface)
            or (x.known and kb.object(x.name).has_surface)
        )

    for r in p.rels:
        if r.subject == k and r.relation in (Rel.ON_TOP, Rel.INSIDE_OF) and r.target is not None:
            t = ms[r.target]
            if t.kind != "small" and not t.group:
                return r.target
            if t.kind == "small":
                return r.target if surface(r.target) else _host_of(p, r.target, objs, seen)
    for r in p.rels:
        if r.subject == k and r.target is not None and r.target != k and ms[r.target].kind == "small":
            return _host_of(p, r.target, objs, seen)
    g = ms[k].gov
    while g is not None and g not in seen:
        seen = seen | {g}
        gm = ms[g]
        if gm.group:
            host = next((r.target for r in p.rels if r.subject == g and r.target is not None), None)
            if host is None and gm.group == "seat":
                seats = [j for j, x in enumerate(ms) if x.known and kb.has_role(x.name, "seat")]
                host = next(
                    (r.target for r in p.rels if r.subject in seats and r.target is not None and surface(r.target)),
                    None,
                )
            return host
        if surface(g):
            return g
        if gm.kind != "small":
            # "each seat has a plate": on the table the seat is at
            at = next(
                (
                    r.target
                    for r in p.rels
                    if r.subject == _referent(p, g) and r.target is not None and surface(r.target)
                ),
                None,
            )
            return at if at is not None else g
        g = gm.gov
    for j in range(k - 1, -1, -1):
        x = ms[j]
        if (
            not x.group
            and x.kind != "small"
            and surface(j)
            and not x.negated
            and not any(r.target == j and r.subject != k and ms[r.subject].kind != "small" for r in p.rels)
        ):
            return j
    return None


def _parents(p: Parse, objs: list[ObjectRequirement]) -> None:
    for k, m in enumerate(p.mentions):
        if m.group or m.kind != "small" or m.obj is None:
            continue
        host = _host_of(p, k, objs)
        pid = p.mentions[host].obj if host is not None else None
        if pid is None or pid == m.obj:
            pid = next(
                (o.id for o in objs if o.kind != "small" and o.name in p.kb and p.kb.object(o.name).has_surface), None
            )
        if pid is not None and pid != m.obj and objs[m.obj].parent is None:
            objs[m.obj] = objs[m.obj].model_copy(update={"parent": pid})


def _seats_at(kb: KnowledgeBase, seat: str, table: str, present: list[str]) -> bool:
    """Whether a seat listed with a table ("a dining table with six chairs and two armchairs") sits at it: its
    functional group (the most specific one whose anchor the text names, ``groups.yaml``) is one the table
    anchors, or it is anchored here only by tables too. Two armchairs with a sofa in the room are the sofa's, not
    the dining table's; four bar stools with a kitchen island stay at the island although a dining table anchors
    their group."""
    if seat not in kb or table not in kb:
        return True
    groups = kb.groups_with_member(seat)
    home = next((g for g in groups if any(kb.anchors(g, c) for c in present if c in kb)), None)
    if home is None or kb.anchors(home, table):
        return True
    return all(kb.has_role(c, "table_like") for c in present if c in kb and kb.anchors(home, c))


def _relations(p: Parse, objs: list[ObjectRequirement]) -> list[Relation]:
    kb = p.kb
    ms = p.mentions
    out: list[tuple[int, str, int | None, int | None]] = []

    def seat(o: ObjectRequirement) -> bool:
        return o.name in kb and kb.has_role(o.name, "seat")

    def table(o: ObjectRequirement) -> bool:
        return o.name in kb and kb.has_role(o.name, "table_like")

    def add(s: int | None, rel: str | None, t: int | None = None, x: int | None = None) -> None:
        if s is None or rel is None:
            return
        key = (s, rel, t, x)
        if key in out:
            return
        if t is not None and t == s and x is None and not (rel == Rel.FACE_TO and objs[s].amount >= 2):
            return
        out.append(key)

    for r in p.rels:
        s = ms[r.subject].obj
        t = ms[r.target].obj if r.target is not None else None
        x = ms[r.extra].obj if r.extra is not None else None
        if s is None or (r.target is not None and t is None):
            continue
        so = objs[s]
        rel: str | None = r.relation
        if rel == Rel.AGAINST_WALL and so.kind == "wall":
            rel = Rel.ON_WALL
        if rel == Rel.ON_WALL and so.kind == "floor":
            rel = Rel.AGAINST_WALL
        if rel in (Rel.ON_TOP, Rel.INSIDE_OF) and so.kind not in ("small", "wall") and t is not None:
            if objs[t].kind == "floor" and so.name in kb and kb.object(so.name).floor_covering:
                rel = Rel.UNDER
            else:
                continue  # "a sofa in blue velvet", "a bed in the bedroom"
        if (
            so.kind == "small"
            and rel in (Rel.LEFT_OF, Rel.RIGHT_OF, Rel.MIDDLE_OF, Rel.SIDE_OF, Rel.ON_EACH_SIDE, Rel.BETWEEN)
            and t is not None
            and objs[t].kind != "small"
        ):
            rel = Rel.ON_TOP
        if so.kind == "small" and rel == Rel.UNDER and t is not None and objs[t].kind != "small":
            continue
        if so.kind == "small" and rel in (Rel.ON_TOP, Rel.INSIDE_OF) and so.parent is not None and t != so.parent:
            continue  # one support per small object: its parent
        if so.kind != "small" and t is not None and objs[t].kind == "small":
            continue  # furniture is not placed relative to a cup
        add(s, rel, t, x)
        if rel == Rel.IN_FRONT_OF and t is not None and seat(so) and table(objs[t]):
            add(s, Rel.FACE_TO, t)
        if rel == Rel.ACROSS_FROM and t is not None and so.kind in ("floor", "wall") and objs[t].kind == "floor":
            add(s, Rel.FACE_TO, t)  # furniture across from another faces it ("a dresser opposite the bed", a TV)
    # "four chairs per table", "a desk for each pupil": the copies belong to the other object's copies
    for k, d in p.distributive.items():
        s_, t_ = ms[k].obj, ms[_referent(p, d)].obj
        if s_ is None or t_ is None or s_ == t_ or any(o[0] == s_ and o[2] == t_ for o in out):
            continue
        if objs[s_].kind == "floor" and objs[t_].kind == "floor":
            add(s_, Rel.SURROUND if seat(objs[s_]) and table(objs[t_]) else Rel.NEXT_TO, t_)
    # seating in a table's companion list: one seat faces it, several sit next to it
    for m in ms:
        if m.obj is None or m.gov is None or ms[m.gov].obj is None:
            continue
        s, t = m.obj, ms[m.gov].obj
        if (
            t is not None
            and seat(objs[s])
            and table(objs[t])
            and s != t
            and not any(o[0] == s and o[2] == t for o in out)
            and _seats_at(kb, objs[s].name, objs[t].name, [o.name for o in objs])
        ):
            add(s, Rel.FACE_TO if m.amount == 1 else Rel.NEXT_TO, t)
    for o in objs:
        if o.kind == "small" and o.parent is not None:
            add(o.id, Rel.ON_TOP, o.parent)
        elif o.kind == "wall" and not any(r[0] == o.id and r[1] == Rel.ON_TOP for r in out):
            add(o.id, Rel.ON_WALL)
        elif o.kind == "ceiling":
            add(o.id, Rel.HANG_FROM_CEILING)
    return [
        Relation(subject=s, relation=rel, target=t, extra_target=x)  # type: ignore[arg-type]
        for (s, rel, t, x) in out
    ]


# --- people and the room ----------------------------------------------------------------------------


def people_count(p: Parse) -> int | None:
    """The number of people the text says the room is for ("a classroom for 24 pupils", "seats 12")."""
    kb = p.kb
    nouns = set(kb.lexicon.people_nouns)
    for tok in p.doc:
        if tok.lower_ in nouns or singular(tok.lower_) in nouns:
            if p.at.get(tok.i) is not None:
                continue
            for c in tok.lefts:
                n = _number(kb, c)
                if n is not None and n > 1 and c.lower_ not in ("a", "an"):
                    return n
    mt = re.search(r"\b(\d+)[- ](?:seat|seater|person|people|pupil|student|guest|cover)s?\b", p.text.lower())
    if mt:
        return int(mt.group(1))
    return None


def ceil_div(a: float, b: float) -> int:
    return math.ceil(a / b)

"""A small English grammar for scene descriptions: text -> :class:`RequirementPlan`.

It is deliberately rule-based and general rather than fitted to any prompt set:

1. tokenise into words and clause punctuation;
2. find object mentions (longest phrase first) through the shared category vocabulary
   (:mod:`hsm.categories`, with plurals and synonyms) and the planner lexicon; a noun directly
   before another one is a modifier ("picture books");
3. read each mention's count ("two", "a pair of", "a few", "a stack of three", "three ... on each
   side", "each desk with ..."), attributes (size, shape, material, colour, style, "with five levels")
   and explicit dimensions ("2 m long");
4. read the link words between consecutive mentions for relations (forward: "in front of the X";
   reverse: "surrounded by", "flanked by", "holding"; pronouns: "above it", "between them";
   room relations: "against the wall", "in the corner", "by the window", ...);
5. attach small objects to the furniture they sit on.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from functools import lru_cache

from .. import categories as cats
from .. import knowledge
from . import lexicon as lx
from .schema import MAX_AMOUNT, ObjectRequirement, Relation, RequirementPlan

_TOKEN = re.compile(r"\d+(?:\.\d+)?x\d+|\d+(?:\.\d+)?|[a-z]+(?:[-'][a-z0-9]+)*'?|[,.;:!?()]")
_PUNCT = frozenset(",.;:!?()")
_SENT_END = frozenset(".;!?")
DETERMINERS = frozenset({"a", "an", "the", "this", "that", "these", "those", "its", "their", "his", "her", "my",
                         "our", "your", "each", "every", "another", "some", "any", "both", "either"})
NEGATORS = frozenset({"without", "no", "not", "nor", "except", "excluding", "minus", "never"})
DEFINITE = frozenset({"the", "this", "that", "these", "those", "its", "their", "his", "her", "my", "our", "your"})
_BREAK_WORDS = frozenset({"and", "or", "with", "of", "on", "in", "by", "at", "to", "for", "from", "under", "above",
                          "near", "next", "beside", "between", "behind", "around", "against", "holding", "facing",
                          "is", "are", "has", "have", "there", "which", "that", "while", "plus", "along", "into",
                          "over", "below", "across", "opposite", "inside", "beneath", "it", "them"})


# --- vocabulary -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Noun:
    name: str
    kind: str
    dims: tuple[float, float, float]
    has_surface: bool
    against_wall: bool


@lru_cache(maxsize=1)
def _noun_table() -> dict[str, Noun]:
    table: dict[str, Noun] = {}
    for e in lx.EXTRA_NOUNS:
        n = Noun(e.name, e.kind, e.dims, e.has_surface, e.against_wall)
        for p in (e.name.replace("_", " "), *e.phrases):
            table[cats.normalize(p)] = n
    for phrase, name in lx.PHRASE_ALIASES.items():
        c = cats.get(name)
        table[cats.normalize(phrase)] = Noun(c.name, c.kind, c.dims, c.has_surface, c.against_wall)
    for alias, name in knowledge.current().aliases.items():
        c = cats.get(knowledge.current().objects[name].prefer or name)
        table.setdefault(alias, Noun(c.name, c.kind, c.dims, c.has_surface, c.against_wall))
    return table


PSEUDO = {"place setting": "setting", "table setting": "setting", "setting": "setting", "seat": "seat",
          "place": "seat", "person": "seat", "guest": "seat"}
"""Group nouns that govern an ``each ...`` list without being objects themselves."""


def _singular(word: str) -> str:
    """:func:`hsm.categories.singular` plus ``-ves`` plurals it leaves alone ("bookshelves")."""
    s = cats.singular(word)
    if word.endswith("ves") and s == word[:-1] and len(word) > 4:
        return word[:-3] + "f"
    return s


def _match_noun(words: list[str]) -> Noun | None:
    table = _noun_table()
    if words and words[-1].endswith("ves"):
        alt = " ".join(words[:-1] + [_singular(words[-1])])
        if alt in table:
            return table[alt]
    phrase = " ".join(words)
    if phrase in table:
        return table[phrase]
    sing = " ".join(words[:-1] + [cats.singular(words[-1])])
    if sing in table:
        return table[sing]
    sing_all = " ".join(cats.singular(w) for w in words)
    return table.get(sing_all)


# --- mentions -------------------------------------------------------------------------------

@dataclass
class Mention:
    start: int
    end: int
    noun: Noun | None
    """``None`` for a pseudo group noun ("place settings", "each seat")."""
    words: list[str]
    plural: bool
    pseudo: str = ""
    amount: int = 1
    explicit_count: bool = False
    definite: bool = False
    each: bool = False
    attrs: list[str] = field(default_factory=list)
    desc: str = ""
    obj: int | None = None
    gov: int | None = None
    """Index of the mention this one depends on ("a desk with a lamp": the lamp depends on the desk)."""
    parent_hint: int | None = None
    multiplier: int = 1
    is_target: bool = False
    location: bool = False
    sentence: int = 0
    indefinite: bool = False
    """Introduced by "a"/"an"/"another": a new object, never a reference to an earlier one."""
    negated: bool = False
    """Named only to be excluded ("a room without a TV")."""
    requested: int = 1
    """The count as written, before capping at ``MAX_AMOUNT``."""
    after: str = ""
    """The words between this mention and the next one."""
    coord_next: bool = False
    """True when only "and"/"," (and determiners/modifiers) separate this mention from the next."""
    dims: tuple[float, float, float] | None = None

    @property
    def kind(self) -> str:
        return self.noun.kind if self.noun else "group"

    @property
    def name(self) -> str:
        return self.noun.name if self.noun else self.pseudo


def tokenize(text: str) -> list[str]:
    """Lower-case words (accents folded: "café" -> "cafe"), numbers, ``2x2`` and clause punctuation."""
    t = text.lower().replace("’", "'").replace("–", "-").replace("—", ",")
    t = "".join(ch for ch in unicodedata.normalize("NFKD", t) if not unicodedata.combining(ch))
    t = re.sub(r"\bl\s+shaped\b", "l-shaped", t)
    return _TOKEN.findall(t)


def find_mentions(tokens: list[str]) -> list[Mention]:
    """Non-overlapping noun mentions, longest phrase first; a noun right before another is a modifier."""
    taken = [False] * len(tokens)
    found: list[Mention] = []
    for n in (4, 3, 2, 1):
        for i in range(len(tokens) - n + 1):
            if any(taken[i:i + n]):
                continue
            words = tokens[i:i + n]
            if any(w in _PUNCT for w in words):
                continue
            noun = _match_noun(words)
            pseudo = ""
            if noun is None:
                key = " ".join(words[:-1] + [cats.singular(words[-1])])
                if key in PSEUDO and (n > 1 or i == 0 or tokens[i - 1] in ("each", "every", "per")
                                      or key in ("place setting", "table setting", "setting")):
                    pseudo = PSEUDO[key]
                else:
                    continue
            if n == 1 and noun is not None and _is_structure_use(tokens, i):
                continue
            plural = _singular(words[-1]) != words[-1] and words[-1] not in ("glass", "bus", "canvas")
            found.append(Mention(i, i + n, noun, words, plural, pseudo=pseudo))
            for k in range(i, i + n):
                taken[k] = True
    found.sort(key=lambda m: m.start)
    # compound nouns: "picture books", "toy car" — a mention directly followed by another is its modifier
    out: list[Mention] = []
    for m in found:
        if out and out[-1].end == m.start and out[-1].noun is not None and m.noun is not None \
                and not out[-1].plural:
            m.words = out[-1].words + m.words
            m.start = out[-1].start
            out.pop()
        out.append(m)
    out.extend(_unknown_nouns(tokens, out))
    out.sort(key=lambda m: m.start)
    return out


_UNKNOWN_DIMS = {"floor": (0.6, 0.8, 0.6), "small": (0.15, 0.15, 0.15), "wall": (0.6, 0.5, 0.05),
                 "ceiling": (0.4, 0.3, 0.4)}
_NON_NOUN = frozenset({"bright", "simple", "spacious", "open", "cozy", "modern", "few", "lot", "very", "quite",
                       "same", "other", "such", "more", "most", "much", "little", "well", "perfect", "nice",
                       "great", "good", "new", "old", "clean", "tidy", "warm", "cool", "calm", "quiet", "busy",
                       "functional", "comfortable", "relaxing", "inviting", "dedicated", "separate", "shared",
                       "main", "second", "first", "third", "last", "next", "whole", "entire", "total", "number",
                       "variety", "mix", "total", "plenty", "couple", "pair", "focus", "touch", "sense", "tone",
                       "centerpiece", "center", "centre", "middle", "lots", "spot", "range", "host", "theme",
                       "x", "long", "wide", "tall", "high", "deep", "meter", "meters", "metre", "metres", "cm", "m",
                       "size", "shape", "height", "width", "depth", "length", "distance", "gap", "clearance"})


def _bare_plural_at(tokens: list[str], covered: list[bool], k: int) -> bool:
    """A bare plural noun phrase starts at ``k`` after a list separator ("..., fairy lights on the wall")."""
    if k >= len(tokens) or covered[k] or tokens[k - 1] not in (",", "and", "with", "holding", "plus"):
        return False
    j = k
    while j < len(tokens) and not covered[j] and tokens[j] not in _PUNCT and tokens[j] not in _BREAK_WORDS \
            and tokens[j] not in DETERMINERS and j - k < 3:
        j += 1
    if j == k or (j < len(tokens) and covered[j]):
        return False
    head = tokens[j - 1]
    return head.isalpha() and len(head) > 3 and head.endswith("s") and _singular(head) != head


_ING_NOUNS = frozenset({"painting", "building", "ring", "swing", "string", "king", "wing", "sling", "ceiling",
                        "railing", "clothing", "bedding", "seating", "lighting", "bed", "shed", "sled"})


def _unknown_nouns(tokens: list[str], known: list[Mention]) -> list[Mention]:
    """Noun phrases after a determiner or number that no vocabulary knows ("a harp", "a metronome").

    Their support level is guessed from the words after them; the asset layer then substitutes or reports.
    """
    covered = [False] * len(tokens)
    for m in known:
        for k in range(m.start, m.end):
            covered[k] = True
    room_words = {w for _, keys in lx.ROOM_TYPES for k in keys for w in k.split()}
    out = []
    i = 0
    while i < len(tokens):
        w = tokens[i]
        if covered[i] or not (w in ("a", "an", "another", "some", "two", "three", "four", "five", "six", "several",
                                    "many")
                              or re.fullmatch(r"\d+", w) or _bare_plural_at(tokens, covered, i + 1)):
            i += 1
            continue
        j = i + 1
        if j + 1 < len(tokens) and tokens[j] in lx.COLLECTIVES and tokens[j + 1] == "of":
            j += 2
            if j < len(tokens) and _number(tokens[j]) is not None:
                j += 1
            i = j - 1
        while j < len(tokens) and not covered[j] and tokens[j] not in _PUNCT and tokens[j] not in _BREAK_WORDS \
                and tokens[j] not in DETERMINERS and _number(tokens[j]) is None and j - i <= 4:
            if j > i + 1 and tokens[j].endswith(("ing", "ed")) and tokens[j] not in _ING_NOUNS:
                break
            j += 1
        if j == i + 1 or (j < len(tokens) and covered[j]):
            i = j
            continue
        words = tokens[i + 1:j]
        head = words[-1]
        if (head in lx.STRUCTURE_NOUNS or (_singular(head) in lx.STRUCTURE_NOUNS and head != "lights")
                or head in lx.ATTRIBUTE_WORDS
                or head in _NON_NOUN or head in room_words or cats.singular(head) in room_words
                or head in lx.COLLECTIVES or not head.isalpha() or len(head) < 3 or head.endswith(("ly", "ing", "ed"))
                or any(w in room_words for w in words) or head in lx.FEATURE_NOUNS):
            i = j
            continue
        nouns = [x for x in words if x not in lx.ATTRIBUTE_WORDS]
        name = "_".join(cats.singular(x) for x in nouns) if nouns else cats.singular(head)
        after = " ".join(tokens[j:j + 8])
        before = " ".join(tokens[max(0, i - 3):i])
        kind = "floor"
        if re.search(r"\b(from the ceiling|on the ceiling|ceiling-mounted)\b", after.split(",")[0]):
            kind = "ceiling"
        elif re.search(r"\b(on the wall|on a wall|mounted|hung on|hanging on|hung above|(?:above|over) (?:the|a|an))\b",
                       after.split(",")[0]):
            kind = "wall"
        elif re.search(r"\b(on it|on them|on top|on (?:the|a|an|each|its) (?!floor|wall|ceiling))", after.split(",")[0]) \
                or re.search(r"\b(holding|filled with|topped with|full of|stocked with)\b", before):
            kind = "small"
        noun = Noun(name, kind, _UNKNOWN_DIMS[kind], False, False)
        plural = cats.singular(head) != head
        out.append(Mention(i + 1, j, noun, words, plural))
        i = j
    return out


def _is_structure_use(tokens: list[str], i: int) -> bool:
    """Single-word nouns used as structure: "art" in "art deco", "fan" in "a fan of"."""
    w = tokens[i]
    nxt = tokens[i + 1] if i + 1 < len(tokens) else ""
    return (w in ("art", "print", "display", "range", "light", "console", "bath") and nxt in ("deco", "of", "-"))


# --- counts, attributes, dimensions ------------------------------------------------------------

def _number(w: str) -> int | None:
    if re.fullmatch(r"\d+", w):
        return int(w)
    return lx.NUMBER_WORDS.get(w)


def read_count(tokens: list[str], m: Mention) -> None:
    """Count and determiner of a mention from the words before it (and ``on each side`` after it)."""
    k = m.start - 1
    mods: list[str] = []
    count = None
    while k >= 0 and tokens[k] not in _PUNCT and len(mods) < 5:
        w = tokens[k]
        if w == "of" and k >= 1 and tokens[k - 1] in lx.COLLECTIVES:
            coll = tokens[k - 1]
            num = next((n for n in (_number(x) for x in mods[::-1]) if n is not None), None) if mods else None
            count = num if num is not None and num > 1 else lx.COLLECTIVES[coll]
            if coll in ("pair", "couple", "dozen", "trio") and k >= 2 and _number(tokens[k - 2]) not in (None, 1):
                count = lx.COLLECTIVES[coll] * _number(tokens[k - 2])
            m.explicit_count = True
            m.desc = " ".join(tokens[k - 1:m.end])
            break
        if w in NEGATORS:
            m.negated = True
            break
        n = _number(w)
        if w == "dozen" and tokens[max(0, k - 2):k] == ["half", "a"]:
            n = 6
        if n is not None and w not in ("a", "an", "another", "single"):
            count, m.explicit_count = n, True
            if k >= 1 and tokens[k - 1] == "each":
                m.each = True
            break
        if w in ("a", "an", "another"):
            count, m.indefinite = 1, True
            break
        if w in DEFINITE:
            m.definite = True
            break
        if w in ("each", "every"):
            m.each = True
            break
        if w in _BREAK_WORDS or w in lx.FEATURE_NOUNS:
            break
        mods.append(w)
        k -= 1
    if k >= 1 and (tokens[k - 1] in NEGATORS or tokens[max(0, k - 2):k] == ["not", "a"]):
        m.negated = True  # "without a TV", "no rug", "not a single chair"
    m.attrs = attributes_of(mods[::-1] + m.words[:-1], free=mods[::-1])
    if not m.desc:
        m.desc = " ".join(mods[::-1] + m.words)
    if count is None:
        if m.plural:
            before = " ".join(tokens[max(0, m.start - 4):m.start])
            filled = re.search(r"\b(filled with|full of|lined with|covered with|stocked with)\b", before)
            count = lx.FILLED_COUNT if filled else (3 if m.kind == "small" else 2)
            if filled and "filled" not in m.attrs:
                m.attrs = [*m.attrs, "filled"]  # the pipeline fills every surface of the host with it
        else:
            count = 1
    m.requested = int(count)
    m.amount = max(1, min(int(count), MAX_AMOUNT))
    after = " ".join(tokens[m.end:m.end + 6])
    if re.match(r"^(?:(?:placed|arranged|set|sitting|standing|one)\s+)?(?:on|at) (?:each|either|both) (?:\w+ )?(?:side|sides|end|ends)\b",
                after):
        each_side = re.search(r"\b(?:each|both) (?:long |short )?(?:side|sides|end|ends)\b", after)
        if not m.explicit_count:
            m.amount = 2  # "nightstands on each side", "a plant on each side"
        elif m.amount != 2 and each_side:
            m.amount = min(MAX_AMOUNT, m.amount * 2)  # "three chairs on each long side"; "two ... on each side" = 2
    feat = re.match(r"^(?:with|has|having|of) (\w+)(?: \w+)? (levels|shelves|tiers|drawers|doors|seats|compartments)\b",
                    after)
    if feat and _number(feat.group(1)):
        unit = {"levels": "level", "shelves": "shelf", "tiers": "tier", "drawers": "drawer", "doors": "door",
                "seats": "seat", "compartments": "compartment"}[feat.group(2)]
        m.attrs.append(f"{feat.group(1)}-{unit}")
    post = re.match(r"^(?:in|made of|made from|of|upholstered in|covered in) (?:a |an )?((?:[a-z-]+ ){0,2}[a-z-]+)",
                    after)
    if post:
        for w in post.group(1).split():
            if w in lx.MATERIAL_WORDS or w in lx.COLOUR_WORDS:
                m.attrs.append(w)
    m.attrs = list(dict.fromkeys(m.attrs))


def attributes_of(words: list[str], free: list[str] = ()) -> list[str]:
    """Attribute words of a noun phrase: known size/shape/material/colour/style words and ``N-suffix``
    compounds anywhere, plus any other plain modifier in ``free`` (the words between determiner and noun)."""
    out = []
    for w in words:
        if w in lx.ATTRIBUTE_WORDS:
            out.append(w)
        elif "-" in w and w.split("-")[-1] in lx.COMPOUND_SUFFIXES:
            out.append(w)
        elif w in free and w.replace("-", "").isalpha() and len(w) > 2 and w not in DETERMINERS and w not in _BREAK_WORDS \
                and w not in lx.STRUCTURE_NOUNS and w not in lx.COLLECTIVES and _number(w) is None \
                and w not in ("also", "just", "only", "very", "another", "other", "more", "each", "few"):
            out.append(w)
    return out


_SIZE_SCALE = {"small": (0.8, 0.85, 0.8), "tiny": (0.6, 0.7, 0.6), "compact": (0.8, 0.9, 0.8),
               "mini": (0.6, 0.7, 0.6), "little": (0.8, 0.85, 0.8), "large": (1.25, 1.05, 1.2),
               "big": (1.25, 1.05, 1.2), "huge": (1.5, 1.1, 1.4), "oversized": (1.4, 1.05, 1.3),
               "tall": (1.0, 1.3, 1.0), "short": (1.0, 0.75, 1.0), "low": (1.0, 0.7, 1.0), "long": (1.4, 1.0, 1.0),
               "wide": (1.3, 1.0, 1.0), "narrow": (0.75, 1.0, 0.85), "slim": (0.85, 1.0, 0.8)}
_BED_SIZES = {"single": (1.0, 2.05), "twin": (1.0, 2.05), "double": (1.45, 2.05), "full-size": (1.4, 2.05),
              "queen": (1.6, 2.1), "queen-size": (1.6, 2.1), "queen-sized": (1.6, 2.1), "king": (1.95, 2.1),
              "king-size": (1.95, 2.1), "king-sized": (1.95, 2.1)}
_DIM_RE = re.compile(r"(\d+(?:\.\d+)?)\s*(cm|m|meters?|metres?)\s+(wide|long|tall|high|deep|in diameter)")


def dimensions_of(m: Mention, tokens: list[str]) -> tuple[float, float, float]:
    """Default dimensions (w, h, d) m, scaled by size words and overridden by explicit measurements."""
    w, h, d = m.noun.dims if m.noun else (0.5, 0.5, 0.5)
    if m.noun and m.noun.name in ("bed",):
        for a in m.attrs:
            if a in _BED_SIZES:
                w, d = _BED_SIZES[a]
    for a in m.attrs:
        if a in _SIZE_SCALE:
            sw, sh, sd = _SIZE_SCALE[a]
            w, h, d = w * sw, h * sh, d * sd
    if "round" in m.attrs or "circular" in m.attrs or "square" in m.attrs:
        w = d = max(w, d) if m.kind != "wall" else w
    window = " ".join(tokens[max(0, m.start - 6):m.end + 8])
    for val, unit, axis in _DIM_RE.findall(window):
        v = float(val) / (100.0 if unit == "cm" else 1.0)
        if 0 < v <= 20:
            if axis in ("wide", "long"):
                w = v
            elif axis in ("tall", "high"):
                h = v
            elif axis == "deep":
                d = v
            else:
                w = d = v
    return (round(min(w, 20.0), 3), round(min(h, 20.0), 3), round(min(d, 20.0), 3))


# --- relations ------------------------------------------------------------------------------

_FREE = r"(?:(?:the|a|an|its|their|this|that|each|both|one|two|three|four|[a-z-]+)\s+){0,3}"
_OBJ_PHRASES: tuple[tuple[str, str], ...] = (
    ("in front of", "in_front_of"), ("at the foot of", "in_front_of"), ("at the end of", "in_front_of"),
    ("at the front of", "in_front_of"), ("in back of", "behind"), ("behind", "behind"),
    ("at the back of", "behind"),
    ("facing towards", "face_to"), ("facing toward", "face_to"), ("facing", "face_to"), ("faces", "face_to"),
    ("face", "face_to"), ("turned towards", "face_to"), ("turned toward", "face_to"), ("across from", "face_to"),
    ("opposite to", "face_to"), ("opposite", "face_to"), ("oriented toward", "face_to"),
    ("pointing at", "face_to"), ("looking at", "face_to"),
    ("on each side of", "side_of"), ("on either side of", "side_of"), ("on both sides of", "side_of"),
    ("at each end of", "side_of"), ("at either end of", "side_of"), ("on each long side of", "side_of"),
    ("along one side of", "side_of"), ("along the side of", "side_of"), ("along each side of", "side_of"),
    ("on one side of", "side_of"), ("at the side of", "side_of"), ("on the side of", "side_of"),
    ("along", "side_of"),
    ("to the left of", "left_of"), ("on the left side of", "left_of"), ("on the left of", "left_of"),
    ("left of", "left_of"), ("to the right of", "right_of"), ("on the right side of", "right_of"),
    ("on the right of", "right_of"), ("right of", "right_of"),
    ("next to", "next_to"), ("beside", "next_to"), ("besides", "next_to"), ("alongside", "next_to"),
    ("close to", "next_to"), ("adjacent to", "next_to"), ("near", "next_to"), ("nearby", "next_to"),
    ("by", "next_to"), ("at", "next_to"), ("with", "_with"), ("and", "_and"), ("of", "_of"),
    ("on top of", "on_top"), ("on", "on_top"), ("onto", "on_top"), ("atop", "on_top"), ("upon", "on_top"),
    ("inside of", "on_top"), ("inside", "on_top"), ("in", "on_top"), ("within", "on_top"),
    ("in the middle of", "on_top"), ("in the center of", "on_top"), ("in the centre of", "on_top"),
    ("at the center of", "on_top"), ("at the centre of", "on_top"),
    ("underneath", "under"), ("beneath", "under"), ("under", "under"), ("below", "under"),
    ("above", "above"), ("over", "above"), ("hanging above", "above"), ("hanging over", "above"),
    ("around", "surround"), ("surrounding", "surround"), ("encircling", "surround"), ("circling", "surround"),
    ("between", "middle_of"), ("in between", "middle_of"),
)
_REV_PHRASES: tuple[tuple[str, str], ...] = (
    ("surrounded by", "surround"), ("encircled by", "surround"), ("flanked by", "side_of"),
    ("separated by", "middle_of"), ("split by", "middle_of"),
    ("holding", "on_top"), ("holds", "on_top"), ("hold", "on_top"), ("filled with", "on_top"),
    ("full of", "on_top"), ("topped with", "on_top"), ("containing", "on_top"), ("contains", "on_top"),
    ("stocked with", "on_top"), ("lined with", "on_top"), ("covered with", "on_top"), ("covered in", "on_top"),
    ("displaying", "on_top"), ("supporting", "on_top"), ("carrying", "on_top"), ("loaded with", "on_top"),
    ("decorated with", "on_top"), ("with", "_with"), ("has", "_with"), ("have", "_with"), ("having", "_with"),
    ("there is", "_with"), ("there are", "_with"), ("sits", "_with"), ("sit", "_with"), ("featuring", "_with"),
    ("paired with", "_with"), ("accompanied by", "_with"), ("equipped with", "_with"),
    ("on which", "on_top"), ("on top of which", "on_top"), ("upon which", "on_top"), ("atop which", "on_top"),
    ("on which there is", "on_top"), ("on which there are", "on_top"),
)


def _alt(phrases) -> str:
    return "|".join(re.escape(p) for p, _ in sorted(phrases, key=lambda x: -len(x[0])))


_OBJ_MAP = dict(_OBJ_PHRASES)
_REV_MAP = dict(_REV_PHRASES)
_FWD_END = re.compile(rf"(?:^|\s)({_alt(_OBJ_PHRASES)})\s+{_FREE}$")
_REV_END = re.compile(rf"(?:^|\s)(?:each\s+|that\s+|which\s+|and\s+)?({_alt(_REV_PHRASES)})\s+{_FREE}$")
_PRON = re.compile(rf"(?:^|\s)({_alt(_OBJ_PHRASES)})\s+(it|them|each other|one another|both)\b")
_BARE = re.compile(r"(?:^|\s)(on top|(?:on|along|at) (?:each|either|both|the other|one|the) (?:long |short |\w+ )?sides?"
                   r"|at (?:each|either|both) ends?|on each(?: one)?|on it|on them|around|in front|behind|beside|nearby|"
                   r"(?:on|to) (?:the|its|their) (?:left|right)(?: side)?(?: of it)?)"
                   r"(?=\s*(?:$|[,.;]|and\b|with\b|sits?\b|stands?\b|is\b|are\b|rests?\b|placed\b))")
_WALL = re.compile(r"\b(?:against|along|flush with|on|onto|across|up on|lining|line|lines)\s+(?:the\s+|a\s+|one\s+|each\s+|another\s+|an\s+)?"
                   r"(?:opposite\s+|far\s+|back\s+|side\s+|long\s+|short\s+|left\s+|right\s+|other\s+|same\s+|"
                   r"main\s+|accent\s+|north\s+|south\s+|east\s+|west\s+|adjacent\s+|entire\s+)?walls?\b"
                   r"|\bwall-mounted\b|\bmounted\b|\bhung\b|\bhanging\b|\bhangs\b")
_CORNER = re.compile(r"\b(?:in|into|at|tucked in|tucked into|filling|fills|fill|occupies|occupying|takes up)\s+(?:the|a|one|each|another)\s+"
                     r"(?:\w+\s+)?corners?\b|\bcorner of the room\b")
_WINDOW = re.compile(r"\b(?:by|near|under|beneath|below|beside|next to|facing|in front of|at|overlooking|"
                     r"close to|along|toward|towards|against)\s+(?:the|a)\s+(?:\w+\s+)?windows?\b")
_DOOR = re.compile(r"\b(?:by|near|beside|next to|close to|behind|at|facing)\s+(?:the|a)\s+(?:\w+\s+)?"
                   r"(?:door|doorway|entrance|entry|door frame)\b")
_CEIL = re.compile(r"\b(?:hang(?:s|ing)?|hung|suspended|mounted|dangling)\s+(?:down\s+)?from\s+the\s+ceiling\b"
                   r"|\bon the ceiling\b|\bceiling-mounted\b|\bhanging\b|\bhangs\b|\bsuspended\b")
_MIDDLE = re.compile(r"\b(?:in|at|near|into)\s+the\s+(?:very\s+)?(?:middle|center|centre)"
                     r"(?:\s+of\s+the\s+(?:room|space|floor|area))?\b|\bcentered in the room\b|\bcentrally placed\b")
_FRONTED = re.compile(rf"^({_alt(_OBJ_PHRASES)})\s+(?:it|them)\s+(?:is|are|stands|stand|sits|sit|there is|there are|"
                      rf"you find|we have|lies|hangs)\s+{_FREE}$")
_INVERSION = re.compile(r"^(?:is|are|stands|stand|sits|sit|lies|lie|hangs|hang|rests|there is|there are|"
                        r"you will find|you find|we find|is placed|are placed)\s+" + _FREE + "$")
_INVERSION_ROOM = re.compile(r"\b(?:is|are|stands|stand|sits|sit|there is|there are|there's|lies|hangs|you will find)"
                             r"\s+" + _FREE + "$")
_SIDE_BY_SIDE = re.compile(r"\bside by side\b|\bnext to each other\b|\bbeside each other\b|\btogether\b")


@dataclass
class _Rel:
    subject: int
    relation: str
    target: int | None = None
    extra: int | None = None


class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.mentions: list[Mention] = []
        self.rels: list[_Rel] = []
        self.notes: list[str] = []

    # -- driver --

    def run(self) -> None:
        tokens = tokenize(self.text)
        sentences: list[list[str]] = [[]]
        for t in tokens:
            sentences[-1].append(t)
            if t in _SENT_END:
                sentences.append([])
        prev_head: int | None = None
        for sent in sentences:
            if sent:
                prev_head = self._sentence(sent, prev_head)

    def _sentence(self, toks: list[str], prev_head: int | None) -> int | None:
        local = find_mentions(toks)
        for m in local:
            read_count(toks, m)
            m.dims = dimensions_of(m, toks) if m.noun else None
        base = len(self.mentions)
        for k, m in enumerate(local):
            m.sentence = base
            between = " ".join(toks[m.end:local[k + 1].start]) + " " if k + 1 < len(local) else ""
            m.after = between or " ".join(toks[m.end:]) + " "
            m.coord_next = bool(re.fullmatch(r"(?:,\s*)?(?:and\s+|,\s+)" + _FREE, between))
        self.mentions.extend(local)
        idx = list(range(base, base + len(local)))
        head: int | None = prev_head
        prefix = " ".join(toks[:local[0].start]) if local else ""
        if local and re.fullmatch(r"(?:\w+\s+)?(?:on|atop|on top of|upon|in|inside)\s+(?:the|a|an|each|its)(?:\s+\w+)?",
                                  prefix.strip()):
            local[0].location = True
        fronted = _FRONTED.match(prefix.strip() + " ") if local else None
        if fronted and prev_head is not None and not _OBJ_MAP[fronted.group(1)].startswith("_"):
            self.rels.append(_Rel(base, _OBJ_MAP[fronted.group(1)], prev_head))
        self._fronted_object(local, base, toks, prefix)
        scope: dict | None = None
        for j, i in enumerate(idx):
            m = self.mentions[i]
            nxt = idx[j + 1] if j + 1 < len(idx) else None
            link_toks = toks[m.end:self.mentions[nxt].start] if nxt is not None else toks[m.end:]
            link = " ".join(link_toks) + " "
            # governor bookkeeping
            if m.gov is None and not m.is_target and (m.kind != "small" or head is None):
                prev_head, head = (head if head != i else prev_head), i
            if m.location:
                head = i
            # each-scope multiplier
            if scope is not None and i in scope["items"]:
                m.multiplier = scope["mult"]
            self._room_relations(i, link, idx[j - 1] if j > 0 else None, toks)
            self._pronoun_relations(i, link, head, prev_head)
            if nxt is None:
                continue
            rev = _REV_END.search(link)
            fwd = _FWD_END.search(link)
            if rev is not None and (fwd is None or rev.start(1) <= fwd.start(1) or _REV_MAP[rev.group(1)] != "_with"):
                scope = self._reverse(i, j, idx, toks, link, _REV_MAP[rev.group(1)], head) or scope
            elif fwd is not None:
                self._forward(i, nxt, j, idx, toks, link, fwd, head)
        # "X and Y side by side"
        for j in range(1, len(idx)):
            a, b = self.mentions[idx[j - 1]], self.mentions[idx[j]]
            link_prev = " ".join(toks[a.end:b.start]) + " "
            after_b = " ".join(toks[b.end:b.end + 4])
            if re.fullmatch(r"(?:,\s*)?and\s+" + _FREE, link_prev) and _SIDE_BY_SIDE.search(after_b) \
                    and a.noun and b.noun:
                self.rels.append(_Rel(idx[j - 1], "next_to", idx[j]))
        return head

    # -- helpers --

    def _fronted_object(self, local: list[Mention], base: int, toks: list[str], prefix: str) -> None:
        """"Across from the bed is a dresser", "In the center, there's an island": inverted sentences."""
        if not local:
            return
        lead = _FWD_END.fullmatch(" " + prefix.strip() + " ") if prefix.strip() else None
        if len(local) >= 2 and lead is not None and not _OBJ_MAP[lead.group(1)].startswith("_"):
            link = " ".join(toks[local[0].end:local[1].start]) + " "
            if _INVERSION.match(link):
                self.rels.append(_Rel(base + 1, _OBJ_MAP[lead.group(1)], base))
                local[0].is_target = True
                local[1].definite = False
                return
        if prefix.strip() and _INVERSION_ROOM.search(prefix.strip() + " "):
            self._room_relations(base, prefix + " ", None, toks)

    def _reverse(self, i: int, j: int, idx: list[int], toks: list[str], link: str, rel: str,
                 head: int | None) -> dict | None:
        """``X surrounded by / holding / with Y, Z and W``: the list after the link depends on X (or the head)."""
        m = self.mentions[i]
        gov = i if not m.is_target or m.location or m.kind != "small" else (m.gov if m.gov is not None else i)
        if m.is_target and not m.location and head is not None and head != i and rel in ("_with", "on_top") \
                and "which" not in link:  # "a TV console on which sits a TV": the relative clause is the console's
            gov = head
        if self.mentions[gov].noun is None or (m.kind == "small" and self.mentions[gov].kind != "small"
                                               and m.gov is not None and rel == "_with") \
                or (m.kind == "wall" and m.gov is not None and rel == "_with"):
            gov = m.gov if m.gov is not None else gov
        items = self._list_from(idx, j + 1, toks)
        each = bool(re.search(r"\beach\b(?! other)", link)) or m.each or m.pseudo != ""
        mult = self._group_amount(gov) if each else self.mentions[gov].multiplier
        g = self.mentions[gov]
        for k in items:
            d = self.mentions[k]
            d.gov = gov
            if d.kind == "small" and gov != i and m.noun is not None and m.noun.has_surface \
                    and (g.noun is None or not g.noun.has_surface):
                d.gov = i  # "beanbags around a low table with snacks on it": the snacks go on the table
            if each or mult > 1:
                d.multiplier = mult
            if rel == "middle_of":
                if g.amount * g.multiplier >= 2:
                    self.rels.append(_Rel(k, rel, gov, gov))  # "two beds separated by a nightstand"
            elif rel != "_with":
                self.rels.append(_Rel(k, rel, gov))
        return {"mult": mult, "items": set(items)} if each or m.pseudo else None

    def _forward(self, i: int, nxt: int, j: int, idx: list[int], toks: list[str], link: str, fwd: re.Match,
                 head: int | None) -> None:
        """``X in front of / next to / between ... Y``: a relation from X to the next mention."""
        m, n = self.mentions[i], self.mentions[nxt]
        rel = _OBJ_MAP[fwd.group(1)]
        if rel == "_and":
            return
        if rel == "_of":  # "a tray of candles", "a shelf of books": the contents sit on the container
            if m.noun is not None and n.noun is not None and n.kind == "small" and fwd.group(0).strip() == "of" \
                    and (m.noun.has_surface or m.name in lx.CONTAINERS):
                n.gov = i
                self.rels.append(_Rel(nxt, "on_top", i))
            return
        if rel == "_with":
            n.gov = i if m.noun is not None else m.gov
            if m.is_target and head is not None and head != i:
                n.gov = head
            return
        n.is_target = True
        if re.search(r"\b(?:each|every)\s+(?:[a-z-]+\s+)?$", link) and not (m.explicit_count and m.amount > 1):
            m.multiplier = max(m.multiplier, self._group_amount(nxt) if n.explicit_count or n.each
                               else self._referent_amount(nxt))
        if rel == "middle_of":
            extra = self._second_target(idx, j + 1, toks)
            if extra is None and (n.amount >= 2 or self._referent_amount(nxt) >= 2):
                extra = nxt
            self.rels.append(_Rel(i, rel, nxt, extra))
        elif not (rel == "side_of" and fwd.group(1) == "along" and n.kind == "small"):
            self.rels.append(_Rel(i, rel, nxt))

    def _list_from(self, idx: list[int], j0: int, toks: list[str]) -> list[int]:
        """Mentions forming a coordinated list from ``idx[j0]`` on ("a plate, a glass, a fork and a knife")."""
        items = [idx[j0]]
        closed = False
        for j in range(j0 + 1, len(idx)):
            a, b = self.mentions[idx[j - 1]], self.mentions[idx[j]]
            link = toks[a.end:b.start]
            words = [w for w in link if w not in _PUNCT]
            has_and = "and" in words
            other = [w for w in words if w not in ("and", "or", "plus") and w not in DETERMINERS
                     and _number(w) is None and w not in lx.ATTRIBUTE_WORDS and w not in lx.COLLECTIVES
                     and w != "of"]
            # a trailing relation phrase of the previous item ("a fork on the left and a knife")
            rel_words = re.sub(r"^(?:on|to) the (?:left|right)(?: side)?\b|^on top\b|^on it\b|^on them\b", "",
                               " ".join(w for w in link if w not in _PUNCT)).split()
            other2 = [w for w in rel_words if w not in ("and", "or", "plus") and w not in DETERMINERS
                      and _number(w) is None and w not in lx.ATTRIBUTE_WORDS and w not in lx.COLLECTIVES
                      and w != "of"]
            if closed or (other and other2) or b.kind != "small":
                break
            if b.definite:
                break
            items.append(idx[j])
            if has_and:
                closed = True
        return items

    def _referent_amount(self, k: int) -> int:
        """Amount of the earlier group a mention ("each bed", "the beds") refers to."""
        g = self.mentions[k]
        ref = [m for m in self.mentions[:k] if m.noun is not None and g.noun is not None and m.name == g.name]
        return ref[0].amount * ref[0].multiplier if ref else g.amount

    def _group_amount(self, gov: int) -> int:
        g = self.mentions[gov]
        if g.each and not g.explicit_count and g.noun is not None:
            ref = [m for m in self.mentions[:gov] if m.noun is not None and m.name == g.name]
            if ref:
                return ref[0].amount * ref[0].multiplier
        if g.pseudo == "seat":
            seats = [m for m in self.mentions if m.noun and m.noun.name in lx.SEATING and m.kind == "floor"]
            return max(1, sum(m.amount * m.multiplier for m in seats if not m.definite)) if seats else 1
        return g.amount * g.multiplier

    def _second_target(self, idx: list[int], j: int, toks: list[str]) -> int | None:
        if j + 1 < len(idx):
            a, b = self.mentions[idx[j]], self.mentions[idx[j + 1]]
            if re.fullmatch(r"and\s+" + _FREE, " ".join(toks[a.end:b.start]) + " "):
                b.is_target = True
                return idx[j + 1]
        return None

    def _antecedent(self, i: int, head: int | None, prev_head: int | None) -> int | None:
        m = self.mentions[i]
        if m.gov is not None and m.gov != i:
            return m.gov
        if head is not None and head != i:
            return head
        return prev_head if prev_head != i else None

    def _pronoun_relations(self, i: int, link: str, head: int | None, prev_head: int | None) -> None:
        m = self.mentions[i]
        for pm in _PRON.finditer(link):
            rel = _OBJ_MAP[pm.group(1)]
            if rel.startswith("_"):  # "with it", "and them", "of it": no relation
                continue
            if pm.group(2) == "them" and rel == "middle_of":
                pair = self._them_pair(i)
                if pair:
                    self.rels.append(_Rel(i, rel, pair[0], pair[1]))
                continue
            if pm.group(2) in ("each other", "one another"):
                if rel == "face_to" and m.amount >= 2:
                    self.rels.append(_Rel(i, rel, i))  # "two sofas face each other"
                continue
            ant = self._antecedent(i, head, prev_head)
            if ant is not None:
                self.rels.append(_Rel(i, rel, ant))
        for bm in _BARE.finditer(link):
            phrase = bm.group(1)
            ant = self._antecedent(i, head, prev_head)
            if ant is None:
                continue
            if phrase.startswith(("on top", "on it", "on them", "on each")) and "side" not in phrase \
                    and "end" not in phrase:
                self.rels.append(_Rel(i, "on_top", ant))
                if phrase in ("on each", "on each one", "on them each") or phrase.startswith("on each"):
                    m.multiplier = max(m.multiplier, self._group_amount(ant))
            elif "side" in phrase or "end" in phrase:
                if "left" in phrase or "right" in phrase:
                    self._left_right(i, phrase, ant)
                else:
                    self.rels.append(_Rel(i, "side_of", ant))
            elif "left" in phrase or "right" in phrase:
                self._left_right(i, phrase, ant)
            elif phrase == "around":
                self.rels.append(_Rel(i, "surround", ant))
            elif phrase == "in front":
                self.rels.append(_Rel(i, "in_front_of", ant))
            elif phrase == "behind":
                self.rels.append(_Rel(i, "behind", ant))
            else:
                self.rels.append(_Rel(i, "next_to", ant))

    def _left_right(self, i: int, phrase: str, ant: int) -> None:
        """"a fork on the left": relative to the first item of its list (the plate), else the antecedent."""
        m = self.mentions[i]
        rel = "left_of" if "left" in phrase else "right_of"
        target = ant
        if m.kind == "small":
            sib = [k for k in range(len(self.mentions)) if k < i and self.mentions[k].gov == m.gov
                   and self.mentions[k].kind == "small" and m.gov is not None]
            if sib:
                target = sib[0]
        if target != i:
            self.rels.append(_Rel(i, rel, target))

    def _them_pair(self, i: int) -> tuple[int, int] | None:
        prev = [k for k in range(i) if self.mentions[k].noun and self.mentions[k].kind != "small"]
        if not prev:
            return None
        last = prev[-1]
        if self.mentions[last].amount >= 2:
            return last, last
        if len(prev) >= 2:
            return prev[-2], last
        return None

    def _room_relations(self, i: int, link: str, prev: int | None, toks: list[str]) -> None:
        m = self.mentions[i]
        subj = i
        wall_dep = m.kind == "wall" and re.search(r"\b(?:against|along|flush with)\s+(?:\w+\s+){0,2}walls?\b", link)
        if m.kind == "small" or (m.gov is not None and self.mentions[m.gov].noun is not None
                                 and self.mentions[m.gov].kind != "small" and (m.kind != "wall" or wall_dep)):
            subj = m.gov if m.gov is not None else i
        elif m.is_target:
            src = [r.subject for r in self.rels if r.target == i and r.relation not in ("on_top",)]
            if src and self.mentions[src[-1]].kind != "small":
                subj = src[-1]
        if subj is None or self.mentions[subj].noun is None:
            return
        s = self.mentions[subj]
        found: list[str] = []
        # cut the link at the next object relation to someone else ("... against the wall facing the X")
        if _CORNER.search(link):
            found.append("corner_of_room")
        if _WINDOW.search(link):
            found.append("next_to_window")
        if _DOOR.search(link):
            found.append("next_to_door")
        mid = _MIDDLE.search(link)
        bare_mid = re.match(r"^\s*(?:in the (?:middle|center|centre)|in between)\s*(?:[,.;]|and\b|$)", link)
        if bare_mid and m.gov is not None and self.mentions[m.gov].noun is not None and m.kind != "small" \
                and self.mentions[m.gov].amount >= 2:
            self.rels.append(_Rel(i, "middle_of", m.gov, m.gov))  # "two sofas ... with a table in the middle"
        elif mid and not re.match(r"\s+of\s+(?:the|a|an)\s*(?:\w+\s*){0,2}$", link[mid.end():]):
            found.append("middle_of_room")
        if s.kind == "ceiling" and _CEIL.search(link):
            found.append("hang_from_ceiling")
        wall = _WALL.search(link)
        if wall and not ("corner_of_room" in found and s.kind != "wall"):
            wtxt = wall.group(0)
            if s.kind == "wall":
                found.append("on_wall")
            elif s.kind == "floor" and wtxt not in ("mounted", "hung", "hanging", "hangs"):
                found.append("against_wall")
        for rel in found:
            self.rels.append(_Rel(subj, rel))
            # coordinated subjects with nothing of their own: "a treadmill and a rowing machine ... against one
            # wall", "a fridge, an oven, and a dishwasher, all lined up along one wall"
            if subj != i or rel not in ("against_wall", "corner_of_room", "middle_of_room", "next_to_window"):
                continue
            k, later = i - 1, s
            while k >= 0 and self.mentions[k].sentence == s.sentence:
                p = self.mentions[k]
                between = " ".join(toks[p.end:later.start]) + " "
                if not (p.noun and p.kind == s.kind and p.gov is None and not p.is_target
                        and re.fullmatch(r"(?:,\s*)?(?:and\s+|,\s+|,\s*and\s+)" + _FREE, between)
                        and not any(r.subject == k for r in self.rels)):
                    break
                self.rels.append(_Rel(k, rel))
                k, later = k - 1, p

    # -- assembly --

    def _standing_variants(self) -> None:
        """A bare "lamp"/"plant" that stands beside floor furniture without a surface, or in a room with no
        furniture to put it on, is the floor-standing kind."""
        table = _noun_table()
        no_host = not any(x.noun is not None and x.kind != "small" and x.noun.has_surface and not x.negated
                          for x in self.mentions)
        for i, m in enumerate(self.mentions):
            if m.noun is None or m.kind != "small" or len(m.words) > 1 \
                    or _singular(m.words[-1]) not in lx.STANDING_VARIANT:
                continue
            beside = [r for r in self.rels if r.subject == i and r.target is not None
                      and r.relation in ("side_of", "next_to", "behind", "in_front_of", "left_of", "right_of")]
            on_floor_furniture = bool(beside) and all(
                self.mentions[r.target].noun is not None and self.mentions[r.target].kind == "floor"
                and not self.mentions[r.target].noun.has_surface for r in beside)
            unsupported = no_host and not any(r.subject == i and r.relation == "on_top" for r in self.rels)
            if on_floor_furniture or unsupported:
                m.noun = table[lx.STANDING_VARIANT[_singular(m.words[-1])]]
                m.dims = m.noun.dims
                m.gov = None  # it stands on the floor: no list or clause puts it on something
                self.rels = [r for r in self.rels if not (r.subject == i and r.relation == "on_top")]

    def _share_support(self) -> None:
        """"a globe and a pile of papers on the desk": coordinated small objects share the explicit support."""
        ms = self.mentions
        for k, m in enumerate(ms):
            if m.noun is None or m.kind != "small":
                continue
            sup = next((r.target for r in self.rels if r.subject == k and r.relation == "on_top"
                        and r.target is not None), None)
            if sup is None:
                continue
            j = k - 1
            while j >= 0 and ms[j].noun is not None and ms[j].kind == "small" and ms[j].sentence == m.sentence \
                    and ms[j].coord_next and not any(r.subject == j and r.relation == "on_top" for r in self.rels):
                self.rels.append(_Rel(j, "on_top", sup))
                j -= 1

    def _wall_variants(self) -> None:
        """A bare "shelf"/"cabinet"/"lamp" said to be on the wall is the wall-mounted kind."""
        table = _noun_table()
        for m in self.mentions:
            head = _singular(m.words[-1]) if m.words else ""
            if m.noun is None or m.kind == "wall" or len(m.words) > 1 or head not in lx.WALL_VARIANT:
                continue
            if re.match(r"^(?:(?:that is|which is|is|are)\s+)?(?:on|onto|mounted on|hung on|hanging on|fixed to)"
                        r"\s+(?:the|a)\s+walls?\b|^(?:wall-)?mounted\b|^(?:(?:is|are|hangs|hanging)\s+)?(?:above|over)\b",
                        m.after.strip()):
                m.noun = table[lx.WALL_VARIANT[head]]
                m.dims = m.noun.dims

    def build(self, room_type: str) -> RequirementPlan:
        self._wall_variants()
        self._share_support()
        self._standing_variants()
        objs: list[ObjectRequirement] = []
        by_name: dict[str, int] = {}
        ms = self.mentions
        for i, m in enumerate(ms):
            if m.noun is None:
                continue
            if m.negated:
                self.notes.append(f"left out as the text asks: no {m.desc or m.name}")
                continue
            existing = by_name.get(m.name)
            if existing is not None and m.definite and m.attrs:
                same = [o.id for o in objs if o.name == objs[existing].name and set(m.attrs) <= set(o.attributes)]
                existing = same[-1] if same else existing
            if existing is None and (m.definite or m.each or (m.is_target and not m.indefinite)) \
                    and not m.explicit_count:
                existing = _refers_to(m, objs, ms)
            if existing is not None and (m.definite or m.each) and not m.explicit_count:
                m.obj = existing
                continue
            if existing is not None and m.is_target and not m.explicit_count and m.kind != "small" \
                    and not m.indefinite:
                m.obj = existing
                continue
            amount = max(1, min(MAX_AMOUNT, m.amount * m.multiplier))
            if max(m.requested, m.amount * m.multiplier) > MAX_AMOUNT:
                self.notes.append(f"{m.desc or m.name}: {max(m.requested, m.amount * m.multiplier)} requested, "
                                  f"capped at {MAX_AMOUNT}")
            rid = len(objs)
            name = m.name
            if name == "table" and room_type in ("dining room", "kitchen") and m.words[-1] in ("table", "tables"):
                name = "dining_table"  # a plain table in a dining room is a dining table
            # two different nouns for one category ("a vanity with two sinks") stay apart under the text's noun
            if existing is not None and objs[existing].description.split()[-1:] != m.words[-1:]:
                head = cats.singular(m.words[-1])
                if cats.normalize(head) != cats.normalize(m.name) and head not in by_name:
                    name = head
            objs.append(ObjectRequirement(id=rid, name=name, kind=m.noun.kind, amount=amount,
                                          dimensions=m.dims,
                                          description=m.desc, attributes=m.attrs))
            m.obj = rid
            by_name.setdefault(m.name, rid)
            by_name.setdefault(name, rid)
        self._parents(objs)
        objs = _split_synonyms(objs)
        rels = self._relations(objs)
        if not objs:
            self.notes.append("no objects recognised in the description")
        return RequirementPlan(room_type=room_type, objects=objs, relations=rels, notes=self.notes)

    def _host_of(self, i: int) -> int | None:
        """Mention index of the furniture a small mention sits on."""
        ms = self.mentions
        m = ms[i]
        for r in self.rels:
            if r.subject == i and r.relation == "on_top" and r.target is not None:
                t = ms[r.target]
                if t.noun is not None and (t.kind != "small" or (t.noun.has_surface)):
                    return r.target
                if t.noun is not None and t.kind == "small":
                    return self._host_of(r.target)
        for r in self.rels:
            if r.subject == i and r.target is not None and ms[r.target].kind == "small" and r.target != i:
                return self._host_of(r.target)
            if r.subject == i and r.relation in ("left_of", "right_of") and r.target is not None \
                    and ms[r.target].noun is not None and ms[r.target].noun.has_surface:
                return r.target
        g = m.gov
        seen = set()
        while g is not None and g not in seen:
            seen.add(g)
            gm = ms[g]
            if gm.noun is None:
                host = next((r.target for r in self.rels if r.subject == g and r.target is not None), None)
                if host is None and gm.pseudo == "seat":
                    seats = [k for k, x in enumerate(ms) if x.noun and x.noun.name in lx.SEATING]
                    host = next((r.target for r in self.rels if r.subject in seats and r.target is not None
                                 and ms[r.target].noun is not None and ms[r.target].noun.has_surface), None)
                if host is None:
                    host = next((r.target for r in self.rels if r.subject == g), None)
                return host
            if gm.kind != "small" or gm.noun.has_surface:
                return g
            g = gm.gov
        for k in range(i - 1, -1, -1):
            x = ms[k]
            if x.noun is not None and x.kind != "small" and x.noun.has_surface and not x.is_target:
                return k
        return None

    def _parents(self, objs: list[ObjectRequirement]) -> None:
        ms = self.mentions
        for i, m in enumerate(ms):
            if m.noun is None or m.kind != "small" or m.obj is None:
                continue
            host = self._host_of(i)
            pid = ms[host].obj if host is not None else None
            if pid is None or pid == m.obj:
                pid = next((o.id for o in objs if o.kind != "small" and _has_surface(o.name)), None)
            if pid is not None and pid != m.obj and objs[m.obj].parent is None:
                objs[m.obj] = objs[m.obj].model_copy(update={"parent": pid})

    def _relations(self, objs: list[ObjectRequirement]) -> list[Relation]:
        ms = self.mentions
        out: list[tuple[int, str, int | None, int | None]] = []

        def add(s, rel, t=None, x=None):
            key = (s, rel, t, x)
            if s is None or key in out:
                return
            if t is not None and t == s and x is None and not (rel == "face_to" and objs[s].amount >= 2):
                return
            out.append(key)

        for r in self.rels:
            s = ms[r.subject].obj
            t = ms[r.target].obj if r.target is not None else None
            x = ms[r.extra].obj if r.extra is not None else None
            if s is None or (r.target is not None and t is None):
                continue
            so = objs[s]
            rel = r.relation
            if rel == "against_wall" and so.kind == "wall":
                rel = "on_wall"
            if rel == "on_top" and so.kind not in ("small", "wall") and t is not None:
                if objs[t].kind == "floor" and so.name in ("rug", "play_mat"):
                    rel = "under"
                else:
                    continue  # "a bed in the bedroom", "a sofa in blue velvet"
            if so.kind == "small" and rel in ("left_of", "right_of", "middle_of", "side_of") and t is not None \
                    and objs[t].kind != "small":
                rel = "on_top"
            if so.kind == "small" and rel in ("under",) and t is not None and objs[t].kind != "small":
                continue
            if so.kind == "small" and rel == "on_top" and so.parent is not None and t != so.parent:
                continue  # one support per small object: its parent
            add(s, rel, t, x)
            if rel == "in_front_of" and t is not None and so.name in lx.SEATING and objs[t].name in lx.TABLES:
                add(s, "face_to", t)
        # seating attached to a table: one seat faces it, several sit next to it
        for i, m in enumerate(ms):
            if m.obj is None or m.gov is None or ms[m.gov].obj is None:
                continue
            s, t = m.obj, ms[m.gov].obj
            if objs[s].name in lx.SEATING and objs[t].name in lx.TABLES and s != t \
                    and not any(o[0] == s and o[2] == t for o in out):
                per = max(1, m.amount)
                add(s, "face_to" if per == 1 else "next_to", t)
        # definitional relations of the support levels
        for o in objs:
            if o.kind == "small" and o.parent is not None:
                add(o.id, "on_top", o.parent)
            elif o.kind == "wall" and not any(r[0] == o.id and r[1] == "on_top" for r in out):
                add(o.id, "on_wall")
            elif o.kind == "ceiling":
                add(o.id, "hang_from_ceiling")
        return [Relation(subject=s, relation=rel, target=t, extra_target=x) for (s, rel, t, x) in out]


def _refers_to(m: Mention, objs: list[ObjectRequirement], ms: list[Mention]) -> int | None:
    """An earlier object a definite mention names by its head noun or a broader category ("the sofa")."""
    head = cats.singular(m.words[-1])
    for o in objs:
        if o.kind == "small" and m.kind != "small":
            continue
        c = cats.find(o.name)
        chain = set()
        while c is not None and c.name not in chain:
            chain.add(c.name)
            c = cats.find(c.parent) if c.parent else None
        words = o.description.split()
        if m.name in chain or (words and cats.singular(words[-1]) == head):
            return o.id
    return None


def _split_synonyms(objs: list[ObjectRequirement]) -> list[ObjectRequirement]:
    """Objects of one category named by different nouns ("a vanity with two sinks") keep the text's nouns."""
    heads: dict[str, set[str]] = {}
    for o in objs:
        words = o.description.split()
        if words:
            heads.setdefault(o.name, set()).add(cats.singular(words[-1]))
    out = []
    for o in objs:
        words = o.description.split()
        if len(heads.get(o.name, ())) > 1 and words:
            head = cats.singular(words[-1])
            if head != o.name.replace("_", " ") and head.isalpha() and head not in lx.STRUCTURE_NOUNS \
                    and cats.lookup(head)[0] is not None and cats.lookup(head)[0].name == o.name \
                    and not any(p.name == head for p in objs):
                o = o.model_copy(update={"name": head})
        out.append(o)
    return out


def _has_surface(name: str) -> bool:
    c, _ = cats.lookup(name)
    if c is not None:
        return c.has_surface
    n = _noun_table().get(cats.normalize(name))
    return bool(n and n.has_surface)


def room_type_of(text: str) -> str:
    """The room type named earliest in the text (longest phrase at that position), else the default."""
    t = " " + " ".join(tokenize(text)) + " "
    best = None
    for name, keys in lx.ROOM_TYPES:
        for k in keys:
            for mt in re.finditer(rf"(?<=\s){re.escape(k)}(?=[\s,.;:!?])", t):
                cand = (mt.start(), -len(k), name)
                if best is None or cand < best:
                    best = cand
    if best:
        return best[2]
    other = re.search(r"\s([a-z]+(?:'s)?) (room|area|studio|space)\s", t)
    if other and other.group(1) not in ("a", "an", "the", "this") and other.group(1) not in lx.ATTRIBUTE_WORDS \
            and other.group(1) not in _NON_NOUN:
        return f"{other.group(1)} {other.group(2)}"
    return lx.DEFAULT_ROOM_TYPE


def parse(text: str, room_type: str | None = None) -> RequirementPlan:
    """Decompose a scene description into required objects and relations."""
    p = _Parser(text)
    p.run()
    return p.build(room_type or room_type_of(text))

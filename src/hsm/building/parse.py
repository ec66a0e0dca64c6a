"""Reading a building: the rooms a text names, with counts and qualifiers, and the text of each room.

A text is a building only when it clearly is one (:func:`read_building` returns ``None`` otherwise, and the
text stays a one-room scene exactly as before): it names at least two distinct room types as rooms, or
several rooms of one type ("four exam rooms"), or it starts with a building noun ("an apartment with ...",
"a small clinic").

Each mention of a room is read with the words before it: a count or an article ("two kids bedrooms", "an
attached walk-in closet"), an ordinal ("the second bedroom"), attachment words ("four guest bedrooms with
en-suite bathrooms": one bathroom per bedroom, each opening off its own), and reference phrases ("adjacent to
the bedroom, the bathroom features ..."): the bedroom is then a neighbour, not the subject. The words after a
mention, up to the next one, are that room's contents ("a living room with a sofa", "The kitchen has a
fridge"). A sentence that names no room continues the room before it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

from ..knowledge import KnowledgeBase, current
from ..knowledge.models import BuildingKind
from ..knowledge.words import normalize, phrase_plural
from .models import BuildingRequest, RoomRequest

_SENTENCE = re.compile(r"[^.;!?]+[.;!?]?")
_WORD = re.compile(r"[a-z0-9']+")
_CONTENT_LEAD = re.compile(
    r"^(?:,|and|each|every one|which|that|who|one|all|of them|:|—|-)(?:\s|$)|^(?:each|both) (?:of them )?"
)
_TRAILING = re.compile(r"(?:\s|,|;|:|\band\b|\bor\b|\bplus\b|\bwith\b|\bthen\b|\balso\b)+$")
_DETERMINERS = frozenset({"a", "an", "the", "this", "that", "its", "their", "his", "her", "our", "my", "your"})
_POSSESSIVE = frozenset({"its", "their"})
_BREAK = frozenset(
    {
        "with",
        "and",
        "or",
        "has",
        "have",
        "had",
        "features",
        "feature",
        "contains",
        "holds",
        "is",
        "are",
        "includes",
        "including",
        "plus",
        "to",
        "of",
        "for",
        "in",
        "on",
        "at",
        "by",
        "from",
        "where",
        "while",
        "there",
        "then",
        "also",
        "but",
    }
)


@dataclass
class _Mention:
    """One place the text names a room type."""

    start: int
    """Character offset, in the sentence, of the first word read with it (its article, count, qualifier)."""
    name_start: int
    end: int
    room_type: str
    plural: bool
    count: int | None = None
    ordinal: int | None = None
    definite: bool = False
    possessive: bool = False
    attached: bool = False
    each: bool = False
    """"each exam room": every room of the type named so far."""
    reference: bool = False
    modifier: bool = False
    """"a two-bedroom flat": it says what the building holds, it is not a room of its own."""
    zone: bool = False
    """Named by a zone noun ("a reading corner", "a play area"): a room of a building, but in a text about one room
    a part of it, so it never makes a text a building by itself."""
    qualifier: list[str] = field(default_factory=list)
    rooms: list[int] = field(default_factory=list)
    """Indexes of the rooms it stands for."""


@dataclass
class _Room:
    room_type: str
    qualifier: str = ""
    attached_to: int | None = None
    contents: list[str] = field(default_factory=list)
    named: bool = True


def _aliases(kb: KnowledgeBase) -> list[tuple[str, str, bool]]:
    """Every room name ``(alias, room type, plural)``, longest first, without those that also name an object."""
    out: dict[str, tuple[str, bool]] = {}
    for r in kb.rooms.values():
        for n in (r.name, *r.synonyms):
            a = normalize(n)
            out.setdefault(a, (r.name, False))
            p = normalize(phrase_plural(a))
            if p != a:
                out.setdefault(p, (r.name, True))
    ambiguous = kb.ambiguous_room_aliases
    return sorted(((a, t, pl) for a, (t, pl) in out.items() if a not in ambiguous), key=lambda x: (-len(x[0]), x[0]))


def _prepared(sentence: str) -> str:
    """The sentence in lower case with hyphens as spaces, character for character (offsets are kept)."""
    return sentence.lower().replace("-", " ").replace("’", "'")


@lru_cache(maxsize=8192)
def _alias_regex(alias: str) -> re.Pattern[str]:
    """A room name as a whole-word pattern (any whitespace between its words)."""
    return re.compile(r"(?<![a-z0-9'])" + r"\s+".join(map(re.escape, alias.split())) + r"(?![a-z0-9'])")


_PATTERNS: dict[int, list[tuple[str, str, bool, tuple[str, ...]]]] = {}


def _patterns(kb: KnowledgeBase) -> list[tuple[str, str, bool, tuple[str, ...]]]:
    """``(alias, room type, plural, alias words)``, longest first; each alias compiled only where it may match."""
    key = id(kb)
    if key not in _PATTERNS:
        _PATTERNS[key] = [(a, t, pl, tuple(a.split())) for a, t, pl in _aliases(kb)]
    return _PATTERNS[key]


def _find_names(kb: KnowledgeBase, s: str) -> list[tuple[int, int, str, bool]]:
    """Room names in a prepared sentence: ``(start, end, room type, plural)``, longest first where they
    overlap; a one-word name inside an object's name ("a kitchen island") is not a room."""
    taken: list[tuple[int, int]] = []
    found = []
    words = s.split()
    for alias, rtype, plural, alias_words in _patterns(kb):
        if not all(w in s for w in alias_words):  # each word is matched literally: it must be in the sentence
            continue
        for m in _alias_regex(alias).finditer(s):
            if any(m.start() < e and b < m.end() for b, e in taken):
                continue
            if " " not in alias:
                i = len(s[: m.start()].split())
                clean = [re.sub(r"[^a-z0-9']", "", w) for w in words]
                if i < len(clean) and kb.in_object_name(clean, i):
                    continue
            taken.append((m.start(), m.end()))
            found.append((m.start(), m.end(), rtype, plural))
    return sorted(found)


def _read_before(kb: KnowledgeBase, s: str, lo: int, start: int, m: _Mention) -> None:
    """Read the words between ``lo`` and the room's name at ``start``: article, count, ordinal, qualifiers,
    attachment words and a reference phrase before them."""
    rules = kb.buildings
    numbers = kb.lexicon.numerals
    cut = max(s.rfind(c, lo, start) for c in ",;:(")
    lo = max(lo, cut + 1)
    seg = s[lo:start]
    words = [(w.group(), lo + w.start()) for w in _WORD.finditer(seg)]
    attach = sorted((a.replace("-", " ").split() for a in rules.attach_words), key=len, reverse=True)
    k = len(words)
    first = start
    qual: list[str] = []
    # read backwards: qualifiers, then a count or an ordinal, then an article (and attachment words anywhere)
    stage = 0
    while k > 0:
        w, pos = words[k - 1]
        hit = next((a for a in attach if len(a) <= k and [x for x, _ in words[k - len(a) : k]] == a), None)
        if hit is not None:
            m.attached = True
            if hit[0] in _POSSESSIVE:
                m.possessive = True
            k -= len(hit)
            first = words[k][1]
            continue
        if w in ("each", "every", "all"):
            m.each = True
            stage = 2
        elif w in rules.ordinals and stage < 2:
            m.ordinal = rules.ordinals[w]
            stage = 2
        elif (w in numbers or w.isdigit()) and stage < 2:
            if w not in ("a", "an"):
                m.count = int(w) if w.isdigit() else numbers[w]
                stage = 2
            else:
                m.definite = False
                k -= 1
                first = pos
                break
        elif w in _DETERMINERS:
            m.definite = w not in ("a", "an")
            m.possessive = w in _POSSESSIVE
            k -= 1
            first = pos
            break
        elif w in _BREAK or w in kb.lexicon.number_words or stage >= 2:
            break
        else:
            qual.insert(0, w)
        k -= 1
        first = pos
    m.start = first
    m.qualifier = [q for q in qual if q not in ("each", "every", "other")]
    before = " ".join(x for x, _ in words[:k])
    for phrase in sorted(rules.reference_phrases, key=len, reverse=True):
        if before == phrase or before.endswith(" " + phrase):
            m.reference = True
            m.start = lo + seg.rfind(phrase.split()[0]) if phrase.split()[0] in seg else m.start
            break


def _merged_names(kb: KnowledgeBase, s: str) -> list[tuple[int, int, str, bool, bool]]:
    """Room names, a name right before another read as one with it ("an en-suite bathroom", "a basement home
    gym": the head decides, but a home's room in an institution is the institution's); the last flag says the
    first of such names was an attachment word ("en suite")."""
    attach = {a.replace("-", " ") for a in kb.buildings.attach_words}
    found = _find_names(kb, s)
    # a building noun that is a room's name too ("a clinic") is the building; one inside a longer room name ("a
    # hotel lobby") is that room's
    nouns = [
        (a, b)
        for a, b, _ in _building_nouns(kb, s)
        if not any(n[0] <= a and b <= n[1] and n[1] - n[0] > b - a for n in found)
    ]
    names = [n for n in found if not any(a <= n[0] and n[1] <= b for a, b in nouns)]
    out: list[tuple[int, int, str, bool, bool]] = []
    for a, b, rtype, plural in names:
        if out and not s[out[-1][1] : a].strip():
            pa, _pb, ptype, _pp, patt = out[-1]
            keep = ptype if (kb.rooms[rtype].domain == "home" and kb.rooms[ptype].domain != "home") else rtype
            out[-1] = (pa, b, keep, plural, patt or " ".join(s[pa:_pb].split()) in attach)
            continue
        out.append((a, b, rtype, plural, False))
    return out


def _mentions(kb: KnowledgeBase, s: str) -> list[_Mention]:
    out: list[_Mention] = []
    lo = 0
    noun_starts = {a for a, _b, _k in _building_nouns(kb, s)}
    zones = set(kb.lexicon.container_nouns)
    for a, b, rtype, plural, attached in _merged_names(kb, s):
        m = _Mention(start=a, name_start=a, end=b, room_type=rtype, plural=plural, zone=s[a:b].split()[-1] in zones)
        _read_before(kb, s, lo, a, m)
        m.attached = m.attached or attached
        m.modifier = (b + len(s[b:]) - len(s[b:].lstrip())) in noun_starts
        out.append(m)
        lo = b
    return out


def _building_nouns(kb: KnowledgeBase, s: str) -> list[tuple[int, int, BuildingKind]]:
    out: list[tuple[int, int, BuildingKind]] = []
    for kind in kb.buildings.kinds:
        for noun in kind.nouns:
            for form in {noun, phrase_plural(noun)}:
                pat = r"(?<![a-z0-9'])" + r"\s+".join(map(re.escape, _prepared(form).split())) + r"(?![a-z0-9'])"
                out.extend((m.start(), m.end(), kind) for m in re.finditer(pat, s))
    return sorted(out, key=lambda x: (x[0], -x[1]))


def _leading_kind(kb: KnowledgeBase, s: str, mentions: list[_Mention]) -> BuildingKind | None:
    """The building the first sentence names before any room, not as a modifier ("an apartment kitchen")."""
    first = min((m.name_start for m in mentions), default=len(s))
    for a, b, kind in _building_nouns(kb, s):
        if a >= first or any(a < m.end and m.name_start < b for m in mentions):
            continue
        rest = s[b:].lstrip()
        if any(m.name_start == b + (len(s[b:]) - len(rest)) for m in mentions):
            continue  # "an apartment kitchen": a modifier of the room
        return kind
    return None


def is_building(text: str, kb: KnowledgeBase | None = None) -> bool:
    """Whether ``text`` describes a building rather than one room (conservative)."""
    return read_building(text, kb) is not None


def read_building(text: str, kb: KnowledgeBase | None = None) -> BuildingRequest | None:
    """The building ``text`` describes, or ``None`` when it is a one-room text."""
    kb = kb or current()
    sentences = [x.group() for x in _SENTENCE.finditer(text) if x.group().strip()]
    if not sentences:
        return None
    parsed = [(sent, _prepared(sent), _mentions(kb, _prepared(sent))) for sent in sentences]
    first_s, first_m = parsed[0][1], parsed[0][2]
    kind = _leading_kind(kb, first_s, first_m)
    subjects = [m for _, _, ms in parsed for m in ms if not (m.reference or m.zone)]
    # without a building noun, only rooms named with their own article or count make it a building: "an open
    # kitchen and dining area" is one room, and so is a classroom with a reading corner
    types = {
        m.room_type
        for _, s, ms in parsed
        for m in ms
        if (m.start < m.name_start or m.count or m.ordinal) and not (m.modifier or m.zone)
    }
    several = any((m.count or 0) >= 2 or (m.plural and m.count is None and not m.definite) for m in subjects)
    if kind is None and len(types) < 2 and not several:
        return None
    if kind is None:
        kind = _kind_of_rooms(kb, types)
    return _assemble(kb, text, parsed, kind)


def _kind_of_rooms(kb: KnowledgeBase, types: set[str]) -> BuildingKind:
    for k in kb.buildings.kinds:
        if types & set(k.marker_rooms):
            return k
    return kb.buildings.kinds[0]


def _assemble(
    kb: KnowledgeBase, text: str, parsed: list[tuple[str, str, list[_Mention]]], kind: BuildingKind
) -> BuildingRequest:
    rooms: list[_Room] = []
    notes: list[str] = []
    adjacent: list[tuple[int, int]] = []
    focus: list[int] = []
    last_hosts: list[int] = []
    at_least: dict[str, int] = {}
    for sent, s, ms_all in parsed:
        for m in ms_all:
            m.room_type = kind.room_map.get(m.room_type, m.room_type)
            if m.modifier:
                at_least[m.room_type] = max(at_least.get(m.room_type, 0), m.count or 1)
        ms = [m for m in ms_all if not m.modifier]
        subject_rooms: list[int] = []
        for i, m in enumerate(ms):
            m.rooms = _resolve(kb, m, rooms, last_hosts, ms[i - 1] if i else None)
            if not m.reference:
                subject_rooms.extend(m.rooms)
                if m.rooms and not m.attached:
                    last_hosts = m.rooms
        for i, m in enumerate(ms):
            if m.reference:
                # "a kitchen next to the dining room": the room before; "adjacent to the bedroom, the bathroom":
                # the one after
                near = (
                    ms[i - 1]
                    if i and not ms[i - 1].reference
                    else next((x for x in ms[i + 1 :] if not x.reference), None)
                )
                if near is not None:
                    adjacent.extend((r, t) for r in m.rooms for t in near.rooms if r != t)
        for i, m in enumerate(ms):
            nxt = ms[i + 1].start if i + 1 < len(ms) else len(s)
            content = _content(sent[m.end : nxt])
            if content and not m.reference:
                for r in m.rooms:
                    rooms[r].contents.append(content)
        if not ms and focus and (pick := _ordinal_pick(kb, s, rooms, focus)) is not None:
            rooms[pick[0]].contents.append(pick[1])
        elif not ms and focus:
            content = sent.strip().rstrip(".;!?").strip()
            if content and not _names_building(kb, s):
                for r in focus:
                    rooms[r].contents.append(content)
        if subject_rooms:
            focus = subject_rooms
    for rtype, n in at_least.items():  # "a three-bedroom house" that names fewer bedrooms
        have = sum(r.room_type == rtype for r in rooms)
        rooms.extend(_Room(room_type=rtype) for _ in range(n - have))
    if not rooms:
        rooms = [_Room(room_type=t, named=False) for t in kind.default_rooms]
        notes.append(f"the text names no room: a {kind.name} gets {', '.join(kind.default_rooms)}")
    rules = kb.buildings
    if len(rooms) >= kind.corridor_from and not any(rules.rule(r.room_type).circulation for r in rooms):
        rooms.append(_Room(room_type=kind.corridor, named=False))
        notes.append(
            f"a {kind.corridor} joins the {len(rooms) - 1} rooms (a {kind.name} of {kind.corridor_from} "
            f"rooms or more gets one)"
        )
    ids = _ids(rooms)
    reqs = [
        RoomRequest(
            id=ids[k],
            room_type=r.room_type,
            text=_room_text(kb, r),
            qualifier=r.qualifier,
            attached_to=ids[r.attached_to] if r.attached_to is not None else None,
            named=r.named,
        )
        for k, r in enumerate(rooms)
    ]
    pairs = sorted({(min(ids[a], ids[b]), max(ids[a], ids[b])) for a, b in adjacent})
    return BuildingRequest(kind=kind.name, text=text, rooms=reqs, adjacent=pairs, notes=notes)


def _ordinal_pick(kb: KnowledgeBase, s: str, rooms: list[_Room], focus: list[int]) -> tuple[int, str] | None:
    """ "the second has a single bed": the room an ordinal picks among the rooms of the type just named, and
    the rest of the sentence."""
    words = dict(kb.buildings.ordinals, other=2)
    m = re.match(r"\s*(?:and |but |while )?the (\w+)(?: one)?\b(.*)", s)
    if not m or m.group(1) not in words:
        return None
    kind = rooms[focus[-1]].room_type
    same = [k for k, r in enumerate(rooms) if r.room_type == kind]
    k = words[m.group(1)]
    if not same or k > len(same):
        return None
    content = _content(m.group(2))
    return (same[k - 1] if k > 0 else same[-1], content) if content else None


def _names_building(kb: KnowledgeBase, s: str) -> bool:
    return bool(_building_nouns(kb, s))


def _resolve(kb: KnowledgeBase, m: _Mention, rooms: list[_Room], hosts: list[int], prev: _Mention | None) -> list[int]:
    """The rooms a mention stands for: existing ones it refers to, or new ones it adds."""
    same = [k for k, r in enumerate(rooms) if r.room_type == m.room_type]
    qual = " ".join(m.qualifier)
    if m.ordinal is not None:
        k = m.ordinal - 1 if m.ordinal > 0 else len(same) - 1
        while len(same) <= max(k, 0):
            rooms.append(_Room(room_type=m.room_type, qualifier=qual))
            same.append(len(rooms) - 1)
        return [same[k]]
    attach_ok = set(kb.buildings.rule(m.room_type).attach_to)
    host_pool = [h for h in hosts if rooms[h].room_type in attach_ok] or hosts
    if m.possessive and host_pool:
        own = [k for k in same if rooms[k].attached_to in host_pool]
        if own:
            return own
        free = [k for k in same if rooms[k].attached_to is None]
        if free and len(host_pool) == 1:
            # "a bedroom and a bathroom. ... Its bathroom has ...": the bathroom named before, now its own
            rooms[free[-1]].attached_to = host_pool[0]
            return free[-1:]
        m.attached = True
    if m.each and same:
        return same
    if m.reference or (m.definite and not m.possessive and m.count is None):
        if same:
            return same[-1:] if not m.plural else same
        if m.reference:
            rooms.append(_Room(room_type=m.room_type, qualifier=qual))
            return [len(rooms) - 1]
    attached = m.attached and bool(host_pool)
    if attached:
        n = m.count or (len(host_pool) if m.plural or len(host_pool) > 1 and m.count is None else 1)
        out = []
        for j in range(n):
            rooms.append(_Room(room_type=m.room_type, qualifier=qual, attached_to=host_pool[j % len(host_pool)]))
            out.append(len(rooms) - 1)
        return out
    n = m.count or (2 if m.plural else 1)
    start = len(rooms)
    rooms.extend(_Room(room_type=m.room_type, qualifier=qual) for _ in range(n))
    return list(range(start, start + n))


def _content(segment: str) -> str:
    """The contents a segment after a room's name gives it ("with a sofa"), without the connecting words."""
    t = segment.strip().rstrip(".;!?").strip()
    t = _TRAILING.sub("", t).strip()
    prev = None
    while prev != t:
        prev = t
        t = _CONTENT_LEAD.sub("", t).strip()
        t = re.sub(r"^(?i:and|each|both)\b\s*", "", t).strip()
        t = t.lstrip(",;:").strip()
    if not _WORD.search(t.lower()):
        return ""
    return t


def _ids(rooms: list[_Room]) -> list[str]:
    slugs = [re.sub(r"[^a-z0-9]+", "_", r.room_type.lower()).strip("_") or "room" for r in rooms]
    total: dict[str, int] = {}
    for sl in slugs:
        total[sl] = total.get(sl, 0) + 1
    seen: dict[str, int] = {}
    out = []
    for sl in slugs:
        seen[sl] = seen.get(sl, 0) + 1
        out.append(sl if total[sl] == 1 else f"{sl}_{seen[sl]}")
    return out


def _room_text(kb: KnowledgeBase, r: _Room) -> str:
    """The room's own description: its type (with qualifiers that keep the type) and its contents."""
    passage = kb.buildings.rule(r.room_type).passage
    if passage and not r.contents:
        return passage[0].upper() + passage[1:] + "."
    name = r.room_type
    if r.qualifier:
        found = kb.find_room(f"a {r.qualifier} {name}")
        if found is not None and found[0] == name:
            name = f"{r.qualifier} {name}"
    article = "An" if name[0] in "aeiou" else "A"
    parts = [f"{article} {name}"]
    for c in r.contents:
        lead = c.split(" ", 1)[0].lower()
        if lead in ("with", "featuring", "containing", "holding", "including", "where", "for", "that", "which"):
            parts[-1] += f" {c}"
        else:
            parts.append(f"The {r.room_type} {c}")
    return ". ".join(p.rstrip(".") for p in parts) + "."

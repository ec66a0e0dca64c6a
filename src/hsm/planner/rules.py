"""Offline rule planner: answers the planner's typed requests from English text.

This first version is a keyword planner: it finds category mentions (with
synonyms and plurals), their counts and a few attributes and relations, and
proposes a rectangular room that fits the furniture.
"""

from __future__ import annotations

import math
import re

from .. import categories as cats
from ..room import Room, rectangle_room
from .schema import ObjectRequirement, Relation, RequirementPlan

NUMBER_WORDS = {
    "a": 1, "an": 1, "one": 1, "single": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
    "seven": 7, "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "pair": 2, "couple": 2,
    "few": 3, "several": 4, "some": 3, "many": 6, "dozen": 12, "both": 2, "multiple": 3,
}

ROOM_TYPES = (
    ("living room", ("living room", "lounge", "family room", "sitting room")),
    ("bedroom", ("bedroom", "guest room", "master room", "dorm")),
    ("kids room", ("kid's room", "kids room", "kids' room", "child's room", "children's room", "nursery",
                   "playroom", "play room")),
    ("dining room", ("dining room", "dining area")),
    ("kitchen", ("kitchen",)),
    ("bathroom", ("bathroom", "restroom", "washroom", "toilet room")),
    ("office", ("office", "study", "workspace", "study room")),
    ("gaming room", ("gaming room", "game room", "games room")),
    ("basement", ("basement", "gym", "home gym")),
    ("den", ("den", "library", "reading room")),
)

ATTRIBUTE_WORDS = (
    "small", "large", "big", "tall", "short", "low", "high", "long", "wide", "narrow", "round", "square",
    "rectangular", "oval", "circular", "l-shaped", "wooden", "wood", "metal", "glass", "leather", "fabric",
    "velvet", "marble", "plastic", "wicker", "white", "black", "grey", "gray", "brown", "red", "blue", "green",
    "yellow", "beige", "pink", "purple", "orange", "modern", "vintage", "rustic", "minimalist", "cozy",
    "single", "double", "queen", "king", "three-seat", "two-seat", "3-seat", "2-seat", "open", "empty",
)

_TOKEN = re.compile(r"[a-z0-9]+(?:[-'][a-z0-9]+)*")


def _room_type(text: str) -> str:
    t = text.lower()
    for name, keys in ROOM_TYPES:
        if any(re.search(rf"\b{re.escape(k)}\b", t) for k in keys):
            return name
    return "living room"


def _find_mentions(tokens: list[str]) -> list[tuple[int, int, cats.Category]]:
    """Non-overlapping category mentions ``(start, end, category)``, longest phrase first."""
    taken = [False] * len(tokens)
    found = []
    for n in (4, 3, 2, 1):
        for i in range(len(tokens) - n + 1):
            if any(taken[i:i + n]):
                continue
            phrase = " ".join(tokens[i:i + n])
            sing = " ".join(cats.singular(w) for w in tokens[i:i + n])
            table = cats._alias_table()
            name = table.get(phrase) or table.get(sing)
            if name is None:
                continue
            found.append((i, i + n, cats.get(name)))
            for k in range(i, i + n):
                taken[k] = True
    found.sort(key=lambda m: m[0])
    return found


def _count_before(tokens: list[str], start: int, plural: bool) -> int:
    """Count word within the few tokens before a mention ("two large nightstands")."""
    for k in range(start - 1, max(-1, start - 4), -1):
        w = tokens[k]
        if w.isdigit():
            return max(1, min(int(w), 200))
        if w in NUMBER_WORDS:
            n = NUMBER_WORDS[w]
            if w in ("a", "an") and plural:
                continue  # "a few books", "a pair of" handled by the words after
            return n
        if w in ("of", "with", "and", "the", "on", "in", "by") and k < start - 1:
            break
    return 2 if plural else 1


class RulePlanner:
    """Keyword planner (offline default)."""

    name = "rules"

    def decompose(self, text: str) -> RequirementPlan:
        room_type = _room_type(text)
        objects: list[ObjectRequirement] = []
        relations: list[Relation] = []
        by_cat: dict[str, int] = {}
        for sentence in re.split(r"[.;!?]\s*", text.lower()):
            tokens = _TOKEN.findall(sentence)
            mentions = _find_mentions(tokens)
            last_furniture: int | None = None
            for (s, e, cat) in mentions:
                plural = tokens[e - 1] != cats.singular(tokens[e - 1])
                amount = _count_before(tokens, s, plural)
                attrs = [w for w in tokens[max(0, s - 3):s] if w in ATTRIBUTE_WORDS]
                if cat.name in by_cat and cat.kind != "small":
                    # a second mention of the same furniture refers to the first one
                    rid = by_cat[cat.name]
                else:
                    rid = len(objects)
                    parent = None
                    if cat.kind == "small":
                        parent = last_furniture if last_furniture is not None else _first_surface(objects)
                    objects.append(ObjectRequirement(
                        id=rid, name=cat.name, kind=cat.kind, amount=amount, parent=parent,
                        dimensions=cat.dims, description=" ".join(tokens[max(0, s - 3):e]), attributes=attrs))
                    by_cat.setdefault(cat.name, rid)
                if cat.kind != "small" and cat.has_surface:
                    last_furniture = rid
                window = " ".join(tokens[e:e + 4])
                if "against the wall" in window or "against a wall" in window:
                    relations.append(Relation(subject=rid, relation="against_wall"))
        return RequirementPlan(room_type=room_type, objects=objects, relations=relations)

    def room_boundary(self, text: str, plan: RequirementPlan, seed: int) -> Room:
        """A rectangle whose area is ~3× the furniture footprint, at least 3 × 3 m."""
        footprint = sum(o.dimensions[0] * o.dimensions[2] * o.amount for o in plan.objects
                        if o.kind == "floor" and o.name not in ("rug", "play_mat"))
        t = text.lower()
        scale = 0.8 if re.search(r"\b(small|tiny|compact|cozy)\b", t) else 1.25 if re.search(
            r"\b(large|big|spacious|huge)\b", t) else 1.0
        area = max(9.0, 3.2 * footprint) * scale
        longest = max((max(o.dimensions[0], o.dimensions[2]) for o in plan.objects if o.kind == "floor"),
                       default=2.0)
        width = max(3.0, longest + 1.2, math.sqrt(area * 1.25))
        depth = max(2.6, area / width)
        width, depth = round(width * 10) / 10, round(depth * 10) / 10
        return rectangle_room(width, depth, height=2.7, room_type=plan.room_type, door_wall=3, windows=1)


def _first_surface(objects: list[ObjectRequirement]) -> int | None:
    for o in objects:
        if o.kind != "small" and cats.get(o.name).has_surface:
            return o.id
    return None

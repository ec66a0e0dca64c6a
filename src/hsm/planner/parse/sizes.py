"""The room size a text states, in every common spelling: sides, an area or a width.

>>> stated_size("A 4m x 5m bedroom").dims
(5.0, 4.0)
>>> stated_size("a 12 ft by 15 ft living room").dims
(4.57, 3.66)
>>> stated_size("an office of 20 square metres").area
20.0
>>> stated_size("a 3.5-metre-wide hall").width
3.5

Sides are ``A x B``, ``A by B``, ``A × B`` with a unit after either number or both ("4m x 5m", "4 x 5 m",
"6 x 8m", "4 by 5 metres", "12 ft by 15 ft", "9 metres by 7 metres"), or "12 metres long and 8 metres wide".
Areas are square metres ("20 square metres", "20 sq m", "20 sqm", "20 m2", "20 m²") or square feet ("200
square feet", "200 sq ft", "200 ft²"). A width is "a 3.5-metre-wide hall" or "3.5 m wide" right after a
room word. A size followed by an object's name ("a 2 x 3 m rug") is that object's, not the room's.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

FOOT = 0.3048

_M = r"(?:m|meters?|metres?|mtrs?)"
_FT = r"(?:ft|feet|foot|')"
_UNIT = rf"(?:{_M}|{_FT})"
_NUM = r"(\d+(?:\.\d+)?)"
_SIDES = re.compile(
    rf"(?<![\d.]){_NUM}\s*-?({_UNIT})?\.?\s*(?:x|by|×|\*)\s*{_NUM}\s*-?({_UNIT})?(?![a-z0-9])", re.IGNORECASE
)
_LONG_WIDE = re.compile(
    rf"{_NUM}\s*-?({_UNIT})\s*(?:long|in length)\s*(?:and|by|,|x)?\s*{_NUM}\s*-?({_UNIT})\s*(?:wide|in width)",
    re.IGNORECASE,
)
_AREA = re.compile(
    r"(?<![\d.])(\d+(?:\.\d+)?)\s*-?\s*(square\s*met(?:er|re)s?|sq\.?\s*m(?:et(?:er|re)s?)?\b|sqm\b|m2\b|m²|"
    r"square\s*f(?:ee|oo)t|sq\.?\s*f(?:ee|oo)?t\b|sqft\b|ft2\b|ft²)",
    re.IGNORECASE,
)
_WIDE = re.compile(rf"(?<![\d.]){_NUM}\s*-?\s*({_UNIT})\s*-?\s*wide\b", re.IGNORECASE)
_ROOM_BEFORE = re.compile(
    r"\b(?:room|hall|hallway|corridor|space|studio|shop|store|office|gallery|lobby|it|is|of)\s*(?:,\s*)?(?:about|around|roughly|some)?\s*$",
    re.IGNORECASE,
)


@dataclass(frozen=True)
class StatedSize:
    """What the text says of the room's size (metres); one of the three is set."""

    dims: tuple[float, float] | None = None
    """``(long side, short side)``."""
    area: float | None = None
    width: float | None = None
    phrase: str = ""


def _metres(value: str, unit: str | None) -> float:
    v = float(value)
    return v * FOOT if unit and re.fullmatch(_FT, unit, re.IGNORECASE) else v


def _before_object(text: str, end: int, objects: frozenset[str]) -> bool:
    """The words right after a size name an object ("a 2 x 3 m rug"): the size is that object's."""
    words = re.findall(r"[a-z][a-z-]*", text[end : end + 40].lower())[:3]
    for w in words:
        if w in objects:
            return True
        if w not in ("wool", "persian", "large", "small", "big", "long", "wide", "oak", "glass", "wooden"):
            return False
    return False


def stated_size(text: str, objects: frozenset[str] = frozenset()) -> StatedSize | None:
    """The room's size as ``text`` states it, else ``None``. ``objects``: object words (singular and plural) that
    make a size before them the object's own."""
    t = text.replace("×", " x ")
    m = _LONG_WIDE.search(t)
    if m:
        a, b = _metres(m.group(1), m.group(2)), _metres(m.group(3), m.group(4))
        if 1.0 <= min(a, b) and max(a, b) <= 60:
            return StatedSize(dims=(round(max(a, b), 2), round(min(a, b), 2)), phrase=m.group(0))
    for m in _SIDES.finditer(t):
        u1, u2 = m.group(2), m.group(4)
        if not (u1 or u2):
            continue
        unit1, unit2 = u1 or u2, u2 or u1
        a, b = _metres(m.group(1), unit1), _metres(m.group(3), unit2)
        if not (1.0 <= min(a, b) and max(a, b) <= 60) or _before_object(t, m.end(), objects):
            continue
        return StatedSize(dims=(round(max(a, b), 2), round(min(a, b), 2)), phrase=m.group(0))
    m = _AREA.search(t)
    if m:
        v = float(m.group(1))
        if "f" in m.group(2).lower():
            v *= FOOT * FOOT
        if 3.0 <= v <= 2000 and not _before_object(t, m.end(), objects):
            return StatedSize(area=round(v, 2), phrase=m.group(0))
    for m in _WIDE.finditer(t):
        hyphenated = "-" in m.group(0)
        if not hyphenated and not _ROOM_BEFORE.search(t[: m.start()]):
            continue
        if hyphenated and _before_object(t, m.end(), objects):
            continue
        v = _metres(m.group(1), m.group(2))
        if 1.0 <= v <= 60:
            return StatedSize(width=round(v, 2), phrase=m.group(0))
    return None

"""Relation phrases as the parser reads them off a dependency path.

A path is the words from a preposition (or a verb) to the noun it governs, with the
structure nouns in between ("in front of", "on each long side of", "to the left of").
Determiners are dropped; quantifiers ("each", "both", "one") and side words ("long",
"short") are kept. The phrases themselves are :mod:`hsm.relations`' vocabulary; this module holds the words of
the path that are not relation phrases.
"""

from __future__ import annotations

STRUCTURE_NOUNS = frozenset(
    {
        "front",
        "back",
        "left",
        "right",
        "side",
        "sides",
        "top",
        "middle",
        "center",
        "centre",
        "end",
        "ends",
        "foot",
        "head",
        "edge",
        "rear",
        "base",
        "bottom",
        "underside",
    }
)
"""Nouns inside a relation phrase ("in *front* of", "on each *side* of")."""

ROOM_NOUNS = {
    "wall": "wall",
    "walls": "wall",
    "corner": "corner",
    "corners": "corner",
    "window": "window",
    "windows": "window",
    "windowsill": "window",
    "door": "door",
    "doors": "door",
    "doorway": "door",
    "entrance": "door",
    "entry": "door",
    "ceiling": "ceiling",
    "room": "room",
    "space": "room",
    "floor": "floor",
    "area": "room",
}
"""Nouns of the room itself, the targets of room relations."""

KEEP_IN_PATH = frozenset(
    {"each", "either", "both", "one", "other", "long", "short", "opposite", "far", "near", "very", "own", "same"}
)

"""English word forms used to index the knowledge base: normalising, singular and plural.

These are small deterministic rules for household and shop nouns; a noun the rules get
wrong can list its irregular plural in the knowledge base (``plurals``).
"""

from __future__ import annotations

import re
import unicodedata
from functools import lru_cache

_NUMBER_SUFFIX = re.compile(r"[_\s-]*\d+$")

IRREGULAR_SINGULAR = {
    "shelves": "shelf",
    "knives": "knife",
    "leaves": "leaf",
    "people": "person",
    "mice": "mouse",
    "children": "child",
    "cacti": "cactus",
    "dishes": "dish",
    "benches": "bench",
    "couches": "couch",
    "glasses": "glass",
    "boxes": "box",
    "cubbies": "cubby",
    "wardrobes": "wardrobe",
    "sconces": "sconce",
    "vases": "vase",
    "series": "series",
    "species": "species",
    "bookcases": "bookcase",
    "mattresses": "mattress",
    "wolves": "wolf",
    "halves": "half",
    "loaves": "loaf",
    "scarves": "scarf",
    "men": "man",
    "women": "woman",
    "feet": "foot",
    "teeth": "tooth",
    "geese": "goose",
    "dice": "die",
    "chassis": "chassis",
    "canvases": "canvas",
    "buses": "bus",
    "lenses": "lens",
    "atlases": "atlas",
    "easels": "easel",
    "hoses": "hose",
    "cases": "case",
    "bases": "base",
    "sinks": "sink",
    "radios": "radio",
    "pianos": "piano",
    "stereos": "stereo",
    "tomatoes": "tomato",
    "potatoes": "potato",
    "heroes": "hero",
    "cargoes": "cargo",
    "dominoes": "domino",
    "trophies": "trophy",
    "shoes": "shoe",
    "tortoises": "tortoise",
    "blouses": "blouse",
    "horses": "horse",
    "houses": "house",
    "purses": "purse",
    "nurses": "nurse",
    "clothes": "clothes",
    "pants": "pants",
    "scissors": "scissors",
    "headphones": "headphones",
    "earphones": "earphones",
    "binoculars": "binoculars",
    "tongs": "tongs",
    "pliers": "pliers",
    "goggles": "goggles",
    "dumbbells": "dumbbell",
    "briefs": "brief",
    "chefs": "chef",
    "roofs": "roof",
    "cliffs": "cliff",
    "giraffes": "giraffe",
}
_UNCOUNTABLE_S = ("ss", "us", "is", "ics")


@lru_cache(maxsize=1 << 16)  # a pure function of a string, called for every name and phrase
def fold(text: str) -> str:
    """Lower case, curly quotes and dashes made plain, accents removed ("Café" -> "cafe")."""
    t = text.lower().replace("’", "'").replace("–", "-").replace("—", "-")
    return "".join(ch for ch in unicodedata.normalize("NFKD", t) if not unicodedata.combining(ch))


@lru_cache(maxsize=1 << 16)  # a pure function of a string, called for every name and phrase
def normalize(text: str) -> str:
    """Folded, single-spaced, ``_`` as space, hyphens between words as spaces, a trailing index removed.

    >>> normalize("Coffee_Table_2")
    'coffee table'
    """
    t = _NUMBER_SUFFIX.sub("", fold(text).strip())
    t = re.sub(r"(?<=[a-z])-(?=[a-z])", " ", t)
    return re.sub(r"[\s_]+", " ", t).strip()


@lru_cache(maxsize=1 << 16)  # a pure function of a string, called for every name and phrase
def singular(word: str) -> str:
    """English singular of one lower-case word.

    >>> singular("bookshelves"), singular("benches"), singular("glass")
    ('bookshelf', 'bench', 'glass')
    """
    w = word
    if w in IRREGULAR_SINGULAR:
        return IRREGULAR_SINGULAR[w]
    if len(w) > 4 and w.endswith("ves") and w[-4] in "lr":
        return w[:-3] + "f"
    if len(w) > 3 and w.endswith("ies"):
        return w[:-3] + "y"
    if len(w) > 3 and w.endswith(("ches", "shes", "sses", "xes", "zzes")):
        return w[:-2]
    if len(w) > 2 and w.endswith("s") and not w.endswith(_UNCOUNTABLE_S):
        return w[:-1]
    return w


_IRREGULAR_PLURAL = {v: k for k, v in IRREGULAR_SINGULAR.items() if k != v}


def plural(word: str) -> str:
    """English plural of one lower-case word.

    >>> plural("shelf"), plural("bench"), plural("toy"), plural("shelving")
    ('shelves', 'benches', 'toys', 'shelvings')
    """
    w = word
    if w in _IRREGULAR_PLURAL:
        return _IRREGULAR_PLURAL[w]
    if w.endswith(("s", "x", "z", "ch", "sh")):
        return w + "es"
    if len(w) > 1 and w.endswith("y") and w[-2] not in "aeiou":
        return w[:-1] + "ies"
    if w.endswith("f") and w[-2:-1] in ("l", "r"):
        return w[:-1] + "ves"
    return w + "s"


@lru_cache(maxsize=1 << 16)  # a pure function of a string, called for every name and phrase
def phrase_plural(phrase: str) -> str:
    """Plural of a noun phrase: its last word is pluralised ("coffee table" -> "coffee tables").

    A phrase with ``of`` pluralises the word before it ("chest of drawers" -> "chests of drawers").
    """
    words = phrase.split()
    if "of" in words[1:]:
        k = words.index("of") - 1
        return " ".join([*words[:k], plural(words[k]), *words[k + 1 :]])
    return " ".join([*words[:-1], plural(words[-1])])


@lru_cache(maxsize=1 << 16)  # a pure function of a string, called for every name and phrase
def phrase_singular(phrase: str) -> str:
    words = phrase.split()
    if "of" in words[1:]:
        k = words.index("of") - 1
        return " ".join([*words[:k], singular(words[k]), *words[k + 1 :]])
    return " ".join([*words[:-1], singular(words[-1])]) if words else phrase

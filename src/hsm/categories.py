"""The category vocabulary shared by the planner, the asset library and the evaluators.

Each :class:`Category` names what an object is, where it lives (floor, wall,
ceiling or on other furniture), its default size and the synonyms a text may
use for it. :func:`lookup` maps a free-form name (plural, synonym, compound)
to the closest category.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Literal

Kind = Literal["floor", "wall", "ceiling", "small"]


@dataclass(frozen=True)
class Category:
    name: str
    kind: Kind
    dims: tuple[float, float, float]
    """Default ``(width, height, depth)`` in metres."""
    synonyms: tuple[str, ...] = ()
    against_wall: bool = False
    """Usually stands with its back to a wall."""
    parent: str | None = None
    """Broader category (WordNet-like hypernym) used when nothing closer exists."""
    ignore_collision: bool = False
    """Flat floor covering others may stand on (rugs)."""
    has_surface: bool = False
    """Has a usable surface for small objects."""
    tags: tuple[str, ...] = field(default_factory=tuple)


def _c(name: str, kind: Kind, dims: tuple[float, float, float], syn: tuple[str, ...] = (), **kw) -> Category:
    return Category(name, kind, dims, syn, **kw)


CATEGORIES: tuple[Category, ...] = (
    # --- beds and bedroom ---------------------------------------------------
    _c("bed", "floor", (1.6, 1.0, 2.1), ("double bed", "queen bed", "king bed", "single bed", "twin bed"),
       against_wall=True, has_surface=True),
    _c("bunk_bed", "floor", (1.0, 1.7, 2.0), ("bunk bed", "bunkbed", "bunk"), against_wall=True, parent="bed"),
    _c("crib", "floor", (0.75, 0.95, 1.3), ("cot", "baby crib"), against_wall=True, parent="bed"),
    _c("nightstand", "floor", (0.5, 0.55, 0.4), ("night stand", "bedside table", "night table", "bedside cabinet"),
       against_wall=True, has_surface=True, parent="table"),
    _c("dresser", "floor", (1.2, 0.85, 0.5), ("chest of drawers", "drawer chest", "bureau"), against_wall=True,
       has_surface=True, parent="cabinet"),
    _c("wardrobe", "floor", (1.2, 2.0, 0.6), ("closet", "armoire", "clothes cabinet"), against_wall=True,
       parent="cabinet"),
    # --- desks and tables ---------------------------------------------------
    _c("desk", "floor", (1.3, 0.75, 0.65), ("writing desk", "computer desk", "study desk", "work desk"),
       against_wall=True, has_surface=True, parent="table"),
    _c("l_shaped_desk", "floor", (1.6, 0.75, 1.4), ("l-shaped desk", "l shaped desk", "corner desk"),
       against_wall=True, has_surface=True, parent="desk"),
    _c("table", "floor", (1.2, 0.75, 0.8), (), has_surface=True),
    _c("coffee_table", "floor", (1.1, 0.45, 0.6), ("coffee table", "cocktail table"), has_surface=True,
       parent="table"),
    _c("side_table", "floor", (0.5, 0.55, 0.5), ("side table", "end table", "accent table"), has_surface=True,
       parent="table"),
    _c("dining_table", "floor", (1.6, 0.75, 0.9), ("dining table", "kitchen table", "dinner table"),
       has_surface=True, parent="table"),
    _c("console_table", "floor", (1.2, 0.8, 0.35), ("console table", "hall table", "sofa table"),
       against_wall=True, has_surface=True, parent="table"),
    _c("kitchen_island", "floor", (1.8, 0.92, 0.9), ("kitchen island", "island"), has_surface=True,
       parent="counter"),
    _c("counter", "floor", (2.0, 0.92, 0.6), ("kitchen counter", "countertop", "worktop", "kitchen cabinets"),
       against_wall=True, has_surface=True, parent="cabinet"),
    # --- seating -------------------------------------------------------------
    _c("chair", "floor", (0.48, 0.9, 0.52), ("side chair",)),
    _c("dining_chair", "floor", (0.46, 0.92, 0.52), ("dining chair", "kitchen chair"), parent="chair"),
    _c("office_chair", "floor", (0.62, 1.05, 0.62), ("office chair", "desk chair", "swivel chair",
                                                      "computer chair", "gaming chair"), parent="chair"),
    _c("armchair", "floor", (0.85, 0.9, 0.85), ("arm chair", "lounge chair", "accent chair", "club chair",
                                                 "easy chair"), parent="chair"),
    _c("recliner", "floor", (0.9, 1.0, 0.95), ("reclining chair", "lazy boy"), parent="armchair"),
    _c("sofa", "floor", (2.1, 0.85, 0.9), ("couch", "settee", "three-seat sofa", "3-seat sofa", "two-seat sofa"),
       against_wall=True),
    _c("loveseat", "floor", (1.5, 0.85, 0.85), ("love seat", "two-seater", "2-seater"), against_wall=True,
       parent="sofa"),
    _c("sectional_sofa", "floor", (2.6, 0.85, 1.8), ("sectional", "l-shaped sofa", "l shaped sofa",
                                                      "corner sofa", "sectional sofa"), against_wall=True,
       parent="sofa"),
    _c("bench", "floor", (1.2, 0.45, 0.4), ("bench seat",), has_surface=True),
    _c("stool", "floor", (0.4, 0.45, 0.4), ("footstool", "ottoman", "pouf"), parent="chair"),
    _c("bar_stool", "floor", (0.42, 0.75, 0.42), ("bar stool", "counter stool", "barstool"), parent="stool"),
    # --- storage ---------------------------------------------------------------
    _c("cabinet", "floor", (0.8, 0.9, 0.45), ("cupboard", "storage cabinet"), against_wall=True, has_surface=True),
    _c("sideboard", "floor", (1.6, 0.8, 0.45), ("buffet", "credenza", "buffet cabinet"), against_wall=True,
       has_surface=True, parent="cabinet"),
    _c("tv_stand", "floor", (1.6, 0.5, 0.45), ("tv stand", "tv console", "media console", "tv cabinet",
                                                "entertainment center", "media unit", "tv unit"),
       against_wall=True, has_surface=True, parent="cabinet"),
    _c("bookshelf", "floor", (0.9, 1.8, 0.32), ("bookcase", "book shelf", "book case", "shelves", "shelf unit"),
       against_wall=True, has_surface=True, parent="cabinet"),
    _c("shelving_unit", "floor", (1.2, 1.5, 0.4), ("cubby", "cubbies", "cube shelf", "cube storage",
                                                    "storage unit", "shelving"), against_wall=True,
       has_surface=True, parent="bookshelf"),
    _c("filing_cabinet", "floor", (0.45, 1.0, 0.6), ("filing cabinet", "file cabinet"), against_wall=True,
       has_surface=True, parent="cabinet"),
    _c("toy_chest", "floor", (0.9, 0.5, 0.45), ("toy box", "toy chest", "toy storage"), against_wall=True,
       has_surface=True, parent="cabinet"),
    _c("shoe_rack", "floor", (0.8, 0.5, 0.3), ("shoe rack", "shoe cabinet"), against_wall=True, has_surface=True,
       parent="cabinet"),
    _c("coat_rack", "floor", (0.5, 1.8, 0.5), ("coat rack", "coat stand", "hat stand"), against_wall=True),
    _c("towel_rack", "floor", (0.6, 1.0, 0.3), ("towel rack", "towel rail", "towel stand", "towel bar"),
       against_wall=True, has_surface=True),
    # --- bathroom and kitchen appliances -------------------------------------
    _c("bathtub", "floor", (1.7, 0.6, 0.75), ("bath tub", "tub", "bath"), against_wall=True),
    _c("shower", "floor", (0.9, 2.0, 0.9), ("shower stall", "shower cabin"), against_wall=True),
    _c("toilet", "floor", (0.4, 0.78, 0.68), ("wc", "lavatory"), against_wall=True),
    _c("sink", "floor", (0.6, 0.85, 0.48), ("vanity", "washbasin", "wash basin", "basin", "bathroom sink",
                                             "sink vanity"), against_wall=True, has_surface=True),
    _c("refrigerator", "floor", (0.75, 1.8, 0.7), ("fridge", "freezer"), against_wall=True),
    _c("stove", "floor", (0.76, 0.92, 0.65), ("oven", "range", "cooker", "cooktop"), against_wall=True,
       has_surface=True),
    _c("dishwasher", "floor", (0.6, 0.85, 0.6), ("dish washer",), against_wall=True),
    _c("washing_machine", "floor", (0.6, 0.85, 0.6), ("washing machine", "washer", "dryer"), against_wall=True),
    # --- floor misc -----------------------------------------------------------
    _c("rug", "floor", (2.0, 0.004, 1.4), ("carpet", "area rug", "mat"), ignore_collision=True),
    _c("floor_lamp", "floor", (0.4, 1.6, 0.4), ("floor lamp", "standing lamp", "standard lamp"), parent="lamp"),
    _c("plant", "floor", (0.45, 1.1, 0.45), ("potted plant", "house plant", "houseplant", "floor plant", "tree",
                                             "fern", "ficus"), tags=("decor",)),
    _c("piano", "floor", (1.5, 1.2, 0.6), ("upright piano",), against_wall=True, has_surface=True),
    _c("treadmill", "floor", (0.8, 1.4, 1.8), ("running machine",), against_wall=True),
    _c("exercise_bike", "floor", (0.6, 1.2, 1.1), ("exercise bike", "stationary bike", "spin bike"),
       against_wall=True),
    _c("pool_table", "floor", (2.5, 0.8, 1.4), ("pool table", "billiard table", "snooker table"),
       has_surface=True, parent="table"),
    _c("ping_pong_table", "floor", (2.74, 0.76, 1.52), ("ping pong table", "table tennis table"),
       has_surface=True, parent="table"),
    _c("play_mat", "floor", (1.5, 0.004, 1.5), ("play mat", "playmat", "foam mat"), ignore_collision=True,
       parent="rug"),
    _c("play_tent", "floor", (1.0, 1.2, 1.0), ("play tent", "teepee", "tipi")),
    _c("bean_bag", "floor", (0.8, 0.6, 0.8), ("bean bag", "beanbag", "bean bag chair"), parent="chair"),
    _c("trash_can", "floor", (0.3, 0.45, 0.3), ("trash can", "bin", "waste bin", "garbage can", "wastebasket",
                                                 "dustbin")),
    _c("laundry_basket", "floor", (0.45, 0.55, 0.35), ("laundry basket", "hamper", "laundry hamper")),
    _c("easel", "floor", (0.6, 1.6, 0.6), ()),
    _c("radiator", "floor", (0.9, 0.6, 0.12), ("heater",), against_wall=True),
    # --- wall -------------------------------------------------------------------
    _c("painting", "wall", (0.9, 0.6, 0.04), ("picture", "artwork", "art", "canvas", "wall art", "print"),
       tags=("decor",)),
    _c("poster", "wall", (0.6, 0.9, 0.01), (), parent="painting"),
    _c("mirror", "wall", (0.6, 0.9, 0.03), ("wall mirror", "vanity mirror")),
    _c("tv", "wall", (1.25, 0.72, 0.06), ("television", "flat screen", "flat-screen tv", "smart tv", "tv screen",
                                           "wall-mounted tv")),
    _c("clock", "wall", (0.35, 0.35, 0.05), ("wall clock",)),
    _c("whiteboard", "wall", (1.2, 0.9, 0.03), ("white board", "dry erase board", "blackboard", "chalkboard",
                                                 "bulletin board", "corkboard", "pinboard")),
    _c("sconce", "wall", (0.15, 0.3, 0.15), ("wall sconce", "wall lamp", "wall light")),
    _c("wall_shelf", "wall", (0.8, 0.2, 0.22), ("wall shelf", "floating shelf", "wall-mounted shelf"),
       has_surface=True),
    _c("wall_cabinet", "wall", (0.8, 0.7, 0.35), ("wall cabinet", "upper cabinet", "medicine cabinet"),
       has_surface=True),
    _c("curtain", "wall", (1.4, 2.2, 0.08), ("curtains", "drapes", "blinds")),
    _c("coat_hook", "wall", (0.5, 0.15, 0.08), ("coat hook", "wall hook", "hooks")),
    # --- ceiling ----------------------------------------------------------------
    _c("pendant_light", "ceiling", (0.4, 0.5, 0.4), ("pendant", "pendant lamp", "hanging lamp", "hanging light"),
       parent="ceiling_lamp"),
    _c("chandelier", "ceiling", (0.7, 0.6, 0.7), (), parent="ceiling_lamp"),
    _c("ceiling_fan", "ceiling", (1.2, 0.4, 1.2), ("ceiling fan", "fan")),
    _c("ceiling_lamp", "ceiling", (0.45, 0.15, 0.45), ("ceiling lamp", "ceiling light", "light fixture",
                                                       "overhead light", "flush mount light")),
    # --- small objects ---------------------------------------------------------------
    _c("book", "small", (0.15, 0.22, 0.03), ("novel", "textbook", "notebook", "magazine"), tags=("stackable",)),
    _c("plate", "small", (0.26, 0.02, 0.26), ("dish", "dinner plate", "saucer"), tags=("stackable",)),
    _c("bowl", "small", (0.16, 0.07, 0.16), ("salad bowl", "cereal bowl"), tags=("stackable",)),
    _c("fruit_bowl", "small", (0.28, 0.12, 0.28), ("fruit bowl", "bowl of fruit"), parent="bowl"),
    _c("cup", "small", (0.08, 0.09, 0.08), ("teacup", "tea cup", "coffee cup")),
    _c("mug", "small", (0.09, 0.1, 0.09), ("coffee mug",), parent="cup"),
    _c("glass", "small", (0.07, 0.13, 0.07), ("wine glass", "drinking glass", "tumbler", "water glass"),
       parent="cup"),
    _c("bottle", "small", (0.07, 0.28, 0.07), ("wine bottle", "water bottle", "soap bottle", "shampoo")),
    _c("fork", "small", (0.025, 0.01, 0.19), (), parent="utensil"),
    _c("knife", "small", (0.02, 0.01, 0.22), ("butter knife",), parent="utensil"),
    _c("spoon", "small", (0.035, 0.01, 0.17), ("teaspoon",), parent="utensil"),
    _c("utensil", "small", (0.03, 0.01, 0.19), ("cutlery", "silverware", "utensils")),
    _c("vase", "small", (0.14, 0.3, 0.14), ("flower vase", "flowers", "vase of flowers"), tags=("decor",)),
    _c("candle", "small", (0.07, 0.15, 0.07), ("candles", "candlestick", "candle holder"), tags=("decor",)),
    _c("table_lamp", "small", (0.3, 0.5, 0.3), ("table lamp", "bedside lamp", "lamp", "reading lamp"),
       parent="lamp"),
    _c("desk_lamp", "small", (0.18, 0.42, 0.25), ("desk lamp", "task lamp", "study lamp"), parent="table_lamp"),
    _c("lamp", "small", (0.3, 0.5, 0.3), ()),
    _c("laptop", "small", (0.34, 0.23, 0.25), ("notebook computer", "macbook"), tags=("electronics",)),
    _c("monitor", "small", (0.55, 0.42, 0.18), ("computer monitor", "screen", "display", "computer"),
       tags=("electronics",)),
    _c("keyboard", "small", (0.44, 0.03, 0.14), ("computer keyboard",), tags=("electronics",)),
    _c("mouse", "small", (0.065, 0.035, 0.11), ("computer mouse",), tags=("electronics",)),
    _c("phone", "small", (0.075, 0.01, 0.15), ("smartphone", "cell phone", "mobile phone", "telephone"),
       tags=("electronics",)),
    _c("remote", "small", (0.05, 0.02, 0.18), ("remote control", "tv remote"), tags=("electronics",)),
    _c("picture_frame", "small", (0.18, 0.22, 0.06), ("picture frame", "photo frame", "framed photo", "photo"),
       tags=("decor",)),
    _c("potted_plant", "small", (0.16, 0.28, 0.16), ("small plant", "succulent", "cactus", "plant pot",
                                                      "small potted plant"), tags=("decor",)),
    _c("tray", "small", (0.45, 0.04, 0.32), ("serving tray", "cafeteria tray"), has_surface=True),
    _c("towel", "small", (0.3, 0.06, 0.25), ("bath towel", "hand towel", "folded towel")),
    _c("pillow", "small", (0.5, 0.15, 0.35), ("cushion", "throw pillow")),
    _c("box", "small", (0.3, 0.2, 0.25), ("storage box", "basket", "bin box", "shoebox")),
    _c("toy", "small", (0.15, 0.15, 0.15), ("toys", "stuffed animal", "teddy bear", "teddy", "plush", "doll",
                                             "toy car", "building blocks", "blocks", "lego")),
    _c("speaker", "small", (0.15, 0.25, 0.15), ("loudspeaker", "bluetooth speaker"), tags=("electronics",)),
    _c("game_console", "small", (0.3, 0.07, 0.25), ("game console", "playstation", "xbox", "console"),
       tags=("electronics",)),
    _c("alarm_clock", "small", (0.12, 0.1, 0.06), ("alarm clock",)),
    _c("pen_holder", "small", (0.08, 0.11, 0.08), ("pen holder", "pencil cup", "pencil holder", "pens")),
    _c("kettle", "small", (0.2, 0.25, 0.16), ("electric kettle", "teapot")),
    _c("cutting_board", "small", (0.4, 0.02, 0.28), ("cutting board", "chopping board")),
    _c("pot", "small", (0.26, 0.16, 0.26), ("cooking pot", "saucepan", "pan", "frying pan")),
    _c("jar", "small", (0.1, 0.15, 0.1), ("canister", "cookie jar", "spice jar")),
    _c("soap_dispenser", "small", (0.07, 0.18, 0.07), ("soap dispenser", "soap")),
    _c("toothbrush_holder", "small", (0.07, 0.12, 0.07), ("toothbrush holder", "toothbrush cup", "toothbrush")),
    _c("sculpture", "small", (0.15, 0.3, 0.15), ("statue", "figurine", "ornament", "decorative object"),
       tags=("decor",)),
    _c("microwave", "small", (0.5, 0.3, 0.38), ("microwave oven",), tags=("electronics",)),
    _c("coffee_maker", "small", (0.22, 0.35, 0.3), ("coffee maker", "coffee machine", "espresso machine")),
    _c("toaster", "small", (0.28, 0.2, 0.18), ()),
)

_BY_NAME = {c.name: c for c in CATEGORIES}

_NUMBER_SUFFIX = re.compile(r"[_\s-]*\d+$")


def get(name: str) -> Category:
    """The category with this exact canonical name (``KeyError`` otherwise)."""
    return _BY_NAME[name]


def names() -> list[str]:
    return list(_BY_NAME)


def normalize(text: str) -> str:
    """Lower-case, single-spaced, with ``_`` as space and a trailing index removed."""
    t = _NUMBER_SUFFIX.sub("", text.strip().lower())
    return re.sub(r"[\s_]+", " ", t).strip()


def singular(word: str) -> str:
    """English singular of one word (good enough for furniture and household nouns)."""
    w = word
    irregular = {"shelves": "shelf", "knives": "knife", "leaves": "leaf", "people": "person",
                 "mice": "mouse", "children": "child", "cacti": "cactus", "dishes": "dish",
                 "benches": "bench", "couches": "couch", "glasses": "glass", "boxes": "box",
                 "cubbies": "cubby", "wardrobes": "wardrobe", "sconces": "sconce", "vases": "vase",
                 "series": "series", "species": "species", "bookcases": "bookcase", "mattresses": "mattress"}
    if w in irregular:
        return irregular[w]
    if len(w) > 3 and w.endswith("ies"):
        return w[:-3] + "y"
    if len(w) > 3 and w.endswith(("ches", "shes", "sses", "xes")):
        return w[:-2]
    if len(w) > 2 and w.endswith("s") and not w.endswith(("ss", "us", "is")):
        return w[:-1]
    return w


@lru_cache(maxsize=1)
def _alias_table() -> dict[str, str]:
    table: dict[str, str] = {}
    for c in CATEGORIES:
        for alias in (c.name.replace("_", " "), *c.synonyms):
            table.setdefault(normalize(alias), c.name)
    return table


def is_floor_covering(name: str) -> bool:
    """A flat floor covering (rug, mat) that other furniture may stand on."""
    cat, _ = lookup(name)
    return bool(cat and cat.ignore_collision)


def lookup(text: str) -> tuple[Category | None, str]:
    """Closest category for a free-form name, and how it was matched.

    Tries, in order: the exact name or a synonym; the singular of every word;
    the longest known alias contained in the phrase; the head noun (last word).
    Returns ``(None, "unknown")`` when nothing matches.
    """
    t = normalize(text)
    table = _alias_table()
    if t in table:
        return _BY_NAME[table[t]], "exact"
    words = t.split()
    sing = " ".join(singular(w) for w in words)
    if sing in table:
        return _BY_NAME[table[sing]], "exact"
    for phrase in (sing, t):
        best = None
        for alias, name in table.items():
            if re.search(rf"(^|\s){re.escape(alias)}($|\s)", phrase):
                if best is None or len(alias) > len(best[0]):
                    best = (alias, name)
        if best:
            return _BY_NAME[best[1]], "contains"
    if words:
        head = singular(words[-1])
        if head in table:
            return _BY_NAME[table[head]], "head"
    return None, "unknown"

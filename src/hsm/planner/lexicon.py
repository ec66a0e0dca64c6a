"""Planner-specific English lexicon: number words, attribute words, relation phrases, room types,
extra nouns the shared category vocabulary lacks, and room-type priors for extra objects.

The shared vocabulary stays in :mod:`hsm.categories`; this module only adds what the text
grammar of :mod:`hsm.planner.grammar` needs.
"""

from __future__ import annotations

from dataclasses import dataclass

NUMBER_WORDS = {
    "a": 1, "an": 1, "one": 1, "single": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15, "twenty": 20, "both": 2,
    "several": 4, "few": 3, "many": 6, "multiple": 3, "some": 3, "numerous": 8, "dozen": 12, "another": 1,
}
"""Words that give a count when they precede a noun (``a few``/``a pair of`` are handled as collectives)."""

COLLECTIVES = {
    "pair": 2, "couple": 2, "few": 3, "stack": 3, "pile": 3, "row": 3, "set": 4, "bunch": 5, "collection": 5,
    "line": 3, "group": 3, "cluster": 3, "column": 3, "grid": 4, "bouquet": 1, "handful": 3, "lot": 6,
    "lots": 6, "variety": 4, "assortment": 4, "selection": 4, "series": 3, "dozen": 12, "trio": 3,
}
"""``a <collective> of N? X``: default count when no number follows."""

COLLECTIVE_MOTIF = {"stack": "stack", "pile": "pile", "row": "row", "line": "row", "column": "wall_vertical_column",
                    "grid": "grid", "pyramid": "pyramid"}

FILLED_COUNT = 8
"""Count for a bare plural after ``filled with``/``full of``/``lined with`` ("a bookshelf filled with books")."""

SIZE_WORDS = ("small", "large", "big", "tall", "short", "low", "high", "long", "wide", "narrow", "tiny", "huge",
              "compact", "oversized", "mini", "slim", "deep", "shallow", "medium", "little", "giant")
SHAPE_WORDS = ("round", "square", "rectangular", "oval", "circular", "l-shaped", "u-shaped", "curved", "hexagonal",
               "octagonal", "triangular", "cylindrical", "corner")
MATERIAL_WORDS = ("wooden", "wood", "oak", "walnut", "pine", "teak", "maple", "birch", "cherry", "mahogany", "bamboo",
                  "metal", "steel", "iron", "brass", "copper", "chrome", "aluminum", "aluminium", "glass", "leather",
                  "fabric", "velvet", "linen", "cotton", "wool", "woolen", "marble", "granite", "stone", "concrete",
                  "plastic", "wicker", "rattan", "ceramic", "porcelain", "upholstered", "acrylic", "cane", "jute",
                  "suede", "tufted", "woven", "knitted", "silk")
COLOUR_WORDS = ("white", "black", "grey", "gray", "brown", "red", "blue", "green", "yellow", "beige", "pink",
                "purple", "orange", "navy", "cream", "ivory", "gold", "golden", "silver", "teal", "turquoise",
                "olive", "charcoal", "tan", "mustard", "burgundy", "maroon", "colorful", "colourful", "pastel",
                "dark", "light", "natural", "walnut-colored", "striped", "patterned", "floral", "plaid")
STYLE_WORDS = ("modern", "vintage", "rustic", "minimalist", "cozy", "industrial", "scandinavian", "mid-century",
               "contemporary", "traditional", "classic", "antique", "retro", "bohemian", "elegant", "luxurious",
               "farmhouse", "coastal", "victorian", "art-deco", "sleek", "simple", "decorative", "ornate",
               "framed", "freestanding", "free-standing", "built-in", "wall-mounted", "floating", "adjustable",
               "folding", "foldable", "reclining", "swivel", "padded", "cushioned", "open", "glass-front",
               "standing", "electric", "potted", "fluffy", "soft", "plush", "leafy", "abstract", "empty",
               "matching", "comfortable", "comfy", "sturdy", "stylish", "ergonomic", "cute")
TYPE_WORDS = ("single", "double", "queen", "king", "twin", "bunk", "queen-size", "king-size", "queen-sized",
              "king-sized", "full-size", "three-seat", "two-seat", "3-seat", "2-seat", "three-seater", "two-seater",
              "sectional", "picture", "folded", "hardcover", "paperback", "grand", "upright", "baby")
ATTRIBUTE_WORDS = frozenset(SIZE_WORDS + SHAPE_WORDS + MATERIAL_WORDS + COLOUR_WORDS + STYLE_WORDS + TYPE_WORDS)

COMPOUND_SUFFIXES = ("shaped", "seat", "seater", "size", "sized", "level", "tier", "tiered", "door", "drawer",
                     "person", "shelf", "legged", "top", "topped", "back", "backed", "style", "styled", "panel",
                     "piece", "arm", "armed")
"""``N-<suffix>`` or ``<word>-<suffix>`` compounds ("three-seat", "king-size", "glass-top") are attributes."""

FEATURE_NOUNS = frozenset({"level", "levels", "shelf", "shelves", "drawer", "drawers", "door", "doors", "tier",
                           "tiers", "seat", "seats", "cushion", "cushions", "leg", "legs", "compartment",
                           "compartments", "panel", "panels"})
"""``with five levels`` describes the preceding object rather than adding objects."""

STRUCTURE_NOUNS = frozenset({
    "wall", "walls", "corner", "corners", "room", "window", "windows", "door", "doors", "doorway", "entrance",
    "ceiling", "floor", "side", "sides", "middle", "center", "centre", "front", "back", "top", "bottom", "end",
    "foot", "head", "left", "right", "area", "space", "zone", "nook", "part", "edge", "row", "rows", "grid",
    "stack", "pile", "pair", "set", "couple", "few", "bunch", "group", "line", "way", "style", "theme", "look",
    "feel", "light", "lighting", "view", "layout", "plan", "place", "spot", "one", "other", "each", "them",
    "it", "bit", "lot", "lots", "variety", "kind", "type", "color", "colour", "family", "child", "children",
    "kids", "kid", "people", "person", "guests", "guest", "teenager", "user", "users", "sunlight", "atmosphere",
    "seat", "seats", "setting", "settings", "tea", "coffee", "water", "wine", "fruit", "food", "flowers",
    "level", "levels", "shelves", "drawers", "opposite", "apartment", "house", "home", "studio", "window sill",
    "selection", "collection", "assortment", "series", "trio", "handful", "column", "cluster", "semicircle",
    "circle", "ring", "arc", "u-shape", "formation", "arrangement", "configuration", "pattern",
    "headboard", "footboard", "frame", "legs", "leg", "armrest", "armrests", "backrest", "base", "tabletop",
    "handle", "handles", "knob", "knobs", "finish", "surface", "upholstery", "accents", "accent",
})
"""Nouns that are never objects to place (room structure, quantities, people)."""


@dataclass(frozen=True)
class ExtraNoun:
    """A noun the shared vocabulary lacks: canonical name, support level, default size (w, h, d) m."""

    name: str
    kind: str
    dims: tuple[float, float, float]
    phrases: tuple[str, ...]
    has_surface: bool = False
    against_wall: bool = False


EXTRA_NOUNS: tuple[ExtraNoun, ...] = (
    ExtraNoun("rowing_machine", "floor", (0.6, 0.9, 2.2), ("rowing machine", "rower"), against_wall=True),
    ExtraNoun("weight_bench", "floor", (0.6, 0.5, 1.3), ("weight bench", "workout bench", "exercise bench")),
    ExtraNoun("dumbbell_rack", "floor", (1.2, 0.8, 0.5), ("dumbbell rack", "rack of dumbbells", "weight rack",
                                                         "rack of weights"), against_wall=True, has_surface=True),
    ExtraNoun("water_cooler", "floor", (0.35, 1.1, 0.35), ("water cooler", "water dispenser")),
    ExtraNoun("towel_ladder", "floor", (0.5, 1.6, 0.3), ("towel ladder", "ladder shelf", "blanket ladder"),
              against_wall=True, has_surface=True),
    ExtraNoun("china_cabinet", "floor", (1.0, 1.9, 0.45), ("china cabinet", "display cabinet", "hutch",
                                                          "vitrine", "curio cabinet"),
              against_wall=True, has_surface=True),
    ExtraNoun("trophy", "small", (0.12, 0.25, 0.12), ("trophy", "award")),
    ExtraNoun("yoga_mat", "floor", (0.6, 0.01, 1.8), ("yoga mat", "exercise mat")),
    ExtraNoun("punching_bag", "ceiling", (0.35, 1.2, 0.35), ("punching bag", "boxing bag")),
    ExtraNoun("fireplace", "floor", (1.5, 1.1, 0.45), ("fireplace", "hearth"), against_wall=True, has_surface=True),
    ExtraNoun("dressing_table", "floor", (1.0, 0.76, 0.45), ("vanity table", "dressing table", "makeup table"),
              against_wall=True, has_surface=True),
    ExtraNoun("changing_table", "floor", (0.9, 0.95, 0.55), ("changing table",), against_wall=True, has_surface=True),
    ExtraNoun("rocking_chair", "floor", (0.65, 1.05, 0.9), ("rocking chair", "rocker")),
    ExtraNoun("printer", "small", (0.45, 0.25, 0.38), ("printer",)),
    ExtraNoun("globe", "small", (0.3, 0.4, 0.3), ("globe",)),
    ExtraNoun("coaster", "small", (0.1, 0.01, 0.1), ("coaster",)),
    ExtraNoun("napkin", "small", (0.2, 0.01, 0.2), ("napkin", "napkins")),
    ExtraNoun("blanket", "small", (0.6, 0.08, 0.4), ("blanket", "throw", "throw blanket", "quilt")),
    ExtraNoun("headphones", "small", (0.18, 0.2, 0.08), ("headphones", "headset")),
    ExtraNoun("tablet", "small", (0.25, 0.01, 0.17), ("tablet", "ipad")),
    ExtraNoun("board_game", "small", (0.4, 0.08, 0.27), ("board game", "board games")),
    ExtraNoun("guitar", "floor", (0.4, 1.0, 0.12), ("guitar",), against_wall=True),
    ExtraNoun("aquarium", "small", (0.6, 0.4, 0.3), ("aquarium", "fish tank")),
    ExtraNoun("air_conditioner", "wall", (0.9, 0.3, 0.25), ("air conditioner", "ac unit")),
    ExtraNoun("projector_screen", "wall", (2.0, 1.2, 0.05), ("projector screen", "projection screen")),
    ExtraNoun("projector", "ceiling", (0.35, 0.15, 0.3), ("projector",)),
    ExtraNoun("luggage_rack", "floor", (0.7, 0.55, 0.45), ("luggage rack", "suitcase stand"), has_surface=True),
    ExtraNoun("wine_rack", "floor", (0.6, 1.0, 0.3), ("wine rack",), against_wall=True),
    ExtraNoun("plate_rack", "small", (0.45, 0.3, 0.25), ("plate rack", "dish rack", "drying rack")),
)

MOTIF_PHRASES = (
    ("around", "surround"), ("surround", "surround"), ("surrounded", "surround"), ("encircl", "surround"),
    ("on each side", "on_each_side"), ("on either side", "on_each_side"), ("on both sides", "on_each_side"),
    ("flanked", "on_each_side"), ("stack", "stack"), ("pile", "pile"), ("heap", "pile"), ("row", "row"),
    ("line", "row"), ("grid", "grid"), ("pyramid", "pyramid"), ("column", "wall_vertical_column"),
    ("in front of", "in_front_of"), ("facing", "face_to_face"), ("opposite", "face_to_face"),
    ("next to", "next_to"), ("beside", "next_to"), ("side by side", "row"), ("left of", "left_of"),
    ("on top of", "on_top"),
)

ROOM_TYPES: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("kids room", ("kids bedroom", "kid's bedroom", "kids' bedroom", "children's bedroom", "child's bedroom",
                   "kids room", "kid's room", "kids' room", "child's room", "children's room", "nursery",
                   "playroom", "play room", "boy's room", "girl's room")),
    ("living room", ("living room", "lounge", "family room", "sitting room", "living area", "living space",
                     "tv room", "salon")),
    ("bedroom", ("bedroom", "guest room", "master room", "dorm room", "dorm", "sleeping area", "hotel room",
                 "guest suite", "bedsit")),
    ("dining room", ("dining room", "dining area", "dining hall", "breakfast nook")),
    ("kitchen", ("kitchen", "kitchenette", "pantry")),
    ("bathroom", ("bathroom", "restroom", "washroom", "toilet room", "powder room", "ensuite", "en-suite")),
    ("study", ("study room", "study",)),
    ("office", ("home office", "office", "workspace", "workroom", "coworking space", "conference room",
                "meeting room")),
    ("gaming room", ("gaming room", "game room", "games room", "gaming setup")),
    ("basement", ("basement", "cellar")),
    ("gym", ("home gym", "gym", "fitness room", "workout room")),
    ("den", ("den", "library", "reading room", "reading nook", "reading corner", "nook")),
    ("laundry room", ("laundry room", "laundry", "utility room")),
    ("hallway", ("hallway", "entryway", "foyer", "corridor", "mudroom", "hall")),
    ("classroom", ("classroom", "class room")),
)
DEFAULT_ROOM_TYPE = "living room"

EXTRA_PRIORS: dict[str, tuple[str, ...]] = {
    "living room": ("armchair", "side_table", "bookshelf", "floor_lamp", "plant", "console_table", "tv_stand"),
    "bedroom": ("nightstand", "dresser", "wardrobe", "armchair", "desk", "plant", "bench"),
    "kids room": ("toy_chest", "bookshelf", "bean_bag", "desk", "shelving_unit", "play_mat"),
    "dining room": ("sideboard", "plant", "cabinet", "console_table", "bookshelf"),
    "kitchen": ("counter", "refrigerator", "dining_table", "cabinet", "trash_can"),
    "bathroom": ("cabinet", "towel_rack", "laundry_basket", "trash_can", "plant"),
    "office": ("bookshelf", "filing_cabinet", "plant", "armchair", "side_table", "cabinet"),
    "study": ("bookshelf", "armchair", "floor_lamp", "plant", "side_table"),
    "gaming room": ("bean_bag", "shelving_unit", "sofa", "side_table", "plant"),
    "basement": ("sofa", "shelving_unit", "cabinet", "plant"),
    "gym": ("bench", "shelving_unit", "plant", "cabinet"),
    "den": ("bookshelf", "armchair", "floor_lamp", "side_table", "plant"),
}
"""Room type -> floor furniture commonly added when occupancy is low (first unused ones are proposed)."""

SMALL_PRIORS: dict[str, tuple[str, ...]] = {
    "nightstand": ("table_lamp", "alarm_clock", "book"),
    "desk": ("monitor", "keyboard", "mouse", "desk_lamp", "pen_holder", "book"),
    "l_shaped_desk": ("monitor", "keyboard", "mouse", "desk_lamp", "laptop", "book"),
    "coffee_table": ("vase", "book", "remote", "candle"), "side_table": ("table_lamp", "book"),
    "dresser": ("picture_frame", "vase", "box"), "bookshelf": ("book", "vase", "picture_frame"),
    "shelving_unit": ("box", "book", "toy"), "dining_table": ("plate", "vase", "glass"),
    "table": ("vase", "fruit_bowl"), "kitchen_island": ("fruit_bowl", "cutting_board"),
    "counter": ("kettle", "cutting_board", "coffee_maker", "jar"), "stove": ("pot",),
    "tv_stand": ("tv", "speaker", "game_console", "book"), "sideboard": ("vase", "candle", "bowl"),
    "console_table": ("vase", "picture_frame"), "cabinet": ("vase", "box"), "filing_cabinet": ("box", "potted_plant"),
    "sink": ("soap_dispenser", "toothbrush_holder"), "wall_shelf": ("book", "potted_plant"),
    "bed": ("pillow",), "towel_rack": ("towel",), "toy_chest": ("toy",),
    "shoe_rack": ("box",), "piano": ("picture_frame", "vase"), "wall_cabinet": ("jar",),
}
"""Furniture -> small objects that commonly sit on it (names), for furniture the text leaves bare."""

SEATING = frozenset({"chair", "dining_chair", "office_chair", "armchair", "stool", "bar_stool", "bench",
                     "recliner", "bean_bag", "loveseat", "sofa", "sectional_sofa", "rocking_chair"})
TABLES = frozenset({"table", "desk", "l_shaped_desk", "dining_table", "kitchen_island", "counter", "coffee_table",
                    "side_table", "console_table", "pool_table", "ping_pong_table", "vanity_table"})

STANDING_VARIANT = {"lamp": "floor lamp", "plant": "potted plant"}
"""A bare noun beside floor furniture without a surface is its floor-standing kind ("a lamp next to the sofa")."""

WALL_VARIANT = {"shelf": "wall shelf", "shelve": "wall shelf", "cabinet": "wall cabinet", "lamp": "sconce",
                "light": "sconce", "bookshelf": "wall shelf"}
"""A bare noun said to be on the wall is its wall-mounted kind ("a shelf on the wall")."""

PHRASE_ALIASES = {"shelf": "bookshelf", "rack": "shelving_unit", "pouffe": "stool", "footrest": "stool",
                  "foot rest": "stool", "telly": "tv", "lounger": "recliner", "wall hanging": "painting",
                  "tapestry": "painting", "settee": "sofa", "chaise": "sofa", "chaise longue": "sofa",
                  "standing lamp": "floor_lamp", "night light": "table_lamp", "end tables": "side_table",
                  "candelabra": "candle", "mini fridge": "refrigerator", "minifridge": "refrigerator"}
"""Extra phrases for shared categories (the vocabulary itself belongs to :mod:`hsm.categories`)."""

CONTAINERS = frozenset({"tray", "box", "bowl", "plate", "basket", "shelf", "wall_shelf", "bookshelf", "rack",
                        "shelving_unit", "cabinet", "crate", "bin", "jar", "vase", "cup", "mug", "pot"})
"""Objects that hold what follows "of" ("a tray of candles")."""

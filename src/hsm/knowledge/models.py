"""Typed records of the knowledge base: object types, room types and the lexicon.

Every record is validated by pydantic when the YAML files are loaded
(:mod:`hsm.knowledge.load`); cross-references (a parent, a companion, a room's
objects) are checked by :meth:`KnowledgeBase.check`. Units: metres, square
metres, people.
"""

from __future__ import annotations

import math
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

Kind = Literal["floor", "wall", "ceiling", "small"]
"""Where an object goes: on the floor, on a wall, hanging from the ceiling, or on furniture (``small``)."""

Dims = tuple[float, float, float]
"""``(width, height, depth)`` in metres: extent along the object's own X, Y (up) and Z (front)."""

Side = Literal["front", "back", "left", "right"]
"""A side of an object in its own frame as :mod:`hsm.relations.sides` names it: ``front`` +Z, ``back`` -Z, ``left``
-X and ``right`` +X (as seen by someone looking at its front)."""

Arrangement = Literal[
    "rows_facing_front",
    "grid",
    "along_walls",
    "islands",
    "tables_with_chairs",
    "reception_by_door",
    "center",
    "corner",
    "front_wall",
    "u_shape",
    "circle",
]
"""Arrangement templates a room type may ask for (see ``docs/knowledge.md``)."""

Domain = Literal[
    "home",
    "office",
    "retail",
    "education",
    "food",
    "health",
    "lab",
    "workshop",
    "hospitality",
    "leisure",
    "sport",
    "public",
    "transport",
]


class _Record(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _dims_ok(v: Dims, what: str) -> Dims:
    if not all(math.isfinite(x) and 0 < x <= 30.0 for x in v):
        raise ValueError(f"{what} must be three sizes in (0, 30] m, got {list(v)}")
    return v


class SizePrior(_Record):
    """The sizes an object type comes in, metres ``(w, h, d)``: ``min <= typical <= max`` per axis."""

    min: Dims
    typical: Dims
    max: Dims

    @model_validator(mode="after")
    def _ordered(self) -> SizePrior:
        for name in ("min", "typical", "max"):
            _dims_ok(getattr(self, name), f"size.{name}")
        if not all(a <= b <= c for a, b, c in zip(self.min, self.typical, self.max, strict=True)):
            raise ValueError(
                f"size prior must satisfy min <= typical <= max on each axis, got "
                f"{list(self.min)} / {list(self.typical)} / {list(self.max)}"
            )
        return self


class ShapeSpec(_Record):
    """How the procedural library builds the object: a shape family and its parameters."""

    family: str = Field(min_length=1)
    params: dict[str, Any] = Field(default_factory=dict)


class Companion(_Record):
    """An object that usually comes with another one (small objects on it, a chair at a desk)."""

    category: str
    motif: str | None = None
    """How they are arranged together when the text does not say (``bed_setup``, ``surround``, ...);
    ``None`` for small objects that stand on the host."""
    count: int = Field(1, ge=1, le=50)


class ObjectType(_Record):
    """One kind of indoor object."""

    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    """Canonical category name (snake case)."""
    kind: Kind
    size: SizePrior
    synonyms: list[str] = Field(default_factory=list)
    """Other names for exactly this kind of object (true synonyms only)."""
    plurals: list[str] = Field(default_factory=list)
    """Irregular plural forms of the name or its synonyms (regular ones are derived)."""
    against_wall: bool = False
    """Usually stands with its back to a wall."""
    has_surface: bool = False
    """Offers a usable surface (top or shelves) for small objects."""
    floor_covering: bool = False
    """A flat covering (rug, mat) that other furniture may stand on."""
    surfaces: list[str] = Field(default_factory=list)
    """For small objects: categories or roles (``role:table_like``) it usually stands on."""
    roles: list[str] = Field(default_factory=list)
    """Tags from the lexicon's ``roles`` vocabulary (seat, table_like, storage, ...)."""
    front: Literal["+z", "none"] = "+z"
    """The object's front in its own frame, or ``none`` for objects without one (a round stool)."""
    companions: list[Companion] = Field(default_factory=list)
    shape: ShapeSpec
    parent: str | None = None
    """A broader object type (``dining_chair`` -> ``chair``)."""
    variants: dict[str, tuple[float | None, float | None, float | None]] = Field(default_factory=dict)
    """Sizes named by an attribute word (``single: [1.0, null, 2.05]`` for a bed), metres; ``null``
    keeps the typical size on that axis."""
    prefer: str | None = None
    """For a generic type: the more specific type a text that names it gets ("lamp" -> ``table_lamp``)."""
    access_sides: list[Side] | None = None
    """Sides that must stay reachable for it to be used (a bed: front, left, right; a desk: front; a chair:
    all four); ``[]`` for none; ``None`` inherits the parent's (none at the top)."""
    wall_height: float | None = Field(default=None, gt=0.05, le=6.0)
    """On a wall: the preferred height (m) of its centre above the floor; ``None`` inherits the parent's, else
    the lexicon's ``wall_height``."""
    outline: Literal["rectangular", "round"] | None = None
    """Its footprint seen from above when nothing is said (things around a rectangular one go along its
    edges); ``None`` inherits the parent's (unknown at the top: around it on a circle)."""
    density: float | None = Field(default=None, gt=1.0, le=20000.0)
    """kg/m³ of its solid parts, for its mass in physics exports; ``None`` inherits the parent's, else the
    lexicon's ``role_densities`` and ``default_density``."""
    suggested_count: int = Field(default=1, ge=1, le=50)
    """How many go on one piece of furniture when the planner adds it unasked (pillows on a bed: 2)."""
    description: str = ""

    @field_validator("synonyms", "plurals")
    @classmethod
    def _lower(cls, v: list[str]) -> list[str]:
        bad = [s for s in v if not s or s != s.strip().lower()]
        if bad:
            raise ValueError(f"names must be lower-case and trimmed, got {bad}")
        return v


class RoomObject(_Record):
    """An object a room type holds, with how many."""

    category: str
    count: int | None = Field(None, ge=0, le=500)
    """A fixed count; ``None`` with neither rate: one."""
    per_person: float | None = Field(None, gt=0)
    """Instances per person the room is for ("a classroom for 24 pupils": 24 desks at 1.0)."""
    per_area: float | None = Field(None, gt=0)
    """Instances per square metre of floor."""
    min: int = Field(1, ge=0)
    max: int = Field(300, ge=1)
    attributes: list[str] = Field(default_factory=list)
    alternatives: list[str] = Field(default_factory=list)
    """Object types that serve the same purpose: with one of them in the room this one is not added (a shower
    instead of a bathtub, a sink instead of a vanity)."""

    @model_validator(mode="after")
    def _one_rule(self) -> RoomObject:
        if sum(x is not None for x in (self.count, self.per_person, self.per_area)) > 1:
            raise ValueError(f"{self.category}: give at most one of count, per_person, per_area")
        if self.min > self.max:
            raise ValueError(f"{self.category}: min {self.min} > max {self.max}")
        return self

    def amount(self, area: float, people: int | None) -> int:
        """How many for a floor of ``area`` m² and ``people`` people (``None``: unknown)."""
        if self.count is not None:
            return self.count
        if self.per_person is not None and people:
            n = round(self.per_person * people)
        elif self.per_area is not None:
            n = math.floor(self.per_area * area)
        elif self.per_person is not None:
            n = 0
        else:
            return 1
        return int(min(self.max, max(self.min, n)))


class Template(_Record):
    """An arrangement of some of a room's objects."""

    arrangement: Arrangement
    objects: list[str] = Field(min_length=1)
    """The categories it arranges, the anchor first (the teacher's desk for ``rows_facing_front``)."""
    params: dict[str, Any] = Field(default_factory=dict)


class Zone(_Record):
    name: str
    location: str


class AreaPrior(_Record):
    min: float = Field(gt=0)
    typical: float = Field(gt=0)
    max: float = Field(gt=0)

    @model_validator(mode="after")
    def _ordered(self) -> AreaPrior:
        if not self.min <= self.typical <= self.max:
            raise ValueError(f"area prior must satisfy min <= typical <= max, got {self.min}/{self.typical}/{self.max}")
        return self


class Band(_Record):
    """A distance band (m): ``min <= max``."""

    min: float = Field(ge=0.0, le=20.0)
    max: float = Field(ge=0.0, le=20.0)

    @model_validator(mode="after")
    def _ordered(self) -> Band:
        if self.min > self.max:
            raise ValueError(f"band must satisfy min <= max, got {self.min}/{self.max}")
        return self


GroupFacing = Literal["anchor", "same", "away", "any"]
"""Which way a member faces: towards its reference (a chair at a table), the reference's own way (a nightstand
beside a bed), away from it, or any way."""

GroupAlong = Literal["head", "centre", "foot", "spread"]
"""Where along the reference's side a member stands: at its back end (a nightstand at a bed's head), the middle,
its front end, or spread along it (seats at a table)."""


class GroupMember(_Record):
    """One kind of member of a functional group and its placement rule in its reference's frame."""

    category: str
    """The member's object type (a kind of it counts too: ``chair`` takes a dining chair)."""
    also: list[str] = Field(default_factory=list)
    """Other types that take the same place, as themselves only (a bench or a plain chair takes a table's seat;
    the kinds of ``category`` count anyway)."""
    ref: str | None = None
    """The member category it is placed by (armchairs by the coffee table); ``None``: the anchor."""
    sides: list[Side] = Field(min_length=1)
    """Sides of the reference it may stand at, in order of preference."""
    gap: Band
    """Distance (m) from the reference's side to the member's nearest face."""
    along: GroupAlong = "centre"
    facing: GroupFacing = "anchor"
    per_side: int = Field(1, ge=1, le=200)
    """How many stand at one side at most."""
    per_length: float | None = Field(None, gt=0.1, le=5.0)
    """Metres of the reference's side each member takes (a dining seat: 0.6 m of table edge); with it a side
    holds ``floor(length / per_length)`` members, and a side shorter than it none."""
    max: int = Field(2, ge=1, le=500)
    """How many one group holds at most."""
    to_wall: bool = False
    """Stands with its back to a wall (a TV stand)."""
    under: bool = False
    """Lies under the reference (a rug): the gap is then how far it reaches past the reference's sides."""
    needs_anchor: bool = False
    """Only useful by its anchor (a nightstand without a bed, a coffee table without a sofa): a room type's piece
    of this kind is left out where no anchor stands."""
    on_top: bool = False
    """Stands on the reference (a lamp on a nightstand): the small-object level places it there."""


class Group(_Record):
    """A functional group: an anchor and the members placed around it (``knowledge/data/groups.yaml``)."""

    name: str = Field(pattern=r"^[a-z][a-z_]*$")
    anchor: list[str] = Field(default_factory=list)
    """Object types that anchor it, in order of preference (a kind of one counts too)."""
    exact: list[str] = Field(default_factory=list)
    """Object types that anchor it as themselves only, not their kinds (a plain ``table``: not a coffee table)."""
    min_height: float = Field(0.0, ge=0.0, le=10.0)
    """Only anchors at least this tall (m) form it (tall casework: not a low sideboard)."""
    anchor_to_wall: bool = False
    """The anchor stands with its back to a wall (a bed's headboard)."""
    members: list[GroupMember] = Field(default_factory=list)
    clearance: float = Field(0.0, ge=0.0, le=3.0)
    """Free floor (m) the group needs in front of its anchor to be used (chair pull-out, walking past)."""
    source: str = ""
    """Where its clearances come from (see docs/knowledge.md)."""
    description: str = ""

    @model_validator(mode="after")
    def _anchored(self) -> Group:
        if not self.anchor and not self.exact:
            raise ValueError(f"group {self.name}: give at least one anchor (anchor or exact)")
        return self


class RoomType(_Record):
    """A kind of room: what it must hold, what it may hold, and how it is arranged."""

    name: str = Field(min_length=1)
    """Canonical name, lower case with spaces ("living room")."""
    synonyms: list[str] = Field(default_factory=list)
    domain: Domain
    area: AreaPrior
    """Floor area in square metres."""
    height: float = Field(2.7, gt=1.8, le=12.0)
    people: int | None = Field(None, ge=1)
    """Typical number of people it is for (used when the text names none)."""
    essential: list[RoomObject] = Field(default_factory=list)
    optional: list[RoomObject] = Field(default_factory=list)
    templates: list[Template] = Field(default_factory=list)
    zones: list[Zone] = Field(default_factory=list)
    prefer: dict[str, str] = Field(default_factory=dict)
    """Generic types a text names by their own word, read as a more specific type in this room ("a table" in
    a dining room: ``{table: dining_table}``)."""
    groups: list[str] = Field(default_factory=list)
    """The functional groups (``groups.yaml``) its furniture forms; every group applies wherever its anchor and
    members stand, these are the ones its essentials are arranged by."""


class Role(_Record):
    name: str = Field(pattern=r"^[a-z][a-z_]*$")
    description: str


class Lexicon(_Record):
    """Words that are not object or room names."""

    number_words: dict[str, int]
    collectives: dict[str, int]
    """``a <collective> of X``: the default count."""
    collective_motifs: dict[str, str]
    filled_count: int = Field(ge=1)
    attribute_words: dict[str, list[str]]
    """Adjectives by class: size, shape, material, colour, style, type."""
    compound_suffixes: list[str]
    feature_nouns: list[str]
    """Parts of an object named as its features ("a bookshelf with five shelves")."""
    non_objects: list[str]
    """Nouns that are never objects to place (room structure, quantities, people)."""
    non_objects_abstract: list[str] = Field(default_factory=list)
    """Abstract nouns and words of conversation that are never objects ("design", "vibe", "hello")."""
    group_nouns: dict[str, str]
    """Nouns that govern an ``each ...`` list without being objects ("place settings", "each seat")."""
    arrangement_phrases: dict[str, str] = Field(default_factory=dict)
    """Phrases after an object that arrange its copies ("in rows" -> ``grid``, "in a circle" -> ``circle``);
    numbers are read around them ("in 8 rows", "in a 4 by 6 grid")."""
    motif_phrases: dict[str, str] = Field(default_factory=dict)
    """Words of a motif description and the motif they name ("stack" -> ``stack``, "around" -> ``surround``);
    checked in file order."""
    standing_variants: dict[str, str]
    wall_variants: dict[str, str]
    host_variants: dict[str, str] = Field(default_factory=dict)
    """A floor object type and the kind of it that stands on a piece of furniture, used when the text
    gives the furniture the object ("a vanity with two sinks": two vessel sinks on the vanity)."""
    size_scales: dict[str, tuple[float, float, float]] = Field(default_factory=dict)
    """Size words and the factors they apply to the typical size ``(w, h, d)`` ("large", "tall")."""
    roles: list[Role] = Field(default_factory=list)
    people_nouns: list[str] = Field(default_factory=list)
    """Nouns that count the people a room is for ("pupils", "guests", "seats")."""
    default_room_type: str = "living room"
    quantifiers: list[str] = Field(default_factory=list)
    """Number words that are articles or vague quantifiers ("a", "some", "several"), not numerals: "five
    shelves" sets a shelf count, "some shelves" does not."""
    on_furniture_words: list[str] = Field(default_factory=list)
    """Words that put a standing-variant object on furniture rather than the floor ("a table lamp", "a small
    plant")."""
    abstract_suffixes: list[str] = Field(default_factory=list)
    """Endings of abstract nouns ("functionality", "experience"): an unknown noun with one is not an object."""
    concrete_words: list[str] = Field(default_factory=list)
    """Nouns with such an ending that still name physical objects ("station", "cushion", "dispenser")."""
    wall_height: float = Field(default=1.55, gt=0.05, le=6.0)
    """Centre height (m) of a wall object whose type gives none (eye level)."""
    role_densities: dict[str, float] = Field(default_factory=dict)
    """Density (kg/m³) of a type that gives none, by its first role listed here (textiles, tableware, ...)."""
    default_density: float = Field(default=550.0, gt=1.0, le=20000.0)
    """kg/m³ of the solid parts of wooden furniture, for everything else."""
    part_nouns: list[str] = Field(default_factory=list)
    """Parts of furniture ("a bed with a padded *backboard*"): attributes of their host, never objects."""
    room_head_nouns: list[str] = Field(default_factory=list)
    """Nouns that name a room or a business by their head ("a jewellery *shop*", "a tattoo *studio*"): never
    objects, even when the knowledge base has no room type of that name."""
    container_nouns: list[str] = Field(default_factory=list)
    """Nouns that stand for what they hold ("a DJ *setup*", "a reading *corner*", "a plant *collection*")."""
    container_hosts: dict[str, str] = Field(default_factory=dict)
    """The furniture a container noun of small things is ("display": ``display_table``, "stand": ``stand``)."""
    contents: dict[str, list[str]] = Field(default_factory=dict)
    """What a container phrase holds, keyed by its modifier ("dj": ``[dj_table, 2 record_player, ...]``): object
    types, each with an optional count before it; the first floor type is the host the others stand on."""

    @model_validator(mode="after")
    def _quantifiers_are_number_words(self) -> Lexicon:
        bad = [w for w in self.quantifiers if w not in self.number_words]
        if bad:
            raise ValueError(f"quantifiers must be number words, got {bad}")
        bad_d = {r: d for r, d in self.role_densities.items() if not 1.0 < d <= 20000.0}
        if bad_d:
            raise ValueError(f"role densities must be in (1, 20000] kg/m³, got {bad_d}")
        return self

    @property
    def numerals(self) -> dict[str, int]:
        """Number words that state an exact count ("five", "a dozen"), without articles and vague quantifiers."""
        return {w: n for w, n in self.number_words.items() if w not in self.quantifiers}


class Material(_Record):
    """Contact properties of a material (``materials.yaml``)."""

    friction: float = Field(gt=0.0, le=2.0)
    """Coulomb sliding friction coefficient."""
    restitution: float = Field(ge=0.0, le=1.0)
    """Coefficient of restitution."""


class MaterialTable(_Record):
    """``materials.yaml``: the materials, the material of each role, and the default one."""

    materials: dict[str, Material]
    role_materials: dict[str, str] = Field(default_factory=dict)
    default: str = "wood"

    @model_validator(mode="after")
    def _known(self) -> MaterialTable:
        bad = sorted({m for m in [*self.role_materials.values(), self.default] if m not in self.materials})
        if bad:
            raise ValueError(f"unknown materials {bad}; known: {sorted(self.materials)}")
        return self


# --- buildings: room rules, adjacency, building kinds (knowledge/data/buildings.yaml) ---------------


class BuildingRoomRule(_Record):
    """How a room type behaves inside a building (``buildings.yaml``, ``rooms``)."""

    name: str = Field(min_length=1)
    """A room type of the knowledge base."""
    public: bool = False
    """Visitors enter it first: placed near the entrance (living room, reception, lobby)."""
    circulation: bool = False
    """A hallway or corridor: connects many rooms, holds the entrance when there is one."""
    private: bool = False
    """Entered from a circulation or public room, never through another private room (bedrooms)."""
    needs_window: bool = True
    """Must touch an exterior wall, which gets a window."""
    attach_to: list[str] = Field(default_factory=list)
    """Room types it opens off when the text attaches it ("an en-suite bathroom": its bedroom)."""
    area: AreaPrior | None = None
    """Floor area in a building, when it differs from the room type's own prior."""
    door_width: float = Field(0.9, ge=0.6, le=2.0)
    min_side: float = Field(1.6, ge=0.8, le=10.0)
    passage: str | None = None
    """A room people walk through (a hallway): furnished with this text when the building's text names nothing
    in it, and never with extra objects, so that its floor stays free between its doors."""
    """Shortest side (m) the floor-plan solver gives the room."""


class AdjacencyRule(_Record):
    """Two room types the floor plan should put side by side (``buildings.yaml``, ``adjacency``)."""

    a: str
    b: str
    weight: float = Field(1.0, gt=0, le=100)
    door: bool = True
    """Joined by a door when they share a wall (the kitchen and the dining room)."""


class BuildingKind(_Record):
    """A kind of building a text may name ("an apartment", "a clinic")."""

    name: str = Field(min_length=1)
    nouns: list[str] = Field(min_length=1)
    """Words that name it (lower case; plurals are derived)."""
    default_rooms: list[str] = Field(default_factory=list)
    """Rooms of a text that names the building and no room."""
    room_map: dict[str, str] = Field(default_factory=dict)
    """Room types read as another in this building (a restaurant's kitchen is a restaurant kitchen)."""
    marker_rooms: list[str] = Field(default_factory=list)
    """Room types that make a text without a building noun this kind of building (an exam room: a clinic)."""
    corridor: str = "hallway"
    """The room type that joins the rooms when a corridor is needed."""
    corridor_width: float = Field(1.4, ge=0.9, le=4.0)
    corridor_from: int = Field(5, ge=2, le=100)
    """A corridor is added (and said) from this many rooms on, when the text names none."""


class BuildingRules(_Record):
    """Everything the building reader and the floor-plan solver know (``buildings.yaml``)."""

    wall_thickness: float = Field(0.12, gt=0.02, le=0.6)
    exterior_wall_thickness: float = Field(0.2, gt=0.02, le=0.8)
    room_height: float = Field(2.7, gt=1.8, le=6.0)
    door_height: float = Field(2.1, gt=1.5, le=3.0)
    entrance_width: float = Field(1.0, ge=0.7, le=3.0)
    door_corner_clearance: float = Field(0.15, ge=0.0, le=1.0)
    door_at_wall_end: bool = False
    """An interior door goes at an end of its shared wall (by the corner clearance), not in its middle: the rest
    of the wall stays whole for furniture, and the walkway from the door runs along a wall."""
    window_width: float = Field(1.2, gt=0.2, le=5.0)
    window_height: float = Field(1.2, gt=0.2, le=3.0)
    window_sill: float = Field(0.9, ge=0.0, le=2.0)
    content_area_factor: float = Field(3.0, ge=1.0, le=10.0)
    """A room is at least this many times the footprint of the furniture it must hold."""
    rooms: list[BuildingRoomRule] = Field(default_factory=list)
    adjacency: list[AdjacencyRule] = Field(default_factory=list)
    kinds: list[BuildingKind] = Field(default_factory=list)
    attach_words: list[str] = Field(default_factory=list)
    """Words before a room that attach it to the room named before ("en-suite", "attached", "its own")."""
    reference_phrases: list[str] = Field(default_factory=list)
    """Phrases before a room that make it a reference, not the subject ("adjacent to the", "next to the")."""
    ordinals: dict[str, int] = Field(default_factory=dict)
    """Ordinal words ("first": 1) that pick one of several rooms of a type."""
    size_words: dict[str, float] = Field(default_factory=dict)
    """Qualifiers that scale a room's area ("small": 0.8, "large": 1.3)."""
    search_nodes: int = Field(4096, ge=1, le=1_000_000)
    """Node budget of the floor-plan search (layouts scored)."""

    def rule(self, room_type: str) -> BuildingRoomRule:
        """The rule of ``room_type`` (a default one when the file gives none)."""
        for r in self.rooms:
            if r.name == room_type:
                return r
        return BuildingRoomRule.model_validate({"name": room_type})

    def kind(self, name: str) -> BuildingKind:
        for k in self.kinds:
            if k.name == name:
                return k
        raise KeyError(name)

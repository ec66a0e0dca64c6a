"""Typed requests and responses of the planner (the VLM's seat).

Every reasoning step the paper gives a prompt for is one method of
:class:`hsm.planner.base.Planner`, taking a ``*Request`` and returning the
matching response model below, so the offline rule planner and a VLM backend
are interchangeable. Responses are validated twice: by pydantic (shape, types,
ranges) and by :func:`check_response` against their request (ids that exist,
objects that are not missing). Units: metres, degrees (yaw counter-clockwise
about +Y seen from above), the project convention of :mod:`hsm.conventions`.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ..relations import Rel, parse_name, room_relations

ObjectKind = Literal["floor", "wall", "ceiling", "small"]

RELATIONS: tuple[str, ...] = tuple(r.value for r in Rel)
"""Every relation name a plan may use (:class:`hsm.relations.Rel`)."""
RelationName = Rel
ROOM_RELATIONS: frozenset[str] = frozenset(r.value for r in room_relations())
"""Relations whose target is the room itself (``target`` is ``None``)."""

MOTIF_TYPES = (
    "stack", "pile", "row", "grid", "pyramid", "wall_grid", "wall_vertical_column", "wall_horizontal_row",
    "face_to_face", "left_of", "in_front_of", "on_top", "surround", "rectangular_perimeter", "bed_setup",
    "on_each_side", "next_to", "single",
)
MotifType = Literal[
    "stack", "pile", "row", "grid", "pyramid", "wall_grid", "wall_vertical_column", "wall_horizontal_row",
    "face_to_face", "left_of", "in_front_of", "on_top", "surround", "rectangular_perimeter", "bed_setup",
    "on_each_side", "next_to", "single",
]
"""The paper's 17 motif programs plus ``single`` (one object on its own)."""

MAX_AMOUNT = 200
MAX_DIMENSION = 20.0
MAX_ROOM_SIZE = 30.0

Vec2 = tuple[float, float]
Dims = tuple[float, float, float]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


def _check_dims(v: Dims) -> Dims:
    if not all(math.isfinite(d) and 0 < d <= MAX_DIMENSION for d in v):
        raise ValueError(f"dimensions must be in (0, {MAX_DIMENSION}] m, got {list(v)}")
    return v


def _finite(v: Vec2) -> Vec2:
    if not all(math.isfinite(x) for x in v):
        raise ValueError(f"coordinates must be finite, got {list(v)}")
    return v


# --- requirement decomposition (``hsm plan``) -------------------------------------------------

ArrangementKind = Literal["grid", "row", "circle", "u_shape", "back_to_back", "along_walls"]


class ArrangementSpec(_Model):
    """How the text arranges the copies of one object ("200 chairs in 10 rows", "desks in a 4 by 6 grid")."""

    kind: ArrangementKind
    rows: int | None = Field(None, ge=1, le=50)
    cols: int | None = Field(None, ge=1, le=50)


class ObjectRequirement(_Model):
    """One kind of object the text asks for."""

    id: int = Field(ge=0)
    name: str = Field(min_length=1)
    """Canonical category name (see :mod:`hsm.categories`) or the text's own noun."""
    kind: ObjectKind
    amount: int = Field(1, ge=1, le=MAX_AMOUNT)
    parent: int | None = None
    """For small objects: id of the furniture requirement they go on."""
    dimensions: Dims
    """``(width, height, depth)`` metres."""
    description: str = ""
    attributes: list[str] = Field(default_factory=list)
    exact: bool = True
    """The count is exact ("two chairs"); ``False`` for "at least two", "several", a bare plural."""
    arrangement: ArrangementSpec | None = None
    """How the text arranges its copies, when it says ("in rows", "in a grid", "in a circle")."""

    _sane_dims = field_validator("dimensions")(classmethod(lambda cls, v: _check_dims(v)))


class Relation(_Model):
    subject: int
    relation: RelationName
    """A name of :class:`hsm.relations.Rel` (aliases such as ``"left"`` or ``"facing"`` are read as it)."""
    target: int | None = None
    """Requirement id of the reference object; ``None`` for relations to the room."""
    extra_target: int | None = None
    """Second reference for ternary relations (``middle_of`` A and B)."""

    @field_validator("relation", mode="before")
    @classmethod
    def _alias(cls, v: object) -> object:
        if isinstance(v, str) and v not in RELATIONS:
            try:
                return parse_name(v)
            except KeyError:
                return v  # pydantic reports the unknown name
        return v


class RequirementPlan(_Model):
    """The decomposition of a scene description (``hsm plan --json``)."""

    room_type: str
    objects: list[ObjectRequirement]
    relations: list[Relation] = Field(default_factory=list)
    notes: list[str] = Field(default_factory=list)
    """What the planner changed or could not read (capped counts, nothing recognised); not in ``plan_json``."""

    @model_validator(mode="after")
    def _ids(self) -> RequirementPlan:
        ids = [o.id for o in self.objects]
        if len(set(ids)) != len(ids):
            raise ValueError(f"object ids must be unique, got {ids}")
        known = set(ids)
        for o in self.objects:
            if o.parent is not None and (o.parent not in known or o.parent == o.id):
                raise ValueError(f"object {o.id} ({o.name}) has unknown parent id {o.parent}")
        for r in self.relations:
            for ref in (r.subject, r.target, r.extra_target):
                if ref is not None and ref not in known:
                    raise ValueError(f"relation {r.relation} refers to unknown object id {ref}")
        return self

    def by_id(self, rid: int) -> ObjectRequirement:
        for o in self.objects:
            if o.id == rid:
                return o
        raise KeyError(rid)

    def plan_json(self) -> dict:
        """The public ``hsm plan --json`` shape."""
        return {
            "room_type": self.room_type,
            "objects": [o.model_dump(mode="json") for o in self.objects],
            "relations": [
                {"subject": r.subject, "relation": r.relation, "target": r.target} for r in self.relations
            ],
        }


class DecomposeRequest(_Model):
    text: str = Field(min_length=1)


class DecomposedObject(_Model):
    """One entry of the paper's ``requirements_decompose`` answer."""

    id: int = Field(ge=0)
    name: str = Field(min_length=1)
    description: str = ""
    dimensions: Dims
    amount: int = Field(1, ge=1, le=MAX_AMOUNT)
    parent_object: int | None = None
    attributes: list[str] = Field(default_factory=list)

    _sane_dims = field_validator("dimensions")(classmethod(lambda cls, v: _check_dims(v)))


class DecomposeResponse(_Model):
    """The paper's decomposition answer: four lists by support level (plus optional relations)."""

    objects: list[DecomposedObject] = Field(default_factory=list)
    wall_objects: list[DecomposedObject] = Field(default_factory=list)
    ceiling_objects: list[DecomposedObject] = Field(default_factory=list)
    small_objects: list[DecomposedObject] = Field(default_factory=list)
    relations: list[Relation] = Field(default_factory=list)

    def to_plan(self, room_type: str) -> RequirementPlan:
        """Merge the four lists into one :class:`RequirementPlan` (raises ``ValueError`` on bad ids)."""
        objs = []
        for kind, items in (("floor", self.objects), ("wall", self.wall_objects),
                            ("ceiling", self.ceiling_objects), ("small", self.small_objects)):
            for o in items:
                objs.append(ObjectRequirement(id=o.id, name=o.name, kind=kind, amount=o.amount,
                                              parent=o.parent_object if kind == "small" else None,
                                              dimensions=o.dimensions, description=o.description,
                                              attributes=o.attributes))
        if not objs:
            raise ValueError("the decomposition lists no objects at all")
        for o in objs:
            if o.kind == "small" and o.parent is None:
                raise ValueError(f"small object {o.id} ({o.name}) needs a parent_object id")
            if o.parent is not None and any(p.id == o.parent and p.kind == "small" and p.parent is None
                                            for p in objs):
                raise ValueError(f"small object {o.id} ({o.name}) sits on an unsupported small object")
        return RequirementPlan(room_type=room_type, objects=objs, relations=self.relations)


# --- scene level ----------------------------------------------------------------------

class RoomTypeRequest(_Model):
    text: str = Field(min_length=1)


class RoomTypeResponse(_Model):
    room_type: str = Field(min_length=1, max_length=80)


class RoomBoundaryRequest(_Model):
    text: str
    room_type: str
    plan: RequirementPlan
    seed: int = 0


class RoomProposal(_Model):
    """A room boundary: vertices clockwise from (0, 0) seen from above, height, door and windows (XZ points)."""

    room_height: float = Field(2.5, gt=1.8, le=6.0)
    room_vertices: list[Vec2] = Field(min_length=3, max_length=32)
    door_location: Vec2
    window_locations: list[Vec2] = Field(default_factory=list, max_length=12)

    @model_validator(mode="after")
    def _shape(self) -> RoomProposal:
        v = [_finite(p) for p in self.room_vertices]
        if abs(v[0][0]) > 1e-6 or abs(v[0][1]) > 1e-6:
            raise ValueError(f"room_vertices must start at (0, 0), got {list(v[0])}")
        xs = [p[0] for p in v]
        zs = [p[1] for p in v]
        if max(xs) - min(xs) > MAX_ROOM_SIZE or max(zs) - min(zs) > MAX_ROOM_SIZE:
            raise ValueError(f"room is larger than {MAX_ROOM_SIZE} m across")
        # shoelace in (x, z): clockwise seen from above (+Y up, right-handed) is negative x-z area, so flip it
        area2 = -sum(v[i][0] * v[(i + 1) % len(v)][1] - v[(i + 1) % len(v)][0] * v[i][1] for i in range(len(v)))
        if area2 <= 0:
            raise ValueError("room_vertices must be clockwise seen from above (e.g. (0,0),(0,d),(w,d),(w,0))")
        if area2 / 2 < 2.0:
            raise ValueError(f"room area {area2 / 2:.2f} m² is too small (< 2 m²)")
        _finite(self.door_location)
        for w in self.window_locations:
            _finite(w)
        return self


class DescribeRoomRequest(_Model):
    room_type: str
    room_vertices: list[Vec2]
    door_location: Vec2 | None = None
    window_locations: list[Vec2] = Field(default_factory=list)
    image_png: bytes | None = None
    """Optional floor-plan rendering (PNG bytes)."""


class FunctionalZone(_Model):
    name: str = Field(min_length=1)
    location: str = ""
    objects: list[str] = Field(default_factory=list)


class RoomDescription(_Model):
    description: str = Field(min_length=1)
    zones: list[FunctionalZone] = Field(default_factory=list)


# --- furniture level: scene motifs --------------------------------------------------------

class ObjectRef(_Model):
    id: int
    amount: int = Field(1, ge=1, le=MAX_AMOUNT)


class MotifGroupingRequest(_Model):
    """Group the objects of one support region (``floor``, ``wall``, ``ceiling`` or a surface) into motifs."""

    text: str
    room_type: str
    region: str = "floor"
    objects: list[ObjectRequirement] = Field(min_length=1)
    relations: list[Relation] = Field(default_factory=list)


class Arrangement(_Model):
    id: str = Field(min_length=1)
    area_name: str = ""
    description: str = Field(min_length=1)
    furniture: list[ObjectRef] = Field(min_length=1)
    total_footprint: Dims
    clearance: float = Field(0.5, ge=0, le=5)
    motif_type: MotifType = "single"
    rationale: str = ""

    _sane_dims = field_validator("total_footprint")(classmethod(lambda cls, v: _check_dims(v)))


class MotifGrouping(_Model):
    arrangements: list[Arrangement] = Field(min_length=1)


class MotifObject(_Model):
    name: str = Field(min_length=1)
    amount: int = Field(1, ge=1, le=MAX_AMOUNT)
    dimensions: Dims | None = None
    arrangement: ArrangementSpec | None = None
    """How the text arranges its copies ("in 8 rows"), when it says."""


class MotifHierarchyRequest(_Model):
    description: str = Field(min_length=1)
    objects: list[MotifObject] = Field(min_length=1)


class MotifNodeSpec(_Model):
    """One node of a motif hierarchy: a motif program over objects and/or child motifs."""

    motif_type: MotifType
    description: str = ""
    objects: list[MotifObject] = Field(default_factory=list)
    children: list[MotifNodeSpec] = Field(default_factory=list)

    def object_counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for o in self.objects:
            out[o.name] = out.get(o.name, 0) + o.amount
        for c in self.children:
            for k, n in c.object_counts().items():
                out[k] = out.get(k, 0) + n
        return out


class MotifHierarchy(_Model):
    """The paper's four steps: primary arrangement, remaining ones, their composition, and validation."""

    primary: MotifNodeSpec
    remaining: list[MotifNodeSpec] = Field(default_factory=list)
    composition: MotifNodeSpec
    valid: bool = True
    reason: str = ""


class MotifRelation(_Model):
    """A stated relation between two objects of one motif group, by their labels."""

    subject: str
    relation: Rel
    target: str


class MotifCallRequest(_Model):
    motif_type: MotifType
    description: str
    objects: list[MotifObject] = Field(min_length=1)
    """The group's objects; their names are the labels the call must use."""
    wall: bool = False
    """The group hangs on a wall (use the wall motifs)."""
    spacing: float | None = Field(None, ge=0, le=5)
    """Preferred gap (m) between the members of a one-type row."""
    relations: list[MotifRelation] = Field(default_factory=list)
    """The text's relations between the group's objects ("the nightstand to the left of the bed"); left and
    right as seen facing the reference's front (:mod:`hsm.relations.sides`)."""


ArgValue = str | int | float | bool | list[float] | list[str] | None


class MotifCall(_Model):
    """Arguments for one motif program (never code: a typed call)."""

    motif_type: MotifType
    arguments: dict[str, ArgValue] = Field(default_factory=dict)
    call: str | None = Field(None, max_length=4000)
    """The motif-library call that builds the group, e.g. ``surround(center="table", item="chair", count=4)``
    (nested calls allowed as arguments). Parsed with ``ast`` and checked against the motif's typed
    signature (:func:`hsm.motifs.calls.parse_call`), never executed."""


class ViewImage(_Model):
    name: str
    """``top``, ``front``, ... (orthographic views)."""
    png: bytes


class MotifValidationRequest(_Model):
    description: str
    views: list[ViewImage] = Field(default_factory=list)
    object_counts: dict[str, int] = Field(default_factory=dict)


class MotifValidation(_Model):
    valid: bool
    reason: str = ""
    checked: bool = True
    """``False`` when the planner could not judge (e.g. the offline planner has no eyes)."""


class MotifBox(_Model):
    id: str
    extents: Dims
    """``(width, height, depth)`` metres of the motif's bounding box, front facing +Z."""
    objects: list[str] = Field(default_factory=list)
    against_wall: bool = False
    ignore_collision: bool = False
    facing: str | None = None
    """Id of another motif this one should face."""
    in_front_of: str | None = None
    """Id of a motif whose front this one stands in (a coffee table in front of a sofa)."""
    under: str | None = None
    """Id of a motif this one lies under, centred on it (a rug under the coffee table)."""
    near_door: bool = False
    """The text puts it by the door ("a reception desk by the entrance")."""


class PlacementRequest(_Model):
    """Initial placement of motifs in one region (the floor, given as the room boundary)."""

    room_type: str
    room_vertices: list[Vec2] = Field(min_length=3)
    door_location: Vec2 | None = None
    window_locations: list[Vec2] = Field(default_factory=list)
    motifs: list[MotifBox] = Field(min_length=1)
    image_png: bytes | None = None
    seed: int = 0

    @model_validator(mode="after")
    def _refs(self) -> PlacementRequest:
        ids = [m.id for m in self.motifs]
        if len(set(ids)) != len(ids):
            raise ValueError(f"motif ids must be unique, got {ids}")
        for m in self.motifs:
            for ref in (m.facing, m.in_front_of, m.under):
                if ref is not None and (ref not in ids or ref == m.id):
                    raise ValueError(f"motif {m.id!r} refers to unknown motif {ref!r}")
        return self


class MotifPlacement(_Model):
    id: str
    position: Vec2
    rotation: float = 0.0
    """Yaw (deg) counter-clockwise about +Y; 0 = front towards +Z."""
    wall_alignment: bool = False
    wall_alignment_id: int | None = None
    ignore_collision: bool = False
    rationale: str = ""

    @field_validator("rotation")
    @classmethod
    def _rot(cls, v: float) -> float:
        if not math.isfinite(v):
            raise ValueError("rotation must be finite")
        return v % 360.0


class PlacementResponse(_Model):
    positions: list[MotifPlacement] = Field(min_length=1)


class ExtraObjectsRequest(_Model):
    room_type: str
    existing: list[str] = Field(default_factory=list)
    occupancy: float = Field(0.0, ge=0, le=1)
    max_new: int = Field(3, ge=1, le=10)


class ExtraObjects(_Model):
    objects: list[DecomposedObject] = Field(default_factory=list)


# --- small-object level --------------------------------------------------------------------

class FurnitureInfo(_Model):
    id: int
    name: str
    dimensions: Dims
    has_surface: bool = True


class SmallHostsRequest(_Model):
    room_type: str
    text: str = ""
    furniture: list[FurnitureInfo] = Field(min_length=1)
    planned: dict[int, list[str]] = Field(default_factory=dict)
    """Furniture id -> small objects the text already puts on it."""


class HostChoice(_Model):
    id: int
    suggestions: list[str] = Field(default_factory=list)
    """Small objects that commonly go on it (names)."""


class SmallHosts(_Model):
    hosts: list[HostChoice] = Field(default_factory=list)


class SurfaceInfo(_Model):
    layer: int = Field(ge=0)
    """0 is the highest layer."""
    surface: int = Field(ge=0)
    height: float = Field(ge=0)
    space_above: float = Field(gt=0)
    width: float = Field(gt=0)
    depth: float = Field(gt=0)


class SmallDistributionRequest(_Model):
    furniture: FurnitureInfo
    room_type: str = ""
    surfaces: list[SurfaceInfo] = Field(min_length=1)
    objects: list[ObjectRequirement] = Field(min_length=1)


class SurfaceAssignment(_Model):
    object_id: int
    layer: int = Field(ge=0)
    surface: int = Field(ge=0)
    amount: int = Field(ge=1, le=MAX_AMOUNT)


class SmallDistribution(_Model):
    assignments: list[SurfaceAssignment] = Field(min_length=1)


class SmallPlacementRequest(_Model):
    furniture: FurnitureInfo
    surface: SurfaceInfo
    motifs: list[MotifBox] = Field(min_length=1)
    surrounding: list[tuple[str, Vec2]] = Field(default_factory=list)
    """Names and surface-frame XZ positions of nearby objects (chairs around a table)."""
    image_png: bytes | None = None


class SmallPlacement(_Model):
    id: str
    position: Vec2
    """Surface-frame ``(x, z)`` metres, origin at the surface centre, +Z back."""
    angle: float | None = None
    facing: str | None = None


class SmallPlacementResponse(_Model):
    placements: list[SmallPlacement] = Field(min_length=1)


# --- request-aware checks --------------------------------------------------------------------

def check_response(request: BaseModel, response: BaseModel) -> None:
    """Raise ``ValueError`` (one line, fit to feed back to a model) when ``response`` contradicts ``request``."""
    if isinstance(response, DecomposeResponse):
        ids = [o.id for lst in (response.objects, response.wall_objects, response.ceiling_objects,
                                response.small_objects) for o in lst]
        if len(set(ids)) != len(ids):
            raise ValueError(f"object ids must be unique across all four lists, got {ids}")
    elif isinstance(response, MotifGrouping) and isinstance(request, MotifGroupingRequest):
        known = {o.id: o.amount for o in request.objects}
        used: dict[int, int] = {}
        for a in response.arrangements:
            for f in a.furniture:
                if f.id not in known:
                    raise ValueError(f"arrangement {a.id!r} uses unknown object id {f.id} (known: {sorted(known)})")
                used[f.id] = used.get(f.id, 0) + f.amount
        missing = [i for i in known if i not in used]
        if missing:
            raise ValueError(f"objects {missing} are in no arrangement; every object must be used")
        over = [i for i, n in used.items() if n > known[i]]
        if over:
            raise ValueError(f"objects {over} are used more times than requested")
    elif isinstance(response, MotifHierarchy) and isinstance(request, MotifHierarchyRequest):
        want = {o.name: 0 for o in request.objects}
        for o in request.objects:
            want[o.name] += o.amount
        got = response.composition.object_counts()
        unknown = sorted(set(got) - set(want))
        if unknown:
            raise ValueError(f"the hierarchy uses objects not in the request: {unknown}")
        wrong = {k: (got.get(k, 0), n) for k, n in want.items() if got.get(k, 0) != n}
        if wrong:
            raise ValueError("object counts in the hierarchy differ from the request (got, wanted): "
                             + ", ".join(f"{k} {g}/{n}" for k, (g, n) in sorted(wrong.items())))
    elif isinstance(response, MotifCall) and isinstance(request, MotifCallRequest):
        if response.motif_type != request.motif_type:
            raise ValueError(f"asked for a {request.motif_type} call, got {response.motif_type}")
    elif isinstance(response, PlacementResponse) and isinstance(request, PlacementRequest):
        known = {m.id for m in request.motifs}
        got = [p.id for p in response.positions]
        unknown = sorted(set(got) - known)
        if unknown:
            raise ValueError(f"positions for unknown motif ids {unknown} (known: {sorted(known)})")
        missing = sorted(known - set(got))
        if missing:
            raise ValueError(f"no position for motifs {missing}")
        n_walls = len(request.room_vertices)
        for p in response.positions:
            if p.wall_alignment_id is not None and not 0 <= p.wall_alignment_id < n_walls:
                raise ValueError(f"motif {p.id}: wall_alignment_id {p.wall_alignment_id} is not in 0..{n_walls - 1}")
    elif isinstance(response, SmallHosts) and isinstance(request, SmallHostsRequest):
        known = {f.id for f in request.furniture}
        bad = sorted({h.id for h in response.hosts} - known)
        if bad:
            raise ValueError(f"unknown furniture ids {bad} (known: {sorted(known)})")
    elif isinstance(response, SmallDistribution) and isinstance(request, SmallDistributionRequest):
        known = {o.id: o.amount for o in request.objects}
        spots = {(s.layer, s.surface) for s in request.surfaces}
        total: dict[int, int] = {}
        for a in response.assignments:
            if a.object_id not in known:
                raise ValueError(f"unknown small object id {a.object_id} (known: {sorted(known)})")
            if (a.layer, a.surface) not in spots:
                raise ValueError(f"layer {a.layer} surface {a.surface} does not exist on {request.furniture.name}")
            total[a.object_id] = total.get(a.object_id, 0) + a.amount
        wrong = {i: (total.get(i, 0), n) for i, n in known.items() if total.get(i, 0) != n}
        if wrong:
            raise ValueError("assigned amounts differ from the request (got/wanted): "
                             + ", ".join(f"#{i} {g}/{n}" for i, (g, n) in sorted(wrong.items())))
    elif isinstance(response, SmallPlacementResponse) and isinstance(request, SmallPlacementRequest):
        known = {m.id for m in request.motifs}
        missing = sorted(known - {p.id for p in response.placements})
        if missing:
            raise ValueError(f"no placement for {missing}")
        hw, hd = request.surface.width / 2, request.surface.depth / 2
        for p in response.placements:
            if p.id not in known:
                raise ValueError(f"placement for unknown motif id {p.id!r}")
            if abs(p.position[0]) > hw + 1e-6 or abs(p.position[1]) > hd + 1e-6:
                raise ValueError(f"{p.id} at {list(p.position)} is off the {2 * hw:.2f} × {2 * hd:.2f} m surface")
    elif isinstance(response, ExtraObjects) and isinstance(request, ExtraObjectsRequest):
        if len(response.objects) > request.max_new:
            raise ValueError(f"at most {request.max_new} new objects, got {len(response.objects)}")

MotifNodeSpec.model_rebuild()

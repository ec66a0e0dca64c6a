"""Typed requests and responses of the planner (the VLM's seat).

Every reasoning step of the pipeline is one method of
:class:`hsm.planner.base.Planner`, taking and returning these models, so a
rule-based planner and a VLM backend are interchangeable.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

ObjectKind = Literal["floor", "wall", "ceiling", "small"]

RELATIONS = (
    "in_front_of", "behind", "face_to", "next_to", "side_of", "left_of", "right_of", "on_top", "under",
    "above", "surround", "middle_of", "against_wall", "on_wall", "corner_of_room", "middle_of_room",
    "next_to_window", "next_to_door", "hang_from_ceiling",
)
RelationName = Literal[
    "in_front_of", "behind", "face_to", "next_to", "side_of", "left_of", "right_of", "on_top", "under",
    "above", "surround", "middle_of", "against_wall", "on_wall", "corner_of_room", "middle_of_room",
    "next_to_window", "next_to_door", "hang_from_ceiling",
]

MAX_AMOUNT = 200
MAX_DIMENSION = 20.0


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ObjectRequirement(_Model):
    """One kind of object the text asks for."""

    id: int
    name: str
    """Canonical category name (see :mod:`hsm.categories`) or the text's own noun."""
    kind: ObjectKind
    amount: int = Field(1, ge=1, le=MAX_AMOUNT)
    parent: int | None = None
    """For small objects: id of the furniture requirement they go on."""
    dimensions: tuple[float, float, float]
    """``(width, height, depth)`` metres."""
    description: str = ""
    attributes: list[str] = Field(default_factory=list)

    @field_validator("dimensions")
    @classmethod
    def _sane_dims(cls, v: tuple[float, float, float]) -> tuple[float, float, float]:
        if not all(0 < d <= MAX_DIMENSION for d in v):
            raise ValueError(f"dimensions must be in (0, {MAX_DIMENSION}] m, got {list(v)}")
        return v


class Relation(_Model):
    subject: int
    relation: RelationName
    target: int | None = None
    """Requirement id of the reference object; ``None`` for relations to the room."""
    extra_target: int | None = None
    """Second reference for ternary relations (``middle_of`` A and B)."""


class RequirementPlan(_Model):
    """The decomposition of a scene description (``hsm plan --json``)."""

    room_type: str
    objects: list[ObjectRequirement]
    relations: list[Relation] = Field(default_factory=list)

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


class RoomRequest(_Model):
    text: str
    room_type: str
    plan: RequirementPlan


class RoomProposal(_Model):
    """A room boundary: vertices clockwise from (0, 0) seen from above, plus openings."""

    vertices: list[tuple[float, float]]
    height: float = 2.7
    doors: list[dict] = Field(default_factory=list)
    windows: list[dict] = Field(default_factory=list)

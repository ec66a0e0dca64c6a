"""Typed buildings: what the text asks for (:class:`BuildingRequest`) and the floor plan (:class:`Building`).

Coordinates follow :mod:`hsm.conventions`: metres, floor XZ, polygons as ``(x, z)`` pairs.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

OUTSIDE = "outside"
"""What an entrance door connects a room to."""

Vec2 = tuple[float, float]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class RoomRequest(_Model):
    """One room the text asks for, with the text of its own that the single-room pipeline furnishes."""

    id: str
    room_type: str
    text: str
    """The room's own description ("A kitchen with a fridge and a stove.")."""
    qualifier: str = ""
    """Words before the room's name ("kids", "master", "guest")."""
    attached_to: str | None = None
    """The room it opens off ("an en-suite bathroom": its bedroom's id)."""
    named: bool = True
    """The text names it (``False``: added by the building kind's defaults or as a corridor)."""


class BuildingRequest(_Model):
    """A description read as a building: its kind and rooms, and the adjacencies the text asks for."""

    kind: str
    text: str
    rooms: list[RoomRequest]
    adjacent: list[tuple[str, str]] = Field(default_factory=list)
    """Room ids the text puts next to each other ("adjacent to the bedroom, the bathroom ...")."""
    notes: list[str] = Field(default_factory=list)


class BuildingRoom(_Model):
    """A room of the floor plan."""

    id: str
    room_type: str
    text: str = ""
    vertices: list[Vec2]
    height: float = 2.7


class BuildingDoor(_Model):
    """A door: ``connects`` two room ids, or ``"outside"`` and a room id (the entrance)."""

    id: str
    connects: tuple[str, str]
    position: Vec2
    """Centre of the opening, in the middle of the wall (x, z)."""
    width: float = 0.9
    height: float = 2.1


class BuildingWindow(_Model):
    """A window on an exterior wall of a room."""

    id: str
    room_id: str
    position: Vec2
    width: float = 1.2
    height: float = 1.2
    sill: float = 0.9


class Building(_Model):
    """A floor plan: rooms, doors and windows (from the solver or a user's ``--house`` file)."""

    kind: str = "building"
    rooms: list[BuildingRoom]
    doors: list[BuildingDoor] = Field(default_factory=list)
    windows: list[BuildingWindow] = Field(default_factory=list)
    notes: list[str] = Field(default_factory=list)

    def room(self, room_id: str) -> BuildingRoom:
        for r in self.rooms:
            if r.id == room_id:
                return r
        raise KeyError(room_id)

    def entrances(self) -> list[BuildingDoor]:
        return [d for d in self.doors if OUTSIDE in d.connects]

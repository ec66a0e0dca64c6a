"""One scene of the whole building from its furnished rooms.

Every id of a room's scene (objects, motifs, support regions) is prefixed with ``<room id>/`` so that ids stay
unique, and every object and unplaced item gets its ``room_id``. The scene's ``room`` is the building's
footprint (a rectangle round every room, with the entrances on it); ``rooms`` and ``doors`` hold the plan.
"""

from __future__ import annotations

from typing import Any

from ..room import Opening, Room
from ..scene import (
    HouseDoor,
    HouseRoom,
    HouseWindow,
    MotifNode,
    RelationCheck,
    Report,
    Scene,
    SceneObject,
    SupportRegion,
    UnplacedItem,
)
from .geometry import wall_hit
from .models import Building


def _p(room_id: str, value: str | None) -> str | None:
    return None if value is None else f"{room_id}/{value}"


def _object(room_id: str, o: SceneObject) -> SceneObject:
    support = (
        None
        if o.support is None
        else o.support.model_copy(
            update={"region_id": _p(room_id, o.support.region_id), "parent_id": _p(room_id, o.support.parent_id)}
        )
    )
    return o.model_copy(
        update={"id": _p(room_id, o.id), "support": support, "motif_id": _p(room_id, o.motif_id), "room_id": room_id}
    )


def _motif(room_id: str, m: MotifNode) -> MotifNode:
    return m.model_copy(
        update={
            "id": _p(room_id, m.id),
            "object_ids": [f"{room_id}/{i}" for i in m.object_ids],
            "children": [_motif(room_id, c) for c in m.children],
        }
    )


def _region(room_id: str, r: SupportRegion) -> SupportRegion:
    return r.model_copy(update={"id": _p(room_id, r.id), "owner_id": _p(room_id, r.owner_id)})


def _relation(room_id: str, c: RelationCheck) -> RelationCheck:
    return c.model_copy(
        update={
            "subject": f"{room_id}/{c.subject}",
            "target": _p(room_id, c.target),
            "extra_target": _p(room_id, c.extra_target),
            "objects": [f"{room_id}/{i}" for i in c.objects],
        }
    )


def footprint(building: Building, margin: float) -> Room:
    """The rectangle round every room (``margin``: half the wall thickness), with the entrances that lie on it."""
    xs = [x for r in building.rooms for x, _ in r.vertices]
    zs = [z for r in building.rooms for _, z in r.vertices]
    x0, z0, x1, z1 = min(xs) - margin, min(zs) - margin, max(xs) + margin, max(zs) + margin
    verts = [
        (round(x0, 4), round(z0, 4)),
        (round(x0, 4), round(z1, 4)),
        (round(x1, 4), round(z1, 4)),
        (round(x1, 4), round(z0, 4)),
    ]
    doors = []
    for d in building.entrances():
        hit = wall_hit(verts, d.position, 0.02)
        if hit is not None:
            doors.append(
                Opening(id=d.id, kind="door", wall=hit[0], position=round(hit[1], 4), width=d.width, height=d.height)
            )
    height = max(r.height for r in building.rooms)
    return Room(vertices=verts, height=height, doors=doors, room_type=building.kind)


def house_scene(
    text: str, seed: int, options: dict[str, Any], building: Building, scenes: list[Scene], margin: float
) -> Scene:
    """The building's scene: every room's objects, motifs and regions under prefixed ids, and the plan."""
    objects: list[SceneObject] = []
    motifs: list[MotifNode] = []
    regions: list[SupportRegion] = []
    report = Report(warnings=list(building.notes))
    for r, sc in zip(building.rooms, scenes, strict=True):
        objects += [_object(r.id, o) for o in sc.objects]
        motifs += [_motif(r.id, m) for m in sc.motifs]
        regions += [_region(r.id, g) for g in sc.regions]
        rep = sc.report
        report.unplaced += [u.model_copy(update={"room_id": r.id}) for u in rep.unplaced]
        report.substitutions += rep.substitutions
        report.warnings += [f"{r.id}: {w}" for w in rep.warnings]
        report.moved += [f"{r.id}/{m}" for m in rep.moved]
        report.relations += [_relation(r.id, c) for c in rep.relations]
    rooms = [
        HouseRoom(
            id=r.id,
            room_type=r.room_type,
            vertices=r.vertices,
            height=r.height,
            text=r.text,
            windows=[
                HouseWindow(id=w.id, position=w.position, width=w.width, height=w.height, sill=w.sill)
                for w in building.windows
                if w.room_id == r.id
            ],
        )
        for r in building.rooms
    ]
    doors = [
        HouseDoor(id=d.id, connects=d.connects, position=d.position, width=d.width, height=d.height)
        for d in building.doors
    ]
    return Scene(
        text=text,
        seed=seed,
        options=options,
        room=footprint(building, margin),
        objects=objects,
        motifs=motifs,
        regions=regions,
        report=report,
        rooms=rooms,
        doors=doors,
    )


def building_of(scene: Scene) -> Building:
    """The floor plan a building scene holds."""
    from .models import BuildingDoor, BuildingRoom, BuildingWindow

    assert scene.rooms is not None
    return Building(
        kind=scene.room.room_type,
        rooms=[
            BuildingRoom(id=r.id, room_type=r.room_type, text=r.text, vertices=r.vertices, height=r.height)
            for r in scene.rooms
        ],
        doors=[
            BuildingDoor(id=d.id, connects=d.connects, position=d.position, width=d.width, height=d.height)
            for d in scene.doors or []
        ],
        windows=[
            BuildingWindow(id=w.id, room_id=r.id, position=w.position, width=w.width, height=w.height, sill=w.sill)
            for r in scene.rooms
            for w in r.windows
        ],
    )


__all__ = ["UnplacedItem", "building_of", "footprint", "house_scene"]

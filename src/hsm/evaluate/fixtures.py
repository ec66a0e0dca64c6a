"""Hand-built scenes of plain boxes, for tests and examples whose metric values are known exactly."""

from __future__ import annotations

from ..room import Opening, Room
from ..scene import AssetRef, Scene, SceneObject, Transform


def box_object(oid: str, category: str, position: tuple[float, float, float], dims: tuple[float, float, float],
               yaw: float = 0.0, level: str = "floor", **kw) -> SceneObject:
    """A plain box of ``dims = (w, h, d)`` metres with its bottom centre at ``position``."""
    return SceneObject(id=oid, category=category, level=level, asset=AssetRef(source="box", id="box"),
                       transform=Transform(position=position, yaw_deg=yaw), dimensions=dims, **kw)


def box_room(width: float = 4.0, depth: float = 4.0, height: float = 2.7, doors: list[Opening] | None = None,
             windows: list[Opening] | None = None) -> Room:
    """Axis-aligned ``width × depth`` room with corner (0, 0); walls 0: x=0, 1: z=depth, 2: x=width, 3: z=0."""
    return Room(vertices=[(0.0, 0.0), (0.0, depth), (width, depth), (width, 0.0)], height=height,
                doors=doors or [], windows=windows or [])


def box_scene(objects: list[SceneObject], room: Room | None = None, text: str = "a test scene") -> Scene:
    return Scene(text=text, room=room or box_room(), objects=objects)

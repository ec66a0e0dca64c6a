"""A building from text or from a user's floor plan: plan, furnish every room, merge, check.

:func:`generate_house` is the building's ``hsm.generate``: a pure function of (text or plan, options, seed),
so the same inputs give the same ``scene.json`` bytes whichever executor furnishes the rooms.
"""

from __future__ import annotations

import logging
from concurrent.futures import Executor
from dataclasses import dataclass

from ..knowledge import current, using
from ..pipeline.options import GenerateOptions
from ..scene import Scene
from .checks import check_building
from .doors import move_blocked_doors
from .floorplan import plan_floor, room_areas
from .furnish import furnish, room_jobs
from .geometry import door_reach
from .merge import house_scene
from .models import Building, BuildingRequest
from .parse import read_building

log = logging.getLogger("hsm.building")


@dataclass
class House:
    scene: Scene
    building: Building
    rooms: list[tuple[str, Scene, str]]
    """Each room's id, its one-room scene and its log."""


def plan_building(req: BuildingRequest) -> Building:
    kb = current()
    areas = room_areas(req, kb)
    for r, a in zip(req.rooms, areas, strict=True):
        log.info(
            "room %s: %s, %.1f m² wanted, text %r%s",
            r.id,
            r.room_type,
            a,
            r.text,
            f", opens off {r.attached_to}" if r.attached_to else "",
        )
    return plan_floor(req, kb, areas)


def generate_house(
    text: str,
    building: Building | None = None,
    seed: int = 0,
    options: GenerateOptions | None = None,
    executor: Executor | None = None,
) -> House:
    """The furnished building ``text`` describes (or the floor plan ``building``, furnished)."""
    options = options or GenerateOptions()
    with using(options.knowledge):
        kb = current()
        if building is None:
            req = read_building(text, kb)
            if req is None:
                from ..errors import InputError

                raise InputError("the text describes one room, not a building")
            log.info("building: %s, %d rooms: %s", req.kind, len(req.rooms), ", ".join(r.id for r in req.rooms))
            for note in req.notes:
                log.info("building note: %s", note)
            building = plan_building(req)
        reach = door_reach(building)
        jobs = room_jobs(building, seed, options.as_dict(), reach)
    results = furnish(jobs, executor)

    def again(b: Building, ids: list[str]) -> list[tuple[Scene, str]]:
        with using(options.knowledge):
            todo = [j for j in room_jobs(b, seed, options.as_dict(), reach) if j.room_id in ids]
        return furnish(sorted(todo, key=lambda j: ids.index(j.room_id)), executor)

    with using(options.knowledge):
        clearance = current().buildings.door_corner_clearance
        # a door the room's furniture blocks moves along its shared wall (both its rooms furnished again)
        building, results = move_blocked_doors(building, results, reach, clearance, again)
        house = house_scene(
            text, seed, options.as_dict(), building, [s for s, _ in results], kb.buildings.wall_thickness / 2
        )
        checks = check_building(building, house)
    house.report.checks = checks
    for c in checks:
        log.info("check %s: %s (%s)", c.name, "passed" if c.passed else "FAILED", c.detail)
    rooms = [(r.id, s, lg) for r, (s, lg) in zip(building.rooms, results, strict=True)]
    return House(scene=house, building=building, rooms=rooms)

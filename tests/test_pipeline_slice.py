"""The end-to-end slice: furniture named in the text is placed validly."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import Polygon

import hsm
from hsm import categories as cats
from hsm.room import rectangle_room

PROMPTS = [
    "A bedroom with a double bed against the wall, two nightstands, a wardrobe, a desk with an office chair.",
    "A living room with a three-seat sofa, a coffee table, a TV stand, two armchairs, a bookshelf and a rug.",
    "A dining room with a dining table, six chairs, a sideboard and a plant.",
    "A small bathroom with a bathtub, a toilet and a sink.",
]


def _fp(o):
    return Polygon(o.footprint())


@pytest.mark.parametrize("text", PROMPTS)
def test_named_furniture_is_placed_inside_without_overlap(text):
    scene = hsm.generate(text, seed=0)
    plan = hsm.planner.get_planner().decompose(text)
    room_poly = scene.room.polygon().buffer(1e-6)
    floor = [o for o in scene.objects if o.level == "floor"]
    # every requested floor object is placed or reported
    for r in plan.objects:
        if r.kind != "floor":
            continue
        placed = sum(o.requirement_id == r.id for o in floor)
        reported = sum(u.requested - u.placed for u in scene.report.unplaced if u.requirement_id == r.id)
        assert placed + reported == r.amount, r.name
        assert placed == r.amount, f"{r.name} not placed: {scene.report.unplaced}"
    rug_tops = {0.0} | {o.top() for o in floor if o.category in ("rug", "play_mat")}
    for o in floor:
        assert room_poly.contains(_fp(o)), o.id
        assert any(abs(o.transform.position[1] - t) < 1e-9 for t in rug_tops), o.id  # on the floor or a rug
    solid = [o for o in floor if not cats.get(o.category).ignore_collision]
    for i, a in enumerate(solid):
        for b in solid[i + 1:]:
            assert _fp(a).intersection(_fp(b)).area < 1e-6, (a.id, b.id)
    for box in scene.room.door_clearance_boxes():
        for o in solid:
            assert _fp(o).intersection(box).area < 1e-6, f"{o.id} blocks the door"


def test_wall_furniture_stands_against_walls():
    scene = hsm.generate(PROMPTS[0], seed=0)
    walls = scene.room.walls()
    for o in scene.objects:
        if o.level != "floor" or not cats.get(o.category).against_wall:
            continue
        fp = o.footprint()
        back_dist = min(min(float(np.min((fp - w.start) @ w.inward)) for w in walls
                            if np.allclose(o.transform.yaw_deg, w.facing_yaw, atol=1e-6)), 1e9)
        assert back_dist < 0.05, f"{o.id} is not against a wall"


def test_deterministic_with_seed():
    a = hsm.generate(PROMPTS[1], seed=5).to_json()
    b = hsm.generate(PROMPTS[1], seed=5).to_json()
    assert a == b


def test_too_much_furniture_is_reported_not_dropped():
    room = rectangle_room(3.0, 3.0)
    scene = hsm.generate("a room with eight wardrobes and six beds", room=room, seed=0)
    placed = sum(o.category in ("wardrobe", "bed") for o in scene.objects)
    reported = sum(u.requested - u.placed for u in scene.report.unplaced if u.name in ("wardrobe", "bed"))
    assert placed + reported == 14
    assert reported > 0
    assert all(u.reason for u in scene.report.unplaced)


def test_wall_objects_hang_flat_on_the_wall_inside_the_room():
    scene = hsm.generate("a living room with a sofa, a tv on the wall, a mirror, a clock and two paintings", seed=1)
    wall_objs = [o for o in scene.objects if o.level == "wall"]
    assert len(wall_objs) == 5
    room_poly = scene.room.polygon().buffer(1e-6)
    for o in wall_objs:
        assert room_poly.contains(_fp(o)), o.id
        wall = scene.room.walls()[int(o.support.region_id.split("_")[1])]
        back = float(np.min((o.footprint() - wall.start) @ wall.inward))
        assert 0.0 <= back <= 0.01, (o.id, back)
        assert 0.0 < o.bottom() and o.top() < scene.room.height

"""Buildings: reading them from text, the floor-plan solver, --house plan files, the house scene and its checks."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

from hsm.building.checks import connected, no_overlap
from hsm.building.floorplan import plan_floor, room_areas
from hsm.building.geometry import door_reach, single_room
from hsm.building.models import OUTSIDE, Building
from hsm.building.parse import read_building
from hsm.building.plan_file import read_plan
from hsm.errors import RoomError
from hsm.knowledge import current

REPO = Path(__file__).resolve().parents[1]

FAMILY = (
    "A family home with two kids bedrooms, a master bedroom with an attached walk-in closet and an en-suite "
    "bathroom, a living room, a kitchen next to the dining room and a hallway. The kitchen has a fridge, a "
    "stove and a dishwasher. The first kids bedroom has a bunk bed; the second has a single bed and a desk."
)
HOTEL = "A small hotel with a lobby and four guest bedrooms with en-suite bathrooms."
CLINIC = "A clinic with a waiting room, four exam rooms and a corridor. Each exam room has an exam table and a sink."
FLAT = "A small apartment with a bedroom, a living room with a sofa, a kitchen and a bathroom."
RESTAURANT = "A restaurant with its kitchen. The restaurant has 10 tables with four chairs each."


def _rooms(text: str) -> dict[str, tuple[str, str | None, str]]:
    b = read_building(text)
    assert b is not None
    return {r.id: (r.room_type, r.attached_to, r.text) for r in b.rooms}


# --- reading ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "A bedroom with a double bed and two nightstands.",
        "An open kitchen and dining area: a kitchen island with four bar stools.",
        "A primary school classroom with desks in rows, the teacher's desk at the front and a reading corner.",
        "A living room with a sofa, a TV and a cosy reading nook by the window.",
        "A basement home gym with a treadmill.",
        "A bedroom in a beach house with a bed.",
        "A primary school classroom of 6 x 8 m with colourful mats.",
        "A clinic exam room.",
        "A hotel lobby with a reception desk and sofas.",
        "A kitchen with a dining table and a bathroom cabinet.",
        "A kindergarten playroom for 15 children.",
    ],
)
def test_one_room_texts_stay_one_room(text: str) -> None:
    assert read_building(text) is None


def _texts(path: Path) -> list[str]:
    return [json.loads(line)["text"] for line in path.read_text().splitlines() if line.strip()]


def test_every_room_benchmark_text_stays_one_room(shared_dir: Path) -> None:
    texts = _texts(shared_dir / "prompts" / "dev_scenes.jsonl") + _texts(REPO / "benchmarks" / "data" / "rooms40.jsonl")
    assert len(texts) == 60
    assert [t for t in texts if read_building(t) is not None] == []


def test_rooms_with_contents() -> None:
    rooms = _rooms(FLAT)
    assert {k: v[0] for k, v in rooms.items()} == {
        "bedroom": "bedroom",
        "living_room": "living room",
        "kitchen": "kitchen",
        "bathroom": "bathroom",
    }
    assert rooms["living_room"][2] == "A living room with a sofa."
    assert rooms["bedroom"][2] == "A bedroom."


def test_counts_ordinals_attachments_and_sentences() -> None:
    rooms = _rooms(FAMILY)
    assert sorted(rooms) == [
        "bathroom",
        "bedroom",
        "dining_room",
        "hallway",
        "kids_room_1",
        "kids_room_2",
        "kitchen",
        "living_room",
        "walk_in_closet",
    ]
    assert rooms["walk_in_closet"][1] == "bedroom" and rooms["bathroom"][1] == "bedroom"
    assert "bunk bed" in rooms["kids_room_1"][2] and "single bed and a desk" in rooms["kids_room_2"][2]
    assert "bunk bed" not in rooms["kids_room_2"][2]
    assert "fridge, a stove and a dishwasher" in rooms["kitchen"][2]
    req = read_building(FAMILY)
    assert req is not None and ("dining_room", "kitchen") in req.adjacent


def test_en_suite_bathrooms_one_per_bedroom_and_building_room_map() -> None:
    rooms = _rooms(HOTEL)
    hosts = sorted(str(a) for t, a, _ in rooms.values() if t == "bathroom")
    assert hosts == ["hotel_room_1", "hotel_room_2", "hotel_room_3", "hotel_room_4"]
    assert rooms["hotel_lobby"][0] == "hotel lobby"
    assert "hallway" in rooms  # a hotel floor of this size gets a corridor, said in the notes
    req = read_building(HOTEL)
    assert req is not None and any("hallway" in n for n in req.notes)


def test_each_and_its() -> None:
    rooms = _rooms(CLINIC)
    exams = [v for v in rooms.values() if v[0] == "exam room"]
    assert len(exams) == 4 and all("exam table and a sink" in t for _, _, t in exams)
    rooms = _rooms(RESTAURANT)
    assert rooms["restaurant_kitchen"][1] == "restaurant"
    assert "10 tables" in rooms["restaurant"][2]
    rooms = _rooms("A master bedroom. Its bathroom has a bathtub.")
    assert rooms["bathroom"][1] == "bedroom" and "bathtub" in rooms["bathroom"][2]


def test_reference_is_a_neighbour_not_the_subject() -> None:
    req = read_building("A bedroom, a kitchen and a bathroom. Adjacent to the bedroom, the bathroom features a shower.")
    assert req is not None
    by_id = {r.id: r for r in req.rooms}
    assert "shower" in by_id["bathroom"].text and "shower" not in by_id["bedroom"].text
    assert ("bathroom", "bedroom") in req.adjacent


def test_building_noun_alone_gets_the_kinds_rooms() -> None:
    req = read_building("An apartment.")
    assert req is not None and [r.room_type for r in req.rooms] == ["living room", "kitchen", "bedroom", "bathroom"]
    assert not any(r.named for r in req.rooms)


# --- the floor plan -----------------------------------------------------------------------------------


def _plan(text: str) -> Building:
    req = read_building(text)
    assert req is not None
    kb = current()
    return plan_floor(req, kb, room_areas(req, kb))


@pytest.mark.parametrize("text", [FLAT, FAMILY, HOTEL, CLINIC, RESTAURANT])
def test_floor_plan_invariants(text: str) -> None:
    b = _plan(text)
    assert no_overlap(b).passed
    assert connected(b).passed
    assert len(b.entrances()) == 1
    rules = current().buildings
    reach = door_reach(b)
    polys = {r.id: Polygon(r.vertices) for r in b.rooms}
    for r in b.rooms:
        room = single_room(b, r.id, reach)  # every door and window lies on a wall of its room, and fits on it
        assert len(room.doors) == sum(r.id in d.connects for d in b.doors)
    for d in b.doors:  # interior doors on a wall the two rooms share; the entrance on an outside wall
        if OUTSIDE in d.connects:
            others = [p for rid, p in polys.items() if rid not in d.connects]
            assert all(p.distance(Point(d.position)) > rules.wall_thickness for p in others)
        else:
            a, c = d.connects
            assert polys[a].distance(Point(d.position)) <= reach and polys[c].distance(Point(d.position)) <= reach
    for w in b.windows:  # windows on outside walls only
        assert rules.rule(b.room(w.room_id).room_type).needs_window
        others = [p for rid, p in polys.items() if rid != w.room_id]
        assert all(p.distance(Point(w.position)) > rules.wall_thickness for p in others)
    for r in b.rooms:
        if rules.rule(r.room_type).needs_window:
            assert any(w.room_id == r.id for w in b.windows), r.id
    # private rooms open onto a hallway or a public room, or off the room they are attached to
    req = read_building(text)
    assert req is not None
    attached = {q.id: q.attached_to for q in req.rooms}
    for r in b.rooms:
        if rules.rule(r.room_type).private:
            ways = [x for d in b.doors if r.id in d.connects for x in d.connects if x != r.id]
            assert any(
                x == attached[r.id]
                or x != OUTSIDE
                and (rules.rule(b.room(x).room_type).circulation or rules.rule(b.room(x).room_type).public)
                for x in ways
            ), (r.id, ways)


def test_floor_plan_is_deterministic() -> None:
    assert _plan(FAMILY).model_dump_json() == _plan(FAMILY).model_dump_json()


def test_adjacency_rules_kitchen_beside_dining() -> None:
    b = _plan(FAMILY)
    k, d = Polygon(b.room("kitchen").vertices), Polygon(b.room("dining_room").vertices)
    assert k.distance(d) <= current().buildings.wall_thickness + 1e-6


def test_rooms_are_as_large_as_their_priors_and_contents() -> None:
    req = read_building(RESTAURANT)
    assert req is not None
    areas = dict(zip([r.id for r in req.rooms], room_areas(req, current()), strict=True))
    assert areas["restaurant"] >= 40  # ten tables with four chairs each need the room
    assert areas["restaurant_kitchen"] >= current().rooms["restaurant kitchen"].area.min


# --- --house plan files -------------------------------------------------------------------------------

PLAN = {
    "rooms": [
        {"id": "living", "room_type": "living room", "vertices": [[0, 0], [0, 4], [5, 4], [5, 0]]},
        {
            "id": "bed",
            "room_type": "bedroom",
            "text": "A bedroom with a double bed.",
            "vertices": [[5.1, 0], [5.1, 4], [9, 4], [9, 0]],
        },
    ],
    "doors": [
        {"id": "entrance", "connects": ["outside", "living"], "position": [0, 2], "width": 1.0},
        {"connects": ["living", "bed"], "position": [5.05, 2]},
    ],
}


def test_plan_file_reads_and_places_windows_outside() -> None:
    b = read_plan(PLAN)
    assert [r.id for r in b.rooms] == ["living", "bed"] and len(b.doors) == 2
    assert b.room("living").text == "A living room."
    assert {w.room_id for w in b.windows} == {"living", "bed"}
    assert connected(b).passed


def test_plan_file_errors() -> None:
    bad = json.loads(json.dumps(PLAN))
    bad["rooms"][1]["vertices"] = [[4, 0], [4, 4], [9, 4], [9, 0]]
    with pytest.raises(RoomError, match="overlap"):
        read_plan(bad)
    bad = json.loads(json.dumps(PLAN))
    bad["doors"][1]["position"] = [7, 2]
    with pytest.raises(RoomError, match="not on the wall"):
        read_plan(bad)
    bad = json.loads(json.dumps(PLAN))
    bad["doors"] = bad["doors"][1:]
    with pytest.raises(RoomError, match="entrance"):
        read_plan(bad)


def test_cli_bad_plan_exit_2_and_nothing_written(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from hsm.cli import app

    bad = json.loads(json.dumps(PLAN))
    bad["doors"][1]["position"] = [7, 2]
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(bad))
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["generate", "a house", "-o", str(out), "--house", str(plan)])
    assert res.exit_code == 2
    lines = [x for x in res.output.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: door door_1")
    assert not out.exists()


# --- scene files --------------------------------------------------------------------------------------


def test_one_room_scene_file_has_no_building_fields(bedroom_scene) -> None:
    data = json.loads(bedroom_scene.to_json())
    assert "rooms" not in data and "doors" not in data and "checks" not in data["report"]
    assert all("room_id" not in o for o in data["objects"])


@pytest.mark.slow
def test_house_end_to_end_same_bytes_on_every_executor(tmp_path: Path) -> None:
    from concurrent.futures import ProcessPoolExecutor

    from hsm.building.house import generate_house
    from hsm.scene import Scene

    text = "An apartment with a kitchen with a fridge and a bathroom."
    one = generate_house(text)
    with ProcessPoolExecutor(max_workers=2) as ex:
        two = generate_house(text, executor=ex)
    assert one.scene.to_json() == two.scene.to_json()
    scene = one.scene
    assert Scene.from_json(scene.to_json()).to_json() == scene.to_json()  # lossless
    assert scene.report.checks is not None and all(c.passed for c in scene.report.checks), scene.report.checks
    assert {o.room_id for o in scene.objects} == {r.id for r in scene.rooms or []}
    kitchen = [o for o in scene.objects if o.room_id == "kitchen"]
    assert any(o.category == "refrigerator" for o in kitchen)
    assert any(o.category == "toilet" for o in scene.objects if o.room_id == "bathroom")  # the type's essentials


def test_every_door_walkway_joins_the_doors() -> None:
    """With ``every_door`` a walker centre counts only when every door reaches it: a bar of furniture that cuts
    the room in two leaves a walkway from each door, but none from both."""
    from hsm.layout.walkways import WalkwayRaster, WalkwaySpec, door_needs

    room = Polygon([(0, 0), (4, 0), (4, 3), (0, 3)])
    doors = [Polygon([(0.2, 0), (1.2, 0), (1.2, 1), (0.2, 1)]), Polygon([(2.8, 3), (3.8, 3), (3.8, 2), (2.8, 2)])]
    bar = (2.0, 1.5, 0.0, 0.1, 1.5)  # x = 1.9 .. 2.1, the room's whole depth
    for every in (False, True):
        spec = WalkwaySpec(starts=doors, fixed=door_needs(doors), every_door=every)
        r = WalkwayRaster(room, spec)
        open_floor = r.reach()
        assert all(r.need_met(open_floor, n) for n in spec.fixed)
        cut = r.reach(np.array([bar]))
        assert [r.need_met(cut, n) for n in spec.fixed] == ([True, True] if not every else [False, False])
    assert door_needs(doors[:1]) == []


def test_every_door_walkway_option_leaves_one_room_scenes_alone() -> None:
    from hsm.pipeline import GenerateOptions

    assert "every_door_walkway" not in GenerateOptions().as_dict()  # a one-room scene.json keeps its bytes
    assert GenerateOptions(every_door_walkway=True).as_dict()["every_door_walkway"] is True
    assert GenerateOptions(**GenerateOptions(every_door_walkway=True).as_dict()).every_door_walkway


TWO_DOORS = {
    "vertices": [[0.0, 0.0], [0.0, 4.0], [5.0, 4.0], [5.0, 0.0]],
    "height": 2.7,
    "room_type": "living room",
    "doors": [
        {"id": "a", "kind": "door", "wall": 0, "position": 0.7, "width": 0.9, "height": 2.1, "sill": 0.0},
        {"id": "b", "kind": "door", "wall": 2, "position": 0.7, "width": 0.9, "height": 2.1, "sill": 0.0},
    ],
    "windows": [],
}


def test_two_door_room_of_a_building_keeps_both_walkways() -> None:
    """A room of a building is furnished with a walkway from every door (``room_jobs`` sets the option): both
    doors reach the room's furniture and each other, and ``room_passable`` holds."""
    from hsm.building.checks import room_passable
    from hsm.layout.problems import door_swing_boxes
    from hsm.layout.walkways import WalkwayRaster, WalkwaySpec
    from hsm.pipeline import GenerateOptions, generate
    from hsm.room import room_from_dict

    room = room_from_dict(TWO_DOORS)
    text = "A living room with a sofa, a coffee table and an armchair."
    scene = generate(text, room=room, seed=0, options=GenerateOptions(every_door_walkway=True))
    assert not [w for w in scene.report.warnings if w.startswith("walkway")], scene.report.warnings
    assert room_passable(room, scene.objects) is None
    solid = [Polygon(o.footprint()) for o in scene.objects if o.level == "floor" and o.category != "rug"]
    boxes = door_swing_boxes(room)
    each = [WalkwayRaster(room.polygon(), WalkwaySpec(starts=[b], solid=solid)).reach().centres for b in boxes]
    assert each[0].sum() > 0 and (each[0] == each[1]).all()  # one walkway, entered from either door


def test_a_blocked_door_has_other_places_on_its_shared_wall() -> None:
    """Where a room's furniture blocks a door, the house tries it elsewhere on the same shared wall: every place
    lies on a wall of both its rooms, with the door fitting there."""
    from hsm.building.doors import door_places

    b = _plan(HOTEL)
    reach = door_reach(b)
    rules = current().buildings
    moved = 0
    for d in b.doors:
        if OUTSIDE in d.connects:
            continue
        places = door_places(b, d, reach, rules.door_corner_clearance)
        assert places, d.id
        for p in places:
            assert Point(p).distance(Point(d.position)) > d.width / 2
            trial = b.model_copy(
                update={"doors": [x.model_copy(update={"position": p}) if x.id == d.id else x for x in b.doors]}
            )
            for rid in d.connects:  # raises RoomError when the door is off the room's wall or does not fit
                assert d.id in [o.id for o in single_room(trial, rid, reach).doors]
            moved += 1
    assert moved >= len(b.doors)

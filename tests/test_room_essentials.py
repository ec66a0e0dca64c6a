"""A room type's essentials the text did not name: they find a wall, and an auto-sized room grows once for them.

Also what keeps them from doubling what the text asked for, and the room type's preferred types.
"""

from __future__ import annotations

import numpy as np
import pytest

import hsm
from hsm.pipeline.floor import ESSENTIALS_MAX_GROWTH, GROW_STEP, essentials_growth
from hsm.pipeline.small import requested_category
from hsm.planner.parse import parse
from hsm.room import Room


def _room(w: float, d: float) -> Room:
    return Room(vertices=[(0, 0), (0, d), (w, d), (w, 0)], height=2.7)


def test_essentials_growth_is_the_area_they_need_with_walkways_within_bounds():
    room = _room(4.0, 3.0)
    assert essentials_growth(room, []) == GROW_STEP
    # a 1.2 x 0.6 m wardrobe with 0.8 m round it: 2.0 x 1.4 = 2.8 m2 more than 12 m2
    assert essentials_growth(room, [((1.2, 2.0, 0.6), 1)]) == pytest.approx(max(GROW_STEP, (1 + 2.8 / 12) ** 0.5))
    assert essentials_growth(room, [((2.0, 1.0, 2.0), 10)]) == ESSENTIALS_MAX_GROWTH


@pytest.mark.parametrize(
    "text, needed",
    [
        ("A server room with rows of server racks.", {"server_rack", "desk", "office_chair"}),
        (
            "A teenager's bedroom with a loft bed, a gaming desk and a bean bag.",
            {"loft_bed", "desk", "bean_bag", "wardrobe"},
        ),
        (
            "A dentist's treatment room with a dental chair, an overhead lamp and a cabinet with instruments.",
            {"dentist_chair", "cabinet", "commercial_sink", "rolling_stool"},
        ),
    ],
)
def test_the_room_types_essentials_stand_beside_what_the_text_asked_for(text, needed):
    scene = hsm.generate(text, seed=0)
    cats = {o.category for o in scene.objects}
    assert needed <= cats, needed - cats
    assert not scene.report.unplaced


def test_server_racks_in_rows_face_an_aisle():
    scene = hsm.generate("A server room with rows of server racks.", seed=0)
    racks = [o for o in scene.objects if o.category == "server_rack"]
    assert len(racks) >= 4
    # two rows facing the same way, a walkway (>= 0.8 m) between the front of one and the back of the next
    yaws = {round(o.transform.yaw_deg) % 360 for o in racks}
    assert len(yaws) == 1
    import math

    t = math.radians(yaws.pop())
    fwd = (math.sin(t), math.cos(t))
    depth = {round(o.transform.position[0] * fwd[0] + o.transform.position[2] * fwd[1], 2) for o in racks}
    assert len(depth) == 2
    a, b = sorted(depth)
    assert b - a - racks[0].dimensions[2] >= 0.8


def test_an_extra_never_adds_one_more_of_the_users_noun():
    plan = parse("A kids room with a small round table and two chairs.")
    assert [o.name for o in plan.objects][0] == "bistro_table"
    assert requested_category(plan, "desk")  # a desk is a table: the text asked for one table
    assert not requested_category(plan, "rug")
    plan = parse("A living room with a sofa and a coffee table.")
    assert not requested_category(plan, "side_table")  # "coffee table" names a coffee table, not any table


@pytest.mark.parametrize(
    "text, name",
    [
        ("A dental office with a dental chair and a lamp.", "surgical_light"),
        ("A dental office with a dental chair and a floor lamp.", "floor_lamp"),
        ("A dental office with a desk and a lamp on it.", "table_lamp"),
        ("A room with an overhead lamp and a cabinet.", "ceiling_lamp"),
        ("A classroom with a computer monitor.", "monitor"),
        ("A classroom with a screen.", "projector_screen"),
    ],
)
def test_a_room_types_preference_takes_the_bare_word_only(text, name):
    names = [o.name for o in parse(text).objects]
    assert name in names, names


def test_a_small_object_type_knows_what_it_stands_on():
    kb = __import__("hsm").knowledge.current()
    assert kb.stands_on("cash_register", "checkout_counter") and kb.stands_on("cash_register", "counter")
    assert not kb.stands_on("cash_register", "bed") and not kb.stands_on("no_such_thing", "counter")


def test_a_room_types_small_objects_go_on_the_furniture_they_stand_on():
    scene = hsm.generate("A deli with a refrigerated display counter, a meat slicer and a few small tables.", seed=0)
    by_id = {o.id: o for o in scene.objects}
    registers = [o for o in scene.objects if o.category == "cash_register"]
    assert registers
    kb = hsm.knowledge.current()
    hosts = [o.support.parent_id if o.support is not None else None for o in registers]
    assert all(h is not None and kb.stands_on("cash_register", by_id[h].category) for h in hosts)


def test_an_extra_that_closes_off_floor_is_left_out():
    from shapely.geometry import box

    from hsm.layout.walkways import WalkwaySpec, open_raster, open_share

    region = box(0, 0, 6, 3)
    spec = WalkwaySpec(starts=[box(0, 1, 0.5, 2)], solid=[box(3.0, 0, 3.2, 2.0)])  # a wall of furniture
    raster = open_raster(region, spec)
    assert open_share(raster) == 1.0
    # a cabinet closing the 1 m gap at the top: the far side of the room is cut off
    closed = open_share(raster, np.array([[3.1, 2.5, 0.0, 0.1, 0.5]]))
    assert closed < 0.6


def test_a_treadmill_against_a_wall_is_stepped_on_from_the_room():
    scene = hsm.generate("A home gym with a treadmill against the wall.", seed=0)
    (t,) = [o for o in scene.objects if o.category == "treadmill"]
    import math

    yaw = math.radians(t.transform.yaw_deg)
    back = (t.transform.position[0] - math.sin(yaw), t.transform.position[2] - math.cos(yaw))  # 1 m behind it
    assert scene.room.polygon().contains(__import__("shapely").geometry.Point(back))


def test_an_essential_is_left_out_when_the_text_gives_an_alternative():
    from hsm.pipeline.complete import essentials

    kb = hsm.knowledge.current()
    rt = kb.rooms["bathroom"]
    with_shower = essentials(kb, rt, 6.0, None, parse("A bathroom with a shower and a toilet."), start_id=100)
    assert "bathtub" not in {o.name for o in with_shower.objects}
    plain = essentials(kb, rt, 6.0, None, parse("A bathroom with a toilet."), start_id=100)
    assert "bathtub" in {o.name for o in plain.objects}
    scene = hsm.generate("A bathroom with a shower, a toilet and a sink.", seed=0)
    cats = {o.category for o in scene.objects}
    assert "bathtub" not in cats and "vanity" not in cats  # a vanity is a sink's alternative


def test_essentials_counted_for_people_stand_in_smaller_numbers_when_all_do_not_fit():
    scene = hsm.generate("A computer room with a conference table and twelve computers.", seed=0)
    cats = {o.category for o in scene.objects}
    assert {"conference_table", "desk", "office_chair"} <= cats
    assert any("smaller numbers than counted" in w for w in scene.report.warnings)


@pytest.mark.parametrize(
    "text, seat, n",
    [
        ("A computer room with a conference table.", "office_chair", None),
        ("A bedroom with a bed and a desk.", "office_chair", 1),
        ("A dining room with a dining table.", "chair", 6),
        ("A kitchen with an island.", "bar_stool", 1),
    ],
)
def test_a_table_the_text_names_comes_with_its_seats(text, seat, n):
    from hsm.pipeline.complete import with_seats

    kb = hsm.knowledge.current()
    plan = with_seats(kb, parse(text))
    added = [o for o in plan.objects if o.name == seat]
    assert len(added) == 1 and (n is None or added[0].amount == n)
    assert any("the text names no seat" in note for note in plan.notes)


def test_seats_the_text_names_are_not_doubled():
    from hsm.pipeline.complete import with_seats

    kb = hsm.knowledge.current()
    for text in ("An office with a desk and an office chair.", "A dining room with a table and four chairs."):
        plan = parse(text)
        assert with_seats(kb, plan) == plan


def test_a_broader_seat_the_text_names_serves_the_table():
    from hsm.pipeline.complete import with_seats

    plan = parse("A bedroom with a bed and a desk with a chair in front of it.")
    assert with_seats(hsm.knowledge.current(), plan) == plan
    plan = parse("A teenager's bedroom with a loft bed, a gaming desk and a bean bag.")
    assert "office_chair" in {o.name for o in with_seats(hsm.knowledge.current(), plan).objects}

"""Functional groups as data, and the FUN designer check: every rule passes on a room set right and fails
when the rule is broken (a chair turned away, a nightstand at the foot, a wardrobe off the wall, ...)."""

from __future__ import annotations

from typing import Literal, cast

import pytest

from hsm import knowledge
from hsm.evaluate.functional import RULES, evaluate_functional
from hsm.knowledge import KnowledgeError
from hsm.room import Room
from hsm.scene import AssetRef, Scene, SceneObject, SupportRef, Transform

ROOM = Room(vertices=[(0.0, 0.0), (0.0, 4.0), (5.0, 4.0), (5.0, 0.0)], height=2.7)
# the wall z = 0 has its inward normal +Z: an object at yaw 0 with its back at z = 0 stands against it


def _o(
    oid: str,
    cat: str,
    x: float,
    z: float,
    yaw: float,
    dims: tuple[float, float, float],
    level: Literal["floor", "wall", "ceiling", "small"] = "floor",
    y: float = 0.0,
    parent: str | None = None,
) -> SceneObject:
    return SceneObject(
        id=oid,
        category=cat,
        level=level,
        asset=AssetRef(source="box", id=cat),
        transform=Transform(position=(x, y, z), yaw_deg=yaw),
        dimensions=dims,
        support=SupportRef(region_id=f"{parent}/s0" if parent else "floor", parent_id=parent),
    )


def _scene(*objs: SceneObject) -> Scene:
    return Scene(text="test", room=ROOM, objects=list(objs))


def _verdicts(scene: Scene, rule: str) -> list[bool]:
    return [c.passed for c in evaluate_functional(scene).checks if c.rule == rule]


BED = _o("bed_0", "bed", 2.5, 1.0, 0.0, (1.6, 0.5, 2.0))


def _bedroom(nightstand_z: float = 0.25, lamp_on: str = "nightstand_0", bed: SceneObject = BED) -> Scene:
    return _scene(
        bed,
        _o("nightstand_0", "nightstand", 1.45, nightstand_z, 0.0, (0.45, 0.55, 0.4)),
        _o("nightstand_1", "nightstand", 3.55, 0.25, 0.0, (0.45, 0.55, 0.4)),
        _o(
            "table_lamp_0",
            "table_lamp",
            1.45 if lamp_on != "bed_0" else 2.5,
            0.55,
            0.0,
            (0.25, 0.4, 0.25),
            level="small",
            parent=lamp_on,
        ),
    )


def test_groups_are_knowledge_base_data():
    kb = knowledge.current()
    for name in (
        "sleeping",
        "dining",
        "conversation",
        "media",
        "work",
        "kitchen",
        "bathroom",
        "reading",
        "classroom",
        "shop",
        "storage",
    ):
        assert name in kb.groups
    assert "sleeping" in kb.rooms["bedroom"].groups and "dining" in kb.rooms["dining room"].groups
    assert kb.member_rule(kb.groups["sleeping"], "nightstand") is not None
    assert kb.anchors(kb.groups["dining"], "table") and not kb.anchors(kb.groups["dining"], "coffee_table")
    # an armchair is a conversation seat before it is a dining chair
    assert kb.groups_with_member("armchair")[0].name == "conversation"


def test_knowledge_dir_adds_a_group(tmp_path):
    (tmp_path / "groups.yaml").write_text(
        "groups:\n- name: piano_corner\n  anchor: [piano]\n  members:\n"
        "  - {category: bench, sides: [front], gap: {min: 0.0, max: 0.2}, facing: anchor, max: 1}\n"
    )
    with knowledge.using([tmp_path]) as kb:
        assert kb.groups["piano_corner"].members[0].category == "bench"
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "groups.yaml").write_text("groups:\n- name: broken\n  anchor: [no_such_thing]\n")
    with pytest.raises(KnowledgeError, match="unknown object"):
        with knowledge.using([bad]):
            pass


def test_a_bedroom_set_right_passes_every_rule():
    res = evaluate_functional(_bedroom())
    assert res.checks and not res.failures
    assert {c.rule for c in res.checks} == {"nightstand_at_bed_head", "bed_head_to_wall"}  # nothing lies on the bed


def test_nightstand_at_the_foot_fails():
    assert _verdicts(_bedroom(nightstand_z=1.8), "nightstand_at_bed_head") == [False, True]


def test_nightstand_away_from_the_bed_fails():
    s = _bedroom()
    far = s.objects[1].model_copy(update={"transform": Transform(position=(0.3, 0.0, 3.5), yaw_deg=0.0)})
    assert _verdicts(
        s.model_copy(update={"objects": [s.objects[0], far, *s.objects[2:]]}), "nightstand_at_bed_head"
    ) == [False, True]


def test_lamp_on_the_mattress_fails():
    assert _verdicts(_bedroom(lamp_on="bed_0"), "nothing_hard_on_bed") == [False]
    pillow = _o("pillow_0", "pillow", 2.5, 0.3, 0.0, (0.5, 0.15, 0.35), level="small", y=0.5, parent="bed_0")
    assert _verdicts(_scene(BED, pillow), "nothing_hard_on_bed") == [True]


def test_bed_away_from_the_wall_fails():
    moved = BED.model_copy(update={"transform": Transform(position=(2.5, 0.0, 1.6), yaw_deg=0.0)})
    assert _verdicts(_scene(moved), "bed_head_to_wall") == [False]
    turned = BED.model_copy(update={"transform": Transform(position=(2.5, 0.0, 1.0), yaw_deg=180.0)})
    assert _verdicts(_scene(turned), "bed_head_to_wall") == [False]  # the foot at the wall


def test_wardrobe_off_the_wall_fails():
    at_wall = _o("wardrobe_0", "wardrobe", 1.0, 0.3, 0.0, (1.2, 2.0, 0.6))
    assert _verdicts(_scene(at_wall), "backs_to_wall") == [True]
    off = at_wall.model_copy(update={"transform": Transform(position=(2.5, 0.0, 2.0), yaw_deg=0.0)})
    assert _verdicts(_scene(off), "backs_to_wall") == [False]
    facing_wall = at_wall.model_copy(update={"transform": Transform(position=(1.0, 0.0, 0.3), yaw_deg=180.0)})
    assert _verdicts(_scene(facing_wall), "backs_to_wall") == [False]


TABLE = _o("dining_table_0", "dining_table", 2.5, 2.0, 0.0, (1.6, 0.75, 0.9))


def test_chairs_at_the_table_pass_and_a_chair_turned_away_fails():
    front = _o("chair_0", "dining_chair", 2.1, 2.75, 180.0, (0.45, 0.9, 0.5))  # +Z side, facing -Z: the table
    back = _o("chair_1", "dining_chair", 2.9, 1.25, 0.0, (0.45, 0.9, 0.5))  # -Z side, facing +Z
    assert _verdicts(_scene(TABLE, front, back), "seat_at_table") == [True, True]
    away = front.model_copy(update={"transform": Transform(position=(2.1, 0.0, 2.75), yaw_deg=0.0)})
    assert _verdicts(_scene(TABLE, away, back), "seat_at_table") == [False, True]
    by_wall = _o("chair_2", "dining_chair", 0.3, 3.7, 180.0, (0.45, 0.9, 0.5))
    assert _verdicts(_scene(TABLE, by_wall), "seat_at_table") == [False]


def test_chairs_in_a_row_by_a_wall_are_no_audience_where_the_table_could_seat_them():
    """A row of plain chairs along a wall beside a dining table that seats them all is judged: they are the
    table's seats standing in the wrong place, not a lecture hall's audience."""
    from hsm.scene import MotifNode

    at = _o("chair_0", "chair", 2.1, 2.75, 180.0, (0.45, 0.9, 0.5))
    row = [_o(f"chair_{k}", "chair", 0.3, 0.6 + 0.6 * k, 90.0, (0.45, 0.9, 0.5)) for k in range(1, 4)]
    scene = _scene(TABLE, at, *row).model_copy(
        update={"motifs": [MotifNode(id="m_row", type="row", object_ids=[c.id for c in row])]}
    )
    assert _verdicts(scene, "seat_at_table") == [True, False, False, False]
    # the same row in a room whose one small table cannot seat them all is audience seating, not judged
    many = [_o(f"chair_{k}", "chair", 0.3, 0.3 + 0.5 * k, 90.0, (0.45, 0.9, 0.5)) for k in range(1, 8)]
    small = TABLE.model_copy(update={"dimensions": (0.6, 0.75, 0.6)})
    crowd = _scene(small, *many).model_copy(
        update={"motifs": [MotifNode(id="m_row", type="row", object_ids=[c.id for c in many])]}
    )
    assert _verdicts(crowd, "seat_at_table") == []


def test_stools_at_a_bar_counter_are_at_their_table_but_a_chair_there_is_not():
    """A bar counter's companions (bar stools) standing at it are seats at their table, in a room whose dining
    table they are far from; a dining chair at the same counter is still a dining seat astray."""
    counter = _o("bar_counter_0", "bar_counter", 2.5, 3.6, 180.0, (2.0, 1.1, 0.6))  # front faces -Z
    stools = [_o(f"stool_{k}", "stool", 2.0 + k, 3.05, 0.0, (0.4, 0.7, 0.4)) for k in range(2)]  # facing +Z
    table = TABLE.model_copy(update={"transform": Transform(position=(2.5, 0.0, 1.0), yaw_deg=0.0)})
    assert _verdicts(_scene(table, counter, *stools), "seat_at_table") == [True, True]
    chair = _o("dining_chair_0", "dining_chair", 2.5, 3.05, 0.0, (0.45, 0.9, 0.5))
    assert _verdicts(_scene(table, counter, chair), "seat_at_table") == [False]


def test_desk_chair_turned_away_fails():
    desk = _o("desk_0", "desk", 2.5, 0.35, 0.0, (1.2, 0.75, 0.6))
    chair = _o("office_chair_0", "office_chair", 2.5, 1.0, 180.0, (0.6, 1.0, 0.6))
    assert _verdicts(_scene(desk, chair), "seat_at_desk") == [True]
    turned = chair.model_copy(update={"transform": Transform(position=(2.5, 0.0, 1.0), yaw_deg=90.0)})
    assert _verdicts(_scene(desk, turned), "seat_at_desk") == [False]


SOFA = _o("sofa_0", "sofa", 2.5, 0.45, 0.0, (2.1, 0.85, 0.9))  # back to the wall z = 0, facing +Z


def test_sofa_faces_the_tv_and_the_tv_stands_on_its_stand():
    stand = _o("tv_stand_0", "tv_stand", 2.5, 3.77, 180.0, (1.6, 0.5, 0.45))
    tv = _o("tv_0", "tv", 2.5, 3.97, 180.0, (1.25, 0.72, 0.06), level="wall", y=0.9)
    s = _scene(SOFA, stand, tv)
    assert _verdicts(s, "sofa_faces_tv") == [True] and _verdicts(s, "tv_on_stand") == [True]
    side_tv = tv.model_copy(update={"transform": Transform(position=(4.97, 0.9, 0.6), yaw_deg=270.0)})
    s = _scene(SOFA, stand, side_tv)
    assert _verdicts(s, "sofa_faces_tv") == [False] and _verdicts(s, "tv_on_stand") == [False]


def test_coffee_table_in_front_of_the_sofa():
    ct = _o("coffee_table_0", "coffee_table", 2.5, 0.9 + 0.4 + 0.3, 0.0, (1.1, 0.45, 0.6))
    assert _verdicts(_scene(SOFA, ct), "coffee_table_before_sofa") == [True]
    far = ct.model_copy(update={"transform": Transform(position=(2.5, 0.0, 3.2), yaw_deg=0.0)})
    assert _verdicts(_scene(SOFA, far), "coffee_table_before_sofa") == [False]
    aside = ct.model_copy(update={"transform": Transform(position=(4.4, 0.0, 0.5), yaw_deg=0.0)})
    assert _verdicts(_scene(SOFA, aside), "coffee_table_before_sofa") == [False]


def test_armchair_faces_the_coffee_table():
    ct = _o("coffee_table_0", "coffee_table", 2.5, 1.6, 0.0, (1.1, 0.45, 0.6))
    arm = _o("armchair_0", "armchair", 4.0, 1.6, 270.0, (0.85, 0.9, 0.85))  # facing -X: the table
    assert _verdicts(_scene(SOFA, ct, arm), "armchair_faces_group") == [True]
    away = arm.model_copy(update={"transform": Transform(position=(4.0, 0.0, 1.6), yaw_deg=90.0)})
    assert _verdicts(_scene(SOFA, ct, away), "armchair_faces_group") == [False]


def test_rug_under_its_group():
    rug = _o("rug_0", "rug", 2.5, 1.4, 0.0, (2.4, 0.01, 1.7))
    assert _verdicts(_scene(SOFA, rug), "rug_under_group") == [True]
    alone = rug.model_copy(update={"transform": Transform(position=(2.5, 0.0, 3.1), yaw_deg=0.0)})
    assert _verdicts(_scene(SOFA, alone), "rug_under_group") == [False]


def test_every_rule_is_tested():
    tested = {
        "seat_at_table",
        "seat_at_desk",
        "nightstand_at_bed_head",
        "nothing_hard_on_bed",
        "bed_head_to_wall",
        "backs_to_wall",
        "sofa_faces_tv",
        "tv_on_stand",
        "coffee_table_before_sofa",
        "armchair_faces_group",
        "rug_under_group",
    }
    assert tested == set(RULES)


# --- the planner's group pass (hsm.pipeline.groups) -----------------------------------------------------------


def _state(*objs: SceneObject):
    from hsm.assets import AssetLibrary
    from hsm.pipeline.state import SceneState

    st = SceneState(text="test", seed=0, options={}, room=ROOM, assets=cast(AssetLibrary, None))
    st.objects = list(objs)
    return st


def _plan(*relations: tuple[int, str, int | None]):
    from hsm.planner.schema import ObjectRequirement, Relation, RequirementPlan
    from hsm.relations import Rel

    ids = sorted({i for s, _, t in relations for i in (s, t) if i is not None})
    return RequirementPlan(
        room_type="bedroom",
        objects=[
            ObjectRequirement(id=i, name="nightstand", kind="floor", amount=1, dimensions=(0.45, 0.55, 0.4))
            for i in ids
        ],
        relations=[Relation(subject=s, relation=Rel(r), target=t) for s, r, t in relations],
    )


def test_group_pass_moves_a_nightstand_to_the_bed_head():
    from hsm.pipeline.groups import arrange_groups

    bed = BED.model_copy(update={"requirement_id": 0})
    far = _o("nightstand_0", "nightstand", 4.5, 3.5, 90.0, (0.45, 0.55, 0.4)).model_copy(update={"requirement_id": 1})
    st = _state(bed, far)
    assert _verdicts(_scene(*st.objects), "nightstand_at_bed_head") == [False]
    arrange_groups(st, _plan())
    assert _verdicts(_scene(*st.objects), "nightstand_at_bed_head") == [True]
    assert [o.id for o in st.objects] == ["bed_0", "nightstand_0"] and not st.report.warnings


def test_group_pass_keeps_what_the_text_says():
    from hsm.pipeline.groups import arrange_groups

    bed = BED.model_copy(update={"requirement_id": 0})
    far = _o("nightstand_0", "nightstand", 4.5, 3.5, 90.0, (0.45, 0.55, 0.4)).model_copy(update={"requirement_id": 1})
    st = _state(bed, far)
    arrange_groups(st, _plan((1, "next_to_window", None)))  # "a nightstand by the window"
    assert st.objects[1].transform == far.transform


def test_group_pass_leaves_out_an_unrequested_piece_with_no_place():
    from hsm.pipeline.groups import arrange_groups

    lone = _o("nightstand_0", "nightstand", 4.5, 3.5, 90.0, (0.45, 0.55, 0.4))  # a room type's: no requirement
    st = _state(SOFA, lone)
    arrange_groups(st, _plan())
    assert [o.id for o in st.objects] == ["sofa_0"]
    assert any("nightstand left out" in w for w in st.report.warnings)
    # a requested one stays, even without a bed
    st = _state(SOFA, lone.model_copy(update={"requirement_id": 3}))
    arrange_groups(st, _plan())
    assert [o.id for o in st.objects] == ["sofa_0", "nightstand_0"]


def test_group_pass_puts_the_coffee_table_before_the_sofa_and_the_rug_under_it():
    from hsm.pipeline.groups import arrange_groups

    ct = _o("coffee_table_0", "coffee_table", 4.3, 3.5, 0.0, (1.1, 0.45, 0.6))
    rug = _o("rug_0", "rug", 1.0, 3.2, 0.0, (2.0, 0.01, 1.4))
    st = _state(SOFA, ct, rug)
    arrange_groups(st, _plan())
    s = _scene(*st.objects)
    assert _verdicts(s, "coffee_table_before_sofa") == [True] and _verdicts(s, "rug_under_group") == [True]


def test_group_pass_puts_a_bed_with_its_head_to_a_wall():
    from hsm.pipeline.groups import arrange_groups

    middle = BED.model_copy(update={"transform": Transform(position=(2.5, 0.0, 2.0), yaw_deg=90.0)})
    st = _state(middle)
    assert _verdicts(_scene(*st.objects), "bed_head_to_wall") == [False]
    arrange_groups(st, _plan())
    assert _verdicts(_scene(*st.objects), "bed_head_to_wall") == [True]


def test_group_pass_puts_a_wardrobe_the_text_puts_against_the_wall_there():
    from hsm.pipeline.groups import arrange_groups

    off = _o("wardrobe_0", "wardrobe", 2.5, 2.0, 0.0, (1.2, 2.0, 0.6)).model_copy(update={"requirement_id": 0})
    st = _state(off)
    arrange_groups(st, _plan((0, "against_wall", None)))
    assert _verdicts(_scene(*st.objects), "backs_to_wall") == [True]
    st = _state(off)
    arrange_groups(st, _plan((0, "middle_of_room", None)))  # the text wins
    assert _verdicts(_scene(*st.objects), "backs_to_wall") == [False]


def test_armchairs_with_a_sofa_are_not_a_dining_tables_seats():
    """Two armchairs in a living room with a sofa and a dining table with six chairs: the six chairs sit at the
    table (all of them), the armchairs belong to the sofa's group, not to the table's seats; a TV the text puts on
    its stand hangs above it, although the sofa faces it too."""
    import hsm
    from hsm.pipeline import GenerateOptions

    scene = hsm.generate(
        "A living room with a sofa facing a TV on a TV stand, a coffee table in front of the sofa, two armchairs, "
        "a dining table with six chairs and a bookshelf.",
        seed=0,
        options=GenerateOptions(suggested_small=False, extra_objects=False),
    )
    assert _verdicts(scene, "seat_at_table") == [True] * 6
    dining = next(m for m in scene.motifs if "dining_table_0" in m.all_object_ids())
    assert not any(i.startswith("armchair") for i in dining.all_object_ids())
    assert _verdicts(scene, "tv_on_stand") == [True]

"""The planner scorer (kept in the package) and the offline planner's targets on annotated prompts."""

from __future__ import annotations

from pathlib import Path

import pytest

from hsm.planner.parse import parse
from hsm.planner.schema import ObjectRequirement, Relation, RequirementPlan
from hsm.planner.score import load_annotations, match_objects, relation_present, score_scene, summarize

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared" / "prompts" / "dev_scenes.jsonl"
DATA = Path(__file__).resolve().parent / "data" / "planner"
HELDOUT = [DATA / f"heldout{k}_scenes.jsonl" for k in ("", "2", "3", "4")]


def _plan() -> RequirementPlan:
    o = [ObjectRequirement(id=0, name="sectional_sofa", kind="floor", dimensions=(2.6, 0.85, 1.8)),
         ObjectRequirement(id=1, name="bookshelf", kind="floor", amount=2, dimensions=(0.9, 1.8, 0.32)),
         ObjectRequirement(id=2, name="chair", kind="floor", amount=4, dimensions=(0.5, 0.9, 0.5)),
         ObjectRequirement(id=3, name="bar_stool", kind="floor", amount=3, dimensions=(0.4, 0.75, 0.4)),
         ObjectRequirement(id=4, name="coffee_table", kind="floor", dimensions=(1.1, 0.45, 0.6), attributes=["L-shaped"])]
    r = [Relation(subject=4, relation="next_to", target=0), Relation(subject=2, relation="middle_of", target=0,
                                                                     extra_target=1)]
    return RequirementPlan(room_type="living room", objects=o, relations=r)


def test_matching_tiers():
    p = _plan()
    assert match_objects(p, "bookcase") == [1]          # synonym
    assert match_objects(p, "sofa") == [0]              # narrower category only when nothing closer exists
    assert match_objects(p, "chair") == [2]             # exact name wins over the bar stools (a kind of chair)
    assert match_objects(p, "piano") == []


def test_scene_scores():
    ann = {"id": "x", "room_type": "living room",
           "counts": [["eq", "2", "bookcase"], ["eq", "1", "sofa"], ["ge", "5", "chair"]],
           "attributes": [["eq", "1", "coffee_table", "l shaped"], ["eq", "1", "sofa", "red"]],
           "object_relations": [["eq", "1", "next_to", "sofa", "coffee_table"],
                                ["eq", "1", "middle_of", "chair", "bookshelf", "sofa"],
                                ["eq", "1", "face_to", "chair", "sofa"]],
           "arch_relations": []}
    s = score_scene(_plan(), ann)
    assert [ok for _, ok in s.counts] == [True, True, False]
    assert [ok for _, ok in s.attributes] == [True, False]
    assert [ok for _, ok in s.relations] == [True, True, False]  # next_to symmetric, middle_of unordered
    tot = summarize([s])
    assert tot["counts"] == pytest.approx(2 / 3) and tot["room_type"] == 1.0


def test_arch_relation_to_window_maps_to_next_to_window():
    plan = parse("A desk by the window.")
    assert relation_present(plan, ["eq", "1", "next_to", "desk", "window"])
    assert not relation_present(plan, ["eq", "1", "next_to", "desk", "door"])


@pytest.mark.parametrize("path", [SHARED, *HELDOUT], ids=["dev_scenes", "heldout1", "heldout2", "heldout3", "heldout4"])
def test_offline_planner_meets_targets(path):
    if not path.exists():
        pytest.skip(f"{path} not available")
    scores = [score_scene(parse(a["text"]), a) for a in load_annotations(path)]
    tot = summarize(scores)
    assert tot["counts"] >= 0.90 and tot["relations"] >= 0.75 and tot["attributes"] >= 0.75, tot
    assert tot["relation_precision"] >= 0.85, tot
    if path == SHARED:  # issue 13: relation recall and precision on the dev scenes
        assert tot["counts"] >= 0.95 and tot["relations"] >= 0.90 and tot["relation_precision"] >= 0.90, tot


def test_relation_precision_judges_what_the_annotation_states():
    ann = {"id": "x", "room_type": "dining room", "counts": [],
           "object_relations": [["eq", "4", "surround", "chair", "dining_table"]],
           "arch_relations": [["eq", "1", "against_wall", "sideboard"]]}
    good = parse("A dining room with a round dining table surrounded by four chairs and a sideboard against the wall.")
    s = score_scene(good, ann)
    assert s.planned and all(ok for _, ok in s.planned)
    # a sideboard "surrounding" the table is judged (the annotation places the sideboard) and wrong
    wrong = good.model_copy(update={"relations": [*good.relations, good.relations[0].model_copy(
        update={"subject": next(o.id for o in good.objects if o.name == "sideboard")})]})
    s = score_scene(wrong, ann)
    assert [ok for _, ok in s.planned].count(False) == 1

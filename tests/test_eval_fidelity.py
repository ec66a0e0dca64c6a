"""Fidelity metrics (CNT, ATR, OOR, OAR) against hand-built scenes and annotations."""

from __future__ import annotations

import pytest

from hsm.errors import InputError
from hsm.evaluate import build_eval_scene, evaluate_fidelity
from hsm.evaluate.annotations import annotation_from_dict
from hsm.evaluate.attributes import judge
from hsm.evaluate.fixtures import box_object, box_room, box_scene
from hsm.evaluate import predicates as P
from hsm.room import Opening
from hsm.scene import AssetRef


def es_of(*objects, room=None):
    return build_eval_scene(box_scene(list(objects), room=room))


def ann(**kw):
    return annotation_from_dict({"id": "t", **kw})


# --- annotations -----------------------------------------------------------------------

@pytest.mark.parametrize("bad, msg", [
    ({"id": "x", "counts": [["about", "1", "bed"]]}, "quantifier"),
    ({"id": "x", "counts": [["eq", "one", "bed"]]}, "integer"),
    ({"id": "x", "counts": [["eq", "1"]]}, "spec"),
    ({"id": "x", "counts": "bed"}, "list"),
    ({"counts": []}, "id"),
])
def test_bad_annotations_give_one_line_errors(bad, msg):
    with pytest.raises(InputError, match=msg) as e:
        annotation_from_dict(bad)
    assert "\n" not in str(e.value)


# --- CNT ---------------------------------------------------------------------------------

def test_count_uses_ancestors_only_without_a_closer_target():
    objs = [box_object("c0", "chair", (1, 0, 1), (0.5, 0.9, 0.5)),
            box_object("c1", "chair", (2, 0, 1), (0.5, 0.9, 0.5)),
            box_object("d0", "dining_chair", (3, 0, 1), (0.5, 0.9, 0.5)),
            box_object("t0", "dining_table", (2, 0, 3), (1.6, 0.75, 0.9))]
    es = es_of(*objs)
    r = evaluate_fidelity(es, ann(counts=[["eq", "3", "chair"], ["eq", "1", "dining_table"]]))
    assert [x.satisfied for x in r.cnt] == [True, True]
    assert r.matching == {"c0": "chair", "c1": "chair", "d0": "chair", "t0": "dining_table"}
    r = evaluate_fidelity(es, ann(counts=[["eq", "3", "chair"], ["eq", "1", "dining_chair"]]))
    assert [x.count for x in r.cnt] == [2, 1]
    assert r.summary()["CNT"] == 0.5
    r = evaluate_fidelity(es, ann(counts=[["ge", "2", "chair"], ["lt", "1", "sofa"], ["gt", "0", "table"]]))
    assert [x.satisfied for x in r.cnt] == [True, True, True]   # dining_table counts as a table


def test_synonym_targets_count_and_substitutes_do_not():
    book = box_object("b0", "bookshelf", (1, 0, 0.3), (0.9, 1.8, 0.32))
    box = box_object("x0", "box", (2, 0, 2), (0.5, 0.5, 0.5))
    box = box.model_copy(update={"asset": box.asset.model_copy(update={"substituted_from": "toy chest"})})
    # CNT judges what was placed: a box standing in for a toy chest is no toy chest
    r = evaluate_fidelity(es_of(book, box), ann(counts=[["eq", "1", "bookcase"], ["eq", "1", "toy_chest"]]))
    assert [x.satisfied for x in r.cnt] == [True, False]
    assert r.matching == {"b0": "bookcase", "x0": None}
    stand_in = box_object("s0", "storage_box", (2, 0, 2), (0.5, 0.5, 0.5))
    stand_in = stand_in.model_copy(update={"asset": stand_in.asset.model_copy(update={"substituted_from": "toy chest"})})
    r = evaluate_fidelity(es_of(stand_in), ann(counts=[["eq", "1", "toy_chest"], ["eq", "1", "storage_box"]]))
    assert [x.satisfied for x in r.cnt] == [False, True]


# --- ATR ---------------------------------------------------------------------------------

def test_size_words_from_dimensions():
    single = es_of(box_object("b", "bed", (2, 0, 2), (0.95, 0.6, 2.0))).objects[0]
    king = es_of(box_object("b", "bed", (2, 0, 2), (1.95, 0.6, 2.1))).objects[0]
    assert judge(single, "single") == (True, "size") and judge(single, "king-size")[0] is False
    assert judge(king, "king-size") == (True, "size") and judge(king, "twin")[0] is False
    big_rug = es_of(box_object("r", "rug", (2, 0, 2), (3.0, 0.01, 2.0))).objects[0]
    small_rug = es_of(box_object("r", "rug", (2, 0, 2), (1.0, 0.01, 0.8))).objects[0]
    assert judge(big_rug, "large")[0] and not judge(small_rug, "large")[0] and judge(small_rug, "small")[0]
    sofa3 = es_of(box_object("s", "sofa", (2, 0, 2), (2.1, 0.8, 0.9))).objects[0]
    assert judge(sofa3, "three-seat")[0] and not judge(sofa3, "two-seat")[0]
    tall = es_of(box_object("k", "bookshelf", (2, 0, 2), (0.9, 2.1, 0.3))).objects[0]
    assert judge(tall, "tall")[0] and not judge(tall, "short")[0]


def test_shape_colour_and_unknown_words():
    table = es_of(box_object("t", "dining_table", (2, 0, 2), (1.6, 0.75, 0.9))).objects[0]
    assert judge(table, "rectangular") == (True, "shape")
    assert judge(table, "round")[0] is False
    # shape comes from the mesh: a plain box labelled l_shaped_desk is not L-shaped, the real asset is
    desk = es_of(box_object("d", "l_shaped_desk", (2, 0, 2), (1.6, 0.75, 1.4))).objects[0]
    assert judge(desk, "L-shaped") == (False, "shape")
    real = box_object("d", "l_shaped_desk", (2, 0, 2), (1.6, 0.75, 1.4))
    real = real.model_copy(update={"asset": AssetRef(source="procedural", id="l_shaped_desk", params={"seed": 0})})
    assert judge(es_of(real).objects[0], "L-shaped") == (True, "shape")
    # colour comes from the mesh's materials, not from the asset's parameters
    rug = box_object("r", "rug", (2, 0, 2), (2, 0.01, 1.4), attributes=["fluffy"])
    rug = rug.model_copy(update={"asset": rug.asset.model_copy(update={"params": {"color": "red"}})})
    o = es_of(rug).objects[0]
    assert judge(o, "red") == (False, "colour")
    o.mesh.visual.face_colors = [190, 40, 40, 255]
    assert judge(o, "red") == (True, "colour") and judge(o, "blue")[0] is False
    assert judge(o, "fluffy") == (True, "metadata") and judge(o, "velvet") == (False, "metadata")


def test_atr_counts_instances():
    es = es_of(box_object("b0", "bed", (1, 0, 1.2), (0.95, 0.6, 2.0)), box_object("b1", "bed", (3, 0, 1.2), (1.6, 0.6, 2.0)))
    r = evaluate_fidelity(es, ann(counts=[["eq", "2", "bed"]], attributes=[["eq", "1", "bed", "twin"],
                                                                           ["eq", "2", "bed", "twin"],
                                                                           ["eq", "1", "sofa", "large"]]))
    assert [x.satisfied for x in r.atr] == [True, False, False]
    assert r.atr[2].note.startswith("no matched object")


# --- OOR -----------------------------------------------------------------------------------

def test_object_relations():
    desk = box_object("desk", "desk", (2.0, 0, 0.35), (1.3, 0.75, 0.65))            # faces +Z
    facing = box_object("chair", "chair", (2.0, 0, 1.1), (0.5, 0.9, 0.5), yaw=180.0)  # faces -Z, to the desk
    away = box_object("chair2", "chair", (3.2, 0, 1.7), (0.5, 0.9, 0.5), yaw=0.0)
    laptop = box_object("laptop", "laptop", (2.0, 0.75, 0.35), (0.34, 0.02, 0.24), level="small")
    lamp = box_object("lamp", "lamp", (3.0, 0, 0.3), (0.3, 1.5, 0.3))
    es = es_of(desk, facing, away, laptop, lamp)
    o = {x.id: x for x in es.objects}
    assert P.face_to(o["chair"], o["desk"]) and not P.face_to(o["chair2"], o["desk"])
    assert P.on_top(o["laptop"], o["desk"]) and not P.on_top(o["chair"], o["desk"])
    assert P.in_front_of(o["chair"], o["desk"]) and not P.in_front_of(o["lamp"], o["desk"])
    # SceneEval's next_to: box distance in [0, 0.5] m, a Gaussian (sigma 0.25) outside, above 0.5 below 0.794 m
    assert P.next_to(o["lamp"], o["desk"]) and P.next_to(o["lamp"], o["chair"]) and not P.next_to(o["lamp"],
                                                                                                   o["chair2"])
    assert P.right_of(o["lamp"], o["desk"]) and not P.left_of(o["lamp"], o["desk"])
    r = evaluate_fidelity(es, ann(counts=[["eq", "2", "chair"], ["eq", "1", "desk"]], object_relations=[
        ["eq", "1", "face_to", "chair", "desk"], ["eq", "2", "face_to", "chair", "desk"],
        ["eq", "1", "on_top", "laptop", "desk"], ["eq", "1", "dances_with", "chair", "desk"],
        ["eq", "1", "next_to", "sofa", "desk"]]))
    assert [x.satisfied for x in r.oor] == [True, False, True, False, False]
    assert r.unjudged == ["eq 1 dances_with chair desk"]
    assert r.summary()["OOR"] == pytest.approx(2 / 5)


def test_middle_of_and_surround():
    sofa = box_object("sofa", "sofa", (2.0, 0, 0.5), (2.0, 0.8, 0.9))
    tv = box_object("tv", "tv_stand", (2.0, 0, 3.6), (1.5, 0.5, 0.4), yaw=180.0)
    mid = box_object("ct", "coffee_table", (2.0, 0, 2.0), (1.0, 0.45, 0.6))
    off = box_object("ct2", "coffee_table", (3.5, 0, 0.6), (0.5, 0.45, 0.5))
    es = es_of(sofa, tv, mid, off)
    o = {x.id: x for x in es.objects}
    assert P.middle_of(o["ct"], o["sofa"], o["tv"]) and not P.middle_of(o["ct2"], o["sofa"], o["tv"])
    table = box_object("t", "dining_table", (2.0, 0, 2.0), (1.6, 0.75, 0.9))
    around = [box_object(f"c{k}", "chair", p, (0.45, 0.9, 0.45)) for k, p in
              enumerate([(1.5, 0, 1.25), (2.5, 0, 1.25), (1.5, 0, 2.75), (2.5, 0, 2.75)])]
    one_side = [box_object(f"c{k}", "chair", (0.9 + 0.6 * k, 0, 1.25), (0.45, 0.9, 0.45)) for k in range(4)]
    spec = ann(counts=[["eq", "4", "chair"]], object_relations=[["eq", "4", "surround", "chair", "dining_table"]])
    assert evaluate_fidelity(es_of(table, *around), spec).oor[0].satisfied
    assert not evaluate_fidelity(es_of(table, *one_side), spec).oor[0].satisfied


# --- OAR ---------------------------------------------------------------------------------------

def test_arch_relations():
    room = box_room(4.0, 4.0, 2.7, windows=[Opening(id="w", kind="window", wall=2, position=2.0, width=1.0,
                                                    height=1.0, sill=0.9)])   # wall 2 is x = 4
    bed = box_object("bed", "bed", (0.8, 0, 1.05), (1.6, 0.6, 2.1))            # in the corner x=0, z=0
    island = box_object("isl", "kitchen_island", (2.0, 0, 2.0), (1.2, 0.9, 0.6))
    mirror = box_object("m", "mirror", (0.015, 1.2, 3.0), (0.6, 0.9, 0.03), yaw=90.0, level="wall")
    pend = box_object("p", "pendant_light", (2.0, 2.2, 2.0), (0.4, 0.5, 0.4), level="ceiling")
    desk = box_object("d", "desk", (3.5, 0, 2.0), (1.2, 0.75, 0.6), yaw=-90.0)
    es = es_of(bed, island, mirror, pend, desk, room=room)
    o = {x.id: x for x in es.objects}
    assert P.against_wall(o["bed"], es) and not P.against_wall(o["isl"], es)
    assert P.corner_of_room(o["bed"], es) and not P.corner_of_room(o["d"], es)
    # SceneEval's middle_of_room widens with the object: a 2.1 m bed in a 4 m room's corner still counts
    assert P.middle_of_room(o["isl"], es) and P.middle_of_room(o["bed"], es) and not P.middle_of_room(o["m"], es)
    # SceneEval's on_wall: in front of a wall and within 1 cm of it, at any height (the bed touching one counts)
    assert P.on_wall(o["m"], es) and P.on_wall(o["bed"], es) and not P.on_wall(o["isl"], es)
    assert P.hang_from_ceiling(o["p"], es) and not P.hang_from_ceiling(o["isl"], es)
    assert P.arch_next_to(o["d"], es, "window") and not P.arch_next_to(o["bed"], es, "window")
    r = evaluate_fidelity(es, ann(counts=[["eq", "1", "bed"]], arch_relations=[
        ["eq", "1", "against_wall", "bed"], ["eq", "1", "middle_of_room", "m"],
        ["eq", "1", "next_to", "desk", "window"], ["eq", "1", "on_wall", "mirror"], ["eq", "1", "hover", "bed"]]))
    assert [x.satisfied for x in r.oar] == [True, False, True, True, False]
    assert r.summary()["OAR"] == pytest.approx(3 / 5)


def test_scene_without_specs_has_no_values_not_nan():
    r = evaluate_fidelity(es_of(), ann())
    assert r.summary() == {"CNT": None, "ATR": None, "OOR": None, "OAR": None, "ATR_meta": None,
                           "n_specs": {"CNT": 0, "ATR": 0, "OOR": 0, "OAR": 0, "ATR_meta": 0}}


def test_generic_object_is_not_a_narrower_target():
    # judged by what was placed: a generic table is a table, not the dining table the text asked for
    table = box_object("t", "table", (2, 0, 2), (1.6, 0.75, 0.9))
    r = evaluate_fidelity(es_of(table), ann(counts=[["eq", "1", "dining_table"], ["eq", "0", "chair"]]))
    assert r.matching == {"t": None}
    r = evaluate_fidelity(es_of(table), ann(counts=[["eq", "1", "table"], ["eq", "1", "dining_table"]]))
    assert r.matching == {"t": "table"}
    r = evaluate_fidelity(es_of(table), ann(counts=[["eq", "1", "dining_table"], ["eq", "1", "coffee_table"]]))
    assert r.matching == {"t": None}   # ambiguous: not counted for either

"""Plausibility metrics on hand-built box scenes whose correct values are known."""

from __future__ import annotations

import math

import numpy as np

import pytest

from hsm.evaluate import build_eval_scene, evaluate_plausibility
from hsm.evaluate.fixtures import box_object, box_room, box_scene
from hsm.evaluate.plausibility import (accessibility, collisions, door_occlusion, in_bound_ratios, navigability,
                                       support)
from hsm.evaluate.runner import EvalReport, SceneEvaluation
from hsm.room import Opening


def es_of(*objects, room=None):
    return build_eval_scene(box_scene(list(objects), room=room))


# --- COL ---------------------------------------------------------------------------

def test_two_overlapping_boxes_collide():
    es = es_of(box_object("a", "box", (1.0, 0, 1.0), (1, 1, 1)), box_object("b", "box", (1.5, 0, 1.0), (1, 1, 1)),
               box_object("c", "box", (3.3, 0, 3.3), (0.5, 0.5, 0.5)))
    col = collisions(es)
    assert col == {"a": ["b"], "b": ["a"]}
    res = evaluate_plausibility(es)
    assert res.col_objects == pytest.approx(2 / 3)
    assert res.scene_in_collision is True


def test_touching_boxes_do_not_collide():
    # faces touch exactly at x = 1.5; the 5 mm re-test separates them
    es = es_of(box_object("a", "box", (1.0, 0, 1.0), (1, 1, 1)), box_object("b", "box", (2.0, 0, 1.0), (1, 1, 1)))
    assert collisions(es) == {}


def test_shallow_overlap_below_move_distance_passes_deep_one_fails():
    shallow = es_of(box_object("a", "box", (1.0, 0, 1.0), (1, 1, 1)),
                    box_object("b", "box", (1.998, 0, 1.0), (1, 1, 1)))   # 2 mm overlap < 5 mm
    deep = es_of(box_object("a", "box", (1.0, 0, 1.0), (1, 1, 1)),
                 box_object("b", "box", (1.98, 0, 1.0), (1, 1, 1)))       # 2 cm overlap
    assert collisions(shallow) == {}
    assert set(collisions(deep)) == {"a", "b"}


# --- SUP ---------------------------------------------------------------------------

def test_floating_object_is_unsupported():
    es = es_of(box_object("ground", "box", (1.0, 0, 1.0), (0.5, 0.5, 0.5)),
               box_object("floater", "box", (3.0, 0.5, 3.0), (0.5, 0.5, 0.5)))
    sup, types = support(es)
    assert sup == {"ground": True, "floater": False}
    assert types["floater"] in ("ground", "object")  # treated identically
    assert evaluate_plausibility(es).sup == pytest.approx(0.5)


def test_object_on_object_supported_but_not_when_overhanging():
    table = box_object("table", "box", (2.0, 0, 2.0), (1.0, 0.7, 1.0))
    on = box_object("on", "box", (2.0, 0.7, 2.0), (0.3, 0.1, 0.3))
    # centroid at x = 2.7, beyond the table edge at x = 2.5: contacts exist but do not enclose it
    over = box_object("over", "box", (2.7, 0.7, 1.8), (0.6, 0.1, 0.2))
    sup, _ = support(es_of(table, on, over))
    assert sup == {"table": True, "on": True, "over": False}


def test_wall_and_ceiling_objects():
    room = box_room(4, 4, 2.7)
    painting = box_object("p", "painting", (0.02, 1.2, 2.0), (0.8, 0.6, 0.04), yaw=90.0, level="wall")
    away = box_object("q", "painting", (0.3, 1.2, 1.0), (0.8, 0.6, 0.04), yaw=90.0, level="wall")
    lamp = box_object("l", "ceiling_lamp", (2.0, 2.55, 2.0), (0.4, 0.15, 0.4), level="ceiling")
    low = box_object("m", "ceiling_lamp", (1.0, 2.0, 3.0), (0.4, 0.15, 0.4), level="ceiling")
    ground = box_object("g", "box", (3.0, 0, 3.0), (0.3, 0.3, 0.3))
    sup, types = support(es_of(painting, away, lamp, low, ground, room=room))
    assert {k: types[k] for k in "pqlm"} == {"p": "wall", "q": "wall", "l": "ceiling", "m": "ceiling"}
    assert sup == {"p": True, "q": False, "l": True, "m": False, "g": True}


def test_floor_is_lowest_object_like_sceneeval():
    # a lone raised object defines the floor height itself, so it counts as supported
    es = es_of(box_object("only", "box", (2.0, 0.4, 2.0), (0.5, 0.5, 0.5)))
    assert es.floor_y == pytest.approx(0.4)
    assert support(es)[0] == {"only": True}


# --- OOB ---------------------------------------------------------------------------

def test_object_outside_the_room_is_oob():
    es = es_of(box_object("half_out", "box", (4.0, 0, 2.0), (1.0, 1.0, 1.0)),
               box_object("flush", "box", (0.5, 0, 0.5), (1.0, 1.0, 1.0)),
               box_object("out", "box", (6.0, 0, 2.0), (0.5, 0.5, 0.5)))
    r = in_bound_ratios(es)
    assert r["flush"] == 1.0
    assert r["out"] == 0.0
    assert 0.4 < r["half_out"] < 0.6
    assert evaluate_plausibility(es).oob_objects == pytest.approx(2 / 3)


# --- NAV ---------------------------------------------------------------------------

def test_empty_room_is_fully_navigable():
    assert navigability(es_of()) == (1.0, 1)


def test_wall_to_wall_barrier_halves_navigability():
    room = box_room(4.0, 2.0)
    barrier = box_object("barrier", "box", (2.0, 0, 1.0), (0.4, 1.0, 2.0))
    nav, n = navigability(es_of(barrier, room=room))
    assert n == 2
    assert nav == pytest.approx(0.5, abs=0.03)


def test_high_objects_are_ignored_by_nav():
    room = box_room(4.0, 2.0)
    shelf = box_object("high", "box", (2.0, 2.2, 1.0), (0.4, 0.3, 2.0))
    floor_obj = box_object("low", "box", (0.3, 0, 0.3), (0.1, 0.1, 0.1))  # keeps the floor at y = 0
    nav, n = navigability(es_of(shelf, floor_obj, room=room))
    assert n == 1 and nav == 1.0


# --- ACC ---------------------------------------------------------------------------

def test_blocked_front_gives_zero_accessibility():
    wardrobe = box_object("w", "wardrobe", (2.0, 0, 0.3), (1.2, 2.0, 0.6))  # faces +Z
    block = box_object("b", "box", (2.0, 0, 1.0), (2.0, 1.0, 0.8))          # z 0.6 .. 1.4 covers the strip
    acc = accessibility(es_of(wardrobe, block))
    assert acc["w"] == 0.0
    assert acc["b"] == -1.0
    # a block from z = 0.75 leaves the strip's first 0.1 m of 0.2 m (z 0.65 .. 0.85) free
    half = box_object("b", "box", (2.0, 0, 1.15), (2.0, 1.0, 0.8))
    assert accessibility(es_of(wardrobe, half))["w"] == pytest.approx(0.5, abs=0.1)


def test_open_chair_is_fully_accessible_and_items_without_sides_are_left_out():
    chair = box_object("c", "chair", (2.0, 0, 2.0), (0.5, 0.9, 0.5))
    book = box_object("k", "book", (1.0, 0, 1.0), (0.15, 0.03, 0.22), level="small")
    res = evaluate_plausibility(es_of(chair, book))
    assert res.access == {"c": 1.0, "k": -1.0}
    assert res.acc == 1.0


def test_turned_object_uses_its_own_front():
    # yaw 180: the wardrobe faces -Z; the block in +Z now sits behind it and does not matter
    wardrobe = box_object("w", "wardrobe", (2.0, 0, 1.0), (1.2, 2.0, 0.6), yaw=180.0)
    block = box_object("b", "box", (2.0, 0, 2.0), (2.0, 1.0, 1.0))
    assert accessibility(es_of(wardrobe, block))["w"] == pytest.approx(1.0)


# --- doors -----------------------------------------------------------------------------

def test_blocked_door():
    door = Opening(id="door_0", kind="door", wall=3, position=2.0, width=1.0, height=2.1)  # wall 3 is z = 0
    room = box_room(4, 4, doors=[door])
    sofa = box_object("sofa", "sofa", (2.0, 0, 0.5), (2.0, 0.8, 0.9))
    assert door_occlusion(es_of(sofa, room=room))["door_0"] == pytest.approx(0.9)
    assert door_occlusion(es_of(room=room))["door_0"] == 0.0
    assert evaluate_plausibility(es_of(sofa, room=room)).summary()["doors_blocked"] == ["door_0"]


# --- empty and aggregate -----------------------------------------------------------------

def test_empty_scene_has_defined_values():
    s = evaluate_plausibility(es_of()).summary()
    assert s == {"n_objects": 0, "COL_ob": 0.0, "COL_sc": False, "SUP": 1.0, "NAV": 1.0, "ACC": 1.0, "OOB": 0.0,
                 "n_acc_scored": 0, "doors_blocked": []}
    agg = EvalReport().aggregate()
    assert all(not (isinstance(v, float) and math.isnan(v)) for v in agg.values())
    assert agg["COL_ob"] == 0.0 and agg["SUP"] == 100.0 and agg["NAV"] == 1.0 and agg["CNT"] is None


def test_aggregate_pools_objects_and_counts_scenes():
    colliding = es_of(box_object("a", "box", (1.0, 0, 1.0), (1, 1, 1)), box_object("b", "box", (1.5, 0, 1.0), (1, 1, 1)))
    clean = es_of(*[box_object(f"o{k}", "box", (0.5 + k, 0, 2.0), (0.5, 0.5, 0.5)) for k in range(3)])
    rep = EvalReport([SceneEvaluation("x", evaluate_plausibility(colliding)),
                      SceneEvaluation("y", evaluate_plausibility(clean))])
    agg = rep.aggregate()
    assert agg["COL_ob"] == pytest.approx(100 * 2 / 5)
    assert agg["macro"]["COL_ob"] == pytest.approx(50.0)
    assert agg["COL_sc"] == pytest.approx(50.0)
    assert agg["objects_per_scene"] == 2.5


def test_deterministic():
    es = es_of(box_object("a", "box", (4.0, 0, 2.0), (1.0, 1.0, 1.0)), box_object("b", "chair", (2, 0, 2), (0.5, 0.9, 0.5)))
    assert evaluate_plausibility(es).details() == evaluate_plausibility(es).details()


def test_furnished_surfaces_counts_furniture_carrying_objects():
    from hsm.evaluate.runner import furnished_surfaces
    from hsm.scene import SupportRef

    table = box_object("table_0", "table", (1.0, 0, 1.0), (1.0, 0.7, 1.0))
    shelf = box_object("shelf_0", "bookshelf", (3.0, 0, 0.3), (0.9, 1.8, 0.3))
    chair = box_object("chair_0", "chair", (2.0, 0, 2.0), (0.5, 0.9, 0.5))
    book = box_object("book_0", "book", (1.0, 0.7, 1.0), (0.15, 0.03, 0.22), level="small",
                      support=SupportRef(region_id="table_0/surface_0", parent_id="table_0"))
    assert furnished_surfaces(box_scene([table, shelf, chair, book])) == (1, 2)
    assert furnished_surfaces(box_scene([])) == (0, 0)


def test_access_strip_follows_yaw():
    from hsm.evaluate.plausibility import side_strip

    # yaw 90 turns the front from +Z to +X: the front strip lies 0.3 + 0.05 + 0.1 m along +X
    wardrobe = box_object("w", "wardrobe", (0.3, 0, 2.0), (1.2, 2.0, 0.6), yaw=90.0)
    es = es_of(wardrobe)
    c, size = side_strip(es.objects[0], "front")
    assert np.allclose(c, [0.75, 2.0]) and np.allclose(size, (1.2, 0.2))
    block = box_object("b", "box", (1.0, 0, 2.0), (0.8, 1.0, 2.0))           # x 0.6 .. 1.4
    assert accessibility(es_of(wardrobe, block))["w"] == 0.0
    assert accessibility(es_of(wardrobe))["w"] == 1.0

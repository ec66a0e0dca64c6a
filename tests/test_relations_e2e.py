"""Text -> scene (hsm.generate) -> evaluator, for the spatial relations: both sides, floor, wall and surface.

Each scene is generated once (offline planner, no extra objects) and checked three ways:

* the evaluator (``hsm eval``'s fidelity metrics with an annotation of the text) counts the relation;
* the scene report (``report.relations``) says it holds;
* an independent look at the world: "left" is the left hand of someone standing in front of the
  reference and facing it (for small objects: of the person using the furniture -- the diner at the
  plate, the user at the desk), computed here from yaw and positions only.
"""

from __future__ import annotations

import numpy as np
import pytest

from hsm.conventions import front_vector
from hsm.evaluate.annotations import annotation_from_dict
from hsm.evaluate.runner import evaluate_scene
from hsm.pipeline.options import GenerateOptions
from hsm.pipeline.run import generate
from hsm.room import Opening, Room

OPTIONS = GenerateOptions(extra_objects=False, suggested_small=False)
UP = np.array([0.0, 1.0, 0.0])


def room(w: float, d: float) -> Room:
    """A w x d room with its door on wall 3 (z = 0) near the far corner."""
    return Room(vertices=[(0, 0), (0, d), (w, d), (w, 0)], height=2.7,
                doors=[Opening(id="door_0", kind="door", wall=3, position=w - 0.6, width=0.8, height=2.0)])


def scene_of(text: str, w: float = 4.5, d: float = 4.0):
    return generate(text, room=room(w, d), seed=0, options=OPTIONS)


def objs(scene, category: str):
    out = [o for o in scene.objects if o.category == category]
    assert out, f"no {category} in the scene: {[o.category for o in scene.objects]}"
    return out


def centre(o) -> np.ndarray:
    x, y, z = o.transform.position
    return np.array([x, y + o.dimensions[1] / 2, z])


def viewer_left(ref) -> np.ndarray:
    """Left hand of someone standing in front of ``ref`` and facing it."""
    facing = -front_vector(ref.transform.yaw_deg)
    return np.cross(UP, facing)


def user_left(user_front: np.ndarray) -> np.ndarray:
    """Left hand of a person facing ``user_front``."""
    return np.cross(UP, user_front)


def evaluated(scene, **specs):
    ann = annotation_from_dict({"id": "t", **specs})
    fid = evaluate_scene(scene, ann).fidelity
    assert fid is not None
    return fid


def report(scene, subject: str, relation: str):
    hits = [r for r in scene.report.relations if r.subject.split(" #")[0] == subject and r.relation == relation]
    assert hits, f"no {subject} {relation} in the report: {[(r.subject, r.relation) for r in scene.report.relations]}"
    return hits[0]


def all_satisfied(results) -> list[str]:
    return [f"{r.spec}: {r.count} {r.note}" for r in results if not r.satisfied]


# --- floor: left and right of the bed, in front, above (wall), against the wall ----------------------------

@pytest.fixture(scope="module")
def bedroom():
    return scene_of("A bedroom with a bed against the wall, a nightstand to the left of the bed, a dresser to the "
                    "right of the bed, a bench at the foot of the bed and a painting above the bed.")


@pytest.fixture(scope="module")
def bedroom_mirrored():
    return scene_of("A bedroom with a bed, a nightstand to the right of the bed and a wardrobe to the left of the bed.")


def test_nightstand_left_and_dresser_right_of_the_bed(bedroom):
    bed, ns, dresser = objs(bedroom, "bed")[0], objs(bedroom, "nightstand")[0], objs(bedroom, "dresser")[0]
    left = viewer_left(bed)
    assert (centre(ns) - centre(bed)) @ left > 0.5 and (centre(dresser) - centre(bed)) @ left < -0.5
    fid = evaluated(bedroom, counts=[["eq", "1", "bed"], ["eq", "1", "nightstand"], ["eq", "1", "dresser"],
                                     ["eq", "1", "bench"], ["eq", "1", "painting"]],
                    object_relations=[["eq", "1", "left_of", "nightstand", "bed"],
                                      ["eq", "1", "right_of", "dresser", "bed"],
                                      ["eq", "0", "right_of", "nightstand", "bed"],
                                      ["eq", "0", "left_of", "dresser", "bed"],
                                      ["eq", "1", "in_front_of", "bench", "bed"],
                                      ["eq", "1", "above", "painting", "bed"]],
                    arch_relations=[["eq", "1", "against_wall", "bed"], ["eq", "1", "on_wall", "painting"]])
    assert all_satisfied(fid.cnt + fid.oor + fid.oar) == []
    for subject, relation in (("nightstand", "left_of"), ("dresser", "right_of"), ("bench", "in_front_of"),
                              ("painting", "above")):
        assert report(bedroom, subject, relation).holds


def test_nightstand_right_and_wardrobe_left_of_the_bed(bedroom_mirrored):
    s = bedroom_mirrored
    bed, ns, wardrobe = objs(s, "bed")[0], objs(s, "nightstand")[0], objs(s, "wardrobe")[0]
    left = viewer_left(bed)
    assert (centre(ns) - centre(bed)) @ left < -0.5 and (centre(wardrobe) - centre(bed)) @ left > 0.5
    fid = evaluated(s, counts=[["eq", "1", "bed"]],
                    object_relations=[["eq", "1", "right_of", "nightstand", "bed"],
                                      ["eq", "1", "left_of", "wardrobe", "bed"],
                                      ["eq", "1", "next_to", "nightstand", "bed"]])
    assert all_satisfied(fid.oor) == []
    assert report(s, "nightstand", "right_of").holds and report(s, "wardrobe", "left_of").holds


# --- surface: a place setting (the diner's frame) and a desk (the user's frame) -----------------------------

@pytest.fixture(scope="module")
def dining():
    return scene_of("A dining room with a table and two chairs; on the table two plates, each with a fork to the "
                    "left of the plate and a knife to the right of the plate.")


def test_fork_left_and_knife_right_of_the_plate_at_a_place_setting(dining):
    plates, chairs = objs(dining, "plate"), objs(dining, "chair")
    forks, knives = objs(dining, "fork"), objs(dining, "knife")
    for cutlery, sign in ((forks, 1.0), (knives, -1.0)):
        for c in cutlery:
            plate = min(plates, key=lambda p: float(np.linalg.norm(centre(p) - centre(c))))
            diner = min(chairs, key=lambda ch: float(np.linalg.norm(centre(ch) - centre(plate))))
            facing = centre(plate) - centre(diner)
            facing[1] = 0.0
            # the plate faces its diner, and the fork lies on the diner's left
            assert front_vector(plate.transform.yaw_deg) @ facing < 0
            assert sign * ((centre(c) - centre(plate)) @ user_left(facing / np.linalg.norm(facing))) > 0.05
    fid = evaluated(dining, counts=[["eq", "2", "plate"]],
                    object_relations=[["eq", str(len(forks)), "left_of", "fork", "plate"],
                                      ["eq", str(len(knives)), "right_of", "knife", "plate"],
                                      ["eq", "0", "right_of", "fork", "plate"],
                                      ["eq", "2", "on_top", "plate", "dining_table"]])
    assert all_satisfied(fid.cnt + fid.oor) == []
    assert report(dining, "fork", "left_of").holds and report(dining, "knife", "right_of").holds


@pytest.fixture(scope="module")
def office():
    return scene_of("An office with a desk and a chair, a keyboard on the desk, a mouse to the right of the keyboard, "
                    "a phone to the left of the keyboard, a bookshelf next to the desk and a plant in the corner.")


def test_mouse_right_and_phone_left_of_the_keyboard_in_the_users_frame(office):
    kb, mouse, phone = objs(office, "keyboard")[0], objs(office, "mouse")[0], objs(office, "phone")[0]
    chair = objs(office, "chair")[0]
    user_front = front_vector(chair.transform.yaw_deg)
    assert user_front @ (centre(kb) - centre(chair)) > 0  # the user faces the desk
    left = user_left(user_front)
    assert (centre(mouse) - centre(kb)) @ left < -0.05 and (centre(phone) - centre(kb)) @ left > 0.05
    fid = evaluated(office, counts=[["eq", "1", "keyboard"], ["eq", "1", "mouse"]],
                    object_relations=[["eq", "1", "right_of", "mouse", "keyboard"],
                                      ["eq", "1", "left_of", "phone", "keyboard"],
                                      ["eq", "1", "on_top", "keyboard", "desk"],
                                      ["eq", "1", "next_to", "bookshelf", "desk"],
                                      ["eq", "1", "face_to", "chair", "desk"]],
                    arch_relations=[["eq", "1", "corner_of_room", "plant"]])
    assert all_satisfied(fid.cnt + fid.oor + fid.oar) == []
    assert report(office, "mouse", "right_of").holds and report(office, "phone", "left_of").holds


# --- floor groups: each side, around, in front / behind, across from and facing (wall) ---------------------

@pytest.fixture(scope="module")
def living():
    return scene_of("A living room with a sofa in the middle of the room with a plant behind it, a coffee table in "
                    "front of the sofa, a floor lamp on each side of the sofa, and a TV across from the sofa.")


def test_lamp_on_each_side_and_tv_across_from_the_sofa(living):
    sofa, lamps = objs(living, "sofa")[0], objs(living, "floor_lamp")
    left = viewer_left(sofa)
    assert len(lamps) == 2 and sorted(np.sign([(centre(x) - centre(sofa)) @ left for x in lamps])) == [-1.0, 1.0]
    fid = evaluated(living, counts=[["eq", "1", "sofa"], ["eq", "2", "floor_lamp"], ["eq", "1", "tv"]],
                    object_relations=[["eq", "1", "left_of", "floor_lamp", "sofa"],
                                      ["eq", "1", "right_of", "floor_lamp", "sofa"],
                                      ["eq", "2", "on_each_side", "floor_lamp", "sofa"],
                                      ["eq", "1", "across_from", "tv", "sofa"],
                                      ["eq", "1", "face_to", "tv", "sofa"],
                                      ["eq", "1", "face_to", "sofa", "tv"],
                                      ["eq", "1", "in_front_of", "coffee_table", "sofa"],
                                      ["eq", "1", "behind", "plant", "sofa"],
                                      ["eq", "1", "between", "coffee_table", "sofa", "tv"]],
                    arch_relations=[["eq", "1", "middle_of_room", "sofa"], ["eq", "1", "on_wall", "tv"]])
    assert all_satisfied(fid.cnt + fid.oor + fid.oar) == []
    assert report(living, "floor_lamp", "on_each_side").holds and report(living, "tv", "face_to").holds


@pytest.fixture(scope="module")
def chairs_around():
    return scene_of("A dining room with a round table and four chairs around the table, and a pendant lamp above "
                    "the table.")


def test_chairs_around_the_table(chairs_around):
    fid = evaluated(chairs_around, counts=[["eq", "4", "chair"], ["eq", "1", "dining_table"]],
                    attributes=[["eq", "1", "dining_table", "round"]],
                    object_relations=[["eq", "4", "surround", "chair", "dining_table"],
                                      ["eq", "4", "face_to", "chair", "dining_table"],
                                      ["eq", "1", "above", "pendant_lamp", "dining_table"]],
                    arch_relations=[["eq", "1", "hang_from_ceiling", "pendant_lamp"]])
    assert all_satisfied(fid.cnt + fid.atr + fid.oor + fid.oar) == []
    assert report(chairs_around, "chair", "surround").holds


# --- wall: left and right of a wall object ------------------------------------------------------------------

@pytest.fixture(scope="module")
def hallway():
    return scene_of("A hallway with a mirror on the wall, a clock on the wall to the left of the mirror and a "
                    "painting on the wall to the right of the mirror.")


def test_clock_left_and_painting_right_of_the_mirror(hallway):
    mirror, clock, painting = objs(hallway, "mirror")[0], objs(hallway, "clock")[0], objs(hallway, "painting")[0]
    left = viewer_left(mirror)
    assert (centre(clock) - centre(mirror)) @ left > 0.1 and (centre(painting) - centre(mirror)) @ left < -0.1
    fid = evaluated(hallway, object_relations=[["eq", "1", "left_of", "clock", "mirror"],
                                               ["eq", "1", "right_of", "painting", "mirror"]],
                    arch_relations=[["eq", "1", "on_wall", "clock"], ["eq", "1", "on_wall", "painting"]],
                    counts=[["eq", "1", "mirror"]])
    assert all_satisfied(fid.cnt + fid.oor + fid.oar) == []


def test_report_lists_every_plan_relation_once(bedroom, living):
    for s in (bedroom, living):
        keys = [(r.subject, r.relation, r.target) for r in s.report.relations]
        assert len(keys) == len(set(keys)) > 0
        assert any(r.across_motifs for r in living.report.relations)

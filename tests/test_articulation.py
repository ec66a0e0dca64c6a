"""Movable parts of procedural assets: drawers slide, doors turn on their hinge side, lids lift at the back."""

from __future__ import annotations

import json

import numpy as np
import pytest

from hsm import knowledge
from hsm.assets.articulation import DOOR_OPEN_DEG, DRAWER_TRAVEL, articulation, link_of_faces
from hsm.assets.procedural import generate
from hsm.scene import Joint, Scene

ARTICULATED = [
    "wardrobe",
    "dresser",
    "cabinet",
    "nightstand",
    "refrigerator",
    "oven",
    "dishwasher",
    "microwave",
    "washing_machine",
    "toy_chest",
    "chest_freezer",
    "filing_cabinet",
    "desk",
    "wall_cabinet",
    "vanity",
    "toilet",
]


def _asset(category: str):
    return generate(category, knowledge.current().objects[category].size.typical, 0)


@pytest.mark.parametrize("category", ARTICULATED)
def test_every_articulated_category_has_joints_in_range(category: str) -> None:
    a = _asset(category)
    joints = articulation(a.mesh)
    assert joints, category
    w, h, d = a.dimensions
    for j in joints:
        assert j.parent == "body" and j.limits[0] == 0.0
        if j.type == "prismatic":
            assert j.axis == (0.0, 0.0, 1.0)
            assert j.limits[1] == pytest.approx(DRAWER_TRAVEL * d, abs=1e-3)
        else:
            assert 80.0 <= j.limits[1] <= DOOR_OPEN_DEG
        assert j.handle is not None
        assert -w / 2 - 0.01 <= j.handle[0] <= w / 2 + 0.01 and 0 <= j.handle[1] <= h + 0.01
    faces = link_of_faces(a.mesh, joints)
    assert set(np.unique(faces)) == set(range(len(joints) + 1))


def test_door_hinges_opposite_its_handle_and_opens_outwards() -> None:
    joints = {j.child: j for j in articulation(_asset("wardrobe").mesh)}
    doors = [j for j in joints.values() if j.child.startswith("door")]
    assert len(doors) == 2
    for j in doors:
        assert j.handle is not None
        # the hinge is on the outer edge, the handle by the doors' meeting line
        assert abs(j.origin[0]) > abs(j.handle[0]) + 0.3
        # a small turn about the axis moves the handle forwards (+Z), out of the carcass
        axis, r = np.asarray(j.axis), np.asarray(j.handle) - np.asarray(j.origin)
        assert np.cross(axis, r)[2] > 0


def test_oven_door_folds_down_and_lid_lifts_at_the_back() -> None:
    oven = {j.child: j for j in articulation(_asset("oven").mesh)}
    assert oven["door_0"].axis == (1.0, 0.0, 0.0)
    assert "handle" in oven["door_0"].parts
    lid = articulation(_asset("toy_chest").mesh)[0]
    assert lid.axis == (-1.0, 0.0, 0.0) and lid.origin[2] < 0


def test_objects_without_joints_serialise_as_before() -> None:
    scene = Scene.model_validate(
        {
            "text": "t",
            "room": {"vertices": [[0, 0], [0, 3], [3, 3], [3, 0]], "height": 2.5},
            "objects": [
                {
                    "id": "box_0",
                    "category": "box",
                    "level": "floor",
                    "asset": {"source": "box", "id": "box"},
                    "transform": {},
                    "dimensions": [1, 1, 1],
                }
            ],
        }
    )
    text = scene.to_json()
    assert "articulation" not in text and "settle" not in text
    joint = Joint(
        name="drawer_0",
        type="prismatic",
        parent="body",
        child="drawer_0",
        axis=(0, 0, 1),
        origin=(0, 0.5, 0.5),
        limits=(0, 0.4),
    )
    moved = scene.model_copy(update={"objects": [scene.objects[0].model_copy(update={"articulation": [joint]})]})
    data = json.loads(moved.to_json())
    assert data["objects"][0]["articulation"][0]["type"] == "prismatic"
    assert Scene.from_json(moved.to_json()) == moved


def test_joint_validation() -> None:
    with pytest.raises(ValueError):
        Joint(name="d", type="revolute", parent="body", child="d", axis=(0, 2, 0), origin=(0, 0, 0), limits=(0, 1))
    with pytest.raises(ValueError):
        Joint(name="d", type="revolute", parent="body", child="d", axis=(0, 1, 0), origin=(0, 0, 0), limits=(1, 0))

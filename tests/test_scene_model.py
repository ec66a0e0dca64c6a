from __future__ import annotations

import json

import pytest
from pydantic import ValidationError

from hsm.room import rectangle_room
from hsm.scene import (SCHEMA_VERSION, AssetRef, MotifNode, Report, Scene, SceneObject, SupportRef, SupportRegion,
                       Transform)


def _scene() -> Scene:
    obj = SceneObject(id="table_0", category="table", description="a round wooden table", level="floor",
                      asset=AssetRef(source="procedural", id="table", params={"seed": 3, "round": True}),
                      transform=Transform(position=(1.5, 0.0, 1.25), yaw_deg=30.0),
                      dimensions=(1.0, 0.75, 1.0), support=SupportRef(region_id="floor"), motif_id="m0",
                      requirement_id=0, attributes=["round", "wooden"])
    cup = SceneObject(id="cup_0", category="cup", level="small", asset=AssetRef(source="procedural", id="cup"),
                      transform=Transform(position=(1.5, 0.75, 1.25), yaw_deg=-45.5),
                      dimensions=(0.08, 0.09, 0.08), support=SupportRef(region_id="table_0/surface_0",
                                                                        parent_id="table_0"), motif_id="m1")
    tree = MotifNode(id="m0", type="on_top", args={"count": 1, "obj": "cup"}, object_ids=["table_0"],
                     children=[MotifNode(id="m1", type="single", object_ids=["cup_0"])])
    reg = SupportRegion(id="table_0/surface_0", kind="surface", owner_id="table_0", height=0.75,
                        polygon=[(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)], clearance=0.5, is_top=True,
                        area=1.0)
    report = Report()
    report.add_unplaced(name="piano", requested=1, level="floor", stage="layout", reason="room too small")
    return Scene(text="a table with a cup", seed=7, options={"backend": "rules"},
                 room=rectangle_room(3.0, 2.5), objects=[obj, cup], motifs=[tree], regions=[reg], report=report)


def test_round_trip_is_lossless(tmp_path):
    s = _scene()
    path = s.save(tmp_path / "scene.json")
    back = Scene.load(path)
    assert back == s
    assert back.to_json() == s.to_json()
    data = json.loads(path.read_text())
    assert data["schema_version"] == SCHEMA_VERSION
    assert back.motifs[0].all_object_ids() == ["table_0", "cup_0"]
    assert back.report.unplaced[0].reason == "room too small"


def test_rejects_unknown_schema_version():
    data = json.loads(_scene().to_json())
    data["schema_version"] = "0.0"
    with pytest.raises(ValueError, match="schema version"):
        Scene.from_json(json.dumps(data))


def test_rejects_duplicate_ids_nan_and_bad_dimensions():
    s = _scene()
    with pytest.raises(ValidationError, match="duplicate object ids"):
        Scene(text="x", room=s.room, objects=[s.objects[0], s.objects[0]])
    with pytest.raises(ValidationError):
        Transform(position=(float("nan"), 0.0, 0.0))
    with pytest.raises(ValidationError, match="positive"):
        s.objects[0].model_copy().__class__(**{**s.objects[0].model_dump(), "dimensions": (1.0, 0.0, 1.0)})
    with pytest.raises(ValidationError):
        SceneObject(**{**s.objects[0].model_dump(), "colour": "red"})


def test_footprint_follows_yaw():
    o = _scene().objects[0].model_copy(update={"dimensions": (2.0, 0.75, 1.0),
                                                "transform": Transform(position=(0.0, 0.0, 0.0), yaw_deg=90.0)})
    fp = o.footprint()
    # width (local X) turned by +90° lies along world Z
    assert abs(fp[:, 0].max() - 0.5) < 1e-9 and abs(fp[:, 1].max() - 1.0) < 1e-9

"""Typed planner models: ranges, ids, room proposals, and the request-aware checks."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from hsm.errors import RoomError
from hsm.planner import schema as S
from hsm.planner.roomfit import proposal_to_room


def _obj(i, **kw):
    base = dict(id=i, name="chair", kind="floor", dimensions=(0.5, 0.9, 0.5))
    base.update(kw)
    return S.ObjectRequirement(**base)


@pytest.mark.parametrize("dims", [(0.5, -0.1, 0.5), (0.0, 1, 1), (21.0, 1, 1), (float("nan"), 1, 1)])
def test_dimensions_must_be_positive_and_sane(dims):
    with pytest.raises(ValidationError, match="dimensions must be in"):
        _obj(0, dimensions=dims)


def test_amount_bounds_and_unknown_fields():
    with pytest.raises(ValidationError):
        _obj(0, amount=0)
    with pytest.raises(ValidationError):
        _obj(0, amount=10_000)
    with pytest.raises(ValidationError):
        S.ObjectRequirement.model_validate({"id": 0, "name": "x", "kind": "floor", "dimensions": [1, 1, 1], "colour": 1})


def test_plan_rejects_unknown_ids():
    with pytest.raises(ValidationError, match="unknown parent id 7"):
        S.RequirementPlan(room_type="x", objects=[_obj(0, kind="small", parent=7)])
    with pytest.raises(ValidationError, match="unknown object id 3"):
        S.RequirementPlan(room_type="x", objects=[_obj(0)], relations=[S.Relation(subject=0, relation="next_to",
                                                                                 target=3)])
    with pytest.raises(ValidationError, match="unique"):
        S.RequirementPlan(room_type="x", objects=[_obj(0), _obj(0)])


def test_decompose_response_to_plan_requires_parents():
    d = S.DecomposeResponse(small_objects=[S.DecomposedObject(id=0, name="cup", dimensions=(0.1, 0.1, 0.1))])
    with pytest.raises(ValueError, match="needs a parent_object"):
        d.to_plan("kitchen")
    with pytest.raises(ValueError, match="no objects"):
        S.DecomposeResponse().to_plan("kitchen")


def test_room_proposal_shape_rules():
    ok = S.RoomProposal(room_vertices=[(0, 0), (0, 3), (4, 3), (4, 0)], door_location=(3.1, 0))
    room = proposal_to_room(ok, "bedroom")
    assert room.doors[0].wall == 3 and room.height == 2.5
    with pytest.raises(ValidationError, match="clockwise"):
        S.RoomProposal(room_vertices=[(0, 0), (4, 0), (4, 3), (0, 3)], door_location=(1, 0))
    with pytest.raises(ValidationError, match="start at"):
        S.RoomProposal(room_vertices=[(1, 0), (1, 3), (4, 3), (4, 0)], door_location=(2, 0))
    with pytest.raises(ValidationError, match="larger than"):
        S.RoomProposal(room_vertices=[(0, 0), (0, 3), (90, 3), (90, 0)], door_location=(2, 0))
    with pytest.raises(RoomError, match="from the nearest wall"):
        proposal_to_room(S.RoomProposal(room_vertices=[(0, 0), (0, 3), (4, 3), (4, 0)], door_location=(2, 1.5)), "x")
    with pytest.raises(RoomError, match="overlaps the door"):
        proposal_to_room(S.RoomProposal(room_vertices=[(0, 0), (0, 3), (4, 3), (4, 0)], door_location=(2, 0),
                                        window_locations=[(2.2, 0)]), "x")


def test_placement_check_catches_unknown_and_missing_motifs():
    req = S.PlacementRequest(room_type="x", room_vertices=[(0, 0), (0, 3), (4, 3), (4, 0)],
                             motifs=[S.MotifBox(id="a", extents=(1, 1, 1)), S.MotifBox(id="b", extents=(1, 1, 1))])
    with pytest.raises(ValueError, match="unknown motif ids"):
        S.check_response(req, S.PlacementResponse(positions=[S.MotifPlacement(id="z", position=(1, 1))]))
    with pytest.raises(ValueError, match="no position for motifs"):
        S.check_response(req, S.PlacementResponse(positions=[S.MotifPlacement(id="a", position=(1, 1))]))
    with pytest.raises(ValueError, match="wall_alignment_id 9"):
        S.check_response(req, S.PlacementResponse(positions=[
            S.MotifPlacement(id="a", position=(1, 1), wall_alignment=True, wall_alignment_id=9),
            S.MotifPlacement(id="b", position=(2, 2))]))
    assert S.MotifPlacement(id="a", position=(0, 0), rotation=-90).rotation == 270


def test_hierarchy_and_distribution_checks():
    req = S.MotifHierarchyRequest(description="d", objects=[S.MotifObject(name="book", amount=3)])
    node = S.MotifNodeSpec(motif_type="stack", objects=[S.MotifObject(name="book", amount=2)])
    with pytest.raises(ValueError, match="book 2/3"):
        S.check_response(req, S.MotifHierarchy(primary=node, composition=node))
    furn = S.FurnitureInfo(id=0, name="desk", dimensions=(1, 1, 1))
    surf = S.SurfaceInfo(layer=0, surface=0, height=0.7, space_above=1, width=1, depth=0.5)
    dreq = S.SmallDistributionRequest(furniture=furn, surfaces=[surf],
                                      objects=[_obj(3, kind="small", name="cup", amount=2)])
    with pytest.raises(ValueError, match="layer 1 surface 0 does not exist"):
        S.check_response(dreq, S.SmallDistribution(assignments=[S.SurfaceAssignment(object_id=3, layer=1, surface=0,
                                                                                    amount=2)]))
    with pytest.raises(ValueError, match="#3 1/2"):
        S.check_response(dreq, S.SmallDistribution(assignments=[S.SurfaceAssignment(object_id=3, layer=0, surface=0,
                                                                                    amount=1)]))
    preq = S.SmallPlacementRequest(furniture=furn, surface=surf, motifs=[S.MotifBox(id="m", extents=(0.1, 0.1, 0.1))])
    with pytest.raises(ValueError, match="off the"):
        S.check_response(preq, S.SmallPlacementResponse(placements=[S.SmallPlacement(id="m", position=(0.9, 0))]))

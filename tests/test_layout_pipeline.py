"""The pipeline's floor level goes through the DFS solver, plan relations included."""

from __future__ import annotations

import math

import numpy as np

import hsm
from hsm.planner.rules import RulePlanner
from hsm.planner.schema import Relation
from hsm.room import rectangle_room


class _FacingPlanner(RulePlanner):
    """The rules planner plus one cross-motif relation: the desk faces the bed."""

    def decompose(self, text):
        plan = super().decompose(text)
        ids = {o.name: o.id for o in plan.objects}
        rel = Relation(subject=ids["desk"], relation="face_to", target=ids["bed"])
        return plan.model_copy(update={"relations": [*plan.relations, rel]})


def _faces(subject, target) -> bool:
    from shapely.geometry import LineString, Polygon

    x, _, z = subject.transform.position
    t = math.radians(subject.transform.yaw_deg)
    ray = LineString([(x, z), (x + 100 * math.sin(t), z + 100 * math.cos(t))])
    return ray.intersects(Polygon(target.footprint()))


def test_plan_relation_between_motifs_is_honoured():
    text = "a bedroom with a bed, a wardrobe and a desk"

    def desk_faces_bed(scene):
        bed = next(o for o in scene.objects if o.category == "bed")
        desk = next(o for o in scene.objects if o.category == "desk")
        return _faces(desk, bed)

    room = rectangle_room(5.0, 5.0)
    # in this room the plain layout does not put the desk facing the bed; the relation does
    assert not desk_faces_bed(hsm.generate(text, room=room, seed=0))
    assert desk_faces_bed(hsm.generate(text, room=room, seed=0, planner=_FacingPlanner()))


def test_floor_layout_is_valid_and_door_stays_clear():
    from shapely.geometry import Polygon

    scene = hsm.generate("a living room with a sofa, a coffee table, two armchairs, a tv stand and a bookshelf",
                         seed=2)
    room = scene.room.polygon().buffer(1e-6)
    door = scene.room.door_clearance_boxes()
    floor = [o for o in scene.objects if o.level == "floor" and o.category not in ("rug",)]
    for i, a in enumerate(floor):
        pa = Polygon(a.footprint())
        assert room.contains(pa)
        assert all(pa.intersection(d).area < 1e-6 for d in door)
        for b in floor[i + 1:]:
            assert pa.intersection(Polygon(b.footprint())).area < 1e-6
    assert np.isfinite([o.transform.position for o in scene.objects]).all()

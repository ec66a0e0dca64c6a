"""The full hierarchical pipeline: invariants that must hold for any scene."""

from __future__ import annotations

import json

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

import hsm
from hsm.assets import AssetLibrary
from hsm.layout.optimizer import max_penetration
from hsm.pipeline import GenerateOptions
from hsm.planner import get_planner

TEXTS = [
    "A dining room with a round dining table surrounded by four chairs, a sideboard against the wall with "
    "a vase on it, a painting and a pendant light above the table.",
    "A home office with a desk holding a monitor and a keyboard in front of it, an office chair, a tall "
    "bookshelf filled with books and a plant in the corner.",
    "A kids room with a bunk bed, a toy chest with three toys on it, a rug and two posters on the wall.",
]


@pytest.fixture(scope="module")
def scenes():
    return [hsm.generate(t, seed=1) for t in TEXTS]


def _meshes(scene):
    lib = AssetLibrary()
    return {o.id: lib.mesh_for(o.asset, o.dimensions) for o in scene.objects}


@pytest.mark.parametrize("k", range(len(TEXTS)))
def test_every_requested_object_is_placed_or_reported(scenes, k):
    scene = scenes[k]
    plan = get_planner().decompose(TEXTS[k])
    for r in plan.objects:
        placed = sum(o.requirement_id == r.id for o in scene.objects)
        reported = sum(u.requested - u.placed for u in scene.report.unplaced if u.requirement_id == r.id)
        if "filled" in r.attributes:  # "a bookshelf filled with books": the amount is a minimum
            assert placed + reported >= r.amount, (r.name, placed, reported, r.amount)
        else:
            assert placed + reported == r.amount, (r.name, placed, reported, r.amount)
    assert all(u.reason and u.stage for u in scene.report.unplaced)


@pytest.mark.parametrize("k", range(len(TEXTS)))
def test_small_objects_rest_on_a_surface_of_their_host(scenes, k):
    scene = scenes[k]
    regions = {r.id: r for r in scene.regions}
    small = [o for o in scene.objects if o.level == "small"]
    assert small, "no small objects at all"
    motif_members: dict[str, list] = {}
    for o in small:
        motif_members.setdefault(o.motif_id, []).append(o)
    for o in small:
        host = scene.object(o.support.parent_id)
        reg = regions[o.support.region_id]
        assert reg.owner_id == host.id and reg.kind == "surface"
        inv = np.linalg.inv(host.transform.matrix())
        p = inv @ np.array([*o.transform.position, 1.0])
        assert Polygon(reg.polygon).buffer(0.02).contains(Point(p[0], p[2])), o.id
        # the lowest member of a motif stands on the surface; the others stand on it (stacks) or beside it
        lowest = min(m.bottom() for m in motif_members[o.motif_id])
        assert p[1] >= reg.height - 1e-3, o.id
        if o.bottom() == lowest:
            assert abs(p[1] - reg.height) < 2e-3, (o.id, p[1], reg.height)
        assert o.top() - host.transform.position[1] <= reg.height + reg.clearance + 1e-3, o.id


@pytest.mark.parametrize("k", range(len(TEXTS)))
def test_no_interpenetration_between_motifs(scenes, k):
    scene = scenes[k]
    depth, pair = max_penetration(scene, _meshes(scene))
    assert depth <= 0.01, (depth, pair)


@pytest.mark.parametrize("k", range(len(TEXTS)))
def test_everything_inside_the_room(scenes, k):
    scene = scenes[k]
    room = scene.room.polygon().buffer(0.005)
    for o in scene.objects:
        assert room.contains(Polygon(o.footprint())), o.id
        assert -1e-6 <= o.bottom() and o.top() <= scene.room.height + 1e-6, o.id


def test_full_pipeline_is_deterministic():
    a = hsm.generate(TEXTS[1], seed=4).to_json()
    b = hsm.generate(TEXTS[1], seed=4).to_json()
    assert a == b


def test_a_different_seed_can_differ_but_stays_valid():
    s = hsm.generate(TEXTS[0], seed=9)
    assert len(s.objects) > 5


def test_bookshelf_filled_with_books_has_books_on_several_shelves(scenes):
    scene = scenes[1]
    shelf = next(o for o in scene.objects if o.category == "bookshelf")
    books = [o for o in scene.objects if o.category == "book" and o.support.parent_id == shelf.id]
    levels = {o.support.region_id for o in books}
    assert len(levels) >= 4 and len(books) >= 40


def test_chairs_face_the_table():
    s = hsm.generate("a dining room with a dining table and four chairs", seed=0)
    table = next(o for o in s.objects if o.category == "dining_table")
    chairs = [o for o in s.objects if o.category == "chair"]
    assert len(chairs) == 4
    from hsm.conventions import front_vector

    for c in chairs:
        f = front_vector(c.transform.yaw_deg)
        to_table = np.array(table.transform.position) - np.array(c.transform.position)
        to_table[1] = 0
        assert f @ to_table / np.linalg.norm(to_table) > 0.99, c.id


def test_ablations_run_and_say_what_they_skip():
    text = "A bedroom with a bed, two nightstands, a painting on the wall and a ceiling lamp."
    no_wc = hsm.generate(text, options=GenerateOptions(wall_and_ceiling=False))
    assert not any(o.level in ("wall", "ceiling") for o in no_wc.objects)
    stages = {(u.name, u.stage) for u in no_wc.report.unplaced}
    assert ("painting", "options") in stages and ("ceiling_lamp", "options") in stages
    no_motifs = hsm.generate(text, options=GenerateOptions(use_motifs=False))
    assert all(m.type == "single" for m in no_motifs.motifs if not m.children)
    assert sum(o.category == "nightstand" for o in no_motifs.objects) == 2
    no_extra = hsm.generate(text, options=GenerateOptions(extra_objects=False))
    assert all(o.requirement_id is not None for o in no_extra.objects if o.level in ("floor", "wall", "ceiling"))
    for opts in (GenerateOptions(use_solver=False), GenerateOptions(use_optimizer=False)):
        s = hsm.generate(text, options=opts)
        assert sum(o.category == "bed" for o in s.objects) == 1
        assert json.loads(s.to_json())["options"]["use_solver"] == opts.use_solver


def test_log_records_every_planner_exchange(tmp_path):
    from typer.testing import CliRunner

    from hsm.cli import app

    r = CliRunner().invoke(app, ["generate", TEXTS[0], "-o", str(tmp_path / "o"), "-q"])
    assert r.exit_code == 0, r.output
    log = (tmp_path / "o" / "hsm.log").read_text()
    for step in ("decompose", "room_boundary", "group_motifs", "place_motifs", "small_hosts", "distribute_small"):
        assert f"rules.{step} (" in log, step
    assert "optimiser [floor]" in log


def test_furniture_on_a_thin_rug_rests_on_it_and_near_the_floor():
    s = hsm.generate("a living room with a large rug, a sofa on the rug and a coffee table on the rug", seed=0)
    rug = next(o for o in s.objects if o.category == "rug")
    assert rug.dimensions[1] <= 0.005  # SceneEval counts a contact within 1 cm after a 5 mm lift
    on_rug = [o for o in s.objects if o.level == "floor" and o.category != "rug"
              and Polygon(o.footprint()).intersection(Polygon(rug.footprint())).area > 1e-4]
    assert on_rug
    for o in on_rug:
        assert o.bottom() == pytest.approx(rug.top(), abs=1e-9), o.id
    depth, pair = max_penetration(s, _meshes(s))
    assert depth <= 0.003, pair


def test_small_objects_whose_furniture_was_not_placed_are_reported():
    from hsm.planner.rules import RulePlanner
    from hsm.planner.schema import ObjectRequirement, RequirementPlan
    from hsm.room import rectangle_room

    class HugeTable(RulePlanner):
        def decompose(self, text):
            return RequirementPlan(room_type="living room", objects=[
                ObjectRequirement(id=0, name="dining_table", kind="floor", dimensions=(9.0, 0.75, 9.0)),
                ObjectRequirement(id=1, name="vase", kind="small", amount=2, parent=0, dimensions=(0.14, 0.3, 0.14))])

    scene = hsm.generate("a huge table with two vases", room=rectangle_room(4.0, 4.0), planner=HugeTable())
    assert not any(o.category == "dining_table" for o in scene.objects)
    vases = sum(o.requirement_id == 1 for o in scene.objects)
    reported = sum(u.requested - u.placed for u in scene.report.unplaced if u.requirement_id == 1)
    assert vases + reported == 2

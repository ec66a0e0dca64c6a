"""Openings and walkways on the floor: window fronts closed to tall furniture, door swings kept clear, and a
0.8 m path from the door to every access need (rejected or reported, never silently cut)."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import Polygon, box

from hsm.layout import LayoutItem, SolverConfig, solve_layout
from hsm.layout.problems import door_swing_boxes, floor_problem, window_clearance_boxes
from hsm.layout.walkways import AccessNeed, WalkwayRaster, WalkwaySpec, local_to_world, unmet
from hsm.room import Opening, Room, rectangle_room


def _footprints(problem, result):
    items = {it.id: it for it in problem.items}
    return {k: p.footprint(items[k]) for k, p in result.placements.items()}


def _world_needs(problem, result):
    out = []
    for it in problem.items:
        p = result.placements.get(it.id)
        if p is None:
            continue
        for n in it.access:
            out.append(
                AccessNeed(
                    n.label, tuple(map(tuple, local_to_world(np.asarray(n.points), p.x, p.z, p.yaw_deg))), n.share
                )
            )
    return out


# --- the raster check itself --------------------------------------------------------------------


def _corridor(gap: float) -> tuple[Polygon, WalkwaySpec, list[AccessNeed]]:
    """A 6 × 3 m floor, the door box at its left end, a wall of furniture at x = 3 leaving ``gap`` at the top."""
    region = box(0, 0, 6, 3)
    wall = box(2.8, 0, 3.2, 3 - gap)
    spec = WalkwaySpec(starts=[box(0, 1, 1, 2)], solid=[wall])
    return region, spec, [AccessNeed("far end", ((5.5, 1.5),))]


@pytest.mark.parametrize("gap, reachable", [(0.7, False), (0.95, True), (3.0, True)])
def test_a_path_needs_the_full_width(gap, reachable):
    region, spec, needs = _corridor(gap)
    assert (unmet(region, spec, needs) == []) is reachable


def test_a_need_on_the_near_side_is_reached_and_a_point_inside_furniture_is_not():
    region, spec, _ = _corridor(0.0)
    assert unmet(region, spec, [AccessNeed("near", ((2.0, 1.5),))]) == []
    assert unmet(region, spec, [AccessNeed("inside", ((3.0, 1.5),))]) == ["inside"]
    r = WalkwayRaster(region, spec)
    assert r.start.any() and not r.floor[r.fill(box(2.8, 0, 3.2, 3))].any()


def test_a_one_sided_need_asks_for_a_share_of_its_points():
    """A front that the walker reaches at one corner only: enough for a chair (any point), not for a stove."""
    region, spec, _ = _corridor(0.0)
    pts = ((2.0, 1.5), (3.0, 0.5), (3.0, 1.0), (3.0, 1.5))  # one on open floor, three inside the furniture
    assert unmet(region, spec, [AccessNeed("any", pts)]) == []
    assert unmet(region, spec, [AccessNeed("half", pts, 0.5)]) == ["half"]
    assert unmet(region, spec, [AccessNeed("quarter", pts, 0.25)]) == []
    assert AccessNeed("x", pts, 0.5).least() == 2 and AccessNeed("x", pts).least() == 1


def test_access_needs_of_a_one_sided_member_ask_for_half_its_front():
    from hsm.motifs.build import build_call
    from hsm.pipeline.access import ONE_SIDE_SHARE, access_needs

    arr, _ = build_call('row(obj="stove", count=1)')
    (need,) = access_needs(arr, "m")
    assert need.share == ONE_SIDE_SHARE and need.label == "m: stove (front)"
    for seat in ("chair", "armchair"):  # sat down on from beside it
        arr, _ = build_call(f'row(obj="{seat}", count=1)')
        assert [n.share for n in access_needs(arr)] == [0.0]


# --- window fronts and door swings -------------------------------------------------------------------


def test_tall_items_never_stand_in_front_of_a_window_low_ones_may():
    room = rectangle_room(4.0, 3.0, windows=1)  # window on wall 2 (x = 4), centred at z = 1.5
    zone = window_clearance_boxes(room)[0]
    tall = LayoutItem(
        id="shelf",
        width=1.0,
        depth=0.4,
        against_wall=True,
        wall_id=2,
        initial=(3.79, 1.5),
        tall_parts=((0.0, 0.0, 0.0, 0.5, 0.2),),
    )
    low = LayoutItem(id="chest", width=1.0, depth=0.4, against_wall=True, wall_id=2, initial=(3.79, 1.5))
    for item, blocked in ((tall, False), (low, True)):
        problem = floor_problem(room, [item])
        r = solve_layout(problem)
        fp = _footprints(problem, r)[item.id]
        assert (fp.intersection(zone).area > 1e-3) is blocked, item.id


def test_a_tall_member_keeps_the_window_free_while_its_low_partner_may_stand_there():
    room = rectangle_room(4.0, 3.0, windows=1)
    zone = window_clearance_boxes(room)[0]
    # a 1.6 m bench-and-lamp motif: the lamp (tall) sits at the motif's right end
    item = LayoutItem(
        id="m",
        width=1.6,
        depth=0.5,
        against_wall=True,
        wall_id=2,
        initial=(3.74, 1.5),
        tall_parts=((0.6, 0.0, 0.0, 0.2, 0.2),),
    )
    problem = floor_problem(room, [item])
    p = solve_layout(problem).placements["m"]
    lamp = Polygon(local_to_world(np.array([[0.4, -0.2], [0.8, -0.2], [0.8, 0.2], [0.4, 0.2]]), p.x, p.z, p.yaw_deg))
    assert lamp.intersection(zone).area < 1e-6
    assert p.footprint(item).intersection(zone).area > 1e-3  # the bench itself stands under the window


def test_a_wide_door_keeps_its_whole_swing_clear():
    room = Room(
        vertices=[(0, 0), (0, 4), (4, 4), (4, 0)],
        height=2.7,
        doors=[Opening(id="d", kind="door", wall=0, position=2.0, width=1.4, height=2.1)],
    )
    swing = door_swing_boxes(room)[0]
    assert swing.area == pytest.approx(1.4 * 1.4)
    items = [LayoutItem(id=f"b{k}", width=0.9, depth=0.9, initial=(0.7, 2.0)) for k in range(4)]
    problem = floor_problem(room, items)
    for fp in _footprints(problem, solve_layout(problem)).values():
        assert fp.intersection(swing).area < 1e-6


# --- the walkway in the solver -------------------------------------------------------------------------


def _sealing_problem(walkway: bool, required: bool = True):
    """A 5 × 3 m room, door on the left wall; a desk against the right wall must stay reachable; a 2.9 m
    long divider would like to stand across the room at x = 3.5 and seal the desk off."""
    room = rectangle_room(5.0, 3.0, windows=0)
    desk = LayoutItem(
        id="desk",
        width=1.2,
        depth=0.6,
        against_wall=True,
        wall_id=2,
        initial=(4.69, 1.5),
        access=(AccessNeed("desk (front)", ((0.0, 0.4), (0.4, 0.4), (-0.4, 0.4))),),
    )
    divider = LayoutItem(id="divider", width=0.6, depth=2.9, initial=(3.5, 1.5), initial_yaw=0.0, required=required)
    return floor_problem(room, [desk, divider], walkway=walkway)


def test_the_solver_rejects_a_layout_that_seals_a_desk_off():
    spec = WalkwaySpec(starts=door_swing_boxes(rectangle_room(5.0, 3.0, windows=0)))
    plain = _sealing_problem(walkway=False)
    r0 = solve_layout(plain)
    # without the check the divider takes its preferred spot across the room
    assert unmet(plain.region, spec, _world_needs(plain, r0), list(_footprints(plain, r0).values())) == ["desk (front)"]
    problem = _sealing_problem(walkway=True)
    r = solve_layout(problem)
    assert set(r.placements) == {"desk", "divider"} and r.walkways_cut == {}
    # checked again from scratch on the final footprints
    assert unmet(problem.region, spec, _world_needs(problem, r), list(_footprints(problem, r).values())) == []


def test_a_walkway_that_cannot_be_kept_is_reported_and_the_requested_objects_still_placed():
    room = rectangle_room(3.0, 2.0, windows=0)
    # the desk's front faces a divider that fills the rest of the room
    desk = LayoutItem(
        id="desk",
        width=1.2,
        depth=0.6,
        against_wall=True,
        wall_id=2,
        access=(AccessNeed("desk (front)", ((0.0, 0.4),)),),
    )
    block = LayoutItem(id="block", width=1.3, depth=1.9)
    problem = floor_problem(room, [desk, block], walkway=True)
    r = solve_layout(problem, SolverConfig(max_nodes=200))
    assert set(r.placements) == {"desk", "block"}
    assert r.walkways_cut == {"desk": ["desk (front)"]}


def test_an_extra_that_would_cut_a_walkway_is_left_out_with_the_reason():
    room = rectangle_room(5.0, 3.0, windows=0)
    fixed_desk = box(4.39, 0.9, 4.99, 2.1)
    need = AccessNeed("desk (front)", ((4.29, 1.5), (4.29, 1.1), (4.29, 1.9)))
    # a 2.95 m square extra fits beside the door only across the whole room: it would seal the desk off
    extra = LayoutItem(id="screen", width=2.95, depth=2.95, required=False)
    problem = floor_problem(room, [extra], obstacles=[fixed_desk], walkway=True, fixed_needs=[need])
    r = solve_layout(problem)
    assert "screen" not in r.placements and "walkway" in r.unplaced["screen"]
    assert r.walkways_cut == {}

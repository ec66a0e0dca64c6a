"""The usability rule of support regions (hsm.regions.rule), one false-region kind per test.

Every mesh is built from boxes with known sizes, so each test states the exact region (or the
exact reason) the rule gives.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely
import trimesh

from hsm.regions import REASONS, RegionConfig, extract_regions_report
from hsm.regions.rule import apply_rule, low_step_flags, opening, usable_parts

C = RegionConfig()


def box(size, center) -> trimesh.Trimesh:
    m = trimesh.creation.box(extents=size)
    m.apply_translation(center)
    return m


def legs(w, d, h, t=0.04):
    return [box((t, h, t), (sx * (w / 2 - t / 2), h / 2, sz * (d / 2 - t / 2))) for sx in (-1, 1) for sz in (-1, 1)]


def table(w=1.2, d=0.7, h=0.75, top_t=0.04, extra=()):
    return trimesh.util.concatenate([box((w, top_t, d), (0, h - top_t / 2, 0)), *legs(w, d, h - top_t), *extra])


def near(res, y, reason, tol=0.011):
    return [d for d in res.dropped if d.reason == reason and abs(d.height - y) <= tol]


def at(res, y, tol=0.005):
    return [r for r in res.regions if abs(r.height - y) <= tol]


# --- the polygon rule ----------------------------------------------------------------------


def test_opening_keeps_rectangles_exact_and_cuts_strips():
    sq = shapely.box(0, 0, 0.4, 0.3)
    assert opening(sq, 0.15) == [sq]
    assert opening(shapely.box(0, 0, 0.14, 2.0), 0.15) == []
    ell = shapely.union_all([shapely.box(0, 0, 0.4, 0.3), shapely.box(0.4, 0, 1.0, 0.1)])  # a 10 cm tongue
    (kept,) = opening(ell, 0.15)
    assert kept.area == pytest.approx(0.12, rel=1e-9)


def test_usable_parts_reasons_and_face_cover():
    assert usable_parts(shapely.box(0, 0, 0.05, 0.05), C) == ([], "fragment")  # 25 cm²
    assert usable_parts(shapely.box(0, 0, 0.08, 1.0), C) == ([], "narrow")
    rails = shapely.union_all([shapely.box(0, 0.055 * k, 1.0, 0.055 * k + 0.04) for k in range(6)])
    merged = shapely.box(0, 0, 1.0, 0.315)  # what a 2 cm closing makes of six 4 cm rails 1.5 cm apart
    parts, why = usable_parts(merged, C, faces=rails)  # 76 % faces: never a solid polygon
    assert (parts, why) == ([], "narrow")
    planks = shapely.union_all([shapely.box(0.16 * k, 0, 0.16 * k + 0.15, 1.0) for k in range(6)])
    parts, why = usable_parts(shapely.box(0, 0, 0.95, 1.0), C, faces=planks)  # 95 % faces: one table top
    assert why is None and [p.area for p in parts] == [pytest.approx(0.95)]


def test_low_step_flags():
    # a 70 cm object: a top surface at 7 cm is a step; a covered level spanning half its footprint is a shelf
    flags = low_step_flags([0.07, 0.07, 0.5], [0.3, 0.3, 0.6], [True, False, True], 0.0, 0.7, 1.0, C)
    assert flags == [True, False, False]
    assert low_step_flags([0.07], [0.05], [False], 0.0, 0.7, 1.0, C) == [True]  # a bar, not a shelf
    assert low_step_flags([0.02], [0.5], [True], 0.0, 0.03, 1.0, C) == [False]  # a rug or a tray: nothing rises


def test_reason_codes_are_the_issue_s():
    assert set(REASONS) == {"narrow", "low_step", "fragment", "seen_through_gap", "covered", "object_on_surface"}


# --- each false-region kind on a mesh -------------------------------------------------------


def test_stretcher_rails_and_a_frame_of_rails_are_narrow():
    w, d = 1.2, 0.7
    rails = [box((w - 0.08, 0.03, 0.08), (0, 0.2, sz * (d / 2 - 0.04))) for sz in (-1, 1)]
    rails += [box((0.08, 0.03, d - 0.16), (sx * (w / 2 - 0.04), 0.2, 0)) for sx in (-1, 1)]
    slats = [box((0.04, 0.02, 0.3), (-0.2 + 0.055 * k, 0.3, 0)) for k in range(8)]  # 4 cm rungs 1.5 cm apart
    res = extract_regions_report(table(w, d, extra=rails + slats))
    assert [round(r.height, 3) for r in res.regions] == [0.75]
    frame = near(res, 0.215, "narrow")  # the rails themselves, never a solid polygon over the air between them
    assert sum(d.area for d in frame) == pytest.approx(2 * 1.12 * 0.08 + 2 * 0.08 * 0.54, rel=0.01)
    assert not at(res, 0.215) and not at(res, 0.31)
    rungs = near(res, 0.31, "narrow")
    assert len(rungs) == 8 and all(d.area == pytest.approx(0.04 * 0.3) for d in rungs)


def test_raised_caps_and_a_backrest_top_are_narrow():
    body = box((0.6, 1.0, 0.4), (0, 0.5, 0))
    posts = [box((0.12, 1.05, 0.4), (sx * 0.36, 0.525, 0)) for sx in (-1, 1)]  # 12 cm caps 5 cm above the top
    back = box((0.6, 0.5, 0.08), (0, 1.25, -0.16))  # a backrest on the top: 8 cm cap
    res = extract_regions_report(trimesh.util.concatenate([body, *posts, back]))
    (top,) = res.regions
    assert top.height == pytest.approx(1.0) and top.area == pytest.approx(0.6 * 0.32)
    assert len(near(res, 1.05, "narrow")) == 2 and len(near(res, 1.5, "narrow")) == 1


def test_plank_top_is_one_region_and_the_frame_below_is_seen_through_gaps():
    planks = [box((0.15, 0.03, 1.0), (-0.4 + 0.16 * k + 0.075, 0.735, 0)) for k in range(6)]  # 1 cm gaps
    frame = box((0.95, 0.02, 0.98), (-0.4 + 0.475, 0.73, 0))  # its top (0.74 - 0.01 = 0.73 + 0.01) under the planks
    res = extract_regions_report(trimesh.util.concatenate([*planks, frame, *legs(0.95, 0.98, 0.72)]))
    (top,) = at(res, 0.75)
    assert top.area == pytest.approx(0.95 * 1.0, rel=1e-3)  # planks and gaps: one table top
    assert near(res, 0.74, "seen_through_gap")
    assert not at(res, 0.74)


def test_low_steps_and_a_real_bottom_shelf():
    trestle = table(extra=[box((0.2, 0.03, 0.6), (0, 0.07, 0))])  # a 20 cm bar at 8.5 cm
    res = extract_regions_report(trestle)
    assert [round(r.height, 3) for r in res.regions] == [0.75] and near(res, 0.085, "low_step")
    # a TV stand: sides, back, a bottom shelf 5 cm up, a top
    w, d, h = 1.2, 0.45, 0.5
    stand = [box((0.02, h, d), (sx * (w / 2 - 0.01), h / 2, 0)) for sx in (-1, 1)]
    stand += [
        box((w, h, 0.02), (0, h / 2, -d / 2 + 0.01)),
        box((w, 0.02, d), (0, h - 0.01, 0)),
        box((w - 0.04, 0.02, d - 0.02), (0, 0.04, 0.01)),
    ]
    res = extract_regions_report(trimesh.util.concatenate(stand))
    assert [round(r.height, 3) for r in res.regions] == [0.05, 0.5]


def test_knobs_are_fragments():
    knobs = [box((0.05, 0.03, 0.05), (x, 0.9, 0.25)) for x in (-0.2, 0.2)]  # 25 cm² tops on a cabinet's front
    res = extract_regions_report(trimesh.util.concatenate([box((0.8, 0.8, 0.5), (0, 0.4, 0)), *knobs]))
    assert [round(r.height, 3) for r in res.regions] == [0.8]
    assert len(near(res, 0.915, "fragment")) == 2


def test_books_on_a_shelf_are_objects_and_are_cut_out():
    shelf = trimesh.util.concatenate(
        [
            box((0.8, 0.02, 0.35), (0, 0.41, 0)),
            box((0.8, 0.02, 0.35), (0, 0.81, 0)),
            box((0.02, 0.82, 0.35), (-0.41, 0.41, 0)),
            box((0.02, 0.82, 0.35), (0.41, 0.41, 0)),
            box((0.84, 0.02, 0.35), (0, 0.01, 0)),
        ]
    )
    flat = box((0.2, 0.04, 0.25), (-0.25, 0.44, 0.0))  # a book lying flat, and one on it
    on_it = box((0.18, 0.03, 0.22), (-0.25, 0.475, 0.0))
    upright = [box((0.03, 0.22, 0.16), (0.2 + 0.035 * k, 0.53, -0.08)) for k in range(4)]
    res = extract_regions_report(trimesh.util.concatenate([shelf, flat, on_it, *upright]))
    assert len(near(res, 0.46, "object_on_surface")) == 1 and len(near(res, 0.49, "object_on_surface")) == 1
    assert len(near(res, 0.64, "object_on_surface")) == 4
    (mid,) = at(res, 0.42)
    assert not mid.shape().intersects(shapely.Point(-0.25, 0.0))  # the pile's footprint is cut out
    assert mid.shape().contains(shapely.Point(0.0, 0.1))


def test_a_post_through_a_plate_is_cut_out():
    plate = box((0.3, 0.02, 0.3), (0, 0.3, 0))
    post = box((0.05, 0.7, 0.05), (0, 0.35, 0))  # rises through the plate's middle: vertical faces only there
    seat = box((0.4, 0.04, 0.4), (0, 0.72, 0))
    res = extract_regions_report(trimesh.util.concatenate([plate, post, seat, *legs(0.3, 0.3, 0.29, t=0.02)]))
    assert [round(r.height, 3) for r in res.regions] == [0.74]  # the plate is a ring 12.5 cm wide
    assert near(res, 0.31, "narrow") or near(res, 0.31, "covered")


def test_apply_rule_on_exact_regions():
    class R:
        def __init__(self, h, poly, top=True, clr=0.5):
            self.height, self.polygon, self.is_top, self.clearance, self.holes = h, poly, top, clr, []

    sq = [(-0.3, -0.2), (0.3, -0.2), (0.3, 0.2), (-0.3, 0.2)]
    strip = [(-0.3, -0.04), (0.3, -0.04), (0.3, 0.04), (-0.3, 0.04)]
    kept, rejected = apply_rule(
        [R(0.75, sq), R(0.3, strip), R(0.05, sq)], np.array([[-0.3, 0, -0.2], [0.3, 0.75, 0.2]]), C
    )
    assert [r.height for r in kept] == [0.75]
    assert sorted(why for _, why in rejected) == ["low_step", "narrow"]

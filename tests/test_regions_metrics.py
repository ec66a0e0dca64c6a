"""The paper's support-region metric: volume IoU, Hungarian matching, F1."""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest

from hsm.regions.metrics import aggregate, iou_matrix, score_object, top_only


@dataclass
class R:
    height: float
    polygon: list
    clearance: float
    is_top: bool = False
    holes: list = field(default_factory=list)


def rect(x0, z0, x1, z1):
    return [(x0, z0), (x1, z0), (x1, z1), (x0, z1)]


def test_identical_regions_score_one():
    a = R(0.5, rect(0, 0, 1, 1), 0.3)
    assert iou_matrix([a], [a])[0, 0] == pytest.approx(1.0)


def test_partial_overlap_is_area_times_vertical_overlap():
    a = R(0.50, rect(0, 0, 1, 1), 0.30)  # volume 0.30, span [0.50, 0.80]
    b = R(0.55, rect(0.5, 0, 1.5, 1), 0.30)  # volume 0.30, span [0.55, 0.85]
    inter = 0.5 * 0.25
    assert iou_matrix([a], [b])[0, 0] == pytest.approx(inter / (0.3 + 0.3 - inter))


def test_height_gap_over_10_cm_gives_zero():
    a = R(0.50, rect(0, 0, 1, 1), 1.0)
    b = R(0.61, rect(0, 0, 1, 1), 1.0)
    assert iou_matrix([a], [b])[0, 0] == 0.0
    c = R(0.59, rect(0, 0, 1, 1), 1.0)
    assert iou_matrix([a], [c])[0, 0] == pytest.approx(0.91 / 1.09)


def test_top_surfaces_use_one_metre():
    a = R(0.75, rect(0, 0, 1, 1), 0.5, is_top=True)
    b = R(0.75, rect(0, 0, 1, 1), 0.25, is_top=False)
    assert iou_matrix([a], [b])[0, 0] == pytest.approx(0.25 / 1.0)


def test_holes_reduce_area():
    a = R(0.5, rect(0, 0, 1, 1), 0.5, holes=[rect(0.25, 0.25, 0.75, 0.75)])
    b = R(0.5, rect(0, 0, 1, 1), 0.5)
    assert iou_matrix([a], [b])[0, 0] == pytest.approx(0.75)


def test_hungarian_matching_and_f1():
    gt = [R(0.1, rect(0, 0, 1, 1), 0.3), R(0.5, rect(0, 0, 1, 1), 0.3)]
    pred = [R(0.5, rect(0, 0, 1, 1), 0.3), R(0.1, rect(0, 0, 1, 0.4), 0.3), R(1.0, rect(0, 0, 1, 1), 0.5, True)]
    s = score_object(pred, gt)
    assert (s.hits, s.n_pred, s.n_true) == (1, 3, 2)
    assert s.iou == pytest.approx((1.0 + 0.4) / 3)
    agg = aggregate([s, score_object([], [])])
    assert agg.precision == pytest.approx(1 / 3) and agg.recall == pytest.approx(1 / 2)
    assert agg.f1 == pytest.approx(2 * (1 / 3) * 0.5 / (1 / 3 + 0.5))
    assert agg.mean_iou == pytest.approx(((1.4 / 3) + 1.0) / 2)
    assert top_only(pred) == [pred[2]]

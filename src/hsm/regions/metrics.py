"""Support-region accuracy with the paper's metric (Sec. 5, "Support Region Extraction").

Regions are projected to the horizontal plane. The volume of a region is its
area times its clearance (top surfaces are evaluated with ``top_eval_clearance``
= 1.0 m); the intersection volume of two regions is their intersection area
times the overlap of ``[height, height + clearance]``. The IoU is 0 when the
heights differ by more than ``t_d`` = 10 cm. Predicted and true regions are
matched with the Hungarian algorithm; a match counts as a hit at IoU >= 0.5.

Aggregates (our precise reading of the paper's wording):

* ``iou``: per object, the sum of matched IoUs over ``max(#true, #predicted)``
  (so both misses and spurious regions count as 0); averaged over objects.
  An object with neither true nor predicted regions scores 1.
* ``f1``: from the hit, predicted and true counts summed over all objects.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import shapely
from scipy.optimize import linear_sum_assignment

T_D = 0.10
TOP_EVAL_CLEARANCE = 1.0
HIT_IOU = 0.5


class RegionLike(Protocol):
    height: float
    polygon: Sequence[tuple[float, float]]
    clearance: float
    is_top: bool


def _shape(r: RegionLike) -> shapely.Polygon:
    holes = getattr(r, "holes", None) or []
    p = shapely.Polygon(r.polygon, holes)
    return p if p.is_valid else shapely.make_valid(p)


def _span(r: RegionLike, top_clearance: float) -> tuple[float, float]:
    c = top_clearance if r.is_top else r.clearance
    return float(r.height), float(r.height) + float(c)


def iou_matrix(
    pred: Sequence[RegionLike], true: Sequence[RegionLike], t_d: float = T_D, top_clearance: float = TOP_EVAL_CLEARANCE
) -> np.ndarray:
    """Volume IoU ``(len(pred), len(true))`` of every predicted / true pair."""
    ps, ts = [_shape(r) for r in pred], [_shape(r) for r in true]
    pv, tv = [_span(r, top_clearance) for r in pred], [_span(r, top_clearance) for r in true]
    out = np.zeros((len(pred), len(true)))
    for i, (a, (a0, a1)) in enumerate(zip(ps, pv, strict=True)):
        for j, (b, (b0, b1)) in enumerate(zip(ts, tv, strict=True)):
            if abs(a0 - b0) > t_d:
                continue
            dz = min(a1, b1) - max(a0, b0)
            if dz <= 0:
                continue
            inter = a.intersection(b).area * dz
            union = a.area * (a1 - a0) + b.area * (b1 - b0) - inter
            out[i, j] = inter / union if union > 0 else 0.0
    return out


@dataclass(frozen=True)
class ObjectScore:
    """Matching result of one object: summed matched IoU, hits and counts."""

    iou_sum: float
    hits: int
    n_pred: int
    n_true: int

    @property
    def iou(self) -> float:
        n = max(self.n_pred, self.n_true)
        return 1.0 if n == 0 else self.iou_sum / n


def score_object(
    pred: Sequence[RegionLike], true: Sequence[RegionLike], t_d: float = T_D, top_clearance: float = TOP_EVAL_CLEARANCE
) -> ObjectScore:
    """Hungarian matching of ``pred`` to ``true`` on volume IoU."""
    if not pred or not true:
        return ObjectScore(0.0, 0, len(pred), len(true))
    m = iou_matrix(pred, true, t_d, top_clearance)
    r, c = linear_sum_assignment(-m)
    v = m[r, c]
    return ObjectScore(float(v.sum()), int((v >= HIT_IOU).sum()), len(pred), len(true))


@dataclass(frozen=True)
class SetScore:
    mean_iou: float
    precision: float
    recall: float
    f1: float
    n_objects: int
    n_pred: int
    n_true: int


def aggregate(scores: Sequence[ObjectScore]) -> SetScore:
    """Mean per-object IoU and micro-averaged precision / recall / F1."""
    hits = sum(s.hits for s in scores)
    npred = sum(s.n_pred for s in scores)
    ntrue = sum(s.n_true for s in scores)
    p = hits / npred if npred else (1.0 if ntrue == 0 else 0.0)
    r = hits / ntrue if ntrue else (1.0 if npred == 0 else 0.0)
    f1 = 2 * p * r / (p + r) if p + r > 0 else 0.0
    miou = float(np.mean([s.iou for s in scores])) if scores else 0.0
    return SetScore(miou, p, r, f1, len(scores), npred, ntrue)


def top_only(regions: Sequence[RegionLike]) -> list[RegionLike]:
    """The paper's baseline (Holodeck-like ray casting): only the top surfaces."""
    return [r for r in regions if r.is_top]

"""Each relation's geometric definition, as a score in ``[0, 1]`` that holds above 0.5.

``score(rel, subject, reference)`` is SceneEval's score of the relation (``spatial/``
of 3dlg-hcvc/SceneEval, thresholds in :mod:`.thresholds`), computed exactly on oriented
boxes instead of on random samples. The same function scores the layout solver's candidate
poses (footprints, vectorised: either side may hold many poses), decides the evaluator's
verdicts (boxes with heights) and is what motif programs are tested against, so the three
cannot disagree. The definitions, in the reference's frame (:mod:`.sides`):

=================  ==========================================================================
``left_of``        share of the subject beyond the reference's left face (local −X, seen
``right_of``       facing its front), within 1.25× its half depth and half height (SceneEval
``in_front_of``    ``side_of``; right +X, front +Z, back −Z likewise)
``behind``
``above``/``under``  share above its top / below its bottom, within 1.25× its half width and depth
``side_of``        the largest of left_of, right_of, in_front_of and behind (any side in the floor plane)
``on_each_side``   one subject: left_of or right_of (a group: one on each of two opposite sides)
``on_top``         share above its top within its footprint (SceneEval ``on_top``), or, for a
                   subject resting on an inner shelf (bottom 2 cm above the reference's), the
                   share inside its box
``inside_of``      share inside its box
``next_to``        SceneEval's distance score on the box distance (:func:`.geometry.surface_distance`):
``near``           1 inside the range, a Gaussian (σ 0.25) of the distance to it outside;
``across_from``    ranges [0, 0.5], [0.5, 1.5], [1.5, 4], [4, ∞) m
``far``
``face_to``        ``1 − deviation / 30°`` (:func:`.geometry.face_deviation`)
``middle_of``      Gaussian (σ 0.25) of the centres' distance in the floor plane
``face_same_as``   yaws within 1° (layout only)
``center_aligned`` centres within 5 cm along one of the reference's axes (layout only)
``surround``       one subject: the mean of next_to and face_to (layout); a group: :func:`surround_score`
``between``        ternary: :func:`between_score`
=================  ==========================================================================

Distance relations take an optional ``distance_range`` ``(lo, hi, sigma)`` (another benchmark's
thresholds, e.g. Holodeck's "near" below 1.5 m with a sharp edge): the same definition with other
numbers.
"""

from __future__ import annotations

import math

import numpy as np

from . import thresholds as T
from .geometry import (
    Array,
    Boxes,
    centre_distance_xz,
    face_deviation,
    inside_share,
    side_share,
    surface_distance,
    to_local,
)
from .names import Rel, info
from .sides import HORIZONTAL, Side

DISTANCE_RANGES: dict[Rel, tuple[float, float]] = {
    Rel.NEXT_TO: T.NEXT_TO,
    Rel.NEAR: T.NEAR,
    Rel.ACROSS_FROM: T.ACROSS_FROM,
    Rel.FAR: T.FAR,
}
SHELF_STEP = 0.02
"""A subject whose bottom is at least this far (m) above the reference's bottom rests on an inner shelf."""
ALIGN_TOL = 0.05
FACE_SAME_TOL_DEG = 1.0

LAYOUT_ONLY = frozenset({Rel.FACE_SAME_AS, Rel.CENTER_ALIGNED})
"""Relations the solver scores but SceneEval does not define."""


def range_scores(d: Array, lo: float, hi: float, sigma: float) -> Array:
    """Vectorised :func:`.thresholds.range_score`."""
    d = np.asarray(d, dtype=float)
    gap = np.minimum(np.abs(d - lo), np.abs(d - hi)) if math.isfinite(hi) else np.abs(d - lo)
    return np.where((d > lo) & (d < hi), 1.0, np.exp(-(gap**2) / (2.0 * sigma**2)))


def face_score(subj: Boxes, ref: Boxes, samples: int = 4) -> Array:
    return np.clip(1.0 - face_deviation(subj, ref, samples) / T.FACE_MAX_DEVIATION_DEG, 0.0, 1.0)


def score(
    rel: Rel | str,
    subj: Boxes,
    ref: Boxes,
    distance_range: tuple[float, float, float] | None = None,
    face_samples: int = 4,
    exact: bool = True,
) -> Array:
    """Score in ``[0, 1]`` of ``subject <rel> reference`` for broadcast boxes (holds above 0.5).

    Footprints (boxes without heights) drop the height bands; ``above``, ``under``, ``on_top``
    and ``inside_of`` need heights. ``exact=False`` (the layout solver) measures a box turned by other
    than a multiple of 90° relative to the reference by its bounding rectangle in the reference's frame.
    """
    rel = Rel(rel)
    side = info(rel).side
    if side is not None:
        return side_share(subj, ref, side, T.SIDE_MARGIN, exact=exact)
    if rel in DISTANCE_RANGES:
        lo, hi, sigma = distance_range or (*DISTANCE_RANGES[rel], T.DISTANCE_SIGMA)
        return range_scores(surface_distance(subj, ref, exact), lo, hi, sigma)
    if rel == Rel.SIDE_OF:
        return np.max([side_share(subj, ref, s, T.SIDE_MARGIN, exact=exact) for s in HORIZONTAL], axis=0)
    if rel == Rel.ON_EACH_SIDE:
        return np.maximum(
            side_share(subj, ref, Side.LEFT, T.SIDE_MARGIN, exact=exact),
            side_share(subj, ref, Side.RIGHT, T.SIDE_MARGIN, exact=exact),
        )
    if rel == Rel.ON_TOP:
        top = side_share(subj, ref, Side.TOP, T.ON_TOP_MARGIN)
        shelf = np.where(subj.bottom >= ref.bottom + SHELF_STEP, inside_share(subj, ref), 0.0)
        return np.maximum(top, shelf)
    if rel == Rel.INSIDE_OF:
        return inside_share(subj, ref)
    if rel == Rel.FACE_TO:
        return face_score(subj, ref, face_samples)
    if rel == Rel.MIDDLE_OF:
        d = centre_distance_xz(subj, ref)
        return np.exp(-(d**2) / (2.0 * T.MIDDLE_SIGMA**2))
    if rel == Rel.FACE_SAME_AS:
        d = np.mod(subj.yaw - ref.yaw + 180.0, 360.0) - 180.0
        return (np.abs(d) < FACE_SAME_TOL_DEG).astype(float)
    if rel == Rel.CENTER_ALIGNED:
        u, v = to_local(ref, subj.cx, subj.cz)
        return ((np.abs(u) < ALIGN_TOL) | (np.abs(v) < ALIGN_TOL)).astype(float)
    if rel == Rel.SURROUND:
        return 0.5 * score(Rel.NEXT_TO, subj, ref, exact=exact) + 0.5 * face_score(subj, ref, face_samples)
    raise ValueError(f"{rel} is not a relation between two objects")


def holds(rel: Rel | str, subj: Boxes, ref: Boxes, **kw) -> Array:
    """``score > 0.5`` (SceneEval's ``relationship_satisfaction_threshold``)."""
    return score(rel, subj, ref, **kw) > T.HOLDS_ABOVE


def between_score(subj: Boxes, b: Boxes, c: Boxes) -> Array:
    """``subject`` between ``b`` and ``c``: a Gaussian of the distance from the subject's centre to the
    midpoint of theirs, σ = |BC| / 4 (so it holds within 0.294·|BC|). hsm's own: SceneEval has no between."""
    mx, mz = (b.cx + c.cx) / 2.0, (b.cz + c.cz) / 2.0
    span = np.hypot(b.cx - c.cx, b.cz - c.cz)
    d = np.hypot(subj.cx - mx, subj.cz - mz)
    sigma = np.maximum(span, 1e-9) / 4.0
    return np.where(span > 1e-9, np.exp(-(d**2) / (2.0 * sigma**2)), 0.0)


def surround_score(subjects: list[tuple[float, float, float]], centre: tuple[float, float, float]) -> float:
    """SceneEval's surround score of objects (box centres, world ``(x, y, z)``) around a reference centre.

    Fewer than three: 0. Else each object adds ``1/n · (0.5 (1 − r_d)² + 0.5 (1 − r_a)²)``, with
    ``r_d`` its distance's deviation from the median distance and ``r_a`` the deviation of the angle to
    its nearest counter-clockwise neighbour (seen from above; clockwise if it has none) from
    ``360°/n``, both as ratios clipped to 1.
    """
    n = len(subjects)
    if n < T.SURROUND_MIN:
        return 0.0
    d = np.asarray(subjects, dtype=float) - np.asarray(centre, dtype=float)
    dist = np.linalg.norm(d, axis=1)
    if np.any(dist < 1e-12):
        return 0.0
    u = d / dist[:, None]
    up = np.array([0.0, 1.0, 0.0])
    ideal_d, ideal_a = float(np.median(dist)), 2.0 * math.pi / n
    total = 0.0
    for i in range(n):
        angles = []
        for j in range(n):
            if i != j:
                a = math.acos(float(np.clip(u[i] @ u[j], -1.0, 1.0)))
                angles.append(-a if float(up @ np.cross(u[i], u[j])) < 0 else a)  # counter-clockwise: positive
        pos = [a for a in angles if a > 0]
        neg = [a for a in angles if a < 0]
        ang = min(pos) if pos else (max(neg) if neg else 0.0)
        rd = min(abs(dist[i] - ideal_d) / ideal_d, 1.0)
        ra = min(abs(ang - ideal_a) / ideal_a, 1.0)
        total += (T.SURROUND_DISTANCE_WEIGHT * (1 - rd) ** 2 + T.SURROUND_ANGLE_WEIGHT * (1 - ra) ** 2) / n
    return float(total)

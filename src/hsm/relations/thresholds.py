"""SceneEval's thresholds (``spatial/config.py`` and ``metrics/*.py`` of 3dlg-hcvc/SceneEval), in metres.

SceneEval scores a predicate in ``[0, 1]`` and counts it when the score is **above 0.5**
(:data:`HOLDS_ABOVE`). Distance predicates score 1 inside their range and fall off outside it
as a Gaussian of the distance to the range, so the *verdict* range is the nominal one widened
by :func:`gaussian_reach` on each side (next_to: nominal [0, 0.5], verdict d < 0.794).
"""

from __future__ import annotations

import math

HOLDS_ABOVE = 0.5
"""A predicate holds when its score is above this (``relationship_satisfaction_threshold``)."""

SIDE_MARGIN = 0.25
"""side_of: how far (times the half size) the side's face area extends sideways (``within_area_margin``)."""
ON_TOP_MARGIN = 1e-9
"""on_top: the subject must lie within the reference's footprint."""
EPSILON = 1e-6
"""SceneEval's bounding-box epsilon (a point on a face is on both sides of it)."""

FACE_MAX_DEVIATION_DEG = 30.0
"""face_to: score ``1 - deviation / 30°``, so it holds below 15°."""

MIDDLE_SIGMA = 0.25
"""middle_of: Gaussian of the centre distance in the floor plane."""

DISTANCE_SIGMA = 0.25
"""Object–object distance predicates: fall-off outside the range."""
NEXT_TO = (0.0, 0.5)
NEAR = (0.5, 1.5)
ACROSS_FROM = (1.5, 4.0)
FAR = (4.0, math.inf)

SURROUND_DISTANCE_WEIGHT = 0.5
SURROUND_ANGLE_WEIGHT = 0.5
SURROUND_MIN = 3

ARCH_SIGMA = 0.25
"""Object–architecture next_to / near / across_from / far fall-off."""
ON_WALL = (0.0, 0.01)
ON_WALL_SIGMA = 0.01
AGAINST_WALL = (0.0, 0.3)
AGAINST_WALL_SIGMA = 0.1
CORNER_DISTANCE = 0.8
CORNER_SIGMA = 0.25
CORNER_PERPENDICULAR = 0.15
"""Two walls make a corner when the directions to them have ``|cos| <`` this."""
CEILING = (0.0, 0.01)
CEILING_SIGMA = 0.03
MIDDLE_OF_ROOM_BASE_STD = 1.0
MIDDLE_OF_ROOM_SIZE_WEIGHT = 0.5
MIDDLE_OF_ROOM_RATIO_WEIGHT = 1.0

SAMPLES_PER_M3 = 5000
MIN_SAMPLES = 64
"""SceneEval samples points inside boxes at this density (at least this many); hsm integrates exactly
where it can and uses a regular grid of about this many points where it cannot (face_to)."""


def gaussian_reach(sigma: float) -> float:
    """Distance beyond a range at which ``exp(-d² / 2σ²)`` falls to 0.5: ``σ·sqrt(2 ln 2)``."""
    return sigma * math.sqrt(2.0 * math.log(2.0))


def range_score(d: float, lo: float, hi: float, sigma: float) -> float:
    """SceneEval's distance score: 1 strictly inside ``(lo, hi)``, else a Gaussian of the distance to it."""
    if lo < d < hi:
        return 1.0
    gap = min(abs(d - lo), abs(d - hi))
    return math.exp(-(gap**2) / (2.0 * sigma**2))

"""Typed inputs and outputs of the layout solvers (the layout seam).

A motif to place is an oriented rectangle with a front (+Z of its own
frame); a placement is its footprint centre and yaw in the region's 2D frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from shapely.geometry import Polygon

from ..conventions import footprint_corners


@dataclass
class LayoutItem:
    id: str
    width: float
    """Extent along the item's own X (metres)."""
    depth: float
    """Extent along the item's own Z, its front direction (metres)."""
    against_wall: bool = False
    wall_id: int | None = None
    ignore_collision: bool = False
    initial: tuple[float, float] | None = None
    initial_yaw: float | None = None
    required: bool = True
    """Explicitly asked for by the text (reported when it cannot be placed)."""

    @property
    def area(self) -> float:
        return self.width * self.depth


@dataclass
class Placement:
    id: str
    x: float
    z: float
    yaw_deg: float
    wall_id: int | None = None

    def footprint(self, item: LayoutItem) -> Polygon:
        return Polygon(footprint_corners((self.x, self.z), item.width, item.depth, self.yaw_deg))


@dataclass
class LayoutResult:
    placements: dict[str, Placement] = field(default_factory=dict)
    unplaced: dict[str, str] = field(default_factory=dict)
    """Item id -> reason it could not be placed."""
    score: float = 0.0

    def __post_init__(self) -> None:
        if not np.isfinite(self.score):
            raise ValueError("layout score must be finite")

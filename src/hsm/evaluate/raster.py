"""SceneEval's 256-pixel top-down occupancy images (NAV and ACC), with numpy + shapely instead of OpenCV.

Image frame (as SceneEval, translated to our Y-up world): the floor's XZ
bounding-box centre ``c`` maps to pixel ``(128, 128)``; ``scale`` is the
largest absolute floor-vertex offset from ``c`` plus a 0.2 m margin; a world
point maps to ``col = int((x - cx) / scale * 128) + 128`` and
``row = int((z - cz) / scale * 128) + 128`` (SceneEval's ``-y`` is our ``z``).
Polygons are filled like ``cv2.fillPoly``: integer vertices, every pixel whose
integer coordinate lies inside or on the boundary.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon

from ..conventions import rotate_xz

RESOLUTION = 256
SCALE_MARGIN = 0.2


@dataclass(frozen=True)
class Raster:
    center: tuple[float, float]
    scale: float
    resolution: int = RESOLUTION

    @property
    def half(self) -> int:
        return self.resolution // 2

    def px(self, length_m: float) -> int:
        """A length in whole pixels (truncated, like SceneEval's ``int(...)``)."""
        return int(length_m / self.scale * self.half)

    def to_px(self, xz: np.ndarray) -> np.ndarray:
        """World XZ ``(n, 2)`` -> integer pixel ``(col, row)``."""
        p = (np.asarray(xz, dtype=float).reshape(-1, 2) - np.asarray(self.center)) / self.scale * self.half
        return np.trunc(p).astype(int) + self.half

    def fill(self, poly_px: Polygon, buffer_px: float = 0.0) -> np.ndarray:
        """Boolean ``(res, res)`` mask of pixels covered by a pixel-space polygon (optionally buffered)."""
        mask = np.zeros((self.resolution, self.resolution), dtype=bool)
        if buffer_px > 0:
            poly_px = poly_px.buffer(buffer_px, join_style="mitre")
        if poly_px.is_empty:
            return mask
        c0, r0, c1, r1 = poly_px.bounds
        c0, r0 = max(int(np.floor(c0)), 0), max(int(np.floor(r0)), 0)
        c1, r1 = min(int(np.ceil(c1)), self.resolution - 1), min(int(np.ceil(r1)), self.resolution - 1)
        if c1 < c0 or r1 < r0:
            return mask
        cc, rr = np.meshgrid(np.arange(c0, c1 + 1), np.arange(r0, r1 + 1))
        mask[r0:r1 + 1, c0:c1 + 1] = shapely.intersects_xy(poly_px, cc.astype(float), rr.astype(float))
        return mask

    def count_unclipped(self, poly_px: Polygon) -> int:
        """Number of integer pixels a pixel-space polygon covers, ignoring the image border."""
        c0, r0, c1, r1 = poly_px.bounds
        cc, rr = np.meshgrid(np.arange(int(np.floor(c0)), int(np.ceil(c1)) + 1),
                             np.arange(int(np.floor(r0)), int(np.ceil(r1)) + 1))
        return int(shapely.intersects_xy(poly_px, cc.astype(float), rr.astype(float)).sum())

    def box_px(self, center_xz: np.ndarray, size_m: tuple[float, float], yaw_deg: float) -> Polygon:
        """A rotated box as SceneEval draws it: integer centre, truncated pixel size, integer corners."""
        c = self.to_px(np.asarray(center_xz))[0].astype(float)
        w, d = self.px(size_m[0]), self.px(size_m[1])
        local = np.array([[-w / 2, -d / 2], [w / 2, -d / 2], [w / 2, d / 2], [-w / 2, d / 2]])
        corners = np.trunc(rotate_xz(local, yaw_deg) + c)
        return Polygon(corners)


def raster_for(floor: Polygon, resolution: int = RESOLUTION, margin: float = SCALE_MARGIN) -> Raster:
    x0, z0, x1, z1 = floor.bounds
    c = ((x0 + x1) / 2, (z0 + z1) / 2)
    v = np.asarray(floor.exterior.coords, dtype=float) - np.asarray(c)
    return Raster(center=c, scale=float(np.max(np.abs(v))) + margin, resolution=resolution)


def floor_mask(r: Raster, floor: Polygon) -> np.ndarray:
    return r.fill(Polygon(r.to_px(np.asarray(floor.exterior.coords))))

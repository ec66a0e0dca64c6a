"""SceneEval's 256-pixel top-down occupancy images (NAV and ACC), with numpy + shapely instead of OpenCV.

Image frame (as SceneEval, translated to our Y-up world): the floor's XZ
bounding-box centre ``c`` maps to pixel ``(128, 128)``; ``scale`` is the
largest absolute floor-vertex offset from ``c`` plus a 0.2 m margin; a world
point maps to ``col = int((x - cx) / scale * 128) + 128`` and
``row = int((z - cz) / scale * 128) + 128`` (SceneEval's ``-y`` is our ``z``).
Polygons are filled like ``cv2.fillPoly``: integer vertices, every pixel whose
integer coordinate lies inside or on the boundary, plus the pixels of the
straight edges between the vertices; ``cv2.drawContours(thickness=k)`` is a
bevelled buffer of ``k/2 + 0.5`` px. Checked against the same steps done with
OpenCV 5.1: on the 20 dev scenes NAV and every object's ACC are identical; on
random rotated boxes ACC differs by ≤ 0.6 % per object and NAV by ≤ 0.01.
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
            poly_px = poly_px.buffer(buffer_px, join_style="bevel")
        if poly_px.is_empty:
            return mask
        c0, r0, c1, r1 = poly_px.bounds
        c0, r0 = max(int(np.floor(c0)), 0), max(int(np.floor(r0)), 0)
        c1, r1 = min(int(np.ceil(c1)), self.resolution - 1), min(int(np.ceil(r1)), self.resolution - 1)
        if c1 < c0 or r1 < r0:
            return mask
        cc, rr = np.meshgrid(np.arange(c0, c1 + 1), np.arange(r0, r1 + 1))
        mask[r0:r1 + 1, c0:c1 + 1] = shapely.intersects_xy(poly_px, cc.astype(float), rr.astype(float))
        if buffer_px == 0:
            pc, pr = _edge_pixels(np.asarray(poly_px.exterior.coords))
            keep = (pc >= 0) & (pc < self.resolution) & (pr >= 0) & (pr < self.resolution)
            mask[pr[keep], pc[keep]] = True
        return mask

    def count_unclipped(self, poly_px: Polygon) -> int:
        """Number of integer pixels a pixel-space polygon covers (as :meth:`fill`), ignoring the image border."""
        b = poly_px.bounds
        c0, r0, c1, r1 = int(np.floor(b[0])), int(np.floor(b[1])), int(np.ceil(b[2])), int(np.ceil(b[3]))
        cc, rr = np.meshgrid(np.arange(c0, c1 + 1), np.arange(r0, r1 + 1))
        inside = shapely.intersects_xy(poly_px, cc.astype(float), rr.astype(float))
        pc, pr = _edge_pixels(np.asarray(poly_px.exterior.coords))
        inside[pr - r0, pc - c0] = True
        return int(inside.sum())

    def box_px(self, center_xz: np.ndarray, size_m: tuple[float, float], yaw_deg: float) -> Polygon:
        """A rotated box as SceneEval draws it: integer centre, truncated pixel size, integer corners."""
        c = self.to_px(np.asarray(center_xz))[0].astype(float)
        w, d = self.px(size_m[0]), self.px(size_m[1])
        local = np.array([[-w / 2, -d / 2], [w / 2, -d / 2], [w / 2, d / 2], [-w / 2, d / 2]])
        corners = np.trunc(np.round(rotate_xz(local, yaw_deg) + c, 6))  # snap float noise (sin 180° ≠ 0)
        return Polygon(corners)


def _edge_pixels(ring: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pixels on the straight lines between consecutive ring vertices (``cv2.fillPoly`` draws its edges too)."""
    cols, rows = [], []
    for a, b in zip(ring[:-1], ring[1:]):
        n = int(np.max(np.abs(b - a))) + 1
        t = np.linspace(0.0, 1.0, n)
        p = np.rint(a[None, :] + t[:, None] * (b - a)[None, :]).astype(int)
        cols.append(p[:, 0])
        rows.append(p[:, 1])
    if not cols:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    return np.concatenate(cols), np.concatenate(rows)


def raster_for(floor: Polygon, resolution: int = RESOLUTION, margin: float = SCALE_MARGIN) -> Raster:
    x0, z0, x1, z1 = floor.bounds
    c = ((x0 + x1) / 2, (z0 + z1) / 2)
    v = np.asarray(floor.exterior.coords, dtype=float) - np.asarray(c)
    return Raster(center=c, scale=float(np.max(np.abs(v))) + margin, resolution=resolution)


def floor_mask(r: Raster, floor: Polygon) -> np.ndarray:
    return r.fill(Polygon(r.to_px(np.asarray(floor.exterior.coords))))

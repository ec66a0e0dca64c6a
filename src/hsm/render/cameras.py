"""Cameras of the named views and the walls each view cuts away.

All in the project frame (metres, +Y up). ``corner`` and ``corner2`` look down
at about 45° from two opposite corners of the room's bounding box, ``front``
looks from the +Z side at 30°, ``top`` is orthographic straight down with +X to
the right and +Z down the image (as the top-down plan). A wall is cut away
(drawn as a low stub) when the camera is on its outer side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..room import Room

VIEW_NAMES = ("corner", "corner2", "top", "front")
FOV_Y_DEG = 38.0
MARGIN = 0.05
"""Fraction of the half image kept free around the content."""

_AZIMUTH = {"corner": (1.0, 1.0), "corner2": (-1.0, -1.0), "front": (0.0, 1.0)}
"""Horizontal direction (x, z) from the room towards the camera, before normalisation."""
_ELEVATION_DEG = {"corner": 45.0, "corner2": 45.0, "front": 30.0}
CAPTIONS = {
    "corner": "corner view (from +X +Z)",
    "corner2": "corner view (from -X -Z)",
    "top": "top view (+X right, +Z down)",
    "front": "front view (from +Z)",
}


@dataclass(frozen=True)
class Camera:
    """A pinhole (``fov_y_deg``) or orthographic (``ortho_half_height``) camera."""

    eye: np.ndarray
    forward: np.ndarray
    """Unit viewing direction."""
    up: np.ndarray
    """Unit image-up direction, orthogonal to :attr:`forward`."""
    aspect: float
    """Image width / height."""
    near: float
    far: float
    fov_y_deg: float | None = None
    ortho_half_height: float | None = None

    @property
    def right(self) -> np.ndarray:
        return np.cross(self.forward, self.up)

    @property
    def is_ortho(self) -> bool:
        return self.ortho_half_height is not None

    def view_matrix(self) -> np.ndarray:
        """4×4 world-to-camera matrix (camera looks down its -Z, OpenGL style)."""
        r, u, f = self.right, self.up, self.forward
        m = np.eye(4)
        m[0, :3], m[1, :3], m[2, :3] = r, u, -f
        m[:3, 3] = -m[:3, :3] @ self.eye
        return m

    def projection_matrix(self) -> np.ndarray:
        """4×4 OpenGL clip-from-camera matrix."""
        n, f = self.near, self.far
        p = np.zeros((4, 4))
        if self.ortho_half_height is not None:
            h = self.ortho_half_height
            w = h * self.aspect
            p[0, 0], p[1, 1], p[2, 2], p[2, 3], p[3, 3] = 1 / w, 1 / h, -2 / (f - n), -(f + n) / (f - n), 1.0
            return p
        assert self.fov_y_deg is not None
        t = 1.0 / math.tan(math.radians(self.fov_y_deg) / 2)
        p[0, 0], p[1, 1] = t / self.aspect, t
        p[2, 2], p[2, 3], p[3, 2] = -(f + n) / (f - n), -2 * f * n / (f - n), -1.0
        return p

    def view_projection(self) -> np.ndarray:
        return self.projection_matrix() @ self.view_matrix()

    def project(self, points: np.ndarray, width: int, height: int) -> np.ndarray:
        """Pixel coordinates ``(n, 2)`` (x right, y down) of world ``points`` ``(n, 3)``."""
        p = np.c_[np.asarray(points, dtype=float), np.ones(len(points))] @ self.view_projection().T
        ndc = p[:, :2] / p[:, 3:4]
        return np.c_[(ndc[:, 0] + 1) / 2 * width, (1 - ndc[:, 1]) / 2 * height]

    def rays(self, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
        """Origins and unit directions ``(height * width, 3)`` through the pixel centres, row by row."""
        xs = (np.arange(width) + 0.5) / width * 2 - 1
        ys = 1 - (np.arange(height) + 0.5) / height * 2
        gx, gy = np.meshgrid(xs, ys)
        gx, gy = gx.ravel()[:, None], gy.ravel()[:, None]
        r, u, f = self.right, self.up, self.forward
        if self.ortho_half_height is not None:
            h = self.ortho_half_height
            origins = self.eye + gx * (h * self.aspect) * r + gy * h * u
            return origins, np.tile(f, (len(origins), 1))
        assert self.fov_y_deg is not None
        t = math.tan(math.radians(self.fov_y_deg) / 2)
        d = f + gx * (t * self.aspect) * r + gy * t * u
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        return np.tile(self.eye, (len(d), 1)), d


def view_direction(name: str, room: Room) -> np.ndarray | None:
    """Unit direction from the room towards the camera of a perspective view (``None`` for ``top``)."""
    if name == "top":
        return None
    ax, az = _AZIMUTH[name]
    minx, minz, maxx, maxz = room.bounds()
    h = np.array([ax * (maxx - minx), az * (maxz - minz)]) if ax and az else np.array([ax, az])
    h = h / np.linalg.norm(h)
    el = math.radians(_ELEVATION_DEG[name])
    return np.array([h[0] * math.cos(el), math.sin(el), h[1] * math.cos(el)])


def cut_walls(room: Room, direction: np.ndarray | None) -> set[int]:
    """Walls whose outer side faces a camera far away along ``direction``."""
    if direction is None:
        return set()
    d = np.array([direction[0], direction[2]])
    return {w.index for w in room.walls() if float(np.dot(w.inward, d)) < -1e-6}


def fit_camera(name: str, room: Room, points: np.ndarray, aspect: float) -> Camera:
    """The camera of view ``name`` framing ``points`` ``(n, 3)`` with :data:`MARGIN` to spare."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    direction = view_direction(name, room)
    if direction is None:
        fwd, up = np.array([0.0, -1.0, 0.0]), np.array([0.0, 0.0, -1.0])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        half_h = max((hi[2] - lo[2]) / 2, (hi[0] - lo[0]) / 2 / aspect, 0.1) / (1 - MARGIN)
        eye = np.array([(lo[0] + hi[0]) / 2, hi[1] + 1.0, (lo[2] + hi[2]) / 2])
        return Camera(
            eye=eye, forward=fwd, up=up, aspect=aspect, near=0.5, far=hi[1] - lo[1] + 1.5, ortho_half_height=half_h
        )
    fwd = -direction
    right = np.cross(fwd, [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    ty = math.tan(math.radians(FOV_Y_DEG) / 2) * (1 - MARGIN)
    tx = ty * aspect
    px, py, pz = pts @ right, pts @ up, pts @ fwd
    # Tightest eye (ex, ey, ez in the camera basis) with every point inside the frustum:
    # the left/right (bottom/top) planes give ez and centre ex (ey) in closed form.
    a_x, b_x = np.max(px - tx * pz), np.max(-px - tx * pz)
    a_y, b_y = np.max(py - ty * pz), np.max(-py - ty * pz)
    ez = min(-(a_x + b_x) / (2 * tx), -(a_y + b_y) / (2 * ty))
    ex, ey = (a_x - b_x) / 2, (a_y - b_y) / 2
    eye = ex * right + ey * up + ez * fwd
    depth = pz - ez
    return Camera(
        eye=eye,
        forward=fwd,
        up=up,
        aspect=aspect,
        near=max(0.05, float(depth.min()) * 0.8),
        far=float(depth.max()) * 1.2 + 0.1,
        fov_y_deg=FOV_Y_DEG,
    )

"""The one coordinate convention of the project, as code.

Every module works in this frame; exporters convert at the boundary
(see ``docs/conventions.md``).

* Units are metres.
* Right-handed, **+Y up**; the floor is the XZ plane (``y = 0``).
* An asset's **front faces +Z** (as in glTF); its origin is the centre of
  the bottom of its bounding box.
* **Yaw** is a rotation about +Y, counter-clockwise seen from above
  (looking down -Y). With yaw ``θ`` the front direction is
  ``(sin θ, 0, cos θ)``; yaw 90° turns the front from +Z to +X.
* Seen from above with +X to the right, +Z points *down* the page; the
  top-down image is drawn that way (image row grows with z).
* 2D footprints and room polygons are ``(x, z)`` pairs.
"""

from __future__ import annotations

import math

import numpy as np

UP = np.array([0.0, 1.0, 0.0])
FRONT = np.array([0.0, 0.0, 1.0])


def yaw_matrix(yaw_deg: float) -> np.ndarray:
    """3×3 rotation about +Y by ``yaw_deg`` degrees, counter-clockwise from above."""
    t = math.radians(yaw_deg)
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def front_vector(yaw_deg: float) -> np.ndarray:
    """World direction (unit, XZ plane) an object with this yaw faces."""
    return yaw_matrix(yaw_deg) @ FRONT


def yaw_from_front(dx: float, dz: float) -> float:
    """Yaw in degrees in ``(-180, 180]`` that turns the +Z front towards ``(dx, dz)``."""
    if dx == 0 and dz == 0:
        raise ValueError("direction must be non-zero")
    return normalize_yaw(math.degrees(math.atan2(dx, dz)))


def normalize_yaw(yaw_deg: float) -> float:
    """Wrap an angle in degrees into ``(-180, 180]``."""
    y = math.fmod(yaw_deg, 360.0)
    if y <= -180.0:
        y += 360.0
    elif y > 180.0:
        y -= 360.0
    return y + 0.0  # no negative zero


def pose_matrix(position: tuple[float, float, float] | np.ndarray, yaw_deg: float,
                scale: tuple[float, float, float] | np.ndarray = (1.0, 1.0, 1.0)) -> np.ndarray:
    """4×4 world-from-local matrix ``T(position) · Ry(yaw) · S(scale)``."""
    m = np.eye(4)
    m[:3, :3] = yaw_matrix(yaw_deg) @ np.diag(np.asarray(scale, dtype=float))
    m[:3, 3] = np.asarray(position, dtype=float)
    return m


def rotate_xz(points: np.ndarray, yaw_deg: float) -> np.ndarray:
    """Rotate ``(n, 2)`` XZ points about the origin by ``yaw_deg`` (CCW from above).

    Consistent with :func:`yaw_matrix` restricted to the XZ plane.
    """
    t = math.radians(yaw_deg)
    c, s = math.cos(t), math.sin(t)
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    x, z = p[:, 0], p[:, 1]
    return np.stack([c * x + s * z, -s * x + c * z], axis=1)


def footprint_corners(center_xz: tuple[float, float], width: float, depth: float,
                      yaw_deg: float) -> np.ndarray:
    """Corners ``(4, 2)`` of an object's XZ footprint (width along local X, depth along local Z)."""
    hw, hd = width / 2.0, depth / 2.0
    local = np.array([[-hw, -hd], [hw, -hd], [hw, hd], [-hw, hd]])
    return rotate_xz(local, yaw_deg) + np.asarray(center_xz, dtype=float)


def yup_to_zup() -> np.ndarray:
    """4×4 matrix taking this project's Y-up world to a Z-up world (x, y, z) -> (x, -z, y).

    Right-handed to right-handed: a rotation of +90° about X. Used by exporters
    for Z-up consumers such as SceneEval and Blender.
    """
    return np.array([[1.0, 0, 0, 0], [0, 0, -1.0, 0], [0, 1.0, 0, 0], [0, 0, 0, 1.0]])

"""The light rig shared by every renderer: a soft sky from many directions plus one key light.

Sky: :data:`SKY_DIRECTIONS` unit vectors spread over the upper hemisphere, each
casting its own shadow; the sky term of a surface is the cosine-weighted fraction
of those directions it sees (ambient occlusion), so every unoccluded surface gets
the same sky light, whatever way it faces, and corners and contact areas darken.
Key: one directional light above and beside the camera, so the faces the camera
sees are lit whichever way the view looks. Directions
point from a surface towards the light.
"""

from __future__ import annotations

import math

import numpy as np

SKY_WEIGHT = 0.55
KEY_WEIGHT = 0.42
FILL_WEIGHT = 0.18
"""Unshadowed hemisphere fill (``0.5 + 0.5 n·up``): keeps faces in full shadow readable."""


def _sky_directions() -> np.ndarray:
    rings = ((35.0, 8, 0.0), (58.0, 6, 30.0), (82.0, 2, 45.0))
    out = []
    for elevation, count, offset in rings:
        el = math.radians(elevation)
        for k in range(count):
            az = math.radians(offset + 360.0 * k / count + 22.5)
            out.append((math.cos(el) * math.cos(az), math.sin(el), math.cos(el) * math.sin(az)))
    return np.asarray(out)


SKY_DIRECTIONS = _sky_directions()


def key_direction(view_direction: np.ndarray | None) -> np.ndarray:
    """Key light for a camera looking back along ``view_direction`` (``None``: the top view)."""
    if view_direction is None:
        az, el = math.radians(-60.0), math.radians(78.0)
        return np.array([math.cos(el) * math.cos(az), math.sin(el), math.cos(el) * math.sin(az)])
    h = np.array([view_direction[0], view_direction[2]])
    h = h / (np.linalg.norm(h) + 1e-12)
    turn = math.radians(35.0)
    c, s = math.cos(turn), math.sin(turn)
    h = np.array([c * h[0] - s * h[1], s * h[0] + c * h[1]])
    el = math.radians(48.0)
    return np.array([h[0] * math.cos(el), math.sin(el), h[1] * math.cos(el)])


def light_matrix(direction: np.ndarray, center: np.ndarray, radius: float) -> np.ndarray:
    """4×4 clip-from-world matrix of an orthographic shadow camera looking along ``-direction``,
    covering the sphere ``(center, radius)``; depth 0..1 maps to near..far in NDC -1..1."""
    f = -np.asarray(direction, dtype=float)
    f /= np.linalg.norm(f)
    helper = np.array([0.0, 0.0, 1.0]) if abs(f[1]) > 0.99 else np.array([0.0, 1.0, 0.0])
    r = np.cross(f, helper)
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    eye = center - f * (radius * 2)
    view = np.eye(4)
    view[0, :3], view[1, :3], view[2, :3] = r, u, -f
    view[:3, 3] = -view[:3, :3] @ eye
    n, fa = radius * 0.5, radius * 3.5
    proj = np.diag([1 / radius, 1 / radius, -2 / (fa - n), 1.0])
    proj[2, 3] = -(fa + n) / (fa - n)
    return proj @ view

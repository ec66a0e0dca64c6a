"""The one definition of an object's sides: left, right, front, back, top, bottom.

An object's frame is the asset frame of :mod:`hsm.conventions`: front +Z, up +Y. Its sides
are named **as seen by someone facing the object's front** (SceneEval's convention, and how
people describe furniture: "the nightstand on the left of the bed" is on your left as you look
at the bed):

=========  ==============  =====================================================
side       local axis      example (an object at yaw 0, facing +Z)
=========  ==============  =====================================================
``left``   −X              the viewer, looking at the object along −Z, has −X on
                           their left
``right``  +X
``front``  +Z              the side the object faces
``back``   −Z              the side against a wall
``top``    +Y
``bottom`` −Y
=========  ==============  =====================================================

So "left of X" is X's local −X side, whatever X's yaw. A place setting's plate faces the
diner, so the fork on the diner's left lies on the plate's left; a keyboard faces the desk's
user, so "a mouse to the right of the keyboard" is on the user's right. In SceneEval's Z-up
frame (front −Y) the same sides are ``left: -x, right: +x, front: -y, back: +y``.

Everything that puts an object on a side (motif programs), scores it (the layout solver) or
judges it (the evaluator) takes the direction from :func:`side_vector` / :func:`side_axis`.
"""

from __future__ import annotations

from enum import StrEnum

import numpy as np

from ..conventions import normalize_yaw, yaw_matrix


class Side(StrEnum):
    LEFT = "left"
    RIGHT = "right"
    FRONT = "front"
    BACK = "back"
    TOP = "top"
    BOTTOM = "bottom"


_AXIS: dict[Side, tuple[int, float]] = {
    Side.LEFT: (0, -1.0),
    Side.RIGHT: (0, 1.0),
    Side.FRONT: (2, 1.0),
    Side.BACK: (2, -1.0),
    Side.TOP: (1, 1.0),
    Side.BOTTOM: (1, -1.0),
}
_OPPOSITE = {
    Side.LEFT: Side.RIGHT,
    Side.RIGHT: Side.LEFT,
    Side.FRONT: Side.BACK,
    Side.BACK: Side.FRONT,
    Side.TOP: Side.BOTTOM,
    Side.BOTTOM: Side.TOP,
}
HORIZONTAL = (Side.FRONT, Side.BACK, Side.LEFT, Side.RIGHT)
"""The four sides in the floor plane, in this order wherever a per-side list is used."""


def side_axis(side: Side | str) -> tuple[int, float]:
    """``(axis, sign)`` of a side in the object's local frame: axis 0 = X, 1 = Y, 2 = Z (``left`` -> ``(0, -1)``)."""
    return _AXIS[Side(side)]


def side_vector(side: Side | str) -> np.ndarray:
    """Unit vector (local frame, 3D) pointing out of the object's ``side`` (``left`` -> ``(-1, 0, 0)``)."""
    axis, sign = side_axis(side)
    v = np.zeros(3)
    v[axis] = sign
    return v


def side_vector_xz(side: Side | str) -> tuple[float, float]:
    """The ``(x, z)`` components of :func:`side_vector` for a horizontal side."""
    v = side_vector(side)
    if v[1] != 0:
        raise ValueError(f"{side} is not a horizontal side")
    return float(v[0]), float(v[2])


def world_side_vector(side: Side | str, yaw_deg: float) -> np.ndarray:
    """World direction (3D unit) out of ``side`` of an object with yaw ``yaw_deg``."""
    return yaw_matrix(yaw_deg) @ side_vector(side)


def opposite(side: Side | str) -> Side:
    return _OPPOSITE[Side(side)]


def side_facing_yaw(side: Side | str) -> float:
    """Yaw (degrees) of an object standing at ``side`` of an unrotated reference and facing it
    (a chair at the table's left side faces +X: yaw 90)."""
    x, z = side_vector_xz(side)
    return normalize_yaw(float(np.degrees(np.arctan2(-x, -z))))

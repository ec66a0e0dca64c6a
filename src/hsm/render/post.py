"""Finishing a view: background, a thin outline where one object meets another, the downsample.

The OpenGL renderer does the same on the GPU (:mod:`hsm.render.gl`); this numpy version serves the
ray cast. Outline keys come from :func:`outline_keys`: one per object, one per wall (so the pieces
a wall is split into around doors and windows show no seam), 0 for the background.
"""

from __future__ import annotations

import numpy as np

from .geometry import Item

BACKGROUND = (247, 247, 244)
OUTLINE = 0.6
"""Factor applied to the colour of outline pixels."""


def outline_keys(items: list[Item]) -> np.ndarray:
    """``(len(items) + 1,)`` int32 outline key per item index, the last entry (item -1) the background's 0."""
    keys: list[int] = []
    walls: dict[int | None, int] = {}
    for k, it in enumerate(items):
        keys.append(walls.setdefault(it.wall, len(items) + 1 + len(walls)) if it.kind == "wall" else k + 1)
    return np.asarray([*keys, 0], dtype=np.int32)


_BACKGROUND = np.asarray(BACKGROUND, dtype=np.uint8)
_SHADED = ((np.arange(256, dtype=np.uint16) * np.uint16(round(OUTLINE * 256))) >> 8).astype(np.uint8)
"""Each channel value of an outline pixel: ``(value * round(OUTLINE * 256)) >> 8``."""


def finish(rgb: np.ndarray, item: np.ndarray, keys: np.ndarray, factor: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Background, outlines and the ``factor``× box downsample of one view (uint8 RGB, int32 items).

    Integer arithmetic throughout (outline pixels looked up, box sums in uint16), so the result is exact.
    """
    narrow = len(keys) < 2**15 and int(keys.max(initial=0)) < 2**15
    k = np.take(keys.astype(np.int16) if narrow else keys, item)
    dx = k[:, 1:] != k[:, :-1]
    dy = k[1:, :] != k[:-1, :]
    edge = np.zeros(item.shape, dtype=bool)
    edge[:, 1:] = dx
    edge[:, :-1] |= dx
    edge[1:, :] |= dy
    edge[:-1, :] |= dy
    col = rgb.copy()
    np.copyto(col, _BACKGROUND, where=(item < 0)[:, :, None])
    ys, xs = np.nonzero(edge)
    col[ys, xs] = _SHADED[col[ys, xs]]
    if factor > 1:
        h, w = item.shape[0] // factor, item.shape[1] // factor
        col = col[: h * factor, : w * factor]
        rows = col[0::factor].astype(np.uint16)
        for oy in range(1, factor):
            rows += col[oy::factor]
        acc = rows[:, 0::factor].copy()
        for ox in range(1, factor):
            acc += rows[:, ox::factor]
        acc += factor * factor // 2
        acc //= factor * factor
        col = acc
        item = item[factor // 2 :: factor, factor // 2 :: factor][:h, :w]
    return col.astype(np.uint8), np.ascontiguousarray(item)

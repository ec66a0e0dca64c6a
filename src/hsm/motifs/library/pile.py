from __future__ import annotations

import numpy as np

from ..arrangement import Arrangement, Leaf, place
from ..registry import Angle, Count, Gap, Item, Seed, motif


@motif(unique_types=(1, 1), touching=True)
def pile(obj: Item, count: Count = 3, max_offset: Gap = 0.03, max_yaw: Angle = 25.0, seed: Seed = 0,
         lay_flat: bool = True) -> Arrangement:
    """Pile `count` identical copies of `obj` loosely on top of each other, each shifted and turned at random.

    Arguments:
      obj: the object label (e.g. "towel") or a nested arrangement.
      count: number of copies, 1..50.
      max_offset: largest horizontal shift of a copy in X and in Z, metres.
      max_yaw: largest turn of a copy about +Y, degrees (either direction).
      seed: random seed; the same seed gives the same pile.
      lay_flat: lay an upright object on its largest face first.
    Each copy settles onto the copies below it (gravity).
    Example: "a pile of three towels with random orientations" -> pile(obj="towel", count=3, max_yaw=40)
    """
    unit = obj.lying() if lay_flat and isinstance(obj, Leaf) else obj.copy()
    h = unit.dims[1]
    rng = np.random.default_rng(seed)
    off = rng.uniform(-max_offset, max_offset, size=(count, 2))
    yaw = rng.uniform(-abs(max_yaw), abs(max_yaw), size=count)
    members = [place(unit, (off[k, 0], k * h * 1.5, off[k, 1]), yaw[k]) for k in range(count)]
    return Arrangement("pile", members, touching=True)

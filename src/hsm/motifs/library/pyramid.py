from __future__ import annotations

import math

from ..arrangement import Arrangement, Leaf, place
from ..registry import Count, Gap, Item, motif


@motif(unique_types=(1, 1), touching=True)
def pyramid(obj: Item, count: Count = 6, spacing: Gap = 0.0, lay_flat: bool = False) -> Arrangement:
    """Build a pyramid of `count` identical copies of `obj`: rows along X, each layer one copy shorter than the one below.

    Arguments:
      obj: the object label (e.g. "can") or a nested arrangement.
      count: total number of copies, 1..50. The base layer has the smallest n with n(n+1)/2 >= count copies;
        layers are filled from the bottom and an incomplete top layer is centred.
      spacing: free gap in metres between neighbouring copies of one layer.
      lay_flat: lay an upright object on its largest face first.
    Each upper copy rests on the two copies below it (centred between them); all face +Z.
    Example: "a pyramid of six books" -> pyramid(obj="book", count=6)
    """
    unit = obj.lying() if lay_flat and isinstance(obj, Leaf) else obj.copy()
    w, h, _ = unit.dims
    base = math.ceil((math.sqrt(8 * count + 1) - 1) / 2)
    members, left, layer = [], count, 0
    while left > 0:
        n = min(base - layer, left)
        for i in range(n):
            members.append(place(unit, ((i - (n - 1) / 2) * (w + spacing), layer * h, 0.0)))
        left -= n
        layer += 1
    return Arrangement("pyramid", members, touching=True)

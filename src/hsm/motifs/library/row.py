from __future__ import annotations

from ..arrangement import Arrangement, half_extent_along, place
from ..registry import Angle, Count, Gap, Item, motif


@motif(unique_types=(1, 1))
def row(obj: Item, count: Count = 3, spacing: Gap = 0.05, yaw_step: Angle = 0.0) -> Arrangement:
    """Place `count` identical copies of `obj` side by side in a straight horizontal line along X.

    Arguments:
      obj: the object label (e.g. "chair") or a nested arrangement.
      count: number of copies, 1..50.
      spacing: free gap in metres between neighbouring copies.
      yaw_step: extra turn in degrees given to each successive copy (0 = all face +Z).
    All copies stand on the floor (y = 0) and face +Z; the row is centred on the origin.
    Example: "a row of three chairs evenly spaced" -> row(obj="chair", count=3, spacing=0.1)
    """
    members, x, prev = [], 0.0, None
    for k in range(count):
        yaw = k * yaw_step
        he = half_extent_along(obj, yaw, 0)
        if prev is not None:
            x += prev + spacing + he
        members.append(place(obj, (x, 0.0, 0.0), yaw))
        prev = he
    return Arrangement("row", members)

from __future__ import annotations

import math

from ..arrangement import Arrangement, place
from ..registry import Angle, Count, Gap, Item, motif


@motif(unique_types=(2, 2))
def surround(center: Item, item: Item, count: Count = 4, clearance: Gap = 0.1, start_angle: Angle = 0.0) -> Arrangement:
    """Place `count` copies of `item` evenly on a circle around a round `center`, each facing the centre.

    Arguments:
      center: the central object, assumed round (e.g. "round table", "vase").
      item: the surrounding object (e.g. "chair"); its front is turned towards the centre.
      count: number of surrounding copies, 1..50.
      clearance: free distance in metres between the centre's bounding circle and each item's back-to-front box.
      start_angle: angle of the first copy in degrees, counter-clockwise from +Z seen from above.
    The circle grows if the copies would otherwise touch each other.
    Example: "four chairs around a round table" -> surround(center="table", item="chair", count=4)
    """
    cw, _, cd = center.dims
    iw, _, idp = item.dims
    r = max(cw, cd) / 2 + clearance + idp / 2
    if count > 1:
        r = max(r, (iw * 1.05 + 0.01) / (2 * math.sin(math.pi / count)))
    members = [place(center, (0.0, 0.0, 0.0))]
    for k in range(count):
        t = math.radians(start_angle + 360.0 * k / count)
        members.append(place(item, (r * math.sin(t), 0.0, r * math.cos(t)), start_angle + 360.0 * k / count + 180.0))
    return Arrangement("surround", members)

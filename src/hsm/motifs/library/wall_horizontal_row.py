from __future__ import annotations

from ..arrangement import Arrangement, place
from ..registry import Count, Gap, Item, motif


@motif(unique_types=(1, 1), wall=True)
def wall_horizontal_row(obj: Item, count: Count = 3, spacing: Gap = 0.1) -> Arrangement:
    """Hang `count` identical copies of `obj` on a wall side by side in a single horizontal row at one height.

    Arguments:
      obj: the object label (e.g. "painting") or a nested arrangement.
      count: number of copies, 1..50.
      spacing: free horizontal gap in metres between neighbouring copies.
    Backs lie in the wall plane (-Z), fronts face +Z; all copies share the same bottom height. No gravity.
    Example: "a row of three paintings evenly spaced on a wall" -> wall_horizontal_row(obj="painting", count=3, spacing=0.2)
    """
    w = obj.dims[0]
    return Arrangement("wall_horizontal_row", [place(obj, (k * (w + spacing), 0.0, 0.0)) for k in range(count)],
                       wall=True)

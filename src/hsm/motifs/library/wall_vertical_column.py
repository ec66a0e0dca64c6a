from __future__ import annotations

from ..arrangement import Arrangement, place
from ..registry import Count, Gap, Item, motif


@motif(unique_types=(1, 1), wall=True)
def wall_vertical_column(obj: Item, count: Count = 3, spacing: Gap = 0.1) -> Arrangement:
    """Hang `count` identical copies of `obj` on a wall one above the other in a single vertical column.

    Arguments:
      obj: the object label (e.g. "mirror") or a nested arrangement.
      count: number of copies, 1..50.
      spacing: free vertical gap in metres between neighbouring copies.
    Backs lie in the wall plane (-Z), fronts face +Z; the lowest copy is at y = 0 of the motif. No gravity.
    Example: "three vertically aligned mirrors on a wall" -> wall_vertical_column(obj="mirror", count=3)
    """
    h = obj.dims[1]
    return Arrangement("wall_vertical_column", [place(obj, (0.0, k * (h + spacing), 0.0)) for k in range(count)],
                       wall=True)

from __future__ import annotations

from ..arrangement import Arrangement, place
from ..registry import Count, Gap, Item, motif


@motif(unique_types=(1, 1), wall=True)
def wall_grid(obj: Item, rows: Count = 2, cols: Count = 2, spacing_x: Gap = 0.1, spacing_y: Gap = 0.1) -> Arrangement:
    """Hang identical copies of `obj` on a wall in a grid of `rows` x `cols` in the wall plane (X right-left, Y up).

    Arguments:
      obj: the object label (e.g. "painting") or a nested arrangement.
      rows: number of rows (stacked along +Y), 1..50.
      cols: number of columns (along X), 1..50.
      spacing_x: free horizontal gap in metres between columns.
      spacing_y: free vertical gap in metres between rows.
    The backs lie in one plane (the wall, at -Z), fronts face +Z into the room; the bottom row is at y = 0
    of the motif (the wall layout lifts the whole motif to its height). No gravity applies.
    Example: "a 2x3 grid of paintings on a wall" -> wall_grid(obj="painting", rows=2, cols=3)
    """
    w, h, _ = obj.dims
    members = [place(obj, (c * (w + spacing_x), r * (h + spacing_y), 0.0)) for r in range(rows) for c in range(cols)]
    return Arrangement("wall_grid", members, wall=True)

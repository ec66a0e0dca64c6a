from __future__ import annotations

from typing import Annotated

from pydantic import Field

from ..arrangement import Arrangement, place
from ..registry import Count, Gap, Item, motif

Mask = Annotated[list[Annotated[str, Field(min_length=1, max_length=50)]], Field(min_length=1, max_length=50)]
Every = Annotated[int, Field(ge=0, le=50)]


@motif(unique_types=(1, 1))
def grid(obj: Item, rows: Count = 2, cols: Count = 2, spacing_x: Gap = 0.05, spacing_z: Gap = 0.05,
         mask: Mask | None = None, aisle_every: Every = 0, aisle: Gap = 1.2) -> Arrangement:
    """Arrange identical copies of `obj` on the floor in a rectangular grid of `rows` x `cols`.

    Arguments:
      obj: the object label (e.g. "potted plant") or a nested arrangement.
      rows: number of rows (along Z, front-to-back), 1..50.
      cols: number of columns (along X), 1..50.
      spacing_x: free gap in metres between neighbouring columns.
      spacing_z: free gap in metres between neighbouring rows.
      mask: optional pattern, `rows` strings of `cols` characters; "#" puts a copy, "." leaves the cell
        empty. Row 0 is the back row (-Z), column 0 is at -X, so the pattern reads as seen from above.
        Use it for shapes and letters.
      aisle_every: after every this many columns the gap is `aisle` instead of `spacing_x` (0: no aisles).
      aisle: free width in metres of those aisles (a walkway between blocks of seats or shelves).
    All copies face +Z and stand at y = 0.
    Example: "a 3x3 grid of bowls" -> grid(obj="bowl", rows=3, cols=3)
    Example: "a letter L made of candles" -> grid(obj="candle", rows=3, cols=2, mask=["#.", "#.", "##"])
    Example: "120 seats in 8 rows with aisles" -> grid(obj="chair", rows=8, cols=15, spacing_z=0.45, aisle_every=5)
    """
    if mask is not None:
        if len(mask) != rows or any(len(r) != cols for r in mask):
            raise ValueError(f"grid(): argument 'mask' must be {rows} strings of {cols} characters")
        if any(ch not in "#." for r in mask for ch in r):
            raise ValueError("grid(): argument 'mask' may only contain '#' (object) and '.' (empty)")
        if not any("#" in r for r in mask):
            raise ValueError("grid(): argument 'mask' has no '#' cell")
    w, _, d = obj.dims
    xs = [c * (w + spacing_x) + (c // aisle_every if aisle_every else 0) * (aisle - spacing_x) for c in range(cols)]
    members = []
    for r in range(rows):
        for c in range(cols):
            if mask is None or mask[r][c] == "#":
                members.append(place(obj, (xs[c], 0.0, r * (d + spacing_z))))
    return Arrangement("grid", members)

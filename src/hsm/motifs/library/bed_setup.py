from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from ..arrangement import Arrangement, place
from ..registry import Gap, Item, motif


@motif(unique_types=(2, 2))
def bed_setup(bed: Item, side: Item, count: Annotated[int, Field(ge=1, le=2)] = 2,
              which: Literal["left", "right"] = "left", gap: Gap = 0.05) -> Arrangement:
    """Place a bed with its headboard against the wall (-Z) and one or two `side` objects beside its head end.

    Arguments:
      bed: the bed (or a nested arrangement standing in for it); it faces +Z, its back is the wall side.
      side: the object beside the bed, usually "nightstand"; same facing, back aligned with the bed's back.
      count: 1 or 2 side objects; 2 puts one on each side.
      which: with count=1, the bed side (from the bed's own view) for the object: "left" (+X) or "right" (-X).
      gap: free distance in metres between the bed and each side object along X.
    The whole motif is meant to stand against a wall.
    Example: "a bed with nightstands on each side" -> bed_setup(bed="bed", side="nightstand", count=2)
    """
    bw, _, bd = bed.dims
    sw, _, sd = side.dims
    x = bw / 2 + gap + sw / 2
    z = -bd / 2 + sd / 2
    xs = [x, -x] if count == 2 else [x if which == "left" else -x]
    return Arrangement("bed_setup", [place(bed, (0.0, 0.0, 0.0))] + [place(side, (sx, 0.0, z)) for sx in xs])

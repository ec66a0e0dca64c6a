from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from ...relations import Side, side_vector_xz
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
      which: with count=1, the side of the bed as seen by someone facing the bed's foot: "left" (the bed's
        -X side) or "right" (+X).
      gap: free distance in metres between the bed and each side object along X.
    The whole motif is meant to stand against a wall.
    Example: "a bed with nightstands on each side" -> bed_setup(bed="bed", side="nightstand", count=2)
    Example: "a nightstand to the right of the bed" -> bed_setup(bed="bed", side="nightstand", count=1, which="right")
    """
    bw, _, bd = bed.dims
    sw, _, sd = side.dims
    x = bw / 2 + gap + sw / 2
    z = -bd / 2 + sd / 2
    sides = [Side.LEFT, Side.RIGHT] if count == 2 else [Side(which)]
    return Arrangement("bed_setup", [place(bed, (0.0, 0.0, 0.0))]
                       + [place(side, (side_vector_xz(s)[0] * x, 0.0, z)) for s in sides])

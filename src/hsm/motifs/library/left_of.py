from __future__ import annotations

from ...relations import Side, side_vector_xz
from ..arrangement import Arrangement, place
from ..registry import Gap, Item, motif


@motif(unique_types=(2, 2))
def left_of(primary: Item, secondary: Item, gap: Gap = 0.05) -> Arrangement:
    """Place `secondary` immediately to the left of `primary`, as seen by someone facing the primary's front.

    Arguments:
      primary: the reference object (e.g. "plate"); it faces +Z, towards the viewer (a plate faces its diner).
      secondary: the object placed on the primary's left (its -X side), same facing, centres aligned in Z.
      gap: free distance in metres between the two bounding boxes along X.
    For "A to the right of B" call left_of(primary="A", secondary="B").
    Example: "a fork to the left of a plate" -> left_of(primary="plate", secondary="fork", gap=0.02)
    """
    sx, _ = side_vector_xz(Side.LEFT)
    x = primary.dims[0] / 2 + gap + secondary.dims[0] / 2
    return Arrangement("left_of", [place(primary, (0.0, 0.0, 0.0)), place(secondary, (sx * x, 0.0, 0.0))])

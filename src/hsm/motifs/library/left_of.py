from __future__ import annotations

from ..arrangement import Arrangement, place
from ..registry import Gap, Item, motif


@motif(unique_types=(2, 2))
def left_of(primary: Item, secondary: Item, gap: Gap = 0.05) -> Arrangement:
    """Place `secondary` immediately to the left of `primary`, as seen from the primary (its own left is +X).

    Arguments:
      primary: the reference object (e.g. "knife"); it faces +Z.
      secondary: the object placed on the primary's left (+X side), same facing, centres aligned in Z.
      gap: free distance in metres between the two bounding boxes along X.
    For "A to the right of B" call left_of(primary="A", secondary="B").
    Example: "a fork to the left of a knife" -> left_of(primary="knife", secondary="fork", gap=0.02)
    """
    x = primary.dims[0] / 2 + gap + secondary.dims[0] / 2
    return Arrangement("left_of", [place(primary, (0.0, 0.0, 0.0)), place(secondary, (x, 0.0, 0.0))])

from __future__ import annotations

from typing import Literal

from ...relations import side_vector_xz
from ..arrangement import Arrangement, place
from ..registry import Gap, Item, motif


@motif(unique_types=(2, 2))
def next_to(primary: Item, secondary: Item, side: Literal["left", "right"] = "right", gap: Gap = 0.05,
            align: Literal["back", "center", "front"] = "back") -> Arrangement:
    """Place `secondary` beside `primary`, on its left or right as seen facing the primary's front, same facing.

    Arguments:
      primary: the reference object (e.g. "sofa"); it faces +Z, towards the viewer.
      secondary: the object placed beside it (e.g. "bookcase").
      side: "left" (the primary's -X side) or "right" (+X), as seen by someone facing the primary.
      gap: free distance in metres between the two bounding boxes along X.
      align: which bounding-box faces line up in Z: "back" (both against a wall), "center" or "front".
    Example: "a bookcase to the right of a sofa" -> next_to(primary="sofa", secondary="bookcase", side="right")
    """
    pd, sd = primary.dims[2], secondary.dims[2]
    sx, _ = side_vector_xz(side)
    x = primary.dims[0] / 2 + gap + secondary.dims[0] / 2
    z = {"back": (sd - pd) / 2, "center": 0.0, "front": (pd - sd) / 2}[align]
    return Arrangement("next_to", [place(primary, (0.0, 0.0, 0.0)), place(secondary, (sx * x, 0.0, z))])

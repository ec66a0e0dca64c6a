from __future__ import annotations

from typing import Literal

from ..arrangement import Arrangement, place
from ..registry import Gap, Item, motif


@motif(unique_types=(2, 2))
def next_to(primary: Item, secondary: Item, side: Literal["left", "right"] = "right", gap: Gap = 0.05,
            align: Literal["back", "center", "front"] = "back") -> Arrangement:
    """Place `secondary` beside `primary`, on the primary's own left (+X) or right (-X), with the same facing.

    Arguments:
      primary: the reference object (e.g. "sofa"); it faces +Z.
      secondary: the object placed beside it (e.g. "bookcase").
      side: "left" (+X) or "right" (-X), from the primary's own point of view.
      gap: free distance in metres between the two bounding boxes along X.
      align: which bounding-box faces line up in Z: "back" (both against a wall), "center" or "front".
    Example: "a bookcase next to a sofa chair" -> next_to(primary="armchair", secondary="bookcase", side="right")
    """
    pd, sd = primary.dims[2], secondary.dims[2]
    x = primary.dims[0] / 2 + gap + secondary.dims[0] / 2
    z = {"back": (sd - pd) / 2, "center": 0.0, "front": (pd - sd) / 2}[align]
    return Arrangement("next_to", [place(primary, (0.0, 0.0, 0.0)),
                                   place(secondary, (x if side == "left" else -x, 0.0, z))])

from __future__ import annotations

from ..arrangement import Arrangement, place
from ..registry import Item, Offset, motif


@motif(unique_types=(2, 2), touching=True)
def on_top(primary: Item, secondary: Item, offset_x: Offset = 0.0, offset_z: Offset = 0.0) -> Arrangement:
    """Put `secondary` directly on top of `primary`, resting on it (gravity settles it onto the primary's top).

    Arguments:
      primary: the supporting object, usually the larger one (e.g. "saucer", "book").
      secondary: the object resting on it (e.g. "cup").
      offset_x: shift of the secondary's centre from the primary's centre along X, metres.
      offset_z: shift along Z, metres.
    Use cautiously; prefer surface placement when "on top" is ambiguous.
    Example: "a cup on top of a saucer" -> on_top(primary="saucer", secondary="cup")
    """
    return Arrangement("on_top", [place(primary, (0.0, 0.0, 0.0)),
                                  place(secondary, (offset_x, primary.dims[1], offset_z))], touching=True)

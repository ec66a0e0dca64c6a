from __future__ import annotations

from ..arrangement import Arrangement, place
from ..registry import Gap, Item, motif


@motif(unique_types=(2, 2))
def in_front_of(primary: Item, secondary: Item, gap: Gap = 0.05, face_primary: bool = False) -> Arrangement:
    """Place `secondary` directly in front of `primary`, along the primary's forward axis (+Z).

    Arguments:
      primary: the reference object (e.g. "monitor"); it faces +Z.
      secondary: the object placed on the +Z side of the primary, centres aligned in X (e.g. "keyboard").
      gap: free distance in metres between the two bounding boxes along Z.
      face_primary: turn the secondary 180 degrees so that it faces the primary (default: same facing).
    For "A behind B" call in_front_of(primary="A", secondary="B").
    Example: "a keyboard in front of a monitor" -> in_front_of(primary="monitor", secondary="keyboard", gap=0.1)
    """
    z = primary.dims[2] / 2 + gap + secondary.dims[2] / 2
    return Arrangement("in_front_of", [place(primary, (0.0, 0.0, 0.0)),
                                       place(secondary, (0.0, 0.0, z), 180.0 if face_primary else 0.0)])

from __future__ import annotations

from ..arrangement import Arrangement, place
from ..registry import Gap, Item, motif


@motif(unique_types=(2, 2))
def face_to_face(primary: Item, secondary: Item, gap: Gap = 0.1) -> Arrangement:
    """Place `secondary` in front of `primary`, turned 180 degrees so that the two face each other.

    Arguments:
      primary: the object that keeps its orientation (e.g. "desk"); it faces +Z.
      secondary: the object placed on the primary's front side (+Z) and facing back at it (-Z), e.g. "chair".
      gap: free distance in metres between the two facing bounding-box sides.
    Example: "a chair in front of a desk" -> face_to_face(primary="desk", secondary="chair", gap=0.1)
    """
    z = primary.dims[2] / 2 + gap + secondary.dims[2] / 2
    return Arrangement("face_to_face", [place(primary, (0.0, 0.0, 0.0)), place(secondary, (0.0, 0.0, z), 180.0)])

from __future__ import annotations

from ...relations import Side, side_vector_xz
from ..arrangement import Arrangement, place
from ..registry import Gap, Item, motif


@motif(unique_types=(2, 3))
def on_each_side(primary: Item, secondary: Item, tertiary: Item | None = None, gap: Gap = 0.03) -> Arrangement:
    """Flank a central `primary` symmetrically: `secondary` on its left and `tertiary` on its right.

    Left and right are as seen by someone facing the primary's front (a plate faces its diner, so the
    fork is on the diner's left).

    Arguments:
      primary: the central object (e.g. "plate", "sofa"); it faces +Z, towards the viewer.
      secondary: the object on the primary's left (its -X side), same facing, centres aligned in Z (e.g. "fork").
      tertiary: the object on the primary's right (+X side), e.g. "knife"; if omitted, a copy of `secondary`
        is placed there (e.g. two side tables beside a sofa). At most 3 objects in total.
      gap: free distance in metres between the primary and each side object along X.
    Example: "a fork and a knife on each side of a plate" -> on_each_side(primary="plate", secondary="fork", tertiary="knife")
    Example: "a sofa with two side tables on each side" -> on_each_side(primary="sofa", secondary="side table")
    """
    right = tertiary if tertiary is not None else secondary
    xl = primary.dims[0] / 2 + gap + secondary.dims[0] / 2
    xr = primary.dims[0] / 2 + gap + right.dims[0] / 2
    lx, _ = side_vector_xz(Side.LEFT)
    rx, _ = side_vector_xz(Side.RIGHT)
    members = [place(primary, (0.0, 0.0, 0.0)), place(secondary, (lx * xl, 0.0, 0.0)),
               place(right, (rx * xr, 0.0, 0.0))]
    return Arrangement("on_each_side", members)

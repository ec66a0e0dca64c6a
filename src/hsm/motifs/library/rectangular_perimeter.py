from __future__ import annotations

from typing import Annotated

from pydantic import Field

from ...relations import HORIZONTAL, Side, side_facing_yaw, side_vector_xz
from ..arrangement import Arrangement, place
from ..registry import MAX_COUNT, Count, Gap, Item, motif

PerSide = Annotated[list[Annotated[int, Field(ge=0, le=MAX_COUNT)]], Field(min_length=4, max_length=4)]


def split_count(count: int, width: float, depth: float) -> list[int]:
    """Copies per side ``[front (+Z), back (-Z), left (-X), right (+X)]`` (:data:`hsm.relations.HORIZONTAL`,
    left and right as seen facing the centre's front), proportional to side length."""
    lengths = [width, width, depth, depth]
    n = [0, 0, 0, 0]
    for _ in range(count):
        k = max(range(4), key=lambda i: (lengths[i] / (n[i] + 1), -i))
        n[k] += 1
    return n


@motif(unique_types=(2, 2))
def rectangular_perimeter(center: Item, item: Item, count: Count = 4, clearance: Gap = 0.1,
                          per_side: PerSide | None = None) -> Arrangement:
    """Place copies of `item` around the four sides of a rectangular `center`, each facing the centre's side.

    Arguments:
      center: the central rectangular object (e.g. "dining table", "rug").
      item: the surrounding object (e.g. "dining chair"); its front points straight at the side it stands at.
      count: total number of copies, 1..50; split over the sides in proportion to their length
        (long sides first) unless `per_side` is given.
      clearance: free distance in metres between the centre's side and each copy's bounding box.
      per_side: optional copies per side [front (+Z), back (-Z), left (-X), right (+X)], left and right as
        seen by someone facing the centre's front; must sum to `count`.
    Copies on one side are evenly spaced along it (spread wider than the side if they do not fit).
    Example: "a rectangular table with eight dining chairs around it"
      -> rectangular_perimeter(center="dining table", item="dining chair", count=8)
    """
    cw, _, cd = center.dims
    iw, _, idp = item.dims
    if per_side is not None and sum(per_side) != count:
        raise ValueError(f"rectangular_perimeter(): argument 'per_side' must sum to count={count} "
                         f"(got {per_side}, sum {sum(per_side)})")
    n = list(per_side) if per_side is not None else split_count(count, cw, cd)
    members = [place(center, (0.0, 0.0, 0.0))]
    for side, k in zip(HORIZONTAL, n, strict=True):
        if k == 0:
            continue
        nx, nz = side_vector_xz(side)
        tx, tz = nz, -nx  # along the side
        along_x = side in (Side.FRONT, Side.BACK)
        length = cw if along_x else cd
        step = max(length / k, iw + 0.02)
        off = (cd if along_x else cw) / 2 + clearance + idp / 2
        for i in range(k):
            u = (i - (k - 1) / 2) * step
            members.append(place(item, (nx * off + tx * u, 0.0, nz * off + tz * u), side_facing_yaw(side)))
    return Arrangement("rectangular_perimeter", members)

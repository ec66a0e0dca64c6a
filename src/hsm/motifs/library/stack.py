from __future__ import annotations

from ..arrangement import Arrangement, Leaf, place
from ..registry import Count, Gap, Item, motif


@motif(unique_types=(1, 1), touching=True)
def stack(obj: Item, count: Count = 3, gap: Gap = 0.0, lay_flat: bool = True) -> Arrangement:
    """Vertically stack `count` identical copies of `obj`, each resting on the one below, all aligned.

    Arguments:
      obj: the object label (e.g. "book") or a nested arrangement to repeat.
      count: number of copies, 1..50.
      gap: vertical gap in metres between consecutive copies; 0 (default) = each copy rests on the one below
        (settled by gravity), a positive gap is kept as given.
      lay_flat: lay an upright object (taller than wide and deep, e.g. a book) on its largest face first.
    Frame: metres, +Y up; copies share the same position in XZ and the same facing (+Z).
    Example: "a stack of five books" -> stack(obj="book", count=5)
    """
    unit = obj.lying() if lay_flat and isinstance(obj, Leaf) else obj.copy()
    h = unit.dims[1]
    return Arrangement("stack", [place(unit, (0.0, k * (h + gap), 0.0)) for k in range(count)],
                       touching=gap == 0.0)

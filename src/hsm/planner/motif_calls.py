"""Rule-based motif-library calls for a group of objects (the offline answer to the ``motif_call`` step).

Given the group's motif type and its objects (label, amount, size), write one
call of the motif library, e.g. ``surround(center="dining_table", item="chair",
count=6, clearance=0.05)``. The text is never executed: the pipeline parses it
with :func:`hsm.motifs.calls.parse_call`, which checks it against the motif's
typed signature, exactly as it checks a model's answer.
"""

from __future__ import annotations

import math

from .. import categories as cats
from .. import knowledge
from ..relations import Rel, Side, info, opposite
from .schema import ArrangementSpec, MotifObject, MotifRelation


def is_seat(name: str) -> bool:
    """Something people sit on (the knowledge base's ``seat`` role, of the category or an ancestor)."""
    c, _ = cats.lookup(name)
    kb = knowledge.current()
    return c is not None and kb.has_role(c.name, "seat")


def _footprint(o: MotifObject) -> float:
    d = o.dimensions or (cats.lookup(o.name)[0].dims if cats.lookup(o.name)[0] else (0.3, 0.3, 0.3))
    return d[0] * d[2]


def _dims(o: MotifObject) -> tuple[float, float, float]:
    if o.dimensions:
        return o.dimensions
    c, _ = cats.lookup(o.name)
    return c.dims if c else (0.5, 0.5, 0.5)


AISLE_EVERY = 8
"""Rows of seats get an aisle after every this many seats."""
SHELF_RUN = 5
"""Shelving units (and other furniture used from the front) stand end to end in runs of at most this many,
with a cross aisle between runs."""
AISLE = 1.2
"""Free width (m) of an aisle between blocks of seats and between rows of shelving: a 0.8 m walkway with room
to spare."""
UNIT_GAP = 1.2
"""Free gap (m) between repeated units of a grid (tables with their chairs, desks with theirs): a walkway."""
SEAT_ROW_GAP = 0.45
"""Free gap (m) between rows of seats (leg room)."""
ROW_MAX = 12
"""More copies than this in one arrangement form a grid, not a single row."""
FRONT_ROW_GAP = 1.5
"""Free distance (m) between a lectern, stage or screen and the first row of the seats facing it."""
FRONT_USED = ("storage", "retail_fixture", "display_surface", "appliance", "counter", "table_like")
"""Knowledge-base tags and roles of furniture used from its front: in rows, an aisle in front of every row."""


LANE = 1.0
"""Free width (m) of the lane between counters in a row (checkouts): a walker passes."""


def _lanes(name: str) -> bool:
    """Counters people pass between when there are several (checkouts, tills)."""
    c, _ = cats.lookup(name)
    kb = knowledge.current()
    return c is not None and c.kind == "floor" and c.name in kb and kb.has_role(c.name, "counter")


def front_used(name: str) -> bool:
    """Floor furniture people use from its front (shelving, displays, appliances, counters, desks)."""
    c, _ = cats.lookup(name)
    if c is None or c.kind != "floor":
        return False
    kb = knowledge.current()
    return bool(set(c.tags) & set(FRONT_USED)) or any(kb.has_role(c.name, r) for r in FRONT_USED if c.name in kb)


def grid_shape(n: int, spec: ArrangementSpec | None = None, aspect: float = 1.6) -> tuple[int, int]:
    """``(rows, cols)`` for ``n`` copies: the text's rows or columns, else about ``aspect`` times as wide as deep
    (an exact rows × cols when one is close to that, so that no row is short)."""
    rows = spec.rows if spec is not None and spec.rows else None
    cols = spec.cols if spec is not None and spec.cols else None
    if rows and cols and rows * cols >= n:
        return rows, cols
    if rows:
        return rows, min(50, math.ceil(n / rows))
    if cols:
        return min(50, math.ceil(n / cols)), cols
    rows = max(1, round(math.sqrt(n / aspect)))
    exact = [r for r in range(max(1, rows - 1), rows + 2) if n % r == 0 and n // r <= 50]
    if exact:
        rows = min(exact, key=lambda r: abs(n / r / r - aspect))
    cols = math.ceil(n / rows)
    while cols > 50:
        rows += 1
        cols = math.ceil(n / rows)
    return min(rows, 50), cols


def grid_layout(n: int, dims: tuple[float, float, float], seat: bool = False, unit: bool = False,
                spec: ArrangementSpec | None = None, front: bool = False
                ) -> tuple[int, int, float, float, list[str] | None, int]:
    """Rows, columns, gaps (x, z), the mask (``None``: every cell) and the columns between aisles (0: none) of a
    grid of ``n`` copies.

    Seats get leg room between rows and an aisle of :data:`AISLE` after every :data:`AISLE_EVERY` seats;
    furniture used from the front (``front``: shelving, displays) stands in runs of :data:`SHELF_RUN` with an
    aisle in front of every row and between runs; repeated units (a table with its chairs) get a walkway of
    :data:`UNIT_GAP` all round; the last row may be short.
    """
    rows, cols = grid_shape(n, spec, aspect=1.0 if unit else 1.6)
    every = 0
    if unit:
        gx, gz = UNIT_GAP, UNIT_GAP
    elif seat:
        gx, gz = 0.05, SEAT_ROW_GAP
        every = _blocks(cols, AISLE_EVERY)
    elif front:
        gx, gz = 0.05, AISLE
        every = _blocks(cols, SHELF_RUN)
    else:
        gx, gz = 0.1, 0.1
    if rows * cols == n:
        return rows, cols, gx, gz, None, every
    left = n
    mask = []
    for _ in range(rows):
        k = min(cols, left)
        mask.append("#" * k + "." * (cols - k))
        left -= k
    return rows, cols, gx, gz, mask, every


def _blocks(cols: int, most: int) -> int:
    """Columns per block when ``cols`` columns are split into blocks of at most ``most`` as even as can be
    (0: one block, no aisle)."""
    if cols <= most:
        return 0
    return math.ceil(cols / math.ceil(cols / most))


def grid_extent(n: int, dims: tuple[float, float, float], seat: bool = False, unit: bool = False,
                spec: ArrangementSpec | None = None, front: bool = False) -> tuple[float, float]:
    """Width and depth (m) of the grid :func:`grid_layout` gives ``n`` copies of an object of ``dims``."""
    rows, cols, gx, gz, _, every = grid_layout(n, dims, seat, unit, spec, front)
    aisles = (cols - 1) // every if every else 0
    return cols * (dims[0] + gx) - gx + aisles * (AISLE - gx), rows * (dims[2] + gz) - gz


def grid_call(obj: str, n: int, dims: tuple[float, float, float], seat: bool = False, unit: bool = False,
              spec: ArrangementSpec | None = None, front: bool = False) -> str:
    """A ``grid`` call of ``n`` copies of ``obj`` (a label in quotes, or a nested call)."""
    rows, cols, gx, gz, mask, every = grid_layout(n, dims, seat, unit, spec, front)
    m = f", mask={mask!r}".replace("'", '"') if mask else ""
    a = f", aisle_every={every}, aisle={AISLE}" if every else ""
    return f"grid(obj={obj}, rows={rows}, cols={cols}, spacing_x={gx}, spacing_z={gz}{m}{a})"


def _repeated(motif_type: str, objects: list[MotifObject], rels: list) -> str | None:
    """A group whose anchor comes in several copies, each with the same companions ("25 tables with four
    chairs each", "30 desks each with a chair"): one unit built once, repeated in a grid with walkways."""
    anchor = max(objects, key=lambda o: (_footprint(o), -objects.index(o)))
    n = anchor.amount
    if n < 2 or any(o.amount % n for o in objects):
        return None
    unit = [o.model_copy(update={"amount": o.amount // n, "arrangement": None}) for o in objects]
    seats = [o for o in unit if is_seat(o.name)]
    if len(unit) == 2 and len(seats) == 1 and seats[0].amount == 1 and not is_seat(anchor.name):
        # a seat at a desk: the seat first, the desk in front of it facing it, so the unit looks ahead (+Z)
        call = f'in_front_of(primary="{seats[0].name}", secondary="{anchor.name}", gap=0.05, face_primary=True)'
    else:
        call = compose_call(motif_type, unit, relations=rels)
    spec = anchor.arrangement or next((o.arrangement for o in objects if o.arrangement is not None), None)
    return grid_call(call, n, _dims(anchor), unit=True, spec=spec)


def _many(o: MotifObject) -> bool:
    """Copies that form a grid: the text says so, or too many floor objects for one row (books stay in rows)."""
    if o.amount < 2:
        return False
    if o.arrangement is not None and o.arrangement.kind == "grid":
        return True
    c, _ = cats.lookup(o.name)
    return o.amount > ROW_MAX and c is not None and c.kind == "floor"


def _unit(o: MotifObject) -> str:
    if o.amount == 1:
        return f'"{o.name}"'
    if _many(o):
        return grid_call(f'"{o.name}"', o.amount, _dims(o), seat=is_seat(o.name), spec=o.arrangement,
                         front=front_used(o.name))
    return f'row(obj="{o.name}", count={o.amount}, spacing=0.05)'


def side_between(relations: list[MotifRelation], subject: str, reference: str) -> Side | None:
    """The side of ``reference`` that ``subject`` is on by the stated left/right relations, if any.

    "The nightstand to the left of the bed" puts it on the bed's left; "the bed to the right of the
    nightstand" too, for objects facing the same way (one motif).
    """
    for r in relations:
        side = info(r.relation).side
        if side is not None and r.relation in (Rel.LEFT_OF, Rel.RIGHT_OF):
            if (r.subject, r.target) == (subject, reference):
                return side
            if (r.subject, r.target) == (reference, subject):
                return opposite(side)
    return None


def compose_call(motif_type: str, objects: list[MotifObject], wall: bool = False,
                 spacing: float | None = None, relations: list[MotifRelation] | None = None) -> str:
    """Motif-library call text for a group; ``spacing`` (m) overrides the gap of a one-type row.

    The object names are the labels the call uses; the anchor of a multi-type group is its largest
    single piece (a table, a bed, a desk), and further types are added ``next_to`` it, on the side the
    group's ``relations`` state (left and right as seen facing the anchor's front).
    """
    rels = list(relations or [])
    if not objects:
        raise ValueError("a motif group needs at least one object")
    if len(objects) == 1:
        o = objects[0]
        if wall:
            if o.amount == 1:
                return f'wall_horizontal_row(obj="{o.name}", count=1)'
            if motif_type == "wall_vertical_column":
                return f'wall_vertical_column(obj="{o.name}", count={o.amount}, spacing=0.1)'
            if motif_type == "wall_grid" and o.amount >= 4 and o.amount % 2 == 0:
                return f'wall_grid(obj="{o.name}", rows=2, cols={o.amount // 2})'
            return f'wall_horizontal_row(obj="{o.name}", count={o.amount}, spacing=0.15)'
        if motif_type in ("stack", "pile", "pyramid"):
            return f'{motif_type}(obj="{o.name}", count={o.amount})'
        if (motif_type == "grid" or (motif_type != "row" and _many(o))) and o.amount >= 2:
            return grid_call(f'"{o.name}"', o.amount, _dims(o), seat=is_seat(o.name), spec=o.arrangement,
                             front=front_used(o.name))
        gap = spacing if spacing is not None else LANE if _lanes(o.name) else 0.1
        return f'row(obj="{o.name}", count={o.amount}, spacing={gap})'
    repeated = _repeated(motif_type, objects, rels)
    if repeated is not None:
        return repeated
    singles = [o for o in objects if o.amount == 1] or objects
    anchor = max(singles, key=lambda o: (_footprint(o), -objects.index(o)))
    others = [o for o in objects if o is not anchor]
    first, rest = others[0], others[1:]
    a = _unit(anchor)
    if motif_type in ("surround", "rectangular_perimeter") and anchor.amount == 1:
        call = f'{motif_type}(center={a}, item="{first.name}", count={first.amount}, clearance=0.05)'
    elif motif_type == "bed_setup" and anchor.amount == 1 and first.amount <= 2:
        side = side_between(rels, first.name, anchor.name) if first.amount == 1 else None
        which = f', which="{side.value}"' if side is not None else ""
        call = f'bed_setup(bed={a}, side="{first.name}", count={first.amount}{which}, gap=0.05)'
    elif motif_type == "on_each_side" and first.amount == 2:
        call = f'on_each_side(primary={a}, secondary="{first.name}", gap=0.05)'
    elif is_seat(first.name) and not is_seat(anchor.name):
        # seats at a desk or table: in front of it, facing it; rows of seats facing a lectern leave room before it
        gap = FRONT_ROW_GAP if _many(first) else 0.05
        call = f'in_front_of(primary={a}, secondary={_unit(first)}, gap={gap}, face_primary=True)'
    elif motif_type == "face_to_face":
        call = f'face_to_face(primary={a}, secondary={_unit(first)}, gap=1.0)'
    elif any(r.subject == first.name and r.target == anchor.name and r.relation == Rel.BEHIND for r in rels):
        call = f'in_front_of(primary={_unit(first)}, secondary={a}, gap=0.3)'
    elif motif_type == "in_front_of" or (is_seat(anchor.name) and "table" in first.name):
        call = f'in_front_of(primary={a}, secondary={_unit(first)}, gap=0.4)'
    else:
        call = _beside(a, first, anchor.name, rels, motif_type)
    for o in rest:
        call = _beside(call, o, anchor.name, rels, "next_to")
    return call


def _beside(primary: str, o: MotifObject, anchor: str, rels: list[MotifRelation], motif_type: str) -> str:
    """``o`` added to ``primary``: in front of it when a relation says so ("a bench at the foot of the bed"),
    one on each side ("a lamp on each side of the sofa"), else beside it on the side the relations give (a
    ``left_of`` group: the left), else on the right."""
    said = {r.relation for r in rels if r.subject == o.name and r.target == anchor}
    if Rel.IN_FRONT_OF in said:
        face = ", face_primary=True" if is_seat(o.name) else ""
        return f'in_front_of(primary={primary}, secondary={_unit(o)}, gap=0.3{face})'
    if said & {Rel.SIDE_OF, Rel.ON_EACH_SIDE} and o.amount == 2:
        return f'on_each_side(primary={primary}, secondary="{o.name}", gap=0.1)'
    side = side_between(rels, o.name, anchor) or (Side.LEFT if motif_type == "left_of" else None)
    if side is None:
        return f'next_to(primary={primary}, secondary={_unit(o)}, gap=0.1)'
    return f'next_to(primary={primary}, secondary={_unit(o)}, side="{side.value}", gap=0.1)'

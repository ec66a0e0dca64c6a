"""Rule-based motif-library calls for a group of objects (the offline answer to the ``motif_call`` step).

Given the group's motif type and its objects (label, amount, size), write one
call of the motif library, e.g. ``surround(center="dining_table", item="chair",
count=6, clearance=0.05)``. The text is never executed: the pipeline parses it
with :func:`hsm.motifs.calls.parse_call`, which checks it against the motif's
typed signature, exactly as it checks a model's answer.
"""

from __future__ import annotations

from .. import categories as cats
from ..relations import Rel, Side, info, opposite
from .schema import MotifObject, MotifRelation

SEAT_ROOTS = ("chair", "stool", "sofa", "bench")


def is_seat(name: str) -> bool:
    """A chair, stool, sofa or bench (or a kind of one)."""
    c, _ = cats.lookup(name)
    seen = set()
    while c is not None and c.name not in seen:
        if c.name in SEAT_ROOTS:
            return True
        seen.add(c.name)
        c = cats.get(c.parent) if c.parent else None
    return False


def _footprint(o: MotifObject) -> float:
    d = o.dimensions or (cats.lookup(o.name)[0].dims if cats.lookup(o.name)[0] else (0.3, 0.3, 0.3))
    return d[0] * d[2]


def _unit(o: MotifObject) -> str:
    return f'"{o.name}"' if o.amount == 1 else f'row(obj="{o.name}", count={o.amount}, spacing=0.05)'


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
        if motif_type == "grid" and o.amount >= 4:
            cols = int(round(o.amount ** 0.5))
            if o.amount % cols == 0:
                return f'grid(obj="{o.name}", rows={o.amount // cols}, cols={cols}, spacing_x=0.1, spacing_z=0.1)'
        return f'row(obj="{o.name}", count={o.amount}, spacing={0.1 if spacing is None else spacing})'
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
        # seats at a desk or table: in front of it, facing it
        call = f'in_front_of(primary={a}, secondary={_unit(first)}, gap=0.05, face_primary=True)'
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

"""From a planner's motif group to a built scene motif.

The planner groups the objects of a region into arrangements (``motif_type`` +
member requirements). This module turns one group into a call of the motif
library (text such as ``surround(center="dining_table", item="chair", count=6)``),
which :func:`hsm.motifs.calls.parse_call` validates against the motif's typed
signature before :class:`hsm.motifs.build.Builder` builds it. Nothing is ever
executed. When a call cannot be built, the group falls back to its members
placed one by one, and the reason is returned so the caller can report it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .. import categories as cats
from ..assets import AssetLibrary
from ..motifs.arrangement import Arrangement
from ..motifs.build import Builder, ObjectSpec
from ..motifs.calls import MotifCallError, parse_call
from ..planner.schema import ObjectRequirement
from .state import LeafInfo

TOUCHING_TOPS = ("stack", "pile", "pyramid")


@dataclass
class Member:
    """One requirement in a group, with how many of it the group holds."""

    req: ObjectRequirement
    amount: int
    label: str = ""


@dataclass
class BuiltMotif:
    arrangement: Arrangement
    info: dict[str, LeafInfo]
    call: str
    members: list[Member]
    substitutions: list = field(default_factory=list)
    """Assets that stand in for a name the library lacks (recorded in the scene report when placed)."""


def _is_seat(name: str) -> bool:
    c, _ = cats.lookup(name)
    seen = set()
    while c is not None and c.name not in seen:
        if c.name in ("chair", "stool", "sofa", "bench"):
            return True
        seen.add(c.name)
        c = cats.get(c.parent) if c.parent else None
    return False


def _footprint(m: Member) -> float:
    return m.req.dimensions[0] * m.req.dimensions[2]


def label_members(members: list[Member]) -> None:
    """Give members labels unique in the group (the category, then ``<category> b``, ``c``, ...)."""
    used: dict[str, int] = {}
    for m in members:
        base = m.req.name
        k = used.get(base, 0)
        used[base] = k + 1
        m.label = base if k == 0 else f"{base}_{chr(ord('a') + k)}"


def _unit(m: Member, kind: str = "row") -> str:
    """A call (or bare label) for ``amount`` copies of one member."""
    if m.amount == 1:
        return f'"{m.label}"'
    if kind in ("wall_horizontal_row", "wall_grid"):
        return f'wall_horizontal_row(obj="{m.label}", count={m.amount}, spacing=0.15)'
    return f'row(obj="{m.label}", count={m.amount}, spacing=0.05)'


def compose_call(motif_type: str, members: list[Member], wall: bool = False, spacing: float | None = None) -> str:
    """Motif-library call text for a group (deterministic, rule-based); ``spacing`` (m) overrides the gap
    between the members of a one-type row."""
    if not members:
        raise ValueError("a motif group needs at least one member")
    label_members(members)
    if len(members) == 1:
        m = members[0]
        if wall:
            if m.amount == 1:
                return f'wall_horizontal_row(obj="{m.label}", count=1)'
            if motif_type == "wall_vertical_column":
                return f'wall_vertical_column(obj="{m.label}", count={m.amount}, spacing=0.1)'
            if motif_type == "wall_grid" and m.amount >= 4:
                cols = (m.amount + 1) // 2
                if 2 * cols == m.amount:
                    return f'wall_grid(obj="{m.label}", rows=2, cols={cols})'
            return f'wall_horizontal_row(obj="{m.label}", count={m.amount}, spacing=0.15)'
        if motif_type in ("stack", "pile", "pyramid"):
            return f'{motif_type}(obj="{m.label}", count={m.amount})'
        if motif_type == "grid" and m.amount >= 4:
            cols = int(round(m.amount ** 0.5))
            if m.amount % cols == 0:
                return f'grid(obj="{m.label}", rows={m.amount // cols}, cols={cols}, spacing_x=0.1, spacing_z=0.1)'
        return f'row(obj="{m.label}", count={m.amount}, spacing={0.1 if spacing is None else spacing})'
    # the anchor: the largest single piece (a table, a bed, a sofa, a desk)
    singles = [m for m in members if m.amount == 1] or members
    anchor = max(singles, key=lambda m: (_footprint(m), -members.index(m)))
    others = [m for m in members if m is not anchor]
    first, rest = others[0], others[1:]
    a = f'"{anchor.label}"' if anchor.amount == 1 else _unit(anchor)
    if motif_type in ("surround", "rectangular_perimeter") and anchor.amount == 1:
        call = f'{motif_type}(center={a}, item="{first.label}", count={first.amount}, clearance=0.05)'
    elif motif_type == "bed_setup" and anchor.amount == 1 and first.amount <= 2:
        call = f'bed_setup(bed={a}, side="{first.label}", count={first.amount}, gap=0.05)'
    elif motif_type == "on_each_side" and first.amount == 2:
        call = f'on_each_side(primary={a}, secondary="{first.label}", gap=0.05)'
    elif _is_seat(first.req.name) and not _is_seat(anchor.req.name):
        # seats at a desk or table: in front of it, facing it
        call = f'in_front_of(primary={a}, secondary={_unit(first)}, gap=0.05, face_primary=true)'
    elif motif_type == "face_to_face":
        call = f'face_to_face(primary={a}, secondary={_unit(first)}, gap=1.0)'
    elif motif_type == "in_front_of" or (_is_seat(anchor.req.name) and "table" in first.req.name):
        call = f'in_front_of(primary={a}, secondary={_unit(first)}, gap=0.4)'
    elif motif_type == "left_of":
        call = f'left_of(primary={a}, secondary={_unit(first)}, gap=0.1)'
    else:
        call = f'next_to(primary={a}, secondary={_unit(first)}, gap=0.1)'
    for m in rest:
        call = f'next_to(primary={call}, secondary={_unit(m)}, gap=0.1)'
    return call.replace("=true", "=True")


def build_group(motif_type: str, members: list[Member], assets: AssetLibrary, seed: int,
                wall: bool = False, description: str = "", spacing: float | None = None
                ) -> tuple[list[BuiltMotif], str | None]:
    """Build a group as one motif, or, when that fails, each member on its own.

    Returns the built motifs and the reason for a fallback (``None`` when the group was built whole).
    """
    call = compose_call(motif_type, members, wall, spacing)
    try:
        return [_build(call, members, assets, seed, description)], None
    except (MotifCallError, ValueError) as e:
        why = str(e).splitlines()[0]
    out = []
    for m in members:
        for _ in range(m.amount):
            single = [Member(m.req, 1)]
            out.append(_build(compose_call("single", single, wall), single, assets, seed, m.req.description))
    return out, why


def _build(call: str, members: list[Member], assets: AssetLibrary, seed: int, description: str) -> BuiltMotif:
    specs = {m.label: ObjectSpec(m.label, tuple(m.req.dimensions), m.req.description or m.req.name.replace("_", " "),
                                 tuple(m.req.attributes)) for m in members}
    parsed = parse_call(call, list(specs))
    builder = Builder(specs, assets=assets, seed=seed)
    arr = builder.build(parsed)
    if len(members) == 1 and members[0].amount == 1:
        arr.motif = "single"
    arr.description = description or arr.description
    info = {m.label: LeafInfo(m.req.id, m.req.description, list(m.req.attributes)) for m in members}
    return BuiltMotif(arr, info, call, members, list(builder.report.substitutions))

"""From a planner's motif group to a built scene motif.

The planner groups the objects of a region into arrangements (``motif_type`` +
member requirements) and, asked for each group (``motif_call``), writes a call
of the motif library (text such as ``surround(center="dining_table",
item="chair", count=6)``), which :func:`hsm.motifs.calls.parse_call` validates
against the motif's typed signature before :class:`hsm.motifs.build.Builder`
builds it. Nothing is ever executed. When a call cannot be built, the group falls back to its members
placed one by one, and the reason goes into the scene report.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..assets import AssetLibrary
from ..errors import HSMError
from ..motifs.arrangement import Arrangement
from ..motifs.build import Builder, ObjectSpec
from ..motifs.calls import parse_call
from ..planner.motif_calls import compose_call
from ..planner.schema import MOTIF_TYPES, MotifCallRequest, MotifObject, MotifRelation, ObjectRequirement, Relation
from .state import LeafInfo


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


def label_members(members: list[Member]) -> None:
    """Give members labels unique in the group (the category, then ``<category>_b``, ``_c``, ...)."""
    used: dict[str, int] = {}
    for m in members:
        base = m.req.name
        k = used.get(base, 0)
        used[base] = k + 1
        m.label = base if k == 0 else f"{base}_{chr(ord('a') + k)}"


def _member_relations(members: list[Member], relations: list[Relation]) -> list[MotifRelation]:
    """The plan's relations between two members of the group, by member label."""
    label: dict[int, str] = {}
    for m in members:
        label.setdefault(m.req.id, m.label)
    return [MotifRelation(subject=label[r.subject], relation=r.relation, target=label[r.target])
            for r in relations if r.target is not None and r.subject in label and r.target in label
            and r.subject != r.target]


def _request(motif_type: str, members: list[Member], wall: bool, description: str,
             spacing: float | None, relations: list[Relation] | None = None) -> MotifCallRequest:
    return MotifCallRequest(
        motif_type=motif_type if motif_type in MOTIF_TYPES else "single",
        description=description or ", ".join(f"{m.amount} {m.req.name}" for m in members),
        objects=[MotifObject(name=m.label, amount=m.amount, dimensions=tuple(m.req.dimensions),
                             arrangement=m.req.arrangement) for m in members],
        wall=wall, spacing=spacing, relations=_member_relations(members, relations or []))


def build_group(st, motif_type: str, members: list[Member], wall: bool = False, description: str = "",
                spacing: float | None = None, relations: list[Relation] | None = None) -> list[BuiltMotif]:
    """Build a group as one motif; when that fails, each kind of member as a motif of its own, and a kind that
    still fails copy by copy (said in the report).

    The planner writes the motif call (``motif_call`` step), told the plan's ``relations`` between
    the members ("the nightstand to the left of the bed"); the call is parsed and validated against
    the motif's typed signature before anything is built.
    """
    label_members(members)
    req = _request(motif_type, members, wall, description, spacing, relations)
    try:
        answer = st.planner.motif_call(req)
        call = answer.call or compose_call(req.motif_type, req.objects, wall, spacing, req.relations)
        return [_build(call, members, st.assets, st.seed, description)]
    except HSMError as e:  # a rejected call or planner step (MotifCallError, PlannerStepError); a bug propagates
        why = str(e).splitlines()[0]
    out = []
    if len(members) > 1:
        # a smaller group first: each type on its own, its copies still one motif (a grid of seats)
        st.report.warn(f"motif {req.motif_type} for {req.description!r} could not be built ({why}); "
                       f"each kind of object is a motif of its own")
        for m in members:
            one = [Member(m.req, m.amount)]
            label_members(one)
            try:
                call = compose_call("single", _request("single", one, wall, "", spacing).objects, wall, spacing)
                out.append(_build(call, one, st.assets, st.seed, m.req.description))
            except HSMError as e:
                out.extend(_singles(st, m, wall, str(e).splitlines()[0]))
        label_members(members)
        return out
    st.report.warn(f"motif {req.motif_type} for {req.description!r} could not be built ({why}); "
                   f"its objects are placed one by one")
    return _singles(st, members[0], wall)


def _singles(st, m: Member, wall: bool, why: str | None = None) -> list[BuiltMotif]:
    """Each copy of a member as a motif of its own."""
    if why is not None:
        st.report.warn(f"{m.amount} {m.req.name} could not be one motif ({why}); placed one by one")
    out = []
    for _ in range(m.amount):
        single = [Member(m.req, 1)]
        label_members(single)
        call = compose_call("single", _request("single", single, wall, "", None).objects, wall)
        out.append(_build(call, single, st.assets, st.seed, m.req.description))
    return out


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

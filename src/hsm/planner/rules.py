"""Offline rule planner (the default): answers every typed planner request without a model.

Text understanding lives in :mod:`hsm.planner.parse`; this module adds the rule answers of the
other steps: room sizing, motif grouping and hierarchy by relation phrases ("chairs around a round
table" -> ``surround``, "a stack of books" -> ``stack``, "nightstands on each side of the bed" ->
``bed_setup``), motif call arguments, wall-aligned layout of motifs with functional zones and facing
relations, room-type priors for extra objects, and small-object hosts, distribution and placement.
"""

from __future__ import annotations

import math
import re

import numpy as np

from .. import categories as cats
from .. import knowledge
from ..relations import Rel
from ..room import Room
from .motif_calls import front_used, grid_extent, is_seat
from .parse import parse, room_type_of
from .roomfit import fit_rectangle, l_proposal, proposal_to_room, rectangle_proposal
from .schema import (
    Arrangement,
    DecomposedObject,
    DescribeRoomRequest,
    ExtraObjects,
    ExtraObjectsRequest,
    FunctionalZone,
    HostChoice,
    MotifBox,
    MotifCall,
    MotifCallRequest,
    MotifGrouping,
    MotifGroupingRequest,
    MotifHierarchy,
    MotifHierarchyRequest,
    MotifNodeSpec,
    MotifPlacement,
    MotifValidation,
    MotifValidationRequest,
    ObjectRef,
    ObjectRequirement,
    PlacementRequest,
    PlacementResponse,
    RequirementPlan,
    RoomBoundaryRequest,
    RoomDescription,
    RoomProposal,
    RoomTypeRequest,
    RoomTypeResponse,
    SmallDistribution,
    SmallDistributionRequest,
    SmallHosts,
    SmallHostsRequest,
    SmallPlacement,
    SmallPlacementRequest,
    SmallPlacementResponse,
    SurfaceAssignment,
)

WALL_MOTIFS = {"row": "wall_horizontal_row", "grid": "wall_grid", "wall_vertical_column": "wall_vertical_column"}
_PAIR_MOTIF: dict[Rel, str] = {
    Rel.SURROUND: "surround", Rel.SIDE_OF: "on_each_side", Rel.ON_EACH_SIDE: "on_each_side",
    Rel.FACE_TO: "face_to_face", Rel.IN_FRONT_OF: "in_front_of", Rel.BEHIND: "in_front_of", Rel.NEXT_TO: "next_to",
    # the side goes into the call (next_to(side=...), bed_setup(which=...)) from the group's relations
    Rel.LEFT_OF: "next_to", Rel.RIGHT_OF: "next_to", Rel.ON_TOP: "on_top", Rel.MIDDLE_OF: "next_to",
    Rel.BETWEEN: "next_to", Rel.UNDER: "on_top",
}
"""The motif program that realises a relation between two objects grouped into one motif."""
_GROUPING_RELATIONS = frozenset(_PAIR_MOTIF) - {Rel.UNDER}


def _implicit_motif(anchor: str, companion: str) -> str | None:
    """The motif an anchor and a companion form when the text states no relation between them
    (nightstands beside the bed, chairs at the table): the anchor's knowledge-base companions, whose
    category is the companion's or one of its ancestors."""
    kb = knowledge.current()
    if anchor not in kb or companion not in kb:
        return None
    chain = kb.ancestors(companion)
    for a in kb.ancestors(anchor):
        for c in kb.object(a).companions:
            if c.motif is not None and c.category in chain:
                return c.motif
    return None


def _own_group_anchors(objs: dict[int, ObjectRequirement], comp: int) -> set[int] | None:
    """The objects that anchor the most specific functional group ``objs[comp]`` is a member of, among the groups
    one of whose anchors the room holds (an armchair's is the sofa's conversation group before the dining table's
    seats); ``None`` when no group of it is anchored here."""
    kb = knowledge.current()
    name = objs[comp].name
    if name not in kb:
        return None
    for g in kb.groups_with_member(name):
        present = {i for i, o in objs.items() if i != comp and kb.anchors(g, o.name)}
        if present:
            return present
    return None


def _category(name: str):
    c, _ = cats.lookup(name)
    return c


class RulePlanner:
    """Offline planner: the spaCy parser plus layout rules, all knowledge from :mod:`hsm.knowledge`."""

    name = "rules"

    # --- scene level ----------------------------------------------------------------------

    def room_type(self, req: RoomTypeRequest) -> RoomTypeResponse:
        return RoomTypeResponse(room_type=room_type_of(req.text))

    def decompose(self, text: str) -> RequirementPlan:
        """The text's requirements (:mod:`hsm.planner.parse`); text that names nothing is an input error."""
        return parse(text)

    def propose_room(self, req: RoomBoundaryRequest) -> RoomProposal:
        width, depth, height = fit_rectangle(req.text, req.plan)
        t = req.text.lower()
        if re.search(r"\bl-shaped (?:room|space|layout|floor ?plan|kitchen|living room|bedroom|office|area)\b", t):
            return l_proposal(width * 1.15, depth * 1.15, height)
        n_win = 0 if re.search(r"\b(windowless|no windows?|basement)\b", t) else \
            2 if re.search(r"\bwindows\b|\bbright\b|\bsunny\b", t) else 1
        return rectangle_proposal(width, depth, height, windows=n_win)

    def room_boundary(self, text: str, plan: RequirementPlan, seed: int) -> Room:
        prop = self.propose_room(RoomBoundaryRequest(text=text, room_type=plan.room_type, plan=plan, seed=seed))
        return proposal_to_room(prop, plan.room_type)

    def describe_room(self, req: DescribeRoomRequest) -> RoomDescription:
        v = np.asarray(req.room_vertices, dtype=float)
        w, d = float(np.ptp(v[:, 0])), float(np.ptp(v[:, 1]))
        zones = [FunctionalZone(name=z.name, location=z.location) for z in _zones(req.room_type)]
        text = (f"A {req.room_type} of about {w:.2f} × {d:.2f} m ({len(v)} walls) with the door at "
                f"{list(req.door_location) if req.door_location else 'an unknown place'} and "
                f"{len(req.window_locations)} window(s). Zones: "
                + "; ".join(f"{z.name} {z.location}" for z in zones) + ".")
        return RoomDescription(description=text, zones=zones)

    # --- furniture level ---------------------------------------------------------------------

    def group_motifs(self, req: MotifGroupingRequest) -> MotifGrouping:
        objs = {o.id: o for o in req.objects}
        parent = {i: i for i in objs}

        def find(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        typed: dict[int, str] = {}
        for r in req.relations:
            if r.relation not in _GROUPING_RELATIONS or r.target is None:
                continue
            if r.subject not in objs or r.target not in objs:
                continue
            if any(_is_flat(objs[k].name) for k in (r.subject, r.target)):
                continue  # rugs are always a motif of their own
            if r.relation == Rel.FACE_TO and not _seat_at_table(objs[r.subject], objs[r.target]):
                continue  # a sofa facing the TV across the room: a layout relation, not one motif
            a, b = find(r.subject), find(r.target)
            if a != b:
                parent[a] = b
            typed.setdefault(r.target, _pair_motif(r.relation, objs[r.target], objs[r.subject]))
            typed.setdefault(r.subject, typed[r.target])
        # implicit functional groups the text leaves unsaid: nightstands beside the bed, chairs at the
        # table, the chair at the desk, the coffee table in front of the sofa
        linked = {i for r in req.relations if r.relation in _GROUPING_RELATIONS and r.target in objs
                  and r.subject in objs for i in (r.subject, r.target)}
        for comp in sorted(objs):
            if comp in linked:
                continue
            own = _own_group_anchors(objs, comp)
            for anchor in sorted(objs):
                if objs[anchor].amount != 1 or find(anchor) == find(comp) or anchor == comp:
                    continue
                if own is not None and anchor not in own:
                    continue  # its own functional group's anchor stands here (armchairs with the sofa, not the table)
                found = _implicit_motif(objs[anchor].name, objs[comp].name)
                if found is None or (found == "bed_setup" and objs[comp].amount > 2):
                    continue
                mtype = found
                parent[find(comp)] = find(anchor)
                if mtype == "surround":
                    round_ = any(a in ("round", "circular", "oval") for a in objs[anchor].attributes)
                    mtype = "surround" if round_ else "rectangular_perimeter"
                typed.setdefault(anchor, mtype)
                typed.setdefault(comp, mtype)
                linked.add(comp)
                break
        groups: dict[int, list[int]] = {}
        for i in objs:
            groups.setdefault(find(i), []).append(i)
        arrangements = []
        for root, members in sorted(groups.items(), key=lambda kv: min(kv[1])):
            members.sort()
            main = max(members, key=lambda i: objs[i].dimensions[0] * objs[i].dimensions[2])
            if len(members) == 1:
                o = objs[main]
                mtype = _single_motif(o, req.region)
            else:
                mtype = typed.get(main) or typed.get(members[0]) or "next_to"
            arrangements.append(Arrangement(
                id="_".join(objs[i].name for i in members)[:60] + f"_{root}",
                area_name=objs[main].name, description=_describe(members, objs, mtype),
                furniture=[ObjectRef(id=i, amount=objs[i].amount) for i in members],
                total_footprint=_footprint(members, objs, mtype), clearance=0.6 if req.region == "floor" else 0.02,
                motif_type=mtype, rationale="objects linked by explicit relations" if len(members) > 1 else
                "a single object type"))
        return MotifGrouping(arrangements=arrangements)

    def motif_hierarchy(self, req: MotifHierarchyRequest) -> MotifHierarchy:
        desc = req.description.lower()
        objs = list(req.objects)
        if len(objs) == 1:
            node = MotifNodeSpec(motif_type=_phrase_motif(desc, 1, objs[0].amount, objs[0].name),
                                 description=req.description, objects=objs)
            return MotifHierarchy(primary=node, composition=node, reason="one object type")
        primary_objs = objs[:2]
        ptype = _phrase_motif(desc, 2, sum(o.amount for o in primary_objs))
        if ptype in ("stack", "pile", "row", "grid", "pyramid"):
            ptype = "on_top" if "on top" in desc or " on " in desc else "next_to"
        primary = MotifNodeSpec(motif_type=ptype, description=f"{primary_objs[0].name} and {primary_objs[1].name}",
                                objects=primary_objs)
        remaining = [MotifNodeSpec(motif_type=_phrase_motif(desc, 1, o.amount, o.name) if o.amount > 1
                                   else "single",
                                   description=o.name, objects=[o]) for o in objs[2:]]
        if not remaining:
            return MotifHierarchy(primary=primary, composition=primary, reason="two object types")
        comp = MotifNodeSpec(motif_type="next_to", description=req.description, children=[primary, *remaining])
        return MotifHierarchy(primary=primary, remaining=remaining, composition=comp,
                              reason=f"{len(objs)} object types: one primary pair and {len(remaining)} more")

    def motif_call(self, req: MotifCallRequest) -> MotifCall:
        o = req.objects
        dims = [x.dimensions or (0.3, 0.3, 0.3) for x in o]
        t = req.motif_type
        args: dict = {"objects": [x.name for x in o], "counts": [float(x.amount) for x in o]}
        if t in ("stack", "pile", "pyramid"):
            args.update(object=o[0].name, count=o[0].amount, spacing=round(dims[0][1], 3))
        elif t in ("row", "wall_horizontal_row", "wall_vertical_column"):
            args.update(object=o[0].name, count=o[0].amount, spacing=round((dims[0][1] if "vertical" in t
                                                                             else dims[0][0]) + 0.05, 3))
        elif t in ("grid", "wall_grid"):
            n = o[0].amount
            cols = int(math.ceil(math.sqrt(n)))
            args.update(object=o[0].name, rows=int(math.ceil(n / cols)), columns=cols,
                        spacing=[round(dims[0][0] + 0.1, 3), round(dims[0][2] + 0.1, 3)])
        elif t in ("surround", "rectangular_perimeter", "bed_setup", "on_each_side") and len(o) >= 2:
            args.update(center=o[0].name, around=o[1].name, count=o[1].amount,
                        distance=round(max(dims[0][0], dims[0][2]) / 2 + dims[1][2] / 2 + 0.05, 3))
        elif len(o) >= 2:
            args.update(primary=o[0].name, secondary=o[1].name,
                        distance=round(dims[0][2] / 2 + dims[1][2] / 2 + 0.1, 3))
        from .motif_calls import compose_call

        return MotifCall(motif_type=t, arguments=args,
                         call=compose_call(t, list(o), wall=req.wall, spacing=req.spacing, relations=req.relations))

    def validate_motif(self, req: MotifValidationRequest) -> MotifValidation:
        return MotifValidation(valid=True, checked=False,
                               reason="the offline rule planner cannot see images; only geometric checks apply")

    def place_motifs(self, req: PlacementRequest) -> PlacementResponse:
        return PlacementResponse(positions=layout_motifs(req))

    def extra_objects(self, req: ExtraObjectsRequest) -> ExtraObjects:
        have = {cats.lookup(n)[0].name if cats.lookup(n)[0] else n for n in req.existing}
        have |= _served(req.room_type, have)
        priors = room_priors(req.room_type)
        n_new = min(req.max_new, 3 if req.occupancy < 0.2 else 2 if req.occupancy < 0.35 else 1)
        out = []
        for name in priors:
            if name in have or len(out) >= n_new:
                continue
            c = cats.get(name)
            out.append(DecomposedObject(id=len(out), name=name, description=f"a {name.replace('_', ' ')}",
                                        dimensions=c.dims, amount=1))
        return ExtraObjects(objects=out)

    # --- small-object level ---------------------------------------------------------------------

    def small_hosts(self, req: SmallHostsRequest) -> SmallHosts:
        hosts = []
        for f in req.furniture:
            if not f.has_surface:
                continue
            c = _category(f.name)
            key = c.name if c else f.name
            if f.id in req.planned:
                hosts.append(HostChoice(id=f.id, suggestions=list(req.planned[f.id])))
            elif small_companions(key):
                hosts.append(HostChoice(id=f.id, suggestions=small_companions(key)))
        _room_small_objects(req, hosts)
        return SmallHosts(hosts=hosts)

    def distribute_small(self, req: SmallDistributionRequest) -> SmallDistribution:
        surfaces = sorted(req.surfaces, key=lambda s: (s.layer, s.surface))
        out = []
        for o in req.objects:
            fits = [s for s in surfaces if s.space_above >= o.dimensions[1] and s.width >= o.dimensions[0] * 0.9
                    and s.depth >= o.dimensions[2] * 0.9] or surfaces
            spread = _spreads(o.name) and len(fits) > 1
            if not spread:
                out.append(SurfaceAssignment(object_id=o.id, layer=fits[0].layer, surface=fits[0].surface,
                                             amount=o.amount))
                continue
            areas = np.array([s.width * s.depth for s in fits])
            share = np.floor(o.amount * areas / areas.sum()).astype(int)
            for k in np.argsort(-areas, kind="stable")[:o.amount - int(share.sum())]:
                share[k] += 1
            for s, n in zip(fits, share):
                if n > 0:
                    out.append(SurfaceAssignment(object_id=o.id, layer=s.layer, surface=s.surface, amount=int(n)))
        return SmallDistribution(assignments=out)

    def place_small(self, req: SmallPlacementRequest) -> SmallPlacementResponse:
        hw, hd = req.surface.width / 2, req.surface.depth / 2
        n = len(req.motifs)
        out = []
        seats = [p for _, p in req.surrounding]
        for k, m in enumerate(req.motifs):
            if seats and k < len(seats):
                sx, sz = seats[k]
                r = math.hypot(sx, sz) or 1.0
                x = float(np.clip(sx / r * hw * 0.6, -hw + m.extents[0] / 2, hw - m.extents[0] / 2))
                z = float(np.clip(sz / r * hd * 0.6, -hd + m.extents[2] / 2, hd - m.extents[2] / 2))
                out.append(SmallPlacement(id=m.id, position=(round(x, 3), round(z, 3)),
                                          facing=req.surrounding[k][0]))
                continue
            x = -hw + req.surface.width * (k + 0.5) / n
            x = float(np.clip(x, -hw + min(hw, m.extents[0] / 2), hw - min(hw, m.extents[0] / 2)))
            out.append(SmallPlacement(id=m.id, position=(round(x, 3), 0.0), angle=0.0))
        return SmallPlacementResponse(placements=out)


# --- helpers ---------------------------------------------------------------------------------------

def _zones(room_type: str) -> list:
    """The functional zones of a room type (knowledge base), else those of the default room type."""
    kb = knowledge.current()
    rt = kb.rooms.get(room_type) or kb.rooms.get(room_type_of(room_type))
    if rt is None or not rt.zones:
        rt = kb.rooms[kb.lexicon.default_room_type]
    return list(rt.zones)


def _served(room_type: str, have: set[str]) -> set[str]:
    """The room type's objects whose purpose one of ``have`` already serves (their ``alternatives``)."""
    kb = knowledge.current()
    rt = kb.rooms.get(room_type) or kb.rooms.get(room_type_of(room_type))
    if rt is None:
        return set()
    out = set()
    for ro in (*rt.essential, *rt.optional):
        if any(h == a or (h in kb and a in kb and kb.is_a(h, a)) for h in have for a in ro.alternatives):
            out.add(ro.category)
    return out


def room_priors(room_type: str) -> list[str]:
    """Floor furniture a room of this type usually holds, essential first, from the knowledge base."""
    kb = knowledge.current()
    rt = kb.rooms.get(room_type) or kb.rooms.get(room_type_of(room_type))
    if rt is None:
        return []
    out: list[str] = []
    for ro in (*rt.essential, *rt.optional):
        if ro.category in kb and kb.object(ro.category).kind == "floor" and ro.category not in out:
            out.append(ro.category)
    return out


def _room_small_objects(req: SmallHostsRequest, hosts: list[HostChoice]) -> None:
    """The room type's own small objects (a deli's cash register, a dental room's monitor), each on the first
    piece of furniture it usually stands on, unless the text already puts one somewhere."""
    kb = knowledge.current()
    rt = kb.rooms.get(req.room_type)
    if rt is None:
        return
    planned = {n for names in req.planned.values() for n in names}
    by_id = {h.id: h for h in hosts}
    for ro in [*rt.essential, *rt.optional]:
        name = ro.category
        if name not in kb or kb.object(name).kind != "small" or name in planned:
            continue
        for f in req.furniture:
            c = _category(f.name)
            if f.has_surface and c is not None and kb.stands_on(name, c.name):
                h = by_id.get(f.id)
                if h is None:
                    h = by_id[f.id] = HostChoice(id=f.id)
                    hosts.append(h)
                if name not in h.suggestions:
                    h.suggestions.append(name)
                break


def small_companions(name: str) -> list[str]:
    """Small objects that usually stand on furniture of this category (its knowledge-base companions)."""
    kb = knowledge.current()
    for a in kb.ancestors(name):
        found = [c.category for c in kb.object(a).companions
                 if c.motif is None and c.category in kb and kb.object(c.category).kind == "small"]
        if found:
            return found
    return []


def _seat_at_table(a: ObjectRequirement, b: ObjectRequirement) -> bool:
    return any(_has_role(x.name, "seat") for x in (a, b)) and any(_has_role(x.name, "table_like") for x in (a, b))


def _has_role(name: str, role: str) -> bool:
    kb = knowledge.current()
    c = _category(name)
    return c is not None and kb.has_role(c.name, role)


def _is_flat(name: str) -> bool:
    return cats.is_floor_covering(name)


def _pair_motif(relation: Rel, target: ObjectRequirement, subject: ObjectRequirement) -> str:
    if relation in (Rel.SIDE_OF, Rel.ON_EACH_SIDE, Rel.LEFT_OF, Rel.RIGHT_OF) and _has_role(target.name, "bed"):
        return "bed_setup"
    seats_at_table = relation == Rel.NEXT_TO and subject.amount >= 3 and _has_role(subject.name, "seat")
    if (relation in (Rel.SURROUND, Rel.SIDE_OF) or seats_at_table) and _has_role(target.name, "table_like"):
        # "a dining table with six chairs": the chairs go round it
        round_ = any(a in ("round", "circular", "oval") for a in target.attributes)
        return "surround" if round_ else "rectangular_perimeter"
    return _PAIR_MOTIF.get(relation, "next_to")


def _single_motif(o: ObjectRequirement, region: str) -> str:
    if o.amount == 1:
        return "single"
    arr = o.arrangement.kind if o.arrangement is not None else None
    if arr == "along_walls":
        return "single"  # each copy on its own, against a wall
    if arr in ("grid", "row") and o.kind != "wall" and not region.startswith("wall"):
        return arr
    mt = _phrase_motif(o.description.lower(), 1, o.amount, o.name)
    if region.startswith("wall") or o.kind == "wall":
        return WALL_MOTIFS.get(mt, "wall_horizontal_row")
    return mt


def _phrase_motif(desc: str, n_types: int, amount: int, name: str | None = None) -> str:
    """Motif named by the phrase ("a stack of", "around", "on each side"); for several copies of one type a row
    by default, a stack for the knowledge base's ``piled`` types (books, plates, towels)."""
    for phrase, motif in knowledge.current().lexicon.motif_phrases.items():
        if phrase in desc:
            single = motif in ("stack", "pile", "row", "grid", "pyramid", "wall_vertical_column")
            if (n_types == 1) == single:
                return motif
    if n_types == 1:
        if amount > 1 and name is not None and _has_role(name, "piled") and "row" not in desc:
            return "stack"
        return "row" if amount > 1 else "single"
    return "next_to"


def _spreads(name: str) -> bool:
    """Copies spread over several shelves (books, boxes, towels): the stackable role."""
    return _has_role(name, "stackable")


def _describe(members: list[int], objs: dict[int, ObjectRequirement], mtype: str) -> str:
    parts = [f"{objs[i].amount} {objs[i].name.replace('_', ' ')}" for i in members]
    return f"{mtype.replace('_', ' ')}: " + ", ".join(parts)


def _footprint(members: list[int], objs: dict[int, ObjectRequirement], mtype: str) -> tuple[float, float, float]:
    """Rough (w, h, d) m of a motif's bounding box before it is built."""
    main = max(members, key=lambda i: objs[i].dimensions[0] * objs[i].dimensions[2])
    w, h, d = objs[main].dimensions
    if len(members) == 1:
        n = objs[main].amount
        if mtype in ("stack", "pile", "pyramid"):
            return (w, min(20.0, h * n), d)
        if mtype in ("row", "wall_horizontal_row"):
            return (min(20.0, (w + 0.05) * n), h, d)
        if mtype in ("grid", "wall_grid"):
            o = objs[main]
            gw, gd = grid_extent(n, o.dimensions, seat=is_seat(o.name), spec=o.arrangement, front=front_used(o.name))
            return (min(30.0, gw), h, min(30.0, gd))
        return (w, h, d)
    W, D, H = w, d, h
    for i in members:
        if i == main:
            continue
        ow, oh, od = objs[i].dimensions
        H = max(H, oh)
        if mtype in ("surround", "rectangular_perimeter"):
            W, D = W + 2 * od, D + 2 * od
        elif mtype in ("bed_setup", "on_each_side", "next_to", "left_of"):
            W = W + ow * min(objs[i].amount, 2)
            D = max(D, od)
        else:
            D = D + od + 0.3
            W = max(W, ow * objs[i].amount)
    return (round(min(W, 20.0), 3), round(min(H, 20.0), 3), round(min(D, 20.0), 3))


def layout_motifs(req: PlacementRequest) -> list[MotifPlacement]:
    """Rule layout: wall motifs go to walls (longest first, away from the door), the rest spread inwards.

    Positions are motif bounding-box centres in room XZ; rotation turns the motif's front (+Z) into the room
    (wall motifs) or towards the motif it faces.
    """
    room = Room(vertices=list(req.room_vertices), height=3.0)
    walls = room.walls()
    door = np.asarray(req.door_location, dtype=float) if req.door_location is not None else None
    occupied: dict[int, list[tuple[float, float]]] = {w.index: [] for w in walls}
    order = sorted(range(len(req.motifs)), key=lambda k: (not req.motifs[k].against_wall,
                                                           req.motifs[k].in_front_of is not None,
                                                           req.motifs[k].under is not None,
                                                           -req.motifs[k].extents[0] * req.motifs[k].extents[2]))
    poly = room.polygon()
    c = poly.centroid
    centre = np.array([c.x, c.y])
    out: dict[str, MotifPlacement] = {}
    wall_of: dict[str, int] = {}
    free_slots = _interior_slots(room, sum(1 for m in req.motifs if not m.against_wall))
    slot = 0
    partners = {m.id: {x.id for x in req.motifs if x.facing == m.id} | ({m.facing} if m.facing else set())
                for m in req.motifs}
    for k in order:
        m = req.motifs[k]
        w_, _, d_ = m.extents
        if m.against_wall:
            best = None
            step = 0.25 if m.near_door else None  # by the door: every spot along the walls, the nearest wins
            for wall, u in ((wall, u) for wall in walls
                            for u in _free_spots(occupied[wall.index], wall.length, w_, every=step)):
                p = wall.point_at(u) + wall.inward * (d_ / 2 + 0.01)
                score = -0.5 * wall.length + 0.2 * abs(u - wall.length / 2)
                if door is not None and np.linalg.norm(p - door) < 1.0 + w_ / 2:
                    score += 5.0  # keep the door swing free
                elif door is not None and m.near_door:
                    score += float(np.linalg.norm(p - door))  # "by the door": the nearest free spot
                for other in partners[m.id]:
                    if other in wall_of:  # facing motifs go on opposite walls
                        score += 3.0 * (1.0 + float(wall.inward @ walls[wall_of[other]].inward)) / 2.0
                if best is None or score < best[0]:
                    best = (score, wall, u, p)
            if best is not None:
                _, wall, u, p = best
                occupied[wall.index].append((u - w_ / 2 - 0.05, u + w_ / 2 + 0.05))
                wall_of[m.id] = wall.index
                out[m.id] = MotifPlacement(id=m.id, position=(round(float(p[0]), 3), round(float(p[1]), 3)),
                                           rotation=round(wall.facing_yaw, 3), wall_alignment=True,
                                           wall_alignment_id=wall.index, ignore_collision=m.ignore_collision,
                                           rationale=f"against wall {wall.index}")
                continue
        anchored = _in_front(m, out, {x.id: x for x in req.motifs}, poly) or _under(m, out)
        if anchored is not None:
            out[m.id] = anchored
            continue
        if m.near_door and door is not None:
            # beside the door swing, a step into the room
            inward = centre - door
            p = door + inward / max(float(np.linalg.norm(inward)), 1e-9) * (1.3 + max(w_, d_) / 2)
        else:
            p = free_slots[slot % len(free_slots)] if free_slots else centre
            slot += 1
        out[m.id] = MotifPlacement(id=m.id, position=(round(float(p[0]), 3), round(float(p[1]), 3)), rotation=0.0,
                                   ignore_collision=m.ignore_collision, rationale="free-standing, spread inwards")
    # facing: turn a motif towards the one it faces
    for m in req.motifs:
        if m.facing and m.facing in out and m.id in out and not out[m.id].wall_alignment:
            a, b = np.asarray(out[m.id].position), np.asarray(out[m.facing].position)
            v = b - a
            if np.linalg.norm(v) > 1e-6:
                from ..conventions import yaw_from_front

                out[m.id] = out[m.id].model_copy(update={"rotation": round(yaw_from_front(float(v[0]), float(v[1])) % 360, 3)})
    return [out[m.id] for m in req.motifs]


FRONT_GAP = 0.45
"""Walking gap (m) between a motif and the one placed in front of it (sofa to coffee table)."""


def _in_front(m, placed: dict[str, MotifPlacement], boxes: dict, poly) -> MotifPlacement | None:
    """The placement of ``m`` in front of its anchor motif (same rotation), if the anchor is placed and it fits."""
    from shapely.geometry import Polygon as _Poly

    from ..conventions import footprint_corners, front_vector

    a = placed.get(m.in_front_of) if m.in_front_of else None
    if a is None:
        return None
    ad = boxes[m.in_front_of].extents[2]
    f = front_vector(a.rotation)
    fx, fz = float(f[0]), float(f[2])
    dist = ad / 2 + FRONT_GAP + m.extents[2] / 2
    p = (a.position[0] + fx * dist, a.position[1] + fz * dist)
    corners = footprint_corners(p, m.extents[0], m.extents[2], a.rotation)
    if not poly.buffer(1e-6).contains(_Poly(corners)):
        return None
    return MotifPlacement(id=m.id, position=(round(p[0], 3), round(p[1], 3)), rotation=round(a.rotation % 360, 3),
                          ignore_collision=m.ignore_collision, rationale=f"in front of {m.in_front_of}")


def _under(m, placed: dict[str, MotifPlacement]) -> MotifPlacement | None:
    """A flat motif centred under the motif it lies under, with the same rotation."""
    a = placed.get(m.under) if m.under else None
    if a is None:
        return None
    return MotifPlacement(id=m.id, position=a.position, rotation=a.rotation, ignore_collision=True,
                          rationale=f"under {m.under}")


def _free_spots(taken: list[tuple[float, float]], length: float, width: float, margin: float = 0.1,
                every: float | None = None) -> list[float]:
    """Candidate centres ``u`` (m along a wall) of free spans for ``width``: each span's point nearest the
    wall's middle, and its two ends (and with ``every``, points this far apart (m) between them)."""
    gaps, a = [], margin
    for t0, t1 in sorted(taken):
        gaps.append((a, t0))
        a = max(a, t1)
    gaps.append((a, length - margin))
    out: list[float] = []
    for g0, g1 in gaps:
        if g1 - g0 < width:
            continue
        lo, hi = g0 + width / 2, g1 - width / 2
        out.extend(dict.fromkeys([float(np.clip(length / 2, lo, hi)), lo, hi]))
        if every:
            out.extend(float(u) for u in np.arange(lo + every, hi, every))
    return out


def _interior_slots(room: Room, n: int) -> list[np.ndarray]:
    """``n`` interior points: the centroid first, then points on a ring around it."""
    if n <= 0:
        return []
    poly = room.polygon()
    c = poly.centroid
    centre = np.array([c.x, c.y]) if poly.contains(c) else np.array(poly.representative_point().coords[0])
    minx, minz, maxx, maxz = poly.bounds
    r = 0.25 * min(maxx - minx, maxz - minz)
    pts = [centre]
    for k in range(n - 1):
        a = 2 * math.pi * k / max(1, n - 1)
        pts.append(centre + r * np.array([math.cos(a), math.sin(a)]))
    return pts


def motif_boxes(plan: RequirementPlan, grouping: MotifGrouping) -> list[MotifBox]:
    """Placement boxes for floor motifs: wall alignment from relations or category defaults, ``facing`` and
    ``in_front_of`` from the plan's relations between motifs, ``ignore_collision`` for flat floor coverings."""
    owner: dict[int, str] = {}
    for a in grouping.arrangements:
        for f in a.furniture:
            owner.setdefault(f.id, a.id)
    objs = {o.id: o for o in plan.objects}
    boxes = []
    for a in grouping.arrangements:
        ids = [f.id for f in a.furniture if f.id in objs]
        rels = [r for r in plan.relations if r.subject in ids]
        wall = any(r.relation in (Rel.AGAINST_WALL, Rel.CORNER_OF_ROOM, Rel.NEXT_TO_WINDOW) for r in rels) or (
            not any(r.relation == Rel.MIDDLE_OF_ROOM for r in rels)
            and any((_category(objs[i].name) or object()).__dict__.get("against_wall", False) for i in ids
                    if a.motif_type not in ("surround", "rectangular_perimeter")))
        facing = next((owner.get(r.target) for r in rels if r.relation == Rel.FACE_TO and r.target in owner
                       and owner.get(r.target) != a.id), None)
        front = next((owner.get(r.target) for r in rels if r.relation == Rel.IN_FRONT_OF and r.target in owner
                      and owner.get(r.target) != a.id), None)
        flat = all(_is_flat(objs[i].name) for i in ids)
        under = next((owner.get(r.target) for r in rels if r.relation == Rel.UNDER and r.target in owner
                      and owner.get(r.target) != a.id), None) if flat else None
        boxes.append(MotifBox(id=a.id, extents=a.total_footprint, objects=[objs[i].name for i in ids],
                              against_wall=wall and not flat and front is None, ignore_collision=flat,
                              facing=facing, in_front_of=front, under=under))
    return boxes

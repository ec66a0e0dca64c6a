"""Floor level: group floor objects into scene motifs, place them initially, solve, optimise.

Paper Sec. 3.4-3.5: the planner groups the objects of the floor region into
motifs and proposes initial placements (position, rotation, wall alignment,
ignore_collision); the DFS solver refines them under hard constraints (inside
the room, no overlap, back against a wall when asked, door clearance) and soft
relations between motifs; the spatial optimiser then fixes mesh collisions.
"""

from __future__ import annotations

import logging

import numpy as np
from shapely.geometry import Polygon

from .. import categories as cats
from ..conventions import normalize_yaw, pose_matrix
from ..errors import HSMError
from ..evaluate.judges import functional_sides
from ..layout import LayoutItem
from ..layout.dfs import solve_layout
from ..layout.problems import floor_problem
from ..layout.types import SOLVER_RELATIONS, SolverConfig
from ..layout.types import Relation as LayoutRelation
from ..layout.walkways import WALK_WIDTH, AccessNeed, local_to_world, open_raster, open_share
from ..motifs.arrangement import Arrangement, Leaf, Pose
from ..planner.schema import Arrangement as Group
from ..planner.schema import (
    MotifBox,
    MotifGrouping,
    MotifGroupingRequest,
    ObjectRef,
    ObjectRequirement,
    PlacementRequest,
    RequirementPlan,
)
from ..relations import Rel
from ..scene import SupportRef
from .access import access_needs, solid_parts, tall_parts
from .compose import BuiltMotif, Member, build_group
from .options import GenerateOptions
from .state import SceneState

log = logging.getLogger("hsm.pipeline.floor")

RUG_HEIGHT = 0.004
"""Thickness (m) of rugs and mats; furniture on a rug stands on its top, this little above the floor."""


def _single_groups(reqs: list[ObjectRequirement]) -> MotifGrouping:
    return MotifGrouping(arrangements=[
        Group(id=f"single_{r.id}", description=r.description or r.name, furniture=[ObjectRef(id=r.id, amount=r.amount)],
              total_footprint=r.dimensions, motif_type="single") for r in reqs])


def group_floor(st: SceneState, plan: RequirementPlan, reqs: list[ObjectRequirement],
                options: GenerateOptions) -> MotifGrouping:
    """The planner's motif groups; singles when motifs are off or the planner fails; every unit covered once."""
    if not options.use_motifs:
        return _single_groups(reqs)
    try:
        grouping = st.planner.group_motifs(MotifGroupingRequest(text=st.text, room_type=plan.room_type, region="floor",
                                                             objects=reqs, relations=plan.relations))
    except HSMError as e:  # a planner step failing must not sink the scene (a bug still does)
        st.report.warn(f"floor motif grouping failed ({str(e).splitlines()[0]}); objects placed one by one")
        return _single_groups(reqs)
    covered: dict[int, int] = {}
    for g in grouping.arrangements:
        for f in g.furniture:
            covered[f.id] = covered.get(f.id, 0) + f.amount
    extra = [r.model_copy(update={"amount": r.amount - covered.get(r.id, 0)}) for r in reqs
             if covered.get(r.id, 0) < r.amount]
    if extra:
        st.report.warn(f"motif grouping left out {', '.join(r.name for r in extra)}; placed on their own")
        grouping = MotifGrouping(arrangements=[*grouping.arrangements, *_single_groups(extra).arrangements])
    return grouping


def build_floor_motifs(st: SceneState, reqs_list: list[ObjectRequirement], grouping: MotifGrouping,
                       relations: list | None = None) -> list[BuiltMotif]:
    reqs = {o.id: o for o in reqs_list}
    built: list[BuiltMotif] = []
    for g in grouping.arrangements:
        members = [Member(reqs[f.id], f.amount) for f in g.furniture if f.id in reqs]
        if not members:
            continue
        # a single type with several copies stays separate pieces unless the planner said how to arrange them
        if g.motif_type == "single" and len(members) == 1 and members[0].amount > 1:
            parts = [[Member(members[0].req, 1)] for _ in range(members[0].amount)]
            for p in parts:
                built.extend(build_group(st, "single", p, description=p[0].req.description))
            continue
        bm = build_group(st, g.motif_type, members, description=g.description, relations=relations)
        log.info("floor motif %s: %s", g.id, ", ".join(b.call for b in bm))
        built.extend(bm)
    return built


def _against_wall(plan: RequirementPlan, bm: BuiltMotif) -> bool:
    ids = {m.req.id for m in bm.members}
    rels = [r for r in plan.relations if r.subject in ids]
    if any(r.relation == Rel.MIDDLE_OF_ROOM for r in rels):
        return False
    if any(r.relation in (Rel.AGAINST_WALL, Rel.CORNER_OF_ROOM, Rel.NEXT_TO_WINDOW) for r in rels):
        return True
    if bm.arrangement.motif in ("surround", "rectangular_perimeter"):
        return False
    anchor = max(bm.members, key=lambda m: m.req.dimensions[0] * m.req.dimensions[2])
    cat, _ = cats.lookup(anchor.req.name)
    return bool(cat and cat.against_wall)


def _turn_back_used(arr: Arrangement) -> None:
    """Turn in place (about its footprint centre) every member used from its back only, in a motif that
    stands against a wall: a treadmill is stepped on from behind, so its console faces the wall."""
    for m in arr.members:
        if isinstance(m, Leaf):
            if functional_sides(m.category, "floor") == ("back",):
                m.pose = Pose(m.pose.position, normalize_yaw(m.pose.yaw_deg + 180.0))
        else:
            _turn_back_used(m)


def _near_door(plan: RequirementPlan, bm: BuiltMotif) -> bool:
    ids = {m.req.id for m in bm.members}
    return any(r.relation == Rel.NEXT_TO_DOOR and r.subject in ids for r in plan.relations)


def _flat(bm: BuiltMotif) -> bool:
    """Flat floor coverings (rugs) may lie under other motifs."""
    return all(cats.is_floor_covering(m.req.name) for m in bm.members)


def _relations(plan: RequirementPlan, motif_of_req: dict[int, list[str]]) -> list[LayoutRelation]:
    """The plan's relations between objects of different motifs, as the solver's soft relations (the same
    definitions, :func:`hsm.relations.score`, on the motifs' footprints)."""
    out = []
    seen = set()
    for r in plan.relations:
        kind = Rel(r.relation)
        if kind not in SOLVER_RELATIONS or r.target is None or r.extra_target is not None:
            continue
        for s in motif_of_req.get(r.subject, []):
            for t in motif_of_req.get(r.target, [])[:1]:
                if s != t and (s, kind, t) not in seen:
                    seen.add((s, kind, t))
                    out.append(LayoutRelation(s, kind, t))
    return out


GROW_MARGIN = 1.0
"""Free floor (m) beside a motif, in each direction, that a grown room gives it (a walkway past it)."""
GROW_STEP = 1.15
"""Smallest linear growth of a room that is too small."""


def grow_factor(room_bounds: tuple[float, float, float, float], width: float, depth: float) -> float:
    """Linear factor by which a room of these bounds must grow so that a ``width`` × ``depth`` m motif fits in it,
    turned either way, with :data:`GROW_MARGIN` of floor beside it; at least :data:`GROW_STEP`."""
    minx, minz, maxx, maxz = room_bounds
    W, D = max(maxx - minx, 1e-6), max(maxz - minz, 1e-6)
    m = GROW_MARGIN
    need = min(max((width + m) / W, (depth + m) / D), max((depth + m) / W, (width + m) / D))
    return max(GROW_STEP, need)


ESSENTIALS_MAX_GROWTH = 1.35
"""Largest linear growth of an auto-sized room for the room type's essentials the text did not name."""


def essentials_growth(room, missing: list[tuple[tuple[float, float, float], int]]) -> float:
    """Linear factor by which ``room`` grows so that it has the floor for ``missing`` (``(dimensions, count)``
    of the room type's essentials that found no place) with a walkway round each: the area of each footprint
    widened by :data:`hsm.layout.walkways.WALK_WIDTH`, added to the room's; between :data:`GROW_STEP` and
    :data:`ESSENTIALS_MAX_GROWTH`.

    >>> from hsm.room import Room
    >>> room = Room(vertices=[(0, 0), (0, 3), (4, 3), (4, 0)], height=2.7)
    >>> round(essentials_growth(room, [((1.2, 2.0, 0.6), 1)]), 3)
    1.15
    """
    area = max(room.polygon().area, 1e-6)
    need = sum((d[0] + WALK_WIDTH) * (d[2] + WALK_WIDTH) * n for d, n in missing)
    return float(min(ESSENTIALS_MAX_GROWTH, max(GROW_STEP, (1.0 + need / area) ** 0.5)))


def place_floor(st: SceneState, plan: RequirementPlan, reqs: list[ObjectRequirement], options: GenerateOptions,
                required: bool = True, split: bool = False, can_grow: bool = False, any_wall: bool = False
                ) -> list[str]:
    """Place ``reqs`` (floor requirements) on the floor; returns the ids of the motifs placed.

    A motif of requested objects that fits nowhere is split: its members are placed one by one,
    their relations kept as soft constraints (``split=True`` is that second round). Only what still
    does not fit is reported. With ``can_grow`` (a room the planner sized, which the caller enlarges and
    solves again) a motif that does not fit is not split: its members are reported, and
    :attr:`SceneState.grow` says how much larger the room must be. A motif that stands against a wall stands
    against the one the planner proposed, or with ``any_wall`` against any (the room type's essentials).
    """
    if not reqs:
        return []
    # rugs stay thin enough that what stands on them also rests on the floor around them
    reqs = [r.model_copy(update={"dimensions": (r.dimensions[0], min(r.dimensions[1], RUG_HEIGHT), r.dimensions[2])})
            if cats.is_floor_covering(r.name) else r for r in reqs]
    grouping = _single_groups(reqs) if split else group_floor(st, plan, reqs, options)
    built = build_floor_motifs(st, reqs, grouping, plan.relations)
    if not built:
        return []
    for bm in built:
        if _against_wall(plan, bm) or not required:
            _turn_back_used(bm.arrangement)
    ids = [f"floor_{len(st.motifs)}_{k}" for k in range(len(built))]
    motif_of_req: dict[int, list[str]] = {}
    for mid, bm in zip(ids, built):
        for m in bm.members:
            motif_of_req.setdefault(m.req.id, []).append(mid)
    # extras the text did not ask for go along the walls and keep the middle of the room walkable
    boxes = [MotifBox(id=mid, extents=tuple(float(v) for v in bm.arrangement.dims),
                      objects=[m.req.name for m in bm.members],
                      against_wall=(_against_wall(plan, bm) or not required) and not _flat(bm),
                      ignore_collision=_flat(bm), near_door=_near_door(plan, bm)) for mid, bm in zip(ids, built)]
    initial = _initial_placements(st, plan, boxes)
    items = []
    for mid, bm, box in zip(ids, built, boxes):
        p = initial.get(mid)
        ids_in = {m.req.id for m in bm.members}
        corner = any(r.relation == Rel.CORNER_OF_ROOM and r.subject in ids_in for r in plan.relations)
        items.append(LayoutItem(id=mid, width=box.extents[0], depth=box.extents[2], against_wall=box.against_wall,
                                corner=corner,
                                # with any_wall, any wall will do (the proposed one is nearest the initial pose)
                                wall_id=p.wall_alignment_id if p is not None and box.against_wall and not any_wall
                                else None,
                                ignore_collision=box.ignore_collision, initial=tuple(p.position) if p else None,
                                initial_yaw=float(p.rotation) if p else None, required=required,
                                tall_parts=tall_parts(bm.arrangement), solid_parts=solid_parts(bm.arrangement),
                                access=() if box.ignore_collision else access_needs(bm.arrangement, mid)))
    fixed = [Polygon(o.footprint()) for o in st.objects if o.level == "floor" and not cats.is_floor_covering(o.category)]
    # a motif taller than the room stands nowhere (its members may, one by one)
    too_tall = {mid: f"{bm.arrangement.dims[1]:.2f} m tall, the room is {st.room.height:.2f} m high"
                for mid, bm in zip(ids, built) if bm.arrangement.dims[1] > st.room.height + 1e-6}
    solvable = [it for it in items if it.id not in too_tall]
    if not solvable:
        placements, unplaced = {}, dict(too_tall)
    elif options.use_solver:
        # door swings and window fronts (for tall members) stay clear; so does a walkway from the door to every
        # seat, bed side, desk and appliance front, the ones already standing included
        relations = [r for r in _relations(plan, motif_of_req) if r.subject not in too_tall and r.target not in too_tall]
        problem = floor_problem(st.room, solvable, relations=relations, obstacles=fixed, walkway=True,
                                fixed_needs=st.walk_needs, every_door=options.every_door_walkway)
        # an extra the text did not ask for is left out rather than put in the middle of the room
        result = solve_layout(problem, SolverConfig(seed=st.seed, relax_wall_alignment=required))
        if options.every_door_walkway and result.walkways_cut:
            # no layout found keeps every door's walkway: one that keeps a walkway from some door, if better
            any_door = floor_problem(st.room, solvable, relations=relations, obstacles=fixed, walkway=True,
                                     fixed_needs=st.walk_needs)
            other = solve_layout(any_door, SolverConfig(seed=st.seed, relax_wall_alignment=required))
            if _cut_count(other) < _cut_count(result):
                st.report.warn("walkway: no layout keeps the walkways from every door; kept from one door")
                problem, result = any_door, other
        placements, unplaced = dict(result.placements), {**result.unplaced, **too_tall}
        cut = [label for _, labels in sorted(result.walkways_cut.items()) for label in labels]
        if required:
            st.walk_cut.extend(cut)   # an auto-sized room grows for them
            if cut:
                st.grow = max(st.grow, GROW_STEP)
        inside = [label for _, labels in sorted(result.walkways_inside.items()) for label in labels]
        for labels, why in ((cut, f"no {WALK_WIDTH:.1f} m wide path from the door reaches"),
                            (inside, f"its own motif leaves no {WALK_WIDTH:.1f} m wide way to")):
            for label in sorted(set(labels), key=labels.index):
                n = labels.count(label)
                st.report.warn(f"walkway: {why} {label}" + (f" ({n} of them)" if n > 1 else ""))
        if not required:
            for key in [k for k in unplaced if k.endswith("#wall")]:
                placements.pop(key[:-5], None)
                unplaced[key[:-5]] = "no free wall span for it"
                del unplaced[key]
            for mid in _closing_off(st, problem, placements, items):
                placements.pop(mid)
                unplaced[mid] = "it would close off part of the floor"
    else:
        placements = {it.id: _as_placement(it, initial.get(it.id), st) for it in solvable}
        unplaced = dict(too_tall)
    placed_ids = []
    retry: dict[int, ObjectRequirement] = {}
    for mid, bm, it in zip(ids, built, items):
        p = placements.get(mid)
        if p is None:
            why = unplaced.get(mid, "the solver found no free spot")
            if required and can_grow and mid not in too_tall:
                # the room grows instead: a motif that fits nowhere sets by how much
                st.grow = max(st.grow, grow_factor(st.room.polygon().bounds, it.width, it.depth))
                for m in bm.members:
                    st.report.add_unplaced(name=m.req.name, requested=m.amount, level="floor", stage="layout",
                                           reason=why, requirement_id=m.req.id)
                continue
            if required and not split and (len(bm.members) > 1 or bm.members[0].amount > 1):
                for m in bm.members:  # the group does not fit: its members try one by one
                    prev = retry.get(m.req.id)
                    retry[m.req.id] = m.req.model_copy(update={"amount": m.amount + (prev.amount if prev else 0)})
                st.report.warn(f"motif {mid} ({', '.join(m.req.name for m in bm.members)}, "
                               f"{it.width:.2f} × {it.depth:.2f} m) did not fit ({why}); its members are placed "
                               f"one by one")
                continue
            for m in bm.members:
                if required:
                    st.report.add_unplaced(name=m.req.name, requested=m.amount, level="floor", stage="layout",
                                           reason=why, requirement_id=m.req.id)
                else:
                    st.report.warn(f"extra {m.req.name} not added: {why}")
            continue
        origin = pose_matrix((p.x, 0.0, p.z), p.yaw_deg)
        st.add_motif(bm, origin, "floor", SupportRef(region_id="floor"), requested=required)
        placed_ids.append(mid)
        st.walk_needs.extend(AccessNeed(n.label, tuple((float(a), float(b)) for a, b in
                                                       local_to_world(np.asarray(n.points), p.x, p.z, p.yaw_deg)),
                                        n.share)
                             for n in it.access)
    for key, why in unplaced.items():
        if key.endswith("#wall"):
            st.off_wall.append(key[:-5])
            st.report.warn(f"{key[:-5]}: {why}")
    _rest_on_rugs(st)
    if retry:
        placed_ids += place_floor(st, plan, sorted(retry.values(), key=lambda r: r.id), options, required, split=True,
                                  can_grow=can_grow, any_wall=any_wall)
    return placed_ids


OPEN_DROP = 0.01
"""An extra the text did not ask for is left out when it lowers the share of floor reachable from the door
(:func:`hsm.layout.walkways.open_share`) by more than this."""


def _cut_count(result) -> int:
    """How many needs the layout ``result`` leaves without a walkway, or places nothing for."""
    return sum(len(v) for v in result.walkways_cut.values()) + len(result.unplaced)


def _closing_off(st: SceneState, problem, placements: dict, items: list[LayoutItem]) -> list[str]:
    """The placed extras (in item order) that would close off a pocket of floor, each judged with the
    furniture standing and the extras kept before it."""
    spec = problem.walkway
    if spec is None or not placements:
        return []
    raster = open_raster(problem.region, spec)
    kept: list[np.ndarray] = []
    share = open_share(raster)
    out = []
    for it in items:
        p = placements.get(it.id)
        if p is None or it.ignore_collision or not it.solid_parts:
            continue
        parts = np.asarray(it.solid_parts, dtype=float).reshape(-1, 5)
        world = np.column_stack([local_to_world(parts[:, :2], p.x, p.z, p.yaw_deg), parts[:, 2] + p.yaw_deg,
                                 parts[:, 3], parts[:, 4]])
        after = open_share(raster, np.concatenate([*kept, world]))
        if after < share - OPEN_DROP:
            out.append(it.id)
            continue
        kept.append(world)
        share = after
    return out


def _initial_placements(st: SceneState, plan: RequirementPlan, boxes: list[MotifBox]) -> dict:
    room = st.room
    door = None
    if room.doors:
        a, b = room.opening_segment(room.doors[0])
        door = tuple(float(v) for v in (a + b) / 2)
    windows = [tuple(float(v) for v in sum(room.opening_segment(w)) / 2) for w in room.windows]
    try:
        resp = st.planner.place_motifs(PlacementRequest(room_type=plan.room_type, room_vertices=room.vertices,
                                                        door_location=door, window_locations=windows, motifs=boxes,
                                                        seed=st.seed))
    except HSMError as e:
        st.report.warn(f"initial placement failed ({str(e).splitlines()[0]}); the solver starts from the centre")
        return {}
    return {p.id: p for p in resp.positions}


def _as_placement(item: LayoutItem, p, st: SceneState):
    """``--no-solver``: the planner's initial placement as it is (or the room centre)."""
    from ..layout.types import Placement

    if p is None:
        c = st.room.polygon().representative_point()
        return Placement(item.id, float(c.x), float(c.y), 0.0)
    return Placement(item.id, float(p.position[0]), float(p.position[1]), float(p.rotation))


def _rest_on_rugs(st: SceneState) -> None:
    """Objects standing on a rug stand on its top, not inside it (whole motifs are lifted)."""
    rugs = [(Polygon(o.footprint()), o.top()) for o in st.objects
            if o.level == "floor" and cats.is_floor_covering(o.category)]
    if not rugs:
        return
    lift: dict[str, float] = {}
    for o in st.objects:
        if o.level != "floor" or cats.is_floor_covering(o.category) or o.transform.position[1] > 1e-6:
            continue
        fp = Polygon(o.footprint())
        for rug, top in rugs:
            if fp.intersection(rug).area > 1e-4:
                lift[o.motif_id] = max(lift.get(o.motif_id, 0.0), top)
    if not lift:
        return
    objs = []
    for o in st.objects:
        dy = lift.get(o.motif_id, 0.0) if o.level == "floor" and not cats.is_floor_covering(o.category) else 0.0
        if dy:
            x, y, z = o.transform.position
            o = o.model_copy(update={"transform": o.transform.model_copy(update={"position": (x, y + dy, z)})})
        objs.append(o)
    st.objects = objs


def floor_occupancy(st: SceneState) -> float:
    """Fraction of the floor covered by furniture footprints (rugs excluded)."""
    from shapely.ops import unary_union

    fps = [Polygon(o.footprint()) for o in st.objects if o.level == "floor" and not cats.is_floor_covering(o.category)]
    if not fps:
        return 0.0
    area = st.room.polygon().area
    return float(min(1.0, unary_union(fps).intersection(st.room.polygon()).area / area)) if area > 0 else 0.0

"""``generate``: the paper's loop, level by level.

room setup -> floor (motifs, initial placement, DFS, optimiser) -> walls ->
ceiling -> small objects on furniture surfaces -> Scene. Extra objects: on the
floor driven by occupancy (t_occ 0.3, t_iter 2, as in the paper); on walls and
ceiling one default piece (a painting, a ceiling light) when the text names none.
"""

from __future__ import annotations

import logging
from collections import Counter
from dataclasses import dataclass

from .. import knowledge
from ..assets import AssetLibrary
from ..assets.articulation import with_articulation
from ..errors import HSMError
from ..layout.optimizer import optimize_scene
from ..planner import Planner, get_planner
from ..planner.parse import people_of
from ..planner.schema import ExtraObjectsRequest, ObjectRequirement, RequirementPlan
from ..regions import ceiling_region, floor_region, wall_regions
from ..room import Room, grow_room
from ..scene import PlannerUsage, Scene
from .complete import complete, essentials, with_seats
from .exchanges import LoggedPlanner
from .floor import essentials_growth, floor_occupancy, place_floor
from .groups import arrange_groups
from .options import GenerateOptions, ProgressFn
from .relation_report import check_relations
from .small import place_small, requested_category
from .state import SceneState
from .text import validate_text
from .walls import place_ceiling, place_walls

log = logging.getLogger("hsm.pipeline")

FLOOR_OCC, FLOOR_ITERS = 0.3, 2
ROOM_GROWTH, ROOM_GROWTH_TRIES = 1.15, 4
"""An auto-sized room that cannot hold every requested floor object grows by this linear factor, at most
this many times."""


def generate(text: str, room: Room | None = None, seed: int = 0, options: GenerateOptions | None = None,
             planner: Planner | None = None, assets: AssetLibrary | None = None,
             progress: ProgressFn | None = None) -> Scene:
    """Generate a scene for ``text`` (and optionally a fixed ``room``).

    Deterministic: the same inputs, options and seed give the same scene.
    ``progress`` is called with the name of each stage as it starts.
    """
    text = validate_text(text)
    options = options or GenerateOptions()
    with knowledge.using(options.knowledge):
        return _generate(text, room, seed, options, planner, assets, progress)


def _generate(text: str, room: Room | None, seed: int, options: GenerateOptions, planner: Planner | None,
              assets: AssetLibrary | None, progress: ProgressFn | None) -> Scene:
    inner = planner or get_planner(options.backend)
    if hasattr(inner, "begin_scene"):  # per-scene accounting and deadline of a model backend
        inner.begin_scene()
    planner = LoggedPlanner(inner)
    if assets is None:
        assets = (AssetLibrary(catalog=options.assets_catalog, assets_only=options.assets_only)
                  if options.assets_catalog else AssetLibrary())
    step = progress or (lambda _name: None)

    step("plan")
    plan = planner.decompose(text)
    log.info("plan: room type %s, %d requirements: %s", plan.room_type, len(plan.objects),
             ", ".join(f"{o.name}x{o.amount}[{o.kind}]" for o in plan.objects))
    for note in getattr(plan, "notes", []) or []:
        log.info("plan note: %s", note)
    kb = knowledge.current()
    people = people_of(text, kb)
    named_objects = bool(plan.objects)
    plan = with_seats(kb, complete(kb, plan, room.polygon().area if room is not None else None, people))
    if not named_objects and plan.objects:
        log.info("plan completed from the room type: %s", plan.notes[-1])
    auto_room = room is None
    if room is None:
        step("room")
        room = planner.room_boundary(text, plan, seed)
    plan, dropped = _only_available(assets, plan)
    by_kind = {k: [o for o in plan.objects if o.kind == k] for k in ("floor", "wall", "ceiling", "small")}

    step("floor")
    grown, area0 = 0, room.polygon().area
    rt = kb.rooms.get(plan.room_type)
    missing: RequirementPlan | None = None  # the room type's essentials the text did not name
    placing = plan  # the plan with the essentials' relations too, to place them by
    floor_missing: list[ObjectRequirement] = []
    before_growth: _Attempt | None = None
    short: list[tuple[ObjectRequirement, int]] = []
    while True:
        log.info("room: %d vertices, %.2f m² floor, height %.2f m", len(room.vertices), room.polygon().area,
                 room.height)
        st = SceneState(text=text, seed=seed, options=options.as_dict(), room=room, assets=assets, planner=planner)
        st.add_region(floor_region(room))
        # a room the planner sized must hold everything asked for: what does not fit makes it grow (no split)
        can_grow = auto_room and grown < ROOM_GROWTH_TRIES
        place_floor(st, plan, by_kind["floor"], options, can_grow=can_grow)
        lost = [u.name for u in st.report.unplaced if u.level == "floor"]
        if can_grow and st.grow > 0 and (lost or st.walk_cut):
            grown += 1
            factor = max(ROOM_GROWTH, st.grow)
            room = grow_room(room, factor)
            log.info("room grown by %.0f %% (try %d) so that %s fit", (factor ** 2 - 1) * 100, grown,
                     ", ".join(lost + [f"a walkway to {c}" for c in st.walk_cut]))
            continue
        if missing is None:
            # counted for the room that holds the request
            missing = (essentials(kb, rt, room.polygon().area, people, plan,
                                  start_id=max((o.id for o in plan.objects), default=-1) + 500)
                       if rt and named_objects else RequirementPlan(room_type=plan.room_type, objects=[]))
            placing = plan.model_copy(update={"relations": [*plan.relations, *missing.relations]})
            floor_missing = _available(st, [o for o in missing.objects if o.kind == "floor"]) \
                if options.extra_objects else []
            if floor_missing:
                log.info("room-type essentials not named in the text: %s",
                         [f"{o.name}x{o.amount}" for o in floor_missing])
        if not floor_missing:
            break
        # after everything the text asked for
        placed = _place_essentials(st, placing, floor_missing, options)
        short = [(o, o.amount - placed[o.name]) for o in floor_missing if placed[o.name] < o.amount]
        now = _Attempt(st, room, short, len(st.off_wall) + _relations_missed(plan, st))
        if before_growth is None and short and auto_room:
            # an auto-sized room grows once for the essentials that found no place, and keeps the larger room
            # only if more of them stand in it than requested objects lose their wall or a relation there
            before_growth = now
            factor = essentials_growth(room, [(o.dimensions, n) for o, n in short])
            room = grow_room(room, factor)
            log.info("room grown by %.0f %% so that the room type's %s fit", (factor ** 2 - 1) * 100,
                     ", ".join(o.name.replace("_", " ") for o, _ in short))
            continue
        if before_growth is not None:
            # worth it when more essentials stand than requested objects lose their wall or a relation (both
            # are reported: the warnings, report.relations)
            b = before_growth
            if now.n_short >= b.n_short or now.cost - b.cost >= b.n_short - now.n_short:
                log.info("the larger room placed too few more of the room type's essentials (%d not placed, %d "
                         "before) for what it cost requested objects (%d walls or relations lost, %d before): the "
                         "smaller one is kept", now.n_short, b.n_short, now.cost, b.cost)
                st, room, short = b.st, b.room, b.short
            else:
                more = (room.polygon().area / b.room.polygon().area - 1) * 100
                st.report.warn(f"the room was enlarged by {more:.0f} % of its area so that the room type's essentials "
                               f"fit")
        break
    if short:
        _fewer_essentials(st, placing, short, options)
    _report_dropped(st, dropped)
    if grown:
        st.report.warn(f"the room was enlarged {grown} time(s), by {(room.polygon().area / area0 - 1) * 100:.0f} % "
                       f"of its area, so that every requested floor object fits, with its walkways")
    if options.extra_objects:
        for it in range(FLOOR_ITERS):
            occ = floor_occupancy(st)
            if occ >= FLOOR_OCC:
                break
            extra = _available(st, _extra(st, plan, occ, it))
            log.info("floor occupancy %.2f < %.2f: adding %s", occ, FLOOR_OCC, [o.name for o in extra])
            if not extra:
                break
            place_floor(st, plan, extra, options, required=False)
    if options.use_motifs:
        arrange_groups(st, plan)  # every functional group's members in their place by its anchor
    _optimise(st, options, "floor")

    if options.wall_and_ceiling:
        for r in wall_regions(room):
            st.add_region(r)
        st.add_region(ceiling_region(room))
        step("walls")
        place_walls(st, plan, by_kind["wall"], options)
        # the room type's wall and ceiling essentials the text did not name (a classroom's whiteboard, a
        # home cinema's projector), after everything it asked for
        spare = missing.objects if options.extra_objects and missing is not None else []
        wall_missing = _available(st, [o for o in spare if o.kind == "wall"])
        if wall_missing:
            place_walls(st, plan, wall_missing, options, required=False)
        if options.extra_objects and not by_kind["wall"] and not wall_missing:
            place_walls(st, plan, _available(st, _default_extra(plan, "painting", "wall", "a framed painting")),
                        options, required=False)
        _optimise(st, options, "wall")
        step("ceiling")
        ceiling = by_kind["ceiling"]
        if options.extra_objects and not ceiling:
            ceiling = _available(st, _default_extra(plan, "ceiling_lamp", "ceiling", "a ceiling light"))
        place_ceiling(st, plan, ceiling, options, required=bool(by_kind["ceiling"]))
        ceiling_missing = _available(st, [o for o in spare if o.kind == "ceiling"])
        if ceiling_missing:
            place_ceiling(st, plan, ceiling_missing, options, required=False)
        _optimise(st, options, "ceiling")
    else:
        for r in by_kind["wall"] + by_kind["ceiling"]:
            st.report.add_unplaced(name=r.name, requested=r.amount, level=r.kind, stage="options",
                                   reason="wall and ceiling levels are disabled (--no-wall-ceiling)",
                                   requirement_id=r.id)
    if options.small_objects:
        step("small objects")
        place_small(st, plan, options)
        _optimise(st, options, "small")
    elif by_kind["small"]:
        for r in by_kind["small"]:
            st.report.add_unplaced(name=r.name, requested=r.amount, level="small", stage="options",
                                   reason="the small-object level is disabled", requirement_id=r.id)
    for msg in assets.log if hasattr(assets, "log") else []:
        log.info("assets: %s", msg)
    st.report.relations = check_relations(plan, st.objects, st.room, st.motifs)
    for c in st.report.relations:
        log.info("relation %s %s %s: %d/%d hold%s%s", c.subject, c.relation, c.target or "room", c.satisfied,
                 len(c.objects), " (across motifs)" if c.across_motifs else "", f" ({c.note})" if c.note else "")
    for u in st.report.unplaced:
        log.warning("not placed: %s x%d [%s] %s", u.name, u.requested - u.placed, u.stage, u.reason)
    for w in st.report.warnings:
        log.warning("%s", w)
    if hasattr(inner, "end_scene"):  # raises when a model step failed without a fallback: no scene
        st.report.planner = PlannerUsage.model_validate(inner.end_scene())
    st.report.understanding = list(plan.notes)
    scene = with_articulation(st.snapshot(), assets)
    log.info("scene: %d objects, %d not placed", len(scene.objects),
             sum(u.requested - u.placed for u in scene.report.unplaced))
    return scene


@dataclass
class _Attempt:
    """One layout of the essentials: its scene, room, the essentials short (with how many of each are missing)
    and what it cost the requested objects (motifs off their wall plus relation instances missed)."""

    st: SceneState
    room: Room
    short: list[tuple[ObjectRequirement, int]]
    cost: int

    @property
    def n_short(self) -> int:
        return sum(n for _, n in self.short)


def _place_essentials(st: SceneState, placing: RequirementPlan, reqs: list[ObjectRequirement],
                      options: GenerateOptions) -> Counter[str]:
    """Place essentials (``placing``: the plan with their relations too) against any wall, as extras; how many
    of each category were added."""
    before = Counter(o.category for o in st.objects)
    place_floor(st, placing, reqs, options, required=False, any_wall=True)
    return Counter(o.category for o in st.objects) - before


def _fewer_essentials(st: SceneState, placing: RequirementPlan, short: list[tuple[ObjectRequirement, int]],
                      options: GenerateOptions) -> None:
    """Essentials counted for the room's people or floor (twenty desks in a computer room) that found no place:
    half as many, then half again, until they stand or one of each did not."""
    todo = short
    while any(n > 1 for _, n in todo):
        reqs = [o.model_copy(update={"amount": max(1, n // 2)}) for o, n in todo]
        said = len(st.report.warnings)
        got = _place_essentials(st, placing, reqs, options)
        if any(got[r.name] for r in reqs):
            st.report.warn("room-type essentials placed in smaller numbers than counted: "
                           + ", ".join(f"{got[r.name]} {r.name.replace('_', ' ')}" for r in reqs if got[r.name]))
            return
        st.report.warnings = st.report.warnings[:said]  # a try that placed nothing says nothing new
        todo = [(r, r.amount) for r in reqs]


def _relations_missed(plan: RequirementPlan, st: SceneState) -> int:
    """How many instances of the plan's relations between floor objects (and the room) the layout misses."""
    floor = [o for o in st.objects if o.level == "floor"]
    return sum(len(c.objects) - c.satisfied for c in check_relations(plan, floor, st.room, st.motifs))


def _only_available(assets: AssetLibrary,
                    plan: RequirementPlan) -> tuple[RequirementPlan, list[tuple[ObjectRequirement, str]]]:
    """With ``--assets-only``, the plan without the objects the asset pack has nothing for, and those objects with
    the reason (reported by `_report_dropped`); small objects meant for a dropped piece of furniture keep looking
    for a place."""
    missing = {o.id: why for o in plan.objects if (why := getattr(assets, "missing", lambda _n: None)(o.name))}
    if not missing:
        return plan, []
    dropped = [(o, missing[o.id]) for o in plan.objects if o.id in missing]
    kept = [o if o.parent not in missing else o.model_copy(update={"parent": None})
            for o in plan.objects if o.id not in missing]
    rels = [r for r in plan.relations if not ({r.subject, r.target, r.extra_target} & set(missing))]
    return plan.model_copy(update={"objects": kept, "relations": rels}), dropped


def _report_dropped(st: SceneState, dropped: list[tuple[ObjectRequirement, str]]) -> None:
    """Each requested object the asset pack has nothing for, in the scene report as not placed (stage "assets")."""
    for o, why in dropped:
        st.report.add_unplaced(name=o.name, requested=o.amount, level=o.kind, stage="assets", reason=why,
                               requirement_id=o.id)
        log.warning("assets: %s not placed: %s", o.name, why)


def _available(st: SceneState, reqs: list[ObjectRequirement]) -> list[ObjectRequirement]:
    """Extra objects the scene adds on its own, without those ``--assets-only`` cannot build (logged, not reported:
    nobody asked for them)."""
    keep = []
    for r in reqs:
        why = getattr(st.assets, "missing", lambda _n: None)(r.name)
        if why:
            log.info("assets: extra %s skipped: %s", r.name, why)
        else:
            keep.append(r)
    return keep


def _optimise(st: SceneState, options: GenerateOptions, level: str) -> None:
    if not options.use_optimizer or not any(o.level == level for o in st.objects):
        return
    rep = optimize_scene(st.snapshot(), st.meshes, level)
    st.replace_objects(rep.scene.objects)
    for mv in rep.moved:
        dx, dy, dz = mv.delta
        st.report.moved = [*st.report.moved, f"{mv.motif_id} ({', '.join(mv.object_ids)}): moved "
                                              f"({dx:+.3f}, {dy:+.3f}, {dz:+.3f}) m, {mv.reason}"]
    for mid, why in rep.unresolved.items():
        st.report.warn(f"optimiser could not fix {mid}: {why}")
    log.info("optimiser [%s]: %d motifs moved, max penetration %.3f -> %.3f m", level, len(rep.moved),
             rep.max_penetration_before, rep.max_penetration_after)


def _extra(st: SceneState, plan: RequirementPlan, occupancy: float, iteration: int) -> list[ObjectRequirement]:
    # what is placed and everything the text asked for, placed or not: an extra never adds to a count (an extra
    # that found no place is asked for again: alone in the next round it may fit)
    existing = sorted({o.category for o in st.objects} | {o.name for o in plan.objects})
    try:
        ans = st.planner.extra_objects(ExtraObjectsRequest(room_type=plan.room_type, existing=existing,
                                                        occupancy=round(occupancy, 3)))
    except HSMError as e:  # a planner step failing must not sink the scene (a bug still does)
        st.report.warn(f"extra objects step failed ({str(e).splitlines()[0]})")
        return []
    base = max((o.id for o in plan.objects), default=-1) + 1 + 100 * (iteration + 1)
    ans.objects = [o for o in ans.objects if not requested_category(plan, o.name)]
    return [ObjectRequirement(id=base + k, name=o.name, kind="floor", amount=o.amount, dimensions=o.dimensions,
                              description=o.description or o.name.replace("_", " "), attributes=o.attributes)
            for k, o in enumerate(ans.objects)]


def _default_extra(plan: RequirementPlan, name: str, kind: str, description: str) -> list[ObjectRequirement]:
    """One ``name`` the text did not ask for, for a level the text leaves bare."""
    from .. import categories as cats

    base = max((o.id for o in plan.objects), default=-1) + (1000 if kind == "wall" else 2000)
    return [ObjectRequirement(id=base, name=name, kind=kind, amount=1, dimensions=cats.get(name).dims,
                              description=description)]

"""Small-object level: objects on every usable surface of the furniture the planner selects.

For each selected piece of furniture (paper Sec. 3.3-3.5):

1. support regions are extracted from its actual mesh (every layer: the top,
   each shelf, each tier), with their clearance;
2. the planner spreads the small objects over those layers and surfaces;
3. on each surface the objects become motifs (a row of books on a shelf, a
   stack of plates, a lamp) built within the surface's clearance;
4. the DFS solver places them on a 1 cm grid in the surface's own frame.
"""

from __future__ import annotations

import logging

from shapely.geometry import Polygon, box

from .. import categories as cats
from .. import knowledge
from ..conventions import pose_matrix
from ..errors import HSMError, LayoutError
from ..layout import LayoutItem
from ..layout.dfs import solve_layout
from ..layout.types import SOLVER_RELATIONS, LayoutProblem, SolverConfig
from ..planner.motif_calls import is_seat
from ..planner.schema import (
    FurnitureInfo,
    ObjectRequirement,
    RequirementPlan,
    SmallDistributionRequest,
    SmallHostsRequest,
    SurfaceInfo,
)
from ..regions.extract import extract_support_regions
from ..relations import Rel
from ..scene import SceneObject, SupportRef, SupportRegion
from .compose import BuiltMotif, Member, build_group
from .options import GenerateOptions
from .state import SceneState

log = logging.getLogger("hsm.pipeline.small")

EDGE_MARGIN = 0.01
"""Small objects keep this far (m) from the edge of their surface."""
MIN_SURFACE_EXTENT = 0.12
MIN_SURFACE_AREA = 0.03
"""Surfaces narrower (m) or smaller (m²) than this carry no small objects (a headboard's top edge)."""
"""At most this many copies of one suggested object per surface (books on a shelf)."""
UPRIGHT_ON_SHELVES = ("book",)
SURFACE_NODES = 500
"""Node budget of the solver on one furniture surface (nodes, not seconds: the same scene on any machine)."""
BOOK_GAP = 0.004
"""Gap (m) between books standing in a row on a shelf."""


def _surfaces(st: SceneState, host: SceneObject, cache: dict) -> list:
    """Support regions of a host's mesh (asset frame), highest layer first."""
    key = host.asset.model_dump_json() + repr(host.dimensions)
    if key not in cache:
        try:
            regs = extract_support_regions(st.meshes[host.id])
        except HSMError as e:  # a mesh the extractor cannot use (InputError) must not sink the scene
            st.report.warn(f"support regions of {host.id} could not be extracted ({str(e).splitlines()[0]})")
            regs = []
        usable = [r for r in regs if min(_extent(r)) >= MIN_SURFACE_EXTENT and r.area >= MIN_SURFACE_AREA]
        cache[key] = sorted(usable, key=lambda r: (-r.height, r.id))
    return cache[key]


def _layers(regs: list) -> list[tuple[int, int]]:
    """(layer, surface) index of each region: regions within 2 cm in height share a layer, 0 = highest."""
    out, layer, last, k = [], -1, None, 0
    for r in regs:
        if last is None or abs(r.height - last) > 0.02:
            layer, k, last = layer + 1, 0, r.height
        out.append((layer, k))
        k += 1
    return out


def place_small(st: SceneState, plan: RequirementPlan, options: GenerateOptions) -> None:
    # furniture with a surface, and any piece the text puts something on ("a stool with a stack of towels")
    parents = {r.parent for r in plan.objects if r.kind == "small" and r.parent is not None}
    hosts = [o for o in st.objects if o.level in ("floor", "wall") and o.id in st.meshes
             and (cats.lookup(o.category)[0] is None or cats.lookup(o.category)[0].has_surface
                  or o.requirement_id in parents)]
    planned = _planned_by_host(st, plan, hosts)
    region_cache: dict = {}
    host_regs = {h.id: _surfaces(st, h, region_cache) for h in hosts}
    hosts = [h for h in hosts if host_regs[h.id] or planned.get(h.id)]
    if not hosts:
        _report_unhosted(st, [r for rs in planned.values() for r in rs])
        return
    _report_unhosted(st, planned.get("", []))
    furniture = [FurnitureInfo(id=k, name=h.category, dimensions=h.dimensions, has_surface=bool(host_regs[h.id]))
                 for k, h in enumerate(hosts)]
    try:
        choice = st.planner.small_hosts(SmallHostsRequest(
            room_type=plan.room_type, text=st.text, furniture=furniture,
            planned={k: [r.name for r in planned.get(h.id, [])] for k, h in enumerate(hosts) if planned.get(h.id)}))
        suggestions = {c.id: c.suggestions for c in choice.hosts}
    except HSMError as e:
        st.report.warn(f"choosing furniture for small objects failed ({str(e).splitlines()[0]})")
        suggestions = {}
    next_id = max((o.id for o in plan.objects), default=-1) + 1
    for k, host in enumerate(hosts):
        regs = host_regs[host.id]
        wanted = list(planned.get(host.id, []))
        if not regs:
            for r in wanted:
                st.report.add_unplaced(name=r.name, requested=r.amount, level="small", stage="regions",
                                       reason=f"{host.id} has no usable surface", requirement_id=r.id)
            continue
        if options.suggested_small:
            for name in suggestions.get(k, []):
                cat, _ = cats.lookup(name)
                missing = getattr(st.assets, "missing", None)
                if (cat is None or any(w.name == cat.name for w in wanted) or requested_category(plan, cat.name)
                        or (missing and missing(cat.name))):
                    continue  # unknown, already there, a count the text gave, or not in an --assets-only pack
                amount = _suggested_amount(cat.name, regs, len(_seats_at(st, host)))
                wanted.append(ObjectRequirement(id=next_id, name=cat.name, kind="small", amount=amount,
                                                dimensions=cat.dims, description=cat.name.replace("_", " ")))
                next_id += 1
        if wanted:
            _furnish(st, plan, host, regs, wanted, required_ids={r.id for r in planned.get(host.id, [])})


def _users_noun(kb: knowledge.KnowledgeBase, description: str) -> str | None:
    """The type the text's own noun names, adjectives left out: "a small round table" asks for a table (its
    category may be a narrower one, a bistro table)."""
    lx = kb.lexicon
    words = [w for w in description.lower().split()
             if w not in kb.attribute_words and w not in lx.size_scales and w not in lx.number_words
             and w not in lx.quantifiers]
    return kb.lookup(" ".join(words)) if words else None


def requested_category(plan: RequirementPlan, name: str) -> bool:
    """The text asked for objects of this category, a broader or a narrower one, or one of the kind its own
    noun names ("a small round table": no desk, which is a table, is added) (extras leave it alone)."""
    kb = knowledge.current()
    for o in plan.objects:
        asked = {o.name} | ({n} if o.description and (n := _users_noun(kb, o.description)) else set())
        if any(kb.same_kind(a, name) for a in asked):
            return True
    return False


def _suggested_amount(name: str, regs: list, seats: int, filled: bool = False) -> int:
    """How many of a suggested object to put on a piece of furniture (``filled``: most of every shelf)."""
    if name == "book":
        shelves = [r for r in regs if not r.is_top]
        if filled and shelves:
            return sum(max(1, int(0.6 * _extent(r)[0] / (0.03 + BOOK_GAP))) for r in shelves)
        return 6 * len(shelves) if shelves else 3
    kb = knowledge.current()
    if name not in kb:
        return 1
    if kb.has_role(name, "place_setting"):  # one per seat at a table
        return seats or 2
    return kb.object(name).suggested_count


def _seats_at(st: SceneState, host: SceneObject) -> list[SceneObject]:
    """Seats in the host's motif (the chairs around a table), for place settings."""
    return [o for o in st.objects if o.motif_id == host.motif_id and o.id != host.id and o.level == "floor"
            and is_seat(o.category)]


def _planned_by_host(st: SceneState, plan: RequirementPlan, hosts: list[SceneObject]
                     ) -> dict[str, list[ObjectRequirement]]:
    """The text's small objects split over the placed instances of their parent (``a lamp on each nightstand``)."""
    out: dict[str, list[ObjectRequirement]] = {}
    for r in plan.objects:
        if r.kind != "small":
            continue
        inst = [h for h in hosts if h.requirement_id == r.parent] if r.parent is not None else []
        if not inst:
            inst = [h for h in hosts if h.requirement_id is not None][:1]
        if not inst:
            out.setdefault("", []).append(r)
            continue
        n = len(inst)
        for i, h in enumerate(inst):
            share = r.amount // n + (1 if i < r.amount % n else 0)
            if share:
                out.setdefault(h.id, []).append(r.model_copy(update={"amount": share}))
    return out


def _report_unhosted(st: SceneState, reqs: list[ObjectRequirement]) -> None:
    for r in reqs:
        st.report.add_unplaced(name=r.name, requested=r.amount, level="small", stage="layout",
                               reason="no furniture with a usable surface to put it on", requirement_id=r.id)


def _furnish(st: SceneState, plan: RequirementPlan, host: SceneObject, regs: list,
             wanted: list[ObjectRequirement], required_ids: set[int]) -> None:
    layers = _layers(regs)
    seats = len(_seats_at(st, host))
    # "a bookshelf filled with books": at least what fills every shelf; only the amount asked for is owed
    owed = {r.id: r.amount for r in wanted if "filled" in r.attributes}
    wanted = [r.model_copy(update={"amount": max(r.amount, _suggested_amount(r.name, regs, seats, filled=True))})
              if "filled" in r.attributes else r for r in wanted]
    wanted = [_fit_to_surfaces(r, regs) for r in wanted]
    infos = [SurfaceInfo(layer=l, surface=s, height=float(r.height), space_above=max(_clearance(st, host, r), 1e-3),
                         width=max(_extent(r)[0], 1e-3), depth=max(_extent(r)[1], 1e-3))
             for r, (l, s) in zip(regs, layers)]
    try:
        dist = st.planner.distribute_small(SmallDistributionRequest(
            furniture=FurnitureInfo(id=0, name=host.category, dimensions=host.dimensions), room_type=plan.room_type,
            surfaces=infos, objects=wanted))
        assignments = dist.assignments
    except HSMError as e:
        st.report.warn(f"distributing small objects on {host.id} failed ({str(e).splitlines()[0]}); "
                       f"all go on its top")
        from ..planner.schema import SurfaceAssignment

        assignments = [SurfaceAssignment(object_id=r.id, layer=0, surface=0, amount=r.amount) for r in wanted]
    by_id = {r.id: r for r in wanted}
    per_surface: dict[int, list[tuple[ObjectRequirement, int]]] = {}
    assigned: dict[int, int] = {}
    for a in assignments:
        idx = next((i for i, (l, s) in enumerate(layers) if l == a.layer and s == a.surface), None)
        r = by_id.get(a.object_id)
        if idx is None or r is None:
            continue
        per_surface.setdefault(idx, []).append((r, a.amount))
        assigned[r.id] = assigned.get(r.id, 0) + a.amount
    for r in wanted:
        missing = r.amount - assigned.get(r.id, 0)
        if missing > 0:
            per_surface.setdefault(0, []).append((r, missing))
    lost: list[tuple[ObjectRequirement, int, str]] = []
    for idx in sorted(per_surface):
        lost += _place_on_surface(st, plan, host, regs[idx], per_surface[idx], required_ids)
    for r, n, why in lost:
        if r.id in owed:
            # what fills the shelves beyond the amount asked for is not missing when it does not fit
            have = sum(1 for o in st.objects if o.requirement_id == r.id and o.support is not None
                       and o.support.parent_id == host.id)
            short = min(n, max(0, owed[r.id] - have))
            owed[r.id] -= short
            if short < n:
                log.info("filled %s: %d more did not fit on %s (%s)", r.name, n - short, host.id, why)
            n = short
        if n and r.id in required_ids:
            st.report.add_unplaced(name=r.name, requested=n, level="small", stage="layout",
                                   reason=f"on {host.id}: {why}", requirement_id=r.id)
        elif n:
            log.info("suggested %s x%d not placed on %s: %s", r.name, n, host.id, why)


def _fit_to_surfaces(r: ObjectRequirement, regs: list) -> ObjectRequirement:
    """``r`` made as small as its size prior allows when its footprint fits on no surface
    (folded towels on a small round stool); unchanged when it fits, or when even its smallest size does not."""
    kb = knowledge.current()
    name = kb.lookup(r.name)
    if name is None or not regs:
        return r
    w, h, d = r.dimensions
    mw, _, md = kb.object(name).size.min
    # the surface as the solver sees it: less its edge margin
    shapes = [Polygon(g.polygon).buffer(-EDGE_MARGIN - 0.005) for g in regs]
    shapes = [p for p in shapes if not p.is_empty]

    def fits(fw: float, fd: float) -> bool:
        for shape in shapes:
            c = shape.centroid
            for a, b in ((fw, fd), (fd, fw)):  # it may turn on the surface
                rect = box(c.x - a / 2, c.y - b / 2, c.x + a / 2, c.y + b / 2)
                if shape.contains(rect):
                    return True
        return False

    if fits(w, d):
        return r
    for k in range(1, 11):
        nw = max(mw, w - (w - mw) * k / 10)
        nd = max(md, d - (d - md) * k / 10)
        if fits(nw, nd):
            return r.model_copy(update={"dimensions": (nw, h, nd)})
    return r


def _clearance(st: SceneState, host: SceneObject, region) -> float:
    """Free height (m) above a surface: its own clearance, and never more than the room's ceiling allows."""
    return min(float(region.clearance), st.room.height - float(host.transform.position[1]) - float(region.height))


def _extent(region) -> tuple[float, float]:
    xs = [p[0] for p in region.polygon]
    zs = [p[1] for p in region.polygon]
    return max(xs) - min(xs), max(zs) - min(zs)


def _surface_motifs(st: SceneState, region, items: list[tuple[ObjectRequirement, int]], seats: int = 0,
                    related: frozenset[int] = frozenset()) -> list[tuple[BuiltMotif, ObjectRequirement, int]]:
    """Motifs for the objects of one surface: a row of upright books on a shelf, stacks of stackables on
    a top (except place settings at a table with seats), single pieces otherwise; each must fit under the
    surface's clearance. Requirements in ``related`` (a stated relation to another object of the surface:
    "a fork to the left of each plate") stay single pieces, so each copy can keep its relation."""
    out = []
    width = _extent(region)[0]
    grouped = st.options.get("use_motifs", True)
    for r, n in items:
        cat, _ = cats.lookup(r.name)
        stackable = bool(cat and "stackable" in cat.tags)
        spacing = None
        if r.name in UPRIGHT_ON_SHELVES and not region.is_top:
            # books stand on a shelf spine out: thickness along the row
            w, h, d = r.dimensions
            r = r.model_copy(update={"dimensions": (min(w, d), h, max(w, d))})
        if grouped and n > 1 and r.name in UPRIGHT_ON_SHELVES and not region.is_top:
            per_row = max(1, int((width - 2 * EDGE_MARGIN) / (r.dimensions[0] + BOOK_GAP)))
            chunks = _chunks(n, min(per_row, 30))
            kinds = ["row"] * len(chunks)
            spacing = BOOK_GAP
        elif not grouped or r.id in related:
            chunks, kinds = [1] * n, ["single"] * n  # --no-motifs, or a relation per copy: each on its own
        elif n > 1 and stackable and not (region.is_top and _setting_item(r.name) and seats):
            chunks = _chunks(n, 4)
            kinds = ["stack"] * len(chunks)
        elif 1 < n <= 4 and region.is_top and not _setting_item(r.name) and \
                n * r.dimensions[0] + 0.05 * (n - 1) <= width - 2 * EDGE_MARGIN:
            chunks, kinds = [n], ["row"]  # a few of one thing on a top stand side by side
        else:
            chunks = [1] * n
            kinds = ["single"] * n
        for c, kind in zip(chunks, kinds):
            call_kind = kind if c > 1 else "single"
            built = build_group(st, call_kind, [Member(r, c)], description=r.description, spacing=spacing)
            out.extend((bm, r, bm.arrangement.count()) for bm in built)
    return out


def _chunks(n: int, size: int) -> list[int]:
    size = max(1, size)
    return [size] * (n // size) + ([n % size] if n % size else [])


def _place_on_surface(st: SceneState, plan: RequirementPlan, host: SceneObject, region,
                      items: list[tuple[ObjectRequirement, int]],
                      required_ids: set[int]) -> list[tuple[ObjectRequirement, int, str]]:
    """Place ``items`` on one surface of ``host``; returns what did not fit, with the reason."""
    ids = {r.id for r, _ in items}
    related = frozenset(i for rel in plan.relations if rel.target in ids and rel.subject in ids
                        and rel.subject != rel.target and Rel(rel.relation) in SOLVER_RELATIONS
                        for i in (rel.subject, rel.target))
    motifs = _surface_motifs(st, region, items, seats=len(_seats_at(st, host)), related=related)
    poly = Polygon(region.polygon, [list(h) for h in getattr(region, "holes", [])]).buffer(-EDGE_MARGIN)
    if poly.is_empty or poly.area <= 0:
        poly = Polygon(region.polygon)
    fits, lost = [], []
    for bm, r, n in motifs:
        clearance = _clearance(st, host, region)
        if bm.arrangement.dims[1] > clearance + 1e-6:
            lost.append((r, n, f"{bm.arrangement.dims[1]:.2f} m tall, the surface has {clearance:.2f} m "
                               f"of clearance"))
        else:
            fits.append((bm, r, n))
    placed_ids: set[int] = set()
    if fits:
        settings = _place_settings(st, host, region)
        user = _user_yaw(st, host) if region.is_top else None
        items_l = []
        for k, (bm, r, _) in enumerate(fits):
            init, yaw = (settings.pop(0) if _setting_item(r.name) and settings else (None, user))
            items_l.append(LayoutItem(id=f"s{k}", width=bm.arrangement.dims[0], depth=bm.arrangement.dims[2],
                                      initial=init, initial_yaw=yaw))
        reqs_l = [r for _, r, _ in fits]
        rels = _small_relations(plan, reqs_l, items_l)
        items_l = _follow_references(items_l, rels)
        orient = (0.0, 90.0, 180.0, -90.0) if region.is_top else (0.0,)
        # objects face the surface's user (a desk's front, the seat at it): "the mouse to the right of the
        # keyboard" is then on the user's right; other turns only when something does not fit that way
        tries = [(user,), orient] if user is not None else [orient]
        placements, unplaced = {}, {}
        for orientations in tries:
            try:
                problem = LayoutProblem(region=poly, items=items_l, kind="surface", orientations=orientations,
                                        relations=rels)
            except LayoutError as e:
                placements, unplaced = {}, {it.id: str(e) for it in items_l}
                break
            res = solve_layout(problem, SolverConfig(seed=st.seed, max_nodes=SURFACE_NODES, yaw_weight=0.05))
            placements, unplaced = res.placements, res.unplaced
            if len(placements) == len(items_l):
                break
        rid = f"{host.id}/{region.id}"
        host_m = host.transform.matrix()
        for it, (bm, r, n) in zip(items_l, fits):
            p = placements.get(it.id)
            if p is None:
                lost.append((r, n, unplaced.get(it.id, "the surface is full")))
                continue
            origin = host_m @ pose_matrix((p.x, float(region.height), p.z), p.yaw_deg)
            st.add_motif(bm, origin, "small", SupportRef(region_id=rid, parent_id=host.id),
                         requested=r.id in required_ids)
            placed_ids.add(r.id)
        if placed_ids:
            st.add_region(SupportRegion(id=rid, kind="surface", owner_id=host.id, height=float(region.height),
                                        polygon=[tuple(map(float, q)) for q in region.polygon],
                                        holes=[[tuple(map(float, q)) for q in h] for h in getattr(region, "holes", [])],
                                        clearance=float(region.clearance), is_top=bool(region.is_top),
                                        area=float(region.area)))
    return lost


def _setting_item(name: str) -> bool:
    """Laid at each seat of a table (a plate, a glass): the knowledge base's ``place_setting`` role."""
    kb = knowledge.current()
    return name in kb and kb.has_role(name, "place_setting")


def _user_yaw(st: SceneState, host: SceneObject) -> float | None:
    """Yaw (host frame) that faces the one user of a host's top: towards the single seat of its motif (a desk's
    chair), else the host's front (a dresser, a counter); ``None`` for a table with several seats (each place
    setting faces its own seat)."""
    from ..conventions import yaw_from_front

    seats = _seats_at(st, host)
    if len(seats) > 1:
        return None
    if seats:
        import numpy as np

        p = np.linalg.inv(host.transform.matrix()) @ np.array([*seats[0].transform.position, 1.0])
        if abs(p[0]) + abs(p[2]) > 1e-6:
            y = yaw_from_front(float(p[0]), float(p[2]))
            return float(round(y / 90.0) * 90.0) % 360.0 if abs(y - round(y / 90.0) * 90.0) < 20.0 else y
    return 0.0


def _follow_references(items: list[LayoutItem], rels: list) -> list[LayoutItem]:
    """An object placed beside a place setting ("a fork to the left of the plate") takes its reference's
    orientation and starts next to it."""
    by_id = {it.id: it for it in items}
    out = []
    for it in items:
        ref = next((by_id[r.target] for r in rels if r.subject == it.id and r.weight >= 1.0
                    and by_id[r.target].initial is not None and by_id[r.target].initial_yaw is not None), None)
        if ref is not None and it.initial is None:
            it = LayoutItem(id=it.id, width=it.width, depth=it.depth, initial=ref.initial,
                            initial_yaw=ref.initial_yaw, required=it.required)
        out.append(it)
    return out


def _small_relations(plan: RequirementPlan, reqs: list[ObjectRequirement], items: list[LayoutItem]) -> list:
    """The text's relations between small objects of one surface ("a keyboard in front of the monitors",
    "a mouse to the right of the keyboard") as soft relations for the surface solver (the evaluator's
    definitions, :mod:`hsm.relations`); the k-th copy of the subject relates to the k-th copy of the
    reference when they are as many (a fork beside each plate), else to the first. Copies of one object
    ("two monitors side by side") are kept next to each other."""
    from ..layout.types import Relation as LayoutRelation

    by_req: dict[int, list[str]] = {}
    for r, it in zip(reqs, items):
        by_req.setdefault(r.id, []).append(it.id)
    out, seen = [], set()
    for rel in plan.relations:
        kind = Rel(rel.relation)
        if kind not in SOLVER_RELATIONS or rel.target not in by_req or rel.subject not in by_req \
                or rel.target == rel.subject or rel.extra_target is not None:
            continue
        subs, tars = by_req[rel.subject], by_req[rel.target]
        for k, sid in enumerate(subs):
            key = (sid, kind, tars[k] if len(tars) == len(subs) else tars[0])
            if key not in seen:
                seen.add(key)
                out.append(LayoutRelation(*key))
    paired = {i for rel in out for i in (rel.subject, rel.target)}
    for ids in by_req.values():
        if any(i in paired for i in ids):
            continue  # copies each tied to their own reference (place settings) stay apart
        for a, b in zip(ids, ids[1:]):
            if (b, Rel.NEXT_TO, a) not in seen:
                seen.add((b, Rel.NEXT_TO, a))
                out.append(LayoutRelation(b, Rel.NEXT_TO, a, weight=0.5))
    return out


def _place_settings(st: SceneState, host: SceneObject, region) -> list[tuple[tuple[float, float], float]]:
    """One place setting per seat at the host: a point on the surface in front of the seat (host frame),
    turned to face the seat."""
    import numpy as np

    from ..conventions import yaw_from_front

    seats = _seats_at(st, host) if region.is_top else []
    if not seats:
        return []
    inv = np.linalg.inv(host.transform.matrix())
    poly = Polygon(region.polygon)
    c = np.array([poly.centroid.x, poly.centroid.y])
    out = []
    for seat in sorted(seats, key=lambda o: o.id):
        p = inv @ np.array([*seat.transform.position, 1.0])
        d = np.array([p[0], p[2]]) - c
        n = float(np.linalg.norm(d))
        if n < 1e-6:
            continue
        # 18 cm in from the edge towards the seat
        minx, minz, maxx, maxz = poly.bounds
        t = min((maxx - minx) / 2 / max(abs(d[0]) / n, 1e-6), (maxz - minz) / 2 / max(abs(d[1]) / n, 1e-6))
        q = c + d / n * max(0.0, t - 0.18)
        out.append(((float(q[0]), float(q[1])), yaw_from_front(float(d[0]), float(d[1]))))
    return out

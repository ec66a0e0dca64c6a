"""The pipeline: a pure function of (text, room, options, seed) -> Scene.

text -> plan (planner) -> assets -> layout per level (floor, walls, ceiling,
small objects on furniture surfaces) -> :class:`~hsm.scene.Scene`. Exports
live in :mod:`hsm.export`; nothing here touches the file system.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from shapely.geometry import Polygon, box as shp_box

from . import categories as cats
from .assets import AssetLibrary
from .conventions import rotate_xz
from .errors import InputError
from .layout import LayoutItem, SolverConfig, floor_problem, solve_layout
from .layout import Relation as LayoutRelation
from .planner import Planner, get_planner
from .planner.schema import ObjectRequirement, RequirementPlan
from .regions import ceiling_region, floor_region, wall_regions
from .room import Room
from .scene import MotifNode, Report, Scene, SceneObject, SupportRef, SupportRegion, Transform

log = logging.getLogger("hsm.pipeline")

MAX_TEXT = 20_000


@dataclass
class GenerateOptions:
    """Options of one generation run (part of the scene's identity: same options + seed = same scene).

    The ``use_*`` switches mirror the paper's ablations.
    """

    backend: str = "rules"
    """Planner backend: ``rules`` (offline default) or ``openai`` (any OpenAI-compatible endpoint)."""
    assets_catalog: str | None = None
    """Asset-pack catalogue to retrieve from before falling back to procedural assets."""
    use_motifs: bool = True
    use_solver: bool = True
    use_optimizer: bool = True
    wall_and_ceiling: bool = True
    extra_objects: bool = True
    small_objects: bool = True

    def as_dict(self) -> dict:
        return dict(self.__dict__)


ProgressFn = Callable[[str], None]


@dataclass
class _Build:
    """Mutable state while a scene is assembled."""

    room: Room
    report: Report = field(default_factory=Report)
    objects: list[SceneObject] = field(default_factory=list)
    motifs: list[MotifNode] = field(default_factory=list)
    regions: list[SupportRegion] = field(default_factory=list)
    counters: dict[str, int] = field(default_factory=dict)
    surfaces: dict[str, list] = field(default_factory=dict)
    """Object id -> analytic support regions of its asset (asset frame)."""

    def new_id(self, category: str) -> str:
        k = self.counters.get(category, 0)
        self.counters[category] = k + 1
        return f"{category}_{k}"


def validate_text(text: str) -> str:
    if not isinstance(text, str) or not text.strip():
        raise InputError("the scene description is empty")
    if len(text) > MAX_TEXT:
        raise InputError(f"the scene description is too long ({len(text)} characters, at most {MAX_TEXT})")
    return text.strip()


def generate(text: str, room: Room | None = None, seed: int = 0, options: GenerateOptions | None = None,
             planner: Planner | None = None, assets: AssetLibrary | None = None,
             progress: ProgressFn | None = None) -> Scene:
    """Generate a scene for ``text`` (and optionally a fixed ``room``).

    Deterministic: the same inputs, options and seed give the same scene.
    ``progress`` is called with the name of each stage as it starts.
    """
    text = validate_text(text)
    options = options or GenerateOptions()
    planner = planner or get_planner(options.backend)
    assets = assets or AssetLibrary()
    step = progress or (lambda _name: None)

    step("plan")
    plan = planner.decompose(text)
    log.info("plan: room type %s, %d requirements", plan.room_type, len(plan.objects))
    if room is None:
        step("room")
        room = planner.room_boundary(text, plan, seed)
    log.info("room: %d vertices, %.2f m² floor, height %.2f m", len(room.vertices), room.polygon().area,
             room.height)
    b = _Build(room=room)
    b.regions.append(floor_region(room))
    step("floor")
    _place_floor(b, plan, assets, seed)
    if options.wall_and_ceiling:
        b.regions.extend(wall_regions(room))
        b.regions.append(ceiling_region(room))
        step("walls")
        _place_wall(b, plan, assets, seed)
        step("ceiling")
        _place_ceiling(b, plan, assets, seed)
    else:
        for r in plan.objects:
            if r.kind in ("wall", "ceiling"):
                b.report.add_unplaced(name=r.name, requested=r.amount, level=r.kind, stage="options",
                                      reason="wall and ceiling levels are disabled", requirement_id=r.id)
    if options.small_objects:
        step("small objects")
        _place_small(b, plan, assets, seed)
    for u in b.report.unplaced:
        log.warning("not placed: %s x%d [%s] %s", u.name, u.requested - u.placed, u.stage, u.reason)
    log.info("scene: %d objects, %d not placed", len(b.objects), sum(u.requested - u.placed for u in b.report.unplaced))
    return Scene(text=text, seed=seed, options=options.as_dict(), room=room, objects=b.objects, motifs=b.motifs,
                 regions=b.regions, report=b.report)


def _against_wall(plan: RequirementPlan, r: ObjectRequirement) -> bool:
    if any(rel.subject == r.id and rel.relation in ("against_wall", "corner_of_room") for rel in plan.relations):
        return True
    if any(rel.subject == r.id and rel.relation == "middle_of_room" for rel in plan.relations):
        return False
    cat, _ = cats.lookup(r.name)
    return bool(cat and cat.against_wall)


def _add_object(b: _Build, r: ObjectRequirement | None, resolved, level: str, position, yaw: float,
                support: SupportRef, category: str | None = None) -> SceneObject:
    cat = category or resolved.category
    oid = b.new_id(cat)
    obj = SceneObject(id=oid, category=cat, description=(r.description if r else "") or resolved.description,
                      level=level, asset=resolved.ref,
                      transform=Transform(position=tuple(float(v) for v in position), yaw_deg=float(yaw)),
                      dimensions=resolved.dimensions, support=support, motif_id=f"motif_{oid}",
                      requirement_id=r.id if r else None, attributes=list(r.attributes) if r else [])
    b.objects.append(obj)
    b.motifs.append(MotifNode(id=f"motif_{oid}", type="single", object_ids=[oid],
                              description=obj.description or cat))
    if resolved.substitution:
        b.report.substitutions = [*b.report.substitutions, resolved.substitution]
    return obj


# --- floor ---------------------------------------------------------------------

def _place_floor(b: _Build, plan: RequirementPlan, assets: AssetLibrary, seed: int) -> None:
    room = b.room
    items, resolved_by_item, req_by_item = [], {}, {}
    for r in plan.objects:
        if r.kind != "floor":
            continue
        cat, _ = cats.lookup(r.name)
        for k in range(r.amount):
            res = assets.resolve(r.name, r.dimensions, seed=seed + k, attributes=r.attributes)
            iid = f"{r.id}:{k}"
            items.append(LayoutItem(id=iid, width=res.dimensions[0], depth=res.dimensions[2],
                                    against_wall=_against_wall(plan, r),
                                    ignore_collision=bool(cat and cat.ignore_collision)))
            resolved_by_item[iid], req_by_item[iid] = res, r
    result = solve_layout(floor_problem(room, items, relations=_floor_relations(plan, items)), SolverConfig(seed=seed))
    for it in items:
        r, res = req_by_item[it.id], resolved_by_item[it.id]
        if it.id in result.placements:
            p = result.placements[it.id]
            obj = _add_object(b, r, res, "floor", (p.x, 0.0, p.z), p.yaw_deg, SupportRef(region_id="floor"))
            b.surfaces[obj.id] = res.regions
        else:
            b.report.add_unplaced(name=r.name, requested=1, level="floor", stage="layout",
                                  reason=result.unplaced.get(it.id, "not placed"), requirement_id=r.id)
    for key, why in result.unplaced.items():
        if key.endswith("#wall"):
            b.report.warn(f"{req_by_item[key[:-5]].name}: {why}")


_PLAN_TO_LAYOUT = {"in_front_of": "in_front_of", "behind": "behind", "face_to": "face_to", "next_to": "near",
                   "side_of": "side_of", "left_of": "left_of", "right_of": "right_of", "surround": "around"}


def _floor_relations(plan: RequirementPlan, items: list[LayoutItem]) -> list[LayoutRelation]:
    """Plan relations between floor requirements as soft layout relations (each copy to the target's first)."""
    ids = {it.id for it in items}
    out = []
    for rel in plan.relations:
        kind = _PLAN_TO_LAYOUT.get(rel.relation)
        if kind is None or rel.target is None or rel.target == rel.subject or f"{rel.target}:0" not in ids:
            continue
        k = 0
        while f"{rel.subject}:{k}" in ids:
            out.append(LayoutRelation(f"{rel.subject}:{k}", kind, f"{rel.target}:0"))
            k += 1
    return out


# --- walls -------------------------------------------------------------------------

WALL_CENTER_HEIGHT = {"tv": 1.3, "mirror": 1.5, "clock": 1.9, "whiteboard": 1.45, "sconce": 1.7,
                      "wall_shelf": 1.5, "curtain": 1.2, "wall_cabinet": 1.7}


def _wall_blocked(b: _Build, wall_index: int) -> list[tuple[float, float, float, float]]:
    """Blocked ``(u0, u1, v0, v1)`` boxes on a wall: openings, wall objects, and tall furniture within 1.5 m."""
    room = b.room
    w = room.walls()[wall_index]
    boxes = []
    for o in room.openings():
        if o.wall == wall_index:
            boxes.append((o.position - o.width / 2 - 0.1, o.position + o.width / 2 + 0.1, o.sill - 0.1,
                          o.sill + o.height + 0.1))
    for obj in b.objects:
        fp = obj.footprint()
        rel = fp - w.start
        u = rel @ w.direction
        n = rel @ w.inward
        if obj.level == "wall" and obj.support and obj.support.region_id == f"wall_{wall_index}":
            y0, y1 = obj.bottom(), obj.top()
            boxes.append((u.min() - 0.05, u.max() + 0.05, y0 - 0.05, y1 + 0.05))
        elif obj.level == "floor" and n.min() < 1.5 and obj.category not in ("rug", "play_mat"):
            boxes.append((u.min(), u.max(), 0.0, obj.top() + 0.05))
    return boxes


def _place_on_wall(b: _Build, width: float, height: float, v_center: float, prefer_u: float | None,
                   walls: list[int]) -> tuple[int, float, float] | None:
    room = b.room
    best = None
    for wi in walls:
        w = room.walls()[wi]
        blocked = _wall_blocked(b, wi)
        for v in (v_center, v_center + 0.3, v_center - 0.3, v_center + 0.6):
            v0, v1 = v - height / 2, v + height / 2
            if v0 < 0.05 or v1 > room.height - 0.05:
                continue
            us = np.arange(width / 2 + 0.05, w.length - width / 2 - 0.05 + 1e-9, 0.1)
            for u in us:
                if any(u - width / 2 < bu1 and u + width / 2 > bu0 and v0 < bv1 and v1 > bv0
                       for (bu0, bu1, bv0, bv1) in blocked):
                    continue
                target = prefer_u if prefer_u is not None else w.length / 2
                cost = abs(u - target) + 2.0 * abs(v - v_center)
                if best is None or cost < best[0]:
                    best = (cost, wi, float(u), float(v))
            if best is not None and best[1] == wi:
                break
        if best is not None and prefer_u is not None:
            break
    return None if best is None else best[1:]


def _place_wall(b: _Build, plan: RequirementPlan, assets: AssetLibrary, seed: int) -> None:
    room = b.room
    walls = sorted(range(len(room.walls())), key=lambda i: -room.walls()[i].length)
    for r in plan.objects:
        if r.kind != "wall":
            continue
        for k in range(r.amount):
            res = assets.resolve(r.name, r.dimensions, seed=seed + k, attributes=r.attributes)
            w_, h_, d_ = res.dimensions
            v_c = WALL_CENTER_HEIGHT.get(res.category, 1.55)
            target = _above_target(b, plan, r)
            spot = None
            if target is not None:
                wi, u, top = target
                spot = _place_on_wall(b, w_, h_, max(v_c, top + 0.15 + h_ / 2), u, [wi])
            if spot is None:
                spot = _place_on_wall(b, w_, h_, v_c, None, walls)
            if spot is None:
                b.report.add_unplaced(name=r.name, requested=1, level="wall", stage="layout",
                                      reason="no free wall span (doors, windows and furniture block every wall)",
                                      requirement_id=r.id)
                continue
            wi, u, v = spot
            w = room.walls()[wi]
            base = w.point_at(u) + w.inward * (d_ / 2 + 0.005)  # back of the object 5 mm off the wall
            _add_object(b, r, res, "wall", (base[0], v - h_ / 2, base[1]), w.facing_yaw,
                        SupportRef(region_id=f"wall_{wi}"))


def _above_target(b: _Build, plan: RequirementPlan, r: ObjectRequirement):
    """(wall index, u, top height) of the furniture a wall object should hang above, if any."""
    for rel in plan.relations:
        if rel.subject == r.id and rel.relation == "above" and rel.target is not None:
            for obj in b.objects:
                if obj.requirement_id == rel.target and obj.level == "floor":
                    best = None
                    for w in b.room.walls():
                        c = np.array([obj.transform.position[0], obj.transform.position[2]])
                        n = float((c - w.start) @ w.inward)
                        u = float((c - w.start) @ w.direction)
                        if 0 <= u <= w.length and (best is None or n < best[0]):
                            best = (n, w.index, u)
                    if best is not None:
                        return best[1], best[2], obj.top()
    return None


# --- ceiling ----------------------------------------------------------------------

def _place_ceiling(b: _Build, plan: RequirementPlan, assets: AssetLibrary, seed: int) -> None:
    room = b.room
    poly = room.polygon()
    reqs = [r for r in plan.objects if r.kind == "ceiling"]
    total = sum(r.amount for r in reqs)
    if total == 0:
        return
    spots = _spread_points(poly, total)
    i = 0
    for r in reqs:
        for k in range(r.amount):
            res = assets.resolve(r.name, r.dimensions, seed=seed + k, attributes=r.attributes)
            x, z = spots[i]
            i += 1
            fp = Polygon(rotate_xz(np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * np.array(
                [res.dimensions[0] / 2, res.dimensions[2] / 2]), 0.0) + [x, z])
            if not poly.contains(fp):
                b.report.add_unplaced(name=r.name, requested=1, level="ceiling", stage="layout",
                                      reason="does not fit under the ceiling", requirement_id=r.id)
                continue
            _add_object(b, r, res, "ceiling", (x, room.height - res.dimensions[1], z), 0.0,
                        SupportRef(region_id="ceiling"))


def _spread_points(poly: Polygon, n: int) -> list[tuple[float, float]]:
    """``n`` points spread over a polygon: its centroid for one, a row along the long axis otherwise."""
    c = poly.representative_point() if not poly.contains(poly.centroid) else poly.centroid
    if n == 1:
        return [(c.x, c.y)]
    minx, minz, maxx, maxz = poly.bounds
    pts = []
    if maxx - minx >= maxz - minz:
        for k in range(n):
            pts.append((minx + (maxx - minx) * (k + 0.5) / n, c.y))
    else:
        for k in range(n):
            pts.append((c.x, minz + (maxz - minz) * (k + 0.5) / n))
    return pts


# --- small objects ---------------------------------------------------------------

def _place_small(b: _Build, plan: RequirementPlan, assets: AssetLibrary, seed: int) -> None:
    for r in plan.objects:
        if r.kind != "small":
            continue
        hosts = [o for o in b.objects if r.parent is not None and o.requirement_id == r.parent and b.surfaces.get(o.id)]
        if not hosts:
            hosts = [o for o in b.objects if b.surfaces.get(o.id)]
        if not hosts:
            b.report.add_unplaced(name=r.name, requested=r.amount, level="small", stage="layout",
                                  reason="no furniture with a usable surface to put it on", requirement_id=r.id)
            continue
        res0 = assets.resolve(r.name, r.dimensions, seed=seed, attributes=r.attributes)
        placed = 0
        for k in range(r.amount):
            if _place_one_small(b, r, assets, seed + k, hosts, res0.dimensions):
                placed += 1
        if placed < r.amount:
            b.report.add_unplaced(name=r.name, requested=r.amount, placed=placed, level="small", stage="layout",
                                  reason="the chosen furniture surfaces are full", requirement_id=r.id)


def _place_one_small(b: _Build, r: ObjectRequirement, assets: AssetLibrary, seed: int, hosts: list[SceneObject],
                     dims) -> bool:
    w, h, d = dims
    for host in hosts:
        for ri, reg in enumerate(b.surfaces[host.id]):
            if reg.clearance < h:
                continue
            rid = f"{host.id}/surface_{ri}"
            local = Polygon(reg.polygon)
            taken = [Polygon(o.footprint()) for o in b.objects if o.support and o.support.region_id == rid]
            # grid over the surface in the host frame, 2 cm steps, nearest to the centre first
            minx, minz, maxx, maxz = local.bounds
            xs = np.arange(minx + w / 2 + 0.01, maxx - w / 2 - 0.01 + 1e-9, 0.02)
            zs = np.arange(minz + d / 2 + 0.01, maxz - d / 2 - 0.01 + 1e-9, 0.02)
            cands = sorted(((x, z) for x in xs for z in zs),
                           key=lambda p: (round(p[0] ** 2 + p[1] ** 2, 9), p))
            for (x, z) in cands:
                fp_local = shp_box(x - w / 2, z - d / 2, x + w / 2, z + d / 2)
                if not local.contains(fp_local):
                    continue
                world_xz = rotate_xz(np.array([[x, z]]), host.transform.yaw_deg)[0] + \
                    np.array([host.transform.position[0], host.transform.position[2]])
                fp_world = Polygon(rotate_xz(np.array(fp_local.exterior.coords), host.transform.yaw_deg)
                                   + [host.transform.position[0], host.transform.position[2]])
                if any(fp_world.intersection(t).area > 1e-8 for t in taken):
                    continue
                res = assets.resolve(r.name, r.dimensions, seed=seed, attributes=r.attributes)
                y = host.transform.position[1] + reg.height
                _add_object(b, r, res, "small", (world_xz[0], y, world_xz[1]), host.transform.yaw_deg,
                            SupportRef(region_id=rid, parent_id=host.id))
                if not any(x.id == rid for x in b.regions):
                    b.regions.append(SupportRegion(id=rid, kind="surface", owner_id=host.id, height=reg.height,
                                                   polygon=[tuple(p) for p in reg.polygon], clearance=reg.clearance,
                                                   is_top=reg.is_top, area=float(local.area)))
                return True
    return False

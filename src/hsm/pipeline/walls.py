"""Wall and ceiling levels.

Walls: each wall is a support region in its own ``(u, v)`` plane (u along the
wall from its start vertex, v above the floor). Doors, windows and furniture
within 1.5 m are projected onto it as blocked spans; wall motifs (a painting, a
row of frames, a grid of posters) are placed by the same DFS solver on a 0.1 m
grid. Ceiling: the room polygon, solved the same way.
"""

from __future__ import annotations

import numpy as np
from shapely.geometry import box as shp_box

from .. import categories as cats
from .. import knowledge
from ..conventions import pose_matrix
from ..errors import LayoutError
from ..layout import LayoutItem
from ..layout.dfs import solve_layout
from ..layout.problems import ceiling_problem, wall_problem
from ..layout.types import SolverConfig
from ..planner.schema import ObjectRequirement, RequirementPlan
from ..relations import Rel, Side, info, world_side_vector
from ..scene import SupportRef
from .compose import BuiltMotif, Member, build_group
from .options import GenerateOptions
from .state import SceneState

WALL_GAP = 0.005
"""Gap (m) between a wall object's back and its wall."""


def center_height(name: str) -> float:
    """Preferred height (m) of a wall object's centre: its type's ``wall_height`` in the knowledge base (or its
    parent's), else the lexicon's eye level (1.55 m)."""
    return knowledge.current().wall_height(name)


def _wall_motif(st: SceneState, r: ObjectRequirement, options: GenerateOptions) -> list[BuiltMotif]:
    if options.use_motifs and r.amount > 1:
        return build_group(st, "wall_horizontal_row", [Member(r, r.amount)], wall=True, description=r.description)
    out = []
    for _ in range(r.amount):
        out.extend(build_group(st, "single", [Member(r, 1)], wall=True, description=r.description))
    return out


def _faced_by(st: SceneState, plan: RequirementPlan, r: ObjectRequirement) -> tuple[int, float, float] | None:
    """(wall, u, 0) where the front ray of the floor object that faces this wall object ("a sofa facing the
    TV") meets a wall."""
    found = _facing_object(st, plan, r)
    return None if found is None else (found[0], found[1], 0.0)


def _facing_object(st: SceneState, plan: RequirementPlan, r: ObjectRequirement):
    """(wall, u, floor object) for a face_to relation between this wall object and a floor object."""
    for rel in plan.relations:
        if rel.relation != Rel.FACE_TO:
            continue
        other = rel.subject if rel.target == r.id else rel.target if rel.subject == r.id else None
        found = [o for o in st.objects if other is not None and o.requirement_id == other and o.level == "floor"]
        if not found:
            continue
        # many copies facing the same way (rows of seats): the ray from their middle
        yaw = found[0].transform.yaw_deg
        same = [o for o in found if abs((o.transform.yaw_deg - yaw + 180.0) % 360.0 - 180.0) < 1.0]
        if len(same) > 1:
            mid = np.mean([[o.transform.position[0], o.transform.position[2]] for o in same], axis=0)
            hit = _ray_from(st, mid, yaw)
            if hit is not None:
                return hit[0], hit[1], same[0]
        for obj in found:
            hit = _ray_to_wall(st, obj)
            if hit is not None:
                return hit[0], hit[1], obj
    return None


FACING_OVERLAP = 0.1
"""A wall object facing a floor object ("a TV facing the sofa") hangs with its bottom this far (m) below the
floor object's top: their heights overlap, so each one's front rays reach the other (SceneEval's face_to casts
them horizontally) -- a seated viewer's TV height."""


def _ray_to_wall(st: SceneState, obj) -> tuple[int, float] | None:
    """First wall (index, u) hit by the ray from an object's centre along its front."""
    return _ray_from(st, np.array([obj.transform.position[0], obj.transform.position[2]]), obj.transform.yaw_deg)


def _ray_from(st: SceneState, o: np.ndarray, yaw: float) -> tuple[int, float] | None:
    """First wall (index, u) hit by the ray from floor point ``o`` (x, z) along the front of ``yaw`` degrees."""
    from ..conventions import front_vector

    f = front_vector(yaw)
    d = np.array([f[0], f[2]])
    best = None
    for w in st.room.walls():
        e = w.end - w.start
        m = np.array([[d[0], -e[0]], [d[1], -e[1]]])
        if abs(np.linalg.det(m)) < 1e-9:
            continue
        t, s = np.linalg.solve(m, w.start - o)
        if t > 0 and 0 <= s <= 1 and (best is None or t < best[0]):
            best = (t, w.index, float(s * w.length))
    return None if best is None else (best[1], best[2])


def _above_target(st: SceneState, plan: RequirementPlan, r: ObjectRequirement) -> tuple[int, float, float] | None:
    """(wall, u, top) of the floor object a wall object should hang above ("a mirror above the sink"); the piece
    the text puts it on or above comes before the wall a seat faces ("a TV on its stand" and "a sofa facing the
    TV": the TV hangs above its stand)."""
    for rel in plan.relations:
        if rel.subject != r.id or rel.relation not in (Rel.ABOVE, Rel.NEXT_TO, Rel.ON_TOP) or rel.target is None:
            continue
        for obj in st.objects:
            if obj.requirement_id != rel.target or obj.level != "floor":
                continue
            c = np.array([obj.transform.position[0], obj.transform.position[2]])
            best = None
            for w in st.room.walls():
                n = float((c - w.start) @ w.inward)
                u = float((c - w.start) @ w.direction)
                if 0 <= u <= w.length and (best is None or n < best[0]):
                    best = (n, w.index, u)
            if best is not None:
                return best[1], best[2], obj.top() if rel.relation in (Rel.ABOVE, Rel.ON_TOP) else 0.0
    faced = _faced_by(st, plan, r)
    if faced is not None:
        return faced
    if not any(rel.subject == r.id and rel.target is not None for rel in plan.relations):
        return _group_target(st, r)
    return None


def _group_target(st: SceneState, r: ObjectRequirement) -> tuple[int, float, float] | None:
    """(wall, u, top) above the piece a wall object's functional group puts it on (a TV above its stand,
    ``groups.yaml``), when the text relates it to nothing: the wall behind the nearest such piece."""
    from .groups import home_group

    kb = knowledge.current()
    present = sorted({o.category for o in st.objects if o.level == "floor"})
    home = home_group(kb, r.name, present) if r.name in kb else None
    if home is None or home[1].ref is None or not home[1].on_top:
        return None
    for obj in st.objects:
        if obj.level != "floor" or obj.category not in kb or not kb.is_a(obj.category, home[1].ref):
            continue
        c = np.array([obj.transform.position[0], obj.transform.position[2]])
        best = None
        for w in st.room.walls():
            n = float((c - w.start) @ w.inward)
            u = float((c - w.start) @ w.direction)
            if 0 <= u <= w.length and (best is None or n < best[0]):
                best = (n, w.index, u)
        if best is not None and best[0] <= obj.dimensions[2] / 2 + 0.3:
            return best[1], best[2], obj.top()
    return None


def _side_target(st: SceneState, plan: RequirementPlan, r: ObjectRequirement, width: float
                 ) -> tuple[int, float, float | None] | None:
    """(wall, u, centre height or ``None``) for a wall object on one side of a placed object ("a clock to the
    left of the mirror"): beside the reference's side (:mod:`hsm.relations.sides`) on the reference's wall (a
    wall object, at its height) or on the wall nearest to it (a floor object)."""
    for rel in plan.relations:
        side = info(rel.relation).side
        if rel.subject != r.id or rel.target is None or side not in (Side.LEFT, Side.RIGHT):
            continue
        for obj in st.objects:
            if obj.requirement_id != rel.target or obj.level not in ("wall", "floor"):
                continue
            c = np.array([obj.transform.position[0], obj.transform.position[2]])
            d = world_side_vector(side, obj.transform.yaw_deg)[[0, 2]]
            p = c + d * (obj.dimensions[0] / 2 + SIDE_GAP + width / 2)
            walls = st.room.walls()
            if obj.level == "wall" and obj.support is not None and obj.support.region_id.startswith("wall_"):
                w = walls[int(obj.support.region_id.split("_")[1])]
                return w.index, float((p - w.start) @ w.direction), obj.bottom() + obj.dimensions[1] / 2
            best = min(walls, key=lambda w: float((c - w.start) @ w.inward))
            return best.index, float((p - best.start) @ best.direction), None
    return None


SIDE_GAP = 0.1
"""Gap (m) between a wall object and the object it hangs beside."""


def _wall_order(plan: RequirementPlan, reqs: list[ObjectRequirement]) -> list[ObjectRequirement]:
    """References first: a wall object placed beside another wall object comes after it."""
    ids = {r.id for r in reqs}
    after = {rel.subject for rel in plan.relations if rel.target in ids and rel.subject in ids
             and info(rel.relation).side in (Side.LEFT, Side.RIGHT)}
    return sorted(reqs, key=lambda r: r.id in after)


def _footprints(st: SceneState) -> list[tuple[np.ndarray, float]]:
    return [(o.footprint(), o.top()) for o in st.objects if o.level == "floor" and not cats.is_floor_covering(o.category)]


def place_walls(st: SceneState, plan: RequirementPlan, reqs: list[ObjectRequirement], options: GenerateOptions,
                required: bool = True) -> None:
    room = st.room
    walls = room.walls()
    order = sorted(range(len(walls)), key=lambda i: (-walls[i].length, i))
    for r in _wall_order(plan, reqs):
        target = _above_target(st, plan, r)
        facing = _facing_object(st, plan, r)
        for bm in _wall_motif(st, r, options):
            w_, h_, d_ = bm.arrangement.dims
            v_c = center_height(r.name)
            if facing is not None:
                v_c = min(v_c, max(facing[2].top() - FACING_OVERLAP + h_ / 2, h_ / 2 + 0.05))
            tries = order
            init_u = None
            beside = _side_target(st, plan, r, w_)
            if beside is not None:
                wi, init_u, v_side = beside
                v_c = v_side if v_side is not None else v_c
                tries = [wi] + [i for i in order if i != wi]
            elif target is not None:
                wi, init_u, top = target
                v_c = max(v_c, top + 0.15 + h_ / 2)
                tries = [wi] + [i for i in order if i != wi]
            v_c = min(v_c, room.height - 0.05 - h_ / 2)
            spot = None
            for wi in tries:
                item = LayoutItem(id="w", width=w_, depth=h_, initial=(init_u if init_u is not None and wi == tries[0]
                                                                       else walls[wi].length / 2, v_c),
                                  initial_yaw=0.0, required=required)
                try:
                    problem = wall_problem(room, wi, [item], footprints=_footprints(st), protrusion=d_)
                except LayoutError:
                    continue
                problem.obstacles.extend(_wall_objects_on(st, wi))
                res = solve_layout(problem, SolverConfig(seed=st.seed))
                if "w" in res.placements:
                    p = res.placements["w"]
                    spot = (wi, p.x, p.z)
                    break
            if spot is None:
                for m in bm.members:
                    if required:
                        st.report.add_unplaced(name=m.req.name, requested=m.amount, level="wall", stage="layout",
                                               reason="no free wall span (doors, windows and furniture block "
                                                      "every wall)", requirement_id=m.req.id)
                    else:
                        st.report.warn(f"extra {m.req.name} not added: no free wall span")
                continue
            wi, u, v = spot
            w = walls[wi]
            base = w.point_at(u) + w.inward * (d_ / 2 + WALL_GAP)
            origin = pose_matrix((base[0], v - h_ / 2, base[1]), w.facing_yaw)
            st.add_motif(bm, origin, "wall", SupportRef(region_id=f"wall_{wi}"), requested=required)


def _wall_objects_on(st: SceneState, wi: int):
    """Wall objects already on wall ``wi`` as blocked boxes in its (u, v) plane, 5 cm margin."""
    w = st.room.walls()[wi]
    out = []
    for o in st.objects:
        if o.level != "wall" or not o.support or o.support.region_id != f"wall_{wi}":
            continue
        u = (o.footprint() - w.start) @ w.direction
        out.append(shp_box(u.min() - 0.05, o.bottom() - 0.05, u.max() + 0.05, o.top() + 0.05))
    return out


def _hang_over(st: SceneState, plan: RequirementPlan, r: ObjectRequirement) -> list[tuple[float, float]]:
    """Floor positions a ceiling object should hang over ("pendant lights above the island"), spread along
    the target's long side when there are several."""
    for rel in plan.relations:
        if rel.subject != r.id or rel.target is None or rel.relation not in (Rel.ABOVE, Rel.HANG_FROM_CEILING,
                                                                             Rel.ON_TOP, Rel.NEXT_TO):
            continue
        for obj in st.objects:
            if obj.requirement_id == rel.target and obj.level == "floor":
                fp = obj.footprint()
                c = fp.mean(axis=0)
                e1, e2 = fp[1] - fp[0], fp[3] - fp[0]
                axis = e1 if np.linalg.norm(e1) >= np.linalg.norm(e2) else e2
                n = r.amount
                return [tuple(c + axis * ((k + 0.5) / n - 0.5)) for k in range(n)]
    return []


def place_ceiling(st: SceneState, plan: RequirementPlan, reqs: list[ObjectRequirement], options: GenerateOptions,
                  required: bool = True) -> None:
    room = st.room
    built: list[BuiltMotif] = []
    initial: list[tuple[float, float] | None] = []
    for r in reqs:
        spots = _hang_over(st, plan, r)
        for k in range(r.amount):
            for bm in build_group(st, "single", [Member(r, 1)], description=r.description):
                built.append(bm)
                initial.append(spots[k] if k < len(spots) else None)
    if not built:
        return
    items = [LayoutItem(id=f"c{k}", width=bm.arrangement.dims[0], depth=bm.arrangement.dims[2], required=required,
                        initial=None if init is None else (float(init[0]), float(init[1])))
             for k, (bm, init) in enumerate(zip(built, initial))]
    res = solve_layout(ceiling_problem(room, items), SolverConfig(seed=st.seed))
    for it, bm in zip(items, built):
        p = res.placements.get(it.id)
        if p is None:
            for m in bm.members:
                if required:
                    st.report.add_unplaced(name=m.req.name, requested=1, level="ceiling", stage="layout",
                                           reason=res.unplaced.get(it.id, "no room left on the ceiling"),
                                           requirement_id=m.req.id)
            continue
        h = bm.arrangement.dims[1]
        origin = pose_matrix((p.x, room.height - h, p.z), p.yaw_deg)
        st.add_motif(bm, origin, "ceiling", SupportRef(region_id="ceiling"), requested=required)

"""Grid DFS layout solver (HSM supplement, "DFS Solver"), with real backtracking.

Motifs are placed largest footprint first (a motif after the targets of its relations). For
each motif :class:`~hsm.layout.candidates.CandidateGenerator` evaluates every grid point ×
orientation at once and returns the best ``top_k`` verified candidates under the paper's score

    σ = α [1 − |p − p0| / D_init]+  +  δ_edge β [1 − φ_wall / D_wall]+

plus the soft relations to motifs already placed. They are explored depth first; a motif
without candidates makes the search backtrack.

1. Strict search: hard wall alignment, backtracking within a node budget (``max_nodes``); it stops
   at the first complete layout (optionally refined within ``improve_nodes`` more nodes).
2. If that fails: a pass that skips what does not fit and lets wall-aligned motifs without a
   free wall span stand elsewhere (reported as ``<id>#wall``), then a bottom-left packing pass
   that wins only by placing more motifs. Both are greedy (at most one node per motif).

Every budget is counted in DFS nodes, never in seconds: the same problem and seed give the same
layout on an idle and on a busy machine. (``SolverConfig.stop`` is an optional external stop test,
for benchmarks only; generation never sets it.)

Every motif not placed is reported with its reason; the score is always finite.
"""

from __future__ import annotations

import math
import time

import numpy as np

from ..conventions import normalize_yaw
from .candidates import Cands, CandidateGenerator, Placed
from .relations import relation_score
from .types import LayoutProblem, LayoutResult, Placement, SolverConfig, SolverStats
from .walkways import WalkwayChecker


WALK_WIDEN = 10
"""With the walkway check, this many times ``top_k`` candidates are ranked; the first ``top_k`` that keep
every walkway are explored."""
WALK_SPREAD = 0.3
"""A candidate this close (m, same yaw) to one that cut a walkway is passed over: it would most likely cut it
too, and the search looks further away instead."""


class _Stop(Exception):
    """The node budget is spent (or the caller's stop test fired)."""


def _improve(solver: CandidateGenerator, todo: list[int], best: dict, dfs) -> None:
    """Anytime refinement after the first complete layout (limited discrepancy search).

    Level by level, each other top candidate replaces the best layout's choice there and the
    rest is completed depth first; the best-scoring complete layout is kept.
    """
    try:
        for level in range(len(todo)):
            prefix = list(best["placed"][:level])
            chosen = best["placed"][level]
            for (x, z, yaw, wall, score) in solver.candidates(todo[level], prefix, relax=False):
                if (x, z, yaw) == (chosen.x, chosen.z, chosen.yaw):
                    continue
                dfs(level + 1, [*prefix, Placed(todo[level], x, z, yaw, wall, score)], {}, False)
    except _Stop:
        pass


def placement_order(solver: CandidateGenerator) -> list[int]:
    """Largest footprint first, except that a motif comes after the targets of its relations
    (Kahn's order with area priority; a cycle is broken at its largest motif)."""
    n = len(solver.items)
    key = {k: (-solver.items[k].item.area, solver.items[k].item.id) for k in range(n)}
    deps = {k: set() for k in range(n)}
    for rels in solver.rel_by_item.values():
        for (s, t, *_) in rels:
            deps[s].add(t)
    done: list[int] = []
    left = set(range(n))
    while left:
        ready = [k for k in left if not (deps[k] & left)]
        k = min(ready or left, key=key.__getitem__)
        done.append(k)
        left.discard(k)
    return done


def solve_layout(problem: LayoutProblem, config: SolverConfig | None = None) -> LayoutResult:
    """Place ``problem.items`` in ``problem.region``; every item not placed is reported with the reason.

    Deterministic for a given problem and ``config.seed``. Never returns a NaN score.
    """
    cfg = config or SolverConfig()
    t_start = time.perf_counter()
    solver = CandidateGenerator(problem, cfg)
    stats = SolverStats()
    order = placement_order(solver)
    unplaced: dict[str, str] = {}
    todo = []
    for k in order:
        it = solver.items[k].item
        if solver.statically_impossible(k):
            unplaced[it.id] = (f"{it.width:.2f} × {it.depth:.2f} m fits nowhere in the {problem.kind} region "
                               f"(too large for every free spot, even with nothing else placed)")
        else:
            todo.append(k)
    best: dict = {"placed": [], "score": -math.inf, "skipped": {}}
    walk = _walkway_checker(problem, solver)
    walk_mode = ["all"]

    def walk_on(k: int) -> bool:
        """Keep the walkways when placing item ``k``: always in the strict search; afterwards only for items
        the text did not ask for (a requested object is rather placed, and the cut walkway reported)."""
        return walk_mode[0] == "all" or not solver.items[k].item.required

    def snapshot(placed: list[Placed], skipped: dict[int, str]) -> None:
        sc = sum(q.score for q in placed)
        if (len(placed), sc) > (len(best["placed"]), best["score"]):
            best["placed"], best["score"], best["skipped"] = list(placed), sc, dict(skipped)

    def dfs(level: int, placed: list[Placed], skipped: dict[int, str], allow_skip: bool) -> bool:
        if stats.nodes >= stats.nodes_limit or (cfg.stop is not None and cfg.stop()):
            snapshot(placed, skipped)
            stats.node_budget_hit = stats.nodes >= stats.nodes_limit
            stats.stopped = not stats.node_budget_hit
            raise _Stop
        if level == len(todo):
            snapshot(placed, skipped)
            return True
        k = todo[level]
        check = walk is not None and walk_on(k)
        if check and solver.items[k].item.access:
            # poses whose own access points the walkway cannot reach even now are dropped before ranking, and
            # more candidates are ranked, as some of them will still cut a walkway
            reach = walk.field([(q.idx, q.x, q.z, q.yaw) for q in placed])
            cands = solver.candidates(k, placed, relax=allow_skip, limit=WALK_WIDEN * cfg.top_k,
                                      keep=lambda c: walk.own_needs_met(reach, k, c.x, c.z, c.yaw))
        else:
            cands = solver.candidates(k, placed, relax=allow_skip, limit=WALK_WIDEN * cfg.top_k if check else None)
        tried = 0
        cut: list[tuple[float, float, float]] = []
        for (x, z, yaw, wall, score) in cands:
            if tried >= cfg.top_k:
                break
            if cut and any(abs(x - cx) < WALK_SPREAD and abs(z - cz) < WALK_SPREAD and yaw == cy for cx, cz, cy in cut):
                continue
            stats.nodes += 1
            placed.append(Placed(k, x, z, yaw, wall, score))
            if check and not walk.ok([(q.idx, q.x, q.z, q.yaw) for q in placed]):
                placed.pop()
                stats.walk_rejected += 1
                cut.append((x, z, yaw))
                continue
            tried += 1
            if dfs(level + 1, placed, skipped, allow_skip):
                return True
            placed.pop()
            stats.backtracks += 1
        if tried == 0:
            if allow_skip:  # the leaf this pass reaches records the layout with the reason
                it = solver.items[k].item
                skipped[k] = (f"every free spot of {it.width:.2f} × {it.depth:.2f} m left would cut the "
                              f"{walk.raster.spec.width:.1f} m walkway from the door" if cands and walk else
                              f"no free spot of {it.width:.2f} × {it.depth:.2f} m left after placing "
                              f"{len(placed)} larger motifs")
                return dfs(level + 1, placed, skipped, allow_skip)
            snapshot(placed, skipped)
        return False

    free_area = solver.space.free.area
    need = sum(solver.items[k].item.area for k in todo if not solver.items[k].item.ignore_collision)
    complete = False
    wall_need = sum(solver.items[k].item.width for k in todo if solver.items[k].wall_mode)
    wall_have = sum(w.length for w in problem.walls)
    if need <= free_area + 1e-9 and wall_need <= wall_have + 1e-9:
        stats.nodes_limit = cfg.max_nodes
        try:
            complete = dfs(0, [], {}, False)
        except _Stop:
            pass
    if not complete and walk is not None and any(solver.items[k].item.required for k in todo) \
            and need <= free_area + 1e-9 and wall_need <= wall_have + 1e-9 and not stats.stopped:
        # no complete layout keeps every walkway: the requested objects come first, the cut walkways are reported
        walk_mode[0] = "extras"
        best.update(placed=[], score=-math.inf, skipped={})
        stats.nodes_limit = stats.nodes + cfg.max_nodes
        stats.node_budget_hit = False
        try:
            complete = dfs(0, [], {}, False)
        except _Stop:
            pass
    if complete:
        stats.strict = True
        stats.time_to_first_complete_s = time.perf_counter() - t_start
        if cfg.improve_nodes > 0 and not stats.stopped:
            stats.nodes_limit = stats.nodes + cfg.improve_nodes
            _improve(solver, todo, best, dfs)
    else:
        walk_mode[0] = "extras"
        phase1 = (list(best["placed"]), best["score"])
        best.update(placed=[], score=-math.inf, skipped={})
        # greedy passes (a motif without candidates is skipped, so the first leaf ends them): at most
        # one node per motif each, whatever the strict search left
        stats.nodes_limit = stats.nodes + len(todo) * max(cfg.top_k, 1) + 1
        try:
            dfs(0, [], {}, True)
        except _Stop:
            pass
        if len(best["placed"]) < len(todo) and not stats.stopped:
            # a packing pass (bottom-left) may fit more; it only wins by placing more motifs
            normal = dict(best)
            best.update(placed=[], score=-math.inf, skipped={})
            solver.pack = True
            stats.nodes_limit = stats.nodes + len(todo) * max(cfg.top_k, 1) + 1
            try:
                dfs(0, [], {}, True)
            except _Stop:
                pass
            solver.pack = False
            if len(best["placed"]) <= len(normal["placed"]):
                best.clear()
                best.update(normal)
            else:
                best["placed"] = _rescore(solver, best["placed"])
        if len(phase1[0]) > len(best["placed"]):
            best.update(placed=phase1[0], score=phase1[1], skipped={})
        if len(best["placed"]) == len(todo):
            complete = True   # everything placed, some wall-aligned motifs perhaps away from the walls
            stats.time_to_first_complete_s = time.perf_counter() - t_start
    result = LayoutResult()
    placed_idx = set()
    for q in best["placed"]:
        rec = solver.items[q.idx]
        placed_idx.add(q.idx)
        result.placements[rec.item.id] = Placement(rec.item.id, q.x, q.z, normalize_yaw(q.yaw), q.wall if q.wall >= 0 else None)
        if rec.item.against_wall and q.wall < 0:
            unplaced[rec.item.id + "#wall"] = "no free wall span; placed away from the walls"
    for k in todo:
        if k not in placed_idx:
            it = solver.items[k].item
            why = best["skipped"].get(k)
            if why is None:
                why = (f"no free spot of {it.width:.2f} × {it.depth:.2f} m left "
                       f"({_stop_reason(stats)} after {stats.nodes} nodes)")
            unplaced[it.id] = why
    result.unplaced = unplaced
    if walk is not None:
        for k, label in walk.failures([(q.idx, q.x, q.z, q.yaw) for q in best["placed"]]):
            result.walkways_cut.setdefault(solver.items[k].item.id if k >= 0 else "", []).append(label)
        for k, labels in sorted(walk.inside.items()):
            result.walkways_inside[solver.items[k].item.id] = list(labels)
    score = float(sum(q.score for q in best["placed"]))
    result.score = score if math.isfinite(score) else 0.0
    result.relation_scores = _final_relation_scores(solver, best["placed"])
    stats.complete = complete
    stats.time_s = time.perf_counter() - t_start
    result.stats = stats
    return result


def _walkway_checker(problem: LayoutProblem, solver: CandidateGenerator) -> WalkwayChecker | None:
    """The walkway test of ``problem`` (``None`` when there is nothing to keep reachable or no door)."""
    spec = problem.walkway
    if spec is None or not spec.starts or not (spec.fixed or any(it.access for it in problem.items)):
        return None
    items = [(r.item.solid_parts or ((0.0, 0.0, 0.0, r.hw, r.hd),), r.item.ignore_collision, r.item.access,
              r.hd if r.wall_mode else None) for r in solver.items]
    return WalkwayChecker(problem.region, spec, items)


def _rescore(solver: CandidateGenerator, placed: list[Placed]) -> list[Placed]:
    """Give placements found by the packing pass their regular scores (in placement order)."""
    out: list[Placed] = []
    for q in placed:
        rec = solver.items[q.idx]
        c = Cands(np.array([q.x]), np.array([q.z]), np.array([q.yaw]), np.array([q.wall]))
        sc = float(solver._score(c, rec, q.idx, out, q.wall >= 0)[0])
        out.append(Placed(q.idx, q.x, q.z, q.yaw, q.wall, sc))
    return out


def _stop_reason(stats: SolverStats) -> str:
    if stats.stopped:
        return "stopped by the caller"
    if stats.node_budget_hit:
        return "node budget spent"
    return "search exhausted"


def _final_relation_scores(solver: CandidateGenerator, placed: list[Placed]) -> dict[str, float]:
    by_idx = {q.idx: q for q in placed}
    out = {}
    ids = {it.item.id: k for k, it in enumerate(solver.items)}
    for r in solver.p.relations:
        key = f"{r.subject} {r.kind} {r.target}"
        s, t = by_idx.get(ids[r.subject]), by_idx.get(ids[r.target])
        if s is None or t is None:
            out[key] = 0.0
            continue
        sp = tuple(np.array([v]) for v in (s.x, s.z, s.yaw, solver.items[s.idx].hw, solver.items[s.idx].hd))
        tp = tuple(np.array([v]) for v in (t.x, t.z, t.yaw, solver.items[t.idx].hw, solver.items[t.idx].hd))
        out[key] = float(relation_score(r.kind, sp, tp, r.distance_range)[0])
    return out

"""DFS layout solver: exact invariants on random and adversarial problems."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import Point, Polygon, box

from hsm.layout import LayoutItem, LayoutProblem, Relation, SolverConfig, WallSpec, solve_layout
from hsm.layout.geometry import FreeSpace, rects_overlap
from hsm.layout.problems import ceiling_problem, floor_problem, wall_problem
from hsm.room import Opening, Room, rectangle_room

TOL = 1e-6


def walls_of(poly: Polygon) -> list[WallSpec]:
    c = list(poly.exterior.coords)[:-1]
    ccw = poly.exterior.is_ccw
    out = []
    for i in range(len(c)):
        a, b = np.array(c[i]), np.array(c[(i + 1) % len(c)])
        d = (b - a) / np.linalg.norm(b - a)
        n = np.array([-d[1], d[0]]) if ccw else np.array([d[1], -d[0]])
        out.append(WallSpec(i, tuple(a), tuple(b), tuple(n)))
    return out


def check_invariants(problem: LayoutProblem, result, cfg: SolverConfig) -> None:
    items = {it.id: it for it in problem.items}
    assert math.isfinite(result.score)
    # nothing dropped silently
    for iid in items:
        assert (iid in result.placements) != (iid in result.unplaced), iid
    for key, why in result.unplaced.items():
        assert why.strip()
        assert key.split("#")[0] in items
    region = problem.region.buffer(TOL)
    fps = {iid: p.footprint(items[iid]) for iid, p in result.placements.items()}
    for iid, fp in fps.items():
        assert region.contains(fp), f"{iid} leaves the region"
        for ob in problem.obstacles:
            assert fp.intersection(ob).area < 1e-6, f"{iid} overlaps a fixed obstacle"
    ids = sorted(fps)
    for i, a in enumerate(ids):
        for b in ids[i + 1:]:
            if items[a].ignore_collision or items[b].ignore_collision:
                continue
            assert fps[a].intersection(fps[b]).area < 1e-6, f"{a} overlaps {b}"
    walls = {w.index: w for w in problem.walls}
    for iid, p in result.placements.items():
        it = items[iid]
        if it.against_wall and iid + "#wall" not in result.unplaced:
            assert p.wall_id is not None
            w = walls[p.wall_id]
            if it.wall_id is not None:
                assert p.wall_id == it.wall_id
            front = np.array([math.sin(math.radians(p.yaw_deg)), math.cos(math.radians(p.yaw_deg))])
            assert front @ np.array(w.inward) > 0.999
            back = np.array([p.x, p.z]) - front * it.depth / 2
            seg_d = Point(back).distance(Polygon([w.start, w.end, w.end]).exterior)
            assert seg_d <= cfg.wall_gap + 1e-6


def random_items(rng, n, max_side=1.6, wall_frac=0.4):
    return [LayoutItem(id=f"it{k}", width=float(rng.uniform(0.3, max_side)), depth=float(rng.uniform(0.3, max_side)),
                       against_wall=bool(rng.random() < wall_frac)) for k in range(n)]


SHAPES = {
    "rect": Polygon([(0, 0), (5, 0), (5, 4), (0, 4)]),
    "narrow": Polygon([(0, 0), (8, 0), (8, 1.2), (0, 1.2)]),
    "L": Polygon([(0, 0), (6, 0), (6, 3), (3, 3), (3, 6), (0, 6)]),
    "concave_U": Polygon([(0, 0), (6, 0), (6, 5), (4, 5), (4, 2), (2, 2), (2, 5), (0, 5)]),
    "slanted": Polygon([(0, 0), (5, 0), (6, 4), (1, 5)]),
    "holes": Polygon([(0, 0), (6, 0), (6, 6), (0, 6)], holes=[[(2, 2), (3, 2), (3, 3), (2, 3)],
                                                              [(4, 4), (5, 4), (5, 4.6), (4, 4.6)]]),
}


@pytest.mark.parametrize("shape", sorted(SHAPES))
@pytest.mark.parametrize("seed", [0, 1])
def test_random_problems_keep_every_invariant(shape, seed):
    rng = np.random.default_rng(100 * seed + len(shape))
    poly = SHAPES[shape]
    items = random_items(rng, 8)
    obstacles = [box(0.5, 0.0, 1.5, 1.0)] if shape != "narrow" else [box(0.5, 0.0, 1.5, 0.6)]
    problem = LayoutProblem(region=poly, items=items, walls=walls_of(poly), obstacles=obstacles)
    cfg = SolverConfig(seed=seed)
    result = solve_layout(problem, cfg)
    check_invariants(problem, result, cfg)


def test_more_furniture_than_fits_reports_the_rest():
    poly = Polygon([(0, 0), (3, 0), (3, 3), (0, 3)])
    items = [LayoutItem(id=f"b{k}", width=1.2, depth=1.0) for k in range(12)]
    problem = LayoutProblem(region=poly, items=items, walls=walls_of(poly))
    cfg = SolverConfig()
    result = solve_layout(problem, cfg)
    check_invariants(problem, result, cfg)
    assert 0 < len(result.placements) < 12
    assert len(result.placements) + len(result.unplaced) == 12
    assert all("no free spot" in why for why in result.unplaced.values())
    # 9 m² room: at most 7 such footprints (1.2 m²) fit by area
    assert len(result.placements) <= 7


def test_tight_problem_needs_backtracking():
    # two 1 x 1.5 boxes fill a 2 x 1.5 room only when the first one moves to a side
    poly = box(0, 0, 2, 1.5)
    items = [LayoutItem(id="a", width=1.0, depth=1.5, initial=(0.8, 0.75)),
             LayoutItem(id="b", width=1.0, depth=1.5)]
    problem = LayoutProblem(region=poly, items=items, walls=walls_of(poly), orientations=(0.0,))
    result = solve_layout(problem, SolverConfig())
    assert set(result.placements) == {"a", "b"}
    assert result.stats.complete and result.stats.strict and result.stats.backtracks > 0
    check_invariants(problem, result, SolverConfig())


def test_item_larger_than_region_is_reported_immediately():
    poly = box(0, 0, 3, 3)
    problem = LayoutProblem(region=poly, items=[LayoutItem(id="huge", width=4.0, depth=1.0),
                                                LayoutItem(id="ok", width=1.0, depth=1.0)], walls=walls_of(poly))
    result = solve_layout(problem)
    assert "ok" in result.placements
    assert "fits nowhere" in result.unplaced["huge"]


def test_same_seed_same_layout_and_seed_only_breaks_ties():
    rng = np.random.default_rng(7)
    poly = SHAPES["L"]
    items = random_items(rng, 10)
    problem = LayoutProblem(region=poly, items=items, walls=walls_of(poly))
    r1 = solve_layout(problem, SolverConfig(seed=3))
    r2 = solve_layout(problem, SolverConfig(seed=3))
    assert {k: (p.x, p.z, p.yaw_deg) for k, p in r1.placements.items()} == \
        {k: (p.x, p.z, p.yaw_deg) for k, p in r2.placements.items()}
    assert r1.unplaced == r2.unplaced and r1.score == r2.score


def test_door_box_stays_clear_and_wall_items_touch_their_wall():
    room = rectangle_room(4.0, 3.5)
    items = [LayoutItem(id="bed", width=1.6, depth=2.0, against_wall=True, wall_id=2),
             LayoutItem(id="wardrobe", width=1.2, depth=0.6, against_wall=True),
             LayoutItem(id="desk", width=1.2, depth=0.6, against_wall=True),
             LayoutItem(id="rug", width=2.0, depth=1.4, ignore_collision=True)]
    problem = floor_problem(room, items)
    result = solve_layout(problem)
    check_invariants(problem, result, SolverConfig())
    assert set(result.placements) == {"bed", "wardrobe", "desk", "rug"}
    assert result.placements["bed"].wall_id == 2
    door = room.door_clearance_boxes()[0]
    for iid, p in result.placements.items():
        assert p.footprint(next(i for i in items if i.id == iid)).intersection(door).area < 1e-6


def test_cross_motif_relation_desk_faces_bed():
    room = rectangle_room(5.0, 4.0)
    items = [LayoutItem(id="bed", width=1.6, depth=2.0, against_wall=True),
             LayoutItem(id="desk", width=1.2, depth=0.6, against_wall=True)]
    rel = [Relation("desk", "face_to", "bed")]
    result = solve_layout(floor_problem(room, items, relations=rel))
    assert result.relation_scores["desk face_to bed"] == 1.0
    # without the relation the same problem need not satisfy it: the score key exists only with it
    plain = solve_layout(floor_problem(room, items))
    assert plain.relation_scores == {}


def test_initial_position_is_honoured_when_free():
    poly = box(0, 0, 5, 5)
    items = [LayoutItem(id="t", width=1.0, depth=0.6, initial=(1.3, 3.7), initial_yaw=30.0)]
    result = solve_layout(LayoutProblem(region=poly, items=items))
    p = result.placements["t"]
    assert (p.x, p.z, p.yaw_deg) == pytest.approx((1.3, 3.7, 30.0))


def test_wall_region_avoids_openings_and_furniture():
    room = Room(vertices=[(0, 0), (0, 4), (5, 4), (5, 0)], height=2.7,
                windows=[Opening(id="w", kind="window", wall=1, position=2.5, width=1.2, height=1.2, sill=0.9)])
    sofa = (np.array([[0.5, 3.0], [2.5, 3.0], [2.5, 3.9], [0.5, 3.9]]), 0.9)
    items = [LayoutItem(id="tv", width=1.2, depth=0.7, initial=(2.5, 1.4)),
             LayoutItem(id="clock", width=0.4, depth=0.4, initial=(1.0, 1.9))]
    problem = wall_problem(room, 1, items, footprints=[sofa])
    result = solve_layout(problem)
    check_invariants(problem, result, SolverConfig())
    assert set(result.placements) == {"tv", "clock"}
    win = box(2.5 - 0.6, 0.9, 2.5 + 0.6, 2.1)
    for iid, p in result.placements.items():
        fp = p.footprint(next(i for i in items if i.id == iid))
        assert fp.intersection(win).area < 1e-9
        assert p.yaw_deg == 0.0


def test_ceiling_and_surface_grids():
    room = rectangle_room(4.0, 4.0)
    lamps = [LayoutItem(id=f"l{k}", width=0.5, depth=0.5) for k in range(3)]
    r = solve_layout(ceiling_problem(room, lamps))
    assert len(r.placements) == 3
    table = LayoutProblem(region=box(-0.4, -0.3, 0.4, 0.3), kind="surface",
                          items=[LayoutItem(id=f"cup{k}", width=0.08, depth=0.08) for k in range(6)])
    rs = solve_layout(table)
    assert len(rs.placements) == 6
    xs = [p.x for p in rs.placements.values()]
    # 0.01 m grid on furniture surfaces
    assert all(abs(round(x * 100) - x * 100) < 1e-6 for x in xs)


def test_bad_input_is_rejected_clearly():
    with pytest.raises(ValueError, match="positive"):
        LayoutItem(id="x", width=0.0, depth=1.0)
    with pytest.raises(ValueError, match="unknown item"):
        LayoutProblem(region=box(0, 0, 1, 1), items=[LayoutItem(id="a", width=0.2, depth=0.2)],
                      relations=[Relation("a", "near", "b")])
    with pytest.raises(ValueError, match="unknown relation"):
        Relation("a", "hugs", "b")


def test_geometry_helpers_agree_with_shapely():
    rng = np.random.default_rng(5)
    poly = SHAPES["holes"]
    fs = FreeSpace(poly, [box(0, 0, 1, 1)], 0.05)
    n = 300
    cx, cz = rng.uniform(0, 6, n), rng.uniform(0, 6, n)
    yaw = rng.choice([0.0, 90.0, 33.0, -120.0], n)
    hw, hd = rng.uniform(0.1, 1.0, n), rng.uniform(0.1, 1.0, n)
    got = fs.contains_exact(cx, cz, yaw, hw, hd)
    from hsm.conventions import footprint_corners
    free = poly.difference(box(0, 0, 1, 1)).buffer(1e-6)
    want = np.array([free.contains(Polygon(footprint_corners((cx[i], cz[i]), 2 * hw[i], 2 * hd[i], yaw[i])))
                     for i in range(n)])
    assert (got == want).all()
    a = (cx[:40], cz[:40], yaw[:40], hw[:40], hd[:40])
    b = (cx[40:80], cz[40:80], yaw[40:80], hw[40:80], hd[40:80])
    ov = rects_overlap(a, b)
    for i in range(40):
        pa = Polygon(footprint_corners((a[0][i], a[1][i]), 2 * a[3][i], 2 * a[4][i], a[2][i]))
        for j in range(40):
            pb = Polygon(footprint_corners((b[0][j], b[1][j]), 2 * b[3][j], 2 * b[4][j], b[2][j]))
            area = pa.intersection(pb).area
            if area > 1e-4 or area == 0.0:
                assert ov[i, j] == (area > 0), (i, j, area)


def test_raster_shortcut_matches_exact_test_on_rectilinear_regions():
    rng = np.random.default_rng(11)
    poly = SHAPES["L"]
    fs = FreeSpace(poly, [box(1.0, 0.0, 2.0, 1.0)], 0.05)
    assert fs.raster_exact
    n = 400
    args = (rng.uniform(0, 6, n), rng.uniform(0, 6, n), rng.choice([0.0, 90.0, 180.0, -90.0], n),
            np.round(rng.uniform(0.1, 1.0, n), 2), np.round(rng.uniform(0.1, 1.0, n), 2))
    assert (fs.contains(*args) == fs.contains_exact(*args)).all()
    assert not FreeSpace(SHAPES["slanted"], [], 0.05).raster_exact


def test_window_clearance_is_optional():
    room = rectangle_room(3.0, 3.0, windows=1)
    items = [LayoutItem(id=f"c{k}", width=0.8, depth=0.5, against_wall=True) for k in range(6)]
    with_clear = floor_problem(room, items, window_clearance=True)
    assert len(with_clear.obstacles) == len(room.doors) + len(room.windows)
    r = solve_layout(with_clear)
    check_invariants(with_clear, r, SolverConfig())
    assert len(solve_layout(floor_problem(room, items)).placements) >= len(r.placements)


def test_area_feasible_but_geometrically_impossible_problem_ends_with_a_reason():
    # four 1.3 x 0.75 boxes (3.9 m²) cannot tile a 2 x 2 room (1.3 + 0.75 > 2 on every axis)
    poly = box(0, 0, 2, 2)
    items = [LayoutItem(id=f"b{k}", width=1.3, depth=0.75) for k in range(4)]
    problem = LayoutProblem(region=poly, items=items, walls=walls_of(poly))
    cfg = SolverConfig(max_nodes=300)
    r = solve_layout(problem, cfg)
    check_invariants(problem, r, cfg)
    assert not r.stats.complete
    assert len(r.placements) == 2 and len(r.unplaced) == 2
    assert not r.stats.stopped   # ended by the search or its node budget, never by a clock
    assert solve_layout(problem, cfg).placements.keys() == r.placements.keys()


def test_an_external_stop_is_honoured_and_everything_is_reported():
    poly = SHAPES["rect"]
    items = random_items(np.random.default_rng(2), 6)
    problem = LayoutProblem(region=poly, items=items, walls=walls_of(poly))
    cfg = SolverConfig(stop=lambda: True)
    r = solve_layout(problem, cfg)
    check_invariants(problem, r, cfg)
    assert r.stats.stopped and not r.stats.complete and r.stats.nodes == 0
    assert len(r.unplaced) == 6
    assert all("stopped by the caller" in why for key, why in r.unplaced.items() if "#" not in key)


def test_budgets_are_nodes_not_seconds(monkeypatch):
    """A clock that jumps 100 s at every reading (a machine a million times slower) changes nothing."""
    import time

    poly = SHAPES["L"] if "L" in SHAPES else SHAPES["rect"]
    items = random_items(np.random.default_rng(5), 8)
    problem = LayoutProblem(region=poly, items=items, walls=walls_of(poly), obstacles=[box(0.5, 0.0, 1.5, 1.0)])
    cfg = SolverConfig(max_nodes=200, improve_nodes=50)
    idle = solve_layout(problem, cfg)
    ticks = iter(range(10**9))
    monkeypatch.setattr(time, "perf_counter", lambda: 100.0 * next(ticks))
    busy = solve_layout(problem, cfg)
    assert {k: (p.x, p.z, p.yaw_deg) for k, p in busy.placements.items()} == \
        {k: (p.x, p.z, p.yaw_deg) for k, p in idle.placements.items()}
    assert busy.unplaced == idle.unplaced and busy.stats.nodes == idle.stats.nodes


def test_grid_minkowski_fill_blocks_overlaps_but_allows_touching():
    from hsm.layout.candidates import CandidateGenerator, Placed

    poly = box(0, 0, 4, 4)
    items = [LayoutItem(id="blocker", width=1.0, depth=1.0), LayoutItem(id="m", width=1.0, depth=0.6)]
    gen = CandidateGenerator(LayoutProblem(region=poly, items=items), SolverConfig())
    placed = [Placed(0, 1.5, 1.5, 0.0, -1, 0.0)]
    c = gen._grid_free(gen.items[1], placed)
    got = {(round(x, 6), round(z, 6), y) for x, z, y in zip(c.x, c.z, c.yaw)}
    # every grid pose is free of the blocker exactly when its footprint does not overlap it
    from hsm.layout.geometry import rects_overlap
    X, Z = np.meshgrid(gen.xs, gen.zs, indexing="ij")
    for y in gen.items[1].yaws:
        n = X.size
        ov = rects_overlap((X.ravel(), Z.ravel(), np.full(n, y), np.full(n, 0.5), np.full(n, 0.3)),
                           (np.array([1.5]), np.array([1.5]), np.array([0.0]), np.array([0.5]), np.array([0.5])))[:, 0]
        static = gen._grid_stack(gen.items[1])[gen.items[1].yaws.index(y)].ravel()
        for k in range(n):
            key = (round(X.ravel()[k], 6), round(Z.ravel()[k], 6), y)
            assert (key in got) == (bool(static[k]) and not ov[k]), key
    assert (0.5, 1.5, 0.0) in got and (2.5, 1.5, 0.0) in got      # touching the blocker's sides
    assert (0.6, 1.5, 0.0) not in got


def test_refinement_after_first_layout_never_lowers_the_score():
    room = rectangle_room(5.0, 4.0)
    items = [LayoutItem(id="sofa", width=2.0, depth=0.9, against_wall=True),
             LayoutItem(id="table", width=1.1, depth=0.6),
             LayoutItem(id="tv", width=1.6, depth=0.45, against_wall=True),
             LayoutItem(id="chair", width=0.8, depth=0.8)]
    rels = [Relation("table", "in_front_of", "sofa"), Relation("tv", "face_to", "sofa"),
            Relation("chair", "around", "table")]
    problem = floor_problem(room, items, relations=rels)
    first = solve_layout(problem, SolverConfig())
    better = solve_layout(problem, SolverConfig(improve_nodes=200))
    assert better.stats.complete and better.score >= first.score - 1e-9
    assert better.stats.nodes > first.stats.nodes
    again = solve_layout(problem, SolverConfig(improve_nodes=200))
    assert {k: (p.x, p.z, p.yaw_deg) for k, p in again.placements.items()} == \
        {k: (p.x, p.z, p.yaw_deg) for k, p in better.placements.items()}
    check_invariants(problem, better, SolverConfig())

"""Holodeck's floor problems: our solver against Holodeck's own predicates."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hsm.cli import app
from hsm.layout.holodeck import (HolodeckProblem, holds, judge, layout_is_valid, load_problem, parse_constraints,
                                 run_bench, _objects_cm)
from hsm.layout.types import LayoutResult, Placement
from shapely.geometry import Polygon

BENCH = Path(__file__).resolve().parents[1] / ".." / "shared" / "bench" / "layout"
# the fewest constraints Holodeck's own solver met on each problem (peer_systems.md §1.4)
HOLODECK_SAT = {"problem_rect_5": 15, "problem_rect_10": 28, "problem_rect_20": 46, "problem_L_10": 26}


def problems():
    if not BENCH.is_dir():
        return []
    return sorted(BENCH.glob("*.json"))


@pytest.mark.parametrize("path", problems(), ids=lambda p: p.stem)
def test_every_object_placed_validly_and_at_least_holodecks_constraints(path):
    rec = run_bench(path)
    hp = load_problem(path)
    assert rec["placed"] == rec["total"] == len(hp.objects)
    assert layout_is_valid(hp, rec) == []
    assert rec["constraints_satisfied"] >= HOLODECK_SAT[path.stem]
    assert rec["constraints_total"] == sum(1 for cs in hp.constraints.values() for c in cs if c.name != "middle")
    assert rec["time_to_first_complete_s"] <= rec["time_s"]


def test_cli_prints_one_json_object():
    paths = problems()
    if not paths:
        pytest.skip("shared/bench/layout not present")
    res = CliRunner().invoke(app, ["layout-bench", str(paths[0]), "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.output)
    assert set(out) == {"placed", "total", "time_to_first_complete_s", "time_s", "constraints_satisfied",
                        "constraints_total", "placements"}
    for name, (xz, rot) in out["placements"].items():
        assert len(xz) == 2 and rot in (0, 90, 180, 270)


def test_cli_bad_problem_is_one_line_error(tmp_path):
    bad = tmp_path / "p.json"
    bad.write_text("{not json")
    res = CliRunner().invoke(app, ["layout-bench", str(bad), "--json"])
    assert res.exit_code == 2
    assert "not valid JSON" in res.output


def test_parser_follows_holodeck():
    text = ("sofa | edge\ncoffee table | middle | near, sofa | in front of, sofa | face to, sofa\n"
            "lamp | middle | around, coffee table | near, ghost\nghost | edge")
    c = parse_constraints(text, ["sofa", "coffee table", "lamp", "ghost"])
    assert [x.name for x in c["coffee table"]] == ["middle", "near", "in front of", "center aligned", "face to"]
    # around = near + face to; a target that is not listed earlier is dropped
    assert [(x.name, x.target) for x in c["lamp"]] == [("middle", None), ("near", "coffee table"),
                                                        ("face to", "coffee table")]


def _hp():
    return HolodeckProblem(vertices_cm=[(0, 0), (0, 600), (600, 600), (600, 0)],
                           objects=[("sofa", (200.0, 90.0)), ("table", (100.0, 60.0))],
                           constraints=parse_constraints("sofa | edge\ntable | middle | in front of, sofa | "
                                                         "face to, sofa | near, sofa", ["sofa", "table"]))


def test_judge_with_hand_placed_layout():
    hp = _hp()
    # sofa against the z = 0 wall facing +z; table 1 m in front of it facing the sofa
    good = LayoutResult(placements={"sofa": Placement("sofa", 3.0, 0.46, 0.0),
                                    "table": Placement("table", 3.0, 1.6, 180.0)})
    assert judge(hp, good) == (5, 5)
    # table facing away, off-centre by 40 cm (> Holodeck's 30 cm grid): in front of, aligned, face to fail
    bad = LayoutResult(placements={"sofa": Placement("sofa", 3.0, 0.46, 0.0),
                                   "table": Placement("table", 3.4, 1.6, 0.0)})
    assert judge(hp, bad) == (2, 5)
    # a dropped object fails all its constraints
    dropped = LayoutResult(placements={"sofa": Placement("sofa", 3.0, 0.46, 0.0)})
    assert judge(hp, dropped) == (1, 5)


def test_edge_predicate_is_back_within_10cm():
    hp = _hp()
    room = Polygon(hp.vertices_cm)
    for z, want in ((0.46, True), (0.54, True), (0.56, False)):
        objs = _objects_cm(hp, LayoutResult(placements={"sofa": Placement("sofa", 3.0, z, 0.0)}))
        assert holds(hp.constraints["sofa"][0], objs["sofa"], None, room, hp.grid_cm) is want

"""``hsm regions`` CLI and the hand-annotated external set (skipped without ../shared)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import shapely
import trimesh
from typer.testing import CliRunner

from hsm.cli import app
from hsm.regions import REASONS

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO / ".." / "shared"
ANN = REPO / "tests" / "data" / "regions" / "annotations.json"


def _shelf(tmp_path: Path) -> Path:
    parts = [trimesh.creation.box(extents=(0.8, 0.02, 0.4)) for _ in range(3)]
    for k, p in enumerate(parts):
        p.apply_translation([1.0, 0.01 + 0.4 * k, 0.0])
    sides = [trimesh.creation.box(extents=(0.02, 0.82, 0.4)) for _ in range(2)]
    sides[0].apply_translation([1.0 - 0.41, 0.41, 0])
    sides[1].apply_translation([1.0 + 0.41, 0.41, 0])
    path = tmp_path / "shelf.glb"
    trimesh.Scene(trimesh.util.concatenate(parts + sides)).export(path)
    return path


def test_cli_json_is_one_object_in_file_frame(tmp_path):
    r = CliRunner().invoke(app, ["regions", str(_shelf(tmp_path)), "--json"])
    assert r.exit_code == 0, r.output
    data = json.loads(r.stdout)
    assert list(data) == ["regions"]
    regs = data["regions"]
    assert [round(x["height"], 3) for x in regs] == [0.02, 0.42, 0.82]
    for x in regs:
        assert {"id", "height", "polygon", "clearance", "is_top", "area"} <= set(x)
        xs = [p[0] for p in x["polygon"]]
        assert min(xs) >= 0.58 - 1e-6 and max(xs) <= 1.42 + 1e-6  # not re-centred (x in 0.58..1.42)
    assert [x["is_top"] for x in regs] == [False, False, True]
    assert regs[0]["clearance"] == pytest.approx(0.38, abs=2e-3)


def test_cli_plot_and_text(tmp_path):
    png = tmp_path / "out" / "regions.png"
    r = CliRunner().invoke(app, ["regions", str(_shelf(tmp_path)), "--plot", str(png)])
    assert r.exit_code == 0, r.output
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "3 regions" in r.stdout


@pytest.mark.parametrize("args", [["nope.glb"], ["{shelf}", "--up", "x"], ["{shelf}", "--plot", "a.jpg"]])
def test_cli_errors_are_one_line_exit_2(tmp_path, args):
    shelf = str(_shelf(tmp_path))
    r = CliRunner().invoke(app, ["regions"] + [a.format(shelf=shelf) for a in args])
    assert r.exit_code == 2
    err = r.stderr if hasattr(r, "stderr") else r.output
    assert err.strip().startswith("error:") and len(err.strip().splitlines()) == 1


def test_cli_all_lists_rejected_candidates_with_reasons(tmp_path):
    shelf = tmp_path / "shelf_rail.glb"
    rail = trimesh.creation.box(extents=(0.8, 0.02, 0.04))
    rail.apply_translation([1.0, 0.1, 0.25])  # a 4 cm rail in front of the shelf
    parts = [trimesh.load(_shelf(tmp_path), force="mesh"), rail]
    trimesh.Scene(trimesh.util.concatenate(parts)).export(shelf)
    r = CliRunner().invoke(app, ["regions", str(shelf), "--json", "--all"])
    assert r.exit_code == 0, r.output
    data = json.loads(r.stdout)
    assert list(data) == ["regions", "rejected"]
    assert data["rejected"] and {d["reason"] for d in data["rejected"]} <= set(REASONS)
    for d in data["rejected"]:
        assert {"height", "area", "centroid", "reason", "detail", "polygon"} <= set(d) and len(d["polygon"]) >= 3
    text = CliRunner().invoke(app, ["regions", str(shelf), "--all"]).stdout
    assert "rejected at y=0.110 m" in text and "narrow: no 15 cm square fits (widest about 4.0 cm)" in text


def test_annotations_file_is_well_formed():
    data = json.loads(ANN.read_text())
    objs = data["objects"]
    assert len(objs) >= 30
    kinds = " ".join(o["kind"] for o in objs)
    for word in ("hutch", "TV stand", "stretcher", "rails", "stool", "doors", "shelves", "plank", "books",
                 "backrest", "pedestal", "caps"):
        assert word in kinds, word
    # every false-region kind of the rule is annotated somewhere, with the reason the rule gives
    assert {r["reason"] for o in objs for r in o["rejected"]} == set(REASONS)
    shelves = sorted(r["height"] for o in objs for r in o["regions"] if not r["is_top"])
    assert shelves[0] < 0.15 and shelves[-1] > 2.0  # shelves of all heights, bottom shelves included
    for o in objs:
        png = ANN.parent / o["preview"]
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", o["preview"]
        for r in o["regions"]:
            p = shapely.Polygon(r["polygon"], r["holes"])
            assert len(r["polygon"]) >= 3 and r["clearance"] >= 0.05 and isinstance(r["is_top"], bool)
            assert p.area >= 0.01 and not p.buffer(-0.075 + 1e-4, join_style="mitre").is_empty  # holds 15 cm
        for rj in o["rejected"]:
            assert rj["reason"] in REASONS and len(rj["window"]) == 4


class _G:
    def __init__(self, r):
        self.height, self.polygon, self.holes = r["height"], r["polygon"], r.get("holes", [])
        self.clearance, self.is_top = r["clearance"], r["is_top"]


@pytest.fixture(scope="module")
def external():
    """(annotation, extraction report) of every annotated object (about 20 s)."""
    if not (SHARED / "assets_external").is_dir():
        pytest.skip("../shared/assets_external not available")
    from hsm.regions import extract_regions_report, load_mesh_file

    out = []
    for o in json.loads(ANN.read_text())["objects"]:
        p = SHARED / "assets_external" / o["file"]
        if p.is_file():
            out.append((o, extract_regions_report(load_mesh_file(p))))
    return out


def test_external_set_meets_targets(external):
    """Precision >= 0.90, recall >= 0.95, mean volume IoU >= 0.85 (the paper's metric) on the annotated set."""
    from hsm.regions.metrics import aggregate, score_object

    assert len(external) >= 30
    a = aggregate([score_object(res.regions, [_G(r) for r in o["regions"]]) for o, res in external])
    assert a.precision >= 0.90 and a.recall >= 0.95 and a.mean_iou >= 0.85, a


def test_every_annotated_rejection_is_explained(external):
    """Each candidate the annotators rejected is no region, and is listed with the annotated reason."""
    for o, res in external:
        for rj in o["rejected"]:
            x0, x1, z0, z1 = rj["window"]
            win = shapely.box(x0, z0, x1, z1)
            for r in res.regions:
                if abs(r.height - rj["y"]) <= 0.01:
                    assert r.shape().intersection(win).area <= 0.1 * win.area, (o["file"], rj, r.id)
            why = [d for d in res.dropped if abs(d.height - rj["y"]) <= 0.015 and d.shape().intersects(win)]
            assert rj["reason"] in {d.reason for d in why}, (o["file"], rj, sorted({d.reason for d in why}))


@pytest.mark.slow
@pytest.mark.skipif(not (SHARED / "assets_external").is_dir(), reason="../shared/assets_external not available")
def test_every_external_asset_extracts_without_crash():
    """All 181 glb/gltf files: regions or a clean InputError, never another exception (run: pytest -m slow)."""
    from hsm.errors import InputError
    from hsm.regions import extract_regions_report, load_mesh_file

    files = sorted((SHARED / "assets_external").rglob("*.gl[bt]*"))
    files = [f for f in files if f.suffix in (".glb", ".gltf")]
    assert len(files) > 100
    refused = []
    for f in files:
        try:
            res = extract_regions_report(load_mesh_file(f))
        except InputError:
            refused.append(f.name)
            continue
        for r in res.regions:
            assert r.area > 0 and r.clearance >= 0.05 and len(r.polygon) >= 3
    assert len(refused) <= 0.02 * len(files), refused  # a real asset pack is read, not refused

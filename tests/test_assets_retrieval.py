"""Retrieval: category filter, text similarity, bounded-scale size match; AssetLibrary with a catalogue."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh
from typer.testing import CliRunner

from hsm.assets import AssetLibrary
from hsm.assets.indexer import index_folder
from hsm.assets.retrieval import MAX_SCALE, best_scale, retrieve, search
from hsm.cli import app

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared"
EXTERNAL = SHARED / "assets_external"


def _glb(path: Path, extents, color=(120, 80, 50, 255)) -> None:
    m = trimesh.creation.box(extents=extents)
    m.visual.face_colors = color
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(m.export(file_type="glb"))


@pytest.fixture(scope="module")
def pack(tmp_path_factory):
    root = tmp_path_factory.mktemp("pack")
    items = [("small_sofa", "sofa", (1.5, 0.8, 0.85), "small grey fabric sofa"),
             ("big_sofa", "sofa", (2.6, 0.9, 1.0), "large red leather sofa"),
             ("red_armchair", "armchair", (0.9, 0.9, 0.9), "red armchair"),
             ("oak_bookcase", "bookcase", (0.9, 1.9, 0.35), "tall oak bookcase with five shelves"),
             ("tiny_cube", "box", (0.2, 0.2, 0.2), "cardboard box")]
    for name, _, ext, _ in items:
        _glb(root / f"{name}.glb", ext)
    (root / "manifest.json").write_text(json.dumps({"entries": [
        {"file": f"{n}.glb", "category": c, "description": d} for n, c, _, d in items]}))
    return root


@pytest.fixture(scope="module")
def catalog(pack):
    return index_folder(pack, embedder="auto")


def test_best_scale_is_bounded():
    assert best_scale(np.array([1.0, 1, 1]), np.array([2.0, 2, 2])) == pytest.approx(MAX_SCALE)
    assert best_scale(np.array([1.0, 1, 1]), np.array([0.1, 0.1, 0.1])) == pytest.approx(1 / MAX_SCALE)
    assert best_scale(np.array([1.0, 2, 1]), np.array([1.1, 2.2, 1.1])) == pytest.approx(1.1)


def test_category_filter_then_size_match(catalog):
    m, _ = retrieve(catalog, "sofa", "sofa", (2.5, 0.9, 1.0))
    assert m.entry.name == "big_sofa" and m.scale == pytest.approx(best_scale(np.array([2.6, 0.9, 1.0]),
                                                                             np.array([2.5, 0.9, 1.0])))
    m, _ = retrieve(catalog, "sofa", "sofa", (1.4, 0.8, 0.8))
    assert m.entry.name == "small_sofa"
    # never another category when the wanted one exists, however similar the text
    m, _ = retrieve(catalog, "sofa", "red armchair", (0.9, 0.9, 0.9))
    assert m.entry.category == "sofa"


def test_text_similarity_ranks_within_category(catalog):
    res = search(catalog, "large red leather sofa", None, category="sofa")
    assert [r.entry.name for r in res][:1] == ["big_sofa"]
    assert res[0].similarity >= res[1].similarity


def test_missing_category_or_bad_size_falls_back(catalog):
    m, why = retrieve(catalog, "bathtub", "bathtub", (1.7, 0.6, 0.75))
    assert m is None and "no bathtub" in why
    m, why = retrieve(catalog, "box", "box", (2.0, 2.0, 2.0))
    assert m is None and "off the wanted size" in why


def test_library_uses_the_pack_first_and_procedural_for_the_rest(catalog):
    lib = AssetLibrary(catalog=catalog)
    r = lib.resolve("couch", (2.5, 0.9, 1.0), seed=0)
    assert r.ref.source == "catalog" and r.ref.id.endswith("big_sofa")
    assert 1 / MAX_SCALE <= r.ref.scale <= MAX_SCALE
    assert np.allclose(r.mesh.extents, r.dimensions)
    assert np.allclose(r.dimensions, np.array([2.6, 0.9, 1.0]) * r.ref.scale)
    again = AssetLibrary(catalog=catalog).mesh_for(r.ref, r.dimensions)
    assert np.allclose(again.vertices, r.mesh.vertices)
    b = lib.resolve("bookcase", (0.9, 1.9, 0.35))
    assert b.ref.source == "catalog" and b.regions and b.regions[0].is_top
    t = lib.resolve("bathtub", (1.7, 0.6, 0.75))
    assert t.ref.source == "procedural" and t.substitution is not None
    assert "no bathtub" in t.substitution.reason
    # a scene referencing a catalogue asset without the catalogue is drawn as a box, and logged
    plain = AssetLibrary()
    box = plain.mesh_for(r.ref, r.dimensions)
    assert np.allclose(box.extents, r.dimensions) and plain.log


def test_retrieval_is_deterministic(catalog):
    a = [m.entry.id for m in search(catalog, "sofa", (2.0, 0.85, 0.9))]
    b = [m.entry.id for m in search(catalog, "sofa", (2.0, 0.85, 0.9))]
    assert a == b


def test_cli_index_search_sheet(pack, tmp_path):
    runner = CliRunner()
    cat = tmp_path / "catalog.json"
    r = runner.invoke(app, ["assets", "index", str(pack), "-o", str(cat), "--embedder", "lexical"])
    assert r.exit_code == 0, r.output
    assert cat.is_file() and "indexed 5 models" in r.output
    r = runner.invoke(app, ["assets", "search", "leather couch", "--catalog", str(cat), "--dims", "2.5", "0.9", "1",
                            "--json"])
    assert r.exit_code == 0, r.output
    res = json.loads(r.output)["results"]
    assert res[0]["id"].endswith("big_sofa") and all(x["category"] == "sofa" for x in res)
    r = runner.invoke(app, ["assets", "search", "bookcase", "--json"])
    assert r.exit_code == 0 and json.loads(r.output)["results"][0]["category"] == "bookshelf"
    png = tmp_path / "sheet.png"
    r = runner.invoke(app, ["assets", "sheet", "--catalog", str(cat), "-o", str(png), "--tile", "64"])
    assert r.exit_code == 0, r.output
    from PIL import Image

    img = np.asarray(Image.open(png))
    assert img.shape[1] == 12 * 64 and len(np.unique(img.reshape(-1, 3), axis=0)) > 10


@pytest.mark.parametrize("args,needle", [
    (["assets", "index", "/nonexistent/folder", "-o", "x.json"], "does not exist"),
    (["assets", "search", "sofa", "--catalog", "/nonexistent.json"], "does not exist"),
    (["assets", "search", "  "], "empty"),
    (["assets", "search", "sofa", "--dims", "1", "0", "1"], "positive"),
    (["assets", "sheet", "-o", "sheet.jpg"], "PNG"),
])
def test_cli_bad_input_is_one_line_error(args, needle, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = CliRunner().invoke(app, args)
    assert r.exit_code == 2
    lines = [x for x in r.output.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("error:") and needle in lines[0]


def test_generate_with_external_pack(tmp_path):
    if not EXTERNAL.is_dir():
        pytest.skip("shared/assets_external is not available")
    runner = CliRunner()
    cat = tmp_path / "ext.json"
    assert runner.invoke(app, ["assets", "index", str(EXTERNAL), "-o", str(cat), "-q", "--embedder",
                              "lexical"]).exit_code == 0
    out = tmp_path / "scene"
    r = runner.invoke(app, ["generate", "a bedroom with a bed, a nightstand, a wardrobe and a crib", "-o", str(out),
                            "--assets", str(cat), "-q"])
    assert r.exit_code == 0, r.output
    scene = json.loads((out / "scene.json").read_text())
    src = {o["category"]: o["asset"]["source"] for o in scene["objects"]}
    assert src.get("bed") == "catalog" and src.get("wardrobe") == "catalog"
    assert src.get("crib") == "procedural"  # the pack has no crib
    assert any(s["requested"] == "crib" for s in scene["report"]["substitutions"])
    assert (out / "scene.glb").stat().st_size > 10_000

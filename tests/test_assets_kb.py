"""The asset library and the knowledge base: every type has a real family, its parameters reach the builder,
unknown nouns get an approximate shape under their own name, ``--assets-only`` uses nothing but the pack."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh
from typer.testing import CliRunner

from hsm import categories as cats
from hsm import knowledge
from hsm.assets import AssetLibrary
from hsm.assets.approximate import approximate_type, category_label
from hsm.assets.base import GENERATORS
from hsm.assets.indexer import index_folder
from hsm.assets.library import AssetUnavailable
from hsm.assets.procedural import generate, generator_for
from hsm.cli import app


def test_knowledge_base_is_broad_and_every_type_has_a_registered_family():
    kb = knowledge.current()
    assert len(kb.objects) >= 400
    assert len(kb.rooms) >= 40
    assert sum(r.domain != "home" for r in kb.rooms.values()) >= 25
    for o in kb:
        fam, _ = generator_for(o.name)
        assert fam != "plain_box", o.name
        assert o.shape.family in GENERATORS or o.name in GENERATORS, (o.name, o.shape.family)


def test_shape_parameters_of_the_knowledge_base_reach_the_builder():
    parts = generate("vending_machine", cats.get("vending_machine").dims).mesh.metadata["parts"]
    assert "snack" in parts and "key" in parts and "glass" in parts
    assert "louvre" in generate("parcel_locker", cats.get("parcel_locker").dims, rows=["vent:3"]).mesh.metadata["parts"]
    # a user style overrides the knowledge base's parameter
    plain = generate("china_cabinet", cats.get("china_cabinet").dims, rows=["door:2"]).mesh.metadata["parts"]
    assert "glass" not in plain


def test_an_explicit_family_builds_a_category_outside_the_knowledge_base():
    a = generate("theremin", (0.6, 1.0, 0.4), seed=1, family="instrument", params={"form": "harp"})
    assert a.category == "theremin" and a.generator == "instrument"
    lo, hi = a.mesh.bounds
    assert np.allclose(hi - lo, (0.6, 1.0, 0.4), atol=1e-9)
    b = generate("theremin", (0.6, 1.0, 0.4), seed=1, family="instrument", params={"form": "harp"})
    assert np.array_equal(a.mesh.vertices, b.mesh.vertices)
    with pytest.raises(ValueError, match="unknown shape family"):
        generate("theremin", (0.6, 1.0, 0.4), family="no_such_family")


def test_approximate_type_keeps_the_noun_and_lets_the_head_noun_decide():
    a = approximate_type("Espresso Carts")
    assert a.category == "espresso_carts" and a.template.endswith("cart")
    assert a.shape.family in GENERATORS
    assert approximate_type("Espresso Carts") == a  # deterministic
    w = approximate_type("flux capacitor", "wall")
    assert w.kind == "wall" and knowledge.current().object(w.template).kind == "wall"
    assert w.object_type().name == "flux_capacitor" and "approximate shape" in w.object_type().description
    assert category_label("Théremin 2000!") == "theremin_2000" and category_label("3d thing") == "object_3d_thing"
    with pytest.raises(ValueError):
        approximate_type("  !! ")


def test_approximate_type_works_with_the_lexical_fallback(monkeypatch):
    from hsm.assets import embedding

    monkeypatch.setattr(embedding, "get_embedder", lambda kind="auto": embedding.LexicalEmbedder())
    a = approximate_type("hat rack")
    assert a.embedder == "lexical" and a.template.endswith("rack")


def test_the_library_builds_an_unknown_noun_as_itself_with_an_approximate_shape():
    lib = AssetLibrary()
    r = lib.resolve("theremin", (0.6, 1.0, 0.4), seed=2)
    assert r.category == "theremin" and r.substitution is None
    assert r.approximate is not None and r.approximate in knowledge.current()
    assert r.ref.source == "procedural" and r.ref.id == "theremin" and r.ref.params["like"] == r.approximate
    assert "approximate shape" in r.description
    assert np.allclose(r.mesh.extents, (0.6, 1.0, 0.4))
    again = AssetLibrary().mesh_for(r.ref, r.dimensions)  # a scene file alone rebuilds it
    assert np.array_equal(again.vertices, r.mesh.vertices)
    assert any("approximate shape" in line for line in lib.log)


def _pack(tmp_path: Path) -> Path:
    pack = tmp_path / "pack"
    (pack / "models").mkdir(parents=True)
    m = trimesh.creation.box(extents=(1.6, 0.5, 2.0))
    m.apply_translation((0, 0.25, 0))
    (pack / "models" / "bed.glb").write_bytes(m.export(file_type="glb"))
    (pack / "manifest.json").write_text(json.dumps({"entries": [{"file": "models/bed.glb", "category": "bed"}]}))
    cat = index_folder(pack, embedder="lexical")
    out = tmp_path / "catalog.json"
    cat.save(out)
    return out


def test_assets_only_uses_nothing_but_the_pack(tmp_path):
    catalog = _pack(tmp_path)
    lib = AssetLibrary(catalog=catalog, assets_only=True)
    assert lib.missing("double bed") is None
    assert "has no nightstand" in (lib.missing("nightstand") or "")
    assert lib.resolve("bed", (1.6, 0.5, 2.0)).ref.source == "catalog"
    with pytest.raises(AssetUnavailable):
        lib.resolve("nightstand", (0.5, 0.55, 0.4))
    with pytest.raises(Exception, match="needs an asset catalogue"):
        AssetLibrary(assets_only=True)


def test_assets_only_reports_what_the_pack_lacks_and_places_the_rest(tmp_path):
    from hsm.pipeline import GenerateOptions
    from hsm.pipeline import generate as run

    catalog = _pack(tmp_path)
    lib = AssetLibrary(catalog=catalog, assets_only=True)
    opts = GenerateOptions(
        assets_catalog=str(catalog),
        assets_only=True,
        extra_objects=False,
        wall_and_ceiling=False,
        small_objects=False,
        use_optimizer=False,
    )
    scene = run("a bedroom with a bed and a nightstand", seed=0, options=opts, assets=lib)
    assert scene.objects and all(o.asset.source == "catalog" for o in scene.objects)
    lost = {u.name: u for u in scene.report.unplaced}
    assert "nightstand" in lost and lost["nightstand"].stage == "assets"
    assert "asset pack has no nightstand" in lost["nightstand"].reason


def test_cli_assets_list_and_family_sheet(tmp_path):
    runner = CliRunner()
    res = runner.invoke(app, ["assets", "list", "--json"])
    assert res.exit_code == 0, res.output
    data = json.loads(res.output)
    assert data["count"] >= 400 and data["count"] == len(data["categories"])
    row = next(r for r in data["categories"] if r["category"] == "cash_register")
    assert row["family"] == "countertop_appliance" and row["kind"] == "small" and row["placement"].startswith("on ")
    assert len(row["size"]["typical"]) == 3
    res = runner.invoke(app, ["assets", "list", "--family", "kiosk"])
    assert res.exit_code == 0 and "atm" in res.output and "vending_machine" not in res.output
    out = tmp_path / "kiosk.png"
    res = runner.invoke(app, ["assets", "sheet", "--family", "kiosk", "--tile", "48", "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    res = runner.invoke(app, ["assets", "sheet", "--family", "nope", "-o", str(tmp_path / "x.png")])
    assert res.exit_code == 2 and "no category" in res.stderr
    res = runner.invoke(app, ["generate", "a bed", "-o", str(tmp_path / "o"), "--assets-only"])
    assert res.exit_code == 2 and "--assets-only needs" in res.stderr

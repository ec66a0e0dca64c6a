"""Asset-pack indexing: manifests, HSSD-style metadata, normalisation, bad input, the external pack."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from hsm.assets.catalog import load_catalog, load_mesh
from hsm.assets.indexer import frame_rotation, index_folder, map_category
from hsm.errors import InputError

SHARED = Path(__file__).resolve().parents[1] / ".." / "shared"
EXTERNAL = SHARED / "assets_external"


def _glb(path: Path, extents=(0.4, 0.8, 0.3), offset=(0.0, 0.0, 0.0), color=(200, 30, 30, 255)) -> Path:
    m = trimesh.creation.box(extents=extents)
    m.apply_translation(offset)
    m.visual.face_colors = color
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(m.export(file_type="glb"))
    return path


def _write_manifest(folder: Path, entries: list[dict], **top) -> None:
    (folder / "manifest.json").write_text(json.dumps({"entries": entries, **top}))


def test_frame_rotation_maps_up_and_front():
    r = frame_rotation(np.array([0, 0, 1.0]), np.array([0, -1.0, 0]))
    assert np.allclose(r @ [0, 0, 1], [0, 1, 0]) and np.allclose(r @ [0, -1, 0], [0, 0, 1])
    assert np.isclose(np.linalg.det(r), 1.0)


def test_manifest_pack_is_normalised_to_metres_y_up_front_z(tmp_path):
    pack = tmp_path / "pack"
    # a Z-up, front -Y file in centimetres: 50 wide (x), 40 deep (y), 120 tall (z), off-centre
    m = trimesh.creation.box(extents=(50, 40, 120))
    m.apply_translation((10, -5, 80))
    (pack / "models").mkdir(parents=True)
    (pack / "models" / "tall.glb").write_bytes(m.export(file_type="glb"))
    _glb(pack / "models" / "chair.glb", (0.45, 0.9, 0.5), offset=(0.3, 0.45, 0.0))
    _write_manifest(pack, [
        {"file": "models/tall.glb", "name": "tallCabinet", "category": "cabinet", "up": [0, 0, 1],
         "front": "-y", "unit": 0.01},
        {"file": "models/chair.glb", "category_guess": "chair"},
    ])
    cat = index_folder(pack, embedder="lexical")
    assert cat.warnings == []
    by = {e.name: e for e in cat.entries}
    tall = by["tallCabinet"]
    assert tall.category == "cabinet" and tall.known
    assert tall.dimensions == pytest.approx((0.5, 1.2, 0.4), abs=1e-6)
    mesh = load_mesh(cat, tall)
    lo, hi = mesh.bounds
    assert np.allclose(hi - lo, (0.5, 1.2, 0.4), atol=1e-6)
    assert abs(lo[1]) < 1e-9 and abs(lo[0] + hi[0]) < 1e-9 and abs(lo[2] + hi[2]) < 1e-9
    chair = by["chair"]
    assert chair.category == "chair" and chair.dimensions == pytest.approx((0.45, 0.9, 0.5), abs=1e-6)
    assert tuple(load_mesh(cat, chair).visual.face_colors[0][:3]) != (170, 170, 170)  # colours kept


def test_catalog_round_trip_with_relative_root(tmp_path):
    pack = tmp_path / "pack"
    _glb(pack / "a.glb")
    cat = index_folder(pack, embedder="lexical")
    out = tmp_path / "cats" / "catalog.json"
    cat.save(out)
    again = load_catalog(out)
    assert not Path(json.loads(out.read_text())["root"]).is_absolute()
    assert again.root_path() == pack.resolve()
    assert [e.id for e in again.entries] == [e.id for e in cat.entries]
    assert np.allclose(load_mesh(again, again.entries[0]).extents, (0.4, 0.8, 0.3))


def test_hssd_style_metadata(tmp_path):
    pack = tmp_path / "hssd"
    m = trimesh.creation.box(extents=(1.6, 2.0, 0.5))  # z-up: 0.5 tall
    (pack / "objects" / "a").mkdir(parents=True)
    (pack / "objects" / "a" / "abc123.glb").write_bytes(m.export(file_type="glb"))
    _glb(pack / "objects" / "d" / "def456.glb", (0.5, 0.55, 0.4))
    (pack / "objects.csv").write_text("id,name,wnsynset,up,front\n"
                                      "abc123,Queen Bed,bed.n.01,\"0,0,1\",\"0,-1,0\"\n"
                                      "def456,Bedside,nightstand.n.01,,\n"
                                      "missing9,Ghost,chair.n.01,,\n")
    warnings = []
    cat = index_folder(pack, embedder="lexical", warn=warnings.append)
    by = {e.name: e for e in cat.entries}
    assert by["Queen Bed"].category == "bed" and by["Queen Bed"].source == "hssd"
    assert by["Queen Bed"].dimensions == pytest.approx((1.6, 0.5, 2.0), abs=1e-6)
    assert by["Bedside"].category == "nightstand"
    assert len(warnings) == 1 and "missing9" in warnings[0]


def test_bad_input_is_skipped_with_a_warning_naming_the_file(tmp_path, monkeypatch):
    pack = tmp_path / "pack"
    _glb(pack / "good.glb")
    (pack / "corrupt.glb").write_bytes(b"glTF\x02\x00\x00\x00garbage-bytes-not-a-model")
    (pack / "noise.obj").write_bytes(bytes(range(256)) * 4)
    box = trimesh.creation.box()
    v = box.vertices.copy()
    v[0, 1] = np.nan
    (pack / "nan.glb").write_bytes(trimesh.Trimesh(v, box.faces, process=False).export(file_type="glb"))
    (pack / "flat.obj").write_text("v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 2 3\nf 1 3 4\n")
    outside = _glb(tmp_path / "outside.glb")
    secret = tmp_path / "secret.bin"
    secret.write_bytes(b"\x00" * 64)
    gltf = {"asset": {"version": "2.0"}, "buffers": [{"uri": "../secret.bin", "byteLength": 64}],
            "bufferViews": [], "accessors": [], "meshes": []}
    (pack / "sneaky.gltf").write_text(json.dumps(gltf))
    try:
        (pack / "link.glb").symlink_to(outside)
    except OSError:
        pass
    _write_manifest(pack, [
        {"file": "good.glb", "category": "chair", "colour_scheme": "red"},
        {"file": "missing.glb", "category": "table"},
        {"file": "corrupt.glb", "category": "table"},
        {"file": "noise.obj", "category": "table"},
        {"file": "nan.glb", "category": "table"},
        {"file": "flat.obj", "category": "rug"},
        {"file": "../outside.glb", "category": "sofa"},
        {"file": "sneaky.gltf", "category": "sofa"},
        {"file": "link.glb", "category": "sofa"},
        {"file": "good.glb", "up": [0, 0, 0]},
    ])
    opened: list[str] = []
    real_load = trimesh.load

    def spy(path, *a, **k):
        opened.append(str(Path(path).resolve()))
        return real_load(path, *a, **k)

    monkeypatch.setattr(trimesh, "load", spy)
    warnings: list[str] = []
    cat = index_folder(pack, embedder="lexical", warn=warnings.append)
    assert [e.path for e in cat.entries] == ["good.glb"]
    text = "\n".join(warnings)
    for needle in ("colour_scheme", "missing.glb", "corrupt.glb", "noise.obj", "nan.glb", "flat.obj",
                   "outside.glb", "sneaky.gltf"):
        assert needle in text, needle
    assert "NaN" in text and "zero size" in text and "escapes" in text
    if (pack / "link.glb").is_symlink():
        assert "link.glb" in text
    assert all(Path(p).is_relative_to(pack.resolve()) for p in opened), opened
    assert cat.warnings == warnings


def test_bad_folder_and_catalogue_give_clear_errors(tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        index_folder(tmp_path / "nope")
    with pytest.raises(InputError, match="does not exist"):
        load_catalog(tmp_path / "nope.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(InputError, match="not a valid hsm catalogue"):
        load_catalog(bad)


def test_category_mapping_of_raw_labels():
    assert map_category("bookcase", "x") == ("bookshelf", True)
    assert map_category("chest_of_drawers.n.01", "x") == ("dresser", True)
    assert map_category("box (YCB grocery item)", "x") == ("box", True)
    assert map_category("", "loungeSofaCorner") == ("sofa", True)
    assert map_category("architecture", "wallHalf") == ("architecture", False)


# --- the external pack in ../shared (skipped when absent) ------------------------------------


@pytest.fixture(scope="module")
def external_catalog():
    if not EXTERNAL.is_dir():
        pytest.skip("shared/assets_external is not available")
    return index_folder(EXTERNAL, embedder="lexical")


def _manifest_entries():
    for m in sorted(EXTERNAL.glob("*/manifest.json")):
        for e in json.loads(m.read_text())["entries"]:
            yield m.parent.name, e


def test_external_pack_matches_its_manifests(external_catalog):
    cat = external_catalog
    assert cat.warnings == []
    by_path = {e.path: e for e in cat.entries}
    n = 0
    for pack, e in _manifest_entries():
        n += 1
        entry = by_path[f"{pack}/{e['file']}"]
        assert entry.dimensions == pytest.approx(tuple(e["extents_m"]), abs=2e-3), entry.path
        assert entry.category_raw == e["category_guess"]
    assert n == len(cat.entries) == 181
    # known furniture labels land on vocabulary categories
    cats_of = {e.category_raw: e.category for e in cat.entries}
    assert cats_of["bookcase"] == "bookshelf" and cats_of["office_chair"] == "office_chair"
    assert cats_of["refrigerator"] == "refrigerator" and cats_of["tv_stand"] == "tv_stand"


def test_external_meshes_load_normalised(external_catalog):
    cat = external_catalog
    for e in [x for x in cat.entries if x.path.endswith(("bookcaseOpen.glb", "Sofa.glb", "evo_bowl.gltf",
                                                         "006_mustard_bottle_textured.gltf"))]:
        m = load_mesh(cat, e)
        lo, hi = m.bounds
        assert np.allclose(hi - lo, e.dimensions, atol=1e-5)
        assert abs(lo[1]) < 1e-6 and abs(lo[0] + hi[0]) < 1e-6 and abs(lo[2] + hi[2]) < 1e-6


def test_a_tampered_catalogue_cannot_read_outside_its_pack(tmp_path):
    pack = tmp_path / "pack"
    _glb(pack / "a.glb")
    _glb(tmp_path / "outside.glb")
    cat = index_folder(pack, embedder="lexical")
    cat.entries[0].path = "../outside.glb"
    cat.entries[0].category = "chair"
    with pytest.raises(InputError, match="outside the pack"):
        load_mesh(cat, cat.entries[0])
    from hsm.assets import AssetLibrary

    lib = AssetLibrary(catalog=cat)
    r = lib.resolve("chair", (0.4, 0.8, 0.3))  # the only entry is unreadable: procedural fallback, logged
    assert r.ref.source == "procedural" and any("could not be loaded" in x for x in lib.log)

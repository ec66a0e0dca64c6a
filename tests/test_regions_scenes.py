"""Scenes built with the real asset pack put no small object on a rail, cap, step or fragment (slow).

The catalogue is indexed from ``../shared/assets_external`` (as ``hsm assets index`` does); each
scene is generated with it and checked by :mod:`support_check`: the surface under every small
object's centre is an upward face of its host, and wider than the object's footprint. A
negative control shows the check does catch an object put on a coffee table's 8 cm rail.
Run with ``pytest -m slow tests/test_regions_scenes.py`` (a few minutes on 2 cores).
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from support_check import check_scene  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
PACK = REPO / ".." / "shared" / "assets_external"
PROMPTS = [
    (
        "a living room with a sofa, a coffee table with a cup, a vase and a remote, a bookshelf with books and a "
        "plant, and a tv stand with a speaker",
        0,
    ),
    ("a dining room with a long wooden table with plates, glasses and a vase, a bench, chairs and a bookcase", 1),
    (
        "a bedroom with a double bed, two nightstands with lamps, a desk with a laptop and a mug, and a bookcase "
        "full of books",
        2,
    ),
]

pytestmark = [pytest.mark.slow, pytest.mark.skipif(not PACK.is_dir(), reason="../shared/assets_external not available")]


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    from hsm.assets import AssetLibrary
    from hsm.assets.indexer import index_folder

    out = tmp_path_factory.mktemp("catalog") / "catalog.json"
    index_folder(PACK).save(out)  # as `hsm assets index ../shared/assets_external -o catalog.json`
    return AssetLibrary(catalog=out), out


@pytest.mark.parametrize("text,seed", PROMPTS)
def test_small_objects_stand_on_real_surfaces(library, text, seed):
    from hsm.pipeline import GenerateOptions, generate

    lib, catalog = library
    scene = generate(text, seed=seed, options=GenerateOptions(assets_catalog=str(catalog)), assets=lib)
    assert any(o.asset.source == "catalog" for o in scene.objects)
    moved = _moved_by_optimiser(scene)
    rows = [r for r in check_scene(scene, lib) if r.object_id not in moved]
    assert len(rows) >= 5
    bad = [r for r in rows if not r.ok]
    assert not bad, bad


def _moved_by_optimiser(scene) -> set[str]:
    """Objects the scene optimiser moved after placing them on their region (``report.moved``): where
    they end up is the optimiser's doing, not the regions' (a vase pushed off a cabinet top)."""
    out = set()
    for line in scene.report.moved:
        ids, _, rest = line.partition("): moved (")
        shift = [float(v) for v in rest.split(")")[0].split(",")] if rest else [0.0]
        if any(abs(v) > 1e-3 for v in shift):
            out |= {t.strip() for t in ids.split("(", 1)[-1].split(",")}
    return out


def test_the_check_catches_an_object_on_a_rail(library):
    """A vase moved onto the 8 cm lower rail of Kenney's coffee table fails the width test."""
    from hsm.scene import AssetRef, Scene, SceneObject, SupportRef, Transform

    lib, _ = library
    table = SceneObject(
        id="coffee_table_0",
        category="coffee_table",
        description="coffee table",
        level="floor",
        asset=AssetRef(
            source="catalog",
            id="kenney_furniture_pack_1_0/models/tableCoffee",
            path="kenney_furniture_pack_1_0/models/tableCoffee.glb",
        ),
        transform=Transform(position=(0.0, 0.0, 0.0)),
        dimensions=(1.32, 0.46, 0.80),
        support=SupportRef(region_id="floor"),
    )

    def vase(y: float, z: float) -> SceneObject:
        return SceneObject(
            id=f"vase_{z}",
            category="vase",
            description="vase",
            level="small",
            asset=AssetRef(source="procedural", id="vase"),
            transform=Transform(position=(0.0, y, z)),
            dimensions=(0.14, 0.3, 0.14),
            support=SupportRef(region_id="coffee_table_0/s0", parent_id="coffee_table_0"),
        )

    scene = Scene.model_construct(objects=[table, vase(0.46, 0.0), vase(0.14, -0.36)])
    ok = {r.object_id: r.ok for r in check_scene(scene, lib)}
    assert ok == {"vase_0.0": True, "vase_-0.36": False}

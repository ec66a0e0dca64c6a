"""Start-up cost: what ``hsm --help`` and ``hsm plan`` import, and the compiled knowledge-base cache."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

GEOMETRY = {"trimesh", "scipy", "shapely", "rtree", "fcl", "manifold3d", "embreex"}
HEAVY = GEOMETRY | {
    "spacy",
    "thinc",
    "torch",
    "sentence_transformers",
    "dask",
    "distributed",
    "moderngl",
    "pxr",
    "mujoco",
    "coacd",
    "matplotlib",
    "PIL",
    "httpx",
    "tokenizers",
    "safetensors",
    "ortools",
}

_PROBE = """
import json, sys
sys.argv = ["hsm", *json.loads(sys.argv[1])]
from hsm.cli import main
try:
    main()
except SystemExit:
    pass
with open(OUT, "w") as f:
    json.dump(sorted({m.split(".")[0] for m in sys.modules}), f)
"""


def _imported(args: list[str], tmp_path: Path) -> set[str]:
    out = tmp_path / "modules.json"
    code = _PROBE.replace("OUT", repr(str(out)))
    subprocess.run(
        [sys.executable, "-c", code, json.dumps(args)], check=True, capture_output=True, env=os.environ.copy()
    )
    return set(json.loads(out.read_text()))


def test_help_imports_none_of_the_heavy_libraries(tmp_path):
    loaded = _imported(["--help"], tmp_path)
    assert "hsm" in loaded
    assert not loaded & (HEAVY | {"numpy", "yaml", "pydantic"}), sorted(loaded & (HEAVY | {"numpy"}))


def test_a_subcommand_help_imports_none_of_the_heavy_libraries(tmp_path):
    loaded = _imported(["generate", "--help"], tmp_path)
    assert not loaded & HEAVY, sorted(loaded & HEAVY)


def test_plan_loads_the_parser_but_not_the_geometry(tmp_path):
    loaded = _imported(["plan", "a bedroom with a bed and two nightstands"], tmp_path)
    assert "spacy" in loaded
    assert not loaded & (HEAVY - {"spacy", "thinc"}), sorted(loaded & (HEAVY - {"spacy", "thinc"}))


def test_import_hsm_is_light_and_its_names_load_on_use():
    code = (
        "import sys, hsm; light = 'trimesh' not in sys.modules and 'hsm.pipeline.run' not in sys.modules; "
        "hsm.generate; hsm.Scene; print(light, 'hsm.pipeline.run' in sys.modules, sorted(hsm.__all__) == "
        "sorted(n for n in hsm.__all__ if hasattr(hsm, n)))"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout.split()
    assert out == ["True", "True", "True"]
    import hsm

    with pytest.raises(AttributeError):
        hsm.no_such_name  # noqa: B018


def _load_in_process(cache: Path, *folders: Path) -> str:
    code = (
        "import sys; from hsm import knowledge as kb; "
        "k = kb.load(tuple(sys.argv[1:])); print(len(k.objects), len(k.rooms))"
    )
    env = {**os.environ, "HSM_CACHE": str(cache)}
    return subprocess.run(
        [sys.executable, "-c", code, *map(str, folders)], check=True, capture_output=True, text=True, env=env
    ).stdout.strip()


def test_the_knowledge_base_is_compiled_once_and_rebuilt_when_a_file_changes(tmp_path):
    cache = tmp_path / "cache"
    first = _load_in_process(cache)
    entries = sorted((cache / "knowledge").glob("*.pickle"))
    assert len(entries) == 1
    assert _load_in_process(cache) == first  # read back from the cache
    assert sorted((cache / "knowledge").glob("*.pickle")) == entries
    # a corrupt entry is rebuilt, with the same result
    entries[0].write_bytes(b"not a pickle")
    assert _load_in_process(cache) == first
    # a user folder is part of the key; editing one of its files makes a new entry
    mine = tmp_path / "mykb"
    mine.mkdir()
    obj = (
        "objects:\n- name: theremin\n  kind: small\n  size: {min: [0.4, 0.3, 0.2], typical: [0.6, 0.45, 0.3], "
        "max: [0.8, 0.6, 0.4]}\n  surfaces: [role:table_like]\n  shape: {family: device}\n"
    )
    (mine / "objects.yaml").write_text(obj)
    n_objects = int(first.split()[0])
    assert _load_in_process(cache, mine).split()[0] == str(n_objects + 1)
    (mine / "objects.yaml").write_text(obj + obj.split("\n", 1)[1].replace("theremin", "ondes_martenot"))
    assert _load_in_process(cache, mine).split()[0] == str(n_objects + 2)
    assert len(list((cache / "knowledge").glob("*.pickle"))) == 3


def test_the_cache_can_be_turned_off(tmp_path):
    env = {**os.environ, "HSM_CACHE": "off", "XDG_CACHE_HOME": str(tmp_path / "xdg")}
    subprocess.run([sys.executable, "-c", "from hsm import knowledge as kb; kb.current()"], check=True, env=env)
    assert not (tmp_path / "xdg").exists()

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"

# No test writes to the user's cache: the compiled knowledge base and every other user-cache entry of this test
# session (and of the processes it starts) go to one temporary folder, set before any test module imports hsm.
_CACHE = tempfile.mkdtemp(prefix="hsm-test-cache-")
os.environ["HSM_CACHE"] = _CACHE
# the libraries' own caches too: Mesa's shader cache (views.png) and matplotlib's font cache
os.environ["XDG_CACHE_HOME"] = os.path.join(_CACHE, "xdg")
os.environ["MPLCONFIGDIR"] = os.path.join(_CACHE, "matplotlib")


def pytest_unconfigure(config):
    shutil.rmtree(_CACHE, ignore_errors=True)


@pytest.fixture(autouse=True)
def _vlm_cache_in_tmp(monkeypatch, tmp_path_factory):
    """No test touches the user's home: the VLM response cache of every test (and of the processes it
    starts) is a fresh temporary folder."""
    monkeypatch.setenv("HSM_VLM_CACHE", str(tmp_path_factory.mktemp("vlm-cache")))
    for var in ("HSM_VLM_CACHE_ONLY", "HSM_VLM_CONFIG", "HSM_VLM_FALLBACK", "HSM_VLM_DEADLINE"):
        monkeypatch.delenv(var, raising=False)


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    if not SHARED.is_dir():
        pytest.skip("../shared is not available")
    return SHARED


@pytest.fixture(scope="session")
def bedroom_scene():
    import hsm

    return hsm.generate("A bedroom with a double bed against the wall, two nightstands, a wardrobe, a desk with "
                        "an office chair, a rug, a painting, a ceiling lamp and a table lamp on the desk.", seed=3)


@pytest.fixture(scope="session")
def bedroom_dir(bedroom_scene, tmp_path_factory) -> Path:
    """``bedroom_scene`` written as ``hsm generate`` writes it (scene.json, scene.glb, top.png, views.png)."""
    from hsm.export import write_outputs

    out = tmp_path_factory.mktemp("bedroom")
    write_outputs(bedroom_scene, out)
    return out

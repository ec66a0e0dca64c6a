"""The vlm backend against a real OpenAI-compatible server: llama.cpp's server with gemma3-270m on 127.0.0.1.

Marked ``vlm``: out of the default suite. Run it with

    bash scripts/local-vlm.sh install && .venv/bin/python -m pytest -m vlm

(the install builds llama-cpp-python once into .wheels/, several minutes). It skips when the server is not
installed. The model is a small base model, so a step may well fail; what is asserted is that the wire
protocol works (streamed answers, JSON mode, accounting) and that the run ends in bounded time with a
valid result, or with a clean error, or with every fallback reported.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "scripts"))

from local_vlm import MODEL, LocalVLM, installed  # noqa: E402

from hsm.planner.schema import RequirementPlan  # noqa: E402
from hsm.scene import Scene  # noqa: E402

pytestmark = pytest.mark.vlm
TEXT = "A bedroom with a bed, two nightstands and a wardrobe."


@pytest.fixture(scope="module")
def server():
    if not installed():
        pytest.skip("the local VLM server is not installed: bash scripts/local-vlm.sh install")
    with LocalVLM() as url:
        yield url


def _hsm(args: list[str], url: str, cache: Path, timeout: float = 600) -> subprocess.CompletedProcess:
    env = {
        **os.environ,
        "HSM_VLM_BASE_URL": url,
        "HSM_VLM_MODEL": MODEL,
        "HSM_VLM_CACHE": str(cache),
        "HSM_VLM_JSON_SCHEMA": "1",
    }
    return subprocess.run(
        [sys.executable, "-m", "hsm.cli", *args], capture_output=True, text=True, env=env, timeout=timeout, cwd=REPO
    )


def test_plan_through_the_real_server(server, tmp_path):
    r = _hsm(
        ["plan", TEXT, "--backend", "vlm", "--json", "--usage", "--fallback", "rules", "--vlm-deadline", "150"],
        server,
        tmp_path / "cache",
    )
    assert r.returncode == 0, r.stderr
    plan = RequirementPlan.model_validate(json.loads(r.stdout))
    assert plan.objects
    usage = json.loads(next(x for x in r.stderr.splitlines() if x.startswith("usage: "))[len("usage: ") :])
    assert usage["calls"] >= 1 and usage["completion_tokens"] >= 1  # the model was really asked
    fallbacks = [x for x in r.stderr.splitlines() if x.startswith("warning: fallback: ")]
    if fallbacks:  # a clean, reported fallback: the rule planner's plan of the text
        assert {o.name for o in plan.objects} >= {"bed", "nightstand", "wardrobe"}
    # replay: the same command from the cache alone, the endpoint never asked
    r2 = _hsm(["plan", TEXT, "--backend", "vlm", "--json", "--vlm-replay"], "http://127.0.0.1:9/v1", tmp_path / "cache")
    assert r2.returncode == 2 and "replay mode" in r2.stderr  # another endpoint: its own cache keys
    r3 = _hsm(
        ["plan", TEXT, "--backend", "vlm", "--json", "--fallback", "rules", "--vlm-replay"], server, tmp_path / "cache"
    )
    assert r3.returncode == 0 and json.loads(r3.stdout) == json.loads(r.stdout)


def test_plan_without_fallback_is_a_valid_plan_or_one_clean_error(server, tmp_path):
    r = _hsm(["plan", TEXT, "--backend", "vlm", "--json", "--vlm-deadline", "90"], server, tmp_path / "cache")
    if r.returncode == 0:
        RequirementPlan.model_validate(json.loads(r.stdout))
    else:  # the small local model often fails: then the one error line says where and why, nothing else
        assert r.returncode == 2 and r.stdout == ""
        errors = [x for x in r.stderr.splitlines() if x.startswith("error: ")]
        assert len(errors) == 1 and "\n" not in errors[0]
        assert server in errors[0] or "deadline" in errors[0], errors[0]  # the endpoint, or the deadline it hit
        assert any(step in errors[0] for step in ("decompose", "room_type", "requirements")), errors[0]


def test_generate_through_the_real_server(server, tmp_path):
    out = tmp_path / "scene"
    r = _hsm(
        [
            "generate",
            "A bedroom with a bed and a nightstand.",
            "-o",
            str(out),
            "--backend",
            "vlm",
            "--fallback",
            "rules",
            "--vlm-deadline",
            "150",
        ],
        server,
        tmp_path / "cache",
    )
    assert r.returncode == 0, r.stderr
    scene = Scene.load(out / "scene.json")
    assert scene.objects and {"scene.glb", "top.png", "hsm.log"} <= {p.name for p in out.iterdir()}
    cost = scene.report.planner
    assert cost is not None and cost.model == MODEL and cost.calls >= 1 and cost.completion_tokens >= 1
    printed = [x for x in r.stderr.splitlines() if x.startswith("warning: fallback: ")]
    assert len(printed) == len(cost.fallbacks)  # every fallback reported, step by step
    assert "vlm usage: " in (out / "hsm.log").read_text()

"""`hsm plan`: the JSON contract of the requirement decomposition."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from hsm.cli import app
from hsm.planner.schema import RELATIONS

RUN = CliRunner()


def test_plan_json_contract():
    r = RUN.invoke(app, ["plan", "A bedroom with two nightstands on each side of the bed, a painting above the bed, "
                                 "a ceiling fan and a lamp on each nightstand.", "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert set(d) == {"room_type", "objects", "relations"} and isinstance(d["room_type"], str)
    ids = {o["id"] for o in d["objects"]}
    for o in d["objects"]:
        assert set(o) == {"id", "name", "kind", "amount", "parent", "dimensions", "description", "attributes", "exact",
                          "arrangement"}
        assert o["kind"] in ("floor", "wall", "ceiling", "small") and o["amount"] >= 1
        assert len(o["dimensions"]) == 3 and all(v > 0 for v in o["dimensions"])
        assert (o["parent"] in ids) if o["kind"] == "small" else o["parent"] is None
    for rel in d["relations"]:
        assert set(rel) == {"subject", "relation", "target"} and rel["relation"] in RELATIONS
        assert rel["subject"] in ids and (rel["target"] is None or rel["target"] in ids)
    kinds = {o["name"]: o["kind"] for o in d["objects"]}
    assert kinds == {"nightstand": "floor", "bed": "floor", "painting": "wall", "ceiling_fan": "ceiling",
                     "table_lamp": "small"}


def test_plan_backend_errors_are_one_line(monkeypatch):
    for var in ("HSM_VLM_BASE_URL", "HSM_VLM_MODEL", "HSM_VLM_CONFIG"):
        monkeypatch.delenv(var, raising=False)
    for args in (["plan", "a room", "--backend", "nope"], ["plan", "a room", "--backend", "vlm"], ["plan", "  "]):
        r = RUN.invoke(app, args)
        assert r.exit_code == 2
        err = r.stderr.strip()
        assert err.startswith("error: ") and "\n" not in err


def test_plan_with_vlm_config_file(tmp_path):
    cfg = tmp_path / "vlm.json"
    cfg.write_text(json.dumps({"base_url": "http://127.0.0.1:9/v1", "model": "m", "http_retries": 0,
                               "timeout_s": 0.5, "fallback": "rules", "cache_dir": "off"}))
    r = RUN.invoke(app, ["plan", "A bedroom with a bed.", "--backend", "vlm", "--vlm-config", str(cfg), "--json"])
    assert r.exit_code == 0, r.output
    assert json.loads(r.stdout)["objects"][0]["name"] == "bed"  # answered by the rule fallback...
    assert "answered by the rule planner" in r.stderr            # ...and said so

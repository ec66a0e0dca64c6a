"""VLM backend: recorded exchanges (httpx.MockTransport) and one real HTTP server on 127.0.0.1."""

from __future__ import annotations

import json
import re
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import httpx
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from hsm.errors import InputError  # noqa: E402
from hsm.planner import get_planner  # noqa: E402
from hsm.planner import schema as S  # noqa: E402
from hsm.planner.vlm import (  # noqa: E402
    STEPS,
    DeadlineError,
    EndpointError,
    PlannerStepError,
    ResponseCache,
    VLMConfig,
    VLMPlanner,
    _values,
    answer_budget,
    default_cache_dir,
    fill,
    load_prompt,
)
from vlm_fakes import FakeOpenAI, Replay, chat_response, closed_port_url, last_user_text  # noqa: E402


def _cfg(tmp_path: Path | None = None, **kw) -> VLMConfig:
    base = dict(
        base_url="http://vlm.test/v1",
        model="test-vlm",
        api_key="sk-test",
        fallback="none",
        cache_dir=tmp_path / "cache" if tmp_path else None,
        backoff_s=0.01,
    )
    base.update(kw)
    return VLMConfig(**base)


def _planner(handler, tmp_path=None, sleeps=None, **kw) -> VLMPlanner:
    sleeps = sleeps if sleeps is not None else []
    return VLMPlanner(_cfg(tmp_path, **kw), transport=httpx.MockTransport(handler), sleep=sleeps.append)


# --- recorded exchanges ---------------------------------------------------------------------------


def test_recorded_decompose_gives_typed_plan_and_accounts_tokens():
    text, replay = Replay.load("decompose_bedroom.json")
    p = VLMPlanner(_cfg(), transport=replay.transport())
    plan = p.decompose(text)
    assert plan.room_type == "bedroom"
    by_name = {o.name: o for o in plan.objects}
    assert by_name["nightstand"].amount == 2 and by_name["nightstand"].kind == "floor"
    assert by_name["painting"].kind == "wall"
    assert by_name["table lamp"].kind == "small" and by_name["table lamp"].parent == by_name["nightstand"].id
    assert {(r.subject, r.relation, r.target) for r in plan.relations} >= {(1, "side_of", 0), (2, "above", 0)}
    body = replay.requests[1]
    assert body["model"] == "test-vlm" and body["response_format"] == {"type": "json_object"}
    assert body["temperature"] == 0.0 and body["seed"] == 0
    assert [m["role"] for m in body["messages"]] == ["system", "user"]
    assert text in last_user_text(body)
    assert p.usage.calls == 2 and p.usage.prompt_tokens == 80 + 900 and p.usage.completion_tokens == 6 + 310
    assert p.usage.validation_retries == 0


def test_bad_answers_are_retried_with_feedback_and_the_last_retry_counts():
    text, replay = Replay.load("decompose_bad_then_good.json")
    p = VLMPlanner(_cfg(max_retries=5), transport=replay.transport())
    plan = p.decompose(text)  # 5 bad answers (not JSON, wrong shape, negative size, unknown id, missing object)
    assert len(replay.requests) == 7
    assert p.usage.validation_retries == 5 and p.usage.failed_steps == 0
    assert {o.name for o in plan.objects} == {"bed", "nightstand", "painting", "table lamp"}
    for body in replay.requests[2:]:
        # stateless: system, task, last bad answer, feedback — never the whole history
        assert [m["role"] for m in body["messages"]] == ["system", "user", "assistant", "user"]
        assert body["messages"][1] == replay.requests[1]["messages"][1]


def test_exhausted_retries_fail_the_step_with_one_line():
    calls = []

    def handler(request):
        calls.append(1)
        return httpx.Response(200, json=chat_response('{"room_type": ""}'))

    p = _planner(handler, max_retries=2)
    with pytest.raises(PlannerStepError) as e:
        p.room_type(S.RoomTypeRequest(text="a bedroom"))
    assert len(calls) == 3
    msg = str(e.value)
    assert "\n" not in msg and msg.startswith("room_type: no valid answer after 3 tries")
    assert p.usage.failed_steps == 1


def test_fallback_answers_a_failed_step_and_records_it():
    def handler(request):
        return httpx.Response(200, json=chat_response("I cannot help with that."))

    p = VLMPlanner(_cfg(max_retries=1, fallback="rules"), transport=httpx.MockTransport(handler))
    plan = p.decompose("A bedroom with a bed and two nightstands.")
    assert {o.name: o.amount for o in plan.objects} == {"bed": 1, "nightstand": 2}
    assert [f.step for f in p.fallbacks] == ["room_type", "decompose"]
    assert all("no valid answer after 2 tries" in f.reason for f in p.fallbacks)
    assert len(p.events) == 2 and all("answered by the rule planner" in e for e in p.events)
    assert p.end_scene()["fallbacks"][1]["step"] == "decompose"


def test_without_fallback_a_failed_step_fails_the_run_and_nothing_more_is_asked():
    calls = []

    def handler(request):
        calls.append(1)
        return httpx.Response(200, json=chat_response("I cannot help with that."))

    p = _planner(handler, max_retries=1)
    with pytest.raises(PlannerStepError, match="^room_type: no valid answer"):
        p.decompose("A bedroom with a bed.")
    with pytest.raises(PlannerStepError, match="^room_type: no valid answer"):  # the run has failed: no new calls
        p.extra_objects(S.ExtraObjectsRequest(room_type="bedroom"))
    with pytest.raises(PlannerStepError, match="^room_type"):
        p.end_scene()
    assert len(calls) == 2 and p.fallbacks == []


def _grouping_request() -> S.MotifGroupingRequest:
    objs = [
        S.ObjectRequirement(id=0, name="dining_table", kind="floor", dimensions=(1.6, 0.75, 0.9)),
        S.ObjectRequirement(id=1, name="chair", kind="floor", amount=4, dimensions=(0.48, 0.9, 0.52)),
    ]
    return S.MotifGroupingRequest(text="a table with four chairs", room_type="dining room", objects=objs)


def test_unknown_object_ids_are_fed_back():
    answers = [
        {
            "arrangements": [
                {
                    "id": "t",
                    "description": "table and chairs",
                    "furniture": [{"id": 0}, {"id": 7, "amount": 4}],
                    "total_footprint": [2.6, 0.9, 1.9],
                    "motif_type": "rectangular_perimeter",
                }
            ]
        },
        {
            "arrangements": [
                {
                    "id": "t",
                    "description": "table and chairs",
                    "furniture": [{"id": 0}, {"id": 1, "amount": 4}],
                    "total_footprint": [2.6, 0.9, 1.9],
                    "motif_type": "rectangular_perimeter",
                }
            ]
        },
    ]
    seen = []

    def handler(request):
        body = json.loads(request.content)
        seen.append(last_user_text(body))
        return httpx.Response(200, json=chat_response(json.dumps(answers[len(seen) - 1])))

    g = _planner(handler, max_retries=1).group_motifs(_grouping_request())
    assert "unknown object id 7" in seen[1]
    assert g.arrangements[0].furniture[1].id == 1


@pytest.mark.parametrize("dims", [[1.0, -0.5, 1.0], [1.0, 0.0, 1.0], [80.0, 1.0, 1.0]])
def test_negative_or_absurd_dimensions_are_rejected(dims):
    bad = {"objects": [{"id": 0, "name": "bed", "dimensions": dims, "amount": 1}]}
    good = {"objects": [{"id": 0, "name": "bed", "dimensions": [1.6, 1.0, 2.1], "amount": 1}]}
    answers = [json.dumps({"room_type": "bedroom"}), json.dumps(bad), json.dumps(good)]
    seen = []

    def handler(request):
        seen.append(last_user_text(json.loads(request.content)))
        return httpx.Response(200, json=chat_response(answers[len(seen) - 1]))

    plan = _planner(handler, max_retries=1).decompose("A bedroom with a bed.")
    assert plan.objects[0].dimensions == (1.6, 1.0, 2.1)
    assert "dimensions must be in (0, 20.0] m" in seen[2]


def test_backoff_on_429_and_5xx_honours_retry_after():
    statuses = [429, 503, 200]
    sleeps: list[float] = []

    def handler(request):
        s = statuses.pop(0)
        if s != 200:
            return httpx.Response(s, json={"error": "busy"}, headers={"Retry-After": "3"} if s == 429 else {})
        return httpx.Response(200, json=chat_response('{"room_type": "office"}'))

    p = _planner(handler, sleeps=sleeps, backoff_s=0.5)
    assert p.room_type(S.RoomTypeRequest(text="an office")).room_type == "office"
    assert sleeps == [3.0, 1.0]  # Retry-After, then 0.5 * 2**1
    assert p.usage.http_retries == 2


def test_a_model_that_never_answers_fails_cleanly():
    def handler(request):
        raise httpx.ReadTimeout("no answer", request=request)

    sleeps: list[float] = []
    p = _planner(handler, sleeps=sleeps, http_retries=2, timeout_s=0.5)
    with pytest.raises(
        EndpointError,
        match=r"^room_type: no answer from the endpoint http://vlm.test/v1/chat/"
        r"completions after 3 tries \(last error: no data for 0.5 s",
    ):
        p.room_type(S.RoomTypeRequest(text="a den"))
    assert len(sleeps) == 2


def test_client_errors_are_not_retried():
    calls = []

    def handler(request):
        calls.append(1)
        return httpx.Response(401, json={"error": {"message": "bad key"}})

    with pytest.raises(PlannerStepError, match="HTTP 401"):
        _planner(handler).room_type(S.RoomTypeRequest(text="a den"))
    assert len(calls) == 1


def test_json_mode_is_dropped_when_the_server_rejects_it():
    bodies = []

    def handler(request):
        body = json.loads(request.content)
        bodies.append(body)
        if "response_format" in body:
            return httpx.Response(400, json={"error": "response_format is not supported"})
        return httpx.Response(200, json=chat_response('```json\n{"room_type": "kitchen"}\n```'))

    p = _planner(handler, http_retries=0)  # switching JSON mode off is not a retry
    assert p.room_type(S.RoomTypeRequest(text="a kitchen")).room_type == "kitchen"
    assert "response_format" in bodies[0] and "response_format" not in bodies[1]


@pytest.mark.parametrize("body", [b"<html>oops</html>", b"[1, 2]", b'{"choices": []}'])
def test_malformed_http_bodies_fail_the_step_cleanly(body):
    def handler(request):
        return httpx.Response(200, content=body, headers={"Content-Type": "application/json"})

    with pytest.raises(PlannerStepError, match="^room_type: "):
        _planner(handler).room_type(S.RoomTypeRequest(text="a den"))


def test_cache_makes_a_rerun_free(tmp_path):
    text, replay = Replay.load("decompose_bedroom.json")
    p1 = VLMPlanner(_cfg(tmp_path), transport=replay.transport())
    plan1 = p1.decompose(text)

    def offline(request):
        raise AssertionError("a cached re-run must not touch the network")

    p2 = VLMPlanner(_cfg(tmp_path, price_prompt_per_1k=1.0), transport=httpx.MockTransport(offline))
    plan2 = p2.decompose(text)
    assert plan1 == plan2
    assert p2.usage.calls == 0 and p2.usage.cached_calls == 2 and p2.usage.cost_usd == 0.0
    assert not any("sk-test" in f.read_text() for f in (tmp_path / "cache").rglob("*.json"))


def test_cache_key_depends_on_endpoint_model_request_and_images():
    base = {"model": "m", "messages": [{"role": "user", "content": "x"}], "temperature": 0.0, "max_tokens": 64}

    def img(b64):
        return {
            **base,
            "messages": [
                {
                    "role": "user",
                    "content": [{"type": "image_url", "image_url": {"url": "data:image/png;base64," + b64}}],
                }
            ],
        }

    url = "http://a/v1/chat/completions"
    keys = {
        ResponseCache.key(base, url),
        ResponseCache.key(base, "http://b/v1/chat/completions"),
        ResponseCache.key({**base, "model": "m2"}, url),
        ResponseCache.key({**base, "temperature": 0.7}, url),
        ResponseCache.key({**base, "max_tokens": 128}, url),
        ResponseCache.key({**base, "response_format": {"type": "json_object"}}, url),
        ResponseCache.key(img("AAAA"), url),
        ResponseCache.key(img("AAAB"), url),
    }
    assert len(keys) == 8
    assert ResponseCache.key(dict(reversed(list(base.items()))), url) == ResponseCache.key(base, url)
    # how the answer travels is not part of what it is
    assert ResponseCache.key(
        {**base, "stream": True, "stream_options": {"include_usage": True}}, url
    ) == ResponseCache.key(base, url)


def test_an_answer_cached_for_one_endpoint_is_not_served_for_another(tmp_path):
    text, replay = Replay.load("decompose_bedroom.json")
    VLMPlanner(_cfg(tmp_path), transport=replay.transport()).decompose(text)

    def dead(request):
        raise httpx.ConnectError("refused", request=request)

    other = VLMPlanner(
        _cfg(tmp_path, base_url="http://other.test/v1", http_retries=0), transport=httpx.MockTransport(dead)
    )
    with pytest.raises(EndpointError, match="http://other.test/v1/chat/completions"):
        other.decompose(text)
    entries = [json.loads(f.read_text()) for f in (tmp_path / "cache").rglob("*.json")]
    assert len(entries) == 2 and {e["base_url"] for e in entries} == {"http://vlm.test/v1/chat/completions"}


def test_images_are_sent_as_base64_png_parts():
    png = b"\x89PNG\r\n\x1a\nfake"
    bodies = []

    def handler(request):
        bodies.append(json.loads(request.content))
        return httpx.Response(200, json=chat_response('{"valid": false, "reason": "only 3 chairs"}'))

    req = S.MotifValidationRequest(
        description="four chairs around a table",
        object_counts={"chair": 4},
        views=[S.ViewImage(name="top", png=png), S.ViewImage(name="front", png=png)],
    )
    v = _planner(handler).validate_motif(req)
    assert v.valid is False and v.reason == "only 3 chairs"
    parts = bodies[0]["messages"][1]["content"]
    urls = [p["image_url"]["url"] for p in parts if p["type"] == "image_url"]
    assert len(urls) == 2 and all(u == "data:image/png;base64,iVBORw0KGgpmYWtl" for u in urls)


def test_concurrency_limit_bounds_requests_in_flight():
    state = {"now": 0, "max": 0}
    lock = threading.Lock()

    def handler(request):
        with lock:
            state["now"] += 1
            state["max"] = max(state["max"], state["now"])
        time.sleep(0.03)
        with lock:
            state["now"] -= 1
        return httpx.Response(200, json=chat_response('{"room_type": "office"}'))

    p = _planner(handler, concurrency=2)
    out = p.ask_many([("room_type", S.RoomTypeRequest(text=f"office {k}")) for k in range(6)])
    assert [o.room_type for o in out] == ["office"] * 6
    assert state["max"] <= 2


def test_every_step_prompt_fills_all_placeholders():
    plan = S.RequirementPlan(
        room_type="bedroom", objects=[S.ObjectRequirement(id=0, name="bed", kind="floor", dimensions=(1.6, 1.0, 2.1))]
    )
    furn = S.FurnitureInfo(id=0, name="desk", dimensions=(1.2, 0.75, 0.6))
    surf = S.SurfaceInfo(layer=0, surface=0, height=0.75, space_above=1.0, width=1.2, depth=0.6)
    box = S.MotifBox(id="m0", extents=(0.3, 0.3, 0.3))
    reqs = {
        "room_type": S.RoomTypeRequest(text="t"),
        "room_boundary": S.RoomBoundaryRequest(text="t", room_type="bedroom", plan=plan),
        "describe_room": S.DescribeRoomRequest(room_type="bedroom", room_vertices=[(0, 0), (0, 3), (4, 3), (4, 0)]),
        "decompose": S.DecomposeRequest(text="t"),
        "group_motifs": _grouping_request(),
        "motif_hierarchy": S.MotifHierarchyRequest(description="d", objects=[S.MotifObject(name="book", amount=3)]),
        "motif_call": S.MotifCallRequest(motif_type="stack", description="d", objects=[S.MotifObject(name="book")]),
        "validate_motif": S.MotifValidationRequest(description="d"),
        "place_motifs": S.PlacementRequest(
            room_type="bedroom", room_vertices=[(0, 0), (0, 3), (4, 3), (4, 0)], motifs=[box]
        ),
        "extra_objects": S.ExtraObjectsRequest(room_type="bedroom"),
        "small_hosts": S.SmallHostsRequest(room_type="office", furniture=[furn]),
        "distribute_small": S.SmallDistributionRequest(furniture=furn, surfaces=[surf], objects=plan.objects),
        "place_small": S.SmallPlacementRequest(furniture=furn, surface=surf, motifs=[box]),
    }
    assert set(reqs) == set(STEPS)
    for step, req in reqs.items():
        spec = STEPS[step]
        text = fill(load_prompt(spec.prompt), _values(step, req, spec.response))
        assert not re.search(r"<[A-Z][A-Z_]+>", text), step
        assert '"properties"' in text  # the response schema is in the prompt
        system = load_prompt(spec.system)
        assert system.strip() and not re.search(r"<[A-Z][A-Z_]+>", system), spec.system


def test_vlm_backend_without_endpoint_is_a_clear_input_error(monkeypatch):
    for var in ("HSM_VLM_BASE_URL", "HSM_VLM_MODEL", "HSM_VLM_CONFIG"):
        monkeypatch.delenv(var, raising=False)
    with pytest.raises(InputError, match="HSM_VLM_BASE_URL and HSM_VLM_MODEL"):
        get_planner("vlm")


def test_config_comes_from_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("HSM_VLM_BASE_URL", "http://127.0.0.1:9/v1")
    monkeypatch.setenv("HSM_VLM_MODEL", "local")
    monkeypatch.setenv("HSM_VLM_API_KEY", "secret")
    monkeypatch.setenv("HSM_VLM_CACHE", str(tmp_path))
    cfg = VLMConfig.from_env()
    assert (cfg.base_url, cfg.model, cfg.api_key, cfg.cache_dir) == (
        "http://127.0.0.1:9/v1",
        "local",
        "secret",
        tmp_path,
    )
    assert "secret" not in repr(cfg)


# --- a real HTTP server on 127.0.0.1 ----------------------------------------------------------------


class _Canned(BaseHTTPRequestHandler):
    answers: list[str] = []
    seen: list[dict] = []

    def do_POST(self):  # noqa: N802
        n = int(self.headers.get("Content-Length", 0))
        body = json.loads(self.rfile.read(n))
        type(self).seen.append({"path": self.path, "auth": self.headers.get("Authorization"), "body": body})
        task = last_user_text(body).lower()
        content = self.answers[0] if "room type" in task else self.answers[1]
        data = json.dumps(chat_response(content, 50, 20)).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def log_message(self, *args):
        pass


def test_real_http_server_on_localhost(tmp_path):
    decomp = {
        "objects": [
            {"id": 0, "name": "desk", "dimensions": [1.3, 0.75, 0.65], "amount": 1},
            {"id": 1, "name": "office chair", "dimensions": [0.6, 1.0, 0.6], "amount": 1},
        ],
        "small_objects": [
            {"id": 2, "name": "laptop", "dimensions": [0.34, 0.02, 0.24], "amount": 1, "parent_object": 0}
        ],
        "relations": [{"subject": 1, "relation": "face_to", "target": 0}],
    }
    _Canned.answers = [json.dumps({"room_type": "office"}), json.dumps(decomp)]
    _Canned.seen = []
    server = ThreadingHTTPServer(("127.0.0.1", 0), _Canned)
    t = threading.Thread(target=server.serve_forever, daemon=True)
    t.start()
    try:
        cfg = VLMConfig(
            base_url=f"http://127.0.0.1:{server.server_address[1]}/v1",
            model="local",
            api_key="k",
            cache_dir=tmp_path,
            fallback="none",
            timeout_s=10,
        )
        p = VLMPlanner(cfg)
        plan = p.decompose("An office with a desk, an office chair facing it and a laptop on the desk.")
        p.client.close()
    finally:
        server.shutdown()
        server.server_close()
    assert plan.room_type == "office"
    assert [(o.name, o.kind, o.parent) for o in plan.objects] == [
        ("desk", "floor", None),
        ("office chair", "floor", None),
        ("laptop", "small", 0),
    ]
    assert all(s["path"] == "/v1/chat/completions" and s["auth"] == "Bearer k" for s in _Canned.seen)
    assert p.usage.prompt_tokens == 100 and p.usage.completion_tokens == 40


def test_cache_only_mode_replays_and_fails_cleanly_on_a_miss(tmp_path):
    text, replay = Replay.load("decompose_bedroom.json")
    VLMPlanner(_cfg(tmp_path), transport=replay.transport()).decompose(text)

    def offline(request):
        raise AssertionError("cache-only mode must not touch the network")

    p = VLMPlanner(_cfg(tmp_path, cache_only=True), transport=httpx.MockTransport(offline))
    assert {o.name for o in p.decompose(text).objects} == {"bed", "nightstand", "painting", "table lamp"}
    with pytest.raises(EndpointError, match=r"replay mode \(cache only\) and no cached answer"):
        p.room_type(S.RoomTypeRequest(text="a different text"))


def test_a_model_that_insists_on_leaving_an_object_out_is_noted_not_silent():
    short = {"objects": [{"id": 0, "name": "bed", "dimensions": [1.6, 1.0, 2.1], "amount": 1}]}
    answers = [json.dumps({"room_type": "bedroom"}), json.dumps(short), json.dumps(short)]
    seen = []

    def handler(request):
        seen.append(last_user_text(json.loads(request.content)))
        return httpx.Response(200, json=chat_response(answers[len(seen) - 1]))

    plan = _planner(handler, max_retries=2).decompose("A bedroom with a bed and a wardrobe.")
    assert "misses objects the description names: wardrobe" in seen[2]
    assert [o.name for o in plan.objects] == ["bed"]
    assert any("wardrobe" in n for n in plan.notes)


def test_pipeline_runs_on_the_vlm_backend():
    from hsm.pipeline import generate

    decomp = {
        "objects": [
            {"id": 0, "name": "bed", "dimensions": [1.6, 1.0, 2.1], "amount": 1},
            {"id": 1, "name": "nightstand", "dimensions": [0.5, 0.55, 0.4], "amount": 2},
        ],
        "small_objects": [
            {"id": 2, "name": "table lamp", "dimensions": [0.3, 0.5, 0.3], "amount": 1, "parent_object": 1}
        ],
    }
    room = {
        "room_height": 2.5,
        "room_vertices": [[0, 0], [0, 3.5], [4, 3.5], [4, 0]],
        "door_location": [3.2, 0],
        "window_locations": [[2, 3.5]],
    }

    def handler(request):
        task = last_user_text(json.loads(request.content)).lower()
        if "room type" in task and "decompose" not in task and "vertices" not in task:
            return httpx.Response(200, json=chat_response('{"room_type": "bedroom"}'))
        if "decompose all objects" in task:
            return httpx.Response(200, json=chat_response(json.dumps(decomp)))
        return httpx.Response(200, json=chat_response(json.dumps(room)))

    text = "A bedroom with a bed, two nightstands and a table lamp."
    # The fake model answers only the decomposition and room steps. Without a fallback the first step it
    # fails fails the run (even though the pipeline could work around it): no scene.
    with pytest.raises(PlannerStepError, match="^group_motifs: no valid answer"):
        generate(text, seed=0, planner=_planner(handler, max_retries=1))
    # With the rule planner as fallback every failed step is answered by it and recorded, step by step.
    p = _planner(handler, max_retries=1, fallback="rules")
    scene = generate(text, seed=0, planner=p)
    assert scene.room.vertices == [(0.0, 0.0), (0.0, 3.5), (4.0, 3.5), (4.0, 0.0)] and scene.room.height == 2.5
    cats_ = sorted(o.category for o in scene.objects)
    assert cats_.count("nightstand") == 2 and "bed" in cats_
    cost = scene.report.planner
    assert cost is not None and cost.endpoint == "http://vlm.test/v1/chat/completions" and cost.model == "test-vlm"
    steps = [f.step for f in cost.fallbacks]
    assert "group_motifs" in steps and "place_motifs" in steps and "decompose" not in steps
    assert all("no valid answer after 2 tries" in f.reason for f in cost.fallbacks)
    assert cost.calls == p.usage.calls > 0 and cost.prompt_tokens == 10 * cost.calls
    assert p.usage.failed_steps == len(cost.fallbacks)


def test_implausible_sizes_for_known_objects_are_fed_back():
    huge_cup = {
        "objects": [{"id": 0, "name": "table", "dimensions": [1.2, 0.75, 0.8], "amount": 1}],
        "small_objects": [{"id": 1, "name": "cup", "dimensions": [5.0, 5.0, 5.0], "amount": 1, "parent_object": 0}],
    }
    ok = {**huge_cup, "small_objects": [{**huge_cup["small_objects"][0], "dimensions": [0.08, 0.1, 0.08]}]}
    answers = [json.dumps({"room_type": "kitchen"}), json.dumps(huge_cup), json.dumps(ok)]
    seen = []

    def handler(request):
        seen.append(last_user_text(json.loads(request.content)))
        return httpx.Response(200, json=chat_response(answers[len(seen) - 1]))

    plan = _planner(handler, max_retries=1).decompose("A kitchen with a table and a cup on it.")
    assert "implausible dimensions" in seen[2] and "cup [5.0, 5.0, 5.0]" in seen[2]
    assert plan.by_id(1).dimensions == (0.08, 0.1, 0.08)


def test_motif_call_answers_are_parsed_safely_and_fed_back():
    from hsm.planner.schema import MotifCallRequest, MotifObject

    answers = [
        json.dumps({"motif_type": "surround", "call": "__import__('os').system('echo pwned')"}),
        json.dumps({"motif_type": "surround", "call": 'surround(center="table", item="chair", count=99999)'}),
        json.dumps({"motif_type": "surround", "call": 'surround(center="table", item="chair", count=4)'}),
    ]
    seen = []

    def handler(request):
        seen.append(last_user_text(json.loads(request.content)))
        return httpx.Response(200, json=chat_response(answers[len(seen) - 1]))

    p = _planner(handler, max_retries=2)
    req = MotifCallRequest(
        motif_type="surround",
        description="four chairs around a table",
        objects=[MotifObject(name="table", amount=1), MotifObject(name="chair", amount=4)],
    )
    out = p.motif_call(req)
    assert out.call == 'surround(center="table", item="chair", count=4)'
    assert len(seen) == 3
    assert "surround(" in seen[0] and "wall_grid(" in seen[0]  # the library's signatures are in the prompt
    assert "only plain motif names may be called" in seen[1]  # the injection was rejected, not run
    assert "'count'" in seen[2] and "less than or equal to 50" in seen[2]  # the range error was fed back


def test_motif_generation_runs_through_the_vlm_seat():
    """``hsm motif --backend vlm``: hierarchy, motif call and visual check are asked of the model."""
    from hsm.motifs.generate import generate_motif
    from hsm.planner.motif_seat import PlannerMotifSeat

    hierarchy = {
        "primary": {
            "motif_type": "stack",
            "description": "a stack of five books",
            "objects": [{"name": "book", "amount": 5}],
        },
        "composition": {
            "motif_type": "stack",
            "description": "a stack of five books",
            "objects": [{"name": "book", "amount": 5}],
        },
        "valid": True,
        "reason": "one stack",
    }
    steps = []

    def handler(request):
        task = last_user_text(json.loads(request.content))
        if "hierarchy of motifs" in task:
            steps.append("hierarchy")
            return httpx.Response(200, json=chat_response(json.dumps(hierarchy)))
        if "motif program" in task:
            steps.append("call")
            return httpx.Response(
                200, json=chat_response(json.dumps({"motif_type": "stack", "call": 'stack(obj="book", count=5)'}))
            )
        steps.append("validate")
        return httpx.Response(200, json=chat_response(json.dumps({"valid": True, "reason": "five books stacked"})))

    seat = PlannerMotifSeat(_planner(handler))
    result = generate_motif("a stack of five books", planner=seat, seed=0)
    assert result.record.call == 'stack(obj="book", count=5)'
    assert len(result.record.objects) == 5 and result.record.planner == "vlm"
    assert steps[:2] == ["hierarchy", "call"] and "validate" in steps
    assert result.record.visual_validation.passed


# --- streaming, deadlines, dead endpoints, accounting ---------------------------------------------


def test_a_slow_model_still_streaming_is_not_cut_off():
    """1.4 s of answer at 0.12 s per chunk, with a 0.5 s timeout: the timeout is for silence, not for slowness."""
    seen = []
    with FakeOpenAI(lambda body: '{"room_type": "bedroom"}', token_delay=0.12, chunk_chars=2) as fake:
        p = VLMPlanner(_cfg(timeout_s=0.5, base_url=fake.url, http_retries=0), progress=seen.append)
        t0 = time.perf_counter()
        assert p.room_type(S.RoomTypeRequest(text="a bedroom")).room_type == "bedroom"
        assert time.perf_counter() - t0 > 0.5
    body = fake.requests[0]
    assert body["stream"] is True and body["stream_options"] == {"include_usage": True}
    assert len(fake.requests) == 1  # never disconnected and retried
    assert p.usage.completion_tokens == 12 and p.usage.prompt_tokens == 40 and not p.usage.tokens_estimated
    assert p.usage.seconds > 1.2
    partial = [x for x in seen if not x.done]
    assert partial and all(0 < x.tokens < 12 and x.step == "room_type" for x in partial)
    final = seen[-1]
    assert final.done and final.tokens == 12 and final.tokens_per_s > 0 and final.finish_reason == "stop"
    assert "vlm room_type (try 1): 12 tokens done" in final.line() and "tok/s" in final.line()


def test_a_stream_without_usage_counts_chunks_and_says_so():
    with FakeOpenAI(lambda body: '{"room_type": "office"}', send_usage=False) as fake:
        p = VLMPlanner(_cfg(base_url=fake.url))
        p.room_type(S.RoomTypeRequest(text="an office"))
    assert p.usage.completion_tokens == 6 and p.usage.tokens_estimated


def test_a_silent_connection_times_out():
    with FakeOpenAI(lambda body: '{"room_type": "bedroom"}', first_byte_delay=1.5) as fake:
        p = VLMPlanner(_cfg(timeout_s=0.3, base_url=fake.url, http_retries=1, backoff_s=0.0))
        with pytest.raises(EndpointError, match=r"after 2 tries \(last error: no data for 0.3 s"):
            p.room_type(S.RoomTypeRequest(text="a bedroom"))


def test_the_per_scene_deadline_stops_a_slow_model_clearly():
    with FakeOpenAI(lambda body: '{"room_type": "bedroom"}', token_delay=0.2) as fake:
        p = VLMPlanner(_cfg(base_url=fake.url, deadline_s=0.5))
        p.begin_scene()
        t0 = time.perf_counter()
        with pytest.raises(
            DeadlineError,
            match=r"^room_type: the per-scene deadline of 0.5 s passed during this "
            r"call \(\d tokens so far.*--vlm-deadline.*--fallback rules",
        ):
            p.decompose("A bedroom with a bed.")
        assert time.perf_counter() - t0 < 1.5
        with pytest.raises(DeadlineError):  # the run has failed; nothing more is asked
            p.extra_objects(S.ExtraObjectsRequest(room_type="bedroom"))
    assert len(fake.requests) == 1


def test_past_the_deadline_the_fallback_answers_every_remaining_step_without_asking():
    with FakeOpenAI(lambda body: '{"room_type": "bedroom"}', token_delay=0.2) as fake:
        p = VLMPlanner(_cfg(base_url=fake.url, deadline_s=0.5, fallback="rules"))
        p.begin_scene()
        plan = p.decompose("A bedroom with a bed and a wardrobe.")
        extra = p.extra_objects(S.ExtraObjectsRequest(room_type="bedroom"))
    assert {o.name for o in plan.objects} >= {"bed", "wardrobe"} and extra.objects is not None
    assert len(fake.requests) == 1
    steps = [(f.step, f.reason.split(":")[0]) for f in p.fallbacks]
    assert [s for s, _ in steps] == ["room_type", "decompose", "extra_objects"]
    assert "per-scene deadline" in p.fallbacks[0].reason
    assert all(f.reason.startswith("not asked (") for f in p.fallbacks[1:])


def test_max_tokens_follow_the_expected_answer_size():
    bodies = []

    def handler(request):
        body = json.loads(request.content)
        bodies.append(body)
        if len(bodies) == 1:  # cut off at the limit: retried once with twice the budget
            return httpx.Response(
                200,
                json={
                    **chat_response('{"room_ty'),
                    "choices": [
                        {
                            "index": 0,
                            "finish_reason": "length",
                            "message": {"role": "assistant", "content": '{"room_ty'},
                        }
                    ],
                },
            )
        return httpx.Response(200, json=chat_response('{"room_type": "office"}'))

    p = _planner(handler, max_tokens=1024)
    assert p.room_type(S.RoomTypeRequest(text="an office")).room_type == "office"
    assert [b["max_tokens"] for b in bodies] == [48, 96]
    assert "cut off at the limit of 48 tokens" in last_user_text(bodies[1])
    short, long = (
        answer_budget("decompose", S.DecomposeRequest(text=t))
        for t in ("A bedroom with a bed.", " ".join(["a chair, a table and a lamp"] * 12))
    )
    assert short < long <= 4096
    assert answer_budget("decompose", S.DecomposeRequest(text=" ".join(["word"] * 900)), 2048) == 2048
    boxes = [S.MotifBox(id=f"m{k}", extents=(0.3, 0.3, 0.3)) for k in range(6)]
    one, six = (
        answer_budget(
            "place_motifs",
            S.PlacementRequest(room_type="bedroom", motifs=boxes[:n], room_vertices=[(0, 0), (0, 3), (4, 3), (4, 0)]),
        )
        for n in (1, 6)
    )
    assert six - one == 5 * 64


def test_a_fallback_answer_is_never_stored_as_a_model_answer(tmp_path):
    sent = []

    def handler(request):
        sent.append("I cannot help with that.")
        return httpx.Response(200, json=chat_response(sent[-1]))

    p = _planner(handler, tmp_path, max_retries=0, fallback="rules")
    plan = p.decompose("A bedroom with a bed and two nightstands.")
    assert plan.objects and len(p.fallbacks) == 2
    entries = [json.loads(f.read_text()) for f in (tmp_path / "cache").rglob("*.json")]
    assert len(entries) == 2 and all(e["source"] == "endpoint" for e in entries)
    assert sorted(e["response"]["choices"][0]["message"]["content"] for e in entries) == sorted(sent)


def test_the_default_cache_is_never_in_the_home_folder_during_tests(monkeypatch, tmp_path):
    assert not str(default_cache_dir()).startswith(str(Path.home()))
    monkeypatch.delenv("HSM_VLM_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert default_cache_dir() == tmp_path / "hsm" / "vlm"
    monkeypatch.setenv("HSM_VLM_BASE_URL", "http://x/v1")
    monkeypatch.setenv("HSM_VLM_MODEL", "m")
    assert VLMConfig.from_env().cache_dir == tmp_path / "hsm" / "vlm"
    assert VLMConfig.from_env().fallback == "none"  # fallback only on request


def _vlm_env(monkeypatch, tmp_path, url, **config):
    cfg = tmp_path / "vlm.json"
    cfg.write_text(json.dumps({"backoff_s": 0.0, "max_retries": 0, **config}))
    monkeypatch.setenv("HSM_VLM_BASE_URL", url)
    monkeypatch.setenv("HSM_VLM_MODEL", "test-vlm")
    monkeypatch.setenv("HSM_VLM_CONFIG", str(cfg))


def test_a_dead_endpoint_is_exit_2_naming_it_and_writes_nothing(monkeypatch, tmp_path):
    from typer.testing import CliRunner

    from hsm.cli import app

    url = closed_port_url()
    _vlm_env(monkeypatch, tmp_path, url, http_retries=1)
    runner = CliRunner()
    out = tmp_path / "out"
    r = runner.invoke(app, ["generate", "A bedroom with a bed.", "-o", str(out), "--backend", "vlm"])
    assert r.exit_code == 2 and not out.exists()
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith(
        f"error: room_type: no answer from the endpoint {url}/chat/completions after 2 tries (last error: ConnectError"
    )
    r = runner.invoke(app, ["plan", "A bedroom with a bed.", "--backend", "vlm"])
    assert r.exit_code == 2 and f"{url}/chat/completions" in r.stderr and r.stdout == ""


def test_a_dead_endpoint_with_fallback_rules_is_recorded_step_by_step_and_printed(monkeypatch, tmp_path):
    from typer.testing import CliRunner

    from hsm.cli import app
    from hsm.scene import Scene

    url = closed_port_url()
    _vlm_env(monkeypatch, tmp_path, url, http_retries=0)
    out = tmp_path / "out"
    r = CliRunner().invoke(
        app,
        [
            "generate",
            "A bedroom with a bed and a nightstand.",
            "-o",
            str(out),
            "-q",
            "--backend",
            "vlm",
            "--fallback",
            "rules",
            "--no-extra",
        ],
    )
    assert r.exit_code == 0, r.output
    cost = Scene.load(out / "scene.json").report.planner
    assert cost is not None and cost.calls == 0 and cost.endpoint == f"{url}/chat/completions"
    assert cost.fallbacks[0].step == "room_type" and "ConnectError" in cost.fallbacks[0].reason
    assert len(cost.fallbacks) > 3 and all(
        f.reason.startswith("not asked (the endpoint gave up") for f in cost.fallbacks[1:]
    )
    printed = [x for x in r.stderr.splitlines() if x.startswith("warning: fallback: ")]
    assert len(printed) == len(cost.fallbacks) and printed[0].startswith("warning: fallback: room_type: ")
    log = (out / "hsm.log").read_text()
    assert log.count("fallback: ") >= len(cost.fallbacks) and "vlm usage: 0 calls" in log


def test_cost_accounting_goes_into_scene_report_and_hsm_log(monkeypatch, tmp_path):
    from typer.testing import CliRunner

    from hsm.cli import app
    from hsm.scene import Scene

    def answer(body):
        task = last_user_text(body).lower()
        if "decompose all objects" in task:
            return json.dumps({"objects": [{"id": 0, "name": "bed", "dimensions": [1.6, 1.0, 2.1], "amount": 1}]})
        if "room type" in task and "vertices" not in task:
            return '{"room_type": "bedroom"}'
        return "no idea"

    with FakeOpenAI(answer) as fake:
        _vlm_env(monkeypatch, tmp_path, fake.url, price_prompt_per_1k=0.5, price_completion_per_1k=1.0)
        out = tmp_path / "out"
        r = CliRunner().invoke(
            app,
            [
                "generate",
                "A bedroom with a bed.",
                "-o",
                str(out),
                "--backend",
                "vlm",
                "--fallback",
                "rules",
                "--no-extra",
                "--no-wall-ceiling",
            ],
        )
    assert r.exit_code == 0, r.output
    cost = Scene.load(out / "scene.json").report.planner
    n = len(fake.requests)
    assert cost.calls == n and cost.prompt_tokens == 40 * n and cost.completion_tokens > 0 and cost.seconds > 0
    assert cost.cost_usd == pytest.approx(cost.prompt_tokens / 1000 * 0.5 + cost.completion_tokens / 1000)
    assert cost.fallbacks and "decompose" not in [f.step for f in cost.fallbacks]
    log = (out / "hsm.log").read_text()
    assert f"vlm usage: {n} calls (0 from the cache), {cost.prompt_tokens} prompt" in log
    assert "vlm decompose (try 1): " in log and "tok/s" in log
    assert "vlm decompose (try 1): " in r.stderr and "vlm: " in r.stderr  # progress per call, and the cost line


def test_json_schema_mode_sends_the_steps_schema_and_drops_it_when_refused():
    bodies = []

    def handler(request):
        body = json.loads(request.content)
        bodies.append(body)
        if "schema" in body["response_format"]:
            return httpx.Response(400, json={"error": "unknown field response_format.schema"})
        return httpx.Response(200, json=chat_response('{"room_type": "office"}'))

    p = _planner(handler, json_schema=True, http_retries=0)
    assert p.room_type(S.RoomTypeRequest(text="an office")).room_type == "office"
    assert bodies[0]["response_format"] == {"type": "json_object", "schema": S.RoomTypeResponse.model_json_schema()}
    assert bodies[1]["response_format"] == {"type": "json_object"}  # JSON mode kept, only the schema dropped

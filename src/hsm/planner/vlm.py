"""VLM backend: every planner step through any OpenAI-compatible ``/chat/completions`` endpoint.

* prompts are package data (``hsm/data/prompts/*.txt``) with ``<PLACEHOLDER>`` fields filled from the
  typed request; images go as base64 PNG ``image_url`` parts;
* JSON mode (``response_format={"type": "json_object"}``) where the server supports it (a 400 that names
  ``response_format`` switches it off for the session);
* answers are **streamed** (server-sent events), so a slow model that is still producing tokens is never
  cut off; the timeout (``timeout_s``) applies to a *silent* connection only. A server that does not
  stream answers with one JSON body, which works the same;
* ``max_tokens`` per step from the size of the expected answer (:func:`answer_budget`); an answer cut off
  at the limit is retried once with twice the budget;
* a per-scene deadline (``deadline_s``): past it the run stops with a clear error (or, with
  ``fallback="rules"``, the rule planner answers every remaining step, each one recorded);
* every answer is parsed and validated against the step's pydantic response model and
  :func:`~hsm.planner.schema.check_response`; an invalid answer is retried a bounded number of times
  with the validation error fed back (a success on the last retry is a success); calls are stateless;
* a concurrency limit (semaphore) and exponential back-off on 429/5xx/transport errors
  (``Retry-After`` honoured, capped);
* a dead or broken endpoint is an :class:`EndpointError` that names the endpoint and the last error;
* progress per call (step, tokens so far, tokens per second) through a callback, and per-scene cost
  accounting (:class:`Usage`: calls, tokens, time, cost) that goes into ``scene.report.planner`` and
  ``hsm.log``;
* a content-addressed on-disk cache (:class:`ResponseCache`) keyed by base URL, model, the full effective
  request and the image hashes; only the endpoint's own answers are stored, never a fallback. Replay mode
  (``cache_only``, ``HSM_VLM_CACHE_ONLY=1``) answers from the cache alone and fails on a miss (for CI).

A step that fails raises :class:`PlannerStepError` (one line), and the run stops: later steps raise the
same error at once, and :meth:`VLMPlanner.end_scene` raises it even where the pipeline degraded around the
failed step, so nothing is written. Only with ``fallback="rules"`` does the offline rule planner answer a
failed step instead; each fallback is recorded (:attr:`VLMPlanner.fallbacks`) and logged.
"""

from __future__ import annotations

import base64
import hashlib
import json
import logging
import os
import re
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import httpx
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ..errors import HSMError, InputError
from ..io import atomic_write_text
from ..relations import Rel
from ..room import Room
from . import schema as S
from .base import PlannerStepError
from .roomfit import proposal_to_room

log = logging.getLogger("hsm.planner.vlm")

RETRY_STATUS = frozenset({408, 409, 425, 429, 500, 502, 503, 504})
CACHE_VERSION = 2
"""Bumped whenever the cache key's recipe changes (old entries are then simply not found)."""
TRANSPORT_KEYS = ("stream", "stream_options")
"""Request fields that change how the answer travels, not what it is: left out of the cache key."""


class EndpointError(PlannerStepError):
    """The endpoint cannot be reached or answers with something that is not a chat completion."""


class DeadlineError(PlannerStepError):
    """The per-scene deadline (``--vlm-deadline``) passed."""


def default_cache_dir() -> Path:
    """``$HSM_VLM_CACHE``, else ``$XDG_CACHE_HOME/hsm/vlm``, else ``~/.cache/hsm/vlm``."""
    env = os.environ.get("HSM_VLM_CACHE")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "hsm" / "vlm"


class VLMConfig(BaseModel):
    """Endpoint and call policy. ``api_key`` is never written to the cache or to logs."""

    model_config = ConfigDict(extra="forbid")

    base_url: str = Field(min_length=1)
    """e.g. ``http://127.0.0.1:8080/v1`` (``/chat/completions`` is appended)."""
    model: str = Field(min_length=1)
    api_key: str | None = Field(default=None, repr=False)
    timeout_s: float = Field(default=60.0, gt=0)
    """Longest silence on a connection (connect, or between two streamed chunks) before it is given up."""
    deadline_s: float | None = Field(default=900.0, gt=0)
    """Per-scene deadline over all calls (``None``: none). Past it: :class:`DeadlineError` or the fallback."""
    max_retries: int = Field(default=3, ge=0, le=10)
    """Extra attempts after an invalid answer (validation feedback)."""
    http_retries: int = Field(default=4, ge=0, le=10)
    """Extra attempts after 429/5xx/transport errors."""
    backoff_s: float = Field(default=0.5, ge=0)
    backoff_max_s: float = Field(default=20.0, ge=0)
    concurrency: int = Field(default=4, ge=1, le=64)
    temperature: float = Field(default=0.0, ge=0, le=2)
    seed: int | None = 0
    max_tokens: int | None = Field(default=2048, ge=16)
    """Upper bound of every step's answer budget (:func:`answer_budget`); ``None``: the budget alone."""
    stream: bool = True
    json_mode: bool = True
    json_schema: bool = False
    """Also send the step's JSON schema (``response_format={"type": "json_object", "schema": ...}``), which
    llama.cpp's servers turn into constrained decoding: a small model then always answers in shape.
    OpenAI's own API does not take it (a 400 naming ``schema`` switches it off)."""
    cache_dir: Path | None = None
    """``None``: no cache. From the environment: :func:`default_cache_dir` (``HSM_VLM_CACHE=off`` disables)."""
    price_prompt_per_1k: float = Field(default=0.0, ge=0)
    price_completion_per_1k: float = Field(default=0.0, ge=0)
    fallback: Literal["rules", "none"] = "none"
    """``rules``: the rule planner answers a step the model failed (recorded). ``none``: the run fails."""
    cache_only: bool = False
    """Replay mode: answer from the cache only; a miss fails the step instead of calling the endpoint."""

    @classmethod
    def from_env(cls, config_path: str | Path | None = None, **overrides: Any) -> VLMConfig:
        """Config from a JSON file (``config_path`` or ``HSM_VLM_CONFIG``), then the environment, then overrides."""
        data: dict[str, Any] = {}
        path = config_path or os.environ.get("HSM_VLM_CONFIG")
        if path:
            try:
                data.update(json.loads(Path(path).read_text(encoding="utf-8")))
            except (OSError, json.JSONDecodeError) as e:
                raise InputError(f"cannot read VLM config {path}: {e.__class__.__name__}") from None
        env = {
            "base_url": "HSM_VLM_BASE_URL",
            "model": "HSM_VLM_MODEL",
            "api_key": "HSM_VLM_API_KEY",
            "timeout_s": "HSM_VLM_TIMEOUT",
            "concurrency": "HSM_VLM_CONCURRENCY",
            "cache_dir": "HSM_VLM_CACHE",
            "cache_only": "HSM_VLM_CACHE_ONLY",
            "deadline_s": "HSM_VLM_DEADLINE",
            "fallback": "HSM_VLM_FALLBACK",
            "json_schema": "HSM_VLM_JSON_SCHEMA",
        }
        for key, var in env.items():
            if os.environ.get(var):
                data.setdefault(key, os.environ[var])
        data.setdefault("cache_dir", str(default_cache_dir()))
        if str(data.get("cache_dir")).lower() in ("off", "none", ""):
            data["cache_dir"] = None
        if str(data.get("deadline_s")).lower() in ("off", "none", "0"):
            data["deadline_s"] = None
        data.update({k: v for k, v in overrides.items() if v is not None})
        if not data.get("base_url") or not data.get("model"):
            raise InputError(
                "the vlm backend needs an endpoint: set HSM_VLM_BASE_URL and HSM_VLM_MODEL "
                "(and HSM_VLM_API_KEY if the server wants one) or pass a config file"
            )
        try:
            return cls.model_validate(data)
        except ValidationError as e:
            err = e.errors()[0]
            raise InputError(f"invalid VLM config: {'.'.join(map(str, err['loc']))}: {err['msg']}") from None


@dataclass
class Usage:
    """Token, time and cost accounting of one scene (reset by :meth:`VLMPlanner.begin_scene`)."""

    calls: int = 0
    """Requests the endpoint answered (cache hits not counted)."""
    cached_calls: int = 0
    http_retries: int = 0
    validation_retries: int = 0
    failed_steps: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    tokens_estimated: bool = False
    """True when a streaming server sent no usage: completion tokens counted as chunks, prompt tokens
    estimated from the prompt's length (4 characters a token)."""
    seconds: float = 0.0
    """Time spent waiting for the endpoint, summed over calls."""
    cost_usd: float = 0.0
    by_step: dict[str, int] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return {k: (dict(v) if isinstance(v, dict) else v) for k, v in self.__dict__.items()}


@dataclass(frozen=True)
class CallProgress:
    """One progress report of a call: while tokens stream in (``done=False``) and when it ends."""

    step: str
    attempt: int
    tokens: int
    seconds: float
    """Since the request was sent."""
    done: bool = False
    cached: bool = False
    finish_reason: str | None = None
    first_token_s: float | None = None
    """When the first token arrived (the prompt's processing time); ``None`` before, or when not streamed."""

    @property
    def tokens_per_s(self) -> float:
        """Generation speed: tokens over the time since the first token (or since the request)."""
        dt = self.seconds - (self.first_token_s or 0.0)
        return self.tokens / dt if dt > 0 else 0.0

    def line(self) -> str:
        if self.cached:
            return f"vlm {self.step}: answered from the cache"
        what = "done" if self.done else "so far"
        first = f" (first after {self.first_token_s:.1f} s)" if self.first_token_s is not None else ""
        return (
            f"vlm {self.step} (try {self.attempt}): {self.tokens} tokens {what}, {self.seconds:.1f} s{first}, "
            f"{self.tokens_per_s:.1f} tok/s" + (f", finish {self.finish_reason}" if self.finish_reason else "")
        )


ProgressFn = Callable[[CallProgress], None]


def _hash_images(obj: Any) -> Any:
    """The request with every inline image (``data:...;base64,...``) replaced by its SHA-256."""
    if isinstance(obj, dict):
        return {k: _hash_images(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_hash_images(v) for v in obj]
    if isinstance(obj, str) and obj.startswith("data:") and ";base64," in obj:
        raw = base64.b64decode(obj.partition(";base64,")[2])
        return "sha256:" + hashlib.sha256(raw).hexdigest()
    return obj


class ResponseCache:
    """Content-addressed store of the endpoint's chat-completion answers: ``dir/ab/<sha256>.json``."""

    def __init__(self, root: Path):
        self.root = Path(root)

    @staticmethod
    def key(payload: dict[str, Any], base_url: str = "") -> str:
        """SHA-256 of the canonical JSON of the base URL, model, the full request (``stream`` left out)
        and the hashes of its images."""
        request = _hash_images({k: v for k, v in payload.items() if k not in TRANSPORT_KEYS})
        blob = json.dumps(
            {"v": CACHE_VERSION, "base_url": base_url.rstrip("/"), "request": request},
            sort_keys=True,
            separators=(",", ":"),
            ensure_ascii=False,
        )
        return hashlib.sha256(blob.encode("utf-8")).hexdigest()

    def _path(self, key: str) -> Path:
        return self.root / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict | None:
        p = self._path(key)
        try:
            entry = json.loads(p.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            return None
        return entry.get("response") if isinstance(entry, dict) and isinstance(entry.get("response"), dict) else None

    def put(self, key: str, response: dict, meta: dict[str, Any]) -> None:
        """Store an answer *of the endpoint* (never a fallback) with where it came from."""
        atomic_write_text(
            self._path(key), json.dumps({**meta, "source": "endpoint", "response": response}, sort_keys=True)
        )


@dataclass(frozen=True)
class Step:
    prompt: str
    system: str
    response: type[BaseModel]


STEPS: dict[str, Step] = {
    "room_type": Step("room_type", "system_scene", S.RoomTypeResponse),
    "room_boundary": Step("room_boundary", "system_scene", S.RoomProposal),
    "describe_room": Step("describe_room", "system_scene", S.RoomDescription),
    "decompose": Step("requirements_decompose", "system_scene", S.DecomposeResponse),
    "group_motifs": Step("populate_surface_motifs", "system_furniture", S.MotifGrouping),
    "motif_hierarchy": Step("motif_hierarchy", "system_motif", S.MotifHierarchy),
    "motif_call": Step("motif_call", "system_motif", S.MotifCall),
    "validate_motif": Step("validate_motif", "system_motif", S.MotifValidation),
    "place_motifs": Step("populate_room_provided", "system_furniture", S.PlacementResponse),
    "extra_objects": Step("large_furniture_extra", "system_furniture", S.ExtraObjects),
    "small_hosts": Step("small_hosts", "system_small", S.SmallHosts),
    "distribute_small": Step("small_objects_layered", "system_small", S.SmallDistribution),
    "place_small": Step("populate_object_layered", "system_small", S.SmallPlacementResponse),
}


BUDGETS: dict[str, tuple[int, int]] = {
    "room_type": (48, 0),
    "room_boundary": (320, 0),
    "describe_room": (640, 0),
    "decompose": (256, 80),
    "group_motifs": (128, 64),
    "motif_hierarchy": (256, 64),
    "motif_call": (192, 0),
    "validate_motif": (128, 0),
    "place_motifs": (96, 64),
    "extra_objects": (320, 0),
    "small_hosts": (96, 64),
    "distribute_small": (128, 56),
    "place_small": (96, 64),
}
"""Answer size per step in tokens: ``(base, per item)``; items are the request's list entries, or for
the text-only steps the likely number of objects (a third of the words)."""


def answer_budget(step: str, req: BaseModel, cap: int | None = None) -> int:
    """``max_tokens`` for one step: its expected answer size with headroom, at most ``cap``."""
    base, per = BUDGETS.get(step, (512, 64))
    items = 0
    for name in type(req).model_fields:
        v = getattr(req, name)
        if isinstance(v, list) and not (v and isinstance(v[0], S.ViewImage)):
            items += len(v)
    if isinstance(req, S.DecomposeRequest):
        items = max(4, len(req.text.split()) // 3)
    budget = base + per * items
    return min(budget, cap) if cap else budget


def load_prompt(name: str) -> str:
    """A prompt template from package data."""
    return resources.files("hsm").joinpath("data", "prompts", f"{name}.txt").read_text(encoding="utf-8")


_PLACEHOLDER = re.compile(r"<([A-Z][A-Z_]+)>")


def _render_value(v: Any) -> str:
    if isinstance(v, str):
        return v
    if isinstance(v, BaseModel):
        v = v.model_dump(mode="json", exclude_none=True)
    elif isinstance(v, list):
        v = [x.model_dump(mode="json", exclude_none=True) if isinstance(x, BaseModel) else x for x in v]
    return json.dumps(v, ensure_ascii=False)


def fill(template: str, values: dict[str, Any]) -> str:
    """Replace ``<NAME>`` placeholders; an unfilled one is a programming error (``KeyError``)."""

    def sub(m: re.Match) -> str:
        if m.group(1) not in values:
            raise KeyError(f"prompt placeholder <{m.group(1)}> has no value")
        return _render_value(values[m.group(1)])

    return _PLACEHOLDER.sub(sub, template)


def _images(req: BaseModel) -> list[bytes]:
    out = []
    for name in type(req).model_fields:
        v = getattr(req, name)
        if isinstance(v, bytes):
            out.append(v)
        elif isinstance(v, list):
            out.extend(x.png for x in v if isinstance(x, S.ViewImage))
    return out


def _values(step: str, req: BaseModel, response: type[BaseModel]) -> dict[str, Any]:
    vals: dict[str, Any] = {}
    for name in type(req).model_fields:
        v = getattr(req, name)
        if isinstance(v, bytes) or (isinstance(v, list) and v and isinstance(v[0], S.ViewImage)):
            continue
        vals[name.upper()] = v
    if isinstance(req, S.RoomBoundaryRequest):
        vals["OBJECTS"] = [
            {"name": o.name, "dimensions": list(o.dimensions), "amount": o.amount}
            for o in req.plan.objects
            if o.kind == "floor"
        ]
    if isinstance(req, S.MotifCallRequest):
        from ..motifs.registry import describe_library

        vals["MOTIF_LIBRARY"] = describe_library()
    vals["RESPONSE_SCHEMA"] = json.dumps(response.model_json_schema(), separators=(",", ":"))
    vals["RELATION_NAMES"] = ", ".join(r.value for r in Rel)
    return vals


def extract_json(content: str) -> Any:
    """The JSON object in an answer: a fenced block, else the outermost ``{...}``, else the whole text."""
    m = re.search(r"```(?:json)?\s*(.*?)```", content, flags=re.S)
    text = m.group(1) if m else content
    if not m:
        a, b = text.find("{"), text.rfind("}")
        if a != -1 and b > a:
            text = text[a : b + 1]
    return json.loads(text)


def _one_line(e: Exception) -> str:
    if isinstance(e, ValidationError):
        parts = []
        for err in e.errors()[:3]:
            loc = ".".join(str(x) for x in err["loc"]) or "answer"
            msg = err["msg"].removeprefix("Value error, ")
            parts.append(f"{loc}: {msg}")
        return "; ".join(parts)
    return " ".join(str(e).split())[:400]


@dataclass(frozen=True)
class Answer:
    content: str
    finish_reason: str | None = None
    cached: bool = False


class VLMClient:
    """Streamed chat completions with caching, back-off, a deadline, a concurrency limit and accounting."""

    def __init__(
        self,
        config: VLMConfig,
        transport: httpx.BaseTransport | None = None,
        sleep: Callable[[float], None] = time.sleep,
        progress: ProgressFn | None = None,
    ):
        self.config = config
        url = config.base_url.rstrip("/")
        self.url = url if url.endswith("/chat/completions") else url + "/chat/completions"
        headers = {"Authorization": f"Bearer {config.api_key}"} if config.api_key else {}
        self.http = httpx.Client(timeout=httpx.Timeout(config.timeout_s), headers=headers, transport=transport)
        self.cache = ResponseCache(config.cache_dir) if config.cache_dir else None
        self.sleep = sleep
        self.progress = progress
        self.usage = Usage()
        self.deadline_at: float | None = None
        """``time.monotonic()`` after which no call may run (set by :meth:`start_clock`)."""
        self._lock = threading.Lock()
        self._sem = threading.BoundedSemaphore(config.concurrency)
        self._json_mode = config.json_mode
        self._json_schema = config.json_schema
        self._stream_options = True

    def close(self) -> None:
        self.http.close()

    def start_clock(self) -> None:
        """Start the per-scene deadline now."""
        d = self.config.deadline_s
        self.deadline_at = time.monotonic() + d if d else None

    def remaining(self) -> float | None:
        return None if self.deadline_at is None else self.deadline_at - time.monotonic()

    def _check_deadline(self, step: str, during: str = "") -> None:
        left = self.remaining()
        if left is not None and left <= 0:
            raise DeadlineError(
                f"{step}: the per-scene deadline of {self.config.deadline_s:g} s passed{during}; "
                "raise it with --vlm-deadline, or let the rule planner take over with "
                "--fallback rules"
            )

    def payload(
        self, messages: list[dict], max_tokens: int | None = None, schema: dict | None = None
    ) -> dict[str, Any]:
        body: dict[str, Any] = {
            "model": self.config.model,
            "messages": messages,
            "temperature": self.config.temperature,
        }
        if self.config.seed is not None:
            body["seed"] = self.config.seed
        tokens = max_tokens or self.config.max_tokens
        if tokens:
            body["max_tokens"] = tokens
        if self._json_mode:
            body["response_format"] = {"type": "json_object"}
            if schema is not None and self._json_schema:
                body["response_format"]["schema"] = schema
        return body

    def cache_key(self, body: dict) -> str:
        return ResponseCache.key(body, self.url)

    def chat(
        self,
        messages: list[dict],
        step: str = "chat",
        max_tokens: int | None = None,
        attempt: int = 1,
        schema: dict | None = None,
    ) -> Answer:
        """The assistant's answer to ``messages`` (from the cache when the same request was made before)."""
        if self.deadline_at is None and self.config.deadline_s:
            self.start_clock()
        body = self.payload(messages, max_tokens, schema)
        hit = self.cache.get(self.cache_key(body)) if self.cache is not None else None
        if hit is not None:
            with self._lock:
                self.usage.cached_calls += 1
            if self.progress is not None:
                self.progress(CallProgress(step, attempt, 0, 0.0, done=True, cached=True))
            return self._answer(hit, step, cached=True)
        if self.config.cache_only:
            where = self.config.cache_dir
            raise EndpointError(
                f"{step}: replay mode (cache only) and no cached answer for this request in "
                f"{where} (endpoint {self.url}, model {self.config.model}); record it by running "
                "once against the endpoint without HSM_VLM_CACHE_ONLY"
            )
        self._check_deadline(step)
        t0 = time.perf_counter()
        try:
            data, sent = self._post(body, step, attempt)
        finally:
            with self._lock:
                self.usage.seconds += time.perf_counter() - t0
        seconds = time.perf_counter() - t0
        u = data.get("usage") or {}
        pt, ct = int(u.get("prompt_tokens") or 0), int(u.get("completion_tokens") or 0)
        if data.get("_tokens_estimated"):  # no usage from the server: about 4 characters per prompt token
            pt = len(json.dumps(body["messages"], ensure_ascii=False)) // 4
        with self._lock:
            self.usage.calls += 1
            self.usage.prompt_tokens += pt
            self.usage.completion_tokens += ct
            self.usage.tokens_estimated |= bool(data.get("_tokens_estimated"))
            self.usage.cost_usd += (
                pt / 1000 * self.config.price_prompt_per_1k + ct / 1000 * self.config.price_completion_per_1k
            )
            self.usage.by_step[step] = self.usage.by_step.get(step, 0) + 1
        answer = self._answer(data, step)
        done = CallProgress(
            step,
            attempt,
            ct,
            seconds,
            done=True,
            finish_reason=answer.finish_reason,
            first_token_s=data.get("_first_token_s"),
        )
        log.info("%s; prompt %s%d tokens", done.line(), "~" if data.get("_tokens_estimated") else "", pt)
        if self.progress is not None:
            self.progress(done)
        if self.cache is not None:
            self.cache.put(
                self.cache_key(sent),
                {k: v for k, v in data.items() if not k.startswith("_")},
                {"base_url": self.url, "model": self.config.model, "step": step},
            )
        return answer

    def _answer(self, data: dict, step: str, cached: bool = False) -> Answer:
        try:
            choice = data["choices"][0]
            content = choice["message"]["content"]
        except (KeyError, IndexError, TypeError):
            raise EndpointError(f"{step}: the answer of {self.url} has no choices[0].message.content") from None
        if not isinstance(content, str):
            raise EndpointError(f"{step}: the message content in the answer of {self.url} is not text")
        return Answer(content, choice.get("finish_reason") if isinstance(choice, dict) else None, cached)

    def _timeout(self) -> httpx.Timeout:
        t = self.config.timeout_s
        left = self.remaining()
        if left is not None:
            t = max(0.05, min(t, left))
        return httpx.Timeout(t)

    def _post(self, body: dict, step: str, attempt: int) -> tuple[dict, dict]:
        cfg = self.config
        last = ""
        tries = 0
        while tries <= cfg.http_retries:
            self._check_deadline(step, f" (last error: {last})" if last else "")
            wait = min(cfg.backoff_max_s, cfg.backoff_s * (2**tries))
            sent = dict(body)
            if cfg.stream:
                sent["stream"] = True
                if self._stream_options:
                    sent["stream_options"] = {"include_usage": True}
            try:
                with self._sem, self.http.stream("POST", self.url, json=sent, timeout=self._timeout()) as r:
                    if r.status_code == 200:
                        if "text/event-stream" in r.headers.get("content-type", ""):
                            return self._read_stream(r, step, attempt), body
                        r.read()
                        try:
                            data = r.json()
                        except ValueError:
                            data = None
                        if not isinstance(data, dict):
                            raise EndpointError(
                                f"{step}: {self.url} answered HTTP 200 with a body that is not a JSON object"
                            )
                        return data, body
                    r.read()
                    text = " ".join(r.text.split())
            except httpx.TimeoutException:
                self._check_deadline(step, " while waiting for the endpoint")
                last = f"no data for {cfg.timeout_s:g} s (a silent connection)"
            except httpx.TransportError as e:
                last = f"{e.__class__.__name__}: {' '.join(str(e).split())[:200]}" if str(e) else e.__class__.__name__
            else:
                rf = body.get("response_format") or {}
                if r.status_code == 400 and "schema" in text and "schema" in rf:
                    self._json_schema = False  # constrained decoding unsupported: plain JSON mode
                    body = {**body, "response_format": {"type": "json_object"}}
                    continue
                if r.status_code == 400 and "response_format" in text and "response_format" in body:
                    self._json_mode = False  # JSON mode unsupported: ask without it, the prompt demands JSON
                    body = {k: v for k, v in body.items() if k != "response_format"}
                    continue  # not a retry: the same attempt without JSON mode
                if r.status_code == 400 and "stream_options" in text and self._stream_options:
                    self._stream_options = False
                    continue
                if r.status_code not in RETRY_STATUS:
                    raise EndpointError(
                        f"{step}: the endpoint {self.url} refused the request: HTTP {r.status_code} {text[:200]}"
                    )
                last = f"HTTP {r.status_code} {text[:120]}".strip()
                ra = r.headers.get("retry-after")
                if ra:
                    try:
                        wait = min(cfg.backoff_max_s, max(0.0, float(ra)))
                    except ValueError:
                        pass
            if tries < cfg.http_retries:
                with self._lock:
                    self.usage.http_retries += 1
                left = self.remaining()
                self.sleep(wait if left is None else max(0.0, min(wait, left)))
            tries += 1
        raise EndpointError(
            f"{step}: no answer from the endpoint {self.url} after {cfg.http_retries + 1} tries (last error: {last})"
        )

    def _read_stream(self, r: httpx.Response, step: str, attempt: int) -> dict:
        """Assemble a streamed (SSE) chat completion; reports progress as tokens arrive."""
        parts: list[str] = []
        chunks = 0
        finish = None
        usage: dict | None = None
        model = None
        t0 = time.perf_counter()
        last_report = t0
        first: float | None = None
        for line in r.iter_lines():
            if not line.startswith("data:"):
                continue
            data = line[5:].strip()
            if data == "[DONE]":
                break
            try:
                event = json.loads(data)
            except json.JSONDecodeError:
                raise EndpointError(f"{step}: {self.url} streamed an event that is not JSON: {data[:120]}") from None
            if not isinstance(event, dict):
                continue
            if event.get("error"):
                raise EndpointError(
                    f"{step}: {self.url} reported an error mid-answer: {' '.join(str(event['error']).split())[:200]}"
                )
            model = event.get("model", model)
            if isinstance(event.get("usage"), dict):
                usage = event["usage"]
            for choice in event.get("choices") or []:
                delta = choice.get("delta") or choice.get("message") or {}
                piece = delta.get("content")
                if isinstance(piece, str) and piece:
                    parts.append(piece)
                    chunks += 1
                    if first is None:
                        first = time.perf_counter() - t0
                finish = choice.get("finish_reason") or finish
            now = time.perf_counter()
            if now - last_report >= 1.0:
                last_report = now
                if self.progress is not None:
                    self.progress(CallProgress(step, attempt, chunks, now - t0, first_token_s=first))
            self._check_deadline(
                step,
                f" during this call ({chunks} tokens so far, "
                f"{CallProgress(step, attempt, chunks, now - t0, first_token_s=first).tokens_per_s:.1f} tok/s)",
            )
        out: dict[str, Any] = {
            "object": "chat.completion",
            "model": model,
            "choices": [
                {"index": 0, "message": {"role": "assistant", "content": "".join(parts)}, "finish_reason": finish}
            ],
        }
        out["_first_token_s"] = first
        if usage is not None:
            out["usage"] = usage
        else:
            out["usage"] = {"prompt_tokens": 0, "completion_tokens": chunks, "total_tokens": chunks}
            out["_tokens_estimated"] = True
        return out


def _user_message(text: str, images: list[bytes]) -> dict:
    if not images:
        return {"role": "user", "content": text}
    parts: list[dict] = [{"type": "text", "text": text}]
    for png in images:
        parts.append(
            {
                "type": "image_url",
                "image_url": {"url": "data:image/png;base64," + base64.b64encode(png).decode("ascii")},
            }
        )
    return {"role": "user", "content": parts}


@dataclass(frozen=True)
class Fallback:
    """A step the rule planner answered instead of the model, and why."""

    step: str
    reason: str


class VLMPlanner:
    """The planner interface answered by a VLM behind an OpenAI-compatible endpoint."""

    name = "vlm"

    def __init__(
        self,
        config: VLMConfig,
        transport: httpx.BaseTransport | None = None,
        sleep: Callable[[float], None] = time.sleep,
        progress: ProgressFn | None = None,
    ):
        self.config = config
        self.client = VLMClient(config, transport=transport, sleep=sleep, progress=progress)
        self.fallbacks: list[Fallback] = []
        """Every step answered by the rule planner, in order (``fallback="rules"`` only)."""
        self.failure: PlannerStepError | None = None
        """The first failed step when there is no fallback: the run has failed, later steps raise it at once."""
        self._down: str | None = None
        """Why the endpoint is no longer asked in this scene (dead, deadline passed)."""
        self._state = threading.Lock()
        self._fallback = None
        if config.fallback == "rules":
            from .rules import RulePlanner

            self._fallback = RulePlanner()

    @property
    def usage(self) -> Usage:
        return self.client.usage

    @property
    def events(self) -> list[str]:
        """One line per fallback (for printing)."""
        return [f"fallback: {f.step}: {f.reason}; answered by the rule planner instead" for f in self.fallbacks]

    def close(self) -> None:
        self.client.close()

    def begin_scene(self) -> None:
        """Start a new scene: fresh accounting, no failure, the deadline clock started now."""
        with self._state:
            self.client.usage = Usage()
            self.fallbacks = []
            self.failure = None
            self._down = None
        self.client.start_clock()

    def reset_usage(self) -> Usage:
        """Start accounting for a new scene; returns the finished scene's usage."""
        done = self.client.usage
        self.begin_scene()
        return done

    def end_scene(self) -> dict[str, Any]:
        """The scene's accounting (the fields of :class:`hsm.scene.PlannerUsage`, for ``scene.report.planner``),
        also logged.

        Raises the failure of the run (a step failed and there is no fallback), even where the pipeline
        worked around the failed step, so that no scene is written from a half-answered run.
        """
        if self.failure is not None:
            raise self.failure
        u = self.usage
        out = {
            "backend": "vlm",
            "endpoint": self.client.url,
            "model": self.config.model,
            "calls": u.calls,
            "cached_calls": u.cached_calls,
            "http_retries": u.http_retries,
            "validation_retries": u.validation_retries,
            "prompt_tokens": u.prompt_tokens,
            "completion_tokens": u.completion_tokens,
            "tokens_estimated": u.tokens_estimated,
            "seconds": round(u.seconds, 3),
            "cost_usd": round(u.cost_usd, 6),
            "fallbacks": [{"step": f.step, "reason": f.reason} for f in self.fallbacks],
        }
        log.info(
            "vlm usage: %d calls (%d from the cache), %d prompt + %d completion tokens%s, %.1f s, $%.4f, %d fallbacks",
            u.calls,
            u.cached_calls,
            u.prompt_tokens,
            u.completion_tokens,
            " (estimated)" if u.tokens_estimated else "",
            u.seconds,
            u.cost_usd,
            len(self.fallbacks),
        )
        return out

    # --- the generic step ---------------------------------------------------------------------

    def ask(self, step: str, req: BaseModel, check: Callable[[Any], Any] | None = None) -> Any:
        """Run one step: render, call, validate, retry with feedback; the validated response.

        ``check(response)`` may raise ``ValueError``/``HSMError`` (fed back) or return a converted value.
        """
        spec = STEPS[step]
        system = load_prompt(spec.system)
        task = fill(load_prompt(spec.prompt), _values(step, req, spec.response))
        images = _images(req)
        base = [{"role": "system", "content": system}, _user_message(task, images)]
        messages = base
        budget = answer_budget(step, req, self.config.max_tokens)
        cut_retry = False
        error = ""
        for attempt in range(self.config.max_retries + 1):
            answer = self.client.chat(
                messages, step=step, max_tokens=budget, attempt=attempt + 1, schema=spec.response.model_json_schema()
            )
            content = answer.content
            try:
                data = extract_json(content)
                resp = spec.response.model_validate(data)
                S.check_response(req, resp)
                out = check(resp) if check is not None else resp
                return resp if out is None else out
            except (ValueError, ValidationError, HSMError, KeyError, TypeError) as e:
                error = (
                    _one_line(e)
                    if not isinstance(e, json.JSONDecodeError)
                    else f"the answer is not JSON ({e.msg} at position {e.pos})"
                )
                if answer.finish_reason == "length":
                    error = f"the answer was cut off at the limit of {budget} tokens ({error}); answer more briefly"
                    cap = self.config.max_tokens or 4 * budget
                    if not cut_retry and budget < cap:
                        budget, cut_retry = min(cap, 2 * budget), True
                if attempt < self.config.max_retries:
                    with self.client._lock:
                        self.client.usage.validation_retries += 1
                    feedback = fill(load_prompt("invalid_response"), {"ERROR": error})
                    # stateless: the task, the last bad answer and the error, never the whole history
                    messages = base + [
                        {"role": "assistant", "content": content[:4000]},
                        {"role": "user", "content": feedback},
                    ]
        with self.client._lock:
            self.client.usage.failed_steps += 1
        raise PlannerStepError(
            f"{step}: no valid answer after {self.config.max_retries + 1} tries "
            f"(endpoint {self.client.url}, model {self.config.model}): {error}"
        )

    def _run(self, step: str, req: BaseModel, fallback: Callable[[], Any], check=None) -> Any:
        with self._state:
            failure, down = self.failure, self._down
        if failure is not None:
            raise failure  # the run has failed already: ask nothing more
        if down is not None and self._fallback is not None:
            return self._fall_back(step, f"not asked ({down})", fallback)
        try:
            return self.ask(step, req, check)
        except PlannerStepError as e:
            with self._state:
                if isinstance(e, (EndpointError, DeadlineError)) and self._down is None:
                    self._down = f"the endpoint gave up at {e}" if isinstance(e, EndpointError) else str(e)
                if self._fallback is None:
                    if self.failure is None:
                        self.failure = e
                    raise self.failure from None
            return self._fall_back(step, str(e), fallback)

    def _fall_back(self, step: str, reason: str, answer: Callable[[], Any]) -> Any:
        reason = reason.removeprefix(f"{step}: ")
        with self._state:
            self.fallbacks.append(Fallback(step, reason))
        log.warning("fallback: %s: %s; answered by the rule planner instead", step, reason)
        return answer()

    def _rules(self) -> Any:
        """The fallback rule planner (only called where ``fallback="rules"``)."""
        if self._fallback is None:  # pragma: no cover - _run never falls back without one
            raise RuntimeError("no fallback planner configured")
        return self._fallback

    def ask_many(self, calls: list[tuple[str, BaseModel]]) -> list[Any]:
        """Independent steps in parallel (bounded by the concurrency limit); answers in order."""
        with ThreadPoolExecutor(max_workers=self.config.concurrency) as pool:
            return list(pool.map(lambda c: self.ask(*c), calls))

    # --- the planner interface -------------------------------------------------------------------

    def room_type(self, req: S.RoomTypeRequest) -> S.RoomTypeResponse:
        return self._run("room_type", req, lambda: self._rules().room_type(req))

    def decompose(self, text: str) -> S.RequirementPlan:
        rt = self.room_type(S.RoomTypeRequest(text=text)).room_type
        req = S.DecomposeRequest(text=text)

        asked = {"missing": False}

        def check(resp: S.DecomposeResponse) -> S.RequirementPlan:
            plan = resp.to_plan(rt)
            odd = _implausible(plan)
            if odd:
                raise ValueError("implausible dimensions (metres, [width, height, depth]): " + "; ".join(odd))
            missing = _missing(text, plan)
            if missing and not asked["missing"] and self.config.max_retries > 0:
                asked["missing"] = True  # ask once; a model that insists is trusted, and the plan says so
                raise ValueError(f"the decomposition misses objects the description names: {', '.join(missing)}")
            if missing:
                plan = plan.model_copy(
                    update={
                        "notes": [
                            *plan.notes,
                            f"the model left out objects the rule grammar reads in the text: {', '.join(missing)}",
                        ]
                    }
                )
            return plan

        return self._run("decompose", req, lambda: self._rules().decompose(text), check)

    def propose_room(self, req: S.RoomBoundaryRequest) -> S.RoomProposal:
        def check(resp: S.RoomProposal) -> None:
            proposal_to_room(resp, req.room_type)

        return self._run("room_boundary", req, lambda: self._rules().propose_room(req), check)

    def room_boundary(self, text: str, plan: S.RequirementPlan, seed: int) -> Room:
        prop = self.propose_room(S.RoomBoundaryRequest(text=text, room_type=plan.room_type, plan=plan, seed=seed))
        return proposal_to_room(prop, plan.room_type)

    def describe_room(self, req: S.DescribeRoomRequest) -> S.RoomDescription:
        return self._run("describe_room", req, lambda: self._rules().describe_room(req))

    def group_motifs(self, req: S.MotifGroupingRequest) -> S.MotifGrouping:
        return self._run("group_motifs", req, lambda: self._rules().group_motifs(req))

    def motif_hierarchy(self, req: S.MotifHierarchyRequest) -> S.MotifHierarchy:
        return self._run("motif_hierarchy", req, lambda: self._rules().motif_hierarchy(req))

    def motif_call(self, req: S.MotifCallRequest) -> S.MotifCall:
        def check(resp: S.MotifCall) -> None:
            # the call must parse and match a motif's typed signature; the error is fed back for a retry
            from ..motifs.calls import parse_call

            if not resp.call:
                raise ValueError("give the motif-library call in the 'call' field")
            parse_call(resp.call, [o.name for o in req.objects])

        return self._run("motif_call", req, lambda: self._rules().motif_call(req), check)

    def validate_motif(self, req: S.MotifValidationRequest) -> S.MotifValidation:
        return self._run("validate_motif", req, lambda: self._rules().validate_motif(req))

    def place_motifs(self, req: S.PlacementRequest) -> S.PlacementResponse:
        return self._run("place_motifs", req, lambda: self._rules().place_motifs(req))

    def extra_objects(self, req: S.ExtraObjectsRequest) -> S.ExtraObjects:
        return self._run("extra_objects", req, lambda: self._rules().extra_objects(req))

    def small_hosts(self, req: S.SmallHostsRequest) -> S.SmallHosts:
        return self._run("small_hosts", req, lambda: self._rules().small_hosts(req))

    def distribute_small(self, req: S.SmallDistributionRequest) -> S.SmallDistribution:
        return self._run("distribute_small", req, lambda: self._rules().distribute_small(req))

    def place_small(self, req: S.SmallPlacementRequest) -> S.SmallPlacementResponse:
        return self._run("place_small", req, lambda: self._rules().place_small(req))


def _missing(text: str, plan: S.RequirementPlan) -> list[str]:
    """Objects the text plainly names (known categories) that the model's decomposition lacks.

    A category counts as present when the model names it, a narrower or a broader one of the same
    family ("table" for the grammar's "dining table", "office chair" for "chair").
    """
    from .. import categories as cats
    from .parse import parse

    def chain(c) -> set[str]:
        out: set[str] = set()
        while c is not None and c.name not in out:
            out.add(c.name)
            c = cats.find(c.parent) if c.parent else None
        return out

    have = []
    for o in plan.objects:
        c = cats.lookup(o.name)[0]
        have.append((c.name if c else cats.normalize(o.name), chain(c)))
    missing = []
    for o in parse(text).objects:
        c, _ = cats.lookup(o.name)
        if c is None:
            continue
        mine = chain(c)
        if not any(c.name in up or name in mine for name, up in have):
            missing.append(o.name)
    return sorted(set(missing))


PLAUSIBLE_FACTOR = 8.0
"""A known object's size may differ from its category's typical size by at most this factor per axis
(sorted axes, so a book lying flat is fine)."""


def _implausible(plan: S.RequirementPlan) -> list[str]:
    """Objects whose size is far from their category's typical size (e.g. centimetres given as metres)."""
    from .. import categories as cats

    out = []
    for o in plan.objects:
        c, how = cats.lookup(o.name)
        if c is None or how == "head":
            continue
        got, typ = sorted(o.dimensions), sorted(c.dims)
        if any(g > t * PLAUSIBLE_FACTOR or g < t / PLAUSIBLE_FACTOR for g, t in zip(got[1:], typ[1:], strict=False)):
            out.append(f"{o.name} {list(o.dimensions)} (typical {list(c.dims)})")
    return out

"""VLM backend: every planner step through any OpenAI-compatible ``/chat/completions`` endpoint.

* prompts are package data (``hsm/data/prompts/*.txt``) with ``<PLACEHOLDER>`` fields filled from the
  typed request; images go as base64 PNG ``image_url`` parts;
* JSON mode (``response_format={"type": "json_object"}``) where the server supports it (a 400 that names
  ``response_format`` switches it off for the session);
* every answer is parsed and validated against the step's pydantic response model and
  :func:`~hsm.planner.schema.check_response`; an invalid answer is retried a bounded number of times
  with the validation error fed back (a success on the last retry is a success);
* calls are stateless: a retry sends the system prompt, the task, the last bad answer and the error,
  never a growing history;
* a concurrency limit (semaphore), timeouts, and exponential back-off on 429/5xx/transport errors
  (``Retry-After`` honoured, capped);
* token and cost accounting (:class:`Usage`), reset per scene with :meth:`VLMPlanner.reset_usage`;
* a content-addressed on-disk cache (:class:`ResponseCache`) keyed by model, messages, images and
  parameters, so a re-run costs nothing.

A step that still fails raises :class:`PlannerStepError` (one line) or, with ``fallback="rules"``
(the default), is answered by the offline rule planner and recorded in :attr:`VLMPlanner.events`.
"""

from __future__ import annotations

import base64
import hashlib
import json
import os
import re
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Callable, Literal

import httpx
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ..errors import HSMError, InputError
from ..io import atomic_write_text
from ..room import Room
from . import schema as S
from .base import PlannerStepError
from .roomfit import proposal_to_room

RETRY_STATUS = frozenset({408, 409, 425, 429, 500, 502, 503, 504})




class VLMConfig(BaseModel):
    """Endpoint and call policy. ``api_key`` is never written to the cache or to logs."""

    model_config = ConfigDict(extra="forbid")

    base_url: str = Field(min_length=1)
    """e.g. ``http://127.0.0.1:8080/v1`` (``/chat/completions`` is appended)."""
    model: str = Field(min_length=1)
    api_key: str | None = Field(default=None, repr=False)
    timeout_s: float = Field(60.0, gt=0)
    max_retries: int = Field(3, ge=0, le=10)
    """Extra attempts after an invalid answer (validation feedback)."""
    http_retries: int = Field(4, ge=0, le=10)
    """Extra attempts after 429/5xx/transport errors."""
    backoff_s: float = Field(0.5, ge=0)
    backoff_max_s: float = Field(20.0, ge=0)
    concurrency: int = Field(4, ge=1, le=64)
    temperature: float = Field(0.0, ge=0, le=2)
    seed: int | None = 0
    max_tokens: int | None = Field(2048, ge=16)
    json_mode: bool = True
    cache_dir: Path | None = None
    """``None``: no cache. From the environment: ``HSM_VLM_CACHE`` (``off`` disables)."""
    price_prompt_per_1k: float = Field(0.0, ge=0)
    price_completion_per_1k: float = Field(0.0, ge=0)
    fallback: Literal["rules", "none"] = "rules"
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
        env = {"base_url": "HSM_VLM_BASE_URL", "model": "HSM_VLM_MODEL", "api_key": "HSM_VLM_API_KEY",
               "timeout_s": "HSM_VLM_TIMEOUT", "concurrency": "HSM_VLM_CONCURRENCY", "cache_dir": "HSM_VLM_CACHE",
               "cache_only": "HSM_VLM_CACHE_ONLY"}
        for key, var in env.items():
            if os.environ.get(var):
                data.setdefault(key, os.environ[var])
        data.setdefault("cache_dir", str(Path.home() / ".cache" / "hsm" / "vlm"))
        if str(data.get("cache_dir")).lower() in ("off", "none", ""):
            data["cache_dir"] = None
        data.update({k: v for k, v in overrides.items() if v is not None})
        if not data.get("base_url") or not data.get("model"):
            raise InputError("the vlm backend needs an endpoint: set HSM_VLM_BASE_URL and HSM_VLM_MODEL "
                             "(and HSM_VLM_API_KEY if the server wants one) or pass a config file")
        try:
            return cls.model_validate(data)
        except ValidationError as e:
            err = e.errors()[0]
            raise InputError(f"invalid VLM config: {'.'.join(map(str, err['loc']))}: {err['msg']}") from None


@dataclass
class Usage:
    """Token and cost accounting (reset per scene)."""

    calls: int = 0
    cached_calls: int = 0
    http_retries: int = 0
    validation_retries: int = 0
    failed_steps: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    cost_usd: float = 0.0
    by_step: dict[str, int] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return {k: (dict(v) if isinstance(v, dict) else v) for k, v in self.__dict__.items()}


class ResponseCache:
    """Content-addressed store of raw chat-completion responses: ``dir/ab/<sha256>.json``."""

    def __init__(self, root: Path):
        self.root = Path(root)

    @staticmethod
    def key(payload: dict[str, Any]) -> str:
        """SHA-256 of the canonical JSON of model, messages (images inline) and parameters."""
        blob = json.dumps(payload, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
        return hashlib.sha256(blob.encode("utf-8")).hexdigest()

    def _path(self, key: str) -> Path:
        return self.root / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict | None:
        p = self._path(key)
        try:
            return json.loads(p.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            return None

    def put(self, key: str, response: dict) -> None:
        atomic_write_text(self._path(key), json.dumps(response, sort_keys=True))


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
        vals["OBJECTS"] = [{"name": o.name, "dimensions": list(o.dimensions), "amount": o.amount}
                           for o in req.plan.objects if o.kind == "floor"]
    if isinstance(req, S.MotifCallRequest):
        from ..motifs.registry import describe_library

        vals["MOTIF_LIBRARY"] = describe_library()
    vals["RESPONSE_SCHEMA"] = json.dumps(response.model_json_schema(), separators=(",", ":"))
    return vals


def extract_json(content: str) -> Any:
    """The JSON object in an answer: a fenced block, else the outermost ``{...}``, else the whole text."""
    m = re.search(r"```(?:json)?\s*(.*?)```", content, flags=re.S)
    text = m.group(1) if m else content
    if not m:
        a, b = text.find("{"), text.rfind("}")
        if a != -1 and b > a:
            text = text[a:b + 1]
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


class VLMClient:
    """Chat completions with caching, back-off, a concurrency limit and accounting."""

    def __init__(self, config: VLMConfig, transport: httpx.BaseTransport | None = None,
                 sleep: Callable[[float], None] = time.sleep):
        self.config = config
        url = config.base_url.rstrip("/")
        self.url = url if url.endswith("/chat/completions") else url + "/chat/completions"
        headers = {"Authorization": f"Bearer {config.api_key}"} if config.api_key else {}
        self.http = httpx.Client(timeout=httpx.Timeout(config.timeout_s), headers=headers, transport=transport)
        self.cache = ResponseCache(config.cache_dir) if config.cache_dir else None
        self.sleep = sleep
        self.usage = Usage()
        self._lock = threading.Lock()
        self._sem = threading.BoundedSemaphore(config.concurrency)
        self._json_mode = config.json_mode

    def close(self) -> None:
        self.http.close()

    def payload(self, messages: list[dict]) -> dict[str, Any]:
        body: dict[str, Any] = {"model": self.config.model, "messages": messages,
                                "temperature": self.config.temperature}
        if self.config.seed is not None:
            body["seed"] = self.config.seed
        if self.config.max_tokens:
            body["max_tokens"] = self.config.max_tokens
        if self._json_mode:
            body["response_format"] = {"type": "json_object"}
        return body

    def chat(self, messages: list[dict], step: str = "chat") -> str:
        """The assistant's text for ``messages`` (from the cache when the same request was made before)."""
        body = self.payload(messages)
        hit = self.cache.get(ResponseCache.key(body)) if self.cache is not None else None
        if hit is not None:
            with self._lock:
                self.usage.cached_calls += 1
            return self._content(hit, step)
        if self.config.cache_only:
            raise PlannerStepError(f"{step}: no cached answer for this request and the backend is in cache-only mode")
        data, sent = self._post(body, step)
        with self._lock:
            u = data.get("usage") or {}
            pt, ct = int(u.get("prompt_tokens") or 0), int(u.get("completion_tokens") or 0)
            self.usage.calls += 1
            self.usage.prompt_tokens += pt
            self.usage.completion_tokens += ct
            self.usage.cost_usd += pt / 1000 * self.config.price_prompt_per_1k + \
                ct / 1000 * self.config.price_completion_per_1k
            self.usage.by_step[step] = self.usage.by_step.get(step, 0) + 1
        content = self._content(data, step)
        if self.cache is not None:
            self.cache.put(ResponseCache.key(sent), data)
        return content

    @staticmethod
    def _content(data: dict, step: str) -> str:
        try:
            content = data["choices"][0]["message"]["content"]
        except (KeyError, IndexError, TypeError):
            raise PlannerStepError(f"{step}: the endpoint's answer has no choices[0].message.content") from None
        if not isinstance(content, str):
            raise PlannerStepError(f"{step}: the endpoint's message content is not text")
        return content

    def _post(self, body: dict, step: str) -> tuple[dict, dict]:
        cfg = self.config
        last = ""
        attempt = 0
        while attempt <= cfg.http_retries:
            wait = min(cfg.backoff_max_s, cfg.backoff_s * (2 ** attempt))
            try:
                with self._sem:
                    r = self.http.post(self.url, json=body)
            except httpx.TimeoutException:
                last = f"timed out after {cfg.timeout_s:g} s"
            except httpx.TransportError as e:
                last = f"cannot reach {self.url} ({e.__class__.__name__})"
            else:
                if r.status_code == 200:
                    try:
                        data = r.json()
                    except ValueError:
                        data = None
                    if not isinstance(data, dict):
                        raise PlannerStepError(f"{step}: the endpoint answered HTTP 200 with a body that is "
                                               "not a JSON object")
                    return data, body
                if r.status_code == 400 and "response_format" in r.text and "response_format" in body:
                    self._json_mode = False  # JSON mode unsupported: ask without it, the prompt demands JSON
                    body = {k: v for k, v in body.items() if k != "response_format"}
                    continue  # not a retry: the same attempt without JSON mode
                if r.status_code not in RETRY_STATUS:
                    raise PlannerStepError(f"{step}: the endpoint refused the request: HTTP {r.status_code} "
                                           f"{' '.join(r.text.split())[:160]}")
                last = f"HTTP {r.status_code}"
                ra = r.headers.get("retry-after")
                if ra:
                    try:
                        wait = min(cfg.backoff_max_s, max(0.0, float(ra)))
                    except ValueError:
                        pass
            if attempt < cfg.http_retries:
                with self._lock:
                    self.usage.http_retries += 1
                self.sleep(wait)
            attempt += 1
        raise PlannerStepError(f"{step}: no answer from the endpoint after {cfg.http_retries + 1} tries ({last})")


def _user_message(text: str, images: list[bytes]) -> dict:
    if not images:
        return {"role": "user", "content": text}
    parts: list[dict] = [{"type": "text", "text": text}]
    for png in images:
        parts.append({"type": "image_url",
                      "image_url": {"url": "data:image/png;base64," + base64.b64encode(png).decode("ascii")}})
    return {"role": "user", "content": parts}


class VLMPlanner:
    """The planner interface answered by a VLM behind an OpenAI-compatible endpoint."""

    name = "vlm"

    def __init__(self, config: VLMConfig, transport: httpx.BaseTransport | None = None,
                 sleep: Callable[[float], None] = time.sleep):
        self.config = config
        self.client = VLMClient(config, transport=transport, sleep=sleep)
        self.events: list[str] = []
        """One line per step that failed and was answered by the fallback planner."""
        self._fallback = None
        if config.fallback == "rules":
            from .rules import RulePlanner

            self._fallback = RulePlanner()

    @property
    def usage(self) -> Usage:
        return self.client.usage

    def close(self) -> None:
        self.client.close()

    def reset_usage(self) -> Usage:
        """Start accounting for a new scene; returns the finished scene's usage."""
        done, self.client.usage = self.client.usage, Usage()
        self.events = []
        return done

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
        error = ""
        for attempt in range(self.config.max_retries + 1):
            content = self.client.chat(messages, step=step)
            try:
                data = extract_json(content)
                resp = spec.response.model_validate(data)
                S.check_response(req, resp)
                out = check(resp) if check is not None else resp
                return resp if out is None else out
            except (ValueError, ValidationError, HSMError, KeyError, TypeError) as e:
                error = _one_line(e) if not isinstance(e, json.JSONDecodeError) else \
                    f"the answer is not JSON ({e.msg} at position {e.pos})"
                if attempt < self.config.max_retries:
                    with self.client._lock:
                        self.client.usage.validation_retries += 1
                    feedback = fill(load_prompt("invalid_response"), {"ERROR": error})
                    # stateless: the task, the last bad answer and the error, never the whole history
                    messages = base + [{"role": "assistant", "content": content[:4000]},
                                       {"role": "user", "content": feedback}]
        with self.client._lock:
            self.client.usage.failed_steps += 1
        raise PlannerStepError(f"{step}: no valid answer after {self.config.max_retries + 1} tries: {error}")

    def _run(self, step: str, req: BaseModel, fallback: Callable[[], Any], check=None) -> Any:
        try:
            return self.ask(step, req, check)
        except PlannerStepError as e:
            if self._fallback is None:
                raise
            self.events.append(f"{e}; answered by the rule planner instead")
            return fallback()

    def ask_many(self, calls: list[tuple[str, BaseModel]]) -> list[Any]:
        """Independent steps in parallel (bounded by the concurrency limit); answers in order."""
        with ThreadPoolExecutor(max_workers=self.config.concurrency) as pool:
            return list(pool.map(lambda c: self.ask(*c), calls))

    # --- the planner interface -------------------------------------------------------------------

    def room_type(self, req: S.RoomTypeRequest) -> S.RoomTypeResponse:
        return self._run("room_type", req, lambda: self._fallback.room_type(req))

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
                plan = plan.model_copy(update={"notes": [*plan.notes, "the model left out objects the rule "
                                                         f"grammar reads in the text: {', '.join(missing)}"]})
            return plan

        return self._run("decompose", req, lambda: self._fallback.decompose(text), check)

    def propose_room(self, req: S.RoomBoundaryRequest) -> S.RoomProposal:
        def check(resp: S.RoomProposal) -> None:
            proposal_to_room(resp, req.room_type)

        return self._run("room_boundary", req, lambda: self._fallback.propose_room(req), check)

    def room_boundary(self, text: str, plan: S.RequirementPlan, seed: int) -> Room:
        prop = self.propose_room(S.RoomBoundaryRequest(text=text, room_type=plan.room_type, plan=plan, seed=seed))
        return proposal_to_room(prop, plan.room_type)

    def describe_room(self, req: S.DescribeRoomRequest) -> S.RoomDescription:
        return self._run("describe_room", req, lambda: self._fallback.describe_room(req))

    def group_motifs(self, req: S.MotifGroupingRequest) -> S.MotifGrouping:
        return self._run("group_motifs", req, lambda: self._fallback.group_motifs(req))

    def motif_hierarchy(self, req: S.MotifHierarchyRequest) -> S.MotifHierarchy:
        return self._run("motif_hierarchy", req, lambda: self._fallback.motif_hierarchy(req))

    def motif_call(self, req: S.MotifCallRequest) -> S.MotifCall:
        def check(resp: S.MotifCall) -> None:
            # the call must parse and match a motif's typed signature; the error is fed back for a retry
            from ..motifs.calls import parse_call

            if not resp.call:
                raise ValueError("give the motif-library call in the 'call' field")
            parse_call(resp.call, [o.name for o in req.objects])

        return self._run("motif_call", req, lambda: self._fallback.motif_call(req), check)

    def validate_motif(self, req: S.MotifValidationRequest) -> S.MotifValidation:
        return self._run("validate_motif", req, lambda: self._fallback.validate_motif(req))

    def place_motifs(self, req: S.PlacementRequest) -> S.PlacementResponse:
        return self._run("place_motifs", req, lambda: self._fallback.place_motifs(req))

    def extra_objects(self, req: S.ExtraObjectsRequest) -> S.ExtraObjects:
        return self._run("extra_objects", req, lambda: self._fallback.extra_objects(req))

    def small_hosts(self, req: S.SmallHostsRequest) -> S.SmallHosts:
        return self._run("small_hosts", req, lambda: self._fallback.small_hosts(req))

    def distribute_small(self, req: S.SmallDistributionRequest) -> S.SmallDistribution:
        return self._run("distribute_small", req, lambda: self._fallback.distribute_small(req))

    def place_small(self, req: S.SmallPlacementRequest) -> S.SmallPlacementResponse:
        return self._run("place_small", req, lambda: self._fallback.place_small(req))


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
        if any(g > t * PLAUSIBLE_FACTOR or g < t / PLAUSIBLE_FACTOR for g, t in zip(got[1:], typ[1:])):
            out.append(f"{o.name} {list(o.dimensions)} (typical {list(c.dims)})")
    return out

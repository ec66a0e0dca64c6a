"""Typed models of the scene-motif steps the paper gives to a VLM, and their rule-based implementation.

Steps (paper Sec. 3.4 and its motif prompts):

1. *identify primary arrangement* -> :class:`ArrangementChoice`
2. *identify remaining arrangements* -> ``list[ArrangementChoice]``
3. *generate compositional JSON* -> :class:`HierarchyNode` (the motif hierarchy)
4. *validate arrangement* (the hierarchy) -> :class:`HierarchyValidation`
5. *motif call* per node, innermost first -> call text checked by :func:`hsm.motifs.calls.parse_call`
6. *visual validation* of the built motif (top + front views) -> :class:`VisualValidation`

:class:`MotifPlanner` is the interface (a VLM backend implements the same
methods with the same types); :class:`RuleMotifPlanner` is the offline
implementation built on :mod:`hsm.motifs.grammar`.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from pydantic import BaseModel, ConfigDict, Field

from . import registry


class _M(BaseModel):
    model_config = ConfigDict(extra="forbid")


class HierarchyNode(_M):
    """One element of the compositional JSON: a motif with elements, or an object with an amount."""

    type: str
    """A motif name (see :func:`hsm.motifs.registry.names`) or ``"object"``."""
    description: str = ""
    """For an object: its label (e.g. ``"dining chair"``); for a motif: what it arranges."""
    amount: int | None = Field(default=None, ge=1, le=registry.MAX_COUNT)
    """Objects only: how many."""
    elements: list[HierarchyNode] = Field(default_factory=list)
    """Motifs only: the arranged elements, in the motif's argument order (primary first)."""
    params: dict[str, Any] = Field(default_factory=dict)
    """Optional value arguments already known (``rows``, ``cols``, ``mask``, ``side``...)."""

    def objects(self) -> dict[str, int]:
        """Object label -> total count in this subtree."""
        out: dict[str, int] = {}
        if self.type == "object":
            out[self.description] = self.amount or 1
        for e in self.elements:
            for k, v in e.objects().items():
                out[k] = out.get(k, 0) + v
        return out

    def motif_count(self) -> int:
        return (self.type != "object") + sum(e.motif_count() for e in self.elements)


class ArrangementChoice(_M):
    """Answer of *identify primary arrangement* / one item of *identify remaining arrangements*."""

    rationale: str = ""
    motif_type: str
    description: str
    objects: dict[str, int]
    constraint_check: int = Field(ge=1, le=3)
    """Number of unique object types the motif uses."""


class HierarchyValidation(_M):
    """Answer of *validate arrangement*."""

    is_valid: bool
    issues: list[str] = Field(default_factory=list)
    missing_items: list[str] = Field(default_factory=list)
    duplicate_items: list[str] = Field(default_factory=list)
    fixes: list[str] = Field(default_factory=list)


class MotifCallAnswer(_M):
    """Answer of the *motif call* step: the call text (or JSON) for one hierarchy node."""

    call: str
    reasoning: str = ""


class VisualValidation(_M):
    """Answer of the visual validation of a scene motif's top and front views."""

    correct: float = Field(ge=0.0, le=1.0)
    reason: str = ""
    THRESHOLD: float = Field(default=0.4, exclude=True)

    @property
    def passed(self) -> bool:
        return self.correct >= self.THRESHOLD


@runtime_checkable
class MotifPlanner(Protocol):
    """The seat of the VLM in scene-motif generation (same types for the rules and for a model)."""

    name: str

    def object_counts(self, description: str) -> dict[str, int]: ...

    def identify_primary(self, description: str, objects: dict[str, int]) -> ArrangementChoice: ...

    def identify_remaining(self, description: str, primary: ArrangementChoice,
                           remaining: dict[str, int]) -> list[ArrangementChoice]: ...

    def compose(self, description: str, primary: ArrangementChoice,
                secondary: list[ArrangementChoice]) -> HierarchyNode: ...

    def validate_hierarchy(self, description: str, hierarchy: HierarchyNode) -> HierarchyValidation: ...

    def motif_call(self, node: HierarchyNode, child_calls: list[str], feedback: str | None = None) -> MotifCallAnswer: ...

    def validate_views(self, description: str, png: bytes, facts: dict[str, Any]) -> VisualValidation: ...


def parse_model_json(text: str, model: type[BaseModel]):
    """Parse a model's JSON answer (optionally inside a ```json fence) into ``model``; one-line errors.

    Raises :class:`hsm.errors.InputError` whose message can be fed back to the model.
    """
    import json
    import re

    from pydantic import ValidationError

    from ..errors import InputError

    if not isinstance(text, str) or len(text) > 50_000:
        raise InputError("the answer must be a JSON text of at most 50000 characters")
    m = re.search(r"```(?:json)?\s*(.*?)```", text, flags=re.S)
    body = (m.group(1) if m else text).strip()
    try:
        data = json.loads(body)
    except json.JSONDecodeError as e:
        raise InputError(f"the answer is not valid JSON: {e.msg} at character {e.pos}") from None
    try:
        return model.model_validate(data)
    except ValidationError as e:
        err = e.errors()[0]
        where = ".".join(str(x) for x in err["loc"]) or "answer"
        raise InputError(f"invalid {model.__name__}: {where}: {err['msg']}") from None


# --- rule-based implementation -------------------------------------------------------

def validate_hierarchy(hierarchy: HierarchyNode, expected: dict[str, int] | None = None) -> HierarchyValidation:
    """Structural checks: known motif types, unique-type limits, integer amounts, every object exactly once."""
    issues: list[str] = []

    def walk(n: HierarchyNode, path: str) -> None:
        if n.type == "object":
            if n.elements:
                issues.append(f"{path}: an object element must not have elements")
            if not n.description:
                issues.append(f"{path}: an object element needs its label as description")
            return
        if n.type not in registry.names():
            issues.append(f"{path}: unknown motif type {n.type!r}")
            return
        prog = registry.get(n.type)
        items = [p for p in prog.params if p.kind != "value"]
        lo, hi = prog.unique_types
        kinds = len(n.elements)
        if kinds < 1 or kinds > len(items):
            issues.append(f"{path}: {n.type} takes 1 to {len(items)} elements, got {kinds}")
        uniq = len({e.description if e.type == "object" else id(e) for e in n.elements})
        if hi == 1 and uniq > 1:
            issues.append(f"{path}: {n.type} takes {hi} unique object type, got {uniq}")
        for k, e in enumerate(n.elements):
            walk(e, f"{path}.elements[{k}]")

    walk(hierarchy, hierarchy.type)
    missing, dup = [], []
    if expected is not None:
        got = hierarchy.objects()
        for k, v in expected.items():
            if got.get(k, 0) < v:
                missing.append(k)
        for k, v in got.items():
            if v > expected.get(k, 0):
                dup.append(k)
    ok = not issues and not missing and not dup
    fixes = [f"add {m}" for m in missing] + [f"use {d} only as often as requested" for d in dup]
    return HierarchyValidation(is_valid=ok, issues=issues, missing_items=missing, duplicate_items=dup, fixes=fixes)


def node_to_call(node: HierarchyNode, child_calls: list[str] | None = None) -> str:
    """Rule-based *motif call* step: call text for one motif node (children by their call text)."""
    if node.type == "object":
        raise ValueError("an object element is not a motif call")
    prog = registry.get(node.type)
    child_calls = list(child_calls) if child_calls is not None else \
        [node_to_call(e) for e in node.elements if e.type != "object"]
    it = iter(child_calls)
    items = [p for p in prog.params if p.kind != "value"]
    args: dict[str, str] = {}

    def ref(e: HierarchyNode, repeat_inside: bool) -> str:
        if e.type != "object":
            return next(it)
        label = _q(e.description)
        if repeat_inside or (e.amount or 1) == 1:
            return label
        return f"row(obj={label}, count={e.amount})"

    elements = list(node.elements)
    repeated = {"obj", "item", "side"}
    for p, e in zip(items, elements):
        args[p.name] = ref(e, p.name in repeated)
    counted = next((e for p, e in zip(items, elements) if p.name in repeated), None)
    if node.type == "on_each_side" and len(elements) == 2:
        pass  # a mirrored copy of the secondary: the amount (2) is implied
    elif counted is not None and prog.param("count") is not None and "rows" not in node.params:
        n = (counted.amount or 1) if counted.type == "object" else 1
        if node.type == "bed_setup":
            n = min(n, 2)
        args["count"] = str(n)
    for k, v in node.params.items():
        args[k] = _lit(v)
    return f"{node.type}({', '.join(f'{k}={v}' for k, v in args.items())})"


def _q(s: str) -> str:
    import json

    return json.dumps(s)


def _lit(v: Any) -> str:
    import json

    return json.dumps(v) if isinstance(v, (str, list)) else repr(v)


class RuleMotifPlanner:
    """Offline :class:`MotifPlanner`: the grammar of :mod:`hsm.motifs.grammar` plus structural checks."""

    name = "rules"

    def __init__(self) -> None:
        self._cache: dict[str, HierarchyNode] = {}

    def _parse(self, description: str) -> HierarchyNode:
        from .grammar import parse_description

        if description not in self._cache:
            self._cache[description] = parse_description(description)
        return self._cache[description]

    def object_counts(self, description: str) -> dict[str, int]:
        return self._parse(description).objects()

    def identify_primary(self, description: str, objects: dict[str, int]) -> ArrangementChoice:
        h = self._parse(description)
        p = _primary(h)
        return _choice(p, "the innermost core arrangement of the description")

    def identify_remaining(self, description: str, primary: ArrangementChoice,
                           remaining: dict[str, int]) -> list[ArrangementChoice]:
        h = self._parse(description)
        p = _primary(h)
        out = []
        node = h
        while node is not p and node.type != "object":
            rest = {k: v for k, v in node.objects().items()}
            inner = next((e for e in node.elements if _contains(e, p)), None)
            for k, v in (inner.objects() if inner else {}).items():
                rest[k] -= v
            rest = {k: v for k, v in rest.items() if v > 0}
            if rest:
                out.append(ArrangementChoice(rationale="objects placed relative to the primary arrangement",
                                             motif_type=node.type, description=node.description, objects=rest,
                                             constraint_check=max(1, min(3, len(node.elements)))))
            node = inner
            if node is None:
                break
        return out

    def compose(self, description: str, primary: ArrangementChoice,
                secondary: list[ArrangementChoice]) -> HierarchyNode:
        return self._parse(description).model_copy(deep=True)

    def validate_hierarchy(self, description: str, hierarchy: HierarchyNode) -> HierarchyValidation:
        return validate_hierarchy(hierarchy, self.object_counts(description))

    def motif_call(self, node: HierarchyNode, child_calls: list[str], feedback: str | None = None) -> MotifCallAnswer:
        return MotifCallAnswer(call=node_to_call(node, child_calls), reasoning="rule-based argument choice")

    def validate_views(self, description: str, png: bytes, facts: dict[str, Any]) -> VisualValidation:
        problems = []
        if facts.get("object_count") != facts.get("expected_count"):
            problems.append(f"{facts.get('object_count')} objects instead of {facts.get('expected_count')}")
        if facts.get("max_penetration_m", 0.0) > 1e-3:
            problems.append(f"members interpenetrate by {facts['max_penetration_m'] * 1000:.1f} mm")
        if not png.startswith(b"\x89PNG"):
            problems.append("no view image")
        return VisualValidation(correct=0.0 if problems else 1.0,
                                reason="; ".join(problems) or "object count and geometry match the description")


def _contains(n: HierarchyNode, target: HierarchyNode) -> bool:
    return n is target or any(_contains(e, target) for e in n.elements)


def _primary(h: HierarchyNode) -> HierarchyNode:
    """The first (primary-position) motif child chain's innermost motif."""
    node = h
    while True:
        nxt = next((e for e in node.elements if e.type != "object"), None)
        if nxt is None:
            return node
        node = nxt


def _choice(n: HierarchyNode, why: str) -> ArrangementChoice:
    objs = n.objects()
    return ArrangementChoice(rationale=why, motif_type=n.type, description=n.description, objects=objs,
                             constraint_check=max(1, min(3, len(objs))))


HierarchyNode.model_rebuild()

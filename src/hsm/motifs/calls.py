"""Safe parsing and validation of motif calls written by a model.

Two forms are accepted, both parsed without executing anything:

* JSON: ``{"motif": "stack", "args": {"obj": "book", "count": 4}}``; an object
  argument may itself be such an object (a nested call).
* Call text as in the paper's prompts: ``stack(obj="book", count=4)``, parsed
  with :mod:`ast` (never ``eval``/``exec``). Only one call expression whose
  arguments are literals (str, int, float, bool, None, lists of those, unary
  minus) or nested motif calls is allowed; everything else (names,
  attributes, imports, lambdas, comprehensions, operators, f-strings, ``**``)
  is rejected.

Errors are :class:`MotifCallError`, with a one-line message precise enough to
be fed back to the model for a retry.
"""

from __future__ import annotations

import ast
import json
import re
from collections.abc import Collection
from dataclasses import dataclass, field
from typing import Any

from .. import categories as cats
from ..errors import InputError
from . import registry

MAX_CALL_CHARS = 4000
MAX_DEPTH = 6
MAX_NODES = 600
MAX_LABEL = 64
_LABEL_RE = re.compile(r"^[a-z0-9][a-z0-9 _\-']*$")


class MotifCallError(InputError):
    """A motif call was rejected; the message says exactly why (for a model retry)."""


@dataclass(frozen=True)
class ObjectRef:
    """An object argument given by label (normalised: lower case, single spaces)."""

    label: str


@dataclass
class MotifCall:
    """A validated motif call; ``args`` values are literals, :class:`ObjectRef` or nested :class:`MotifCall`."""

    motif: str
    args: dict[str, Any] = field(default_factory=dict)

    def to_text(self) -> str:
        """Canonical call text, e.g. ``stack(obj="book", count=4)``."""
        return f"{self.motif}({', '.join(f'{k}={_text(v)}' for k, v in self.args.items())})"

    def to_json(self) -> dict[str, Any]:
        return {"motif": self.motif, "args": {k: _json(v) for k, v in self.args.items()}}

    def labels(self) -> list[str]:
        """Every object label used, depth first."""
        out = []
        for v in self.args.values():
            if isinstance(v, ObjectRef):
                out.append(v.label)
            elif isinstance(v, MotifCall):
                out.extend(v.labels())
        return out


def _text(v: Any) -> str:
    if isinstance(v, ObjectRef):
        return json.dumps(v.label)
    if isinstance(v, MotifCall):
        return v.to_text()
    if isinstance(v, (str, list)):
        return json.dumps(v)
    return repr(v)


def _json(v: Any) -> Any:
    if isinstance(v, ObjectRef):
        return v.label
    if isinstance(v, MotifCall):
        return v.to_json()
    return v


def parse_call(source: str | dict, objects: Collection[str] | None = None) -> MotifCall:
    """Parse and validate a model's motif call (JSON text/dict or call text).

    ``objects`` are the labels the call may use (``None``: any plausible
    label). Raises :class:`MotifCallError` with a model-readable message.
    """
    allowed = None if objects is None else {cats.normalize(o) for o in objects}
    if isinstance(source, dict):
        return _from_json(source, allowed, 0)
    if not isinstance(source, str):
        raise MotifCallError(f"a motif call must be text or a JSON object, got {type(source).__name__}")
    text = source.strip()
    if not text:
        raise MotifCallError("the motif call is empty")
    if len(text) > MAX_CALL_CHARS:
        raise MotifCallError(f"the motif call is too long ({len(text)} characters, at most {MAX_CALL_CHARS})")
    text = _strip_fence(text)
    if text.startswith("{"):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            raise MotifCallError(f"invalid JSON in the motif call: {e.msg} at character {e.pos}") from None
        return _from_json(data, allowed, 0)
    return _from_text(text, allowed)


def _strip_fence(text: str) -> str:
    m = re.fullmatch(r"```[a-zA-Z]*\s*(.*?)\s*```", text, flags=re.S)
    text = m.group(1) if m else text
    m = re.fullmatch(r"(?:objs|result|arrangement)\s*=\s*(.*)", text, flags=re.S)
    return (m.group(1) if m else text).strip()


# --- JSON form ------------------------------------------------------------------

def _from_json(data: Any, allowed: set[str] | None, depth: int) -> MotifCall:
    if depth > MAX_DEPTH:
        raise MotifCallError(f"motif calls are nested too deeply (at most {MAX_DEPTH} levels)")
    if not isinstance(data, dict):
        raise MotifCallError(f"a motif call must be a JSON object {{\"motif\": ..., \"args\": {{...}}}}, got {type(data).__name__}")
    extra = set(data) - {"motif", "args"}
    if extra:
        raise MotifCallError(f"unexpected key(s) {sorted(extra)} in a motif call; only \"motif\" and \"args\" are allowed")
    name = data.get("motif")
    args = data.get("args", {})
    if not isinstance(name, str):
        raise MotifCallError("a motif call needs a \"motif\" name string")
    if not isinstance(args, dict):
        raise MotifCallError(f"{name}(): \"args\" must be a JSON object of argument names to values")
    prog = _program(name)
    raw = {}
    for k, v in args.items():
        p = prog.param(k)
        if p is not None and p.kind != "value" and isinstance(v, dict):
            raw[k] = _from_json(v, allowed, depth + 1)
        else:
            raw[k] = v
    return _validate(prog, [], raw, allowed)


# --- call-text form -----------------------------------------------------------------

def _from_text(text: str, allowed: set[str] | None) -> MotifCall:
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as e:
        if re.match(r"\s*(import|from)\s", text):
            raise MotifCallError("imports are not allowed; write a single motif call such as stack(obj=\"book\", count=4)") from None
        raise MotifCallError(f"not a valid call expression: {e.msg} (line {e.lineno}, column {e.offset})") from None
    if sum(1 for _ in ast.walk(tree)) > MAX_NODES:
        raise MotifCallError(f"the motif call is too complex (more than {MAX_NODES} syntax nodes)")
    if not isinstance(tree.body, ast.Call):
        raise MotifCallError(f"expected a single motif call such as stack(obj=\"book\", count=4), got {_what(tree.body)}")
    return _call(tree.body, allowed, 0)


def _call(node: ast.Call, allowed: set[str] | None, depth: int) -> MotifCall:
    if depth > MAX_DEPTH:
        raise MotifCallError(f"motif calls are nested too deeply (at most {MAX_DEPTH} levels)")
    if not isinstance(node.func, ast.Name):
        raise MotifCallError(f"only plain motif names may be called (e.g. stack(...)), got {_what(node.func)}")
    prog = _program(node.func.id)
    pos = []
    for a in node.args:
        if isinstance(a, ast.Starred):
            raise MotifCallError(f"{prog.name}(): *args unpacking is not allowed")
        pos.append(_value(a, prog.name, None, allowed, depth))
    kw = {}
    for k in node.keywords:
        if k.arg is None:
            raise MotifCallError(f"{prog.name}(): **kwargs unpacking is not allowed")
        if k.arg in kw:
            raise MotifCallError(f"{prog.name}(): argument {k.arg!r} is given twice")
        kw[k.arg] = _value(k.value, prog.name, k.arg, allowed, depth)
    return _validate(prog, pos, kw, allowed)


def _value(node: ast.AST, motif: str, arg: str | None, allowed: set[str] | None, depth: int) -> Any:
    where = f"{motif}(): argument {arg!r}" if arg else f"{motif}(): a positional argument"
    if isinstance(node, ast.Constant):
        if isinstance(node.value, (str, int, float, bool)) or node.value is None:
            return node.value
        raise MotifCallError(f"{where} has an unsupported literal {type(node.value).__name__}")
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)) and \
            isinstance(node.operand, ast.Constant) and type(node.operand.value) in (int, float):
        return -node.operand.value if isinstance(node.op, ast.USub) else node.operand.value
    if isinstance(node, (ast.List, ast.Tuple)):
        if len(node.elts) > 100:
            raise MotifCallError(f"{where} is a list that is too long (at most 100 items)")
        vals = [_value(e, motif, arg, allowed, depth) for e in node.elts]
        if any(isinstance(v, (MotifCall, list)) for v in vals):
            raise MotifCallError(f"{where}: lists may only hold plain literals")
        return vals
    if isinstance(node, ast.Call):
        return _call(node, allowed, depth + 1)
    if isinstance(node, ast.Name):
        raise MotifCallError(f"{where} is a bare name {node.id!r}; quote object labels (\"{node.id}\") "
                             f"and write literals for numbers")
    raise MotifCallError(f"{where} must be a literal or a nested motif call, got {_what(node)}")


def _what(node: ast.AST) -> str:
    names = {ast.Attribute: "an attribute access", ast.Lambda: "a lambda", ast.ListComp: "a comprehension",
             ast.SetComp: "a comprehension", ast.DictComp: "a comprehension", ast.GeneratorExp: "a comprehension",
             ast.BinOp: "an arithmetic expression", ast.Subscript: "a subscript", ast.JoinedStr: "an f-string",
             ast.Dict: "a dict literal", ast.Set: "a set literal", ast.Name: "a bare name",
             ast.BoolOp: "a boolean expression", ast.Compare: "a comparison", ast.IfExp: "a conditional expression",
             ast.NamedExpr: "an assignment expression", ast.Await: "an await", ast.Call: "a call",
             ast.Constant: "a literal", ast.Starred: "an unpacking", ast.UnaryOp: "a unary expression"}
    return names.get(type(node), f"a {type(node).__name__} expression")


# --- validation against the signature --------------------------------------------------

def _program(name: str) -> registry.MotifProgram:
    if not isinstance(name, str) or name not in registry.names():
        raise MotifCallError(f"unknown motif {name!r}; available motifs: {', '.join(registry.names())}")
    return registry.get(name)


def _validate(prog: registry.MotifProgram, pos: list, kw: dict, allowed: set[str] | None) -> MotifCall:
    if len(pos) > len(prog.params):
        raise MotifCallError(f"{prog.name}() takes at most {len(prog.params)} arguments, got {len(pos)}: "
                             f"{prog.signature_text()}")
    args: dict[str, Any] = {}
    for p, v in zip(prog.params, pos):
        args[p.name] = v
    for k, v in kw.items():
        if prog.param(k) is None:
            raise MotifCallError(f"{prog.name}() has no argument {k!r}; its signature is {prog.signature_text()}")
        if k in args:
            raise MotifCallError(f"{prog.name}(): argument {k!r} is given both by position and by name")
        args[k] = v
    out: dict[str, Any] = {}
    for p in prog.params:
        if p.name not in args:
            if p.required:
                raise MotifCallError(f"{prog.name}() is missing the required argument {p.name!r}; "
                                     f"its signature is {prog.signature_text()}")
            continue
        v = args[p.name]
        if p.kind == "value":
            try:
                out[p.name] = prog.validate_value(p.name, v)
            except ValueError as e:
                raise MotifCallError(str(e)) from None
        elif v is None and p.kind == "optional_item":
            out[p.name] = None
        elif isinstance(v, MotifCall):
            out[p.name] = v
        elif isinstance(v, str):
            out[p.name] = ObjectRef(_check_label(prog.name, p.name, v, allowed))
        else:
            raise MotifCallError(f"{prog.name}(): argument {p.name!r} must be an object label string or a nested "
                                 f"motif call, got {v!r}")
    return MotifCall(prog.name, out)


def _check_label(motif: str, arg: str, label: str, allowed: set[str] | None) -> str:
    norm = cats.normalize(label)
    if not norm or len(norm) > MAX_LABEL or not _LABEL_RE.match(norm):
        raise MotifCallError(f"{motif}(): argument {arg!r} is not a plausible object label: {label[:80]!r} "
                             f"(letters, digits, spaces, at most {MAX_LABEL} characters)")
    if allowed is not None and norm not in allowed:
        raise MotifCallError(f"{motif}(): argument {arg!r} names an unknown object {label!r}; "
                             f"available objects: {', '.join(sorted(allowed))}")
    return norm

"""Fidelity annotations in the format of ``shared/prompts/dev_scenes.jsonl`` (one JSON object a line).

Each line: ``id``, ``text``, and four spec lists mirroring SceneEval-500's columns:

* ``counts``: ``[q, n, category]``
* ``attributes``: ``[q, n, category, attr, ...]``
* ``object_relations``: ``[q, n, relation, subject, ref, ...]``
* ``arch_relations``: ``[q, n, relation, subject, (arch_ref)]``

``q`` is one of ``eq lt gt le ge``; ``n`` a non-negative integer (string or int).
A scene folder is matched to its annotation by folder name (= ``id``), else by
its exact text (whitespace-normalised).
"""

from __future__ import annotations

import json
import operator
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from ..errors import InputError

QUANTIFIERS = {"eq": operator.eq, "lt": operator.lt, "gt": operator.gt, "le": operator.le, "ge": operator.ge}


class Spec(BaseModel):
    """One requirement: ``q n`` then its fields (category, or relation + names)."""

    model_config = ConfigDict(frozen=True)

    q: str
    n: int
    fields: tuple[str, ...]

    def holds(self, count: int) -> bool:
        return bool(QUANTIFIERS[self.q](count, self.n))

    def label(self) -> str:
        return f"{self.q} {self.n} {' '.join(self.fields)}"


def _spec(raw: object, min_fields: int, where: str) -> Spec:
    if not isinstance(raw, (list, tuple)) or len(raw) < 2 + min_fields:
        raise InputError(f"{where}: a spec must be [q, n, ...] with at least {min_fields} more fields, got {raw!r}")
    q, n, *rest = raw
    if q not in QUANTIFIERS:
        raise InputError(f"{where}: quantifier must be one of {sorted(QUANTIFIERS)}, got {q!r}")
    try:
        n_int = int(n)
    except (TypeError, ValueError):
        raise InputError(f"{where}: count must be an integer, got {n!r}") from None
    if n_int < 0:
        raise InputError(f"{where}: count must be >= 0, got {n_int}")
    return Spec(q=q, n=n_int, fields=tuple(str(x).strip() for x in rest))


class Annotation(BaseModel):
    model_config = ConfigDict(extra="allow")

    id: str
    text: str = ""
    counts: list[Spec] = Field(default_factory=list)
    attributes: list[Spec] = Field(default_factory=list)
    object_relations: list[Spec] = Field(default_factory=list)
    arch_relations: list[Spec] = Field(default_factory=list)

    @field_validator("id", mode="before")
    @classmethod
    def _str_id(cls, v):
        return str(v)


_MIN_FIELDS = {"counts": 1, "attributes": 2, "object_relations": 3, "arch_relations": 2}


def annotation_from_dict(data: object, where: str = "annotation") -> Annotation:
    if not isinstance(data, dict) or "id" not in data:
        raise InputError(f"{where}: must be a JSON object with an 'id'")
    d = dict(data)
    for key, k in _MIN_FIELDS.items():
        items = d.get(key, [])
        if not isinstance(items, list):
            raise InputError(f"{where}: '{key}' must be a list")
        d[key] = [_spec(s, k, f"{where} {key}[{i}]") for i, s in enumerate(items)]
    try:
        return Annotation.model_validate(d)
    except ValidationError as e:
        raise InputError(f"{where}: {e.errors()[0]['msg']}") from None


def load_annotations(path: str | Path) -> list[Annotation]:
    """Read a JSONL annotation file; one-line :class:`InputError` on any problem."""
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise InputError(f"annotation file not found: {p}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"cannot read annotation file {p}: {e.__class__.__name__}") from None
    out = []
    for i, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            data = json.loads(line)
        except json.JSONDecodeError as e:
            raise InputError(f"{p}:{i}: not valid JSON: {e.msg}") from None
        out.append(annotation_from_dict(data, f"{p.name}:{i}"))
    return out


def _norm_text(t: str) -> str:
    return " ".join(t.split()).lower()


def find_annotation(annotations: list[Annotation], scene_dir: Path, text: str) -> Annotation | None:
    by_id = {a.id: a for a in annotations}
    if scene_dir.name in by_id:
        return by_id[scene_dir.name]
    t = _norm_text(text)
    for a in annotations:
        if a.text and _norm_text(a.text) == t:
            return a
    return None

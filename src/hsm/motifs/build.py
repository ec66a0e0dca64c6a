"""Turn a validated :class:`~hsm.motifs.calls.MotifCall` into an :class:`Arrangement`.

Object labels become :class:`Leaf` objects with meshes from
:class:`hsm.assets.AssetLibrary`; nested calls are built first (innermost
first) and optimised as rigid units before their parent motif uses them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from .. import categories as cats
from ..assets import AssetLibrary
from ..scene import Substitution
from . import registry
from .arrangement import Arrangement, Leaf, Vec3
from .calls import MotifCall, MotifCallError, ObjectRef

DEFAULT_DIMS: Vec3 = (0.25, 0.25, 0.25)
"""Extent used for a label no category knows (metres); reported as a substitution."""
MAX_DIM = 10.0


@dataclass
class ObjectSpec:
    """An object a motif may use: label and optional extent ``(w, h, d)`` metres."""

    label: str
    dims: Vec3 | None = None
    description: str = ""
    attributes: tuple[str, ...] = ()
    """Style words ("round", "oak", "5 shelves") passed on to asset retrieval."""


@dataclass
class BuildReport:
    substitutions: list[Substitution] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    moved: list[str] = field(default_factory=list)


class Builder:
    """Builds motif calls into arrangements, resolving labels through the asset library (deterministic)."""

    def __init__(self, objects: Mapping[str, ObjectSpec] | None = None, assets: AssetLibrary | None = None,
                 seed: int = 0, optimize: bool = True) -> None:
        self.objects = {cats.normalize(k): v for k, v in (objects or {}).items()}
        self.assets = assets or AssetLibrary()
        self.seed = seed
        self.optimize = optimize
        self.report = BuildReport()
        self._leaves: dict[tuple[str, Vec3 | None], Leaf] = {}

    def build(self, call: MotifCall) -> Arrangement:
        n = estimate_objects(call)
        if n > registry.MAX_OBJECTS:
            raise MotifCallError(f"{call.motif}(): this call would create {n} objects, more than the limit of "
                                 f"{registry.MAX_OBJECTS}; use smaller counts")
        return self._build(call)

    def _build(self, call: MotifCall) -> Arrangement:
        prog = registry.get(call.motif)
        kwargs = {}
        for p in prog.params:
            if p.name not in call.args:
                continue
            v = call.args[p.name]
            if isinstance(v, ObjectRef):
                kwargs[p.name] = self.leaf(v.label)
            elif isinstance(v, MotifCall):
                kwargs[p.name] = self._build(v)
            else:
                kwargs[p.name] = v
        try:
            arr = prog.func(**kwargs)
        except ValueError as e:
            raise MotifCallError(str(e)) from None
        arr.args = call.to_json()["args"]
        if not arr.description:
            arr.description = call.to_text()
        if self.optimize:
            from .optimize import optimize_arrangement

            moved = optimize_arrangement(arr)
            self.report.moved.extend(f"{call.motif}: {m}" for m in moved)
        arr.recentre()
        return arr

    def leaf(self, label: str, dims: Vec3 | None = None) -> Leaf:
        """A fresh :class:`Leaf` for ``label`` (meshes are shared between copies)."""
        key = (label, dims)
        if key not in self._leaves:
            self._leaves[key] = self._resolve(label, dims)
        return self._leaves[key].copy()

    def _resolve(self, label: str, dims: Vec3 | None) -> Leaf:
        spec = self.objects.get(cats.normalize(label))
        cat, _ = cats.lookup(label)
        want = dims or (spec.dims if spec and spec.dims else None) or (cat.dims if cat else DEFAULT_DIMS)
        if not all(0 < float(v) <= MAX_DIM for v in want):
            raise MotifCallError(f"object {label!r} has an implausible size {tuple(want)} (each extent must be in "
                                 f"(0, {MAX_DIM}] metres)")
        res = self.assets.resolve(label, tuple(float(v) for v in want), seed=self.seed,
                                  attributes=list(spec.attributes) if spec else None)
        if res.substitution and res.substitution not in self.report.substitutions:
            self.report.substitutions.append(res.substitution)
        level = cat.kind if cat else "small"
        return Leaf(label=label, category=res.category, dims=res.dimensions, mesh=res.mesh, ref=res.ref,
                    level=level, description=(spec.description if spec and spec.description else label),
                    resolver=lambda d, _l=label: self.leaf(_l, d))


_REPEATED = {"obj": ("count", "rows*cols"), "item": ("count",), "side": ("count",)}


def estimate_objects(call: MotifCall) -> int:
    """Number of objects a call tree creates (exact for the registered motifs), before building anything."""
    a = call.args

    def est(v) -> int:
        if v is None:
            return 0
        return estimate_objects(v) if isinstance(v, MotifCall) else 1

    prog = registry.get(call.motif)
    total = 0
    for p in prog.params:
        if p.kind == "value" or p.name not in a:
            if p.name == "tertiary" and call.motif == "on_each_side" and a.get("tertiary") is None:
                total += est(a.get("secondary"))
            continue
        n = est(a[p.name])
        if p.name in _REPEATED:
            if "count" in a or prog.param("count") is not None and "rows" not in (x.name for x in prog.params):
                mult = a.get("count", prog.param("count").default)
            else:
                rows = a.get("rows", prog.param("rows").default)
                cols = a.get("cols", prog.param("cols").default)
                mask = a.get("mask")
                mult = sum(r.count("#") for r in mask) if mask else rows * cols
            n *= mult
        total += n
    return total


def build_call(call: MotifCall | str | dict, objects: Mapping[str, ObjectSpec] | None = None,
               assets: AssetLibrary | None = None, seed: int = 0, optimize: bool = True
               ) -> tuple[Arrangement, BuildReport]:
    """Parse (if needed), validate and build a motif call. Returns the arrangement and what was substituted/moved."""
    from .calls import parse_call

    if not isinstance(call, MotifCall):
        call = parse_call(call, None if objects is None else list(objects))
    b = Builder(objects, assets, seed, optimize)
    arr = b.build(call)
    arr.assign_ids()
    return arr, b.report

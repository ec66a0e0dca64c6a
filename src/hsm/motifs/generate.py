"""One scene motif from a description: decompose (planner), call motif programs, optimise, validate.

``generate_motif(description)`` runs the paper's steps through a
:class:`~hsm.motifs.hierarchy.MotifPlanner` (rules by default, a VLM with the
same types otherwise); every rejected model answer is fed back for a retry.
``write_motif_outputs`` writes ``motif.json``, ``motif.glb`` and ``views.png``
atomically.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import trimesh
from pydantic import BaseModel, ConfigDict, Field

from ..assets import AssetLibrary
from ..errors import InputError
from ..io import atomic_write_bytes, atomic_write_text
from ..scene import MotifNode, Report, SceneObject
from .arrangement import Arrangement
from .build import Builder
from .calls import MotifCall, MotifCallError, parse_call
from .hierarchy import HierarchyNode, HierarchyValidation, MotifPlanner, RuleMotifPlanner, VisualValidation
from .optimize import penetration
from .views import views_png

SCHEMA_VERSION = "1.0"
MAX_ATTEMPTS = 3


class SceneMotifRecord(BaseModel):
    """Contents of ``motif.json``: the hierarchy, the motif call, the motif tree and its placed objects."""

    model_config = ConfigDict(extra="forbid")
    schema_version: str = SCHEMA_VERSION
    description: str
    seed: int = 0
    planner: str = "rules"
    hierarchy: HierarchyNode
    call: str
    """Canonical call text of the root motif (nested calls inline)."""
    call_json: dict[str, Any]
    motif: MotifNode
    tree: dict[str, Any]
    """The arrangement tree with every member's local pose (see :meth:`Arrangement.to_tree`)."""
    objects: list[SceneObject]
    """Leaves in the motif frame (pivot = footprint centre at the origin, floor y = 0)."""
    bbox_min: tuple[float, float, float]
    bbox_max: tuple[float, float, float]
    footprint: list[tuple[float, float]]
    """Convex XZ footprint, metres, motif frame."""
    hierarchy_validation: HierarchyValidation
    visual_validation: VisualValidation
    max_penetration_m: float
    report: Report = Field(default_factory=Report)


@dataclass
class MotifResult:
    record: SceneMotifRecord
    arrangement: Arrangement
    png: bytes


def generate_motif(description: str, planner: MotifPlanner | None = None, seed: int = 0,
                   assets: AssetLibrary | None = None) -> MotifResult:
    """Build one scene motif for ``description`` (deterministic for the same inputs and seed)."""
    planner = planner or RuleMotifPlanner()
    assets = assets or AssetLibrary()
    report = Report()
    hierarchy, hval = _decompose(planner, description)
    objects = hierarchy.objects()
    call = _calls(planner, hierarchy, list(objects))
    builder = Builder(assets=assets, seed=seed)
    arr = builder.build(call)
    arr.assign_ids()
    report.substitutions = list(builder.report.substitutions)
    report.moved = list(builder.report.moved)
    expected = sum(objects.values())
    got = arr.count()
    if got != expected:
        report.add_unplaced(name=description, requested=expected, placed=got, stage="motif",
                            reason="the motif call created a different number of objects than the hierarchy asks for")
    pen = max_penetration(arr)
    png = views_png(arr)
    vis = planner.validate_views(description, png, {"object_count": got, "expected_count": expected,
                                                   "max_penetration_m": pen})
    if not vis.passed:
        report.warn(f"visual validation failed: {vis.reason}")
    lo, hi = arr.bounds()
    fp = [tuple(float(v) for v in p) for p in np.asarray(arr.footprint().exterior.coords)[:-1]]
    rec = SceneMotifRecord(description=description, seed=seed, planner=planner.name, hierarchy=hierarchy,
                           call=call.to_text(), call_json=call.to_json(), motif=arr.to_motif_node(), tree=arr.to_tree(),
                           objects=arr.to_scene_objects(), bbox_min=tuple(float(v) for v in lo),
                           bbox_max=tuple(float(v) for v in hi), footprint=fp, hierarchy_validation=hval,
                           visual_validation=vis, max_penetration_m=pen, report=report)
    return MotifResult(rec, arr, png)


def _decompose(planner: MotifPlanner, description: str) -> tuple[HierarchyNode, HierarchyValidation]:
    issues: list[str] = []
    for _ in range(MAX_ATTEMPTS):
        objects = planner.object_counts(description)
        primary = planner.identify_primary(description, objects)
        rest = {k: v - primary.objects.get(k, 0) for k, v in objects.items() if v - primary.objects.get(k, 0) > 0}
        secondary = planner.identify_remaining(description, primary, rest)
        h = planner.compose(description, primary, secondary)
        val = planner.validate_hierarchy(description, h)
        if val.is_valid:
            return h, val
        issues = val.issues + val.fixes
    raise InputError(f"could not decompose {description!r} into motifs: {'; '.join(issues) or 'invalid hierarchy'}")


def _calls(planner: MotifPlanner, node: HierarchyNode, labels: list[str]) -> MotifCall:
    """Motif calls bottom-up (innermost first); each answer is parsed safely, errors are fed back."""
    child_calls = [_calls(planner, e, labels).to_text() for e in node.elements if e.type != "object"]
    feedback = None
    for _ in range(MAX_ATTEMPTS):
        answer = planner.motif_call(node, child_calls, feedback)
        try:
            return parse_call(answer.call, labels)
        except MotifCallError as e:
            feedback = str(e)
    raise InputError(f"no valid motif call for {node.type} ({node.description!r}): {feedback}")


def max_penetration(arr: Arrangement) -> float:
    """Deepest interpenetration (metres, python-fcl contact depth) between any two leaves of the motif."""
    meshes = []
    for leaf, mat in arr.world_leaves():
        m = leaf.mesh.copy()
        m.apply_transform(mat)
        meshes.append(m)
    worst = 0.0
    for i in range(len(meshes)):
        for j in range(i + 1, len(meshes)):
            if _aabb_overlap(meshes[i].bounds, meshes[j].bounds):
                worst = max(worst, penetration(meshes[i], meshes[j]))
    return worst


def _aabb_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(np.all(a[0] <= b[1]) and np.all(b[0] <= a[1]))


def motif_glb(arr: Arrangement) -> bytes:
    """GLB with one node per object (named by object id), motif frame (glTF is Y-up, front +Z: no conversion)."""
    ts = trimesh.Scene()
    for leaf, mat in arr.world_leaves():
        ts.add_geometry(leaf.mesh.copy(), node_name=leaf.object_id, geom_name=f"{leaf.object_id}_mesh",
                        transform=mat, metadata={"category": leaf.category, "label": leaf.label})
    return ts.export(file_type="glb")


def write_motif_outputs(result: MotifResult, out: Path) -> dict[str, Path]:
    """Write ``motif.json``, ``motif.glb`` and ``views.png`` into ``out`` (atomically, file by file)."""
    out = Path(out)
    text = json.dumps(result.record.model_dump(mode="json"), indent=1, allow_nan=False) + "\n"
    return {"json": atomic_write_text(out / "motif.json", text),
            "glb": atomic_write_bytes(out / "motif.glb", motif_glb(result.arrangement)),
            "png": atomic_write_bytes(out / "views.png", result.png)}

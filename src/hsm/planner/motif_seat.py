"""Any :class:`~hsm.planner.base.Planner` in the seat of motif generation (:class:`hsm.motifs.hierarchy.MotifPlanner`).

``hsm motif`` and :func:`hsm.motifs.generate.generate_motif` ask a
``MotifPlanner`` for the paper's steps: objects, primary and remaining
arrangements, their composition, validation, the motif calls and the visual
check. :class:`PlannerMotifSeat` answers them through the planner's own typed
steps (``motif_hierarchy``, ``motif_call``, ``validate_motif``), so a VLM backend
drives motif generation through the same interface as scene generation. Calls
are still parsed and validated by :func:`hsm.motifs.calls.parse_call`; nothing
is executed.
"""

from __future__ import annotations

from typing import Any

from ..errors import InputError
from ..motifs.hierarchy import (ArrangementChoice, HierarchyNode, HierarchyValidation, MotifCallAnswer,
                                RuleMotifPlanner, VisualValidation, node_to_call, validate_hierarchy)
from .schema import (MOTIF_TYPES, MotifCallRequest, MotifHierarchy, MotifHierarchyRequest, MotifNodeSpec, MotifObject,
                     MotifValidationRequest, ViewImage)


def spec_to_node(spec: MotifNodeSpec) -> HierarchyNode:
    """The planner's hierarchy node as the motif library's (``single`` nodes become their object)."""
    objects = [HierarchyNode(type="object", description=o.name, amount=o.amount) for o in spec.objects]
    children = [spec_to_node(c) for c in spec.children]
    if spec.motif_type == "single" and len(objects) == 1 and not children:
        return objects[0]
    return HierarchyNode(type=spec.motif_type, description=spec.description, elements=objects + children)


def _choice(spec: MotifNodeSpec, why: str) -> ArrangementChoice:
    objs = spec.object_counts()
    return ArrangementChoice(rationale=why, motif_type=spec.motif_type, description=spec.description or spec.motif_type,
                             objects=objs, constraint_check=max(1, min(3, len(objs))))


class PlannerMotifSeat:
    """A :class:`~hsm.motifs.hierarchy.MotifPlanner` backed by a scene planner (e.g. the VLM backend)."""

    def __init__(self, planner: Any) -> None:
        self.planner = planner
        self.name = getattr(planner, "name", "planner")
        self._grammar = RuleMotifPlanner()
        self._hierarchies: dict[str, MotifHierarchy] = {}

    def object_counts(self, description: str) -> dict[str, int]:
        """The objects the description names (the motif grammar, else the planner's decomposition)."""
        try:
            return self._grammar.object_counts(description)
        except InputError:
            plan = self.planner.decompose(description)
            return {o.name: o.amount for o in plan.objects}

    def _hierarchy(self, description: str) -> MotifHierarchy:
        if description not in self._hierarchies:
            objects = [MotifObject(name=k, amount=v) for k, v in self.object_counts(description).items()]
            self._hierarchies[description] = self.planner.motif_hierarchy(
                MotifHierarchyRequest(description=description, objects=objects))
        return self._hierarchies[description]

    def identify_primary(self, description: str, objects: dict[str, int]) -> ArrangementChoice:
        return _choice(self._hierarchy(description).primary, "primary arrangement")

    def identify_remaining(self, description: str, primary: ArrangementChoice,
                           remaining: dict[str, int]) -> list[ArrangementChoice]:
        return [_choice(s, "remaining arrangement") for s in self._hierarchy(description).remaining]

    def compose(self, description: str, primary: ArrangementChoice,
                secondary: list[ArrangementChoice]) -> HierarchyNode:
        node = spec_to_node(self._hierarchy(description).composition)
        node.description = description
        return node

    def validate_hierarchy(self, description: str, hierarchy: HierarchyNode) -> HierarchyValidation:
        h = self._hierarchy(description)
        out = validate_hierarchy(hierarchy, self.object_counts(description))
        if not h.valid:
            out = out.model_copy(update={"is_valid": False, "issues": [*out.issues, h.reason or "judged invalid"]})
            self._hierarchies.pop(description, None)  # ask again on the retry
        return out

    def motif_call(self, node: HierarchyNode, child_calls: list[str], feedback: str | None = None) -> MotifCallAnswer:
        objects = [MotifObject(name=e.description, amount=e.amount or 1) for e in node.elements if e.type == "object"]
        desc = node.description or node.type
        if child_calls:
            desc += "; use these nested arrangements as arguments, in this order: " + "; ".join(child_calls)
        if feedback:
            desc += f"; the previous call was rejected: {feedback}"
        if not objects:
            objects = [MotifObject(name=k, amount=v) for k, v in node.objects().items()]
        mtype = node.type if node.type in MOTIF_TYPES else "single"
        ans = self.planner.motif_call(MotifCallRequest(motif_type=mtype, description=desc, objects=objects))
        return MotifCallAnswer(call=ans.call or node_to_call(node, child_calls), reasoning=f"{self.name} motif_call")

    def validate_views(self, description: str, png: bytes, facts: dict[str, Any]) -> VisualValidation:
        counts = {"objects": int(facts.get("object_count", 0)), "expected": int(facts.get("expected_count", 0))}
        v = self.planner.validate_motif(MotifValidationRequest(description=description,
                                                               views=[ViewImage(name="top_and_front", png=png)],
                                                               object_counts=counts))
        return VisualValidation(correct=1.0 if v.valid else 0.0, reason=v.reason)

"""The planner interface: the seat the paper gives to a VLM.

Implementations: :class:`hsm.planner.rules.RulePlanner` (offline default).
A VLM backend implements the same methods; the pipeline only ever sees this
interface.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from ..room import Room
from .schema import RequirementPlan


@runtime_checkable
class Planner(Protocol):
    name: str

    def decompose(self, text: str) -> RequirementPlan:
        """Room type and required objects (floor, wall, ceiling, small) with relations."""
        ...

    def room_boundary(self, text: str, plan: RequirementPlan, seed: int) -> Room:
        """A room boundary with door and windows that fits the planned furniture."""
        ...


def get_planner(name: str = "rules") -> Planner:
    """Planner by backend name (``rules``)."""
    if name == "rules":
        from .rules import RulePlanner

        return RulePlanner()
    from ..errors import InputError

    raise InputError(f"unknown planner backend {name!r} (available: rules)")

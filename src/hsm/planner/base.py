"""The planner interface: the seat the paper gives to a VLM.

Implementations: :class:`hsm.planner.rules.RulePlanner` (offline default) and
:class:`hsm.planner.vlm.VLMPlanner` (any OpenAI-compatible chat endpoint). The
pipeline only ever sees this interface; every method takes and returns the
typed models of :mod:`hsm.planner.schema`.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from ..errors import HSMError
from ..room import Room
from .schema import (
    DescribeRoomRequest, ExtraObjects, ExtraObjectsRequest, MotifCall, MotifCallRequest, MotifGrouping,
    MotifGroupingRequest, MotifHierarchy, MotifHierarchyRequest, MotifValidation, MotifValidationRequest,
    PlacementRequest, PlacementResponse, RequirementPlan, RoomBoundaryRequest, RoomDescription, RoomProposal,
    RoomTypeRequest, RoomTypeResponse, SmallDistribution, SmallDistributionRequest, SmallHosts, SmallHostsRequest,
    SmallPlacementRequest, SmallPlacementResponse,
)

BACKENDS = ("rules", "vlm")
ALIASES = {"openai": "vlm"}
"""``openai`` names the same OpenAI-compatible backend as ``vlm``."""


class PlannerStepError(HSMError):
    """A planner step could not produce a valid answer (one-line message naming the step)."""


@runtime_checkable
class Planner(Protocol):
    name: str

    # scene level
    def room_type(self, req: RoomTypeRequest) -> RoomTypeResponse:
        """A canonical room type for the description."""
        ...

    def decompose(self, text: str) -> RequirementPlan:
        """Room type and required objects (floor, wall, ceiling, small) with relations."""
        ...

    def propose_room(self, req: RoomBoundaryRequest) -> RoomProposal:
        """Room boundary (vertices clockwise from (0, 0)), height, door and windows."""
        ...

    def room_boundary(self, text: str, plan: RequirementPlan, seed: int) -> Room:
        """A validated room that fits the planned furniture (``propose_room`` made concrete)."""
        ...

    def describe_room(self, req: DescribeRoomRequest) -> RoomDescription:
        """Free-text room analysis with functional zones."""
        ...

    # furniture level
    def group_motifs(self, req: MotifGroupingRequest) -> MotifGrouping:
        """Objects of one support region grouped into scene motifs."""
        ...

    def motif_hierarchy(self, req: MotifHierarchyRequest) -> MotifHierarchy:
        """Primary, remaining and compositional motifs of one motif description, validated."""
        ...

    def motif_call(self, req: MotifCallRequest) -> MotifCall:
        """Typed arguments for one motif program."""
        ...

    def validate_motif(self, req: MotifValidationRequest) -> MotifValidation:
        """Does a built motif (seen from its views) match its description?"""
        ...

    def place_motifs(self, req: PlacementRequest) -> PlacementResponse:
        """Initial position, rotation, wall alignment and ignore_collision of motifs in a region."""
        ...

    def extra_objects(self, req: ExtraObjectsRequest) -> ExtraObjects:
        """Further floor furniture when occupancy is low (room-type priors)."""
        ...

    # small-object level
    def small_hosts(self, req: SmallHostsRequest) -> SmallHosts:
        """Which furniture gets small objects, and which ones."""
        ...

    def distribute_small(self, req: SmallDistributionRequest) -> SmallDistribution:
        """Small objects of one piece of furniture spread over its layers and surfaces."""
        ...

    def place_small(self, req: SmallPlacementRequest) -> SmallPlacementResponse:
        """Surface-frame positions and rotations of small-object motifs on one surface."""
        ...


def get_planner(name: str = "rules", **options) -> Planner:
    """Planner by backend name: ``rules`` (offline default) or ``vlm`` (OpenAI-compatible endpoint).

    ``vlm`` options (see :class:`hsm.planner.vlm.VLMConfig`) come from keyword arguments, else the
    environment (``HSM_VLM_BASE_URL``, ``HSM_VLM_MODEL``, ``HSM_VLM_API_KEY``, ...).
    """
    name = ALIASES.get(name, name)
    if name == "rules":
        from .rules import RulePlanner

        return RulePlanner()
    if name == "vlm":
        from .vlm import VLMConfig, VLMPlanner

        progress = options.pop("progress", None)
        return VLMPlanner(VLMConfig.from_env(**options), progress=progress)
    from ..errors import InputError

    raise InputError(f"unknown planner backend {name!r} (available: {', '.join(BACKENDS)})")

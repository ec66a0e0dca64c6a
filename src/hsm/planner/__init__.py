"""Planner: text -> typed plan. The seat of the VLM, with an offline rule planner by default."""

from .base import Planner, get_planner
from .schema import ObjectRequirement, Relation, RequirementPlan

__all__ = ["Planner", "get_planner", "ObjectRequirement", "Relation", "RequirementPlan"]

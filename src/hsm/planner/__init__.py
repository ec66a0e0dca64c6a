"""Planner: text -> typed plan. The seat of the VLM, with an offline rule planner by default."""

from .base import BACKENDS, Planner, get_planner
from .schema import ObjectRequirement, Relation, RequirementPlan

__all__ = ["BACKENDS", "Planner", "get_planner", "ObjectRequirement", "Relation", "RequirementPlan"]

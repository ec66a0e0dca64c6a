"""Layout: placing scene motifs (oriented rectangles) in support regions, and the scene-level
spatial optimiser that fixes mesh interpenetration and support afterwards."""

from .dfs import solve_layout
from .optimizer import OptimizeReport, OptimizerConfig, max_penetration, optimize_levels, optimize_scene
from .problems import ceiling_problem, floor_problem, wall_problem
from .types import LayoutItem, LayoutProblem, LayoutResult, Placement, Relation, SolverConfig, WallSpec

__all__ = ["LayoutItem", "LayoutProblem", "LayoutResult", "OptimizeReport", "OptimizerConfig", "Placement",
           "Relation", "SolverConfig", "WallSpec", "ceiling_problem", "floor_problem", "max_penetration",
           "optimize_levels", "optimize_scene", "solve_layout", "wall_problem"]

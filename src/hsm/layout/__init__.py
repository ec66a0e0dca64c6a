"""Layout: placing scene motifs (oriented rectangles) in support regions."""

from .dfs import solve_layout
from .greedy import place_greedy
from .problems import ceiling_problem, floor_problem, wall_problem
from .types import LayoutItem, LayoutProblem, LayoutResult, Placement, Relation, SolverConfig, WallSpec

__all__ = ["LayoutItem", "LayoutProblem", "LayoutResult", "Placement", "Relation", "SolverConfig", "WallSpec",
           "ceiling_problem", "floor_problem", "place_greedy", "solve_layout", "wall_problem"]

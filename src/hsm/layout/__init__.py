"""Layout: placing scene motifs (oriented rectangles) in support regions."""

from .greedy import place_greedy
from .types import LayoutItem, LayoutResult, Placement

__all__ = ["LayoutItem", "LayoutResult", "Placement", "place_greedy"]

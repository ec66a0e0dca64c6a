"""Support regions: room-level (floor, walls, ceiling) and furniture surfaces."""

from .config import RegionConfig
from .extract import DroppedRegion, ExtractedRegion, RegionExtraction, extract_regions_report, extract_support_regions
from .loading import load_mesh_file
from .room_regions import ceiling_region, floor_region, wall_regions
from .rule import REASONS, Reason

__all__ = [
    "REASONS",
    "DroppedRegion",
    "ExtractedRegion",
    "Reason",
    "RegionConfig",
    "RegionExtraction",
    "ceiling_region",
    "extract_regions_report",
    "extract_support_regions",
    "floor_region",
    "load_mesh_file",
    "wall_regions",
]

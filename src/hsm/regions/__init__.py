"""Support regions: room-level (floor, walls, ceiling) and furniture surfaces."""

from .room_regions import ceiling_region, floor_region, wall_regions

__all__ = ["ceiling_region", "floor_region", "wall_regions"]

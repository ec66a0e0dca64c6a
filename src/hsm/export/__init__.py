"""Exporters: scene -> files (GLB, top-down PNG, later SceneEval, USD)."""

from .glb import scene_to_glb, scene_to_trimesh
from .topdown import render_top_down
from .writer import write_outputs

__all__ = ["scene_to_glb", "scene_to_trimesh", "render_top_down", "write_outputs"]

"""Shaded renders of a scene: perspective corner views with near walls cut away, top and front views.

``views.png`` of ``hsm generate`` and ``hsm render`` come from :func:`render_scene`.
OpenGL (moderngl, headless EGL) draws them when it can, the embree ray cast otherwise.
"""

from .cameras import VIEW_NAMES
from .sheet import DEFAULT_SIZE, DEFAULT_VIEWS, RenderResult, parse_size, parse_views, render_scene, views_png

__all__ = [
    "VIEW_NAMES",
    "DEFAULT_SIZE",
    "DEFAULT_VIEWS",
    "RenderResult",
    "parse_size",
    "parse_views",
    "render_scene",
    "views_png",
]

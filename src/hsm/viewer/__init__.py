"""``hsm view``: a self-contained three.js viewer for a scene folder or a batch folder, over http://127.0.0.1."""

from .server import THREE_VERSION, ViewerServer, find_scenes

__all__ = ["THREE_VERSION", "ViewerServer", "find_scenes"]

"""HSM: Hierarchical Scene Motifs — text to dense, physically valid 3D indoor scenes.

Quick start::

    import hsm
    scene = hsm.generate("a bedroom with a bed, two nightstands and a lamp on each", seed=0)
    scene.save("scene.json")

Coordinates: metres, right-handed, +Y up, floor in XZ, asset front +Z, yaw
counter-clockwise about +Y seen from above (see ``docs/conventions.md``).

The public names are imported on first use (PEP 562), so that ``import hsm`` and
``hsm --help`` do not pay for the pipeline (trimesh, scipy, shapely, spaCy) they may not need.
"""

from __future__ import annotations

import importlib
import logging
from typing import TYPE_CHECKING, Any

from .errors import HSMError, InputError, RoomError

logging.getLogger("hsm").addHandler(logging.NullHandler())  # a library logs; the application decides where to

if TYPE_CHECKING:
    from .pipeline import GenerateOptions, generate
    from .room import Room, load_room, room_from_dict
    from .scene import SCHEMA_VERSION, Scene

__version__ = "0.1.0"

# public name -> the module that defines it (imported on first access)
_LAZY = {
    "generate": ".pipeline",
    "GenerateOptions": ".pipeline",
    "Room": ".room",
    "load_room": ".room",
    "room_from_dict": ".room",
    "Scene": ".scene",
    "SCHEMA_VERSION": ".scene",
}

__all__ = [
    "generate",
    "GenerateOptions",
    "Scene",
    "Room",
    "load_room",
    "room_from_dict",
    "HSMError",
    "InputError",
    "RoomError",
    "SCHEMA_VERSION",
    "__version__",
]


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'hsm' has no attribute {name!r}")
    value = getattr(importlib.import_module(module, __name__), name)
    globals()[name] = value  # later lookups are plain attribute reads
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))

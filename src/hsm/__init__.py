"""HSM: Hierarchical Scene Motifs — text to dense, physically valid 3D indoor scenes.

Quick start::

    import hsm
    scene = hsm.generate("a bedroom with a bed, two nightstands and a lamp on each", seed=0)
    scene.save("scene.json")

Coordinates: metres, right-handed, +Y up, floor in XZ, asset front +Z, yaw
counter-clockwise about +Y seen from above (see ``docs/conventions.md``).
"""

from __future__ import annotations

import logging

logging.getLogger("hsm").addHandler(logging.NullHandler())  # a library logs; the application decides where to

from .errors import HSMError, InputError, RoomError
from .pipeline import GenerateOptions, generate
from .room import Room, load_room, room_from_dict
from .scene import SCHEMA_VERSION, Scene

__version__ = "0.1.0"

__all__ = ["generate", "GenerateOptions", "Scene", "Room", "load_room", "room_from_dict", "HSMError",
           "InputError", "RoomError", "SCHEMA_VERSION", "__version__"]

"""The pipeline: a pure function of (text, room, options, seed) -> Scene.

``generate`` is imported on first use, so that ``from hsm.pipeline import validate_text`` (``hsm plan``)
does not load the geometry stack.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .options import GenerateOptions, ProgressFn
from .text import validate_text

if TYPE_CHECKING:
    from .run import generate

__all__ = ["GenerateOptions", "ProgressFn", "generate", "validate_text"]


def __getattr__(name: str) -> Any:
    if name == "generate":
        from .run import generate

        return generate
    raise AttributeError(f"module 'hsm.pipeline' has no attribute {name!r}")

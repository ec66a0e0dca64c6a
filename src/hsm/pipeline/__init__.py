"""The pipeline: a pure function of (text, room, options, seed) -> Scene."""

from .options import GenerateOptions, ProgressFn
from .run import generate, validate_text

__all__ = ["GenerateOptions", "ProgressFn", "generate", "validate_text"]

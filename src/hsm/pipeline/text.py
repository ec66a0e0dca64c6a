"""The scene description as the pipeline accepts it: non-empty, bounded, stripped."""

from __future__ import annotations

from ..errors import InputError

MAX_TEXT = 20_000
"""The longest description accepted, in characters."""


def validate_text(text: str) -> str:
    """``text`` stripped, or an ``InputError`` when it is empty or longer than ``MAX_TEXT``."""
    if not isinstance(text, str) or not text.strip():
        raise InputError("the scene description is empty")
    if len(text) > MAX_TEXT:
        raise InputError(f"the scene description is too long ({len(text)} characters, at most {MAX_TEXT})")
    return text.strip()

"""Exceptions raised for bad input. Each message is one line meant for a person."""


class HSMError(Exception):
    """Base class of every error this package raises on purpose."""


class InputError(HSMError, ValueError):
    """The caller gave invalid input (text, room, options, paths)."""


class RoomError(InputError):
    """A room description is unreadable or geometrically invalid."""


class LayoutError(InputError):
    """A layout problem is invalid (empty region, duplicate or unknown item ids, impossible sizes)."""

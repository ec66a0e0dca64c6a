"""Run logs: every pipeline step and planner exchange goes to the ``hsm`` logger."""

from __future__ import annotations

import io
import logging
from collections.abc import Iterator
from contextlib import contextmanager

FORMAT = "%(relativeCreated)8.0f ms %(levelname)-7s %(name)s: %(message)s"


@contextmanager
def capture_log(level: int = logging.DEBUG) -> Iterator[io.StringIO]:
    """Collect the ``hsm`` logger's records of a run in memory (written out as ``hsm.log``)."""
    buf = io.StringIO()
    handler = logging.StreamHandler(buf)
    handler.setFormatter(logging.Formatter(FORMAT))
    handler.setLevel(level)
    logger = logging.getLogger("hsm")
    old_level = logger.level
    logger.addHandler(handler)
    logger.setLevel(min(level, old_level or level))
    try:
        yield buf
    finally:
        logger.removeHandler(handler)
        logger.setLevel(old_level)

"""Every planner exchange of a run goes to the log (``hsm.log``): step, request and answer.

:class:`LoggedPlanner` wraps any :class:`~hsm.planner.base.Planner`; it changes
no answer. Requests and answers are logged as JSON, shortened to keep the log
readable (images are left out).
"""

from __future__ import annotations

import json
import logging
import time
from typing import Any

from pydantic import BaseModel

from ..errors import HSMError

log = logging.getLogger("hsm.planner.exchange")

MAX_CHARS = 2000


def _text(value: Any) -> str:
    if isinstance(value, BaseModel):
        data = value.model_dump(mode="json", exclude={"image_png"} if "image_png" in type(value).model_fields
                                else None)
        s = json.dumps(data, separators=(",", ":"))
    else:
        s = repr(value)
    return s if len(s) <= MAX_CHARS else s[:MAX_CHARS] + f"... ({len(s)} chars)"


class LoggedPlanner:
    """A planner that logs each call of the planner it wraps."""

    def __init__(self, inner: Any) -> None:
        self._inner = inner
        self.name = getattr(inner, "name", type(inner).__name__)

    def __getattr__(self, attr: str) -> Any:
        target = getattr(self._inner, attr)
        if not callable(target) or attr.startswith("_"):
            return target

        def call(*args: Any, **kwargs: Any) -> Any:
            t0 = time.perf_counter()
            try:
                out = target(*args, **kwargs)
            except HSMError as e:  # a failed step is logged; anything else is a bug and just propagates
                log.warning("%s.%s failed after %.0f ms: %s | request %s", self.name, attr,
                            (time.perf_counter() - t0) * 1000, str(e).splitlines()[0] if str(e) else type(e).__name__,
                            " ".join(_text(a) for a in args))
                raise
            log.info("%s.%s (%.0f ms) request %s -> answer %s", self.name, attr, (time.perf_counter() - t0) * 1000,
                     " ".join(_text(a) for a in args), _text(out))
            return out

        return call

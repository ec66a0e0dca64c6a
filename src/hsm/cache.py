"""The user cache folder: compiled knowledge and other artefacts that are rebuilt when stale.

``$HSM_CACHE`` (``off`` turns every such cache off), else ``$XDG_CACHE_HOME/hsm``, else
``~/.cache/hsm``. A cache is only ever a speed-up: an entry that cannot be read or written is
rebuilt or skipped, and the result is the same.
"""

from __future__ import annotations

import hashlib
import logging
import os
import pickle
import tempfile
from collections.abc import Iterable
from pathlib import Path
from typing import Any

log = logging.getLogger("hsm.cache")


def cache_root() -> Path | None:
    """The user cache folder, or None when ``HSM_CACHE=off``."""
    own = os.environ.get("HSM_CACHE")
    if own:
        return None if own.lower() == "off" else Path(own)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "hsm"


def content_key(parts: Iterable[bytes | str]) -> str:
    """A SHA-256 hex digest of ``parts``, each length-prefixed (so that no two sequences collide)."""
    h = hashlib.sha256()
    for p in parts:
        b = p.encode() if isinstance(p, str) else p
        h.update(len(b).to_bytes(8, "little"))
        h.update(b)
    return h.hexdigest()


def load_pickle(section: str, key: str) -> Any | None:
    """The object stored under ``section/key``, or None when there is none or it cannot be read."""
    root = cache_root()
    if root is None:
        return None
    path = root / section / f"{key}.pickle"
    try:
        with path.open("rb") as f:
            return pickle.load(f)
    except FileNotFoundError:
        return None
    except (OSError, pickle.UnpicklingError, EOFError) as e:
        log.debug("cache entry %s unreadable (%s): rebuilt", path, e)
        return None


def store_pickle(section: str, key: str, value: Any) -> None:
    """Store ``value`` under ``section/key`` atomically; a folder that cannot be written is skipped."""
    root = cache_root()
    if root is None:
        return
    folder = root / section
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".pickle")
        try:
            with os.fdopen(fd, "wb") as f:
                pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
            os.replace(tmp, folder / f"{key}.pickle")
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError as e:
        log.debug("cache folder %s not writable (%s): not cached", folder, e)

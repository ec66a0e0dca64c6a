"""The motif programs, one module each. Importing this package registers all of them.

Every module under this package is imported (in sorted order), so adding a
motif means adding one module whose function is decorated with
:func:`hsm.motifs.registry.motif`.
"""

from __future__ import annotations

import importlib
import pkgutil

for _m in sorted(m.name for m in pkgutil.iter_modules(__path__)):
    if not _m.startswith("_"):
        importlib.import_module(f"{__name__}.{_m}")

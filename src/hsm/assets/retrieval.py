"""Retrieval from a catalogue, as in the paper (supp. "Asset Retrieval"):

1. filter by category (the wanted one or any of its descendants);
2. rank by text similarity between the wanted description and the asset
   descriptions (local embeddings, :mod:`hsm.assets.embedding`), keep the top ``k``;
3. pick the candidate whose extent best matches the wanted dimensions after a
   uniform scale bounded to ``[1/max_scale, max_scale]``; the scale is recorded.

Ties are broken by similarity, then by id, so results are deterministic.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import categories as cats
from .catalog import Catalog, CatalogEntry
from .embedding import get_embedder

TOP_K = 5
MAX_SCALE = 1.3
"""A retrieved real asset is scaled uniformly by at most this factor (or its inverse)."""
MAX_REL_ERROR = 0.5
"""Beyond this mean relative size error a retrieved asset is refused (procedural fallback)."""


@dataclass(frozen=True)
class Match:
    entry: CatalogEntry
    similarity: float
    """Cosine similarity of the query and the entry description."""
    scale: float
    """Uniform scale that best fits the wanted dimensions, within the bound."""
    dim_error: float
    """Mean absolute difference (metres) between the wanted and the scaled extent (0 when no dims)."""

    @property
    def dimensions(self) -> tuple[float, float, float]:
        return tuple(float(x) * self.scale for x in self.entry.dimensions)  # type: ignore[return-value]


def descendants(category: str) -> set[str]:
    """``category`` and every vocabulary category below it (via ``parent`` links)."""
    out = {category}
    changed = True
    while changed:
        changed = False
        for n in cats.names():
            p = cats.get(n).parent
            if p in out and n not in out:
                out.add(n)
                changed = True
    return out


def best_scale(have: np.ndarray, want: np.ndarray, max_scale: float = MAX_SCALE) -> float:
    """Uniform scale minimising the log-size mismatch, clipped to ``[1/max_scale, max_scale]``."""
    s = float(np.exp(np.mean(np.log(np.maximum(want, 1e-6) / np.maximum(have, 1e-6)))))
    return float(np.clip(s, 1.0 / max_scale, max_scale))


def _fit(entry: CatalogEntry, dims: tuple[float, float, float] | None, max_scale: float) -> tuple[float, float]:
    if dims is None:
        return 1.0, 0.0
    have = np.asarray(entry.dimensions, dtype=float)
    want = np.asarray(dims, dtype=float)
    s = best_scale(have, want, max_scale)
    return s, float(np.abs(have * s - want).mean())


def similarities(catalog: Catalog, query: str, idx: list[int]) -> np.ndarray:
    """Cosine similarity of ``query`` to the entries ``idx`` (re-embedding when the catalogue's
    embedder is not available here)."""
    if not idx:
        return np.zeros(0)
    emb = get_embedder("auto")
    if catalog.embedder_spec:  # a CLIP catalogue: its image vectors need the CLIP text tower
        try:
            emb = get_embedder(catalog.embedder_spec)
        except (ImportError, OSError, ValueError):
            pass  # weights gone: re-embed the descriptions with the local text model below
    q = emb.embed([query])[0]
    m = catalog.embedding_matrix()
    if catalog.embedder == emb.name and m.shape == (len(catalog.entries), emb.dim):  # same model: reuse
        vecs = m[idx]
    else:
        vecs = emb.embed([catalog.entries[i].description for i in idx])
    return vecs @ q


def search(catalog: Catalog, query: str, dims: tuple[float, float, float] | None = None,
           category: str | None = None, k: int = TOP_K, max_scale: float = MAX_SCALE,
           limit: int | None = None) -> list[Match]:
    """Ranked matches: category filter, top ``k`` by text similarity, then by dimension fit.

    ``category=None`` infers it from the query (:func:`hsm.categories.lookup`);
    when nothing in the catalogue has that category, every entry is ranked by
    similarity alone. Without ``dims`` the ranking is by similarity only.
    Returns the top ``k`` (re-ranked), followed by the rest when ``limit`` asks for more.
    """
    if category is None:
        c, _ = cats.lookup(query)
        category = c.name if c else None
    idx = list(range(len(catalog.entries)))
    if category is not None:
        filtered: list[int] = []
        c: str | None = category
        while c is not None and not filtered:  # the category, else the closest ancestor the catalogue has
            allowed = allowed_categories(catalog, c)
            filtered = [i for i in idx if catalog.entries[i].category in allowed]
            c = cats.get(c).parent if c in cats.names() else None
        if filtered:
            idx = filtered
    sims = similarities(catalog, query, idx)
    order = sorted(range(len(idx)), key=lambda j: (-round(float(sims[j]), 6), catalog.entries[idx[j]].id))
    head, tail = order[:k], order[k:]
    scored = []
    for j in head:
        e = catalog.entries[idx[j]]
        s, err = _fit(e, dims, max_scale)
        scored.append(Match(e, float(sims[j]), s, err))
    scored.sort(key=lambda m: (round(m.dim_error, 6), -round(m.similarity, 6), m.entry.id))
    rest = []
    for j in tail[: max(0, (limit or 0) - len(head))]:
        e = catalog.entries[idx[j]]
        s, err = _fit(e, dims, max_scale)
        rest.append(Match(e, float(sims[j]), s, err))
    return scored + rest


def allowed_categories(catalog: Catalog, category: str) -> set[str]:
    """The category itself when the catalogue has it, else it and its descendants."""
    if any(e.category == category for e in catalog.entries):
        return {category}
    return descendants(category) if category in cats.names() else {category}


def retrieve(catalog: Catalog, category: str, description: str, dims: tuple[float, float, float],
             k: int = TOP_K, max_scale: float = MAX_SCALE,
             max_rel_error: float = MAX_REL_ERROR) -> tuple[Match | None, str]:
    """The best catalogue asset of ``category`` for ``description`` and ``dims``, and why not when ``None``.

    ``None`` when the catalogue has no asset of that category (or of a
    descendant), or when even the best one, scaled within the bound, is off
    the wanted size by more than ``max_rel_error`` (mean relative error).
    """
    allowed = allowed_categories(catalog, category)
    if not any(e.category in allowed for e in catalog.entries):
        return None, f"the catalogue has no {category.replace('_', ' ')}"
    matches = search(catalog, description, dims, category=category, k=k, max_scale=max_scale)
    if not matches:
        return None, f"the catalogue has no {category.replace('_', ' ')}"
    m = matches[0]
    want = np.asarray(dims, dtype=float)
    rel = float(np.mean(np.abs(np.asarray(m.dimensions) - want) / np.maximum(want, 1e-6)))
    if rel > max_rel_error:
        return None, (f"closest catalogue {category.replace('_', ' ')} ({m.entry.id}) is {rel:.0%} off the "
                      f"wanted size even scaled by {m.scale:.2f}")
    return m, ""

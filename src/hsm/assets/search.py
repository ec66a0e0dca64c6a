"""User-facing search and contact-sheet item lists (behind ``hsm assets search`` / ``sheet``)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import trimesh

from .. import categories as cats
from ..errors import InputError
from .catalog import load_catalog, load_mesh
from .embedding import get_embedder
from .procedural import generate, generator_for, procedural_categories
from .retrieval import search


def search_catalog(catalog_path: str | Path, query: str, dims: tuple[float, float, float] | None,
                   top: int = 5) -> list[dict]:
    """Ranked catalogue matches as plain dicts (id, category, score, dimensions, scale, path, description)."""
    cat = load_catalog(catalog_path)
    matches = search(cat, query, dims, k=max(top, 5), limit=top)[:top]
    return [{"id": m.entry.id, "category": m.entry.category, "score": round(m.similarity, 4),
             "dimensions": [round(x, 4) for x in m.dimensions], "scale": round(m.scale, 4),
             "native_dimensions": list(m.entry.dimensions), "dim_error": round(m.dim_error, 4),
             "path": m.entry.path, "description": m.entry.description} for m in matches]


def _category_vectors(embedder_name: str) -> tuple[list[str], np.ndarray]:
    """Every category of the knowledge base in use and the unit vector of its name and synonyms (MiniLM's read
    from the package when the texts have not changed, see :mod:`hsm.assets.approximate`)."""
    from .. import knowledge

    return _vectors_of(embedder_name, knowledge.active_folders())


@lru_cache(maxsize=4)
def _vectors_of(embedder_name: str, folders: tuple[str, ...]) -> tuple[list[str], np.ndarray]:
    """:func:`_category_vectors` of the built-in knowledge with ``folders`` merged over it (the cache key)."""
    from .. import knowledge
    from .approximate import _index

    names, vecs = _index(knowledge.load(folders), embedder_name)
    return list(names), vecs


NEAREST_MIN_SIMILARITY = {"all-MiniLM-L6-v2": 0.42, "lexical": 0.45}
"""Below this text similarity a name is not mapped to a category (a plain box is used instead)."""


def nearest_category(name: str) -> tuple[str, float] | None:
    """The vocabulary category whose name and synonyms are closest to ``name`` by text embedding,
    with its similarity; ``None`` when nothing is close enough."""
    emb = get_embedder("auto")
    names, vecs = _category_vectors(emb.name)
    sims = vecs @ emb.embed([name])[0]
    i = int(np.argmax(sims))
    if float(sims[i]) < NEAREST_MIN_SIMILARITY.get(emb.name, 0.5):
        return None
    return names[i], float(sims[i])


def search_procedural(query: str, dims: tuple[float, float, float] | None, top: int = 5) -> list[dict]:
    """Procedural categories ranked for ``query``: the looked-up category first, then by text similarity."""
    emb = get_embedder("auto")
    names, vecs = _category_vectors(emb.name)
    sims = vecs @ emb.embed([query])[0]
    hit, _ = cats.lookup(query)
    order = sorted(range(len(names)), key=lambda i: (names[i] != (hit.name if hit else None), -float(sims[i]),
                                                     names[i]))
    out = []
    for i in order[:top]:
        n = names[i]
        d = list(dims) if dims is not None else list(cats.get(n).dims)
        out.append({"id": f"procedural/{n}", "category": n, "score": round(float(sims[i]), 4),
                    "dimensions": [round(x, 4) for x in d], "scale": 1.0, "native_dimensions": d, "dim_error": 0.0,
                    "path": None, "description": generate(n, d).description})
    return out


def sheet_items(catalog_path: str | Path | None, seed: int = 0, family: str | None = None
                ) -> tuple[list[tuple[str, trimesh.Trimesh]], str, list[str]]:
    """(label, mesh) pairs for a contact sheet, its title, and what could not be drawn.

    ``family`` keeps only the procedural categories built by that shape family."""
    if catalog_path is None:
        names = procedural_categories()
        if family is not None:
            names = [n for n in names if generator_for(n)[0] == family]
            if not names:
                raise InputError(f"no category is built by a shape family {family!r} (see `hsm assets list`)")
        items = [(n, generate(n, cats.get(n).dims, seed=seed).mesh) for n in names]
        what = f"shape family {family}" if family else "hsm procedural asset library"
        return items, f"{what}: {len(names)} categories (seed {seed})", []
    cat = load_catalog(catalog_path)
    items, skipped = [], []
    for e in cat.entries:
        try:
            items.append((f"{e.category}:{Path(e.path).stem}", load_mesh(cat, e)))
        except InputError as err:
            skipped.append(f"{e.path}: {err}")
    if not items:
        raise InputError(f"catalogue {catalog_path} has no drawable assets")
    return items, f"catalogue {catalog_path}: {len(items)} assets", skipped


def category_table(family: str | None = None) -> list[dict]:
    """One row per category of the knowledge base in use: category, shape family, kind, size prior (metres),
    placement (floor / against a wall / on a wall / from the ceiling / on furniture and which) and roles."""
    from .. import knowledge

    kb = knowledge.current()
    rows = []
    for o in kb:
        fam = generator_for(o.name)[0]
        if family is not None and fam != family:
            continue
        if o.kind == "small":
            where = "on " + ", ".join(s.removeprefix("role:").replace("_", " ") for s in o.surfaces) if o.surfaces \
                else "on furniture"
        else:
            where = {"floor": "on the floor, against a wall" if o.against_wall else "on the floor",
                     "wall": "on a wall", "ceiling": "from the ceiling"}[o.kind]
        rows.append({"category": o.name, "family": fam, "params": dict(kb.objects[o.name].shape.params),
                     "kind": o.kind, "placement": where,
                     "size": {"min": list(o.size.min), "typical": list(o.size.typical), "max": list(o.size.max)},
                     "roles": list(o.roles), "synonyms": list(o.synonyms)})
    if family is not None and not rows:
        raise InputError(f"no category is built by a shape family {family!r}")
    return rows

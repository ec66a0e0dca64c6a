"""An approximate object type for a noun the knowledge base does not know.

A noun outside the knowledge base ("a theremin", "an espresso cart") must not become a different known
object. :func:`approximate_type` keeps the user's noun as the category label and borrows, from the known
object type closest to it, only what the procedural library needs to build *something of the right kind
and size*: a shape family with its parameters, a size prior, where it goes (``kind``) and whether it has
a front. The planner marks such objects "approximate shape" in the scene report.

Closeness is the cosine similarity of text embeddings (:mod:`hsm.assets.embedding`: all-MiniLM-L6-v2 when
its package is installed, else the lexical hashed-trigram embedder, both offline) between the noun and
each known type's name and synonyms. The whole phrase and its head noun (the last word: "espresso *cart*")
are both scored; a type whose name or synonym ends with the head noun gets a bonus, so the head noun
decides among close candidates. ``kind_hint`` (``floor``, ``wall``, ``ceiling``, ``small``), when the text
says where the thing is, restricts the candidates to that kind.

>>> from hsm.assets.approximate import approximate_type
>>> a = approximate_type("theremin")                    # doctest: +SKIP
>>> a.category, a.shape.family, a.template              # doctest: +SKIP
('theremin', 'instrument', 'cello')
>>> from hsm.assets.procedural import generate
>>> mesh = generate(a.category, a.size.typical, family=a.shape.family, params=a.shape.params).mesh  # doctest: +SKIP

Deterministic: the same noun, hint and knowledge base give the same answer (ties are broken by name).
"""

from __future__ import annotations

import hashlib
import io
import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from .. import knowledge
from ..io import atomic_write_bytes
from ..knowledge import KnowledgeBase, ObjectType, ShapeSpec, SizePrior
from ..knowledge.models import Kind
from ..knowledge.words import normalize, singular

__all__ = ["ApproximateType", "approximate_type", "category_label", "write_type_vectors"]

HEAD_WEIGHT = 0.6
"""Share of the head noun's similarity in the score (the rest is the whole phrase's)."""
HEAD_MATCH_BONUS = 0.15
"""Added when a candidate's name or a synonym ends with the head noun ("cart" -> bar cart, shopping cart)."""


@dataclass(frozen=True)
class ApproximateType:
    """What the procedural library needs to build an object the knowledge base does not know."""

    category: str
    """The user's noun as a snake-case label ("espresso cart" -> ``espresso_cart``): the object is this, not the
    template."""
    noun: str
    """The noun as given, normalised."""
    kind: Kind
    size: SizePrior
    """Metres, borrowed from the template."""
    shape: ShapeSpec
    """The template's shape family and parameters."""
    front: str
    template: str
    """The known object type the shape and size are borrowed from (for the report; never the object's name)."""
    similarity: float
    """Score of the template in [0, 1+bonus]; low values mean a rough guess."""
    embedder: str
    """``all-MiniLM-L6-v2`` or ``lexical``."""

    def object_type(self) -> ObjectType:
        """As a knowledge-base record, to merge into a plan or a user folder."""
        return ObjectType(
            name=self.category,
            kind=self.kind,
            size=self.size,
            shape=self.shape,
            front=self.front,  # type: ignore[arg-type]
            description=f"approximate shape: {self.noun} (built like {self.template.replace('_', ' ')})",
        )


def category_label(noun: str) -> str:
    """Snake-case label of a noun phrase: folded, letters and digits only, never empty ("Théremin" -> ``theremin``)."""
    words = re.findall(r"[a-z0-9]+", normalize(noun))
    label = "_".join(words) or "object"
    if not label[0].isalpha():
        label = "object_" + label
    return label


def _type_text(o: ObjectType) -> str:
    return ", ".join([o.name.replace("_", " "), *o.synonyms[:6]])


VECTORS = "type_vectors.npz"
"""Stored MiniLM vectors of the built-in object types' texts, in ``hsm/data`` (see :func:`write_type_vectors`)."""


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def _stored(model: str) -> dict[str, np.ndarray]:
    """Text digest -> stored vector, for ``model`` (empty when the file is absent or for another model)."""
    path = Path(str(resources.files("hsm") / "data" / VECTORS))
    if not path.is_file():
        return {}
    with np.load(path, allow_pickle=False) as f:
        if str(f["model"]) != model:
            return {}
        return dict(zip((str(d) for d in f["digests"]), f["vectors"].astype(np.float32), strict=True))


@lru_cache(maxsize=4)
def _index(kb: KnowledgeBase, embedder_name: str) -> tuple[tuple[str, ...], np.ndarray]:
    """Names of the object types and unit vectors of their texts (once per knowledge base and embedder).

    MiniLM vectors of texts that have not changed since :func:`write_type_vectors` are read from the package;
    only new or edited types are embedded here (MiniLM in numpy takes about 20 ms a text)."""
    from .embedding import get_embedder

    names = tuple(sorted(kb.objects))
    emb = get_embedder("auto")
    texts = [_type_text(kb.objects[n]) for n in names]
    stored = _stored(emb.name) if emb.name != "lexical" else {}
    vecs = np.zeros((len(names), emb.dim), dtype=np.float32)
    todo = [i for i, t in enumerate(texts) if _digest(t) not in stored]
    for i, t in enumerate(texts):
        if i not in todo:
            vecs[i] = stored[_digest(t)]
    if todo:
        vecs[todo] = emb.embed([texts[i] for i in todo])
    return names, vecs


def write_type_vectors(path: str | Path | None = None) -> Path:
    """Embed every built-in object type's text with MiniLM and store the vectors (float16) for
    :func:`approximate_type`; run after editing the built-in knowledge files (stale entries only cost time)."""
    from .embedding import get_embedder

    emb = get_embedder("minilm")
    kb = knowledge.load(())
    names = sorted(kb.objects)
    texts = [_type_text(kb.objects[n]) for n in names]
    out = Path(path) if path is not None else Path(str(resources.files("hsm") / "data" / VECTORS))
    buf = io.BytesIO()
    np.savez_compressed(
        buf,
        model=np.array(emb.name),
        digests=np.array([_digest(t) for t in texts]),
        vectors=emb.embed(texts).astype(np.float16),
    )
    atomic_write_bytes(out, buf.getvalue())
    return out


def _ends_with(o: ObjectType, head: str) -> bool:
    for n in (o.name.replace("_", " "), *o.synonyms):
        words = normalize(n).split()
        if words and singular(words[-1]) == head:
            return True
    return False


def approximate_type(noun: str, kind_hint: Kind | None = None) -> ApproximateType:
    """The closest shape family and size prior for ``noun``, which the knowledge base does not know.

    ``noun`` is a noun phrase (attributes already removed by the parser, or not: they only shift the
    embedding a little). ``kind_hint`` restricts the candidates to object types of that kind. The result
    keeps the noun as its category label; pass ``family=result.shape.family, params=result.shape.params``
    to :func:`hsm.assets.procedural.generate` to build it. Raises ``ValueError`` for an empty noun.
    """
    from .embedding import get_embedder

    text = normalize(noun)
    if not re.search(r"[a-z]", text):
        raise ValueError(f"not a noun: {noun!r}")
    kb = knowledge.current()
    emb = get_embedder("auto")
    names, vecs = _index(kb, emb.name)
    words = text.split()
    head = singular(words[-1])
    queries = [text, head] if len(words) > 1 else [text]
    q = emb.embed(queries)
    sim_full = vecs @ q[0]
    sim_head = vecs @ q[-1]
    score = (1 - HEAD_WEIGHT) * sim_full + HEAD_WEIGHT * sim_head if len(queries) > 1 else sim_full
    bonus = np.array([HEAD_MATCH_BONUS if _ends_with(kb.objects[n], head) else 0.0 for n in names])
    score = score + bonus
    allowed = np.array([kind_hint is None or kb.objects[n].kind == kind_hint for n in names])
    if not allowed.any():
        allowed[:] = True
    score = np.where(allowed, score, -np.inf)
    best = max(range(len(names)), key=lambda i: (round(float(score[i]), 6), -i))
    t = kb.objects[names[best]]
    shape = _shape_of(kb, t)
    return ApproximateType(
        category=category_label(text),
        noun=text,
        kind=t.kind,
        size=t.size,
        shape=shape,
        front=t.front,
        template=t.name,
        similarity=round(float(score[best]), 4),
        embedder=emb.name,
    )


def _shape_of(kb: KnowledgeBase, t: ObjectType) -> ShapeSpec:
    """The shape that builds ``t``: its own, or the one of the ancestor whose family the library has."""
    from .base import GENERATORS

    for name in kb.ancestors(t.name):
        spec = kb.objects[name].shape
        if spec.family in GENERATORS:
            return spec
        if name in GENERATORS:
            return ShapeSpec(family=name, params=dict(spec.params))
    return t.shape

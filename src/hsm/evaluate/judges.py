"""Local, rule-based stand-ins for the VLM steps of SceneEval (no network, no weights).

SceneEval asks GPT-4o three classification questions; here each is a table
or a rule, so results are deterministic ("SceneEval-geometry + local judge",
not GPT-4o-comparable):

* :func:`support_type` — what an object rests on: ``ground`` (or ``object``,
  treated identically by SUP), ``wall`` or ``ceiling``; from the category's
  kind in :mod:`hsm.categories` (wall art, mirrors, TVs, shelves → wall;
  pendant lights, fans, ceiling lamps → ceiling; everything else → ground).
* :func:`functional_sides` — the sides of an object that must stay reachable
  (ACC; the knowledge base's ``access_sides``), a subset of ``front, back, left, right`` in SceneEval's default pose
  (front = the asset front; left and right as :mod:`hsm.relations.sides` names
  them, i.e. as seen by someone facing the object's front).
* :func:`match_category` — which annotated target category an object is (CNT
  and everything built on it), from the *placed* asset's category only: its
  name, synonyms and ancestors (``dining_chair`` counts as a ``chair``). What
  was asked for does not count: an asset substituted for a missing category
  is its own category, and a plain box standing in for an unknown name is a
  box, not what it stands in for.
"""

from __future__ import annotations

from .. import categories as cats
from .. import knowledge
from ..scene import SceneObject
from .geometry import object_kind

ALL_SIDES = ("front", "back", "left", "right")


def support_type(category: str, level: str = "floor") -> str:
    """``ground``, ``object``, ``wall`` or ``ceiling`` for SUP's gravity direction."""
    kind = object_kind(category, level)
    if kind == "wall":
        return "wall"
    if kind == "ceiling":
        return "ceiling"
    return "object" if kind == "small" else "ground"


def functional_sides(category: str, level: str = "floor") -> tuple[str, ...]:
    """Sides that must stay reachable: the knowledge base's ``access_sides`` of the category or its nearest
    ancestor, modelled on SceneEval's prompt (bed F/L/R; desk, sofa, wardrobe F; chairs all four); empty for
    small, wall, ceiling and flat items, which give none."""
    kb = knowledge.current()
    if category in kb:
        return kb.access_sides(category)
    cat = _closest(category)
    return kb.access_sides(cat.name) if cat is not None else ()


def _closest(name: str) -> cats.Category | None:
    try:
        return cats.get(name)
    except KeyError:
        return cats.lookup(name)[0]


def ancestors(category: str) -> list[str]:
    """The category and its broader categories, nearest first."""
    out: list[str] = []
    cat = _closest(category)
    while cat is not None and cat.name not in out:
        out.append(cat.name)
        cat = cats.get(cat.parent) if cat.parent and cat.parent in cats.names() else None
    return out or [category]


def target_category(target: str) -> str:
    """Canonical category of an annotation's target name (``tv_stand`` -> ``tv_stand``, ``bookcase`` -> ``bookshelf``)."""
    cat, _ = cats.lookup(target.replace("_", " "))
    return cat.name if cat is not None else cats.normalize(target).replace(" ", "_")


def match_category(obj: SceneObject, targets: list[str]) -> str | None:
    """The annotated target an object counts as, or ``None``: judged by what was placed.

    The placed asset's category decides: the target named exactly like it (or a synonym), else
    the target of its nearest ancestor (a ``dining_chair`` counts as ``chair`` only when no closer
    target exists). A broader category is not a narrower target (a ``counter`` is no
    ``kitchen_island``, a generic ``table`` no ``dining_table``). A substitute is judged as the category it is: a
    plain ``box`` standing in for a "toy chest" no category knows is a box, not a toy chest, and the
    nearest category used for an unknown name is that category. Ties go to the target listed first.
    """
    if not targets:
        return None
    norm = {t: cats.normalize(t).replace(" ", "_") for t in targets}
    chain = ancestors(obj.category)
    for t in targets:
        if norm[t] == obj.category:
            return t
    for name in chain:
        for t in targets:
            if target_category(t) == name:
                return t
    return None

"""The knowledge base: every object type, room type and word the system knows, as validated data.

The files live in ``hsm/knowledge/data`` (YAML); :func:`current` returns the knowledge in
use, and :func:`using` merges user folders over it (``hsm generate --knowledge DIR``). Every
module that needs to know what a "bookshelf" or a "pharmacy" is reads it from here.

>>> from hsm import knowledge
>>> kb = knowledge.current()
>>> kb.object("bed").kind, kb.lookup("night stands")
('floor', 'nightstand')
"""

from .base import KnowledgeBase, KnowledgeError
from .load import active_folders, current, load, load_materials, materials, using
from .models import (
    Companion,
    Group,
    GroupMember,
    Kind,
    Lexicon,
    ObjectType,
    RoomObject,
    RoomType,
    ShapeSpec,
    SizePrior,
    Template,
)
from .words import fold, normalize, phrase_plural, phrase_singular, plural, singular

__all__ = [
    "Companion",
    "Group",
    "GroupMember",
    "Kind",
    "KnowledgeBase",
    "KnowledgeError",
    "Lexicon",
    "ObjectType",
    "RoomObject",
    "RoomType",
    "ShapeSpec",
    "SizePrior",
    "Template",
    "active_folders",
    "current",
    "fold",
    "load",
    "load_materials",
    "materials",
    "normalize",
    "phrase_plural",
    "phrase_singular",
    "plural",
    "singular",
    "using",
]

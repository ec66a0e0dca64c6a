"""The knowledge base: built-in files load and validate; user folders merge over them; errors are clear."""

from __future__ import annotations

from pathlib import Path

import pytest

from hsm import knowledge
from hsm.knowledge import KnowledgeError


def test_builtin_loads_and_is_consistent():
    kb = knowledge.current()
    kb.check()
    assert len(kb.objects) >= 100 and len(kb.rooms) >= 10
    assert kb.lexicon.default_room_type in kb.rooms
    for o in kb:
        assert o.size.min <= o.size.typical <= o.size.max or all(
            a <= b <= c for a, b, c in zip(o.size.min, o.size.typical, o.size.max, strict=True)
        )


def test_lookup_names_synonyms_and_plurals():
    kb = knowledge.current()
    assert kb.lookup("night stands") == "nightstand"
    assert kb.lookup("bookshelves") == "bookshelf"
    assert kb.lookup("couches") == "sofa"
    assert kb.lookup("lamp") == "table_lamp"  # a generic name is placed as its preferred kind
    assert kb.head_lookup("two red coffee tables") == ("coffee_table", "coffee tables")
    assert kb.lookup("flux capacitor") is None


def test_roles_follow_the_hierarchy():
    kb = knowledge.current()
    assert kb.has_role("dining_chair", "seat") and not kb.has_role("bookshelf", "seat")
    assert kb.is_a("dining_chair", "chair")


def test_room_types_are_found_in_text():
    kb = knowledge.current()
    found = kb.find_room("A cozy Living Room with a sofa")
    assert found is not None and found[0] == "living room"
    assert kb.find_room("hello there") is None


@pytest.mark.parametrize(
    "text, room",
    [
        ("A basement home gym with a treadmill.", "gym"),  # a room name before another modifies it
        ("An office kitchen with a fridge.", "kitchen"),
        ("A kindergarten playroom for 15 children.", "kindergarten"),  # a home's room in an institution
        ("A living room and a kitchen.", "living room"),  # two rooms named apart: the first
        ("A hotel lobby.", "hotel lobby"),
    ],
)
def test_the_head_of_a_compound_room_name_decides(text, room):
    found = knowledge.current().find_room(text)
    assert found is not None and found[0] == room


def _write(p: Path, text: str) -> None:
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)


def test_user_folder_adds_and_overrides(tmp_path):
    _write(
        tmp_path / "objects" / "mine.yaml",
        """
objects:
- name: theremin
  kind: floor
  synonyms: [etherwave]
  size: {min: [0.4, 0.8, 0.3], typical: [0.6, 1.0, 0.4], max: [0.8, 1.2, 0.5]}
  roles: [instrument]
  shape: {family: easel}
- name: bed
  against_wall: false
""",
    )
    _write(tmp_path / "lexicon.yaml", "non_objects: [vibe]\n")
    base = knowledge.current()
    with knowledge.using([tmp_path]) as kb:
        assert knowledge.current() is kb
        assert kb.lookup("etherwaves") == "theremin"
        assert kb.object("bed").against_wall is False and kb.object("bed").kind == "floor"
        assert "vibe" in kb.non_objects and "wall" in kb.non_objects
    assert knowledge.current() is base and "theremin" not in base


@pytest.mark.parametrize(
    "text,message",
    [
        ("objects:\n- name: x\n  kind: floor\n  shape: {family: box}\n", "size"),
        (
            "objects:\n- name: y\n  kind: floor\n  size: {min: [1,1,1], typical: [0.5,1,1], max: [2,2,2]}\n"
            "  shape: {family: box}\n",
            "min <= typical <= max",
        ),
        (
            "objects:\n- name: z\n  kind: floor\n  size: {min: [1,1,1], typical: [1,1,1], max: [2,2,2]}\n"
            "  parent: nothing\n  shape: {family: box}\n",
            "unknown parent",
        ),
        ("objects: [1, 2]\n", "needs a 'name'"),
        ("objects:\n- name: [oops\n", "cannot read"),
    ],
)
def test_invalid_user_folder_is_a_clear_error(tmp_path, text, message):
    _write(tmp_path / "objects.yaml", text)
    with pytest.raises(KnowledgeError, match=message):
        with knowledge.using([tmp_path]):
            pass


def test_missing_folder(tmp_path):
    with pytest.raises(KnowledgeError, match="does not exist"):
        with knowledge.using([tmp_path / "nope"]):
            pass

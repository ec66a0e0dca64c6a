"""The spaCy parser: the head noun decides, unknown nouns keep their name, non-objects are never objects."""

from __future__ import annotations

import pytest

from hsm import knowledge
from hsm.planner.parse import NotUnderstood, parse


def _names(text: str) -> dict[str, int]:
    out: dict[str, int] = {}
    for o in parse(text).objects:
        out[o.name] = out.get(o.name, 0) + o.amount
    return out


@pytest.mark.parametrize(
    "text, noun, not_this",
    [
        ("A sewing room with a sewing machine on a table.", "sewing_machine", "washing_machine"),
        ("A living room with a bar cart next to the sofa.", "bar_cart", "bar_stool"),
        ("A study with a typewriter on the desk.", "typewriter", "keyboard"),
        ("A nursery with a crib and a mobile above it.", "baby_mobile", "phone"),
    ],
)
def test_a_noun_is_its_own_type_not_a_look_alike(text, noun, not_this):
    names = _names(text)
    assert noun in names and not_this not in names


@pytest.mark.parametrize(
    "text, noun",
    [
        ("A music room with a theremin next to the piano.", "theremin"),
        ("A study with an astrolabe on the desk.", "astrolabe"),
    ],
)
def test_an_unknown_noun_keeps_its_name(text, noun):
    assert noun not in knowledge.current().objects
    names = _names(text)
    assert noun in names
    plan = parse(text)
    assert any(noun.replace("_", " ") in n and "approximate" in n for n in plan.notes)


def test_the_head_noun_of_a_compound_decides():
    names = _names("A kitchen with a counter and a shelf of cookbooks on the counter.")
    assert "book" in names and "stove" not in names
    plan = parse("A bookshelf filled with cookbooks.")
    books = [o for o in plan.objects if o.name == "book"]
    assert books and books[0].kind == "small" and books[0].parent is not None
    assert "mouse" not in _names("An office with a desk and computer peripherals on it.")


@pytest.mark.parametrize(
    "text",
    [
        "A living room with a cohesive design and a sofa.",
        "A living room with an immersive audio experience and a sofa.",
        "A room with a playful and a sofa.",
        "A kitchen where functionality include a stove.",
    ],
)
def test_words_that_are_not_objects_are_not_objects(text):
    names = set(_names(text))
    assert names <= {"sofa", "stove"}, names


@pytest.mark.parametrize("text", ["hello", "A quiet and calm place.", "thanks!"])
def test_text_that_names_nothing_is_an_error(text):
    with pytest.raises(NotUnderstood, match="names no object and no room type"):
        parse(text)


@pytest.mark.parametrize(
    "text",
    [
        "Une chambre avec un lit et deux tables de chevet.",
        "Ein Schlafzimmer mit einem Bett und zwei Nachttischen.",
        "Un dormitorio con una cama y una mesa.",
    ],
)
def test_other_languages_are_an_error(text):
    with pytest.raises(NotUnderstood, match="only English"):
        parse(text)


def test_a_room_type_alone_is_understood():
    plan = parse("A bedroom.")
    assert plan.room_type == "bedroom" and not plan.objects


def test_counts_are_exact_unless_the_text_says_otherwise():
    by = {
        o.name: o
        for o in parse("A room with two armchairs, several cushions on the sofa and at least three lamps.").objects
    }
    assert by["armchair"].exact and by["armchair"].amount == 2
    assert not by["pillow"].exact and not by["floor_lamp"].exact


def test_user_knowledge_is_understood(tmp_path):
    (tmp_path / "objects.yaml").write_text("""
objects:
- name: theremin
  kind: floor
  size: {min: [0.4, 0.8, 0.3], typical: [0.6, 1.0, 0.4], max: [0.8, 1.2, 0.5]}
  shape: {family: easel}
""")
    with knowledge.using([tmp_path]):
        plan = parse("A music room with a theremin next to the piano.")
    assert {o.name for o in plan.objects} == {"theremin", "piano"}
    assert not any("approximate" in n for n in plan.notes)


def test_parse_is_deterministic():
    text = "A dining room with a round table, six chairs around it and a plate on each seat."
    assert parse(text) == parse(text)

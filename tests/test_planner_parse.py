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


def _rels(text: str) -> set[tuple[str, str, str | None]]:
    plan = parse(text)
    return {
        (plan.by_id(r.subject).name, r.relation, None if r.target is None else plan.by_id(r.target).name)
        for r in plan.relations
    }


def test_a_room_name_that_is_also_an_object_is_the_room_only_alone():
    """ "buffet" names a restaurant and a sideboard: the room only when no other room is named."""
    dining = parse("A dining room with a buffet along the wall and a table with six chairs")
    assert dining.room_type == "dining room"
    assert "sideboard" in {o.name for o in dining.objects}
    buffet = parse("A buffet with two hot food counters, a salad bar and ten tables")
    assert buffet.room_type == "buffet restaurant"
    assert "sideboard" not in {o.name for o in buffet.objects}


def test_a_bare_side_phrase_belongs_to_the_object_before_it():
    rels = _rels("a table with a plate, a glass, a fork on the left and a knife on the right")
    assert ("fork", "left_of", "plate") in rels and ("knife", "right_of", "plate") in rels
    assert ("fork", "right_of", "plate") not in rels


@pytest.mark.parametrize(
    "text",
    [
        "A dining room with a round dining table surrounded by four chairs and a sideboard against the wall.",
        "A meeting room with a conference table surrounded by eight office chairs, a projector screen on the wall,"
        " a credenza against the back wall",
    ],
)
def test_an_item_with_its_own_room_phrase_ends_the_list(text):
    rels = _rels(text)
    assert not {r for r in rels if r[1] == "surround" and r[0] not in ("chair", "office_chair")}


def test_a_sink_that_furniture_has_stands_on_it():
    plan = parse("A bathroom with a double vanity with two sinks and a toilet")
    sinks = [o for o in plan.objects if o.name == "vessel_sink"]
    assert len(sinks) == 1 and sinks[0].amount == 2 and sinks[0].kind == "small"
    vanity = next(o for o in plan.objects if o.name == "vanity")
    assert any(r.subject == sinks[0].id and r.relation == "on_top" and r.target == vanity.id for r in plan.relations)
    assert {o.name for o in parse("A bathroom with a sink and a toilet").objects} == {"sink", "toilet"}


def test_rows_of_a_noun_are_a_grid():
    plan = parse("A home cinema with three rows of recliners facing a screen")
    rec = next(o for o in plan.objects if o.name == "recliner")
    assert rec.arrangement is not None and rec.arrangement.kind == "grid" and rec.arrangement.rows == 3
    assert rec.amount >= 6 and not rec.exact
    desks = next(o for o in parse("A classroom with two rows of five desks").objects if o.name == "desk")
    assert desks.amount == 10 and desks.exact
    assert desks.arrangement is not None and desks.arrangement.rows == 2
    bottles = next(
        o for o in parse("A kitchen with a row of three wine bottles on the counter").objects if "bottle" in o.name
    )
    assert bottles.amount == 3 and bottles.arrangement is None


def test_a_screen_on_the_wall_is_a_tv():
    plan = parse("A conference room with a long table, ten chairs and a screen on the wall.")
    assert "tv" in {o.name for o in plan.objects} and "monitor" not in {o.name for o in plan.objects}


def test_the_table_is_the_latest_table_named():
    plan = parse("A living room with a coffee table with books, a dining table with six chairs, plates on the table")
    plates = next(o for o in plan.objects if o.name == "plate")
    assert plan.by_id(plates.parent).name == "dining_table"  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "text, room",
    [
        ("A bar with a long bar counter, eight bar stools and a few high tables.", "pub"),
        ("A living room with a bar cart next to the sofa.", "living room"),
        ("A buffet with two hot food counters, a salad bar and ten tables", "buffet restaurant"),
        ("An office with an office chair and a desk", "office"),
    ],
)
def test_a_room_word_inside_an_object_name_is_not_the_room(text, room):
    assert parse(text).room_type == room


def test_a_host_grows_within_its_prior_to_hold_what_the_text_puts_on_it():
    plan = parse("A bathroom with a small stool with a stack of folded towels")
    stool = next(o for o in plan.objects if o.name == "stool")
    towel = next(o for o in plan.objects if o.name == "towel")
    assert min(stool.dimensions[0], stool.dimensions[2]) >= 1.4 * max(towel.dimensions[0], towel.dimensions[2]) - 1e-6
    assert stool.dimensions[0] <= knowledge.current().object("stool").size.max[0]


def test_seats_listed_with_a_table_sit_at_it_unless_a_seat_group_elsewhere_takes_them():
    """Bar stools listed with a kitchen island sit at it, although the room's dining table anchors their
    group; armchairs listed with a dining table in a room with a sofa and a coffee table are the sofa's."""
    p = parse(
        "An open kitchen with a kitchen island with four bar stools and a dining table with six chairs around it."
    )
    names = {o.id: o.name for o in p.objects}
    rel = {(names[r.subject], r.relation, names[r.target]) for r in p.relations if r.target is not None}
    assert ("bar_stool", "next_to", "kitchen_island") in rel
    p = parse("A living room with a sofa, a coffee table and a dining table with six chairs and two armchairs.")
    names = {o.id: o.name for o in p.objects}
    assert not any(
        names[r.subject] == "armchair" and r.target is not None and names[r.target] == "dining_table"
        for r in p.relations
    )

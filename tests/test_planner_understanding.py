"""Text written by others (issue 25): no modifier lost, no part turned into an object, container nouns read as
what they hold, room sizes in every spelling, and every word the planner could not place reported."""

from __future__ import annotations

import pytest

from hsm.planner.parse import parse
from hsm.planner.parse.sizes import stated_size
from hsm.planner.roomfit import fit_rectangle


def _names(text: str) -> dict[str, int]:
    out: dict[str, int] = {}
    for o in parse(text).objects:
        out[o.name] = out.get(o.name, 0) + o.amount
    return out


# --- noun phrases decided by their whole chain ---------------------------------------------------------


@pytest.mark.parametrize(
    "text, name",
    [
        ("A games room with a poker table.", "poker_table"),
        ("An office with a standing desk.", "standing_desk"),
        ("A living room with a massage chair.", "massage_chair"),
    ],
)
def test_the_longest_known_phrase_wins(text, name):
    assert name in _names(text)


@pytest.mark.parametrize("modifier", ["puzzle", "train", "craft"])
def test_a_modifier_is_never_dropped_the_object_keeps_its_whole_name(modifier):
    plan = parse(f"A playroom with a {modifier} table.")
    (o,) = plan.objects
    assert o.name == f"{modifier}_table"  # not a plain table, not a sewing table
    assert o.kind == "floor"
    assert any("approximate" in n and f"{modifier} table" in n for n in plan.notes)


def test_an_unknown_compound_is_built_as_its_head_and_counted_as_one():
    plan = parse("A dining room with a red train table and two puzzle tables; the train table has a lamp on it.")
    names = {o.name: o for o in plan.objects}
    assert names["train_table"].amount == 1 and "red" in names["train_table"].attributes
    assert names["puzzle_table"].amount == 2
    lamp = next(o for o in plan.objects if "lamp" in o.name)
    assert lamp.parent == names["train_table"].id


@pytest.mark.parametrize(
    "text, word",
    [
        ("A bedroom with two mirrored nightstands.", "mirrored"),
        ("A bedroom with a four-poster bed.", "four-poster"),
        ("A pantry with floor-to-ceiling shelving.", "floor-to-ceiling"),
        ("A deli with a meat slicer on a back counter.", "back"),
        ("A lounge with a slouchy linen sofa.", "slouchy"),
    ],
)
def test_adjectives_participles_and_structure_words_stay_attributes(text, word):
    words = {w for o in parse(text).objects for a in o.attributes for w in (a, *a.split())}
    assert word in words


# --- parts of furniture ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, host, part",
    [
        ("A bedroom with a bed with a padded backboard.", "bed", "padded backboard"),
        ("A bedroom with a low bed with a linen headboard.", "bed", "linen headboard"),
        ("A living room with a floor lamp with a paper shade.", "floor_lamp", "paper shade"),
        ("A bedroom where the bed has a tall tufted headboard and brass legs.", "bed", "brass legs"),
        ("A den with a sofa with deep cushions.", "sofa", "deep cushions"),
        ("A bedroom with a bed whose headboard is upholstered in green velvet.", "bed", "green"),
    ],
)
def test_parts_are_attributes_of_their_host_never_objects(text, host, part):
    plan = parse(text)
    (o,) = [x for x in plan.objects if x.name == host]
    assert any(part in a for a in o.attributes)
    part_noun = part.split()[-1].rstrip("s")
    assert not [x for x in plan.objects if x.name.split("_")[-1].rstrip("s") == part_noun]


def test_a_cushion_with_a_place_of_its_own_is_an_object():
    names = _names("A kitchen island with four bar stools, each with a cushion on it.")
    assert names.get("pillow") == 4


# --- container nouns ------------------------------------------------------------------------------------


def test_a_dj_setup_is_a_dj_table_with_decks_a_mixer_and_speakers():
    plan = parse("A den with a DJ setup in the corner and a leather sofa.")
    names = {o.name: o for o in plan.objects}
    table = names["dj_table"]
    assert names["record_player"].amount == 2 and names["record_player"].parent == table.id
    assert names["dj_mixer"].parent == table.id and names["speaker"].amount == 2
    assert "leather" not in table.attributes
    assert any(n.startswith("contents:") for n in plan.notes)


def test_a_podcast_setup_on_a_table_uses_that_table():
    plan = parse("A podcast studio with a podcast setup on a round table and two chairs.")
    tables = [o for o in plan.objects if o.name == "table"]
    assert len(tables) == 1
    mics = [o for o in plan.objects if o.name == "microphone"]
    assert sum(o.amount for o in mics) == 2 and all(o.parent == tables[0].id for o in mics)


def test_an_aquarium_stand_is_a_stand_with_an_aquarium_on_it():
    plan = parse("A living room with an aquarium stand against the wall.")
    names = {o.name: o for o in plan.objects}
    assert names["aquarium"].parent == names["aquarium_stand"].id
    # named by the text itself: not twice
    plan = parse("A pet shop with an aquarium stand holding a big fish tank.")
    assert sum(o.amount for o in plan.objects if o.name == "aquarium") == 1


def test_a_known_phrase_wins_over_a_container_and_a_filled_container_adds_nothing():
    assert "chess_set" in _names("A study with a chess set on the table.")
    names = _names("A living room with a reading corner with an armchair and a floor lamp.")
    assert names == {"armchair": 1, "floor_lamp": 1}


def test_collections_and_areas_are_several_of_what_they_hold():
    assert _names("A living room with a plant collection and a sofa.")["plant"] >= 2
    assert _names("A kindergarten with a beanbag area.")["bean_bag"] >= 2


def test_a_container_never_vanishes():
    plan = parse("An airport gate with beam seating and a charging station.")
    assert any("charging" in o.name or "charging" in o.attributes for o in plan.objects)


def test_a_container_whose_host_the_text_names_adds_nothing():
    plan = parse("An open kitchen and dining area: a kitchen island and a dining table with six chairs around it.")
    assert sum(o.amount for o in plan.objects if o.name == "dining_table") == 1


# --- sizes ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, dims",
    [
        ("A 4m x 5m bedroom", (5.0, 4.0)),
        ("A 4 x 5 m bedroom", (5.0, 4.0)),
        ("A 6 x 8m classroom", (8.0, 6.0)),
        ("A bedroom of 4 by 5 metres", (5.0, 4.0)),
        ("A 12 ft by 15 ft living room", (4.57, 3.66)),
        ("A 10ft x 12ft nursery", (3.66, 3.05)),
        ("A lecture room 12 metres long and 8 metres wide", (12.0, 8.0)),
        ("A classroom measuring 9 meters by 7 meters", (9.0, 7.0)),
    ],
)
def test_room_sides_in_every_spelling(text, dims):
    s = stated_size(text)
    assert s is not None and s.dims == dims
    w, d, _ = fit_rectangle(text, parse(text))
    assert (w, d) == dims


@pytest.mark.parametrize(
    "text, area",
    [
        ("An office of 20 square metres", 20.0),
        ("A 20 sq m office", 20.0),
        ("A 20 sqm office", 20.0),
        ("A 20 m2 office", 20.0),
        ("A 20 m² office", 20.0),
        ("A 200 square foot office", 18.58),
        ("A 150 sq ft office", 13.94),
    ],
)
def test_room_areas_in_every_spelling(text, area):
    s = stated_size(text)
    assert s is not None and s.area == area


def test_a_width_keeps_the_room_that_wide():
    text = "A 3.5-metre-wide hall with a row of eight benches."
    assert stated_size(text).width == 3.5  # type: ignore[union-attr]
    w, d, _ = fit_rectangle(text, parse(text))
    assert d == 3.5 and w >= d


@pytest.mark.parametrize(
    "text", ["A living room with a 2 x 3 m rug.", "Chairs in a 4 by 6 grid.", "A desk 1.8 m wide."]
)
def test_an_objects_size_or_a_grid_is_not_the_rooms(text):
    objects = frozenset({"rug", "rugs", "desk"})
    assert stated_size(text, objects) is None


# --- no silent guesses --------------------------------------------------------------------------------------


def test_every_word_the_planner_could_not_place_is_reported():
    notes = parse("A colourful kids room with a racing car bed, a cohesive design and a waterbed.").notes
    text = " ".join(notes)
    assert "'colourful'" in text and "'cohesive'" in text and "'design'" in text and "'waterbed'" in text
    assert "racing car bed" in text  # approximate, said so


def test_typos_in_names_are_read_and_reported():
    plan = parse("A dinning room with a round table and four chiars.")
    assert _names("A dinning room with a round table and four chiars.").get("chair") == 4
    assert plan.room_type == "dining room"
    assert "typo: read 'chiars' as 'chairs'" in plan.notes
    # real words and participles are never "corrected"
    assert not any(n.startswith("typo") for n in parse("A bedroom with a beaded curtain and two places to sit.").notes)


def test_large_numbers_are_read():
    names = _names("A bingo hall with thirty tables, one hundred and twenty chairs and twenty-four lamps.")
    assert names["chair"] == 120 and names["table"] == 30

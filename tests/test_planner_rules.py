"""Offline rule planner: grammar (counts, attributes, relations, parents) and the rule answers of every step."""

from __future__ import annotations

import json

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

from hsm.planner import get_planner
from hsm.planner import schema as S
from hsm.planner.parse import NotUnderstood, parse, room_type_of
from hsm.planner.rules import RulePlanner

P = RulePlanner()


def _amounts(text: str) -> dict[str, int]:
    out: dict[str, int] = {}
    for o in parse(text).objects:
        out[o.name] = out.get(o.name, 0) + o.amount
    return out


def _rels(text: str) -> set[tuple[str, str, str | None]]:
    plan = parse(text)
    name = {o.id: o.name for o in plan.objects}
    return {(name[r.subject], r.relation, name.get(r.target)) for r in plan.relations}


@pytest.mark.parametrize("text, expected", [
    ("A bedroom with two nightstands.", {"nightstand": 2}),
    ("A living room with a pair of armchairs.", {"armchair": 2}),
    ("A desk with a few books on it.", {"desk": 1, "book": 3}),
    ("A dining room with six chairs and a table.", {"chair": 6, "dining_table": 1}),
    ("A shelf unit with a stack of five plates.", {"bookshelf": 1, "plate": 5}),
    ("An office with 3 desks and 12 office chairs.", {"desk": 3, "office_chair": 12}),
    ("A den with a couch and two bookcases.", {"sofa": 1, "bookshelf": 2}),
    ("A table with three chairs on each long side.", {"table": 1, "chair": 6}),
    ("A bed with nightstands on either side.", {"bed": 1, "nightstand": 2}),
    ("A kitchen island with four bar stools, each with a cushion on it.", {"kitchen_island": 1, "bar_stool": 4,
                                                                         "pillow": 4}),
    ("Two desks, each desk with a monitor and a keyboard.", {"desk": 2, "monitor": 2, "keyboard": 2}),
])
def test_counts_plurals_and_synonyms(text, expected):
    assert _amounts(text) == expected


def test_counts_after_each_seat_follow_the_seating():
    a = _amounts("A dining table with four chairs around it. Each seat has a plate with a fork and a knife.")
    assert a["plate"] == 4 and a["fork"] == 4 and a["knife"] == 4


def test_second_mention_refers_to_the_first():
    plan = parse("A bedroom with a bed and a lamp. A rug lies under the bed.")
    assert [o.name for o in plan.objects].count("bed") == 1


@pytest.mark.parametrize("text, name, attrs", [
    ("A room with a large round wooden table.", "table", {"large", "round", "wooden"}),
    ("A room with a blue velvet sofa.", "sofa", {"blue", "velvet"}),
    ("A room with a sofa in grey linen.", "sofa", {"grey", "linen"}),
    ("A room with a king-size bed.", "bed", {"king-size"}),
    ("A room with a modern minimalist desk.", "desk", {"modern", "minimalist"}),
    ("A room with a bookshelf with four shelves.", "bookshelf", {"four-shelf"}),
    ("A room with a three-seat leather sofa.", "sofa", {"three-seat", "leather"}),
])
def test_attributes(text, name, attrs):
    objs = {o.name: o for o in parse(text).objects}
    assert attrs <= set(objs[name].attributes)


def test_size_words_change_default_dimensions():
    small = parse("a small desk").objects[0].dimensions
    large = parse("a large desk").objects[0].dimensions
    plain = parse("a desk").objects[0].dimensions
    assert small[0] < plain[0] < large[0]
    assert parse("a desk 1.8 m wide").objects[0].dimensions[0] == pytest.approx(1.8)
    tall = parse("a tall bookshelf").objects[0].dimensions
    assert tall[1] > parse("a bookshelf").objects[0].dimensions[1]


@pytest.mark.parametrize("text, rel", [
    ("A chair in front of the desk.", ("chair", "in_front_of", "desk")),
    ("A sofa facing the tv stand.", ("sofa", "face_to", "tv_stand")),
    ("A dresser opposite the bed.", ("dresser", "face_to", "bed")),
    ("A nightstand next to the bed.", ("nightstand", "next_to", "bed")),
    ("An armchair beside the sofa.", ("armchair", "next_to", "sofa")),
    ("A plant behind the sofa.", ("plant", "behind", "sofa")),
    ("Four chairs around a round table.", ("chair", "surround", "table")),
    ("A table surrounded by four chairs.", ("chair", "surround", "table")),
    ("A bed flanked by two nightstands.", ("nightstand", "on_each_side", "bed")),
    ("Two lamps on each side of the sofa.", ("floor_lamp", "on_each_side", "sofa")),
    ("An armchair to the left of the sofa.", ("armchair", "left_of", "sofa")),
    ("A floor lamp to the right of the armchair.", ("floor_lamp", "right_of", "armchair")),
    ("A rug under the coffee table.", ("rug", "under", "coffee_table")),
    ("A painting above the sofa.", ("painting", "above", "sofa")),
    ("A vase on top of the dresser.", ("vase", "on_top", "dresser")),
    ("A book on the nightstand.", ("book", "on_top", "nightstand")),
    ("A sink with a mirror above it.", ("mirror", "above", "sink")),
    ("A sofa against the wall.", ("sofa", "against_wall", None)),
    ("A clock mounted on the wall.", ("clock", "on_wall", None)),
    ("A desk in the corner.", ("desk", "corner_of_room", None)),
    ("A rug in the middle of the room.", ("rug", "middle_of_room", None)),
    ("A desk by the window.", ("desk", "next_to_window", None)),
    ("An armchair under the window.", ("armchair", "next_to_window", None)),
    ("A coat rack near the door.", ("coat_rack", "next_to_door", None)),
    ("A chandelier hanging from the ceiling.", ("chandelier", "hang_from_ceiling", None)),
])
def test_explicit_relations(text, rel):
    assert rel in _rels(text)


def test_between_gives_two_targets():
    plan = parse("A sofa facing a TV stand, with a coffee table between them.")
    mid = [r for r in plan.relations if r.relation == "between"]
    names = {o.id: o.name for o in plan.objects}
    assert len(mid) == 1 and names[mid[0].subject] == "coffee_table"
    assert {names[mid[0].target], names[mid[0].extra_target]} == {"sofa", "tv_stand"}


def test_small_objects_get_the_furniture_they_sit_on():
    plan = parse("A coffee table in front of the sofa with a vase and two magazines on it, "
                 "and a nightstand next to the bed holding a lamp.")
    by = {o.name: o for o in plan.objects}
    assert by["vase"].parent == by["coffee_table"].id
    assert by["magazine"].parent == by["coffee_table"].id and by["magazine"].amount == 2  # a magazine is no book
    assert by["table_lamp"].parent == by["nightstand"].id
    for o in plan.objects:
        if o.kind == "small":
            assert any(r.subject == o.id and r.relation == "on_top" and r.target == o.parent for r in plan.relations)


def test_unknown_nouns_are_kept_not_dropped():
    plan = parse("A music room with a harp next to the window and a metronome on the piano.")
    by = {o.name: o for o in plan.objects}
    assert by["harp"].kind == "floor"
    assert by["metronome"].kind == "small" and by["metronome"].parent == by["piano"].id


def test_context_picks_wall_or_floor_variants():
    kinds = {o.name: o.kind for o in parse("A shelf on the wall holding books, a lamp beside the sofa.").objects}
    assert kinds["wall_shelf"] == "wall" and kinds["floor_lamp"] == "floor"
    assert {o.name for o in parse("A lamp on the desk.").objects} == {"table_lamp", "desk"}


def test_kinds_follow_the_category():
    by = {o.name: o.kind for o in parse("A room with a sofa, a painting, a pendant light and a cup.").objects}
    assert by == {"sofa": "floor", "painting": "wall", "pendant_light": "ceiling", "cup": "small"}


@pytest.mark.parametrize("text, room", [
    ("A cozy bedroom with a bed.", "bedroom"), ("A kids bedroom with bunk beds.", "kids room"),
    ("An open kitchen and dining area.", "kitchen"), ("A home office.", "office"),
    ("A reading nook with an armchair.", "den"), ("A basement home gym.", "gym"),
    ("A music room with a piano.", "music room"), ("A sofa and a lamp.", "living room"),
])
def test_room_type(text, room):
    assert room_type_of(text) == room
    assert P.room_type(S.RoomTypeRequest(text=text)).room_type == room


def test_plan_is_deterministic_and_valid():
    text = "A dining room with a round table, six chairs around it, a chandelier above the table and plates on it."
    a, b = parse(text), parse(text)
    assert json.dumps(a.plan_json()) == json.dumps(b.plan_json())
    S.RequirementPlan.model_validate(a.model_dump())


# --- room -------------------------------------------------------------------------------------

def test_room_fits_the_furniture_and_is_clockwise():
    text = "A living room with a sectional sofa, two armchairs, a coffee table, a tv stand and a bookshelf."
    plan = P.decompose(text)
    room = P.room_boundary(text, plan, seed=0)
    poly = Polygon(room.vertices)
    foot = sum(o.dimensions[0] * o.dimensions[2] * o.amount for o in plan.objects if o.kind == "floor")
    assert poly.area >= 2.5 * foot
    assert room.vertices[0] == (0.0, 0.0)
    longest = max(max(o.dimensions[0], o.dimensions[2]) for o in plan.objects if o.kind == "floor")
    minx, minz, maxx, maxz = poly.bounds
    assert max(maxx - minx, maxz - minz) >= longest
    assert len(room.doors) == 1 and room.doors[0].width > 0


def test_explicit_room_size_is_used():
    plan = P.decompose("A 4 by 5 m bedroom with a bed.")
    prop = P.propose_room(S.RoomBoundaryRequest(text="A 4 by 5 m bedroom with a bed.", room_type="bedroom", plan=plan))
    xs = [v[0] for v in prop.room_vertices]
    zs = [v[1] for v in prop.room_vertices]
    assert sorted([max(xs) - min(xs), max(zs) - min(zs)]) == [4.0, 5.0]


def test_l_shaped_room():
    text = "An L-shaped living room with a sofa."
    prop = P.propose_room(S.RoomBoundaryRequest(text=text, room_type="living room", plan=P.decompose(text)))
    assert len(prop.room_vertices) == 6


# --- motifs -------------------------------------------------------------------------------------

def _group(text: str) -> dict[frozenset, str]:
    plan = P.decompose(text)
    floor = [o for o in plan.objects if o.kind == "floor"]
    req = S.MotifGroupingRequest(text=text, room_type=plan.room_type, objects=floor, relations=plan.relations)
    g = P.group_motifs(req)
    S.check_response(req, g)
    names = {o.id: o.name for o in floor}
    return {frozenset(names[f.id] for f in a.furniture): a.motif_type for a in g.arrangements}


def test_phrases_map_to_motifs():
    assert _group("Chairs around a round table.")[frozenset({"chair", "table"})] == "surround"
    assert _group("A bed with nightstands on each side of the bed.")[frozenset({"bed", "nightstand"})] == "bed_setup"
    assert _group("A desk with a chair in front of it.")[frozenset({"desk", "chair"})] in ("face_to_face",
                                                                                         "in_front_of")
    g = _group("A dining table with six chairs around it and a rug under the table.")
    assert g[frozenset({"rug"})] == "single"  # rugs are a motif of their own
    h = P.motif_hierarchy(S.MotifHierarchyRequest(description="a stack of books",
                                                  objects=[S.MotifObject(name="book", amount=4)]))
    assert h.primary.motif_type == "stack"


def test_motif_hierarchy_keeps_counts():
    req = S.MotifHierarchyRequest(description="a plate with a fork on the left and a knife on the right, and a glass",
                                  objects=[S.MotifObject(name="plate"), S.MotifObject(name="fork"),
                                           S.MotifObject(name="knife"), S.MotifObject(name="glass")])
    h = P.motif_hierarchy(req)
    S.check_response(req, h)
    assert h.composition.object_counts() == {"plate": 1, "fork": 1, "knife": 1, "glass": 1}


def test_motif_call_is_typed_arguments():
    call = P.motif_call(S.MotifCallRequest(motif_type="stack", description="a stack of 3 books",
                                           objects=[S.MotifObject(name="book", amount=3, dimensions=(0.15, 0.03, 0.22))]))
    assert call.arguments["count"] == 3 and call.arguments["spacing"] == pytest.approx(0.03)


def test_layout_aligns_wall_motifs_to_walls_inside_the_room():
    room = P.room_boundary("a bedroom", P.decompose("a bedroom with a bed"), 0)
    motifs = [S.MotifBox(id="bed", extents=(2.6, 1.0, 2.1), against_wall=True),
              S.MotifBox(id="wardrobe", extents=(1.2, 2.0, 0.6), against_wall=True),
              S.MotifBox(id="rug", extents=(2.0, 0.01, 1.4), ignore_collision=True)]
    door = room.walls()[room.doors[0].wall].point_at(room.doors[0].position)
    req = S.PlacementRequest(room_type="bedroom", room_vertices=room.vertices, door_location=tuple(door),
                             motifs=motifs)
    res = P.place_motifs(req)
    S.check_response(req, res)
    poly = Polygon(room.vertices)
    by = {p.id: p for p in res.positions}
    for m in motifs:
        p = by[m.id]
        assert poly.contains(Point(p.position))
        if m.against_wall:
            w = room.walls()[p.wall_alignment_id]
            dist = float((np.asarray(p.position) - w.start) @ w.inward)
            assert dist == pytest.approx(m.extents[2] / 2 + 0.01, abs=1e-3)
            assert p.rotation == pytest.approx(w.facing_yaw % 360, abs=1e-3)
    assert by["rug"].ignore_collision and not by["rug"].wall_alignment


def test_extra_objects_come_from_room_priors_and_skip_existing():
    res = P.extra_objects(S.ExtraObjectsRequest(room_type="bedroom", existing=["bed", "nightstand"], occupancy=0.1))
    names = [o.name for o in res.objects]
    assert 1 <= len(names) <= 3 and "bed" not in names and "nightstand" not in names
    assert P.extra_objects(S.ExtraObjectsRequest(room_type="bedroom", occupancy=0.5)).objects.__len__() == 1


# --- small objects -------------------------------------------------------------------------------

def test_small_hosts_distribution_and_placement():
    furn = [S.FurnitureInfo(id=0, name="nightstand", dimensions=(0.5, 0.55, 0.4)),
            S.FurnitureInfo(id=1, name="sofa", dimensions=(2.1, 0.85, 0.9), has_surface=False),
            S.FurnitureInfo(id=2, name="bookshelf", dimensions=(0.9, 1.8, 0.32))]
    hosts = P.small_hosts(S.SmallHostsRequest(room_type="bedroom", furniture=furn, planned={2: ["book"]}))
    assert {h.id for h in hosts.hosts} == {0, 2}
    surfaces = [S.SurfaceInfo(layer=k, surface=0, height=1.8 - 0.4 * k, space_above=0.35, width=0.86, depth=0.3)
                for k in range(4)]
    books = S.ObjectRequirement(id=5, name="book", kind="small", amount=10, dimensions=(0.15, 0.22, 0.03))
    lamp = S.ObjectRequirement(id=6, name="table_lamp", kind="small", amount=1, dimensions=(0.3, 0.5, 0.3))
    req = S.SmallDistributionRequest(furniture=furn[2], surfaces=surfaces, objects=[books, lamp])
    dist = P.distribute_small(req)
    S.check_response(req, dist)
    assert sum(a.amount for a in dist.assignments if a.object_id == 5) == 10
    assert len({a.layer for a in dist.assignments if a.object_id == 5}) == 4  # books spread over the layers
    preq = S.SmallPlacementRequest(furniture=furn[0], surface=surfaces[0],
                                   motifs=[S.MotifBox(id="a", extents=(0.2, 0.3, 0.2)),
                                           S.MotifBox(id="b", extents=(0.1, 0.1, 0.1))])
    S.check_response(preq, P.place_small(preq))


def test_validate_motif_says_it_did_not_look():
    v = P.validate_motif(S.MotifValidationRequest(description="x"))
    assert v.valid and not v.checked and v.reason


def test_get_planner_default_is_rules():
    assert get_planner().name == "rules"


def test_capped_counts_and_empty_plans_are_reported():
    plan = parse("A hall with 5000 chairs.")
    assert plan.objects[0].amount == S.MAX_AMOUNT
    assert any("5000 requested, capped at 200" in n for n in plan.notes)
    with pytest.raises(NotUnderstood, match="names no object and no room type"):
        parse("A quiet and calm place.")
    assert parse("A bedroom.").notes == ["no objects recognised in the description"]


from hypothesis import given, settings, strategies as st  # noqa: E402

_WORDS = ["a", "an", "the", "two", "three", "few", "pair", "of", "stack", "with", "and", "on", "each", "side",
          "next", "to", "in", "front", "between", "them", "it", "around", "against", "wall", "corner", "window",
          "bed", "nightstands", "table", "chairs", "sofa", "lamp", "books", "desk", "rug", "under", "above",
          "mirror", "painting", "ceiling", "fan", "harp", "blue", "wooden", "large", ",", ".", "holding", "filled",
          "flanked", "by", "surrounded", "room", "bedroom", "left", "right", "of", "middle", "100", "0", "tray",
          "candles", "without", "no", "which", "there", "is", "behind", "across", "from", "its", "each other",
          "separated", "half", "dozen", "along", "side by side", "lamp", "shelf", "hanging", "over"]


@settings(max_examples=400, deadline=None, derandomize=True)
@given(st.lists(st.sampled_from(_WORDS), min_size=1, max_size=40))
def test_grammar_never_crashes_and_plans_are_valid(words):
    text = " ".join(words)
    try:
        plan = parse(text)
    except NotUnderstood:
        return  # a clean "error:" for text that names nothing
    S.RequirementPlan.model_validate(plan.model_dump())
    assert parse(text) == plan  # deterministic
    for o in plan.objects:
        if o.kind == "small" and o.parent is not None:
            assert any(r.subject == o.id and r.relation == "on_top" and r.target == o.parent for r in plan.relations)
        if o.kind != "small":
            assert o.parent is None


def test_bare_plurals_in_lists_are_objects():
    names = {o.name: o for o in parse("A gym with a treadmill, dumbbells on a rack, and fairy lights on the wall.").objects}
    assert names["dumbbell"].kind == "small" and names["dumbbell"].parent == names["shelving_unit"].id
    assert names["fairy_light"].kind == "wall"
    assert "natural_light" not in {o.name for o in parse("A room with lots of natural light and a sofa.").objects}


def test_layout_puts_facing_wall_motifs_on_opposite_walls_and_centres_them():
    verts = [(0.0, 0.0), (0.0, 4.0), (5.0, 4.0), (5.0, 0.0)]
    motifs = [S.MotifBox(id="sofa", extents=(2.2, 0.9, 0.9), against_wall=True),
              S.MotifBox(id="tv", extents=(1.6, 0.5, 0.45), against_wall=True, facing="sofa")]
    req = S.PlacementRequest(room_type="living room", room_vertices=verts, door_location=(4.1, 0.0), motifs=motifs)
    res = {p.id: p for p in P.place_motifs(req).positions}
    from hsm.room import Room

    walls = Room(vertices=verts).walls()
    n_sofa = walls[res["sofa"].wall_alignment_id].inward
    n_tv = walls[res["tv"].wall_alignment_id].inward
    assert float(n_sofa @ n_tv) == pytest.approx(-1.0)
    sofa_wall = walls[res["sofa"].wall_alignment_id]
    u = float((np.asarray(res["sofa"].position) - sofa_wall.start) @ sofa_wall.direction)
    assert u == pytest.approx(sofa_wall.length / 2)


def test_both_backends_implement_the_protocol():
    from hsm.planner import Planner
    from hsm.planner.vlm import VLMConfig, VLMPlanner

    assert isinstance(P, Planner)
    assert isinstance(VLMPlanner(VLMConfig(base_url="http://127.0.0.1:9/v1", model="m")), Planner)


@pytest.mark.parametrize("text, rel", [
    ("A desk in front of the window. Behind it is a leather chair.", ("chair", "behind", "desk")),
    ("A twin bed against the wall, with a small nightstand to its right.", ("nightstand", "right_of", "bed")),
    ("Two sofas face each other.", ("sofa", "face_to", "sofa")),
    ("Two stools at the counter.", ("stool", "next_to", "counter")),
    ("Bookshelves line the walls.", ("bookshelf", "against_wall", None)),
    ("Three beanbags in a semicircle around a low table with snacks on it.", ("bean_bag", "surround", "table")),
    ("Three beanbags in a semicircle around a low table with snacks on it.", ("snack", "on_top", "table")),
])
def test_more_phrasings(text, rel):
    assert rel in _rels(text)


def test_with_x_in_the_middle_of_a_group():
    plan = parse("Two sofas face each other with a coffee table in the middle.")
    by = {o.name: o for o in plan.objects}
    assert by["coffee_table"].amount == 1  # "each other" is not "each"
    assert any(r.relation == "between" and r.subject == by["coffee_table"].id and r.target == by["sofa"].id
               for r in plan.relations)


@pytest.mark.parametrize("text, rel", [
    ("A bed. Across from the bed is a dresser.", ("dresser", "face_to", "bed")),
    ("In the center, there's a kitchen island.", ("kitchen_island", "middle_of_room", None)),
    ("A TV console on which sits a flat-screen TV, facing a sofa.", ("tv", "on_top", "tv_stand")),
    ("A fridge, an oven, and a dishwasher, all lined up along one wall.", ("oven", "against_wall", None)),
    ("A fridge, an oven, and a dishwasher, all lined up along one wall.", ("refrigerator", "against_wall", None)),
])
def test_inverted_and_relative_clauses(text, rel):
    assert rel in _rels(text)


def test_parts_of_furniture_are_not_objects():
    assert {o.name for o in parse("A bed with a wooden headboard, flanked by two nightstands.").objects} == \
        {"bed", "nightstand"}


@pytest.mark.parametrize("text, rel", [
    ("A bookshelf fills the corner.", ("bookshelf", "corner_of_room", None)),
    ("An island with four stools along one side.", ("stool", "side_of", "kitchen_island")),
])
def test_side_and_corner_phrasings(text, rel):
    assert rel in _rels(text)


def test_separated_by_is_between_a_pair():
    plan = parse("Two twin beds separated by a nightstand.")
    by = {o.name: o.id for o in plan.objects}
    assert any(r.subject == by["nightstand"] and r.relation == "between" and r.target == by["bed"]
               and r.extra_target == by["bed"] for r in plan.relations)


def test_negation_half_dozen_and_unsupported_lamps():
    plan = parse("A living room without a TV, with a sofa and half a dozen cushions on it.")
    assert {o.name: o.amount for o in plan.objects} == {"sofa": 1, "pillow": 6}
    assert any("no tv" in n for n in plan.notes)
    assert {o.name: o.kind for o in parse("Add 3 plants, 2 lamps and 1 rug.").objects} == \
        {"plant": "floor", "floor_lamp": "floor", "rug": "floor"}


def test_a_parser_bug_surfaces(monkeypatch):
    from hsm.planner import rules

    def broken(text):
        raise IndexError("list index out of range")

    monkeypatch.setattr(rules, "parse", broken)
    with pytest.raises(IndexError):  # a programming error is a crash, never a report entry
        RulePlanner().decompose("a bed")


def test_of_phrases_put_contents_on_containers():
    by = {o.name: o for o in parse("A coffee table with a tray of candles on it.").objects}
    assert by["candle"].parent == by["tray"].id and by["tray"].parent == by["coffee_table"].id
    assert {o.name for o in parse("A printer on a small cabinet, next to a bookcase.").objects} == \
        {"printer", "cabinet", "bookshelf"}


def test_layout_places_a_motif_in_front_of_its_anchor():
    verts = [(0.0, 0.0), (0.0, 4.0), (5.0, 4.0), (5.0, 0.0)]
    motifs = [S.MotifBox(id="table", extents=(1.1, 0.45, 0.6), in_front_of="sofa"),
              S.MotifBox(id="sofa", extents=(2.2, 0.9, 0.9), against_wall=True)]
    req = S.PlacementRequest(room_type="living room", room_vertices=verts, door_location=(4.1, 0.0), motifs=motifs)
    res = {p.id: p for p in P.place_motifs(req).positions}
    from hsm.conventions import front_vector

    sofa, table = res["sofa"], res["table"]
    f = front_vector(sofa.rotation)
    expected = np.asarray(sofa.position) + np.array([f[0], f[2]]) * (0.45 + 0.45 + 0.3)
    assert np.allclose(table.position, expected, atol=1e-3) and table.rotation == pytest.approx(sofa.rotation)
    with pytest.raises(ValueError, match="unknown motif 'nope'"):
        S.PlacementRequest(room_type="x", room_vertices=verts, motifs=[S.MotifBox(id="a", extents=(1, 1, 1),
                                                                                  facing="nope")])


def test_plan_to_layout_end_to_end():
    from hsm.planner.rules import motif_boxes

    text = ("A living room with a sofa against the wall facing a TV stand, a coffee table in front of the sofa "
            "and a rug under the coffee table.")
    plan = P.decompose(text)
    room = P.room_boundary(text, plan, 0)
    floor = [o for o in plan.objects if o.kind == "floor"]
    grouping = P.group_motifs(S.MotifGroupingRequest(text=text, room_type=plan.room_type, objects=floor,
                                                     relations=plan.relations))
    boxes = motif_boxes(plan, grouping)
    by_objects = {tuple(b.objects): b for b in boxes}
    assert by_objects[("rug",)].ignore_collision and not by_objects[("rug",)].against_wall
    door = room.walls()[room.doors[0].wall].point_at(room.doors[0].position)
    req = S.PlacementRequest(room_type=plan.room_type, room_vertices=room.vertices, door_location=tuple(door),
                             motifs=boxes)
    res = P.place_motifs(req)
    S.check_response(req, res)
    poly = Polygon(room.vertices)
    assert all(poly.contains(Point(p.position)) for p in res.positions)
    rug = by_objects[("rug",)]
    assert rug.under is not None and "coffee_table" in {n for b in boxes if b.id == rug.under for n in b.objects}
    pos = {p.id: p for p in res.positions}
    assert pos[rug.id].position == pos[rug.under].position and pos[rug.id].ignore_collision
    sofa_box = next(b for b in boxes if "sofa" in b.objects)
    assert sofa_box.facing is not None and "tv_stand" in next(b for b in boxes if b.id == sofa_box.facing).objects


def test_a_table_with_six_chairs_is_surrounded():
    from hsm.planner.rules import RulePlanner

    planner = RulePlanner()
    plan = planner.decompose("A dining room with a dining table with six chairs")
    from hsm.planner.schema import MotifGroupingRequest

    floor = [o for o in plan.objects if o.kind == "floor"]
    grouping = planner.group_motifs(MotifGroupingRequest(text="", room_type=plan.room_type, region="floor",
                                                         objects=floor, relations=plan.relations))
    chairs = next(a for a in grouping.arrangements if any(plan.by_id(f.id).name == "chair" for f in a.furniture))
    assert chairs.motif_type in ("surround", "rectangular_perimeter")

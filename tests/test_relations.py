"""hsm.relations: the vocabulary, the side convention, the exact box geometry, and one definition for all users."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon

from hsm import relations as R
from hsm.conventions import front_vector
from hsm.relations import Boxes, Rel, Side
from hsm.relations import names as V
from hsm.relations.geometry import clipped_area, face_deviation, footprint_gap, region_share, surface_distance

UP = np.array([0.0, 1.0, 0.0])


# --- vocabulary --------------------------------------------------------------------------------------------

def test_every_relation_has_one_entry_and_phrases_name_one_relation():
    assert {i.name for i in (R.info(r) for r in Rel)} == set(Rel)
    vocab = R.vocabulary()
    assert len(vocab) > 250
    lengths = [len(p) for p in vocab]
    assert lengths == sorted(lengths, reverse=True)  # longest first
    for phrase in ("on", "in", "near", "next to", "beside", "left of", "to the right of", "in front of", "behind",
                   "facing", "across from", "above", "under", "between", "around", "on each side of",
                   "in the middle of", "in the corner", "against the wall", "on the wall", "hanging from the ceiling",
                   "by the window", "next to the door", "centred", "surrounded by", "within"):
        assert phrase in vocab, phrase


@pytest.mark.parametrize("text, expected", [
    ("a nightstand to the left of the bed", [("to the left of", Rel.LEFT_OF)]),
    ("a desk next to the window", [("next to the window", Rel.NEXT_TO_WINDOW)]),
    ("a desk next to a bed", [("next to", Rel.NEXT_TO)]),
    ("a bed flanked by two nightstands", [("flanked by", Rel.ON_EACH_SIDE)]),
    ("a rug in the middle of the room", [("in the middle of the room", Rel.MIDDLE_OF_ROOM)]),
    ("a vase in the middle of the table", [("in the middle of", Rel.MIDDLE_OF)]),
    ("a lamp hanging above the table", [("hanging above", Rel.ABOVE)]),
    ("a TV Across   From the sofa", [("across from", Rel.ACROSS_FROM)]),
])
def test_find_phrases_longest_first(text, expected):
    assert [(m.phrase, m.rel) for m in R.find_phrases(text)] == expected


def test_phrase_directions():
    m = {p.text: p for p in R.phrase_entries()}
    assert m["flanked by"].reversed and not m["flanking"].reversed
    assert m["to the left"].bare and not m["to the left of"].bare
    assert "to the left" not in R.phrases(Rel.LEFT_OF) and "to the left" in R.phrases(Rel.LEFT_OF, bare=True)


def test_parse_name_reads_aliases_in_context():
    assert R.parse_name("Left-Of") == Rel.LEFT_OF and R.parse_name("facing") == Rel.FACE_TO
    assert R.parse_name("on") == Rel.ON_TOP and R.parse_name("on", room=True) == Rel.ON_WALL
    assert R.parse_name("against") == Rel.AGAINST_WALL and R.parse_name("around") == Rel.SURROUND
    with pytest.raises(KeyError):
        R.parse_name("dances_with")
    assert R.room_variant(Rel.NEXT_TO, "window") == Rel.NEXT_TO_WINDOW


def test_the_vocabulary_file_is_validated(monkeypatch):
    good = V._read_file()
    bad = {"relations": {**good["relations"], "left_of": {**good["relations"]["left_of"], "inverse": "behind"}}}
    monkeypatch.setattr(V, "_read_file", lambda: bad)
    V._load.cache_clear()
    try:
        with pytest.raises(V.VocabularyError, match="inverse"):
            V.info(Rel.LEFT_OF)
        clash = {"relations": {**good["relations"],
                               "near": {**good["relations"]["near"], "phrases": ["next to"]}}}
        monkeypatch.setattr(V, "_read_file", lambda: clash)
        V._load.cache_clear()
        with pytest.raises(V.VocabularyError, match="names both"):
            V.vocabulary()
    finally:
        monkeypatch.undo()
        V._load.cache_clear()
    assert R.info(Rel.LEFT_OF).inverse == Rel.RIGHT_OF


# --- the side convention -----------------------------------------------------------------------------------

@pytest.mark.parametrize("yaw", [0.0, 90.0, 180.0, -90.0, 33.0])
def test_left_is_the_left_hand_of_someone_facing_the_front(yaw):
    viewer_facing = -front_vector(yaw)
    viewer_left = np.cross(UP, viewer_facing)
    assert np.allclose(R.world_side_vector(Side.LEFT, yaw), viewer_left)
    assert np.allclose(R.world_side_vector(Side.RIGHT, yaw), -viewer_left)
    assert np.allclose(R.world_side_vector(Side.FRONT, yaw), front_vector(yaw))
    assert np.allclose(R.side_vector(Side.LEFT), [-1.0, 0.0, 0.0]) and R.opposite(Side.LEFT) == Side.RIGHT
    for side in R.HORIZONTAL:  # an object standing at a side and turned by side_facing_yaw faces the reference
        assert np.allclose(front_vector(R.side_facing_yaw(side)), -R.side_vector(side))


# --- exact geometry ----------------------------------------------------------------------------------------

def _rects(rng, n):
    return Boxes.of(rng.uniform(-2, 2, n), rng.uniform(-2, 2, n), rng.uniform(-180, 180, n),
                    rng.uniform(0.05, 1.0, n), rng.uniform(0.05, 1.0, n))


def _poly(b: Boxes, k: int) -> Polygon:
    x, z = b.corners_xz()
    return Polygon(np.stack([x[k], z[k]], axis=1))


def test_clipped_area_and_gap_match_shapely():
    rng = np.random.default_rng(3)
    a, b = _rects(rng, 300), _rects(rng, 300)
    x, z = a.corners_xz()
    u0, u1, v0, v1 = -0.7, 0.4, -np.inf, 0.9
    area = clipped_area(x, z, u0, u1, v0, v1)
    region = shapely.box(u0, -1e6, u1, v1)
    ref = np.array([_poly(a, k).intersection(region).area for k in range(300)])
    assert np.allclose(area, ref, atol=1e-9)
    gap = footprint_gap(a, b)
    assert np.allclose(gap, [_poly(a, k).distance(_poly(b, k)) for k in range(300)], atol=1e-9)


def test_aligned_fast_path_equals_clipping():
    rng = np.random.default_rng(5)
    ref = Boxes.of(0.3, -0.2, 90.0, 0.8, 0.5)
    subj = Boxes.of(rng.uniform(-2, 2, 200), rng.uniform(-2, 2, 200), rng.choice([0, 90, 180, -90, 270], 200) * 1.0,
                    rng.uniform(0.1, 0.6, 200), rng.uniform(0.1, 0.6, 200))
    fast = region_share(subj, ref, (-np.inf, -0.8), (-0.6, 0.6))
    turned = Boxes.of(subj.cx, subj.cz, subj.yaw + 1e-5, subj.hx, subj.hz)  # forces the clipping path
    assert np.allclose(fast, region_share(turned, ref, (-np.inf, -0.8), (-0.6, 0.6)), atol=1e-4)


def test_surface_distance_like_sceneeval():
    big = Boxes.of(0, 0, 0, 1.0, 1.0, 1.0, 1.0)
    inside = Boxes.of(0.5, 0, 0, 0.2, 0.2, 1.0, 0.2)            # 0.3 m from the +X face
    apart = Boxes.of(2.5, 0, 0, 0.2, 0.2, 1.0, 0.2)             # 1.3 m beyond it
    across = Boxes.of(1.0, 0, 0, 0.2, 0.2, 1.0, 0.2)            # straddles it
    assert surface_distance(inside, big)[0] == pytest.approx(0.3)
    assert surface_distance(apart, big)[0] == pytest.approx(1.3) == surface_distance(big, apart)[0]
    assert surface_distance(across, big)[0] == 0.0
    above = Boxes.of(0, 0, 0, 0.2, 0.2, 2.5, 0.2)               # 0.3 m above the top
    assert surface_distance(above, big)[0] == pytest.approx(0.3)


def test_face_deviation():
    desk = Boxes.of(0, 0, 0, 0.6, 0.3, 0.37, 0.37)
    chair = Boxes.of(0, 1.0, 180.0, 0.25, 0.25, 0.45, 0.45)     # in front, facing the desk
    away = Boxes.of(0, 1.0, 0.0, 0.25, 0.25, 0.45, 0.45)
    high = Boxes.of(0, 1.0, 180.0, 0.25, 0.25, 2.0, 0.2)        # facing it, but above it: horizontal rays miss
    assert face_deviation(chair, desk)[0] == pytest.approx(0.0, abs=1e-9)
    assert np.isinf(face_deviation(away, desk)[0]) and np.isinf(face_deviation(high, desk)[0])
    assert R.holds(Rel.FACE_TO, chair, desk)[0] and not R.holds(Rel.FACE_TO, away, desk)[0]
    assert R.holds(Rel.FACE_TO, chair.footprint_only(), high.footprint_only())[0]  # footprints: heights ignored


def test_scores_broadcast_over_candidates():
    rng = np.random.default_rng(11)
    ref = Boxes.of(0.0, 0.0, 30.0, 0.8, 1.0)
    cand = _rects(rng, 60)
    for rel in (Rel.LEFT_OF, Rel.RIGHT_OF, Rel.IN_FRONT_OF, Rel.BEHIND, Rel.NEXT_TO, Rel.NEAR, Rel.FACE_TO,
                Rel.SIDE_OF, Rel.MIDDLE_OF, Rel.SURROUND):
        many = R.score(rel, cand, ref)
        one = [R.score(rel, Boxes.of(cand.cx[k], cand.cz[k], cand.yaw[k], cand.hx[k], cand.hz[k]), ref)[0]
               for k in range(60)]
        assert np.allclose(many, one), rel
        assert ((0 <= many) & (many <= 1)).all()


# --- one definition: motif programs and the solver satisfy what the evaluator checks -----------------------

def _leaf_boxes(call: str):
    from hsm.motifs.build import Builder, ObjectSpec
    from hsm.motifs.calls import parse_call

    parsed = parse_call(call)
    labels = sorted({a for a in call.split('"')[1::2] if a not in ("left", "right", "back", "center", "front")})
    arr = Builder({k: ObjectSpec(k, None, k, ()) for k in labels}).build(parsed)
    out = []
    for leaf, m in arr.world_leaves():
        b = leaf.mesh.bounds
        yaw = float(np.degrees(np.arctan2(m[0, 2], m[2, 2])))
        out.append((leaf.label, Boxes.from_bounds(m[:3, 3], yaw, b[0], b[1])))
    return out


@pytest.mark.parametrize("call, rel, subject, ref", [
    ('left_of(primary="plate", secondary="fork")', Rel.LEFT_OF, 1, 0),
    ('next_to(primary="sofa", secondary="bookshelf", side="left")', Rel.LEFT_OF, 1, 0),
    ('next_to(primary="sofa", secondary="bookshelf", side="right")', Rel.RIGHT_OF, 1, 0),
    ('on_each_side(primary="plate", secondary="fork", tertiary="knife")', Rel.LEFT_OF, 1, 0),
    ('on_each_side(primary="plate", secondary="fork", tertiary="knife")', Rel.RIGHT_OF, 2, 0),
    ('bed_setup(bed="bed", side="nightstand", count=1, which="left")', Rel.LEFT_OF, 1, 0),
    ('bed_setup(bed="bed", side="nightstand", count=1, which="right")', Rel.RIGHT_OF, 1, 0),
    ('in_front_of(primary="monitor", secondary="keyboard")', Rel.IN_FRONT_OF, 1, 0),
])
def test_motif_programs_place_what_the_evaluator_checks(call, rel, subject, ref):
    leaves = _leaf_boxes(call)
    assert R.holds(rel, leaves[subject][1], leaves[ref][1])[0]
    assert not R.holds(R.info(rel).inverse or Rel.BEHIND, leaves[subject][1], leaves[ref][1])[0]


def test_rectangular_perimeter_per_side_left_is_minus_x():
    leaves = _leaf_boxes('rectangular_perimeter(center="dining table", item="dining chair", count=2, '
                         'per_side=[0, 0, 1, 1])')
    table, left, right = leaves[0][1], leaves[1][1], leaves[2][1]
    assert left.cx[0] < table.cx[0] < right.cx[0]
    assert R.holds(Rel.LEFT_OF, left, table)[0] and R.holds(Rel.RIGHT_OF, right, table)[0]
    assert R.holds(Rel.FACE_TO, left, table)[0] and R.holds(Rel.FACE_TO, right, table)[0]


@pytest.mark.parametrize("kind", [Rel.LEFT_OF, Rel.RIGHT_OF, Rel.IN_FRONT_OF, Rel.NEXT_TO])
def test_solver_satisfies_the_evaluators_definition(kind):
    from hsm.layout.dfs import solve_layout
    from hsm.layout.problems import floor_problem
    from hsm.layout.types import LayoutItem, Relation
    from hsm.room import rectangle_room

    room = rectangle_room(5.0, 4.0)
    items = [LayoutItem("bed", 1.6, 2.1, against_wall=True), LayoutItem("stand", 0.5, 0.4, against_wall=True)]
    if kind == Rel.IN_FRONT_OF:
        items[1] = LayoutItem("stand", 0.5, 0.4)
    res = solve_layout(floor_problem(room, items, relations=[Relation("stand", kind, "bed")]))
    p = {k: v for k, v in res.placements.items()}
    box = {it.id: Boxes.of(p[it.id].x, p[it.id].z, p[it.id].yaw_deg, it.width / 2, it.depth / 2) for it in items}
    assert R.holds(kind, box["stand"], box["bed"])[0]
    assert res.relation_scores[f"stand {kind} bed"] > 0.5

"""Issue 12: counts and arrangements at scale, read from the text and built as a handful of motifs."""

from __future__ import annotations

import numpy as np
import pytest

from hsm.motifs.build import Builder
from hsm.motifs.calls import parse_call
from hsm.pipeline.floor import GROW_MARGIN, GROW_STEP, grow_factor
from hsm.planner.motif_calls import AISLE, SEAT_ROW_GAP, compose_call, grid_layout
from hsm.planner.parse import parse
from hsm.planner.schema import ArrangementSpec, MotifObject
from hsm.relations import Rel


def _amounts(text: str) -> dict[str, int]:
    out: dict[str, int] = {}
    for o in parse(text).objects:
        out[o.name] = out.get(o.name, 0) + o.amount
    return out


@pytest.mark.parametrize(
    "text, want",
    [
        ("A square table with two chairs on each long side and one on each short side.", {"chair": 6}),
        ("A dining room with a table with three chairs on each long side and one at each end.", {"chair": 8}),
        ("A bedroom with a bed and two nightstands on each side of the bed.", {"nightstand": 2}),
        ("A library with six study tables with four chairs each.", {"reading_table": 6, "chair": 24}),
        ("A library with a librarian's desk by the entrance.", {"desk": 1}),
    ],
)
def test_counts_per_side_per_table_and_possessives(text, want):
    got = _amounts(text)
    for name, n in want.items():
        assert got.get(name) == n, got
    assert "librarian" not in got


def test_facing_two_things_faces_both_but_a_new_clause_is_not_faced():
    plan = parse("A lecture hall with 120 seats in 8 rows facing a lectern and a projection screen.")
    ids = {o.name: o.id for o in plan.objects}
    faced = {r.target for r in plan.relations if r.relation == Rel.FACE_TO and r.subject == ids["chair"]}
    assert faced == {ids["lectern"], ids["projector_screen"]}
    plan = parse("A living room with a three-seat sofa facing a TV stand, and a coffee table between them.")
    ids = {o.name: o.id for o in plan.objects}
    faced = {r.target for r in plan.relations if r.relation == Rel.FACE_TO}
    assert faced == {ids["tv_stand"]}


def _xs(call: str) -> np.ndarray:
    arr = Builder(seed=0).build(parse_call(call))
    return np.array([m[0, 3] for _, m in arr.world_leaves()])


def test_rows_of_seats_have_walkable_aisles_between_blocks():
    seats = MotifObject(
        name="chair", amount=120, dimensions=(0.48, 0.9, 0.52), arrangement=ArrangementSpec(kind="grid", rows=8)
    )
    call = compose_call("face_to_face", [seats, MotifObject(name="lectern", amount=1, dimensions=(0.6, 1.2, 0.5))])
    assert call.startswith('in_front_of(primary="lectern", secondary=grid(')
    arr = Builder(seed=0).build(parse_call(call))
    assert arr.count() == 121
    rows, cols, gx, gz, mask, every = grid_layout(
        120, (0.48, 0.9, 0.52), seat=True, spec=ArrangementSpec(kind="grid", rows=8)
    )
    assert (rows, cols, mask, gz) == (8, 15, None, SEAT_ROW_GAP) and every == 8
    grid = call[call.index("grid(") : call.rindex(", gap=")]
    xs = np.unique(np.round(_xs(grid), 6))
    gaps = np.diff(xs) - 0.48
    assert len(xs) == 15 and np.isclose(gaps.max(), AISLE) and np.sum(np.isclose(gaps, AISLE)) == 1
    assert np.allclose(np.delete(gaps, np.argmax(gaps)), gx)


def test_shelving_in_rows_has_an_aisle_before_every_row():
    call = compose_call(
        "grid",
        [
            MotifObject(
                name="gondola_shelving", amount=16, dimensions=(1.2, 1.8, 0.9), arrangement=ArrangementSpec(kind="grid")
            )
        ],
    )
    assert "rows=4, cols=4" in call and f"spacing_z={AISLE}" in call


def test_books_on_a_shelf_stay_a_row():
    call = compose_call("row", [MotifObject(name="book", amount=20, dimensions=(0.03, 0.22, 0.15))])
    assert call.startswith("row(")


def test_a_room_grows_by_what_its_largest_motif_needs():
    bounds = (0.0, 0.0, 10.0, 8.0)
    assert grow_factor(bounds, 2.0, 1.0) == GROW_STEP
    f = grow_factor(bounds, 17.0, 14.0)
    assert f == pytest.approx(max((17.0 + GROW_MARGIN) / 10.0, (14.0 + GROW_MARGIN) / 8.0))
    assert grow_factor(bounds, 6.0, 12.0) == pytest.approx((12.0 + GROW_MARGIN) / 10.0)  # turned


def test_a_square_table_gets_its_six_chairs_around_it():
    import hsm
    from hsm.pipeline import GenerateOptions

    scene = hsm.generate(
        "a square table with two chairs on each long side and one on each short side",
        seed=0,
        options=GenerateOptions(small_objects=False, wall_and_ceiling=False, extra_objects=False),
    )
    table = next(o for o in scene.objects if o.category == "table")
    chairs = [o for o in scene.objects if o.category == "chair"]
    assert len(chairs) == 6 and {c.motif_id for c in chairs} == {table.motif_id}
    # in the table's frame: two on each long side, one on each short side, each facing the table
    inv = np.linalg.inv(table.transform.matrix())
    local = np.array([(inv @ np.array([*c.transform.position, 1.0]))[[0, 2]] for c in chairs])
    w, _, d = table.dimensions
    long_side = np.abs(local[:, 1]) > d / 2
    short_side = np.abs(local[:, 0]) > w / 2
    assert sorted(np.sign(local[long_side, 1])) == [-1, -1, 1, 1]
    assert sorted(np.sign(local[short_side, 0])) == [-1, 1]

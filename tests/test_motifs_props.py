"""Property tests for every motif: counts, no interpenetration, resting contact, facing, conventions, determinism."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from trimesh.collision import CollisionManager

from hsm.conventions import front_vector
from hsm.relations import Side, side_vector
from hsm.motifs import registry
from hsm.motifs.arrangement import Arrangement
from hsm.motifs.build import Builder, estimate_objects
from hsm.motifs.calls import MotifCallError, parse_call
from hsm.motifs.generate import max_penetration
from hsm.motifs.optimize import drop_distance

PROPS = settings(max_examples=10, deadline=None, derandomize=True,
                 suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

SMALL = st.sampled_from(["book", "plate", "bowl", "cup", "box", "towel", "laptop", "tray"])
FLOOR = st.sampled_from(["chair", "armchair", "stool", "nightstand", "plant"])
WALL = st.sampled_from(["painting", "mirror", "clock", "poster"])
GAP = st.floats(min_value=0.0, max_value=0.3, allow_nan=False)


def build(text: str) -> Arrangement:
    call = parse_call(text)
    arr = Builder(seed=0).build(call)
    arr.assign_ids()
    assert arr.count() == estimate_objects(call)  # the pre-build limit check counts exactly
    again = Builder(seed=0).build(parse_call(text))
    again.assign_ids()
    assert poses(again) == poses(arr)  # deterministic, for every motif and every generated call
    return arr


def world(arr: Arrangement):
    out = []
    for leaf, mat in arr.world_leaves():
        m = leaf.mesh.copy()
        m.apply_transform(mat)
        out.append((leaf, mat, m))
    return out


def yaw_of(mat: np.ndarray) -> float:
    return math.degrees(math.atan2(mat[0, 2], mat[2, 2]))


def angle_between(a: np.ndarray, b: np.ndarray) -> float:
    a, b = a[[0, 2]], b[[0, 2]]
    c = float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def check_common(arr: Arrangement, expected: int) -> None:
    assert arr.count() == expected
    assert max_penetration(arr) <= 1e-3
    lo, _ = arr.bounds()
    assert abs(lo[1]) < 1e-9  # pivot: bottom of the bounding box at y = 0


def check_resting(arr: Arrangement) -> None:
    """Every member rests on the member below or on the base plane: free fall under 2 mm (embree rays), and
    a member off the floor is within 2 mm of a member below it (python-fcl distance, an independent check)."""
    items = world(arr)
    for k, (_, _, m) in enumerate(items):
        others = [o for j, (_, _, o) in enumerate(items) if j != k and o.bounds[0, 1] < m.bounds[0, 1] - 1e-6]
        assert drop_distance(m, others) < 2e-3
        if m.bounds[0, 1] > 2e-3:
            mgr = CollisionManager()
            for j, o in enumerate(others):
                mgr.add_object(str(j), o)
            assert mgr.min_distance_single(m) < 2e-3


def poses(arr: Arrangement):
    return [(leaf.object_id, np.round(mat, 9).tolist()) for leaf, mat in arr.world_leaves()]


# --- one property test per motif ---------------------------------------------------------

@PROPS
@given(obj=SMALL, count=st.integers(1, 6))
def test_stack(obj, count):
    arr = build(f'stack(obj="{obj}", count={count})')
    check_common(arr, count)
    check_resting(arr)
    ys = sorted(mat[1, 3] for _, mat in arr.world_leaves())
    assert all(b > a for a, b in zip(ys, ys[1:]))


@PROPS
@given(obj=SMALL, count=st.integers(1, 6), seed=st.integers(0, 1000), yaw=st.floats(0, 90))
def test_pile(obj, count, seed, yaw):
    arr = build(f'pile(obj="{obj}", count={count}, seed={seed}, max_yaw={yaw})')
    check_common(arr, count)
    check_resting(arr)


@PROPS
@given(obj=st.one_of(SMALL, FLOOR), count=st.integers(1, 7), spacing=GAP)
def test_row(obj, count, spacing):
    arr = build(f'row(obj="{obj}", count={count}, spacing={spacing})')
    check_common(arr, count)
    zs = {round(mat[2, 3], 6) for _, mat in arr.world_leaves()}
    assert len(zs) == 1


@PROPS
@given(obj=st.one_of(SMALL, FLOOR), rows=st.integers(1, 4), cols=st.integers(1, 4), gap=GAP)
def test_grid(obj, rows, cols, gap):
    arr = build(f'grid(obj="{obj}", rows={rows}, cols={cols}, spacing_x={gap}, spacing_z={gap})')
    check_common(arr, rows * cols)
    assert len({round(mat[0, 3], 2) for _, mat in arr.world_leaves()}) == cols
    assert len({round(mat[2, 3], 2) for _, mat in arr.world_leaves()}) == rows


def test_grid_mask_counts_hashes():
    arr = build('grid(obj="candle", rows=3, cols=2, mask=["#.", "#.", "##"])')
    check_common(arr, 4)


@PROPS
@given(obj=SMALL, count=st.integers(1, 10))
def test_pyramid(obj, count):
    arr = build(f'pyramid(obj="{obj}", count={count})')
    check_common(arr, count)
    check_resting(arr)
    layers = sorted({round(mat[1, 3], 3) for _, mat in arr.world_leaves()})
    per = [sum(1 for _, mat in arr.world_leaves() if round(mat[1, 3], 3) == y) for y in layers]
    assert all(b < a for a, b in zip(per, per[1:]))


@PROPS
@given(obj=WALL, rows=st.integers(1, 3), cols=st.integers(1, 3), gap=GAP)
def test_wall_grid(obj, rows, cols, gap):
    arr = build(f'wall_grid(obj="{obj}", rows={rows}, cols={cols}, spacing_x={gap}, spacing_y={gap})')
    check_common(arr, rows * cols)
    backs = {round(m.bounds[0, 2], 6) for _, _, m in world(arr)}
    assert len(backs) == 1  # all backs in the wall plane
    assert all(abs(yaw_of(mat)) < 1e-6 for _, mat in arr.world_leaves())


@PROPS
@given(obj=WALL, count=st.integers(1, 5), gap=GAP)
def test_wall_vertical_column(obj, count, gap):
    arr = build(f'wall_vertical_column(obj="{obj}", count={count}, spacing={gap})')
    check_common(arr, count)
    assert len({round(mat[0, 3], 6) for _, mat in arr.world_leaves()}) == 1
    assert len({round(mat[1, 3], 6) for _, mat in arr.world_leaves()}) == count


@PROPS
@given(obj=WALL, count=st.integers(1, 5), gap=GAP)
def test_wall_horizontal_row(obj, count, gap):
    arr = build(f'wall_horizontal_row(obj="{obj}", count={count}, spacing={gap})')
    check_common(arr, count)
    assert len({round(mat[1, 3], 6) for _, mat in arr.world_leaves()}) == 1


def _rel(arr: Arrangement, a: int, b: int) -> np.ndarray:
    """Position of leaf b relative to leaf a, in leaf a's frame."""
    mats = [mat for _, mat in arr.world_leaves()]
    return np.linalg.inv(mats[a])[:3, :] @ np.append(mats[b][:3, 3], 1.0)


LEFT = side_vector(Side.LEFT)  # left as seen facing the object's front: its local -X


@PROPS
@given(p=FLOOR, s=FLOOR, gap=GAP)
def test_face_to_face(p, s, gap):
    arr = build(f'face_to_face(primary="{p}", secondary="{s}", gap={gap})')
    check_common(arr, 2)
    mats = [mat for _, mat in arr.world_leaves()]
    d = mats[1][:3, 3] - mats[0][:3, 3]
    assert angle_between(front_vector(yaw_of(mats[0])), d) < 1e-6
    assert angle_between(front_vector(yaw_of(mats[1])), -d) < 1e-6


@PROPS
@given(p=st.one_of(SMALL, FLOOR), s=st.one_of(SMALL, FLOOR), gap=GAP)
def test_left_of(p, s, gap):
    arr = build(f'left_of(primary="{p}", secondary="{s}", gap={gap})')
    check_common(arr, 2)
    r = _rel(arr, 0, 1)
    assert r @ LEFT > 0 and abs(r[2]) < 1e-6


@PROPS
@given(p=st.one_of(SMALL, FLOOR), s=st.one_of(SMALL, FLOOR), gap=GAP, face=st.booleans())
def test_in_front_of(p, s, gap, face):
    arr = build(f'in_front_of(primary="{p}", secondary="{s}", gap={gap}, face_primary={face})')
    check_common(arr, 2)
    mats = [mat for _, mat in arr.world_leaves()]
    r = _rel(arr, 0, 1)
    assert r @ np.array([0.0, 0.0, 1.0]) > 0 and abs(r[0]) < 1e-6
    assert angle_between(front_vector(yaw_of(mats[1])), front_vector(yaw_of(mats[0]))) == pytest.approx(
        180.0 if face else 0.0, abs=1e-6)


@PROPS
@given(p=st.sampled_from(["table", "desk", "book", "tray", "plate"]), s=SMALL)
def test_on_top(p, s):
    arr = build(f'on_top(primary="{p}", secondary="{s}")')
    check_common(arr, 2)
    check_resting(arr)
    items = world(arr)
    # on the primary's support surface: its top, or the inner floor of a container such as a tray
    from hsm.assets.procedural import generate

    prim = arr.members[0] if hasattr(arr.members[0], "category") else None
    tops = [r.height for r in generate(prim.category, prim.dims).regions if r.is_top] if prim is not None else []
    support_y = items[0][2].bounds[0, 1] + (max(tops) if tops else items[0][2].bounds[1, 1] - items[0][2].bounds[0, 1])
    assert items[1][2].bounds[0, 1] >= support_y - 2e-3


@PROPS
@given(center=st.sampled_from(["table", "vase", "bowl", "coffee table"]), item=st.one_of(SMALL, FLOOR),
       count=st.integers(1, 8), clearance=GAP, start=st.floats(-180, 180))
def test_surround(center, item, count, clearance, start):
    arr = build(f'surround(center="{center}", item="{item}", count={count}, clearance={clearance}, start_angle={start})')
    check_common(arr, count + 1)
    mats = [mat for _, mat in arr.world_leaves()]
    c = mats[0][:3, 3]
    for m in mats[1:]:
        assert angle_between(front_vector(yaw_of(m)), c - m[:3, 3]) < 5.0


@PROPS
@given(center=st.sampled_from(["dining table", "rug", "coffee table", "bed"]), item=FLOOR,
       count=st.integers(1, 8), clearance=GAP)
def test_rectangular_perimeter(center, item, count, clearance):
    arr = build(f'rectangular_perimeter(center="{center}", item="{item}", count={count}, clearance={clearance})')
    check_common(arr, count + 1)
    (cl, cm, cmesh), *rest = world(arr)
    lo, hi = cmesh.bounds
    for _, m, _ in rest:
        p = m[:3, 3]
        q = np.array([np.clip(p[0], lo[0], hi[0]), p[1], np.clip(p[2], lo[2], hi[2])])
        # faces the centre object: front within 5 degrees of the way to the nearest point of its side
        assert angle_between(front_vector(yaw_of(m)), q - p) < 5.0


def test_rectangular_perimeter_per_side():
    arr = build('rectangular_perimeter(center="dining table", item="dining chair", count=6, per_side=[2, 2, 1, 1])')
    check_common(arr, 7)
    with pytest.raises(Exception, match="must sum to count=6"):
        build('rectangular_perimeter(center="dining table", item="dining chair", count=6, per_side=[2, 2, 1, 0])')


@PROPS
@given(side=st.sampled_from(["nightstand", "side table", "plant"]), count=st.integers(1, 2),
       which=st.sampled_from(["left", "right"]), gap=GAP)
def test_bed_setup(side, count, which, gap):
    arr = build(f'bed_setup(bed="bed", side="{side}", count={count}, which="{which}", gap={gap})')
    check_common(arr, 1 + count)
    items = world(arr)
    back = items[0][2].bounds[0, 2]
    for k in range(1, len(items)):
        assert items[k][2].bounds[0, 2] == pytest.approx(back, abs=1e-6)  # backs aligned against the wall
    if count == 1:
        r = _rel(arr, 0, 1)
        assert (r @ LEFT > 0) == (which == "left")


@PROPS
@given(p=st.sampled_from(["plate", "sofa", "bed", "desk"]), s=SMALL, t=st.one_of(st.none(), SMALL), gap=GAP)
def test_on_each_side(p, s, t, gap):
    tert = "" if t is None else f', tertiary="{t}"'
    arr = build(f'on_each_side(primary="{p}", secondary="{s}"{tert}, gap={gap})')
    check_common(arr, 3)
    leaves = [leaf for leaf, _ in arr.world_leaves()]
    assert _rel(arr, 0, 1) @ LEFT > 0 and leaves[1].label == s
    assert _rel(arr, 0, 2) @ LEFT < 0 and leaves[2].label == (t or s)


@PROPS
@given(p=FLOOR, s=FLOOR, side=st.sampled_from(["left", "right"]), align=st.sampled_from(["back", "center", "front"]),
       gap=GAP)
def test_next_to(p, s, side, align, gap):
    arr = build(f'next_to(primary="{p}", secondary="{s}", side="{side}", gap={gap}, align="{align}")')
    check_common(arr, 2)
    assert (_rel(arr, 0, 1) @ LEFT > 0) == (side == "left")
    if align == "back":
        items = world(arr)
        assert items[0][2].bounds[0, 2] == pytest.approx(items[1][2].bounds[0, 2], abs=1e-6)


def test_every_motif_has_a_property_test():
    tested = {n[len("test_"):] for n in globals() if n.startswith("test_")}
    assert set(registry.names()) <= tested


@pytest.mark.parametrize("text", [
    'stack(obj="chair", count=3)',
    'pile(obj="towel", count=5, seed=7, max_yaw=60)',
    'in_front_of(primary=on_each_side(primary="plate", secondary="fork", tertiary="knife"), secondary="glass")',
    'surround(center="table", item="chair", count=6)',
])
def test_deterministic(text):
    assert poses(build(text)) == poses(build(text))


# --- nesting: child arrangements are rigid frames ---------------------------------------------

def test_nested_child_is_rigid_under_move_and_rotate():
    child = build('on_top(primary=stack(obj="book", count=3), secondary="alarm clock")')
    ref = [mat for _, mat in child.world_leaves()]
    moved = child.rotated(37.0).moved(0.4, 0.0, -0.2)
    parent = Arrangement("row", [moved])
    got = [mat for _, mat in parent.world_leaves()]
    inv0, ginv0 = np.linalg.inv(ref[0]), np.linalg.inv(got[0])
    for a, b in zip(ref, got):
        np.testing.assert_allclose(inv0 @ a, ginv0 @ b, atol=1e-9)  # internal relations preserved
    # rotation is about the pivot (footprint centre): the bounding-box centre of the child does not move in XZ
    lo, hi = child.bounds()
    centre = (lo + hi) / 2
    assert abs(centre[0]) < 1e-9 and abs(centre[2]) < 1e-9 and abs(lo[1]) < 1e-9


def test_nested_motif_as_argument_and_scene_records():
    arr = build('left_of(primary=stack(obj="book", count=3), secondary=row(obj="cup", count=2))')
    check_common(arr, 5)
    node = arr.to_motif_node()
    assert node.type == "left_of" and [c.type for c in node.children] == ["stack", "row"]
    assert sorted(node.all_object_ids()) == sorted(o.id for o in arr.to_scene_objects())
    objs = {o.id: o for o in arr.to_scene_objects()}
    for leaf, mat in arr.world_leaves():
        np.testing.assert_allclose(objs[leaf.object_id].transform.matrix(), mat, atol=1e-7)
    assert arr.footprint().area > 0
    tree = arr.to_tree()
    assert [m["motif"] for m in tree["members"]] == ["stack", "row"]
    assert len(tree["members"][0]["members"]) == 3 and "local" in tree["members"][0]["members"][0]


# --- random nested trees --------------------------------------------------------------------

INNER = st.one_of(
    st.builds(lambda o, n: f'stack(obj="{o}", count={n})', SMALL, st.integers(1, 3)),
    st.builds(lambda o, n: f'row(obj="{o}", count={n})', SMALL, st.integers(1, 3)),
    st.builds(lambda o, r, c: f'grid(obj="{o}", rows={r}, cols={c})', SMALL, st.integers(1, 2), st.integers(1, 2)),
    st.builds(lambda o, n: f'pile(obj="{o}", count={n})', SMALL, st.integers(1, 3)),
    SMALL.map(lambda o: f'"{o}"'),
)
OUTER = st.sampled_from(["left_of(primary={a}, secondary={b})", "in_front_of(primary={a}, secondary={b})",
                         "next_to(primary={a}, secondary={b}, side=\"left\")", "on_each_side(primary={a}, secondary={b})",
                         "face_to_face(primary={a}, secondary={b})", "on_top(primary={a}, secondary={b})",
                         "surround(center={a}, item={b}, count=3)"])


@settings(PROPS, max_examples=30)
@given(outer=OUTER, a=INNER, b=INNER, turn=st.floats(-180, 180))
def test_random_nested_trees(outer, a, b, turn):
    text = outer.format(a=a, b=b)
    arr = build(text)
    check_common(arr, estimate_objects(parse_call(text)))
    assert poses(arr) == poses(build(text))
    if arr.touching:
        check_resting(arr)
    # each child arrangement is a rigid unit: its internal relations equal those of the child built alone
    for member, src in zip(arr.members, (a, b)):
        if isinstance(member, Arrangement):
            alone = [m for _, m in build(src).world_leaves()]
            inside = [m for _, m in member.world_leaves()]
            for x, y in zip(alone, inside):
                np.testing.assert_allclose(np.linalg.inv(alone[0]) @ x, np.linalg.inv(inside[0]) @ y, atol=1e-9)
    # and rotating the whole tree about its pivot keeps every relation too
    spun = Arrangement("row", [arr.rotated(turn)])
    got = [m for _, m in spun.world_leaves()]
    ref = [m for _, m in arr.world_leaves()]
    for x, y in zip(ref, got):
        np.testing.assert_allclose(np.linalg.inv(ref[0]) @ x, np.linalg.inv(got[0]) @ y, atol=1e-9)


# --- fuzz: motif calls as a model might write them ------------------------------------------------

LABELS = st.sampled_from(["book", "chair", "plate", "cup", "table", "nightstand", "painting", "box", "lamp"])
BAD = st.one_of(st.none(), st.booleans(), st.just(float("nan")), st.just(float("inf")), st.just(""), st.just("x" * 80),
                st.just("__import__('os')"), st.integers(-5, 500), st.floats(-10, 10, allow_nan=False),
                st.lists(st.integers(), max_size=2), st.just({"motif": "nope"}))


@st.composite
def motif_calls(draw, depth: int = 0) -> dict:
    """A JSON motif call: mostly well-formed, each argument sometimes missing, out of range or of the wrong type."""
    prog = registry.get(draw(st.sampled_from(sorted(registry.names()))))
    args: dict = {}
    for p in prog.params:
        roll = draw(st.integers(0, 9))
        if roll == 0 and not p.required:
            continue
        if roll == 1:
            args[p.name] = draw(BAD)
        elif p.kind in ("item", "optional_item"):
            args[p.name] = draw(motif_calls(depth + 1)) if depth < 1 and roll == 2 else draw(LABELS)
        elif "count" in p.name or p.name in ("rows", "cols"):
            args[p.name] = draw(st.integers(0, 5))
        elif p.name in ("gap", "spacing", "clearance", "spacing_x", "spacing_y", "spacing_z", "max_offset"):
            args[p.name] = draw(st.floats(-0.1, 0.4, allow_nan=False))
        else:
            args[p.name] = p.default
    if draw(st.integers(0, 9)) == 0:
        args["colour"] = "red"
    return {"motif": prog.name if draw(st.integers(0, 19)) else "teleport", "args": args}


@settings(PROPS, max_examples=25)
@given(call=motif_calls(), as_text=st.booleans(), cut=st.integers(0, 12))
def test_any_motif_call_is_built_or_rejected_with_a_reason(call, as_text, cut):
    """A call is a MotifCallError with a message, or it builds with the estimated count and no interpenetration.
    The text form is sometimes cut short (a truncated answer)."""
    source = json.dumps(call, allow_nan=True) if not as_text else _as_text(call)
    if cut == 0:
        source = source[: len(source) // 2]
    try:
        parsed = parse_call(source)
    except MotifCallError as e:
        assert str(e).strip()
        return
    try:
        arr = Builder(seed=0).build(parsed)
    except MotifCallError as e:
        assert str(e).strip()
        return
    arr.assign_ids()
    check_common(arr, estimate_objects(parsed))


def _as_text(call: dict) -> str:
    def val(v):
        if isinstance(v, dict) and "motif" in v:
            return _as_text(v)
        return json.dumps(v, allow_nan=True) if not isinstance(v, str) else json.dumps(v)
    return f"{call['motif']}({', '.join(f'{k}={val(v)}' for k, v in call.get('args', {}).items())})"

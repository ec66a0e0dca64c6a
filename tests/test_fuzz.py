"""Fuzzing with hypothesis: room JSON, plan JSON as a model might return it, and prompts from a small grammar.

For every input: nothing but a clean error (``RoomError``/``InputError`` from the API, ``error:`` and exit 2
from the CLI); and for every scene made: nothing outside the room, below the floor or above the ceiling, no
interpenetration, every requested object placed or reported. (Motif calls are fuzzed in
``test_motifs_props.py``.) Example counts stay small so the file runs in well under a minute.
"""

from __future__ import annotations

import json
import math
from collections import Counter

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydantic import ValidationError
from shapely.geometry import Polygon
from typer.testing import CliRunner

import hsm
from hsm.assets import AssetLibrary
from hsm.cli import app
from hsm.errors import InputError, RoomError
from hsm.layout.optimizer import max_penetration
from hsm.pipeline import GenerateOptions
from hsm.planner import get_planner
from hsm.planner.rules import RulePlanner
from hsm.planner.schema import DecomposeResponse, RequirementPlan
from hsm.room import Room, room_from_dict
from hsm.scene import Scene

FUZZ = settings(deadline=None, derandomize=True, suppress_health_check=list(HealthCheck), database=None)
MIN_SCENES = 0.5
"""The share of fuzzed examples that must end in a checked scene (not a clean rejection): a test that only
ever rejects its inputs checks nothing."""
QUICK = GenerateOptions(suggested_small=False, extra_objects=False)
"""Every level, without the suggested and extra objects the text did not ask for (speed)."""
LIB = AssetLibrary()


# --- what every scene must satisfy -------------------------------------------------------------


def check_scene(scene: Scene, plan: RequirementPlan | None) -> None:
    room = scene.room
    inside = room.polygon().buffer(0.01)
    for o in scene.objects:
        assert inside.contains(Polygon(o.footprint())), f"{o.id} leaves the room"
        assert o.bottom() >= -1e-6, f"{o.id} is below the floor"
        assert o.top() <= room.height + 1e-6, f"{o.id} rises above the ceiling ({o.top():.3f} > {room.height:.3f})"
    if scene.objects:
        meshes = {o.id: LIB.mesh_for(o.asset, o.dimensions) for o in scene.objects}
        depth, pair = max_penetration(scene, meshes)
        assert depth <= 0.01, (depth, pair)
    if plan is None:
        return
    for r in plan.objects:
        placed = sum(o.requirement_id == r.id for o in scene.objects)
        reported = sum(u.requested - u.placed for u in scene.report.unplaced if u.requirement_id == r.id)
        if "filled" in r.attributes:
            assert placed + reported >= r.amount, (r.name, placed, reported, r.amount)
        else:
            assert placed + reported == r.amount, (r.name, placed, reported, r.amount)
    assert all(u.reason and u.stage for u in scene.report.unplaced)


# --- room JSON -----------------------------------------------------------------------------------


def _polygon(kind: str, a: float, b: float, c: float, n: int) -> list[list[float]]:
    if kind == "rect":
        return [[0, 0], [0, b], [a, b], [a, 0]]
    if kind == "L":
        return [[0, 0], [0, b], [a * c, b], [a * c, b * c], [a, b * c], [a, 0]]
    if kind == "convex":
        return [
            [round(a * math.cos(2 * math.pi * k / n), 3), round(b * math.sin(2 * math.pi * k / n), 3)] for k in range(n)
        ]
    if kind == "bowtie":
        return [[0, 0], [a, b], [a, 0], [0, b]]
    return [[0, 0], [a, 0], [2 * a, 0]]  # collinear


NUM = st.one_of(st.floats(-2, 16, allow_nan=False), st.just(float("nan")), st.just(float("inf")), st.just(1e300))
ODD = st.one_of(st.none(), st.text(max_size=3), st.lists(st.integers(), max_size=3), st.booleans(), NUM)


@st.composite
def openings(draw, verts: list, kind: str, sane: bool, room_height: float = 2.7) -> list:
    n_walls = len(verts)
    out = []
    for _ in range(draw(st.integers(0, 2 if kind == "door" else 3))):
        if sane:  # an opening that fits its wall and the room's height (they may still overlap each other)
            wall = draw(st.integers(0, n_walls - 1))
            length = math.dist(verts[wall], verts[(wall + 1) % n_walls])
            width = min(draw(st.floats(0.3, 1.6)), 0.9 * length)
            sill = draw(st.floats(0.0, min(1.2, 0.5 * room_height))) if kind == "window" else 0.0
            o = {
                "wall": wall,
                "position": draw(st.floats(width / 2, length - width / 2)),
                "width": width,
                "height": draw(st.floats(min(0.5, room_height - sill), room_height - sill)),
            }
            if kind == "window":
                o["sill"] = sill
        else:
            o = {
                "wall": draw(st.one_of(st.integers(-2, n_walls + 1), ODD)),
                "position": draw(st.one_of(NUM, ODD)),
                "width": draw(NUM),
                "height": draw(NUM),
                "sill": draw(NUM),
            }
            if draw(st.booleans()):
                o = {"center": draw(st.one_of(st.lists(NUM, min_size=2, max_size=2), ODD)), "width": draw(NUM)}
            if draw(st.integers(0, 5)) == 0:
                o["colour"] = "red"
        out.append(o)
    return out


@st.composite
def room_dicts(draw, sane: bool = False):
    kind = draw(st.sampled_from(["rect", "L", "convex"] if sane else ["rect", "L", "convex", "bowtie", "line"]))
    lo = 1.2 if sane else 0.05
    a, b = draw(st.floats(lo, 9.0)), draw(st.floats(lo, 9.0))
    verts = _polygon(kind, a, b, draw(st.floats(0.3, 0.8)), draw(st.integers(5, 9)))
    data: dict = {"vertices": verts, "height": draw(st.floats(1.0 if sane else 0.2, 4.0))}
    data["doors"] = draw(openings(verts, "door", sane, data["height"]))
    data["windows"] = draw(openings(verts, "window", sane, data["height"]))
    if not sane:
        mess = draw(st.integers(0, 7))
        if mess == 1:
            data["vertices"] = [[draw(ODD), 0], *verts[1:]]
        elif mess == 2:
            data["height"] = draw(ODD)
        elif mess == 3:
            data["doors"] = draw(ODD)
        elif mess == 4:
            data = draw(st.one_of(ODD, st.lists(ODD, max_size=3)))
        elif mess == 5:
            data["vertices"] = verts[:2]
    return data


@settings(FUZZ, max_examples=30)
@given(data=room_dicts())
def test_room_json_is_a_room_or_a_room_error(data):
    try:
        room = room_from_dict(data)
    except RoomError as e:
        assert str(e) and "\n" not in str(e)
        return
    assert isinstance(room, Room) and room.polygon().is_valid and room.height > 0


def test_generate_in_any_valid_room_keeps_every_invariant():
    seen: Counter[str] = Counter()

    @settings(FUZZ, max_examples=8)
    @given(data=room_dicts(sane=True), seed=st.integers(0, 3))
    def fuzz(data, seed):
        try:
            room = room_from_dict(data)
        except RoomError:
            seen["room error"] += 1
            return
        text = "a bedroom with a bed, a wardrobe, a desk with a chair in front of it and a lamp on the desk"
        scene = hsm.generate(text, room=room, seed=seed, options=QUICK)
        check_scene(scene, get_planner().decompose(text))
        seen["scene"] += 1

    fuzz()
    assert seen["scene"] >= MIN_SCENES * sum(seen.values()), seen  # a sane room is mostly a room


@settings(FUZZ, max_examples=10)
@given(data=room_dicts())
def test_cli_room_file_gives_a_scene_or_one_error_line(tmp_path_factory, data):
    tmp = tmp_path_factory.mktemp("room")
    path = tmp / "room.json"
    path.write_text(json.dumps(data, allow_nan=True))
    try:
        room_from_dict(json.loads(path.read_text()))
        valid = True
    except RoomError:
        valid = False
    out = tmp / "out"
    args = [
        "generate",
        "a small bedroom with a bed",
        "-o",
        str(out),
        "--room",
        str(path),
        "-q",
        "--no-extra",
        "--no-wall-ceiling",
    ]
    r = CliRunner().invoke(app, args)
    if valid:
        assert r.exit_code == 0, (r.output, r.exception)
        assert (out / "scene.json").is_file()
    else:
        assert r.exit_code == 2, (r.output, r.exception)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: ")
        assert not out.exists()


# --- plan JSON as a model might return it --------------------------------------------------------

FLOOR = ["bed", "chair", "desk", "sofa", "wardrobe", "bookshelf", "dining_table", "armchair", "floor_lamp", "xyzzy"]
SMALL = ["book", "lamp", "plate", "vase", "laptop", "cup"]
WALL = ["painting", "mirror", "shelf"]
RELATIONS = ["next_to", "in_front_of", "left_of", "face_to", "on", "against_wall", "around", "middle_of"] * 2 + [
    "flying"
]
"""Relation names a model might write; one in 17 is not in the schema."""


@st.composite
def decompositions(draw) -> dict:
    dims = st.tuples(*(st.floats(0.01, 3.5) for _ in range(3)))
    floor = [
        {
            "id": k,
            "name": draw(st.sampled_from(FLOOR)),
            "dimensions": list(draw(dims)),
            "amount": draw(st.integers(1, 4)),
        }
        for k in range(draw(st.integers(0, 3)))
    ]
    n = len(floor)
    wall = [
        {
            "id": n + k,
            "name": draw(st.sampled_from(WALL)),
            "dimensions": list(draw(dims)),
            "amount": draw(st.integers(1, 3)),
        }
        for k in range(draw(st.integers(0, 2)))
    ]
    n += len(wall)
    small = []
    for k in range(draw(st.integers(0, 3))):
        roll = draw(st.integers(0, 5))  # mostly a floor or wall host; sometimes none, a small object or no such id
        if roll == 0:
            parent = None
        elif roll == 1 or n == 0:
            parent = draw(st.integers(0, n + 2))
        else:
            parent = draw(st.integers(0, n - 1))
        small.append(
            {
                "id": n + k,
                "name": draw(st.sampled_from(SMALL)),
                "dimensions": list(draw(dims)),
                "amount": draw(st.integers(1, 8)),
                "parent_object": parent,
            }
        )
    ids = [o["id"] for o in floor + wall + small]
    rels = []
    if len(ids) >= 1:
        for _ in range(draw(st.integers(0, 3))):
            rels.append(
                {
                    "subject": draw(st.sampled_from(ids)),
                    "relation": draw(st.sampled_from(RELATIONS)),
                    "target": draw(st.one_of(st.none(), st.sampled_from(ids))),
                }
            )
    return {"objects": floor, "wall_objects": wall, "small_objects": small, "relations": rels}


class Replayed(RulePlanner):
    """The rule planner, except that the decomposition is a given model answer."""

    def __init__(self, answer: dict) -> None:
        super().__init__()
        self.answer = answer

    def decompose(self, text: str) -> RequirementPlan:
        return DecomposeResponse.model_validate(self.answer).to_plan("bedroom")


def test_a_model_plan_is_rejected_by_the_schema_or_generates_a_valid_scene():
    seen: Counter[str] = Counter()

    @settings(FUZZ, max_examples=10)
    @given(answer=decompositions(), seed=st.integers(0, 3))
    def fuzz(answer, seed):
        try:
            plan = DecomposeResponse.model_validate(answer).to_plan("bedroom")
        except (ValidationError, ValueError):
            seen["rejected"] += 1
            return  # the VLM backend feeds this back to the model and retries
        scene = hsm.generate("a room", seed=seed, options=QUICK, planner=Replayed(answer))
        check_scene(scene, plan)
        seen["scene"] += 1

    fuzz()
    assert seen["scene"] >= MIN_SCENES * sum(seen.values()), seen


# --- prompts from a small grammar -------------------------------------------------------------------

ROOMS = ["bedroom", "living room", "office", "dining room", "kids room", "study", "kitchen", "den"]
THINGS = [
    "chair",
    "table",
    "bed",
    "sofa",
    "desk",
    "bookshelf",
    "lamp",
    "plant",
    "rug",
    "wardrobe",
    "nightstand",
    "armchair",
    "coffee table",
    "painting",
    "book",
    "plate",
    "vase",
    "tv stand",
    "stool",
    "cabinet",
]
COUNTS = ["a", "one", "two", "three", "four", "six", "2", "5", "several"]
RELS = ["next to", "in front of", "beside", "on", "facing", "to the left of", "behind", "around", "near", "under"]
ARCH = ["", " against the wall", " in the corner", " by the window", " in the middle of the room"]


def _np(count: str, thing: str) -> str:
    plural = count not in ("a", "one")
    return f"{count} {thing}{'s' if plural and not thing.endswith('s') else ''}"


@st.composite
def prompts(draw) -> str:
    text = f"A {draw(st.sampled_from(ROOMS))} with {_np(draw(st.sampled_from(COUNTS)), draw(st.sampled_from(THINGS)))}"
    text += draw(st.sampled_from(ARCH))
    for _ in range(draw(st.integers(0, 2))):
        text += (
            f", {_np(draw(st.sampled_from(COUNTS)), draw(st.sampled_from(THINGS)))} "
            f"{draw(st.sampled_from(RELS))} the {draw(st.sampled_from(THINGS))}"
        )
    return text + "."


def test_a_generated_prompt_gives_a_valid_scene_or_an_input_error():
    seen: Counter[str] = Counter()

    @settings(FUZZ, max_examples=10)
    @given(text=prompts(), seed=st.integers(0, 3))
    def fuzz(text, seed):
        try:
            plan = get_planner().decompose(text)
        except InputError:
            seen["plan error"] += 1
            return
        try:
            scene = hsm.generate(text, seed=seed, options=QUICK)
        except InputError:
            seen["scene error"] += 1
            return
        check_scene(scene, plan)
        seen["scene"] += 1

    fuzz()
    assert seen["scene"] >= MIN_SCENES * sum(seen.values()), seen  # the grammar's prompts are all sensible

"""Description -> hierarchy (rule planner) -> motif call -> optimised scene motif -> files; the `hsm motif` CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image
from typer.testing import CliRunner

from hsm.cli import app
from hsm.errors import InputError
from hsm.motifs.calls import parse_call
from hsm.motifs.generate import generate_motif, write_motif_outputs
from hsm.motifs.grammar import parse_description
from hsm.motifs.hierarchy import (ArrangementChoice, HierarchyNode, MotifCallAnswer, MotifPlanner, RuleMotifPlanner,
                                  node_to_call, parse_model_json, validate_hierarchy)

DEV = Path(__file__).resolve().parents[1] / ".." / "shared" / "prompts" / "motifs_dev.jsonl"


@pytest.mark.parametrize("text, call", [
    ("a stack of five books", 'stack(obj="book", count=5)'),
    ("four chairs around a round table", 'surround(center="table", item="chair", count=4)'),
    ("a rectangular table with eight dining chairs around it",
     'rectangular_perimeter(center="table", item="dining chair", count=8)'),
    ("a fork and a knife on each side of a plate with a glass in front",
     'in_front_of(primary=on_each_side(primary="plate", secondary="fork", tertiary="knife"), secondary="glass")'),
    ("a bed with nightstands on each side", 'bed_setup(bed="bed", side="nightstand", count=2)'),
    ("a chair in front of a desk", 'face_to_face(primary="desk", secondary="chair")'),
    ("a keyboard in front of a monitor", 'in_front_of(primary="monitor", secondary="keyboard")'),
    ("a lamp to the right of a vase", 'left_of(primary="lamp", secondary="vase")'),
    ("a laptop on top of a stack of three books", 'on_top(primary=stack(obj="book", count=3), secondary="laptop")'),
    ("a 2x3 grid of paintings on a wall", 'wall_grid(obj="painting", rows=2, cols=3)'),
    ("three mirrors vertically aligned on a wall", 'wall_vertical_column(obj="mirror", count=3)'),
    ("a pyramid of six boxes", 'pyramid(obj="box", count=6)'),
    ("a bookshelf next to a sofa", 'next_to(primary="sofa", secondary="bookshelf")'),
    ("a sofa with two side tables on each side", 'on_each_side(primary="sofa", secondary="side table")'),
    ("A sofa in front of a coffee table, with two side tables on each side of the sofa.",
     'face_to_face(primary="coffee table", secondary=on_each_side(primary="sofa", secondary="side table"))'),
    ("a desk with a lamp on the left and a chair in front",
     'face_to_face(primary=left_of(primary="desk", secondary="lamp"), secondary="chair")'),
    ("a plate with a knife and a fork on each side", 'on_each_side(primary="plate", secondary="knife", tertiary="fork")'),
    ("three cups stacked", 'stack(obj="cup", count=3)'),
    ("a vase behind a candle", 'in_front_of(primary="vase", secondary="candle")'),
    ("a chair facing a desk", 'face_to_face(primary="desk", secondary="chair")'),
])
def test_grammar_to_call(text, call):
    h = parse_description(text)
    assert validate_hierarchy(h).is_valid
    assert node_to_call(h) == call
    assert parse_call(call).to_text() == call


@pytest.mark.parametrize("text", ["", "a book", "the quick brown fox jumps over a lazy dog named rex today",
                                  "a stack of 500 books", "a table with four chairs around it and",
                                  "a stack of books; import os"])
def test_grammar_rejects_with_one_line(text):
    with pytest.raises(InputError) as e:
        parse_description(text)
    assert "\n" not in str(e.value)


def test_rule_planner_steps_are_typed():
    p = RuleMotifPlanner()
    assert isinstance(p, MotifPlanner)
    d = "a fork and a knife on each side of a plate with a glass in front"
    objs = p.object_counts(d)
    assert objs == {"plate": 1, "fork": 1, "knife": 1, "glass": 1}
    prim = p.identify_primary(d, objs)
    assert isinstance(prim, ArrangementChoice) and prim.motif_type == "on_each_side"
    assert prim.objects == {"plate": 1, "fork": 1, "knife": 1}
    rest = p.identify_remaining(d, prim, {"glass": 1})
    assert [r.motif_type for r in rest] == ["in_front_of"] and rest[0].objects == {"glass": 1}
    h = p.compose(d, prim, rest)
    assert isinstance(h, HierarchyNode) and p.validate_hierarchy(d, h).is_valid
    bad = validate_hierarchy(HierarchyNode(type="stack", elements=[HierarchyNode(type="object", description="a",
                                                                                 amount=1),
                                                                   HierarchyNode(type="object", description="b",
                                                                                 amount=1)]), {"a": 1, "c": 2})
    assert not bad.is_valid and bad.missing_items == ["c"] and bad.duplicate_items == ["b"]


class _Model(RuleMotifPlanner):
    """A planner whose first motif call is an injection attempt: the error must be fed back."""

    name = "fake-model"

    def __init__(self):
        super().__init__()
        self.feedback: list[str | None] = []

    def motif_call(self, node, child_calls, feedback=None):
        self.feedback.append(feedback)
        ans = super().motif_call(node, child_calls, feedback)
        if feedback is None:
            return ans.model_copy(update={"call": '__import__("os").system("echo hacked")'})
        return ans


def test_rejected_model_call_is_fed_back_and_retried():
    p = _Model()
    r = generate_motif("a stack of three plates", planner=p)
    assert p.feedback[0] is None and "only plain motif names" in p.feedback[1]
    assert r.record.call == 'stack(obj="plate", count=3)' and len(r.record.objects) == 3


@pytest.mark.parametrize("text, n", [("a stack of five books", 5), ("four chairs around a round table", 5),
                                     ("a fork and a knife on each side of a plate with a glass in front", 4)])
def test_generate_and_write(tmp_path, text, n):
    r = generate_motif(text)
    rec = r.record
    assert len(rec.objects) == n and rec.max_penetration_m <= 1e-3
    assert sorted(rec.motif.all_object_ids()) == sorted(o.id for o in rec.objects)
    assert rec.visual_validation.passed and rec.hierarchy_validation.is_valid
    paths = write_motif_outputs(r, tmp_path)
    data = json.loads(paths["json"].read_text())
    assert data["call"] == rec.call and len(data["objects"]) == n
    glb = trimesh.load(paths["glb"], force="scene")
    assert len(glb.graph.nodes_geometry) == n
    img = Image.open(paths["png"])
    assert img.size[0] > img.size[1] > 100
    assert len(np.unique(np.asarray(img.convert("L")))) > 2  # something was drawn


def test_generate_is_deterministic():
    a = generate_motif("a pile of three towels", seed=3).record.model_dump_json()
    b = generate_motif("a pile of three towels", seed=3).record.model_dump_json()
    assert a == b


def test_dev_prompts_all_build_with_requested_counts():
    if not DEV.exists():
        pytest.skip("shared dev prompts not available")
    texts = [json.loads(line)["text"] for line in DEV.read_text().splitlines() if line.strip()]
    assert len(texts) >= 60
    for t in texts:
        h = parse_description(t)
        r = generate_motif(t)
        assert len(r.record.objects) == sum(h.objects().values()), t
        assert r.record.max_penetration_m <= 1e-3, t


def test_cli_motif(tmp_path):
    out = tmp_path / "m"
    res = CliRunner().invoke(app, ["motif", "a stack of five books", "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert {p.name for p in out.iterdir()} == {"motif.json", "motif.glb", "views.png"}
    bad = CliRunner().invoke(app, ["motif", "a book", "-o", str(tmp_path / "x")])
    assert bad.exit_code == 2 and "error:" in bad.output and not (tmp_path / "x").exists()


class _JsonModel(RuleMotifPlanner):
    """A VLM stand-in whose hierarchy and calls arrive as JSON text (the paper's answer formats)."""

    name = "json-model"
    HIERARCHY = """```json
    {"type": "in_front_of", "description": "A coffee table in front of a sofa with side tables",
     "elements": [
       {"type": "object", "amount": 1, "description": "coffee table"},
       {"type": "on_each_side", "description": "A sofa with two side tables on each side of it",
        "elements": [{"type": "object", "amount": 1, "description": "sofa"},
                     {"type": "object", "amount": 2, "description": "side table"}]}]}
    ```"""

    def object_counts(self, description):
        return {"coffee table": 1, "sofa": 1, "side table": 2}

    def identify_primary(self, description, objects):
        return parse_model_json('{"rationale": "seating", "motif_type": "on_each_side", "description": '
                                '"a sofa with side tables", "objects": {"sofa": 1, "side table": 2}, '
                                '"constraint_check": 2}', ArrangementChoice)

    def identify_remaining(self, description, primary, remaining):
        return [ArrangementChoice(motif_type="in_front_of", description="coffee table in front",
                                  objects={"coffee table": 1}, constraint_check=2)]

    def compose(self, description, primary, secondary):
        return parse_model_json(self.HIERARCHY, HierarchyNode)

    def validate_hierarchy(self, description, hierarchy):
        return validate_hierarchy(hierarchy, self.object_counts(description))

    def motif_call(self, node, child_calls, feedback=None):
        if node.type == "on_each_side":
            return MotifCallAnswer(call='{"motif": "on_each_side", "args": {"primary": "sofa", '
                                        '"secondary": "side table", "gap": 0.05}}')
        return MotifCallAnswer(call=f'in_front_of(primary={child_calls[0]}, secondary="coffee table", gap=0.4, '
                                    f'face_primary=True)')


def test_model_planner_json_answers_give_the_same_kind_of_motif():
    r = generate_motif("a sofa with side tables and a coffee table in front", planner=_JsonModel())
    rec = r.record
    assert rec.planner == "json-model" and rec.hierarchy.type == "in_front_of"
    assert sorted(o.category for o in rec.objects) == ["coffee_table", "side_table", "side_table", "sofa"]
    assert rec.call.startswith('in_front_of(primary=on_each_side(primary="sofa", secondary="side table"')
    assert rec.max_penetration_m <= 1e-3 and rec.visual_validation.passed


def test_parse_model_json_errors_are_one_line():
    with pytest.raises(InputError, match="not valid JSON"):
        parse_model_json("{nope", HierarchyNode)
    with pytest.raises(InputError, match="amount"):
        parse_model_json('{"type": "object", "description": "book", "amount": 1000}', HierarchyNode)


def test_motif_definitions_cover_every_motif():
    from hsm.motifs.registry import motif_definitions, names

    text = motif_definitions()
    assert all(f"`{n}`" in text for n in names())

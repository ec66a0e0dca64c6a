"""Safe motif-call parsing and validation (no eval/exec; precise, model-readable errors)."""

from __future__ import annotations

import pytest

from hsm.motifs import registry
from hsm.motifs.arrangement import Arrangement, place
from hsm.motifs.build import build_call
from hsm.motifs.registry import _REGISTRY, Count, Item, motif
from hsm.motifs.calls import MotifCall, MotifCallError, ObjectRef, parse_call


def test_library_has_the_17_paper_motifs():
    assert set(registry.names()) == {
        "stack", "pile", "row", "grid", "pyramid", "wall_grid", "wall_vertical_column", "wall_horizontal_row",
        "face_to_face", "left_of", "in_front_of", "on_top", "surround", "rectangular_perimeter", "bed_setup",
        "on_each_side", "next_to"}


@pytest.mark.parametrize("name", registry.names())
def test_docstring_has_arguments_units_and_example(name):
    prog = registry.get(name)
    assert "Example:" in prog.doc and f"{name}(" in prog.doc.split("Example:")[1]
    for p in prog.params:
        assert f"{p.name}:" in prog.doc, f"{name}: argument {p.name} undocumented"
    if any(p.name in ("gap", "spacing", "clearance", "max_offset") for p in prog.params):
        assert "metres" in prog.doc


def test_text_and_json_forms_agree():
    a = parse_call('stack(obj="book", count=4)')
    b = parse_call({"motif": "stack", "args": {"obj": "book", "count": 4}})
    c = parse_call('{"motif": "stack", "args": {"obj": "Book", "count": 4}}')
    assert a.to_json() == b.to_json() == c.to_json() == {"motif": "stack", "args": {"obj": "book", "count": 4}}
    assert parse_call(a.to_text()).to_json() == a.to_json()


def test_positional_nested_and_fenced():
    c = parse_call('```python\nobjs = on_top(stack("book", 3), "alarm clock")\n```')
    assert c.motif == "on_top"
    assert isinstance(c.args["primary"], MotifCall) and c.args["primary"].args["count"] == 3
    assert c.args["secondary"] == ObjectRef("alarm clock")
    assert c.labels() == ["book", "alarm clock"]
    j = parse_call({"motif": "on_top", "args": {"primary": {"motif": "stack", "args": {"obj": "book"}},
                                                "secondary": "cup"}})
    assert j.args["primary"].motif == "stack"


def test_negative_literals_and_lists():
    c = parse_call('on_top(primary="table", secondary="bowl", offset_x=-0.2)')
    assert c.args["offset_x"] == -0.2
    g = parse_call('grid(obj="candle", rows=2, cols=2, mask=["#.", "##"])')
    assert g.args["mask"] == ["#.", "##"]


@pytest.mark.parametrize("src, fragment", [
    ('import os', "imports are not allowed"),
    ('__import__("os").system("ls")', "only plain motif names"),
    ('os.system("rm -rf /")', "only plain motif names"),
    ('stack(obj=open("/etc/passwd").read())', "only plain motif names"),
    ('eval("1")', "unknown motif 'eval'"),
    ('stack(obj=lambda: 1)', "a lambda"),
    ('stack(obj="book", count=[i for i in range(9)][0])', "a subscript"),
    ('row(obj="book", count=len([1]))', "unknown motif 'len'"),
    ('stack(obj=book, count=4)', "bare name 'book'"),
    ('stack(obj="book", count=10**9)', "an arithmetic expression"),
    ('stack(obj="book", count=1000)', "less than or equal to 50"),
    ('stack(obj="book", count=2.5)', "argument 'count'"),
    ('stack(obj="book", count=True)', "argument 'count'"),
    ('stack(obj="book", gap=1e9)', "argument 'gap'"),
    ('{"motif": "stack", "args": {"obj": "book", "gap": NaN}}', "must be a finite number"),
    ('{"motif": "on_top", "args": {"primary": "book", "secondary": "cup", "offset_x": -Infinity}}', "finite"),
    ('stack(obj="book", colour="red")', "has no argument 'colour'"),
    ('stack(count=3)', "missing the required argument 'obj'"),
    ('stack("book", obj="book")', "both by position and by name"),
    ('stack(**{"obj": "book"})', "**kwargs"),
    ('stack(*["book"])', "*args"),
    ('stack(obj=f"{x}")', "an f-string"),
    ('stack(obj="book"); row(obj="cup")', "not a valid call expression"),
    ('x = 1', "not a valid call expression"),
    ('[stack(obj="book")]', "expected a single motif call"),
    ('stack(obj="book\\n; import os")', "not a plausible object label"),
    ('stack(obj="' + "a" * 100 + '")', "not a plausible object label"),
    ('stack(obj=stack(obj=stack(obj=stack(obj=stack(obj=stack(obj=stack(obj=stack(obj="b"))))))))', "nested too deeply"),
    ('{"motif": "stack", "args": {"obj": "book"}, "code": "x"}', "unexpected key"),
    ('{"motif": "stack", "args": [1]}', "must be a JSON object"),
    ('{"motif": "stack", "args": {"obj": "book"', "invalid JSON"),
    ('on_top(primary="table", secondary=3)', "must be an object label string or a nested motif call"),
])
def test_rejections_are_precise(src, fragment):
    with pytest.raises(MotifCallError) as e:
        parse_call(src)
    assert fragment in str(e.value)
    assert "\n" not in str(e.value)


def test_labels_must_exist_when_objects_are_given():
    assert parse_call('left_of(primary="knife", secondary="fork")', objects=["fork", "knife"]).motif == "left_of"
    with pytest.raises(MotifCallError, match="unknown object 'spoon'; available objects: fork, knife"):
        parse_call('left_of(primary="knife", secondary="spoon")', objects=["fork", "knife"])


def test_too_long_text_is_rejected():
    with pytest.raises(MotifCallError, match="too long"):
        parse_call('stack(obj="book", count=3)' + " " * 5000 + "x")


def test_huge_object_totals_are_rejected_before_building():
    from hsm.motifs.build import Builder

    call = parse_call('row(obj=grid(obj="cup", rows=50, cols=50), count=50)')
    with pytest.raises(MotifCallError, match="more than the limit of 500"):
        Builder(optimize=False).build(call)


def test_huge_object_sizes_are_rejected():
    from hsm.motifs.build import Builder, ObjectSpec

    b = Builder(objects={"book": ObjectSpec("book", dims=(100.0, 0.2, 0.2))}, optimize=False)
    with pytest.raises(MotifCallError, match="implausible size"):
        b.build(parse_call('stack(obj="book", count=2)', objects=["book"]))


def test_adding_a_motif_is_one_registered_function():
    @motif(unique_types=(1, 1))
    def diagonal(obj: Item, count: Count = 2) -> Arrangement:
        """Copies of `obj` along the X = Z diagonal, touching at corners.

        Arguments:
          obj: the object label.
          count: number of copies, 1..50.
        Example: "two boxes on a diagonal" -> diagonal(obj="box", count=2)
        """
        w, _, d = obj.dims
        return Arrangement("diagonal", [place(obj, (k * w, 0.0, k * d)) for k in range(count)])

    try:
        assert "diagonal" in registry.names()
        assert "diagonal(obj: object, count: int (>= 1, <= 50) = 2)" in registry.describe_library()
        arr, _ = build_call('diagonal(obj="box", count=3)')
        assert arr.count() == 3
        with pytest.raises(MotifCallError, match="argument 'count'"):
            parse_call('diagonal(obj="box", count=0)')
    finally:
        del _REGISTRY["diagonal"]

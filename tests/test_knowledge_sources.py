"""The knowledge base is the one source of categories and words: no module keeps a table of its own.

An AST scan of ``src/hsm`` (outside ``hsm/knowledge``) fails on set, list, tuple or dict literals that hold
several knowledge-base category names or number words: such a table belongs in the YAML files (a field of
the object types, a role, or the lexicon). The facts moved there (access sides, wall heights, outlines,
densities, place settings, numerals, room preferences) are checked through the code that reads them.
"""

from __future__ import annotations

import ast
from fnmatch import fnmatch
from functools import cache
from pathlib import Path

import pytest

from hsm import knowledge
from hsm.knowledge import KnowledgeError

SRC = Path(__file__).resolve().parents[1] / "src" / "hsm"

MIN_NAMES = 4
"""A literal with this many category names is a table."""
MIN_NUMBER_WORDS = 3

ALLOWED = {
    "assets/gen_*.py": "shape-family builders: their strings are the values of shape.params (form: crate, "
    "items: towels) that the object types choose, not categories",
}
"""Modules (globs relative to ``src/hsm``) whose literals may hold category-like words, and why."""


@cache
def _category_words() -> frozenset[str]:
    kb = knowledge.current()
    words = set(kb.objects) | set(kb.aliases)
    return frozenset(words | {w.replace(" ", "_") for w in words})


def _strings(node: ast.AST) -> list[str]:
    if isinstance(node, (ast.Set, ast.List, ast.Tuple)):
        elts: list[ast.expr | None] = list(node.elts)
    elif isinstance(node, ast.Dict):
        elts = list(node.keys)
    else:
        return []
    return [e.value for e in elts if isinstance(e, ast.Constant) and isinstance(e.value, str)]


def tables_in(source: str, where: str = "<string>") -> list[str]:
    """``where:line: kind [names]`` for each literal of ``source`` that looks like a category or number table."""
    names = _category_words()
    numerals = set(knowledge.current().lexicon.numerals)
    found = []
    for node in ast.walk(ast.parse(source)):
        strings = _strings(node)
        line = getattr(node, "lineno", 0)
        cats = [s for s in strings if s in names]
        nums = [s for s in strings if s in numerals]
        if len(cats) >= MIN_NAMES:
            found.append(f"{where}:{line}: categories {cats[:8]}")
        elif len(nums) >= MIN_NUMBER_WORDS:
            found.append(f"{where}:{line}: number words {nums[:8]}")
    return found


def test_the_scan_finds_a_planted_table():
    src = 'X = {"bed": 1, "sofa": 2, "desk": 3, "lamp": 4}\nY = ("one", "two", "three")\nZ = ("bed", "sofa")\n'
    found = tables_in(src)
    assert len(found) == 2 and "categories" in found[0] and "number words" in found[1]


def test_no_scattered_category_tables():
    """Category names, roles and number words live in ``hsm/knowledge/data``: a literal table of them elsewhere
    is a second source (move it into the knowledge base; see docs/knowledge.md)."""
    found = []
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC).as_posix()
        if rel.startswith("knowledge/") or any(fnmatch(rel, pat) for pat in ALLOWED):
            continue
        found += tables_in(path.read_text(encoding="utf-8"), rel)
    assert not found, "tables that belong in the knowledge base:\n" + "\n".join(found)


def test_allow_list_is_still_needed():
    """Each allowed glob matches a module that still has such literals (a stale entry is removed)."""
    for pat in ALLOWED:
        hits = [
            t
            for p in sorted(SRC.rglob("*.py"))
            if fnmatch(p.relative_to(SRC).as_posix(), pat)
            for t in tables_in(p.read_text(encoding="utf-8"))
        ]
        assert hits, f"{pat} is allowed but holds no such literal"


# --- the facts moved into the knowledge base, as their readers see them --------------------------------------


def test_access_sides_are_inherited():
    from hsm.evaluate.judges import functional_sides

    assert functional_sides("bed") == ("front", "left", "right")
    assert functional_sides("crib") == ("left", "right")  # its own, not the parent's
    assert functional_sides("hospital_bed") == ("front", "left", "right")  # the parent bed's
    assert functional_sides("dining_chair") == ("front", "back", "left", "right")
    assert functional_sides("treadmill") == ("back",)
    assert functional_sides("student_desk") == ("front",)  # a desk
    assert functional_sides("mug") == () and functional_sides("painting") == ()
    assert functional_sides("leather couch") == ("front",)  # the head noun's type: a sofa


def test_every_wall_type_has_a_mounting_height():
    from hsm.pipeline.walls import center_height

    kb = knowledge.current()
    walls = [o.name for o in kb if o.kind == "wall"]
    assert len(walls) >= 40
    for name in walls:
        assert kb.inherited(name, "wall_height") is not None, f"{name} has no wall_height"
        assert 0.8 <= center_height(name) <= 2.3, name
    assert center_height("tv") == 1.3 and center_height("clock") == 1.9 and center_height("exit_sign") > 2.0
    assert center_height("poster") == center_height("painting")  # inherited
    assert center_height("theremin") == kb.lexicon.wall_height == 1.55  # unknown: eye level


def test_densities_come_from_types_and_roles():
    from hsm.export.physics import density_for

    kb = knowledge.current()
    assert density_for("sofa") == density_for("loveseat") == 90.0  # own, inherited
    assert density_for("book") == 700.0 and density_for("bookshelf") == kb.lexicon.default_density
    assert density_for("fork") == kb.lexicon.role_densities["tableware"]  # by role
    assert density_for("curtain") == kb.lexicon.role_densities["textile"]
    assert density_for("leather couch") == 90.0  # an unknown phrase goes by its head noun
    assert density_for("theremin") == kb.lexicon.default_density


def test_surround_follows_the_outline():
    from hsm.motifs.grammar import parse_description
    from hsm.motifs.hierarchy import node_to_call

    def call(text: str) -> str:
        return node_to_call(parse_description(text))

    assert call("six chairs around a dining table").startswith("rectangular_perimeter(")
    assert call("four stools around a bar counter").startswith("rectangular_perimeter(")  # a counter's outline
    assert call("four chairs around a table").startswith("surround(")  # a plain table: unknown, a circle
    assert call("a crib with two shelves on each side").startswith("bed_setup(")  # the bed role


def test_place_settings_and_suggested_counts():
    from hsm.pipeline.small import _setting_item, _suggested_amount

    assert _setting_item("plate") and _setting_item("glass") and not _setting_item("cup")
    assert _suggested_amount("plate", [], seats=6) == 6
    assert _suggested_amount("pillow", [], seats=0) == 2 and _suggested_amount("toy", [], seats=0) == 3
    assert _suggested_amount("teddy_bear", [], seats=0) == 1  # not inherited
    assert _suggested_amount("theremin", [], seats=0) == 1


def test_numerals_are_the_lexicons_number_words():
    from hsm.assets.library import style_from_text

    lex = knowledge.current().lexicon
    assert lex.numerals["twelve"] == 12 and "some" not in lex.numerals and "a" not in lex.numerals
    assert style_from_text("bookshelf", ["ten shelves", "bookshelf"]).get("levels") == 10
    assert "levels" not in style_from_text("bookshelf", ["some shelves", "bookshelf"])


def test_on_furniture_words_and_room_preferences(tmp_path):
    from hsm.planner.parse import parse

    def names(text: str) -> list[str]:
        return [o.name for o in parse(text).objects]

    assert names("A bedroom with a bed and a plant.") == ["bed", "plant"]  # on the floor
    assert names("A bedroom with a bed and a small plant.") == ["bed", "potted_plant"]  # "small": on furniture
    assert names("A kitchen with two tables.") == ["dining_table"]  # the room type's prefer
    assert names("An office with a table.") == ["table"]
    (tmp_path / "rooms.yaml").write_text("rooms:\n- name: office\n  prefer: {table: conference_table}\n")
    with knowledge.using([tmp_path]):
        assert names("An office with a table.") == ["conference_table"]
        assert names("An office with a side table.") == ["side_table"]  # only the type's own word


@pytest.mark.parametrize(
    "path,text,message",
    [
        (
            "objects.yaml",
            "objects:\n- name: bed\n  access_sides: [top]\n",
            "access_sides",
        ),
        ("objects.yaml", "objects:\n- name: tv\n  wall_height: 9\n", "wall_height"),
        ("lexicon.yaml", "quantifiers: [umpteen]\n", "quantifiers must be number words"),
        ("lexicon.yaml", "role_densities: {heavy: 900}\n", "unknown role 'heavy'"),
        ("rooms.yaml", "rooms:\n- name: kitchen\n  prefer: {table: hover_table}\n", "prefer"),
    ],
)
def test_new_fields_are_validated(tmp_path, path, text, message):
    (tmp_path / path).write_text(text)
    with pytest.raises(KnowledgeError, match=message):
        with knowledge.using([tmp_path]):
            pass

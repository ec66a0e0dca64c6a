"""The category view of the knowledge base: lookup by head noun, singular, normalize, hierarchy."""

from __future__ import annotations

import pytest

from hsm import categories as cats


@pytest.mark.parametrize(
    "text,expected,how",
    [
        ("bed", "bed", "exact"),
        ("Bookcases", "bookshelf", "exact"),
        ("couch", "sofa", "exact"),
        ("nightstand_2", "nightstand", "exact"),
        ("a large oak dining table", "dining_table", "head"),
        ("fluffy white throw pillows", "pillow", "head"),
        ("l-shaped desk", "l_shaped_desk", "exact"),
        ("cookbooks", "book", "head"),
        ("picture books", "book", "head"),
    ],
)
def test_lookup(text, expected, how):
    c, got = cats.lookup(text)
    assert c is not None and c.name == expected and got == how


@pytest.mark.parametrize("text", ["flux capacitor", "peripherals", "cohesive design"])
def test_unknown_name(text):
    assert cats.lookup(text) == (None, "unknown")


@pytest.mark.parametrize(
    "text,not_this", [("sewing machine", "washing_machine"), ("bar cart", "bar_stool"), ("typewriter", "keyboard")]
)
def test_the_head_noun_decides(text, not_this):
    c, _ = cats.lookup(text)
    assert c is None or c.name != not_this


def test_singular_and_normalize():
    assert cats.singular("shelves") == "shelf" and cats.singular("benches") == "bench"
    assert cats.singular("glass") == "glass" and cats.singular("lamps") == "lamp"
    assert cats.normalize("  Coffee_Table 3 ") == "coffee table"


def test_vocabulary_is_consistent():
    names = cats.names()
    assert len(names) == len(set(names)) >= 60
    for n in names:
        c = cats.get(n)
        assert all(x > 0 for x in c.dims), n
        assert c.parent is None or c.parent in names, (n, c.parent)
    with pytest.raises(KeyError):
        cats.get("nope")

"""The shared category vocabulary: lookup, singular, normalize, hierarchy."""

from __future__ import annotations

import pytest

from hsm import categories as cats


@pytest.mark.parametrize("text,expected,how", [
    ("bed", "bed", "exact"), ("Bookcases", "bookshelf", "exact"), ("couch", "sofa", "exact"),
    ("nightstand_2", "nightstand", "exact"), ("a large oak dining table", "dining_table", "contains"),
    ("fluffy white throw pillows", "pillow", "contains"), ("l-shaped desk", "l_shaped_desk", "exact"),
])
def test_lookup(text, expected, how):
    c, got = cats.lookup(text)
    assert c is not None and c.name == expected and got == how


def test_unknown_name():
    assert cats.lookup("flux capacitor") == (None, "unknown")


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

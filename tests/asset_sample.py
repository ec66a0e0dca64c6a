"""Which categories the per-category asset tests build by default, and which only under ``-m slow``.

Building and ray-casting all 500+ categories takes minutes on two cores; the default suite builds a
deterministic sample: the first category (by name) of every shape family, and the categories the
issues name. ``pytest -m slow`` builds the rest; ``pytest -m ''`` builds every category.
"""

from __future__ import annotations

from collections import defaultdict

import pytest

from hsm import categories as cats
from hsm.assets.procedural import generator_for

KEY = (
    "bed",
    "sofa",
    "bookshelf",
    "nightstand",
    "dining_table",
    "desk",
    "cabinet",
    "tv_stand",
    "coffee_table",
    "shelving_unit",
    "bunk_bed",
    "vending_machine",
    "cash_register",
    "pottery_wheel",
    "hospital_bed",
    "drum_kit",
    "display_case",
    "sewing_machine",
    "bar_cart",
    "typewriter",
    "globe",
    "baby_mobile",
    "gondola_shelving",
    "checkout_counter",
    "lab_bench",
    "fume_hood",
    "reception_desk",
    "china_cabinet",
    "wine_rack",
    "liquor_shelf",
)


def sampled() -> set[str]:
    by_family: dict[str, list[str]] = defaultdict(list)
    for n in cats.names():
        by_family[generator_for(n)[0]].append(n)
    keep = {sorted(names)[0] for names in by_family.values()}
    return keep | {n for n in KEY if n in cats.names()}


def category_params(xfail: dict[str, str] | None = None) -> list:
    """Every category as a pytest param: the sampled ones plain, the others marked ``slow``; ``xfail`` maps a
    category to the reason its check is known to disagree (a strict xfail)."""
    keep = sampled()
    out = []
    for n in cats.names():
        marks = [] if n in keep else [pytest.mark.slow]
        if xfail and n in xfail:
            marks.append(pytest.mark.xfail(strict=True, reason=xfail[n]))
        out.append(pytest.param(n, marks=marks))
    return out

"""Towels are folded on a towel stand's shelf and on a ladder shelf's steps: real, flat support regions."""

from __future__ import annotations

import pytest

from hsm.assets.procedural import generate
from hsm.regions.extract import extract_support_regions


@pytest.mark.parametrize("category, dims", [("towel_rack", (0.6, 1.0, 0.3)), ("towel_ladder", (0.5, 1.6, 0.3))])
def test_towel_hosts_have_a_surface_for_a_folded_towel(category, dims):
    asset = generate(category, dims)
    assert asset.regions, category
    regions = extract_support_regions(asset.mesh)
    assert regions, "the extractor finds the surface the builder made"

    def extent(r):
        xs, zs = [p[0] for p in r.polygon], [p[1] for p in r.polygon]
        return max(xs) - min(xs), max(zs) - min(zs)

    # a folded towel (0.3 x 0.25 m) fits on at least one of them, turned if need be
    assert any(min(extent(r)) >= 0.2 and max(extent(r)) >= 0.3 for r in regions)

"""The asset library's mesh cache must key on the extent too (two beds of one style, two sizes)."""

import numpy as np

from hsm.assets import AssetLibrary


def test_same_style_different_sizes_get_their_own_meshes():
    lib = AssetLibrary()
    small = lib.resolve("bed", (1.0, 0.6, 2.0), seed=0)
    big = lib.resolve("bed", (1.8, 0.6, 2.1), seed=0)
    assert small.ref == big.ref or small.ref.params == big.ref.params
    assert np.allclose(lib.mesh_for(small.ref, small.dimensions).extents, (1.0, 0.6, 2.0))
    assert np.allclose(lib.mesh_for(big.ref, big.dimensions).extents, (1.8, 0.6, 2.1))

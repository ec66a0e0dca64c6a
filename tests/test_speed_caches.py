"""The per-process caches that make scenes fast give the answers of the uncached code and stay bounded."""

from __future__ import annotations

import gc
import weakref

import numpy as np
import trimesh

from hsm.assets import procedural
from hsm.layout import optimizer
from hsm.layout.optimizer import convex_pieces
from hsm.render.post import finish


def test_convex_pieces_keep_no_mesh_alive_and_stay_bounded(monkeypatch):
    m = trimesh.creation.box((1.0, 0.5, 0.25))
    ref = weakref.ref(m)
    first = convex_pieces(m)
    del m
    gc.collect()
    assert ref() is None
    # an equal mesh (another object) gets the same pieces
    again = convex_pieces(trimesh.creation.box((1.0, 0.5, 0.25)))
    assert len(again) == len(first) and all(np.array_equal(a[0], b[0]) for a, b in zip(first, again, strict=True))
    monkeypatch.setattr(optimizer, "PIECES_CACHE_SIZE", 3)
    for k in range(6):
        convex_pieces(trimesh.creation.box((1.0 + k, 1.0, 1.0)))
    assert len(optimizer._PIECES) <= 3


def test_convex_pieces_match_split_and_hull():
    parts = [trimesh.creation.box((0.4, 0.1, 0.4)), trimesh.creation.cylinder(0.05, 0.7, sections=12)]
    parts[1].apply_translation((0.0, -0.4, 0.0))
    mesh = trimesh.util.concatenate(parts)
    assert isinstance(mesh, trimesh.Trimesh)
    got = convex_pieces(mesh)
    want = [c.convex_hull for c in mesh.split(only_watertight=False)]
    assert len(got) == len(want) == 2
    for (v, _n), h in zip(got, want, strict=True):
        assert np.array_equal(v, np.asarray(h.vertices, dtype=float))


def test_collision_manager_with_cached_geometry_names_the_same_pairs():
    a = trimesh.creation.box((1.0, 1.0, 1.0))
    b = trimesh.creation.box((1.0, 1.0, 1.0))  # equal to a, at the same place: a deep overlap
    c = trimesh.creation.box((1.0, 1.0, 1.0)).apply_translation((3.0, 0.0, 0.0))
    plain, cached = trimesh.collision.CollisionManager(), optimizer._Manager()
    for mgr in (plain, cached):
        for name, mesh in (("a", a), ("b", b), ("c", c)):
            mgr.add_object(name, mesh)
    assert cached.in_collision_internal(return_names=True) == plain.in_collision_internal(return_names=True)
    assert cached.in_collision_internal(return_names=True)[1] == {("a", "b")}
    for mgr in (plain, cached):
        mgr.remove_object("a")
    assert cached.in_collision_single(a, return_names=True) == plain.in_collision_single(a, return_names=True)


def test_procedural_assets_are_built_once_and_handed_out_as_copies():
    one = procedural.generate("chair", (0.5, 0.9, 0.5), seed=2)
    one.mesh.apply_translation((5.0, 0.0, 0.0))
    if one.regions:
        one.regions[0].enclosed = not one.regions[0].enclosed
    two = procedural.generate("chair", (0.5, 0.9, 0.5), seed=2)
    fresh = procedural.build("chair", (0.5, 0.9, 0.5), seed=2)
    assert np.array_equal(two.mesh.vertices, fresh.mesh.vertices)
    assert np.array_equal(two.mesh.faces, fresh.mesh.faces)
    assert two.regions == fresh.regions and two.params == fresh.params and two.description == fresh.description
    assert len(procedural._GENERATED) <= procedural.GENERATED_CACHE_SIZE


def test_finish_is_the_plain_formula():
    rng = np.random.default_rng(0)
    item = rng.integers(-1, 6, size=(12, 16)).repeat(2, 0).repeat(2, 1).astype(np.int32)
    rgb = rng.integers(0, 256, size=(24, 32, 3), dtype=np.uint8)
    keys = np.array([1, 2, 3, 3, 5, 6, 0], dtype=np.int32)
    got, ids = finish(rgb, item, keys, 2)
    # the reference: background, outline factor 154/256 on key changes, 2x2 box mean rounded half up
    k = keys[item]
    edge = np.zeros(item.shape, dtype=bool)
    edge[:, 1:] |= k[:, 1:] != k[:, :-1]
    edge[:, :-1] |= k[:, 1:] != k[:, :-1]
    edge[1:, :] |= k[1:, :] != k[:-1, :]
    edge[:-1, :] |= k[1:, :] != k[:-1, :]
    col = np.where((item < 0)[:, :, None], np.array([247, 247, 244], dtype=np.uint16), rgb.astype(np.uint16))
    col = (col * np.where(edge, 154, 256)[:, :, None]) >> 8
    want = (col.reshape(12, 2, 16, 2, 3).sum(axis=(1, 3)) + 2) // 4
    assert np.array_equal(got, want.astype(np.uint8))
    assert np.array_equal(ids, item[1::2, 1::2])

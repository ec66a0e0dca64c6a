"""Axis-aligned first-hit ray casts (hsm.regions.rays) against trimesh's ray tracer."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from hsm.regions.rays import AxisRays, first_hits


def _scene() -> trimesh.Trimesh:
    parts = [trimesh.creation.icosphere(subdivisions=2, radius=0.4), trimesh.creation.box((1.0, 0.05, 0.6))]
    parts[0].apply_translation([0.1, 0.6, -0.05])
    parts.append(trimesh.creation.box((0.05, 1.0, 0.6)))
    parts[-1].apply_translation([-0.45, 0.5, 0])
    m = trimesh.util.concatenate(parts)
    assert isinstance(m, trimesh.Trimesh)
    return m


@pytest.mark.parametrize("axis", [0, 1, 2])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_first_hits_match_trimesh(axis, sign):
    m = _scene()
    o = np.random.default_rng(axis).uniform(m.bounds[0] - 0.1, m.bounds[1] + 0.1, (500, 3))
    d = np.zeros((len(o), 3))
    d[:, axis] = sign
    dist, face = AxisRays(m.triangles).first_hits(o, axis, sign)
    loc, idx, tri = m.ray.intersects_location(o, d, multiple_hits=False)
    ref = np.full(len(o), np.inf)
    ref[idx] = np.einsum("ij,ij->i", loc - o[idx], d[idx])
    assert np.array_equal(np.isfinite(dist), np.isfinite(ref))
    assert np.allclose(dist[np.isfinite(ref)], ref[np.isfinite(ref)], atol=1e-9)
    assert np.array_equal(face >= 0, np.isfinite(dist))
    # the face reported is hit at that distance
    hit = np.flatnonzero(face >= 0)
    p = o[hit] + d[hit] * dist[hit, None]
    closest = trimesh.proximity.closest_point(m, p)[0]
    assert np.allclose(closest, p, atol=1e-9)


def test_edges_and_edge_on_triangles():
    # two triangles sharing the diagonal of a unit square at y = 1; one standing edge-on at x = 2
    tri = np.array(
        [
            [[0, 1, 0], [1, 1, 0], [1, 1, 1]],
            [[0, 1, 0], [1, 1, 1], [0, 1, 1]],
            [[2, 0, 0], [2, 2, 0], [2, 0, 1]],
        ],
        dtype=float,
    )
    o = np.array([[0.5, 0, 0.5], [1.0, 0, 1.0], [0.2, 1.5, 0.3], [2.0, 0, 0.5], [0.5, 0, 1.5]])
    dist, face = first_hits(tri, o, 1)
    assert dist.tolist() == [1.0, 1.0, np.inf, np.inf, np.inf]
    assert face.tolist() == [0, 0, -1, -1, -1]  # on the shared diagonal, corner: the lowest index
    dist, face = first_hits(tri, o, 1, -1.0)
    assert dist[2] == pytest.approx(0.5) and face[2] == 1
    assert first_hits(tri, np.zeros((0, 3)), 1)[0].shape == (0,)


def test_limiting_faces_to_those_that_can_be_hit_changes_nothing():
    m = _scene()
    rays = AxisRays(m.triangles)
    y = 0.45
    o = np.column_stack([np.linspace(-0.6, 0.6, 50), np.full(50, y), np.linspace(-0.3, 0.3, 50)])
    spans = np.flatnonzero((m.triangles[:, :, 1].min(axis=1) <= y) & (m.triangles[:, :, 1].max(axis=1) >= y))
    for axis, sign in ((0, 1.0), (0, -1.0), (2, 1.0), (2, -1.0)):
        d0, f0 = rays.first_hits(o, axis, sign)
        d1, f1 = rays.first_hits(o, axis, sign, faces=spans)
        assert np.array_equal(d0, d1) and np.array_equal(f0, f1)
        assert np.isfinite(d0).any()


def test_inner_edges_are_hit_and_outlines_grazed_with_neighbors():
    # a unit square at y = 1 in two triangles sharing its diagonal (x = z), facing up, and its copy
    # at y = 2: rays on the diagonal hit; rays on the outline graze it and miss
    sq = np.array([[0, 1, 0], [1, 1, 0], [1, 1, 1], [0, 1, 1]], dtype=float)
    tri = np.array([sq[[0, 2, 1]], sq[[0, 3, 2]], (sq + [0, 1, 0])[[0, 2, 1]], (sq + [0, 1, 0])[[0, 3, 2]]])
    neighbors = np.array([[-1, -1, 1], [-1, 0, -1], [-1, -1, 3], [-1, 2, -1]])  # across the diagonal
    on_diagonal = np.array([[0.25, 0, 0.25], [0.5, 0, 0.5], [0.9, 0, 0.9]])
    outline = np.array([[0.5, 0, 0.0], [1.0, 0, 0.5], [0.0, 0, 0.3], [0.0, 0, 0.0], [1.0, 0, 1.0]])
    inside = np.array([[0.3, 0, 0.6], [0.7, 0, 0.2]])
    rays = AxisRays(tri, neighbors=neighbors)
    d, f = rays.first_hits(on_diagonal, 1)
    assert np.allclose(d, 1.0) and set(f.tolist()) <= {0, 1}
    d, f = rays.first_hits(on_diagonal + [0, 3, 0], 1, -1.0)  # down from above: the upper square
    assert np.allclose(d, 1.0) and set(f.tolist()) <= {2, 3}
    assert np.isinf(rays.first_hits(outline, 1)[0]).all()
    assert np.allclose(rays.first_hits(inside, 1)[0], 1.0)
    assert np.allclose(AxisRays(tri).first_hits(outline, 1)[0], 1.0)  # without neighbours every edge counts
    alone = AxisRays(tri[:1], neighbors=np.full((1, 3), -1))  # one triangle: the diagonal is its outline
    assert np.isinf(alone.first_hits(on_diagonal, 1)[0]).all()

"""Robust mesh input for region extraction: load files, flatten scenes, repair.

``load_mesh_file`` reads glb/gltf/obj/ply/stl (plus whatever else trimesh
reads), applies every scene node transform, and returns one Y-up
:class:`trimesh.Trimesh`. ``prepare_mesh`` makes a mesh safe to cluster:
finite vertices, merged duplicates, no degenerate or repeated faces, and a
consistent outward winding per connected part.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from ..errors import InputError

UpAxis = Literal["auto", "y", "z"]
MESH_SUFFIXES = {".glb", ".gltf", ".obj", ".ply", ".stl", ".off", ".dae", ".3mf"}
Y_UP_FORMATS = {".glb", ".gltf"}  # glTF mandates +Y up
Z_TO_Y = np.array([[1.0, 0, 0, 0], [0, 0, 1.0, 0], [0, -1.0, 0, 0], [0, 0, 0, 1.0]])
"""Rotation of -90° about +X taking a Z-up file to +Y up: (x, y, z) -> (x, z, -y)."""


def load_mesh_file(path: str | Path, up: UpAxis = "auto") -> trimesh.Trimesh:
    """Load a mesh file as one Y-up triangle mesh in the file's own units and origin.

    Scenes are flattened with their node transforms. ``up="auto"`` trusts glTF
    (Y-up by specification) and otherwise guesses Z-up from the geometry (see
    :func:`guess_up_axis`); a Z-up mesh is turned Y-up by ``(x, y, z) -> (x, z, -y)``.
    Raises :class:`InputError` with a one-line message for unreadable input.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"mesh file not found: {p}")
    if p.suffix.lower() not in MESH_SUFFIXES:
        raise InputError(
            f"unsupported mesh format {p.suffix or '(none)'!r}; use one of {', '.join(sorted(MESH_SUFFIXES))}"
        )
    try:
        loaded = trimesh.load(str(p), force="scene", process=False)
    except Exception as e:  # noqa: BLE001 - any parser failure is bad input
        raise InputError(
            f"cannot read mesh file {p.name}: {type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''}"
        ) from None
    if not isinstance(loaded, trimesh.Scene):
        loaded = trimesh.Scene(loaded)
    mesh = as_trimesh(loaded)
    if up == "auto":
        up = "y" if p.suffix.lower() in Y_UP_FORMATS else guess_up_axis(mesh)
    if up == "z":
        mesh.apply_transform(Z_TO_Y)
    return mesh


def as_trimesh(obj: trimesh.Trimesh | trimesh.Scene) -> trimesh.Trimesh:
    """One triangle mesh from a mesh or a scene (node transforms applied; points and paths skipped)."""
    if isinstance(obj, trimesh.Trimesh):
        return trimesh.Trimesh(
            vertices=np.asarray(obj.vertices, dtype=float), faces=np.asarray(obj.faces), process=False
        )
    if not isinstance(obj, trimesh.Scene):
        raise InputError(f"expected a triangle mesh or scene, got {type(obj).__name__}")
    verts, faces, off = [], [], 0
    for node in obj.graph.nodes_geometry:
        transform, geom_name = obj.graph[node]
        g = obj.geometry.get(geom_name)
        if not isinstance(g, trimesh.Trimesh) or len(g.faces) == 0:
            continue
        v = trimesh.transform_points(np.asarray(g.vertices, dtype=float), transform)
        verts.append(v)
        faces.append(np.asarray(g.faces, dtype=np.int64) + off)
        off += len(v)
    if not faces:
        raise InputError("the file holds no triangle geometry")
    return trimesh.Trimesh(vertices=np.concatenate(verts), faces=np.concatenate(faces), process=False)


def guess_up_axis(mesh: trimesh.Trimesh) -> Literal["y", "z"]:
    """Guess whether a mesh of unknown convention is Y-up or Z-up.

    Furniture stands on its lowest points: along the true up axis the bottom
    1 % of the height holds contact points spread over a good part of the
    footprint (feet, plinth). We score each candidate axis by the convex-hull
    area of those bottom points relative to the footprint box and keep Y
    unless Z is clearly better (25 % more).
    """
    v = np.asarray(mesh.vertices, dtype=float)
    scores = {}
    for axis, (a, b) in (("y", (0, 2)), ("z", (0, 1))):
        k = 1 if axis == "y" else 2
        lo, span = v[:, k].min(), np.ptp(v[:, k])
        base = v[v[:, k] <= lo + 0.01 * max(span, 1e-9)][:, [a, b]]
        foot = max(float(np.prod(np.ptp(v[:, [a, b]], axis=0))), 1e-12)
        scores[axis] = _hull_area(base) / foot
    return "z" if scores["z"] > 1.25 * scores["y"] + 1e-6 else "y"


def _hull_area(pts: np.ndarray) -> float:
    import shapely

    if len(pts) < 3:
        return 0.0
    return float(shapely.MultiPoint(pts).convex_hull.area)


def prepare_mesh(mesh: trimesh.Trimesh | trimesh.Scene) -> trimesh.Trimesh:
    """A cleaned copy ready for clustering; raises :class:`InputError` if nothing usable is left.

    Drops faces with non-finite vertices, merges duplicate vertices (so
    neighbouring faces share edges), removes degenerate and repeated faces, and
    makes the winding consistent and outward per connected part
    (:func:`orient_outward`), so flipped or mixed normals do not matter.

    The steps are trimesh's (``merge_vertices``, ``nondegenerate_faces(height=1e-9)``,
    ``unique_faces``, ``remove_unreferenced_vertices``, ``face_adjacency``) done on plain
    arrays: the same vertices, faces and adjacency, without the bookkeeping of a mesh object
    per step. The mesh's cache holds the triangles, their cross products, face normals and areas
    (as trimesh computes them), the face adjacency and the connected parts (:func:`parts`).
    """
    if isinstance(mesh, trimesh.Trimesh):
        v, f = np.asarray(mesh.vertices, dtype=float), np.asarray(mesh.faces, dtype=np.int64)
    else:
        m0 = as_trimesh(mesh)
        v, f = np.asarray(m0.vertices, dtype=float), np.asarray(m0.faces, dtype=np.int64)
    if len(f) == 0:
        raise InputError("mesh has no faces")
    if f.min() < 0 or f.max() >= len(v):
        raise InputError("mesh faces refer to missing vertices")
    finite = np.isfinite(v).all(axis=1)
    if not finite.all():
        f = f[finite[f].all(axis=1)]
    if len(f) == 0:
        raise InputError("mesh has no faces with finite vertices")
    used = np.zeros(len(v), dtype=bool)
    used[f] = True
    if not used.all():
        rank = np.cumsum(used) - 1  # as np.unique(f, return_inverse=True), without the sort
        v, f = v[used], rank[f]
    v, f = _merge_vertices(v, f)
    tri = np.take(v, f, axis=0)
    cross = _cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 1])  # trimesh.triangles.cross
    keep = _nondegenerate(tri, cross, 1e-9)
    if not keep.all():
        f, tri, cross = np.compress(keep, f, axis=0), np.compress(keep, tri, axis=0), np.compress(keep, cross, axis=0)
    first = _first_unique_faces(f, len(v))
    if first is not None:
        f, tri, cross = np.take(f, first, axis=0), np.take(tri, first, axis=0), np.take(cross, first, axis=0)
    referenced = np.zeros(len(v), dtype=bool)
    referenced[f] = True
    if not referenced.all():
        v, f = np.compress(referenced, v, axis=0), np.take(np.cumsum(referenced) - 1, f)
    if len(f) == 0:
        raise InputError("mesh has no non-degenerate faces")
    adj, edges, same_way = _face_adjacency(f, len(v))
    unoriented = f
    f, part = _orient_faces(v, f, adj, ~same_way, tri)
    m = trimesh.Trimesh(vertices=v, faces=f, process=False)
    m._cache.verify()
    changed = np.flatnonzero((f != unoriented).any(axis=1))  # faces whose corners were reordered
    if len(changed):
        tri[changed] = np.take(v, f[changed], axis=0)
        t = tri[changed]
        cross[changed] = _cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 1])
    normals, valid = trimesh.triangles.normals(crosses=cross)
    if not valid.all():
        padded = np.zeros((len(f), 3))
        padded[valid] = normals
        normals = padded
    m._cache.cache.update(
        {
            "face_adjacency": adj,
            "face_adjacency_edges": edges,
            "triangles": tri,
            "triangles_cross": cross,
            "face_normals": normals,
            "area_faces": np.sqrt(_dot3(cross, cross)) / 2.0,
            PARTS: part,
        }
    )
    return m


def _nondegenerate(tri: np.ndarray, cross: np.ndarray, height: float) -> np.ndarray:
    """``trimesh.triangles.nondegenerate(tri, height=height)`` given the triangles' cross products:
    both sides of each triangle's oriented box (twice the area over each of the two edges from the
    first corner) exceed ``height``."""
    area = np.sqrt(_dot3(cross, cross)) / 2.0
    ok = np.ones(len(tri), dtype=bool)
    for j in (1, 2):
        e = tri[:, j] - tri[:, 0]
        length = np.sqrt(_dot3(e, e))
        side = np.zeros(len(tri))
        nz = length > trimesh.tol.merge
        side[nz] = (area[nz] * 2) / length[nz]
        ok &= side > height
    return ok


def _merge_vertices(v: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``trimesh.Trimesh.merge_vertices(merge_tex=True, merge_norm=True)`` on arrays (every vertex
    referenced): vertices equal at ``tol.merge`` digits become the first of them, in order of first
    occurrence. Equal rows are found by sorting a hash of the rounded coordinates (checked: a
    collision falls back to sorting the rows themselves)."""
    digits = trimesh.util.decimal_to_digits(trimesh.tol.merge)
    q = (v * (10**digits)).round().astype(np.int64)
    with np.errstate(over="ignore"):
        h = q[:, 0] * np.int64(-7046029254386353131) + q[:, 1] * np.int64(3874134067223209549) + q[:, 2]
    order = np.argsort(h)
    qs = np.take(q, order, axis=0)
    new = np.ones(len(q), dtype=bool)
    new[1:] = h[order[1:]] != h[order[:-1]]
    dup = np.flatnonzero(~new[1:])  # rows equal in hash to the one before
    if (np.take(qs, dup + 1, axis=0) != np.take(qs, dup, axis=0)).any():  # a hash collision (practically never)
        order = np.lexsort((q[:, 2], q[:, 1], q[:, 0]))
        qs = np.take(q, order, axis=0)
        new[1:] = (qs[1:] != qs[:-1]).any(axis=1)
    if new.all():
        return v, f
    starts = np.flatnonzero(new)
    first = np.minimum.reduceat(order, starts)  # first occurrence of each distinct row
    group = np.cumsum(new) - 1
    by_first = np.argsort(first)
    rank = np.empty(len(first), dtype=np.int64)
    rank[by_first] = np.arange(len(first))
    inverse = np.empty(len(q), dtype=np.int64)
    inverse[order] = rank[group]
    return np.take(v, first[by_first], axis=0), np.take(inverse, f)


def _sorted3(f: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The three vertex indices of each face in ascending order (as ``np.sort(f, axis=1)``)."""
    a, b, c = f[:, 0], f[:, 1], f[:, 2]
    lo, hi = np.minimum(np.minimum(a, b), c), np.maximum(np.maximum(a, b), c)
    return lo, a + b + c - lo - hi, hi


def _first_unique_faces(f: np.ndarray, n_vertices: int) -> np.ndarray | None:
    """``trimesh.Trimesh.unique_faces``: the first occurrence of every face (as a set of vertices),
    or ``None`` when no face repeats."""
    lo, mid, hi = _sorted3(f)
    if n_vertices**3 >= 2**62:
        s = np.column_stack([lo, mid, hi])
        idx = np.asarray(trimesh.grouping.unique_rows(s)[0])
        return None if len(idx) == len(f) else np.sort(idx)
    key = (lo * n_vertices + mid) * n_vertices + hi
    ks = np.sort(key)
    if (ks[1:] != ks[:-1]).all():
        return None
    return np.sort(np.unique(key, return_index=True)[1])


def _face_adjacency(f: np.ndarray, n_vertices: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``trimesh.graph.face_adjacency(return_edges=True)`` of faces ``f`` (no repeated vertex in a face):
    pairs of faces (sorted) sharing an edge that exactly two faces have, in trimesh's order (by the
    edge's larger, then smaller vertex), the edges (sorted vertex pairs), and whether the two faces
    run their edge the same way (then their windings disagree)."""
    u = f.ravel()  # edge j of face i runs from corner j to corner j + 1 (mod 3): rows 3 i + j
    w = f[:, [1, 2, 0]].ravel()
    lo, hi = np.minimum(u, w), np.maximum(u, w)
    n_edges = len(u)
    bits = max(int(n_edges - 1).bit_length(), 1)
    if n_vertices >= 2**31 - 1 or float(n_vertices) ** 2 * 2.0**bits >= 2**62:
        adj, e = trimesh.graph.face_adjacency(f, return_edges=True)
        return adj, e, _runs(f[adj[:, 0]], e) == _runs(f[adj[:, 1]], e)
    key = ((hi * n_vertices + lo) << bits) | np.arange(n_edges)  # the edge, then its row: one plain sort
    ks = np.sort(key)
    edge_key, order = ks >> bits, ks & ((1 << bits) - 1)
    start = np.flatnonzero(np.r_[True, edge_key[1:] != edge_key[:-1]])
    count = np.diff(np.r_[start, n_edges])
    two = start[count == 2]
    g0, g1 = np.take(order, two), np.take(order, two + 1)
    face_of = np.repeat(np.arange(len(f)), 3)
    a, b = np.take(face_of, g0), np.take(face_of, g1)  # the face of each edge
    ok = a != b
    if not ok.all():
        g0, g1, a, b = g0[ok], g1[ok], a[ok], b[ok]
    adjacency = np.column_stack([np.minimum(a, b), np.maximum(a, b)])
    forward = u < w  # the face runs its edge from the smaller vertex
    same_way = np.take(forward, g0) == np.take(forward, g1)
    return adjacency, np.column_stack([np.take(lo, g0), np.take(hi, g0)]), same_way


def orient_outward(m: trimesh.Trimesh) -> None:
    """Make the winding consistent and outward on every connected part (in place, vectorised).

    Consistency is a two-colouring: faces ``a`` and ``b`` sharing an edge must
    run it in opposite directions. On the doubled graph whose nodes are
    (face, flipped?) the edge links equal states when the pair agrees and
    opposite states when it does not; the component of (root, unflipped)
    then tells every face of the part whether to flip. A part whose signed
    volume (about its own centroid) is negative is turned inside out; a sheet
    without volume (a single-sided board) is turned to face upwards.
    Non-orientable parts keep the states reached from their root.
    """
    f = np.asarray(m.faces)
    adj, edges = m.face_adjacency, m.face_adjacency_edges
    agree = _runs(f[adj[:, 0]], edges) != _runs(f[adj[:, 1]], edges) if len(adj) else np.ones(0, dtype=bool)
    faces, part = _orient_faces(np.asarray(m.vertices, dtype=float), f, adj, agree)
    # flipping windings keeps which faces share which edges: keep the adjacency trimesh already built
    kept = {k: m._cache.cache[k] for k in ("face_adjacency", "face_adjacency_edges") if k in m._cache.cache}
    m.faces = faces
    m._cache.verify()
    m._cache.cache.update(kept)
    m._cache.cache[PARTS] = part


def _orient_faces(
    v: np.ndarray, f: np.ndarray, adj: np.ndarray, agree: np.ndarray, tri: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`orient_outward` on arrays: the reoriented faces and the connected part of each face
    (labels in order of each part's lowest face), given the face adjacency ``adj`` and whether each
    pair's windings ``agree`` (they run their shared edge in opposite directions); ``tri``: the
    faces' corners ``v[f]`` when known."""
    f = f.copy()
    n = len(f)
    if len(adj) and agree.all():
        # already consistent (the common case): the parts are the components of the face graph itself
        # (labelled in order of their lowest face, as below) and no face flips
        part = connected_components(
            coo_matrix((np.ones(len(adj)), (adj[:, 0], adj[:, 1])), shape=(n, n)), directed=False
        )[1]
        _outward(v, f, part, tri)
        return f, part
    if len(adj):
        a, b = adj[:, 0], adj[:, 1]
        src = np.concatenate([a, a + n, a, a + n])
        dst = np.concatenate([b, b + n, b + n, b])
        keep = np.concatenate([agree, agree, ~agree, ~agree])
        lab2 = connected_components(
            coo_matrix((np.ones(keep.sum()), (src[keep], dst[keep])), shape=(2 * n, 2 * n)), directed=False
        )[1]
    else:
        lab2 = np.arange(2 * n)
    # every face of a part has the same pair {comp(f, 0), comp(f, 1)}: its smaller label names the part
    part = np.unique(np.minimum(lab2[:n], lab2[n:]), return_inverse=True)[1]
    order = np.argsort(part, kind="stable")
    first = np.r_[0, np.flatnonzero(np.diff(part[order])) + 1]
    root = np.empty(part.max() + 1, dtype=np.int64)
    root[part[order[first]]] = order[first]  # lowest face index of each part
    flip = (lab2[np.arange(n) + n] == lab2[root[part]]) & (lab2[np.arange(n)] != lab2[root[part]])
    f[flip] = f[flip][:, ::-1]
    _outward(v, f, part)
    return f, part


def _outward(v: np.ndarray, f: np.ndarray, part: np.ndarray, tri: np.ndarray | None = None) -> None:
    """Turn parts (labels ``part``, consistently wound faces ``f``, changed in place; ``tri``: their
    corners, when known) of negative volume inside out; sheets up."""
    if tri is None:
        tri = np.take(v, f, axis=0)
    fc = (tri[:, 0] + tri[:, 1] + tri[:, 2]) / 3.0
    count = np.bincount(part)
    centre = np.stack([np.bincount(part, weights=fc[:, j]) for j in range(3)], axis=1) / count[:, None]
    t = tri - np.take(centre, part, axis=0)[:, None, :]
    cr = _cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])  # 2 × area × normal, after the flips
    vol = np.bincount(part, weights=np.einsum("ij,ij->i", t[:, 0], _cross(t[:, 1], t[:, 2])))
    area = np.bincount(part, weights=np.linalg.norm(cr, axis=1)) / 2
    up = np.bincount(part, weights=cr[:, 1]) / 2
    # a sheet (no enclosed volume: a single-sided board) has no outside; face it upwards
    sheet = np.abs(vol) / 6 <= 1e-6 * area**1.5
    inv = np.where(sheet, up < 0, vol < 0)
    if inv.any():
        inv = inv[part]
        f[inv] = f[inv][:, ::-1]


PARTS = "_hsm_parts"
"""Cache key of the connected parts (face labels) that :func:`prepare_mesh` found."""


def parts(m: trimesh.Trimesh) -> np.ndarray | None:
    """Connected part per face (labels in order of each part's lowest face, as
    ``scipy.sparse.csgraph.connected_components`` of the face adjacency gives them) when
    :func:`prepare_mesh` made ``m`` and it has not changed since; else ``None``."""
    m._cache.verify()
    p = m._cache.cache.get(PARTS)
    return None if p is None or len(p) != len(m.faces) else np.asarray(p)


def _dot3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot product of ``(n, 3)`` arrays summed left to right, as ``(a * b).sum(axis=1)``."""
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of ``(n, 3)`` arrays, as ``np.cross`` computes it (same operations)."""
    out = np.empty(a.shape)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _runs(faces: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Whether each face (row) runs its shared edge ``(u, v)`` from u to v."""
    u, v = edges[:, 0:1], edges[:, 1:2]
    nxt = np.roll(faces, -1, axis=1)
    return ((faces == u) & (nxt == v)).any(axis=1)

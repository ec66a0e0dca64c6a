"""Physics of an exported object: convex collision pieces, mass, centre of mass, inertia and contact material.

Procedural assets are assembled from convex-ish parts (boxes, cylinders, lathed
profiles), so the convex hull of each part is an exact-enough convex
decomposition that keeps shelves and drawers open. A mesh without part
information (an asset-pack model) is split into connected pieces; a piece that
is far from convex goes through CoACD (``coacd``; V-HACD from ``vhacdx`` when it
is missing), cached per mesh in the user's cache folder (``<cache>/coacd``, see :mod:`hsm.cache`).

The mass is the category's density times the mesh's volume; the centre of mass
and the inertia tensor come from the mesh too (trimesh). A mesh that is not
watertight takes them from its convex hull, and :attr:`ObjectPhysics.notes` says so.
An articulated object is split into links (its body and each door, drawer and lid),
each with its own pieces and mass properties. All in the asset's own frame, metres.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial import ConvexHull, QhullError

from .. import categories as cats
from .. import knowledge
from ..scene import Joint

MIN_THICKNESS = 0.002
"""Metres; a flat part's collider is a box at least this thick."""
CONVEX_ENOUGH = 0.8
"""A connected piece whose volume is at least this fraction of its hull's keeps its hull."""
MAX_VHACD_HULLS = 16
MIN_MASS, MAX_MASS = 0.02, 400.0
"""Kilograms."""


COACD_THRESHOLD = 0.05
"""CoACD's concavity threshold (lower: more, tighter hulls)."""


@dataclass
class LinkPhysics:
    """One rigid link of an object: its body, or a door, drawer or lid."""

    name: str
    mesh: trimesh.Trimesh
    """The link's visual mesh, asset frame."""
    hulls: list[trimesh.Trimesh]
    mass: float
    """kg."""
    com: np.ndarray
    """Centre of mass, asset frame, metres."""
    inertia: np.ndarray
    """3x3 inertia tensor about the centre of mass, asset axes, kg m²."""
    volume: float
    from_hull: bool = False
    """Volume and inertia come from the convex hull: the mesh is not watertight."""


@dataclass
class ObjectPhysics:
    hulls: list[trimesh.Trimesh]
    """Convex collision pieces, asset frame."""
    volume: float
    """m³ of material used for the mass (the mesh's volume, its convex hull's when not watertight)."""
    density: float
    """kg/m³ prior for the category."""
    mass: float
    """kg, ``density * volume`` clamped to [MIN_MASS, MAX_MASS]."""
    material: str = "wood"
    friction: float = 0.5
    restitution: float = 0.2
    links: list[LinkPhysics] = field(default_factory=list)
    """The body first, then one link per joint, in the order of the joints."""
    notes: list[str] = field(default_factory=list)
    """What a user should know: volumes taken from a convex hull."""

    @property
    def com(self) -> np.ndarray:
        """Centre of mass of the whole object, asset frame."""
        m = np.array([lk.mass for lk in self.links])
        return np.asarray((np.stack([lk.com for lk in self.links]) * m[:, None]).sum(axis=0) / m.sum())


def density_for(category: str) -> float:
    """Density prior (kg/m³) of a category: the knowledge base's ``density`` of its type (or a parent's), else
    of its roles (textiles, tableware, ...), else of wooden furniture (550). A name the knowledge base does not
    know exactly goes by its head noun ("leather couch": a sofa)."""
    kb = knowledge.current()
    if category in kb:
        return kb.density(category)
    cat, _ = cats.lookup(category)
    return kb.density(cat.name) if cat is not None else kb.lexicon.default_density


def _hull(points: np.ndarray) -> trimesh.Trimesh:
    """Convex hull of ``points`` with outward winding; flat or degenerate sets get a thin box."""
    pts = np.unique(np.round(np.asarray(points, dtype=float), 7), axis=0)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    if len(pts) >= 4 and np.min(hi - lo) >= MIN_THICKNESS:
        try:
            qh = ConvexHull(pts)
        except QhullError:
            qh = None
        if qh is not None and qh.volume > 0:
            used, faces = np.unique(qh.simplices, return_inverse=True)
            faces = faces.reshape(-1, 3)
            v = pts[used]
            tri = v[faces]
            n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
            flip = np.einsum("ij,ij->i", n, qh.equations[:, :3]) < 0
            faces[flip] = faces[flip][:, ::-1]
            return trimesh.Trimesh(vertices=v, faces=faces, process=False)
    ext = np.maximum(hi - lo, MIN_THICKNESS)
    return trimesh.creation.box(extents=ext, transform=trimesh.transformations.translation_matrix((lo + hi) / 2))


def hull_volume(h: trimesh.Trimesh) -> float:
    """m³ enclosed by a closed, outward-wound mesh (divergence theorem)."""
    tri = np.asarray(h.vertices)[np.asarray(h.faces)]
    return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6.0)


def convex_pieces(mesh: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """Convex collision pieces of ``mesh`` (one per procedural part, else per connected piece)."""
    face_part = mesh.metadata.get("face_part")
    if face_part is not None and len(face_part) == len(mesh.faces):
        parts = np.asarray(face_part)
        return [_hull(mesh.vertices[np.unique(mesh.faces[parts == k])]) for k in np.unique(parts)]
    out = []
    for piece in mesh.split(only_watertight=False) or [mesh]:
        hull = _hull(piece.vertices)
        if piece.is_watertight and piece.volume < CONVEX_ENOUGH * hull_volume(hull):
            out.extend(_decompose(piece) or [hull])
        else:
            out.append(hull)
    return out


def coacd_cache_dir() -> Path | None:
    """``<user cache>/coacd`` (:func:`hsm.cache.cache_root`), or None when caches are off."""
    from ..cache import cache_root

    root = cache_root()
    return None if root is None else root / "coacd"


def _decompose(piece: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """Convex pieces of a far-from-convex mesh: CoACD (cached per mesh), else V-HACD."""
    try:
        import coacd
    except ImportError:
        return _vhacd(piece)
    v = np.ascontiguousarray(piece.vertices, dtype=np.float64)
    f = np.ascontiguousarray(piece.faces, dtype=np.int32)
    key = hashlib.sha256(v.tobytes() + f.tobytes() + repr(COACD_THRESHOLD).encode()).hexdigest()[:32]
    folder = coacd_cache_dir()
    path = (folder or Path(".")) / f"{key}.npz"
    if folder is not None and path.is_file():
        with np.load(path) as z:
            return [_hull(z[f"v{k}"]) for k in range(int(z["n"]))]
    coacd.set_log_level("error")
    parts = coacd.run_coacd(coacd.Mesh(v, f), threshold=COACD_THRESHOLD, max_convex_hull=MAX_VHACD_HULLS, seed=0)
    hulls = [np.asarray(pv, dtype=float) for pv, _ in parts]
    if folder is None:
        return [_hull(h) for h in hulls]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp.npz")
        arrays: dict[str, np.ndarray] = {"n": np.asarray(len(hulls)), **{f"v{k}": h for k, h in enumerate(hulls)}}
        np.savez(tmp, **arrays)  # type: ignore[arg-type]
        os.replace(tmp, path)
    except OSError:
        pass  # a read-only cache only costs time
    return [_hull(h) for h in hulls]


def _vhacd(piece: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    try:
        import vhacdx  # noqa: F401  (trimesh's V-HACD binding)
    except ImportError:
        return []
    parts = trimesh.decomposition.convex_decomposition(piece, maxConvexHulls=MAX_VHACD_HULLS)
    parts = parts if isinstance(parts, list) else [parts]
    return [_hull(np.asarray(p["vertices"] if isinstance(p, dict) else p.vertices)) for p in parts]


def material_for(category: str, style_material: str | None = None) -> str:
    """The contact material of an object: its asset's style material when the table knows it, else the material
    of its first role in ``role_materials``, else the default (``materials.yaml``)."""
    table = knowledge.materials()
    if style_material in table.materials:
        return str(style_material)
    kb = knowledge.current()
    name = category if category in kb else (getattr(cats.lookup(category)[0], "name", None))
    if name is not None and name in kb.objects:
        for role, mat in table.role_materials.items():
            if kb.has_role(name, role):
                return mat
    return table.default


def _submesh(mesh: trimesh.Trimesh, faces: np.ndarray) -> trimesh.Trimesh:
    used, inv = np.unique(mesh.faces[faces], return_inverse=True)
    sub = trimesh.Trimesh(vertices=mesh.vertices[used], faces=inv.reshape(-1, 3), process=False)
    colors = getattr(mesh.visual, "face_colors", None)
    if colors is not None and len(colors) == len(mesh.faces):
        sub.visual.face_colors = np.asarray(colors)[faces]  # type: ignore[union-attr]
    fp = mesh.metadata.get("face_part")
    if fp is not None and len(fp) == len(mesh.faces):
        sub.metadata["face_part"] = np.asarray(fp)[faces]
        sub.metadata["parts"] = mesh.metadata.get("parts")
    return sub


HOLLOW_PARTS = ("carcass", "body", "cabinet", "tank", "pedestal")
"""Procedural part names of casework and appliance bodies: built as solid blocks, made of panels."""
SHELL_T = 0.018
"""Metres; the panel thickness of a hollow body."""
SHELL_MIN = 0.15
"""Metres; a box part at least this big along every axis is a hollow body, when named as one."""
SHELL_INERTIA = 5.0 / 3.0
"""Inertia of a thin shell over that of the solid of the same mass (exact for a sphere)."""


def _solid(m: trimesh.Trimesh) -> tuple[float, np.ndarray, np.ndarray] | None:
    if not len(m.faces) or not m.is_watertight:
        return None
    v = float(m.volume)
    if abs(v) <= 1e-12:
        return None
    if v < 0:
        m = m.copy()
        m.invert()
    return abs(v), np.asarray(m.center_mass, dtype=float), np.asarray(m.moment_inertia, dtype=float)


def _part_mass(mesh: trimesh.Trimesh, name: str) -> tuple[float, np.ndarray, np.ndarray] | None:
    """Unit-density volume, centre of mass and inertia of one procedural part; a big box named as a body is a
    hollow shell of ``SHELL_T`` panels."""
    solid = _solid(mesh)
    if solid is None:
        return None
    v, c, inertia = solid
    lo, hi = mesh.bounds
    ext = hi - lo
    if name in HOLLOW_PARTS and ext.min() >= SHELL_MIN and abs(v - float(np.prod(ext))) <= 0.02 * v:
        shell = float(mesh.area) * SHELL_T
        if shell < v:
            return shell, c, inertia * (shell / v) * SHELL_INERTIA
    return v, c, inertia


def _combine(pieces: list[tuple[float, np.ndarray, np.ndarray]]) -> tuple[float, np.ndarray, np.ndarray]:
    """Total volume, centre and inertia about it of pieces (parallel-axis theorem)."""
    vol = sum(p[0] for p in pieces)
    com = sum(p[0] * p[1] for p in pieces) / vol
    inertia = np.zeros((3, 3))
    for v, c, i in pieces:
        d = c - com
        inertia += i + v * (float(d @ d) * np.eye(3) - np.outer(d, d))
    return float(vol), np.asarray(com, dtype=float), inertia


def mass_properties(mesh: trimesh.Trimesh, hulls: list[trimesh.Trimesh]) -> tuple[float, np.ndarray, np.ndarray, bool]:
    """Volume (m³), centre of mass and inertia tensor about it for unit density, and whether they come from the
    convex hull (the mesh is not watertight or encloses no volume). A procedural mesh sums its parts, with
    casework and appliance bodies as hollow shells."""
    fp, names = mesh.metadata.get("face_part"), mesh.metadata.get("parts")
    if fp is not None and names is not None and len(fp) == len(mesh.faces):
        fp = np.asarray(fp)
        pieces: list[tuple[float, np.ndarray, np.ndarray]] = []
        for k in np.unique(fp):
            sub = _submesh(mesh, np.nonzero(fp == k)[0])
            got = _part_mass(sub, str(names[k]))
            if got is None:
                pieces = []
                break
            pieces.append(got)
        if pieces:
            return (*_combine(pieces), False)
    solid = _solid(mesh)
    if solid is not None:
        return (*solid, False)
    pts = np.concatenate([h.vertices for h in hulls]) if hulls else np.asarray(mesh.vertices)
    hull = _hull(pts)
    v = max(hull_volume(hull), 1e-9)
    return v, np.asarray(hull.center_mass, dtype=float), np.asarray(hull.moment_inertia, dtype=float), True


def object_physics(
    mesh: trimesh.Trimesh, category: str, joints: list[Joint] | None = None, style_material: str | None = None
) -> ObjectPhysics:
    """Collision pieces, mass properties and contact material of one object's mesh (asset frame, metres);
    with ``joints``, split into its body and moving links."""
    from ..assets.articulation import link_of_faces

    joints = joints or []
    rho = density_for(category)
    owner = link_of_faces(mesh, joints) if joints else np.zeros(len(mesh.faces), dtype=int)
    names = ["body", *(j.child for j in joints)]
    raw = []
    for i, name in enumerate(names):
        faces = np.nonzero(owner == i)[0]
        if len(faces) == 0:
            continue
        sub = _submesh(mesh, faces) if joints else mesh
        hulls = convex_pieces(sub)
        raw.append((name, sub, hulls, *mass_properties(sub, hulls)))
    volume = float(sum(r[3] for r in raw))
    mass = float(np.clip(rho * volume, MIN_MASS, MAX_MASS))
    scale = mass / max(volume, 1e-12)  # kg per m³ after the clamp
    links = [
        LinkPhysics(name=n, mesh=sub, hulls=h, mass=scale * v, com=c, inertia=scale * inertia, volume=v, from_hull=fh)
        for n, sub, h, v, c, inertia, fh in raw
    ]
    notes = [
        f"{lk.name}: volume and inertia from its convex hull (the mesh is not watertight)"
        for lk in links
        if lk.from_hull
    ]
    mat = material_for(category, style_material)
    props = knowledge.materials().materials[mat]
    return ObjectPhysics(
        hulls=[h for lk in links for h in lk.hulls],
        volume=volume,
        density=rho,
        mass=mass,
        material=mat,
        friction=props.friction,
        restitution=props.restitution,
        links=links,
        notes=notes,
    )

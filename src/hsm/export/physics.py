"""Physics of an exported object: convex collision pieces and a mass from a density prior.

Procedural assets are assembled from convex-ish parts (boxes, cylinders, lathed
profiles), so the convex hull of each part is an exact-enough convex
decomposition that keeps shelves and drawers open. A mesh without part
information (an asset-pack model) is split into connected pieces; a piece that
is far from convex goes through V-HACD (``vhacdx``, installed with trimesh).
All in the asset's own frame, metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.spatial import ConvexHull, QhullError

MIN_THICKNESS = 0.002
"""Metres; a flat part's collider is a box at least this thick."""
CONVEX_ENOUGH = 0.8
"""A connected piece whose volume is at least this fraction of its hull's keeps its hull."""
MAX_VHACD_HULLS = 16
MIN_MASS, MAX_MASS = 0.02, 400.0
"""Kilograms."""

DENSITY_KG_M3: tuple[tuple[tuple[str, ...], float], ...] = (
    (
        (
            "sofa",
            "couch",
            "armchair",
            "bed",
            "mattress",
            "cushion",
            "pillow",
            "ottoman",
            "pouf",
            "bean",
            "duvet",
            "blanket",
            "towel",
            "curtain",
            "stuffed",
            "teddy",
            "toy",
            "play_mat",
            "rug",
            "carpet",
        ),
        90.0,
    ),
    (("plant", "flower"), 350.0),
    (("book", "magazine", "notebook", "paper", "folder"), 700.0),
    (
        (
            "cup",
            "mug",
            "plate",
            "bowl",
            "vase",
            "glass",
            "bottle",
            "jar",
            "pot",
            "ceramic",
            "sink",
            "toilet",
            "bathtub",
            "bath",
        ),
        1500.0,
    ),
    (("lamp", "light", "chandelier", "fan"), 400.0),
    (
        (
            "tv",
            "television",
            "monitor",
            "laptop",
            "computer",
            "speaker",
            "console",
            "microwave",
            "oven",
            "refrigerator",
            "fridge",
            "washing",
            "dishwasher",
            "printer",
            "radiator",
        ),
        500.0,
    ),
    (("painting", "picture", "frame", "mirror", "poster", "clock"), 600.0),
)
DEFAULT_DENSITY = 550.0
"""kg/m³ of the solid parts of wooden furniture (the default prior)."""


@dataclass
class ObjectPhysics:
    hulls: list[trimesh.Trimesh]
    """Convex collision pieces, asset frame."""
    volume: float
    """m³ of material used for the mass (sum of the pieces' volumes)."""
    density: float
    """kg/m³ prior for the category."""
    mass: float
    """kg, ``density * volume`` clamped to [MIN_MASS, MAX_MASS]."""


def density_for(category: str) -> float:
    """Density prior (kg/m³) of a category, by the first keyword group it contains."""
    name = category.lower()
    for words, rho in DENSITY_KG_M3:
        if any(w in name for w in words):
            return rho
    return DEFAULT_DENSITY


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
            out.extend(_vhacd(piece) or [hull])
        else:
            out.append(hull)
    return out


def _vhacd(piece: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    try:
        import vhacdx  # noqa: F401  (trimesh's V-HACD binding)
    except ImportError:
        return []
    parts = trimesh.decomposition.convex_decomposition(piece, maxConvexHulls=MAX_VHACD_HULLS)
    parts = parts if isinstance(parts, list) else [parts]
    return [_hull(np.asarray(p["vertices"] if isinstance(p, dict) else p.vertices)) for p in parts]


def object_physics(mesh: trimesh.Trimesh, category: str) -> ObjectPhysics:
    """Collision pieces and mass of one object's mesh (asset frame, metres)."""
    hulls = convex_pieces(mesh)
    volume = float(sum(hull_volume(h) for h in hulls))
    rho = density_for(category)
    mass = float(np.clip(rho * volume, MIN_MASS, MAX_MASS))
    return ObjectPhysics(hulls=hulls, volume=volume, density=rho, mass=mass)

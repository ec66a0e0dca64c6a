"""Building blocks for part-based procedural meshes.

Every part is a :class:`trimesh.Trimesh` in the asset frame (metres, +Y up,
front +Z) with one face colour. :func:`assemble` merges parts into one mesh
whose per-face colours and ``metadata['parts']`` name each part.
"""

from __future__ import annotations

import numpy as np
import trimesh

RGBA = tuple[int, int, int, int]


def box(size: tuple[float, float, float], center: tuple[float, float, float], color: RGBA,
        name: str = "part") -> trimesh.Trimesh:
    """Axis-aligned box of ``size = (x, y, z)`` metres centred at ``center``."""
    m = trimesh.creation.box(extents=np.maximum(np.asarray(size, dtype=float), 1e-4))
    m.apply_translation(center)
    return _paint(m, color, name)


def cylinder(radius: float, height: float, base_center: tuple[float, float, float], color: RGBA,
             name: str = "part", sections: int = 24) -> trimesh.Trimesh:
    """Upright cylinder standing on ``base_center``."""
    m = trimesh.creation.cylinder(radius=radius, height=height, sections=sections)
    m.apply_translation(np.asarray(base_center, dtype=float) + [0.0, height / 2.0, 0.0])
    return _rotate_upright(m, base_center, height, color, name)


def _rotate_upright(m: trimesh.Trimesh, base_center, height, color, name) -> trimesh.Trimesh:
    # trimesh cylinders are built along +Z; turn them to stand along +Y about their own centre
    c = np.asarray(base_center, dtype=float) + [0.0, height / 2.0, 0.0]
    rot = trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0], point=c)
    m.apply_transform(rot)
    return _paint(m, color, name)


def _paint(m: trimesh.Trimesh, color: RGBA, name: str) -> trimesh.Trimesh:
    m.visual.face_colors = np.tile(np.asarray(color, dtype=np.uint8), (len(m.faces), 1))
    m.metadata["part"] = name
    return m


def assemble(parts: list[trimesh.Trimesh]) -> trimesh.Trimesh:
    """Merge parts into one mesh, keeping face colours and a face → part index."""
    names = [p.metadata.get("part", "part") for p in parts]
    face_part = np.concatenate([np.full(len(p.faces), i) for i, p in enumerate(parts)])
    colors = np.concatenate([p.visual.face_colors for p in parts])
    merged = trimesh.util.concatenate(parts)
    merged.visual.face_colors = colors
    merged.metadata["parts"] = names
    merged.metadata["face_part"] = face_part
    return merged


def legs(width: float, depth: float, height: float, thickness: float, inset: float, color: RGBA,
         round_legs: bool = False) -> list[trimesh.Trimesh]:
    """Four legs under a ``width × depth`` top, ``inset`` metres in from each edge."""
    out = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            x = sx * (width / 2 - inset - thickness / 2)
            z = sz * (depth / 2 - inset - thickness / 2)
            if round_legs:
                out.append(cylinder(thickness / 2, height, (x, 0.0, z), color, "leg", sections=12))
            else:
                out.append(box((thickness, height, thickness), (x, height / 2, z), color, "leg"))
    return out

"""Building blocks for part-based procedural meshes.

Every part is a watertight :class:`trimesh.Trimesh` in the asset frame
(metres, +Y up, front +Z) with outward winding and one face colour.
:func:`assemble` merges parts into one mesh whose per-face colours and
``metadata['parts']`` / ``metadata['face_part']`` name each part.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import trimesh
from shapely.geometry import Polygon

RGBA = tuple[int, int, int, int]
Vec3 = tuple[float, float, float]

_MIN = 1e-3
"""Smallest part extent in metres (keeps faces non-degenerate)."""


def _paint(m: trimesh.Trimesh, color: RGBA, name: str) -> trimesh.Trimesh:
    m.visual.face_colors = np.tile(np.asarray(color, dtype=np.uint8), (len(m.faces), 1))
    m.metadata["part"] = name
    return m


def box(size: Sequence[float], center: Sequence[float], color: RGBA, name: str = "part") -> trimesh.Trimesh:
    """Axis-aligned box of ``size = (x, y, z)`` metres centred at ``center``."""
    m = trimesh.creation.box(extents=np.maximum(np.asarray(size, dtype=float), _MIN))
    m.apply_translation(center)
    return _paint(m, color, name)


def box_span(lo: Sequence[float], hi: Sequence[float], color: RGBA, name: str = "part") -> trimesh.Trimesh:
    """Axis-aligned box from corner ``lo`` to corner ``hi`` (metres)."""
    lo_a, hi_a = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    return box(hi_a - lo_a, (lo_a + hi_a) / 2, color, name)


def _y_up(m: trimesh.Trimesh) -> trimesh.Trimesh:
    """Turn a mesh built along +Z (trimesh's default axis) to stand along +Y."""
    m.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    return m


def cylinder(radius: float, height: float, base_center: Sequence[float], color: RGBA, name: str = "part",
             sections: int = 24, scale_xz: tuple[float, float] = (1.0, 1.0)) -> trimesh.Trimesh:
    """Upright cylinder standing on ``base_center``; ``scale_xz`` makes an elliptic one."""
    m = trimesh.creation.cylinder(radius=max(radius, _MIN), height=max(height, _MIN), sections=sections)
    _y_up(m)
    m.apply_scale([scale_xz[0], 1.0, scale_xz[1]])
    m.apply_translation(np.asarray(base_center, dtype=float) + [0.0, max(height, _MIN) / 2.0, 0.0])
    return _paint(m, color, name)


def rod(p0: Sequence[float], p1: Sequence[float], radius: float, color: RGBA, name: str = "part",
        sections: int = 10) -> trimesh.Trimesh:
    """Cylinder of ``radius`` from point ``p0`` to point ``p1`` (any direction)."""
    a, b = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)
    m = trimesh.creation.cylinder(radius=max(radius, _MIN), segment=np.stack([a, b]), sections=sections)
    return _paint(m, color, name)


def lathe(profile: Sequence[tuple[float, float]], base_center: Sequence[float], color: RGBA, name: str = "part",
          sections: int = 32, scale_xz: tuple[float, float] = (1.0, 1.0)) -> trimesh.Trimesh:
    """Solid of revolution about +Y from a ``(radius, y)`` profile (metres).

    The profile should start and end on the axis (radius 0) so the solid is
    closed; it is walked bottom to top along the outside, then back down the
    inside for hollow things (cups, bowls).
    """
    pts = np.asarray(profile, dtype=float)
    pts[:, 0] = np.maximum(pts[:, 0], 0.0)
    m = trimesh.creation.revolve(pts, sections=sections)
    _y_up(m)
    # revolve() winds the faces for a counter-clockwise profile; make them point outwards
    if m.volume < 0:
        m.invert()
    m.apply_scale([scale_xz[0], 1.0, scale_xz[1]])
    m.apply_translation(base_center)
    return _paint(m, color, name)


def frustum(r_bottom: float, r_top: float, height: float, base_center: Sequence[float], color: RGBA,
            name: str = "part", sections: int = 24) -> trimesh.Trimesh:
    """Truncated cone standing on ``base_center``."""
    return lathe([(0, 0), (r_bottom, 0), (r_top, height), (0, height)], base_center, color, name, sections)


def ellipsoid(radii: Sequence[float], center: Sequence[float], color: RGBA, name: str = "part",
              subdivisions: int = 2) -> trimesh.Trimesh:
    """Ellipsoid with semi-axes ``radii = (rx, ry, rz)`` metres."""
    m = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    m.apply_scale(np.maximum(np.asarray(radii, dtype=float), _MIN))
    m.apply_translation(center)
    return _paint(m, color, name)


def slab(polygon_xz: Sequence[tuple[float, float]], y0: float, y1: float, color: RGBA,
         name: str = "part") -> trimesh.Trimesh:
    """Prism of a simple XZ polygon between heights ``y0`` and ``y1`` (metres)."""
    # extrude_polygon builds in XY along +Z; rotating -90° about X maps (x, y, z) -> (x, z, -y),
    # so a polygon given as (x, -z) lands on (x, z) and the extrusion rises along +Y.
    poly = Polygon([(x, -z) for x, z in polygon_xz])
    if not poly.exterior.is_ccw:
        poly = Polygon(list(poly.exterior.coords)[::-1])
    m = trimesh.creation.extrude_polygon(poly, height=max(y1 - y0, _MIN))
    m.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1, 0, 0]))
    if m.volume < 0:
        m.invert()
    m.apply_translation([0.0, y0, 0.0])
    return _paint(m, color, name)


def rotated(m: trimesh.Trimesh, angle_deg: float, axis: Sequence[float], point: Sequence[float]) -> trimesh.Trimesh:
    """``m`` rotated in place by ``angle_deg`` about ``axis`` through ``point``."""
    m.apply_transform(trimesh.transformations.rotation_matrix(np.radians(angle_deg), axis, point))
    return m


def assemble(parts: list[trimesh.Trimesh]) -> trimesh.Trimesh:
    """Merge parts into one mesh, keeping face colours and a face -> part index."""
    names = [p.metadata.get("part", "part") for p in parts]
    face_part = np.concatenate([np.full(len(p.faces), i) for i, p in enumerate(parts)])
    colors = np.concatenate([p.visual.face_colors for p in parts])
    vertices = np.concatenate([p.vertices for p in parts])
    offsets = np.cumsum([0] + [len(p.vertices) for p in parts[:-1]])
    faces = np.concatenate([p.faces + o for p, o in zip(parts, offsets)])
    merged = trimesh.Trimesh(vertices=vertices, faces=faces, face_colors=colors, process=False)
    merged.metadata["parts"] = names
    merged.metadata["face_part"] = face_part
    return merged


def legs(width: float, depth: float, height: float, thickness: float, inset: float, color: RGBA,
         round_legs: bool = False, taper: float = 1.0) -> list[trimesh.Trimesh]:
    """Four legs under a ``width × depth`` top, ``inset`` metres in from each edge."""
    out = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            x = sx * (width / 2 - inset - thickness / 2)
            z = sz * (depth / 2 - inset - thickness / 2)
            if round_legs:
                out.append(frustum(thickness / 2 * taper, thickness / 2, height, (x, 0.0, z), color, "leg", 12))
            else:
                out.append(box((thickness, height, thickness), (x, height / 2, z), color, "leg"))
    return out


def aprons(width: float, depth: float, y_top: float, apron_h: float, thickness: float, inset: float,
           leg_t: float, color: RGBA) -> list[trimesh.Trimesh]:
    """Four rails joining the legs just under a top at ``y_top``."""
    y = y_top - apron_h / 2
    ix = width / 2 - inset - leg_t
    iz = depth / 2 - inset - leg_t
    xo = width / 2 - inset - thickness / 2
    zo = depth / 2 - inset - thickness / 2
    return [box((2 * ix, apron_h, thickness), (0, y, zo), color, "apron"),
            box((2 * ix, apron_h, thickness), (0, y, -zo), color, "apron"),
            box((thickness, apron_h, 2 * iz), (xo, y, 0), color, "apron"),
            box((thickness, apron_h, 2 * iz), (-xo, y, 0), color, "apron")]


def frame_bars(w: float, h: float, z0: float, z1: float, bar: float, color: RGBA, y0: float = 0.0,
               name: str = "frame") -> list[trimesh.Trimesh]:
    """A rectangular picture frame ``w × h`` in the XY plane, from depth ``z0`` to ``z1``."""
    zc, dz = (z0 + z1) / 2, z1 - z0
    return [box((w, bar, dz), (0, y0 + bar / 2, zc), color, name),
            box((w, bar, dz), (0, y0 + h - bar / 2, zc), color, name),
            box((bar, h - 2 * bar, dz), (-w / 2 + bar / 2, y0 + h / 2, zc), color, name),
            box((bar, h - 2 * bar, dz), (w / 2 - bar / 2, y0 + h / 2, zc), color, name)]


def cylinder_z(radius: float, z0: float, z1: float, center_xy: Sequence[float], color: RGBA, name: str = "part",
               sections: int = 32, scale_xy: tuple[float, float] = (1.0, 1.0)) -> trimesh.Trimesh:
    """Cylinder along +Z (a disc facing the front) from depth ``z0`` to ``z1`` centred at ``(x, y)``."""
    m = trimesh.creation.cylinder(radius=max(radius, _MIN), height=max(z1 - z0, _MIN), sections=sections)
    m.apply_scale([scale_xy[0], scale_xy[1], 1.0])
    m.apply_translation([center_xy[0], center_xy[1], (z0 + z1) / 2])
    return _paint(m, color, name)

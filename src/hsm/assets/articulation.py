"""Movable parts of a part-based procedural mesh: doors, drawers and lids, each with its joint.

The builders name their parts (``drawer``, ``door_l``, ``oven_door``, ``lid``, ...). A movable panel
becomes its own link; the small parts mounted on its outer face (a handle, a knob, an oven window)
move with it. How it moves follows from the geometry:

* a **drawer** slides out along its front normal (+Z), ``DRAWER_TRAVEL`` x the object's depth;
* a **door** turns about the edge opposite its handle: a handle near a side edge hinges it on the
  other side (0 to ``DOOR_OPEN_DEG``), a handle near its top hinges it at the bottom (an oven or a
  dishwasher, 0 to ``FOLD_OPEN_DEG``); a door without a handle hinges on its outer side;
* a **lid** turns up about its back edge (0 to ``LID_OPEN_DEG``).

Hinges lie on the panel's outer face, so the panel swings clear of the carcass. Everything is in the
asset frame (metres, +Y up, front +Z). A link's parts are listed by name in ``Joint.parts``, the
panel first, and :func:`link_of_faces` maps a mesh's faces back to links.
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

import numpy as np
import trimesh

from ..scene import Joint, Scene
from ..scene import SceneObject as SceneObjectT

if TYPE_CHECKING:
    from .library import AssetLibrary

log = logging.getLogger("hsm.assets")

DRAWER_TRAVEL = 0.8
"""A drawer opens this fraction of the object's depth."""
DOOR_OPEN_DEG = 110.0
FOLD_OPEN_DEG = 90.0
LID_OPEN_DEG = 100.0
MIN_LID_WIDTH = 0.2
"""Metres; a narrower lid (a jar's, a gift box's) stays part of its object."""
TOUCH = 0.01
"""Metres; a part this close to a panel's outer face (a handle on stand-offs) is mounted on it."""
SIDE_HANDLE = 0.5
"""A handle this far from a door's centre line (a fraction of its half width) hinges the door on its side."""

DRAWERS = ("drawer", "cash_drawer")
DOORS = ("door", "door_l", "door_r", "oven_door", "rear_door", "coin_door", "door_ring")
LIDS = ("lid",)
BODY = "body"


def _kind(name: str) -> str | None:
    if name in DRAWERS:
        return "drawer"
    if name in DOORS:
        return "door"
    if name in LIDS:
        return "lid"
    return None


def _part_bounds(mesh: trimesh.Trimesh, parts: np.ndarray, k: int) -> np.ndarray:
    v = mesh.vertices[np.unique(mesh.faces[parts == k])]
    return np.stack([v.min(axis=0), v.max(axis=0)])


def _mounted(panel: np.ndarray, other: np.ndarray, normal: int) -> bool:
    """``other`` sits on the outer face of ``panel`` (along axis ``normal``) within its outline."""
    axes = [a for a in range(3) if a != normal]
    inside = all(other[0, a] >= panel[0, a] - TOUCH and other[1, a] <= panel[1, a] + TOUCH for a in axes)
    touches = other[0, normal] <= panel[1, normal] + TOUCH and other[1, normal] > panel[1, normal] - 1e-6
    in_front = (other[0, normal] + other[1, normal]) / 2 > (panel[0, normal] + panel[1, normal]) / 2
    return inside and touches and in_front


def _door_joint(name: str, b: np.ndarray, handle: np.ndarray | None, obj_center_x: float) -> Joint:
    (x0, y0, _), (x1, y1, z1) = b
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    hw, hh = max((x1 - x0) / 2, 1e-6), max((y1 - y0) / 2, 1e-6)
    if handle is not None:
        u, v = (handle[0] - cx) / hw, (handle[1] - cy) / hh
    else:  # no handle: hinged on the side nearer the object's outer edge, the left one when centred
        u, v = (1.0 if cx <= obj_center_x + 0.02 else -1.0), 0.0
    if abs(u) >= SIDE_HANDLE or abs(v) < 1e-3:
        if u > 0:  # handle on the right: hinge on the left edge; opening swings +X towards +Z (about -Y)
            return Joint(
                name=name,
                type="revolute",
                parent=BODY,
                child=name,
                axis=(0.0, -1.0, 0.0),
                origin=(float(x0), float(cy), float(z1)),
                limits=(0.0, DOOR_OPEN_DEG),
            )
        return Joint(
            name=name,
            type="revolute",
            parent=BODY,
            child=name,
            axis=(0.0, 1.0, 0.0),
            origin=(float(x1), float(cy), float(z1)),
            limits=(0.0, DOOR_OPEN_DEG),
        )
    if v > 0:  # handle at the top: folds down about its bottom edge (+X turns +Y towards +Z)
        return Joint(
            name=name,
            type="revolute",
            parent=BODY,
            child=name,
            axis=(1.0, 0.0, 0.0),
            origin=(float(cx), float(y0), float(z1)),
            limits=(0.0, FOLD_OPEN_DEG),
        )
    return Joint(
        name=name,
        type="revolute",
        parent=BODY,
        child=name,
        axis=(-1.0, 0.0, 0.0),
        origin=(float(cx), float(y1), float(z1)),
        limits=(0.0, FOLD_OPEN_DEG),
    )


def find_links(mesh: trimesh.Trimesh, depth: float | None = None) -> list[tuple[Joint, list[int]]]:
    """Joints of the movable parts of an assembled procedural mesh, each with the indices of its parts
    (none for a mesh without part names)."""
    names = mesh.metadata.get("parts")
    face_part = mesh.metadata.get("face_part")
    if not names or face_part is None or len(face_part) != len(mesh.faces):
        return []
    parts = np.asarray(face_part)
    present = [k for k in range(len(names)) if np.any(parts == k)]
    bounds = {k: _part_bounds(mesh, parts, k) for k in present}
    lo, hi = mesh.bounds
    d = float(depth if depth is not None else hi[2] - lo[2])
    cx_obj = float((lo[0] + hi[0]) / 2)
    panels = [k for k in present if _kind(names[k]) is not None]
    panels = [k for k in panels if _kind(names[k]) != "lid" or bounds[k][1, 0] - bounds[k][0, 0] >= MIN_LID_WIDTH]
    taken: set[int] = set(panels)
    out: list[tuple[Joint, list[int]]] = []
    counts: dict[str, int] = {}
    for k in panels:
        kind = _kind(names[k])
        assert kind is not None
        b = bounds[k]
        normal = 1 if kind == "lid" else 2
        mounted = [j for j in present if j not in taken and _mounted(b, bounds[j], normal)]
        taken.update(mounted)
        handles = [j for j in mounted if any(w in names[j] for w in ("handle", "knob", "grip", "pull"))]
        grip = bounds[handles[0]].mean(axis=0) if handles else None
        link = f"{kind}_{counts.get(kind, 0)}"
        counts[kind] = counts.get(kind, 0) + 1
        if kind == "drawer":
            centre = b.mean(axis=0)
            joint = Joint(
                name=link,
                type="prismatic",
                parent=BODY,
                child=link,
                axis=(0.0, 0.0, 1.0),
                origin=(float(centre[0]), float(centre[1]), float(centre[2])),
                limits=(0.0, round(DRAWER_TRAVEL * d, 4)),
            )
        elif kind == "door":
            joint = _door_joint(link, b, grip, cx_obj)
        else:
            (x0, _, z0), (x1, y1, _) = b
            joint = Joint(
                name=link,
                type="revolute",
                parent=BODY,
                child=link,
                axis=(-1.0, 0.0, 0.0),
                origin=(float((x0 + x1) / 2), float(y1), float(z0)),
                limits=(0.0, LID_OPEN_DEG),
            )
        pull = grip if grip is not None else _front_centre(b, normal)
        joint = joint.model_copy(
            update={
                "handle": tuple(round(float(x), 5) for x in pull),
                "parts": [names[k], *(names[j] for j in mounted)],
                "origin": tuple(round(x, 5) for x in joint.origin),
            }
        )
        out.append((joint, [k, *mounted]))
    return out


def articulation(mesh: trimesh.Trimesh, depth: float | None = None) -> list[Joint]:
    """Joints of the movable parts of an assembled procedural mesh."""
    return [j for j, _ in find_links(mesh, depth)]


def _front_centre(b: np.ndarray, normal: int) -> np.ndarray:
    c = b.mean(axis=0)
    c[normal] = b[1, normal]
    return c


def link_of_faces(mesh: trimesh.Trimesh, joints: list[Joint]) -> np.ndarray:
    """Index per face: 0 for the body, ``i + 1`` for the child link of ``joints[i]`` (matched by name with
    what :func:`find_links` finds in ``mesh``; a joint it does not find keeps no faces)."""
    out = np.zeros(len(mesh.faces), dtype=int)
    if not joints:
        return out
    nodes, face_node = mesh.metadata.get("nodes"), mesh.metadata.get("face_node")
    if nodes is not None and face_node is not None and len(face_node) == len(mesh.faces):  # an asset-pack model
        names = np.asarray(nodes, dtype=object)[np.asarray(face_node)]
        for i, j in enumerate(joints):
            out[np.isin(names, j.parts)] = i + 1
        return out
    parts = np.asarray(mesh.metadata["face_part"])
    found = {j.child: ks for j, ks in find_links(mesh)}
    for i, j in enumerate(joints):
        for k in found.get(j.child, []):
            out[parts == k] = i + 1
    return out


def with_articulation(scene: Scene, assets: AssetLibrary) -> Scene:
    """``scene`` with the joints of every procedural object's movable parts (others stay rigid)."""
    objects = []
    rigid = []
    for obj in scene.objects:
        if obj.asset.source == "procedural":
            joints = articulation(assets.mesh_for(obj.asset, obj.dimensions))
        elif obj.asset.source == "catalog":
            joints = _declared(obj, assets)
            if not joints:
                rigid.append(obj.id)
        else:
            joints = []
        objects.append(obj.model_copy(update={"articulation": joints}) if joints else obj)
    if rigid:
        log.info("rigid (their asset pack declares no joints): %s", ", ".join(rigid))
    return scene.model_copy(update={"objects": objects})


def _declared(obj: SceneObjectT, assets: AssetLibrary) -> list[Joint]:
    """The joints an asset pack's manifest declares for ``obj``'s model, scaled as the object is; those whose
    nodes the file does not have are left out."""
    catalog = getattr(assets, "catalog", None)
    entry = catalog.entry(obj.asset.id) if catalog is not None else None
    if entry is None or not entry.joints:
        return []
    nodes = set(assets.mesh_for(obj.asset, obj.dimensions).metadata.get("nodes") or [])
    k = float(obj.asset.scale)
    out = []
    for j in entry.joints:
        if not set(j.parts) & nodes:
            log.info("%s: joint %s names no node of the model (%s); left out", obj.id, j.name, ", ".join(j.parts))
            continue
        limits = (j.limits[0] * k, j.limits[1] * k) if j.type == "prismatic" else j.limits
        update = {
            "origin": tuple(x * k for x in j.origin),
            "limits": limits,
            "handle": None if j.handle is None else tuple(x * k for x in j.handle),
        }
        out.append(j.model_copy(update=update))
    return out

"""Room proposals: sizing a room to its furniture, and turning a :class:`RoomProposal` into a :class:`Room`."""

from __future__ import annotations

import math
import re

import numpy as np

from .. import categories as cats
from .. import knowledge
from ..errors import RoomError
from ..knowledge.base import room_search_text
from ..room import Opening, Room
from .parse.sizes import stated_size
from .schema import RequirementPlan, RoomProposal

DOOR_WIDTH = 0.9
WINDOW_WIDTH = 1.2


def _blocking(plan: RequirementPlan) -> list:
    """The floor objects that block the floor (rugs and mats excluded)."""
    return [o for o in plan.objects if o.kind == "floor" and not cats.is_floor_covering(o.name)]


def furniture_footprint(plan: RequirementPlan) -> float:
    """Total floor footprint (m²) of the floor objects that block the floor (rugs excluded)."""
    return float(sum(o.dimensions[0] * o.dimensions[2] * o.amount for o in _blocking(plan)))


CIRCULATION = 0.5
"""Walking margin (m) added around each floor object when sizing a room (chairs pulled out, passages)."""


def circulation_footprint(plan: RequirementPlan) -> float:
    """Floor footprint (m²) of the floor objects with a walking margin around each."""
    return float(
        sum((o.dimensions[0] + CIRCULATION) * (o.dimensions[2] + CIRCULATION) * o.amount for o in _blocking(plan))
    )


def _room_size_scale(kb: knowledge.KnowledgeBase, text: str) -> float:
    """0.8 for a "small" room, 1.25 for a "large" one, else 1: the size word must be the room's own ("a small
    deli"), not an object's ("a deli with a few small tables")."""
    found = kb.find_room(text)
    t = room_search_text(text)
    before = t[: found[1] + 1].split()[-3:] if found is not None else t.split()[:3]
    words = set(before)
    if found is not None and "open plan" in " ".join(t[: found[2] + 1].split()[-4:]):
        words.add("large")  # an open-plan room
    scales = kb.lexicon.size_scales
    small = {w for w, f in scales.items() if f[0] < 1 and f[2] < 1} | {"cozy", "cosy"}
    large = {w for w, f in scales.items() if f[0] > 1 and f[2] > 1}
    if words & small:
        return 0.8
    if words & large:
        return 1.25
    return 1.0


def _object_words(kb: knowledge.KnowledgeBase) -> frozenset[str]:
    """The last words of the knowledge base's object names and their plurals ("rug", "rugs"), less the one-word
    room names."""
    words = {a.split()[-1] for a in kb.aliases}
    rooms = {a for a in kb.room_aliases if " " not in a}  # "a 9 x 12 m gym" is the room, not a multi gym
    return frozenset((words | {w + "s" for w in words}) - rooms)


def fit_rectangle(text: str, plan: RequirementPlan) -> tuple[float, float, float]:
    """``(width, depth, height)`` m: an explicit size in the text, else ~3.2× the furniture footprint or 1.6× the
    footprint with walking margins, whichever is larger (≥ 3 × 2.6 m), and at least the room type's area
    prior (its minimum for a "small" room, its typical area for a "large" one, their geometric mean else);
    the height is the room type's unless the text gives one."""
    t = text.lower()
    kb = knowledge.current()
    room_type = kb.rooms.get(kb.room_aliases.get(plan.room_type, plan.room_type))
    height = room_type.height if room_type is not None else 2.7
    hm = re.search(
        r"(\d+(?:\.\d+)?)\s*(?:m|meters?|metres?)\s+(?:high|tall) ceilings?|ceiling height of (\d+(?:\.\d+)?)", t
    )
    if hm:
        v = float(hm.group(1) or hm.group(2))
        if 2.0 <= v <= 6.0:
            height = v
    stated = stated_size(text, _object_words(kb))
    if stated is not None and stated.dims is not None:
        return stated.dims[0], stated.dims[1], height
    scale = _room_size_scale(kb, text)
    area = max(9.0, 3.2 * furniture_footprint(plan), 1.6 * circulation_footprint(plan)) * scale
    if room_type is not None:
        # a pharmacy is never a 3 x 3 m box: at least the room type's own size ("small" -> its smallest)
        prior = room_type.area
        area = max(
            area, prior.min if scale < 1 else prior.typical if scale > 1 else math.sqrt(prior.min * prior.typical)
        )
    if stated is not None and stated.area is not None:
        area = stated.area
    longest = max((max(o.dimensions[0], o.dimensions[2]) for o in plan.objects if o.kind == "floor"), default=2.0)
    if stated is not None and stated.width is not None:
        # "a 3.5-metre-wide hall": that width, and as long as its furniture needs
        short = stated.width
        return max(short, math.ceil(max(area / short, longest + 1.2) * 4) / 4), short, height
    width = max(3.0, longest + 1.2, math.sqrt(area * 1.25))
    depth = max(2.6, area / width)
    # the paper rounds to 0.25 m
    return math.ceil(width * 4) / 4, math.ceil(depth * 4) / 4, height


def rectangle_proposal(width: float, depth: float, height: float, windows: int = 1) -> RoomProposal:
    """Clockwise rectangle from (0, 0), door near a corner of the wall along +X, windows opposite."""
    verts = [(0.0, 0.0), (0.0, depth), (width, depth), (width, 0.0)]
    door = (round(width - min(0.9, width / 2), 3), 0.0)
    wins = [(round(width * (k + 1) / (windows + 1), 3), depth) for k in range(windows)]
    return RoomProposal(room_height=height, room_vertices=verts, door_location=door, window_locations=wins)


def l_proposal(width: float, depth: float, height: float) -> RoomProposal:
    """An L-shaped room: the rectangle with its (width, depth) corner cut by a third on each side."""
    cw, cd = round(width * 0.4, 2), round(depth * 0.4, 2)
    verts = [(0.0, 0.0), (0.0, depth), (width - cw, depth), (width - cw, depth - cd), (width, depth - cd), (width, 0.0)]
    door = (round(width - min(0.9, width / 2), 3), 0.0)
    return RoomProposal(
        room_height=height,
        room_vertices=verts,
        door_location=door,
        window_locations=[(round((width - cw) / 2, 3), depth)],
    )


def _nearest_wall(verts: np.ndarray, p: np.ndarray) -> tuple[int, float, float]:
    """(wall index, distance along it, distance to it) of the wall nearest to ``p``."""
    best = None
    n = len(verts)
    for i in range(n):
        a, b = verts[i], verts[(i + 1) % n]
        ab = b - a
        L = float(np.linalg.norm(ab))
        u = float(np.clip((p - a) @ ab / (L * L), 0, 1)) * L
        d = float(np.linalg.norm(a + ab / L * u - p))
        if best is None or d < best[2]:
            best = (i, u, d)
    assert best is not None
    return best


def proposal_to_room(p: RoomProposal, room_type: str, snap_tol: float = 0.5) -> Room:
    """A validated :class:`Room` from a proposal; doors/windows snap to the nearest wall (within ``snap_tol`` m)."""
    verts = np.asarray(p.room_vertices, dtype=float)
    height = p.room_height
    lengths = [float(np.linalg.norm(verts[(i + 1) % len(verts)] - verts[i])) for i in range(len(verts))]

    def opening(pt, kind: str, k: int, width: float, h: float, sill: float) -> Opening:
        wi, u, dist = _nearest_wall(verts, np.asarray(pt, dtype=float))
        if dist > snap_tol:
            raise RoomError(f"{kind} at {list(pt)} is {dist:.2f} m from the nearest wall (must lie on a wall)")
        width = min(width, lengths[wi] * 0.8)
        u = (
            float(np.clip(u, width / 2 + 0.05, lengths[wi] - width / 2 - 0.05))
            if lengths[wi] > width + 0.1
            else lengths[wi] / 2
        )
        return Opening(id=f"{kind}_{k}", kind=kind, wall=wi, position=u, width=width, height=h, sill=sill)

    door = opening(p.door_location, "door", 0, DOOR_WIDTH, min(2.1, height - 0.05), 0.0)
    windows = []
    for k, w in enumerate(p.window_locations):
        win = opening(w, "window", k, WINDOW_WIDTH, min(1.2, height * 0.45), min(0.9, height * 0.33))
        if win.wall == door.wall and abs(win.position - door.position) < (win.width + door.width) / 2 + 0.1:
            raise RoomError(f"window {k} at {list(w)} overlaps the door on wall {door.wall}")
        windows.append(win)
    return Room(
        vertices=[tuple(map(float, v)) for v in verts],
        height=height,
        doors=[door],
        windows=windows,
        room_type=room_type,
    )

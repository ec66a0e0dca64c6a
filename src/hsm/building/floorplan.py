"""The floor-plan solver: rectilinear rooms packed into a rectangular footprint, with doors and windows.

Layout model: three bands across the footprint's width W. The middle band holds the circulation (a hallway or
corridor), or, without one, the public rooms (living room, reception, restaurant); the north and south bands
hold every other room, each as a slot from the middle band to the exterior wall, its attached rooms (an
en-suite bathroom, a walk-in closet) beside it in its slot. So every band room touches the middle band (its
door) and the outside (its window), and the middle band's first room holds the entrance.

The search (deterministic, bounded by ``buildings.yaml``'s ``search_nodes``) tries which band each room takes,
the footprint's width, and scores area error, aspect ratio, the adjacency rules (the kitchen beside the dining
room), the text's adjacencies, exterior walls for rooms that need windows, public rooms near the entrance and
doors that private rooms reach from a circulation or public room. Walls have a thickness: each room is its
cell inset by half of it, interior doors sit at an end of the shared wall (``door_at_wall_end``; else in its
middle), clear of corners and of each other's keep-clear zones.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import InputError
from ..knowledge import KnowledgeBase
from ..knowledge.models import BuildingRules
from .models import OUTSIDE, Building, BuildingDoor, BuildingRequest, BuildingRoom, BuildingWindow, RoomRequest

Rect = tuple[float, float, float, float]
"""``(x0, z0, x1, z1)`` of a cell, before the walls' inset."""

EPS = 1e-6
DOOR_BOX = 1.0
"""Depth (m) and least width of the keep-clear zone in front of a door, on each side (as the room pipeline)."""


@dataclass
class _Group:
    """A host room and the rooms attached to it, which share its slot."""

    host: int
    attached: list[int] = field(default_factory=list)

    def members(self) -> list[int]:
        """Left to right: the first attached room, the host, the others (so two attached rooms both touch it)."""
        if not self.attached:
            return [self.host]
        return [self.attached[0], self.host, *self.attached[1:]]


@dataclass
class _Layout:
    width: float
    depths: tuple[float, float, float]
    bands: tuple[list[_Group], list[int], list[_Group]]
    rects: dict[int, Rect]
    score: float


# --- areas ----------------------------------------------------------------------------------------


def room_areas(req: BuildingRequest, kb: KnowledgeBase) -> list[float]:
    """Each room's target area: its prior (the building rule's, else the room type's), scaled by its size
    words, and at least ``content_area_factor`` times the footprint of the floor furniture it must hold."""
    from ..planner.parse import parse

    rules = kb.buildings
    out = []
    for r in req.rooms:
        prior = rules.rule(r.room_type).area or kb.rooms[r.room_type].area
        scale = math.prod(rules.size_words.get(w, 1.0) for w in r.qualifier.split())
        plan = parse(r.text, room_type=r.room_type, kb=kb)
        named = {o.name for o in plan.objects}
        fp = sum(
            o.dimensions[0] * o.dimensions[2] * o.amount
            for o in plan.objects
            if o.kind == "floor" and (o.name not in kb.objects or not kb.objects[o.name].floor_covering)
        )
        for ro in kb.rooms[r.room_type].essential:
            if ro.category not in named and ro.category in kb.objects and kb.objects[ro.category].kind == "floor":
                t = kb.objects[ro.category].size.typical
                fp += t[0] * t[2] * (ro.count if ro.count is not None else ro.min)
        out.append(round(max(prior.typical * scale, prior.min, rules.content_area_factor * fp), 2))
    return out


# --- the search -----------------------------------------------------------------------------------


def plan_floor(req: BuildingRequest, kb: KnowledgeBase, areas: list[float] | None = None) -> Building:
    """The floor plan of ``req``: rooms, doors (an entrance, every room reachable) and windows."""
    rules = kb.buildings
    targets = areas or room_areas(req, kb)
    # a cell holds its room and half the walls round it
    areas = [round((math.sqrt(a) + rules.wall_thickness) ** 2, 3) for a in targets]
    rooms = req.rooms
    if len(rooms) < 2:
        raise InputError("a building needs at least two rooms")
    groups = _groups(rooms)
    circ = [g.host for g in groups if rules.rule(rooms[g.host].room_type).circulation]
    if circ:
        middle = circ
    else:
        pub = [g.host for g in groups if rules.rule(rooms[g.host].room_type).public]
        middle = pub[:3] or [max((g.host for g in groups), key=lambda k: (areas[k], -k))]
    middle = sorted(middle, key=lambda k: (not rules.rule(rooms[k].room_type).public, -areas[k], k))
    # rooms attached to a middle room ("a restaurant with its kitchen") take a slot of their own beside it
    rest = [g for g in groups if g.host not in middle]
    rest += [_Group(host=a) for g in groups if g.host in middle for a in g.attached]
    rest.sort(key=lambda g: (-_group_area(g, areas), g.host))
    corridor = rules.kind(req.kind).corridor_width if any(k.name == req.kind for k in rules.kinds) else 1.4
    best: _Layout | None = None
    nodes = 0
    for split in _splits(rest, areas, rules.search_nodes):
        north = _order([g for g, side in zip(rest, split, strict=True) if side == 0], rooms, areas, rules)
        south = _order([g for g, side in zip(rest, split, strict=True) if side == 1], rooms, areas, rules)
        for width in _widths(north, south, middle, rooms, areas, rules):
            nodes += 1
            lay = _layout(north, middle, south, width, rooms, areas, rules, corridor)
            lay.score = _score(lay, req, rooms, areas, rules)
            if best is None or lay.score < best.score - 1e-9:
                best = lay
        if nodes >= rules.search_nodes:
            break
    assert best is not None
    return _build(best, req, rooms, kb)


def _groups(rooms: list[RoomRequest]) -> list[_Group]:
    index = {r.id: k for k, r in enumerate(rooms)}

    def root(k: int) -> int:
        seen = set()
        while rooms[k].attached_to is not None and rooms[k].attached_to in index and k not in seen:
            seen.add(k)
            k = index[rooms[k].attached_to]  # type: ignore[index]
        return k

    groups: dict[int, _Group] = {}
    for k in range(len(rooms)):
        r = root(k)
        groups.setdefault(r, _Group(host=r))
        if r != k:
            groups[r].attached.append(k)
    return [groups[k] for k in sorted(groups)]


def _group_area(g: _Group, areas: list[float]) -> float:
    return sum(areas[k] for k in g.members())


def _splits(rest: list[_Group], areas: list[float], budget: int) -> list[tuple[int, ...]]:
    """Band choices (0 north, 1 south) for the groups: every one for the first groups the budget allows (the
    first group fixed north, by symmetry), the others to the lighter band."""
    n = len(rest)
    if n == 0:
        return [()]
    free = 1
    while free < n and 2**free <= budget // 4:
        free += 1
    out = []
    for mask in range(2 ** (free - 1)):
        head = [0] + [(mask >> i) & 1 for i in range(free - 1)]
        load = [0.0, 0.0]
        for g, side in zip(rest[:free], head, strict=True):
            load[side] += _group_area(g, areas)
        tail = []
        for g in rest[free:]:
            side = 0 if load[0] <= load[1] else 1
            load[side] += _group_area(g, areas)
            tail.append(side)
        out.append(tuple(head + tail))
    out.append(tuple([0] * n))  # one band only: the other side of the middle stays outside
    return out


def _order(groups: list[_Group], rooms: list[RoomRequest], areas: list[float], rules: BuildingRules) -> list[_Group]:
    """Public rooms first (near the entrance), then each next the one the adjacency rules want most beside the
    last."""
    todo = sorted(groups, key=lambda g: (not rules.rule(rooms[g.host].room_type).public, g.host))
    out: list[_Group] = []
    while todo:
        if not out:
            out.append(todo.pop(0))
            continue
        last = rooms[out[-1].host].room_type
        k = max(range(len(todo)), key=lambda i: (_pair_weight(rules, last, rooms[todo[i].host].room_type), -i))
        out.append(todo.pop(k))
    return out


def _pair_weight(rules: BuildingRules, a: str, b: str) -> float:
    return sum(r.weight for r in rules.adjacency if {r.a, r.b} == {a, b} or (r.a == r.b == a == b))


def _widths(
    north: list[_Group],
    south: list[_Group],
    middle: list[int],
    rooms: list[RoomRequest],
    areas: list[float],
    rules: BuildingRules,
) -> list[float]:
    """Candidate footprint widths: band depths from 3 to 7 m, and a square footprint."""
    band = max(sum(_group_area(g, areas) for g in north), sum(_group_area(g, areas) for g in south), 1.0)
    total = sum(areas)
    out = {round(band / d, 2) for d in (3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0)} | {round(math.sqrt(total), 2)}
    need = (
        sum(rules.rule(rooms[k].room_type).min_side for k in middle) if not _is_corridor(middle, rooms, rules) else 0.0
    )
    for groups in (north, south):
        need = max(need, sum(rules.rule(rooms[k].room_type).min_side for g in groups for k in g.members()))
    return sorted(w for w in out if w >= need - EPS) or [round(need, 2)]


def _is_corridor(middle: list[int], rooms: list[RoomRequest], rules: BuildingRules) -> bool:
    return all(rules.rule(rooms[k].room_type).circulation for k in middle)


def _layout(
    north: list[_Group],
    middle: list[int],
    south: list[_Group],
    width: float,
    rooms: list[RoomRequest],
    areas: list[float],
    rules: BuildingRules,
    corridor: float = 1.4,
) -> _Layout:
    rects: dict[int, Rect] = {}
    a_n = sum(_group_area(g, areas) for g in north)
    a_s = sum(_group_area(g, areas) for g in south)
    d_n, d_s = a_n / width, a_s / width
    if _is_corridor(middle, rooms, rules):
        d_m = corridor
        shares = [areas[k] for k in middle]
    else:
        d_m = sum(areas[k] for k in middle) / width
        shares = [areas[k] for k in middle]
    x = 0.0
    for k, share in zip(middle, shares, strict=True):
        w = width * share / sum(shares)
        rects[k] = (x, d_n, x + w, d_n + d_m)
        x += w
    for groups, z0, depth in ((north, 0.0, d_n), (south, d_n + d_m, d_s)):
        x = 0.0
        for g in groups:
            gw = _group_area(g, areas) / depth
            widths = {k: max(areas[k] / depth, rules.rule(rooms[k].room_type).min_side) for k in g.attached}
            widths[g.host] = max(gw - sum(widths.values()), 0.3)
            for k in g.members():
                rects[k] = (x, z0, x + widths[k], z0 + depth)
                x += widths[k]
        # rounding and minimum widths: the band's last room takes up the difference to the footprint's width
        if groups:
            last = groups[-1].members()[-1]
            x0, z0_, _x1, z1 = rects[last]
            rects[last] = (x0, z0_, max(width, x0 + 0.3), z1)
    depths = (d_n, d_m, d_s)
    return _Layout(
        width=max(width, max(r[2] for r in rects.values())),
        depths=depths,
        bands=(north, middle, south),
        rects=rects,
        score=0.0,
    )


def _shared(a: Rect, b: Rect) -> tuple[str, float, float, float] | None:
    """The wall two cells share: ``("x" or "z", the line's coordinate, from, to)`` along the other axis."""
    for ax, bx in ((a[2], b[0]), (b[2], a[0])):
        if abs(ax - bx) < EPS:
            lo, hi = max(a[1], b[1]), min(a[3], b[3])
            if hi - lo > EPS:
                return ("x", ax, lo, hi)
    for az, bz in ((a[3], b[1]), (b[3], a[1])):
        if abs(az - bz) < EPS:
            lo, hi = max(a[0], b[0]), min(a[2], b[2])
            if hi - lo > EPS:
                return ("z", az, lo, hi)
    return None


def _shared_length(a: Rect, b: Rect) -> float:
    s = _shared(a, b)
    return s[3] - s[2] if s else 0.0


def _exterior(r: Rect, width: float, depth: float) -> list[tuple[str, float, float, float]]:
    """The cell's walls on the footprint's outline: ``(axis, coordinate, from, to)``."""
    out = []
    if r[1] < EPS:
        out.append(("z", 0.0, r[0], r[2]))
    if r[3] > depth - EPS:
        out.append(("z", depth, r[0], r[2]))
    if r[0] < EPS:
        out.append(("x", 0.0, r[1], r[3]))
    if r[2] > width - EPS:
        out.append(("x", width, r[1], r[3]))
    return out


def _door_need(rules: BuildingRules, width: float) -> float:
    return width + 2 * rules.door_corner_clearance + rules.wall_thickness


def _score(
    lay: _Layout, req: BuildingRequest, rooms: list[RoomRequest], areas: list[float], rules: BuildingRules
) -> float:
    width, depth = lay.width, sum(lay.depths)
    north, middle, south = lay.bands
    pen = 0.0
    for k, r in lay.rects.items():
        rule = rules.rule(rooms[k].room_type)
        w, d = r[2] - r[0], r[3] - r[1]
        pen += 2.0 * abs(w * d - areas[k]) / areas[k]
        if not rule.circulation:
            pen += 2.0 * max(0.0, max(w, d) / max(min(w, d), EPS) - 2.0)
        pen += 10.0 * max(0.0, rule.min_side - min(w, d))
        if rule.needs_window and not any(e[3] - e[2] >= 1.0 for e in _exterior(r, width, depth)):
            pen += 10.0
        if rule.public:
            pen += 1.5 * (r[0] + r[2]) / 2 / max(width, EPS)
    # every band room opens onto a middle room that is not private
    for groups in (north, south):
        for g in groups:
            need = _door_need(rules, rules.rule(rooms[g.host].room_type).door_width)
            if not any(_shared_length(lay.rects[g.host], lay.rects[m]) >= need for m in middle):
                pen += 30.0
            for a in g.attached:
                if _shared_length(lay.rects[g.host], lay.rects[a]) < _door_need(rules, 0.8):
                    pen += 30.0
    for i in range(len(middle) - 1):
        if _shared_length(lay.rects[middle[i]], lay.rects[middle[i + 1]]) < _door_need(rules, 0.9):
            pen += 30.0
    types = [r.room_type for r in rooms]
    for adj in rules.adjacency:
        for i, t in enumerate(types):
            if t != adj.a:
                continue
            others = [j for j, u in enumerate(types) if u == adj.b and j != i]
            if others and not any(_shared_length(lay.rects[i], lay.rects[j]) >= 1.0 for j in others):
                pen += adj.weight
    ids = {r.id: k for k, r in enumerate(rooms)}
    for ra, rb in req.adjacent:
        if _shared_length(lay.rects[ids[ra]], lay.rects[ids[rb]]) < 1.0:
            pen += 3.0
    aspect = max(width, depth) / max(min(width, depth), EPS)
    pen += 0.5 * max(0.0, aspect - 2.5)
    return pen


# --- from the best layout to the building ---------------------------------------------------------


def _build(lay: _Layout, req: BuildingRequest, rooms: list[RoomRequest], kb: KnowledgeBase) -> Building:
    rules = kb.buildings
    t = rules.wall_thickness
    north, middle, south = lay.bands
    width, depth = lay.width, sum(lay.depths)
    cells = {k: lay.rects[k] for k in lay.rects}
    out_rooms = []
    for k in sorted(cells):
        x0, z0, x1, z1 = cells[k]
        h = t / 2
        verts = [(x0 + h, z0 + h), (x0 + h, z1 - h), (x1 - h, z1 - h), (x1 - h, z0 + h)]
        out_rooms.append(
            BuildingRoom(
                id=rooms[k].id,
                room_type=rooms[k].room_type,
                text=rooms[k].text,
                vertices=[(round(x, 4), round(z, 4)) for x, z in verts],
                height=kb.rooms[rooms[k].room_type].height,
            )
        )
    doors = _Doors(cells, rooms, rules)
    doors.middle_z = (lay.depths[0], lay.depths[0] + lay.depths[1])
    # the entrance: on the first middle room's outside wall (its west end, else its free side)
    first = middle[0]
    ext = sorted(_exterior(cells[first], width, depth), key=lambda e: (e[0] != "x", e[1] != 0.0, -(e[3] - e[2])))
    entrance_ok = False
    for e in ext:
        # as wide as the rules say, or as the wall allows down to 0.8 m (the end of a narrow hallway)
        room_for = e[3] - e[2] - rules.wall_thickness - 2 * rules.door_corner_clearance
        w = round(min(rules.entrance_width, room_for), 2)
        if w >= 0.8 and doors.add(OUTSIDE, first, e, w):
            entrance_ok = True
            break
    if not entrance_ok:
        raise InputError("the floor plan leaves no outside wall for the entrance")
    for i in range(len(middle) - 1):
        doors.connect(middle[i], middle[i + 1], 0.9)
    for groups in (north, south):
        for g in groups:
            host_rule = rules.rule(rooms[g.host].room_type)
            options = sorted(
                middle,
                key=lambda m: (
                    rooms[m].id != rooms[g.host].attached_to,
                    0
                    if rules.rule(rooms[m].room_type).circulation
                    else 1
                    if rules.rule(rooms[m].room_type).public
                    else 3
                    if rules.rule(rooms[m].room_type).private
                    else 2,
                    -_shared_length(cells[g.host], cells[m]),
                    m,
                ),
            )
            if not any(doors.connect(g.host, m, host_rule.door_width) for m in options):
                # no middle room to open onto: the band neighbour that already has a door
                for j in sorted(
                    _band_neighbours(g, groups, cells), key=lambda j: (rules.rule(rooms[j].room_type).private, j)
                ):
                    if doors.connect(g.host, j, host_rule.door_width):
                        break
            for a in g.attached:
                rule = rules.rule(rooms[a].room_type)
                seq = g.members()
                nb = [seq[i] for i in range(len(seq)) if abs(i - seq.index(a)) == 1]
                target = g.host if g.host in nb else nb[0]
                doors.connect(a, target, rule.door_width)
    for adj in rules.adjacency:
        if not adj.door:
            continue
        for i, r in enumerate(rooms):
            for j, s in enumerate(rooms):
                if (
                    r.room_type == adj.a
                    and s.room_type == adj.b
                    and i != j
                    and not doors.joined(i, j)
                    and not rules.rule(r.room_type).private
                    and not rules.rule(s.room_type).private
                ):
                    doors.connect(i, j, 0.9)
    _link_unreached(doors, cells, rooms, rules)
    windows = _windows(cells, rooms, rules, width, depth, doors)
    notes = list(req.notes)
    return Building(kind=req.kind, rooms=out_rooms, doors=doors.doors, windows=windows, notes=notes)


def _band_neighbours(g: _Group, groups: list[_Group], cells: dict[int, Rect]) -> list[int]:
    return [k for h in groups if h is not g for k in h.members() if _shared_length(cells[g.host], cells[k]) > 0]


def _link_unreached(doors: _Doors, cells: dict[int, Rect], rooms: list[RoomRequest], rules: BuildingRules) -> None:
    """Rooms the doors so far leave unreachable from the entrance get a door to a reached neighbour."""
    for _ in range(len(rooms)):
        reached = doors.reached()
        todo = [k for k in sorted(cells) if k not in reached]
        if not todo:
            return
        linked = False
        for k in todo:
            for j in sorted(reached, key=lambda j: (rules.rule(rooms[j].room_type).private, j)):
                if _shared_length(cells[k], cells[j]) > 0 and doors.connect(
                    k, j, rules.rule(rooms[k].room_type).door_width
                ):
                    linked = True
                    break
            if linked:
                break
        if not linked:
            return


class _Doors:
    """Doors placed so far, with their keep-clear zones per room (so no two zones overlap in a room)."""

    def __init__(self, cells: dict[int, Rect], rooms: list[RoomRequest], rules: BuildingRules) -> None:
        self.cells, self.rooms, self.rules = cells, rooms, rules
        self.doors: list[BuildingDoor] = []
        self.zones: dict[int, list[Rect]] = {}
        self.links: list[tuple[int, int]] = []
        self.entrance: int | None = None
        self.middle_z: tuple[float, float] | None = None
        """The middle band's z range: a door between two band rooms goes near it, not mid-room."""

    def joined(self, a: int, b: int) -> bool:
        return (a, b) in self.links or (b, a) in self.links

    def reached(self) -> set[int]:
        if self.entrance is None:
            return set()
        seen = {self.entrance}
        todo = [self.entrance]
        while todo:
            k = todo.pop()
            for a, b in self.links:
                for x, y in ((a, b), (b, a)):
                    if x == k and y not in seen:
                        seen.add(y)
                        todo.append(y)
        return seen

    def connect(self, a: int, b: int, width: float) -> bool:
        if self.joined(a, b):
            return True
        s = _shared(self.cells[a], self.cells[b])
        if s is None:
            return False
        return self.add(a, b, s, width)

    def add(self, a: int | str, b: int, wall: tuple[str, float, float, float], width: float) -> bool:
        """A door of ``width`` on ``wall`` between ``a`` (a room or outside) and ``b``, if one fits clear."""
        axis, c, lo, hi = wall
        margin = self.rules.wall_thickness / 2 + self.rules.door_corner_clearance + width / 2
        lo, hi = lo + margin, hi - margin
        if hi < lo - EPS:
            return False
        mid = (lo + hi) / 2
        if self.rules.door_at_wall_end and isinstance(a, int):
            mid = lo  # the rest of the wall stays whole for the rooms' furniture
        if axis == "x" and self.middle_z is not None and isinstance(a, int) and hi > lo:
            # a side door between rooms of a band: at the end by the middle band, out of the rooms' middle
            near = min(self.middle_z, key=lambda m: min(abs(m - lo), abs(m - hi)))
            mid = lo if abs(near - lo) < abs(near - hi) else hi
        steps = int((hi - lo) / 0.05) + 1
        cands = sorted(
            {round(min(max(mid + s * 0.05 * sign, lo), hi), 4) for s in range(steps + 1) for sign in (1, -1)},
            key=lambda u: (abs(u - mid), u),
        )
        rooms = [r for r in (a, b) if isinstance(r, int)]
        for u in cands:
            zones = {r: self._zone(r, axis, c, u, width) for r in rooms}
            if all(not any(_overlap(z, o) for o in self.zones.get(r, [])) for r, z in zones.items()):
                for r, z in zones.items():
                    self.zones.setdefault(r, []).append(z)
                pos = (c, u) if axis == "x" else (u, c)
                ida = OUTSIDE if not isinstance(a, int) else self.rooms[a].id
                n = len(self.doors)
                self.doors.append(
                    BuildingDoor(
                        id=f"door_{n}"
                        if ida != OUTSIDE
                        else "entrance"
                        if not any(OUTSIDE in d.connects for d in self.doors)
                        else f"entrance_{n}",
                        connects=(ida, self.rooms[b].id),
                        position=(round(pos[0], 4), round(pos[1], 4)),
                        width=width,
                        height=self.rules.door_height,
                    )
                )
                if isinstance(a, int):
                    self.links.append((a, b))
                elif self.entrance is None:
                    self.entrance = b
                return True
        return False

    def _zone(self, room: int, axis: str, c: float, u: float, width: float) -> Rect:
        """The keep-clear zone of a door at ``u`` on the line ``axis = c``, inside ``room``."""
        x0, z0, x1, z1 = self.cells[room]
        half = max(width, DOOR_BOX) / 2
        # in a hallway the doors on its two sides face each other: each zone takes under half its width
        across = (x1 - x0) if axis == "x" else (z1 - z0)
        depth = min(DOOR_BOX, 0.45 * across) if self.rules.rule(self.rooms[room].room_type).circulation else DOOR_BOX
        if axis == "x":
            inside = 1.0 if (x0 + x1) / 2 > c else -1.0
            xa, xb = sorted((c, c + inside * depth))
            return (xa, u - half, xb, u + half)
        inside = 1.0 if (z0 + z1) / 2 > c else -1.0
        za, zb = sorted((c, c + inside * depth))
        return (u - half, za, u + half, zb)


def _overlap(a: Rect, b: Rect) -> bool:
    return min(a[2], b[2]) - max(a[0], b[0]) > 1e-4 and min(a[3], b[3]) - max(a[1], b[1]) > 1e-4


def _windows(
    cells: dict[int, Rect], rooms: list[RoomRequest], rules: BuildingRules, width: float, depth: float, doors: _Doors
) -> list[BuildingWindow]:
    out: list[BuildingWindow] = []
    t = rules.wall_thickness
    for k in sorted(cells):
        rule = rules.rule(rooms[k].room_type)
        if not rule.needs_window:
            continue
        walls = sorted(_exterior(cells[k], width, depth), key=lambda e: (-(e[3] - e[2]), e[0], e[1]))
        for axis, c, lo, hi in walls[:1]:
            lo, hi = lo + t / 2 + 0.3, hi - t / 2 - 0.3
            # keep clear of the entrance on the same wall
            for d in doors.doors:
                if OUTSIDE in d.connects and d.connects[1] == rooms[k].id:
                    du = d.position[1] if axis == "x" else d.position[0]
                    dc = d.position[0] if axis == "x" else d.position[1]
                    if abs(dc - c) < EPS:
                        if du - lo > hi - du:
                            hi = du - d.width / 2 - 0.3
                        else:
                            lo = du + d.width / 2 + 0.3
            if hi - lo < 0.5:
                continue
            w = round(min(rules.window_width, hi - lo), 3)
            u = (lo + hi) / 2
            pos = (c, u) if axis == "x" else (u, c)
            out.append(
                BuildingWindow(
                    id=f"window_{len(out)}",
                    room_id=rooms[k].id,
                    position=(round(pos[0], 4), round(pos[1], 4)),
                    width=w,
                    height=rules.window_height,
                    sill=rules.window_sill,
                )
            )
    return out

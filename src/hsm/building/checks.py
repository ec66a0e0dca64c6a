"""Checks of a furnished building, as in the scene report (``report.checks``) and the tests.

* ``no_overlap``: no two rooms overlap (more than 1 cm²);
* ``connected``: every room is reached from the entrance through doors;
* ``door_walkways``: from every door, on each side, a 0.8 m wide walker stands just inside the room and
  reaches at least a quarter of the room's open floor (raster of the floor objects, floor coverings left out);
* ``doors_clear``: no floor object stands in front of a door (its 0.8 m × 0.5 m threshold) on either side;
* ``objects_in_rooms``: every object's footprint lies inside its own room (1 cm tolerance);
* ``navigable``: a 0.6 m wide walker goes from the entrance through every door of the house.
"""

from __future__ import annotations

import math

import numpy as np

from ..room import Room
from ..scene import HouseCheck, Scene, SceneObject
from .models import OUTSIDE, Building, BuildingDoor

CELL = 0.05
WALKWAY = 0.8
NAV_WIDTH = 0.6
THRESHOLD_DEPTH = 0.5
INTO_ROOM = 0.25
"""Share of a room's open floor (for a 0.8 m walker) the walkway from each of its doors must reach."""


def _poly(vertices: list[tuple[float, float]]):  # -> shapely Polygon
    from shapely.geometry import Polygon

    return Polygon(vertices)


def no_overlap(b: Building) -> HouseCheck:
    bad = []
    polys = [(r.id, _poly(r.vertices)) for r in b.rooms]
    for i, (a, pa) in enumerate(polys):
        for c, pc in polys[i + 1 :]:
            area = pa.intersection(pc).area
            if area > 1e-4:
                bad.append(f"{a} and {c} overlap by {area:.2f} m²")
    return HouseCheck(name="no_overlap", passed=not bad, detail="; ".join(bad) or f"{len(polys)} rooms, none overlap")


def reached(b: Building) -> set[str]:
    seen = {r for d in b.entrances() for r in d.connects if r != OUTSIDE}
    todo = list(seen)
    while todo:
        k = todo.pop()
        for d in b.doors:
            if k in d.connects:
                for r in d.connects:
                    if r != OUTSIDE and r not in seen:
                        seen.add(r)
                        todo.append(r)
    return seen


def connected(b: Building) -> HouseCheck:
    if not b.entrances():
        return HouseCheck(name="connected", passed=False, detail="no entrance door")
    got = reached(b)
    missing = [r.id for r in b.rooms if r.id not in got]
    return HouseCheck(
        name="connected",
        passed=not missing,
        detail=f"not reached from the entrance: {', '.join(missing)}"
        if missing
        else f"all {len(b.rooms)} rooms reached from the entrance",
    )


def _blocking(o: SceneObject) -> bool:
    from .. import categories as cats

    return o.level == "floor" and not cats.is_floor_covering(o.category)


def _sides(b: Building, d: BuildingDoor) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """For each room a door opens into: ``(room id, door centre on the room's wall, unit normal into the room)``
    and the door's direction along the wall."""
    from .geometry import clockwise, wall_hit

    out = []
    for rid in d.connects:
        if rid == OUTSIDE:
            continue
        verts = clockwise(b.room(rid).vertices)
        hit = wall_hit(verts, d.position, 1.0)
        if hit is None:
            continue
        a, c = np.asarray(verts[hit[0]], float), np.asarray(verts[(hit[0] + 1) % len(verts)], float)
        t = (c - a) / np.linalg.norm(c - a)
        inward = np.array([-t[1], t[0]])  # clockwise in (x, z): the interior is on this side
        p = a + t * hit[1]
        if not _poly(verts).buffer(1e-6).contains(_point(p + inward * 0.05)):
            inward = -inward
        out.append((rid, p, np.concatenate([inward, t])))
    return out


def _point(p: np.ndarray):
    from shapely.geometry import Point

    return Point(float(p[0]), float(p[1]))


def doors_clear(b: Building, scene: Scene) -> HouseCheck:
    from shapely.geometry import Polygon

    bad = []
    by_room: dict[str, list[SceneObject]] = {}
    for o in scene.objects:
        if o.room_id is not None and _blocking(o):
            by_room.setdefault(o.room_id, []).append(o)
    for d in b.doors:
        for rid, p, frame in _sides(b, d):
            n, t = frame[:2], frame[2:]
            half = max(d.width, WALKWAY) / 2
            box = Polygon(
                [
                    tuple(p - t * half),
                    tuple(p + t * half),
                    tuple(p + t * half + n * THRESHOLD_DEPTH),
                    tuple(p - t * half + n * THRESHOLD_DEPTH),
                ]
            )
            hits = [o.id for o in by_room.get(rid, []) if Polygon(o.footprint()).intersection(box).area > 1e-3]
            if hits:
                bad.append(f"{d.id} in {rid}: {', '.join(hits)}")
    return HouseCheck(
        name="doors_clear", passed=not bad, detail="; ".join(bad) or f"{len(b.doors)} doors clear on both sides"
    )


def objects_in_rooms(b: Building, scene: Scene) -> HouseCheck:
    from shapely.geometry import Polygon

    rooms = {r.id: _poly(r.vertices).buffer(0.01) for r in b.rooms}
    bad = []
    for o in scene.objects:
        room = rooms.get(o.room_id or "")
        if room is None:
            bad.append(f"{o.id}: no room")
            continue
        fp = Polygon(o.footprint())
        if fp.difference(room).area > 1e-3:
            bad.append(f"{o.id} leaves {o.room_id}")
    return HouseCheck(
        name="objects_in_rooms",
        passed=not bad,
        detail="; ".join(bad[:8]) or f"{len(scene.objects)} objects inside their rooms",
    )


def _raster(b: Building, scene: Scene, width: float, doors: bool) -> tuple[np.ndarray, tuple[float, float]]:
    """Where a walker ``width`` wide can stand (its centre), over the whole house: inside rooms, off the floor
    objects; with ``doors`` the door openings bridge the walls."""
    from matplotlib.path import Path

    xs = [x for r in b.rooms for x, _ in r.vertices]
    zs = [z for r in b.rooms for _, z in r.vertices]
    x0, z0 = min(xs) - 1.0, min(zs) - 1.0
    nx, nz = int((max(xs) + 1.0 - x0) / CELL) + 1, int((max(zs) + 1.0 - z0) / CELL) + 1
    pts = _cell_centres(x0, z0, nx, nz)
    free = np.zeros(nx * nz, bool)
    for r in b.rooms:
        free |= Path(np.asarray(r.vertices)).contains_points(pts)
    if doors:
        for d in b.doors:
            for _rid, p, frame in _sides(b, d):
                n, t = frame[:2], frame[2:]
                half = d.width / 2
                wall = b_thickness(b, d)
                quad = [
                    p - t * half - n * (wall + 0.02),
                    p + t * half - n * (wall + 0.02),
                    p + t * half + n * 0.1,
                    p - t * half + n * 0.1,
                ]
                free |= Path(np.asarray(quad)).contains_points(pts)
    return _walker_cells(free, pts, scene.objects, (nz, nx), width), (x0, z0)


def _cell_centres(x0: float, z0: float, nx: int, nz: int) -> np.ndarray:
    """(nx * nz, 2) centres (x, z) of a grid of :data:`CELL` cells from corner (x0, z0), row by row."""
    gx, gz = np.meshgrid(x0 + (np.arange(nx) + 0.5) * CELL, z0 + (np.arange(nz) + 0.5) * CELL)
    return np.column_stack([gx.ravel(), gz.ravel()])


def _walker_cells(
    free: np.ndarray, pts: np.ndarray, objects: list[SceneObject], shape: tuple[int, int], width: float
) -> np.ndarray:
    """The cells of ``free`` (flat, over ``pts``) where the centre of a walker ``width`` wide stands off every
    blocking floor object: the free floor eroded by the walker's disk, shaped ``shape`` (rows, columns). ``free``
    is cleared in place where objects stand."""
    from matplotlib.path import Path
    from scipy import ndimage

    for o in objects:
        if _blocking(o):
            free &= ~Path(o.footprint()).contains_points(pts)
    rad = int(math.ceil(width / 2 / CELL))
    yy, xx = np.mgrid[-rad : rad + 1, -rad : rad + 1]
    disk = (xx**2 + yy**2) * CELL**2 <= (width / 2) ** 2
    return ndimage.binary_erosion(free.reshape(shape), structure=disk, border_value=0)


def b_thickness(b: Building, d: BuildingDoor) -> float:
    """The wall's thickness at a door: twice the distance from its centre to a room's wall (at least 5 cm)."""
    from .geometry import clockwise, wall_hit

    dist = [
        h[2]
        for rid in d.connects
        if rid != OUTSIDE
        if (h := wall_hit(clockwise(b.room(rid).vertices), d.position, 1.0)) is not None
    ]
    return max(0.05, 2 * max(dist, default=0.0) + 0.02)


def _cell(p: np.ndarray, origin: tuple[float, float], shape: tuple[int, ...]) -> tuple[int, int] | None:
    i, j = int((p[1] - origin[1]) / CELL), int((p[0] - origin[0]) / CELL)
    return (i, j) if 0 <= i < shape[0] and 0 <= j < shape[1] else None


def _near_free(grid: np.ndarray, c: tuple[int, int] | None, reach: int) -> tuple[int, int] | None:
    """The free cell nearest ``c`` within ``reach`` cells."""
    if c is None:
        return None
    best = None
    for di in range(-reach, reach + 1):
        for dj in range(-reach, reach + 1):
            i, j = c[0] + di, c[1] + dj
            if 0 <= i < grid.shape[0] and 0 <= j < grid.shape[1] and grid[i, j]:
                d = di * di + dj * dj
                if best is None or d < best[0]:
                    best = (d, (i, j))
    return None if best is None else best[1]


def door_walkways(b: Building, scene: Scene) -> HouseCheck:
    from scipy import ndimage

    grid, origin = _raster(b, scene, WALKWAY, doors=False)
    labels, n = ndimage.label(grid)
    bad = []
    for d in b.doors:
        for rid, p, frame in _sides(b, d):
            n_in = frame[:2]
            c = _near_free(grid, _cell(p + n_in * (WALKWAY / 2 + 0.05), origin, grid.shape), int(0.3 / CELL))
            if c is None:
                bad.append(f"{d.id} into {rid}: no 0.8 m walkway from the door")
                continue
            room_cells = _room_mask(b, rid, grid.shape, origin) & grid
            share = float((labels[room_cells] == labels[c]).sum()) / max(int(room_cells.sum()), 1)
            if share < INTO_ROOM:
                bad.append(f"{d.id} into {rid}: the 0.8 m walkway from the door does not reach the room's open area")
    return HouseCheck(
        name="door_walkways",
        passed=not bad,
        detail="; ".join(bad) or f"a 0.8 m walkway from each of {len(b.doors)} doors into its rooms",
    )


def _room_mask(b: Building, rid: str, shape: tuple[int, ...], origin: tuple[float, float]) -> np.ndarray:
    from matplotlib.path import Path

    gx, gz = np.meshgrid(origin[0] + (np.arange(shape[1]) + 0.5) * CELL, origin[1] + (np.arange(shape[0]) + 0.5) * CELL)
    pts = np.column_stack([gx.ravel(), gz.ravel()])
    return Path(np.asarray(b.room(rid).vertices)).contains_points(pts).reshape(shape)


def navigable(b: Building, scene: Scene) -> HouseCheck:
    from scipy import ndimage

    grid, origin = _raster(b, scene, NAV_WIDTH, doors=True)
    labels, _n = ndimage.label(grid)
    start = None
    for d in b.entrances():
        for _rid, p, frame in _sides(b, d):
            start = _near_free(grid, _cell(p + frame[:2] * 0.4, origin, grid.shape), int(0.4 / CELL))
    if start is None:
        return HouseCheck(name="navigable", passed=False, detail="no free floor inside the entrance")
    home = labels[start]
    bad = []
    for d in b.doors:
        for rid, p, frame in _sides(b, d):
            c = _near_free(grid, _cell(p + frame[:2] * 0.4, origin, grid.shape), int(0.4 / CELL))
            if c is None or labels[c] != home:
                bad.append(f"{d.id} ({rid} side)")
    return HouseCheck(
        name="navigable",
        passed=not bad,
        detail=f"a 0.6 m walker cannot reach {', '.join(bad)} from the entrance"
        if bad
        else f"a 0.6 m walker reaches all {len(b.doors)} doors from the entrance",
    )


def check_building(b: Building, scene: Scene) -> list[HouseCheck]:
    return [
        no_overlap(b),
        connected(b),
        door_walkways(b, scene),
        doors_clear(b, scene),
        objects_in_rooms(b, scene),
        navigable(b, scene),
    ]


def _room_grid(room: Room, objects: list[SceneObject], width: float) -> tuple[np.ndarray, tuple[float, float]]:
    """Walker-centre cells of a one-room scene for a walker ``width`` wide, past its floor objects."""
    from matplotlib.path import Path

    x0, z0, x1, z1 = room.bounds()
    nx, nz = int((x1 - x0) / CELL) + 1, int((z1 - z0) / CELL) + 1
    pts = _cell_centres(x0, z0, nx, nz)
    free = Path(np.asarray(room.vertices)).contains_points(pts)
    return _walker_cells(free, pts, objects, (nz, nx), width), (x0, z0)


def _door_cells(room: Room, grid: np.ndarray, origin: tuple[float, float], depth: float) -> list:
    walls = room.walls()
    out = []
    for d in room.doors:
        w = walls[d.wall]
        out.append(
            _near_free(grid, _cell(w.point_at(d.position) + w.inward * depth, origin, grid.shape), int(0.4 / CELL))
        )
    return out


def room_passable(room: Room, objects: list[SceneObject]) -> str | None:
    """Why a one-room scene of a building fails its doors, or ``None``: from each door a 0.8 m walkway reaches a
    quarter of the open floor, and a 0.6 m walker goes from every door to every other (the furnishing step
    re-seeds a room where this fails)."""
    from scipy import ndimage

    grid, origin = _room_grid(room, objects, WALKWAY)
    labels, _n = ndimage.label(grid)
    total = max(int(grid.sum()), 1)
    for d, c in zip(room.doors, _door_cells(room, grid, origin, WALKWAY / 2 + 0.05), strict=True):
        if c is None or float((labels == labels[c]).sum()) / total < INTO_ROOM:
            return f"no 0.8 m walkway from {d.id} into the room"
    if len(room.doors) < 2:
        return None
    grid, origin = _room_grid(room, objects, NAV_WIDTH)
    labels, _n = ndimage.label(grid)
    cells = _door_cells(room, grid, origin, 0.4)
    if any(c is None for c in cells) or len({int(labels[c]) for c in cells if c is not None}) > 1:
        return "a 0.6 m walker cannot go from every door to every other"
    return None

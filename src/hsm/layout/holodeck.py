"""Holodeck layout problems: load them, solve them with the DFS solver, judge them as Holodeck does.

A problem file (``shared/bench/layout/*.json``) holds the room polygon in centimetres,
footprints ``[name, [x_cm, z_cm]]`` (Holodeck's +10 cm buffer included), the constraint
plan in Holodeck's text language (``name | edge | near, other | ...``) and the door boxes.

Judging follows Holodeck's own predicates (``DFS_Solver_Floor`` in Holodeck's
``floor_objects.py``, re-implemented here): edge = back centre within 10 cm of a wall;
near < 150 cm and far >= 150 cm between footprints; relative, direction and alignment
predicates relative to the target's rotation; a dropped object fails all its constraints.
"""

from __future__ import annotations

import difflib
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from shapely.geometry import LineString, Point, Polygon, box

from ..conventions import front_vector
from ..errors import InputError
from ..relations import Boxes, Rel, Side, side_axis
from ..relations.geometry import to_local
from .dfs import solve_layout
from .types import LayoutItem, LayoutProblem, LayoutResult, Relation, SolverConfig, WallSpec

CONSTRAINT_TYPES = {
    "edge": "global", "middle": "global", "in front of": "relative", "behind": "relative", "left of": "relative",
    "right of": "relative", "side of": "relative", "around": "relative", "face to": "direction",
    "face same as": "direction", "aligned": "alignment", "center alignment": "alignment",
    "center aligned": "alignment", "aligned center": "alignment", "edge alignment": "alignment",
    "near": "distance", "far": "distance",
}


@dataclass
class Constraint:
    name: str
    kind: str
    target: str | None = None


@dataclass
class HolodeckProblem:
    vertices_cm: list[tuple[float, float]]
    objects: list[tuple[str, tuple[float, float]]]
    constraints: dict[str, list[Constraint]]
    doors_cm: list[list[tuple[float, float]]] = field(default_factory=list)

    @property
    def grid_cm(self) -> int:
        """Holodeck's grid size: max(room_x // 20, room_z // 20), room size truncated to whole metres."""
        xs = [v[0] for v in self.vertices_cm]
        zs = [v[1] for v in self.vertices_cm]
        rx = int((max(xs) - min(xs)) / 100) * 100
        rz = int((max(zs) - min(zs)) / 100) * 100
        return max(rx // 20, rz // 20)


def parse_constraints(text: str, names: list[str]) -> dict[str, list[Constraint]]:
    """Holodeck's parser: one ``name | c1 | c2, target`` line per object; targets must come earlier."""
    out: dict[str, list[Constraint]] = {}
    for line in (ln.lower() for ln in text.split("\n") if "|" in ln):
        line = re.sub(r"^(\d+[\.\)]\s*|- )", "", line).rstrip(".")
        parts = line.split("|")
        name = parts[0].replace("*", "").strip()
        if name not in names:
            continue
        out[name] = []
        for c in parts[1:]:
            c = c.strip()
            cname = c.split(",")[0].strip()
            if cname == "n/a":
                continue
            if cname not in CONSTRAINT_TYPES:
                cname = (difflib.get_close_matches(cname, list(CONSTRAINT_TYPES), n=1, cutoff=0.0) or ["middle"])[0]
            kind = CONSTRAINT_TYPES[cname]
            if kind == "global":
                out[name].append(Constraint(cname, kind))
                continue
            bits = c.split(",")
            if len(bits) < 2:
                continue
            target = bits[1].strip()
            if target not in out:
                continue
            if cname == "around":
                out[name] += [Constraint("near", "distance", target), Constraint("face to", "direction", target)]
            elif cname == "in front of":
                out[name] += [Constraint("in front of", "relative", target),
                              Constraint("center aligned", "alignment", target)]
            else:
                out[name].append(Constraint(cname, kind, target))
    return out


def load_problem(path: str | Path) -> HolodeckProblem:
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"layout problem not found: {p}") from None
    except json.JSONDecodeError as e:
        raise InputError(f"layout problem {p} is not valid JSON: {e.msg} at line {e.lineno}") from None
    try:
        verts = [(float(x), float(z)) for x, z in data["room_vertices_cm"]]
        objects = [(str(n), (float(d[0]), float(d[1]))) for n, d in data["objects"]]
        doors = [[(float(x), float(z)) for x, z in v[2]] for v in data.get("initial_state", {}).values()]
        text = str(data.get("constraint_plan", ""))
    except (KeyError, TypeError, ValueError, IndexError) as e:
        raise InputError(f"layout problem {p} lacks room_vertices_cm / objects / initial_state ({e})") from None
    names = [n for n, _ in objects]
    return HolodeckProblem(verts, objects, parse_constraints(text, names), doors)


# --- solving -------------------------------------------------------------------------

_EDGE = 0.02
"""Fall-off (m) of Holodeck's distance thresholds in the solver's score (its judge is a hard threshold)."""
_REL_MAP: dict[str, list[tuple[Rel, tuple[float, float, float] | None]]] = {
    # Holodeck's own distance thresholds (centimetres in its code): near < 150 cm, far >= 150 cm
    "near": [(Rel.NEAR, (-1.0, 1.5 - _EDGE, _EDGE))], "far": [(Rel.FAR, (1.5 + _EDGE, math.inf, _EDGE))],
    "in front of": [(Rel.IN_FRONT_OF, None)], "behind": [(Rel.BEHIND, None)],
    # Holodeck's "left of" (x < min x at rotation 0) is the target's local -X: hsm's left_of
    # Holodeck's "side of" is the target's left or right: one subject of on_each_side
    "left of": [(Rel.LEFT_OF, None)], "right of": [(Rel.RIGHT_OF, None)], "side of": [(Rel.ON_EACH_SIDE, None)],
    "face to": [(Rel.FACE_TO, None)], "face same as": [(Rel.FACE_SAME_AS, None)],
    "center aligned": [(Rel.CENTER_ALIGNED, None)],
}


def to_layout_problem(hp: HolodeckProblem) -> LayoutProblem:
    verts = [(x / 100.0, z / 100.0) for x, z in hp.vertices_cm]
    region = Polygon(verts)
    if not region.is_valid or region.area <= 0:
        raise InputError("layout problem room polygon is invalid")
    sign = 1.0 if _signed_area(verts) > 0 else -1.0
    walls = []
    for i in range(len(verts)):
        a, b = np.array(verts[i]), np.array(verts[(i + 1) % len(verts)])
        d = (b - a) / np.linalg.norm(b - a)
        n = sign * np.array([-d[1], d[0]])
        walls.append(WallSpec(i, tuple(a), tuple(b), (float(n[0]), float(n[1]))))
    items, rels = [], []
    for name, (w, d) in hp.objects:
        cons = hp.constraints.get(name, [])
        edge = any(c.name == "edge" for c in cons) or not any(c.kind == "global" for c in cons)
        items.append(LayoutItem(id=name, width=w / 100.0, depth=d / 100.0, against_wall=edge))
        for c in cons:
            if c.target is None:
                continue
            for k, rng in _REL_MAP[c.name if c.name in _REL_MAP else "center aligned"]:
                rels.append(Relation(name, k, c.target, distance_range=rng))
    doors = [Polygon([(x / 100.0, z / 100.0) for x, z in dv]) for dv in hp.doors_cm]
    return LayoutProblem(region=region, items=items, walls=walls, obstacles=doors, relations=rels, kind="floor")


def _signed_area(v: list[tuple[float, float]]) -> float:
    a = np.asarray(v)
    return 0.5 * float(np.sum(a[:, 0] * np.roll(a[:, 1], -1) - np.roll(a[:, 0], -1) * a[:, 1]))


# --- judging (Holodeck's predicates, centimetres) -------------------------------------------

@dataclass
class _Obj:
    center: tuple[float, float]
    rotation: int
    poly: Polygon
    half_depth: float
    half_width: float = 0.0


def _objects_cm(hp: HolodeckProblem, result: LayoutResult) -> dict[str, _Obj]:
    dims = dict(hp.objects)
    out = {}
    for name, p in result.placements.items():
        w, d = dims[name]
        rot = int(round(p.yaw_deg / 90.0)) * 90 % 360
        cx, cz = p.x * 100.0, p.z * 100.0
        hx, hz = (w / 2, d / 2) if rot in (0, 180) else (d / 2, w / 2)
        out[name] = _Obj((cx, cz), rot, box(cx - hx, cz - hz, cx + hx, cz + hz), d / 2, w / 2)
    return out


def _front(rotation: int) -> tuple[float, float]:
    f = front_vector(float(rotation))
    return float(round(f[0], 12)), float(round(f[2], 12))


def holds(c: Constraint, o: _Obj, t: _Obj | None, room: Polygon, grid: float) -> bool:
    """One Holodeck predicate for object ``o`` (and target ``t``)."""
    if c.name == "edge":
        f = _front(o.rotation)
        back = Point(o.center[0] - f[0] * o.half_depth, o.center[1] - f[1] * o.half_depth)
        return room.boundary.distance(back) <= 10.0
    assert t is not None
    x, z = o.center
    if c.kind == "distance":
        dist = t.poly.distance(o.poly)
        return dist < 150.0 if c.name == "near" else dist >= 150.0
    if c.kind == "alignment":
        return abs(x - t.center[0]) < 5 or abs(z - t.center[1]) < 5
    if c.kind == "direction":
        if c.name == "face to":
            f = _front(o.rotation)
            return LineString([(x, z), (x + 1e6 * f[0], z + 1e6 * f[1])]).intersects(t.poly)
        if c.name == "face same as":
            return o.rotation == t.rotation
        return o.rotation == (t.rotation + 180) % 360
    # relative: the subject's centre against the target's sides, in the target's frame (hsm.relations.sides)
    ref = Boxes.of(t.center[0], t.center[1], float(t.rotation), t.half_width, t.half_depth)
    u, v = (float(a[0]) for a in to_local(ref, x, z))
    if c.name == "side of":
        return abs(v) <= t.half_depth + 1e-6
    axis, sign = side_axis(_HOLODECK_SIDE[c.name])
    along, across = (u, v) if axis == 0 else (v, u)
    h_along, h_across = (t.half_width, t.half_depth) if axis == 0 else (t.half_depth, t.half_width)
    if c.name == "in front of":  # Holodeck: centred on the target within one grid cell
        return bool(sign * along > h_along + 1e-6 and abs(across) < grid)
    return bool(sign * along > h_along + 1e-6 and abs(across) <= h_across + 1e-6)


_HOLODECK_SIDE = {"left of": Side.LEFT, "right of": Side.RIGHT, "in front of": Side.FRONT, "behind": Side.BACK}


def judge(hp: HolodeckProblem, result: LayoutResult) -> tuple[int, int]:
    """``(satisfied, total)`` constraints (``middle`` is not a predicate and not counted)."""
    room = Polygon(hp.vertices_cm)
    objs = _objects_cm(hp, result)
    sat = total = 0
    for name, cons in hp.constraints.items():
        for c in cons:
            if c.name == "middle":
                continue
            total += 1
            o = objs.get(name)
            t = objs.get(c.target) if c.target else None
            if o is None or (c.target is not None and t is None):
                continue
            sat += holds(c, o, t, room, hp.grid_cm)
    return sat, total


def run_bench(path: str | Path, config: SolverConfig | None = None) -> dict:
    """Solve one Holodeck problem and return the benchmark record (see ``hsm layout-bench``).

    ``time_to_first_complete_s`` equals ``time_s`` when no complete layout was found
    (then ``placed < total``).
    """
    hp = load_problem(path)
    problem = to_layout_problem(hp)
    result = solve_layout(problem, config or SolverConfig())
    sat, total = judge(hp, result)
    st = result.stats
    return {
        "placed": len(result.placements),
        "total": len(hp.objects),
        "time_to_first_complete_s": float(st.time_to_first_complete_s if st.time_to_first_complete_s is not None
                                          else st.time_s),
        "time_s": float(st.time_s),
        "constraints_satisfied": int(sat),
        "constraints_total": int(total),
        "placements": {n: [[round(p.x * 100.0, 2), round(p.z * 100.0, 2)], int(round(p.yaw_deg / 90.0)) * 90 % 360]
                       for n, p in result.placements.items()},
        "unplaced": {k: v for k, v in result.unplaced.items()},
    }


def layout_is_valid(hp: HolodeckProblem, record: dict) -> list[str]:
    """Problems with a benchmark record's placements: overlaps, outside the room, door box blocked."""
    room = Polygon(hp.vertices_cm).buffer(1e-6)
    dims = dict(hp.objects)
    polys = {}
    errs = []
    for name, ((x, z), rot) in record["placements"].items():
        w, d = dims[name]
        hx, hz = (w / 2, d / 2) if rot in (0, 180) else (d / 2, w / 2)
        polys[name] = box(x - hx, z - hz, x + hx, z + hz)
        if not room.contains(polys[name]):
            errs.append(f"{name} outside the room")
    names = sorted(polys)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if polys[a].intersection(polys[b]).area > 1e-3:
                errs.append(f"{a} overlaps {b}")
        if any(polys[a].intersection(Polygon(dv)).area > 1e-3 for dv in hp.doors_cm):
            errs.append(f"{a} blocks the door box")
    return errs


__all__ = ["HolodeckProblem", "judge", "layout_is_valid", "load_problem", "parse_constraints", "run_bench",
           "to_layout_problem"]

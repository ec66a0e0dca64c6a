"""Storage furniture: bookcases, cubby shelving, TV stands, cabinets, dressers, wardrobes.

Shelf regions are exact: for each level the top face of the board, the clear
width between the side panels (or dividers), the depth from the back panel's
front face to the front edge, and the clearance up to the underside of the
board above.
"""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, METAL, AnalyticRegion, Style, centered_rect, generator, rect, top
from .parts import box_span, cylinder

BOARD = 0.02
BACK = 0.008
HANDLE = 0.025
FRONT = 0.018


def _board_t(w: float, h: float, d: float) -> float:
    return float(np.clip(min(w, h, d) * 0.05, 0.012, 0.025))


def _shelf_frame(w, h, d, s: Style, levels: int, back: bool, plinth: float, wood, columns: int = 1):
    """Open carcass: sides, full-width top, back, bottom board + evenly spaced shelves (+ dividers).

    Returns parts and, per level and column, ``(y_surface, x0, x1, z0, z1, clearance)``.
    """
    t = _board_t(w, h, d)
    bt = BACK if back else 0.0
    parts = [box_span((-w / 2, 0, -d / 2), (-w / 2 + t, h - t, d / 2), wood, "side"),
             box_span((w / 2 - t, 0, -d / 2), (w / 2, h - t, d / 2), wood, "side"),
             box_span((-w / 2, h - t, -d / 2), (w / 2, h, d / 2), wood, "top")]
    if back:
        parts.append(box_span((-w / 2 + t, plinth, -d / 2), (w / 2 - t, h - t, -d / 2 + bt), wood, "back"))
    if plinth > 0:
        parts.append(box_span((-w / 2 + t, 0, d / 2 - 0.03), (w / 2 - t, plinth, d / 2 - 0.01), DARK, "plinth"))
    gap = (h - t - plinth) / levels
    inner0, inner1 = -w / 2 + t, w / 2 - t
    cw = (inner1 - inner0 - (columns - 1) * t) / columns
    cells = []
    for k in range(levels):
        y = plinth + k * gap
        parts.append(box_span((inner0, y, -d / 2 + bt), (inner1, y + t, d / 2), wood, "shelf"))
        y_next = plinth + (k + 1) * gap  # underside of the board above
        for c in range(columns):
            x0 = inner0 + c * (cw + t)
            cells.append((y + t, x0, x0 + cw, -d / 2 + bt, d / 2, y_next - (y + t)))
            if c < columns - 1:
                parts.append(box_span((x0 + cw, y + t, -d / 2 + bt), (x0 + cw + t, y_next, d / 2), wood, "divider"))
    return parts, cells, t


@generator("bookshelf", keys=("levels", "back", "doors"))
def bookshelf(w, h, d, s: Style):
    """Bookcase: ``levels`` shelf surfaces (bottom board included), optional back and lower doors."""
    wood = s.color("wood")
    levels = s.int("levels", max(2, round(h / 0.36)), 1, 12)
    back = s.flag("back", True)
    doors = s.flag("doors", False)
    plinth = 0.06 if h > 0.9 else 0.0
    parts, cells, t = _shelf_frame(w, h, d, s, levels, back, plinth, wood)
    regions = [AnalyticRegion(y, rect(x0, x1, z0, z1), c, False) for y, x0, x1, z0, z1, c in cells]
    if doors and levels >= 2:
        # doors close the lower half; those levels are reported as enclosed
        n_closed = levels // 2
        y1 = plinth + n_closed * (h - t - plinth) / levels
        parts += [box_span((-w / 2 + t, plinth + 0.003, d / 2 - FRONT), (-0.002, y1 - 0.003, d / 2), wood, "door"),
                  box_span((0.002, plinth + 0.003, d / 2 - FRONT), (w / 2 - t, y1 - 0.003, d / 2), wood, "door")]
        _trim_shelves_behind_doors(parts, d, n_closed)
        for r in regions[:n_closed]:
            xs = [p[0] for p in r.polygon]
            r.polygon = rect(min(xs), max(xs), r.polygon[0][1], d / 2 - FRONT)
            r.enclosed = True
    regions.append(top(h, centered_rect(w, d)))
    return parts, regions


def _trim_shelves_behind_doors(parts, d, n_closed):
    """Shorten the first ``n_closed`` shelf boards so the doors do not intersect them."""
    shelves = [p for p in parts if p.metadata["part"] == "shelf"][:n_closed]
    for p in shelves:
        v = p.vertices.copy()
        v[:, 2] = np.minimum(v[:, 2], d / 2 - FRONT)
        p.vertices = v


@generator("shelving_unit", "cubby", keys=("levels", "columns", "back"))
def shelving_unit(w, h, d, s: Style):
    """Cubby shelving: ``levels`` rows × ``columns`` open compartments."""
    wood = s.color("wood")
    levels = s.int("levels", max(1, round(h / 0.38)), 1, 12)
    columns = s.int("columns", max(1, round(w / 0.38)), 1, 12)
    parts, cells, _ = _shelf_frame(w, h, d, s, levels, s.flag("back", True), 0.0, wood, columns)
    regions = [AnalyticRegion(y, rect(x0, x1, z0, z1), c, False) for y, x0, x1, z0, z1, c in cells]
    regions.append(top(h, centered_rect(w, d)))
    return parts, regions


@generator("shoe_rack", keys=("levels",))
def shoe_rack(w, h, d, s: Style):
    """Open rack without a back: ``levels`` boards."""
    wood = s.color("wood")
    levels = s.int("levels", max(2, round(h / 0.2)), 1, 8)
    parts, cells, _ = _shelf_frame(w, h, d, s, levels, False, 0.0, wood)
    regions = [AnalyticRegion(y, rect(x0, x1, z0, z1), c, False) for y, x0, x1, z0, z1, c in cells]
    regions.append(top(h, centered_rect(w, d)))
    return parts, regions


@generator("tv_stand", keys=("columns", "doors"))
def tv_stand(w, h, d, s: Style):
    """Low media console on short legs: open bays (``columns``), optional doors on the outer bays."""
    wood = s.color("wood")
    leg_h = min(0.08, h * 0.15)
    t = _board_t(w, h, d)
    bays = s.int("columns", 3 if w > 1.3 else 2, 1, 6)
    parts = [box_span((-w / 2, leg_h, -d / 2), (-w / 2 + t, h - t, d / 2), wood, "side"),
             box_span((w / 2 - t, leg_h, -d / 2), (w / 2, h - t, d / 2), wood, "side"),
             box_span((-w / 2, h - t, -d / 2), (w / 2, h, d / 2), wood, "top"),
             box_span((-w / 2 + t, leg_h, -d / 2), (w / 2 - t, leg_h + t, d / 2), wood, "bottom"),
             box_span((-w / 2 + t, leg_h + t, -d / 2), (w / 2 - t, h - t, -d / 2 + BACK), wood, "back")]
    for sx in (-1, 1):
        for sz in (-1, 1):
            parts.append(box_span((sx * (w / 2 - 0.03) - 0.02, 0, sz * (d / 2 - 0.03) - 0.02),
                                  (sx * (w / 2 - 0.03) + 0.02, leg_h, sz * (d / 2 - 0.03) + 0.02), DARK, "leg"))
    inner0, inner1 = -w / 2 + t, w / 2 - t
    bw = (inner1 - inner0 - (bays - 1) * t) / bays
    regions = []
    doors = s.flag("doors", False) and bays >= 3
    for b in range(bays):
        x0 = inner0 + b * (bw + t)
        if b < bays - 1:
            parts.append(box_span((x0 + bw, leg_h + t, -d / 2 + BACK), (x0 + bw + t, h - t, d / 2), wood, "divider"))
        closed = doors and b in (0, bays - 1)
        z1 = d / 2 - FRONT if closed else d / 2
        if closed:
            parts.append(box_span((x0 + 0.002, leg_h + t + 0.002, z1), (x0 + bw - 0.002, h - t - 0.002, d / 2),
                                  wood, "door"))
        r = AnalyticRegion(leg_h + t, rect(x0, x0 + bw, -d / 2 + BACK, z1), (h - t) - (leg_h + t), False)
        if closed:
            r.enclosed = True
        regions.append(r)
    regions.append(top(h, centered_rect(w, d)))
    return parts, regions


def _closed_body(w, h, d, s: Style, body, top_color, fronts, plinth=0.08, top_t=0.03, overhang=0.0,
                 handle="bar"):
    """A closed carcass with a plinth, a top board and a grid of fronts (doors / drawers) with handles.

    ``fronts`` lists ``(x0, x1, y0, y1, kind)`` in the front plane; every part
    stays inside the bounding box (handles included).
    """
    zf = d / 2 - HANDLE  # front face of the doors
    zc = zf - FRONT      # front face of the carcass
    body_top = h - top_t
    parts = [box_span((-w / 2 + overhang, plinth, -d / 2 + overhang), (w / 2 - overhang, body_top, zc), body,
                      "carcass"),
             box_span((-w / 2, body_top, -d / 2), (w / 2, h, d / 2), top_color, "top")]
    if plinth > 0:
        parts.append(box_span((-w / 2 + overhang + 0.01, 0, -d / 2 + overhang + 0.02),
                              (w / 2 - overhang - 0.01, plinth, zc - 0.04), DARK, "plinth"))
    for x0, x1, y0, y1, kind in fronts:
        g = 0.003
        parts.append(box_span((x0 + g, y0 + g, zc), (x1 - g, y1 - g, zf), body, kind))
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        if kind == "drawer":
            hw = min(0.15, (x1 - x0) * 0.35)
            parts.append(box_span((cx - hw, cy - 0.008, zf), (cx + hw, cy + 0.008, d / 2), METAL, "handle"))
        else:
            # a vertical bar near the opening edge (doors open away from the middle line of the pair)
            hx = x1 - 0.04 if kind == "door_l" else x0 + 0.04
            hh = min(0.12, (y1 - y0) * 0.3)
            parts.append(box_span((hx - 0.008, cy - hh, zf), (hx + 0.008, cy + hh, d / 2), METAL, "handle"))
    return parts


def _door_pair(x0, x1, y0, y1):
    xm = (x0 + x1) / 2
    return [(x0, xm, y0, y1, "door_l"), (xm, x1, y0, y1, "door_r")]


def _drawer_grid(x0, x1, y0, y1, rows, cols):
    out = []
    for r in range(rows):
        for c in range(cols):
            out.append((x0 + (x1 - x0) * c / cols, x0 + (x1 - x0) * (c + 1) / cols,
                        y0 + (y1 - y0) * r / rows, y0 + (y1 - y0) * (r + 1) / rows, "drawer"))
    return out


@generator("cabinet", keys=("doors", "drawers"))
def cabinet(w, h, d, s: Style):
    """Storage cabinet: one drawer row over a pair of doors (or ``drawers`` rows only when ``doors=False``)."""
    body = s.color("wood")
    plinth, top_t = min(0.08, h * 0.1), 0.03
    y0, y1 = plinth, h - top_t
    if s.flag("doors", True):
        n = s.int("drawers", 1 if h > 0.6 else 0, 0, 3)
        dh = min(0.18, (y1 - y0) / 4)
        fronts = _drawer_grid(-w / 2, w / 2, y1 - n * dh, y1, n, 2 if w > 0.7 else 1) if n else []
        fronts += _door_pair(-w / 2, w / 2, y0, y1 - n * dh) if w > 0.5 else [(-w / 2, w / 2, y0, y1 - n * dh,
                                                                               "door_r")]
    else:
        fronts = _drawer_grid(-w / 2, w / 2, y0, y1, s.int("drawers", max(1, round((y1 - y0) / 0.2)), 1, 10), 1)
    return _closed_body(w, h, d, s, body, body, fronts, plinth, top_t), [top(h, centered_rect(w, d))]


@generator("sideboard", keys=("drawers",))
def sideboard(w, h, d, s: Style):
    """Sideboard / buffet: a row of drawers over doors, on legs."""
    body = s.color("wood")
    legs_h = min(0.12, h * 0.15)
    top_t = 0.03
    y0, y1 = legs_h, h - top_t
    cols = max(2, round(w / 0.45))
    dh = min(0.16, (y1 - y0) / 3)
    fronts = _drawer_grid(-w / 2, w / 2, y1 - dh, y1, 1, cols)
    for c in range(cols // 2):
        fronts += _door_pair(-w / 2 + w * 2 * c / cols * 1.0, -w / 2 + w * (2 * c + 2) / cols, y0, y1 - dh)
    if cols % 2:
        fronts.append((w / 2 - w / cols, w / 2, y0, y1 - dh, "door_r"))
    parts = _closed_body(w, h, d, s, body, body, fronts, 0.0, top_t)
    # lift the body: carcass starts at legs_h (fronts already do)
    parts[0] = box_span((-w / 2, legs_h, -d / 2), (w / 2, h - top_t, d / 2 - HANDLE - FRONT), body, "carcass")
    for sx in (-1, 1):
        for sz in (-1, 1):
            x, z = sx * (w / 2 - 0.05), sz * (d / 2 - HANDLE - FRONT - 0.04)
            parts.append(box_span((x - 0.02, 0, z - 0.02), (x + 0.02, legs_h, z + 0.02), DARK, "leg"))
    return parts, [top(h, centered_rect(w, d))]


@generator("dresser", "chest_of_drawers", keys=("drawers", "columns"))
def dresser(w, h, d, s: Style):
    """Chest of drawers: ``drawers`` rows × ``columns`` (two when wide)."""
    body = s.color("wood")
    plinth, top_t = min(0.08, h * 0.1), 0.03
    rows = s.int("drawers", max(2, round((h - plinth) / 0.22)), 1, 10)
    cols = s.int("columns", 2 if w > 0.9 else 1, 1, 4)
    fronts = _drawer_grid(-w / 2, w / 2, plinth, h - top_t, rows, cols)
    return _closed_body(w, h, d, s, body, body, fronts, plinth, top_t), [top(h, centered_rect(w, d))]


@generator("filing_cabinet", keys=("drawers",))
def filing_cabinet(w, h, d, s: Style):
    """Metal filing cabinet with ``drawers`` drawers."""
    body = s.color("metal")
    rows = s.int("drawers", max(2, round(h / 0.3)), 1, 8)
    fronts = _drawer_grid(-w / 2, w / 2, 0.03, h - 0.01, rows, 1)
    return _closed_body(w, h, d, s, body, body, fronts, 0.03, 0.01), [top(h, centered_rect(w, d))]


@generator("nightstand", keys=("drawers", "shelf"))
def nightstand(w, h, d, s: Style):
    """Bedside table: drawers at the top and, with ``shelf``, an open niche below (a region)."""
    body = s.color("wood")
    t = _board_t(w, h, d)
    leg_h = min(0.1, h * 0.18)
    n = s.int("drawers", 1, 1, 3)
    shelf = s.flag("shelf", True)
    zf, zc = d / 2 - HANDLE, d / 2 - HANDLE - FRONT
    parts = [box_span((-w / 2, h - t, -d / 2), (w / 2, h, d / 2), body, "top")]
    for sx in (-1, 1):
        for sz in (-1, 1):
            x, z = sx * (w / 2 - 0.025), sz * (d / 2 - HANDLE - 0.025)
            parts.append(box_span((x - 0.02, 0, z - 0.02), (x + 0.02, leg_h, z + 0.02), body, "leg"))
    regions = [top(h, centered_rect(w, d))]
    drawer_h = (h - t - leg_h) * (0.45 if shelf else 1.0)
    y_dr = h - t - drawer_h
    if shelf:
        parts += [box_span((-w / 2, leg_h, -d / 2), (-w / 2 + t, y_dr, zf), body, "side"),
                  box_span((w / 2 - t, leg_h, -d / 2), (w / 2, y_dr, zf), body, "side"),
                  box_span((-w / 2 + t, leg_h, -d / 2), (w / 2 - t, leg_h + t, zf), body, "bottom"),
                  box_span((-w / 2 + t, leg_h + t, -d / 2), (w / 2 - t, y_dr - t, -d / 2 + BACK), body, "back"),
                  box_span((-w / 2, y_dr - t, -d / 2), (w / 2, y_dr, zf), body, "divider")]
        regions.insert(0, AnalyticRegion(leg_h + t, rect(-w / 2 + t, w / 2 - t, -d / 2 + BACK, zf),
                                         (y_dr - t) - (leg_h + t), False))
    parts.append(box_span((-w / 2, y_dr, -d / 2), (w / 2, h - t, zc), body, "carcass"))
    for f in _drawer_grid(-w / 2, w / 2, y_dr, h - t, n, 1):
        x0, x1, y0, y1, _ = f
        parts.append(box_span((x0 + 0.003, y0 + 0.003, zc), (x1 - 0.003, y1 - 0.003, zf), body, "drawer"))
        cy = (y0 + y1) / 2
        parts.append(cylinder(0.012, HANDLE, (0, cy, zf), METAL, "knob", 10))
        parts[-1].apply_transform(_rot_x_about((0, cy, zf)))
    return parts, regions


def _rot_x_about(p):
    return trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0], p)


@generator("wardrobe", keys=("doors",))
def wardrobe(w, h, d, s: Style):
    """Wardrobe: two (or three when wide) tall doors over a drawer row, with a crown."""
    body = s.color("wood")
    plinth, top_t = 0.08, 0.04
    y1 = h - top_t
    dh = 0.2 if h > 1.5 else 0.0
    n_doors = s.int("doors", 3 if w > 1.5 else 2, 1, 4)
    fronts = _drawer_grid(-w / 2, w / 2, plinth, plinth + dh, 1, 2) if dh else []
    for k in range(n_doors):
        x0, x1 = -w / 2 + w * k / n_doors, -w / 2 + w * (k + 1) / n_doors
        fronts.append((x0, x1, plinth + dh, y1, "door_l" if k % 2 == 0 else "door_r"))
    return _closed_body(w, h, d, s, body, body, fronts, plinth, top_t), [top(h, centered_rect(w, d))]


@generator("counter", "kitchen_counter", keys=("drawers",))
def counter(w, h, d, s: Style):
    """Kitchen base cabinets under a stone worktop: a drawer row over door pairs."""
    body = s.color("light")
    stone = s.accent("stone")
    plinth, top_t = 0.1, 0.04
    y1 = h - top_t
    cols = max(1, round(w / 0.6))
    fronts = _drawer_grid(-w / 2, w / 2, y1 - 0.15, y1, 1, cols)
    cw = w / cols
    for c in range(cols):
        fronts.append((-w / 2 + c * cw, -w / 2 + (c + 1) * cw, plinth, y1 - 0.15, "door_l" if c % 2 else "door_r"))
    return _closed_body(w, h, d, s, body, stone, fronts, plinth, top_t), [top(h, centered_rect(w, d))]


@generator("kitchen_island", keys=())
def kitchen_island(w, h, d, s: Style):
    """Island: cabinets on the front side, a worktop overhanging at the back for stools."""
    body = s.color("light")
    stone = s.accent("stone")
    top_t, plinth = 0.04, 0.1
    over = min(0.25, d * 0.3)
    zf = d / 2 - HANDLE
    zc = zf - FRONT
    parts = [box_span((-w / 2, h - top_t, -d / 2), (w / 2, h, d / 2), stone, "top"),
             box_span((-w / 2 + 0.02, plinth, -d / 2 + over), (w / 2 - 0.02, h - top_t, zc), body, "carcass"),
             box_span((-w / 2 + 0.04, 0, -d / 2 + over + 0.02), (w / 2 - 0.04, plinth, zc - 0.04), DARK, "plinth")]
    cols = max(1, round(w / 0.6))
    cw = (w - 0.04) / cols
    for c in range(cols):
        x0 = -w / 2 + 0.02 + c * cw
        parts.append(box_span((x0 + 0.003, plinth + 0.003, zc), (x0 + cw - 0.003, h - top_t - 0.003, zf), body, "door"))
        parts.append(box_span((x0 + cw / 2 - 0.1, h - top_t - 0.06, zf), (x0 + cw / 2 + 0.1, h - top_t - 0.045,
                                                                          d / 2), METAL, "handle"))
    return parts, [top(h, centered_rect(w, d))]


@generator("toy_chest", keys=())
def toy_chest(w, h, d, s: Style):
    """Toy chest: a painted box with a lid and side grips."""
    body = s.color("plastic")
    lid = s.accent("wood")
    parts = [box_span((-w / 2 + 0.02, 0, -d / 2 + 0.02), (w / 2 - 0.02, h - 0.04, d / 2 - 0.02), body, "body"),
             box_span((-w / 2, h - 0.04, -d / 2), (w / 2, h, d / 2), lid, "lid"),
             box_span((-w / 2, h * 0.6, -0.08), (-w / 2 + 0.02, h * 0.68, 0.08), DARK, "grip"),
             box_span((w / 2 - 0.02, h * 0.6, -0.08), (w / 2, h * 0.68, 0.08), DARK, "grip")]
    return parts, [top(h, centered_rect(w, d))]


@generator("wall_shelf", keys=("levels",))
def wall_shelf(w, h, d, s: Style):
    """Wall shelf: one floating board on a rail with brackets, or ``levels`` boards between end panels."""
    wood = s.color("wood")
    levels = s.int("levels", 1 if h < 0.35 else max(1, round(h / 0.3)), 1, 6)
    if levels > 1:
        parts, cells, _ = _shelf_frame(w, h, d, s, levels, True, 0.0, wood)
        regions = [AnalyticRegion(y, rect(x0, x1, z0, z1), c, False) for y, x0, x1, z0, z1, c in cells]
        return parts, regions + [top(h, centered_rect(w, d))]
    t = min(0.025, h * 0.3)
    rail = 0.015
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, h - t, -d / 2 + rail), wood, "rail"),
             box_span((-w / 2, h - t, -d / 2), (w / 2, h, d / 2), wood, "shelf")]
    for sx in (-1, 1):
        parts.append(box_span((sx * w * 0.35 - 0.01, 0, -d / 2 + rail), (sx * w * 0.35 + 0.01, h - t, -d / 2 + rail + d * 0.6),
                              METAL, "bracket"))
    return parts, [top(h, centered_rect(w, d))]


@generator("wall_cabinet", keys=())
def wall_cabinet(w, h, d, s: Style):
    """Upper kitchen / medicine cabinet with a pair of doors."""
    body = s.color("light")
    fronts = _door_pair(-w / 2, w / 2, 0.0, h - 0.02) if w > 0.45 else [(-w / 2, w / 2, 0.0, h - 0.02, "door_r")]
    return _closed_body(w, h, d, s, body, body, fronts, 0.0, 0.02), [top(h, centered_rect(w, d))]

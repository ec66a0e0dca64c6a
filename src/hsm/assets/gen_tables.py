"""Tables and desks: rectangular, square, round and oval tops; pedestals; L-shaped desks."""

from __future__ import annotations

import numpy as np
import trimesh

from .base import DARK, METAL, AnalyticRegion, Style, centered_rect, circle, generator, rect, top
from .parts import aprons, box, box_span, cylinder, frustum, legs, slab

ROUND_N = 48


def _shape(w: float, d: float, s: Style, default: str = "rect") -> str:
    shape = str(s.get("shape", default)).lower()
    if shape in ("circle", "circular"):
        shape = "round"
    if shape in ("oval", "elliptic", "ellipse"):
        shape = "oval"
    if shape == "round" and abs(w - d) > 1e-6:
        shape = "oval"
    return shape if shape in ("rect", "square", "round", "oval") else "rect"


def _table_body(w, h, d, s: Style, wood, shape: str, top_t: float, shelf: bool):
    """Top + legs/pedestal (+ an optional lower shelf board between the legs). Returns parts, regions."""
    regions: list[AnalyticRegion] = []
    if shape in ("round", "oval"):
        poly = circle(0.5, ROUND_N, sx=w, sz=d)
        parts = [slab(poly, h - top_t, h, wood, "top")]
        col_r = max(0.03, min(w, d) * 0.06)
        base_r = min(w, d) * 0.28
        parts += [cylinder(col_r, h - top_t - 0.03, (0, 0.03, 0), wood, "pedestal", 16),
                  frustum(base_r, base_r * 0.6, 0.03, (0, 0, 0), wood, "base", 32)]
        if min(w, d) > 1.0:  # big round tables stand on a cross foot
            parts += [box((base_r * 2.6, 0.03, 0.08), (0, 0.015, 0), wood, "foot"),
                      box((0.08, 0.03, base_r * 2.6), (0, 0.015, 0), wood, "foot")]
        regions.append(top(h, poly))
        return parts, regions
    leg_t = max(0.035, min(w, d) * 0.06)
    inset = min(0.04, min(w, d) * 0.05)
    parts = [box_span((-w / 2, h - top_t, -d / 2), (w / 2, h, d / 2), wood, "top")]
    parts += legs(w, d, h - top_t, leg_t, inset, wood, round_legs=s.flag("round_legs", False), taper=0.7)
    if shelf:
        ix, iz = w / 2 - inset - leg_t, d / 2 - inset - leg_t
        sy, st = min(0.15, h * 0.25), 0.018
        parts.append(box_span((-ix, sy, -iz), (ix, sy + st, iz), wood, "shelf"))
        regions.append(AnalyticRegion(sy + st, rect(-ix, ix, -iz, iz), (h - top_t) - (sy + st), False))
    else:
        parts += aprons(w, d, h - top_t, min(0.08, h * 0.12), 0.02, inset + leg_t * 0.3, leg_t * 0.4, wood)
    regions.append(top(h, centered_rect(w, d)))
    return parts, regions


@generator("table", "dining_table", "console_table", keys=("shape", "shelf", "round_legs"))
def table(w, h, d, s: Style):
    """Table with a rectangular, square, round or oval (``shape``) top; four legs or a pedestal."""
    wood = s.color("wood")
    return _table_body(w, h, d, s, wood, _shape(w, d, s), min(0.04, h * 0.08), s.flag("shelf", False))


@generator("coffee_table", "side_table", keys=("shape", "shelf"))
def low_table(w, h, d, s: Style):
    """Coffee / side table, by default with a lower shelf board (an exact region)."""
    wood = s.color("wood")
    shape = _shape(w, d, s)
    return _table_body(w, h, d, s, wood, shape, min(0.035, h * 0.08), s.flag("shelf", shape in ("rect", "square")))


@generator("pool_table", "ping_pong_table", keys=())
def game_table(w, h, d, s: Style):
    """Pool / ping-pong table: a coloured playing surface in a frame on thick legs."""
    wood = s.accent("wood")
    felt = s.color("fabric") if s.category == "pool_table" else (30, 90, 60, 255)
    rim = 0.06 if s.category == "pool_table" else 0.0
    body_t, surf_t = 0.12, 0.012
    ys = h - rim - surf_t  # the body's top / the playing surface's underside
    parts = [box_span((-w / 2, h - body_t, -d / 2), (w / 2, ys, d / 2), wood, "body")]
    if rim:
        parts += [box_span((-w / 2 + 0.08, ys, -d / 2 + 0.08), (w / 2 - 0.08, h - rim, d / 2 - 0.08), felt, "surface"),
                  box_span((-w / 2, ys, -d / 2), (w / 2, h, -d / 2 + 0.08), wood, "cushion"),
                  box_span((-w / 2, ys, d / 2 - 0.08), (w / 2, h, d / 2), wood, "cushion"),
                  box_span((-w / 2, ys, -d / 2 + 0.08), (-w / 2 + 0.08, h, d / 2 - 0.08), wood, "cushion"),
                  box_span((w / 2 - 0.08, ys, -d / 2 + 0.08), (w / 2, h, d / 2 - 0.08), wood, "cushion")]
    else:  # two halves with the white centre line inlaid between them
        parts += [box_span((-w / 2, ys, -d / 2), (-0.005, h, d / 2), felt, "surface"),
                  box_span((0.005, ys, -d / 2), (w / 2, h, d / 2), felt, "surface"),
                  box_span((-0.005, ys, -d / 2), (0.005, h, d / 2), WHITE_LINE, "line")]
    parts += legs(w, d, h - body_t, 0.1, 0.1, wood)
    surf = rect(-w / 2 + 0.08, w / 2 - 0.08, -d / 2 + 0.08, d / 2 - 0.08)
    return parts, [top(h - rim, surf) if rim else top(h, centered_rect(w, d))]


WHITE_LINE = (245, 245, 245, 255)


@generator("desk", keys=("drawers",))
def desk(w, h, d, s: Style):
    """Desk: top, a drawer pedestal on the right, a side panel on the left, a modesty panel."""
    wood = s.color("wood")
    top_t, t = 0.03, 0.025
    ped_w = min(0.42, w * 0.33)
    parts = [box_span((-w / 2, h - top_t, -d / 2), (w / 2, h, d / 2), wood, "top"),
             box_span((-w / 2 + 0.02, 0, -d / 2 + 0.02), (-w / 2 + 0.02 + t, h - top_t, d / 2 - 0.03), wood, "side"),
             box_span((-w / 2 + 0.02 + t, h * 0.35, -d / 2 + 0.03), (w / 2 - ped_w, h - top_t, -d / 2 + 0.03 + 0.018),
                      wood, "modesty_panel")]
    x0 = w / 2 - ped_w
    zf = d / 2 - 0.045
    parts.append(box_span((x0, 0, -d / 2 + 0.02), (w / 2 - 0.02, h - top_t, zf - 0.018), wood, "pedestal"))
    n = s.int("drawers", 3, 1, 5)
    dh = (h - top_t - 0.04) / n
    for k in range(n):
        y0 = 0.04 + k * dh
        parts.append(box_span((x0 + 0.004, y0 + 0.004, zf - 0.018), (w / 2 - 0.024, y0 + dh - 0.004, zf), wood,
                              "drawer"))
        cx = (x0 + w / 2 - 0.02) / 2
        parts.append(box_span((cx - 0.06, y0 + dh * 0.5 - 0.007, zf), (cx + 0.06, y0 + dh * 0.5 + 0.007, d / 2 - 0.02),
                              METAL, "handle"))
    return parts, [top(h, centered_rect(w, d))]


@generator("l_shaped_desk", keys=())
def l_shaped_desk(w, h, d, s: Style):
    """Corner desk: a main top along the back and a return on the right, on panel legs."""
    wood = s.color("wood")
    top_t, t = 0.03, 0.025
    dm = min(0.7, d * 0.5)      # depth of the main run (along the back, -Z)
    rw = min(0.6, w * 0.4)      # width of the return (on the right, +X)
    poly = [(-w / 2, -d / 2), (w / 2, -d / 2), (w / 2, d / 2), (w / 2 - rw, d / 2), (w / 2 - rw, -d / 2 + dm),
            (-w / 2, -d / 2 + dm)]
    parts = [slab(poly, h - top_t, h, wood, "top"),
             box_span((-w / 2 + 0.02, 0, -d / 2 + 0.02), (-w / 2 + 0.02 + t, h - top_t, -d / 2 + dm - 0.02), wood,
                      "side"),
             box_span((w / 2 - rw + 0.02, 0, d / 2 - 0.02 - t), (w / 2 - 0.02, h - top_t, d / 2 - 0.02), wood, "side"),
             box_span((w / 2 - 0.02 - t, 0, -d / 2 + 0.02), (w / 2 - 0.02, h - top_t, d / 2 - 0.02 - t), wood, "side"),
             box_span((-w / 2 + 0.02 + t, h * 0.35, -d / 2 + 0.02), (w / 2 - 0.02 - t, h - top_t, -d / 2 + 0.038), wood,
                      "modesty_panel")]
    return parts, [top(h, poly)]


@generator("bench", keys=("shelf",))
def bench(w, h, d, s: Style):
    """Bench: a slab seat on four legs, with an optional lower shelf (a region)."""
    wood = s.color("wood")
    seat_t = min(0.05, h * 0.12)
    parts, regions = _table_body(w, h, d, s, wood, "rect", seat_t, s.flag("shelf", False))
    if s.get("cushion", False):
        parts.append(box_span((-w / 2 + 0.02, h - 0.001, -d / 2 + 0.02), (w / 2 - 0.02, h, d / 2 - 0.02),
                              s.accent("fabric"), "cushion"))
    return parts, regions


@generator("piano", keys=())
def piano(w, h, d, s: Style):
    """Upright piano: cabinet, keybed with white and black keys, music desk."""
    body = s.color("black") if s.get("color") else (25, 20, 20, 255)
    kb_y = min(0.72, h * 0.6)
    kd = min(0.3, d * 0.5)
    parts = [box_span((-w / 2, 0.08, -d / 2), (w / 2, h, -d / 2 + d - kd), body, "cabinet"),
             box_span((-w / 2, 0, -d / 2), (w / 2, 0.08, -d / 2 + d - kd), DARK, "plinth"),
             box_span((-w / 2, kb_y - 0.06, -d / 2 + d - kd), (w / 2, kb_y, d / 2), body, "keybed"),
             box_span((-w / 2 + 0.05, kb_y, d / 2 - kd + 0.02), (w / 2 - 0.05, kb_y + 0.02, d / 2 - 0.02),
                      (245, 245, 240, 255), "keys")]
    n = int((w - 0.1) / 0.025)
    for k in range(0, n, 2):
        x = -w / 2 + 0.05 + (k + 1) * 0.025
        if k % 7 in (2, 6):
            continue
        parts.append(box_span((x - 0.006, kb_y + 0.02, d / 2 - kd + 0.02), (x + 0.006, kb_y + 0.035, d / 2 - 0.12),
                              DARK, "black_key"))
    for sx in (-1, 1):
        parts.append(box_span((sx * (w / 2 - 0.03) - 0.03, 0, -d / 2 + d - kd), (sx * (w / 2 - 0.03) + 0.03,
                                                                               kb_y - 0.06, d / 2 - 0.02), body, "leg"))
    return parts, [top(h, rect(-w / 2, w / 2, -d / 2, -d / 2 + d - kd))]


@generator("treadmill", "exercise_bike", keys=())
def gym(w, h, d, s: Style):
    """Treadmill / exercise bike: a deck or frame, uprights and a console."""
    frame = s.color("metal")
    parts = []
    if s.category == "treadmill":
        parts += [box_span((-w / 2, 0, -d / 2), (w / 2, 0.18, d / 2), DARK, "deck"),
                  box_span((-w / 2 + 0.08, 0.18, -d / 2 + 0.05), (w / 2 - 0.08, 0.19, d / 2 - 0.3),
                           (60, 60, 60, 255), "belt")]
        for sx in (-1, 1):
            parts.append(box_span((sx * (w / 2 - 0.04) - 0.03, 0.18, d / 2 - 0.25), (sx * (w / 2 - 0.04) + 0.03, h - 0.1,
                                                                                   d / 2 - 0.19), frame, "upright"))
        parts.append(box_span((-w / 2, h - 0.12, d / 2 - 0.3), (w / 2, h, d / 2), DARK, "console"))
    else:
        parts += [box_span((-w / 2, 0, -d / 2), (w / 2, 0.05, -d / 2 + 0.08), frame, "foot"),
                  box_span((-w / 2, 0, d / 2 - 0.08), (w / 2, 0.05, d / 2), frame, "foot"),
                  box_span((-0.04, 0.05, -d / 2 + 0.02), (0.04, 0.12, d / 2 - 0.02), frame, "beam"),
                  box_span((-0.04, 0.1, -d / 2 + 0.15), (0.04, h * 0.75, -d / 2 + 0.23), frame, "seat_post"),
                  box_span((-0.13, h * 0.75, -d / 2 + 0.05), (0.13, h * 0.8, -d / 2 + 0.35), DARK, "seat"),
                  box_span((-0.04, 0.1, d / 2 - 0.3), (0.04, h - 0.05, d / 2 - 0.22), frame, "column"),
                  box_span((-w / 2 + 0.05, h - 0.06, d / 2 - 0.32), (w / 2 - 0.05, h, d / 2 - 0.05), DARK,
                           "handlebar"),
                  cylinder(0.22, 0.06, (0, 0.25, d / 2 - 0.25), DARK, "flywheel", 24)]
        parts[-1].apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0, 0, 1], (0, 0.28, 0)))
        parts[-1].apply_translation([0.0, 0.05, -0.1])
    return parts, []

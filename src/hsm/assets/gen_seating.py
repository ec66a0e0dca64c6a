"""Seating and beds: chairs, stools, sofas (2/3-seat, L-shaped), armchairs, recliners, beds, bunk beds, cribs."""

from __future__ import annotations

import numpy as np

from .base import DARK, METAL, AnalyticRegion, Style, generator, rect, top
from .parts import box, box_span, cylinder, ellipsoid, frustum, lathe, legs, rod


@generator("chair", "dining_chair", keys=("arms",))
def chair(w, h, d, s: Style):
    """Dining chair: four legs, seat, two back posts with a top rail and slats."""
    wood = s.color("wood")
    seat_h = min(0.46, h * 0.5)
    seat_t, leg_t = 0.035, 0.035
    parts = [box_span((-w / 2, seat_h - seat_t, -d / 2), (w / 2, seat_h, d / 2), wood, "seat")]
    parts += legs(w, d, seat_h - seat_t, leg_t, 0.005, wood)
    if s.get("cushion", True):
        parts.append(box_span((-w / 2 + 0.03, seat_h, -d / 2 + 0.05), (w / 2 - 0.03, seat_h + 0.001, d / 2 - 0.03),
                              s.accent("fabric"), "cushion"))
    zb0, zb1 = -d / 2, -d / 2 + leg_t
    for sx in (-1, 1):
        parts.append(box_span((sx * (w / 2 - 0.005) - leg_t / 2 - sx * leg_t / 2, seat_h, zb0),
                              (sx * (w / 2 - 0.005) + leg_t / 2 - sx * leg_t / 2, h, zb1), wood, "back_post"))
    parts.append(box_span((-w / 2 + leg_t, h - 0.09, zb0 + 0.005), (w / 2 - leg_t, h - 0.01, zb1 - 0.005), wood,
                          "back_rail"))
    n = 3
    for k in range(n):
        x = -w / 2 + leg_t + (w - 2 * leg_t) * (k + 1) / (n + 1)
        parts.append(box_span((x - 0.015, seat_h + 0.02, zb0 + 0.008), (x + 0.015, h - 0.09, zb1 - 0.008), wood,
                              "slat"))
    return parts, []


@generator("office_chair", keys=("arms",))
def office_chair(w, h, d, s: Style):
    """Swivel chair: five-star base with casters, gas column, seat, back and armrests."""
    fabric = s.color("fabric")
    seat_h = min(0.5, h * 0.48)
    r = min(w, d) / 2
    parts = []
    for k in range(5):
        a = 2 * np.pi * k / 5 + np.pi / 2
        tip = (0.92 * r * np.cos(a), 0.06, 0.92 * r * np.sin(a))
        parts.append(rod((0, 0.07, 0), tip, 0.018, DARK, "star_arm", 8))
        parts.append(cylinder(0.025, 0.05, (tip[0], 0, tip[2]), DARK, "caster", 10))
    parts += [cylinder(0.03, seat_h - 0.14, (0, 0.06, 0), METAL, "column", 12),
              cylinder(0.05, 0.04, (0, 0.05, 0), DARK, "hub", 16),
              box_span((-w * 0.4, seat_h - 0.08, -d * 0.36), (w * 0.4, seat_h, d * 0.42), fabric, "seat"),
              box_span((-0.03, seat_h - 0.1, -d / 2 + 0.04), (0.03, seat_h + 0.12, -d / 2 + 0.07), DARK, "back_bar"),
              box_span((-w * 0.38, seat_h + 0.08, -d / 2), (w * 0.38, h, -d / 2 + 0.07), fabric, "back")]
    if s.flag("arms", True):
        for sx in (-1, 1):
            x = sx * w * 0.43
            parts += [box_span((x - 0.015, seat_h - 0.05, -0.02), (x + 0.015, seat_h + 0.2, 0.02), DARK, "arm_post"),
                      box_span((x - 0.03, seat_h + 0.2, -d * 0.25), (x + 0.03, seat_h + 0.23, d * 0.2), DARK, "armrest")]
    return parts, []


@generator("stool", keys=("shape",))
def stool(w, h, d, s: Style):
    """Stool: a round seat on three or four splayed legs with a rung ring."""
    wood = s.color("wood")
    r = min(w, d) / 2
    seat_t = min(0.04, h * 0.1)
    parts = [lathe([(0, h - seat_t), (r, h - seat_t), (r, h - seat_t * 0.3), (r * 0.92, h), (0, h)], (0, 0, 0),
                   wood, "seat", 32, (w / (2 * r), d / (2 * r)))]
    n = 4 if s.get("shape", "round") != "tripod" else 3
    for k in range(n):
        a = 2 * np.pi * k / n + np.pi / 4
        foot = (0.9 * r * np.cos(a) * w / (2 * r), 0.0, 0.9 * r * np.sin(a) * d / (2 * r))
        head = (0.55 * r * np.cos(a), h - seat_t, 0.55 * r * np.sin(a))
        parts.append(rod(foot, head, 0.016, wood, "leg", 8))
    return parts, []


@generator("bar_stool", keys=())
def bar_stool(w, h, d, s: Style):
    """Bar stool: disc base, chrome column, footrest ring, cushioned round seat with a low back."""
    fabric = s.color("fabric")
    r = min(w, d) / 2
    parts = [frustum(r * 0.85, r * 0.75, 0.025, (0, 0, 0), METAL, "base", 32),
             cylinder(0.025, h - 0.1, (0, 0.025, 0), METAL, "column", 12),
             lathe([(0, h * 0.35), (r * 0.75, h * 0.35), (r * 0.75, h * 0.35 + 0.02), (r * 0.68, h * 0.35 + 0.02),
                    (r * 0.68, h * 0.35 + 0.004), (0, h * 0.35 + 0.004)], (0, 0, 0), METAL, "footrest", 32),
             cylinder(r * 0.95, 0.07, (0, min(h - 0.07, h * 0.72), 0), fabric, "seat", 32)]
    if h > 0.85:
        parts.append(box_span((-r * 0.7, h * 0.72 + 0.07, -d / 2), (r * 0.7, h, -d / 2 + 0.05), fabric, "back"))
    return parts, []


def _sofa_run(x0, x1, z0, z1, h, base_h, back_d, arm_l, arm_r, arm_w, fabric, cushion, legs_on=True,
              seats=None):
    """One straight sofa run from ``x0`` to ``x1`` with its back on the ``z0`` side."""
    parts = []
    leg_h = 0.08
    parts.append(box_span((x0, leg_h, z0), (x1, base_h - 0.12, z1), fabric, "base"))
    parts.append(box_span((x0, leg_h, z0), (x1, h, z0 + back_d), fabric, "back"))
    sx0 = x0 + (arm_w if arm_l else 0.0)
    sx1 = x1 - (arm_w if arm_r else 0.0)
    n = seats or max(1, round((sx1 - sx0) / 0.65))
    cw = (sx1 - sx0) / n
    for k in range(n):
        a, b = sx0 + k * cw, sx0 + (k + 1) * cw
        parts.append(box_span((a + 0.005, base_h - 0.12, z0 + back_d), (b - 0.005, base_h, z1 - 0.01), cushion,
                              "seat_cushion"))
        parts.append(box_span((a + 0.01, base_h, z0 + back_d), (b - 0.01, h - 0.06, z0 + back_d + 0.14), cushion,
                              "back_cushion"))
    if arm_l:
        parts.append(box_span((x0, leg_h, z0 + back_d), (x0 + arm_w, base_h + 0.2, z1), fabric, "arm"))
    if arm_r:
        parts.append(box_span((x1 - arm_w, leg_h, z0 + back_d), (x1, base_h + 0.2, z1), fabric, "arm"))
    if legs_on:
        for x in (x0 + 0.05, x1 - 0.05):
            for z in (z0 + 0.05, z1 - 0.05):
                parts.append(frustum(0.02, 0.025, leg_h, (x, 0, z), DARK, "leg", 10))
    return parts


@generator("sofa", "loveseat", "couch", keys=("seats",))
def sofa(w, h, d, s: Style):
    """Sofa with ``seats`` seat cushions (2 for a loveseat, 3 by default), back cushions and arms."""
    fabric = s.color("fabric")
    cushion = fabric
    base_h = min(0.45, h * 0.52)
    arm_w = min(0.2, w * 0.1)
    back_d = min(0.22, d * 0.25)
    seats = s.int("seats", 2 if s.category == "loveseat" or w < 1.7 else 3, 1, 6)
    return _sofa_run(-w / 2, w / 2, -d / 2, d / 2, h, base_h, back_d, True, True, arm_w, fabric, cushion,
                     seats=seats), []


@generator("sectional_sofa", keys=("side",))
def sectional(w, h, d, s: Style):
    """L-shaped sectional: a main run along the back and a chaise on the right (``side=left`` mirrors it)."""
    fabric = s.color("fabric")
    base_h = min(0.45, h * 0.52)
    arm_w, back_d = min(0.2, w * 0.08), min(0.22, d * 0.15)
    run_d = min(0.95, d * 0.55)
    chaise_w = min(0.95, w * 0.4)
    parts = _sofa_run(-w / 2, w / 2 - chaise_w, -d / 2, -d / 2 + run_d, h, base_h, back_d, True, False, arm_w,
                      fabric, fabric)
    # the corner + chaise: back along -Z at the corner, an arm on the right, seat towards +Z
    x0, x1 = w / 2 - chaise_w, w / 2
    parts += [box_span((x0, 0.08, -d / 2), (x1, h, -d / 2 + back_d), fabric, "back"),
              box_span((x1 - arm_w, 0.08, -d / 2 + back_d), (x1, base_h + 0.2, d / 2), fabric, "arm"),
              box_span((x0, 0.08, -d / 2 + back_d), (x1 - arm_w, base_h - 0.12, d / 2), fabric, "base"),
              box_span((x0 + 0.005, base_h - 0.12, -d / 2 + back_d), (x1 - arm_w - 0.005, base_h, d / 2 - 0.01),
                       fabric, "seat_cushion"),
              box_span((x0 + 0.01, base_h, -d / 2 + back_d), (x1 - arm_w - 0.01, h - 0.06, -d / 2 + back_d + 0.14),
                       fabric, "back_cushion")]
    for x in (x0 + 0.05, x1 - 0.05):
        parts.append(frustum(0.02, 0.025, 0.08, (x, 0, d / 2 - 0.05), DARK, "leg", 10))
    if str(s.get("side", "right")).lower() == "left":
        for p in parts:
            p.apply_transform(np.diag([-1.0, 1.0, 1.0, 1.0]))
            p.invert()
    return parts, []


@generator("armchair", keys=())
def armchair(w, h, d, s: Style):
    """Armchair: a one-seat sofa with thick arms."""
    fabric = s.color("fabric")
    return _sofa_run(-w / 2, w / 2, -d / 2, d / 2, h, min(0.45, h * 0.5), min(0.2, d * 0.24), True, True,
                     min(0.16, w * 0.18), fabric, fabric, seats=1), []


@generator("recliner", keys=())
def recliner(w, h, d, s: Style):
    """Recliner: a padded armchair with a tilted back and a footrest panel."""
    fabric = s.color("fabric")
    parts = _sofa_run(-w / 2, w / 2, -d / 2, d / 2 - 0.12, h, min(0.46, h * 0.48), min(0.25, d * 0.26), True, True,
                      min(0.17, w * 0.19), fabric, fabric, seats=1, legs_on=False)
    parts.append(box_span((-w / 2 + 0.2, 0.12, d / 2 - 0.12), (w / 2 - 0.2, 0.4, d / 2), fabric, "footrest"))
    parts.append(box_span((-w / 2 + 0.02, 0, -d / 2 + 0.02), (w / 2 - 0.02, 0.08, d / 2 - 0.14), DARK, "plinth"))
    return parts, []


@generator("bean_bag", keys=())
def bean_bag(w, h, d, s: Style):
    return [ellipsoid((w / 2, h / 2, d / 2), (0, h / 2, 0), s.color("fabric"), "bag", 3)], []


@generator("bed", keys=("headboard", "footboard"))
def bed(w, h, d, s: Style):
    """Bed: frame on legs, mattress, duvet, pillows and a headboard (``h`` is the headboard top)."""
    wood = s.color("wood")
    sheet = s.accent("light")
    duvet = s.accent("fabric")
    frame_h = min(0.3, h * 0.32)
    mat_h = min(0.22, h * 0.22)
    head_t = 0.06
    leg_h = 0.1
    parts = [box_span((-w / 2, leg_h, -d / 2 + head_t), (w / 2, frame_h, d / 2), wood, "frame"),
             box_span((-w / 2 + 0.03, frame_h, -d / 2 + head_t + 0.02), (w / 2 - 0.03, frame_h + mat_h, d / 2 - 0.03),
                      sheet, "mattress"),
             box_span((-w / 2 + 0.02, frame_h + mat_h - 0.12, -d / 2 + head_t + 0.5),
                      (w / 2 - 0.02, frame_h + mat_h + 0.02, d / 2 - 0.01), duvet, "duvet"),
             box_span((-w / 2, 0, -d / 2), (w / 2, h, -d / 2 + head_t), wood, "headboard")]
    n_p = 2 if w > 1.1 else 1
    pw = (w - 0.2) / n_p - 0.05
    for k in range(n_p):
        cx = -w / 2 + 0.1 + (k + 0.5) * (w - 0.2) / n_p
        parts.append(ellipsoid((pw / 2, 0.07, 0.17), (cx, frame_h + mat_h + 0.07, -d / 2 + head_t + 0.25),
                               (245, 245, 245, 255), "pillow"))
    for x in (-w / 2 + 0.04, w / 2 - 0.04):
        parts.append(box_span((x - 0.035, 0, d / 2 - 0.07), (x + 0.035, leg_h, d / 2), wood, "leg"))
    if s.flag("footboard", False):
        parts.append(box_span((-w / 2, 0, d / 2 - 0.04), (w / 2, frame_h + mat_h + 0.12, d / 2), wood, "footboard"))
    # the duvet's top; the strip of mattress between headboard and duvet, minus the pillows' footprints
    # (a pillow is not flat), is found by the derivation from the parts (base.surface_regions)
    y = frame_h + mat_h + 0.02
    return parts, [top(y, rect(-w / 2 + 0.02, w / 2 - 0.02, -d / 2 + head_t + 0.5, d / 2 - 0.01))]


@generator("bunk_bed", keys=())
def bunk_bed(w, h, d, s: Style):
    """Bunk bed: four posts, two mattress decks, guard rails and a ladder on the front."""
    wood = s.color("wood")
    sheet = s.accent("fabric")
    post = 0.06
    deck_t, mat_h = 0.05, 0.15
    y_low = 0.2
    y_up = max(h * 0.6, y_low + deck_t + mat_h + 0.6)
    ix0, ix1 = -w / 2 + post, w / 2 - post
    iz0, iz1 = -d / 2 + post, d / 2 - post
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            x, z = sx * (w / 2 - post / 2), sz * (d / 2 - post / 2)
            parts.append(box((post, h, post), (x, h / 2, z), wood, "post"))
    for y in (y_low, y_up):
        parts += [box_span((ix0, y, iz0), (ix1, y + deck_t, iz1), wood, "deck"),
                  box_span((ix0 + 0.01, y + deck_t, iz0 + 0.01), (ix1 - 0.01, y + deck_t + mat_h, iz1 - 0.01), sheet,
                           "mattress")]
    rail_y = y_up + deck_t + mat_h + 0.15
    parts += [box_span((ix0, rail_y, -d / 2 + 0.01), (ix1, rail_y + 0.06, -d / 2 + post - 0.01), wood, "rail"),
              box_span((ix0, rail_y, d / 2 - post + 0.01), (ix1 - 0.45, rail_y + 0.06, d / 2 - 0.01), wood, "rail"),
              box_span((-w / 2 + 0.01, rail_y, iz0), (-w / 2 + post - 0.01, rail_y + 0.06, iz1), wood, "rail"),
              box_span((w / 2 - post + 0.01, rail_y, iz0), (w / 2 - 0.01, rail_y + 0.06, iz1), wood, "rail")]
    # ladder on the front (+X end), inside the post line
    lx0, lx1 = ix1 - 0.42, ix1 - 0.02
    for x in (lx0, lx1):
        parts.append(box_span((x - 0.02, 0, d / 2 - post), (x + 0.02, y_up + deck_t, d / 2 - 0.01), wood, "ladder_side"))
    for k in range(1, 5):
        y = (y_up + deck_t) * k / 5
        parts.append(box_span((lx0 + 0.02, y - 0.015, d / 2 - post + 0.005), (lx1 - 0.02, y + 0.015, d / 2 - 0.015),
                              wood, "rung"))
    low_top = y_low + deck_t + mat_h
    up_top = y_up + deck_t + mat_h
    poly_in = rect(ix0 + 0.01, ix1 - 0.01, iz0 + 0.01, iz1 - 0.01)
    return parts, [AnalyticRegion(low_top, poly_in, y_up - low_top, False), top(up_top, poly_in)]


@generator("crib", keys=())
def crib(w, h, d, s: Style):
    """Crib: slatted sides around a raised mattress."""
    wood = s.color("light")
    post, rail = 0.05, 0.04
    y_m, mat_h = 0.3, 0.1
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            parts.append(box((post, h, post), (sx * (w / 2 - post / 2), h / 2, sz * (d / 2 - post / 2)), wood, "post"))
    ix0, ix1, iz0, iz1 = -w / 2 + post, w / 2 - post, -d / 2 + post, d / 2 - post
    parts += [box_span((ix0, y_m - 0.03, iz0), (ix1, y_m, iz1), wood, "base"),
              box_span((ix0, y_m, iz0), (ix1, y_m + mat_h, iz1), (245, 245, 245, 255), "mattress")]
    for y in (y_m - 0.06, h - rail):
        parts += [box_span((ix0, y, -d / 2 + 0.01), (ix1, y + rail, -d / 2 + 0.04), wood, "rail"),
                  box_span((ix0, y, d / 2 - 0.04), (ix1, y + rail, d / 2 - 0.01), wood, "rail"),
                  box_span((-w / 2 + 0.01, y, iz0), (-w / 2 + 0.04, y + rail, iz1), wood, "rail"),
                  box_span((w / 2 - 0.04, y, iz0), (w / 2 - 0.01, y + rail, iz1), wood, "rail")]
    n = max(3, int((w - 2 * post) / 0.08))
    for k in range(1, n):
        x = ix0 + (ix1 - ix0) * k / n
        for z0, z1 in ((-d / 2 + 0.015, -d / 2 + 0.035), (d / 2 - 0.035, d / 2 - 0.015)):
            parts.append(box_span((x - 0.012, y_m + mat_h, z0), (x + 0.012, h - rail, z1), wood, "slat"))
    nz = max(2, int((d - 2 * post) / 0.08))
    for k in range(1, nz):
        z = iz0 + (iz1 - iz0) * k / nz
        for x0, x1 in ((-w / 2 + 0.015, -w / 2 + 0.035), (w / 2 - 0.035, w / 2 - 0.015)):
            parts.append(box_span((x0, y_m + mat_h, z - 0.012), (x1, h - rail, z + 0.012), wood, "slat"))
    return parts, [top(y_m + mat_h, rect(ix0, ix1, iz0, iz1))]



"""Small objects: tableware, books, lamps, electronics, decor.

Hollow things (cups, bowls, vases) are closed solids of revolution with an
inner wall, so they stay watertight.
"""

from __future__ import annotations

import numpy as np

from .base import BULB, DARK, METAL, WHITE, Style, centered_rect, generator, rect, top
from .parts import box, box_span, cylinder, cylinder_z, ellipsoid, frame_bars, frustum, lathe, rod, rotated


def _sx(w, d, r):
    return (w / (2 * r), d / (2 * r))


@generator("book", "books", keys=())
def book(w, h, d, s: Style):
    """Standing book: two covers, a spine and a page block (``w`` thin? no: w × h × d as given)."""
    cover = s.color("paper")
    t = min(0.003, min(w, d) * 0.1)
    pages = (240, 235, 220, 255)
    # the thin axis is whichever of w, d is smaller; the spine faces +Z or +X
    if d <= w:
        parts = [box_span((-w / 2, 0, -d / 2), (w / 2, h, -d / 2 + t), cover, "cover"),
                 box_span((-w / 2, 0, d / 2 - t), (w / 2, h, d / 2), cover, "cover"),
                 box_span((-w / 2, 0, -d / 2 + t), (-w / 2 + t, h, d / 2 - t), cover, "spine"),
                 box_span((-w / 2 + t, 0.002, -d / 2 + t), (w / 2 - 0.002, h - 0.002, d / 2 - t), pages, "pages")]
    else:
        parts = [box_span((-w / 2, 0, -d / 2), (-w / 2 + t, h, d / 2), cover, "cover"),
                 box_span((w / 2 - t, 0, -d / 2), (w / 2, h, d / 2), cover, "cover"),
                 box_span((-w / 2 + t, 0, d / 2 - t), (w / 2 - t, h, d / 2), cover, "spine"),
                 box_span((-w / 2 + t, 0.002, -d / 2 + 0.002), (w / 2 - t, h - 0.002, d / 2 - t), pages, "pages")]
    return parts, []


@generator("plate", keys=())
def plate(w, h, d, s: Style):
    """Plate: a shallow dish with a foot ring and a raised rim."""
    c = s.color("ceramic")
    r = min(w, d) / 2
    prof = [(0, 0), (r * 0.55, 0), (r * 0.6, h * 0.25), (r, h), (r * 0.96, h), (r * 0.6, h * 0.45), (0, h * 0.45)]
    return [lathe(prof, (0, 0, 0), c, "plate", 40, _sx(w, d, r))], []


def _vessel(w, h, d, color, r_foot=0.6, r_mid=1.0, r_top=1.0, wall=0.006, name="vessel", bottom=0.008):
    r = min(w, d) / 2
    prof = [(0, 0), (r * r_foot, 0), (r * r_mid, h * 0.6), (r * r_top, h), (r * r_top - wall, h),
            (r * r_mid - wall, h * 0.6), (max(r * r_foot - wall, 0.002), bottom), (0, bottom)]
    return lathe(prof, (0, 0, 0), color, name, 32, _sx(w, d, r))


@generator("bowl", keys=())
def bowl(w, h, d, s: Style):
    """Bowl: a hollow hemispherical vessel on a foot."""
    return [_vessel(w, h, d, s.color("ceramic"), 0.45, 0.9, 1.0, 0.005, "bowl")], []


@generator("fruit_bowl", keys=())
def fruit_bowl(w, h, d, s: Style):
    """Fruit bowl: a low bowl holding a few pieces of fruit."""
    r = min(w, d) / 2
    bh = h * 0.55
    parts = [_vessel(w, bh, d, s.color("ceramic"), 0.45, 0.9, 1.0, 0.005, "bowl")]
    fruit = ((200, 40, 40, 255), (240, 180, 40, 255), (120, 170, 50, 255), (230, 120, 30, 255))
    fr = min(r * 0.35, (h - bh * 0.3) / 2)
    for k in range(4):
        a = 2 * np.pi * k / 4 + 0.3
        parts.append(ellipsoid((fr, fr, fr), (r * 0.4 * np.cos(a), h - fr, r * 0.4 * np.sin(a)), fruit[k], "fruit", 1))
    return parts, []


@generator("cup", "teacup", keys=())
def cup(w, h, d, s: Style):
    """Cup: a tapered hollow body with a handle on the right (+X)."""
    c = s.color("ceramic")
    r = min(d, w * 0.78) / 2
    body = _vessel(2 * r, h, 2 * r, c, 0.7, 0.92, 1.0, 0.004, "body")
    body.apply_translation([-(w / 2 - r), 0, 0])
    hx0 = -(w / 2 - r) + r * 0.95
    parts = [body, box_span((hx0, h * 0.3, -0.006), (w / 2, h * 0.75, 0.006), c, "handle")]
    return parts, []


@generator("mug", keys=())
def mug(w, h, d, s: Style):
    """Mug: a straight-walled hollow cylinder with a loop handle."""
    c = s.color("ceramic")
    r = min(d, w * 0.78) / 2
    body = _vessel(2 * r, h, 2 * r, c, 1.0, 1.0, 1.0, 0.005, "body")
    body.apply_translation([-(w / 2 - r), 0, 0])
    x0 = -(w / 2 - r) + r * 0.95
    parts = [body,
             box_span((x0, h * 0.75, -0.007), (w / 2, h * 0.82, 0.007), c, "handle"),
             box_span((x0, h * 0.2, -0.007), (w / 2, h * 0.27, 0.007), c, "handle"),
             box_span((w / 2 - 0.008, h * 0.2, -0.007), (w / 2, h * 0.82, 0.007), c, "handle")]
    return parts, []


@generator("glass", keys=())
def glass(w, h, d, s: Style):
    """Drinking glass: a thin-walled, slightly flared tumbler."""
    return [_vessel(w, h, d, (200, 225, 235, 255), 0.8, 0.9, 1.0, 0.003, "glass", 0.01)], []


@generator("bottle", keys=())
def bottle(w, h, d, s: Style):
    """Bottle: body, shoulder, neck and cap."""
    c = s.color("glass") if s.get("color") else s.pick(((40, 90, 50, 255), (110, 60, 30, 255), (200, 225, 235, 255)))
    r = min(w, d) / 2
    prof = [(0, 0), (r, 0), (r, h * 0.6), (r * 0.35, h * 0.78), (r * 0.3, h * 0.92), (0, h * 0.92)]
    return [lathe(prof, (0, 0, 0), c, "body", 24, _sx(w, d, r)),
            cylinder(r * 0.33, h * 0.08, (0, h * 0.92, 0), (200, 170, 60, 255), "cap", 16)], []


@generator("fork", "knife", "spoon", "utensil", keys=())
def utensil(w, h, d, s: Style):
    """Cutlery lying flat: a handle towards +Z and a head (tines, blade or bowl) towards -Z."""
    c = s.color("metal")
    t = h
    hl = d * 0.55
    parts = [box_span((-w * 0.2, 0, d / 2 - hl), (w * 0.2, t * 0.8, d / 2), c, "handle")]
    head_z0, head_z1 = -d / 2, d / 2 - hl
    if s.category == "spoon":
        parts.append(ellipsoid((w / 2, t / 2, (head_z1 - head_z0) / 2), (0, t / 2, (head_z0 + head_z1) / 2), c, "bowl", 2))
    elif s.category == "knife":
        parts.append(box_span((-w / 2, 0, head_z0), (w / 2, t * 0.5, head_z1), c, "blade"))
    else:
        parts.append(box_span((-w / 2, 0, (head_z0 + head_z1) / 2), (w / 2, t * 0.6, head_z1), c, "neck"))
        for k in range(4):
            x = -w / 2 + w * (k + 0.5) / 4
            parts.append(box_span((x - w * 0.06, 0, head_z0), (x + w * 0.06, t * 0.6, (head_z0 + head_z1) / 2 + 0.001),
                                  c, "tine"))
    return parts, []


@generator("vase", "jar", "pen_holder", "toothbrush_holder", "soap_dispenser", keys=())
def vase(w, h, d, s: Style):
    """Vase-like vessel: a bulging hollow body with a narrower neck (a pump for a soap dispenser)."""
    c = s.color("ceramic")
    if s.category in ("pen_holder", "toothbrush_holder"):
        return [_vessel(w, h, d, c, 1.0, 1.0, 1.0, 0.004, "holder")], []
    r = min(w, d) / 2
    if s.category == "soap_dispenser":
        return [_vessel(w, h * 0.75, d, c, 1.0, 1.0, 0.9, 0.004, "body"),
                cylinder(r * 0.25, h * 0.2, (0, h * 0.75 - 0.005, 0), WHITE, "pump", 12),
                box_span((-0.005, h - 0.015, -r * 0.25), (0.005, h, r * 0.9), WHITE, "nozzle")], []
    wall = 0.005
    prof = [(0, 0), (r * 0.55, 0), (r, h * 0.4), (r * 0.45, h * 0.85), (r * 0.55, h), (r * 0.55 - wall, h),
            (r * 0.45 - wall, h * 0.85), (r - wall, h * 0.4), (r * 0.55 - wall, 0.01), (0, 0.01)]
    parts = [lathe(prof, (0, 0, 0), c, "body", 32, _sx(w, d, r))]
    return parts, []


@generator("candle", keys=())
def candle(w, h, d, s: Style):
    """Candle in a holder: a wax pillar with a wick and a flame."""
    r = min(w, d) / 2
    parts = [frustum(r, r * 0.8, h * 0.12, (0, 0, 0), METAL, "holder", 24),
             cylinder(r * 0.6, h * 0.7, (0, h * 0.12, 0), s.color("light"), "wax", 24),
             cylinder(0.002, h * 0.05, (0, h * 0.82, 0), DARK, "wick", 6),
             ellipsoid((r * 0.2, h * 0.07, r * 0.2), (0, h - h * 0.07, 0), (255, 190, 60, 255), "flame", 1)]
    return parts, []


@generator("table_lamp", keys=())
def table_lamp(w, h, d, s: Style):
    """Table lamp: a turned base, a stem, a bulb and a drum shade."""
    r = min(w, d) / 2
    shade_h = h * 0.42
    base = s.color("ceramic")
    parts = [lathe([(0, 0), (r * 0.5, 0), (r * 0.55, h * 0.1), (r * 0.3, h * 0.3), (r * 0.08, h * 0.35),
                    (0, h * 0.35)], (0, 0, 0), base, "base", 32),
             cylinder(0.008, h * 0.35, (0, h * 0.33, 0), METAL, "stem", 8),
             ellipsoid((r * 0.15, r * 0.18, r * 0.15), (0, h - shade_h * 0.7, 0), BULB, "bulb", 1),
             frustum(r, r * 0.7, shade_h, (0, h - shade_h, 0), s.accent("light"), "shade", 32)]
    return parts, []


@generator("desk_lamp", keys=())
def desk_lamp(w, h, d, s: Style):
    """Desk lamp: a disc base, two arm segments and a cone head pointing forward and down."""
    c = s.color("metal")
    r = min(w, d) / 2
    bz = -d / 2 + r
    elbow = (0.0, h * 0.62, bz + (d - 2 * r) * 0.2)
    head = (0.0, h * 0.9, d / 2 - r * 0.9)
    parts = [cylinder(r, 0.02, (0, 0, bz), c, "base", 32),
             rod((0, 0.02, bz), elbow, 0.008, c, "arm", 8),
             rod(elbow, head, 0.008, c, "arm", 8)]
    shade = frustum(r * 0.8, r * 0.3, r * 0.8, (0, 0, 0), c, "head", 24)
    rotated(shade, -150, (1, 0, 0), (0, 0, 0))
    shade.apply_translation(np.asarray(head) + [0, r * 0.1, 0])
    parts.append(shade)
    return parts, []


@generator("laptop", keys=("open",))
def laptop(w, h, d, s: Style):
    """Laptop: a base with a keyboard and touchpad; open, the screen stands at the back."""
    c = s.color("metal")
    if not s.flag("open", h > 0.05):
        return [box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2), c, "shell")], []
    bt = 0.018
    st = 0.008
    parts = [box_span((-w / 2, 0, -d / 2 + st), (w / 2, bt, d / 2), c, "base"),
             box_span((-w * 0.42, bt, -d / 2 + st + 0.02), (w * 0.42, bt + 0.001, -d / 2 + st + (d - st) * 0.55), DARK,
                      "keyboard"),
             box_span((-w * 0.12, bt, d / 2 - (d - st) * 0.35), (w * 0.12, bt + 0.001, d / 2 - 0.02),
                      (120, 120, 125, 255), "touchpad"),
             box_span((-w / 2, 0, -d / 2), (w / 2, h, -d / 2 + st), c, "lid"),
             box_span((-w / 2 + 0.01, bt + 0.01, -d / 2 + st), (w / 2 - 0.01, h - 0.01, -d / 2 + st + 0.001),
                      (20, 30, 50, 255), "screen")]
    return parts, []


@generator("monitor", "computer", keys=())
def monitor(w, h, d, s: Style):
    """Monitor: a foot plate, a neck and a thin screen panel at the back."""
    c = s.color("black") if s.get("color") else DARK
    pt = min(0.03, d * 0.2)
    parts = [box_span((-w * 0.2, 0, -d / 2), (w * 0.2, 0.015, d / 2), c, "foot"),
             box_span((-0.025, 0.015, -d / 2 + 0.02), (0.025, h * 0.5, -d / 2 + 0.05), c, "neck"),
             box_span((-w / 2, h * 0.22, -d / 2 + 0.05), (w / 2, h, -d / 2 + 0.05 + pt), c, "panel"),
             box_span((-w / 2 + 0.01, h * 0.22 + 0.015, -d / 2 + 0.05 + pt), (w / 2 - 0.01, h - 0.01,
                                                                               -d / 2 + 0.051 + pt),
                      (20, 30, 55, 255), "screen")]
    return parts, []


@generator("keyboard", keys=())
def keyboard(w, h, d, s: Style):
    """Keyboard: a low case with rows of keys."""
    c = s.color("plastic")
    key = DARK if sum(c[:3]) > 380 else (200, 200, 200, 255)
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.5, d / 2), c, "case")]
    rows = 5
    kd = d * 0.86 / rows
    for r in range(rows):
        z0 = -d / 2 + d * 0.07 + r * kd
        parts.append(box_span((-w * 0.47, h * 0.5, z0 + kd * 0.1), (w * 0.47, h, z0 + kd * 0.9), key, "key_row"))
    return parts, []


@generator("mouse", keys=())
def mouse(w, h, d, s: Style):
    return [ellipsoid((w / 2, h / 2, d / 2), (0, h / 2, 0), s.color("plastic"), "shell", 2)], []


@generator("phone", "remote", keys=())
def phone(w, h, d, s: Style):
    """Phone (slab with a screen) or remote (slab with buttons)."""
    c = s.color("plastic") if s.category == "remote" else DARK
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.8, d / 2), c, "body")]
    if s.category == "phone":
        parts.append(box_span((-w / 2 + 0.004, h * 0.8, -d / 2 + 0.008), (w / 2 - 0.004, h, d / 2 - 0.008),
                              (25, 40, 70, 255), "screen"))
    else:
        for k in range(6):
            z = -d / 2 + d * (k + 1) / 8
            parts.append(box_span((-w * 0.25, h * 0.8, z - 0.005), (w * 0.25, h, z + 0.005),
                                  (200, 60, 50, 255) if k == 0 else (120, 120, 120, 255), "button"))
    return parts, []


@generator("picture_frame", keys=())
def picture_frame(w, h, d, s: Style):
    """Standing photo frame: frame bars, a photo and a back strut."""
    frame = s.color("wood")
    t = min(0.015, d * 0.3)
    zf = d / 2
    bar = min(0.02, min(w, h) * 0.12)
    parts = frame_bars(w, h, zf - t, zf, bar, frame)
    parts.append(box_span((-w / 2 + bar, bar, zf - t), (w / 2 - bar, h - bar, zf - 0.003), s.accent("paper"),
                          "photo"))
    parts.append(box_span((-0.01, 0, -d / 2), (0.01, h * 0.75, -d / 2 + 0.01), frame, "strut"))
    parts.append(box_span((-0.01, 0, -d / 2 + 0.01), (0.01, 0.01, zf - t), frame, "strut_foot"))
    return parts, []


@generator("potted_plant", keys=())
def potted_plant(w, h, d, s: Style):
    """Small potted plant: a pot and a few leaves."""
    r = min(w, d) / 2
    pot_h = h * 0.4
    leaf = s.accent("leaf")
    parts = [frustum(r * 0.7, r, pot_h, (0, 0, 0), s.color("ceramic"), "pot", 24)]
    for k in range(5):
        a = 2 * np.pi * k / 5
        parts.append(ellipsoid((r * 0.35, (h - pot_h) * 0.4, r * 0.2), (r * 0.4 * np.cos(a), pot_h + (h - pot_h) * 0.45,
                                                                       r * 0.4 * np.sin(a)), leaf, "leaf", 1))
    parts.append(ellipsoid((r * 0.4, (h - pot_h) * 0.5, r * 0.4), (0, h - (h - pot_h) * 0.5, 0), leaf, "leaf", 1))
    return parts, []


@generator("tray", "cutting_board", keys=())
def tray(w, h, d, s: Style):
    """Tray with a raised rim (the inside is a support region); a cutting board is a plain slab."""
    c = s.color("wood")
    if s.category == "cutting_board":
        return [box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2), c, "board")], [top(h, centered_rect(w, d))]
    base_t, rim = 0.008, 0.012
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, base_t, d / 2), c, "base"),
             box_span((-w / 2, base_t, -d / 2), (w / 2, h, -d / 2 + rim), c, "rim"),
             box_span((-w / 2, base_t, d / 2 - rim), (w / 2, h, d / 2), c, "rim"),
             box_span((-w / 2, base_t, -d / 2 + rim), (-w / 2 + rim, h, d / 2 - rim), c, "rim"),
             box_span((w / 2 - rim, base_t, -d / 2 + rim), (w / 2, h, d / 2 - rim), c, "rim")]
    return parts, [top(base_t, rect(-w / 2 + rim, w / 2 - rim, -d / 2 + rim, d / 2 - rim))]


@generator("towel", keys=())
def towel(w, h, d, s: Style):
    """Folded towel: a stack of layers with a rounded fold at the front."""
    c = s.color("fabric")
    n = 3
    lh = h / n
    parts = []
    for k in range(n):
        parts.append(box_span((-w / 2, k * lh, -d / 2), (w / 2, (k + 1) * lh - 0.001, d / 2 - lh / 2), c, "layer"))
        fold = cylinder_z(lh / 2, 0, w, (0, 0), c, "fold", 12)
        rotated(fold, 90, (0, 1, 0), (0, 0, 0))
        fold.apply_translation([-w / 2, k * lh + lh / 2, d / 2 - lh / 2])
        parts.append(fold)
    return parts, []


@generator("pillow", "cushion", keys=())
def pillow(w, h, d, s: Style):
    """Pillow: a puffy rounded cushion."""
    return [ellipsoid((w / 2, h / 2, d / 2), (0, h / 2, 0), s.color("fabric"), "pillow", 3)], []


@generator("box", "storage_box", keys=())
def storage_box(w, h, d, s: Style):
    """Storage box with a lid."""
    c = s.color("paper") if s.get("color") else (190, 150, 100, 255)
    return [box_span((-w / 2 + 0.005, 0, -d / 2 + 0.005), (w / 2 - 0.005, h * 0.88, d / 2 - 0.005), c, "body"),
            box_span((-w / 2, h * 0.85, -d / 2), (w / 2, h, d / 2), c, "lid")], [top(h, centered_rect(w, d))]


@generator("toy", "teddy_bear", keys=())
def toy(w, h, d, s: Style):
    """Teddy bear: body, head, ears, arms and legs of ellipsoids."""
    c = s.color("fabric") if s.get("color") else (165, 110, 70, 255)
    parts = [ellipsoid((w * 0.3, h * 0.28, d * 0.3), (0, h * 0.3, 0), c, "body"),
             ellipsoid((w * 0.24, h * 0.2, d * 0.24), (0, h * 0.74, 0.0), c, "head"),
             ellipsoid((w * 0.08, h * 0.06, d * 0.05), (0, h * 0.7, d * 0.24), (220, 190, 150, 255), "snout", 1)]
    for sx in (-1, 1):
        parts += [ellipsoid((w * 0.08, h * 0.07, d * 0.06), (sx * w * 0.18, h * 0.92, 0), c, "ear", 1),
                  ellipsoid((w * 0.12, h * 0.16, d * 0.12), (sx * w * 0.36, h * 0.4, d * 0.05), c, "arm", 1),
                  ellipsoid((w * 0.13, h * 0.1, d * 0.2), (sx * w * 0.18, h * 0.1, d * 0.28), c, "leg", 1)]
    return parts, []


@generator("speaker", keys=())
def speaker(w, h, d, s: Style):
    """Loudspeaker: a cabinet with a tweeter and a woofer on the front."""
    c = s.color("wood") if s.get("color") else DARK
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2 - 0.005), c, "cabinet")]
    r = min(w, h) * 0.35
    parts += [cylinder_z(r, d / 2 - 0.005, d / 2, (0, h * 0.35), (60, 60, 65, 255), "woofer", 32),
              cylinder_z(r * 0.35, d / 2 - 0.005, d / 2, (0, h * 0.78), (60, 60, 65, 255), "tweeter", 24)]
    return parts, []


@generator("game_console", "microwave", "toaster", "coffee_maker", "kettle", "pot", keys=())
def small_appliance(w, h, d, s: Style):
    """Countertop appliances: a body with the details of its kind (door, slots, spout, handle)."""
    c = s.color("plastic")
    cat = s.category
    if cat == "microwave":
        return [box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2 - 0.01), c, "body"),
                box_span((-w / 2 + 0.02, 0.03, d / 2 - 0.01), (w / 2 - 0.14, h - 0.03, d / 2), (30, 30, 35, 255),
                         "door"),
                box_span((w / 2 - 0.12, 0.05, d / 2 - 0.01), (w / 2 - 0.02, h - 0.05, d / 2), (70, 70, 75, 255),
                         "controls")], []
    if cat == "toaster":
        return [box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.96, d / 2), c, "body"),
                box_span((-w * 0.35, h * 0.96, -d * 0.25), (w * 0.35, h, -d * 0.15), DARK, "slot"),
                box_span((-w * 0.35, h * 0.96, d * 0.15), (w * 0.35, h, d * 0.25), DARK, "slot")], []
    if cat == "coffee_maker":
        return [box_span((-w / 2, 0, -d / 2), (w / 2, h, -d / 2 + d * 0.45), c, "tower"),
                box_span((-w / 2, 0, -d / 2), (w / 2, 0.03, d / 2), c, "base"),
                box_span((-w / 2, h * 0.8, -d / 2), (w / 2, h, d / 2), c, "head"),
                _vessel(w * 0.6, h * 0.4, d * 0.45, (200, 225, 235, 255), 0.9, 1.0, 0.9, 0.004, "carafe")], []
    if cat in ("kettle", "pot"):
        r = min(w, d) / 2 * 0.8
        body = _vessel(2 * r, h * (0.85 if cat == "kettle" else 1.0), 2 * r, c, 1.0, 1.0, 0.9 if cat == "kettle" else 1.0,
                       0.004, "body")
        body.apply_translation([-(w / 2 - r) * 0.0, 0, 0])
        handle = box_span((-w / 2, h * 0.6, -0.01), (-r * 0.9, h * 0.66, 0.01), DARK, "handle")
        parts = [body, handle]
        if cat == "kettle":
            parts.append(rod((r * 0.7, h * 0.35, 0), (w / 2, h * 0.75, 0), 0.012, c, "spout", 8))
            parts.append(box_span((-r * 0.4, h * 0.85, -0.012), (r * 0.4, h, 0.012), DARK, "top_handle"))
        return parts, []
    return [box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2), c, "body"),
            box_span((-w * 0.4, h, -d * 0.3), (w * 0.4, h, d * 0.3), DARK, "vent"),
            box_span((w * 0.2, h * 0.3, d / 2 - 0.002), (w * 0.35, h * 0.6, d / 2), (80, 160, 255, 255), "led")], []


@generator("sculpture", keys=())
def sculpture(w, h, d, s: Style):
    """Decorative figurine: a plinth with a stacked abstract form."""
    c = s.color("stone")
    r = min(w, d) / 2
    return [box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.12, d / 2), DARK, "plinth"),
            ellipsoid((r * 0.6, h * 0.25, r * 0.6), (0, h * 0.36, 0), c, "form", 2),
            ellipsoid((r * 0.4, h * 0.18, r * 0.4), (0, h * 0.8, 0), c, "form", 2)], []



"""Bathroom and kitchen fixtures, floor lamps, plants, rugs, wall and ceiling objects."""

from __future__ import annotations

import numpy as np

from .base import BULB, DARK, GLASS, METAL, WHITE, Style, centered_rect, circle, generator, rect, top
from .parts import (box, box_span, cylinder, cylinder_z, ellipsoid, frame_bars, frustum, lathe, rod, rotated,
                    slab)

# --- bathroom -----------------------------------------------------------------------


@generator("bathtub", keys=())
def bathtub(w, h, d, s: Style):
    """Bathtub: an outer shell with walls around a sunken basin, a rim and a tap."""
    shell = s.color("ceramic") if s.get("color") else WHITE
    wall = 0.07
    floor_t = 0.12
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, floor_t, d / 2), shell, "floor"),
             box_span((-w / 2, floor_t, -d / 2), (w / 2, h, -d / 2 + wall), shell, "wall"),
             box_span((-w / 2, floor_t, d / 2 - wall), (w / 2, h, d / 2), shell, "wall"),
             box_span((-w / 2, floor_t, -d / 2 + wall), (-w / 2 + wall * 2, h, d / 2 - wall), shell, "wall"),
             box_span((w / 2 - wall, floor_t, -d / 2 + wall), (w / 2, h, d / 2 - wall), shell, "wall"),
             box_span((-w / 2 + wall * 2, floor_t, -d / 2 + wall), (w / 2 - wall, floor_t + 0.005, d / 2 - wall),
                      (205, 225, 235, 255), "basin"),
             box_span((-w / 2 + 0.04, h - 0.005, -0.03), (-w / 2 + 0.1, h, 0.03), METAL, "tap_plate"),
             rod((-w / 2 + 0.07, h - 0.005, 0.0), (-w / 2 + 0.16, h - 0.06, 0.0), 0.012, METAL, "tap")]
    return parts, []


@generator("toilet", keys=())
def toilet(w, h, d, s: Style):
    """Toilet: pedestal, bowl, seat and a hinged lid at the front; a cistern with a lid against the wall (-Z)."""
    c = s.color("ceramic") if s.get("color") else WHITE
    tank_d = min(0.2, d * 0.3)
    seat_h = min(0.42, h * 0.55)
    bowl_d = d - tank_d * 0.6
    bz = d / 2 - bowl_d / 2
    sx = (w * 0.45) / (bowl_d * 0.5)
    parts = [lathe([(0, 0), (bowl_d * 0.26, 0), (bowl_d * 0.22, seat_h * 0.45), (bowl_d * 0.48, seat_h - 0.03),
                    (0, seat_h - 0.03)], (0, 0, bz), c, "bowl", 40, (sx, 1.0)),
             lathe([(0, seat_h - 0.03), (bowl_d * 0.5, seat_h - 0.03), (bowl_d * 0.5, seat_h), (0, seat_h)],
                   (0, 0, bz), c, "seat", 40, (sx, 1.0)),
             lathe([(0, seat_h), (bowl_d * 0.46, seat_h), (bowl_d * 0.46, seat_h + 0.02), (0, seat_h + 0.02)],
                   (0, 0, bz + bowl_d * 0.02), c, "lid", 40, (sx, 1.0)),
             box_span((-w * 0.25, 0, -d / 2 + tank_d * 0.5), (w * 0.25, seat_h - 0.03, bz), c, "pedestal"),
             box_span((-w / 2, seat_h - 0.03, -d / 2), (w / 2, h - 0.03, -d / 2 + tank_d), c, "tank"),
             box_span((-w / 2, h - 0.03, -d / 2), (w / 2, h, -d / 2 + tank_d + 0.01), c, "tank_lid"),
             box_span((w * 0.2, h - 0.08, -d / 2 + tank_d), (w * 0.32, h - 0.06, -d / 2 + tank_d + 0.01), METAL,
                      "flush")]
    return parts, [top(h, rect(-w / 2, w / 2, -d / 2, -d / 2 + tank_d + 0.01))]


@generator("sink", keys=())
def sink(w, h, d, s: Style):
    """Vanity: a cabinet with doors under a countertop with a basin, and a tap (``h`` includes the tap)."""
    body = s.color("wood")
    stone = s.accent("stone")
    tap_h = min(0.15, h * 0.15)
    yc = h - tap_h          # countertop surface
    top_t = 0.04
    zf = d / 2 - 0.025
    parts = [box_span((-w / 2 + 0.01, 0.08, -d / 2), (w / 2 - 0.01, yc - top_t, zf - 0.018), body, "carcass"),
             box_span((-w / 2 + 0.03, 0, -d / 2 + 0.02), (w / 2 - 0.03, 0.08, zf - 0.06), DARK, "plinth"),
             box_span((-w / 2, yc - top_t, -d / 2), (w / 2, yc, d / 2), stone, "countertop")]
    for x0, x1 in ((-w / 2 + 0.01, 0.0), (0.0, w / 2 - 0.01)):
        parts.append(box_span((x0 + 0.003, 0.083, zf - 0.018), (x1 - 0.003, yc - top_t - 0.003, zf), body, "door"))
        hx = x1 - 0.04 if x0 < 0 else x0 + 0.04
        parts.append(box_span((hx - 0.008, yc - top_t - 0.16, zf), (hx + 0.008, yc - top_t - 0.06, d / 2), METAL,
                              "handle"))
    bw, bd = min(0.45, w * 0.7), min(0.32, d * 0.55)
    parts.append(slab(circle(0.5, 32, 0.0, 0.03, bw, bd), yc, yc + 0.002, (210, 225, 235, 255), "basin"))
    parts += [cylinder(0.015, tap_h, (0, yc, -d / 2 + 0.05), METAL, "tap"),
              rod((0, h - 0.012, -d / 2 + 0.05), (0, h - 0.012, -d / 2 + 0.14), 0.012, METAL, "spout")]
    return parts, [top(yc, centered_rect(w, d))]


@generator("shower", keys=())
def shower(w, h, d, s: Style):
    """Shower cabin: tray, two glass walls, a back wall with a head and a rail."""
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, 0.08, d / 2), WHITE, "tray"),
             box_span((-w / 2, 0.08, -d / 2), (w / 2, h, -d / 2 + 0.03), (215, 215, 210, 255), "back_wall"),
             box_span((-w / 2, 0.08, -d / 2 + 0.03), (-w / 2 + 0.01, h - 0.1, d / 2), GLASS, "glass"),
             box_span((-w / 2 + 0.01, 0.08, d / 2 - 0.01), (w / 2 - 0.35, h - 0.1, d / 2), GLASS, "glass"),
             box_span((-0.015, h * 0.4, -d / 2 + 0.03), (0.015, h - 0.1, -d / 2 + 0.05), METAL, "rail"),
             rod((0, h - 0.15, -d / 2 + 0.04), (0, h - 0.2, -d / 2 + 0.25), 0.012, METAL, "arm"),
             cylinder(0.08, 0.02, (0, h - 0.22, -d / 2 + 0.25), METAL, "head")]
    return parts, []


# --- kitchen / laundry ------------------------------------------------------------


@generator("refrigerator", keys=())
def refrigerator(w, h, d, s: Style):
    """Fridge-freezer: body, freezer door over fridge door, long vertical handles."""
    body = s.color("light") if s.get("color") else s.pick(((235, 235, 235, 255), (190, 190, 195, 255)))
    zf = d / 2 - 0.04
    parts = [box_span((-w / 2, 0.03, -d / 2), (w / 2, h, zf - 0.04), body, "body"),
             box_span((-w / 2 + 0.02, 0, -d / 2 + 0.02), (w / 2 - 0.02, 0.03, zf - 0.06), DARK, "feet")]
    y_split = h * 0.62
    for y0, y1 in ((0.03, y_split), (y_split, h)):
        parts.append(box_span((-w / 2, y0 + 0.004, zf - 0.04), (w / 2, y1 - 0.004, zf), body, "door"))
        hy0, hy1 = (y1 - min(0.5, (y1 - y0) * 0.5), y1 - 0.08) if y0 < 0.1 else (y0 + 0.08, y0 + min(0.35, (y1 - y0) * 0.6))
        parts.append(box_span((w / 2 - 0.07, hy0, zf), (w / 2 - 0.045, hy1, d / 2), METAL, "handle"))
    return parts, [top(h, rect(-w / 2, w / 2, -d / 2, zf - 0.04))]


@generator("stove", keys=())
def stove(w, h, d, s: Style):
    """Range: body, oven door with a window and handle, four burners, knob panel at the back."""
    body = s.color("metal") if s.get("color") else s.pick(((230, 230, 230, 255), (170, 170, 175, 255)))
    zf = d / 2 - 0.035
    panel_h = min(0.1, h * 0.12)
    y_top = h - panel_h
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, y_top - 0.01, zf - 0.02), body, "body"),
             box_span((-w / 2, y_top - 0.01, -d / 2), (w / 2, y_top, zf), DARK, "cooktop"),
             box_span((-w / 2, y_top, -d / 2), (w / 2, h, -d / 2 + 0.06), body, "knob_panel"),
             box_span((-w / 2 + 0.03, 0.1, zf - 0.02), (w / 2 - 0.03, y_top - 0.12, zf), body, "oven_door"),
             box_span((-w / 2 + 0.1, 0.2, zf - 0.0), (w / 2 - 0.1, y_top - 0.22, zf + 0.002), (30, 30, 35, 255),
                      "window"),
             box_span((-w / 2 + 0.08, y_top - 0.16, zf), (w / 2 - 0.08, y_top - 0.14, d / 2), METAL, "handle")]
    for sx in (-1, 1):
        for sz in (-1, 1):
            parts.append(cylinder(min(w, d) * 0.13, 0.003, (sx * w * 0.23, y_top, sz * d * 0.2), (60, 60, 60, 255),
                                  "burner", 24))
    for k in range(4):
        x = -w / 2 + w * (k + 1) / 5
        parts.append(cylinder_z(0.02, -d / 2 + 0.06, -d / 2 + 0.08, (x, y_top + panel_h / 2), DARK, "knob", 12))
    return parts, [top(y_top, rect(-w / 2, w / 2, -d / 2 + 0.06, zf))]


@generator("dishwasher", "washing_machine", keys=())
def appliance(w, h, d, s: Style):
    """Front-loading appliance: body, control strip, door (round porthole for a washing machine)."""
    body = s.color("light") if s.get("color") else WHITE
    zf = d / 2 - 0.03
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, h, zf), body, "body"),
             box_span((-w / 2 + 0.02, h - 0.12, zf), (w / 2 - 0.02, h - 0.02, zf + 0.01), (200, 200, 205, 255),
                      "control_panel")]
    if s.category == "washing_machine":
        r = min(w, h) * 0.3
        parts += [cylinder_z(r, zf, d / 2, (0, h * 0.45), METAL, "door_ring", 32),
                  cylinder_z(r * 0.78, zf, d / 2 + 0.0, (0, h * 0.45), (60, 70, 80, 255), "porthole", 32)]
        parts[-1].apply_translation([0, 0, 0.001])
        parts[-2].apply_translation([0, 0, -0.001])
    else:
        parts += [box_span((-w / 2 + 0.01, 0.1, zf), (w / 2 - 0.01, h - 0.14, zf + 0.02), body, "door"),
                  box_span((-w / 2 + 0.1, h - 0.2, zf + 0.02), (w / 2 - 0.1, h - 0.17, d / 2), METAL, "handle")]
    return parts, [top(h, rect(-w / 2, w / 2, -d / 2, zf))]


# --- floor misc ------------------------------------------------------------------------


@generator("rug", "play_mat", keys=("shape",))
def rug(w, h, d, s: Style):
    """Rug: a flat slab (rectangular or round/oval) with a contrasting border."""
    c = s.color("fabric")
    border = s.accent("fabric")
    shape = str(s.get("shape", "rect")).lower()
    if shape in ("round", "oval", "circle"):
        return [slab(circle(0.5, 48, sx=w, sz=d), 0, h * 0.8, border, "border"),
                slab(circle(0.5, 48, sx=w * 0.88, sz=d * 0.88), h * 0.5, h, c, "field")], []
    b = min(0.08, min(w, d) * 0.06)
    return [box_span((-w / 2, 0, -d / 2), (w / 2, h * 0.9, d / 2), border, "border"),
            box_span((-w / 2 + b, h * 0.9, -d / 2 + b), (w / 2 - b, h, d / 2 - b), c, "field")], []


@generator("floor_lamp", "lamp", keys=())
def floor_lamp(w, h, d, s: Style):
    """Floor lamp: weighted disc base, pole, bulb and a fabric drum shade."""
    shade = s.color("light")
    r = min(w, d) / 2
    shade_h = min(0.35, h * 0.25)
    parts = [frustum(r * 0.7, r * 0.6, 0.03, (0, 0, 0), DARK, "base", 32),
             cylinder(0.012, h - shade_h * 0.6, (0, 0.03, 0), METAL, "pole", 12),
             ellipsoid((0.04, 0.05, 0.04), (0, h - shade_h * 0.55, 0), BULB, "bulb"),
             frustum(r, r * 0.75, shade_h, (0, h - shade_h, 0), shade, "shade", 32)]
    return parts, []


@generator("plant", keys=())
def plant(w, h, d, s: Style):
    """Floor plant: a tapered pot, soil, a trunk and clustered leafy crowns."""
    pot = s.color("ceramic")
    leaf = s.accent("leaf")
    r = min(w, d) / 2
    pot_h = min(0.4, h * 0.3)
    parts = [frustum(r * 0.5, r * 0.65, pot_h, (0, 0, 0), pot, "pot", 24),
             cylinder(r * 0.6, 0.01, (0, pot_h - 0.02, 0), (70, 50, 35, 255), "soil", 24),
             cylinder(0.02, (h - pot_h) * 0.6, (0, pot_h - 0.02, 0), (100, 70, 40, 255), "trunk", 8)]
    n = 5
    for k in range(n):
        a = 2 * np.pi * k / n + s.rng.uniform(0, 0.6)
        rr = r * (0.4 + 0.2 * s.rng.uniform())
        cy = pot_h + (h - pot_h) * (0.45 + 0.35 * (k / n))
        ry = min((h - pot_h) * 0.28, h - cy)
        parts.append(ellipsoid((r * 0.5, ry, r * 0.5), (rr * np.cos(a) * 0.6, cy, rr * np.sin(a) * 0.6), leaf,
                               "foliage", 1))
    parts.append(ellipsoid((r * 0.55, (h - pot_h) * 0.2, r * 0.55), (0, h - (h - pot_h) * 0.2, 0), leaf, "foliage", 1))
    return parts, []


@generator("trash_can", "laundry_basket", keys=())
def bin_(w, h, d, s: Style):
    """Bin / basket: a hollow tapered container with a rim."""
    c = s.color("plastic")
    r = min(w, d) / 2
    t = 0.01
    prof = [(0, 0), (r * 0.85, 0), (r, h - 0.02), (r, h), (r - t, h), (r * 0.85 - t, t), (0, t)]
    return [lathe(prof, (0, 0, 0), c, "body", 32, (w / (2 * r), d / (2 * r)))], []


@generator("coat_rack", "towel_rack", keys=())
def rack(w, h, d, s: Style):
    """Coat stand (pole with hooks) or towel rack (two uprights with bars)."""
    c = s.color("wood") if s.category == "coat_rack" else s.color("metal")
    if s.category == "coat_rack":
        r = min(w, d) / 2
        parts = [cylinder(0.02, h, (0, 0, 0), c, "pole", 12)]
        for k in range(4):
            a = np.pi / 4 + k * np.pi / 2
            parts.append(rod((0, 0.25, 0), (r * np.cos(a), 0.0, r * np.sin(a)), 0.015, c, "foot", 8))
            parts.append(rod((0, h - 0.15, 0), (r * 0.5 * np.cos(a), h - 0.05, r * 0.5 * np.sin(a)), 0.01, METAL,
                             "hook", 8))
        return parts, []
    parts = []
    for sx in (-1, 1):
        parts += [box_span((sx * w / 2 - 0.015 - sx * 0.015, 0, -d / 2), (sx * w / 2 + 0.015 - sx * 0.015, 0.03, d / 2),
                           c, "foot"),
                  box_span((sx * w / 2 - 0.015 - sx * 0.015, 0.03, -0.015), (sx * w / 2 + 0.015 - sx * 0.015, h, 0.015),
                           c, "upright")]
    for y in (h * 0.55, h * 0.8):
        parts.append(rod((-w / 2 + 0.03, y, 0), (w / 2 - 0.03, y, 0), 0.01, c, "bar", 10))
    # a towel stand's top shelf for folded towels: slats on two cross bars, one flat surface
    x0, x1, z0, z1 = -w / 2 + 0.03, w / 2 - 0.03, -d / 2 + 0.01, d / 2 - 0.01
    for z in (z0 + 0.02, z1 - 0.02):
        parts.append(box_span((x0, h - 0.05, z - 0.01), (x1, h - 0.03, z + 0.01), c, "shelf_bar"))
    parts.append(box_span((x0, h - 0.03, z0), (x1, h, z1), c, "shelf"))
    return parts, [top(h, rect(x0, x1, z0, z1))]


@generator("radiator", keys=())
def radiator(w, h, d, s: Style):
    """Panel radiator: vertical fins between top and bottom headers."""
    c = s.color("light") if s.get("color") else WHITE
    parts = [box_span((-w / 2, 0.1, -d / 2), (w / 2, 0.14, d / 2), c, "header"),
             box_span((-w / 2, h - 0.04, -d / 2), (w / 2, h, d / 2), c, "header")]
    n = max(4, int(w / 0.06))
    for k in range(n):
        x = -w / 2 + (k + 0.5) * w / n
        parts.append(box_span((x - w / n * 0.35, 0.14, -d / 2 + 0.01), (x + w / n * 0.35, h - 0.04, d / 2 - 0.01), c,
                              "fin"))
    for sx in (-1, 1):
        parts.append(box_span((sx * (w / 2 - 0.05) - 0.02, 0, -0.02), (sx * (w / 2 - 0.05) + 0.02, 0.1, 0.02), c, "foot"))
    return parts, []


@generator("easel", "play_tent", keys=())
def aframe(w, h, d, s: Style):
    """Easel (tripod with a canvas) or play tent (a fabric A-frame)."""
    c = s.color("wood") if s.category == "easel" else s.color("fabric")
    if s.category == "easel":
        parts = [rod((-w / 2 + 0.02, 0, d / 2 - 0.05), (0, h - 0.01, 0.0), 0.015, c, "leg", 8),
                 rod((w / 2 - 0.02, 0, d / 2 - 0.05), (0, h - 0.01, 0.0), 0.015, c, "leg", 8),
                 rod((0, 0, -d / 2 + 0.02), (0, h - 0.01, -0.02), 0.015, c, "leg", 8),
                 box_span((-w * 0.4, h * 0.45, 0.03), (w * 0.4, h * 0.9, 0.05), WHITE, "canvas"),
                 box_span((-w * 0.4, h * 0.43, 0.02), (w * 0.4, h * 0.45, 0.1), c, "ledge")]
        return parts, []
    parts = [slab([(-w / 2, -d / 2), (w / 2, -d / 2), (w / 2, d / 2), (-w / 2, d / 2)], 0, 0.01, c, "floor")]
    # two sloped fabric panels (thin boxes rotated about Z)
    ang = np.degrees(np.arctan2(h, w / 2))
    L = float(np.hypot(w / 2, h))
    for sx in (-1, 1):
        p = box((L, 0.01, d), (0, 0, 0), c, "panel")
        rotated(p, sx * ang, (0, 0, 1), (0, 0, 0))
        p.apply_translation([-sx * w / 4, h / 2, 0])
        parts.append(p)
    return parts, []


# --- wall objects (back on the wall at -Z, facing +Z) --------------------------------


@generator("painting", "picture", keys=())
def painting(w, h, d, s: Style):
    """Framed painting: four frame bars around a canvas with a few colour blocks."""
    frame = s.color("wood")
    bar = min(0.05, min(w, h) * 0.08)
    parts = frame_bars(w, h, -d / 2, d / 2, bar, frame)
    parts.append(box_span((-w / 2 + bar, bar, -d / 2), (w / 2 - bar, h - bar, d / 2 - 0.01), (235, 230, 215, 255),
                          "canvas"))
    for k in range(3):
        c = s.accent("paper")
        x0 = -w / 2 + bar + (w - 2 * bar) * s.rng.uniform(0.05, 0.5)
        y0 = bar + (h - 2 * bar) * s.rng.uniform(0.05, 0.5)
        x1 = min(w / 2 - bar, x0 + (w - 2 * bar) * s.rng.uniform(0.2, 0.45))
        y1 = min(h - bar, y0 + (h - 2 * bar) * s.rng.uniform(0.2, 0.45))
        parts.append(box_span((x0, y0, d / 2 - 0.01), (x1, y1, d / 2 - 0.01 + 0.002 * (k + 1)), c, "paint"))
    return parts, []


@generator("poster", keys=())
def poster(w, h, d, s: Style):
    """Poster: a thin sheet with a printed title band and picture block."""
    paper = (245, 242, 235, 255)
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, h, d / 2 * 0.2), paper, "sheet"),
             box_span((-w * 0.4, h * 0.35, d / 2 * 0.2), (w * 0.4, h * 0.9, d / 2), s.color("paper"), "image"),
             box_span((-w * 0.35, h * 0.1, d / 2 * 0.2), (w * 0.35, h * 0.25, d / 2), DARK, "title")]
    return parts, []


@generator("mirror", keys=("shape",))
def mirror(w, h, d, s: Style):
    """Mirror: a rectangular frame or a round one, around reflective glass."""
    frame = s.color("wood")
    if str(s.get("shape", "rect")).lower() in ("round", "oval", "circle"):
        return [cylinder_z(0.5, -d / 2, d / 2 - 0.01, (0, h / 2), frame, "frame", 48, (w, h)),
                cylinder_z(0.45, d / 2 - 0.01, d / 2, (0, h / 2), (205, 225, 235, 255), "glass", 48, (w, h))], []
    bar = min(0.04, min(w, h) * 0.07)
    parts = frame_bars(w, h, -d / 2, d / 2, bar, frame)
    parts.append(box_span((-w / 2 + bar, bar, -d / 2), (w / 2 - bar, h - bar, d / 2 - 0.005), (205, 225, 235, 255),
                          "glass"))
    return parts, []


@generator("tv", "television", keys=())
def tv(w, h, d, s: Style):
    """Flat TV: a thin black bezel around a dark screen, a slim back box."""
    bez = 0.015
    parts = [box_span((-w / 2, 0, -d / 2 + d * 0.5), (w / 2, h, d / 2 - 0.004), (25, 25, 28, 255), "bezel"),
             box_span((-w / 2 + bez, bez + 0.01, d / 2 - 0.004), (w / 2 - bez, h - bez, d / 2), (10, 12, 20, 255),
                      "screen"),
             box_span((-w * 0.3, h * 0.2, -d / 2), (w * 0.3, h * 0.8, -d / 2 + d * 0.5), DARK, "back_box"),
             box_span((-0.02, 0.003, d / 2 - 0.004 + 0.0), (0.02, 0.008, d / 2), (80, 160, 255, 255), "led")]
    return parts, []


@generator("clock", "alarm_clock", keys=())
def clock(w, h, d, s: Style):
    """Clock: a round rim and face with hour marks and two hands (an alarm clock stands on feet)."""
    rim = s.color("wood") if s.category == "clock" else s.color("plastic")
    r = min(w, h) / 2
    cy = h / 2
    parts = [cylinder_z(r, -d / 2, d / 2 - 0.004, (0, cy), rim, "rim", 48, (w / (2 * r), h / (2 * r))),
             cylinder_z(r * 0.88, d / 2 - 0.004, d / 2 - 0.002, (0, cy), (245, 245, 240, 255), "face", 48)]
    for k in range(12):
        a = 2 * np.pi * k / 12
        x, y = 0.75 * r * np.sin(a), cy + 0.75 * r * np.cos(a)
        parts.append(box_span((x - r * 0.02, y - r * 0.02, d / 2 - 0.002), (x + r * 0.02, y + r * 0.02, d / 2 - 0.001),
                              DARK, "mark"))
    parts += [box_span((-r * 0.02, cy, d / 2 - 0.002), (r * 0.02, cy + r * 0.6, d / 2 - 0.0005), DARK, "minute_hand"),
              box_span((0, cy - r * 0.02, d / 2 - 0.0015), (r * 0.42, cy + r * 0.02, d / 2), DARK, "hour_hand")]
    return parts, []


@generator("whiteboard", keys=())
def whiteboard(w, h, d, s: Style):
    """Whiteboard: aluminium frame, white board, a pen tray at the bottom."""
    bar = 0.02
    parts = frame_bars(w, h, -d / 2, d / 2 - 0.02, bar, METAL)
    board = (248, 248, 248, 255) if s.category == "whiteboard" else s.color("light")
    parts += [box_span((-w / 2 + bar, bar, -d / 2), (w / 2 - bar, h - bar, d / 2 - 0.025), board, "board"),
              box_span((-w * 0.3, bar * 0.5, d / 2 - 0.02), (w * 0.3, bar * 1.5, d / 2), METAL, "tray")]
    return parts, []


@generator("sconce", keys=())
def sconce(w, h, d, s: Style):
    """Wall sconce: back plate, arm and an up-light shade."""
    c = s.color("metal")
    r = min(w, d) / 2
    parts = [box_span((-w * 0.15, h * 0.1, -d / 2), (w * 0.15, h * 0.5, -d / 2 + 0.015), c, "back_plate"),
             rod((0, h * 0.3, -d / 2 + 0.015), (0, h * 0.45, 0.0), 0.01, c, "arm", 8),
             ellipsoid((0.025, 0.035, 0.025), (0, h * 0.58, 0.0), BULB, "bulb"),
             frustum(r * 0.5, r, h * 0.5, (0, h * 0.5, 0.0), s.accent("light"), "shade", 24)]
    return parts, []


@generator("curtain", keys=())
def curtain(w, h, d, s: Style):
    """Curtains: a rod and two gathered panels of pleats."""
    c = s.color("fabric")
    parts = [rod((-w / 2, h - 0.02, 0), (w / 2, h - 0.02, 0), 0.015, METAL, "rod", 10)]
    n = max(6, int(w / 0.12))
    for k in range(n):
        x = -w / 2 + (k + 0.5) * w / n
        if abs(x) < w * 0.15:
            continue
        parts.append(cylinder(w / n * 0.6, h - 0.05, (x, 0, 0), c, "pleat", 10, (1.0, d / (w / n * 1.2))))
    return parts, []


@generator("coat_hook", keys=())
def coat_hook(w, h, d, s: Style):
    """Wall hook rail: a board with a row of hooks."""
    c = s.color("wood")
    parts = [box_span((-w / 2, 0, -d / 2), (w / 2, h, -d / 2 + 0.02), c, "board")]
    n = max(2, int(w / 0.12))
    for k in range(n):
        x = -w / 2 + (k + 0.5) * w / n
        parts.append(rod((x, h * 0.5, -d / 2 + 0.02), (x, h * 0.7, d / 2 - 0.01), 0.008, METAL, "hook", 8))
    return parts, []


# --- ceiling objects (top at y = h touches the ceiling) -------------------------------


@generator("ceiling_lamp", keys=())
def ceiling_lamp(w, h, d, s: Style):
    """Flush-mount ceiling light: a canopy disc and a frosted dome."""
    r = min(w, d) / 2
    parts = [cylinder(r * 0.35, 0.02, (0, h - 0.02, 0), s.color("metal"), "canopy", 32),
             lathe([(0, 0), (r * 0.6, 0.01), (r * 0.95, (h - 0.02) * 0.6), (r, h - 0.02), (0, h - 0.02)], (0, 0, 0),
                   (245, 245, 235, 255), "diffuser", 48)]
    return parts, []


@generator("pendant_light", keys=())
def pendant_light(w, h, d, s: Style):
    """Pendant: ceiling canopy, a cord and a cone shade over a bulb."""
    r = min(w, d) / 2
    shade_h = min(0.25, h * 0.45)
    parts = [cylinder(0.05, 0.02, (0, h - 0.02, 0), METAL, "canopy", 24),
             cylinder(0.004, h - 0.02 - shade_h, (0, shade_h, 0), DARK, "cord", 8),
             frustum(r, r * 0.2, shade_h, (0, 0, 0), s.color("metal"), "shade", 32),
             ellipsoid((0.04, 0.05, 0.04), (0, 0.05, 0), BULB, "bulb")]
    return parts, []


@generator("chandelier", keys=())
def chandelier(w, h, d, s: Style):
    """Chandelier: canopy, chain, a central body and a ring of arms carrying candle bulbs."""
    c = s.color("metal") if s.get("color") else (190, 160, 80, 255)
    r = min(w, d) / 2
    arm_y = h * 0.3
    parts = [cylinder(0.06, 0.02, (0, h - 0.02, 0), c, "canopy", 24),
             cylinder(0.008, h * 0.5, (0, h * 0.48, 0), c, "chain", 8),
             lathe([(0, 0), (0.04, 0.02), (0.07, arm_y), (0.03, h * 0.5), (0, h * 0.5)], (0, 0, 0), c, "body", 24)]
    n = 6
    for k in range(n):
        a = 2 * np.pi * k / n
        x, z = (r - 0.04) * np.cos(a), (r - 0.04) * np.sin(a)
        parts += [rod((0, arm_y, 0), (x, arm_y, z), 0.008, c, "arm", 8),
                  cylinder(0.03, 0.02, (x, arm_y, z), c, "cup", 12),
                  cylinder(0.01, 0.08, (x, arm_y + 0.02, z), WHITE, "candle", 8),
                  ellipsoid((0.012, 0.025, 0.012), (x, arm_y + 0.125, z), BULB, "flame", 1)]
    return parts, []


@generator("ceiling_fan", keys=())
def ceiling_fan(w, h, d, s: Style):
    """Ceiling fan: canopy, downrod, motor housing with a light and five blades."""
    c = s.color("wood")
    r = min(w, d) / 2
    hub_y = h * 0.3
    parts = [cylinder(0.07, 0.03, (0, h - 0.03, 0), METAL, "canopy", 24),
             cylinder(0.012, h - 0.03 - hub_y, (0, hub_y, 0), METAL, "downrod", 8),
             cylinder(0.12, 0.08, (0, hub_y - 0.04, 0), METAL, "motor", 32),
             ellipsoid((0.08, 0.04, 0.08), (0, 0.04, 0), (245, 245, 235, 255), "light")]
    for k in range(5):
        a = 2 * np.pi * k / 5
        blade = box((r - 0.12, 0.01, 0.12), (0.12 + (r - 0.12) / 2, hub_y, 0), c, "blade")
        rotated(blade, np.degrees(a), (0, 1, 0), (0, 0, 0))
        parts.append(blade)
    return parts, []



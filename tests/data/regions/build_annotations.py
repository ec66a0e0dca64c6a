"""Build ``annotations.json`` and ``previews/*.png`` from the hand-made selection spec below.

Each entry was decided by a person looking at the inspection listing and renders of
``benchmarks/regions_inspect.py`` (raw upward / downward face groups, no extractor code) and at
the previews this script draws. For every support surface the annotator chose:

* ``y``: the height of its top face (metres), and a ``window`` ``[x0, x1, z0, z1]`` that contains
  it; the faces are the upward faces (``n_y > 0.95``) whose centroids are within ``ytol`` (3 mm)
  of ``y`` and inside the window. Alternatively an explicit ``polygon``.
* optionally ``clip`` (a window the surface is cut to: the part of a shelf inside a back wall),
  ``cut`` (windows taken out) and ``cut_parts`` (take out the footprint of every separate part
  resting on the surface, which the annotator judged to be objects on it: books);
* ``clearance``: measured by hand as the distance to the underside of the next geometry above the
  surface (from the listing), or ``"top"``.

and, for every candidate a person could mistake for a surface but that the rule rejects, an
entry in ``rejected``: ``y``, ``window`` and the reason (``narrow``, ``low_step``, ``fragment``,
``seen_through_gap``, ``covered``, ``object_on_surface``).

The polygons follow the rule of README.md, implemented here on its own (shapely only, no
extractor code): faces unioned, minus cuts, gaps of at most 2 cm closed (a disk closing) where
the annotator did not say ``"merge": false``, then the size rule (a 15 cm square fits: an
opening by 7.5 cm with mitred joins; at least 100 cm²). Run from the repository root:

    PYTHONPATH=src python tests/data/regions/build_annotations.py [--no-previews]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import shapely
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

HERE = Path(__file__).resolve().parent
ASSETS = HERE.parents[2] / ".." / "shared" / "assets_external"
PREVIEWS = HERE / "previews"
K = "kenney_furniture_pack_1_0/models/"
Q = "quaternius_furniture/models/"
P = "robotlocomotion_models/tutorials_polyhaven/"
BIG = [-9.0, 9.0, -9.0, 9.0]

MIN_WIDTH = 0.15  # m: a 15 cm square must fit (README)
MIN_AREA = 0.01  # m²
GAP = 0.02  # m: gaps up to 2 cm between coplanar pieces are closed
MIN_FACE_COVER = 0.9  # a merged surface is at least 90 % faces


def W(x, z):  # symmetric window
    return [-x, x, -z, z]


def rect(x0, x1, z0, z1):
    return [[x0, z0], [x1, z0], [x1, z1], [x0, z1]]


SPEC = [
    # --- multi-level shelves (bottom shelves from 5 cm, top ones up to 2.45 m) --------------------------
    {"file": K + "bookcaseOpen.glb", "kind": "open bookcase, 4 boards, no back",
     "regions": [{"y": 0.26, "window": W(0.37, 0.22), "clearance": 0.42},
                 {"y": 0.74, "window": W(0.37, 0.22), "clearance": 0.42},
                 {"y": 1.22, "window": W(0.37, 0.22), "clearance": 0.42},
                 {"y": 1.70, "window": W(0.37, 0.22), "clearance": "top"}]},
    {"file": K + "bookcaseOpenLow.glb", "kind": "low open bookcase, 2 boards",
     "regions": [{"y": 0.26, "window": W(0.37, 0.22), "clearance": 0.42},
                 {"y": 0.74, "window": W(0.37, 0.22), "clearance": "top"}]},
    {"file": K + "bookcaseClosed.glb", "kind": "bookcase with sides and back, open front",
     "regions": [{"y": 0.26, "window": W(0.37, 0.22), "clearance": 0.42},
                 {"y": 0.74, "window": W(0.37, 0.22), "clearance": 0.42},
                 {"y": 1.22, "window": W(0.37, 0.22), "clearance": 0.42},
                 {"y": 1.70, "window": BIG, "clearance": "top"}]},
    {"file": K + "bookcaseClosedWide.glb", "kind": "wide bookcase with sides and back, bottom shelf at 14 cm",
     "regions": [{"y": 0.14, "window": W(0.77, 0.22), "clearance": 0.42},
                 {"y": 0.62, "window": W(0.77, 0.22), "clearance": 0.42},
                 {"y": 1.10, "window": W(0.77, 0.22), "clearance": 0.42},
                 {"y": 1.58, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2017/BookCase.glb", "kind": "open bookcase, 5 shelves, raised side posts with 12 cm caps",
     "regions": [{"y": 0.162, "window": W(0.26, 0.2), "clearance": 0.223},
                 {"y": 0.443, "window": W(0.26, 0.2), "clearance": 0.174},
                 {"y": 0.675, "window": W(0.26, 0.2), "clearance": 0.175},
                 {"y": 0.908, "window": W(0.26, 0.2), "clearance": 0.174},
                 {"y": 1.140, "window": W(0.26, 0.2), "clearance": 0.197},
                 {"y": 1.495, "window": W(0.26, 0.23), "clearance": "top"}],
     "rejected": [{"y": 1.533, "window": [-0.38, -0.25, -0.23, 0.23], "reason": "narrow", "note": "post cap"},
                  {"y": 1.533, "window": [0.25, 0.38, -0.23, 0.23], "reason": "narrow", "note": "post cap"}]},
    {"file": Q + "2017/BookCaseBooks.glb",
     "kind": "the same bookcase with books standing and lying on its shelves (separate parts)",
     "regions": [{"y": 0.162, "window": W(0.26, 0.2), "cut_parts": True, "clearance": 0.223},
                 {"y": 0.443, "window": W(0.26, 0.2), "cut_parts": True, "clearance": 0.174},
                 {"y": 0.675, "window": W(0.26, 0.2), "cut_parts": True, "clearance": 0.175},
                 {"y": 0.908, "window": W(0.26, 0.2), "cut_parts": True, "clearance": 0.174},
                 {"y": 1.140, "window": W(0.26, 0.2), "cut_parts": True, "clearance": 0.197},
                 {"y": 1.495, "window": W(0.26, 0.23), "clearance": "top"}],
     "rejected": [{"y": 0.195, "window": [-0.24, -0.10, 0.02, 0.14], "reason": "object_on_surface",
                   "note": "top of a book lying flat"},
                  {"y": 0.225, "window": [-0.24, -0.10, 0.02, 0.14], "reason": "object_on_surface",
                   "note": "top of the book on it"},
                  {"y": 0.706, "window": [0.09, 0.23, 0.02, 0.14], "reason": "object_on_surface",
                   "note": "top of a book lying flat"},
                  {"y": 1.533, "window": [-0.38, -0.25, -0.23, 0.23], "reason": "narrow", "note": "post cap"}]},
    {"file": P + "wooden_bookshelf_worn_1k.gltf", "kind": "real-scale open bookshelf, 6 shelves (the lowest at 11 cm) + top",
     "regions": [{"y": 0.108, "window": W(0.61, 0.28), "clearance": 0.240},
                 {"y": 0.392, "window": W(0.61, 0.28), "clearance": 0.236},
                 {"y": 0.672, "window": W(0.61, 0.28), "clearance": 0.244},
                 {"y": 0.960, "window": W(0.61, 0.28), "clearance": 0.273},
                 {"y": 1.277, "window": W(0.61, 0.28), "clearance": 0.342},
                 {"y": 1.663, "window": W(0.61, 0.28), "clearance": 0.353},
                 {"y": 2.063, "window": BIG, "clearance": "top"}]},
    {"file": K + "kitchenCabinetUpperCorner.glb", "kind": "open quarter-round corner wall shelf (bottom board 5 cm up)",
     "regions": [{"y": 0.054, "window": BIG, "clearance": 0.336},
                 {"y": 0.444, "window": BIG, "clearance": 0.282},
                 {"y": 0.780, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2019/Bookcase.glb",
     "kind": "bookcase: closed lower cabinet, open upper shelves (their back 9 cm is inside the back wall "
             "at z = -0.046), crown with 13 cm corner blocks",
     "regions": [{"y": 1.004, "window": W(0.6, 0.25), "clearance": 0.245},
                 {"y": 1.280, "window": W(0.6, 0.25), "clip": [-9, 9, -0.046, 9], "clearance": 0.345},
                 {"y": 1.656, "window": W(0.6, 0.25), "clip": [-9, 9, -0.046, 9], "clearance": 0.345},
                 {"y": 2.033, "window": W(0.6, 0.25), "clip": [-9, 9, -0.046, 9], "clearance": 0.238},
                 {"y": 2.389, "window": W(0.62, 0.25), "clearance": "top"}],
     "rejected": [{"y": 2.481, "window": [-0.70, -0.55, -0.26, -0.11], "reason": "narrow", "note": "crown corner block"},
                  {"y": 2.481, "window": [0.55, 0.70, 0.11, 0.26], "reason": "narrow", "note": "crown corner block"},
                  {"y": 0.172, "window": [-0.54, 0.54, -0.18, 0.19], "reason": "covered",
                   "note": "inside the closed lower cabinet"}]},
    {"file": Q + "2019/Bookcase_Books.glb",
     "kind": "the same bookcase full of books (separate parts): no shelf keeps a 15 cm free spot",
     "regions": [{"y": 1.280, "window": W(0.6, 0.25), "clip": [-9, 9, -0.046, 9], "cut_parts": True,
                  "clearance": 0.345},
                 {"y": 1.656, "window": W(0.6, 0.25), "clip": [-9, 9, -0.046, 9], "cut_parts": True,
                  "clearance": 0.345},
                 {"y": 2.033, "window": W(0.6, 0.25), "clip": [-9, 9, -0.046, 9], "cut_parts": True,
                  "clearance": 0.238},
                 {"y": 2.389, "window": W(0.62, 0.25), "clearance": "top"}],
     "rejected": [{"y": 1.787, "window": [-0.53, -0.30, -0.03, 0.14], "reason": "object_on_surface",
                   "note": "top of a pile of books lying flat"},
                  {"y": 1.074, "window": [-0.21, 0.06, -0.05, 0.12], "reason": "object_on_surface",
                   "note": "top of a pile of books lying flat"},
                  {"y": 2.149, "window": [-0.18, 0.0, -0.04, 0.10], "reason": "object_on_surface",
                   "note": "top of a pile of books lying flat"},
                  {"y": 2.481, "window": [-0.70, -0.55, -0.26, -0.11], "reason": "narrow",
                   "note": "crown corner block"}]},
    # --- hutch --------------------------------------------------------------------------------------------
    {"file": P + "painted_wooden_cabinet_02_1k.gltf",
     "kind": "hutch: closed lower cabinet + drawer, counter 1.166 m, open upper shelves at the back",
     "regions": [{"y": 1.166, "polygon": rect(-0.466, 0.466, -0.289, -0.005), "clearance": 0.392},
                 {"y": 1.166, "polygon": [[-0.466, -0.005], [0.466, -0.005], [0.466, 0.061], [0.498, 0.061],
                                          [0.498, 0.322], [-0.498, 0.322], [-0.498, 0.061], [-0.466, 0.061]],
                  "clearance": "top"},
                 {"y": 1.579, "window": [-0.47, 0.47, -0.3, 0.0], "clearance": 0.293},
                 {"y": 1.893, "window": [-0.47, 0.47, -0.3, 0.0], "clearance": 0.274},
                 {"y": 2.188, "window": [-0.47, 0.47, -0.3, 0.0], "clearance": 0.243},
                 {"y": 2.452, "window": BIG, "clearance": "top"}]},
    # --- TV stands ----------------------------------------------------------------------------------------
    {"file": K + "cabinetTelevision.glb", "kind": "open TV stand, two tiers (the lower at 16 cm) + top",
     "regions": [{"y": 0.16, "window": W(0.73, 0.26), "clearance": 0.17},
                 {"y": 0.37, "window": W(0.73, 0.26), "clearance": 0.17},
                 {"y": 0.62, "window": BIG, "clearance": "top"}]},
    {"file": K + "cabinetTelevisionDoors.glb", "kind": "TV stand with doors: only the top is reachable",
     "regions": [{"y": 0.62, "window": BIG, "clearance": "top"}]},
    # --- cabinets with doors / drawers -------------------------------------------------------------------
    {"file": K + "bookcaseClosedDoors.glb", "kind": "bookcase with closed doors",
     "regions": [{"y": 1.70, "window": BIG, "clearance": "top"}]},
    {"file": P + "painted_wooden_cabinet_1k.gltf", "kind": "sideboard with doors and drawers",
     "regions": [{"y": 1.181, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2019/NightStand.glb", "kind": "two-drawer nightstand",
     "regions": [{"y": 0.381, "window": BIG, "clearance": "top"}]},
    {"file": K + "desk.glb", "kind": "desk with a drawer block",
     "regions": [{"y": 0.769, "window": BIG, "clearance": "top"}]},
    {"file": K + "kitchenCabinet.glb", "kind": "kitchen base cabinet: closed shelves, counter, 6 cm backsplash cap",
     "regions": [{"y": 0.84, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.90, "window": [-0.44, 0.44, -0.46, -0.38], "reason": "narrow", "note": "backsplash cap"},
                  {"y": 0.646, "window": [0.12, 0.29, 0.40, 0.44], "reason": "fragment", "note": "door handle"},
                  {"y": 0.475, "window": [-0.38, 0.38, -0.36, 0.38], "reason": "covered",
                   "note": "shelf behind the door"}]},
    # --- tables with stretchers / rails / pedestals / planks ----------------------------------------------
    {"file": K + "tableCross.glb", "kind": "trestle table with a 10 cm stretcher",
     "regions": [{"y": 0.695, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.334, "window": [-0.66, 0.66, -0.06, 0.06], "reason": "narrow", "note": "stretcher"}]},
    {"file": K + "table.glb", "kind": "table with a 10 cm stretcher between the end rails at 19 cm",
     "regions": [{"y": 0.653, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.194, "window": [-0.8, 0.8, -0.06, 0.06], "reason": "narrow", "note": "stretcher"}]},
    {"file": K + "tableCoffee.glb", "kind": "coffee table with a frame of 8 cm lower rails between the legs",
     "regions": [{"y": 0.46, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.14, "window": [-0.59, 0.59, -0.41, -0.31], "reason": "narrow", "note": "rail"},
                  {"y": 0.14, "window": [-0.67, -0.57, -0.33, 0.33], "reason": "narrow", "note": "rail"}]},
    {"file": Q + "2017/CoffeeTable2.glb", "kind": "coffee table with a 6 cm low frame at 5.5 cm",
     "regions": [{"y": 0.335, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.055, "window": [-0.42, 0.42, -0.27, -0.19], "reason": "narrow", "note": "frame rail"}]},
    {"file": K + "sideTable.glb", "kind": "side table, 4 cm rails",
     "regions": [{"y": 0.769, "window": BIG, "clearance": "top"}]},
    {"file": P + "wooden_table_02_1k.gltf", "kind": "real-scale table, apron only",
     "regions": [{"y": 0.799, "window": BIG, "clearance": "top"}]},
    {"file": K + "tableRound.glb", "kind": "round pedestal table: a base ring at 10 cm and a hub at 14 cm",
     "regions": [{"y": 0.733, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.10, "window": W(0.21, 0.21), "reason": "narrow", "note": "pedestal base ring"}]},
    {"file": Q + "2019/Table.glb",
     "kind": "plank table: six 15.6 cm planks with 0.8-2.5 cm gaps inside a 6 cm frame with 13 cm corner "
             "blocks, a board under the planks, trestle feet joined by a 17 cm stretcher at 7 cm",
     "regions": [{"y": 0.603, "window": [-0.461, 0.461, -0.971, 0.971], "clearance": "top"}],
     "rejected": [{"y": 0.071, "window": [-0.09, 0.09, -0.78, 0.78], "reason": "low_step", "note": "trestle stretcher"},
                  {"y": 0.074, "window": [-0.41, -0.25, -0.9, -0.75], "reason": "narrow", "note": "foot step"},
                  {"y": 0.585, "window": [-0.34, -0.32, -0.4, 0.4], "reason": "seen_through_gap",
                   "note": "board seen between the planks"},
                  {"y": 0.609, "window": [-0.53, -0.465, -0.9, 0.9], "reason": "narrow", "note": "frame rail"},
                  {"y": 0.618, "window": [0.39, 0.54, 0.9, 1.05], "reason": "narrow", "note": "frame corner block"}]},
    {"file": Q + "2019/Table2.glb", "kind": "table on two pedestals with stepped 12 cm feet, a 10 cm ring frame",
     "regions": [{"y": 0.603, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.068, "window": [-0.06, 0.06, -0.76, 0.76], "reason": "narrow", "note": "stretcher"},
                  {"y": 0.106, "window": [-0.27, -0.05, -0.9, -0.75], "reason": "narrow", "note": "foot step"},
                  {"y": 0.610, "window": [-0.54, 0.54, -1.05, -0.96], "reason": "narrow", "note": "frame"}]},
    # --- stools, benches, chairs ---------------------------------------------------------------------------
    {"file": K + "stoolBar.glb", "kind": "bar stool, 4 cm foot ring",
     "regions": [{"y": 0.87, "window": BIG, "clearance": "top"}]},
    {"file": P + "painted_wooden_stool_1k.gltf", "kind": "stool with 2.6 cm rungs",
     "regions": [{"y": 0.578, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2017/Stool.glb", "kind": "stool with an 8 cm footrest frame",
     "regions": [{"y": 0.546, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.266, "window": [-0.16, -0.06, -0.08, 0.08], "reason": "narrow", "note": "footrest"}]},
    {"file": K + "benchCushionLow.glb", "kind": "cushioned bench with an H stretcher (8 cm bars)",
     "regions": [{"y": 0.40, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.14, "window": [-0.41, 0.41, -0.13, 0.13], "reason": "narrow", "note": "H stretcher"}]},
    {"file": K + "chair.glb", "kind": "chair with an H stretcher, a 4 cm back rail and an 8 cm backrest top",
     "regions": [{"y": 0.48, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.14, "window": [-0.21, 0.21, -0.13, 0.13], "reason": "narrow", "note": "H stretcher"},
                  {"y": 0.94, "window": [-0.21, 0.21, -0.21, -0.11], "reason": "narrow", "note": "backrest top"}]},
    {"file": Q + "2017/Chair.glb", "kind": "chair with a 6 cm backrest top",
     "regions": [{"y": 0.380, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.991, "window": [-0.16, 0.16, -0.22, -0.15], "reason": "narrow", "note": "backrest top"}]},
    {"file": K + "chairDesk.glb", "kind": "office chair: star base near the floor, 6.5 cm armrests, 9 cm backrest top",
     "regions": [{"y": 0.467, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.495, "window": [-0.34, -0.26, -0.23, 0.17], "reason": "narrow", "note": "armrest"},
                  {"y": 1.215, "window": [-0.2, 0.2, -0.32, -0.22], "reason": "narrow", "note": "backrest top"}]},
    {"file": Q + "2019/Sofa2.glb", "kind": "three-seat sofa: slightly domed cushions, 10 cm backrest tops, 13 cm arm tops",
     "regions": [{"y": 0.572, "window": [-0.42, 0.40, -0.26, 0.52], "ytol": 0.03, "clearance": "top"},
                 {"y": 0.572, "window": [-1.28, -0.50, -0.26, 0.55], "ytol": 0.03, "clearance": "top"},
                 {"y": 0.572, "window": [0.50, 1.28, -0.26, 0.55], "ytol": 0.03, "clearance": "top"}],
     "rejected": [{"y": 1.069, "window": [-1.24, -0.47, -0.44, -0.31], "reason": "narrow", "note": "backrest top"},
                  {"y": 0.811, "window": [-1.45, -1.24, 0.11, 0.27], "reason": "narrow", "note": "arm top"}]},
    {"file": K + "bench.glb", "heldout": True, "kind": "bench with backrest (8 cm top) and an 8 cm stretcher",
     "regions": [{"y": 0.48, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.14, "window": [-0.41, 0.41, -0.13, 0.13], "reason": "narrow", "note": "stretcher"},
                  {"y": 0.94, "window": [-0.41, 0.41, -0.21, -0.11], "reason": "narrow", "note": "backrest top"}]},
    # --- held out: annotated from the listing before the extractor was ever run on them ----------------
    {"file": K + "kitchenCabinetUpper.glb", "heldout": True, "kind": "wall cabinet with a door",
     "regions": [{"y": 0.78, "window": BIG, "clearance": "top"}]},
    {"file": K + "bathroomCabinet.glb", "heldout": True, "kind": "bathroom wall cabinet with a door",
     "regions": [{"y": 0.78, "window": BIG, "clearance": "top"}]},
    {"file": K + "cabinetBedDrawerTable.glb", "heldout": True, "kind": "nightstand with a drawer",
     "regions": [{"y": 0.526, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2017/Table.glb", "heldout": True, "kind": "table with an apron",
     "regions": [{"y": 0.623, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2019/Desk.glb", "heldout": True, "kind": "desk with two drawer pedestals",
     "regions": [{"y": 0.689, "window": BIG, "clearance": "top"}]},
    {"file": K + "kitchenBar.glb", "heldout": True, "kind": "kitchen bar counter",
     "regions": [{"y": 0.84, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2017/Closet2.glb", "heldout": True, "kind": "chest of drawers, top inside a 2.4 cm rim",
     "regions": [{"y": 0.945, "window": BIG, "clearance": "top"}],
     "rejected": [{"y": 0.273, "window": [0.17, 0.31, 0.18, 0.22], "reason": "fragment", "note": "drawer handle"}]},
    {"file": Q + "2019/ShortCloset.glb", "heldout": True,
     "kind": "wardrobe: drawers, closed doors, top inside a 3 cm crown",
     "regions": [{"y": 1.580, "window": BIG, "clearance": "top"}]},
]


def _parts(g) -> list[shapely.Polygon]:
    if g.is_empty:
        return []
    if isinstance(g, shapely.Polygon):
        return [g]
    return [q for sub in getattr(g, "geoms", []) for q in _parts(sub)]


def _is_rect(p: shapely.Polygon) -> bool:
    return not p.interiors and p.area >= (1 - 1e-9) * p.minimum_rotated_rectangle.area


def usable(p: shapely.Polygon) -> list[shapely.Polygon]:
    """The rule's size test: the parts a 15 cm square reaches, of at least 100 cm²."""
    if _is_rect(p):
        c = np.asarray(p.minimum_rotated_rectangle.exterior.coords)
        ok = min(np.linalg.norm(c[1] - c[0]), np.linalg.norm(c[2] - c[1])) >= MIN_WIDTH - 1e-9
        return [p] if ok and p.area >= MIN_AREA else []
    r = MIN_WIDTH / 2
    inner = p.buffer(-r, join_style="mitre")
    if inner.is_empty:
        return []
    return [q for q in _parts(inner.buffer(r, join_style="mitre").intersection(p)) if q.area >= MIN_AREA]


def _components(mesh) -> np.ndarray:
    n = len(mesh.faces)
    adj = mesh.face_adjacency
    return connected_components(coo_matrix((np.ones(len(adj)), (adj[:, 0], adj[:, 1])), shape=(n, n)),
                                directed=False)[1]


def resting_parts(mesh, y: float, window) -> shapely.Geometry:
    """Footprints (convex hulls in XZ) of the separate parts whose bottom is within 1 cm of ``y`` and
    whose centre lies in ``window`` (the annotator's objects on a surface)."""
    comp = _components(mesh)
    x0, x1, z0, z1 = window
    feet = []
    for c in np.unique(comp):
        v = mesh.vertices[np.unique(mesh.faces[comp == c])]
        lo, hi = v.min(axis=0), v.max(axis=0)
        cx, cz = (lo[0] + hi[0]) / 2, (lo[2] + hi[2]) / 2
        if abs(lo[1] - y) <= 0.01 and hi[1] > y + 0.01 and x0 <= cx <= x1 and z0 <= cz <= z1:
            feet.append(shapely.MultiPoint(v[:, [0, 2]]).convex_hull)
    return shapely.union_all(feet) if feet else shapely.Polygon()


def outline(mesh, r) -> tuple[list[shapely.Polygon], shapely.Geometry]:
    """The annotated surface of one region spec: its polygons (before the size rule) and its faces."""
    if "polygon" in r:
        faces = shapely.Polygon(r["polygon"])
    else:
        n, c = mesh.face_normals, mesh.triangles_center
        x0, x1, z0, z1 = r["window"]
        sel = np.flatnonzero((n[:, 1] > 0.95) & (np.abs(c[:, 1] - r["y"]) < r.get("ytol", 0.003))
                             & (c[:, 0] >= x0) & (c[:, 0] <= x1) & (c[:, 2] >= z0) & (c[:, 2] <= z1))
        if len(sel) == 0:
            raise SystemExit(f"no upward faces at y={r['y']} in {r['window']}")
        faces = shapely.union_all(shapely.polygons(mesh.triangles[sel][:, :, [0, 2]]))
    g = faces
    if "clip" in r:
        x0, x1, z0, z1 = r["clip"]
        g = g.intersection(shapely.box(x0, z0, x1, z1))
    for x0, x1, z0, z1 in r.get("cut", []):
        g = g.difference(shapely.box(x0, z0, x1, z1))
    if r.get("cut_parts"):
        g = g.difference(resting_parts(mesh, r["y"], r.get("window", BIG)))
    if r.get("merge", True):  # gaps between pieces (not what was cut, not the corners a closing rounds)
        edge = shapely.union_all([q.boundary for q in _parts(g)]).buffer(1e-6)
        fill = [q for q in _parts(g.buffer(GAP / 2).buffer(-GAP / 2).difference(faces))
                if q.area > 1e-8 and q.boundary.intersection(edge).length >= 0.75 * q.length]
        g = shapely.union_all([g, *fill])
    return [q.simplify(1e-4) for q in _parts(g) if q.area >= 1e-4], faces


def build(e: dict, mesh) -> tuple[list[dict], list[str]]:
    regs, notes = [], []
    for r in e["regions"]:
        polys, faces = outline(mesh, r)
        for p in polys:
            kept = []
            for q in usable(p):
                if q.intersection(faces).area < MIN_FACE_COVER * q.area:  # a merge across air: faces alone
                    kept += [u for piece in _parts(q.intersection(faces)) for u in usable(piece)]
                else:
                    kept.append(q)
            if not kept:
                notes.append(f"  rule drop: {e['file']} y={r['y']} area {p.area:.4f} m2")
            for q in kept:
                q = shapely.geometry.polygon.orient(q, 1.0)
                regs.append({"height": r["y"],
                             "polygon": [[round(x, 4), round(z, 4)] for x, z in q.exterior.coords[:-1]],
                             "holes": [[[round(x, 4), round(z, 4)] for x, z in h.coords[:-1]] for h in q.interiors],
                             "clearance": 0.5 if r["clearance"] == "top" else r["clearance"],
                             "is_top": r["clearance"] == "top", "area": round(q.area, 5)})
    return regs, notes


def preview(mesh, obj: dict, path: Path) -> None:
    """A 3/4 view of the mesh (upward faces tinted) and a top view of the annotation: regions in
    colour with their heights, rejected candidates as grey windows labelled with the reason."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import Polygon as MPoly
    from matplotlib.patches import Rectangle

    fig, (a3, at) = plt.subplots(1, 2, figsize=(8.0, 3.4))
    t = mesh.triangles
    az, el = np.radians(-35), np.radians(25)
    r1 = np.array([[np.cos(az), 0, np.sin(az)], [0, 1, 0], [-np.sin(az), 0, np.cos(az)]])
    r2 = np.array([[1, 0, 0], [0, np.cos(el), -np.sin(el)], [0, np.sin(el), np.cos(el)]])
    q = t.reshape(-1, 3) @ r1.T @ r2.T
    q = q.reshape(-1, 3, 3)
    order = np.argsort(q[:, :, 2].mean(axis=1))
    n = mesh.face_normals[order]
    shade = 0.35 + 0.55 * np.abs(n @ np.array([0.3, 0.8, 0.5]) / np.linalg.norm([0.3, 0.8, 0.5]))
    cols = np.column_stack([shade, shade, shade, np.ones(len(shade))])
    up = np.abs(n[:, 1]) > 0.95  # files are not always wound outward
    cols[up, :3] = np.column_stack([shade[up] * 0.95, shade[up] * 0.8, shade[up] * 0.55])
    a3.add_collection(PolyCollection(q[order][:, :, :2], facecolors=cols, edgecolors=(0, 0, 0, 0.15), linewidths=0.2))
    a3.autoscale()
    a3.set_aspect("equal")
    a3.set_axis_off()
    at.add_collection(PolyCollection(t[:, :, [0, 2]], facecolors="0.9", edgecolors="none"))
    cmap = plt.get_cmap("tab10")
    for k, r in enumerate(obj["regions"]):
        at.add_patch(MPoly(r["polygon"], closed=True, facecolor=cmap(k % 10), alpha=0.55, edgecolor="k", lw=0.6))
        c = np.mean(r["polygon"], axis=0)
        at.text(c[0], c[1], f"{r['height']:.2f}", fontsize=6, ha="center", va="center")
    for rj in obj.get("rejected", []):
        x0, x1, z0, z1 = rj["window"]
        at.add_patch(Rectangle((x0, z0), x1 - x0, z1 - z0, facecolor="0.5", alpha=0.5, hatch="///", edgecolor="0.2",
                               lw=0.5))
        at.text((x0 + x1) / 2, (z0 + z1) / 2, f"{rj['reason']}\n{rj['y']:.2f}", fontsize=5, ha="center",
                va="center")
    (x0, _, z0), (x1, _, z1) = mesh.bounds
    pad = 0.05 * max(x1 - x0, z1 - z0)
    at.set_xlim(x0 - pad, x1 + pad)
    at.set_ylim(z1 + pad, z0 - pad)
    at.set_aspect("equal")
    at.tick_params(labelsize=6)
    at.set_title("top view (+x right, +z down): regions, rejected (grey)", fontsize=7)
    fig.suptitle(f"{obj['file'].split('/')[-1]}: {obj['kind']}"[:110], fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=70)
    plt.close(fig)


def main() -> None:
    from hsm.regions.loading import load_mesh_file  # file loading only (scene flattening)

    previews = "--no-previews" not in sys.argv
    PREVIEWS.mkdir(exist_ok=True)
    objects = []
    for e in SPEC:
        mesh = load_mesh_file(ASSETS / e["file"])
        regs, notes = build(e, mesh)
        for line in notes:
            print(line)
        obj = {"file": e["file"], "kind": e["kind"], "heldout": bool(e.get("heldout")), "regions": regs,
               "rejected": [dict(r) for r in e.get("rejected", [])],
               "preview": "previews/" + e["file"].replace("/models/", "/").replace("/", "_").rsplit(".", 1)[0] + ".png"}
        objects.append(obj)
        if previews:
            preview(mesh, obj, HERE / obj["preview"])
        print(f"{e['file']:60s} {len(regs)} regions, {len(obj['rejected'])} rejected")
    reasons = sorted({r["reason"] for o in objects for r in o["rejected"]})
    print(f"{len(objects)} objects; rejected kinds: {', '.join(reasons)}")
    out = {"rule": "see README.md in this folder", "objects": objects}
    (HERE / "annotations.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()

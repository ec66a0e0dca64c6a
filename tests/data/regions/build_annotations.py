"""Build ``annotations.json`` from the hand-made selection spec below.

Each entry was decided by a person looking at the inspection listing and
renders of ``benchmarks/regions_inspect.py`` (raw upward / downward face
groups, no extractor code). For every support surface the annotator chose:

* ``y``: the height of its top face (metres), and a ``window`` ``[x0, x1, z0, z1]``
  that contains it; the polygon is the outline of the upward faces
  (``n_y > 0.95``) whose centroids are within 3 mm of ``y`` and inside the
  window, with seams under 1 cm closed. Several disjoint pieces give several
  regions. Alternatively an explicit ``polygon``.
* ``clearance``: measured by hand as the distance to the underside of the
  next geometry above the surface (from the listing), or ``"top"``.

See README.md for the annotation rule. Run from the repository root:

    PYTHONPATH=src python tests/data/regions/build_annotations.py
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import shapely

HERE = Path(__file__).resolve().parent
ASSETS = HERE.parents[2] / ".." / "shared" / "assets_external"
K = "kenney_furniture_pack_1_0/models/"
Q = "quaternius_furniture/models/"
P = "robotlocomotion_models/tutorials_polyhaven/"
BIG = [-9.0, 9.0, -9.0, 9.0]


def W(x, z):  # symmetric window
    return [-x, x, -z, z]


SPEC = [
    # --- multi-level shelves ------------------------------------------------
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
    {"file": K + "bookcaseClosedWide.glb", "kind": "wide bookcase with sides and back",
     "regions": [{"y": 0.14, "window": W(0.77, 0.22), "clearance": 0.42},
                 {"y": 0.62, "window": W(0.77, 0.22), "clearance": 0.42},
                 {"y": 1.10, "window": W(0.77, 0.22), "clearance": 0.42},
                 {"y": 1.58, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2017/BookCase.glb", "kind": "open bookcase, 5 shelves, thick sides (12 cm tops)",
     "regions": [{"y": 0.162, "window": W(0.26, 0.2), "clearance": 0.223},
                 {"y": 0.443, "window": W(0.26, 0.2), "clearance": 0.174},
                 {"y": 0.675, "window": W(0.26, 0.2), "clearance": 0.175},
                 {"y": 0.908, "window": W(0.26, 0.2), "clearance": 0.174},
                 {"y": 1.140, "window": W(0.26, 0.2), "clearance": 0.197},
                 {"y": 1.495, "window": W(0.26, 0.23), "clearance": "top"},
                 {"y": 1.533, "window": [-0.38, -0.25, -0.23, 0.23], "clearance": "top"},
                 {"y": 1.533, "window": [0.25, 0.38, -0.23, 0.23], "clearance": "top"}]},
    {"file": P + "wooden_bookshelf_worn_1k.gltf", "kind": "real-scale open bookshelf, 6 shelves + top",
     "regions": [{"y": 0.108, "window": W(0.61, 0.28), "clearance": 0.240},
                 {"y": 0.392, "window": W(0.61, 0.28), "clearance": 0.236},
                 {"y": 0.672, "window": W(0.61, 0.28), "clearance": 0.244},
                 {"y": 0.960, "window": W(0.61, 0.28), "clearance": 0.273},
                 {"y": 1.277, "window": W(0.61, 0.28), "clearance": 0.342},
                 {"y": 1.663, "window": W(0.61, 0.28), "clearance": 0.353},
                 {"y": 2.063, "window": BIG, "clearance": "top"}]},
    {"file": K + "kitchenCabinetUpperCorner.glb", "kind": "open quarter-round corner wall shelf",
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
                 {"y": 2.389, "window": W(0.62, 0.25), "clearance": "top"}]
                + [{"y": 2.481, "polygon": [[x0, z0], [x1, z0], [x1, z1], [x0, z1]], "clearance": "top"}
                   for x0, x1 in ((-0.691, -0.558), (0.558, 0.691)) for z0, z1 in ((-0.249, -0.117), (0.117, 0.249))]},
    # --- hutch --------------------------------------------------------------
    {"file": P + "painted_wooden_cabinet_02_1k.gltf",
     "kind": "hutch: closed lower cabinet + drawer, counter 1.166 m, open upper shelves at the back",
     "regions": [{"y": 1.166, "polygon": [[-0.466, -0.289], [0.466, -0.289], [0.466, -0.005], [-0.466, -0.005]],
                  "clearance": 0.392},
                 {"y": 1.166, "polygon": [[-0.466, -0.005], [0.466, -0.005], [0.466, 0.061], [0.498, 0.061],
                                          [0.498, 0.322], [-0.498, 0.322], [-0.498, 0.061], [-0.466, 0.061]],
                  "clearance": "top"},
                 {"y": 1.579, "window": [-0.47, 0.47, -0.3, 0.0], "clearance": 0.293},
                 {"y": 1.893, "window": [-0.47, 0.47, -0.3, 0.0], "clearance": 0.274},
                 {"y": 2.188, "window": [-0.47, 0.47, -0.3, 0.0], "clearance": 0.243},
                 {"y": 2.452, "window": BIG, "clearance": "top"}]},
    # --- TV stands ----------------------------------------------------------
    {"file": K + "cabinetTelevision.glb", "kind": "open TV stand, two tiers + top",
     "regions": [{"y": 0.16, "window": W(0.73, 0.26), "clearance": 0.17},
                 {"y": 0.37, "window": W(0.73, 0.26), "clearance": 0.17},
                 {"y": 0.62, "window": BIG, "clearance": "top"}]},
    {"file": K + "cabinetTelevisionDoors.glb", "kind": "TV stand with doors: only the top is reachable",
     "regions": [{"y": 0.62, "window": BIG, "clearance": "top"}]},
    # --- cabinets with doors / drawers ---------------------------------------
    {"file": K + "bookcaseClosedDoors.glb", "kind": "bookcase with closed doors",
     "regions": [{"y": 1.70, "window": BIG, "clearance": "top"}]},
    {"file": P + "painted_wooden_cabinet_1k.gltf", "kind": "sideboard with doors and drawers",
     "regions": [{"y": 1.181, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2019/NightStand.glb", "kind": "two-drawer nightstand",
     "regions": [{"y": 0.381, "window": BIG, "clearance": "top"}]},
    {"file": K + "desk.glb", "kind": "desk with a drawer block",
     "regions": [{"y": 0.769, "window": BIG, "clearance": "top"}]},
    # --- tables with stretchers / rails -------------------------------------
    {"file": K + "tableCross.glb", "kind": "trestle table with a 10 cm stretcher",
     "regions": [{"y": 0.334, "window": BIG, "clearance": 0.258},
                 {"y": 0.695, "window": BIG, "clearance": "top"}]},
    {"file": K + "tableCoffee.glb", "kind": "coffee table with 8 cm lower rails between the legs",
     "regions": [{"y": 0.14, "window": BIG, "clearance": 0.22},
                 {"y": 0.46, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2017/CoffeeTable2.glb", "kind": "coffee table with a 6 cm low frame",
     "regions": [{"y": 0.055, "window": BIG, "clearance": 0.157},
                 {"y": 0.335, "window": BIG, "clearance": "top"}]},
    {"file": K + "sideTable.glb", "kind": "side table, 4 cm rails (too narrow)",
     "regions": [{"y": 0.769, "window": BIG, "clearance": "top"}]},
    {"file": P + "wooden_table_02_1k.gltf", "kind": "real-scale table, apron only",
     "regions": [{"y": 0.799, "window": BIG, "clearance": "top"}]},
    # --- stools and benches --------------------------------------------------
    {"file": K + "stoolBar.glb", "kind": "bar stool, 4 cm foot ring (too narrow)",
     "regions": [{"y": 0.87, "window": BIG, "clearance": "top"}]},
    {"file": P + "painted_wooden_stool_1k.gltf", "kind": "stool with 2.6 cm rungs (too narrow)",
     "regions": [{"y": 0.578, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2017/Stool.glb", "kind": "stool with an 8 cm footrest frame",
     "regions": [{"y": 0.266, "window": [-0.15, -0.06, -0.08, 0.08], "clearance": 0.157},
                 {"y": 0.266, "window": [0.06, 0.15, -0.08, 0.08], "clearance": 0.157},
                 {"y": 0.266, "window": [-0.07, 0.07, -0.15, -0.07], "clearance": 0.157},
                 {"y": 0.266, "window": [-0.07, 0.07, 0.07, 0.15], "clearance": 0.157},
                 {"y": 0.546, "window": BIG, "clearance": "top"}]},
    {"file": K + "benchCushionLow.glb", "kind": "cushioned bench with an H stretcher (8 cm bars)",
     "regions": [{"y": 0.14, "window": BIG, "clearance": 0.14},
                 {"y": 0.40, "window": BIG, "clearance": "top"}]},
    # --- held out: annotated from the listing before the extractor was ever run on them ---
    {"file": K + "bench.glb", "heldout": True, "kind": "bench with backrest and an 8 cm stretcher",
     "regions": [{"y": 0.14, "window": BIG, "clearance": 0.24},
                 {"y": 0.48, "window": BIG, "clearance": "top"},
                 {"y": 0.94, "window": BIG, "clearance": "top"}]},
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
     "regions": [{"y": 0.945, "window": BIG, "clearance": "top"}]},
    {"file": Q + "2019/ShortCloset.glb", "heldout": True,
     "kind": "wardrobe: drawers, closed doors, top inside a 3 cm crown",
     "regions": [{"y": 1.580, "window": BIG, "clearance": "top"}]},
]


MIN_AREA = 0.01  # m²: the rule's minimum area (README)


def _parts(g) -> list[shapely.Polygon]:
    return [p for p in getattr(g, "geoms", [g]) if isinstance(p, shapely.Polygon) and not p.is_empty]


def _narrow(p: shapely.Polygon) -> bool:
    """No 5 cm × 5 cm square fits anywhere in ``p``."""
    return p.buffer(-0.025, join_style="mitre").is_empty


def outline(mesh, y: float, window) -> list[shapely.Polygon]:
    n, c = mesh.face_normals, mesh.triangles_center
    x0, x1, z0, z1 = window
    sel = np.flatnonzero((n[:, 1] > 0.95) & (np.abs(c[:, 1] - y) < 0.003) & (c[:, 0] >= x0) & (c[:, 0] <= x1)
                        & (c[:, 2] >= z0) & (c[:, 2] <= z1))
    if len(sel) == 0:
        raise SystemExit(f"no upward faces at y={y} in {window}")
    u = shapely.union_all(shapely.polygons(mesh.triangles[sel][:, :, [0, 2]]))
    u = u.buffer(0.005, join_style="mitre").buffer(-0.005, join_style="mitre")
    return [g.simplify(1e-4) for g in getattr(u, "geoms", [u]) if g.area >= 1e-3]


def main() -> None:
    from hsm.regions.loading import load_mesh_file  # file loading only (scene flattening)

    objects = []
    for e in SPEC:
        mesh = load_mesh_file(ASSETS / e["file"])
        regs = []
        for r in e["regions"]:
            polys = [shapely.Polygon(r["polygon"])] if "polygon" in r else outline(mesh, r["y"], r["window"])
            if "clip" in r:
                x0, x1, z0, z1 = r["clip"]
                polys = [q for p in polys for q in _parts(p.intersection(shapely.box(x0, z0, x1, z1)))]
            for p in polys:
                if p.area < MIN_AREA or _narrow(p):
                    print(f"  rule drop: {e['file']} y={r['y']} area {p.area:.4f} m2")
                    continue
                p = shapely.geometry.polygon.orient(p, 1.0)
                regs.append({"height": r["y"], "polygon": [[round(x, 4), round(z, 4)] for x, z in p.exterior.coords[:-1]],
                             "holes": [[[round(x, 4), round(z, 4)] for x, z in h.coords[:-1]] for h in p.interiors],
                             "clearance": 0.5 if r["clearance"] == "top" else r["clearance"],
                             "is_top": r["clearance"] == "top", "area": round(p.area, 5)})
        objects.append({"file": e["file"], "kind": e["kind"], "heldout": bool(e.get("heldout")), "regions": regs})
        print(f"{e['file']:60s} {len(regs)} regions")
    out = {"rule": "see README.md in this folder", "objects": objects}
    (HERE / "annotations.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()

"""Annotation aid: raw facts about a mesh for hand-labelling support regions.

Independent of the extractor on purpose (no clustering, no clearance code):
it lists connected groups of upward faces (|n_y| > 0.95, facing +Y) with
their height, XZ bounds and area, the downward faces above each group, and
draws front (XY) and side (ZY) silhouettes plus a top view into a PNG.

    PYTHONPATH=src python benchmarks/regions_inspect.py MESH [--png out.png]
"""

from __future__ import annotations

import argparse
import warnings

import numpy as np
import trimesh

from hsm.regions.loading import load_mesh_file


def groups(m: trimesh.Trimesh, sign: float, min_area: float = 2e-3):
    """Faces with ``sign * n_y > 0.95``, binned by height (3 mm gaps), unioned in XZ, split into parts."""
    import shapely

    n = m.face_normals
    sel = np.flatnonzero(sign * n[:, 1] > 0.95)
    if len(sel) == 0:
        return []
    cy = m.triangles_center[sel, 1]
    o = np.argsort(cy)
    sel, cy = sel[o], cy[o]
    cuts = np.flatnonzero(np.diff(cy) > 0.003) + 1
    out = []
    for part in np.split(np.arange(len(sel)), cuts):
        f = sel[part]
        u = shapely.union_all(shapely.polygons(m.triangles[f][:, :, [0, 2]]))
        ys = m.triangles[f][:, :, 1]
        for g in getattr(u, "geoms", [u]):
            if g.area < min_area:
                continue
            x0, z0, x1, z1 = g.bounds
            out.append((float(np.median(ys)), x0, x1, z0, z1, float(g.area), float(np.ptp(ys))))
    return sorted(out)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("--png")
    a = ap.parse_args()
    warnings.simplefilter("ignore")
    m = load_mesh_file(a.mesh)
    print("bounds", np.round(m.bounds, 3).tolist(), "faces", len(m.faces))
    print("UP groups: y | x0 x1 | z0 z1 | area | dy")
    for g in groups(m, 1.0):
        print("  %.3f | %.3f %.3f | %.3f %.3f | %.4f | %.3f" % g)
    print("DOWN groups: y | x0 x1 | z0 z1 | area")
    for g in groups(m, -1.0):
        print("  %.3f | %.3f %.3f | %.3f %.3f | %.4f" % g[:6])
    if a.png:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.collections import PolyCollection

        fig, ax = plt.subplots(1, 3, figsize=(15, 5))
        t = m.triangles
        shade = np.abs(m.face_normals) @ [0.3, 0.9, 0.6]
        for k, (i, j, name, depth) in enumerate(((0, 1, "front (x, y)", 2), (2, 1, "side (z, y)", 0),
                                                 (0, 2, "top (x, z)", 1))):
            order = np.argsort(t[:, :, depth].mean(axis=1) * (1 if depth != 1 else 1))
            pc = PolyCollection(t[order][:, :, [i, j]], facecolors=plt.cm.gray(0.3 + 0.6 * shade[order] / shade.max()),
                                edgecolors="k", linewidths=0.1)
            ax[k].add_collection(pc)
            ax[k].autoscale()
            ax[k].set_aspect("equal")
            ax[k].set_title(name)
            ax[k].grid(True, lw=0.3)
            if depth == 1:
                ax[k].invert_yaxis()
        fig.tight_layout()
        fig.savefig(a.png, dpi=90)


if __name__ == "__main__":
    main()

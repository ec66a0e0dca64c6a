"""A building's output files: the house ``scene.json`` and ``scene.glb``, a labelled floor plan
(``top.png``), the views of the whole house and of each room (``views.png``), and every room's own folder
(``rooms/<id>/``: its one-room ``scene.json``, ``scene.glb`` and ``top.png``, which ``hsm export-usd`` and
``hsm export-sceneeval`` take as they are)."""

from __future__ import annotations

import io

from ..assets import AssetLibrary
from ..scene import Scene

TYPE_COLORS = [
    "#f3e3c3",
    "#d9ead3",
    "#d0e0f0",
    "#f4cccc",
    "#e6d7f0",
    "#fff2cc",
    "#d9d2e9",
    "#cfe2f3",
    "#fce5cd",
    "#ead1dc",
]


def floor_plan_png(scene: Scene, size_px: int = 1200) -> bytes:
    """The labelled floor plan: rooms (id, type, area), doors, windows, the entrance, objects' footprints."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.patches import Polygon as MplPolygon
    from shapely.geometry import Polygon

    from .. import categories as cats

    assert scene.rooms is not None
    fig, ax = plt.subplots(figsize=(size_px / 100, size_px / 100), dpi=100)
    types = sorted({r.room_type for r in scene.rooms})
    for r in scene.rooms:
        v = np.asarray(r.vertices + [r.vertices[0]])
        ax.fill(v[:, 0], v[:, 1], color=TYPE_COLORS[types.index(r.room_type) % len(TYPE_COLORS)], zorder=0)
        ax.plot(v[:, 0], v[:, 1], color="#333333", lw=3, zorder=1)
    for o in scene.objects:
        if o.level in ("floor", "wall"):
            alpha = 0.25 if cats.is_floor_covering(o.category) else 0.6
            ax.add_patch(
                MplPolygon(o.footprint(), closed=True, fc="#b08d57", ec="#444444", lw=0.4, alpha=alpha, zorder=2)
            )
    for d in scene.doors or []:
        entrance = "outside" in d.connects
        color = "#2a9d3c" if entrance else "#d0442c"
        ax.plot(*d.position, marker="s", ms=7 if entrance else 5, color=color, zorder=5)
        if entrance:
            ax.annotate(
                "entrance", d.position, xytext=(6, 6), textcoords="offset points", color=color, fontsize=8, zorder=6
            )
    for r in scene.rooms:
        for w in r.windows:
            ax.plot(*w.position, marker="D", ms=4, color="#2c8fd0", zorder=5)
        poly = Polygon(r.vertices)
        c = poly.representative_point()
        n = sum(o.room_id == r.id for o in scene.objects)
        ax.text(
            c.x,
            c.y,
            f"{r.id}\n{r.room_type}\n{poly.area:.1f} m², {n} objects",
            ha="center",
            va="center",
            fontsize=8,
            zorder=8,
            bbox=dict(boxstyle="round,pad=0.25", fc="white", ec="none", alpha=0.8),
        )
    ax.set_aspect("equal")
    minx, minz, maxx, maxz = scene.room.bounds()
    ax.set_xlim(minx - 0.5, maxx + 0.5)
    ax.set_ylim(maxz + 0.5, minz - 0.5)  # +Z down the page, as every top view
    ax.set_xlabel("x (m) →")
    ax.set_ylabel("z (m) ↓")
    ax.set_title(
        f"{scene.room.room_type}: {len(scene.rooms)} rooms, {len(scene.doors or [])} doors, "
        f"{len(scene.objects)} objects (■ door, ◆ window)",
        fontsize=10,
    )
    ax.grid(True, lw=0.3, alpha=0.4)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def views_png(house: Scene, rooms: list[tuple[str, Scene]], assets: AssetLibrary | None) -> bytes:
    """The whole house from above, then each room from a high corner, with its id."""
    from PIL import Image, ImageDraw

    from ..render.sheet import render_views

    tiles: list[tuple[str, Image.Image]] = []
    views, _items, _name = render_views(house, assets, views=("top",), size=(900, 900))
    tiles.append((f"{house.room.room_type}: the whole house", Image.fromarray(views[0].rgb)))
    for rid, sc in rooms:
        v, _i, _n = render_views(sc, assets, views=("corner",), size=(480, 360))
        tiles.append((f"{rid} ({sc.room.room_type})", Image.fromarray(v[0].rgb)))
    cols = 3
    tw, th = 480, 360
    top = tiles[0][1].resize((900, 900))
    rows = (len(tiles) - 1 + cols - 1) // cols
    sheet = Image.new("RGB", (max(900, cols * tw), 900 + 24 + rows * (th + 24)), "white")
    draw = ImageDraw.Draw(sheet)
    sheet.paste(top, ((sheet.width - 900) // 2, 24))
    draw.text((10, 4), tiles[0][0], fill="black")
    for k, (label, img) in enumerate(tiles[1:]):
        x, y = (k % cols) * tw, 900 + 24 + (k // cols) * (th + 24)
        sheet.paste(img.resize((tw, th)), (x, y + 20))
        draw.text((x + 6, y + 4), label, fill="black")
    buf = io.BytesIO()
    sheet.save(buf, format="PNG")
    return buf.getvalue()


def house_files(
    house: Scene, rooms: list[tuple[str, Scene, str]], assets: AssetLibrary | None, views: bool, log: str
) -> dict[str, bytes]:
    """Every output file of a building, by its path under the output folder (made in memory, written later)."""
    from ..export.glb import scene_to_glb
    from ..export.topdown import render_top_down

    files = {
        "scene.json": house.to_json().encode("utf-8"),
        "scene.glb": scene_to_glb(house, assets),
        "top.png": floor_plan_png(house),
        "hsm.log": log.encode("utf-8"),
    }
    for rid, sc, room_log in rooms:
        files[f"rooms/{rid}/scene.json"] = sc.to_json().encode("utf-8")
        files[f"rooms/{rid}/scene.glb"] = scene_to_glb(sc, assets)
        files[f"rooms/{rid}/top.png"] = render_top_down(sc)
        files[f"rooms/{rid}/hsm.log"] = room_log.encode("utf-8")
    if views:
        files["views.png"] = views_png(house, [(rid, sc) for rid, sc, _ in rooms], assets)
    return files

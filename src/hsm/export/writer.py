"""Write a scene's output files into a folder, atomically.

All outputs are produced in memory first; only then are they written, each
through a temporary file and a rename, so a failure leaves no partial file.
"""

from __future__ import annotations

from pathlib import Path

from ..assets import AssetLibrary
from ..io import atomic_write_bytes, check_output_dir
from ..scene import Scene
from .glb import scene_to_glb
from .topdown import render_top_down


def write_outputs(scene: Scene, out_dir: str | Path, assets: AssetLibrary | None = None,
                  extra_files: dict[str, bytes] | None = None, views: bool = True) -> dict[str, Path]:
    """Write ``scene.json``, ``scene.glb``, ``top.png``, ``views.png`` (and ``extra_files``) into ``out_dir``.

    ``views=False`` skips the shaded ``views.png`` (so does a ``views.png`` among ``extra_files``).
    Returns the written paths by file name.
    """
    out = check_output_dir(out_dir)
    blobs = {
        "scene.json": scene.to_json().encode("utf-8"),
        "scene.glb": scene_to_glb(scene, assets),
        "top.png": render_top_down(scene),
        **(extra_files or {}),
    }
    if views and "views.png" not in blobs:
        from ..render import views_png  # late: hsm.render builds on hsm.export.glb

        blobs["views.png"] = views_png(scene, assets)
    out.mkdir(parents=True, exist_ok=True)
    return {name: atomic_write_bytes(out / name, data) for name, data in blobs.items()}

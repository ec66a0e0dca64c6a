"""Command-line interface: ``hsm generate``, ``hsm plan``.

Every deliberate error prints one line ``error: ...`` on stderr and exits
with status 2, before anything is written.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Optional

import typer

from .errors import HSMError

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="HSM: text -> dense, physically valid 3D indoor scenes (offline by default).")

EXIT_INPUT = 2


def _fail(msg: str) -> None:
    typer.echo(f"error: {msg}", err=True)
    raise typer.Exit(EXIT_INPUT)


@app.command()
def generate(
    text: str = typer.Argument(..., help="Scene description, e.g. 'a bedroom with a bed and two nightstands'."),
    out: Path = typer.Option(..., "-o", "--out", help="Output folder (created; existing files are replaced)."),
    seed: int = typer.Option(0, "--seed", help="Random seed; same inputs + seed = same scene."),
    room: Optional[Path] = typer.Option(None, "--room", help="Room JSON: vertices, height, doors, windows."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing on success."),
) -> None:
    """Generate a scene and write OUT/scene.json, OUT/scene.glb and OUT/top.png."""
    from .export import write_outputs
    from .io import check_output_dir
    from .pipeline import generate as run, validate_text
    from .room import load_room

    try:
        validate_text(text)
        check_output_dir(out)
        room_obj = load_room(room) if room is not None else None
        scene = run(text, room=room_obj, seed=seed)
        paths = write_outputs(scene, out)
    except HSMError as e:
        _fail(str(e))
        return
    if not quiet:
        n_unplaced = sum(u.requested - u.placed for u in scene.report.unplaced)
        typer.echo(f"{len(scene.objects)} objects placed, {n_unplaced} not placed "
                   f"({scene.room.room_type}); wrote {', '.join(str(p) for p in paths.values())}")
        for u in scene.report.unplaced:
            typer.echo(f"  not placed: {u.name} ×{u.requested - u.placed} [{u.stage}] {u.reason}")


@app.command()
def plan(
    text: str = typer.Argument(..., help="Scene description."),
    as_json: bool = typer.Option(False, "--json", help="Print the plan as one JSON object."),
) -> None:
    """Decompose a description into required objects and relations (no geometry)."""
    from .pipeline import validate_text
    from .planner import get_planner

    try:
        p = get_planner("rules").decompose(validate_text(text))
    except HSMError as e:
        _fail(str(e))
        return
    if as_json:
        typer.echo(json.dumps(p.plan_json()))
        return
    typer.echo(f"room type: {p.room_type}")
    for o in p.objects:
        parent = f" on #{o.parent}" if o.parent is not None else ""
        typer.echo(f"  #{o.id} {o.name} ×{o.amount} [{o.kind}]{parent} {list(o.dimensions)} {o.attributes}")
    for r in p.relations:
        typer.echo(f"  #{r.subject} {r.relation} {'' if r.target is None else '#' + str(r.target)}")


@app.command()
def regions(
    mesh_file: Path = typer.Argument(..., help="Furniture mesh: glb, gltf, obj, ply or stl."),
    as_json: bool = typer.Option(False, "--json", help="Print exactly one JSON object with the regions."),
    plot: Optional[Path] = typer.Option(None, "--plot", help="Write a PNG with each level and its regions."),
    up: str = typer.Option("auto", "--up", help="Up axis of the file: auto, y or z (glTF is always y)."),
) -> None:
    """Extract the support regions of a furniture mesh (file frame, metres, +Y up)."""
    from .regions.extract import extract_regions_report
    from .regions.loading import load_mesh_file

    try:
        if up not in ("auto", "y", "z"):
            raise HSMError(f"--up must be auto, y or z, got {up!r}")
        if plot is not None and plot.suffix.lower() != ".png":
            raise HSMError(f"--plot must name a .png file, got {plot}")
        mesh = load_mesh_file(mesh_file, up=up)  # type: ignore[arg-type]
        res = extract_regions_report(mesh)
        if plot is not None:
            from .regions.plot import plot_regions

            plot_regions(mesh, res.regions, plot, res.dropped, title=mesh_file.name)
    except HSMError as e:
        _fail(str(e))
        return
    if as_json:
        typer.echo(json.dumps({"regions": [{"id": r.id, "height": r.height, "polygon": [list(p) for p in r.polygon],
                                            "holes": [[list(p) for p in h] for h in r.holes],
                                            "clearance": r.clearance, "is_top": r.is_top, "area": r.area}
                                           for r in res.regions]}))
        return
    typer.echo(f"{mesh_file.name}: {len(res.regions)} regions, {len(res.dropped)} candidates dropped "
               f"({res.n_faces} faces, {res.n_clusters} clusters)")
    for r in res.regions:
        x = [p[0] for p in r.polygon]
        z = [p[1] for p in r.polygon]
        typer.echo(f"  {r.id}: y={r.height:.3f} m, {r.area:.3f} m², clearance {r.clearance:.3f} m"
                   f"{' (top)' if r.is_top else ''}, x {min(x):.3f}..{max(x):.3f}, z {min(z):.3f}..{max(z):.3f}")
    big = [d for d in res.dropped if d.area >= 0.005]
    for d in big:
        typer.echo(f"  dropped at y={d.height:.3f} m ({d.area:.3f} m²): {d.reason}")
    if len(big) < len(res.dropped):
        typer.echo(f"  ({len(res.dropped) - len(big)} dropped candidates under 50 cm² not listed)")
    if plot is not None:
        typer.echo(f"wrote {plot}")


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(130)


if __name__ == "__main__":
    main()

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
    assets: Optional[Path] = typer.Option(None, "--assets", help="Asset catalogue (from `hsm assets index`); "
                                          "its models are used first, procedural assets fill in the rest."),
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
        from .assets import AssetLibrary

        library = AssetLibrary(catalog=assets) if assets is not None else None
        scene = run(text, room=room_obj, seed=seed, assets=library)
        paths = write_outputs(scene, out, library)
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


# --- hsm assets: index / search / sheet ------------------------------------------------------

assets_app = typer.Typer(add_completion=False, no_args_is_help=True,
                         help="Asset library: index real asset packs, search, draw contact sheets.")
app.add_typer(assets_app, name="assets")


@assets_app.command("index")
def assets_index(
    folder: Path = typer.Argument(..., help="Folder of GLB/glTF/OBJ models (with manifest.json or HSSD-style CSV)."),
    out: Path = typer.Option(..., "-o", "--out", help="Catalogue file to write (JSON)."),
    embedder: str = typer.Option("auto", "--embedder", help="auto (MiniLM if installed), minilm, lexical, "
                                 "or clip:ARCH@WEIGHTS."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print only warnings."),
) -> None:
    """Index an asset pack into a searchable catalogue (models normalised to metres, +Y up, front +Z)."""
    from .assets.indexer import index_folder

    try:
        if out.exists() and out.is_dir():
            raise HSMError(f"output {out} is a folder; give a catalogue file name such as {out / 'catalog.json'}")
        catalog = index_folder(folder, embedder=embedder, warn=lambda m: typer.echo(f"warning: {m}", err=True))
        catalog.save(out)
    except (HSMError, ValueError, ImportError) as e:
        _fail(str(e))
        return
    if not quiet:
        n_cat = len({e.category for e in catalog.entries})
        typer.echo(f"indexed {len(catalog.entries)} models in {n_cat} categories "
                   f"({len(catalog.warnings)} warnings, embeddings: {catalog.embedder}); wrote {out}")


@assets_app.command("search")
def assets_search(
    query: str = typer.Argument(..., help="What you want, e.g. 'tall wooden bookcase'."),
    catalog: Optional[Path] = typer.Option(None, "--catalog", "-c", help="Catalogue; without one the procedural "
                                           "library's categories are searched."),
    dims: Optional[tuple[float, float, float]] = typer.Option(None, "--dims", help="Wanted W H D in metres."),
    top: int = typer.Option(5, "--top", "-k", help="How many results."),
    as_json: bool = typer.Option(False, "--json", help="Print the results as one JSON object."),
) -> None:
    """Search a catalogue (category filter, text similarity, then best size match) or the procedural library."""
    from .assets.search import search_catalog, search_procedural

    try:
        if not query.strip():
            raise HSMError("the search query is empty")
        if dims is not None and not all(x > 0 for x in dims):
            raise HSMError(f"--dims must be three positive numbers (metres), got {list(dims)}")
        results = (search_catalog(catalog, query, dims, top) if catalog is not None
                   else search_procedural(query, dims, top))
    except HSMError as e:
        _fail(str(e))
        return
    if as_json:
        typer.echo(json.dumps({"query": query, "catalog": str(catalog) if catalog else None, "results": results}))
        return
    if not results:
        typer.echo("no results")
    for r in results:
        typer.echo(f"{r['score']:.3f}  {r['id']:<60s} {r['category']:<16s} "
                   f"{' x '.join(f'{x:.2f}' for x in r['dimensions'])} m  scale {r['scale']:.2f}")


@assets_app.command("sheet")
def assets_sheet(
    out: Path = typer.Option(..., "-o", "--out", help="PNG file to write."),
    catalog: Optional[Path] = typer.Option(None, "--catalog", "-c", help="Draw this catalogue's assets instead "
                                           "of the procedural categories."),
    columns: int = typer.Option(12, "--columns", help="Tiles per row."),
    tile: int = typer.Option(150, "--tile", help="Tile size in pixels."),
    seed: int = typer.Option(0, "--seed", help="Style seed of the procedural assets."),
) -> None:
    """Render every procedural category (or every catalogue asset) on one contact sheet."""
    from .assets.search import sheet_items
    from .assets.sheet import contact_sheet, save_png

    try:
        if out.suffix.lower() != ".png":
            raise HSMError(f"the contact sheet is a PNG; give a file name ending in .png, not {out.name}")
        if not (1 <= columns <= 100) or not (32 <= tile <= 1024):
            raise HSMError("--columns must be 1..100 and --tile 32..1024")
        items, title, skipped = sheet_items(catalog, seed)
        for msg in skipped:
            typer.echo(f"warning: {msg}", err=True)
        save_png(contact_sheet(items, columns=columns, tile=tile, title=title), out)
    except HSMError as e:
        _fail(str(e))
        return
    typer.echo(f"drew {len(items)} assets; wrote {out}")


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(130)


if __name__ == "__main__":
    main()

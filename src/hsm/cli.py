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

from .errors import HSMError, InputError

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
    backend: str = typer.Option("rules", "--backend", help="Planner: rules (offline default) or vlm/openai "
                                "(any OpenAI-compatible endpoint, configured by HSM_VLM_* variables)."),
    no_motifs: bool = typer.Option(False, "--no-motifs", help="Ablation: place objects one by one."),
    no_solver: bool = typer.Option(False, "--no-solver", help="Ablation: keep the initial placements."),
    no_optimizer: bool = typer.Option(False, "--no-optimizer", help="Ablation: skip the spatial optimiser."),
    no_wall_ceiling: bool = typer.Option(False, "--no-wall-ceiling", help="Ablation: floor and small objects only."),
    no_extra: bool = typer.Option(False, "--no-extra", help="Ablation: no occupancy-driven extra objects."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing on success."),
    assets: Optional[Path] = typer.Option(None, "--assets", help="Asset catalogue (from `hsm assets index`); "
                                          "its models are used first, procedural assets fill in the rest."),
) -> None:
    """Generate a scene and write OUT/scene.json, scene.glb, top.png and hsm.log."""
    from .export import write_outputs
    from .io import check_output_dir
    from .logs import capture_log
    from .pipeline import GenerateOptions, generate as run, validate_text
    from .progress import stage_display
    from .room import load_room

    try:
        validate_text(text)
        check_output_dir(out)
        room_obj = load_room(room) if room is not None else None
        from .assets import AssetLibrary

        if assets is not None and not assets.exists():
            raise InputError(f"asset catalogue not found: {assets}")
        library = AssetLibrary(catalog=assets) if assets is not None else AssetLibrary()
        from .planner import get_planner

        planner = get_planner(backend)
        options = GenerateOptions(backend=backend, assets_catalog=str(assets) if assets else None,
                                  use_motifs=not no_motifs, use_solver=not no_solver,
                                  use_optimizer=not no_optimizer, wall_and_ceiling=not no_wall_ceiling,
                                  extra_objects=not no_extra)
        with capture_log() as log_buffer, stage_display(enabled=not quiet) as progress:
            scene = run(text, room=room_obj, seed=seed, options=options, planner=planner, assets=library,
                        progress=progress)
        paths = write_outputs(scene, out, library,
                              extra_files={"hsm.log": log_buffer.getvalue().encode("utf-8")})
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
    backend: str = typer.Option("rules", "--backend", help="Planner backend: rules (offline) or vlm."),
    vlm_config: Optional[Path] = typer.Option(None, "--vlm-config",
                                              help="JSON config of the vlm backend (else HSM_VLM_* variables)."),
    usage: bool = typer.Option(False, "--usage", help="With --backend vlm: print token/cost usage on stderr."),
) -> None:
    """Decompose a description into required objects and relations (no geometry)."""
    from .pipeline import validate_text
    from .planner import get_planner

    try:
        planner = get_planner(backend, config_path=vlm_config) if backend == "vlm" else get_planner(backend)
        p = planner.decompose(validate_text(text))
    except HSMError as e:
        _fail(str(e))
        return
    for line in [*getattr(planner, "events", []), *p.notes]:
        typer.echo(f"warning: {line}", err=True)
    if usage and hasattr(planner, "usage"):
        typer.echo(f"usage: {json.dumps(planner.usage.as_dict())}", err=True)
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
def batch(
    jobs_file: Path = typer.Argument(..., help="JSONL: one {\"text\": ..., \"id\"?, \"seed\"?, \"room\"?} per line."),
    out: Path = typer.Option(..., "-o", "--out", help="Output folder; each job goes to OUT/<id>/."),
    workers: int = typer.Option(1, "--workers", "-j", min=1, help="Local worker processes."),
) -> None:
    """Generate many scenes; jobs already done with the same inputs are skipped (cached)."""
    from concurrent.futures import ProcessPoolExecutor

    from .batch import read_jobs, run_jobs
    from .io import atomic_write_text, check_output_dir

    try:
        jobs = read_jobs(jobs_file)
        check_output_dir(out)
    except HSMError as e:
        _fail(str(e))
        return
    out.mkdir(parents=True, exist_ok=True)
    executor = ProcessPoolExecutor(max_workers=workers) if workers > 1 else None
    results = []
    try:
        for r in run_jobs(jobs, out, executor):
            results.append(r)
            typer.echo(f"{r.id}: {r.status}" + (f" ({r.error})" if r.error else
                                                 f" {r.objects} objects, {r.unplaced} not placed, {r.seconds:.1f} s"
                                                 if r.status == "done" else ""))
    finally:
        if executor is not None:
            executor.shutdown()
    results.sort(key=lambda r: r.id)
    atomic_write_text(out / "batch_summary.jsonl", "".join(r.model_dump_json() + "\n" for r in results))
    failed = [r for r in results if r.status == "failed"]
    typer.echo(f"{len(results) - len(failed)} of {len(results)} jobs ok; summary in {out / 'batch_summary.jsonl'}")
    if failed:
        raise typer.Exit(1)


@app.command()
def motif(
    text: str = typer.Argument(..., help="Motif description, e.g. 'a stack of five books'."),
    out: Path = typer.Option(..., "-o", "--out", help="Output folder (created; existing files are replaced)."),
    seed: int = typer.Option(0, "--seed", help="Random seed; same inputs + seed = same motif."),
    backend: str = typer.Option("rules", "--backend", help="Planner: rules (offline default) or vlm/openai."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing on success."),
) -> None:
    """Build one scene motif and write OUT/motif.json, OUT/motif.glb and OUT/views.png."""
    from .io import check_output_dir
    from .motifs.generate import generate_motif, write_motif_outputs
    from .planner import get_planner
    from .planner.motif_seat import PlannerMotifSeat

    try:
        check_output_dir(out)
        seat = None if backend == "rules" else PlannerMotifSeat(get_planner(backend))
        result = generate_motif(text, planner=seat, seed=seed)
        paths = write_motif_outputs(result, out)
    except HSMError as e:
        _fail(str(e))
        return
    if not quiet:
        rec = result.record
        typer.echo(f"{len(rec.objects)} objects: {rec.call}; wrote {', '.join(str(p) for p in paths.values())}")
        for w in rec.report.warnings:
            typer.echo(f"  warning: {w}")
        for u in rec.report.unplaced:
            typer.echo(f"  not placed: {u.name} ×{u.requested - u.placed} [{u.stage}] {u.reason}")


@app.command("export-sceneeval")
def export_sceneeval(
    scene_dir: Path = typer.Argument(..., help="Folder written by `hsm generate` (holds scene.json)."),
    out: Path = typer.Option(..., "-o", "--out", help="Output folder: input/<METHOD>/scene_<ID>.json and assets/."),
    scene_id: int = typer.Option(0, "--scene-id", help="SceneEval-500 row of this scene (names scene_<ID>.json)."),
    method: str = typer.Option("HSM", "--method", help="Method folder name under input/."),
) -> None:
    """Export a scene in SceneEval's format (Z-up sceneState + one GLB and data.json per asset)."""
    from .export.sceneeval import load_scene_dir, write_sceneeval

    try:
        paths = write_sceneeval(load_scene_dir(scene_dir), out, method=method, scene_id=scene_id)
    except HSMError as e:
        _fail(str(e))
        return
    except OSError as e:
        _fail(f"cannot write under {out}: {e.strerror or e.__class__.__name__}")
        return
    n_assets = sum(p.name == "data.json" for p in paths.values())
    typer.echo(f"wrote {out / 'input' / method / f'scene_{scene_id}.json'} and {n_assets} assets under "
               f"{out / 'assets'}")


@app.command("eval")
def eval_cmd(
    scene_dirs: list[Path] = typer.Argument(..., help="Scene folders written by `hsm generate`."),
    annotations: Optional[Path] = typer.Option(None, "--annotations", help="JSONL fidelity annotations "
                                               "(dev_scenes.jsonl format); matched by folder name or text."),
    as_json: bool = typer.Option(False, "--json", help="Print the summary as JSON instead of a table."),
    summary: Optional[Path] = typer.Option(None, "-o", "--out", help="Also write the summary JSON to this file."),
) -> None:
    """Compute SceneEval-style metrics; writes SCENE_DIR/eval.json for each scene and prints a table."""
    from .evaluate.runner import check_scene_dirs, evaluate_dirs, format_table
    from .io import atomic_write_text

    try:
        check_scene_dirs(scene_dirs)
        if summary is not None and summary.is_dir():
            raise HSMError(f"--out {summary} is a directory; give a file name")
        report = evaluate_dirs(scene_dirs, annotations)
        data = report.as_dict()
        text = json.dumps(data, indent=1, allow_nan=False)
        if summary is not None:
            atomic_write_text(summary, text + "\n")
    except HSMError as e:
        _fail(str(e))
        return
    except OSError as e:
        _fail(f"cannot write results: {e.strerror or e.__class__.__name__} ({e.filename or ''})")
        return
    typer.echo(text if as_json else format_table(report))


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


@app.command("layout-bench")
def layout_bench(
    problem: Path = typer.Argument(..., help="Holodeck layout problem JSON (room in cm, footprints, constraints, door)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
    nodes: int = typer.Option(1000, "--nodes", min=1, help="Node budget of the backtracking search (deterministic)."),
    time_limit: Optional[float] = typer.Option(
        None, "--time-limit",
        help="Also stop after this many seconds of wall time (a benchmarking cap: when it fires, the layout "
             "depends on the machine's speed; scene generation never uses one)."),
    seed: int = typer.Option(0, "--seed", help="Tie-break seed."),
) -> None:
    """Solve a Holodeck floor-layout problem with the DFS solver and judge it with Holodeck's predicates."""
    import time

    from .layout.holodeck import run_bench
    from .layout.types import SolverConfig

    stop = None
    if time_limit is not None:
        if not time_limit > 0:
            _fail("--time-limit must be a positive number of seconds")
            return
        deadline = time.perf_counter() + time_limit

        def past_deadline() -> bool:
            return time.perf_counter() > deadline

        stop = past_deadline
    try:
        rec = run_bench(problem, SolverConfig(max_nodes=nodes, stop=stop, seed=seed))
    except (HSMError, ValueError) as e:
        _fail(str(e))
        return
    out = {k: rec[k] for k in ("placed", "total", "time_to_first_complete_s", "time_s", "constraints_satisfied",
                               "constraints_total", "placements")}
    if as_json:
        typer.echo(json.dumps(out))
        return
    first = (f"first complete layout {out['time_to_first_complete_s'] * 1000:.1f} ms"
             if out["placed"] == out["total"] else "no complete layout")
    typer.echo(f"placed {out['placed']}/{out['total']}, constraints {out['constraints_satisfied']}/"
               f"{out['constraints_total']}, {first}, total {out['time_s'] * 1000:.1f} ms")
    for name, why in rec["unplaced"].items():
        typer.echo(f"  not placed: {name}: {why}")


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

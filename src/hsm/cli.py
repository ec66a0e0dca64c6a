"""Command-line interface: ``hsm generate``, ``hsm plan``, ``hsm render``, ``hsm view``, ...

Every deliberate error prints one line ``error: ...`` on stderr and exits
with status 2, before anything is written.
"""

from __future__ import annotations

import contextlib
import json
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, Optional

import typer

from .errors import HSMError, InputError

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="HSM: text -> dense, physically valid 3D indoor scenes (offline by default).")

EXIT_INPUT = 2


def _fail(msg: str) -> None:
    typer.echo(f"error: {msg}", err=True)
    raise typer.Exit(EXIT_INPUT)


def _knowledge_folders(folders: list[Path]) -> tuple[str, ...]:
    """Knowledge folders as given, checked now so that a bad one is a clear error before any work."""
    from . import knowledge as kb

    out = tuple(str(Path(f).resolve()) for f in folders)
    if out:
        with kb.using(out):
            pass
    return out
# --- the vlm backend's options, shared by generate, plan and motif ---------------------------------

VLM_CONFIG_HELP = "JSON config of the vlm backend (else HSM_VLM_* variables)."
DEADLINE_HELP = ("With --backend vlm: per-scene deadline in seconds over all model calls (default 900; "
                 "HSM_VLM_DEADLINE). Past it the run stops with an error, or falls back with --fallback rules.")
FALLBACK_HELP = ("With --backend vlm: none (default: a failed step fails the run, nothing is written) or rules "
                 "(the rule planner answers a failed step; every fallback is recorded in scene.report and printed).")
REPLAY_HELP = ("With --backend vlm: replay mode, answers from the response cache only; a miss is an error "
               "(for CI; same as HSM_VLM_CACHE_ONLY=1).")


def _progress_printer() -> Callable[[Any], None]:
    """Per-call progress of the vlm backend on stderr: a line per finished call, and every 10 s of a long one."""
    shown: dict[tuple[str, int], float] = {}

    def show(p: Any) -> None:
        if p.cached:
            return
        if not p.done:
            key = (p.step, p.attempt)
            if p.seconds - shown.get(key, 0.0) < 10.0:
                return
            shown[key] = p.seconds
        print(p.line(), file=sys.stderr, flush=True)

    return show


def _make_planner(backend: str, vlm_config: Optional[Path], deadline: Optional[float], fallback: Optional[str],
                  replay: bool, quiet: bool = False) -> Any:
    from .planner import get_planner
    from .planner.base import ALIASES

    if ALIASES.get(backend, backend) != "vlm":
        given = [name for name, v in (("--vlm-config", vlm_config), ("--vlm-deadline", deadline),
                                      ("--fallback", fallback), ("--vlm-replay", replay or None)) if v is not None]
        if given:
            raise InputError(f"{', '.join(given)} only apply to --backend vlm")
        return get_planner(backend)
    if fallback is not None and fallback not in ("none", "rules"):
        raise InputError(f"--fallback must be none or rules, got {fallback!r}")
    if deadline is not None and deadline <= 0:
        raise InputError(f"--vlm-deadline must be a positive number of seconds, got {deadline:g}")
    return get_planner("vlm", config_path=vlm_config, deadline_s=deadline, fallback=fallback,
                       cache_only=True if replay else None, progress=None if quiet else _progress_printer())


def _end_scene(planner: Any) -> Any:
    """The vlm backend's accounting of the run as a :class:`~hsm.scene.PlannerUsage` (raises a failed step)."""
    if not hasattr(planner, "end_scene"):
        return None
    from .scene import PlannerUsage

    return PlannerUsage.model_validate(planner.end_scene())


def _report_planner(usage: Any, quiet: bool) -> None:
    """Print the fallbacks (always) and the cost line (unless quiet) of a vlm run on stderr."""
    if usage is None:
        return
    for f in usage.fallbacks:
        typer.echo(f"warning: fallback: {f.step}: {f.reason}; answered by the rule planner instead", err=True)
    if not quiet:
        typer.echo(f"vlm: {usage.calls} calls ({usage.cached_calls} from the cache), {usage.prompt_tokens} prompt + "
                   f"{usage.completion_tokens} completion tokens{' (estimated)' if usage.tokens_estimated else ''}, "
                   f"{usage.seconds:.1f} s, ${usage.cost_usd:.4f}, {len(usage.fallbacks)} fallbacks", err=True)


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
    assets_only: bool = typer.Option(False, "--assets-only", help="With --assets: use nothing but the pack; a "
                                     "category it has no asset for is reported as not placed."),
    knowledge: list[Path] = typer.Option([], "--knowledge", help="Knowledge folder (object types, room types, "
                                         "words) merged over the built-in one; repeatable. See docs/knowledge.md."),
    no_views: bool = typer.Option(False, "--no-views", help="Skip the shaded views.png (faster)."),
    vlm_config: Optional[Path] = typer.Option(None, "--vlm-config", help=VLM_CONFIG_HELP),
    vlm_deadline: Optional[float] = typer.Option(None, "--vlm-deadline", help=DEADLINE_HELP),
    fallback: Optional[str] = typer.Option(None, "--fallback", help=FALLBACK_HELP),
    vlm_replay: bool = typer.Option(False, "--vlm-replay", help=REPLAY_HELP),
    settle: bool = typer.Option(False, "--settle", help="Simulate 3 s in MuJoCo and keep the rested poses of small "
                                "objects (recorded in the report)."),
    house: Optional[Path] = typer.Option(None, "--house", help="A floor plan JSON (rooms as polygons with types "
                                         "and doors): furnish every room. See docs/buildings.md."),
    workers: Optional[int] = typer.Option(None, "--workers", "-j", min=1, help="A building's rooms on this many "
                                          "local processes (default 1)."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A building's rooms on dask.distributed: local, "
                                       "local:N or tcp://HOST:PORT."),
) -> None:
    """Generate a scene and write OUT/scene.json, scene.glb, top.png, views.png and hsm.log.

    A text that describes a building (several rooms, or "an apartment with ...") or a --house plan gives a
    building: every room furnished, a floor plan, OUT/rooms/<id>/ for each room.
    """
    from .export import write_outputs
    from .io import check_output_dir
    from .logs import capture_log
    from .pipeline import GenerateOptions, generate as run, validate_text
    from .progress import stage_display
    from .room import load_room

    if house is not None and room is not None:
        _fail("--room gives one room and --house a floor plan of several: give one of them")
    if house is not None or room is None:
        from .building.parse import read_building

        try:
            validate_text(text)
            check_output_dir(out)
            with kb_using(_knowledge_folders(knowledge)):
                building_text = house is not None or read_building(text.strip()) is not None
        except HSMError as e:
            _fail(str(e))
            return
        if building_text:
            if backend != "rules" or assets is not None or vlm_config or vlm_deadline or fallback or vlm_replay:
                _fail("a building is furnished with the rule planner and the built-in assets (the vlm backend "
                      "and --assets apply to one-room scenes)")
            if settle:
                _fail("--settle applies to one-room scenes; run `hsm simulate` on a building's rooms/<id>/ folders")
            options = GenerateOptions(use_motifs=not no_motifs, use_solver=not no_solver,
                                      use_optimizer=not no_optimizer, wall_and_ceiling=not no_wall_ceiling,
                                      extra_objects=not no_extra, knowledge=_knowledge_folders(knowledge))
            _generate_house(text.strip(), out, seed, options, house, workers, dask, no_views, quiet)
            return
    elif workers is not None or dask is not None:
        _fail("-j and --dask furnish the rooms of a building; a --room scene has one room")

    try:
        validate_text(text)
        check_output_dir(out)
        room_obj = load_room(room) if room is not None else None
        from .assets import AssetLibrary

        if assets is not None and not assets.exists():
            raise InputError(f"asset catalogue not found: {assets}")
        if assets_only and assets is None:
            raise InputError("--assets-only needs an asset catalogue (--assets CATALOG)")
        library = AssetLibrary(catalog=assets, assets_only=assets_only) if assets is not None else AssetLibrary()
        planner = _make_planner(backend, vlm_config, vlm_deadline, fallback, vlm_replay, quiet)
        options = GenerateOptions(backend=backend, assets_catalog=str(assets) if assets else None,
                                  assets_only=assets_only,
                                  use_motifs=not no_motifs, use_solver=not no_solver,
                                  use_optimizer=not no_optimizer, wall_and_ceiling=not no_wall_ceiling,
                                  extra_objects=not no_extra, knowledge=_knowledge_folders(knowledge))
        with capture_log() as log_buffer, stage_display(enabled=not quiet) as progress:
            scene = run(text, room=room_obj, seed=seed, options=options, planner=planner, assets=library,
                        progress=progress)
            if settle and scene.objects:
                from .simulate import settle as settle_scene

                progress("settle")
                scene, _ = settle_scene(scene, library)
            views = {} if no_views or not scene.objects else _render_views(scene, library, progress)  # in hsm.log
        if not scene.objects:
            reasons = "; ".join(f"{u.name}: {u.reason}" for u in scene.report.unplaced[:3])
            typer.echo(f"error: nothing could be placed ({reasons or 'no objects'}); nothing written", err=True)
            raise typer.Exit(1)
        paths = write_outputs(scene, out, library, views=False,
                              extra_files={**views, "hsm.log": log_buffer.getvalue().encode("utf-8")})
    except HSMError as e:
        _fail(str(e))
        return
    for u in scene.report.unplaced:  # what was left out, and why, also on stderr
        typer.echo(f"not placed: {u.name} ×{u.requested - u.placed} [{u.stage}] {u.reason}", err=True)
    _report_planner(scene.report.planner, quiet)
    if not quiet:
        n_unplaced = sum(u.requested - u.placed for u in scene.report.unplaced)
        typer.echo(f"{len(scene.objects)} objects placed, {n_unplaced} not placed "
                   f"({scene.room.room_type}); wrote {', '.join(str(p) for p in paths.values())}")


def kb_using(folders: tuple[str, ...]) -> Any:
    from . import knowledge as kb

    return kb.using(folders)


def _generate_house(text: str, out: Path, seed: int, options: Any, house: Optional[Path], workers: Optional[int],
                    dask: Optional[str], no_views: bool, quiet: bool) -> None:
    """A building: plan (or read --house), furnish every room on the chosen executor, check, write."""
    from concurrent.futures import Executor, ProcessPoolExecutor

    from .assets import AssetLibrary
    from .batch import dask_executor
    from .building.house import generate_house
    from .building.plan_file import load_plan
    from .building.write import house_files
    from .io import atomic_write_bytes
    from .logs import capture_log

    try:
        with kb_using(options.knowledge):
            plan, plan_text = load_plan(house) if house is not None else (None, "")
        with contextlib.ExitStack() as stack:
            executor: Executor | None = None
            if dask is not None:
                executor, _name, _n = stack.enter_context(dask_executor(dask, workers))
            elif (workers or 1) > 1:
                executor = stack.enter_context(ProcessPoolExecutor(max_workers=workers))
            with capture_log() as log_buffer:
                result = generate_house(text or plan_text, plan, seed=seed, options=options, executor=executor)
        library = AssetLibrary()
        files = house_files(result.scene, result.rooms, library, views=not no_views, log=log_buffer.getvalue())
    except HSMError as e:
        _fail(str(e))
        return
    for name, data in files.items():
        atomic_write_bytes(out / name, data)
    scene = result.scene
    for u in scene.report.unplaced:
        typer.echo(f"not placed: {u.room_id}: {u.name} ×{u.requested - u.placed} [{u.stage}] {u.reason}", err=True)
    failed = [c for c in scene.report.checks or [] if not c.passed]
    for c in failed:
        typer.echo(f"check failed: {c.name}: {c.detail}", err=True)
    if not quiet:
        typer.echo(f"{scene.room.room_type}: {len(scene.rooms or [])} rooms, {len(scene.doors or [])} doors, "
                   f"{len(scene.objects)} objects; checks {len(scene.report.checks or []) - len(failed)}/"
                   f"{len(scene.report.checks or [])} passed; wrote {out}/scene.json, scene.glb, top.png"
                   f"{'' if no_views else ', views.png'}, rooms/")


def _render_views(scene, library, progress) -> dict[str, bytes]:
    from .render import views_png

    progress("views")
    return {"views.png": views_png(scene, library)}


@app.command()
def plan(
    text: str = typer.Argument(..., help="Scene description."),
    as_json: bool = typer.Option(False, "--json", help="Print the plan as one JSON object."),
    backend: str = typer.Option("rules", "--backend", help="Planner backend: rules (offline) or vlm."),
    vlm_config: Optional[Path] = typer.Option(None, "--vlm-config", help=VLM_CONFIG_HELP),
    usage: bool = typer.Option(False, "--usage", help="With --backend vlm: print token/cost usage on stderr."),
    knowledge: list[Path] = typer.Option([], "--knowledge", help="Knowledge folder merged over the built-in one."),
    vlm_deadline: Optional[float] = typer.Option(None, "--vlm-deadline", help=DEADLINE_HELP),
    fallback: Optional[str] = typer.Option(None, "--fallback", help=FALLBACK_HELP),
    vlm_replay: bool = typer.Option(False, "--vlm-replay", help=REPLAY_HELP),
) -> None:
    """Decompose a description into required objects and relations (no geometry)."""
    from . import knowledge as kb
    from .pipeline import validate_text

    try:
        planner = _make_planner(backend, vlm_config, vlm_deadline, fallback, vlm_replay)
        with kb.using(_knowledge_folders(knowledge)):
            p = planner.decompose(validate_text(text))
        cost = _end_scene(planner)
    except HSMError as e:
        _fail(str(e))
        return
    _report_planner(cost, quiet=not usage)
    for line in p.notes:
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
    jobs_file: Path = typer.Argument(..., help="JSONL: one {\"text\": ..., \"id\"?, \"room\"?, \"seed\"? or "
                                     "\"seeds\"?, \"options\"?} per line."),
    out: Path = typer.Option(..., "-o", "--out", help="Output folder; each job goes to OUT/<id>/, the summary "
                             "to OUT/batch.json."),
    workers: Optional[int] = typer.Option(None, "--workers", "-j", min=1, help="Worker processes (a local pool; "
                                          "with --dask local, the cluster's size). Default 1, or the CPU count "
                                          "for --dask local."),
    dask: Optional[str] = typer.Option(None, "--dask", help="Run on dask.distributed: local, local:N (a "
                                       "LocalCluster of N processes) or a scheduler address tcp://HOST:PORT."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress display, only the final line."),
) -> None:
    """Generate many scenes; jobs already done with the same inputs are skipped, so a re-run resumes.

    Exit status 0 when every job is done or skipped, 1 when any failed, 2 on bad input, 130 when interrupted.
    """
    from concurrent.futures import Executor, ProcessPoolExecutor

    from .batch import SUMMARY_FILE, dask_executor, read_jobs, run_batch
    from .io import check_output_dir
    from .progress import batch_display

    try:
        jobs = read_jobs(jobs_file)
        check_output_dir(out)
    except HSMError as e:
        _fail(str(e))
        return
    with contextlib.ExitStack() as stack:
        try:
            executor: Executor | None
            if dask is not None:
                executor, name, n = stack.enter_context(dask_executor(dask, workers))
            elif (workers or 1) > 1:
                executor = stack.enter_context(ProcessPoolExecutor(max_workers=workers))
                name, n = f"process pool, {workers} workers", workers or 1
            else:
                executor, name, n = None, "in-process", 1
            display = stack.enter_context(batch_display(len(jobs), enabled=not quiet))
            summary = run_batch(jobs, out, executor, on_record=display, executor_name=name, workers=n)
        except HSMError as e:
            _fail(str(e))
            return
        except KeyboardInterrupt:
            typer.echo(f"interrupted; finished scenes are kept, run the same command again to complete the batch "
                       f"(summary in {out / SUMMARY_FILE})", err=True)
            raise typer.Exit(130) from None
    for r in summary.records:
        if r.status == "failed":
            typer.echo(f"failed: {r.id}: {r.error}", err=True)
    typer.echo(f"{summary.done} done, {summary.skipped} skipped, {summary.failed} failed of {summary.jobs} jobs "
               f"on {name} ({summary.scenes_per_minute:.1f} scenes/min); summary in {out / SUMMARY_FILE}")
    if summary.failed:
        raise typer.Exit(1)


@app.command()
def motif(
    text: str = typer.Argument(..., help="Motif description, e.g. 'a stack of five books'."),
    out: Path = typer.Option(..., "-o", "--out", help="Output folder (created; existing files are replaced)."),
    seed: int = typer.Option(0, "--seed", help="Random seed; same inputs + seed = same motif."),
    backend: str = typer.Option("rules", "--backend", help="Planner: rules (offline default) or vlm/openai."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing on success."),
    vlm_config: Optional[Path] = typer.Option(None, "--vlm-config", help=VLM_CONFIG_HELP),
    vlm_deadline: Optional[float] = typer.Option(None, "--vlm-deadline", help=DEADLINE_HELP),
    fallback: Optional[str] = typer.Option(None, "--fallback", help=FALLBACK_HELP),
    vlm_replay: bool = typer.Option(False, "--vlm-replay", help=REPLAY_HELP),
) -> None:
    """Build one scene motif and write OUT/motif.json, OUT/motif.glb and OUT/views.png."""
    from .io import check_output_dir
    from .motifs.generate import generate_motif, write_motif_outputs
    from .planner.motif_seat import PlannerMotifSeat

    try:
        check_output_dir(out)
        planner = _make_planner(backend, vlm_config, vlm_deadline, fallback, vlm_replay, quiet)
        seat = None if backend == "rules" else PlannerMotifSeat(planner)
        result = generate_motif(text, planner=seat, seed=seed)
        cost = _end_scene(planner)  # raises a failed step
        paths = write_motif_outputs(result, out)
    except HSMError as e:
        _fail(str(e))
        return
    _report_planner(cost, quiet)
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
    family: Optional[str] = typer.Option(None, "--family", "-f", help="Draw only the categories of this shape "
                                         "family (see `hsm assets list`)."),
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
        if family is not None and catalog is not None:
            raise HSMError("--family draws procedural categories; it cannot be combined with --catalog")
        items, title, skipped = sheet_items(catalog, seed, family=family)
        for msg in skipped:
            typer.echo(f"warning: {msg}", err=True)
        save_png(contact_sheet(items, columns=columns, tile=tile, title=title), out)
    except HSMError as e:
        _fail(str(e))
        return
    typer.echo(f"drew {len(items)} assets; wrote {out}")


@assets_app.command("list")
def assets_list(
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object."),
    family: Optional[str] = typer.Option(None, "--family", "-f", help="Only the categories of this shape family."),
) -> None:
    """List every category of the knowledge base: its shape family, size prior and placement."""
    from .assets.search import category_table

    try:
        rows = category_table(family)
    except HSMError as e:
        _fail(str(e))
        return
    if as_json:
        typer.echo(json.dumps({"count": len(rows), "families": len({r["family"] for r in rows}), "categories": rows}))
        return
    for r in rows:
        w, h, d = r["size"]["typical"]
        typer.echo(f"{r['category']:<24s} {r['family']:<22s} {r['kind']:<8s} {w:.2f} x {h:.2f} x {d:.2f} m  "
                   f"{r['placement']}")
    typer.echo(f"{len(rows)} categories, {len({r['family'] for r in rows})} shape families")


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
    plot: Optional[Path] = typer.Option(
        None, "--plot", help="Write a PNG with each level, its regions and its rejected candidates (grey)."
    ),
    up: str = typer.Option("auto", "--up", help="Up axis of the file: auto, y or z (glTF is always y)."),
    show_all: bool = typer.Option(
        False,
        "--all",
        help="Also list every rejected candidate with its reason (narrow, low_step, fragment, seen_through_gap, "
        "covered, object_on_surface); with --json under the key 'rejected'.",
    ),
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
        out: dict = {"regions": [{"id": r.id, "height": r.height, "polygon": [list(p) for p in r.polygon],
                                  "holes": [[list(p) for p in h] for h in r.holes],
                                  "clearance": r.clearance, "is_top": r.is_top, "area": r.area}
                                 for r in res.regions]}
        if show_all:
            out["rejected"] = [{"height": d.height, "area": d.area, "centroid": list(d.centroid), "reason": d.reason,
                                "detail": d.detail, "polygon": [list(p) for p in d.polygon],
                                "holes": [[list(p) for p in h] for h in d.holes]} for d in res.dropped]
        typer.echo(json.dumps(out))
        return
    typer.echo(f"{mesh_file.name}: {len(res.regions)} regions, {len(res.dropped)} candidates rejected "
               f"({res.n_faces} faces, {res.n_clusters} clusters)")
    for r in res.regions:
        x = [p[0] for p in r.polygon]
        z = [p[1] for p in r.polygon]
        typer.echo(f"  {r.id}: y={r.height:.3f} m, {r.area:.3f} m², clearance {r.clearance:.3f} m"
                   f"{' (top)' if r.is_top else ''}, x {min(x):.3f}..{max(x):.3f}, z {min(z):.3f}..{max(z):.3f}")
    shown = res.dropped if show_all else [d for d in res.dropped if d.area >= 0.005]
    for d in shown:
        typer.echo(f"  rejected at y={d.height:.3f} m ({d.area * 1e4:.0f} cm², near x={d.centroid[0]:.3f}, "
                   f"z={d.centroid[1]:.3f}): {d.reason}: {d.detail}")
    if len(shown) < len(res.dropped):
        typer.echo(f"  ({len(res.dropped) - len(shown)} rejected candidates under 50 cm² not listed; --all lists them)")
    if plot is not None:
        typer.echo(f"wrote {plot}")


# --- hsm render / view / export-usd: seeing and exporting a generated scene -------------------


@app.command()
def render(
    scene_dir: Path = typer.Argument(..., help="Folder written by `hsm generate` (holds scene.json)."),
    out: Optional[Path] = typer.Option(None, "-o", "--out", help="PNG to write (default SCENE_DIR/views.png)."),
    views: str = typer.Option("corner,corner2,top", "--views", help="Comma-separated: corner, corner2, top, front."),
    size: str = typer.Option("800x600", "--size", help="Size of each view, WIDTHxHEIGHT (the top view is square)."),
    labels: bool = typer.Option(False, "--labels", help="Write object ids on the floor, wall and ceiling objects."),
    renderer: str = typer.Option("auto", "--renderer", help="auto (OpenGL through EGL, else the embree ray cast), "
                                 "gl or raycast."),
    assets: Optional[Path] = typer.Option(None, "--assets", help="Asset catalogue the scene was made with "
                                          "(default: the one recorded in scene.json)."),
) -> None:
    """Shaded perspective views of a scene (near walls and ceiling cut away), headless."""
    from .export.source import library_for, load_scene_dir
    from .io import atomic_write_bytes
    from .render import parse_size, parse_views, render_scene

    try:
        view_names, wh = parse_views(views), parse_size(size)
        if renderer not in ("auto", "gl", "raycast"):
            raise InputError(f"--renderer must be auto, gl or raycast, got {renderer!r}")
        target = out if out is not None else scene_dir / "views.png"
        if target.suffix.lower() != ".png" or target.is_dir():
            raise InputError(f"the output is a PNG file; give a name ending in .png, not {target}")
        scene = load_scene_dir(scene_dir)
        library, warnings = library_for(scene, assets)
        for w in warnings:
            typer.echo(f"warning: {w}", err=True)
        result = render_scene(scene, library, view_names, wh, labels=labels, renderer=renderer)  # type: ignore[arg-type]
        atomic_write_bytes(target, result.png())
    except HSMError as e:
        _fail(str(e))
        return
    typer.echo(f"wrote {target} ({result.image.width}x{result.image.height} px, {result.renderer}, "
               f"{result.seconds:.2f} s)")


@app.command()
def view(
    path: Path = typer.Argument(..., help="A scene folder (scene.json, scene.glb) or a batch folder of them."),
    port: Optional[int] = typer.Option(None, "--port", help="Port on 127.0.0.1 (default 8765, else any free one; "
                                       "0: any free port)."),
    no_browser: bool = typer.Option(False, "--no-browser", help="Only serve; do not open a browser."),
) -> None:
    """Serve an interactive three.js viewer on http://127.0.0.1 (Ctrl-C to stop)."""
    from .viewer import ViewerServer

    try:
        if port is not None and not (0 <= port <= 65535):
            raise InputError(f"--port must be 0..65535, got {port}")
        try:
            server = ViewerServer(path, 8765 if port is None else port)
        except InputError:
            if port is not None:
                raise
            server = ViewerServer(path, 0)
    except HSMError as e:
        _fail(str(e))
        return
    typer.echo(f"hsm viewer: {server.url}  ({len(server.scenes)} scene{'s' if len(server.scenes) != 1 else ''}"
               f" from {path}; Ctrl-C to stop)")
    sys.stdout.flush()
    if not no_browser:
        import webbrowser

        webbrowser.open(server.url)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.close()


@app.command("export-usd")
def export_usd(
    scene_dir: Path = typer.Argument(..., help="Folder written by `hsm generate` (holds scene.json)."),
    out: Path = typer.Option(..., "-o", "--out", help="USD file to write: .usda (text) or .usdc (binary)."),
    up_axis: str = typer.Option("Z", "--up-axis", help="Z (Isaac Sim's default) or Y."),
    dynamic: str = typer.Option("small", "--dynamic", help="Rigid bodies: small (objects on furniture), none or all; "
                                "the rest are static colliders."),
    assets: Optional[Path] = typer.Option(None, "--assets", help="Asset catalogue the scene was made with "
                                          "(default: the one recorded in scene.json)."),
) -> None:
    """Export a scene as USD with materials, colliders and masses (metres, Z-up by default)."""
    from .export.usd import write_usd

    with _export_errors(out):
        axis = up_axis.upper()
        if axis not in ("Y", "Z"):
            raise InputError(f"--up-axis must be Y or Z, got {up_axis!r}")
        if dynamic not in ("small", "none", "all"):
            raise InputError(f"--dynamic must be small, none or all, got {dynamic!r}")
        if out.suffix.lower() not in (".usda", ".usdc", ".usd"):
            raise InputError(f"the USD file must end in .usda, .usdc or .usd, not {out.name!r}")
        scene, library = _load_for_export(scene_dir, assets)
        summary = write_usd(scene, out, library, up_axis=axis, dynamic=dynamic)  # type: ignore[arg-type]
    typer.echo(f"wrote {summary.path}: {summary.objects} objects, {summary.colliders} collision shapes, "
               f"{summary.dynamic} dynamic, {summary.joints} joints, {summary.materials} materials ({axis}-up, metres)")


# --- simulation-ready exports: MJCF, URDF, and a MuJoCo check of the scene ------------------------


@contextlib.contextmanager
def _export_errors(out: Path) -> Iterator[None]:
    """An exporter's clean failures: an ``HSMError`` is its own ``error:`` line, an ``OSError`` says that ``out``
    cannot be written; both exit 2."""
    try:
        yield
    except HSMError as e:
        _fail(str(e))
    except OSError as e:
        _fail(f"cannot write {out}: {e.strerror or e.__class__.__name__}")


def _load_for_export(scene_dir: Path, assets: Optional[Path]):
    from .export.source import library_for, load_scene_dir

    scene = load_scene_dir(scene_dir)
    library, warnings = library_for(scene, assets)
    for w in warnings:
        typer.echo(f"warning: {w}", err=True)
    return scene, library


@app.command("export-mjcf")
def export_mjcf(
    scene_dir: Path = typer.Argument(..., help="Folder written by `hsm generate` (holds scene.json)."),
    out: Path = typer.Option(..., "-o", "--out", help="MJCF file to write (.xml); its meshes/ folder goes beside it."),
    assets: Optional[Path] = typer.Option(None, "--assets", help="Asset catalogue the scene was made with "
                                          "(default: the one recorded in scene.json)."),
) -> None:
    """Export a scene for MuJoCo: free bodies, jointed doors and drawers, masses, inertias, friction (Z-up, metres)."""
    from .export.mjcf import write_mjcf

    with _export_errors(out):
        if out.suffix.lower() != ".xml":
            raise InputError(f"the MJCF file must end in .xml, not {out.name!r}")
        scene, library = _load_for_export(scene_dir, assets)
        model = write_mjcf(scene, out, library)
    for n in model.notes:
        typer.echo(f"note: {n}", err=True)
    typer.echo(f"wrote {out}: {len(model.bodies)} objects, {model.n_free} free bodies, {model.n_joints} joints, "
               f"{len(model.meshes)} meshes (Z-up, metres, degrees)")


@app.command("export-urdf")
def export_urdf(
    scene_dir: Path = typer.Argument(..., help="Folder written by `hsm generate` (holds scene.json)."),
    out: Path = typer.Option(..., "-o", "--out", help="Folder to write: one <id>.urdf per object, meshes/, "
                             "scene.json of poses."),
    assets: Optional[Path] = typer.Option(None, "--assets", help="Asset catalogue the scene was made with."),
) -> None:
    """Export one URDF per object (links, joints, masses, inertias) and the poses that place them (Z-up, metres)."""
    from .export.urdf import write_urdf

    with _export_errors(out):
        if out.exists() and not out.is_dir():
            raise InputError(f"output {out} is a file; give a folder")
        scene, library = _load_for_export(scene_dir, assets)
        summary = write_urdf(scene, out, library)
    typer.echo(f"wrote {out}: {summary.objects} URDF files, {summary.joints} joints, {summary.meshes} meshes "
               f"(Z-up, metres, radians)")


@app.command()
def simulate(
    scene_dir: Path = typer.Argument(..., help="Folder written by `hsm generate` (holds scene.json)."),
    seconds: float = typer.Option(3.0, "--seconds", help="Simulated seconds."),
    shake: bool = typer.Option(False, "--shake", help="Tilt gravity back and forth for the first half."),
    out: Optional[Path] = typer.Option(None, "-o", "--out", help="Report file (default SCENE_DIR/simulation.json)."),
    assets: Optional[Path] = typer.Option(None, "--assets", help="Asset catalogue the scene was made with."),
    as_json: bool = typer.Option(False, "--json", help="Print the report as JSON."),
) -> None:
    """Run the scene in MuJoCo and report, per object, how far it moved and turned, and what fell, slid or tipped."""
    from .io import atomic_write_text
    from .simulate import simulate as run_sim

    try:
        if not (0 < seconds <= 600):
            raise InputError(f"--seconds must be in (0, 600], got {seconds}")
        scene, library = _load_for_export(scene_dir, assets)
        target = out or ((scene_dir if scene_dir.is_dir() else scene_dir.parent) / "simulation.json")
        if target.is_dir():
            raise InputError(f"output {target} is a folder; give a file name")
        report = run_sim(scene, library, seconds=seconds, shake=shake).report
        atomic_write_text(target, report.model_dump_json(indent=1) + "\n")
    except HSMError as e:
        _fail(str(e))
        return
    except OSError as e:
        _fail(f"cannot write the report: {e.strerror or e.__class__.__name__}")
        return
    if as_json:
        typer.echo(report.model_dump_json(indent=1))
        return
    for o in report.objects:
        moved = "n/a" if o.moved_m is None else f"{o.moved_m * 100:.1f} cm"
        turned = "n/a" if o.turned_deg is None else f"{o.turned_deg:.1f}°"
        typer.echo(f"{o.id:<28} {o.verdict:<9} moved {moved:>9}  turned {turned:>7}")
    bad = report.unstable()
    for verdict in ("exploded", "sank", "fell", "tipped", "slid", "turned"):
        names = [o.id for o in bad if o.verdict == verdict]
        if names:
            typer.echo(f"{verdict}: {', '.join(names)}")
    state = "EXPLODED (non-finite or far outside the room)" if report.exploded else \
        f"{report.stable}/{report.free_bodies} free bodies stable ({report.stable_share * 100:.1f} %)"
    typer.echo(f"{report.seconds:g} s{' with shaking' if shake else ''}: {state}, {report.joints} joints; "
               f"wrote {target}")


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(130)


if __name__ == "__main__":
    main()

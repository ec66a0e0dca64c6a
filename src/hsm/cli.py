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


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(130)


if __name__ == "__main__":
    main()

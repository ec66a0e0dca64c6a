"""Progress display of the pipeline's levels on stderr (rich)."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console


@contextmanager
def stage_display(enabled: bool = True) -> Iterator[Callable[[str], None]]:
    """Yield a ``progress(stage_name)`` callback that shows each level as it runs.

    On a terminal a spinner names the running stage and each finished stage is
    printed with its time; when stderr is not a terminal nothing is shown.
    """
    console = Console(stderr=True)
    if not enabled or not console.is_terminal:
        yield lambda _name: None
        return
    state: dict[str, float | str | None] = {"name": None, "t": 0.0}

    def finish() -> None:
        if state["name"] is not None:
            console.print(f"  [green]✓[/green] {state['name']} [dim]{time.perf_counter() - state['t']:.1f} s[/dim]")

    with console.status("starting") as status:
        def progress(name: str) -> None:
            finish()
            state["name"], state["t"] = name, time.perf_counter()
            status.update(f"[bold]{name}[/bold]")

        yield progress
        finish()


@contextmanager
def batch_display(total: int, enabled: bool = True) -> Iterator[Callable[..., None]]:
    """Yield ``on_record(record, finished, total)`` for :func:`hsm.batch.run_batch`.

    On a terminal: a progress bar with the failed count and the scenes per minute; otherwise
    one line per finished job on stderr (CI logs).
    """
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    console = Console(stderr=True)
    if not enabled:
        yield lambda *_args: None
        return
    t0 = time.perf_counter()
    counts = {"done": 0, "failed": 0}

    def rate() -> str:
        dt = time.perf_counter() - t0
        return f"{60 * counts['done'] / dt:.1f} scenes/min" if counts["done"] and dt > 0 else ""

    if not console.is_terminal:
        def line(rec, finished: int, n: int) -> None:
            counts[rec.status] = counts.get(rec.status, 0) + 1
            what = (f"{rec.objects} objects, {rec.seconds:.1f} s" if rec.status == "done" else
                    rec.error if rec.status == "failed" else "")
            console.print(f"[{finished}/{n}] {rec.id}: {rec.status}" + (f" ({what})" if what else ""),
                          highlight=False, markup=False, soft_wrap=True)

        yield line
        return
    with Progress(TextColumn("batch"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TextColumn("{task.fields[info]}"), console=console, transient=False) as bar:
        task = bar.add_task("batch", total=total, info="")

        def update(rec, finished: int, n: int) -> None:
            counts[rec.status] = counts.get(rec.status, 0) + 1
            info = ", ".join(x for x in (rate(), f"{counts['failed']} failed" if counts["failed"] else "") if x)
            bar.update(task, completed=finished, info=info)
            if rec.status == "failed":
                bar.console.print(f"  failed: {rec.id}: {rec.error}", highlight=False, markup=False)

        yield update

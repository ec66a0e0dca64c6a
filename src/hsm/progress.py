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

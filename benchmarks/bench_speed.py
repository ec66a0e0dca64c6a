"""Speed of whole ``hsm`` processes, this tree against another git ref: CPU seconds (user + sys), wall, memory.

    .venv/bin/python benchmarks/bench_speed.py [--vs GIT_REF] [--rounds 3] [--rooms 20]
        [--only help,plan,rooms,restaurant,house] [--scaling] [--out DIR] [--no-views]

Every case runs as its own process (``hsm`` with ``PYTHONPATH`` at the tree's ``src``), timed with ``wait4``: CPU is
the child's user + system seconds, peak memory its maximum resident set. With ``--vs`` the ref is checked out into
a temporary ``git worktree`` and each case runs in alternating pairs (this tree first, then the ref first on the
next round), so a change in the machine's load hits both sides alike. It prints the median CPU and wall seconds
of each side and their ratio, for ``hsm --help``, ``hsm plan``, the typical rooms (each room's median, then the
median and the largest over rooms), the 25-table restaurant and a 5-room house (skipped until houses exist).

``--scaling`` adds restaurants of growing table counts (about 50, 100, 200 and 400 objects) with their object
count, CPU seconds, peak memory and CPU per object, for this tree only. ``--out DIR`` keeps every scene folder
(``DIR/this/<case>``, ``DIR/ref/<case>``) for ``benchmarks/compare_scenes.py``.

CPU seconds, not wall, are the measure on a shared machine; the table records the machine (CPU model, cores) and
its load average before and after. Targets (issue 24): ``--help`` <= 0.3 s, the median room <= 3 s and none over
10 s, the restaurant <= 30 s and <= 1 GB, growth close to linear.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import signal
import statistics
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
SHARED_ROOMS = ROOT.parent / "shared" / "prompts" / "dev_scenes.jsonl"
ROOMS40 = HERE / "data" / "rooms40.jsonl"
PLAN_TEXT = "A bedroom with a double bed, two nightstands with a lamp on each, a wardrobe and a desk with a chair."
RESTAURANT = "A restaurant with 25 tables and four chairs per table."
HOUSE: str | None = None
"""A 5-room house description, once ``hsm`` builds houses (the case is skipped while this is None)."""
SCALING_TABLES = (3, 6, 13, 27)
"""Restaurant table counts that give about 50, 100, 200 and 400 objects."""


@dataclass
class Run:
    cpu: float
    wall: float
    peak_mb: float
    rc: int
    objects: int | None = None


@dataclass
class Case:
    name: str
    args: list[str]
    out: bool = False
    """Whether the case writes a scene folder (``-o DIR``)."""
    runs: dict[str, list[Run]] = field(default_factory=dict)


def _hsm() -> str:
    exe = Path(sys.executable).with_name("hsm")
    return str(exe) if exe.exists() else "hsm"


def typical_rooms(n: int) -> list[tuple[str, str]]:
    """``(id, text)`` of ``n`` typical rooms: the shared dev scenes where present, then the benchmark's 40 rooms."""
    rows: list[tuple[str, str]] = []
    for path in (SHARED_ROOMS, ROOMS40):
        if path.is_file():
            for line in path.read_text().splitlines():
                if line.strip():
                    d = json.loads(line)
                    rows.append((d["id"], d["text"]))
    return rows[:n]


def run_once(src: Path, args: list[str], out: Path | None) -> Run:
    """One ``hsm`` process with ``PYTHONPATH=src``; its CPU (user + sys), wall and peak memory from ``wait4``."""
    import time

    env = {**os.environ, "PYTHONPATH": str(src)}
    cmd = [_hsm(), *args, *(["-o", str(out)] if out is not None else [])]
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        cmd, cwd=tempfile.gettempdir(), env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    try:
        _, status, usage = os.wait4(proc.pid, 0)
    except BaseException:  # interrupted: take the child down with us
        proc.kill()
        proc.wait()
        raise
    wall = time.perf_counter() - t0
    objects = None
    if out is not None and (out / "scene.json").is_file():
        objects = len(json.loads((out / "scene.json").read_text())["objects"])
    return Run(
        cpu=usage.ru_utime + usage.ru_stime,
        wall=wall,
        peak_mb=usage.ru_maxrss / 1024.0,
        rc=os.waitstatus_to_exitcode(status),
        objects=objects,
    )


def machine() -> str:
    model = platform.processor() or "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, Python {platform.python_version()}"


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def checkout(ref: str, where: Path) -> Path:
    """``ref`` checked out (detached) into ``where`` with ``git worktree add``; its ``src``."""
    subprocess.run(
        ["git", "-C", str(ROOT), "worktree", "add", "--detach", str(where), ref],
        check=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    return where / "src"


def run_cases(cases: list[Case], sides: dict[str, Path], rounds: int, keep: Path | None, scratch: Path) -> None:
    names = list(sides)
    for r in range(rounds):
        for case in cases:
            order = names if r % 2 == 0 else names[::-1]
            for side in order:
                out = None
                if case.out:
                    base = keep if keep is not None and r == 0 else scratch
                    out = base / side / case.name
                run = run_once(sides[side], case.args, out)
                case.runs.setdefault(side, []).append(run)
                print(
                    f"  round {r + 1} {side:<4} {case.name:<14} {run.cpu:6.2f} s CPU {run.wall:6.2f} s wall "
                    f"{run.peak_mb:6.0f} MB rc {run.rc}",
                    file=sys.stderr,
                    flush=True,
                )


def _med(runs: list[Run], attr: str) -> float:
    return statistics.median(getattr(x, attr) for x in runs)


def report(cases: list[Case], sides: list[str]) -> list[str]:
    lines = []
    head = f"| case | {' | '.join(f'{s} CPU s | {s} wall s' for s in sides)} |"
    if len(sides) == 2:
        head += " CPU ratio |"
    lines += [head, "|" + "---|" * (head.count("|") - 1)]
    rooms = [c for c in cases if c.name.startswith("room:")]
    for c in [c for c in cases if not c.name.startswith("room:")]:
        cells = [f"{_med(c.runs[s], 'cpu'):.2f} | {_med(c.runs[s], 'wall'):.2f}" for s in sides]
        row = f"| {c.name} | {' | '.join(cells)} |"
        if len(sides) == 2:
            row += f" {_med(c.runs[sides[0]], 'cpu') / _med(c.runs[sides[1]], 'cpu'):.2f} |"
        mem = " ".join(f"{s} {max(x.peak_mb for x in c.runs[s]):.0f} MB" for s in sides)
        lines.append(row + f" ({mem})")
    if rooms:
        for label, pick in (("rooms median", statistics.median), ("rooms max", max)):
            cells = []
            for s in sides:
                cells.append(
                    f"{pick(_med(c.runs[s], 'cpu') for c in rooms):.2f} | "
                    f"{pick(_med(c.runs[s], 'wall') for c in rooms):.2f}"
                )
            row = f"| {label} ({len(rooms)}) | {' | '.join(cells)} |"
            if len(sides) == 2:
                a = pick(_med(c.runs[sides[0]], "cpu") for c in rooms)
                b = pick(_med(c.runs[sides[1]], "cpu") for c in rooms)
                row += f" {a / b:.2f} |"
            lines.append(row)
    failed = [f"{c.name} ({s})" for c in cases for s in sides if any(x.rc != 0 for x in c.runs[s])]
    if failed:
        lines.append(f"non-zero exit: {', '.join(failed)}")
    return lines


def scaling(src: Path, scratch: Path) -> list[str]:
    lines = ["| tables | objects | CPU s | wall s | peak MB | CPU ms per object |", "|---|---|---|---|---|---|"]
    for n in SCALING_TABLES:
        text = f"A restaurant with {n} tables and four chairs per table."
        run = run_once(src, ["generate", text, "--seed", "0"], scratch / f"scale{n}")
        objs = run.objects or 0
        per = 1000 * run.cpu / objs if objs else float("nan")
        lines.append(f"| {n} | {objs} | {run.cpu:.2f} | {run.wall:.2f} | {run.peak_mb:.0f} | {per:.1f} |")
        print(f"  scaling {n} tables: {objs} objects {run.cpu:.2f} s CPU", file=sys.stderr, flush=True)
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vs", metavar="GIT_REF", help="compare against this git ref (alternating pairs)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--rooms", type=int, default=20, help="how many typical rooms")
    ap.add_argument("--only", default="help,plan,rooms,restaurant,house")
    ap.add_argument("--scaling", action="store_true", help="restaurants of about 50..400 objects (this tree)")
    ap.add_argument("--no-views", action="store_true", help="generate without views.png")
    ap.add_argument("--out", type=Path, help="keep the first round's scene folders here")
    args = ap.parse_args(argv)
    signal.signal(signal.SIGTERM, lambda signum, _frame: sys.exit(128 + signum))  # so the worktree is removed
    only = set(args.only.split(","))
    views = ["--no-views"] if args.no_views else []
    cases: list[Case] = []
    if "help" in only:
        cases.append(Case("--help", ["--help"]))
    if "plan" in only:
        cases.append(Case("plan", ["plan", PLAN_TEXT]))
    if "rooms" in only:
        cases += [
            Case(f"room:{rid}", ["generate", text, "--seed", "0", *views], out=True)
            for rid, text in typical_rooms(args.rooms)
        ]
    if "restaurant" in only:
        cases.append(Case("restaurant", ["generate", RESTAURANT, "--seed", "0", *views], out=True))
    if "house" in only and HOUSE is not None:
        cases.append(Case("house", ["generate", HOUSE, "--seed", "0", *views], out=True))
    print(f"machine: {machine()}; load average before: {load()}")
    with tempfile.TemporaryDirectory(prefix="hsm-bench-speed-") as tmp:
        scratch = Path(tmp)
        sides = {"this": ROOT / "src"}
        if args.vs:
            sides["ref"] = checkout(args.vs, scratch / "ref-tree")
        try:
            run_cases(cases, sides, args.rounds, args.out, scratch / "runs")
            if cases:
                print(f"\nmedians of {args.rounds} rounds" + (f", this tree against {args.vs}" if args.vs else ""))
                print("\n".join(report(cases, list(sides))))
                if any(c.name.startswith("room:") for c in cases):
                    print(
                        "\nper room (CPU s): "
                        + ", ".join(
                            f"{c.name[5:]} " + "/".join(f"{_med(c.runs[s], 'cpu'):.2f}" for s in sides)
                            for c in cases
                            if c.name.startswith("room:")
                        )
                    )
            if args.scaling:
                print("\nscaling (this tree, one run each):")
                print("\n".join(scaling(sides["this"], scratch / "scaling")))
        finally:
            if args.vs:
                subprocess.run(
                    ["git", "-C", str(ROOT), "worktree", "remove", "--force", str(scratch / "ref-tree")],
                    check=False,
                    stdout=subprocess.DEVNULL,
                    stderr=subprocess.DEVNULL,
                )
    print(f"load average after: {load()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

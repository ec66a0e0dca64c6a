"""Large rooms: hundreds of objects from arrangement phrases, with aisles and a way in from the door.

    .venv/bin/python benchmarks/bench_large.py [--out DIR] [--docs]

Each scene runs as its own ``hsm generate`` process (the embedded default), timed, with its peak
memory (the child's max resident set size from ``wait4``). Targets (issue 12): every requested
object placed, <= 60 s and <= 2 GB for 300 objects on 2 cores. ``--docs`` copies each top view to
``docs/large/<id>.png``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

SCENES = [
    ("lecture_hall", "A lecture hall with 120 seats in 8 rows facing a lectern and a projection screen."),
    ("restaurant", "A restaurant with 25 tables and four chairs per table."),
    (
        "library",
        "A public library with 12 bookshelves in rows, six study tables with four chairs each and a "
        "librarian's desk by the entrance.",
    ),
    (
        "supermarket",
        "A supermarket with 16 gondola shelves in rows, three checkout counters by the door and "
        "refrigerated displays along the walls.",
    ),
    ("open_office", "An open-plan office with 30 desks in a grid, each with an office chair and a monitor."),
]


def _hsm() -> str:
    exe = Path(sys.executable).with_name("hsm")
    return str(exe) if exe.exists() else "hsm"


def run_one(text: str, out: Path) -> dict:
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [_hsm(), "generate", text, "-o", str(out), "--seed", "0"],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
    )
    _, status, usage = os.wait4(proc.pid, 0)
    dt = time.perf_counter() - t0
    log = proc.stdout.read().decode() if proc.stdout else ""
    rc = os.waitstatus_to_exitcode(status)
    row = {"rc": rc, "seconds": dt, "peak_mb": usage.ru_maxrss / 1024.0, "cpu_s": usage.ru_utime + usage.ru_stime}
    if rc == 0:
        scene = json.loads((out / "scene.json").read_text())
        row["objects"] = len(scene["objects"])
        row["floor"] = sum(o.get("level") == "floor" for o in scene["objects"])
        row["unplaced"] = sum(u["requested"] - u["placed"] for u in scene["report"]["unplaced"])
        row["room"] = scene["room"].get("room_type") or "?"
    else:
        row["error"] = log.strip().splitlines()[-1:] or ["?"]
    return row


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--docs", action="store_true", help="copy the top views to docs/large/")
    args = ap.parse_args(argv)
    base = args.out or Path(tempfile.mkdtemp(prefix="hsm-large-"))
    print(
        f"{'scene':14} {'room type':18} {'objects':>7} {'floor':>5} {'unplaced':>8} {'wall s':>6} {'cpu s':>6} "
        f"{'peak MB':>7}"
    )
    for sid, text in SCENES:
        row = run_one(text, base / sid)
        if row["rc"] != 0:
            print(f"{sid:14} FAILED rc={row['rc']}: {row['error'][0]}")
            continue
        print(
            f"{sid:14} {row['room'][:18]:18} {row['objects']:7d} {row['floor']:5d} {row['unplaced']:8d} "
            f"{row['seconds']:6.1f} {row['cpu_s']:6.1f} {row['peak_mb']:7.0f}"
        )
        if args.docs:
            dest = ROOT / "docs" / "large"
            dest.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(base / sid / "top.png", dest / f"{sid}.png")
    print(f"\nscenes in {base}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

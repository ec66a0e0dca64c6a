"""Large rooms: hundreds of objects from arrangement phrases, with aisles and a way in from the door.

    .venv/bin/python benchmarks/bench_large.py [--out DIR] [--docs]

Each scene runs as its own ``hsm generate`` process (the embedded default), timed, with its peak
memory (the child's max resident set size from ``wait4``). Targets (issue 12): every requested
object placed, <= 60 s and <= 2 GB for 300 objects on 2 cores, aisles and a path from the door. Besides time and
memory it prints NAV (SceneEval's share of free floor reachable from the door), how many seats, tables, desks and
appliances a 0.8 m walkway from the door reaches (seats inside a row are reached along the row, not by the
walkway) and the doors whose clearance is blocked. ``--docs`` copies each top view to ``docs/large/<id>.png``.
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
    ("conference_hall", "A conference hall with 200 chairs in rows and a podium"),
    ("square_table", "a square table with two chairs on each long side and one on each short side"),
]
"""The issue's five large rooms, then its two checks (200 chairs in rows with a podium; six chairs at a table)."""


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
        row.update(_walkable(out))
    else:
        row["error"] = log.strip().splitlines()[-1:] or ["?"]
    return row


def _walkable(out: Path) -> dict:
    """NAV (SceneEval's share of free floor reachable from the door), the seats, tables, desks and appliances a
    0.8 m walkway from the door reaches, and the doors whose clearance is blocked."""
    from hsm.evaluate.geometry import build_eval_scene
    from hsm.evaluate.openings import walkway_access
    from hsm.evaluate.plausibility import door_occlusion, navigability
    from hsm.export.sceneeval import load_scene_dir

    es = build_eval_scene(load_scene_dir(out))
    walk = walkway_access(es)
    doors = door_occlusion(es)
    return {
        "nav": navigability(es)[0],
        "walk": (sum(walk.values()), len(walk)),
        "doors_blocked": sum(v > 0.5 for v in doors.values()),
    }


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--docs", action="store_true", help="copy the top views to docs/large/")
    args = ap.parse_args(argv)
    base = args.out or Path(tempfile.mkdtemp(prefix="hsm-large-"))
    sys.path.insert(0, str(ROOT / "src"))
    print(
        f"{'scene':16} {'room type':18} {'objects':>7} {'floor':>5} {'unplaced':>8} {'wall s':>6} {'cpu s':>6} "
        f"{'peak MB':>7} {'NAV':>6} {'reached':>9} {'doors blocked':>13}"
    )
    for sid, text in SCENES:
        row = run_one(text, base / sid)
        if row["rc"] != 0:
            print(f"{sid:16} FAILED rc={row['rc']}: {row['error'][0]}")
            continue
        reached = f"{row['walk'][0]}/{row['walk'][1]}"
        print(
            f"{sid:16} {row['room'][:18]:18} {row['objects']:7d} {row['floor']:5d} {row['unplaced']:8d} "
            f"{row['seconds']:6.1f} {row['cpu_s']:6.1f} {row['peak_mb']:7.0f} {row['nav']:6.3f} {reached:>9} "
            f"{row['doors_blocked']:>13d}"
        )
        if args.docs:
            dest = ROOT / "docs" / "large"
            dest.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(base / sid / "top.png", dest / f"{sid}.png")
    print(f"\nscenes in {base}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

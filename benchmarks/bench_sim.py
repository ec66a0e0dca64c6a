"""Simulation-ready scenes: the room benchmark's scenes in MuJoCo, 3 s of gravity each.

    .venv/bin/python benchmarks/bench_sim.py [--only r01,r05] [--limit N] [--large] [--seconds 3] [--shake]

The rooms are ``benchmarks/data/rooms40.jsonl`` (those of ``bench_rooms.py``), generated with seed 0,
plus a bedroom and a kitchen; ``--large`` adds a restaurant of 25 tables with four chairs each (over
100 objects). Per scene it prints the objects, free bodies, joints, the stable share (moved < 2 cm and
turned < 5° after the run), what was not stable, and the CPU seconds of the MJCF export (including the
model compile) and of the simulation.

Targets (issue 23): >= 99.5 % of free bodies stable across the scenes, nothing falls through
anything; export + 3 s simulation of a 100-object scene <= 20 s of CPU.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "src"))

from hsm import generate  # noqa: E402
from hsm.assets import AssetLibrary  # noqa: E402
from hsm.simulate import simulate  # noqa: E402

EXTRA = [
    {
        "id": "bed",
        "text": "A bedroom with a double bed, two nightstands with a lamp on each, a wardrobe, a dresser, "
        "a desk with a chair and a mug on the desk.",
    },
    {
        "id": "kit",
        "text": "A kitchen with a refrigerator, an oven, a dishwasher, counters along the walls, a kitchen "
        "island with three stools, a microwave on the counter, a kettle, plates and cups.",
    },
]
LARGE = {
    "id": "big",
    "text": "A restaurant with 25 tables and four chairs per table, a plate and a glass on each table.",
}


def run_one(room: dict, seconds: float, shake: bool) -> dict:
    scene = generate(room["text"], seed=0)
    lib = AssetLibrary()
    t0 = time.process_time()
    result = simulate(scene, lib, seconds=seconds, shake=shake)
    rep = result.report
    return {
        "id": room["id"],
        "room_type": scene.room.room_type,
        "objects": len(scene.objects),
        "free": rep.free_bodies,
        "joints": rep.joints,
        "stable": rep.stable,
        "share": rep.stable_share,
        "exploded": rep.exploded,
        "unstable": [f"{o.id}:{o.verdict}" for o in rep.unstable()],
        "export_s": result.export_seconds,
        "sim_s": result.sim_seconds,
        "total_s": time.process_time() - t0,
    }


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", default="")
    ap.add_argument("--limit", type=int, default=0, help="Only the first N rooms of the list.")
    ap.add_argument("--large", action="store_true")
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--shake", action="store_true")
    args = ap.parse_args(argv)
    rooms = [json.loads(x) for x in (HERE / "data" / "rooms40.jsonl").read_text().splitlines() if x.strip()]
    rooms = rooms + EXTRA
    if args.only:
        keep = set(args.only.split(","))
        rooms = [r for r in rooms if r["id"] in keep]
    if args.limit:
        rooms = rooms[: args.limit]
    if args.large:
        rooms.append(LARGE)
    print(
        f"{'id':4} {'room type':18} {'obj':>4} {'free':>4} {'jnt':>4} {'stable':>7} {'exp s':>6} {'sim s':>6}  "
        f"not stable"
    )
    rows = []
    for r in rooms:
        x = run_one(r, args.seconds, args.shake)
        rows.append(x)
        print(
            f"{x['id']:4} {x['room_type'][:18]:18} {x['objects']:4d} {x['free']:4d} {x['joints']:4d} "
            f"{x['share']:7.1%} {x['export_s']:6.2f} {x['sim_s']:6.2f}  "
            f"{'EXPLODED ' if x['exploded'] else ''}{', '.join(x['unstable'])}",
            flush=True,
        )
    free = sum(x["free"] for x in rows)
    stable = sum(x["stable"] for x in rows)
    print(
        f"\n{len(rows)} scenes, {free} free bodies, {stable} stable ({stable / max(free, 1):.2%}; target >= 99.5 %), "
        f"{sum(x['joints'] for x in rows)} joints, {sum(x['exploded'] for x in rows)} exploded; "
        f"export + sim CPU: max {max(x['export_s'] + x['sim_s'] for x in rows):.1f} s "
        f"(largest scene: {max(rows, key=lambda x: x['objects'])['objects']} objects, "
        f"{max(rows, key=lambda x: x['objects'])['export_s'] + max(rows, key=lambda x: x['objects'])['sim_s']:.1f} s;"
        f" target <= 20 s for 100 objects)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

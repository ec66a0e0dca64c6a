"""Any room, any object: 40 room descriptions (35 outside the home) against object lists written beforehand.

    .venv/bin/python benchmarks/bench_rooms.py [--out DIR] [--only r05,r11]

The descriptions and their expected kinds of objects are ``benchmarks/data/rooms40.jsonl``; they
were written before this benchmark was first run and are not tuned to it. Per room it prints:

* ``type``: the room type the planner names, and whether it is the expected one;
* ``kinds``: the share of expected kinds present among the *placed* objects (an expected noun is
  looked up in the knowledge base; a placed object counts when its category is that one, a narrower
  or a broader one);
* ``box`` / ``subst``: placed objects that are a plain box, or a different category standing in;
* ``approx``: objects placed with an approximate shape (a noun the knowledge base does not know);
* objects, seconds.

Targets (issue 11): the type named right, kinds >= 70 %, no box and no substitute, for every room.
A second table runs the planner over many phrasings of one request and reports how stable the plan is.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "src"))

from hsm import generate, knowledge  # noqa: E402
from hsm.planner.parse import parse  # noqa: E402

PHRASINGS = [
    "A bedroom with a double bed, two nightstands and a wardrobe.",
    "A bedroom containing a double bed, a wardrobe and two nightstands.",
    "Bedroom: double bed, 2 nightstands, wardrobe.",
    "In the bedroom there is a double bed with two nightstands, plus a wardrobe.",
    "A double bed flanked by two nightstands, and a wardrobe, in a bedroom.",
    "I'd like a bedroom that has a double bed, a pair of nightstands and one wardrobe.",
    "A cozy bedroom featuring a double bed, two bedside tables and a closet.",
    "Please make a bedroom: one double bed, two night stands, a wardrobe.",
    "A bedroom with two nightstands beside a double bed and a wardrobe against the wall.",
    "A simple bedroom, with a wardrobe, a double bed and two nightstands next to the bed.",
]
PHRASING_TARGET = {"bed": 1, "nightstand": 2, "wardrobe": 1}


def _kind_present(kb: knowledge.KnowledgeBase, noun: str, placed: set[str]) -> bool:
    name = kb.lookup(noun) or kb.head_lookup(noun)[0] or kb.compound_lookup(noun)[0]
    if name is None:
        return noun.replace(" ", "_") in placed
    for c in placed:
        if c == name or (c in kb and (kb.is_a(c, name) or kb.is_a(name, c))):
            return True
    return False


def run(rooms: list[dict], out: Path | None) -> list[dict]:
    kb = knowledge.current()
    rows = []
    for r in rooms:
        t0 = time.perf_counter()
        scene = generate(r["text"], seed=0)
        dt = time.perf_counter() - t0
        placed = {o.category for o in scene.objects}
        kinds = [_kind_present(kb, n, placed) for n in r["expected"]]
        box = [o.id for o in scene.objects if o.asset.source == "box" or o.asset.id == "plain_box"]
        subst = [o.id for o in scene.objects if o.asset.substituted_from]
        approx = sorted({o.category for o in scene.objects if o.category not in kb})
        got = scene.room.room_type
        # the expected type, one of its names, or a kind of it ("open plan office" is an "office")
        named = kb.rooms.get(got) is not None and (
            got == r["room_type"] or kb.room_aliases.get(r["room_type"]) == got or got.endswith(" " + r["room_type"])
        )
        rows.append(
            {
                "id": r["id"],
                "room_type": scene.room.room_type,
                "type_ok": named,
                "kinds": sum(kinds) / len(kinds),
                "missing": [n for n, ok in zip(r["expected"], kinds, strict=False) if not ok],
                "box": len(box),
                "subst": len(subst),
                "approx": approx,
                "objects": len(scene.objects),
                "unplaced": sum(u.requested - u.placed for u in scene.report.unplaced),
                "seconds": dt,
            }
        )
        if out is not None:
            d = out / r["id"]
            d.mkdir(parents=True, exist_ok=True)
            scene.save(d / "scene.json")
    return rows


def stability() -> dict:
    plans = []
    for t in PHRASINGS:
        counts: dict[str, int] = {}
        for o in parse(t).objects:
            counts[o.name] = counts.get(o.name, 0) + o.amount
        plans.append(counts)
    exact = sum(p == PHRASING_TARGET for p in plans)
    return {"phrasings": len(plans), "exact": exact, "plans": plans}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--only", default="")
    args = ap.parse_args(argv)
    rooms = [json.loads(x) for x in (HERE / "data" / "rooms40.jsonl").read_text().splitlines() if x.strip()]
    if args.only:
        keep = set(args.only.split(","))
        rooms = [r for r in rooms if r["id"] in keep]
    rows = run(rooms, args.out)
    print(
        f"{'id':4} {'room type':18} {'ok':2} {'kinds':>5} {'box':>3} {'sub':>3} {'obj':>4} {'s':>5}  missing / approx"
    )
    for x in rows:
        extra = ", ".join(x["missing"]) + (f" | approx: {', '.join(x['approx'])}" if x["approx"] else "")
        print(
            f"{x['id']:4} {x['room_type'][:18]:18} {'y' if x['type_ok'] else 'n':2} {x['kinds']:5.0%} "
            f"{x['box']:3d} {x['subst']:3d} {x['objects']:4d} {x['seconds']:5.1f}  {extra}"
        )
    ok = [x for x in rows if x["type_ok"] and x["kinds"] >= 0.7 and not x["box"] and not x["subst"]]
    print(
        f"\nrooms meeting every target: {len(ok)}/{len(rows)}; type named right {sum(x['type_ok'] for x in rows)}"
        f"/{len(rows)}; mean kinds {statistics.mean(x['kinds'] for x in rows):.0%}; rooms with >=70 % kinds "
        f"{sum(x['kinds'] >= 0.7 for x in rows)}; boxes {sum(x['box'] for x in rows)}; substitutes "
        f"{sum(x['subst'] for x in rows)}; median {statistics.median(x['seconds'] for x in rows):.1f} s per room"
    )
    st = stability()
    print(
        f"\nplanner stability: {st['exact']}/{st['phrasings']} phrasings of one request give exactly {PHRASING_TARGET}"
    )
    for t, p in zip(PHRASINGS, st["plans"], strict=False):
        if p != PHRASING_TARGET:
            print(f"  differs: {t!r} -> {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

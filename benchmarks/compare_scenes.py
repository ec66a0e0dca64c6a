"""Byte comparison of two output folders of ``hsm generate`` runs (one sub-folder per scene).

    .venv/bin/python benchmarks/compare_scenes.py BEFORE_DIR AFTER_DIR [--files scene.json,scene.glb]

For every scene folder present in both it prints ``same`` or ``DIFFERS`` per file, and for a differing
scene.json the first differing object. Exit status 1 when any compared file differs, so a speed change
that moves a scene cannot go unnoticed.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def first_difference(a: Path, b: Path) -> str:
    """A short description of where two scene.json files part: the object count or the first object that differs."""
    sa, sb = json.loads(a.read_text()), json.loads(b.read_text())
    oa, ob = sa.get("objects", []), sb.get("objects", [])
    if len(oa) != len(ob):
        return f"{len(oa)} objects vs {len(ob)}"
    for x, y in zip(oa, ob, strict=True):
        if x != y:
            keys = sorted(k for k in set(x) | set(y) if x.get(k) != y.get(k))
            return f"object {x.get('id')}: {', '.join(keys)}"
    keys = sorted(k for k in set(sa) | set(sb) if sa.get(k) != sb.get(k))
    return f"top-level {', '.join(keys)}"


def compare(before: Path, after: Path, files: list[str]) -> list[tuple[str, str, bool, str]]:
    """``(scene, file, same, note)`` for each scene folder in both and each of ``files`` present in both."""
    rows = []
    for d in sorted(p for p in before.iterdir() if p.is_dir() and (after / p.name).is_dir()):
        for f in files:
            a, b = d / f, after / d.name / f
            if not (a.is_file() and b.is_file()):
                continue
            same = a.read_bytes() == b.read_bytes()
            note = "" if same or f != "scene.json" else first_difference(a, b)
            rows.append((d.name, f, same, note))
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("before", type=Path)
    ap.add_argument("after", type=Path)
    ap.add_argument("--files", default="scene.json", help="comma-separated file names to compare")
    args = ap.parse_args(argv)
    rows = compare(args.before, args.after, [f for f in args.files.split(",") if f])
    for scene, f, same, note in rows:
        print(f"{scene:<24} {f:<12} {'same' if same else 'DIFFERS'} {note}")
    n_diff = sum(not r[2] for r in rows)
    print(f"{len(rows)} files compared, {n_diff} differ")
    return 1 if n_diff or not rows else 0


if __name__ == "__main__":
    sys.exit(main())

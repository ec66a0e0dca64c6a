"""Plan scores of the rule planner vs a model behind the vlm backend, with time per scene.

    .venv/bin/python benchmarks/bench_vlm_planner.py [--url http://HOST:PORT/v1 --model NAME]
        [--data FILE] [--limit N] [--deadline S] [--retries N]

Without ``--url`` it starts the local llama.cpp server of ``scripts/local-vlm.sh`` (gemma3-270m, a small
base model: expect poor plans) when that is installed (``bash scripts/local-vlm.sh install``), and says so
and exits 0 when it is not. Every prompt of ``../shared/prompts/dev_scenes.jsonl`` is planned by both
backends (``decompose``: room type + requirements) and scored with :mod:`hsm.planner.score`. The model runs
without fallback and with a fresh cache, so its plans are its own; a scene it cannot plan within the
deadline or the retries scores zero and its error is listed.
"""

from __future__ import annotations

import argparse
import signal
import statistics
import sys
import tempfile
import time
from contextlib import nullcontext
from pathlib import Path

from hsm.errors import HSMError
from hsm.planner import get_planner
from hsm.planner.schema import RequirementPlan
from hsm.planner.score import SceneScore, load_annotations, score_scene, summarize
from hsm.planner.vlm import VLMConfig, VLMPlanner

REPO = Path(__file__).resolve().parents[1]
DEFAULT = REPO / ".." / "shared" / "prompts" / "dev_scenes.jsonl"
sys.path.insert(0, str(REPO / "scripts"))

from local_vlm import MODEL, LocalVLM, installed  # noqa: E402


def _frac(items: list[tuple[str, bool]]) -> str:
    return f"{sum(ok for _, ok in items)}/{len(items)}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=DEFAULT)
    ap.add_argument("--url", help="an OpenAI-compatible base URL (default: start the local server)")
    ap.add_argument("--model", default=MODEL)
    ap.add_argument("--limit", type=int, default=0, help="only the first N prompts")
    ap.add_argument("--deadline", type=float, default=120.0, help="per-scene deadline of the model, s")
    ap.add_argument("--retries", type=int, default=1, help="validation retries per step")
    ap.add_argument(
        "--no-schema",
        dest="schema",
        action="store_false",
        help="plain JSON mode, without the step's schema (for servers that reject it)",
    )
    args = ap.parse_args(argv)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # stop the server on a plain kill too
    if not args.data.exists():
        print(f"no annotations at {args.data}", file=sys.stderr)
        return 0
    if args.url is None and not installed():
        print("no local VLM server installed (bash scripts/local-vlm.sh install); nothing to compare")
        return 0
    anns = load_annotations(args.data)[: args.limit or None]
    rules = get_planner("rules")
    server = nullcontext(args.url) if args.url else LocalVLM()
    with server as url, tempfile.TemporaryDirectory(prefix="hsm-bench-vlm-") as cache:
        cfg = VLMConfig(
            base_url=url,
            model=args.model,
            fallback="none",
            deadline_s=args.deadline,
            max_retries=args.retries,
            cache_dir=Path(cache),
            concurrency=1,
            json_schema=args.schema,
        )
        vlm = VLMPlanner(cfg)
        print(
            f"model {args.model} at {url}; deadline {args.deadline:g} s per scene, {args.retries} retries per step, "
            f"{'schema-constrained' if args.schema else 'plain'} JSON mode"
        )
        print(
            f"{'scene':<8} {'diff':<7} | {'rules: counts':>13} {'rel':>6} {'attr':>5} {'room':>4} {'ms':>6} | "
            f"{'model: counts':>13} {'rel':>6} {'attr':>5} {'room':>4} {'s':>6} {'calls':>5} {'tokens':>6}  status"
        )
        scores: dict[str, list[SceneScore]] = {"rules": [], "vlm": []}
        times: dict[str, list[float]] = {"rules": [], "vlm": []}
        errors = []
        for a in anns:
            t0 = time.perf_counter()
            rp = rules.decompose(a["text"])
            times["rules"].append(time.perf_counter() - t0)
            rs = score_scene(rp, a)
            scores["rules"].append(rs)
            vlm.begin_scene()
            t0 = time.perf_counter()
            try:
                vp = vlm.decompose(a["text"])
                status = "ok"
            except HSMError as e:
                vp = RequirementPlan(room_type="", objects=[])
                status = f"failed: {str(e)[:60]}"
                errors.append(f"{a['id']}: {e}")
            times["vlm"].append(time.perf_counter() - t0)
            vs = score_scene(vp, a)
            scores["vlm"].append(vs)
            u = vlm.usage
            print(
                f"{a['id']:<8} {a.get('difficulty', ''):<7} | {_frac(rs.counts):>13} {_frac(rs.relations):>6} "
                f"{_frac(rs.attributes):>5} {'yes' if rs.room_type else 'no':>4} {times['rules'][-1] * 1e3:>6.1f} | "
                f"{_frac(vs.counts):>13} {_frac(vs.relations):>6} {_frac(vs.attributes):>5} "
                f"{'yes' if vs.room_type else 'no':>4} {times['vlm'][-1]:>6.1f} {u.calls:>5} "
                f"{u.completion_tokens:>6}  {status}",
                flush=True,
            )
        vlm.close()
    print()
    print(
        f"{'backend':<10} {'counts':>8} {'relations':>10} {'attributes':>11} {'room type':>10} "
        f"{'median s/scene':>15} {'planned':>8}"
    )
    for name in ("rules", "vlm"):
        tot = summarize(scores[name])
        ok = len(anns) - (len(errors) if name == "vlm" else 0)
        label = "rules" if name == "rules" else args.model
        print(
            f"{label:<10} {tot['counts']:>8.1%} {tot['relations']:>10.1%} {tot['attributes']:>11.1%} "
            f"{tot['room_type']:>10.0%} {statistics.median(times[name]):>15.3f} {ok:>5}/{len(anns)}"
        )
    for line in errors:
        print(f"  model failed: {line}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

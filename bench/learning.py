"""How fast each preset learns each task: the table of issue 3, as the study
``train/studies/learning.toml`` run by ``traffic-dqn sweep`` (one code path).

For every (task, preset, seed) it trains the recipe ``train/<task>_<preset>.toml`` and, every 500
ticks, evaluates the greedy policy (learning off, 5,000 ticks). It reports

* ``pass@``: the tick at which the policy has passed three evaluations in a row (a pass: the goal
  reached at least 10 times, under 2 % of ticks on sand or at a border), or ``-`` within the budget,
* ``0.08@``: the tick at which the paper's score (mean of the last 1,000 rewards, once 1,000
  rewards are in) first reaches 0.08,
* ``final``: the score at the end, and training ticks per second (evaluation excluded).

Ticks are summed over all cars. Runs stop early once both figures are known (the study's
``stop_when_known``; its ``[criterion]`` holds the bar). The runs are kept in ``--out``
(default ``runs/learning``; ``--resume`` runs only the missing ones).

    python bench/learning.py                       # every task, both presets, 5 seeds
    python bench/learning.py --tasks task1 --presets faithful default --seeds 3 --jobs 2
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import sys
from pathlib import Path

from traffic_dqn.config import ConfigError
from traffic_dqn.training.sweep import load_study, sweep

ROOT = Path(__file__).resolve().parents[1]


def _fmt_ticks(values: list) -> str:
    done = [v for v in values if v is not None]
    if not done:
        return "-"
    return f"{statistics.median(done):,.0f} ({len(done)}/{len(values)})"


def _fmt_last_eval(r: dict) -> str:
    if r.get("last_eval_goals") is None:
        return "none"
    return f"{r['last_eval_goals']} goals, {r['last_eval_off_road']:.1%} off the road"


def _print_run(r: dict) -> None:
    if r["status"] == "failed":
        print(f"  {r['run']}: failed: {r['error']}", flush=True)
        return
    print(f"  {r['run']:22s}: pass@ {r['passed_at']}  0.08@ {r['score_mark_at']}  "
          f"final {r['final_score']:+.3f}  {r['ticks'] / max(r['train_seconds'], 1e-9):,.0f} "
          f"ticks/s  last evaluation: {_fmt_last_eval(r)}", flush=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tasks", nargs="+", default=["task1", "task2", "task3", "complex"])
    parser.add_argument("--presets", nargs="+", default=["faithful", "default"])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--budget", type=int, default=50_000, help="ticks per run at most")
    parser.add_argument("--jobs", type=int, default=2, help="runs in parallel (processes)")
    parser.add_argument("--ray", nargs="?", const="", metavar="ADDRESS",
                        help="run on Ray (a local one, or the cluster at ADDRESS)")
    parser.add_argument("--set", action="append", default=[], help="recipe override, all runs")
    parser.add_argument("--out", type=Path, help="folder for the runs (default runs/learning)")
    parser.add_argument("--resume", action="store_true", help="run only the missing runs")
    parser.add_argument("--json", help="also write every run's figures to this file")
    args = parser.parse_args()

    try:
        study = load_study("learning")
        study = dataclasses.replace(
            study, recipes=tuple(f"{t}_{p}" for t in args.tasks for p in args.presets),
            seeds=tuple(range(args.seeds)),
            set=(*study.set, f"total_ticks={args.budget}", *args.set))
        done = sweep(study, args.out or ROOT / "runs" / study.name, jobs=args.jobs,
                     use_ray=args.ray is not None, ray_address=args.ray or None,
                     resume=args.resume, report=_print_run)
    except ConfigError as err:
        print(f"learning: error: {err}", file=sys.stderr)
        return 2
    results = done["rows"]
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))

    print(f"\nmedian over seeds (runs that got there / runs); budget {args.budget:,} ticks; "
          f"{args.seeds} seeds")
    print(f"{'task':8s} {'preset':9s} {'pass@ (3 in a row)':>20s} {'score 0.08@':>16s} "
          f"{'final score':>12s} {'ticks/s':>9s} {'s to pass':>10s}")
    for task in args.tasks:
        for preset in args.presets:
            rs = [r for r in results if r["recipe"] == f"{task}_{preset}"
                  and r["status"] != "failed"]
            if not rs:
                continue
            print(f"{task:8s} {preset:9s} {_fmt_ticks([r['passed_at'] for r in rs]):>20s} "
                  f"{_fmt_ticks([r['score_mark_at'] for r in rs]):>16s} "
                  f"{statistics.mean(r['final_score'] for r in rs):>+12.3f} "
                  f"{statistics.mean(r['ticks'] / r['train_seconds'] for r in rs):>9,.0f} "
                  f"{_fmt_ticks([r['train_seconds_to_pass'] for r in rs]):>10s}")
    print(f"\nsummary: {done['summary']}")
    return 130 if done["interrupted"] else 0


if __name__ == "__main__":
    sys.exit(main())

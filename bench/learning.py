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
import sys
from pathlib import Path

from results import add_results_argument, write_results

from traffic_dqn.config import ConfigError
from traffic_dqn.studies.statistics import format_table, table_rows
from traffic_dqn.studies.study import load_study
from traffic_dqn.studies.sweep import run_line, sweep

ROOT = Path(__file__).resolve().parents[1]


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
    add_results_argument(parser, "learning")
    args = parser.parse_args()

    try:
        study = load_study("learning")
        study = dataclasses.replace(
            study, recipes=tuple(f"{t}_{p}" for t in args.tasks for p in args.presets),
            seeds=tuple(range(args.seeds)),
            set=(*study.set, f"total_ticks={args.budget}", *args.set))
        done = sweep(study, args.out or ROOT / "runs" / study.name, jobs=args.jobs,
                     use_ray=args.ray is not None, ray_address=args.ray or None,
                     resume=args.resume,
                     report=lambda row: print(run_line(row), flush=True))
    except ConfigError as err:
        print(f"learning: error: {err}", file=sys.stderr)
        return 2
    results = done["rows"]
    write_results(args.results, "learning", table_rows(results, study.criterion),
                  notes=f"budget {args.budget:,} ticks, seeds 0-{args.seeds - 1}; {args.jobs} "
                  "runs in parallel; ticks are exact (sand runs reproduce), seconds and ticks/s "
                  "are not", runs=results, missing=done["missing_runs"])

    print(f"\nbudget {args.budget:,} ticks, {args.seeds} seeds\n")
    print(format_table(results, study))
    print(f"\nsummary: {done['summary']}")
    return 130 if done["interrupted"] else 0


if __name__ == "__main__":
    sys.exit(main())

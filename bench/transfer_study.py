"""Does a brain trained on sand help in SUMO? The transfer study of issue 13, as the study
``train/studies/transfer.toml`` run by ``traffic-dqn sweep`` (one code path).

Each recipe (a SUMO scenario) runs in the study's arms, 5 seeds each: (a) scratch in SUMO, (b)
the scenario's sand map then zero-shot in SUMO, (c) (b) fine-tuned in SUMO, (d) generated sand
maps then zero-shot and fine-tuned. Every arm's brain is scored greedily over the study's
``[score]`` episodes. This prints the sweep's arms table (means over seeds with 95 % bootstrap
intervals) and, per scenario, the goals of issue 13 as met or not:

* scratch plateaus: its training score's change over the last 20 % of its ticks has an
  interval that holds 0;
* zero-shot: a driving-only arm reaches >= 50 % of scratch's greedy goal rate at <= 1.5x its
  collision rate;
* fine-tuning: an arm that trains on from a sand brain reaches scratch's final training score
  within <= 25 % of scratch's SUMO ticks;
* scratch collides < 5 times per 1,000 greedy ticks (the issue asks it on the grid at 60
  vehicles);
* the whole study within 30 minutes.

    python bench/transfer_study.py                      # the study, 2 local processes
    python bench/transfer_study.py --resume             # only the runs not finished
    python bench/transfer_study.py --docs docs/results  # also copy the table and figures there
    python bench/transfer_study.py STUDY.toml --out /tmp/study   # another study file
    python bench/transfer_study.py --table --docs docs/results  # those of the runs in --out

The arms table's rows and the goals also go to ``--results`` (default
``docs/results/transfer_study.json``, for another study ``transfer_study_STUDY.json``);
``--docs`` also copies the sweep's ``summary.csv`` there as ``STUDY_runs.csv``: every run's row,
whose seeded figures a re-run of that seed and arm gives digit for digit.

    python bench/transfer_study.py transfer_traffic --docs docs/results   # the traffic posing
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import time
from pathlib import Path

from results import add_results_argument, markdown_rows, study_results, write_results

from traffic_dqn.config import ConfigError
from traffic_dqn.studies.statistics import arm_summaries, bootstrap_mean, format_table
from traffic_dqn.studies.study import load_study
from traffic_dqn.studies.sweep import run_line, sweep

ROOT = Path(__file__).resolve().parents[1]
BUDGET_MINUTES = 30


def _mean(values: list[float]) -> float:
    return bootstrap_mean(values)[0]


def verdicts(rows: list[dict], study) -> list[str]:
    """The goals of issue 13 for each group (scenario), one line each."""
    lines = []
    by_group: dict[str, dict[str, dict]] = {}
    for entry in arm_summaries(rows, study):
        by_group.setdefault(entry["group"], {})[entry["arm"]] = entry
    for group, arms in by_group.items():
        scratch = next((e for e in arms.values() if e["arm"] == e["reference"]), None)
        if scratch is None:
            lines.append(f"{group}: no arm from scratch finished: nothing to compare with")
            continue
        lines.append(f"{group}:")
        change = scratch["last_share_change"]
        if change:
            mean, low, high = bootstrap_mean(change)
            flat = low <= 0 <= high
            lines.append(f"  scratch plateaus: {'met' if flat else 'NOT met'} (training score "
                         f"change over the last 20 %: {mean:+.3f} [{low:+.3f}, {high:+.3f}])")
        goals, hits = _mean(scratch["greedy_goals_per_1k"]), _mean(
            scratch["greedy_collisions_per_1k"])
        for name, entry in arms.items():
            arm = study.arms[name]
            if arm.drive:
                g, c = _mean(entry["greedy_goals_per_1k"]), _mean(
                    entry["greedy_collisions_per_1k"])
                ok = g >= 0.5 * goals and c <= 1.5 * hits
                lines.append(f"  zero-shot {name}: {'met' if ok else 'NOT met'} (goals "
                             f"{g:.2f} vs scratch {goals:.2f} / 1,000 ticks"
                             + (f": {g / goals:.0%}" if goals else "") + f"; collisions {c:.2f} "
                             f"vs {hits:.2f}" + (f": {c / hits:.2f}x)" if hits else ")"))
            if arm.start_from and entry["reference_final"] is not None:
                at, limit = entry["reached_at"], 0.25 * entry["reference_ticks"]
                ok = at is not None and at <= limit
                lines.append(f"  fine-tuned {name}: {'met' if ok else 'NOT met'} (reached "
                             f"scratch's final training score {entry['reference_final']:+.3f} "
                             + (f"after {at:,} ticks" if at is not None
                                else f"not within {entry['ticks']:,} ticks")
                             + f"; 25 % of scratch's is {limit:,.0f})")
        lines.append(f"  scratch under 5 collisions / 1,000 ticks: "
                     f"{'met' if hits < 5 else 'NOT met'} ({hits:.2f})")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("study", nargs="?", default="transfer")
    parser.add_argument("--jobs", type=int, default=2, help="runs in parallel (processes)")
    parser.add_argument("--ray", nargs="?", const="", metavar="ADDRESS",
                        help="run on Ray (a local one, or the cluster at ADDRESS)")
    parser.add_argument("--set", action="append", default=[], help="study override")
    parser.add_argument("--out", type=Path, help="folder for the runs (default runs/<name>)")
    parser.add_argument("--resume", action="store_true", help="run only the missing runs")
    parser.add_argument("--docs", type=Path, help="copy the table and figures to this folder")
    parser.add_argument("--table", action="store_true",
                        help="the table and figures of the runs finished in --out; run nothing")
    add_results_argument(parser, "transfer_study", per_study=True)
    args = parser.parse_args(argv)
    if args.results is None:
        args.results = study_results("transfer_study", [args.study], ("transfer",))
    if args.table:
        return print_table(args)

    started = time.perf_counter()
    try:
        study = load_study(args.study, args.set)
        out = args.out or ROOT / "runs" / study.name
        done = sweep(study, out, jobs=args.jobs, use_ray=args.ray is not None,
                     ray_address=args.ray or None, resume=args.resume,
                     report=lambda row: print(run_line(row), flush=True))
    except ConfigError as err:
        print(f"transfer_study: error: {err}", file=sys.stderr)
        return 2
    minutes = (time.perf_counter() - started) / 60
    table = format_table(done["rows"], study, done["missing_runs"])
    goals = verdicts(done["rows"], study)
    goals.append(f"  the whole study within {BUDGET_MINUTES} min: "
                 f"{'met' if minutes <= BUDGET_MINUTES else 'NOT met'} ({minutes:.1f} min"
                 f"{', resumed: earlier runs not counted' if args.resume else ''}; "
                 f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f} at the end)")
    publish(table, goals, done["figures"], out, study.name, args)
    return 130 if done["interrupted"] else 0


def print_table(args: argparse.Namespace) -> int:
    """The table, goals and figures of the runs finished in ``--out``, and which are missing."""
    from traffic_dqn.studies.study import plan
    from traffic_dqn.studies.sweep import finished_row, write_figures

    try:
        study = load_study(args.study, args.set)
        out = args.out or ROOT / "runs" / study.name
        tasks = plan(study)
        if not out.is_dir():
            raise ConfigError(f"--table: {out} holds no runs of the study: run it first "
                              f"(without --table), or give its folder with --out")
    except ConfigError as err:
        print(f"transfer_study: error: {err}", file=sys.stderr)
        return 2
    found = {t.run_name: finished_row(out / t.run_name) for t in tasks}
    rows = [row for row in found.values() if row is not None]
    missing = [name for name, row in found.items() if row is None]
    figures = write_figures(tasks, {r["run"]: r for r in rows}, out)
    publish(format_table(rows, study, missing), verdicts(rows, study), figures, out, study.name,
            args)
    return 0


def publish(table: str, goals: list[str], figures: list[Path], out: Path, name: str,
            args: argparse.Namespace) -> None:
    """Print the table and the goals, write them to ``out/table.md``, the table's rows and the
    goals to ``args.results``, and copy the table, the figures and the runs' summary (every
    run's row: ``NAME_runs.csv``) to ``args.docs``."""
    text = table + "\n\n" + "\n".join(goals)
    table_file = out / "table.md"
    table_file.write_text(text + "\n")
    print("\n" + text + f"\n\ntable: {table_file}\nfigures: "
          + ", ".join(str(f) for f in figures))
    write_results(args.results, "transfer_study", markdown_rows(table), study=name,
                  notes=" ".join(line for line in table.splitlines()
                                 if line.strip() and not line.startswith("|")),
                  goals=[line.strip() for line in goals])
    docs = args.docs
    if docs:
        docs.mkdir(parents=True, exist_ok=True)
        shutil.copy(table_file, docs / f"{name}.md")
        shutil.copy(out / "summary.csv", docs / f"{name}_runs.csv")
        for figure in figures:
            for source in (figure, figure.with_suffix(".csv")):
                shutil.copy(source, docs / f"{name}_{source.name}")


if __name__ == "__main__":
    sys.exit(main())

"""Does our car drive in traffic as well as the traffic's own driver? Issue 22's goals, measured.

Runs the studies ``train/studies/traffic.toml`` (SUMO) and ``traffic_highway.toml``
(highway-env) through ``traffic-dqn sweep`` (one code path): each scenario's traffic recipe
(``train/<backend>_<scenario>_traffic.toml``) trained from scratch, 5 seeds, in two arms:
``traffic`` (the recipe: the rules of the world that a road means turned on) and ``literal``
(the same learner and budget in today's posing, every rule off). Every run's brain is scored
greedily as the study's ``[score]`` says (10 episodes from the scenario's start, episode k
seeded with the run's seed + k: the trips, seeds and traffic of ``bench/traffic_reference.py``).
Then, per scenario and arm, beside the reference driver (SUMO's own, highway-env's own ego, from
``docs/results/traffic_reference.json``):

* collisions: at most 0.5 per 1,000 ticks (each contact once, those the traffic causes too);
* goals: at least 80 % of the reference's goals per 1,000 ticks (on highway-env's highway,
  where A lies beyond the episode, of its metres per 1,000 ticks);
* speed: a mean speed at least 80 % of the reference's (ours over every tick, off the road
  too, so it can only read lower than a speed taken on the road alone).

Each figure is the mean over seeds with its 95 % percentile bootstrap interval and, beside it,
the Student-t interval (with 5 seeds the bootstrap's is too narrow: it cannot reach beyond the
seeds' own range); each goal says how many seeds meet it on their own.

    python bench/traffic_driving.py                       # both studies, 2 local processes
    python bench/traffic_driving.py traffic_highway       # one of them
    python bench/traffic_driving.py --resume              # only the runs not finished
    python bench/traffic_driving.py --table               # the table of the runs finished
    python bench/traffic_driving.py --set seeds=[0] --set score.episodes=2   # a quick look

The rows go to ``--results`` (default ``docs/results/traffic_driving.json``, for studies other
than these three ``traffic_driving_STUDY.json``: ``python bench/traffic_driving.py
traffic_levers`` writes ``traffic_driving_traffic_levers.json``); ``python bench/tables.py``
turns them into the tables of ``docs/measurements.md``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from results import RESULTS_DIR, add_results_argument, study_results, write_results

from traffic_dqn.config import ConfigError
from traffic_dqn.studies.statistics import bootstrap_mean, t_interval
from traffic_dqn.studies.study import load_study, plan
from traffic_dqn.studies.sweep import finished_row, run_line, sweep

ROOT = Path(__file__).resolve().parents[1]
STUDIES = ("traffic", "traffic_highway", "traffic_highway_junctions")
#: worlds whose goal lies beyond the episode: distance stands in for goals
DISTANCE_FOR_GOALS = ("highway:highway",)
MAX_COLLISIONS_PER_1K = 0.5
SHARE_OF_REFERENCE = 0.8
FIGURES = {"goals_per_1k": "greedy_goals_per_1k", "collisions_per_1k": "greedy_collisions_per_1k",
           "mean_speed_mps": "greedy_mean_speed", "metres_per_1k": "greedy_metres_per_1k"}


def reference_rows(path: Path) -> dict[str, dict]:
    """The reference drivers' rows by world (``sumo:grid``), from bench/traffic_reference.py."""
    if not path.is_file():
        raise ConfigError(f"no reference drives at {path}: run python bench/traffic_reference.py "
                          f"first (or give --reference)")
    rows = json.loads(path.read_text())["rows"]
    return {f"{row['backend']}:{row['scenario']}": row for row in rows}


def figure(values: list[float]) -> dict:
    mean, low, high = bootstrap_mean(values)
    t_low, t_high = t_interval(values)
    return {"mean": mean, "low": low, "high": high, "t_low": t_low, "t_high": t_high,
            "per_seed": values}


def summarize(rows: list[dict], references: dict[str, dict]) -> list[dict]:
    """One row per scenario and arm: the figures over its seeds and the goals met."""
    by_arm: dict[tuple[str, str], list[dict]] = {}
    for row in rows:
        if row.get("greedy_ticks"):
            by_arm.setdefault((row["env"], row["arm"]), []).append(row)
    out = []
    for (world, arm), members in by_arm.items():
        members.sort(key=lambda r: r["seed"])
        entry = {"world": world, "arm": arm, "recipe": members[0]["recipe"],
                 "seeds": [r["seed"] for r in members], "ticks_trained": members[0]["ticks"],
                 "train_seconds": figure([r["train_seconds"] for r in members])}
        for name, key in FIGURES.items():
            entry[name] = figure([float(r[key]) for r in members])
        reference = references.get(world)
        goals = {"collisions": [c <= MAX_COLLISIONS_PER_1K
                                for c in entry["collisions_per_1k"]["per_seed"]]}
        if reference is not None:
            ref_goals = reference["goals_per_1000"]["mean"]
            ref_speed = reference["mean_speed_mps"]["mean"]
            entry["reference"] = {"goals_per_1k": ref_goals, "mean_speed_mps": ref_speed,
                                  "collisions_per_1k": reference["collisions_per_1000"]["mean"],
                                  "metres_per_1k": reference["metres_per_1000"]["mean"],
                                  "episodes": reference["episodes"]}
            goal = "metres_per_1k" if world in DISTANCE_FOR_GOALS else "goals_per_1k"
            entry["goal_figure"] = goal
            goals["goals"] = [g >= SHARE_OF_REFERENCE * entry["reference"][goal]
                              for g in entry[goal]["per_seed"]]
            goals["speed"] = [s >= SHARE_OF_REFERENCE * ref_speed
                              for s in entry["mean_speed_mps"]["per_seed"]]
        entry["seeds_meeting"] = {name: sum(met) for name, met in goals.items()}
        entry["met"] = {
            "collisions": entry["collisions_per_1k"]["mean"] <= MAX_COLLISIONS_PER_1K,
            **({"goals": entry[entry["goal_figure"]]["mean"]
                >= SHARE_OF_REFERENCE * entry["reference"][entry["goal_figure"]],
                "speed": entry["mean_speed_mps"]["mean"]
                >= SHARE_OF_REFERENCE * entry["reference"]["mean_speed_mps"]}
               if reference is not None else {})}
        out.append(entry)
    return out


def _shown(fig: dict, digits: int) -> str:
    return (f"{fig['mean']:.{digits}f} [{fig['low']:.{digits}f}, {fig['high']:.{digits}f}] "
            f"t [{fig['t_low']:.{digits}f}, {fig['t_high']:.{digits}f}]")


def print_summary(entries: list[dict]) -> None:
    print("\n| world | arm | seeds | goals / 1,000 ticks | collisions / 1,000 ticks "
          "| mean speed m/s | metres / 1,000 ticks | reference goals / collisions / m/s / metres "
          "| goals met (seeds) |")
    print("|---|---|---:|---|---|---|---|---|---|")
    for e in entries:
        ref = e.get("reference")
        ref_text = (f"{ref['goals_per_1k']:.2f} / {ref['collisions_per_1k']:.2f} / "
                    f"{ref['mean_speed_mps']:.2f} / {ref['metres_per_1k']:,.0f}" if ref
                    else "not measured")
        met = ", ".join(f"{name} {'met' if ok else 'NOT met'} ({e['seeds_meeting'][name]}/"
                        f"{len(e['seeds'])})" for name, ok in e["met"].items())
        print(f"| {e['world']} | {e['arm']} | {len(e['seeds'])} | {_shown(e['goals_per_1k'], 2)} "
              f"| {_shown(e['collisions_per_1k'], 2)} | {_shown(e['mean_speed_mps'], 2)} "
              f"| {_shown(e['metres_per_1k'], 0)} | {ref_text} | {met} |")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("studies", nargs="*", default=list(STUDIES))
    parser.add_argument("--jobs", type=int, default=2, help="runs in parallel (processes)")
    parser.add_argument("--set", action="append", default=[], help="study override (each study)")
    parser.add_argument("--runs-dir", type=Path, default=ROOT / "runs",
                        help="each study's runs go to RUNS_DIR/<study name>")
    parser.add_argument("--resume", action="store_true", help="run only the missing runs")
    parser.add_argument("--table", action="store_true",
                        help="summarize the runs finished in --out; run nothing")
    parser.add_argument("--reference", type=Path, default=RESULTS_DIR / "traffic_reference.json",
                        help="the reference drivers' result file")
    add_results_argument(parser, "traffic_driving", per_study=True)
    args = parser.parse_args(argv)
    if args.results is None:
        args.results = study_results("traffic_driving", args.studies, STUDIES)
    started = time.perf_counter()
    rows, missing, scored = [], 0, []
    try:
        references = reference_rows(args.reference)
        studies = [load_study(name, args.set) for name in args.studies]
        for study in studies:
            out = args.runs_dir / study.name
            if args.table:
                found = [finished_row(out / task.run_name) for task in plan(study)]
                rows += [row for row in found if row is not None]
                missing += sum(row is None for row in found)
            else:
                done = sweep(study, out, jobs=args.jobs, resume=args.resume,
                             report=lambda row: print(run_line(row), flush=True))
                rows += done["rows"]
                missing += len(done["missing_runs"])
            scored.append(f"{study.name} ({study.score.episodes} episodes of "
                          f"{study.score.ticks:,} ticks a seed)")
    except ConfigError as err:
        print(f"traffic_driving: error: {err}", file=sys.stderr)
        return 2
    entries = summarize(rows, references)
    print_summary(entries)
    minutes = (time.perf_counter() - started) / 60
    print(f"\n{len(rows)} runs, {missing} missing; {minutes:.1f} min")
    write_results(args.results, "traffic_driving", entries, studies=args.studies,
                  notes=f"studies {', '.join(scored)}, greedy; means over seeds, [95 % "
                        f"bootstrap interval], t [95 % Student-t interval]; the reference's "
                        f"figures from {args.reference.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

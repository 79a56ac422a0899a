"""Does a brain trained on a SUMO network's sand map help in SUMO? The study of issue 5.

For every seed of the study file (default ``train/studies/transfer_grid.toml``):

(a) scratch    the SUMO recipe trained from scratch in SUMO, with traffic;
(b) zero-shot  the sand recipe trained on the scenario's sand map (``traffic-dqn sand-map``: the
               same road raster, goals A and B and start pose, no traffic), then driven in SUMO;
(c) finetuned  (b)'s brain trained on in SUMO with (a)'s recipe (``traffic-dqn transfer``).

The sand recipe's world is replaced by the sand map (``transfer.sand_map_recipe``: its car and
reward keys stay), so with the same recipe for both (the study file's choice) the arms differ
only in the world they train in.

Every arm is scored the same way in SUMO: one greedy episode (learning off) of ``eval.ticks``
ticks from the scenario's start, traffic seeded by the run's seed, in a fresh process. The table
gives, as mean and standard deviation across seeds, that greedy score (mean reward per tick),
goals reached and collisions (distinct contacts with other vehicles) per 1,000 ticks, and the
SUMO training ticks after which the training score (the paper's: the mean of the last 1,000
rewards, exploration on; the figure's curves), averaged across seeds, first reached (a)'s final
one. It writes the score curves of all runs (sand and SUMO) with ``compare_runs`` to the study's
``figure`` and a CSV beside it, and the table to ``OUT/table.md``.

    python bench/transfer_study.py                       # the study file's budgets, 3 seeds
    python bench/transfer_study.py --set sumo.ticks=400 --set sand.ticks=400 \\
        --set finetune_ticks=200 --set "seeds=[0]" --out /tmp/study   # a smoke test

Runs already complete in ``OUT`` (default ``runs/<name>``) are reused, so an interrupted study
picks up where it stopped.
"""

from __future__ import annotations

import argparse
import dataclasses
import shutil
import statistics
import sys
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

from traffic_dqn.config import ConfigError, from_dict

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_STUDY = ROOT / "train" / "studies" / "transfer_grid.toml"
QUIET = ["logger.progress=false", "logger.save_every=1000000000"]


@dataclass(frozen=True)
class Arm:
    recipe: str
    ticks: int
    set: tuple[str, ...] = ()


@dataclass(frozen=True)
class Evaluation:
    ticks: int = 2000


@dataclass(frozen=True)
class Study:
    name: str
    scenario: str
    seeds: tuple[int, ...]
    sumo: Arm
    sand: Arm
    finetune_ticks: int
    eval: Evaluation = Evaluation()
    figure: str = ""


def load_study(path: Path, overrides: list[str]) -> Study:
    from traffic_dqn.training.recipe import apply_overrides

    try:
        data = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise ConfigError(f"cannot read the study {path}: {err}") from None
    return from_dict(Study, apply_overrides(data, overrides), str(path))


@dataclass
class Outcome:
    """One arm of one seed, driven greedily in SUMO."""

    score: float
    goals_per_1k: float
    collisions_per_1k: float
    curve: dict[int, float]  # SUMO training tick -> training score (metrics.csv)


def outcome(result, curve: dict[int, float]) -> Outcome:
    per_1k = 1000 / max(result.ticks, 1)
    return Outcome(result.mean_reward, result.goals_reached * per_1k, result.collisions * per_1k,
                   curve)


def score_curve(run_dir: Path) -> dict[int, float]:
    """tick -> the paper's score (mean of the last 1,000 training rewards), as in the figure."""
    from traffic_dqn.training.metrics import read_csv

    return {int(row["tick"]): float(row["reward/score"])
            for row in read_csv(run_dir / "metrics.csv")}


def fresh_eval(brain_path: Path, recipe, ticks: int, seed: int):
    """:func:`~traffic_dqn.training.transfer.evaluate_run` in a new process: a SumoEnv is
    repeatable for a seed only as the first SUMO simulation of its process (measured: a later
    one in the same process drives other traffic), and this makes the table's drives repeatable
    (``traffic-dqn transfer BRAIN --to sumo:grid --ticks T --seed S`` gives the same counts)."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(1, mp_context=context) as pool:
        return pool.submit(_eval_job, str(brain_path), recipe.to_dict(), ticks, seed).result()


def _eval_job(brain_path: str, recipe_data: dict, ticks: int, seed: int):
    import torch

    from traffic_dqn.training.recipe import recipe_from_dict
    from traffic_dqn.training.transfer import evaluate_run

    torch.set_num_threads(1)
    return evaluate_run(brain_path, recipe_from_dict(recipe_data), ticks=ticks, seed=seed)


def train_once(recipe, run_dir: Path, reused: list[Path], **kwargs) -> Path:
    """Train unless ``run_dir`` already holds this run complete; returns the brain's path."""
    from traffic_dqn.training.brain import BrainError, load_brain
    from traffic_dqn.training.trainer import train

    brain = run_dir / "brain.pt"
    try:
        if load_brain(brain)["tick"] >= recipe.total_ticks:
            print(f"  reusing {run_dir}", flush=True)
            reused.append(run_dir)
            return brain
    except BrainError:
        pass
    if run_dir.exists():
        shutil.rmtree(run_dir)  # an interrupted run of this study: start it again
    started = time.perf_counter()
    if "shot" in kwargs:
        from traffic_dqn.training.transfer import finetune

        finetune(kwargs["shot"], recipe, run_dir)
    else:
        train(recipe, run_dir)
    print(f"  trained {recipe.total_ticks:,} ticks in {time.perf_counter() - started:.0f} s "
          f"-> {run_dir}", flush=True)
    return brain


def run_study(study: Study, out: Path) -> dict:
    from traffic_dqn.backends import parse_env_table
    from traffic_dqn.sumo_env.sand_map import scenario_sand_map
    from traffic_dqn.training.brain import load_brain
    from traffic_dqn.training.compare import compare_runs
    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.transfer import (
        ZeroShot,
        sand_map_recipe,
        transfer_recipe,
        zero_shot,
    )

    out.mkdir(parents=True, exist_ok=True)
    found = scenario_sand_map(study.scenario)
    map_path = found.save(out / f"{study.scenario}_sand.png")
    print(f"sand map of {found.scenario}: {found.sand.shape[0]} x {found.sand.shape[1]} cells, "
          f"{100 * found.road_share:.1f} % road -> {map_path}", flush=True)
    results: dict[str, list[Outcome]] = {"a": [], "b": [], "c": []}
    reused: list[Path] = []
    on_sand: list[Outcome] = []
    runs: list[Path] = []
    wall: dict[str, float] = {"a": 0.0, "b": 0.0, "c": 0.0}
    for seed in study.seeds:
        print(f"seed {seed}", flush=True)
        # (a) from scratch in SUMO
        t0 = time.perf_counter()
        recipe_a = load_recipe(study.sumo.recipe, [
            *study.sumo.set, *QUIET, f"env.scenario={study.scenario}",
            f"seed={seed}", f"total_ticks={study.sumo.ticks}", f"name={study.name}_scratch"])
        run_a = out / f"a_scratch_s{seed}"
        brain_a = train_once(recipe_a, run_a, reused)
        result = fresh_eval(brain_a, recipe_a, ticks=study.eval.ticks, seed=seed)
        results["a"].append(outcome(result, score_curve(run_a)))
        wall["a"] += time.perf_counter() - t0

        # (b) on the sand map, then zero-shot in SUMO
        t0 = time.perf_counter()
        recipe_b = sand_map_recipe(found, map_path, study.sand.recipe, [
            *study.sand.set, *QUIET, f"seed={seed}", f"total_ticks={study.sand.ticks}",
            f"name={study.name}_sand"])
        run_b = out / f"b_sand_s{seed}"
        brain_b = train_once(recipe_b, run_b, reused)
        sand_result = zero_shot(brain_b, recipe_b, ticks=study.eval.ticks, seed=seed).result
        on_sand.append(outcome(sand_result, {}))
        recipe_c = transfer_recipe(load_brain(brain_b), f"sumo:{study.scenario}",
                                   study.sumo.recipe, [*study.sumo.set, *QUIET],
                                   seed, study.finetune_ticks)
        recipe_c = dataclasses.replace(recipe_c, name=f"{study.name}_finetuned")
        if recipe_c.env != recipe_a.env:
            raise ConfigError(f"(a) and (c) would drive different envs: {recipe_a.env} vs "
                              f"{recipe_c.env}")
        shot = ZeroShot(brain_b, load_brain(brain_b), parse_env_table(recipe_c.env),
                        fresh_eval(brain_b, recipe_c, ticks=study.eval.ticks, seed=seed))
        results["b"].append(outcome(shot.result, {}))
        wall["b"] += time.perf_counter() - t0

        # (c) (b)'s brain trained on in SUMO
        t0 = time.perf_counter()
        run_c = out / f"c_finetuned_s{seed}"
        brain_c = train_once(recipe_c, run_c, reused, shot=shot)
        result = fresh_eval(brain_c, recipe_c, ticks=study.eval.ticks, seed=seed)
        results["c"].append(outcome(result, score_curve(run_c)))
        wall["c"] += time.perf_counter() - t0
        runs += [run_b, run_a, run_c]

    figure = Path(study.figure) if study.figure else out / f"{study.name}.png"
    if not figure.is_absolute():
        figure = ROOT / figure
    figure_path, csv_path = compare_runs(sorted(runs, key=lambda p: p.name), figure)
    return {"results": results, "on_sand": on_sand, "wall": wall, "figure": figure_path,
            "csv": csv_path, "map": map_path, "window": recipe_a.logger.score_window,
            "reused": reused}


def mean_sd(values: list[float], digits: int) -> str:
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{statistics.mean(values):+.{digits}f} ± {sd:.{digits}f}"


def plain_mean_sd(values: list[float], digits: int) -> str:
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{statistics.mean(values):.{digits}f} ± {sd:.{digits}f}"


def first_reaching(outcomes: list[Outcome], target: float, window: int) -> int | None:
    """The first tick at which the mean training score across seeds reaches ``target``, once the
    score's window is full (before, a few hundred rewards from the start pose decide it)."""
    ticks = sorted(set.intersection(*(set(o.curve) for o in outcomes)))
    for tick in (t for t in ticks if t >= window):
        if statistics.mean(o.curve[tick] for o in outcomes) >= target - 1e-12:
            return tick
    return None


def table(study: Study, done: dict) -> str:
    results, on_sand = done["results"], done["on_sand"]
    last = max(set.intersection(*(set(o.curve) for o in results["a"])))
    target = statistics.mean(o.curve[last] for o in results["a"])
    names = {"a": "(a) scratch in SUMO", "b": "(b) sand, zero-shot in SUMO",
             "c": "(c) sand, then fine-tuned in SUMO"}
    sand_ticks = {"a": 0, "b": study.sand.ticks, "c": study.sand.ticks}
    sumo_ticks = {"a": study.sumo.ticks, "b": 0, "c": study.finetune_ticks}
    lines = [
        f"| arm | sand ticks | SUMO ticks | greedy score in SUMO | goals / 1,000 ticks "
        f"| collisions / 1,000 ticks | SUMO ticks to (a)'s final training score ({target:+.3f}) |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for arm in "abc":
        outs = results[arm]
        reached = first_reaching(outs, target, done["window"])
        limit = sumo_ticks[arm]
        reach = (f"{reached:,}" if reached is not None
                 else f"not within {limit:,}" if limit else "- (no SUMO training)")
        lines.append(
            f"| {names[arm]} | {sand_ticks[arm]:,} | {sumo_ticks[arm]:,} "
            f"| {mean_sd([o.score for o in outs], 3)} "
            f"| {plain_mean_sd([o.goals_per_1k for o in outs], 2)} "
            f"| {plain_mean_sd([o.collisions_per_1k for o in outs], 2)} | {reach} |")
    lines.append(
        f"\n(b) on its own sand map (no traffic), the same greedy drive: score "
        f"{mean_sd([o.score for o in on_sand], 3)}, goals / 1,000 ticks "
        f"{plain_mean_sd([o.goals_per_1k for o in on_sand], 2)}.")
    lines.append(
        f"\n{len(study.seeds)} seeds, mean ± standard deviation. Score: mean reward per tick of "
        f"one greedy {study.eval.ticks:,}-tick episode in SUMO ({study.scenario}, heading_to="
        f"goal) from the scenario's start, each in a fresh process (repeatable); collisions: "
        f"distinct contacts with other vehicles. Training score: the paper's score (mean of the "
        f"last 1,000 rewards while training, exploration on), the curves of the figure; the last "
        f"column is the first SUMO training tick at which its mean across seeds reached the mean "
        f"of (a)'s last one, counted from tick {done['window']:,} (a full window).")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("study", nargs="?", type=Path, default=DEFAULT_STUDY)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override a study key, e.g. --set sumo.ticks=2000")
    parser.add_argument("--out", type=Path, help="folder for the runs (default runs/<name>)")
    args = parser.parse_args(argv)
    import torch

    torch.set_num_threads(1)  # the machine's cores go to the envs and SUMO workers
    try:
        study = load_study(args.study, args.set)
        out = args.out or ROOT / "runs" / study.name
        started = time.perf_counter()
        done = run_study(study, out)
    except ConfigError as err:
        print(f"transfer_study: error: {err}", file=sys.stderr)
        return 2
    text = table(study, done)
    minutes = (time.perf_counter() - started) / 60
    wall = ", ".join(f"({arm}) {seconds / 60:.1f}" for arm, seconds in done["wall"].items())
    text += (f"\n\nWall time {minutes:.1f} min ({wall} min, training and evaluation) on "
             f"{_machine()}"
             + (f"; {len(done['reused'])} runs were reused from {out}." if done["reused"]
                else "."))
    (out / "table.md").write_text(text + "\n")
    print("\n" + text)
    print(f"\nfigure: {done['figure']}\nnumbers: {done['csv']}\ntable: {out / 'table.md'}")
    return 0


def _machine() -> str:
    import os

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return f"{os.cpu_count()} cores (load average {load:.1f} at the end)"


if __name__ == "__main__":
    sys.exit(main())

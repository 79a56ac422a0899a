"""SUMO training speed: a recipe's training car-ticks/s beside its batch world alone, in one run.

For a SUMO recipe (default ``sumo_grid_fast``: 32 egos in one simulation), in one process:

* env only: the recipe's batch world (``make_batch_world``: ``SumoBatch`` for more than one car)
  stepped with seeded random actions, no TorchRL, no learning: car-steps per second;
* training: ``Learner.step`` until ``--ticks`` car-ticks (collection, memory, gradient steps;
  evaluations off), car-ticks per second of the run's training clock (``time/wall_seconds``);
* evaluation: what one greedy evaluation of ``logger.eval_ticks`` costs, in the evaluation
  process (``EvaluationProcess``: the first call starts it, the next ones reuse its env) and in
  this process with a fresh env each time (as the trainer did for SUMO before).

Env and training runs alternate, ``--repeats`` times, best of each: the machine is shared and
noisy, so compare the training figure with the env figure of the same run. Rates per wall
second and, in brackets, per CPU second of this process. One torch thread unless ``--threads``
(with the env in this process, torch's second thread waits for a core at every small call: a
2-thread softmax of 32 x 3 took 5 ms between SUMO steps here, against 7 us with one).

    PYTHONPATH=. python bench/sumo_training.py [--recipe sumo_grid_fast] [--ticks 40960]
        [--repeats 2] [--threads 1] [--set KEY=VALUE ...]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from results import add_results_argument, write_results

from traffic_dqn.backends import parse_env_table
from traffic_dqn.training.envs import make_batch_world
from traffic_dqn.training.eval_process import EvaluationProcess
from traffic_dqn.training.evaluate import greedy_rollout
from traffic_dqn.training.recipe import load_recipe
from traffic_dqn.training.trainer import Learner

#: the issue's goal: SUMO training car-ticks per second on the 2 cores, evaluation excluded
TRAINING_GOAL = 5_000


def clocks() -> tuple[float, float]:
    return time.perf_counter(), time.process_time()


def env_only(recipe, ticks: int) -> tuple[float, float]:
    """Car-steps per wall and per CPU second of the recipe's batch world, random actions."""
    spec, cars = parse_env_table(recipe.env), recipe.collector.envs
    world = make_batch_world(spec, cars)
    try:
        world.reset(seed=recipe.seed)
        actions = np.random.default_rng(0).integers(3, size=(ticks // cars, cars))
        wall, cpu = clocks()
        for row in actions:
            world.step(row)
        end_wall, end_cpu = clocks()
    finally:
        world.close()
    steps = actions.size
    return steps / (end_wall - wall), steps / max(end_cpu - cpu, 1e-9)


def training(recipe, folder: Path) -> tuple[tuple[float, float], Learner]:
    """Training car-ticks per wall second (the run's own clock) and per CPU second."""
    learner = Learner(recipe, folder)
    try:
        cpu = time.process_time()
        while not learner.done:
            learner.step()
        cpu = time.process_time() - cpu
    finally:
        learner.close()
    ticks = learner.progress.tick
    return (ticks / learner.progress.wall_seconds, ticks / max(cpu, 1e-9)), learner


def evaluation_costs(learner: Learner) -> dict[str, float]:
    """Seconds of one evaluation: the evaluation process's first and second, and a fresh env
    in this process (no simulation may be open here: the learner is closed)."""
    recipe, spec = learner.recipe, learner.spec.for_evaluation()
    ticks = recipe.logger.eval_ticks
    costs = {}
    process = EvaluationProcess(spec, ticks, recipe.seed)
    try:
        for name in ("process, first (starts it)", "process, next"):
            start = time.perf_counter()
            in_process = process.evaluate(learner.qnet)
            costs[name] = time.perf_counter() - start
    finally:
        process.close()
    start = time.perf_counter()
    here = greedy_rollout(learner.qnet, spec, ticks, seed=recipe.seed)
    costs["this process, fresh env"] = time.perf_counter() - start
    assert here.row(0) == in_process.row(0), "the two evaluations must agree"
    return costs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--recipe", default="sumo_grid_fast")
    parser.add_argument("--ticks", type=int, default=40_960)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    add_results_argument(parser, "sumo_training")
    options = parser.parse_args()
    torch.set_num_threads(options.threads)
    recipe = load_recipe(options.recipe, [f"total_ticks={options.ticks}", "logger.eval_every=0",
                                          "logger.progress=false", *options.set])
    c = recipe.collector
    print(f"{recipe.name}: {c.envs} cars x {c.workers} worker(s), {options.ticks:,} car-ticks, "
          f"replay ratio {recipe.optim.replay_ratio}, batch {recipe.buffer.batch_size}, "
          f"{options.threads} torch thread(s); best of {options.repeats}")
    env_runs, train_runs = [], []
    with tempfile.TemporaryDirectory() as scratch:
        for repeat in range(options.repeats):  # alternated: load drifts hit both
            if c.workers == 1:
                env_runs.append(env_only(recipe, options.ticks))
            rate, learner = training(recipe, Path(scratch) / f"run{repeat}")
            train_runs.append(rate)
    env_rate, train_rate = max(env_runs, default=None), max(train_runs)
    if env_rate is not None:
        print(f"env only   {env_rate[0]:>9,.0f} car-steps/s ({env_rate[1]:,.0f} per CPU second)")
    print(f"training   {train_rate[0]:>9,.0f} car-ticks/s ({train_rate[1]:,.0f} per CPU second)"
          + (f", {train_rate[0] / env_rate[0]:.2f} of env only" if env_rate else ""))
    print(f"goal >= {TRAINING_GOAL:,} training car-ticks/s: "
          f"{'met' if train_rate[0] >= TRAINING_GOAL else 'NOT met'}")
    ticks = recipe.logger.eval_ticks
    costs = evaluation_costs(learner)
    for name, seconds in costs.items():
        print(f"evaluation of {ticks:,} ticks, {name}: {seconds:.2f} s")
    rows = [{"recipe": recipe.name, "cars": c.envs, "workers": c.workers,
             "env_only_car_steps_per_s": env_rate and env_rate[0],
             "training_car_ticks_per_s": train_rate[0],
             "training_over_env_only": env_rate and train_rate[0] / env_rate[0]}]
    write_results(options.results, "sumo_training", rows,
                  notes=f"{options.ticks:,} car-ticks, best of {options.repeats}, evaluations "
                  "off while training; env only and training alternate in one run",
                  evaluation={"ticks": ticks, "seconds": costs}, goal=TRAINING_GOAL)


if __name__ == "__main__":
    main()

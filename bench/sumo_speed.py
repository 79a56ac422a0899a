"""Speed of the SUMO env: env steps per second next to SUMO's bare ``simulationStep`` loop.

For each background traffic size, in one process and on the same warm traffic:

* env: ``SumoEnv.step`` with seeded random actions (the ego placed by ``moveToXY``, SUMO stepped,
  nearby vehicles read, sensors, route waypoint, reward);
* batch K: ``SumoBatch(K).step`` (K egos at random starts, seeded random actions): car-steps
  per second, K per SUMO step;
* bare: SUMO's own ``simulationStep()`` plus the traffic top-up (an arrived car is replaced,
  as in the env; without it the traffic drains away and the loop measures an empty network),
  on the same simulation (the ego or egos left to SUMO); nothing read or placed;
* reset: ``reset()`` (reload the warm state, run the traffic on by the random jitter) and the
  first ``reset(seed=...)`` of a new seed (the warm-up).

Each figure is the best of ``--repeats`` runs, env and bare interleaved: these machines are
shared and noisy, so compare a row's env figure with its own bare figure.

    PYTHONPATH=. python bench/sumo_speed.py [--scenario grid] [--vehicles 60 200]
        [--cars 1 8 32 64] [--steps 2000]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from traffic_dqn.sumo_env.env import SumoEnv
from traffic_dqn.sumo_env.multi import SumoBatch

#: the issue's goal: car-steps per second at K = 32 with 60 background vehicles (env only)
BATCH_GOAL = (32, 60, 20_000)


def time_env(env: SumoEnv, steps: int) -> tuple[float, int]:
    env.reset(seed=0)
    actions = np.random.default_rng(0).integers(3, size=steps).tolist()
    start = time.perf_counter()
    for action in actions:
        env.step(action)
    elapsed = time.perf_counter() - start
    return steps / elapsed, background_count(env.sim)


def time_batch(batch: SumoBatch, steps: int) -> tuple[float, int]:
    batch.reset(seed=0)
    actions = np.random.default_rng(0).integers(3, size=(steps, batch.n_cars))
    start = time.perf_counter()
    for row in actions:
        batch.step(row)
    elapsed = time.perf_counter() - start
    return steps * batch.n_cars / elapsed, background_count(batch.sim)


def time_bare(env, steps: int) -> tuple[float, int]:
    env.reset(seed=0)
    step = env.sim.step_traffic
    start = time.perf_counter()
    for _ in range(steps):
        step()
    elapsed = time.perf_counter() - start
    return steps / elapsed, background_count(env.sim)


def background_count(sim) -> int:
    """Background vehicles in the simulation (the egos left to SUMO may have driven off)."""
    return sum(v not in sim.ego_ids for v in sim.sumo.vehicle.getIDList())


def time_resets(env: SumoEnv, count: int) -> tuple[float, float]:
    """Milliseconds: mean ``reset()`` of known traffic, and a new seed's warm-up reset."""
    env.reset(seed=0)
    start = time.perf_counter()
    for _ in range(count):
        env.reset()
    known = (time.perf_counter() - start) / count
    start = time.perf_counter()
    env.reset(seed=12345)
    fresh = time.perf_counter() - start
    return known * 1e3, fresh * 1e3


def scalar_row(options, vehicles: int) -> tuple:
    env = SumoEnv(options.scenario, vehicles=vehicles, max_ticks=0)
    try:
        env_runs, bare_runs = [], []
        for _ in range(options.repeats):  # interleaved, so drifts in machine load hit both
            env_runs.append(time_env(env, options.steps))
            bare_runs.append(time_bare(env, options.steps))
        known, fresh = time_resets(env, options.resets)
    finally:
        env.close()
    return max(env_runs), max(bare_runs), known, fresh


def batch_row(options, vehicles: int, cars: int) -> tuple:
    batch = SumoBatch(cars, options.scenario, vehicles=vehicles, max_ticks=0,
                      random_start=cars > 1)
    steps = max(options.steps // max(cars // 4, 1), 100)  # about the same wall time per row
    try:
        batch_runs, bare_runs = [], []
        for _ in range(options.repeats):
            batch_runs.append(time_batch(batch, steps))
            bare_runs.append(time_bare(batch, options.steps))
    finally:
        batch.close()
    return max(batch_runs), max(bare_runs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="grid")
    parser.add_argument("--vehicles", type=int, nargs="+", default=[60, 200])
    parser.add_argument("--cars", type=int, nargs="+", default=[1, 8, 32, 64])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--resets", type=int, default=20)
    options = parser.parse_args()

    print(f"scenario {options.scenario}, best of {options.repeats}; shared machine: expect up "
          "to 2x run-to-run noise, compare each row with its own bare loop")
    header = ("vehicles", "env", "car-steps/s", "(running)", "bare steps/s", "(running)",
              "env/bare", "reset() ms", "new seed ms")
    print(" | ".join(f"{h:>12}" for h in header))
    scalar_ratios, goal_rate = [], None
    for vehicles in options.vehicles:
        (rate, left), (bare, bare_left), known, fresh = scalar_row(options, vehicles)
        scalar_ratios.append(rate / bare)
        cells = (vehicles, "Sumo-v0", f"{rate:,.0f}", left, f"{bare:,.0f}", bare_left,
                 f"{rate / bare:.2f}", f"{known:.1f}", f"{fresh:.0f}")
        print(" | ".join(f"{c:>12}" for c in cells), flush=True)
        for cars in options.cars:
            (rate, left), (bare, bare_left) = batch_row(options, vehicles, cars)
            if (cars, vehicles) == BATCH_GOAL[:2]:
                goal_rate = rate
            # env/bare here: car-steps of the batch per step of the bare loop
            cells = (vehicles, f"batch K={cars}", f"{rate:,.0f}", left, f"{bare:,.0f}",
                     bare_left, f"{rate / bare:.2f}", "", "")
            print(" | ".join(f"{c:>12}" for c in cells), flush=True)
    worst = min(scalar_ratios)
    print(f"target Sumo-v0 >= 0.5 x bare: {'met' if worst >= 0.5 else 'NOT met'} "
          f"(worst ratio {worst:.2f})")
    if goal_rate is not None:
        cars, vehicles, goal = BATCH_GOAL
        print(f"goal >= {goal:,} car-steps/s at K = {cars}, {vehicles} vehicles: "
              f"{'met' if goal_rate >= goal else 'NOT met'} ({goal_rate:,.0f})")


if __name__ == "__main__":
    main()

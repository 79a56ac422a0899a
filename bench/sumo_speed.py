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
  first ``reset(seed=...)`` of a new seed (the warm-up);
* SUMO step: the share of the env's or batch's CPU time spent in SUMO's own step
  (``Simulation.step``: ``simulationStep`` and the traffic top-up; placing the egos and reading
  the vehicles near them are libsumo calls too, not counted here), in the best run.

Each figure is the best of ``--repeats`` runs, env and bare interleaved: these machines are
shared and noisy, so compare a row's env figure with its own bare figure. Rates are per wall
second and, in brackets, per CPU second of this process (``time.process_time``: the same on an
idle machine, and less hit by other jobs' load on a busy one).

    PYTHONPATH=. python bench/sumo_speed.py [--scenario grid] [--vehicles 60 200]
        [--cars 1 8 32 64] [--steps 2000]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from results import add_results_argument, write_results

from traffic_dqn.sumo_env.env import SumoEnv
from traffic_dqn.sumo_env.multi import SumoBatch

#: the issue's goal: car-steps per second at K = 32 with 60 background vehicles (env only)
BATCH_GOAL = (32, 60, 20_000)


def clocks() -> tuple[float, float]:
    return time.perf_counter(), time.process_time()


def rates(count: int, start: tuple[float, float]) -> tuple[float, float]:
    """``count`` per wall second and per CPU second since ``start``."""
    wall, cpu = clocks()
    return count / (wall - start[0]), count / max(cpu - start[1], 1e-9)


class SumoStepClock:
    """CPU seconds spent in ``sim.step`` (SUMO's own step) while installed on ``sim``."""

    def __init__(self, sim) -> None:
        self.sim, self.seconds, self._step = sim, 0.0, sim.step

    def timed(self, tick: int) -> None:
        start = time.process_time()
        self._step(tick)
        self.seconds += time.process_time() - start

    def __enter__(self) -> SumoStepClock:
        self.sim.step = self.timed  # on this object only, for the timed loop
        return self

    def __exit__(self, *exc) -> None:
        del self.sim.step


def time_env(env: SumoEnv, steps: int) -> tuple[tuple[float, float], int, float]:
    env.reset(seed=0)
    actions = np.random.default_rng(0).integers(3, size=steps).tolist()
    with SumoStepClock(env.sim) as sumo:
        start = clocks()
        for action in actions:
            env.step(action)
        cpu = time.process_time() - start[1]
    return rates(steps, start), background_count(env.sim), sumo.seconds / cpu


def time_batch(batch: SumoBatch, steps: int) -> tuple[tuple[float, float], int, float]:
    batch.reset(seed=0)
    actions = np.random.default_rng(0).integers(3, size=(steps, batch.n_cars))
    with SumoStepClock(batch.sim) as sumo:
        start = clocks()
        for row in actions:
            batch.step(row)
        cpu = time.process_time() - start[1]
    return rates(steps * batch.n_cars, start), background_count(batch.sim), sumo.seconds / cpu


def time_bare(env, steps: int) -> tuple[tuple[float, float], int]:
    env.reset(seed=0)
    step = env.sim.step_traffic
    start = clocks()
    for _ in range(steps):
        step()
    return rates(steps, start), background_count(env.sim)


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
    add_results_argument(parser, "sumo_speed")
    options = parser.parse_args()

    print(f"scenario {options.scenario}, best of {options.repeats}; shared machine: expect up "
          "to 2x run-to-run noise, compare each row with its own bare loop")
    header = ("vehicles", "env", "car-steps/s", "(running)", "SUMO step", "bare steps/s",
              "(running)", "env/bare", "reset() ms", "new seed ms")
    print(" | ".join(f"{h:>16}" for h in header))
    scalar_ratios, goal_rate, rows = [], None, []

    def show(vehicles, name, env_run, bare_run, resets=("", "")):
        ((rate, rate_cpu), left, sumo_share), ((bare, bare_cpu), bare_left) = env_run, bare_run
        rows.append({"vehicles": vehicles, "env": name, "steps_per_s": rate,
                     "steps_per_cpu_s": rate_cpu, "sumo_step_share": sumo_share,
                     "bare_steps_per_s": bare, "over_bare": rate / bare,
                     "reset_ms": float(resets[0]) if resets[0] else None,
                     "new_seed_ms": float(resets[1]) if resets[1] else None})
        # for a batch, env/bare is car-steps of the batch per step of the bare loop
        cells = (vehicles, name, f"{rate:,.0f} ({rate_cpu:,.0f})", left, f"{sumo_share:.0%}",
                 f"{bare:,.0f} ({bare_cpu:,.0f})", bare_left,
                 f"{rate / bare:.2f} ({rate_cpu / bare_cpu:.2f})", *resets)
        print(" | ".join(f"{c:>16}" for c in cells), flush=True)
        return rate / bare

    for vehicles in options.vehicles:
        env_run, bare_run, known, fresh = scalar_row(options, vehicles)
        scalar_ratios.append(show(vehicles, "Sumo-v0", env_run, bare_run,
                                  (f"{known:.1f}", f"{fresh:.0f}")))
        for cars in options.cars:
            env_run, bare_run = batch_row(options, vehicles, cars)
            if (cars, vehicles) == BATCH_GOAL[:2]:
                goal_rate, goal_sumo = env_run[0], env_run[2]
            show(vehicles, f"batch K={cars}", env_run, bare_run)
    worst = min(scalar_ratios)
    print(f"target Sumo-v0 >= 0.5 x bare: {'met' if worst >= 0.5 else 'NOT met'} "
          f"(worst ratio {worst:.2f})")
    if goal_rate is not None:
        cars, vehicles, goal = BATCH_GOAL
        print(f"goal >= {goal:,} car-steps/s at K = {cars}, {vehicles} vehicles: "
              f"{'met' if goal_rate[0] >= goal else 'NOT met'} ({goal_rate[0]:,.0f} per wall "
              f"second, {goal_rate[1]:,.0f} per CPU second; SUMO's own step {goal_sumo:.0%} of "
              "the time)")
    write_results(options.results, "sumo_speed", rows,
                  notes=f"scenario {options.scenario}, best of {options.repeats}; a batch's "
                  "steps_per_s are car-steps (K per SUMO step); over_bare: against SUMO's bare "
                  "simulationStep loop on the same simulation, in the same run",
                  goal={"cars": BATCH_GOAL[0], "vehicles": BATCH_GOAL[1],
                        "car_steps_per_s": BATCH_GOAL[2]})


if __name__ == "__main__":
    main()

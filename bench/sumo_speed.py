"""Speed of the SUMO env: env steps per second next to SUMO's bare ``simulationStep`` loop.

For each background traffic size, in one process and on the same warm traffic:

* env: ``SumoEnv.step`` with seeded random actions (the ego placed by ``moveToXY``, SUMO stepped,
  nearby vehicles read, sensors, route waypoint, reward);
* bare: SUMO's own ``simulationStep()`` plus the traffic top-up (an arrived car is replaced,
  as in the env; without it the traffic drains away and the loop measures an empty network),
  the ego left to SUMO; nothing read or placed;
* reset: ``reset()`` (reload the warm state, run the traffic on by the random jitter) and the
  first ``reset(seed=...)`` of a new seed (the warm-up).

Each figure is the best of ``--repeats`` runs: these machines are shared and noisy.

    PYTHONPATH=. python bench/sumo_speed.py [--scenario grid] [--vehicles 60 200] [--steps 2000]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from traffic_dqn.sumo_env.env import SumoEnv


def time_env(env: SumoEnv, steps: int) -> tuple[float, int]:
    env.reset(seed=0)
    actions = np.random.default_rng(0).integers(3, size=steps).tolist()
    start = time.perf_counter()
    for action in actions:
        env.step(action)
    elapsed = time.perf_counter() - start
    return steps / elapsed, env.sim.sumo.vehicle.getIDCount() - 1  # less the ego


def time_bare(env: SumoEnv, steps: int) -> tuple[float, int]:
    env.reset(seed=0)
    step = env.sim.step_traffic
    start = time.perf_counter()
    for _ in range(steps):
        step()
    elapsed = time.perf_counter() - start
    return steps / elapsed, env.sim.sumo.vehicle.getIDCount() - 1  # less the ego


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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="grid")
    parser.add_argument("--vehicles", type=int, nargs="+", default=[60, 200])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--resets", type=int, default=20)
    options = parser.parse_args()

    rows = []
    for vehicles in options.vehicles:
        env = SumoEnv(options.scenario, vehicles=vehicles, max_ticks=0)
        try:
            env_runs, bare_runs = [], []
            for _ in range(options.repeats):  # interleaved, so drifts in machine load hit both
                env_runs.append(time_env(env, options.steps))
                bare_runs.append(time_bare(env, options.steps))
            (env_rate, env_left), (bare_rate, bare_left) = max(env_runs), max(bare_runs)
            known, fresh = time_resets(env, options.resets)
        finally:
            env.close()
        rows.append((vehicles, env_rate, env_left, bare_rate, bare_left, known, fresh))

    print(f"scenario {options.scenario}, {options.steps} steps, best of {options.repeats}; "
          "shared machine: expect up to 2x run-to-run noise")
    header = ("vehicles", "env steps/s", "(running)", "bare steps/s", "(running)", "env/bare",
              "reset() ms", "new seed ms")
    print(" | ".join(f"{h:>12}" for h in header))
    for vehicles, env_rate, env_left, bare_rate, bare_left, known, fresh in rows:
        cells = (vehicles, f"{env_rate:,.0f}", env_left, f"{bare_rate:,.0f}", bare_left,
                 f"{env_rate / bare_rate:.2f}", f"{known:.1f}", f"{fresh:.0f}")
        print(" | ".join(f"{c:>12}" for c in cells))
    slowest = min(row[1] / row[3] for row in rows)
    print(f"target env >= 0.5 x bare: {'met' if slowest >= 0.5 else 'NOT met'} "
          f"(worst ratio {slowest:.2f})")


if __name__ == "__main__":
    main()

"""Steps per second of the highway-env backend next to highway-env's own envs, in one run.

Each row drives one env with seeded random actions, no rendering, resetting (with the next seed)
whenever an episode ends, and counts resets in the time: highway-env's own envs end at every crash.
Rows: ``traffic_dqn/Highway-v0`` for each scenario, and highway-env's own env of that scenario with
its own settings and its default action space (``highway-fast-v0`` is the issue's reference). As one
highway-env step is 1 s of simulated time (``policy_frequency`` 1) and one of ours 1/15 s (highway)
or 1/5 s, the table also gives simulated seconds per wall-clock second. Run:

    PYTHONPATH=. python bench/highway_speed.py [--seconds 5] [--scenarios highway roundabout]

Timings on a shared machine vary (up to 2x between runs); compare rows of the same run.
"""

from __future__ import annotations

import argparse
import time
import warnings

import gymnasium as gym
from results import add_results_argument, write_results

import traffic_dqn  # noqa: F401 - registers traffic_dqn/Highway-v0
from traffic_dqn.highway.env import SCENARIOS


def steps_per_second(env: gym.Env, seconds: float) -> tuple[float, int]:
    """(steps/s, episodes started) over about ``seconds`` of wall-clock time, random actions."""
    env.action_space.seed(0)
    episode = 0
    env.reset(seed=episode)
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        steps += 1
        if terminated or truncated:
            episode += 1
            env.reset(seed=episode)
    return steps / (time.perf_counter() - start), episode + 1


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=5.0, help="wall-clock seconds per row")
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    add_results_argument(parser, "highway_speed")
    args = parser.parse_args(argv)
    warnings.filterwarnings("ignore", category=DeprecationWarning)  # highway-env's old ids

    print(f"random actions, no rendering, about {args.seconds:g} s per row")
    print(f"{'env':44} {'steps/s':>9} {'sim s / s':>10} {'episodes':>9}")
    results = []
    for name in args.scenarios:
        scenario = SCENARIOS[name]
        ours = gym.make("traffic_dqn/Highway-v0", scenario=name)
        own = gym.make(scenario.env_id)
        rows = [
            (f"traffic_dqn/Highway-v0 scenario={name}", ours, ours.unwrapped.seconds_per_tick),
            (f"highway-env {scenario.env_id}", own, 1 / own.unwrapped.config["policy_frequency"]),
        ]
        for label, env, seconds_per_step in rows:
            rate, episodes = steps_per_second(env, args.seconds)
            print(f"{label:44} {rate:>9,.0f} {rate * seconds_per_step:>10,.1f} {episodes:>9}")
            results.append({"scenario": name, "env": label, "steps_per_s": rate,
                            "sim_seconds_per_s": rate * seconds_per_step, "episodes": episodes})
            env.close()
    write_results(args.results, "highway_speed", results, argv=argv,
                  notes=f"random actions, no rendering, about {args.seconds:g} s per row")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

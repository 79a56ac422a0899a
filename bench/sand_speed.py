"""Single-env steps per second of the sand env, without rendering.

Measures the bare :class:`~traffic_dqn.sand_env.env.SandEnv` and the same env through
``gymnasium.make`` (with its default wrappers: order enforcing, passive env checker) on the built-in
maps, with one fixed, seeded action sequence, best of a few repeats. Run:

    PYTHONPATH=. python bench/sand_speed.py [--steps 50000] [--repeats 5] [--maps task1 task2]

Target: >= 100,000 steps/s for the bare env.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np

import traffic_dqn  # noqa: F401 - registers traffic_dqn/Sand-v0
from traffic_dqn.sand_env.env import SandEnv

TARGET = 100_000


def steps_per_second(env, actions: list[int], repeats: int) -> float:
    """Best of ``repeats`` runs of ``actions`` from the same seeded reset (no truncation)."""
    best = float("inf")
    step = env.step
    for _ in range(repeats):
        env.reset(seed=0)
        start = time.perf_counter()
        for action in actions:
            step(action)
        best = min(best, time.perf_counter() - start)
    return len(actions) / best


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=50_000, help="steps per repeat")
    parser.add_argument("--repeats", type=int, default=5, help="repeats; the best one counts")
    parser.add_argument("--maps", nargs="+", default=["task1", "task2"], help="built-in maps")
    args = parser.parse_args(argv)

    # Fixed and seeded; biased to straight so the car crosses the map, touches sand and walls.
    actions = np.random.default_rng(0).choice(3, size=args.steps, p=[0.5, 0.25, 0.25]).tolist()
    print(f"{args.steps:,} steps x best of {args.repeats}, no rendering, max_ticks=0")
    print(f"{'map':8} {'bare SandEnv':>14} {'gymnasium.make':>16}")
    slowest = float("inf")
    for name in args.maps:
        bare = steps_per_second(SandEnv(map=name, max_ticks=0), actions, args.repeats)
        made = gym.make("traffic_dqn/Sand-v0", map=name, max_ticks=0)
        wrapped = steps_per_second(made, actions, args.repeats)
        made.close()
        slowest = min(slowest, bare)
        print(f"{name:8} {bare:>12,.0f}/s {wrapped:>14,.0f}/s")
    verdict = "meets" if slowest >= TARGET else "is BELOW"
    print(f"bare env {verdict} the target of {TARGET:,} steps/s (slowest {slowest:,.0f}/s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

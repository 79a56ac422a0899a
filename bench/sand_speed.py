"""Steps per second of the sand world: the scalar env, the batch of N cars, the vector env.

Prints, all from the same run (the machine is shared: compare within one run, not across runs):

* the bare scalar :class:`~traffic_dqn.sand_env.env.SandEnv` and the same env through
  ``gymnasium.make`` (its default wrappers), steps/s;
* :class:`~traffic_dqn.sand_env.batch.SandBatch` at N = 1, 64, 1,024 and 4,096 cars, car-steps/s,
  from the centre start (the task) and from random starts;
* the Gymnasium vector env (``gymnasium.make_vec(..., vectorization_mode="vector_entry_point")``)
  at 4,096 cars;
* a bare float32 numpy loop of the same rules (no info, no exactness), as the yardstick of what
  this machine does at the moment: the ratio to it is the figure that survives the load.

Every contender runs in short timed bursts, interleaved with the others, and the best burst counts
(the least disturbed by other processes). Run:

    PYTHONPATH=. python bench/sand_speed.py [--ticks 20] [--rounds 15] [--map task3]

Targets: >= 100,000 steps/s for the bare scalar env; >= 5,000,000 car-steps/s for SandBatch at
4,096 cars.
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable

import gymnasium as gym
import numpy as np
from results import add_results_argument, write_results

import traffic_dqn  # noqa: F401 - registers traffic_dqn/Sand-v0
from traffic_dqn.sand_env.batch import SandBatch
from traffic_dqn.sand_env.env import SandEnv
from traffic_dqn.sand_env.maps import load_map

SCALAR_TARGET = 100_000
BATCH_TARGET = 5_000_000
CARS = (1, 64, 1024, 4096)


class BareNumpyCars:
    """Sand-v0's rules as a plain float32 numpy loop: 3 sensors from a summed-area table, the
    reward, the border, the goal flip, the observation. No info, no resets, no exactness."""

    def __init__(self, n: int, sand: np.ndarray) -> None:
        self.w, self.h = sand.shape
        table = np.zeros((self.w + 1, self.h + 1), np.int32)
        table[1:, 1:] = sand.cumsum(0).cumsum(1)
        self.sat, self.sand, self.stride = table.ravel(), sand.ravel(), self.h + 1
        self.x = np.full(n, self.w / 2, np.float32)
        self.y = np.full(n, self.h / 2, np.float32)
        self.heading = np.zeros(n, np.float32)
        self.vx, self.vy = np.full(n, 6, np.float32), np.zeros(n, np.float32)
        self.gx, self.gy = np.full(n, 10, np.float32), np.full(n, self.h - 10, np.float32)
        self.last = np.zeros(n, np.float32)
        self.rotations = np.float32([0, 20, -20])
        self.offsets = np.radians(np.float32([0, 30, -30]))[:, None]
        s = self.stride
        self.corners = np.array([20 * s + 20, 20, 20 * s, 0])[:, None, None]
        self.rewards = np.float32([-1, 0.1, -0.2, -1])

    def step(self, actions: np.ndarray):
        w, h = self.w, self.h
        self.x += self.vx
        self.y += self.vy
        self.heading = (self.heading + self.rotations[actions]) % 360
        angles = np.radians(self.heading) + self.offsets
        cos, sin = np.cos(angles), np.sin(angles)
        px, py = self.x + 30 * cos, self.y + 30 * sin
        off = (px < 10) | (py < 10) | (px > w - 10) | (py > h - 10)
        ix = np.clip(px, 10, w - 10).astype(np.intp) - 10
        iy = np.clip(py, 10, h - 10).astype(np.intp) - 10
        sums = np.take(self.sat, (ix * self.stride + iy) + self.corners)
        counts = sums[0] - sums[1] - sums[2] + sums[3]
        signals = np.where(off, 1.0, counts / 400).astype(np.float32)
        distance = np.hypot(self.gx - self.x, self.gy - self.y)
        cx = np.clip(self.x, 0, w - 1).astype(np.intp)
        cy = np.clip(self.y, 0, h - 1).astype(np.intp)
        on_sand = self.sand[cx * h + cy] != 0
        speed = np.where(on_sand, 1, 6).astype(np.float32)
        self.vx, self.vy = speed * cos[0], speed * sin[0]
        term = np.where(on_sand, 0, np.where(distance < self.last, 1, 2))
        border = (self.x < 10) | (self.x > w - 10) | (self.y < 10) | (self.y > h - 10)
        np.clip(self.x, 10, w - 10, out=self.x)
        np.clip(self.y, 10, h - 10, out=self.y)
        term[border] = 3
        flip = distance < 100
        self.gx = np.where(flip, w - self.gx, self.gx)
        self.gy = np.where(flip, h - self.gy, self.gy)
        self.last = distance
        dx, dy = self.gx - self.x, self.gy - self.y
        o = -np.arctan2(self.vx * dy - self.vy * dx, self.vx * dx + self.vy * dy) / np.pi
        obs = np.stack([signals[0], signals[1], signals[2], o, -o], axis=1).astype(np.float32)
        return obs, self.rewards[term]


def best_rates(contenders: dict[str, tuple[Callable[[int], None], int]], ticks: int,
               rounds: int) -> tuple[dict[str, float], dict[str, float]]:
    """Steps/s of each ``name -> (run(ticks), cars per tick)``, by the wall clock and by this
    process's CPU time: best burst of ``rounds``, the contenders interleaved round by round."""
    wall = dict.fromkeys(contenders, math.inf)
    cpu = dict.fromkeys(contenders, math.inf)
    for run, _ in contenders.values():
        run(2)  # warm up: compiles, fills caches
    for _ in range(rounds):
        for name, (run, _) in contenders.items():
            start, start_cpu = time.perf_counter(), time.process_time()
            run(ticks)
            wall[name] = min(wall[name], time.perf_counter() - start)
            cpu[name] = min(cpu[name], time.process_time() - start_cpu)
    return tuple(  # type: ignore[return-value]
        {name: ticks * cars / best[name] for name, (_, cars) in contenders.items()}
        for best in (wall, cpu)
    )


def scalar_runner(env, seed_actions: np.ndarray):
    env.reset(seed=0)
    actions = seed_actions.tolist()
    step = env.step

    def run(ticks: int) -> None:
        for action in actions[:ticks]:
            step(action)

    return run


def batch_runner(world, actions: np.ndarray):
    if hasattr(world, "reset"):
        world.reset(seed=0)

    def run(ticks: int) -> None:
        for tick in range(ticks):
            world.step(actions[tick % len(actions)])

    return run


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=20, help="ticks per timed burst")
    parser.add_argument("--rounds", type=int, default=15, help="bursts; the best one counts")
    parser.add_argument("--map", default="task3", help="map of every contender")
    add_results_argument(parser, "sand_speed")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(0)
    # biased to straight so cars cross the map, touch sand and walls
    scalar_ticks = 200 * args.ticks

    def car_actions(n: int) -> np.ndarray:
        return rng.choice(3, size=(64, n), p=[0.5, 0.25, 0.25])

    contenders: dict[str, tuple[Callable[[int], None], int]] = {}
    scalar_actions = rng.choice(3, size=scalar_ticks, p=[0.5, 0.25, 0.25])
    contenders["SandEnv (scalar)"] = (
        _scaled(scalar_runner(SandEnv(map=args.map, max_ticks=0), scalar_actions), 200), 200)
    made = gym.make("traffic_dqn/Sand-v0", map=args.map, max_ticks=0)
    contenders["gymnasium.make (scalar)"] = (
        _scaled(scalar_runner(made, scalar_actions), 200), 200)
    for n in CARS:
        world = SandBatch(n, map=args.map, max_ticks=0)
        contenders[f"SandBatch N={n:,}"] = (batch_runner(world, car_actions(n)), n)
    for n in (1024, 4096):
        world = SandBatch(n, map=args.map, max_ticks=0, random_start=True)
        contenders[f"SandBatch N={n:,} random starts"] = (batch_runner(world, car_actions(n)), n)
    vector = gym.make_vec("traffic_dqn/Sand-v0", num_envs=4096,
                          vectorization_mode="vector_entry_point", map=args.map, max_ticks=0)
    contenders["make_vec N=4,096"] = (batch_runner(_VectorAsWorld(vector), car_actions(4096)),
                                      4096)
    for n in (1024, 4096):
        bare = BareNumpyCars(n, load_map(args.map))
        contenders[f"bare numpy N={n:,}"] = (batch_runner(bare, car_actions(n)), n)

    wall, cpu = best_rates(contenders, args.ticks, args.rounds)
    print(f"map {args.map}, max_ticks=0, best of {args.rounds} interleaved bursts of "
          f"{args.ticks} ticks ({scalar_ticks:,} steps for the scalar envs); wall clock, and "
          "this process's CPU time (what other processes' load takes out of the wall figure)")
    print(f"{'contender':34} {'steps/s wall':>14} {'/ bare':>7} {'steps/s CPU':>14} {'/ bare':>7}")
    rows = []
    for name in contenders:
        n = int(name.split("N=")[1].split()[0].replace(",", "")) if "N=" in name else None
        bare = f"bare numpy N={n:,}" if n else ""
        row = f"{name:34}"
        cells: dict = {"contender": name}
        for clock, rates in (("wall", wall), ("cpu", cpu)):
            ratio = rates[name] / rates[bare] if bare in rates and bare != name else None
            row += f" {rates[name]:>14,.0f} " + (f"{ratio:6.2f}x" if ratio else " " * 7)
            cells |= {f"steps_per_s_{clock}": rates[name], f"over_bare_{clock}": ratio}
        print(row)
        rows.append(cells)
    write_results(args.results, "sand_speed", rows, argv=argv,
                  notes=f"map {args.map}; best of {args.rounds} interleaved bursts; over_bare: "
                  "the ratio to the bare numpy loop with as many cars, in the same run",
                  targets={"scalar": SCALAR_TARGET, "batch_4096": BATCH_TARGET})
    for label, key, target in (("scalar SandEnv", "SandEnv (scalar)", SCALAR_TARGET),
                               ("SandBatch at 4,096 cars", "SandBatch N=4,096", BATCH_TARGET)):
        verdict = "meets" if wall[key] >= target else "is BELOW"
        print(f"{label} {verdict} the target of {target:,} steps/s by the wall clock "
              f"({wall[key]:,.0f}/s; by CPU time {cpu[key]:,.0f}/s)")
    return 0


def _scaled(run: Callable[[int], None], factor: int) -> Callable[[int], None]:
    """A scalar env's burst is ``factor`` times longer (one car per step: ``factor`` steps per
    burst tick, as if ``factor`` cars)."""
    return lambda ticks: run(ticks * factor)


class _VectorAsWorld:
    """The vector env behind the batch runner's reset(seed) / step(actions)."""

    def __init__(self, env) -> None:
        self.env = env

    def reset(self, seed: int) -> None:
        self.env.reset(seed=seed)

    def step(self, actions: np.ndarray) -> None:
        self.env.step(actions)


if __name__ == "__main__":
    raise SystemExit(main())

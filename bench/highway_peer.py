"""Our car on highway-env's highway beside highway-env's own DQN baseline, in one run (issue 22).

The peer is the baseline highway-env documents: Stable-Baselines3's ``DQN`` on
``highway-fast-v0`` with its own observation and action (``Kinematics``, ``DiscreteMetaAction``:
lane changes and speed levels), an MLP of [256, 256], learning rate 5e-4, memory 15,000, learning
after 200 steps, batch 32, gamma 0.8, one gradient step per step, target every 50, 20,000 steps
(one a simulated second). Ours is a recipe (default ``highway_highway_traffic``: the 5 sand
inputs and 3 actions, the world's car-following) trained on ``Highway-v0``'s highway, which is
``highway-fast-v0``'s road and traffic, with the recipe's own budget.

Each seed's brains are driven greedily, learning off, over ``--episodes`` episodes of 30
simulated seconds (episode k seeded with the seed + k; highway-fast-v0 ends an episode at its
first crash, ours drives on). Printed per learner: crashes per km (a crash: each contact with a
vehicle counted once), km per episode, mean speed, training wall seconds (evaluations excluded),
means over seeds with 95 % bootstrap intervals. The goal: fewer crashes per km than the peer, in
a tenth of its training wall time. Both learners share one process pool, so both see the same
machine load.

    python bench/highway_peer.py                          # seeds 0-4, 2 processes
    python bench/highway_peer.py --seeds 0 --steps 500 --set total_ticks=500 --episodes 1
    pip install -e '.[peers]'                             # SB3, if not installed
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import sys
import tempfile
import time
from pathlib import Path

from results import add_results_argument, write_results

PEER = "sb3-dqn (highway-env's baseline)"
EPISODE_S = 30.0  # highway-fast-v0's duration
EPISODE_TICKS = 450  # the same 30 s of Highway-v0's highway, at its 15 ticks a second


def run_peer(seed: int, steps: int, episodes: int) -> dict:
    import gymnasium as gym
    import highway_env  # noqa: F401 - registers highway-fast-v0
    import torch
    from stable_baselines3 import DQN

    torch.set_num_threads(1)
    env = gym.make("highway-fast-v0")
    model = DQN("MlpPolicy", env, policy_kwargs={"net_arch": [256, 256]}, learning_rate=5e-4,
                buffer_size=15_000, learning_starts=200, batch_size=32, gamma=0.8, train_freq=1,
                gradient_steps=1, target_update_interval=50, seed=seed, device="cpu", verbose=0)
    started = time.perf_counter()
    model.learn(total_timesteps=steps)
    train_seconds = time.perf_counter() - started
    crashes = metres = seconds = 0.0
    for k in range(episodes):
        obs, _ = env.reset(seed=seed + k)
        road = env.unwrapped
        step_s = 1.0 / road.config["policy_frequency"]
        done = False
        while not done:
            x = road.vehicle.position[0]  # the highway runs along x
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = env.step(action)
            metres += road.vehicle.position[0] - x
            seconds += step_s
            done = terminated or truncated
        crashes += bool(info["crashed"])
    env.close()
    return {"learner": PEER, "seed": seed, "ticks": steps, "train_seconds": train_seconds,
            "crashes": crashes, "metres": metres, "seconds": seconds}


def run_ours(recipe_name: str, overrides: list[str], seed: int, episodes: int) -> dict:
    import torch

    from traffic_dqn.studies.transfer import evaluate_run
    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import Learner

    torch.set_num_threads(1)
    recipe = load_recipe(recipe_name, [f"seed={seed}", "logger.progress=false",
                                       "logger.eval_every=1000000000",
                                       "logger.save_every=1000000000", *overrides])
    with tempfile.TemporaryDirectory() as tmp:
        learner = Learner(recipe, Path(tmp) / "run")
        while not learner.done:
            learner.step()
        learner.close()
        result = evaluate_run(Path(tmp) / "run" / "brain.pt", recipe, ticks=EPISODE_TICKS,
                              episodes=episodes, seed=seed)
    return {"learner": recipe_name, "seed": seed, "ticks": learner.progress.tick,
            "train_seconds": learner.progress.wall_seconds, "crashes": result.collisions,
            "metres": result.distance_driven, "seconds": result.ticks * result.seconds_per_tick}


def run_job(job: tuple) -> dict:
    kind, *args = job
    return run_peer(*args) if kind == "peer" else run_ours(*args)


def summary(runs: list[dict], learner: str) -> dict:
    from traffic_dqn.studies.statistics import bootstrap_mean

    rs = sorted((r for r in runs if r["learner"] == learner), key=lambda r: r["seed"])

    def figure(values):
        mean, low, high = bootstrap_mean(values)
        return {"mean": mean, "low": low, "high": high}

    return {"learner": learner, "seeds": len(rs),
            "crashes_per_km": figure([r["crashes"] / max(r["metres"] / 1000, 1e-9) for r in rs]),
            "km_per_episode": figure([r["metres"] / 1000 / max(r["seconds"] / EPISODE_S, 1e-9)
                                      for r in rs]),
            "mean_speed_mps": figure([r["metres"] / max(r["seconds"], 1e-9) for r in rs]),
            "train_seconds": figure([r["train_seconds"] for r in rs])}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4])
    parser.add_argument("--steps", type=int, default=20_000, help="the peer's training steps")
    parser.add_argument("--recipe", default="highway_highway_traffic", help="ours")
    parser.add_argument("--set", action="append", default=[], dest="overrides",
                        help="an override of our recipe, e.g. total_ticks=500")
    parser.add_argument("--episodes", type=int, default=10, help="greedy episodes a seed")
    parser.add_argument("--jobs", type=int, default=2, help="runs in parallel (processes)")
    add_results_argument(parser, "highway_peer")
    args = parser.parse_args(argv)
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        parser.error("the peer needs Stable-Baselines3: pip install -e '.[peers]'")
    jobs = [job for seed in args.seeds for job in (("peer", seed, args.steps, args.episodes),
                                                     ("ours", args.recipe, args.overrides,
                                                      seed, args.episodes))]
    runs = []
    with mp.get_context("spawn").Pool(args.jobs) as pool:
        for run in pool.imap_unordered(run_job, jobs):
            runs.append(run)
            print(f"  {run['learner']} seed {run['seed']}: {run['crashes']:.0f} crashes in "
                  f"{run['metres'] / 1000:.2f} km, {run['seconds']:.0f} s driven; trained "
                  f"{run['ticks']:,} steps in {run['train_seconds']:.1f} s", flush=True)
    rows = [summary(runs, learner) for learner in (PEER, args.recipe)]
    print("\n| learner | seeds | crashes / km | km / 30 s episode | mean speed m/s | train s |")
    print("|---|---:|---|---|---|---|")
    for row in rows:
        cells = [f"{row[k]['mean']:.2f} [{row[k]['low']:.2f}, {row[k]['high']:.2f}]"
                 for k in ("crashes_per_km", "km_per_episode", "mean_speed_mps", "train_seconds")]
        print(f"| {row['learner']} | {row['seeds']} | " + " | ".join(cells) + " |")
    peer, ours = rows
    fewer = ours["crashes_per_km"]["mean"] < peer["crashes_per_km"]["mean"]
    faster = ours["train_seconds"]["mean"] <= peer["train_seconds"]["mean"] / 10
    print(f"\nfewer crashes per km: {'met' if fewer else 'NOT met'}; in a tenth of the peer's "
          f"training wall time: {'met' if faster else 'NOT met'}")
    write_results(args.results, "highway_peer", rows, runs=runs, argv=argv,
                  notes=f"{args.episodes} greedy episodes of 30 s a seed; means over seeds, "
                        f"[95 % bootstrap interval]; {args.jobs} runs in parallel in one pool")
    return 0


if __name__ == "__main__":
    sys.exit(main())

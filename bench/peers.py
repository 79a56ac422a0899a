"""Our recipes beside Stable-Baselines3's DQN, on the same maps, seeds and pass criterion.

The peer is SB3's ``DQN`` with the original program's hyperparameters (gamma 0.9, Adam 1e-3,
batch 100, memory 100,000, learning after 100 transitions, one update a tick, no target network,
one hidden layer of 30, no gradient clipping) and its own epsilon-greedy exploration, 1 -> 0.05
over the first ``--explore-ticks`` ticks (600 on task1, 1,200 elsewhere). It trains on
``traffic_dqn/Sand-v0`` with the ``[env]`` table of ``<task>_faithful``, as our faithful preset.

Both are judged alike: every 500 training ticks the greedy policy drives 5,000 ticks from the
centre with learning off (``traffic_dqn.training.evaluate``); a run passes after three passing
evaluations in a row. Printed per learner and task: ticks to pass and training wall seconds to pass
(evaluations excluded; medians over the seeds that passed, with how many did), total wall seconds
and training ticks per second. All runs share one process pool, so ours and the peer's see the same
machine load.

    python bench/peers.py                                  # task1 task2, SB3 + default, 5 seeds
    python bench/peers.py --tasks task1 --presets default fast --seeds 3
    pip install -e '.[peers]'                              # SB3, if not installed
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import statistics
import tempfile
import time
from pathlib import Path

from results import add_results_argument, write_results

from traffic_dqn.studies.study import PassStreak

EVAL_EVERY = 500
EVAL_TICKS = 5000
PEER = "sb3-dqn"


def run_peer(task: str, seed: int, budget: int, explore_ticks: int) -> dict:
    import torch
    from stable_baselines3 import DQN
    from stable_baselines3.common.callbacks import BaseCallback

    from traffic_dqn.backends import parse_env_table
    from traffic_dqn.training.evaluate import GreedyDriver
    from traffic_dqn.training.recipe import load_recipe

    torch.set_num_threads(1)
    spec = parse_env_table(load_recipe(f"{task}_faithful").env)
    env = spec.make_gym()
    streak = PassStreak()
    evaluation = GreedyDriver(spec.for_evaluation())

    class Judge(BaseCallback):
        """Evaluates every EVAL_EVERY ticks; the clock stops while it does."""

        def _on_training_start(self) -> None:
            self.train_seconds, self.mark = 0.0, time.perf_counter()

        def _on_step(self) -> bool:
            if self.num_timesteps % EVAL_EVERY:
                return True
            self.train_seconds += time.perf_counter() - self.mark
            # the MLP behind SB3's (identity) flatten of the 5 inputs
            result = evaluation.drive(self.model.q_net.q_net, EVAL_TICKS, seed=seed)
            done = streak.see(self.num_timesteps, result, self.train_seconds)
            self.mark = time.perf_counter()
            return not done

    model = DQN(
        "MlpPolicy", env, learning_rate=1e-3, buffer_size=100_000, learning_starts=100,
        batch_size=100, gamma=0.9, train_freq=1, gradient_steps=1, target_update_interval=1,
        exploration_fraction=explore_ticks / budget, exploration_initial_eps=1.0,
        exploration_final_eps=0.05, max_grad_norm=1e12, policy_kwargs={"net_arch": [30]},
        seed=seed, device="cpu", verbose=0,
    )
    judge = Judge()
    started = time.perf_counter()
    model.learn(total_timesteps=budget, callback=judge)
    judge.train_seconds += time.perf_counter() - judge.mark  # the ticks after the last evaluation
    env.close()
    return {"learner": PEER, "task": task, "seed": seed, "passed_at": streak.passed_at,
            "passed_wall": streak.seconds_to_pass, "ticks": model.num_timesteps,
            "train_seconds": judge.train_seconds, "total_seconds": time.perf_counter() - started}


def run_ours(task: str, preset: str, seed: int, budget: int) -> dict:
    import torch

    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import Learner

    torch.set_num_threads(1)
    recipe = load_recipe(f"{task}_{preset}", [
        f"seed={seed}", f"total_ticks={budget}", f"logger.eval_every={EVAL_EVERY}",
        f"logger.eval_ticks={EVAL_TICKS}", "logger.progress=false",
        "logger.save_every=1000000000"])
    streak = PassStreak()
    holder: dict = {}

    def judge(tick, result) -> bool:
        return streak.see(tick, result, holder["learner"].progress.wall_seconds)

    with tempfile.TemporaryDirectory() as tmp:
        started = time.perf_counter()
        learner = holder["learner"] = Learner(recipe, Path(tmp) / "run", on_eval=judge)
        while not learner.done:
            learner.step()
        learner.close()
        total = time.perf_counter() - started
    return {"learner": preset, "task": task, "seed": seed, "passed_at": streak.passed_at,
            "passed_wall": streak.seconds_to_pass, "ticks": learner.progress.tick,
            "train_seconds": learner.progress.wall_seconds, "total_seconds": total}


def run_job(job: tuple) -> dict:
    kind, *args = job
    return run_peer(*args) if kind == "peer" else run_ours(*args)


def _median(values: list, fmt: str) -> str:
    done = [v for v in values if v is not None]
    if not done:
        return "-"
    return f"{format(statistics.median(done), fmt)} ({len(done)}/{len(values)})"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tasks", nargs="+", default=["task1", "task2"])
    parser.add_argument("--presets", nargs="+", default=["default"],
                        help="our recipes train/<task>_<preset>.toml beside the peer")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--budget", type=int, default=50_000, help="ticks per run at most")
    parser.add_argument("--explore-ticks", type=int, default=None,
                        help="the peer's epsilon decay (default: 600 on task1, 1,200 elsewhere)")
    parser.add_argument("--jobs", type=int, default=2, help="runs in parallel (processes)")
    parser.add_argument("--no-peer", action="store_true", help="only our recipes")
    add_results_argument(parser, "peers")
    args = parser.parse_args()
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        if not args.no_peer:
            parser.error("the peer needs Stable-Baselines3: pip install -e '.[peers]' "
                         "(or pass --no-peer)")

    from traffic_dqn.training.recipe import RECIPE_DIR

    jobs: list[tuple] = []
    for task in args.tasks:
        explore = args.explore_ticks or (600 if task == "task1" else 1200)
        for seed in range(args.seeds):
            if not args.no_peer:
                jobs.append(("peer", task, seed, args.budget, explore))
            for preset in args.presets:
                if (RECIPE_DIR / f"{task}_{preset}.toml").is_file():
                    jobs.append(("ours", task, preset, seed, args.budget))
    results = []
    with mp.get_context("spawn").Pool(args.jobs) as pool:
        for r in pool.imap_unordered(run_job, jobs):
            results.append(r)
            wall = f"{r['passed_wall']:.1f} s" if r["passed_wall"] is not None else "-"
            print(f"  {r['task']:8s} {r['learner']:9s} seed {r['seed']}: pass@ {r['passed_at']}"
                  f" after {wall} of training; {r['ticks']:,} ticks in "
                  f"{r['train_seconds']:.1f} s ({r['total_seconds']:.1f} s with evaluations)",
                  flush=True)

    print(f"\nmedians over seeds that passed (passed / seeds); budget {args.budget:,} ticks")
    print(f"{'task':8s} {'learner':9s} {'ticks to pass':>16s} {'train s to pass':>16s} "
          f"{'total s':>8s} {'ticks/s':>9s}")
    learners = ([] if args.no_peer else [PEER]) + list(args.presets)
    table = []
    for task in args.tasks:
        for learner in learners:
            rs = [r for r in results if r["task"] == task and r["learner"] == learner]
            if not rs:
                continue
            rate = statistics.median(r["ticks"] / max(r["train_seconds"], 1e-9) for r in rs)
            print(f"{task:8s} {learner:9s} {_median([r['passed_at'] for r in rs], ',.0f'):>16s} "
                  f"{_median([r['passed_wall'] for r in rs], '.2f'):>16s} "
                  f"{statistics.median(r['total_seconds'] for r in rs):>8.1f} {rate:>9,.0f}")
            passed = [r for r in rs if r["passed_at"] is not None]
            table.append({
                "task": task, "learner": learner, "seeds": len(rs), "passes": len(passed),
                "ticks_to_pass":
                    statistics.median(r["passed_at"] for r in passed) if passed else None,
                "train_s_to_pass":
                    statistics.median(r["passed_wall"] for r in passed) if passed else None,
                "total_s": statistics.median(r["total_seconds"] for r in rs),
                "ticks_per_s": rate})
    write_results(args.results, "peers", table, runs=results,
                  notes=f"medians over the seeds that passed; budget {args.budget:,} ticks; "
                  f"{args.jobs} runs in parallel in one pool, so both learners see the same load")


if __name__ == "__main__":
    main()

"""How fast each preset learns each task: the table of issue 3.

For every (task, preset, seed) it trains the recipe ``train/<task>_<preset>.toml`` and, every 500
ticks, evaluates the greedy policy (learning off, 5,000 ticks). It reports

* ``pass@``: the tick at which the policy has passed three evaluations in a row (a pass: the goal
  reached at least 10 times, under 2 % of ticks on sand or at a border), or ``-`` within the budget,
* ``0.08@``: the tick at which the paper's score (mean of the last 1,000 rewards, once 1,000
  rewards are in) first reaches 0.08,
* ``final``: the score at the end, and training ticks per second (evaluation excluded).

Ticks are summed over all cars. Runs stop early once both figures are known.

    python bench/learning.py                       # every task, both presets, 5 seeds
    python bench/learning.py --tasks task1 --presets faithful default --seeds 3 --jobs 2
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import statistics
import tempfile
import time
from pathlib import Path

PASSES_IN_A_ROW = 3
SCORE_MARK = 0.08


def run_one(job: tuple[str, str, int, int, list[str]]) -> dict:
    import torch

    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import Learner

    task, preset, seed, budget, extra = job
    torch.set_num_threads(1)
    overrides = [f"seed={seed}", f"total_ticks={budget}", "logger.eval_every=500",
                 "logger.eval_ticks=5000", "logger.progress=false", "logger.log_every=100",
                 "logger.save_every=1000000000", *extra]
    recipe = load_recipe(f"{task}_{preset}", overrides)
    state = {"streak": 0, "passed_at": None, "score_at": None, "last": None}

    def on_eval(tick, result) -> bool:
        state["last"] = result
        state["streak"] = state["streak"] + 1 if result.passed else 0
        if state["streak"] >= PASSES_IN_A_ROW and state["passed_at"] is None:
            state["passed_at"] = tick
        return False

    with tempfile.TemporaryDirectory() as tmp:
        started = time.perf_counter()
        learner = Learner(recipe, Path(tmp) / "run", on_eval=on_eval)
        while not learner.done:
            learner.step()
            if state["score_at"] is None and learner.window.score() >= SCORE_MARK \
                    and learner.window.filled == learner.window.size:
                state["score_at"] = learner.progress.tick
            if state["passed_at"] is not None and state["score_at"] is not None:
                break  # both figures known
        learner.close()
        elapsed = time.perf_counter() - started
        last = learner.metrics.rows[-1]
    return {
        "task": task, "preset": preset, "seed": seed,
        "passed_at": state["passed_at"], "score_0.08_at": state["score_at"],
        "final_score": last["reward/score"], "ticks": last["tick"],
        "train_ticks_per_s": last["tick"] / max(last["time/wall_seconds"], 1e-9),
        # why the last evaluation passed or failed: goals and the share of ticks off the road
        "last_eval_goals": state["last"].goals_reached if state["last"] else None,
        "last_eval_off_road": (state["last"].share_obstacle + state["last"].share_border
                               if state["last"] else None),
        "elapsed_s": elapsed,
    }


def _fmt_ticks(values: list) -> str:
    done = [v for v in values if v is not None]
    if not done:
        return "-"
    median = statistics.median(done)
    return f"{median:,.0f} ({len(done)}/{len(values)})"


def _fmt_last_eval(r: dict) -> str:
    if r["last_eval_goals"] is None:
        return "none"
    return f"{r['last_eval_goals']} goals, {r['last_eval_off_road']:.1%} off the road"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tasks", nargs="+", default=["task1", "task2", "task3", "complex"])
    parser.add_argument("--presets", nargs="+", default=["faithful", "default"])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--budget", type=int, default=50_000, help="ticks per run at most")
    parser.add_argument("--jobs", type=int, default=2, help="runs in parallel (processes)")
    parser.add_argument("--set", action="append", default=[], help="recipe override, all runs")
    parser.add_argument("--json", help="also write every run's figures to this file")
    args = parser.parse_args()

    jobs = [(t, p, s, args.budget, args.set) for t in args.tasks for p in args.presets
            for s in range(args.seeds)]
    with mp.get_context("spawn").Pool(args.jobs) as pool:
        results = []
        for r in pool.imap_unordered(run_one, jobs):
            results.append(r)
            print(f"  {r['task']:8s} {r['preset']:9s} seed {r['seed']}: pass@ {r['passed_at']}"
                  f"  0.08@ {r['score_0.08_at']}  final {r['final_score']:+.3f}"
                  f"  {r['train_ticks_per_s']:,.0f} ticks/s  last evaluation: "
                  f"{_fmt_last_eval(r)}", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))

    print(f"\nmedian over seeds (runs that got there / runs); budget {args.budget:,} ticks; "
          f"{args.seeds} seeds")
    print(f"{'task':8s} {'preset':9s} {'pass@ (3 in a row)':>20s} {'score 0.08@':>16s} "
          f"{'final score':>12s} {'ticks/s':>9s}")
    for task in args.tasks:
        for preset in args.presets:
            rs = [r for r in results if r["task"] == task and r["preset"] == preset]
            print(f"{task:8s} {preset:9s} {_fmt_ticks([r['passed_at'] for r in rs]):>20s} "
                  f"{_fmt_ticks([r['score_0.08_at'] for r in rs]):>16s} "
                  f"{statistics.mean(r['final_score'] for r in rs):>+12.3f} "
                  f"{statistics.mean(r['train_ticks_per_s'] for r in rs):>9,.0f}")


if __name__ == "__main__":
    main()

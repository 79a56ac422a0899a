"""Training wall seconds to pass: the learning criterion of ``bench/learning.py``, timed.

For each recipe and seed it trains and evaluates the greedy policy every ``logger.eval_every``
car-ticks (at least every 500; a recipe may space them wider), 5,000 ticks from the recipe's
``[env.eval]`` start. A pass: >= 10 goals and < 2 % of ticks on sand or at a border; the run
passes at the third pass in a row. It prints the tick and the training wall seconds
(``Learner.progress.wall_seconds``: collection and learning, evaluations excluded) at that
point, and medians over seeds with how many passed within the budget.

    python bench/wall_to_pass.py --recipes task1_fast task2_fast --seeds 5
    python bench/wall_to_pass.py --recipes task3_fast --seeds 5 --budget-seconds 120 --jobs 2
    python bench/wall_to_pass.py --recipes task1_default --set collector.envs=8 \
        --set collector.frames_per_batch=8
    python bench/wall_to_pass.py --recipes task3_fast --init 'runs/zero_shot/seed{seed}/brain.pt'

``--init`` starts each seed's run from a brain (``{seed}`` in the path is the seed): fine-tuning;
the seconds printed are the fine-tuning's only (add the brain's own training time).
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import statistics
import tempfile
from pathlib import Path

from results import add_results_argument, write_results


def run_one(job: tuple[str, int, float, int, list[str], str | None]) -> dict:
    import torch

    from traffic_dqn.studies.study import PassStreak
    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import Learner

    name, seed, budget_s, budget_ticks, extra, init = job
    torch.set_num_threads(1)
    overrides = [f"seed={seed}", "logger.progress=false", "logger.save_every=1000000000",
                 "logger.eval_ticks=5000", f"total_ticks={budget_ticks}", *extra]
    every = max(500, load_recipe(name, overrides).logger.eval_every)  # wider if the recipe says
    recipe = load_recipe(name, [*overrides, f"logger.eval_every={every}"])
    streak = PassStreak()

    with tempfile.TemporaryDirectory() as tmp:
        learner = None

        def on_eval(tick, result) -> bool:
            return streak.see(tick, result, learner.progress.wall_seconds)

        learner = Learner(recipe, Path(tmp) / "run", on_eval=on_eval,
                          init_brain=init and init.format(seed=seed))
        while not learner.done and learner.progress.wall_seconds < budget_s:
            learner.step()
        learner.close()
        progress = learner.progress
    return {"recipe": name, "seed": seed, "passed_tick": streak.passed_at,
            "passed_wall_s": streak.seconds_to_pass, "ticks": progress.tick,
            "wall_s": progress.wall_seconds, "evals": streak.evaluations,
            "ticks_per_s": progress.tick / max(progress.wall_seconds, 1e-9)}


def _median(values: list) -> str:
    done = [v for v in values if v is not None]
    return "-" if not done else f"{statistics.median(done):,.2f}".rstrip("0").rstrip(".")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--recipes", nargs="+", required=True)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--budget-seconds", type=float, default=60.0,
                        help="training wall seconds per run at most")
    parser.add_argument("--budget-ticks", type=int, default=10_000_000)
    parser.add_argument("--jobs", type=int, default=1, help="runs in parallel (processes)")
    parser.add_argument("--set", action="append", default=[], help="recipe override, all runs")
    parser.add_argument("--init", help="start from this brain ({seed}: the run's seed)")
    add_results_argument(parser, "wall_to_pass")
    args = parser.parse_args()
    jobs = [(r, s, args.budget_seconds, args.budget_ticks, args.set, args.init)
            for r in args.recipes for s in range(args.seeds)]
    with mp.get_context("spawn").Pool(args.jobs) as pool:
        results = []
        for r in pool.imap_unordered(run_one, jobs):
            results.append(r)
            print(f"  {r['recipe']:16s} seed {r['seed']}: pass@ {r['passed_tick']} ticks, "
                  f"{r['passed_wall_s'] and round(r['passed_wall_s'], 2)} s  "
                  f"({r['ticks']:,} ticks in {r['wall_s']:.1f} s, {r['ticks_per_s']:,.0f} "
                  f"ticks/s, {r['evals']} evaluations)", flush=True)
    print(f"\n{args.seeds} seeds, budget {args.budget_seconds:g} s of training; "
          f"{args.jobs} runs in parallel; overrides {args.set or 'none'}"
          + (f"; from {args.init}" if args.init else ""))
    print(f"{'recipe':16s} {'passed':>7s} {'ticks to pass':>14s} {'train s to pass':>16s} "
          f"{'ticks/s':>9s}")
    table = []
    for name in args.recipes:
        rs = [r for r in results if r["recipe"] == name]
        passed = sum(r["passed_tick"] is not None for r in rs)
        print(f"{name:16s} {passed:>3d} / {len(rs):<1d} "
              f"{_median([r['passed_tick'] for r in rs]):>14s} "
              f"{_median([r['passed_wall_s'] for r in rs]):>16s} "
              f"{statistics.median(r['ticks_per_s'] for r in rs):>9,.0f}")
        by_seed = sorted(rs, key=lambda r: r["seed"])
        table.append({"recipe": name, "seeds": len(rs), "passes": passed,
                      "ticks_to_pass": [r["passed_tick"] for r in by_seed],
                      "train_s_to_pass": [r["passed_wall_s"] for r in by_seed],
                      "ticks_per_s": statistics.median(r["ticks_per_s"] for r in rs)})
    write_results(args.results, "wall_to_pass", table, runs=results,
                  notes=f"budget {args.budget_seconds:g} s of training per run; runs in "
                  f"parallel: {args.jobs}; per seed 0, 1, ...; ticks are exact, seconds are not"
                  + (f"; fine-tuned from {args.init}" if args.init else ""))


if __name__ == "__main__":
    main()

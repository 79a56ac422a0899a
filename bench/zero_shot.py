"""Zero-shot: a brain trained only on generated maps, driven on the built-in maps it never saw.

For each seed it trains ``--recipe`` (default ``random_maps_fast``: ``map = "random"``) for its
``total_ticks`` and, at every ``--check-every`` ticks and at the end, drives the greedy policy
(learning off) for 5,000 ticks from the centre of each of ``--maps`` (default task1, task2, task3,
complex): the learning benchmark's drive, judged by its bar (>= 10 goals, < 2 % of ticks on
sand or at a border). A greedy drive from the centre is deterministic, so one drive per brain
and map is the whole verdict. Printed per seed and checkpoint: goals and off-road share per map;
then, for the final brains, how many seeds pass each map, median goals and off-road share, and
the training ticks and wall seconds (collection and learning, evaluations excluded).

    python bench/zero_shot.py --seeds 5 --jobs 2
    python bench/zero_shot.py --seeds 5 --set total_ticks=300000 --keep runs/zero_shot
    python bench/zero_shot.py --maps task3 random:1000 --check-every 50000

``--keep DIR`` keeps each seed's run folder (``DIR/seedN``, with ``brain.pt``) to fine-tune from:
``python bench/wall_to_pass.py --recipes task3_fast --init 'DIR/seed{seed}/brain.pt'``.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import statistics
import tempfile
from pathlib import Path

from results import add_results_argument, write_results

EVAL_TICKS = 5000


#: the recipe's env keys that say what the brain's inputs and reward mean: the drive keeps them
INPUT_KEYS = ("heading_to", "route_lookahead", "progress")


def drive_maps(qnet, maps: list[str], seed: int,
               inputs: dict | None = None) -> dict[str, tuple[bool, int, float]]:
    """map -> (passed, goals, off-road share) of one greedy drive from the centre; ``inputs``:
    the recipe's :data:`INPUT_KEYS`."""
    from traffic_dqn.backends import parse_env_table
    from traffic_dqn.training.evaluate import GreedyDriver

    out = {}
    for name in maps:
        spec = parse_env_table({"backend": "sand", "map": name, "max_ticks": 0, **(inputs or {})})
        r = GreedyDriver(spec).drive(qnet, EVAL_TICKS, seed=seed)
        out[name] = (r.passed, r.goals_reached, r.share_obstacle + r.share_border)
    return out


def run_one(job: tuple[str, int, list[str], list[str], int, str | None]) -> dict:
    import torch

    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import Learner

    name, seed, maps, extra, check_every, keep = job
    torch.set_num_threads(1)
    recipe = load_recipe(name, [f"seed={seed}", "logger.progress=false", "logger.eval_every=0",
                                "logger.save_every=1000000000", *extra])
    checks = []
    with tempfile.TemporaryDirectory() as tmp:
        run_dir = Path(keep) / f"seed{seed}" if keep else Path(tmp) / "run"
        learner = Learner(recipe, run_dir)
        last = 0
        while not learner.done:
            learner.step()
            tick = learner.progress.tick
            if learner.done or (check_every and tick // check_every > last // check_every):
                last = tick
                inputs = {k: recipe.env[k] for k in INPUT_KEYS if k in recipe.env}
                checks.append((tick, learner.progress.wall_seconds,
                               drive_maps(learner.qnet, maps, seed, inputs)))
        learner.close()
    return {"seed": seed, "checks": checks}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--recipe", default="random_maps_fast")
    parser.add_argument("--maps", nargs="+", default=["task1", "task2", "task3", "complex"])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--check-every", type=int, default=100_000,
                        help="ticks between zero-shot drives during training (0: only the end)")
    parser.add_argument("--jobs", type=int, default=1, help="runs in parallel (processes)")
    parser.add_argument("--set", action="append", default=[], help="recipe override, all runs")
    parser.add_argument("--keep", help="keep each seed's run folder (brain.pt) in KEEP/seedN")
    add_results_argument(parser, "zero_shot")
    args = parser.parse_args()
    jobs = [(args.recipe, s, args.maps, args.set, args.check_every, args.keep)
            for s in range(args.seeds)]
    results = []
    with mp.get_context("spawn").Pool(args.jobs) as pool:
        for r in pool.imap_unordered(run_one, jobs):
            results.append(r)
            for tick, wall, drives in r["checks"]:
                cells = "  ".join(f"{m} {'PASS' if p else 'fail'} {g:3d} goals "
                                  f"{100 * bad:5.1f} % off" for m, (p, g, bad) in drives.items())
                print(f"  seed {r['seed']} at {tick:>9,} ticks ({wall:6.1f} s): {cells}",
                      flush=True)

    print(f"\n{args.recipe}, {args.seeds} seeds, {args.jobs} runs in parallel; overrides "
          f"{args.set or 'none'}; final brains, one greedy drive of {EVAL_TICKS:,} ticks "
          f"from the centre per map")
    finals = [r["checks"][-1] for r in sorted(results, key=lambda r: r["seed"])]
    print(f"training: median {statistics.median(t for t, _, _ in finals):,.0f} ticks, "
          f"{statistics.median(w for _, w, _ in finals):.1f} s")
    print(f"{'map':12s} {'passes':>7s} {'goals (median)':>15s} {'off-road % (median)':>20s}"
          f"  per seed (goals / off-road %)")
    table = []
    for name in args.maps:
        drives = [d[name] for _, _, d in finals]
        per_seed = ", ".join(f"{g}/{100 * bad:.1f}" for _, g, bad in drives)
        print(f"{name:12s} {sum(p for p, _, _ in drives):>3d} / {len(drives):<1d} "
              f"{statistics.median(g for _, g, _ in drives):>15.0f} "
              f"{100 * statistics.median(bad for _, _, bad in drives):>20.2f}  {per_seed}")
        table.append({"map": name, "seeds": len(drives),
                      "passes": sum(p for p, _, _ in drives),
                      "goals": [g for _, g, _ in drives],
                      "off_road_share": [bad for _, _, bad in drives]})
    write_results(args.results, "zero_shot", table, recipe=args.recipe,
                  training={"ticks": statistics.median(t for t, _, _ in finals),
                            "seconds": statistics.median(w for _, w, _ in finals)},
                  notes="final brains, one greedy drive of 5,000 ticks from the centre per map "
                  "(deterministic: the verdicts are exact); per seed 0, 1, ...")


if __name__ == "__main__":
    main()

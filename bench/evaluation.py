"""What greedy evaluation costs on sand: the Gymnasium rollout (old) against the compiled drive
in the batch world (new), side by side in one run (the machine is shared: compare within a run).

Prints:

* one evaluation as the trainer runs it (5,000 ticks from the centre, one episode) of a
  task1_fast brain trained here, on task1 and task3, in ms: ``greedy_rollout`` (Sand-v0 through
  Gymnasium, the network in numpy) and ``GreedyDriver.drive`` (``SandBatch.drive_greedy``, its
  world made once per run, as the trainer keeps it), interleaved, the best of ``--rounds``;
  and whether both counted the same;
* ``traffic-dqn train task1_fast`` (training, its evaluations, the drive picture; in this process,
  imports excluded) with its evaluations as the old rollout and as the new drive, runs
  interleaved: total wall seconds, seconds in evaluations, their share, and whether eval.csv came
  out the same;
* a study's ``[score]`` of that brain (``--episodes`` episodes of 5,000 ticks): old, a fresh
  process and the rollout; new, ``evaluate_fresh`` (in this process, compiled, for sand).

    PYTHONPATH=. python bench/evaluation.py [--rounds 7] [--runs 2] [--episodes 10]
"""

from __future__ import annotations

import argparse
import multiprocessing
import statistics
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from results import add_results_argument, write_results

from traffic_dqn.backends import EnvSpec, parse_env_table
from traffic_dqn.studies.transfer import evaluate_fresh
from traffic_dqn.training import trainer
from traffic_dqn.training.evaluate import GreedyDriver, greedy_rollout
from traffic_dqn.training.pictures import qnet_from_brain, write_drive_picture
from traffic_dqn.training.recipe import load_recipe, recipe_from_dict

EVAL_TICKS = 5000


class RolloutDriver(GreedyDriver):
    """The old evaluation: every drive a ``greedy_rollout`` in a new Gymnasium env."""

    def __init__(self, spec: EnvSpec, episodes: int = 1, env=None) -> None:
        self.spec, self.episodes, self.env, self.world = spec, episodes, env, None


def timed(driver_class: type[GreedyDriver], clock: list[float]) -> type[GreedyDriver]:
    """``driver_class`` adding each drive's seconds to ``clock``."""

    class Timed(driver_class):
        def drive(self, *args, **kwargs):
            started = time.perf_counter()
            try:
                return super().drive(*args, **kwargs)
            finally:
                clock.append(time.perf_counter() - started)

    return Timed


def train_task1_fast(run_dir: Path, driver_class: type[GreedyDriver]) -> tuple[float, float, str]:
    """``traffic-dqn train task1_fast``'s work with this evaluation: (wall s, eval s, eval.csv)."""
    clock: list[float] = []
    trainer.GreedyDriver = timed(driver_class, clock)  # what Learner makes its evaluations with
    try:
        started = time.perf_counter()
        brain = trainer.train(load_recipe("task1_fast", ["logger.progress=false"]), run_dir)
        write_drive_picture(brain, run_dir / "drive.png")
        wall = time.perf_counter() - started
    finally:
        trainer.GreedyDriver = GreedyDriver
    return wall, sum(clock), (run_dir / "eval.csv").read_text()


def old_score(brain: str, recipe_data: dict, ticks: int, episodes: int, seed: int):
    """The old ``[score]`` of a sand brain, run in a fresh process: the rollout."""
    import torch

    torch.set_num_threads(1)
    recipe = recipe_from_dict(recipe_data)
    qnet, _, _ = qnet_from_brain(brain, None)
    spec = parse_env_table(recipe.env).for_evaluation()
    return greedy_rollout(qnet, spec, ticks=ticks, episodes=episodes, seed=seed)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=7, help="timed evaluations of each kind")
    parser.add_argument("--runs", type=int, default=2, help="task1_fast trainings of each kind")
    parser.add_argument("--episodes", type=int, default=10, help="episodes of the [score]")
    add_results_argument(parser, "evaluation")
    args = parser.parse_args()
    rows: list[dict] = []
    out = Path(tempfile.mkdtemp(prefix="bench_evaluation_"))
    print(f"load average before: {Path('/proc/loadavg').read_text().split()[:3]}")

    print("\ntraffic-dqn train task1_fast (50,000 ticks; evaluations every 1,024 ticks; "
          "drive picture), runs interleaved:")
    runs: dict[str, list[tuple[float, float, str]]] = {"old": [], "new": []}
    for k in range(args.runs):
        for kind, driver in (("old", RolloutDriver), ("new", GreedyDriver)):
            runs[kind].append(train_task1_fast(out / f"{kind}-{k}", driver))
    print(f"  {'evaluation':<28}{'wall s':>9}{'in evaluations s':>18}{'share':>8}")
    medians = {}
    for kind, label in (("old", "greedy_rollout (old)"), ("new", "compiled drive (new)")):
        wall = statistics.median(r[0] for r in runs[kind])
        evals = statistics.median(r[1] for r in runs[kind])
        medians[kind] = wall
        print(f"  {label:<28}{wall:>9.2f}{evals:>18.2f}{evals / wall:>8.0%}")
        rows.append({"what": "train task1_fast", "evaluation": label, "wall_s": wall,
                     "in_evaluations_s": evals, "share": evals / wall})
    same = len({r[2] for r in runs["old"] + runs["new"]}) == 1
    for row in rows:
        row["same"] = same
    print(f"  new / old wall: {medians['new'] / medians['old']:.2f}; eval.csv the same in every "
          f"run: {'yes' if same else 'NO'}")

    brain = out / "new-0" / "brain.pt"
    qnet, _, _ = qnet_from_brain(brain)
    print(f"\none evaluation ({EVAL_TICKS:,} ticks from the centre, one episode) of that brain, "
          f"best of {args.rounds}:")
    print(f"  {'map':<8}{'rollout ms':>12}{'compiled ms':>13}{'old / new':>11}  same counts")
    for world in ("task1", "task3"):
        spec = EnvSpec("sand", world, {"max_ticks": 0})
        driver = GreedyDriver(spec)
        times: dict[str, list[float]] = {"old": [], "new": []}
        results = {}
        for _ in range(args.rounds):
            for kind, drive in (("old", lambda s=spec: greedy_rollout(qnet, s, EVAL_TICKS)),
                                ("new", lambda d=driver: d.drive(qnet, EVAL_TICKS))):
                started = time.perf_counter()
                results[kind] = drive()
                times[kind].append(time.perf_counter() - started)
        old, new = min(times["old"]), min(times["new"])
        rows.append({"what": f"one evaluation, {world}", "old_s": old, "new_s": new,
                     "old_over_new": old / new, "same": results["old"] == results["new"]})
        print(f"  {world:<8}{1e3 * old:>12.1f}{1e3 * new:>13.2f}{old / new:>11.1f}  "
              f"{'yes' if results['old'] == results['new'] else 'NO'} "
              f"({results['new'].goals_reached} goals)")

    recipe = load_recipe("task1_fast")
    print(f"\na study's [score] of that brain ({args.episodes} episodes of {EVAL_TICKS:,} ticks):")
    started = time.perf_counter()
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(1, mp_context=context) as pool:
        old_result = pool.submit(old_score, str(brain), recipe.to_dict(), EVAL_TICKS,
                                 args.episodes, 0).result()
    old = time.perf_counter() - started
    started = time.perf_counter()
    new_result = evaluate_fresh(brain, recipe, EVAL_TICKS, args.episodes, 0)
    new = time.perf_counter() - started
    print(f"  fresh process + rollout (old) {old:.2f} s; in process, compiled (new) {new:.3f} s; "
          f"old / new {old / new:.0f}; same counts: "
          f"{'yes' if old_result == new_result else 'NO'}")
    rows.append({"what": f"[score], {args.episodes} episodes", "old_s": old, "new_s": new,
                 "old_over_new": old / new, "same": old_result == new_result})
    write_results(args.results, "evaluation", rows,
                  notes=f"old: the Gymnasium rollout; new: the compiled drive in the batch "
                  f"world; evaluations of {EVAL_TICKS:,} ticks; best of {args.rounds} (one "
                  f"evaluation), median of {args.runs} (training); same run, interleaved")
    print(f"load average after: {Path('/proc/loadavg').read_text().split()[:3]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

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

``--vec`` is the comparison on equal footing (``docs/results/peers_vec.json``): the peers train on
our vector env, ``gymnasium.make_vec("traffic_dqn/Sand-v0", ..., vectorization_mode=
"vector_entry_point")`` through :mod:`traffic_dqn.sand_env.sb3`, with the settings of our
``<task>_fast`` recipe, which trains beside them: the same cars, batch, gradient steps per car-tick,
Adam step size, gamma, n-step returns, memory, learning start, network, target copy interval (in
gradient steps, as near as SB3's once-per-vector-step copy allows) and ``[env]`` table. Both are
judged on the recipe's evaluation grid (``logger.eval_every``, at least 500 ticks), the peer after
the gradient steps of the vector step that reached it, as ours. Each run has a budget of training
seconds (task3 120, complex 600, else 60; 10,000,000 ticks at most, as bench/wall_to_pass.py);
one process per run.
What is not matched: see :data:`NOT_MATCHED`. SBX (Stable-Baselines-JAX, ``pip install
sbx-rl``) is the second peer where it is installed.

    python bench/peers.py --vec --tasks task1 task2 task3 complex --seeds 5 --jobs 1
    python bench/peers.py --vec --tasks task1 --peers sb3 --seeds 2
    python bench/peers_vec.py --tasks task1 task2 task3 complex --seeds 5 --jobs 1 \
        --set agent.exploration=epsilon --set agent.epsilon_ticks=8192   # the peers' exploration

``--set KEY=VALUE`` overrides our recipes, and the peers' matched settings follow it; with our
exploration epsilon-greedy on the peers' schedule, exploration leaves the not-matched list. Such
a run writes ``docs/results/peers_vec_VALUES.json`` (``peers_vec_epsilon_8192.json`` above).

``bench/peers_vec.py ARGS`` is ``bench/peers.py --vec ARGS``, and the command its result file names.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import os
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

from results import RESULTS_DIR, write_results

from traffic_dqn.studies.study import PassStreak

EVAL_EVERY = 500
EVAL_TICKS = 5000
PEER = "sb3-dqn"

# --vec: the peers on our vector env, beside our recipe <task>_VEC_PRESET
VEC_PRESET = "fast"
VEC_PEERS = {"sb3": "sb3-dqn-vec", "sbx": "sbx-dqn-vec"}  # --peers name -> learner
VEC_PEER_MODULES = {"sb3": "stable_baselines3", "sbx": "sbx"}
VEC_BUDGET_SECONDS = {"task3": 120.0, "complex": 600.0}  # the budgets; else 60
VEC_BUDGET_TICKS = 10_000_000  # bench/wall_to_pass.py's: the budget in seconds is what binds
VEC_EXPLORE_TICKS = 8192  # the peers' epsilon 1 -> 0.05 over this many car-ticks
VEC_EPSILON = (1.0, 0.05)  # the peers' epsilon at the start and from the end of its decay
# JAX (SBX) computes on one thread, as torch does here
ONE_THREAD_XLA = "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
#: what the comparison does not match, beside the settings it does
NOT_MATCHED_REST = (
    "double DQN (ours; the peers' targets are plain DQN's); the target copy (SB3 and SBX copy "
    "once per vector step, every max(interval // cars, 1) steps: the gradient steps between "
    "copies are in the settings); SBX's network (two hidden layers of the recipe's first "
    "layer's width: SBX's DQN has no other); the learning start (ours: memory holds more than "
    "learning_starts n-step transitions; SB3: more than learning_starts car-ticks done)"
)


def not_matched(settings: dict[str, dict], explore_ticks: int) -> str:
    """The note of what is not matched, for the tasks' ``vec_settings``."""
    if all(m["exploration_matched"] for m in settings.values()):
        return "not matched: " + NOT_MATCHED_REST
    start, end = VEC_EPSILON
    rules = sorted({m["exploration_ours"] for m in settings.values()})
    ours = ("samples softmax(100 Q)" if rules == ["softmax (beta 100)"]
            else "explores by " + " / ".join(rules))
    return (f"not matched: exploration (ours {ours}; the peers are epsilon-greedy, {start:g} -> "
            f"{end:g} over {explore_ticks:,} car-ticks); " + NOT_MATCHED_REST)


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


def run_ours(task: str, preset: str, seed: int, budget: int, eval_every: int = EVAL_EVERY,
             budget_seconds: float = math.inf, overrides: tuple[str, ...] = ()) -> dict:
    import torch

    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import Learner

    torch.set_num_threads(1)
    recipe = load_recipe(f"{task}_{preset}", [
        f"seed={seed}", f"total_ticks={budget}", f"logger.eval_every={eval_every}",
        f"logger.eval_ticks={EVAL_TICKS}", "logger.progress=false",
        "logger.save_every=1000000000", *overrides])
    streak = PassStreak()
    holder: dict = {}

    def judge(tick, result) -> bool:
        return streak.see(tick, result, holder["learner"].progress.wall_seconds)

    with tempfile.TemporaryDirectory() as tmp:
        started = time.perf_counter()
        learner = holder["learner"] = Learner(recipe, Path(tmp) / "run", on_eval=judge)
        while not learner.done and learner.progress.wall_seconds < budget_seconds:
            learner.step()
        learner.close()
        total = time.perf_counter() - started
    return {"learner": preset, "task": task, "seed": seed, "passed_at": streak.passed_at,
            "passed_wall": streak.seconds_to_pass, "ticks": learner.progress.tick,
            "train_seconds": learner.progress.wall_seconds, "total_seconds": total,
            "evaluations": streak.evaluations}


def vec_settings(task: str, overrides: tuple[str, ...] = (),
                 explore_ticks: int = VEC_EXPLORE_TICKS) -> dict:
    """What the peers get from our ``<task>_fast`` recipe with ``overrides`` (``--vec``, ``--set``),
    and what ours does; ``explore_ticks``: the peers' epsilon decay."""
    from traffic_dqn.training.recipe import load_recipe

    recipe = load_recipe(f"{task}_{VEC_PRESET}", list(overrides))
    cars = recipe.collector.envs * recipe.collector.workers
    per_tick = recipe.optim.replay_ratio
    gradient_steps = cars * per_tick
    name = recipe.name
    if gradient_steps < 1 or gradient_steps != int(gradient_steps):
        raise SystemExit(f"{name}: {cars} cars x replay_ratio {per_tick} is not a whole number "
                         "of gradient steps per vector step, which the peers need")
    if recipe.loss.target_update != "hard" or recipe.loss.loss_function != "smooth_l1":
        raise SystemExit(f"{name}: the peers copy a hard target and learn on the Huber loss; "
                         f"this recipe has target_update {recipe.loss.target_update!r} and "
                         f"loss_function {recipe.loss.loss_function!r}")
    eval_every = max(EVAL_EVERY, recipe.logger.eval_every)  # as bench/wall_to_pass.py
    if eval_every % cars:
        raise SystemExit(f"{name}: logger.eval_every {eval_every} is not a whole number of "
                         f"vector steps of {cars} cars, where the peers are judged")
    target_ticks = round(recipe.loss.target_update_interval / per_tick)  # car-ticks per copy
    return {
        "recipe": name, "cars": cars, "batch_size": recipe.buffer.batch_size,
        "gradient_steps_per_vector_step": int(gradient_steps), "replay_ratio": per_tick,
        "lr": recipe.optim.lr, "gamma": recipe.loss.gamma, "n_steps": recipe.loss.n_steps,
        "buffer_size": recipe.buffer.size, "learning_starts": recipe.buffer.learning_starts,
        "hidden": list(recipe.agent.hidden), "max_grad_norm": recipe.optim.max_grad_norm,
        "target_update_ticks": target_ticks,
        "target_gradient_steps_ours": recipe.loss.target_update_interval,
        "target_gradient_steps_peers": max(target_ticks // cars, 1) * int(gradient_steps),
        "eval_every": eval_every, "total_ticks": recipe.total_ticks,
        "exploration_ours": f"{recipe.agent.exploration} (beta {recipe.agent.softmax_beta:g})"
        if recipe.agent.exploration == "softmax" else
        f"epsilon {recipe.agent.epsilon_start:g} -> {recipe.agent.epsilon_end:g} over "
        f"{recipe.agent.epsilon_ticks:,} car-ticks",
        # the peers' epsilon-greedy rule is ours where ours is epsilon-greedy on their schedule
        "exploration_matched": (recipe.agent.exploration, recipe.agent.epsilon_start,
                                recipe.agent.epsilon_end, recipe.agent.epsilon_ticks)
        == ("epsilon", *VEC_EPSILON, explore_ticks),
        "double_dqn_ours": recipe.loss.double_dqn, "env": recipe.env,
    }


def sbx_qnet_in_torch(model):
    """SBX's Q-network (flax Dense layers with ReLU between) as the torch MLP that our
    ``GreedyDriver`` drives: the same weights, copied."""
    import numpy as np
    import torch

    dense = model.policy.qf_state.params["params"]
    layers: list = []
    for k in range(len(dense)):
        kernel, bias = (np.asarray(dense[f"Dense_{k}"][key]) for key in ("kernel", "bias"))
        linear = torch.nn.Linear(*kernel.shape)
        with torch.no_grad():
            linear.weight.copy_(torch.from_numpy(kernel.T.copy()))
            linear.bias.copy_(torch.from_numpy(bias.copy()))
        layers += [linear, torch.nn.ReLU()]
    return torch.nn.Sequential(*layers[:-1])


def run_vec_peer(peer: str, task: str, seed: int, budget_ticks: int, budget_seconds: float,
                 explore_ticks: int, overrides: tuple[str, ...] = ()) -> dict:
    if peer == "sbx":
        os.environ["XLA_FLAGS"] = ONE_THREAD_XLA  # before JAX is imported
    import torch
    from stable_baselines3.common.callbacks import BaseCallback

    from traffic_dqn.backends import parse_env_table
    from traffic_dqn.sand_env.sb3 import make_sb3_vec_env
    from traffic_dqn.training.evaluate import GreedyDriver

    if peer == "sb3":
        from stable_baselines3 import DQN

        def greedy_qnet(model):
            return model.q_net.q_net  # the MLP behind SB3's (identity) flatten of the 5 inputs

        def settle(model) -> None:
            pass
    else:
        import jax
        from sbx import DQN
        greedy_qnet = sbx_qnet_in_torch

        def settle(model) -> None:
            # JAX returns before it computes: the gradient steps count where they are done
            jax.block_until_ready(model.policy.qf_state)

    torch.set_num_threads(1)
    settings = vec_settings(task, overrides, explore_ticks)
    spec = parse_env_table(settings["env"])
    envs = make_sb3_vec_env(settings["cars"], map=spec.world, **spec.kwargs)
    evaluation = GreedyDriver(spec.for_evaluation())
    streak = PassStreak()
    every = settings["eval_every"]

    class Judge(BaseCallback):
        """Evaluates on our grid of ticks, after the gradient steps of the vector step that
        reached it (a rollout starts after them); the clock stops while it does."""

        def _on_training_start(self) -> None:
            self.train_seconds, self.mark, self.passed = 0.0, time.perf_counter(), False

        def elapsed(self) -> float:
            return self.train_seconds + time.perf_counter() - self.mark

        def _on_rollout_start(self) -> None:
            ticks = self.model.num_timesteps
            if ticks == 0 or ticks % every:
                return
            settle(self.model)
            self.train_seconds = self.elapsed()
            result = evaluation.drive(greedy_qnet(self.model), EVAL_TICKS, seed=seed)
            self.passed = streak.see(ticks, result, self.train_seconds)
            self.mark = time.perf_counter()

        def _on_step(self) -> bool:
            if self.passed:
                return False
            settle(self.model)
            return self.elapsed() < budget_seconds

    kwargs = {"max_grad_norm": settings["max_grad_norm"] or 1e12} if peer == "sb3" else {}
    model = DQN(
        "MlpPolicy", envs, learning_rate=settings["lr"], buffer_size=settings["buffer_size"],
        learning_starts=settings["learning_starts"], batch_size=settings["batch_size"],
        gamma=settings["gamma"], train_freq=1,
        gradient_steps=settings["gradient_steps_per_vector_step"], n_steps=settings["n_steps"],
        target_update_interval=settings["target_update_ticks"],
        exploration_fraction=min(1.0, explore_ticks / budget_ticks),
        exploration_initial_eps=VEC_EPSILON[0], exploration_final_eps=VEC_EPSILON[1],
        policy_kwargs={"net_arch": settings["hidden"]}, seed=seed, device="cpu", verbose=0,
        **kwargs)
    judge = Judge()
    started = time.perf_counter()
    model.learn(total_timesteps=budget_ticks, callback=judge)
    settle(model)
    judge.train_seconds = judge.elapsed()  # with the ticks after the last evaluation
    envs.close()
    return {"learner": VEC_PEERS[peer], "task": task, "seed": seed,
            "passed_at": streak.passed_at, "passed_wall": streak.seconds_to_pass,
            "ticks": model.num_timesteps, "train_seconds": judge.train_seconds,
            "total_seconds": time.perf_counter() - started, "evaluations": streak.evaluations}


def run_ours_vec(task: str, seed: int, budget_ticks: int, budget_seconds: float,
                 overrides: tuple[str, ...] = ()) -> dict:
    return run_ours(task, VEC_PRESET, seed, budget_ticks,
                    vec_settings(task, overrides)["eval_every"], budget_seconds, overrides)


def run_job(job: tuple) -> dict:
    kind, *args = job
    runners = {"peer": run_peer, "ours": run_ours, "vec-peer": run_vec_peer,
               "vec-ours": run_ours_vec}
    return runners[kind](*args)


def summarise(results: list[dict], tasks: list[str], learners: list[str]) -> list[dict]:
    """One row per task and learner: medians over the seeds that passed, and per seed."""
    table = []
    for task in tasks:
        for learner in learners:
            rs = sorted((r for r in results if r["task"] == task and r["learner"] == learner),
                        key=lambda r: r["seed"])
            if not rs:
                continue
            passed = [r for r in rs if r["passed_at"] is not None]
            table.append({
                "task": task, "learner": learner, "seeds": len(rs),
                "passes": len(passed), "passes_of_seeds": f"{len(passed)}/{len(rs)}",
                "ticks_to_pass":
                    statistics.median(r["passed_at"] for r in passed) if passed else None,
                "train_s_to_pass":
                    statistics.median(r["passed_wall"] for r in passed) if passed else None,
                "total_s": statistics.median(r["total_seconds"] for r in rs),
                "ticks_per_s":
                    statistics.median(r["ticks"] / max(r["train_seconds"], 1e-9) for r in rs),
                "ticks_to_pass_per_seed": [r["passed_at"] for r in rs],
                "train_s_to_pass_per_seed": [r["passed_wall"] for r in rs]})
    return table


def print_table(table: list[dict]) -> None:
    print(f"{'task':8s} {'learner':11s} {'passed':>6s} {'ticks to pass':>14s} "
          f"{'train s to pass':>16s} {'total s':>8s} {'ticks/s':>9s}")
    for row in table:
        ticks, wall = row["ticks_to_pass"], row["train_s_to_pass"]
        print(f"{row['task']:8s} {row['learner']:11s} {row['passes_of_seeds']:>6s} "
              f"{'-' if ticks is None else format(ticks, ',.0f'):>14s} "
              f"{'-' if wall is None else format(wall, '.2f'):>16s} "
              f"{row['total_s']:>8.1f} {row['ticks_per_s']:>9,.0f}")


def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--vec", action="store_true",
                        help="the peers on our vector env with our fast recipes' settings")
    parser.add_argument("--tasks", nargs="+", default=["task1", "task2"])
    parser.add_argument("--presets", nargs="+", default=["default"],
                        help="our recipes train/<task>_<preset>.toml beside the peer "
                        f"(--vec: {VEC_PRESET} only)")
    parser.add_argument("--peers", nargs="+", choices=sorted(VEC_PEERS), default=sorted(VEC_PEERS),
                        help="--vec: the peers (sbx needs pip install sbx-rl)")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--budget", type=int, default=None,
                        help=f"ticks per run at most (default 50,000; --vec: {VEC_BUDGET_TICKS:,}, "
                        "as bench/wall_to_pass.py: the seconds are the budget there)")
    parser.add_argument("--budget-seconds", type=float, default=None,
                        help="--vec: training seconds per run at most (default: task3 120, "
                        "complex 600, else 60)")
    parser.add_argument("--explore-ticks", type=int, default=None,
                        help="the peer's epsilon decay (default: 600 on task1, 1,200 elsewhere; "
                        f"--vec: {VEC_EXPLORE_TICKS:,})")
    parser.add_argument("--jobs", type=int, default=2, help="runs in parallel (processes)")
    parser.add_argument("--no-peer", action="store_true", help="only our recipes")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="--vec: an override of our recipes (e.g. agent.exploration=epsilon); "
                        "the peers' matched settings follow it")
    parser.add_argument("--results", type=Path, default=None,
                        help="write the figures here as JSON (default docs/results/peers.json; "
                        "--vec: docs/results/peers_vec.json)")
    args = parser.parse_args(argv)
    if args.set and not args.vec:
        parser.error("--set overrides our recipes of --vec: add --vec (the scalar comparison "
                     "runs the original's settings)")
    if args.vec:  # its result file is bench/peers_vec.py's, which runs this
        run_vec(parser, args, [arg for arg in argv if arg != "--vec"])
    else:
        run_scalar(parser, args)


def vec_results_name(overrides: list[str]) -> str:
    """The default result file of ``--vec``: ``peers_vec.json``, and with ``--set`` overrides a
    name of their values (``agent.exploration=epsilon --set agent.epsilon_ticks=8192``:
    ``peers_vec_epsilon_8192.json``), so that a run with overrides keeps the plain one's file."""
    values = [re.sub(r"[^a-z0-9]+", "_", item.partition("=")[2].lower()).strip("_")
              for item in overrides]
    return "_".join(["peers_vec", *values]) + ".json"


def run_vec(parser: argparse.ArgumentParser, args: argparse.Namespace, argv: list[str]) -> None:
    import importlib.util

    peers = [] if args.no_peer else list(dict.fromkeys(args.peers))
    for peer in peers:
        if importlib.util.find_spec(VEC_PEER_MODULES[peer]) is None:
            parser.error(f"--peers {peer} needs {VEC_PEER_MODULES[peer]}: "
                         + ("pip install -e '.[peers]'" if peer == "sb3" else
                            "pip install sbx-rl") + f" (or leave {peer} out of --peers)")
    if peers and importlib.util.find_spec("stable_baselines3") is None:
        parser.error("the peers need Stable-Baselines3: pip install -e '.[peers]'")
    path = args.results or RESULTS_DIR / vec_results_name(args.set)
    from traffic_dqn.config import ConfigError

    overrides = tuple(args.set)
    explore = args.explore_ticks or VEC_EXPLORE_TICKS
    try:
        settings = {task: vec_settings(task, overrides, explore) for task in args.tasks}
    except ConfigError as err:
        parser.error(f"--set: {err}")
    learners = [VEC_PRESET] + [VEC_PEERS[peer] for peer in peers]
    ticks = args.budget or VEC_BUDGET_TICKS
    jobs: list[tuple] = []
    for task in args.tasks:  # task by task, each seed's learners together: a cut-off run is even
        seconds = args.budget_seconds or VEC_BUDGET_SECONDS.get(task, 60.0)
        for seed in range(args.seeds):
            jobs.append(("vec-ours", task, seed, ticks, seconds, overrides))
            jobs += [("vec-peer", peer, task, seed, ticks, seconds, explore, overrides)
                     for peer in peers]
    for task, m in settings.items():
        print(f"{task}: {m['recipe']}: {m['cars']} cars, batch {m['batch_size']}, "
              f"{m['gradient_steps_per_vector_step']} gradient steps per vector step, "
              f"lr {m['lr']:g}, gamma {m['gamma']:g}, {m['n_steps']}-step, target every "
              f"{m['target_gradient_steps_ours']} gradient steps (peers "
              f"{m['target_gradient_steps_peers']}), evaluated every {m['eval_every']:,} ticks")
    results: list[dict] = []

    def write() -> None:
        rows = summarise(results, args.tasks, learners)
        budgets = ", ".join(f"{task} {args.budget_seconds or VEC_BUDGET_SECONDS.get(task, 60.0):g}"
                            for task in args.tasks)
        write_results(
            path, "peers_vec", rows, argv=argv, runs=results, settings=settings,
            runs_done=f"{len(results)} of {len(jobs)}",
            notes="on our vector env with our fast recipes' settings (see settings)"
            + (f", ours with {', '.join(overrides)}" if overrides else "") + "; medians "
            f"over the seeds that passed; budget: {ticks:,} ticks and training seconds "
            f"({budgets}); {args.jobs} run(s) at a time, each in a fresh process; "
            f"{len(results)} of {len(jobs)} runs done; {not_matched(settings, explore)}")

    with mp.get_context("spawn").Pool(args.jobs, maxtasksperchild=1) as pool:
        for r in pool.imap_unordered(run_job, jobs):
            results.append(r)
            print_run(r)
            write()  # a cut-off benchmark's file holds the runs that finished
    print("\nmedians over seeds that passed (passed / seeds)")
    print_table(summarise(results, args.tasks, learners))


def print_run(r: dict) -> None:
    wall = f"{r['passed_wall']:.1f} s" if r["passed_wall"] is not None else "-"
    print(f"  {r['task']:8s} {r['learner']:11s} seed {r['seed']}: pass@ {r['passed_at']}"
          f" after {wall} of training; {r['ticks']:,} ticks in "
          f"{r['train_seconds']:.1f} s ({r['total_seconds']:.1f} s with evaluations)",
          flush=True)


def run_scalar(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        if not args.no_peer:
            parser.error("the peer needs Stable-Baselines3: pip install -e '.[peers]' "
                         "(or pass --no-peer)")

    from traffic_dqn.training.recipe import RECIPE_DIR

    budget = args.budget or 50_000
    jobs: list[tuple] = []
    for task in args.tasks:
        explore = args.explore_ticks or (600 if task == "task1" else 1200)
        for seed in range(args.seeds):
            if not args.no_peer:
                jobs.append(("peer", task, seed, budget, explore))
            for preset in args.presets:
                if (RECIPE_DIR / f"{task}_{preset}.toml").is_file():
                    jobs.append(("ours", task, preset, seed, budget))
    results = []
    with mp.get_context("spawn").Pool(args.jobs) as pool:
        for r in pool.imap_unordered(run_job, jobs):
            results.append(r)
            print_run(r)

    print(f"\nmedians over seeds that passed (passed / seeds); budget {budget:,} ticks")
    learners = ([] if args.no_peer else [PEER]) + list(args.presets)
    table = summarise(results, args.tasks, learners)
    print_table(table)
    write_results(args.results or RESULTS_DIR / "peers.json", "peers", table, runs=results,
                  notes=f"medians over the seeds that passed; budget {budget:,} ticks; "
                  f"{args.jobs} runs in parallel in one pool, so both learners see the same load")


if __name__ == "__main__":
    main()

"""Transfer: a brain trained in one backend, driven in another, then optionally trained on there.

    traffic-dqn transfer runs/sand_grid/brain.pt --to sumo:grid --finetune 5000

1. **Zero-shot**: the brain drives the target (greedy, learning off) and the counts of
   ``evaluate`` are printed, collisions included.
2. **Fine-tune** (optional): a new run under ``runs/`` trains the brain on in the target with the
   shared :func:`~traffic_dqn.training.trainer.train` (``init_brain``: the network is the brain's,
   the optimizer, memory and counters start afresh). The new brain records ``origin`` (the source
   brain's path, the env it trained in, its tick count), and ``origin.toml`` in the run folder
   says the same, with the zero-shot counts.

The target's recipe (``--recipe``; by default ``sumo_grid_default``, ``highway_default`` or
``task1_default`` by backend) gives the env's keys and the training; its world is replaced by the
target's and its hidden layers by the brain's. A brain whose input or output size differs from
the target's is refused (:class:`~traffic_dqn.training.brain.BrainError`).

The recipe comes from :func:`~traffic_dqn.studies.recipes.transfer_recipe` (which heading input
the brain steers by is said there).
"""

from __future__ import annotations

import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch

from traffic_dqn.backends import EnvSpec, parse_env_table
from traffic_dqn.config import ConfigError
from traffic_dqn.io import atomic_write_text
from traffic_dqn.training.brain import brain_file, load
from traffic_dqn.training.evaluate import EvalResult, GreedyDriver
from traffic_dqn.training.recipe import Recipe, recipe_from_dict, to_toml
from traffic_dqn.training.trainer import train


@dataclass
class ZeroShot:
    """What the brain did in the target before any training there."""

    brain_path: Path
    brain: dict[str, Any] = field(repr=False)
    spec: EnvSpec
    result: EvalResult

    def origin(self) -> dict[str, Any]:
        """The ``origin`` a fine-tuned run records: where its network came from."""
        return origin_of(self.brain, str(self.brain_path.resolve()))


def origin_of(brain: dict[str, Any], where: str) -> dict[str, Any]:
    """The ``origin`` a run started from ``brain`` records; ``where``: the brain's file or run."""
    return {"brain": where, "env": brain.get("env", "?"), "tick": int(brain["tick"]),
            "recipe": str(brain.get("recipe", {}).get("name", "?"))}


def zero_shot(brain_path: str | os.PathLike, recipe: Recipe, ticks: int = 5000,
              episodes: int = 1, seed: int = 0) -> ZeroShot:
    """Drive the brain greedily in the recipe's env; a brain of the wrong size is a BrainError."""
    path = brain_file(brain_path)
    spec = parse_env_table(recipe.env).for_evaluation()  # [env.eval] keys apply, as in evaluate
    env = spec.make_gym()  # one env for the check and the drive (SUMO: one per process)
    try:
        n_inputs, n_actions = env.observation_space.shape[0], int(env.action_space.n)
        qnet, brain = load(path, n_inputs, n_actions, spec.label)
        result = GreedyDriver(spec, episodes, env=env).drive(qnet, ticks, seed=seed)
    finally:
        env.close()
    return ZeroShot(path, brain, spec, result)


def evaluate_run(brain_path: str | os.PathLike, recipe: Recipe, ticks: int = 5000,
                 episodes: int = 1, seed: int = 0) -> EvalResult:
    """A run's brain driven greedily in ``recipe``'s env (the fine-tuned brain, afterwards)."""
    return zero_shot(brain_path, recipe, ticks, episodes, seed).result


def evaluate_fresh(brain_path: str | os.PathLike, recipe: Recipe, ticks: int = 5000,
                   episodes: int = 1, seed: int = 0) -> EvalResult:
    """:func:`evaluate_run` in a new process where the env runs one per process (libsumo: one
    simulation per process, and the caller may hold one, a training run's env, or be about to);
    here otherwise, where a new process would only add seconds of imports."""
    if not parse_env_table(recipe.env).declared.one_per_process:
        return evaluate_run(brain_path, recipe, ticks, episodes, seed)
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(1, mp_context=context) as pool:
        return pool.submit(_evaluate_job, str(brain_path), recipe.to_dict(), ticks, episodes,
                           seed).result()


def _evaluate_job(brain_path: str, recipe_data: dict, ticks: int, episodes: int,
                  seed: int) -> EvalResult:
    torch.set_num_threads(1)
    return evaluate_run(brain_path, recipe_from_dict(recipe_data), ticks, episodes, seed)


def write_origin(run_dir: str | os.PathLike, shot: ZeroShot) -> Path:
    """``origin.toml``: the source brain and its zero-shot counts in the target."""
    r = shot.result
    data = {**shot.origin(), "target": shot.spec.label,
            "zero_shot": {"ticks": r.ticks, "goals_reached": r.goals_reached,
                          "ticks_on_obstacle": r.ticks_on_obstacle,
                          "ticks_at_border": r.ticks_at_border, "collisions": r.collisions,
                          "ticks_touching": r.ticks_touching,
                          "mean_reward": round(r.mean_reward, 6)}}
    path = Path(run_dir) / "origin.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, "# where this run's network came from (traffic-dqn transfer)\n"
                      + to_toml(data))
    return path


def finetune(shot: ZeroShot, recipe: Recipe, run_dir: str | os.PathLike) -> Path:
    """Train the zero-shot brain on in ``recipe``'s env into ``run_dir``; the new brain's path."""
    if (Path(run_dir) / "brain.pt").exists():
        raise ConfigError(f"{run_dir} already holds a run: choose another name (--name)")
    write_origin(run_dir, shot)
    return train(recipe, run_dir, init_brain=shot.brain_path, origin=shot.origin())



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

Heading input: the sand env's heading error points straight at the goal; the SUMO env's points,
by default, at a waypoint on the road route (``heading_to="route"``). A brain from a backend
whose heading always points at the goal (sand, highway: no ``heading_choice``) is therefore
driven in a backend with a choice (SUMO's ``heading_to``) with ``"goal"``, unless the recipe or
``--set env.heading_to=...`` says otherwise: the input then means what it meant when it learnt.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from traffic_dqn.backends import BACKENDS, EnvSpec, get_backend, parse_env_table
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import DrivingConfig
from traffic_dqn.io import atomic_write_text
from traffic_dqn.training.brain import brain_file, load
from traffic_dqn.training.evaluate import EvalResult, greedy_rollout
from traffic_dqn.training.recipe import Recipe, load_recipe, recipe_from_dict, to_toml

if TYPE_CHECKING:
    from traffic_dqn.sumo_env.sand_map import ScenarioSandMap

def parse_target(text: str) -> tuple[str, str]:
    """``BACKEND:WORLD`` (``sumo:grid``, ``sand:task2``), or a bare SUMO scenario: a built-in
    name, a scenario ``.toml`` or a ``.net.xml`` path."""
    backend, sep, world = str(text).partition(":")
    if sep and backend in BACKENDS:
        if not world:
            raise ConfigError(f"--to {text!r}: name the world after the colon, e.g. sumo:grid")
        return backend, world
    return "sumo", str(text)


def short_label(label: str) -> str:
    """An env label with a file path shortened to the file's name (``sand:grid.png``)."""
    backend, sep, world = label.partition(":")
    if sep and ("/" in world or os.sep in world):
        return f"{backend}:{Path(world).name}"
    return label


def transfer_recipe(brain: dict[str, Any], target: str, recipe: str | os.PathLike | None = None,
                    overrides: list[str] = (), seed: int | None = None,
                    ticks: int | None = None) -> Recipe:
    """The recipe that drives and trains ``brain`` in ``target`` (see the module docstring)."""
    name, world = parse_target(target)
    backend = get_backend(name)
    base = load_recipe(recipe or backend.transfer_recipe, list(overrides))
    recipe_backend = parse_env_table(base.env).backend
    if recipe_backend != name:
        raise ConfigError(
            f"recipe {base.name!r} trains on backend {recipe_backend!r}, but --to {target!r} is "
            f"{name!r}: give a recipe for {name!r} (e.g. {backend.transfer_recipe})"
        )
    data = base.to_dict()
    env = {k: v for k, v in data["env"].items() if k not in ("backend", backend.world_key)}
    source = str(brain.get("env", "")).partition(":")[0]  # the backend it trained in
    choice = backend.heading_choice
    if choice and choice not in env and source in BACKENDS and not BACKENDS[source].heading_choice:
        env[choice] = "goal"  # the brain learnt from the straight line to the goal
    data["env"] = {"backend": name, backend.world_key: world, **env}
    data["agent"] = {**data["agent"], "hidden": list(brain["hidden"])}
    if seed is not None:
        data["seed"] = seed
    if ticks is not None:
        data["total_ticks"] = ticks
    source_world = Path(str(brain.get("env", "unknown")).partition(":")[2] or "unknown").stem
    data["name"] = f"{base.name}_from_{source or 'brain'}_{source_world}"
    return recipe_from_dict(data, where=f"transfer recipe (from {base.name})")


@dataclass
class ZeroShot:
    """What the brain did in the target before any training there."""

    brain_path: Path
    brain: dict[str, Any] = field(repr=False)
    spec: EnvSpec
    result: EvalResult

    def origin(self) -> dict[str, Any]:
        """The ``origin`` a fine-tuned run records: where its network came from."""
        return {"brain": str(self.brain_path.resolve()), "env": self.brain.get("env", "?"),
                "tick": int(self.brain["tick"]),
                "recipe": str(self.brain.get("recipe", {}).get("name", "?"))}


def zero_shot(brain_path: str | os.PathLike, recipe: Recipe, ticks: int = 5000,
              episodes: int = 1, seed: int = 0) -> ZeroShot:
    """Drive the brain greedily in the recipe's env; a brain of the wrong size is a BrainError."""
    path = brain_file(brain_path)
    spec = parse_env_table(recipe.env).for_evaluation()  # [env.eval] keys apply, as in evaluate
    env = spec.make_gym()  # one env for the check and the drive (SUMO: one per process)
    try:
        n_inputs, n_actions = env.observation_space.shape[0], int(env.action_space.n)
        qnet, brain = load(path, n_inputs, n_actions, spec.label)
        result = greedy_rollout(qnet, spec, ticks=ticks, episodes=episodes, seed=seed, env=env)
    finally:
        env.close()
    return ZeroShot(path, brain, spec, result)


def evaluate_run(brain_path: str | os.PathLike, recipe: Recipe, ticks: int = 5000,
                 episodes: int = 1, seed: int = 0) -> EvalResult:
    """A run's brain driven greedily in ``recipe``'s env (the fine-tuned brain, afterwards)."""
    return zero_shot(brain_path, recipe, ticks, episodes, seed).result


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
    from traffic_dqn.training.trainer import train

    if (Path(run_dir) / "brain.pt").exists():
        raise ConfigError(f"{run_dir} already holds a run: choose another name (--name)")
    write_origin(run_dir, shot)
    return train(recipe, run_dir, init_brain=shot.brain_path, origin=shot.origin())


def sand_map_recipe(found: ScenarioSandMap, map_path: str | os.PathLike,
                    base: str | os.PathLike = "sumo_grid_default",
                    overrides: list[str] = ()) -> Recipe:
    """``base``'s training on a scenario's sand map saved at ``map_path``: the recipe's world
    gives way to the map with the scenario's goals and start; its car and reward keys and
    ``random_start`` stay (in ``[env.eval]`` too), and cars spread one per worker process share
    one process. With the SUMO recipe as ``base`` the sand car learns as it would in SUMO, only
    without traffic (the transfer study's sand arm)."""
    data = load_recipe(base, list(overrides)).to_dict()
    keep = {f.name for f in dataclasses.fields(DrivingConfig)} | {"random_start"}
    env = {k: v for k, v in data["env"].items() if k in keep}
    evaluation = {k: v for k, v in data["env"].get("eval", {}).items() if k in keep}
    data["env"] = {**found.env_table(Path(map_path).resolve()), **env,
                   **({"eval": evaluation} if evaluation else {})}
    collector = data["collector"]
    if collector["workers"] > 1 and collector["envs"] == 1:
        # a car per worker process is SUMO's need (one simulation per process); sand cars share
        collector.update(envs=collector["workers"], workers=1)
    if not any(item.partition("=")[0].strip() == "name" for item in overrides):
        data["name"] = f"{data['name']}_on_{Path(map_path).stem}"
    return recipe_from_dict(data, where=f"sand map recipe (from {base})")

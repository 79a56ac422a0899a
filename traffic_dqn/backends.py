"""Backends by name, and the ``[env]`` table of a recipe (torch-free: checking a recipe is cheap).

A backend is a Gymnasium env class of the driving task (:class:`~traffic_dqn.driving.DrivingEnv`).
What the training stack needs to know of it, the env class declares as class attributes, and
:class:`Backend` reads them from there (the class is imported only when its backend is used):

====================  ===========================================================================
declaration           meaning
====================  ===========================================================================
world_key             the keyword that names its world (``map`` on sand, ``scenario`` elsewhere)
config_class          the dataclass of its own env keys (the car's are ``DrivingConfig``'s): a
                      recipe's ``[env]`` keys are checked against both when it is read
one_per_process       only one env may live in a process (libsumo: one simulation per process)
reports_collisions    ``info`` has ``collision`` (touching another vehicle this tick) and
                      ``collisions`` (contacts since reset)
reward_terms          its reward terms, one fires per tick (``info["reward_term"]``), in any order;
                      named from ``driving.TRAFFIC_REWARD_TERMS`` (metrics.csv's columns are
                      named so): the shared four, and ``collision`` where there is traffic
obstacle_term         the term that means the car is on an obstacle
heading_choice        the env key that picks what the heading input points at (``None``: always
                      the straight line to the goal)
seconds_per_tick      simulated seconds one tick lasts (an instance attribute where it is
                      configurable)
batch_world           ``"module:Class"`` of a native batch world (a
                      :class:`~traffic_dqn.batch_world.BatchWorld`) that steps N cars of exactly
                      this class's rules at once (``None``: N scalar envs in turn); read only
                      where the class itself declares it, since a subclass may change the rules
batch_greedy_drive    its batch world drives greedy evaluations itself (``drive_greedy``, compiled:
                      the counts a rollout of the Gymnasium env gives); read only where the class
                      itself declares it, as ``batch_world``
gui_key               the env key that shows the world in the backend's own GUI while it runs
                      (``sumo_gui``: sumo-gui); ``None``: it has none (watch rendered frames)
map_picture           its whole world is one top-down picture of a fixed map (``frame(
                      whole_world=True)``), over which a run's ``drive.png`` draws the car's trace
sand_map              ``"module:function"`` that makes the sand map of one of its worlds:
                      ``function(world, env_kwargs)`` returns an object with ``save(path)`` and
                      ``env_table(path)`` (the sand ``[env]`` table of the map saved there), for a
                      study's ``world = "sand-map"`` arm (``None``: its worlds have none)
====================  ===========================================================================

Adding a backend is one line in :data:`BACKENDS` (its name, Gymnasium id and the recipe a transfer
to it trains with by default) and those declarations on its class; no training file changes.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import os
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import gymnasium as gym
from gymnasium.envs.registration import load_env_creator

import traffic_dqn  # noqa: F401 - registers the envs
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import split_config

if TYPE_CHECKING:
    from traffic_dqn.driving import DrivingEnv


@dataclasses.dataclass(frozen=True)
class Backend:
    """A backend's name, its Gymnasium id, and (read from its env class) its declarations."""

    name: str
    gym_id: str
    transfer_recipe: str  # what ``traffic-dqn transfer --to NAME:...`` trains with by default

    @functools.cached_property
    def env_class(self) -> type[DrivingEnv]:
        entry = gym.spec(self.gym_id).entry_point  # "module:Class", or the class itself
        if not isinstance(entry, str):
            return entry
        try:
            return load_env_creator(entry)
        except ModuleNotFoundError as err:  # an optional dependency (highway-env) is missing
            raise ConfigError(f"backend {self.name!r} cannot be used here: {err}") from None

    @property
    def world_key(self) -> str:
        return self.env_class.world_key

    def check_env_keys(self, kwargs: dict[str, Any], where: str) -> None:
        """A ConfigError for an unknown, ill-typed or out-of-range env key, without an env."""
        split_config(kwargs, self.env_class.config_class, where)

    @property
    def one_per_process(self) -> bool:
        return self.env_class.one_per_process

    @property
    def reports_collisions(self) -> bool:
        return self.env_class.reports_collisions

    @property
    def reward_terms(self) -> tuple[str, ...]:
        return self.env_class.reward_terms

    @property
    def obstacle_index(self) -> int:
        """Index of the obstacle term in :attr:`reward_terms`."""
        return self.env_class.reward_terms.index(self.env_class.obstacle_term)

    @property
    def heading_choice(self) -> str | None:
        return self.env_class.heading_choice

    @property
    def gui_key(self) -> str | None:
        return self.env_class.gui_key

    @property
    def map_picture(self) -> bool:
        return self.env_class.map_picture

    @property
    def batch_world_class(self) -> type | None:
        """The env class's own native batch world (None: N scalar envs in turn)."""
        entry = vars(self.env_class).get("batch_world")
        return None if entry is None else load_env_creator(entry)

    @property
    def sand_map(self) -> Callable[[str, dict[str, Any]], Any] | None:
        """The env class's conversion of one of its worlds to a sand map (None: it has none)."""
        entry = self.env_class.sand_map
        return None if entry is None else load_env_creator(entry)

    @property
    def batch_greedy_drive(self) -> bool:
        """Greedy evaluations drive in the batch world (``drive_greedy``), not the Gymnasium env."""
        return bool(vars(self.env_class).get("batch_greedy_drive", False))


BACKENDS: dict[str, Backend] = {
    backend.name: backend
    for backend in (
        Backend("sand", "traffic_dqn/Sand-v0", transfer_recipe="task1_default"),
        Backend("sumo", "traffic_dqn/Sumo-v0", transfer_recipe="sumo_grid_default"),
        Backend("highway", "traffic_dqn/Highway-v0", transfer_recipe="highway_default"),
    )
}


def get_backend(name: str) -> Backend:
    """The backend called ``name``; an unknown name is a ConfigError naming the valid ones."""
    if name not in BACKENDS:
        close = difflib.get_close_matches(str(name), BACKENDS, n=1)
        hint = f" Did you mean {close[0]!r}?" if close else ""
        raise ConfigError(f"unknown backend {name!r} in [env].{hint} Valid: {', '.join(BACKENDS)}")
    return BACKENDS[name]


@dataclasses.dataclass(frozen=True)
class EnvSpec:
    """Which backend and world, and the env's own keyword arguments.

    ``eval_kwargs`` override ``kwargs`` for greedy evaluations (``[env.eval]`` in a recipe), so a
    recipe can train with random starts and short episodes and still be judged on the task.
    """

    backend: str
    world: str
    kwargs: dict[str, Any]
    eval_kwargs: dict[str, Any] = dataclasses.field(default_factory=dict)

    def for_evaluation(self) -> EnvSpec:
        return EnvSpec(self.backend, self.world, {**self.kwargs, **self.eval_kwargs})

    @property
    def declared(self) -> Backend:
        """The backend's declarations (module docstring)."""
        return get_backend(self.backend)

    @property
    def label(self) -> str:
        return f"{self.backend}:{self.world}"

    def with_gui(self) -> EnvSpec:
        """This env shown in its backend's own GUI as it runs (sumo-gui for SUMO); a
        ConfigError for a backend that has none."""
        key = self.declared.gui_key
        if key is None:
            having = [name for name in BACKENDS if _has_gui(name)]
            raise ConfigError(
                f"{self.label}: backend {self.backend!r} has no GUI of its own to drive in "
                f"(backends with one: {', '.join(having)}; e.g. --env {having[0]}:NAME); watch "
                "this one as rendered frames instead (--video drive.gif)"
            )
        return EnvSpec(self.backend, self.world, {**self.kwargs, key: True}, self.eval_kwargs)

    def make_gym(self, render_mode: str | None = None) -> gym.Env:
        backend = self.declared
        return gym.make(backend.gym_id, **{backend.world_key: self.world},
                        render_mode=render_mode, **self.kwargs)

    def sizes(self) -> tuple[int, int]:
        """(observation size, number of actions) of this env, read from one made and closed."""
        probe = self.make_gym()
        try:
            return probe.observation_space.shape[0], int(probe.action_space.n)
        finally:
            probe.close()


def _has_gui(name: str) -> bool:
    try:
        return BACKENDS[name].gui_key is not None
    except ConfigError:  # its optional dependency is missing here
        return False


def parse_env_table(table: dict[str, Any]) -> EnvSpec:
    """``[env]`` of a recipe: ``backend``, the world (``map`` or ``scenario``), env keys, and an
    optional ``[env.eval]`` table of env keys that differ in evaluations."""
    table = dict(table)
    eval_kwargs = table.pop("eval", {})
    if not isinstance(eval_kwargs, dict):
        raise ConfigError("[env] eval must be a table of env keys, e.g. [env.eval] max_ticks = 0")
    backend = get_backend(table.pop("backend", "sand"))
    world_key = backend.world_key
    if world_key not in table:
        raise ConfigError(f"[env] needs {world_key!r} for backend {backend.name!r} (its world)")
    world = table.pop(world_key)
    table.pop("render_mode", None)
    reserved = {"backend", world_key, "render_mode"} & set(eval_kwargs)
    if reserved:
        raise ConfigError(f"[env.eval] cannot change {sorted(reserved)[0]!r}: evaluations drive "
                          f"in the training world")
    backend.check_env_keys(table, "[env]")
    backend.check_env_keys({**table, **eval_kwargs}, "[env.eval]")
    return EnvSpec(backend.name, str(world), table, dict(eval_kwargs))


def short_label(label: str) -> str:
    """An env label with a file path shortened to the file's name (``sand:grid.png``)."""
    backend, sep, world = label.partition(":")
    if sep and ("/" in world or os.sep in world):
        return f"{backend}:{Path(world).name}"
    return label


def env_spec_from_label(label: str, bare: str = "sand") -> EnvSpec:
    """``BACKEND:WORLD`` (``sand:task2``, ``sumo:grid``; :attr:`EnvSpec.label` read back) as an
    env spec; a label without a colon is a world of the backend ``bare``."""
    backend, sep, world = str(label).partition(":")
    if not sep:
        backend, world = bare, str(label)
    if not world:
        raise ConfigError(f"{label!r}: name the world after the colon, e.g. {backend}:NAME")
    return parse_env_table({"backend": backend, get_backend(backend).world_key: world})

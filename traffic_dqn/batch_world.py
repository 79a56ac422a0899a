"""The batch world: ``n_cars`` cars of one backend, reset and stepped together as arrays.

Every backend drives its cars in a batch world: the sand map in one compiled loop
(``traffic_dqn.sand_env.batch.SandBatch``), SUMO with K egos in one simulation
(``traffic_dqn.sumo_env.multi.SumoBatch``), and any backend as N scalar Gymnasium envs in turn
(:class:`GymBatch`, here). The training stack drives them all through this one contract
(``traffic_dqn.training.envs``), and the Gymnasium and PettingZoo views wrap it
(``SandVectorEnv``, ``SumoParallelEnv``). :class:`BatchWorld` holds it: the members, the checks
of ``mask`` and ``actions`` (written once, here) and this table, which
``tests/worlds/test_batch_world.py`` holds every backend's batch world to:

====================  =======  ===========  ===================================================
part                  dtype    shape        meaning
====================  =======  ===========  ===================================================
n_cars                                      how many cars (the rows of every array below)
observation_space                           one car's: the shared task's ``Box(-1, 1, (5,),
                                            float32)`` (:mod:`traffic_dqn.driving`)
action_space                                one car's: ``Discrete(3)``
seconds_per_tick                            simulated seconds one tick lasts
metres_per_cell                             metres one cell measures (None: the world has no
                                            metres, as the sand map)
reward_terms                                the backend's reward terms; ``info.reward_term``
                                            indexes them
reset(seed, mask)                           resets the cars ``mask`` picks (a bool array of
                                            shape ``(n_cars,)``; None: every car) and returns
                                            ``(observation, info)`` of every car (the others'
                                            current values); car i is seeded with ``seed +
                                            i`` (None: each car's generator continues)
step(actions)                               one tick of every car (``actions``: an integer
                                            array of shape ``(n_cars,)``, each in
                                            ``action_space``); returns ``(observation,
                                            reward, terminated, truncated, info)``
observation           float32  (n_cars, 5)  each car's observation
reward                float32  (n_cars,)    each car's reward this tick
terminated            bool     (n_cars,)    the car's episode ended (the task never ends it
                                            on its own: always False but for a backend's
                                            own rule, e.g. SUMO's ``end_on_collision``)
truncated             bool     (n_cars,)    the car reached ``max_ticks``
info.reward_term      int64    (n_cars,)    index into ``reward_terms`` of the term that
                                            fired this tick; -1 at reset
info.rewards          float32  (n_cars,)    a dict: each of ``reward_terms`` -> its reward
                                            this tick (0 where it did not fire)
info.distance         float64  (n_cars,)    the other keys of ``driving.INFO_KEYS``, with
                                            their meaning there
info.on_obstacle      bool     (n_cars,)
info.at_border        bool     (n_cars,)
info.goal_reached     bool     (n_cars,)
info.goals_reached    int64    (n_cars,)
info.goal_x           float64  (n_cars,)
info.goal_y           float64  (n_cars,)
info.x                float64  (n_cars,)
info.y                float64  (n_cars,)
info.heading          float64  (n_cars,)
info.tick             int64    (n_cars,)
info.collision        bool     (n_cars,)    the car touched another vehicle this tick (always
                                            False where the backend reports no collisions)
====================  =======  ===========  ===================================================

A backend may add ``info`` keys of its own (SUMO: ``collisions`` and ``speed``).

No autoreset: a car whose episode ended keeps its state (and is stepped on) until
``reset(mask=...)`` resets it, as Gymnasium's vector envs declare with
``metadata["autoreset_mode"] = AutoresetMode.DISABLED``; the views add autoreset on top.

A mask or actions of the wrong dtype, shape or values is one ``ValueError`` naming what is
expected; a mask with no True value resets no car. The per-step check of ``actions`` is one
dtype, shape and range test, so that a compiled batch world stays as fast as it is.
"""

from __future__ import annotations

import abc
import operator
from collections.abc import Callable
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode

from traffic_dqn.config import ConfigError

#: every ``info`` key of the contract, each an ``(n_cars,)`` array of this dtype (``rewards``: a
#: dict of such arrays, one a reward term)
INFO_DTYPES: dict[str, type] = {
    "reward_term": np.int64, "rewards": np.float32, "distance": np.float64, "on_obstacle": bool,
    "at_border": bool, "goal_reached": bool, "goals_reached": np.int64, "goal_x": np.float64,
    "goal_y": np.float64, "x": np.float64, "y": np.float64, "heading": np.float64,
    "tick": np.int64, "collision": bool,
}
#: the keys whose arrays hold each car's value as its scalar env reports it (all but the reward's)
CAR_INFO_KEYS = tuple(key for key in INFO_DTYPES if key not in ("reward_term", "rewards"))

StepResult = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]


class BatchWorld(abc.ABC):
    """``n_cars`` cars of one backend as arrays: the contract in the module docstring.

    A subclass sets the members in its ``__init__`` (:meth:`checked_n_cars` checks the count)
    and implements :meth:`_reset` and :meth:`_step`; :meth:`reset` and :meth:`step` check the
    mask and the actions before they call them.
    """

    metadata: ClassVar[dict[str, Any]] = {"autoreset_mode": AutoresetMode.DISABLED}
    #: whether ``render_mode`` is taken and ``render()`` draws every car in one picture
    renders: ClassVar[bool] = False
    n_cars: int
    observation_space: gym.spaces.Box
    action_space: gym.spaces.Discrete
    seconds_per_tick: float
    metres_per_cell: float | None
    reward_terms: tuple[str, ...]

    def reset(self, seed: int | None = None,
              mask: np.ndarray | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset the cars ``mask`` picks (every car if None); car i with ``seed + i``.

        Returns ``(observation, info)`` of every car: the reset cars' new values, the others'
        current ones.
        """
        return self._reset(seed, self.cars(mask))

    def step(self, actions: np.ndarray) -> StepResult:
        """One tick of every car: ``(observation, reward, terminated, truncated, info)``."""
        actions = np.asarray(actions)
        if actions.shape != (self.n_cars,) or actions.dtype.kind not in "iu":
            raise ValueError(f"actions must be an integer array of shape ({self.n_cars},), "
                             f"got {actions.dtype} {actions.shape}")
        n_actions = self.action_space.n
        if actions.min() < 0 or actions.max() >= n_actions:
            wrong = sorted(set(actions.tolist()) - set(range(n_actions)))
            raise ValueError(f"actions must be from 0 to {n_actions - 1} (0 straight, 1 left, "
                             f"2 right), got {wrong}")
        return self._step(actions)

    def close(self) -> None:  # noqa: B027 - not abstract: a world may hold nothing to release
        """Release what the world holds (a simulation, envs); nothing unless a subclass has."""

    @abc.abstractmethod
    def _reset(self, seed: int | None, cars: np.ndarray) -> tuple[np.ndarray, dict[str, Any]]:
        """:meth:`reset` of the cars whose indices are ``cars`` (ascending, int64)."""

    @abc.abstractmethod
    def _step(self, actions: np.ndarray) -> StepResult:
        """:meth:`step` with checked ``actions`` (integers of shape ``(n_cars,)``)."""

    def cars(self, mask: np.ndarray | None, name: str = "mask") -> np.ndarray:
        """The indices of the cars ``mask`` picks (every car for None); a ValueError naming
        ``name`` unless ``mask`` is a bool array of shape ``(n_cars,)``."""
        if mask is None:
            return np.arange(self.n_cars)
        mask = np.asarray(mask)
        if mask.shape != (self.n_cars,) or mask.dtype != bool:
            raise ValueError(f"{name} must be a bool array of shape ({self.n_cars},), "
                             f"got {mask.dtype} {mask.shape}")
        return np.flatnonzero(mask)

    @classmethod
    def checked_n_cars(cls, n_cars: Any, most: int | None = None) -> int:
        """``n_cars`` as an int; a ConfigError unless it is a whole number from 1 (to ``most``)."""
        valid = not isinstance(n_cars, bool) and isinstance(n_cars, int | np.integer)
        if not valid or n_cars < 1 or (most is not None and n_cars > most):
            span = ">= 1" if most is None else f"from 1 to {most}"
            raise ConfigError(f"{cls.__name__}: n_cars must be a whole number {span}, "
                              f"got {n_cars!r}")
        return int(n_cars)


class GymBatch(BatchWorld):
    """The batch world of any backend: ``n_cars`` scalar Gymnasium envs of the driving task
    (:class:`~traffic_dqn.driving.DrivingEnv`), each made by ``make_env``, stepped in turn."""

    def __init__(self, make_env: Callable[[], gym.Env], n_cars: int) -> None:
        self.n_cars = self.checked_n_cars(n_cars)
        self.envs = [make_env() for _ in range(self.n_cars)]
        first = self.envs[0]
        self.observation_space = first.observation_space
        self.action_space = first.action_space
        self.seconds_per_tick = float(first.unwrapped.seconds_per_tick)
        self.metres_per_cell = first.unwrapped.metres_per_cell
        self.reward_terms = first.unwrapped.reward_terms
        self._term_index = {name: i for i, name in enumerate(self.reward_terms)}
        self._term_row = operator.itemgetter(*self.reward_terms)
        self._reports_collisions = first.unwrapped.reports_collisions
        self._obs = np.zeros((self.n_cars, *self.observation_space.shape), dtype=np.float32)
        self._infos: list[dict[str, Any]] = [{} for _ in range(self.n_cars)]

    def _reset(self, seed: int | None, cars: np.ndarray) -> tuple[np.ndarray, dict[str, Any]]:
        for i in cars.tolist():
            self._obs[i], self._infos[i] = self.envs[i].reset(
                seed=None if seed is None else seed + i)
        return self._obs.copy(), self._stack_infos()

    def _step(self, actions: np.ndarray) -> StepResult:
        n = self.n_cars
        rewards = np.empty(n, dtype=np.float32)
        terminated = np.empty(n, dtype=bool)
        truncated = np.empty(n, dtype=bool)
        for i, (env, action) in enumerate(zip(self.envs, actions.tolist(), strict=True)):
            self._obs[i], rewards[i], terminated[i], truncated[i], self._infos[i] = \
                env.step(action)
        return self._obs.copy(), rewards, terminated, truncated, self._stack_infos()

    def _stack_infos(self) -> dict[str, Any]:
        # itemgetter and zip(*rows) keep the per-car work in C: 1,024 cars' infos cost ~1 ms
        infos = self._infos
        terms, *others = zip(*map(_INFO_ROW, infos), strict=True)
        columns: dict[str, Any] = {key: np.array(values, dtype=INFO_DTYPES[key])
                                   for key, values in zip(_OTHER_KEYS, others, strict=True)}
        columns["reward_term"] = np.fromiter((self._term_index.get(t, -1) for t in terms),
                                             np.int64, len(infos))
        per_term = zip(*(self._term_row(info["rewards"]) for info in infos), strict=True)
        columns["rewards"] = {term: np.array(values, dtype=np.float32)
                              for term, values in zip(self.reward_terms, per_term, strict=True)}
        columns["collision"] = (np.array([info["collision"] for info in infos], dtype=bool)
                                if self._reports_collisions else np.zeros(len(infos), bool))
        return columns

    def close(self) -> None:
        for env in self.envs:
            env.close()
        self.envs = []


#: the info keys GymBatch stacks as they are (collision only where reported); _INFO_ROW reads
#: reward_term, then these
_OTHER_KEYS = tuple(key for key in CAR_INFO_KEYS if key != "collision")
_INFO_ROW = operator.itemgetter("reward_term", *_OTHER_KEYS)


__all__ = ["CAR_INFO_KEYS", "INFO_DTYPES", "BatchWorld", "GymBatch"]

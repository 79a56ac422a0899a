"""Backends as TorchRL envs: N cars of any backend stepped as one batched ``EnvBase``.

Every backend is a Gymnasium env with the same 5-float observation, 3 actions and ``info`` keys
(:mod:`traffic_dqn.driving`). :class:`DrivingBatchEnv` steps ``N`` of them in one process and writes
straight into tensors, so TorchRL's per-call cost is paid once per batch, not once per car. Specs
are declared once, here, from the Gymnasium spaces; the Q-network and the replay buffer are sized
from them.

Besides ``observation``, each step writes the facts the logger needs (``next`` entries):

===============  =====  ====================================================================
key              dtype  meaning
===============  =====  ====================================================================
reward_term      int64  index into the backend's ``reward_terms`` of the term that fired
goal_reached     bool   the goal flipped this tick
collision        bool   the car touched another vehicle this tick (always False where the
                        backend does not report collisions: sand)
sim_seconds      float  simulated seconds this tick lasted for this backend
===============  =====  ====================================================================
"""

from __future__ import annotations

import dataclasses
import operator
from typing import Any

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from traffic_dqn.backends import EnvSpec
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import INFO_KEYS


class GymBatch:
    """The batch world of any backend: ``n_cars`` scalar Gymnasium envs stepped in turn.

    It follows the batch-world contract that :class:`DrivingBatchEnv` wraps (and that
    ``traffic_dqn.sand_env.batch.SandBatch`` follows with array operations): one car's spaces,
    ``reset(seed, mask)`` and ``step(actions)`` on arrays of all cars, no auto-reset, and every key
    of :data:`traffic_dqn.driving.INFO_KEYS` as an ``(n_cars,)`` array (``reward_term`` as an index
    into the backend's ``reward_terms``, -1 at reset; ``rewards`` as term -> array) plus
    ``collision``.
    """

    def __init__(self, spec: EnvSpec, n_cars: int) -> None:
        backend = spec.declared
        if backend.one_per_process and n_cars > 1:
            raise ConfigError(
                f"backend {spec.backend!r} runs one simulation per process: set "
                f"collector.envs = 1 and collector.workers = {n_cars} instead"
            )
        self.n_cars = n_cars
        self.envs = [spec.make_gym() for _ in range(n_cars)]
        self.observation_space = self.envs[0].observation_space
        self.action_space = self.envs[0].action_space
        self.seconds_per_tick = float(self.envs[0].unwrapped.seconds_per_tick)
        self.reward_terms = backend.reward_terms
        self._term_index = {name: i for i, name in enumerate(backend.reward_terms)}
        self._term_row = operator.itemgetter(*backend.reward_terms)
        self._reports_collisions = backend.reports_collisions
        self._obs = np.zeros((n_cars, *self.observation_space.shape), dtype=np.float32)
        self._infos: list[dict[str, Any]] = [{} for _ in range(n_cars)]

    def reset(
        self, seed: int | None = None, mask: np.ndarray | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset the cars in ``mask`` (all if None); car i is seeded with ``seed + i``."""
        for i, env in enumerate(self.envs):
            if mask is not None and not mask[i]:
                continue
            self._obs[i], self._infos[i] = env.reset(seed=None if seed is None else seed + i)
        return self._obs.copy(), self._stack_infos()

    def step(
        self, actions: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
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
        columns: dict[str, Any] = dict(zip(_OTHER_KEYS, map(np.array, others), strict=True))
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


#: the info keys GymBatch stacks as they are; _INFO_ROW reads reward_term, then these
_OTHER_KEYS = tuple(k for k in INFO_KEYS if k not in ("reward_term", "rewards"))
_INFO_ROW = operator.itemgetter("reward_term", *_OTHER_KEYS)


def make_batch_world(spec: EnvSpec, n_cars: int):
    """The batch world for ``n_cars`` cars of ``spec``'s backend: the one place that picks it.

    The backend's native batch world (``batch_world``) for more than one car; one car drives a
    scalar env, which steps a single car faster (sand: about 150,000 steps/s against 41,000) and
    is the env the app edits.
    """
    native = spec.declared.batch_world_class
    if native is not None and n_cars > 1:
        return native(n_cars, **{spec.declared.world_key: spec.world}, **spec.kwargs)
    return GymBatch(spec, n_cars)


class DrivingBatchEnv(EnvBase):
    """A batch world (:func:`make_batch_world`) as one TorchRL env of batch size [n_envs].

    A car that finishes is reset by TorchRL (``_reset`` with a mask), the others keep driving.
    """

    def __init__(self, spec: EnvSpec, n_envs: int = 1, seed: int = 0) -> None:
        world = make_batch_world(spec, n_envs)  # first: it refuses what the backend cannot do
        super().__init__(batch_size=torch.Size([n_envs]))
        self.spec_ = spec
        self.world = world
        self.is_closed = False  # EnvBase starts "closed", and a collector then never closes it
        self._first_seed = seed
        self._seeded = False
        obs_space = world.observation_space
        n_actions = int(world.action_space.n)
        self.sim_seconds_per_tick = world.seconds_per_tick
        shape = (n_envs,)
        self.observation_spec = Composite(
            observation=Bounded(
                low=torch.as_tensor(obs_space.low).expand(n_envs, -1),
                high=torch.as_tensor(obs_space.high).expand(n_envs, -1),
                shape=(n_envs, *obs_space.shape),
                dtype=torch.float32,
            ),
            reward_term=Categorical(len(spec.declared.reward_terms), shape=shape,
                                    dtype=torch.int64),
            goal_reached=Categorical(2, shape=shape, dtype=torch.bool),
            collision=Categorical(2, shape=shape, dtype=torch.bool),
            sim_seconds=Unbounded(shape=shape, dtype=torch.float32),
            shape=shape,
        )
        self.action_spec = Categorical(n_actions, shape=shape, dtype=torch.int64)
        self.reward_spec = Unbounded(shape=(n_envs, 1), dtype=torch.float32)
        flag = Categorical(2, shape=(n_envs, 1), dtype=torch.bool)
        self.done_spec = Composite(
            done=flag.clone(), terminated=flag.clone(), truncated=flag.clone(), shape=shape
        )

    def _set_seed(self, seed: int | None) -> None:
        self._first_seed = seed if seed is not None else self._first_seed
        self._seeded = False

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        n = self.batch_size[0]
        mask = None
        if tensordict is not None and "_reset" in tensordict.keys():
            mask = tensordict["_reset"].reshape(n).numpy()
        obs, _ = self.world.reset(seed=None if self._seeded else self._first_seed, mask=mask)
        self._seeded = True
        return TensorDict(
            {
                "observation": torch.from_numpy(obs),
                "reward_term": torch.zeros(n, dtype=torch.int64),
                "goal_reached": torch.zeros(n, dtype=torch.bool),
                "collision": torch.zeros(n, dtype=torch.bool),
                "sim_seconds": torch.zeros(n, dtype=torch.float32),
                "done": torch.zeros(n, 1, dtype=torch.bool),
                "terminated": torch.zeros(n, 1, dtype=torch.bool),
                "truncated": torch.zeros(n, 1, dtype=torch.bool),
            },
            batch_size=self.batch_size,
        )

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        n = self.batch_size[0]
        obs, rewards, terminated, truncated, info = self.world.step(
            tensordict["action"].reshape(n).numpy()
        )
        return TensorDict(
            {
                "observation": torch.from_numpy(obs),
                "reward": torch.from_numpy(rewards).unsqueeze(-1),
                "reward_term": torch.from_numpy(info["reward_term"]),
                "goal_reached": torch.from_numpy(info["goal_reached"].astype(bool)),
                "collision": torch.from_numpy(info["collision"]),
                "sim_seconds": torch.full((n,), self.sim_seconds_per_tick),
                "done": torch.from_numpy(terminated | truncated).unsqueeze(-1),
                "terminated": torch.from_numpy(terminated).unsqueeze(-1),
                "truncated": torch.from_numpy(truncated).unsqueeze(-1),
            },
            batch_size=self.batch_size,
        )

    def close(self, *, raise_if_closed: bool = True) -> None:
        self.world.close()
        super().close(raise_if_closed=raise_if_closed)


@dataclasses.dataclass(frozen=True)
class EnvFactory:
    """A picklable zero-argument constructor, for TorchRL collectors' worker processes."""

    spec: EnvSpec
    n_envs: int
    seed: int

    def __call__(self) -> DrivingBatchEnv:
        return DrivingBatchEnv(self.spec, self.n_envs, self.seed)

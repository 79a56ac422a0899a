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

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from traffic_dqn.backends import EnvSpec
from traffic_dqn.config import ConfigError


class DrivingBatchEnv(EnvBase):
    """``n_envs`` cars of one backend in this process, as one TorchRL env of batch size [n_envs]."""

    def __init__(self, spec: EnvSpec, n_envs: int = 1, seed: int = 0) -> None:
        backend = spec.declared
        if backend.one_per_process and n_envs > 1:
            raise ConfigError(
                f"backend {spec.backend!r} runs one simulation per process: set "
                f"collector.envs = 1 and collector.workers = {n_envs} instead"
            )
        super().__init__(batch_size=torch.Size([n_envs]))
        self.spec_ = spec
        self.envs = [spec.make_gym() for _ in range(n_envs)]
        self._first_seed = seed
        self._seeded = False
        obs_space = self.envs[0].observation_space
        n_actions = int(self.envs[0].action_space.n)
        self.sim_seconds_per_tick = float(self.envs[0].unwrapped.seconds_per_tick)
        self._reports_collisions = backend.reports_collisions
        shape = (n_envs,)
        self.observation_spec = Composite(
            observation=Bounded(
                low=torch.as_tensor(obs_space.low).expand(n_envs, -1),
                high=torch.as_tensor(obs_space.high).expand(n_envs, -1),
                shape=(n_envs, *obs_space.shape),
                dtype=torch.float32,
            ),
            reward_term=Categorical(len(backend.reward_terms), shape=shape, dtype=torch.int64),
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
        self._term_index = {name: i for i, name in enumerate(backend.reward_terms)}
        self._obs = np.zeros((n_envs, *obs_space.shape), dtype=np.float32)

    def _set_seed(self, seed: int | None) -> None:
        self._first_seed = seed if seed is not None else self._first_seed
        self._seeded = False

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        n = self.batch_size[0]
        mask = None
        if tensordict is not None and "_reset" in tensordict.keys():
            mask = tensordict["_reset"].reshape(n).tolist()
        for i, env in enumerate(self.envs):
            if mask is not None and not mask[i]:
                continue
            seed = None if self._seeded else self._first_seed + i
            self._obs[i], _ = env.reset(seed=seed)
        self._seeded = True
        return TensorDict(
            {
                "observation": torch.from_numpy(self._obs.copy()),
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
        actions = tensordict["action"].reshape(n).tolist()
        rewards = np.empty(n, dtype=np.float32)
        terms = np.empty(n, dtype=np.int64)
        goals = np.empty(n, dtype=bool)
        collisions = np.zeros(n, dtype=bool)
        terminated = np.empty(n, dtype=bool)
        truncated = np.empty(n, dtype=bool)
        for i, env in enumerate(self.envs):
            self._obs[i], rewards[i], terminated[i], truncated[i], info = env.step(actions[i])
            terms[i] = self._term_index[info["reward_term"]]
            goals[i] = info["goal_reached"]
            if self._reports_collisions:
                collisions[i] = info["collision"]
        done = terminated | truncated
        return TensorDict(
            {
                "observation": torch.from_numpy(self._obs.copy()),
                "reward": torch.from_numpy(rewards).unsqueeze(-1),
                "reward_term": torch.from_numpy(terms),
                "goal_reached": torch.from_numpy(goals),
                "collision": torch.from_numpy(collisions),
                "sim_seconds": torch.full((n,), self.sim_seconds_per_tick),
                "done": torch.from_numpy(done).unsqueeze(-1),
                "terminated": torch.from_numpy(terminated).unsqueeze(-1),
                "truncated": torch.from_numpy(truncated).unsqueeze(-1),
            },
            batch_size=self.batch_size,
        )

    def close(self, *, raise_if_closed: bool = True) -> None:
        for env in self.envs:
            env.close()
        self.envs = []
        super().close(raise_if_closed=raise_if_closed)


@dataclasses.dataclass(frozen=True)
class EnvFactory:
    """A picklable zero-argument constructor, for TorchRL collectors' worker processes."""

    spec: EnvSpec
    n_envs: int
    seed: int

    def __call__(self) -> DrivingBatchEnv:
        return DrivingBatchEnv(self.spec, self.n_envs, self.seed)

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

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from traffic_dqn.backends import EnvSpec
from traffic_dqn.batch_world import BatchWorld, GymBatch
from traffic_dqn.config import ConfigError


def make_batch_world(spec: EnvSpec, n_cars: int) -> BatchWorld:
    """The batch world for ``n_cars`` cars of ``spec``'s backend: the one place that picks it.

    The backend's native batch world (``batch_world``) for more than one car; one car drives a
    scalar env, which steps a single car faster (sand: about 150,000 steps/s against 41,000) and
    is the env the app edits.
    """
    backend = spec.declared
    native = backend.batch_world_class
    if native is not None and n_cars > 1:
        return native(n_cars, **{backend.world_key: spec.world}, **spec.kwargs)
    if backend.one_per_process and n_cars > 1:
        raise ConfigError(
            f"backend {spec.backend!r} runs one simulation per process: set "
            f"collector.envs = 1 and collector.workers = {n_cars} instead"
        )
    return GymBatch(spec.make_gym, n_cars)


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
            reward_term=Categorical(len(world.reward_terms), shape=shape, dtype=torch.int64),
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

"""``Sand-v0``'s vector env as a Stable-Baselines3 ``VecEnv``: SB3's learners on our batch world.

::

    from stable_baselines3 import DQN
    from traffic_dqn.sand_env.sb3 import make_sb3_vec_env

    envs = make_sb3_vec_env(1024, map="task1", max_ticks=1000, random_start=True)
    DQN("MlpPolicy", envs, batch_size=1024, gradient_steps=16, seed=0).learn(50_000)

SB3 cannot take a Gymnasium ``VectorEnv``: it steps a ``VecEnv``, which resets finished envs
itself and hands their last observation over in ``infos[i]["terminal_observation"]``.
:class:`SB3VecEnv` is that over any Gymnasium vector env in ``SAME_STEP`` autoreset mode (which
does the same): ``final_obs`` becomes ``terminal_observation``, and an episode cut off by its time
limit (truncated, not terminated) is marked ``TimeLimit.truncated`` so that SB3 bootstraps its
value. Importing this module imports SB3 (the extra ``peers``); nothing else in the package does.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
from gymnasium.vector import AutoresetMode

try:
    from stable_baselines3.common.vec_env import VecEnv
except ImportError as error:
    raise ImportError(
        "traffic_dqn.sand_env.sb3 needs Stable-Baselines3: pip install -e '.[peers]'"
    ) from error


class SB3VecEnv(VecEnv):
    """SB3's ``VecEnv`` over the Gymnasium vector env ``envs`` (autoreset mode ``SAME_STEP``).

    ``seed(s)`` (which SB3's learners call) seeds the next reset: env ``i`` with ``s + i``, as
    Gymnasium's vector envs seed them. ``infos`` are one empty dict per env, but for the envs whose
    episode ended: ``terminal_observation`` and ``TimeLimit.truncated`` there.
    """

    def __init__(self, envs: gymnasium.vector.VectorEnv) -> None:
        mode = envs.metadata.get("autoreset_mode", AutoresetMode.NEXT_STEP)
        if AutoresetMode(mode) != AutoresetMode.SAME_STEP:
            raise ValueError(
                "SB3VecEnv needs a vector env that resets in the step that ends an episode: "
                f"make it with autoreset_mode='SameStep' (this one's is "
                f"{AutoresetMode(mode).value!r})"
            )
        self.envs = envs
        super().__init__(envs.num_envs, envs.single_observation_space,
                         envs.single_action_space)
        self._actions: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        seed = self._seeds[0]  # SB3 seeds env i with seed + i; the vector env does the same
        obs, _ = self.envs.reset(seed=seed)
        self._reset_seeds()
        self.reset_infos = [{} for _ in range(self.num_envs)]
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self):
        obs, rewards, terminated, truncated, info = self.envs.step(self._actions)
        dones = terminated | truncated
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        if dones.any():
            final_obs = info["final_obs"]
            for i in np.flatnonzero(dones):
                infos[i]["terminal_observation"] = final_obs[i]
                infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        return obs, rewards.astype(np.float32), dones, infos

    def close(self) -> None:
        self.envs.close()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        """The vector env's attribute, once per env asked for (its cars share it)."""
        value = getattr(self.envs, attr_name)
        return [value for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        raise NotImplementedError("SB3VecEnv's envs are one batch world: they share every "
                                  "attribute, set it on .envs")

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs):
        raise NotImplementedError("SB3VecEnv's envs are one batch world: call the method on "
                                  ".envs")

    def env_is_wrapped(self, wrapper_class: type[gymnasium.Wrapper], indices=None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]  # no per-env Gymnasium wrappers


def make_sb3_vec_env(num_envs: int, **env_keys: Any) -> SB3VecEnv:
    """``num_envs`` Sand-v0 cars (``map`` and Sand-v0's env keys) as one SB3 ``VecEnv``."""
    return SB3VecEnv(gymnasium.make_vec("traffic_dqn/Sand-v0", num_envs=num_envs,
                                        vectorization_mode="vector_entry_point",
                                        autoreset_mode=AutoresetMode.SAME_STEP, **env_keys))


__all__ = ["SB3VecEnv", "make_sb3_vec_env"]

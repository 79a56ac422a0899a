"""``Sand-v0`` as a Gymnasium vector env over :class:`~traffic_dqn.sand_env.batch.SandBatch`.

::

    envs = gymnasium.make_vec("traffic_dqn/Sand-v0", num_envs=4096,
                              vectorization_mode="vector_entry_point", map="task2")

It behaves like ``gymnasium.vector.SyncVectorEnv`` over ``num_envs`` Sand-v0 envs (seeds
``seed + i``, the same observations, rewards, flags and ``info`` with its ``_key`` masks, the same
autoreset), only faster; ``tests/worlds/test_sand_vector.py`` checks it against that, step by
step, in each autoreset mode:

* ``NEXT_STEP`` (the default): the step after an episode ends resets those envs (reward 0,
  not terminated, not truncated, ``info`` of the reset);
* ``SAME_STEP``: the step that ends an episode resets at once, returns the reset observation and
  puts the last one in ``info["final_obs"]`` and ``info["final_info"]``;
* ``DISABLED``: the caller resets with ``reset(options={"reset_mask": mask})``.

Keyword arguments are Sand-v0's (``map`` and its config keys), plus ``autoreset_mode``. Reset
options other than ``reset_mask`` are refused: give ``random_start`` / ``random_goals`` as env
keys instead. No rendering: render one Sand-v0 env for pictures.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env.batch import SandBatch


class SandVectorEnv(VectorEnv):
    """``num_envs`` Sand-v0 cars as one Gymnasium ``VectorEnv``; see the module docstring."""

    def __init__(self, num_envs: int, map: Any = "task1",  # noqa: A002 - Sand-v0's keyword
                 autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
                 **config: Any) -> None:
        try:
            self.autoreset_mode = AutoresetMode(autoreset_mode)
        except ValueError:
            raise ConfigError(f"autoreset_mode {autoreset_mode!r} is not one of "
                              f"{[mode.value for mode in AutoresetMode]}") from None
        self.world = SandBatch(num_envs, map=map, **config)
        self.num_envs = self.world.n_cars
        self.metadata = {"autoreset_mode": self.autoreset_mode, "render_modes": []}
        self.render_mode = None
        self.single_observation_space = self.world.observation_space
        self.single_action_space = self.world.action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        terms = self.world.reward_terms
        # reward_term as Sand-v0 names it, by the world's index (-1, at reset, is the last: "")
        self._term_names = np.array([*terms, ""], dtype=object)
        # float64 rewards, as Sand-v0 returns Python floats (0.1, not float32(0.1))
        d = self.world.driving
        self._term_rewards = np.array([getattr(d, f"reward_{term}") for term in terms] + [0.0],
                                      dtype=np.float64)
        self._finished = np.zeros(self.num_envs, dtype=bool)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        if options:
            raise ConfigError(
                f"unknown reset option(s) {sorted(options)}; the vector env takes only "
                "'reset_mask': give random_start / random_goals as env keys instead"
            )
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)):
            raise ValueError(f"seed must be an int (env i gets seed + i) or None, got {seed!r}")
        if mask is not None:
            mask = np.asarray(mask)
            if not len(self.world.cars(mask, "options['reset_mask']")):
                raise ValueError("options['reset_mask'] resets no env: give at least one True "
                                 "value")
        obs, info = self.world.reset(seed=seed, mask=mask)
        if mask is None:
            self._finished[:] = False
            return obs, self._gym_info(info, np.ones(self.num_envs, dtype=bool))
        self._finished[mask] = False
        return obs, self._gym_info(info, mask)

    def step(self, actions):
        actions = np.asarray(actions)
        finished = self._finished.copy()
        if self.autoreset_mode == AutoresetMode.DISABLED and finished.any():
            raise ValueError(
                f"envs {np.flatnonzero(finished)[:10].tolist()} finished and were not reset: "
                "with autoreset_mode DISABLED, call reset(options={'reset_mask': mask}) first"
            )
        obs, _, terminated, truncated, info = self.world.step(actions)
        term = info["reward_term"]
        everyone = np.ones(self.num_envs, dtype=bool)
        if self.autoreset_mode == AutoresetMode.NEXT_STEP and finished.any():
            # These envs reset instead of stepping: their step above is replaced wholesale.
            obs, info = self.world.reset(mask=finished)
            term = info["reward_term"]  # -1 for those: reward 0, reward_term ""
            terminated, truncated = terminated & ~finished, truncated & ~finished
        done = terminated | truncated
        reward = self._term_rewards[term]
        gym_info = self._gym_info(info, everyone, term)
        if self.autoreset_mode == AutoresetMode.SAME_STEP and done.any():
            final_obs = np.full(self.num_envs, None, dtype=object)
            for i in np.flatnonzero(done):
                final_obs[i] = obs[i].copy()
            final_info = self._gym_info(info, done, term)
            obs, reset_info = self.world.reset(mask=done)
            gym_info = self._gym_info(reset_info, everyone)
            gym_info.update(final_obs=final_obs, _final_obs=done.copy(),
                            final_info=final_info, _final_info=done.copy())
        self._finished = done
        return obs, reward, terminated, truncated, gym_info

    def _gym_info(self, info: dict[str, Any], rows: np.ndarray, term=None) -> dict[str, Any]:
        """SyncVectorEnv's ``info`` from SandBatch's: Sand-v0's values and types, each key with
        its ``_key`` mask, only ``rows`` filled (zeros elsewhere, as SyncVectorEnv leaves them)."""
        term = info["reward_term"] if term is None else term
        everyone = bool(rows.all())

        def masked(values: np.ndarray) -> np.ndarray:
            return values if everyone else np.where(rows, values, np.zeros((), values.dtype))

        names = self._term_names[term]
        gym_info: dict[str, Any] = {
            "reward_term": names if everyone else np.where(rows, names, None),
            "_reward_term": rows.copy(),
        }
        rewards: dict[str, Any] = {}
        for k, name in enumerate(self.world.reward_terms):
            rewards[name] = masked(np.where(term == k, self._term_rewards[k], 0.0))
            rewards[f"_{name}"] = rows.copy()
        gym_info.update(rewards=rewards, _rewards=rows.copy())
        for key, values in info.items():
            if key not in ("reward_term", "rewards", "collision"):  # Sand-v0 has no collision
                gym_info[key], gym_info[f"_{key}"] = masked(values), rows.copy()
        return gym_info

    def render(self):
        return None

    def close_extras(self, **kwargs: Any) -> None:
        self.world.close()


__all__ = ["SandVectorEnv"]

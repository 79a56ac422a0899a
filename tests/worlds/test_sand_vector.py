"""The Gymnasium vector env (``make_vec(..., vectorization_mode="vector_entry_point")``) against
Gymnasium's own ``SyncVectorEnv`` over N Sand-v0 envs: same observations, rewards, flags, info and
autoreset, step by step, in every autoreset mode."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import data_equivalence
from gymnasium.vector import AutoresetMode, VectorEnv

import traffic_dqn  # noqa: F401 - registers traffic_dqn/Sand-v0
from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env.vector import SandVectorEnv

N = 4


def both(mode: AutoresetMode, **config):
    ours = gym.make_vec("traffic_dqn/Sand-v0", num_envs=N, vectorization_mode="vector_entry_point",
                        autoreset_mode=mode, **config)
    sync = gym.make_vec("traffic_dqn/Sand-v0", num_envs=N, vectorization_mode="sync",
                        vector_kwargs={"autoreset_mode": mode}, **config)
    return ours, sync


def assert_same(ours, sync, where):
    assert len(ours) == len(sync)
    for got, want in zip(ours, sync, strict=True):
        # exact=False: info["distance"] may differ in the last bit (math.hypot vs sqrt)
        assert data_equivalence(got, want, exact=False), (where, got, want)
    for got, want in zip(ours[:-1], sync[:-1], strict=True):  # obs, rewards, flags exactly
        assert data_equivalence(got, want, exact=True), where


@pytest.mark.parametrize("mode", list(AutoresetMode))
@pytest.mark.parametrize("map_source", ["task2", "complex"])
def test_drives_like_sync_vector_env_of_sand_v0(mode, map_source):
    ours, sync = both(mode, map=map_source, max_ticks=40, random_start=True, random_goals=True)
    assert isinstance(ours.unwrapped, SandVectorEnv) and isinstance(ours, VectorEnv)
    assert ours.metadata["autoreset_mode"] == mode
    assert ours.observation_space == sync.observation_space
    assert ours.action_space == sync.action_space
    assert ours.single_observation_space == sync.single_observation_space
    assert_same(ours.reset(seed=5), sync.reset(seed=5), "reset")
    rng = np.random.default_rng(5)
    finished = 0
    for tick in range(130):
        actions = rng.integers(0, 3, N)
        got, want = ours.step(actions), sync.step(actions)
        assert_same(got, want, f"tick {tick}")
        assert ours.observation_space.contains(got[0])
        done = got[2] | got[3]
        finished += int(done.sum())
        if mode == AutoresetMode.DISABLED and done.any():
            options = {"reset_mask": done}
            assert_same(ours.reset(options=dict(options)), sync.reset(options=dict(options)),
                        f"masked reset at {tick}")
    assert finished >= 3 * N
    ours.close()
    sync.close()


def test_seeded_resets_are_reproducible_and_options_are_checked():
    envs = gym.make_vec("traffic_dqn/Sand-v0", num_envs=3, vectorization_mode="vector_entry_point",
                        map="task3", random_start=True)
    first, _ = envs.reset(seed=1)
    assert np.array_equal(envs.reset(seed=1)[0], first)
    assert not np.array_equal(envs.reset(seed=2)[0], first)
    with pytest.raises(ConfigError, match="reset_mask"):
        envs.reset(options={"random_start": True})
    with pytest.raises(ValueError, match="reset_mask"):
        envs.reset(options={"reset_mask": np.zeros(3, dtype=bool)})
    with pytest.raises(ConfigError, match="autoreset_mode"):
        SandVectorEnv(2, autoreset_mode="sometimes")
    with pytest.raises(ConfigError, match="road_sped"):
        SandVectorEnv(2, road_sped=6)


def test_disabled_mode_refuses_to_step_a_finished_env():
    envs = SandVectorEnv(2, map="task1", max_ticks=1, autoreset_mode=AutoresetMode.DISABLED)
    envs.reset(seed=0)
    envs.step(np.zeros(2, dtype=np.int64))
    with pytest.raises(ValueError, match="reset_mask"):
        envs.step(np.zeros(2, dtype=np.int64))

"""The PettingZoo view of K egos in one SUMO simulation, checked by PettingZoo's own API test."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

pytest.importorskip(
    "pettingzoo", reason="PettingZoo is the optional extra 'multiagent' (pip install "
    "traffic_dqn[multiagent]); the view is tested where it is installed")

with warnings.catch_warnings():  # pettingzoo.test imports its deprecated old registry
    warnings.simplefilter("ignore", DeprecationWarning)
    from pettingzoo.test import parallel_api_test  # noqa: E402

from traffic_dqn.driving import INFO_KEYS  # noqa: E402
from traffic_dqn.sumo_env.parallel import SumoParallelEnv  # noqa: E402

TRAFFIC = {"vehicles": 20, "warmup_s": 5.0}


def test_pettingzoo_parallel_api_test_passes():
    env = SumoParallelEnv(4, random_start=True, max_ticks=40, end_on_collision=True, **TRAFFIC)
    try:
        parallel_api_test(env, num_cycles=60)
    finally:
        env.close()


def test_agents_see_what_the_batch_sees_and_leave_when_done():
    env = SumoParallelEnv(3, random_start=True, max_ticks=5, **TRAFFIC)
    try:
        obs, infos = env.reset(seed=0)
        assert env.agents == env.possible_agents == ["ego0", "ego1", "ego2"]
        assert set(infos["ego1"]) == set(INFO_KEYS) | {"collision", "collisions", "speed"}
        assert infos["ego1"]["reward_term"] == ""
        batch_obs = env.batch._obs
        assert all(np.array_equal(obs[a], batch_obs[i]) for i, a in enumerate(env.agents))
        for _ in range(5):
            obs, rewards, terminations, truncations, infos = env.step(dict.fromkeys(env.agents, 1))
        assert rewards["ego2"] == infos["ego2"]["rewards"][infos["ego2"]["reward_term"]]
        assert all(truncations.values()) and not any(terminations.values())
        assert env.agents == []
        env.reset(seed=1)
        with pytest.raises(KeyError, match=r"no action for the live agent\(s\) \['ego1', 'ego2'\]"):
            env.step({"ego0": 0})
        with pytest.raises(KeyError, match="unknown agent"):
            env.step({"ego0": 0, "ego1": 0, "ego2": 0, "car7": 1})
    finally:
        env.close()

"""traffic_dqn.sand_env.sb3: our vector env as a Stable-Baselines3 VecEnv (bench/peers.py --vec).

Skipped without SB3 (the extra 'peers'; setup.sh installs it, so CI runs these)."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
import torch
from gymnasium.vector import AutoresetMode

pytest.importorskip("stable_baselines3",
                    reason="Stable-Baselines3 is the optional extra 'peers'")

from traffic_dqn.sand_env.sb3 import SB3VecEnv, make_sb3_vec_env  # noqa: E402

SAND = {"map": "task1", "max_ticks": 7, "random_start": True}


def sand_vector(num_envs: int) -> gymnasium.vector.VectorEnv:
    return gymnasium.make_vec("traffic_dqn/Sand-v0", num_envs=num_envs,
                              vectorization_mode="vector_entry_point",
                              autoreset_mode=AutoresetMode.SAME_STEP, **SAND)


def step_beside(adapted: SB3VecEnv, twin: gymnasium.vector.VectorEnv, ticks: int,
                seed: int) -> tuple[int, int]:
    """Step the adapter and the vector env it wraps alike; check each step; return how many
    episodes ended cut off by the time limit, and how many terminated."""
    adapted.seed(seed)
    obs = adapted.reset()
    twin_obs, _ = twin.reset(seed=seed)
    np.testing.assert_array_equal(obs, twin_obs)
    rng = np.random.default_rng(seed)
    cut_off = terminated_episodes = 0
    for _ in range(ticks):
        actions = rng.integers(0, adapted.action_space.n, adapted.num_envs)
        obs, rewards, dones, infos = adapted.step(actions)
        twin_obs, twin_rewards, terminated, truncated, twin_info = twin.step(actions)
        np.testing.assert_array_equal(obs, twin_obs)  # finished envs: already reset
        np.testing.assert_allclose(rewards, twin_rewards, rtol=1e-6)
        np.testing.assert_array_equal(dones, terminated | truncated)
        assert len(infos) == adapted.num_envs
        for i, info in enumerate(infos):
            if not dones[i]:
                assert info == {}
                continue
            np.testing.assert_array_equal(info["terminal_observation"],
                                          twin_info["final_obs"][i])
            assert not np.array_equal(info["terminal_observation"], obs[i])
            assert info["TimeLimit.truncated"] == bool(truncated[i] and not terminated[i])
            cut_off += info["TimeLimit.truncated"]
            terminated_episodes += bool(terminated[i])
    return cut_off, terminated_episodes


def test_the_adapter_steps_and_resets_as_the_sand_vector_env_it_wraps():
    adapted, twin = make_sb3_vec_env(6, **SAND), sand_vector(6)
    try:
        cut_off, terminated = step_beside(adapted, twin, ticks=16, seed=11)
    finally:
        adapted.close()
        twin.close()
    assert (cut_off, terminated) == (12, 0)  # 6 cars, 7-tick episodes: ends at ticks 7 and 14


def test_a_terminated_episode_is_not_marked_cut_off():
    # CartPole ends both ways (the pole falls: terminated; 20 ticks: truncated); Sand-v0 never
    # terminates, so this is where a termination goes through the adapter
    def cartpole():
        return gymnasium.make_vec("CartPole-v1", num_envs=8, vectorization_mode="sync",
                                  vector_kwargs={"autoreset_mode": AutoresetMode.SAME_STEP},
                                  max_episode_steps=20)

    adapted, twin = SB3VecEnv(cartpole()), cartpole()
    try:
        cut_off, terminated = step_beside(adapted, twin, ticks=60, seed=3)
    finally:
        adapted.close()
        twin.close()
    assert cut_off > 0 and terminated > 0


def test_a_vector_env_that_resets_on_the_next_step_is_refused():
    envs = gymnasium.make_vec("traffic_dqn/Sand-v0", num_envs=2,
                              vectorization_mode="vector_entry_point", map="task1")
    with pytest.raises(ValueError, match="autoreset_mode='SameStep'"):
        SB3VecEnv(envs)
    envs.close()


@pytest.mark.slow
def test_sb3_dqn_learns_on_every_car_of_the_vector_env():
    from stable_baselines3 import DQN

    torch.set_num_threads(1)
    cars, vector_steps = 16, 30
    envs = make_sb3_vec_env(cars, **SAND)
    model = DQN("MlpPolicy", envs, learning_rate=1e-2, buffer_size=10_000, learning_starts=64,
                batch_size=64, gamma=0.9, train_freq=1, gradient_steps=2,
                target_update_interval=cars * 4, policy_kwargs={"net_arch": [30]}, seed=5,
                device="cpu")
    probe = torch.as_tensor(envs.reset())
    with torch.no_grad():
        before = model.q_net(probe).clone()
    model.learn(total_timesteps=cars * vector_steps)
    envs.close()

    assert model.num_timesteps == cars * vector_steps
    memory = model.replay_buffer
    assert memory.pos == vector_steps and memory.n_envs == cars
    seen = memory.observations[:vector_steps].reshape(-1, probe.shape[1])
    assert len(np.unique(seen, axis=0)) == cars * vector_steps  # every car's every tick
    # 7-tick episodes: the 7th tick of each is remembered as cut off, its next observation the
    # last one of the episode, and the next tick starts a new one elsewhere
    ends = [t for t in range(vector_steps) if memory.dones[t].any()]
    assert ends == [6, 13, 20, 27]
    for t in range(vector_steps - 1):
        ended = t in ends
        assert memory.dones[t].all() == ended and memory.timeouts[t].all() == ended
        continues = np.array_equal(memory.next_observations[t], memory.observations[t + 1])
        assert continues != ended
    assert model._n_updates > 0
    with torch.no_grad():
        after = model.q_net(probe)
    assert not torch.allclose(before, after)

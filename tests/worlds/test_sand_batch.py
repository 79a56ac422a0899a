"""SandBatch (N cars stepped with arrays) against N scalar Sand-v0 envs, step by step.

Both are driven with the same seeds (car i: seed + i) and the same random actions, through resets
(``reset(mask=...)`` on the batch, ``reset()`` on the scalar env), goal flips, borders, sand and
truncation. Compared bit for bit: observations, positions, headings, rewards, reward terms and
every discrete fact; ``distance`` to 1e-15 (CPython's ``math.hypot`` has its own algorithm, the
batch takes sqrt(dx**2 + dy**2): they differ in the last bit about once in 6 calls).
"""

from __future__ import annotations

import numpy as np
import pytest

from traffic_dqn.config import ConfigError
from traffic_dqn.driving import INFO_KEYS, REWARD_TERMS
from traffic_dqn.sand_env.batch import SandBatch
from traffic_dqn.sand_env.env import SandEnv
from traffic_dqn.sand_env.maps import MapError

EXACT_KEYS = ("x", "y", "heading", "goal_x", "goal_y", "tick", "goals_reached", "on_obstacle",
              "at_border", "goal_reached")


def assert_same_car(i, obs, info, scalar_obs, scalar_info, at):
    where = f"car {i} at {at}"
    assert np.array_equal(obs[i], scalar_obs), where
    for key in EXACT_KEYS:
        assert info[key][i] == scalar_info[key], (where, key)
    assert info["distance"][i] == pytest.approx(scalar_info["distance"], rel=1e-15), where
    term = info["reward_term"][i]
    assert (REWARD_TERMS[term] if term >= 0 else "") == scalar_info["reward_term"], where
    for name, value in scalar_info["rewards"].items():
        assert info["rewards"][name][i] == np.float32(value), (where, name)
    assert not info["collision"][i]


def drive_side_by_side(map_source, n_cars=5, ticks=400, seed=3, **config):
    """Drive both ways; returns how many goal flips, border ticks, sand ticks and resets it saw."""
    batch = SandBatch(n_cars, map=map_source, **config)
    scalars = [SandEnv(map=map_source, **config) for _ in range(n_cars)]
    obs, info = batch.reset(seed=seed)
    for i, env in enumerate(scalars):
        assert_same_car(i, obs, info, *env.reset(seed=seed + i), at="reset")
    rng = np.random.default_rng(seed)
    seen = dict.fromkeys(("goal_reached", "at_border", "on_obstacle", "resets"), 0)
    for tick in range(ticks):
        actions = rng.choice(3, size=n_cars, p=[0.6, 0.2, 0.2])
        obs, reward, terminated, truncated, info = batch.step(actions)
        assert obs.dtype == np.float32 and obs.shape == (n_cars, 5)
        assert reward.dtype == np.float32 and truncated.dtype == bool
        for i, env in enumerate(scalars):
            s_obs, s_reward, s_term, s_trunc, s_info = env.step(int(actions[i]))
            assert_same_car(i, obs, info, s_obs, s_info, at=f"tick {tick}")
            assert reward[i] == np.float32(s_reward)
            assert (terminated[i], truncated[i]) == (s_term, s_trunc)
        for key in ("goal_reached", "at_border", "on_obstacle"):
            seen[key] += int(info[key].sum())
        done = terminated | truncated
        if done.any():
            seen["resets"] += int(done.sum())
            before = obs.copy()
            obs, info = batch.reset(mask=done)
            assert np.array_equal(obs[~done], before[~done])  # the others keep their values
            for i in np.flatnonzero(done):
                assert_same_car(i, obs, info, *scalars[i].reset(), at=f"reset after {tick}")
    return seen


@pytest.mark.parametrize("map_source", ["task1", "task2", "task3", "complex"])
def test_batch_matches_scalar_envs_random_starts_and_goals(map_source):
    seen = drive_side_by_side(map_source, max_ticks=120, random_start=True, random_goals=True)
    assert seen["resets"] >= 10 and seen["at_border"] > 0
    if map_source != "task1":
        assert seen["on_obstacle"] > 0


@pytest.mark.parametrize("map_source", ["task1", "task3"])
def test_batch_matches_scalar_envs_from_the_centre(map_source):
    seen = drive_side_by_side(map_source, ticks=500, max_ticks=250)
    assert seen["resets"] == 10 and seen["goal_reached"] > 0


def test_batch_matches_scalar_envs_from_a_given_start_off_the_road():
    """start=(x, y, heading) near a corner: border clamps and sand from the first tick."""
    seen = drive_side_by_side("complex", ticks=300, max_ticks=100, start=(5.0, 7.5, 225.0))
    assert seen["at_border"] > 0 and seen["resets"] == 15


def test_batch_matches_scalar_envs_with_many_cars():
    """Enough cars with headings of their own that they share (and fight over) cached rows."""
    drive_side_by_side("task3", n_cars=300, ticks=25, max_ticks=10, random_start=True)


def test_batch_matches_scalar_envs_on_random_maps():
    seen = drive_side_by_side("random", n_cars=4, ticks=200, max_ticks=60, random_maps=3,
                              random_start=True)
    assert seen["resets"] >= 8


def test_batch_matches_scalar_envs_with_other_driving_numbers():
    """Config keys reach both the same way: an odd sensor window, other turns and speeds."""
    drive_side_by_side("task3", ticks=250, max_ticks=0, sensor_window=15, turn_degrees=15.0,
                       road_speed=9.0, sensor_angles=(10.0, 45.0, -45.0), random_start=True)


def test_seed_none_continues_each_cars_own_rng():
    batch = SandBatch(3, map="task2", random_start=True)
    first, _ = batch.reset(seed=7)
    again, _ = batch.reset()
    scalar = SandEnv(map="task2", random_start=True)
    scalar.reset(seed=8)
    assert np.array_equal(again[1, :3], scalar.reset()[0][:3])
    assert not np.array_equal(first, again)


def test_info_has_every_documented_key_as_arrays():
    batch = SandBatch(4, map="task1", max_ticks=3)
    _, info = batch.reset(seed=0)
    assert set(info) == set(INFO_KEYS) | {"collision"}
    assert (info["reward_term"] == -1).all() and info["reward_term"].dtype == np.int64
    _, reward, _, truncated, info = batch.step(np.zeros(4, dtype=np.int64))
    assert set(info["rewards"]) == set(REWARD_TERMS)
    for key in INFO_KEYS:
        if key != "rewards":
            assert info[key].shape == (4,), key
    assert np.array_equal(sum(info["rewards"].values()), reward)
    for _ in range(2):
        *_, truncated, _ = batch.step(np.zeros(4, dtype=np.int64))
    assert truncated.all()
    # no auto-reset: a finished car keeps going until reset(mask=...)
    *_, info = batch.step(np.zeros(4, dtype=np.int64))
    assert (info["tick"] == 4).all()


def test_contract_members():
    batch = SandBatch(2, map="task1")
    assert batch.n_cars == 2 and batch.seconds_per_tick == pytest.approx(1 / 60)
    assert batch.observation_space.shape == (5,) and batch.action_space.n == 3
    batch.close()


def test_bad_input_is_refused_with_sand_v0s_errors():
    with pytest.raises(ConfigError, match="road_sped"):
        SandBatch(2, map="task1", road_sped=6)
    with pytest.raises(MapError, match="not found"):
        SandBatch(2, map="nowhere.png")
    with pytest.raises(ConfigError, match="n_cars"):
        SandBatch(0)
    with pytest.raises(ConfigError, match="render"):
        SandBatch(2, render_mode="human")
    batch = SandBatch(2)
    batch.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        batch.step(np.array([0, 3]))
    with pytest.raises(ValueError, match="shape"):
        batch.step(np.array([0, 1, 2]))
    with pytest.raises(ValueError, match="mask"):
        batch.reset(mask=np.array([1, 0]))


@pytest.mark.parametrize("map_source", ["task2", "task3"])
def test_batch_matches_scalar_envs_with_road_progress(map_source):
    seen = drive_side_by_side(map_source, ticks=300, max_ticks=100, random_start=True,
                              progress="road")
    assert seen["resets"] >= 10 and seen["on_obstacle"] > 0


@pytest.mark.parametrize("map_source", ["task3", "complex"])
def test_batch_matches_scalar_envs_heading_for_the_route(map_source):
    seen = drive_side_by_side(map_source, ticks=300, max_ticks=100, random_start=True,
                              heading_to="route", progress="road", route_lookahead=25)
    assert seen["resets"] >= 10 and seen["on_obstacle"] > 0


def test_batch_matches_scalar_envs_on_random_maps_by_the_road():
    """Each generated map's road tables, computed the first time a car draws it, in both."""
    seen = drive_side_by_side("random", n_cars=4, ticks=150, max_ticks=50, random_maps=3,
                              random_start=True, progress="road", heading_to="route")
    assert seen["resets"] >= 8

"""Every backend's batch world held to the one contract of :mod:`traffic_dqn.batch_world`: its
docstring table against the code, then each world's members, arrays, ``info``, resets and
errors against the table (sand, SUMO, highway-env, and N scalar Sand-v0 envs in turn)."""

from __future__ import annotations

import inspect
import re

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

from tests.helpers import table
from traffic_dqn import batch_world
from traffic_dqn.batch_world import INFO_DTYPES, BatchWorld, GymBatch
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import INFO_KEYS

N_CARS = 3
CONTRACT = {part: (dtype, shape) for part, dtype, shape, _ in
            table(batch_world.__doc__, "part", "dtype", "shape", "meaning")}
MEMBERS = [part for part, (dtype, _) in CONTRACT.items() if not dtype]
ARRAYS = {part: spec for part, spec in CONTRACT.items() if spec[0]}


def make_sand(n_cars):
    from traffic_dqn.sand_env.batch import SandBatch

    return SandBatch(n_cars, map="task2", max_ticks=3, random_start=True)


def make_sumo(n_cars):
    from traffic_dqn.sumo_env.multi import SumoBatch

    return SumoBatch(n_cars, "grid", random_start=True, vehicles=10, warmup_s=2.0, max_ticks=3)


def make_highway(n_cars):
    pytest.importorskip("highway_env", reason="highway-env is the optional extra 'highway'")
    return GymBatch(lambda: gym.make("traffic_dqn/Highway-v0", scenario="highway", max_ticks=3),
                    n_cars)


def make_gym_sand(n_cars):
    return GymBatch(lambda: gym.make("traffic_dqn/Sand-v0", map="task2", max_ticks=3,
                                     random_start=True), n_cars)


@pytest.fixture(params=[make_sand, make_sumo, make_highway, make_gym_sand],
                ids=["sand", "sumo", "highway", "gym-sand"])
def make_world(request):
    """``make_world(n_cars)`` -> the backend's batch world, closed after the test (libsumo runs
    one simulation per process)."""
    opened = []

    def make(n_cars=N_CARS):
        world = request.param(n_cars)
        opened.append(world)
        return world

    yield make
    for world in opened:
        world.close()


def shape_of(cell: str, n_cars: int) -> tuple[int, ...]:
    """A shape cell of the table, ``(n_cars, 5)``, with the number of cars put in."""
    return tuple(n_cars if size.strip() == "n_cars" else int(size)
                 for size in cell.strip("()").split(",") if size.strip())


def assert_as_the_table_says(world: BatchWorld, **returned) -> None:
    """Each returned array (``observation=...``, ``info=...``) has its row's dtype and shape."""
    info = returned.pop("info")
    for part, value in {**returned, **{f"info.{key}": info[key] for key in INFO_DTYPES}}.items():
        dtype, shape = ARRAYS[part]
        arrays = value.values() if part == "info.rewards" else [value]
        for array in arrays:
            assert isinstance(array, np.ndarray), part
            assert (array.dtype.name, array.shape) == (dtype, shape_of(shape, world.n_cars)), part
    assert list(info["rewards"]) == list(world.reward_terms)


# --- the table is the code -------------------------------------------------------------------
def test_the_table_lists_every_member_and_info_key_with_the_dtypes_of_the_code():
    assert set(MEMBERS) == {"n_cars", "observation_space", "action_space", "seconds_per_tick",
                            "metres_per_cell", "reward_terms", "reset(seed, mask)",
                            "step(actions)"}
    declared = set(BatchWorld.__annotations__) - {"metadata", "renders"}
    assert {m for m in MEMBERS if "(" not in m} == declared
    for method in (m for m in MEMBERS if "(" in m):
        name, args = re.fullmatch(r"(\w+)\((.*)\)", method).groups()
        assert list(inspect.signature(getattr(BatchWorld, name)).parameters)[1:] == \
            args.split(", ")
    info = {part.removeprefix("info."): dtype for part, (dtype, _) in ARRAYS.items()
            if part.startswith("info.")}
    assert info == {key: np.dtype(dtype).name for key, dtype in INFO_DTYPES.items()}
    assert list(info) == [*INFO_KEYS, "collision"]
    (mode,) = re.findall(r'metadata\["autoreset_mode"\] = AutoresetMode\.(\w+)',
                         batch_world.__doc__)
    assert BatchWorld.metadata["autoreset_mode"] == AutoresetMode[mode] == AutoresetMode.DISABLED


# --- every backend's world keeps it ----------------------------------------------------------
def test_members_and_every_return_are_as_the_table_says(make_world):
    world = make_world()
    assert isinstance(world, BatchWorld) and world.n_cars == N_CARS
    assert world.metadata["autoreset_mode"] == AutoresetMode.DISABLED
    assert world.observation_space == gym.spaces.Box(-1.0, 1.0, (5,), dtype=np.float32)
    assert world.action_space == gym.spaces.Discrete(3)
    assert isinstance(world.seconds_per_tick, float) and world.seconds_per_tick > 0
    assert world.metres_per_cell is None or world.metres_per_cell > 0
    assert isinstance(world.reward_terms, tuple) and "closer" in world.reward_terms

    observation, info = world.reset(seed=0)
    assert_as_the_table_says(world, observation=observation, info=info)
    assert (info["reward_term"] == -1).all() and (info["tick"] == 0).all()
    assert not any(rewards.any() for rewards in info["rewards"].values())
    for tick in range(1, 4):
        observation, reward, terminated, truncated, info = world.step(np.array([0, 1, 2]))
        assert_as_the_table_says(world, observation=observation, reward=reward,
                                 terminated=terminated, truncated=truncated, info=info)
        assert all(world.observation_space.contains(row) for row in observation)
        assert (info["tick"] == tick).all()
        assert ((0 <= info["reward_term"]) & (info["reward_term"] < len(world.reward_terms))).all()
        for i, term in enumerate(info["reward_term"]):
            assert info["rewards"][world.reward_terms[term]][i] == reward[i]
        assert np.array_equal(sum(info["rewards"].values()), reward)  # one term fires a car
    assert truncated.all()  # max_ticks = 3
    # no autoreset: the finished cars keep their state and drive on
    *_, truncated, info = world.step(np.zeros(N_CARS, dtype=np.int64))
    assert (info["tick"] == 4).all() and truncated.all()


def test_a_masked_reset_resets_only_those_cars(make_world):
    world = make_world()
    world.reset(seed=0)
    for _ in range(2):
        before, *_, before_info = world.step(np.array([1, 2, 0]))
    observation, info = world.reset(seed=5, mask=np.array([False, True, False]))
    assert (info["tick"] == [2, 0, 2]).all()
    assert (info["reward_term"][1] == -1) and (info["reward_term"][[0, 2]] >= 0).all()
    assert np.array_equal(observation[[0, 2]], before[[0, 2]])
    for key in ("x", "y", "heading", "distance", "reward_term"):
        assert np.array_equal(info[key][[0, 2]], before_info[key][[0, 2]]), key
    again, info = world.reset(mask=np.zeros(N_CARS, dtype=bool))  # resets no car
    assert np.array_equal(again, observation) and (info["tick"] == [2, 0, 2]).all()
    *_, info = world.step(np.zeros(N_CARS, dtype=np.int64))
    assert (info["tick"] == [3, 1, 3]).all()


def test_bad_counts_masks_and_actions_are_one_clear_error_that_moves_nothing(make_world):
    for n_cars in (0, 2.5, True):
        with pytest.raises(ConfigError, match="n_cars must be a whole number"):
            make_world(n_cars)
    world = make_world()
    world.reset(seed=0)
    for mask in (np.array([1, 0, 0]), np.zeros(2, dtype=bool), np.ones((1, 3), dtype=bool)):
        with pytest.raises(ValueError, match=r"^mask must be a bool array of shape \(3,\), got"):
            world.reset(mask=mask)
    for actions in (np.zeros(2, dtype=np.int64), np.zeros(3), np.array([True, False, True])):
        with pytest.raises(ValueError, match=r"^actions must be an integer array of shape \(3,\)"):
            world.step(actions)
    for actions, wrong in (([0, 1, 3], [3]), ([0, -1, 7], [-1, 7])):
        with pytest.raises(ValueError, match=re.escape(f"actions must be from 0 to 2 (0 "
                                                       f"straight, 1 left, 2 right), got {wrong}")):
            world.step(np.array(actions))
    *_, info = world.step(np.zeros(N_CARS, dtype=np.int64))
    assert (info["tick"] == 1).all()

"""The task's contract, written once in :mod:`traffic_dqn.driving` and a table of differences in
each backend's module docstring, checked against every backend's spaces, reward terms and info."""

from __future__ import annotations

import re

import gymnasium as gym
import numpy as np
import pytest

from tests.helpers import doc_tables, table
from traffic_dqn import driving
from traffic_dqn.driving import INFO_KEYS, REWARD_TERMS, TRAFFIC_REWARD_TERMS, DrivingConfig

SHARED = driving.__doc__
OBSERVATION_ROWS = table(SHARED, "index", "name", "meaning")
ACTION_ROWS = table(SHARED, "index", "name", "effect on the heading (after moving)")
REWARD_ROWS = table(SHARED, "term")


def make_sand():
    from traffic_dqn.sand_env.env import SandEnv

    return SandEnv(map="task2")


def make_sumo():
    from traffic_dqn.sumo_env.env import SumoEnv

    return SumoEnv("grid", vehicles=20, warmup_s=5.0)


def make_highway():
    from traffic_dqn.highway.env import HighwayEnv

    return HighwayEnv("highway")


@pytest.fixture(params=[make_sand, make_sumo, make_highway], ids=["sand", "sumo", "highway"])
def backend(request):
    env = request.param()
    env.reset(seed=0)
    infos = [env.step(tick % 3)[-1] for tick in range(5)]
    yield env, infos
    env.close()


def test_the_shared_tables_are_the_spaces_and_rewards_of_every_backend(backend):
    env, _ = backend
    (low, high, size, dtype), = re.findall(
        r"Observation, ``Box\((-?\d+), (-?\d+), \((\d+),\), (\w+)\)``", SHARED)
    assert env.observation_space == gym.spaces.Box(int(low), int(high), (int(size),),
                                                   dtype=np.dtype(dtype))
    assert [int(i) for i, *_ in OBSERVATION_ROWS] == list(range(int(size)))
    assert [name for _, name, _ in OBSERVATION_ROWS] == ["front", "left", "right", "o", "-o"]
    for (*_, meaning), angle in zip(OBSERVATION_ROWS, env.driving.sensor_angles, strict=False):
        assert f"heading {'-' if angle < 0 else '+'} {abs(angle):.0f} deg" in meaning

    (n_actions,) = re.findall(r"Action, ``Discrete\((\d+)\)``", SHARED)
    assert env.action_space == gym.spaces.Discrete(int(n_actions))
    assert [int(i) for i, *_ in ACTION_ROWS] == list(range(int(n_actions)))
    turns = [re.match(r"([+-]) (\d+) deg", effect).groups() for *_, effect in ACTION_ROWS]
    assert tuple(float(sign + degrees) for sign, degrees in turns) == env._rotations

    assert tuple(term for term, *_ in REWARD_ROWS) == REWARD_TERMS
    shared = {term: float(value) for term, _, value in REWARD_ROWS}
    defaults = DrivingConfig()
    assert shared == {t: getattr(defaults, f"reward_{t}") for t in REWARD_TERMS}
    # a backend with traffic adds collision, at the obstacle's reward unless told otherwise
    own = {"collision": shared["obstacle"]} if type(env).reports_collisions else {}
    assert env._term_rewards == {**shared, **own}
    assert type(env).reward_terms == (TRAFFIC_REWARD_TERMS if own else REWARD_TERMS)


def test_each_backend_documents_only_its_differences_and_all_of_its_extra_info(backend):
    env, infos = backend
    doc = __import__(type(env).__module__, fromlist=["_"]).__doc__
    assert not any(header[:2] == ["index", "name"] for header, _ in doc_tables(doc)), \
        "the shared observation and action tables belong in traffic_dqn.driving"
    differences = table(doc, "part")
    documented_info, documented_terms = set(), set()
    for part, meaning in differences:
        assert meaning, part
        kind = re.fullmatch(r"(observation|action)\[(\d+)\]|reward\.(\w+)|info\.(\w+)"
                            r"|termination|truncation", part)
        assert kind, f"{part!r} is not a part of the contract"
        if kind.group(1) == "observation":
            assert int(kind.group(2)) < env.observation_space.shape[0]
        elif kind.group(1) == "action":
            assert int(kind.group(2)) < env.action_space.n
        elif kind.group(3):
            assert kind.group(3) in type(env).reward_terms
            documented_terms.add(kind.group(3))
        elif kind.group(4):
            documented_info.add(kind.group(4))
    assert set(type(env).reward_terms) - set(REWARD_TERMS) <= documented_terms, \
        "a backend's own reward terms belong in its table"
    for info in infos:
        assert set(info) - set(INFO_KEYS) == documented_info
        assert set(INFO_KEYS) <= set(info)


def test_a_table_parser_that_sees_continuations():
    doc = "x\n\n===  ====\na    b\n===  ====\n1    one\n     more\n2    two\n===  ====\n"
    assert doc_tables(doc) == [(["a", "b"], [["1", "one more"], ["2", "two"]])]

"""Generated maps (``map = "random"`` and ``"random:<index>"``): painted like the paper's maps,
reproducible, and always drivable from the centre to both goals."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import road_component
from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env.env import SandEnv
from traffic_dqn.sand_env.maps import BRUSH, MapError, load_map
from traffic_dqn.sand_env.random_maps import CLEAR_GOAL, random_map

W, H = 800, 600
CENTRE, GOAL_A, GOAL_B = (400, 300), (10, H - 10), (W - 10, 10)


@pytest.mark.parametrize("index", range(6))
def test_random_map_is_strokes_with_goals_and_centre_joined_by_road(index):
    sand = random_map(index)
    assert sand.shape == (W, H) and sand.dtype == np.uint8
    assert 0.02 < sand.mean() < 0.3  # a few strokes, not an empty or a filled map
    reached = road_component(sand, CENTRE)
    assert reached[GOAL_A] and reached[GOAL_B]
    xs, ys = np.nonzero(sand)
    for goal in (GOAL_A, GOAL_B):  # the flip radius is road all round the default goals
        assert np.hypot(xs - goal[0], ys - goal[1]).min() > CLEAR_GOAL - 1
    # strokes are the 20-cell brush: every sand cell lies in a full 20 x 20 square of sand
    # unless a clear disk or the border cut it (checked away from both)
    x, y = xs[len(xs) // 2], ys[len(ys) // 2]
    assert sand[max(x - BRUSH, 0) : x + BRUSH, max(y - BRUSH, 0) : y + BRUSH].sum() >= BRUSH * 10


def test_random_maps_are_reproducible_and_differ():
    assert np.array_equal(random_map(3), random_map(3))
    assert not np.array_equal(random_map(3), random_map(4))
    assert np.array_equal(load_map("random:3"), random_map(3))
    assert load_map("random:3", 400, 300).shape == (400, 300)
    with pytest.raises(MapError, match="random:<index>"):
        load_map("random:three")
    with pytest.raises(ValueError, match="index"):
        random_map(-1)


def test_sand_v0_random_map_draws_a_map_per_episode_from_the_seed():
    env = SandEnv(map="random", random_maps=5, max_ticks=0)
    maps = []
    for seed in (0, 1, 2, 3, 0):
        env.reset(seed=seed)
        maps.append(env.sand.copy())
        assert any(np.array_equal(env.sand, random_map(k)) for k in range(5))
    assert np.array_equal(maps[0], maps[4])
    assert len({m.tobytes() for m in maps}) >= 2
    with pytest.raises(ConfigError, match="random_maps"):
        SandEnv(map="random", random_maps=0)

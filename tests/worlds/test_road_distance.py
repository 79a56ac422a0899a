"""The road distance field behind ``progress = "road"`` and what it changes in Sand-v0's reward."""

from __future__ import annotations

import math

import numpy as np
import pytest

from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env.env import SandEnv
from traffic_dqn.sand_env.road_distance import road_distance, waypoints


def octile(dx: float, dy: float) -> float:
    dx, dy = abs(dx), abs(dy)
    return max(dx, dy) + (math.sqrt(2) - 1) * min(dx, dy)


def test_open_map_is_the_octile_distance_to_the_goal_cell():
    field = road_distance(np.zeros((64, 48), np.uint8), goal=(10.5, 20.5), flip_distance=0.5,
                          sand_cost=6.0)
    assert field[10, 20] == 0.0
    for x, y in ((0, 0), (63, 47), (40, 20), (10, 47), (30, 5)):
        assert field[x, y] == pytest.approx(octile(x - 10, y - 20))


def test_the_goal_disc_is_the_source():
    field = road_distance(np.zeros((100, 100), np.uint8), goal=(50, 50), flip_distance=10.0,
                          sand_cost=6.0)
    centres = np.hypot(np.arange(100)[:, None] + 0.5 - 50, np.arange(100)[None, :] + 0.5 - 50)
    assert (field[centres < 10] == 0).all() and (field[centres >= 10.8] > 0).all()


def test_a_wall_is_gone_round_and_sand_costs_its_factor():
    sand = np.zeros((60, 60), np.uint8)
    sand[30, :50] = 1  # a wall at x = 30 with a gap at the top (y >= 50)
    field = road_distance(sand, goal=(45.5, 10.5), flip_distance=0.5, sand_cost=100.0, keep_off=0)
    # from (15, 10) the way leads up through the gap and back down: far longer than straight
    assert field[15, 10] == pytest.approx(octile(15 - 30, 10 - 50) + octile(30 - 45, 50 - 10))
    cheap = road_distance(sand, goal=(45.5, 10.5), flip_distance=0.5, sand_cost=2.0, keep_off=0)
    assert cheap[15, 10] == pytest.approx(30 + 1)  # straight through: one sand cell costs 2


@pytest.mark.parametrize("map_name", ["task1", "task3"])
def test_task3s_strokes_make_detours_and_the_empty_map_none(map_name):
    """Road distance against the straight line to goal A's disc: on the empty map within the
    octile metric's 8.3 %, on task3 some road cells lie 200 cells of detour away."""
    env = SandEnv(map=map_name, progress="road")
    road_a = env.road.fields[0]
    (gx, gy), reach = env.goal_a, env.driving.flip_distance
    x = np.arange(env.world_width)[:, None] + 0.5
    y = np.arange(env.world_height)[None, :] + 0.5
    straight = np.maximum(np.hypot(x - gx, y - gy) - reach, 0.0)
    detour = np.where(env.sand == 0, road_a - 1.0824 * straight, -np.inf).max()
    assert detour > 200 if map_name == "task3" else detour < 2.0
    env.close()


def test_each_goal_has_its_field_and_the_reward_follows_it():
    """Sand-v0's terms recomputed from the fields: `closer` exactly when the road distance to the
    goal the car drove to this tick shrank (at the moved position, before the border clamp)."""
    env = SandEnv(map="task2", progress="road", random_start=True, max_ticks=0)
    straight = SandEnv(map="task2", random_start=True, max_ticks=0)
    assert [f.shape for f in env.road.fields] == [(800, 600), (800, 600)]
    _, info = env.reset(seed=4)
    straight.reset(seed=4)
    rng = np.random.default_rng(0)
    last, differ = 0.0, 0
    for _ in range(3000):
        goal = 0 if (info["goal_x"], info["goal_y"]) == env.goal_a else 1
        action = int(rng.choice(3, p=[0.8, 0.1, 0.1]))
        _, _, _, _, info = env.step(action)
        _, _, _, _, info_straight = straight.step(action)
        assert info["x"] == info_straight["x"] and info["distance"] == info_straight["distance"]
        differ += info["reward_term"] != info_straight["reward_term"]
        if info["at_border"]:
            last = None  # the moved position is not the clamped one the info shows
            continue
        progress = env.road.fields[goal][int(info["x"]), int(info["y"])]
        if last is not None and not info["on_obstacle"]:
            assert info["reward_term"] == ("closer" if progress < last else "away")
        last = progress
    assert differ > 0  # the corridor bends: the straight line and the road disagree


def test_waypoints_lead_down_the_way_round():
    sand = np.zeros((60, 60), np.uint8)
    sand[30, :50] = 1  # the wall of the test above, its gap at the top
    field = road_distance(sand, goal=(45.5, 10.5), flip_distance=0.5, sand_cost=100.0, keep_off=0)
    ahead = waypoints(field, 8).reshape(60, 60)
    x, y = divmod(int(ahead[15, 10]), 60)
    assert y == 18 and 15 <= x <= 23  # up along the wall, towards the gap (steps of 1 cell)
    assert field[15, 10] - field[x, y] == pytest.approx(octile(x - 15, y - 10))  # on the way
    x, y = divmod(int(ahead[40, 10]), 60)  # past the wall: straight at the goal
    assert (x, y) == (45, 10)
    assert divmod(int(ahead[45, 10]), 60) == (45, 10)  # the goal's cell leads nowhere


def test_the_heading_input_points_at_the_waypoint():
    """heading_to = "route" on task3 from the centre: o is the angle to the waypoint the table
    gives for the car's cell, not to goal A."""
    env = SandEnv(map="task3", heading_to="route", route_lookahead=40)
    obs, info = env.reset(seed=0)
    cell = env.road.waypoints[0][int(info["x"]) * env.world_height + int(info["y"])]
    wx, wy = cell // env.world_height + 0.5, cell % env.world_height + 0.5
    angle = -math.atan2(wy - info["y"], wx - info["x"]) / math.pi  # the car heads along +x
    assert obs[3] == pytest.approx(angle, abs=1e-6)
    assert math.hypot(wx - info["x"], wy - info["y"]) == pytest.approx(40, abs=40 * 0.42)
    env.close()


def test_road_progress_refuses_what_it_cannot_measure():
    with pytest.raises(ConfigError, match="random_goals"):
        SandEnv(map="task3", progress="road", random_goals=True)
    with pytest.raises(ConfigError, match="'straight', 'road'"):
        SandEnv(map="task3", progress="geodesic")
    with pytest.raises(ConfigError, match="heading_to = 'route' measures"):
        SandEnv(map="task3", heading_to="route", random_goals=True)
    with pytest.raises(ConfigError, match="'goal', 'route'"):
        SandEnv(map="task3", heading_to="waypoint")
    with pytest.raises(ConfigError, match="route_lookahead"):
        SandEnv(map="task3", heading_to="route", route_lookahead=0)


def test_the_same_map_reuses_its_tables_and_painting_measures_again():
    """road_tables keeps the last few maps' tables (a run's worlds all ask for the same map);
    a stroke painted into the map changes its content, so the next tick's tables are new."""
    env = SandEnv(map="task1", progress="road", heading_to="route")
    twin = SandEnv(map="task1", progress="road", heading_to="route")
    assert twin.road is env.road and not env.road.fields[0].flags.writeable
    before = env.road.fields[0]
    env.reset(seed=0)
    env.paint([(200.0, 0.0), (200.0, 500.0)], brush=20)  # a wall from the bottom edge
    env.step(0)
    assert env.road.fields[0] is not before
    assert env.road.fields[1][150, 100] > twin.road.fields[1][150, 100] + 500  # B: round it
    assert twin.road.fields[0] is before
    env.close()
    twin.close()

"""The highway-env backend against the shared driving task: real highway-env, no mocks.

Most tests drive an empty three-lane highway with the car in the middle lane, so that every signal
has one known cause; a test that needs a vehicle puts one of highway-env's own on the road. The
last two tests run the shared training stack (marked slow).
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from highway_env.vehicle.kinematics import Vehicle

import traffic_dqn  # noqa: F401 - registers traffic_dqn/Highway-v0
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import INFO_KEYS, TRAFFIC_REWARD_TERMS
from traffic_dqn.highway.env import SCENARIOS, HighwayEnv

STRAIGHT, LEFT, RIGHT = 0, 1, 2
EMPTY_MIDDLE_LANE = {"lanes_count": 3, "vehicles_count": 0, "initial_lane_id": 1}
ROAD_SPEED_MPS = 6 * 0.25 * 15  # 6 cells/tick at 0.25 m/cell and 15 ticks/s
OBSTACLE_SPEED_MPS = 1 * 0.25 * 15


def empty_highway(**config) -> HighwayEnv:
    env = HighwayEnv("highway", highway_config=EMPTY_MIDDLE_LANE, **config)
    env.reset(seed=0)
    return env


def drive(env, actions):
    """Step ``actions``; the list of (observation, reward, info) after each tick."""
    out = []
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        assert not terminated
        out.append((obs, reward, info))
    return out


# --- the Gymnasium contract -----------------------------------------------------------------------
@pytest.mark.parametrize("scenario", list(SCENARIOS))
def test_check_env_passes_for_every_scenario(scenario):
    check_env(gym.make("traffic_dqn/Highway-v0", scenario=scenario).unwrapped)
    rendering = gym.make("traffic_dqn/Highway-v0", scenario=scenario, render_mode="rgb_array")
    check_env(rendering.unwrapped)


@pytest.mark.parametrize("scenario", list(SCENARIOS))
def test_info_has_the_shared_keys_plus_collision_and_speed(scenario):
    env = gym.make("traffic_dqn/Highway-v0", scenario=scenario)
    _, info = env.reset(seed=1)
    keys = set(INFO_KEYS) | {"collision", "collisions", "speed"}
    assert keys <= set(info)
    rng = np.random.default_rng(1)
    for _ in range(30):
        _, reward, _, _, info = env.step(int(rng.integers(3)))
        assert keys <= set(info)
        assert info["reward_term"] in TRAFFIC_REWARD_TERMS
        assert reward == info["rewards"][info["reward_term"]]
        assert sum(v != 0 for v in info["rewards"].values()) == 1
        assert all(np.isscalar(info[k]) for k in keys - {"rewards"})


def test_same_seed_same_trajectory_other_seed_other_traffic():
    def run(seed):
        env = HighwayEnv("intersection")  # the scenario with the most randomness: it spawns
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(7)
        rows = [obs]
        for _ in range(80):
            obs, reward, _, _, info = env.step(int(rng.integers(3)))
            rows.append(np.append(obs, (reward, info["collisions"], info["x"], info["y"])))
        traffic = [tuple(v.position) for v in env.road.vehicles]
        return np.concatenate(rows), traffic

    first, traffic = run(3)
    again, traffic_again = run(3)
    other, traffic_other = run(4)
    assert np.array_equal(first, again)
    assert traffic == traffic_again
    assert traffic != traffic_other


# --- sensors --------------------------------------------------------------------------------------
def test_middle_lane_of_an_empty_highway_reads_road_ahead():
    env = empty_highway()
    obs, _ = env.reset(seed=0)
    # The side windows (5 x 5 m, 3.75 m to the side) reach 0.25 m past the outer lanes' edges.
    assert obs[0] == 0.0
    assert obs[1] == pytest.approx(0.05)
    assert obs[2] == pytest.approx(0.05)


def test_a_vehicle_ahead_raises_the_front_signal():
    with_vehicle, without = empty_highway(), empty_highway()
    ego = with_vehicle.ego
    # 9 m ahead of the car now, 7.5 m (the front sensor's reach) after one 1.5 m tick.
    parked = Vehicle(with_vehicle.road, ego.position + (9.0, 0.0), heading=0.0, speed=0.0)
    with_vehicle.road.vehicles.append(parked)
    (obs, _, _), = drive(with_vehicle, [STRAIGHT])
    (bare, _, _), = drive(without, [STRAIGHT])
    # A 5 x 2 m car inside the 5 x 5 m window: 20 x 8 of its 400 cells.
    assert bare[0] == 0.0
    assert 0.36 <= obs[0] <= 0.40
    assert obs[1:3].tolist() == bare[1:3].tolist()


@pytest.mark.parametrize("following", ["none", "idm"])
def test_with_car_following_the_car_stops_behind_a_standing_vehicle(following):
    """A vehicle standing 40 m ahead in the car's lane: today's car drives into it; with
    car_following = "idm" the world brakes the car behind it (the agent only steers)."""
    env = empty_highway(car_following=following)
    parked = Vehicle(env.road, env.ego.position + (40.0, 0.0), heading=0.0, speed=0.0)
    env.road.vehicles.append(parked)
    infos = [info for _, _, info in drive(env, [STRAIGHT] * 150)]
    speeds = [info["speed"] for info in infos]
    touched = infos[-1]["collisions"]
    if following == "none":
        assert touched == 1
        return
    assert touched == 0 and speeds[0] < ROAD_SPEED_MPS and speeds[-1] < 0.5
    assert all(b <= a + 1e-9 for a, b in zip(speeds, speeds[1:], strict=False))  # slowed only
    gap, leader_speed = env.leader()
    assert 0.0 < gap < 5.0 and leader_speed == 0.0


def test_with_car_following_the_car_follows_a_slower_vehicle_at_its_speed():
    """A highway-env vehicle driving 12 m/s in the car's lane, 30 m ahead: the car (22.5 m/s on
    an open road) ends up behind it at its speed, and never touches it."""
    env = empty_highway(car_following="idm")
    slow = Vehicle(env.road, env.ego.position + (30.0, 0.0), heading=0.0, speed=12.0)
    env.road.vehicles.append(slow)
    infos = [info for _, _, info in drive(env, [STRAIGHT] * 300)]
    assert infos[-1]["collisions"] == 0
    assert infos[-1]["speed"] == pytest.approx(12.0, abs=0.5)
    gap, leader_speed = env.leader()
    assert gap > 2.0 and leader_speed == pytest.approx(12.0)


def test_a_yield_horizon_without_car_following_is_refused():
    with pytest.raises(ConfigError, match="yield_horizon_s = 2.0 needs a car_following rule"):
        HighwayEnv("highway", yield_horizon_s=2.0)
    with pytest.raises(ConfigError, match=r"car_following.*'none', 'idm'"):
        HighwayEnv("highway", car_following="sumo")


def hit_a_parked_vehicle(**config):
    """Drive straight into a stopped highway-env vehicle; (the vehicle, infos, first contact)."""
    env = empty_highway(**config)
    parked = Vehicle(env.road, env.ego.position + (12.0, 0.0), heading=0.0, speed=0.0)
    env.road.vehicles.append(parked)
    infos = [info for _, _, info in drive(env, [STRAIGHT] * 12)]
    hit = next(i for i, info in enumerate(infos) if info["collision"])
    return env, parked, infos, hit


def test_hitting_a_vehicle_is_an_obstacle_counted_once_and_the_wreck_is_cleared():
    env, parked, infos, hit = hit_a_parked_vehicle()
    assert not any(info["collision"] for info in infos[:hit])
    assert infos[hit]["reward_term"] == "collision" and infos[hit]["on_obstacle"]
    assert infos[hit]["speed"] == pytest.approx(OBSTACLE_SPEED_MPS)
    assert [info["collisions"] for info in infos[hit:]] == [1] * (len(infos) - hit)
    assert not infos[hit + 1]["collision"]
    assert parked not in env.road.vehicles


def test_without_clearing_a_wreck_stays_stopped_as_in_highway_env():
    env, parked, infos, hit = hit_a_parked_vehicle(clear_wrecks=False)
    assert infos[hit]["reward_term"] == "collision"
    assert parked in env.road.vehicles and parked.crashed and parked.speed == 0.0
    # highway-env's impact pushes the wreck on; the slowed car touches it again: a new contact.
    assert infos[-1]["collisions"] >= 1


@pytest.mark.parametrize("turn, signal, other", [(LEFT, 1, 2), (RIGHT, 2, 1)])
def test_leaving_the_road_raises_the_side_signals(turn, signal, other):
    env = empty_highway()
    ticks = drive(env, [turn] + [STRAIGHT] * 20)
    on_road = [obs for obs, _, info in ticks if not info["on_obstacle"]]
    # The side sensor on the turn's side sees the road's edge first and reads it fully off-road
    # while the car and its other side sensor are still on the road.
    assert max(obs[signal] for obs in on_road) == 1.0
    assert on_road[-1][other] < 0.5
    obs, reward, info = next((o, r, i) for o, r, i in ticks if i["on_obstacle"])
    assert obs[signal] == 1.0 and obs[0] > 0.5
    assert info["reward_term"] == "obstacle" and reward == -1.0
    assert info["speed"] == pytest.approx(OBSTACLE_SPEED_MPS)


def test_the_road_raster_is_highway_envs_lane_geometry():
    env = HighwayEnv("roundabout")
    env.reset(seed=0)
    lanes = env.road.network.lanes_list()
    rng = np.random.default_rng(0)
    checked = 0
    corners = np.array([env.to_cells((-60, -60)), env.to_cells((60, 60))])
    for x, y in rng.uniform(corners.min(axis=0), corners.max(axis=0), size=(3000, 2)):
        point = env.to_metres(math.floor(x) + 0.5, math.floor(y) + 0.5)
        margins = []
        for lane in lanes:
            s, r = lane.local_coordinates(point)
            if 0 <= s <= lane.length:
                margins.append(lane.width_at(s) / 2 - abs(r))
        if margins and min(abs(m) for m in margins) < 0.2:
            continue  # within 0.2 m of a lane edge: the rasterised curve may fall either side
        checked += 1
        on_road = any(m >= 0 for m in margins)
        assert env._obstacle_at(x, y) is not on_road, point
    assert checked > 2500


# --- actions and speed ----------------------------------------------------------------------------
def test_left_turns_towards_highway_envs_left_lane_and_right_towards_its_right():
    for turn, lane_index in ((LEFT, 0), (RIGHT, 2)):
        env = empty_highway()
        heading = env.car.heading
        drive(env, [turn])
        assert env.car.heading == pytest.approx((heading + (20 if turn == LEFT else -20)) % 360)
        drive(env, [STRAIGHT] * 5)  # 6 ticks of 1.5 m at 20 deg: 3.1 m to the side
        assert env.ego.lane_index[2] == lane_index


def test_speed_is_held_at_road_speed_on_the_road():
    env = empty_highway()
    for _, _, info in drive(env, [STRAIGHT] * 10):
        assert not info["on_obstacle"]
        assert info["speed"] == pytest.approx(ROAD_SPEED_MPS)
        assert env.ego.speed == pytest.approx(ROAD_SPEED_MPS)
    assert env.seconds_per_tick == pytest.approx(1 / 15)


# --- goals ----------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "scenario, goal_a",
    [("highway", (10_000.0, 4.0)), ("roundabout", (2.0, -170.0)), ("intersection", (-111.0, -2.0))],
)
def test_goal_a_is_far_along_the_route_and_b_is_the_start(scenario, goal_a):
    lane = {"initial_lane_id": 1} if scenario == "highway" else {}
    env = HighwayEnv(scenario, highway_config=lane)
    _, info = env.reset(seed=0)
    assert env.to_metres(info["goal_x"], info["goal_y"]) == pytest.approx(goal_a)
    assert env.goal_b == pytest.approx((info["x"], info["y"]))


def test_racetrack_goal_is_half_way_round_the_loop():
    env = HighwayEnv("racetrack")
    env.reset(seed=0)
    network, lane_id = env.road.network, env.ego.lane_index[2]
    goal = env.to_metres(*env.goal_a)
    goal_edge = network.get_closest_lane_index(goal)[:2]
    # Walk the loop from the car's lane: the goal lies half the loop's length ahead.
    start = edge = env.ego.lane_index[:2]
    along = -network.get_lane((*edge, lane_id)).local_coordinates(env.ego.position)[0]
    loop = 0.0
    while True:
        lane = network.get_lane((*edge, lane_id))
        if edge == goal_edge:
            ahead = along + lane.local_coordinates(goal)[0]
        along += lane.length
        loop += lane.length
        (next_node,) = network.graph[edge[1]]
        edge = (edge[1], next_node)
        if edge == start:
            break
    assert ahead == pytest.approx(loop / 2, abs=0.5)


def test_a_user_goal_is_reached_and_the_car_shuttles_back_to_the_start():
    env = empty_highway()
    start = env.ego.position.copy()
    env = empty_highway(goal=(float(start[0]) + 60.0, float(start[1])))
    ticks = drive(env, [STRAIGHT] * 30)
    flip = next(i for i, (_, _, info) in enumerate(ticks) if info["goal_reached"])
    info = ticks[flip][2]
    assert info["goals_reached"] == 1
    assert env.to_metres(info["goal_x"], info["goal_y"]) == pytest.approx(start)
    assert ticks[flip][0][3] == pytest.approx(1.0)  # the new goal is dead behind


# --- configuration --------------------------------------------------------------------------------
def test_unknown_scenario_lists_the_valid_ones():
    with pytest.raises(ConfigError, match="highway, roundabout, intersection, racetrack"):
        gym.make("traffic_dqn/Highway-v0", scenario="parking")


def test_unknown_key_lists_the_valid_ones():
    with pytest.raises(ConfigError, match="Did you mean 'metres_per_cell'.*max_ticks"):
        HighwayEnv("highway", meters_per_cell=0.5)


def test_unknown_highway_env_key_lists_the_scenarios_traffic_keys():
    with pytest.raises(ConfigError, match="'duration'.*spawn_probability"):
        HighwayEnv("intersection", highway_config={"duration": 60})


def test_bad_values_are_clear():
    with pytest.raises(ConfigError, match="metres_per_cell must be > 0"):
        HighwayEnv("highway", metres_per_cell=0)
    with pytest.raises(ConfigError, match="render_mode 'human'"):
        HighwayEnv("highway", render_mode="human")
    with pytest.raises(ConfigError, match="takes none"):
        HighwayEnv("highway").reset(seed=0, options={"random_start": True})


def test_scenario_defaults_give_way_to_user_keys():
    assert HighwayEnv("highway").driving.max_ticks == 450
    assert HighwayEnv("highway", max_ticks=20).driving.max_ticks == 20
    roundabout = HighwayEnv("roundabout", policy_frequency=10)
    roundabout.reset(seed=0)
    (_, _, info), = drive(roundabout, [STRAIGHT])
    assert info["speed"] == pytest.approx(6 * 0.25 * 10)


# --- rendering ------------------------------------------------------------------------------------
def test_rgb_array_frames_show_the_road_and_the_three_sensors():
    env = gym.make(
        "traffic_dqn/Highway-v0", scenario="highway", render_mode="rgb_array",
        highway_config=EMPTY_MIDDLE_LANE,
    )
    env.reset(seed=0)
    env.step(LEFT)
    frame = env.render()
    assert frame.shape == (150, 600, 3) and frame.dtype == np.uint8
    colours = {tuple(c) for c in frame.reshape(-1, 3)}
    assert {(255, 40, 40), (0, 230, 230), (240, 220, 0)} <= colours  # front, left, right
    assert {(100, 100, 100), (255, 255, 255), (50, 200, 0)} <= colours  # road, lines, the car
    assert HighwayEnv("highway").render() is None  # no render_mode: no pictures


# --- the shared training stack --------------------------------------------------------------------
@pytest.mark.slow
def test_a_short_training_run_on_the_shared_stack_works(tmp_path):
    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import train

    recipe = load_recipe(
        "highway_default",
        ["total_ticks=400", "collector.envs=2", "collector.frames_per_batch=2",
         "optim.replay_ratio=1", "logger.log_every=100", "logger.progress=false",
         "env.scenario=roundabout"],
    )
    brain = train(recipe, tmp_path / "run")
    assert brain.is_file()
    rows = (tmp_path / "run" / "metrics.csv").read_text().splitlines()
    assert len(rows) >= 4  # header and a row per 100 ticks
    assert (tmp_path / "run" / "reward_curve.png").is_file()


@pytest.mark.slow
def test_a_sand_brain_evaluates_here_unchanged(tmp_path, capsys):
    from traffic_dqn.cli import main
    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import train

    sand = load_recipe("task1_default", ["total_ticks=200", "logger.progress=false"])
    brain = train(sand, tmp_path / "sand")
    for scenario in SCENARIOS:
        status = main(["evaluate", str(brain), "--env", f"highway:{scenario}", "--ticks", "100"])
        out = capsys.readouterr().out
        assert status == 0, out
        assert f"on highway:{scenario}" in out and "ticks            100" in out
        assert " m, mean speed " in out and " m/s" in out


# --- the sand map of a scenario -------------------------------------------------------------------
def test_the_sand_map_is_the_road_raster_with_the_scenarios_goals_start_and_episodes(tmp_path):
    """A scenario's sand map (a study arm's ``world = "sand-map"``): sand exactly where the env's
    raster is off the road, the env's goals A and B and start after ``reset(seed=0)`` and its
    episode length; a sand car on it drives as the car in highway-env until traffic comes near."""
    from traffic_dqn.highway.sand_map import scenario_sand_map
    from traffic_dqn.sand_env import SandEnv

    found = scenario_sand_map("roundabout")
    env = HighwayEnv("roundabout")
    try:
        _, info = env.reset(seed=0)
        assert found.sand.shape == (env.world_width, env.world_height)
        assert 0.02 < found.road_share < 0.2  # a ring and four roads in a square of fields
        rng = np.random.default_rng(0)
        for x, y in rng.integers(0, found.sand.shape, size=(5000, 2)):
            assert bool(found.sand[x, y]) is env._obstacle_at(x + 0.5, y + 0.5), (x, y)
        assert (found.goal_a, found.goal_b) == (env.goal_a, env.goal_b)
        assert found.start == (info["x"], info["y"], info["heading"])
        assert found.env_keys()["max_ticks"] == SCENARIOS["roundabout"].max_ticks == 600
        sand = SandEnv(map=str(found.save(tmp_path / "roundabout_sand.png")), **found.env_keys())
        sand.reset(seed=0)
        for _ in range(15):  # straight towards the ring, before any vehicle is near
            highway_info, sand_info = env.step(0)[4], sand.step(0)[4]
            assert not highway_info["collision"]
            for key in ("x", "y", "heading", "on_obstacle", "distance"):
                assert sand_info[key] == pytest.approx(highway_info[key]), key
    finally:
        env.close()

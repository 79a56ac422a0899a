"""The SUMO env against real SUMO (libsumo; no mocks): spaces, seeding, sensing, faults, pictures.

libsumo runs one simulation per process, so every test closes its env before the next one opens
(the fixtures do it); tests that need two live simulations use worker processes
(``test_sumo_workers.py``). Traffic is kept small and warm-ups short so the file runs in seconds.
"""

from __future__ import annotations

import dataclasses
import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import traffic_dqn  # noqa: F401 - registers traffic_dqn/Sumo-v0
from tests.helpers import random_drive
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import INFO_KEYS, TRAFFIC_REWARD_TERMS
from traffic_dqn.sumo_env.env import SumoEnv
from traffic_dqn.sumo_env.scenario import SumoError, builtin_scenarios, networks_dir

LIGHT_TRAFFIC = {"vehicles": 20, "warmup_s": 5.0}
EXTRA_INFO = {"collision", "collisions", "speed"}


@pytest.fixture
def make_env():
    """``make_env(**kwargs)`` -> a SumoEnv, closed after the test (one at a time)."""
    opened = []

    def make(scenario="grid", **kwargs):
        env = SumoEnv(scenario, **kwargs)
        opened.append(env)
        return env

    yield make
    for env in opened:
        env.close()


def place_stopped_vehicle(env: SumoEnv, name: str, x: float, y: float, heading: float) -> None:
    """A background-type vehicle standing with its centre at cell (x, y), heading in degrees;
    it takes its place on the env's next tick."""
    sumo = env.sim.sumo
    sumo.route.add(f"{name}_route", [next(iter(env.roadmap.edges))])
    sumo.vehicle.add(name, f"{name}_route", typeID="background", depart="now")
    half_length = sumo.vehicletype.getLength("background") / 2 / env.config.cell_size
    rad = math.radians(heading)
    front = env.roadmap.to_metres(x + half_length * math.cos(rad), y + half_length * math.sin(rad))
    sumo.vehicle.moveToXY(name, "", -1, *front, (90.0 - heading) % 360.0, keepRoute=2)
    sumo.vehicle.setSpeed(name, 0.0)


def ahead(env: SumoEnv, cells: float) -> tuple[float, float]:
    car = env.car
    rad = math.radians(car.heading)
    return car.x + cells * math.cos(rad), car.y + cells * math.sin(rad)


# --- the Gymnasium contract ------------------------------------------------------------------
def test_check_env(make_env):
    env = make_env(**LIGHT_TRAFFIC)
    # check_env's render and close checks build further envs from env.spec while this one is
    # open, which libsumo's one simulation per process forbids; those are tested below.
    check_env(env, skip_render_check=True, skip_close_check=True)


@pytest.mark.parametrize("scenario", ["grid", "highway", "roundabout", "intersection"])
def test_builtin_scenarios_through_gym_make(scenario):
    env = gym.make("traffic_dqn/Sumo-v0", scenario=scenario, **LIGHT_TRAFFIC)
    try:
        obs, info = env.reset(seed=0)
        assert env.observation_space.contains(obs)
        assert set(info) == set(INFO_KEYS) | EXTRA_INFO
        assert not info["on_obstacle"], "the car starts on the road"
        for _ in range(5):
            obs, reward, terminated, truncated, info = env.step(0)
        assert env.observation_space.contains(obs)
        assert set(info) == set(INFO_KEYS) | EXTRA_INFO
        assert info["speed"] == pytest.approx(15.0)  # 6 cells/tick of 0.25 m in 0.1 s
        assert not terminated and not truncated
    finally:
        env.close()
    env.close()  # twice is allowed


def test_every_network_has_a_scenario_file():
    assert set(builtin_scenarios()) >= {"grid", "highway", "roundabout", "intersection"}
    for name in builtin_scenarios():
        assert (networks_dir() / name / f"{name}.net.xml").is_file()


# --- seeding and resets ----------------------------------------------------------------------
def test_same_seed_same_trajectory_and_nothing_leaks(make_env):
    env = make_env(**LIGHT_TRAFFIC)
    first = random_drive(env, 5, 150)
    other = random_drive(env, 7, 150)
    random_drive(env, None, 150)  # an unseeded episode in between
    again = random_drive(env, 5, 150)
    assert first == again
    assert first != other


def test_unseeded_resets_vary_the_traffic(make_env):
    env = make_env(**LIGHT_TRAFFIC)
    env.reset(seed=3)
    times = set()
    for _ in range(3):
        env.reset()
        times.add(env.sim.time())
    assert len(times) > 1, "reset() runs the warm traffic on by a random jitter"


# --- sensing ---------------------------------------------------------------------------------
def test_vehicle_ahead_raises_the_front_signal(make_env):
    env = make_env(vehicles=0, warmup_s=0.0)
    env.reset(seed=0)
    clear_front = env.step(0)[0][0]

    env.reset(seed=0)
    # the front sensor after the next tick's move: 6 cells of travel plus 30 ahead
    place_stopped_vehicle(env, "blocker", *ahead(env, 36.0), env.car.heading)
    obs, reward, terminated, truncated, info = env.step(0)
    assert obs[0] > clear_front + 0.25  # a 5 x 1.8 m car covers 144 of the window's 400 cells
    assert not info["collision"]


@pytest.mark.parametrize("reward_collision", [None, -7.5])
def test_contact_with_a_vehicle_is_the_collision_term_and_can_end_the_episode(
        make_env, reward_collision):
    """It costs like sand (the obstacle's reward, the obstacle's speed) unless reward_collision
    says otherwise; driving off the road stays the obstacle term."""
    env = make_env(vehicles=0, warmup_s=0.0, end_on_collision=True,
                   reward_collision=reward_collision)
    env.reset(seed=0)
    place_stopped_vehicle(env, "wall", *ahead(env, 6.0), env.car.heading)  # where it moves to
    obs, reward, terminated, truncated, info = env.step(0)
    assert info["collision"] and info["collisions"] == 1
    assert info["on_obstacle"] and info["reward_term"] == "collision"
    assert reward == (env.driving.reward_obstacle if reward_collision is None
                      else reward_collision)
    assert info["rewards"] == {**dict.fromkeys(TRAFFIC_REWARD_TERMS, 0.0), "collision": reward}
    assert terminated and not truncated

    env.reset(seed=0)
    for tick in range(60):  # a quarter turn, then straight across the street and off it
        info = env.step(1 if tick < 5 else 0)[4]
        if info["on_obstacle"]:
            break
    assert info["on_obstacle"] and not info["collision"]
    assert info["reward_term"] == "obstacle" and info["rewards"]["obstacle"] == -1.0


def test_traffic_reacts_to_the_car_on_its_lane(make_env):
    env = make_env(vehicles=0, warmup_s=0.0, road_speed=2.0)  # a slow car: 5 m/s
    env.reset(seed=0)
    for _ in range(60):  # 30 m down the grid's bottom street (edge D0C0, lane 0)
        env.step(0)
    sumo = env.sim.sumo
    assert sumo.vehicle.getLaneID("ego") == "D0C0_0"
    sumo.route.add("follower_route", ["D0C0", "C0B0"])
    sumo.vehicle.add("follower", "follower_route", typeID="background", depart="now",
                     departLane="0", departPos="0", departSpeed="max")
    lanes, slowest = set(), math.inf
    for _ in range(50):
        info = env.step(0)[4]
        lanes.add(sumo.vehicle.getLaneID("follower"))
        slowest = min(slowest, sumo.vehicle.getSpeed("follower"))
    # it brakes for the car and overtakes it on the other lane, never drives through it
    assert info["collisions"] == 0
    assert slowest < 0.8 * sumo.lane.getMaxSpeed("D0C0_0")
    assert "D0C0_1" in lanes


def test_leaving_the_road_raises_the_signals_and_slows_the_car(make_env):
    env = make_env(vehicles=0, warmup_s=0.0)
    obs, info = env.reset(seed=0)
    on_road = obs[:3].mean()
    for _ in range(30):  # the default start drives west on the grid's bottom street: turn north
        obs, reward, _, _, info = env.step(2)
        if info["on_obstacle"]:
            break
    assert info["on_obstacle"] and info["reward_term"] == "obstacle"
    obs, reward, _, _, info = env.step(0)
    assert info["speed"] == pytest.approx(2.5)  # obstacle_speed 1 cell/tick = 2.5 m/s
    assert obs[:3].mean() > on_road + 0.3


def test_sensor_off_the_world_reads_one(make_env):
    env = make_env(vehicles=0, warmup_s=0.0)
    env.reset(seed=0)
    assert env._sensor_reading(3.0, env.world_height / 2) == 1.0
    assert env._sensor_reading(env.world_width - 3.0, 5.0) == 1.0


def test_route_heading_follows_the_road_goal_heading_points_at_the_goal(make_env):
    road = make_env(vehicles=0, warmup_s=0.0, heading_to="route")
    o_route = road.reset(seed=0)[0][3]
    road.close()
    straight = make_env(vehicles=0, warmup_s=0.0, heading_to="goal")
    o_goal = straight.reset(seed=0)[0][3]
    # the car starts along the street the route takes; goal A lies across the blocks
    assert abs(o_route) < 0.05
    assert abs(o_goal) > 0.1


# --- errors ----------------------------------------------------------------------------------
def test_second_env_in_one_process_is_refused(make_env):
    first = make_env(**LIGHT_TRAFFIC)
    with pytest.raises(SumoError, match="one simulation per process.*MultiSyncCollector"):
        SumoEnv("grid")
    first.close()
    make_env(**LIGHT_TRAFFIC)  # fine once the first is closed


def test_unknown_scenario_lists_the_valid_ones():
    with pytest.raises(ConfigError, match="grid.*highway.*intersection.*roundabout"):
        SumoEnv("gird")


def test_unknown_key_lists_the_valid_ones():
    with pytest.raises(ConfigError, match="Did you mean 'vehicles'.*cell_size.*road_speed"):
        SumoEnv("grid", vehicle=10)


def test_bad_scenario_file_names_the_file(tmp_path):
    path = tmp_path / "mine.toml"
    path.write_text('network = "x.net.xml"\nwarm_up = 3\n')
    with pytest.raises(ConfigError, match="warm_up.*mine.toml.*warmup_s"):
        SumoEnv(str(path))
    path.write_text("vehicles = [1\n")
    with pytest.raises(ConfigError, match="mine.toml is not valid TOML"):
        SumoEnv(str(path))


def test_user_scenario_file_with_its_own_network(tmp_path, make_env):
    net = networks_dir() / "intersection" / "intersection.net.xml"
    (tmp_path / "cross.net.xml").write_text(net.read_text())
    (tmp_path / "cross.toml").write_text('network = "cross.net.xml"\nvehicles = 5\nwarmup_s = 1\n')
    env = make_env(str(tmp_path / "cross.toml"))
    env.reset(seed=0)
    # no goals given: the road points nearest the network's corners, far apart, on the road
    assert not env.roadmap.off_road(*env.goal_a) and not env.roadmap.off_road(*env.goal_b)
    assert math.dist(env.goal_a, env.goal_b) > env.world_width / 2


def test_broken_network_files_give_a_clear_error(tmp_path):
    grid = (networks_dir() / "grid" / "grid.net.xml").read_text()
    # The case that segfaults SUMO itself: no version, cut off mid-edge. The check runs in
    # a separate process, so this test process survives to see the error.
    crashing = tmp_path / "crashing.net.xml"
    crashing.write_text(grid.replace(' version="1.20"', "")[: grid.index('<edge id="A0A1"') + 30])
    with pytest.raises(SumoError, match="'crashing.net.xml'.*crashed.*crashing.net.xml"):
        SumoEnv(str(crashing))
    not_a_net = tmp_path / "routes.net.xml"
    not_a_net.write_text('<?xml version="1.0"?>\n<routes/>\n')
    with pytest.raises(SumoError, match="no network version declared"):
        SumoEnv(str(not_a_net))
    with pytest.raises(SumoError, match="not found"):
        SumoEnv(str(tmp_path / "missing.net.xml"))


def test_sumo_failing_mid_episode_names_scenario_and_tick_then_reset_recovers(make_env):
    env = make_env(**LIGHT_TRAFFIC)
    env.reset(seed=0)
    env.step(0)
    # A genuine SUMO failure: a subscription to a vehicle that is gone fails the next step.
    sumo, tc = env.sim.sumo, env.sim.sumo.constants
    victim = next(v for v in sumo.vehicle.getIDList() if v != "ego")
    sumo.vehicle.subscribeContext(victim, tc.CMD_GET_VEHICLE_VARIABLE, 10.0, [tc.VAR_SPEED])
    sumo.vehicle.remove(victim)
    with pytest.raises(SumoError, match=r"scenario 'grid': SUMO failed at tick 2 .*is not known"):
        env.step(0)
    first = random_drive(env, 0, 20)  # SUMO started afresh
    assert first == random_drive(env, 0, 20)


def test_ego_removed_by_sumo_is_put_back(make_env):
    env = make_env(vehicles=0, warmup_s=0.0)
    env.reset(seed=0)
    env.sim.sumo.vehicle.remove("ego")
    obs, reward, terminated, truncated, info = env.step(0)
    assert "ego" in env.sim.sumo.vehicle.getIDList()
    assert info["speed"] == pytest.approx(15.0)


def test_sumo_gui_without_a_display_is_a_clear_error(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(SumoError, match="sumo_gui=True needs a display"):
        SumoEnv("grid", sumo_gui=True)


# --- pictures --------------------------------------------------------------------------------
def test_rgb_array_frame_in_the_sand_style(make_env):
    env = make_env(render_mode="rgb_array", view=(400, 300), **LIGHT_TRAFFIC)
    env.reset(seed=0)
    env.step(0)
    frame = env.render()
    assert frame.shape == (300, 400, 3) and frame.dtype == np.uint8
    colours = {tuple(c) for c in frame.reshape(-1, 3)[:: 7].tolist()}
    assert (0, 0, 0) in colours and (64, 200, 64) in colours  # road and off-road (sand green)
    assert (255, 255, 255) in colours  # the car


def test_the_frame_describes_traffic_as_rectangles_of_their_own_colour(make_env):
    """Other vehicles are boxes in the traffic colour, drawn as such; the ego is white."""
    from traffic_dqn import render

    env = make_env(render_mode="rgb_array", view=(1200, 900), vehicles=60, warmup_s=20.0)
    env.reset(seed=0)
    env.step(0)
    frame = env.frame()
    assert frame.size == (min(1200, env.world_width), min(900, env.world_height))
    assert frame.obstacles.shape == frame.size
    assert frame.egos[0].body.colour == render.CAR and frame.egos[0].goal == env.car.goal
    assert frame.vehicles and all(box.colour == render.TRAFFIC for box in frame.vehicles)
    assert len(frame.vehicles) == len(env.sim.all_vehicles())
    (ox, oy), (width, height) = frame.origin, frame.size
    inside = [box for box in frame.vehicles
              if 20 < box.x - ox < width - 20 and 20 < box.y - oy < height - 20]
    assert inside, "the warm grid has traffic inside a 300 x 225 m view"
    picture = env.render()
    box = inside[0]
    assert tuple(picture[int(height - (box.y - oy)), int(box.x - ox)]) == render.TRAFFIC
    whole = env.frame(whole_world=True)
    assert whole.origin == (0, 0) and whole.size == (env.world_width, env.world_height)


def test_an_evaluation_counts_the_distance_driven_in_metres():
    """The evaluation's distance is the car's path in metres, its mean speed that per second:
    a car that drives straight down the road at 6 cells a tick (0.25 m cells, 0.1 s) does
    15 m/s until its road ends."""
    import torch

    from traffic_dqn.backends import EnvSpec
    from traffic_dqn.training.evaluate import greedy_rollout

    straight = torch.nn.Linear(5, 3)  # always action 0: its bias alone decides
    with torch.no_grad():
        straight.weight.zero_()
        straight.bias.copy_(torch.tensor([1.0, 0.0, 0.0]))
    spec = EnvSpec("sumo", "grid", {"vehicles": 0, "warmup_s": 0.0})
    result = greedy_rollout(straight, spec, ticks=20)
    assert result.metres_per_cell == 0.25 and result.seconds_per_tick == 0.1
    assert result.distance_driven == pytest.approx(20 * 1.5)
    assert result.mean_speed == pytest.approx(15.0)
    assert "  distance driven  30 m, mean speed 15.00 m/s" in result.report_lines()


# --- what SUMO's drivers see: the car's speed, a free start --------------------------------------
@pytest.mark.parametrize("road_speed", [6.0, 2.0])
def test_sumo_sees_the_cars_own_speed_with_sumo_sees_speed(make_env, road_speed):
    """moveToXY's inferred speed is capped at what the lane allows (a 15 m/s car is seen at
    12.5 m/s on the grid's 50 km/h streets); with the rule SUMO sees the speed the car drives."""
    speeds = {}
    for sees in (False, True):
        env = make_env(vehicles=0, warmup_s=0.0, road_speed=road_speed, sumo_sees_speed=sees)
        env.reset(seed=0)
        seen = []
        for _ in range(10):
            info = env.step(0)[4]
            seen.append(env.sim.sumo.vehicle.getSpeed("ego"))
        assert env.sim.sumo.vehicle.getLaneID("ego") == "D0C0_0"  # on the street all along
        speeds[sees] = seen
        env.close()
    driven = road_speed * 0.25 / 0.1
    assert info["speed"] == pytest.approx(driven)
    assert speeds[True] == pytest.approx([driven] * 10)
    if driven > 13.89:  # above the street's limit SUMO's own inference falls short
        assert max(speeds[False]) < 13.89


def test_sumo_sees_every_egos_speed_in_a_batch():
    from traffic_dqn.sumo_env.multi import SumoBatch

    batch = SumoBatch(3, "grid", vehicles=0, warmup_s=0.0, random_start=True,
                      sumo_sees_speed=True)
    try:
        batch.reset(seed=1)
        for _ in range(3):
            info = batch.step(np.zeros(3, dtype=np.int64))[4]
        vehicle = batch.sim.sumo.vehicle
        for i in range(3):
            if vehicle.getLaneID(f"ego{i}"):  # SUMO's drivers see an ego only on a lane
                assert vehicle.getSpeed(f"ego{i}") == pytest.approx(info["speed"][i])
    finally:
        batch.close()


def test_free_start_moves_the_start_along_its_lane_off_a_standing_vehicle(make_env):
    from traffic_dqn.driving import CAR_LENGTH
    from traffic_dqn.sumo_env.geometry import touches

    env = make_env(vehicles=0, warmup_s=0.0)
    env.reset(seed=0)
    start = (env.car.x, env.car.y, env.car.heading)
    place_stopped_vehicle(env, "parked", *ahead(env, 3.0), env.car.heading)
    env.step(0)  # SUMO puts the vehicle there
    assert env._car_start({}) == start  # today's rule: the start, whatever stands there
    env.config = dataclasses.replace(env.config, free_start=True)
    x, y, heading = env._car_start({})
    assert heading == pytest.approx(start[2], abs=1e-6)  # along the same street
    assert 0 < math.hypot(x - start[0], y - start[1]) <= 4 * CAR_LENGTH
    vehicles = env._footprints(env.sim.all_vehicles())
    assert not touches(x, y, math.radians(heading), vehicles, env._vehicle_half,
                       np.empty((0, 3)), (CAR_LENGTH, 5.0))
    assert touches(*start[:2], math.radians(start[2]), vehicles, env._vehicle_half,
                   np.empty((0, 3)), (CAR_LENGTH, 5.0))


# --- The car's size: a passenger car among passenger cars ---------------------------------------
@pytest.mark.parametrize("car_size_m", [None, [5.0, 1.8]])
def test_a_vehicle_beside_the_car_touches_the_sand_car_not_a_passenger_car(make_env, car_size_m):
    """A vehicle (5 x 1.8 m) stands parallel to the car's next pose, its centre 2 m to the left:
    the sand car's 2.5 m body reaches it (1.25 + 0.9 > 2), a 1.8 m car does not (0.9 + 0.9 < 2).
    SUMO's drivers see the car at that size, and a picture draws it so."""
    env = make_env(vehicles=0, warmup_s=0.0, car_size_m=car_size_m)
    env.reset(seed=0)
    x, y = ahead(env, 6.0)  # where the next tick moves the car
    rad = math.radians(env.car.heading + 90.0)
    beside = 2.0 / env.config.cell_size
    place_stopped_vehicle(env, "beside", x + beside * math.cos(rad), y + beside * math.sin(rad),
                          env.car.heading)
    info = env.step(0)[4]
    wide = car_size_m is None
    assert info["collision"] == wide and info["on_obstacle"] == wide
    length, width = (5.0, 2.5) if wide else car_size_m
    sumo = env.sim.sumo
    assert (sumo.vehicle.getLength("ego"), sumo.vehicle.getWidth("ego")) == pytest.approx(
        (length, width))
    body = env.ego_view().body
    assert (body.length, body.width) == pytest.approx((length / 0.25, width / 0.25))


@pytest.mark.parametrize("size", [[5.0, -1.0], [1.8, 5.0], [25.0, 2.0], [0.0, 0.0]])
def test_a_bad_car_size_is_one_clear_error(size):
    with pytest.raises(ConfigError, match=r"car_size_m must be \[length, width\].*\[5.0, 1.8\]"):
        SumoEnv("grid", car_size_m=size)


# --- Direction: the wrong side of the road is sand ----------------------------------------------
def test_a_car_on_the_wrong_lane_sees_obstacle_there_with_wrong_way_obstacle(make_env):
    """The default start drives west on the grid's bottom street (edge D0C0, the two lanes of
    its side). Turned round on the same lanes, the car drives against them: with the rule its
    cell and its front sensor are obstacle there, without it they are road."""
    seen = {}
    for rule in (False, True):
        env = make_env(vehicles=0, warmup_s=0.0, wrong_way_obstacle=rule)
        env.reset(seed=0)
        for _ in range(20):  # 30 m along its lane, off junction B: road either way
            info = env.step(0)[4]
        assert not info["on_obstacle"] and env.sim.sumo.vehicle.getLaneID("ego") == "D0C0_0"
        car = env.car
        car.heading, car.vx, car.vy = (car.heading + 180.0) % 360.0, -car.vx, -car.vy
        seen[rule] = (env._obstacle_at(car.x, car.y), env.step(0))  # the other way
        next_speed = math.hypot(env.car.vx, env.car.vy)
        env.close()
    (cell_off, (obs_off, _, _, _, info_off)), (cell_on, (obs_on, _, _, _, info_on)) = (
        seen[False], seen[True])
    assert not cell_off and not info_off["on_obstacle"]
    assert cell_on and info_on["on_obstacle"] and info_on["reward_term"] == "obstacle"
    # the front window lies on the lanes it drives against
    assert obs_on[0] > obs_off[0] + 0.5
    assert next_speed == 1.0  # slowed to the obstacle's speed, as on sand


def test_a_crossing_street_is_no_wrong_way(make_env):
    env = make_env(vehicles=0, warmup_s=0.0, wrong_way_obstacle=True)
    env.reset(seed=0)
    for _ in range(20):  # off the junction
        env.step(0)
    lane_x, lane_y = env.roadmap.lane_directions
    x, y, heading = env.car.x, env.car.y, math.radians(env.car.heading)
    from traffic_dqn.sumo_env.geometry import runs_against

    assert runs_against(lane_x, lane_y, x, y, heading + math.pi)
    assert not runs_against(lane_x, lane_y, x, y, heading + math.pi / 2)
    assert not runs_against(lane_x, lane_y, x, y, heading)
    # a junction has no direction
    junction = env.roadmap.to_cells(300.0, 0.0)  # the bottom-right corner, goal B
    assert lane_x[int(junction[0]), int(junction[1])] == 0.0


# --- Route: planned from the edge the car drives along --------------------------------------------
@pytest.mark.parametrize("rule", [False, True])
def test_a_car_over_the_centre_line_keeps_its_route_with_route_keeps_direction(make_env, rule):
    """The default start drives west on the grid's bottom street (edge D0C0) towards goal A.
    Moved over the centre line onto the eastbound lanes (edge C0D0 for SUMO), still heading
    west: with the rule its route and heading input stay those of its own side; without it
    the route is planned from C0D0 and the heading input turns the car round."""
    env = make_env(vehicles=0, warmup_s=0.0, route_keeps_direction=rule)
    env.reset(seed=0)
    for _ in range(20):  # 30 m along its lane, off junction D0
        env.step(0)
    route_before = list(env.guide._edges)
    assert route_before[0] == "D0C0"
    lane = env.sim.sumo.lane.getShape("C0D0_0")
    env.car.y = env.roadmap.to_cells(*lane[0])[1]  # the middle of the eastbound lane beside it
    obs, *_ = env.step(0)
    assert env.sim.sumo.vehicle.getLaneID("ego").startswith("C0D0")
    assert env.roadmap.runs_with("D0C0", env.car.x, env.car.y, env.car.heading)
    assert not env.roadmap.runs_with("C0D0", env.car.x, env.car.y, env.car.heading)
    if rule:
        assert env.guide._edges == route_before
        assert abs(obs[3]) < 0.5  # still roughly ahead: back over to its own side
    else:
        assert env.guide._edges[0] == "C0D0"
        assert abs(obs[3]) > 0.5  # behind the car: turn round


@pytest.mark.parametrize("rule", [False, True])
def test_a_route_that_turns_left_runs_along_the_lane_the_left_turn_leaves(make_env, rule):
    """From B (the south arm) to A (the west arm) the intersection's route turns left, and the
    left turn leaves the south arm from its left lane (south_in_1) only: with route_turn_lanes
    the route, and so the heading input, runs along that lane; without it along lane 0."""
    env = make_env("intersection", vehicles=0, warmup_s=0.0, route_turn_lanes=rule)
    obs = env.reset(seed=0)[0]
    assert env.guide._edges == ["south_in", "west_out"]
    lane = "south_in_1" if rule else "south_in_0"
    x_lane = env.sim.sumo.lane.getShape(lane)[0][0]
    first_leg = env.guide._points[:2]  # the south arm's part of the route
    assert np.allclose([env.roadmap.to_metres(*p)[0] for p in first_leg], x_lane)
    # the car starts on lane 0 heading north: the left lane's route lies to its left
    assert (obs[3] < -0.05) if rule else (abs(obs[3]) < 1e-9)


@pytest.mark.parametrize("key", ["route_keeps_direction", "route_turn_lanes"])
def test_the_route_rules_need_the_route_heading(key):
    with pytest.raises(ConfigError, match=f"{key} needs heading_to = 'route'"):
        SumoEnv("grid", heading_to="goal", **{key: True})


# --- Speed: the world slows the car behind a slower leader ---------------------------------------
@pytest.mark.parametrize("rule", ["sumo", "idm"])
def test_a_car_behind_a_standing_vehicle_is_slowed_and_never_touches_it(make_env, rule):
    """Straight on down its lane towards a vehicle standing 30 m ahead: today's car drives into
    it; with car_following the world brakes the car behind it (the agent only steers)."""
    outcome = {}
    for following in ("none", rule):
        env = make_env(vehicles=0, warmup_s=0.0, car_following=following)
        env.reset(seed=0)
        for _ in range(20):  # off junction B, on the bottom street's lane D0C0_0
            env.step(0)
        place_stopped_vehicle(env, "standing", *ahead(env, 120.0), env.car.heading)
        speeds, touched = [], 0
        for _ in range(80):
            info = env.step(0)[4]
            speeds.append(info["speed"])
            touched = max(touched, info["collisions"])
        outcome[following] = (speeds, touched)
        env.close()
    assert outcome["none"][1] >= 1  # today: it drives into the standing vehicle
    speeds, touched = outcome[rule]
    assert touched == 0
    assert speeds[0] == pytest.approx(15.0) and speeds[-1] < 0.5  # stopped behind it
    assert all(b <= a + 1e-9 for a, b in zip(speeds, speeds[1:], strict=False))  # slowed only


@pytest.mark.parametrize(("rule", "accel"), [("sumo", 2.6), ("idm", 1.5)])
def test_with_car_following_the_car_speeds_up_no_faster_than_the_model(make_env, rule, accel):
    """Stopped behind a standing vehicle that then leaves: the car gains at most the model's
    acceleration (m/s^2) times the 0.1 s tick each tick, back up to its road speed."""
    env = make_env(vehicles=0, warmup_s=0.0, car_following=rule)
    env.reset(seed=0)
    for _ in range(20):
        env.step(0)
    place_stopped_vehicle(env, "standing", *ahead(env, 120.0), env.car.heading)
    for _ in range(150):
        stopped = env.step(0)[4]["speed"]
    assert stopped < 0.5
    env.sim.sumo.vehicle.remove("standing")
    speeds = [stopped] + [env.step(0)[4]["speed"] for _ in range(150)]
    gains = np.diff(speeds)
    assert gains.max() <= accel * 0.1 + 1e-9 and gains.max() > 0.9 * accel * 0.1
    assert speeds[-1] == pytest.approx(15.0)


def test_the_path_leader_is_the_nearest_footprint_in_the_car_s_strip():
    """The car at the origin heading +x (half 10 x 5 cells); vehicles of half 10 x 4 cells."""
    from traffic_dqn.following import path_leader

    def leader(rows, speeds, sweep=0.0):
        return path_leader(0.0, 0.0, 0.0, (10.0, 5.0), 2.0, 200.0, np.array(rows, float),
                           (10.0, 4.0), np.array(speeds, float), sweep)

    # straight ahead, 30 cells between centres: 10 cells from bumper to rear, at its speed
    assert leader([(30.0, 0.0, 0.0)], [3.0]) == pytest.approx((10.0, 3.0))
    assert leader([(30.0, 12.0, 0.0)], [3.0]) is None  # the next lane: 12 > 4 + 5 + 2
    assert leader([(30.0, 10.0, 0.0)], [3.0]) is not None  # within the margin
    assert leader([(-30.0, 0.0, 0.0)], [3.0]) is None  # behind
    assert leader([(300.0, 0.0, 0.0)], [3.0]) is None  # beyond the reach
    # coming towards the car: a standing leader; the nearer of two wins
    assert leader([(60.0, 0.0, math.pi), (30.0, 0.0, 0.0)], [5.0, 3.0]) == pytest.approx(
        (10.0, 3.0))
    assert leader([(60.0, 0.0, math.pi)], [5.0]) == pytest.approx((40.0, 0.0))
    # crossing ahead, 30 cells to the right, driving left towards the strip at 2 cells/tick:
    # not in the path now, in it within 10 ticks; its speed along the car's heading is 0
    crossing = [(40.0, -30.0, math.pi / 2)]
    assert leader(crossing, [2.0]) is None
    gap, speed = leader(crossing, [2.0], sweep=10.0)
    assert gap == pytest.approx(40.0 - 4.0 - 10.0) and speed == pytest.approx(0.0, abs=1e-12)
    assert leader(crossing, [0.0], sweep=10.0) is None  # a standing one does not sweep
    # one driving along or against the car's heading is not swept: it stays in its lane
    assert leader([(60.0, 0.0, math.pi)], [5.0], sweep=10.0) == pytest.approx((40.0, 0.0))
    assert leader([(5.0, 0.0, 0.0)], [1.0]) == (0.0, pytest.approx(1.0))  # touching: gap 0


def test_a_red_light_stops_the_car_at_its_stop_line(make_env):
    """The intersection's light held red: with stop_at_red the car stops before the stop line
    and stays on its lane; without it the car drives through the junction."""
    for stop in (False, True):
        env = make_env("intersection", vehicles=0, warmup_s=0.0, car_following="sumo",
                       stop_at_red=stop)
        env.reset(seed=0)
        lights = env.sim.sumo.trafficlight
        light = lights.getIDList()[0]
        lanes, speeds = [], []
        for _ in range(200):
            lights.setRedYellowGreenState(light, "r" * len(lights.getRedYellowGreenState(light)))
            speeds.append(env.step(0)[4]["speed"])
            lanes.append(env.sim.sumo.vehicle.getLaneID(env.ego))
        to_line = env.sim.red_light_ahead(env.ego, decel=4.5)
        env.close()
        if stop:  # stopped short of the line, SUMO's minimum gap (2.5 m) before it
            assert set(lanes) == {"south_in_0"} and speeds[-1] < 0.05
            assert 2.0 < to_line < 3.0
        else:
            assert any(lane.startswith(":") for lane in lanes) and min(speeds) == 15.0


def test_an_unknown_car_following_rule_lists_the_valid_ones():
    with pytest.raises(ConfigError, match=r"car_following.*'none', 'sumo', 'idm'"):
        SumoEnv("grid", car_following="krauss")

"""The sand env against the original's numbers (docs/original.md), row by row, through its
public API.

Each test names the table of docs/original.md and the row it checks. Maps are built here as
numpy arrays (``sand[x, y]``, y up) so the tests do not depend on the built-in maps' shapes.
Where a test needs an exact pose it uses :func:`place`, which writes the car's fields and lets
one tick with zero velocity read the world at that pose (the only place the tests touch
``env.unwrapped.car``).
"""

from __future__ import annotations

import math
import subprocess
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import traffic_dqn  # noqa: F401 - registers traffic_dqn/Sand-v0
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import INFO_KEYS, REWARD_TERMS, DrivingConfig
from traffic_dqn.sand_env.env import SandConfig, SandEnv

W, H = 800, 600
GOAL_A = (10.0, H - 10.0)
GOAL_B = (W - 10.0, 10.0)
STRAIGHT, LEFT, RIGHT = 0, 1, 2


# --- helpers -----------------------------------------------------------------------------------
def empty(width: int = W, height: int = H) -> np.ndarray:
    return np.zeros((width, height), dtype=np.uint8)


def blob_map(seed: int, strokes: int = 120, width: int = W, height: int = H) -> np.ndarray:
    """Random 20 x 20 squares of sand: road and sand in large connected patches."""
    rng = np.random.default_rng(seed)
    sand = empty(width, height)
    for x, y in rng.integers((0, 0), (width, height), size=(strokes, 2)):
        sand[max(x - 10, 0) : x + 10, max(y - 10, 0) : y + 10] = 1
    return sand


def car(env):
    return env.unwrapped.car


def position(env) -> tuple[float, float]:
    c = car(env)
    return c.x, c.y


def velocity(env) -> tuple[float, float]:
    c = car(env)
    return c.vx, c.vy


def place(env, x: float, y: float, heading: float):
    """Put the car at (x, y) facing ``heading`` and run one tick that does not move it.

    The velocity is zeroed first, so the tick's move is nil: sensors, sand test and distance are
    read at exactly (x, y), ``last_progress`` becomes the distance from there, and the velocity
    comes out along ``heading`` at the speed of the cell. Returns that tick's step tuple.
    """
    c = car(env)
    c.x, c.y, c.heading = float(x), float(y), float(heading)
    c.vx = c.vy = 0.0
    return env.step(STRAIGHT)


def along(heading: float, speed: float) -> tuple[float, float]:
    rad = math.radians(heading)
    return speed * math.cos(rad), speed * math.sin(rad)


def heading_to(frm, to) -> float:
    return math.degrees(math.atan2(to[1] - frm[1], to[0] - frm[0]))


def brute_signal(sand: np.ndarray, px: float, py: float, window: int = 20) -> float:
    """Sensors: sand in the window centred on the sensor / window**2; 1.0 near a border."""
    width, height = sand.shape
    half = window // 2
    if px < half or py < half or px > width - (window - half) or py > height - (window - half):
        return 1.0
    x0, y0 = int(px) - half, int(py) - half
    return float(np.sum(sand[x0 : x0 + window, y0 : y0 + window])) / (window * window)


def expected_o(vx: float, vy: float, dx: float, dy: float) -> float:
    """Observation: o computed another way: minus the CCW angle from v to d, / 180."""
    ccw = math.degrees(math.atan2(dy, dx) - math.atan2(vy, vx))
    ccw = (ccw + 180.0) % 360.0 - 180.0  # [-180, 180)
    return -ccw / 180.0  # (-1, 1]


def same_angle(o1: float, o2: float, tol: float = 1e-6) -> bool:
    """o1 == o2 as angles / 180 (so 1 and -1 + 1e-9 are neighbours)."""
    return abs((o1 - o2 + 1.0) % 2.0 - 1.0) < tol


def steer(obs, dead_band: float = 0.06) -> int:
    """Drive at the goal: o < 0 means the goal is to the left."""
    if obs[3] < -dead_band:
        return LEFT
    if obs[3] > dead_band:
        return RIGHT
    return STRAIGHT


# --- World -------------------------------------------------------------------------------------
def test_world_map_is_800_by_600_cells():
    """World/map: 800 x 600 cells by default, one cell per pixel; a map's shape is its size."""
    env = SandEnv()
    assert env.sand.shape == (W, H)
    assert (env.world_width, env.world_height) == (W, H)
    small = SandEnv(map=empty(300, 200))
    assert (small.world_width, small.world_height) == (300, 200)
    small.reset()
    assert position(small) == (150.0, 100.0)


def test_world_sand_is_indexed_x_y_with_y_up():
    """World/map: ``sand[x, y]`` with y growing up: a band of sand at y < 295 lies below the car.

    At the start (400, 300) heading +x the right sensor (heading - 30 deg) points down into the
    band, the left one up, and the front window (y 290..309) holds 5 sand rows of 20.
    """
    sand = empty()
    sand[:, :295] = 1
    env = SandEnv(map=sand)
    obs, info = env.reset()
    front, left, right = obs[:3]
    assert (front, left, right) == (0.25, 0.0, 1.0)
    assert info["on_obstacle"] is False
    _, reward, *_, info = place(env, 400, 100, 0)
    assert info["on_obstacle"] is True and reward == -1.0


def test_world_cell_values_one_is_sand_zero_is_road():
    """World/cell value: 1 = sand, 0 = road, read at the car's own cell ``int(x), int(y)``."""
    one = empty()
    one[406, 300] = 1  # the cell the car reaches on its first tick
    env = SandEnv(map=one)
    assert env.sand.dtype == np.uint8 and set(np.unique(env.sand)) == {0, 1}
    env.reset()
    *_, info = env.step(STRAIGHT)
    assert position(env) == (406.0, 300.0) and info["on_obstacle"] is True

    neighbours = empty()
    neighbours[405, 300] = neighbours[407, 300] = neighbours[406, 299] = neighbours[406, 301] = 1
    env = SandEnv(map=neighbours)
    env.reset()
    *_, info = env.step(STRAIGHT)
    assert info["on_obstacle"] is False
    assert SandEnv(map=neighbours.astype(bool)).sand.dtype == np.uint8


# --- Car ---------------------------------------------------------------------------------------
def test_car_starts_at_centre_heading_0_speed_6():
    """Car/start: centre of the map, heading 0 deg (+x), speed 6."""
    env = SandEnv(map=empty())
    _, info = env.reset(seed=3)
    c = car(env)
    assert (c.x, c.y, c.heading) == (400.0, 300.0, 0.0)
    assert velocity(env) == (6.0, 0.0)
    assert info["heading"] == 0.0 and info["tick"] == 0
    env.step(STRAIGHT)
    assert position(env) == (406.0, 300.0)


@pytest.mark.parametrize(("action", "heading"), [(STRAIGHT, 0.0), (LEFT, 20.0), (RIGHT, 340.0)])
def test_car_actions_rotate_0_plus_20_minus_20(action, heading):
    """Car/actions: 0 = straight, 1 = +20 deg (counter-clockwise, left), 2 = -20 deg (right)."""
    env = SandEnv(map=empty())
    env.reset()
    *_, info = env.step(action)
    assert info["heading"] == pytest.approx(heading)
    before = position(env)
    env.step(STRAIGHT)
    dx, dy = position(env)[0] - before[0], position(env)[1] - before[1]
    assert (dx, dy) == pytest.approx(along(heading, 6.0))
    assert np.sign(round(dy, 9)) == {STRAIGHT: 0, LEFT: 1, RIGHT: -1}[action]


def test_car_moves_then_rotates():
    """Car/move per tick: position += the previous tick's velocity, *then* heading += rotation."""
    env = SandEnv(map=empty())
    env.reset()
    env.step(LEFT)
    assert position(env) == (406.0, 300.0)  # moved along the old heading 0
    assert car(env).heading == pytest.approx(20.0)
    assert velocity(env) == pytest.approx(along(20.0, 6.0))  # the next move is along the new one
    env.step(RIGHT)
    assert position(env) == pytest.approx((406.0 + along(20, 6)[0], 300.0 + along(20, 6)[1]))
    assert car(env).heading == pytest.approx(0.0, abs=1e-9)


def test_car_speed_1_on_sand_6_on_road_along_new_heading():
    """Car/speed: after the move, 1 cell/tick on sand, else 6, along the *new* heading."""
    sand = empty()
    sand[408:420, :] = 1
    env = SandEnv(map=sand)
    env.reset()
    env.step(STRAIGHT)  # x = 406: road
    assert velocity(env) == (6.0, 0.0)
    *_, info = env.step(LEFT)  # x = 412: sand, heading 20
    assert info["on_obstacle"] and velocity(env) == pytest.approx(along(20.0, 1.0))
    seen = set()
    for action in [STRAIGHT, RIGHT, RIGHT, STRAIGHT] + [STRAIGHT] * 10:
        *_, info = env.step(action)
        speed = 1.0 if sand[int(car(env).x), int(car(env).y)] else 6.0
        assert info["on_obstacle"] == (speed == 1.0)
        assert velocity(env) == pytest.approx(along(car(env).heading, speed))
        seen.add(speed)
    assert seen == {1.0, 6.0}


@pytest.mark.parametrize(
    ("turns", "axis", "wall"),
    [
        ([], 0, W - 10.0),
        ([LEFT] * 9, 0, 10.0),  # heading 180
        ([LEFT] * 4, 1, H - 10.0),  # heading 80
        ([RIGHT] * 4, 1, 10.0),  # heading 280
    ],
)
def test_car_walls_clamp_at_10_with_velocity_unchanged(turns, axis, wall):
    """Car/walls: x < 10 -> 10, x > W - 10 -> W - 10, same for y; the velocity is left alone.

    Straight on from the centre the car is at x = 400 + 6k: exactly 790 after 65 ticks is *not*
    clamped (the test is strict), 796 after 66 is.
    """
    env = SandEnv(map=empty(), max_ticks=0)
    env.reset()
    for action in turns:
        env.step(action)
    heading = car(env).heading
    for _ in range(200):
        before = position(env)
        *_, info = env.step(STRAIGHT)
        moved = (before[0] + velocity(env)[0], before[1] + velocity(env)[1])
        if info["at_border"]:
            break
        assert position(env) == pytest.approx(moved)
    else:
        pytest.fail("never reached the wall")
    assert position(env)[axis] == wall
    assert 10.0 < position(env)[1 - axis] < (W, H)[1 - axis] - 10.0
    assert velocity(env) == pytest.approx(along(heading, 6.0))  # not zeroed, not reflected
    *_, info = env.step(STRAIGHT)  # still pushing into the wall
    assert info["at_border"] and position(env)[axis] == wall

    if not turns:
        env.reset()
        for tick in range(1, 67):
            *_, info = env.step(STRAIGHT)
            assert info["at_border"] == (tick == 66)
        assert position(env) == (790.0, 300.0)


# --- Sensors -----------------------------------------------------------------------------------
def test_sensor_positions_30_cells_at_0_plus_30_minus_30_deg():
    """Sensors/positions: 30 cells from the car at heading + 0 (front), +30 (left), -30 (right).

    Geometry from ``car.sensor_points``, and which observation index is which from one-cell maps.
    """
    env = SandEnv(map=empty())
    env.reset()
    env.step(LEFT)
    x, y = position(env)
    for (px, py), offset in zip(car(env).sensor_points, (0.0, 30.0, -30.0), strict=True):
        dx, dy = along(20.0 + offset, 30.0)
        assert (px, py) == pytest.approx((x + dx, y + dy))
    # From the start (400, 300): front (430, 300), left (426, 315), right (426, 285).
    for index, cell in enumerate([(438, 300), (426, 320), (426, 280)]):
        sand = empty()
        sand[cell] = 1
        obs, _ = SandEnv(map=sand).reset()
        expected = [0.0, 0.0, 0.0]
        expected[index] = 1 / 400
        assert obs[:3].tolist() == pytest.approx(expected)


def test_sensor_signal_is_window_sand_count_over_400():
    """Sensors/signal: sand cells in the 20 x 20 window centred on the sensor / 400, against a
    brute-force numpy sum over ``sand[int(x)-10 : int(x)+10, int(y)-10 : int(y)+10]``."""
    rng = np.random.default_rng(7)
    sand = (rng.random((W, H)) < 0.35).astype(np.uint8)
    env = SandEnv(map=sand, random_start=True, max_ticks=0)
    obs, _ = env.reset(seed=1)
    checked = 0
    for tick in range(400):
        if tick % 2:
            obs, *_ = place(env, *rng.uniform((0, 0), (W, H)), rng.uniform(0, 360))
        else:
            obs, *_ = env.step(int(rng.integers(3)))
        for value, (px, py) in zip(obs[:3], car(env).sensor_points, strict=True):
            assert value == np.float32(brute_signal(sand, px, py))
            checked += 0.0 < value < 1.0
    assert checked > 500  # most readings are genuine partial windows


def test_sensor_reads_1_within_10_cells_of_a_border():
    """Sensors/off the map: a sensor closer than 10 cells to any border reads 1.0."""
    env = SandEnv(map=empty())
    env.reset()
    cases = [  # (car x, car y, heading) putting the front sensor 9.5 / 10.5 cells from a border
        ((W - 39.5, 300, 0), (W - 40.5, 300, 0)),
        ((39.5, 300, 180), (40.5, 300, 180)),
        ((400, H - 39.5, 90), (400, H - 40.5, 90)),
        ((400, 39.5, 270), (400, 40.5, 270)),
    ]
    for near, inside in cases:
        obs, *_ = place(env, *near)
        assert obs[0] == 1.0, near
        obs, *_ = place(env, *inside)
        assert obs[0] == 0.0, inside


def test_sensor_odd_window_stays_on_the_map():
    """Not a row of the original (its window is 20): an odd ``sensor_window`` reads the window
    ``int(x) - w // 2 .. int(x) - w // 2 + w - 1`` and 1.0 wherever that would leave the map."""
    sand = blob_map(3)
    env = SandEnv(map=sand, sensor_window=21)
    env.reset()
    rng = np.random.default_rng(0)
    poses = [(W - 40.0, 300, 0), (400, H - 40.0, 90), (40.0, 300, 180), (400, 40.0, 270)]
    poses += [(*rng.uniform((0, 0), (W, H)), rng.uniform(0, 360)) for _ in range(300)]
    for pose in poses:
        obs, *_ = place(env, *pose)
        for value, (px, py) in zip(obs[:3], car(env).sensor_points, strict=True):
            assert value == np.float32(brute_signal(sand, px, py, window=21))


# --- Observation -------------------------------------------------------------------------------
def test_observation_is_front_left_right_o_minus_o():
    """Observation: ``[front, left, right, o, -o]`` (float32), sensors and o after the move;
    o from the car's velocity to (goal - car), in (-1, 1]."""
    env = SandEnv(map=blob_map(1), random_start=True)
    obs, _ = env.reset(seed=5)
    rng = np.random.default_rng(5)
    for _ in range(500):
        assert obs.shape == (5,) and obs.dtype == np.float32
        c = car(env)
        assert obs[:3].tolist() == np.float32(c.signals).tolist()
        o = expected_o(c.vx, c.vy, c.goal[0] - c.x, c.goal[1] - c.y)
        assert same_angle(float(obs[3]), o)
        assert obs[4] == -obs[3]
        assert -1.0 < obs[3] <= 1.0
        obs, *_ = env.step(int(rng.integers(3)))


def test_observation_o_negative_left_zero_ahead_range():
    """Observation/o: negative when the goal is to the left, 0 dead ahead, 1 (not -1) dead behind.

    A purpose-built world: 800 x 200 with goal_margin 100 puts A = (100, 100) level with the start
    (400, 100), directly behind it. Reading of the range: exact in float64; o is stored as float32,
    which rounds an o within ~3e-8 of -1 to -1.0 (the goal a hair left of dead behind).
    """
    env = SandEnv(map=empty(800, 200), goal_margin=100)
    obs, _ = env.reset()
    assert obs[3] == 1.0 and obs[4] == -1.0
    obs, *_ = env.step(LEFT)  # heading 20: the goal at 160 deg counter-clockwise, to the left
    assert obs[3] == pytest.approx(-160 / 180) and obs[3] < 0
    env.reset()
    obs, *_ = env.step(RIGHT)  # heading -20: the goal to the right
    assert obs[3] == pytest.approx(160 / 180) and obs[3] > 0
    # flip_distance 350: A (306 away after one tick) is reached, B = (700, 100) is dead ahead.
    env = SandEnv(map=empty(800, 200), goal_margin=100, flip_distance=350)
    env.reset()
    obs, *_, info = env.step(STRAIGHT)
    assert info["goal_reached"] and car(env).goal == (700.0, 100.0)
    assert obs[3] == 0.0 and obs[4] == 0.0


# --- Reward ------------------------------------------------------------------------------------
def fired(info) -> str:
    term = info["reward_term"]
    others = {t: v for t, v in info["rewards"].items() if t != term}
    assert set(info["rewards"]) == set(REWARD_TERMS) and set(others.values()) == {0.0}
    return term


def test_reward_sand_is_minus_1():
    """Reward/sand: the car's cell is sand -> -1 (and speed 1), even when it got closer."""
    env = SandEnv(map=np.ones((W, H), dtype=np.uint8))
    env.reset()
    place(env, 400, 300, heading_to((400, 300), GOAL_A))
    _, reward, *_, info = env.step(STRAIGHT)
    assert info["distance"] < math.hypot(400 - GOAL_A[0], 300 - GOAL_A[1])  # closer...
    assert reward == -1.0 and fired(info) == "obstacle"  # ...but on sand
    assert info["rewards"]["obstacle"] == -1.0 and math.hypot(*velocity(env)) == pytest.approx(1.0)


def test_reward_closer_on_road_is_plus_0_1():
    """Reward/closer: road, distance to the goal strictly smaller than last tick's -> +0.1."""
    env = SandEnv(map=empty())
    env.reset()
    *_, before = place(env, 400, 300, heading_to((400, 300), GOAL_A))
    _, reward, *_, info = env.step(STRAIGHT)
    assert info["distance"] < before["distance"]
    assert reward == pytest.approx(0.1) and fired(info) == "closer"
    assert info["rewards"]["closer"] == reward


def test_reward_otherwise_on_road_is_minus_0_2():
    """Reward/otherwise: road and not strictly closer (farther, or exactly as far) -> -0.2."""
    env = SandEnv(map=empty())
    env.reset()
    env.step(STRAIGHT)
    _, reward, *_, info = env.step(STRAIGHT)  # heading +x, away from A (top-left)
    assert reward == pytest.approx(-0.2) and fired(info) == "away"
    *_, before = place(env, 400, 300, 45)
    _, reward, *_, info = place(env, 400, 300, 45)  # the same distance again: not strictly smaller
    assert info["distance"] == before["distance"]
    assert reward == pytest.approx(-0.2) and fired(info) == "away"
    assert info["rewards"]["away"] == reward


def test_reward_border_is_minus_1_overriding():
    """Reward/border: clamped at a border -> -1, overriding closer and sand alike."""
    env = SandEnv(map=empty())
    env.reset()
    *_, before = place(env, 300, H - 11.5, 160)  # up-left, towards A, crossing y = H - 10
    _, reward, *_, info = env.step(STRAIGHT)
    assert info["distance"] < before["distance"] and not info["on_obstacle"]  # would be closer
    assert info["at_border"] and position(env)[1] == H - 10.0
    assert reward == -1.0 and fired(info) == "border" and info["rewards"]["border"] == -1.0

    env = SandEnv(map=np.ones((W, H), dtype=np.uint8))
    env.reset()
    place(env, 10.5, 300, 180)  # on sand: speed 1 takes it to x = 9.5
    _, reward, *_, info = env.step(STRAIGHT)
    assert info["on_obstacle"] and info["at_border"] and position(env)[0] == 10.0
    assert reward == -1.0 and fired(info) == "border"


def test_reward_first_is_minus_0_2():
    """Reward: the remembered distance starts at 0, so the first reward is -0.2, even when the
    first tick gets closer to the goal.

    goal_margin 500 is a purpose-built world where A = (500, 100) lies ahead-right of the start.
    """
    for action in (STRAIGHT, LEFT, RIGHT):
        env = SandEnv(map=empty())
        env.reset()
        _, reward, *_, info = env.step(action)
        assert reward == pytest.approx(-0.2) and fired(info) == "away"
    env = SandEnv(map=empty(), goal_margin=500)
    _, start = env.reset()
    _, reward, *_, info = env.step(STRAIGHT)
    assert info["distance"] < start["distance"] and reward == pytest.approx(-0.2)
    _, reward, *_ = env.step(STRAIGHT)
    assert reward == pytest.approx(0.1)


# --- Goal --------------------------------------------------------------------------------------
def test_goal_a_top_left_b_bottom_right():
    """Goal/A, B: A = (10, H - 10), B = (W - 10, 10); the car drives to A first."""
    env = SandEnv(map=empty())
    assert (env.goal_a, env.goal_b) == (GOAL_A, GOAL_B)
    env.reset()
    assert car(env).goal == GOAL_A
    small = SandEnv(map=empty(300, 200))
    assert (small.goal_a, small.goal_b) == ((10.0, 190.0), (290.0, 10.0))


def test_goal_flips_when_distance_below_100():
    """Goal/flip: distance < 100 (strictly) makes the goal the other one, (W - gx, H - gy)."""
    env = SandEnv(map=empty())
    env.reset()
    *_, info = place(env, GOAL_A[0] + 100, GOAL_A[1], 0)  # exactly 100: no flip
    assert info["distance"] == 100.0 and not info["goal_reached"] and car(env).goal == GOAL_A
    *_, info = place(env, GOAL_A[0] + 99.5, GOAL_A[1], 0)
    assert info["goal_reached"] and car(env).goal == GOAL_B and info["goals_reached"] == 1

    obs, _ = env.reset()
    flips = 0
    for _ in range(2000):
        goal = car(env).goal
        obs, *_, info = env.step(steer(obs))
        assert info["goal_reached"] == (info["distance"] < 100.0)
        if info["goal_reached"]:
            flips += 1
            assert car(env).goal == (W - goal[0], H - goal[1])
        assert info["goals_reached"] == flips
        if flips == 3:
            break
    assert flips == 3  # A, B, A


def test_goal_remembered_distance_refers_to_old_goal_after_flip():
    """Goal/episodes: on the tick after a flip the remembered distance is still the old goal's,
    so driving straight at the new goal scores -0.2 once, then +0.1."""
    env = SandEnv(map=empty())
    env.reset()
    start = (70.0, 520.0)  # 92 cells from A
    *_, info = place(env, *start, heading_to(start, GOAL_B))
    assert info["goal_reached"] and car(env).goal == GOAL_B
    old_distance = info["distance"]
    _, reward, *_, info = env.step(STRAIGHT)
    assert info["distance"] < math.hypot(GOAL_B[0] - start[0], GOAL_B[1] - start[1])  # closer to B
    assert info["distance"] > old_distance and reward == pytest.approx(-0.2)
    _, reward, *_ = env.step(STRAIGHT)
    assert reward == pytest.approx(0.1)


def test_goal_margin_20_course_version():
    """Goal/A: the course version's (20, H - 20) and (W - 20, 20) with ``goal_margin=20``."""
    env = SandEnv(map=empty(), goal_margin=20)
    assert (env.goal_a, env.goal_b) == ((20.0, H - 20.0), (W - 20.0, 20.0))
    obs, _ = env.reset()
    assert car(env).goal == (20.0, H - 20.0)
    assert same_angle(float(obs[3]), expected_o(6.0, 0.0, 20.0 - 400.0, H - 20.0 - 300.0))
    *_, info = place(env, 20.0 + 99.0, H - 20.0, 0)
    assert info["goal_reached"] and car(env).goal == (W - 20.0, 20.0)
    assert SandConfig().goal_margin == 10.0  # the original's is the default


# --- Episodes ----------------------------------------------------------------------------------
def test_episodes_never_terminate():
    """Goal/episodes: none; the task is continuous (terminated is always False)."""
    env = SandEnv(map=blob_map(2), random_start=True, max_ticks=0)
    rng = np.random.default_rng(0)
    for seed in range(3):
        env.reset(seed=seed)
        for _ in range(1500):
            _, _, terminated, truncated, _ = env.step(int(rng.integers(3)))
            assert terminated is False and truncated is False


def test_truncation_at_max_ticks_and_0_never():
    """``max_ticks`` truncates (default 10,000, a training convenience); 0 means never."""
    assert DrivingConfig().max_ticks == 10_000
    for max_ticks in (50, 10_000):
        env = SandEnv(map=empty(), max_ticks=max_ticks)
        env.reset()
        for tick in range(1, max_ticks + 1):
            *_, terminated, truncated, info = env.step(tick % 3)
            assert truncated == (tick == max_ticks) and not terminated and info["tick"] == tick
    env = SandEnv(map=empty(), max_ticks=0)
    env.reset()
    assert not any(env.step(tick % 3)[3] for tick in range(20_000))


# --- info and docs -----------------------------------------------------------------------------
def test_info_has_exactly_the_documented_keys():
    """``info`` carries exactly ``driving.INFO_KEYS`` at reset and every step."""
    env = SandEnv(map=blob_map(4))
    _, info = env.reset()
    assert set(info) == set(INFO_KEYS)
    assert set(info["rewards"]) == set(REWARD_TERMS)
    assert info["reward_term"] not in REWARD_TERMS and not any(info["rewards"].values())
    for tick in range(200):
        *_, info = env.step(tick % 3)
        assert set(info) == set(INFO_KEYS)


def test_info_rewards_carry_the_fired_term():
    """``info["rewards"]``: the fired term's value, 0.0 for the others; every term fires."""
    seen = set()
    env = SandEnv(map=blob_map(5, strokes=300), max_ticks=0)
    for seed in range(4):
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        for tick in range(600):
            action = steer(obs) if seed % 2 else (STRAIGHT if tick < 80 else int(rng.integers(3)))
            obs, reward, *_, info = env.step(action)
            term = fired(info)
            assert term in REWARD_TERMS and info["rewards"][term] == reward
            assert reward == getattr(env.driving, f"reward_{term}")
            seen.add(term)
    assert seen == set(REWARD_TERMS)


# --- Gymnasium ---------------------------------------------------------------------------------
def test_gymnasium_check_env_passes():
    """``check_env`` on the raw env and on ``gymnasium.make(...)``'s unwrapped env."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        made = gym.make("traffic_dqn/Sand-v0", map=empty(), render_mode="rgb_array")
        check_env(made.unwrapped)
        made.close()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(SandEnv(map=blob_map(6)))  # no spec: it cannot try the other render modes
    assert all("spec" in str(w.message) for w in caught)
    wrapped = gym.make("traffic_dqn/Sand-v0", map="task2")
    obs, _ = wrapped.reset(seed=0)
    assert wrapped.observation_space.contains(obs)
    assert wrapped.step(0)[0].shape == (5,)


def trajectory(env, seed, actions):
    obs, info = env.reset(seed=seed)
    out = [(obs.tobytes(), None, info)]
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        out.append((obs.tobytes(), reward, info, terminated, truncated))
    return out


@pytest.mark.parametrize("random_start", [False, True])
def test_same_seed_same_actions_same_trajectory(random_start):
    """Determinism: the same seed and actions give identical trajectories."""
    actions = np.random.default_rng(0).integers(0, 3, 500).tolist()
    runs = [
        trajectory(SandEnv(map=blob_map(8), random_start=random_start), 42, actions)
        for _ in range(2)
    ]
    assert runs[0] == runs[1]
    made = gym.make("traffic_dqn/Sand-v0", map=blob_map(8), random_start=random_start)
    assert trajectory(made, 42, actions) == runs[0]


def test_different_seeds_differ_with_random_start():
    """random_start draws a road cell and a heading from the reset seed; options work too."""
    sand = blob_map(9)
    env = SandEnv(map=sand, random_start=True)
    starts = set()
    for seed in range(6):
        env.reset(seed=seed)
        c = car(env)
        assert sand[int(c.x), int(c.y)] == 0 and 10 <= c.x <= W - 10 and 10 <= c.y <= H - 10
        assert 0.0 <= c.heading < 360.0
        assert velocity(env) == pytest.approx(along(c.heading, 6.0))
        starts.add((c.x, c.y, c.heading))
    assert len(starts) == 6
    env = SandEnv(map=sand)
    env.reset(seed=0, options={"random_start": True})
    assert position(env) != (400.0, 300.0)
    with pytest.raises(ConfigError, match="random_start"):
        env.reset(options={"random_starts": True})


def test_random_goals_are_road_cells_far_apart_drawn_from_the_seed():
    sand = blob_map(9)
    env = SandEnv(map=sand, random_goals=True, max_ticks=0)
    pairs = []
    for seed in (0, 1, 2, 0):
        env.reset(seed=seed)
        a, b = env.goal_a, env.goal_b
        for x, y in (a, b):
            assert sand[int(x), int(y)] == 0 and 10 <= x <= W - 10 and 10 <= y <= H - 10
        assert math.hypot(a[0] - b[0], a[1] - b[1]) >= 300
        assert car(env).goal == a
        pairs.append((a, b))
    assert len(set(pairs[:3])) == 3 and pairs[3] == pairs[0]
    env.reset(seed=3, options={"random_goals": False})  # back to the map's corners
    assert (env.goal_a, env.goal_b) == ((10, H - 10), (W - 10, 10))
    with pytest.raises(ConfigError, match=r"valid: \['random_start', 'random_goals'\]"):
        env.reset(options={"random_goal": True})


def test_unknown_config_key_lists_valid_keys():
    """Strict config: an unknown key is a ConfigError naming every valid key."""
    valid = list(SandConfig.__dataclass_fields__) + list(DrivingConfig.__dataclass_fields__)
    for build in (
        lambda: SandEnv(map=empty(), road_sped=6),
        lambda: gym.make("traffic_dqn/Sand-v0", map=empty(), road_sped=6),
    ):
        with pytest.raises(ConfigError) as err:
            build()
        message = str(err.value)
        assert "road_sped" in message and "road_speed" in message
        assert all(key in message for key in valid)
    with pytest.raises(ConfigError):
        SandEnv(map=empty(), render_mode="ascii")


# --- Rendering ---------------------------------------------------------------------------------
def test_render_rgb_array_headless_shows_car_sensors_and_sand():
    """rgb_array: an (H, W, 3) uint8 frame, map y up drawn screen y down."""
    from traffic_dqn import render

    sand = empty()
    sand[50:150, 20:80] = 1  # bottom-left: screen rows 520..579
    env = SandEnv(map=sand, render_mode="rgb_array")
    env.reset()
    assert SandEnv(map=sand).render() is None  # no render_mode: nothing drawn
    place(env, 200, 450, 0)
    frame = env.render()
    assert frame.shape == (H, W, 3) and frame.dtype == np.uint8

    def pixel(x, y):  # map coordinates -> the frame's pixel
        return tuple(frame[int(round(H - y)), int(round(x))])

    assert pixel(200, 450) == render.CAR
    assert pixel(200, H - 450) == render.ROAD  # where an unflipped drawing would put it
    for (px, py), colour in zip(car(env).sensor_points, render.SENSOR_COLOURS, strict=True):
        assert pixel(px, py) == colour
    assert pixel(100, 50) == render.SAND and pixel(100, H - 50) == render.ROAD
    env.close()


def test_pygame_not_imported_without_rendering():
    """Creating and stepping the env (no render_mode) never imports pygame."""
    code = (
        "import sys, gymnasium as gym, traffic_dqn\n"
        "from traffic_dqn.sand_env.env import SandEnv\n"
        "env = SandEnv(map='task2'); env.reset(seed=0)\n"
        "for i in range(50): env.step(i % 3)\n"
        "made = gym.make('traffic_dqn/Sand-v0'); made.reset(); made.step(0)\n"
        "assert 'pygame' not in sys.modules, 'pygame was imported'\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


# --- everything at once: an independent simulator of the original -----------------------------
def spec_reference(sand: np.ndarray, actions) -> list[tuple[list[float], float]]:
    """The original's tick written out directly (numpy sums, Kivy's angle), as (observation,
    reward).

    The heading is kept modulo 360 like the env; that changes no decision, only the float bits.
    """
    width, height = sand.shape
    x, y, heading, vx, vy = width / 2, height / 2, 0.0, 6.0, 0.0
    gx, gy = 10.0, height - 10.0
    last_distance = 0.0
    out = []
    for action in actions:
        x, y = x + vx, y + vy
        heading = (heading + (0.0, 20.0, -20.0)[action]) % 360.0
        signals = [
            brute_signal(sand, x + 30 * math.cos(rad), y + 30 * math.sin(rad))
            for rad in (math.radians(heading + off) for off in (0.0, 30.0, -30.0))
        ]
        distance = math.sqrt((x - gx) ** 2 + (y - gy) ** 2)
        if sand[int(x), int(y)] > 0:
            speed, reward = 1.0, -1.0
        else:
            speed, reward = 6.0, (0.1 if distance < last_distance else -0.2)
        vx, vy = speed * math.cos(math.radians(heading)), speed * math.sin(math.radians(heading))
        if x < 10:
            x, reward = 10.0, -1.0
        if x > width - 10:
            x, reward = width - 10.0, -1.0
        if y < 10:
            y, reward = 10.0, -1.0
        if y > height - 10:
            y, reward = height - 10.0, -1.0
        if distance < 100:
            gx, gy = width - gx, height - gy
        last_distance = distance
        dx, dy = gx - x, gy - y
        o = -(180 / math.pi) * math.atan2(vx * dy - vy * dx, vx * dx + vy * dy) / 180.0
        o = 1.0 if o <= -1.0 else o
        out.append((signals + [o, -o], reward))
    return out


def test_matches_an_independent_spec_simulation():
    """All rows together: 3,000 ticks on a sandy map agree with the original's tick."""
    sand = blob_map(11, strokes=250)
    rng = np.random.default_rng(11)
    env = SandEnv(map=sand, max_ticks=0)
    obs, _ = env.reset()
    actions = []
    for _ in range(3000):  # mostly goal-seeking, so the car crosses the map and flips goals
        action = steer(obs) if rng.random() < 0.7 else int(rng.integers(3))
        actions.append(action)
        obs, reward, *_, info = env.step(action)
        actions[-1] = (action, obs, reward, info["goals_reached"])
    assert actions[-1][3] >= 2
    expected = spec_reference(sand, [a for a, *_ in actions])
    for (_, obs, reward, _), (ref_obs, ref_reward) in zip(actions, expected, strict=True):
        assert reward == pytest.approx(ref_reward)
        assert obs[:3].tolist() == np.float32(ref_obs[:3]).tolist()
        assert same_angle(float(obs[3]), ref_obs[3]) and same_angle(float(obs[4]), ref_obs[4])


@pytest.mark.parametrize("action", [-1, 3, 1.5])
def test_an_invalid_action_is_refused(action):
    env = SandEnv(map="task1")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action must be 0"):
        env.step(action)


# --- editing the map and moving the car (the app's doors) --------------------------------------
def test_paint_and_clear_are_seen_from_the_next_tick_on():
    env = SandEnv(map=empty(), max_ticks=0)
    env.reset(seed=0)
    ahead = (env.car.x + 6 + 30, env.car.y)  # the front sensor's point after the next move
    env.paint([ahead], 20, 1)
    assert env.sand[int(ahead[0]), int(ahead[1])] == 1 and env.car.signals == (0.0, 0.0, 0.0)
    obs, *_ = env.step(0)
    assert obs[0] == 1.0 and obs[1] < 1.0
    env.paint([(0, 0), (W - 1, 0)], 20, 1)  # a stroke along the bottom edge, no gaps
    assert env.sand[:, :10].all()
    env.clear_sand()
    assert env.sand.sum() == 0
    obs, *_ = env.step(0)
    assert obs[0] == 0.0


def test_swap_map_keeps_the_car_inside_and_its_goal_end_and_refuses_a_map_that_does_not_fit():
    env = SandEnv(map=empty(1600, 1200), max_ticks=0)
    env.reset(seed=0)
    env.place_car(1500.0, 1100.0)
    env.step(0)
    env.car.goal = env.goal_b
    env.swap_map(blob_map(3))
    assert env.sand.shape == (W, H) and env.goal_b == (W - 10, 10)
    assert (env.car.x, env.car.y) == (W - 10, H - 10) and env.car.goal == env.goal_b
    env.step(1)
    bad = SandEnv(map=empty(1600, 1200), goal_a=(1500.0, 1100.0))
    bad.reset(seed=0)
    before = bad.sand
    with pytest.raises(ConfigError, match="goal_a"):
        bad.swap_map(empty())
    assert bad.sand.shape == before.shape and bad.goal_a == (1500.0, 1100.0)


def test_place_car_moves_it_within_the_border_and_turns_its_velocity():
    env = SandEnv(map=empty(), max_ticks=0)
    env.reset(seed=0)
    env.place_car(-50.0, 300.0, heading=90.0)
    assert (env.car.x, env.car.y, env.car.heading) == (10.0, 300.0, 90.0)
    assert env.car.vx == pytest.approx(0.0, abs=1e-12) and env.car.vy == pytest.approx(6.0)
    *_, info = env.step(0)
    assert (info["x"], info["y"]) == pytest.approx((10.0, 306.0))

"""The compiled SUMO sensing (``traffic_dqn.sumo_env.geometry``): CPython's hypot to the last
bit, sensor windows against a brute-force count, and seeded ``SumoBatch`` traces against the
ones recorded before the sensing was compiled.

The reference traces (``data/sumo_batch_traces.json``) were recorded with the per-ego Python
sensing of commit f836f6f (SUMO 1.28.0, numpy 2.4.6): one digest per tick of everything
``reset`` and ``step`` return (their ``info`` as that code reported it: :func:`as_recorded`).
Re-record them (``python -m tests.worlds.test_sumo_sensing``) only for a change meant to alter what
the cars see or do.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys

import numpy as np
import pytest

from tests.helpers import DATA
from traffic_dqn.grid import ObstacleGrid
from traffic_dqn.sumo_env.geometry import cpython_hypot, sense
from traffic_dqn.sumo_env.multi import SumoBatch

REFERENCE = DATA / "sumo_batch_traces.json"
#: (egos, ticks): K = 8 and K = 32 on the grid with 60 vehicles, episodes of 100 ticks
TRACES = ((8, 300), (32, 200))


def testcpython_hypot_is_cpythons_to_the_last_bit():
    rng = np.random.default_rng(0)
    for scale in (1e-300, 1e-3, 1.0, 50.0, 3000.0, 1e300):
        xs, ys = rng.normal(0, scale, 20_000), rng.normal(0, scale, 20_000)
        xs[:100] = 0.0
        assert all(cpython_hypot(x, y) == math.hypot(x, y) for x, y in zip(xs, ys, strict=True))
    for x, y in ((0.0, 0.0), (math.inf, math.nan), (-3.0, 4.0), (math.nan, 1.0)):
        assert cpython_hypot(x, y) == math.hypot(x, y) or math.isnan(math.hypot(x, y))


def brute_share(road: np.ndarray, px: float, py: float, window: int, vehicles, vehicle_half,
                cars, car_half, lanes=None, heading: float = 0.0) -> float:
    """The sensor's definition, cell by cell: off the road, or on it under the footprint of a
    vehicle (or car) whose centre lies within the window's reach of the sensor point, or (with
    ``lanes``, the lanes' directions) on a lane more than 135 deg against ``heading``."""
    half = window // 2
    width, height = road.shape
    if px < half or py < half or px > width - (window - half) or py > height - (window - half):
        return 1.0
    x0, y0 = int(px) - half, int(py) - half
    count = 0
    for a in range(window):
        for b in range(window):
            cx, cy = x0 + a + 0.5, y0 + b + 0.5
            if not road[x0 + a, y0 + b]:
                count += 1
                continue
            if lanes is not None:
                direction = math.atan2(lanes[1][x0 + a, y0 + b], lanes[0][x0 + a, y0 + b])
                if (lanes[0][x0 + a, y0 + b] or lanes[1][x0 + a, y0 + b]) and abs(
                        (direction - heading + math.pi) % (2 * math.pi) - math.pi) > 0.75 * math.pi:
                    count += 1
                    continue
            for rows, (hl, hw) in ((vehicles, vehicle_half), (cars, car_half)):
                for vx, vy, vh in rows:
                    if math.hypot(vx - px, vy - py) > window / math.sqrt(2) + math.hypot(hl, hw):
                        continue
                    dx, dy = cx - vx, cy - vy
                    along = dx * math.cos(vh) + dy * math.sin(vh)
                    across = dy * math.cos(vh) - dx * math.sin(vh)
                    if abs(along) <= hl and abs(across) <= hw:
                        count += 1
                        break
                else:
                    continue
                break
    return count / window**2


@pytest.mark.parametrize("directions", [False, True], ids=["lanes", "lanes with directions"])
def test_sensor_windows_count_off_road_and_covered_road_cells(directions):
    rng = np.random.default_rng(1)
    width, height, window = 160, 120, 20
    road = np.zeros((width, height), dtype=bool)
    road[20:140, 40:70] = road[60:90, 10:110] = True  # a crossing
    table = ObstacleGrid(~road).table()
    lane_x, lane_y = np.zeros((0, 0)), np.zeros((0, 0))
    if directions:  # both ways along each street, none where they cross (a junction)
        lane_x, lane_y = np.zeros((width, height)), np.zeros((width, height))
        lane_x[20:140, 40:55], lane_x[20:140, 55:70] = 1.0, -1.0
        lane_y[60:75, 10:110], lane_y[75:90, 10:110] = -1.0, 1.0
        lane_x[60:90, 40:70] = lane_y[60:90, 40:70] = 0.0
    vehicle_half, car_half = (10.0, 3.6), (10.0, 5.0)
    offsets = np.radians([0.0, 30.0, -30.0])
    against = 0
    for _ in range(30):
        poses = np.column_stack([rng.uniform(0, width, 3), rng.uniform(0, height, 3),
                                 rng.uniform(0, 2 * math.pi, 3)])
        vehicles = np.column_stack([rng.uniform(40, 120, 6), rng.uniform(30, 90, 6),
                                    rng.uniform(0, 2 * math.pi, 6)])
        starts, seen = np.array([0, 3, 6, 6]), np.arange(6)  # car 2 sees no vehicle
        signals, points = np.empty((3, 3)), np.empty((3, 3, 2))
        touching = np.empty(3, dtype=bool)
        sense(poses, np.arange(3), vehicles, starts, seen, vehicle_half, 1e9, offsets, 30.0,
              window, width, height, table, road, car_half, lane_x, lane_y, signals, points,
              touching)
        for k in range(3):
            others = np.delete(poses, k, axis=0)
            for s in range(3):
                px, py = points[k, s]
                assert (px, py) == (poses[k, 0] + 30.0 * math.cos(poses[k, 2] + offsets[s]),
                                    poses[k, 1] + 30.0 * math.sin(poses[k, 2] + offsets[s]))
                mine = vehicles[seen[starts[k]:starts[k + 1]]]
                assert signals[k, s] == brute_share(
                    road, px, py, window, mine, vehicle_half, others, car_half,
                    (lane_x, lane_y) if directions else None, poses[k, 2])
                against += signals[k, s] != brute_share(road, px, py, window, mine,
                                                        vehicle_half, others, car_half)
    assert (against > 0) == directions  # the directions made some windows darker


def test_an_obstacle_away_from_the_car_is_where_it_would_touch_another_vehicle():
    """``_obstacle_at`` at a point other than the car's own: off the road, or where the car (at
    its heading) would touch another vehicle, here the batch's other ego."""
    batch = SumoBatch(2, "grid", vehicles=0, warmup_s=0.0, random_start=True)
    try:
        batch.reset(seed=0)
        ego, other = batch.egos
        x, y, heading = ego.roadmap.pose_on_edge("D0C0", 40.0)
        rad, speed = math.radians(heading), other.driving.road_speed
        other.car.x, other.car.y, other.car.heading = x, y, heading
        other.car.vx, other.car.vy = speed * math.cos(rad), speed * math.sin(rad)
        batch.step(np.array([0, 0]))
        there = (other.car.x, other.car.y)
        clear = ego.roadmap.pose_on_edge("D0C0", 140.0)[:2]  # the same road, 25 m on
        assert not ego.roadmap.off_road(*there) and not ego.roadmap.off_road(*clear)
        assert math.dist(there, (ego.car.x, ego.car.y)) > 30  # away from the car itself
        assert ego._obstacle_at(*there)
        assert not ego._obstacle_at(*clear)
    finally:
        batch.close()


def digest(*arrays_and_info) -> str:
    """A short hash of the arrays and every info array, keys in sorted order."""
    h = hashlib.sha256()
    for item in arrays_and_info:
        if isinstance(item, dict):
            for key in sorted(item):
                value = item[key]
                h.update(digest(value).encode() if isinstance(value, dict)
                         else np.ascontiguousarray(value).tobytes())
        else:
            h.update(np.ascontiguousarray(item).tobytes())
    return h.hexdigest()[:16]


def as_recorded(info: dict) -> dict:
    """``info`` as the recorded code reported it: it had no ``collision`` term, its obstacle
    term fired for a touch too (at the same reward, as the default ``reward_collision``)."""
    collision = SumoBatch.reward_terms.index("collision")
    rewards = dict(info["rewards"])
    rewards["obstacle"] = rewards["obstacle"] + rewards.pop("collision")
    term = np.where(info["reward_term"] == collision, SumoBatch.reward_terms.index("obstacle"),
                    info["reward_term"])
    return {**info, "rewards": rewards, "reward_term": term}


def batch_trace(n_cars: int, ticks: int) -> list[str]:
    """Per tick, a digest of what a seeded SumoBatch returned; finished egos are reset as a
    trainer does (``mask``, no seed), and every 75 ticks a few are reset with a seed."""
    batch = SumoBatch(n_cars, "grid", vehicles=60, random_start=True, max_ticks=100)
    try:
        rng = np.random.default_rng(n_cars)
        obs, info = batch.reset(seed=n_cars)
        digests = [digest(obs, as_recorded(info))]
        for tick in range(1, ticks + 1):
            obs, reward, terminated, truncated, info = batch.step(rng.integers(3, size=n_cars))
            digests.append(digest(obs, reward, terminated, truncated, as_recorded(info)))
            done = terminated | truncated
            if tick % 75 == 0:
                done |= rng.random(n_cars) < 0.25
                seed = tick
            else:
                seed = None
            if done.any():
                obs, info = batch.reset(seed=seed, mask=done)
                digests.append(digest(obs, as_recorded(info)))
    finally:
        batch.close()
    return digests


@pytest.mark.parametrize(("n_cars", "ticks"), TRACES)
def test_batch_traces_are_the_ones_recorded_before_compiling_the_sensing(n_cars, ticks):
    recorded = json.loads(REFERENCE.read_text())[f"K={n_cars}"]
    trace = batch_trace(n_cars, ticks)
    first = next((i for i, (a, b) in enumerate(zip(trace, recorded, strict=True)) if a != b),
                 None)
    assert first is None, f"K = {n_cars}: the trace departs from the recorded one at entry {first}"


if __name__ == "__main__":  # re-record the reference traces
    REFERENCE.parent.mkdir(exist_ok=True)
    REFERENCE.write_text(json.dumps({f"K={k}": batch_trace(k, t) for k, t in TRACES}, indent=0)
                         + "\n")
    print(f"wrote {REFERENCE}", file=sys.stderr)

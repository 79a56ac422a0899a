"""K egos in one SUMO simulation (``SumoBatch``) against real SUMO: the batch-world contract, one
ego drives exactly as ``Sumo-v0``, egos see and touch each other, resets, reproducibility and bad
input. libsumo runs one simulation per process: every test closes its batch (the fixture)."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from traffic_dqn.config import ConfigError
from traffic_dqn.driving import INFO_KEYS, TRAFFIC_REWARD_TERMS
from traffic_dqn.sumo_env import multi
from traffic_dqn.sumo_env.env import SumoEnv
from traffic_dqn.sumo_env.multi import SumoBatch, footprints_touch
from traffic_dqn.sumo_env.scenario import SumoError

TRAFFIC = {"vehicles": 30, "warmup_s": 5.0}


@pytest.fixture
def make_batch():
    """``make_batch(n_cars, **kwargs)`` -> a SumoBatch, closed after the test."""
    opened = []

    def make(n_cars, scenario="grid", **kwargs):
        batch = SumoBatch(n_cars, scenario, **kwargs)
        opened.append(batch)
        return batch

    yield make
    for batch in opened:
        batch.close()


def drive(batch: SumoBatch, seed: int | None, ticks: int, actions_seed: int = 1):
    """Observations, rewards and positions of every ego over ``ticks`` seeded random actions."""
    obs, info = batch.reset(seed=seed)
    rows = [np.concatenate([obs.ravel(), info["x"], info["y"]])]
    rng = np.random.default_rng(actions_seed)
    for _ in range(ticks):
        obs, reward, _, _, info = batch.step(rng.integers(3, size=batch.n_cars))
        rows.append(np.concatenate([obs.ravel(), reward, info["x"], info["y"],
                                    info["collisions"]]))
    return np.concatenate(rows)


# --- the contract ----------------------------------------------------------------------------
def test_arrays_and_info_follow_the_batch_world_contract(make_batch):
    batch = make_batch(8, random_start=True, max_ticks=3, **TRAFFIC)
    assert batch.n_cars == 8 and batch.seconds_per_tick == pytest.approx(0.1)
    assert batch.observation_space.shape == (5,) and batch.action_space.n == 3
    obs, info = batch.reset(seed=0)
    assert obs.shape == (8, 5) and obs.dtype == np.float32
    assert all(batch.observation_space.contains(row) for row in obs)
    assert set(info) == set(INFO_KEYS) | {"collision", "collisions", "speed"}
    assert (info["reward_term"] == -1).all() and info["reward_term"].dtype == np.int64
    for _ in range(3):
        obs, reward, terminated, truncated, info = batch.step(np.zeros(8, dtype=np.int64))
    assert reward.shape == (8,) and reward.dtype == np.float32
    assert terminated.dtype == truncated.dtype == bool
    assert truncated.all() and not terminated.any()  # max_ticks = 3
    assert (info["tick"] == 3).all()
    terms = np.array(TRAFFIC_REWARD_TERMS)[info["reward_term"]]
    assert set(info["rewards"]) == set(TRAFFIC_REWARD_TERMS)
    for k in range(8):
        assert info["rewards"][terms[k]][k] == reward[k]
        assert sum(info["rewards"][t][k] for t in TRAFFIC_REWARD_TERMS) == reward[k]
    assert info["on_obstacle"].dtype == bool and info["collision"].dtype == bool
    assert (batch.step(np.zeros(8, dtype=np.int64))[4]["tick"] == 4).all()  # drives on


#: every rule of the world that a traffic posing turns on (SumoConfig's docstring)
RULES = {"sumo_sees_speed": True, "free_start": True, "road_raster": "lanes",
         "wrong_way_obstacle": True, "car_following": "sumo", "yield_horizon_s": 2.0,
         "stop_at_red": True, "sensor_horizon_s": 1.5, "car_size_m": (5.0, 1.8)}


@pytest.mark.parametrize("rules", [{}, RULES], ids=["today", "rules"])
def test_one_ego_drives_exactly_as_sumo_v0(make_batch, rules):
    """The batch of one is the scalar env: same seed, same actions, same everything, under
    today's rules and the traffic posing's (one implementation of each rule)."""
    for random_start in (False, True):
        env = SumoEnv("grid", random_start=random_start, **TRAFFIC, **rules)
        try:
            rows = []
            for seed in (4, None):
                obs, info = env.reset(seed=seed)
                rows.append(np.append(obs, (info["x"], info["y"])))
                for action in np.random.default_rng(1).integers(3, size=120):
                    obs, reward, _, _, info = env.step(int(action))
                    rows.append(np.append(obs, (np.float32(reward), info["x"], info["y"],
                                                info["collisions"])))
        finally:
            env.close()
        batch = make_batch(1, random_start=random_start, **TRAFFIC, **rules)
        batch_rows = []
        for seed in (4, None):
            obs, info = batch.reset(seed=seed)
            batch_rows.append(np.append(obs[0], (info["x"][0], info["y"][0])))
            for action in np.random.default_rng(1).integers(3, size=120):
                obs, reward, _, _, info = batch.step(np.array([action]))
                batch_rows.append(np.append(obs[0], (reward[0], info["x"][0], info["y"][0],
                                                     info["collisions"][0])))
        batch.close()
        assert np.array_equal(np.concatenate(rows), np.concatenate(batch_rows))


# --- egos among egos -------------------------------------------------------------------------
def test_random_starts_never_overlap_and_seeds_pick_them(make_batch):
    batch = make_batch(64, random_start=True, vehicles=0, warmup_s=0.0)  # egos only
    obs, info = batch.reset(seed=3)
    poses = list(zip(info["x"], info["y"], info["heading"], strict=True))
    for i, a in enumerate(poses):
        assert not any(footprints_touch(a, b, batch.egos[0]._car_half) for b in poses[i + 1:])
    assert not info["collision"].any()
    again = batch.reset(seed=3)[1]
    other = batch.reset(seed=4)[1]
    assert np.array_equal(again["x"], info["x"]) and not np.array_equal(other["x"], info["x"])


def put(batch: SumoBatch, i: int, x: float, y: float, heading: float) -> None:
    """Move ego i's car to (x, y) facing ``heading`` degrees, moving at road speed (its next
    tick adds one velocity step)."""
    car = batch.egos[i].car
    rad = math.radians(heading)
    speed = batch.egos[i].driving.road_speed
    car.x, car.y, car.heading = x, y, heading
    car.vx, car.vy = speed * math.cos(rad), speed * math.sin(rad)


def test_egos_sense_and_touch_each_other(make_batch):
    batch = make_batch(2, random_start=True, vehicles=0, warmup_s=0.0)
    batch.reset(seed=0)
    world = batch.egos[1]
    put(batch, 1, 0.2 * world.world_width, 0.2 * world.world_height, 0.0)  # far away
    clear = batch.step(np.array([0, 0]))[0][0, 0]
    car = batch.egos[0].car
    rad = math.radians(car.heading)
    # 30 cells ahead of ego 0: after both move on, right on ego 0's front sensor
    put(batch, 1, car.x + 30 * math.cos(rad), car.y + 30 * math.sin(rad), car.heading)
    obs, reward, _, _, info = batch.step(np.array([0, 0]))
    assert obs[0, 0] > clear + 0.3  # a 5 x 2.5 m ego covers 200 of the window's 400 cells
    assert not info["collision"].any()
    # now beside where ego 0 is: they move alike and touch, and both pay the collision reward
    put(batch, 1, car.x - 2 * math.sin(rad), car.y + 2 * math.cos(rad), car.heading)
    obs, reward, _, _, info = batch.step(np.array([0, 0]))
    assert info["collision"].all() and (info["collisions"] == 1).all()
    assert (np.array(batch.reward_terms)[info["reward_term"]] == "collision").all()
    for _ in range(3):  # they stay in contact: SUMO removes neither (collision action none)
        info = batch.step(np.array([0, 0]))[4]
    assert info["collision"].all() and (info["collisions"] == 1).all()
    assert {"ego0", "ego1"} <= set(batch.sim.sumo.vehicle.getIDList())


@pytest.mark.parametrize("car_size_m", [None, [5.0, 1.8]])
def test_egos_touch_each_other_at_their_size(make_batch, car_size_m):
    """Two egos side by side, centres 2 m apart: the sand car's 2.5 m bodies overlap, those of
    a 1.8 m passenger car (car_size_m) do not; SUMO has every ego at that size."""
    batch = make_batch(2, random_start=True, vehicles=0, warmup_s=0.0, car_size_m=car_size_m)
    batch.reset(seed=0)
    length, width = (5.0, 2.5) if car_size_m is None else car_size_m
    sumo = batch.sim.sumo
    assert all((sumo.vehicle.getLength(ego), sumo.vehicle.getWidth(ego))
               == pytest.approx((length, width)) for ego in batch.ego_ids)
    car = batch.egos[0].car
    rad = math.radians(car.heading)
    beside = 2.0 / batch.metres_per_cell
    put(batch, 1, car.x - beside * math.sin(rad), car.y + beside * math.cos(rad), car.heading)
    info = batch.step(np.array([0, 0]))[4]
    assert info["collision"].tolist() == [car_size_m is None] * 2


def test_sumo_has_every_ego_where_its_agent_drove_it(make_batch):
    """SUMO drops an ego or moves it (a teleport): the next tick puts it back, no desync."""
    batch = make_batch(4, random_start=True, **TRAFFIC)
    batch.reset(seed=1)
    batch.step(np.zeros(4, dtype=np.int64))
    sumo, tc = batch.sim.sumo, batch.sim.sumo.constants
    # gone, as a vehicle that arrived is (SUMO drops its subscription with it)
    sumo.vehicle.unsubscribeContext("ego2", tc.CMD_GET_VEHICLE_VARIABLE, 0.0)
    sumo.vehicle.remove("ego2")
    sumo.vehicle.moveToXY("ego1", "", -1, *batch.egos[1].roadmap.to_metres(100, 100), 0,
                          keepRoute=2)
    sumo.simulationStep()  # SUMO acts behind the batch's back
    for _ in range(2):
        obs, reward, _, _, info = batch.step(np.zeros(4, dtype=np.int64))
    half = batch.egos[0]._car_half[0]
    for i, ego in enumerate(batch.egos):
        rad = math.radians(ego.car.heading)
        front = ego.roadmap.to_metres(ego.car.x + half * math.cos(rad),
                                      ego.car.y + half * math.sin(rad))
        assert sumo.vehicle.getPosition(f"ego{i}") == pytest.approx(front, abs=1e-6)
    assert (info["tick"] == 3).all()


# --- resets ----------------------------------------------------------------------------------
def test_masked_reset_replaces_only_those_egos_in_the_running_traffic(make_batch):
    batch = make_batch(4, random_start=True, **TRAFFIC)
    batch.reset(seed=2)
    for _ in range(5):
        obs, reward, _, _, info = batch.step(np.ones(4, dtype=np.int64))
    time_before = batch.sim.time()
    mask = np.array([False, True, False, True])
    obs_r, info_r = batch.reset(seed=10, mask=mask)
    assert batch.sim.time() == time_before  # no reload, no step
    assert np.array_equal(obs_r[~mask], obs[~mask])
    assert np.array_equal(info_r["x"][~mask], info["x"][~mask])
    assert (info_r["tick"] == [5, 0, 5, 0]).all()
    assert (info_r["reward_term"][mask] == -1).all()
    poses = list(zip(info_r["x"], info_r["y"], info_r["heading"], strict=True))
    half = batch.egos[0]._car_half
    assert not any(footprints_touch(poses[1], p, half) for k, p in enumerate(poses) if k != 1)
    # the same seed re-places them alike
    again = batch.reset(seed=10, mask=mask)[1]
    assert np.array_equal(again["x"][mask], info_r["x"][mask])
    obs, *_ = batch.step(np.zeros(4, dtype=np.int64))
    assert batch.observation_space.contains(obs[1])


def test_same_seed_same_batch_trajectory():
    batch = SumoBatch(8, random_start=True, **TRAFFIC)
    try:
        first = drive(batch, seed=7, ticks=60)
    finally:
        batch.close()
    batch = SumoBatch(8, random_start=True, **TRAFFIC)  # a second batch in the same process
    try:
        other = drive(batch, seed=8, ticks=60)
        assert np.array_equal(drive(batch, seed=7, ticks=60), first)  # after another seed
    finally:
        batch.close()
    assert not np.array_equal(first, other)


# --- bad input -------------------------------------------------------------------------------
@pytest.mark.parametrize("n_cars", [0, 65, 2.5, True])
def test_car_counts_outside_one_to_64_are_refused(n_cars):
    with pytest.raises(ConfigError, match="n_cars must be a whole number from 1 to 64"):
        SumoBatch(n_cars)


def test_config_is_checked_as_sumo_v0_checks_it():
    with pytest.raises(ConfigError, match="Did you mean 'vehicles'.*cell_size.*road_speed"):
        SumoBatch(2, vehicle=10)
    with pytest.raises(ConfigError, match="cannot all start at the scenario's start.*"
                                          "random_start=True"):
        SumoBatch(2, random_start=False)
    SumoBatch(2, random_start=True).close()  # nothing was left open by the refusals


def test_more_egos_than_the_network_holds_is_a_clear_error(tmp_path):
    netconvert = Path(sys.executable).parent / "netconvert"  # from the eclipse-sumo wheel
    # a road both ways (a one-way road has no goals A and B that lead to each other and back)
    (tmp_path / "road.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="30" y="0"/></nodes>')
    (tmp_path / "road.edg.xml").write_text(
        '<edges><edge id="ab" from="a" to="b" numLanes="1"/>'
        '<edge id="ba" from="b" to="a" numLanes="1"/></edges>')
    subprocess.run([netconvert, "-n", str(tmp_path / "road.nod.xml"), "-e",
                    str(tmp_path / "road.edg.xml"), "-o", str(tmp_path / "road.net.xml")],
                   check=True, capture_output=True)
    net = str(tmp_path / "road.net.xml")
    with pytest.raises(SumoError, match=r"20 egos do not fit on its roads .*about \d egos"):
        SumoBatch(20, net, random_start=True, vehicles=0)
    SumoBatch(2, net, random_start=True, vehicles=0, warmup_s=0.0).close()


def test_a_start_that_cannot_avoid_the_other_egos_is_a_clear_error(make_batch, monkeypatch):
    monkeypatch.setattr(multi, "START_DRAWS", 1)
    batch = make_batch(64, "roundabout", random_start=True, vehicles=0, warmup_s=0.0)
    with pytest.raises(SumoError, match="no start for 'ego.*' overlaps none of the other"):
        for seed in range(20):
            batch.reset(seed=seed)
    # some egos were re-placed, others not: only a full reset may follow
    with pytest.raises(ValueError, match="after a SumoError: reset every ego first"):
        batch.step(np.zeros(64, dtype=np.int64))
    with pytest.raises(ValueError, match="in step with a running simulation"):
        batch.reset(mask=np.eye(64, dtype=bool)[0])


def test_bad_actions_and_masks_move_nothing(make_batch):
    batch = make_batch(3, random_start=True, **TRAFFIC)
    with pytest.raises(ValueError, match="step\\(\\) before reset"):
        batch.step(np.zeros(3, dtype=np.int64))
    with pytest.raises(ValueError, match="reset every ego first"):
        batch.reset(mask=np.array([True, False, False]))
    obs, info = batch.reset(seed=0)
    for bad in (np.array([0, 1, 3]), np.array([0, -1, 0]), np.zeros(2, dtype=int),
                np.zeros(3)):
        with pytest.raises(ValueError, match="actions must be"):
            batch.step(bad)
    with pytest.raises(ValueError, match="mask must be a bool array of shape \\(3,\\)"):
        batch.reset(mask=np.array([1, 0, 0]))
    assert [ego.car.tick for ego in batch.egos] == [0, 0, 0]
    assert np.array_equal(batch.step(np.zeros(3, dtype=np.int64))[4]["tick"], [1, 1, 1])


def test_after_a_sumo_failure_a_full_reset_recovers(make_batch):
    batch = make_batch(2, random_start=True, **TRAFFIC)
    first = drive(batch, seed=0, ticks=10)
    sumo, tc = batch.sim.sumo, batch.sim.sumo.constants
    victim = next(v for v in sumo.vehicle.getIDList() if not v.startswith("ego"))
    sumo.vehicle.subscribeContext(victim, tc.CMD_GET_VEHICLE_VARIABLE, 10.0, [tc.VAR_SPEED])
    sumo.vehicle.remove(victim)
    with pytest.raises(SumoError, match=r"scenario 'grid': SUMO failed at tick 11"):
        batch.step(np.zeros(2, dtype=np.int64))
    with pytest.raises(ValueError, match="reset every ego first"):
        batch.reset(mask=np.array([True, False]))
    assert np.array_equal(drive(batch, seed=0, ticks=10), first)


def test_traffic_reacts_to_an_ego_of_the_batch(make_batch):
    """SUMO's drivers brake for and overtake an ego on their lane, as for Sumo-v0's one car."""
    batch = make_batch(2, random_start=True, vehicles=0, warmup_s=0.0, road_speed=2.0)
    batch.reset(seed=0)
    ego = batch.egos[1]
    x, y, heading = ego.roadmap.pose_on_edge("D0C0", 40.0)  # the grid's bottom street, west
    put(batch, 1, x, y, heading)
    for _ in range(60):  # 30 m down the street at 5 m/s
        obs, reward, _, _, info = batch.step(np.array([0, 0]))
    sumo = batch.sim.sumo
    assert sumo.vehicle.getLaneID("ego1") == "D0C0_0"
    sumo.route.add("follower_route", ["D0C0", "C0B0"])
    sumo.vehicle.add("follower", "follower_route", typeID="background", depart="now",
                     departLane="0", departPos="0", departSpeed="max")
    lanes, slowest = set(), math.inf
    for _ in range(50):
        info = batch.step(np.array([0, 0]))[4]
        lanes.add(sumo.vehicle.getLaneID("follower"))
        slowest = min(slowest, sumo.vehicle.getSpeed("follower"))
    assert info["collisions"][1] == 0
    assert slowest < 0.8 * sumo.lane.getMaxSpeed("D0C0_0")
    assert "D0C0_1" in lanes


# --- pictures --------------------------------------------------------------------------------
def test_a_batch_picture_shows_every_ego_in_the_whole_network(make_batch):
    """The frame is the whole network with all K egos (white, their goals, their sensors) and
    the background traffic; the picture is scaled down to fit in ``view`` and has each ego's
    white body where its pose lies."""
    from traffic_dqn import render

    batch = make_batch(4, random_start=True, render_mode="rgb_array", view=(300, 200),
                       **TRAFFIC)
    _, info = batch.reset(seed=0)
    frame = batch.frame()
    first = batch.egos[0]
    assert frame.origin == (0, 0) and frame.size == (first.world_width, first.world_height)
    assert [(ego.body.x, ego.body.y) for ego in frame.egos] == list(zip(info["x"], info["y"],
                                                                         strict=True))
    assert all(ego.body.colour == render.CAR for ego in frame.egos)
    assert frame.vehicles and len(frame.vehicles) == len(batch.sim.all_vehicles())
    picture = batch.render()
    scale = 200 / first.world_height  # the network is square: the height binds
    assert picture.shape == (200, round(first.world_width * scale), 3)
    for x, y in zip(info["x"], info["y"], strict=True):
        row, col = int((first.world_height - y) * scale), int(x * scale)
        near = picture[max(row - 3, 0):row + 4, max(col - 3, 0):col + 4].reshape(-1, 3)
        assert (near.min(axis=1) > 180).any(), f"no white ego body near ({x:.0f}, {y:.0f})"


def test_a_batch_without_render_mode_draws_nothing_and_a_bad_mode_is_sumo_v0s_error(make_batch):
    assert make_batch(1).render() is None
    with pytest.raises(ConfigError, match="render_mode 'ascii' is not one of"):
        SumoBatch(2, random_start=True, render_mode="ascii")

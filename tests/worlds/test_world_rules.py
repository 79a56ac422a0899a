"""The rules of the world a traffic posing turns on that every backend shares (``DrivingConfig``):
the sensor horizon in seconds, and bad values refused before anything is written."""

from __future__ import annotations

import math

import pytest

from traffic_dqn.cli import main
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import DrivingConfig


def _ahead(env) -> float:
    """How far ahead of the car its front sensor's point lies, in cells."""
    (px, py), car = env.car.sensor_points[0], env.car
    return math.hypot(px - car.x, py - car.y)


# --- Time: a sensor horizon in seconds -----------------------------------------------------------
def test_the_sensor_horizon_matches_its_seconds_in_sumo():
    """1.5 s at 15 m/s (6 cells of 0.25 m a 0.1 s tick) is 22.5 m: 90 cells."""
    from traffic_dqn.sumo_env.env import SumoEnv

    env = SumoEnv("grid", vehicles=0, warmup_s=0.0, sensor_horizon_s=1.5)
    try:
        env.reset(seed=0)
        assert _ahead(env) == pytest.approx(90.0)
        assert _ahead(env) * env.metres_per_cell == pytest.approx(15.0 * 1.5)
        assert env.driving.sensor_distance == pytest.approx(90.0)
    finally:
        env.close()


def test_the_sensor_horizon_matches_its_seconds_in_highway_env():
    """highway at 15 ticks a second: 6 cells of 0.25 m a tick is 22.5 m/s, 1 s is 90 cells."""
    from traffic_dqn.highway.env import HighwayEnv

    env = HighwayEnv("highway", sensor_horizon_s=1.0)
    try:
        env.reset(seed=0)
        assert _ahead(env) == pytest.approx(90.0)
        assert _ahead(env) * env.metres_per_cell == pytest.approx(env.speed_mps * 1.0)
    finally:
        env.close()


def test_the_sand_rule_is_five_ticks_of_the_sand_clock():
    from traffic_dqn.sand_env.env import SandEnv

    default, timed = SandEnv("task1"), SandEnv("task1", sensor_horizon_s=5 / 60)
    default.reset(seed=0)
    timed.reset(seed=0)
    assert _ahead(timed) == pytest.approx(_ahead(default)) == pytest.approx(30.0)


# --- bad values: one clear error, nothing written ----------------------------------------------
def test_a_negative_horizon_and_a_horizon_beside_a_distance_are_refused():
    with pytest.raises(ConfigError, match=r"env.sensor_horizon_s = -1.0 is out of range: it "
                                          r"must be > 0"):
        DrivingConfig(sensor_horizon_s=-1.0)
    with pytest.raises(ConfigError, match="both say how far the sensors look: set one"):
        DrivingConfig(sensor_horizon_s=1.0, sensor_distance=50.0)


@pytest.mark.parametrize(("key", "said"), [
    ("env.sensor_horizon_s=-0.5", "env.sensor_horizon_s = -0.5 is out of range"),
    ("env.road_raster=dots", "road_raster"),
    ("env.car_following=krauss", "car_following"),
    ("env.yield_horizon_s=-1", "yield_horizon_s must be >= 0"),
    ("env.yield_horizon_s=2", "yield_horizon_s = 2.0 needs a car_following rule"),
    ("env.stop_at_red=true", "stop_at_red = True needs a car_following rule"),
    ("env.car_size_m=[1.8,5.0]", "car_size_m must be [length, width]"),
])
def test_bad_rule_values_end_before_any_folder_is_made(tmp_path, capsys, key, said):
    status = main(["train", "sumo_grid_fast", "--set", key, "--runs-dir", str(tmp_path / "runs"),
                   "--name", "bad"])
    assert status == 2
    assert said in capsys.readouterr().err
    assert not (tmp_path / "runs").exists()


# --- the docs: the guide's table of rules is the code's ------------------------------------------
def test_the_guide_lists_every_rule_with_its_default():
    """docs/guide.md's "Rules of the world" table names every rule of SumoConfig's docstring
    (and DrivingConfig's sensor horizon) with the dataclass's default, and nothing else."""
    import dataclasses
    import re

    from tests.helpers import ROOT
    from traffic_dqn.sumo_env.scenario import SumoConfig

    section = SumoConfig.__doc__.split("Rules of the world")[1]
    rules = re.findall(r"^    ``(\w+)`` \(default", section, flags=re.M)
    defaults = {f.name: f.default for f in dataclasses.fields(SumoConfig)}
    defaults["sensor_horizon_s"] = None
    guide = (ROOT / "docs" / "guide.md").read_text().split("**Rules of the world")[1]
    rows = re.findall(r"^\| `(\w+)` \| ([^|]+) \|", guide, flags=re.M)
    assert sorted(key for key, _ in rows) == sorted([*rules, "sensor_horizon_s"])
    for key, shown in rows:
        default = defaults[key]
        expected = ("none" if default is None else f'"{default}"' if isinstance(default, str)
                    else str(default).lower() if isinstance(default, bool) else f"{default:g}")
        assert shown.strip() == f"`{expected}`" or (default is None and shown.strip() == "none")

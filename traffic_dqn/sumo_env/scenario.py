"""SUMO scenarios: which road network, how much traffic, where goals A and B lie, how big a cell is.

A scenario is one small TOML file whose keys are :class:`SumoConfig`'s. The built-in ones live in
``networks/<name>.toml`` (the package ``traffic_dqn.networks``) beside ``networks/<name>/``, which
holds the network's source and its built ``.net.xml``. ``network`` in a TOML file is relative to
that file. A user may also name a bare ``.net.xml``: every key then takes its default and goals A
and B are picked from the network (see :meth:`~traffic_dqn.sumo_env.roadmap.RoadMap.far_apart`).

A network that is not built in is first loaded by the ``sumo`` binary in a separate process:
a malformed file can crash SUMO outright, and that must not take the training process with it.
"""

from __future__ import annotations

import functools
import math
import signal
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from traffic_dqn.config import ConfigError, from_dict, read_toml, shipped_folder
from traffic_dqn.driving import HeadingTo
from traffic_dqn.errors import TrafficDqnError


class SumoError(TrafficDqnError, RuntimeError):
    """SUMO or its network failed; the message names the scenario and, mid-episode, the tick."""


#: the most each SumoConfig number may be: what one simulation in one process can honour
CAPS = {"vehicles": 10_000, "step_length": 10.0, "cell_size": 100.0, "warmup_s": 86_400.0,
        "reset_jitter_s": 86_400.0, "margin_m": 10_000.0, "route_lookahead": 100_000.0,
        "yield_horizon_s": 60.0}
MAX_VIEW = 8192  # cells a side of a rendered frame
MAX_CAR_LENGTH_M = 20.0  # car_size_m: a long truck


@dataclass(frozen=True)
class SumoConfig:
    """A scenario and the SUMO env's own options (the car and reward are ``DrivingConfig``'s).

    ``goal_a`` / ``goal_b`` are in metres in the network's coordinates; ``None`` picks them from
    the network. ``vehicles`` background vehicles are kept in the simulation, driving or
    waiting to enter (a vehicle that arrives is replaced by a new random trip).
    ``reset_jitter_s``: ``reset()`` without a seed runs the warm traffic on for a random 0 to
    this many seconds, so episodes differ. ``margin_m``: off-road border around the network.
    ``route_lookahead`` (cells): how far along the road route the waypoint lies. ``view``
    (cells): the rendered window around the car.

    Rules of the world that a traffic posing turns on (each off by default: today's world):

    ``sumo_sees_speed`` (default False)
        SUMO's drivers see the car's own speed: after each SUMO step the car's speed (this
        tick's move, m/s) is set on its vehicle (``vehicle.setPreviousSpeed``). False: the speed
        SUMO infers from the moves (``moveToXY``), which it caps at what the lane allows that
        vehicle (12.5 m/s on a 50 km/h street for a car that drives 15 m/s).
    ``road_raster`` (default ``"lines"``)
        How lanes become road cells (:mod:`traffic_dqn.sumo_env.roadmap`): ``"lines"``, today's
        raster, whose slanted multi-lane roads have off-road seams between adjacent lanes;
        ``"lanes"``, each lane the polygon of its width, no gap between lanes that touch. It
        changes the raster, so every SUMO trace, and the sand map of the network.
    ``wrong_way_obstacle`` (default False)
        Direction: a lane that runs against the car (its direction more than 135 degrees from
        the car's heading: the other side of the road, not a crossing street) is obstacle, for
        the car's cell (the obstacle term, the obstacle's speed) and for its sensors, as sand
        is. Junctions have no direction. False: every lane is road whichever way it runs.
    ``car_following`` (default ``"none"``)
        Speed: the world slows the car behind a slower leader, as sand slows it on sand; the
        agent still only steers. The nearest vehicle in the car's path (the strip ahead of
        it, as wide as the car and :data:`~traffic_dqn.following.LEADER_MARGIN_M` each
        side, within :data:`~traffic_dqn.following.LEADER_RANGE_M`: on a lane, on a
        junction, whichever way the vehicle drives; one coming towards the car counts as
        standing) sets the car's next speed, never above ``road_speed``: ``"sumo"`` SUMO's own
        car-following model for the car's vehicle type (Krauss: ``vehicle.getFollowSpeed``, the
        speed that cannot end in a collision), ``"idm"`` the Intelligent Driver Model
        (:data:`~traffic_dqn.following.IDM`, the road speed as its desired speed). The car
        speeds up no faster than the model's acceleration (SUMO's for the car's vehicle type,
        2.6 m/s^2; the IDM's). Off the road the obstacle's speed holds. ``"none"``:
        ``road_speed`` whatever lies ahead, at once.
    ``yield_horizon_s`` (default 0.0)
        Junctions, with ``car_following``: a vehicle that crosses the car's heading (30 to 150
        degrees) is in the car's path where it will be within this many seconds, driving on at
        its speed and heading (its footprint swept ahead), so the car yields to one about to
        cross its path as to a standing leader. 0: only where vehicles are now.
    ``stop_at_red`` (default False)
        Traffic lights, with ``car_following``: the stop line of the car's lane (the lane SUMO
        maps the car to) is a standing leader while its light says stop: every link leaving
        the lane red, or yellow while the car can still stop there at its vehicle type's
        deceleration. False: the car drives through red lights.
    ``route_keeps_direction`` (default False)
        Route, with ``heading_to = "route"``: the route is planned from the edge the car drives
        along (running within 90 degrees of its heading), not from the one SUMO maps it onto.
        SUMO maps a car that drifts over the centre line onto the opposite edge, and a route
        planned from there turns the car round: its heading input flips, and a greedy grid car
        went to and fro so on one street for 700 ticks. Where SUMO's edge runs against the car,
        the nearest edge that runs with it (within three lane widths) stands in; with none the
        car keeps its route, as off the road. False: the edge SUMO maps the car onto.
    ``route_turn_lanes`` (default False)
        Route, with ``heading_to = "route"``: on each edge the route runs along the lane that
        leads onto its next edge (of several, the one nearest the middle lane), so the heading
        input leads a car that turns onto a lane from which its turn goes (at the intersection
        the left turn leaves from the left lane only; a car led along the right lane turned
        across the vehicles on its left). False: every edge's middle lane.
    ``free_start`` (default False)
        The car starts where its lane is free: a start pose (the scenario's or a random one)
        whose footprint, lengthened by half a car at each end, touches a vehicle moves along
        its edge, half a car length at a time, to the nearest pose that does not (kept where it
        is if none on the edge does). False: the start is taken whatever stands there.
    ``car_size_m`` (default None)
        The car's body in metres, ``[length, width]``, wherever it meets traffic: the footprint
        that touches a vehicle (and another ego), the vehicle SUMO's drivers see, the strip of
        its path that ``car_following`` reads, the room ``free_start`` looks for, and the body
        a picture draws. ``[5.0, 1.8]`` is SUMO's passenger car, the size of the vehicles around
        it. None: the sand car's 20 x 10 cells (5 x 2.5 m at 0.25 m a cell: as wide as a bus,
        with 0.35 m to spare each side of a 3.2 m lane). On sand the body touches nothing (the
        car's centre meets the sand), so the sand env has no such key.
    """

    network: str = ""
    goal_a: tuple[float, float] | None = None
    goal_b: tuple[float, float] | None = None
    vehicles: int = 100
    step_length: float = 0.1
    cell_size: float = 0.25
    warmup_s: float = 60.0
    reset_jitter_s: float = 10.0
    margin_m: float = 20.0
    heading_to: HeadingTo = "route"
    route_lookahead: float = 40.0
    end_on_collision: bool = False
    random_start: bool = False
    view: tuple[int, int] = (800, 600)
    sumo_gui: bool = False
    sumo_sees_speed: bool = False
    road_raster: Literal["lines", "lanes"] = "lines"
    wrong_way_obstacle: bool = False
    car_following: Literal["none", "sumo", "idm"] = "none"
    yield_horizon_s: float = 0.0
    stop_at_red: bool = False
    route_keeps_direction: bool = False
    route_turn_lanes: bool = False
    free_start: bool = False
    car_size_m: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        positive = ("step_length", "cell_size", "route_lookahead")
        for name in positive:
            if getattr(self, name) <= 0:
                raise ConfigError(f"{name} must be > 0, got {getattr(self, name)}")
        for name in ("vehicles", "warmup_s", "reset_jitter_s", "margin_m", "yield_horizon_s"):
            if getattr(self, name) < 0:
                raise ConfigError(f"{name} must be >= 0, got {getattr(self, name)}")
        for name, cap in CAPS.items():
            value = getattr(self, name)
            if not math.isfinite(value) or value > cap:
                raise ConfigError(f"{name} = {value} is over {cap:,}, the most a SUMO scenario "
                                  f"takes here: give a smaller value")
        for name in ("yield_horizon_s", "stop_at_red"):
            if getattr(self, name) and self.car_following == "none":
                raise ConfigError(f"{name} = {getattr(self, name)} needs a car_following rule "
                                  f"('sumo' or 'idm'): without one nothing slows the car")
        for name in ("route_keeps_direction", "route_turn_lanes"):
            if getattr(self, name) and self.heading_to != "route":
                raise ConfigError(f"{name} needs heading_to = 'route' (got {self.heading_to!r}): "
                                  "with the goal heading no route is planned")
        if self.car_size_m is not None:
            length, width = self.car_size_m
            if not (0 < width <= length <= MAX_CAR_LENGTH_M):
                raise ConfigError(
                    f"car_size_m must be [length, width] in metres with 0 < width <= length <= "
                    f"{MAX_CAR_LENGTH_M:g}, got {list(self.car_size_m)}: e.g. [5.0, 1.8], "
                    "SUMO's passenger car")
        if min(self.view) < 64:
            raise ConfigError(f"view must be at least 64 x 64 cells, got {self.view}")
        if max(self.view) > MAX_VIEW:
            raise ConfigError(f"view must be at most {MAX_VIEW:,} x {MAX_VIEW:,} cells, got "
                              f"{self.view}")


@dataclass(frozen=True)
class ScenarioSource:
    """Where a scenario came from: its name for messages, the values its file sets, its network."""

    name: str
    values: dict[str, Any]
    builtin: bool


def networks_dir() -> Path:
    """The folder of built-in scenarios: the installed ``traffic_dqn.networks``, else the
    checkout's top-level ``networks/`` (running from source without ``pip install``)."""
    return shipped_folder("traffic_dqn.networks", "networks")


def builtin_scenarios() -> list[str]:
    return sorted(path.stem for path in networks_dir().glob("*.toml"))


def load_scenario(scenario: str | Path) -> ScenarioSource:
    """Read a built-in scenario name, a scenario ``.toml`` path or a bare ``.net.xml`` path."""
    text = str(scenario)
    builtin = builtin_scenarios()
    if text in builtin:
        path = networks_dir() / f"{text}.toml"
        return ScenarioSource(text, _read_toml(path), builtin=True)
    path = Path(text).expanduser()
    if text.endswith((".net.xml", ".net.xml.gz")):
        if not path.is_file():
            raise SumoError(f"scenario {text!r}: network file {path} not found")
        return ScenarioSource(path.name, {"network": str(path.resolve())}, builtin=False)
    if text.endswith(".toml"):
        if not path.is_file():
            raise ConfigError(f"scenario file {path} not found")
        return ScenarioSource(path.stem, _read_toml(path), builtin=False)
    raise ConfigError(
        f"unknown scenario {text!r}. Built-in scenarios: {', '.join(builtin)}; "
        "or give a path to a scenario .toml or to a SUMO .net.xml"
    )


def _read_toml(path: Path) -> dict[str, Any]:
    values = read_toml(path, "scenario file")
    from_dict(SumoConfig, values, str(path))  # unknown keys and bad values name the file
    if not values.get("network"):
        raise ConfigError(f"scenario file {path} must set network = \"<file>.net.xml\"")
    values["network"] = str((path.parent / values["network"]).resolve())
    return values


def check_network(path: Path, scenario: str) -> None:
    """Load ``path`` in a throw-away ``sumo`` process; raise :class:`SumoError` if it fails."""
    stat = path.stat()
    _check_network_once(str(path), stat.st_mtime_ns, stat.st_size, scenario)


@functools.lru_cache(maxsize=16)
def _check_network_once(path: str, mtime_ns: int, size: int, scenario: str) -> None:
    import sumolib

    command = [sumolib.checkBinary("sumo"), "-n", path, "--end", "0", "--no-step-log",
               "--no-warnings"]
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=300, check=False)
    except subprocess.TimeoutExpired:
        raise SumoError(f"scenario {scenario!r}: SUMO took over 300 s to load {path}") from None
    if result.returncode == 0:
        return
    if result.returncode < 0:
        how = f"crashed ({signal.Signals(-result.returncode).name})"
    else:
        how = f"failed (exit status {result.returncode})"
    said = " / ".join((result.stderr or result.stdout).strip().splitlines()[-5:]).rstrip(". ")
    raise SumoError(
        f"scenario {scenario!r}: SUMO {how} loading the network {path}"
        + (f": {said}" if said else "")
        + "; check the file, e.g. rebuild it with netconvert"
    )

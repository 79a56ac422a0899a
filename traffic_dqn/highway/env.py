"""highway-env's roads and traffic as a world for the shared driving task (``Highway-v0``).

``gymnasium.make("traffic_dqn/Highway-v0", scenario="roundabout")`` builds one of highway-env's own
scenarios (its roads, its vehicles, its traffic models: IDM/MOBIL, intersection priorities and
spawning) and puts the task's car into it in place of highway-env's ego vehicle. The car sees, acts
and is rewarded exactly as on the sand map (:mod:`traffic_dqn.driving`); highway-env's own
observation, action and reward are not used.

Units. The task works in *cells*; here one cell is ``metres_per_cell`` = 0.25 m (a highway-env
car, 5 x 2 m, is 20 x 8 cells, close to the sand car's 20 x 10). Cell coordinates are highway-env's
metres scaled, shifted and mirrored so that y grows up as on sand: highway-env draws its y
downwards, so a counter-clockwise (left) turn here is a left turn on its screen too. Headings are
degrees counter-clockwise from +x. The world is the road network's bounding box plus 20 m of
off-road on each side; its edges are the task's borders.

Scenarios (``scenario=``), each built by highway-env's registered env of that id:

============  ===============  =========  ===========  ==========  ===========================
scenario      highway-env id   ticks/s    road speed   max_ticks   default goal A
============  ===============  =========  ===========  ==========  ===========================
highway       highway-fast-v0  15         22.5 m/s     450 (30 s)  end of the ego's lane (10 km)
roundabout    roundabout-v1    5          7.5 m/s      600 (120 s) end of the north exit road
intersection  intersection-v2  5          7.5 m/s      600 (120 s) end of the exit road of its
                                                                   route (``destination``)
racetrack     racetrack-v1     5          7.5 m/s      1500 (300 s) half-way round the loop
============  ===============  =========  ===========  ==========  ===========================

The policy frequency (ticks per simulated second, ``policy_frequency``) is chosen so that the sand
car's 6 cells/tick (1.5 m) is close to the speed highway-env gives its own ego in that scenario;
it is also the simulation frequency, so the traffic moves one highway-env step per tick (the
cheapest setting, as highway-fast-v0 does; ``simulation_steps`` adds sub-steps). Everything
measured in ticks is as on sand whatever the frequency: the sensors look 5 ticks of driving ahead.
Off the road the car slows to 1 cell/tick (0.25 m). ``max_ticks`` is highway-env's own episode
duration where that covers the trip to the goal (highway, racetrack), else two minutes; set it to
override.

Observation, action, reward, termination and truncation: the shared task's
(:mod:`traffic_dqn.driving`, distances and positions in cells), with these differences:

===============  ===========================================================================
part             in highway-env
===============  ===========================================================================
observation[0]   a cell is an obstacle when its centre is off every lane of highway-env's
                 road network or inside another vehicle's (or road object's) footprint; the
                 window is 5 x 5 m, 7.5 m ahead; the same for the left and right
action[1]        a direct heading change, as on sand (not highway-env's bicycle model or
                 steering action): left here is left on highway-env's screen too; the car is
                 a highway-env ``Vehicle`` whose pose the task sets every tick, so the other
                 vehicles see, follow and avoid it with their own models
reward.obstacle  off the road
reward.collision the car touches another vehicle (highway-env's collision test;
                 ``reward_collision``)
info.collision   the car touched a vehicle this tick
info.collisions  collisions since reset, each contact counted once however many ticks it lasts
info.speed       the car's speed, m/s
truncation       ``max_ticks`` defaults per scenario (table above)
===============  ===========================================================================

A collision does not end the episode. Vehicles that crashed (the one the car hit, or two of the
traffic) leave the road on the next tick (``clear_wrecks=True``, the default); highway-env's own
rule, ``clear_wrecks=False``, stops them for good, which in episodes longer than highway-env's
jams the roads (the intersection: 50 vehicles and 11 ticks/s after 600 random ticks).

Goals. A is ``goal`` (highway-env metres) or, by default, a point far along the route highway-env
plans for its ego: the route's end, followed on while the road neither branches, ends nor turns
back, or half-way round when the road loops (racetrack). B is the car's start. The car shuttles
A, B, A, ... as on sand, flipping within 100 cells (25 m); on the highway A is never reached in 450
ticks.

Seeding: ``reset(seed=...)`` seeds this env, which draws the seed of highway-env's reset (its road
RNG places and randomises all traffic); the same seed and actions give the same trajectory.
Rendering: ``render_mode="rgb_array"`` draws through highway-env's own viewer, offscreen, with the
three sensor windows (red front, cyan left, yellow right) and the goals on top. Render from a
separate env when training: nothing here renders unless asked.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import gymnasium as gym
import numpy as np

try:
    import highway_env  # noqa: F401 - registers highway-env's scenario ids
except ModuleNotFoundError as err:  # an optional dependency of traffic_dqn
    raise ModuleNotFoundError(
        "the highway backend needs highway-env: pip install 'traffic_dqn[highway]'"
    ) from err
from highway_env.envs.common.abstract import AbstractEnv
from highway_env.envs.common.graphics import EnvViewer
from highway_env.road.lane import StraightLane
from highway_env.road.road import RoadNetwork
from highway_env.utils import wrap_to_pi
from highway_env.vehicle.graphics import VehicleGraphics
from highway_env.vehicle.kinematics import Vehicle

from traffic_dqn.config import ConfigError, unknown_key_message
from traffic_dqn.driving import (
    CAR_LENGTH,
    CAR_WIDTH,
    TRAFFIC_REWARD_TERMS,
    DrivingEnv,
    split_config,
)
from traffic_dqn.following import (
    IDM,
    LEADER_MARGIN_M,
    LEADER_RANGE_M,
    followed_speed,
    idm_speed,
    path_leader,
)
from traffic_dqn.grid import ObstacleGrid, fill_convex
from traffic_dqn.render import GOAL_ACTIVE, GOAL_IDLE, SENSOR_COLOURS, Frame

#: Off-road margin around the road network's bounding box; the world's border lies beyond it.
WORLD_PADDING_M = 20.0
#: Curved lanes are rasterised as quads of this length (chord error under 1.5 cm at 9 m radius).
CURVE_STEP_M = 1.0
#: Straight lanes are rasterised in pieces of at most this length (keeps each fill's box small).
STRAIGHT_STEP_M = 100.0


def _intersection_traffic(highway: AbstractEnv) -> None:
    """What highway-env's intersection does after each of its steps: retire and spawn vehicles."""
    highway._clear_vehicles()
    highway._spawn_vehicle(spawn_probability=highway.config["spawn_probability"])


@dataclass(frozen=True)
class Scenario:
    """One highway-env scenario as a driving world.

    ``traffic_keys``: the keys of highway-env's config for that scenario that a user may set through
    ``highway_config`` (its roads and traffic; its reward, action and observation keys do nothing
    here). ``between_decisions``: what the scenario's own ``step`` does besides simulating, run once
    per highway-env decision period (1 / its ``policy_frequency`` seconds) of simulated time.
    """

    env_id: str
    policy_frequency: int
    max_ticks: int
    traffic_keys: tuple[str, ...]
    between_decisions: Callable[[AbstractEnv], None] | None = None


SCENARIOS = {
    "highway": Scenario(
        "highway-fast-v0",
        15,
        450,
        ("lanes_count", "vehicles_count", "vehicles_density", "initial_lane_id", "ego_spacing",
         "other_vehicles_type"),
    ),
    "roundabout": Scenario(
        "roundabout-v1", 5, 600, ("incoming_vehicle_destination", "other_vehicles_type")
    ),
    "intersection": Scenario(
        "intersection-v2",
        5,
        600,
        ("destination", "initial_vehicle_count", "spawn_probability", "other_vehicles_type"),
        _intersection_traffic,
    ),
    "racetrack": Scenario("racetrack-v1", 5, 1500, ("other_vehicles",)),
}

#: highway-env config keys every scenario accepts: they only change the picture.
RENDER_KEYS = (
    "screen_width", "screen_height", "scaling", "centering_position", "show_trajectories"
)


@dataclass(frozen=True)
class HighwayConfig:
    """The highway-env world; the car and reward are in :class:`~traffic_dqn.driving.DrivingConfig`.

    ``metres_per_cell``: the scale of the task's cells. ``policy_frequency``: ticks per simulated
    second (None: the scenario's, see the module docstring); the car's speed in m/s is
    ``road_speed * metres_per_cell * policy_frequency``. ``simulation_steps``: highway-env traffic
    steps per tick. ``goal``: goal A as (x, y) in highway-env metres (None: far along the ego's
    route). ``clear_wrecks``: a vehicle that crashed leaves the road on the next tick (False:
    highway-env's own rule, it stops for good). ``highway_config``: overrides of highway-env's
    own scenario config, limited to its road and traffic keys (``Scenario.traffic_keys``) and its
    rendering keys.

    Rules of the world that a traffic posing turns on (each off by default: today's world):

    ``car_following`` (default ``"none"``)
        Speed: the world slows the car behind the nearest vehicle in its path (the strip ahead
        of it, as wide as the car and :data:`~traffic_dqn.following.LEADER_MARGIN_M` each side,
        within :data:`~traffic_dqn.following.LEADER_RANGE_M`; one coming towards the car counts
        as standing), never above ``road_speed``: ``"idm"`` the Intelligent Driver Model
        (:data:`~traffic_dqn.following.IDM`, the road speed as its desired speed), the model of
        highway-env's own vehicles; the car speeds up no faster than the IDM's acceleration.
        The agent still only steers; off the road the obstacle's speed holds. ``"none"``:
        ``road_speed`` whatever lies ahead.
    ``yield_horizon_s`` (default 0.0)
        With ``car_following``: a vehicle that crosses the car's heading (30 to 150 degrees) is
        in the car's path where it will be within this many seconds at its speed and heading, so
        the car yields to one about to cross its path.
    """

    metres_per_cell: float = 0.25
    policy_frequency: int | None = None
    simulation_steps: int = 1
    goal: tuple[float, float] | None = None
    clear_wrecks: bool = True
    highway_config: dict[str, Any] = field(default_factory=dict)
    car_following: Literal["none", "idm"] = "none"
    yield_horizon_s: float = 0.0

    def __post_init__(self) -> None:
        if not 0 < self.metres_per_cell <= 100:
            raise ConfigError(f"metres_per_cell must be > 0 and at most 100, got "
                              f"{self.metres_per_cell}")
        if self.policy_frequency is not None and not 1 <= self.policy_frequency <= 1000:
            raise ConfigError(f"policy_frequency must be from 1 to 1,000 ticks/s, got "
                              f"{self.policy_frequency}")
        if not 1 <= self.simulation_steps <= 1000:
            raise ConfigError(f"simulation_steps must be from 1 to 1,000, got "
                              f"{self.simulation_steps}")
        if not (math.isfinite(self.yield_horizon_s) and 0 <= self.yield_horizon_s <= 60):
            raise ConfigError(f"yield_horizon_s must be from 0 to 60 s, got "
                              f"{self.yield_horizon_s}")
        if self.yield_horizon_s and self.car_following == "none":
            raise ConfigError(f"yield_horizon_s = {self.yield_horizon_s} needs a car_following "
                              f"rule ('idm'): without one nothing slows the car")
        if not isinstance(self.highway_config, Mapping):
            raise ConfigError(
                "highway_config must be a table of highway-env settings, "
                f"got {self.highway_config!r}"
            )


class TaskDrivenVehicle(Vehicle):
    """The task's car inside highway-env: a plain vehicle whose pose the task sets every tick.

    The road still sees it (other vehicles follow, yield to and collide with it); only highway-env's
    own integration of it (bicycle model, collision impacts) is switched off.
    """

    def step(self, dt: float) -> None:
        """The driving task moves this car; highway-env must not move it again."""

    def predict_trajectory_constant_speed(
        self, times: np.ndarray
    ) -> tuple[list[np.ndarray], list[float]]:
        """Straight on at the current speed, the car's motion until it turns.

        The intersection's priority rules ask every vehicle for this; highway-env's own version
        deep-copies the vehicle (and with it the whole road) and integrates it with ``step``.
        """
        direction = self.speed * self.direction
        return [self.position + t * direction for t in times], [self.heading] * len(times)


def _far_along_route(network: RoadNetwork, vehicle: Vehicle) -> np.ndarray:
    """A point far along ``vehicle``'s way, in metres: the default goal A.

    The end of its planned route (its lane if it has none), followed on while the road neither
    branches, ends nor turns back; half-way round instead when the road loops back to its start.
    """
    lane_id = vehicle.lane_index[2]

    def lane_of(edge: tuple[str, str]):
        lanes = network.graph[edge[0]][edge[1]]
        return lanes[min(lane_id, len(lanes) - 1)]

    route = getattr(vehicle, "route", None) or [vehicle.lane_index]
    edges = [(index[0], index[1]) for index in route]
    start = edges[0][0]
    seen = {start} | {to for _, to in edges}
    looped = False
    while True:
        node = edges[-1][1]
        onward = network.graph.get(node, {})
        if len(onward) != 1:
            break
        (next_node,) = onward
        last = lane_of(edges[-1])
        turn = wrap_to_pi(lane_of((node, next_node)).heading_at(0.0) - last.heading_at(last.length))
        if abs(turn) > math.pi / 2:
            break
        edges.append((node, next_node))
        if next_node in seen:
            looped = next_node == start
            break
        seen.add(next_node)
    lanes = [lane_of(edge) for edge in edges]
    if not looped:
        return lanes[-1].position(lanes[-1].length, 0.0)
    loop_length = sum(lane.length for lane in lanes)
    along = (lanes[0].local_coordinates(vehicle.position)[0] + loop_length / 2) % loop_length
    for lane in lanes:
        if along <= lane.length:
            return lane.position(along, 0.0)
        along -= lane.length
    return lanes[-1].position(lanes[-1].length, 0.0)


class HighwayEnv(DrivingEnv):
    """The driving task on a highway-env scenario; see the module docstring."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 15}
    world_key = "scenario"
    config_class = HighwayConfig
    reports_collisions = True
    reward_terms = TRAFFIC_REWARD_TERMS
    sand_map = "traffic_dqn.highway.sand_map:world_sand_map"  # its lanes as a sand map

    def __init__(
        self, scenario: str = "highway", render_mode: str | None = None, **config: Any
    ) -> None:
        if scenario not in SCENARIOS:
            raise ConfigError(
                f"unknown scenario {scenario!r} for Highway-v0; valid: {', '.join(SCENARIOS)}"
            )
        self._set_render_mode(render_mode)
        self.scenario = SCENARIOS[scenario]
        self.scenario_name = scenario
        self.world_config, self.driving = split_config(
            {"max_ticks": self.scenario.max_ticks, **config}, HighwayConfig, "Highway-v0"
        )
        self._check_highway_config(self.world_config.highway_config)

        settings = self.world_config
        self.policy_frequency = settings.policy_frequency or self.scenario.policy_frequency
        self.driving = self.driving.at_tick(1.0 / self.policy_frequency)  # sensor_horizon_s
        self.metadata = {**self.metadata, "render_fps": self.policy_frequency}
        highway_settings = {
            **settings.highway_config,
            "simulation_frequency": self.policy_frequency * settings.simulation_steps,
            "offscreen_rendering": True,
        }
        #: highway-env's own env of the scenario: its road, traffic and viewer serve, not its step.
        self.highway: AbstractEnv = gym.make(
            self.scenario.env_id, config=highway_settings
        ).unwrapped
        self._ticks_per_decision = max(
            1, round(self.policy_frequency / self.highway.config["policy_frequency"])
        )
        self._metres_per_cell = self.metres_per_cell = settings.metres_per_cell
        self._rasterise_road(self.highway.road.network)

        self._ego: TaskDrivenVehicle | None = None
        self._collision = False
        self._collisions = 0
        self._footprints = np.zeros((0, 6))
        self._speeds = np.zeros(0)  # the footprints' vehicles' speeds, m/s
        super().__init__()

    def _check_highway_config(self, overrides: Mapping[str, Any]) -> None:
        valid = list(self.scenario.traffic_keys + RENDER_KEYS)
        for key in overrides:
            if key not in valid:
                where = f"Highway-v0 highway_config ({self.scenario_name})"
                raise ConfigError(unknown_key_message(key, valid, where))

    # --- world geometry ------------------------------------------------------------------------
    def _rasterise_road(self, network: RoadNetwork) -> None:
        """Rasterise every lane once: the scenarios build the same roads at every reset."""
        quads = []
        for lane in network.lanes_list():
            step = STRAIGHT_STEP_M if type(lane) is StraightLane else CURVE_STEP_M
            pieces = max(1, math.ceil(lane.length / step))
            along = np.linspace(0.0, lane.length, pieces + 1)
            left = [lane.position(s, lane.width_at(s) / 2) for s in along]
            right = [lane.position(s, -lane.width_at(s) / 2) for s in along]
            quads += [(left[k], left[k + 1], right[k + 1], right[k]) for k in range(pieces)]
        corners_m = np.array(quads, dtype=np.float64)
        low = corners_m.reshape(-1, 2).min(axis=0) - WORLD_PADDING_M
        high = corners_m.reshape(-1, 2).max(axis=0) + WORLD_PADDING_M
        scale = self._metres_per_cell
        self._x_min, self._y_max = float(low[0]), float(high[1])
        self.world_width = float(math.ceil((high[0] - low[0]) / scale))
        self.world_height = float(math.ceil((high[1] - low[1]) / scale))
        # The car reads the world before the border clamp, and its sensor windows reach beyond
        # it: a margin of off-road cells keeps every lookup inside the array.
        d = self.driving
        reach = d.sensor_distance + d.sensor_window + max(d.road_speed, d.obstacle_speed)
        #: off-road cells around the world in ``grid`` (cell x, y is ``grid`` cell x + pad, y + pad)
        self.road_padding = pad = math.ceil(reach) + 1
        road = np.zeros(
            (int(self.world_width) + 2 * pad, int(self.world_height) + 2 * pad), dtype=bool
        )
        corners = np.empty_like(corners_m)
        corners[..., 0] = (corners_m[..., 0] - self._x_min) / scale + pad
        corners[..., 1] = (self._y_max - corners_m[..., 1]) / scale + pad
        for quad in corners:
            fill_convex(road, quad)
        self.grid = ObstacleGrid(~road)

    def to_cells(self, point_m) -> tuple[float, float]:
        """highway-env world metres (x, y) -> the task's cell coordinates."""
        scale = self._metres_per_cell
        return (
            (float(point_m[0]) - self._x_min) / scale,
            (self._y_max - float(point_m[1])) / scale,
        )

    def to_metres(self, x: float, y: float) -> np.ndarray:
        """The task's cell coordinates -> highway-env world metres."""
        scale = self._metres_per_cell
        return np.array((self._x_min + x * scale, self._y_max - y * scale))

    @property
    def road(self):
        """highway-env's ``Road``: its network and the vehicles on it (the car among them)."""
        return self.highway.road

    @property
    def ego(self) -> TaskDrivenVehicle | None:
        """The car as highway-env sees it (None before the first reset)."""
        return self._ego

    @property
    def seconds_per_tick(self) -> float:
        """Simulated seconds one tick lasts (the training stack's clock for this backend)."""
        return 1.0 / self.policy_frequency

    @property
    def speed_mps(self) -> float:
        """The car's current speed in m/s."""
        cells_per_tick = math.hypot(self.car.vx, self.car.vy)
        return cells_per_tick * self._metres_per_cell * self.policy_frequency

    # --- what DrivingEnv asks of a backend -----------------------------------------------------
    def _start_pose(self, options: dict[str, Any]) -> tuple[float, float, float]:
        self.highway.reset(seed=int(self.np_random.integers(2**31 - 1)))
        planned = self.highway.vehicle
        goal_a = self.world_config.goal
        if goal_a is None:
            goal_a = _far_along_route(self.road.network, planned)
        self.goal_a = self.to_cells(goal_a)
        self.goal_b = self.to_cells(planned.position)

        # The task's car takes the place (and the pose) of highway-env's ego vehicle.
        ego = TaskDrivenVehicle(self.road, planned.position, planned.heading, planned.speed)
        ego.color = VehicleGraphics.EGO_COLOR
        vehicles = self.road.vehicles
        vehicles[vehicles.index(planned)] = ego
        self.highway.controlled_vehicles = [ego]
        #: highway-env's own ego of this episode, whose place (and pose) the car took
        self.highway_ego = planned
        self._ego = ego
        self._collision = False
        self._collisions = 0
        x, y = self.to_cells(planned.position)
        return x, y, math.degrees(-planned.heading) % 360.0

    def _after_move(self) -> None:
        car, ego = self.car, self._ego
        ego.position = self.to_metres(car.x, car.y)
        ego.heading = wrap_to_pi(-math.radians(car.heading))
        ego.speed = self.speed_mps  # the speed it moved at this tick: followers' IDM reads it
        ego.on_state_update()
        if car.tick:  # a reset only places the car; a tick also moves the traffic
            touched = self.step_traffic(ego, car.tick)
            if touched and not self._collision:
                self._collisions += 1
            self._collision = touched
        others = [o for o in self.road.vehicles + self.road.objects
                  if o is not ego and o.solid and o.collidable]
        self._footprints = np.array(
            [
                (o.position[0], o.position[1], math.cos(o.heading), math.sin(o.heading),
                 o.LENGTH / 2, o.WIDTH / 2)
                for o in others
            ],
            dtype=np.float64,
        ).reshape(-1, 6)
        self._speeds = np.array([o.speed for o in others], dtype=np.float64)

    def step_traffic(self, ego: Vehicle, tick: int) -> bool:
        """Tick ``tick`` of highway-env's traffic around ``ego`` (the car, or in
        ``bench/traffic_reference.py`` highway-env's own driver): wrecks cleared, the road
        stepped, the scenario's own work between decisions; whether ``ego`` touched a vehicle."""
        road, dt = self.road, 1.0 / self.highway.config["simulation_frequency"]
        if self.world_config.clear_wrecks:
            road.vehicles = [v for v in road.vehicles if v is ego or not v.crashed]
        ego.crashed = False
        for _ in range(self.world_config.simulation_steps):
            road.act()
            road.step(dt)
        between = self.scenario.between_decisions
        if between is not None and tick % self._ticks_per_decision == 0:
            between(self.highway)
        return ego.crashed

    def _obstacle_at(self, x: float, y: float) -> bool:
        """DrivingEnv asks this at the car's position: off the road, or touching a vehicle."""
        pad = self.road_padding
        return self._collision or self.grid.blocked(math.floor(x) + pad, math.floor(y) + pad)

    def _touching_traffic(self) -> bool:
        return self._collision

    def _next_speed(self, on_obstacle: bool) -> float:
        speed = super()._next_speed(on_obstacle)
        if self.world_config.car_following == "none" or on_obstacle:
            return speed
        found = self.leader()
        per_tick = self._metres_per_cell * self.policy_frequency  # m/s of one cell a tick
        allowed = None
        if found is not None:
            gap, leader_speed = found
            allowed = idm_speed(self.speed_mps, self.driving.road_speed * per_tick, gap,
                                leader_speed, 1.0 / self.policy_frequency) / per_tick
        return followed_speed(speed, allowed, math.hypot(self.car.vx, self.car.vy),
                              IDM["accel"] / self.policy_frequency / per_tick)

    def leader(self) -> tuple[float, float] | None:
        """The vehicle ahead in the car's path (``car_following``): ``(gap in metres from the
        car's front bumper, its speed along the car's heading in m/s)``, or None within
        :data:`~traffic_dqn.following.LEADER_RANGE_M`
        (:func:`~traffic_dqn.following.path_leader`, in highway-env's metres)."""
        footprints, car = self._footprints, self.car
        if not len(footprints):
            return None
        x, y = self.to_metres(car.x, car.y)
        scale, ticks_per_s = self._metres_per_cell, self.policy_frequency
        centres = np.column_stack((footprints[:, 0], footprints[:, 1],
                                   np.arctan2(footprints[:, 3], footprints[:, 2])))
        found = path_leader(float(x), float(y), -math.radians(car.heading),
                            (CAR_LENGTH / 2 * scale, CAR_WIDTH / 2 * scale), LEADER_MARGIN_M,
                            LEADER_RANGE_M, centres, (footprints[:, 4], footprints[:, 5]),
                            self._speeds / ticks_per_s,
                            self.world_config.yield_horizon_s * ticks_per_s)
        return None if found is None else (found[0], found[1] * ticks_per_s)

    def _signal(self, x: float, y: float) -> float:
        window = self.driving.sensor_window
        x0 = math.floor(x) - window // 2 + self.road_padding
        y0 = math.floor(y) - window // 2 + self.road_padding
        footprints = self._footprints
        if len(footprints):
            scale = self._metres_per_cell
            cx, cy = self._x_min + x * scale, self._y_max - y * scale
            # A footprint can touch the window only if its centre is within both half-diagonals
            # (plus a cell: the window's centre is (x, y) rounded down).
            reach = (window / math.sqrt(2) + 1.0) * scale + np.hypot(
                footprints[:, 4], footprints[:, 5]
            )
            near = footprints[np.hypot(footprints[:, 0] - cx, footprints[:, 1] - cy) < reach]
            if len(near):
                offsets = np.arange(window) + 0.5 - self.road_padding
                xs = (self._x_min + (x0 + offsets) * scale)[:, None]
                ys = (self._y_max - (y0 + offsets) * scale)[None, :]
                free = self.grid.cells[x0 : x0 + window, y0 : y0 + window] == 0
                for px, py, cos_h, sin_h, half_length, half_width in near:
                    dx, dy = xs - px, ys - py
                    free &= (np.abs(dx * cos_h + dy * sin_h) > half_length) | (
                        np.abs(dy * cos_h - dx * sin_h) > half_width
                    )
                return 1.0 - np.count_nonzero(free) / (window * window)
        free_count = window * window - self.grid.count(x0, y0, window)
        return 1.0 - free_count / (window * window)

    def _extra_info(self, info: dict[str, Any]) -> None:
        info["collision"] = self._collision
        info["collisions"] = self._collisions
        info["speed"] = self.speed_mps

    # --- rendering -----------------------------------------------------------------------------
    def _make_renderer(self) -> HighwayPicture:
        return HighwayPicture(self)

    def close(self) -> None:
        super().close()
        self.highway.close()


class HighwayPicture:
    """highway-env's own picture of the road (offscreen), with the task's three sensor windows
    and its goals drawn over it from the env's :class:`~traffic_dqn.render.Frame`."""

    def __init__(self, env: HighwayEnv) -> None:
        if "DISPLAY" not in os.environ and "WAYLAND_DISPLAY" not in os.environ:
            os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
        self.env = env
        self.viewer = EnvViewer(env.highway)
        # EnvViewer switches itself off under SDL's "dummy" driver (black frames), but drawing
        # onto its offscreen surface needs no video driver at all.
        self.viewer.enabled = True

    def draw(self, frame: Frame) -> np.ndarray:
        env = self.env
        env.ego.color = VehicleGraphics.RED if env._collision else VehicleGraphics.EGO_COLOR
        self.viewer.display()
        self._draw_task(self.viewer.sim_surface, frame)
        return self.viewer.get_image()

    def _draw_task(self, surface, frame: Frame) -> None:
        import pygame

        to_metres, half = self.env.to_metres, self.env.driving.sensor_window / 2
        (ego,) = frame.egos
        for (px, py), colour, signal in zip(ego.sensors, SENSOR_COLOURS, ego.signals, strict=True):
            corners = [
                surface.vec2pix(to_metres(px + dx, py + dy))
                for dx, dy in ((-half, -half), (half, -half), (half, half), (-half, half))
            ]
            # A thick outline: the sensor sees an obstacle.
            pygame.draw.polygon(surface, colour, corners, 1 if signal == 0 else 3)
            pygame.draw.circle(surface, colour, surface.vec2pix(to_metres(px, py)), 3)
        for _, goal in frame.goals:
            point = to_metres(*goal)
            if surface.is_visible(point):
                colour = GOAL_ACTIVE if goal == ego.goal else GOAL_IDLE
                pygame.draw.circle(surface, colour, surface.vec2pix(point), 8, 3)

    def close(self) -> None:
        """Drops the viewer only: EnvViewer.close() would pygame.quit() for the whole process."""


__all__ = ["HighwayEnv", "HighwayConfig", "SCENARIOS", "Scenario", "TaskDrivenVehicle"]

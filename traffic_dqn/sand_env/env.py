"""The sand map of the original program, as a Gymnasium env (``traffic_dqn/Sand-v0``).

A car drives over an 800 x 600 map of cells; painted cells are sand. It shuttles between goal A
(top-left) and goal B (bottom-right), steering left, straight or right, with three sand sensors and
the heading to the goal as its only inputs. Every number is the original's
(``docs/original.md``); they live in :class:`~traffic_dqn.driving.DrivingConfig` (car, sensors,
reward) and :class:`SandConfig` (map).

Coordinates: ``sand[x, y]``, y grows up, origin bottom-left; headings in degrees counter-clockwise
from +x.

Observation, action, reward, termination and truncation: the shared task's
(:mod:`traffic_dqn.driving`, whose tables are the original's), with the obstacle made concrete:

===============  ===========================================================================
part             on the sand map
===============  ===========================================================================
observation[0]   the obstacle share is the share of sand cells (painted cells of the map);
                 the same for the left and right sensors
reward.obstacle  the car's cell is sand
reward.closer    ``progress = "straight"`` (default): the original's straight-line distance
                 shrank; ``progress = "road"``: the way to the goal over the road shrank (the
                 road distance of the cell under the car, :mod:`.road_distance`)
===============  ===========================================================================

Start: the map's centre heading +x at speed 6, as the original; ``start=(x, y, heading)`` (cells,
degrees) puts the car there instead; ``random_start=True`` (or ``reset(options={"random_start":
True})``) draws a road cell and a heading from the reset seed. The goal is A at reset; it flips to
the other end when the distance falls below 100. ``random_goals=True`` (or the reset option) draws
A and B too: two road cells at least ``3 x flip_distance`` apart, for training on many trips.

World size: the map's; a ``.png`` or ``.npy`` map of any size (at least 64 x 64) is read at its own
size, a built-in map at 800 x 600. Goals A and B sit at the map's top-left and bottom-right corners
(``goal_margin`` in from both edges) unless ``goal_a`` / ``goal_b`` give them in cells. A SUMO
network's sand map (``traffic-dqn sand-map SCENARIO``) comes with the scenario's goals and start
pose as these keys, so that a car trained on it meets the same task in SUMO, traffic aside.

Deliberate detail kept from the original: the sensors, the sand test and the distance are read at
the moved position *before* the border clamp, and the observation's ``o`` uses the clamped one.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any

import numpy as np

from traffic_dqn.config import ConfigError, check_ranges, ranged
from traffic_dqn.driving import DrivingConfig, DrivingEnv, HeadingTo, split_config
from traffic_dqn.grid import ObstacleGrid
from traffic_dqn.sand_env import maps
from traffic_dqn.sand_env.random_maps import random_map
from traffic_dqn.sand_env.road_distance import RoadTables, road_tables


@dataclass(frozen=True)
class SandConfig:
    """The sand world (the car and reward are in :class:`DrivingConfig`).

    ``goal_margin``: goal A is (m, H - m), goal B (W - m, m); the original used 10, its course
    version 20. ``goal_a`` / ``goal_b``: the goals in cells instead (``None``: those corners).
    ``start``: the start pose ``(x, y, heading in degrees)`` in cells (``None``: the map's centre
    heading +x). ``random_start``: draw the start pose from the reset seed (overrides ``start``).
    ``random_goals``: draw goals A and B from the reset seed (overrides the goals above).
    Goals and start must lie on the map. ``random_maps``: with ``map = "random"``, each reset
    draws one of the generated maps ``random:0`` .. ``random:<random_maps - 1>`` from the reset
    seed (:mod:`~traffic_dqn.sand_env.random_maps`). ``progress``: what ``closer`` measures,
    one of :data:`PROGRESS`; ``heading_to``: what the heading input points at
    (:data:`~traffic_dqn.driving.HeadingTo`), the waypoint ``route_lookahead`` steps down the
    way. Both ``"road"``
    and ``"route"`` use the road tables of the map's own goals A and B (no ``random_goals``):
    computed with the map (about 0.4 s for 800 x 600, again after painting), with ``map =
    "random"`` for each generated map the first time a reset draws it (3.8 MB each).
    """

    goal_margin: float = ranged(10.0, ge=0, cap=10_000)
    goal_a: tuple[float, float] | None = None
    goal_b: tuple[float, float] | None = None
    start: tuple[float, float, float] | None = None
    random_start: bool = False
    random_goals: bool = False
    random_maps: int = ranged(64, ge=1, cap=10_000)  # a map is drawn (and costs) when used
    progress: str = "straight"
    heading_to: HeadingTo = "goal"
    route_lookahead: int = ranged(40, ge=1, cap=100_000)

    def __post_init__(self) -> None:
        if self.progress not in PROGRESS:
            raise ConfigError(f"progress = {self.progress!r}: give one of {list(PROGRESS)}")
        check_ranges(self, "env")
        if self.random_goals and self.uses_road:
            raise ConfigError(f"{self.uses_road} measures the way to the map's own goals A and B; "
                              "drop random_goals (or use progress = 'straight' and heading_to = "
                              "'goal')")

    @property
    def uses_road(self) -> str:
        """The keys that need the map's road distances ('' if none)."""
        keys = [f"progress = {self.progress!r}"] if self.progress == "road" else []
        if self.heading_to == "route":
            keys.append("heading_to = 'route'")
        return " and ".join(keys)


#: the map source that gives every episode a generated map (SandConfig.random_maps)
RANDOM_MAP = "random"
#: what ``closer`` measures (SandConfig.progress)
PROGRESS = {
    "straight": "the straight-line distance to the goal (the original)",
    "road": "the shortest way to the goal over the road (road_distance.py)",
}


class SandEnv(DrivingEnv):
    """The original sand-map car; see the module docstring for spaces and rewards."""

    #: each overrides the SandConfig field of its name for one episode
    reset_options = ("random_start", "random_goals")
    world_key = "map"
    config_class = SandConfig
    heading_choice = "heading_to"
    seconds_per_tick = 1 / 60  # the original's clock
    batch_world = "traffic_dqn.sand_env.batch:SandBatch"
    batch_greedy_drive = True  # SandBatch.drive_greedy
    map_picture = True

    def __init__(
        self,
        map: str | os.PathLike | np.ndarray = "task1",  # noqa: A002 - the issue's keyword
        render_mode: str | None = None,
        **config: Any,
    ) -> None:
        self._set_render_mode(render_mode)
        self.sand_config, self.driving = split_config(config, SandConfig, "Sand-v0")
        self.driving = self.driving.at_tick(self.seconds_per_tick)  # sensor_horizon_s
        self.map_name = map if isinstance(map, str) else "custom"
        # a map file or array is read at its own size; a built-in map is 800 x 600; "random"
        # changes at reset
        random = isinstance(map, str) and map == RANDOM_MAP
        self._random_road: dict[int, RoadTables] = {}  # generated maps' tables, once each
        self.set_map(maps.load_map("random:0" if random else map, None, None))
        if random:
            self._random_road[0] = self.road
        super().__init__()

    # --- the map -----------------------------------------------------------------------------
    def set_map(self, sand: np.ndarray, road: RoadTables | None = None) -> None:
        """Use ``sand`` (a copy, 0/1) as the map and place the goals on it; before a reset.
        ``road``: its road tables, computed before for these goals (else computed if needed)."""
        sand = np.asarray(sand)
        if sand.ndim != 2 or sand.shape[0] < 64 or sand.shape[1] < 64:
            raise maps.MapError(f"a sand map must be a 2-D array of at least 64 x 64 cells, "
                                f"got shape {sand.shape}")
        self.grid = ObstacleGrid(sand)
        self.sand = self.grid.cells
        self._sand_stale = False
        self.world_width, self.world_height = self.sand.shape
        cfg, m = self.sand_config, self.sand_config.goal_margin
        self.map_goals = (self._on_map("goal_a", cfg.goal_a) or (m, self.world_height - m),
                          self._on_map("goal_b", cfg.goal_b) or (self.world_width - m, m))
        self.goal_a, self.goal_b = self.map_goals
        self._on_map("start", cfg.start)
        self._measure_road(road)

    def _measure_road(self, tables: RoadTables | None = None) -> None:
        """The road distance fields of goals A and B, and with heading_to = "route" their
        waypoint tables (:class:`~.road_distance.RoadTables`), where the config uses them:
        ``tables`` if given (a generated map's, computed before), else computed now."""
        cfg = self.sand_config
        if cfg.uses_road and tables is None:
            tables = road_tables(self.sand, self.map_goals, self.driving.flip_distance,
                                 cfg.route_lookahead if cfg.heading_to == "route" else None)
        self.road = tables if cfg.uses_road else RoadTables((), ())

    def _on_map(self, key: str, point: tuple[float, ...] | None) -> tuple[float, ...] | None:
        """``point`` (x, y, ...) unchanged if it lies on the map; a ConfigError naming ``key``
        otherwise."""
        if point is not None and not (0 <= point[0] <= self.world_width
                                      and 0 <= point[1] <= self.world_height):
            raise ConfigError(
                f"Sand-v0: {key} = {list(point)} lies off the {self.world_width} x "
                f"{self.world_height} map; give cells within 0..{self.world_width} x "
                f"0..{self.world_height}"
            )
        return point

    def swap_map(self, sand: np.ndarray) -> None:
        """Replace the map mid-episode (the app's map keys): the car keeps its place (moved inside
        the border of a smaller map) and the end it drives to. A map the config's goals or start
        do not fit raises and leaves the old map."""
        before, heading_for_a = self.sand, self.car.goal == self.goal_a
        try:
            self.set_map(sand)
        except (maps.MapError, ConfigError):
            self.set_map(before)
            raise
        self.car.goal = self.goal_a if heading_for_a else self.goal_b
        self.place_car(self.car.x, self.car.y)

    def paint(self, points: list[tuple[float, float]], brush: int, value: int = 1) -> None:
        """Stamp a ``brush`` x ``brush`` square of ``value`` (1 sand, 0 road) along the stroke
        through ``points`` (cells); the sensors see it from the next tick on."""
        maps.stamp_stroke(self.sand, points, brush, value)
        self._sand_stale = True

    def clear_sand(self) -> None:
        """Make the whole map road; the sensors see it from the next tick on."""
        self.sand[:] = 0
        self._sand_stale = True

    def refresh_sand(self) -> None:
        """Rebuild the sensors' lookups now, after ``self.sand`` was edited in place."""
        self.grid.refresh()
        self._measure_road()
        self._sand_stale = False

    def place_car(self, x: float, y: float, heading: float | None = None) -> None:
        """Move the car to ``(x, y)`` (held inside the border margin), keeping its speed; a new
        ``heading`` (degrees) turns its velocity with it. Sensors are read on the next tick."""
        car, margin = self.car, self.driving.border_margin
        car.x = min(max(x, margin), self.world_width - margin)
        car.y = min(max(y, margin), self.world_height - margin)
        if heading is not None:
            speed, rad = math.hypot(car.vx, car.vy), math.radians(heading)
            car.heading = heading % 360.0
            car.vx, car.vy = speed * math.cos(rad), speed * math.sin(rad)

    # --- what DrivingEnv asks of a backend ---------------------------------------------------
    def _after_move(self) -> None:
        if self._sand_stale:  # painted since the last tick: once however many strokes came in
            self.refresh_sand()

    def _obstacle_at(self, x: float, y: float) -> bool:
        return self.grid.blocked(x, y)

    def _car_cell(self) -> tuple[int, int]:
        car = self.car
        return (min(max(int(car.x), 0), self.world_width - 1),
                min(max(int(car.y), 0), self.world_height - 1))

    def _progress(self, distance: float) -> float:
        if self.sand_config.progress != "road":
            return distance
        return float(self.road.fields[self.car.goal != self.goal_a][self._car_cell()])

    def _heading_target(self) -> tuple[float, float]:
        if not self.road.waypoints:
            return self.car.goal
        x, y = self._car_cell()
        cell = self.road.waypoints[self.car.goal != self.goal_a][x * self.world_height + y]
        return cell // self.world_height + 0.5, cell % self.world_height + 0.5

    def _signal(self, x: float, y: float) -> float:
        window = self.driving.sensor_window
        half = window // 2
        return self.grid.count(int(x) - half, int(y) - half, window) / (window * window)

    def _start_pose(self, options: dict[str, Any]) -> tuple[float, float, float]:
        cfg = self.sand_config
        if self.map_name == RANDOM_MAP:
            index = int(self.np_random.integers(cfg.random_maps))
            self.set_map(random_map(index), self._random_road.get(index))
            if cfg.uses_road:
                self._random_road[index] = self.road
        road = None
        if options.get("random_goals", cfg.random_goals):
            road = self._road_cells()
            self.goal_a, self.goal_b = self._random_goals(road)
        else:
            self.goal_a, self.goal_b = self.map_goals
        if not options.get("random_start", cfg.random_start):
            if cfg.start is not None:
                x, y, heading = cfg.start
                return float(x), float(y), float(heading) % 360.0
            return self.world_width / 2, self.world_height / 2, 0.0
        road = self._road_cells() if road is None else road
        if len(road) == 0:
            return self.world_width / 2, self.world_height / 2, 0.0
        x, y = road[self.np_random.integers(len(road))]
        heading = float(self.np_random.uniform(0.0, 360.0))
        return float(x), float(y), heading

    def _road_cells(self) -> np.ndarray:
        """Centres of the road cells at least ``border_margin`` from every edge, shape (n, 2)."""
        m = int(self.driving.border_margin)
        return np.argwhere(self.sand[m:-m, m:-m] == 0) + (m + 0.5)

    def _random_goals(self, road: np.ndarray) -> tuple[tuple[float, float], tuple[float, float]]:
        """Two road cells at least 3 x flip_distance apart (the map's goals if none are found)."""
        apart = 3 * self.driving.flip_distance
        if len(road) >= 2:
            for _ in range(100):
                a, b = road[self.np_random.integers(len(road), size=2)]
                if np.hypot(*(a - b)) >= apart:
                    return (float(a[0]), float(a[1])), (float(b[0]), float(b[1]))
        return self.map_goals

    def _static_obstacles(self) -> np.ndarray:
        return self.sand


__all__ = ["SandEnv", "SandConfig", "DrivingConfig"]

"""The sand-map car on a real SUMO road network, as a Gymnasium env (``traffic_dqn/Sumo-v0``).

The same 5 inputs, 3 actions and reward terms as the sand map (:mod:`traffic_dqn.driving`), so a
brain trained there drives here unchanged. The world is in sand cells of ``cell_size`` metres
(default 0.25: the road speed of 6 cells per 0.1 s tick is 15 m/s, the 20 x 10 cell car is
5 x 2.5 m, the sensors look 7.5 m ahead); SUMO's metres are converted at its edge. The obstacle
is everything off the drivable area (lanes with their widths and junctions, rasterised once) and
every other vehicle's footprint (read from SUMO each tick). Background traffic is SUMO's own.

    gymnasium.make("traffic_dqn/Sumo-v0", scenario="grid")   # or highway, roundabout, intersection
    gymnasium.make("traffic_dqn/Sumo-v0", scenario="my.toml", vehicles=150, end_on_collision=True)
    gymnasium.make("traffic_dqn/Sumo-v0", scenario="city.net.xml")   # goals picked from the net

A bare ``.net.xml`` (or a scenario file without goals) gets goals A and B picked from the road:
the points nearest the network's top-left and bottom-right corners, as A and B sit on the sand
map, or nearest the bottom-left and top-right corners if those lie farther apart.

Keyword arguments are flat: ``scenario``, ``render_mode``, any :class:`SumoConfig` key (they
override the scenario file's) and any :class:`~traffic_dqn.driving.DrivingConfig` key.

Observation, ``Box(-1, 1, (5,), float32)``:

=====  ======  ===========================================================================
index  name    meaning
=====  ======  ===========================================================================
0      front   obstacle share (off-road or a vehicle) in the 20 x 20 cell window 30 cells
               ahead (heading + 0 deg); 1.0 when the window would leave the world
1      left    the same at heading + 30 deg
2      right   the same at heading - 30 deg
3      o       signed angle from the car's velocity to its target, degrees / 180, in
               (-1, 1]; negative when the target is to the left, 0 when dead ahead. The target
               is set by ``heading_to``: ``route`` (default) a waypoint ``route_lookahead``
               cells down the fastest road route to the goal (SUMO's findRoute; the
               shortest where speeds are equal), ``goal`` the goal itself
4      -o      minus index 3
=====  ======  ===========================================================================

Action, ``Discrete(3)``:

=====  ========  ===================================
index  name      effect on the heading (after moving)
=====  ========  ===================================
0      straight  + 0 deg
1      left      + 20 deg (counter-clockwise)
2      right     - 20 deg (clockwise)
=====  ========  ===================================

Reward: one named term per tick, as on sand:

=========  ============================================================  ======
term       when                                                          reward
=========  ============================================================  ======
obstacle   the car is off the road, or touches another vehicle (the car  -1.0
           then also slows to 1 cell/tick, 2.5 m/s)
closer     road, distance to the goal strictly smaller than last tick's  +0.1
away       road, otherwise                                               -0.2
border     within 10 cells of the world's edge (the position is clamped) -1.0
=========  ============================================================  ======

``info``: the shared keys (``traffic_dqn.driving.INFO_KEYS``) plus ``collision`` (the car's
footprint overlaps another vehicle's this tick), ``collisions`` (contacts since reset; a
contact lasting several ticks counts once) and ``speed`` (the car's speed this tick, m/s).

Termination: never, unless ``end_on_collision=True``: then a tick with ``collision`` ends the
episode (``terminated``, not truncated: the crash is part of the task, not a time limit).
Truncation: after ``max_ticks`` ticks (default 10,000; 0 = never).

Goals A and B are the scenario's (metres); the car shuttles between them and the goal flips
within ``flip_distance`` (100 cells, 25 m), as on sand. Start: on the road near B, on the edge
from which A is cheapest to reach by road, heading along the lane, goal A; ``random_start=True``
(or ``reset(options={"random_start": True})``) draws a point of the road network and drives along
its lane.

Why the route heading is the default: on sand, the straight line to the goal crosses open road;
on a street network it crosses buildings, so a sand brain steering by it would leave the road at
once. A waypoint on the road route ahead is what the straight line meant on an open map (and the
same thing there): the direction to go. ``heading_to="goal"`` keeps the sand map's literal
meaning. The reward still counts straight-line distance, exactly as on sand.

Traffic and its reaction to the car: see :mod:`traffic_dqn.sumo_env.simulation` (SUMO's own
drivers; they see the car as a vehicle on its lane when it is on the road, not when off it).

Reset: ``reset(seed=s)`` uses SUMO's ``--seed`` derived from ``s`` and the traffic warmed up
for it (``warmup_s`` simulated seconds, once per seed, then restored by ``loadState``); the same
seed gives the same trajectory. ``reset()`` without a seed keeps the current warm traffic and
runs it on for a random 0 to ``reset_jitter_s`` seconds. Nothing carries over between episodes:
every episode starts from a fresh SUMO load of the saved state.

libsumo runs one simulation per process: a second SumoEnv in one process raises
:class:`SumoError` (use worker processes: TorchRL's MultiSyncCollector or ParallelEnv).
SUMO failing mid-episode raises :class:`SumoError` naming the scenario and the tick; the next
``reset()`` starts SUMO afresh. ``sumo_gui=True`` runs the simulation in ``sumo-gui`` (through
traci, much slower) where a display exists.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from traffic_dqn.config import ConfigError, from_dict
from traffic_dqn.driving import (
    CAR_LENGTH,
    CAR_WIDTH,
    DrivingConfig,
    DrivingEnv,
    heading_error,
    split_config,
)
from traffic_dqn.sumo_env.geometry import footprint_mask, rectangles_touch
from traffic_dqn.sumo_env.roadmap import load_roadmap
from traffic_dqn.sumo_env.route import RouteGuide
from traffic_dqn.sumo_env.scenario import (
    SumoConfig,
    SumoError,
    check_network,
    load_scenario,
    networks_dir,
)
from traffic_dqn.sumo_env.simulation import Simulation

RESET_OPTIONS = ("random_start",)


class SumoEnv(DrivingEnv):
    """The driving task on a SUMO network; see the module docstring for spaces and rewards."""

    world_key = "scenario"
    config_class = SumoConfig
    one_per_process = True  # libsumo: one simulation per process
    reports_collisions = True
    heading_choice = "heading_to"

    def __init__(
        self,
        scenario: str | os.PathLike = "grid",
        render_mode: str | None = None,
        **config: Any,
    ) -> None:
        modes = DrivingEnv.metadata["render_modes"]
        if render_mode is not None and render_mode not in modes:
            raise ConfigError(f"render_mode {render_mode!r} is not one of {modes}")
        self.render_mode = render_mode
        source = load_scenario(scenario)
        self.scenario = source.name
        where = f"Sumo-v0 (scenario {source.name!r})"
        _, self.driving = split_config(config, SumoConfig, where)
        own = {key: value for key, value in config.items()
               if key not in DrivingConfig.__dataclass_fields__}
        self.config = cfg = from_dict(SumoConfig, {**source.values, **own}, where)
        net_path = Path(cfg.network).expanduser().resolve()
        if not net_path.is_file():
            raise SumoError(f"scenario {source.name!r}: network file {net_path} not found")
        if networks_dir().resolve() not in net_path.parents:
            check_network(net_path, source.name)
        if cfg.sumo_gui and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise SumoError(
                f"scenario {source.name!r}: sumo_gui=True needs a display, and DISPLAY is not "
                "set here; watch with render_mode='rgb_array' (frames) or 'human' instead"
            )
        try:
            self.roadmap = load_roadmap(net_path, cfg.cell_size, cfg.margin_m)
        except SumoError as err:
            raise SumoError(f"scenario {source.name!r}: {err}") from None
        self.sand = self.roadmap.sand  # the static obstacle raster, for renderers
        self.world_width, self.world_height = self.roadmap.width, self.roadmap.height
        picked = self.roadmap.far_apart() if None in (cfg.goal_a, cfg.goal_b) else None
        self.goal_a = self._goal_cells("goal_a", cfg.goal_a or picked[0])
        self.goal_b = self._goal_cells("goal_b", cfg.goal_b or picked[1])

        self.seconds_per_tick = cfg.step_length
        self.metadata = {**DrivingEnv.metadata, "render_fps": round(1 / cfg.step_length)}
        self._car_half = (CAR_LENGTH / 2, CAR_WIDTH / 2)
        self.sim = Simulation(
            net_path, self.roadmap, source.name,
            step_length=cfg.step_length, vehicles=cfg.vehicles, warmup_s=cfg.warmup_s,
            ego_size_m=(CAR_LENGTH * cfg.cell_size, CAR_WIDTH * cfg.cell_size),
            gui=cfg.sumo_gui,
        )
        self.guide = RouteGuide(self.roadmap, self.sim, cfg.route_lookahead,
                                self.driving.flip_distance)
        super().__init__()
        self._traffic_seed: int | None = None
        self._seeded = False
        self._default_start: tuple[float, float, float] | None = None
        # other vehicles near the car: (centre x, centre y, heading in radians), cells; plain
        # tuples, since a tick sees a few of them and numpy's per-call cost would dominate
        self._vehicles: list[tuple[float, float, float]] = []
        self._vehicle_half = (0.0, 0.0)
        self._touching = False
        self._collisions = 0
        self._speed = 0.0
        self._renderer = None

    def _goal_cells(self, name: str, metres: tuple[float, float]) -> tuple[float, float]:
        x, y = self.roadmap.to_cells(*metres)
        margin = self.driving.border_margin
        if not (margin <= x <= self.world_width - margin
                and margin <= y <= self.world_height - margin):
            low = self.roadmap.to_metres(margin, margin)
            high = self.roadmap.to_metres(self.world_width - margin, self.world_height - margin)
            raise ConfigError(
                f"scenario {self.scenario!r}: {name} = {tuple(metres)} m lies outside the world "
                f"({low[0]:.1f}..{high[0]:.1f} x {low[1]:.1f}..{high[1]:.1f} m)"
            )
        return x, y

    # --- reset ---------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self._seeded = seed is not None
        return super().reset(seed=seed, options=options)

    def _start_pose(self, options: dict[str, Any]) -> tuple[float, float, float]:
        unknown = set(options) - set(RESET_OPTIONS)
        if unknown:
            raise ConfigError(f"unknown reset option(s) {sorted(unknown)}; valid: {RESET_OPTIONS}")
        cfg, rng = self.config, self.np_random
        if self._seeded or self._traffic_seed is None:
            self._traffic_seed = int(rng.integers(2**31 - 1))
        jitter = int(rng.integers(round(cfg.reset_jitter_s / cfg.step_length) + 1))
        reach = (self.driving.sensor_distance + self.driving.sensor_window / math.sqrt(2)
                 + math.hypot(*self._car_half))
        # SUMO measures between front bumpers, the reach between centres: add both lengths
        context_m = (reach + CAR_LENGTH) * cfg.cell_size + self.sim.background_size_m[0]
        self.sim.begin_episode(self._traffic_seed, jitter, int(rng.integers(2**31 - 1)), context_m)
        length, width = self.sim.background_size_m
        self._vehicle_half = (length / 2 / cfg.cell_size, width / 2 / cfg.cell_size)
        self._vehicles = []
        self._touching, self._collisions, self._speed = False, 0, 0.0
        self.guide.reset()
        if options.get("random_start", cfg.random_start):
            return self.roadmap.random_pose(rng)
        if self._default_start is None:
            self._default_start = self.guide.start_pose(self.goal_b, self.goal_a)
        return self._default_start

    # --- what DrivingEnv asks of a backend -----------------------------------------------------
    def _after_move(self) -> None:
        car, cfg = self.car, self.config
        rad = math.radians(car.heading)
        # SUMO places a vehicle by its front bumper; the car's reference point is its centre.
        half = self._car_half[0]
        front = car.x + half * math.cos(rad), car.y + half * math.sin(rad)
        x_m, y_m = self.roadmap.to_metres(*front)
        nearby = self.sim.advance(x_m, y_m, (90.0 - car.heading) % 360.0, car.tick)
        self._vehicles = self._vehicle_footprints(nearby)
        touching = self._touches_vehicle(car.x, car.y, car.heading)
        if touching and not self._touching:
            self._collisions += 1
        self._touching = touching
        moved = math.hypot(car.vx, car.vy) if car.tick else 0.0  # reset places, it does not move
        self._speed = moved * cfg.cell_size / cfg.step_length

    def _vehicle_footprints(self, nearby: dict) -> list[tuple[float, float, float]]:
        tc = self.sim.sumo.constants
        to_cells, half = self.roadmap.to_cells, self._vehicle_half[0]
        rows = []
        for values in nearby.values():
            heading = math.radians(90.0 - values[tc.VAR_ANGLE])
            fx, fy = to_cells(*values[tc.VAR_POSITION])
            rows.append((fx - half * math.cos(heading), fy - half * math.sin(heading), heading))
        return rows

    def _vehicles_within(self, x: float, y: float, reach: float):
        return [v for v in self._vehicles if math.hypot(v[0] - x, v[1] - y) <= reach]

    def _touches_vehicle(self, x: float, y: float, heading_degrees: float) -> bool:
        if not self._vehicles:
            return False
        (cl, cw), (vl, vw) = self._car_half, self._vehicle_half
        close = self._vehicles_within(x, y, math.hypot(cl, cw) + math.hypot(vl, vw))
        car = (x, y, math.radians(heading_degrees), cl, cw)
        return any(rectangles_touch(car, (vx, vy, vh, vl, vw)) for vx, vy, vh in close)

    def _obstacle_at(self, x: float, y: float) -> bool:
        return self.roadmap.off_road(x, y) or self._touches_vehicle(x, y, self.car.heading)

    def _signal(self, x: float, y: float) -> float:
        window = self.driving.sensor_window
        half = window // 2
        x0, y0 = int(x) - half, int(y) - half
        count = self.roadmap.off_road_count(x0, y0, window)
        if self._vehicles:
            vl, vw = self._vehicle_half
            close = self._vehicles_within(x, y, window / math.sqrt(2) + math.hypot(vl, vw))
            if close:
                cells = np.arange(window) + 0.5
                covered = footprint_mask(x0 + cells, y0 + cells, close, vl, vw)
                # cells already off the road are counted once
                count += int((covered & self.roadmap.road[x0:x0 + window, y0:y0 + window]).sum())
        return count / (window * window)

    def _observation(self) -> np.ndarray:
        if self.config.heading_to == "goal":
            return super()._observation()
        car = self.car
        tx, ty = self.guide.waypoint(car.x, car.y, car.goal)
        # DrivingEnv's observation with the waypoint in the goal's place
        o = heading_error(car.vx, car.vy, tx - car.x, ty - car.y)
        front, left, right = car.signals
        return np.array((front, left, right, o, -o), dtype=np.float32)

    def _extra_info(self, info: dict[str, Any]) -> None:
        info["collision"] = self._touching
        info["collisions"] = self._collisions
        info["speed"] = self._speed

    def step(self, action):
        observation, reward, terminated, truncated, info = super().step(action)
        terminated = terminated or (self.config.end_on_collision and info["collision"])
        return observation, reward, terminated, truncated, info

    # --- rendering and the end -----------------------------------------------------------------
    def render(self):
        if self.render_mode is None:
            return None
        if self._renderer is None:
            from traffic_dqn.sumo_env.render import SumoRenderer

            self._renderer = SumoRenderer(self, human=self.render_mode == "human")
        return self._renderer.draw()

    def vehicle_footprints(self, everywhere: bool = False):
        """Other vehicles as rows of centre x, y (cells) and heading (radians), and their half
        length and half width in cells: those near the car, as the sensors saw them this tick,
        or with ``everywhere`` all of them (read from SUMO: for pictures)."""
        if everywhere:
            return self._vehicle_footprints(self.sim.all_vehicles()), self._vehicle_half
        return self._vehicles, self._vehicle_half

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if hasattr(self, "sim"):
            self.sim.close()
        super().close()


__all__ = ["SumoEnv", "SumoConfig", "SumoError", "DrivingConfig"]

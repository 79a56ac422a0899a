"""The sand-map car on a real SUMO road network, as a Gymnasium env (``traffic_dqn/Sumo-v0``).

The same 5 inputs, 3 actions and reward terms as the sand map (:mod:`traffic_dqn.driving`), so a
brain trained there drives here unchanged. The world is in sand cells of ``cell_size`` metres
(default 0.25: the road speed of 6 cells per 0.1 s tick is 15 m/s, the 20 x 10 cell car is
5 x 2.5 m unless ``car_size_m`` says otherwise, the sensors look 7.5 m ahead); SUMO's metres are
converted at its edge. The obstacle is everything off the drivable area (lanes with their
widths and junctions, rasterised once) and every other vehicle's footprint (read from SUMO each
tick). Background traffic is SUMO's own.

    gymnasium.make("traffic_dqn/Sumo-v0", scenario="grid")   # or highway, roundabout, intersection
    gymnasium.make("traffic_dqn/Sumo-v0", scenario="my.toml", vehicles=150, end_on_collision=True)
    gymnasium.make("traffic_dqn/Sumo-v0", scenario="city.net.xml")   # goals picked from the net

A bare ``.net.xml`` (or a scenario file without goals) gets goals A and B picked from the road:
the points nearest the network's top-left and bottom-right corners, as A and B sit on the sand
map, or nearest the bottom-left and top-right corners if those lie farther apart.

Keyword arguments are flat: ``scenario``, ``render_mode``, any :class:`SumoConfig` key (they
override the scenario file's) and any :class:`~traffic_dqn.driving.DrivingConfig` key.

Observation, action, reward, termination and truncation: the shared task's
(:mod:`traffic_dqn.driving`), with these differences:

===============  ===========================================================================
part             in SUMO
===============  ===========================================================================
observation[0]   a cell is an obstacle when it is off the road (off every lane and junction)
                 or under another vehicle's footprint (with ``wrong_way_obstacle``, or on a
                 lane that runs against the car); the same for the left and right
observation[3]   the target is set by ``heading_to``: ``route`` (default) a waypoint
                 ``route_lookahead`` cells down the fastest road route to the goal (SUMO's
                 findRoute; the shortest where speeds are equal), ``goal`` the goal itself
reward.obstacle  the car is off the road (off every lane and junction; 1 cell/tick is 2.5 m/s)
                 or, with ``wrong_way_obstacle``, on a lane that runs against it
reward.collision the car touches another vehicle (``reward_collision``; it slows as off the
                 road)
info.collision   the car's footprint overlaps another vehicle's this tick
info.collisions  contacts since reset; a contact lasting several ticks counts once
info.speed       the car's speed this tick, m/s (with ``car_following``, slowed behind a
                 slower leader)
termination      only with ``end_on_collision=True``: a tick with ``collision`` ends the
                 episode (``terminated``, not truncated: the crash is part of the task)
===============  ===========================================================================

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
seed gives the same trajectory, in any process and whatever SUMO ran before in it. ``reset()``
without a seed keeps the current warm traffic and runs it on for a random 0 to
``reset_jitter_s`` seconds. Nothing carries over between episodes:
every episode starts from a fresh SUMO load of the saved state.

libsumo runs one simulation per process: a second SumoEnv in one process raises
:class:`SumoError` (use worker processes: TorchRL's MultiSyncCollector or ParallelEnv).
SUMO failing mid-episode raises :class:`SumoError` naming the scenario and the tick; the next
``reset()`` starts SUMO afresh. ``sumo_gui=True`` runs the simulation in ``sumo-gui`` (through
traci, in real time, the car magenta and followed; see :mod:`traffic_dqn.sumo_env.gui`)
where a display exists; ``traffic-dqn evaluate BRAIN --env sumo:grid --gui`` drives a brain so.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from traffic_dqn.config import ConfigError, from_dict
from traffic_dqn.driving import (
    TRAFFIC_REWARD_TERMS,
    DrivingConfig,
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
from traffic_dqn.render import TRAFFIC, Box, Frame
from traffic_dqn.sumo_env.geometry import footprints, runs_against, sense, touches
from traffic_dqn.sumo_env.gui import check_gui
from traffic_dqn.sumo_env.roadmap import load_roadmap
from traffic_dqn.sumo_env.route import RouteGuide
from traffic_dqn.sumo_env.scenario import (
    SumoConfig,
    SumoError,
    check_network,
    load_scenario,
    networks_dir,
)
from traffic_dqn.sumo_env.simulation import EGO, Simulation


class SumoEnv(DrivingEnv):
    """The driving task on a SUMO network; see the module docstring for spaces and rewards."""

    reset_options = ("random_start",)
    ego = EGO  # the car's vehicle id in SUMO
    world_key = "scenario"
    config_class = SumoConfig
    one_per_process = True  # libsumo: one simulation per process
    batch_world = "traffic_dqn.sumo_env.multi:SumoBatch"  # K cars share one simulation
    reports_collisions = True
    reward_terms = TRAFFIC_REWARD_TERMS
    heading_choice = "heading_to"
    gui_key = "sumo_gui"
    map_picture = True  # the network's road raster
    sand_map = "traffic_dqn.sumo_env.sand_map:world_sand_map"

    def __init__(
        self,
        scenario: str | os.PathLike = "grid",
        render_mode: str | None = None,
        **config: Any,
    ) -> None:
        self._set_render_mode(render_mode)
        source = load_scenario(scenario)
        self.scenario = source.name
        where = f"Sumo-v0 (scenario {source.name!r})"
        _, self.driving = split_config(config, SumoConfig, where)
        own = {key: value for key, value in config.items()
               if key not in DrivingConfig.__dataclass_fields__}
        self.config = cfg = from_dict(SumoConfig, {**source.values, **own}, where)
        self.driving = self.driving.at_tick(cfg.step_length)  # sensor_horizon_s
        net_path = Path(cfg.network).expanduser().resolve()
        if not net_path.is_file():
            raise SumoError(f"scenario {source.name!r}: network file {net_path} not found")
        if networks_dir().resolve() not in net_path.parents:
            check_network(net_path, source.name)
        if cfg.sumo_gui:
            check_gui(source.name)
        try:
            self.roadmap = load_roadmap(net_path, cfg.cell_size, cfg.margin_m, cfg.road_raster)
        except SumoError as err:
            raise SumoError(f"scenario {source.name!r}: {err}") from None
        self.sand = self.roadmap.sand  # the static obstacle raster, for renderers
        self.world_width, self.world_height = self.roadmap.width, self.roadmap.height
        try:
            picked = self.roadmap.far_apart() if None in (cfg.goal_a, cfg.goal_b) else None
        except SumoError as err:
            raise SumoError(f"scenario {source.name!r}: {err}") from None
        self.goal_a = self._goal_cells("goal_a", cfg.goal_a or picked[0])
        self.goal_b = self._goal_cells("goal_b", cfg.goal_b or picked[1])

        self.seconds_per_tick = cfg.step_length
        self.metres_per_cell = cfg.cell_size
        self.metadata = {**DrivingEnv.metadata, "render_fps": round(1 / cfg.step_length)}
        if cfg.car_size_m is not None:
            self.car_size = (cfg.car_size_m[0] / cfg.cell_size, cfg.car_size_m[1] / cfg.cell_size)
        self._car_half = (self.car_size[0] / 2, self.car_size[1] / 2)
        self.sim = self._simulation(net_path, source.name)
        self.guide = RouteGuide(self.roadmap, self.sim, cfg.route_lookahead,
                                self.driving.flip_distance, self.ego, cfg.route_keeps_direction,
                                cfg.route_turn_lanes)
        super().__init__()
        self._traffic_seed: int | None = None
        self._seeded = False
        self._default_start: tuple[float, float, float] | None = None
        # background vehicles near the car: rows ``seen`` of ``vehicles`` (centre x, y in
        # cells, heading in radians); every car of the simulation (a batch's egos) as such
        # rows, and which row is this car
        self._vehicles, self._seen = np.empty((0, 3)), np.empty(0, dtype=np.int64)
        self._vehicle_speeds, self._car_speeds = np.empty(0), np.empty(0)  # m/s, cells/tick
        self._vehicle_half = (0.0, 0.0)
        self._cars, self._row = np.empty((0, 3)), 0
        self._sensors: CarSensors | None = None  # made at the first step (a batch has its own)
        self._signals: tuple[float, float, float] = (0.0, 0.0, 0.0)  # sensed after SUMO's step
        self._sensor_points: list[tuple[float, float]] = []
        self._touching = False
        self._touch_pose: tuple[float, float, float] | None = None  # where _touching holds
        self._collisions = 0
        self._speed = 0.0

    def _simulation(self, net_path: Path, scenario: str, **options: Any) -> Simulation:
        """The SUMO simulation this car drives in: its own (a batch's egos share one)."""
        cfg = self.config
        return Simulation(
            net_path, self.roadmap, scenario,
            step_length=cfg.step_length, vehicles=cfg.vehicles, warmup_s=cfg.warmup_s,
            ego_size_m=(self.car_size[0] * cfg.cell_size, self.car_size[1] * cfg.cell_size),
            gui=cfg.sumo_gui, **options,
        )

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
    def _start_episode(self, seed: int | None, options: dict[str, Any] | None) -> None:
        self._seeded = seed is not None
        super()._start_episode(seed, options)

    def _start_pose(self, options: dict[str, Any]) -> tuple[float, float, float]:
        self._restore_traffic()
        return self._car_start(options)

    def _restore_traffic(self) -> None:
        """A new episode of the simulation: the warm traffic of this episode's traffic seed."""
        cfg, rng = self.config, self.np_random
        if self._seeded or self._traffic_seed is None:
            self._traffic_seed = int(rng.integers(2**31 - 1))
        jitter = int(rng.integers(round(cfg.reset_jitter_s / cfg.step_length) + 1))
        reach = (self.driving.sensor_distance + self.driving.sensor_window / math.sqrt(2)
                 + math.hypot(*self._car_half))
        # SUMO measures between front bumpers, the reach between centres: add both lengths
        length = self.car_size[0]
        context_m = (reach + length) * cfg.cell_size + self.sim.background_size_m[0]
        if cfg.car_following != "none":  # the leader may lie beyond the sensors
            context_m = max(context_m, LEADER_RANGE_M + (length * cfg.cell_size
                                                         + self.sim.background_size_m[0]))
        self.sim.begin_episode(self._traffic_seed, jitter, int(rng.integers(2**31 - 1)), context_m)

    def _car_start(self, options: dict[str, Any]) -> tuple[float, float, float]:
        """The car's own part of a reset: its state cleared, its start pose drawn."""
        cfg, rng = self.config, self.np_random
        length, width = self.sim.background_size_m
        self._vehicle_half = (length / 2 / cfg.cell_size, width / 2 / cfg.cell_size)
        self._seen, self._cars, self._row = np.empty(0, dtype=np.int64), np.empty((0, 3)), 0
        self._vehicle_speeds, self._car_speeds = np.empty(0), np.empty(0)
        self._touching, self._collisions, self._speed = False, 0, 0.0
        self._touch_pose = None
        self.guide.reset()
        if options.get("random_start", cfg.random_start):
            pose = self.roadmap.random_pose(rng)
        else:
            if self._default_start is None:
                self._default_start = self.guide.start_pose(self.goal_b, self.goal_a)
            pose = self._default_start
        return self._free_start(pose) if cfg.free_start else pose

    def _free_start(self, pose: tuple[float, float, float]) -> tuple[float, float, float]:
        """``pose``, or the pose nearest it along its edge (half a car length at a time) where
        the car's footprint, lengthened by half a car at each end, touches no vehicle that SUMO
        has now; ``pose`` if none on the edge is free (``free_start``)."""
        rows = self.sim.all_vehicles()
        if not len(rows):
            return pose
        vehicles, no_egos = self._footprints(rows), np.empty((0, 3))
        car_length = self.car_size[0]
        room = (car_length, self._car_half[1])

        def free(p):
            return not touches(p[0], p[1], math.radians(p[2]), vehicles, self._vehicle_half,
                               no_egos, room)

        if free(pose):
            return pose
        _, edge_id, along = self.roadmap.nearest_on_edges(pose[0], pose[1], 0.0)[0]
        length, step = self.roadmap.edges[edge_id].along[-1], car_length / 2
        for k in range(1, int(length / step) + 1):
            for candidate in (along - k * step, along + k * step):
                if step <= candidate <= length - step:
                    shifted = self.roadmap.pose_on_edge(edge_id, candidate)
                    if free(shifted):
                        return shifted
        return pose

    # --- what DrivingEnv asks of a backend -----------------------------------------------------
    def _after_move(self) -> None:
        self._place()
        self.sim.step(self.car.tick, self.sumo_speeds())
        if self._sensors is None:
            self._sensors = CarSensors([self])
        self._sensors.sense()

    def _place(self) -> None:
        """Hand the car's pose to SUMO (it moves the vehicle there on its next step)."""
        self.sim.place(*self.sumo_pose(), self.car.tick)

    def sumo_speeds(self) -> tuple[tuple[str, float], ...]:
        """``((vehicle id, m/s),)``: the car's speed for SUMO's drivers, this tick's move (at a
        reset the speed it sets off at), with ``sumo_sees_speed``; else ``()``: SUMO's own
        inference."""
        if not self.config.sumo_sees_speed:
            return ()
        cfg = self.config
        return ((self.ego, math.hypot(self.car.vx, self.car.vy) * cfg.cell_size
                 / cfg.step_length),)

    def sumo_pose(self) -> tuple[str, float, float, float]:
        """(vehicle id, front bumper x, y in metres, SUMO angle) of the car: where SUMO puts it."""
        car = self.car
        rad = math.radians(car.heading)
        # SUMO places a vehicle by its front bumper; the car's reference point is its centre.
        half = self._car_half[0]
        front = car.x + half * math.cos(rad), car.y + half * math.sin(rad)
        x_m, y_m = self.roadmap.to_metres(*front)
        return self.ego, x_m, y_m, (90.0 - car.heading) % 360.0

    def _sensed(self, signals: list[float], points: list[list[float]], touching: bool,
                vehicles: np.ndarray, vehicle_speeds: np.ndarray, seen: np.ndarray,
                cars: np.ndarray, car_speeds: np.ndarray, row: int) -> None:
        """After SUMO's step, what :class:`CarSensors` found: the sensors' ``signals`` at
        ``points``, whether the car is ``touching`` another vehicle, the background vehicles
        near it (rows ``seen`` of ``vehicles``, their ``vehicle_speeds`` in m/s) and every car
        of the simulation (``cars``, this one in ``row``, their ``car_speeds`` in cells/tick);
        then contact and speed."""
        car, cfg = self.car, self.config
        self._signals, self._sensor_points = tuple(signals), [tuple(p) for p in points]
        self._vehicles, self._seen, self._cars, self._row = vehicles, seen, cars, row
        self._vehicle_speeds, self._car_speeds = vehicle_speeds, car_speeds
        self._touch_pose = (car.x, car.y, car.heading)  # _obstacle_at asks for it again
        if touching and not self._touching:
            self._collisions += 1
        self._touching = touching
        moved = math.hypot(car.vx, car.vy) if car.tick else 0.0  # reset places, it does not move
        self._speed = moved * cfg.cell_size / cfg.step_length

    def _read_sensors(self) -> None:
        # sensed already, after SUMO's step (CarSensors: one compiled call for every car)
        self.car.signals, self.car.sensor_points = self._signals, self._sensor_points

    def _touches_vehicle(self, x: float, y: float, heading_degrees: float) -> bool:
        others = np.delete(self._cars, self._row, axis=0)
        return bool(touches(x, y, math.radians(heading_degrees), self._vehicles[self._seen],
                            self._vehicle_half, others, self._car_half))

    def lane_directions(self) -> tuple[np.ndarray, np.ndarray]:
        """The lanes' directions the sensing kernel reads (``wrong_way_obstacle``), else two
        empty rasters: no lane runs against the car."""
        if self.config.wrong_way_obstacle:
            return self.roadmap.lane_directions
        return np.zeros((0, 0)), np.zeros((0, 0))

    def _obstacle_at(self, x: float, y: float) -> bool:
        if self.roadmap.off_road(x, y):
            return True
        if self.config.wrong_way_obstacle and runs_against(
                *self.roadmap.lane_directions, x, y, math.radians(self.car.heading)):
            return True
        heading = self.car.heading
        if (x, y, heading) == self._touch_pose:
            return self._touching
        return self._touches_vehicle(x, y, heading)

    def _touching_traffic(self) -> bool:
        return self._touching

    def _next_speed(self, on_obstacle: bool) -> float:
        speed = super()._next_speed(on_obstacle)
        rule = self.config.car_following
        if rule == "none" or on_obstacle:
            return speed
        cfg = self.config
        accel = (self.sim.ego_accel if rule == "sumo" else IDM["accel"]) * cfg.step_length ** 2
        return followed_speed(speed, self._following_speed(rule),
                              math.hypot(self.car.vx, self.car.vy), accel / cfg.cell_size)

    def leader(self) -> tuple[float, float] | None:
        """The vehicle ahead in the car's path, as the sensors last saw the traffic: ``(gap in
        metres from the car's front bumper, its speed along the car's heading in m/s)``, or None
        within :data:`LEADER_RANGE_M` (:func:`~traffic_dqn.following.path_leader`; a
        batch's other egos count as vehicles); with ``stop_at_red``, a red light's stop line
        on the car's lane counts as a standing vehicle."""
        car, cfg = self.car, self.config
        heading, to_cells = math.radians(car.heading), cfg.step_length / cfg.cell_size
        margin, reach = LEADER_MARGIN_M / cfg.cell_size, LEADER_RANGE_M / cfg.cell_size
        sweep = cfg.yield_horizon_s / cfg.step_length
        found = [path_leader(car.x, car.y, heading, self._car_half, margin, reach,
                             self._vehicles[self._seen], self._vehicle_half,
                             self._vehicle_speeds[self._seen] * to_cells, sweep)]
        if len(self._cars) > 1:
            others = np.ones(len(self._cars), dtype=bool)
            others[self._row] = False
            found.append(path_leader(car.x, car.y, heading, self._car_half, margin, reach,
                                     self._cars[others], self._car_half,
                                     self._car_speeds[others], sweep))
        found = [(gap * cfg.cell_size, speed / to_cells) for gap, speed in
                 (f for f in found if f is not None)]
        if cfg.stop_at_red:
            try:
                red = self.sim.red_light_ahead(self.ego,
                                               self.sim.sumo.vehicle.getDecel(self.ego))
            except self.sim.errors:
                red = None
            if red is not None and red <= LEADER_RANGE_M:
                found.append((max(red, 0.0), 0.0))
        return min(found) if found else None

    def _following_speed(self, rule: str) -> float | None:
        """``car_following``: the speed (cells/tick) the rule allows behind :meth:`leader`;
        None without one."""
        cfg, vehicle = self.config, self.sim.sumo.vehicle
        found = self.leader()
        if found is None:
            return None
        gap, leader_speed = found
        speed = math.hypot(self.car.vx, self.car.vy) * cfg.cell_size / cfg.step_length
        if rule == "sumo":
            if not self.sim.has(self.ego):
                return None
            try:  # Krauss's safe speed, the gap less the car's minimum gap as SUMO counts it
                allowed = vehicle.getFollowSpeed(self.ego, speed,
                                                 max(gap - vehicle.getMinGap(self.ego), 0.0),
                                                 leader_speed, vehicle.getDecel(self.ego))
            except self.sim.errors:
                return None
        else:
            allowed = idm_speed(speed, self.driving.road_speed * cfg.cell_size / cfg.step_length,
                                gap, leader_speed, cfg.step_length)
        return allowed * cfg.step_length / cfg.cell_size

    def _heading_target(self) -> tuple[float, float]:
        car = self.car
        if self.config.heading_to == "goal":
            return car.goal
        return self.guide.waypoint(car.x, car.y, car.goal, car.heading)

    def _extra_info(self, info: dict[str, Any]) -> None:
        info["collision"] = self._touching
        info["collisions"] = self._collisions
        info["speed"] = self._speed

    def _finish_step(self):
        observation, reward, terminated, truncated, info = super()._finish_step()
        terminated = terminated or (self.config.end_on_collision and info["collision"])
        return observation, reward, terminated, truncated, info

    # --- pictures and the end ----------------------------------------------------------------
    def frame(self, trace: tuple[tuple[float, float], ...] = (),
              whole_world: bool = False) -> Frame:
        """The picture around the car: a window of ``view`` cells (the whole world if smaller, or
        with ``whole_world``) with every other vehicle as a rectangle of its own colour; goals
        outside the window are drawn at its edge."""
        car = self.car
        width, height = self.world_width, self.world_height
        if not whole_world:
            width, height = min(self.config.view[0], width), min(self.config.view[1], height)
        x0 = int(min(max(car.x - width / 2, 0), self.world_width - width))
        y0 = int(min(max(car.y - height / 2, 0), self.world_height - height))
        vehicles, (half_length, half_width) = self.vehicle_footprints(everywhere=True)
        boxes = tuple(Box(x, y, math.degrees(heading), 2 * half_length, 2 * half_width, TRAFFIC)
                      for x, y, heading in vehicles)
        return Frame(origin=(x0, y0), size=(width, height),
                     obstacles=self.sand[x0:x0 + width, y0:y0 + height], egos=(self.ego_view(),),
                     goals=(("A", self.goal_a), ("B", self.goal_b)), vehicles=boxes,
                     trace=tuple(trace))

    def vehicle_footprints(self, everywhere: bool = False):
        """Other vehicles as rows of centre x, y (cells) and heading (radians), and their half
        length and half width in cells: those near the car, as the sensors saw them this tick,
        or with ``everywhere`` all of them (read from SUMO: for pictures)."""
        vehicles = (self._footprints(self.sim.all_vehicles()) if everywhere
                    else self._vehicles[self._seen])
        return [tuple(v) for v in vehicles.tolist()], self._vehicle_half

    def _footprints(self, rows: np.ndarray) -> np.ndarray:
        """Footprints of vehicles as SUMO reports them (:meth:`Simulation.nearby_rows`)."""
        return footprints(rows, *self.roadmap.origin, self.roadmap.cell_size,
                          self._vehicle_half[0])

    def close(self) -> None:
        super().close()
        if hasattr(self, "sim"):
            self.sim.close()


class CarSensors:
    """The sensors and contact of the cars of one simulation (``Sumo-v0``'s one car, a
    ``SumoBatch``'s egos) after each SUMO step, in one call of the compiled kernel
    (:func:`traffic_dqn.sumo_env.geometry.sense`) for all of them. Each car sees the background
    vehicles SUMO reports near it and the other cars whose centres lie within ``ego_reach``
    cells of its own (from their agents' poses, at their own size)."""

    def __init__(self, cars: list[SumoEnv], ego_reach: float = 0.0) -> None:
        self.cars = cars
        first = cars[0]
        d = first.driving
        self._fixed = (float(ego_reach), np.array(first._sensor_offsets), float(d.sensor_distance),
                       int(d.sensor_window), int(first.world_width), int(first.world_height),
                       first.roadmap.grid.table(), first.roadmap.road, first._car_half,
                       *first.lane_directions())
        n = len(cars)
        self._out = (np.empty((n, 3)), np.empty((n, 3, 2)), np.empty(n, dtype=bool))
        self._every = (list(range(n)), np.arange(n))

    def sense(self, chosen: list[int] | None = None) -> None:
        """Sense for the cars ``chosen`` (indices into ``cars``; None: every car)."""
        cars = self.cars
        first = cars[0]
        chosen, index = self._every if chosen is None else (chosen, np.array(chosen))
        rows, starts, seen = first.sim.nearby_rows([cars[i].ego for i in chosen])
        vehicles = first._footprints(rows)
        poses = np.array([(c.car.x, c.car.y, math.radians(c.car.heading)) for c in cars])
        speeds = np.array([math.hypot(c.car.vx, c.car.vy) for c in cars])
        sense(poses, index, vehicles, starts, seen, first._vehicle_half, *self._fixed,
              *self._out)
        signals, points, touching = (out.tolist() for out in self._out)
        starts = starts.tolist()
        for k, i in enumerate(chosen):
            cars[i]._sensed(signals[k], points[k], touching[k], vehicles, rows[:, 3],
                            seen[starts[k]:starts[k + 1]], poses, speeds, i)


__all__ = ["SumoEnv", "SumoConfig", "SumoError", "DrivingConfig"]

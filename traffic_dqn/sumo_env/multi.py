"""K ego cars in one SUMO simulation, stepped as one batch: :class:`SumoBatch`, a batch world.

One ``simulationStep`` yields K car-ticks. Every ego is a :class:`SumoEgo`: the scalar env's car
(:class:`~traffic_dqn.sumo_env.env.SumoEnv`, so the sand rules of :mod:`traffic_dqn.driving`
and the SUMO sensing are the same code) sharing the batch's simulation. A tick: every ego
moves and turns and is handed to SUMO, SUMO steps once, then all egos read the vehicles near
them (each its own context subscription, as in ``Sumo-v0``) and sense in one compiled call
(:class:`~traffic_dqn.sumo_env.env.CarSensors`, ``Sumo-v0``'s own with one car), and every
ego is rewarded. An ego sees
off-road area, the background traffic and the other egos (from their own poses, at their own
size) as obstacles; SUMO's drivers react to every ego on a lane as they do to the one car of
``Sumo-v0``.

    batch = SumoBatch(32, scenario="grid", vehicles=60, random_start=True)
    obs, info = batch.reset(seed=0)              # obs float32 (32, 5)
    obs, reward, terminated, truncated, info = batch.step(actions)   # actions int (32,)

Keyword arguments: ``n_cars`` (1 to :data:`MAX_EGOS`), ``scenario`` and every ``Sumo-v0`` key
(:class:`~traffic_dqn.sumo_env.scenario.SumoConfig` and
:class:`~traffic_dqn.driving.DrivingConfig`), validated by the same code with the same errors.

Spaces, reward terms, ``info`` and termination are ``Sumo-v0``'s, one row per ego, as the
batch-world contract has them (:mod:`traffic_dqn.batch_world`), and ``info`` adds ``collisions``
(int64) and ``speed`` (m/s, float64). No autoreset: a finished ego keeps its state (and keeps
driving, as SUMO's traffic does) until ``reset(mask=...)``.

Starts and goals, per ego
    Every ego shuttles between the scenario's goals A and B, first to A. With one ego it starts
    where ``Sumo-v0`` starts (near B) unless ``random_start``; with more, ``random_start=True``
    is required: each ego's start is drawn over the network's roads from its own random number
    generator, again until its footprint overlaps no other ego's (a network too small for K
    cars is a :class:`SumoError` naming how many fit).

Resets
    ``reset(seed=s)`` resets ego i with seed ``s + i``, as K ``Sumo-v0`` envs with
    ``reset(seed=s + i)``; ego 0's generator picks the traffic (SUMO's ``--seed``, the warm
    state, the jitter) exactly as the scalar env's does, so a batch of one drives exactly as
    ``Sumo-v0`` with the same seed. A reset of every ego (``mask`` None or all true) is a new
    episode of the whole simulation: the warm traffic is restored and SUMO steps once, as in
    ``Sumo-v0``'s reset. A reset of some egos re-places only those, in the running traffic
    (SUMO moves them on its next step); the others keep their state and the returned arrays
    hold their current values. ``seed`` None: each ego's generator continues.

Pictures
    ``render_mode`` (``rgb_array`` or ``human``, checked as ``Sumo-v0`` checks it): ``render()``
    draws the whole network with every ego (white, with its sensor points), goals A and B and
    the background traffic (:meth:`SumoBatch.frame`), scaled down to fit in ``view`` pixels;
    ``traffic-dqn evaluate BRAIN --cars K --video F`` records it.

Egos removed or moved by SUMO
    SUMO's collision handling is off and each ego is put where its agent drove it every tick;
    should SUMO still drop an ego (the end of a road, a teleport), it is added again at the
    agent's pose on the next tick (see :mod:`traffic_dqn.sumo_env.simulation`): the agent's
    state is the truth, so the batch never falls out of step with SUMO.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
from pathlib import Path
from typing import Any

import numpy as np

from traffic_dqn.batch_world import CAR_INFO_KEYS, INFO_DTYPES, BatchWorld
from traffic_dqn.config import ConfigError
from traffic_dqn.render import Frame, FrameRenderer
from traffic_dqn.sumo_env.env import CarSensors, SumoEnv
from traffic_dqn.sumo_env.geometry import rectangles_touch
from traffic_dqn.sumo_env.scenario import SumoError
from traffic_dqn.sumo_env.simulation import Simulation

MAX_EGOS = 64
#: draws of a random start before an ego is declared unplaceable among the others
START_DRAWS = 200
#: the info arrays of each ego's value as SumoEnv reports it: the contract's and SUMO's own
EGO_INFO_DTYPES = {**{key: INFO_DTYPES[key] for key in CAR_INFO_KEYS},
                   "collisions": np.int64, "speed": np.float64}


class SumoEgo(SumoEnv):
    """One car of a :class:`SumoBatch`: a ``SumoEnv`` in the batch's simulation, which the batch
    steps once for all its cars. The first ego makes the simulation, the others share it."""

    def __init__(self, ego: str, ego_ids: tuple[str, ...], shared: Simulation | None,
                 scenario: str, **config: Any) -> None:
        self.ego = ego
        self._ego_ids = ego_ids
        self._shared = shared
        #: set by the batch for the reset of ego 0 that starts a new episode of the simulation
        self.restores_traffic = False
        #: set by the batch before a reset: (x, y, heading) of the egos a start must not overlap
        self.avoid: list[tuple[float, float, float]] = []
        super().__init__(scenario, **config)

    def _simulation(self, net_path: Path, scenario: str, **options: Any) -> Simulation:
        if self._shared is not None:
            return self._shared
        return super()._simulation(net_path, scenario, ego_ids=self._ego_ids)

    def _start_pose(self, options: dict[str, Any]) -> tuple[float, float, float]:
        if self.restores_traffic:
            self._restore_traffic()
        for _ in range(START_DRAWS):
            pose = self._car_start(options)
            if not any(footprints_touch(pose, other, self._car_half) for other in self.avoid):
                return pose
        raise SumoError(
            f"scenario {self.scenario!r}: no start for {self.ego!r} overlaps none of the other "
            f"{len(self.avoid)} egos after {START_DRAWS} random draws: the network is too "
            "crowded for this many egos; use fewer cars (n_cars)"
        )

    def _after_move(self) -> None:
        self._place()  # the batch steps SUMO once for every ego, then lets each one see


def footprints_touch(a: tuple[float, float, float], b: tuple[float, float, float],
                     half: tuple[float, float]) -> bool:
    """Whether two egos' rectangles (half length and width ``half``, in cells) at poses
    ``(x, y, heading in degrees)`` overlap."""
    return rectangles_touch((a[0], a[1], math.radians(a[2]), *half),
                            (b[0], b[1], math.radians(b[2]), *half))


class SumoBatch(BatchWorld):
    """K egos in one SUMO simulation, as a batch world (see the module docstring)."""

    reward_terms = SumoEnv.reward_terms
    renders = True

    def __init__(self, n_cars: int, scenario: str = "grid", render_mode: str | None = None,
                 **config: Any) -> None:
        n_cars = self.checked_n_cars(n_cars, MAX_EGOS)
        self.n_cars = n_cars
        #: the egos' SUMO vehicle ids (as sumo-gui shows them), ego i's at index i
        self.ego_ids = ids = tuple(f"ego{i}" for i in range(n_cars))
        # the first ego checks render_mode as Sumo-v0 does and keeps the batch's renderer
        first = SumoEgo(ids[0], ids, None, scenario, render_mode=render_mode, **config)
        self.egos = [first]
        try:
            self._check_room(first)
            for ego in ids[1:]:
                self.egos.append(SumoEgo(ego, ids, first.sim, scenario, **config))
        except BaseException:
            first.close()
            raise
        self.sim = first.sim
        self.scenario = first.scenario
        self.seconds_per_tick = first.seconds_per_tick
        self.metres_per_cell = first.metres_per_cell
        self.observation_space = first.observation_space
        self.action_space = first.action_space
        d = first.driving
        # how far from an ego's centre a sensor window reaches, and a car; an ego is sensed
        # within a window's reach of the car, touched within both sizes (the kernel's own
        # filters then pick, among the egos within this reach, exactly those they need)
        window_reach = d.sensor_distance + d.sensor_window / math.sqrt(2)
        car_size = math.hypot(*first._car_half)
        self._sensors = CarSensors(self.egos, max(window_reach, car_size) + car_size + 1.0)
        self._started = False
        self._obs = np.zeros((n_cars, 5), dtype=np.float32)
        self._reward = np.zeros(n_cars, dtype=np.float32)
        self._terminated = np.zeros(n_cars, dtype=bool)
        self._truncated = np.zeros(n_cars, dtype=bool)
        self._info = {key: np.zeros(n_cars, dtype=dtype) for key, dtype in EGO_INFO_DTYPES.items()}
        self._info["reward_term"] = np.full(n_cars, -1, dtype=np.int64)
        self._rewards = {term: np.zeros(n_cars, dtype=np.float32) for term in self.reward_terms}
        self._term_index = {term: i for i, term in enumerate(self.reward_terms)} | {"": -1}

    def _check_room(self, first: SumoEgo) -> None:
        if self.n_cars > 1 and not first.config.random_start:
            raise ConfigError(
                f"{self.n_cars} egos cannot all start at the scenario's start (they would "
                "overlap): set random_start=True (starts drawn over the roads, never "
                "overlapping), or use n_cars=1"
            )
        road = sum(path.along[-1] for path in first.roadmap.edges.values())
        fit = int(road // (2 * first.car_size[0]))  # a car's length and as much room again
        if self.n_cars > fit:
            raise SumoError(
                f"scenario {first.scenario!r}: {self.n_cars} egos do not fit on its roads "
                f"({road * first.config.cell_size:.0f} m of lane centre line hold about {fit} "
                "egos with room between them); use fewer cars (n_cars) or a larger network"
            )

    # --- the batch-world contract ------------------------------------------------------------
    def _reset(self, seed: int | None, cars: np.ndarray) -> tuple[np.ndarray, dict[str, Any]]:
        chosen = cars.tolist()
        every = len(chosen) == self.n_cars
        if not every and not (self._started and self.sim.running):
            raise ValueError(
                "reset(mask=...) of some egos needs the egos in step with a running "
                "simulation: reset every ego first (mask=None), also after a SumoError"
            )
        if not chosen:
            return self._obs.copy(), self._info_copy()
        with self._failing():
            staying = set(range(self.n_cars)) - set(chosen)
            placed = [(e.car.x, e.car.y, e.car.heading) for i, e in enumerate(self.egos)
                      if i in staying]
            for i in chosen:
                ego = self.egos[i]
                ego.restores_traffic = every and i == 0
                ego.avoid = placed
                ego._start_episode(None if seed is None else seed + i, None)
                ego._after_move()
                placed = placed + [(ego.car.x, ego.car.y, ego.car.heading)]
            if every:  # Sumo-v0's reset steps SUMO once with the car in place
                self.sim.step(0, [pair for ego in self.egos for pair in ego.sumo_speeds()])
                self._started = True
            self._sensors.sense(None if every else chosen)
            self._record(chosen, [(obs, 0.0, False, False, info) for obs, info in
                                  (self.egos[i]._finish_reset() for i in chosen)])
        return self._obs.copy(), self._info_copy()

    def _step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                                  dict[str, Any]]:
        if not self._started:
            raise ValueError("step() before reset(), or after a SumoError: reset every ego "
                             "first (mask=None)")
        with self._failing():
            for ego, action in zip(self.egos, actions.tolist(), strict=True):
                ego._move(action)
            tick = self.egos[0].car.tick
            self.sim.place_all([ego.sumo_pose() for ego in self.egos], tick)
            self.sim.step(tick, [pair for ego in self.egos for pair in ego.sumo_speeds()])
            self._sensors.sense()
            self._record(slice(None), [ego._finish_step() for ego in self.egos])
        return (self._obs.copy(), self._reward.copy(), self._terminated.copy(),
                self._truncated.copy(), self._info_copy())

    def frame(self) -> Frame:
        """The picture of this tick (:mod:`traffic_dqn.render`): the whole network, every ego
        with its sensors, goals A and B, and the background traffic."""
        return dataclasses.replace(self.egos[0].frame(whole_world=True),
                                   egos=tuple(ego.ego_view() for ego in self.egos))

    def render(self):
        """As ``Sumo-v0``'s ``render`` with its ``render_mode``, of :meth:`frame`: the whole
        network scaled down to fit in the config's ``view`` (pixels)."""
        first = self.egos[0]
        if first.render_mode is None:
            return None
        if first._renderer is None:
            first._renderer = FrameRenderer(human=first.render_mode == "human",
                                            fps=first.metadata["render_fps"],
                                            caption=f"traffic_dqn: SumoBatch of {self.n_cars}",
                                            fit=first.config.view)
        return first._renderer.draw(self.frame())

    def close(self) -> None:
        for ego in getattr(self, "egos", ()):
            ego.close()

    # --- the pieces ----------------------------------------------------------------------------
    @contextlib.contextmanager
    def _failing(self):
        """A SumoError halfway through the egos leaves them out of step: the next reset must
        be a full one."""
        try:
            yield
        except SumoError:
            self._started = False
            raise

    def _record(self, chosen: list[int] | slice, results: list[tuple]) -> None:
        """Write each chosen ego's (obs, reward, terminated, truncated, info) into the arrays
        (``slice(None)``: every ego)."""
        obs, reward, terminated, truncated, infos = zip(*results, strict=True)
        if not isinstance(chosen, slice) and len(chosen) == self.n_cars:
            chosen = slice(None)  # a slice writes faster than an index list
        self._obs[chosen] = obs
        self._reward[chosen] = reward
        self._terminated[chosen] = terminated
        self._truncated[chosen] = truncated
        for key in EGO_INFO_DTYPES:
            self._info[key][chosen] = [info[key] for info in infos]
        self._info["reward_term"][chosen] = [self._term_index[info["reward_term"]]
                                             for info in infos]
        for term in self.reward_terms:
            self._rewards[term][chosen] = [info["rewards"][term] for info in infos]

    def _info_copy(self) -> dict[str, Any]:
        info = {key: value.copy() for key, value in self._info.items()}
        info["rewards"] = {term: value.copy() for term, value in self._rewards.items()}
        return info

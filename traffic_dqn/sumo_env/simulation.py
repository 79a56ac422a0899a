"""The SUMO side of the env: one simulation through libsumo, its background traffic and the ego.

Everything here is in SUMO's own units (metres, seconds, SUMO angles: degrees, 0 = north,
clockwise); :mod:`traffic_dqn.sumo_env.env` converts to world cells.

libsumo runs one simulation per process, and a second ``start`` in the same process would
silently share it, so :class:`Simulation` refuses to exist twice in one process.

Traffic
    ``vehicles`` background cars, SUMO's default passenger type driven by SUMO's own models.
    The warm-up fills the network with random trips (any edge to a sink, entering mid-edge) and
    runs ``warmup_s`` seconds; every car that arrives is replaced by a new random trip from a
    source edge to a sink edge, so the count stays put. Trips are drawn from two pools of routes
    built at warm-up from the seed, origin and destination edges weighted by length.

Reset
    The warmed-up traffic is saved once per traffic seed (``saveState``). An episode starts with
    ``load`` (a fresh simulation of the same network, about 10 ms) and ``loadState`` (about
    5 ms): measured, ``loadState`` into a running simulation is not exactly repeatable (what the
    last episode left in the junctions leaks in), the pair is.

Reading the traffic
    Each ego has a context subscription: SUMO reports the background vehicles near it each
    step (measured: as fast as one subscription around a junction reporting every vehicle
    for K = 8 to 64 egos, and 1.7 times faster for one). Egos see each other from their
    agents' poses, not from SUMO (SUMO's context search may miss an ego placed off the road).

Reproducibility
    SUMO's random number generators are seeded by ``load``'s ``--seed`` (the traffic seed) and
    are *not* saved in the state (no ``--save-state.rng``): SUMO 1.28 restores a saved generator
    by reseeding it and replaying the count of numbers drawn, and that count is never reset by
    ``load`` nor by ``close`` + ``start`` in one process (measured: 0 at the first start, 128
    after some draws, still 128 after either). A state saved by the second simulation of a
    process thus restored its generators further along than the same state saved in a fresh
    process, and the same seed drove differently. Unsaved, the generators after ``loadState``
    are the seed's fresh ones, whatever ran before in the process.

Egos
    Each ego vehicle (``ego`` for the one car of ``SumoEnv``; ``ego0``, ``ego1``, ... for the K
    cars of a ``SumoBatch``) is placed every tick with ``moveToXY(keepRoute=2)``: exactly where
    its agent drove it, off the road too. On a lane it is an ordinary vehicle to the others (they
    follow, brake for and overtake it); off the road they do not see it. SUMO's own collision
    handling is off (``--collision.action none``): the env detects contact itself, and SUMO must
    not teleport or remove an ego for it. Should SUMO still drop or move an ego (it reached the
    end of the road, it was teleported), the next tick puts it back where its agent drove it:
    the agent's pose is the truth and SUMO follows it, so the cars never fall out of step.

In ``sumo-gui``
    With ``gui=True`` the same simulation runs in ``sumo-gui`` through traci (libsumo cannot
    open a window; the two share one API), as :mod:`traffic_dqn.sumo_env.gui` describes.
"""

from __future__ import annotations

import contextlib
import io
import shutil
import tempfile
import time
import weakref
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from traffic_dqn.io import atomic_path
from traffic_dqn.sumo_env.gui import EGO_GUI_COLOUR, GUI_VIEW_M, GUI_WINDOW
from traffic_dqn.sumo_env.roadmap import RoadMap
from traffic_dqn.sumo_env.scenario import SumoError

EGO = "ego"
BACKGROUND_TYPE = "background"
ROUTES_PER_POOL = 100
WARM_STATES_KEPT = 4

_owner: weakref.ref | None = None  # the Simulation that holds this process's libsumo


def _sumo_module(gui: bool):
    """libsumo (fast, in-process); traci over a socket when ``sumo-gui`` shall show the run."""
    if gui:
        import traci

        return traci
    import libsumo

    return libsumo


@dataclass(frozen=True)
class WarmState:
    """A saved warmed-up simulation and the traffic's vehicle counter at that moment."""

    path: Path
    next_vehicle: int


class Simulation:
    """One SUMO simulation of ``roadmap``'s network with ``vehicles`` background cars."""

    def __init__(
        self,
        net_path: Path,
        roadmap: RoadMap,
        scenario: str,
        *,
        step_length: float,
        vehicles: int,
        warmup_s: float,
        ego_size_m: tuple[float, float],
        gui: bool = False,
        ego_ids: tuple[str, ...] = (EGO,),
    ) -> None:
        global _owner
        holder = _owner() if _owner is not None else None
        if holder is not None and not holder.closed:
            raise SumoError(
                f"scenario {scenario!r}: libsumo runs one simulation per process, and a SumoEnv "
                f"of scenario {holder.scenario!r} is still open in this process. close() it "
                "first, drive K cars in one simulation (traffic_dqn.sumo_env.multi.SumoBatch; "
                "in a recipe collector.envs = K with env.random_start = true), or give each "
                "env its own worker process (TorchRL's MultiSyncCollector or ParallelEnv, "
                "Gymnasium's AsyncVectorEnv; in a recipe collector.workers = N)"
            )
        self.sumo = _sumo_module(gui)
        self.errors = (self.sumo.TraCIException, self.sumo.FatalTraCIError)
        self._signals: dict[str, tuple[str, list[int]]] | None = None  # red_light_ahead's
        self.net_path = net_path
        self.roadmap = roadmap
        self.scenario = scenario
        self.step_length = step_length
        self.vehicles = vehicles
        self.warmup_steps = round(warmup_s / step_length)
        self.ego_size_m = ego_size_m
        self.gui = gui
        self.closed = False
        self.running = False
        self.ego_ids = ego_ids
        self._ego_set = frozenset(ego_ids)
        self._present: set[str] = set()  # egos SUMO has now
        self.background_size_m = (5.0, 1.8)  # SUMO's default car; read from SUMO at warm-up
        self.ego_accel = 2.6  # m/s^2, the car's vehicle type's (SUMO's default); read at warm-up
        self._scratch = Path(tempfile.mkdtemp(prefix="traffic_dqn_sumo_"))
        self._cleanup = weakref.finalize(self, _release, self.sumo, self._scratch)
        self._states: OrderedDict[int, WarmState] = OrderedDict()
        self._routes: dict[tuple[str, str], tuple[list[str], float]] = {}  # see find_route
        self._rng = np.random.default_rng(0)
        self._next_vehicle = 0
        self._entry_routes: list[str] = []
        self._context_range = 0.0
        self._tick_due = 0.0  # sumo-gui: when the next tick may start (time.monotonic)
        _owner = weakref.ref(self)

    # --- starting, warming up, resetting -------------------------------------------------------
    def _options(self, seed: int) -> list[str]:
        return [
            "-n", str(self.net_path),
            "--step-length", repr(self.step_length),
            "--seed", str(seed),
            "--collision.action", "none",
            "--no-step-log", "--no-warnings", "--duration-log.disable",
            "--error-log", str(self._scratch / "errors.log"),
        ] + (["--start", "--quit-on-end", "--window-size", GUI_WINDOW] if self.gui else [])

    def _load(self, seed: int) -> None:
        """A fresh simulation of the network: ``load`` if SUMO runs, else ``start``."""
        what = "starting sumo-gui (its own message, if any, is above)" if self.gui else (
            "starting the simulation")
        with self._failing(what):
            if self.running:
                self.sumo.load(self._options(seed))
            else:
                import sumolib
                from sumolib.miscutils import getFreeSocketPort

                binary = sumolib.checkBinary("sumo-gui" if self.gui else "sumo")
                # traci on a port of its choosing starts sumo-gui again and again (60 times) when
                # it exits at once (a display it cannot open); on a given port it fails at once
                port = {"port": getFreeSocketPort()} if self.gui else {}
                # traci prints " Retrying in 1 seconds" while sumo-gui opens its window
                with contextlib.redirect_stdout(io.StringIO()):
                    self.sumo.start([binary, *self._options(seed)], **port)
                self.running = True
        self._present.clear()

    def begin_episode(self, traffic_seed: int, jitter_steps: int, rng_seed: int,
                      context_range_m: float) -> None:
        """Restore the warm traffic of ``traffic_seed`` (warming it up the first time), run it
        ``jitter_steps`` further and add the egos. ``rng_seed`` seeds this episode's new trips.
        ``context_range_m``: how far from an ego (front bumper to front bumper) it must see
        other vehicles."""
        state = self._states.get(traffic_seed)
        if state is None:
            state = self._warm_up(traffic_seed)
        self._states.move_to_end(traffic_seed)
        self._load(traffic_seed)
        try:
            self._restore(state, jitter_steps, rng_seed)
        except SumoError:
            self._states.pop(traffic_seed)  # warm up afresh next time
            state.path.unlink(missing_ok=True)
            raise
        self._context_range = context_range_m
        for ego in self.ego_ids:
            self._add_ego(ego)

    def _restore(self, state: WarmState, jitter_steps: int, rng_seed: int) -> None:
        with self._failing("restoring the warm traffic"):
            self.sumo.simulation.loadState(str(state.path))
            self._next_vehicle = state.next_vehicle
            self._rng = np.random.default_rng(rng_seed)
            self._entry_routes = [r for r in self.sumo.route.getIDList() if r.startswith("entry")]
            for _ in range(jitter_steps):
                self.step_traffic()

    def _warm_up(self, traffic_seed: int) -> WarmState:
        self._load(traffic_seed)
        sumo = self.sumo
        with self._failing("warming up the traffic"):
            sumo.vehicletype.copy("DEFAULT_VEHTYPE", BACKGROUND_TYPE)
            self.background_size_m = (sumo.vehicletype.getLength(BACKGROUND_TYPE),
                                      sumo.vehicletype.getWidth(BACKGROUND_TYPE))
            sumo.vehicletype.copy("DEFAULT_VEHTYPE", EGO)
            sumo.vehicletype.setLength(EGO, self.ego_size_m[0])
            sumo.vehicletype.setWidth(EGO, self.ego_size_m[1])
            sumo.vehicletype.setColor(EGO, EGO_GUI_COLOUR)
            self.ego_accel = sumo.vehicletype.getAccel(EGO)
            sumo.route.add(EGO, [next(iter(self.roadmap.edges))])
            self._rng = np.random.default_rng(traffic_seed)
            fill_routes = self._route_pool("fill", list(self.roadmap.edges))
            self._entry_routes = self._route_pool("entry", self.roadmap.sources)
            self._next_vehicle = 0
            for _ in range(self.vehicles):
                self._add_background(fill_routes, depart_pos="random_free")
            for _ in range(self.warmup_steps):
                self.step_traffic()
            state = WarmState(self._scratch / f"warm_{traffic_seed}.xml", self._next_vehicle)
            with atomic_path(state.path) as tmp:
                sumo.simulation.saveState(str(tmp))
        self._states[traffic_seed] = state
        while len(self._states) > WARM_STATES_KEPT:
            _, old = self._states.popitem(last=False)
            old.path.unlink(missing_ok=True)
        return state

    def _route_pool(self, name: str, origins: list[str]) -> list[str]:
        """Up to ROUTES_PER_POOL routes from ``origins`` to the sinks, ends weighted by length."""
        edges = self.roadmap.edges

        def weights(ids):
            lengths = np.array([edges[e].metres for e in ids])
            return lengths / lengths.sum()

        sinks = self.roadmap.sinks
        starts = self._rng.choice(len(origins), ROUTES_PER_POOL, p=weights(origins))
        ends = self._rng.choice(len(sinks), ROUTES_PER_POOL, p=weights(sinks))
        pool = []
        for k, (i, j) in enumerate(zip(starts, ends, strict=True)):
            found = self.sumo.simulation.findRoute(origins[i], sinks[j], vType=BACKGROUND_TYPE)
            if found.edges:
                self.sumo.route.add(f"{name}{k}", found.edges)
                pool.append(f"{name}{k}")
        if self.vehicles and not pool:
            raise SumoError(
                f"scenario {self.scenario!r}: no road route joins any two edges of the network, "
                "so it can carry no traffic; set vehicles = 0 or use another network"
            )
        return pool

    def _add_background(self, routes: list[str], depart_pos: str) -> None:
        route = routes[int(self._rng.integers(len(routes)))]
        self.sumo.vehicle.add(
            f"bg{self._next_vehicle}", route, typeID=BACKGROUND_TYPE, depart="now",
            departPos=depart_pos, departSpeed="max", departLane="best",
        )
        self._next_vehicle += 1

    def step_traffic(self) -> None:
        """One SUMO step; every background car that arrived is replaced by a new trip."""
        self.sumo.simulationStep()
        for vehicle in self.sumo.simulation.getArrivedIDList():
            if vehicle in self._ego_set:
                self._present.discard(vehicle)
            else:
                self._add_background(self._entry_routes, depart_pos="base")

    def _add_ego(self, ego: str) -> None:
        sumo, tc = self.sumo, self.sumo.constants
        with self._failing(f"adding the ego vehicle {ego!r}"):
            if ego in sumo.vehicle.getIDList():  # lost its place but not yet gone
                # a removed vehicle's subscription would fail the next step: drop it first
                sumo.vehicle.unsubscribeContext(ego, tc.CMD_GET_VEHICLE_VARIABLE,
                                                self._context_range)
                sumo.vehicle.remove(ego)
            sumo.vehicle.add(ego, EGO, typeID=EGO, depart="now")
            sumo.vehicle.subscribeContext(ego, tc.CMD_GET_VEHICLE_VARIABLE, self._context_range,
                                          [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED])
            if self.gui and ego == self.ego_ids[0]:
                self._follow(ego)
        self._present.add(ego)

    def _follow(self, ego: str) -> None:
        """sumo-gui's view tracks ``ego``, :data:`GUI_VIEW_M` metres across."""
        gui = self.sumo.gui
        view = gui.DEFAULT_VIEW
        (left, _), (right, _) = gui.getBoundary(view)
        gui.setZoom(view, gui.getZoom(view) * (right - left) / GUI_VIEW_M)
        gui.trackVehicle(view, ego)

    # --- one tick --------------------------------------------------------------------------------
    def place(self, ego: str, x: float, y: float, angle: float, tick: int) -> None:
        """Put ``ego``'s front bumper at ``(x, y)`` facing ``angle``: SUMO moves it there on
        its next step (adding it again first if SUMO dropped it)."""
        self.place_all(((ego, x, y, angle),), tick)

    def place_all(self, placements, tick: int) -> None:
        """:meth:`place` of every ``(ego, x, y, angle)`` in ``placements``."""
        move, match = self.sumo.vehicle.moveToXY, self.roadmap.widest_lane_m
        with self._failing(f"at tick {tick} of the episode"):
            for ego, x, y, angle in placements:
                if ego not in self._present:
                    self._add_ego(ego)
                # SUMO searches lanes within matchThreshold (default 100 m: 20 times slower);
                # one lane width is enough, the ego is on a lane only when its front is on it
                try:
                    move(ego, "", -1, x, y, angle, keepRoute=2, matchThreshold=match)
                except self.errors:  # SUMO dropped the ego since the last tick: add it again
                    self._add_ego(ego)
                    move(ego, "", -1, x, y, angle, keepRoute=2, matchThreshold=match)

    def step(self, tick: int, speeds=()) -> None:
        """:meth:`step_traffic`, a failure named by the episode's ``tick``; in sumo-gui, in
        real time. ``speeds``: ``(ego, m/s)`` pairs, each ego's speed as SUMO's drivers shall
        see it in the next step (set after this one: ``moveToXY`` infers a speed of its own)."""
        if self.gui:
            now = time.monotonic()
            if self._tick_due > now:
                time.sleep(self._tick_due - now)
            self._tick_due = max(now, self._tick_due) + self.step_length
        with self._failing(f"at tick {tick} of the episode"):
            self.step_traffic()
            for ego, speed in speeds:
                if ego in self._present:
                    self.sumo.vehicle.setPreviousSpeed(ego, speed)

    def has(self, ego: str) -> bool:
        """Whether SUMO has ``ego`` now (one it dropped returns at its next placing)."""
        return ego in self._present

    def nearby_rows(self, egos: list[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The background vehicles SUMO reports near each of ``egos`` after the step (one
        libsumo call; other egos left out, an ego SUMO dropped sees none) as arrays for the
        sensing kernel: ``rows`` ``(n, 4)``, front bumper x, y in metres, SUMO angle and speed
        (m/s), one row per vehicle however many egos see it; ego k sees
        ``rows[seen[starts[k]:starts[k + 1]]]``."""
        with self._failing("reading the vehicles near the egos"):
            nearby = self.sumo.vehicle.getAllContextSubscriptionResults()
        constants = self.sumo.constants
        position, angle, speed = constants.VAR_POSITION, constants.VAR_ANGLE, constants.VAR_SPEED
        skip = self._ego_set
        index: dict[str, int] = {}
        rows: list[tuple[float, float, float]] = []
        seen: list[int] = []
        starts = [0]
        for ego in egos:
            for vehicle, values in nearby.get(ego, {}).items():
                row = index.get(vehicle)
                if row is None:
                    if vehicle in skip:
                        continue
                    row = index[vehicle] = len(rows)
                    rows.append((*values[position], values[angle], values[speed]))
                seen.append(row)
            starts.append(len(seen))
        return (np.array(rows, dtype=np.float64).reshape(-1, 4),
                np.array(starts, dtype=np.int64), np.array(seen, dtype=np.int64))

    def all_vehicles(self) -> np.ndarray:
        """Every background vehicle, as :meth:`nearby_rows`'s ``rows`` (for pictures: slower)."""
        vehicle = self.sumo.vehicle
        rows = [(*vehicle.getPosition(v), vehicle.getAngle(v), vehicle.getSpeed(v))
                for v in vehicle.getIDList() if v not in self._ego_set]
        return np.array(rows, dtype=np.float64).reshape(-1, 4)

    def ego_edge(self, ego: str) -> str:
        """The normal edge SUMO maps ``ego`` to (the one it enters when on a junction), or ''
        when it is off the road."""
        # getLaneID, not getRoadID: the latter crashes SUMO 1.28 for a vehicle that was placed
        # off the road before it ever drove on a lane
        lane = self.sumo.vehicle.getLaneID(ego) if ego in self._present else ""
        if lane.startswith(":"):
            return self.sumo.vehicle.getRoute(ego)[-1]
        return lane.rsplit("_", 1)[0]

    def find_route(self, origin: str, destination: str) -> tuple[list[str], float]:
        """Edges of the fastest road route and its length in metres; ``([], inf)`` if none.

        Remembered per pair of edges: SUMO routes by the edges' free-flow travel times here
        (no rerouting device), so the answer never changes, and a car leaving its route
        plans again often (several routes a time, 0.1-1 ms each)."""
        key = (origin, destination)
        if key not in self._routes:
            try:
                found = self.sumo.simulation.findRoute(origin, destination, vType=EGO)
            except self.errors:
                found = None
            self._routes[key] = ((list(found.edges), found.length) if found and found.edges
                                 else ([], float("inf")))
        edges, metres = self._routes[key]
        return list(edges), metres

    def time(self) -> float:
        return self.sumo.simulation.getTime()

    def red_light_ahead(self, ego: str, decel: float) -> float | None:
        """Metres from ``ego``'s front bumper to the stop line of its lane when that lane's
        traffic light says stop, else None: every link leaving the lane red (or red-yellow), or
        yellow while the ego can still stop there at ``decel`` m/s^2 (as SUMO's drivers do)."""
        if ego not in self._present:
            return None
        vehicle, lights = self.sumo.vehicle, self.sumo.trafficlight
        if self._signals is None:  # lane -> (light, link indices), the same in every episode
            self._signals = {}
            for light in lights.getIDList():
                for index, links in enumerate(lights.getControlledLinks(light)):
                    for incoming, _, _ in links:
                        self._signals.setdefault(incoming, (light, []))[1].append(index)
        lane = vehicle.getLaneID(ego)
        if lane not in self._signals:
            return None
        light, indices = self._signals[lane]
        state = lights.getRedYellowGreenState(light)
        shown = {state[i].lower() for i in indices}
        gap = self.sumo.lane.getLength(lane) - vehicle.getLanePosition(ego)
        if shown <= {"r", "u"}:
            return gap
        speed = vehicle.getSpeed(ego)
        if shown <= {"r", "u", "y"} and gap >= speed * speed / (2.0 * decel):
            return gap
        return None

    # --- faults and the end --------------------------------------------------------------------
    def _failing(self, what: str):
        return _Failing(self, what)

    def error_log_tail(self) -> str:
        log = self._scratch / "errors.log"
        lines = log.read_text(errors="replace").strip().splitlines() if log.is_file() else []
        return " / ".join(lines[-3:])

    def shut_down(self) -> None:
        """Stop SUMO (the next episode starts it afresh); the warm states are kept."""
        if self.running:
            try:
                self.sumo.close()
            except self.errors:
                pass  # a simulation that failed may not close cleanly; it is gone either way
        self.running = False
        self._present.clear()

    def close(self) -> None:
        if self.closed:
            return
        self.shut_down()
        self._cleanup()
        self.closed = True


class _Failing:
    """Turns a SUMO error into a :class:`SumoError` naming the scenario, and stops SUMO."""

    def __init__(self, sim: Simulation, what: str) -> None:
        self.sim, self.what = sim, what

    def __enter__(self) -> None:
        return None

    def __exit__(self, kind, error, trace) -> bool:
        if error is None or not isinstance(error, self.sim.errors):
            return False
        sim = self.sim
        said = sim.error_log_tail()
        try:
            when = f" (simulation time {sim.time():.1f} s)"
        except sim.errors:
            when = ""
        sim.shut_down()
        message = str(error).rstrip(". ")
        raise SumoError(
            f"scenario {sim.scenario!r}: SUMO failed {self.what}{when}: {message}"
            + (f" (SUMO's error log: {said})" if said else "")
            + "; the next reset() starts SUMO afresh"
        ) from error


def _release(sumo, scratch: Path) -> None:
    """Finaliser: stop SUMO and remove the scratch folder, also for an env never closed."""
    try:
        sumo.close()
    except Exception:  # noqa: BLE001 - best effort at interpreter exit or after a failure
        pass
    shutil.rmtree(scratch, ignore_errors=True)

"""N sand-map cars stepped together in one compiled loop: the batch world of ``Sand-v0``.

:class:`SandBatch` holds N independent copies of :class:`~traffic_dqn.sand_env.env.SandEnv`'s world
(the cars do not see each other) and steps them all in one call of a numba-compiled kernel: no
Python per car per tick. The rules are Sand-v0's (``traffic_dqn/driving.py``'s ``DrivingEnv.step``
and ``SandEnv``'s sensors), written a second time, line for line, in :func:`_step_cars`;
``tests/worlds/test_sand_batch.py`` drives N batched cars and N scalar envs side by side and
compares them step by step.

Same inputs as Sand-v0: ``SandBatch(n_cars, map, **config)`` takes exactly Sand-v0's keywords
(checked by Sand-v0 itself, with the same errors), and car ``i`` reset with ``seed`` is Sand-v0
reset with ``seed + i``. Its arrays, ``info`` and resets are the batch-world contract's
(:mod:`traffic_dqn.batch_world`: no autoreset, ``collision`` always False on sand).

Why numba, and why it stays exact: the same rules as numpy array operations (the first version of
this module) ran at 0.45 of a bare float32 numpy loop at 4,096 cars, because exactness needs
float64 cos/sin, which numpy runs 50 times slower than float32 here; compiled, the kernel calls
the C library's ``cos``, ``sin`` and ``atan2`` as CPython's ``math`` does, in the same order on
the same float64 values, so positions, sensors, rewards and observations agree bit for bit. Only
``distance`` may differ in the last bit (CPython's ``math.hypot`` has its own algorithm; here it
is sqrt(dx**2 + dy**2)). The first call compiles the kernels (seconds); numba caches them in
``__pycache__`` for the next process.

Greedy evaluation drives here too: :meth:`SandBatch.drive_greedy` resets the cars and drives
them for T ticks choosing argmax Q of an MLP (Linear, ReLU, Tanh; float64 weights) at every
tick, all in one compiled call that steps them with :func:`_step_cars`, and returns what
``traffic_dqn.training.evaluate.EvalResult`` counts; ``tests/learning/test_greedy_drive.py``
compares it with Sand-v0 rollouts.

Memory: each map's sensor table (sand count of the window at every low corner, ``uint16``) and
its cells (``uint8``), about 1.4 MB for 800 x 600; with ``map = "random"`` each car draws one of
``random_maps`` generated maps at reset (as Sand-v0 does), and a map of that pool is painted the
first time a car draws it.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numba
import numpy as np
from gymnasium.utils import seeding

from traffic_dqn.batch_world import INFO_DTYPES, BatchWorld
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import REWARD_TERMS
from traffic_dqn.sand_env.env import RANDOM_MAP, SandEnv
from traffic_dqn.sand_env.random_maps import random_map
from traffic_dqn.sand_env.road_distance import road_tables

#: per-car ``info`` arrays the kernels write, beside the car state (x, y, heading, tick, ...)
_INFO_DTYPES = {key: INFO_DTYPES[key] for key in ("distance", "on_obstacle", "at_border",
                                                  "goal_reached", "goal_x", "goal_y")}


class _MapTables:
    """The lookup tables of one or more maps of the same size, flat, map after map."""

    def __init__(self, width: int, height: int, window: int, n_maps: int) -> None:
        self.width, self.height, self.window = width, height, window
        # counts[x0, y0]: sand cells in the window whose low corner is (x0, y0)
        # (at least one entry: a window wider than the map reads 1.0 everywhere, off the map)
        self.count_stride = max(height - window + 1, 1)
        self.count_size = max(width - window + 1, 1) * self.count_stride
        count_dtype = np.uint16 if window * window < 2**16 else np.uint32
        # np.zeros of this size maps zero pages lazily: an undrawn map of the pool costs nothing.
        self.counts = np.zeros(n_maps * self.count_size, dtype=count_dtype)
        self.sand = np.zeros(n_maps * width * height, dtype=np.uint8)
        self.road_by_column: list[np.ndarray | None] = [None] * n_maps
        self.margin = 0

    def fill(self, index: int, sand: np.ndarray, margin: int) -> None:
        w, h, window = self.width, self.height, self.window
        table = np.zeros((w + 1, h + 1), dtype=np.int64)
        table[1:, 1:] = sand.cumsum(0).cumsum(1)
        counts = (table[window:, window:] - table[:-window, window:]
                  - table[window:, :-window] + table[:-window, :-window])
        if counts.size:
            self.counts[index * self.count_size : (index + 1) * self.count_size] = counts.ravel()
        self.sand[index * w * h : (index + 1) * w * h] = sand.ravel()
        # Sand-v0's road cells are argwhere(sand[m:-m, m:-m] == 0), x-major: count them per column.
        self.margin = margin
        self.road_by_column[index] = np.cumsum((sand[margin:-margin, margin:-margin] == 0).sum(1))

    def road_cells(self, index: int, picks: np.ndarray) -> np.ndarray:
        """Sand-v0's ``_road_cells()[picks]`` of map ``index``, without listing every cell."""
        m = self.margin
        counts = self.road_by_column[index]
        columns = np.searchsorted(counts, picks, side="right")
        sand = self.sand[index * self.width * self.height :].reshape(-1, self.height)
        cells = []
        for column, pick in zip(columns.tolist(), picks.tolist(), strict=True):
            before = counts[column - 1] if column else 0
            rows = np.flatnonzero(sand[m + column, m : self.height - m] == 0)
            cells.append((column, rows[pick - before]))
        return np.array(cells, dtype=np.float64).reshape(-1, 2) + (m + 0.5)

    def n_road(self, index: int) -> int:
        counts = self.road_by_column[index]
        return int(counts[-1]) if len(counts) else 0


# --- the kernels: Sand-v0's rules for one car at a time, compiled ----------------------------
# ``world`` holds the float numbers: sensor distance, obstacle speed, road speed, border margin,
# flip distance, map width, map height; ``grid`` the integers: sensor window, count table
# stride, count table size per map, cells per map, map height.
_WORLD = ("sensor_distance", "obstacle_speed", "road_speed", "border_margin", "flip_distance")
#: rows of the shared trig cache (a power of 2), and the factor that spreads headings over them
_TRIG_ROWS, _TRIG_SPREAD = 4096, 1_000_003.0


@numba.njit(cache=True, nogil=True, inline="always")
def _trig(heading, offsets, trig_heading, trig):
    """Row of ``trig`` with cos and sin of radians(heading) + each sensor angle, then of the
    heading itself, as Sand-v0 computes them.

    A cache shared by all cars, because the C library's cos and sin are most of a tick's cost
    and cars that start alike (the centre, heading 0) only ever meet the few headings that
    turn_degrees steps lead to. A row serves only the exact heading it was made for; a car
    with a heading of its own (random starts) finds its rows overwritten and recomputes.
    """
    row = int(heading * _TRIG_SPREAD) & (trig_heading.shape[0] - 1)
    if trig_heading[row] != heading:
        rad = math.radians(heading)
        for k in range(3):
            trig[row, 2 * k] = math.cos(rad + offsets[k])
            trig[row, 2 * k + 1] = math.sin(rad + offsets[k])
        trig[row, 6] = math.cos(rad)
        trig[row, 7] = math.sin(rad)
        trig_heading[row] = heading
    return row


@numba.njit(cache=True, nogil=True, inline="always")
def _read_car(i, x, y, trig, r, world, grid, counts, sand, map_index, obs):
    """Sand-v0's ``_read_sensors`` (into obs[i, :3]) and ``_obstacle_at`` at (x, y), the
    heading's trig in ``trig[r]``."""
    dist, width, height = world[0], world[5], world[6]
    window, stride, count_size, cells, map_height = grid[0], grid[1], grid[2], grid[3], grid[4]
    half = window // 2
    far = window - half
    base = map_index[i] * count_size
    for k in range(3):
        px = x + dist * trig[r, 2 * k]
        py = y + dist * trig[r, 2 * k + 1]
        if px < half or py < half or px > width - far or py > height - far:
            obs[i, k] = 1.0
        else:
            count = counts[base + (int(px) - half) * stride + (int(py) - half)]
            obs[i, k] = count / (window * window)
    ix, iy = int(x), int(y)
    if not (0 <= ix < width and 0 <= iy < height):
        return True
    return sand[map_index[i] * cells + ix * map_height + iy] != 0


@numba.njit(cache=True, nogil=True, inline="always")
def _distance(dx, dy):
    """Sand-v0's ``math.hypot``, to the last bit or so: CPython has its own algorithm, and the C
    library's hypot (no closer to it for our purposes) costs 10 % of a tick."""
    return math.sqrt(dx * dx + dy * dy)


@numba.njit(cache=True, nogil=True, inline="always")
def _heading_error(vx, vy, dx, dy):
    """driving.heading_error."""
    o = -math.atan2(vx * dy - vy * dx, vx * dx + vy * dy) / math.pi
    return 1.0 if o <= -1.0 else o


@numba.njit(cache=True, nogil=True, inline="always")
def _road_cell(x, y, world, grid):
    """SandEnv._car_cell as a flat index into a road table row: the cell under (x, y), held on
    the map."""
    cx = min(max(int(x), 0), int(world[5]) - 1)
    cy = min(max(int(y), 0), int(world[6]) - 1)
    return cx * grid[4] + cy


@numba.njit(cache=True, nogil=True, inline="always")
def _heading_target(i, x, y, gx, gy, goal_is_b, map_index, route, world, grid):
    """SandEnv._heading_target: the goal, or with ``heading_to = "route"`` the waypoint that row
    ``2 * map + (goal is B)`` of ``route`` gives for the car's cell (flat cell indices)."""
    if not route.shape[0]:
        return gx, gy
    map_height = grid[4]
    cell = route[2 * map_index[i] + goal_is_b[i], _road_cell(x, y, world, grid)]
    return cell // map_height + 0.5, cell % map_height + 0.5


@numba.njit(cache=True, nogil=True)
def _reset_cars(cars, x, y, heading, vx, vy, goal_a, goal_is_b, offsets, world, grid,
                trig_heading, trig, counts, sand, map_index, route, obs, distance, on_obstacle):
    """DrivingEnv.reset after the start pose: velocity, sensors, distance, observation."""
    for i in cars:
        r = _trig(heading[i], offsets, trig_heading, trig)
        vx[i] = world[2] * trig[r, 6]
        vy[i] = world[2] * trig[r, 7]
        on_obstacle[i] = _read_car(i, x[i], y[i], trig, r, world, grid, counts, sand, map_index,
                                   obs)
        dx, dy = goal_a[i, 0] - x[i], goal_a[i, 1] - y[i]
        distance[i] = _distance(dx, dy)
        tx, ty = _heading_target(i, x[i], y[i], goal_a[i, 0], goal_a[i, 1], goal_is_b,
                                 map_index, route, world, grid)
        o = _heading_error(vx[i], vy[i], tx - x[i], ty - y[i])
        obs[i, 3] = o
        obs[i, 4] = -o


@numba.njit(cache=True, nogil=True)
def _step_cars(actions, rotations, x, y, heading, vx, vy, goal_a, goal_b, goal_is_b,
               last_progress, goals_reached, tick, offsets, world, grid, trig_heading, trig,
               counts, sand, map_index, road, route, obs, term, distance, on_obstacle,
               at_border, goal_reached, goal_x, goal_y):
    """DrivingEnv.step for every car, in its order (see traffic_dqn/driving.py).

    ``road``: with ``progress = "road"``, row ``2 * map + (goal is B)`` holds that goal's road
    distance at every cell (x-major); with no rows, progress is the straight-line distance.
    ``route``: the same rows of waypoints with ``heading_to = "route"`` (no rows: the goal).
    """
    obstacle_speed, road_speed, margin, flip = world[1], world[2], world[3], world[4]
    width, height = world[5], world[6]
    for i in range(x.shape[0]):
        tick[i] += 1
        xi, yi = x[i] + vx[i], y[i] + vy[i]
        heading[i] = (heading[i] + rotations[actions[i]]) % 360.0
        r = _trig(heading[i], offsets, trig_heading, trig)
        on = _read_car(i, xi, yi, trig, r, world, grid, counts, sand, map_index, obs)

        gx, gy = (goal_b[i, 0], goal_b[i, 1]) if goal_is_b[i] else (goal_a[i, 0], goal_a[i, 1])
        d = _distance(gx - xi, gy - yi)
        progress = d
        if road.shape[0]:  # SandEnv._progress
            progress = road[2 * map_index[i] + goal_is_b[i], _road_cell(xi, yi, world, grid)]
        speed = obstacle_speed if on else road_speed
        vxi, vyi = speed * trig[r, 6], speed * trig[r, 7]
        if on:
            t = 0  # indices into REWARD_TERMS: obstacle, closer, away, border
        elif progress < last_progress[i]:
            t = 1
        else:
            t = 2

        border = False
        if xi < margin:
            xi, border = margin, True
        elif xi > width - margin:
            xi, border = width - margin, True
        if yi < margin:
            yi, border = margin, True
        elif yi > height - margin:
            yi, border = height - margin, True
        if border:
            t = 3

        flipped = d < flip
        if flipped:
            goal_is_b[i] = not goal_is_b[i]
            goals_reached[i] += 1
            gx, gy = (goal_b[i, 0], goal_b[i, 1]) if goal_is_b[i] else (goal_a[i, 0], goal_a[i, 1])
        last_progress[i] = progress

        tx, ty = _heading_target(i, xi, yi, gx, gy, goal_is_b, map_index, route, world, grid)
        o = _heading_error(vxi, vyi, tx - xi, ty - yi)
        obs[i, 3] = o
        obs[i, 4] = -o
        x[i], y[i], vx[i], vy[i] = xi, yi, vxi, vyi
        term[i] = t
        distance[i] = d
        on_obstacle[i] = on
        at_border[i] = border
        goal_reached[i] = flipped
        goal_x[i], goal_y[i] = gx, gy


# --- greedy evaluation: a Q-network drives the cars, compiled --------------------------------
#: layer kinds of a network the greedy drive runs, as its op codes (see :func:`pack_network`)
NETWORK_LAYERS = {"linear": 0, "relu": 1, "tanh": 2}


def pack_network(layers) -> tuple[np.ndarray, np.ndarray]:
    """``layers`` in order, each ``("linear", w, b)`` (w of shape (n_in, n_out), as ``h @ w + b``
    computes it) or ``("relu",)`` / ``("tanh",)``, as the kernel reads them: ``ops`` (one row
    per layer: code, offset of its numbers in ``params``, outputs) and ``params`` (float64:
    each Linear's weights output by output, then its bias)."""
    ops, params, offset = [], [], 0
    for kind, *arrays in layers:
        if kind not in NETWORK_LAYERS:
            raise ValueError(f"layer {kind!r}: the greedy drive runs {', '.join(NETWORK_LAYERS)}")
        n_out = size = 0
        if kind == "linear":
            w, b = (np.asarray(a, dtype=np.float64) for a in arrays)
            params += [w.T.ravel(), b.ravel()]
            n_out, size = w.shape[1], w.size + b.size
        ops.append((NETWORK_LAYERS[kind], offset, n_out))
        offset += size
    return (np.array(ops, dtype=np.int64).reshape(-1, 3),
            np.concatenate(params) if params else np.zeros(0))


@numba.njit(cache=True, nogil=True)
def _greedy_action(obs, ops, params, h, g):
    """argmax Q(obs) of the packed network in float64, ties and NaN as numpy's argmax (the
    first maximum; the first NaN)."""
    n = obs.shape[0]
    for k in range(n):
        h[k] = obs[k]
    for op in range(ops.shape[0]):
        code, offset, n_out = ops[op, 0], ops[op, 1], ops[op, 2]
        if code == 0:
            for j in range(n_out):
                acc = 0.0
                for k in range(n):
                    acc += h[k] * params[offset + j * n + k]
                g[j] = acc + params[offset + n_out * n + j]
            h, g = g, h
            n = n_out
        elif code == 1:
            for k in range(n):
                if h[k] < 0.0:  # np.maximum(h, 0): NaN stays NaN
                    h[k] = 0.0
        else:
            for k in range(n):
                h[k] = math.tanh(h[k])
    best = 0
    for j in range(n):
        if math.isnan(h[j]):
            return j
        if h[j] > h[best]:
            best = j
    return best


@numba.njit(cache=True, nogil=True)
def _drive_greedy(n_ticks, ops, params, term_rewards, trace, ticks_on_obstacle,
                  ticks_at_border, terms, x, y, obs, term, on_obstacle, at_border, step_args):
    """Every car drives ``n_ticks`` ticks choosing argmax Q at each, stepped by
    ``_step_cars(actions, *step_args)`` (whose arrays ``x`` ... ``at_border`` are), counting per
    car its ticks on sand and at a border; ``terms[i, t]`` the reward term of its tick t + 1,
    ``trace[i, t]`` its position after t ticks (when ``trace`` has room). Returns the reward
    summed car after car, tick by tick: a rollout's order, so to the last bit."""
    n = x.shape[0]
    widest = obs.shape[1]
    for op in range(ops.shape[0]):
        widest = max(widest, ops[op, 2])
    h, g = np.empty(widest), np.empty(widest)
    actions = np.zeros(n, dtype=np.int64)
    for i in range(n):
        if trace.shape[1]:
            trace[i, 0, 0], trace[i, 0, 1] = x[i], y[i]
    for t in range(n_ticks):
        for i in range(n):
            actions[i] = _greedy_action(obs[i], ops, params, h, g)
        _step_cars(actions, *step_args)
        for i in range(n):
            ticks_on_obstacle[i] += on_obstacle[i]
            ticks_at_border[i] += at_border[i]
            terms[i, t] = term[i]
            if trace.shape[1]:
                trace[i, t + 1, 0], trace[i, t + 1, 1] = x[i], y[i]
    total_reward = 0.0
    for i in range(n):
        for t in range(n_ticks):
            total_reward += term_rewards[terms[i, t]]
    return total_reward


@dataclasses.dataclass
class GreedyDrive:
    """What :meth:`SandBatch.drive_greedy` counted, one entry per car."""

    ticks: int  # ticks each car drove
    goals_reached: np.ndarray
    ticks_on_obstacle: np.ndarray
    ticks_at_border: np.ndarray
    total_reward: float  # every car's, car after car, tick by tick
    trace: np.ndarray | None = dataclasses.field(default=None, repr=False)  # (cars, ticks + 1, 2)


class SandBatch(BatchWorld):
    """``n_cars`` Sand-v0 cars on one map (or on generated maps), stepped in one compiled loop:
    a batch world (:mod:`traffic_dqn.batch_world`)."""

    seconds_per_tick = SandEnv.seconds_per_tick
    metres_per_cell = SandEnv.metres_per_cell
    reward_terms = SandEnv.reward_terms

    def __init__(self, n_cars: int, map: Any = "task1", **config: Any) -> None:  # noqa: A002
        n_cars = self.checked_n_cars(n_cars)
        if config.get("render_mode") is not None:
            raise ConfigError("SandBatch does not render: drop render_mode, or render one "
                              "traffic_dqn/Sand-v0 env with the same keys")
        config.pop("render_mode", None)
        # Sand-v0 itself reads the map and checks every key, so the errors are its own.
        template = SandEnv(map=map, **config)
        self.n_cars = n = n_cars
        self.observation_space = template.observation_space
        self.action_space = template.action_space
        self.driving, self.sand_config = d, cfg = template.driving, template.sand_config
        self.width, self.height = w, h = template.world_width, template.world_height
        self.map_goals = template.map_goals
        self.random_maps = template.map_name == RANDOM_MAP
        n_maps = cfg.random_maps if self.random_maps else 1
        self.maps = _MapTables(w, h, d.sensor_window, n_maps)
        self._filled = np.zeros(n_maps, dtype=bool)
        # Road tables, two rows (goals A, B) a map; none where the config does not use them.
        # np.zeros maps zero pages lazily: a generated map's rows cost nothing until drawn.
        rows = 2 * n_maps
        self._road = np.zeros((rows if cfg.progress == "road" else 0, w * h), dtype=np.float32)
        self._route = np.zeros((rows if cfg.heading_to == "route" else 0, w * h), dtype=np.int32)
        self._fill_map(0, template.sand)  # with "random", Sand-v0 starts on map random:0
        template.close()

        self._rotations = np.array((0.0, d.turn_degrees, -d.turn_degrees))
        self._offsets = np.array([math.radians(a) for a in d.sensor_angles])
        self._world = np.array([getattr(d, key) for key in _WORLD] + [w, h])
        self._grid = np.array([d.sensor_window, self.maps.count_stride, self.maps.count_size,
                               w * h, h], dtype=np.int64)
        self._trig_heading = np.full(_TRIG_ROWS, np.nan)  # NaN equals no heading: all empty
        self._trig = np.zeros((_TRIG_ROWS, 8))
        self._term_rewards = np.array(
            [getattr(d, f"reward_{term}") for term in REWARD_TERMS], dtype=np.float32
        )

        # Car state, one entry per car (float64 as in Sand-v0).
        self.x, self.y, self.heading = np.zeros(n), np.zeros(n), np.zeros(n)
        self.vx, self.vy = np.zeros(n), np.zeros(n)
        self.goal_a, self.goal_b = np.zeros((n, 2)), np.zeros((n, 2))
        self.goal_is_b = np.zeros(n, dtype=bool)
        self.last_progress = np.zeros(n)
        self.goals_reached = np.zeros(n, dtype=np.int64)
        self.tick = np.zeros(n, dtype=np.int64)
        self.map_index = np.zeros(n, dtype=np.int64)
        self.rngs: list[np.random.Generator | None] = [None] * n
        # What the last reset or step said of each car (reset(mask) returns every car's).
        self._obs = np.zeros((n, 5), dtype=np.float32)
        self._term = np.full(n, -1, dtype=np.int64)
        self._info_arrays = {key: np.zeros(n, dtype=dtype) for key, dtype in _INFO_DTYPES.items()}

    # --- maps --------------------------------------------------------------------------------
    def _fill_map(self, index: int, sand: np.ndarray) -> None:
        """Map ``index``'s lookups and, where the config uses them, its road tables (as Sand-v0
        computes them; for the template's map, the ones it computed)."""
        sand = (np.asarray(sand) != 0).astype(np.uint8)
        self.maps.fill(index, sand, int(self.driving.border_margin))
        cfg = self.sand_config
        if cfg.uses_road:
            road = road_tables(sand, self.map_goals, self.driving.flip_distance,
                               cfg.route_lookahead if cfg.heading_to == "route" else None)
            for goal in range(2):
                if self._road.shape[0]:
                    self._road[2 * index + goal] = road.fields[goal].ravel()
                if self._route.shape[0]:
                    self._route[2 * index + goal] = road.waypoints[goal]
        self._filled[index] = True

    def _use_map(self, index: int) -> None:
        if not self._filled[index]:
            self._fill_map(index, random_map(index, self.width, self.height))

    # --- reset -------------------------------------------------------------------------------
    def _reset(self, seed: int | None, cars: np.ndarray):
        cfg = self.sand_config
        draws = self.random_maps or cfg.random_goals or cfg.random_start
        for i in cars.tolist():
            if seed is not None:
                self.rngs[i] = seeding.np_random(int(seed) + i)[0]
            elif self.rngs[i] is None:
                self.rngs[i] = seeding.np_random()[0]
            if draws:
                self._draw_start(i)
        if not draws:
            self.goal_a[cars], self.goal_b[cars] = self.map_goals
            start = cfg.start
            if start is None:
                self.x[cars], self.y[cars] = self.width / 2, self.height / 2
                self.heading[cars] = 0.0
            else:
                self.x[cars], self.y[cars] = float(start[0]), float(start[1])
                self.heading[cars] = float(start[2]) % 360.0
        self.goal_is_b[cars] = False
        self.last_progress[cars] = 0.0
        self.goals_reached[cars] = 0
        self.tick[cars] = 0
        # Arrays already returned are never written again: the reset cars' rows go into copies.
        self._obs, self._term = self._obs.copy(), self._term.copy()
        self._info_arrays = arrays = {key: a.copy() for key, a in self._info_arrays.items()}
        _reset_cars(cars, self.x, self.y, self.heading, self.vx, self.vy, self.goal_a,
                    self.goal_is_b, self._offsets, self._world, self._grid, self._trig_heading,
                    self._trig, self.maps.counts, self.maps.sand, self.map_index, self._route,
                    self._obs, arrays["distance"], arrays["on_obstacle"])
        self._term[cars] = -1
        arrays["at_border"][cars] = False
        arrays["goal_reached"][cars] = False
        arrays["goal_x"][cars], arrays["goal_y"][cars] = self.goal_a[cars].T
        return self._obs, self._info()

    def _draw_start(self, i: int) -> None:
        """Car i's map, goals and start pose from its own RNG, in Sand-v0's order of draws."""
        rng, cfg = self.rngs[i], self.sand_config
        if self.random_maps:
            self.map_index[i] = int(rng.integers(cfg.random_maps))
            self._use_map(int(self.map_index[i]))
        k = int(self.map_index[i])
        n_road = self.maps.n_road(k)
        self.goal_a[i], self.goal_b[i] = self.map_goals
        if cfg.random_goals and n_road >= 2:
            apart = 3 * self.driving.flip_distance
            for _ in range(100):
                a, b = self.maps.road_cells(k, rng.integers(n_road, size=2))
                if np.hypot(*(a - b)) >= apart:
                    self.goal_a[i], self.goal_b[i] = a, b
                    break
        if cfg.random_start and n_road > 0:
            (x, y), = self.maps.road_cells(k, np.array([rng.integers(n_road)]))
            pose = x, y, float(rng.uniform(0.0, 360.0))
        elif cfg.start is not None and not cfg.random_start:
            pose = float(cfg.start[0]), float(cfg.start[1]), float(cfg.start[2]) % 360.0
        else:
            pose = self.width / 2, self.height / 2, 0.0
        self.x[i], self.y[i], self.heading[i] = pose

    # --- step --------------------------------------------------------------------------------
    def _step(self, actions: np.ndarray):
        n = self.n_cars
        # fresh arrays each tick (the kernel fills every row), returned without copies
        self._obs, self._term = np.empty((n, 5), dtype=np.float32), np.empty(n, dtype=np.int64)
        self._info_arrays = arrays = {key: np.empty(n, dtype=dtype)
                                      for key, dtype in _INFO_DTYPES.items()}
        _step_cars(actions, *self._step_args(arrays))
        max_ticks = self.driving.max_ticks
        truncated = self.tick >= max_ticks if max_ticks > 0 else np.zeros(n, dtype=bool)
        reward = self._term_rewards[self._term]
        return self._obs, reward, np.zeros(n, dtype=bool), truncated, self._info()

    def _step_args(self, arrays: dict[str, np.ndarray]) -> tuple:
        """``_step_cars``' arguments after the actions: the cars' state, the map's tables and the
        arrays this tick's results go into (``self._obs``, ``self._term``, ``arrays``)."""
        return (self._rotations, self.x, self.y, self.heading, self.vx, self.vy,
                self.goal_a, self.goal_b, self.goal_is_b, self.last_progress,
                self.goals_reached, self.tick, self._offsets, self._world, self._grid,
                self._trig_heading, self._trig, self.maps.counts, self.maps.sand,
                self.map_index, self._road, self._route, self._obs, self._term,
                arrays["distance"], arrays["on_obstacle"], arrays["at_border"],
                arrays["goal_reached"], arrays["goal_x"], arrays["goal_y"])

    # --- greedy evaluation -------------------------------------------------------------------
    def drive_greedy(self, layers, ticks: int, seed: int = 0, trace: bool = False) -> GreedyDrive:
        """Reset every car with ``seed`` (car i: ``seed + i``) and drive it greedily: argmax Q of
        the network ``layers`` (:func:`pack_network`'s form) at each tick, for ``ticks`` ticks
        or until ``max_ticks`` truncates, in one compiled call; ``trace``: positions too.

        Car i drives as ``Sand-v0`` reset with ``seed + i`` and stepped with the network's float64
        argmax (``traffic_dqn.training.evaluate.greedy_rollout``'s episode i).
        """
        ops, params = pack_network(layers)
        max_ticks = self.driving.max_ticks
        n_ticks = min(int(ticks), max_ticks) if max_ticks > 0 else int(ticks)
        self.reset(seed=seed)
        n = self.n_cars
        positions = np.zeros((n, n_ticks + 1 if trace else 0, 2))
        on_obstacle, at_border = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
        terms = np.zeros((n, n_ticks), dtype=np.int8)
        term_rewards = np.array([getattr(self.driving, f"reward_{t}") for t in REWARD_TERMS])
        # the cars end as step() leaves them: fresh arrays for what the last tick said
        self._obs, self._term = self._obs.copy(), self._term.copy()
        self._info_arrays = arrays = {key: a.copy() for key, a in self._info_arrays.items()}
        reward = _drive_greedy(n_ticks, ops, params, term_rewards, positions, on_obstacle,
                               at_border, terms, self.x, self.y, self._obs, self._term,
                               arrays["on_obstacle"], arrays["at_border"],
                               self._step_args(arrays))
        return GreedyDrive(n_ticks, self.goals_reached.copy(), on_obstacle, at_border, reward,
                           positions if trace else None)

    def _info(self) -> dict[str, Any]:
        term = self._term
        info: dict[str, Any] = {"reward_term": term}
        fired = term == np.arange(len(REWARD_TERMS))[:, None]  # (terms, cars)
        by_term = np.where(fired, self._term_rewards[:, None], np.float32(0.0))
        info["rewards"] = dict(zip(REWARD_TERMS, by_term, strict=True))
        info.update(self._info_arrays)
        info["goals_reached"] = self.goals_reached.copy()
        info["x"], info["y"] = self.x.copy(), self.y.copy()
        info["heading"], info["tick"] = self.heading.copy(), self.tick.copy()
        info["collision"] = np.zeros(self.n_cars, dtype=bool)
        return {key: info[key] for key in INFO_DTYPES}


__all__ = ["GreedyDrive", "SandBatch", "pack_network"]

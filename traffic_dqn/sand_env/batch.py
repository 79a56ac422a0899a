"""N sand-map cars stepped together with array operations: the batch world of ``Sand-v0``.

:class:`SandBatch` holds N independent copies of :class:`~traffic_dqn.sand_env.env.SandEnv`'s world
(the cars do not see each other) and steps them all with one pass of numpy operations: no Python
loop per car per tick. The rules are Sand-v0's (``traffic_dqn/driving.py``'s ``DrivingEnv.step``
and ``SandEnv``'s sensors), written a second time for arrays; ``tests/test_sand_batch.py`` drives
N batched cars and N scalar envs side by side and compares them step by step.

Same inputs as Sand-v0: ``SandBatch(n_cars, map, **config)`` takes exactly Sand-v0's keywords
(checked by Sand-v0 itself, with the same errors), and car ``i`` reset with ``seed`` is Sand-v0
reset with ``seed + i``. ``step`` returns arrays (one row per car) and never resets a car by itself:
a finished car keeps its state until ``reset(mask=...)``.

``info`` per step, one ``(N,)`` array per key of :data:`traffic_dqn.driving.INFO_KEYS`, except
``reward_term`` (int64 index into :data:`~traffic_dqn.driving.REWARD_TERMS`, -1 at reset) and
``rewards`` (term -> float32 ``(N,)``), plus ``collision`` (always False on sand).

How it stays exact and fast:

* positions, headings and distances are float64, as in the scalar env, so trajectories agree
  bit for bit; ``np.cos``/``np.sin`` equal ``math.cos``/``math.sin`` here, ``np.hypot`` and
  ``np.arctan2`` can differ from ``math``'s in the last bit (distance and ``o``, see the test);
* each map's summed-area table is stored modulo 2**16 (``uint16``): a window's count (at most
  ``window**2`` = 400) comes out exact from wrapping arithmetic, and the table is 1 MB instead
  of 4, so the 12 corner lookups of the three sensors are one ``np.take`` that stays in cache;
* ``map = "random"``: each car draws one of ``random_maps`` generated maps at reset (as Sand-v0
  does); the maps of the pool are painted when first drawn, ~1.5 MB each.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding

from traffic_dqn.config import ConfigError
from traffic_dqn.driving import INFO_KEYS, REWARD_TERMS
from traffic_dqn.sand_env.env import RANDOM_MAP, SandEnv
from traffic_dqn.sand_env.random_maps import random_map

#: ``info`` keys that hold one number per car, beside ``reward_term`` and ``rewards``
_FACT_KEYS = tuple(key for key in INFO_KEYS if key not in ("reward_term", "rewards"))
_FACT_DTYPES = {"on_obstacle": bool, "at_border": bool, "goal_reached": bool,
                "goals_reached": np.int64, "tick": np.int64, "collision": bool}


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


def _python_mod_360(value: np.ndarray, out: np.ndarray) -> None:
    """Python's ``value % 360.0`` bit for bit (np.remainder is too, at 4 times the cost)."""
    np.fmod(value, 360.0, out=out)
    # Python adds the divisor to a negative remainder, and turns -0.0 into +0.0 (x + 0.0 does).
    np.copyto(out, np.where(out < 0.0, out + 360.0, out + 0.0))


def _distance(dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """Euclidean distance, within an ulp of Sand-v0's ``math.hypot`` (np.hypot is closer, but
    8 times slower here; no decision has been seen to change)."""
    return np.sqrt(dx * dx + dy * dy)


class SandBatch:
    """``n_cars`` Sand-v0 cars on one map (or on generated maps), stepped with array operations.

    See the module docstring for the contract; ``reset`` and ``step`` return arrays with one row
    per car, and ``info`` one array per key.
    """

    seconds_per_tick = 1 / 60  # the original's clock

    def __init__(self, n_cars: int, map: Any = "task1", **config: Any) -> None:  # noqa: A002
        if isinstance(n_cars, bool) or not isinstance(n_cars, int | np.integer) or n_cars < 1:
            raise ConfigError(f"SandBatch: n_cars must be a whole number >= 1, got {n_cars!r}")
        if config.get("render_mode") is not None:
            raise ConfigError("SandBatch does not render: drop render_mode, or render one "
                              "traffic_dqn/Sand-v0 env with the same keys")
        config.pop("render_mode", None)
        # Sand-v0 itself reads the map and checks every key, so the errors are its own.
        template = SandEnv(map=map, **config)
        self.n_cars = n = int(n_cars)
        self.observation_space = gym.spaces.Box(-1.0, 1.0, shape=(5,), dtype=np.float32)
        self.action_space = gym.spaces.Discrete(3)
        self.driving, self.sand_config = d, cfg = template.driving, template.sand_config
        self.width, self.height = w, h = template.world_width, template.world_height
        self.map_goals = template.map_goals
        self.random_maps = template.map_name == RANDOM_MAP
        self.maps = _MapTables(w, h, d.sensor_window, cfg.random_maps if self.random_maps else 1)
        self._margin_cells = int(d.border_margin)
        self._filled = np.zeros(len(self.maps.road_by_column), dtype=bool)
        if not self.random_maps:
            self._fill_map(0, template.sand)
        template.close()

        self._rotations = np.array((0.0, d.turn_degrees, -d.turn_degrees))
        self._sensor_offsets = np.array([math.radians(a) for a in d.sensor_angles])[:, None]
        self._term_rewards32 = np.array(
            [getattr(d, f"reward_{term}") for term in REWARD_TERMS], dtype=np.float32
        )
        window = d.sensor_window
        self._half, self._far = window // 2, window - window // 2
        # highest sensor position that reads the map (lookups of off-map sensors are clipped)
        self._sensor_high = (max(w - self._far, self._half), max(h - self._far, self._half))
        # Trig of the heading, cached per car in one slot per turn_degrees of heading: the
        # heading moves in steps of turn_degrees, so a car soon finds every heading it meets
        # cached, and float64 cos/sin (50 times slower than float32 here) runs only on misses.
        # A slot holds one heading; any other heading is a miss, so the cache is exact.
        angles = [math.radians(a) for a in d.sensor_angles]
        self._velocity_column = 0 if angles[0] == 0.0 else 3
        self._angle_offsets = np.array(angles + ([0.0] if self._velocity_column else []))
        self._slots = math.ceil(360.0 / d.turn_degrees) if d.turn_degrees > 0 else 1
        self._slot_scale = self._slots / 360.0
        self._cached_heading = np.full(n * self._slots, np.nan)
        self._cached_trig = np.zeros((n * self._slots, 2 * len(self._angle_offsets)))
        self._car_slot0 = np.arange(n, dtype=np.intp) * self._slots

        # Car state, one entry per car (float64 as in Sand-v0).
        self.x, self.y, self.heading = np.zeros(n), np.zeros(n), np.zeros(n)
        self.vx, self.vy = np.zeros(n), np.zeros(n)
        self.goal_a, self.goal_b = np.zeros((n, 2)), np.zeros((n, 2))
        self.goal_is_b = np.zeros(n, dtype=bool)
        self.last_distance = np.zeros(n)
        self.goals_reached = np.zeros(n, dtype=np.int64)
        self.tick = np.zeros(n, dtype=np.int64)
        self.map_index = np.zeros(n, dtype=np.intp)
        self.rngs: list[np.random.Generator | None] = [None] * n
        # What the last reset or step returned, per car (reset(mask) returns every car's).
        self._obs = np.zeros((n, 5), dtype=np.float32)
        self._term = np.full(n, -1, dtype=np.int64)
        self._facts = {key: np.zeros(n, dtype=_FACT_DTYPES.get(key, np.float64))
                       for key in (*_FACT_KEYS, "collision")}

    # --- maps --------------------------------------------------------------------------------
    def _fill_map(self, index: int, sand: np.ndarray) -> None:
        self.maps.fill(index, (np.asarray(sand) != 0).astype(np.uint8), self._margin_cells)
        self._filled[index] = True

    def _use_map(self, index: int) -> None:
        if not self._filled[index]:
            self._fill_map(index, random_map(index, self.width, self.height))

    # --- reset -------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, mask: np.ndarray | None = None):
        """Reset the cars in ``mask`` (all if None); car i with ``seed + i`` when seed is given.

        Returns ``(obs (N, 5) float32, info)`` holding every car's current values.
        """
        if mask is None:
            cars = np.arange(self.n_cars)
        else:
            mask = np.asarray(mask)
            if mask.shape != (self.n_cars,) or mask.dtype != bool:
                raise ValueError(f"mask must be a bool array of shape ({self.n_cars},), "
                                 f"got {mask.dtype} {mask.shape}")
            cars = np.flatnonzero(mask)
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
        self.last_distance[cars] = 0.0
        self.goals_reached[cars] = 0
        self.tick[cars] = 0

        x, y, heading = self.x[cars], self.y[cars], self.heading[cars]
        signals, cos0, sin0 = self._sense(x, y, heading, cars)
        speed = self.driving.road_speed
        self.vx[cars], self.vy[cars] = speed * cos0, speed * sin0
        goal = self.goal_a[cars]
        distance = _distance(goal[:, 0] - x, goal[:, 1] - y)
        self._write_obs(cars, signals, self.vx[cars], self.vy[cars], goal[:, 0] - x,
                        goal[:, 1] - y)
        self._term[cars] = -1
        facts = self._facts
        facts["distance"][cars] = distance
        facts["on_obstacle"][cars] = self._on_obstacle(x, y, cars)
        for key in ("at_border", "goal_reached", "collision"):
            facts[key][cars] = False
        facts["goals_reached"][cars] = 0
        facts["goal_x"][cars], facts["goal_y"][cars] = goal[:, 0], goal[:, 1]
        facts["x"][cars], facts["y"][cars], facts["heading"][cars] = x, y, heading
        facts["tick"][cars] = 0
        return self._obs.copy(), self._info()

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
    def step(self, actions: np.ndarray):
        """One tick for every car; returns ``(obs, reward, terminated, truncated, info)``."""
        actions = np.asarray(actions)
        if actions.shape != (self.n_cars,) or actions.dtype.kind not in "iu":
            raise ValueError(f"actions must be an integer array of shape ({self.n_cars},), "
                             f"got {actions.dtype} {actions.shape}")
        if actions.min() < 0 or actions.max() > 2:
            raise ValueError("actions must be 0 (straight), 1 (left) or 2 (right), got "
                             f"values from {actions.min()} to {actions.max()}")
        d = self.driving
        self.tick += 1
        x, y = self.x, self.y
        x += self.vx
        y += self.vy
        heading = self.heading
        _python_mod_360(heading + self._rotations[actions], out=heading)

        cars = slice(None)
        signals, cos0, sin0 = self._sense(x, y, heading, cars)
        goal = np.where(self.goal_is_b[:, None], self.goal_b, self.goal_a)
        distance = _distance(goal[:, 0] - x, goal[:, 1] - y)
        on_obstacle = self._on_obstacle(x, y, cars)
        speed = np.where(on_obstacle, d.obstacle_speed, d.road_speed)
        np.multiply(speed, cos0, out=self.vx)
        np.multiply(speed, sin0, out=self.vy)
        # term indices follow REWARD_TERMS: obstacle, closer, away, border
        term = np.where(on_obstacle, 0, np.where(distance < self.last_distance, 1, 2))

        margin = d.border_margin
        low_x, high_x = x < margin, x > self.width - margin
        low_y, high_y = y < margin, y > self.height - margin
        np.clip(x, margin, self.width - margin, out=x)
        np.clip(y, margin, self.height - margin, out=y)
        at_border = low_x | high_x | low_y | high_y
        np.copyto(term, 3, where=at_border)

        goal_reached = distance < d.flip_distance
        self.goal_is_b ^= goal_reached
        self.goals_reached += goal_reached
        self.last_distance = distance.copy()  # reset(mask) zeroes it in place
        goal = np.where(self.goal_is_b[:, None], self.goal_b, self.goal_a)

        self._write_obs(slice(None), signals, self.vx, self.vy, goal[:, 0] - x, goal[:, 1] - y)
        self._term = term
        facts = self._facts
        facts["distance"] = distance
        facts["on_obstacle"] = on_obstacle
        facts["at_border"] = at_border
        facts["goal_reached"] = goal_reached
        facts["goals_reached"] = self.goals_reached.copy()
        facts["goal_x"], facts["goal_y"] = goal[:, 0], goal[:, 1]
        facts["x"], facts["y"], facts["heading"] = x.copy(), y.copy(), heading.copy()
        facts["tick"] = self.tick.copy()
        reward = self._term_rewards32[term]
        terminated = np.zeros(self.n_cars, dtype=bool)
        truncated = (self.tick >= d.max_ticks) if d.max_ticks > 0 else terminated.copy()
        return self._obs.copy(), reward, terminated, truncated, self._info()

    # --- the world, read for many cars at once ------------------------------------------------
    def _trig(self, heading: np.ndarray, cars) -> np.ndarray:
        """cos and sin of radians(heading) + each angle offset, (n, 2 * angles), via the cache."""
        slot = np.minimum((heading * self._slot_scale).astype(np.intp), self._slots - 1)
        slot += self._car_slot0[cars]
        missed = np.take(self._cached_heading, slot) != heading
        if missed.any():
            where = slot[missed]
            rad = np.radians(heading[missed])[:, None] + self._angle_offsets
            self._cached_trig[where] = np.concatenate((np.cos(rad), np.sin(rad)), axis=1)
            self._cached_heading[where] = heading[missed]
        return np.take(self._cached_trig, slot, axis=0)

    def _sense(self, x, y, heading, cars):
        """Three sensor readings per car, float32 (3, n), and cos/sin of the heading."""
        trig = self._trig(heading, cars).T  # (2 * angles, n)
        cos, sin = trig[:3], trig[len(self._angle_offsets) : len(self._angle_offsets) + 3]
        dist = self.driving.sensor_distance
        px = dist * cos
        px += x
        py = dist * sin
        py += y
        half, far = self._half, self._far
        off_map = (px < half) | (py < half) | (px > self.width - far) | (py > self.height - far)
        # Off-map sensors are clipped only to keep the lookups in the table; they read 1.0.
        high_x, high_y = self._sensor_high
        ix = np.clip(px, half, high_x).astype(np.intp)
        iy = np.clip(py, half, high_y).astype(np.intp)
        low = ix * self.maps.count_stride
        low += iy
        low -= half * (self.maps.count_stride + 1)
        if self.random_maps:
            low += self.map_index[cars] * self.maps.count_size
        count = np.take(self.maps.counts, low)
        window = self.driving.sensor_window
        signals = count.astype(np.float32)
        signals /= np.float32(window * window)
        np.copyto(signals, np.float32(1.0), where=off_map)
        k = self._velocity_column
        n_angles = len(self._angle_offsets)
        return signals, trig[k], trig[n_angles + k]

    def _on_obstacle(self, x, y, cars) -> np.ndarray:
        """Sand-v0's ``_obstacle_at``: int() truncates towards 0; off the map is an obstacle."""
        ix, iy = x.astype(np.intp), y.astype(np.intp)
        inside = (ix >= 0) & (ix < self.width) & (iy >= 0) & (iy < self.height)
        cell = np.clip(ix, 0, self.width - 1) * self.height + np.clip(iy, 0, self.height - 1)
        if self.random_maps:
            cell += self.map_index[cars] * (self.width * self.height)
        return ~inside | (np.take(self.maps.sand, cell) != 0)

    def _write_obs(self, cars, signals, vx, vy, dx, dy) -> None:
        """Observation rows ``[front, left, right, o, -o]`` of ``cars`` (driving.heading_error)."""
        o = -np.arctan2(vx * dy - vy * dx, vx * dx + vy * dy) / math.pi
        np.copyto(o, 1.0, where=o <= -1.0)
        obs = self._obs
        obs[cars, :3] = signals.T
        obs[cars, 3] = o
        obs[cars, 4] = -o

    def _info(self) -> dict[str, Any]:
        term = self._term
        info: dict[str, Any] = {"reward_term": term.copy()}
        info["rewards"] = {
            name: np.where(term == k, self._term_rewards32[k], np.float32(0.0))
            for k, name in enumerate(REWARD_TERMS)
        }
        for key, values in self._facts.items():
            info[key] = values.copy()
        return info

    def close(self) -> None:
        """Nothing to release (no renderer, no files); here for the batch-world contract."""


__all__ = ["SandBatch"]

"""The sand map of the original program, as a Gymnasium env (``traffic_dqn/Sand-v0``).

A car drives over an 800 x 600 map of cells; painted cells are sand. It shuttles between goal A
(top-left) and goal B (bottom-right), steering left, straight or right, with three sand sensors and
the heading to the goal as its only inputs. Every number is the original's (``SPEC.md``); they live
in :class:`~traffic_dqn.driving.DrivingConfig` (car, sensors, reward) and :class:`SandConfig` (map).

Coordinates: ``sand[x, y]``, y grows up, origin bottom-left; headings in degrees counter-clockwise
from +x.

Observation, ``Box(-1, 1, (5,), float32)``:

=====  ======  ===========================================================================
index  name    meaning
=====  ======  ===========================================================================
0      front   sand share in the 20 x 20 window 30 cells ahead (heading + 0 deg); 1.0 when
               the window would leave the map (the sensor is within 10 cells of an edge)
1      left    the same at heading + 30 deg
2      right   the same at heading - 30 deg
3      o       signed angle from the car's velocity to (goal - car), degrees / 180, in
               (-1, 1]; negative when the goal is to the left, 0 when dead ahead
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

Reward: one named term per tick, see :mod:`traffic_dqn.driving` (``obstacle`` is sand here):

=========  ============================================================  ======
term       when                                                          reward
=========  ============================================================  ======
obstacle   the car's cell is sand (the car also slows to 1 cell/tick)    -1.0
closer     road, distance to the goal strictly smaller than last tick's  +0.1
away       road, otherwise                                               -0.2
border     within 10 cells of an edge (the position is clamped)          -1.0
=========  ============================================================  ======

Termination: never; the original task is continuous.
Truncation: after ``max_ticks`` ticks (default 10,000; 0 = never).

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

import array
import os
from dataclasses import dataclass
from typing import Any

import numpy as np

from traffic_dqn.config import ConfigError
from traffic_dqn.driving import DrivingConfig, DrivingEnv, split_config
from traffic_dqn.sand_env import maps


@dataclass(frozen=True)
class SandConfig:
    """The sand world (the car and reward are in :class:`DrivingConfig`).

    ``goal_margin``: goal A is (m, H - m), goal B (W - m, m); the original used 10, its course
    version 20. ``goal_a`` / ``goal_b``: the goals in cells instead (``None``: those corners).
    ``start``: the start pose ``(x, y, heading in degrees)`` in cells (``None``: the map's centre
    heading +x). ``random_start``: draw the start pose from the reset seed (overrides ``start``).
    ``random_goals``: draw goals A and B from the reset seed (overrides the goals above).
    Goals and start must lie on the map.
    """

    goal_margin: float = 10.0
    goal_a: tuple[float, float] | None = None
    goal_b: tuple[float, float] | None = None
    start: tuple[float, float, float] | None = None
    random_start: bool = False
    random_goals: bool = False


#: reset options, each overriding the SandConfig field of its name for one episode
RESET_OPTIONS = ("random_start", "random_goals")


class SandEnv(DrivingEnv):
    """The original sand-map car; see the module docstring for spaces and rewards."""

    def __init__(
        self,
        map: str | os.PathLike | np.ndarray = "task1",  # noqa: A002 - the issue's keyword
        render_mode: str | None = None,
        **config: Any,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ConfigError(
                f"render_mode {render_mode!r} is not one of {self.metadata['render_modes']}"
            )
        self.render_mode = render_mode
        self.sand_config, self.driving = split_config(config, SandConfig, "Sand-v0")
        self.map_name = map if isinstance(map, str) else "custom"
        self._renderer = None
        # a map file or array is read at its own size; a built-in map is 800 x 600
        self.set_map(maps.load_map(map, None, None))
        super().__init__()

    # --- the map -----------------------------------------------------------------------------
    def set_map(self, sand: np.ndarray) -> None:
        """Replace the map (the app paints into it); the sensors see the change on the next tick."""
        sand = np.asarray(sand)
        if sand.ndim != 2 or sand.shape[0] < 64 or sand.shape[1] < 64:
            raise maps.MapError(f"a sand map must be a 2-D array of at least 64 x 64 cells, "
                                f"got shape {sand.shape}")
        self.sand = (sand != 0).astype(np.uint8)
        self.world_width, self.world_height = self.sand.shape
        cfg, m = self.sand_config, self.sand_config.goal_margin
        self.map_goals = (self._on_map("goal_a", cfg.goal_a) or (m, self.world_height - m),
                          self._on_map("goal_b", cfg.goal_b) or (self.world_width - m, m))
        self.goal_a, self.goal_b = self.map_goals
        self._on_map("start", cfg.start)
        self.refresh_sand()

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

    def refresh_sand(self) -> None:
        """Rebuild the lookup tables after ``self.sand`` was changed in place."""
        w, h = self.sand.shape
        # Summed-area table with a zero first row and column: any window sum costs 4 lookups.
        # A flat array of machine ints indexes several times faster than numpy scalars (and no
        # slower than a list), at 8 bytes a cell: a SUMO network's map can have millions.
        table = np.zeros((w + 1, h + 1), dtype=np.int64)
        table[1:, 1:] = self.sand.cumsum(0).cumsum(1)
        self._sat = array.array("q", table.tobytes())
        self._sat_stride = h + 1
        self._sand_bytes = self.sand.tobytes()

    # --- what DrivingEnv asks of a backend ---------------------------------------------------
    def _obstacle_at(self, x: float, y: float) -> bool:
        ix, iy = int(x), int(y)
        if not (0 <= ix < self.world_width and 0 <= iy < self.world_height):
            return True
        return self._sand_bytes[ix * self.world_height + iy] != 0

    def _signal(self, x: float, y: float) -> float:
        window = self.driving.sensor_window
        half = window // 2
        x0, y0 = int(x) - half, int(y) - half
        x1, y1 = x0 + window, y0 + window
        s, stride = self._sat, self._sat_stride
        row0, row1 = x0 * stride, x1 * stride
        count = s[row1 + y1] - s[row0 + y1] - s[row1 + y0] + s[row0 + y0]
        return count / (window * window)

    def _start_pose(self, options: dict[str, Any]) -> tuple[float, float, float]:
        unknown = set(options) - set(RESET_OPTIONS)
        if unknown:
            raise ConfigError(f"unknown reset option(s) {sorted(unknown)}; "
                              f"valid: {list(RESET_OPTIONS)}")
        cfg = self.sand_config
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

    # --- rendering ---------------------------------------------------------------------------
    def render(self):
        if self.render_mode is None:
            return None
        if self._renderer is None:
            from traffic_dqn.sand_env.render import SandRenderer

            self._renderer = SandRenderer(self, human=self.render_mode == "human")
        return self._renderer.draw()

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        super().close()


__all__ = ["SandEnv", "SandConfig", "DrivingConfig"]

"""The driving task every backend shares: the car, its three sensors, the goal shuttle, the reward.

The original program's rules (``docs/original.md``) are written here once. A backend (the sand
map, a SUMO road network, ...) subclasses :class:`DrivingEnv` and says only what its world is:
where the obstacles are, what a sensor reads, how big the world is, and what happens after the
car moves.
Everything is in world *cells* (one sand-map pixel); a backend with metres converts at its edge.

One tick, in the original's order:

1. ``position += velocity`` (the velocity chosen at the end of the previous tick),
2. ``heading += rotation(action)``,
3. the backend's world reacts (:meth:`DrivingEnv._after_move`: SUMO places the car and steps),
4. the three sensors and the distance to the goal are read at the moved position,
5. speed becomes ``obstacle_speed`` on an obstacle, else ``road_speed``, along the new heading,
6. the reward term is chosen (table below), then the position is clamped to the border margin,
7. the goal flips to the other end when the distance fell below ``flip_distance``.

Observation, ``Box(-1, 1, (5,), float32)``:

=====  ======  ===========================================================================
index  name    meaning
=====  ======  ===========================================================================
0      front   obstacle share in the ``sensor_window`` (20 x 20 cell) window centred
               ``sensor_distance`` (30) cells ahead (heading + 0 deg); 1.0 when the window
               would leave the world (the sensor is within 10 cells of an edge)
1      left    the same at heading + 30 deg
2      right   the same at heading - 30 deg
3      o       signed angle from the car's velocity to (target - car), degrees / 180, in
               (-1, 1]; negative when the target is to the left, 0 when dead ahead; the
               target is the goal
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

Reward terms (exactly one fires per tick; each is visible in ``info["rewards"]``):

=========  ==================================================================  =======
term       when                                                                default
=========  ==================================================================  =======
obstacle   the car's cell is an obstacle (the car then slows to 1 cell/tick)   -1.0
closer     on the road, progress (distance to the goal) strictly smaller than  +0.1
           last tick's
away       on the road, otherwise                                              -0.2
border     within ``border_margin`` of an edge (overrides the rows above)      -1.0
=========  ==================================================================  =======

Backends with traffic (``reports_collisions``: SUMO, highway-env) fire a fifth term,
``collision``, in place of ``obstacle`` when the car touches another vehicle (it slows there as on
any obstacle). Its reward ``reward_collision`` is ``reward_obstacle``'s unless set: the sand rules
know one obstacle, and a recipe can make hitting a car dearer than touching the kerb. The sand map
has no vehicles, so it refuses the key.

Progress is the straight-line distance to the goal, as in the original, unless the backend
measures it otherwise (the sand map's ``progress = "road"``: the way over the road). The
remembered progress starts at 0, so the first reward of an episode is ``away`` (or worse), and on
the tick after a flip it still refers to the old goal, as in the original.

Termination: never; the original task is continuous. Truncation: after ``max_ticks`` ticks
(default 10,000; 0 = never). ``info`` has :data:`INFO_KEYS` at every reset and step.

Each backend's module docstring says what differs there in one table, its rows named
``observation[i]``, ``action[i]``, ``reward.TERM``, ``info.KEY`` (the keys it adds to ``info``),
``termination`` or ``truncation``; ``tests/worlds/test_contract.py`` checks those tables against
every backend's spaces, reward terms and ``info``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, ClassVar, Literal

import gymnasium as gym
import numpy as np

from traffic_dqn.config import MAX_TICKS, ConfigError, check_ranges, ranged
from traffic_dqn.render import CAR, Box, Ego, Frame

REWARD_TERMS = ("obstacle", "closer", "away", "border")
#: the terms of a backend with traffic: the shared ones and touching another vehicle
TRAFFIC_REWARD_TERMS = (*REWARD_TERMS, "collision")
#: the car's rectangle in cells (the original's 20 x 10 widget); SUMO uses it as a footprint
CAR_LENGTH, CAR_WIDTH = 20, 10
#: what the heading input (observation[3]) points at, the env key ``heading_to`` of the backends
#: that offer the choice (``heading_choice``): ``"goal"``, the straight line to the goal (the
#: original), or ``"route"``, a waypoint ``route_lookahead`` down the shortest way over the road;
#: the config code checks it as every ``Literal``, with one error text
HeadingTo = Literal["goal", "route"]

#: ``info`` keys every backend reports each step, and what they mean (tested against the envs).
#: Values are scalars (or the flat ``rewards`` dict) so that vectorised envs can stack them.
INFO_KEYS = {
    "reward_term": "the reward term that fired this tick (one of REWARD_TERMS; '' at reset)",
    "rewards": "dict term -> reward it contributed this tick (0.0 for the terms that did not fire)",
    "distance": "distance from the car to the current goal after the move, in cells",
    "on_obstacle": "the car's cell is an obstacle (sand on the sand map)",
    "at_border": "the car was within border_margin of an edge and was clamped",
    "goal_reached": "the goal flipped this tick",
    "goals_reached": "goals reached since reset",
    "goal_x": "x of the goal the car now drives to",
    "goal_y": "y of the goal the car now drives to",
    "x": "x of the car after the tick (clamped)",
    "y": "y of the car after the tick (clamped)",
    "heading": "heading in degrees, counter-clockwise from +x",
    "tick": "ticks since reset",
}


#: how far ahead the sensors look by default, in cells (SPEC: 30)
SENSOR_DISTANCE = 30.0


@dataclass(frozen=True)
class DrivingConfig:
    """The car, its sensors and its reward: the original's numbers are the defaults.

    ``max_ticks`` truncates an episode (the original task never ended); 0 means never. Every
    number is finite; the ranges stand beside the keys.

    ``sensor_horizon_s`` (default None: off, the sensors look ``sensor_distance`` cells ahead)
        Time: the sensors look as far ahead as the car drives at ``road_speed`` in this many
        simulated seconds, whatever a tick lasts in the backend: ``sensor_distance`` becomes
        ``road_speed * sensor_horizon_s / seconds_per_tick`` cells (the sand rule, 30 cells at
        6 cells a tick, is 5 ticks: 0.5 s in SUMO, 0.08 s on sand's 60 Hz clock). Set it or
        ``sensor_distance``, not both.
    """

    road_speed: float = ranged(6.0, gt=0, cap=1000)
    obstacle_speed: float = ranged(1.0, ge=0, cap=1000)
    turn_degrees: float = ranged(20.0, ge=-180, le=180)
    sensor_distance: float = ranged(SENSOR_DISTANCE, ge=0, cap=10_000)
    sensor_angles: tuple[float, float, float] = (0.0, 30.0, -30.0)
    sensor_window: int = ranged(20, ge=1, cap=1000)  # cells: a sensor reads window^2 of them
    border_margin: float = ranged(10.0, ge=0, cap=10_000)
    flip_distance: float = ranged(100.0, ge=0, cap=10**6)
    reward_obstacle: float = -1.0
    reward_closer: float = 0.1
    reward_away: float = -0.2
    reward_border: float = -1.0
    reward_collision: float | None = None  # None: reward_obstacle's (backends with traffic)
    max_ticks: int = ranged(10_000, ge=0, cap=MAX_TICKS)  # 0 = never truncate
    sensor_horizon_s: float | None = ranged(None, gt=0, cap=3600)  # None: sensor_distance

    def __post_init__(self) -> None:
        check_ranges(self, "env")
        if not all(math.isfinite(a) for a in self.sensor_angles):
            raise ConfigError(f"env.sensor_angles = {list(self.sensor_angles)}: give finite "
                              f"angles in degrees")
        if self.sensor_horizon_s is not None and self.sensor_distance != SENSOR_DISTANCE:
            raise ConfigError(
                f"env.sensor_horizon_s = {self.sensor_horizon_s} and env.sensor_distance = "
                f"{self.sensor_distance} both say how far the sensors look: set one of them")

    def at_tick(self, seconds_per_tick: float) -> DrivingConfig:
        """This config in a backend whose tick lasts ``seconds_per_tick``: with
        ``sensor_horizon_s``, its ``sensor_distance`` in cells (and the horizon spent); else
        itself."""
        if self.sensor_horizon_s is None:
            return self
        distance = self.road_speed * self.sensor_horizon_s / seconds_per_tick
        return dataclasses.replace(self, sensor_horizon_s=None, sensor_distance=distance)


def split_config(kwargs: dict[str, Any], own_cls: type, where: str):
    """Split flat env keyword arguments into the backend's own config and the DrivingConfig.

    Unknown keys are an error listing every valid key of both.
    """
    from traffic_dqn.config import from_dict, unknown_key_message

    own_keys = [f.name for f in dataclasses.fields(own_cls)]
    driving_keys = [f.name for f in dataclasses.fields(DrivingConfig)]
    for key in kwargs:
        if key not in own_keys and key not in driving_keys:
            raise ConfigError(unknown_key_message(key, own_keys + driving_keys, where))
    own = from_dict(own_cls, {k: v for k, v in kwargs.items() if k in own_keys}, where)
    driving_kwargs = {k: v for k, v in kwargs.items() if k in driving_keys}
    driving = from_dict(DrivingConfig, driving_kwargs, where)
    return own, driving


def heading_error(vx: float, vy: float, dx: float, dy: float) -> float:
    """Signed angle from the velocity (vx, vy) to the vector (dx, dy), in degrees / 180.

    Kivy's ``Vector.angle`` as the original used it: in (-1, 1], negative when the goal is to the
    left (counter-clockwise), 0 when heading straight at it.
    """
    o = -math.atan2(vx * dy - vy * dx, vx * dx + vy * dy) / math.pi
    return 1.0 if o <= -1.0 else o


@dataclass
class CarState:
    """The mutable state of the car and its task; reset at every episode."""

    x: float = 0.0
    y: float = 0.0
    heading: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    goal: tuple[float, float] = (0.0, 0.0)
    last_progress: float = 0.0
    goals_reached: int = 0
    tick: int = 0
    signals: tuple[float, float, float] = (0.0, 0.0, 0.0)
    sensor_points: list[tuple[float, float]] = field(default_factory=list)


class DrivingEnv(gym.Env):
    """Gymnasium env of the shared driving task; a backend fills in its world.

    Subclasses set ``self.driving`` (a :class:`DrivingConfig`), ``self.world_width`` /
    ``self.world_height`` (cells) and ``self.goal_a`` / ``self.goal_b``, implement
    :meth:`_obstacle_at`, :meth:`_signal` and :meth:`_start_pose`, and declare what the training
    stack reads of them (the class attributes below; :mod:`traffic_dqn.backends` lists them).
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 60}

    world_key: ClassVar[str]
    config_class: ClassVar[type]
    one_per_process: ClassVar[bool] = False
    reports_collisions: ClassVar[bool] = False
    reward_terms: ClassVar[tuple[str, ...]] = REWARD_TERMS
    obstacle_term: ClassVar[str] = "obstacle"
    heading_choice: ClassVar[str | None] = None
    batch_world: ClassVar[str | None] = None
    batch_greedy_drive: ClassVar[bool] = False
    gui_key: ClassVar[str | None] = None
    map_picture: ClassVar[bool] = False
    sand_map: ClassVar[str | None] = None
    seconds_per_tick: float
    #: metres one cell spans (the evaluation's distances and speeds); None: the world has no
    #: metres (the sand map)
    metres_per_cell: float | None = None
    #: the car's body, length and width in cells, as a picture draws it (and, in a world with
    #: traffic, as it touches vehicles)
    car_size: tuple[float, float] = (CAR_LENGTH, CAR_WIDTH)

    driving: DrivingConfig
    world_width: float
    world_height: float
    goal_a: tuple[float, float]
    goal_b: tuple[float, float]

    def __init__(self) -> None:
        # per instance, as Gymnasium's envs: each space has its own RNG (``space.seed``)
        self.observation_space = gym.spaces.Box(-1.0, 1.0, shape=(5,), dtype=np.float32)
        self.action_space = gym.spaces.Discrete(3)
        self.car = CarState()
        d = self.driving
        self._rotations = (0.0, d.turn_degrees, -d.turn_degrees)
        self._sensor_offsets = tuple(math.radians(a) for a in d.sensor_angles)
        self._term_rewards = {
            "obstacle": d.reward_obstacle,
            "closer": d.reward_closer,
            "away": d.reward_away,
            "border": d.reward_border,
        }
        if "collision" in self.reward_terms:
            self._term_rewards["collision"] = (d.reward_obstacle if d.reward_collision is None
                                               else d.reward_collision)
        elif d.reward_collision is not None:
            raise ConfigError(f"reward_collision = {d.reward_collision}: {type(self).__name__} "
                              "has no other vehicles to touch; the key is for backends with "
                              "traffic (sumo, highway): drop it here")

    # --- what a backend provides -------------------------------------------------------------
    def _obstacle_at(self, x: float, y: float) -> bool:
        raise NotImplementedError

    def _touching_traffic(self) -> bool:
        """The car touches another vehicle after this tick's move (backends with traffic)."""
        return False

    def _signal(self, x: float, y: float) -> float:
        """Share of obstacle in the sensor window centred on (x, y), in [0, 1]; called only for
        windows inside the world (:meth:`_sensor_reading` answers the others)."""
        raise NotImplementedError

    def _start_pose(self, options: dict[str, Any]) -> tuple[float, float, float]:
        """(x, y, heading in degrees) of the car at reset; may also move the goals."""
        raise NotImplementedError

    def _after_move(self) -> None:
        """Hook: the car has moved and turned; a simulated world catches up here."""

    def _next_speed(self, on_obstacle: bool) -> float:
        """Hook: the speed (cells/tick) the car drives at next, ``obstacle_speed`` on an
        obstacle, else ``road_speed`` (a backend may slow it behind a slower leader)."""
        d = self.driving
        return d.obstacle_speed if on_obstacle else d.road_speed

    def _progress(self, distance: float) -> float:
        """How far the car is from its goal for the ``closer`` term, at the moved position before
        the border clamp; the straight-line ``distance`` unless the backend measures otherwise."""
        return distance

    def _extra_info(self, info: dict[str, Any]) -> None:
        """Hook: add backend-specific facts to ``info``."""

    def _heading_target(self) -> tuple[float, float]:
        """Hook: the point the observation's ``o`` measures the heading to (the goal)."""
        return self.car.goal

    def _static_obstacles(self) -> np.ndarray | None:
        """Hook: the world's fixed obstacle cells for :meth:`frame` (None: drawn elsewhere)."""
        return None

    def _make_renderer(self):
        """Hook: what draws :meth:`frame`'s pictures (``draw(frame)``, ``close()``)."""
        from traffic_dqn.render import FrameRenderer

        return FrameRenderer(human=self.render_mode == "human", fps=self.metadata["render_fps"],
                             caption=f"traffic_dqn: {type(self).__name__}")

    # --- rendering, options, the end: the same for every backend -----------------------------
    #: the keys ``reset(options=...)`` accepts; any other is an error naming these
    reset_options: tuple[str, ...] = ()

    def _set_render_mode(self, render_mode: str | None) -> None:
        """Check and keep ``render_mode``; a backend calls this first in its ``__init__``."""
        modes = self.metadata["render_modes"]
        if render_mode is not None and render_mode not in modes:
            raise ConfigError(f"render_mode {render_mode!r} is not one of {modes}")
        self.render_mode = render_mode
        self._renderer = None

    def ego_view(self) -> Ego:
        """The car as a picture shows it: body, sensor points and readings, goal."""
        car = self.car
        body = Box(car.x, car.y, car.heading, *self.car_size, CAR)
        return Ego(body, tuple(car.sensor_points), car.signals, car.goal)

    def frame(self, trace: tuple[tuple[float, float], ...] = (), whole_world: bool = True) -> Frame:
        """What a picture of this tick shows (:mod:`traffic_dqn.render`): the world (a backend
        may show a part of it unless ``whole_world``), the car, its sensors, goals A and B, and
        ``trace`` (points the car drove through)."""
        return Frame(origin=(0, 0), size=(int(self.world_width), int(self.world_height)),
                     obstacles=self._static_obstacles(), egos=(self.ego_view(),),
                     goals=(("A", self.goal_a), ("B", self.goal_b)), trace=tuple(trace))

    def render(self):
        if self.render_mode is None:
            return None
        if self._renderer is None:
            self._renderer = self._make_renderer()
        return self._renderer.draw(self.frame())

    def close(self) -> None:
        if getattr(self, "_renderer", None) is not None:
            self._renderer.close()
            self._renderer = None
        super().close()

    # --- the task ----------------------------------------------------------------------------
    # reset and step each run in two halves around :meth:`_after_move`, so that a world of many
    # cars (the SUMO batch) can move all of them, step itself once, then let each one sense
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self._start_episode(seed, options)
        self._after_move()
        return self._finish_reset()

    def _start_episode(self, seed: int | None, options: dict[str, Any] | None) -> None:
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = sorted(set(options) - set(self.reset_options))
        if unknown:
            valid = (f"valid: {list(self.reset_options)}" if self.reset_options
                     else f"{type(self).__name__} takes none")
            raise ConfigError(f"unknown reset option(s) {unknown}; {valid}")
        x, y, heading = self._start_pose(options)
        car = self.car = CarState(x=x, y=y, heading=heading, goal=self.goal_a)
        rad = math.radians(heading)
        car.vx = self.driving.road_speed * math.cos(rad)
        car.vy = self.driving.road_speed * math.sin(rad)

    def _finish_reset(self):
        car = self.car
        x, y = car.x, car.y
        self._read_sensors()
        distance = math.hypot(car.goal[0] - x, car.goal[1] - y)
        on_obstacle = self._obstacle_at(x, y)
        return self._observation(), self._info("", on_obstacle, False, False, distance)

    def _read_sensors(self) -> None:
        car = self.car
        rad = math.radians(car.heading)
        dist = self.driving.sensor_distance
        points = [
            (car.x + dist * math.cos(rad + off), car.y + dist * math.sin(rad + off))
            for off in self._sensor_offsets
        ]
        car.sensor_points = points
        car.signals = tuple(self._sensor_reading(px, py) for px, py in points)

    def _sensor_reading(self, x: float, y: float) -> float:
        """A sensor whose window leaves the world reads 1.0 (the original); else the backend's."""
        window = self.driving.sensor_window
        # The window covers int(x) - half .. int(x) - half + window - 1; for the original's 20
        # cells both reaches are 10 (the original: "closer than 10 cells to any border: 1.0"), for
        # an odd window the far side reaches one cell further and must stay in the world too.
        half = window // 2
        far = window - half
        if x < half or y < half or x > self.world_width - far or y > self.world_height - far:
            return 1.0
        return self._signal(x, y)

    def _observation(self) -> np.ndarray:
        car = self.car
        tx, ty = self._heading_target()
        o = heading_error(car.vx, car.vy, tx - car.x, ty - car.y)
        front, left, right = car.signals
        return np.array((front, left, right, o, -o), dtype=np.float32)

    def step(self, action):
        self._move(action)
        self._after_move()
        return self._finish_step()

    def _move(self, action) -> None:
        car = self.car
        if action not in (0, 1, 2):  # also refuses -1, which would index from the end
            raise ValueError(f"action must be 0 (straight), 1 (left) or 2 (right), got {action!r}")
        car.tick += 1
        car.x += car.vx
        car.y += car.vy
        car.heading = (car.heading + self._rotations[int(action)]) % 360.0

    def _finish_step(self):
        car, d = self.car, self.driving
        self._read_sensors()

        gx, gy = car.goal
        distance = math.hypot(gx - car.x, gy - car.y)
        progress = self._progress(distance)
        on_obstacle = self._obstacle_at(car.x, car.y)
        speed = self._next_speed(on_obstacle)
        rad = math.radians(car.heading)
        car.vx, car.vy = speed * math.cos(rad), speed * math.sin(rad)
        if on_obstacle:
            term = "collision" if self._touching_traffic() else "obstacle"
        elif progress < car.last_progress:
            term = "closer"
        else:
            term = "away"

        margin = d.border_margin
        at_border = False
        if car.x < margin:
            car.x, at_border = margin, True
        elif car.x > self.world_width - margin:
            car.x, at_border = self.world_width - margin, True
        if car.y < margin:
            car.y, at_border = margin, True
        elif car.y > self.world_height - margin:
            car.y, at_border = self.world_height - margin, True
        if at_border:
            term = "border"

        goal_reached = distance < d.flip_distance
        if goal_reached:
            car.goal = self.goal_b if car.goal == self.goal_a else self.goal_a
            car.goals_reached += 1
        car.last_progress = progress

        reward = self._term_rewards[term]
        info = self._info(term, on_obstacle, at_border, goal_reached, distance)
        truncated = d.max_ticks > 0 and car.tick >= d.max_ticks
        if self.render_mode == "human":
            self.render()
        return self._observation(), reward, False, truncated, info

    def _info(self, term, on_obstacle, at_border, goal_reached, distance) -> dict[str, Any]:
        car = self.car
        rewards = dict.fromkeys(self.reward_terms, 0.0)
        if term:  # "" at reset: no reward yet
            rewards[term] = self._term_rewards[term]
        info = {
            "reward_term": term,
            "rewards": rewards,
            "distance": distance,
            "on_obstacle": on_obstacle,
            "at_border": at_border,
            "goal_reached": goal_reached,
            "goals_reached": car.goals_reached,
            "goal_x": car.goal[0],
            "goal_y": car.goal[1],
            "x": car.x,
            "y": car.y,
            "heading": car.heading,
            "tick": car.tick,
        }
        self._extra_info(info)
        return info

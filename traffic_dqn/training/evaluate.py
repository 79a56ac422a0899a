"""Greedy evaluation: drive with argmax Q, learning off, and count what happened.

:func:`greedy_rollout` steps the Gymnasium env directly with the network's weights copied to
numpy: an evaluation of 5,000 ticks then costs about 55 ms on sand, where TorchRL's per-call
cost (about 0.5 ms a tick) would make frequent evaluations dominate a run. Where the backend
declares it (``batch_greedy_drive``: sand), :class:`GreedyDriver` drives the same episodes in
the batch world's compiled kernel instead (``SandBatch.drive_greedy``, no Python per tick),
with the counts the rollout gives; other backends keep the rollout.
"""

from __future__ import annotations

import importlib.util
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from traffic_dqn.backends import EnvSpec
from traffic_dqn.config import ConfigError

PASS_MIN_GOALS = 10
PASS_MAX_BAD_SHARE = 0.02


#: the activations a Q-network may use, as numpy functions (in place on float64 arrays)
NUMPY_ACTIVATIONS = {
    torch.nn.ReLU: lambda h: np.maximum(h, 0.0, out=h),
    torch.nn.Tanh: lambda h: np.tanh(h, out=h),
}
#: the names the compiled greedy drive knows them by (``sand_env.batch.NETWORK_LAYERS``)
COMPILED_ACTIVATIONS = {torch.nn.ReLU: "relu", torch.nn.Tanh: "tanh"}


class GreedyPolicy:
    """argmax Q of the Q-network, in numpy: its layers, read from the module in order (Linear,
    and the activations of :data:`NUMPY_ACTIVATIONS`; anything else is a BrainError)."""

    def __init__(self, qnet: torch.nn.Module) -> None:
        self.layers: list = []
        # the same layers as the compiled drive takes them (sand_env.batch.pack_network); a
        # name of None: an activation taught to NUMPY_ACTIVATIONS only, which the drive lacks
        self.network: list[tuple] = []
        for module in qnet.modules():
            if isinstance(module, torch.nn.Linear):
                w = module.weight.detach().cpu().numpy().T.astype(np.float64)
                b = module.bias.detach().cpu().numpy().astype(np.float64)
                self.layers.append(lambda h, w=w, b=b: h @ w + b)
                self.network.append(("linear", w, b))
            elif type(module) in NUMPY_ACTIVATIONS:
                self.layers.append(NUMPY_ACTIVATIONS[type(module)])
                self.network.append((COMPILED_ACTIVATIONS.get(type(module)),))
            elif len(list(module.children())) == 0:
                from traffic_dqn.training.brain import BrainError  # (it imports TorchRL)

                known = ", ".join(a.__name__ for a in NUMPY_ACTIVATIONS)
                raise BrainError(
                    f"the brain's Q-network has a {type(module).__name__} layer, and greedy "
                    f"evaluation (which runs the network in numpy) knows only Linear and {known}: "
                    "use a network of those layers (agent.hidden), or teach it the layer in "
                    "traffic_dqn.training.evaluate.NUMPY_ACTIVATIONS")

    def q_values(self, obs: np.ndarray) -> np.ndarray:
        """Q of every action, for one observation or a row per car."""
        h = obs.astype(np.float64)
        for layer in self.layers:
            h = layer(h)
        return h

    def __call__(self, obs: np.ndarray) -> int:
        return int(self.q_values(obs).argmax())

    def actions(self, rows: np.ndarray) -> np.ndarray:
        """The greedy action of each car's observation row."""
        return self.q_values(rows).argmax(-1)

    @property
    def compiles(self) -> bool:
        """Whether the compiled greedy drive can run every layer."""
        return all(layer[0] is not None for layer in self.network)


@dataclass
class DrivingCounts:
    """What the cars did, counted alike while they learn (:class:`.trainer.Progress`, over
    every car of a run) and in a greedy evaluation (:class:`EvalResult`)."""

    goals_reached: int = 0
    ticks_on_obstacle: int = 0
    ticks_touching: int = 0  # ticks a car touched another vehicle (not distinct collisions)


@dataclass
class EvalResult(DrivingCounts):
    ticks: int = 0
    ticks_at_border: int = 0
    collisions: int = 0  # distinct contacts (one lasting several ticks counts once), as info's
    total_reward: float = 0.0
    # the length of the car's path, tick to tick, in cells; the compiled drive sums it from its
    # positions, so it may differ in its last bit: not part of what makes two results equal
    cells_driven: float = field(default=0.0, compare=False)
    seconds_per_tick: float = 0.0  # the backend's clock
    metres_per_cell: float | None = None  # None: the world has no metres (the sand map)
    frames: list[np.ndarray] = field(default_factory=list, repr=False)
    trace: list[tuple[float, float]] = field(default_factory=list, repr=False)

    @property
    def share_obstacle(self) -> float:
        return self.ticks_on_obstacle / max(self.ticks, 1)

    @property
    def share_border(self) -> float:
        return self.ticks_at_border / max(self.ticks, 1)

    @property
    def mean_reward(self) -> float:
        return self.total_reward / max(self.ticks, 1)

    @property
    def distance_driven(self) -> float:
        """The length of the car's path: metres where the world has them, else cells."""
        scale = 1.0 if self.metres_per_cell is None else self.metres_per_cell
        return self.cells_driven * scale

    @property
    def mean_speed(self) -> float:
        """:attr:`distance_driven` per simulated second (m/s where the world has metres)."""
        return self.distance_driven / max(self.ticks * self.seconds_per_tick, 1e-12)

    @property
    def passed(self) -> bool:
        """The learning benchmark's bar: 10 goals, under 2 % of ticks on sand or at a border."""
        bad = (self.ticks_on_obstacle + self.ticks_at_border) / max(self.ticks, 1)
        return self.goals_reached >= PASS_MIN_GOALS and bad < PASS_MAX_BAD_SHARE

    def report_lines(self, with_collisions: bool = False) -> list[str]:
        """The counts ``evaluate`` and ``transfer`` print; collisions when any (or always)."""
        lines = [
            f"  ticks            {self.ticks:,}",
            f"  goals reached    {self.goals_reached}",
            f"  on obstacle      {100 * self.share_obstacle:.2f} % of ticks",
            f"  at a border      {100 * self.share_border:.2f} % of ticks",
        ]
        if with_collisions or self.ticks_touching:
            lines.append(f"  collisions       {self.collisions} ({self.ticks_touching} ticks "
                         f"touching a vehicle)")
        if self.metres_per_cell is None:
            lines.append(f"  distance driven  {self.cells_driven:,.0f} cells (the world has no "
                         f"metres), mean speed {self.mean_speed:.1f} cells/s")
        else:
            lines.append(f"  distance driven  {self.distance_driven:,.0f} m, mean speed "
                         f"{self.mean_speed:.2f} m/s")
        lines.append(f"  mean reward      {self.mean_reward:+.4f}")
        return lines

    def row(self, tick: int) -> dict[str, float]:
        return {
            "tick": tick,
            "eval/goals_reached": self.goals_reached,
            "eval/share_obstacle": self.share_obstacle,
            "eval/share_border": self.share_border,
            "eval/mean_reward": self.mean_reward,
            "eval/passed": int(self.passed),
        }


def greedy_rollout(
    qnet: torch.nn.Module,
    spec: EnvSpec,
    ticks: int = 5000,
    episodes: int = 1,
    seed: int = 0,
    record_every: int = 0,
    env=None,
    trace: bool = False,
) -> EvalResult:
    """Drive ``episodes`` episodes of up to ``ticks`` ticks each; optionally record frames
    (every ``record_every`` ticks) and the car's positions (``trace``).

    ``env``: reuse an open Gymnasium env (SUMO allows one per process); else one is made and closed.
    """
    policy = GreedyPolicy(qnet)
    reports_collisions = spec.declared.reports_collisions
    own_env = env is None
    if own_env:
        env = spec.make_gym(render_mode="rgb_array" if record_every else None)
    world = env.unwrapped
    result = EvalResult(seconds_per_tick=float(world.seconds_per_tick),
                        metres_per_cell=world.metres_per_cell)
    try:
        for episode in range(episodes):
            obs, info = env.reset(seed=seed + episode)
            if trace:
                result.trace.append((info["x"], info["y"]))
            x, y = info["x"], info["y"]
            episode_collisions = 0  # the env counts them since reset in info["collisions"]
            for t in range(ticks):
                obs, reward, terminated, truncated, info = env.step(policy(obs))
                result.cells_driven += math.hypot(info["x"] - x, info["y"] - y)
                x, y = info["x"], info["y"]
                result.ticks += 1
                result.total_reward += float(reward)
                result.goals_reached += bool(info["goal_reached"])
                result.ticks_on_obstacle += bool(info["on_obstacle"])
                result.ticks_at_border += bool(info["at_border"])
                if reports_collisions:
                    result.ticks_touching += bool(info["collision"])
                    episode_collisions = int(info["collisions"])
                if trace:
                    result.trace.append((info["x"], info["y"]))
                if record_every and t % record_every == 0:
                    result.frames.append(env.render())
                if terminated or truncated:
                    break
            result.collisions += episode_collisions
    finally:
        if own_env:
            env.close()
    return result


def batch_rollout(
    qnet: torch.nn.Module,
    spec: EnvSpec,
    cars: int,
    ticks: int = 5000,
    episodes: int = 1,
    seed: int = 0,
    record_every: int = 0,
) -> EvalResult:
    """:func:`greedy_rollout` of ``cars`` cars at once in the backend's batch world (SUMO: K egos
    in one simulation, each an obstacle to the others), counted over every car; frames (every
    ``record_every`` ticks) show every car. Each starts at a random place (``random_start``: no
    two can start at one point); an episode resets every car (car i of episode e seeded with
    ``seed + e * cars + i``) and lasts until each car's episode has ended or ``ticks`` ticks.
    A car whose episode ended drives on as traffic, uncounted."""
    backend = spec.declared
    world_class = backend.batch_world_class
    if world_class is None:
        raise ConfigError(f"{spec.label}: backend {spec.backend!r} has no batch world of its "
                          "own to drive several cars in: drive one car (--cars 1)")
    if record_every and not world_class.renders:
        raise ConfigError(f"{spec.label}: the {world_class.__name__} of backend "
                          f"{spec.backend!r} draws no frames of its cars: record one car's drive "
                          "(--cars 1 --video F)")
    options = {**spec.kwargs, "random_start": True}
    if record_every:
        options["render_mode"] = "rgb_array"
    world = world_class(cars, **{backend.world_key: spec.world}, **options)
    policy = GreedyPolicy(qnet)
    result = EvalResult(seconds_per_tick=float(world.seconds_per_tick),
                        metres_per_cell=world.metres_per_cell)
    reports_collisions = backend.reports_collisions
    try:
        for episode in range(episodes):
            obs, info = world.reset(seed=seed + episode * cars)
            driving = np.ones(cars, dtype=bool)
            x, y = info["x"].copy(), info["y"].copy()
            for t in range(ticks):
                obs, reward, terminated, truncated, info = world.step(policy.actions(obs))
                result.cells_driven += float(np.hypot(info["x"] - x, info["y"] - y)[driving].sum())
                x, y = info["x"].copy(), info["y"].copy()
                result.ticks += int(driving.sum())
                result.total_reward += float(reward[driving].sum())
                result.goals_reached += int(info["goal_reached"][driving].sum())
                result.ticks_on_obstacle += int(info["on_obstacle"][driving].sum())
                result.ticks_at_border += int(info["at_border"][driving].sum())
                if record_every and t % record_every == 0:
                    result.frames.append(world.render())
                ended = driving & (terminated | truncated | (t == ticks - 1))
                if reports_collisions:
                    result.ticks_touching += int(info["collision"][driving].sum())
                    result.collisions += int(info["collisions"][ended].sum())
                driving &= ~ended
                if not driving.any():
                    break
    finally:
        world.close()
    return result


class GreedyDriver:
    """Greedy evaluations of one network after another in one env spec, ``episodes`` episodes
    each (episode i reset with ``seed + i``), counted as :func:`greedy_rollout` counts them.

    Where the backend declares ``batch_greedy_drive`` (sand), the episodes are the cars of one
    batch world, made once here and driven in its compiled kernel; elsewhere (or for a layer
    only numpy runs) each drive is a :func:`greedy_rollout`, in ``env`` if given.
    """

    def __init__(self, spec: EnvSpec, episodes: int = 1, env=None) -> None:
        self.spec, self.episodes, self.env = spec, episodes, env
        backend = spec.declared
        self.world = None
        if backend.batch_greedy_drive:
            self.world = backend.batch_world_class(episodes, **{backend.world_key: spec.world},
                                                   **spec.kwargs)

    def drive(self, qnet: torch.nn.Module, ticks: int = 5000, seed: int = 0,
              trace: bool = False) -> EvalResult:
        policy = GreedyPolicy(qnet)  # an unknown layer: its BrainError, on every path
        if self.world is None or not policy.compiles:
            return greedy_rollout(qnet, self.spec, ticks, self.episodes, seed, env=self.env,
                                  trace=trace)
        # the positions give the distance driven, whether or not the trace is wanted
        drive = self.world.drive_greedy(policy.network, ticks, seed, trace=True)
        steps = np.diff(drive.trace, axis=1)
        result = EvalResult(
            ticks=drive.ticks * self.episodes,
            goals_reached=int(drive.goals_reached.sum()),
            ticks_on_obstacle=int(drive.ticks_on_obstacle.sum()),
            ticks_at_border=int(drive.ticks_at_border.sum()),
            total_reward=drive.total_reward,
            cells_driven=float(np.hypot(steps[..., 0], steps[..., 1]).sum()),
            seconds_per_tick=float(self.world.seconds_per_tick),
            metres_per_cell=getattr(self.world, "metres_per_cell", None),
        )
        if trace:
            result.trace = [tuple(p) for p in drive.trace.reshape(-1, 2).tolist()]
        return result


def check_video_path(path: str | os.PathLike) -> Path:
    """``path`` if :func:`write_video` can write it; a ConfigError naming the fix otherwise."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise ConfigError(f"video {path}: use a .gif or .mp4 file name")
    if suffix == ".mp4" and not all(map(importlib.util.find_spec, ("imageio", "imageio_ffmpeg"))):
        raise ConfigError("writing .mp4 needs imageio and imageio-ffmpeg "
                          "(pip install imageio imageio-ffmpeg); or write a .gif")
    return path


def write_video(frames: list[np.ndarray], path: str | os.PathLike, fps: int = 30) -> Path:
    """Frames as an animated GIF (``.gif``) or MP4 (``.mp4``, needs imageio-ffmpeg)."""
    from traffic_dqn.io import atomic_path

    path = check_video_path(path)
    if not frames:
        raise ValueError("no frames to write")
    if path.suffix.lower() == ".gif":
        from PIL import Image

        images = [Image.fromarray(f) for f in frames]
        with atomic_path(path) as tmp:
            images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:],
                           duration=int(1000 / fps), loop=0)
        return path
    import imageio.v2 as imageio

    with atomic_path(path) as tmp:
        imageio.mimwrite(tmp, frames, fps=fps, format="FFMPEG")
    return path

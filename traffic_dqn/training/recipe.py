"""Training recipes: one TOML file per experiment, grouped by component.

A recipe has top-level keys (``name``, ``preset``, ``seed``, ``total_ticks``, ``device``) and one
table per component. ``device`` (``cpu``, ``cuda``, ``auto``: a GPU where one is visible) holds the
Q-network, the replay memory and the loss; the cars always step on the CPU. Every key is checked:
an unknown one is an error that lists the valid ones. ``--set section.key=value`` overrides are
parsed as TOML values and checked the same way.

===========  ===============================================================================
table        what it configures
===========  ===============================================================================
env          ``backend`` (sand, sumo, highway), the world (``map`` or ``scenario``) and the
             env's own keys (checked by the env when it is built)
agent        the Q-network's hidden layers and the exploration rule
collector    cars per process (``envs``), worker processes, ticks per collected batch
buffer       replay memory size, batch size, when learning starts, prioritised sampling
loss         Huber or squared error, discount, double DQN, target network updates
optim        Adam's learning rate, replay ratio (gradient steps per car-tick), gradient clipping
logger       score window, how often to log, save the brain and evaluate
===========  ===============================================================================
"""

from __future__ import annotations

import copy
import dataclasses
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from traffic_dqn.config import ConfigError, from_dict, read_toml, to_dict, unknown_key_message

RECIPE_DIR = Path(__file__).resolve().parents[2] / "train"


@dataclass(frozen=True)
class AgentConfig:
    """``exploration``: ``softmax`` samples from softmax(softmax_beta * Q), the original's rule
    (its "temperature" 100 is an inverse temperature); ``epsilon`` is epsilon-greedy, annealed
    linearly from ``epsilon_start`` to ``epsilon_end`` over ``epsilon_ticks``."""

    hidden: tuple[int, ...] = (30,)
    exploration: Literal["softmax", "epsilon"] = "softmax"
    softmax_beta: float = 100.0
    epsilon_start: float = 1.0
    epsilon_end: float = 0.05
    epsilon_ticks: int = 10_000

    def __post_init__(self) -> None:
        if not self.hidden or any(h < 1 for h in self.hidden):
            raise ConfigError(f"agent.hidden must list positive layer sizes, got {self.hidden}")


@dataclass(frozen=True)
class CollectorConfig:
    """``envs`` cars step together in each of ``workers`` processes; a batch is
    ``frames_per_batch`` ticks summed over all cars (a multiple of ``envs * workers``)."""

    envs: int = 1
    workers: int = 1
    frames_per_batch: int = 1

    def __post_init__(self) -> None:
        cars = self.envs * self.workers
        if self.envs < 1 or self.workers < 1:
            raise ConfigError("collector.envs and collector.workers must be at least 1")
        if self.frames_per_batch % cars:
            raise ConfigError(
                f"collector.frames_per_batch ({self.frames_per_batch}) must be a multiple of "
                f"envs * workers ({cars})"
            )


@dataclass(frozen=True)
class BufferConfig:
    """Learning starts once the memory holds more than ``learning_starts`` transitions.
    ``distinct`` draws each batch without replacement, as the original's ``random.sample``."""

    size: int = 100_000
    batch_size: int = 100
    learning_starts: int = 100
    distinct: bool = True
    prioritized: bool = False
    alpha: float = 0.6
    beta: float = 0.4

    def __post_init__(self) -> None:
        if not 1 <= self.batch_size <= self.size:
            raise ConfigError(f"buffer.batch_size ({self.batch_size}) must be between 1 and "
                              f"buffer.size ({self.size}): raise the size or lower the batch")


@dataclass(frozen=True)
class LossConfig:
    """``target_update``: ``none`` bootstraps from the online network (the original), ``hard``
    copies it every ``target_update_interval`` gradient steps, ``soft`` moves by ``tau``.
    ``n_steps`` > 1 learns from n-step returns: each remembered tick carries the discounted sum
    of the next ``n_steps`` rewards of its car (TorchRL's ``MultiStepTransform``; 1: the
    original's one-step target)."""

    loss_function: Literal["smooth_l1", "l2"] = "smooth_l1"
    gamma: float = 0.9
    double_dqn: bool = False
    target_update: Literal["none", "hard", "soft"] = "none"
    target_update_interval: int = 1000
    tau: float = 0.005
    n_steps: int = 1

    def __post_init__(self) -> None:
        if self.n_steps < 1:
            raise ConfigError(f"loss.n_steps must be at least 1 (1: one-step targets), "
                              f"not {self.n_steps}")
        if self.double_dqn and self.target_update == "none":
            raise ConfigError("loss.double_dqn needs a target network: set loss.target_update")


@dataclass(frozen=True)
class OptimConfig:
    """``replay_ratio``: gradient steps per car-tick (1: one a tick, the original; 1/64: one
    per 64 ticks, summed over all cars). Fractions carry over from batch to batch."""

    lr: float = 1e-3
    replay_ratio: float = 1.0
    max_grad_norm: float = 0.0  # 0 = no clipping

    def __post_init__(self) -> None:
        if not self.replay_ratio > 0:
            raise ConfigError(f"optim.replay_ratio must be above 0 (gradient steps per car-tick, "
                              f"e.g. 1 or 0.0625), not {self.replay_ratio}")


@dataclass(frozen=True)
class LoggerConfig:
    """``score_window``: the paper's score is the mean of the last 1,000 rewards.
    ``eval_every``: ticks between greedy evaluations of ``eval_ticks`` ticks (0 = none).
    ``backend``: also send every metric to a TorchRL logger in ``runs/NAME/logs/`` (``csv``,
    or ``tensorboard``, ``wandb``, ``mlflow`` where those packages are installed); ``metrics.csv``
    is always written."""

    backend: Literal["none", "csv", "tensorboard", "wandb", "mlflow"] = "none"
    score_window: int = 1000
    log_every: int = 100
    save_every: int = 5000
    eval_every: int = 0
    eval_ticks: int = 5000
    progress: bool = True


@dataclass(frozen=True)
class Recipe:
    name: str
    total_ticks: int
    env: dict[str, Any]
    preset: str = "custom"
    seed: int = 0
    device: Literal["cpu", "cuda", "auto"] = "cpu"
    agent: AgentConfig = field(default_factory=AgentConfig)
    collector: CollectorConfig = field(default_factory=CollectorConfig)
    buffer: BufferConfig = field(default_factory=BufferConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    optim: OptimConfig = field(default_factory=OptimConfig)
    logger: LoggerConfig = field(default_factory=LoggerConfig)

    def to_dict(self) -> dict[str, Any]:
        return to_dict(self)


def _parse_value(text: str) -> Any:
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text  # a bare word: a string


def apply_overrides(data: dict[str, Any], overrides: list[str]) -> dict[str, Any]:
    """Apply ``section.key=value`` (``key=value`` for top-level keys, ``env.eval.key=value``
    for a nested table) to a recipe mapping; the input is not changed."""
    data = copy.deepcopy(data)
    for item in overrides:
        if "=" not in item:
            raise ConfigError(f"--set {item!r}: expected key=value, e.g. optim.lr=0.0005")
        key, text = item.split("=", 1)
        *tables, leaf = key.strip().split(".")
        table = data
        for depth, name in enumerate(tables):
            table = table.setdefault(name, {})
            if not isinstance(table, dict):
                raise ConfigError(f"--set {key!r}: {'.'.join(tables[:depth + 1])!r} is not a table")
        table[leaf] = _parse_value(text.strip())
    return data


def recipe_from_dict(data: dict[str, Any], where: str = "recipe") -> Recipe:
    data = dict(data)
    if "env" in data and not isinstance(data["env"], dict):
        raise ConfigError(f"{where}: [env] must be a table")
    valid = [f.name for f in dataclasses.fields(Recipe)]
    for key in data:
        if key not in valid:
            raise ConfigError(unknown_key_message(key, valid, where))
    if isinstance(data.get("optim"), dict) and "updates_per_batch" in data["optim"]:
        per_batch = data["optim"]["updates_per_batch"]
        collector = data.get("collector")
        ticks = collector.get("frames_per_batch", 1) if isinstance(collector, dict) else 1
        raise ConfigError(
            f"{where}: optim.updates_per_batch is now optim.replay_ratio, gradient steps per "
            f"car-tick (updates_per_batch / collector.frames_per_batch): replace it there with "
            f"replay_ratio = {per_batch / ticks!r}"
        )
    for required in ("name", "total_ticks", "env"):
        if required not in data:
            raise ConfigError(f"{where}: missing {required!r}")
    recipe = from_dict(Recipe, data, where)
    from traffic_dqn.training.envs import parse_env_table

    parse_env_table(recipe.env)  # the backend and its world key; the env checks the rest
    return recipe


def resolve_recipe_path(spec: str | Path) -> Path:
    """A path, or the name of a recipe in ``train/`` (with or without ``.toml``)."""
    path = Path(spec)
    if path.is_file():
        return path
    for candidate in (RECIPE_DIR / f"{spec}.toml", RECIPE_DIR / str(spec)):
        if candidate.is_file():
            return candidate
    known = sorted(p.stem for p in RECIPE_DIR.glob("*.toml")) if RECIPE_DIR.is_dir() else []
    raise ConfigError(
        f"recipe {str(spec)!r} not found: give a path to a .toml file or one of: "
        f"{', '.join(known) or '(no recipes in train/)'}"
    )


def load_recipe(spec: str | Path, overrides: list[str] = ()) -> Recipe:
    path = resolve_recipe_path(spec)
    data = read_toml(path, "recipe")
    data = apply_overrides(data, list(overrides))
    return recipe_from_dict(data, where=path.name)


def to_toml(data: dict[str, Any]) -> str:
    """Write a recipe mapping back as TOML (scalars, lists and nested tables)."""

    def value(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if isinstance(v, list | tuple):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return repr(v)

    def table(prefix: str, items: dict[str, Any]) -> list[str]:
        lines = [f"{k} = {value(v)}" for k, v in items.items() if not isinstance(v, dict)]
        for k, v in items.items():
            if isinstance(v, dict):
                name = f"{prefix}.{k}" if prefix else k
                lines += [f"\n[{name}]", *table(name, v)]
        return lines

    return "\n".join(table("", data)) + "\n"

"""Training recipes: one TOML file per experiment, grouped by component.

A recipe has top-level keys (``name``, ``preset``, ``seed``, ``total_ticks``, ``device``,
``threads``; in a file also ``base``, see "Layers" below) and one table per component.
``device`` (``cpu``, ``cuda``, ``auto``: a GPU where one is visible) holds the Q-network, the
replay memory and the loss; the cars always step on the CPU.
``threads`` is torch's CPU threads in the training process: 1, because the network's small
matrices gain nothing from a second thread, and on shared cores one thread waiting for another
made a gradient step 4-20 times slower (``bench/overhead.py --threads``). Every key is checked:
an unknown one is an error that lists the valid ones, and a number outside the range written
beside its key (``ranged(...)`` below) is an error naming the key and the range, all before any
run folder is made or env built. ``--set section.key=value`` overrides are parsed as TOML values
and checked the same way.

===========  ===============================================================================
table        what it configures
===========  ===============================================================================
env          ``backend`` (sand, sumo, highway), the world (``map`` or ``scenario``) and the
             env's own keys (checked against the backend's config classes when read)
agent        the Q-network's hidden layers and the exploration rule
collector    cars per process (``envs``), worker processes, ticks per collected batch
buffer       replay memory size, batch size, when learning starts, prioritised sampling
loss         Huber or squared error, discount, double DQN, target network updates
optim        Adam's learning rate, replay ratio (gradient steps per car-tick), gradient clipping
logger       score window, how often to log, save the brain and evaluate
===========  ===============================================================================

Layers. A recipe file may name a ``base``, a preset or another recipe, and write only what it
changes: tables merge key by key (``[env]``, ``[env.eval]``, ``[agent]``, ...), and any other
value, a list included, replaces the base's. ``name`` is never inherited (it names the run
folder). A base is found as ``train/presets/NAME.toml``, then as the recipe ``train/NAME.toml``,
then as a ``.toml`` path beside the file that names it; at most ``MAX_BASE_DEPTH`` layers.
:func:`load_recipe` resolves the layers before anything else reads the recipe, so the trainer,
the run folder's ``config.toml`` (which keeps every value, resolved, so it needs no base to
resume), a brain's stored recipe and the studies all see one flat :class:`Recipe`.
``traffic-dqn recipes --show NAME`` prints it with the file each value came from.

The presets are the three learner families, shipped as files in ``train/presets/``, each a layer
on the one before: ``faithful`` (the original program's learner, every row written out, so that a
change of a code default cannot move it), ``default`` (faithful with the measured changes: double
DQN, a hard target network, repeats allowed in a batch) and ``fast`` (default scaled to many cars,
large batches and few gradient steps). A preset holds no ``[env]``: the world is the recipe's, as
the same learner drives the sand maps, SUMO and highway-env. They are files, not the families'
first recipes, so that tuning one task's recipe never moves its siblings; a recipe takes
another recipe as its base only where it is that recipe with named changes (``complex_fast`` is
``task3_fast`` with a nearer waypoint). ``seed = 0`` is written once too, in ``faithful``.
"""

from __future__ import annotations

import copy
import dataclasses
import difflib
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from traffic_dqn.config import (
    MAX_DRIVE_TICKS,
    MAX_SEED,
    MAX_TICKS,
    ConfigError,
    check_name,
    check_ranges,
    from_dict,
    ranged,
    read_toml,
    shipped_folder,
    to_dict,
    unknown_key_message,
)

RECIPE_DIR = shipped_folder("traffic_dqn.recipes", "train")
#: agent.hidden: at most this many layers, each of at most this many units
MAX_LAYERS, MAX_LAYER_SIZE = 64, 65_536
#: torch's CPU threads at most (each is an OS thread; 10^5 of them crash torch)
MAX_THREADS = 256
PRESET_DIR = RECIPE_DIR / "presets"
#: the most layers one recipe resolves through (itself included): a deeper chain is a mistake
MAX_BASE_DEPTH = 8


@dataclass(frozen=True)
class AgentConfig:
    """``exploration``: ``softmax`` samples from softmax(softmax_beta * Q), the original's rule
    (its "temperature" 100 is an inverse temperature); ``epsilon`` is epsilon-greedy, annealed
    linearly from ``epsilon_start`` to ``epsilon_end`` over ``epsilon_ticks``."""

    hidden: tuple[int, ...] = (30,)  # 1 to MAX_LAYERS layers, each 1 to MAX_LAYER_SIZE
    exploration: Literal["softmax", "epsilon"] = "softmax"
    softmax_beta: float = ranged(100.0, ge=0, cap=1e6)  # 0: uniformly random actions
    epsilon_start: float = ranged(1.0, ge=0, le=1)
    epsilon_end: float = ranged(0.05, ge=0, le=1)
    epsilon_ticks: int = ranged(10_000, ge=1, cap=MAX_TICKS)

    def __post_init__(self) -> None:
        check_ranges(self, "agent")
        if not self.hidden or any(h < 1 for h in self.hidden):
            raise ConfigError(f"agent.hidden must list positive layer sizes, got {self.hidden}")
        if len(self.hidden) > MAX_LAYERS or max(self.hidden) > MAX_LAYER_SIZE:
            raise ConfigError(f"agent.hidden has {len(self.hidden):,} layers of up to "
                              f"{max(self.hidden):,}: give at most {MAX_LAYERS} layers of at most "
                              f"{MAX_LAYER_SIZE:,} each")


@dataclass(frozen=True)
class CollectorConfig:
    """``envs`` cars step together in each of ``workers`` processes; a batch is
    ``frames_per_batch`` ticks summed over all cars (a multiple of ``envs * workers``).
    ``backend``: ``local`` runs the workers as processes here (TorchRL's ``MultiSyncCollector``;
    one worker: in this process); ``ray`` runs each as a Ray actor (TorchRL's ``RayCollector``)
    on the cluster at ``RAY_ADDRESS``, or on a local Ray started for the run, with the
    network's weights pushed to them after every batch's learning (needs the extra ``ray``)."""

    envs: int = ranged(1, ge=1, cap=65_536)
    workers: int = ranged(1, ge=1, cap=256)  # processes
    frames_per_batch: int = ranged(1, ge=1, cap=10**7)
    backend: Literal["local", "ray"] = "local"

    def __post_init__(self) -> None:
        check_ranges(self, "collector")
        cars = self.envs * self.workers
        if self.frames_per_batch % cars:
            raise ConfigError(
                f"collector.frames_per_batch ({self.frames_per_batch}) must be a multiple of "
                f"envs * workers ({cars})"
            )


@dataclass(frozen=True)
class BufferConfig:
    """Learning starts once the memory holds more than ``learning_starts`` transitions (fewer
    than ``size``, or it never would). ``distinct`` draws each batch without replacement, as the
    original's ``random.sample`` (uniform sampling only: not with ``prioritized``)."""

    size: int = ranged(100_000, ge=1, cap=10**10)  # and what the machine's memory holds
    batch_size: int = ranged(100, ge=1, cap=10**6)  # and <= size
    learning_starts: int = ranged(100, ge=0, cap=10**10)  # and < size
    distinct: bool = True
    prioritized: bool = False
    alpha: float = ranged(0.6, ge=0, le=1)
    beta: float = ranged(0.4, ge=0, le=1)

    def __post_init__(self) -> None:
        check_ranges(self, "buffer")
        if self.batch_size > self.size:
            raise ConfigError(f"buffer.batch_size ({self.batch_size}) must be at most "
                              f"buffer.size ({self.size})")
        if self.learning_starts >= self.size:
            raise ConfigError(f"buffer.learning_starts ({self.learning_starts}) must be below "
                              f"buffer.size ({self.size}): the memory never holds more")
        if self.prioritized and self.distinct:
            raise ConfigError("buffer.prioritized samples by priority, not without repeats: "
                              "set buffer.distinct = false with it")


@dataclass(frozen=True)
class LossConfig:
    """``target_update``: ``none`` bootstraps from the online network (the original), ``hard``
    copies it every ``target_update_interval`` gradient steps, ``soft`` moves by ``tau``.
    ``n_steps`` > 1 learns from n-step returns: each remembered tick carries the discounted sum
    of the next ``n_steps`` rewards of its car (TorchRL's ``MultiStepTransform``; 1: the
    original's one-step target)."""

    loss_function: Literal["smooth_l1", "l2"] = "smooth_l1"
    gamma: float = ranged(0.9, ge=0, lt=1)
    double_dqn: bool = False
    target_update: Literal["none", "hard", "soft"] = "none"
    target_update_interval: int = ranged(1000, ge=1, cap=MAX_TICKS)
    tau: float = ranged(0.005, gt=0, le=1)
    n_steps: int = ranged(1, ge=1, cap=1000)  # 1: one-step targets

    def __post_init__(self) -> None:
        check_ranges(self, "loss")
        if self.double_dqn and self.target_update == "none":
            raise ConfigError("loss.double_dqn needs a target network: set loss.target_update")


@dataclass(frozen=True)
class OptimConfig:
    """``replay_ratio``: gradient steps per car-tick (1: one a tick, the original; 1/64: one
    per 64 ticks, summed over all cars). Fractions carry over from batch to batch."""

    lr: float = ranged(1e-3, gt=0, cap=10)
    replay_ratio: float = ranged(1.0, gt=0, cap=1000)
    max_grad_norm: float = ranged(0.0, ge=0, cap=1e9)  # 0 = no clipping

    def __post_init__(self) -> None:
        check_ranges(self, "optim")


@dataclass(frozen=True)
class LoggerConfig:
    """``score_window``: the paper's score is the mean of the last 1,000 rewards.
    ``eval_every``: ticks between greedy evaluations of ``eval_ticks`` ticks (0 = none).
    ``backend``: also send every metric to a TorchRL logger in ``runs/NAME/logs/`` (``csv``,
    or ``tensorboard``, ``wandb``, ``mlflow`` where those packages are installed); ``metrics.csv``
    is always written."""

    backend: Literal["none", "csv", "tensorboard", "wandb", "mlflow"] = "none"
    score_window: int = ranged(1000, ge=1, cap=10**9)  # and what the machine's memory holds
    log_every: int = ranged(100, ge=1, cap=MAX_TICKS)
    save_every: int = ranged(5000, ge=1, cap=MAX_TICKS)
    eval_every: int = ranged(0, ge=0, cap=MAX_TICKS)
    eval_ticks: int = ranged(5000, ge=0, cap=MAX_DRIVE_TICKS)  # >= 1 when evaluating
    progress: bool = True

    def __post_init__(self) -> None:
        check_ranges(self, "logger")
        if self.eval_every and self.eval_ticks < 1:
            raise ConfigError(f"logger.eval_ticks = {self.eval_ticks}: an evaluation drives at "
                              f"least 1 tick; set it >= 1, or logger.eval_every = 0 for none")


@dataclass(frozen=True)
class Recipe:
    name: str  # also the run folder's name: a plain file name
    total_ticks: int = ranged(ge=1, cap=MAX_TICKS)
    env: dict[str, Any]
    preset: str = "custom"
    seed: int = ranged(0, ge=0, le=MAX_SEED)
    device: Literal["cpu", "cuda", "auto"] = "cpu"
    threads: int = ranged(1, ge=1, cap=MAX_THREADS)
    agent: AgentConfig = field(default_factory=AgentConfig)
    collector: CollectorConfig = field(default_factory=CollectorConfig)
    buffer: BufferConfig = field(default_factory=BufferConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    optim: OptimConfig = field(default_factory=OptimConfig)
    logger: LoggerConfig = field(default_factory=LoggerConfig)

    def __post_init__(self) -> None:
        check_ranges(self, None)
        check_name(self.name, "name =")

    def to_dict(self) -> dict[str, Any]:
        return to_dict(self)


def _parse_value(text: str) -> Any:
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text  # a bare word: a string
    except RecursionError:  # the parser recurses once per level of brackets
        raise ConfigError(f"--set value {text[:40]}... nests lists or tables too deep: give a "
                          f"plain value") from None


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
    from traffic_dqn.backends import parse_env_table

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


def _names(folder: Path) -> list[str]:
    return sorted(p.stem for p in folder.glob("*.toml")) if folder.is_dir() else []


def _find_base(base: Any, named_in: Path) -> Path:
    """The file of ``base`` as written in the recipe file ``named_in``."""
    if not isinstance(base, str) or not base:
        raise ConfigError(f"{named_in.name}: base = {base!r}: give the name of a preset or a "
                          f"recipe, or a .toml path")
    for candidate in (PRESET_DIR / f"{base}.toml", RECIPE_DIR / f"{base}.toml"):
        if candidate.is_file():
            return candidate
    if base.endswith(".toml") and (named_in.parent / base).is_file():
        return named_in.parent / base
    presets, recipes = _names(PRESET_DIR), _names(RECIPE_DIR)
    close = difflib.get_close_matches(base, presets + recipes, n=1)
    hint = f" Did you mean {close[0]!r}?" if close else ""
    raise ConfigError(f"{named_in.name}: base {base!r} is not a preset, a recipe or a .toml path "
                      f"beside it.{hint} Presets: {', '.join(presets) or '(none)'}; recipes: "
                      f"{', '.join(recipes) or '(none)'}.")


def source_label(path: Path) -> str:
    """How ``--show`` names a layer's file: relative to ``train/`` when it is shipped there."""
    try:
        return path.resolve().relative_to(RECIPE_DIR.resolve()).as_posix()
    except ValueError:
        return str(path)


def merge_tables(base: dict[str, Any], top: dict[str, Any]) -> dict[str, Any]:
    """``top`` over ``base``: a table in both merges key by key, any other value replaces."""
    merged = dict(base)
    for key, value in top.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge_tables(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def _leaves(data: dict[str, Any], prefix: tuple[str, ...] = ()) -> list[tuple[str, ...]]:
    out = []
    for key, value in data.items():
        out += _leaves(value, (*prefix, key)) if isinstance(value, dict) else [(*prefix, key)]
    return out


def resolve_layers(path: Path) -> tuple[dict[str, Any], dict[tuple[str, ...], str]]:
    """The recipe file ``path`` with its bases merged under it (without ``base``), and the
    source of every value written in a layer: key path -> the file it came from."""
    chain = [path]
    layers = []
    while True:
        data = read_toml(chain[-1], "recipe")
        valid = ["base", *(f.name for f in dataclasses.fields(Recipe))]
        for key in data:
            if key not in valid:
                raise ConfigError(unknown_key_message(key, valid, chain[-1].name))
        layers.append((chain[-1], data))
        if "base" not in data:
            break
        base = _find_base(data["base"], chain[-1])
        names = " -> ".join(source_label(p) for p in [*chain, base])
        if any(base.resolve() == p.resolve() for p in chain):
            raise ConfigError(f"recipe {path.name}: its bases make a cycle ({names}): "
                              f"remove the base that leads back")
        if len(chain) == MAX_BASE_DEPTH:
            raise ConfigError(f"recipe {path.name}: more than {MAX_BASE_DEPTH} layers ({names}): "
                              f"write a deep layer's values in a shallower one")
        chain.append(base)
    merged: dict[str, Any] = {}
    sources: dict[tuple[str, ...], str] = {}
    for layer_path, data in reversed(layers):
        merged.pop("name", None)  # the base's run folder is not this recipe's
        data = {k: v for k, v in data.items() if k != "base"}
        merged = merge_tables(merged, data)
        sources |= dict.fromkeys(_leaves(data), source_label(layer_path))
    return merged, {leaf: sources[leaf] for leaf in _leaves(merged)}


def load_recipe(spec: str | Path, overrides: list[str] = ()) -> Recipe:
    path = resolve_recipe_path(spec)
    data, _ = resolve_layers(path)
    data = apply_overrides(data, list(overrides))
    return recipe_from_dict(data, where=path.name)


def to_toml(data: dict[str, Any], comments: dict[tuple[str, ...], str] | None = None) -> str:
    """Write a recipe mapping back as TOML (scalars, lists and nested tables); ``comments``
    puts a trailing comment after the values whose key paths it names."""
    comments = comments or {}

    def value(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if isinstance(v, list | tuple):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return repr(v)

    def line(path: tuple[str, ...], v: Any) -> str:
        text = f"{path[-1]} = {value(v)}"
        return f"{text:<32} # {comments[path]}" if path in comments else text

    def table(prefix: tuple[str, ...], items: dict[str, Any]) -> list[str]:
        lines = [line((*prefix, k), v) for k, v in items.items() if not isinstance(v, dict)]
        for k, v in items.items():
            if isinstance(v, dict):
                lines += [f"\n[{'.'.join((*prefix, k))}]", *table((*prefix, k), v)]
        return lines

    return "\n".join(table((), data)) + "\n"


def show_recipe(spec: str | Path) -> str:
    """The resolved recipe ``spec`` as TOML, every value followed by the file it came from (or
    ``built-in default`` where no layer writes it)."""
    path = resolve_recipe_path(spec)
    data, sources = resolve_layers(path)
    resolved = recipe_from_dict(data, where=path.name).to_dict()
    comments = {leaf: sources.get(leaf, "built-in default") for leaf in _leaves(resolved)}
    return to_toml(resolved, comments)

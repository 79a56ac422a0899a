"""A study file: its keys, its arms, and the plan of runs it makes (torch-free: a study is
checked, and its every run's recipe, before any worker starts).

A study file (TOML, checked like a recipe: an unknown key is an error listing the valid ones)::

    name = "learning"                       # runs go to runs/learning/
    recipes = ["task1_faithful", "task1_default"]
    seeds = [0, 1, 2, 3, 4]
    set = ["total_ticks=50000", "logger.eval_every=500"]   # overrides for every run
    stop_when_known = true                  # stop a run once pass@ and score@ are both known

    [grid]                                  # optional: every combination is one more group
    optim.lr = [1e-3, 3e-4]

    [criterion]                             # what "learnt" means (these are the defaults)
    passes_in_a_row = 3                     # greedy evaluations passed in a row
    score_mark = 0.08                       # the paper's score to reach, window full

A study may also name *arms*: ways of running each recipe, some depending on others (the
transfer study, ``train/studies/transfer.toml``)::

    [score]                                 # every run's brain is scored at the end: greedy,
    episodes = 10                           # learning off, this many episodes of up to
    ticks = 1000                            # ticks each, in a fresh process

    [arms.scratch]                          # the recipe as it is
    set = ["total_ticks=20000"]             # overrides for this arm's runs
    [arms.sand]
    world = "sand-map"                      # the sand map of the recipe's SUMO scenario instead
    [arms.random]
    world = "sand:random"                   # or any sand map; the car and reward keys stay
    [arms.sand_zero_shot]
    drive = "sand"                          # no training: sand's brain, scored in this env
    [arms.sand_finetuned]
    start_from = "sand"                     # trains on from sand's brain, after it

A run of an arm with ``start_from`` or ``drive`` (a *dependent* run) starts once its parent run
(the same recipe, grid point and seed) has finished, and gets the parent's brain from the
driver (on Ray too); if the parent failed, so does it. Arms that drive a brain from another
backend steer by the input it learnt from (:func:`~traffic_dqn.studies.transfer.transfer_recipe`).

A *group* is one recipe at one grid point; its members are the seeds (and arms). Each run writes its
ordinary run folder ``runs/STUDY/RUN/`` plus ``result.json`` (the summary's row), and at the end
the study writes ``summary.csv``, ``summary.md`` (the learning table) and one ``compare`` figure
per recipe (``RECIPE.png``: its groups' curves, seeds as a band).
"""


from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field
from pathlib import Path, PurePath
from typing import Any

from traffic_dqn.config import (
    MAX_DRIVE_TICKS,
    MAX_SEED,
    ConfigError,
    check_name,
    check_ranges,
    from_dict,
    ranged,
    read_toml,
)
from traffic_dqn.studies.recipes import (
    SAND_WORLD_PREFIX,
    SCENARIO_SAND_MAP,
)
from traffic_dqn.training.footprint import check_runnable
from traffic_dqn.training.recipe import (
    RECIPE_DIR,
    apply_overrides,
    load_recipe,
    resolve_recipe_path,
    to_toml,
)

STUDY_DIR = RECIPE_DIR / "studies"  # wherever the recipes are, their studies are beside
#: the most runs one study may hold (planning checks each group's recipe: ~70 ms a group)
MAX_STUDY_RUNS = 10_000


@dataclass(frozen=True)
class Criterion:
    """When a run has learnt its task (the learning table's bar). A single evaluation passes
    by :attr:`~traffic_dqn.training.evaluate.EvalResult.passed` (goals and off-road share)."""

    passes_in_a_row: int = ranged(3, ge=1, cap=10**6)
    score_mark: float = 0.08  # finite (check_ranges): NaN would never be reached

    def __post_init__(self) -> None:
        check_ranges(self, "criterion")


@dataclass
class PassStreak:
    """One run's evaluations judged by ``criterion``: when it first passed enough in a row."""

    criterion: Criterion = field(default_factory=Criterion)
    streak: int = 0
    evaluations: int = 0
    passed_at: int | None = None
    seconds_to_pass: float | None = None  # training wall seconds at ``passed_at``
    last: Any = None  # the last EvalResult

    def see(self, tick: int, result: Any, train_seconds: float) -> bool:
        """Count one evaluation at ``tick``; True once the run has passed."""
        self.evaluations += 1
        self.last = result
        self.streak = self.streak + 1 if result.passed else 0
        if self.passed_at is None and self.streak >= self.criterion.passes_in_a_row:
            self.passed_at, self.seconds_to_pass = tick, train_seconds
        return self.passed_at is not None


@dataclass(frozen=True)
class Score:
    """How every run's brain is scored at its end (``[score]``): greedy, learning off, in a
    fresh process, episode ``i`` seeded with the run's seed + ``i``."""

    episodes: int = ranged(10, ge=1, cap=10_000)
    ticks: int = ranged(1000, ge=1, cap=MAX_DRIVE_TICKS)  # per episode, at most

    def __post_init__(self) -> None:
        check_ranges(self, "score")
        if self.episodes * self.ticks > MAX_DRIVE_TICKS:
            raise ConfigError(f"score: {self.episodes:,} episodes x {self.ticks:,} ticks is over "
                              f"the {MAX_DRIVE_TICKS:,} ticks one drive may take: give fewer")


@dataclass(frozen=True)
class Arm:
    """One way of running each of a study's recipes (``[arms.NAME]``)."""

    world: str = ""  # "" the recipe's; "sand-map": its SUMO scenario's sand map; "sand:MAP"
    start_from: str = ""  # another arm: train on from its brain, after it
    drive: str = ""  # another arm: no training, its brain driven and scored in this arm's env
    set: tuple[str, ...] = ()  # overrides for this arm's runs, after the study's

    @property
    def parent(self) -> str:
        return self.start_from or self.drive


@dataclass(frozen=True)
class Study:
    name: str
    recipes: tuple[str, ...]
    seeds: tuple[int, ...] = (0,)
    set: tuple[str, ...] = ()
    grid: dict[str, Any] = field(default_factory=dict)
    stop_when_known: bool = False
    criterion: Criterion = field(default_factory=Criterion)
    score: Score | None = None
    arms: dict[str, Arm] = field(default_factory=dict)

    def __post_init__(self) -> None:
        check_name(self.name, "study name")
        if not self.recipes:
            raise ConfigError(f"study {self.name!r}: recipes is empty: name at least one")
        if not self.seeds:
            raise ConfigError(f"study {self.name!r}: seeds is empty: list at least one")
        bad_seeds = [s for s in self.seeds if not 0 <= s <= MAX_SEED]
        if bad_seeds:
            raise ConfigError(f"study {self.name!r}: seeds {bad_seeds} out of range: each must "
                              f"be in [0, {MAX_SEED}]")
        if not isinstance(self.grid, dict):
            raise ConfigError(f"study {self.name!r}: [grid] must be a table of key = [values]")
        for key, values in self.grid.items():
            if not isinstance(values, list) or not values:
                raise ConfigError(f"study {self.name!r}: grid.{key} must be a non-empty list "
                                  f"of values, e.g. \"{key}\" = [1, 2]")
        self._check_arms()
        if self.run_count > MAX_STUDY_RUNS:
            raise ConfigError(f"study {self.name!r} has {self.run_count:,} runs (recipes x grid "
                              f"points x arms x seeds), over the {MAX_STUDY_RUNS:,} one study "
                              f"may hold: split it into smaller studies")

    @property
    def run_count(self) -> int:
        """How many runs the study holds, counted without planning them."""
        count = len(self.recipes) * max(len(self.arms), 1) * len(self.seeds)
        for values in self.grid.values():
            count *= len(values)
        return count

    def _check_arms(self) -> None:
        for name, arm in self.arms.items():
            where = f"study {self.name!r}: arms.{name}"
            if not re.fullmatch(r"[\w-]+", name):
                raise ConfigError(f"{where}: an arm's name is part of its runs' folder names: "
                                  f"use letters, digits, _ and - only")
            if (arm.world not in ("", SCENARIO_SAND_MAP)
                    and not arm.world.startswith(SAND_WORLD_PREFIX)):
                raise ConfigError(f"{where}.world = {arm.world!r}: give \"{SCENARIO_SAND_MAP}\" "
                                  f"(the recipe's world as a sand map), \"{SAND_WORLD_PREFIX}MAP\" "
                                  f"or leave it out (the recipe's own world)")
            if arm.start_from and arm.drive:
                raise ConfigError(f"{where}: give start_from (train on from a brain) or drive "
                                  f"(only drive it), not both")
            if arm.parent and arm.parent not in self.arms:
                raise ConfigError(f"{where}: no arm {arm.parent!r} to start from or drive: the "
                                  f"arms are {', '.join(self.arms)}")
            if arm.parent and self.arms[arm.parent].drive:
                raise ConfigError(f"{where}: arm {arm.parent!r} only drives, it makes no brain: "
                                  f"name an arm that trains")
            if arm.drive and self.score is None:
                raise ConfigError(f"{where} only drives a brain: add [score] (episodes, ticks) "
                                  f"to say how")
        for name in self.arms:  # no loops: every chain of parents ends in an arm from scratch
            seen = [name]
            while self.arms[seen[-1]].parent:
                seen.append(self.arms[seen[-1]].parent)
                if seen[-1] in seen[:-1]:
                    raise ConfigError(f"study {self.name!r}: the arms start from each other in "
                                      f"a loop: {' -> '.join(seen)}")


@dataclass(frozen=True)
class RunTask:
    """One run of a study: what a worker needs, all picklable."""

    study: str
    group: str
    recipe: str
    seed: int
    overrides: tuple[str, ...]
    run_name: str
    stop_when_known: bool
    criterion: Criterion
    cpus: int = 1  # the processes it keeps busy: its local collector workers
    arm: str = ""
    world: str = ""  # the arm's world (Arm.world)
    parent: str = ""  # the run whose brain this one starts from or drives
    drive_only: bool = False  # drive the parent's brain, no training
    score: Score | None = None


def resolve_study_path(spec: str | Path) -> Path:
    """A path, or the name of a study in ``train/studies/``."""
    path = Path(spec)
    if path.is_file():
        return path
    candidate = STUDY_DIR / f"{Path(spec).stem}.toml"
    if candidate.is_file():
        return candidate
    known = sorted(p.stem for p in STUDY_DIR.glob("*.toml")) if STUDY_DIR.is_dir() else []
    raise ConfigError(f"study {str(spec)!r} not found: give a path to a .toml file or one of: "
                      f"{', '.join(known) or '(none in train/studies/)'}")


def load_study(spec: str | Path, overrides: list[str] = ()) -> Study:
    path = resolve_study_path(spec)
    data = apply_overrides(read_toml(path, "study"), list(overrides))
    if isinstance(data.get("grid"), dict):  # optim.lr = [...] unquoted is a nested table
        data["grid"] = _dotted(data["grid"])
    if "arms" in data:
        if not isinstance(data["arms"], dict) or not all(isinstance(t, dict)
                                                         for t in data["arms"].values()):
            raise ConfigError(f"{path.name}: arms must be tables, e.g. [arms.scratch]")
        data["arms"] = {name: from_dict(Arm, table, f"{path.name} arms.{name}")
                        for name, table in data["arms"].items()}
    return from_dict(Study, data, path.name)


def _dotted(table: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for key, value in table.items():
        if isinstance(value, dict):
            flat |= _dotted(value, f"{prefix}{key}.")
        else:
            flat[f"{prefix}{key}"] = value
    return flat


def _value_text(value: Any) -> str:
    return to_toml({"v": value}).split("=", 1)[1].strip()


def _name_part(value: Any) -> str:
    """A grid value as part of a run folder's name: a path by its file name, no separators."""
    text = _value_text(value).strip('"')
    return re.sub(r"[^\w.+-]+", "-", PurePath(text).name if "/" in text or "\\" in text
                  else text)


def plan(study: Study) -> list[RunTask]:
    """Every run of the study, each recipe, grid point and arm checked as a recipe first; a
    dependent run comes after its parent."""
    points = [dict(zip(study.grid, values, strict=True))
              for values in itertools.product(*study.grid.values())]
    tasks = []
    for recipe in study.recipes:
        stem = resolve_recipe_path(recipe).stem
        for point in points:
            grid_sets = [f"{key}={_value_text(value)}" for key, value in point.items()]
            suffix = "".join(f"_{key.split('.')[-1]}{_name_part(value)}"
                             for key, value in point.items())
            label = " ".join([stem, *grid_sets])
            for arm_name, arm in (study.arms or {"": Arm()}).items():
                part = f"_{arm_name}" if arm_name else ""
                # the recipe's name tells grid points and arms apart in compare's figure
                overrides = (*study.set, *grid_sets, *arm.set, f"name={stem}{suffix}{part}")
                checked = load_recipe(recipe, list(overrides))  # a bad key fails here
                check_runnable(checked)  # and what this machine cannot give
                collector = checked.collector
                cpus = collector.workers if collector.backend == "local" else 1
                for seed in study.seeds:
                    parent = f"{stem}{suffix}_{arm.parent}_s{seed}" if arm.parent else ""
                    tasks.append(RunTask(
                        study.name, label, recipe, seed, (*overrides, f"seed={seed}"),
                        f"{stem}{suffix}{part}_s{seed}", study.stop_when_known, study.criterion,
                        1 if arm.drive or arm.world else cpus, arm_name, arm.world, parent,
                        bool(arm.drive), study.score))
    if study.arms:  # seed by seed: a study stopped early has whole seeds, every arm in each
        tasks.sort(key=lambda t: t.seed)
    names = [t.run_name for t in tasks]
    if len(set(names)) != len(names):
        raise ConfigError(f"study {study.name!r}: two runs would share a folder name: list each "
                          f"recipe and seed once")
    return tasks

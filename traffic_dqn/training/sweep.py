"""Studies: many training runs from one file, on local worker processes or on a Ray cluster.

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

A *group* is one recipe at one grid point; its members are the seeds. Each run writes its
ordinary run folder ``runs/STUDY/RUN/`` plus ``result.json`` (the summary's row), and at the end
the study writes ``summary.csv``, ``summary.md`` (the learning table) and one ``compare`` figure
per recipe (``RECIPE.png``: its groups' curves, seeds as a band).

Runs execute in worker processes: a fresh process per run, locally (``jobs`` at once) or as Ray
tasks. Either way the worker trains in a temporary folder and sends the folder's files back as
bytes, which the driver writes, so Ray nodes need no shared disk and both ways give the same
files. A worker that dies (killed, out of memory) has its run retried; a run that raises is
recorded as failed with its error and the others go on; Ctrl-C stops the sweep, keeping every
finished run, and ``resume`` runs only the missing (or failed) ones.

Summary columns (``summary.csv``, one row per run):

=====================  =========================================================================
column                 meaning
=====================  =========================================================================
group                  the recipe and its grid point, e.g. ``task1_default optim.lr=0.0003``
recipe, seed, run      the recipe given, the seed, the run folder's name
status                 ``passed`` (passed ``passes_in_a_row`` evaluations in a row), ``not
                       passed``, or ``failed`` (the run raised: see ``error``)
passed_at              training ticks (all cars) when it passed; empty if it did not
train_seconds_to_pass  training wall seconds (evaluations excluded) when it passed
score_mark_at          ticks when the paper's score first reached ``score_mark`` (window full)
final_score            the paper's score at the run's end
ticks                  ticks trained (fewer than the budget when ``stop_when_known`` stopped it)
train_seconds          training wall seconds, evaluations excluded
total_seconds          the run's wall seconds, evaluations and pictures included
last_eval_goals        goals of the last evaluation; ``last_eval_off_road``: its share off road
error                  the exception of a failed run
=====================  =========================================================================
"""

from __future__ import annotations

import csv
import io
import itertools
import json
import re
import shutil
import signal
import statistics
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path, PurePath
from typing import Any

from traffic_dqn.config import ConfigError, from_dict, read_toml
from traffic_dqn.io import atomic_path, atomic_write_text
from traffic_dqn.training.recipe import RECIPE_DIR

STUDY_DIR = RECIPE_DIR / "studies"  # wherever the recipes are, their studies are beside
RESULT_FILE = "result.json"


@dataclass(frozen=True)
class Criterion:
    """When a run has learnt its task (the learning table's bar). A single evaluation passes
    by :attr:`~traffic_dqn.training.evaluate.EvalResult.passed` (goals and off-road share)."""

    passes_in_a_row: int = 3
    score_mark: float = 0.08

    def __post_init__(self) -> None:
        if self.passes_in_a_row < 1:
            raise ConfigError(f"criterion.passes_in_a_row must be at least 1, not "
                              f"{self.passes_in_a_row}")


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
class Study:
    name: str
    recipes: tuple[str, ...]
    seeds: tuple[int, ...] = (0,)
    set: tuple[str, ...] = ()
    grid: dict[str, Any] = field(default_factory=dict)
    stop_when_known: bool = False
    criterion: Criterion = field(default_factory=Criterion)

    def __post_init__(self) -> None:
        if not self.recipes:
            raise ConfigError(f"study {self.name!r}: recipes is empty: name at least one")
        if not self.seeds:
            raise ConfigError(f"study {self.name!r}: seeds is empty: list at least one")
        if not isinstance(self.grid, dict):
            raise ConfigError(f"study {self.name!r}: [grid] must be a table of key = [values]")
        for key, values in self.grid.items():
            if not isinstance(values, list) or not values:
                raise ConfigError(f"study {self.name!r}: grid.{key} must be a non-empty list "
                                  f"of values, e.g. \"{key}\" = [1, 2]")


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
    from traffic_dqn.training.recipe import apply_overrides

    path = resolve_study_path(spec)
    data = apply_overrides(read_toml(path, "study"), list(overrides))
    if isinstance(data.get("grid"), dict):  # optim.lr = [...] unquoted is a nested table
        data["grid"] = _dotted(data["grid"])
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
    from traffic_dqn.training.recipe import to_toml

    return to_toml({"v": value}).split("=", 1)[1].strip()


def _name_part(value: Any) -> str:
    """A grid value as part of a run folder's name: a path by its file name, no separators."""
    text = _value_text(value).strip('"')
    return re.sub(r"[^\w.+-]+", "-", PurePath(text).name if "/" in text or "\\" in text
                  else text)


def plan(study: Study) -> list[RunTask]:
    """Every run of the study, each recipe and grid point checked as a recipe first."""
    from traffic_dqn.training.recipe import load_recipe, resolve_recipe_path

    points = [dict(zip(study.grid, values, strict=True))
              for values in itertools.product(*study.grid.values())]
    tasks = []
    for recipe in study.recipes:
        stem = resolve_recipe_path(recipe).stem
        for point in points:
            grid_sets = [f"{key}={_value_text(value)}" for key, value in point.items()]
            suffix = "".join(f"_{key.split('.')[-1]}{_name_part(value)}"
                             for key, value in point.items())
            # the recipe's name tells grid points apart in compare's figure
            overrides = (*study.set, *grid_sets, f"name={stem}{suffix}")
            checked = load_recipe(recipe, list(overrides))  # a bad key fails here, not later
            collector = checked.collector
            cpus = collector.workers if collector.backend == "local" else 1
            label = " ".join([stem, *grid_sets])
            for seed in study.seeds:
                tasks.append(RunTask(study.name, label, recipe, seed, (*overrides, f"seed={seed}"),
                                     f"{stem}{suffix}_s{seed}", study.stop_when_known,
                                     study.criterion, cpus))
    names = [t.run_name for t in tasks]
    if len(set(names)) != len(names):
        raise ConfigError(f"study {study.name!r}: two runs would share a folder name: list each "
                          f"recipe and seed once")
    return tasks


# --- one run, in a worker process ---------------------------------------------------------------

def run_task(task: RunTask) -> dict[str, Any]:
    """Train one run in a temporary folder; return its summary row and its files as bytes.

    A run that raises returns a failed row with the error (the sweep goes on); only a dying
    worker loses the run, and the driver retries it.
    """
    import torch

    torch.set_num_threads(1)  # one core per run: the study's parallelism is across runs
    started = time.perf_counter()
    row: dict[str, Any] = {"group": task.group, "recipe": task.recipe, "seed": task.seed,
                           "run": task.run_name}
    with tempfile.TemporaryDirectory(prefix="traffic_dqn_sweep_") as tmp:
        run_dir = Path(tmp) / task.run_name
        try:
            row |= _train(task, run_dir)
        except Exception as err:  # recorded in the summary; the other runs go on
            row |= {"status": "failed", "error": f"{type(err).__name__}: {err}",
                    "traceback": traceback.format_exc()}
        row["total_seconds"] = time.perf_counter() - started
        files = ({p.relative_to(run_dir).as_posix(): p.read_bytes()
                  for p in sorted(run_dir.rglob("*")) if p.is_file()}
                 if run_dir.is_dir() else {})
    return {"row": row, "files": files}


def _train(task: RunTask, run_dir: Path) -> dict[str, Any]:
    from traffic_dqn.training.pictures import write_drive_picture
    from traffic_dqn.training.recipe import load_recipe
    from traffic_dqn.training.trainer import Learner

    recipe = load_recipe(task.recipe, list(task.overrides))
    criterion = task.criterion
    streak = PassStreak(criterion)
    score_at = None

    def on_eval(tick, result) -> bool:
        streak.see(tick, result, learner.progress.wall_seconds)
        return False

    learner = Learner(recipe, run_dir, on_eval=on_eval)
    try:
        while not learner.done:
            learner.step()
            window = learner.window
            if score_at is None and window.filled == window.size \
                    and window.score() >= criterion.score_mark:
                score_at = learner.progress.tick
            if task.stop_when_known and streak.passed_at is not None and score_at is not None:
                break
    finally:
        brain = learner.close()
    write_drive_picture(brain, run_dir / "drive.png")
    last, final = streak.last, learner.metrics.rows[-1]
    return {
        "status": "passed" if streak.passed_at is not None else "not passed",
        "passed_at": streak.passed_at,
        "train_seconds_to_pass": streak.seconds_to_pass,
        "score_mark_at": score_at,
        "final_score": final["reward/score"],
        "ticks": learner.progress.tick,
        "train_seconds": learner.progress.wall_seconds,
        "last_eval_goals": last.goals_reached if last else None,
        "last_eval_off_road": last.share_obstacle + last.share_border if last else None,
    }


def _worker_main(conn, task: RunTask) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the driver's to handle
    conn.send(run_task(task))
    conn.close()


# --- where runs execute ---------------------------------------------------------------------

Finished = tuple[RunTask, dict[str, Any]]


def run_local(tasks: list[RunTask], jobs: int, retries: int = 2) -> Iterator[Finished]:
    """Each run in a fresh process, ``jobs`` at once; yields runs as they finish. A process
    that dies without an answer has its run started again, up to ``retries`` times."""
    import multiprocessing as mp
    from multiprocessing.connection import wait

    context = mp.get_context("spawn")
    waiting = list(tasks)
    tries = {t.run_name: 0 for t in tasks}
    running: dict[Any, tuple[Any, Any, RunTask]] = {}  # sentinel -> (process, pipe, task)
    try:
        while waiting or running:
            while waiting and len(running) < jobs:
                task = waiting.pop(0)
                receiver, sender = context.Pipe(duplex=False)
                proc = context.Process(target=_worker_main, args=(sender, task),
                                       name=f"sweep:{task.run_name}")
                proc.start()
                sender.close()
                running[proc.sentinel] = (proc, receiver, task)
            ready = wait([*running, *(pipe for _, pipe, _ in running.values())])
            for sentinel, (proc, pipe, task) in list(running.items()):
                if pipe in ready or sentinel in ready:
                    answer = _receive(pipe)
                    if answer is None and proc.is_alive():
                        continue  # the pipe closed early; wait for the process
                    proc.join()
                    pipe.close()
                    del running[sentinel]
                    if answer is not None:
                        yield task, answer
                    elif tries[task.run_name] < retries:
                        tries[task.run_name] += 1
                        print(f"sweep: the worker of {task.run_name} died (exit code "
                              f"{proc.exitcode}); retrying it", file=sys.stderr, flush=True)
                        waiting.insert(0, task)
                    else:
                        yield task, _died(task, f"its worker died {retries + 1} times (last "
                                                f"exit code {proc.exitcode})")
    finally:
        for proc, pipe, _ in running.values():  # Ctrl-C or an error in the driver
            proc.kill()
            proc.join()
            pipe.close()


def _receive(pipe) -> dict[str, Any] | None:
    try:
        return pipe.recv() if pipe.poll() else None
    except (EOFError, OSError):
        return None


def _died(task: RunTask, why: str) -> dict[str, Any]:
    return {"row": {"group": task.group, "recipe": task.recipe, "seed": task.seed,
                    "run": task.run_name, "status": "failed", "error": why}, "files": {}}


def run_ray(tasks: list[RunTask], address: str | None, jobs: int,
            retries: int = 2) -> Iterator[Finished]:
    """Each run a Ray task in a fresh worker process (``max_calls=1``: libsumo allows one
    simulation per process); Ray retries a task whose worker dies. With no ``address`` a local
    Ray with ``jobs`` CPUs is started (and stopped at the end); else the cluster there is used
    (its nodes need traffic_dqn installed, no shared disk)."""
    from traffic_dqn.training.distributed import import_ray

    ray = import_ray()
    started_here = not ray.is_initialized()
    if started_here:
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(address="local", num_cpus=jobs, include_dashboard=False,
                     log_to_driver=False)
    remote = ray.remote(max_calls=1, max_retries=retries)(run_task)
    # a run reserves the CPUs of its collector workers, never more than the cluster has
    most = max(1, int(ray.cluster_resources().get("CPU", 1)))
    pending = {remote.options(num_cpus=min(task.cpus, most)).remote(task): task
               for task in tasks}
    try:
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                task = pending.pop(ref)
                try:
                    answer = ray.get(ref)
                except ray.exceptions.RayError as err:  # died more than `retries` times
                    answer = _died(task, f"{type(err).__name__}: {str(err).splitlines()[0]}")
                yield task, answer
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)
        if started_here:
            ray.shutdown()


# --- the driver ------------------------------------------------------------------------------

def run_dir_of(out: Path, task: RunTask) -> Path:
    return out / task.run_name


def finished_row(run_dir: Path) -> dict[str, Any] | None:
    """The summary row of a run that finished (passed or not), else None (missing or failed)."""
    try:
        row = json.loads((run_dir / RESULT_FILE).read_text())
    except (OSError, ValueError):
        return None
    return row if row.get("status") != "failed" else None


def store(out: Path, task: RunTask, answer: dict[str, Any]) -> dict[str, Any]:
    """Write a finished run's files under ``out`` (each atomically, ``result.json`` last)."""
    run_dir = run_dir_of(out, task)
    if run_dir.exists():
        shutil.rmtree(run_dir)  # a failed or interrupted earlier attempt
    for name, data in answer["files"].items():
        with atomic_path(run_dir / name) as tmp:
            tmp.write_bytes(data)
    row = answer["row"]
    atomic_write_text(run_dir / RESULT_FILE, json.dumps(row, indent=1) + "\n")
    return row


def sweep(study: Study, out: Path, jobs: int = 2, ray_address: str | None = None,
          use_ray: bool = False, resume: bool = False,
          report: Callable[[dict[str, Any]], None] | None = None) -> dict[str, Any]:
    """Run the study into ``out``; returns ``{"rows", "summary", "figures", "interrupted"}``.

    Ctrl-C stops the runs in flight; every finished run is kept and the summary covers them.
    """
    if jobs < 1:
        raise ConfigError(f"--jobs must be at least 1, not {jobs}")
    if use_ray:
        from traffic_dqn.training.distributed import import_ray

        import_ray()  # before any run: a missing extra is one clear error
    tasks = plan(study)
    out.mkdir(parents=True, exist_ok=True)
    rows: dict[str, dict[str, Any]] = {}
    if resume:
        for task in tasks:
            row = finished_row(run_dir_of(out, task))
            if row is not None:
                rows[task.run_name] = row
    elif any(finished_row(run_dir_of(out, t)) for t in tasks):
        raise ConfigError(f"{out} already holds runs of this study: run only what is missing "
                          f"with --resume, or move the folder away")
    missing = [t for t in tasks if t.run_name not in rows]
    results = run_ray(missing, ray_address, jobs) if use_ray else run_local(missing, jobs)
    interrupted = False
    try:
        for task, answer in results:
            rows[task.run_name] = store(out, task, answer)
            if report is not None:
                report(rows[task.run_name])
    except KeyboardInterrupt:
        interrupted = True
    finally:
        results.close()
    ordered = [rows[t.run_name] for t in tasks if t.run_name in rows]
    summary = write_summary(ordered, out, study)
    figures = write_figures(tasks, rows, out)
    return {"rows": ordered, "summary": summary, "figures": figures,
            "interrupted": interrupted, "missing": len(tasks) - len(ordered)}


# --- the summary -----------------------------------------------------------------------------

SUMMARY_COLUMNS = ("group", "recipe", "seed", "run", "status", "passed_at",
                   "train_seconds_to_pass", "score_mark_at", "final_score", "ticks",
                   "train_seconds", "total_seconds", "last_eval_goals", "last_eval_off_road",
                   "error")


def _median_of(values: list, runs: int, fmt: str) -> str:
    done = [v for v in values if v is not None]
    if not done:
        return f"- (0/{runs})"
    return f"{format(statistics.median(done), fmt)} ({len(done)}/{runs})"


def table_rows(rows: list[dict[str, Any]], criterion: Criterion) -> list[dict[str, str]]:
    """One line per group, the README's learning table: medians over its seeds with how many
    runs got there, means of the final score and of the training speed."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault(row["group"], []).append(row)
    lines = []
    for group, members in groups.items():
        ok = [r for r in members if r["status"] != "failed"]
        n = len(members)
        speed = [r["ticks"] / max(r["train_seconds"], 1e-9) for r in ok]
        lines.append({
            "group": group,
            f"passes {criterion.passes_in_a_row} evaluations in a row at (runs)":
                _median_of([r.get("passed_at") for r in ok], n, ",.0f"),
            "training seconds to pass (runs)":
                _median_of([r.get("train_seconds_to_pass") for r in ok], n, ",.1f"),
            f"score first {criterion.score_mark} at (runs)":
                _median_of([r.get("score_mark_at") for r in ok], n, ",.0f"),
            "final score (mean)":
                f"{statistics.mean(r['final_score'] for r in ok):+.3f}" if ok else "-",
            "training ticks/s": f"{statistics.mean(speed):,.0f}" if ok else "-",
            "total seconds": f"{sum(r.get('total_seconds') or 0 for r in members):,.0f}",
            "failed": str(n - len(ok)),
        })
    return lines


def format_table(rows: list[dict[str, Any]], study: Study) -> str:
    """The table as Markdown, with what its columns mean and the failed runs' errors."""
    lines = table_rows(rows, study.criterion)
    head = list(lines[0]) if lines else ["group"]
    text = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 1)]
    text += ["| " + " | ".join(line.values()) + " |" for line in lines]
    text.append(
        "\nTicks are summed over all cars; medians over seeds (runs that got there / runs). "
        "Training seconds and ticks/s exclude evaluations; total seconds: the wall time of all "
        "the group's runs, evaluations included. A score: the mean of the last 1,000 rewards, "
        "counted once the window is full.")
    text += [f"\nfailed: {r['run']}: {r['error']}" for r in rows if r["status"] == "failed"]
    return "\n".join(text)


def run_line(row: dict[str, Any]) -> str:
    """One finished run in a line, as the sweep reports it when it comes in."""
    if row["status"] == "failed":
        return f"  {row['run']}: failed: {row['error']}"
    last = ("no evaluation" if row.get("last_eval_goals") is None else
            f"{row['last_eval_goals']} goals, {row['last_eval_off_road']:.1%} off the road")
    return (f"  {row['run']}: {row['status']}  pass@ {row['passed_at']}  score@ "
            f"{row['score_mark_at']}  final {row['final_score']:+.3f}  "
            f"{row['ticks'] / max(row['train_seconds'], 1e-9):,.0f} ticks/s  "
            f"last evaluation: {last}")


def write_summary(rows: list[dict[str, Any]], out: Path, study: Study) -> Path:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=SUMMARY_COLUMNS, extrasaction="ignore",
                            lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: ("" if row.get(k) is None else row[k]) for k in SUMMARY_COLUMNS})
    path = out / "summary.csv"
    atomic_write_text(path, buffer.getvalue())
    atomic_write_text(out / "summary.md", format_table(rows, study) + "\n")
    return path


def write_figures(tasks: list[RunTask], rows: dict[str, dict[str, Any]], out: Path) -> list[Path]:
    """One ``compare`` figure per recipe: its grid points' curves, each a band over seeds."""
    from traffic_dqn.training.compare import compare_runs

    figures = []
    for recipe in dict.fromkeys(t.recipe for t in tasks):
        runs = [run_dir_of(out, t) for t in tasks
                if t.recipe == recipe and rows.get(t.run_name, {}).get("status") not in
                (None, "failed")]
        if runs:
            figures.append(compare_runs(runs, out / f"{Path(recipe).stem}.png")[0])
    return figures

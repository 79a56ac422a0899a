"""Studies: many training runs from one file, on local worker processes or on a Ray cluster.

The study file and its plan of runs are :mod:`traffic_dqn.studies.study`'s; this module runs
them.

Runs execute in worker processes: a fresh process per run, locally (``jobs`` at once) or as Ray
tasks. Either way the worker trains in a temporary folder and sends the folder's files back as
bytes, which the driver writes, so Ray nodes need no shared disk and both ways give the same
files. A worker that dies (killed, out of memory) has its run retried; a run that raises is
recorded as failed with its error and the others go on; Ctrl-C stops the sweep, keeping every
finished run, and ``resume`` runs only the missing (or failed) ones. The driver holds the study
folder's lock (:class:`~traffic_dqn.training.run_folder.StudyFolder`: a second sweep into it is
refused), its workers end when it dies (``kill -9`` included), a study holds at most
:data:`~traffic_dqn.studies.study.MAX_STUDY_RUNS` runs, and every run's recipe (seed
included) is checked, with the memory it asks for, before any worker starts.

Summary columns (``summary.csv``, one row per run):

=====================  =========================================================================
column                 meaning
=====================  =========================================================================
group                  the recipe and its grid point, e.g. ``task1_default optim.lr=0.0003``
arm                    the arm (empty in a study without arms)
env                    where it trained and is scored (``sumo:grid``, ``sand:grid_sand.png``)
recipe, seed, run      the recipe given, the seed, the run folder's name
status                 ``passed`` (passed ``passes_in_a_row`` evaluations in a row), ``not
                       passed``, ``driven`` (an arm that only drives), ``failed`` (the run
                       raised: see ``error``) or ``missing`` (not run: the sweep was stopped)
passed_at              training ticks (all cars) when it passed; empty if it did not
train_seconds_to_pass  training wall seconds (evaluations excluded) when it passed
score_mark_at          ticks when the paper's score first reached ``score_mark`` (window full)
final_score            the paper's score at the run's end
ticks                  ticks trained (fewer than the budget when ``stop_when_known`` stopped it)
train_seconds          training wall seconds, evaluations excluded
total_seconds          the run's wall seconds, evaluations and pictures included
last_eval_goals        goals of the last evaluation; ``last_eval_off_road``: its share off road
greedy_score           with ``[score]``: the brain's mean reward per tick, greedy, learning off
greedy_goals_per_1k    goals reached per 1,000 of those ticks; ``greedy_collisions_per_1k``:
                       distinct contacts with other vehicles (0 where the env has none);
                       ``greedy_ticks``: ticks driven, all episodes
greedy_metres_per_1k   distance driven per 1,000 of those ticks (metres; cells on the sand map);
                       ``greedy_mean_speed``: that distance per simulated second (m/s)
error                  the exception of a failed run
=====================  =========================================================================
"""


from __future__ import annotations

import csv
import dataclasses
import io
import json
import os
import re
import shutil
import signal
import socket
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from traffic_dqn.backends import get_backend, parse_env_table, short_label
from traffic_dqn.config import (
    ConfigError,
)
from traffic_dqn.io import atomic_path, atomic_write_text
from traffic_dqn.studies.recipes import (
    arm_world_recipe,
    transfer_recipe,
)
from traffic_dqn.studies.statistics import format_table
from traffic_dqn.studies.study import PassStreak, RunTask, Study, plan
from traffic_dqn.training.recipe import (
    load_recipe,
    to_toml,
)
from traffic_dqn.training.run_folder import StudyFolder

RESULT_FILE = "result.json"


# --- one run, in a worker process ---------------------------------------------------------------

def run_task(task: RunTask, parent_brain: bytes | None = None) -> dict[str, Any]:
    """Train (or, for an arm that only drives, drive) one run in a temporary folder; return its
    summary row and its files as bytes. ``parent_brain``: the ``brain.pt`` of the run it
    starts from or drives.

    A run that raises returns a failed row with the error (the sweep goes on); only a dying
    worker loses the run, and the driver retries it.
    """
    import torch

    torch.set_num_threads(1)  # one core per run: the study's parallelism is across runs
    started = time.perf_counter()
    row: dict[str, Any] = {"group": task.group, "arm": task.arm, "recipe": task.recipe,
                           "seed": task.seed, "run": task.run_name}
    with tempfile.TemporaryDirectory(prefix="traffic_dqn_sweep_") as tmp:
        run_dir = Path(tmp) / task.run_name
        parent = None
        if parent_brain is not None:
            parent = Path(tmp) / "parent" / "brain.pt"
            parent.parent.mkdir()
            parent.write_bytes(parent_brain)
        try:
            row |= _drive(task, run_dir, parent) if task.drive_only else _train(task, run_dir,
                                                                                  parent)
        except Exception as err:  # recorded in the summary; the other runs go on
            row |= {"status": "failed", "error": f"{type(err).__name__}: {err}",
                    "traceback": traceback.format_exc()}
        row["total_seconds"] = time.perf_counter() - started
        files = ({p.relative_to(run_dir).as_posix(): p.read_bytes()
                  for p in sorted(run_dir.rglob("*")) if p.is_file()}
                 if run_dir.is_dir() else {})
    return {"row": row, "files": files}


def _recipe(task: RunTask, run_dir: Path, parent: Path | None):
    """The run's recipe: the study's with the arm's world; one that starts from or drives a
    brain from another backend steers by the input that brain learnt from."""
    from traffic_dqn.training.brain import load_brain

    recipe = arm_world_recipe(load_recipe(task.recipe, list(task.overrides)), task.world,
                              run_dir)
    if parent is None or task.world:  # a sand world: no heading to choose
        return recipe
    spec = parse_env_table(recipe.env)
    target = f"{spec.backend}:{recipe.env[get_backend(spec.backend).world_key]}"
    return dataclasses.replace(transfer_recipe(load_brain(parent), target, task.recipe,
                                               list(task.overrides)), name=recipe.name)


def _scored(task: RunTask, brain: Path, recipe, fresh: bool = True) -> dict[str, Any]:
    """The study's ``[score]`` of a brain in ``recipe``'s env (nothing without one); in a fresh
    process unless ``fresh`` is False (this process has run no simulation)."""
    if task.score is None:
        return {}
    from traffic_dqn.studies.transfer import evaluate_fresh, evaluate_run

    result = (evaluate_fresh if fresh else evaluate_run)(
        brain, recipe, ticks=task.score.ticks, episodes=task.score.episodes, seed=task.seed)
    per_1k = 1000 / max(result.ticks, 1)
    return {"greedy_score": result.mean_reward, "greedy_ticks": result.ticks,
            "greedy_goals_per_1k": result.goals_reached * per_1k,
            "greedy_collisions_per_1k": result.collisions * per_1k,
            "greedy_metres_per_1k": result.distance_driven * per_1k,
            "greedy_mean_speed": result.mean_speed}


def _drive(task: RunTask, run_dir: Path, parent: Path | None) -> dict[str, Any]:
    """An arm that only drives: the parent's brain scored in this arm's env."""
    if parent is None:
        raise ConfigError(f"{task.run_name} drives the brain of {task.parent}, which was not "
                          f"sent with it")
    recipe = _recipe(task, run_dir, parent)
    run_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(run_dir / "config.toml", to_toml(recipe.to_dict()))
    return {"status": "driven", "env": _env_label(recipe), "ticks": 0, "train_seconds": 0.0,
            **_scored(task, parent, recipe, fresh=False)}


def _env_label(recipe) -> str:
    return short_label(parse_env_table(recipe.env).label)


def _train(task: RunTask, run_dir: Path, parent: Path | None = None) -> dict[str, Any]:
    from traffic_dqn.studies.transfer import origin_of
    from traffic_dqn.training.brain import load_brain
    from traffic_dqn.training.pictures import write_drive_picture
    from traffic_dqn.training.trainer import Learner

    recipe = _recipe(task, run_dir, parent)
    criterion = task.criterion
    streak = PassStreak(criterion)
    score_at = None

    def on_eval(tick, result) -> bool:
        streak.see(tick, result, learner.progress.wall_seconds)
        return False

    origin = None if parent is None else origin_of(load_brain(parent),
                                                   f"{task.study}/{task.parent}")
    learner = Learner(recipe, run_dir, on_eval=on_eval, origin=origin, init_brain=parent)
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
        **_scored(task, brain, recipe),
        "env": _env_label(recipe),
        "score_window": recipe.logger.score_window,
        # the training score over ticks, for the arms' table (plateau, ticks to a score)
        "curve": [[int(r["tick"]), r["reward/score"]] for r in learner.metrics.rows],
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


def _worker_main(conn, task: RunTask, parent_brain: bytes | None, driver: int) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the driver's to handle
    _end_with_driver(driver)
    conn.send(run_task(task, parent_brain))
    conn.close()


def _end_with_driver(driver: int) -> None:
    """End this worker when the driver process ``driver`` dies (``kill -9`` included): the
    kernel sends SIGTERM on the parent's death (Linux), which exits through the ``finally``
    blocks, so the run's temporary folder and its collector go too."""
    def leave(signum, frame):
        raise SystemExit(128 + signum)

    signal.signal(signal.SIGTERM, leave)
    if sys.platform.startswith("linux"):
        import ctypes

        pr_set_pdeathsig = 1
        ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, signal.SIGTERM)
    if os.getppid() != driver:  # the driver died before the signal was asked for
        raise SystemExit(143)


# --- where runs execute ---------------------------------------------------------------------

Finished = tuple[RunTask, dict[str, Any]]


class Schedule:
    """Which runs may start, in order: a dependent run waits until its parent's brain is in.
    ``brains``: the brains of runs finished before (``--resume``), by run name."""

    def __init__(self, tasks: list[RunTask], brains: dict[str, bytes]) -> None:
        self.waiting = list(tasks)
        self.brains = dict(brains)

    def take(self) -> tuple[RunTask, bytes | None] | None:
        """The first waiting run that may start, with its parent's brain; None if none may."""
        for i, task in enumerate(self.waiting):
            if not task.parent or task.parent in self.brains:
                del self.waiting[i]
                return task, self.brains.get(task.parent)
        return None

    def put_back(self, task: RunTask) -> None:
        self.waiting.insert(0, task)

    def finished(self, task: RunTask, answer: dict[str, Any]) -> list[Finished]:
        """Record a finished run; the runs that depended on it when it made no brain, failed."""
        brain = answer["files"].get("brain.pt")
        if brain is not None and answer["row"].get("status") != "failed":
            self.brains[task.run_name] = brain
            return []
        orphans = [t for t in self.waiting if t.parent == task.run_name]
        self.waiting = [t for t in self.waiting if t.parent != task.run_name]
        out = []
        for orphan in orphans:
            answer = _died(orphan, f"the run it starts from, {task.run_name}, failed")
            out += [(orphan, answer), *self.finished(orphan, answer)]
        return out


def run_local(tasks: list[RunTask], jobs: int, brains: dict[str, bytes] | None = None,
              retries: int = 2) -> Iterator[Finished]:
    """Each run in a fresh process, ``jobs`` at once, a dependent run once its parent is in;
    yields runs as they finish. A process that dies without an answer has its run started
    again, up to ``retries`` times."""
    import multiprocessing as mp
    from multiprocessing.connection import wait

    context = mp.get_context("spawn")
    schedule = Schedule(tasks, brains or {})
    tries = {t.run_name: 0 for t in tasks}
    running: dict[Any, tuple[Any, Any, RunTask]] = {}  # sentinel -> (process, pipe, task)
    try:
        while schedule.waiting or running:
            while len(running) < jobs and (ready := schedule.take()) is not None:
                task, parent_brain = ready
                receiver, sender = context.Pipe(duplex=False)
                proc = context.Process(target=_worker_main,
                                       args=(sender, task, parent_brain, os.getpid()),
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
                    if answer is None and tries[task.run_name] < retries:
                        tries[task.run_name] += 1
                        print(f"sweep: the worker of {task.run_name} died (exit code "
                              f"{proc.exitcode}); retrying it", file=sys.stderr, flush=True)
                        schedule.put_back(task)
                        continue
                    if answer is None:
                        answer = _died(task, f"its worker died {retries + 1} times (last "
                                             f"exit code {proc.exitcode})")
                    yield task, answer
                    yield from schedule.finished(task, answer)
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
    return {"row": {"group": task.group, "arm": task.arm, "recipe": task.recipe,
                    "seed": task.seed, "run": task.run_name, "status": "failed", "error": why},
            "files": {}}


def run_ray(tasks: list[RunTask], address: str | None, jobs: int,
            brains: dict[str, bytes] | None = None, retries: int = 2) -> Iterator[Finished]:
    """Each run a Ray task in a fresh worker process (``max_calls=1``: libsumo allows one
    simulation per process); Ray retries a task whose worker dies. With no ``address`` a local
    Ray with ``jobs`` CPUs is started (and stopped at the end); else the cluster there is used
    (its nodes need traffic_dqn installed, no shared disk). A dependent run is submitted once
    its parent's answer is back, with the parent's brain from the driver."""
    from traffic_dqn.training.distributed import import_ray

    ray = import_ray()
    started_here = not ray.is_initialized()
    if started_here:
        if address:
            try:
                ray.init(address=address, log_to_driver=False)
            except Exception as err:  # ConnectionError, RuntimeError, ValueError: all unreached
                why = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
                raise ConfigError(f"--ray {address}: no Ray cluster could be reached there "
                                  f"({why}); check the address and that the cluster runs, or "
                                  f"give --ray alone for a local Ray") from None
        else:
            ray.init(address="local", num_cpus=jobs, include_dashboard=False,
                     log_to_driver=False)
    remote = ray.remote(max_calls=1, max_retries=retries)(run_task)
    # a run reserves the CPUs of its collector workers, never more than the cluster has
    most = max(1, int(ray.cluster_resources().get("CPU", 1)))
    schedule = Schedule(tasks, brains or {})
    pending: dict[Any, RunTask] = {}

    def submit_ready() -> None:
        while (ready := schedule.take()) is not None:
            task, parent_brain = ready
            ref = remote.options(num_cpus=min(task.cpus, most)).remote(task, parent_brain)
            pending[ref] = task

    try:
        submit_ready()
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                task = pending.pop(ref)
                try:
                    answer = ray.get(ref)
                except ray.exceptions.RayError as err:  # died more than `retries` times
                    answer = _died(task, f"{type(err).__name__}: {str(err).splitlines()[0]}")
                yield task, answer
                yield from schedule.finished(task, answer)
            submit_ready()
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)
        if started_here:
            ray.shutdown()


def check_ray_address(address: str, timeout: float = 5.0) -> None:
    """A ConfigError unless ``address`` reads as a Ray address, ``HOST:PORT`` (``ray://`` for
    Ray Client) or ``auto``, and a Ray head answers there within ``timeout`` seconds: a TCP
    connection, then the first frame of gRPC's HTTP/2 (a head's GCS and Ray Client both speak
    it; anything else there would keep Ray retrying for minutes)."""
    if address == "auto":
        return
    host, colon, port = address.removeprefix("ray://").rpartition(":")
    problem = ("it has no :PORT" if not colon else
               f"port {port!r} is not a number from 1 to 65535"
               if not (port.isdigit() and 1 <= int(port) <= 65535) else
               f"{host!r} is not a host name or IP address"
               if not re.fullmatch(r"[\w.\-]+|\[[0-9A-Fa-f:.]+\]", host) else None)
    if problem is not None:
        raise ConfigError(f"--ray {address!r} is not an address: {problem}; give HOST:PORT of "
                          f"the cluster's head (e.g. 10.0.0.5:6379), or --ray alone for a local "
                          f"Ray")
    try:
        connection = socket.create_connection((host.strip("[]"), int(port)), timeout=timeout)
    except OSError as err:
        why = f"no answer in {timeout:g} s" if isinstance(err, TimeoutError) else (
            err.strerror or str(err))
        raise ConfigError(f"--ray {address}: nothing answers at {host}:{port} ({why}): check "
                          f"the address and that the cluster's head runs (ray start --head), or "
                          f"give --ray alone for a local Ray") from None
    with connection:
        if not _speaks_grpc(connection, timeout):
            raise ConfigError(f"--ray {address}: something answers at {host}:{port}, but not a "
                              f"Ray head (no gRPC there): check the port (a head listens on 6379 "
                              f"unless started with --port; Ray Client is ray://HOST:10001)")


#: an HTTP/2 client's first bytes, the preface and an empty SETTINGS frame, to which a gRPC
#: server (a Ray head) answers with a SETTINGS frame of its own
HTTP2_HELLO = b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + bytes([0, 0, 0, 4, 0, 0, 0, 0, 0])
SETTINGS_FRAME = 4


def _speaks_grpc(connection: socket.socket, timeout: float) -> bool:
    """The peer answers HTTP/2's hello with a SETTINGS frame within ``timeout`` seconds."""
    connection.settimeout(timeout)
    try:
        connection.sendall(HTTP2_HELLO)
        header = b""
        while len(header) < 9:  # a frame's header: length (3), type (1), flags, stream id
            chunk = connection.recv(9 - len(header))
            if not chunk:
                return False
            header += chunk
    except OSError:
        return False
    return header[3] == SETTINGS_FRAME


# --- the driver ------------------------------------------------------------------------------

def run_dir_of(out: Path, task: RunTask) -> Path:
    return out / task.run_name


#: what a finished run's ``result.json`` holds: key -> (JSON types, needed for which statuses)
_NUMBER, _TEXT = (int, float), (str,)
_RESULT_FIELDS = {
    "group": (_TEXT, "all"), "arm": (_TEXT, ""), "recipe": (_TEXT, "all"),
    "seed": ((int,), "all"), "run": (_TEXT, "all"), "env": (_TEXT, ""),
    "ticks": (_NUMBER, "all"), "train_seconds": (_NUMBER, "all"),
    "final_score": (_NUMBER, "trained"), "total_seconds": (_NUMBER, ""),
    "passed_at": (_NUMBER, ""), "train_seconds_to_pass": (_NUMBER, ""),
    "score_mark_at": (_NUMBER, ""), "last_eval_goals": (_NUMBER, ""),
    "last_eval_off_road": (_NUMBER, ""), "score_window": (_NUMBER, ""),
    "greedy_score": (_NUMBER, ""), "greedy_goals_per_1k": (_NUMBER, ""),
    "greedy_collisions_per_1k": (_NUMBER, ""), "greedy_ticks": (_NUMBER, ""),
    "greedy_metres_per_1k": (_NUMBER, ""), "greedy_mean_speed": (_NUMBER, ""),
}
_FINISHED = ("passed", "not passed", "driven")


def _result_problem(row: Any, run_name: str) -> str | None:
    """What is wrong with a finished run's row as read from its ``result.json`` (None: fine)."""
    if not isinstance(row, dict):
        return f"it holds a JSON {type(row).__name__}, not an object of the run's results"
    if row.get("status") not in _FINISHED:
        return f"status is {row.get('status')!r}, not one of {', '.join(_FINISHED)}"
    trained = row["status"] != "driven"
    for key, (types, needed) in _RESULT_FIELDS.items():
        value = row.get(key)
        if value is None:
            if needed == "all" or (needed == "trained" and trained):
                return f"it has no {key}"
            continue
        if isinstance(value, bool) or not isinstance(value, types):
            kind = {_NUMBER: "a number", _TEXT: "a string"}.get(types, "an integer")
            return f"{key} is {json.dumps(value)[:40]}, not {kind}"
    if row["run"] != run_name:
        return f"run is {row['run']!r}, but the folder is that of {run_name!r}"
    curve = row.get("curve", [])
    if not (isinstance(curve, list) and all(
            isinstance(p, list) and len(p) == 2 and all(
                isinstance(v, _NUMBER) and not isinstance(v, bool) for v in p) for p in curve)):
        return "curve is not a list of [tick, score] pairs"
    return None


def finished_row(run_dir: Path) -> dict[str, Any] | None:
    """The summary row of a run that finished (passed or not), else None (missing, failed or
    cut off mid-write). A ``result.json`` that reads but holds no row of this run (edited by
    hand) is a ConfigError naming the file and what is wrong."""
    path = run_dir / RESULT_FILE
    try:
        row = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    if isinstance(row, dict) and row.get("status") == "failed":
        return None
    problem = _result_problem(row, run_dir.name)
    if problem is not None:
        raise ConfigError(f"{path}: {problem} (edited by hand?): fix it, or delete {run_dir} "
                          f"to run that run again")
    return row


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
    """Run the study into ``out``; returns ``{"rows", "summary", "figures", "interrupted",
    "missing", "missing_runs"}`` (how many runs, and which, did not finish).

    Ctrl-C stops the runs in flight; every finished run is kept, and the summary covers them and
    lists the missing ones.
    """
    if jobs < 1:
        raise ConfigError(f"--jobs must be at least 1, not {jobs}")
    if use_ray:
        from traffic_dqn.training.distributed import import_ray

        import_ray()  # before any run: a missing extra is one clear error
    if use_ray and ray_address:
        check_ray_address(ray_address)
    tasks = plan(study)
    with StudyFolder(out):  # one sweep per study folder; a failed start leaves none behind
        return _sweep(study, tasks, out, jobs, ray_address, use_ray, resume, report)


def _sweep(study: Study, tasks: list[RunTask], out: Path, jobs: int, ray_address: str | None,
           use_ray: bool, resume: bool,
           report: Callable[[dict[str, Any]], None] | None) -> dict[str, Any]:
    rows: dict[str, dict[str, Any]] = {}
    if resume:
        for task in tasks:
            row = finished_row(run_dir_of(out, task))
            if row is not None:
                rows[task.run_name] = row
    elif any(finished_row(run_dir_of(out, t)) for t in tasks):
        raise ConfigError(f"{out} already holds runs of this study: run only what is missing "
                          f"with --resume, or move the folder away")
    brains = {}
    for task in tasks:  # a dependent run still to do needs its finished parent's brain
        if task.run_name not in rows and task.parent in rows:
            try:
                brains[task.parent] = (out / task.parent / "brain.pt").read_bytes()
            except OSError:
                del rows[task.parent]  # its brain is gone: run the parent again
    missing = [t for t in tasks if t.run_name not in rows]
    results = (run_ray(missing, ray_address, jobs, brains) if use_ray
               else run_local(missing, jobs, brains))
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
    absent = [t.run_name for t in tasks if t.run_name not in rows]
    summary = write_summary(ordered, out, study, absent)
    figures = write_figures(tasks, rows, out)
    return {"rows": ordered, "summary": summary, "figures": figures,
            "interrupted": interrupted, "missing": len(absent), "missing_runs": absent}


# --- the summary -----------------------------------------------------------------------------

SUMMARY_COLUMNS = ("group", "arm", "env", "recipe", "seed", "run", "status", "passed_at",
                   "train_seconds_to_pass", "score_mark_at", "final_score", "ticks",
                   "train_seconds", "total_seconds", "last_eval_goals", "last_eval_off_road",
                   "greedy_score", "greedy_goals_per_1k", "greedy_collisions_per_1k",
                   "greedy_ticks", "greedy_metres_per_1k", "greedy_mean_speed", "error")


def run_line(row: dict[str, Any]) -> str:
    """One finished run in a line, as the sweep reports it when it comes in."""
    if row["status"] == "failed":
        return f"  {row['run']}: failed: {row['error']}"
    greedy = ("" if row.get("greedy_score") is None else
              f"  greedy: score {row['greedy_score']:+.3f}, {row['greedy_goals_per_1k']:.2f} "
              f"goals and {row['greedy_collisions_per_1k']:.2f} collisions / 1,000 ticks")
    if row["status"] == "driven":
        return f"  {row['run']}: driven{greedy}"
    last = ("no evaluation" if row.get("last_eval_goals") is None else
            f"{row['last_eval_goals']} goals, {row['last_eval_off_road']:.1%} off the road")
    return (f"  {row['run']}: {row['status']}  pass@ {row['passed_at']}  score@ "
            f"{row['score_mark_at']}  final {row['final_score']:+.3f}  "
            f"{row['ticks'] / max(row['train_seconds'], 1e-9):,.0f} ticks/s  "
            f"last evaluation: {last}{greedy}")


def write_summary(rows: list[dict[str, Any]], out: Path, study: Study,
                  missing: list[str] = ()) -> Path:
    """``summary.csv`` (a row per run; the runs not run as ``missing``) and ``summary.md``."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=SUMMARY_COLUMNS, extrasaction="ignore",
                            lineterminator="\n")
    writer.writeheader()
    for row in [*rows, *({"run": name, "status": "missing"} for name in missing)]:
        writer.writerow({k: ("" if row.get(k) is None else row[k]) for k in SUMMARY_COLUMNS})
    path = out / "summary.csv"
    atomic_write_text(path, buffer.getvalue())
    atomic_write_text(out / "summary.md", format_table(rows, study, missing) + "\n")
    return path


def write_figures(tasks: list[RunTask], rows: dict[str, dict[str, Any]], out: Path) -> list[Path]:
    """One ``compare`` figure per recipe: its grid points' (and arms') curves, each a band over
    seeds; arms that only drive have no curve."""
    from traffic_dqn.studies.compare import compare_runs

    figures = []
    for recipe in dict.fromkeys(t.recipe for t in tasks):
        runs = [run_dir_of(out, t) for t in tasks
                if t.recipe == recipe and not t.drive_only
                and rows.get(t.run_name, {}).get("status") not in (None, "failed")]
        if runs:
            figures.append(compare_runs(runs, out / f"{Path(recipe).stem}.png")[0])
    return figures

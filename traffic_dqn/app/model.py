"""The app's state without a window: the learner and the sand env it drives, the map being painted,
the brush, the score curve, the status line, and saving and loading brains and maps.

Everything goes through public doors: the learner's :attr:`~traffic_dqn.training.trainer.Learner.
driven_env`, the sand env's map editing (``paint``, ``clear_sand``, ``swap_map``) and the brain
module. Nothing here imports pygame.
"""

from __future__ import annotations

import contextlib
import copy
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from traffic_dqn.app import session
from traffic_dqn.app.saving import BackgroundSave
from traffic_dqn.backends import parse_env_table
from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env import BRUSH, BUILTIN_MAPS, MapError, builtin_map, save_map
from traffic_dqn.training.brain import BrainError, load
from traffic_dqn.training.recipe import Recipe
from traffic_dqn.training.run_folder import RunFolder, RunFolderInUse
from traffic_dqn.training.trainer import Learner

FAST_FRAME_SECONDS = 1 / 30  # "as fast as it goes": train this long, then draw a frame
BRUSH_SIZES = (2, 5, 10, 20, 30, 40, 60, 80)
CURVE_POINTS = 20_000  # then every other point is dropped and the sampling stride doubles


class ScoreCurve:
    """(tick, score) pairs for the live plot, at most :data:`CURVE_POINTS` of them."""

    def __init__(self, capacity: int = CURVE_POINTS) -> None:
        self.ticks = np.zeros(capacity, dtype=np.int64)
        self.scores = np.zeros(capacity, dtype=np.float64)
        self.n = 0
        self.stride = 1

    def add(self, tick: int, score: float) -> None:
        if self.n and tick - self.ticks[self.n - 1] < self.stride:
            return
        if self.n == len(self.ticks):  # full: keep every other point, sample half as often
            half = (self.n + 1) // 2
            self.ticks[:half] = self.ticks[: self.n : 2]
            self.scores[:half] = self.scores[: self.n : 2]
            self.n, self.stride = half, self.stride * 2
        self.ticks[self.n], self.scores[self.n] = tick, score
        self.n += 1

    def data(self) -> tuple[np.ndarray, np.ndarray]:
        return self.ticks[: self.n], self.scores[: self.n]


def read_brain(path: str | os.PathLike, recipe: Recipe,
               learner: Learner | None = None) -> dict[str, Any]:
    """The brain at ``path``, checked against the recipe's hidden layers and the input and
    output sizes of the env it drives (the ``learner``'s, or the recipe's before the learner
    exists): the app's one door to reading a brain file."""
    if learner is None:
        spec = parse_env_table(recipe.env)
        sizes = *spec.sizes(), spec.label
    else:
        sizes = learner.n_inputs, learner.n_actions, learner.spec.label
    _, brain = load(path, *sizes, hidden=recipe.agent.hidden)
    return brain


class AppModel:
    """The interactive sand map's state: a car learning live through the training stack.

    ``recipe`` (a name in ``train/`` or a file) with ``map_spec`` (a built-in map or any file
    ``load_map`` reads, at its own size) and ``overrides``; see :func:`session.app_recipe` for what
    the app changes. ``brain`` starts from a saved brain. ``run_dir`` receives the run; it must not
    hold a run yet, and the app holds its lock (:class:`~traffic_dqn.training.run_folder.
    RunFolder`) until :meth:`close`. Save and load use ``save_dir/brain.pt`` and
    ``save_dir/map.png``; a save takes the save folder's lock while it writes.
    """

    def __init__(
        self,
        recipe: str | os.PathLike = session.DEFAULT_RECIPE,
        map_spec: str | None = None,
        brain: str | os.PathLike | None = None,
        save_dir: str | os.PathLike = Path("runs") / "app-saved",
        run_dir: str | os.PathLike = Path("runs") / "app",
        overrides: list[str] = (),
        fast: bool = False,
    ) -> None:
        recipe_obj, sand = session.app_recipe(recipe, map_spec, overrides)
        if brain is not None:  # a bad brain fails before the run folder is made
            read_brain(brain, recipe_obj)
        # locked as a training run locks its folder, until close(): no run can write it meanwhile
        self._run_folder = RunFolder(run_dir).__enter__()
        try:
            self.learner = Learner(recipe_obj, run_dir)
        except BaseException as err:
            self._run_folder.__exit__(type(err), err, err.__traceback__)
            raise
        self.env = self.learner.driven_env
        self.save_dir = Path(save_dir)
        self.run_dir = Path(run_dir)
        self.map_name = str(map_spec if map_spec is not None else recipe_obj.env["map"])
        self.fast = fast
        self.frame_seconds = FAST_FRAME_SECONDS  # how long a fast frame learns
        self.paused = False
        self.brush = BRUSH
        self.curve = ScoreCurve()
        self.status: tuple[str, bool] = (
            "left-drag paints sand, right-drag erases: the car learns around it", False)
        self.rate = 0.0  # ticks per second, smoothed
        self._rate_mark = (time.perf_counter(), self.learner.progress.tick)
        self._saver = BackgroundSave()
        try:
            self.env.swap_map(sand)
            if brain is not None:
                self._apply_brain(Path(brain))
                self.say(f"started from {brain}")
        except BaseException as err:
            self.learner.collector.shutdown()
            self._run_folder.__exit__(type(err), err, err.__traceback__)
            raise

    def say(self, text: str, error: bool = False) -> None:
        """Show ``text`` on the status line and print it (errors to stderr)."""
        self.status = (text, error)
        print(f"traffic-dqn app: {text}", file=sys.stderr if error else sys.stdout, flush=True)

    # --- the map -----------------------------------------------------------------------------
    def paint(self, points: list[tuple[float, float]], value: int) -> None:
        """Stamp the brush along ``points`` (map cells): 1 paints sand, 0 erases."""
        self.env.paint(points, self.brush, value)

    def clear(self) -> None:
        self.env.clear_sand()
        self.say("cleared the sand")

    def choose_map(self, name: str) -> None:
        try:
            self.env.swap_map(builtin_map(name))
        except (MapError, ConfigError) as err:
            self.say(f"cannot use map {name}: {err}", error=True)
            return
        self.map_name = name
        self.say(f"map {name}")

    def next_map(self) -> None:
        names = BUILTIN_MAPS
        now = names.index(self.map_name) if self.map_name in names else -1
        self.choose_map(names[(now + 1) % len(names)])

    def short_map_name(self) -> str:
        name = Path(self.map_name).name if self.map_name not in BUILTIN_MAPS else self.map_name
        return name if len(name) <= 9 else name[:8] + "~"

    def set_brush(self, step: int) -> None:
        sizes = BRUSH_SIZES
        now = min(range(len(sizes)), key=lambda i: abs(sizes[i] - self.brush))
        self.brush = sizes[min(max(now + step, 0), len(sizes) - 1)]
        self.say(f"brush {self.brush} x {self.brush}")

    def toggle_pause(self) -> None:
        self.paused = not self.paused
        self.say("paused (painting still works)" if self.paused else "learning")

    def toggle_speed(self) -> None:
        self.fast = not self.fast
        self.say("speed: as fast as it goes" if self.fast else "speed: real time, 60 ticks/s")

    # --- learning ----------------------------------------------------------------------------
    def tick(self, limit: int | None = None) -> int:
        """Learn: one tick in real time, or as many as fit in :attr:`frame_seconds` (at most
        ``limit``); none while paused. The sensors see the painting from the first tick on."""
        self._poll_save()
        if self.paused or (limit is not None and limit <= 0):
            return 0
        started, steps = time.perf_counter(), 0
        learner = self.learner
        while True:
            learner.step()
            steps += 1
            self.curve.add(learner.progress.tick, learner.window.score())
            if not self.fast or (limit is not None and steps >= limit):
                break
            if time.perf_counter() - started >= self.frame_seconds:
                break
        now = time.perf_counter()
        then, tick = self._rate_mark
        if now - then >= 0.5:
            fresh = (learner.progress.tick - tick) / (now - then)
            self._rate_mark = (now, learner.progress.tick)
            self.rate = fresh if self.rate == 0 else 0.5 * (self.rate + fresh)
        return steps

    # --- save and load -----------------------------------------------------------------------
    def save(self, wait: bool = False) -> bool:
        """Write ``brain.pt`` and ``map.png`` into the save folder, off the UI thread.

        The brain and the map are copied first, so training goes on while the files are
        written; both writes are atomic. ``wait`` blocks until they are done.
        """
        self._poll_save()
        if self._saver.busy:
            self.say("still saving the last save; try again in a moment")
            return False
        brain = copy.deepcopy(self.learner.brain())
        sand = self.env.sand.copy()
        folder, tick = self.save_dir, self.learner.progress.tick
        # the save folder is locked while the save writes it, as a training run locks its own;
        # this session's run folder is locked already
        own = folder.resolve() == self.run_dir.resolve()

        def write() -> str:
            try:
                with contextlib.nullcontext() if own else RunFolder(folder):
                    brain_path, map_path = session.write_save(folder, brain, sand)
            except RunFolderInUse:
                raise RunFolderInUse(
                    f"{folder} is in use by a traffic-dqn run (it holds the folder's lock): "
                    "save when that run has ended, or into another folder (--save-dir)") from None
            return f"saved {brain_path} and {map_path} (tick {tick:,})"

        self._saver.start(write)
        self.status = (f"saving to {folder} ...", False)
        if wait:
            self.wait_for_save()
        return True

    def wait_for_save(self) -> None:
        self._report(self._saver.wait())

    def _poll_save(self) -> None:
        self._report(self._saver.poll())

    def _report(self, outcome: tuple[str, bool] | None) -> None:
        if outcome is not None:
            self.say(*outcome)

    def load(self, folder: str | os.PathLike | None = None) -> bool:
        """Restore the brain and the map from ``folder`` (default: the save folder).

        Both files are read and checked before anything changes: a missing, corrupt or foreign
        file leaves the app as it was and says why on the status line.
        """
        self.wait_for_save()
        folder = Path(folder) if folder is not None else self.save_dir
        brain_path, map_path = folder / session.SAVE_BRAIN, folder / session.SAVE_MAP
        old_sand = self.env.sand.copy()
        try:
            sand = session.read_map(map_path)
            read_brain(brain_path, self.learner.recipe, self.learner)
            self.env.swap_map(sand)
            try:
                brain, note = self._apply_brain(brain_path)
            except BrainError:
                self.env.swap_map(old_sand)
                raise
        except (BrainError, MapError, ConfigError) as err:
            self.say(f"load failed, nothing changed: {err}", error=True)
            return False
        self.map_name = str(map_path)
        self.say(f"loaded {brain_path} (trained {brain['tick']:,} ticks) and {map_path}{note}")
        return True

    def _apply_brain(self, path: Path) -> tuple[dict[str, Any], str]:
        """Put the brain's network (and the optimizer's state when it fits) into the learner;
        all or nothing."""
        learner = self.learner
        before = copy.deepcopy(learner.qnet.state_dict())
        try:
            brain = learner.load_network(path)
        except BrainError:
            learner.qnet.load_state_dict(before)
            raise
        note = ""
        if brain.get("optimizer") is not None:
            kept = copy.deepcopy(learner.optimizer.state_dict())
            try:
                learner.optimizer.load_state_dict(brain["optimizer"])
            except (ValueError, KeyError, TypeError, RuntimeError):
                learner.optimizer.load_state_dict(kept)
                note = " (its optimizer state does not fit this recipe: kept the current one)"
        return brain, note

    # --- the end -----------------------------------------------------------------------------
    def close(self, save_run: bool = True) -> None:
        """Finish a pending save; write the run (brain, map, metrics, curve) or just stop."""
        self.wait_for_save()
        try:
            if save_run:
                save_map(self.env.sand, self.run_dir / session.SAVE_MAP)
                self.learner.close()
            else:
                self.learner.collector.shutdown()
        finally:
            self._run_folder.__exit__(None, None, None)

"""The app's window: the map view, a side panel (buttons, score curve, numbers), a status line.

:class:`App` holds all state; ``handle_event(event)``, ``tick()`` and ``draw()`` are one frame's
three parts, so tests drive it frame by frame with synthetic pygame events and no real loop;
:meth:`App.run` is the loop. pygame is imported when an :class:`App` is built, not on import.
"""

from __future__ import annotations

import copy
import os
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from traffic_dqn.app import session
from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env import maps
from traffic_dqn.training.brain import BrainError, check_brain_fits, load_brain
from traffic_dqn.training.trainer import Learner

FPS = 60  # real time: the original's 60 ticks per second, one tick a frame
FAST_FRAME_SECONDS = 1 / 30  # "as fast as it goes": train this long, then draw a frame
PANEL_W = 300
STATUS_H = 26
PANEL_MIN_H = 660
MAX_VIEW = (1000, 800)  # a bigger map is shown scaled down
BRUSH_SIZES = (2, 5, 10, 20, 30, 40, 60, 80)
CURVE_POINTS = 20_000  # then every other point is dropped and the sampling stride doubles

BACKGROUND = (24, 24, 28)
PANEL = (36, 36, 42)
TEXT = (220, 220, 220)
DIM = (150, 150, 150)
ERROR = (255, 110, 110)
BUTTON = (62, 62, 74)
BUTTON_ON = (90, 70, 30)
FRAME = (110, 110, 120)
CURVE = (255, 160, 40)
CURVE_BG = (16, 16, 20)
BRUSH_PAINT = (255, 220, 0)
BRUSH_ERASE = (255, 80, 80)

HELP = (
    "left-drag: paint sand   right-drag: erase",
    "wheel or [ ]: brush size   space: pause",
    "F: speed   C: clear   M or 1-4: map",
    "S / L: save / load   F12: screenshot",
    "Esc: quit (the run is saved)",
)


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


@dataclass
class Button:
    label: Callable[[], str]
    action: Callable[[], Any]
    rect: Any = None
    active: Callable[[], bool] = lambda: False


class App:
    """The interactive sand map: a car learning live through the training stack.

    ``recipe`` (a name in ``train/`` or a file, default ``task1_faithful``) with ``map_spec``
    (a built-in map or any file ``load_map`` reads, at its own size) and ``overrides``; see
    :func:`session.app_recipe` for what the app changes. ``brain`` starts from a saved brain.
    ``run_dir`` receives the run (``config.toml``, ``metrics.csv``; ``brain.pt``, ``map.png`` and
    ``reward_curve.png`` on :meth:`close`); it must not hold a run yet. Save and load use
    ``save_dir/brain.pt`` and ``save_dir/map.png``.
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
            first = load_brain(brain)
            if tuple(first["hidden"]) != tuple(recipe_obj.agent.hidden):
                raise BrainError(f"{brain} has hidden layers {list(first['hidden'])}, the "
                                 f"recipe {list(recipe_obj.agent.hidden)}: set agent.hidden")
        self.learner = Learner(recipe_obj, run_dir)
        self.env = self.learner.env.world.envs[0].unwrapped
        self.save_dir = Path(save_dir)
        self.run_dir = Path(run_dir)
        self.map_name = str(map_spec if map_spec is not None else recipe_obj.env["map"])
        self.fast = fast
        self.paused = False
        self.running = True
        self.brush = maps.BRUSH
        self.curve = ScoreCurve()
        self.status: tuple[str, bool] = (
            "left-drag paints sand, right-drag erases: the car learns around it", False)
        self.renderer = None
        self.screen = None
        self._window_request: tuple[int, int] | None = None
        self._stroke: tuple[int, int] | None = None  # (mouse button, value painted)
        self._last_paint: tuple[float, float] | None = None
        self._hover: tuple[int, int] | None = None
        self._sand_dirty = False
        self._saver: threading.Thread | None = None
        self._save_result: dict[str, str] = {}
        self._rate = (time.perf_counter(), self.learner.progress.tick, 0.0)
        self._closed = False
        try:
            from traffic_dqn.sand_env.render import _pygame

            self.pg = pg = _pygame()
            pg.display.init()
            pg.font.init()
            pg.display.set_caption("traffic_dqn: sand map (the car learns live)")
            self.font = pg.font.Font(None, 21)
            self.small = pg.font.Font(None, 18)
            self.buttons = self._make_buttons()
            self._set_sand(sand)
            if brain is not None:
                self._load_brain(Path(brain))
                self.say(f"started from {brain}")
        except BaseException:
            self.learner.collector.shutdown()
            raise

    # --- the map -----------------------------------------------------------------------------
    def _set_sand(self, sand: np.ndarray) -> None:
        """Swap in a whole map; the car keeps its place (inside the map) and its goal's end."""
        from traffic_dqn.sand_env.render import SandRenderer

        env, car = self.env, self.env.car
        heading_for_a = car.goal == env.goal_a
        old_shape = env.sand.shape
        before = env.sand
        try:
            env.set_map(sand)  # also refreshes the sensor tables
        except Exception:
            env.set_map(before)  # e.g. recipe goals off a smaller map: keep the old map
            raise
        margin = env.driving.border_margin
        car.x = min(max(car.x, margin), env.world_width - margin)
        car.y = min(max(car.y, margin), env.world_height - margin)
        car.goal = env.goal_a if heading_for_a else env.goal_b
        self._sand_dirty = False
        if self.renderer is None or old_shape != env.sand.shape:
            self.renderer = SandRenderer(env)
            self._layout()

    def clear(self) -> None:
        self.env.sand[:] = 0
        self._sand_dirty = True
        self.say("cleared the sand")

    def choose_map(self, name: str) -> None:
        try:
            self._set_sand(maps.builtin_map(name))
        except (maps.MapError, ConfigError) as err:
            self.say(f"cannot use map {name}: {err}", error=True)
            return
        self.map_name = name
        self.say(f"map {name}")

    def next_map(self) -> None:
        names = maps.BUILTIN_MAPS
        now = names.index(self.map_name) if self.map_name in names else -1
        self.choose_map(names[(now + 1) % len(names)])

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

    # --- layout ------------------------------------------------------------------------------
    def _layout(self, window: tuple[int, int] | None = None) -> None:
        pg = self.pg
        width, height = self.env.sand.shape
        if window is not None:
            self._window_request = window = (max(window[0], PANEL_W + 100),
                                             max(window[1], PANEL_MIN_H + STATUS_H))
        window = window or self._window_request
        if window is None:
            fit = min(MAX_VIEW[0] / width, MAX_VIEW[1] / height)
            scale = fit if fit < 1 else float(max(1, min(int(fit), 600 // max(width, height))))
        else:
            scale = min((window[0] - PANEL_W) / width, (window[1] - STATUS_H) / height)
        self.scale = scale
        self.view = pg.Rect(0, 0, round(width * scale), round(height * scale))
        size = window or (self.view.w + PANEL_W, max(self.view.h, PANEL_MIN_H) + STATUS_H)
        self.panel = pg.Rect(size[0] - PANEL_W, 0, PANEL_W, size[1] - STATUS_H)
        self.status_rect = pg.Rect(0, size[1] - STATUS_H, size[0], STATUS_H)
        x, y, w, h, gap = self.panel.x + 10, 40, (PANEL_W - 30) // 2, 28, 6
        for i, button in enumerate(self.buttons):
            button.rect = pg.Rect(x + (i % 2) * (w + 10), y + (i // 2) * (h + gap), w, h)
        self.curve_rect = pg.Rect(self.panel.x + 10, self.buttons[-1].rect.bottom + 34,
                                  PANEL_W - 20, 180)
        if self.screen is None or self.screen.get_size() != size:
            self.screen = pg.display.set_mode(size, pg.RESIZABLE)

    def _make_buttons(self) -> list[Button]:
        return [
            Button(lambda: "Resume [Space]" if self.paused else "Pause [Space]",
                   self.toggle_pause, active=lambda: self.paused),
            Button(lambda: "Speed: max [F]" if self.fast else "Speed: 60/s [F]",
                   self.toggle_speed, active=lambda: self.fast),
            Button(lambda: "Clear [C]", self.clear),
            Button(lambda: f"Map: {self._short_map()} [M]", self.next_map),
            Button(lambda: "Save [S]", self.save),
            Button(lambda: "Load [L]", self.load),
            Button(lambda: "Brush -  [", lambda: self.set_brush(-1)),
            Button(lambda: "Brush +  ]", lambda: self.set_brush(+1)),
        ]

    def _short_map(self) -> str:
        name = Path(self.map_name).name if self.map_name not in maps.BUILTIN_MAPS else self.map_name
        return name if len(name) <= 9 else name[:8] + "~"

    def to_map(self, pos: tuple[float, float]) -> tuple[float, float]:
        """Screen pixel -> map cell coordinates (y up), clamped onto the map."""
        width, height = self.env.sand.shape
        x = (pos[0] - self.view.x + 0.5) / self.scale
        y = height - (pos[1] - self.view.y + 0.5) / self.scale
        return min(max(x, 0.0), width - 1.0), min(max(y, 0.0), height - 1.0)

    def to_screen(self, x: float, y: float) -> tuple[float, float]:
        """Map cell coordinates -> screen pixel (the inverse of :meth:`to_map` on the map)."""
        height = self.env.sand.shape[1]
        return self.view.x + x * self.scale, self.view.y + (height - y) * self.scale

    # --- events ------------------------------------------------------------------------------
    def process_events(self) -> None:
        for event in self.pg.event.get():
            self.handle_event(event)

    def handle_event(self, event) -> None:
        pg = self.pg
        if event.type == pg.QUIT:
            self.running = False
        elif event.type == pg.KEYDOWN:
            self._key(event.key)
        elif event.type == pg.MOUSEBUTTONDOWN and event.button in (1, 3):
            if self.view.collidepoint(event.pos):
                self._stroke = (event.button, 1 if event.button == 1 else 0)
                self._last_paint = None
                self._paint_to(event.pos)
            elif event.button == 1:
                for button in self.buttons:
                    if button.rect.collidepoint(event.pos):
                        button.action()
        elif event.type == pg.MOUSEMOTION:
            self._hover = event.pos
            if self._stroke is not None:
                held = getattr(event, "buttons", None)
                if held is not None and not held[self._stroke[0] - 1]:
                    self._stroke = None  # released outside the window
                else:
                    self._paint_to(event.pos)
        elif event.type == pg.MOUSEBUTTONUP:
            if self._stroke is not None and event.button == self._stroke[0]:
                self._paint_to(event.pos)
                self._stroke = None
        elif event.type == pg.MOUSEWHEEL:
            self.set_brush(1 if event.y > 0 else -1)
        elif event.type == pg.VIDEORESIZE:
            self._layout((event.w, event.h))

    def _key(self, key: int) -> None:
        pg = self.pg
        numbers = {pg.K_1: 0, pg.K_2: 1, pg.K_3: 2, pg.K_4: 3}
        actions = {
            pg.K_SPACE: self.toggle_pause, pg.K_p: self.toggle_pause,
            pg.K_f: self.toggle_speed, pg.K_c: self.clear, pg.K_m: self.next_map,
            pg.K_s: self.save, pg.K_l: self.load,
            pg.K_LEFTBRACKET: lambda: self.set_brush(-1), pg.K_MINUS: lambda: self.set_brush(-1),
            pg.K_KP_MINUS: lambda: self.set_brush(-1),
            pg.K_RIGHTBRACKET: lambda: self.set_brush(1), pg.K_EQUALS: lambda: self.set_brush(1),
            pg.K_PLUS: lambda: self.set_brush(1), pg.K_KP_PLUS: lambda: self.set_brush(1),
            pg.K_F12: self._screenshot_key,
            pg.K_ESCAPE: self.quit,
        }
        if key in numbers:
            self.choose_map(maps.BUILTIN_MAPS[numbers[key]])
        elif key in actions:
            actions[key]()

    def quit(self) -> None:
        self.running = False

    def _paint_to(self, pos: tuple[float, float]) -> None:
        """Stamp the brush from the previous pointer position to ``pos``: no gaps."""
        point = self.to_map(pos)
        points = [point] if self._last_paint is None else [self._last_paint, point]
        maps.stamp_stroke(self.env.sand, points, self.brush, self._stroke[1])
        self._last_paint = point
        self._sand_dirty = True

    # --- a frame -----------------------------------------------------------------------------
    def tick(self, limit: int | None = None) -> int:
        """Bring the sensors up to the painting, then learn: one tick in real time, or as many
        as fit in :data:`FAST_FRAME_SECONDS` (at most ``limit``); none while paused."""
        self._poll_save()
        if self._sand_dirty:  # once per frame however many strokes came in
            self.env.refresh_sand()
            self._sand_dirty = False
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
            if time.perf_counter() - started >= FAST_FRAME_SECONDS:
                break
        now = time.perf_counter()
        then, tick, rate = self._rate
        if now - then >= 0.5:
            fresh = (learner.progress.tick - tick) / (now - then)
            self._rate = (now, learner.progress.tick, fresh if rate == 0 else 0.5 * (rate + fresh))
        return steps

    def draw(self) -> None:
        pg, screen = self.pg, self.screen
        screen.fill(BACKGROUND)
        scene = self.renderer.surface
        self.renderer.draw_scene(scene)
        if scene.get_size() == self.view.size:
            screen.blit(scene, self.view)
        else:
            screen.blit(pg.transform.scale(scene, self.view.size), self.view)
        if self._hover is not None and self.view.collidepoint(self._hover):
            side = max(2, round(self.brush * self.scale))
            colour = BRUSH_ERASE if self._stroke and self._stroke[1] == 0 else BRUSH_PAINT
            box = pg.Rect(0, 0, side, side)
            box.center = self._hover
            pg.draw.rect(screen, colour, box, 1)
        self._draw_panel()
        pg.draw.rect(screen, PANEL, self.status_rect)
        text, error = self.status
        self._text(text, (8, self.status_rect.y + 6), ERROR if error else TEXT,
                   width=self.status_rect.w - 16)
        pg.display.flip()

    def _draw_panel(self) -> None:
        pg, screen = self.pg, self.screen
        pg.draw.rect(screen, PANEL, self.panel)
        self._text("traffic_dqn: the car learns live", (self.panel.x + 10, 14), TEXT)
        for button in self.buttons:
            pg.draw.rect(screen, BUTTON_ON if button.active() else BUTTON, button.rect,
                         border_radius=4)
            label = self.small.render(button.label(), True, TEXT)
            screen.blit(label, label.get_rect(center=button.rect.center))
        rect = self.curve_rect
        self._text("score: mean of the last 1,000 rewards", (rect.x, rect.y - 20), DIM,
                   font=self.small)
        self._draw_curve(rect)
        learner, progress = self.learner, self.learner.progress
        if self.paused:
            mode = "paused"
        else:
            mode = "as fast as it goes" if self.fast else "real time (60/s)"
        width, height = self.env.sand.shape
        lines = (
            f"tick {progress.tick:,}   {mode}",
            f"score {learner.window.score():+.4f}",
            f"goals reached {self.env.car.goals_reached:,}",
            f"ticks per second {self._rate[2]:,.0f}",
            f"brush {self.brush} x {self.brush}",
            f"map {self._short_map()} ({width} x {height})",
            f"save to {self.save_dir}",
            f"run {self.run_dir}",
        )
        y = rect.bottom + 26
        for line in lines:
            self._text(line, (self.panel.x + 10, y), TEXT, width=PANEL_W - 20)
            y += 19
        y += 8
        for line in HELP:
            self._text(line, (self.panel.x + 10, y), DIM, font=self.small, width=PANEL_W - 20)
            y += 16

    def _draw_curve(self, rect) -> None:
        pg, screen = self.pg, self.screen
        pg.draw.rect(screen, CURVE_BG, rect)
        pg.draw.rect(screen, FRAME, rect, 1)
        ticks, scores = self.curve.data()
        if len(ticks) < 2:
            self._text("the curve starts with the first ticks", (rect.x + 8, rect.centery - 8),
                       DIM, font=self.small)
            return
        lo, hi = min(float(scores.min()), -0.2), max(float(scores.max()), 0.1)
        pad = 0.06 * (hi - lo)
        lo, hi = lo - pad, hi + pad
        inner = rect.inflate(-4, -4)
        end = max(int(ticks[-1]), 1)

        def y_of(value):
            return inner.bottom - (np.asarray(value) - lo) / (hi - lo) * inner.h

        for ref, label in ((0.0, "0"), (0.1, "0.1 best")):
            y = float(y_of(ref))
            for x in range(inner.x, inner.right, 8):
                pg.draw.line(screen, FRAME, (x, y), (min(x + 4, inner.right), y))
            self._text(label, (inner.right - self.small.size(label)[0] - 2, y - 14), DIM,
                       font=self.small)
        if len(ticks) > 2 * inner.w:
            keep = np.linspace(0, len(ticks) - 1, 2 * inner.w).astype(np.int64)
            ticks, scores = ticks[keep], scores[keep]
        xs = inner.x + ticks / end * (inner.w - 1)
        ys = y_of(scores)
        pg.draw.lines(screen, CURVE, False, np.column_stack([xs, ys]).tolist(), 2)
        self._text(f"{lo:+.2f}", (inner.x + 2, inner.bottom - 13), DIM, font=self.small)
        self._text("0", (rect.x, rect.bottom + 3), DIM, font=self.small)
        label = f"{end:,} ticks"
        self._text(label, (rect.right - self.small.size(label)[0], rect.bottom + 3), DIM,
                   font=self.small)

    def _text(self, text: str, pos, colour, font=None, width: int | None = None) -> None:
        font = font or self.font
        if width is not None and font.size(text)[0] > width:
            while text and font.size(text + "...")[0] > width:
                text = text[:-1]
            text += "..."
        self.screen.blit(font.render(text, True, colour), pos)

    def say(self, text: str, error: bool = False) -> None:
        """Show ``text`` on the status line and print it (errors to stderr)."""
        self.status = (text, error)
        print(f"traffic-dqn app: {text}", file=sys.stderr if error else sys.stdout, flush=True)

    # --- save and load -----------------------------------------------------------------------
    def save(self, wait: bool = False) -> bool:
        """Write ``brain.pt`` and ``map.png`` into the save folder, off the UI thread.

        The brain and the map are copied first, so training goes on while the files are
        written; both writes are atomic. ``wait`` blocks until they are done.
        """
        self._poll_save()
        if self._saver is not None:
            self.say("still saving the last save; try again in a moment")
            return False
        brain = copy.deepcopy(self.learner.brain())
        sand = self.env.sand.copy()
        folder, result = self.save_dir, {}
        tick = self.learner.progress.tick

        def write() -> None:
            try:
                brain_path, map_path = session.write_save(folder, brain, sand)
                result["text"] = f"saved {brain_path} and {map_path} (tick {tick:,})"
            except Exception as err:  # noqa: BLE001 - shown to the user, the app goes on
                result["error"] = f"save failed: {err}"

        self._save_result = result
        self._saver = threading.Thread(target=write, name="traffic-dqn-app-save", daemon=True)
        self._saver.start()
        self.status = (f"saving to {folder} ...", False)
        if wait:
            self.wait_for_save()
        return True

    def wait_for_save(self) -> None:
        if self._saver is not None:
            self._saver.join()
        self._poll_save()

    def _poll_save(self) -> None:
        if self._saver is None or self._saver.is_alive():
            return
        self._saver = None
        if "error" in self._save_result:
            self.say(self._save_result["error"], error=True)
        elif "text" in self._save_result:
            self.say(self._save_result["text"])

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
            self._check_brain(brain_path)
            self._set_sand(sand)
            try:
                brain, note = self._load_brain(brain_path)
            except BrainError:
                self._set_sand(old_sand)
                raise
        except (BrainError, maps.MapError, ConfigError) as err:
            self.say(f"load failed, nothing changed: {err}", error=True)
            return False
        self.map_name = str(map_path)
        self.say(f"loaded {brain_path} (trained {brain['tick']:,} ticks) and {map_path}{note}")
        return True

    def _check_brain(self, path: Path) -> None:
        """What :meth:`Learner.load_network` checks, without loading anything."""
        learner = self.learner
        brain = load_brain(path)
        check_brain_fits(brain, path, learner.n_inputs, learner.n_actions, learner.spec.label)
        if tuple(brain["hidden"]) != tuple(learner.recipe.agent.hidden):
            raise BrainError(f"{path} has hidden layers {list(brain['hidden'])}, the recipe "
                             f"{list(learner.recipe.agent.hidden)}: set agent.hidden to match")

    def _load_brain(self, path: Path) -> tuple[dict[str, Any], str]:
        """The network (and the optimizer's state when it fits); all or nothing."""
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

    # --- pictures, the loop, the end -----------------------------------------------------------
    def screenshot(self, path: str | os.PathLike) -> Path:
        """Draw a frame and write the whole window as a PNG (atomically)."""
        from traffic_dqn.sand_env.render import save_frame

        self.draw()
        frame = np.transpose(self.pg.surfarray.array3d(self.screen), (1, 0, 2))
        save_frame(np.ascontiguousarray(frame), path)
        return Path(path)

    def _screenshot_key(self) -> None:
        path = self.save_dir / f"screenshot-{self.learner.progress.tick}.png"
        try:
            self.say(f"screenshot {self.screenshot(path)}")
        except OSError as err:
            self.say(f"screenshot failed: {err}", error=True)

    def run(self, ticks: int | None = None, screenshot: str | os.PathLike | None = None) -> None:
        """The loop: events, tick, draw, at most 60 frames a second, until the window closes
        (or ``ticks`` more ticks are done); then write ``screenshot`` if given."""
        clock = self.pg.time.Clock()
        target = None if ticks is None else self.learner.progress.tick + ticks
        while self.running:
            self.process_events()
            left = None if target is None else target - self.learner.progress.tick
            if left is not None and left <= 0:
                break
            self.tick(limit=left)
            self.draw()
            clock.tick(FPS)
        if screenshot is not None:
            self.say(f"screenshot {self.screenshot(screenshot)}")

    def close(self, save_run: bool = True) -> None:
        """Finish a pending save, write the run (brain, map, metrics, curve), close the window."""
        if self._closed:
            return
        self._closed = True
        self.wait_for_save()
        try:
            if save_run:
                maps.save_map(self.env.sand, self.run_dir / session.SAVE_MAP)
                self.learner.close()
            else:
                self.learner.collector.shutdown()
        finally:
            self.pg.display.quit()

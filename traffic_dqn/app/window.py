"""The app's window: pygame events turned into the model's actions, and the loop.

:class:`App` joins an :class:`~traffic_dqn.app.model.AppModel` (the learner, the map, brains) and
an :class:`~traffic_dqn.app.view.AppView` (layout and drawing). ``handle_event(event)``, ``tick()``
and ``draw()`` are one frame's three parts, so tests drive it frame by frame with synthetic pygame
events and no real loop; :meth:`App.run` is the loop. pygame is imported when an :class:`App` is
built, not on import.
"""

from __future__ import annotations

import os
from pathlib import Path

from traffic_dqn.app.model import AppModel
from traffic_dqn.app.view import AppView, Button
from traffic_dqn.sand_env import BUILTIN_MAPS

FPS = 60  # real time: the original's 60 ticks per second, one tick a frame


class App:
    """The interactive sand map in a window: ``model`` (an :class:`AppModel`) holds the state
    and the actions (``app.model.clear()``, ``app.model.save()``, ...), ``view`` draws it. A
    window that cannot open stops the model's learner (nothing of the run is written).
    """

    def __init__(self, model: AppModel) -> None:
        self.model = model
        self.running = True
        self._stroke: tuple[int, int] | None = None  # (mouse button, value painted)
        self._last_paint: tuple[float, float] | None = None
        self._closed = False
        try:
            self.view = AppView(model, self._make_buttons())
        except BaseException:
            model.close(save_run=False)
            raise
        self.pg = self.view.pg

    def _make_buttons(self) -> list[Button]:
        model = self.model
        return [
            Button(lambda: "Resume [Space]" if model.paused else "Pause [Space]",
                   model.toggle_pause, active=lambda: model.paused),
            Button(lambda: "Speed: max [F]" if model.fast else "Speed: 60/s [F]",
                   model.toggle_speed, active=lambda: model.fast),
            Button(lambda: "Clear [C]", model.clear),
            Button(lambda: f"Map: {model.short_map_name()} [M]", model.next_map),
            Button(lambda: "Save [S]", model.save),
            Button(lambda: "Load [L]", model.load),
            Button(lambda: "Brush -  [", lambda: model.set_brush(-1)),
            Button(lambda: "Brush +  ]", lambda: model.set_brush(+1)),
        ]

    # --- events ------------------------------------------------------------------------------
    def process_events(self) -> None:
        for event in self.pg.event.get():
            self.handle_event(event)

    def handle_event(self, event) -> None:
        pg, view = self.pg, self.view
        if event.type == pg.QUIT:
            self.running = False
        elif event.type == pg.KEYDOWN:
            self._key(event.key)
        elif event.type == pg.MOUSEBUTTONDOWN and event.button in (1, 3):
            if view.map_rect.collidepoint(event.pos):
                self._stroke = (event.button, 1 if event.button == 1 else 0)
                view.erasing = event.button == 3
                self._last_paint = None
                self._paint_to(event.pos)
            elif event.button == 1:
                for button in view.buttons:
                    if button.rect.collidepoint(event.pos):
                        button.action()
        elif event.type == pg.MOUSEMOTION:
            view.pointer = event.pos
            if self._stroke is not None:
                held = getattr(event, "buttons", None)
                if held is not None and not held[self._stroke[0] - 1]:
                    self._end_stroke()  # released outside the window
                else:
                    self._paint_to(event.pos)
        elif event.type == pg.MOUSEBUTTONUP:
            if self._stroke is not None and event.button == self._stroke[0]:
                self._paint_to(event.pos)
                self._end_stroke()
        elif event.type == pg.MOUSEWHEEL:
            self.model.set_brush(1 if event.y > 0 else -1)
        elif event.type == pg.VIDEORESIZE:
            view.resize((event.w, event.h))
        view.follow_map()  # a map key or button may have swapped in a map of another size

    def _key(self, key: int) -> None:
        pg, model = self.pg, self.model
        numbers = {pg.K_1: 0, pg.K_2: 1, pg.K_3: 2, pg.K_4: 3}
        actions = {
            pg.K_SPACE: model.toggle_pause, pg.K_p: model.toggle_pause,
            pg.K_f: model.toggle_speed, pg.K_c: model.clear, pg.K_m: model.next_map,
            pg.K_s: model.save, pg.K_l: model.load,
            pg.K_LEFTBRACKET: lambda: model.set_brush(-1), pg.K_MINUS: lambda: model.set_brush(-1),
            pg.K_KP_MINUS: lambda: model.set_brush(-1),
            pg.K_RIGHTBRACKET: lambda: model.set_brush(1), pg.K_EQUALS: lambda: model.set_brush(1),
            pg.K_PLUS: lambda: model.set_brush(1), pg.K_KP_PLUS: lambda: model.set_brush(1),
            pg.K_F12: self._screenshot_key,
            pg.K_ESCAPE: self.quit,
        }
        if key in numbers:
            model.choose_map(BUILTIN_MAPS[numbers[key]])
        elif key in actions:
            actions[key]()

    def quit(self) -> None:
        self.running = False

    def _paint_to(self, pos: tuple[float, float]) -> None:
        """Stamp the brush from the previous pointer position to ``pos``: no gaps."""
        point = self.view.to_map(pos)
        points = [point] if self._last_paint is None else [self._last_paint, point]
        self.model.paint(points, self._stroke[1])
        self._last_paint = point

    def _end_stroke(self) -> None:
        self._stroke = None
        self.view.erasing = False

    # --- a frame, the loop, the end ----------------------------------------------------------
    def tick(self, limit: int | None = None) -> int:
        """Learn for one frame (see :meth:`AppModel.tick`); returns the ticks done."""
        return self.model.tick(limit)

    def draw(self) -> None:
        self.view.draw()

    def screenshot(self, path: str | os.PathLike) -> Path:
        return self.view.screenshot(path)

    def _screenshot_key(self) -> None:
        path = self.model.save_dir / f"screenshot-{self.model.learner.progress.tick}.png"
        try:
            self.model.say(f"screenshot {self.screenshot(path)}")
        except OSError as err:
            self.model.say(f"screenshot failed: {err}", error=True)

    def run(self, ticks: int | None = None, screenshot: str | os.PathLike | None = None) -> None:
        """The loop: events, tick, draw, at most 60 frames a second, until the window closes
        (or ``ticks`` more ticks are done); then write ``screenshot`` if given."""
        clock = self.pg.time.Clock()
        learner = self.model.learner
        target = None if ticks is None else learner.progress.tick + ticks
        while self.running:
            self.process_events()
            left = None if target is None else target - learner.progress.tick
            if left is not None and left <= 0:
                break
            self.tick(limit=left)
            self.draw()
            clock.tick(FPS)
        if screenshot is not None:
            self.model.say(f"screenshot {self.screenshot(screenshot)}")

    def close(self, save_run: bool = True) -> None:
        """Finish a pending save, write the run (brain, map, metrics, curve), close the window."""
        if self._closed:
            return
        self._closed = True
        try:
            self.model.close(save_run)
        finally:
            self.view.close()

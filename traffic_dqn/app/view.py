"""The app's picture: where the map view, the side panel and the status line lie, and drawing them.

:class:`AppView` reads the :class:`~traffic_dqn.app.model.AppModel` and never changes it. The map
view is the sand env's own :class:`~traffic_dqn.render.Frame`, drawn by the shared renderer and
scaled to fit; the panel has the buttons, the score curve and the numbers.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from traffic_dqn.app.model import AppModel
from traffic_dqn.render import FrameRenderer, save_frame

PANEL_W = 300
STATUS_H = 26
PANEL_MIN_H = 660
MAX_VIEW = (1000, 800)  # a bigger map is shown scaled down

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


@dataclass
class Button:
    label: Callable[[], str]
    action: Callable[[], Any]
    rect: Any = None
    active: Callable[[], bool] = lambda: False


class AppView:
    """Layout and drawing of the window for ``model``, with ``buttons`` in the side panel.

    The layout follows the map's size (a map of another size is laid out anew at the next
    :meth:`follow_map`) and the window's, when the user resizes it (:meth:`resize`).
    """

    def __init__(self, model: AppModel, buttons: list[Button]) -> None:
        self.model = model
        self.buttons = buttons
        self.renderer = FrameRenderer()
        self.pg = pg = self.renderer.pygame
        pg.display.set_caption("traffic_dqn: sand map (the car learns live)")
        self.font = pg.font.Font(None, 21)
        self.small = pg.font.Font(None, 18)
        self.screen = None
        self.pointer: tuple[int, int] | None = None  # where the brush outline is drawn
        self.erasing = False  # a right-drag is on: the outline is red
        self._window_request: tuple[int, int] | None = None
        self._map_shape: tuple[int, int] | None = None
        self.follow_map()

    # --- layout ------------------------------------------------------------------------------
    def follow_map(self) -> None:
        """Lay the window out again if the map's size changed since the last layout."""
        if self.model.env.sand.shape != self._map_shape:
            self._layout()

    def resize(self, window: tuple[int, int]) -> None:
        self._window_request = (max(window[0], PANEL_W + 100),
                                max(window[1], PANEL_MIN_H + STATUS_H))
        self._layout()

    def _layout(self) -> None:
        pg = self.pg
        self._map_shape = width, height = self.model.env.sand.shape
        self.scene = pg.Surface((width, height))
        window = self._window_request
        if window is None:
            fit = min(MAX_VIEW[0] / width, MAX_VIEW[1] / height)
            scale = fit if fit < 1 else float(max(1, min(int(fit), 600 // max(width, height))))
        else:
            scale = min((window[0] - PANEL_W) / width, (window[1] - STATUS_H) / height)
        self.scale = scale
        self.map_rect = pg.Rect(0, 0, round(width * scale), round(height * scale))
        size = window or (self.map_rect.w + PANEL_W, max(self.map_rect.h, PANEL_MIN_H) + STATUS_H)
        self.panel = pg.Rect(size[0] - PANEL_W, 0, PANEL_W, size[1] - STATUS_H)
        self.status_rect = pg.Rect(0, size[1] - STATUS_H, size[0], STATUS_H)
        x, y, w, h, gap = self.panel.x + 10, 40, (PANEL_W - 30) // 2, 28, 6
        for i, button in enumerate(self.buttons):
            button.rect = pg.Rect(x + (i % 2) * (w + 10), y + (i // 2) * (h + gap), w, h)
        self.curve_rect = pg.Rect(self.panel.x + 10, self.buttons[-1].rect.bottom + 34,
                                  PANEL_W - 20, 180)
        if self.screen is None or self.screen.get_size() != size:
            self.screen = pg.display.set_mode(size, pg.RESIZABLE)

    def to_map(self, pos: tuple[float, float]) -> tuple[float, float]:
        """Screen pixel -> map cell coordinates (y up), clamped onto the map."""
        width, height = self._map_shape
        x = (pos[0] - self.map_rect.x + 0.5) / self.scale
        y = height - (pos[1] - self.map_rect.y + 0.5) / self.scale
        return min(max(x, 0.0), width - 1.0), min(max(y, 0.0), height - 1.0)

    def to_screen(self, x: float, y: float) -> tuple[float, float]:
        """Map cell coordinates -> screen pixel (the inverse of :meth:`to_map` on the map)."""
        height = self._map_shape[1]
        return self.map_rect.x + x * self.scale, self.map_rect.y + (height - y) * self.scale

    # --- drawing -----------------------------------------------------------------------------
    def draw(self) -> None:
        pg, screen, model = self.pg, self.screen, self.model
        self.follow_map()
        screen.fill(BACKGROUND)
        self.renderer.draw_scene(self.scene, model.env.frame())
        if self.scene.get_size() == self.map_rect.size:
            screen.blit(self.scene, self.map_rect)
        else:
            screen.blit(pg.transform.scale(self.scene, self.map_rect.size), self.map_rect)
        if self.pointer is not None and self.map_rect.collidepoint(self.pointer):
            side = max(2, round(model.brush * self.scale))
            box = pg.Rect(0, 0, side, side)
            box.center = self.pointer
            pg.draw.rect(screen, BRUSH_ERASE if self.erasing else BRUSH_PAINT, box, 1)
        self._draw_panel()
        pg.draw.rect(screen, PANEL, self.status_rect)
        text, error = model.status
        self._text(text, (8, self.status_rect.y + 6), ERROR if error else TEXT,
                   width=self.status_rect.w - 16)
        pg.display.flip()

    def _draw_panel(self) -> None:
        pg, screen, model = self.pg, self.screen, self.model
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
        learner, progress = model.learner, model.learner.progress
        if model.paused:
            mode = "paused"
        else:
            mode = "as fast as it goes" if model.fast else "real time (60/s)"
        width, height = self._map_shape
        lines = (
            f"tick {progress.tick:,}   {mode}",
            f"score {learner.window.score():+.4f}",
            f"goals reached {model.env.car.goals_reached:,}",
            f"ticks per second {model.rate:,.0f}",
            f"brush {model.brush} x {model.brush}",
            f"map {model.short_map_name()} ({width} x {height})",
            f"save to {model.save_dir}",
            f"run {model.run_dir}",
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
        ticks, scores = self.model.curve.data()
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

    def screenshot(self, path: str | os.PathLike) -> Path:
        """Draw a frame and write the whole window as a PNG (atomically)."""
        self.draw()
        picture = np.transpose(self.pg.surfarray.array3d(self.screen), (1, 0, 2))
        save_frame(np.ascontiguousarray(picture), path)
        return Path(path)

    def close(self) -> None:
        self.pg.display.quit()

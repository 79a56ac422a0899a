"""Top-down pictures of any backend: a :class:`Frame` says what to draw, :class:`FrameRenderer`
draws it with pygame.

A backend describes one tick as a :class:`Frame` (:meth:`~traffic_dqn.driving.DrivingEnv.frame`):
the part of the world shown, its obstacle cells, the ego cars with their sensors and goals, and
the other vehicles as oriented rectangles. Nothing here imports pygame until a renderer is built,
so building frames needs no display. Colours follow the original program: black road, green sand,
white car, red front sensor, cyan left, yellow right; other vehicles are blue.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

Colour = tuple[int, int, int]

ROAD: Colour = (0, 0, 0)
SAND: Colour = (64, 200, 64)
CAR: Colour = (255, 255, 255)
TRAFFIC: Colour = (70, 130, 255)
SENSOR_COLOURS: tuple[Colour, Colour, Colour] = ((255, 40, 40), (0, 230, 230), (240, 220, 0))
GOAL_ACTIVE: Colour = (255, 255, 255)
GOAL_IDLE: Colour = (120, 120, 120)
TRACE: Colour = (255, 140, 0)


@dataclass(frozen=True)
class Box:
    """An oriented rectangle in world cells: a car's body or another vehicle's."""

    x: float  # centre
    y: float
    heading: float  # degrees, counter-clockwise from +x
    length: float
    width: float
    colour: Colour

    def corners(self) -> list[tuple[float, float]]:
        rad = math.radians(self.heading)
        c, s = math.cos(rad), math.sin(rad)
        hl, hw = self.length / 2, self.width / 2
        return [(self.x + c * dx - s * dy, self.y + s * dx + c * dy)
                for dx, dy in ((-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw))]


@dataclass(frozen=True)
class Ego:
    """A car the task drives: its body, its sensor points (front, left, right), what they read,
    and the goal it drives to."""

    body: Box
    sensors: tuple[tuple[float, float], ...]
    signals: tuple[float, ...]
    goal: tuple[float, float]


@dataclass(frozen=True)
class Frame:
    """What one picture shows, in world cells (y up).

    ``origin``: the world cell at the view's bottom-left corner; ``size``: the view in cells (one
    pixel a cell). ``obstacles``: the view's cells, ``(width, height)``, 1 = obstacle (None: all
    road). ``goals``: (label, point) pairs; a goal an ego drives to is drawn bright. ``trace``:
    points of a path to draw under the cars.
    """

    origin: tuple[int, int]
    size: tuple[int, int]
    obstacles: np.ndarray | None
    egos: tuple[Ego, ...]
    goals: tuple[tuple[str, tuple[float, float]], ...]
    vehicles: tuple[Box, ...] = ()
    trace: tuple[tuple[float, float], ...] = ()


def import_pygame():
    """pygame, headless where there is no display (frames still render), without its banner."""
    if "DISPLAY" not in os.environ and "WAYLAND_DISPLAY" not in os.environ:
        os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame

    return pygame


class FrameRenderer:
    """Draws frames; ``human=True`` also shows them in a window at ``fps`` frames a second.
    ``fit`` (width, height in pixels): a frame larger than that is scaled down to fit in it,
    its shape kept (a whole SUMO network is 1,400 cells a side: a GIF of it would be huge)."""

    def __init__(self, human: bool = False, fps: int = 60, caption: str = "traffic_dqn",
                 fit: tuple[int, int] | None = None) -> None:
        self.pygame = pygame = import_pygame()
        self.human, self.fps, self.caption, self.fit = human, fps, caption, fit
        # Only what drawing needs: pygame.init() would also open the audio device (ALSA errors and
        # a slow start on a headless machine) and the joystick subsystem.
        pygame.display.init()
        pygame.font.init()
        self.font = pygame.font.Font(None, 36)
        self.surface = None
        self.window = None
        self.clock = pygame.time.Clock() if human else None
        self._background = None
        self._background_key = None

    def _map_surface(self, obstacles: np.ndarray):
        key = (id(obstacles), hash(obstacles.tobytes()))
        if key != self._background_key:
            rgb = np.empty(obstacles.shape + (3,), dtype=np.uint8)
            rgb[:] = ROAD
            rgb[obstacles != 0] = SAND
            self._background = self.pygame.surfarray.make_surface(rgb[:, ::-1])
            self._background_key = key
        return self._background

    def draw_scene(self, surface, frame: Frame) -> None:
        """Draw ``frame`` onto ``surface`` (of ``frame.size``)."""
        pygame = self.pygame
        (ox, oy), (width, height) = frame.origin, frame.size

        def screen(x: float, y: float) -> tuple[float, float]:
            return x - ox, height - (y - oy)  # the world's y grows up, the screen's down

        if frame.obstacles is None:
            surface.fill(ROAD)
        else:
            surface.blit(self._map_surface(frame.obstacles), (0, 0))
        if len(frame.trace) > 1:
            pygame.draw.lines(surface, TRACE, False, [screen(x, y) for x, y in frame.trace], 2)
        for box in frame.vehicles:
            pygame.draw.polygon(surface, box.colour, [screen(*p) for p in box.corners()])
        targets = {ego.goal for ego in frame.egos}
        for name, goal in frame.goals:
            colour = GOAL_ACTIVE if goal in targets else GOAL_IDLE
            gx, gy = screen(*goal)
            label = self.font.render(name, True, (0, 0, 0), colour)
            rect = label.get_rect()
            # a goal outside the view is drawn at its edge, in its direction
            rect.center = (min(max(gx, rect.width), width - rect.width),
                           min(max(gy, rect.height), height - rect.height))
            surface.blit(label, rect)
        for ego in frame.egos:
            pygame.draw.polygon(surface, ego.body.colour, [screen(*p) for p in ego.body.corners()])
            for point, colour in zip(ego.sensors, SENSOR_COLOURS, strict=True):
                pygame.draw.circle(surface, colour, screen(*point), 5)

    def shown_size(self, size: tuple[int, int]) -> tuple[int, int]:
        """The picture's size in pixels for a frame of ``size`` cells (see ``fit``)."""
        if self.fit is None:
            return size
        scale = min(1.0, self.fit[0] / size[0], self.fit[1] / size[1])
        return max(1, round(size[0] * scale)), max(1, round(size[1] * scale))

    def draw(self, frame: Frame):
        """Draw ``frame``; returns an (H, W, 3) uint8 picture, or None when shown in a window."""
        pygame = self.pygame
        shown = self.shown_size(frame.size)
        if self.surface is None or self.surface.get_size() != frame.size:
            self.surface = pygame.Surface(frame.size)
            if self.human:
                self.window = pygame.display.set_mode(shown)
                pygame.display.set_caption(self.caption)
        self.draw_scene(self.surface, frame)
        picture = (self.surface if shown == frame.size
                   else pygame.transform.smoothscale(self.surface, shown))
        if self.human:
            pygame.event.pump()
            self.window.blit(picture, (0, 0))
            pygame.display.flip()
            self.clock.tick(self.fps)
            return None
        return np.transpose(pygame.surfarray.array3d(picture), (1, 0, 2)).copy()

    def close(self) -> None:
        if self.human:
            self.pygame.display.quit()


def save_frame(picture: np.ndarray, path: str | os.PathLike) -> None:
    """Write an (H, W, 3) picture as PNG, atomically."""
    from PIL import Image

    from traffic_dqn.io import atomic_path

    with atomic_path(path) as tmp:
        Image.fromarray(picture).save(tmp, format="PNG")


__all__ = ["Box", "Ego", "Frame", "FrameRenderer", "import_pygame", "save_frame"]

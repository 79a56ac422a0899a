"""Pygame drawing of a driving env: the map, the car, its three sensors and goals A and B.

Imported only when something is rendered, so the env itself never needs pygame. Any env built on
:class:`~traffic_dqn.driving.DrivingEnv` with a ``sand`` array (the sand map, or a backend's
obstacle raster) can be drawn. Colours follow the original program: red front sensor, cyan
left, yellow right, white car, on a black road with green sand.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence

import numpy as np

from traffic_dqn.driving import CAR_LENGTH, CAR_WIDTH

ROAD = (0, 0, 0)
SAND = (64, 200, 64)
CAR = (255, 255, 255)
SENSOR_COLOURS = ((255, 40, 40), (0, 230, 230), (240, 220, 0))  # front, left, right
GOAL_ACTIVE = (255, 255, 255)
GOAL_IDLE = (120, 120, 120)
TRACE = (255, 140, 0)


def _pygame():
    # Headless by default: a machine without a display still renders rgb_array frames.
    if "DISPLAY" not in os.environ and "WAYLAND_DISPLAY" not in os.environ:
        os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame

    return pygame


class SandRenderer:
    """Draws ``env`` onto a surface; ``human=True`` also shows it in a window."""

    def __init__(self, env, human: bool = False) -> None:
        self.pygame = _pygame()
        pygame = self.pygame
        self.env = env
        self.human = human
        # Only what drawing needs: pygame.init() would also open the audio device (ALSA errors and
        # a slow start on a headless machine) and the joystick subsystem.
        pygame.display.init()
        pygame.font.init()
        self.size = (int(env.world_width), int(env.world_height))
        if human:
            self.window = pygame.display.set_mode(self.size)
            pygame.display.set_caption("traffic_dqn: sand map")
            self.clock = pygame.time.Clock()
        self.surface = pygame.Surface(self.size)
        self.font = pygame.font.Font(None, 36)
        self._background = None
        self._background_key = None

    def _to_screen(self, x: float, y: float) -> tuple[float, float]:
        return x, self.size[1] - y  # the map's y grows up, the screen's down

    def _map_surface(self):
        sand = self.env.sand
        key = (id(sand), hash(sand.tobytes()))
        if key != self._background_key:
            rgb = np.empty(sand.shape + (3,), dtype=np.uint8)
            rgb[:] = ROAD
            rgb[sand != 0] = SAND
            self._background = self.pygame.surfarray.make_surface(rgb[:, ::-1])
            self._background_key = key
        return self._background

    def draw_scene(self, surface, trace: Sequence[tuple[float, float]] = ()) -> None:
        pygame, env, car = self.pygame, self.env, self.env.car
        surface.blit(self._map_surface(), (0, 0))
        if len(trace) > 1:
            pygame.draw.lines(surface, TRACE, False, [self._to_screen(x, y) for x, y in trace], 2)
        for name, goal in (("A", env.goal_a), ("B", env.goal_b)):
            colour = GOAL_ACTIVE if goal == car.goal else GOAL_IDLE
            gx, gy = self._to_screen(*goal)
            label = self.font.render(name, True, (0, 0, 0), colour)
            rect = label.get_rect()
            rect.center = (
                min(max(gx, rect.width), self.size[0] - rect.width),
                min(max(gy, rect.height), self.size[1] - rect.height),
            )
            surface.blit(label, rect)
        rad = math.radians(car.heading)
        c, s = math.cos(rad), math.sin(rad)
        corners = [
            self._to_screen(car.x + c * dx - s * dy, car.y + s * dx + c * dy)
            for dx, dy in (
                (-CAR_LENGTH / 2, -CAR_WIDTH / 2),
                (CAR_LENGTH / 2, -CAR_WIDTH / 2),
                (CAR_LENGTH / 2, CAR_WIDTH / 2),
                (-CAR_LENGTH / 2, CAR_WIDTH / 2),
            )
        ]
        pygame.draw.polygon(surface, CAR, corners)
        for (px, py), colour in zip(car.sensor_points, SENSOR_COLOURS, strict=True):
            pygame.draw.circle(surface, colour, self._to_screen(px, py), 5)

    def draw(self, trace: Sequence[tuple[float, float]] = ()):
        """Draw the current state; returns an (H, W, 3) uint8 frame in rgb_array mode."""
        pygame = self.pygame
        self.draw_scene(self.surface, trace)
        if self.human:
            pygame.event.pump()
            self.window.blit(self.surface, (0, 0))
            pygame.display.flip()
            self.clock.tick(self.env.metadata["render_fps"])
            return None
        return np.transpose(pygame.surfarray.array3d(self.surface), (1, 0, 2)).copy()

    def close(self) -> None:
        if self.human:
            self.pygame.display.quit()


def save_frame(frame: np.ndarray, path: str | os.PathLike) -> None:
    """Write an (H, W, 3) frame as PNG, atomically."""
    from PIL import Image

    from traffic_dqn.io import atomic_path

    with atomic_path(path) as tmp:
        Image.fromarray(frame).save(tmp, format="PNG")

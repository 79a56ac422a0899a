"""Top-down frames of the SUMO env in the sand map's style, drawn by the sand map's own renderer.

:class:`~traffic_dqn.sand_env.render.SandRenderer` draws an env's ``sand`` raster (road black,
obstacle green), its car, sensors and goals. :class:`SumoRenderer` hands it a window of the world
around the car (``view`` cells, the whole world if smaller) in which every other vehicle is
painted as obstacle, as the sensors see them. Goals outside the window are drawn at its
edge, in their direction.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from traffic_dqn.sand_env.render import SandRenderer
from traffic_dqn.sumo_env.geometry import footprint_mask


class _Window:
    """The part of the world a frame shows, in the attributes SandRenderer reads."""

    def __init__(self, env, size: tuple[int, int]) -> None:
        self.world_width, self.world_height = size
        self.metadata = env.metadata
        self.sand = np.zeros(size, dtype=np.uint8)
        self.car = env.car
        self.goal_a = self.goal_b = (0.0, 0.0)


class SumoRenderer:
    def __init__(self, env, human: bool = False) -> None:
        self.env = env
        size = (min(env.config.view[0], env.world_width), min(env.config.view[1], env.world_height))
        self.window = _Window(env, size)
        self.renderer = SandRenderer(self.window, human=human)

    def draw(self):
        env, window = self.env, self.window
        car = env.car
        width, height = window.world_width, window.world_height
        x0 = int(min(max(car.x - width / 2, 0), env.world_width - width))
        y0 = int(min(max(car.y - height / 2, 0), env.world_height - height))
        sand = env.sand[x0:x0 + width, y0:y0 + height].copy()
        vehicles, (half_length, half_width) = env.vehicle_footprints(everywhere=True)
        if vehicles:
            reach = math.hypot(half_length, half_width) + 1
            for x, y, heading in vehicles:
                # paint each vehicle within its bounding square only
                lo_x, hi_x = max(int(x - x0 - reach), 0), min(int(x - x0 + reach) + 1, width)
                lo_y, hi_y = max(int(y - y0 - reach), 0), min(int(y - y0 + reach) + 1, height)
                if lo_x >= hi_x or lo_y >= hi_y:
                    continue
                xs = np.arange(lo_x, hi_x) + x0 + 0.5
                ys = np.arange(lo_y, hi_y) + y0 + 0.5
                mask = footprint_mask(xs, ys, [(x, y, heading)], half_length, half_width)
                sand[lo_x:hi_x, lo_y:hi_y] |= mask
        window.sand = sand
        window.car = dataclasses.replace(
            car, x=car.x - x0, y=car.y - y0,
            goal=(car.goal[0] - x0, car.goal[1] - y0),
            sensor_points=[(px - x0, py - y0) for px, py in car.sensor_points],
        )
        window.goal_a = (env.goal_a[0] - x0, env.goal_a[1] - y0)
        window.goal_b = (env.goal_b[0] - x0, env.goal_b[1] - y0)
        return self.renderer.draw()

    def close(self) -> None:
        self.renderer.close()

"""The sand map of another backend's world: its road as road, the rest as sand, with the world's
goals A and B and its start pose (:class:`ScenarioSandMap`), so that a car can learn the world's
shape without traffic on the fast sand env and then meet traffic there (``traffic-dqn sand-map``,
``transfer``, a study arm's ``world = "sand-map"``). Each backend that has one makes it from its
own road raster: SUMO (:mod:`traffic_dqn.sumo_env.sand_map`) and highway-env
(:mod:`traffic_dqn.highway.sand_map`), each declared as its env class's ``sand_map``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np


@dataclass(frozen=True)
class ScenarioSandMap:
    """The sand map of a scenario and where its task lies on it, in cells (y up, ``[x, y]``)."""

    scenario: str
    sand: np.ndarray  # (width, height) uint8, 1 = off the road
    cell_size: float
    # where cell (0, 0)'s corner lies in the world's own metres (highway-env's y points down: there
    # it is the top-left corner)
    origin: tuple[float, float]
    goal_a: tuple[float, float]
    goal_b: tuple[float, float]
    start: tuple[float, float, float]  # x, y, heading in degrees
    #: the world's own episode length, where its scenario has one (highway-env's), so that the
    #: sand car's episodes are as long; None: the sand env's (or the recipe's ``max_ticks``)
    max_ticks: int | None = None

    @property
    def road_share(self) -> float:
        return float(1.0 - self.sand.mean())

    def env_keys(self) -> dict[str, Any]:
        """The sand env's keys that put the task where its world has it (``SandConfig``)."""
        keys = {"goal_a": [round(v, 2) for v in self.goal_a],
                "goal_b": [round(v, 2) for v in self.goal_b],
                "start": [round(v, 2) for v in self.start]}
        return keys if self.max_ticks is None else {**keys, "max_ticks": self.max_ticks}

    def env_table(self, map_path: str | os.PathLike) -> dict[str, Any]:
        """A recipe's ``[env]`` table for training on this map saved at ``map_path``."""
        return {"backend": "sand", "map": str(map_path), **self.env_keys()}

    def save(self, path: str | os.PathLike) -> Path:
        from traffic_dqn.sand_env import save_map

        return save_map(self.sand, path)

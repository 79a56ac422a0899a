"""What the app needs besides a window: its recipe, maps at their own size, and the save folder.

Nothing here imports pygame, so it can be tested and reused without a display.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env import BUILTIN_MAPS, MapError, load_map, save_map
from traffic_dqn.training.brain import save_brain
from traffic_dqn.training.recipe import Recipe, apply_overrides, load_recipe, recipe_from_dict

DEFAULT_RECIPE = "task1_faithful"
#: the app learns until the window closes; the recipe needs a number
APP_TOTAL_TICKS = 10**12
SAVE_BRAIN = "brain.pt"
SAVE_MAP = "map.png"
MIN_MAP_SIDE = 64  # SandEnv.set_map's limit
MAX_MAP_CELLS = 4000 * 4000  # bigger maps make every refresh_sand take seconds


def app_recipe(spec: str | os.PathLike = DEFAULT_RECIPE, map_spec: str | None = None,
               overrides: list[str] = ()) -> tuple[Recipe, np.ndarray]:
    """The recipe ``spec`` (with the user's ``overrides``) made fit for the app, and its map.

    One car in this process, one tick per ``Learner.step`` (the recipe's replay ratio, gradient
    steps per tick, is kept), no progress bar, no
    evaluations, no periodic saves (their reward-curve plot would freeze the window; the run is
    saved when the app closes) and a total that the app never reaches. ``map_spec`` replaces
    ``env.map`` (a file becomes an absolute path, so the run's ``config.toml`` names it).

    The map comes back as the env reads it (:func:`read_map`), checked before the run starts.
    """
    recipe = load_recipe(spec, list(overrides))
    if recipe.env.get("backend", "sand") != "sand":
        raise ConfigError(
            f"recipe {recipe.name!r} drives backend {recipe.env.get('backend')!r}; the app "
            f"paints sand maps: give a sand recipe (e.g. {DEFAULT_RECIPE})"
        )
    world = map_spec if map_spec is not None else recipe.env["map"]
    sand = read_map(world)
    data = recipe.to_dict()
    data["env"]["map"] = map_label(world)
    data["name"] = f"{recipe.name}-app"
    data["total_ticks"] = APP_TOTAL_TICKS
    data = apply_overrides(data, [
        "collector.envs=1",
        "collector.workers=1",
        "collector.frames_per_batch=1",
        "logger.progress=false",
        "logger.eval_every=0",
        f"logger.save_every={APP_TOTAL_TICKS}",
    ])
    return recipe_from_dict(data, where=f"{recipe.name} (as the app runs it)"), sand


def map_label(spec: str | os.PathLike) -> str:
    """A built-in name as it is, a file as its absolute path."""
    if isinstance(spec, str) and spec in BUILTIN_MAPS:
        return spec
    return str(Path(spec).expanduser().resolve())


def read_map(spec: str | os.PathLike) -> np.ndarray:
    """Load a map as the sand env reads it: a ``.png`` or ``.npy`` file at its own size (a SUMO
    network's sand map is larger than 800 x 600), a built-in map or stroke source at 800 x 600."""
    sand = load_map(spec, None, None)
    width, height = sand.shape
    if width * height > MAX_MAP_CELLS:
        raise MapError(f"{spec}: the map is {width} x {height} cells, more than the app "
                            f"handles ({MAX_MAP_CELLS:,} cells); scale it down")
    if min(width, height) < MIN_MAP_SIDE:
        raise MapError(f"{spec}: the map is {width} x {height} cells; the sand env needs "
                            f"at least {MIN_MAP_SIDE} x {MIN_MAP_SIDE}")
    return sand


def write_save(folder: str | os.PathLike, brain: dict, sand: np.ndarray) -> tuple[Path, Path]:
    """Write ``brain.pt`` and ``map.png`` into ``folder``, each atomically."""
    folder = Path(folder)
    brain_path = save_brain(folder / SAVE_BRAIN, brain)
    map_path = save_map(sand, folder / SAVE_MAP)
    return brain_path, map_path

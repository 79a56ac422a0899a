"""The recipes that transfers and study arms train with, built from a recipe and a world.

* :func:`transfer_recipe`: a brain's recipe for another backend's world (``traffic-dqn
  transfer``): the target recipe's training, the brain's hidden layers, and the heading input the
  brain learnt with (:func:`learnt_heading`).
* :func:`sand_world_recipe`: a recipe's car and reward keys trained in a sand world instead.
* :func:`arm_world_recipe`: the recipe a study arm runs (``world = "sand-map"`` or
  ``"sand:MAP"``); the sand map of a world comes from its backend's own conversion (the env class
  declares ``sand_map``, read through :mod:`traffic_dqn.backends`).

Heading input: the sand env's heading error points, by default, straight at the goal; the SUMO
env's at a waypoint on the road route (``heading_to="route"``); both take ``heading_to`` =
``"goal"`` or ``"route"``. A brain is driven in a backend with that choice with the value it
learnt with (:func:`learnt_heading`: its recipe's, else its backend's default; ``"goal"`` from a
backend without the choice, highway), unless the target recipe or ``--set env.heading_to=...``
says otherwise: the input then means what it meant when it learnt.

Nothing here imports torch or a world's simulator; the sand map of a SUMO world starts one SUMO
simulation when it is made (in the run's own process).
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from traffic_dqn.backends import BACKENDS, Backend, get_backend, parse_env_table
from traffic_dqn.config import ConfigError
from traffic_dqn.driving import DrivingConfig
from traffic_dqn.training.recipe import Recipe, load_recipe, recipe_from_dict

if TYPE_CHECKING:
    from traffic_dqn.sand_env.scenario_map import ScenarioSandMap


def parse_target(text: str) -> tuple[str, str]:
    """``BACKEND:WORLD`` (``sumo:grid``, ``sand:task2``), or a bare SUMO scenario: a built-in
    name, a scenario ``.toml`` or a ``.net.xml`` path."""
    backend, sep, world = str(text).partition(":")
    if sep and backend in BACKENDS:
        if not world:
            raise ConfigError(f"--to {text!r}: name the world after the colon, e.g. sumo:grid")
        return backend, world
    return "sumo", str(text)


def transfer_recipe(brain: dict[str, Any], target: str, recipe: str | os.PathLike | None = None,
                    overrides: list[str] = (), seed: int | None = None,
                    ticks: int | None = None) -> Recipe:
    """The recipe that drives and trains ``brain`` in ``target`` (see the module docstring)."""
    name, world = parse_target(target)
    backend = get_backend(name)
    base = load_recipe(recipe or backend.transfer_recipe, list(overrides))
    recipe_backend = parse_env_table(base.env).backend
    if recipe_backend != name:
        raise ConfigError(
            f"recipe {base.name!r} trains on backend {recipe_backend!r}, but --to {target!r} is "
            f"{name!r}: give a recipe for {name!r} (e.g. {backend.transfer_recipe})"
        )
    data = base.to_dict()
    env = {k: v for k, v in data["env"].items() if k not in ("backend", backend.world_key)}
    source = str(brain.get("env", "")).partition(":")[0]  # the backend it trained in
    choice, learnt = backend.heading_choice, learnt_heading(brain)
    if choice and choice not in env and learnt:
        env[choice] = learnt
    data["env"] = {"backend": name, backend.world_key: world, **env}
    data["agent"] = {**data["agent"], "hidden": list(brain["hidden"])}
    if seed is not None:
        data["seed"] = seed
    if ticks is not None:
        data["total_ticks"] = ticks
    source_world = Path(str(brain.get("env", "unknown")).partition(":")[2] or "unknown").stem
    data["name"] = f"{base.name}_from_{source or 'brain'}_{source_world}"
    return recipe_from_dict(data, where=f"transfer recipe (from {base.name})")


def learnt_heading(brain: dict[str, Any]) -> str | None:
    """What ``brain``'s heading input pointed at while it learnt (``"goal"`` or ``"route"``):
    its recipe's heading key, else its backend's default; ``None`` from an unknown backend."""
    source = str(brain.get("env", "")).partition(":")[0]
    if source not in BACKENDS:
        return None
    key = BACKENDS[source].heading_choice
    if key is None:
        return "goal"  # the straight line to the goal is all such a backend has
    defaults = {f.name: f.default
                for f in dataclasses.fields(BACKENDS[source].env_class.config_class)}
    return str(brain.get("recipe", {}).get("env", {}).get(key, defaults[key]))


def sand_map_recipe(found: ScenarioSandMap, map_path: str | os.PathLike,
                    base: str | os.PathLike, overrides: list[str] = ()) -> Recipe:
    """``base``'s training on a scenario's sand map saved at ``map_path``: the recipe's world
    gives way to the map with the scenario's goals and start (:func:`sand_world_recipe`). With
    the SUMO recipe as ``base`` the sand car learns as it would in SUMO, only without traffic
    (the transfer study's sand arm)."""
    recipe = sand_world_recipe(load_recipe(base, list(overrides)),
                               found.env_table(Path(map_path).resolve()))
    if any(item.partition("=")[0].strip() == "name" for item in overrides):
        return recipe
    return dataclasses.replace(recipe, name=f"{recipe.name}_on_{Path(map_path).stem}")


def sand_world_recipe(base: Recipe, world: dict[str, Any]) -> Recipe:
    """``base``'s training in the sand world ``world`` (an ``[env]`` table: ``backend = "sand"``,
    ``map`` and the map's own keys): the recipe's car and reward keys (but ``reward_collision``:
    sand has no vehicles), ``random_start`` and the heading input it names (``heading_to``,
    ``route_lookahead``: the sand map's keys of the same meaning) stay (in ``[env.eval]`` too),
    and cars spread one per worker process share one process."""
    data = base.to_dict()
    keep = ({f.name for f in dataclasses.fields(DrivingConfig)} - {"reward_collision"}
            | {"random_start", "heading_to", "route_lookahead"})
    env = {k: v for k, v in data["env"].items() if k in keep}
    evaluation = {k: v for k, v in data["env"].get("eval", {}).items() if k in keep}
    data["env"] = {**world, **env, **({"eval": evaluation} if evaluation else {})}
    collector = data["collector"]
    if collector["workers"] > 1 and collector["envs"] == 1:
        # a car per worker process is SUMO's need (one simulation per process); sand cars share
        collector.update(envs=collector["workers"], workers=1)
    return recipe_from_dict(data, where=f"sand world recipe (from {base.name})")


#: ``world`` of a study's arm: the sand map of the recipe's own world in its place
SCENARIO_SAND_MAP = "sand-map"
#: ``world`` of a study's arm: ``sand:MAP``, any sand map in its place
SAND_WORLD_PREFIX = "sand:"
SAND_BACKEND = "sand"  # the world every other backend's brain can learn the roads in


def arm_world_recipe(recipe: Recipe, world: str, folder: str | os.PathLike) -> Recipe:
    """The recipe an arm of a study runs: ``world`` ``""`` keeps the recipe's own world;
    ``"sand-map"`` puts the sand map of the recipe's world in its place (its backend's declared
    conversion, ``sand_map``; saved in ``folder`` as ``WORLD_sand.png``); ``"sand:MAP"`` the sand
    map ``MAP`` (a built-in map, ``random``, ``random:N`` or a file). The car and reward keys stay
    either way."""
    if not world:
        return recipe
    if world.startswith(SAND_WORLD_PREFIX):
        return sand_world_recipe(recipe, {"backend": SAND_BACKEND,
                                          "map": world.removeprefix(SAND_WORLD_PREFIX)})
    if world != SCENARIO_SAND_MAP:
        raise ConfigError(f"world = {world!r}: give \"\" (the recipe's own), "
                          f"\"{SCENARIO_SAND_MAP}\" (its world's sand map) or \"sand:MAP\"")
    spec = parse_env_table(recipe.env)
    convert = spec.declared.sand_map
    if convert is None:
        raise ConfigError(f"world = \"{SCENARIO_SAND_MAP}\" needs a recipe on a backend whose "
                          f"worlds have a sand map ({', '.join(sand_map_backends())}), but "
                          f"{recipe.name!r} "
                          f"runs on {spec.backend!r}")
    found = convert(spec.world, spec.kwargs)
    path = found.save(Path(folder) / f"{Path(spec.world).stem.removesuffix('.net')}_sand.png")
    return sand_world_recipe(recipe, found.env_table(path.resolve()))


def sand_map_backends() -> list[str]:
    """The backends whose worlds have a sand map (``sand_map``), of those installed here."""
    return [name for name, backend in BACKENDS.items() if _has_sand_map(backend)]


def _has_sand_map(backend: Backend) -> bool:
    try:
        return backend.sand_map is not None
    except ConfigError:  # its optional dependency is missing here
        return False

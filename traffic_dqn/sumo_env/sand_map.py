"""A SUMO network as a sand map: its drivable area as road, the rest as sand, with the scenario's
goals A and B and its start pose, so that a car can learn the network's shape without traffic
on the fast sand env and then meet traffic in SUMO (``traffic-dqn sand-map``, ``transfer``).

The map is the SUMO env's own obstacle raster (every lane with its width and every junction, at
the scenario's ``cell_size``, with the ``margin_m`` border), so a cell is road on the sand map
exactly when it is road in SUMO; the goals and the start pose are the SUMO env's, in the same
cells. Reading them starts one SUMO simulation (without traffic) for the start pose, which is
planned on SUMO's road routes: libsumo allows one simulation per process, so call this while no
SumoEnv is open.
"""

from __future__ import annotations

import os
from typing import Any

from traffic_dqn.sand_env.scenario_map import ScenarioSandMap


def scenario_sand_map(scenario: str | os.PathLike, **config: Any) -> ScenarioSandMap:
    """The sand map of a SUMO scenario (a built-in name, a scenario ``.toml`` or a ``.net.xml``);
    ``config``: SumoConfig keys (e.g. ``cell_size``) over the scenario file's."""
    from traffic_dqn.sumo_env.env import SumoEnv

    env = SumoEnv(scenario, **{"vehicles": 0, "warmup_s": 0.0, **config})
    try:
        env.reset(seed=0)
        car = env.car
        return ScenarioSandMap(
            scenario=env.scenario,
            sand=env.sand.copy(),
            cell_size=env.config.cell_size,
            origin=env.roadmap.origin,
            goal_a=(float(env.goal_a[0]), float(env.goal_a[1])),
            goal_b=(float(env.goal_b[0]), float(env.goal_b[1])),
            start=(float(car.x), float(car.y), float(car.heading)),
        )
    finally:
        env.close()


#: the recipe ``[env]`` keys that shape the road raster, and so the sand map
RASTER_KEYS = ("cell_size", "margin_m", "road_raster")


def world_sand_map(scenario: str, env_kwargs: dict[str, Any]) -> ScenarioSandMap:
    """``SumoEnv``'s declared ``sand_map``: the sand map of ``scenario`` at the raster keys of a
    recipe's ``[env]`` (:data:`RASTER_KEYS`; its other keys do not change the map)."""
    return scenario_sand_map(scenario, **{k: env_kwargs[k] for k in RASTER_KEYS if k in env_kwargs})

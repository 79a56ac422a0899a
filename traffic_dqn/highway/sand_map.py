"""A highway-env scenario as a sand map: its lanes as road, the rest as sand, with the scenario's
goals A and B and its start pose (:class:`~traffic_dqn.sand_env.scenario_map.ScenarioSandMap`),
so that a car can learn the scenario's roads on the fast sand env and then meet highway-env's
traffic (a study arm's ``world = "sand-map"``, ``transfer``).

The map is the highway env's own road raster (every lane of highway-env's road network at its
width, at ``metres_per_cell``), so a cell is road on the sand map exactly when it is road in
highway-env, and the goals and the start pose are the env's after ``reset(seed=0)``, in the same
cells; the sand car's episodes last the scenario's ``max_ticks``. Where highway-env draws them
per episode (the intersection's destination, the ego's lane on the highway), the map keeps seed
0's.
"""

from __future__ import annotations

from typing import Any

from traffic_dqn.sand_env.scenario_map import ScenarioSandMap

#: the recipe ``[env]`` keys that shape the road raster and the task on it, and so the sand map
RASTER_KEYS = ("metres_per_cell", "goal", "highway_config")


def scenario_sand_map(scenario: str, **config: Any) -> ScenarioSandMap:
    """The sand map of a highway-env scenario (``Highway-v0``'s ``scenario``); ``config``:
    Highway-v0 keys (e.g. ``metres_per_cell``)."""
    from traffic_dqn.highway.env import HighwayEnv

    env = HighwayEnv(scenario, **config)
    try:
        env.reset(seed=0)
        car = env.car
        width, height = int(env.world_width), int(env.world_height)
        pad = env.road_padding
        corner_x, corner_y = env.to_metres(0.0, 0.0)
        return ScenarioSandMap(
            scenario=scenario,
            sand=env.grid.cells[pad:pad + width, pad:pad + height].copy(),
            cell_size=env.metres_per_cell,
            origin=(float(corner_x), float(corner_y)),
            goal_a=(float(env.goal_a[0]), float(env.goal_a[1])),
            goal_b=(float(env.goal_b[0]), float(env.goal_b[1])),
            start=(float(car.x), float(car.y), float(car.heading)),
            max_ticks=env.driving.max_ticks,
        )
    finally:
        env.close()


def world_sand_map(scenario: str, env_kwargs: dict[str, Any]) -> ScenarioSandMap:
    """``HighwayEnv``'s declared ``sand_map``: the sand map of ``scenario`` at the raster keys of
    a recipe's ``[env]`` (:data:`RASTER_KEYS`; its other keys do not change the map)."""
    return scenario_sand_map(scenario, **{k: env_kwargs[k] for k in RASTER_KEYS if k in env_kwargs})

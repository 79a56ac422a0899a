"""The sand-map car on SUMO road networks: the env, its scenarios, road raster and traffic.

=============================  =======================================================
name                           what it is
=============================  =======================================================
SumoEnv                        ``traffic_dqn/Sumo-v0``
SumoConfig                     its own env keys (a scenario file sets them too)
SumoBatch                      K egos in one simulation (a batch world,
                               :mod:`traffic_dqn.batch_world`)
SumoParallelEnv                SumoBatch as a PettingZoo ``ParallelEnv`` (the extra
                               ``multiagent``)
builtin_scenarios              the names of the shipped scenarios
scenario_sand_map              a scenario's network as a sand map, with its task
SumoError                      SUMO or a network failed; the message says what to do
=============================  =======================================================

Each name is imported from its module the first time it is used (:mod:`traffic_dqn.lazy_names`):
``import traffic_dqn.sumo_env`` starts no libsumo.
"""

from traffic_dqn.lazy_names import lazy_names

__getattr__, __dir__, __all__ = lazy_names(__name__, {
    "env": ("SumoEnv",),
    "scenario": ("SumoConfig", "SumoError", "builtin_scenarios"),
    "multi": ("SumoBatch",),
    "parallel": ("SumoParallelEnv",),
    "sand_map": ("scenario_sand_map",),
})

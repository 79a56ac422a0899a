"""The original program's sand map: the env, its batch world, its maps and the brush.

===============================  ====================================================
name                             what it is
===============================  ====================================================
SandEnv, SandConfig              ``traffic_dqn/Sand-v0``, and its own env keys
SandBatch                        N sand cars stepped in one compiled loop (a batch
                                 world, :mod:`traffic_dqn.batch_world`)
SandVectorEnv                    ``Sand-v0`` as a Gymnasium vector env over SandBatch
load_map, save_map, builtin_map  map sources (built-in names, ``random:N``, ``.png``,
                                 ``.npy``, ``.toml``) read and written
BUILTIN_MAPS, MapError           the built-in maps' names; the error of a bad source
random_map                       generated map number N
ScenarioSandMap                  another backend's world as a sand map, with its
                                 goals and start (SUMO's, highway-env's)
BRUSH, stamp, stamp_stroke       the original's square brush, stamped once or along
                                 a stroke
===============================  ====================================================

Each name is imported from its module the first time it is used (:mod:`traffic_dqn.lazy_names`).
"""

from traffic_dqn.lazy_names import lazy_names

__getattr__, __dir__, __all__ = lazy_names(__name__, {
    "env": ("SandEnv", "SandConfig"),
    "batch": ("SandBatch",),
    "vector": ("SandVectorEnv",),
    "maps": ("load_map", "save_map", "builtin_map", "BUILTIN_MAPS", "MapError"),
    "random_maps": ("random_map",),
    "scenario_map": ("ScenarioSandMap",),
    "painting": ("BRUSH", "stamp", "stamp_stroke"),
})

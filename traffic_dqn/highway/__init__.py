"""highway-env's scenarios (highway, roundabout, intersection, racetrack) as driving worlds.

==============  ===================================================================
name            what it is
==============  ===================================================================
HighwayEnv      ``traffic_dqn/Highway-v0`` (its batch world: N of them in turn,
                :class:`traffic_dqn.batch_world.GymBatch`)
HighwayConfig   its own env keys
SCENARIOS       the scenarios by name, with the highway-env env each is built from
==============  ===================================================================

Each name is imported from its module the first time it is used (:mod:`traffic_dqn.lazy_names`):
``import traffic_dqn.highway`` does not import highway-env (the optional extra ``highway``).
"""

from traffic_dqn.lazy_names import lazy_names

__getattr__, __dir__, __all__ = lazy_names(__name__, {
    "env": ("HighwayEnv", "HighwayConfig", "SCENARIOS"),
})

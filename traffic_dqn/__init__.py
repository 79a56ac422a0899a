"""traffic_dqn: teach a car to drive with deep Q-learning, on sand maps and on real traffic."""

from gymnasium.envs.registration import register, registry

__version__ = "0.1.0"

if "traffic_dqn/Sand-v0" not in registry:
    register(id="traffic_dqn/Sand-v0", entry_point="traffic_dqn.sand_env.env:SandEnv",
             vector_entry_point="traffic_dqn.sand_env.vector:SandVectorEnv")
if "traffic_dqn/Sumo-v0" not in registry:
    register(id="traffic_dqn/Sumo-v0", entry_point="traffic_dqn.sumo_env.env:SumoEnv")
if "traffic_dqn/Highway-v0" not in registry:
    register(id="traffic_dqn/Highway-v0", entry_point="traffic_dqn.highway.env:HighwayEnv")

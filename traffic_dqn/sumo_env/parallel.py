"""A PettingZoo ``ParallelEnv`` view of :class:`~traffic_dqn.sumo_env.multi.SumoBatch`: each
ego an agent, for users who bring their own multi-agent learners.

    # pip install traffic_dqn[multiagent]
    from traffic_dqn.sumo_env.parallel import SumoParallelEnv

    env = SumoParallelEnv(8, scenario="grid", random_start=True)
    observations, infos = env.reset(seed=0)
    while env.agents:
        actions = {agent: env.action_space(agent).sample() for agent in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)

Agents are ``"ego0"`` .. ``"ego{K-1}"``, the batch's egos. Every agent has ``Sumo-v0``'s spaces
(``Box(-1, 1, (5,), float32)``, ``Discrete(3)``), rewards and ``info`` keys (plain Python
values, ``reward_term`` as its name). Keyword arguments are ``SumoBatch``'s.

An agent leaves ``agents`` when it is terminated (``end_on_collision``) or truncated
(``max_ticks``; all egos reach it together); ``reset()`` brings every agent back. A finished
ego stays in the simulation until then and drives straight on (action 0), an obstacle to the
others like any vehicle. ``reset``'s ``options`` are accepted, as PettingZoo's API asks, and
unused: the view has no reset options.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pettingzoo import ParallelEnv

from traffic_dqn.sumo_env.multi import SumoBatch


class SumoParallelEnv(ParallelEnv):
    """K egos of one SUMO simulation as PettingZoo agents (see the module docstring)."""

    metadata = {"name": "traffic_dqn_sumo_v0", "render_modes": [], "is_parallelizable": True}

    def __init__(self, n_cars: int = 2, scenario: str = "grid", **config: Any) -> None:
        self.batch = SumoBatch(n_cars, scenario, **config)
        self.possible_agents = list(self.batch.ego_ids)
        self.agents: list[str] = []
        self.render_mode = None
        self._index = {agent: i for i, agent in enumerate(self.possible_agents)}

    def observation_space(self, agent: str):
        return self.batch.observation_space

    def action_space(self, agent: str):
        return self.batch.action_space

    def reset(self, seed: int | None = None, options: dict | None = None):
        obs, info = self.batch.reset(seed=seed)
        self.agents = list(self.possible_agents)
        return ({agent: obs[i] for i, agent in enumerate(self.agents)},
                {agent: self._agent_info(info, i) for i, agent in enumerate(self.agents)})

    def step(self, actions: dict[str, int]):
        missing = [agent for agent in self.agents if agent not in actions]
        if missing:
            raise KeyError(f"no action for the live agent(s) {missing}; every agent in "
                           "env.agents needs one")
        unknown = set(actions) - set(self.possible_agents)
        if unknown:
            raise KeyError(f"unknown agent(s) {sorted(unknown)}; agents: {self.possible_agents}")
        chosen = np.zeros(self.batch.n_cars, dtype=np.int64)  # finished egos drive straight
        for agent in self.agents:
            chosen[self._index[agent]] = int(actions[agent])
        obs, reward, terminated, truncated, info = self.batch.step(chosen)
        live = [(agent, self._index[agent]) for agent in self.agents]
        result = (
            {agent: obs[i] for agent, i in live},
            {agent: float(reward[i]) for agent, i in live},
            {agent: bool(terminated[i]) for agent, i in live},
            {agent: bool(truncated[i]) for agent, i in live},
            {agent: self._agent_info(info, i) for agent, i in live},
        )
        self.agents = [agent for agent, i in live if not (terminated[i] or truncated[i])]
        return result

    def close(self) -> None:
        self.batch.close()

    def _agent_info(self, info: dict[str, Any], i: int) -> dict[str, Any]:
        """Ego i's row of the batch's info, as ``Sumo-v0`` reports it (plain Python values)."""
        row = {key: value[i].item() for key, value in info.items() if key != "rewards"}
        term = row["reward_term"]
        row["reward_term"] = self.batch.reward_terms[term] if term >= 0 else ""
        row["rewards"] = {term: float(values[i]) for term, values in info["rewards"].items()}
        return row



"""The agent: a Q-network sized from the env's specs, its exploration, and TorchRL's DQN loss.

The original network is Linear(5, 30) -> ReLU -> Linear(30, 3); ``agent.hidden`` adds layers.
"""

from __future__ import annotations

import torch
from tensordict.nn import TensorDictModule, TensorDictModuleBase, TensorDictSequential
from torchrl.data import TensorSpec
from torchrl.envs.utils import ExplorationType, exploration_type
from torchrl.modules import MLP, EGreedyModule, QValueActor
from torchrl.objectives import DQNLoss, HardUpdate, SoftUpdate, TargetNetUpdater

from traffic_dqn.training.recipe import AgentConfig, LossConfig


def make_qnet(n_inputs: int, n_actions: int, hidden: tuple[int, ...]) -> MLP:
    return MLP(
        in_features=n_inputs,
        out_features=n_actions,
        num_cells=list(hidden),
        activation_class=torch.nn.ReLU,
    )


def make_actor(qnet: torch.nn.Module, action_spec: TensorSpec) -> QValueActor:
    """Greedy actor: writes ``action_value``, ``action`` (argmax) and ``chosen_action_value``."""
    return QValueActor(qnet, in_keys=["observation"], spec=action_spec, action_space="categorical")


class SoftmaxActions(torch.nn.Module):
    """The original's exploration: the action sampled from softmax(beta * Q).

    Greedy (argmax) when TorchRL's exploration type is deterministic, as in evaluation. One
    module over the Q-network rather than a chain of TensorDict modules: the collector calls it
    every tick, and each link of a chain costs about 0.1 ms here.
    """

    def __init__(self, qnet: torch.nn.Module, beta: float) -> None:
        super().__init__()
        self.qnet = qnet
        self.beta = beta

    def forward(self, observation: torch.Tensor) -> torch.Tensor:
        q = self.qnet(observation)
        if exploration_type() in (ExplorationType.RANDOM, None):
            probs = torch.softmax(self.beta * q, dim=-1)
            return torch.multinomial(probs.reshape(-1, q.shape[-1]), 1).reshape(q.shape[:-1])
        return q.argmax(-1)


def make_exploring_policy(
    qnet: torch.nn.Module, actor: QValueActor, action_spec: TensorSpec, cfg: AgentConfig
) -> tuple[TensorDictModuleBase, EGreedyModule | None]:
    """The collection policy (over ``qnet``, the actor's network); also returns the epsilon
    module, whose schedule the loop steps."""
    if cfg.exploration == "softmax":
        return TensorDictModule(SoftmaxActions(qnet, cfg.softmax_beta),
                                in_keys=["observation"], out_keys=["action"]), None
    egreedy = EGreedyModule(
        action_spec,
        eps_init=cfg.epsilon_start,
        eps_end=cfg.epsilon_end,
        annealing_num_steps=cfg.epsilon_ticks,
    )
    return TensorDictSequential(actor, egreedy), egreedy


def make_loss(
    actor: QValueActor, action_spec: TensorSpec, cfg: LossConfig
) -> tuple[DQNLoss, TargetNetUpdater | None]:
    """TorchRL's DQNLoss; without a target network it bootstraps from the online network."""
    loss = DQNLoss(
        actor,
        loss_function=cfg.loss_function,
        delay_value=cfg.target_update != "none",
        double_dqn=cfg.double_dqn,
        action_space=action_spec,
    )
    loss.make_value_estimator(gamma=cfg.gamma)
    if cfg.target_update == "hard":
        return loss, HardUpdate(loss, value_network_update_interval=cfg.target_update_interval)
    if cfg.target_update == "soft":
        return loss, SoftUpdate(loss, tau=cfg.tau)
    return loss, None

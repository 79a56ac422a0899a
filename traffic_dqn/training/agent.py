"""The agent: a Q-network sized from the env's specs, its exploration, and TorchRL's DQN loss.

The original network is Linear(5, 30) -> ReLU -> Linear(30, 3); ``agent.hidden`` adds layers.
"""

from __future__ import annotations

import torch
from tensordict.nn import TensorDictModuleBase, TensorDictSequential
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


class SoftmaxSampling(TensorDictModuleBase):
    """The original's exploration: sample the action from softmax(beta * Q).

    Greedy (argmax) when TorchRL's exploration type is deterministic, as in evaluation.
    """

    in_keys = ["action_value"]
    out_keys = ["action"]

    def __init__(self, beta: float) -> None:
        super().__init__()
        self.beta = beta

    def forward(self, tensordict):
        if exploration_type() in (ExplorationType.RANDOM, None):
            q = tensordict["action_value"]
            probs = torch.softmax(self.beta * q, dim=-1)
            action = torch.multinomial(probs.reshape(-1, q.shape[-1]), 1).reshape(q.shape[:-1])
            tensordict.set("action", action)
        return tensordict


def make_exploring_policy(
    actor: QValueActor, action_spec: TensorSpec, cfg: AgentConfig
) -> tuple[TensorDictSequential, EGreedyModule | None]:
    """The collection policy; also returns the epsilon module, whose schedule the loop steps."""
    if cfg.exploration == "softmax":
        return TensorDictSequential(actor, SoftmaxSampling(cfg.softmax_beta)), None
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

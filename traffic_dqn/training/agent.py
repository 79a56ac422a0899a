"""The agent: a Q-network sized from the env's specs, its exploration, and the DQN loss.

The original network is Linear(5, 30) -> ReLU -> Linear(30, 3); ``agent.hidden`` adds layers.
"""

from __future__ import annotations

import copy

import torch
from tensordict import TensorDictBase
from tensordict.nn import TensorDictModule, TensorDictModuleBase, TensorDictSequential
from torchrl.data import TensorSpec
from torchrl.envs.utils import ExplorationType, exploration_type
from torchrl.modules import MLP, EGreedyModule, QValueActor
from torchrl.objectives.utils import distance_loss
from torchrl.objectives.value.functional import td0_return_estimate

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


class LeanDQNLoss(torch.nn.Module):
    """TorchRL's ``DQNLoss``, computed on plain modules: the same targets, bit for bit.

    The target is TorchRL's TD(0) return (its functional ``td0_return_estimate``, with gamma
    raised to ``steps_to_next_obs`` for n-step returns) and the loss its ``distance_loss``, mean
    over the batch (weighted by ``priority_weight`` under prioritized replay, which then reads
    the ``td_error`` the loss writes into the sample).
    What is left out is ``DQNLoss``'s swapping of parameters into the network and its TensorDict
    plumbing: 0.7 ms a call on this machine, more than a whole plain update of a batch of 1,024
    (``bench/overhead.py --losses``). The target network, when there is one, is a copy of the
    Q-network moved as TorchRL's ``HardUpdate`` does (a copy once its counter, stepped each
    gradient step, has reached ``target_update_interval``: every interval + 1 steps) or its
    ``SoftUpdate`` (by ``tau``); without one the target bootstraps from the online network.
    """

    def __init__(self, qnet: torch.nn.Module, cfg: LossConfig) -> None:
        super().__init__()
        self.qnet = qnet
        self.cfg = cfg
        self.target = (None if cfg.target_update == "none"
                       else copy.deepcopy(qnet).requires_grad_(False))
        self.register_buffer("gamma", torch.tensor(cfg.gamma))
        self._counter = 0  # HardUpdate's, not saved (as TorchRL's is not part of the loss)

    def forward(self, sample: TensorDictBase) -> torch.Tensor:
        nxt = sample["next"]
        q = self.qnet(sample["observation"]).gather(-1, sample["action"].unsqueeze(-1))
        q = q.squeeze(-1)
        with torch.no_grad():
            next_obs = nxt["observation"]
            bootstrap = self.target if self.target is not None else self.qnet
            next_q = bootstrap(next_obs)
            best = (self.qnet(next_obs) if self.cfg.double_dqn else next_q).argmax(-1, True)
            reward = nxt["reward"]
            steps = sample.get("steps_to_next_obs", None)
            gamma = self.gamma if steps is None else self.gamma ** steps.view_as(reward)
            target = td0_return_estimate(gamma, next_q.gather(-1, best), reward,
                                         nxt["terminated"]).squeeze(-1)
        loss = distance_loss(q, target, self.cfg.loss_function)
        weights = sample.get("priority_weight", None)
        if weights is None:  # uniform replay: nothing reads td_error
            return loss.mean()
        sample.set("td_error", (q.detach() - target).pow(2).unsqueeze(-1))
        weights = weights.view_as(loss)
        return (loss * weights).sum() / weights.sum()

    def update_target(self) -> None:
        """After each gradient step."""
        if self.target is None:
            return
        if self.cfg.target_update == "soft":
            for target, source in self._target_pairs():
                target.data.lerp_(source.data, 1 - (1 - self.cfg.tau))  # SoftUpdate's eps
            return
        if self._counter == self.cfg.target_update_interval:
            for target, source in self._target_pairs():
                target.data.copy_(source.data)
            self._counter = 0
        else:
            self._counter += 1

    def _target_pairs(self):
        # built only when the target moves: each step of the counter is then cheap
        return zip(self.target.parameters(), self.qnet.parameters(), strict=True)

    def reset_target(self) -> None:
        """Copy the Q-network into the target network (a loaded brain starts both alike)."""
        if self.target is not None:
            self.target.load_state_dict(self.qnet.state_dict())

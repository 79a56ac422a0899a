"""What TorchRL costs: our training loop against a minimal plain-PyTorch loop of the same algorithm.

Both loops run the same recipe on the same env in this process: the same number of cars, ticks per
batch, gradient steps per batch, batch size, loss, target network and exploration. The plain loop
keeps its memory in preallocated tensors and steps Gymnasium envs directly; ours is
``traffic_dqn.training.trainer.Learner`` (TorchRL collector, replay buffer, DQNLoss). It prints
ticks per second of each and their ratio (target: ours / plain >= 0.8).

    python bench/overhead.py                         # task1, faithful and default presets
    python bench/overhead.py --recipes task1_faithful --ticks 5000
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from traffic_dqn.training.agent import make_qnet
from traffic_dqn.training.envs import parse_env_table
from traffic_dqn.training.recipe import Recipe, load_recipe
from traffic_dqn.training.trainer import Learner


def plain_loop(recipe: Recipe, ticks: int) -> float:
    """The same DQN in plain PyTorch; returns ticks per second after learning has started."""
    spec = parse_env_table(recipe.env)
    cars = recipe.collector.envs
    envs = [spec.make_gym() for _ in range(cars)]
    obs = np.stack([env.reset(seed=recipe.seed + i)[0] for i, env in enumerate(envs)])
    qnet = make_qnet(5, 3, recipe.agent.hidden)
    target = make_qnet(5, 3, recipe.agent.hidden)
    target.load_state_dict(qnet.state_dict())
    optimizer = torch.optim.Adam(qnet.parameters(), lr=recipe.optim.lr)
    size, batch_size, gamma = recipe.buffer.size, recipe.buffer.batch_size, recipe.loss.gamma
    mem_obs = torch.zeros(size, 5)
    mem_next = torch.zeros(size, 5)
    mem_action = torch.zeros(size, dtype=torch.int64)
    mem_reward = torch.zeros(size)
    stored = updates = 0
    loss_fn = torch.nn.functional.smooth_l1_loss if recipe.loss.loss_function == "smooth_l1" \
        else torch.nn.functional.mse_loss
    steps_per_batch = recipe.collector.frames_per_batch // cars
    tick = 0
    started = None
    while tick < ticks:
        for _ in range(steps_per_batch):
            with torch.no_grad():
                q = qnet(torch.from_numpy(obs))
                actions = torch.multinomial(torch.softmax(recipe.agent.softmax_beta * q, -1), 1)
            actions = actions.squeeze(1).tolist()
            next_obs = np.empty_like(obs)
            rewards = np.empty(cars, dtype=np.float32)
            for i, env in enumerate(envs):
                next_obs[i], rewards[i], terminated, truncated, _ = env.step(actions[i])
                if terminated or truncated:
                    next_obs[i] = env.reset()[0]
            idx = torch.arange(stored, stored + cars) % size
            mem_obs[idx] = torch.from_numpy(obs)
            mem_next[idx] = torch.from_numpy(next_obs)
            mem_action[idx] = torch.tensor(actions)
            mem_reward[idx] = torch.from_numpy(rewards)
            stored += cars
            obs = next_obs
            tick += cars
        if stored > recipe.buffer.learning_starts:
            if started is None:
                started, start_tick = time.perf_counter(), tick
            for _ in range(recipe.optim.updates_per_batch):
                b = torch.randint(min(stored, size), (batch_size,))
                q = qnet(mem_obs[b]).gather(1, mem_action[b, None]).squeeze(1)
                with torch.no_grad():
                    bootstrap = target if recipe.loss.target_update != "none" else qnet
                    if recipe.loss.double_dqn:
                        best = qnet(mem_next[b]).argmax(1, keepdim=True)
                        next_q = bootstrap(mem_next[b]).gather(1, best).squeeze(1)
                    else:
                        next_q = bootstrap(mem_next[b]).max(1).values
                loss = loss_fn(q, mem_reward[b] + gamma * next_q)
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                optimizer.step()
                updates += 1
                if recipe.loss.target_update == "hard" and \
                        updates % recipe.loss.target_update_interval == 0:
                    target.load_state_dict(qnet.state_dict())
    return (tick - start_tick) / (time.perf_counter() - started)


def our_loop(recipe: Recipe, ticks: int) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        learner = Learner(recipe, Path(tmp) / "run")
        while len(learner.memory) <= recipe.buffer.learning_starts:
            learner.step()
        start_tick, started = learner.progress.tick, time.perf_counter()
        while learner.progress.tick < ticks:
            learner.step()
        rate = (learner.progress.tick - start_tick) / (time.perf_counter() - started)
        learner.collector.shutdown()
    return rate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--recipes", nargs="+", default=["task1_faithful", "task1_default"])
    parser.add_argument("--ticks", type=int, default=4000)
    parser.add_argument("--repeats", type=int, default=3, help="best of N, alternating loops")
    args = parser.parse_args()
    torch.set_num_threads(1)
    overrides = ["logger.progress=false", "logger.save_every=100000000",
                 "logger.log_every=100000000", "total_ticks=100000000"]
    print(f"{'recipe':16s} {'cars':>4s} {'upd/tick':>8s} {'ours t/s':>9s} {'plain t/s':>10s} "
          f"{'ratio':>6s}")
    for name in args.recipes:
        recipe = load_recipe(name, overrides)
        ours = plain = 0.0
        for _ in range(args.repeats):
            ours = max(ours, our_loop(recipe, args.ticks))
            plain = max(plain, plain_loop(recipe, args.ticks))
        utd = recipe.optim.updates_per_batch / recipe.collector.frames_per_batch
        print(f"{name:16s} {recipe.collector.envs:>4d} {utd:>8.2f} {ours:>9,.0f} {plain:>10,.0f} "
              f"{ours / plain:>6.2f}")


if __name__ == "__main__":
    main()

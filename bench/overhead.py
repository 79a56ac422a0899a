"""What TorchRL costs: our training loop against a minimal plain-PyTorch loop of the same algorithm.

Both loops run the same recipe on the same env in this process: the same number of cars, ticks per
batch, gradient steps per batch, batch size, loss, target network and exploration. The plain loop
keeps its memory in preallocated numpy arrays and steps Gymnasium envs directly; ours is
``traffic_dqn.training.trainer.Learner`` (TorchRL collector, replay buffer, DQNLoss). It prints
ticks per second of each and their ratio (target: ours / plain >= 0.8), then where our time goes:
each TorchRL piece's cost per call next to the plain loop's code for the same work.

    python bench/overhead.py                         # task1, faithful and default presets
    python bench/overhead.py --recipes task1_faithful --ticks 5000
    python bench/overhead.py --recipes task1_default --set optim.replay_ratio=0.25
    python bench/overhead.py --parts                 # where the time goes, piece by piece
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
from traffic_dqn.training.trainer import MEMORY_KEYS, Learner


class PlainMemory:
    """The plain loop's replay memory: preallocated numpy arrays (cheap writes of single ticks)."""

    def __init__(self, size: int) -> None:
        self.size, self.stored = size, 0
        self.obs = np.zeros((size, 5), np.float32)
        self.next_obs = np.zeros((size, 5), np.float32)
        self.action = np.zeros(size, np.int64)
        self.reward = np.zeros(size, np.float32)
        self.steps = np.ones(size, np.float32)  # ticks from obs to next_obs (n-step returns)

    def add(self, obs, action: int, reward: float, steps: int, next_obs) -> None:
        i = self.stored % self.size
        self.obs[i], self.action[i], self.reward[i] = obs, action, reward
        self.steps[i], self.next_obs[i] = steps, next_obs
        self.stored += 1

    def sample(self, batch_size: int) -> tuple[torch.Tensor, ...]:
        b = np.random.randint(min(self.stored, self.size), size=batch_size)
        return tuple(torch.from_numpy(a[b]) for a in
                     (self.obs, self.action, self.reward, self.steps, self.next_obs))


def plain_gradient_step(recipe: Recipe, qnet, target, optimizer, loss_fn, batch) -> None:
    """One DQN update as a user would write it, with the recipe's target network and double DQN."""
    s, a, r, steps, s_next = batch
    q = qnet(s).gather(1, a[:, None]).squeeze(1)
    with torch.no_grad():
        bootstrap = target if recipe.loss.target_update != "none" else qnet
        if recipe.loss.double_dqn:
            best = qnet(s_next).argmax(1, keepdim=True)
            next_q = bootstrap(s_next).gather(1, best).squeeze(1)
        else:
            next_q = bootstrap(s_next).max(1).values
    loss = loss_fn(q, r + recipe.loss.gamma**steps * next_q)
    optimizer.zero_grad(set_to_none=True)
    loss.backward()
    optimizer.step()


def _plain_parts(recipe: Recipe):
    """The plain loop's envs, first observations, networks, optimizer and loss function."""
    spec = parse_env_table(recipe.env)
    envs = [spec.make_gym() for _ in range(recipe.collector.envs)]
    obs = np.stack([env.reset(seed=recipe.seed + i)[0] for i, env in enumerate(envs)])
    qnet = make_qnet(5, 3, recipe.agent.hidden)
    target = make_qnet(5, 3, recipe.agent.hidden)
    target.load_state_dict(qnet.state_dict())
    optimizer = torch.optim.Adam(qnet.parameters(), lr=recipe.optim.lr)
    loss_fn = torch.nn.functional.smooth_l1_loss if recipe.loss.loss_function == "smooth_l1" \
        else torch.nn.functional.mse_loss
    return envs, obs, qnet, target, optimizer, loss_fn


def _plain_actions(recipe: Recipe, qnet, obs: np.ndarray) -> list[int]:
    with torch.no_grad():
        q = qnet(torch.from_numpy(obs))
        return torch.multinomial(torch.softmax(recipe.agent.softmax_beta * q, -1), 1) \
            .squeeze(1).tolist()


def plain_loop(recipe: Recipe, ticks: int) -> float:
    """The same DQN in plain PyTorch; returns ticks per second after learning has started."""
    envs, obs, qnet, target, optimizer, loss_fn = _plain_parts(recipe)
    cars, gamma, n_steps = len(envs), recipe.loss.gamma, recipe.loss.n_steps
    memory = PlainMemory(recipe.buffer.size)
    pending: list[list[tuple]] = [[] for _ in range(cars)]  # each car's ticks awaiting n-step sums

    def remember(car: int, final_obs: np.ndarray, flush: bool) -> None:
        window = pending[car]
        while window and (flush or len(window) == n_steps):
            reward = sum(gamma**j * w[2] for j, w in enumerate(window))
            memory.add(window[0][0], window[0][1], reward, len(window), final_obs)
            window.pop(0)

    steps_per_batch = recipe.collector.frames_per_batch // cars
    tick = updates = 0
    started = None
    while tick < ticks:
        for _ in range(steps_per_batch):
            actions = _plain_actions(recipe, qnet, obs)
            for i, env in enumerate(envs):
                next_obs, reward, terminated, truncated, _ = env.step(actions[i])
                pending[i].append((obs[i].copy(), actions[i], float(reward)))
                remember(i, next_obs, flush=terminated or truncated)
                obs[i] = env.reset()[0] if terminated or truncated else next_obs
            tick += cars
        if memory.stored > recipe.buffer.learning_starts:
            if started is None:
                started, start_tick = time.perf_counter(), tick
            for _ in range(int(recipe.optim.replay_ratio * recipe.collector.frames_per_batch)):
                batch = memory.sample(recipe.buffer.batch_size)
                plain_gradient_step(recipe, qnet, target, optimizer, loss_fn, batch)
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


def _ms_per_call(fn, calls: int = 300) -> float:
    fn()  # warm up
    started = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - started) / calls * 1e3


def parts(recipe: Recipe) -> list[tuple[str, float, float]]:
    """(piece, our ms per call, plain ms per call) for one batch of ticks and one update."""
    cars = recipe.collector.envs
    with tempfile.TemporaryDirectory() as tmp:
        learner = Learner(recipe, Path(tmp) / "run")
        while len(learner.memory) <= max(recipe.buffer.learning_starts, 1000):
            learner.step()
        batch = next(learner._batches).reshape(-1).select(*MEMORY_KEYS)
        sample = learner.memory.sample()

        def our_update():
            loss = learner.loss_module(sample)
            learner.optimizer.zero_grad(set_to_none=True)
            loss.backward()
            learner.optimizer.step()

        ours = {
            "collect a batch": _ms_per_call(lambda: next(learner._batches)),
            "remember it": _ms_per_call(lambda: learner.memory.extend(batch)),
            "sample a batch": _ms_per_call(learner.memory.sample),
            "gradient step": _ms_per_call(our_update),
        }
        learner.collector.shutdown()

    envs, obs, qnet, target, optimizer, loss_fn = _plain_parts(recipe)
    memory = PlainMemory(recipe.buffer.size)
    for _ in range(1000):
        memory.add(obs[0], 0, 0.0, 1, obs[0])
    steps = recipe.collector.frames_per_batch // cars

    def plain_collect():
        for _ in range(steps):
            for i, (env, action) in enumerate(zip(envs, _plain_actions(recipe, qnet, obs),
                                                  strict=True)):
                obs[i] = env.step(action)[0]

    def plain_remember():
        for i in range(batch.numel()):
            memory.add(obs[i % cars], 0, 0.0, 1, obs[i % cars])

    batch_size = recipe.buffer.batch_size
    plain = {
        "collect a batch": _ms_per_call(plain_collect),
        "remember it": _ms_per_call(plain_remember),
        "sample a batch": _ms_per_call(lambda: memory.sample(batch_size)),
        "gradient step": _ms_per_call(lambda: plain_gradient_step(
            recipe, qnet, target, optimizer, loss_fn, memory.sample(batch_size))),
    }
    return [(name, ours[name], plain[name]) for name in ours]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--recipes", nargs="+", default=["task1_faithful", "task1_default"])
    parser.add_argument("--ticks", type=int, default=4000)
    parser.add_argument("--repeats", type=int, default=3, help="best of N, alternating loops")
    parser.add_argument("--set", action="append", default=[], help="recipe override, all recipes")
    parser.add_argument("--parts", action="store_true",
                        help="also time each piece of one training step, ours and plain")
    args = parser.parse_args()
    torch.set_num_threads(1)
    overrides = ["logger.progress=false", "logger.save_every=100000000",
                 "logger.log_every=100000000", "total_ticks=100000000", *args.set]
    print(f"{'recipe':16s} {'cars':>4s} {'upd/tick':>8s} {'ours t/s':>9s} {'plain t/s':>10s} "
          f"{'ratio':>6s}")
    for name in args.recipes:
        recipe = load_recipe(name, overrides)
        ours = plain = 0.0
        for _ in range(args.repeats):
            ours = max(ours, our_loop(recipe, args.ticks))
            plain = max(plain, plain_loop(recipe, args.ticks))
        utd = recipe.optim.replay_ratio
        print(f"{name:16s} {recipe.collector.envs:>4d} {utd:>8.2f} {ours:>9,.0f} {plain:>10,.0f} "
              f"{ours / plain:>6.2f}")
    if args.parts:
        print(f"\nms per call: {'piece':16s} {'ours':>7s} {'plain':>7s}  (plain's gradient step "
              f"includes sampling its batch)")
        for name in args.recipes:
            print(name)
            for piece, ours_ms, plain_ms in parts(load_recipe(name, overrides)):
                print(f"             {piece:16s} {ours_ms:>7.3f} {plain_ms:>7.3f}")


if __name__ == "__main__":
    main()

"""What TorchRL costs: our training loop against a plain-PyTorch loop of the same algorithm.

Both loops run the same recipe on the same batch world (``make_batch_world``: N cars stepped
together) in this process: the same cars, replay ratio (gradient steps per car-tick), batch
size, loss, target network, n-step returns and softmax exploration. The plain loop keeps its
memory in preallocated numpy arrays and steps the batch world directly; ours is
``traffic_dqn.training.trainer.Learner`` (TorchRL collector, replay buffer, ``MultiStepTransform``,
``LeanDQNLoss``). It prints training car-ticks per second of each (evaluation excluded: the
recipe's are switched off; each loop trains ``--seconds`` once learning has started, best of
``--repeats``) and their ratio, for 1, 16, 256 and 1,024 cars, then for the recipe as it is,
with the goals (>= 50,000 car-ticks/s, ratio >= 0.8) met or not.

    python bench/overhead.py                         # task1_fast: 1, 16, 256, 1,024 cars; as it is
    python bench/overhead.py --recipe task1_faithful --cars 1
    python bench/overhead.py --cars 256 --set optim.replay_ratio=0.25
    python bench/overhead.py --losses                # DQNLoss, LeanDQNLoss, plain: ms per update
    python bench/overhead.py --threads               # a gradient step with 1 and 2 threads
    python bench/overhead.py --parts                 # where our time goes, piece by piece
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections import deque
from functools import partial
from pathlib import Path

import numpy as np
import torch
from results import add_results_argument, write_results
from tensordict import TensorDict

from traffic_dqn.backends import parse_env_table
from traffic_dqn.training.agent import LeanDQNLoss, make_actor, make_qnet
from traffic_dqn.training.envs import make_batch_world
from traffic_dqn.training.recipe import Recipe, load_recipe
from traffic_dqn.training.trainer import MEMORY_KEYS, N_STEP_KEYS, Learner

GOAL_RATE = 50_000  # training car-ticks/s (issue 12)
GOAL_RATIO = 0.8  # ours / plain


class PlainMemory:
    """The plain loop's replay memory: preallocated numpy arrays, written a batch at a time."""

    def __init__(self, size: int) -> None:
        self.size, self.stored = size, 0
        self.obs = np.zeros((size, 5), np.float32)
        self.next_obs = np.zeros((size, 5), np.float32)
        self.action = np.zeros(size, np.int64)
        self.reward = np.zeros(size, np.float32)
        self.steps = np.ones(size, np.float32)  # ticks from obs to next_obs (n-step returns)
        self.terminated = np.zeros(size, np.float32)

    def add(self, obs, action, reward, steps, next_obs, terminated) -> None:
        i = (self.stored + np.arange(len(obs))) % self.size
        self.obs[i], self.action[i], self.reward[i] = obs, action, reward
        self.steps[i], self.next_obs[i], self.terminated[i] = steps, next_obs, terminated
        self.stored += len(obs)

    def sample(self, batch_size: int) -> tuple[torch.Tensor, ...]:
        b = np.random.randint(min(self.stored, self.size), size=batch_size)
        return tuple(torch.from_numpy(a[b]) for a in (self.obs, self.action, self.reward,
                                                       self.steps, self.next_obs, self.terminated))


class PlainNStep:
    """n-step returns over all cars at once: a tick is remembered once n ticks have followed it,
    its return cut at the first episode end (the same transitions as ``MultiStepTransform``)."""

    def __init__(self, n_steps: int, gamma: float) -> None:
        self.n, self.gamma = n_steps, gamma
        self.window: deque = deque(maxlen=n_steps)

    def add(self, obs, action, reward, terminated, done, next_obs):
        self.window.append((obs, action, reward, terminated, done, next_obs))
        if len(self.window) < self.n:
            return None
        obs0, action0 = self.window[0][:2]
        n_cars = len(obs0)
        total = np.zeros(n_cars, np.float32)
        steps = np.zeros(n_cars, np.float32)
        final_obs = np.empty_like(obs0)
        final_term = np.zeros(n_cars, np.float32)
        open_ = np.ones(n_cars, bool)  # no episode end yet between the first tick and this one
        for j, (_, _, r, term, d, nxt) in enumerate(self.window):
            total += open_ * self.gamma**j * r
            steps += open_
            final_obs[open_] = nxt[open_]
            final_term[open_] = term[open_]
            open_ &= ~d
        return obs0, action0, total, steps, final_obs, final_term


def plain_gradient_step(recipe: Recipe, qnet, target, optimizer, loss_fn, batch) -> None:
    """One DQN update as a user would write it, with the recipe's target network and double DQN."""
    s, a, r, steps, s_next, terminated = batch
    q = qnet(s).gather(1, a[:, None]).squeeze(1)
    with torch.no_grad():
        bootstrap = target if recipe.loss.target_update != "none" else qnet
        if recipe.loss.double_dqn:
            best = qnet(s_next).argmax(1, keepdim=True)
            next_q = bootstrap(s_next).gather(1, best).squeeze(1)
        else:
            next_q = bootstrap(s_next).max(1).values
    loss = loss_fn(q, r + recipe.loss.gamma**steps * (1 - terminated) * next_q)
    optimizer.zero_grad(set_to_none=True)
    loss.backward()
    optimizer.step()


def _plain_nets(recipe: Recipe):
    qnet = make_qnet(5, 3, recipe.agent.hidden)
    target = make_qnet(5, 3, recipe.agent.hidden)
    target.load_state_dict(qnet.state_dict())
    optimizer = torch.optim.Adam(qnet.parameters(), lr=recipe.optim.lr)
    loss_fn = torch.nn.functional.smooth_l1_loss if recipe.loss.loss_function == "smooth_l1" \
        else torch.nn.functional.mse_loss
    return qnet, target, optimizer, loss_fn


def _plain_actions(recipe: Recipe, qnet, obs: np.ndarray) -> np.ndarray:
    with torch.no_grad():
        q = qnet(torch.from_numpy(obs))
        return torch.multinomial(torch.softmax(recipe.agent.softmax_beta * q, -1), 1) \
            .squeeze(1).numpy()


def plain_loop(recipe: Recipe, seconds: float) -> float:
    """The same DQN in plain PyTorch; returns car-ticks per second over ``seconds`` of training
    from when learning has started."""
    if recipe.agent.exploration != "softmax":
        raise SystemExit("the plain loop explores with softmax(beta Q) only")
    cars = recipe.collector.envs
    world = make_batch_world(parse_env_table(recipe.env), cars)
    obs, _ = world.reset(seed=recipe.seed)
    qnet, target, optimizer, loss_fn = _plain_nets(recipe)
    memory = PlainMemory(recipe.buffer.size)
    n_step = PlainNStep(recipe.loss.n_steps, recipe.loss.gamma)
    tick = updates = 0
    owed = 0.0
    started = start_tick = None
    while started is None or time.perf_counter() - started < seconds:
        actions = _plain_actions(recipe, qnet, obs)
        next_obs, reward, terminated, truncated, _ = world.step(actions)
        done = terminated | truncated
        remembered = n_step.add(obs, actions, reward, terminated, done, next_obs)
        if remembered is not None:
            memory.add(*remembered)
        obs = world.reset(mask=done)[0] if done.any() else next_obs
        tick += cars
        if memory.stored > recipe.buffer.learning_starts:
            if started is None:
                started, start_tick = time.perf_counter(), tick
            owed += cars * recipe.optim.replay_ratio
            for _ in range(int(owed + 1e-9)):
                batch = memory.sample(recipe.buffer.batch_size)
                plain_gradient_step(recipe, qnet, target, optimizer, loss_fn, batch)
                updates += 1
                owed -= 1
                if recipe.loss.target_update == "hard" and \
                        updates % (recipe.loss.target_update_interval + 1) == 0:
                    target.load_state_dict(qnet.state_dict())
    world.close()
    return (tick - start_tick) / (time.perf_counter() - started)


def our_loop(recipe: Recipe, seconds: float) -> float:
    """``Learner.step`` for ``seconds`` from when learning has started; car-ticks per second."""
    with tempfile.TemporaryDirectory() as tmp:
        learner = Learner(recipe, Path(tmp) / "run")
        while len(learner.memory) <= recipe.buffer.learning_starts:
            learner.step()
        start_tick, started = learner.progress.tick, time.perf_counter()
        while time.perf_counter() - started < seconds:
            learner.step()
        rate = (learner.progress.tick - start_tick) / (time.perf_counter() - started)
        learner.collector.shutdown()
    return rate


def compare(recipe: Recipe, seconds: float, repeats: int) -> tuple[float, float]:
    """Best of ``repeats`` of each loop, taken in turn: (ours, plain) car-ticks per second."""
    ours = plain = 0.0
    for _ in range(repeats):
        ours = max(ours, our_loop(recipe, seconds))
        plain = max(plain, plain_loop(recipe, seconds))
    return ours, plain


def _ms_per_call(fn, calls: int = 50) -> float:
    fn()  # warm up
    started = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - started) / calls * 1e3


def _gradient_step(loss_of, optimizer):
    def run():
        loss = loss_of()
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
    return run


def _random_sample(recipe: Recipe, n: int) -> TensorDict:
    """A batch of ``n`` made-up transitions with the memory's keys."""
    return TensorDict({
        "observation": torch.rand(n, 5), "action": torch.randint(3, (n,)),
        "steps_to_next_obs": torch.full((n, 1), recipe.loss.n_steps),
        "next": {"observation": torch.rand(n, 5), "reward": torch.randn(n, 1),
                 "done": torch.zeros(n, 1, dtype=torch.bool),
                 "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])


def losses(recipe: Recipe, batch_sizes: list[int]) -> list[dict]:
    """ms per gradient step (loss, backward, Adam) of TorchRL's DQNLoss, LeanDQNLoss, plain."""
    from torchrl.data import Categorical
    from torchrl.objectives import DQNLoss

    cfg = recipe.loss
    print(f"\nms per gradient step ({cfg.loss_function}, double DQN {cfg.double_dqn}, target "
          f"{cfg.target_update}): {'batch':>6s} {'DQNLoss':>8s} {'lean':>8s} {'plain':>8s}")
    rows = []
    for n in batch_sizes:
        sample = _random_sample(recipe, n)
        qnet, target, optimizer, loss_fn = _plain_nets(recipe)
        torchrl_loss = DQNLoss(make_actor(qnet, Categorical(3)), loss_function=cfg.loss_function,
                               delay_value=cfg.target_update != "none",
                               double_dqn=cfg.double_dqn, action_space=Categorical(3))
        torchrl_loss.make_value_estimator(gamma=cfg.gamma)
        lean = LeanDQNLoss(qnet, cfg)

        nxt = sample["next"]
        plain_batch = (sample["observation"], sample["action"], nxt["reward"].squeeze(-1),
                       sample["steps_to_next_obs"].squeeze(-1).float(), nxt["observation"],
                       nxt["terminated"].squeeze(-1).float())
        timed = [_ms_per_call(_gradient_step(lambda s=sample, m=torchrl_loss: m(s)["loss"],
                                             optimizer), 100),
                 _ms_per_call(_gradient_step(lambda s=sample, m=lean: m(s), optimizer), 100),
                 _ms_per_call(partial(plain_gradient_step, recipe, qnet, target, optimizer,
                                      loss_fn, plain_batch), 100)]
        print(f"{'':78s} {n:>6d} {timed[0]:>8.3f} {timed[1]:>8.3f} {timed[2]:>8.3f}")
        rows.append({"batch": n, "dqn_loss_ms": timed[0], "lean_ms": timed[1],
                     "plain_ms": timed[2]})
    return rows


def threads(recipe: Recipe, batch_sizes: list[int]) -> list[dict]:
    """ms per gradient step of LeanDQNLoss with 1 and 2 torch threads (the recipe's ``threads``)."""
    print("\nms per gradient step (LeanDQNLoss, backward, Adam), best of 3: batch, 1 thread, "
          "2 threads")
    rows = []
    for n in batch_sizes:
        sample = _random_sample(recipe, n)
        qnet, _, optimizer, _ = _plain_nets(recipe)
        lean = LeanDQNLoss(qnet, recipe.loss)
        step = _gradient_step(lambda s=sample, m=lean: m(s), optimizer)
        timed = {1: [], 2: []}
        for _ in range(3):
            for count, times in timed.items():
                torch.set_num_threads(count)
                times.append(_ms_per_call(step, 100))
        print(f"  {n:>6d} {min(timed[1]):>8.3f} {min(timed[2]):>8.3f}", flush=True)
        rows.append({"batch": n, "one_thread_ms": min(timed[1]),
                     "two_threads_ms": min(timed[2])})
    torch.set_num_threads(1)
    return rows


def parts(recipe: Recipe) -> None:
    """Our ms per call of each piece of one training step, for the recipe's batch of cars."""
    with tempfile.TemporaryDirectory() as tmp:
        learner = Learner(recipe, Path(tmp) / "run")
        enough = max(recipe.buffer.learning_starts, 2 * recipe.buffer.batch_size)
        while len(learner.memory) <= enough:
            learner.step()
        per_car = next(learner._batches)
        keys = (*MEMORY_KEYS, *N_STEP_KEYS) if learner.n_step_returns else MEMORY_KEYS
        rows = per_car.reshape(-1, per_car.shape[-1])
        transitions = (learner.n_step_returns.inv(rows) if learner.n_step_returns else rows)
        transitions = transitions.reshape(-1).select(*keys)
        sample = learner.memory.sample(recipe.buffer.batch_size)

        def update():
            loss = learner.loss_module(sample)
            learner.optimizer.zero_grad(set_to_none=True)
            loss.backward()
            learner.optimizer.step()

        pieces = {"collect a batch (collector, batch world, policy)":
                  lambda: next(learner._batches)}
        if learner.n_step_returns:
            pieces["n-step returns (MultiStepTransform.inv)"] = \
                lambda: learner.n_step_returns.inv(rows)
        pieces |= {"remember it (replay buffer extend)": lambda: learner.memory.extend(transitions),
                   "sample a batch": lambda: learner.memory.sample(recipe.buffer.batch_size),
                   "gradient step (LeanDQNLoss, backward, Adam)": update}
        print(f"\n{recipe.name}, {recipe.collector.envs} cars, batch {recipe.buffer.batch_size}: "
              f"ms per call")
        for name, fn in pieces.items():
            print(f"  {name:52s} {_ms_per_call(fn):>8.3f}")
        learner.collector.shutdown()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--recipe", default="task1_fast")
    parser.add_argument("--cars", nargs="+", type=int, default=[1, 16, 256, 1024])
    parser.add_argument("--seconds", type=float, default=1.0,
                        help="how long each loop trains for each car count")
    parser.add_argument("--repeats", type=int, default=2, help="best of N, alternating loops")
    parser.add_argument("--set", action="append", default=[], help="recipe override")
    parser.add_argument("--losses", action="store_true",
                        help="also time one gradient step of DQNLoss, LeanDQNLoss and plain")
    parser.add_argument("--threads", action="store_true",
                        help="also time one gradient step with 1 and 2 torch threads")
    parser.add_argument("--parts", action="store_true",
                        help="also time each piece of our training step")
    add_results_argument(parser, "overhead")
    args = parser.parse_args()
    torch.set_num_threads(1)
    quiet = ["logger.progress=false", "logger.save_every=100000000", "logger.eval_every=0",
             "logger.log_every=100000000", "total_ticks=1000000000"]
    base = load_recipe(args.recipe, [*quiet, *args.set])
    print(f"{args.recipe}: replay ratio {base.optim.replay_ratio}, batch "
          f"{base.buffer.batch_size}, {base.loss.n_steps}-step returns, one thread")
    print(f"{'cars':>5s} {'ours car-ticks/s':>17s} {'plain car-ticks/s':>18s} {'ratio':>6s}")
    rows = []
    for cars in args.cars:
        recipe = load_recipe(args.recipe, [*quiet, f"collector.envs={cars}",
                                           f"collector.frames_per_batch={cars}", *args.set])
        ours, plain = compare(recipe, args.seconds, args.repeats)
        print(f"{cars:>5d} {ours:>17,.0f} {plain:>18,.0f} {ours / plain:>6.2f}", flush=True)
        rows.append({"cars": cars, "as_shipped": False, "ours_car_ticks_per_s": ours,
                     "plain_car_ticks_per_s": plain, "ratio": ours / plain})
    ours, plain = compare(base, args.seconds, args.repeats)
    rows.append({"cars": base.collector.envs, "as_shipped": True, "ours_car_ticks_per_s": ours,
                 "plain_car_ticks_per_s": plain, "ratio": ours / plain})
    goals = [f">= {GOAL_RATE:,} car-ticks/s {'met' if ours >= GOAL_RATE else 'NOT met'}",
             f"ratio >= {GOAL_RATIO} {'met' if ours / plain >= GOAL_RATIO else 'NOT met'}"]
    print(f"\n{args.recipe} as it is ({base.collector.envs} cars, "
          f"{base.collector.frames_per_batch} ticks a batch): ours {ours:,.0f}, plain "
          f"{plain:,.0f} car-ticks/s, ratio {ours / plain:.2f}; goals: {', '.join(goals)}",
          flush=True)
    extra = {}
    if args.losses:
        extra["losses"] = losses(base, [100, 1024, 4096])
    if args.threads:
        extra["threads"] = threads(base, [512, 1024, 4096])
    write_results(args.results, "overhead", rows,
                  notes=f"recipe {args.recipe}; training car-ticks/s, evaluation excluded; each "
                  f"loop trains {args.seconds:g} s once learning starts, best of {args.repeats}, "
                  "the loops alternating in one run",
                  recipe=args.recipe, goals={"car_ticks_per_s": GOAL_RATE, "ratio": GOAL_RATIO},
                  **extra)
    if args.parts:
        for cars in args.cars:
            parts(load_recipe(args.recipe, [*quiet, f"collector.envs={cars}",
                                            f"collector.frames_per_batch={cars}", *args.set]))


if __name__ == "__main__":
    main()

"""The DQN training loop, shared by every backend: read it top to bottom.

collect a batch of ticks -> remember it -> a few gradient steps on random batches of memory ->
move the target network -> log, evaluate, save. The pieces are TorchRL's: a collector
(``Collector`` in this process, ``MultiSyncCollector`` over worker processes), a
``TensorDictReplayBuffer`` on ``LazyTensorStorage``, ``DQNLoss`` and its target-network updater.
"""

from __future__ import annotations

import dataclasses
import random
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch.nn.utils import clip_grad_norm_
from torchrl.collectors import Collector, MultiSyncCollector
from torchrl.data import (
    LazyTensorStorage,
    RandomSampler,
    TensorDictPrioritizedReplayBuffer,
    TensorDictReplayBuffer,
)

from traffic_dqn.config import ConfigError
from traffic_dqn.io import atomic_write_text
from traffic_dqn.training.agent import make_actor, make_exploring_policy, make_loss, make_qnet
from traffic_dqn.training.brain import (
    BrainError,
    check_brain_fits,
    load_brain,
    load_qnet_state,
    save_brain,
)
from traffic_dqn.training.envs import (
    ONE_PER_PROCESS,
    DrivingBatchEnv,
    EnvSpec,
    env_factory,
    parse_env_table,
)
from traffic_dqn.training.evaluate import EvalResult, greedy_rollout
from traffic_dqn.training.metrics import (
    EVAL_COLUMNS,
    METRIC_COLUMNS,
    CsvLog,
    ScoreWindow,
    plot_reward_curve,
)
from traffic_dqn.training.recipe import BufferConfig, Recipe, recipe_from_dict, to_toml

#: what the replay memory keeps of each tick (the logging keys are left out)
MEMORY_KEYS = (
    "observation",
    "action",
    ("next", "observation"),
    ("next", "reward"),
    ("next", "done"),
    ("next", "terminated"),
)


class DistinctSampler(RandomSampler):
    """Uniform batches of distinct transitions, like the original's ``random.sample``."""

    def sample(self, storage, batch_size: int):
        n = len(storage)
        if n < batch_size:
            return super().sample(storage, batch_size)
        index = torch.randint(n, (batch_size,)).unique()
        while len(index) < batch_size:  # redraw the few duplicates; cheap when n >> batch_size
            extra = torch.randint(n, (batch_size - len(index),))
            index = torch.cat([index, extra]).unique()
        return index, {}


def make_buffer(cfg: BufferConfig) -> TensorDictReplayBuffer:
    storage = LazyTensorStorage(cfg.size)
    if cfg.prioritized:
        return TensorDictPrioritizedReplayBuffer(
            alpha=cfg.alpha, beta=cfg.beta, storage=storage, batch_size=cfg.batch_size,
            priority_key="td_error",
        )
    sampler = DistinctSampler() if cfg.distinct else RandomSampler()
    return TensorDictReplayBuffer(storage=storage, sampler=sampler, batch_size=cfg.batch_size)


def make_collector(recipe: Recipe, spec: EnvSpec, policy, first_env: DrivingBatchEnv | None):
    cfg = recipe.collector
    if cfg.workers == 1:
        return Collector(first_env, policy, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                         auto_register_policy_transforms=False)
    # One process per worker (libsumo runs one simulation per process); seeds kept apart.
    factories = [
        env_factory(spec, cfg.envs, recipe.seed + 1000 * w) for w in range(cfg.workers)
    ]
    return MultiSyncCollector(
        factories, policy, frames_per_batch=cfg.frames_per_batch, total_frames=-1
    )


@dataclasses.dataclass
class Progress:
    """Counters that a run carries across saves and ``--resume``."""

    tick: int = 0
    updates: int = 0
    sim_seconds: float = 0.0
    wall_seconds: float = 0.0
    goals_reached: int = 0
    ticks_on_obstacle: int = 0
    collisions: int = 0


def train(
    recipe: Recipe,
    run_dir: str | Path,
    resume: bool = False,
    on_eval: Callable[[int, EvalResult], bool] | None = None,
    origin: dict[str, Any] | None = None,
    init_brain: str | Path | None = None,
) -> Path:
    """Train ``recipe`` into ``run_dir``; returns the brain's path.

    ``on_eval(tick, result)`` sees each evaluation and may return True to stop early.
    ``init_brain`` starts from another run's network (transfer); ``origin`` is recorded with it.
    """
    run_dir = Path(run_dir)
    brain_path = run_dir / "brain.pt"
    spec = parse_env_table(recipe.env)
    torch.manual_seed(recipe.seed)
    random.seed(recipe.seed)
    np.random.seed(recipe.seed)

    # --- env, network, policy, loss: all sized from the env's specs --------------------------
    first_env = (
        DrivingBatchEnv(spec, recipe.collector.envs, recipe.seed)
        if recipe.collector.workers == 1
        else None
    )
    probe = first_env or DrivingBatchEnv(spec, 1, recipe.seed)
    n_inputs = probe.observation_spec["observation"].shape[-1]
    action_spec = probe.action_spec_unbatched
    n_actions = int(action_spec.n)
    if first_env is None:
        probe.close()  # workers build their own; libsumo allows one simulation per process

    qnet = make_qnet(n_inputs, n_actions, recipe.agent.hidden)
    actor = make_actor(qnet, action_spec)
    policy, egreedy = make_exploring_policy(actor, action_spec, recipe.agent)
    loss_module, target_updater = make_loss(actor, action_spec, recipe.loss)
    optimizer = torch.optim.Adam(loss_module.parameters(), lr=recipe.optim.lr)
    memory = make_buffer(recipe.buffer)

    progress = Progress()
    window = ScoreWindow(recipe.logger.score_window)
    metrics = CsvLog(run_dir / "metrics.csv", METRIC_COLUMNS)
    evals = CsvLog(run_dir / "eval.csv", EVAL_COLUMNS)
    if resume:
        brain = load_brain(brain_path)
        check_brain_fits(brain, brain_path, n_inputs, n_actions, spec.label)
        load_qnet_state(qnet, brain, brain_path)
        loss_module.load_state_dict(brain["loss"])
        optimizer.load_state_dict(brain["optimizer"])
        progress = Progress(**brain["progress"])
        window.add(np.asarray(brain["score_rewards"]), np.asarray(brain["score_terms"], int))
        origin = brain.get("origin")
        metrics.drop_after(progress.tick)
        evals.drop_after(progress.tick)
    else:
        if brain_path.exists():
            raise ConfigError(
                f"{run_dir} already holds a run: continue it with --resume, or choose another "
                f"run name (--name) so that nothing saved is overwritten"
            )
        metrics.rows, evals.rows = [], []
        if init_brain is not None:
            brain = load_brain(init_brain)
            check_brain_fits(brain, init_brain, n_inputs, n_actions, spec.label)
            if tuple(brain["hidden"]) != tuple(recipe.agent.hidden):
                raise BrainError(
                    f"{init_brain} has hidden layers {list(brain['hidden'])}, the recipe "
                    f"{list(recipe.agent.hidden)}: set agent.hidden to match"
                )
            load_qnet_state(qnet, brain, init_brain)
            if target_updater is not None:
                target_updater.init_()
    run_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(run_dir / "config.toml", to_toml(recipe.to_dict()))

    def save() -> None:
        save_brain(brain_path, {
            "qnet": qnet.state_dict(),
            "hidden": list(recipe.agent.hidden),
            "n_inputs": n_inputs,
            "n_actions": n_actions,
            "loss": loss_module.state_dict(),
            "optimizer": optimizer.state_dict(),
            "tick": progress.tick,
            "progress": dataclasses.asdict(progress),
            "score_rewards": window.ordered()[0],
            "score_terms": window.ordered()[1],
            "recipe": recipe.to_dict(),
            "env": spec.label,
            "origin": origin,
        })
        metrics.flush()
        evals.flush()
        if metrics.rows:
            plot_reward_curve(metrics.rows, f"{recipe.name} ({spec.label}, {recipe.preset})",
                              run_dir / "reward_curve.png")

    collector = make_collector(recipe, spec, policy, first_env)
    bar = _progress_bar(recipe, progress.tick)
    cars = recipe.collector.envs * recipe.collector.workers
    last_log = last_save = last_eval = progress.tick
    losses: list[torch.Tensor] = []
    since_row = {"tick": progress.tick, "wall": progress.wall_seconds}

    def log_row() -> None:
        rate = (progress.tick - since_row["tick"]) / max(
            progress.wall_seconds - since_row["wall"], 1e-9)
        since_row.update(tick=progress.tick, wall=progress.wall_seconds)
        metrics.append({
            "tick": progress.tick,
            "time/sim_seconds": progress.sim_seconds,
            "time/wall_seconds": progress.wall_seconds,
            "time/ticks_per_second": rate,
            "reward/score": window.score(),
            **{f"reward/share_{t}": s for t, s in window.shares().items()},
            "task/goals_reached": progress.goals_reached,
            "task/ticks_on_obstacle": progress.ticks_on_obstacle,
            "task/collisions": progress.collisions,
            "loss/td": float(torch.stack(losses).mean()) if losses else float("nan"),
        })
        losses.clear()
        bar.set_postfix(score=f"{window.score():+.3f}", goals=progress.goals_reached,
                        tps=f"{rate:,.0f}", refresh=False)

    stop = False
    try:
        started = time.perf_counter()  # training time: collection and learning, not evaluation
        for batch in collector:
            # --- remember what the cars did --------------------------------------------------
            batch = batch.reshape(-1)
            progress.tick += batch.numel()
            nxt = batch["next"]
            window.add(nxt["reward"].reshape(-1).numpy(), nxt["reward_term"].reshape(-1).numpy())
            progress.goals_reached += int(nxt["goal_reached"].sum())
            progress.ticks_on_obstacle += int((nxt["reward_term"] == 0).sum())
            progress.collisions += int(nxt["collision"].sum())
            progress.sim_seconds += float(nxt["sim_seconds"].sum()) / cars
            memory.extend(batch.select(*MEMORY_KEYS))
            if egreedy is not None:
                egreedy.step(batch.numel())

            # --- learn: a few gradient steps on random batches of memory ---------------------
            if len(memory) > recipe.buffer.learning_starts:
                for _ in range(recipe.optim.updates_per_batch):
                    sample = memory.sample()
                    loss = loss_module(sample)["loss"]
                    optimizer.zero_grad(set_to_none=True)
                    loss.backward()
                    if recipe.optim.max_grad_norm > 0:
                        clip_grad_norm_(qnet.parameters(), recipe.optim.max_grad_norm)
                    optimizer.step()
                    if recipe.buffer.prioritized:
                        memory.update_tensordict_priority(sample)
                    if target_updater is not None:
                        target_updater.step()
                    progress.updates += 1
                    losses.append(loss.detach())
                if recipe.collector.workers > 1:
                    collector.update_policy_weights_()
            progress.wall_seconds += time.perf_counter() - started

            # --- log, evaluate, save ---------------------------------------------------------
            if progress.tick - last_log >= recipe.logger.log_every:
                last_log = progress.tick
                log_row()
            every = recipe.logger.eval_every
            if every and progress.tick - last_eval >= every:
                last_eval = progress.tick
                shared_env = _shared_gym_env(first_env)
                result = greedy_rollout(qnet, spec, recipe.logger.eval_ticks, seed=recipe.seed,
                                        env=shared_env)
                if shared_env is not None:
                    collector.reset()  # the evaluation drove the collector's own car
                evals.append(result.row(progress.tick))
                if on_eval is not None and on_eval(progress.tick, result):
                    stop = True
            if progress.tick - last_save >= recipe.logger.save_every:
                last_save = progress.tick
                save()
            bar.update(progress.tick - bar.n)
            if stop or progress.tick >= recipe.total_ticks:
                break
            started = time.perf_counter()
    except KeyboardInterrupt:
        bar.write(f"interrupted at tick {progress.tick:,}: saving {brain_path}")
    finally:
        bar.close()
        if progress.tick > (metrics.rows[-1]["tick"] if metrics.rows else 0):
            log_row()  # the last, partial interval
        save()
        collector.shutdown()
    return brain_path


def _shared_gym_env(first_env: DrivingBatchEnv | None):
    """The Gymnasium env to evaluate in: the collector's own one for one-per-process backends."""
    if first_env is not None and first_env.spec_.backend in ONE_PER_PROCESS:
        return first_env.envs[0]
    return None


def _progress_bar(recipe: Recipe, start: int):
    from tqdm import tqdm

    return tqdm(total=recipe.total_ticks, initial=start, unit="tick", unit_scale=True,
                disable=not recipe.logger.progress, desc=recipe.name, dynamic_ncols=True,
                mininterval=1.0)


def recipe_of_run(run_dir: str | Path) -> Recipe:
    """The resolved recipe a run was started with (its ``config.toml``)."""
    import tomllib

    path = Path(run_dir) / "config.toml"
    if not path.is_file():
        raise ConfigError(f"{run_dir} is not a run folder: it has no config.toml")
    return recipe_from_dict(tomllib.loads(path.read_text()), where=str(path))

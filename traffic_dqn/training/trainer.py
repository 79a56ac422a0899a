"""The DQN training loop, shared by every backend: read it top to bottom.

collect a batch of ticks -> remember it -> a few gradient steps on random batches of memory ->
move the target network -> log, evaluate, save. The pieces are TorchRL's: a collector
(``Collector`` in this process, ``MultiSyncCollector`` over worker processes), a
``TensorDictReplayBuffer`` on ``LazyTensorStorage`` (fed n-step returns by ``MultiStepTransform``
when ``loss.n_steps`` > 1), and DQN's loss with TorchRL's TD(0) return estimator
(:class:`~traffic_dqn.training.agent.LeanDQNLoss`).
"""

from __future__ import annotations

import dataclasses
import logging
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
    TensorSpec,
)
from torchrl.envs.transforms import MultiStepTransform
from torchrl.record.loggers import get_logger

from traffic_dqn.backends import EnvSpec, parse_env_table
from traffic_dqn.config import ConfigError, read_toml
from traffic_dqn.driving import TRAFFIC_REWARD_TERMS
from traffic_dqn.io import atomic_write_text
from traffic_dqn.training import brain as brains
from traffic_dqn.training.agent import LeanDQNLoss, make_actor, make_exploring_policy, make_qnet
from traffic_dqn.training.envs import DrivingBatchEnv, EnvFactory
from traffic_dqn.training.eval_process import EvaluationProcess
from traffic_dqn.training.evaluate import DrivingCounts, EvalResult, GreedyDriver
from traffic_dqn.training.footprint import check_runnable
from traffic_dqn.training.metrics import (
    EVAL_COLUMNS,
    METRIC_COLUMNS,
    CsvLog,
    ScoreWindow,
    plot_reward_curve,
)
from traffic_dqn.training.recipe import (
    BufferConfig,
    LossConfig,
    OptimConfig,
    Recipe,
    recipe_from_dict,
    to_toml,
)
from traffic_dqn.training.run_folder import RunFolder
from traffic_dqn.training.stopping import blocked_in_new_processes, stop_between_steps

# TorchRL logs each storage it initialises at INFO level on stdout: noise in a progress bar.
logging.getLogger("torchrl").setLevel(logging.WARNING)

#: what the replay memory keeps of each tick (the logging keys are left out)
MEMORY_KEYS = (
    "observation",
    "action",
    ("next", "observation"),
    ("next", "reward"),
    ("next", "done"),
    ("next", "terminated"),
)
#: what n-step returns add: how many ticks ahead ("next", "observation") lies
N_STEP_KEYS = ("steps_to_next_obs",)
#: the most transitions drawn from memory in one call (several batches at once)
SAMPLE_ROWS = 65_536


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


def make_buffer(cfg: BufferConfig, device: torch.device | str = "cpu") -> TensorDictReplayBuffer:
    """The replay memory; ``sample(n)`` draws n transitions (the learner draws several batches
    of ``cfg.batch_size`` at once, so the buffer keeps no batch size of its own)."""
    storage = LazyTensorStorage(cfg.size, device=device)
    if cfg.prioritized:
        return TensorDictPrioritizedReplayBuffer(
            alpha=cfg.alpha, beta=cfg.beta, storage=storage, priority_key="td_error",
        )
    sampler = DistinctSampler() if cfg.distinct else RandomSampler()
    return TensorDictReplayBuffer(storage=storage, sampler=sampler)


def draw_batches(memory: TensorDictReplayBuffer, cfg: BufferConfig, count: int):
    """``count`` batches of ``cfg.batch_size`` transitions from ``memory``, one after another.

    Uniform batches with repeats are drawn many at a time, in calls of up to :data:`SAMPLE_ROWS`
    transitions split into batches: the very transitions of one call per batch (nothing is
    written in between, and the sampler's one ``randint`` draws the same indices as several),
    for a fraction of TorchRL's cost per call. Prioritized batches (each gradient step changes
    the priorities) and distinct ones come one call at a time, as they are needed.
    """
    if cfg.prioritized or cfg.distinct:
        for _ in range(count):
            yield memory.sample(cfg.batch_size)
        return
    per_call = max(1, SAMPLE_ROWS // cfg.batch_size)
    while count > 0:
        drawn = min(count, per_call)
        yield from memory.sample(drawn * cfg.batch_size).split(cfg.batch_size)
        count -= drawn


def resolve_device(name: str) -> torch.device:
    """The recipe's ``device``: ``auto`` is a CUDA GPU where one is visible, else the CPU."""
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise ConfigError("device = 'cuda', but torch sees no CUDA GPU here: set device = 'cpu' "
                          "or 'auto' (--set device=auto)")
    return torch.device(name)


def make_collector(recipe: Recipe, spec: EnvSpec, policy, first_env: DrivingBatchEnv | None):
    cfg = recipe.collector
    if cfg.backend == "ray":
        from traffic_dqn.training.distributed import make_ray_collector

        return make_ray_collector(recipe, spec, policy)
    # The cars step on the CPU; on a GPU the policy runs there and batches are stored there.
    devices = {} if recipe.device == "cpu" else {
        "env_device": "cpu", "policy_device": resolve_device(recipe.device),
        "storing_device": resolve_device(recipe.device)}
    if cfg.workers == 1:
        # No trajectory ids: nothing here reads them, and they cost up to 0.2 ms a call.
        return Collector(first_env, policy, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                         auto_register_policy_transforms=False, track_traj_ids=False, **devices)
    # One process per worker (libsumo runs one simulation per process); seeds kept apart.
    factories = [
        EnvFactory(spec, cfg.envs, recipe.seed + 1000 * w) for w in range(cfg.workers)
    ]
    with blocked_in_new_processes():  # a terminal's Ctrl-C reaches the workers too: ours to stop
        return MultiSyncCollector(
            factories, policy, frames_per_batch=cfg.frames_per_batch, total_frames=-1, **devices
        )


def seed_everything(recipe: Recipe) -> None:
    """torch's CPU threads, and the seed of torch's, Python's and numpy's generators."""
    torch.set_num_threads(recipe.threads)
    torch.manual_seed(recipe.seed)
    random.seed(recipe.seed)
    np.random.seed(recipe.seed)


def make_env(recipe: Recipe, spec: EnvSpec) -> DrivingBatchEnv | None:
    """The batch env of this process's cars; None when worker processes (or Ray actors)
    build their own."""
    cfg = recipe.collector
    if cfg.workers == 1 and cfg.backend == "local":
        return DrivingBatchEnv(spec, cfg.envs, recipe.seed)
    return None


def env_sizes(recipe: Recipe, spec: EnvSpec, env: DrivingBatchEnv | None) -> tuple[int, TensorSpec]:
    """The observation's width and one car's action spec, read from ``env``, or from a
    one-car env made for it and closed (libsumo allows one simulation per process)."""
    probe = env or DrivingBatchEnv(spec, 1, recipe.seed)
    n_inputs = probe.observation_spec["observation"].shape[-1]
    action_spec = probe.action_spec_unbatched
    if env is None:
        probe.close()
    return n_inputs, action_spec


def make_loss(qnet: torch.nn.Module, cfg: LossConfig, device: torch.device) -> LeanDQNLoss:
    return LeanDQNLoss(qnet, cfg).to(device)


def make_optimizer(qnet: torch.nn.Module, cfg: OptimConfig) -> torch.optim.Adam:
    return torch.optim.Adam(qnet.parameters(), lr=cfg.lr)


def make_n_step_returns(cfg: LossConfig) -> MultiStepTransform | None:
    """Turns each car's ticks into n-step transitions (None for one-step targets)."""
    return MultiStepTransform(cfg.n_steps, cfg.gamma) if cfg.n_steps > 1 else None


def make_logger(recipe: Recipe, run_dir: Path):
    """TorchRL's logger of ``logger.backend`` in ``run_dir/logs`` (None: metrics.csv only)."""
    if recipe.logger.backend == "none":
        return None
    return get_logger(recipe.logger.backend, logger_name=str(run_dir / "logs"),
                      experiment_name=recipe.name)


def make_evaluation(recipe: Recipe,
                    spec: EnvSpec) -> tuple[EvaluationProcess | None, GreedyDriver | None]:
    """What drives the greedy evaluations: one of an evaluation process and a driver here.

    libsumo runs one simulation per process, which the training cars may hold: such a backend
    evaluates in a process of its own (started at the first evaluation)."""
    if spec.declared.one_per_process:
        return EvaluationProcess(spec.for_evaluation(), recipe.logger.eval_ticks, recipe.seed), None
    return None, GreedyDriver(spec.for_evaluation())


@dataclasses.dataclass
class Progress(DrivingCounts):
    """Counters that a run carries across saves and ``--resume`` (a brain's ``progress``):
    the cars' :class:`.evaluate.DrivingCounts` and these."""

    tick: int = 0
    updates: int = 0
    sim_seconds: float = 0.0
    wall_seconds: float = 0.0

    @classmethod
    def from_brain(cls, saved: dict[str, Any], path: str | Path = "the brain") -> Progress:
        saved = dict(saved)
        if "collisions" in saved:  # the name in brains saved before ticks_touching
            saved["ticks_touching"] = saved.pop("collisions")
        unknown = set(saved) - {f.name for f in dataclasses.fields(cls)}
        if unknown:
            raise brains.BrainError(f"{path} has unknown progress counters {sorted(unknown)}: "
                                    f"was it saved by another program? Start a new run from it")
        return cls(**saved)


class Learner:
    """One DQN agent learning in one backend, a batch of ticks per :meth:`step`.

    :func:`train` calls ``step()`` until the recipe's ticks are done; the interactive app calls it
    once per frame. ``on_eval(tick, result)`` sees each evaluation and may return True to stop.
    ``init_brain`` starts from another run's network (transfer); ``origin`` is recorded with it.
    The pieces come from the ``make_*`` factories above, in this order (the order in which they
    draw from the seeded random generators).
    """

    def __init__(
        self,
        recipe: Recipe,
        run_dir: str | Path,
        *,
        resume: bool = False,
        on_eval: Callable[[int, EvalResult], bool] | None = None,
        origin: dict[str, Any] | None = None,
        init_brain: str | Path | None = None,
    ) -> None:
        check_runnable(recipe)
        self.recipe = recipe
        self.run_dir = Path(run_dir)
        self.brain_path = self.run_dir / "brain.pt"
        self.on_eval = on_eval
        self.origin = origin
        self.spec = spec = parse_env_table(recipe.env)
        seed_everything(recipe)

        # --- env, network, policy, loss: all sized from the env's specs ----------------------
        self.env = make_env(recipe, spec)
        self.n_inputs, action_spec = env_sizes(recipe, spec, self.env)
        self.n_actions = int(action_spec.n)
        self.device = resolve_device(recipe.device)
        self.qnet = make_qnet(self.n_inputs, self.n_actions, recipe.agent.hidden).to(self.device)
        actor = make_actor(self.qnet, action_spec)
        policy, self.egreedy = make_exploring_policy(self.qnet, actor, action_spec, recipe.agent)
        self.loss_module = make_loss(self.qnet, recipe.loss, self.device)
        self.optimizer = make_optimizer(self.qnet, recipe.optim)
        self.memory = make_buffer(recipe.buffer, self.device)
        self.n_step_returns = make_n_step_returns(recipe.loss)

        # --- counters and logs: a resumed run's from its brain -------------------------------
        self.progress = Progress()
        self.window = ScoreWindow(recipe.logger.score_window, spec.declared.reward_terms)
        self.metrics = CsvLog(self.run_dir / "metrics.csv", METRIC_COLUMNS)
        self.evals = CsvLog(self.run_dir / "eval.csv", EVAL_COLUMNS)
        self._open_run_folder(resume, init_brain)
        self.logger = make_logger(recipe, self.run_dir)

        # --- the cars' collector, the evaluation, and where the loop stands ------------------
        self.collector = make_collector(recipe, spec, policy, self.env)
        self._evaluation_process, self._greedy_driver = make_evaluation(recipe, spec)
        self._batches = iter(self.collector)
        self._cars = recipe.collector.envs * recipe.collector.workers
        self._obstacle_index = spec.declared.obstacle_index
        self._last = dict.fromkeys(("log", "eval", "save"), self.progress.tick)
        self._since_row = {"tick": self.progress.tick, "wall": self.progress.wall_seconds}
        self._losses: list[torch.Tensor] = []
        self._updates_owed = 0.0  # replay_ratio's fraction of a gradient step, carried over
        self.stopped = False

    def _open_run_folder(self, resume: bool, init_brain: str | Path | None) -> None:
        """Resume from the folder's brain, or check that the folder holds no run (and start
        from ``init_brain``'s network if given); then write the resolved recipe there."""
        if resume:
            self._restore(self.brain_path)
        else:
            if self.brain_path.exists():
                raise ConfigError(
                    f"{self.run_dir} already holds a run: continue it with --resume, or choose "
                    f"another run name (--name) so that nothing saved is overwritten"
                )
            if init_brain is not None:
                self.load_network(init_brain)
        self.run_dir.mkdir(parents=True, exist_ok=True)
        atomic_write_text(self.run_dir / "config.toml", to_toml(self.recipe.to_dict()))

    @property
    def done(self) -> bool:
        return self.stopped or self.progress.tick >= self.recipe.total_ticks

    def step(self) -> None:
        """Collect one batch of ticks, learn from memory, then log, evaluate and save on time."""
        recipe, progress = self.recipe, self.progress
        started = time.perf_counter()  # training time: collection and learning, not evaluation

        # --- remember what the cars did ------------------------------------------------------
        per_car = next(self._batches)
        batch = per_car.reshape(-1)
        progress.tick += batch.numel()
        nxt = batch["next"]
        self.window.add(nxt["reward"].reshape(-1).cpu().numpy(),
                        nxt["reward_term"].cpu().numpy())
        progress.goals_reached += int(nxt["goal_reached"].sum())
        progress.ticks_on_obstacle += int((nxt["reward_term"] == self._obstacle_index).sum())
        progress.ticks_touching += int(nxt["collision"].sum())
        progress.sim_seconds += float(nxt["sim_seconds"].sum()) / self._cars
        if self.n_step_returns is None:
            self.memory.extend(batch.select(*MEMORY_KEYS))
        else:  # each car's ticks in time order; the last n_steps wait for their future
            # only the kept keys go through: the transform gathers every "next" entry it is given
            ticks = per_car.reshape(-1, per_car.shape[-1]).select(*MEMORY_KEYS)
            remembered = self.n_step_returns.inv(ticks)
            if remembered is not None:
                self.memory.extend(remembered.reshape(-1).select(*MEMORY_KEYS, *N_STEP_KEYS))
        if self.egreedy is not None:
            self.egreedy.step(batch.numel())

        # --- learn: replay_ratio gradient steps per tick, on random batches of memory --------
        if len(self.memory) > recipe.buffer.learning_starts:
            self._updates_owed += batch.numel() * recipe.optim.replay_ratio
            updates = int(self._updates_owed + 1e-9)  # 1e-9: 0.1 * 10 ticks is one step
            self._updates_owed -= updates
            for sample in draw_batches(self.memory, recipe.buffer, updates):
                loss = self.loss_module(sample)
                self.optimizer.zero_grad(set_to_none=True)
                loss.backward()
                if recipe.optim.max_grad_norm > 0:
                    clip_grad_norm_(self.qnet.parameters(), recipe.optim.max_grad_norm)
                self.optimizer.step()
                if recipe.buffer.prioritized:
                    self.memory.update_tensordict_priority(sample)
                self.loss_module.update_target()
                progress.updates += 1
                self._losses.append(loss.detach())
            if self.env is None:  # the cars drive in other processes: send them the weights
                self.collector.update_policy_weights_()
        progress.wall_seconds += time.perf_counter() - started

        # --- log, evaluate, save: on a grid of ticks, which a resumed run keeps to ------------
        logger, last = recipe.logger, self._last
        if _crossed(last["log"], progress.tick, logger.log_every):
            last["log"] = progress.tick
            self.log_row()
        if logger.eval_every and _crossed(last["eval"], progress.tick, logger.eval_every):
            last["eval"] = progress.tick
            self.evaluate()
        if _crossed(last["save"], progress.tick, logger.save_every):
            last["save"] = progress.tick
            self.save()

    def log_row(self) -> None:
        progress, since = self.progress, self._since_row
        rate = (progress.tick - since["tick"]) / max(progress.wall_seconds - since["wall"], 1e-9)
        since.update(tick=progress.tick, wall=progress.wall_seconds)
        row = {
            "tick": progress.tick,
            "time/sim_seconds": progress.sim_seconds,
            "time/wall_seconds": progress.wall_seconds,
            "time/ticks_per_second": rate,
            "reward/score": self.window.score(),
            **{f"reward/share_{t}": 0.0 for t in TRAFFIC_REWARD_TERMS},  # a term it lacks
            **{f"reward/share_{t}": s for t, s in self.window.shares().items()},
            "task/goals_reached": progress.goals_reached,
            "task/ticks_on_obstacle": progress.ticks_on_obstacle,
            "task/ticks_touching": progress.ticks_touching,
            "loss/td": float(torch.stack(self._losses).mean()) if self._losses else float("nan"),
        }
        self.metrics.append(row)
        self._losses.clear()
        if self.logger is not None:
            for name, value in row.items():
                if name != "tick":
                    self.logger.log_scalar(name, value, step=progress.tick)

    def evaluate(self) -> EvalResult:
        if self._evaluation_process is not None:
            result = self._evaluation_process.evaluate(self.qnet)
        else:
            result = self._greedy_driver.drive(self.qnet, self.recipe.logger.eval_ticks,
                                               seed=self.recipe.seed)
        row = result.row(self.progress.tick)
        self.evals.append(row)
        if self.logger is not None:
            for name, value in row.items():
                if name != "tick":
                    self.logger.log_scalar(name, value, step=self.progress.tick)
        if self.on_eval is not None and self.on_eval(self.progress.tick, result):
            self.stopped = True
        return result

    def brain(self) -> dict[str, Any]:
        rewards, terms = self.window.ordered()
        return {
            "qnet": self.qnet.state_dict(),
            "hidden": list(self.recipe.agent.hidden),
            "n_inputs": self.n_inputs,
            "n_actions": self.n_actions,
            "loss": self.loss_module.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "tick": self.progress.tick,
            "progress": dataclasses.asdict(self.progress),
            "score_rewards": rewards,
            "score_terms": terms,
            "recipe": self.recipe.to_dict(),
            "env": self.spec.label,
            "origin": self.origin,
        }

    def save(self, path: str | Path | None = None) -> Path:
        """Write the brain (atomically), metrics, evaluations and the reward curve."""
        brain_path = brains.save_brain(path or self.brain_path, self.brain())
        self.metrics.flush()
        self.evals.flush()
        if self.metrics.rows:
            plot_reward_curve(self.metrics.rows,
                              f"{self.recipe.name} ({self.spec.label}, {self.recipe.preset})",
                              self.run_dir / "reward_curve.png")
        return brain_path

    @property
    def driven_env(self):
        """The Gymnasium env (unwrapped) of the first car this learner drives in this process, for
        the app to watch and edit; None when the cars live in worker processes or in a native
        batch world (more than one sand car), which has no per-car env."""
        envs = getattr(self.env.world, "envs", None) if self.env is not None else None
        return envs[0].unwrapped if envs else None

    def load_network(self, path: str | Path) -> dict[str, Any]:
        """Start from another brain's network (a transfer, or the app's load button)."""
        qnet, brain = self._load_fitting(path)
        self.qnet.load_state_dict(qnet.state_dict())
        self.loss_module.reset_target()
        return brain

    def _restore(self, path: Path) -> None:
        """Continue a run from its brain: network, optimizer, counters and score window."""
        qnet, brain = self._load_fitting(path)
        brains.check_resumable(brain, path)
        self.qnet.load_state_dict(qnet.state_dict())
        self.loss_module.load_state_dict(_loss_state(brain["loss"]))
        self.optimizer.load_state_dict(brain["optimizer"])
        self.progress = Progress.from_brain(brain["progress"], path)
        self.window.add(np.asarray(brain["score_rewards"]), np.asarray(brain["score_terms"], int))
        self.origin = brain.get("origin")
        self.metrics.resume(self.progress.tick)
        self.evals.resume(self.progress.tick)

    def _load_fitting(self, path: str | Path) -> tuple[torch.nn.Module, dict[str, Any]]:
        return brains.load(path, self.n_inputs, self.n_actions, self.spec.label,
                           hidden=self.recipe.agent.hidden)

    def close(self) -> Path:
        """Log the last partial interval, save, and stop the collector and the evaluation
        process (even if saving fails: worker processes would keep this one from exiting)."""
        try:
            last_row = self.metrics.rows[-1]["tick"] if self.metrics.rows else 0
            if self.progress.tick > last_row:
                self.log_row()
            return self.save()
        finally:
            try:
                self.collector.shutdown()
            finally:
                if self._evaluation_process is not None:
                    self._evaluation_process.close()


def train(recipe: Recipe, run_dir: str | Path, **options: Any) -> Path:
    """Train ``recipe`` into ``run_dir``: a :class:`Learner` made with ``options`` (its keyword
    arguments: ``resume``, ``on_eval``, ``origin``, ``init_brain``), stepped until it is done;
    returns the brain's path.

    The run holds the folder's lock throughout (:class:`.run_folder.RunFolder`). Ctrl-C or
    SIGTERM stops it after the current step, saving the brain and the logs; further signals do
    not interrupt the saving (:mod:`traffic_dqn.training.stopping`).
    """
    check_runnable(recipe)
    with RunFolder(run_dir), stop_between_steps() as stop:
        # a signal while the collector starts its workers would leave them waiting for ever
        learner = Learner(recipe, run_dir, **options)
        if stop.requested is not None:  # before the first step: nothing learnt to save
            learner.collector.shutdown()
            raise KeyboardInterrupt
        bar = _progress_bar(recipe, learner.progress.tick)
        try:
            while not learner.done and stop.requested is None:
                learner.step()
                bar.update(learner.progress.tick - bar.n)
                if learner.metrics.rows:
                    row = learner.metrics.rows[-1]
                    bar.set_postfix(score=f"{row['reward/score']:+.3f}",
                                    goals=int(row["task/goals_reached"]),
                                    tps=f"{row['time/ticks_per_second']:,.0f}",
                                    refresh=False)
            if stop.requested is not None:
                bar.write(f"{stop.requested.name}: interrupted at tick "
                          f"{learner.progress.tick:,}: saving {learner.brain_path}")
        finally:
            bar.close()
            learner.close()
    return learner.brain_path


def _crossed(previous_tick: int, tick: int, every: int) -> bool:
    """Whether a multiple of ``every`` lies in (previous_tick, tick]."""
    return tick // every > previous_tick // every


#: how brains saved with TorchRL's ``DQNLoss`` (before ``LeanDQNLoss``) name the same tensors
_DQNLOSS_NAMES = {"value_network_params.module.0.module.": "qnet.",
                  "target_value_network_params.module.0.module.": "target.",
                  "_value_estimator.gamma": "gamma"}


def _loss_state(state: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """A brain's loss state under ``LeanDQNLoss``'s names (older brains resume too)."""
    renamed = {}
    for key, tensor in state.items():
        for old, new in _DQNLOSS_NAMES.items():
            if key.startswith(old):
                key = new + key[len(old):]
        renamed[key] = tensor
    return renamed


def _progress_bar(recipe: Recipe, start: int):
    from tqdm import tqdm

    return tqdm(total=recipe.total_ticks, initial=start, unit="tick", unit_scale=True,
                disable=not recipe.logger.progress, desc=recipe.name, dynamic_ncols=True,
                mininterval=1.0)


def recipe_of_run(run_dir: str | Path) -> Recipe:
    """The resolved recipe a run was started with (its ``config.toml``)."""
    path = Path(run_dir) / "config.toml"
    if not path.is_file():
        raise ConfigError(f"{run_dir} is not a run folder: it has no config.toml")
    return recipe_from_dict(read_toml(path, "run config"), where=str(path))

"""What a recipe asks of the machine: memory, estimated before anything is built, and the
package of its logger.

The big allocations of a run grow with recipe keys: the replay memory (``buffer.size``
transitions), the Q-network with its gradients, Adam's two moments and a target copy
(``agent.hidden``), a batch of collected ticks (``collector.frames_per_batch``) and the score
window (``logger.score_window``). :func:`check_memory` refuses a recipe whose estimate exceeds
the memory this machine has (its RAM, or the cgroup's limit when lower), naming the figure and
the key that asks for most, before any run folder is made or env built;
:func:`check_runnable` adds the logger's package (``logger.backend``: each optional TorchRL
logger has an extra of its name). Torch-free.
"""

from __future__ import annotations

import importlib
import os
from pathlib import Path

from traffic_dqn.config import ConfigError
from traffic_dqn.training.recipe import Recipe

#: every backend's car sees 5 inputs and chooses among 3 actions (DrivingEnv's spaces)
INPUTS, ACTIONS = 5, 3
#: bytes a remembered transition takes in TorchRL's LazyTensorStorage, measured on a sand run:
#: observation and next observation (5 float32 each), a one-hot action (3 int64), reward,
#: done, terminated and the storage's index; n-step returns add steps_to_next_obs (int64)
TRANSITION_BYTES, N_STEP_BYTES = 62, 8
#: a prioritized buffer's sum and min trees: two float64 trees of 2 x size nodes
PRIORITY_BYTES = 32
#: what one collected tick holds before it is remembered (the logging keys with it)
COLLECTED_TICK_BYTES = 256
#: bytes of one rewarded tick in the score window (the reward and its term)
WINDOW_BYTES = 16
#: the package each optional TorchRL logger needs, installed by the extra of the same name
LOGGER_PACKAGES = {"tensorboard": "tensorboard", "wandb": "wandb", "mlflow": "mlflow"}


def network_parameters(hidden: tuple[int, ...]) -> int:
    sizes = (INPUTS, *hidden, ACTIONS)
    return sum(a * b + b for a, b in zip(sizes, sizes[1:], strict=False))


def memory_estimate(recipe: Recipe) -> dict[str, int]:
    """Bytes by what takes them: ``{"buffer.size": ..., "agent.hidden": ..., ...}``."""
    buffer = recipe.buffer
    per_transition = (TRANSITION_BYTES + (N_STEP_BYTES if recipe.loss.n_steps > 1 else 0)
                      + (PRIORITY_BYTES if buffer.prioritized else 0))
    # parameters, gradients, Adam's two moments, the target copy; activations of a batch
    copies = 4 + (recipe.loss.target_update != "none")
    network = (4 * copies * network_parameters(recipe.agent.hidden)
               + 4 * 3 * buffer.batch_size * sum(recipe.agent.hidden))
    return {
        "buffer.size": buffer.size * per_transition,
        "agent.hidden": network,
        "collector.frames_per_batch": 2 * recipe.collector.frames_per_batch * COLLECTED_TICK_BYTES,
        "logger.score_window": recipe.logger.score_window * WINDOW_BYTES,
    }


def machine_memory() -> int:
    """This machine's RAM in bytes, or the memory limit of the cgroup this process runs in."""
    total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    try:
        limit = Path("/sys/fs/cgroup/memory.max").read_text().strip()
    except OSError:
        return total
    return min(total, int(limit)) if limit.isdigit() else total


def _gb(n: int) -> str:
    return f"{n / 1e9:,.1f} GB"


def check_memory(recipe: Recipe) -> None:
    """A ConfigError naming the estimate, the machine's memory and the largest part, when the
    recipe asks for more memory than the machine has."""
    parts = memory_estimate(recipe)
    needed, have = sum(parts.values()), machine_memory()
    if needed <= have:
        return
    key = max(parts, key=parts.__getitem__)
    raise ConfigError(f"recipe {recipe.name!r} asks for about {_gb(needed)} of memory ({key}: "
                      f"{_gb(parts[key])}), more than this machine's {_gb(have)}: lower {key}")


def check_runnable(recipe: Recipe) -> None:
    """What a recipe needs of this machine, checked before a folder or env is made: the memory
    it asks for (:func:`check_memory`) and its logger's package."""
    check_memory(recipe)
    package = LOGGER_PACKAGES.get(recipe.logger.backend)
    if package is None:
        return
    try:  # imported, not only looked up: a package that is there but broken is missing too
        importlib.import_module(package)
    except ImportError:
        raise ConfigError(f"logger.backend = {recipe.logger.backend!r} needs the package "
                          f"{package}, which is not installed here: pip install "
                          f"'traffic_dqn[{package}]', or set logger.backend = 'csv'") from None

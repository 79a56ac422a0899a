"""The saved brain: one ``.pt`` file with the Q-network, the optimizer, the tick count and the
recipe that made it (the replay memory is not saved, as in the original).

Loading checks everything a later step relies on, so a corrupt, truncated or foreign file, or a
brain whose input or output size does not fit the env, is one clear :class:`BrainError`.
"""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

import torch

from traffic_dqn.io import atomic_path

BRAIN_FORMAT = "traffic_dqn.brain"
BRAIN_VERSION = 1
REQUIRED_KEYS = ("format", "version", "qnet", "hidden", "n_inputs", "n_actions", "tick")


class BrainError(ValueError):
    """A brain file cannot be used; the message names the file, the problem and the fix."""


def save_brain(path: str | os.PathLike, brain: dict[str, Any]) -> Path:
    """Write ``brain`` atomically: a crash mid-save leaves the previous file intact."""
    brain = {"format": BRAIN_FORMAT, "version": BRAIN_VERSION, **brain}
    # serialised in memory first: torch.save on a full disk raises a RuntimeError with no errno,
    # a plain write raises OSError(ENOSPC) naming the file
    data = io.BytesIO()
    torch.save(brain, data)
    with atomic_path(path) as tmp:
        tmp.write_bytes(data.getbuffer())
    return Path(path)


def load_brain(path: str | os.PathLike) -> dict[str, Any]:
    path = Path(path)
    if not path.is_file():
        raise BrainError(f"no brain file at {path}: check the path (a run keeps it in "
                         f"runs/NAME/brain.pt)")
    try:
        brain = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # torch raises many kinds for a damaged zip or pickle
        raise BrainError(
            f"{path} is not a readable brain file (corrupt or truncated?): "
            f"{type(err).__name__}: {str(err).splitlines()[0] if str(err) else ''}. "
            f"Use another copy, or retrain"
        ) from None
    if not isinstance(brain, dict) or brain.get("format") != BRAIN_FORMAT:
        raise BrainError(f"{path} is not a traffic_dqn brain (saved by something else?)")
    missing = [k for k in REQUIRED_KEYS if k not in brain]
    if missing:
        raise BrainError(f"{path} is an incomplete brain file: missing {', '.join(missing)}")
    if brain["version"] > BRAIN_VERSION:
        raise BrainError(f"{path} was written by a newer traffic_dqn (brain format "
                         f"{brain['version']}); upgrade traffic_dqn to read it")
    return brain


def check_brain_fits(brain: dict[str, Any], path: str | os.PathLike, n_inputs: int,
                     n_actions: int, env_label: str) -> None:
    if (brain["n_inputs"], brain["n_actions"]) != (n_inputs, n_actions):
        raise BrainError(
            f"{path} takes {brain['n_inputs']} inputs and gives {brain['n_actions']} actions, "
            f"but {env_label} has {n_inputs} inputs and {n_actions} actions: use a brain "
            f"trained on an env with the same observation and action sizes"
        )


def load_qnet_state(qnet: torch.nn.Module, brain: dict[str, Any], path) -> None:
    try:
        qnet.load_state_dict(brain["qnet"])
    except RuntimeError as err:
        raise BrainError(f"{path}: the saved network does not match its recorded layout "
                         f"({str(err).splitlines()[0]})") from None

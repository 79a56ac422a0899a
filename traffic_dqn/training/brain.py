"""The saved brain: one ``.pt`` file with the Q-network, the optimizer, the tick count and the
recipe that made it (the replay memory is not saved, as in the original).

The one way in is :func:`load`: it finds the file (a brain or a run folder holding ``brain.pt``),
checks every field a later step relies on, checks that the network fits the env (inputs, actions
and, where the caller has a recipe, hidden layers) and builds the Q-network. A corrupt, truncated
or foreign file, a hand-made one with fields of the wrong type, or a brain that does not fit is one
clear :class:`BrainError` naming the file, the problem and the fix; so is a file whose members
would inflate far beyond its size (a zip bomb), refused from the zip's directory before anything
is read. :func:`load_brain` and :func:`check_brain_fits` are its two halves, for callers that
check before they load.
"""

from __future__ import annotations

import io
import os
import zipfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import torch

from traffic_dqn.errors import TrafficDqnError
from traffic_dqn.io import atomic_path
from traffic_dqn.training.agent import make_qnet

BRAIN_FORMAT = "traffic_dqn.brain"
BRAIN_VERSION = 1
REQUIRED_KEYS = ("format", "version", "qnet", "hidden", "n_inputs", "n_actions", "tick")
#: what ``--resume`` needs besides the network (a training run saves them all)
RESUME_KEYS = ("loss", "optimizer", "progress", "score_rewards", "score_terms")
#: how many times its own size a brain's members may hold, uncompressed (torch.save stores them
#: uncompressed: a real brain holds about 1x), plus a MiB for small files
MAX_INFLATION = 16


class BrainError(TrafficDqnError, ValueError):
    """A brain file cannot be used; the message names the file, the problem and the fix."""


def brain_file(path: str | os.PathLike) -> Path:
    """``path`` itself, or ``path/brain.pt`` when ``path`` is a run folder."""
    path = Path(path)
    return path / "brain.pt" if path.is_dir() else path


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


def _positive_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 1


#: field -> (test of its value, what it must be); optional fields are tested when present
_FIELD_TYPES = {
    "version": (_positive_int, "a positive integer"),
    "qnet": (lambda v: isinstance(v, dict) and all(
        isinstance(k, str) and isinstance(t, torch.Tensor) for k, t in v.items()),
        "a state dict (names -> tensors)"),
    "hidden": (lambda v: isinstance(v, list | tuple) and len(v) > 0
               and all(_positive_int(h) for h in v), "a list of positive layer sizes"),
    "n_inputs": (_positive_int, "a positive integer"),
    "n_actions": (_positive_int, "a positive integer"),
    "tick": (lambda v: isinstance(v, int) and not isinstance(v, bool) and v >= 0,
             "a tick count >= 0"),
    "recipe": (lambda v: isinstance(v, dict) and isinstance(v.get("env"), dict),
               "a recipe table with an [env] table"),
    "env": (lambda v: isinstance(v, str), "an env label BACKEND:WORLD"),
    "origin": (lambda v: v is None or (isinstance(v, dict) and isinstance(v.get("env", ""), str)),
               "a table (its env a label) or None"),
    "loss": (lambda v: isinstance(v, dict), "a state dict"),
    "optimizer": (lambda v: isinstance(v, dict), "a state dict"),
    "progress": (lambda v: isinstance(v, dict) and all(
        isinstance(n, int | float) and not isinstance(n, bool) for n in v.values()),
        "a table of counters"),
    "score_rewards": (lambda v: isinstance(v, list) and all(
        isinstance(r, int | float) and not isinstance(r, bool) for r in v), "a list of rewards"),
    "score_terms": (lambda v: isinstance(v, list) and all(
        isinstance(t, int) and not isinstance(t, bool) and t >= 0 for t in v),
        "a list of reward term indices"),
}


def load_brain(path: str | os.PathLike) -> dict[str, Any]:
    """The brain at ``path`` (a file or a run folder), every field checked for its type."""
    path = brain_file(path)
    if not path.is_file():
        raise BrainError(f"no brain file at {path}: check the path (a run keeps it in "
                         f"runs/NAME/brain.pt)")
    _check_inflation(path)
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
    for key, (valid, what) in _FIELD_TYPES.items():
        if key in brain and not valid(brain[key]):
            raise BrainError(f"{path} is a damaged brain file: {key} must be {what}, got "
                             f"{_short(brain[key])}. Use another copy, or retrain")
    if brain["version"] > BRAIN_VERSION:
        raise BrainError(f"{path} was written by a newer traffic_dqn (brain format "
                         f"{brain['version']}); upgrade traffic_dqn to read it")
    return brain


def _check_inflation(path: Path) -> None:
    """A BrainError if the zip's members, by its directory, hold far more than the file."""
    try:
        with zipfile.ZipFile(path) as archive:
            inflated = sum(member.file_size for member in archive.infolist())
    except (zipfile.BadZipFile, OSError, ValueError, EOFError):
        return  # not a zip (a legacy brain) or a damaged one: torch.load says which
    size = path.stat().st_size
    if inflated > MAX_INFLATION * size + 2**20:
        raise BrainError(f"{path} is {size:,} bytes but its members would inflate to "
                         f"{inflated:,} (a zip bomb, not a brain saved by traffic_dqn): use "
                         f"another copy, or retrain")


def _short(value: Any) -> str:
    if isinstance(value, torch.Tensor):
        return f"a tensor of shape {list(value.shape)}"
    text = repr(value)
    return text if len(text) <= 40 else f"a {type(value).__name__}"


def check_brain_fits(brain: dict[str, Any], path: str | os.PathLike, n_inputs: int,
                     n_actions: int, env_label: str,
                     hidden: Sequence[int] | None = None) -> None:
    """A BrainError naming the mismatch unless ``brain`` takes ``n_inputs`` inputs, gives
    ``n_actions`` actions and (when ``hidden`` is given: the recipe's) has those hidden layers."""
    if (brain["n_inputs"], brain["n_actions"]) != (n_inputs, n_actions):
        raise BrainError(
            f"{path} takes {brain['n_inputs']} inputs and gives {brain['n_actions']} actions, "
            f"but {env_label} has {n_inputs} inputs and {n_actions} actions: use a brain "
            f"trained on an env with the same observation and action sizes"
        )
    if hidden is not None and tuple(brain["hidden"]) != tuple(hidden):
        raise BrainError(
            f"{path} has hidden layers {list(brain['hidden'])}, the recipe {list(hidden)}: "
            f"set agent.hidden = {list(brain['hidden'])} to match"
        )


def load(path: str | os.PathLike, n_inputs: int, n_actions: int, env_label: str,
         hidden: Sequence[int] | None = None) -> tuple[torch.nn.Module, dict[str, Any]]:
    """(Q-network, brain) of the brain at ``path``, checked to fit (:func:`check_brain_fits`)."""
    path = brain_file(path)
    brain = load_brain(path)
    check_brain_fits(brain, path, n_inputs, n_actions, env_label, hidden)
    with torch.random.fork_rng(devices=[]):  # a resumed run draws the same numbers as before
        qnet = make_qnet(brain["n_inputs"], brain["n_actions"], tuple(brain["hidden"]))
    try:
        qnet.load_state_dict(brain["qnet"])
    except RuntimeError as err:
        raise BrainError(f"{path}: the saved network does not match its recorded layout "
                         f"({str(err).splitlines()[0]})") from None
    return qnet, brain


def check_resumable(brain: dict[str, Any], path: str | os.PathLike) -> None:
    """A BrainError unless ``brain`` holds what ``--resume`` continues from."""
    missing = [k for k in RESUME_KEYS if k not in brain]
    if missing:
        raise BrainError(f"{path} cannot be resumed: it has no {', '.join(missing)} (it was "
                         f"not saved by a training run); start a new run from it instead")

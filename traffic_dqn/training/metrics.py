"""What a run records: ``metrics.csv``, ``eval.csv`` and ``reward_curve.png``.

Every column of ``metrics.csv`` (one row every ``logger.log_every`` ticks):

==========================  ===========================================================
column                      meaning
==========================  ===========================================================
tick                        ticks so far, summed over all cars
time/sim_seconds            simulated seconds each car has driven (sand: 1/60 s a tick)
time/wall_seconds           wall-clock seconds of training (evaluations excluded)
time/ticks_per_second       training ticks per wall second since the previous row
reward/score                mean of the last ``score_window`` rewards (the paper's score)
reward/share_obstacle       share of those ticks whose reward term was ``obstacle``
reward/share_closer         ... ``closer``
reward/share_away           ... ``away``
reward/share_border         ... ``border``
reward/share_collision      ... ``collision`` (backends with traffic; 0 on sand)
task/goals_reached          goals reached so far, all cars
task/ticks_on_obstacle      ticks on an obstacle (sand) so far, all cars
task/ticks_touching         ticks touching another vehicle so far, all cars
loss/td                     mean DQN loss over the updates since the previous row
==========================  ===========================================================

``eval.csv`` (one row per greedy evaluation, ``logger.eval_every``):

==========================  ===========================================================
column                      meaning
==========================  ===========================================================
tick                        training ticks when the evaluation ran
eval/goals_reached          goals reached in ``eval_ticks`` greedy ticks, learning off
eval/share_obstacle         share of those ticks on an obstacle
eval/share_border           share of those ticks at a border
eval/mean_reward            mean reward per tick
eval/passed                 1 if goals >= 10 and obstacle + border share < 2 %
==========================  ===========================================================

Both are read back strictly (:func:`read_csv`): a file edited by hand (a word for a number, a
short or long row, a column missing or unknown, binary bytes) is one :class:`LogFileError`
naming the file, the line and what is wrong, and nothing is dropped or rewritten.
"""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path

import numpy as np

from traffic_dqn.config import ConfigError
from traffic_dqn.driving import REWARD_TERMS, TRAFFIC_REWARD_TERMS
from traffic_dqn.io import atomic_path, atomic_write_text

METRIC_COLUMNS = (
    "tick",
    "time/sim_seconds",
    "time/wall_seconds",
    "time/ticks_per_second",
    "reward/score",
    *(f"reward/share_{term}" for term in TRAFFIC_REWARD_TERMS),
    "task/goals_reached",
    "task/ticks_on_obstacle",
    "task/ticks_touching",
    "loss/td",
)
EVAL_COLUMNS = (
    "tick",
    "eval/goals_reached",
    "eval/share_obstacle",
    "eval/share_border",
    "eval/mean_reward",
    "eval/passed",
)


class ScoreWindow:
    """The last ``size`` rewards and reward terms of all cars, in tick order; a term is an index
    into ``terms``, the backend's ``reward_terms``."""

    def __init__(self, size: int, terms: tuple[str, ...] = REWARD_TERMS) -> None:
        self.size = size
        self.term_names = terms
        self.rewards = np.zeros(size, dtype=np.float64)
        self.terms = np.zeros(size, dtype=np.int64)
        self.count = 0  # rewards seen so far, all time

    def add(self, rewards: np.ndarray, terms: np.ndarray) -> None:
        rewards, terms = rewards[-self.size :], terms[-self.size :]
        idx = (self.count + np.arange(len(rewards))) % self.size
        self.rewards[idx] = rewards
        self.terms[idx] = terms
        self.count += len(rewards)

    @property
    def filled(self) -> int:
        return min(self.count, self.size)

    def score(self) -> float:
        return float(self.rewards[: self.filled].mean()) if self.filled else 0.0

    def shares(self) -> dict[str, float]:
        n = self.filled
        counts = np.bincount(self.terms[:n], minlength=len(self.term_names)) if n else None
        return {
            term: (float(counts[i]) / n if n else 0.0) for i, term in enumerate(self.term_names)
        }

    def ordered(self) -> tuple[list[float], list[int]]:
        """(rewards, terms), oldest first: saved with the brain so a resumed curve continues."""
        n = self.filled
        start = self.count % self.size if self.count >= self.size else 0
        return (np.roll(self.rewards[:n], -start).tolist(),
                np.roll(self.terms[:n], -start).tolist())


class CsvLog:
    """A CSV file kept in memory and rewritten atomically, so a crash never leaves half a row."""

    def __init__(self, path: str | os.PathLike, columns: tuple[str, ...]) -> None:
        self.path = Path(path)
        self.columns = columns
        self.rows: list[dict[str, float]] = []

    def append(self, row: dict[str, float]) -> None:
        self.rows.append({c: row[c] for c in self.columns})

    def resume(self, tick: int) -> None:
        """Read the rows written so far, up to the brain's tick (later ones it never reached);
        the file must hold exactly this log's columns."""
        rows = read_csv(self.path, self.columns, exact=True) if self.path.is_file() else []
        self.rows = [r for r in rows if r["tick"] <= tick]

    def flush(self) -> None:
        buffer = io.StringIO()
        writer = csv.DictWriter(buffer, fieldnames=self.columns, lineterminator="\n")
        writer.writeheader()
        for row in self.rows:
            writer.writerow({k: _fmt(v) for k, v in row.items()})
        atomic_write_text(self.path, buffer.getvalue())


def _fmt(value: float) -> str:
    if isinstance(value, int | np.integer) or float(value).is_integer():
        return str(int(value))
    return f"{float(value):.6g}"


class LogFileError(ConfigError):
    """A run's CSV log cannot be read back; the message names the file, the line and the fix."""


def read_csv(path: str | os.PathLike, columns: tuple[str, ...] = ("tick",),
             exact: bool = False) -> list[dict[str, float]]:
    """The rows of a CSV log as numbers, every row checked: a :class:`LogFileError` unless the
    header holds ``columns`` (only those, if ``exact``) and every row a number for each."""
    path = Path(path)

    def refuse(line: int | None, problem: str) -> LogFileError:
        where = f"{path}, line {line}" if line else str(path)
        return LogFileError(f"{where}: {problem} (edited by hand?): fix it there, or restore the "
                            f"file from a copy")

    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                return []
            missing = [c for c in columns if c not in header]
            unknown = [c for c in header if exact and c not in columns]
            if missing or unknown or len(set(header)) != len(header):
                problem = (f"the header has no column {', '.join(missing)}" if missing else
                           f"the header has a column {unknown[0]!r} that this log does not keep"
                           if unknown else "the header names a column twice")
                raise refuse(1, problem)
            rows = []
            for values in reader:
                if len(values) != len(header):
                    raise refuse(reader.line_num, f"{len(values)} values for {len(header)} "
                                 f"columns")
                row = {}
                for column, text in zip(header, values, strict=True):
                    try:
                        row[column] = float(text)
                    except ValueError:
                        raise refuse(reader.line_num, f"{column} is {text[:30]!r}, not a "
                                     f"number") from None
                rows.append(row)
            return rows
    except (UnicodeDecodeError, csv.Error) as err:
        raise refuse(None, f"not a CSV text file ({err})") from None


def plot_reward_curve(rows: list[dict[str, float]], title: str, path: str | os.PathLike) -> None:
    """The paper's plot done properly: score against tick, labelled, with the run's name."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4.5))
    ticks = [r["tick"] for r in rows]
    ax.plot(ticks, [r["reward/score"] for r in rows], lw=1.5, label="score")
    ax.axhline(0.1, color="grey", lw=0.8, ls="--", label="largest possible (0.1)")
    ax.set_xlabel("tick (all cars)")
    ax.set_ylabel("score: mean of the last 1,000 rewards")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)

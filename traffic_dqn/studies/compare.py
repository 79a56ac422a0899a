"""Overlay the score curves of several runs, from any backends, on one figure.

Runs of the same recipe (same name, env and preset, other seeds) are drawn as one curve: the mean
across seeds with a band from the lowest to the highest. Each curve is labelled by its recipe, its
backend and world (map or scenario), its preset and, for a run that started from another brain
(``traffic-dqn transfer``), where that brain trained and for how long. The figure has two
panels, score against ticks and against simulated seconds; the numbers behind it go to a CSV
beside it.
"""

from __future__ import annotations

import csv
import io
from collections import defaultdict
from pathlib import Path

import numpy as np

from traffic_dqn.backends import parse_env_table, short_label
from traffic_dqn.config import ConfigError
from traffic_dqn.io import atomic_path, atomic_write_text
from traffic_dqn.training.metrics import read_csv
from traffic_dqn.training.trainer import recipe_of_run

X_AXES = (("tick", "tick (all cars)"), ("time/sim_seconds", "simulated seconds per car"))
GRID_POINTS = 200


def _load_run(run_dir: Path) -> tuple[str, list[dict[str, float]]]:
    if not run_dir.is_dir():
        raise ConfigError(f"{run_dir} is not a run folder")
    recipe = recipe_of_run(run_dir)
    metrics = run_dir / "metrics.csv"
    rows = read_csv(metrics, (*(key for key, _ in X_AXES), "reward/score")) \
        if metrics.is_file() else []
    if not rows:
        raise ConfigError(f"run {run_dir} has no metrics (metrics.csv missing or empty): "
                          f"train it first, or leave it out")
    spec = parse_env_table(recipe.env)
    return f"{recipe.name} [{short_label(spec.label)}, {recipe.preset}{_origin(run_dir)}]", rows


def _score_label(runs: list[Path]) -> str:
    """The y axis: the score is the mean of each run's last ``logger.score_window`` rewards."""
    windows = {recipe_of_run(run).logger.score_window for run in runs}
    if len(windows) == 1:
        return f"score: mean of the last {windows.pop():,} rewards"
    return "score: mean of each run's last logger.score_window rewards"


def _origin(run_dir: Path) -> str:
    """``, from ENV after N ticks`` for a run that started from another brain, else ``""``."""
    from traffic_dqn.training.brain import load_brain

    brain_path = run_dir / "brain.pt"
    if not brain_path.is_file():
        return ""
    origin = load_brain(brain_path).get("origin") or {}
    if not origin.get("env"):
        return ""
    after = f" after {origin['tick']:,} ticks" if isinstance(origin.get("tick"), int) else ""
    return f", from {short_label(origin['env'])}{after}"


def curves(runs: list[Path]) -> dict[str, dict[str, np.ndarray]]:
    """label -> {x-axis key: grid, 'mean:<x>', 'low:<x>', 'high:<x>', 'runs'} per group of seeds."""
    groups: dict[str, list[list[dict[str, float]]]] = defaultdict(list)
    for run in runs:
        label, rows = _load_run(run)
        groups[label].append(rows)
    out: dict[str, dict[str, np.ndarray]] = {}
    for label, members in groups.items():
        entry: dict[str, np.ndarray] = {"runs": np.array(len(members))}
        for x_key, _ in X_AXES:
            end = min(r[-1][x_key] for r in members)
            start = max(r[0][x_key] for r in members)
            grid = np.linspace(start, end, GRID_POINTS) if end > start else np.array([start])
            ys = np.stack([
                np.interp(grid, [row[x_key] for row in r], [row["reward/score"] for row in r])
                for r in members
            ])
            entry[x_key] = grid
            entry[f"mean:{x_key}"] = ys.mean(0)
            entry[f"low:{x_key}"] = ys.min(0)
            entry[f"high:{x_key}"] = ys.max(0)
        out[label] = entry
    return out


def compare_runs(runs: list[Path], figure_path: Path) -> tuple[Path, Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not runs:
        raise ConfigError("compare needs at least one run folder")
    if Path(figure_path).suffix.lower() != ".png":  # the numbers go beside it as .csv
        raise ConfigError(f"-o {figure_path}: the figure is a PNG, give a name ending in .png")
    data = curves(runs)
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.8), sharey=True)
    for ax, (x_key, x_label) in zip(axes, X_AXES, strict=True):
        for label, entry in data.items():
            n = int(entry["runs"])
            line, = ax.plot(entry[x_key], entry[f"mean:{x_key}"], lw=1.5,
                            label=f"{label} ({n} seed{'s' if n > 1 else ''})")
            if n > 1:
                ax.fill_between(entry[x_key], entry[f"low:{x_key}"], entry[f"high:{x_key}"],
                                color=line.get_color(), alpha=0.2, lw=0)
        ax.axhline(0.1, color="grey", lw=0.8, ls="--")
        ax.set_xlabel(x_label)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel(_score_label(runs))
    # under the panels: labels that name an origin are long, and no corner of a panel is free
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), fontsize=8,
               frameon=False)
    fig.suptitle("score curves (mean across seeds, band = lowest to highest)")
    fig.tight_layout()
    figure_path = Path(figure_path)
    with atomic_path(figure_path) as tmp:
        fig.savefig(tmp, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)

    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["run", "seeds", "x_axis", "x", "score_mean", "score_low", "score_high"])
    for label, entry in data.items():
        for x_key, _ in X_AXES:
            for i, x in enumerate(entry[x_key]):
                writer.writerow([label, int(entry["runs"]), x_key, f"{x:.6g}",
                                 f"{entry[f'mean:{x_key}'][i]:.6g}",
                                 f"{entry[f'low:{x_key}'][i]:.6g}",
                                 f"{entry[f'high:{x_key}'][i]:.6g}"])
    table_path = figure_path.with_suffix(".csv")
    atomic_write_text(table_path, buffer.getvalue())
    return figure_path, table_path

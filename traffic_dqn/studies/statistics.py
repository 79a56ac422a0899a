"""What a study's runs add up to: the learning table, the arms' table and their statistics.

Two tables, both Markdown, both from a study's rows (``summary.csv``'s, one per run):

* the **learning table** (a study without arms, e.g. ``train/studies/learning.toml``): one line
  per group, medians over its seeds of the ticks and training seconds to pass, with how many
  runs got there (:func:`table_rows`);
* the **arms' table** (a study with arms, e.g. ``train/studies/transfer.toml``): one line per
  group and arm, means over seeds with 95 % percentile bootstrap intervals
  (:func:`bootstrap_mean`), the training score's change over the last 20 % of the ticks
  (:func:`last_share_change`: a plateau has an interval around 0), and for fine-tuned arms the
  ticks at which they reached the reference arm's final score (:func:`first_tick_reaching`).

Every figure is computed with a fixed random generator: a table rebuilt from the same rows is the
same to the digit.
"""

from __future__ import annotations

from statistics import mean, median
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from traffic_dqn.studies.study import Criterion, Study

BOOTSTRAP_RESAMPLES = 10_000
PLATEAU_SHARE = 0.2  # the last fifth of a run: where a plateaued score is flat


def bootstrap_mean(values: list[float], confidence: float = 0.95,
                   seed: int = 0) -> tuple[float, float, float]:
    """The mean of ``values`` (one per seed) and its percentile bootstrap interval: seeds drawn
    with replacement ``BOOTSTRAP_RESAMPLES`` times (a fixed generator: the table repeats)."""
    data = np.asarray(values, dtype=float)
    if data.size == 0:
        return float("nan"), float("nan"), float("nan")
    draws = np.random.default_rng(seed).choice(data, (BOOTSTRAP_RESAMPLES, data.size))
    low, high = np.quantile(draws.mean(1), [(1 - confidence) / 2, (1 + confidence) / 2])
    return float(data.mean()), float(low), float(high)


#: Student's t, two-sided 95 %: the 0.975 quantile for 1 to 30 degrees of freedom
_T_975 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
          2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
          2.060, 2.056, 2.052, 2.048, 2.045, 2.042)


def t_interval(values: list[float]) -> tuple[float, float]:
    """The 95 % Student-t interval of the mean of ``values`` (one per seed): with few seeds it
    is wider than the percentile bootstrap's, which never reaches beyond the seeds' own range
    (nan with fewer than 2 values; the normal quantile beyond 30 degrees of freedom)."""
    data = np.asarray(values, dtype=float)
    if data.size < 2:
        return float("nan"), float("nan")
    quantile = _T_975[data.size - 2] if data.size - 1 <= len(_T_975) else 1.960
    half = quantile * data.std(ddof=1) / np.sqrt(data.size)
    return float(data.mean() - half), float(data.mean() + half)


def last_share_change(curve: list[list[float]], share: float = PLATEAU_SHARE) -> float | None:
    """How much the training score moved over the last ``share`` of a run's ticks: the slope of
    a least-squares line through those points times their span (None: under 3 points)."""
    ticks = np.array([t for t, _ in curve], dtype=float)
    scores = np.array([s for _, s in curve], dtype=float)
    if ticks.size == 0:
        return None
    last = ticks >= ticks[-1] - share * ticks[-1]
    if last.sum() < 3:
        return None
    slope = np.polyfit(ticks[last], scores[last], 1)[0]
    return float(slope * (ticks[last][-1] - ticks[last][0]))


def first_tick_reaching(curves: list[list[list[float]]], target: float,
                        window: int) -> int | None:
    """The first tick (from ``window``, the score's window full) at which the mean across seeds
    of the training score reaches ``target``; None if it never does."""
    end = min(c[-1][0] for c in curves)
    ticks = sorted({t for c in curves for t, _ in c if window <= t <= end})
    for tick in ticks:
        across = np.mean([np.interp(tick, [t for t, _ in c], [s for _, s in c]) for c in curves])
        if across >= target - 1e-12:
            return int(tick)
    return None


def _interval(values: list[float], digits: int, signed: bool = False) -> str:
    if not values:
        return "-"
    centre, low, high = bootstrap_mean(values)
    sign = "+" if signed else ""
    return f"{centre:{sign}.{digits}f} [{low:{sign}.{digits}f}, {high:{sign}.{digits}f}]"


def arm_summaries(rows: list[dict[str, Any]], study: Study) -> list[dict[str, Any]]:
    """Per group and arm, in the study's order: its runs' figures and the derived ones.

    ``reference``: the group's first arm trained from scratch in the recipe's own world; an
    arm that trains on from another's brain (``start_from``) gets ``reached_at``, the ticks
    after which its mean training score first reached the reference's final one."""
    groups: dict[str, dict[str, list[dict[str, Any]]]] = {}
    for row in rows:
        if row["status"] != "failed":
            groups.setdefault(row["group"], {}).setdefault(row["arm"], []).append(row)
    scratch = next((name for name, arm in study.arms.items()
                    if not arm.parent and not arm.world), None)
    out = []
    for group, arms in groups.items():
        ref = arms.get(scratch, [])
        ref_curves = [r["curve"] for r in ref if r.get("curve")]
        target = mean(c[-1][1] for c in ref_curves) if ref_curves else None
        ref_ticks = median(r["ticks"] for r in ref) if ref else None
        for name, arm in study.arms.items():
            members = arms.get(name, [])
            if not members:
                continue
            curves = [r["curve"] for r in members if r.get("curve")]
            entry = {"group": group, "arm": name, "runs": len(members), "members": members,
                     "env": members[0].get("env", "?"), "ticks": members[0]["ticks"],
                     "final_training_score": [c[-1][1] for c in curves],
                     "last_share_change": [v for c in curves
                                           if (v := last_share_change(c)) is not None],
                     "reference": scratch, "reference_final": target,
                     "reference_ticks": ref_ticks, "reached_at": None}
            for key in ("greedy_score", "greedy_goals_per_1k", "greedy_collisions_per_1k",
                        "greedy_metres_per_1k", "greedy_mean_speed"):
                entry[key] = [r[key] for r in members if r.get(key) is not None]
            if arm.start_from and curves and target is not None:
                window = members[0].get("score_window", 0)
                entry["reached_at"] = first_tick_reaching(curves, target, window)
            out.append(entry)
    return out


def arms_table(rows: list[dict[str, Any]], study: Study) -> str:
    """A study's arms as Markdown: means over seeds with 95 % bootstrap intervals."""
    lines = [
        "| group | arm | trained in | ticks trained | greedy score | goals / 1,000 ticks "
        "| collisions / 1,000 ticks | training score, final | its change over the last 20 % "
        "| ticks to the reference's final training score |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for entry in arm_summaries(rows, study):
        arm = study.arms[entry["arm"]]
        trained = ("- (drives " + arm.drive + "'s brain)" if arm.drive else
                   entry["env"] + (f", from {arm.start_from}" if arm.start_from else ""))
        reach = "-"
        if arm.start_from and entry["reference_final"] is not None:
            at = entry["reached_at"]
            reach = (f"not within {entry['ticks']:,}" if at is None else
                     f"{at:,} ({at / max(entry['reference_ticks'], 1):.0%} of "
                     f"{entry['reference']}'s)")
        lines.append(
            f"| {entry['group']} | {entry['arm']} ({entry['runs']}) | {trained} "
            f"| {entry['ticks']:,} | {_interval(entry['greedy_score'], 3, True)} "
            f"| {_interval(entry['greedy_goals_per_1k'], 2)} "
            f"| {_interval(entry['greedy_collisions_per_1k'], 2)} "
            f"| {_interval(entry['final_training_score'], 3, True)} "
            f"| {_interval(entry['last_share_change'], 3, True)} | {reach} |")
    score = study.score
    lines.append(
        "\nMeans over seeds (runs in brackets after the arm), [95 % bootstrap interval]. "
        + (f"Greedy: each run's brain driven with learning off, {score.episodes} episodes of up "
           f"to {score.ticks:,} ticks (episode i seeded with the run's seed + i), in a fresh "
           f"process, in the env of its arm; collisions: distinct contacts with other vehicles. "
           if score else "")
        + "Training score: the paper's score (the mean of the last logger.score_window rewards "
        "while training, exploration on), the figure's curves; its change over the last 20 % "
        "of the ticks is "
        "a least-squares line's (a plateau: an interval around 0). The last column: the first "
        "tick at which a fine-tuned arm's mean training score reached the reference arm's "
        "final one (the first arm trained from scratch in the recipe's own world).")
    return "\n".join(lines)


# --- the learning table ---------------------------------------------------------------------------

def _median_of(values: list, runs: int, fmt: str) -> str:
    done = [v for v in values if v is not None]
    if not done:
        return f"- (0/{runs})"
    return f"{format(median(done), fmt)} ({len(done)}/{runs})"


def table_rows(rows: list[dict[str, Any]], criterion: Criterion) -> list[dict[str, str]]:
    """One line per group, the README's learning table: medians over its seeds with how many
    runs got there, means of the final score and of the training speed."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault(row["group"], []).append(row)
    lines = []
    for group, members in groups.items():
        ok = [r for r in members if r["status"] != "failed"]
        n = len(members)
        speed = [r["ticks"] / max(r["train_seconds"], 1e-9) for r in ok]
        lines.append({
            "group": group,
            f"passes {criterion.passes_in_a_row} evaluations in a row at (runs)":
                _median_of([r.get("passed_at") for r in ok], n, ",.0f"),
            "training seconds to pass (runs)":
                _median_of([r.get("train_seconds_to_pass") for r in ok], n, ",.1f"),
            f"score first {criterion.score_mark} at (runs)":
                _median_of([r.get("score_mark_at") for r in ok], n, ",.0f"),
            "final score (mean)":
                f"{mean(r['final_score'] for r in ok):+.3f}" if ok else "-",
            "training ticks/s": f"{mean(speed):,.0f}" if ok else "-",
            "total seconds": f"{sum(r.get('total_seconds') or 0 for r in members):,.0f}",
            "failed": str(n - len(ok)),
        })
    return lines


def format_table(rows: list[dict[str, Any]], study: Study, missing: list[str] = ()) -> str:
    """The table as Markdown, with what its columns mean, the failed runs' errors and the runs
    not run. A study with arms gets the arms' table
    (:func:`arms_table`)."""
    text = [_learning_table(rows, study) if not study.arms else arms_table(rows, study)]
    text += [f"\nfailed: {r['run']}: {r['error']}" for r in rows if r["status"] == "failed"]
    if missing:
        text.append(f"\nmissing (not run: the sweep was stopped): {', '.join(missing)}; run "
                    f"them with traffic-dqn sweep {study.name} --resume")
    return "\n".join(text)


def _learning_table(rows: list[dict[str, Any]], study: Study) -> str:
    lines = table_rows(rows, study.criterion)
    head = list(lines[0]) if lines else ["group"]
    text = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 1)]
    text += ["| " + " | ".join(line.values()) + " |" for line in lines]
    text.append(
        "\nTicks are summed over all cars; medians over seeds (runs that got there / runs). "
        "Training seconds and ticks/s exclude evaluations; total seconds: the wall time of all "
        "the group's runs, evaluations included. A score: the mean of the last 1,000 rewards, "
        "counted once the window is full.")
    return "\n".join(text)

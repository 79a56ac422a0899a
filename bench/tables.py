"""Rebuild the measurement tables of ``docs/`` from the result files in ``docs/results/``.

A table lives in a Markdown file between two markers,

    <!-- table: NAME -->
    ...            (generated: do not edit by hand)
    <!-- /table -->

and is made from ``docs/results/<file>.json``, which a ``bench/`` script writes (see
``bench/results.py``). Where that file does not exist, the table is one line naming the command
that makes it: no figure is printed without a result file behind it.

    python bench/tables.py            # rewrite the tables in README.md and docs/*.md
    python bench/tables.py --check    # exit 1, naming the files, if any table is out of date

Reads JSON only (no torch, no SUMO): fast enough for the test that holds the docs to the files.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from traffic_dqn.io import atomic_write_text

ROOT = Path(__file__).resolve().parents[1]
RESULTS_DIR = ROOT / "docs" / "results"
MARKED = re.compile(r"(<!-- table: (\S+) -->\n)(.*?)(<!-- /table -->)", re.S)


def count(value) -> str:
    return "-" if value is None else f"{value:,.0f}"


def ratio(value) -> str:
    return "" if value is None else f"{value:.2f}"


def share(value) -> str:
    return "" if value is None else f"{value:.0%}"


def ms(value) -> str:
    return "" if value is None else f"{value:,.2f}" if value < 100 else f"{value:,.0f}"


def seconds(value) -> str:
    return "-" if value is None else f"{value:.2f}"


def yes_no(value) -> str:
    return "yes" if value else "NO"


def text(value) -> str:
    if isinstance(value, list):
        return " / ".join("-" if v is None else f"{v:,}" if isinstance(v, int)
                          else f"{v:,.1f}" if isinstance(v, float) else str(v) for v in value)
    if isinstance(value, int) and not isinstance(value, bool):
        return f"{value:,}"
    return "" if value is None else str(value)


@dataclass(frozen=True)
class Table:
    """A table made from result file ``source``: ``columns`` are (header, key, format) over the
    rows at ``rows_key`` (a key of the file, or a name in :data:`DERIVED`: rows made from the
    file), kept where ``keep(row)``; ``how`` is the command that makes the file."""

    source: str
    columns: tuple[tuple[str, str, Callable], ...]
    how: str
    rows_key: str = "rows"
    keep: Callable[[dict], bool] = lambda row: True
    numeric: tuple[str, ...] = ()  # headers of right-aligned columns
    notes: bool = True  # the file's notes under the table (once per file is enough)
    as_list: bool = False  # a bulleted list of the one column instead of a table


def _evaluation_rows(result: dict) -> list[dict]:
    """bench/evaluation.py's rows, old and new side by side: training is two rows there."""
    train = {row["evaluation"].split(" (")[1].rstrip(")"): row
             for row in result["rows"] if row["what"] == "train task1_fast"}
    rows = []
    if train:
        old, new = train["old"], train["new"]
        rows.append({"what": "train task1_fast: wall s (of it in evaluations)",
                     "old": f"{old['wall_s']:.2f} ({old['in_evaluations_s']:.2f})",
                     "new": f"{new['wall_s']:.2f} ({new['in_evaluations_s']:.2f})",
                     "ratio": old["wall_s"] / new["wall_s"], "same": new["same"]})
    for row in result["rows"]:
        if "old_s" in row:
            rows.append({"what": f"{row['what']}: ms", "old": f"{1e3 * row['old_s']:.1f}",
                         "new": f"{1e3 * row['new_s']:.1f}", "ratio": row["old_over_new"],
                         "same": row["same"]})
    return rows


def _sumo_evaluation_rows(result: dict) -> list[dict]:
    ticks = result["evaluation"]["ticks"]
    return [{"what": f"a greedy evaluation of {ticks:,} ticks, {where}", "seconds": value}
            for where, value in result["evaluation"]["seconds"].items()]


def _transfer_rows(result: dict) -> list[dict]:
    return [{**row, "arm": row["arm"].split(" (")[0]} for row in result["rows"]]


def interval(figure: dict, digits: int) -> str:
    """A figure of a result file (``mean``, ``low``, ``high``) as ``mean [low, high]``."""
    return (f"{figure['mean']:,.{digits}f} [{figure['low']:,.{digits}f}, "
            f"{figure['high']:,.{digits}f}]")


def _traffic_reference_rows(result: dict) -> list[dict]:
    """bench/traffic_reference.py's rows, each figure as its mean [95 % interval]."""
    return [{"world": f"{row['backend']}:{row['scenario']}", "driver": row["driver"],
             "goals_per_1000": interval(row["goals_per_1000"], 2),
             "collisions_per_1000": interval(row["collisions_per_1000"], 2),
             "mean_speed_mps": interval(row["mean_speed_mps"], 2),
             "metres_per_1000": interval(row["metres_per_1000"], 0)} for row in result["rows"]]


def _traffic_driving_rows(result: dict) -> list[dict]:
    """bench/traffic_driving.py's rows: each figure as mean [bootstrap] (t-interval), the
    reference beside it, and the goals met with how many seeds met each."""
    def shown(figure: dict, digits: int) -> str:
        return (f"{figure['mean']:,.{digits}f} [{figure['low']:,.{digits}f}, "
                f"{figure['high']:,.{digits}f}] ({figure['t_low']:,.{digits}f}, "
                f"{figure['t_high']:,.{digits}f})")

    rows = []
    for row in result["rows"]:
        ref = row.get("reference")
        seeds = len(row["seeds"])
        rows.append({
            "world": row["world"], "arm": row["arm"], "seeds": seeds,
            "goals": shown(row["goals_per_1k"], 2),
            "collisions": shown(row["collisions_per_1k"], 2),
            "speed": shown(row["mean_speed_mps"], 2),
            "metres": shown(row["metres_per_1k"], 0),
            "reference": (f"{ref['goals_per_1k']:.2f} / {ref['collisions_per_1k']:.2f} / "
                          f"{ref['mean_speed_mps']:.2f} / {ref['metres_per_1k']:,.0f}"
                          if ref else "-"),
            "met": ", ".join(f"{name} {'yes' if ok else 'NO'} ({row['seeds_meeting'][name]}/"
                             f"{seeds})" for name, ok in row["met"].items())})
    return rows


def _highway_peer_rows(result: dict) -> list[dict]:
    """bench/highway_peer.py's rows, each figure as its mean [95 % bootstrap interval]."""
    return [{"learner": row["learner"], "seeds": row["seeds"],
             "crashes_per_km": interval(row["crashes_per_km"], 2),
             "km_per_episode": interval(row["km_per_episode"], 2),
             "mean_speed_mps": interval(row["mean_speed_mps"], 2),
             "train_seconds": interval(row["train_seconds"], 0)} for row in result["rows"]]


CONTACT_KINDS = ("ego rear-ends", "rear-ended", "head-on", "ego hits side", "side hit",
                 "at start")


def _contact_kind_rows(result: dict) -> list[dict]:
    """bench/sumo_collisions.py --study's rows: each arm's contacts, how many of each kind."""
    rows = []
    for row in result["rows"]:
        kinds = {kind["kind"]: kind["contacts"] for kind in row["kinds"]}
        rows.append({"arm": row["arm"], "seeds": row["seeds"], "contacts": row["collisions"],
                     "off_road": f"{100 * row['off_road_ticks'] / row['ticks']:.1f}",
                     **{kind: kinds.get(kind, 0) for kind in CONTACT_KINDS}})
    return rows


DERIVED: dict[str, Callable[[dict], list[dict]]] = {
    "contact_kinds": _contact_kind_rows,
    "highway_peer": _highway_peer_rows,
    "traffic_driving": _traffic_driving_rows,
    "evaluation": _evaluation_rows, "sumo_evaluation": _sumo_evaluation_rows,
    "transfer": _transfer_rows, "traffic_reference": _traffic_reference_rows,
}

#: the vector-env peer comparisons' tables (bench/peers_vec.py's rows)
PEERS_VEC_COLUMNS = (
    ("map", "task", text), ("learner", "learner", text), ("passes", "passes_of_seeds", text),
    ("ticks to pass (median)", "ticks_to_pass", count),
    ("training s to pass (median)", "train_s_to_pass", seconds),
    ("training ticks/s", "ticks_per_s", count),
    ("ticks to pass, per seed", "ticks_to_pass_per_seed", text))
PEERS_VEC_NUMERIC = ("passes", "ticks to pass (median)", "training s to pass (median)",
                     "training ticks/s")
#: the traffic studies' tables (bench/traffic_driving.py's rows)
TRAFFIC_DRIVING_COLUMNS = (
    ("world", "world", text), ("arm", "arm", text), ("seeds", "seeds", text),
    ("goals / 1,000 ticks", "goals", text), ("collisions / 1,000 ticks", "collisions", text),
    ("mean speed, m/s", "speed", text), ("metres / 1,000 ticks", "metres", text),
    ("reference: goals / collisions / m/s / metres", "reference", text),
    ("goals met (seeds that meet each)", "met", text))
TRAFFIC_DRIVING_NUMERIC = ("seeds", "goals / 1,000 ticks", "collisions / 1,000 ticks",
                           "mean speed, m/s", "metres / 1,000 ticks")
#: the transfer studies' arms tables (bench/transfer_study.py's rows)
TRANSFER_COLUMNS = (
    ("scenario", "group", text), ("arm", "arm", text),
    ("greedy score", "greedy score", text),
    ("goals / 1,000 ticks", "goals / 1,000 ticks", text),
    ("collisions / 1,000 ticks", "collisions / 1,000 ticks", text),
    ("training score, change over the last 20 %", "its change over the last 20 %", text))
TRANSFER_NUMERIC = ("greedy score", "goals / 1,000 ticks", "collisions / 1,000 ticks",
                    "training score, change over the last 20 %")

TABLES: dict[str, Table] = {
    "sand_speed": Table("sand_speed", (
        ("contender", "contender", text), ("steps/s", "steps_per_s_wall", count),
        ("/ the bare numpy loop, as many cars", "over_bare_wall", ratio),
        ("steps per CPU second", "steps_per_s_cpu", count)),
        "python bench/sand_speed.py", numeric=("steps/s", "/ the bare numpy loop, as many cars",
                                               "steps per CPU second")),
    "sumo_speed": Table("sumo_speed", (
        ("vehicles", "vehicles", text), ("env", "env", text),
        ("car-steps/s", "steps_per_s", count), ("per CPU second", "steps_per_cpu_s", count),
        ("SUMO's own step", "sumo_step_share", share),
        ("bare simulationStep loop, steps/s", "bare_steps_per_s", count),
        ("/ bare", "over_bare", ratio), ("reset() ms", "reset_ms", ms),
        ("new seed ms", "new_seed_ms", ms)),
        "python bench/sumo_speed.py", numeric=("car-steps/s", "per CPU second", "SUMO's own step",
                                               "bare simulationStep loop, steps/s", "/ bare",
                                               "reset() ms", "new seed ms")),
    "sumo_training": Table("sumo_training", (
        ("recipe", "recipe", text), ("cars", "cars", text),
        ("batch world alone, car-steps/s", "env_only_car_steps_per_s", count),
        ("training car-ticks/s", "training_car_ticks_per_s", count),
        ("training / batch world", "training_over_env_only", ratio)),
        "python bench/sumo_training.py", numeric=("cars", "batch world alone, car-steps/s",
                                                  "training car-ticks/s",
                                                  "training / batch world")),
    "sumo_evaluation": Table("sumo_training", (
        ("what", "what", text), ("seconds", "seconds", seconds)),
        "python bench/sumo_training.py", rows_key="sumo_evaluation", numeric=("seconds",),
        notes=False),
    "evaluation": Table("evaluation", (
        ("what", "what", text), ("old: Gymnasium rollout", "old", text),
        ("new: compiled drive", "new", text), ("old / new", "ratio", ratio),
        ("same counts", "same", yes_no)),
        "python bench/evaluation.py", rows_key="evaluation",
        numeric=("old: Gymnasium rollout", "new: compiled drive", "old / new")),
    "highway_speed": Table("highway_speed", (
        ("env", "env", text), ("steps/s", "steps_per_s", count),
        ("simulated s per s", "sim_seconds_per_s", ratio), ("episodes", "episodes", text)),
        "python bench/highway_speed.py", numeric=("steps/s", "simulated s per s", "episodes")),
    "overhead": Table("overhead", (
        ("cars", "cars", text), ("ours, car-ticks/s", "ours_car_ticks_per_s", count),
        ("plain PyTorch, car-ticks/s", "plain_car_ticks_per_s", count),
        ("ours / plain", "ratio", ratio)),
        "python bench/overhead.py", keep=lambda row: not row["as_shipped"],
        numeric=("cars", "ours, car-ticks/s", "plain PyTorch, car-ticks/s", "ours / plain")),
    "overhead_shipped": Table("overhead", (
        ("cars", "cars", text), ("ours, car-ticks/s", "ours_car_ticks_per_s", count),
        ("plain PyTorch, car-ticks/s", "plain_car_ticks_per_s", count),
        ("ours / plain", "ratio", ratio)),
        "python bench/overhead.py", keep=lambda row: row["as_shipped"],
        numeric=("cars", "ours, car-ticks/s", "plain PyTorch, car-ticks/s", "ours / plain"),
        notes=False),
    "overhead_losses": Table("overhead", (
        ("batch", "batch", text), ("TorchRL DQNLoss ms", "dqn_loss_ms", ms),
        ("LeanDQNLoss ms", "lean_ms", ms), ("plain PyTorch ms", "plain_ms", ms)),
        "python bench/overhead.py --losses", rows_key="losses",
        numeric=("batch", "TorchRL DQNLoss ms", "LeanDQNLoss ms", "plain PyTorch ms"),
        notes=False),
    "overhead_threads": Table("overhead", (
        ("batch", "batch", text), ("1 thread ms", "one_thread_ms", ms),
        ("2 threads ms", "two_threads_ms", ms)),
        "python bench/overhead.py --threads", rows_key="threads",
        numeric=("batch", "1 thread ms", "2 threads ms"), notes=False),
    "ray_collector": Table("ray_collector", (
        ("workers", "workers", text), ("local, car-ticks/s", "local_car_ticks_per_s", count),
        ("Ray actors, car-ticks/s", "ray_car_ticks_per_s", count),
        ("Ray / local", "ray_over_local", ratio)),
        "python bench/ray_collector.py", numeric=("workers", "local, car-ticks/s",
                                                  "Ray actors, car-ticks/s", "Ray / local")),
    "interrupts": Table("interrupts", (
        ("case", "case", text), ("trials", "trials", text),
        ("ended badly", "ended_badly", text),
        ("stopped while training, saved", "saved_while_training", text)),
        "python bench/interrupts.py", numeric=("trials", "ended badly",
                                               "stopped while training, saved")),
    "learning": Table("learning", (
        ("recipe", "group", text),
        ("passes 3 evaluations in a row at (runs)", "passes 3 evaluations in a row at (runs)",
         text),
        ("training seconds to pass (runs)", "training seconds to pass (runs)", text),
        ("score first 0.08 at (runs)", "score first 0.08 at (runs)", text),
        ("final score (mean)", "final score (mean)", text),
        ("training ticks/s", "training ticks/s", text)),
        "python bench/learning.py",
        numeric=("passes 3 evaluations in a row at (runs)", "training seconds to pass (runs)",
                 "score first 0.08 at (runs)", "final score (mean)", "training ticks/s")),
    "peers": Table("peers", (
        ("task", "task", text), ("learner", "learner", text), ("passes", "passes", text),
        ("ticks to pass (median)", "ticks_to_pass", count),
        ("training s to pass (median)", "train_s_to_pass", seconds),
        ("training ticks/s", "ticks_per_s", count)),
        "python bench/peers.py --tasks task1 task2 --presets fast --seeds 5 --budget 100000",
        numeric=("passes", "ticks to pass (median)", "training s to pass (median)",
                 "training ticks/s")),
    "peers_vec": Table("peers_vec", PEERS_VEC_COLUMNS,
        "python bench/peers_vec.py --tasks task1 task2 task3 complex --seeds 5 --jobs 1",
        numeric=PEERS_VEC_NUMERIC),
    "peers_vec_epsilon": Table("peers_vec_epsilon_8192", PEERS_VEC_COLUMNS,
        "python bench/peers_vec.py --tasks task1 task2 task3 complex --seeds 5 --jobs 1 "
        "--set agent.exploration=epsilon --set agent.epsilon_ticks=8192",
        numeric=PEERS_VEC_NUMERIC),
    "wall_to_pass": Table("wall_to_pass", (
        ("recipe", "recipe", text), ("passes", "passes", text),
        ("ticks to pass, per seed", "ticks_to_pass", text),
        ("training s to pass, per seed", "train_s_to_pass", text)),
        "python bench/wall_to_pass.py --recipes task3_fast complex_fast --seeds 5 --jobs 2 "
        "--budget-seconds 600", numeric=("passes",)),
    "zero_shot": Table("zero_shot", (
        ("map", "map", text), ("passes", "passes", text), ("goals, per seed", "goals", text)),
        "python bench/zero_shot.py --seeds 5 --jobs 2", numeric=("passes",)),
    "sumo_collisions": Table("sumo_collisions", (
        ("arm", "arm", text), ("seeds", "seeds", text),
        ("collisions / 1,000 ticks", "collisions_per_1k", ratio),
        ("goals / 1,000 ticks", "goals_per_1k", ratio)),
        "python bench/sumo_collisions.py --study sumo_collisions --jobs 2",
        numeric=("seeds", "collisions / 1,000 ticks", "goals / 1,000 ticks")),
    "traffic_reference": Table("traffic_reference", (
        ("world", "world", text), ("driver", "driver", text),
        ("goals / 1,000 ticks", "goals_per_1000", text),
        ("collisions / 1,000 ticks", "collisions_per_1000", text),
        ("mean speed, m/s", "mean_speed_mps", text),
        ("metres / 1,000 ticks", "metres_per_1000", text)),
        "python bench/traffic_reference.py", rows_key="traffic_reference",
        numeric=("goals / 1,000 ticks", "collisions / 1,000 ticks", "mean speed, m/s",
                 "metres / 1,000 ticks")),
    "highway_peer": Table("highway_peer", (
        ("learner", "learner", text), ("seeds", "seeds", text),
        ("crashes / km", "crashes_per_km", text), ("km / 30 s episode", "km_per_episode", text),
        ("mean speed, m/s", "mean_speed_mps", text),
        ("training s", "train_seconds", text)),
        "python bench/highway_peer.py", rows_key="highway_peer",
        numeric=("seeds", "crashes / km", "km / 30 s episode", "mean speed, m/s",
                 "training s")),
    "traffic_driving": Table("traffic_driving", TRAFFIC_DRIVING_COLUMNS,
                             "python bench/traffic_driving.py", rows_key="traffic_driving",
                             numeric=TRAFFIC_DRIVING_NUMERIC),
    "traffic_levers": Table("traffic_driving_traffic_levers", TRAFFIC_DRIVING_COLUMNS,
                            "python bench/traffic_driving.py traffic_levers",
                            rows_key="traffic_driving", numeric=TRAFFIC_DRIVING_NUMERIC),
    "traffic_levers_contacts": Table(
        "sumo_collisions_traffic_levers",
        (("arm", "arm", text), ("seeds", "seeds", text), ("contacts", "contacts", text),
         ("ticks off the road, %", "off_road", text),
         *((kind, kind, text) for kind in CONTACT_KINDS)),
        "python bench/sumo_collisions.py --study traffic_levers", rows_key="contact_kinds",
        numeric=("seeds", "contacts", "ticks off the road, %", *CONTACT_KINDS)),
    "traffic_levers_junctions": Table(
        "traffic_driving_traffic_levers_junctions", TRAFFIC_DRIVING_COLUMNS,
        "python bench/traffic_driving.py traffic_levers_junctions", rows_key="traffic_driving",
        numeric=TRAFFIC_DRIVING_NUMERIC),
    "transfer": Table("transfer_study", TRANSFER_COLUMNS,
                      "python bench/transfer_study.py --docs docs/results", rows_key="transfer",
                      numeric=TRANSFER_NUMERIC),
    "transfer_goals": Table("transfer_study", (("goal", "goal", text),),
                            "python bench/transfer_study.py --docs docs/results",
                            rows_key="transfer_goals", notes=False, as_list=True),
    "transfer_traffic": Table(
        "transfer_study_transfer_traffic",
        (*TRANSFER_COLUMNS, ("ticks to scratch's final training score",
                             "ticks to the reference's final training score", text)),
        "python bench/transfer_study.py transfer_traffic --docs docs/results",
        rows_key="transfer", numeric=TRANSFER_NUMERIC),
    "transfer_traffic_goals": Table(
        "transfer_study_transfer_traffic", (("goal", "goal", text),),
        "python bench/transfer_study.py transfer_traffic --docs docs/results",
        rows_key="transfer_goals", notes=False, as_list=True),
}
DERIVED["transfer_goals"] = lambda result: [{"goal": goal} for goal in result["goals"]]


def render(name: str, results_dir: Path = RESULTS_DIR) -> str:
    """The Markdown of table ``name`` (ending in a newline), from its result file."""
    if name not in TABLES:
        raise SystemExit(f"tables: no table {name!r}; the tables are {', '.join(TABLES)}")
    table = TABLES[name]
    path = results_dir / f"{table.source}.json"
    if not path.is_file():
        return (f"*Not measured yet: `{table.how}` writes `docs/results/{table.source}.json`, "
                "then `python bench/tables.py` prints this table.*\n")
    result = json.loads(path.read_text())
    key = table.rows_key
    rows = DERIVED[key](result) if key in DERIVED else result[key]
    rows = [row for row in rows if table.keep(row)]
    headers = [header for header, _, _ in table.columns]
    if table.as_list:
        (_, key, fmt), = table.columns
        lines = [f"- {fmt(row.get(key))}" for row in rows]
    else:
        lines = ["| " + " | ".join(headers) + " |",
                 "|" + "|".join("---:" if h in table.numeric else "---" for h in headers) + "|"]
        lines += ["| " + " | ".join(fmt(row.get(k)) for _, k, fmt in table.columns) + " |"
                  for row in rows]
    measured = result.get("measured", {})
    load = " to ".join(str(measured[k]) for k in ("load_before", "load_after")
                       if measured.get(k) is not None)
    caption = f"`{result['command']}`, {measured.get('date', '?')}"
    if measured.get("cores"):
        caption += f", {measured['cores']} cores"
        if measured.get("torch_cpu"):  # the ticks of a training are exact on one (results.py)
            caption += f" (torch's CPU kernels: {measured['torch_cpu']})"
        caption += f", load {load}" if load else ""
    notes = result.get("notes") if table.notes else ""
    lines += ["", f"*{caption}. {notes}*" if notes else f"*{caption}.*"]
    return "\n".join(lines) + "\n"


def rebuild(text: str, results_dir: Path = RESULTS_DIR) -> str:
    """``text`` with every marked table made again from the result files."""
    return MARKED.sub(lambda m: m[1] + render(m[2], results_dir) + m[4], text)


def doc_files(root: Path = ROOT) -> list[Path]:
    return [root / "README.md", *sorted((root / "docs").glob("*.md"))]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="change nothing; exit 1 if a table differs from its result file")
    args = parser.parse_args(argv)
    stale = []
    for path in doc_files():
        old = path.read_text()
        new = rebuild(old)
        if new != old:
            stale.append(path.relative_to(ROOT))
            if not args.check:
                atomic_write_text(path, new)
    if args.check and stale:
        print(f"tables: out of date in {', '.join(map(str, stale))}: run python bench/tables.py",
              file=sys.stderr)
        return 1
    print(f"tables: {'rebuilt' if stale else 'up to date'}: "
          + (", ".join(map(str, stale)) or "every table"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""How often a signal ends a real training run badly (issue 15): prints one line per case.

    python bench/interrupts.py [--trials 6] [--only sumo]

Cases, each on a fresh run folder: a terminal Ctrl-C (SIGINT to the whole process group) on the
two-worker SUMO recipe at a random moment from start-up to some seconds into training, and
SIGTERM to the whole group (what a scheduler sends to a job) the same way; two
Ctrl-Cs 0.1-0.6 s apart on task1_faithful once it trains; SIGTERM on task1_faithful. A trial is
bad if it hangs, if the exit status is not 0 (stopped while training) or 130 (before training
started; 143 for SIGTERM), if stderr has a traceback or "process failed", if a worker process
outlives it by 20 s, or if a run that trained lacks brain.pt, reward_curve.png or drive.png, or
keeps a temporary file.
"""

from __future__ import annotations

import argparse
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ENV = {**os.environ, "SDL_VIDEODRIVER": "dummy"}


def trial(recipe: str, runs: Path, signals: list[tuple[float, int, bool]]) -> tuple[int, str]:
    """Start a run, send each ``(delay, signal, to the whole group)``; (exit status, the problem
    seen or "")."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "traffic_dqn.cli", "train", recipe, "--set",
         "total_ticks=10000000", "--set", "logger.progress=false", "--set",
         "logger.save_every=20", "--runs-dir", str(runs), "--name", "r"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV,
        start_new_session=True)
    for delay, signum, group in signals:
        time.sleep(delay)
        if group:
            os.killpg(proc.pid, signum)
        else:
            proc.send_signal(signum)
    try:
        out, err = proc.communicate(timeout=300)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return proc.returncode, "hung: killed after 300 s"
    run = runs / "r"
    if "Traceback" in err or "process failed" in err:
        return proc.returncode, err.strip().splitlines()[-1]
    if proc.returncode not in (0, 128 + signal.SIGINT, 128 + signal.SIGTERM):
        return proc.returncode, f"rc {proc.returncode}"
    if not group_ends(proc.pid):
        return proc.returncode, "a worker process outlived the run by 20 s"
    if proc.returncode == 0:
        missing = [n for n in ("brain.pt", "reward_curve.png", "drive.png")
                   if not (run / n).is_file()]
        stray = [p.name for p in run.iterdir() if ".tmp" in p.name]
        if missing or stray:
            return proc.returncode, f"missing {missing}, stray {stray}"
    return proc.returncode, ""


def group_ends(group: int, timeout: float = 20) -> bool:
    """Whether every process of the group ends within ``timeout`` s (also used by the tests)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            os.killpg(group, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.2)
    return False


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trials", type=int, default=6)
    parser.add_argument("--only", default="", help="run the cases whose label has this text")
    # imported here: tests load this file by its path, for group_ends, without bench/ on sys.path
    from results import add_results_argument, write_results

    add_results_argument(parser, "interrupts")
    args = parser.parse_args()
    rows = []
    rng = random.Random(0)
    cases = {
        "terminal Ctrl-C, sumo_grid_default (2 workers), 2-30 s after launch":
            ("sumo_grid_default", lambda: [(rng.uniform(2, 30), signal.SIGINT, True)]),
        "SIGTERM to the process group, sumo_grid_default (2 workers), 2-30 s after launch":
            ("sumo_grid_default", lambda: [(rng.uniform(2, 30), signal.SIGTERM, True)]),
        "two Ctrl-Cs 0.1-0.6 s apart, task1_faithful, 15-25 s after launch":
            ("task1_faithful", lambda: [(rng.uniform(15, 25), signal.SIGINT, False),
                                        (rng.uniform(0.1, 0.6), signal.SIGINT, False)]),
        "SIGTERM, task1_faithful, 15-25 s after launch":
            ("task1_faithful", lambda: [(rng.uniform(15, 25), signal.SIGTERM, False)]),
    }
    for label, (recipe, plan) in cases.items():
        if args.only not in label:
            continue
        problems, saved = [], 0
        for _ in range(args.trials):
            with tempfile.TemporaryDirectory() as runs:
                code, problem = trial(recipe, Path(runs), plan())
            saved += code == 0 and not problem
            if problem:
                problems.append(problem)
        print(f"{label}: {len(problems)} of {args.trials} ended badly, {saved} stopped while "
              f"training and saved, the rest before training started"
              + (f" ({'; '.join(problems)})" if problems else ""), flush=True)
        rows.append({"case": label, "trials": args.trials, "ended_badly": len(problems),
                     "saved_while_training": saved, "problems": problems})
    write_results(args.results, "interrupts", rows,
                  notes="bad: a hang, an exit status other than 0 / 130 / 143, a traceback, a "
                  "worker outliving the run by 20 s, or a trained run without its files")


if __name__ == "__main__":
    main()

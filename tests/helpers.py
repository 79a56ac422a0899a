"""What several test files share: the checkout's folders, subprocess runs, study files, the
reST tables of docstrings and a few checks. Import as ``from tests.helpers import ...``."""

from __future__ import annotations

import contextlib
import csv
import json
import os
import re
import subprocess
import sys
from collections import deque
from collections.abc import Iterator
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]  # the checkout
DATA = Path(__file__).resolve().parent / "data"  # recorded traces and values
PACKAGE = ROOT / "traffic_dqn"


# --- processes ----------------------------------------------------------------------------------

def run_python(*args: str, timeout: float = 600) -> str:
    """``python ARGS`` in the checkout; its stdout (the test fails on a non-zero exit)."""
    proc = subprocess.run([sys.executable, *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=timeout, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout


def train_in_subprocess(runs_dir: Path, recipe: str, name: str, *settings: str
                        ) -> list[dict[str, str]]:
    """``traffic-dqn train RECIPE --seed 3`` in a fresh process; its metrics.csv rows."""
    proc = subprocess.run(
        [sys.executable, "-m", "traffic_dqn.cli", "train", recipe, "--name", name,
         "--seed", "3", "--runs-dir", str(runs_dir),
         *(arg for key in ("logger.progress=false", *settings) for arg in ("--set", key))],
        capture_output=True, text=True, timeout=600, check=False,
        env={**os.environ, "SDL_VIDEODRIVER": "dummy"},
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    with open(runs_dir / name / "metrics.csv", newline="") as file:
        return list(csv.DictReader(file))


def assert_same_but_the_clock(first: list[dict[str, str]], second: list[dict[str, str]]) -> None:
    """Two runs' metrics rows agree in every column but the wall-clock ones."""
    clock = {"time/wall_seconds", "time/ticks_per_second"}
    assert len(first) == len(second)
    for row_a, row_b in zip(first, second, strict=True):
        assert {k: v for k, v in row_a.items() if k not in clock} == \
            {k: v for k, v in row_b.items() if k not in clock}


def one_error_line(err: str) -> str:
    assert "Traceback" not in err and err.count("\n") == 1, err
    return err


# --- driving --------------------------------------------------------------------------------------

def random_drive(env, seed: int | None, ticks: int) -> list:
    """What a SUMO car saw and did over ``ticks`` seeded random actions, and at the end where
    every other vehicle is, as JSON lists (floats exactly as a subprocess prints them)."""
    obs, info = env.reset(seed=seed)
    rows = [obs.tolist() + [info["x"], info["y"]]]
    for action in np.random.default_rng(1).integers(3, size=ticks):
        obs, reward, _, _, info = env.step(int(action))
        rows.append(obs.tolist() + [reward, info["x"], info["y"], info["collisions"]])
    rows.append(sorted(map(list, env.vehicle_footprints(everywhere=True)[0])))
    return json.loads(json.dumps(rows))


# --- what a refused command leaves ------------------------------------------------------------

def file_tree(root: Path) -> dict[str, bytes | None]:
    """Every path under ``root`` with its bytes (None for a folder)."""
    return {str(p.relative_to(root)): (p.read_bytes() if p.is_file() else None)
            for p in sorted(root.rglob("*"))}


def refused(argv: list[str], capsys, root: Path) -> tuple[str, str]:
    """``traffic-dqn ARGV`` in this process must exit 2 with one line on stderr, no traceback,
    and nothing new or changed under ``root``; its (stdout, stderr)."""
    from traffic_dqn.cli import main

    before = file_tree(root)
    try:
        status = main(argv)
    except SystemExit as stop:  # argparse
        status = stop.code
    out, err = capsys.readouterr()
    assert status == 2, (argv, err)
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert file_tree(root) == before, argv
    return out, err


# --- file systems ---------------------------------------------------------------------------

@contextlib.contextmanager
def tmpfs(mount: Path, options: str) -> Iterator[Path]:
    """A real tmpfs mounted at ``mount`` with ``options`` (needs root, as here; the test is
    skipped where mounting is not allowed), unmounted afterwards."""
    import pytest

    mount.mkdir()
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(mount)],
                          capture_output=True, text=True)
    if made.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {made.stderr.strip()}")
    try:
        yield mount
    finally:
        subprocess.run(["umount", "-l", str(mount)], check=True)


# --- processes a test starts ----------------------------------------------------------------

def is_alive(pid: int) -> bool:
    """The process runs (a zombie has ended, waiting for its parent to reap it)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state != "Z"


def sweep_workers(pid: int) -> list[int]:
    """A sweep's run processes: its children that multiprocessing's spawn started."""
    try:
        children = Path(f"/proc/{pid}/task/{pid}/children").read_text().split()
    except OSError:
        return []
    found = []
    for child in map(int, children):
        try:
            cmdline = Path(f"/proc/{child}/cmdline").read_bytes()
        except OSError:
            continue
        if b"spawn_main" in cmdline and b"resource_tracker" not in cmdline:
            found.append(child)
    return found


# --- studies --------------------------------------------------------------------------------------

def write_study(path: Path, **keys) -> Path:
    """A study file at ``path``: one seed of task1_faithful, named ``tiny``, with ``keys`` over
    that (``set``, ``arms``, ``score``, ...; a key given as None is left out)."""
    from traffic_dqn.training.recipe import to_toml

    data = {"name": "tiny", "recipes": ["task1_faithful"], "seeds": [0], **keys}
    path.write_text(to_toml({k: v for k, v in data.items() if v is not None}))
    return path


def summary_rows(out: Path) -> list[dict]:
    """A study folder's ``summary.csv`` rows."""
    with open(out / "summary.csv", newline="") as f:
        return list(csv.DictReader(f))


# --- docstring tables ---------------------------------------------------------------------------

BORDER = re.compile(r"^=+(?:\s+=+)+\s*$")


def doc_tables(doc: str) -> list[tuple[list[str], list[list[str]]]]:
    """Every reST simple table in ``doc`` as (header cells, rows of cells); a line whose first
    column is blank continues the row above."""
    lines = doc.splitlines()
    borders = [i for i, line in enumerate(lines) if BORDER.match(line)]
    found = []
    for top, below_header, bottom in zip(borders[::3], borders[1::3], borders[2::3], strict=False):
        starts = [m.start() for m in re.finditer(r"=+", lines[top])]

        def cells(line: str, starts=starts) -> list[str]:
            ends = starts[1:] + [None]
            return [line[a:b].strip() for a, b in zip(starts, ends, strict=True)]

        header = cells(lines[top + 1])
        rows: list[list[str]] = []
        for line in lines[below_header + 1:bottom]:
            row = cells(line.ljust(len(lines[top])))
            if row[0] or not rows:
                rows.append(row)
            else:
                rows[-1] = [f"{a} {b}".strip() for a, b in zip(rows[-1], row, strict=True)]
        found.append((header, rows))
    return found


def table(doc: str, *header: str) -> list[list[str]]:
    """The rows of the one table in ``doc`` whose header starts with ``header``."""
    (rows,) = [rows for cells, rows in doc_tables(doc) if tuple(cells[:len(header)]) == header]
    return rows


# --- maps -----------------------------------------------------------------------------------------

def road_component(sand, start):
    """Boolean mask of the road cells 4-connected to ``start``."""
    road = sand == 0
    reached = np.zeros(road.shape, dtype=bool)
    reached[start] = True
    queue = deque([start])
    width, height = road.shape
    while queue:
        x, y = queue.popleft()
        for u, v in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= u < width and 0 <= v < height and road[u, v] and not reached[u, v]:
                reached[u, v] = True
                queue.append((u, v))
    return reached

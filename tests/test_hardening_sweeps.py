"""Sweeps own their study folder and their workers: a second sweep into the folder is refused,
workers end when their driver is killed, every run is checked before any worker starts, and a
``--ray`` address that is not one, or where nothing answers, is one line naming it."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from traffic_dqn.cli import main
from traffic_dqn.training.recipe import to_toml
from traffic_dqn.training.run_folder import StudyFolder

TINY = ["total_ticks=300", "logger.progress=false", "buffer.learning_starts=50"]
ENV = {**os.environ, "SDL_VIDEODRIVER": "dummy"}


def write_study(path: Path, **keys) -> Path:
    path.write_text(to_toml({"name": "tiny", "recipes": ["task1_faithful"], "seeds": [0],
                             "set": TINY, **keys}))
    return path


def tree(root: Path) -> dict[str, bytes | None]:
    return {str(p.relative_to(root)): (p.read_bytes() if p.is_file() else None)
            for p in sorted(root.rglob("*"))}


def refused(argv: list[str], capsys, root: Path) -> tuple[str, str]:
    before = tree(root)
    status = main(argv)
    out, err = capsys.readouterr()
    assert status == 2, (argv, err)
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert tree(root) == before, argv
    return out, err


def test_a_second_sweep_into_a_study_folder_is_refused(tmp_path, capsys):
    study = write_study(tmp_path / "s.toml", seeds=[0, 1])
    runs = tmp_path / "runs"
    with StudyFolder(runs / "tiny"):  # what a live sweep holds
        out, err = refused(["sweep", str(study), "--runs-dir", str(runs)], capsys, tmp_path)
    assert "in use by another traffic-dqn sweep" in err and f"{runs / 'tiny'}" in err
    assert "study tiny: 2 runs in" in out  # the count, before anything starts


def test_a_study_with_a_bad_seed_starts_no_worker(tmp_path, capsys):
    study = write_study(tmp_path / "s.toml", seeds=[0, -1])
    _, err = refused(["sweep", str(study), "--runs-dir", str(tmp_path / "runs")], capsys,
                     tmp_path)
    assert "seeds [-1] out of range" in err


def test_a_study_whose_run_cannot_fit_in_memory_starts_no_worker(tmp_path, capsys):
    study = write_study(tmp_path / "s.toml", set=[*TINY, "buffer.size=10000000000"])
    _, err = refused(["sweep", str(study), "--runs-dir", str(tmp_path / "runs")], capsys,
                     tmp_path)
    assert "buffer.size" in err and "more than this machine's" in err


@pytest.mark.parametrize(("address", "expected"), [
    ("not a host:xx", "--ray 'not a host:xx' is not an address: port 'xx' is not a number"),
    ("not a host:6379", "--ray 'not a host:6379' is not an address: 'not a host' is not a host"),
    ("10.0.0.1", "--ray '10.0.0.1' is not an address: it has no :PORT"),
    ("127.0.0.1:1", "--ray 127.0.0.1:1: nothing answers at 127.0.0.1:1 (Connection refused)"),
])
def test_a_ray_address_that_cannot_be_reached_is_one_line(tmp_path, capsys, address, expected):
    pytest.importorskip("ray")
    study = write_study(tmp_path / "s.toml")
    _, err = refused(["sweep", str(study), "--ray", address, "--runs-dir",
                      str(tmp_path / "runs")], capsys, tmp_path)
    assert expected in err


def _workers(pid: int) -> list[int]:
    """The sweep's run processes (its children started by multiprocessing's spawn)."""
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


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"  # a zombie has ended, waiting for a parent to reap it


@pytest.mark.slow
def test_workers_end_when_their_driver_is_killed_and_resume_is_correct(tmp_path):
    study = write_study(tmp_path / "s.toml", seeds=[0, 1], set=[*TINY, "total_ticks=3000"])
    runs, scratch = tmp_path / "runs", tmp_path / "tmp"
    scratch.mkdir()
    env = {**ENV, "TMPDIR": str(scratch)}  # the workers' temporary run folders
    command = [sys.executable, "-m", "traffic_dqn.cli", "sweep", str(study), "--jobs", "2",
               "--runs-dir", str(runs)]
    driver = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env=env)
    workers: list[int] = []
    try:
        deadline = time.monotonic() + 120
        while len(workers) < 2 and time.monotonic() < deadline:
            workers = _workers(driver.pid)
            time.sleep(0.2)
        assert len(workers) == 2, driver.communicate()
        while not list(scratch.glob("traffic_dqn_sweep_*")) and time.monotonic() < deadline:
            time.sleep(0.2)  # mid-run: past the imports, training in their temporary folders
        time.sleep(1)
        driver.kill()
        driver.communicate()
        deadline = time.monotonic() + 30
        while any(map(_alive, workers)) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert not any(map(_alive, workers)), "a worker outlived its driver"
        # each cleared its temporary run folder on the way out (torch's caches may stay)
        assert list(scratch.glob("traffic_dqn_sweep_*")) == []
    finally:
        for pid in workers:
            if _alive(pid):
                os.kill(pid, signal.SIGKILL)
    resumed = subprocess.run([*command, "--resume"], capture_output=True, text=True, env=env,
                             timeout=600)
    assert resumed.returncode == 0, resumed.stderr
    with open(runs / "tiny" / "summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(r["run"], r["ticks"]) for r in rows] == [("task1_faithful_s0", "3000"),
                                                      ("task1_faithful_s1", "3000")]

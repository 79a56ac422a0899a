"""Sweeps own their study folder and their workers: a second sweep into the folder is refused,
workers end when their driver is killed, every run is checked before any worker starts, and a
``--ray`` address that is not one, or where nothing answers, is one line naming it."""

from __future__ import annotations

import csv
import http.server
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from tests.helpers import is_alive, refused, sweep_workers, write_study
from traffic_dqn.training.run_folder import StudyFolder

TINY = ["total_ticks=300", "logger.progress=false", "buffer.learning_starts=50"]
ENV = {**os.environ, "SDL_VIDEODRIVER": "dummy"}


def write_tiny(path: Path, **keys) -> Path:
    """A study of one task1_faithful run of TINY's budget, ``keys`` over that."""
    return write_study(path, **{"set": TINY, **keys})


def test_a_second_sweep_into_a_study_folder_is_refused(tmp_path, capsys):
    study = write_tiny(tmp_path / "s.toml", seeds=[0, 1])
    runs = tmp_path / "runs"
    with StudyFolder(runs / "tiny"):  # what a live sweep holds
        out, err = refused(["sweep", str(study), "--runs-dir", str(runs)], capsys, tmp_path)
    assert "in use by another traffic-dqn sweep" in err and f"{runs / 'tiny'}" in err
    assert "study tiny: 2 runs in" in out  # the count, before anything starts


def test_a_study_with_a_bad_seed_starts_no_worker(tmp_path, capsys):
    study = write_tiny(tmp_path / "s.toml", seeds=[0, -1])
    _, err = refused(["sweep", str(study), "--runs-dir", str(tmp_path / "runs")], capsys,
                     tmp_path)
    assert "seeds [-1] out of range" in err


def test_a_study_whose_run_cannot_fit_in_memory_starts_no_worker(tmp_path, capsys):
    study = write_tiny(tmp_path / "s.toml", set=[*TINY, "buffer.size=10000000000"])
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
    study = write_tiny(tmp_path / "s.toml")
    _, err = refused(["sweep", str(study), "--ray", address, "--runs-dir",
                      str(tmp_path / "runs")], capsys, tmp_path)
    assert expected in err


class QuietHandler(http.server.BaseHTTPRequestHandler):
    def log_message(self, format, *args) -> None:  # noqa: A002 - the base class's name
        """No log lines: the test reads stderr."""


def test_a_ray_address_where_something_else_answers_is_one_line_at_once(tmp_path, capsys):
    """A server that is not a Ray head (here an HTTP/1 one on loopback) would keep ray.init
    retrying for minutes: it is refused at once, naming the address."""
    pytest.importorskip("ray")
    server = http.server.HTTPServer(("127.0.0.1", 0), QuietHandler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    address = f"127.0.0.1:{server.server_address[1]}"
    try:
        _, err = refused(["sweep", str(write_tiny(tmp_path / "s.toml")), "--ray", address,
                          "--runs-dir", str(tmp_path / "runs")], capsys, tmp_path)
    finally:
        server.shutdown()
        server.server_close()
    assert f"--ray {address}: something answers at {address}, but not a Ray head" in err


@pytest.mark.slow
def test_workers_end_when_their_driver_is_killed_and_resume_is_correct(tmp_path):
    study = write_tiny(tmp_path / "s.toml", seeds=[0, 1], set=[*TINY, "total_ticks=3000"])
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
            workers = sweep_workers(driver.pid)
            time.sleep(0.2)
        assert len(workers) == 2, driver.communicate()
        while not list(scratch.glob("traffic_dqn_sweep_*")) and time.monotonic() < deadline:
            time.sleep(0.2)  # mid-run: past the imports, training in their temporary folders
        time.sleep(1)
        driver.kill()
        driver.communicate()
        deadline = time.monotonic() + 30
        while any(map(is_alive, workers)) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert not any(map(is_alive, workers)), "a worker outlived its driver"
        # each cleared its temporary run folder on the way out (torch's caches may stay)
        assert list(scratch.glob("traffic_dqn_sweep_*")) == []
    finally:
        for pid in workers:
            if is_alive(pid):
                os.kill(pid, signal.SIGKILL)
    resumed = subprocess.run([*command, "--resume"], capture_output=True, text=True, env=env,
                             timeout=600)
    assert resumed.returncode == 0, resumed.stderr
    with open(runs / "tiny" / "summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(r["run"], r["ticks"]) for r in rows] == [("task1_faithful_s0", "3000"),
                                                      ("task1_faithful_s1", "3000")]

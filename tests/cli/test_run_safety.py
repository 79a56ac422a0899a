"""Runs that end cleanly: signals sent to real training processes, disk errors on real file
systems, one run per folder, and resumed runs that line up with uninterrupted ones."""

from __future__ import annotations

import contextlib
import importlib.util
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.helpers import ROOT, one_error_line, tmpfs
from traffic_dqn.cli import main
from traffic_dqn.training.brain import load_brain
from traffic_dqn.training.metrics import read_csv
from traffic_dqn.training.run_folder import RunFolder

QUIET = ["--set", "logger.progress=false"]
ENV = {**os.environ, "SDL_VIDEODRIVER": "dummy"}


STARTED: list[subprocess.Popen] = []


@pytest.fixture(autouse=True)
def _no_process_left():
    yield
    while STARTED:  # a failed test must not leave a training process behind
        proc = STARTED.pop()
        if proc.poll() is None:
            proc.kill()
            proc.communicate()


def start_training(runs_dir: Path, *args: str, recipe: str = "task1_faithful",
                   new_session: bool = False) -> subprocess.Popen:
    proc = subprocess.Popen(
        [sys.executable, "-m", "traffic_dqn.cli", "train", recipe, *QUIET,
         "--runs-dir", str(runs_dir), "--name", "r", *args],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV,
        start_new_session=new_session)
    STARTED.append(proc)
    return proc


def wait_for(condition, proc: subprocess.Popen, timeout: float = 240) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def _bench_interrupts():
    spec = importlib.util.spec_from_file_location(
        "interrupts", ROOT / "bench" / "interrupts.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


#: whether every process of a group ends within 20 s (the resource tracker leaves a moment after)
group_ends = _bench_interrupts().group_ends


def stray_files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if ".tmp" in p.name)


# --- signals -----------------------------------------------------------------------------------

def test_a_second_ctrl_c_while_saving_loses_nothing(tmp_path):
    proc = start_training(tmp_path, "--set", "total_ticks=10000000",
                          "--set", "logger.save_every=50")
    run = tmp_path / "r"
    wait_for(lambda: (run / "brain.pt").exists(), proc)
    proc.send_signal(signal.SIGINT)
    time.sleep(0.3)  # the first save and the pictures take longer than this
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=240)
    assert proc.returncode == 0, err
    assert "Traceback" not in err and "interrupted at tick" in out
    for name in ("brain.pt", "metrics.csv", "reward_curve.png", "drive.png"):
        assert (run / name).is_file(), name
    assert stray_files(run) == []


def test_sigterm_saves_and_exits_like_ctrl_c(tmp_path, capsys):
    proc = start_training(tmp_path, "--set", "total_ticks=10000000",
                          "--set", "logger.save_every=50")
    run = tmp_path / "r"
    wait_for(lambda: (run / "brain.pt").exists(), proc)
    # meanwhile a second writer, here a resume of the live run, is refused
    assert main(["train", str(run), "--resume", *QUIET]) == 2
    assert "in use by another traffic-dqn run" in one_error_line(capsys.readouterr().err)
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=240)
    assert proc.returncode == 0 and "Traceback" not in err, err
    line = next(x for x in out.splitlines() if "interrupted at tick" in x)
    assert line.startswith("SIGTERM")
    tick = int(line.split("at tick ")[1].split(":")[0].replace(",", ""))
    assert load_brain(run / "brain.pt")["tick"] == tick  # saved when stopped, not at a save
    assert (run / "drive.png").is_file()


IN_PROCESS_RUN = {
    "cli": "from traffic_dqn.cli import main\n"
           "main(['train', 'task1_faithful', '--runs-dir', {runs!r}, '--name', 'r',\n"
           "      '--set', 'logger.progress=false', '--set', 'total_ticks=10000000',\n"
           "      '--set', 'logger.save_every=50'])\n",
    "train": "from traffic_dqn.training.recipe import load_recipe\n"
             "from traffic_dqn.training.trainer import train\n"
             "train(load_recipe('task1_faithful', ['logger.progress=false',\n"
             "      'total_ticks=10000000', 'logger.save_every=50']), {runs!r} + '/r')\n",
}


@pytest.mark.parametrize("way", ["cli", pytest.param("train", marks=pytest.mark.slow)])
def test_a_sigterm_ends_a_test_suite_whose_test_is_training(tmp_path, way):
    """A process that runs training in-process (a test suite, a notebook) is stopped by SIGTERM
    as it would be without us: the run saves, then the signal reaches the process's own handler
    (here pytest's: none, so it ends), and no handler of ours is left behind."""
    runs = tmp_path / "runs"
    test_file = tmp_path / "test_long_training.py"
    test_file.write_text("def test_trains_for_ever():\n"
                         + "".join(f"    {line}\n" for line in
                                   IN_PROCESS_RUN[way].format(runs=str(runs)).splitlines())
                         + "    raise AssertionError('the SIGTERM did not end the suite')\n")
    proc = subprocess.Popen([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                             str(test_file)], cwd=tmp_path, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=ENV)
    STARTED.append(proc)
    wait_for(lambda: (runs / "r" / "brain.pt").exists(), proc)
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=240)
    assert proc.returncode == -signal.SIGTERM, (out, err)
    assert load_brain(runs / "r" / "brain.pt")["tick"] > 0


def test_ctrl_c_while_torch_imports_is_one_line_and_no_folder(tmp_path):
    proc = start_training(tmp_path / "runs", "--set", "total_ticks=100")
    maps = Path(f"/proc/{proc.pid}/maps")
    wait_for(lambda: "libtorch" in maps.read_text(), proc, timeout=120)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGINT, err
    assert "interrupted by SIGINT" in one_error_line(err)
    assert list(tmp_path.iterdir()) == []



@pytest.mark.slow
def test_a_terminal_ctrl_c_on_sumo_workers_saves_and_exits(tmp_path):
    """Ctrl-C in a terminal reaches the whole process group: both SUMO workers too."""
    proc = start_training(tmp_path, "--set", "total_ticks=10000000", "--set",
                          "logger.save_every=20", recipe="sumo_grid_default", new_session=True)
    run = tmp_path / "r"
    wait_for(lambda: (run / "brain.pt").exists(), proc, timeout=400)
    os.killpg(proc.pid, signal.SIGINT)
    out, err = proc.communicate(timeout=240)
    assert proc.returncode == 0, err
    assert "Traceback" not in err and "process failed" not in err
    assert load_brain(run / "brain.pt")["tick"] > 0 and (run / "drive.png").is_file()
    assert group_ends(proc.pid), "a worker process outlived the run"


@pytest.mark.slow
def test_a_terminal_ctrl_c_while_sumo_workers_start(tmp_path):
    proc = start_training(tmp_path, "--set", "total_ticks=100", recipe="sumo_grid_default",
                          new_session=True)
    wait_for(lambda: (tmp_path / "r" / "config.toml").exists(), proc, timeout=400)
    os.killpg(proc.pid, signal.SIGINT)  # while the collector starts its worker processes
    out, err = proc.communicate(timeout=240)
    assert proc.returncode == 128 + signal.SIGINT, err
    assert "interrupted by SIGINT" in one_error_line(err)
    assert not (tmp_path / "r").exists()
    assert group_ends(proc.pid), "a worker process outlived the run"


# --- one run, one folder -----------------------------------------------------------------------

def test_a_second_writer_to_a_run_folder_is_refused(tmp_path, capsys):
    run = tmp_path / "task1_faithful"
    tiny = ["train", "task1_faithful", *QUIET, "--set", "total_ticks=20", "--runs-dir",
            str(tmp_path)]
    with RunFolder(run):  # what a live run holds while it starts, before it wrote anything
        assert main([*tiny, "--name", "task1_faithful"]) == 2
        assert "in use by another traffic-dqn run" in one_error_line(capsys.readouterr().err)
        assert list(run.iterdir()) == []
        assert main(tiny) == 0  # without --name a new run goes beside it
        assert (tmp_path / "task1_faithful-2" / "brain.pt").is_file()
    assert main([*tiny, "--name", "task1_faithful"]) == 0


def test_a_run_that_fails_to_start_leaves_no_folder(tmp_path, capsys):
    runs = tmp_path / "new" / "runs"
    assert main(["train", "task1_faithful", *QUIET, "--set", "env.goal_a=[5000, 5000]",
                 "--runs-dir", str(runs)]) == 2  # refused by the env, once the folder exists
    assert "goal_a" in one_error_line(capsys.readouterr().err)
    assert list(tmp_path.iterdir()) == []


def test_resume_removes_only_our_stale_temp_files(tmp_path):
    args = ["--runs-dir", str(tmp_path), "--name", "r"]
    assert main(["train", "task1_faithful", *QUIET, "--set", "total_ticks=100", *args]) == 0
    run = tmp_path / "r"
    left = [".reward_curve.k2_9xq7a.tmp.png", ".brain.ab12cd34.tmp.pt", ".metrics.zz9_00aa.tmp.csv"]
    kept = [".notes.tmp", "my.tmp.png"]
    for name in left + kept:
        (run / name).write_bytes(b"half")
    assert main(["train", str(run), "--resume", "--set", "total_ticks=150"]) == 0
    assert stray_files(run) == sorted(kept)


def test_a_resumed_run_evaluates_on_the_uninterrupted_grid(tmp_path):
    every = ["--set", "logger.eval_every=200", "--set", "logger.eval_ticks=20",
             "--set", "logger.log_every=100", *QUIET]
    assert main(["train", "task1_default", *every, "--set", "total_ticks=600",
                 "--runs-dir", str(tmp_path), "--name", "whole"]) == 0
    assert main(["train", "task1_default", *every, "--set", "total_ticks=300",
                 "--runs-dir", str(tmp_path), "--name", "halves"]) == 0
    assert main(["train", str(tmp_path / "halves"), "--resume", "--set", "total_ticks=600"]) == 0
    for log in ("eval.csv", "metrics.csv"):
        whole = [row["tick"] for row in read_csv(tmp_path / "whole" / log)]
        halves = [row["tick"] for row in read_csv(tmp_path / "halves" / log)]
        assert halves == whole, log
    assert [row["tick"] for row in read_csv(tmp_path / "whole" / "eval.csv")] == [200, 400, 600]


# --- files that cannot be written ----------------------------------------------------------------

def test_runs_dir_or_name_that_cannot_be_a_folder(tmp_path, capsys):
    a_file = tmp_path / "a_file"
    a_file.write_text("mine\n")
    cases = [
        (["--runs-dir", str(a_file)], f"{a_file}", "Not a directory"),
        (["--runs-dir", str(tmp_path), "--name", "a_file"], f"{a_file}", "not a folder"),
        (["--runs-dir", "/proc/traffic_dqn_runs"], "/proc/traffic_dqn_runs", "/proc"),
    ]
    for args, path, cause in cases:
        assert main(["train", "task1_faithful", *QUIET, *args]) == 2, args
        err = one_error_line(capsys.readouterr().err)
        assert path in err and cause in err, err
    assert a_file.read_text() == "mine\n" and sorted(os.listdir(tmp_path)) == ["a_file"]


@pytest.fixture
def small_disk(tmp_path):
    """A real 1 MiB tmpfs (needs root, as here; skipped where mounting is not allowed)."""
    with tmpfs(tmp_path / "disk", "size=1m") as mount:
        yield mount


def fill(disk: Path) -> None:
    with contextlib.suppress(OSError), open(disk / "filler", "wb", buffering=0) as f:
        while True:
            f.write(b"\0" * 4096)


def snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


def test_a_full_disk_is_one_line_and_keeps_the_run(small_disk, capsys):
    args = ["--runs-dir", str(small_disk), "--name", "r"]
    assert main(["train", "task1_faithful", *QUIET, "--set", "total_ticks=100", *args]) == 0
    before = snapshot(small_disk / "r")
    fill(small_disk)
    assert main(["train", str(small_disk / "r"), "--resume", "--set", "total_ticks=200"]) == 2
    err = one_error_line(capsys.readouterr().err)
    assert "No space left on device (ENOSPC)" in err and str(small_disk / "r") in err
    assert snapshot(small_disk / "r") == before
    assert main(["train", "task1_faithful", *QUIET, "--runs-dir", str(small_disk)]) == 2
    assert "ENOSPC" in one_error_line(capsys.readouterr().err)
    assert sorted(os.listdir(small_disk)) == ["filler", "r"]


def test_a_read_only_disk_is_one_line_and_keeps_the_run(small_disk, capsys):
    args = ["--runs-dir", str(small_disk), "--name", "r"]
    assert main(["train", "task1_faithful", *QUIET, "--set", "total_ticks=100", *args]) == 0
    before = snapshot(small_disk / "r")
    subprocess.run(["mount", "-o", "remount,ro", str(small_disk)], check=True)
    assert main(["train", str(small_disk / "r"), "--resume", "--set", "total_ticks=200"]) == 2
    err = one_error_line(capsys.readouterr().err)
    assert "Read-only file system (EROFS)" in err and str(small_disk / "r") in err
    assert main(["train", "task1_faithful", *QUIET, "--runs-dir", str(small_disk)]) == 2
    assert "EROFS" in one_error_line(capsys.readouterr().err)
    assert snapshot(small_disk / "r") == before and os.listdir(small_disk) == ["r"]

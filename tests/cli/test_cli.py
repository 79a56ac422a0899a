"""Every ``traffic-dqn`` command end to end on tiny budgets, and its error paths."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch
from PIL import Image

from traffic_dqn.cli import main
from traffic_dqn.training.brain import load_brain, save_brain

TINY = ["--set", "total_ticks=150", "--set", "logger.progress=false"]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two tiny runs of one recipe (two seeds) and one of another."""
    runs_dir = tmp_path_factory.mktemp("runs")
    for seed in (0, 1):
        assert main(["train", "task1_faithful", *TINY, "--seed", str(seed),
                     "--name", f"faithful-s{seed}", "--runs-dir", str(runs_dir)]) == 0
    assert main(["train", "task2_default", *TINY, "--runs-dir", str(runs_dir)]) == 0
    return runs_dir


def test_train_writes_the_run_folder(runs):
    run = runs / "faithful-s0"
    for name in ("config.toml", "metrics.csv", "eval.csv", "brain.pt", "reward_curve.png",
                 "drive.png"):
        assert (run / name).is_file(), name
    assert Image.open(run / "drive.png").size == (800, 600)
    assert load_brain(run / "brain.pt")["tick"] == 150


def test_train_again_picks_a_fresh_folder(runs, capsys):
    assert main(["train", "task2_default", *TINY, "--runs-dir", str(runs)]) == 0
    assert "task2_default-2" in capsys.readouterr().out
    assert (runs / "task2_default" / "brain.pt").is_file()


def test_resume_continues_the_tick_count(tmp_path):
    args = ["--runs-dir", str(tmp_path), "--name", "r"]
    assert main(["train", "task1_faithful", *TINY, *args]) == 0
    assert main(["train", str(tmp_path / "r"), "--resume", "--set", "total_ticks=300"]) == 0
    assert load_brain(tmp_path / "r" / "brain.pt")["tick"] == 300


def test_evaluate_prints_the_counts_and_writes_a_gif(runs, tmp_path, capsys):
    gif = tmp_path / "drive.gif"
    assert main(["evaluate", str(runs / "faithful-s0"), "--env", "sand:task3", "--ticks", "40",
                 "--video", str(gif), "--frame-every", "10"]) == 0
    out = capsys.readouterr().out
    for line in ("goals reached", "on obstacle", "at a border", "mean reward", "sand:task3",
                 "cells (the world has no metres), mean speed"):
        assert line in out
    with Image.open(gif) as image:
        assert image.n_frames == 4


def test_evaluate_writes_an_mp4(runs, tmp_path):
    mp4 = tmp_path / "drive.mp4"
    assert main(["evaluate", str(runs / "faithful-s0"), "--ticks", "40", "--video", str(mp4),
                 "--frame-every", "4"]) == 0
    import imageio.v3 as iio

    frames = iio.imread(mp4)
    assert frames.shape[0] == 10 and frames.shape[-1] == 3


def test_compare_overlays_runs_and_writes_the_numbers(runs, tmp_path):
    out = tmp_path / "curves.png"
    assert main(["compare", str(runs / "faithful-s0"), str(runs / "faithful-s1"),
                 str(runs / "task2_default"), "-o", str(out)]) == 0
    assert Image.open(out).size[0] > 1000
    with open(out.with_suffix(".csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["run", "seeds", "x_axis", "x", "score_mean", "score_low",
                             "score_high"]
    seeds = {row["run"]: row["seeds"] for row in rows}
    # the two seeds of one recipe form one curve with a band
    assert seeds == {"task1_faithful [sand:task1, faithful]": "2",
                     "task2_default [sand:task2, default]": "1"}
    assert {row["x_axis"] for row in rows} == {"tick", "time/sim_seconds"}


def test_compare_names_the_score_window_the_runs_used(runs, tmp_path):
    from traffic_dqn.studies.compare import _score_label

    both = [runs / "faithful-s0", runs / "task2_default"]
    assert _score_label(both) == "score: mean of the last 1,000 rewards"
    assert main(["train", "task1_faithful", *TINY, "--set", "logger.score_window=50",
                 "--name", "window-50", "--runs-dir", str(tmp_path)]) == 0
    assert _score_label([tmp_path / "window-50"]) == "score: mean of the last 50 rewards"
    assert "each run's" in _score_label([*both, tmp_path / "window-50"])


def test_compare_refuses_a_run_without_metrics(runs, tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "config.toml").write_text((runs / "faithful-s0" / "config.toml").read_text())
    assert main(["compare", str(runs / "faithful-s0"), str(empty)]) == 2
    assert "has no metrics" in capsys.readouterr().err


def test_recipes_lists_the_train_folder(capsys):
    assert main(["recipes"]) == 0
    assert "task1_faithful" in capsys.readouterr().out.split()


def test_errors_are_one_line_without_traceback(runs, tmp_path, capsys):
    corrupt = tmp_path / "corrupt.pt"
    corrupt.write_bytes((runs / "faithful-s0" / "brain.pt").read_bytes()[:500])
    mismatched = tmp_path / "mismatched.pt"
    brain = load_brain(runs / "faithful-s0" / "brain.pt")
    brain = {k: v for k, v in brain.items() if k not in ("format", "version")}
    save_brain(mismatched, {**brain, "n_inputs": 7})
    no_recipe = tmp_path / "no_recipe.pt"
    save_brain(no_recipe, {k: v for k, v in brain.items() if k != "recipe"})
    cases = [
        (["evaluate", str(corrupt)], "not a readable brain file"),
        (["evaluate", str(mismatched)], "takes 7 inputs"),
        (["evaluate", str(tmp_path / "missing.pt")], "no brain file"),
        (["evaluate", str(no_recipe)], "--env BACKEND:WORLD"),
        (["train", "task1_faithful", "--set", "optim.lrr=1"], "Did you mean 'lr'"),
        (["train", "task1_faithful", "--set", "env.map=nowhere.png"], "nowhere.png"),
        (["evaluate", str(runs / "faithful-s0"), "--env", "sand:no_such_map"], "no_such_map"),
    ]
    for argv, expected in cases:  # in-process: an uncaught exception would fail the test
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert expected in err and err.count("\n") == 1, (argv, err)
    # and once as a real process: exit status 2, the message, no traceback
    proc = subprocess.run([sys.executable, "-m", "traffic_dqn.cli", *cases[0][0]],
                          capture_output=True, text=True, cwd=tmp_path,
                          env={**os.environ, "SDL_VIDEODRIVER": "dummy"})
    assert proc.returncode == 2 and cases[0][1] in proc.stderr
    assert "Traceback" not in proc.stderr


def test_ctrl_c_saves_the_brain_and_exits_cleanly(tmp_path):
    env = {**os.environ, "SDL_VIDEODRIVER": "dummy"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "traffic_dqn.cli", "train", "task1_faithful", "--set",
         "total_ticks=10000000", "--set", "logger.progress=false", "--set",
         "logger.log_every=10", "--runs-dir", str(tmp_path), "--name", "r"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    metrics = Path(tmp_path / "r" / "metrics.csv")
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if (tmp_path / "r" / "config.toml").exists():
            time.sleep(2)  # let it train a little
            break
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    assert "interrupted at tick" in err + out
    brain = load_brain(tmp_path / "r" / "brain.pt")
    assert brain["tick"] > 0
    assert metrics.is_file()
    assert isinstance(brain["qnet"]["0.weight"], torch.Tensor)

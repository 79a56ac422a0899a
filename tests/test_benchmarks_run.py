"""The training benchmarks still run end to end (tiny budgets; their figures are not checked)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


def _run(*args: str) -> str:
    proc = subprocess.run([sys.executable, *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


def test_learning_benchmark_prints_its_table(tmp_path):
    out = _run("bench/learning.py", "--tasks", "task1", "--presets", "faithful", "--seeds", "1",
               "--budget", "1500", "--jobs", "1", "--out", str(tmp_path))
    assert "| passes 3 evaluations in a row at (runs) |" in out
    assert "| task1_faithful |" in out


def test_overhead_benchmark_prints_the_ratio():
    out = _run("bench/overhead.py", "--recipe", "task1_faithful", "--cars", "1", "4",
               "--seconds", "0.05", "--repeats", "1")
    lines = out.splitlines()
    header = next(i for i, line in enumerate(lines) if line.split()[:1] == ["cars"])
    assert lines[header].split()[-1] == "ratio"
    for row, cars in zip(lines[header + 1:header + 3], ("1", "4"), strict=True):
        assert row.split()[0] == cars and float(row.split()[-1]) > 0


def test_sumo_training_benchmark_prints_training_beside_env_only():
    out = _run("bench/sumo_training.py", "--ticks", "1024", "--repeats", "1",
               *(arg for key in ("env.vehicles=20", "env.warmup_s=5", "collector.envs=8",
                                 "collector.frames_per_batch=32", "buffer.learning_starts=100",
                                 "logger.eval_ticks=50") for arg in ("--set", key)))
    rates = {line.split()[0]: line for line in out.splitlines()
             if line.split()[:1] in (["env"], ["training"])}
    assert "car-steps/s" in rates["env"] and "of env only" in rates["training"]
    assert out.count("evaluation of 50 ticks") == 3


def test_zero_shot_brain_fine_tunes_in_wall_to_pass(tmp_path):
    out = _run("bench/zero_shot.py", "--seeds", "1", "--maps", "task1", "task3",
               "--set", "total_ticks=2048", "--set", "collector.envs=64",
               "--set", "collector.frames_per_batch=64", "--set", "env.random_maps=4",
               "--check-every", "1024",
               "--keep", str(tmp_path))
    rows = {line.split()[0]: line.split() for line in out.splitlines()[-2:]}
    assert set(rows) == {"task1", "task3"} and rows["task3"][2] == "/"  # "0 / 1" or "1 / 1"
    brain = tmp_path / "seed0" / "brain.pt"
    assert brain.is_file()
    out = _run("bench/wall_to_pass.py", "--recipes", "task3_fast", "--seeds", "1",
               "--budget-ticks", "4096", "--init", str(tmp_path / "seed{seed}" / "brain.pt"),
               "--set", "collector.envs=64", "--set", "collector.frames_per_batch=64")
    assert f"from {tmp_path}" in out and "task3_fast" in out.splitlines()[-1]


def test_evaluation_benchmark_prints_old_beside_new():
    out = _run("bench/evaluation.py", "--runs", "1", "--rounds", "1", "--episodes", "2")
    assert "eval.csv the same in every run: yes" in out
    assert out.count("yes") >= 4 and "NO" not in out  # each comparison counted the same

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
    out = _run("bench/overhead.py", "--recipes", "task1_faithful", "--ticks", "400",
               "--repeats", "1")
    lines = out.splitlines()
    header = next(i for i, line in enumerate(lines) if line.startswith("recipe"))
    assert lines[header].split()[-1] == "ratio"
    row = lines[header + 1].split()
    assert row[0] == "task1_faithful" and float(row[-1]) > 0

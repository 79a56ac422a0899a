"""``traffic-dqn sweep``: study files, the local worker pool, faults, resume, and no Ray."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.helpers import ROOT, summary_rows, sweep_workers, write_study
from traffic_dqn.config import ConfigError
from traffic_dqn.studies.study import load_study, plan
from traffic_dqn.studies.sweep import sweep

TINY = ["total_ticks=300", "logger.eval_every=100", "logger.eval_ticks=200",
        "logger.progress=false", "logger.save_every=1000000000", "buffer.learning_starts=50"]


def write_tiny(path: Path, **keys) -> Path:
    """A study of one task1_faithful run of TINY's budget, ``keys`` over that."""
    return write_study(path, **{"set": TINY, **keys})


def test_unknown_study_key_lists_the_valid_ones(tmp_path):
    path = write_tiny(tmp_path / "s.toml", seed=[1])
    with pytest.raises(ConfigError, match="'seed'.*Did you mean 'seeds'.*Valid keys: name, "
                       "recipes, seeds"):
        load_study(path)
    with pytest.raises(ConfigError, match="unknown key 'passes'.*passes_in_a_row"):
        load_study(write_tiny(tmp_path / "c.toml", criterion={"passes": 2}))


def test_plan_crosses_recipes_grid_and_seeds_and_checks_every_recipe(tmp_path):
    study = load_study(write_tiny(tmp_path / "s.toml", recipes=["task1_faithful", "task2_default"],
                                   seeds=[0, 3], grid={"optim.lr": [0.001, 0.0003]}))
    tasks = plan(study)
    assert len(tasks) == 8
    assert {t.group for t in tasks} == {
        "task1_faithful optim.lr=0.001", "task1_faithful optim.lr=0.0003",
        "task2_default optim.lr=0.001", "task2_default optim.lr=0.0003"}
    assert "task2_default_lr0.0003_s3" in {t.run_name for t in tasks}
    assert ("optim.lr=0.0003" in next(t for t in tasks if t.run_name ==
                                       "task2_default_lr0.0003_s3").overrides)
    bad = load_study(write_tiny(tmp_path / "b.toml", grid={"optim.rate": [1]}))
    with pytest.raises(ConfigError, match="unknown key 'rate'"):
        plan(bad)
    with pytest.raises(ConfigError, match="grid.optim.lr must be a non-empty list"):
        load_study(write_tiny(tmp_path / "e.toml", grid={"optim.lr": []}))


def test_a_run_that_raises_is_recorded_failed_the_others_finish_and_resume_reruns_it(tmp_path):
    broken = tmp_path / "broken.png"
    broken.write_bytes(b"not a png")
    study = load_study(write_tiny(tmp_path / "s.toml", grid={"env.map": ["task1", str(broken)]}))
    out = tmp_path / "runs"
    done = sweep(study, out, jobs=2)
    rows = {r["run"]: r for r in done["rows"]}
    assert len(rows) == 2
    ok = next(r for name, r in rows.items() if name.endswith("maptask1_s0"))
    failed = next(r for r in rows.values() if r is not ok)
    assert ok["status"] in ("passed", "not passed") and ok["ticks"] == 300
    assert failed["status"] == "failed" and "broken.png" in failed["error"]
    assert [r["status"] == "failed" for r in summary_rows(out)] == [False, True]
    assert "failed: " in (out / "summary.md").read_text()
    assert (out / "task1_faithful.png").is_file()
    for name in ("brain.pt", "metrics.csv", "eval.csv", "reward_curve.png", "drive.png",
                 "config.toml", "result.json"):
        assert (out / ok["run"] / name).is_file(), name

    with pytest.raises(ConfigError, match="--resume"):
        sweep(study, out, jobs=1)
    kept = (out / ok["run"] / "brain.pt").stat().st_mtime_ns
    again = sweep(study, out, jobs=1, resume=True)  # the failed run only
    assert (out / ok["run"] / "brain.pt").stat().st_mtime_ns == kept
    assert [r["status"] for r in again["rows"]] == [ok["status"], "failed"]


NO_RAY = ("import sys; sys.modules['ray'] = None; from traffic_dqn.cli import main; "
          "sys.exit(main(sys.argv[1:]))")


@pytest.mark.parametrize("args", [
    ["sweep", "{study}", "--ray", "--runs-dir", "{tmp}"],
    ["train", "task1_faithful", "--set", "collector.backend=ray", "--set", "total_ticks=10",
     "--runs-dir", "{tmp}"],
])
def test_without_ray_installed_ray_asks_for_the_extra(tmp_path, args):
    study = write_tiny(tmp_path / "s.toml")
    argv = [a.format(study=study, tmp=tmp_path / "runs") for a in args]
    proc = subprocess.run([sys.executable, "-c", NO_RAY, *argv], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert "Ray is not installed" in proc.stderr and "traffic_dqn[ray]" in proc.stderr
    assert not list((tmp_path / "runs").rglob("brain.pt"))


def _sweep_process(study: Path, runs: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "traffic_dqn.cli", "sweep", str(study), "--runs-dir", str(runs),
         *extra], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_for(predicate, timeout: float):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError("timed out")


@pytest.mark.slow
def test_a_killed_worker_is_retried_and_the_sweep_finishes(tmp_path):
    study = write_tiny(tmp_path / "s.toml", seeds=[0, 1],
                        set=[*TINY, "total_ticks=1500"])
    proc = _sweep_process(study, tmp_path / "runs", "--jobs", "2")
    try:
        victim = _wait_for(lambda: sweep_workers(proc.pid), 120)[0]
        time.sleep(3)  # mid-run: past the imports
        os.kill(victim, signal.SIGKILL)
        out, err = proc.communicate(timeout=600)
    finally:
        proc.kill()
    assert proc.returncode == 0, err
    assert "died" in err and "retrying" in err
    rows = summary_rows(tmp_path / "runs" / "tiny")
    assert [r["status"] != "failed" for r in rows] == [True, True]
    assert all(int(r["ticks"]) == 1500 for r in rows)


@pytest.mark.slow
def test_ctrl_c_keeps_finished_runs_and_resume_runs_the_rest(tmp_path):
    study = write_tiny(tmp_path / "s.toml", seeds=[0, 1, 2],
                        set=[*TINY, "total_ticks=800"])
    runs = tmp_path / "runs"
    proc = _sweep_process(study, runs, "--jobs", "1")
    try:
        _wait_for(lambda: (runs / "tiny" / "task1_faithful_s0" / "result.json").is_file(), 300)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 130, err
    assert "--resume" in err
    status = {r["run"]: r["status"] for r in summary_rows(runs / "tiny")}
    finished = [run for run, state in status.items() if state != "missing"]
    assert "task1_faithful_s0" in finished and len(finished) < 3
    assert sorted(status) == [f"task1_faithful_s{s}" for s in range(3)]  # the rest: "missing"
    first = json.loads((runs / "tiny" / "task1_faithful_s0" / "result.json").read_text())

    proc = _sweep_process(study, runs, "--jobs", "1", "--resume")
    out, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err
    rows = summary_rows(runs / "tiny")
    assert [r["run"] for r in rows] == [f"task1_faithful_s{s}" for s in range(3)]
    assert json.loads((runs / "tiny" / "task1_faithful_s0" / "result.json").read_text()) == first

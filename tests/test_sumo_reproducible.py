"""Same seed, same SUMO trajectory: in fresh processes, after another env was closed in the same
process, for another seed run first, for a batch of egos, and for a whole training run (real
SUMO, no mocks)."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from traffic_dqn.sumo_env.env import SumoEnv
from traffic_dqn.sumo_env.multi import SumoBatch

TRAFFIC = {"vehicles": 40, "warmup_s": 8.0}
TICKS = 120


def rollout(env: SumoEnv, seed: int, ticks: int = TICKS) -> list:
    """What the car saw and did, and at the end where every other vehicle is (as JSON lists)."""
    obs, info = env.reset(seed=seed)
    rows = [obs.tolist()]
    for action in np.random.default_rng(1).integers(3, size=ticks):
        obs, reward, _, _, info = env.step(int(action))
        rows.append(obs.tolist() + [reward, info["x"], info["y"]])
    rows.append(sorted(map(list, env.vehicle_footprints(everywhere=True)[0])))
    return json.loads(json.dumps(rows))  # floats exactly as a subprocess prints them


def fresh_rollout(seed: int) -> list:
    env = SumoEnv("grid", **TRAFFIC)
    try:
        return rollout(env, seed)
    finally:
        env.close()


def batch_rollout(seed: int) -> list:
    batch = SumoBatch(6, random_start=True, **TRAFFIC)
    try:
        obs, info = batch.reset(seed=seed)
        rows = [obs.tolist()]
        for actions in np.random.default_rng(1).integers(3, size=(TICKS, 6)):
            obs, reward, _, _, info = batch.step(actions)
            rows.append(obs.tolist() + [reward.tolist(), info["x"].tolist(), info["y"].tolist()])
    finally:
        batch.close()
    return json.loads(json.dumps(rows))


def in_fresh_process(function: str, seed: int) -> list:
    """``function(seed)`` of this module in a fresh interpreter (its only libsumo simulation)."""
    script = (f"import json, sys; sys.path.insert(0, {str(Path(__file__).parent)!r}); "
              f"import {Path(__file__).stem} as t; print(json.dumps(t.{function}({seed})))")
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout)


def test_fresh_processes_and_a_second_env_in_one_process_drive_alike():
    first, second = fresh_rollout(5), fresh_rollout(5)  # the second after the first was closed
    assert second == first
    assert in_fresh_process("fresh_rollout", 5) == first
    assert fresh_rollout(6) != first


def test_a_seed_drives_alike_whatever_ran_before_it():
    env = SumoEnv("grid", **TRAFFIC)
    try:
        rollout(env, seed=3)
        after_another = rollout(env, seed=9)  # seed 9's warm-up after seed 3's draws
    finally:
        env.close()
    assert after_another == fresh_rollout(9)


def test_a_batch_of_egos_drives_alike_in_fresh_processes_and_after_sumo_v0():
    first = in_fresh_process("batch_rollout", 2)
    assert in_fresh_process("batch_rollout", 2) == first
    fresh_rollout(5)  # a Sumo-v0 env opened and closed in this process first
    assert batch_rollout(2) == first
    assert batch_rollout(3) != first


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


def _train(runs_dir, name: str) -> list[dict[str, str]]:
    # One car in the training process. With collector.workers > 1 a run does not reproduce,
    # and not because of SUMO: TorchRL's MultiSyncCollector lets the workers collect the next
    # batch while the trainer learns, so which weights chose an action depends on timing.
    return train_in_subprocess(
        runs_dir, "sumo_grid_default", name, "total_ticks=600", "env.vehicles=40",
        "env.warmup_s=10", "collector.workers=1", "collector.frames_per_batch=1",
        "optim.replay_ratio=1")


@pytest.mark.slow
def test_a_seeded_sumo_training_run_reproduces_its_metrics(tmp_path):
    first, second = _train(tmp_path, "a"), _train(tmp_path, "b")
    assert len(first) == 6
    assert int(first[-1]["task/ticks_on_obstacle"]) > 0  # it drove, and not only straight
    assert_same_but_the_clock(first, second)

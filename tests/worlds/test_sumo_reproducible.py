"""Same seed, same SUMO trajectory: in fresh processes, after another env was closed in the same
process, for another seed run first, for a batch of egos, and for a whole training run (real
SUMO, no mocks)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import ROOT, assert_same_but_the_clock, random_drive, train_in_subprocess
from traffic_dqn.sumo_env.env import SumoEnv
from traffic_dqn.sumo_env.multi import SumoBatch

TRAFFIC = {"vehicles": 40, "warmup_s": 8.0}
TICKS = 120


def fresh_rollout(seed: int) -> list:
    env = SumoEnv("grid", **TRAFFIC)
    try:
        return random_drive(env, seed, TICKS)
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
    script = (f"import json, sys; sys.path[:0] = [{str(Path(__file__).parent)!r}, "
              f"{str(ROOT)!r}]; "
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
        random_drive(env, 3, TICKS)
        after_another = random_drive(env, 9, TICKS)  # seed 9's warm-up after seed 3's draws
    finally:
        env.close()
    assert after_another == fresh_rollout(9)


def test_a_batch_of_egos_drives_alike_in_fresh_processes_and_after_sumo_v0():
    first = in_fresh_process("batch_rollout", 2)
    assert in_fresh_process("batch_rollout", 2) == first
    fresh_rollout(5)  # a Sumo-v0 env opened and closed in this process first
    assert batch_rollout(2) == first
    assert batch_rollout(3) != first


# One car in the training process. With collector.workers > 1 a run does not reproduce,
# and not because of SUMO: TorchRL's MultiSyncCollector lets the workers collect the next
# batch while the trainer learns, so which weights chose an action depends on timing.
ONE_CAR = ("total_ticks=600", "env.vehicles=40", "env.warmup_s=10", "collector.workers=1",
           "collector.frames_per_batch=1", "optim.replay_ratio=1")


@pytest.mark.slow
def test_a_seeded_sumo_training_run_reproduces_its_metrics(tmp_path):
    first, second = (train_in_subprocess(tmp_path, "sumo_grid_default", name, *ONE_CAR)
                     for name in "ab")
    assert len(first) == 6
    assert int(first[-1]["task/ticks_on_obstacle"]) > 0  # it drove, and not only straight
    assert_same_but_the_clock(first, second)

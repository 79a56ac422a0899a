"""Several SUMO envs at once: one per worker process (libsumo runs one simulation per process)."""

from __future__ import annotations

import multiprocessing
import os
import subprocess
import sys

import numpy as np
import pytest

LIGHT_TRAFFIC = {"vehicles": 20, "warmup_s": 5.0}
TICKS = 50


def drive(seed: int, barrier, results) -> None:
    """Worker: its own SumoEnv, stepping in lockstep with the other worker."""
    from traffic_dqn.sumo_env.env import SumoEnv

    env = SumoEnv("grid", **LIGHT_TRAFFIC)
    try:
        env.reset(seed=seed)
        actions = np.random.default_rng(seed).integers(3, size=TICKS)
        for action in actions:
            barrier.wait(timeout=60)
            obs, reward, terminated, truncated, info = env.step(int(action))
        results.put((seed, os.getpid(), info["tick"], obs.tolist()))
    finally:
        env.close()


def test_two_worker_processes_each_with_its_own_simulation():
    context = multiprocessing.get_context("spawn")  # a fresh interpreter: no inherited libsumo
    barrier, results = context.Barrier(2), context.Queue()
    workers = [context.Process(target=drive, args=(seed, barrier, results)) for seed in (1, 2)]
    for worker in workers:
        worker.start()
    try:
        done = sorted(results.get(timeout=120) for _ in workers)
    finally:
        for worker in workers:
            worker.join(timeout=60)
    assert [worker.exitcode for worker in workers] == [0, 0]
    (_, pid_1, ticks_1, obs_1), (_, pid_2, ticks_2, obs_2) = done
    assert pid_1 != pid_2 and pid_1 != os.getpid()
    assert ticks_1 == ticks_2 == TICKS
    assert obs_1 != obs_2  # different seeds and actions: two separate simulations


def make_gym_env():
    import gymnasium as gym
    from torchrl.envs import GymWrapper

    import traffic_dqn  # noqa: F401 - registers the env in the worker

    # GymWrapper, not GymEnv: GymEnv first tries make(..., frameskip=...), which the env's
    # strict keyword check refuses
    return GymWrapper(gym.make("traffic_dqn/Sumo-v0", scenario="grid", **LIGHT_TRAFFIC))


@pytest.mark.slow
def test_torchrl_multisync_collector_with_two_sumo_workers():
    from torchrl.collectors import MultiSyncCollector

    collector = MultiSyncCollector([make_gym_env, make_gym_env], frames_per_batch=40,
                                   total_frames=80)
    try:
        batches = list(collector)
    finally:
        collector.shutdown()
    assert len(batches) == 2
    assert batches[0]["next", "observation"].shape[-1] == 5


@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["grid", "highway", "roundabout", "intersection"])
def test_each_scenario_trains_with_its_recipe(tmp_path, scenario):
    """``traffic-dqn train`` runs each scenario's recipe in train/, two SUMO worker processes."""
    proc = subprocess.run(
        [sys.executable, "-m", "traffic_dqn.cli", "train", f"sumo_{scenario}_default",
         "--set", "total_ticks=200", "--set", "logger.progress=false",
         "--runs-dir", str(tmp_path)],
        capture_output=True, text=True, timeout=600,
        env={**os.environ, "SDL_VIDEODRIVER": "dummy"},
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    rows = (tmp_path / f"sumo_{scenario}_default" / "metrics.csv").read_text().splitlines()
    assert rows[-1].split(",")[0] == "200"

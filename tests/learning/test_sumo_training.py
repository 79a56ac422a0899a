"""The trainer driving K SUMO egos in one simulation (``SumoBatch``), against real SUMO and
TorchRL: the collector's cars share this process's simulation, the evaluation drives in a
process of its own and means what it always meant, and a seeded run reproduces its metrics."""

from __future__ import annotations

import pytest

from tests.helpers import assert_same_but_the_clock, train_in_subprocess
from traffic_dqn.config import ConfigError
from traffic_dqn.sumo_env.multi import SumoBatch
from traffic_dqn.training.evaluate import greedy_rollout
from traffic_dqn.training.metrics import read_csv
from traffic_dqn.training.recipe import load_recipe
from traffic_dqn.training.trainer import Learner

#: a small, quick SUMO world for the tests (the recipe's own is 60 vehicles, 60 s of warm-up)
LIGHT = ["env.vehicles=20", "env.warmup_s=5", "logger.progress=false"]


def small_fast_recipe(*overrides: str):
    return load_recipe("sumo_grid_fast", [
        *LIGHT, "collector.envs=4", "collector.frames_per_batch=8", "total_ticks=200",
        "buffer.learning_starts=50", "buffer.batch_size=32", "optim.replay_ratio=0.25",
        "logger.log_every=100", "logger.eval_every=200", "logger.eval_ticks=60", *overrides])


def test_k_egos_train_in_one_simulation_and_the_evaluation_in_its_own(tmp_path):
    recipe = small_fast_recipe()
    learner = Learner(recipe, tmp_path / "run")
    try:
        assert isinstance(learner.env.world, SumoBatch) and learner.env.world.n_cars == 4
        while not learner.done:
            learner.step()
    finally:
        learner.close()  # closes this process's simulation, and the evaluation process
    rows = read_csv(tmp_path / "run" / "metrics.csv")
    assert [int(row["tick"]) for row in rows] == [104, 200]
    assert float(rows[-1]["time/sim_seconds"]) == pytest.approx(200 / 4 * 0.1)
    assert learner.progress.updates > 0
    # the evaluation: greedy, learning off, in the env of [env.eval] (one car from the start),
    # exactly what a rollout of the final network gives here
    (evaluated,) = read_csv(tmp_path / "run" / "eval.csv")
    spec = learner.spec.for_evaluation()
    assert spec.kwargs["random_start"] is False
    here = greedy_rollout(learner.qnet, spec, 60, seed=recipe.seed).row(200)
    assert {key: float(value) for key, value in evaluated.items()} == pytest.approx(here)


def test_several_egos_need_random_starts(tmp_path):
    recipe = small_fast_recipe("env.random_start=false")
    with pytest.raises(ConfigError, match="set random_start=True"):
        Learner(recipe, tmp_path / "run")
    assert not (tmp_path / "run").exists()


@pytest.mark.slow
def test_a_seeded_sumo_batch_training_run_reproduces_its_metrics(tmp_path):
    """16 egos in the training process's simulation, an evaluation in the middle."""
    settings = ("collector.envs=16", "collector.frames_per_batch=64", "total_ticks=6400",
                "buffer.learning_starts=500", "logger.log_every=1024",
                "logger.eval_every=3200", "logger.eval_ticks=100")
    first, second = (train_in_subprocess(tmp_path, "sumo_grid_fast", name, *LIGHT, *settings)
                     for name in "ab")
    assert len(first) == 7
    assert int(first[-1]["task/ticks_on_obstacle"]) > 0
    assert_same_but_the_clock(first, second)
    assert (tmp_path / "a" / "eval.csv").read_text() == (tmp_path / "b" / "eval.csv").read_text()


@pytest.mark.slow
def test_worker_processes_each_drive_a_batch_of_egos(tmp_path):
    """collector.workers = 2, envs = 3: two simulations of three egos, in two processes."""
    rows = train_in_subprocess(
        tmp_path, "sumo_grid_fast", "w", *LIGHT, "collector.workers=2", "collector.envs=3",
        "collector.frames_per_batch=6", "total_ticks=300", "buffer.learning_starts=50",
        "logger.log_every=150", "logger.eval_every=300", "logger.eval_ticks=50")
    assert [int(row["tick"]) for row in rows] == [150, 300]
    assert float(rows[-1]["time/sim_seconds"]) == pytest.approx(300 / 6 * 0.1)
    (evaluated,) = read_csv(tmp_path / "w" / "eval.csv")
    assert int(evaluated["tick"]) == 300

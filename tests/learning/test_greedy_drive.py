"""The compiled greedy drive (``SandBatch.drive_greedy`` through ``GreedyDriver``) against
``greedy_rollout`` (Sand-v0 stepped through Gymnasium, the network in numpy), on the same brains
and env configs: the same counts, the same total reward to the last bit, the same positions at
every tick."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from torchrl.modules import MLP

from traffic_dqn.backends import EnvSpec, get_backend
from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env.batch import SandBatch, pack_network
from traffic_dqn.training import evaluate
from traffic_dqn.training.brain import BrainError
from traffic_dqn.training.evaluate import EvalResult, GreedyDriver, greedy_rollout
from traffic_dqn.training.recipe import load_recipe
from traffic_dqn.training.trainer import Learner

QUIET = ["logger.progress=false"]
#: env configs evaluations use: the recipes' [env.eval] (the centre, never truncated), seeded
#: random starts with truncation, generated maps
CONFIGS = {
    "task1": ("task1", {"max_ticks": 0}),
    "task3": ("task3", {"max_ticks": 0}),
    "task2_random_starts": ("task2", {"random_start": True, "max_ticks": 700}),
    "random_maps": ("random", {"random_start": True, "random_goals": True, "max_ticks": 0}),
}


def _counts(result: EvalResult) -> tuple:
    return (result.ticks, result.goals_reached, result.ticks_on_obstacle, result.ticks_at_border,
            result.total_reward)


@pytest.fixture(scope="module")
def trained_qnet(tmp_path_factory):
    """A task1_fast network after 6,144 ticks: it reaches goals and still touches sand."""
    recipe = load_recipe("task1_fast", [*QUIET, "total_ticks=6144", "collector.envs=256",
                                        "collector.frames_per_batch=256", "logger.eval_every=0"])
    learner = Learner(recipe, tmp_path_factory.mktemp("trained") / "run")
    while not learner.done:
        learner.step()
    learner.close()
    return learner.qnet


def _random_qnet(seed: int, activation=torch.nn.ReLU, hidden=(30,)) -> torch.nn.Module:
    torch.manual_seed(seed)
    return MLP(in_features=5, out_features=3, num_cells=list(hidden), activation_class=activation)


@pytest.mark.parametrize("config", CONFIGS)
def test_the_compiled_drive_counts_what_the_rollout_counts(config, trained_qnet):
    world, kwargs = CONFIGS[config]
    spec = EnvSpec("sand", world, kwargs)
    driver = GreedyDriver(spec, episodes=3)
    assert driver.world is not None  # sand declares its batch world's drive
    brains = {"trained": trained_qnet, "random relu": _random_qnet(2),
              "random tanh": _random_qnet(0, torch.nn.Tanh, (30, 16))}
    goals = 0
    for name, qnet in brains.items():
        for seed in (0, 7):
            expected = greedy_rollout(qnet, spec, ticks=1500, episodes=3, seed=seed, trace=True)
            got = driver.drive(qnet, ticks=1500, seed=seed, trace=True)  # one world, reused
            assert _counts(got) == _counts(expected), (name, seed)
            assert got.trace == expected.trace, (name, seed)
            assert got.cells_driven == pytest.approx(expected.cells_driven, rel=1e-12)
            assert got.mean_speed == pytest.approx(expected.mean_speed, rel=1e-12)
            goals += expected.goals_reached
    assert goals > 0  # the comparison saw goal flips


def test_the_trained_brain_reaches_goals_on_task1(trained_qnet):
    result = GreedyDriver(EnvSpec("sand", "task1", {"max_ticks": 0})).drive(trained_qnet, 5000)
    assert result.goals_reached >= 3 and result.ticks == 5000


def test_a_diverged_network_drives_as_numpys_argmax_of_nan():
    qnet = _random_qnet(1)
    with torch.no_grad():
        qnet[-1].bias[1] = float("nan")  # argmax of [q0, nan, q2] is 1
    spec = EnvSpec("sand", "task2", {"max_ticks": 0})
    expected = greedy_rollout(qnet, spec, ticks=400)
    assert _counts(GreedyDriver(spec).drive(qnet, 400)) == _counts(expected)


def test_the_trainers_evaluations_are_the_rollouts(tmp_path):
    recipe = load_recipe("task1_fast", [*QUIET, "total_ticks=2048", "collector.envs=256",
                                        "collector.frames_per_batch=256",
                                        "logger.eval_every=1024", "logger.eval_ticks=1500"])
    learner = Learner(recipe, tmp_path / "run")
    while not learner.done:
        learner.step()
    learner.close()
    assert len(learner.evals.rows) == 2
    expected = greedy_rollout(learner.qnet, learner.spec.for_evaluation(), 1500, seed=0)
    assert learner.evaluate().row(2048) == expected.row(2048)


def test_a_layer_it_cannot_run_is_still_a_brain_error():
    qnet = MLP(in_features=5, out_features=3, num_cells=[8], activation_class=torch.nn.SiLU)
    with pytest.raises(BrainError, match="has a SiLU layer"):
        GreedyDriver(EnvSpec("sand", "task1", {})).drive(qnet, 100)


def test_a_layer_taught_to_numpy_only_drives_in_the_rollout(monkeypatch):
    monkeypatch.setitem(evaluate.NUMPY_ACTIVATIONS, torch.nn.SiLU,
                        lambda h: np.multiply(h, 1.0 / (1.0 + np.exp(-h)), out=h))
    qnet = MLP(in_features=5, out_features=3, num_cells=[8], activation_class=torch.nn.SiLU)
    spec = EnvSpec("sand", "task1", {"max_ticks": 0})
    got = GreedyDriver(spec).drive(qnet, 300)
    assert _counts(got) == _counts(greedy_rollout(qnet, spec, 300))


def test_only_backends_that_declare_it_drive_in_their_batch_world():
    assert get_backend("sand").batch_greedy_drive
    assert not get_backend("sumo").batch_greedy_drive  # libsumo: rollouts in its own process
    with pytest.raises(ValueError, match="'silu': the greedy drive runs linear, relu, tanh"):
        pack_network([("silu",)])


def test_the_world_is_left_as_its_steps_leave_it():
    """After a drive, the cars go on as Sand-v0 would: the state and last observation agree."""
    qnet = _random_qnet(3)
    policy = evaluate.GreedyPolicy(qnet)
    world = SandBatch(2, map="task2", random_start=True)
    world.drive_greedy(policy.network, 200, seed=5)
    obs, *_ = world.step(np.zeros(2, dtype=np.int64))
    spec = EnvSpec("sand", "task2", {"random_start": True})
    for car in range(2):
        env = spec.make_gym()
        scalar_obs, _ = env.reset(seed=5 + car)
        for _ in range(200):
            scalar_obs, *_ = env.step(policy(scalar_obs))
        scalar_obs, *_ = env.step(0)
        env.close()
        assert np.array_equal(obs[car], scalar_obs)


@pytest.mark.parametrize("max_ticks", [0, 30])
def test_k_cars_at_once_count_what_k_rollouts_from_their_seeds_count(max_ticks, trained_qnet):
    """``evaluate --cars K`` (``batch_rollout``): K cars in one batch world from random starts,
    car i seeded ``seed + i``, counted as K Gymnasium rollouts with those seeds; a car whose
    episode ended (max_ticks 30 of 50 ticks) stops counting while the others drive on."""
    spec = EnvSpec("sand", "task2", {"max_ticks": max_ticks})
    together = evaluate.batch_rollout(trained_qnet, spec, cars=3, ticks=50, episodes=2, seed=7)
    alone = [greedy_rollout(trained_qnet, EnvSpec("sand", "task2", {**spec.kwargs,
                                                                     "random_start": True}),
                            ticks=50, seed=seed) for seed in (7, 8, 9, 10, 11, 12)]
    assert together.ticks == sum(r.ticks for r in alone) == (180 if max_ticks else 300)
    for count in ("goals_reached", "ticks_on_obstacle", "ticks_at_border"):
        assert getattr(together, count) == sum(getattr(r, count) for r in alone), count
    assert together.total_reward == pytest.approx(sum(r.total_reward for r in alone))
    assert together.cells_driven == pytest.approx(sum(r.cells_driven for r in alone))


def test_k_cars_at_once_need_a_batch_world_and_sand_draws_no_frames_of_them(trained_qnet):
    with pytest.raises(ConfigError, match="SandBatch of backend 'sand' draws no frames"):
        evaluate.batch_rollout(trained_qnet, EnvSpec("sand", "task1", {}), cars=2, ticks=5,
                               record_every=1)
    with pytest.raises(ConfigError, match="no batch world of its own"):
        evaluate.batch_rollout(trained_qnet, EnvSpec("highway", "highway", {}), cars=2, ticks=5)

"""The training stack on the real sand env: recipes, the loop, brains, resume, metrics."""

from __future__ import annotations

import re
import tomllib

import numpy as np
import pytest
import torch

from traffic_dqn.backends import EnvSpec, parse_env_table
from traffic_dqn.config import ConfigError
from traffic_dqn.training import metrics as metrics_module
from traffic_dqn.training import recipe as recipe_module
from traffic_dqn.training.agent import make_actor, make_exploring_policy
from traffic_dqn.training.brain import BrainError, load_brain, save_brain
from traffic_dqn.training.envs import DrivingBatchEnv
from traffic_dqn.training.evaluate import greedy_rollout
from traffic_dqn.training.metrics import read_csv
from traffic_dqn.training.recipe import RECIPE_DIR, load_recipe
from traffic_dqn.training.trainer import (
    SAMPLE_ROWS,
    DistinctSampler,
    Learner,
    draw_batches,
    make_buffer,
    train,
)

QUIET = ["logger.progress=false"]


def _random_policy_score(ticks: int, seed: int = 0) -> float:
    env = EnvSpec("sand", "task1", {"max_ticks": 0}).make_gym()
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    rewards = [env.step(int(rng.integers(3)))[1] for _ in range(ticks)]
    env.close()
    return float(np.mean(rewards[-1000:]))


@pytest.fixture(scope="module")
def faithful_task1(tmp_path_factory):
    """A faithful run of 3,000 ticks on task1, shared by the tests that need a trained brain."""
    run = tmp_path_factory.mktemp("faithful") / "run"
    train(load_recipe("task1_faithful", [*QUIET, "total_ticks=3000"]), run)
    return run


def _assert_beats_random(run):
    rows = read_csv(run / "metrics.csv")
    assert rows[-1]["tick"] >= 3000
    random_score = _random_policy_score(3000)
    assert rows[-1]["reward/score"] > random_score + 0.2, (rows[-1], random_score)
    assert rows[-1]["task/goals_reached"] >= 3
    assert (run / "reward_curve.png").stat().st_size > 10_000


def test_short_faithful_training_beats_a_random_policy_on_task1(faithful_task1):
    _assert_beats_random(faithful_task1)


def test_short_default_training_beats_a_random_policy_on_task1(tmp_path):
    train(load_recipe("task1_default", [*QUIET, "total_ticks=3000"]), tmp_path / "run")
    _assert_beats_random(tmp_path / "run")


def test_every_recipe_in_train_loads():
    names = sorted(p.stem for p in RECIPE_DIR.glob("*.toml"))
    for task in ("task1", "task2", "task3", "complex"):
        for preset in ("faithful", "default"):
            assert f"{task}_{preset}" in names
    for name in names:
        recipe = load_recipe(name)
        parse_env_table(recipe.env)
        # a recipe's name says its preset; the traffic recipes say their world and posing
        # (<backend>_<scenario>_traffic), their preset is their base's
        assert recipe.preset in name or recipe.preset == "custom" or name.endswith("_traffic")


def test_faithful_recipes_match_spec_dqn_rows():
    for task in ("task1", "task2", "task3", "complex"):
        r = load_recipe(f"{task}_faithful")
        assert r.agent.hidden == (30,)
        assert (r.agent.exploration, r.agent.softmax_beta) == ("softmax", 100.0)
        assert (r.loss.loss_function, r.loss.gamma, r.loss.target_update) == (
            "smooth_l1", 0.9, "none")
        assert not r.loss.double_dqn
        assert r.optim.lr == 0.001
        assert (r.buffer.size, r.buffer.batch_size, r.buffer.learning_starts) == (
            100_000, 100, 100)
        assert r.buffer.distinct and not r.buffer.prioritized
        assert (r.collector.envs, r.collector.frames_per_batch, r.optim.replay_ratio) == (
            1, 1, 1)
        assert r.env["map"] == task and r.env["max_ticks"] == 0


def test_unknown_recipe_keys_are_rejected_with_the_valid_ones(tmp_path):
    with pytest.raises(ConfigError, match=r"unknown key 'lrr'.*Did you mean 'lr'.*Valid keys: lr"):
        load_recipe("task1_faithful", ["optim.lrr=0.1"])
    with pytest.raises(ConfigError, match="unknown key 'totl_ticks'"):
        load_recipe("task1_faithful", ["totl_ticks=5"])
    with pytest.raises(ConfigError, match="must be a number"):
        load_recipe("task1_faithful", ["optim.lr=fast"])
    with pytest.raises(ConfigError, match="multiple of"):
        load_recipe("task1_default", ["collector.frames_per_batch=5"])
    with pytest.raises(ConfigError, match="unknown backend 'snad'.*Did you mean 'sand'"):
        load_recipe("task1_faithful", ["env.backend=snad"])
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\ntotal_ticks = 10\n[env]\nmap = "task1"\n[optim\n')
    with pytest.raises(ConfigError, match="not valid TOML"):
        load_recipe(bad)
    with pytest.raises(ConfigError, match="not found.*task1_faithful"):
        load_recipe("no_such_recipe")


def test_env_keys_of_a_recipe_are_checked_when_it_is_read():
    """Against the backend's declared config classes, before any env is built."""
    with pytest.raises(ConfigError, match=r"unknown key 'max_tick' in \[env\].*max_ticks"):
        load_recipe("task1_faithful", ["env.max_tick=3"])
    with pytest.raises(ConfigError, match=r"unknown key 'max_tick' in \[env.eval\]"):
        load_recipe("task1_default", ["env.eval.max_tick=3"])
    with pytest.raises(ConfigError, match=r"env.road_speed = 0.0 is out of range: it must be > 0"):
        load_recipe("task1_faithful", ["env.road_speed=0"])


def test_lean_learner_keys_are_checked():
    with pytest.raises(ConfigError, match=r"replay_ratio = 0.0 is out of range: it must be > 0"):
        load_recipe("task1_default", ["optim.replay_ratio=0"])
    with pytest.raises(ConfigError, match=r"batch_size \(200000\) must be at most buffer.size"):
        load_recipe("task1_default", ["buffer.batch_size=200000"])
    with pytest.raises(ConfigError, match="device = 'gpu' is not one of 'cpu', 'cuda', 'auto'"):
        load_recipe("task1_default", ["device=gpu"])
    with pytest.raises(ConfigError, match="updates_per_batch is now optim.replay_ratio"):
        load_recipe("task1_default", ["optim.updates_per_batch=4"])
    assert load_recipe("task1_default", ["optim.replay_ratio=0.0625"]).optim.replay_ratio == 0.0625


def test_a_fractional_replay_ratio_carries_over_between_batches(tmp_path):
    recipe = load_recipe("task1_default", [*QUIET, "total_ticks=400", "collector.envs=8",
                                           "collector.frames_per_batch=8",
                                           "optim.replay_ratio=0.1", "loss.n_steps=1",
                                           "device=auto"])
    learner = Learner(recipe, tmp_path / "run")
    while not learner.done:
        learner.step()
    # batches of 8 ticks learn from the one that ends at tick 104 (memory holds > 100) on
    learned_ticks = learner.progress.tick - 96
    assert learner.progress.updates == int(learned_ticks * 0.1 + 1e-9)
    assert next(learner.qnet.parameters()).device == learner.device
    learner.close()


def test_docs_tables_match_the_code():
    doc_columns = re.findall(r"^(\S+)\s{2,}\S", metrics_module.__doc__, re.M)
    doc_columns = [c for c in doc_columns if c not in ("column",) and not c.startswith("=")]
    assert doc_columns == [*metrics_module.METRIC_COLUMNS, *metrics_module.EVAL_COLUMNS]
    tables = re.findall(r"^(\w+)\s{2,}\S", recipe_module.__doc__, re.M)
    sections = [t for t in tables if t != "table"]
    fields = [f for f in recipe_module.Recipe.__dataclass_fields__
              if f not in ("name", "total_ticks", "preset", "seed", "device", "threads")]
    assert sections == fields


def test_distinct_sampler_never_repeats_within_a_batch():
    buffer = make_buffer(recipe_module.BufferConfig(size=500, batch_size=100, distinct=True))
    from tensordict import TensorDict

    buffer.extend(TensorDict({"i": torch.arange(150)}, batch_size=[150]))
    assert isinstance(buffer._sampler, DistinctSampler)
    for _ in range(50):
        batch = buffer.sample(100)
        assert len(set(batch["i"].tolist())) == 100


def test_batches_drawn_together_are_those_drawn_one_by_one():
    from tensordict import TensorDict

    cfg = recipe_module.BufferConfig(size=500, batch_size=100, distinct=False)
    buffer = make_buffer(cfg)
    buffer.extend(TensorDict({"i": torch.arange(300)}, batch_size=[300]))
    count = SAMPLE_ROWS // cfg.batch_size + 3  # two calls: a full one and a part
    torch.manual_seed(5)
    together = [batch["i"] for batch in draw_batches(buffer, cfg, count)]
    torch.manual_seed(5)
    one_by_one = [buffer.sample(cfg.batch_size)["i"] for _ in range(count)]
    assert len(together) == count
    assert all(torch.equal(a, b) for a, b in zip(together, one_by_one, strict=True))


def test_batch_env_specs_and_steps_match_the_gym_env():
    from torchrl.envs.utils import check_env_specs

    env = DrivingBatchEnv(EnvSpec("sand", "task2", {}), n_envs=3, seed=7)
    check_env_specs(env)
    td = env.reset()
    gym_env = EnvSpec("sand", "task2", {}).make_gym()
    obs, _ = gym_env.reset(seed=8)  # car 1 of the batch is seeded with seed + 1
    assert np.allclose(td["observation"][1].numpy(), obs)
    td["action"] = torch.tensor([0, 1, 2])
    out = env.step(td)["next"]
    obs, reward, *_ = gym_env.step(1)
    assert np.allclose(out["observation"][1].numpy(), obs)
    assert out["reward"][1].item() == pytest.approx(reward)
    env.close()
    gym_env.close()


def test_gym_batch_follows_the_batch_world_contract():
    from traffic_dqn.driving import INFO_KEYS, REWARD_TERMS
    from traffic_dqn.training.envs import make_batch_world

    spec = EnvSpec("sand", "task2", {"max_ticks": 3})
    world = make_batch_world(spec, 3)
    scalar = [spec.make_gym() for _ in range(3)]
    assert world.n_cars == 3 and world.seconds_per_tick == pytest.approx(1 / 60)
    assert world.observation_space == scalar[0].observation_space
    obs, info = world.reset(seed=5)
    assert obs.dtype == np.float32 and obs.shape == (3, 5)
    assert (info["reward_term"] == -1).all()
    for i, env in enumerate(scalar):
        assert np.array_equal(obs[i], env.reset(seed=5 + i)[0])
    for _ in range(3):
        actions = np.array([0, 1, 2])
        obs, reward, terminated, truncated, info = world.step(actions)
        assert set(info) == set(INFO_KEYS) | {"collision"}
        for i, env in enumerate(scalar):
            o, r, term, trunc, inf = env.step(int(actions[i]))
            assert np.array_equal(obs[i], o) and reward[i] == np.float32(r)
            assert (terminated[i], truncated[i]) == (term, trunc)
            assert REWARD_TERMS[info["reward_term"][i]] == inf["reward_term"]
            assert info["x"][i] == inf["x"] and not info["collision"][i]
            assert info["rewards"][inf["reward_term"]][i] == np.float32(r)
    assert truncated.all()  # no auto-reset: a finished car waits for reset(mask=...)
    obs_before = obs.copy()
    obs, _ = world.reset(mask=np.array([False, True, False]))
    assert np.array_equal(obs[[0, 2]], obs_before[[0, 2]])
    assert np.array_equal(obs[1], scalar[1].reset()[0])  # its own RNG continues
    world.close()


@pytest.mark.parametrize("loss_keys", [
    {},  # the original: no target network
    {"double_dqn": True, "target_update": "hard", "target_update_interval": 2},
    {"target_update": "soft", "tau": 0.1, "loss_function": "l2", "gamma": 0.98},
    {"weighted": True},  # prioritized replay's importance weights
])
def test_lean_loss_matches_torchrl_dqn_loss_bit_for_bit(loss_keys):
    from tensordict import TensorDict
    from torchrl.data import Categorical
    from torchrl.objectives import DQNLoss, HardUpdate, SoftUpdate

    from traffic_dqn.training.agent import LeanDQNLoss, make_qnet

    loss_keys = dict(loss_keys)
    weighted = loss_keys.pop("weighted", False)
    cfg = recipe_module.LossConfig(**loss_keys)
    torch.manual_seed(0)
    qnet = make_qnet(5, 3, (30,))
    ours = LeanDQNLoss(qnet, cfg)
    twin = make_qnet(5, 3, (30,))
    twin.load_state_dict(qnet.state_dict())
    theirs = DQNLoss(make_actor(twin, Categorical(3)), loss_function=cfg.loss_function,
                     delay_value=cfg.target_update != "none", double_dqn=cfg.double_dqn,
                     action_space=Categorical(3))
    theirs.make_value_estimator(gamma=cfg.gamma)
    updater = {"hard": lambda: HardUpdate(theirs, value_network_update_interval=2),
               "soft": lambda: SoftUpdate(theirs, tau=cfg.tau), "none": lambda: None}[
        cfg.target_update]()
    opt_ours = torch.optim.Adam(qnet.parameters(), lr=0.01)
    opt_theirs = torch.optim.Adam(twin.parameters(), lr=0.01)
    for step in range(6):
        n = 64
        batch = TensorDict({
            "observation": torch.rand(n, 5) * 2 - 1, "action": torch.randint(3, (n,)),
            "steps_to_next_obs": torch.randint(1, 4, (n, 1)),
            "next": {"observation": torch.rand(n, 5) * 2 - 1, "reward": torch.randn(n, 1),
                     "done": torch.rand(n, 1) < 0.2, "terminated": torch.rand(n, 1) < 0.1},
        }, [n])
        if weighted:
            batch["priority_weight"] = torch.rand(n)
        for loss, opt in ((ours(batch.clone()), opt_ours),
                          (theirs(batch.clone())["loss"], opt_theirs)):
            opt.zero_grad()
            loss.backward()
            opt.step()
        ours.update_target()
        if updater is not None:
            updater.step()
        for a, b in zip(qnet.parameters(), twin.parameters(), strict=True):
            assert torch.equal(a, b), f"online networks differ after step {step}"
        if ours.target is not None:  # the target networks too, moved the same way
            td = ours(batch.clone()) - theirs(batch.clone())["loss"]
            assert td.item() == 0.0


def test_a_short_throughput_run_beats_a_random_policy_on_task1(tmp_path):
    recipe = load_recipe("task1_fast", [*QUIET, "total_ticks=4096", "collector.envs=64",
                                        "collector.frames_per_batch=64", "logger.eval_every=0"])
    learner = Learner(recipe, tmp_path / "run")
    while not learner.done:
        learner.step()
    learner.close()
    spec = learner.spec.for_evaluation()
    trained = greedy_rollout(learner.qnet, spec, ticks=2000)
    env = spec.make_gym()
    env.reset(seed=0)
    env.action_space.seed(0)
    random_reward = sum(env.step(env.action_space.sample())[1] for _ in range(2000)) / 2000
    env.close()
    assert trained.mean_reward > random_reward + 0.05, (trained.mean_reward, random_reward)


def _train_tiny(tmp_path, name, ticks, resume=False, extra=()):
    recipe = load_recipe("task1_faithful", [*QUIET, f"total_ticks={ticks}",
                                            "logger.save_every=100", *extra])
    return train(recipe, tmp_path / name, resume=resume)


def test_brain_save_load_round_trips_exactly(tmp_path):
    brain_path = _train_tiny(tmp_path, "run", 300)
    brain = load_brain(brain_path)
    assert brain["tick"] == 300 and brain["n_inputs"] == 5 and brain["n_actions"] == 3
    again = save_brain(tmp_path / "copy.pt", {k: v for k, v in brain.items()
                                              if k not in ("format", "version")})
    copy = load_brain(again)
    for key, tensor in brain["qnet"].items():
        assert torch.equal(tensor, copy["qnet"][key])
    assert copy["optimizer"]["state"].keys() == brain["optimizer"]["state"].keys()
    assert copy["recipe"] == brain["recipe"]


def test_resume_continues_with_the_same_tick_count(tmp_path):
    _train_tiny(tmp_path, "run", 300)
    before = load_brain(tmp_path / "run" / "brain.pt")
    recipe = load_recipe("task1_faithful", [*QUIET, "total_ticks=600", "logger.save_every=100"])
    train(recipe, tmp_path / "run", resume=True)
    after = load_brain(tmp_path / "run" / "brain.pt")
    assert after["tick"] == 600
    # the replay memory is not saved (as the original): learning restarts after 100 transitions
    assert after["progress"]["updates"] == before["progress"]["updates"] + 300 - 100
    # Adam's step count continued from the saved optimizer, not from zero
    step = next(iter(after["optimizer"]["state"].values()))["step"]
    assert int(step) == after["progress"]["updates"]
    ticks = [r["tick"] for r in read_csv(tmp_path / "run" / "metrics.csv")]
    assert ticks == sorted(set(ticks)) and ticks[-1] == 600 and 300 in ticks


def test_a_new_run_never_overwrites_a_saved_one(tmp_path):
    _train_tiny(tmp_path, "run", 120)
    saved = (tmp_path / "run" / "brain.pt").read_bytes()
    with pytest.raises(ConfigError, match="already holds a run.*--resume"):
        _train_tiny(tmp_path, "run", 120)
    assert (tmp_path / "run" / "brain.pt").read_bytes() == saved


@pytest.mark.parametrize("damage", ["truncate", "garbage", "foreign", "empty"])
def test_damaged_brains_give_one_clear_error(tmp_path, damage):
    brain_path = _train_tiny(tmp_path, "run", 120)
    data = brain_path.read_bytes()
    if damage == "truncate":
        brain_path.write_bytes(data[: len(data) // 2])
    elif damage == "garbage":
        brain_path.write_bytes(b"not a brain at all" * 10)
    elif damage == "foreign":
        torch.save({"weights": torch.zeros(3)}, brain_path)
    else:
        brain_path.write_bytes(b"")
    with pytest.raises(BrainError, match=str(brain_path)):
        load_brain(brain_path)


def test_greedy_rollout_counts_goals_and_sand(faithful_task1):
    from traffic_dqn.training.pictures import qnet_from_brain

    qnet, _, spec = qnet_from_brain(faithful_task1 / "brain.pt")
    result = greedy_rollout(qnet, spec, ticks=2000, trace=True)
    assert result.ticks == 2000
    assert result.goals_reached >= 3
    assert len(result.trace) == 2001 and result.trace[0] == (400.0, 300.0)  # reset + each tick
    on_sand = greedy_rollout(qnet, EnvSpec("sand", "task2", {}), ticks=500)
    assert on_sand.ticks_on_obstacle > 0  # task2's centre start lies on sand


def test_resolved_config_is_written_and_reloads(tmp_path):
    _train_tiny(tmp_path, "run", 120)
    written = tomllib.loads((tmp_path / "run" / "config.toml").read_text())
    assert written["optim"]["lr"] == 0.001 and written["env"]["map"] == "task1"
    assert recipe_module.recipe_from_dict(written).name == "task1_faithful"


def test_a_torchrl_logger_gets_every_metric(tmp_path):
    _train_tiny(tmp_path, "run", 250, extra=["logger.backend=csv", "logger.log_every=100"])
    scalars = tmp_path / "run" / "logs" / "task1_faithful" / "scalars"
    logged = {str(p.relative_to(scalars).with_suffix("")) for p in scalars.rglob("*.csv")}
    assert logged == set(metrics_module.METRIC_COLUMNS) - {"tick"}
    score_lines = (scalars / "reward" / "score.csv").read_text().splitlines()
    assert len(score_lines) == 3  # ticks 100, 200 and the last 250


def test_evaluations_use_the_env_eval_table(tmp_path):
    recipe = load_recipe("task1_faithful", [*QUIET, "total_ticks=200", "env.max_ticks=50",
                                            "env.random_start=true"])
    table = {**recipe.env, "eval": {"max_ticks": 0, "random_start": False}}
    recipe = recipe_module.recipe_from_dict({**recipe.to_dict(), "env": table})
    spec = parse_env_table(recipe.env).for_evaluation()
    assert spec.kwargs == {"max_ticks": 0, "random_start": False}
    seen = []
    recipe = recipe_module.recipe_from_dict(
        {**recipe.to_dict(), "logger": {"eval_every": 100, "eval_ticks": 300, "progress": False}})
    train(recipe, tmp_path / "run", on_eval=lambda tick, result: seen.append(result.ticks))
    assert seen == [300, 300]  # not cut at the training episodes' 50 ticks
    written = tomllib.loads((tmp_path / "run" / "config.toml").read_text())
    assert written["env"]["eval"] == {"max_ticks": 0, "random_start": False}
    with pytest.raises(ConfigError, match="cannot change 'map'"):
        parse_env_table({"map": "task1", "eval": {"map": "task2"}})


def test_n_step_returns_sum_each_cars_rewards_and_stop_at_episode_ends(tmp_path):
    n, gamma, cars = 3, 0.9, 4
    recipe = load_recipe("task1_default", [*QUIET, f"loss.n_steps={n}", f"loss.gamma={gamma}",
                                           "env.max_ticks=7", "total_ticks=200"])
    learner = Learner(recipe, tmp_path / "run")
    seen = []  # the collector's batches as the learner gets them: [cars, 1] each
    batches = learner._batches
    learner._batches = (seen.append(b) or b for b in batches)
    while not learner.done:
        learner.step()
    learner.close()
    raw = torch.cat(seen, dim=1)  # [cars, ticks]
    memory = learner.memory[:]
    assert len(memory) == cars * (raw.shape[1] - n)  # the last n ticks wait for their future
    rewards, done = raw["next", "reward"][..., 0], raw["next", "done"][..., 0]
    for m in range(len(memory)):
        t, car = divmod(m, cars)
        k = next(j + 1 for j in range(n) if j == n - 1 or done[car, t + j])
        expected = sum(gamma**j * rewards[car, t + j] for j in range(k))
        assert memory["steps_to_next_obs"][m].item() == k
        assert memory["next", "reward"][m].item() == pytest.approx(float(expected), abs=1e-6)
        assert torch.equal(memory["observation"][m], raw["observation"][car, t])
        assert torch.equal(memory["next", "observation"][m],
                           raw["next", "observation"][car, t + k - 1])
    assert (memory["steps_to_next_obs"] < n).any()  # some windows were cut by an episode end


def test_softmax_exploration_samples_softmax_beta_q_and_is_greedy_when_deterministic():
    from tensordict import TensorDict
    from torchrl.data import Categorical
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    q_values = torch.tensor([0.0, 0.01, -0.01])
    qnet = torch.nn.Linear(5, 3)
    with torch.no_grad():
        qnet.weight.zero_()
        qnet.bias.copy_(q_values)
    spec = Categorical(3)
    policy, egreedy = make_exploring_policy(qnet, make_actor(qnet, spec), spec,
                                            recipe_module.AgentConfig(softmax_beta=100.0))
    assert egreedy is None
    td = TensorDict({"observation": torch.zeros(20_000, 5)}, [20_000])
    torch.manual_seed(0)
    with torch.no_grad():
        share = torch.bincount(policy(td.clone())["action"], minlength=3) / 20_000
        assert torch.allclose(share, torch.softmax(100 * q_values, 0), atol=0.015)
        with set_exploration_type(ExplorationType.DETERMINISTIC):
            assert (policy(td.clone())["action"] == 1).all()


def test_epsilon_exploration_starts_uniform_and_anneals_to_greedy():
    from tensordict import TensorDict
    from torchrl.data import Categorical

    qnet = torch.nn.Linear(5, 3)
    with torch.no_grad():
        qnet.weight.zero_()
        qnet.bias.copy_(torch.tensor([0.0, 1.0, 0.0]))
    spec = Categorical(3)
    cfg = recipe_module.AgentConfig(exploration="epsilon", epsilon_start=1.0, epsilon_end=0.0,
                                    epsilon_ticks=100)
    policy, egreedy = make_exploring_policy(qnet, make_actor(qnet, spec), spec, cfg)
    td = TensorDict({"observation": torch.zeros(30_000, 5)}, [30_000])
    torch.manual_seed(0)
    with torch.no_grad():
        share = torch.bincount(policy(td.clone())["action"], minlength=3) / 30_000
        assert torch.allclose(share, torch.full((3,), 1 / 3), atol=0.015)
        egreedy.step(100)
        assert (policy(td.clone())["action"] == 1).all()


def test_set_reaches_nested_tables_and_names_what_is_not_a_table():
    recipe = load_recipe("task3_default", ["env.eval.random_goals=false", "loss.gamma=0.95"])
    assert recipe.env["eval"]["random_goals"] is False and recipe.loss.gamma == 0.95
    assert "random_goals" not in load_recipe("task3_default").env["eval"]  # the file is intact
    with pytest.raises(ConfigError, match="'seed' is not a table"):
        load_recipe("task3_default", ["seed.x=1"])


def test_sand_cars_drive_in_the_batch_world_and_one_car_in_the_scalar_env(tmp_path):
    """make_batch_world: the backend's declared native world for several cars (the app edits
    the scalar env of a single car)."""
    from traffic_dqn.sand_env.batch import SandBatch
    from traffic_dqn.sand_env.env import SandEnv
    from traffic_dqn.training.envs import GymBatch

    several = Learner(load_recipe("task1_default", [*QUIET, "total_ticks=8"]), tmp_path / "four")
    one = Learner(load_recipe("task1_faithful", [*QUIET, "total_ticks=8"]), tmp_path / "one")
    try:
        assert isinstance(several.env.world, SandBatch) and several.env.world.n_cars == 4
        assert several.driven_env is None
        assert isinstance(one.env.world, GymBatch) and isinstance(one.driven_env, SandEnv)
        several.step()
        assert several.progress.tick == 4
    finally:
        several.close()
        one.close()

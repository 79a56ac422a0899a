"""Bad values refused up front (recipe keys, CLI values, hand-made brains), the backend registry
read from the env classes' declarations, and the numpy greedy policy against its module."""

from __future__ import annotations

import dataclasses
import math
import os
import re
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
import torch
from gymnasium.envs.registration import register, registry
from PIL import Image
from torchrl.modules import MLP

from traffic_dqn import backends
from traffic_dqn.backends import BACKENDS, Backend, EnvSpec
from traffic_dqn.cli import main
from traffic_dqn.config import ConfigError, Range
from traffic_dqn.driving import DrivingConfig, DrivingEnv
from traffic_dqn.errors import TrafficDqnError
from traffic_dqn.sand_env.env import SandEnv
from traffic_dqn.training import recipe as recipe_module
from traffic_dqn.training.brain import BrainError, load, load_brain, save_brain
from traffic_dqn.training.evaluate import GreedyPolicy
from traffic_dqn.training.metrics import read_csv
from traffic_dqn.training.pictures import write_drive_picture
from traffic_dqn.training.recipe import load_recipe
from traffic_dqn.training.trainer import Learner, Progress

QUIET = ["--set", "logger.progress=false"]


@pytest.fixture(scope="module")
def brain_path(tmp_path_factory):
    runs = tmp_path_factory.mktemp("runs")
    assert main(["train", "task1_faithful", *QUIET, "--set", "total_ticks=150",
                 "--runs-dir", str(runs), "--name", "r"]) == 0
    return runs / "r" / "brain.pt"


def _refused(argv, capsys, where) -> str:
    """Run the CLI in this process: exit status 2, one line on stderr, nothing new in ``where``."""
    before = sorted(where.rglob("*"))
    try:
        status = main(argv)
    except SystemExit as stop:  # argparse
        status = stop.code
    err = capsys.readouterr().err
    assert status == 2, (argv, err)
    assert err.count("\n") == 1 and "Traceback" not in err, (argv, err)
    assert sorted(where.rglob("*")) == before, argv
    return err


@pytest.mark.parametrize(("overrides", "expected"), [
    (["logger.score_window=0"], "logger.score_window = 0 is out of range: it must be >= 1"),
    (["collector.frames_per_batch=0"], "collector.frames_per_batch = 0"),
    (["buffer.size=0"], "buffer.size = 0"),
    (["buffer.batch_size=-1"], "buffer.batch_size = -1"),
    (["buffer.batch_size=0"], "buffer.batch_size = 0"),
    (["buffer.size=50"], "buffer.batch_size (100) must be at most buffer.size (50)"),
    (["buffer.learning_starts=100000"], "buffer.learning_starts (100000) must be below"),
    (["buffer.prioritized=true"], "set buffer.distinct = false"),
    (["seed=4294967296"], "seed = 4294967296 is out of range: it must be in [0, 4294967295]"),
    (["loss.gamma=nan"], "loss.gamma = nan is not a finite number"),
    (["loss.gamma=1.5"], "loss.gamma = 1.5 is out of range: it must be in [0, 1)"),
    (["loss.gamma=1.0"], "loss.gamma = 1.0 is out of range"),
    (["optim.lr=-1"], "optim.lr = -1.0 is out of range: it must be > 0"),
    (["optim.lr=inf"], "optim.lr = inf is not a finite number"),
    (["optim.lr=0"], "optim.lr = 0.0"),
    (["total_ticks=-5"], "total_ticks = -5 is out of range: it must be >= 1"),
    (["threads=0"], "threads = 0 is out of range: it must be >= 1"),
    (["total_ticks=0"], "total_ticks = 0"),
    (["logger.eval_every=100", "logger.eval_ticks=0"], "logger.eval_ticks = 0"),
    (["agent.hidden=[-3]"], "agent.hidden must list positive layer sizes"),
    (["env.road_speed=0"], "env.road_speed = 0.0 is out of range"),
    (["name=../elsewhere"], "a plain file name"),
])
def test_bad_recipe_values_are_refused_before_any_folder(tmp_path, capsys, monkeypatch,
                                                         overrides, expected):
    monkeypatch.chdir(tmp_path)
    argv = ["train", "task1_faithful", "--runs-dir", str(tmp_path / "runs"), *QUIET]
    for item in overrides:
        argv += ["--set", item]
    assert expected in _refused(argv, capsys, tmp_path)
    assert not (tmp_path / "runs").exists()


@pytest.mark.parametrize(("argv", "expected"), [
    (["train", "task1_faithful", "--seed", "-1"], "--seed: -1 is not a seed"),
    (["evaluate", "BRAIN", "--episodes", "0"], "--episodes: 0 is below 1"),
    (["evaluate", "BRAIN", "--ticks", "0"], "--ticks: 0 is below 1"),
    (["evaluate", "BRAIN", "--ticks", "-5"], "--ticks: -5 is below 1"),
    (["evaluate", "BRAIN", "--frame-every", "0"], "--frame-every: 0 is below 1"),
    (["evaluate", "BRAIN", "--seed", "-1"], "--seed: -1 is not a seed"),
    (["evaluate", "BRAIN", "--video", "v.xyz"], "use a .gif or .mp4 file name"),
    (["transfer", "BRAIN", "--to", "sand:task2", "--episodes", "0"], "--episodes: 0 is below 1"),
    (["transfer", "BRAIN", "--to", "sand:task2", "--finetune", "-1"], "--finetune: -1 is below 0"),
    (["app", "--ticks", "0"], "--ticks: 0 is below 1"),
    (["sweep", "learning", "--jobs", "0"], "--jobs: 0 is below 1"),
    (["evaluate", "BRAIN", "--seed", "abc"], "--seed: 'abc' is not an integer"),
    (["compare", "RUN", "-o", "curves.csv"], "give a name ending in .png"),
])
def test_bad_cli_values_are_refused_before_anything_runs(brain_path, tmp_path, capsys,
                                                         monkeypatch, argv, expected):
    monkeypatch.chdir(tmp_path)
    names = {"BRAIN": str(brain_path), "RUN": str(brain_path.parent)}
    argv = [names.get(a, a) for a in argv]
    assert expected in _refused(argv, capsys, tmp_path)


def test_a_refused_value_in_a_real_process_prints_one_line(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "traffic_dqn.cli", "train", "task1_faithful", "--set",
         "optim.lr=-1", "--runs-dir", str(tmp_path / "runs")],
        capture_output=True, text=True, cwd=tmp_path,
        env={**os.environ, "SDL_VIDEODRIVER": "dummy"})
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "optim.lr = -1.0" in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_every_ranged_recipe_key_refuses_a_value_just_outside(capsys):
    """Each range declared beside a key is the one checked, under the key's name."""
    sections = {"agent": recipe_module.AgentConfig, "collector": recipe_module.CollectorConfig,
                "buffer": recipe_module.BufferConfig, "loss": recipe_module.LossConfig,
                "optim": recipe_module.OptimConfig, "logger": recipe_module.LoggerConfig,
                None: recipe_module.Recipe, "env": DrivingConfig}
    checked = 0
    for section, cls in sections.items():
        for f in dataclasses.fields(cls):
            valid: Range | None = f.metadata.get("range")
            if valid is None:
                continue
            step = 1 if f.type == "int" else 1e-9
            outside = [v for v in (
                None if valid.ge is None else valid.ge - step, valid.gt,
                None if valid.le is None else valid.le + step, valid.lt) if v is not None]
            assert outside, f.name
            key = f"{section}.{f.name}" if section else f.name
            for value in outside:
                value = int(value) if f.type == "int" else float(value)
                override = f"{key}={value!r}" if section != "env" else f"env.{f.name}={value!r}"
                with pytest.raises(ConfigError, match=rf"^{key} = .* out of range"):
                    load_recipe("task1_default", [override])
                checked += 1
    assert checked >= 30


def test_every_float_of_a_recipe_must_be_finite():
    for key in ("agent.softmax_beta", "optim.max_grad_norm", "buffer.alpha", "env.reward_away"):
        for value in ("nan", "inf", "-inf"):
            with pytest.raises(ConfigError, match="not a finite number"):
                load_recipe("task1_default", [f"{key}={value}"])


def test_validating_every_recipe_imports_no_torch():
    code = ("import sys\n"
            "from traffic_dqn.training.recipe import RECIPE_DIR, load_recipe\n"
            "names = sorted(p.stem for p in RECIPE_DIR.glob('*.toml'))\n"
            "for name in names: load_recipe(name)\n"
            "assert {'sand', 'sumo', 'highway'} <= {load_recipe(n).env['backend'] for n in names}\n"
            "print(len(names), 'torch' in sys.modules)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    count, torch_loaded = proc.stdout.split()
    assert int(count) >= 10 and torch_loaded == "False"


@pytest.mark.parametrize(("field", "value", "expected"), [
    ("tick", "abc", "tick must be a tick count >= 0"),
    ("hidden", [-3], "hidden must be a list of positive layer sizes"),
    ("recipe", 5, "recipe must be a recipe table"),
    ("recipe", {"name": "x"}, "recipe must be a recipe table with an [env] table"),
    ("origin", {"env": 3}, "origin must be a table (its env a label) or None"),
    ("qnet", torch.zeros(3), "qnet must be a state dict (names -> tensors), got a tensor"),
    ("n_inputs", 5.0, "n_inputs must be a positive integer"),
    ("progress", [], "progress must be a table of counters"),
    ("score_terms", ["x"], "score_terms must be a list of reward term indices"),
])
def test_hand_made_brains_with_wrong_field_types_are_brain_errors(brain_path, tmp_path, capsys,
                                                                  field, value, expected):
    brain = {k: v for k, v in load_brain(brain_path).items() if k not in ("format", "version")}
    bad = save_brain(tmp_path / "bad.pt", {**brain, field: value})
    with pytest.raises(BrainError, match=rf"{bad}.*{re.escape(expected)}"):
        load_brain(bad)
    assert expected in _refused(["evaluate", str(bad), "--env", "sand:task1", "--ticks", "5"],
                                capsys, tmp_path)


def test_load_names_each_size_mismatch(brain_path):
    qnet, brain = load(brain_path.parent, 5, 3, "sand:task1", hidden=[30])  # a run folder works
    assert isinstance(qnet, torch.nn.Module) and brain["tick"] == 150
    with pytest.raises(BrainError, match="takes 5 inputs and gives 3 actions, but sand:x has 6"):
        load(brain_path, 6, 3, "sand:x")
    with pytest.raises(BrainError, match=r"hidden layers \[30\], the recipe \[64\]: set agent"):
        load(brain_path, 5, 3, "sand:task1", hidden=[64])


def test_resume_with_other_hidden_layers_names_the_mismatch(brain_path, capsys):
    run = brain_path.parent
    saved = brain_path.read_bytes()
    err = _refused(["train", str(run), "--resume", "--set", "agent.hidden=[64]",
                    "--set", "total_ticks=300"], capsys, run)
    assert "hidden layers [30], the recipe [64]" in err
    assert brain_path.read_bytes() == saved


def test_progress_of_older_brains_reads_collisions_as_ticks_touching():
    assert Progress.from_brain({"tick": 5, "collisions": 2}).ticks_touching == 2
    with pytest.raises(BrainError, match=r"unknown progress counters \['laps'\]"):
        Progress.from_brain({"tick": 5, "laps": 2})


def test_every_package_error_is_one_class():
    from traffic_dqn.sand_env.maps import MapError
    from traffic_dqn.sumo_env.scenario import SumoError

    for error in (ConfigError, MapError, BrainError, SumoError):
        assert issubclass(error, TrafficDqnError)


@pytest.mark.parametrize("activation", [torch.nn.ReLU, torch.nn.Tanh])
def test_greedy_policy_acts_as_the_module_for_every_activation(activation):
    torch.manual_seed(0)
    qnet = MLP(in_features=5, out_features=3, num_cells=[30, 16], activation_class=activation)
    policy = GreedyPolicy(qnet)
    obs = np.random.default_rng(0).uniform(-1, 1, size=(2000, 5)).astype(np.float32)
    with torch.no_grad():
        expected = qnet(torch.from_numpy(obs)).argmax(-1).numpy()
    assert [policy(o) for o in obs] == expected.tolist()


def test_greedy_policy_refuses_a_layer_it_cannot_run():
    qnet = MLP(in_features=5, out_features=3, num_cells=[8], activation_class=torch.nn.SiLU)
    with pytest.raises(BrainError, match="has a SiLU layer.*knows only Linear and ReLU, Tanh"):
        GreedyPolicy(qnet)


def test_spaces_belong_to_each_env():
    first, second = SandEnv(), SandEnv()
    assert first.action_space is not second.action_space
    assert first.observation_space is not second.observation_space
    first.action_space.seed(1)
    second.action_space.seed(1)
    drawn = [first.action_space.sample() for _ in range(20)]
    assert [second.action_space.sample() for _ in range(20)] == drawn  # no shared RNG


def test_every_backend_declares_what_training_reads():
    for backend in BACKENDS.values():
        cls = backend.env_class
        assert issubclass(cls, DrivingEnv) and gym.spec(backend.gym_id)
        assert isinstance(cls.world_key, str) and dataclasses.is_dataclass(cls.config_class)
        assert cls.obstacle_term in cls.reward_terms
        assert backend.reward_terms[backend.obstacle_index] == "obstacle"
    assert SandEnv.seconds_per_tick == 1 / 60 and not SandEnv.reports_collisions
    assert BACKENDS["sumo"].one_per_process and BACKENDS["sumo"].heading_choice == "heading_to"
    assert BACKENDS["sumo"].gui_key == "sumo_gui" and BACKENDS["sand"].gui_key is None
    assert [name for name in BACKENDS if BACKENDS[name].map_picture] == ["sand", "sumo"]


class _SandDrawnElsewhere(SandEnv):
    """A backend only this test knows: a sand world that declares no map picture."""

    map_picture = False


def test_the_drive_picture_follows_the_backends_declaration(brain_path, tmp_path, monkeypatch):
    if "test/SandDrawnElsewhere-v0" not in registry:
        register(id="test/SandDrawnElsewhere-v0", entry_point=_SandDrawnElsewhere)
    monkeypatch.setitem(backends.BACKENDS, "sand_elsewhere", Backend(
        "sand_elsewhere", "test/SandDrawnElsewhere-v0", transfer_recipe="task1_default"))
    brain = load_brain(brain_path)
    brain["recipe"]["env"]["backend"] = "sand_elsewhere"
    elsewhere = save_brain(tmp_path / "elsewhere.pt", brain)
    assert write_drive_picture(elsewhere, tmp_path / "none.png", ticks=30) is None
    assert not (tmp_path / "none.png").exists()  # it has a sand map, but declares no picture
    for backend, world, size in (("sand", "task1", (800, 600)), ("sumo", "grid", (1424, 1424))):
        brain["recipe"]["env"] = {"backend": backend, BACKENDS[backend].world_key: world}
        path = save_brain(tmp_path / f"{backend}.pt", brain)
        picture = write_drive_picture(path, tmp_path / f"{backend}.png", ticks=30)
        assert picture == tmp_path / f"{backend}.png" and Image.open(picture).size == size


class _SlowClockSand(SandEnv):
    """A backend only this test knows: half a second a tick, its obstacle term listed last."""

    seconds_per_tick = 0.5
    reward_terms = ("closer", "away", "border", "obstacle")


def test_a_new_backend_trains_without_touching_a_training_file(tmp_path, monkeypatch):
    if "test/SlowSand-v0" not in registry:
        register(id="test/SlowSand-v0", entry_point=_SlowClockSand)
    monkeypatch.setitem(backends.BACKENDS, "slow_sand",
                        Backend("slow_sand", "test/SlowSand-v0", transfer_recipe="task1_default"))
    recipe = load_recipe("task1_faithful", ["logger.progress=false", "total_ticks=300",
                                            "env.backend=slow_sand", "env.map=task3",
                                            "collector.envs=2",
                                            "collector.frames_per_batch=2"])
    learner = Learner(recipe, tmp_path / "run")
    while not learner.done:
        learner.step()
    learner.close()
    row = read_csv(tmp_path / "run" / "metrics.csv")[-1]
    assert math.isclose(row["time/sim_seconds"], 150 * 0.5)  # per car
    # the obstacle term is found by name, not by its place: sand ticks counted as on sand
    assert row["task/ticks_on_obstacle"] == round(row["reward/share_obstacle"] * 300) > 0
    assert EnvSpec("slow_sand", "task1", {}).label == "slow_sand:task1"


def test_a_backend_whose_package_is_missing_is_one_clear_error(monkeypatch):
    if "test/Ghost-v0" not in registry:
        register(id="test/Ghost-v0", entry_point="no_such_package_here.env:GhostEnv")
    monkeypatch.setitem(backends.BACKENDS, "ghost",
                        Backend("ghost", "test/Ghost-v0", transfer_recipe="task1_default"))
    with pytest.raises(ConfigError, match="backend 'ghost' cannot be used here.*no_such_package"):
        load_recipe("task1_faithful", ["env.backend=ghost"])

"""Every value has an upper bound a machine can honour, the memory a recipe asks for is estimated
and refused beyond the machine's, and recipe and study files have a size and depth limit: each
refused in one line (exit status 2) before any folder or env, while every shipped recipe and study
still validates."""

from __future__ import annotations

import dataclasses

import pytest

from tests.helpers import refused
from traffic_dqn.config import MAX_TOML_BYTES, MAX_TOML_DEPTH, ConfigError, Range
from traffic_dqn.driving import DrivingConfig
from traffic_dqn.sand_env.env import SandConfig
from traffic_dqn.studies import study as study_module
from traffic_dqn.studies.study import STUDY_DIR, load_study, plan
from traffic_dqn.training import recipe as recipe_module
from traffic_dqn.training.footprint import check_runnable, machine_memory, memory_estimate
from traffic_dqn.training.recipe import RECIPE_DIR, load_recipe

QUIET = ["--set", "logger.progress=false"]


@pytest.mark.parametrize(("override", "expected"), [
    ("threads=100000", "threads = 100000 is out of range: it must be at most 256"),
    (f"buffer.size={10**30}", "buffer.size = 1000000000000000000000000000000 is out of range"),
    (f"buffer.size={10**13}", "buffer.size = 10000000000000 is out of range"),
    (f"buffer.size={10**10}", "asks for about 620.0 GB of memory (buffer.size: 620.0 GB)"),
    ("agent.hidden=[1e9]", "give at most 64 layers of at most 65,536 each"),
    (f"logger.score_window={10**11}", "logger.score_window = 100000000000 is out of range"),
    (f"collector.envs={10**8}", "collector.envs = 100000000 is out of range"),
    (f"logger.eval_ticks={10**11}", "logger.eval_ticks = 100000000000 is out of range"),
    ("env.road_speed=1e308", "env.road_speed = 1e+308 is out of range"),
    ("optim.lr=1e308", "optim.lr = 1e+308 is out of range"),
    ("agent.softmax_beta=1e308", "agent.softmax_beta = 1e+308 is out of range"),
    (f"env.sensor_window={10**6}", "env.sensor_window = 1000000 is out of range"),
    ("env.sensor_distance=1e12", "env.sensor_distance = 1000000000000.0 is out of range"),
    (f"loss.n_steps={10**8}", "loss.n_steps = 100000000 is out of range"),
    (f"loss.target_update_interval={10**15}", "loss.target_update_interval = 10000000000000"),
    (f"total_ticks={10**15}", "total_ticks = 1000000000000000 is out of range"),
])
def test_a_value_over_its_bound_is_one_line_before_any_folder(tmp_path, capsys, monkeypatch,
                                                              override, expected):
    monkeypatch.chdir(tmp_path)
    _, err = refused(["train", "task1_faithful", *QUIET, "--set", override, "--runs-dir", "runs"],
                     capsys, tmp_path)
    assert expected in err


@pytest.mark.parametrize(("recipe", "override", "expected"), [
    ("sumo_grid_default", f"env.vehicles={10**9}", "vehicles = 1000000000 is over 10,000"),
    ("sumo_grid_default", "env.step_length=1e308", "step_length = 1e+308 is over 10.0"),
    ("sumo_grid_default", "env.warmup_s=inf", "warmup_s = inf is over 86,400.0"),
    ("sumo_grid_default", "env.view=[100000, 600]", "view must be at most 8,192 x 8,192"),
    ("highway_default", "env.simulation_steps=1000000", "simulation_steps must be from 1 to 1,000"),
    ("highway_default", "env.metres_per_cell=1e308", "metres_per_cell must be > 0 and at most"),
])
def test_a_world_value_over_its_bound_is_one_line_before_any_folder(tmp_path, capsys,
                                                                    monkeypatch, recipe,
                                                                    override, expected):
    """The worlds' own keys (SUMO's, highway-env's) have upper bounds too, checked before any
    simulation starts or folder is made."""
    monkeypatch.chdir(tmp_path)
    _, err = refused(["train", recipe, *QUIET, "--set", override, "--runs-dir", "runs"], capsys,
                     tmp_path)
    assert expected in err


def test_two_hundred_thousand_hidden_layers_are_refused_at_once(tmp_path, capsys):
    recipe = tmp_path / "deep.toml"
    recipe.write_text('name = "deep"\ntotal_ticks = 20\n[env]\nbackend = "sand"\nmap = "task1"\n'
                      "[agent]\nhidden = [" + ", ".join(["3"] * 200_000) + "]\n")
    _, err = refused(["train", str(recipe), "--runs-dir", str(tmp_path / "runs")], capsys, tmp_path)
    assert "agent.hidden has 200,000 layers" in err


@pytest.mark.parametrize(("argv", "expected"), [
    (["evaluate", "BRAIN", "--ticks", str(10**12)], "--ticks: 1,000,000,000,000 is over"),
    (["evaluate", "BRAIN", "--episodes", str(10**11)], "--episodes: 100,000,000,000 is over"),
    (["evaluate", "BRAIN", "--episodes", "10000", "--ticks", "100000"], "--episodes 10,000 x"),
    (["transfer", "BRAIN", "--to", "sand:task2", "--ticks", str(10**14)], "--ticks:"),
    (["transfer", "BRAIN", "--to", "sand:task2", "--episodes", str(10**9)], "--episodes:"),
    (["transfer", "BRAIN", "--to", "sand:task2", "--finetune", str(10**15)], "--finetune:"),
    (["sweep", "learning", "--jobs", "100000"], "--jobs: 100,000 is over 256"),
])
def test_cli_counts_over_their_bound_are_one_line(tmp_path, capsys, monkeypatch, argv, expected):
    monkeypatch.chdir(tmp_path)
    brain = tmp_path / "brain.pt"  # never read: the count is refused first
    brain.write_bytes(b"not read")
    _, err = refused([str(brain) if a == "BRAIN" else a for a in argv], capsys, tmp_path)
    assert expected in err


def test_every_capped_key_refuses_a_value_just_over_its_cap():
    sections = {"agent": recipe_module.AgentConfig, "collector": recipe_module.CollectorConfig,
                "buffer": recipe_module.BufferConfig, "loss": recipe_module.LossConfig,
                "optim": recipe_module.OptimConfig, "logger": recipe_module.LoggerConfig,
                None: recipe_module.Recipe, "env": DrivingConfig}
    checked = 0
    for section, cls in [*sections.items(), ("env", SandConfig)]:
        for f in dataclasses.fields(cls):
            valid: Range | None = f.metadata.get("range")
            if valid is None or valid.cap is None:
                continue
            value = valid.cap + 1 if f.type == "int" else valid.cap * 1.5
            key = f"{section}.{f.name}" if section else f.name
            with pytest.raises(ConfigError, match=rf"^{key} = .* out of range: it must be at "
                                                  rf"most"):
                load_recipe("task1_default", [f"{key}={value!r}"])
            checked += 1
    assert checked >= 25


def test_every_number_of_a_recipe_has_an_upper_bound():
    for cls in (recipe_module.AgentConfig, recipe_module.CollectorConfig,
                recipe_module.BufferConfig, recipe_module.LossConfig, recipe_module.OptimConfig,
                recipe_module.LoggerConfig, recipe_module.Recipe, DrivingConfig, SandConfig):
        for f in dataclasses.fields(cls):
            valid = f.metadata.get("range")
            if f.type in ("int", "float") and not f.name.startswith("reward_"):
                assert valid is not None, f.name
                assert valid.le is not None or valid.lt is not None or valid.cap is not None, (
                    f"{cls.__name__}.{f.name} has no upper bound")


def test_every_shipped_recipe_and_study_still_validates():
    names = sorted(p.stem for p in RECIPE_DIR.glob("*.toml"))
    for name in names:
        recipe = load_recipe(name)
        check_runnable(recipe)
        assert sum(memory_estimate(recipe).values()) < 2e9, name  # a shipped one is modest
    studies = sorted(STUDY_DIR.glob("*.toml"))
    for path in studies:
        study = load_study(path)
        assert len(plan(study)) == study.run_count, path.name
    assert len(names) >= 10 and len(studies) >= 2 and machine_memory() > 2e9


def test_a_grid_of_a_million_runs_is_refused_with_its_count(tmp_path, capsys):
    study = tmp_path / "huge.toml"
    values = ", ".join(str(v) for v in range(1000))
    study.write_text('name = "huge"\nrecipes = ["task1_faithful"]\n'
                     f'[grid]\n"optim.lr" = [{", ".join(["0.001"] * 1000)}]\n'
                     f'"seed" = [{values}]\n')
    _, err = refused(["sweep", str(study), "--runs-dir", str(tmp_path / "runs")], capsys, tmp_path)
    assert "has 1,000,000 runs" in err and f"{study_module.MAX_STUDY_RUNS:,}" in err


def test_a_nan_score_mark_is_refused(tmp_path, capsys):
    study = tmp_path / "s.toml"
    study.write_text('name = "s"\nrecipes = ["task1_faithful"]\n[criterion]\nscore_mark = nan\n')
    _, err = refused(["sweep", str(study), "--runs-dir", str(tmp_path / "runs")], capsys, tmp_path)
    assert "criterion.score_mark = nan is not a finite number" in err


@pytest.mark.parametrize("kind", ["recipe", "study"])
@pytest.mark.parametrize("shape", ["array", "table", "dotted"])
def test_a_file_nested_too_deep_is_refused_at_once(tmp_path, capsys, kind, shape):
    deep = 10**5 if shape != "dotted" else MAX_TOML_DEPTH + 5
    body = {"array": "x = " + "[" * deep + "]" * deep + "\n",
            "table": "x = " + "{a = " * deep + "1" + "}" * deep + "\n",
            "dotted": ".".join(["a"] * deep) + " = 1\n"}[shape]
    path = tmp_path / f"deep_{kind}.toml"
    path.write_text(body)
    command = ["train", str(path)] if kind == "recipe" else ["sweep", str(path)]
    _, err = refused([*command, "--runs-dir", str(tmp_path / "runs")], capsys, tmp_path)
    assert f"more than {MAX_TOML_DEPTH} deep" in err


@pytest.mark.parametrize("kind", ["recipe", "study"])
def test_a_file_over_the_size_limit_is_refused_at_once(tmp_path, capsys, kind):
    path = tmp_path / f"big_{kind}.toml"
    path.write_text('name = "big"\nunknown_key = "' + "x" * MAX_TOML_BYTES + '"\n')
    command = ["train", str(path)] if kind == "recipe" else ["sweep", str(path)]
    _, err = refused([*command, "--runs-dir", str(tmp_path / "runs")], capsys, tmp_path)
    assert f"is over {MAX_TOML_BYTES:,} bytes" in err


def test_a_set_value_nested_too_deep_is_one_line(tmp_path, capsys):
    deep = "[" * 5000 + "]" * 5000
    _, err = refused(["train", "task1_faithful", "--set", f"agent.hidden={deep}", "--runs-dir",
                   str(tmp_path / "runs")], capsys, tmp_path)
    assert "nests lists or tables too deep" in err

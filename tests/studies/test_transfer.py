"""Sand to SUMO: the sand map of a network, the sand env's goal and start options, ``transfer``
(zero-shot and fine-tuned) and ``compare`` across backends, with real SUMO on tiny budgets.

libsumo runs one simulation per process: every step here closes its SumoEnv before the next one
opens (the fine-tune runs its SUMO in this process with ``collector.workers = 1``).
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import subprocess
import sys
import tomllib

import numpy as np
import pytest
import sumolib

from tests.helpers import ROOT
from traffic_dqn.cli import main
from traffic_dqn.config import ConfigError
from traffic_dqn.sand_env.env import SandEnv
from traffic_dqn.sand_env.maps import MapError, load_map, save_map
from traffic_dqn.studies.recipes import learnt_heading, parse_target, transfer_recipe
from traffic_dqn.studies.transfer import zero_shot
from traffic_dqn.sumo_env.sand_map import scenario_sand_map
from traffic_dqn.sumo_env.scenario import load_scenario
from traffic_dqn.training.brain import BrainError, load_brain, save_brain
from traffic_dqn.training.recipe import load_recipe

QUIET = ["--set", "logger.progress=false"]
#: SUMO kept small: few cars, a short warm-up, one car in this process
LIGHT_SUMO = ["--set", "env.vehicles=10", "--set", "env.warmup_s=2.0",
              "--set", "collector.workers=1", "--set", "collector.frames_per_batch=1",
              "--set", "optim.replay_ratio=1", "--set", "buffer.learning_starts=10",
              "--set", "logger.log_every=20"]


@pytest.fixture(scope="module")
def grid_map():
    return scenario_sand_map("grid")


@pytest.fixture(scope="module")
def study(tmp_path_factory, grid_map):
    """A tiny sand brain trained on the grid's sand map (``runs/sand``), then transferred to SUMO
    and fine-tuned there: (runs folder, map path, what ``transfer`` printed)."""
    runs = tmp_path_factory.mktemp("runs")
    map_path = grid_map.save(runs / "grid.png")
    sets = [item for key, value in grid_map.env_keys().items()
            for item in ("--set", f"env.{key}={value}")]
    assert main(["train", "task1_faithful", "--set", f"env.map={map_path}", *sets,
                 "--set", "total_ticks=150", *QUIET, "--runs-dir", str(runs),
                 "--name", "sand"]) == 0
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        assert main(["transfer", str(runs / "sand"), "--to", "grid", "--ticks", "60",
                     "--finetune", "60", "--seed", "3", *QUIET, *LIGHT_SUMO,
                     "--runs-dir", str(runs)]) == 0
    return runs, map_path, printed.getvalue()


# --- the sand map of a SUMO network ------------------------------------------------------------
def test_the_sand_map_has_road_on_every_lane_and_sand_between_the_streets(grid_map):
    net = sumolib.net.readNet(load_scenario("grid").values["network"])
    ox, oy = grid_map.origin
    size = grid_map.cell_size

    def cell(x_m, y_m):
        return int((x_m - ox) / size), int((y_m - oy) / size)

    lane_points = [p for edge in net.getEdges() for lane in edge.getLanes()
                   for p in lane.getShape()]
    assert len(lane_points) > 50
    for x_m, y_m in lane_points:  # read independently of the raster, from the network itself
        assert grid_map.sand[cell(x_m, y_m)] == 0, (x_m, y_m)
    # the grid's blocks are 100 m apart: their middles, and the border margin, are sand
    for bx in (50.0, 150.0, 250.0):
        for by in (50.0, 150.0, 250.0):
            assert grid_map.sand[cell(bx, by)] == 1
    assert grid_map.sand[cell(ox + 1.0, oy + 1.0)] == 1
    assert 0.1 < grid_map.road_share < 0.5


def test_the_sand_map_carries_the_scenarios_goals_and_start(grid_map):
    # the scenario file: A = (0, 300) m, B = (300, 0) m
    ox, oy = grid_map.origin
    assert grid_map.goal_a == pytest.approx(((0 - ox) / 0.25, (300 - oy) / 0.25))
    assert grid_map.goal_b == pytest.approx(((300 - ox) / 0.25, (0 - oy) / 0.25))
    x, y, heading = grid_map.start
    assert grid_map.sand[int(x), int(y)] == 0  # on the road
    assert math.hypot(x - grid_map.goal_b[0], y - grid_map.goal_b[1]) < 200  # near B
    assert heading % 90 == pytest.approx(0, abs=1)  # along a street of the grid
    env = SandEnv(grid_map.sand, **grid_map.env_keys())
    _, info = env.reset(seed=0)
    assert (info["goal_x"], info["goal_y"]) == pytest.approx(grid_map.goal_a)
    assert (info["x"], info["y"]) == pytest.approx((x, y), abs=0.01)
    assert not info["on_obstacle"]


def test_sand_map_command_writes_a_map_the_sand_env_reads_at_its_size(tmp_path, capsys,
                                                                      grid_map):
    out = tmp_path / "grid.png"
    assert main(["sand-map", "sumo:grid", "-o", str(out), "--recipe-out",
                 str(tmp_path / "sand.toml")]) == 0
    printed = capsys.readouterr().out
    assert "1424 x 1424 cells" in printed and "goal_a = [" in printed and "start = [" in printed
    # the recipe: sumo_grid_default's training on the map, its two cars in one process
    recipe = load_recipe(tmp_path / "sand.toml")
    assert recipe.env == {"backend": "sand", "map": str(out.resolve()), **grid_map.env_keys(),
                          "max_ticks": 2000}
    assert (recipe.collector.envs, recipe.collector.workers) == (2, 1)
    assert recipe.optim == load_recipe("sumo_grid_default").optim
    np.testing.assert_array_equal(load_map(out, None, None), grid_map.sand)
    env = SandEnv(str(out))
    assert (env.world_width, env.world_height) == grid_map.sand.shape
    with pytest.raises(MapError, match="expected 800 x 600"):
        load_map(out)  # the library default stays strict


def test_sand_map_without_a_recipe_imports_no_training_stack(tmp_path):
    """Writing only the map needs neither torch, TorchRL nor ray (seconds to import, 100 s under
    load): the command imports them only for ``--recipe-out``."""
    code = ("import sys; from traffic_dqn.cli import main; "
            f"assert main(['sand-map', 'grid', '-o', {str(tmp_path / 'grid.png')!r}]) == 0; "
            "print(sorted(m for m in ('torch', 'torchrl', 'ray', 'tensordict') "
            "if m in sys.modules))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300, check=False)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip().splitlines()[-1] == "[]"
    assert (tmp_path / "grid.png").is_file()


# --- the sand env's goal and start options -----------------------------------------------------
def test_goal_and_start_options_move_the_task_and_default_to_the_corners():
    sand = np.zeros((300, 200), dtype=np.uint8)
    default = SandEnv(sand)
    assert (default.goal_a, default.goal_b) == ((10.0, 190.0), (290.0, 10.0))
    _, info = default.reset(seed=0)
    assert (info["x"], info["y"], info["heading"]) == (150.0, 100.0, 0.0)

    env = SandEnv(sand, goal_a=[40, 150], goal_b=[250, 30], start=[60, 140, 450])
    _, info = env.reset(seed=0)
    assert (info["goal_x"], info["goal_y"]) == (40.0, 150.0)
    assert (info["x"], info["y"], info["heading"]) == (60.0, 140.0, 90.0)
    # A is within flip_distance: the first tick reaches it and the goal becomes B
    _, _, _, _, info = env.step(0)
    assert info["goal_reached"] and (info["goal_x"], info["goal_y"]) == (250.0, 30.0)
    _, info = env.reset(options={"random_start": True})
    assert (info["x"], info["y"]) != (60.0, 140.0)  # random_start overrides start


@pytest.mark.parametrize("key, value", [("goal_a", [400, 10]), ("goal_b", [10, -1]),
                                        ("start", [10, 500, 0])])
def test_goals_and_start_off_the_map_are_refused(key, value):
    with pytest.raises(ConfigError, match=f"{key} = .* lies off the 300 x 200 map"):
        SandEnv(np.zeros((300, 200), dtype=np.uint8), **{key: value})


def test_a_map_file_of_another_size_loads_and_renders_at_its_size(tmp_path):
    sand = np.zeros((1000, 700), dtype=np.uint8)
    sand[:, :50] = 1
    path = save_map(sand, tmp_path / "wide.png")
    env = SandEnv(str(path), render_mode="rgb_array", start=[500, 350, 0])
    env.reset(seed=0)
    assert env.sand.shape == (1000, 700)
    assert env.render().shape == (700, 1000, 3)
    assert env.goal_b == (990.0, 10.0)
    env.close()


# --- transfer ------------------------------------------------------------------------------------
def test_targets_name_a_backend_or_a_bare_sumo_scenario():
    assert parse_target("grid") == ("sumo", "grid")
    assert parse_target("sumo:roundabout") == ("sumo", "roundabout")
    assert parse_target("sand:task2") == ("sand", "task2")
    assert parse_target("highway:highway") == ("highway", "highway")
    assert parse_target("nets/city.net.xml") == ("sumo", "nets/city.net.xml")
    with pytest.raises(ConfigError, match="name the world"):
        parse_target("sumo:")


def test_a_sand_brain_steers_by_the_goal_in_sumo_unless_told_otherwise(study):
    runs = study[0]
    brain = load_brain(runs / "sand" / "brain.pt")
    recipe = transfer_recipe(brain, "grid")
    assert recipe.env["backend"] == "sumo" and recipe.env["scenario"] == "grid"
    assert recipe.env["heading_to"] == "goal"
    assert recipe.agent.hidden == tuple(brain["hidden"])
    assert transfer_recipe(brain, "grid", overrides=["env.heading_to=route"]).env[
        "heading_to"] == "route"
    with pytest.raises(ConfigError, match="trains on backend 'sand'"):
        transfer_recipe(brain, "sumo:grid", recipe="task1_default")


def test_a_brain_that_learnt_from_the_route_steers_by_it_in_sumo(study):
    """learnt_heading: the brain's recipe's heading_to, else its backend's default."""
    brain = load_brain(study[0] / "sand" / "brain.pt")
    assert learnt_heading(brain) == "goal"
    by_route = {**brain, "recipe": {**brain["recipe"],
                                   "env": {**brain["recipe"]["env"], "heading_to": "route"}}}
    assert learnt_heading(by_route) == "route"
    assert transfer_recipe(by_route, "grid").env["heading_to"] == "route"
    assert learnt_heading({**brain, "env": "sumo:grid", "recipe": {"env": {}}}) == "route"
    assert learnt_heading({**brain, "env": "highway:highway"}) == "goal"
    assert learnt_heading({**brain, "env": "elsewhere:x"}) is None


def test_transfer_drives_zero_shot_then_fine_tunes_and_records_the_origin(study):
    runs, map_path, out = study
    source = runs / "sand" / "brain.pt"
    assert "on sumo:grid (heading_to=goal), zero-shot" in out
    assert "after fine-tuning" in out
    for line in ("goals reached", "on obstacle", "at a border", "collisions", "mean reward"):
        assert out.count(line) == 2, line
    run = runs / "sumo_grid_default_from_sand_grid"
    brain = load_brain(run / "brain.pt")
    assert brain["tick"] == 60 and brain["env"] == "sumo:grid"
    assert brain["origin"] == {"brain": str(source.resolve()), "env": f"sand:{map_path}",
                               "tick": 150, "recipe": "task1_faithful"}
    origin = tomllib.loads((run / "origin.toml").read_text())
    assert origin["brain"] == str(source.resolve()) and origin["tick"] == 150
    assert origin["target"] == "sumo:grid" and origin["zero_shot"]["ticks"] == 60
    config = tomllib.loads((run / "config.toml").read_text())
    assert config["seed"] == 3 and config["env"]["heading_to"] == "goal"


def test_the_grid_s_sand_brain_drives_in_sumo_traffic_under_the_traffic_recipe(study, capsys):
    """Zero-shot under sumo_grid_traffic (every rule of the traffic posing on): it loads,
    drives and is counted, the rules as the recipe sets them."""
    runs = study[0]
    assert main(["transfer", str(runs / "sand"), "--to", "grid", "--recipe", "sumo_grid_traffic",
                 "--ticks", "60", "--set", "env.vehicles=10", "--set", "env.warmup_s=2.0",
                 "--set", "env.random_start=false", *QUIET]) == 0
    out = capsys.readouterr().out
    # the recipe's heading (the road route), which it names, over the one the brain learnt
    assert "on sumo:grid (heading_to=route), zero-shot" in out and "collisions" in out
    assert "distance driven" in out and "mean speed" in out


@pytest.mark.parametrize("to", ["sand:task1", "sumo:grid"])
@pytest.mark.parametrize("key, size", [("n_inputs", 7), ("n_actions", 4)])
def test_transfer_refuses_a_brain_of_another_size(study, tmp_path, capsys, to, key, size):
    brain = load_brain(study[0] / "sand" / "brain.pt")
    brain = {k: v for k, v in brain.items() if k not in ("format", "version")}
    odd = save_brain(tmp_path / "odd.pt", {**brain, key: size})
    assert main(["transfer", str(odd), "--to", to, "--ticks", "10"]) == 2
    err = capsys.readouterr().err
    expected = "takes 7 inputs" if key == "n_inputs" else "gives 4 actions"
    assert expected in err and err.count("\n") == 1
    with pytest.raises(BrainError, match=expected):
        zero_shot(odd, transfer_recipe(brain, to), ticks=10)


# --- compare across backends ---------------------------------------------------------------------
def test_compare_overlays_a_sand_run_and_a_transferred_sumo_run(study, tmp_path):
    runs = study[0]
    out = tmp_path / "curves.png"
    assert main(["compare", str(runs / "sand"), str(runs / "sumo_grid_default_from_sand_grid"),
                 "-o", str(out)]) == 0
    with open(out.with_suffix(".csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    assert {row["run"] for row in rows} == {
        "task1_faithful [sand:grid.png, faithful]",
        "sumo_grid_default_from_sand_grid [sumo:grid, default, from sand:grid.png after 150 "
        "ticks]",
    }
    # simulated seconds: 1/60 s a tick on sand, SUMO's 0.1 s step
    ends = {row["run"].split()[0]: float(row["x"]) for row in rows
            if row["x_axis"] == "time/sim_seconds"}
    assert ends == {"task1_faithful": pytest.approx(150 / 60),
                    "sumo_grid_default_from_sand_grid": pytest.approx(60 * 0.1)}


def test_compare_refuses_a_transferred_run_without_metrics(study, tmp_path, capsys):
    runs = study[0]
    empty = tmp_path / "empty"
    empty.mkdir()
    for name in ("config.toml", "origin.toml"):
        source = runs / "sumo_grid_default_from_sand_grid" / name
        (empty / name).write_text(source.read_text())
    assert main(["compare", str(runs / "sand"), str(empty)]) == 2
    err = capsys.readouterr().err
    assert "has no metrics" in err and str(empty) in err


# --- the study -----------------------------------------------------------------------------------
TINY_STUDY = """
name = "tiny_transfer"
recipes = ["sumo_grid_default"]
seeds = [0, 1]
set = ["env.heading_to=goal", "env.vehicles=10", "env.warmup_s=2.0", "logger.progress=false",
       "logger.save_every=1000000000", "logger.eval_every=1000000000",
       "buffer.learning_starts=20", "logger.log_every=20", "logger.score_window=50"]
[score]
episodes = 2
ticks = 50
[arms.scratch]
set = ["total_ticks=200"]
[arms.sand]
world = "sand-map"
set = ["total_ticks=100"]
[arms.sand_zero_shot]
drive = "sand"
[arms.sand_finetuned]
start_from = "sand"
set = ["total_ticks=100"]
"""


@pytest.mark.slow
def test_the_transfer_study_runs_end_to_end_on_a_tiny_budget(tmp_path):
    study = tmp_path / "tiny.toml"
    study.write_text(TINY_STUDY)
    proc = subprocess.run(
        [sys.executable, str(ROOT / "bench" / "transfer_study.py"), str(study),
         "--out", str(tmp_path / "out"), "--docs", str(tmp_path / "docs"),
         "--results", str(tmp_path / "transfer.json")],
        capture_output=True, text=True, timeout=900, env={**os.environ, "SDL_VIDEODRIVER": "dummy"})
    assert proc.returncode == 0, proc.stderr[-2000:]
    for arm in ("scratch (2) | sumo:grid", "sand (2) | sand:grid_sand.png",
                "sand_zero_shot (2) | - (drives sand's brain)",
                "sand_finetuned (2) | sumo:grid, from sand"):
        assert f"| sumo_grid_default | {arm} |" in proc.stdout, arm
    for goal in ("scratch plateaus: ", "zero-shot sand_zero_shot: ",
                 "fine-tuned sand_finetuned: ", "scratch under 5 collisions / 1,000 ticks: ",
                 "the whole study within 30 min: "):
        assert goal in proc.stdout, goal
    assert (tmp_path / "docs" / "tiny_transfer.md").read_text().startswith("| group | arm |")
    assert (tmp_path / "docs" / "tiny_transfer_sumo_grid_default.png").is_file()
    result = json.loads((tmp_path / "transfer.json").read_text())
    assert [row["arm"] for row in result["rows"]][:2] == ["scratch (2)", "sand (2)"]
    assert any(goal.startswith("scratch plateaus: ") for goal in result["goals"])
    rows = list(csv.DictReader((tmp_path / "out" / "summary.csv").open()))
    assert len(rows) == 8 and all(r["greedy_ticks"] == "100" for r in rows)
    runs = tmp_path / "docs" / "tiny_transfer_runs.csv"  # every run's row, for a re-run to match
    assert runs.read_text() == (tmp_path / "out" / "summary.csv").read_text()


#: the run of the committed traffic-posing transfer study that a re-run checks digit for digit:
#: a sand arm (a sand map made from SUMO, 100,000 ticks of training, a greedy score) in a minute
RERUN = ("transfer_traffic", "sumo_roundabout_traffic", "sand", 0)
#: the columns of a run's row that its seeds decide (not its seconds)
SEEDED_COLUMNS = ("group", "arm", "env", "recipe", "seed", "run", "status", "passed_at",
                  "score_mark_at", "final_score", "ticks", "last_eval_goals",
                  "last_eval_off_road", "greedy_score", "greedy_goals_per_1k",
                  "greedy_collisions_per_1k", "greedy_ticks", "greedy_metres_per_1k",
                  "greedy_mean_speed")


@pytest.mark.slow
def test_one_seed_of_one_arm_of_the_committed_study_reruns_digit_for_digit(tmp_path):
    """The study tables come from runs that a re-run gives again: seed 0 of the sand arm of
    ``transfer_traffic``'s SUMO roundabout, run again through the sweep, writes its row of
    ``docs/results/transfer_traffic_runs.csv`` again, every seeded figure to the last digit
    (training and the greedy drive are seeded; the study's result file says on which torch CPU
    kernels it ran, as floats are exact there)."""
    import torch

    from traffic_dqn.studies.study import load_study
    from traffic_dqn.studies.sweep import sweep

    name, recipe, arm, seed = RERUN
    results = ROOT / "docs" / "results"
    measured = json.loads((results / f"transfer_study_{name}.json").read_text())["measured"]
    kernels = measured["torch_cpu"]
    if kernels != torch.backends.cpu.get_cpu_capability():
        pytest.skip(f"the committed figures were measured on torch's {kernels} CPU kernels, this "
                    f"machine has {torch.backends.cpu.get_cpu_capability()}: floats may differ")
    (committed,) = [row for row in csv.DictReader((results / f"{name}_runs.csv").open())
                    if (row["recipe"], row["arm"], row["seed"]) == (recipe, arm, str(seed))]
    world = load_study(name).arms[arm].world
    study = load_study(name, [f"seeds=[{seed}]", f'recipes=["{recipe}"]',
                              f'arms={{{arm}={{world="{world}"}}}}'])
    sweep(study, tmp_path / "out", jobs=1)
    (again,) = csv.DictReader((tmp_path / "out" / "summary.csv").open())
    assert {k: again[k] for k in SEEDED_COLUMNS} == {k: committed[k] for k in SEEDED_COLUMNS}


@pytest.mark.parametrize("world", ["sand-map", "sand:task2"])
def test_a_sand_arm_keeps_the_heading_input_its_recipe_names(tmp_path, world):
    """A SUMO recipe that steers by the route trains its sand arm by the sand map's route."""
    from traffic_dqn.backends import parse_env_table
    from traffic_dqn.studies.recipes import arm_world_recipe

    by_route = load_recipe("sumo_grid_fast", ["env.heading_to=route", "env.route_lookahead=30"])
    recipe = arm_world_recipe(by_route, world, tmp_path)
    assert recipe.env["backend"] == "sand"
    assert (recipe.env["heading_to"], recipe.env["route_lookahead"]) == ("route", 30)
    env = parse_env_table(recipe.env).make_gym().unwrapped
    try:
        assert (env.sand_config.heading_to, env.sand_config.route_lookahead) == ("route", 30)
    finally:
        env.close()
    by_goal = arm_world_recipe(load_recipe("sumo_grid_fast"), world, tmp_path)
    assert by_goal.env["heading_to"] == "goal" and "route_lookahead" not in by_goal.env


def test_the_sand_map_refuses_a_collision_reward_and_sand_arms_drop_it(tmp_path):
    with pytest.raises(ConfigError, match="reward_collision = -5.0: SandEnv has no other "
                                          "vehicles to touch"):
        SandEnv(map="task1", reward_collision=-5.0)
    recipe = load_recipe("sumo_grid_fast", ["env.reward_collision=-5"])
    from traffic_dqn.studies.recipes import arm_world_recipe

    sand = arm_world_recipe(recipe, "sand:task1", tmp_path)
    assert "reward_collision" not in sand.env


def test_the_sand_map_of_a_world_is_its_backends_declared_conversion(tmp_path):
    """``world = "sand-map"`` asks the recipe's backend for its conversion (``sand_map``, read
    through backends.py); a backend that declares none is one clear error naming those that do."""
    from traffic_dqn.backends import BACKENDS
    from traffic_dqn.highway import sand_map as highway_sand_map
    from traffic_dqn.studies.recipes import arm_world_recipe
    from traffic_dqn.sumo_env.sand_map import world_sand_map

    assert BACKENDS["sumo"].sand_map is world_sand_map
    assert BACKENDS["highway"].sand_map is highway_sand_map.world_sand_map
    assert BACKENDS["sand"].sand_map is None
    having = ", ".join(name for name in BACKENDS if name != "sand")
    with pytest.raises(ConfigError, match=rf"worlds have a sand map \({having}\), but "
                                          r"'task1_default' runs on 'sand'"):
        arm_world_recipe(load_recipe("task1_default"), "sand-map", tmp_path)
    recipe = arm_world_recipe(load_recipe("sumo_grid_default", ["env.cell_size=2"]), "sand-map",
                              tmp_path)
    assert recipe.env["map"] == str((tmp_path / "grid_sand.png").resolve())
    coarse = load_map(recipe.env["map"], None, None)  # the raster keys reach the conversion
    assert coarse.shape == scenario_sand_map("grid", cell_size=2).sand.shape
    assert coarse.shape != scenario_sand_map("grid").sand.shape

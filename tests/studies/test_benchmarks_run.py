"""The training benchmarks still run end to end (tiny budgets; their figures are not checked)
and write their result files (``--results``, here under ``tmp_path``: never ``docs/results/``)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import torch

from tests.helpers import ROOT, run_python

pytestmark = pytest.mark.slow


def _result(path, bench: str) -> list[dict]:
    """The rows of ``bench``'s result file at ``path``, after checking its shape."""
    result = json.loads(path.read_text())
    assert result["bench"] == bench and result["command"].startswith(f"python bench/{bench}.py ")
    assert "--results" not in result["command"] and result["rows"]
    return result["rows"]


def test_learning_benchmark_prints_its_table(tmp_path):
    out = run_python("bench/learning.py", "--tasks", "task1", "--presets", "faithful",
                     "--seeds", "1", "--budget", "1500", "--jobs", "1", "--out", str(tmp_path),
                     "--results", str(tmp_path / "learning.json"))
    assert "| passes 3 evaluations in a row at (runs) |" in out
    assert "| task1_faithful |" in out
    (row,) = _result(tmp_path / "learning.json", "learning")
    assert row["group"] == "task1_faithful"


def test_overhead_benchmark_prints_the_ratio(tmp_path):
    out = run_python("bench/overhead.py", "--recipe", "task1_faithful", "--cars", "1", "4",
                     "--seconds", "0.05", "--repeats", "1", "--results", str(tmp_path / "o.json"))
    lines = out.splitlines()
    header = next(i for i, line in enumerate(lines) if line.split()[:1] == ["cars"])
    assert lines[header].split()[-1] == "ratio"
    for row, cars in zip(lines[header + 1:header + 3], ("1", "4"), strict=True):
        assert row.split()[0] == cars and float(row.split()[-1]) > 0
    rows = _result(tmp_path / "o.json", "overhead")
    assert [row["cars"] for row in rows] == [1, 4, 1] and rows[-1]["as_shipped"]


def test_sumo_training_benchmark_prints_training_beside_env_only(tmp_path):
    out = run_python("bench/sumo_training.py", "--ticks", "1024", "--repeats", "1",
                     "--results", str(tmp_path / "s.json"),
                     *(arg for key in ("env.vehicles=20", "env.warmup_s=5", "collector.envs=8",
                                       "collector.frames_per_batch=32",
                                       "buffer.learning_starts=100", "logger.eval_ticks=50")
                       for arg in ("--set", key)))
    rates = {line.split()[0]: line for line in out.splitlines()
             if line.split()[:1] in (["env"], ["training"])}
    assert "car-steps/s" in rates["env"] and "of env only" in rates["training"]
    assert out.count("evaluation of 50 ticks") == 3
    (row,) = _result(tmp_path / "s.json", "sumo_training")
    assert row["training_car_ticks_per_s"] > 0 and row["cars"] == 8


def test_zero_shot_brain_fine_tunes_in_wall_to_pass(tmp_path):
    out = run_python("bench/zero_shot.py", "--seeds", "1", "--maps", "task1", "task3",
                     "--set", "total_ticks=2048", "--set", "collector.envs=64",
                     "--set", "collector.frames_per_batch=64", "--set", "env.random_maps=4",
                     "--check-every", "1024",
                     "--keep", str(tmp_path), "--results", str(tmp_path / "zero_shot.json"))
    rows = {line.split()[0]: line.split() for line in out.splitlines()[-2:]}
    assert set(rows) == {"task1", "task3"} and rows["task3"][2] == "/"  # "0 / 1" or "1 / 1"
    assert [row["map"] for row in _result(tmp_path / "zero_shot.json", "zero_shot")] == \
        ["task1", "task3"]
    brain = tmp_path / "seed0" / "brain.pt"
    assert brain.is_file()
    out = run_python("bench/wall_to_pass.py", "--recipes", "task3_fast", "--seeds", "1",
                     "--budget-ticks", "4096", "--init", str(tmp_path / "seed{seed}" / "brain.pt"),
                     "--set", "collector.envs=64", "--set", "collector.frames_per_batch=64",
                     "--results", str(tmp_path / "wall.json"))
    assert f"from {tmp_path}" in out and "task3_fast" in out.splitlines()[-1]
    (row,) = _result(tmp_path / "wall.json", "wall_to_pass")
    assert row["recipe"] == "task3_fast" and len(row["ticks_to_pass"]) == 1


def test_evaluation_benchmark_prints_old_beside_new(tmp_path):
    out = run_python("bench/evaluation.py", "--runs", "1", "--rounds", "1", "--episodes", "2",
                     "--results", str(tmp_path / "e.json"))
    assert "eval.csv the same in every run: yes" in out
    assert out.count("yes") >= 4 and "NO" not in out  # each comparison counted the same
    assert all(row["same"] for row in _result(tmp_path / "e.json", "evaluation"))


def test_peer_benchmark_on_our_vector_env_runs_each_learner(tmp_path):
    pytest.importorskip("stable_baselines3", reason="Stable-Baselines3 is the optional extra "
                        "'peers'")
    out = run_python("bench/peers_vec.py", "--tasks", "task1", "--seeds", "1", "--peers", "sb3",
                     "--budget-seconds", "20", "--jobs", "1",
                     "--results", str(tmp_path / "peers_vec.json"))
    assert "1024 cars, batch 1024, 16 gradient steps per vector step" in out
    rows = _result(tmp_path / "peers_vec.json", "peers_vec")
    assert [(row["task"], row["learner"], row["seeds"]) for row in rows] == \
        [("task1", "fast", 1), ("task1", "sb3-dqn-vec", 1)]
    result = json.loads((tmp_path / "peers_vec.json").read_text())
    assert "--vec" not in result["command"] and result["runs_done"] == "2 of 2"
    assert result["settings"]["task1"]["target_gradient_steps_peers"] == 16
    assert result["measured"]["torch_cpu"] == torch.backends.cpu.get_cpu_capability()
    assert result["notes"].count("not matched: exploration") == 1  # ours samples softmax(Q)


def test_a_vector_peer_run_with_overrides_has_a_result_file_of_its_own(monkeypatch):
    """Its recorded command (``--results`` left out) writes where it came from, beside the plain
    comparison's file, not over it."""
    monkeypatch.syspath_prepend(str(ROOT / "bench"))
    from peers import vec_results_name

    assert vec_results_name([]) == "peers_vec.json"
    assert vec_results_name(["agent.exploration=epsilon", "agent.epsilon_ticks=8192"]) == \
        "peers_vec_epsilon_8192.json"


def test_a_study_of_its_own_has_a_result_file_of_its_own(monkeypatch):
    """A script that runs studies writes its own studies' rows to its file, another study's
    beside it (the recorded command, ``--results`` left out, writes where it came from)."""
    monkeypatch.syspath_prepend(str(ROOT / "bench"))
    from results import RESULTS_DIR, study_results

    own = ("traffic", "traffic_highway")
    assert study_results("traffic_driving", ["traffic_highway"], own) == \
        RESULTS_DIR / "traffic_driving.json"
    assert study_results("traffic_driving", ["traffic_levers"], own) == \
        RESULTS_DIR / "traffic_driving_traffic_levers.json"
    assert study_results("transfer_study", ["train/studies/transfer.toml"], ("transfer",)) == \
        RESULTS_DIR / "transfer_study.json"
    assert study_results("sumo_collisions", [], ("sumo_collisions",)) == \
        RESULTS_DIR / "sumo_collisions.json"


def test_the_peers_settings_follow_our_overrides_and_their_own_epsilon_decay(monkeypatch):
    """The peers' matched settings come from our recipe with ``--set``; exploration counts as
    matched only on the peers' own schedule (``--explore-ticks``)."""
    monkeypatch.syspath_prepend(str(ROOT / "bench"))
    from peers import not_matched, vec_settings

    assert vec_settings("task1", ("optim.lr=0.002",))["lr"] == 0.002
    epsilon = ("agent.exploration=epsilon", "agent.epsilon_ticks=8192")
    assert vec_settings("task1", epsilon)["exploration_matched"]
    slower = {"task1": vec_settings("task1", epsilon, explore_ticks=4096)}
    assert not slower["task1"]["exploration_matched"]
    assert "over 4,096 car-ticks" in not_matched(slower, 4096)


def test_the_vector_peer_comparison_overrides_ours_and_matches_the_peers_to_it(tmp_path):
    """``--set``: our recipes with the peers' epsilon-greedy rule; exploration is then matched
    (it leaves the note), and a bad key is one error before any run."""
    pytest.importorskip("stable_baselines3", reason="Stable-Baselines3 is the optional extra "
                        "'peers'")
    out = run_python("bench/peers_vec.py", "--tasks", "task1", "--seeds", "1", "--peers", "sb3",
                     "--budget-seconds", "20", "--jobs", "1", "--set", "agent.exploration=epsilon",
                     "--set", "agent.epsilon_ticks=8192",
                     "--results", str(tmp_path / "peers_vec_epsilon.json"))
    assert "task1    fast" in out
    result = json.loads((tmp_path / "peers_vec_epsilon.json").read_text())
    settings = result["settings"]["task1"]
    assert settings["exploration_matched"] and settings["exploration_ours"].startswith("epsilon")
    assert "not matched: double DQN" in result["notes"] and "exploration (" not in result["notes"]
    assert "ours with agent.exploration=epsilon, agent.epsilon_ticks=8192" in result["notes"]
    proc = subprocess.run([sys.executable, "bench/peers_vec.py", "--tasks", "task1", "--peers",
                           "sb3", "--set", "agent.exploraton=epsilon", "--results",
                           str(tmp_path / "x.json")], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode != 0 and "exploration" in proc.stderr
    assert not (tmp_path / "x.json").exists()


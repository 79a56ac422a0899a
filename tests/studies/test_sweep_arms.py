"""Studies with arms: dependent runs (a brain trained on, a brain only driven), worlds in place
of the recipe's, every brain scored at the end; on sand here (SUMO: the slow study test)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from tests.helpers import write_study
from traffic_dqn.config import ConfigError
from traffic_dqn.studies.statistics import (
    bootstrap_mean,
    first_tick_reaching,
    last_share_change,
)
from traffic_dqn.studies.study import load_study, plan
from traffic_dqn.studies.sweep import Schedule, sweep
from traffic_dqn.training.brain import load_brain

TINY = ["total_ticks=300", "logger.eval_every=1000000", "logger.progress=false",
        "logger.save_every=1000000000", "buffer.learning_starts=50", "logger.log_every=50",
        "logger.score_window=100"]


def write_arms(path: Path, arms: dict, **keys) -> Path:
    """A study of TINY task1_faithful runs in ``arms``, each scored, ``keys`` over that."""
    return write_study(path, **{"name": "arms", "set": TINY, "score": {"episodes": 2,
                                                                       "ticks": 150},
                                **keys, "arms": arms})


@pytest.mark.parametrize(("arms", "keys", "message"), [
    ({"a": {"worlds": "sand:task2"}}, {}, "unknown key 'worlds'.*Did you mean 'world'.*Valid "
                                          "keys: world, start_from, drive, set"),
    ({"a": {"start_from": "b"}}, {}, "no arm 'b' to start from or drive: the arms are a"),
    ({"a": {}, "b": {"drive": "a"}, "c": {"start_from": "b"}}, {},
     "arm 'b' only drives, it makes no brain"),
    ({"a": {"start_from": "b"}, "b": {"start_from": "a"}}, {}, "in a loop: a -> b -> a"),
    ({"a": {}, "b": {"drive": "a"}}, {"score": None}, r"add \[score\]"),
    ({"a": {"world": "mud"}}, {}, "world = 'mud'.*sand-map"),
    ({"a": {"start_from": "a", "drive": "a"}}, {}, "not both"),
])
def test_arms_are_checked_before_any_run(tmp_path, arms, keys, message):
    path = write_arms(tmp_path / "s.toml", arms, **keys)
    with pytest.raises(ConfigError, match=message):
        load_study(path)


def test_an_arm_name_fits_a_folder_name(tmp_path):
    path = write_arms(tmp_path / "s.toml", {})
    path.write_text(path.read_text() + '\n[arms."a/b"]\n')
    with pytest.raises(ConfigError, match="letters, digits"):
        load_study(path)


def test_score_counts_are_range_checked(tmp_path):
    with pytest.raises(ConfigError, match=r"score.episodes = 0 is out of range: it must be >= 1"):
        load_study(write_arms(tmp_path / "s.toml", {"a": {}}, score={"episodes": 0}))


def test_a_plan_of_arms_names_each_run_by_arm_and_its_parent_by_seed(tmp_path):
    study = load_study(write_arms(tmp_path / "s.toml", {
        "on_sand": {"world": "sand:task2"}, "tuned": {"start_from": "on_sand"},
        "shot": {"drive": "on_sand"}}, seeds=[0, 1]))
    tasks = {t.run_name: t for t in plan(study)}
    assert list(tasks) == [f"task1_faithful_{arm}_s{s}" for s in (0, 1)
                           for arm in ("on_sand", "tuned", "shot")]  # whole seeds first
    assert tasks["task1_faithful_tuned_s1"].parent == "task1_faithful_on_sand_s1"
    assert tasks["task1_faithful_shot_s0"].drive_only
    assert tasks["task1_faithful_on_sand_s0"].world == "sand:task2"
    schedule = Schedule(list(tasks.values()), {})
    first = [schedule.take()[0].run_name for _ in range(2)]
    assert first == ["task1_faithful_on_sand_s0", "task1_faithful_on_sand_s1"]  # no brain yet
    assert schedule.take() is None  # the rest wait for a brain


def test_dependent_arms_run_after_their_parent_with_its_brain(tmp_path):
    broken = tmp_path / "broken.png"
    broken.write_bytes(b"not a png")
    study = load_study(write_arms(tmp_path / "s.toml", {
        "scratch": {}, "on_task2": {"start_from": "scratch", "world": "sand:task2",
                                    "set": ["total_ticks=200"]},
        "shot": {"drive": "scratch"}, "broken": {"world": f"sand:{broken}"},
        "after_broken": {"start_from": "broken"}}))
    out = tmp_path / "runs"
    done = sweep(study, out, jobs=2)
    rows = {r["arm"]: r for r in done["rows"]}
    scratch, tuned, shot = rows["scratch"], rows["on_task2"], rows["shot"]
    assert scratch["env"] == "sand:task1" and tuned["env"] == "sand:task2"
    assert tuned["ticks"] == 200 and shot["status"] == "driven" and shot["ticks"] == 0
    # the same brain in the same env, greedy: the drive arm got scratch's brain
    for key in ("greedy_score", "greedy_goals_per_1k", "greedy_ticks"):
        assert shot[key] == scratch[key], key
    assert scratch["greedy_ticks"] == 300  # 2 episodes x 150 ticks
    origin = load_brain(out / tuned["run"] / "brain.pt")["origin"]
    assert origin["brain"] == "arms/task1_faithful_scratch_s0" and origin["tick"] == 300
    assert rows["broken"]["status"] == "failed" and "broken.png" in rows["broken"]["error"]
    assert rows["after_broken"]["status"] == "failed"
    assert "task1_faithful_broken_s0, failed" in rows["after_broken"]["error"]
    table = (out / "summary.md").read_text()
    assert "| task1_faithful | on_task2 (1) | sand:task2, from scratch | 200 |" in table
    assert "- (drives scratch's brain)" in table
    assert (out / "task1_faithful.png").is_file()  # the training arms' curves

    shutil.rmtree(out / tuned["run"])  # resume: the parent's brain comes from its folder
    again = sweep(study, out, jobs=2, resume=True)
    assert {r["arm"]: r for r in again["rows"]}["on_task2"]["final_score"] == tuned["final_score"]
    assert load_brain(out / tuned["run"] / "brain.pt")["origin"] == origin


def test_the_arms_statistics_on_known_numbers():
    mean, low, high = bootstrap_mean([1.0, 2.0, 3.0, 4.0, 5.0])
    assert mean == 3.0 and 1.0 < low < 3.0 < high < 5.0
    assert bootstrap_mean([2.0, 2.0]) == (2.0, 2.0, 2.0)
    line = [[t, 0.001 * t] for t in range(100, 1100, 100)]  # +0.001 a tick
    assert last_share_change(line) == pytest.approx(0.2)  # ticks 800..1000
    assert last_share_change([[t, 0.5] for t in range(100, 1100, 100)]) == pytest.approx(0.0)
    assert last_share_change(line[:2]) is None
    other = [[t, 0.002 * t] for t in range(100, 1100, 100)]
    assert first_tick_reaching([line, other], 0.9, window=0) == 600  # mean 0.0015 t
    assert first_tick_reaching([line, other], 0.3, window=500) == 500
    assert first_tick_reaching([line], 2.0, window=0) is None

"""Files edited by hand (metrics.csv, eval.csv, a study run's result.json), zip-bomb brains,
read-only folders for ``app --screenshot`` and ``sand-map``, and optional logger packages: each
case is one line naming the file and what is wrong, exit status 2, and nothing dropped or
rewritten."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from tests.helpers import ROOT, refused, tmpfs
from traffic_dqn.cli import main

QUIET = ["--set", "logger.progress=false"]
ENV = {**os.environ, "SDL_VIDEODRIVER": "dummy"}


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    runs = tmp_path_factory.mktemp("runs")
    assert main(["train", "task1_faithful", *QUIET, "--set", "total_ticks=300",
                 "--set", "logger.eval_every=100", "--set", "logger.eval_ticks=10",
                 "--runs-dir", str(runs), "--name", "r"]) == 0
    return runs / "r"


@pytest.fixture
def run(finished_run, tmp_path):
    copy = tmp_path / "r"
    shutil.copytree(finished_run, copy)
    return copy


def _edit_line(path: Path, line: int, edit) -> None:
    lines = path.read_text().splitlines()
    lines[line - 1] = edit(lines[line - 1])
    path.write_text("\n".join(lines) + "\n")


CSV_EDITS = {
    "a word in a number": (3, lambda row: "ten" + row[row.index(","):], "line 3: tick is 'ten'"),
    "a short row": (3, lambda row: row.rsplit(",", 2)[0], "line 3: 12 values for 14 columns"),
    "an extra value": (3, lambda row: row + ",7", "line 3: 15 values for 14 columns"),
    "an extra column": (1, lambda row: row + ",mine", "column 'mine' that this log does not"),
    "no tick column": (1, lambda row: "step" + row[4:], "the header has no column tick"),
}


@pytest.mark.parametrize("case", CSV_EDITS)
def test_resume_with_a_hand_edited_metrics_csv_is_one_line(run, capsys, case):
    line, edit, expected = CSV_EDITS[case]
    if case in ("an extra column",):  # every row gets the value too: only the header is wrong
        lines = (run / "metrics.csv").read_text().splitlines()
        (run / "metrics.csv").write_text("\n".join(
            [lines[0] + ",mine", *(r + ",1" for r in lines[1:])]) + "\n")
    else:
        _edit_line(run / "metrics.csv", line, edit)
    _, err = refused(["train", str(run), "--resume", "--set", "total_ticks=400"], capsys,
                     run.parent)
    assert f"{run / 'metrics.csv'}" in err and expected in err


@pytest.mark.parametrize("case", ["a word in a number", "a short row", "no tick column"])
def test_compare_with_a_hand_edited_metrics_csv_is_one_line(run, capsys, case):
    line, edit, expected = CSV_EDITS[case]
    _edit_line(run / "metrics.csv", line, edit)
    _, err = refused(["compare", str(run), "-o", str(run.parent / "c.png")], capsys, run.parent)
    assert f"{run / 'metrics.csv'}" in err and expected.split(": ")[-1][:20] in err


def test_resume_with_a_hand_edited_eval_csv_is_one_line(run, capsys):
    _edit_line(run / "eval.csv", 2, lambda row: row.replace(",", ",x", 1))
    _, err = refused(["train", str(run), "--resume", "--set", "total_ticks=400"], capsys,
                     run.parent)
    assert f"{run / 'eval.csv'}, line 2" in err and "not a number" in err


def test_resume_with_a_binary_metrics_csv_drops_nothing(run, capsys):
    (run / "metrics.csv").write_bytes(bytes(range(256)) * 8)
    _, err = refused(["train", str(run), "--resume", "--set", "total_ticks=400"], capsys,
                     run.parent)
    assert f"{run / 'metrics.csv'}" in err and "not a CSV text file" in err


def _zip_bomb(path: Path, inflated: int) -> None:
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        with archive.open("archive/data.pkl", "w", force_zip64=True) as member:
            chunk = bytes(2**20)
            for _ in range(inflated // len(chunk)):
                member.write(chunk)


def test_a_zip_bomb_brain_is_refused_before_it_is_inflated(tmp_path, capsys):
    bomb = tmp_path / "brain.pt"
    _zip_bomb(bomb, 64 * 2**20)
    assert bomb.stat().st_size < 2**20
    _, err = refused(["evaluate", str(bomb)], capsys, tmp_path)
    assert f"{bomb}" in err and "zip bomb" in err


def test_a_real_brain_is_not_taken_for_a_bomb(finished_run):
    from traffic_dqn.training.brain import load_brain

    assert load_brain(finished_run / "brain.pt")["tick"] == 300


# --- a study run's result.json ------------------------------------------------------------------

@pytest.fixture(scope="module")
def finished_study(tmp_path_factory):
    root = tmp_path_factory.mktemp("study")
    study = root / "tiny.toml"
    study.write_text('name = "tiny"\nrecipes = ["task1_faithful"]\nseeds = [0]\n'
                     'set = ["total_ticks=100", "logger.progress=false"]\n')
    assert main(["sweep", str(study), "--jobs", "1", "--runs-dir", str(root / "runs")]) == 0
    return study, root / "runs" / "tiny"


@pytest.mark.parametrize(("content", "expected"), [
    ([], "it holds a JSON list"),
    ({"status": "passed"}, "it has no group"),
    ("ticks-as-text", "ticks is \"many\", not a number"),
    ("seed-as-float", "seed is 0.5, not an integer"),
])
def test_sweep_resume_with_a_hand_edited_result_json_is_one_line(finished_study, tmp_path,
                                                                  capsys, content, expected):
    study, runs = finished_study
    out = tmp_path / "runs" / "tiny"
    shutil.copytree(runs, out)
    result = out / "task1_faithful_s0" / "result.json"
    row = json.loads(result.read_text())
    if content == "ticks-as-text":
        content = {**row, "ticks": "many"}
    elif content == "seed-as-float":
        content = {**row, "seed": 0.5}
    result.write_text(json.dumps(content))
    _, err = refused(["sweep", str(study), "--resume", "--runs-dir", str(tmp_path / "runs")],
                     capsys, tmp_path)
    assert f"{result}" in err and expected in err


# --- read-only folders ----------------------------------------------------------------------------

@pytest.fixture
def read_only_folder(tmp_path):
    """A real read-only tmpfs (needs root, as here; skipped where mounting is not allowed)."""
    with tmpfs(tmp_path / "ro", "size=1m,ro") as mount:
        yield mount


def test_app_screenshot_onto_a_read_only_folder_is_one_line(read_only_folder, tmp_path, capsys):
    shot = read_only_folder / "shot.png"
    _, err = refused(["app", "--ticks", "1", "--screenshot", str(shot), "--runs-dir",
                   str(tmp_path / "runs")], capsys, tmp_path)
    assert err.startswith(f"traffic-dqn app: error: --screenshot {shot}: Read-only file system")
    assert "--screenshot" in err.split("EROFS")[1] and ".tmp" not in err


def test_sand_map_recipe_out_onto_a_read_only_folder_is_one_line(read_only_folder, tmp_path,
                                                                 capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    out = read_only_folder / "r.toml"
    _, err = refused(["sand-map", "grid", "-o", "m.png", "--recipe-out", str(out)], capsys,
                     tmp_path)
    assert f"--recipe-out {out}: Read-only file system" in err and ".tmp" not in err


# --- optional logger packages --------------------------------------------------------------------

def test_the_tensorboard_logger_writes_a_real_event_file(tmp_path):
    pytest.importorskip("tensorboard")
    assert main(["train", "task1_faithful", *QUIET, "--set", "total_ticks=200",
                 "--set", "logger.backend=tensorboard", "--runs-dir", str(tmp_path),
                 "--name", "r"]) == 0
    events = list((tmp_path / "r" / "logs").rglob("events.out.tfevents.*"))
    assert events and events[0].stat().st_size > 0
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    scalars = EventAccumulator(str(events[0].parent)).Reload().Tags()["scalars"]
    assert "reward/score" in scalars


BLOCKER = """import sys
for name in {names!r}:
    sys.modules[name] = None  # import name: ModuleNotFoundError, as if it were not installed
"""


@pytest.mark.parametrize("backend", ["tensorboard", "wandb", "mlflow"])
def test_a_logger_whose_package_is_missing_is_one_line(tmp_path, backend):
    site = tmp_path / "site"
    site.mkdir()
    (site / "sitecustomize.py").write_text(BLOCKER.format(names=[backend]))
    proc = subprocess.run(
        [sys.executable, "-m", "traffic_dqn.cli", "train", "task1_faithful", *QUIET,
         "--set", f"logger.backend={backend}", "--runs-dir", str(tmp_path / "runs")],
        capture_output=True, text=True, cwd=tmp_path,
        env={**ENV, "PYTHONPATH": str(site)})
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert f"pip install 'traffic_dqn[{backend}]'" in proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["site"]


def test_the_extras_name_each_logger_backend():
    import tomllib

    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())
    extras = pyproject["project"]["optional-dependencies"]
    from traffic_dqn.training.footprint import LOGGER_PACKAGES

    for backend, package in LOGGER_PACKAGES.items():
        assert any(req.startswith(package) for req in extras[backend]), backend

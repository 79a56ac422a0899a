"""Names that become folders (``--name``, a recipe's or a study's ``name``) are one path
component of printable characters: anything else is one line, exit status 2, nothing written."""

from __future__ import annotations

import pytest

from tests.helpers import refused
from traffic_dqn.cli import main

QUIET = ["--set", "logger.progress=false", "--set", "total_ticks=20"]
BAD_NAMES = ["../../proj", "/abs", ".", "..", "", "a\nb", "a\x01b", "x" * 256]


@pytest.fixture
def workspace(tmp_path, monkeypatch):
    """A working folder holding another project's files beside ``runs/``."""
    proj = tmp_path / "proj"
    proj.mkdir()
    (proj / "config.toml").write_text("mine = true\n")
    (proj / "metrics.csv").write_text("mine\n")
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    monkeypatch.chdir(work)
    return tmp_path


@pytest.mark.parametrize("name", BAD_NAMES)
def test_train_name_that_is_not_one_folder_is_refused(workspace, capsys, name):
    _, err = refused(["train", "task1_faithful", *QUIET, "--runs-dir", "runs", "--name", name],
                     capsys, workspace)
    assert "argument --name" in err and "a plain file name" in err


def test_train_resume_with_an_escaping_name_is_refused(workspace, capsys):
    refused(["train", "task1_faithful", "--resume", "--name", "../../proj"], capsys, workspace)


@pytest.fixture(scope="module")
def brain(tmp_path_factory):
    runs = tmp_path_factory.mktemp("runs")
    assert main(["train", "task1_faithful", *QUIET, "--runs-dir", str(runs), "--name", "r"]) == 0
    return runs / "r" / "brain.pt"


@pytest.mark.parametrize("name", ["../tx", "/abs", "."])
def test_transfer_finetune_name_that_escapes_is_refused(workspace, brain, capsys, name):
    refused(["transfer", str(brain), "--to", "sand:task2", "--finetune", "20", "--ticks", "5",
             "--runs-dir", "runs", "--name", name], capsys, workspace)


@pytest.mark.parametrize("name", ["../x", "/abs/x", "..", ".", "", "a\nb", "tab\there"])
def test_a_study_name_that_is_not_one_folder_is_refused(workspace, capsys, name):
    study = workspace / "s.toml"
    study.write_text(f'name = {_toml_string(name)}\nrecipes = ["task1_faithful"]\n')
    _, err = refused(["sweep", str(study), "--runs-dir", "runs"], capsys, workspace)
    assert "study name" in err and "a plain file name" in err


@pytest.mark.parametrize("name", ["a\nb", "bell\x07", "../up"])
def test_a_recipe_name_that_is_not_one_folder_is_refused(workspace, capsys, name):
    recipe = workspace / "r.toml"
    recipe.write_text(f'name = {_toml_string(name)}\ntotal_ticks = 20\n'
                      f'[env]\nbackend = "sand"\nmap = "task1"\n')
    _, err = refused(["train", str(recipe), "--runs-dir", "runs"], capsys, workspace)
    assert "name =" in err and "a plain file name" in err


def _toml_string(text: str) -> str:
    escaped = "".join(f"\\u{ord(c):04x}" if not c.isprintable() or c in '"\\' else c
                      for c in text)
    return f'"{escaped}"'


def test_a_plain_name_with_spaces_and_unicode_still_works(tmp_path):
    assert main(["train", "task1_faithful", *QUIET, "--runs-dir", str(tmp_path),
                 "--name", "my run é"]) == 0
    assert (tmp_path / "my run é" / "brain.pt").is_file()

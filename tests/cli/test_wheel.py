"""The built wheel, installed for real (not editable), trains a recipe by name from elsewhere."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

from tests.helpers import ROOT


@pytest.mark.slow
def test_the_installed_wheel_finds_its_recipes_and_trains(tmp_path):
    source = tmp_path / "source"  # a copy, so the build leaves nothing in the checkout
    source.mkdir()
    shutil.copy(ROOT / "pyproject.toml", source)
    shutil.copy(ROOT / "README.md", source)
    for folder in ("traffic_dqn", "networks", "train"):
        shutil.copytree(ROOT / folder, source / folder,
                        ignore=shutil.ignore_patterns("__pycache__"))
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check"]
    subprocess.run([*pip, "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-q",
                    "-w", str(tmp_path / "dist"), f"{source}{os.sep}"], check=True)
    (wheel,) = (tmp_path / "dist").glob("traffic_dqn-*.whl")

    # a fresh venv that sees our installed dependencies (a path line in a .pth file does not
    # run the .pth files there, so our editable install stays out of it)
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    purelib = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()"
                              "['purelib'])"], capture_output=True, text=True, check=True)
    (Path(purelib.stdout.strip()) / "deps.pth").write_text(sysconfig.get_paths()["purelib"])
    subprocess.run([*pip, "--python", str(python), "install", "--no-deps", "--no-index", "-q",
                    str(wheel)], check=True)

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {**os.environ, "SDL_VIDEODRIVER": "dummy", "PYTHONPATH": ""}
    where = subprocess.run([python, "-c", "import traffic_dqn.training.recipe as r; "
                            "print(r.__file__); print(r.RECIPE_DIR)"],
                           capture_output=True, text=True, check=True, cwd=elsewhere, env=env)
    module, recipes = where.stdout.split()
    assert module.startswith(str(venv)) and recipes.startswith(str(venv)), where.stdout
    trained = subprocess.run(
        [venv / "bin" / "traffic-dqn", "train", "task1_default", "--set", "total_ticks=100",
         "--set", "logger.progress=false"],
        capture_output=True, text=True, cwd=elsewhere, env=env)
    assert trained.returncode == 0, trained.stderr
    assert (elsewhere / "runs" / "task1_default" / "brain.pt").is_file()
    listed = subprocess.run([venv / "bin" / "traffic-dqn", "recipes"], capture_output=True,
                            text=True, cwd=elsewhere, env=env, check=True)
    assert "sumo_grid_default" in listed.stdout.split()

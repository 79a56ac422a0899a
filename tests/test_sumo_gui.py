"""The drive in sumo-gui (through traci), on an X display of its own (Xvfb), checked with SUMO's
own screenshot call; and the clear errors of ``--gui`` where it cannot run."""

from __future__ import annotations

import os
import shutil
import subprocess
import time

import numpy as np
import pytest
import sumo
import torch
from PIL import Image

from traffic_dqn.cli import main
from traffic_dqn.sumo_env.env import SumoEnv, SumoError
from traffic_dqn.sumo_env.simulation import EGO_GUI_COLOUR
from traffic_dqn.training.agent import make_qnet
from traffic_dqn.training.brain import save_brain
from traffic_dqn.training.recipe import load_recipe

LIGHT_TRAFFIC = {"vehicles": 30, "warmup_s": 10.0}


@pytest.fixture(scope="module")
def x_display():
    """An X display of its own (``:N``) for the module, or a skip saying why none can be made."""
    if shutil.which("Xvfb") is None:
        pytest.skip("no X display can be made: Xvfb is not installed (apt-get install xvfb)")
    read_end, write_end = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0",
                               "1280x1024x24", "-nolisten", "tcp"], pass_fds=(write_end,),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    number = b""
    deadline = time.monotonic() + 20
    os.set_blocking(read_end, False)
    while not number.endswith(b"\n") and server.poll() is None and time.monotonic() < deadline:
        try:
            number += os.read(read_end, 16)
        except BlockingIOError:
            time.sleep(0.05)
    os.close(read_end)
    if not number.endswith(b"\n"):
        server.kill()
        server.wait()
        pytest.skip("no X display can be made: Xvfb did not start")
    yield f":{int(number)}"
    server.terminate()
    server.wait(timeout=10)


@pytest.fixture
def display(x_display, monkeypatch):
    monkeypatch.setenv("DISPLAY", x_display)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)


def brain_of(tmp_path, recipe: str) -> str:
    """A brain file as a run of ``recipe`` saves it (untrained weights: these tests watch the
    drive, not its quality)."""
    torch.manual_seed(0)
    brain = {"qnet": make_qnet(5, 3, (30,)).state_dict(), "hidden": [30], "n_inputs": 5,
             "n_actions": 3, "tick": 0, "recipe": load_recipe(recipe).to_dict()}
    return str(save_brain(tmp_path / f"{recipe}.pt", brain))


def test_sumo_gui_shows_the_ego_in_its_colour_followed_in_real_time(display, tmp_path):
    shot = tmp_path / "gui.png"
    env = SumoEnv("grid", sumo_gui=True, **LIGHT_TRAFFIC)
    try:
        env.reset(seed=0)
        started = time.monotonic()
        for _ in range(10):
            env.step(1)
        elapsed = time.monotonic() - started
        gui = env.sim.sumo.gui
        assert gui.getTrackedVehicle(gui.DEFAULT_VIEW) == env.ego
        gui.screenshot(gui.DEFAULT_VIEW, str(shot))
        env.step(1)  # SUMO takes the screenshot during the next step
    finally:
        env.close()
    assert elapsed >= 9 * env.config.step_length  # one tick per step_length: real time
    picture = np.asarray(Image.open(shot).convert("RGB"))
    height, width = picture.shape[:2]
    ys, xs = np.nonzero((picture == EGO_GUI_COLOUR[:3]).all(axis=2))
    assert len(xs) >= 50, "the ego's colour is not in the picture"
    # followed: the ego is in the middle of the view, and nothing else has its colour
    assert abs(xs.mean() - width / 2) < width / 8 and abs(ys.mean() - height / 2) < height / 8
    assert xs.max() - xs.min() < width / 4 and ys.max() - ys.min() < height / 4


def test_evaluate_gui_drives_a_runs_brain_in_sumo_gui(display, tmp_path, capsys):
    brain = brain_of(tmp_path, "sumo_grid_default")
    assert main(["evaluate", brain, "--gui", "--ticks", "20"]) == 0
    out = capsys.readouterr().out
    assert "on sumo:grid" in out and "ticks            20" in out


def test_gui_with_a_backend_without_one_is_one_clear_error(tmp_path, capsys):
    brain = brain_of(tmp_path, "task1_faithful")
    assert main(["evaluate", brain, "--gui", "--ticks", "20"]) == 2
    err = capsys.readouterr().err
    assert "backend 'sand' has no GUI of its own" in err and "sumo" in err
    assert err.count("\n") == 1


def test_no_sumo_gui_program_is_one_clear_error(tmp_path, monkeypatch, capsys):
    # a SUMO install without the GUI: no sumo-gui where sumolib looks for it, none on PATH
    for variable in ("SUMO_HOME", "PATH"):
        monkeypatch.setenv(variable, str(tmp_path))
    monkeypatch.delenv("GUISIM_BINARY", raising=False)
    monkeypatch.setattr(sumo, "SUMO_HOME", str(tmp_path))
    with pytest.raises(SumoError, match="needs the sumo-gui program"):
        SumoEnv("grid", sumo_gui=True)
    brain = brain_of(tmp_path, "sumo_grid_default")
    assert main(["evaluate", brain, "--gui"]) == 2
    assert "needs the sumo-gui program" in capsys.readouterr().err

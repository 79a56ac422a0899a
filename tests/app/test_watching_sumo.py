"""Watching a drive in SUMO: ``evaluate --video`` (our frames: traffic moves, the ego and traffic
drawn as oriented rectangles of their own colours) and ``evaluate --gui`` (sumo-gui through traci,
on an X display of its own from Xvfb, checked with SUMO's own screenshot call), with the clear
errors of ``--gui`` where it cannot run."""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import sumo
import torch
from PIL import Image, ImageSequence

from traffic_dqn.cli import main
from traffic_dqn.render import CAR, TRAFFIC, Box, FrameRenderer
from traffic_dqn.sumo_env.env import SumoEnv, SumoError
from traffic_dqn.sumo_env.gui import EGO_GUI_COLOUR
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


def colour_at(picture: np.ndarray, frame, points) -> list[tuple[int, int, int]]:
    """The picture's colours at world points (cells) of ``frame``."""
    (ox, oy), (_, height) = frame.origin, frame.size
    return [tuple(picture[int(height - (y - oy)), int(x - ox)]) for x, y in points]


def rectangle_points(box: Box, scale_length: float, scale_width: float):
    """Points of ``box``'s own axes: a 5 x 3 grid over it, scaled from its centre."""
    rad = np.radians(box.heading)
    c, s = np.cos(rad), np.sin(rad)
    return [(box.x + c * dx - s * dy, box.y + s * dx + c * dy)
            for dx in np.linspace(-1, 1, 5) * box.length / 2 * scale_length
            for dy in np.linspace(-1, 1, 3) * box.width / 2 * scale_width]


def test_sumo_pictures_show_traffic_moving_and_cars_as_oriented_rectangles():
    env = SumoEnv("grid", vehicles=60, warmup_s=20.0)
    renderer = FrameRenderer()
    try:
        env.reset(seed=0)
        frames, pictures = [], []
        for action in (1, 1, 0, 0, 0, 0, 0, 0):  # two left turns: the car at 40 degrees
            env.step(action)
            frames.append(env.frame(whole_world=True))
            pictures.append(renderer.draw(frames[-1]))
    finally:
        renderer.close()
        env.close()
    first, last = (np.all(p == TRAFFIC, axis=2) for p in (pictures[0], pictures[-1]))
    assert first.sum() > 0 and (first != last).sum() > 100, "the traffic does not move"
    frame, picture = frames[-1], pictures[-1]
    body = frame.egos[0].body
    assert body.heading % 90 != 0  # turned: an axis-aligned box would fail the checks below
    assert set(colour_at(picture, frame, rectangle_points(body, 0.8, 0.8))) == {CAR}
    outside = rectangle_points(body, 0.8, 1.6)[::3] + rectangle_points(body, 0.8, 1.6)[2::3]
    assert CAR not in colour_at(picture, frame, outside)  # beside its long sides: not the car
    inside_traffic = [set(colour_at(picture, frame, rectangle_points(box, 0.8, 0.7)))
                      for box in frame.vehicles]
    drawn = sum(colours == {TRAFFIC} for colours in inside_traffic)
    assert drawn >= 0.9 * len(frame.vehicles)  # a few may lie under the ego or a goal label


def test_evaluate_video_on_sumo_shows_a_drive_that_changes(tmp_path, capsys):
    brain, gif = brain_of(tmp_path, "sumo_grid_default"), tmp_path / "drive.gif"
    assert main(["evaluate", brain, "--ticks", "60", "--frame-every", "4", "--video",
                 str(gif)]) == 0
    assert "on sumo:grid" in capsys.readouterr().out
    frames = [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(Image.open(gif))]
    # Pillow merges a frame equal to the one before into it: 15 frames means none repeated
    assert len(frames) == 15
    assert not any(np.array_equal(frames[i], frames[i + 1]) for i in range(14))
    for picture in frames:
        colours = {tuple(c) for c in picture.reshape(-1, 3).tolist()}
        assert {CAR, TRAFFIC} <= colours


def test_evaluate_k_cars_video_shows_every_ego_in_one_simulation(tmp_path, capsys):
    """``evaluate --cars 3 --video``: three egos of one SumoBatch drive at once, counted
    together; each frame is the whole network scaled into the recipe's view."""
    brain, gif = brain_of(tmp_path, "sumo_grid_default"), tmp_path / "cars.gif"
    assert main(["evaluate", brain, "--cars", "3", "--ticks", "20", "--frame-every", "5",
                 "--video", str(gif)]) == 0
    out = capsys.readouterr().out
    assert "3 cars at once (random starts)" in out and "ticks            60" in out
    view = load_recipe("sumo_grid_default").env.get("view", (800, 600))
    frames = [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(Image.open(gif))]
    assert len(frames) == 4
    for picture in frames:
        height, width = picture.shape[:2]
        assert width <= view[0] and height <= view[1] and max(width / view[0],
                                                              height / view[1]) > 0.99
        for colour in (CAR, TRAFFIC):  # scaled down, then a GIF's palette: near, not equal
            near = np.abs(picture.astype(int) - colour).max(axis=2) < 40
            assert near.sum() >= 3, f"no {colour} in the picture"
    # (test_sumo_batch.py checks that each ego's body lies where its pose is)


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


def test_a_display_where_no_x_server_answers_is_one_clear_error(monkeypatch):
    free = next(n for n in range(990, 1000) if not Path(f"/tmp/.X11-unix/X{n}").exists())
    monkeypatch.setenv("DISPLAY", f":{free}")
    with pytest.raises(SumoError, match=f"no X server answers at DISPLAY=:{free}"):
        SumoEnv("grid", sumo_gui=True)


def test_sumo_gui_that_cannot_open_its_display_fails_at_once(monkeypatch):
    """Something answers where DISPLAY points but closes at once: sumo-gui exits, and the reset
    fails at once with a SumoError (traci alone would start sumo-gui 60 times, a minute)."""
    listener = None
    for number in range(50, 100):
        try:
            listener = socket.create_server(("127.0.0.1", 6000 + number))
            break
        except OSError:
            continue
    assert listener is not None, "no free port in 6050..6099"

    def hang_up() -> None:
        while True:
            try:
                connection, _ = listener.accept()
            except OSError:  # closed: the test is over
                return
            connection.close()

    threading.Thread(target=hang_up, daemon=True).start()
    monkeypatch.setenv("DISPLAY", f"127.0.0.1:{number}")
    env = SumoEnv("grid", sumo_gui=True, **LIGHT_TRAFFIC)
    started = time.monotonic()
    try:
        with pytest.raises(SumoError, match="failed starting sumo-gui"):
            env.reset(seed=0)
    finally:
        env.close()
        listener.close()
    assert time.monotonic() - started < 30

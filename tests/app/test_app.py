"""The interactive app, headless, driven frame by frame with synthetic pygame events."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from PIL import Image

from traffic_dqn.app import App, AppModel
from traffic_dqn.app.model import ScoreCurve
from traffic_dqn.app.session import app_recipe
from traffic_dqn.app.view import CURVE
from traffic_dqn.cli import main
from traffic_dqn.sand_env import maps
from traffic_dqn.training.brain import load_brain
from traffic_dqn.training.recipe import load_recipe
from traffic_dqn.training.run_folder import RunFolder, RunFolderInUse, is_in_use
from traffic_dqn.training.trainer import train


@pytest.fixture
def make_app(tmp_path):
    apps = []

    def make(**kwargs):
        kwargs.setdefault("map_spec", "task1")
        app = App(AppModel(run_dir=tmp_path / f"run{len(apps)}", save_dir=tmp_path / "saved",
                           **kwargs))
        apps.append(app)
        return app

    yield make
    for app in apps:
        app.close(save_run=False)


def event(app, kind, **attrs):
    return app.pg.event.Event(getattr(app.pg, kind), **attrs)


def key(app, name):
    app.handle_event(event(app, "KEYDOWN", key=getattr(app.pg, f"K_{name}"), mod=0))


def screen(app, x, y):
    sx, sy = app.view.to_screen(x, y)
    return round(sx), round(sy)


def drag(app, points, button=1):
    """Press at the first map point, move through the others (one event each), release."""
    held = (button == 1, False, button == 3)
    first, *rest = [screen(app, x, y) for x, y in points]
    app.handle_event(event(app, "MOUSEBUTTONDOWN", pos=first, button=button))
    for pos in rest:
        app.handle_event(event(app, "MOUSEMOTION", pos=pos, rel=(0, 0), buttons=held))
    app.handle_event(event(app, "MOUSEBUTTONUP", pos=rest[-1] if rest else first, button=button))


def click(app, label_start):
    button = next(b for b in app.view.buttons if b.label().startswith(label_start))
    app.handle_event(event(app, "MOUSEBUTTONDOWN", pos=button.rect.center, button=1))
    app.handle_event(event(app, "MOUSEBUTTONUP", pos=button.rect.center, button=1))


def test_a_drag_paints_sand_that_the_sensors_see_on_the_next_tick(make_app):
    app = make_app()
    env = app.model.env
    assert env is app.model.learner.driven_env and env.sand.sum() == 0
    app.tick()
    assert env.car.signals == (0.0, 0.0, 0.0)
    for _ in range(4):
        key(app, "RIGHTBRACKET")  # 20 -> 30 -> 40 -> 60 -> 80
    assert app.model.brush == 80
    x, y = env.car.x, env.car.y
    drag(app, [(x - 10, y - 20), (x + 30, y - 20), (x + 30, y + 20), (x - 10, y + 20)])
    assert env.sand[int(x) + 30, int(y)] == 1
    assert env.sand[int(x) - 45 : int(x) + 65, int(y) - 55 : int(y) + 55].all()
    app.tick()  # refresh_sand once, then the car moves and reads its sensors
    assert env.car.signals == (1.0, 1.0, 1.0)
    assert env._obstacle_at(env.car.x, env.car.y)


def test_a_fast_long_drag_leaves_no_gaps_and_painting_reaches_every_border(make_app):
    app = make_app()
    sand = app.model.env.sand
    drag(app, [(15, 300), (785, 300), (15, 580)])  # two events: 770 and 870 cells long
    assert sand[5:795, 290:308].all()  # screen row 300 is cell row 299
    for t in np.linspace(0, 1, 200):
        x, y = 785 + t * (15 - 785), 300 + t * (580 - 300)
        assert sand[int(x), int(y)] == 1, (x, y)
    app.handle_event(event(app, "KEYDOWN", key=app.pg.K_c, mod=0))
    assert sand.sum() == 0
    # Around the map's edge, and past it: the pointer is clamped onto the map.
    drag(app, [(1, 1), (799, 1), (799, 599), (1, 599), (1, 1)])
    for edge in (sand[0, :], sand[799, :], sand[:, 0], sand[:, 599]):
        assert edge.all()
    app.model.clear()
    app.handle_event(event(app, "MOUSEBUTTONDOWN", pos=screen(app, 400, 300), button=1))
    app.handle_event(event(app, "MOUSEMOTION", pos=(-50, 900), rel=(0, 0), buttons=(1, 0, 0)))
    app.handle_event(event(app, "MOUSEBUTTONUP", pos=(-50, 900), button=1))
    assert sand[0:10, 0:10].all()  # the bottom-left corner, where the original painted nothing


def test_right_drag_erases(make_app):
    app = make_app(map_spec="task3")
    sand = app.model.env.sand
    before = sand.sum()
    app.handle_event(event(app, "KEYDOWN", key=app.pg.K_m, mod=0))  # task3 -> complex
    assert app.model.map_name == "complex"
    np.testing.assert_array_equal(sand, maps.builtin_map("task3"))  # a new array, old untouched
    sand = app.model.env.sand
    sand[:] = 1
    drag(app, [(100, 100), (700, 100)], button=3)
    assert not sand[95:705, 90:108].any()
    assert sand[:, 200:].all() and sand.sum() < 800 * 600
    assert before > 0


def test_save_then_load_round_trips_the_brain_and_the_map(make_app, tmp_path):
    app = make_app()
    drag(app, [(100, 100), (300, 400)])
    for _ in range(110):  # learning starts after 100 transitions
        app.tick()
    key(app, "s")
    app.model.wait_for_save()
    assert "saved" in app.model.status[0] and not app.model.status[1]
    saved_qnet = {k: v.clone() for k, v in app.model.learner.qnet.state_dict().items()}
    saved_sand = app.model.env.sand.copy()
    brain = load_brain(tmp_path / "saved" / "brain.pt")
    for name, tensor in saved_qnet.items():
        assert torch.equal(brain["qnet"][name], tensor)
    np.testing.assert_array_equal(maps.load_map(tmp_path / "saved" / "map.png"), saved_sand)

    for _ in range(10):
        app.tick()
    drag(app, [(500, 100), (700, 500)])
    qnet = app.model.learner.qnet
    assert not all(torch.equal(saved_qnet[k], v) for k, v in qnet.state_dict().items())
    key(app, "l")
    assert "loaded" in app.model.status[0] and not app.model.status[1]
    for name, tensor in app.model.learner.qnet.state_dict().items():
        assert torch.equal(tensor, saved_qnet[name])
    np.testing.assert_array_equal(app.model.env.sand, saved_sand)
    saved_opt = brain["optimizer"]["state"]
    for index, state in app.model.learner.optimizer.state_dict()["state"].items():
        assert torch.equal(state["exp_avg"], saved_opt[index]["exp_avg"])
    app.tick()  # and it goes on learning


def test_a_bad_file_on_load_says_so_and_keeps_the_state(make_app, tmp_path, capsys):
    app = make_app()
    drag(app, [(100, 100), (300, 400)])
    app.tick()
    sand = app.model.env.sand.copy()
    qnet = {k: v.clone() for k, v in app.model.learner.qnet.state_dict().items()}

    def unchanged():
        np.testing.assert_array_equal(app.model.env.sand, sand)
        for name, tensor in app.model.learner.qnet.state_dict().items():
            assert torch.equal(tensor, qnet[name])

    assert not app.model.load(tmp_path / "nothing-here")
    text, error = app.model.status
    assert error and "load failed" in text and "map file not found" in text
    unchanged()
    app.model.save(wait=True)
    (tmp_path / "saved" / "brain.pt").write_bytes(b"not a brain")
    key(app, "l")
    text, error = app.model.status
    assert error and "brain.pt" in text and "corrupt or truncated" in text
    assert "load failed" in capsys.readouterr().err
    unchanged()
    app.model.save(wait=True)
    (tmp_path / "saved" / "map.png").write_bytes(b"\x89PNG broken")
    assert not app.model.load()
    assert "map.png" in app.model.status[0] and "not a readable PNG" in app.model.status[0]
    unchanged()
    app.draw()  # the message is drawn, not raised
    app.tick()


def test_pause_stops_ticks_and_painting_still_works(make_app):
    app = make_app()
    app.tick()
    key(app, "SPACE")
    assert app.model.paused
    tick = app.model.learner.progress.tick
    for _ in range(5):
        assert app.tick() == 0
    assert app.model.learner.progress.tick == tick
    drag(app, [(200, 200)])
    assert app.model.env.sand[195:205, 195:205].all()
    click(app, "Resume")
    assert not app.model.paused and app.tick() == 1 and app.model.learner.progress.tick == tick + 1
    click(app, "Speed")
    app.model.frame_seconds = math.inf  # the limit alone ends the frame, however loaded the CPU
    assert app.model.fast and app.tick(limit=7) == 7
    assert app.model.learner.progress.tick == tick + 8


def test_the_screenshot_shows_the_car_and_the_score_curve(make_app, tmp_path):
    app = make_app(map_spec="task3")
    for _ in range(60):
        app.tick()
    path = app.screenshot(tmp_path / "shot.png")
    picture = np.asarray(Image.open(path).convert("RGB"))
    assert picture.shape[:2] == app.view.screen.get_size()[::-1]
    cx, cy = (round(c) for c in app.view.to_screen(app.model.env.car.x, app.model.env.car.y))
    near_car = picture[max(cy - 12, 0) : cy + 12, max(cx - 12, 0) : cx + 12]
    assert (near_car == 255).all(axis=2).sum() >= 30  # the white car
    r = app.view.curve_rect
    curve = picture[r.top : r.bottom, r.left : r.right]
    assert (curve == CURVE).all(axis=2).sum() >= 60  # the orange score line
    ticks, scores = app.model.curve.data()
    assert ticks[-1] == 60 and scores[-1] == pytest.approx(app.model.learner.window.score())


def test_a_map_of_another_size_is_shown_scaled(make_app, tmp_path):
    big = np.zeros((1600, 1200), dtype=np.uint8)
    big[700:900, :] = 1
    maps.save_map(big, tmp_path / "big.png")
    app = make_app(map_spec=str(tmp_path / "big.png"))
    assert app.model.env.sand.shape == (1600, 1200) and app.view.scale == 1000 / 1600
    assert app.model.env.goal_b == (1590, 10)
    np.testing.assert_array_equal(app.model.env.sand, big)
    drag(app, [(200, 1000), (400, 1000)])
    assert app.model.env.sand[200:400, 995:1005].all()
    app.tick()
    app.draw()
    app.handle_event(event(app, "VIDEORESIZE", w=700, h=700, size=(700, 700)))
    assert app.view.screen.get_size() == (700, 700) and app.view.map_rect.w <= 400
    key(app, "1")  # a built-in map: 800 x 600 again
    assert app.model.env.sand.shape == (800, 600) and app.model.map_name == "task1"
    env = app.model.env
    assert env.car.x <= 790 and env.car.goal in (env.goal_a, env.goal_b)
    app.tick()


def test_events_from_the_queue(make_app):
    app = make_app()
    pg = app.pg
    pg.event.clear()
    for kind, attrs in (("MOUSEBUTTONDOWN", {"pos": screen(app, 50, 50), "button": 1}),
                        ("MOUSEBUTTONUP", {"pos": screen(app, 50, 50), "button": 1})):
        pg.event.post(event(app, kind, **attrs))
    pg.event.post(event(app, "QUIT"))
    app.process_events()
    assert app.model.env.sand[45:55, 45:55].all() and not app.running


def test_the_app_recipe_has_one_car_one_tick_per_step_and_no_periodic_saves():
    recipe, sand = app_recipe("task3_default", "task1", ["seed=3"])
    assert (recipe.collector.envs, recipe.collector.workers, recipe.collector.frames_per_batch,
            recipe.optim.replay_ratio) == (1, 1, 1, 1.0)  # task3_default: one step a tick
    assert recipe.env["map"] == "task1" and recipe.seed == 3 and recipe.loss.double_dqn
    assert recipe.logger.eval_every == 0 and not recipe.logger.progress
    assert recipe.logger.save_every >= recipe.total_ticks >= 10**12
    np.testing.assert_array_equal(sand, maps.builtin_map("task1"))


def test_score_curve_thins_itself():
    curve = ScoreCurve(capacity=10)
    for tick in range(1, 101):
        curve.add(tick, tick / 100)
    ticks, scores = curve.data()
    assert len(ticks) <= 10 and ticks[0] == 1 and ticks[-1] >= 90
    assert np.all(np.diff(ticks) > 0) and np.allclose(scores, ticks / 100)


def test_cli_app_headless_run_and_screenshot(tmp_path, capsys, monkeypatch):
    shot = tmp_path / "app.png"
    assert main(["app", "--map", "task2", "--ticks", "40", "--screenshot", str(shot),
                 "--runs-dir", str(tmp_path)]) == 0
    assert Image.open(shot).size[0] > 800
    run = tmp_path / "app"
    assert load_brain(run / "brain.pt")["tick"] >= 40
    np.testing.assert_array_equal(maps.load_map(run / "map.png"), maps.builtin_map("task2"))
    assert main(["app", "--map", "task2", "--ticks", "1", "--runs-dir", str(tmp_path),
                 "--brain", str(run / "brain.pt")]) == 0
    assert (tmp_path / "app-2" / "brain.pt").is_file()  # a new run folder, the old one kept
    assert load_brain(run / "brain.pt")["tick"] >= 40
    assert "started from" in capsys.readouterr().out
    (tmp_path / "bad.pt").write_bytes(b"junk")
    assert main(["app", "--brain", str(tmp_path / "bad.pt"), "--runs-dir", str(tmp_path)]) == 2
    assert "corrupt or truncated" in capsys.readouterr().err
    assert not (tmp_path / "app-3").exists()  # a bad brain fails before the run folder is made
    capsys.readouterr()
    monkeypatch.chdir(tmp_path)
    assert main(["app", "--map", str(tmp_path / "missing.png")]) == 2
    assert "map file not found" in capsys.readouterr().err
    assert main(["app", "--recipe", "highway_default"]) == 2
    assert "sand recipe" in capsys.readouterr().err
    assert not (tmp_path / "runs").exists()


def test_the_model_runs_without_a_window(tmp_path):
    """AppModel alone: paint, learn, save and load, through the env's and learner's public doors."""
    model = AppModel(map_spec="task1", run_dir=tmp_path / "run", save_dir=tmp_path / "saved")
    try:
        env = model.env
        assert env is model.learner.driven_env
        model.brush = 40
        model.paint([(env.car.x + 30, env.car.y)], 1)
        assert env.car.signals == (0.0, 0.0, 0.0)  # read before the stroke
        assert model.tick() == 1 and env.car.signals[0] > 0.5  # the next tick sees it
        assert model.save(wait=True) and "saved" in model.status[0]
        model.clear()
        assert env.sand.sum() == 0
        assert model.load() and env.sand.sum() > 0
    finally:
        model.close(save_run=False)


def test_the_app_and_a_training_run_never_write_one_folder_at_once(tmp_path):
    run_dir, save_dir = tmp_path / "run", tmp_path / "saved"
    with RunFolder(run_dir):  # as a training run holds its folder for its life
        with pytest.raises(RunFolderInUse, match="in use by another traffic-dqn run"):
            AppModel(map_spec="task1", run_dir=run_dir, save_dir=save_dir)
    model = AppModel(map_spec="task1", run_dir=run_dir, save_dir=save_dir)
    try:
        assert is_in_use(run_dir)  # the app's session holds its own run folder
        recipe = load_recipe("task1_faithful", ["total_ticks=10", "logger.progress=false"])
        with pytest.raises(RunFolderInUse):
            train(recipe, run_dir, resume=True)
        model.tick()
        with RunFolder(save_dir):  # a training run writes the save folder: the save waits
            assert model.save(wait=True)
            assert model.status[1] and "--save-dir" in model.status[0]
            assert not (save_dir / "brain.pt").exists()
        assert model.save(wait=True) and not model.status[1]
        assert (save_dir / "brain.pt").is_file() and not is_in_use(save_dir)
        model.save_dir = run_dir  # saving into its own run folder: it holds that lock already
        assert model.save(wait=True) and not model.status[1]
    finally:
        model.close(save_run=False)
    assert not is_in_use(run_dir)


def test_a_failed_background_save_is_reported_once():
    from traffic_dqn.app.saving import BackgroundSave

    saver = BackgroundSave()
    assert saver.poll() is None and not saver.busy

    def broken() -> str:
        raise OSError("disk full")

    saver.start(broken)
    assert saver.busy
    with pytest.raises(RuntimeError, match="still running"):
        saver.start(lambda: "second")
    assert saver.wait() == ("save failed: disk full", True)
    assert saver.poll() is None and not saver.busy
    saver.start(lambda: "wrote it")
    assert saver.wait() == ("wrote it", False)


def test_the_brush_outline_follows_the_pointer_and_turns_red_while_erasing(make_app, tmp_path):
    from traffic_dqn.app.view import BRUSH_ERASE, BRUSH_PAINT

    app = make_app()
    pos = screen(app, 600, 150)
    app.handle_event(event(app, "MOUSEMOTION", pos=pos, rel=(0, 0), buttons=(0, 0, 0)))

    def outline(colour):
        picture = np.asarray(Image.open(app.screenshot(tmp_path / "brush.png")).convert("RGB"))
        around = picture[pos[1] - 15 : pos[1] + 15, pos[0] - 15 : pos[0] + 15]
        return (around == colour).all(axis=2).sum()

    assert outline(BRUSH_PAINT) >= 60 and outline(BRUSH_ERASE) == 0
    app.handle_event(event(app, "MOUSEBUTTONDOWN", pos=pos, button=3))
    assert outline(BRUSH_ERASE) >= 60 and outline(BRUSH_PAINT) == 0
    app.handle_event(event(app, "MOUSEBUTTONUP", pos=pos, button=3))
    assert outline(BRUSH_PAINT) >= 60


def test_the_model_and_the_saver_import_no_pygame():
    import subprocess
    import sys

    code = ("import sys, traffic_dqn.app.model, traffic_dqn.app.saving, traffic_dqn.render; "
            "print('pygame' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"

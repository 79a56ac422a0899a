"""``traffic-dqn app``: the original program's window, done properly.

A pygame window shows the sand map, the car, its three sensors and goals A and B, and the car
learns live: every frame is one :meth:`~traffic_dqn.training.trainer.Learner.step` of the same
training stack ``traffic-dqn train`` uses (default recipe ``task1_faithful``, the original's DQN).

Controls (a button in the side panel for each of the first eight):

==================  ==========================================================================
Space or P          pause / resume learning (painting still works while paused)
F                   speed: real time (60 ticks/s, the original's clock) or as fast as it goes
C                   clear: wipe all sand
M, 1-4              next built-in map; 1 task1, 2 task2, 3 task3, 4 complex
S                   save ``brain.pt`` and ``map.png`` into the save folder (atomic, off the UI
                    thread, so the car keeps driving)
L                   load both back from the save folder; a bad file is reported on the status
                    line and nothing changes
[ ] - + wheel       brush size (2 ... 80 cells; 20, the original's, at start)
left-drag           paint sand, stamped along the whole stroke (no gaps), up to every border
right-drag          erase
F12                 screenshot into the save folder
Esc, close button   quit: the run folder gets brain.pt, map.png, metrics.csv, reward_curve.png
==================  ==========================================================================

Folders: each session is a new run folder ``runs/app``, ``runs/app-2``, ... (never an old run's);
Save and Load use ``runs/app-saved/`` unless ``--save-dir`` names another. A click without a drag
stamps one brush square (the original set one cell). Any map the sand env reads works: a built-in
map, a stroke source, or a ``.png`` / ``.npy`` at its own size, such as a SUMO network's sand map
from ``traffic-dqn sand-map`` (pass its goals with ``--set env.goal_a=[x, y]`` ...). The view is
scaled to fit a map of another size than 800 x 600, and the window may be resized.
"""

from __future__ import annotations

import os
from pathlib import Path

from traffic_dqn.app.model import AppModel
from traffic_dqn.app.window import App

__all__ = ["App", "AppModel", "launch"]


def launch(
    recipe: str | os.PathLike,
    map_spec: str | None,
    brain: str | None,
    save_dir: Path,
    run_dir: Path,
    overrides: list[str],
    fast: bool = False,
    ticks: int | None = None,
    screenshot: str | None = None,
) -> int:
    """What ``traffic-dqn app`` does: build the app, run it until it closes, save the run."""
    app = App(AppModel(recipe, map_spec, brain, save_dir, run_dir, overrides,
                       fast=fast or ticks is not None))
    print(f"run folder: {run_dir}\nsave folder: {save_dir}", flush=True)
    if ticks is None and os.environ.get("SDL_VIDEODRIVER") == "dummy":
        print("no display: running headless until Ctrl-C (give --ticks N to stop by itself)",
              flush=True)
    try:
        app.run(ticks=ticks, screenshot=screenshot)
    except KeyboardInterrupt:
        pass
    finally:
        app.close()
    print(f"brain: {run_dir / 'brain.pt'}\nmap: {run_dir / 'map.png'}", flush=True)
    return 0

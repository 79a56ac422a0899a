"""Generated sand maps that look like the paper's: a few wandering 20-cell strokes.

The paper's maps (its screenshots, traced in ``maps/*.toml``) are hand-painted
polylines with the original's 20 x 20 brush: three to eleven strokes, many of them running in from
a border, bending gently, some long enough to form corridors. :func:`random_map` paints strokes
like these, and keeps the task drivable:

* the default goals A (top-left) and B (bottom-right) and the centre start stay road (a clear disk
  around each), so the default task and ``random_goals`` both start and end on road;
* there is a road path from the centre to A and to B (checked on a 4-cell grid, so the path is at
  least 4 cells wide); a stroke that would cut it off is left out.

Map ``index`` is a fixed map: the same index always paints the same map, so ``map = "random"``
(which draws an index from the reset seed, see :class:`~traffic_dqn.sand_env.env.SandConfig`'s
``random_maps``) is reproducible, and ``map = "random:1000"`` names one map a brain trained on the
first ``random_maps`` indices has never seen.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from traffic_dqn.sand_env.painting import BRUSH, DEFAULT_HEIGHT, DEFAULT_WIDTH, stamp_stroke

#: strokes per map, drawn uniformly from this range (the paper's maps have 0-11)
STROKES = (3, 10)
#: radius of the road disks kept around goal A, goal B and the centre start, in cells
CLEAR_GOAL, CLEAR_START = 60, 40
#: side of the coarse grid cells the road-path check walks on
PATH_CELL = 4
#: prefix of a map source naming one generated map, e.g. ``"random:17"`` (read by maps.load_map)
PREFIX = "random:"


def random_map(index: int, width: int = DEFAULT_WIDTH, height: int = DEFAULT_HEIGHT) -> np.ndarray:
    """Paint generated map number ``index`` (>= 0) at ``width`` x ``height``; ``uint8 [x, y]``."""
    if isinstance(index, bool) or not isinstance(index, int | np.integer) or index < 0:
        raise ValueError(f"a random map's index must be a whole number >= 0, got {index!r}")
    rng = np.random.default_rng(int(index))
    keep_clear = _clear_disks(width, height)
    sand = np.zeros((width, height), dtype=np.uint8)
    for _ in range(rng.integers(*STROKES, endpoint=True)):
        stroke = _stroke(rng, width, height)
        candidate = sand.copy()
        stamp_stroke(candidate, stroke, BRUSH)
        candidate[keep_clear] = 0
        if _connected(candidate, width, height):
            sand = candidate
    return sand


def _stroke(rng: np.random.Generator, width: int, height: int) -> np.ndarray:
    """One polyline: from a border inwards (half of them) or from inside the map, bending."""
    if rng.random() < 0.5:
        side = rng.integers(4)
        along = rng.uniform(0.1, 0.9)
        start = [(along * width, 0.0), (along * width, height - 1.0),
                 (0.0, along * height), (width - 1.0, along * height)][side]
        inward = (90.0, 270.0, 0.0, 180.0)[side]
        heading = inward + rng.uniform(-45.0, 45.0)
    else:
        start = (rng.uniform(0.15, 0.85) * width, rng.uniform(0.15, 0.85) * height)
        heading = rng.uniform(0.0, 360.0)
    bend = rng.normal(0.0, 8.0)  # a steady curve, as a hand drag makes, plus wobble below
    points = [start]
    x, y = start
    for _ in range(rng.integers(4, 16)):
        heading += bend + rng.normal(0.0, 12.0)
        step = rng.uniform(25.0, 60.0)
        x += step * math.cos(math.radians(heading))
        y += step * math.sin(math.radians(heading))
        points.append((x, y))
        if not (0 <= x < width and 0 <= y < height):
            break
    return np.array(points)


@functools.lru_cache(maxsize=4)
def _clear_disks(width: int, height: int) -> np.ndarray:
    """Cells within the clear radius of goal A, goal B (default margin 10) or the centre."""
    xs, ys = np.ogrid[:width, :height]
    centres = ((10, height - 10, CLEAR_GOAL), (width - 10, 10, CLEAR_GOAL),
               (width / 2, height / 2, CLEAR_START))
    return np.logical_or.reduce(
        [(xs - cx) ** 2 + (ys - cy) ** 2 <= r * r for cx, cy, r in centres]
    )


def _connected(sand: np.ndarray, width: int, height: int) -> bool:
    """A road path joins the centre to goal A and to goal B, on a grid of PATH_CELL cells."""
    w, h = width // PATH_CELL, height // PATH_CELL
    blocks = sand[: w * PATH_CELL, : h * PATH_CELL].reshape(w, PATH_CELL, h, PATH_CELL)
    any_sand = np.zeros((w, h), dtype=np.uint8)
    for i in range(PATH_CELL):  # 16 strided ORs: much faster than max over two axes
        for j in range(PATH_CELL):
            any_sand |= blocks[:, i, :, j]
    road = any_sand == 0
    # Flood fill by whole straight runs of road, alternating columns and rows: it converges in
    # about as many rounds as the path has turns, not as many as it has cells.
    runs_y, runs_x = _run_ids(road), _run_ids(road.T).T
    reached = np.zeros_like(road)
    reached[w // 2, h // 2] = road[w // 2, h // 2]
    count = -1
    while count != (count := int(reached.sum())):
        for runs in (runs_y, runs_x):
            hit = np.zeros(runs.max() + 1, dtype=bool)
            hit[runs[reached]] = True
            reached = road & hit[runs]
    return bool(reached[10 // PATH_CELL, h - 1 - 10 // PATH_CELL]
                and reached[w - 1 - 10 // PATH_CELL, 10 // PATH_CELL])


def _run_ids(road: np.ndarray) -> np.ndarray:
    """A number for each run of road cells along the second axis (0 for every sand cell)."""
    starts = road.copy()
    starts[:, 1:] &= ~road[:, :-1]
    return np.where(road, np.cumsum(starts).reshape(road.shape), 0)

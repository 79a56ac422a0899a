"""The obstacle grid both the sand map and SUMO's road raster read their sensors from."""

from __future__ import annotations

import numpy as np
import pytest

from traffic_dqn.grid import ObstacleGrid


def test_window_counts_match_a_plain_sum_and_follow_a_refresh():
    rng = np.random.default_rng(0)
    cells = (rng.random((97, 61)) < 0.3).astype(np.uint8) * 7  # any non-zero is an obstacle
    grid = ObstacleGrid(cells)
    assert grid.cells.dtype == np.uint8 and set(np.unique(grid.cells)) == {0, 1}
    for _ in range(300):
        window = int(rng.integers(1, 40))
        x0, y0 = int(rng.integers(0, 97 - window + 1)), int(rng.integers(0, 61 - window + 1))
        assert grid.count(x0, y0, window) == int(grid.cells[x0:x0 + window, y0:y0 + window].sum())
    grid.cells[:] = 0
    assert grid.count(0, 0, 61) > 0  # edits in place are not seen before a refresh
    grid.refresh()
    assert grid.count(0, 0, 61) == 0
    grid.cells[10, 20] = 1
    grid.refresh()
    assert grid.blocked(10.9, 20.2) and not grid.blocked(11.0, 20.2)


def test_outside_the_grid_is_an_obstacle_and_the_input_is_copied():
    cells = np.zeros((64, 64), dtype=bool)
    grid = ObstacleGrid(cells)
    cells[:] = True
    assert not grid.blocked(0, 0) and not grid.blocked(63.99, 63.99)
    for x, y in ((-0.5 - 1, 3), (64, 3), (3, 64), (3, -2)):
        assert grid.blocked(x, y)
    with pytest.raises(ValueError, match="2-D"):
        ObstacleGrid(np.zeros(5))

"""A world's obstacle cells with constant-time window counts: the sand map, SUMO's road raster and
highway-env's road raster all read their sensors from one :class:`ObstacleGrid`.

``cells[x, y]`` (uint8, 1 = obstacle) in world cells, y growing up, as every backend counts them.
A summed-area table with a zero first row and column answers "how many obstacle cells in this
window" with 4 lookups, whatever the window's size. The table is a flat ``array.array`` of machine
ints: indexing it with Python ints is several times faster than indexing numpy scalars, and 4
bytes a cell (8 beyond 2**31 cells) keeps a SUMO network's map of millions of cells small.
"""

from __future__ import annotations

import array
import math

import numpy as np

#: more cells than this need 8-byte table entries (a window count must not overflow)
INT32_CELLS = 2**31 - 1


class ObstacleGrid:
    """Obstacle cells and their summed-area table.

    ``cells`` is kept as given (converted to 0/1 uint8): editing it in place is allowed, then
    :meth:`refresh` rebuilds the lookups; until then :meth:`blocked` and :meth:`count` answer for
    the cells as they were.
    """

    def __init__(self, cells: np.ndarray) -> None:
        cells = np.asarray(cells)
        if cells.ndim != 2:
            raise ValueError(f"an obstacle grid is a 2-D array of cells, got shape {cells.shape}")
        self.cells = np.ascontiguousarray(cells != 0, dtype=np.uint8)
        self.width, self.height = self.cells.shape
        self.refresh()

    def refresh(self) -> None:
        """Rebuild the lookups after ``cells`` was changed in place."""
        w, h = self.cells.shape
        wide = w * h > INT32_CELLS
        dtype, code = (np.int64, "q") if wide else (np.int32, "i")
        table = np.zeros((w + 1, h + 1), dtype=dtype)
        table[1:, 1:] = self.cells.cumsum(0, dtype=dtype).cumsum(1, dtype=dtype)
        self._table = array.array(code, table.tobytes())
        self._stride = h + 1
        self._bytes = self.cells.tobytes()

    def table(self) -> np.ndarray:
        """The summed-area table :meth:`count` reads, as a read-only ``(width + 1, height + 1)``
        numpy view without a copy (for compiled readers; take it again after :meth:`refresh`)."""
        view = np.frombuffer(self._table, dtype=self._table.typecode)
        view = view.reshape(self.width + 1, self._stride)
        view.flags.writeable = False
        return view

    def blocked(self, x: float, y: float) -> bool:
        """The cell holding the point ``(x, y)`` is an obstacle; outside the grid counts as one."""
        ix, iy = int(x), int(y)
        if not (0 <= ix < self.width and 0 <= iy < self.height):
            return True
        return self._bytes[ix * self.height + iy] != 0

    def count(self, x0: int, y0: int, window: int) -> int:
        """Obstacle cells in ``[x0, x0 + window) x [y0, y0 + window)``, a window inside the grid."""
        s, stride = self._table, self._stride
        row0, row1 = x0 * stride, (x0 + window) * stride
        y1 = y0 + window
        return s[row1 + y1] - s[row0 + y1] - s[row1 + y0] + s[row0 + y0]


def fill_convex(grid: np.ndarray, corners: np.ndarray) -> None:
    """Set the cells of ``grid`` whose centres lie in the convex polygon ``corners`` (in cells),
    its boundary included (highway-env's lanes, SUMO's with ``road_raster = "lanes"``)."""
    found = convex_cells(grid.shape, corners)
    if found is not None:
        x0, y0, inside = found
        grid[x0:x0 + inside.shape[0], y0:y0 + inside.shape[1]] |= inside


def convex_cells(shape: tuple[int, ...], corners: np.ndarray):
    """``(x0, y0, inside)``: which cells of the bounding box at ``(x0, y0)`` of the convex
    polygon ``corners`` (in cells, clipped to a grid of ``shape``) have their centres in it, its
    boundary included; None if it covers no cell of the grid."""
    x0 = max(math.floor(corners[:, 0].min()), 0)
    x1 = min(math.ceil(corners[:, 0].max()) + 1, shape[0])
    y0 = max(math.floor(corners[:, 1].min()), 0)
    y1 = min(math.ceil(corners[:, 1].max()) + 1, shape[1])
    if x0 >= x1 or y0 >= y1:
        return None
    xs = np.arange(x0, x1)[:, None] + 0.5
    ys = np.arange(y0, y1)[None, :] + 0.5
    following = np.roll(corners, -1, axis=0)
    area = np.sum(corners[:, 0] * following[:, 1] - following[:, 0] * corners[:, 1])
    if area == 0:
        return None
    inside = np.ones((x1 - x0, y1 - y0), dtype=bool)
    for (ax, ay), (bx, by) in zip(corners, following, strict=True):
        inside &= ((bx - ax) * (ys - ay) - (by - ay) * (xs - ax)) * area >= 0
    return x0, y0, inside

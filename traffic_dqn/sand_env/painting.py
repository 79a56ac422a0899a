"""Painting sand: the original program's square brush, stamped once or along a stroke.

The original stamped a 20 x 20 square of sand centred on the pointer once per mouse event, so a
fast stroke left gaps and a stroke within 10 cells of the left or bottom border stamped nothing
(a negative slice start). :func:`stamp_stroke` stamps at every cell along the whole polyline and
clips the brush at the borders instead. The built-in maps (:mod:`.maps`), the generated ones
(:mod:`.random_maps`) and the app's brush all paint with these.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np

BRUSH = 20
"""Side of the square sand brush in cells, as in the original."""
#: the original window's size, the size of a map unless a map file says otherwise
DEFAULT_WIDTH, DEFAULT_HEIGHT = 800, 600


def stamp(sand: np.ndarray, x: float, y: float, brush: int = BRUSH, value: int = 1) -> None:
    """Set the ``brush`` x ``brush`` square centred on cell ``(x, y)`` to ``value``, clipped.

    The square covers ``x - brush // 2`` up to ``x - brush // 2 + brush - 1`` (the original's
    ``sand[x - 10 : x + 10]`` for the 20-cell brush); ``brush=1`` sets the single cell.
    """
    if brush < 1:
        raise ValueError(f"brush must be at least 1 cell, got {brush}")
    width, height = sand.shape
    left = math.floor(x) - brush // 2
    bottom = math.floor(y) - brush // 2
    # Clip both ends: a negative start would make numpy count from the far end (the original's bug).
    x0, x1 = max(left, 0), min(left + brush, width)
    y0, y1 = max(bottom, 0), min(bottom + brush, height)
    if x0 < x1 and y0 < y1:
        sand[x0:x1, y0:y1] = value


def stamp_stroke(
    sand: np.ndarray,
    points: Iterable[Sequence[float]],
    brush: int = BRUSH,
    value: int = 1,
) -> None:
    """Stamp the brush along the polyline through ``points``, at most one cell apart, so no gaps.

    A single point stamps once; no points stamp nothing. Parts off the map are clipped.
    """
    vertices = np.asarray(list(points), dtype=float).reshape(-1, 2)
    if len(vertices) == 0:
        return
    centres = [vertices[:1]]
    for start, end in zip(vertices[:-1], vertices[1:], strict=True):
        steps = max(1, math.ceil(np.abs(end - start).max()))
        fractions = np.arange(1, steps + 1)[:, None] / steps
        centres.append(start + fractions * (end - start))
    cells = np.floor(np.concatenate(centres)).astype(np.int64)
    # Close vertices give repeated cells; stamping a cell again changes nothing.
    keep = np.ones(len(cells), dtype=bool)
    keep[1:] = np.any(cells[1:] != cells[:-1], axis=1)
    for x, y in cells[keep]:
        stamp(sand, int(x), int(y), brush, value)


__all__ = ["BRUSH", "DEFAULT_HEIGHT", "DEFAULT_WIDTH", "stamp", "stamp_stroke"]

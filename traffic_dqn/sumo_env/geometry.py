"""Vehicle footprints in world cells: which cells a car covers, and whether two cars touch.

A footprint is a rectangle: centre ``(x, y)``, heading in radians counter-clockwise from +x,
half length along the heading, half width across it.
"""

from __future__ import annotations

import math

import numpy as np


def footprint_mask(xs: np.ndarray, ys: np.ndarray, vehicles, half_length: float,
                   half_width: float) -> np.ndarray:
    """Boolean ``(len(xs), len(ys))`` grid: whose cell centres ``(xs[i], ys[j])`` lie inside any of
    ``vehicles`` (``(x, y, heading)`` each), all of the same size."""
    mask = np.zeros((len(xs), len(ys)), dtype=bool)
    for x, y, heading in vehicles:
        c, s = math.cos(heading), math.sin(heading)
        dx, dy = (xs - x)[:, None], (ys - y)[None, :]
        along = dx * c + dy * s
        across = dy * c - dx * s
        mask |= (np.abs(along) <= half_length) & (np.abs(across) <= half_width)
    return mask


def rectangles_touch(a: tuple[float, float, float, float, float],
                     b: tuple[float, float, float, float, float]) -> bool:
    """Whether two rectangles ``(x, y, heading, half length, half width)`` overlap: the
    separating-axis test over both rectangles' two axes."""
    ax, ay, ah, al, aw = a
    bx, by, bh, bl, bw = b
    dx, dy = bx - ax, by - ay
    for heading in (ah, bh):
        c, s = math.cos(heading), math.sin(heading)
        for ux, uy in ((c, s), (-s, c)):  # the rectangle's length and width directions
            gap = abs(dx * ux + dy * uy)
            reach_a = al * abs(math.cos(ah) * ux + math.sin(ah) * uy) + \
                aw * abs(-math.sin(ah) * ux + math.cos(ah) * uy)
            reach_b = bl * abs(math.cos(bh) * ux + math.sin(bh) * uy) + \
                bw * abs(-math.sin(bh) * ux + math.cos(bh) * uy)
            if gap > reach_a + reach_b:
                return False
    return True

"""What a SUMO car senses, for any number of cars in one compiled call: other vehicles'
footprints, the three sensor windows, and whether the car touches another vehicle.

A footprint is a rectangle: centre ``(x, y)`` in world cells, heading in radians
counter-clockwise from +x, half length along the heading, half width across it.

:func:`sense` is the sensing of ``Sumo-v0`` (one car) and of ``SumoBatch`` (K egos after one
SUMO step): for each car, the share of obstacle (off the road, or on the road under another
vehicle's footprint) in each sensor window, and contact. It is compiled with numba, because per
car and per window in Python it was most of a batch tick's cost.

Exact, to the last bit, as the Python it replaced: the same float64 operations in the same
order, with the C library's ``cos`` and ``sin`` (as CPython's ``math`` calls them) and CPython's
own ``math.hypot`` algorithm (:func:`cpython_hypot`; the C library's ``hypot`` differs from it
in the last bit for about 0.6 % of inputs, and the distances decide which vehicles a window and
a contact test look at). The first call compiles the kernels (seconds); numba caches them in
``__pycache__`` for the next process.
"""

from __future__ import annotations

import math
import sys

import numba
import numpy as np

_DBL_MIN = sys.float_info.min


@numba.njit(cache=True, nogil=True, inline="always")
def _square(x):
    """``x * x`` as a rounded product and its exact error (Dekker's splitting)."""
    t = x * 134217729.0  # 2**27 + 1
    hi = t - (t - x)
    lo = x - hi
    p = hi * hi
    q = hi * lo + lo * hi
    z = p + q
    return z, p - z + q + lo * lo


@numba.njit(cache=True, nogil=True)
def cpython_hypot(x, y):
    """CPython 3.11's ``math.hypot(x, y)`` (its ``vector_norm``), bit for bit (tested); for a
    subnormal ``max(|x|, |y|)`` (below 2**-1022, never a distance in cells) it may differ in
    the last bit."""
    x, y = abs(x), abs(y)
    biggest = max(x, y)
    if math.isinf(biggest):
        return biggest
    if math.isnan(x) or math.isnan(y):
        return math.nan
    if biggest == 0.0:
        return biggest
    factor = 1.0
    _, exponent = math.frexp(biggest)
    if exponent < -1023:  # subnormal: brought into the normal range first, as CPython does
        x, y, factor = x / _DBL_MIN, y / _DBL_MIN, _DBL_MIN
        _, exponent = math.frexp(biggest / _DBL_MIN)
    scale = math.ldexp(1.0, -exponent)
    csum, frac1, frac2 = 1.0, 0.0, 0.0
    for v in (x * scale, y * scale):
        hi, lo = _square(v)
        total = csum + hi
        frac2 += (csum - total) + hi
        csum = total
        frac1 += lo
    h = math.sqrt(csum - 1.0 + (frac1 + frac2))
    hi, lo = _square(h)
    total = csum - hi
    frac2 += (csum - total) - hi
    csum = total
    frac1 -= lo
    h += (csum - 1.0 + (frac1 + frac2)) / (2.0 * h)
    return factor * (h / scale)


@numba.njit(cache=True, nogil=True)
def _touch(ax, ay, ah, al, aw, bx, by, bh, bl, bw):
    """Whether rectangles a and b (centre, heading, half length, half width) overlap: the
    separating-axis test over both rectangles' two axes."""
    dx, dy = bx - ax, by - ay
    ca, sa, cb, sb = math.cos(ah), math.sin(ah), math.cos(bh), math.sin(bh)
    for c, s in ((ca, sa), (cb, sb)):
        for ux, uy in ((c, s), (-s, c)):  # the rectangle's length and width directions
            gap = abs(dx * ux + dy * uy)
            reach_a = al * abs(ca * ux + sa * uy) + aw * abs(-sa * ux + ca * uy)
            reach_b = bl * abs(cb * ux + sb * uy) + bw * abs(-sb * ux + cb * uy)
            if gap > reach_a + reach_b:
                return False
    return True


def rectangles_touch(a: tuple[float, float, float, float, float],
                     b: tuple[float, float, float, float, float]) -> bool:
    """Whether two rectangles ``(x, y, heading, half length, half width)`` overlap."""
    return _touch(*(float(v) for v in a), *(float(v) for v in b))


@numba.njit(cache=True, nogil=True)
def footprints(rows, origin_x, origin_y, cell_size, half_length):
    """Footprint centres and headings ``(n, 3)`` of vehicles as SUMO reports them: ``rows`` of
    front bumper x, y (metres) and SUMO angle (degrees, 0 = north, clockwise)."""
    out = np.empty((rows.shape[0], 3))
    for i in range(rows.shape[0]):
        heading = math.radians(90.0 - rows[i, 2])
        fx = (rows[i, 0] - origin_x) / cell_size
        fy = (rows[i, 1] - origin_y) / cell_size
        out[i, 0] = fx - half_length * math.cos(heading)
        out[i, 1] = fy - half_length * math.sin(heading)
        out[i, 2] = heading
    return out


@numba.njit(cache=True, nogil=True)
def _near(rows, x, y, reach):
    """The footprints among ``rows`` whose centres lie within ``reach`` of ``(x, y)``."""
    near = np.empty((rows.shape[0], 3))
    n = 0
    for r in range(rows.shape[0]):
        if cpython_hypot(rows[r, 0] - x, rows[r, 1] - y) <= reach:
            near[n] = rows[r]
            n += 1
    return near[:n]


@numba.njit(cache=True, nogil=True)
def touches(x, y, heading, vehicles, vehicle_half, egos, car_half):
    """Whether a car at ``(x, y, heading in radians)`` touches one of ``vehicles`` (footprints
    ``(n, 3)`` of half size ``vehicle_half``) or of ``egos`` (of the car's own half size)."""
    cl, cw = car_half
    vl, vw = vehicle_half
    # farther apart, they cannot touch
    close = _near(vehicles, x, y, cpython_hypot(cl, cw) + cpython_hypot(vl, vw))
    for v in range(close.shape[0]):
        if _touch(x, y, heading, cl, cw, close[v, 0], close[v, 1], close[v, 2], vl, vw):
            return True
    for e in range(egos.shape[0]):
        if _touch(x, y, heading, cl, cw, egos[e, 0], egos[e, 1], egos[e, 2], cl, cw):
            return True
    return False


@numba.njit(cache=True, nogil=True)
def _covered_cells(x0, y0, window, road, vehicles, half_length, half_width, covered):
    """Mark in ``covered`` (window x window) the road cells of the window at ``(x0, y0)`` whose
    centres lie inside one of ``vehicles``' footprints."""
    # only the cells of the footprint's bounding square (a cell farther from the centre than
    # half length + half width cannot be inside; one cell more for rounding)
    reach = half_length + half_width + 1.0
    for v in range(vehicles.shape[0]):
        vx, vy = vehicles[v, 0], vehicles[v, 1]
        c, s = math.cos(vehicles[v, 2]), math.sin(vehicles[v, 2])
        a0, a1 = max(math.floor(vx - reach - x0), 0), min(math.ceil(vx + reach - x0), window)
        b0, b1 = max(math.floor(vy - reach - y0), 0), min(math.ceil(vy + reach - y0), window)
        for a in range(a0, a1):
            dx = (x0 + (a + 0.5)) - vx
            for b in range(b0, b1):
                dy = (y0 + (b + 0.5)) - vy
                if (abs(dx * c + dy * s) <= half_length and abs(dy * c - dx * s) <= half_width
                        and road[x0 + a, y0 + b]):
                    covered[a, b] = True


#: a lane runs against a car whose heading differs from its direction by more than 135 deg
#: (the cosine of the angle between them below this): a crossing street, at 90 deg, does not
AGAINST_COSINE = -math.sqrt(0.5)


@numba.njit(cache=True, nogil=True)
def runs_against(lane_x, lane_y, x, y, heading):
    """Whether the lane at cell ``(x, y)`` (the rasters of
    :attr:`~traffic_dqn.sumo_env.roadmap.RoadMap.lane_directions`) runs against a car heading
    ``heading`` (radians); False where no lane has a direction (junctions, off the road)."""
    ix, iy = int(math.floor(x)), int(math.floor(y))
    if ix < 0 or iy < 0 or ix >= lane_x.shape[0] or iy >= lane_x.shape[1]:
        return False
    return lane_x[ix, iy] * math.cos(heading) + lane_y[ix, iy] * math.sin(heading) \
        < AGAINST_COSINE


@numba.njit(cache=True, nogil=True)
def _against_cells(x0, y0, window, lane_x, lane_y, cos_h, sin_h, covered):
    """Mark in ``covered`` the cells of the window at ``(x0, y0)`` whose lane runs against a
    car heading ``(cos_h, sin_h)``."""
    for a in range(window):
        for b in range(window):
            if lane_x[x0 + a, y0 + b] * cos_h + lane_y[x0 + a, y0 + b] * sin_h < AGAINST_COSINE:
                covered[a, b] = True


@numba.njit(cache=True, nogil=True)
def _window_share(px, py, window, width, height, table, road, vehicles, vehicle_half, egos,
                  car_half, covered, lane_x, lane_y, heading):
    """One sensor's reading at ``(px, py)``: 1.0 when its window leaves the world, else the
    share of its cells off the road or under a footprint of ``vehicles`` or ``egos`` (each
    looked at only when its centre lies within the window's reach), and, where ``lane_x`` /
    ``lane_y`` hold the lanes' directions (else they are empty), on a lane that runs against
    the car's ``heading``."""
    half = window // 2
    far = window - half
    if px < half or py < half or px > width - far or py > height - far:
        return 1.0
    x0, y0 = int(px) - half, int(py) - half
    x1, y1 = x0 + window, y0 + window
    count = table[x1, y1] - table[x0, y1] - table[x1, y0] + table[x0, y0]  # off-road cells
    if lane_x.shape[0]:  # lanes against the car and vehicles, each road cell counted once
        covered[:window, :window] = False
        _against_cells(x0, y0, window, lane_x, lane_y, math.cos(heading), math.sin(heading),
                       covered)
        corner = window / math.sqrt(2)
        close = _near(vehicles, px, py, corner + cpython_hypot(vehicle_half[0], vehicle_half[1]))
        close_egos = _near(egos, px, py, corner + cpython_hypot(car_half[0], car_half[1]))
        _covered_cells(x0, y0, window, road, close, vehicle_half[0], vehicle_half[1], covered)
        _covered_cells(x0, y0, window, road, close_egos, car_half[0], car_half[1], covered)
        return (count + covered[:window, :window].sum()) / (window * window)
    if vehicles.shape[0] or egos.shape[0]:
        corner = window / math.sqrt(2)
        close = _near(vehicles, px, py, corner + cpython_hypot(vehicle_half[0], vehicle_half[1]))
        close_egos = _near(egos, px, py, corner + cpython_hypot(car_half[0], car_half[1]))
        if close.shape[0] or close_egos.shape[0]:
            covered[:window, :window] = False
            _covered_cells(x0, y0, window, road, close, vehicle_half[0], vehicle_half[1],
                           covered)
            _covered_cells(x0, y0, window, road, close_egos, car_half[0], car_half[1], covered)
            count += covered[:window, :window].sum()
    return count / (window * window)


@numba.njit(cache=True, nogil=True)
def sense(poses, chosen, vehicles, starts, seen, vehicle_half, ego_reach, offsets, distance,
          window, width, height, table, road, car_half, lane_x, lane_y, signals, points,
          touching):
    """The sensors and contact of the cars ``chosen`` (indices into ``poses``: footprints of
    every car in the simulation, at the cars' own half size), written into row k of ``signals``
    ``(k, 3)``, ``points`` ``(k, 3, 2)`` (the sensor points) and ``touching`` ``(k,)``.

    Car ``chosen[k]`` sees the background ``vehicles`` (footprints) ``seen[starts[k]:starts[k +
    1]]`` and every other car of ``poses`` whose centre lies within ``ego_reach`` (by the C
    library's hypot) of its own. ``offsets``: the sensors' angles to the heading (radians);
    ``distance``: how far ahead they look; ``window``: their window's side (cells); ``table``:
    the summed-area table of the off-road cells, ``(width + 1, height + 1)``; ``road``: the road
    cells, ``(width, height)``; ``lane_x``, ``lane_y``: the lanes' directions (``(width,
    height)``; empty ``(0, 0)``: lanes have no direction), a lane against the car an obstacle.
    """
    n_cars = poses.shape[0]
    covered = np.zeros((window, window), dtype=np.bool_)
    egos = np.empty((n_cars, 3))
    for k in range(chosen.shape[0]):
        i = chosen[k]
        x, y = poses[i, 0], poses[i, 1]
        rad = poses[i, 2]
        m = 0
        for j in range(n_cars):
            if j != i and math.hypot(poses[j, 0] - x, poses[j, 1] - y) <= ego_reach:
                egos[m] = poses[j]
                m += 1
        mine = vehicles[seen[starts[k]:starts[k + 1]]]
        touching[k] = touches(x, y, rad, mine, vehicle_half, egos[:m], car_half)
        for s in range(offsets.shape[0]):
            px = x + distance * math.cos(rad + offsets[s])
            py = y + distance * math.sin(rad + offsets[s])
            points[k, s, 0], points[k, s, 1] = px, py
            signals[k, s] = _window_share(px, py, window, width, height, table, road, mine,
                                          vehicle_half, egos[:m], car_half, covered, lane_x,
                                          lane_y, rad)

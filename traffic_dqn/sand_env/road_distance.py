"""The way to a goal over the road: the distance field behind ``progress = "road"``.

The original rewards ``closer`` when the straight-line distance to the goal shrinks. Where a stroke
stands between the car and the goal, the way round first leads away, and a detour of k ticks pays
only while gamma^k > 1/2 (README, "Why task3 is hard"): circling in front of the stroke is what the
reward then teaches. Measured along the road instead, every tick of the way round brings the car
closer, which is potential-based shaping with the road distance as the potential (Ng et al.,
1999, in the sign form the original's reward takes).

:func:`road_distance` gives, for every cell of a map, the length of the shortest 8-connected path
(steps of 1 and sqrt 2 cells) to the goal's disc (the cells within ``flip_distance`` of the goal,
where the goal flips) over the road. A step onto sand costs ``sand_cost`` times its length;
:class:`~traffic_dqn.sand_env.env.SandEnv` makes that the map's width plus height, so that any way
over the road beats any short cut through sand (the learning bar allows under 2 % of ticks on
sand, and a 6-times-slower crawl over a stroke was measured to teach exactly those short cuts),
while cells that only sand leads to still get a finite distance. Road cells within ``KEEP_OFF``
cells of sand cost up to ``1 + WALL_COST`` times their length (linearly, most next to the sand):
shortest paths on a grid hug the corners they pass, and a car that follows one clips them. On an
open map it is the octile distance to the disc, which shrinks along every straight line towards
the goal as the Euclidean one does.
"""

from __future__ import annotations

import hashlib
import heapq
import math
from collections import OrderedDict
from dataclasses import dataclass

import numba
import numpy as np

#: cells from the sand within which a road cell costs more, and the extra cost next to it (x its
#: length): the way runs down the middle of a corridor rather than along its walls, as a car of
#: width 10 with 20-cell sensor windows needs
KEEP_OFF, WALL_COST = 15.0, 2.0
#: 8-connected moves (dx, dy) and their lengths
_MOVES = np.array([(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)])
_LENGTHS = np.array([1.0, 1.0, 1.0, 1.0, math.sqrt(2), math.sqrt(2), math.sqrt(2), math.sqrt(2)])


@numba.njit(cache=True, nogil=True)
def _dijkstra(cost, source, moves, lengths):
    """Shortest path lengths from the ``source`` cells (bool) to every cell, a step into cell c
    costing its length times ``cost[c]``."""
    width, height = cost.shape
    dist = np.full((width, height), np.inf)
    heap = [(0.0, 0)]  # (distance, x * height + y); typed by its first element
    heap.pop()
    for x in range(width):
        for y in range(height):
            if source[x, y]:
                dist[x, y] = 0.0
                heap.append((0.0, x * height + y))
    heapq.heapify(heap)
    while heap:
        d, cell = heapq.heappop(heap)
        x, y = cell // height, cell % height
        if d > dist[x, y]:
            continue  # a stale entry: the cell was settled by a shorter path
        for k in range(moves.shape[0]):
            nx, ny = x + moves[k, 0], y + moves[k, 1]
            if nx < 0 or ny < 0 or nx >= width or ny >= height:
                continue
            step = lengths[k] * cost[nx, ny]
            if d + step < dist[nx, ny]:
                dist[nx, ny] = d + step
                heapq.heappush(heap, (d + step, nx * height + ny))
    return dist


def road_costs(sand: np.ndarray, sand_cost: float, keep_off: float = KEEP_OFF) -> np.ndarray:
    """What a step into each cell of ``sand`` costs per cell of length (see the module
    docstring): ``sand_cost`` on sand, 1 to ``1 + WALL_COST`` on the road by its clearance."""
    sand = np.asarray(sand) != 0
    cost = np.ones(sand.shape)
    if keep_off > 0 and sand.any():
        clearance = _dijkstra(cost, sand, _MOVES, _LENGTHS)  # octile cells to the nearest sand
        cost += WALL_COST * np.clip(1.0 - clearance / keep_off, 0.0, 1.0)
    cost[sand] = sand_cost
    return cost


def distance_to(cost: np.ndarray, goal: tuple[float, float], flip_distance: float) -> np.ndarray:
    """Shortest way (cells, float64) from every cell to the disc of cells whose centres lie within
    ``flip_distance`` of ``goal``, a step costing its length times ``cost`` of the cell it enters.

    A disc that holds no cell (a goal off the map's cells, ``flip_distance`` 0) shrinks to the cell
    nearest the goal.
    """
    width, height = cost.shape
    xs = np.arange(width)[:, None] + 0.5
    ys = np.arange(height)[None, :] + 0.5
    source = np.hypot(xs - goal[0], ys - goal[1]) < flip_distance
    if not source.any():
        gx = min(max(int(goal[0]), 0), width - 1)
        gy = min(max(int(goal[1]), 0), height - 1)
        source[gx, gy] = True
    return _dijkstra(cost, source, _MOVES, _LENGTHS)


def road_distance(sand: np.ndarray, goal: tuple[float, float], flip_distance: float,
                  sand_cost: float, keep_off: float = KEEP_OFF) -> np.ndarray:
    """Road distance (cells, float64) from every cell of ``sand`` (``[x, y]``, 1 = sand) to the
    goal's disc: :func:`distance_to` over :func:`road_costs` (``keep_off`` 0: no clearance)."""
    return distance_to(road_costs(sand, sand_cost, keep_off), goal, flip_distance)


@dataclass(frozen=True)
class RoadTables:
    """A map's road distance fields (float32, ``[x, y]``) and waypoint tables (int32, flat cell
    ``x * height + y``; empty without ``heading_to = "route"``), one per goal, A then B."""

    fields: tuple[np.ndarray, ...]
    waypoints: tuple[np.ndarray, ...]


#: the last tables computed in this process, by map content and arguments: a run's training
#: world, its evaluation world and their Sand-v0 templates all ask for the same map's
_RECENT: OrderedDict[tuple, RoadTables] = OrderedDict()
_RECENT_SIZE = 4


def road_tables(sand: np.ndarray, goals, flip_distance: float,
                lookahead: int | None) -> RoadTables:
    """:class:`RoadTables` of ``sand`` for ``goals``: any way over the road beats any short cut
    through sand (a sand cell costs the map's width plus height), waypoints ``lookahead`` steps
    down the way (``None``: no waypoints). Float32 in both Sand-v0 and SandBatch, so that their
    ``closer`` comparisons see the same numbers. The last few are kept (read-only arrays): the
    same map and arguments again cost a hash of the map."""
    cells = np.asarray(sand) != 0
    key = (cells.shape, hashlib.blake2b(np.packbits(cells).tobytes()).digest(),
           tuple(tuple(map(float, goal)) for goal in goals), float(flip_distance), lookahead)
    if key in _RECENT:
        _RECENT.move_to_end(key)
        return _RECENT[key]
    width, height = cells.shape
    cost = road_costs(cells, sand_cost=width + height)
    exact = [distance_to(cost, goal, flip_distance) for goal in goals]
    ways = (tuple(waypoints(field, lookahead).astype(np.int32) for field in exact)
            if lookahead is not None else ())
    tables = RoadTables(tuple(field.astype(np.float32) for field in exact), ways)
    for array in (*tables.fields, *tables.waypoints):
        array.flags.writeable = False  # shared by every world that asks for this map
    _RECENT[key] = tables
    if len(_RECENT) > _RECENT_SIZE:
        _RECENT.popitem(last=False)
    return tables


@numba.njit(cache=True, nogil=True)
def _next_hops(dist, moves):
    """For every cell (flat, x-major) its neighbour of least road distance, if less than its own
    (the first such in ``moves`` order on ties); itself in the goal's disc and where none is."""
    width, height = dist.shape
    hops = np.empty(width * height, dtype=np.int64)
    for x in range(width):
        for y in range(height):
            best, bx, by = dist[x, y], x, y
            for k in range(moves.shape[0]):
                nx, ny = x + moves[k, 0], y + moves[k, 1]
                if 0 <= nx < width and 0 <= ny < height and dist[nx, ny] < best:
                    best, bx, by = dist[nx, ny], nx, ny
            hops[x * height + y] = bx * height + by
    return hops


def waypoints(dist: np.ndarray, hops: int) -> np.ndarray:
    """For every cell (flat index ``x * height + y``), the cell ``hops`` steps down the shortest
    way of :func:`road_distance`'s field ``dist`` (a step: to the neighbour nearest the goal,
    straight or diagonal); the disc's cells and the last cells before it lead into the disc."""
    step = _next_hops(dist, _MOVES)
    reached = np.arange(step.size, dtype=np.int64)
    while hops:  # pointer doubling: log2(hops) passes over the map
        if hops & 1:
            reached = step[reached]
        step, hops = step[step], hops >> 1
    return reached


__all__ = ["RoadTables", "distance_to", "road_costs", "road_distance", "road_tables",
           "waypoints"]

"""The road route to the goal and the waypoint on it that the car's heading error aims at.

The route is SUMO's fastest route (``simulation.findRoute``) from the edge the car is on to the
edge near the goal that is cheapest to reach, drawn as the edges' middle lanes (see
``turn_lanes``) and ending at the goal itself. The waypoint lies ``lookahead`` cells further
along the route than the point of the route nearest the car. The route is planned again when the
goal changes or when SUMO maps the car onto an edge the rest of the route does not use; off the
road the car keeps its route. With ``keeps_direction`` the car's edge is one that runs with it:
where SUMO maps it onto an edge running against it (a car over the centre line is on the
opposite edge for SUMO), the nearest edge within :data:`ALONG_RADIUS_LANES` lane widths that runs
with it stands in, and with none the car keeps its route, as off the road. With ``turn_lanes``
the route runs on each edge along the lane that leads onto the next edge (the one nearest the
middle lane, if several do), so a car that turns left is led onto a lane from which the left turn
goes.

Following the route each tick (:func:`_project`, :func:`_waypoint_ahead`) is compiled (numba),
the same arithmetic in the same order as the Python it replaced, with CPython's hypot
(:func:`~traffic_dqn.sumo_env.geometry.cpython_hypot`): waypoints agree to the last bit.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from traffic_dqn.sumo_env.geometry import cpython_hypot
from traffic_dqn.sumo_env.roadmap import RoadMap
from traffic_dqn.sumo_env.simulation import Simulation

#: SUMO routes through U-turns (at dead ends too), legal but not how a driver would reach a goal
#: across the road; between routes to edges near the goal, each U-turn counts as this many metres
UTURN_PENALTY_M = 1000.0
#: how far (in widths of the network's widest lane) an edge running with the car may lie when
#: SUMO maps it onto one running against it: the car's own side of a two-way road is one lane off
ALONG_RADIUS_LANES = 3.0


class RouteGuide:
    """Plans road routes to a goal and hands out the waypoint ahead of the car."""

    def __init__(self, roadmap: RoadMap, sim: Simulation, lookahead: float,
                 goal_radius: float, ego: str, keeps_direction: bool = False,
                 turn_lanes: bool = False) -> None:
        self.roadmap = roadmap
        self.keeps_direction = keeps_direction
        self.turn_lanes = turn_lanes
        self._along_radius = ALONG_RADIUS_LANES * roadmap.widest_lane_m / roadmap.cell_size
        self.sim = sim
        self.ego = ego  # the vehicle whose road position the route follows
        self.lookahead = lookahead
        self.goal_radius = goal_radius
        self._goal_edges: dict[tuple[float, float], list[tuple[float, str, float]]] = {}
        self.reset()

    def reset(self) -> None:
        self._goal: tuple[float, float] | None = None
        self._origin = ""
        self._edges: list[str] = []
        self._edge_index = 0
        self._points = np.empty((0, 2))  # the route's polyline, cells
        self._along = np.empty(0)  # distance of each point from the first, cells
        self._progress = 0.0

    def goal_edges(self, goal: tuple[float, float]) -> list[tuple[float, str, float]]:
        """The edges that pass within ``goal_radius`` of ``goal``: (distance, edge, along)."""
        if goal not in self._goal_edges:
            self._goal_edges[goal] = self.roadmap.nearest_on_edges(*goal, self.goal_radius)
        return self._goal_edges[goal]

    def best_route(self, origin: str, goal: tuple[float, float]):
        """``(cost in metres, edges, along the last edge to stop at)`` of the cheapest route from
        ``origin`` to an edge near ``goal``, or None if no edge near the goal can be reached."""
        best = None
        cell = self.roadmap.cell_size
        for distance, edge_id, along in self.goal_edges(goal):
            edges, metres = self.sim.find_route(origin, edge_id)
            if not edges:
                continue
            # the route's length runs to the end of its last edge; count only up to the goal
            cost = metres - self.roadmap.edges[edge_id].metres + (along + distance) * cell
            cost += UTURN_PENALTY_M * self.uturns(edges)
            if best is None or cost < best[0]:
                best = (cost, edges, along)
        return best

    def uturns(self, edges: list[str]) -> int:
        ends = [self.roadmap.edges[e].ends for e in edges]
        return sum(a == b[::-1] for a, b in zip(ends[:-1], ends[1:], strict=True))

    def waypoint(self, x: float, y: float, goal: tuple[float, float],
                 heading: float) -> tuple[float, float]:
        """The point the heading input aims at for a car at ``(x, y)`` heading ``heading``
        degrees."""
        edge = self.sim.ego_edge(self.ego)
        if self.keeps_direction and edge and not self.roadmap.runs_with(edge, x, y, heading):
            edge = self.roadmap.nearest_edge_along(x, y, heading, self._along_radius)
        ahead = self._edges[self._edge_index:]
        if goal != self._goal:
            self._plan(x, y, goal, edge or self._nearest_edge(x, y))
        elif edge in ahead:
            self._edge_index += ahead.index(edge)
        elif edge and edge != self._origin:  # the car left its route (or found a road again)
            self._plan(x, y, goal, edge)
        if len(self._points) < 2:
            return goal  # no road route: aim straight at the goal
        self._progress, wx, wy = _waypoint_ahead(self._points, self._along, self._progress,
                                                 self.lookahead, x, y)
        return wx, wy

    def _nearest_edge(self, x: float, y: float) -> str:
        return self.roadmap.nearest_on_edges(x, y, 0.0)[0][1]

    def _plan(self, x: float, y: float, goal: tuple[float, float], origin: str) -> None:
        self.reset()
        self._goal, self._origin = goal, origin
        best = self.best_route(origin, goal)
        if best is None:
            return
        _, edges, stop_along = best
        paths = [self.roadmap.edges[e] for e in edges]
        last = paths[-1]
        keep = last.along < stop_along
        cut = (np.interp(stop_along, last.along, last.points[:, 0]),
               np.interp(stop_along, last.along, last.points[:, 1]))
        if self.turn_lanes:  # each edge's lane that leads onto the next
            lines = [self.roadmap.lane_towards(e, onto)
                     for e, onto in zip(edges[:-1], edges[1:], strict=True)]
        else:
            lines = [p.points for p in paths[:-1]]
        pieces = lines + [last.points[keep], np.array([cut, goal])]
        points = np.concatenate(pieces)
        along = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))))
        self._edges = edges
        self._points, self._along = points, along
        # Where the car is along its first edge (it may be anywhere on it).
        first = len(lines[0]) if lines else len(last.points)
        self._progress = _project(points, along, self._progress, x, y, 0, first)

    def start_pose(self, start: tuple[float, float], goal: tuple[float, float]):
        """``(x, y, heading)`` on the edge near ``start`` from which ``goal`` is cheapest to reach
        by road (at its point nearest ``start``, along the lane); the nearest edge if none can."""
        best = None
        for distance, edge_id, along in self.goal_edges(start):
            route = self.best_route(edge_id, goal)
            if route is None:
                continue
            cost = route[0] - along * self.roadmap.cell_size + distance * self.roadmap.cell_size
            if best is None or cost < best[0]:
                best = (cost, edge_id, along)
        if best is None:
            _, edge_id, along = self.roadmap.nearest_on_edges(*start, 0.0)[0]
        else:
            _, edge_id, along = best
        return self.roadmap.pose_on_edge(edge_id, along)


@numba.njit(cache=True, nogil=True)
def _project(points, along, progress, x, y, lo, hi):
    """Distance along the route (``points``, ``along``) of its point nearest ``(x, y)`` among
    the segments between points ``lo`` and ``hi``; ``progress`` if there are none."""
    best, best_along = math.inf, progress
    for i in range(lo, min(hi, points.shape[0] - 1)):
        ax, ay, bx, by = points[i, 0], points[i, 1], points[i + 1, 0], points[i + 1, 1]
        dx, dy = bx - ax, by - ay
        span = dx * dx + dy * dy
        t = 0.0
        if span != 0:
            t = ((x - ax) * dx + (y - ay) * dy) / span
            if t < 0.0:  # Python's min(max(t, 0.0), 1.0), a -0.0 kept
                t = 0.0
            elif t > 1.0:
                t = 1.0
        distance = cpython_hypot(ax + t * dx - x, ay + t * dy - y)
        if distance < best:
            best, best_along = distance, along[i] + t * (along[i + 1] - along[i])
    return best_along


@numba.njit(cache=True, nogil=True)
def _waypoint_ahead(points, along, progress, lookahead, x, y):
    """``(progress, waypoint x, y)``: the car's new progress, :func:`_project` from the old
    progress to a few lookaheads on (so that a route passing close to itself does not make the
    car skip ahead), and the route's point ``lookahead`` cells further on."""
    lo = max(np.searchsorted(along, progress, side="right") - 1, 0)
    hi = np.searchsorted(along, progress + 4 * lookahead, side="left") + 1
    progress = _project(points, along, progress, x, y, lo, max(hi, lo + 1))
    distance = progress + lookahead
    last = along.shape[0] - 1
    if distance >= along[last]:
        return progress, points[last, 0], points[last, 1]
    i = np.searchsorted(along, distance, side="right") - 1
    span = along[i + 1] - along[i]
    t = (distance - along[i]) / span if span > 0 else 0.0
    ax, ay = points[i, 0], points[i, 1]
    return progress, ax + t * (points[i + 1, 0] - ax), ay + t * (points[i + 1, 1] - ay)

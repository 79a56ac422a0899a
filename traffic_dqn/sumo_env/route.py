"""The road route to the goal and the waypoint on it that the car's heading error aims at.

The route is SUMO's fastest route (``simulation.findRoute``) from the edge the car is on to the
edge near the goal that is cheapest to reach, drawn as the edges' middle lanes and ending at the
goal itself. The waypoint lies ``lookahead`` cells further along the route than the point of the
route nearest the car. The route is planned again when the goal changes or when SUMO maps the car
onto an edge the rest of the route does not use; off the road the car keeps its route.
"""

from __future__ import annotations

import bisect
import math

import numpy as np

from traffic_dqn.sumo_env.roadmap import RoadMap
from traffic_dqn.sumo_env.simulation import Simulation

#: SUMO routes through U-turns (at dead ends too), legal but not how a driver would reach a goal
#: across the road; between routes to edges near the goal, each U-turn counts as this many metres
UTURN_PENALTY_M = 1000.0


class RouteGuide:
    """Plans road routes to a goal and hands out the waypoint ahead of the car."""

    def __init__(self, roadmap: RoadMap, sim: Simulation, lookahead: float,
                 goal_radius: float, ego: str) -> None:
        self.roadmap = roadmap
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
        # The route as plain lists: a handful of segments is searched per tick, where Python
        # beats numpy's per-call cost.
        self._points: list[tuple[float, float]] = []
        self._along: list[float] = []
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

    def waypoint(self, x: float, y: float, goal: tuple[float, float]) -> tuple[float, float]:
        edge = self.sim.ego_edge(self.ego)
        ahead = self._edges[self._edge_index:]
        if goal != self._goal:
            self._plan(x, y, goal, edge or self._nearest_edge(x, y))
        elif edge in ahead:
            self._edge_index += ahead.index(edge)
        elif edge and edge != self._origin:  # the car left its route (or found a road again)
            self._plan(x, y, goal, edge)
        if len(self._points) < 2:
            return goal  # no road route: aim straight at the goal
        self._progress = self._ahead(x, y)
        return self._point_at(self._progress + self.lookahead)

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
        pieces = [p.points for p in paths[:-1]] + [last.points[keep], np.array([cut, goal])]
        points = np.concatenate(pieces)
        along = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))))
        self._edges = edges
        self._points = [(float(px), float(py)) for px, py in points]
        self._along = along.tolist()
        # Where the car is along its first edge (it may be anywhere on it).
        self._progress = self._project(x, y, 0, len(paths[0].points))

    def _project(self, x: float, y: float, lo: int, hi: int) -> float:
        """Distance along the route of its point nearest ``(x, y)`` among the segments between
        points ``lo`` and ``hi``."""
        points, along = self._points, self._along
        best, best_along = math.inf, self._progress
        for i in range(lo, min(hi, len(points) - 1)):
            (ax, ay), (bx, by) = points[i], points[i + 1]
            dx, dy = bx - ax, by - ay
            span = dx * dx + dy * dy
            t = 0.0 if span == 0 else min(max(((x - ax) * dx + (y - ay) * dy) / span, 0.0), 1.0)
            distance = math.hypot(ax + t * dx - x, ay + t * dy - y)
            if distance < best:
                best, best_along = distance, along[i] + t * (along[i + 1] - along[i])
        return best_along

    def _ahead(self, x: float, y: float) -> float:
        """:meth:`_project` from the current progress to a few lookaheads on, so that a route
        passing close to itself does not make the car skip ahead."""
        along = self._along
        lo = max(bisect.bisect_right(along, self._progress) - 1, 0)
        hi = bisect.bisect_left(along, self._progress + 4 * self.lookahead) + 1
        return self._project(x, y, lo, max(hi, lo + 1))

    def _point_at(self, distance: float) -> tuple[float, float]:
        along, points = self._along, self._points
        if distance >= along[-1]:
            return points[-1]
        i = bisect.bisect_right(along, distance) - 1
        (ax, ay), (bx, by) = points[i], points[i + 1]
        span = along[i + 1] - along[i]
        t = (distance - along[i]) / span if span > 0 else 0.0
        return ax + t * (bx - ax), ay + t * (by - ay)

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


"""A SUMO network's drivable area in world cells: the obstacle raster the sensors read, and the
edges' centre lines that start poses, goals and road routes are measured on.

World cells are the sand map's: ``sand[x, y]`` with ``y`` growing up, 1 = obstacle (off the road).
Cell ``(0, 0)``'s corner lies ``margin_m`` metres below and left of the network's lowest lane or
junction point; one cell is ``cell_size`` metres. The drivable area is every lane that lets
passenger cars through, drawn with its width, plus every junction polygon; it is rasterised once
per network file and cell size (a few milliseconds to a second) and cached in the process.

How a lane is drawn (``SumoConfig.road_raster``):

``lines`` (the default, today's raster)
    PIL's wide line through the lane's centre, its width rounded to whole cells. On a slanted
    multi-lane road the lines of adjacent lanes leave cells between them off the road: dotted
    lines one cell wide (1.8 % of the points midway between the built-in roundabout's adjacent
    lanes).
``lanes``
    Each segment of a lane is the quadrilateral of its width (its bends filled with a disc of
    that width), and a cell is road when its centre lies in one, boundary included, widened by
    :data:`SEAM_TOLERANCE_M` (SUMO writes shapes to 0.01 m, so adjacent lanes may miss each
    other by that much): lanes that touch leave no gap.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from traffic_dqn.grid import ObstacleGrid, convex_cells, fill_convex
from traffic_dqn.sumo_env.scenario import SumoError

#: the largest raster we build (a 5 x 5 km city at 0.25 m/cell would be 400 million cells)
MAX_CELLS = 60_000_000
#: how much wider than its width a lane is drawn with ``road_raster = "lanes"``, each side
SEAM_TOLERANCE_M = 0.02
#: the sides of the polygon that stands in for a disc at a lane's bend
BEND_SIDES = 16
RASTERS = ("lines", "lanes")


@dataclass(frozen=True)
class EdgePath:
    """An edge's middle lane (the one a car keeps to), as a polyline in cells."""

    edge_id: str
    points: np.ndarray  # (k, 2)
    along: np.ndarray  # (k,) distance from the first point, in cells
    metres: float  # the edge's length as SUMO states it
    ends: tuple[str, str]  # the junctions it leaves and enters


def _forward(d: np.ndarray, heading_degrees: float) -> np.ndarray:
    """Whether each segment vector of ``d`` runs within 90 degrees of the heading."""
    heading = math.radians(heading_degrees)
    return d[:, 0] * math.cos(heading) + d[:, 1] * math.sin(heading) > 0


def load_roadmap(path: Path, cell_size: float, margin_m: float,
                 raster: str = "lines") -> RoadMap:
    """The :class:`RoadMap` of the network file, cached while the file is unchanged."""
    stat = path.stat()
    return _load_cached(str(path), stat.st_mtime_ns, stat.st_size, cell_size, margin_m, raster)


@functools.lru_cache(maxsize=4)
def _load_cached(path: str, mtime_ns: int, size: int, cell_size: float, margin_m: float,
                 raster: str):
    return RoadMap(Path(path), cell_size, margin_m, raster)


class RoadMap:
    """The raster and centre lines of one network at one cell size (see the module docstring)."""

    def __init__(self, path: Path, cell_size: float, margin_m: float,
                 raster: str = "lines") -> None:
        import sumolib

        if raster not in RASTERS:
            raise ValueError(f"raster must be one of {RASTERS}, got {raster!r}")

        try:
            net = sumolib.net.readNet(str(path), withInternal=True)
        except Exception as err:  # sumolib raises whatever its XML parser met
            raise SumoError(f"cannot read the network {path}: {err}") from None
        self.cell_size = cell_size
        lanes = [
            lane
            for edge in net.getEdges(withInternal=True)
            for lane in edge.getLanes()
            if lane.allows("passenger")
        ]
        if not lanes:
            raise SumoError(f"the network {path} has no lane that passenger cars may use")
        junctions = [node.getShape() for node in net.getNodes() if len(node.getShape()) >= 3]
        points = np.array([p[:2] for lane in lanes for p in lane.getShape()]
                          + [p[:2] for shape in junctions for p in shape])
        self.widest_lane_m = widest = max(lane.getWidth() for lane in lanes)
        low = points.min(axis=0) - widest / 2 - margin_m
        high = points.max(axis=0) + widest / 2 + margin_m
        self.origin = (float(low[0]), float(low[1]))
        self.width, self.height = (int(v) for v in np.ceil((high - low) / cell_size))
        if self.width * self.height > MAX_CELLS:
            raise SumoError(
                f"the network {path} is {high[0] - low[0]:.0f} x {high[1] - low[1]:.0f} m: "
                f"{self.width} x {self.height} cells at cell_size {cell_size} m is over "
                f"{MAX_CELLS:,}; use a larger cell_size or a smaller network"
            )
        self.road = (self._rasterise(lanes, junctions) if raster == "lines"
                     else self._rasterise_lanes(lanes, junctions))
        # for the lanes' directions (wrong_way_obstacle), drawn only when asked for
        self._normal_lanes = [lane for lane in lanes if lane.getEdge().getFunction() != "internal"]
        self._junctions = junctions
        self.grid = ObstacleGrid(~self.road)
        self.sand = self.grid.cells
        self._read_edges(net)

    # --- the raster ----------------------------------------------------------------------------
    def _rasterise(self, lanes, junctions) -> np.ndarray:
        image = Image.new("1", (self.width, self.height), 0)
        draw = ImageDraw.Draw(image)

        def pixels(shape):  # PIL's rows grow downwards
            return [self._pixel(x, y) for x, y, *_ in shape]

        for shape in junctions:
            draw.polygon(pixels(shape), fill=1)
        for lane in lanes:
            width = max(1, round(lane.getWidth() / self.cell_size))
            shape = pixels(lane.getShape())
            draw.line(shape, fill=1, width=width, joint="curve")
        return np.ascontiguousarray(np.asarray(image, dtype=bool)[::-1].T)

    def _rasterise_lanes(self, lanes, junctions) -> np.ndarray:
        """``road_raster = "lanes"``: every lane segment as the quadrilateral of its width, every
        bend as a disc of it, junctions as PIL's polygons (see the module docstring)."""
        image = Image.new("1", (self.width, self.height), 0)
        draw = ImageDraw.Draw(image)
        for shape in junctions:
            draw.polygon([self._pixel(x, y) for x, y, *_ in shape], fill=1)
        road = np.ascontiguousarray(np.asarray(image, dtype=bool)[::-1].T)
        turns = np.linspace(0.0, 2 * math.pi, BEND_SIDES, endpoint=False)
        # a polygon around the disc (its sides' midpoints on the circle), not inside it
        around = np.stack((np.cos(turns), np.sin(turns)), 1) / math.cos(math.pi / BEND_SIDES)
        for lane in lanes:
            shape = np.array([self.to_cells(x, y) for x, y, *_ in lane.getShape()])
            half = (lane.getWidth() / 2 + SEAM_TOLERANCE_M) / self.cell_size
            for a, b in zip(shape[:-1], shape[1:], strict=True):
                length = math.hypot(*(b - a))
                if length == 0:
                    continue
                normal = np.array((a[1] - b[1], b[0] - a[0])) * (half / length)
                fill_convex(road, np.array((a + normal, b + normal, b - normal, a - normal)))
            for bend in shape[1:-1]:
                fill_convex(road, bend + half * around)
        return road

    @functools.cached_property
    def lane_directions(self) -> tuple[np.ndarray, np.ndarray]:
        """The direction of the lane at each cell, as unit vectors ``(dx, dy)``, two float64
        rasters: cells whose centres lie on a lane (its segments' quadrilaterals of its width,
        as ``road_raster = "lanes"`` draws them) take that segment's direction; junctions, and
        cells on no lane, none (0, 0). Where lanes overlap, the later lane of the network file
        wins (adjacent lanes of one edge share their direction)."""
        dx, dy = np.zeros((self.width, self.height)), np.zeros((self.width, self.height))
        for lane in self._normal_lanes:
            shape = np.array([self.to_cells(x, y) for x, y, *_ in lane.getShape()])
            half = lane.getWidth() / 2 / self.cell_size
            for a, b in zip(shape[:-1], shape[1:], strict=True):
                length = math.hypot(*(b - a))
                if length == 0:
                    continue
                normal = np.array((a[1] - b[1], b[0] - a[0])) * (half / length)
                found = convex_cells(dx.shape, np.array((a + normal, b + normal, b - normal,
                                                         a - normal)))
                if found is not None:
                    x0, y0, inside = found
                    box = np.s_[x0:x0 + inside.shape[0], y0:y0 + inside.shape[1]]
                    dx[box][inside] = (b[0] - a[0]) / length
                    dy[box][inside] = (b[1] - a[1]) / length
        image = Image.new("1", (self.width, self.height), 0)
        draw = ImageDraw.Draw(image)
        for shape in self._junctions:
            draw.polygon([self._pixel(x, y) for x, y, *_ in shape], fill=1)
        junction = np.asarray(image, dtype=bool)[::-1].T
        dx[junction] = dy[junction] = 0.0
        return np.ascontiguousarray(dx), np.ascontiguousarray(dy)

    def _pixel(self, x_m: float, y_m: float) -> tuple[float, float]:
        x, y = self.to_cells(x_m, y_m)
        return x, self.height - y

    def to_cells(self, x_m: float, y_m: float) -> tuple[float, float]:
        return (x_m - self.origin[0]) / self.cell_size, (y_m - self.origin[1]) / self.cell_size

    def to_metres(self, x: float, y: float) -> tuple[float, float]:
        return self.origin[0] + x * self.cell_size, self.origin[1] + y * self.cell_size

    def off_road(self, x: float, y: float) -> bool:
        return self.grid.blocked(x, y)

    def off_road_count(self, x0: int, y0: int, window: int) -> int:
        """Off-road cells in ``[x0, x0 + window) x [y0, y0 + window)`` (inside the world)."""
        return self.grid.count(x0, y0, window)

    # --- the centre lines ----------------------------------------------------------------------
    def _read_edges(self, net) -> None:
        self.edges: dict[str, EdgePath] = {}
        self._successors: dict[str, list[str]] = {}  # the edges each edge's lanes lead onto
        self._lanes_towards: dict[tuple[str, str], np.ndarray] = {}  # (edge, onto): its lane
        for edge in net.getEdges(withInternal=False):
            usable = [lane for lane in edge.getLanes() if lane.allows("passenger")]
            if not usable:
                continue
            middle = usable[(len(usable) - 1) // 2]
            points = np.array([self.to_cells(x, y) for x, y, *_ in middle.getShape()])
            for onto, connections in edge.getOutgoing().items():
                leading = {c.getFromLane() for c in connections}.intersection(usable)
                if leading:
                    lane = min(leading, key=lambda lane: abs(lane.getIndex() - middle.getIndex()))
                    self._lanes_towards[edge.getID(), onto.getID()] = np.array(
                        [self.to_cells(x, y) for x, y, *_ in lane.getShape()])
            steps = np.hypot(*np.diff(points, axis=0).T)
            along = np.concatenate(([0.0], np.cumsum(steps)))
            ends = (edge.getFromNode().getID(), edge.getToNode().getID())
            self._successors[edge.getID()] = [e.getID() for e in edge.getOutgoing()]
            self.edges[edge.getID()] = EdgePath(edge.getID(), points, along, edge.getLength(),
                                                ends)

        # Trips enter where the network begins and leave where it ends: at a junction that no
        # other road leads into (a source) or out of (a sink). A network without such fringe
        # junctions (a closed grid) lets trips start and end on every edge.
        def others(edges, back_to):
            return [e for e in edges if e.getFunction() != "internal" and e.getID() in self.edges
                    and e.getFromNode() is not back_to and e.getToNode() is not back_to]

        ids = list(self.edges)
        self.sources = [e for e in ids
                        if not others(net.getEdge(e).getFromNode().getIncoming(),
                                      net.getEdge(e).getToNode())] or ids
        self.sinks = [e for e in ids
                      if not others(net.getEdge(e).getToNode().getOutgoing(),
                                    net.getEdge(e).getFromNode())] or ids
        segment_edges = [i for i, e in enumerate(ids) for _ in range(len(self.edges[e].points) - 1)]
        self._edge_ids = ids
        self._seg_edge = np.array(segment_edges, dtype=np.int64)
        # each edge's segments lie next to each other, in the order of ``ids``
        ends = np.cumsum([len(self.edges[e].points) - 1 for e in ids])
        self._edge_segments = {e: slice(end - (len(self.edges[e].points) - 1), end)
                               for e, end in zip(ids, ends.tolist(), strict=True)}
        self._seg_a = np.concatenate([self.edges[e].points[:-1] for e in ids])
        self._seg_b = np.concatenate([self.edges[e].points[1:] for e in ids])
        self._seg_along = np.concatenate([self.edges[e].along[:-1] for e in ids])

    def nearest_on_edges(self, x: float, y: float, radius: float) -> list[tuple[float, str, float]]:
        """``(distance, edge id, distance along its centre line)`` of the nearest point of each
        edge within ``radius`` cells of ``(x, y)``, nearest first; the nearest edge if none is."""
        t, d, distance = self._project_onto_segments(x, y, slice(None))
        along = self._seg_along + t * np.hypot(d[:, 0], d[:, 1])
        found: dict[str, tuple[float, str, float]] = {}
        for i in np.argsort(distance, kind="stable"):
            if found and distance[i] > radius:
                break
            edge_id = self._edge_ids[self._seg_edge[i]]
            if edge_id not in found:
                found[edge_id] = (float(distance[i]), edge_id, float(along[i]))
        return list(found.values())

    def lane_towards(self, edge_id: str, onto: str) -> np.ndarray:
        """The centre line (cells) of the edge's lane that leads onto edge ``onto``, the one
        nearest its middle lane if several do; the middle lane's if none does."""
        return self._lanes_towards.get((edge_id, onto), self.edges[edge_id].points)

    def runs_with(self, edge_id: str, x: float, y: float, heading_degrees: float) -> bool:
        """Whether the edge's centre line, at its point nearest ``(x, y)``, runs within 90
        degrees of ``heading_degrees``."""
        _, d, distance = self._project_onto_segments(x, y, self._edge_segments[edge_id])
        return bool(_forward(d, heading_degrees)[distance.argmin()])

    def nearest_edge_along(self, x: float, y: float, heading_degrees: float,
                           radius: float) -> str:
        """The nearest edge within ``radius`` cells of ``(x, y)`` whose centre line there runs
        within 90 degrees of ``heading_degrees``; '' if none does."""
        _, d, distance = self._project_onto_segments(x, y, slice(None))
        distance[~_forward(d, heading_degrees)] = math.inf
        nearest = int(distance.argmin())
        return self._edge_ids[self._seg_edge[nearest]] if distance[nearest] <= radius else ""

    def _project_onto_segments(self, x: float, y: float, segments: slice):
        """``(t, d, distance)`` of the centre lines' ``segments``: where along each (0 to 1) its
        point nearest ``(x, y)`` lies, each segment's vector, and the distance to that point."""
        a, d = self._seg_a[segments], self._seg_b[segments] - self._seg_a[segments]
        t = np.clip(((np.array((x, y)) - a) * d).sum(1) / np.maximum((d * d).sum(1), 1e-12), 0, 1)
        nearest = a + t[:, None] * d
        return t, d, np.hypot(nearest[:, 0] - x, nearest[:, 1] - y)

    def pose_on_edge(self, edge_id: str, along: float) -> tuple[float, float, float]:
        """``(x, y, heading in degrees)`` at ``along`` cells down the edge's centre line."""
        path = self.edges[edge_id]
        i = int(np.clip(np.searchsorted(path.along, along, side="right") - 1, 0,
                        len(path.points) - 2))
        (x0, y0), (x1, y1) = path.points[i], path.points[i + 1]
        span = max(path.along[i + 1] - path.along[i], 1e-12)
        t = min(max((along - path.along[i]) / span, 0.0), 1.0)
        heading = math.degrees(math.atan2(y1 - y0, x1 - x0)) % 360.0
        return float(x0 + t * (x1 - x0)), float(y0 + t * (y1 - y0)), heading

    def random_pose(self, rng: np.random.Generator) -> tuple[float, float, float]:
        """A pose on a random edge's centre line, uniform over the road length, along the lane."""
        lengths = np.array([self.edges[e].along[-1] for e in self._edge_ids])
        edge_id = self._edge_ids[rng.choice(len(lengths), p=lengths / lengths.sum())]
        return self.pose_on_edge(edge_id, float(rng.uniform(0.0, self.edges[edge_id].along[-1])))

    def far_apart(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """Goals A and B (metres) for a network that names none: as on the sand map, the road
        points nearest the top-left and bottom-right corners of the network; if the points
        nearest the bottom-left and top-right corners lie farther apart, those (A the left one).

        Only a pair that the roads join both ways counts (the car shuttles A, B, A, ...): if
        neither pair is, the same corners of the largest part of the network in which every
        road leads back to every other (its largest strongly connected set of edges) give the
        pair. A network with no such part (one-way roads only, no way back) is a SumoError."""
        owners = np.concatenate([np.full(len(path.points), i)
                                 for i, path in enumerate(self.edges.values())])
        points = np.concatenate([path.points for path in self.edges.values()])
        picked = self._corner_pair(points, owners)
        if picked is None:
            largest = max(self.round_trip_sets, key=len, default=set())
            if not largest:
                raise SumoError(
                    "goals A and B cannot be picked: no two points of the network's roads are "
                    "joined by road both ways (its roads are one-way with no way back); give "
                    "goal_a and goal_b (metres) in a scenario file, on roads that lead to each "
                    "other and back")
            keep = np.isin(owners, sorted(largest))
            picked = self._corner_pair(points[keep], owners[keep])
        a, b = picked
        return self.to_metres(float(a[0]), float(a[1])), self.to_metres(float(b[0]), float(b[1]))

    def _corner_pair(self, points: np.ndarray, owners: np.ndarray):
        """The farther of the two corner pairs of ``points`` (rows of the edges ``owners``)
        whose edges the roads join both ways; None if neither."""
        low, high = points.min(axis=0), points.max(axis=0)
        together = {}
        for i, members in enumerate(self.round_trip_sets):
            together.update(dict.fromkeys(members, i))

        def nearest(corner):
            return int(np.argmin(np.hypot(*(points - corner).T)))

        pairs = [(nearest((low[0], high[1])), nearest((high[0], low[1]))),
                 (nearest(low), nearest(high))]
        joined = [(points[i], points[j]) for i, j in pairs
                  if together.get(owners[i], -1) == together.get(owners[j], -2)]
        if not joined:
            return None
        return max(joined, key=lambda pair: float(np.hypot(*(pair[0] - pair[1]))))

    @functools.cached_property
    def round_trip_sets(self) -> list[set[int]]:
        """The network's strongly connected sets of edges (indices into ``edges``) in which a
        car can drive from every edge to every other and back, by the lanes' connections; sets
        of one edge that does not lead back to itself are left out."""
        ids = {e: i for i, e in enumerate(self.edges)}
        onward = [[ids[t] for t in self._successors[e] if t in ids] for e in self.edges]
        return [members for members in _strongly_connected(onward)
                if len(members) > 1 or next(iter(members)) in onward[next(iter(members))]]


def _strongly_connected(onward: list[list[int]]) -> list[set[int]]:
    """The strongly connected components of the directed graph ``onward`` (node -> successors),
    by Kosaraju's two passes, without recursion (a city's thousands of edges)."""
    n = len(onward)
    backward: list[list[int]] = [[] for _ in range(n)]
    for node, successors in enumerate(onward):
        for successor in successors:
            backward[successor].append(node)
    order, seen = [], [False] * n
    for root in range(n):
        if seen[root]:
            continue
        seen[root] = True
        stack = [(root, iter(onward[root]))]
        while stack:
            node, successors = stack[-1]
            for successor in successors:
                if not seen[successor]:
                    seen[successor] = True
                    stack.append((successor, iter(onward[successor])))
                    break
            else:
                stack.pop()
                order.append(node)
    components, assigned = [], [False] * n
    for root in reversed(order):
        if assigned[root]:
            continue
        assigned[root] = True
        members, stack = {root}, [root]
        while stack:
            for predecessor in backward[stack.pop()]:
                if not assigned[predecessor]:
                    assigned[predecessor] = True
                    members.add(predecessor)
                    stack.append(predecessor)
        components.append(members)
    return components

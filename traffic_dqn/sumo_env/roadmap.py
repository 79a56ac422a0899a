"""A SUMO network's drivable area in world cells: the obstacle raster the sensors read, and the
edges' centre lines that start poses, goals and road routes are measured on.

World cells are the sand map's: ``sand[x, y]`` with ``y`` growing up, 1 = obstacle (off the road).
Cell ``(0, 0)``'s corner lies ``margin_m`` metres below and left of the network's lowest lane or
junction point; one cell is ``cell_size`` metres. The drivable area is every lane that lets
passenger cars through, drawn with its width, plus every junction polygon; it is rasterised once
per network file and cell size (PIL, a few milliseconds) and cached in the process.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from traffic_dqn.grid import ObstacleGrid
from traffic_dqn.sumo_env.scenario import SumoError

#: the largest raster we build (a 5 x 5 km city at 0.25 m/cell would be 400 million cells)
MAX_CELLS = 60_000_000


@dataclass(frozen=True)
class EdgePath:
    """An edge's middle lane (the one a car keeps to), as a polyline in cells."""

    edge_id: str
    points: np.ndarray  # (k, 2)
    along: np.ndarray  # (k,) distance from the first point, in cells
    metres: float  # the edge's length as SUMO states it
    ends: tuple[str, str]  # the junctions it leaves and enters


def load_roadmap(path: Path, cell_size: float, margin_m: float) -> RoadMap:
    """The :class:`RoadMap` of the network file, cached while the file is unchanged."""
    stat = path.stat()
    return _load_cached(str(path), stat.st_mtime_ns, stat.st_size, cell_size, margin_m)


@functools.lru_cache(maxsize=4)
def _load_cached(path: str, mtime_ns: int, size: int, cell_size: float, margin_m: float):
    return RoadMap(Path(path), cell_size, margin_m)


class RoadMap:
    """The raster and centre lines of one network at one cell size (see the module docstring)."""

    def __init__(self, path: Path, cell_size: float, margin_m: float) -> None:
        import sumolib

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
        self.road = self._rasterise(lanes, junctions)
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
        for edge in net.getEdges(withInternal=False):
            usable = [lane for lane in edge.getLanes() if lane.allows("passenger")]
            if not usable:
                continue
            middle = usable[(len(usable) - 1) // 2]
            points = np.array([self.to_cells(x, y) for x, y, *_ in middle.getShape()])
            steps = np.hypot(*np.diff(points, axis=0).T)
            along = np.concatenate(([0.0], np.cumsum(steps)))
            ends = (edge.getFromNode().getID(), edge.getToNode().getID())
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
        self._seg_a = np.concatenate([self.edges[e].points[:-1] for e in ids])
        self._seg_b = np.concatenate([self.edges[e].points[1:] for e in ids])
        self._seg_along = np.concatenate([self.edges[e].along[:-1] for e in ids])

    def nearest_on_edges(self, x: float, y: float, radius: float) -> list[tuple[float, str, float]]:
        """``(distance, edge id, distance along its centre line)`` of the nearest point of each
        edge within ``radius`` cells of ``(x, y)``, nearest first; the nearest edge if none is."""
        a, d = self._seg_a, self._seg_b - self._seg_a
        t = np.clip(((np.array((x, y)) - a) * d).sum(1) / np.maximum((d * d).sum(1), 1e-12), 0, 1)
        nearest = a + t[:, None] * d
        distance = np.hypot(nearest[:, 0] - x, nearest[:, 1] - y)
        along = self._seg_along + t * np.hypot(d[:, 0], d[:, 1])
        found: dict[str, tuple[float, str, float]] = {}
        for i in np.argsort(distance, kind="stable"):
            if found and distance[i] > radius:
                break
            edge_id = self._edge_ids[self._seg_edge[i]]
            if edge_id not in found:
                found[edge_id] = (float(distance[i]), edge_id, float(along[i]))
        return list(found.values())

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
        nearest the bottom-left and top-right corners lie farther apart, those (A the left one)."""
        points = np.concatenate([path.points for path in self.edges.values()])
        low, high = points.min(axis=0), points.max(axis=0)

        def nearest(corner):
            return points[np.argmin(np.hypot(*(points - corner).T))]

        pairs = [(nearest((low[0], high[1])), nearest((high[0], low[1]))),
                 (nearest(low), nearest(high))]
        a, b = max(pairs, key=lambda pair: float(np.hypot(*(pair[0] - pair[1]))))
        return self.to_metres(float(a[0]), float(a[1])), self.to_metres(float(b[0]), float(b[1]))

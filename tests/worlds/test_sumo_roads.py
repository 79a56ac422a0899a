"""The road a user's network becomes: its raster (no seams between lanes that touch, with
``road_raster = "lanes"``) and the goals picked on it (reachable both ways by road)."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sumolib

from traffic_dqn.sumo_env.roadmap import RoadMap
from traffic_dqn.sumo_env.scenario import networks_dir


def build_network(folder: Path, nodes: str, edges: str, *options: str) -> Path:
    """A network built by netconvert (the eclipse-sumo wheel's) from plain node and edge XML."""
    (folder / "net.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / "net.edg.xml").write_text(f"<edges>{edges}</edges>")
    out = folder / "net.net.xml"
    subprocess.run([Path(sys.executable).parent / "netconvert", "-n", folder / "net.nod.xml",
                    "-e", folder / "net.edg.xml", "-o", out, *options],
                   check=True, capture_output=True)
    return out


def midway_off_road(path: Path, raster: str) -> tuple[float, int]:
    """The share of points midway between adjacent lanes (on each lane's left side, about every
    0.5 m, normal and junction lanes alike) that the raster has off the road, and how many."""
    roadmap = RoadMap(path, 0.25, 20.0, raster)
    net = sumolib.net.readNet(str(path), withInternal=True)
    off = count = 0
    for edge in net.getEdges(withInternal=True):
        lanes = [lane for lane in edge.getLanes() if lane.allows("passenger")]
        for lane in lanes[:-1]:  # the leftmost lane's left side is the road's edge
            shape = np.array([p[:2] for p in lane.getShape()])
            half = lane.getWidth() / 2
            for a, b in zip(shape[:-1], shape[1:], strict=True):
                length = math.hypot(*(b - a))
                if length == 0:
                    continue
                left = np.array((a[1] - b[1], b[0] - a[0])) / length * half
                # inside the segment: a road's dead end is its end, not a seam
                for t in np.linspace(0.0, 1.0, max(2, int(length / 0.5)) + 2)[1:-1]:
                    count += 1
                    off += roadmap.off_road(*roadmap.to_cells(*(a + t * (b - a) + left)))
    return off / count, count


@pytest.fixture(scope="module")
def slanted(tmp_path_factory):
    """One straight 3-lane road at 31 degrees to the grid of cells, both ways."""
    return build_network(tmp_path_factory.mktemp("slanted"),
                         '<node id="a" x="0" y="0"/><node id="b" x="100" y="60"/>',
                         '<edge id="ab" from="a" to="b" numLanes="3"/>'
                         '<edge id="ba" from="b" to="a" numLanes="3"/>')


def test_slanted_lanes_that_touch_leave_no_seam_with_the_lanes_raster(slanted):
    seams, points = midway_off_road(slanted, "lines")
    assert points > 500 and seams > 0.05  # today's raster: dotted off-road lines
    assert midway_off_road(slanted, "lanes") == (0.0, points)


def test_the_roundabout_ring_has_no_seam_with_the_lanes_raster():
    path = networks_dir() / "roundabout" / "roundabout.net.xml"
    seams, points = midway_off_road(path, "lines")
    assert seams > 0.01
    assert midway_off_road(path, "lanes") == (0.0, points)


def test_the_lanes_raster_is_the_lanes_area(slanted):
    """It closes the seams and adds no road beyond the lanes: its area is the lanes' widths
    times their lengths (to 3 %), and it keeps all but a few of today's road cells."""
    lines, lanes = (RoadMap(slanted, 0.25, 20.0, raster).road for raster in ("lines", "lanes"))
    net = sumolib.net.readNet(str(slanted))
    area = sum(lane.getWidth() * lane.getLength() for edge in net.getEdges()
               for lane in edge.getLanes())
    assert lanes.sum() * 0.25**2 == pytest.approx(area, rel=0.03)
    assert lines.sum() < lanes.sum()  # the seams
    assert (lines & ~lanes).sum() < 0.005 * lines.sum()  # PIL rounds widths up to whole cells


# --- goals picked on one-way roads -------------------------------------------------------------
def _both_ways(env) -> bool:
    """Whether the env's goals are joined by road both ways: from some edge near each goal the
    env's planner finds a road route to the other."""
    def reaches(start, goal):
        return any(env.guide.best_route(edge, goal) is not None
                   for _, edge, _ in env.guide.goal_edges(start))

    return reaches(env.goal_a, env.goal_b) and reaches(env.goal_b, env.goal_a)


def test_picked_goals_are_joined_by_road_both_ways_on_a_one_way_street(tmp_path):
    """A long one-way street west to east crossed by a short two-way one: the corners of the
    network lie at the one-way street's ends, from whose east end no road leads back; the
    goals are picked on the two-way street instead."""
    from traffic_dqn.sumo_env.env import SumoEnv

    path = build_network(
        tmp_path,
        '<node id="w" x="0" y="100"/><node id="c" x="200" y="100"/><node id="e" x="400" '
        'y="100"/><node id="n" x="200" y="160"/><node id="s" x="200" y="40"/>',
        '<edge id="wc" from="w" to="c" numLanes="2"/><edge id="ce" from="c" to="e" '
        'numLanes="2"/><edge id="nc" from="n" to="c"/><edge id="cn" from="c" to="n"/>'
        '<edge id="sc" from="s" to="c"/><edge id="cs" from="c" to="s"/>')
    roadmap = RoadMap(path, 0.25, 20.0)
    owners = {e for members in roadmap.round_trip_sets for e in members}
    assert sorted(list(roadmap.edges)[i] for i in owners) == ["cn", "cs", "nc", "sc"]
    env = SumoEnv(str(path), vehicles=0, warmup_s=0.0)
    try:
        env.reset(seed=0)  # SUMO runs: its router answers
        assert _both_ways(env)
        a, b = (roadmap.to_metres(*goal) for goal in (env.goal_a, env.goal_b))
        # on the north-south street (netconvert moved the network's corner to 0, 0)
        assert abs(a[0] - b[0]) < 10 and abs(a[1] - b[1]) > 100
        assert env.sim.ego_edge("ego") in ("nc", "cn", "sc", "cs")
    finally:
        env.close()


def test_a_network_of_one_way_roads_only_says_why_no_goals_are_picked(tmp_path):
    from traffic_dqn.sumo_env.env import SumoEnv
    from traffic_dqn.sumo_env.scenario import SumoError

    path = build_network(
        tmp_path, '<node id="a" x="0" y="0"/><node id="b" x="100" y="0"/>'
                  '<node id="c" x="200" y="50"/>',
        '<edge id="ab" from="a" to="b"/><edge id="bc" from="b" to="c"/>')
    with pytest.raises(SumoError, match=r"scenario 'net.net.xml': goals A and B cannot be "
                                        r"picked: .* one-way with no way back\); give goal_a"):
        SumoEnv(str(path), vehicles=0, warmup_s=0.0)

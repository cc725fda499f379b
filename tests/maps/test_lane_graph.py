"""Lane graph from a real netconvert network, A* routes and the drivable area."""

import numpy as np
import pytest

from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.maps.sumo_adapter import load_sumo_net


def test_sumo_lane_graph_successors_and_lengths(cross_net):
    g = load_sumo_net(cross_net)
    # Approach from the south: straight (north), left (west), right (east); no U-turn (--no-turnarounds).
    via = g["SC_0"].successors
    assert len(via) == 3 and all(g[v].is_junction for v in via)
    exits = {g[v].successors[0] for v in via}
    assert exits == {"CN_0", "CW_0", "CE_0"}
    # Arms are 100 m between node centres; the junction shortens each lane by its radius (a few metres).
    for lid in ("SC_0", "CN_0", "WC_0"):
        assert 85.0 < g[lid].length < 100.0
        assert g[lid].speed_limit == pytest.approx(13.89)
    # The left turn's internal lane bends by about +90 degrees (counter-clockwise).
    left = next(v for v in via if g[v].successors == ["CW_0"])
    lane = g[left]
    turn = (lane.headings[-1] - lane.headings[0] + np.pi) % (2 * np.pi) - np.pi
    assert turn == pytest.approx(np.pi / 2, abs=0.35)
    assert g["CW_0"].predecessors and left in g["CW_0"].predecessors


def test_route_through_junction_and_shortest(cross_net):
    g = load_sumo_net(cross_net)
    route = g.route("SC_0", "CW_0")
    assert route[0] == "SC_0" and route[-1] == "CW_0" and len(route) == 3 and g[route[1]].is_junction
    line = g.route_centerline(route)
    assert np.all(np.linalg.norm(np.diff(line, axis=0), axis=1) > 0)  # no duplicated joints
    with pytest.raises(UserError, match="no route"):
        g.route("CN_0", "SC_0")  # dead end, no U-turns


def test_astar_finds_shortest_on_hand_graph():
    # Two ways from A to D: A-B-D (10 + 10) and A-C-D (30 + 10); A* must take the short one.
    lanes = [
        Lane("A", [[0, 0], [10, 0]], successors=["B", "C"]),
        Lane("B", [[10, 0], [20, 0]], successors=["D"]),
        Lane("C", [[10, 0], [10, 15], [20, 15], [20, 0]], successors=["D"]),
        Lane("D", [[20, 0], [30, 0]]),
    ]
    g = LaneGraph(lanes)
    assert g.route("A", "D") == ["A", "B", "D"]
    assert g["D"].predecessors == ["B", "C"]


def test_drivable_area_and_nearest_lane():
    g = LaneGraph([Lane("A", [[0, 0], [50, 0]], width=4.0)])
    assert g.on_road(np.array([[10, 1.9], [10, 2.1], [-1, 0], [25, -1.5]])).tolist() == [True, False, False, True]
    m = g.nearest_lane(20.0, 1.0, yaw=0.1)
    assert m.lane_id == "A" and m.s == pytest.approx(20.0) and m.distance == pytest.approx(1.0)
    assert g.lanes_near(20.0, 1.0, yaw=np.pi) == []  # wrong direction
    with pytest.raises(UserError):
        g.nearest_lane(20.0, 30.0)


def test_bad_inputs(tmp_path):
    with pytest.raises(UserError, match="not found"):
        load_sumo_net(tmp_path / "missing.net.xml")
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge id=")
    with pytest.raises(UserError, match="could not read"):
        load_sumo_net(broken)

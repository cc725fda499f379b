"""Routes that change lanes: the on-ramp's acceleration lane ends, so the ego's route steps sideways
onto the main road's right lane, and its centerline moves across smoothly (a quintic smoothstep: zero lateral
slope at both ends, peak slope 15/8 x offset / length)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from riskplan.maps.lane_graph import LANE_CHANGE_LENGTH_M, Lane, LaneGraph, lane_change_centerline
from riskplan.maps.sumo_adapter import load_sumo_net

NET = Path(__file__).resolve().parents[2] / "riskplan" / "scenarios" / "on_ramp" / "on_ramp.net.xml"


def test_the_on_ramp_route_changes_from_the_ending_lane_to_the_main_road():
    graph = load_sumo_net(NET)
    assert graph["B2C_0"].successors == [] and "B2C_1" in graph["B2C_0"].neighbours
    route = graph.route("R2B_0", "C2D_0")
    assert route.index("B2C_1") == route.index("B2C_0") + 1 and graph.is_lane_change("B2C_0", "B2C_1")
    # Where a successor exists the route keeps its lane: no lane change on the main road.
    main = graph.route("A2B_0", "C2D_0")
    assert [lid for lid in main if not lid.startswith(":")] == ["A2B_0", "B2C_1", "C2D_0"]


def test_the_lane_change_centerline_moves_over_smoothly_in_the_middle_of_the_lane():
    left = Lane("e_1", np.array([[0.0, 3.2], [100.0, 3.2]]), width=3.2)
    right = Lane("e_0", np.array([[0.0, 0.0], [100.0, 0.0]]), width=3.2, neighbours=["e_1"])
    graph = LaneGraph([right, left])
    line = graph.route_centerline(["e_0", "e_1"])
    x, y = line[:, 0], line[:, 1]
    begin = (100.0 - LANE_CHANGE_LENGTH_M) / 2.0
    assert np.all(y[x <= begin] == pytest.approx(0.0)) and np.all(y[x >= begin + LANE_CHANGE_LENGTH_M] == pytest.approx(3.2))
    assert np.all(np.diff(y) >= -1e-12)  # never back
    slope = np.diff(y) / np.diff(x)
    assert slope.max() == pytest.approx(15.0 / 8.0 * 3.2 / LANE_CHANGE_LENGTH_M, rel=0.02)
    assert np.interp(50.0, x, y) == pytest.approx(1.6, abs=1e-9)  # half-way at the lane's middle
    assert lane_change_centerline(right, left)[0] == pytest.approx([0.0, 0.0])

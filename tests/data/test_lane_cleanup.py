"""Degenerate lanes (zero length, repeated points) are bypassed without losing connectivity."""

from __future__ import annotations

import numpy as np

from riskplan.data.lane_cleanup import clean_lane_graph
from riskplan.maps.lane_graph import Lane, LaneGraph


def test_zero_length_lanes_are_bypassed_and_repeats_dropped():
    lanes = [
        Lane("a", np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 0.0]]), successors=["z1"]),
        Lane("z1", np.array([[10.0, 0.0], [10.0, 0.0]]), successors=["z2"]),
        Lane("z2", np.array([[10.0, 0.0], [10.01, 0.0]]), successors=["b", "c"]),
        Lane("b", np.array([[10.0, 0.0], [20.0, 0.0]])),
        Lane("c", np.array([[10.0, 0.0], [15.0, 5.0]]), successors=["a"]),
    ]
    graph = LaneGraph(lanes, name="m")
    clean = clean_lane_graph(graph)
    assert set(clean.lanes) == {"a", "b", "c"} and clean.name == "m"
    assert clean.lanes["a"].successors == ["b", "c"] and clean.lanes["c"].successors == ["a"]
    assert clean.lanes["b"].predecessors == ["a"]
    assert clean.lanes["a"].centerline.tolist() == [[0.0, 0.0], [10.0, 0.0]]
    assert clean.drivable_area.equals(graph.drivable_area)
    # A clean graph comes back as it is.
    assert clean_lane_graph(clean) is clean

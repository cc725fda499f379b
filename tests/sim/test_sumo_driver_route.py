"""SUMO's own driver on a goal near the end of a short exit lane: it drives through the goal instead of arriving at
its route's end (SUMO removes a vehicle once its front bumper passes the route's end) before its rear axle gets
there; a planner-driven ego's SUMO route stays the lane route's edges."""

from __future__ import annotations

from pathlib import Path

import libsumo
import numpy as np
import pytest
import yaml

from riskplan.maps.sumo_adapter import load_sumo_net
from riskplan.sim.scenario import load_scenario
from riskplan.sim.sumo_sim import SumoSimulation, lanes_beyond
from tests.conftest import build_net

EXIT_LENGTH = 9.2  # m: the west exit CW1 from the junction's edge (7.2 m from C) to W1 at x = -16.4
GOAL_DISTANCE = 6.0  # m into CW1: the rear axle there puts the front bumper (3.6 m ahead) 0.4 m past CW1's end


def short_exit_scenario(tmp: Path, road_goes_on: bool):
    """A 4-way junction C (100 m arms N, S, E) whose west exit CW1 is 9.2 m long and then either goes on straight
    to W (100 m further, through the priority node W1) or ends at the map's edge (W1 a dead end); the lone ego
    starts 40 m before the stop line on SC at 5 m/s and turns left into CW1."""
    nodes = ('<node id="C" x="0" y="0" type="right_before_left"/>'
             '<node id="N" x="0" y="100" type="dead_end"/><node id="S" x="0" y="-100" type="dead_end"/>'
             '<node id="E" x="100" y="0" type="dead_end"/><node id="W" x="-116.4" y="0" type="dead_end"/>'
             f'<node id="W1" x="-16.4" y="0" type="{"priority" if road_goes_on else "dead_end"}"/>')
    edges = "".join(f'<edge id="{a}C" from="{a}" to="C" numLanes="1" speed="13.89"/>'
                    f'<edge id="C{a}" from="C" to="{a}" numLanes="1" speed="13.89"/>' for a in "NSE")
    edges += '<edge id="CW1" from="C" to="W1" numLanes="1" speed="13.89"/>'
    if road_goes_on:
        edges += '<edge id="W1W" from="W1" to="W" numLanes="1" speed="13.89"/>'
    net = build_net(tmp, nodes, edges, "short_exit")
    scenario = {"net": net.name, "ego": {"lane": "SC_0", "pos": 60.0, "speed": 5.0},
                "goal": {"lane": "CW1_0", "distance": GOAL_DISTANCE}, "time_limit": 15.0}
    (net.parent / "scenario.yaml").write_text(yaml.safe_dump(scenario))
    return load_scenario(net.parent / "scenario.yaml")


@pytest.mark.parametrize("road_goes_on", [True, False])
def test_the_sumo_driver_reaches_a_goal_whose_front_bumper_point_lies_past_the_exit_lane(tmp_path, road_goes_on):
    spec = short_exit_scenario(tmp_path, road_goes_on)
    with SumoSimulation(spec, 0, ego_controller="sumo") as sim:
        assert sim.lane_graph["CW1_0"].length == pytest.approx(EXIT_LENGTH, abs=0.05)
        route = libsumo.vehicle.getRoute("ego")
        while not (result := sim.step(np.zeros(2))).done:
            pass
        assert result.reached_goal and not result.timed_out and result.collision is None
        assert route == (("SC", "CW1", "W1W") if road_goes_on else ("SC", "CW1"))
        # The rear axle is GOAL_DISTANCE m along the (straight, westward) exit, within one step at 10 m/s.
        x, y = sim.ego_state[:2]
        start_x = sim.lane_graph["CW1_0"].centerline[0, 0]
        assert start_x - x == pytest.approx(GOAL_DISTANCE, abs=10.0 * spec.dt + 0.05)
        assert y == pytest.approx(1.6, abs=0.05)  # CW1's lane centre (3.2 m lanes)


def test_a_planner_driven_egos_sumo_route_ends_at_the_goal_lane(tmp_path):
    spec = short_exit_scenario(tmp_path, road_goes_on=True)
    with SumoSimulation(spec, 0, ego_controller="planner"):
        assert libsumo.vehicle.getRoute("ego") == ("SC", "CW1")


def test_lanes_beyond_adds_lanes_straight_on_until_the_length_is_covered(cross_net):
    graph = load_sumo_net(cross_net)
    assert lanes_beyond(graph, "SC_0", 0.0) == []
    assert lanes_beyond(graph, "CN_0", 5.0) == []  # N is a dead end
    straight = lanes_beyond(graph, "SC_0", 5.0)
    assert len(straight) == 1 and graph[straight[0]].is_junction  # the junction lane alone covers 5 m (14.4 m)
    assert graph[straight[0]].successors == ["CN_0"]  # straight on, not a turn
    assert lanes_beyond(graph, "SC_0", 20.0) == [straight[0], "CN_0"]

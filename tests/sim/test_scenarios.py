"""Scenario loading, its user errors, and the junction paths of the built-in nets."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import yaml

from riskplan.errors import UserError
from riskplan.geometry import wrap_angle
from riskplan.maps.sumo_adapter import load_sumo_net
from riskplan.sim.scenario import SCENARIO_ROOT, list_scenarios, load_scenario
from riskplan.sumo.netconvert import build_plain


def test_built_in_scenarios_are_listed_and_load():
    assert list_scenarios() == ["left_turn", "left_turn_dense", "merge", "merge_dense", "on_ramp", "on_ramp_dense",
                                "roundabout", "roundabout_dense", "town01_merge", "town01_merge_dense",
                                "town04_left_turn", "town04_left_turn_dense"]
    for name in list_scenarios():
        spec = load_scenario(name)
        assert spec.name == name and spec.net_path.is_file()
        assert spec.behaviour.p_ignore_leader == 0.5 and spec.behaviour.p_ignore_right_of_way == 1.0
        assert spec.dt == 0.05 and spec.traffic


def test_dense_variants_double_the_traffic_of_their_scenario():
    for name in ("left_turn", "merge", "roundabout", "on_ramp", "town04_left_turn", "town01_merge"):
        base, dense = load_scenario(name), load_scenario(f"{name}_dense")
        assert dense.net_path.resolve() == base.net_path.resolve() and dense.ego == base.ego
        assert sum(g.count for g in dense.traffic) >= 2 * sum(g.count for g in base.traffic)
    fastest = max(g.speed[1] for g in load_scenario("left_turn_dense").traffic if g.name.startswith("oncoming"))
    assert fastest == 14.0


def test_merge_ego_starts_parked_11_m_before_the_junction():
    spec = load_scenario("merge")
    assert spec.ego.speed == 0.0 and spec.ego.pos == -11.0
    assert any(group.aggressive for group in spec.traffic)


@pytest.mark.parametrize("name, turn", [("left_turn", np.pi / 2), ("merge", -np.pi / 2)])
def test_ego_route_turns_through_the_junction(name, turn):
    spec = load_scenario(name)
    graph = load_sumo_net(spec.net_path)
    route = graph.route(spec.ego.lane, spec.goal.lane)
    assert route[0] == spec.ego.lane and route[-1] == spec.goal.lane
    inner = [graph[lid] for lid in route[1:-1]]
    assert inner and all(lane.is_junction for lane in inner)
    # Heading change from the start lane's direction to the goal lane's: +90 deg is a left turn (CCW).
    start, goal = graph[route[0]].centerline, graph[route[-1]].centerline
    h0 = np.arctan2(*(start[-1] - start[0])[::-1])
    h1 = np.arctan2(*(goal[-1] - goal[0])[::-1])
    assert float(wrap_angle(h1 - h0)) == pytest.approx(turn, abs=1e-6)
    # The junction lanes really join the two roads.
    assert np.linalg.norm(inner[0].centerline[0] - start[-1]) < 1e-6
    assert np.linalg.norm(inner[-1].centerline[-1] - goal[0]) < 1e-6


def test_every_traffic_route_is_connected_in_the_net():
    for name in list_scenarios():
        spec = load_scenario(name)
        graph = load_sumo_net(spec.net_path)
        for group in spec.traffic:
            for choice in group.routes:
                graph.route(f"{choice.edges[0]}_0", f"{choice.edges[-1]}_0")  # raises UserError if not


def test_unknown_scenario_names_the_available_ones():
    with pytest.raises(UserError, match=r"^unknown scenario 'x'; available: left_turn, left_turn_dense, merge, merge_dense, on_ramp, "
                       r"on_ramp_dense, roundabout, roundabout_dense, town01_merge, town01_merge_dense, town04_left_turn, "
                       r"town04_left_turn_dense$"):
        load_scenario("x")


def copy_scenario(tmp_path, name="merge"):
    folder = tmp_path / name
    shutil.copytree(SCENARIO_ROOT / name, folder)
    return folder


def test_broken_yaml_is_a_user_error(tmp_path):
    folder = copy_scenario(tmp_path)
    (folder / "scenario.yaml").write_text("ego: {lane: S2C_0\n  pos: [")
    with pytest.raises(UserError, match="not valid YAML"):
        load_scenario(folder / "scenario.yaml")


def test_missing_net_is_a_user_error(tmp_path):
    folder = copy_scenario(tmp_path)
    (folder / "merge.net.xml").unlink()
    with pytest.raises(UserError, match="net file .*merge.net.xml not found.*build_nets"):
        load_scenario(folder)


def test_unknown_key_and_unknown_lane_are_user_errors(tmp_path):
    folder = copy_scenario(tmp_path)
    data = yaml.safe_load((folder / "scenario.yaml").read_text())
    with pytest.raises(UserError, match="time_limitt"):
        load_scenario(folder, overrides={"time_limitt": 3})
    data["goal"]["lane"] = "nowhere_0"
    (folder / "scenario.yaml").write_text(yaml.safe_dump(data))
    with pytest.raises(UserError, match="goal.lane 'nowhere_0' is not a lane"):
        load_scenario(folder)


def test_reversed_range_is_rejected():
    with pytest.raises(UserError, match="low <= high"):
        load_scenario("merge", overrides={"traffic": [{"name": "a", "routes": [{"edges": ["W2C"]}], "speed": [9, 8]}]})


def test_a_new_scenario_is_just_a_folder(tmp_path):
    """Copy the node/edge files, rebuild the net with netconvert, load it from its path: no code involved."""
    folder = copy_scenario(tmp_path)
    (folder / "merge.net.xml").unlink()
    net = build_plain(folder)
    assert net.is_file()
    spec = load_scenario(folder)
    assert spec.net_path == net and spec.name == "merge"
    assert set(load_sumo_net(net).lanes) == set(load_sumo_net(SCENARIO_ROOT / "merge" / "merge.net.xml").lanes)


def test_unconnected_traffic_route_is_a_user_error():
    bad = {"name": "uturn", "routes": [{"edges": ["W2C", "C2W"]}]}  # the net has no turnarounds
    with pytest.raises(UserError, match="'uturn': no connection from W2C to C2W"):
        load_scenario("merge", overrides={"traffic": [bad]})
    with pytest.raises(UserError, match=r"unknown edges \['X2C'\]"):
        load_scenario("merge", overrides={"traffic": [{"name": "x", "routes": [{"edges": ["X2C"]}]}]})


def test_a_platoon_that_can_start_before_its_first_edge_is_a_user_error():
    """count 3, spacing up to 12 m from 10 m along the edge: the last car could be drawn 14 m before the edge's
    start (it used to be put at 0 m, on top of the car ahead, and SUMO inserted it late)."""
    platoon = {"name": "p", "count": 3, "routes": [{"edges": ["E2C", "C2W"]}], "depart_pos": [10.0, 20.0],
               "spacing": [10.0, 12.0]}
    with pytest.raises(UserError, match="group 'p': its last vehicle can start 14.0 m before its first edge"):
        load_scenario("left_turn", {"traffic": [platoon]})
    load_scenario("left_turn", {"traffic": [{**platoon, "depart_pos": [24.0, 30.0]}]})  # 24 - 2 x 12 = 0: fits

"""The scenario builder: approaches and conflict points found from the net, traffic that really meets
the ego (checked in SUMO runs of the written scenario, not with the builder's own arithmetic), one-line errors."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from riskplan.errors import UserError
from riskplan.maps.sumo_adapter import load_sumo_net
from riskplan.sim.builder import (PLATOON_SPACING_M, BuilderOptions, JunctionSummary, ScenarioBuilder,
                                  platoon_spacing, platoon_start, write_scenario)
from riskplan.sim.scenario import load_scenario
from riskplan.sim.sumo_sim import SumoSimulation

ROOT = Path(__file__).resolve().parents[2]


def test_a_left_turn_on_a_hand_made_cross_meets_every_crossing_or_merging_approach(cross_net):
    scenario, conflicts = ScenarioBuilder(cross_net).build("C", "left", approach="SC")
    assert scenario["ego"]["lane"] == "SC_0" and scenario["goal"]["lane"] == "CW_0"
    assert scenario["ego"]["pos"] == pytest.approx(100.0 - 7.2 - 30.0, abs=2.5)  # 30 m before the stop line
    # Turning left from the south into the west arm: oncoming straight traffic (N) and left turners (N -> E) cross
    # it, traffic from the east merges into its exit, traffic from the west crosses it going east or north.
    by_route = {(c.approach, c.exit) for c in conflicts}
    assert {("NC", "CS"), ("EC", "CW"), ("WC", "CE")} <= by_route
    assert all(np.hypot(*c.point) < 12.0 for c in conflicts)  # inside the junction (arms end 7.2 m out)
    assert all(30.0 <= c.ego_distance <= 50.0 for c in conflicts)
    assert {g["name"] for g in scenario["traffic"]} == {"from_NC", "from_EC", "from_WC"}


def _first_passes(spec, seed: int, points: dict[str, tuple[float, float]], ego_controller: str) -> dict[str, float]:
    """Episode time at which each vehicle (ego included) first comes within 3 m of its point (box centre)."""
    reached: dict[str, float] = {}
    with SumoSimulation(spec, seed, ego_controller=ego_controller) as sim:
        for _ in range(int(12.0 / spec.dt)):
            sim.step(np.zeros(2))
            boxes = [sim.ego_box(), *sim.vehicles()]
            for box in boxes:
                point = points.get(box.id) or points.get(box.id.split(".")[0])
                if point is not None and box.id not in reached and np.hypot(box.x - point[0], box.y - point[1]) < 3.0:
                    reached[box.id] = sim.t
    return reached


@pytest.mark.slow
@pytest.mark.parametrize(("source", "junction", "manoeuvre"), [
    ("cross", "C", "left"),
    (ROOT / "data" / "maps" / "carla" / "Town01.xodr", "26", "merge"),
])
def test_built_traffic_reaches_its_conflict_point_when_the_ego_does(cross_net, tmp_path, source, junction, manoeuvre):
    source = cross_net if source == "cross" else source
    path = write_scenario(source, tmp_path / "built", junction, manoeuvre, options=BuilderOptions())
    spec = load_scenario(path)  # every route exists and is connected (load_scenario checks)
    _, conflicts = ScenarioBuilder(spec.net_path).build(junction, manoeuvre)
    first = {}
    for c in sorted(conflicts, key=lambda c: c.ego_distance):
        first.setdefault(f"from_{c.approach}".replace("-", "m"), c.point)
    # The ego alone, driven by SUMO's own driver on its route, gives its arrival at each group's conflict point.
    alone = spec.model_copy(update={"traffic": []})
    alone._folder = spec._folder
    ego_times = {name: _first_passes(alone, 0, {"ego": p}, "sumo").get("ego") for name, p in first.items()}
    met = 0
    for seed in range(4):
        times = _first_passes(spec, seed, first, "sumo")
        for vid, t in times.items():
            group = vid.split(".")[0]
            if group in ego_times and ego_times[group] is not None and -2.5 <= t - ego_times[group] <= 2.0:
                met += 1
    assert met >= 4  # at least one vehicle per seed on average meets the ego's free-flow arrival within seconds


def test_builder_errors_are_user_errors(cross_net, tmp_path):
    builder = ScenarioBuilder(cross_net)
    with pytest.raises(UserError, match="unknown junction 'X'.*C"):
        builder.build("X", "left")
    t_junction = ScenarioBuilder(ROOT / "riskplan" / "scenarios" / "merge" / "merge.net.xml")
    with pytest.raises(UserError, match="no straight manoeuvre from edge 'S2C'"):
        t_junction.build("C", "straight", approach="S2C")  # the minor road of a T-junction only turns
    with pytest.raises(UserError, match="no left manoeuvre from edge 'CS'"):
        builder.build("C", "left", approach="CS")  # an outgoing edge
    bad = tmp_path / "bad.xodr"
    bad.write_text("<OpenDRIVE><road")
    with pytest.raises(UserError, match="netconvert"):
        write_scenario(bad, tmp_path / "out", "1", "left")
    assert not (tmp_path / "out").exists()  # nothing left behind


def test_written_scenario_records_its_source_and_conflicts(cross_net, tmp_path):
    path = write_scenario(cross_net, tmp_path / "cross_left", "C", "left", approach="SC")
    text = path.read_text()
    assert text.startswith("# Built by `riskplan scenario new` from cross.net.xml, junction C, manoeuvre left.")
    assert yaml.safe_load(text)["net"] == "cross_left.net.xml"
    assert (tmp_path / "cross_left" / "cross_left.net.xml").is_file()
    with pytest.raises(UserError, match="exists"):
        write_scenario(cross_net, tmp_path / "cross_left", "C", "left")


def test_junctions_lists_every_junction_with_its_approaches_and_manoeuvres(split_approach_net, slip_road_net):
    # The split arm's nodes W1 and W2 join two roads, the arms end in dead ends: C is the one junction.
    assert ScenarioBuilder(split_approach_net).junctions() == [
        JunctionSummary("C", 0.0, 0.0, ("EC", "NC", "SC", "W2C"), ("left", "right", "straight", "merge"))]
    # At J: from the east the major road turns right (west-bound to north-bound), the minor road goes straight on
    # and so merges into the major one; nothing turns left.
    assert ScenarioBuilder(slip_road_net).junctions() == [
        JunctionSummary("J", 0.0, 0.0, ("EJ", "SJ"), ("right", "straight", "merge"))]


def test_junctions_command_prints_the_table(split_approach_net):
    from typer.testing import CliRunner

    from riskplan.cli import app

    result = CliRunner().invoke(app, ["scenario", "junctions", "--map", str(split_approach_net)])
    assert result.exit_code == 0, result.output
    row = next(line for line in result.output.splitlines() if " C " in line)
    assert row.split("│")[1:-1] == [" C        ", " 0.0   ", " 0.0   ", " EC NC SC W2C ", " left right straight merge "]
    no_junction = CliRunner().invoke(app, ["scenario", "junctions", "--map",
                                           str(ROOT / "riskplan" / "scenarios" / "on_ramp" / "on_ramp.net.xml")])
    assert isinstance(no_junction.exception, UserError) and "no junction" in str(no_junction.exception)


def test_a_minor_road_joining_straight_on_is_a_merge(slip_road_net):
    scenario, conflicts = ScenarioBuilder(slip_road_net).build("J", "merge")
    assert scenario["ego"]["lane"] == "SJ_0" and scenario["goal"]["lane"] == "JN_0"
    assert [(c.approach, c.exit, c.priority) for c in conflicts] == [("EJ", "JN", True)]


@pytest.mark.parametrize(("lengths", "pos", "platoon", "expected"), [
    ([140.0, 15.0, 45.0], 150.0, 0.0, (1, 10.0)),  # a lone vehicle starts where it should
    ([140.0, 15.0, 45.0], 100.0, 28.0, (0, 100.0)),  # the platoon fits behind it on its own edge
    ([140.0, 15.0, 45.0], 150.0, 28.0, (0, 139.0)),  # 15 m cannot hold 28: the end of the edge before
    ([140.0, 15.0, 45.0], 180.0, 28.0, (0, 139.0)),  # 25 m into the 45 m edge: neither that nor the 15 m one
    ([140.0, 15.0, 45.0], 195.0, 28.0, (2, 40.0)),
    ([33.5, 40.0, 57.2], 102.8, 56.0, (2, 56.0)),  # no earlier edge holds 56 m: as far back as it fits ahead
    ([20.0, 25.0], 30.0, 28.0, (None, 0.0)),  # no edge holds 28 m
])
def test_platoon_start_by_hand(lengths, pos, platoon, expected):
    assert platoon_start(lengths, pos, platoon) == expected


@pytest.mark.parametrize("vehicles", [2, 3, 4])
def test_platoons_start_on_an_earlier_edge_when_theirs_is_too_short(split_approach_net, tmp_path, vehicles):
    path = write_scenario(split_approach_net, tmp_path / f"split_{vehicles}", "C", "left", approach="SC",
                          options=BuilderOptions(vehicles_per_approach=vehicles))
    spec = load_scenario(path)  # the project's validator: every platoon member on its group's first edge
    lengths = {lid.rsplit("_", 1)[0]: lane.length for lid, lane in load_sumo_net(spec.net_path).lanes.items()}
    for group in spec.traffic:
        first_edge = group.routes[0].edges[0]
        assert group.count == vehicles
        assert group.depart_pos[0] - (vehicles - 1) * PLATOON_SPACING_M[1] >= 0.0
        assert group.depart_pos[0] <= lengths[first_edge]
    west = next(g for g in spec.traffic if g.name == "from_W2C")
    assert west.routes[0].edges[:3] == ["WW1", "W1W2", "W2C"]  # 28 m and more do not fit on the 15 m edge


@pytest.mark.parametrize(("longest", "count", "expected"), [
    (10.0, 1, PLATOON_SPACING_M),
    (57.2, 3, PLATOON_SPACING_M),  # 2 x 28 = 56 m fit on 56.2 m
    (49.9, 3, (18.0, 24.4)),  # (49.9 - 1.1) / 2 = 24.4 m
    (57.2, 4, (18.0, 18.7)),  # 56.1 / 3 = 18.7 m
    (57.2, 6, None),  # 5 x 18 = 90 m > 56.2 m
])
def test_platoon_spacing_by_hand(longest, count, expected):
    assert platoon_spacing(longest, count) == expected


def test_a_platoon_no_edge_holds_at_the_usual_spacing_drives_closer(cross_net, tmp_path):
    path = write_scenario(cross_net, tmp_path / "five", "C", "left", approach="SC",
                          options=BuilderOptions(vehicles_per_approach=5))
    spec = load_scenario(path)
    lengths = {lid.rsplit("_", 1)[0]: lane.length for lid, lane in load_sumo_net(spec.net_path).lanes.items()}
    for group in spec.traffic:  # 4 x 28 m = 112 m do not fit on the 100 m arms, less the junction
        first_edge = group.routes[0].edges[0]
        assert group.spacing == (18.0, math.floor((lengths[first_edge] - 1.1) / 4 * 100) / 100)
        assert 4 * group.spacing[1] <= group.depart_pos[0] <= lengths[first_edge]


def test_a_platoon_that_fits_nowhere_is_one_line(cross_net, tmp_path):
    # 7 vehicles at least 18 m apart span 108 m; the cross's arms are 100 m, less the junction
    with pytest.raises(UserError, match=r"no edge on it or up to 150 m before it holds a platoon of 7 vehicles "
                                        r"\(every vehicle on its first edge, 18 m apart or more; the longest edge "
                                        r"there is 9\d\.\d m\): use fewer --vehicles") as caught:
        write_scenario(cross_net, tmp_path / "seven", "C", "left", approach="SC",
                       options=BuilderOptions(vehicles_per_approach=7))
    assert "\n" not in str(caught.value)
    assert not (tmp_path / "seven").exists()


def test_junctions_command_draws_every_junction_with_its_id(split_approach_net, tmp_path, monkeypatch):
    import matplotlib.pyplot as plt
    from PIL import Image
    from typer.testing import CliRunner

    from riskplan.cli import app

    figures = []
    close = plt.close
    monkeypatch.setattr(plt, "close", lambda fig: (figures.append(fig), close(fig)))
    out = tmp_path / "maps" / "junctions.png"
    result = CliRunner().invoke(app, ["scenario", "junctions", "--map", str(split_approach_net), "--figure", str(out)])
    assert result.exit_code == 0, result.output
    assert f"wrote {out}" in result.output
    labels = [(t.get_text(), t.xy) for t in figures[0].axes[0].texts]
    assert labels == [("C", (0.0, 0.0))]  # the one junction, at its node (W1, W2 join two roads only)
    x0, x1 = figures[0].axes[0].get_xlim()
    assert x0 == pytest.approx(-210.0, abs=1.0) and x1 == pytest.approx(110.0, abs=1.0)  # arms to x = -200, 100
    width, height = Image.open(out).size
    assert width > 500 and height > 300

"""The scenario builder (issue 12): approaches and conflict points found from the net, traffic that really meets
the ego (checked in SUMO runs of the written scenario, not with the builder's own arithmetic), one-line errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from riskplan.errors import UserError
from riskplan.sim.builder import BuilderOptions, ScenarioBuilder, write_scenario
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

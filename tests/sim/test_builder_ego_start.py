"""The builder's ego start on short approach edges (what CARLA towns imported with netconvert are full of): the
start lies on the approach edge that holds it, and an approach too short for the car is one line. Before, the ego's
front position was measured on the approach's first edge even where it lay past that edge's end, so SUMO put the car
at the end of that edge, at a minor link it could not stop for, and refused to insert it ("unpriorised junction too
close"; Town04's junctions 1008 and 459)."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest
import sumolib

from riskplan.errors import UserError
from riskplan.sim.builder import ScenarioBuilder, write_scenario
from riskplan.sim.scenario import load_scenario
from riskplan.sim.sumo_sim import SumoSimulation
from tests.conftest import build_net

ARMS = {"N": (0, 100), "E": (100, 0), "W": (-100, 0)}


def _edge(eid: str, a: str, b: str, priority: int = 1) -> str:
    return f'<edge id="{eid}" from="{a}" to="{b}" numLanes="1" speed="13.89" priority="{priority}"/>'


def cross_with_south_arm(tmp, south: list[tuple[str, float]], crossing_at: str | None = None):
    """The 4-way junction C (right before left, 100 m arms N, E, W) whose south arm runs through the nodes
    ``south`` (id, y; the first a dead end); ``crossing_at``: that node is where an east-west road of higher
    priority crosses the arm, so that the arm's cars must yield there."""
    nodes = '<node id="C" x="0" y="0" type="right_before_left"/>' + "".join(
        f'<node id="{a}" x="{x}" y="{y}" type="dead_end"/>' for a, (x, y) in ARMS.items())
    edges = "".join(_edge(f"{a}C", a, "C") + _edge(f"C{a}", "C", a) for a in ARMS)
    chain = [*(a for a, _ in south), "C"]
    for (a, y), kind in zip(south, ["dead_end"] + ["priority"] * (len(south) - 1)):
        nodes += f'<node id="{a}" x="0" y="{y}" type="{kind}"/>'
    for a, b in pairwise(chain):
        edges += _edge(f"{a}{b}", a, b) + _edge(f"{b}{a}", b, a)
    if crossing_at is not None:
        y = dict(south)[crossing_at]
        nodes += f'<node id="A" x="-100" y="{y}" type="dead_end"/><node id="B" x="100" y="{y}" type="dead_end"/>'
        edges += "".join(_edge(f"{a}{b}", a, b, 2) for a, b in [("A", crossing_at), (crossing_at, "B"),
                                                                 ("B", crossing_at), (crossing_at, "A")])
    return build_net(tmp, nodes, edges, "south_arm")


def _inserts(spec, controller: str) -> bool:
    try:
        with SumoSimulation(spec, 1000, ego_controller=controller) as sim:
            sim.step(np.zeros(2))
        return True
    except RuntimeError as exc:  # "SUMO did not insert the ego ..."
        assert "did not insert the ego" in str(exc)
        return False


def test_the_ego_starts_on_the_approach_edge_that_holds_its_start(tmp_path):
    """South arm S -> S1 (a minor link: the crossing road has priority) -> C; S1C a little longer than the 30 m
    approach, so the approach takes in SS1 too and the start lies on S1C (as at Town04's junction 1008)."""
    net = cross_with_south_arm(tmp_path, [("S", -56.0), ("S1", -48.0)], crossing_at="S1")
    lengths = {e.getID(): e.getLength() for e in sumolib.net.readNet(str(net)).getEdges()}
    assert 30.0 < lengths["S1C"] < 35.0 and lengths["SS1"] < lengths["SS1"] + lengths["S1C"] - 30.0  # the case
    path = write_scenario(net, tmp_path / "built", "C", "left", approach="S1C")
    spec = load_scenario(path)
    assert spec.ego.lane == "S1C_0"
    assert spec.ego.pos == pytest.approx(lengths["S1C"] - 30.0, abs=0.01)  # 30 m before C's stop line
    assert spec.ego.speed == 6.0
    assert _inserts(spec, "planner") and _inserts(spec, "sumo")


def test_an_approach_too_short_for_the_ego_is_one_line(tmp_path):
    """A 2.8 m south arm with nothing before it (as Town04's junction 459, whose merge approach is 0.4 m)."""
    net = cross_with_south_arm(tmp_path, [("S", -10.0)])
    builder = ScenarioBuilder(net)
    with pytest.raises(UserError, match=r"junction 'C': the ego's approach SC is 2\.8 m long .* too short"):
        builder.build("C", "left", approach="SC")
    assert not (tmp_path / "built").exists()
    with pytest.raises(UserError, match="too short"):
        write_scenario(net, tmp_path / "built", "C", "left", approach="SC")
    assert not (tmp_path / "built").exists()  # nothing left behind
    summary = {j.id: j for j in builder.junctions()}["C"]
    assert "SC" in summary.approaches and summary.manoeuvres  # other approaches still build

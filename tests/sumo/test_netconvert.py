"""One OpenDRIVE import for every user: junction shapes kept, traffic lights switched off, bad maps a
one-line error."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sumolib

from riskplan.errors import UserError
from riskplan.sumo.netconvert import import_opendrive, run_sumo_tool

TOWN01 = Path(__file__).resolve().parents[2] / "data" / "maps" / "carla" / "Town01.xodr"


def _internal_points(net) -> float:
    return float(np.mean([len(lane.getShape()) for e in net.getEdges(withInternal=True)
                          if e.getFunction() == "internal" for lane in e.getLanes()]))  # fmt: skip


def test_town01_imports_without_traffic_lights_and_with_junction_shapes(tmp_path):
    net = sumolib.net.readNet(str(import_opendrive(TOWN01, tmp_path / "t1.net.xml")), withInternal=True)
    types = {n.getType() for n in net.getNodes()}
    assert not any(t.startswith("traffic_light") for t in types) and "priority" in types
    assert not net.getTrafficLights()
    # The plain import (no internal shapes) as the independent reference: its junction lanes are coarse polylines.
    plain = tmp_path / "plain.net.xml"
    run_sumo_tool(["netconvert", "--opendrive-files", str(TOWN01), "--no-warnings", "true", "-o", str(plain)], "plain")
    plain_net = sumolib.net.readNet(str(plain), withInternal=True)
    assert any(n.getType() == "traffic_light" for n in plain_net.getNodes())  # lights are in the map ...
    assert _internal_points(net) > 1.5 * _internal_points(plain_net)  # ... and junction turns are detailed


def test_a_map_that_does_not_convert_is_one_user_error(tmp_path):
    bad = tmp_path / "bad.xodr"
    bad.write_text("<OpenDRIVE><road")
    with pytest.raises(UserError, match="netconvert of .*bad.xodr failed"):
        import_opendrive(bad, tmp_path / "bad.net.xml")
    with pytest.raises(UserError, match="OpenDRIVE map not found"):
        import_opendrive(tmp_path / "missing.xodr", tmp_path / "m.net.xml")

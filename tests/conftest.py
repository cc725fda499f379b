"""Shared test fixtures: small SUMO networks built with netconvert in a temporary folder."""

from __future__ import annotations

from pathlib import Path

import pytest

from riskplan.sumo.netconvert import build_plain


def build_net(tmp: Path, nodes: str, edges: str, name: str = "net") -> Path:
    """Write plain node/edge XML into ``tmp/<name>/`` and run netconvert (the project's flags); the .net.xml path."""
    folder = tmp / name
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / f"{name}.edg.xml").write_text(f"<edges>{edges}</edges>")
    return build_plain(folder)


@pytest.fixture(scope="session")
def cross_net(tmp_path_factory) -> Path:
    """A 4-way junction C at the origin with 100 m arms (one lane each way, 13.89 m/s), no traffic lights."""
    tmp = tmp_path_factory.mktemp("cross")
    nodes = (
        '<node id="C" x="0" y="0" type="right_before_left"/>'
        '<node id="N" x="0" y="100" type="dead_end"/><node id="S" x="0" y="-100" type="dead_end"/>'
        '<node id="E" x="100" y="0" type="dead_end"/><node id="W" x="-100" y="0" type="dead_end"/>'
    )
    edges = "".join(
        f'<edge id="{a}C" from="{a}" to="C" numLanes="1" speed="13.89"/><edge id="C{a}" from="C" to="{a}" numLanes="1" speed="13.89"/>'
        for a in "NSEW"
    )
    return build_net(tmp, nodes, edges, "cross")


@pytest.fixture(scope="session")
def split_approach_net(tmp_path_factory) -> Path:
    """The 4-way junction C with its west arm in three edges: WW1 (140 m), W1W2 (15 m) and W2C (45 m, into C);
    the other arms 100 m; one lane each way, 13.89 m/s."""
    tmp = tmp_path_factory.mktemp("split")
    nodes = (
        '<node id="C" x="0" y="0" type="right_before_left"/>'
        '<node id="N" x="0" y="100" type="dead_end"/><node id="S" x="0" y="-100" type="dead_end"/>'
        '<node id="E" x="100" y="0" type="dead_end"/><node id="W" x="-200" y="0" type="dead_end"/>'
        '<node id="W1" x="-60" y="0" type="priority"/><node id="W2" x="-45" y="0" type="priority"/>'
    )
    edges = "".join(
        f'<edge id="{a}C" from="{a}" to="C" numLanes="1" speed="13.89"/><edge id="C{a}" from="C" to="{a}" numLanes="1" speed="13.89"/>'
        for a in "NSE"
    ) + "".join(
        f'<edge id="{a}" from="{f}" to="{t}" numLanes="1" speed="13.89"/>'
        for a, f, t in [("WW1", "W", "W1"), ("W1W2", "W1", "W2"), ("W2C", "W2", "C"), ("CW", "C", "W")]
    )
    return build_net(tmp, nodes, edges, "split")


@pytest.fixture(scope="session")
def slip_road_net(tmp_path_factory) -> Path:
    """A minor road SJ (priority 1) joining straight into the major road, which comes from the east (EJ) and
    turns north at J (JN), both priority 3; one-way, one lane, 100 m each, 13.89 m/s."""
    tmp = tmp_path_factory.mktemp("slip")
    nodes = (
        '<node id="J" x="0" y="0" type="priority"/><node id="S" x="0" y="-100" type="dead_end"/>'
        '<node id="E" x="100" y="0" type="dead_end"/><node id="N" x="0" y="100" type="dead_end"/>'
    )
    edges = (
        '<edge id="SJ" from="S" to="J" numLanes="1" speed="13.89" priority="1"/>'
        '<edge id="EJ" from="E" to="J" numLanes="1" speed="13.89" priority="3"/>'
        '<edge id="JN" from="J" to="N" numLanes="1" speed="13.89" priority="3"/>'
    )
    return build_net(tmp, nodes, edges, "slip")

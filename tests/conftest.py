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

"""Shared test fixtures: small SUMO networks built with netconvert in a temporary folder."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

BIN = Path(sys.executable).parent


def netconvert_bin() -> str:
    exe = BIN / "netconvert"
    return str(exe) if exe.exists() else (shutil.which("netconvert") or "netconvert")


def build_net(tmp: Path, nodes: str, edges: str, name: str = "net") -> Path:
    """Write plain node/edge XML and run netconvert; returns the .net.xml path."""
    nod, edg, net = tmp / f"{name}.nod.xml", tmp / f"{name}.edg.xml", tmp / f"{name}.net.xml"
    nod.write_text(f"<nodes>{nodes}</nodes>")
    edg.write_text(f"<edges>{edges}</edges>")
    subprocess.run(
        [netconvert_bin(), "--node-files", str(nod), "--edge-files", str(edg), "--no-turnarounds", "true",
         "--offset.disable-normalization", "true", "-o", str(net)],
        check=True, capture_output=True,
    )
    return net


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

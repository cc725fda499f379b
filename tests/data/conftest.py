"""Fixtures for the data tests: tiny netgenerate networks built in a temporary folder."""

from __future__ import annotations

from pathlib import Path

import pytest

from riskplan.data.sumo_traffic import NetworkSpec, build_network


@pytest.fixture(scope="session")
def tiny_grid(tmp_path_factory) -> Path:
    """A 2x2-junction grid with 60 m streets, 1 lane, priority junctions (netgenerate)."""
    spec = NetworkSpec(name="tiny", kind="grid", size=2, length=60.0, lanes=1)
    return build_network(spec, tmp_path_factory.mktemp("nets"))

"""The dataset config's CARLA towns are in the repository (a fresh clone can run the README's data command), with
their licence beside them, and netconvert turns one into a SUMO network with junctions and connected lanes."""

from __future__ import annotations

from pathlib import Path

import sumolib

from riskplan.config import load_config
from riskplan.data.sumo_traffic import NetworkSpec, SumoDatasetConfig, build_network

ROOT = Path(__file__).resolve().parents[2]


def test_every_opendrive_map_of_the_dataset_config_is_in_the_repository():
    config = load_config(SumoDatasetConfig, ROOT / "configs" / "data_sumo.yaml")
    maps = [Path(n.path) for n in config.networks if n.kind == "opendrive"]
    assert len(maps) == 4
    for path in maps:
        assert not path.is_absolute() and ".." not in path.parts  # inside the checkout, relative to its root
        assert (ROOT / path).is_file()
    assert "CC-BY" in (ROOT / "data" / "maps" / "carla" / "README.md").read_text()


def test_town02_converts_to_a_connected_sumo_network(tmp_path):
    spec = NetworkSpec(name="Town02", kind="opendrive", path=str(ROOT / "data" / "maps" / "carla" / "Town02.xodr"))
    net = sumolib.net.readNet(str(build_network(spec, tmp_path)))
    edges = [e for e in net.getEdges() if e.getFunction() != "internal"]
    junctions = [n for n in net.getNodes() if len(n.getIncoming()) >= 3]
    # Town02: a small town of T- and X-junctions, two-way roads (independent of our code: sumolib's reading).
    assert len(edges) > 20 and len(junctions) >= 8
    assert sum(bool(e.getOutgoing()) for e in edges) / len(edges) > 0.9  # almost every lane leads on

"""``riskplan data`` command line: a real SUMO build end to end (splits by network), info, one-line user errors."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from typer.testing import CliRunner

from riskplan.data.cache import load_lane_graph, load_samples, read_manifest
from riskplan.cli.data import data_app
from riskplan.errors import UserError

TINY = """
samples: {stride: 2.0}
traffic: {warmup_s: 10, slice_s: 14, slices: 2, depart_rate_per_km: 0.6}
networks:
  - {name: g-train, kind: grid, size: 2, length: 70}
  - {name: g-val, kind: grid, size: 2, length: 60, junction_type: right_before_left}
  - {name: s-test, kind: spider, size: 3, circles: 1, length: 60}
val_networks: [g-val]
test_networks: [s-test]
"""


@pytest.mark.slow
def test_sumo_build_splits_by_network_and_info(tmp_path):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(TINY)
    out = tmp_path / "cache"
    args = ["build", "--source", "sumo", "--out", str(out), "--config", str(cfg), "--seed", "3", "--quiet"]
    res = CliRunner().invoke(data_app, args)
    assert res.exit_code == 0, res.output
    manifest = read_manifest(out)
    assert manifest["status"] == "complete" and manifest["seed"] == 3
    splits = manifest["splits"]
    assert {k: v["map_ids"] for k, v in splits.items()} == {"train": ["g-train"], "val": ["g-val"], "test": ["s-test"]}
    seen_scenes: dict[str, str] = {}
    for split in ("train", "val", "test"):
        samples = load_samples(out, split)
        assert len(samples) == splits[split]["samples"] > 0
        assert {s.map_id for s in samples} == set(splits[split]["map_ids"])
        for s in samples:
            assert seen_scenes.setdefault(s.scene_id, split) == split
            assert s.scene_id in splits[split]["scene_ids"]
            assert s.future_valid.shape == (12,) and s.history.shape == (5, 6)
        # Every sample's current world position lies on its stored map's drivable area.
        graph = load_lane_graph(out, splits[split]["map_ids"][0])
        assert graph.on_road(np.array([s.origin[:2] for s in samples])).mean() > 0.95
    # Rerun resumes (nothing left to do) and info summarises.
    assert CliRunner().invoke(data_app, args).exit_code == 0
    info = CliRunner().invoke(data_app, ["info", str(out)])
    assert info.exit_code == 0 and "val" in info.output and "s-test" in info.output


@pytest.mark.parametrize(
    "args, message",
    [
        (["build", "--source", "moon", "--out", "{tmp}/x"], "unknown data source 'moon'"),
        (["build", "--source", "scenarionet", "--out", "{tmp}/x"], "needs --input"),
        (["build", "--source", "scenarionet", "--out", "{tmp}/x", "--input", "{tmp}/none"], "input folder not found"),
        (["build", "--source", "scenarionet", "--out", "{tmp}/x", "--input", "{tmp}"], "no scenario .pkl files"),
        (["build", "--source", "sumo", "--out", "{tmp}/x", "--config", "{tmp}/bad.yaml"], "not valid YAML"),
        (["build", "--source", "sumo", "--out", "{tmp}/x", "--config", "{tmp}/extra.yaml"], "key 'colour'"),
        (["info", "{tmp}"], "not a dataset cache"),
    ],
)
def test_user_errors_are_one_line(tmp_path, args, message):
    (tmp_path / "bad.yaml").write_text("networks: [unclosed\n")
    (tmp_path / "extra.yaml").write_text("colour: red\n")
    res = CliRunner().invoke(data_app, [a.format(tmp=tmp_path) for a in args])
    assert isinstance(res.exception, UserError), res.output
    assert message in str(res.exception) and "\n" not in str(res.exception)


def test_cli_main_prints_one_line_and_exits_2(tmp_path, monkeypatch, capsys):
    from riskplan.cli import main

    monkeypatch.setattr(sys, "argv", ["riskplan", "data", "info", str(tmp_path)])
    with pytest.raises(SystemExit) as exit_info:
        main()
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert "not a dataset cache" in err and len(err.splitlines()) == 1

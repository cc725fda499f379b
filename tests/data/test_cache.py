"""Dataset cache: shards and lane graphs round-trip, builds resume, splits stay apart, loading runs no code."""

from __future__ import annotations

import json

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon

from riskplan.config import load_config
from riskplan.data.build import BuildJob, DatasetConfig, JobOutput, write_cache
from riskplan.data.cache import (
    load_lane_graph,
    load_samples,
    read_manifest,
    read_shard,
    write_lane_graph,
    write_shard,
)
from riskplan.data.sample import Sample
from riskplan.errors import UserError
from riskplan.maps.lane_graph import Lane, LaneGraph


def make_sample(rng: np.random.Generator, scene: str, agent: str, map_id: str = "m") -> Sample:
    """A sample with random arrays and a random number of neighbours and paths (0 allowed)."""
    nn, npaths = int(rng.integers(0, 4)), int(rng.integers(0, 5))
    return Sample(
        scene_id=scene, agent_id=agent, t0=float(rng.uniform(0, 20)), source="test", map_id=map_id,
        origin=rng.normal(size=3) * 1000.0, history=rng.normal(size=(5, 6)),
        neighbours=rng.normal(size=(nn, 5, 6)), neighbour_valid=rng.random((nn, 5)) > 0.3,
        paths=rng.normal(size=(npaths, 20, 3)), path_lengths=rng.uniform(0, 80, npaths),
        future=rng.normal(size=(12, 3)), future_valid=rng.random(12) > 0.2, gt_path=int(rng.integers(-1, 3)),
        meta={"neighbour_distances": rng.uniform(0, 30, nn), "note": "x", "k": 3},
    )


def assert_same(loaded: Sample, original: Sample) -> None:
    """Equal field by field; float arrays other than the world origin are stored as float32."""
    for name, value in vars(original).items():
        got = getattr(loaded, name)
        if isinstance(value, np.ndarray):
            want = value if name == "origin" or value.dtype != np.float64 else value.astype(np.float32)
            assert got.dtype == want.dtype and got.shape == want.shape, name
            assert np.array_equal(got, want), name
        elif name == "meta":
            assert got.keys() == value.keys()
            for k, v in value.items():
                assert np.array_equal(got[k], v) if isinstance(v, np.ndarray) else got[k] == v
        else:
            assert got == value, name


def test_shard_round_trip(tmp_path):
    rng = np.random.default_rng(0)
    samples = [make_sample(rng, f"s{i // 3}", f"a{i}") for i in range(11)]
    write_shard(tmp_path / "x.npz", samples)
    loaded = read_shard(tmp_path / "x.npz")
    assert len(loaded) == len(samples)
    for got, want in zip(loaded, samples):
        assert_same(got, want)
    assert not list(tmp_path.glob("*.tmp*"))


def test_lane_graph_round_trip(tmp_path):
    lanes = [
        Lane("a", np.array([[0.0, 0.0], [10.0, 0.0]]), width=3.2, speed_limit=10.0, successors=["b", "c"]),
        Lane("b", np.array([[10.0, 0.0], [20.0, 0.0], [25.0, 1.0]]), is_junction=True),
        Lane("c", np.array([[10.0, 0.0], [15.0, 5.0]]), successors=[]),
    ]
    area = Polygon([(-1, -3), (26, -3), (26, 6), (-1, 6)])
    graph = LaneGraph(lanes, drivable_area=area, name="m/1")
    write_lane_graph(tmp_path, "m/1", graph)
    back = load_lane_graph(tmp_path, "m/1")
    assert back.name == "m/1" and list(back.lanes) == ["a", "b", "c"]
    for lid, lane in graph.lanes.items():
        got = back.lanes[lid]
        assert np.array_equal(got.centerline, lane.centerline)
        assert (got.width, got.speed_limit, got.successors, got.is_junction) == (
            lane.width, lane.speed_limit, lane.successors, lane.is_junction)
        assert got.predecessors == lane.predecessors
    assert shapely.equals(back.drivable_area, area)
    with pytest.raises(UserError, match="no map"):
        load_lane_graph(tmp_path, "other")


def _graph(name: str) -> LaneGraph:
    return LaneGraph([Lane("l", np.array([[0.0, 0.0], [5.0, 0.0]]))], name=name)


def _job(job_id: str, split: str, scenes: list[str], samples: list[Sample], calls: list[str]) -> BuildJob:
    def run(_cfg) -> JobOutput:
        calls.append(job_id)
        return JobOutput(samples, {s.map_id: _graph(s.map_id) for s in samples}, scenes)

    return BuildJob(job_id, split, run)


def _jobs(calls):
    rng = np.random.default_rng(1)
    by_job = {
        "n1": ("train", [make_sample(rng, "n1/t0", str(i), "n1") for i in range(4)]),
        "n2": ("train", [make_sample(rng, "n2/t0", str(i), "n2") for i in range(3)]),
        "n3": ("test", [make_sample(rng, "n3/t0", str(i), "n3") for i in range(2)]),
    }
    jobs = [_job(j, split, [f"{j}/t0"], s, calls) for j, (split, s) in by_job.items()]
    return jobs, by_job


def test_write_cache_round_trip_manifest_and_resume(tmp_path):
    calls: list[str] = []
    jobs, by_job = _jobs(calls)
    cfg = DatasetConfig()
    manifest = write_cache(tmp_path, "fake", cfg, 7, jobs, progress=False)
    assert calls == ["n1", "n2", "n3"]
    assert manifest["status"] == "complete" and manifest["seed"] == 7 and manifest["source"] == "fake"
    assert manifest["splits"]["train"]["samples"] == 7 and manifest["splits"]["test"]["samples"] == 2
    assert manifest["splits"]["test"]["scene_ids"] == ["n3/t0"] and manifest["maps_in_several_splits"] == []
    assert read_manifest(tmp_path) == json.loads((tmp_path / "manifest.json").read_text())
    train = load_samples(tmp_path, "train")
    for got, want in zip(train, by_job["n1"][1] + by_job["n2"][1]):
        assert_same(got, want)
    assert load_lane_graph(tmp_path, "n3").name == "n3"
    # A rerun skips finished jobs; a job whose record is gone runs again.
    (tmp_path / "jobs" / "n2.json").unlink()
    write_cache(tmp_path, "fake", cfg, 7, jobs, progress=False)
    assert calls == ["n1", "n2", "n3", "n2"]
    # Another seed or config on the same folder is refused.
    with pytest.raises(UserError, match="another seed"):
        write_cache(tmp_path, "fake", cfg, 8, jobs, progress=False)
    with pytest.raises(UserError, match="no split 'val'"):
        load_samples(tmp_path, "val")


def test_loading_never_unpickles(tmp_path):
    """A shard holding a pickled object array is rejected, not executed."""
    write_shard(tmp_path / "ok.npz", [make_sample(np.random.default_rng(2), "s", "a")])
    data = dict(np.load(tmp_path / "ok.npz"))
    data["meta"] = np.array([object()], dtype=object)
    np.savez_compressed(tmp_path / "bad.npz", **data)
    with pytest.raises(UserError, match="unreadable"):
        read_shard(tmp_path / "bad.npz")


def test_not_a_cache_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match="not a dataset cache"):
        load_samples(tmp_path, "train")
    (tmp_path / "manifest.json").write_text("{broken")
    with pytest.raises(UserError, match="not valid JSON"):
        read_manifest(tmp_path)


def test_sumo_config_rejects_overlapping_or_unknown_splits(tmp_path):
    from riskplan.data.sumo_traffic import SumoDatasetConfig

    nets = [{"name": "a"}, {"name": "b"}]
    with pytest.raises(UserError, match="both val_networks and test_networks"):
        load_config(SumoDatasetConfig, overrides={"networks": nets, "val_networks": ["a"], "test_networks": ["a"]})
    with pytest.raises(UserError, match="unknown networks"):
        load_config(SumoDatasetConfig, overrides={"networks": nets, "test_networks": ["zz"]})
    bad = tmp_path / "bad.yaml"
    bad.write_text("networks: [{name: a, kind: moon}]\n")
    with pytest.raises(UserError, match="networks.0.kind"):
        load_config(SumoDatasetConfig, bad)

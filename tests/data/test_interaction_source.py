"""INTERACTION source on a Lanelet2 map and track files the test writes: lanes, successors, lane changes, right of
way, heading-aware lane matching, window counts and times at both protocols, splits by recording, bad inputs."""

from __future__ import annotations

import gzip
import json
import math
from pathlib import Path

import numpy as np
import pytest

from riskplan.config import build_config, load_config
from riskplan.data.build import write_cache
from riskplan.data.sources import get_source
from riskplan.data.interaction import (
    InteractionDatasetConfig,
    lane_of_point,
    load_recording,
    read_validation_list,
)
from riskplan.data.windows import SampleConfig, samples_from_recording
from riskplan.errors import UserError
from riskplan.maps.lanelet2_adapter import load_lanelet2_map

X0 = Y0 = 1000.0  # the map sits about 1 km from the projection origin, as INTERACTION's maps do
HALF = 1.75  # half lane width (m)
LOC = "DR_TEST_Road"
REPO = Path(__file__).resolve().parents[2]


def _latlon(x: float, y: float) -> tuple[float, float]:
    """lat/lon of a point given in the projected frame (UTM zone 31 from lat = lon = 0)."""
    import lanelet2

    gps = lanelet2.projection.UtmProjector(lanelet2.io.Origin(0.0, 0.0)).reverse(
        lanelet2.core.BasicPoint3d(x, y, 0.0))
    return gps.lat, gps.lon


def map_xml() -> str:
    """Eastbound lanelets 101 (x 0..150 m) -> 102 (150..300) with 103 on 101's left behind a dashed line (a lane
    change), westbound 104 over 102's area (300..150, opposite direction), a crosswalk 105 (not for vehicles), and
    a right-of-way element: 104 yields to 101. Coordinates relative to (X0, Y0)."""
    nodes = {1: (0, -HALF), 2: (150, -HALF), 3: (300, -HALF), 4: (0, HALF), 5: (150, HALF), 6: (300, HALF),
             7: (0, 3 * HALF), 8: (150, 3 * HALF), 11: (300, -HALF), 12: (150, -HALF), 13: (300, HALF),
             14: (150, HALF), 21: (400, -HALF), 22: (400, HALF), 23: (404, -HALF), 24: (404, HALF)}
    ways = {1001: ([1, 2], "solid"), 1002: ([2, 3], "solid"), 1003: ([4, 5], "dashed"), 1004: ([5, 6], "solid"),
            1005: ([7, 8], "solid"), 1006: ([11, 12], "solid"), 1007: ([13, 14], "solid"),
            1008: ([21, 22], "solid"), 1009: ([23, 24], "solid")}
    lanelets = {101: (1003, 1001, "road"), 102: (1004, 1002, "road"), 103: (1005, 1003, "road"),
                104: (1006, 1007, "road"), 105: (1008, 1009, "crosswalk")}
    out = ['<?xml version="1.0"?>', '<osm version="0.6" generator="test">']
    for nid, (x, y) in nodes.items():
        lat, lon = _latlon(X0 + x, Y0 + y)
        out.append(f'  <node id="{nid}" visible="true" version="1" lat="{lat:.12f}" lon="{lon:.12f}" />')
    for wid, (refs, subtype) in ways.items():
        out.append(f'  <way id="{wid}" visible="true" version="1">')
        out += [f'    <nd ref="{r}" />' for r in refs]
        out += [f'    <tag k="subtype" v="{subtype}" />', '    <tag k="type" v="line_thin" />', "  </way>"]
    for lid, (left, right, subtype) in lanelets.items():
        out += [f'  <relation id="{lid}" visible="true" version="1">',
                f'    <member type="way" ref="{left}" role="left" />',
                f'    <member type="way" ref="{right}" role="right" />']
        if lid == 104:
            out.append('    <member type="relation" ref="201" role="regulatory_element" />')
        out += [f'    <tag k="subtype" v="{subtype}" />', '    <tag k="type" v="lanelet" />',
                '    <tag k="location" v="urban" />', '    <tag k="one_way" v="yes" />', "  </relation>"]
    out += ['  <relation id="201" visible="true" version="1">',
            '    <member type="way" ref="1007" role="ref_line" />',
            '    <member type="relation" ref="101" role="right_of_way" />',
            '    <member type="relation" ref="104" role="yield" />',
            '    <tag k="subtype" v="right_of_way" />', '    <tag k="type" v="regulatory_element" />', "  </relation>",
            "</osm>"]
    return "\n".join(out) + "\n"


VEHICLE_HEADER = "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width"
PEDESTRIAN_HEADER = "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy"


def _car(tid: int, frames: range, x_start: float, vx: float, dx: float = 0.0) -> list[str]:
    """A car driving along y = 0 at ``vx`` m/s from ``x_start`` (relative to X0) at its first frame."""
    psi = 0.0 if vx >= 0 else math.pi
    return [f"{tid},{f},{f * 100},car,{X0 + dx + x_start + vx * (f - frames[0]) * 0.1:.3f},{Y0:.3f},{vx},0.0,"
            f"{psi:.4f},4.5,1.8" for f in frames]


def write_recording(folder: Path, number: str, gz: bool = True, dx: float = 0.0) -> None:
    """Car 1 eastbound on 101 over frames 1..101 (x 10 -> 110 m at 10 m/s), car 2 westbound over 102/104 over
    frames 16..131 (x 290 -> 198 m at 8 m/s), pedestrian P1 walking east beside the road over frames 1..131."""
    folder.mkdir(parents=True, exist_ok=True)
    rows = [VEHICLE_HEADER, *_car(1, range(1, 102), 10.0, 10.0, dx), *_car(2, range(16, 132), 290.0, -8.0, dx)]
    text = "\n".join(rows) + "\n"
    path = folder / f"vehicle_tracks_{number}.csv"
    if gz:
        path.with_suffix(".csv.gz").write_bytes(gzip.compress(text.encode()))
    else:
        path.write_text(text)
    ped = [PEDESTRIAN_HEADER] + [
        f"P1,{f},{f * 100},pedestrian/bicycle,{X0 + dx + 12 + 0.1 * f:.3f},{Y0 + 8:.3f},1.0,0.0" for f in range(1, 132)]
    (folder / f"pedestrian_tracks_{number}.csv").write_text("\n".join(ped) + "\n")


def make_root(tmp_path: Path, numbers=("000", "001"), validation=(), locations=(LOC,)) -> Path:
    root = tmp_path / "interaction"
    (root / "maps").mkdir(parents=True)
    listing = []
    for loc in locations:
        (root / "maps" / f"{loc}.osm").write_text(map_xml())
        for i, n in enumerate(numbers):
            write_recording(root / "recorded_trackfiles" / loc, n, gz=i % 2 == 0)
        listing += [f"{loc} ", *[f"vehicle_tracks_{n}" for n in validation], ""]
    (root / "recorded_trackfiles" / "validation-set-list.txt").write_text("\n".join(listing) + "\n")
    return root


def _sample_config(config: InteractionDatasetConfig) -> SampleConfig:
    return build_config(SampleConfig, config.samples)


@pytest.fixture
def root(tmp_path) -> Path:
    return make_root(tmp_path)


# ----------------------------------------------------------------------------------------------------------- map


def test_fixture_frame_is_utm_zone_31_from_the_origin():
    # Independent of lanelet2: along the equator UTM's x is k0 * R * lon scaled by k = 1 + (lon - 3 deg)^2 / 2
    # near lon = 0 (3 degrees west of zone 31's central meridian): 1 km east is lon 1000 / 111427.5 deg.
    k = 1.0 + math.radians(3.0) ** 2 / 2.0
    _, lon = _latlon(1000.0, 0.0)
    assert lon * 0.9996 * 6378137.0 * math.pi / 180.0 * k == pytest.approx(1000.0, abs=0.02)


def test_lanes_successors_lane_changes_and_right_of_way(root):
    result = load_lanelet2_map(root / "maps" / f"{LOC}.osm")
    g = result.lane_graph
    assert g.name == LOC
    assert sorted(g.lanes) == ["101", "102", "103", "104"]  # the crosswalk is not for vehicles
    assert g["101"].successors == ["102"] and g["102"].predecessors == ["101"]
    assert g["102"].successors == g["103"].successors == g["104"].successors == []
    assert g["101"].neighbours == ["103"] and g["103"].neighbours == ["101"]  # dashed line between them
    assert g["102"].neighbours == g["104"].neighbours == []  # solid line / opposite direction
    assert result.yields == {"104": ["101"]}
    np.testing.assert_allclose(g["101"].centerline[[0, -1]], [[X0, Y0], [X0 + 150, Y0]], atol=1e-6)
    np.testing.assert_allclose(g["103"].centerline[[0, -1]], [[X0, Y0 + 2 * HALF], [X0 + 150, Y0 + 2 * HALF]],
                               atol=1e-6)
    np.testing.assert_allclose(g["104"].centerline[[0, -1]], [[X0 + 300, Y0], [X0 + 150, Y0]], atol=1e-6)
    for lane in g.lanes.values():
        assert lane.width == pytest.approx(2 * HALF, abs=1e-6)
        assert lane.speed_limit == pytest.approx(50.0 / 3.6)  # German urban road
    assert g.on_road(np.array([[X0 + 75, Y0 + 4.0], [X0 + 75, Y0 + 6.0]])).tolist() == [True, False]


def test_track_matched_to_the_lane_of_its_heading(root):
    g = load_lanelet2_map(root / "maps" / f"{LOC}.osm").lane_graph
    assert lane_of_point(g, X0 + 250, Y0 + 0.3, 0.0) == "102"
    assert lane_of_point(g, X0 + 250, Y0 + 0.3, math.pi) == "104"
    assert lane_of_point(g, X0 + 250, Y0 + 0.3, math.pi / 2) is None  # across both
    rec = load_recording(root, LOC, "000")
    assert rec.meta["track_lanes"] == {"1": "101", "2": "104"}
    assert rec.meta["on_map_share"] == 1.0


# ------------------------------------------------------------------------------------------------ tracks, windows


def test_tracks_from_gz_and_plain_csv(root):
    for number in ("000", "001"):  # 000: vehicle .csv.gz, 001: plain .csv; pedestrians plain in both
        rec = load_recording(root, LOC, number)
        assert rec.dt == pytest.approx(0.1) and rec.num_steps == 131  # frames 1..131
        assert {k: t.kind for k, t in rec.tracks.items()} == {"1": "vehicle", "2": "vehicle", "P1": "pedestrian"}
        car2 = rec.tracks["2"]
        assert np.flatnonzero(car2.valid).tolist() == list(range(15, 131))
        np.testing.assert_allclose(car2.states[15, [0, 1, 3, 4, 5]], [X0 + 290, Y0, 8, 0, 0], atol=1e-3)
        assert abs(math.remainder(car2.states[15, 2] - math.pi, 2 * math.pi)) < 1e-3  # psi as written (west)
        np.testing.assert_allclose(car2.states[130, 0], X0 + 290 - 8 * 11.5, atol=1e-3)
        assert (car2.length, car2.width) == (4.5, 1.8)
        ped = rec.tracks["P1"]
        np.testing.assert_allclose(ped.states[ped.valid][:, 2:4], [[0.0, 1.0]] * 131)


@pytest.mark.parametrize(
    "protocol, times",
    [
        # 2 Hz: history 4 steps (2 s) back, 12 steps (6 s) ahead, a window every 1 s (10 frames) from frame
        # index 20. Car 1 (indices 0..100): 20, 30, 40 (40 + 60 = 100). Car 2 (15..130): 40..70 (35 + 20 history).
        ("riskplan", {"1": [2.0, 3.0, 4.0], "2": [4.0, 5.0, 6.0, 7.0]}),
        # 10 Hz: history 9 frames (1 s, 10 rows with now), 30 frames (3 s) ahead, from index 9 every 10 frames.
        # Car 1: 9..69 (69 + 30 <= 100); car 2: 29..99 (first >= 15 + 9, last <= 130 - 30).
        ("interpret", {"1": [0.9, 1.9, 2.9, 3.9, 4.9, 5.9, 6.9],
                       "2": [2.9, 3.9, 4.9, 5.9, 6.9, 7.9, 8.9, 9.9]}),
    ],
)
def test_window_counts_and_times(root, protocol, times):
    config = InteractionDatasetConfig(protocol=protocol)
    rec = load_recording(root, LOC, "000")
    samples = list(samples_from_recording(rec, _sample_config(config), map_id=rec.meta["map_id"]))
    got: dict[str, list[float]] = {}
    for s in samples:
        got.setdefault(s.agent_id, []).append(round(s.t0, 6))
    assert got == times  # pedestrians are never targets
    rows = {"riskplan": (5, 12), "interpret": (10, 30)}[protocol]
    assert all(s.history.shape == (rows[0], 6) and s.future.shape == (rows[1], 3) for s in samples)
    first = next(s for s in samples if s.agent_id == "1")
    assert "P1" in first.meta["neighbour_ids"] and "2" not in first.meta["neighbour_ids"]  # car 2 is 270 m away


def test_config_file_and_protocol_overrides():
    config = load_config(InteractionDatasetConfig, REPO / "configs" / "data_interaction.yaml", {})
    assert config.protocol == "riskplan" and config.samples["dt"] == 0.5 and config.samples["future_steps"] == 12
    config = InteractionDatasetConfig(protocol="interpret", samples={"stride": 0.5})
    assert _sample_config(config).model_dump(include={"dt", "history_steps", "future_steps", "stride"}) == {
        "dt": 0.1, "history_steps": 9, "future_steps": 30, "stride": 0.5}
    assert InteractionDatasetConfig(**config.model_dump()) == config  # a cache's stored config reads back the same


# --------------------------------------------------------------------------------------------------------- splits


def _splits(root: Path, seed: int, **config) -> dict[str, str]:
    jobs = get_source("interaction").jobs(InteractionDatasetConfig(**config), seed, root, root / "work")
    return {j.job_id: j.split for j in jobs}


def test_split_by_recording(tmp_path):
    numbers = [f"{i:03d}" for i in range(10)]
    root = make_root(tmp_path, numbers=numbers, validation=("003", "007"))
    assert read_validation_list(root / "recorded_trackfiles" / "validation-set-list.txt") == {
        (LOC, "003"), (LOC, "007")}
    draws = [_splits(root, seed, val_fraction=0.25) for seed in range(6)]
    for splits in draws:
        assert sorted(splits) == [f"{LOC}/{n}" for n in numbers]  # one job (one split) per recording
        assert [k for k, s in splits.items() if s == "test"] == [f"{LOC}/003", f"{LOC}/007"]
        assert sum(s == "val" for s in splits.values()) == 2  # round(0.25 * 8)
        assert sum(s == "train" for s in splits.values()) == 6
    assert draws[0] == _splits(root, 0, val_fraction=0.25)  # seeded
    assert len({tuple(sorted(d.items())) for d in draws}) > 1  # the seed decides which recordings are val


def test_holdout_location_goes_whole_to_its_own_split(tmp_path):
    root = make_root(tmp_path, numbers=("000", "001", "002"), validation=("001",), locations=(LOC, "DR_TEST_Other"))
    splits = _splits(root, 0, holdout_location="DR_TEST_Other", val_fraction=0.5)
    assert {k: s for k, s in splits.items() if k.startswith("DR_TEST_Other")} == {
        f"DR_TEST_Other/{n}": "holdout" for n in ("000", "001", "002")}
    assert sorted(s for k, s in splits.items() if k.startswith(LOC)) == ["test", "train", "val"]
    only = _splits(root, 0, locations=[LOC], holdout_location="DR_TEST_Other")  # the held-out one is added
    assert sum(s == "holdout" for s in only.values()) == 3


# ----------------------------------------------------------------------------------------------------- bad input


def test_recording_without_its_map(root):
    write_recording(root / "recorded_trackfiles" / "DR_TEST_Nomap", "000")
    with pytest.raises(UserError, match="have no map") as info:
        _splits(root, 0)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize(
    "text, message",
    [("this is not xml\n", "not a readable Lanelet2 map"),
     ('<?xml version="1.0"?>\n<osm version="0.6"><node id="1" visible="true" version="1" lat="0.01" lon="0.01" />'
      '</osm>\n', "no lanelet relations")],
)
def test_map_that_is_not_lanelet2_fails_in_one_line_and_keeps_what_was_built(tmp_path, text, message):
    root = make_root(tmp_path, numbers=("000",), locations=("DR_A", "DR_B"))
    (root / "maps" / "DR_B.osm").write_text(text)
    out = tmp_path / "cache"
    config = InteractionDatasetConfig(samples={"stride": 3.0})
    jobs = get_source("interaction").jobs(config, 0, root, out)
    with pytest.raises(UserError, match=message) as info:
        write_cache(out, "interaction", config, 0, jobs, progress=False)
    assert "\n" not in str(info.value)
    record = json.loads((out / "jobs" / "DR_A__000.json").read_text())  # built before DR_B failed, kept
    assert record["split"] == "train" and record["samples"] == 2  # car 1 at 2 s, car 2 at 5 s
    assert not (out / "jobs" / "DR_B__000.json").exists()
    (root / "maps" / "DR_B.osm").write_text(map_xml())  # fixed: the rerun builds only what is missing
    manifest = write_cache(out, "interaction", config, 0, jobs, progress=False)
    assert manifest["status"] == "complete" and manifest["splits"]["train"]["samples"] == 4


def test_tracks_outside_the_map(root):
    write_recording(root / "recorded_trackfiles" / LOC, "005", dx=5000.0)
    with pytest.raises(UserError, match="outside the map") as info:
        load_recording(root, LOC, "005")
    assert "\n" not in str(info.value)


def test_cli_build_and_its_one_line_errors(root, tmp_path):
    from typer.testing import CliRunner

    from riskplan.cli.data import data_app

    (tmp_path / "interpret.yaml").write_text("protocol: interpret\nval_fraction: 0.0\n")
    args = ["build", "--source", "interaction", "--input", str(root), "--out", str(tmp_path / "cache"), "--quiet",
            "--config", str(tmp_path / "interpret.yaml")]
    res = CliRunner().invoke(data_app, args)
    assert res.exit_code == 0, res.output
    manifest = json.loads((tmp_path / "cache" / "manifest.json").read_text())
    assert manifest["splits"]["train"]["samples"] == 2 * 15  # two recordings of 7 + 8 windows
    assert manifest["map_ids"] == [f"interaction/{LOC}"]
    res = CliRunner().invoke(data_app, ["build", "--source", "interaction", "--out", str(tmp_path / "x")])
    assert isinstance(res.exception, UserError) and "needs --input" in str(res.exception)


def test_pedestrian_heading_is_held_while_standing(tmp_path):
    from riskplan.data.interaction import read_tracks

    # Walks north-east (45 deg), stands still for two frames, then walks west.
    velocities = [(1.0, 1.0), (0.0, 0.0), (0.05, -0.05), (-1.0, 0.0)]
    rows = [PEDESTRIAN_HEADER] + [f"P7,{f},{f * 100},pedestrian/bicycle,0.0,0.0,{vx},{vy}"
                                  for f, (vx, vy) in enumerate(velocities, start=1)]
    path = tmp_path / "pedestrian_tracks_000.csv"
    path.write_text("\n".join(rows) + "\n")
    frames, track = read_tracks(path, pedestrians=True)["P7"]
    assert frames.tolist() == [1, 2, 3, 4] and track.kind == "pedestrian"
    np.testing.assert_allclose(track.states[:, 2], [math.pi / 4, math.pi / 4, math.pi / 4, math.pi])


def test_track_file_that_is_not_interaction(tmp_path):
    from riskplan.data.interaction import read_tracks

    path = tmp_path / "vehicle_tracks_000.csv"
    path.write_text("id,t,x,y\n1,0,0,0\n")
    with pytest.raises(UserError, match="lacks the column"):
        read_tracks(path)
    path = tmp_path / "vehicle_tracks_001.csv.gz"
    path.write_bytes(b"not gzip")
    with pytest.raises(UserError, match="unreadable"):
        read_tracks(path)

"""ScenarioNet scenarios built in the test: lanes, rebuilt successors, drivable area, tracks, keyframes, safety."""

from __future__ import annotations

import os
import pickle

import numpy as np
import pytest

from riskplan.data.scenarionet import load_recording, load_scenario, scenario_files
from riskplan.errors import UserError


def _track(kind, xy, heading, speed_xy, valid, length=4.5, width=1.9):
    T = len(xy)
    return {
        "type": kind,
        "state": {
            "position": np.c_[xy, np.zeros(T)],
            "heading": np.asarray(heading, dtype=float),
            "velocity": np.asarray(speed_xy, dtype=float),
            "valid": np.asarray(valid),
            "length": np.full((T, 1), length),
            "width": np.full((T, 1), width),
            "height": np.full((T, 1), 1.5),
        },
        "metadata": {},
    }


def make_scenario(dataset="nuscenes", exit_lanes=False) -> dict:
    """Lane A (0,0)->(20,0); B continues it from 2 cm away; connector C turns left from A's end (no polygon);
    D elsewhere. A car drives along A at 5 m/s for 2 s (10 Hz); plus a pedestrian and a traffic cone."""
    T = 21
    t = np.arange(T) * 0.1
    car_xy = np.c_[2.0 + 5.0 * t, np.zeros(T)]
    lanes = {
        "A": {"type": "LANE_SURFACE_STREET", "polyline": [(x, 0.0, 0.0) for x in np.linspace(0, 20, 21)],
              "polygon": [[0, -1.75], [20, -1.75], [20, 1.75], [0, 1.75]]},
        "B": {"type": "LANE_SURFACE_STREET", "polyline": np.array([[20.0, 0.02], [40.0, 0.0]]),
              "polygon": [[20, -1.75], [40, -1.75], [40, 1.75], [20, 1.75]]},
        "C": {"type": "LANE_SURFACE_STREET", "polyline": [(20.0, 0.0), (26.0, 2.0), (30.0, 8.0)]},
        "D": {"type": "LANE_SURFACE_STREET", "polyline": [(100.0, 100.0), (110.0, 100.0)],
              "polygon": [[100, 98], [110, 98], [110, 102], [100, 102]]},
        "L1": {"type": "ROAD_LINE_SOLID_SINGLE_WHITE", "polyline": [(0.0, 2.0), (20.0, 2.0)]},
    }
    if exit_lanes:  # native successor lists win over geometry (D "follows" A here, against the geometry)
        for lane, succ in {"A": ["D"], "B": [], "C": [], "D": []}.items():
            lanes[lane]["exit_lanes"] = succ
    valid_car = np.ones(T, dtype=bool)
    valid_car[17:] = False
    tracks = {
        "car": _track("VEHICLE", car_xy, np.zeros(T), np.c_[np.full(T, 5.0), np.zeros(T)], valid_car),
        "ego": _track("VEHICLE", np.c_[np.full(T, 30.0), np.zeros(T)], np.zeros(T), np.zeros((T, 2)),
                      np.ones(T), length=1.8, width=4.1),
        "ped": _track("PEDESTRIAN", np.c_[np.full(T, 5.0), 3.0 + 0.1 * t], np.full(T, np.pi / 2),
                      np.c_[np.zeros(T), np.full(T, 1.0)], np.ones(T), 0.5, 0.5),
        "cone": _track("TRAFFIC_CONE", np.zeros((T, 2)), np.zeros(T), np.zeros((T, 2)), np.ones(T)),
    }
    return {
        "id": "scene-test", "version": "v", "length": T, "dynamic_map_states": {},
        "metadata": {"dataset": dataset, "sample_rate": 0.1, "sdc_id": "ego", "map": "boston"},
        "tracks": tracks, "map_features": lanes,
    }


def _write(tmp_path, obj, name="sd_nuscenes_scene-test.pkl"):
    path = tmp_path / name
    with path.open("wb") as fh:
        pickle.dump(obj, fh)
    return path


def test_nuscenes_like_scenario_lanes_successors_area_and_keyframes(tmp_path):
    rec = load_recording(_write(tmp_path, make_scenario()))
    g = rec.lane_graph
    assert set(g.lanes) == {"A", "B", "C", "D"}  # road lines are not lanes
    # Successors rebuilt by endpoint matching (B starts 2 cm from A's end; C exactly there; D nowhere).
    assert sorted(g.lanes["A"].successors) == ["B", "C"] and g.lanes["B"].successors == []
    assert g.lanes["B"].predecessors == ["A"] and g.lanes["D"].predecessors == []
    assert g.lanes["C"].is_junction and not g.lanes["A"].is_junction
    assert g.lanes["A"].width == pytest.approx(3.5, abs=0.01)  # polygon area / length
    # Drivable area: lane polygons plus the connector buffered (intersection interior), not the void between.
    on = g.on_road(np.array([[10.0, 1.6], [30.0, 1.0], [26.0, 2.0], [29.0, 6.5], [105.0, 101.0]]))
    assert on.tolist() == [True, True, True, True, True]
    assert g.on_road(np.array([[10.0, 2.5], [60.0, 0.0], [26.0, 6.0]])).tolist() == [False, False, False]
    # Keyframes only: 10 Hz steps 0, 5, 10, 15, 20 at dt 0.5.
    assert rec.dt == pytest.approx(0.5) and rec.num_steps == 5 and rec.meta["keyframes_only"] is True
    assert rec.source == "scenarionet:nuscenes" and rec.scene_id == "scenarionet:nuscenes/scene-test"
    assert rec.meta["map_id"] == g.name == "nuscenes/scene-test" and rec.ego_id == "ego"
    car = rec.tracks["car"]
    assert car.valid.tolist() == [True, True, True, True, False]
    assert np.allclose(car.states[:4, 0], [2.0, 4.5, 7.0, 9.5]) and np.allclose(car.states[:4, 1], 0.0)
    assert np.allclose(car.states[:4, 3], 5.0) and np.allclose(car.states[:4, 4:], 0.0)
    assert np.all(car.states[4] == 0.0)
    assert set(rec.tracks) == {"car", "ego", "ped"}  # the cone is dropped
    assert rec.tracks["ped"].kind == "pedestrian" and rec.tracks["car"].kind == "vehicle"
    assert (rec.tracks["ego"].length, rec.tracks["ego"].width) == (4.1, 1.8)  # swapped box repaired


def test_exit_lanes_are_used_when_present_and_other_datasets_keep_their_rate(tmp_path):
    rec = load_recording(_write(tmp_path, make_scenario("waymo", exit_lanes=True), "w.pkl"))
    assert rec.lane_graph.lanes["A"].successors == ["D"] and rec.lane_graph.lanes["B"].successors == []
    assert rec.dt == pytest.approx(0.1) and rec.num_steps == 21 and "keyframes_only" not in rec.meta
    car = rec.tracks["car"]
    assert np.allclose(car.states[:17, 0], 2.0 + 0.5 * np.arange(17))


class _Evil:
    def __reduce__(self):
        return (os.system, ("touch pwned",))


def test_malformed_and_unsafe_pickles_are_user_errors(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    evil = tmp_path / "evil.pkl"
    evil.write_bytes(pickle.dumps({"tracks": {}, "map_features": {}, "metadata": _Evil()}))
    with pytest.raises(UserError, match="not allowed") as err:
        load_scenario(evil)
    assert "\n" not in str(err.value)
    assert not (tmp_path / "pwned").exists()
    garbage = tmp_path / "garbage.pkl"
    garbage.write_bytes(b"\x80\x04this is not a pickle")
    with pytest.raises(UserError, match="not a readable pickle"):
        load_scenario(garbage)
    with pytest.raises(UserError, match="not a ScenarioNet scenario"):
        load_scenario(_write(tmp_path, [1, 2, 3], "list.pkl"))
    broken = make_scenario()
    broken["map_features"]["A"]["polyline"] = "nope"
    with pytest.raises(UserError, match="lane 'A' polyline"):
        load_recording(_write(tmp_path, broken, "broken.pkl"))
    no_lanes = make_scenario()
    no_lanes["map_features"] = {}
    with pytest.raises(UserError, match="no vehicle lanes"):
        load_recording(_write(tmp_path, no_lanes, "nolanes.pkl"))


def test_scenario_files_errors(tmp_path):
    with pytest.raises(UserError, match="needs --input"):
        scenario_files(None)
    with pytest.raises(UserError, match="input folder not found"):
        scenario_files(tmp_path / "missing")
    with pytest.raises(UserError, match="no scenario .pkl files"):
        scenario_files(tmp_path)

"""SUMO traffic recordings: conversions checked against SUMO's own raw values, computed independently here."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest
import sumolib

from riskplan.data.sumo_traffic import SumoTrafficConfig, TrafficRecorder, simulate_network


def _drive_and_record(net_path, steps=250, dt=0.1):
    """Run two cars through the grid with our recorder and, independently, SUMO's raw front/angle/lane."""
    net = sumolib.net.readNet(str(net_path))
    edges = [e for e in net.getEdges() if e.getFunction() != "internal"]
    route = [edges[0]]
    while len(route) < 4 and route[-1].getOutgoing():
        route.append(sorted(route[-1].getOutgoing(), key=lambda e: e.getID())[0])
    libsumo.start(["sumo", "-n", str(net_path), "--step-length", str(dt), "--no-step-log", "true",
                   "--no-warnings", "true", "--seed", "3"])
    raw = {}
    try:
        libsumo.route.add("r", [e.getID() for e in route])
        libsumo.vehicletype.copy("DEFAULT_VEHTYPE", "long")
        libsumo.vehicletype.setLength("long", 6.0)
        libsumo.vehicle.add("a", "r", typeID="long", depart="0")
        libsumo.vehicle.add("b", "r", depart="3")
        rec = TrafficRecorder()
        for step in range(steps):
            libsumo.simulationStep()
            rec.record_step()
            for vid in libsumo.vehicle.getIDList():
                raw.setdefault(vid, {})[step] = (
                    libsumo.vehicle.getPosition(vid), libsumo.vehicle.getAngle(vid),
                    libsumo.vehicle.getLength(vid), libsumo.vehicle.getLaneID(vid), libsumo.vehicle.getSpeed(vid),
                    libsumo.vehicle.getLanePosition(vid),
                )
    finally:
        libsumo.close()
    return rec.tracks(dt), raw, net


def test_recorder_centres_yaw_and_speed_against_raw_sumo(tiny_grid):
    dt = 0.1
    tracks, raw, net = _drive_and_record(tiny_grid, dt=dt)
    assert set(tracks) == {"a", "b"}
    assert tracks["a"].length == 6.0 and tracks["b"].length == 5.0
    checked_lane_heading = 0
    for vid, track in tracks.items():
        for step, ((fx, fy), angle, length, lane_id, speed, lane_pos) in raw[vid].items():
            assert track.valid[step]
            x, y, yaw, v = track.states[step, :4]
            # Independent: compass bearing theta (clockwise from north) points along (sin theta, cos theta).
            th = math.radians(angle)
            assert x == pytest.approx(fx - 0.5 * length * math.sin(th), abs=1e-9)
            assert y == pytest.approx(fy - 0.5 * length * math.cos(th), abs=1e-9)
            assert v == pytest.approx(speed)
            # On a straight normal lane the yaw is the lane's own direction (sumolib geometry).
            if not lane_id.startswith(":"):
                shape = np.array(net.getLane(lane_id).getShape())
                seg = shape[-1] - shape[0]
                if lane_pos > length:  # the whole car is on this lane
                    assert abs(math.remainder(yaw - math.atan2(seg[1], seg[0]), 2 * math.pi)) < 1e-3
                    checked_lane_heading += 1
        # Speeds agree with the box centre's displacement (SUMO moves by the new speed times dt) when driving
        # straight; in turns the centre (middle of the front-rear chord) cuts the corner, within 30 %.
        idx = np.flatnonzero(track.valid)
        s = track.states[idx]
        disp = np.linalg.norm(np.diff(s[:, :2], axis=0), axis=1) / dt
        straight = np.abs(np.diff(np.unwrap(s[:, 2]))) < math.radians(0.5)
        assert straight.sum() > 50
        assert np.abs(disp - s[1:, 3])[straight].max() < 0.05
        assert np.all(np.abs(disp - s[1:, 3]) <= 0.3 * s[1:, 3] + 0.05)
    assert checked_lane_heading > 100


def test_simulated_recordings_slices_and_derivatives(tiny_grid):
    cfg = SumoTrafficConfig(warmup_s=10.0, slice_s=12.0, slices=2, depart_rate_per_km=1.0, min_track_steps=5)
    recs = simulate_network(tiny_grid, cfg, seed=5, scene_prefix="sumo/tiny/s5", map_id="tiny")
    assert [r.scene_id for r in recs] == ["sumo/tiny/s5/t00", "sumo/tiny/s5/t01"]
    for r in recs:
        assert r.dt == pytest.approx(0.1) and r.num_steps == 120 and r.meta["map_id"] == "tiny"
        assert r.lane_graph.name == "tiny" and len(r.tracks) >= 3
        for tr in r.tracks.values():
            assert tr.states.shape == (120, 6) and tr.valid.sum() >= 5
            s = tr.states
            # The causal estimator: differences over the last 0.5 s (5 steps), wherever the track has them.
            full = np.array([tr.valid[i - 5 : i + 1].all() for i in range(5, 120)])
            now, back = np.arange(5, 120)[full], np.arange(0, 115)[full]
            assert np.allclose((s[now, 3] - s[back, 3]) / 0.5, s[now, 4], atol=1e-9)
            dyaw = np.array([math.remainder(d, 2 * math.pi) for d in s[now, 2] - s[back, 2]])
            assert np.allclose(dyaw / 0.5, s[now, 5], atol=1e-9)
            assert np.all(np.abs(s[tr.valid, 2]) <= math.pi)
    # Vehicles turn: some track changes heading by more than 60 degrees.
    turned = [np.ptp(np.unwrap(t.states[t.valid, 2])) for r in recs for t in r.tracks.values()]
    assert max(turned) > math.radians(60)


def test_same_seed_same_traffic_other_seed_other(tiny_grid):
    cfg = SumoTrafficConfig(warmup_s=5.0, slice_s=5.0, slices=1, depart_rate_per_km=1.0)
    a = simulate_network(tiny_grid, cfg, 1, "x", "tiny")[0]
    b = simulate_network(tiny_grid, cfg, 1, "x", "tiny")[0]
    c = simulate_network(tiny_grid, cfg, 2, "x", "tiny")[0]
    assert a.tracks.keys() == b.tracks.keys()
    assert all(np.array_equal(a.tracks[k].states, b.tracks[k].states) for k in a.tracks)
    common = a.tracks.keys() & c.tracks.keys()
    assert a.tracks.keys() != c.tracks.keys() or any(
        not np.array_equal(a.tracks[k].states, c.tracks[k].states) for k in common
    )


def test_jobs_put_each_network_in_exactly_one_split(tmp_path):
    from riskplan.config import load_config
    from riskplan.data.sumo_traffic import SOURCE, SumoDatasetConfig, run_seed

    nets = [{"name": n} for n in ("a", "b", "c", "d")]
    cfg = load_config(SumoDatasetConfig, overrides={
        "networks": nets, "val_networks": ["b"], "test_networks": ["c", "d"], "runs_per_network": 3})
    jobs = SOURCE.jobs(cfg, 0, None, tmp_path)
    split_of = {}
    for job in jobs:
        net = job.job_id.rsplit("-r", 1)[0]
        assert split_of.setdefault(net, job.split) == job.split
    assert split_of == {"a": "train", "b": "val", "c": "test", "d": "test"} and len(jobs) == 12
    assert len({j.job_id for j in jobs}) == 12
    seeds = {run_seed(0, n, r) for n in "abcd" for r in range(3)}
    assert len(seeds) == 12 and run_seed(0, "a", 1) == run_seed(0, "a", 1) != run_seed(1, "a", 1)

"""The SUMO layer: angle and position conventions on hand values, and the exact options each caller starts with."""

from __future__ import annotations

import math
from pathlib import Path

import libsumo
import numpy as np
import pytest

from riskplan.sumo import pose_from_sumo, start_sumo, sumo_angle, yaw_from_sumo


@pytest.mark.parametrize("angle, yaw", [(0.0, math.pi / 2), (90.0, 0.0), (180.0, -math.pi / 2), (45.0, math.pi / 4),
                                        (270.0, -math.pi), (225.0, -3 * math.pi / 4), (-90.0, -math.pi)])
def test_compass_degrees_to_yaw_hand_values(angle, yaw):
    # North (0 deg) is +y: yaw pi/2; east (90 deg) is +x: yaw 0; west is pi, which wraps to -pi.
    assert yaw_from_sumo(angle) == pytest.approx(yaw, abs=1e-12)


@pytest.mark.parametrize("yaw, angle", [(0.0, 90.0), (math.pi / 2, 0.0), (math.pi, 270.0), (-math.pi / 2, 180.0),
                                        (3 * math.pi / 4, 315.0)])
def test_yaw_to_compass_degrees_hand_values(yaw, angle):
    assert sumo_angle(yaw) == pytest.approx(angle, abs=1e-9)


def test_angle_round_trip():
    for yaw in np.linspace(-np.pi, np.pi, 37, endpoint=False):
        assert 0.0 <= sumo_angle(yaw) < 360.0
        assert yaw_from_sumo(sumo_angle(yaw)) == pytest.approx(yaw, abs=1e-12)


def test_pose_from_sumo_hand_cases():
    # Compass 90 deg (east): yaw 0, centre 2 m behind (west of) the front bumper of a 4 m car.
    assert pose_from_sumo(10.0, 5.0, 90.0, 4.0) == pytest.approx((8.0, 5.0, 0.0))
    # Compass 0 deg (north): yaw +pi/2, centre south of the bumper.
    assert pose_from_sumo(0.0, 0.0, 0.0, 4.0) == pytest.approx((0.0, -2.0, math.pi / 2))
    # Compass 225 deg (south-west): yaw -3pi/4, the centre north-east of the bumper.
    assert pose_from_sumo(0.0, 0.0, 225.0, 2.0 * math.sqrt(2)) == pytest.approx((1.0, 1.0, -3 * math.pi / 4))


def test_pose_from_sumo_is_both_former_formulas_bit_for_bit():
    """The traffic recorder used math.* and a Python-float wrap, the closed loop numpy: one formula, same bits."""
    rng = np.random.default_rng(0)
    for fx, fy, angle, length in zip(rng.uniform(-2e3, 2e3, 20_000), rng.uniform(-2e3, 2e3, 20_000),
                                     rng.uniform(-360.0, 720.0, 20_000), rng.uniform(2.0, 20.0, 20_000)):
        fx, fy, angle, length = float(fx), float(fy), float(angle), float(length)
        yaw = math.radians(90.0 - angle)
        yaw = (yaw + math.pi) % (2.0 * math.pi) - math.pi
        recorder = (fx - 0.5 * length * math.cos(yaw), fy - 0.5 * length * math.sin(yaw), yaw)
        loop_yaw = float(((np.radians(90.0 - angle)) + np.pi) % (2.0 * np.pi) - np.pi)
        loop = (fx - length / 2 * np.cos(loop_yaw), fy - length / 2 * np.sin(loop_yaw), loop_yaw)
        assert pose_from_sumo(fx, fy, angle, length) == recorder == loop


@pytest.fixture
def started(monkeypatch):
    """The argument lists ``libsumo.start`` receives (nothing is started)."""
    calls = []
    monkeypatch.setattr(libsumo, "start", lambda args: calls.append(list(args)))
    return calls


def test_start_sumo_builds_the_command_line_in_order(started):
    start_sumo(Path("a.net.xml"), 0.1, Path("b.rou.xml"), 7, ("--x", "1"))
    start_sumo(Path("a.net.xml"), 0.05)
    assert started == [["sumo", "-n", "a.net.xml", "-r", "b.rou.xml", "--step-length", "0.1", "--seed", "7", "--x", "1"],
                       ["sumo", "-n", "a.net.xml", "--step-length", "0.05"]]


@pytest.fixture
def recorded(monkeypatch):
    """The argument lists ``libsumo.start`` receives, passed on to the real one."""
    calls, real = [], libsumo.start
    monkeypatch.setattr(libsumo, "start", lambda args: (calls.append(list(args)), real(args))[1])
    return calls


def test_closed_loop_starts_sumo_with_its_former_options(recorded):
    from riskplan.sim.scenario import load_scenario
    from riskplan.sim.sumo_sim import SumoSimulation

    spec = load_scenario("left_turn", overrides={"traffic": []})
    with SumoSimulation(spec, seed=2**31 + 5):
        routes = recorded[0][4]
    assert Path(routes).name == "episode.rou.xml"
    assert recorded == [["sumo", "-n", str(spec.net_path), "-r", routes, "--step-length", str(float(spec.dt)),
                         "--seed", "5", "--collision.action", "none", "--time-to-teleport", "-1", "--no-step-log",
                         "true", "--no-warnings", "true", "--duration-log.disable", "true"]]  # fmt: skip


def test_traffic_runs_start_sumo_with_their_former_options(recorded):
    from riskplan.data.sumo_traffic import SumoTrafficConfig, simulate_network
    from riskplan.sim.scenario import load_scenario

    net = load_scenario("left_turn").net_path
    cfg = SumoTrafficConfig(warmup_s=0.5, slice_s=0.5, slices=1, time_to_teleport=30.0, lanechange_duration=1.5)
    simulate_network(net, cfg, seed=9, scene_prefix="x", map_id="x")
    assert recorded == [["sumo", "-n", str(net), "--step-length", "0.1", "--seed", "9", "--no-step-log", "true",
                         "--no-warnings", "true", "--collision.action", "warn", "--time-to-teleport", "30.0",
                         "--lanechange.duration", "1.5", "--default.speeddev", "0.1"]]  # fmt: skip


def test_builder_probe_starts_sumo_with_its_former_options(recorded):
    from riskplan.sim.builder import lone_arrival_time
    from riskplan.sim.scenario import load_scenario

    net = load_scenario("left_turn").net_path
    lone_arrival_time(net, ["W2C", "C2E"], 5.0, 5.0, (1e4, 1e4), horizon_s=1.0)
    routes = recorded[0][4]
    assert Path(routes).name == "probe.rou.xml"
    assert recorded == [["sumo", "-n", str(net), "-r", routes, "--step-length", "0.05", "--no-step-log", "true",
                         "--no-warnings", "true", "--duration-log.disable", "true"]]  # fmt: skip

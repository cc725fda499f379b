"""GPIR-style s-t planner: the s-t obstacle of a car standing across the path by hand, the search and the QP stop
before it, the free road drives at the reference speed, and the closed loop stops in front of the car."""

import numpy as np

from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import AgentState, PlanningContext
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.gpir_st import GPIRConfig, GPIRPlanner
from riskplan.prediction.base import AgentPrediction

TS = 0.05


def planner() -> GPIRPlanner:
    reference = ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))
    return GPIRPlanner(GPIRConfig(), PlanningContext(reference=reference, Ts=TS, wheelbase=2.7))


def standing_across(x: float) -> dict[str, AgentPrediction]:
    poses = np.tile([x, 0.0, np.pi / 2], (60, 1))
    return {"car": AgentPrediction("car", poses[None], np.ones(1), 0.1)}


def test_blocked_interval_of_a_car_across_the_path_by_hand():
    # The car (heading +y) reaches 1.2 * 1.8 / 2 = 1.08 m along x from its centre: near edge at 28.92 m. The ego box
    # (front 3.6 m ahead of the rear axle) overlaps it from s >= 25.32; on the 1 m sweep from s = 0: s = 26 ... and it
    # clears once the ego's rear (0.9 m behind the axle) passes the far edge 31.08: s <= 31 (31.98 exclusive).
    gpir = planner()
    blocked = gpir.blocked_intervals(standing_across(30.0), {"car": AgentState(4.5, 1.8, 0.0)}, 0.0, 10.0)
    assert all(b == [(26.0, 31.0)] for b in blocked)


def test_search_and_qp_stop_before_the_blocked_interval():
    gpir = planner()
    blocked = gpir.blocked_intervals(standing_across(30.0), {}, 0.0, 10.0)
    s = gpir.search(0.0, 8.0, blocked, 10.0)
    assert s.max() < 26.0 - GPIRConfig().infeasible_distance_m  # never within 1 m of the obstacle
    assert np.all(np.diff(s) >= -1e-9)  # no reversing
    accel = gpir.speed_qp(0.0, 8.0, s, blocked)
    v = 8.0 + np.cumsum(accel) * TS
    x = np.cumsum(np.maximum(v, 0.0)) * TS
    assert x.max() < 26.0 and accel[:10].mean() < 0.0  # the smoothed profile slows down and stays short


def test_free_road_drives_at_the_speed_limit():
    gpir = planner()
    s = gpir.search(0.0, 5.0, gpir.blocked_intervals({}, {}, 0.0, 10.0), 10.0)
    v = np.gradient(s, gpir.times)
    # Constant-acceleration stages pruned by s (the source's search) and a cost on |v_mid - v_ref| per stage: it
    # reaches the limit within about one stage's speed step and overshoots by at most about as much.
    assert abs(v[-1] - 10.0) < 1.0 and 9.5 < v.max() < 11.5


def test_closed_loop_slows_down_in_front_of_the_car_without_reaching_it():
    # The source's costs keep the ego more than 2.5 m (in s) from the s-t obstacle where it can: the obstacle term
    # 10 * 10 / d at five sub-samples a stage outweighs 3 |v - v_ref|, so it creeps and never reaches the car.
    gpir = planner()
    ego = np.array([20.0, 0.0, 0.0, 0.0, 6.0])
    fronts, speeds = [], []
    for _ in range(200):
        plan = gpir.plan(ego, standing_across(40.0), 10.0, {"car": AgentState(4.5, 1.8, 0.0)})
        ego = rk4_step(ego, plan.controls[0, :2], TS, 2.7)
        ego[4] = max(ego[4], 0.0)
        fronts.append(ego[0] + 3.6)
        speeds.append(ego[4])
    assert max(fronts) < 38.92 - 1.0  # the widened car's near edge, less the 1 m infeasibility margin
    assert speeds[-1] < 1.5 and min(speeds) < speeds[0] - 3.0

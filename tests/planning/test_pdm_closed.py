"""PDM-Closed baseline: IDM's equilibrium gap by its formula, and the planner in closed loop behind a leader (it
settles at that gap) and in front of a car standing across the road (it stops before it)."""

import math

import numpy as np
import pytest

from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import AgentState, PlanningContext
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.pdm_closed import IDMParameters, PDMClosedConfig, PDMClosedPlanner, idm_acceleration
from riskplan.prediction.base import AgentPrediction

IDM = IDMParameters()
TS = 0.05


def equilibrium_gap(v: float, v0: float, p: IDMParameters = IDM) -> float:
    """IDM at v = v_leader has a = 0 where (s*/s)^2 = 1 - (v/v0)^delta, s* = s0 + v T."""
    return (p.min_gap_m + v * p.headway_s) / math.sqrt(1.0 - (v / v0) ** p.exponent)


def test_idm_is_at_rest_at_its_equilibrium_gap():
    gap = equilibrium_gap(6.0, 10.0)
    assert idm_acceleration(np.array([6.0]), np.array([10.0]), np.array([gap]), np.array([6.0]), IDM)[0] == (
        pytest.approx(0.0, abs=1e-12))
    assert idm_acceleration(np.array([6.0]), np.array([10.0]), np.array([gap - 1]), np.array([6.0]), IDM)[0] < 0
    free = idm_acceleration(np.array([5.0]), np.array([10.0]), np.array([np.inf]), np.array([0.0]), IDM)[0]
    assert free == pytest.approx(IDM.accel * (1 - 0.5**4))


def planner() -> PDMClosedPlanner:
    lane = Lane("road", np.array([[-50.0, 0.0], [400.0, 0.0]]), width=3.5, speed_limit=10.0)
    reference = ReferencePath.from_polyline(lane.centerline)
    ctx = PlanningContext(reference=reference, Ts=TS, wheelbase=2.7, lane_graph=LaneGraph([lane]))
    return PDMClosedPlanner(PDMClosedConfig(), ctx)


def straight_prediction(x: float, v: float, dt: float = 0.1, steps: int = 60) -> AgentPrediction:
    t = dt * np.arange(1, steps + 1)
    return AgentPrediction("lead", np.stack([x + v * t, np.zeros_like(t), np.zeros_like(t)], axis=1)[None],
                           np.ones(1), dt)


def drive(pdm: PDMClosedPlanner, ego: np.ndarray, lead_x: float, lead_v: float, seconds: float):
    """Closed loop with a bicycle plant; the leader's constant-velocity future is the prediction."""
    for k in range(int(seconds / TS)):
        x = lead_x + lead_v * k * TS
        plan = pdm.plan(ego, {"lead": straight_prediction(x, lead_v)}, 10.0, {"lead": AgentState(4.5, 1.8, lead_v)})
        ego = rk4_step(ego, plan.controls[0, :2], TS, 2.7)
        ego[4] = max(ego[4], 0.0)
    return ego, lead_x + lead_v * int(seconds / TS) * TS, plan


def test_follows_a_leader_at_the_idm_equilibrium_gap():
    ego, lead_x, _ = drive(planner(), np.array([0.0, 0.0, 0.0, 0.0, 6.0]), 30.0, 6.0, 25.0)
    gap = lead_x - 2.25 - (ego[0] + 3.6)  # leader's rear bumper to the ego's front bumper
    assert ego[4] == pytest.approx(6.0, abs=0.15)
    # The proposal with the most progress targets the limit (10 m/s): its equilibrium gap at 6 m/s.
    assert gap == pytest.approx(equilibrium_gap(6.0, 10.0), abs=0.6)


def test_stops_before_a_standing_car():
    ego, lead_x, plan = drive(planner(), np.array([0.0, 0.0, 0.0, 0.0, 8.0]), 40.0, 0.0, 15.0)
    gap = lead_x - 2.25 - (ego[0] + 3.6)
    assert ego[4] < 0.1 and 0.0 < gap < 3.0

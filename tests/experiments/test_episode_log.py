"""An episode record as plain data for the Rerun writer: boxes as corners, modes as positions, safety flags, and
the risk grid's values against the Gaussian worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from riskplan.experiments.config import RenderConfig
from riskplan.experiments.episode_log import episode_log
from riskplan.maps.lane_graph import Lane, LaneGraph
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import RiskFieldConfig, RiskParameters
from riskplan.sim.collision import VehicleBox

from .records_fixture import straight_record

FIELD = RiskFieldConfig(a=4.0, b=1.6, gamma=0.9)
P = 0.6  # the one slot's probability


def _risk() -> RiskParameters:
    """Five stages of one slot: at (-15, 0) at stage 0, then at (10, 2) heading +x."""
    params = RiskParameters.empty(5, 2, FIELD)
    params.poses[0, 0] = [-15.0, 0.0, 0.0]
    params.poses[1:, 0] = [10.0, 2.0, 0.0]
    params.probabilities[:, 0] = P
    return params


def _record():
    record = straight_record()  # ego at x = 0, 1, 2 on y = 0, statuses solved / shifted / brake
    record.steps[1].status = "yield"
    record.lane_graph = LaneGraph([Lane("main", np.array([[-50.0, 0.0], [60.0, 0.0]]), width=4.0),
                                   Lane("far", np.array([[0.0, 300.0], [10.0, 300.0]]))])  # fmt: skip
    record.risk_config = FIELD
    for step in record.steps:
        step.vehicles = [VehicleBox("car.1", 10.0, 2.0, 0.0, 5.0, 4.0, 2.0)]
        step.predictions = {"car.1": AgentPrediction("car.1", np.ones((2, 3, 3)), np.array([0.8, 0.2]), 0.5)}
        step.plan_states = np.arange(18.0).reshape(3, 6)
        step.risk_params = _risk()
    return record


def test_steps_as_plain_arrays():
    log = episode_log(_record(), RenderConfig())
    assert [s["t"] for s in log["steps"]] == [0.0, 0.5, 1.0]
    first = log["steps"][0]
    np.testing.assert_allclose(first["vehicles"]["car.1"], [[12.0, 3.0], [8.0, 3.0], [8.0, 1.0], [12.0, 1.0]])
    np.testing.assert_allclose(first["ego"], [[2.25, 0.9], [-2.25, 0.9], [-2.25, -0.9], [2.25, -0.9]])
    positions, probabilities = first["modes"]["car.1"]
    assert positions.shape == (2, 3, 2) and probabilities.tolist() == [0.8, 0.2]
    np.testing.assert_array_equal(first["plan"], [[0, 1], [6, 7], [12, 13]])
    flags = [(s["status"], s["scalars"]["safety_replaced"], s["scalars"]["solver_fallback"]) for s in log["steps"]]
    assert flags == [("solved", 0.0, 0.0), ("yield", 1.0, 0.0), ("brake", 0.0, 1.0)]
    assert log["steps"][2]["scalars"]["speed_mps"] == 2.0
    assert set(log["lanes"]) == {"main"}  # the lane 300 m away is outside the ego's path + 20 m
    (ring,) = log["road"]  # the 4 m wide lane clipped to x in [-20, 23] (the final position x = 3 too)
    assert ring[:, 0].min() == -20.0 and ring[:, 0].max() == 23.0 and np.abs(ring[:, 1]).max() == 2.0


@pytest.mark.parametrize("view, step, discount", [("max", 20, 0.9**4), ("step", 2, 0.9**2)])
def test_risk_grid_matches_the_gaussian(view, step, discount):
    log = episode_log(_record(), RenderConfig(risk_view=view, risk_step=step, animation_grid_m=1.0))
    xs, ys = log["risk_xs"], log["risk_ys"]  # the ego path x in [0, 3], y = 0, plus 20 m, every metre
    assert xs[0] == -20.0 and xs[-1] == 23.0 and ys[0] == -20.0 and ys[-1] == 20.0
    risk = log["steps"][0]["risk"]
    assert risk.shape == (len(ys), len(xs))
    at = lambda x, y: risk[int(np.flatnonzero(ys == y)[0]), int(np.flatnonzero(xs == x)[0])]  # noqa: E731
    # "max" takes stages 0 and 4 (every fourth): the slot at (-15, 0) at stage 0, at (10, 2) at stage 4.
    assert at(10.0, 2.0) == pytest.approx(P * discount)
    assert at(14.0, 2.0) == pytest.approx(P * discount * math.exp(-1.0))  # one length a = 4 m ahead
    assert at(10.0, 3.0) == pytest.approx(P * discount * math.exp(-1.0 / 1.6**2))  # 1 m across, b = 1.6 m
    assert at(-15.0, 0.0) == pytest.approx(P if view == "max" else 0.0, abs=1e-12)

"""Risk potential field (docs/method.md): numpy and CasADi versions against hand-computed values, slot filling,
discounting once, and mode pruning."""

import math

import numpy as np
import pytest

from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import (
    RiskFieldConfig,
    RiskParameters,
    casadi_field_function,
    evaluate_field,
    evaluate_field_grid,
    risk_parameters,
)

CFG = RiskFieldConfig(a=4.0, b=1.6, gamma=0.9, time_gap_s=0.0)


def one_mode_params(x: float, y: float, yaw: float, p: float, stages: int = 3, slots: int = 2) -> RiskParameters:
    """One mode in slot 0 at a fixed pose for every stage; the other slots empty."""
    params = RiskParameters.empty(stages, slots, CFG)
    params.poses[:, 0] = [x, y, yaw]
    params.probabilities[:, 0] = p
    params.slot_agents[0] = "car"
    return params


def casadi_values(params: RiskParameters, points: np.ndarray) -> np.ndarray:
    """The CasADi field at ``points [P, 2]`` for every stage: ``[S, P]``."""
    f = casadi_field_function(params.num_slots, CFG, num_points=len(points))
    vectors = params.stage_vectors()
    return np.stack([np.asarray(f(points.T, vectors[k])).ravel() for k in range(params.num_stages)])


def test_hand_value_rotated_90_degrees():
    # A car at (10, 5) heading north (yaw = 90 deg). A point 3 m north and 1 m east of it is dx = 3 along the
    # heading and dy = -1 across it (east is the car's right).
    params = one_mode_params(10.0, 5.0, math.pi / 2, p=0.7)
    point = np.array([[11.0, 8.0]])
    expected = [0.7 * math.exp(-(3.0**2 / 16.0 + 1.0**2 / 2.56)) * 0.9**k for k in range(3)]
    assert evaluate_field(params, point, CFG)[:, 0] == pytest.approx(expected, rel=1e-12)
    assert casadi_values(params, point)[:, 0] == pytest.approx(expected, rel=1e-12)
    # The same offset but swapped (3 m east, 1 m north) is across the heading: much smaller.
    across = 0.7 * math.exp(-(1.0**2 / 16.0 + 3.0**2 / 2.56))
    assert evaluate_field(params, np.array([[13.0, 6.0]]), CFG)[0, 0] == pytest.approx(across, rel=1e-12)


def test_numpy_and_casadi_agree_on_many_modes_and_points():
    rng = np.random.default_rng(0)
    stages, slots = 4, 5
    params = RiskParameters(
        poses=np.concatenate([rng.uniform(-10, 10, (stages, slots, 2)), rng.uniform(-4, 4, (stages, slots, 1))], -1),
        probabilities=rng.dirichlet(np.ones(slots), size=stages),
        discount=CFG.gamma ** np.arange(stages),
        slot_agents=["a"] * slots,
        lengths=rng.uniform(2.0, 9.0, (stages, slots)),  # speed-dependent lengths differ per slot and stage
    )
    points = rng.uniform(-12, 12, (7, 2))
    ref = evaluate_field(params, points, CFG)
    assert np.abs(ref).max() > 1e-3  # not a vacuous comparison
    assert casadi_values(params, points) == pytest.approx(ref, rel=1e-10, abs=1e-15)
    # Per-stage points give the same as shared points.
    per_stage = evaluate_field(params, np.broadcast_to(points, (stages, 7, 2)), CFG)
    assert per_stage == pytest.approx(ref, rel=1e-14)


def test_empty_slots_give_zero():
    params = RiskParameters.empty(5, 4, CFG)
    points = np.array([[0.0, 0.0], [1.0, 2.0]])  # at the zero pose of the empty slots
    assert np.all(evaluate_field(params, points, CFG) == 0.0)
    assert np.all(casadi_values(params, points) == 0.0)
    assert risk_parameters({}, np.linspace(0, 1, 5), np.zeros(2), CFG, 2, 3).probabilities.sum() == 0.0


def test_peak_equals_discount_times_probability_sum_and_grid_layout():
    params = one_mode_params(2.0, -1.0, 0.3, p=0.25, stages=4)
    params.poses[:, 1] = [2.0, -1.0, -1.2]  # a second mode at the same spot, another heading
    params.probabilities[:, 1] = 0.75
    peak = evaluate_field(params, np.array([[2.0, -1.0]]), CFG)[:, 0]
    assert peak == pytest.approx(CFG.gamma ** np.arange(4), rel=1e-12)  # sum_j p_j = 1 at the common centre
    xs, ys = np.array([0.0, 2.0, 4.0]), np.array([-1.0, 3.0])
    grid = evaluate_field_grid(params, xs, ys, CFG)
    assert grid.shape == (4, 2, 3)
    assert grid[2, 0, 1] == pytest.approx(peak[2]) and grid[2, 1, 0] == pytest.approx(
        evaluate_field(params, np.array([[0.0, 3.0]]), CFG)[2, 0]
    )


def prediction(agent_id: str, x0: float, y0: float, probabilities, vx: float = 5.0, dt: float = 0.5) -> AgentPrediction:
    """Modes driving east from (x0, y0) at vx, mode k shifted 1 m north per k (distinguishable positions)."""
    t = dt * np.arange(1, 13)
    k = len(probabilities)
    traj = np.zeros((k, 12, 3))
    traj[:, :, 0] = x0 + vx * t
    traj[:, :, 1] = y0 + np.arange(k)[:, None]
    return AgentPrediction(agent_id, traj, np.asarray(probabilities, dtype=float), dt)


def test_risk_parameters_slots_positions_and_single_discount():
    times = np.array([0.0, 0.25, 1.0])
    preds = {"car": prediction("car", 20.0, 0.0, [0.6, 0.4])}
    params = risk_parameters(preds, times, np.zeros(2), CFG, max_agents=2, max_modes=3, mode_coverage=1.0)
    assert params.slot_agents == ["car", "car", "", "", "", ""]
    assert params.probabilities[0].tolist() == pytest.approx([0.6, 0.4, 0, 0, 0, 0])
    # Positions interpolated in time (time 0 extrapolated back from the first two steps): x = 20 + 5 t.
    assert params.poses[:, 0, 0] == pytest.approx(20.0 + 5.0 * times)
    assert params.poses[:, 1, 1] == pytest.approx([1.0, 1.0, 1.0])
    assert params.discount == pytest.approx(CFG.gamma ** np.arange(3))
    # At the mode-0 centre at stage 2 the field is gamma^2 * (0.6 + 0.4 * exp(-1 / b^2)): discounted exactly once.
    value = evaluate_field(params, np.array([[25.0, 0.0]]), CFG)[2, 0]
    assert value == pytest.approx(0.81 * (0.6 + 0.4 * math.exp(-1 / 2.56)), rel=1e-12)
    vectors = params.stage_vectors()
    assert vectors.shape == (3, 1 + 5 * 6) and vectors[2, 0] == pytest.approx(0.81)
    assert vectors[1, 1:6] == pytest.approx([21.25, 0.0, 0.0, 0.6, CFG.a])


def test_field_length_grows_with_predicted_speed():
    # time_gap_s 0.5: a car at 5 m/s gets a = a0 + 2.5 m at every stage, a standing one a0; the value one field
    # length ahead of the car's centre is exp(-1) either way (the Gaussian's own definition).
    config = RiskFieldConfig(a=3.0, b=1.6, gamma=1.0, time_gap_s=0.5)
    times = np.array([0.0, 0.5, 1.0])
    preds = {"fast": prediction("fast", 0.0, 0.0, [1.0], vx=5.0), "standing": prediction("standing", 0.0, 20.0, [1.0], vx=0.0)}
    params = risk_parameters(preds, times, np.zeros(2), config, max_agents=2, max_modes=1)
    fast, standing = params.slot_agents.index("fast"), params.slot_agents.index("standing")
    assert params.lengths[:, fast] == pytest.approx([5.5, 5.5, 5.5])
    assert params.lengths[:, standing] == pytest.approx([3.0, 3.0, 3.0])
    ahead = params.poses[1, fast, :2] + [5.5, 0.0]
    assert evaluate_field(params, ahead[None], config)[1, 0] == pytest.approx(math.exp(-1.0), rel=1e-6)


def test_mode_pruning_coverage_max_modes_and_renormalisation():
    times = np.array([0.0, 0.5])
    probs = [0.1, 0.5, 0.15, 0.25]  # ranked: 0.5 (mode 1), 0.25 (mode 3), 0.15 (mode 2), 0.1 (mode 0)
    preds = {"car": prediction("car", 0.0, 0.0, probs)}
    by_coverage = risk_parameters(preds, times, np.zeros(2), CFG, 1, 6, mode_coverage=0.75)
    assert by_coverage.slot_agents == ["car", "car", "", "", "", ""]
    assert by_coverage.probabilities[0, :2] == pytest.approx([0.5 / 0.75, 0.25 / 0.75])
    assert by_coverage.poses[0, :2, 1] == pytest.approx([1.0, 3.0])  # the likeliest modes, in rank order
    by_count = risk_parameters(preds, times, np.zeros(2), CFG, 1, 3, mode_coverage=1.0)
    assert by_count.probabilities[0] == pytest.approx(np.array([0.5, 0.25, 0.15]) / 0.9)
    everything = risk_parameters(preds, times, np.zeros(2), CFG, 1, 4, mode_coverage=1.0)
    assert sorted(everything.probabilities[0]) == pytest.approx(sorted(probs))
    # Probabilities that do not sum to one are normalised, so every agent weighs 1 in total.
    unnormalised = {"car": prediction("car", 0.0, 0.0, [2.0, 2.0])}
    params = risk_parameters(unnormalised, times, np.zeros(2), CFG, 1, 2, mode_coverage=1.0)
    assert params.probabilities.sum(axis=1) == pytest.approx([1.0, 1.0])


def test_nearest_agents_fill_the_slots():
    times = np.array([0.0])
    preds = {name: prediction(name, x, 0.0, [1.0]) for name, x in (("far", 50.0), ("near", 8.0), ("mid", 20.0))}
    params = risk_parameters(preds, times, np.array([0.0, 0.0]), CFG, max_agents=2, max_modes=2)
    assert params.slot_agents == ["near", "", "mid", ""]
    assert params.poses[0, [0, 2], 0] == pytest.approx([8.0, 20.0])

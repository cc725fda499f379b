"""Prediction containers: pruning, ranking and time interpolation checked by hand."""

import numpy as np
import pytest

from riskplan.prediction.base import AgentPrediction, AgentTrack, Scene, path_speeds
from riskplan.prediction.constant_velocity import ConstantVelocityPredictor


def make_pred(probs):
    K = len(probs)
    traj = np.zeros((K, 4, 3))
    traj[:, :, 0] = np.arange(1, 5) * 1.0 + np.arange(K)[:, None] * 10.0  # mode k at x = 10k + t/dt
    return AgentPrediction("a", traj, np.array(probs), dt=0.5)


def test_pruned_keeps_coverage_and_renormalises():
    p = make_pred([0.1, 0.5, 0.3, 0.1]).pruned(coverage=0.8)
    assert np.allclose(p.probabilities, [0.5 / 0.8, 0.3 / 0.8])
    assert p.trajectories[0, 0, 0] == pytest.approx(11.0)  # mode 1 first
    assert make_pred([0.1, 0.5, 0.3, 0.1]).pruned(0.95, max_modes=1).num_modes == 1


def test_at_times_interpolates_and_holds():
    p = make_pred([1.0])
    out = p.at_times(np.array([0.0, 0.25, 0.5, 1.75, 5.0]))
    # x(t) = 2 t for t in [0.5, 2]; extrapolated back to t = 0 -> 0; held after the horizon.
    assert np.allclose(out[0, :, 0], [0.0, 0.5, 1.0, 3.5, 4.0])


def test_at_times_equals_np_interp_per_mode_and_column():
    """Against ``np.interp`` one mode and column at a time, knots at 0 (extrapolated back), dt, ..., T dt; yaw
    unwrapped across +-pi; also a one-step trajectory (held)."""
    rng = np.random.default_rng(5)
    traj = rng.normal(size=(3, 6, 3)) * 5
    traj[..., 2] = (np.pi - 0.1 + 0.15 * np.arange(6) + rng.normal(size=(3, 6)) * 0.01 + np.pi) % (2 * np.pi) - np.pi
    times = np.array([-0.1, 0.0, 0.05, 0.3, 0.5, 1.23, 2.9, 3.0, 4.2])
    for t_traj in (traj, traj[:, :1]):
        pred = AgentPrediction("a", t_traj, np.full(3, 1 / 3), 0.5)
        got = pred.at_times(times)
        T = t_traj.shape[1]
        for k in range(3):
            for j in range(3):
                col = np.unwrap(t_traj[k, :, 2]) if j == 2 else t_traj[k, :, j]
                first = col[0] - (col[1] - col[0]) if T >= 2 else col[0]
                want = np.interp(times, 0.5 * np.arange(T + 1), np.concatenate([[first], col]))
                np.testing.assert_allclose(got[k, :, j], want, atol=1e-12)


def test_path_speeds_are_the_norm_of_np_gradient():
    """Uniform times (the central-difference formula), the planner's ``Ts * arange`` (not exactly uniform in floating
    point: the non-uniform formula) and irregular times; fewer than two times give zeros."""
    rng = np.random.default_rng(2)
    positions = rng.normal(size=(4, 81, 2)) * 10
    for times in (np.arange(81) * 0.5, 0.05 * np.arange(81), np.cumsum(rng.uniform(0.01, 0.2, 81))):
        expected = np.linalg.norm(np.gradient(positions, times, axis=1), axis=-1)
        np.testing.assert_allclose(path_speeds(positions, times), expected, rtol=1e-12, atol=1e-12)
    assert path_speeds(positions[:, :1], np.zeros(1)).tolist() == [[0.0]] * 4


def test_track_resample_oldest_first():
    times = np.arange(0, 3.01, 0.05)
    states = np.zeros((len(times), 6))
    states[:, 0] = 2.0 * times
    tr = AgentTrack("a", times, states)
    h = tr.resample(0.5, 4)
    assert np.allclose(h[:, 0], 2.0 * np.array([1.0, 1.5, 2.0, 2.5, 3.0]))


def test_csp_constant_speed_along_heading():
    states = np.array([[0.0, 0.0, np.pi / 2, 4.0, 0.0, 0.0]])
    scene = Scene(t=0.0, agents={"ego": AgentTrack("ego", np.zeros(1), states), "b": AgentTrack("b", np.zeros(1), states)}, ego_id="ego")
    preds = ConstantVelocityPredictor(horizon=2.0, dt=0.5).predict(scene)
    assert list(preds) == ["b"]
    assert np.allclose(preds["b"].trajectories[0, :, 1], [2.0, 4.0, 6.0, 8.0])
    assert np.allclose(preds["b"].trajectories[0, :, 0], 0.0, atol=1e-12)

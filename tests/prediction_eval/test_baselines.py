"""Baselines on synthetic Samples with analytic answers, through the evaluation's path (registry -> predictor on
``Scene.from_samples``): CV on constant velocity, the physics oracle on motions that one of the devkit's kinematic
models reproduces exactly, constant speed along hand-made paths."""

from __future__ import annotations

import numpy as np
import pytest
from pred_eval_fixtures import DT, STEPS, make_sample, poses, straight_history

from riskplan.experiments.prediction_eval.evaluate import predict_all
from riskplan.experiments.prediction_eval.methods import make_predictors
from riskplan.experiments.prediction_eval.metrics import RankedBatch, prediction_metrics

T = DT * np.arange(1, STEPS + 1)


def _predict(method: str, sample):
    (scored,) = make_predictors([method], DT, None)
    (pred,) = predict_all(scored, [sample], batch_size=4, dt=DT)
    return pred


def _ade1(method: str, sample) -> float:
    batch = RankedBatch.from_mode_sets([_predict(method, sample)])
    return float(prediction_metrics(batch, sample.future[None, :, :2], ks=[1])["MinADE_1"][0])


def test_cv_is_exact_on_a_constant_velocity_sample():
    v = 7.3
    sample = make_sample(np.column_stack([v * T, np.zeros(STEPS)]), history=straight_history(v), origin=(50, -3, 1.1))
    pred = _predict("csp", sample)
    assert pred.num_modes == 1 and pred.probabilities[0] == 1.0
    np.testing.assert_allclose(pred.trajectories[0, :, :2], sample.future[:, :2], atol=1e-12)
    assert _ade1("csp", sample) == pytest.approx(0.0, abs=1e-12)


def test_physics_oracle_picks_the_kinematic_model_that_matches():
    v, w = 6.0, 0.3
    # constant speed and yaw rate, integrated as the devkit's model does (heading advanced after each step)
    yaw = w * DT * np.arange(STEPS)
    turn = np.cumsum(v * DT * np.column_stack([np.cos(yaw), np.sin(yaw)]), axis=0)
    hist = straight_history(v)
    hist[-1, 5] = w
    turning = make_sample(turn, history=hist)
    assert _ade1("physics_oracle", turning) == pytest.approx(0.0, abs=1e-9)
    assert _ade1("csp", turning) > 1.0

    a = -1.2  # constant acceleration along the heading: x = v t + a t^2 / 2
    hist = straight_history(v)
    hist[-1, 4] = a
    braking = make_sample(np.column_stack([v * T + 0.5 * a * T**2, np.zeros(STEPS)]), history=hist)
    assert _ade1("physics_oracle", braking) == pytest.approx(0.0, abs=1e-9)
    oracle, cv = make_predictors(["physics_oracle", "csp"], DT, None)
    assert oracle.oracle and not cv.oracle and (oracle.name, cv.name) == ("PhysicsOracle (ORACLE)", "CSP")


def test_constant_speed_along_every_path():
    v = 2.0  # 1 m per 0.5 s step
    straight = poses(np.array([[-5.0, 0.0], [20.0, 0.0], [60.0, 0.0]]))  # starts behind the target
    left = poses(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 40.0]]))
    short = poses(np.array([[0.0, 0.0], [2.5, 0.0], [5.0, 0.0]]))  # ends before the horizon: extended straight
    paths = np.stack([straight, left, short])
    sample = make_sample(np.column_stack([v * T, np.zeros(STEPS)]), history=straight_history(v), paths=paths)
    pred = _predict("cs_paths", sample)
    assert pred.num_modes == 3
    np.testing.assert_allclose(pred.probabilities, 1.0 / 3)
    s = np.arange(1, 13, dtype=float)
    np.testing.assert_allclose(pred.trajectories[0, :, :2], np.column_stack([s, np.zeros(12)]), atol=1e-9)
    expected_left = np.array([[min(x, 10.0), max(x - 10.0, 0.0)] for x in s])
    np.testing.assert_allclose(pred.trajectories[1, :, :2], expected_left, atol=1e-9)
    np.testing.assert_allclose(pred.trajectories[1, -1, 2], np.pi / 2, atol=1e-9)
    np.testing.assert_allclose(pred.trajectories[2, :, :2], np.column_stack([s, np.zeros(12)]), atol=1e-9)


def test_constant_speed_paths_falls_back_to_cv_without_paths():
    sample = make_sample(np.column_stack([3.0 * T, np.zeros(STEPS)]), history=straight_history(3.0))
    pred = _predict("cs_paths", sample)
    assert pred.num_modes == 1
    np.testing.assert_allclose(pred.trajectories[0, :, :2], sample.future[:, :2], atol=1e-12)


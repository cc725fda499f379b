"""Prediction at a configured rate: between predictions the last one is aged, so it still starts dt after now."""

from __future__ import annotations

import numpy as np
import pytest

from riskplan.experiments.closed_loop import PredictionSchedule
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.prediction.constant_velocity import ConstantVelocityPredictor


class CountingCSP(ConstantVelocityPredictor):
    """The real constant-speed predictor, counting its calls."""

    calls = 0

    def predict(self, scene):
        self.calls += 1
        return super().predict(scene)


def scene(t: float) -> Scene:
    # One agent at x = 10 t driving +x at 10 m/s.
    track = AgentTrack("a", np.array([t]), np.array([[10.0 * t, 0.0, 0.0, 10.0, 0.0, 0.0]]))
    return Scene(t=t, agents={"a": track})


def test_predicts_every_period_and_ages_in_between():
    csp = CountingCSP(horizon=2.0, dt=0.5)
    schedule = PredictionSchedule(csp, period_s=0.1, dt=0.05)
    first, took = schedule.predictions(0.0, lambda: scene(0.0))
    assert csp.calls == 1 and took is not None
    np.testing.assert_allclose(first["a"].trajectories[0, :, 0], [5.0, 10.0, 15.0, 20.0])
    second, took = schedule.predictions(0.05, lambda: scene(0.05))
    assert csp.calls == 1 and took is None
    # Made at t = 0 and used at t = 0.05: poses at 0.05 + 0.5 k seconds after the prediction was made.
    np.testing.assert_allclose(second["a"].trajectories[0, :, 0], [5.5, 10.5, 15.5, 20.0])  # last pose held
    assert second["a"].dt == 0.5
    schedule.predictions(0.10, lambda: scene(0.10))
    assert csp.calls == 2


def test_every_step_by_default():
    csp = CountingCSP()
    schedule = PredictionSchedule(csp, period_s=0.05, dt=0.05)
    for k in range(3):
        schedule.predictions(0.05 * k, lambda: scene(0.0))
    assert csp.calls == 3


@pytest.mark.parametrize("period", [0.04, 0.05, 0.06])
def test_period_rounds_to_whole_steps_at_least_one(period):
    assert PredictionSchedule(CountingCSP(), period_s=period, dt=0.05).period_steps == 1

"""The causal estimator of acceleration, yaw rate and speed, against hand-worked and analytic values."""

import numpy as np
import pytest

from riskplan.data.kinematics import (
    RATE_WINDOW_S,
    backward_rate,
    causal_rates,
    causal_rates_by_run,
    lookback_index,
)
from riskplan.sim.world import observed_track


def test_lookback_reaches_the_sample_half_a_second_back_or_the_first():
    times = np.arange(0.0, 1.01, 0.1)
    # 0.0..0.4 have less than 0.5 s of past: the first sample; from 0.5 on exactly 5 steps back.
    assert lookback_index(times).tolist() == [0, 0, 0, 0, 0, 0, 1, 2, 3, 4, 5]


def test_backward_rate_by_hand():
    times = np.array([0.0, 0.5, 1.0, 1.5])
    speed = np.array([10.0, 11.0, 13.0, 12.0])
    # (11 - 10) / 0.5, (13 - 11) / 0.5, (12 - 13) / 0.5; nothing before the first sample.
    assert backward_rate(times, speed) == pytest.approx([0.0, 2.0, 4.0, -2.0])


def test_yaw_rate_wraps_across_pi():
    times = np.array([0.0, 0.5])
    yaw = np.array([np.pi - 0.05, -np.pi + 0.05])  # +0.1 rad across the +-pi seam
    assert backward_rate(times, yaw, angle=True)[1] == pytest.approx(0.2)


@pytest.mark.parametrize("dt", [0.05, 0.1, 0.5])
def test_same_quantity_at_every_sampling_rate(dt):
    """A car on a circle, speeding up: a and yaw rate at the same instants are the same numbers at 20, 10 and 2 Hz
    (the difference always spans exactly the window), and they equal the analytic mean rates over that window."""
    t = np.round(np.arange(0.0, 4.0 + 1e-9, dt), 9)
    speed = 5.0 + 1.5 * t
    yaw = 0.3 * t + 0.1 * t**2  # yaw rate 0.3 + 0.2 t
    accel, yaw_rate = causal_rates(t, yaw, speed)
    late = t >= RATE_WINDOW_S - 1e-9
    assert accel[late] == pytest.approx(np.full(late.sum(), 1.5))
    # mean of 0.3 + 0.2 s over [t - 0.5, t] = 0.3 + 0.2 (t - 0.25)
    assert yaw_rate[late] == pytest.approx(0.3 + 0.2 * (t[late] - 0.25))


def test_no_sample_reads_the_future():
    rng = np.random.default_rng(0)
    t = np.arange(0.0, 3.0, 0.1)
    yaw, speed = rng.normal(size=len(t)), rng.uniform(0, 10, len(t))
    a0, w0 = causal_rates(t, yaw, speed)
    yaw2, speed2 = yaw.copy(), speed.copy()
    yaw2[15:], speed2[15:] = rng.normal(size=len(t) - 15), rng.uniform(0, 10, len(t) - 15)
    a1, w1 = causal_rates(t, yaw2, speed2)
    assert np.array_equal(a0[:15], a1[:15]) and np.array_equal(w0[:15], w1[:15])


def test_a_gap_restarts_the_estimate():
    t = np.arange(8) * 0.5
    speed = np.array([1.0, 2.0, 0.0, 0.0, 5.0, 6.0, 8.0, 0.0])
    valid = np.array([1, 1, 0, 0, 1, 1, 1, 0], bool)
    accel, yaw_rate = causal_rates_by_run(t, np.zeros(8), speed, valid)
    assert accel.tolist() == pytest.approx([0.0, 2.0, 0.0, 0.0, 0.0, 2.0, 4.0, 0.0])
    assert not yaw_rate.any()


def test_observed_track_adds_the_rates_and_drops_rows_before_since():
    t = np.round(np.arange(-1.0, 0.01, 0.05), 9)
    rows = np.column_stack([t, 2.0 * t, np.zeros_like(t), 0.4 * t, 8.0 + 2.0 * t])
    track = observed_track("car", rows, since=-0.5, length=4.0, width=1.8)
    assert track.times[0] == pytest.approx(-0.5) and track.times[-1] == pytest.approx(0.0)
    assert track.states.shape == (11, 6)
    assert track.states[:, 4] == pytest.approx(np.full(11, 2.0))  # every kept row had 0.5 s of past
    assert track.states[:, 5] == pytest.approx(np.full(11, 0.4))
    assert track.states[:, :4] == pytest.approx(rows[-11:, 1:5])

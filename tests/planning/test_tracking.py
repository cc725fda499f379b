"""Reference-following rollouts (``riskplan.planning.tracking``, compiled): against the analytic solution on a
straight road, and against the plain numpy formulation (kept here as the independent reference) on a curved road
with sideways offsets, for acceleration tables and for a policy."""

import numpy as np
import pytest

from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.bicycle import rk4_step, rk4_step_scalar
from riskplan.planning.tracking import (LOOKAHEAD_TIME_S, MIN_LOOKAHEAD_M, follow_reference, refine_theta,
                                        stopping_accelerations)

TS, WHEELBASE, DELTA_MAX, DELTA_DOT_MAX, A_MIN = 0.05, 2.7, 0.6, 1.0, -6.0


def arc() -> ReferencePath:
    t = np.linspace(0.0, np.pi, 60)
    return ReferencePath.from_polyline(np.stack([40.0 * np.cos(t), 40.0 * np.sin(t)], axis=1))


def numpy_rollout(x0, policy, reference, steps, offsets, speed_limit):
    """The rollout written with numpy over all profiles at once (the formulation before compiling)."""

    def at(theta):
        t = np.clip(theta, reference.theta[0], reference.theta[-1])
        return tuple(np.interp(t, reference.theta, col) for col in (reference.xy[:, 0], reference.xy[:, 1], reference.phi))

    def refine(theta, x, y):
        for _ in range(2):
            rx, ry, phi = at(theta)
            theta = theta + np.cos(phi) * (x - rx) + np.sin(phi) * (y - ry)
        return np.clip(theta, reference.theta[0], reference.theta[-1])

    x = np.tile(x0, (len(offsets), 1))
    states, controls = [x.copy()], []
    for k in range(steps):
        v, delta = x[:, 4], x[:, 3]
        a = np.maximum(policy(k, x), A_MIN)
        a = np.minimum(a, np.maximum((speed_limit - v) / TS, np.minimum(a, 0.0)))
        a = np.maximum(a, -v / TS)
        px, py, phi = at(x[:, 5] + np.maximum(MIN_LOOKAHEAD_M, LOOKAHEAD_TIME_S * v))
        px, py = px - offsets * np.sin(phi), py + offsets * np.cos(phi)
        dx, dy = px - x[:, 0], py - x[:, 1]
        alpha = np.arctan2(dy, dx) - x[:, 2]
        target = np.clip(np.arctan(2.0 * WHEELBASE * np.sin(alpha) / np.maximum(np.hypot(dx, dy), 1e-3)), -DELTA_MAX,
                         DELTA_MAX)
        delta_dot = np.clip((target - delta) / TS, -DELTA_DOT_MAX, DELTA_DOT_MAX)
        nxt = rk4_step(x[:, :5].T, np.stack([delta_dot, a]), TS, WHEELBASE).T
        nxt[:, 4] = np.maximum(nxt[:, 4], 0.0)
        theta = refine(x[:, 5] + TS * v, nxt[:, 0], nxt[:, 1])
        controls.append(np.stack([delta_dot, a, (theta - x[:, 5]) / TS], axis=1))
        x = np.concatenate([nxt, theta[:, None]], axis=1)
        states.append(x.copy())
    return np.stack(states, axis=1), np.stack(controls, axis=1)


def test_constant_acceleration_on_a_straight_road_is_the_analytic_motion():
    road = ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))
    accelerations = np.array([1.5, 0.0, -1.0])
    v0, N = 8.0, 80
    states, controls = follow_reference(np.array([0.0, 0.0, 0.0, 0.0, v0, 0.0]), np.repeat(accelerations[:, None], N, 1),
                                        road, TS, WHEELBASE, 30.0, DELTA_MAX, DELTA_DOT_MAX, A_MIN)
    t = TS * np.arange(N + 1)
    s = v0 * t[None] + accelerations[:, None] * t[None] ** 2 / 2
    np.testing.assert_allclose(states[..., 0], s, atol=1e-9)
    np.testing.assert_allclose(states[..., 4], v0 + accelerations[:, None] * t[None], atol=1e-9)
    np.testing.assert_allclose(states[..., 5], s, atol=1e-9)  # the arc length follows the rear axle
    np.testing.assert_allclose(states[..., 1:4], 0.0, atol=1e-12)
    np.testing.assert_allclose(controls[..., 1], np.repeat(accelerations[:, None], N, 1), atol=1e-12)


def test_rollouts_match_the_numpy_formulation_on_a_curve():
    reference, rng = arc(), np.random.default_rng(3)
    for _ in range(5):
        x0 = np.array([40.0 + rng.normal(0, 0.5), rng.normal(0, 0.5), np.pi / 2 + rng.normal(0, 0.1),
                       rng.normal(0, 0.05), rng.uniform(0, 15), 0.0])
        x0[5] = refine_theta(reference, np.zeros(1), x0[:1], x0[1:2])[0]
        table, offsets = rng.uniform(-7.0, 3.0, (9, 80)), rng.normal(0, 1, 9)
        expected = numpy_rollout(x0, lambda k, _x: table[:, k], reference, 80, offsets, 12.0)
        got = follow_reference(x0, table, reference, TS, WHEELBASE, 12.0, DELTA_MAX, DELTA_DOT_MAX, A_MIN, offsets)
        for e, g in zip(expected, got):
            np.testing.assert_allclose(g, e, rtol=0, atol=1e-9)

        def policy(_k, x):
            return 1.0 - 0.5 * x[:, 4]  # a policy sees the current states

        expected = numpy_rollout(x0, policy, reference, 80, offsets, 12.0)
        got = follow_reference(x0, policy, reference, TS, WHEELBASE, 12.0, DELTA_MAX, DELTA_DOT_MAX, A_MIN, offsets,
                               steps=80)
        for e, g in zip(expected, got):
            np.testing.assert_allclose(g, e, rtol=0, atol=1e-9)


def test_compiled_bicycle_step_is_rk4_step():
    rng = np.random.default_rng(5)
    for _ in range(50):
        state, control = rng.normal(0, [20, 20, 3, 0.4, 5]), rng.normal(0, [1, 3])
        np.testing.assert_allclose(rk4_step_scalar(*state, *control, TS, WHEELBASE),
                                   rk4_step(state, control, TS, WHEELBASE), rtol=0, atol=1e-12)


@pytest.mark.parametrize("v0, distance, cap", [(1.6, 8.5, 10.0), (0.0, 12.0, 10.0), (4.0, 40.0, 6.0)])
def test_the_approach_profile_is_the_time_optimal_stop_at_the_point(v0, distance, cap):
    """Accelerate at a, (cruise at the cap,) brake at b: the closed-form peak speed and arrival time of the
    time-optimal stop, v_p^2 = (2 a b d + b v0^2) / (a + b) capped, on a straight road with the compiled rollout."""
    a, b, N = 1.0, 2.0, 400
    profile, feasible = stopping_accelerations(v0, distance, N, TS, A_MIN, a, b, cap)
    road = ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))
    states, _ = follow_reference(np.array([0.0, 0.0, 0.0, 0.0, v0, 0.0]), profile[None], road, TS, WHEELBASE, cap,
                                 DELTA_MAX, DELTA_DOT_MAX, A_MIN)
    v_peak = min(np.sqrt((2 * a * b * distance + b * v0**2) / (a + b)), cap)
    cruise = distance - (v_peak**2 - v0**2) / (2 * a) - v_peak**2 / (2 * b)  # metres at the peak speed (0 uncapped)
    arrival = (v_peak - v0) / a + cruise / v_peak + v_peak / b
    speeds, position = states[0, :, 4], states[0, :, 0]
    assert feasible
    assert speeds.max() == pytest.approx(v_peak, abs=a * TS + 1e-9)
    assert position[-1] == pytest.approx(distance, abs=0.05) and position.max() <= distance + 0.05
    stopped = TS * np.flatnonzero(speeds < 1e-6)
    assert stopped[stopped > 0].min() == pytest.approx(arrival, abs=3 * TS)
    assert (np.diff(speeds) <= a * TS + 1e-9).all() and (np.diff(speeds) >= -b * TS - 1e-6).all()


def test_without_an_approach_the_stop_is_one_constant_deceleration():
    profile, feasible = stopping_accelerations(8.0, 16.0, 80, TS, A_MIN)
    assert feasible and np.allclose(profile, -2.0)  # v0^2 / (2 d)
    assert not stopping_accelerations(8.0, 4.0, 80, TS, A_MIN)[1]  # 8 m/s^2 needed, beyond a_min

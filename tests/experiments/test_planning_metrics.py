"""The metrics a planning researcher expects: constant-velocity TTC and nuPlan's comfort bounds, each
against a hand-worked case."""

import math

import numpy as np
import pytest

from riskplan.experiments.closed_loop import time_to_collision
from riskplan.experiments.metrics import comfort_violations
from riskplan.sim.collision import VehicleBox


def test_ttc_head_on_is_gap_over_closing_speed_rounded_up_to_the_step():
    # Centres 20 m apart, 4.5 m cars: a 15.5 m gap closing at 5 + 5 m/s -> contact at 1.55 s, found at 1.6 s.
    ego = VehicleBox("ego", 0.0, 0.0, 0.0, 5.0, 4.5, 1.8)
    other = VehicleBox("o", 20.0, 0.0, math.pi, 5.0, 4.5, 1.8)
    assert time_to_collision(ego, [other]) == pytest.approx(1.6)


def test_ttc_is_infinite_for_a_standing_ego_parallel_lanes_and_beyond_3_s():
    ego = VehicleBox("ego", 0.0, 0.0, 0.0, 5.0, 4.5, 1.8)
    beside = VehicleBox("b", 10.0, 3.5, math.pi, 5.0, 4.5, 1.8)  # opposite lane, passes 1.7 m apart
    far = VehicleBox("f", 60.0, 0.0, math.pi, 5.0, 4.5, 1.8)  # contact after 5.55 s
    assert time_to_collision(ego, [beside, far]) == math.inf
    standing = VehicleBox("ego", 0.0, 0.0, 0.0, 0.0, 4.5, 1.8)
    assert time_to_collision(standing, [VehicleBox("o", 6.0, 0.0, math.pi, 5.0, 4.5, 1.8)]) == math.inf


def straight(speeds: np.ndarray, dt: float = 0.05) -> np.ndarray:
    x = np.concatenate([[0.0], np.cumsum(speeds[:-1] * dt)])
    return np.stack([x, np.zeros_like(x), np.zeros_like(x), np.zeros_like(x), speeds], axis=1)


def test_comfort_bounds_hand_cases():
    dt = 0.05
    t = dt * np.arange(60)
    assert comfort_violations(straight(np.full(60, 8.0)), dt) == []
    assert comfort_violations(straight(12.0 - 2.0 * t), dt) == []  # braking at 2 m/s^2: within every bound
    assert comfort_violations(straight(12.0 - 5.0 * t), dt) == ["lon_acc"]  # 5 m/s^2 exceeds the -4.05 bound
    # Acceleration ramping from -0.5 to -4 m/s^2 over 1.4 s (2.5 m/s^3, within both jerk bounds), then held, and
    # the same change within 0.5 s (7 m/s^3: above the 4.13 longitudinal bound, below 8.37); -4 stays in -4.05.
    for ramp_s, expected in ((1.4, []), (0.5, ["lon_jerk"])):
        j = 3.5 / ramp_s
        v_end = 12.0 - 0.5 * ramp_s - j * ramp_s**2 / 2
        ramp = np.where(t <= ramp_s, 12.0 - 0.5 * t - j * t**2 / 2, v_end - 4.0 * (t - ramp_s))
        assert comfort_violations(straight(ramp), dt) == expected
    # Turning at 1.2 rad/s (above 0.95) at 3 m/s: lateral acceleration 3.6 is within 4.89, the yaw rate is not.
    turning = straight(np.full(60, 3.0))
    turning[:, 2] = 1.2 * t
    assert comfort_violations(turning, dt) == ["yaw_rate"]


def projected_ttc(ego: VehicleBox, others: list[VehicleBox]) -> float:
    """nuPlan's TTC by hand: every box moved along its heading at 0.1 s steps, shapely's overlap test."""
    import shapely

    def moved(b: VehicleBox, tau: float) -> shapely.Polygon:
        return shapely.Polygon(VehicleBox(b.id, b.x + b.v * tau * math.cos(b.yaw), b.y + b.v * tau * math.sin(b.yaw),
                                          b.yaw, b.v, b.length, b.width).corners())

    for tau in 0.1 * np.arange(1, 31):
        if any(moved(ego, tau).intersects(moved(o, tau)) for o in others):
            return float(tau)
    return math.inf


def test_ttc_and_gap_skip_only_vehicles_that_cannot_matter():
    """The distance pre-filters of ``time_to_collision`` and ``nearest_gap`` change no answer: each against the
    unfiltered computation (every vehicle swept; shapely's distance to every box) on random traffic."""
    import shapely

    from riskplan.experiments.closed_loop import nearest_gap

    rng = np.random.default_rng(11)
    hits = 0
    for _ in range(300):
        ego = VehicleBox("ego", 0.0, 0.0, rng.uniform(-3, 3), rng.uniform(0.1, 12), 4.5, 1.8)
        others = [VehicleBox(f"o{i}", *rng.uniform(-40, 40, size=2), rng.uniform(-3, 3), rng.uniform(0, 14), 4.5, 1.8)
                  for i in range(int(rng.integers(1, 8)))]
        unfiltered = projected_ttc(ego, others)
        assert time_to_collision(ego, others) == unfiltered
        hits += unfiltered < math.inf
        distances = shapely.distance(shapely.Polygon(ego.corners()), shapely.polygons([o.corners() for o in others]))
        assert nearest_gap(ego, others) == pytest.approx(float(np.min(distances)), abs=1e-9)
    assert hits > 20

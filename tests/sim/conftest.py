"""Helpers for the simulator tests: a pure-pursuit driver that follows the simulation's reference."""

from __future__ import annotations

import numpy as np
import pytest


def pursuit_control(sim, target_speed: float) -> np.ndarray:
    """``[delta_dot, a]`` steering the rear axle towards the reference point 4+ m ahead at ``target_speed``."""
    x, y, yaw, delta, v = sim.ego_state
    theta = sim.progress()
    lookahead = max(4.0, 1.2 * v)
    tx, ty, _ = sim.reference.evaluate(theta + lookahead)
    alpha = np.arctan2(ty - y, tx - x) - yaw
    wanted = np.arctan(2.0 * sim.wheelbase * np.sin(alpha) / lookahead)
    return np.array([(wanted - delta) / 0.15, 2.0 * (min(target_speed, sim.speed_limit(theta)) - v)])


@pytest.fixture
def pursuit():
    return pursuit_control

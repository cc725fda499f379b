"""Rear-wheel kinematic bicycle (docs/method.md §MPCC): one definition for planner (CasADi) and simulator (numpy).

State ``[x, y, yaw, delta, v]``, input ``[delta_dot, a]``:
``x' = v cos(yaw)``, ``y' = v sin(yaw)``, ``yaw' = v tan(delta) / L``, ``delta' = delta_dot``, ``v' = a``.
``rk4_step_scalar`` is the same step on scalars for compiled (numba) loops: the reference-following rollouts.
"""

from __future__ import annotations

import math
from typing import Any

import casadi as ca
import numpy as np
from numba import njit


def bicycle_rhs(state: Any, control: Any, wheelbase: float, lib: Any = np) -> Any:
    """Time derivative of ``state`` under ``control``; ``lib`` is numpy or casadi so both share the equations."""
    x, y, yaw, delta, v = (state[i] for i in range(5))
    delta_dot, accel = control[0], control[1]
    terms = [v * lib.cos(yaw), v * lib.sin(yaw), v * lib.tan(delta) / wheelbase, delta_dot, accel]
    return ca.vertcat(*terms) if lib is ca else np.array(terms, dtype=float)


def rk4_step(state: Any, control: Any, dt: float, wheelbase: float, lib: Any = np) -> Any:
    """One classical Runge-Kutta step of the bicycle with the control held over ``dt``."""
    k1 = bicycle_rhs(state, control, wheelbase, lib)
    k2 = bicycle_rhs(state + dt / 2 * k1, control, wheelbase, lib)
    k3 = bicycle_rhs(state + dt / 2 * k2, control, wheelbase, lib)
    k4 = bicycle_rhs(state + dt * k3, control, wheelbase, lib)
    return state + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


@njit(cache=True, error_model="numpy")
def _rates(yaw: float, delta: float, v: float, wheelbase: float) -> tuple[float, float, float]:
    """``x', y', yaw'`` of ``bicycle_rhs`` (``delta'`` and ``v'`` are the inputs themselves)."""
    return v * math.cos(yaw), v * math.sin(yaw), v * math.tan(delta) / wheelbase


@njit(cache=True, error_model="numpy")
def rk4_step_scalar(x: float, y: float, yaw: float, delta: float, v: float, delta_dot: float, accel: float, dt: float,
                    wheelbase: float) -> tuple[float, float, float, float, float]:
    """``rk4_step`` of one state (m, m, rad, rad, m/s) under ``delta_dot`` (rad/s) and ``accel`` (m/s^2) held over
    ``dt`` (s), compiled: the same operations in the same order, so the same numbers up to the last bits of the
    trigonometric functions. Returns the next ``x, y, yaw, delta, v``."""
    h = dt / 2
    k1x, k1y, k1w = _rates(yaw, delta, v, wheelbase)
    k2x, k2y, k2w = _rates(yaw + h * k1w, delta + h * delta_dot, v + h * accel, wheelbase)
    k3x, k3y, k3w = _rates(yaw + h * k2w, delta + h * delta_dot, v + h * accel, wheelbase)
    k4x, k4y, k4w = _rates(yaw + dt * k3w, delta + dt * delta_dot, v + dt * accel, wheelbase)
    g = dt / 6
    return (x + g * (k1x + 2 * k2x + 2 * k3x + k4x), y + g * (k1y + 2 * k2y + 2 * k3y + k4y),
            yaw + g * (k1w + 2 * k2w + 2 * k3w + k4w), delta + g * (delta_dot + 2 * delta_dot + 2 * delta_dot + delta_dot),
            v + g * (accel + 2 * accel + 2 * accel + accel))


def simulate(state: np.ndarray, controls: np.ndarray, dt: float, wheelbase: float) -> np.ndarray:
    """Roll the bicycle forward under ``controls [N, 2]``; returns the states ``[N + 1, 5]``."""
    out = [np.asarray(state, dtype=float)]
    for u in controls:
        out.append(rk4_step(out[-1], np.asarray(u, dtype=float), dt, wheelbase))
    return np.stack(out)

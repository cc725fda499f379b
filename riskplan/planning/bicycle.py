"""Rear-wheel kinematic bicycle (method.md §3), one definition for the planner (CasADi) and the simulator (numpy).

State ``[x, y, yaw, delta, v]``, input ``[delta_dot, a]``:
``x' = v cos(yaw)``, ``y' = v sin(yaw)``, ``yaw' = v tan(delta) / L``, ``delta' = delta_dot``, ``v' = a``.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np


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


def simulate(state: np.ndarray, controls: np.ndarray, dt: float, wheelbase: float) -> np.ndarray:
    """Roll the bicycle forward under ``controls [N, 2]``; returns the states ``[N + 1, 5]``."""
    out = [np.asarray(state, dtype=float)]
    for u in controls:
        out.append(rk4_step(out[-1], np.asarray(u, dtype=float), dt, wheelbase))
    return np.stack(out)

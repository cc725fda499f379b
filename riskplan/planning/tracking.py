"""Reference-following rollouts: the kinematic bicycle driven along the reference path by pure pursuit, under given
longitudinal acceleration profiles, many profiles at once.

The safety layer's fallback plans and the sampling baselines (speed profiles, IDM proposals) are such rollouts. States
follow the MPCC layout ``[x, y, yaw, delta, v, theta]`` (rear axle, yaw rad CCW from +x, theta = arc length of the
reference point nearest the rear axle), controls ``[delta_dot, a, v_theta]``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numba import njit

from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.bicycle import rk4_step_scalar

LOOKAHEAD_TIME_S = 0.8  # pure pursuit looks this far ahead at the current speed ...
MIN_LOOKAHEAD_M = 3.0  # ... and never less than this

# The compiled kernels take the reference as its tables ``ReferencePath.columns``: theta, X, Y, Phi, each [M].


@njit(cache=True, error_model="numpy")
def _reference_at(table_theta: np.ndarray, table_x: np.ndarray, table_y: np.ndarray, table_phi: np.ndarray,
                  theta: float) -> tuple[float, float, float]:
    """Reference pose ``X, Y, Phi`` (m, m, rad) at arc length ``theta`` (m), clipped to the table: ``np.interp``'s
    arithmetic, with the table interval found from the uniform spacing."""
    t = min(max(theta, table_theta[0]), table_theta[-1])
    last = len(table_theta) - 1
    j = min(max(int((t - table_theta[0]) / (table_theta[1] - table_theta[0])), 0), last)
    while j > 0 and table_theta[j] > t:
        j -= 1
    while j < last and table_theta[j + 1] <= t:
        j += 1
    if j == last or table_theta[j] == t:
        return table_x[j], table_y[j], table_phi[j]
    span, w = table_theta[j + 1] - table_theta[j], t - table_theta[j]
    return ((table_x[j + 1] - table_x[j]) / span * w + table_x[j], (table_y[j + 1] - table_y[j]) / span * w + table_y[j],
            (table_phi[j + 1] - table_phi[j]) / span * w + table_phi[j])


@njit(cache=True, error_model="numpy")
def _refine(table_theta: np.ndarray, table_x: np.ndarray, table_y: np.ndarray, table_phi: np.ndarray, theta: float,
            x: float, y: float) -> float:
    """Arc length (m) of the reference point nearest ``(x, y)``: two projection steps from ``theta``."""
    for _ in range(2):
        rx, ry, phi = _reference_at(table_theta, table_x, table_y, table_phi, theta)
        theta = theta + math.cos(phi) * (x - rx) + math.sin(phi) * (y - ry)
    return min(max(theta, table_theta[0]), table_theta[-1])


@njit(cache=True, error_model="numpy")
def _refine_all(table_theta: np.ndarray, table_x: np.ndarray, table_y: np.ndarray, table_phi: np.ndarray,
                theta: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``_refine`` of every ``theta [C]`` toward its point ``(x, y) [C]``."""
    out = np.empty(len(theta))
    for c in range(len(theta)):
        out[c] = _refine(table_theta, table_x, table_y, table_phi, theta[c], x[c], y[c])
    return out


def refine_theta(reference: ReferencePath, theta: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Arc lengths of the reference points nearest ``(x, y)``, by two projection steps from ``theta`` (all ``[C]``,
    m)."""
    theta, x, y = (np.atleast_1d(np.asarray(a, dtype=float)) for a in (theta, x, y))
    return _refine_all(*reference.columns, theta, x, y)


AccelerationPolicy = Callable[[int, np.ndarray], np.ndarray]  # (step k, states [C, 6]) -> desired accelerations [C]


def on_reference(reference: ReferencePath, ego_state: np.ndarray) -> np.ndarray:
    """``[x, y, yaw, delta, v, theta]``: the ego state ``[5]`` with the arc length of its rear axle's nearest
    reference point."""
    x, y = np.array([ego_state[0]]), np.array([ego_state[1]])
    theta = refine_theta(reference, np.array([reference.project(ego_state[0], ego_state[1])]), x, y)
    return np.concatenate([np.asarray(ego_state[:5], dtype=float), theta])


@njit(cache=True, error_model="numpy")
def _step(states: np.ndarray, desired: np.ndarray, offsets: np.ndarray, table_theta: np.ndarray, table_x: np.ndarray,
          table_y: np.ndarray, table_phi: np.ndarray, Ts: float, wheelbase: float, speed_limit: float,
          delta_max: float, delta_dot_max: float, a_min: float, nxt: np.ndarray, controls: np.ndarray) -> None:
    """One step of every profile: from ``states [C, 6]`` under ``desired`` accelerations ``[C]`` into ``nxt [C, 6]``
    and ``controls [C, 3]`` (see ``follow_reference``)."""
    for c in range(len(states)):
        x, y, yaw, delta, v, theta = states[c]
        a = max(desired[c], a_min)
        a = min(a, max((speed_limit - v) / Ts, min(a, 0.0)))  # no speeding up past the limit
        a = max(a, -v / Ts)  # no reversing
        lookahead = max(MIN_LOOKAHEAD_M, LOOKAHEAD_TIME_S * v)
        px, py, phi = _reference_at(table_theta, table_x, table_y, table_phi, theta + lookahead)
        px, py = px - offsets[c] * math.sin(phi), py + offsets[c] * math.cos(phi)
        dx, dy = px - x, py - y
        alpha = math.atan2(dy, dx) - yaw
        distance = max(math.hypot(dx, dy), 1e-3)
        target = min(max(math.atan(2.0 * wheelbase * math.sin(alpha) / distance), -delta_max), delta_max)
        delta_dot = min(max((target - delta) / Ts, -delta_dot_max), delta_dot_max)
        nx, ny, nyaw, ndelta, nv = rk4_step_scalar(x, y, yaw, delta, v, delta_dot, a, Ts, wheelbase)
        ntheta = _refine(table_theta, table_x, table_y, table_phi, theta + Ts * v, nx, ny)
        nxt[c, 0], nxt[c, 1], nxt[c, 2], nxt[c, 3], nxt[c, 4], nxt[c, 5] = nx, ny, nyaw, ndelta, max(nv, 0.0), ntheta
        controls[c, 0], controls[c, 1], controls[c, 2] = delta_dot, a, (ntheta - theta) / Ts


@njit(cache=True, error_model="numpy")
def _rollout(states: np.ndarray, table: np.ndarray, offsets: np.ndarray, table_theta: np.ndarray,
             table_x: np.ndarray, table_y: np.ndarray, table_phi: np.ndarray, Ts: float, wheelbase: float,
             speed_limit: float, delta_max: float, delta_dot_max: float, a_min: float, controls: np.ndarray) -> None:
    """``_step`` over the acceleration profiles ``table [C, N]``, filling ``states [C, N+1, 6]`` (from
    ``states[:, 0]``) and ``controls [C, N, 3]``."""
    for k in range(table.shape[1]):
        _step(states[:, k], table[:, k], offsets, table_theta, table_x, table_y, table_phi, Ts, wheelbase,
              speed_limit, delta_max, delta_dot_max, a_min, states[:, k + 1], controls[:, k])


def follow_reference(
    x0: np.ndarray,
    accelerations: np.ndarray | AccelerationPolicy,
    reference: ReferencePath,
    Ts: float,
    wheelbase: float,
    speed_limit: float,
    delta_max: float,
    delta_dot_max: float,
    a_min: float,
    offsets: np.ndarray | None = None,
    steps: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Roll out ``C`` acceleration profiles ``accelerations [C, N]`` (m/s^2, desired), or a policy called each step
    with the current states (then ``steps`` = N and ``offsets`` give C), from ``x0 [6]`` along the reference shifted
    sideways by ``offsets [C]`` (m, left positive; default 0). Accelerations are clipped so the speed stays in
    ``[0, speed_limit]`` (an ego above the limit brakes no harder than asked) and above ``a_min``; steering follows
    pure pursuit within the steering bounds. ``Ts`` in s, ``wheelbase`` in m, ``speed_limit`` in m/s, the bounds in
    rad, rad/s and m/s^2. Returns ``states [C, N+1, 6]`` and ``controls [C, N, 3]``. The steps are compiled; a
    policy is called from Python between them."""
    policy = accelerations if callable(accelerations) else None
    table = None if policy else np.ascontiguousarray(np.atleast_2d(np.asarray(accelerations, dtype=float)))
    C, N = (len(offsets), int(steps)) if policy else table.shape
    offset = np.zeros(C) if offsets is None else np.ascontiguousarray(offsets, dtype=float)
    states, controls = np.empty((C, N + 1, 6)), np.empty((C, N, 3))
    states[:, 0] = np.asarray(x0, dtype=float)[:6]
    bounds = (float(Ts), float(wheelbase), float(speed_limit), float(delta_max), float(delta_dot_max), float(a_min))
    if policy is None:
        _rollout(states, table, offset, *reference.columns, *bounds, controls)
    else:
        for k in range(N):
            desired = np.asarray(policy(k, states[:, k]), dtype=float)
            _step(states[:, k], desired, offset, *reference.columns, *bounds, states[:, k + 1], controls[:, k])
    return states, controls


def constant_accelerations(values: tuple[float, ...] | np.ndarray, N: int) -> np.ndarray:
    """Profiles ``[len(values), N]`` that each hold one acceleration."""
    return np.repeat(np.asarray(values, dtype=float)[:, None], N, axis=1)


def stopping_accelerations(v0: float, distance: float, N: int, Ts: float, a_min: float, approach_accel: float = 0.0,
                           approach_decel: float = 2.0, speed_cap: float = np.inf) -> tuple[np.ndarray, bool]:
    """A profile ``[N]`` (m/s^2) that stops from ``v0`` (m/s) within ``distance`` (m), and whether its first
    deceleration (``v0^2 / (2 d)``) is within ``a_min``. With ``approach_accel`` = 0, that constant deceleration held
    for the whole horizon (the rollout stops at zero speed). With ``approach_accel`` > 0 the time-optimal approach
    instead (a driver rolling up to a stop line): accelerate at ``approach_accel`` (up to ``speed_cap``), hold, and
    brake so as to stop at the point with ``approach_decel`` (or the constant deceleration when that is already
    more); then hold ``a_min`` (standing)."""
    need = v0**2 / (2.0 * distance) if distance > 1e-3 else np.inf
    feasible = bool(need <= -a_min)
    if approach_accel <= 0.0 or need > approach_decel:
        return np.full(N, -min(need, -a_min) if v0 > 0 else a_min), feasible
    return _approach(v0, distance, N, Ts, a_min, approach_accel, approach_decel, speed_cap), feasible


@njit(cache=True, error_model="numpy")
def _approach(v0: float, distance: float, N: int, Ts: float, a_min: float, accel: float, decel: float,
              speed_cap: float) -> np.ndarray:
    """``stopping_accelerations``'s approach profile ``[N]``, by stepping a point mass along the distance: each step
    the largest of ``accel`` and 0 after which braking at ``decel`` still stops in time, else the braking that
    stops exactly at the point; ``a_min`` once stopped there."""
    out = np.empty(N)
    s, v = 0.0, v0
    for k in range(N):
        room = distance - s
        if room <= 1e-3 or (v <= 1e-6 and room <= 0.5):
            out[k] = a_min if v <= 1e-6 else -min(v / Ts, -a_min)
        else:
            a = -min(v * v / (2.0 * room), -a_min)
            for trial in (min(accel, (speed_cap - v) / Ts), 0.0):
                nv = v + trial * Ts
                if trial >= 0.0 and nv * nv <= 2.0 * decel * (room - (v + nv) / 2.0 * Ts):
                    a = trial
                    break
            out[k] = a
        nv = max(v + out[k] * Ts, 0.0)
        s += (v + nv) / 2.0 * Ts
        v = nv
    return out

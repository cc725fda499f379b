"""Reference-following rollouts: the kinematic bicycle driven along the reference path by pure pursuit, under given
longitudinal acceleration profiles, many profiles at once.

The safety layer's fallback plans and the sampling baselines (speed profiles, IDM proposals) are such rollouts. States
follow the MPCC layout ``[x, y, yaw, delta, v, theta]`` (rear axle, yaw rad CCW from +x, theta = arc length of the
reference point nearest the rear axle), controls ``[delta_dot, a, v_theta]``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.bicycle import rk4_step

LOOKAHEAD_TIME_S = 0.8  # pure pursuit looks this far ahead at the current speed ...
MIN_LOOKAHEAD_M = 3.0  # ... and never less than this


def _reference_at(reference: ReferencePath, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    t = np.clip(theta, reference.theta[0], reference.theta[-1])
    return (np.interp(t, reference.theta, reference.xy[:, 0]), np.interp(t, reference.theta, reference.xy[:, 1]),
            np.interp(t, reference.theta, reference.phi))


def refine_theta(reference: ReferencePath, theta: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Arc lengths of the reference points nearest ``(x, y)``, by two projection steps from ``theta`` (all ``[C]``)."""
    for _ in range(2):
        rx, ry, phi = _reference_at(reference, theta)
        theta = theta + np.cos(phi) * (x - rx) + np.sin(phi) * (y - ry)
    return np.clip(theta, reference.theta[0], reference.theta[-1])


AccelerationPolicy = Callable[[int, np.ndarray], np.ndarray]  # (step k, states [C, 6]) -> desired accelerations [C]


def on_reference(reference: ReferencePath, ego_state: np.ndarray) -> np.ndarray:
    """``[x, y, yaw, delta, v, theta]``: the ego state ``[5]`` with the arc length of its rear axle's nearest
    reference point."""
    x, y = np.array([ego_state[0]]), np.array([ego_state[1]])
    theta = refine_theta(reference, np.array([reference.project(ego_state[0], ego_state[1])]), x, y)
    return np.concatenate([np.asarray(ego_state[:5], dtype=float), theta])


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
    pure pursuit within the steering bounds. Returns ``states [C, N+1, 6]`` and ``controls [C, N, 3]``."""
    if callable(accelerations):
        policy, C, N = accelerations, len(offsets), int(steps)
    else:
        table = np.atleast_2d(np.asarray(accelerations, dtype=float))
        C, N = table.shape
        policy = lambda k, _states: table[:, k]  # noqa: E731
    offset = np.zeros(C) if offsets is None else np.asarray(offsets, dtype=float)
    x = np.tile(np.asarray(x0, dtype=float)[:6], (C, 1))
    states, controls = [x.copy()], []
    for k in range(N):
        v, delta = x[:, 4], x[:, 3]
        a = np.maximum(policy(k, x), a_min)
        a = np.minimum(a, np.maximum((speed_limit - v) / Ts, np.minimum(a, 0.0)))  # no speeding up past the limit
        a = np.maximum(a, -v / Ts)  # no reversing
        lookahead = np.maximum(MIN_LOOKAHEAD_M, LOOKAHEAD_TIME_S * v)
        px, py, phi = _reference_at(reference, x[:, 5] + lookahead)
        px, py = px - offset * np.sin(phi), py + offset * np.cos(phi)
        dx, dy = px - x[:, 0], py - x[:, 1]
        alpha = np.arctan2(dy, dx) - x[:, 2]
        distance = np.maximum(np.hypot(dx, dy), 1e-3)
        target = np.clip(np.arctan(2.0 * wheelbase * np.sin(alpha) / distance), -delta_max, delta_max)
        delta_dot = np.clip((target - delta) / Ts, -delta_dot_max, delta_dot_max)
        nxt = rk4_step(x[:, :5].T, np.stack([delta_dot, a]), Ts, wheelbase).T  # every profile at once ([5, C])
        nxt[:, 4] = np.maximum(nxt[:, 4], 0.0)
        theta = refine_theta(reference, x[:, 5] + Ts * v, nxt[:, 0], nxt[:, 1])
        controls.append(np.stack([delta_dot, a, (theta - x[:, 5]) / Ts], axis=1))
        x = np.concatenate([nxt, theta[:, None]], axis=1)
        states.append(x.copy())
    return np.stack(states, axis=1), np.stack(controls, axis=1)


def constant_accelerations(values: tuple[float, ...] | np.ndarray, N: int) -> np.ndarray:
    """Profiles ``[len(values), N]`` that each hold one acceleration."""
    return np.repeat(np.asarray(values, dtype=float)[:, None], N, axis=1)


def stopping_accelerations(v0: float, distance: float, N: int, Ts: float, a_min: float) -> tuple[np.ndarray, bool]:
    """The constant deceleration that stops from ``v0`` within ``distance`` metres (``v0^2 / (2 d)``), held for the
    whole horizon (the rollout stops at zero speed), and whether it is within ``a_min``. Profile ``[N]``."""
    need = v0**2 / (2.0 * distance) if distance > 1e-3 else np.inf
    feasible = need <= -a_min
    a = -min(need, -a_min) if v0 > 0 else 0.0
    return np.full(N, a if v0 > 0 else a_min), bool(feasible)

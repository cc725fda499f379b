"""The MPCC's optimal control problem, shared by both backends (IPOPT: riskplan.planning.mpcc.ipopt, acados:
riskplan.planning.mpcc.acados).

State ``[x, y, yaw, delta, v, theta]`` (rear axle, radians CCW from +x, arc length ``theta`` along the reference),
input ``[delta_dot, a, v_theta]``. Dynamics: the bicycle RK4 of ``riskplan.planning.bicycle`` plus theta, with the
context's step and wheelbase. Stage cost ``q_c e_c^2 + q_l e_l^2 + u' R u + q_r Theta^k(ego) - q_v v_theta``, where
``Theta^k`` (already discounted, riskplan.risk.field) is averaged over circles along the ego's body. Box bounds:
the vehicle's limits of the context (the steering rate scaled by ``steer_rate_margin``) and the road's speed limit.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import casadi as ca
import numpy as np

from riskplan.planning.base import PlanningContext
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.mpcc.config import MPCCConfig
from riskplan.risk.field import SLOT_FIELDS, casadi_gaussian_terms

NX, NU = 6, 3  # state [x, y, yaw, delta, v, theta], input [delta_dot, a, v_theta]
COST_TERMS = ("contouring", "lag", "risk", "input", "progress")


class MPCCProblem:
    """The OCP of ``config`` on the context's reference, step, wheelbase and vehicle limits; the decision vector
    ``w = [vec(X), vec(U)]`` (states ``[N+1, 6]`` row by row, then controls ``[N, 3]``)."""

    def __init__(self, config: MPCCConfig, context: PlanningContext):
        self.config = config
        self.context = context
        self.reference = context.reference
        self.Ts, self.wheelbase = context.Ts, context.wheelbase
        limits = context.limits
        self.delta_max, self.a_min, self.a_max = limits.delta_max, limits.a_min, limits.a_max
        self.delta_dot_max = config.steer_rate_margin * limits.delta_dot_max  # the plan's steering-rate bound
        self.num_slots = config.max_agents * config.max_modes
        self.stage_dim = 1 + len(SLOT_FIELDS) * self.num_slots
        self.times = self.Ts * np.arange(config.N + 1)

    # ------------------------------------------------------------------------------------------ CasADi
    def stage_cost(self) -> ca.Function:
        """Cost terms of one state (contouring, lag, risk averaged over the ego circles) and a positive
        semi-definite stand-in for the risk's Hessian in ``(x, y, yaw)``: each Gaussian ``w exp(-q)`` has the exact
        Hessian ``w exp(-q) (grad q grad q' - hess q)``, indefinite near an obstacle (a lateral saddle on the path),
        of which the PSD part ``w exp(-q) grad q grad q'`` is kept."""
        cfg = self.config
        x = ca.SX.sym("x", NX)
        stage = ca.SX.sym("stage", self.stage_dim)
        X_ref, Y_ref, Phi_ref = self.reference.casadi_interpolants
        theta = x[5]
        phi = Phi_ref(theta)
        dX, dY = X_ref(theta) - x[0], Y_ref(theta) - x[1]
        e_c = ca.sin(phi) * dX - ca.cos(phi) * dY
        e_l = ca.cos(phi) * dX + ca.sin(phi) * dY
        offsets = ca.DM(cfg.ego_circles).T
        circles = ca.vertcat(x[0] + offsets * ca.cos(x[2]), x[1] + offsets * ca.sin(x[2]))
        weights, exponents = casadi_gaussian_terms(circles, stage, self.num_slots, cfg.risk)
        values = ca.vec(weights * ca.exp(-exponents))
        scale = cfg.q_r / len(cfg.ego_circles)
        grad_q = ca.jacobian(ca.vec(exponents), x[:3])
        risk_hessian = scale * ca.mtimes(grad_q.T, ca.repmat(values, 1, 3) * grad_q)
        terms = ca.vertcat(cfg.q_c * e_c**2, cfg.q_l * e_l**2, scale * ca.sum1(values))
        return ca.Function("stage_cost", [x, stage], [terms, risk_hessian])

    def step_function(self) -> ca.Function:
        """One planner-model step (bicycle RK4 plus theta integration) as an SX function."""
        x, u = ca.SX.sym("x", NX), ca.SX.sym("u", NU)
        nxt = ca.vertcat(rk4_step(x[:5], u[:2], self.Ts, self.wheelbase, lib=ca), x[5] + self.Ts * u[2])
        return ca.Function("step", [x, u], [nxt])

    def digest(self, extra: list, modules: list[str]) -> str:
        """Hex SHA-256 of what compiled code of this problem depends on: the model config (weights, horizon, risk
        shape, slots; not the per-solve bounds or solver settings), the step and wheelbase, ``extra`` (JSON-able:
        compiled-in options, versions), the reference tables and the source files ``modules`` that build the
        functions."""
        model = self.config.model_dump(mode="json", exclude={"solver", "steer_rate_margin", "progress_speed_factor",
                                                             "max_shifts", "max_theta_drift", "mode_coverage"})
        model.update(Ts=self.Ts, wheelbase=self.wheelbase)
        digest = hashlib.sha256(json.dumps([model, *extra], sort_keys=True).encode())
        for table in (self.reference.theta, self.reference.xy, self.reference.phi):
            digest.update(np.ascontiguousarray(table, dtype=float).tobytes())
        for module in modules:
            digest.update(Path(module).read_bytes())
        return digest.hexdigest()

    # ------------------------------------------------------------------------------------------- numpy
    def bounds(self, x0: np.ndarray, speed_limit: float) -> tuple[np.ndarray, np.ndarray]:
        """Box bounds on ``w``; stage 0 is free (fixed by the equality), speed and steering bounds are relaxed to
        what full braking / steering at the maximal rate can reach when the ego starts outside them."""
        t, N = self.times, self.config.N
        v_ub = np.maximum(speed_limit, x0[4] + self.a_min * t)
        d_ub = np.maximum(self.delta_max, abs(x0[3]) - self.delta_dot_max * t)
        lx, ux = np.full((N + 1, NX), -np.inf), np.full((N + 1, NX), np.inf)  # x, y, yaw free; stage 0 free
        lx[1:, 3], lx[1:, 4], lx[1:, 5] = -d_ub[1:], 0.0, self.reference.theta[0]
        ux[1:, 3], ux[1:, 4], ux[1:, 5] = d_ub[1:], v_ub[1:], self.reference.theta[-1]
        lu = np.empty((N, NU))
        lu[:] = (-self.delta_dot_max, self.a_min, 0.0)
        uu = np.empty((N, NU))
        uu[:, 0], uu[:, 1], uu[:, 2] = self.delta_dot_max, self.a_max, self.config.progress_speed_factor * v_ub[:-1]
        return self.pack(lx, lu), self.pack(ux, uu)

    def step(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """One planner-model step (bicycle RK4 plus theta integration) in numpy."""
        nxt = rk4_step(x[:5], u[:2], self.Ts, self.wheelbase)
        return np.concatenate([nxt, [x[5] + self.Ts * u[2]]])

    def braking(self, x0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Full braking (down to standstill) with the steering held: states ``[N+1, 6]``, controls ``[N, 3]``."""
        states, controls = [x0], []
        for _ in range(self.config.N):
            v = states[-1][4]
            u = np.array([0.0, max(self.a_min, -v / self.Ts), v])
            controls.append(u)
            states.append(self.step(states[-1], u))
        return np.stack(states), np.stack(controls)

    def pack(self, states: np.ndarray, controls: np.ndarray) -> np.ndarray:
        """``w`` from states ``[N+1, 6]`` and controls ``[N, 3]``."""
        return np.concatenate([np.asarray(states).ravel(), np.asarray(controls).ravel()])

    def unpack(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """States ``[N+1, 6]`` and controls ``[N, 3]`` of ``w`` (copies)."""
        n_x = NX * (self.config.N + 1)
        return w[:n_x].reshape(-1, NX).copy(), w[n_x:].reshape(-1, NU).copy()

"""Risk-aware Model Predictive Contouring Control: the planner around the OCP of riskplan.planning.mpcc.problem.

Each step it finds theta (continued from the last plan, re-projected when it drifted), fills the risk slots from the
predictions, and solves with the backend ``solver.backend`` names: IPOPT (riskplan.planning.mpcc.ipopt), or acados
(riskplan.planning.mpcc.acados: real-time iterations, about 10x faster) with IPOPT solving the steps where acados
fails. Either is warm-started from the previous solution shifted by one step; when the solver fails, the plan is
the previous plan shifted (``max_shifts`` times), then full braking.
"""

from __future__ import annotations

import time

import numpy as np

from riskplan.planning.base import AgentState, Plan, PlanningContext
from riskplan.planning.mpcc.acados import AcadosMPCC
from riskplan.planning.mpcc.config import MPCCConfig
from riskplan.planning.mpcc.ipopt import IpoptMPCC
from riskplan.planning.mpcc.problem import NU, NX, MPCCProblem
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import RiskParameters, risk_parameters

ACADOS_STATUSES = {0: "ACADOS_SUCCESS", 1: "ACADOS_NAN_DETECTED", 2: "ACADOS_MAXITER", 3: "ACADOS_MINSTEP",
                   4: "ACADOS_QP_FAILURE"}


class MPCCPlanner:
    """Builds the problem and its solvers once for a context (reference, step, wheelbase, vehicle limits); ``plan``
    solves it for the current ego state and predictions."""

    def __init__(self, config: MPCCConfig, context: PlanningContext):
        self.config = config
        self.problem = MPCCProblem(config, context)
        self.reference, self.times = self.problem.reference, self.problem.times
        self._ipopt = IpoptMPCC(self.problem)
        self._acados = AcadosMPCC(self.problem) if config.solver.backend == "acados" else None
        self.reset()

    # ------------------------------------------------------------------------------------------- solving
    def reset(self) -> None:
        """Forget the previous plan, theta and warm start (call at the start of an episode)."""
        self._last_plan: Plan | None = None
        self._shifts = 0
        self._warm: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self._ipopt.reset()
        if self._acados is not None:
            self._acados.reset()

    def adopt(self, plan: Plan) -> None:
        """The plan actually executed this step was ``plan`` (a safety fallback): continue theta and the shifted
        fallback from it; the solver keeps its own warm start."""
        self._last_plan = plan

    def plan(self, ego_state: np.ndarray, predictions: dict[str, AgentPrediction], speed_limit: float,
             agents: dict[str, AgentState] | None = None) -> Plan:
        """Plan from ``ego_state [x, y, yaw, delta, v]`` given ``predictions`` (agent id -> prediction) and the
        road's ``speed_limit`` [m/s]; with the acados backend a failed acados solve is solved again by IPOPT
        (``meta['backend']`` says which answered: ``ipopt``, ``acados`` or ``ipopt_fallback``); when the solver fails
        the plan is the shifted previous plan, then full braking. The risk field has no use for the observed
        ``agents``."""
        cfg = self.config
        x0 = self._initial_state(np.asarray(ego_state, dtype=float))
        params = risk_parameters(predictions, self.times, x0[:2], cfg.risk, cfg.max_agents, cfg.max_modes,
                                 cfg.mode_coverage)
        stages = params.stage_vectors()
        p = np.concatenate([x0, stages.ravel()])
        bounds = self.problem.bounds(x0, float(speed_limit))
        # Cold start from the braking rollout: it lies in the safe basin when an obstacle is ahead.
        if self._warm is None:
            self._warm = (self.problem.pack(*self.problem.braking(x0)), None, None)
        if self._acados is None:
            plan = self._solve_ipopt(x0, params, p, bounds)
            plan.meta["backend"] = "ipopt"
        else:
            plan = self._solve_acados(x0, params, stages, p, bounds)
        self._last_plan = plan
        return plan

    def _solve_acados(self, x0: np.ndarray, params: RiskParameters, stages: np.ndarray, p: np.ndarray,
                      bounds: tuple[np.ndarray, np.ndarray]) -> Plan:
        """acados from the shifted previous solution; IPOPT (then the fallbacks) when acados fails."""
        start = time.perf_counter()
        result = self._acados.solve(x0, stages, bounds, self.problem.unpack(self._warm[0]))
        elapsed = time.perf_counter() - start
        status = ACADOS_STATUSES.get(result.status, f"acados_status_{result.status}")
        if not result.ok:
            plan = self._solve_ipopt(x0, params, p, bounds)
            plan.solve_time_s += elapsed
            plan.iterations += result.iterations
            plan.meta.update(backend="ipopt_fallback", acados_status=status)
            return plan
        self._shifts = 0
        self._warm = (self._shift_primal(self.problem.pack(result.states, result.controls)), None, None)
        return Plan(result.states, result.controls, "solved", elapsed, result.iterations, result.cost, params, status,
                    meta={"backend": "acados", "acados_time_s": result.solver_time_s})

    def _solve_ipopt(self, x0: np.ndarray, params: RiskParameters, p: np.ndarray,
                     bounds: tuple[np.ndarray, np.ndarray]) -> Plan:
        """IPOPT from the warm start (primal-dual after an IPOPT solve, else primal with the cold solvers)."""
        result = self._ipopt.solve(p, bounds, self._warm)
        if not result.ok:
            plan = self._fallback(x0, params, result.solve_time_s, result.iterations, result.status)
            self._warm = (self.problem.pack(plan.states, plan.controls), None, None)
            return plan
        states, controls = self.problem.unpack(result.w)
        self._shifts = 0
        self._warm = (self._shift_primal(result.w), self._shift_dual(result.lam_x, NX, NU),
                      self._shift_dual(result.lam_g, NX, None))
        return Plan(states, controls, "solved", result.solve_time_s, result.iterations, result.cost, params,
                    result.status, meta={"cost_terms": result.cost_terms, "attempts": result.attempts,
                                         "risk_hessian": result.risk_hessian})

    def _initial_state(self, ego: np.ndarray) -> np.ndarray:
        """Ego state with theta: from the last plan (yaw unwrapped next to it), re-projected when it drifted."""
        x = np.concatenate([ego[:5], [0.0]])
        last = self._last_plan
        if last is None:
            x[5] = self.reference.project(x[0], x[1])
            return x
        x[2] = last.states[1, 2] + (x[2] - last.states[1, 2] + np.pi) % (2 * np.pi) - np.pi
        projected = self.reference.project(x[0], x[1], theta_guess=last.states[1, 5])
        drifted = abs(last.states[1, 5] - projected) > self.config.max_theta_drift
        x[5] = projected if drifted else last.states[1, 5]
        return x

    # ------------------------------------------------------------------------------------------ fallback
    def _fallback(self, x0: np.ndarray, params: RiskParameters, elapsed: float, iterations: int, status: str) -> Plan:
        """The previous plan shifted by one step while allowed, otherwise full braking with zero steering rate."""
        last = self._last_plan
        if last is not None and last.status != "brake" and self._shifts < self.config.max_shifts:
            self._shifts += 1
            tail_u = np.array([0.0, 0.0, last.states[-1, 4]])
            tail_x = self.problem.step(last.states[-1], tail_u)
            states = np.vstack([last.states[1:], tail_x])
            controls = np.vstack([last.controls[1:], tail_u])
            return Plan(states, controls, "shifted", elapsed, iterations, float("nan"), params, status)
        return Plan(*self.problem.braking(x0), "brake", elapsed, iterations, float("nan"), params, status)

    # -------------------------------------------------------------------------------------------- layout
    def _shift_primal(self, w: np.ndarray) -> np.ndarray:
        """Previous solution ``w`` advanced one stage (one shift of the flat layout per block), the last state
        extrapolated with the last input, which is repeated."""
        n_x = NX * (self.config.N + 1)
        shifted = np.empty_like(w)
        shifted[:n_x - NX], shifted[n_x:-NU] = w[NX:n_x], w[n_x + NU:]
        shifted[-NU:] = w[-NU:]
        shifted[n_x - NX:n_x] = self.problem.step(w[n_x - NX:n_x], w[-NU:])
        return shifted

    def _shift_dual(self, lam: np.ndarray, block_x: int, block_u: int | None) -> np.ndarray:
        """Multipliers advanced one stage (per-stage blocks of ``block_x``, then of ``block_u`` when given)."""
        n_x = block_x * (self.config.N + 1)
        parts = [lam[:n_x].reshape(-1, block_x)]
        if block_u is not None:
            parts.append(lam[n_x:].reshape(-1, block_u))
        return np.concatenate([np.vstack([q[1:], q[-1:]]).ravel() for q in parts])

"""Risk-aware Model Predictive Contouring Control (method.md §3): CasADi ``nlpsol`` (SX, IPOPT, exact Hessian).

State ``[x, y, yaw, delta, v, theta]`` (rear axle, radians CCW from +x, arc length ``theta`` along the reference),
input ``[delta_dot, a, v_theta]``. Stage cost ``q_c e_c^2 + q_l e_l^2 + u' R u + q_r Theta^k(ego) - q_v v_theta``,
where ``Theta^k`` (already discounted, riskplan.risk.field) is averaged over circles along the ego's body. The NLP
is built once per planner; the initial state and risk slots are parameters, speed limit and bounds are passed per
solve. IPOPT is warm-started (primal and dual) from the previous solution shifted by one step. With
``solver.backend: acados`` the same problem is solved by acados (riskplan.planning.mpcc_acados: real-time
iterations, about 10x faster), and IPOPT solves the steps where acados fails.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path
from typing import Literal

import casadi as ca
import numpy as np
from pydantic import Field, field_validator

from riskplan.config import StrictModel
from riskplan.errors import UserError
from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import AgentState, Plan
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.mpcc.acados import AcadosMPCC, AcadosOptions, acados_template
from riskplan.risk import field as field_module
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import SLOT_FIELDS, RiskFieldConfig, RiskParameters, casadi_gaussian_terms, risk_parameters

NX, NU = 6, 3  # state [x, y, yaw, delta, v, theta], input [delta_dot, a, v_theta]
SUCCESS_STATUSES = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
ACADOS_STATUSES = {0: "ACADOS_SUCCESS", 1: "ACADOS_NAN_DETECTED", 2: "ACADOS_MAXITER", 3: "ACADOS_MINSTEP",
                   4: "ACADOS_QP_FAILURE"}
COST_TERMS = ("contouring", "lag", "risk", "input", "progress")


class MPCCBounds(StrictModel):
    """Physical limits of the ego (the speed limit of the road is given per solve)."""

    delta_max: float = Field(0.6, gt=0.0, description="steering angle bound [rad]")
    delta_dot_max: float = Field(0.8, gt=0.0, description="steering rate bound [rad/s]")
    a_min: float = Field(-6.0, lt=0.0, description="strongest braking [m/s^2] (also the fallback's braking)")
    a_max: float = Field(3.0, gt=0.0, description="strongest acceleration [m/s^2]")
    progress_speed_factor: float = Field(1.0, gt=0.0, description="v_theta <= factor * speed bound")


class SolverOptions(StrictModel):
    """Backend and IPOPT settings; the defaults are the measured fast setting of shared/notes/mpcc-solvers.md."""

    backend: Literal["ipopt", "acados"] = Field(
        "ipopt", description="NLP solver: IPOPT, or acados (riskplan.planning.mpcc_acados) with IPOPT when it fails")
    acados: AcadosOptions = AcadosOptions()
    max_iter: int = Field(100, ge=0, description="iterations of a warm-started solve")
    cold_max_iter: int = Field(300, ge=0, description="iterations of a cold solve (first call, after braking)")
    tol: float = Field(1e-4, gt=0.0)
    acceptable_tol: float = Field(1e-3, gt=0.0)
    mu_init: float = Field(1e-5, gt=0.0, description="barrier parameter of warm-started solves")
    warm_start: bool = True
    risk_hessian: Literal["exact_then_psd", "exact", "psd"] = Field(
        "exact_then_psd", description="risk term's Hessian: exact (fast near passing traffic), its PSD part (converges "
        "where the exact one is a saddle, e.g. behind a stopped car), or exact first and PSD when that fails")
    exact_max_iter: int = Field(30, ge=0, description="iterations of the exact attempt of 'exact_then_psd'")
    psd_hold: int = Field(20, ge=0, description="steps that try the PSD Hessian first after it rescued a solve "
                          "(until it needs more than exact_max_iter iterations)")
    codegen: bool = Field(False, description="compile the NLP functions to C (gcc), cached by a hash of the problem")
    cache_dir: str | None = Field(None, description="where compiled solvers are kept (default ~/.cache/riskplan/mpcc "
                                  "for codegen, ~/.cache/riskplan/acados for the acados backend)")
    compile_flags: tuple[str, ...] = ("-O1",)
    max_cpu_time: float = Field(1.0, gt=0.0, description="seconds per solve before IPOPT gives up")

    @field_validator("backend")
    @classmethod
    def _backend_installed(cls, backend: str) -> str:
        """acados must be importable when it is asked for (the message says how to get it)."""
        if backend == "acados":
            try:
                acados_template()
            except UserError as error:
                raise ValueError(str(error)) from None
        return backend


class MPCCConfig(StrictModel):
    """Horizon, vehicle, weights, risk field and solver of the planner."""

    N: int = Field(80, ge=2)
    Ts: float = Field(0.05, gt=0.0)
    wheelbase: float = Field(2.7, gt=0.0)
    q_c: float = Field(2.0, ge=0.0, description="contouring error weight")
    q_l: float = Field(2.0, ge=0.0, description="lag error weight")
    R: tuple[float, float, float] = Field((2.0, 0.5, 0.03), description="input weights [delta_dot, a, v_theta]")
    q_r: float = Field(60.0, ge=0.0, description="risk weight")
    q_v: float = Field(1.0, ge=0.0, description="progress reward")
    bounds: MPCCBounds = MPCCBounds()
    risk: RiskFieldConfig = RiskFieldConfig()
    ego_circles: tuple[float, ...] = Field(
        (0.2, 2.5), min_length=1, description="metres ahead of the rear axle where risk is evaluated (mean)"
    )
    max_agents: int = Field(3, ge=1)
    max_modes: int = Field(6, ge=1)
    mode_coverage: float = Field(0.95, gt=0.0, le=1.0)
    max_shifts: int = Field(5, ge=0, description="consecutive failures served by the shifted plan before braking")
    max_theta_drift: float = Field(5.0, gt=0.0, description="re-project theta when the plan's lags by more [m]")
    solver: SolverOptions = SolverOptions()


class MPCCPlanner:
    """Builds the NLP once for a reference path; ``plan`` solves it for the current ego state and predictions."""

    def __init__(self, config: MPCCConfig, reference: ReferencePath):
        self.config = config
        self.reference = reference
        self.num_slots = config.max_agents * config.max_modes
        self.stage_dim = 1 + len(SLOT_FIELDS) * self.num_slots
        self.times = config.Ts * np.arange(config.N + 1)
        self._cold_solvers, self._warm_solvers, self._cost_terms = self._build()
        self._acados = AcadosMPCC(self) if config.solver.backend == "acados" else None
        self.reset()

    # ----------------------------------------------------------------------------------------------- build
    def _stage_cost(self) -> ca.Function:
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

    def _build(self) -> tuple[tuple[ca.Function, ...], tuple[ca.Function, ...], ca.Function]:
        """IPOPT solvers over ``w = [vec(X), vec(U)]`` with ``p = [x0, stage vectors]``: cold ones (default barrier
        start) and primal-dual warm-started ones (small ``mu_init``), one per risk Hessian tried in turn, plus a cost
        breakdown function."""
        cfg = self.config
        N = cfg.N
        sym = ca.MX.sym if cfg.solver.codegen else ca.SX.sym
        X = sym("X", NX, N + 1)
        U = sym("U", NU, N)
        x0 = sym("x0", NX)
        stages = sym("stages", self.stage_dim, N + 1)
        step = self._step_function().map(N)
        state_terms = self._stage_cost().map(N + 1)(X, stages)[0]  # [3, N+1]
        R = ca.DM(cfg.R)
        input_terms = ca.vertcat(ca.sum1(R * U**2), -cfg.q_v * U[2, :])  # [2, N]
        terms = ca.vertcat(ca.sum2(state_terms), ca.sum2(input_terms))  # contouring, lag, risk, input, progress
        g = ca.vertcat(X[:, 0] - x0, ca.vec(step(X[:, :N], U) - X[:, 1:]))
        w = ca.vertcat(ca.vec(X), ca.vec(U))
        p = ca.vertcat(x0, ca.vec(stages))
        nlp = {"x": w, "p": p, "f": ca.sum1(terms), "g": g}
        so = cfg.solver
        common = {
            "ipopt.print_level": 0,
            "print_time": False,
            "ipopt.sb": "yes",
            "ipopt.linear_solver": "mumps",
            "ipopt.hessian_approximation": "exact",
            "ipopt.tol": so.tol,
            "ipopt.acceptable_tol": so.acceptable_tol,
            "ipopt.max_cpu_time": so.max_cpu_time,
        }
        kinds = self._kinds = ("exact", "psd") if so.risk_hessian == "exact_then_psd" else (so.risk_hessian,)
        cold, warm = [], []
        for kind in kinds:
            options = {**common, "hess_lag": self._hessian(X, U, stages, w, p, kind)}
            problem = self._compiled_library(nlp, options, kind) if so.codegen else nlp
            if so.codegen:
                options.pop("hess_lag", None)  # the library brings its own
            capped = len(kinds) > 1 and kind == "exact"
            cold_iter = min(so.exact_max_iter, so.cold_max_iter) if capped else so.cold_max_iter
            warm_opts = {"ipopt.max_iter": min(so.exact_max_iter, so.max_iter) if capped else so.max_iter}
            if so.warm_start:
                warm_opts.update({"ipopt.mu_init": so.mu_init, "ipopt.warm_start_init_point": "yes",
                                  "ipopt.warm_start_bound_push": 1e-6, "ipopt.warm_start_mult_bound_push": 1e-6,
                                  "ipopt.warm_start_slack_bound_push": 1e-6})
            cold.append(ca.nlpsol(f"mpcc_cold_{kind}", "ipopt", problem, {**options, "ipopt.max_iter": cold_iter}))
            warm.append(ca.nlpsol(f"mpcc_warm_{kind}", "ipopt", problem, {**options, **warm_opts}))
        return tuple(cold), tuple(warm), ca.Function("cost_terms", [w, p], [terms])

    def _step_function(self) -> ca.Function:
        """One planner-model step (bicycle RK4 plus theta integration) as an SX function."""
        cfg = self.config
        x, u = ca.SX.sym("x", NX), ca.SX.sym("u", NU)
        nxt = ca.vertcat(rk4_step(x[:5], u[:2], cfg.Ts, cfg.wheelbase, lib=ca), x[5] + cfg.Ts * u[2])
        return ca.Function("step", [x, u], [nxt])

    def _stage_hessians(self, kind: str) -> tuple[ca.Function, ca.Function]:
        """Blocks of the Lagrangian's Hessian (the Lagrangian is a sum over stages): stage k over ``(x_k, u_k)``
        with the multiplier of step k's dynamics, and the last state alone; the risk part is exact or PSD."""
        cfg = self.config
        x, u, lam = ca.SX.sym("x", NX), ca.SX.sym("u", NU), ca.SX.sym("lam", NX)
        stage, lam_f = ca.SX.sym("stage", self.stage_dim), ca.SX.sym("lam_f")
        terms, risk_psd = self._stage_cost()(x, stage)
        state_cost = ca.sum1(terms[:2]) + (terms[2] if kind == "exact" else 0)
        input_cost = ca.sum1(ca.DM(cfg.R) * u**2)  # the progress reward is linear
        z = ca.vertcat(x, u)
        hz = ca.hessian(lam_f * (state_cost + input_cost) + ca.dot(lam, self._step_function()(x, u)), z)[0]
        hx = ca.hessian(lam_f * state_cost, x)[0]
        if kind == "psd":
            hz += lam_f * ca.diagcat(risk_psd, ca.DM(NX + NU - 3, NX + NU - 3))
            hx += lam_f * ca.diagcat(risk_psd, ca.DM(NX - 3, NX - 3))
        return (ca.Function("stage_hessian", [x, u, stage, lam_f, lam], [hz]),
                ca.Function("last_hessian", [x, stage, lam_f], [hx]))

    def _hessian(self, X, U, stages, w, p, kind: str) -> ca.Function:
        """IPOPT's ``hess_lag`` from per-stage blocks (mapped, so generated C stays small), placed into ``w``."""
        N = self.config.N
        sym = type(w).sym
        lam_f, lam_g = sym("lam_f"), sym("lam_g", NX * (N + 1))
        stage_hessian, last_hessian = self._stage_hessians(kind)
        blocks = stage_hessian.map(N)(X[:, :N], U, stages[:, :N], lam_f, ca.reshape(lam_g, NX, N + 1)[:, 1:])
        hessian = ca.diagcat(*ca.horzsplit(blocks, NX + NU), last_hessian(X[:, N], stages[:, N], lam_f))
        # Row r of the stacked stage vectors z = [x_0, u_0, ..., x_{N-1}, u_{N-1}, x_N] is entry cols[r] of w.
        cols = [NX * k + i for k in range(N) for i in range(NX)]
        cols = [c for k in range(N) for c in cols[NX * k:NX * (k + 1)]
                + [NX * (N + 1) + NU * k + j for j in range(NU)]] + [NX * N + i for i in range(NX)]
        select = ca.DM(ca.Sparsity.triplet(len(cols), w.shape[0], list(range(len(cols))), cols), 1.0)
        full = ca.mtimes([select.T, hessian, select])
        return ca.Function("nlp_hess_l", [w, p, lam_f, lam_g], [ca.triu(full)],
                           ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])

    def problem_digest(self, extra: list, modules: list[str]) -> str:
        """Hex SHA-256 of what compiled code of this problem depends on: the model config (weights, horizon, risk
        shape, slots; not the per-solve bounds or solver settings), ``extra`` (JSON-able: compiled-in options,
        versions), the reference tables and the source files ``modules`` that build the functions."""
        model = self.config.model_dump(mode="json",
                                       exclude={"solver", "bounds", "max_shifts", "max_theta_drift", "mode_coverage"})
        digest = hashlib.sha256(json.dumps([model, *extra], sort_keys=True).encode())
        for table in (self.reference.theta, self.reference.xy, self.reference.phi):
            digest.update(np.ascontiguousarray(table, dtype=float).tobytes())
        for module in modules:
            digest.update(Path(module).read_bytes())
        return digest.hexdigest()

    def _compiled_library(self, nlp: dict, options: dict, kind: str) -> str:
        """Path of a shared library with the NLP's functions in C, built with gcc once per problem (the hash covers
        everything that enters the functions: weights, horizon, risk shape, slots, reference tables, this code)."""
        cfg, so = self.config, self.config.solver
        compiler = shutil.which("gcc")
        if compiler is None:
            raise UserError("solver.codegen needs the C compiler 'gcc' on PATH: install it or set solver.codegen: false")
        digest = self.problem_digest([kind, list(so.compile_flags), ca.__version__], [__file__, field_module.__file__])
        cache = Path(so.cache_dir).expanduser() if so.cache_dir else Path.home() / ".cache" / "riskplan" / "mpcc"
        library = cache / f"mpcc_{digest[:16]}.so"
        if library.is_file():
            return str(library)
        cache.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=cache) as tmp:
            solver = ca.nlpsol("mpcc_codegen", "ipopt", nlp, options)
            generator = ca.CodeGenerator("mpcc_nlp.c")
            generator.add(solver.oracle())
            for name in solver.get_function():
                generator.add(solver.get_function(name))
            source = generator.generate(tmp + os.sep)
            built = Path(tmp) / library.name
            subprocess.run([compiler, *so.compile_flags, "-fPIC", "-shared", str(source), "-o", str(built)], check=True)
            os.replace(built, library)
        return str(library)

    # ------------------------------------------------------------------------------------------- solving
    def reset(self) -> None:
        """Forget the previous plan, theta and warm start (call at the start of an episode)."""
        self._last_plan: Plan | None = None
        self._shifts = 0
        self._warm: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self._psd_first = 0  # steps left that try the PSD risk Hessian first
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
        bounds = self._bounds(x0, float(speed_limit))
        # Cold start from the braking rollout: it lies in the safe basin when an obstacle is ahead.
        if self._warm is None:
            self._warm = (self._pack(*self._braking(x0)), None, None)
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
        result = self._acados.solve(x0, stages, bounds, self._unpack(self._warm[0]))
        elapsed = time.perf_counter() - start
        status = ACADOS_STATUSES.get(result.status, f"acados_status_{result.status}")
        if not result.ok:
            plan = self._solve_ipopt(x0, params, p, bounds)
            plan.solve_time_s += elapsed
            plan.iterations += result.iterations
            plan.meta.update(backend="ipopt_fallback", acados_status=status)
            return plan
        self._shifts = 0
        self._warm = (self._shift_primal(self._pack(result.states, result.controls)), None, None)
        return Plan(result.states, result.controls, "solved", elapsed, result.iterations, result.cost, params, status,
                    meta={"backend": "acados", "acados_time_s": result.solver_time_s})

    def _solve_ipopt(self, x0: np.ndarray, params: RiskParameters, p: np.ndarray,
                     bounds: tuple[np.ndarray, np.ndarray]) -> Plan:
        """IPOPT from the warm start (primal-dual after an IPOPT solve, else primal with the cold solvers)."""
        lbw, ubw = bounds
        w0, lam_x0, lam_g0 = self._warm
        args = {"x0": np.clip(w0, lbw, ubw), "p": p, "lbx": lbw, "ubx": ubw, "lbg": 0.0, "ubg": 0.0}
        solvers = self._cold_solvers
        if lam_x0 is not None:
            args.update(lam_x0=lam_x0, lam_g0=lam_g0)
            solvers = self._warm_solvers
        order = [1, 0] if len(solvers) == 2 and self._psd_first > 0 else list(range(len(solvers)))
        self._psd_first = max(self._psd_first - 1, 0)
        start = time.perf_counter()
        iterations = 0
        for attempts, index in enumerate(order, 1):  # exact risk Hessian, then its PSD part (or PSD first a while)
            sol = solvers[index](**args)
            stats = solvers[index].stats()
            status = stats.get("return_status", "unknown")
            iterations += int(stats.get("iter_count", 0))
            if status in SUCCESS_STATUSES:
                if index == 1 and attempts > 1:  # PSD rescued the exact attempt: try it first for a while
                    self._psd_first = self.config.solver.psd_hold
                elif index == 1 and stats.get("iter_count", 0) > self.config.solver.exact_max_iter:
                    self._psd_first = 0  # PSD first is no faster than exact would be here: back to exact
                break
        elapsed = time.perf_counter() - start
        w = np.asarray(sol["x"]).ravel()
        if status not in SUCCESS_STATUSES:
            plan = self._fallback(x0, params, elapsed, iterations, status)
            self._warm = (self._pack(plan.states, plan.controls), None, None)
            return plan
        states, controls = self._unpack(w)
        terms = np.asarray(self._cost_terms(w, p)).ravel()
        self._shifts = 0
        self._warm = (self._shift_primal(w), self._shift_dual(np.asarray(sol["lam_x"]).ravel(), NX, NU),
                      self._shift_dual(np.asarray(sol["lam_g"]).ravel(), NX, None))
        return Plan(states, controls, "solved", elapsed, iterations, float(sol["f"]), params, status,
                    meta={"cost_terms": dict(zip(COST_TERMS, terms)), "attempts": attempts,
                          "risk_hessian": self._kinds[index]})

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

    def _bounds(self, x0: np.ndarray, speed_limit: float) -> tuple[np.ndarray, np.ndarray]:
        """Box bounds on ``w``; stage 0 is free (fixed by the equality), speed and steering bounds are relaxed to
        what full braking / steering at the maximal rate can reach when the ego starts outside them."""
        cfg, b = self.config, self.config.bounds
        t, N = self.times, cfg.N
        v_ub = np.maximum(speed_limit, x0[4] + b.a_min * t)
        d_ub = np.maximum(b.delta_max, abs(x0[3]) - b.delta_dot_max * t)
        lx, ux = np.full((N + 1, NX), -np.inf), np.full((N + 1, NX), np.inf)  # x, y, yaw free; stage 0 free
        lx[1:, 3], lx[1:, 4], lx[1:, 5] = -d_ub[1:], 0.0, self.reference.theta[0]
        ux[1:, 3], ux[1:, 4], ux[1:, 5] = d_ub[1:], v_ub[1:], self.reference.theta[-1]
        lu = np.empty((N, NU))
        lu[:] = (-b.delta_dot_max, b.a_min, 0.0)
        uu = np.empty((N, NU))
        uu[:, 0], uu[:, 1], uu[:, 2] = b.delta_dot_max, b.a_max, b.progress_speed_factor * v_ub[:-1]
        return self._pack(lx, lu), self._pack(ux, uu)

    # ------------------------------------------------------------------------------------------ fallback
    def _fallback(self, x0: np.ndarray, params: RiskParameters, elapsed: float, iterations: int, status: str) -> Plan:
        """The previous plan shifted by one step while allowed, otherwise full braking with zero steering rate."""
        last = self._last_plan
        if last is not None and last.status != "brake" and self._shifts < self.config.max_shifts:
            self._shifts += 1
            tail_u = np.array([0.0, 0.0, last.states[-1, 4]])
            tail_x = self._step(last.states[-1], tail_u)
            states = np.vstack([last.states[1:], tail_x])
            controls = np.vstack([last.controls[1:], tail_u])
            return Plan(states, controls, "shifted", elapsed, iterations, float("nan"), params, status)
        return Plan(*self._braking(x0), "brake", elapsed, iterations, float("nan"), params, status)

    def _braking(self, x0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Full braking (down to standstill) with the steering held: states ``[N+1, 6]``, controls ``[N, 3]``."""
        states, controls = [x0], []
        for _ in range(self.config.N):
            v = states[-1][4]
            u = np.array([0.0, max(self.config.bounds.a_min, -v / self.config.Ts), v])
            controls.append(u)
            states.append(self._step(states[-1], u))
        return np.stack(states), np.stack(controls)

    def _step(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """One planner-model step (bicycle RK4 plus theta integration) in numpy."""
        nxt = rk4_step(x[:5], u[:2], self.config.Ts, self.config.wheelbase)
        return np.concatenate([nxt, [x[5] + self.config.Ts * u[2]]])

    # -------------------------------------------------------------------------------------------- layout
    def _pack(self, states: np.ndarray, controls: np.ndarray) -> np.ndarray:
        return np.concatenate([np.asarray(states).ravel(), np.asarray(controls).ravel()])

    def _unpack(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n_x = NX * (self.config.N + 1)
        return w[:n_x].reshape(-1, NX).copy(), w[n_x:].reshape(-1, NU).copy()

    def _shift_primal(self, w: np.ndarray) -> np.ndarray:
        """Previous solution ``w`` advanced one stage (one shift of the flat layout per block), the last state
        extrapolated with the last input, which is repeated."""
        n_x = NX * (self.config.N + 1)
        shifted = np.empty_like(w)
        shifted[:n_x - NX], shifted[n_x:-NU] = w[NX:n_x], w[n_x + NU:]
        shifted[-NU:] = w[-NU:]
        shifted[n_x - NX:n_x] = self._step(w[n_x - NX:n_x], w[-NU:])
        return shifted

    def _shift_dual(self, lam: np.ndarray, block_x: int, block_u: int | None) -> np.ndarray:
        """Multipliers advanced one stage (per-stage blocks of ``block_x``, then of ``block_u`` when given)."""
        n_x = block_x * (self.config.N + 1)
        parts = [lam[:n_x].reshape(-1, block_x)]
        if block_u is not None:
            parts.append(lam[n_x:].reshape(-1, block_u))
        return np.concatenate([np.vstack([q[1:], q[-1:]]).ravel() for q in parts])

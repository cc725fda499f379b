"""IPOPT backend of the MPCC: CasADi ``nlpsol`` (SX, IPOPT, exact Hessian) of the shared OCP
(riskplan.planning.mpcc.problem), built once per planner; the initial state and risk slots are parameters, the
bounds are passed per solve. Warm-started (primal and dual) from the previous solution shifted by one step; the risk
term's Hessian is exact, its positive semi-definite part, or exact first and PSD when that fails.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np

from riskplan.errors import UserError
from riskplan.planning.mpcc import problem as problem_module
from riskplan.planning.mpcc.problem import COST_TERMS, NU, NX, MPCCProblem
from riskplan.risk import field as field_module

SUCCESS_STATUSES = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


@dataclass
class IpoptResult:
    """One IPOPT solve: the last attempt's ``w``, its multipliers (None when it failed), IPOPT's status, the
    iterations of every attempt, the objective (nan when it failed), the wall time [s], how many attempts (risk
    Hessians) it took, the last one's Hessian and the cost breakdown (``COST_TERMS``; empty when it failed)."""

    w: np.ndarray
    lam_x: np.ndarray | None
    lam_g: np.ndarray | None
    status: str
    iterations: int
    cost: float
    solve_time_s: float
    attempts: int
    risk_hessian: str
    cost_terms: dict[str, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status in SUCCESS_STATUSES


class IpoptMPCC:
    """The problem's NLP as IPOPT solvers; ``solve`` tries the risk Hessians in turn (PSD first for a while after
    it rescued a solve)."""

    def __init__(self, problem: MPCCProblem):
        self.problem = problem
        self.config = problem.config
        self.cold_solvers, self.warm_solvers, self.cost_terms = self._build()
        self.reset()

    def reset(self) -> None:
        """Back to trying the exact risk Hessian first."""
        self._psd_first = 0  # steps left that try the PSD risk Hessian first

    def _build(self) -> tuple[tuple[ca.Function, ...], tuple[ca.Function, ...], ca.Function]:
        """IPOPT solvers over ``w = [vec(X), vec(U)]`` with ``p = [x0, stage vectors]``: cold ones (default barrier
        start) and primal-dual warm-started ones (small ``mu_init``), one per risk Hessian tried in turn, plus a cost
        breakdown function."""
        cfg, problem = self.config, self.problem
        N = cfg.N
        sym = ca.MX.sym if cfg.solver.codegen else ca.SX.sym
        X = sym("X", NX, N + 1)
        U = sym("U", NU, N)
        x0 = sym("x0", NX)
        stages = sym("stages", problem.stage_dim, N + 1)
        step = problem.step_function().map(N)
        state_terms = problem.stage_cost().map(N + 1)(X, stages)[0]  # [3, N+1]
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
        kinds = self.kinds = ("exact", "psd") if so.risk_hessian == "exact_then_psd" else (so.risk_hessian,)
        cold, warm = [], []
        for kind in kinds:
            options = {**common, "hess_lag": self._hessian(X, U, stages, w, p, kind)}
            source = self._compiled_library(nlp, options, kind) if so.codegen else nlp
            if so.codegen:
                options.pop("hess_lag", None)  # the library brings its own
            capped = len(kinds) > 1 and kind == "exact"
            cold_iter = min(so.exact_max_iter, so.cold_max_iter) if capped else so.cold_max_iter
            warm_opts = {"ipopt.max_iter": min(so.exact_max_iter, so.max_iter) if capped else so.max_iter}
            if so.warm_start:
                warm_opts.update({"ipopt.mu_init": so.mu_init, "ipopt.warm_start_init_point": "yes",
                                  "ipopt.warm_start_bound_push": 1e-6, "ipopt.warm_start_mult_bound_push": 1e-6,
                                  "ipopt.warm_start_slack_bound_push": 1e-6})
            cold.append(ca.nlpsol(f"mpcc_cold_{kind}", "ipopt", source, {**options, "ipopt.max_iter": cold_iter}))
            warm.append(ca.nlpsol(f"mpcc_warm_{kind}", "ipopt", source, {**options, **warm_opts}))
        return tuple(cold), tuple(warm), ca.Function("cost_terms", [w, p], [terms])

    def _stage_hessians(self, kind: str) -> tuple[ca.Function, ca.Function]:
        """Blocks of the Lagrangian's Hessian (the Lagrangian is a sum over stages): stage k over ``(x_k, u_k)``
        with the multiplier of step k's dynamics, and the last state alone; the risk part is exact or PSD."""
        cfg, problem = self.config, self.problem
        x, u, lam = ca.SX.sym("x", NX), ca.SX.sym("u", NU), ca.SX.sym("lam", NX)
        stage, lam_f = ca.SX.sym("stage", problem.stage_dim), ca.SX.sym("lam_f")
        terms, risk_psd = problem.stage_cost()(x, stage)
        state_cost = ca.sum1(terms[:2]) + (terms[2] if kind == "exact" else 0)
        input_cost = ca.sum1(ca.DM(cfg.R) * u**2)  # the progress reward is linear
        z = ca.vertcat(x, u)
        hz = ca.hessian(lam_f * (state_cost + input_cost) + ca.dot(lam, problem.step_function()(x, u)), z)[0]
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

    def _compiled_library(self, nlp: dict, options: dict, kind: str) -> str:
        """Path of a shared library with the NLP's functions in C, built with gcc once per problem (the hash covers
        everything that enters the functions: weights, horizon, risk shape, slots, reference tables, this code)."""
        so = self.config.solver
        compiler = shutil.which("gcc")
        if compiler is None:
            raise UserError("solver.codegen needs the C compiler 'gcc' on PATH: install it or set solver.codegen: false")
        digest = self.problem.digest([kind, list(so.compile_flags), ca.__version__],
                                             [__file__, problem_module.__file__, field_module.__file__])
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

    def solve(self, p: np.ndarray, bounds: tuple[np.ndarray, np.ndarray],
              warm: tuple[np.ndarray, np.ndarray | None, np.ndarray | None]) -> IpoptResult:
        """Solve with parameters ``p = [x0, stage vectors]``, box ``bounds`` (lower, upper over ``w``) from ``warm``
        (``w`` and the multipliers ``lam_x``, ``lam_g``: primal-dual with the warm-started solvers, or primal alone,
        the multipliers None, with the cold ones)."""
        lbw, ubw = bounds
        w0, lam_x0, lam_g0 = warm
        args = {"x0": np.clip(w0, lbw, ubw), "p": p, "lbx": lbw, "ubx": ubw, "lbg": 0.0, "ubg": 0.0}
        solvers = self.cold_solvers
        if lam_x0 is not None:
            args.update(lam_x0=lam_x0, lam_g0=lam_g0)
            solvers = self.warm_solvers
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
            return IpoptResult(w, None, None, status, iterations, float("nan"), elapsed, attempts, self.kinds[index])
        terms = np.asarray(self.cost_terms(w, p)).ravel()
        return IpoptResult(w, np.asarray(sol["lam_x"]).ravel(), np.asarray(sol["lam_g"]).ravel(), status, iterations,
                           float(sol["f"]), elapsed, attempts, self.kinds[index], dict(zip(COST_TERMS, terms)))

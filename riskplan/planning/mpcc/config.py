"""Options of the MPCC planner: horizon, weights, risk field, steering-rate margin and solver settings.

The defaults are the closed-loop planner (tuned on tuning seeds 1000+, README "Closed-loop results"); the step
``Ts``, the wheelbase and the vehicle's limits are no options here: they come from the planning context
(``riskplan.planning.base.PlanningContext``: the scenario's ego), so that the planner and the plant cannot disagree.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator

from riskplan.config import StrictModel
from riskplan.errors import UserError
from riskplan.planning.mpcc.acados_package import acados_template
from riskplan.risk.field import RiskFieldConfig


class AcadosOptions(StrictModel):
    """acados settings (``planner.solver.acados``), used when ``planner.solver.backend`` is ``acados``."""

    nlp_solver: Literal["SQP_RTI", "SQP"] = Field(
        "SQP_RTI", description="one SQP iteration per step (real-time iteration) or SQP to convergence")
    max_iter: int = Field(50, ge=1, description="iteration cap of SQP (a capped solve falls back to IPOPT)")
    cold_iterations: int = Field(
        30, ge=1, description="SQP_RTI without a previous acados solution (first step, after a failure): real-time "
        "iterations until the iterate moves less than 1e-3 (one from a warm start)")
    tol: float = Field(1e-4, gt=0.0, description="SQP's tolerance on the KKT residuals")
    regularize: Literal["PROJECT", "MIRROR", "CONVEXIFY"] = Field(
        "PROJECT", description="how the exact Hessian is made positive definite for the QP")
    qp_cond_N: int | None = Field(None, ge=1, description="stages of the partially condensed QP (default N / 4)")
    qp_iter_max: int = Field(50, ge=1, description="HPIPM iterations per QP")
    qp_mode: Literal["SPEED_ABS", "SPEED", "BALANCE", "ROBUST"] = Field(
        "BALANCE", description="HPIPM's mode (SPEED: a few tenths of a ms faster, but 7 QP failures left to IPOPT in "
        "3400 closed-loop steps where BALANCE had 1)")
    compile_flags: str = Field("-O2", description="C compiler flags of the generated model functions")


class SolverOptions(StrictModel):
    """Backend and IPOPT settings; the defaults are the measured fast setting."""

    backend: Literal["ipopt", "acados"] = Field(
        "ipopt", description="NLP solver: IPOPT, or acados (riskplan.planning.mpcc.acados) with IPOPT when it fails")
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
    """Horizon, weights, risk field and solver of the planner. ``q_v / (2 R[2])`` is the speed the progress term
    alone asks for (1.0 / 0.06 = 17 m/s: the road's limit binds; with ``q_v`` = 0.2 it crawled at 3.3 m/s).
    ``q_r`` = 100: with the safety layer doing the yielding, the soft risk only shapes the path; 300 (the setting
    without the layer) made the ego creep behind crossing traffic (left turn 10.2 -> 8.5 s mean over seeds
    1000-1029, no collision either way). ``q_c`` = 10 keeps it in its lane: with 2 it swerved metres sideways around
    predicted vehicles, into a left-turning car's path or until it faced away from its route and stood still."""

    name: Literal["mpcc"] = "mpcc"
    N: int = Field(80, ge=2, description="horizon in steps of the context's Ts (80 x 0.05 s = 4 s)")
    q_c: float = Field(10.0, ge=0.0, description="contouring error weight")
    q_l: float = Field(2.0, ge=0.0, description="lag error weight")
    R: tuple[float, float, float] = Field((2.0, 0.5, 0.03), description="input weights [delta_dot, a, v_theta]")
    q_r: float = Field(100.0, ge=0.0, description="risk weight")
    q_v: float = Field(1.0, ge=0.0, description="progress reward")
    steer_rate_margin: float = Field(
        0.8, gt=0.0, le=1.0, description="plans steer at most this fraction of the vehicle's steering-rate limit "
        "(0.8 of the scenario ego's 1.0 rad/s: 0.8 rad/s; the plant allows the full limit)")
    progress_speed_factor: float = Field(1.0, gt=0.0, description="v_theta <= factor * speed bound")
    risk: RiskFieldConfig = RiskFieldConfig()
    ego_circles: tuple[float, ...] = Field(
        (0.2, 2.5), min_length=1, description="metres ahead of the rear axle where risk is evaluated (mean)"
    )
    max_agents: int = Field(3, ge=1, description="nearest agents in the risk field")
    max_modes: int = Field(6, ge=1)
    mode_coverage: float = Field(0.95, gt=0.0, le=1.0)
    max_shifts: int = Field(5, ge=0, description="consecutive failures served by the shifted plan before braking")
    max_theta_drift: float = Field(5.0, gt=0.0, description="re-project theta when the plan's lags by more [m]")
    solver: SolverOptions = SolverOptions()

"""acados backend of the MPCC (riskplan.planning.mpcc.acados) against the IPOPT one on the same inputs: converged
SQP gives IPOPT's plan, RTI after a warm-up stays near it, a failed acados solve is solved by IPOPT (counted in
``plan.meta['backend']``), asking for acados without the package is a one-line config error, and the whole-horizon
(batched) solver calls store and give exactly what the package's per-stage calls do. A 2 s horizon and 4 risk slots
keep the compile (once per problem, cached) and the solves fast."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from riskplan.config import build_config
from riskplan.errors import UserError
from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import PlanningContext, VehicleLimits
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.mpcc import acados_package
from riskplan.planning.mpcc.acados import BATCH_MODULE, COLD_STEP_TOL, AcadosMPCC, AcadosResult, solver_digest
from riskplan.planning.mpcc.acados_package import acados_available
from riskplan.planning.mpcc.config import AcadosOptions, MPCCConfig, SolverOptions
from riskplan.planning.mpcc.planner import MPCCPlanner
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import RiskFieldConfig, risk_parameters

ROOT = Path(__file__).resolve().parents[2]

needs_acados = pytest.mark.skipif(not acados_available(), reason="comma-deps-acados is not installed (make venv)")
# The weights and risk field these cases were worked out with (the closed loop's defaults differ).
BASE = MPCCConfig(N=40, max_agents=2, max_modes=2, q_c=2.0, q_r=60.0, risk=RiskFieldConfig(a=4.0, time_gap_s=0.0))
TS, WHEELBASE = 0.05, 2.7
LIMITS = VehicleLimits()  # steering rate 1.0 rad/s, the plans 0.8 of it
SPEED_LIMIT = 8.0


def config(backend: str = "ipopt", **acados) -> MPCCConfig:
    """BASE with IPOPT's tolerance tightened (a reference solution) or with the acados backend and options."""
    solver = SolverOptions(tol=1e-8) if backend == "ipopt" else BASE.solver.model_copy(
        update={"backend": "acados", "acados": AcadosOptions(**acados)})
    return BASE.model_copy(update={"solver": solver})


def straight_road() -> ReferencePath:
    return ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))


def context(reference: ReferencePath) -> PlanningContext:
    return PlanningContext(reference, Ts=TS, wheelbase=WHEELBASE, limits=LIMITS)


def slower_car(x: float = 30.0, speed: float = 3.0) -> dict[str, AgentPrediction]:
    """A car ahead, 0.2 m left of the path, driving east at ``speed`` (one mode, 6 s)."""
    t = 0.5 * np.arange(1, 13)
    poses = np.stack([x + speed * t, np.full(12, 0.2), np.zeros(12)], axis=1)
    return {"car": AgentPrediction("car", poses[None], np.ones(1), 0.5)}


@pytest.fixture(scope="module")
def road() -> ReferencePath:
    return straight_road()


@pytest.fixture(scope="module")
def ipopt(road) -> MPCCPlanner:
    return MPCCPlanner(config(), context(road))


@pytest.fixture(scope="module")
def sqp(road) -> MPCCPlanner:
    return MPCCPlanner(config("acados", nlp_solver="SQP", tol=1e-8, max_iter=100), context(road))


@pytest.fixture(scope="module")
def rti(road) -> MPCCPlanner:
    return MPCCPlanner(config("acados"), context(road))


def nlp_parameters(planner: MPCCPlanner, ego: np.ndarray, predictions) -> tuple[np.ndarray, np.ndarray]:
    """``x0`` (theta projected, as on a first call) and the IPOPT NLP's parameter vector for these inputs."""
    x0 = np.concatenate([ego, [planner.reference.project(ego[0], ego[1])]])
    cfg = planner.config
    params = risk_parameters(predictions, planner.times, x0[:2], cfg.risk, cfg.max_agents, cfg.max_modes,
                             cfg.mode_coverage)
    return x0, np.concatenate([x0, params.stage_vectors().ravel()])


@needs_acados
def test_converged_sqp_gives_the_ipopt_plan(ipopt, sqp):
    ego, predictions = np.array([5.0, 0.3, 0.02, 0.0, 7.0]), slower_car()
    ipopt.reset()
    sqp.reset()
    reference = ipopt.plan(ego, predictions, SPEED_LIMIT)
    plan = sqp.plan(ego, predictions, SPEED_LIMIT)
    assert reference.status == plan.status == "solved"
    assert plan.meta["backend"] == "acados" and plan.solver_status == "ACADOS_SUCCESS" and plan.iterations > 1
    assert plan.controls[0] == pytest.approx(reference.controls[0], abs=1e-4)
    assert np.abs(plan.states - reference.states).max() < 1e-3
    assert np.abs(plan.controls - reference.controls).max() < 1e-3
    # acados's objective is the IPOPT NLP's objective (stage costs divided by Ts, since acados multiplies by it)
    x0, p = nlp_parameters(ipopt, ego, predictions)
    terms = np.asarray(ipopt._ipopt.cost_terms(ipopt.problem.pack(plan.states, plan.controls), p)).ravel()
    assert plan.cost == pytest.approx(terms.sum(), rel=1e-9)
    assert plan.cost == pytest.approx(reference.cost, rel=1e-6)
    # The plan obeys the plant: the numpy bicycle RK4 (plus theta) from x0, and the box bounds.
    assert plan.states[0] == pytest.approx(x0, abs=1e-9)
    for k in range(BASE.N):
        nxt = np.concatenate([rk4_step(plan.states[k, :5], plan.controls[k, :2], TS, WHEELBASE),
                              [plan.states[k, 5] + TS * plan.controls[k, 2]]])
        assert plan.states[k + 1] == pytest.approx(nxt, abs=1e-9)
    assert np.all(np.abs(plan.controls[:, 0]) <= 0.8 * LIMITS.delta_dot_max + 1e-6)
    assert np.all((plan.controls[:, 1] >= LIMITS.a_min - 1e-6) & (plan.controls[:, 1] <= LIMITS.a_max + 1e-6))
    assert np.all(plan.states[1:, 4] <= SPEED_LIMIT + 1e-6) and np.all(plan.states[:, 4] >= -1e-6)


@needs_acados
def test_rti_after_warm_up_stays_near_the_converged_plan(ipopt, rti):
    # Close the loop with one RTI iteration per step behind the slower car, then compare the RTI plan with the
    # converged IPOPT plan of the same step (same theta: IPOPT continues from the RTI planner's previous plan).
    rti.reset()
    ego, car_x, previous = np.array([5.0, 0.3, 0.02, 0.0, 7.0]), 30.0, None
    for step in range(41):
        predictions = slower_car(car_x)
        if step == 40:
            ipopt.reset()
            ipopt.adopt(previous)
            reference = ipopt.plan(ego, predictions, SPEED_LIMIT)
        plan = rti.plan(ego, predictions, SPEED_LIMIT)
        assert plan.status == "solved" and plan.meta["backend"] == "acados" and (plan.iterations == 1 or step == 0)
        ego = rk4_step(ego, plan.controls[0, :2], TS, WHEELBASE)
        car_x += 3.0 * TS
        previous = plan
    plan = previous
    assert reference.status == "solved"
    assert reference.states[0] == pytest.approx(plan.states[0])  # the same x0, theta included
    # One iteration per step lags the optimum a little (measured: 0.03 m/s^2 in a, 3 cm, 2e-5 of the cost).
    assert plan.controls[0] == pytest.approx(reference.controls[0], abs=0.05)
    assert np.abs(plan.states - reference.states).max() < 0.05
    assert plan.cost == pytest.approx(reference.cost, rel=1e-4)


@needs_acados
def test_rti_cold_start_iterates_to_the_converged_plan(ipopt, rti):
    # Without a previous acados solution (first step) one real-time iteration from the braking rollout would plan
    # to speed up into a stopped car; the cold start iterates until the iterate settles, which is IPOPT's plan.
    stopped = {"stopped": AgentPrediction("stopped", np.tile([22.0, 0.0, 0.0], (1, 12, 1)), np.ones(1), 0.5)}
    ego = np.array([5.0, 0.0, 0.0, 0.0, 6.0])
    ipopt.reset()
    rti.reset()
    reference, plan = ipopt.plan(ego, stopped, SPEED_LIMIT), rti.plan(ego, stopped, SPEED_LIMIT)
    assert plan.meta["backend"] == "acados" and 1 < plan.iterations <= rti.config.solver.acados.cold_iterations
    assert plan.controls[0] == pytest.approx(reference.controls[0], abs=1e-2)
    assert np.abs(plan.states - reference.states).max() < 0.02
    assert plan.controls[0, 1] < 0.0  # slowing down for the car


@needs_acados
def test_failed_acados_solve_is_solved_by_ipopt_and_counted(road):
    # One SQP iteration cannot reach the tolerance from the braking rollout: acados reports MAXITER, and the step
    # is IPOPT's solve of the same problem, exactly the plan a plain IPOPT planner gives.
    capped = MPCCPlanner(config("acados", nlp_solver="SQP", max_iter=1), context(road))
    plain = MPCCPlanner(BASE, context(road))
    ego, predictions = np.array([5.0, 0.3, 0.02, 0.0, 7.0]), slower_car()
    plan, expected = capped.plan(ego, predictions, SPEED_LIMIT), plain.plan(ego, predictions, SPEED_LIMIT)
    assert plan.status == "solved" and plan.meta["backend"] == "ipopt_fallback"
    assert plan.meta["acados_status"] == "ACADOS_MAXITER" and plan.solver_status == expected.solver_status
    assert np.array_equal(plan.states, expected.states) and np.array_equal(plan.controls, expected.controls)
    assert plan.iterations == expected.iterations + 1  # the failed acados iteration is counted too


@needs_acados
def test_nan_inputs_fall_back_to_ipopt_then_the_shifted_plan_and_acados_recovers(rti):
    rti.reset()
    ego = np.array([5.0, 0.0, 0.0, 0.0, 6.0])
    first = rti.plan(ego, {}, SPEED_LIMIT)
    assert first.meta["backend"] == "acados" and first.status == "solved"
    broken = {"bad": AgentPrediction("bad", np.full((1, 12, 3), np.nan), np.ones(1), 0.5)}  # NaN in the cost
    failed = rti.plan(ego, broken, SPEED_LIMIT)
    assert failed.meta["backend"] == "ipopt_fallback" and failed.status == "shifted"
    assert failed.states[:-1] == pytest.approx(first.states[1:], abs=0.0)
    recovered = rti.plan(ego, {}, SPEED_LIMIT)  # acados's iterate was reset after the failure
    assert recovered.meta["backend"] == "acados" and recovered.status == "solved"
    assert np.isfinite(recovered.states).all()


def per_stage_solve(acados: AcadosMPCC, x0: np.ndarray, stages: np.ndarray, bounds, guess) -> AcadosResult:
    """``AcadosMPCC.solve`` as it was before the batched calls: every stage's bounds, parameters and guess set, and
    the solution read, with the package's own per-stage ``set`` / ``get`` (the reference of the batched path)."""
    problem, solver, N = acados.problem, acados.solver, acados.config.N
    (lx, lu), (ux, uu) = (problem.unpack(b) for b in bounds)
    for k in range(N):
        solver.set(k + 1, "lbx", lx[k + 1, 3:])
        solver.set(k + 1, "ubx", ux[k + 1, 3:])
        solver.set(k, "lbu", lu[k])
        solver.set(k, "ubu", uu[k])
    solver.set(0, "lbx", x0)
    solver.set(0, "ubx", x0)
    states, controls = guess
    for k in range(N):
        solver.set(k, "p", stages[k])
        solver.set(k, "x", states[k])
        solver.set(k, "u", controls[k])
    solver.set(N, "p", stages[N])
    solver.set(N, "x", states[N])
    rounds = 1 if acados._warm else acados.options.cold_iterations
    iterations, internal, iterate = 0, 0.0, np.concatenate([states.ravel(), controls.ravel()])
    for _ in range(rounds):
        status = solver.solve()
        internal += float(np.sum(solver.get_stats("time_tot")))
        iterations += 1
        states = np.stack([solver.get(k, "x") for k in range(N + 1)])
        controls = np.stack([solver.get(k, "u") for k in range(N)])
        previous, iterate = iterate, np.concatenate([states.ravel(), controls.ravel()])
        if status != 0 or np.abs(iterate - previous).max() < COLD_STEP_TOL:
            break
    result = AcadosResult(states, controls, int(status), iterations, float(solver.get_cost()), internal)
    acados._warm = result.ok
    if not result.ok:
        acados.reset()
    return result


@needs_acados
def test_batched_calls_store_and_read_what_the_per_stage_calls_do(rti):
    solver, N = rti._acados.solver, BASE.N
    rng = np.random.default_rng(0)
    states, controls = rng.normal(size=(N + 1, 6)), rng.normal(size=(N, 3))
    solver.set_stages("x", 0, states)
    solver.set_stages("u", 0, controls)
    assert np.array_equal(np.stack([solver.get(k, "x") for k in range(N + 1)]), states)
    assert np.array_equal(np.stack([solver.get(k, "u") for k in range(N)]), controls)
    for k in range(N):
        solver.set(k, "u", controls[k] + 1.0)
    assert np.array_equal(solver.get_stages("u", 0, N), controls + 1.0)
    assert np.array_equal(solver.get_stages("x", 3, 2), states[3:5])
    for bad in (lambda: solver.set_stages("x", 0, np.zeros((N + 1, 5))),  # wrong dimension
                lambda: solver.set_stages("u", 1, np.zeros((N, 3))),  # past the last input stage
                lambda: solver.set_stages("lbx", 0, np.zeros((2, 3))),  # stage 0 bounds the whole state
                lambda: solver.set_stages("p", 0, np.zeros((1, 6))),  # parameters go through set_params
                lambda: solver.set_params(np.zeros((N, rti.problem.stage_dim)))):
        with pytest.raises(ValueError):
            bad()
    rti.reset()


@needs_acados
def test_batched_solves_give_the_per_stage_solves_bit_for_bit(road, rti):
    # Two planners on the same problem in closed loop (the cold start, then warm real-time iterations) behind the
    # slower car, one of them solving with the per-stage calls: every plan is the same to the last bit.
    reference = MPCCPlanner(config("acados"), context(road))
    reference._acados.solve = lambda *args: per_stage_solve(reference._acados, *args)
    rti.reset()
    ego, car_x = np.array([5.0, 0.3, 0.02, 0.0, 7.0]), 30.0
    for step in range(8):
        predictions = slower_car(car_x)
        plan, expected = rti.plan(ego, predictions, SPEED_LIMIT), reference.plan(ego, predictions, SPEED_LIMIT)
        assert plan.meta["backend"] == expected.meta["backend"] == "acados"
        assert plan.iterations == expected.iterations and (plan.iterations > 1) == (step == 0)
        assert np.array_equal(plan.states, expected.states) and np.array_equal(plan.controls, expected.controls)
        assert plan.cost == expected.cost
        ego = rk4_step(ego, plan.controls[0, :2], TS, WHEELBASE)
        car_x += 3.0 * TS


@needs_acados
def test_compiled_solver_is_reused_from_the_cache(rti, road):
    library = next(rti._acados.directory.glob(f"{BATCH_MODULE}*.so"))
    built = library.stat().st_mtime_ns
    again = MPCCPlanner(config("acados"), context(road))
    assert again._acados.directory == rti._acados.directory
    assert library.stat().st_mtime_ns == built
    assert solver_digest(again.problem) == rti._acados.digest
    for change in ({"q_c": 3.0}, {"N": 41}, {"max_modes": 3}, {"risk": {"a": 5.0}}):  # each is another problem
        other = MPCCPlanner(BASE.model_validate({**BASE.model_dump(), **change}), context(road))
        assert solver_digest(other.problem) != rti._acados.digest
    other = MPCCPlanner(BASE, context(ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 1.0]]))))
    assert solver_digest(other.problem) != rti._acados.digest
    for step, wheelbase in ((0.1, WHEELBASE), (TS, 3.0)):  # the context's step and wheelbase are compiled in
        other = MPCCPlanner(BASE, PlanningContext(road, Ts=step, wheelbase=wheelbase, limits=LIMITS))
        assert solver_digest(other.problem) != rti._acados.digest


def test_acados_backend_without_the_package_is_a_one_line_config_error(monkeypatch, road):
    monkeypatch.setitem(sys.modules, "acados", None)  # the package cannot be imported
    monkeypatch.setattr(acados_package, "_loaded", None)
    with pytest.raises(UserError) as error:
        build_config(MPCCConfig, {"solver": {"backend": "acados"}}, "planner")
    message = str(error.value)
    assert "\n" not in message and "solver.backend" in message and "comma-deps-acados" in message
    unchecked = BASE.model_copy(update={"solver": BASE.solver.model_copy(update={"backend": "acados"})})
    with pytest.raises(UserError, match="comma-deps-acados"):
        MPCCPlanner(unchecked, context(road))
    assert build_config(MPCCConfig, {"solver": {"backend": "ipopt"}}).solver.backend == "ipopt"


@needs_acados
def test_failed_solver_build_is_a_one_line_error_with_a_log(tmp_path, road):
    broken = config("acados", compile_flags="-fno-such-flag")
    broken = broken.model_copy(update={"solver": broken.solver.model_copy(update={"cache_dir": str(tmp_path)})})
    with pytest.raises(UserError, match="acados solver build failed at 'make'") as error:
        MPCCPlanner(broken, context(road))
    assert "\n" not in str(error.value) and "compile_flags '-fno-such-flag'" in str(error.value)
    (log,) = tmp_path.glob("*.log")
    assert "no-such-flag" in log.read_text()
    assert [p for p in tmp_path.iterdir() if p.is_dir()] == []  # no half-built solver is left to be picked up


@pytest.mark.slow
def test_trtp_and_the_acados_planner_run_in_one_process():
    """The shipped TRTP config with the acados backend drives an episode (in a child process, so that a crash is a
    failed test): acados's libraries must not replace the BLAS symbols PyTorch calls (qpOASES_e exports its own
    sgemm_/dgemm_; loaded globally, TRTP's first forward pass crashed)."""
    script = (
        "from riskplan.config import load_config\n"
        "from riskplan.experiments.closed_loop import ClosedLoop\n"
        "from riskplan.experiments.config import SimulationConfig\n"
        f"config = load_config(SimulationConfig, {str(ROOT / 'configs' / 'simulate_trtp.yaml')!r},\n"
        "                     {'scenario': 'left_turn', 'time_limit_s': 3.0, 'planner': {'solver': {'backend': 'acados'}}})\n"
        "record = ClosedLoop(config).run(1000)\n"
        "print(record.outcome, sum(s.predict_time_s is not None for s in record.steps))\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    outcome, predictions = done.stdout.split()[-2:]
    assert outcome in ("timeout", "success") and int(predictions) >= 25  # TRTP ran every 0.1 s for 3 s

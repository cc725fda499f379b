"""MPCC planner (docs/method.md §MPCC) closed loop with the bicycle model: path following at the speed limit, stopping
behind a stopped car, the shifted / brake fallbacks, and determinism. A 2 s horizon (N = 40) keeps it fast."""

import math

import casadi as ca
import numpy as np
import pytest

from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import PlanningContext, VehicleLimits
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.mpcc.config import MPCCConfig, SolverOptions
from riskplan.planning.mpcc.planner import MPCCPlanner
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import RiskFieldConfig

# The weights and risk field these cases were worked out with (the closed loop's defaults differ).
CONFIG = MPCCConfig(N=40, q_c=2.0, q_r=60.0, risk=RiskFieldConfig(a=4.0, time_gap_s=0.0))
TS, WHEELBASE = 0.05, 2.7
LIMITS = VehicleLimits()  # steering rate 1.0 rad/s, the plans 0.8 of it
SPEED_LIMIT = 8.0
EGO_FRONT = 3.6  # rear axle to front bumper [m] of a 4.5 m car with 0.9 m rear overhang
CAR_LENGTH = 4.5


def straight_road() -> ReferencePath:
    return ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))


def context(reference: ReferencePath) -> PlanningContext:
    return PlanningContext(reference, Ts=TS, wheelbase=WHEELBASE, limits=LIMITS)


def gentle_curve(radius: float = 50.0) -> ReferencePath:
    """20 m straight east, then a left arc of ``radius`` turning 90 degrees."""
    straight = np.stack([np.linspace(-20.0, 0.0, 10), np.zeros(10)], axis=1)
    ang = np.linspace(0.0, np.pi / 2, 60)[1:]
    arc = np.stack([radius * np.sin(ang), radius * (1.0 - np.cos(ang))], axis=1)
    return ReferencePath.from_polyline(np.vstack([straight, arc]))


@pytest.fixture(scope="module")
def straight_planner() -> MPCCPlanner:
    return MPCCPlanner(CONFIG, context(straight_road()))


def drive(planner: MPCCPlanner, ego: np.ndarray, steps: int, predictions=None, speed_limit: float = SPEED_LIMIT):
    """Close the loop with the plant = the planner's own bicycle; returns the ego states [steps + 1, 5] and plans."""
    planner.reset()
    states, plans = [np.asarray(ego, dtype=float)], []
    for _ in range(steps):
        plan = planner.plan(states[-1], predictions or {}, speed_limit)
        plans.append(plan)
        states.append(rk4_step(states[-1], plan.controls[0, :2], TS, WHEELBASE))
    return np.stack(states), plans


def contouring_errors(reference: ReferencePath, states: np.ndarray) -> np.ndarray:
    """Distance of each rear-axle position to the reference table (dense: 0.5 m spacing, linear in between)."""
    fine = reference.evaluate(np.arange(reference.theta[0], reference.theta[-1], 0.05))[:, :2]
    return np.array([np.min(np.linalg.norm(fine - s[:2], axis=1)) for s in states])


def test_straight_road_follows_path_and_settles_at_speed_limit(straight_planner):
    # Start 0.5 m left of the path, slightly yawed and slow.
    states, plans = drive(straight_planner, np.array([5.0, 0.5, 0.05, 0.0, 3.0]), 140)
    assert all(p.status == "solved" for p in plans)
    assert np.abs(states[60:, 1]).max() < 0.05  # converged onto y = 0
    assert np.abs(states[:, 1]).max() < 0.6  # no overshoot beyond the initial offset
    assert states[:, 4].max() <= SPEED_LIMIT + 1e-3  # never above the limit by more than a hair
    assert states[-20:, 4] == pytest.approx(SPEED_LIMIT, abs=0.1)
    assert np.all(np.diff(states[:, 0]) > 0)  # always moving forward


def test_gentle_curve_follows_path_at_speed_limit():
    reference = gentle_curve()
    planner = MPCCPlanner(CONFIG, context(reference))
    states, plans = drive(planner, np.array([-15.0, 0.0, 0.0, 0.0, SPEED_LIMIT]), 140)  # 7 s: well into the arc
    assert all(p.status == "solved" for p in plans)
    assert contouring_errors(reference, states).max() < 0.3
    assert np.hypot(states[-1, 0], states[-1, 1] - 50.0) == pytest.approx(50.0, abs=0.3)  # on the circle
    assert states[-1, 1] > 10.0  # well into the turn
    assert states[:, 4].max() <= SPEED_LIMIT + 1e-3
    assert states[-20:, 4] == pytest.approx(SPEED_LIMIT, abs=0.15)
    # Steady steering on the arc matches the bicycle's geometry: tan(delta) = L / R.
    assert np.tan(states[-1, 3]) == pytest.approx(WHEELBASE / 50.0, rel=0.15)


def stopped_car(x: float) -> AgentPrediction:
    """One stationary mode at (x, 0) heading east (box centre)."""
    return AgentPrediction("stopped", np.tile([x, 0.0, 0.0], (1, 12, 1)), np.ones(1), 0.5)


@pytest.mark.slow
def test_stops_behind_a_stopped_car(straight_planner):
    car_x = 35.0
    states, plans = drive(straight_planner, np.array([5.0, 0.0, 0.0, 0.0, 6.0]), 125,
                          {"stopped": stopped_car(car_x)})
    gap = (car_x - CAR_LENGTH / 2) - (states[:, 0] + EGO_FRONT)  # car rear minus ego front bumper
    assert gap.min() > 0.5
    assert np.abs(states[:, 1]).max() < 0.3  # stays in its lane behind the car (no swerve)
    assert states[-1, 4] < 0.5  # (almost) stopped
    assert gap[-1] < 10.0  # but did not give up far away


def test_solver_converges_while_approaching_a_stopped_car(straight_planner):
    # On the path behind the car the risk makes the lateral direction a saddle: the exact-Hessian attempt stalls
    # (IPOPT's inertia correction crawls) and the PSD risk Hessian converges.
    _, plans = drive(straight_planner, np.array([15.0, 0.0, 0.0, 0.0, 6.5]), 3, {"stopped": stopped_car(35.0)})
    assert [p.status for p in plans] == ["solved"] * 3


def test_failed_warm_solve_falls_back_to_the_shifted_plan():
    config = CONFIG.model_copy(update={"solver": SolverOptions(max_iter=0)})  # every warm-started solve fails
    planner = MPCCPlanner(config, context(straight_road()))
    ego = np.array([5.0, 0.0, 0.0, 0.0, 5.0])
    first = planner.plan(ego, {}, SPEED_LIMIT)
    assert first.status == "solved"  # the first (cold) solve has its own iteration budget
    ego = rk4_step(ego, first.controls[0, :2], TS, WHEELBASE)
    second = planner.plan(ego, {}, SPEED_LIMIT)
    assert second.status == "shifted" and second.solver_status == "Maximum_Iterations_Exceeded"
    assert second.states[:-1] == pytest.approx(first.states[1:], abs=0.0)
    assert second.controls[:-1] == pytest.approx(first.controls[1:], abs=0.0)
    # The appended tail holds steering and speed and integrates the bicycle one step.
    tail = first.states[-1]
    assert second.states[-1, 4] == pytest.approx(tail[4])
    assert second.states[-1, 0] == pytest.approx(tail[0] + TS * tail[4], rel=1e-6)
    # After a fallback the next solve is a cold one again, which succeeds.
    assert planner.plan(ego, {}, SPEED_LIMIT).status == "solved"


def test_repeated_failures_shift_max_shifts_times_then_brake(straight_planner):
    planner = straight_planner
    planner.reset()
    ego = np.array([5.0, 0.0, 0.0, 0.0, 6.0])
    assert planner.plan(ego, {}, SPEED_LIMIT).status == "solved"
    broken = {"bad": AgentPrediction("bad", np.full((1, 12, 3), np.nan), np.ones(1), 0.5)}  # NaN in the cost
    statuses = [planner.plan(ego, broken, SPEED_LIMIT) for _ in range(CONFIG.max_shifts + 2)]
    assert [p.status for p in statuses] == ["shifted"] * CONFIG.max_shifts + ["brake", "brake"]
    assert all(p.solver_status not in ("Solve_Succeeded", "Solved_To_Acceptable_Level", "") for p in statuses)
    brake = statuses[-1]
    # Full braking from the current state, steering held: v_k = max(v0 + a_min k Ts, 0).
    expected_v = np.maximum(ego[4] + LIMITS.a_min * TS * np.arange(CONFIG.N + 1), 0.0)
    assert brake.states[:, 4] == pytest.approx(expected_v, abs=1e-9)
    assert brake.states[0, :5] == pytest.approx(ego)
    assert np.all(brake.controls[:, 0] == 0.0) and np.all(brake.states[:, 1] == 0.0)
    # Good inputs again: the planner recovers with a cold solve.
    assert planner.plan(ego, {}, SPEED_LIMIT).status == "solved"


def test_same_inputs_give_the_same_plan(straight_planner):
    preds = {"car": AgentPrediction("car", np.stack([np.stack([30.0 + 3.0 * np.arange(1, 13) * 0.5, np.full(12, 0.2),
                                                               np.zeros(12)], axis=1)]), np.ones(1), 0.5)}
    ego = np.array([5.0, 0.3, 0.02, 0.0, 7.0])
    runs = [drive(straight_planner, ego, 5, preds) for _ in range(2)]
    (s1, p1), (s2, p2) = runs
    assert np.array_equal(s1, s2)
    for a, b in zip(p1, p2):
        assert np.array_equal(a.states, b.states) and np.array_equal(a.controls, b.controls)
        assert a.status == b.status == "solved" and a.iterations == b.iterations


def test_stagewise_hessian_equals_casadis_hessian_of_the_whole_lagrangian():
    # The planner assembles IPOPT's Hessian from per-stage blocks; with the exact risk term it must equal CasADi's
    # own Hessian of lam_f f + lam_g' g over the whole problem, at an arbitrary point.
    config = CONFIG.model_copy(update={"N": 6, "max_agents": 1, "max_modes": 2,
                                     "solver": SolverOptions(risk_hessian="exact")})
    solver = MPCCPlanner(config, context(straight_road()))._ipopt.warm_solvers[0]
    oracle = solver.oracle()
    rng = np.random.default_rng(3)
    w = rng.normal(size=oracle.numel_in(0))
    w[5:6 * 7:6] = np.linspace(2.0, 12.0, 7)  # theta inside the reference
    p = np.concatenate([rng.normal(size=6), np.tile([0.9, 3.0, 0.5, 0.3, 0.6, 4.0, 1.0, -0.4, 0.1, 0.4, 6.5], 7)])
    lam_f, lam_g = 0.7, rng.normal(size=oracle.numel_out(1))
    ws, ps = ca.SX.sym("w", w.size), ca.SX.sym("p", p.size)
    f, g = oracle(ws, ps)[:2]
    expected = ca.Function("h", [ws, ps], [ca.triu(ca.hessian(lam_f * f + ca.dot(lam_g, g), ws)[0])])(w, p)
    got = solver.get_function("nlp_hess_l")(w, p, lam_f, lam_g)
    assert np.abs(np.array(ca.densify(got - expected))).max() < 1e-9 * np.abs(np.array(ca.densify(expected))).max()


def test_psd_risk_hessian_hand_case_and_saddle_behind_a_car():
    # One Gaussian at the origin heading east, one ego circle at the rear axle: Theta = exp(-q), q = x^2/a^2 +
    # y^2/b^2 (discount 1, p = 1). Its PSD stand-in is q_r exp(-q) grad q grad q' in (x, y); nothing on yaw.
    config = CONFIG.model_copy(update={"N": 3, "max_agents": 1, "max_modes": 1, "ego_circles": (0.0,)})
    planner = MPCCPlanner(config, context(straight_road()))
    a2, b2 = config.risk.a ** 2, config.risk.b ** 2
    stage = [1.0, 0.0, 0.0, 0.0, 1.0, config.risk.a]
    for x, y in ((-3.0, 0.7), (-3.0, 0.0)):
        terms, psd = (np.array(v) for v in planner.problem.stage_cost()([x, y, 0.3, 0.0, 5.0, 0.0], stage))
        value = math.exp(-(x**2 / a2 + y**2 / b2))
        grad_q = np.array([2 * x / a2, 2 * y / b2])
        assert terms[2, 0] == pytest.approx(config.q_r * value, rel=1e-12)
        assert psd[:2, :2] == pytest.approx(config.q_r * value * np.outer(grad_q, grad_q), rel=1e-12)
        assert np.all(psd[2] == 0.0) and np.all(psd[:, 2] == 0.0)
        assert np.linalg.eigvalsh(psd).min() >= -1e-12
    # On the line behind the car the exact lateral curvature is -2 q_r exp(-q) / b^2 < 0 (a saddle), the PSD one 0.
    x = ca.SX.sym("x", 6)
    exact = ca.Function("h", [x], [ca.hessian(planner.problem.stage_cost()(x, stage)[0][2], x)[0]])([-3.0, 0, 0, 0, 5, 0])
    assert float(exact[1, 1]) == pytest.approx(-2 * config.q_r * math.exp(-9 / a2) / b2, rel=1e-12)
    assert psd[1, 1] == 0.0

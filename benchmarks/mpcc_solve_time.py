"""MPCC solve time over consecutive warm-started steps: an unprotected left turn with 3 oncoming vehicles, or a
straight road with a stopped car ahead (the case where the exact risk Hessian is a saddle).

The ego drives the scenario closed loop with the default planner (bicycle model as the plant); in the left turn each
oncoming vehicle really drives straight on at constant speed but is predicted with 4 modes (keep speed, brake to a
stop, turn right, turn left). The recorded (state, predictions) sequence is then replayed, in the same process, to
planners with the solver options of each ``--variant`` (``acados``: SQP_RTI, ``acados_sqp``: SQP to convergence;
their solvers are compiled once and cached). Prints the machine, median / p95 / p99 solve times (wall, and CPU time
of the whole ``plan`` call), iterations, statuses (fallbacks), answering backends, second attempts and PSD-Hessian
solves, and per variant the ratio of its median / p99 plan() CPU time to the default IPOPT planner's.
``--json PATH`` appends each planner's plan() CPU time for ``benchmarks/summary.py``.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/mpcc_solve_time.py [--steps 100] [--scenario left_turn]
        [--variant exact psd codegen acados acados_sqp ...] [--json build/bench.jsonl]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from collections import Counter
from pathlib import Path

import numpy as np
from breakdown import quantiles, write_result

from riskplan.maps.lane_graph import arc_lengths
from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.bicycle import rk4_step
from riskplan.planning.base import PlanningContext
from riskplan.planning.mpcc.config import MPCCConfig, SolverOptions
from riskplan.planning.mpcc.planner import MPCCPlanner
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import RiskFieldConfig

LANE = 1.75  # lane centre offset from the road axis [m]; right-hand traffic, junction centred at the origin
TS, WHEELBASE = 0.05, 2.7  # planner step [s] and wheelbase [m] of the scenarios' ego
# The planner these timings were measured with (the weights and risk field before the closed-loop tuning).
TIMED_CONFIG = MPCCConfig(q_c=2.0, q_r=60.0, risk=RiskFieldConfig(a=4.0, time_gap_s=0.0))


def context(reference: ReferencePath) -> PlanningContext:
    """The planning context of ``reference`` with the scenarios' step, wheelbase and vehicle limits."""
    return PlanningContext(reference, Ts=TS, wheelbase=WHEELBASE)


def _arc(center: tuple[float, float], radius: float, start: float, end: float) -> np.ndarray:
    """Points on a circular arc from angle ``start`` to ``end`` (radians)."""
    a = np.linspace(start, end, 20)
    return np.stack([center[0] + radius * np.cos(a), center[1] + radius * np.sin(a)], axis=1)


def left_turn_reference() -> ReferencePath:
    """Ego route: north on x = +1.75 up to the junction, left turn, then west on y = +1.75."""
    approach = np.stack([np.full(10, LANE), np.linspace(-60.0, -7.0, 10)], axis=1)
    turn = _arc((-7.0, -7.0), 7.0 + LANE, 0.0, np.pi / 2)
    leave = np.stack([np.linspace(-7.0, -60.0, 10), np.full(10, LANE)], axis=1)
    return ReferencePath.from_polyline(np.vstack([approach, turn[1:], leave[1:]]))


def _oncoming_paths(y0: float) -> dict[str, np.ndarray]:
    """Polylines of a southbound car at (-1.75, y0): straight on, right turn (to the west), left turn (to the east)."""
    entry = np.stack([np.full(10, -LANE), np.linspace(y0, 7.0, 10)], axis=1)
    straight = np.stack([np.full(10, -LANE), np.linspace(7.0, -80.0, 10)], axis=1)
    right = np.vstack([_arc((-7.0, 7.0), 7.0 - LANE, 0.0, -np.pi / 2), np.stack([np.linspace(-7.0, -80.0, 10), np.full(10, LANE)], 1)])
    left = np.vstack([_arc((7.0, 7.0), 7.0 + LANE, np.pi, 3 * np.pi / 2), np.stack([np.linspace(7.0, 80.0, 10), np.full(10, -LANE)], 1)])
    return {name: np.vstack([entry, tail[1:]]) for name, tail in (("straight", straight), ("right", right), ("left", left))}


def _poses_along(path: np.ndarray, distance: np.ndarray) -> np.ndarray:
    """Poses ``[T, 3]`` at arc lengths ``distance`` along ``path``."""
    s = arc_lengths(path)
    x, y = np.interp(distance, s, path[:, 0]), np.interp(distance, s, path[:, 1])
    seg = np.clip(np.searchsorted(s, distance) - 1, 0, len(path) - 2)
    d = path[seg + 1] - path[seg]
    return np.stack([x, y, np.arctan2(d[:, 1], d[:, 0])], axis=1)


def oncoming_prediction(agent_id: str, y: float, speed: float, dt: float = 0.5, steps: int = 12) -> AgentPrediction:
    """Four modes for a southbound car at (-1.75, y) driving at ``speed``: keep speed, stop before the junction,
    turn right, turn left (turns slowed to 6 m/s); once it has reached the junction only keeping speed is left."""
    t = dt * np.arange(1, steps + 1)
    paths = _oncoming_paths(y)
    if y < 9.0:
        return AgentPrediction(agent_id, _poses_along(paths["straight"], speed * t)[None], np.ones(1), dt)
    stop_dist = max(y - 9.0, 0.5)
    decel = speed**2 / (2 * stop_dist)
    braking = np.minimum(speed * t - 0.5 * decel * t**2, stop_dist) if speed > 0 else np.zeros_like(t)
    braking = np.where(t < speed / max(decel, 1e-6), braking, stop_dist)
    turning = np.minimum(speed, 6.0) * t
    trajectories = np.stack([
        _poses_along(paths["straight"], speed * t),
        _poses_along(paths["straight"], braking),
        _poses_along(paths["right"], turning),
        _poses_along(paths["left"], turning),
    ])
    return AgentPrediction(agent_id, trajectories, np.array([0.4, 0.3, 0.2, 0.1]), dt)


STOPPED_CAR = {"stopped": AgentPrediction("stopped", np.tile([35.0, 0.0, 0.0], (1, 12, 1)), np.ones(1), 0.5)}
VARIANTS = {  # name -> SolverOptions update
    "exact": {"risk_hessian": "exact"},
    "psd": {"risk_hessian": "psd"},
    "exact_max_iter=15": {"exact_max_iter": 15},
    "mu_init=1e-3": {"mu_init": 1e-3},
    "primal-warm-only": {"warm_start": False},
    "codegen": {"codegen": True},
    "codegen-exact": {"codegen": True, "risk_hessian": "exact"},
    "acados": {"backend": "acados"},
    "acados_sqp": {"backend": "acados", "acados": {"nlp_solver": "SQP"}},
}


def timed_plan(planner: MPCCPlanner, ego: np.ndarray, predictions: dict, speed_limit: float):
    """``planner.plan`` with the process CPU time it took stored in ``plan.meta['cpu_s']`` (the machine is shared,
    so wall times include waiting for a core)."""
    start = time.process_time()
    plan = planner.plan(ego, predictions, speed_limit)
    plan.meta["cpu_s"] = time.process_time() - start
    return plan


def drive(planner: MPCCPlanner, steps: int, scenario: str = "left_turn", speed_limit: float = 10.0):
    """Closed-loop run of ``scenario``; returns the per-step (ego state, predictions) inputs and the plans."""
    if scenario == "left_turn":
        ego = np.array([LANE, -45.0, np.pi / 2, 0.0, 6.0])
        cars = {"car1": [30.0, 10.0], "car2": [48.0, 10.0], "car3": [70.0, 9.0]}  # y, speed (southbound)
    else:  # a car stopped on the path 30 m ahead
        ego, cars = np.array([5.0, 0.0, 0.0, 0.0, 6.0]), {}
    dt = TS
    inputs, plans = [], []
    for _ in range(steps):
        predictions = {cid: oncoming_prediction(cid, y, v) for cid, (y, v) in cars.items()} or STOPPED_CAR
        plan = timed_plan(planner, ego, predictions, speed_limit)
        inputs.append((ego.copy(), predictions))
        plans.append(plan)
        ego = rk4_step(ego, plan.controls[0, :2], dt, WHEELBASE)
        for car in cars.values():
            car[0] -= car[1] * dt
    return inputs, plans


def replay(planner: MPCCPlanner, inputs, speed_limit: float = 10.0):
    """Feed a recorded input sequence to another planner."""
    return [timed_plan(planner, ego, predictions, speed_limit) for ego, predictions in inputs]


def summary(name: str, plans) -> tuple[float, float]:
    """Print median / p95 / p99 solve time and plan() CPU time (first solve excluded), iterations, statuses,
    answering backends and PSD retries; returns the median and p99 plan() CPU time [ms]."""
    ms = np.array([p.solve_time_s for p in plans[1:]]) * 1e3
    cpu = np.array([p.meta["cpu_s"] for p in plans[1:]]) * 1e3
    its = np.array([p.iterations for p in plans[1:]])
    counts = Counter(p.status for p in plans)
    backends = Counter(p.meta.get("backend", "?") for p in plans)
    retries = sum(p.meta.get("attempts", 1) > 1 for p in plans)
    psd = sum(p.meta.get("risk_hessian") == "psd" for p in plans)
    q = lambda a: " ".join(f"{np.percentile(a, k):6.1f}" for k in (50, 95, 99))  # noqa: E731
    print(f"{name:20s} solve wall p50/p95/p99 {q(ms)} ms | plan() cpu p50/p95/p99 {q(cpu)} ms | "
          f"iterations median {np.median(its):.0f} p95 {np.percentile(its, 95):.0f} | {dict(counts)} | "
          f"{dict(backends)} | second attempts {retries}, PSD solves {psd}")
    internal = [p.meta["acados_time_s"] * 1e3 for p in plans[1:] if "acados_time_s" in p.meta]
    if internal:
        print(f"{'':20s} acados's own time_tot p50/p95/p99 {q(internal)} ms (the steps it answered)")
    return float(np.median(cpu)), float(np.percentile(cpu, 99))


def machine() -> str:
    """One line on where the numbers come from: platform, CPU model, cores, load (other jobs) and threads."""
    model = platform.processor() or platform.machine()
    if Path("/proc/cpuinfo").is_file():
        names = [line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                 if line.startswith("model name")]
        model = names[0] if names else model
    load = " ".join(f"{x:.1f}" for x in os.getloadavg())
    return (f"machine: {platform.platform()} | {model} | cpus: {os.cpu_count()} | load average {load} | "
            f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}")


def cpu_ticks() -> tuple[int, int]:
    """(steal, total) CPU ticks of the whole machine so far (``/proc/stat``; zeros where it does not exist)."""
    stat = Path("/proc/stat")
    if not stat.is_file():
        return 0, 0
    ticks = [int(x) for x in stat.read_text().splitlines()[0].split()[1:9]]  # user .. steal
    return ticks[7], sum(ticks)


def steal_share(before: tuple[int, int], after: tuple[int, int]) -> str:
    """The share of CPU time the hypervisor gave to other guests between two ``cpu_ticks()``: a virtual machine's
    timings scatter with it (its host's other load), which the load average does not show."""
    total = after[1] - before[1]
    return f"host steal {(after[0] - before[0]) / total:.1%}" if total > 0 else "host steal unknown"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100, help="consecutive planner steps (first one excluded)")
    parser.add_argument("--scenario", choices=("left_turn", "stopped_car"), default="left_turn")
    parser.add_argument("--variant", nargs="*", choices=tuple(VARIANTS), default=["exact", "primal-warm-only"],
                        help="solver options replayed after the default planner")
    parser.add_argument("--codegen", action="store_true", help="also time the generated-C solver (gcc, cached)")
    parser.add_argument("--json", type=Path, help="append the results as JSON lines to this file")
    args = parser.parse_args()
    variants = args.variant + (["codegen"] if args.codegen and "codegen" not in args.variant else [])
    print(machine())
    if args.scenario == "left_turn":
        reference = left_turn_reference()
    else:
        reference = ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))
    config = TIMED_CONFIG
    inputs, plans = drive(MPCCPlanner(config, context(reference)), args.steps + 1, args.scenario)
    ego_path = np.array([ego for ego, _ in inputs])
    print(f"{args.scenario}: ego from {ego_path[0, :2].round(1)} to {ego_path[-1, :2].round(1)}, "
          f"speed {ego_path[:, 4].min():.1f}..{ego_path[:, 4].max():.1f} m/s, N={config.N}, "
          f"{config.max_agents * config.max_modes} slots, {len(config.ego_circles)} ego circles")
    med, p99 = summary("default", plans)

    def record(name: str, timed: list) -> None:
        write_result(args.json, "mpcc_solve_time", scenario=args.scenario, variant=name, machine=machine(),
                     plan_cpu_ms=quantiles([1e3 * p.meta["cpu_s"] for p in timed[1:]]))

    record("default", plans)
    for name in variants:
        start = time.perf_counter()
        solver = SolverOptions.model_validate({**config.solver.model_dump(), **VARIANTS[name]})
        planner = MPCCPlanner(config.model_copy(update={"solver": solver}), context(reference))
        built = time.perf_counter() - start
        other = replay(planner, inputs)
        other_med, other_p99 = summary(name, other)
        record(name, other)
        gaps = np.array([float(np.abs(a.states - b.states).max()) for a, b in zip(plans, other)])
        print(f"    build {built:.1f} s, plan() CPU ratio to default: median {other_med / med:.3f}x, "
              f"p99 {other_p99 / p99:.3f}x; plan difference median {np.median(gaps):.1e}, max {gaps.max():.1e}")


if __name__ == "__main__":
    main()

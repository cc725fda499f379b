"""Whole closed-loop episodes against the clock: simulated seconds per wall second (the real-time factor) of the
shipped CSP + MPCC config with each solver backend, in one process on the same tuning seeds, and where the time
goes (planner = MPCC + safety layer, as the loop waits for it; solver = the MPCC's solver calls within it, Python
wrapper included), with the median / p95 over the steps of the planner's and of the solver's time (ms; steps
without a solve, while the safety layer holds, are left out of the solver's). The warm-up episode also loads (or,
the first time, compiles) the numba kernels. Each line ends with the hypervisor's steal share over its episodes:
on a virtual machine the same code scatters by up to 1.5x between runs minutes apart, with the host's other load.
One process, one thread: the CPU-time factor is the real-time factor per core. ``--config`` picks the shipped
config (``configs/simulate_trtp.yaml``: the learned TRTP predictor); ``--json PATH`` appends the results for
``benchmarks/summary.py``.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/closed_loop_speed.py [--episodes 5] [--backend ipopt acados]
        [--config configs/simulate_trtp.yaml] [--json build/bench.jsonl]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from breakdown import write_result
from mpcc_solve_time import cpu_ticks, machine, steal_share

from riskplan.config import load_config
from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig

CONFIG = Path(__file__).resolve().parents[1] / "configs" / "simulate_csp.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=5, help="episodes per scenario and backend (seeds 1000+)")
    parser.add_argument("--backend", nargs="+", choices=("ipopt", "acados"), default=["ipopt", "acados"])
    parser.add_argument("--scenario", nargs="+", default=["left_turn", "merge"])
    parser.add_argument("--config", type=Path, default=CONFIG, help="SimulationConfig YAML (default: CSP + MPCC)")
    parser.add_argument("--json", type=Path, help="append the results as JSON lines to this file")
    args = parser.parse_args()
    print(machine())
    print(f"config: {args.config}")
    for scenario in args.scenario:
        for backend in args.backend:
            config = load_config(SimulationConfig, args.config, {"scenario": scenario,
                                                             "planner": {"solver": {"backend": backend}}})
            loop = ClosedLoop(config)
            loop.run(1999)  # warm-up: solver build or compile, map pieces
            simulated = wall = cpu = 0.0
            planner_ms, solver_ms = [], []
            ticks = cpu_ticks()
            for seed in range(1000, 1000 + args.episodes):
                start, start_cpu = time.perf_counter(), time.process_time()
                record = loop.run(seed)
                wall += time.perf_counter() - start
                cpu += time.process_time() - start_cpu
                simulated += record.t_end
                planner_ms += [1e3 * s.planner_time_s for s in record.steps]
                solver_ms += [1e3 * s.solve_time_s for s in record.steps]  # nan: steps without a solve
            planner_ms, solver_ms = np.array(planner_ms), np.array(solver_ms, dtype=float)
            solver_ms = solver_ms[np.isfinite(solver_ms)]
            q = lambda ms: f"{np.median(ms):.2f}/{np.percentile(ms, 95):.2f} ms"  # noqa: E731
            print(f"{scenario:10s} {backend:7s} {args.episodes} episodes, {simulated:6.1f} s simulated: "
                  f"{simulated / wall:5.1f}x real time (wall), {simulated / cpu:5.1f}x (CPU); planner "
                  f"{planner_ms.sum() / 1e3 / wall:.0%} of the wall time, its solver "
                  f"{solver_ms.sum() / 1e3 / wall:.0%}; "
                  f"per step p50/p95: planner {q(planner_ms)}, solver {q(solver_ms)} ({len(solver_ms)} solves); "
                  f"{steal_share(ticks, cpu_ticks())}")
            write_result(args.json, "closed_loop_speed", config=args.config.name, predictor=config.predictor.name,
                         scenario=scenario, backend=backend, episodes=args.episodes, simulated_s=simulated,
                         real_time_factor_wall=simulated / wall, real_time_factor_cpu=simulated / cpu,
                         machine=machine())


if __name__ == "__main__":
    main()

"""Whole closed-loop episodes against the clock: simulated seconds per wall second (the real-time factor) of the
shipped CSP + MPCC config with each solver backend, in one process on the same tuning seeds, and where the time
goes (planner = MPCC + safety layer, as the loop waits for it; solver = the MPCC's solver calls within it, Python
wrapper included). The warm-up episode also loads (or, the first time, compiles) the numba kernels.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/closed_loop_speed.py [--episodes 5] [--backend ipopt acados]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from mpcc_solve_time import machine

from riskplan.config import load_config
from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig

CONFIG = Path(__file__).resolve().parents[1] / "configs" / "simulate_csp.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=5, help="episodes per scenario and backend (seeds 1000+)")
    parser.add_argument("--backend", nargs="+", choices=("ipopt", "acados"), default=["ipopt", "acados"])
    parser.add_argument("--scenario", nargs="+", default=["left_turn", "merge"])
    args = parser.parse_args()
    print(machine())
    for scenario in args.scenario:
        for backend in args.backend:
            config = load_config(SimulationConfig, CONFIG, {"scenario": scenario,
                                                             "planner": {"solver": {"backend": backend}}})
            loop = ClosedLoop(config)
            loop.run(1999)  # warm-up: solver build or compile, map pieces
            simulated = wall = cpu = planner = solver = 0.0
            for seed in range(1000, 1000 + args.episodes):
                start, start_cpu = time.perf_counter(), time.process_time()
                record = loop.run(seed)
                wall += time.perf_counter() - start
                cpu += time.process_time() - start_cpu
                simulated += record.t_end
                planner += sum(s.planner_time_s for s in record.steps)
                solver += float(np.nansum([s.solve_time_s for s in record.steps]))  # nan: steps without a solve
            print(f"{scenario:10s} {backend:7s} {args.episodes} episodes, {simulated:6.1f} s simulated: "
                  f"{simulated / wall:5.1f}x real time (wall), {simulated / cpu:5.1f}x (CPU); planner "
                  f"{planner / wall:.0%} of the wall time, its solver {solver / wall:.0%}")


if __name__ == "__main__":
    main()

"""What the safety layer adds per planner step: closed-loop SUMO episodes (tuning seeds) with a shipped config (CSP +
MPCC unless ``--config``), the inner MPCC timed separately from the whole step (layer = step - MPCC call).

Prints the machine and, over all steps, median / p95 / p99 of: the solver call (acados or IPOPT), the MPCC ``plan``
call (risk parameters + solve), the safety layer's own work (predicted boxes, plan check, fallback rollouts), the
whole step; and how many steps the layer replaced.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/safety_layer_cost.py [--scenario left_turn] [--seeds 1000 1001 ...]
        [--config configs/simulate_trtp.yaml] [--safety "{p_min: 0.1}"]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from collections import Counter

import numpy as np
import yaml

import riskplan.experiments.closed_loop as closed_loop
from riskplan.config import load_config
from riskplan.experiments.config import SimulationConfig


class TimedPlanner:
    """Wraps a planner and records the wall time of every ``plan`` call."""

    def __init__(self, planner):
        self.planner, self.times = planner, []

    def __getattr__(self, name):
        return getattr(self.planner, name)

    def plan(self, *args, **kwargs):
        start = time.perf_counter()
        out = self.planner.plan(*args, **kwargs)
        self.times.append(time.perf_counter() - start)
        return out


def stats(values) -> str:
    v = 1000 * np.asarray(values)
    return f"{np.median(v):7.2f} / {np.percentile(v, 95):7.2f} / {np.percentile(v, 99):7.2f} ms"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="left_turn")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1000, 1001, 1002, 1003, 1004])
    parser.add_argument("--config", default="configs/simulate_csp.yaml", help="SimulationConfig YAML")
    parser.add_argument("--safety", default="{}", help="YAML mapping merged over the config's safety block")
    args = parser.parse_args()
    timed: list[TimedPlanner] = []
    make = closed_loop.make_planner

    def make_timed(config, context):
        timed.append(TimedPlanner(make(config, context)))
        return timed[-1]

    closed_loop.make_planner = make_timed
    overrides = {"scenario": args.scenario, "safety": yaml.safe_load(args.safety)}
    config = load_config(SimulationConfig, args.config, overrides)
    loop = closed_loop.ClosedLoop(config)
    steps = []
    for seed in args.seeds:
        steps += loop.run(seed).steps
    inner = [t for planner in timed for t in planner.times]
    called = [s for s in steps if np.isfinite(s.solve_time_s)]
    print(f"machine: {platform.platform()}, {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}")
    print(f"{args.config}, safety {args.safety}")
    print(f"{args.scenario}, seeds {args.seeds}: {len(steps)} steps, statuses {dict(Counter(s.status for s in steps))}")
    print(f"steps that consulted the MPCC: {len(called)} ({len(steps) - len(called)} yielding steps skipped it)")
    print(f"{'':32s} median  /   p95   /   p99")
    print(f"{'solver call':32s}{stats([s.solve_time_s for s in called])}")
    print(f"{'MPCC plan call':32s}{stats(inner)}")
    layer = [s.planner_time_s - t for s, t in zip(called, inner)]
    print(f"{'safety layer (steps with MPCC)':32s}{stats(layer)}")
    print(f"{'safety layer (skipping MPCC)':32s}{stats([s.planner_time_s for s in steps if not np.isfinite(s.solve_time_s)] or [0.0])}")
    print(f"{'whole step':32s}{stats([s.planner_time_s for s in steps])}")


if __name__ == "__main__":
    main()

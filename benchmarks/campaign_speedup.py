"""Wall time of one campaign with 1 worker and with 2 (the speed-up target, >= 1.8x on 2 cores): the same
methods, scenarios and tuning seeds, each into a fresh folder, back to back in one command, after a warm-up run
that compiles the solvers and numba kernels. Run it on an otherwise idle machine: the ratio is only meaningful
when both runs have the cores to themselves (the load average is printed before and after). Each wall time is split
into the episodes (the workers' start and set-up included) and the serial tail in this process (free-flow runs
and the report), so the speed-up of the parallel part is printed beside the whole's. First it prints the machine's own
ceiling: the speed-up of the same numbers of processes running a fixed pure-Python loop (no I/O, no shared state).
With ``--ray`` every run with more than one worker is repeated on a local Ray instance (``ray_address="local"``)
beside the default local worker processes.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/campaign_speedup.py [--episodes 20] [--workers 1 2] [--ray]
"""

from __future__ import annotations

import argparse
import multiprocessing
import tempfile
import time
from pathlib import Path

import yaml

from mpcc_solve_time import machine

import riskplan.experiments.campaign as campaign_module
from riskplan.experiments.campaign import run_campaign
from riskplan.parallel import ParallelConfig
from riskplan.viz import campaign_figures

CONFIGS = Path(__file__).resolve().parents[1] / "configs"


def campaign_file(folder: Path, episodes: int, methods: list[str], scenarios: list[str]) -> Path:
    """A campaign YAML over tuning seeds 1000+ with the shipped MPCC configs of ``methods`` (trtp, csp)."""
    spec = {"name": "speedup", "scenarios": scenarios, "seed": 1000, "episodes": episodes,
            "reference": f"{methods[0].upper()} + MPCC",
            "methods": [{"label": f"{m.upper()} + MPCC", "config": str(CONFIGS / f"simulate_{m}.yaml")}
                        for m in methods]}
    path = folder / "campaign.yaml"
    path.write_text(yaml.safe_dump(spec))
    return path


def _spin(_: int) -> float:
    """A fixed CPU-bound loop; returns its own wall time (s)."""
    start, total = time.perf_counter(), 0
    for i in range(30_000_000):
        total += i & 7
    return time.perf_counter() - start


def machine_ceiling(workers: list[int]) -> dict[int, float]:
    """Speed-up of ``n`` processes each running ``_spin`` over one, per ``n`` in ``workers`` (throughput ratio)."""
    walls = {}
    for n in workers:
        start = time.perf_counter()
        with multiprocessing.Pool(n) as pool:
            pool.map(_spin, range(2 * n))
        walls[n] = (time.perf_counter() - start) / (2 * n)  # seconds per loop
    return {n: walls[workers[0]] / wall for n, wall in walls.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=20, help="episodes per scenario and method")
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--methods", nargs="+", choices=("trtp", "csp"), default=["trtp", "csp"])
    parser.add_argument("--scenario", nargs="+", default=["left_turn", "merge"])
    parser.add_argument("--ray", action="store_true", help="also run each multi-worker campaign on a local Ray")
    args = parser.parse_args()
    settings = {f"{n} worker(s)": ParallelConfig(workers=n) for n in args.workers}
    if args.ray:
        settings |= {f"{n} Ray worker(s)": ParallelConfig(workers=n, ray_address="local")
                     for n in args.workers if n > 1}
    print(machine())
    for n, ratio in machine_ceiling(args.workers).items():
        print(f"machine ceiling: {n} processes of a pure-Python loop: {ratio:.2f}x the loops per second of "
              f"{args.workers[0]}")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        path = campaign_file(folder, args.episodes, args.methods, args.scenario)
        run_campaign(path, folder / "warmup", campaign_figures, show_progress=False, episodes=1)  # solver builds, kernels, maps
        walls, parallel_parts = {}, {}
        for name, parallel in settings.items():
            tail_start = []
            free_flow_time = campaign_module.free_flow_time

            def timed_free_flow(*a, **k):  # the first call ends the parallel part
                tail_start.append(tail_start[0] if tail_start else time.perf_counter())
                return free_flow_time(*a, **k)

            campaign_module.free_flow_time = timed_free_flow
            start = time.perf_counter()
            run_campaign(path, folder / name.replace(" ", "_"), campaign_figures, parallel, show_progress=False)
            walls[name] = time.perf_counter() - start
            campaign_module.free_flow_time = free_flow_time
            parallel_parts[name] = tail_start[0] - start
            episodes = args.episodes * len(args.methods) * len(args.scenario)
            print(f"{name}: {episodes} episodes in {parallel_parts[name]:.1f} s, then free-flow runs "
                  f"and the report in {walls[name] - parallel_parts[name]:.1f} s: {walls[name]:.1f} s in all")
        first = next(iter(settings))
        for name in walls:
            print(f"speed-up of {name} over {first}: episodes {parallel_parts[first] / parallel_parts[name]:.2f}x, "
                  f"whole campaign {walls[first] / walls[name]:.2f}x")
    print(machine())


if __name__ == "__main__":
    main()

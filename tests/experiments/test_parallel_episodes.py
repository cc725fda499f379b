"""Episodes run on 2 local worker processes or a local Ray instance give exactly the serial run's results, seed by
seed."""

from __future__ import annotations

import json

import pytest

from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.experiment import run_experiment
from riskplan.parallel import ParallelConfig


def _episodes(out) -> dict[int, dict]:
    """Episode rows by seed without the compute timings (they differ between processes; nothing else may)."""
    rows = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    # Wall-clock times and the worker's process id / memory differ between runs by nature.
    wall_clock = lambda key: ("time" in key and key not in ("time_s", "time_to_goal_s")) or key.startswith("worker_")  # noqa: E731
    return {row["seed"]: {k: v for k, v in row.items() if not wall_clock(k)} for row in rows}


@pytest.mark.slow
@pytest.mark.parametrize("ray_address", [None, "local"], ids=["processes", "ray"])
def test_parallel_episodes_equal_serial_episodes(tmp_path, ray_address):
    if ray_address:
        pytest.importorskip("ray")
    config = SimulationConfig(scenario="left_turn", episodes=3, seed=4, time_limit_s=1.5)
    serial = run_experiment(config, tmp_path / "serial", show_progress=False)
    parallel = ParallelConfig(workers=2, ray_address=ray_address)
    run = run_experiment(config, tmp_path / "parallel", show_progress=False, parallel=parallel)
    a, b = _episodes(tmp_path / "serial"), _episodes(tmp_path / "parallel")
    assert sorted(a) == sorted(b) == [4, 5, 6]
    assert "time_s" in a[4] and "solve_times_s" not in a[4]
    assert a == b
    assert (serial.episodes, serial.successes, serial.collisions) == (run.episodes, run.successes, run.collisions)

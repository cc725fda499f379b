"""A SUMO dataset built on 2 local worker processes equals the serial build of the same seed; a worker that dies has
its job run again, in worker processes and on Ray."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from riskplan.data.cache import load_samples, read_manifest
from riskplan.cli.data import data_app
from riskplan.parallel import ParallelConfig, run_jobs

TINY = """
samples: {stride: 2.0}
traffic: {warmup_s: 10, slice_s: 14, slices: 1, depart_rate_per_km: 0.6}
networks:
  - {name: g-train, kind: grid, size: 2, length: 70}
  - {name: s-train, kind: spider, size: 3, circles: 1, length: 60}
  - {name: g-test, kind: grid, size: 2, length: 60, junction_type: right_before_left}
val_networks: []
test_networks: [g-test]
"""


def test_serial_run_jobs_keeps_order_and_results():
    assert list(run_jobs(lambda x: x * x, [3, 1, 2])) == [(3, 9), (1, 1), (2, 4)]


@pytest.mark.slow
def test_ray_build_equals_serial_build(tmp_path):
    pytest.importorskip("ray")
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(TINY)
    caches = {}
    for workers in (1, 2):
        out = tmp_path / f"cache{workers}"
        args = ["build", "--source", "sumo", "--out", str(out), "--config", str(cfg), "--seed", "5", "--quiet",
                "--workers", str(workers)]  # fmt: skip
        res = CliRunner().invoke(data_app, args)
        assert res.exit_code == 0, f"{res.output}\n{res.exception}"
        caches[workers] = out
    serial, ray_built = (read_manifest(caches[w]) for w in (1, 2))
    assert ray_built["status"] == "complete" and ray_built["splits"] == serial["splits"]
    for split in serial["splits"]:
        a, b = (sorted(load_samples(caches[w], split), key=lambda s: (s.scene_id, s.agent_id, s.t0)) for w in (1, 2))
        assert len(a) == len(b) > 0
        for x, y in zip(a, b):
            assert (x.scene_id, x.agent_id) == (y.scene_id, y.agent_id)
            np.testing.assert_array_equal(x.history, y.history)
            np.testing.assert_array_equal(x.future, y.future)


def test_parallel_config_rejects_zero_workers():
    with pytest.raises(ValueError):
        ParallelConfig(workers=0)


@pytest.mark.slow
@pytest.mark.parametrize("ray_address", [None, "local"], ids=["processes", "ray"])
def test_a_job_whose_worker_dies_runs_again_on_another(tmp_path, ray_address):
    if ray_address:
        pytest.importorskip("ray")

    def dies_once(value: int) -> int:  # defined here so that it is shipped to the workers by value
        """Kills its own worker the first time it sees 3 (a marker file remembers), then squares its input."""
        import os

        marker = tmp_path / "died"
        if value == 3 and not marker.exists():
            marker.touch()
            os._exit(1)  # the worker dies mid-job, as one killed by the system would
        return value * value

    parallel = ParallelConfig(workers=2, ray_address=ray_address)
    assert dict(run_jobs(dies_once, list(range(5)), parallel)) == {i: i * i for i in range(5)}
    assert (tmp_path / "died").exists()  # it did die once


def test_a_job_that_kills_every_worker_stops_the_run_with_an_error():
    def always_dies(value: int) -> int:
        import os

        os._exit(1)

    with pytest.raises(RuntimeError, match="died 3 times in a row"):
        list(run_jobs(always_dies, [1, 2], ParallelConfig(workers=2)))


def test_a_job_that_raises_in_a_worker_raises_in_the_caller_unretried(tmp_path):
    log = tmp_path / "calls"

    def fails_on_two(value: int) -> int:
        with log.open("a") as f:
            f.write(f"{value}\n")
        if value == 2:
            raise ValueError(f"bad value {value}")
        return value

    with pytest.raises(ValueError, match="bad value 2"):
        list(run_jobs(fails_on_two, [2], ParallelConfig(workers=2)))
    assert log.read_text().split() == ["2"]  # run once: an error is the job's, not the worker's


def test_a_caller_that_stops_early_leaves_no_worker_running():
    """Ctrl-C or an error in the caller closes the generator: the workers are stopped, not left to run the queue."""
    import multiprocessing
    import time

    def slow(value: int) -> int:
        time.sleep(0.5 if value == 0 else 30)
        return value

    jobs = run_jobs(slow, list(range(6)), ParallelConfig(workers=2))
    start = time.perf_counter()
    assert next(jobs) == (0, 0)
    jobs.close()
    assert time.perf_counter() - start < 20  # not waiting for the 30 s jobs
    assert multiprocessing.active_children() == []

"""Run independent jobs in this process, in local worker processes or on a Ray cluster, yielding each result as
soon as it is done.

Callers write every result as it arrives, so a crashed run keeps what finished and a rerun skips it; a job whose
worker dies is run again on another (Ray: up to ``WORKER_DEATH_RETRIES`` times per job; local processes: the pool is
restarted with the unfinished jobs, up to ``WORKER_DEATH_RETRIES`` times without a job finishing in between). Jobs
here are coarse (a SUMO run, a scene file, an episode), so one job per task and no batching.

Local workers are plain processes (``concurrent.futures``, spawned), so parallel runs on one machine need nothing
beyond the base install and start in a fraction of a second; Ray is used for a cluster (``ray_address``), or with
``ray_address="local"`` to try a Ray run on one machine (``benchmarks/campaign_speedup.py --ray`` times both).
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import socket
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from typing import TypeVar

import cloudpickle
from pydantic import Field

from riskplan.config import StrictModel
from riskplan.errors import UserError

WORKER_DEATH_RETRIES = 2
PR_SET_PDEATHSIG = 1  # prctl(2): the signal a process gets when its parent dies
Item = TypeVar("Item")
Result = TypeVar("Result")


class ParallelConfig(StrictModel):
    """Where jobs run: with no address, this process (``workers == 1``) or ``workers`` local processes; with an
    address, Ray."""

    workers: int = Field(1, ge=1, description="parallel jobs in local worker processes (1: run here)")
    ray_address: str | None = Field(None, description="run on this Ray cluster ('auto' or host:port) instead, or "
                                    "'local' to start a Ray instance here with `workers` CPUs")

    @property
    def uses_ray(self) -> bool:
        return self.ray_address is not None


def check_reachable(address: str, timeout_s: float = 3.0) -> None:
    """A ``host:port`` (or ``ray://host:port``) address must accept a TCP connection: Ray itself retries an
    unreachable one for minutes. ``auto`` and addresses without a port are left to Ray."""
    target = address.split("://", 1)[-1]
    host, _, port = target.rpartition(":")
    if not host or not port.isdigit():
        return
    try:
        socket.create_connection((host, int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise UserError(f"Ray cluster at {address} is not reachable ({exc.strerror or exc}): start it with `ray start "
                        "--head` or fix --ray-address") from None


@contextmanager
def ray_session(config: ParallelConfig) -> Iterator[None]:
    """Connect to (or start) Ray when ``config`` asks for it, before anything is written, so that an unreachable
    ``--ray-address`` is one clear error; shut down what was started here on exit."""
    if not config.uses_ray:
        yield
        return
    ray = _ray()
    started_here = not ray.is_initialized()
    if started_here:
        if config.ray_address is not None:
            check_reachable(config.ray_address)
        try:
            if config.ray_address == "local":
                ray.init(num_cpus=config.workers, include_dashboard=False, log_to_driver=False)
            else:
                ray.init(address=config.ray_address, log_to_driver=False)
        except Exception as exc:  # Ray raises ConnectionError, RuntimeError, ValueError, ... for a bad address
            message = str(exc).strip().splitlines()[0] if str(exc).strip() else exc.__class__.__name__
            raise UserError(f"could not start or reach Ray ({config.ray_address or 'local'}): {message}") from None
    try:
        yield
    finally:
        if started_here:
            ray.shutdown()


def run_jobs(
    fn: Callable[[Item], Result], items: Sequence[Item], config: ParallelConfig = ParallelConfig()
) -> Iterator[tuple[Item, Result]]:
    """``(item, fn(item))`` for every item: in order here, in completion order in worker processes or on Ray.

    ``fn`` may be a closure or a lambda: it is sent to the workers by value (cloudpickle), once per worker. Worker
    processes are spawned, so a script that calls this with ``workers > 1`` needs the ``if __name__ == "__main__":``
    guard."""
    if not items:
        return
    if config.uses_ray:
        yield from _run_on_ray(fn, items, config)
    elif config.workers > 1:
        yield from _run_in_processes(fn, items, config.workers)
    else:
        for item in items:
            yield item, fn(item)


def _run_on_ray(fn: Callable[[Item], Result], items: Sequence[Item], config: ParallelConfig
                ) -> Iterator[tuple[Item, Result]]:
    with ray_session(config):
        ray = _ray()
        # A worker that dies (killed, out of memory) has its job run again on another: jobs are seeded, so the rerun
        # gives the same result. A job that raises is not retried: its error is the caller's to report.
        remote = ray.remote(num_cpus=1, max_retries=WORKER_DEATH_RETRIES, retry_exceptions=False)(fn)
        pending = {remote.remote(item): item for item in items}
        while pending:
            (done,), _ = ray.wait(list(pending), num_returns=1)
            yield pending.pop(done), ray.get(done)


def _run_in_processes(fn: Callable[[Item], Result], items: Sequence[Item], workers: int
                      ) -> Iterator[tuple[Item, Result]]:
    """Jobs on ``workers`` spawned processes that keep their state (loaded models, compiled solvers) between jobs.
    A dead worker breaks the whole pool: a new one takes the unfinished jobs (seeded, so the reruns give the same
    results); a job that raises is not retried, its error is the caller's."""
    payload = cloudpickle.dumps(fn)
    todo = dict(enumerate(items))
    deaths = 0  # pool breaks since a job last finished
    while todo:
        pool = ProcessPoolExecutor(min(workers, len(todo)), mp_context=multiprocessing.get_context("spawn"),
                                   initializer=_set_up_worker, initargs=(payload,))
        try:
            futures = {pool.submit(_call_worker_fn, cloudpickle.dumps(todo[index])): index for index in todo}
            for future in as_completed(futures):
                result = cloudpickle.loads(future.result())
                deaths = 0
                yield todo.pop(futures[future]), result
        except BrokenProcessPool:  # the pool is gone; the next one takes the unfinished jobs
            deaths += 1
            if deaths > WORKER_DEATH_RETRIES:
                raise RuntimeError(f"a worker process died {deaths} times in a row without finishing a job "
                                   "(out of memory? see the system log)") from None
        except BaseException:  # Ctrl-C, a job's error or a caller that stopped early: running jobs are abandoned
            for process in list(pool._processes.values()):  # no public way before Python 3.14's kill_workers
                process.terminate()
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


_worker_fn: Callable | None = None  # the job function inside a worker process, set once by ``_set_up_worker``


def _set_up_worker(payload: bytes) -> None:
    global _worker_fn
    if sys.platform == "linux":  # a worker dies with the parent (kill -9 included) instead of idling on as an orphan
        ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the whole group: the parent stops the workers
    os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core per worker (torch reads it when first imported), as Ray
    _worker_fn = cloudpickle.loads(payload)


def _call_worker_fn(item: bytes) -> bytes:
    """Items and results travel cloudpickled both ways, as on Ray (a job may hold a closure)."""
    return cloudpickle.dumps(_worker_fn(cloudpickle.loads(item)))


def _ray():
    try:
        import ray
    except ImportError:
        raise UserError("parallel runs need Ray: pip install 'riskplan[cluster]' (or run with --workers 1)") from None
    return ray

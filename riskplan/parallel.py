"""Run independent jobs in this process or on a Ray cluster, yielding each result as soon as it is done.

Callers write every result as it arrives, so a crashed run keeps what finished and a rerun skips it; on Ray a job
whose worker dies is run again on another (up to ``WORKER_DEATH_RETRIES`` times). One job per
Ray task: jobs here are coarse (a SUMO run, a scene file, an episode), so task overhead does not matter.
"""

from __future__ import annotations

import socket
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import TypeVar

from pydantic import Field

from riskplan.config import StrictModel
from riskplan.errors import UserError

WORKER_DEATH_RETRIES = 2
Item = TypeVar("Item")
Result = TypeVar("Result")


class ParallelConfig(StrictModel):
    """Where jobs run: ``workers == 1`` and no address is this process; otherwise Ray."""

    workers: int = Field(1, ge=1, description="parallel jobs on a local Ray instance (1: run here, no Ray)")
    ray_address: str | None = Field(None, description="join this Ray cluster ('auto' or host:port) instead")

    @property
    def uses_ray(self) -> bool:
        return self.workers > 1 or self.ray_address is not None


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
            if config.ray_address is None:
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
    """``(item, fn(item))`` for every item: in order here, in completion order on Ray."""
    if not config.uses_ray or not items:
        for item in items:
            yield item, fn(item)
        return
    with ray_session(config):
        ray = _ray()
        # A worker that dies (killed, out of memory) has its job run again on another: jobs are seeded, so the rerun
        # gives the same result. A job that raises is not retried: its error is the caller's to report.
        remote = ray.remote(num_cpus=1, max_retries=WORKER_DEATH_RETRIES, retry_exceptions=False)(fn)
        pending = {remote.remote(item): item for item in items}
        while pending:
            (done,), _ = ray.wait(list(pending), num_returns=1)
            yield pending.pop(done), ray.get(done)


def _ray():
    try:
        import ray
    except ImportError:
        raise UserError("parallel runs need Ray: pip install 'riskplan[cluster]' (or run with --workers 1)") from None
    return ray

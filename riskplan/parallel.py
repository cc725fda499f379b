"""Run independent jobs in this process or on a Ray cluster, yielding each result as soon as it is done.

Callers write every result as it arrives, so a crashed run keeps what finished and a rerun skips it. One job per
Ray task: jobs here are coarse (a SUMO run, a scene file, an episode), so task overhead does not matter.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from typing import TypeVar

from pydantic import Field

from riskplan.config import StrictModel
from riskplan.errors import UserError

Item = TypeVar("Item")
Result = TypeVar("Result")


class ParallelConfig(StrictModel):
    """Where jobs run: ``workers == 1`` and no address is this process; otherwise Ray."""

    workers: int = Field(1, ge=1, description="parallel jobs on a local Ray instance (1: run here, no Ray)")
    ray_address: str | None = Field(None, description="join this Ray cluster ('auto' or host:port) instead")

    @property
    def uses_ray(self) -> bool:
        return self.workers > 1 or self.ray_address is not None


def run_jobs(
    fn: Callable[[Item], Result], items: Sequence[Item], config: ParallelConfig = ParallelConfig()
) -> Iterator[tuple[Item, Result]]:
    """``(item, fn(item))`` for every item: in order here, in completion order on Ray."""
    if not config.uses_ray or not items:
        for item in items:
            yield item, fn(item)
        return
    ray = _ray()
    started_here = not ray.is_initialized()
    if started_here:
        if config.ray_address is None:
            ray.init(num_cpus=config.workers, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(address=config.ray_address, log_to_driver=False)
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(fn)
        pending = {remote.remote(item): item for item in items}
        while pending:
            (done,), _ = ray.wait(list(pending), num_returns=1)
            yield pending.pop(done), ray.get(done)
    finally:
        if started_here:
            ray.shutdown()


def _ray():
    try:
        import ray
    except ImportError:
        raise UserError("parallel runs need Ray: pip install 'riskplan[cluster]' (or run with --workers 1)") from None
    return ray

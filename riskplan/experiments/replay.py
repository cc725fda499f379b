"""One episode of a run again: re-simulate its seed with details kept (the loop is deterministic) and check the
outcome against the stored one; the record then goes to ``riskplan.viz`` to be drawn."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from riskplan.errors import UserError
from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.metrics import EpisodeMetrics
from riskplan.experiments.predictors import method_label
from riskplan.experiments.records import EpisodeRecord
from riskplan.experiments.results import RunFolder


@dataclass
class Replay:
    """The re-simulated episode, the run's config and method label, and whether the episode reproduced the stored
    one (None: nothing stored)."""

    record: EpisodeRecord
    config: SimulationConfig
    method: str
    reproduced: bool | None


def matches(stored: EpisodeMetrics, record: EpisodeRecord) -> bool:
    """Same outcome, same end time and same number of steps as the stored episode."""
    return stored.outcome == record.outcome and stored.steps == len(record.steps) and math.isclose(
        stored.time_s, record.t_end, abs_tol=1e-9
    )


def pictures_folder(run: str | Path, episode: int) -> Path:
    """Where the pictures of episode ``episode`` of the run in ``run`` go by default."""
    return RunFolder(run).path / "render" / f"episode_{episode:03d}"


def replay_episode(run: str | Path, episode: int) -> Replay:
    """Re-simulate episode ``episode`` (seed = run seed + episode) of the run in ``run``."""
    folder = RunFolder(run)
    config = folder.read_config()
    if not 0 <= episode < config.episodes:
        raise UserError(f"episode {episode} is not in run {folder.path} (it has episodes 0..{config.episodes - 1})")
    seed = config.seed + episode
    stored = {e.seed: e for e in folder.episodes()}.get(seed)  # an unreadable episode line fails before simulating
    record = ClosedLoop(config).run(seed, keep_details=True)
    return Replay(record, config, method_label(config), None if stored is None else matches(stored, record))

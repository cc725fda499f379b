"""Pictures of one episode of a run: re-simulate its seed with details kept (the loop is deterministic), check
the outcome against the stored one, and write the key-frame strip and the animation."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from riskplan.errors import UserError
from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import RenderConfig
from riskplan.experiments.metrics import EpisodeMetrics
from riskplan.experiments.predictors import method_label
from riskplan.experiments.records import EpisodeRecord
from riskplan.experiments.results import RunFolder
from riskplan.io import check_output_folder


@dataclass
class RenderResult:
    """The files written and whether the re-simulation reproduced the stored episode (None: nothing stored)."""

    key_frames: Path
    animation: Path
    record: EpisodeRecord
    reproduced: bool | None


def matches(stored: EpisodeMetrics, record: EpisodeRecord) -> bool:
    """Same outcome, same end time and same number of steps as the stored episode."""
    return stored.outcome == record.outcome and stored.steps == len(record.steps) and math.isclose(
        stored.time_s, record.t_end, abs_tol=1e-9
    )


def write_pictures(record: EpisodeRecord, out: Path, render: RenderConfig, method: str) -> tuple[Path, Path]:
    """``out/keyframes.png`` and ``out/episode.gif`` (or .mp4) of a record made with ``keep_details=True``."""
    from riskplan.viz.animation import write_animation
    from riskplan.viz.frames import key_frame_strip

    return key_frame_strip(record, out / "keyframes.png", render, method), write_animation(
        record, out / "episode", render, method
    )


def render_episode(run: str | Path, episode: int, out: str | Path | None = None) -> RenderResult:
    """Draw episode ``episode`` (seed = run seed + episode) of the run in ``run`` into ``out``."""
    folder = RunFolder(run)
    config = folder.read_config()
    if not 0 <= episode < config.episodes:
        raise UserError(f"episode {episode} is not in run {folder.path} (it has episodes 0..{config.episodes - 1})")
    seed = config.seed + episode
    stored = {e.seed: e for e in folder.episodes()}.get(seed)  # an unreadable episode line fails before simulating
    out = Path(out) if out is not None else folder.path / "render" / f"episode_{episode:03d}"
    check_output_folder(out)
    loop = ClosedLoop(config)
    record = loop.run(seed, keep_details=True)
    key_frames, animation = write_pictures(record, out, config.render, method_label(config))
    return RenderResult(key_frames, animation, record, None if stored is None else matches(stored, record))

"""Many seeded episodes into a run folder: episode i uses seed ``seed + i``; each finished episode is appended
at once, and seeds already in the folder are skipped, so an interrupted run continues where it stopped."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.metrics import RunSummary, episode_metrics, summarize
from riskplan.experiments.predictors import method_label
from riskplan.experiments.records import EpisodeRecord
from riskplan.experiments.results import RunFolder


def episode_seeds(config: SimulationConfig) -> list[int]:
    """The traffic seed of every episode of ``config``."""
    return [config.seed + i for i in range(config.episodes)]


def run_experiment(
    config: SimulationConfig,
    out: str | Path,
    show_progress: bool = True,
    detail_seeds: frozenset[int] = frozenset(),
    on_record: Callable[[EpisodeRecord], None] | None = None,
) -> RunSummary:
    """Run the episodes of ``config`` not yet in ``out``, then write and return the summary of all of them.
    Episodes whose seed is in ``detail_seeds`` keep per-step details and are handed to ``on_record`` (pictures)."""
    loop = ClosedLoop(config)  # unknown scenario, broken yaml or missing checkpoint fail before anything is written
    folder = RunFolder(out)
    folder.start(config)
    seeds = episode_seeds(config)
    done = folder.done_seeds()
    todo = [s for s in seeds if s not in done]
    method = method_label(loop.predictor.name)
    columns = [TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[last]}"),
               TimeElapsedColumn(), TimeRemainingColumn()]  # fmt: skip
    with Progress(*columns, disable=not show_progress, transient=False) as progress:
        task = progress.add_task(f"{config.scenario} / {method}", total=len(seeds), completed=len(seeds) - len(todo),
                                 last="")  # fmt: skip
        for seed in todo:
            record = loop.run(seed, keep_details=seed in detail_seeds)
            episode = episode_metrics(record, method)
            folder.append(episode)
            progress.update(task, advance=1, last=f"seed {seed}: {episode.outcome} {episode.time_s:.1f} s")
            if on_record is not None and seed in detail_seeds:
                on_record(record)
    episodes = [e for e in folder.episodes() if e.seed in set(seeds)]
    summary = summarize(episodes)
    folder.write_summary([summary])
    return summary

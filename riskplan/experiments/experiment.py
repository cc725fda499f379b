"""Many seeded episodes into a run folder: episode i uses seed ``seed + i``; each finished episode is appended
at once, and seeds already in the folder are skipped, so an interrupted run continues where it stopped.
Episodes run in this process, in worker processes or on Ray (``riskplan.parallel``); a seed gives the same episode
either way."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from riskplan.experiments.closed_loop import ClosedLoop
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.metrics import EpisodeMetrics, RunSummary, episode_metrics, summarize
from riskplan.experiments.predictors import method_label
from riskplan.experiments.records import EpisodeRecord
from riskplan.experiments.results import RunFolder
from riskplan.io import atomic_write_json, check_output_folder
from riskplan.parallel import ParallelConfig, ray_session, run_jobs

FREE_FLOW_FILE = "free_flow.json"
_LOOPS: dict[str, ClosedLoop] = {}
_COUNT = [0]  # episodes run by this process (memory records are ordered by it; each worker builds a config's NLP once)


def closed_loop_for(config: SimulationConfig) -> ClosedLoop:
    """This process's ``ClosedLoop`` for ``config`` (built on first use)."""
    key = config.model_dump_json()
    if key not in _LOOPS:
        _LOOPS[key] = ClosedLoop(config)
    return _LOOPS[key]


def run_episode(config: SimulationConfig, seed: int) -> EpisodeMetrics:
    """The metrics of episode ``seed`` of ``config`` (what a worker sends back: small, no per-step data)."""
    loop = closed_loop_for(config)
    episode = episode_metrics(loop.run(seed), method_label(config))
    _COUNT[0] += 1
    episode.worker_episodes = _COUNT[0]
    return episode


def free_flow_time(config: SimulationConfig, folder: RunFolder) -> float | None:
    """Seconds to the goal in the same scenario with the same method and no traffic (``free_flow.json`` of the run
    folder; measured once, with the run's seed). None when even that episode fails."""
    path = folder.path / FREE_FLOW_FILE
    if not path.is_file():
        write_free_flow(folder, measure_free_flow(config))
    return json.loads(path.read_text())["time_s"]


def measure_free_flow(config: SimulationConfig) -> dict:
    """``free_flow.json``'s content for ``config`` (a campaign runs it as a job beside the episodes)."""
    record = free_flow_episode(config)
    time_s = record.t_end if record.outcome == "success" else None
    return {"time_s": time_s, "outcome": record.outcome, "seed": config.seed}


def write_free_flow(folder: RunFolder, result: dict) -> None:
    """Store ``measure_free_flow``'s result as the run folder's ``free_flow.json``."""
    atomic_write_json(folder.path / FREE_FLOW_FILE, result, indent=None)


def free_flow_episode(config: SimulationConfig) -> EpisodeRecord:
    """The episode of ``config``'s first seed in its scenario with every traffic group removed."""
    empty = config.model_copy(update={"scenario_overrides": {**config.scenario_overrides, "traffic": []}})
    return ClosedLoop(empty, predictor=closed_loop_for(config).predictor).run(config.seed)


def episode_seeds(config: SimulationConfig) -> list[int]:
    """The traffic seed of every episode of ``config``."""
    return [config.seed + i for i in range(config.episodes)]


def run_experiment(
    config: SimulationConfig,
    out: str | Path,
    show_progress: bool = True,
    detail_seeds: frozenset[int] = frozenset(),
    on_record: Callable[[EpisodeRecord], None] | None = None,
    parallel: ParallelConfig = ParallelConfig(),
    repair: bool = False,
) -> RunSummary:
    """Run the episodes of ``config`` not yet in ``out``, then write and return the summary of all of them.
    Episodes whose seed is in ``detail_seeds`` run here, keep per-step details and are handed to ``on_record``
    (pictures); the others run here, in worker processes or on Ray as ``parallel`` says. ``repair``: unreadable
    lines of the folder's ``episodes.jsonl`` move to ``episodes.jsonl.bad`` and their seeds run again."""
    check_output_folder(out)
    loop = closed_loop_for(config)  # unknown scenario, broken yaml or missing checkpoint fail before anything is written
    folder = RunFolder(out)
    folder.check(config, repair)  # another run in the folder, or an unreadable episode line, too
    with ray_session(parallel):  # an unreachable Ray cluster fails before anything is written too
        created = folder.start(config, repair)
        try:
            return _run(config, folder, loop, show_progress, detail_seeds, on_record, parallel)
        except BaseException:
            if created:
                folder.discard()  # stopped before its first episode: leave no run folder behind
            raise


def _run(config: SimulationConfig, folder: RunFolder, loop: ClosedLoop, show_progress: bool,
         detail_seeds: frozenset[int], on_record: Callable[[EpisodeRecord], None] | None,
         parallel: ParallelConfig) -> RunSummary:
    seeds = episode_seeds(config)
    done = folder.done_seeds()
    todo = [s for s in seeds if s not in done]
    method = method_label(config)
    columns = [TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[last]}"),
               TimeElapsedColumn(), TimeRemainingColumn()]  # fmt: skip
    with Progress(*columns, disable=not show_progress, transient=False) as progress:
        task = progress.add_task(f"{config.scenario} / {method}", total=len(seeds), completed=len(seeds) - len(todo),
                                 last="")  # fmt: skip

        def finished(seed: int, episode: EpisodeMetrics) -> None:
            folder.append(episode)
            progress.update(task, advance=1, last=f"seed {seed}: {episode.outcome} {episode.time_s:.1f} s")

        for seed in [s for s in todo if s in detail_seeds]:
            record = loop.run(seed, keep_details=True)
            finished(seed, episode_metrics(record, method))
            if on_record is not None:
                on_record(record)
        plain = [s for s in todo if s not in detail_seeds]
        for seed, episode in run_jobs(lambda s: run_episode(config, s), plain, parallel):
            finished(seed, episode)
    episodes = [e for e in folder.episodes() if e.seed in set(seeds)]
    summary = summarize(episodes, free_flow_time(config, folder))
    folder.write_summary([summary])
    return summary

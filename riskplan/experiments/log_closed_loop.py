"""Closed-loop episodes in recorded traffic: a log scenario (``riskplan.sim.log_scenario``) in the log-replay world
(``riskplan.sim.log_replay``, non-reactive or reactive), driven by the config's predictor and planner, recorded
like SUMO episodes (``EpisodeRecord``, ``EpisodeMetrics``). The human-driver reference planner (``sumo_driver``,
the one that only reports what its driver did) makes the log itself drive the ego: the expert."""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

import numpy as np

from riskplan.config import StrictModel
from riskplan.data.interaction import load_recording
from riskplan.data.recording import Recording
from riskplan.experiments.closed_loop import EpisodeDriver
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.metrics import EpisodeMetrics, episode_metrics
from riskplan.experiments.nuplan_score import (
    NuplanScores,
    driven_progress,
    nuplan_scores,
)
from riskplan.experiments.predictors import method_label
from riskplan.experiments.records import EpisodeRecord
from riskplan.planning.sumo_driver import SumoDriverConfig
from riskplan.prediction.base import Predictor
from riskplan.sim.log_replay import LogReplayWorld, ReplayMode
from riskplan.sim.log_scenario import LogScenario

EXPERT_METHOD = "Expert (log)"
EPISODES_FILE = "episodes.jsonl"


def expert_config(config: SimulationConfig) -> SimulationConfig:
    """``config`` with the log driving the ego (no planner, no safety layer), labelled ``EXPERT_METHOD``."""
    return config.model_copy(update={"planner": SumoDriverConfig(), "method": EXPERT_METHOD,
                                     "safety": config.safety.model_copy(update={"enabled": False})})


@lru_cache(maxsize=4)
def _recording(root: str, location: str, number: str) -> Recording:
    return load_recording(Path(root), location, number)


class LogClosedLoop(EpisodeDriver):
    """Runs log scenarios of one config in one kind of replay world, with the recordings read from ``data_root``
    (the user's copy of the dataset)."""

    def __init__(self, config: SimulationConfig, data_root: Path, mode: ReplayMode,
                 predictor: Predictor | None = None):
        super().__init__(config, predictor)
        self.data_root, self.mode = Path(data_root), mode
        self.expert = config.planner.name == SumoDriverConfig().name

    def world(self, scenario: LogScenario) -> LogReplayWorld:
        recording = _recording(str(self.data_root), scenario.location, scenario.recording)
        return LogReplayWorld(recording, scenario, self.mode, ego_controller="log" if self.expert else "planner")

    def run(self, scenario: LogScenario, keep_details: bool = False) -> tuple[EpisodeRecord, LogReplayWorld]:
        """One episode of ``scenario`` and the world it ran in (for the scores that read the map)."""
        world = self.world(scenario)
        return self.drive(world, scenario.name, 0, keep_details), world


class LogEpisode(StrictModel):
    """One line of a log run's ``episodes.jsonl``: the scenario, the world, and the episode's metrics."""

    scenario: LogScenario
    world: str
    metrics: EpisodeMetrics
    nuplan: NuplanScores
    expert_progress_m: float


def append_episode(out: Path, episode: LogEpisode) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with open(out / EPISODES_FILE, "a") as f:
        f.write(json.dumps(episode.model_dump(mode="json")) + "\n")


def log_episode(loop: LogClosedLoop, scenario: LogScenario,
                expert_progress_m: float | None = None) -> tuple[LogEpisode, EpisodeRecord]:
    """Run ``scenario``: its metrics and nuPlan scores against the expert's progress (m along the same reference;
    None: this is the expert, which then scores against itself)."""
    record, world = loop.run(scenario)
    metrics = episode_metrics(record, method_label(loop.config))
    expert = driven_progress(record) if expert_progress_m is None else expert_progress_m
    limits = np.array([world.speed_limit(s.theta) for s in record.steps])
    scores = nuplan_scores(record, expert, limits, world.lane_graph)
    return LogEpisode(scenario=scenario, world=loop.mode, metrics=metrics, nuplan=scores,
                      expert_progress_m=expert), record


def run_log_scenarios(config: SimulationConfig, data_root: Path, scenarios: list[LogScenario],
                      worlds: list[ReplayMode], out: Path, on_episode=None) -> list[LogEpisode]:
    """Every scenario in every world, the expert first (its progress is the planner's yardstick), then the config's
    planner; each episode appended to ``out/episodes.jsonl`` and passed to ``on_episode``. A scenario whose ego
    route cannot be built from the map is skipped (UserError message passed on as a string)."""
    from riskplan.errors import UserError

    episodes = []
    for mode in worlds:
        expert, planner = LogClosedLoop(expert_config(config), data_root, mode), LogClosedLoop(config, data_root, mode)
        for scenario in scenarios:
            try:
                reference, _ = log_episode(expert, scenario)
            except UserError as exc:
                if on_episode:
                    on_episode(f"skipped {scenario.name}: {exc}")
                continue
            planned, _ = log_episode(planner, scenario, reference.expert_progress_m)
            for episode in (reference, planned):
                append_episode(out, episode)
                episodes.append(episode)
                if on_episode:
                    on_episode(episode)
    return episodes


SCORE_COLUMNS = ("no_at_fault_collision", "drivable_area", "driving_direction", "making_progress", "progress", "ttc",
                 "speed_limit", "comfort", "score")


def score_rows(episodes: list[LogEpisode]) -> list[dict]:
    """One row per (method, world): episodes, successes, collisions and the mean of every score part."""
    groups: dict[tuple[str, str], list[LogEpisode]] = {}
    for e in episodes:
        groups.setdefault((e.metrics.method, e.world), []).append(e)
    rows = []
    for (method, world), group in groups.items():
        row = {"method": method, "world": world, "episodes": len(group),
               "success": sum(e.metrics.success for e in group),
               "collisions": sum(e.metrics.collision is not None for e in group)}
        row.update({c: float(np.mean([getattr(e.nuplan, c) for e in group])) for c in SCORE_COLUMNS})
        rows.append(row)
    return rows

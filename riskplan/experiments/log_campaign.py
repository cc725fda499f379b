"""Replay campaigns: methods x log scenarios x replay worlds from one YAML (``LogCampaignConfig``), with the expert
(the log) as a reference row in every world, then one report of nuPlan's scores per world with 95 % intervals.

The campaign's methods, their configs, the job runner and the progress bar are the SUMO campaign's
(``riskplan.experiments.campaign``); a job here is one scenario in one world: the expert first (its progress is
the others' yardstick), then every method not yet done there. Scenarios run in a seeded random order of the
chosen split, so that a campaign stopped early holds every method on the same random sample of it.

Layout of ``OUT``: ``campaign.json`` (the campaign as last run, version, commit, machine), ``runs/<world>/<method
slug>/`` (``cell.json``: the method's config and checkpoint hash; ``episodes.jsonl``: one ``LogEpisode`` line per
episode, appended as its job ends), ``skipped.jsonl`` (scenarios whose route the map cannot give) and ``report/``
(``report.md``, ``summary.json``, one CSV per world). A rerun skips the episodes already written.
"""

from __future__ import annotations

import csv
import io
import json
from collections import defaultdict
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import Field, ValidationError, model_validator

from riskplan.config import build_config, deep_merge, load_config, read_yaml
from riskplan.errors import UserError
from riskplan.experiments.campaign import MethodsCampaign, method_data, only_methods, progress_bar, \
    write_campaign_file
from riskplan.experiments.config import SimulationConfig
from riskplan.experiments.log_closed_loop import EXPERT_METHOD, LogClosedLoop, LogEpisode, append_episode, \
    expert_config, log_episode
from riskplan.experiments.metrics import MeanCI, RateCI, ResultModel, mean_ci, wilson
from riskplan.experiments.predictors import make_predictor, resolve_checkpoint
from riskplan.experiments.results import LEARNED_PREDICTORS, slug
from riskplan.io import atomic_write_json, atomic_write_text, check_output_folder, make_output_folder, sha256_file, \
    sha256_json
from riskplan.parallel import ParallelConfig, ray_session, run_jobs
from riskplan.sim.log_replay import REPLAY_MODES, ReplayMode
from riskplan.sim.log_scenario import LogScenario, read_scenarios

CELL_FILE = "cell.json"
SKIPPED_FILE = "skipped.jsonl"


class LogCampaignConfig(MethodsCampaign):
    """Which methods on which log scenarios (``riskplan scenario from-log``) in which replay worlds."""

    name: str = "replay"
    log_scenarios: str = Field(description="a from-log scenario file, or a folder of them (every *.yaml in it)")
    data: str | None = Field(None, description="the recorded dataset's folder (the user's copy; --data replaces)")
    split: Literal["test", "tune", "all"] = Field("test", description="test (the dataset's validation recordings: reported), tune or all")
    worlds: list[ReplayMode] = Field(list(REPLAY_MODES), min_length=1)
    seed: int = Field(0, ge=0, description="seed of the random order the split's scenarios run in")
    per_location: int | None = Field(None, ge=1, description="at most this many scenarios of each location")
    limit: int | None = Field(None, ge=1, description="at most this many scenarios (after per_location)")

    @model_validator(mode="after")
    def _distinct_worlds(self) -> "LogCampaignConfig":
        if len(set(self.worlds)) != len(self.worlds):
            raise ValueError(f"worlds must be distinct, got {self.worlds}")
        return self

    @property
    def labels(self) -> list[str]:
        """The table rows of every world: the methods, then the expert."""
        return [m.label for m in self.methods] + [EXPERT_METHOD]


def is_log_campaign(path: str | Path) -> bool:
    """Whether the campaign YAML at ``path`` is a replay campaign (it names ``log_scenarios``)."""
    return "log_scenarios" in read_yaml(path)


def scenario_files(path: Path) -> list[Path]:
    """``path`` itself, or every ``*.yaml`` of the folder ``path`` (sorted by name)."""
    if path.is_dir():
        files = sorted(path.glob("*.yaml"))
        if not files:
            raise UserError(f"{path} holds no scenario file (*.yaml): write them with `riskplan scenario from-log`")
        return files
    return [path]


def chosen_scenarios(campaign: LogCampaignConfig) -> list[LogScenario]:
    """The scenarios the campaign runs, in the order they run: those of its split (every file of
    ``log_scenarios``), shuffled with ``seed``, at most ``per_location`` of each location, at most ``limit``."""
    scenarios = [s for f in scenario_files(Path(campaign.log_scenarios)) for s in read_scenarios(f)
                 if campaign.split in ("all", s.split)]
    names = [s.name for s in scenarios]
    if len(set(names)) != len(names):
        raise UserError(f"{campaign.log_scenarios} lists a scenario twice")
    order = np.random.default_rng(campaign.seed).permutation(len(scenarios))
    taken: dict[str, int] = defaultdict(int)
    out = []
    for i in order:
        s = scenarios[int(i)]
        if campaign.per_location is None or taken[s.location] < campaign.per_location:
            taken[s.location] += 1
            out.append(s)
    out = out[: campaign.limit]
    if not out:
        raise UserError(f"{campaign.log_scenarios} holds no scenario of split {campaign.split!r}")
    return out


def check_data_root(data: str | None) -> Path:
    """The dataset folder: it must hold ``maps/`` and ``recorded_trackfiles/`` (else a one-line UserError)."""
    if data is None:
        raise UserError("a replay campaign needs the recorded dataset: pass --data (or set `data:` in the campaign)")
    root = Path(data)
    if not ((root / "maps").is_dir() and (root / "recorded_trackfiles").is_dir()):
        raise UserError(f"--data {root}: no maps/ and recorded_trackfiles/ there (the INTERACTION release layout)")
    return root


def load_log_campaign(path: str | Path, data: str | None = None, scenarios: int | None = None,
                      methods: list[str] | None = None) -> tuple[LogCampaignConfig, dict[str, SimulationConfig]]:
    """The replay campaign at ``path`` (``data`` and ``scenarios``, the number of scenarios, replacing its own
    ``data`` and ``limit``; only ``methods`` when given) and every method's SimulationConfig by label, the
    expert's included, all validated (unknown key, planner, predictor or a missing checkpoint or dataset is a
    UserError) before anything runs or is written."""
    path = Path(path)
    overrides = {k: v for k, v in {"data": data, "limit": scenarios}.items() if v is not None}
    campaign = load_config(LogCampaignConfig, path, overrides)
    if methods:
        campaign = only_methods(campaign, methods)
    check_data_root(campaign.data)
    if EXPERT_METHOD in [m.label for m in campaign.methods]:
        raise UserError(f"{path}: {EXPERT_METHOD!r} is the campaign's own reference row: label the method otherwise")
    configs = {}
    for method in campaign.methods:
        data_ = deep_merge(method_data(path, method), {"method": method.label})
        configs[method.label] = build_config(SimulationConfig, data_, f"{path}: method {method.label!r}")
        make_predictor(configs[method.label].predictor)  # missing checkpoints fail here
    configs[EXPERT_METHOD] = expert_config(SimulationConfig())
    return campaign, configs


# ----------------------------------------------------------------------------------------------- the run folders
class LogCell:
    """One (world, method) cell: ``cell.json`` and ``episodes.jsonl`` of ``LogEpisode`` lines."""

    def __init__(self, path: Path):
        self.path = path

    @property
    def episodes_path(self) -> Path:
        return self.path / "episodes.jsonl"

    @staticmethod
    def identity(config: SimulationConfig) -> dict[str, Any]:
        """What defines the cell's episodes: the config (sha256, episodes and pictures left out) and, for a learned
        predictor, the checkpoint's sha256."""
        dumped = {k: v for k, v in config.model_dump(mode="json").items() if k not in ("episodes", "render")}
        out: dict[str, Any] = {"config": dumped, "config_sha256": sha256_json(dumped)}
        if config.predictor.name in LEARNED_PREDICTORS:
            out["checkpoint_sha256"] = sha256_file(resolve_checkpoint(config.predictor.checkpoint))
        return out

    def check(self, config: SimulationConfig) -> dict[str, Any]:
        """The cell file for ``config``; an existing cell must have been made with the same (else a UserError)."""
        check_output_folder(self.path)
        new = self.identity(config)
        file = self.path / CELL_FILE
        if file.is_file():
            old = json.loads(file.read_text())
            for key in ("config_sha256", "checkpoint_sha256"):
                if old.get(key) != new.get(key):
                    raise UserError(f"{self.path} holds episodes of another {key.split('_')[0]}: use a new --out or "
                                    "delete the folder")
            self.episodes()  # unreadable lines fail before anything runs
        return new

    def start(self, config: SimulationConfig) -> None:
        info = self.check(config)
        make_output_folder(self.path)
        atomic_write_json(self.path / CELL_FILE, info)
        if self.episodes_path.is_file():  # a half-written last line (a crash while appending) is dropped
            data = self.episodes_path.read_bytes()
            if data and not data.endswith(b"\n"):
                self.episodes_path.write_bytes(data[: data.rfind(b"\n") + 1])

    def episodes(self) -> list[LogEpisode]:
        """Every complete line, in file order; an unreadable one is a UserError."""
        if not self.episodes_path.is_file():
            return []
        text = self.episodes_path.read_text()
        lines = text.splitlines()[: text.count("\n")]
        out = []
        for number, line in enumerate(lines, 1):
            try:
                out.append(LogEpisode.model_validate_json(line))
            except ValidationError:
                raise UserError(f"{self.episodes_path}:{number} is not a log episode record: delete the line (its "
                                "episode then runs again)") from None
        return out


def cell_folders(out: Path, campaign: LogCampaignConfig) -> dict[tuple[str, str], LogCell]:
    """``out/runs/<world>/<method slug>`` of every (world, label), the expert's included."""
    return {(world, label): LogCell(out / "runs" / world / slug(label))
            for world in campaign.worlds for label in campaign.labels}


def _read_skipped(out: Path) -> dict[str, str]:
    file = out / SKIPPED_FILE
    if not file.is_file():
        return {}
    return {e["scenario"]: e["reason"] for e in map(json.loads, file.read_text().splitlines())}


# ----------------------------------------------------------------------------------------------- the jobs
Job = tuple[LogScenario, str, float | None, tuple[str, ...]]  # scenario, world, expert progress (m), labels to run


def _job(configs: dict[str, SimulationConfig], data_root: Path):
    """A job runs one scenario in one world: the expert unless its progress is given, then the labels; returns
    the episodes (the expert's first), or the reason the scenario cannot run. Each process builds every cell's
    driver (predictor and planner) once."""
    drivers: dict[tuple[str, str], LogClosedLoop] = {}

    def run(job: Job) -> list[LogEpisode] | str:
        scenario, world, expert_m, labels = job

        def driver(label: str) -> LogClosedLoop:
            if (world, label) not in drivers:
                drivers[(world, label)] = LogClosedLoop(configs[label], data_root, world)
            return drivers[(world, label)]

        out = []
        if expert_m is None:
            try:
                expert, _ = log_episode(driver(EXPERT_METHOD), scenario)
            except UserError as exc:
                return str(exc)
            out.append(expert)
            expert_m = expert.expert_progress_m
        for label in labels:
            out.append(log_episode(driver(label), scenario, expert_m)[0])
        return out

    return run


def run_log_campaign(path: str | Path, out: str | Path, data: str | None = None, scenarios: int | None = None,
                     parallel: ParallelConfig = ParallelConfig(), show_progress: bool = True,
                     methods: list[str] | None = None) -> dict[str, list[dict]]:
    """Run every episode of the replay campaign at ``path`` not yet in ``out`` (arguments as
    ``load_log_campaign``), then write its report; returns the report's rows per world (``report_rows``)."""
    out = Path(out)
    check_output_folder(out)
    campaign, configs = load_log_campaign(path, data, scenarios, methods)
    data_root = check_data_root(campaign.data)
    chosen = chosen_scenarios(campaign)
    cells = cell_folders(out, campaign)
    for (world, label), cell in cells.items():
        cell.check(configs[label])
    with ray_session(parallel):
        write_campaign_file(out, campaign)
        for (world, label), cell in cells.items():
            cell.start(configs[label])
        done = {key: {e.scenario.name: e for e in cell.episodes()} for key, cell in cells.items()}
        skipped = _read_skipped(out)
        jobs: list[Job] = []
        for scenario in chosen:  # scenario by scenario: a campaign stopped early has every method on the same ones
            if scenario.name in skipped:
                continue
            for world in campaign.worlds:
                expert = done[(world, EXPERT_METHOD)].get(scenario.name)
                labels = tuple(m.label for m in campaign.methods if scenario.name not in done[(world, m.label)])
                if expert is None or labels:
                    jobs.append((scenario, world, None if expert is None else expert.expert_progress_m, labels))
        episodes_left = sum(len(job[3]) + (job[2] is None) for job in jobs)
        total = len(chosen) * len(campaign.worlds) * len(campaign.labels)
        with progress_bar(show_progress) as progress:
            task = progress.add_task(campaign.name, total=total, completed=total - episodes_left, last="")
            for (scenario, world, _, _), result in run_jobs(_job(configs, data_root), jobs, parallel):
                if isinstance(result, str):
                    with open(out / SKIPPED_FILE, "a") as f:
                        f.write(json.dumps({"scenario": scenario.name, "reason": result}) + "\n")
                    progress.update(task, advance=len(campaign.labels), last=f"{scenario.name}: skipped")
                    continue
                for episode in result:
                    append_episode(cells[(world, episode.metrics.method)].path, episode)
                last = ", ".join(f"{e.metrics.method} {e.nuplan.score:.2f}" for e in result)
                progress.update(task, advance=len(result), last=f"{world} {scenario.name}: {last}")
    names = {s.name for s in chosen}
    episodes = {key: [e for e in cell.episodes() if e.scenario.name in names] for key, cell in cells.items()}
    return write_log_report(out / "report", campaign, episodes, len(chosen), _read_skipped(out))


# ----------------------------------------------------------------------------------------------- the report
class LogRow(ResultModel):
    """One method in one world over the scenarios every row of that world has run: nuPlan's score (mean, 95 % t
    interval), the episodes with an at-fault collision, with any collision, inside the drivable area, with
    progress, within the TTC bound, comfortable and at the goal (95 % Wilson intervals), and the mean progress
    relative to the expert (nuPlan's ``min(1, ego / expert)``), driving-direction and speed-limit compliance."""

    world: str
    method: str
    scenarios: int
    score: MeanCI
    at_fault_collision: RateCI
    collision: RateCI
    drivable_area: RateCI
    making_progress: RateCI
    progress: MeanCI
    ttc: RateCI
    comfort: RateCI
    driving_direction: MeanCI
    speed_limit: MeanCI
    success: RateCI
    score_zero: dict[str, int]  # why the score is 0: at-fault collision, off-road, wrong way, no progress


ZERO_CAUSES = {"at-fault collision": "no_at_fault_collision", "off-road": "drivable_area",
               "wrong way": "driving_direction", "no progress": "making_progress"}


def log_row(world: str, method: str, episodes: list[LogEpisode]) -> LogRow:
    """The row of ``episodes`` (one per scenario)."""
    n = len(episodes)

    def rate(flag) -> RateCI:
        return wilson(sum(bool(flag(e)) for e in episodes), n)

    def mean(part: str) -> MeanCI:
        return mean_ci([getattr(e.nuplan, part) for e in episodes])

    def at_fault(e: LogEpisode) -> bool:
        return e.metrics.collision is not None and bool(e.metrics.collision.at_fault)

    return LogRow(world=world, method=method, scenarios=n, score=mean("score"), at_fault_collision=rate(at_fault),
                  collision=rate(lambda e: e.metrics.collision is not None),
                  drivable_area=rate(lambda e: e.nuplan.drivable_area == 1.0),
                  making_progress=rate(lambda e: e.nuplan.making_progress == 1.0), progress=mean("progress"),
                  ttc=rate(lambda e: e.nuplan.ttc == 1.0), comfort=rate(lambda e: e.nuplan.comfort == 1.0),
                  driving_direction=mean("driving_direction"), speed_limit=mean("speed_limit"),
                  success=rate(lambda e: e.metrics.success),
                  score_zero={cause: sum(getattr(e.nuplan, part) == 0.0 for e in episodes)
                              for cause, part in ZERO_CAUSES.items()})


def common_scenarios(rows: dict[str, list[LogEpisode]]) -> list[str]:
    """The scenario names every label of a world has an episode of, in the first label's order."""
    sets = [{e.scenario.name for e in episodes} for episodes in rows.values()]
    first = next(iter(rows.values()), [])
    return [e.scenario.name for e in first if all(e.scenario.name in s for s in sets)]


TABLE_HEADER = ["method", "scenarios", "nuPlan score", "at-fault collisions", "collisions", "drivable area",
                "progress vs expert", "making progress", "TTC within bound", "comfortable", "driving direction",
                "speed limit", "at goal"]


def _mean(m: MeanCI) -> str:
    return m.format(3)


def _rate(r: RateCI) -> str:
    return "n/a" if r.n == 0 else f"{100 * r.rate:.1f} % ({r.k}) [{100 * r.low:.1f}, {100 * r.high:.1f}]"


def row_cells(row: LogRow) -> list[str]:
    """``row`` as the strings of ``TABLE_HEADER``."""
    return [row.method, str(row.scenarios), _mean(row.score), _rate(row.at_fault_collision), _rate(row.collision),
            _rate(row.drivable_area), _mean(row.progress), _rate(row.making_progress), _rate(row.ttc),
            _rate(row.comfort), _mean(row.driving_direction), _mean(row.speed_limit), _rate(row.success)]


def write_log_report(out: Path, campaign: LogCampaignConfig, episodes: dict[tuple[str, str], list[LogEpisode]],
                     chosen: int, skipped: dict[str, str]) -> dict[str, list[dict]]:
    """``out/report.md`` (a table per world, the causes of zero scores, the skipped scenarios), ``out/<world>.csv``
    and ``out/summary.json`` (the rows); returns the rows per world."""
    out.mkdir(parents=True, exist_ok=True)
    lines = [f"# Replay campaign {campaign.name}", "",
             f"Split {campaign.split}: {chosen} scenarios chosen (seed {campaign.seed}), {len(skipped)} skipped "
             "(no route on the map); every row of a world over the scenarios all of its rows have run. Rates: 95 % "
             "Wilson intervals; means: 95 % t intervals.", ""]
    summary: dict[str, list[dict]] = {}
    for world in campaign.worlds:
        by_label = {label: episodes[(world, label)] for label in campaign.labels}
        names = set(common_scenarios(by_label))
        rows = [log_row(world, label, [e for e in by_label[label] if e.scenario.name in names])
                for label in campaign.labels]
        summary[world] = [r.model_dump(mode="json") for r in rows]
        lines += [f"## {world}", "", "| " + " | ".join(TABLE_HEADER) + " |", "|" + " --- |" * len(TABLE_HEADER)]
        lines += ["| " + " | ".join(row_cells(r)) + " |" for r in rows]
        lines += ["", "Episodes scoring 0, by cause (an episode may have several):", "",
                  "| method | " + " | ".join(ZERO_CAUSES) + " |", "|" + " --- |" * (len(ZERO_CAUSES) + 1)]
        lines += [f"| {r.method} | " + " | ".join(str(r.score_zero[c]) for c in ZERO_CAUSES) + " |" for r in rows]
        lines.append("")
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(TABLE_HEADER)
        writer.writerows(row_cells(r) for r in rows)
        atomic_write_text(out / f"{world}.csv", buf.getvalue())
    if skipped:
        lines += ["## Skipped scenarios", ""] + [f"- {name}: {reason}" for name, reason in sorted(skipped.items())]
    atomic_write_text(out / "report.md", "\n".join(lines) + "\n")
    atomic_write_json(out / "summary.json", summary)
    return summary


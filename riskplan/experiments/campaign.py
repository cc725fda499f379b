"""Campaigns: methods x scenarios x seeds from one YAML, every episode of every cell as one job (here, in worker
processes or on Ray), each cell a resumable run folder, then one report (``riskplan.experiments.report``). Each
cell's free-flow run and key-frame episode are jobs too, queued after the episodes, so that the serial report is
left only the drawing.

Layout of ``OUT``: ``campaign.json`` (the campaign config as last run, version, commit, machine), ``runs/<scenario>/<method>/``
(``<scenario>``: the library name, or the stem of a scenario given as a path, made distinct; run folders of
``riskplan simulate``: ``episodes.jsonl`` appended as episodes end, ``run.json``, ``summary.*``, ``free_flow.json``,
and with the config's ``rerun`` block ``rerun/seed_<n>.rrd``) and ``report/``. A rerun skips the episodes (and
recordings) already written, so a crash loses at most the episodes in flight and the tables come out the same.
"""

from __future__ import annotations

import importlib.util
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from pydantic import Field, model_validator
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

import riskplan
from riskplan.config import StrictModel, build_config, deep_merge, load_config, read_yaml
from riskplan.errors import UserError
from riskplan.experiments.config import SimulationConfig, merge_overrides
from riskplan.experiments.episode_log import episode_log
from riskplan.experiments.experiment import (FREE_FLOW_FILE, closed_loop_for, free_flow_time, measure_free_flow,
                                             run_episode, write_free_flow)
from riskplan.experiments.metrics import RunSummary, summarize
from riskplan.experiments.report import ReportDrawings, key_frame_path, key_frame_png, write_report
from riskplan.experiments.results import RunFolder, git_commit, machine_info, scenario_names, slug
from riskplan.io import atomic_write_bytes, atomic_write_json, check_output_folder, make_output_folder
from riskplan.parallel import ParallelConfig, ray_session, run_jobs

CAMPAIGN_FILE = "campaign.json"


class MethodSpec(StrictModel):
    """One method: a label for the tables and a SimulationConfig (a YAML file and/or keys merged over it)."""

    label: str = Field(min_length=1)
    config: str | None = Field(None, description="SimulationConfig YAML (relative to the campaign file's folder)")
    overrides: dict[str, Any] = Field({}, description="SimulationConfig keys merged over the file (a planner block "
                                      "naming another planner replaces the file's)")


class RerunRecordings(StrictModel):
    """Rerun recordings (``.rrd``, ``riskplan.viz.rerun_log``) of chosen episodes of the campaign, each
    re-simulated from its seed with per-step details kept (as ``riskplan render --rerun`` does); needs the
    rerun-sdk package (the viz extra)."""

    seeds: list[int] = Field(min_length=1, description="episode seeds to record (seeds of the campaign)")
    methods: list[str] | None = Field(None, description="labels of the methods to record (default: every one)")


class MethodsCampaign(StrictModel):
    """The methods of a campaign, each a label and a SimulationConfig; the first is the one the others are tested
    against unless ``reference`` names another. Base of the SUMO campaign (``CampaignConfig``) and the replay
    campaign (``riskplan.experiments.log_campaign``)."""

    name: str = "campaign"
    methods: list[MethodSpec] = Field(min_length=1)
    reference: str | None = Field(None, description="label of the method the others are compared with")

    @model_validator(mode="after")
    def _check(self) -> "MethodsCampaign":
        labels = [m.label for m in self.methods]
        if len(set(labels)) != len(labels):
            raise ValueError(f"method labels must be unique, got {labels}")
        if self.reference is not None and self.reference not in labels:
            raise ValueError(f"reference {self.reference!r} is not a method label ({', '.join(labels)})")
        return self

    @property
    def reference_label(self) -> str:
        return self.reference or self.methods[0].label


class CampaignConfig(MethodsCampaign):
    """Which methods on which SUMO scenarios with which seeds."""

    scenarios: list[str] = Field(min_length=1)
    seed: int = Field(0, ge=0, description="seed of the first episode; episode i uses seed + i")
    episodes: int = Field(100, ge=1)
    key_frame_seed: int | None = Field(None, description="the seed whose key frames are drawn for every method")
    rerun: RerunRecordings | None = Field(None, description="write runs/<scenario>/<method>/rerun/seed_<n>.rrd")

    @model_validator(mode="after")
    def _check_rerun(self) -> "CampaignConfig":
        labels = [m.label for m in self.methods]
        if self.rerun is not None:
            outside = [seed for seed in self.rerun.seeds if not self.seed <= seed < self.seed + self.episodes]
            if outside:
                raise ValueError(f"rerun seeds {outside} are not seeds of the campaign ({self.seed}-"
                                 f"{self.seed + self.episodes - 1})")
            unknown = [label for label in self.rerun.methods or [] if label not in labels]
            if unknown:
                raise ValueError(f"rerun methods {unknown} are not method labels ({', '.join(labels)})")
        return self

    @property
    def seeds(self) -> list[int]:
        return [self.seed + i for i in range(self.episodes)]

    def recorded(self, label: str) -> list[int]:
        """The seeds whose Rerun recordings method ``label`` writes (none without a ``rerun`` block)."""
        if self.rerun is None or (self.rerun.methods is not None and label not in self.rerun.methods):
            return []
        return self.rerun.seeds

    @property
    def frame_seed(self) -> int:
        """The seed whose key frames the report draws (``key_frame_seed``, else the first seed)."""
        return self.key_frame_seed if self.key_frame_seed is not None else self.seed


def split_labels(text: str, known: list[str]) -> list[str]:
    """Comma-separated method labels, where a label may itself hold commas ("TRTP + MPCC, no crawl rule"): at each
    part the longest run of parts that forms a known label is taken, else the part alone."""
    parts, labels, i = text.split(","), [], 0
    while i < len(parts):
        j = next((j for j in range(len(parts), i, -1) if ",".join(parts[i:j]).strip() in known), i + 1)
        labels.append(",".join(parts[i:j]).strip())
        i = j
    return [label for label in labels if label]


def only_methods(campaign: MethodsCampaign, labels: list[str]) -> MethodsCampaign:
    """The campaign restricted to the methods ``labels`` (each item comma-separated labels, see ``split_labels``;
    the reference stays when kept, else the first kept one is the reference); an unknown label is a UserError."""
    known = [m.label for m in campaign.methods]
    labels = [label for item in labels for label in split_labels(item, known)]
    unknown = [label for label in labels if label not in known]
    if unknown:
        raise UserError(f"--methods: {', '.join(map(repr, unknown))} not in the campaign ({', '.join(known)})")
    kept = [m for m in campaign.methods if m.label in labels]
    if not kept:
        raise UserError(f"--methods names no method: give labels of the campaign ({', '.join(known)}), comma-separated")
    reference = campaign.reference_label if campaign.reference_label in labels else kept[0].label
    return campaign.model_copy(update={"methods": kept, "reference": reference})


def load_campaign(path: str | Path, episodes: int | None = None, methods: list[str] | None = None
                  ) -> tuple[CampaignConfig, dict[tuple[str, str], SimulationConfig]]:
    """The campaign at ``path`` (``episodes`` replacing its own, only ``methods`` when given) and every cell's
    SimulationConfig, all validated (unknown scenario, method, planner, predictor, option or a missing checkpoint
    is a UserError) before anything runs or is written."""
    from riskplan.experiments.predictors import make_predictor
    from riskplan.sim.scenario import load_scenario

    path = Path(path)
    campaign = load_config(CampaignConfig, path, None if episodes is None else {"episodes": episodes})
    if campaign.rerun is not None and importlib.util.find_spec("rerun") is None:
        raise UserError(f"{path}: key 'rerun': Rerun recordings need the rerun-sdk package (the viz extra: "
                        "pip install -e '.[viz]')")
    if methods:
        campaign = only_methods(campaign, methods)
    cells: dict[tuple[str, str], SimulationConfig] = {}
    for scenario in campaign.scenarios:
        load_scenario(scenario)
    for method in campaign.methods:
        base = method_data(path, method)
        for scenario in campaign.scenarios:
            data = deep_merge(base, {
                "scenario": scenario, "seed": campaign.seed, "episodes": campaign.episodes, "method": method.label})
            cells[(scenario, method.label)] = build_config(SimulationConfig, data, f"{path}: method {method.label!r}")
        make_predictor(cells[(campaign.scenarios[0], method.label)].predictor)  # missing checkpoints fail here
    return campaign, cells


def rerun_path(folder: RunFolder, seed: int) -> Path:
    """Where a cell keeps the Rerun recording of episode ``seed``."""
    return folder.path / "rerun" / f"seed_{seed}.rrd"


def rerun_rrd(config: SimulationConfig, seed: int, drawings: ReportDrawings) -> bytes:
    """The Rerun recording of episode ``seed`` of ``config`` (re-simulated with details kept) as ``.rrd`` bytes,
    so that a worker process or a Ray worker on another machine can send it back."""
    record = closed_loop_for(config).run(seed, keep_details=True)
    return drawings.rerun_recording(episode_log(record, config.render))


def method_data(campaign_path: Path, method: MethodSpec) -> dict[str, Any]:
    """The SimulationConfig data of ``method``: its YAML file (as given, else relative to the campaign file's
    folder) with its overrides merged over it (``merge_overrides``)."""
    base: dict[str, Any] = {}
    if method.config is not None:
        file = Path(method.config)
        file = file if file.is_absolute() or file.is_file() else campaign_path.parent / file
        base = read_yaml(file)
    return merge_overrides(base, method.overrides)


def progress_bar(show: bool) -> Progress:
    """The campaigns' progress bar: done of total, the last job's words, elapsed and remaining time."""
    columns = [TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[last]}"),
               TimeElapsedColumn(), TimeRemainingColumn()]  # fmt: skip
    return Progress(*columns, disable=not show)


def _job(cells: dict[tuple[str, str], SimulationConfig], drawings: ReportDrawings):
    """A job ``(kind, scenario, label, seed)``: an ``episode``, the cell's ``free_flow`` run, its ``key_frames`` or
    the ``rerun`` recording of an episode."""
    def run(job: tuple[str, str, str, int]):
        kind, scenario, label, seed = job
        config = cells[(scenario, label)]
        if kind == "episode":
            return run_episode(config, seed)
        if kind == "free_flow":
            return measure_free_flow(config)
        if kind == "rerun":
            return rerun_rrd(config, seed, drawings)
        return key_frame_png(config, seed, label, drawings)

    return run


def run_campaign(path: str | Path, out: str | Path, drawings: ReportDrawings,
                 parallel: ParallelConfig = ParallelConfig(), show_progress: bool = True, episodes: int | None = None,
                 methods: list[str] | None = None, repair: bool = False) -> dict[tuple[str, str], RunSummary]:
    """Run every episode of the campaign at ``path`` (``episodes`` per cell, only ``methods`` when given) not yet
    in ``out``, then write its report with ``drawings`` (``riskplan.viz.campaign_figures``); returns the summary
    of every (scenario, method) cell. ``repair``: unreadable episode lines move to each cell's
    ``episodes.jsonl.bad`` and their seeds run again."""
    check_output_folder(out)
    campaign, cells = load_campaign(path, episodes, methods)
    folders = cell_folders(Path(out), campaign, cells)
    for key, folder in folders.items():  # a changed cell config or input fails here, before anything is written
        folder.check(cells[key], repair)
    with ray_session(parallel):  # an unreachable cluster fails before anything is written
        return _run(campaign, cells, folders, Path(out), drawings, parallel, show_progress, repair)


def cell_folders(out: Path, campaign: CampaignConfig, cells: dict[tuple[str, str], SimulationConfig]
                 ) -> dict[tuple[str, str], RunFolder]:
    """The run folder of every cell: ``out/runs/<scenario name>/<method slug>`` (see ``scenario_names``)."""
    names = scenario_names(campaign.scenarios)
    return {key: RunFolder(out / "runs" / names[key[0]] / slug(key[1])) for key in cells}


def _run(campaign: CampaignConfig, cells: dict[tuple[str, str], SimulationConfig],
         folders: dict[tuple[str, str], RunFolder], out: Path, drawings: ReportDrawings, parallel: ParallelConfig,
         show_progress: bool, repair: bool) -> dict[tuple[str, str], RunSummary]:
    write_campaign_file(out, campaign)
    for key, folder in folders.items():
        folder.start(cells[key], repair)
    names = scenario_names(campaign.scenarios)
    done = {key: folder.done_seeds() for key, folder in folders.items()}
    # Seed by seed over every cell, so that a campaign stopped early has every method on the same seeds.
    jobs = [("episode", s, m, seed) for seed in campaign.seeds for (s, m) in folders if seed not in done[(s, m)]]
    jobs += [("free_flow", s, m, campaign.seed) for (s, m), f in folders.items()
             if not (f.path / FREE_FLOW_FILE).is_file()]
    jobs += [("key_frames", s, m, campaign.frame_seed) for (s, m) in folders
             if not key_frame_path(out / "report", names[s], m, campaign.frame_seed).is_file()]
    jobs += [("rerun", s, m, seed) for (s, m), f in folders.items() for seed in campaign.recorded(m)
             if not rerun_path(f, seed).is_file()]
    total = len(cells) * campaign.episodes + len(jobs) - sum(job[0] == "episode" for job in jobs)
    with progress_bar(show_progress) as progress:
        task = progress.add_task(campaign.name, total=total, completed=total - len(jobs), last="")
        for (kind, scenario, label, seed), result in run_jobs(_job(cells, drawings), jobs, parallel):
            folder = folders[(scenario, label)]
            if kind == "episode":
                folder.append(result)
                last = f"seed {seed}: {result.outcome}"
            elif kind == "free_flow":
                write_free_flow(folder, result)
                last = "free flow"
            elif kind == "rerun":
                path = rerun_path(folder, seed)
                path.parent.mkdir(parents=True, exist_ok=True)
                atomic_write_bytes(path, result)
                last = f"Rerun recording of seed {seed}"
            else:
                path = key_frame_path(out / "report", names[scenario], label, seed)
                path.parent.mkdir(parents=True, exist_ok=True)
                atomic_write_bytes(path, result)
                last = f"key frames of seed {seed}"
            progress.update(task, advance=1, last=f"{scenario} / {label} / {last}")
    summaries = {}
    for key, folder in folders.items():
        episodes = [e for e in folder.episodes() if e.seed in set(campaign.seeds)]
        summaries[key] = summarize(episodes, free_flow_time(cells[key], folder))
        folder.write_summary([summaries[key]])
    write_report(out / "report", campaign, folders, summaries, drawings)
    return summaries


def write_campaign_file(out: Path, campaign: StrictModel) -> None:
    """``campaign.json``: the campaign as last run. Methods or scenarios may be added to a campaign folder later
    (their cells run, the others resume); a cell whose config changed is refused by its run folder."""
    make_output_folder(out)
    new = campaign.model_dump(mode="json")
    atomic_write_json(out / CAMPAIGN_FILE, {"campaign": new, "riskplan_version": riskplan.__version__,
                                            "git_commit": git_commit(), "machine": machine_info(),
                                            "updated": datetime.now(timezone.utc).isoformat(timespec="seconds")})


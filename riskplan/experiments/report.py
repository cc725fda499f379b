"""A campaign's report folder: per scenario the paper's table with the planning metrics (markdown + CSV), tests of
every method against the reference method (Fisher's exact test on rates, Welch's t-test on times), speed-over-time
curves, box plots of time and closest gap, one key-frame strip per method for the same seed, and the workers'
memory over the campaign."""

from __future__ import annotations

import csv
import io
import math
from collections import defaultdict
from pathlib import Path
from typing import Protocol

import numpy as np
from scipy import stats

from riskplan.experiments.config import RenderConfig, SimulationConfig
from riskplan.experiments.metrics import EpisodeMetrics, RunSummary, valid_episodes
from riskplan.experiments.records import EpisodeRecord
from riskplan.experiments.results import TABLE_HEADER, RunFolder, markdown_table, scenario_names, slug, table_cells
from riskplan.io import atomic_write_text


class ReportDrawings(Protocol):
    """How the report draws, handed in from above (the module ``riskplan.viz.campaign_figures``): this module
    computes the numbers, these functions draw them."""

    def key_frames(self, record: EpisodeRecord, render: RenderConfig, label: str) -> bytes:
        """The key-frame strip of a record made with ``keep_details=True``, as PNG bytes."""

    def speed_curves(self, path: Path, scenario: str, speeds: dict[str, list[list[float]]]) -> Path:
        """Write speed over time per method label (one speed series per episode) to ``path``."""

    def box_plots(self, path: Path, scenario: str, times: dict[str, list[float]],
                  gaps: dict[str, list[float]]) -> Path:
        """Write box plots of times to goal and closest gaps per method label to ``path``."""

    def rerun_recording(self, episode: dict) -> bytes:
        """An episode as plain arrays (``riskplan.experiments.episode_log``) as Rerun ``.rrd`` bytes."""


EXTRA_HEADER = ["method", "progress", "min TTC (s)", "TTC < 0.95 s", "comfortable", "planner ms (median / p95 / p99)"]


def extra_cells(row: RunSummary) -> list[str]:
    """The planning metrics beyond the paper's table, as strings of ``EXTRA_HEADER``."""
    ttc = "n/a" if row.min_ttc_s is None else f"{row.min_ttc_s:.2f}"
    return [row.method, row.progress.format(3) if row.progress else "n/a", ttc,
            row.ttc_violations.format() if row.ttc_violations else "n/a",
            row.comfortable.format() if row.comfortable else "n/a",
            f"{1000 * row.planner_time_median_s:.1f} / {1000 * row.planner_time_p95_s:.1f} / "
            f"{1000 * row.planner_time_p99_s:.1f}"]


def comparisons(reference: list[EpisodeMetrics], other: list[EpisodeMetrics]) -> dict[str, float]:
    """Two-sided p-values of ``other`` against ``reference``: Fisher's exact test on collision, at-fault and success
    counts, Welch's t-test on the successful episodes' times (nan with fewer than two times on a side)."""
    def fisher(flag) -> float:
        a, b = sum(map(flag, reference)), sum(map(flag, other))
        return float(stats.fisher_exact([[a, len(reference) - a], [b, len(other) - b]]).pvalue)

    times_ref = [e.time_s for e in reference if e.success]
    times_other = [e.time_s for e in other if e.success]
    welch = math.nan
    if len(times_ref) >= 2 and len(times_other) >= 2 and (np.std(times_ref) > 0 or np.std(times_other) > 0):
        welch = float(stats.ttest_ind(times_other, times_ref, equal_var=False).pvalue)
    return {"collisions": fisher(lambda e: e.collision is not None),
            "at_fault": fisher(lambda e: e.collision is not None and bool(e.collision.at_fault)),
            "success": fisher(lambda e: e.success), "time": welch}


def _p(value: float) -> str:
    return "n/a" if math.isnan(value) else (f"{value:.3f}" if value >= 0.001 else "< 0.001")


def write_report(out: Path, campaign, folders: dict[tuple[str, str], RunFolder],
                 summaries: dict[tuple[str, str], RunSummary], drawings: ReportDrawings) -> Path:
    """Write ``out/`` (``report.md`` indexes the rest); returns the path of ``report.md``."""
    out.mkdir(parents=True, exist_ok=True)
    episodes = {key: valid_episodes([e for e in folder.episodes() if e.seed in set(campaign.seeds)])
                for key, folder in folders.items()}
    labels = [m.label for m in campaign.methods]
    lines = [f"# Campaign {campaign.name}", "", f"Seeds {campaign.seed}-{campaign.seed + campaign.episodes - 1}, "
             f"{len(labels)} methods, tests against **{campaign.reference_label}**.", ""]
    names = scenario_names(campaign.scenarios)  # file names inside ``out`` (a scenario may be given as a path)
    for scenario in campaign.scenarios:
        rows = [summaries[(scenario, label)] for label in labels]
        atomic_write_text(out / f"{names[scenario]}.md", markdown_table(rows))
        atomic_write_text(out / f"{names[scenario]}.csv", _csv(rows))
        lines += [f"## {scenario}", "", markdown_table(rows), "", "| " + " | ".join(EXTRA_HEADER) + " |",
                  "|" + " --- |" * len(EXTRA_HEADER)]
        lines += ["| " + " | ".join(extra_cells(r)) + " |" for r in rows]
        lines += ["", f"p-values against {campaign.reference_label} (Fisher's exact test on rates, Welch's t-test "
                  "on times of successful episodes):", "", "| method | collisions | at fault | success | time |",
                  "| --- | --- | --- | --- | --- |"]
        reference = episodes[(scenario, campaign.reference_label)]
        for label in labels:
            if label != campaign.reference_label:
                p = comparisons(reference, episodes[(scenario, label)])
                lines.append(f"| {label} | {_p(p['collisions'])} | {_p(p['at_fault'])} | {_p(p['success'])} | "
                             f"{_p(p['time'])} |")
        figures = _figures(out, scenario, names[scenario], labels, episodes, drawings)
        figures += [key_frame_path(out, names[scenario], label, campaign.frame_seed) for label in labels]  # jobs
        lines += [""] + [f"![{f.stem}]({f.name})" for f in figures] + [""]
    lines += ["## Worker memory", "", worker_memory_table(episodes), ""]
    report = out / "report.md"
    atomic_write_text(report, "\n".join(lines))
    return report


def _figures(out: Path, scenario: str, name: str, labels: list[str],
             episodes: dict[tuple[str, str], list[EpisodeMetrics]], drawings: ReportDrawings) -> list[Path]:
    """Speed over time (episodes with a speed series) and box plots (times of successful episodes, closest gaps),
    in files named after ``name`` (``scenario_names``)."""
    cells = {label: episodes[(scenario, label)] for label in labels}
    speeds = {label: [e.speeds_mps for e in runs if e.speeds_mps] for label, runs in cells.items()}
    times = {label: [e.time_s for e in runs if e.success] for label, runs in cells.items()}
    gaps = {label: [e.min_distance_m for e in runs if e.min_distance_m is not None] for label, runs in cells.items()}
    return [drawings.speed_curves(out / f"{name}_speed.png", scenario, speeds),
            drawings.box_plots(out / f"{name}_boxes.png", scenario, times, gaps)]


def _csv(rows: list[RunSummary]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(TABLE_HEADER + EXTRA_HEADER[1:])
    for row in rows:
        writer.writerow(table_cells(row) + extra_cells(row)[1:])
    return buf.getvalue()


def key_frame_path(out: Path, name: str, label: str, seed: int) -> Path:
    """Where the report keeps the key-frame strip of ``label`` on the scenario named ``name`` (``scenario_names``),
    episode ``seed``."""
    return out / f"{name}_{slug(label)}_seed{seed}.png"


def key_frame_png(config: SimulationConfig, seed: int, label: str, drawings: ReportDrawings) -> bytes:
    """The key-frame strip of episode ``seed`` of ``config`` (re-simulated with details kept) as PNG bytes, so that
    a worker process or a Ray worker on another machine can send it back."""
    from riskplan.experiments.experiment import closed_loop_for

    record = closed_loop_for(config).run(seed, keep_details=True)
    return drawings.key_frames(record, config.render, label)


def worker_memory_table(episodes: dict[tuple[str, str], list[EpisodeMetrics]]) -> str:
    """Per worker process: episodes run, resident memory after its first episode, after its warm-up (its first
    episode of the last cell it met: every cell's planner and predictor are built once per process) and after its
    last, and the growth after the warm-up (what a longer campaign would keep adding)."""
    by_worker: dict[int, list[EpisodeMetrics]] = defaultdict(list)
    for runs in episodes.values():
        for e in runs:
            if e.worker_pid is not None and e.worker_rss_mb:
                by_worker[e.worker_pid].append(e)
    if not by_worker:
        return "no memory records"
    rows = ["| worker pid | episodes | RSS first (MB) | RSS after warm-up (MB) | RSS last (MB) | growth after warm-up |",
            "| --- | --- | --- | --- | --- | --- |"]
    for pid, runs in sorted(by_worker.items()):
        runs = sorted(runs, key=lambda e: e.worker_episodes or 0)
        firsts: dict[tuple[str, str], int] = {}
        for i, e in enumerate(runs):
            firsts.setdefault((e.scenario, e.method), i)
        warm_up = max(firsts.values())
        rss = [e.worker_rss_mb for e in runs]
        warm = rss[warm_up]
        rows.append(f"| {pid} | {len(runs)} | {rss[0]:.0f} | {warm:.0f} | {rss[-1]:.0f} | "
                    f"{100 * (rss[-1] - warm) / warm:+.1f} % over {len(rss) - 1 - warm_up} episodes |")
    return "\n".join(rows)

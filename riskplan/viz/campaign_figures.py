"""The figures of a campaign report: speed over time and box plots per scenario, one episode's key-frame strip
as PNG bytes and an episode's Rerun recording as ``.rrd`` bytes (made where the episode ran, so that a worker on
another machine can send them back). They take the numbers and records that ``riskplan.experiments.report`` hands
them; the module is its ``ReportDrawings``."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from riskplan.viz.frames import key_frame_strip
from riskplan.viz.rerun_log import EpisodeLog, write_rrd
from riskplan.viz.style import in_default_style

if TYPE_CHECKING:  # the records and options come in as data; viz needs no experiments code
    from riskplan.experiments.config import RenderConfig
    from riskplan.experiments.records import EpisodeRecord


def key_frames(record: EpisodeRecord, render: RenderConfig, label: str) -> bytes:
    """The key-frame strip of an episode record (made with ``keep_details=True``) as PNG bytes."""
    with tempfile.TemporaryDirectory() as tmp:
        return key_frame_strip(record, Path(tmp) / "strip.png", render, label).read_bytes()


def rerun_recording(episode: EpisodeLog) -> bytes:
    """An episode (``EpisodeLog``) as a Rerun recording, ``.rrd`` bytes."""
    with tempfile.TemporaryDirectory() as tmp:
        return write_rrd(episode, Path(tmp) / "episode.rrd").read_bytes()


@in_default_style
def speed_curves(path: Path, scenario: str, speeds: dict[str, list[list[float]]]) -> Path:
    """Mean ego speed over time per method with its 25-75 % band; ``speeds`` holds per method label the speed
    series (m/s, one per episode, 0.05 s apart) of the episodes that have one (episodes that ended hold no value)."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.5))
    for label, runs in speeds.items():
        if not runs:
            continue
        length = max(map(len, runs))
        table = np.full((len(runs), length), np.nan)
        for i, run in enumerate(runs):
            table[i, : len(run)] = run
        t = 0.05 * np.arange(length)
        counts = np.sum(np.isfinite(table), axis=0)
        keep = counts >= max(1, len(runs) // 4)  # drop the tail that only a few long episodes reach
        with np.errstate(all="ignore"):
            mean = np.nanmean(table, axis=0)
            low, high = np.nanpercentile(table, 25, axis=0), np.nanpercentile(table, 75, axis=0)
        ax.plot(t[keep], mean[keep], label=label)
        ax.fill_between(t[keep], low[keep], high[keep], alpha=0.2)
    ax.set(xlabel="time (s)", ylabel="ego speed (m/s)", title=f"{scenario}: speed over time (mean, 25-75 %)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


@in_default_style
def box_plots(path: Path, scenario: str, times: dict[str, list[float]], gaps: dict[str, list[float]]) -> Path:
    """Per method label: time to goal of the successful episodes (s) and closest gap of all episodes (m)."""
    import matplotlib.pyplot as plt

    labels = list(times)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    columns = ([times[m] or [np.nan] for m in labels], [gaps[m] or [np.nan] for m in labels])
    for ax, data, title in zip(axes, columns, ("time to goal (s), successful", "closest gap (m)")):
        ax.boxplot(data, tick_labels=labels)
        ax.set_title(title, fontsize=10)
        ax.tick_params(axis="x", labelsize=7, rotation=20)
    fig.suptitle(scenario)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path

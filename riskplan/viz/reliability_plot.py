"""Reliability diagram: per confidence bin, the hit rate against the mean confidence of the methods' top modes
(a calibrated method lies on the diagonal), with the bins' sample shares below."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from riskplan.viz.style import in_default_style


@in_default_style
def plot_reliability(curves: Mapping[str, tuple[np.ndarray, np.ndarray, np.ndarray]], edges: np.ndarray,
                     path: Path, title: str = "") -> Path:
    """Write a reliability diagram to ``path``. ``curves``: method label -> (counts ``[B]``, mean confidence
    ``[B]``, hit rate ``[B]``; NaN in empty bins) over the bins of ``edges [B + 1]`` (in [0, 1])."""
    fig, (ax, ax_share) = plt.subplots(2, 1, figsize=(5.2, 6.0), sharex=True, height_ratios=(3, 1),
                                       layout="constrained")
    ax.plot([0, 1], [0, 1], color="0.6", ls="--", lw=1, label="calibrated")
    width = np.diff(edges) / (len(curves) + 1)
    for i, (label, (counts, confidence, accuracy)) in enumerate(curves.items()):
        used = np.asarray(counts) > 0
        line = ax.plot(np.asarray(confidence)[used], np.asarray(accuracy)[used], marker="o", ms=4, label=label)[0]
        share = np.asarray(counts) / max(int(np.sum(counts)), 1)
        ax_share.bar(edges[:-1] + (i + 0.5) * width, share, width=width, align="edge", color=line.get_color())
    ax.set(xlim=(0, 1), ylim=(0, 1), ylabel="hit rate of the top mode")
    ax.set_title(title or "reliability of the top mode's probability", fontsize=10)
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
    ax_share.set(xlabel="probability of the top mode", ylabel="share of samples", xticks=edges)
    ax_share.tick_params(labelsize=7)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path

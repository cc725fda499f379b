"""A map with the junctions ``riskplan scenario new`` can build on, each marked and labelled with its id (the
``--junction`` to give), over the whole road network."""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from riskplan.io import atomic_write_bytes  # noqa: E402
from riskplan.maps.lane_graph import LaneGraph  # noqa: E402
from riskplan.sim.builder import JunctionSummary  # noqa: E402
from riskplan.viz.frames import View, draw_map, panel_size  # noqa: E402
from riskplan.viz.style import in_default_style  # noqa: E402

MARGIN_M = 10.0
MARKER = "#c0392b"


@in_default_style
def plot_junctions(lane_graph: LaneGraph, junctions: list[JunctionSummary], path: str | Path,
                   title: str) -> Path:  # fmt: skip
    """Draw the whole map of ``lane_graph`` with a marker and the id at each of ``junctions`` (net frame, m) to the
    PNG ``path`` (written atomically; parent folders created)."""
    points = np.concatenate([lane.centerline for lane in lane_graph.lanes.values()])
    (x0, y0), (x1, y1) = points.min(axis=0) - MARGIN_M, points.max(axis=0) + MARGIN_M
    view = View(float(x0), float(x1), float(y0), float(y1))
    fig, ax = plt.subplots(figsize=panel_size(view, width=10.0))
    draw_map(ax, lane_graph, view)
    ax.plot([j.x for j in junctions], [j.y for j in junctions], "o", color=MARKER, ms=5, zorder=3)
    for j in junctions:
        ax.annotate(j.id, (j.x, j.y), xytext=(4, 4), textcoords="offset points", fontsize=7, color=MARKER,
                    zorder=4, bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "alpha": 0.8, "lw": 0})
    ax.set_title(title, fontsize=9)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=130, bbox_inches="tight")
    plt.close(fig)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    return atomic_write_bytes(out, buffer.getvalue())

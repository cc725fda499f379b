"""Pictures of multimodal predictions in the style of the paper's qualitative figure: the map around the target
(drivable area, lane centerlines), the target's history and true future, and its top-10 modes coloured by
probability; a grid of examples goes into one PNG."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
import shapely
from matplotlib.colors import PowerNorm
from matplotlib.lines import Line2D
from matplotlib.patches import PathPatch, Polygon as PolygonPatch
from matplotlib.path import Path as MplPath

from riskplan.data.sample import Sample
from riskplan.geometry import world_to_frame
from riskplan.maps.lane_graph import LaneGraph
from riskplan.viz.style import in_default_style

if TYPE_CHECKING:  # the predictions come in as data; viz needs no experiments code
    from riskplan.experiments.prediction_eval.metrics import ModeSet

PROBABILITY_NORM = PowerNorm(gamma=0.5, vmin=0.0, vmax=1.0)
MODE_CMAP = plt.get_cmap("plasma_r")
LANE_COLOURS = plt.get_cmap("tab20").colors


def _polygon_path(poly: shapely.Polygon) -> MplPath:
    """A matplotlib path of a polygon with its holes (even-odd filled)."""
    rings = [np.asarray(poly.exterior.coords)] + [np.asarray(r.coords) for r in poly.interiors]
    codes, verts = [], []
    for ring in rings:
        verts.append(ring)
        codes += [MplPath.MOVETO] + [MplPath.LINETO] * (len(ring) - 2) + [MplPath.CLOSEPOLY]
    return MplPath(np.concatenate(verts), codes)


def _draw_area(ax: plt.Axes, geom: shapely.Geometry) -> None:
    for poly in getattr(geom, "geoms", [geom]):
        if isinstance(poly, shapely.Polygon) and not poly.is_empty:
            ax.add_patch(PathPatch(_polygon_path(poly), facecolor="0.90", edgecolor="0.70", lw=0.5, zorder=0))
        elif hasattr(poly, "geoms"):
            _draw_area(ax, poly)


def _box(x: float, y: float, yaw: float, length: float, width: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    corners = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * [length / 2, width / 2]
    return corners @ np.array([[c, s], [-s, c]]) + [x, y]


def view_extent(sample: Sample, modes: np.ndarray, min_size: float = 30.0, margin: float = 6.0) -> tuple[float, ...]:
    """Square window (xmin, xmax, ymin, ymax) in the target frame holding the history, truth and shown modes."""
    valid = np.asarray(sample.future_valid, dtype=bool)
    pts = np.concatenate([sample.history[:, :2], sample.future[valid, :2], modes.reshape(-1, 2), [[0.0, 0.0]]])
    lo, hi = pts.min(axis=0) - margin, pts.max(axis=0) + margin
    centre, size = (lo + hi) / 2, max(float((hi - lo).max()), min_size)
    return centre[0] - size / 2, centre[0] + size / 2, centre[1] - size / 2, centre[1] + size / 2


@in_default_style
def plot_prediction(
    ax: plt.Axes, sample: Sample, prediction: ModeSet, lane_graph: LaneGraph | None, top_k: int = 10
) -> None:
    """Draw one sample in its target frame: map, neighbours, history, truth and the ``top_k`` likeliest modes."""
    order = np.argsort(-prediction.probabilities, kind="stable")[:top_k]
    modes, probs = prediction.trajectories[order, :, :2], prediction.probabilities[order]
    x0, x1, y0, y1 = extent = view_extent(sample, modes)
    if lane_graph is not None:
        corners = sample.to_world(np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]))
        window = shapely.Polygon(corners).buffer(5.0)
        to_frame = lambda pts: world_to_frame(pts, sample.origin)  # noqa: E731
        _draw_area(ax, shapely.transform(shapely.intersection(lane_graph.drivable_area, window), to_frame))
        for i, lane in enumerate(lane_graph.lanes.values()):
            if lane.line.intersects(window):
                cl = to_frame(lane.centerline)
                ax.plot(cl[:, 0], cl[:, 1], color=LANE_COLOURS[i % len(LANE_COLOURS)], lw=0.8, alpha=0.8, zorder=1)
    length, width = float(sample.meta.get("length", 4.5)), float(sample.meta.get("width", 1.8))
    for nb, ok in zip(sample.neighbours, sample.neighbour_valid):
        if ok[-1]:
            ax.add_patch(PolygonPatch(_box(*nb[-1, :3], 4.5, 1.8), fc="gold", ec="darkgoldenrod", lw=0.6, zorder=2))
    ax.add_patch(PolygonPatch(_box(0.0, 0.0, 0.0, length, width), fc="red", ec="darkred", lw=0.8, zorder=5))
    ax.plot(sample.history[:, 0], sample.history[:, 1], "o-", color="black", ms=2.5, lw=1.5, zorder=6, label="history")
    valid = np.asarray(sample.future_valid, dtype=bool)
    gt = np.vstack([sample.history[-1:, :2], sample.future[valid, :2]])
    ax.plot(gt[:, 0], gt[:, 1], "o--", color="limegreen", ms=3, lw=2.2, zorder=7, label="ground truth")
    rel = probs / probs.max()
    for k in np.argsort(probs):  # likeliest drawn last, on top
        traj = np.vstack([[0.0, 0.0], modes[k]])
        colour = MODE_CMAP(PROBABILITY_NORM(probs[k]))
        ax.plot(traj[:, 0], traj[:, 1], color=colour, lw=0.8 + 1.8 * rel[k], alpha=0.35 + 0.65 * rel[k], zorder=8)
        ax.plot(*traj[-1], "o", color=colour, ms=3, alpha=0.35 + 0.65 * rel[k], zorder=8)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.tick_params(labelsize=6)


@in_default_style
def plot_prediction_grid(
    samples: Sequence[Sample],
    predictions: Sequence[ModeSet],
    lane_graphs: dict[str, LaneGraph],
    path: Path,
    method: str = "",
    captions: Sequence[str] | None = None,
    top_k: int = 10,
    columns: int = 4,
) -> Path:
    """Write a grid of ``plot_prediction`` panels (one per sample, captioned) with a probability colour bar."""
    n = len(samples)
    cols = max(1, min(columns, n))
    rows = max(1, math.ceil(n / cols))
    fig, axes = plt.subplots(
        rows, cols, figsize=(3.6 * cols + 1.0, 3.7 * rows + 0.8), squeeze=False, layout="constrained"
    )
    for i, ax in enumerate(axes.flat):
        if i >= n:
            ax.axis("off")
            continue
        s = samples[i]
        plot_prediction(ax, s, predictions[i], lane_graphs.get(s.map_id), top_k)
        title = f"{s.scene_id.rsplit('/', 1)[-1][-24:]} | {s.agent_id[:10]} | t={s.t0:.1f} s"
        ax.set_title(title + (f"\n{captions[i]}" if captions else ""), fontsize=7)
    handles = [
        Line2D([], [], color="black", marker="o", ms=3, label="history"),
        Line2D([], [], color="limegreen", ls="--", marker="o", ms=3, lw=2, label="ground truth"),
        Line2D([], [], color=MODE_CMAP(PROBABILITY_NORM(0.5)), lw=2, label=f"top-{top_k} predicted modes"),
        PolygonPatch(np.zeros((3, 2)), fc="red", ec="darkred", label="target"),
        PolygonPatch(np.zeros((3, 2)), fc="gold", ec="darkgoldenrod", label="neighbours"),
        PolygonPatch(np.zeros((3, 2)), fc="0.90", ec="0.70", label="drivable area"),
    ]
    fig.legend(handles=handles, loc="outside lower center", fontsize=8, ncol=len(handles), frameon=False)
    mappable = plt.cm.ScalarMappable(norm=PROBABILITY_NORM, cmap=MODE_CMAP)
    cbar = fig.colorbar(mappable, ax=axes, shrink=0.7, pad=0.01)
    cbar.set_label("mode probability", fontsize=8)
    cbar.ax.tick_params(labelsize=7)
    fig.suptitle(f"{method}: top-{top_k} modes in the target's frame (m); lines: lane centerlines", fontsize=10)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path

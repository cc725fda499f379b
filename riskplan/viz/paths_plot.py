"""Plot one agent's TRTP lane pieces, start/end pieces and candidate paths to a PNG (for checking path generation).

Usage: ``python -m riskplan.viz.paths_plot NET.net.xml X Y YAW_DEG SPEED OUT.png`` (SUMO network, agent pose in
the network's coordinates, yaw counter-clockwise from +x in degrees).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from riskplan.geometry import box_corners, frame_to_world
from riskplan.maps.lane_graph import LaneGraph
from riskplan.maps.lane_paths import PathConfig, PathSet, generate_paths
from riskplan.maps.lane_pieces import lane_pieces
from riskplan.viz.style import in_default_style


@in_default_style
def plot_paths(
    lane_graph: LaneGraph, pose: np.ndarray, speed: float, out: str | Path, cfg: PathConfig | None = None,
    future_world: np.ndarray | None = None, margin: float = 20.0,
) -> PathSet:
    """Draw pieces (grey, with ticks at piece ends), start pieces (yellow), end pieces (red), every path (blue, the
    ground-truth one green when ``future_world [F, 2|3]`` is given) and the agent; write ``out``; return the paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from riskplan.maps.lane_paths import path_containing

    cfg = cfg or PathConfig()
    pieces = lane_pieces(lane_graph, cfg.piece_length, cfg.piece_points)
    paths = generate_paths(lane_graph, pose, speed, cfg)
    world = [frame_to_world(p, paths.origin) for p in paths.poses]
    reach = paths.d_max + 2 * cfg.piece_length + margin
    x0, y0 = float(pose[0]), float(pose[1])
    fig, ax = plt.subplots(figsize=(9, 9))
    shown = np.flatnonzero(np.abs(pieces.poses[:, :, :2] - [x0, y0]).max(axis=2).min(axis=1) < reach)
    for p in shown:
        xy = pieces.poses[p, :, :2]
        ax.plot(xy[:, 0], xy[:, 1], color="0.75", lw=1.0, zorder=1)
        ax.plot(*xy[0], marker="|", color="0.6", ms=4, zorder=1)
    for p, colour, w in [(paths.end_piece, "tab:red", 4.0), (np.unique(paths.start_piece), "gold", 6.0)]:
        for q in np.atleast_1d(p):
            xy = pieces.poses[q, :, :2]
            ax.plot(xy[:, 0], xy[:, 1], color=colour, lw=w, alpha=0.8, zorder=2)
    gt = -1
    if future_world is not None:
        fut = np.asarray(future_world, dtype=float)
        gt = path_containing(lane_graph, paths, fut[-1], cfg)
        ax.plot(fut[:, 0], fut[:, 1], "k.--", lw=1, zorder=5, label="future")
    for k, w in enumerate(world):
        ax.plot(w[:, 0], w[:, 1], color="tab:green" if k == gt else "tab:blue", lw=2.5 if k == gt else 0.8,
                alpha=0.9 if k == gt else 0.5, zorder=4 if k == gt else 3)
    box = box_corners(x0, y0, float(pose[2]), 4.5, 1.8)
    ax.plot(*np.vstack([box, box[:1]]).T, "k-", lw=1.5, zorder=6)
    ax.set_title(f"{len(paths)} paths, v = {speed:.1f} m/s, reach [{paths.d_min:.0f}, {paths.d_max:.0f}] m"
                 + (f", gt path {gt}" if future_world is not None else ""))
    ax.set_aspect("equal")
    ax.set_xlim(x0 - reach, x0 + reach)
    ax.set_ylim(y0 - reach, y0 + reach)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return paths


if __name__ == "__main__":
    from riskplan.maps.sumo_adapter import load_sumo_net

    net, x, y, yaw, v, png = sys.argv[1:7]
    plot_paths(load_sumo_net(net), np.array([float(x), float(y), np.deg2rad(float(yaw))]), float(v), png)

"""A scenario at a glance: the map around the junction, the ego's route from its start to its goal, every traffic
route (one colour per group, a thick stretch where its first vehicle may depart, or a dot at a fixed depart
position) and the conflict points where a
traffic route meets the ego's."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from shapely.geometry import LineString, Point  # noqa: E402
from shapely.ops import nearest_points, substring  # noqa: E402

from riskplan.maps.sumo_adapter import load_sumo_net  # noqa: E402
from riskplan.sim.builder import lane_route_for_edges, meeting_point  # noqa: E402
from riskplan.sim.scenario import ScenarioSpec  # noqa: E402
from riskplan.viz.frames import EGO, View, draw_map, panel_size  # noqa: E402
from riskplan.viz.style import in_default_style  # noqa: E402

GROUP_COLOURS = plt.get_cmap("tab10").colors[1:]
MARGIN_M = 12.0


@in_default_style
def plot_scenario(spec: ScenarioSpec, path: str | Path) -> Path:
    """Draw ``spec`` to the PNG ``path`` (written atomically; parent folders created)."""
    graph = load_sumo_net(spec.net_path)
    ego_lanes = graph.route(spec.ego.lane, spec.goal.lane)
    ego_line = LineString(graph.route_centerline(ego_lanes))
    start_lane = graph[spec.ego.lane]
    start_xy = start_lane.pose_at(spec.ego.pos if spec.ego.pos >= 0 else start_lane.length + spec.ego.pos)[:2]
    goal_xy = graph[spec.goal.lane].pose_at(spec.goal.distance)[:2]
    start_s, goal_s = ego_line.project(Point(start_xy)), ego_line.project(Point(goal_xy))
    drawn = [np.asarray(substring(ego_line, start_s, goal_s).coords)]
    routes, conflicts = [], []
    for colour, group in zip(GROUP_COLOURS * 3, spec.traffic):
        for choice in group.routes:
            line = LineString(graph.route_centerline(lane_route_for_edges(graph, choice.edges)))
            point = meeting_point(ego_line, line)
            closest = Point(point) if point else nearest_points(line, ego_line)[0]  # routes that only pass by
            end = line.project(closest) + 10.0
            route = np.asarray(substring(line, group.depart_pos[0], end).coords)
            departs = np.asarray(substring(line, *group.depart_pos).coords)
            routes.append((group.name, colour, route, departs))
            drawn.append(route)
            if point:
                conflicts.append(point)
    pts = np.concatenate(drawn)
    (x0, y0), (x1, y1) = pts.min(axis=0) - MARGIN_M, pts.max(axis=0) + MARGIN_M
    view = View(float(x0), float(x1), float(y0), float(y1))
    fig, ax = plt.subplots(figsize=panel_size(view, width=7.0))
    draw_map(ax, graph, view)
    ax.plot(*drawn[0].T, color=EGO, lw=2.5, label="ego route", zorder=3)
    ax.plot(*start_xy, "o", color=EGO, ms=8, zorder=4)
    ax.plot(*goal_xy, "*", color=EGO, ms=14, zorder=4, label="goal")
    labelled = set()
    for name, colour, route, departs in routes:
        ax.plot(*route.T, color=colour, lw=1.4, ls="--", zorder=2, label=None if name in labelled else name)
        if len(departs) > 1 and np.ptp(departs, axis=0).max() > 0.5:
            ax.plot(*departs.T, color=colour, lw=5, alpha=0.6, solid_capstyle="butt", zorder=2)
        else:  # a fixed depart position (the builder varies the depart time instead)
            ax.plot(*route[0], "o", color=colour, ms=6, zorder=2)
        ax.annotate("", xy=route[-1], xytext=route[-2], arrowprops={"arrowstyle": "->", "color": colour}, zorder=2)
        labelled.add(name)
    if conflicts:
        ax.plot(*np.array(conflicts).T, "X", color="#c0392b", ms=9, zorder=5, label="conflict point")
    ax.legend(loc="best", fontsize=7, framealpha=0.85)
    ax.set_title(f"{spec.name}: {spec.description}", fontsize=8, wrap=True)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp.png")
    fig.savefig(tmp, dpi=130, bbox_inches="tight")
    plt.close(fig)
    tmp.replace(out)
    return out

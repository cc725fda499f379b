"""Pictures of a closed-loop episode in the style of the paper's Fig. 1: lanes, the ego and other vehicles as
boxes, the ego's planned trajectory, predicted modes (opacity ~ probability) and the risk field as a heat map.

``draw_map`` paints what never changes; ``draw_step`` adds one instant and returns its artists, so an animation
can remove them and draw the next instant on the same map. ``key_frame_strip`` writes a row of instants as PNG.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import shapely  # noqa: E402
from matplotlib.artist import Artist  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap, to_rgba_array  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402

from riskplan.maps.lane_graph import LaneGraph  # noqa: E402
from riskplan.risk.field import RiskParameters, field_over_grid  # noqa: E402
from riskplan.sim.collision import VehicleBox  # noqa: E402
from riskplan.viz.style import RISK_MAX, in_default_style  # noqa: E402

if TYPE_CHECKING:  # the records and options come in as data; viz needs no experiments code
    from riskplan.experiments.config import RenderConfig
    from riskplan.experiments.records import EpisodeRecord, StepRecord

BACKGROUND = "#e9ecef"
ROAD = "#c3c7cc"
JUNCTION = "#b8bcc2"
LANE_MARK = "#ffffff"
EGO = "#1f5fbf"
OTHER = "#f0a030"
OTHER_EDGE = "#7a4a00"
PREDICTION = "#c0392b"
REFERENCE = "#1f5fbf"
# Transparent at zero risk, then yellow -> orange -> dark red.
RISK_CMAP = LinearSegmentedColormap.from_list(
    "risk", [(1.0, 0.95, 0.4, 0.0), (1.0, 0.75, 0.2, 0.45), (0.9, 0.3, 0.1, 0.7), (0.55, 0.0, 0.05, 0.85)]
)
CAR_PAD = 5.0  # m around a nearby vehicle's centre kept in view
VIEW_PAD_M = 20.0  # lanes this far outside the view are still drawn (their edges stay outside the picture)


@dataclass(frozen=True)
class View:
    """The world rectangle a picture shows."""

    x0: float
    x1: float
    y0: float
    y1: float

    @property
    def aspect(self) -> float:
        return (self.y1 - self.y0) / (self.x1 - self.x0)


def nearby_vehicles(record: EpisodeRecord, radius: float) -> np.ndarray:
    """Box centres ``[K, 2]`` of the other vehicles whenever they were within ``radius`` m of the ego (the traffic
    the ego dealt with: in the merge it comes from 30-45 m up the main road, outside the route's margin)."""
    points = [(b.x, b.y) for s in record.steps for b in (s.vehicles or [])
              if np.hypot(b.x - s.ego_box.x, b.y - s.ego_box.y) <= radius]  # fmt: skip
    return np.array(points, dtype=float).reshape(-1, 2)


def episode_view(record: EpisodeRecord, margin: float, context: float = 0.0) -> View:
    """The ego's route to its goal and the path it drove, plus ``margin`` metres, widened to the vehicles that came
    within ``context`` m of the ego (plus a car length), kept inside the map (so every episode of a scenario frames
    the same junction, however short)."""
    path = record.ego_path()
    if record.reference is not None:
        ref = record.reference
        goal = ref.length if record.goal_theta is None else record.goal_theta
        path = np.vstack([path, ref.xy[ref.theta <= goal]])
    x0, y0 = path.min(axis=0) - margin
    x1, y1 = path.max(axis=0) + margin
    near = nearby_vehicles(record, context) if context > 0 else np.zeros((0, 2))
    if len(near):
        x0, y0 = np.minimum([x0, y0], near.min(axis=0) - CAR_PAD)
        x1, y1 = np.maximum([x1, y1], near.max(axis=0) + CAR_PAD)
    if record.lane_graph is not None:
        mx0, my0, mx1, my1 = record.lane_graph.bounds
        pad = 2.0 + max(lane.width for lane in record.lane_graph.lanes.values())  # centerline bounds -> road edge
        x0, y0, x1, y1 = max(x0, mx0 - pad), max(y0, my0 - pad), min(x1, mx1 + pad), min(y1, my1 + pad)
    return View(float(x0), float(x1), float(y0), float(y1))


def _fill_geometry(ax: Axes, geometry: shapely.Geometry, color: str, zorder: float) -> None:
    for poly in getattr(geometry, "geoms", [geometry]):
        if poly.is_empty or poly.geom_type != "Polygon":
            continue
        ax.add_patch(PolygonPatch(np.asarray(poly.exterior.coords), closed=True, facecolor=color, edgecolor="none",
                                  zorder=zorder))  # fmt: skip
        for hole in poly.interiors:
            ax.add_patch(PolygonPatch(np.asarray(hole.coords), closed=True, facecolor=BACKGROUND, edgecolor="none",
                                      zorder=zorder))  # fmt: skip


def draw_map(ax: Axes, lane_graph: LaneGraph, view: View, reference_xy: np.ndarray | None = None) -> None:
    """Road surface from the lane polygons (junction lanes a shade darker), solid road edges, dashed lane
    dividers, and the ego's reference path."""
    ax.set_facecolor(BACKGROUND)
    around = shapely.box(view.x0 - VIEW_PAD_M, view.y0 - VIEW_PAD_M, view.x1 + VIEW_PAD_M, view.y1 + VIEW_PAD_M)
    lanes = [lane for lane in lane_graph.lanes.values() if lane.line.intersects(around)]  # a town: the part in view
    polygons = {lane.id: lane.line.buffer(lane.width / 2.0, cap_style="flat") for lane in lanes}
    road = shapely.union_all(list(polygons.values()))
    _fill_geometry(ax, shapely.union_all([polygons[la.id] for la in lanes if not la.is_junction]), ROAD, 0.0)
    junction = [polygons[la.id] for la in lanes if la.is_junction]
    if junction:
        _fill_geometry(ax, shapely.union_all(junction), JUNCTION, 0.1)
    for boundary in _lines(road.boundary):
        ax.plot(boundary[:, 0], boundary[:, 1], color=LANE_MARK, lw=1.4, zorder=0.2)
    inner = road.buffer(-0.3)
    for lane in lanes:
        if lane.is_junction:
            continue
        for xy in _lines(lane.line.offset_curve(lane.width / 2.0)):
            if len(xy) > 1 and inner.contains(shapely.Point(xy[len(xy) // 2])):  # between two lanes, not the edge
                ax.plot(xy[:, 0], xy[:, 1], color=LANE_MARK, lw=0.9, ls=(0, (5, 5)), zorder=0.2)
    if reference_xy is not None:
        ax.plot(reference_xy[:, 0], reference_xy[:, 1], color=REFERENCE, lw=1.0, ls=":", alpha=0.6, zorder=0.3)
    ax.set_xlim(view.x0, view.x1)
    ax.set_ylim(view.y0, view.y1)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def _lines(geometry: shapely.Geometry) -> list[np.ndarray]:
    """Coordinates of every line in a (multi)line geometry."""
    return [np.asarray(g.coords) for g in getattr(geometry, "geoms", [geometry]) if not g.is_empty]


def legend_handles(render: RenderConfig) -> list[Artist]:
    """Legend entries for what ``draw_step`` draws."""
    risk = "risk field (max over the horizon)"
    if render.risk_view == "step":
        risk = f"risk field (planner stage {render.risk_step})"
    return [
        PolygonPatch(np.zeros((3, 2)), facecolor=EGO, edgecolor="#0b2a5c", label="ego"),
        Line2D([], [], color=EGO, lw=2.0, marker="o", markersize=3, label="ego plan (4 s, dots every 0.5 s)"),
        PolygonPatch(np.zeros((3, 2)), facecolor=OTHER, edgecolor=OTHER_EDGE, label="other vehicles"),
        Line2D([], [], color=PREDICTION, lw=1.2, marker="o", markersize=3, label="predicted modes (opacity ~ p)"),
        PolygonPatch(np.zeros((3, 2)), facecolor=RISK_CMAP(0.6), edgecolor="none", label=risk),
        Line2D([], [], color=REFERENCE, lw=1.0, ls=":", label="reference path"),
    ]


def risk_image(params: RiskParameters, config, view: View, resolution: float, stage: int | None) -> np.ndarray:
    """Field values ``[H, W]`` over the view: at planner ``stage``, or the maximum over the horizon (None)."""
    xs = np.arange(view.x0, view.x1 + resolution, resolution)
    ys = np.arange(view.y0, view.y1 + resolution, resolution)
    return field_over_grid(params, xs, ys, config, stage)


def _box_artists(ax: Axes, box: VehicleBox, face: str, edge: str, zorder: float, alpha: float = 1.0) -> list[Artist]:
    corners = box.corners()
    patch = PolygonPatch(corners, closed=True, facecolor=face, edgecolor=edge, lw=1.0, alpha=alpha, zorder=zorder)
    ax.add_patch(patch)
    front = ax.plot(corners[[0, 3], 0], corners[[0, 3], 1], color=edge, lw=2.0, alpha=alpha, zorder=zorder + 0.01)
    return [patch, *front]


def _prediction_artists(ax: Axes, trajectories: np.ndarray, probabilities: np.ndarray) -> list[Artist]:
    """An agent's modes ``[K, T, 2+]`` as one line collection and one scatter of their end points, each mode's
    opacity growing with its probability relative to the most likely one (two artists, not two per mode: a frame
    of a TRTP episode holds hundreds of modes)."""
    top = probabilities.max()
    alpha = 0.15 + 0.85 * probabilities / top if top > 0 else np.full(len(probabilities), 0.5)
    colours = np.tile(to_rgba_array(PREDICTION), (len(probabilities), 1))
    colours[:, 3] = alpha
    lines = LineCollection([traj[:, :2] for traj in trajectories], colors=colours, linewidths=1.2, zorder=2)
    ends = ax.scatter(trajectories[:, -1, 0], trajectories[:, -1, 1], s=8, c=colours, zorder=2)
    return [ax.add_collection(lines), ends]


def draw_step(ax: Axes, record: EpisodeRecord, index: int, render: RenderConfig, view: View,
              label: str | None = None) -> list[Artist]:  # fmt: skip
    """Everything of step ``index`` on top of the map: risk heat map, predictions, vehicles, ego and its plan."""
    step: StepRecord = record.steps[index]
    artists: list[Artist] = []
    if step.risk_params is not None and record.risk_config is not None:
        stage = render.risk_step if render.risk_view == "step" else None
        field = risk_image(step.risk_params, record.risk_config, view, render.grid_resolution_m, stage)
        artists.append(ax.imshow(field, origin="lower", extent=(view.x0, view.x1, view.y0, view.y1), cmap=RISK_CMAP,
                                 vmin=0.0, vmax=RISK_MAX, interpolation="bilinear", zorder=0.5))  # fmt: skip
    for prediction in (step.predictions or {}).values():
        artists += _prediction_artists(ax, prediction.trajectories, prediction.probabilities)
    for box in step.vehicles or []:
        artists += _box_artists(ax, box, OTHER, OTHER_EDGE, 3)
        if view.x0 <= box.x <= view.x1 and view.y0 <= box.y <= view.y1:
            artists.append(ax.annotate(box.id, (box.x, box.y), xytext=(0, 7), textcoords="offset points", ha="center",
                                       fontsize=6, color=OTHER_EDGE, zorder=5, annotation_clip=True))  # fmt: skip
    if step.plan_states is not None:
        plan = step.plan_states
        artists += ax.plot(plan[:, 0], plan[:, 1], color=EGO, lw=2.0, alpha=0.9, zorder=4)
        artists.append(ax.scatter(plan[::10, 0], plan[::10, 1], s=6, color=EGO, zorder=4))
    artists += _box_artists(ax, step.ego_box, EGO, "#0b2a5c", 4.5)
    if record.collision is not None and index == len(record.steps) - 1:
        artists.append(ax.scatter(record.collision.x, record.collision.y, s=220, marker="*", color="#ff1744",
                                  edgecolor="black", zorder=6))  # fmt: skip
    text = f"t = {step.t:.1f} s   v = {step.ego_state[4]:.1f} m/s   {step.status}"
    box_style = dict(boxstyle="round,pad=0.3", facecolor="white", alpha=0.85, edgecolor="none")
    artists.append(ax.text(0.02, 0.98, f"{label}  {text}" if label else text, transform=ax.transAxes, ha="left",
                           va="top", fontsize=8, zorder=7, bbox=box_style))  # fmt: skip
    return artists


def key_frame_indices(record: EpisodeRecord, count: int) -> list[int]:
    """``count`` step indices spread from the first to the last step, the closest approach to another vehicle
    replacing the nearest inner one (the instant a reader wants to see)."""
    n = len(record.steps)
    indices = [int(round(i)) for i in np.linspace(0, n - 1, min(count, n))]
    gaps = np.array([s.min_distance for s in record.steps])
    closest = int(np.argmin(gaps))
    if len(indices) >= 3 and np.isfinite(gaps[closest]) and closest not in indices:
        nearest_inner = min(range(1, len(indices) - 1), key=lambda k: abs(indices[k] - closest))
        indices[nearest_inner] = closest
    return sorted(set(indices))


def panel_size(view: View, width: float = 4.2) -> tuple[float, float]:
    """Figure inches of one panel at the view's aspect ratio (height bounded so tall views stay readable)."""
    return width, float(np.clip(width * view.aspect, 2.0, 1.6 * width))


def episode_title(record: EpisodeRecord, method: str) -> str:
    """One line naming the scenario, method, seed and how the episode ended."""
    ending = record.outcome
    if record.collision is not None:
        ending = f"collision with {record.collision.other_id}"
    return f"{record.scenario}  |  {method}  |  seed {record.seed}  |  {ending} at {record.t_end:.1f} s"


@in_default_style
def key_frame_strip(record: EpisodeRecord, path: str | Path, render: RenderConfig, method: str) -> Path:
    """A row of ``render.key_frames`` instants of the episode (like the paper's (a)-(d) panels) as a PNG."""
    if record.lane_graph is None:
        raise ValueError("the record has no lane graph; re-simulate with keep_details=True")
    view = episode_view(record, render.margin_m, render.context_m)
    indices = key_frame_indices(record, render.key_frames)
    w, h = panel_size(view)
    fig, axes = plt.subplots(1, len(indices), figsize=(w * len(indices), h + 0.5), squeeze=False)
    reference = record.reference.xy if record.reference is not None else None
    for n, (ax, index) in enumerate(zip(axes[0], indices)):
        draw_map(ax, record.lane_graph, view, reference)
        draw_step(ax, record, index, render, view, label=f"({chr(ord('a') + n)})")
    fig.suptitle(episode_title(record, method), fontsize=10)
    fig.legend(handles=legend_handles(render), loc="lower center", ncol=6, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130, facecolor="white")
    plt.close(fig)
    return path

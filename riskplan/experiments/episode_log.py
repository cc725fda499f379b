"""An episode record made with ``keep_details=True`` as plain arrays and dicts (the layout of
``riskplan.viz.rerun_log.EpisodeLog``), for viewers outside the project such as Rerun.

The map and the risk grid cover the ego's path plus ``render.margin_m``, the grid every ``render.animation_grid_m``
metres; the risk field of each step is the one its plan was made against, shown as ``render.risk_view`` says (as in
the pictures).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import shapely

from riskplan.experiments.config import RenderConfig
from riskplan.experiments.records import EpisodeRecord, StepRecord
from riskplan.planning.base import SAFETY_STATUSES, SOLVER_FALLBACKS
from riskplan.risk.field import field_over_grid


def _rings(geometry: shapely.Geometry) -> list[np.ndarray]:
    """Exterior and interior rings ``[Q, 2]`` of every polygon in ``geometry``."""
    rings = []
    for polygon in getattr(geometry, "geoms", [geometry]):
        if polygon.geom_type == "Polygon" and not polygon.is_empty:
            rings += [np.asarray(polygon.exterior.coords)] + [np.asarray(r.coords) for r in polygon.interiors]
    return rings


def _step_log(step: StepRecord, risk: np.ndarray | None) -> dict[str, Any]:
    scalars = {"speed_mps": float(step.ego_state[4]), "min_distance_m": step.min_distance, "ttc_s": step.ttc_s,
               "progress_m": step.theta, "planner_time_s": step.planner_time_s,
               "safety_replaced": float(step.status in SAFETY_STATUSES),
               "solver_fallback": float(step.status in SOLVER_FALLBACKS)}  # fmt: skip
    return {
        "t": step.t,
        "ego": step.ego_box.corners(),
        "vehicles": {box.id: box.corners() for box in step.vehicles or []},
        "modes": {aid: (p.trajectories[:, :, :2], p.probabilities) for aid, p in (step.predictions or {}).items()},
        "plan": None if step.plan_states is None else step.plan_states[:, :2],
        "risk": risk,
        "status": step.status,
        "scalars": scalars,
    }


def episode_log(record: EpisodeRecord, render: RenderConfig) -> dict[str, Any]:
    """The record as an ``EpisodeLog`` dict."""
    margin_m, resolution_m = render.margin_m, render.animation_grid_m
    stage = render.risk_step if render.risk_view == "step" else None
    path = record.ego_path()
    (x0, y0), (x1, y1) = path.min(axis=0) - margin_m, path.max(axis=0) + margin_m
    xs, ys = np.arange(x0, x1 + resolution_m, resolution_m), np.arange(y0, y1 + resolution_m, resolution_m)
    lanes, road = {}, []
    if record.lane_graph is not None:
        area = shapely.box(x0, y0, x1, y1)
        lanes = {lid: lane.centerline for lid, lane in record.lane_graph.lanes.items() if lane.line.intersects(area)}
        road = _rings(record.lane_graph.drivable_area.intersection(area))
    steps = []
    for step in record.steps:
        risk = None
        if step.risk_params is not None and record.risk_config is not None:
            risk = field_over_grid(step.risk_params, xs, ys, record.risk_config, stage)
        steps.append(_step_log(step, risk))
    return {
        "name": f"{record.scenario} {record.predictor} seed {record.seed}",
        "lanes": lanes,
        "road": road,
        "reference": None if record.reference is None else record.reference.xy,
        "risk_xs": xs,
        "risk_ys": ys,
        "steps": steps,
    }

"""nuPlan's closed-loop score of one episode (nuplan-devkit, ``config/common/simulation_metric/``): the product of
the multipliers (no at-fault collision, drivable-area compliance, driving-direction compliance, making progress)
times the weighted average of progress relative to the expert (weight 5), time to collision within bound (5),
speed-limit compliance (4) and comfort (2). Each part is a function of plain arrays so that it can be checked on
hand-worked cases; ``nuplan_scores`` takes them from an episode record."""

from __future__ import annotations

import math

import numpy as np
import shapely

from riskplan.experiments.metrics import (
    TTC_THRESHOLD_S,
    ResultModel,
    comfort_violations,
)
from riskplan.experiments.records import EpisodeRecord
from riskplan.maps.lane_graph import LaneGraph
from riskplan.sim.collision import Collision

WEIGHTS = {"progress": 5.0, "ttc": 5.0, "speed_limit": 4.0, "comfort": 2.0}
DRIVABLE_TOLERANCE_M = 0.3  # a corner farther than this outside the drivable area fails the episode
WRONG_WAY_WINDOW_S = 1.0
WRONG_WAY_FULL_M, WRONG_WAY_HALF_M = 2.0, 6.0  # wrong-way progress in one window: below -> 1, below -> 0.5, else 0
PROGRESS_FLOOR_M = 2.0  # progress below this counts as this much (a standing expert does not divide by zero)
MAKING_PROGRESS_RATIO = 0.2
OVERSPEED_SCALE_M_S = 2.23  # speed-limit compliance: 1 - overspeed integral / (this x duration)
LANE_SEARCH_M = 3.0


class NuplanScores(ResultModel):
    """The parts of the score (each in [0, 1]) and the score itself."""

    no_at_fault_collision: float
    drivable_area: float
    driving_direction: float
    making_progress: float
    progress: float
    ttc: float
    speed_limit: float
    comfort: float
    score: float


def at_fault_multiplier(collision: Collision | None) -> float:
    """0 for a collision the ego is to blame for (every other agent in these worlds is a road user: nuPlan's 0.5
    for static objects has no case here), else 1."""
    return 0.0 if collision is not None and collision.at_fault else 1.0


def drivable_area_multiplier(corners: np.ndarray, area: shapely.Geometry) -> float:
    """0 when any of the ego's box corners ``[S, 4, 2]`` is more than ``DRIVABLE_TOLERANCE_M`` outside ``area``."""
    points = shapely.points(np.asarray(corners, dtype=float).reshape(-1, 2))
    return 0.0 if float(shapely.distance(area, points).max()) > DRIVABLE_TOLERANCE_M else 1.0


def driving_direction_multiplier(progress_along_lane: np.ndarray, dt: float) -> float:
    """From the ego's progress along its lane's direction each step ``[S]`` (m; negative: the wrong way): the
    most negative net progress over the trailing ``WRONG_WAY_WINDOW_S`` up to any step (samples ``k - n .. k``,
    fewer at the start, as nuPlan sums them), below 2 m -> 1, below 6 m -> 0.5, else 0."""
    p = np.asarray(progress_along_lane, dtype=float)
    if len(p) == 0:
        return 1.0
    n = max(1, int(round(WRONG_WAY_WINDOW_S / dt)))
    total = np.concatenate([[0.0], np.cumsum(p)])
    k = np.arange(len(p))
    sums = total[k + 1] - total[np.maximum(k - n, 0)]
    wrong = max(0.0, -float(sums.min()))
    return 1.0 if wrong < WRONG_WAY_FULL_M else 0.5 if wrong < WRONG_WAY_HALF_M else 0.0


def lane_progress(graph: LaneGraph, positions: np.ndarray) -> np.ndarray:
    """Each step's displacement ``positions[k+1] - positions[k]`` along the direction of the lane it starts on
    ``[S-1]`` (m). Of the lanes within ``LANE_SEARCH_M``, the one best aligned with the motion: where lanes overlap
    (junctions) a lane the ego drives along exists, and only driving against every lane there is the wrong way;
    0 off every lane."""
    pos = np.asarray(positions, dtype=float)
    out = np.zeros(max(len(pos) - 1, 0))
    for k in range(len(out)):
        step = pos[k + 1] - pos[k]
        if not np.any(step):
            continue
        matches = graph.lanes_near(*pos[k], None, max_distance=LANE_SEARCH_M)
        headings = [graph[m.lane_id].pose_at(m.s)[2] for m in matches]
        along = [step[0] * math.cos(h) + step[1] * math.sin(h) for h in headings]
        out[k] = max(along, default=0.0)
    return out


def progress_score(ego_m: float, expert_m: float) -> float:
    """``min(1, max(ego, 2 m) / max(expert, 2 m))``."""
    return min(1.0, max(ego_m, PROGRESS_FLOOR_M) / max(expert_m, PROGRESS_FLOOR_M))


def ttc_score(ttcs: np.ndarray) -> float:
    """1 when the time to collision stayed above 0.95 s at every step (inf where the ego stood), else 0."""
    t = np.asarray(ttcs, dtype=float)
    return 1.0 if len(t) == 0 or float(t.min()) > TTC_THRESHOLD_S else 0.0


def speed_limit_score(speeds: np.ndarray, limits: np.ndarray, dt: float) -> float:
    """``max(0, 1 - sum(max(0, v - limit)) dt / (2.23 m/s x duration))`` over steps of ``dt`` seconds."""
    v, lim = np.asarray(speeds, dtype=float), np.asarray(limits, dtype=float)
    if len(v) == 0:
        return 1.0
    overspeed = float(np.maximum(v - lim, 0.0).sum()) * dt
    return max(0.0, 1.0 - overspeed / (OVERSPEED_SCALE_M_S * len(v) * dt))


def combined_score(multipliers: list[float], scores: dict[str, float]) -> float:
    """Product of the multipliers times the ``WEIGHTS``-weighted average of the scores."""
    average = sum(WEIGHTS[k] * scores[k] for k in WEIGHTS) / sum(WEIGHTS.values())
    return float(np.prod(multipliers)) * average


def driven_progress(record: EpisodeRecord) -> float:
    """How far the ego got along its reference (m): from its first arc length to the goal's when it reached the
    goal (the step that got there has no record of its own), else to the farthest recorded."""
    thetas = [s.theta for s in record.steps if math.isfinite(s.theta)]
    if not thetas:
        return 0.0
    end = record.goal_theta if record.outcome == "success" and record.goal_theta is not None else max(thetas)
    return end - thetas[0]


def nuplan_scores(record: EpisodeRecord, expert_progress_m: float, speed_limits: np.ndarray,
                  graph: LaneGraph) -> NuplanScores:
    """The score of one episode against the expert's progress along the same reference (m), with the road's speed
    limit at every step ``[S]`` (m/s)."""
    dt = record.steps[1].t - record.steps[0].t if len(record.steps) > 1 else 0.05
    states = np.array([s.ego_state for s in record.steps] + [record.final_ego_state])
    corners = np.array([s.ego_box.corners() for s in record.steps])
    centres = np.array([[s.ego_box.x, s.ego_box.y] for s in record.steps])
    ego_m = driven_progress(record)
    parts = {
        "no_at_fault_collision": at_fault_multiplier(record.collision),
        "drivable_area": drivable_area_multiplier(corners, graph.drivable_area),
        "driving_direction": driving_direction_multiplier(lane_progress(graph, centres), dt),
        "making_progress": 1.0 if progress_score(ego_m, expert_progress_m) >= MAKING_PROGRESS_RATIO else 0.0,
        "progress": progress_score(ego_m, expert_progress_m),
        "ttc": ttc_score(np.array([s.ttc_s for s in record.steps])),
        "speed_limit": speed_limit_score(states[:-1, 4], speed_limits, dt),
        "comfort": 0.0 if comfort_violations(states, dt) else 1.0,
    }
    multipliers = [parts[k] for k in ("no_at_fault_collision", "drivable_area", "driving_direction",
                                      "making_progress")]
    return NuplanScores(**parts, score=combined_score(multipliers, parts))

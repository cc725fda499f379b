"""Hand-made episode records and episode lines for the metrics and results tests (no simulator involved)."""

from __future__ import annotations

import numpy as np

from riskplan.experiments.metrics import EpisodeMetrics
from riskplan.experiments.records import EpisodeRecord, StepRecord
from riskplan.sim.collision import VehicleBox


def step(t: float, x: float, status: str = "solved", gap: float = 10.0, planner_time: float = 0.02) -> StepRecord:
    """An ego step at (x, 0) heading +x, with the given status, nearest-vehicle gap and planner time."""
    ego = np.array([x, 0.0, 0.0, 0.0, 2.0])
    box = VehicleBox("ego", x, 0.0, 0.0, 2.0, 4.5, 1.8)
    return StepRecord(t=t, ego_state=ego, ego_box=box, control=np.zeros(2), status=status,
                      solve_time_s=planner_time / 2, planner_time_s=planner_time, predict_time_s=None,
                      min_distance=gap)  # fmt: skip


def episode_line(seed: int, outcome: str, time_s: float, speed: float, scenario: str = "merge") -> EpisodeMetrics:
    """An episodes.jsonl line with chosen outcome, time and average speed."""
    collision = None
    if outcome == "collision":
        collision = {"other_id": "v1", "t": time_s, "x": 1.0, "y": 2.0, "ego_speed": 3.0, "other_speed": 0.0,
                     "who_moved": "ego"}  # fmt: skip
    return EpisodeMetrics(
        scenario=scenario, method="CSP + MPCC", predictor="csp", seed=seed, outcome=outcome,
        success=outcome == "success", collision=collision, time_s=time_s,
        time_to_goal_s=time_s if outcome == "success" else None, distance_m=speed * time_s, avg_speed_mps=speed,
        min_distance_m=1.0, status_counts={"solved": 10, "brake": 1}, fallbacks=1, steps=11,
        planner_time_median_s=0.02, planner_time_p95_s=0.03, solve_times_s=[0.01] * 11, planner_times_s=[0.02] * 11,
    )  # fmt: skip


def straight_record(outcome: str = "success") -> EpisodeRecord:
    """Three steps of 0.5 s from x = 0 to x = 3 (1 m per step); gaps 5, 3, 4 m, final gap 2.5 m."""
    steps = [step(0.0, 0.0, "solved", 5.0, 0.01), step(0.5, 1.0, "shifted", 3.0, 0.03),
             step(1.0, 2.0, "brake", 4.0, 0.02)]  # fmt: skip
    return EpisodeRecord(scenario="merge", predictor="csp", seed=7, outcome=outcome, t_end=1.5,
                         final_ego_state=np.array([3.0, 0.0, 0.0, 0.0, 2.0]), final_min_distance=2.5, steps=steps)

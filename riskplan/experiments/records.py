"""What one closed-loop episode leaves behind: a record per step (for metrics and pictures) and the outcome.

The runner fills these; metrics and rendering only read them, so both can be tested on hand-made records.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from riskplan.maps.lane_graph import LaneGraph
from riskplan.maps.reference_path import ReferencePath
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import RiskFieldConfig, RiskParameters
from riskplan.sim.collision import Collision, VehicleBox
from riskplan.sim.traffic import Insertion

OUTCOMES = ("success", "collision", "timeout")


@dataclass
class StepRecord:
    """One control step at time ``t``: the ego state the plan started from, the applied control, planner status
    and timings, the distance to the nearest vehicle; plans, risk fields, boxes and predictions when details are
    kept."""

    t: float
    ego_state: np.ndarray  # [5] x, y, yaw, delta, v
    ego_box: VehicleBox
    control: np.ndarray  # [2] delta_dot, a
    status: str
    solve_time_s: float  # the solver's own time (Plan.solve_time_s)
    planner_time_s: float  # wall time of MPCCPlanner.plan (what the loop waits for)
    predict_time_s: float | None  # wall time of the prediction made this step; None when the last one was reused
    min_distance: float  # ego box to the nearest other box (inf when alone)
    ttc_s: float = float("inf")  # constant-velocity time to collision (nuPlan's projection; inf: none within 3 s)
    theta: float = float("nan")  # the ego's arc length along the reference [m]
    backend: str | None = None  # the solver that answered (Plan.meta["backend"]: ipopt, acados, ipopt_fallback)
    plan_states: np.ndarray | None = None  # [N+1, 6]
    risk_params: RiskParameters | None = None  # the risk field the plan was made against
    vehicles: list[VehicleBox] | None = None
    predictions: dict[str, AgentPrediction] | None = None


@dataclass
class EpisodeRecord:
    """A finished episode: its steps, the ego state after the last step, how it ended, and the map, reference
    path and risk-field shape the pictures are drawn with."""

    scenario: str
    predictor: str
    seed: int
    outcome: str  # one of OUTCOMES
    t_end: float
    final_ego_state: np.ndarray
    final_min_distance: float
    steps: list[StepRecord] = field(default_factory=list)
    collision: Collision | None = None  # at t_end
    lane_graph: LaneGraph | None = None
    reference: ReferencePath | None = None
    goal_theta: float | None = None  # arc length along the reference where the goal is reached
    risk_config: RiskFieldConfig | None = None
    insertions: list[Insertion] = field(default_factory=list)  # every vehicle due by the end, when SUMO inserted it

    def __post_init__(self) -> None:
        if self.outcome not in OUTCOMES:
            raise ValueError(f"outcome must be one of {OUTCOMES}, got {self.outcome!r}")

    def ego_path(self) -> np.ndarray:
        """Ego positions ``[S + 1, 2]`` at every step start and after the last step."""
        return np.array([s.ego_state[:2] for s in self.steps] + [self.final_ego_state[:2]])

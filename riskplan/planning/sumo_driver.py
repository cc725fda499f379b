"""The "human driver" reference: SUMO's own car-following (Krauss) and junction model drives the ego along the same
route (continued past the goal lane where that lane is too short to hold the car at the goal) and obeys right of
way (speed mode 31). The planner side only reports what SUMO did; the closed loop's config
(``SimulationConfig.ego_controller``) then starts the simulator with ``ego_controller="sumo"``, so that ``step``
ignores the control (``riskplan.sim.sumo_sim``)."""

from __future__ import annotations

from typing import Literal

import numpy as np

from riskplan.config import StrictModel
from riskplan.planning.base import AgentState, Plan, PlanningContext, StatelessPlanner
from riskplan.planning.tracking import on_reference
from riskplan.prediction.base import AgentPrediction


class SumoDriverConfig(StrictModel):
    """No options: the ego's vType is the scenario's (``vehicle_type``, capped at ``ego.max_speed``)."""

    name: Literal["sumo_driver"] = "sumo_driver"


class SumoDriverPlanner(StatelessPlanner):
    """Returns the ego's current state held over one step: the plan is SUMO's and not known in advance."""

    def __init__(self, config: SumoDriverConfig, context: PlanningContext):
        self.config, self.context = config, context

    def plan(self, ego_state: np.ndarray, predictions: dict[str, AgentPrediction], speed_limit: float,
             agents: dict[str, AgentState] | None = None) -> Plan:
        state = on_reference(self.context.reference, ego_state)
        return Plan(np.stack([state, state]), np.zeros((1, 3)), "solved", 0.0, 0, 0.0)

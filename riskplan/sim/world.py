"""The simulator seam of the closed loop: what ``ClosedLoop`` reads and calls on the world it drives the ego in.

``SumoSimulation`` (SUMO traffic) and ``LogReplayWorld`` (recorded traffic, ``riskplan.sim.log_replay``) are the
two worlds. Frames: world metres, yaw rad CCW from +x; ego state ``[x, y, yaw, delta, v]`` of the rear axle.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from riskplan.maps.lane_graph import LaneGraph
from riskplan.maps.reference_path import ReferencePath
from riskplan.prediction.base import Scene
from riskplan.sim.collision import Collision, VehicleBox
from riskplan.sim.traffic import Insertion


class StepOutcome(Protocol):
    """What one step ended in (``riskplan.sim.sumo_sim.StepResult``)."""

    t: float
    collision: Collision | None
    reached_goal: bool

    @property
    def done(self) -> bool: ...


class World(Protocol):
    """One episode's world. The planner's context reads ``spec.ego`` (body and limits), ``wheelbase``, ``dt``,
    ``reference``, ``ego_route``, ``lane_graph`` and ``junction_intervals()``."""

    dt: float
    t: float
    wheelbase: float
    lane_graph: LaneGraph
    reference: ReferencePath
    ego_route: list[str]
    goal_theta: float

    @property
    def ego_state(self) -> np.ndarray: ...

    def progress(self) -> float: ...

    def ego_box(self) -> VehicleBox: ...

    def vehicles(self) -> list[VehicleBox]: ...

    def scene(self, history_s: float = 3.0) -> Scene: ...

    def speed_limit(self, theta: float) -> float: ...

    def junction_intervals(self) -> list[tuple[float, float]]: ...

    def insertions(self) -> list[Insertion]: ...

    def step(self, control: np.ndarray) -> StepOutcome: ...

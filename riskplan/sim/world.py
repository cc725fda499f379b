"""The simulator seam of the closed loop: what ``ClosedLoop`` reads and calls on the world it drives the ego in.

``SumoSimulation`` (SUMO traffic) and ``LogReplayWorld`` (recorded traffic, ``riskplan.sim.log_replay``) are the
two worlds. Frames: world metres, yaw rad CCW from +x; ego state ``[x, y, yaw, delta, v]`` of the rear axle.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from riskplan.data.kinematics import causal_rates
from riskplan.maps.lane_graph import LaneGraph
from riskplan.maps.reference_path import ReferencePath
from riskplan.prediction.base import AgentTrack, Scene
from riskplan.sim.collision import Collision, VehicleBox
from riskplan.sim.traffic import Insertion


@dataclass(frozen=True)
class StepResult:
    """What one step ended in; ``done`` once the ego collided, reached its goal or ran out of time."""

    t: float
    collision: Collision | None
    reached_goal: bool
    timed_out: bool

    @property
    def done(self) -> bool:
        return self.collision is not None or self.reached_goal or self.timed_out


def feasible_control(control: np.ndarray, state: np.ndarray, dt: float, control_bounds: tuple[np.ndarray, np.ndarray],
                     steer_bounds: tuple[float, float], speed_bounds: tuple[float, float]) -> np.ndarray:
    """``[delta_dot, a]`` clipped to ``control_bounds`` and so that the steering ``state[3]`` and the speed
    ``state[4]`` stay within their bounds over one step of ``dt`` s (no reversing: RK4 would otherwise move a
    standing car backwards under braking). The plant's rule in every world."""
    lo, hi = control_bounds
    (d_lo, d_hi), (v_lo, v_hi) = steer_bounds, speed_bounds
    delta, v = state[3], state[4]
    lo = np.maximum(lo, [(d_lo - delta) / dt, (v_lo - v) / dt])
    hi = np.minimum(hi, [(d_hi - delta) / dt, (v_hi - v) / dt])
    return np.clip(np.asarray(control, dtype=float), lo, np.maximum(lo, hi))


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

    def step(self, control: np.ndarray) -> StepResult: ...


def observed_track(agent_id: str, rows: np.ndarray, since: float, length: float, width: float) -> AgentTrack:
    """An agent's ``AgentTrack`` from a world's observation rows ``[n, 5]`` (t, x, y, yaw, v), oldest first, that
    reach at least ``RATE_WINDOW_S`` before ``since``: acceleration and yaw rate by the causal estimator
    (``riskplan.data.kinematics``, as every data source), rows before ``since`` dropped."""
    accel, yaw_rate = causal_rates(rows[:, 0], rows[:, 3], rows[:, 4])
    keep = rows[:, 0] >= since
    states = np.column_stack([rows[keep, 1:5], accel[keep], yaw_rate[keep]])
    return AgentTrack(agent_id, rows[keep, 0], states, length=length, width=width)


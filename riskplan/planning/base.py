"""The planner seam: what every planner takes (``PlanningContext`` once per route, then the ego state, the
predictions and the road's speed limit each step) and returns (``Plan``). ``ClosedLoop`` sees only this.

Frames: world metres, yaw rad CCW from +x; plan states ``[x, y, yaw, delta, v, theta]`` of the rear axle, theta the
arc length along the reference; controls ``[delta_dot, a, v_theta]``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol, runtime_checkable

import numpy as np

from riskplan.maps.lane_graph import LaneGraph
from riskplan.maps.reference_path import ReferencePath
from riskplan.prediction.base import AgentPrediction
from riskplan.risk.field import RiskParameters

# solved / shifted / brake: the planner itself; yield / commit / unsafe: the decision layer replaced its plan.
PlanStatus = Literal["solved", "shifted", "brake", "yield", "commit", "unsafe"]
SOLVER_FALLBACKS = ("shifted", "brake")
SAFETY_STATUSES = ("yield", "commit", "unsafe")


@dataclass
class Plan:
    """One planner answer: ``states [N+1, 6]``, ``controls [N, 3]``, how it was obtained, and what was fed."""

    states: np.ndarray
    controls: np.ndarray
    status: PlanStatus
    solve_time_s: float
    iterations: int
    cost: float
    risk_params: RiskParameters | None = None
    solver_status: str = ""
    meta: dict = field(default_factory=dict)
    dt: float | None = None  # seconds between states; None: the context's Ts

    def states_at(self, times: np.ndarray, Ts: float) -> np.ndarray:
        """States ``[len(times), 6]`` at ``times`` from now (linear between stored states, the last one held)."""
        dt = self.dt or Ts
        stored = dt * np.arange(len(self.states))
        if len(stored) >= len(times) and abs(dt - Ts) < 1e-12:
            return self.states[: len(times)]
        return np.stack([np.interp(times, stored, self.states[:, j]) for j in range(self.states.shape[1])], axis=1)


@dataclass(frozen=True)
class AgentState:
    """Another vehicle as observed now: its box size [m], speed [m/s] and box centre / heading (world m, rad; nan when
    unknown): what predictions do not carry."""

    length: float = 4.5
    width: float = 1.8
    speed: float = 0.0
    x: float = float("nan")
    y: float = float("nan")
    yaw: float = float("nan")


@dataclass(frozen=True)
class EgoGeometry:
    """The ego's body relative to its rear axle (metres)."""

    length: float = 4.5
    width: float = 1.8
    rear_overhang: float = 0.9

    @property
    def front_offset(self) -> float:
        """Rear axle to front bumper."""
        return self.length - self.rear_overhang


@dataclass(frozen=True)
class VehicleLimits:
    """The ego's physical limits (the simulator clips to them)."""

    delta_max: float = 0.6  # rad
    delta_dot_max: float = 1.0  # rad/s
    a_min: float = -6.0  # m/s^2
    a_max: float = 3.0  # m/s^2


@dataclass
class PlanningContext:
    """What a planner knows of its route before the first step: the reference (``theta = 0`` a little behind the
    ego), the junction lanes on it as ``(entry, exit)`` arc lengths, the lane graph and route, step and body."""

    reference: ReferencePath
    Ts: float
    wheelbase: float
    ego: EgoGeometry = EgoGeometry()
    limits: VehicleLimits = VehicleLimits()
    junctions: list[tuple[float, float]] = field(default_factory=list)
    lane_graph: LaneGraph | None = None
    route: list[str] = field(default_factory=list)

    @classmethod
    def from_sim(cls, sim) -> "PlanningContext":
        """The context of a ``SumoSimulation`` episode."""
        e = sim.spec.ego
        return cls(reference=sim.reference, Ts=float(sim.dt), wheelbase=float(sim.wheelbase),
                   ego=EgoGeometry(e.length, e.width, e.rear_overhang),
                   limits=VehicleLimits(e.max_steer, e.max_steer_rate, -e.max_decel, e.max_accel),
                   junctions=sim.junction_intervals(), lane_graph=sim.lane_graph, route=list(sim.ego_route))

    def key(self) -> bytes:
        """Equal for contexts a built planner can be reused with."""
        return self.reference.xy.tobytes() + np.array([self.Ts, self.wheelbase]).tobytes() + repr(
            (self.ego, self.limits, self.junctions)).encode()


@runtime_checkable
class Planner(Protocol):
    """Anything that plans from the ego state: ``reset`` at an episode's start, ``plan`` every step, ``adopt`` when
    the executed plan was another one (the decision layer's replacement), so the planner continues from what really
    happened."""

    def reset(self) -> None: ...

    def plan(self, ego_state: np.ndarray, predictions: dict[str, AgentPrediction], speed_limit: float,
             agents: dict[str, AgentState] | None = None) -> Plan:
        """Plan from ``ego_state [x, y, yaw, delta, v]`` (rear axle) given the predictions, the road's speed limit
        [m/s] and the observed vehicles (``AgentState`` by id)."""

    def adopt(self, plan: Plan) -> None: ...


class StatelessPlanner:
    """Base of the planners that carry nothing from one step to the next (the sampling baselines)."""

    def reset(self) -> None:
        """Nothing is carried between steps."""

    def adopt(self, plan: Plan) -> None:
        """Nothing is carried between steps."""

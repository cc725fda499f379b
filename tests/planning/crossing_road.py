"""Hand-built planning situations shared by the plan-check and decision-layer tests: a straight road along +x, the
ego's rear axle on it, and cars crossing it northwards."""

import numpy as np

from riskplan.maps.reference_path import ReferencePath
from riskplan.planning.base import EgoGeometry, PlanningContext
from riskplan.prediction.base import AgentPrediction

EGO = EgoGeometry()
TS = 0.05


def road() -> ReferencePath:
    return ReferencePath.from_polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))


def context(junctions=()) -> PlanningContext:
    return PlanningContext(reference=road(), Ts=TS, wheelbase=2.7, ego=EGO, junctions=list(junctions))


def north(x: float, y0: float, speed: float, dt: float = 0.1, steps: int = 60) -> np.ndarray:
    """Poses ``[steps, 3]`` driving north (+y) along x = ``x`` from y0 (at dt, 2 dt, ...)."""
    t = dt * np.arange(1, steps + 1)
    return np.stack([np.full_like(t, x), y0 + speed * t, np.full_like(t, np.pi / 2)], axis=1)


def crossing(x: float, y0: float, speed: float, p: float = 1.0) -> AgentPrediction:
    """A car crossing at x with probability ``p``; the rest of its mass on a mode that stays 200 m away."""
    if p >= 1.0:
        return AgentPrediction("car", north(x, y0, speed)[None], np.ones(1), 0.1)
    return AgentPrediction("car", np.stack([north(x, y0, speed), north(200.0, -60.0, speed)]), np.array([p, 1 - p]),
                           0.1)

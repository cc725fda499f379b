"""Constant-speed prediction (CSP): one mode per agent, straight along its current heading at its current speed."""

from __future__ import annotations

import numpy as np

from riskplan.prediction.base import AgentPrediction, Scene


def constant_speed_poses(state: np.ndarray, dt: float, steps: int) -> np.ndarray:
    """``[steps, 3]`` world poses at ``dt, 2 dt, ...`` driving straight on from ``state`` (x, y, yaw, v, ...)."""
    x, y, yaw, v = state[:4]
    t = dt * np.arange(1, steps + 1)
    return np.stack([x + v * np.cos(yaw) * t, y + v * np.sin(yaw) * t, np.full_like(t, yaw)], axis=1)


class ConstantSpeedPredictor:
    """The paper's ablation baseline: each vehicle keeps its speed and heading for ``horizon`` seconds."""

    name = "csp"

    def __init__(self, horizon: float = 6.0, dt: float = 0.5):
        self.horizon = horizon
        self.dt = dt

    def predict(self, scene: Scene) -> dict[str, AgentPrediction]:
        steps = int(round(self.horizon / self.dt))
        return {
            agent_id: AgentPrediction(agent_id, constant_speed_poses(track.current, self.dt, steps)[None], np.ones(1), self.dt)
            for agent_id, track in scene.others().items()
        }
